//! Lighting (slides 343–378): OpenGL 1.x's fixed-function lighting equation, exactly as the
//! specification writes it (OpenGL 1.5 §2.14.1), and the course's textbook model with the
//! reflection vector (slides 344–351).
//!
//! Everything is in eye coordinates: the vertex position V, its unit normal n, light positions
//! (w = 0 for directional lights) and spot directions. Colours are RGBA in [0, 1].
//!
//! The OpenGL equation, for a vertex with material (e, a, d, s, shininess):
//!
//! c = e + a·a_scene + Σᵢ attᵢ·spotᵢ·[a·aᵢ + (n ⊙ VPᵢ)·d·dᵢ + fᵢ·(n ⊙ ĥᵢ)^shininess·s·sᵢ]
//!
//! where ⊙ is the dot product clamped at 0, VPᵢ the unit vector from V to light i (its
//! direction for a directional light), ĥᵢ the normalized VPᵢ + VPₑ with VPₑ = (0, 0, 1) for an
//! infinite viewer or the unit vector from V to the eye for a local one, fᵢ = 1 where n·VPᵢ > 0
//! and 0 elsewhere, attᵢ = 1/(k_c + k_l·‖VPᵢ‖ + k_q·‖VPᵢ‖²) for positional lights (1 for
//! directional ones), and spotᵢ = (max(−VPᵢ·ŝᵢ, 0))^exponent inside the cone
//! (−VPᵢ·ŝᵢ ≥ cos cutoff), 0 outside it, 1 when cutoff = 180°. The colour is clamped to [0, 1] and
//! its alpha is the diffuse material alpha.

mod lanes;
mod textbook;

pub use textbook::{textbook, TextbookLight};

use crate::math::{vec3, Vec3, Vec4};

/// An RGBA colour in [0, 1] (linear, f32 as the pipeline carries it).
pub type Rgba = [f32; 4];

/// A material (glMaterial).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    /// GL_AMBIENT (default 0.2, 0.2, 0.2, 1).
    pub ambient: Rgba,
    /// GL_DIFFUSE (default 0.8, 0.8, 0.8, 1).
    pub diffuse: Rgba,
    /// GL_SPECULAR (default 0, 0, 0, 1).
    pub specular: Rgba,
    /// GL_EMISSION (default 0, 0, 0, 1).
    pub emission: Rgba,
    /// GL_SHININESS, 0 ..= 128 (default 0).
    pub shininess: f32,
}

impl Default for Material {
    fn default() -> Self {
        Material {
            ambient: [0.2, 0.2, 0.2, 1.0],
            diffuse: [0.8, 0.8, 0.8, 1.0],
            specular: [0.0, 0.0, 0.0, 1.0],
            emission: [0.0, 0.0, 0.0, 1.0],
            shininess: 0.0,
        }
    }
}

/// A light source (glLight), position and spot direction already in eye coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light {
    /// GL_AMBIENT (default 0, 0, 0, 1).
    pub ambient: Rgba,
    /// GL_DIFFUSE (default 1, 1, 1, 1 for light 0, black for the others).
    pub diffuse: Rgba,
    /// GL_SPECULAR (like GL_DIFFUSE by default).
    pub specular: Rgba,
    /// GL_POSITION in eye coordinates; w = 0 makes it directional (default (0, 0, 1, 0)).
    pub position: Vec4,
    /// GL_SPOT_DIRECTION in eye coordinates (default (0, 0, −1)).
    pub spot_direction: Vec3,
    /// GL_SPOT_EXPONENT, 0 ..= 128.
    pub spot_exponent: f32,
    /// GL_SPOT_CUTOFF in degrees: 0 ..= 90, or 180 (no spot).
    pub spot_cutoff: f32,
    /// GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION, GL_QUADRATIC_ATTENUATION (1, 0, 0).
    pub attenuation: [f32; 3],
}

impl Light {
    /// OpenGL's defaults for light `i` (light 0 is white, the others black).
    pub fn gl_default(i: usize) -> Light {
        let on = if i == 0 {
            [1.0, 1.0, 1.0, 1.0]
        } else {
            [0.0, 0.0, 0.0, 1.0]
        };
        Light {
            ambient: [0.0, 0.0, 0.0, 1.0],
            diffuse: on,
            specular: on,
            position: crate::math::vec4(0.0, 0.0, 1.0, 0.0),
            spot_direction: vec3(0.0, 0.0, -1.0),
            spot_exponent: 0.0,
            spot_cutoff: 180.0,
            attenuation: [1.0, 0.0, 0.0],
        }
    }
}

/// The light model (glLightModel).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightModel {
    /// GL_LIGHT_MODEL_AMBIENT (default 0.2, 0.2, 0.2, 1).
    pub ambient: Rgba,
    /// GL_LIGHT_MODEL_LOCAL_VIEWER.
    pub local_viewer: bool,
    /// GL_LIGHT_MODEL_TWO_SIDE.
    pub two_side: bool,
    /// GL_LIGHT_MODEL_COLOR_CONTROL = GL_SEPARATE_SPECULAR_COLOR (OpenGL 1.2): the specular
    /// terms make a secondary colour, added after texturing.
    pub separate_specular: bool,
}

impl Default for LightModel {
    fn default() -> Self {
        LightModel {
            ambient: [0.2, 0.2, 0.2, 1.0],
            local_viewer: false,
            two_side: false,
            separate_specular: false,
        }
    }
}

/// Precomputed per-light terms: the products a·aᵢ, d·dᵢ, s·sᵢ for one material, and the spot
/// cosine, so that lighting a vertex does no more than it must.
#[derive(Clone, Copy, Debug)]
struct Prepared {
    ambient: [f32; 3],
    diffuse: [f32; 3],
    specular: [f32; 3],
    position: Vec4,
    spot_direction: Vec3,
    spot_exponent: f32,
    spot_cos: f32,
    spot: bool,
    attenuation: [f32; 3],
    /// For a directional light: the unit direction to it, and (with an infinite viewer) the
    /// unit halfway vector, the same for every vertex — computed here once.
    direction: Option<Vec3>,
    halfway: Option<Vec3>,
}

/// Lighting state for one material and set of lights, prepared once per state change.
#[derive(Clone, Debug)]
pub struct Lighting {
    base: [f32; 3],
    alpha: f32,
    shininess: f32,
    local_viewer: bool,
    separate_specular: bool,
    lights: Vec<Prepared>,
}

fn mul3(a: Rgba, b: Rgba) -> [f32; 3] {
    [a[0] * b[0], a[1] * b[1], a[2] * b[2]]
}

impl Lighting {
    /// Prepares the equation for `material` lit by `lights` (the enabled ones) under `model`.
    pub fn new(material: &Material, lights: &[Light], model: &LightModel) -> Lighting {
        let scene = mul3(material.ambient, model.ambient);
        Lighting {
            base: [
                material.emission[0] + scene[0],
                material.emission[1] + scene[1],
                material.emission[2] + scene[2],
            ],
            alpha: material.diffuse[3],
            shininess: material.shininess,
            local_viewer: model.local_viewer,
            separate_specular: model.separate_specular,
            lights: lights
                .iter()
                .map(|l| {
                    let direction = (l.position.w == 0.0)
                        .then(|| l.position.xyz().normalized().unwrap_or(vec3(0.0, 0.0, 1.0)));
                    let halfway = direction
                        .filter(|_| !model.local_viewer)
                        .and_then(|vp| (vp + vec3(0.0, 0.0, 1.0)).normalized());
                    Prepared {
                        ambient: mul3(material.ambient, l.ambient),
                        diffuse: mul3(material.diffuse, l.diffuse),
                        specular: mul3(material.specular, l.specular),
                        position: l.position,
                        spot_direction: l
                            .spot_direction
                            .normalized()
                            .unwrap_or(vec3(0.0, 0.0, -1.0)),
                        spot_exponent: l.spot_exponent,
                        spot_cos: l.spot_cutoff.to_radians().cos(),
                        spot: l.spot_cutoff != 180.0,
                        attenuation: l.attenuation,
                        direction,
                        halfway,
                    }
                })
                .collect(),
        }
    }

    /// The lit colour of a vertex at eye position `v` with unit normal `n`. Under
    /// GL_SEPARATE_SPECULAR_COLOR it is the sum of [`Lighting::shade_split`]'s two colours,
    /// each clamped first (the colour sum of OpenGL 1.3 §3.9 without a texture between them).
    pub fn shade(&self, v: Vec3, n: Vec3) -> Rgba {
        if self.separate_specular {
            let (p, s) = self.shade_split(v, n);
            return [
                (p[0] + s[0]).min(1.0),
                (p[1] + s[1]).min(1.0),
                (p[2] + s[2]).min(1.0),
                p[3],
            ];
        }
        self.clamped(self.terms::<false>(v, n).0)
    }

    /// The primary and secondary colours of a vertex (OpenGL 1.3 §2.13.1), each clamped to
    /// [0, 1]: under GL_SEPARATE_SPECULAR_COLOR the specular terms are the secondary colour;
    /// otherwise they are in the primary one and the secondary is black.
    pub fn shade_split(&self, v: Vec3, n: Vec3) -> (Rgba, [f32; 3]) {
        if !self.separate_specular {
            return (self.shade(v, n), [0.0; 3]);
        }
        let (c, spec) = self.terms::<true>(v, n);
        (self.clamped(c), spec.map(|x| x.clamp(0.0, 1.0)))
    }

    /// The colour `c` clamped, with the material's alpha.
    fn clamped(&self, c: [f32; 3]) -> Rgba {
        [
            c[0].clamp(0.0, 1.0),
            c[1].clamp(0.0, 1.0),
            c[2].clamp(0.0, 1.0),
            self.alpha.clamp(0.0, 1.0),
        ]
    }

    /// The lighting equation's sum, unclamped: with `SPLIT` the specular terms apart.
    #[inline]
    fn terms<const SPLIT: bool>(&self, v: Vec3, n: Vec3) -> ([f32; 3], [f32; 3]) {
        let mut c = self.base;
        let mut spec = [0.0f32; 3];
        let eye_dir = if self.local_viewer {
            (-v).normalized().unwrap_or(vec3(0.0, 0.0, 1.0))
        } else {
            vec3(0.0, 0.0, 1.0)
        };
        for l in &self.lights {
            let (vp, att) = match l.direction {
                Some(d) => (d, 1.0),
                None => {
                    let to_light = l.position.xyz() * (1.0 / l.position.w) - v;
                    let d = to_light.length();
                    let [kc, kl, kq] = l.attenuation;
                    let att = 1.0 / (f64::from(kc) + f64::from(kl) * d + f64::from(kq) * d * d);
                    (to_light.normalized().unwrap_or(vec3(0.0, 0.0, 1.0)), att)
                }
            };
            let spot = if l.spot {
                let cos = (-vp).dot(l.spot_direction);
                if cos < f64::from(l.spot_cos) {
                    0.0
                } else if l.spot_exponent == 0.0 {
                    1.0
                } else {
                    cos.max(0.0).powf(f64::from(l.spot_exponent))
                }
            } else {
                1.0
            };
            let k = att * spot;
            if k == 0.0 || !k.is_finite() {
                continue;
            }
            let n_dot_l = n.dot(vp);
            let diffuse = n_dot_l.max(0.0);
            let specular = if n_dot_l > 0.0 {
                let h = l
                    .halfway
                    .unwrap_or_else(|| (vp + eye_dir).normalized().unwrap_or(n));
                let n_dot_h = n.dot(h);
                if n_dot_h > 0.0 {
                    // In single precision, as GL implementations compute it.
                    f64::from((n_dot_h as f32).powf(self.shininess))
                } else if self.shininess == 0.0 {
                    // 0⁰ = 1: the specular term is on wherever the light is.
                    1.0
                } else {
                    0.0
                }
            } else {
                0.0
            };
            for i in 0..3 {
                let term = f64::from(l.ambient[i]) + diffuse * f64::from(l.diffuse[i]);
                let highlight = specular * f64::from(l.specular[i]);
                if SPLIT {
                    c[i] += (k * term) as f32;
                    spec[i] += (k * highlight) as f32;
                } else {
                    c[i] += (k * (term + highlight)) as f32;
                }
            }
        }
        (c, spec)
    }

    /// Whether the specular terms make a separate secondary colour.
    pub fn separate_specular(&self) -> bool {
        self.separate_specular
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::vec4;

    #[test]
    fn separate_specular_moves_the_highlight_to_the_secondary_colour() {
        let material = Material {
            specular: [1.0, 1.0, 1.0, 1.0],
            shininess: 10.0,
            ..Material::default()
        };
        let light = Light {
            specular: [0.5, 0.5, 0.5, 1.0],
            ..Light::gl_default(0)
        };
        let single = Lighting::new(&material, &[light], &LightModel::default());
        let model = LightModel {
            separate_specular: true,
            ..LightModel::default()
        };
        let separate = Lighting::new(&material, &[light], &model);
        let (v, n) = (vec3(0.0, 0.0, -5.0), vec3(0.0, 0.6, 0.8));
        let (p, s) = separate.shade_split(v, n);
        let (p1, s1) = single.shade_split(v, n);
        assert_eq!(s1, [0.0; 3]);
        // the highlight: 0.5 · (n·h)^10 with h = z (infinite viewer, light along z)
        let h = 0.5 * 0.8f32.powf(10.0);
        for i in 0..3 {
            assert!((s[i] - h).abs() < 1e-6, "{s:?}");
            assert!(
                (p[i] + s[i] - p1[i]).abs() < 1e-6,
                "{p:?} + {s:?} against {p1:?}"
            );
        }
        // unsaturated, the sum is the single colour
        assert!((0..4).all(|i| (separate.shade(v, n)[i] - p1[i]).abs() < 1e-6));
    }

    #[test]
    fn the_default_light_on_the_default_material() {
        // Light 0 shines along −z from +z: a normal facing the viewer gets ambient + diffuse.
        let lit = Lighting::new(
            &Material::default(),
            &[Light::gl_default(0)],
            &LightModel::default(),
        );
        let c = lit.shade(vec3(0.0, 0.0, -5.0), vec3(0.0, 0.0, 1.0));
        // 0.2·0.2 (scene) + 0.8·1 (diffuse) = 0.84; the default specular material is black.
        for v in &c[..3] {
            assert!((v - 0.84).abs() < 1e-6, "{c:?}");
        }
        assert_eq!(c[3], 1.0);
        // Facing away: only the scene ambient.
        let c = lit.shade(vec3(0.0, 0.0, -5.0), vec3(0.0, 0.0, -1.0));
        assert!((c[0] - 0.04).abs() < 1e-6);
    }

    #[test]
    fn spot_cutoff_and_attenuation() {
        let mut l = Light::gl_default(0);
        l.position = vec4(0.0, 0.0, 0.0, 1.0);
        l.spot_cutoff = 10.0;
        l.attenuation = [0.0, 0.0, 1.0];
        let m = Material {
            ambient: [0.0; 4],
            ..Material::default()
        };
        let lit = Lighting::new(
            &m,
            &[l],
            &LightModel {
                ambient: [0.0; 4],
                ..LightModel::default()
            },
        );
        // On the axis, 2 away: diffuse 0.8 / 2².
        let on = lit.shade(vec3(0.0, 0.0, -2.0), vec3(0.0, 0.0, 1.0));
        assert!((on[0] - 0.2).abs() < 1e-6, "{on:?}");
        // 45° off the axis: outside the 10° cone.
        let off = lit.shade(vec3(2.0, 0.0, -2.0), vec3(0.0, 0.0, 1.0));
        assert_eq!(off[0], 0.0);
    }
}
