//! The attributes a processed vertex carries through clipping to rasterization: its front and
//! back colours (lit, or the vertex colour), its eye position (for the fog coordinate and Phong
//! shading) and its eye normal (Phong shading). Stored as 14 floats so that clipping
//! interpolates them all in one loop, in double precision, rounded once
//! ([`crate::clip::homogeneous::Interpolate`]); read through the named accessors.

use crate::clip::homogeneous::Interpolate;
use crate::light::Rgba;
use crate::math::Vec3;

/// A processed vertex's attributes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Attrs([f32; 14]);

/// Where each attribute starts.
const FRONT: usize = 0;
const BACK: usize = 4;
const EYE: usize = 8;
const NORMAL: usize = 11;

impl Attrs {
    /// The attributes of a vertex with these colours, eye position and eye normal.
    pub(super) fn new(front: Rgba, back: Rgba, eye: Vec3, normal: Vec3) -> Attrs {
        let mut a = [0.0; 14];
        a[FRONT..FRONT + 4].copy_from_slice(&front);
        a[BACK..BACK + 4].copy_from_slice(&back);
        a[EYE..EYE + 3].copy_from_slice(&[eye.x as f32, eye.y as f32, eye.z as f32]);
        a[NORMAL..NORMAL + 3].copy_from_slice(&[normal.x as f32, normal.y as f32, normal.z as f32]);
        Attrs(a)
    }

    /// The front colour, or the back colour of a back face under two-sided lighting.
    #[inline]
    pub(super) fn color(&self, back: bool) -> Rgba {
        let o = if back { BACK } else { FRONT };
        [self.0[o], self.0[o + 1], self.0[o + 2], self.0[o + 3]]
    }

    /// The eye position.
    #[inline]
    pub(super) fn eye(&self) -> [f32; 3] {
        [self.0[EYE], self.0[EYE + 1], self.0[EYE + 2]]
    }

    /// The eye normal (not renormalized).
    #[inline]
    pub(super) fn normal(&self) -> [f32; 3] {
        [self.0[NORMAL], self.0[NORMAL + 1], self.0[NORMAL + 2]]
    }

    /// The fog coordinate: |z_eye| (Mesa's default, GL_EYE_PLANE_ABSOLUTE_NV).
    #[inline]
    pub(super) fn fog_coordinate(&self) -> f32 {
        self.0[EYE + 2].abs()
    }
}

impl Interpolate for Attrs {
    fn lerp(&self, other: &Attrs, t: f64) -> Attrs {
        Attrs(self.0.lerp(&other.0, t))
    }
}
