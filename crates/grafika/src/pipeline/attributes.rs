//! The attributes a processed vertex carries through clipping to rasterization: its front and
//! back colours (lit, or the vertex colour), its eye position (for the fog coordinate and Phong
//! shading) and its eye normal (Phong shading) — 14 floats — and, in a textured draw, the
//! (s, t, r, q) of each of the `N` texture units. Clipping interpolates them all in double
//! precision, rounded once ([`crate::clip::homogeneous::Interpolate`]); read through the named
//! accessors. An untextured draw has `N` = 0: its vertices carry nothing more than before. A
//! textured draw has [`TEXTURED_SLOTS`]: one per texture unit, then the front and back
//! secondary colours of GL_SEPARATE_SPECULAR_COLOR (r, g, b, 1), which are interpolated as the
//! coordinates are and added after texturing.

use crate::clip::homogeneous::Interpolate;
use crate::light::Rgba;
use crate::math::Vec3;

/// A processed vertex's attributes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Attrs<const N: usize> {
    base: [f32; 14],
    /// Per texture unit, (s, t, r, q) after generation and the texture matrix.
    pub(super) tex: [[f32; 4]; N],
}

/// The slot of a textured draw's front secondary colour (the back one is the next).
pub(super) const SECONDARY: usize = super::MAX_TEXTURE_UNITS;

/// The coordinate slots of a textured draw's vertices.
pub(super) const TEXTURED_SLOTS: usize = SECONDARY + 2;

/// Where each attribute starts.
const FRONT: usize = 0;
const BACK: usize = 4;
const EYE: usize = 8;
const NORMAL: usize = 11;

impl<const N: usize> Attrs<N> {
    /// The attributes of a vertex with these colours, eye position and eye normal.
    pub(super) fn new(front: Rgba, back: Rgba, eye: Vec3, normal: Vec3) -> Attrs<N> {
        let mut a = [0.0; 14];
        a[FRONT..FRONT + 4].copy_from_slice(&front);
        a[BACK..BACK + 4].copy_from_slice(&back);
        a[EYE..EYE + 3].copy_from_slice(&[eye.x as f32, eye.y as f32, eye.z as f32]);
        a[NORMAL..NORMAL + 3].copy_from_slice(&[normal.x as f32, normal.y as f32, normal.z as f32]);
        Attrs {
            base: a,
            tex: [[0.0, 0.0, 0.0, 1.0]; N],
        }
    }

    /// The front colour, or the back colour of a back face under two-sided lighting.
    #[inline]
    pub(super) fn color(&self, back: bool) -> Rgba {
        let o = if back { BACK } else { FRONT };
        [
            self.base[o],
            self.base[o + 1],
            self.base[o + 2],
            self.base[o + 3],
        ]
    }

    /// The eye position.
    #[inline]
    pub(super) fn eye(&self) -> [f32; 3] {
        [self.base[EYE], self.base[EYE + 1], self.base[EYE + 2]]
    }

    /// The eye normal (not renormalized).
    #[inline]
    pub(super) fn normal(&self) -> [f32; 3] {
        [
            self.base[NORMAL],
            self.base[NORMAL + 1],
            self.base[NORMAL + 2],
        ]
    }

    /// The fog coordinate: |z_eye| (Mesa's default, GL_EYE_PLANE_ABSOLUTE_NV).
    #[inline]
    pub(super) fn fog_coordinate(&self) -> f32 {
        self.base[EYE + 2].abs()
    }
}

impl<const N: usize> Interpolate for Attrs<N> {
    fn lerp(&self, other: &Attrs<N>, t: f64) -> Attrs<N> {
        Attrs {
            base: self.base.lerp(&other.base, t),
            tex: std::array::from_fn(|k| self.tex[k].lerp(&other.tex[k], t)),
        }
    }
}
