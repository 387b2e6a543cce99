//! The OpenGL lighting equation of [`Lighting::shade`] for four vertices at once, for the
//! vertex path that processes vertices four at a time: in the common case of directional
//! lights seen by an infinite viewer (no spotlights, the specular term in the primary colour)
//! the colour depends on the normal alone, and each lane computes exactly what `shade` computes
//! for its vertex.

use super::{Lighting, Rgba};
use crate::math::{dot4, each3, each4, Vec3x4, F4};

impl Lighting {
    /// Whether [`Lighting::shade_lanes`] gives what [`Lighting::shade`] gives: every light
    /// directional with its halfway vector prepared (an infinite viewer), none a spotlight, no
    /// separate specular colour.
    pub(crate) fn lanes_apply(&self) -> bool {
        !self.local_viewer
            && !self.separate_specular
            && self
                .lights
                .iter()
                .all(|l| l.direction.is_some() && l.halfway.is_some() && !l.spot)
    }

    /// The colours [`Lighting::shade`] gives four vertices with unit normals `n` (by
    /// coordinate), where [`Lighting::lanes_apply`] holds (their positions then do not matter).
    #[inline(always)]
    pub(crate) fn shade_lanes(&self, n: Vec3x4) -> [Rgba; 4] {
        // c[channel][lane]
        let mut c = each3(|i| [self.base[i]; 4]);
        for l in &self.lights {
            let (Some(vp), Some(h)) = (l.direction, l.halfway) else {
                unreachable!("lanes_apply: every light is directional with a halfway vector")
            };
            // A directional light without a spot: attenuation and spot factor are 1.
            let k = F4::splat(1.0 * 1.0);
            let n_dot_l = dot4(n, vp);
            let diffuse = n_dot_l.map(|x| x.max(0.0));
            let n_dot_h = dot4(n, h);
            let specular = n_dot_l.zip(n_dot_h, |n_dot_l, n_dot_h| {
                if n_dot_l <= 0.0 || n_dot_l.is_nan() {
                    0.0
                } else if n_dot_h > 0.0 {
                    f64::from((n_dot_h as f32).powf(self.shininess))
                } else if self.shininess == 0.0 {
                    1.0
                } else {
                    0.0
                }
            });
            for (i, c) in c.iter_mut().enumerate() {
                let term = F4::splat(f64::from(l.ambient[i]))
                    + diffuse * F4::splat(f64::from(l.diffuse[i]));
                let highlight = specular * F4::splat(f64::from(l.specular[i]));
                let sum = k * (term + highlight);
                for (c, s) in c.iter_mut().zip(sum.0) {
                    *c += s as f32;
                }
            }
        }
        each4(|j| {
            [
                c[0][j].clamp(0.0, 1.0),
                c[1][j].clamp(0.0, 1.0),
                c[2][j].clamp(0.0, 1.0),
                self.alpha.clamp(0.0, 1.0),
            ]
        })
    }
}
