//! Texturing in the pipeline (OpenGL 1.3 §2.10.2, §2.11.4, §3.8): texture coordinates from
//! the vertices or generated (glTexGen), through each unit's texture matrix in vertex
//! processing; interpolated perspective-correctly per fragment, their level of detail from
//! their exact screen-space derivatives, sampled ([`crate::texture`]) and combined with the
//! fragment's colour by each unit's texture function ([`crate::texture::env`]), unit by unit.
//!
//! A draw with no unit enabled (or only incomplete textures, which the specification says
//! disable their unit) takes the untextured path: its vertices carry no texture coordinates
//! and its fragments are shaded exactly as before.
//!
//! **Per fragment**: with λᵢ the screen-linear barycentric weights and wᵢ the clip w of the
//! corners, every coordinate c ∈ {s, t, r} is c = Σ λᵢ cᵢ/wᵢ ÷ Σ λᵢ qᵢ/wᵢ (the division by q
//! folded into the perspective division), and its derivative along x is
//! ∂c/∂x = Σ (∂λᵢ/∂x)(cᵢ − c·qᵢ)/wᵢ ÷ Σ λᵢ qᵢ/wᵢ (the same along y). Scaled by the base
//! level's size they give ρ and λ = log₂ ρ (§3.8.8). Mesa's llvmpipe takes differences across
//! 2 × 2 pixel quads instead; both are the specification's "approximately".

use std::sync::Arc;

use super::attributes::SECONDARY;
use super::triangle::{Shade, WindowVertex};
use crate::light::Rgba;
use crate::math::{Mat4, Vec3, Vec4};
use crate::texture::combine::{combine, Combine};
use crate::texture::{env, Base, Texture};

/// How many texture units there are (GL_MAX_TEXTURE_UNITS).
pub const MAX_TEXTURE_UNITS: usize = 4;

/// The texture coordinates a vertex has before glTexCoord is called: (0, 0, 0, 1).
pub const DEFAULT_TEX_COORD: [f32; 4] = [0.0, 0.0, 0.0, 1.0];

/// glTexGen's function for one coordinate (§2.11.4).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TexGen {
    /// GL_OBJECT_LINEAR: the object position · the plane.
    ObjectLinear(Vec4),
    /// GL_EYE_LINEAR: the eye position · the plane (given in object coordinates and taken to
    /// eye coordinates by the inverse modelview when glTexGen was called).
    EyeLinear(Vec4),
    /// GL_SPHERE_MAP (s and t only): the reflection of the eye ray mapped into the unit disc.
    SphereMap,
    /// GL_REFLECTION_MAP (s, t, r): the reflected eye ray.
    ReflectionMap,
    /// GL_NORMAL_MAP (s, t, r): the eye normal.
    NormalMap,
}

/// glTexEnv's state of a unit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexEnv {
    /// GL_TEXTURE_ENV_MODE.
    pub mode: env::Mode,
    /// GL_TEXTURE_ENV_COLOR, clamped to [0, 1].
    pub color: Rgba,
    /// What GL_COMBINE computes.
    pub combine: Combine,
}

impl Default for TexEnv {
    fn default() -> TexEnv {
        TexEnv {
            mode: env::Mode::Modulate,
            color: [0.0; 4],
            combine: Combine::default(),
        }
    }
}

/// An enabled texture unit: the texture of its enabled target that takes precedence, its
/// texture function, its coordinate generation and its texture matrix.
#[derive(Clone, Debug, PartialEq)]
pub struct TextureUnit {
    /// The texture sampled.
    pub texture: Arc<Texture>,
    /// The texture function.
    pub env: TexEnv,
    /// Per coordinate s, t, r, q: generated, or the vertex's (`None`).
    pub gen: [Option<TexGen>; 4],
    /// The top of the unit's texture matrix stack.
    pub matrix: Mat4,
}

impl TextureUnit {
    /// A unit sampling `texture` with the initial function, no generation and the identity
    /// matrix.
    pub fn new(texture: Arc<Texture>) -> TextureUnit {
        TextureUnit {
            texture,
            env: TexEnv::default(),
            gen: [None; 4],
            matrix: Mat4::identity(),
        }
    }

    /// The unit's texture coordinates of a vertex: `given` with the generated ones replaced
    /// (object position `object`, eye position `eye`, eye normal `normal`), through the
    /// texture matrix.
    pub(crate) fn coordinates(
        &self,
        given: [f32; 4],
        object: Vec4,
        eye: Vec4,
        normal: Vec3,
    ) -> [f32; 4] {
        let mut c = given.map(f64::from);
        if self.gen.iter().any(Option::is_some) {
            let needs_reflection = self
                .gen
                .iter()
                .any(|g| matches!(g, Some(TexGen::SphereMap | TexGen::ReflectionMap)));
            // The reflection of the unit eye ray u about the normal: r = u − 2n(n·u).
            let r = if needs_reflection {
                let u = eye
                    .project()
                    .unwrap_or(eye.xyz())
                    .normalized()
                    .unwrap_or_default();
                u - normal * (2.0 * normal.dot(u))
            } else {
                Vec3::default()
            };
            let m = 2.0 * (r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0)).sqrt();
            for (k, g) in self.gen.iter().enumerate() {
                let Some(g) = g else { continue };
                let pick = |v: Vec3| [v.x, v.y, v.z, 0.0][k];
                c[k] = match *g {
                    TexGen::ObjectLinear(p) => p.dot(object),
                    TexGen::EyeLinear(p) => p.dot(eye),
                    TexGen::SphereMap => {
                        let q = [r.x, r.y, 0.0, 0.0][k];
                        if m == 0.0 {
                            0.5
                        } else {
                            q / m + 0.5
                        }
                    }
                    TexGen::ReflectionMap => pick(r),
                    TexGen::NormalMap => pick(normal),
                };
            }
        }
        let v = self.matrix * crate::math::vec4(c[0], c[1], c[2], c[3]);
        [v.x as f32, v.y as f32, v.z as f32, v.w as f32]
    }
}

/// What the rasterizer needs of an enabled unit with a complete texture.
#[derive(Debug)]
pub(super) struct ActiveUnit {
    /// Which unit (the index of its coordinates in the vertex attributes).
    pub(super) index: usize,
    texture: Arc<Texture>,
    env: TexEnv,
    /// The base format and the base level's size (u = width · s …).
    base: Base,
    size: [f32; 3],
    axes: usize,
    /// Whether the level of detail changes the result: mipmapping, or different minification
    /// and magnification filters.
    needs_lambda: bool,
    /// The levels prepared for the common case of a 2D texture repeated on both axes.
    repeat: Option<crate::texture::sample::Repeat2d>,
}

impl ActiveUnit {
    /// The unit's texture function applied to the colour `cf` so far (the fragment's primary
    /// colour `primary` for GL_COMBINE) with the texel at `str` and level of detail `lambda`.
    #[inline(always)]
    fn apply(&self, primary: Rgba, cf: Rgba, str: [f32; 3], lambda: f32) -> Rgba {
        let ct = match &self.repeat {
            Some(plan) => self.texture.sample_repeat_2d(plan, str[0], str[1], lambda),
            None => self.texture.sample_complete(str, lambda),
        };
        if self.env.mode == env::Mode::Combine {
            combine(&self.env.combine, ct, primary, cf, self.env.color)
        } else {
            env::apply(self.env.mode, self.base, cf, ct, self.env.color)
        }
    }
}

/// The units a draw samples, in unit order: the enabled ones whose texture is complete.
pub(super) fn active_units(units: &[Option<TextureUnit>]) -> Vec<ActiveUnit> {
    units
        .iter()
        .enumerate()
        .filter_map(|(index, u)| {
            let u = u.as_ref()?;
            let t = &u.texture;
            if !t.is_complete() {
                return None;
            }
            let img = t.base_image()?;
            Some(ActiveUnit {
                index,
                texture: t.clone(),
                env: u.env,
                base: img.base,
                // A cube face's (s, t) changes by about half the direction's change over its
                // major component (taken as 1, as for the unit vectors of REFLECTION_MAP).
                size: if t.dims == crate::texture::Dims::Cube {
                    [img.width as f32 / 2.0; 3]
                } else {
                    [img.width as f32, img.height as f32, img.depth as f32]
                },
                needs_lambda: t.params.min_filter.mipmapped()
                    || t.params.min_filter != t.params.mag_filter,
                axes: t.dims.coordinates(),
                repeat: t.repeat_2d(),
            })
        })
        .collect()
}

/// The texturing of fragments that all have the texture coordinates `tex` (per unit): those of
/// glBitmap and glDrawPixels, which take the raster position's (OpenGL 1.5 §3.6.5, §3.7).
/// Each enabled unit with a complete texture applies its function to the fragment colour with
/// the texel at the coordinates (level of detail 0); `None` when no unit is active.
pub fn raster_texturing(
    units: &[Option<TextureUnit>],
    tex: &[[f32; 4]; MAX_TEXTURE_UNITS],
) -> Option<impl Fn(Rgba) -> Rgba> {
    let active = active_units(units);
    if active.is_empty() {
        return None;
    }
    let str: Vec<[f32; 3]> = active
        .iter()
        .map(|u| {
            let c = tex[u.index];
            let q = if c[3] != 0.0 { c[3] } else { 1.0 };
            [c[0] / q, c[1] / q, c[2] / q]
        })
        .collect();
    Some(move |primary: Rgba| {
        active
            .iter()
            .zip(&str)
            .fold(primary, |cf, (u, &str)| u.apply(primary, cf, str, 0.0))
    })
}

/// A shade with the textures of the active units applied to its colours. `p[u][i]` is unit
/// `u`'s (s, t, r, q) at corner `i` divided by that corner's w; `dl` the weights' derivatives
/// along x and y. With `SECONDARY` (monomorphized: a draw without it pays nothing) the
/// secondary colour is added after the units.
pub(super) struct Textured<'a, S, const N: usize, const SECONDARY_COLOR: bool> {
    pub(super) inner: &'a S,
    pub(super) units: &'a [ActiveUnit],
    /// The secondary colour at each corner divided by its w (slot [`SECONDARY`] of a textured
    /// draw; zero unless `SECONDARY_COLOR`).
    secondary: [[f32; 4]; 3],
    p: [[[f32; 4]; 3]; MAX_TEXTURE_UNITS],
    dl: [[f32; 3]; 2],
    slots: std::marker::PhantomData<[(); N]>,
}

impl<'a, S, const N: usize, const SECONDARY_COLOR: bool> Textured<'a, S, N, SECONDARY_COLOR> {
    /// The textured shade of the triangle `v` whose corners have texture coordinates `tex`
    /// (per unit, per corner).
    pub(super) fn new(
        inner: &'a S,
        units: &'a [ActiveUnit],
        v: &[WindowVertex; 3],
        tex: &[[[f32; 4]; 3]; N],
    ) -> Self {
        let divided = |u: usize| -> [[f32; 4]; 3] {
            std::array::from_fn(|i| tex[u][i].map(|c| c * v[i].inv_w as f32))
        };
        let p = std::array::from_fn(|u| if u < N { divided(u) } else { [[0.0; 4]; 3] });
        let secondary = if SECONDARY_COLOR && N > SECONDARY {
            divided(SECONDARY)
        } else {
            [[0.0; 4]; 3]
        };
        // λᵢ = Eᵢ/A with Eᵢ the edge function of the edge opposite corner i.
        let a = super::triangle::signed_area(v);
        let dl = if a == 0.0 || !a.is_finite() {
            [[0.0; 3]; 2]
        } else {
            let d = |i: usize| {
                let (j, k) = ((i + 1) % 3, (i + 2) % 3);
                (
                    ((v[j].y - v[k].y) / a) as f32,
                    ((v[k].x - v[j].x) / a) as f32,
                )
            };
            let (d0, d1, d2) = (d(0), d(1), d(2));
            [[d0.0, d1.0, d2.0], [d0.1, d1.1, d2.1]]
        };
        Textured {
            inner,
            units,
            secondary,
            p,
            dl,
            slots: std::marker::PhantomData,
        }
    }
}

impl<S, const N: usize, const SECONDARY_COLOR: bool> Textured<'_, S, N, SECONDARY_COLOR> {
    /// Unit `unit`'s first `AXES` coordinates at screen-linear weights `l`, perspective-correct,
    /// and their level of detail (0 when the unit does not need one).
    #[inline(always)]
    fn coordinates<const AXES: usize>(&self, unit: &ActiveUnit, l: [f32; 3]) -> ([f32; 3], f32) {
        let p = &self.p[unit.index];
        let q = l[0] * p[0][3] + l[1] * p[1][3] + l[2] * p[2][3];
        let inv_q = 1.0 / q;
        let mut str = [0.0f32; 3];
        let (mut dx, mut dy) = ([0.0f32; 3], [0.0f32; 3]);
        for a in 0..AXES {
            let c = (l[0] * p[0][a] + l[1] * p[1][a] + l[2] * p[2][a]) * inv_q;
            str[a] = c;
            let deriv = |d: &[f32; 3]| {
                (d[0] * (p[0][a] - c * p[0][3])
                    + d[1] * (p[1][a] - c * p[1][3])
                    + d[2] * (p[2][a] - c * p[2][3]))
                    * inv_q
                    * unit.size[a]
            };
            dx[a] = deriv(&self.dl[0]);
            dy[a] = deriv(&self.dl[1]);
        }
        let lambda = if unit.needs_lambda {
            crate::texture::lambda(dx, dy)
        } else {
            0.0
        };
        (str, lambda)
    }
}

impl<S: Shade, const N: usize, const SECONDARY_COLOR: bool> Shade
    for Textured<'_, S, N, SECONDARY_COLOR>
{
    const LINEAR: bool = false;

    #[inline]
    fn color(&self, b: [f32; 3]) -> Rgba {
        self.color_at(b, b)
    }

    #[inline(always)]
    fn color_at(&self, l: [f32; 3], b: [f32; 3]) -> Rgba {
        let primary = self.inner.color_at(l, b);
        let mut cf = primary;
        for unit in self.units {
            // The loop over s, t, r unrolled for the unit's number of coordinates.
            let (str, lambda) = match unit.axes {
                1 => self.coordinates::<1>(unit, l),
                2 => self.coordinates::<2>(unit, l),
                _ => self.coordinates::<3>(unit, l),
            };
            cf = unit.apply(primary, cf, str, lambda);
        }
        if SECONDARY_COLOR {
            // the colour sum (OpenGL 1.3 §3.9), the secondary colour perspective-correct
            let p = &self.secondary;
            let inv_q = 1.0 / (l[0] * p[0][3] + l[1] * p[1][3] + l[2] * p[2][3]);
            for (a, c) in cf.iter_mut().enumerate().take(3) {
                let s = (l[0] * p[0][a] + l[1] * p[1][a] + l[2] * p[2][a]) * inv_q;
                *c = (*c + s).min(1.0);
            }
        }
        cf
    }
}

/// The texturing of a line or a point: each unit's (s, t, r, q) and the secondary colour at its
/// ends, interpolated perspective-correctly in the segment's window parameter; the level of
/// detail from the coordinates' change over one fragment along the major axis.
pub(super) struct LineTexture<'a, const N: usize> {
    units: &'a [ActiveUnit],
    secondary: bool,
    /// Per slot, the ends' values divided by their w.
    p: [[[f32; 4]; 2]; N],
    /// The ends' 1/w.
    w: [f32; 2],
    /// The window parameter's change over one fragment.
    dt: f32,
}

impl<'a, const N: usize> LineTexture<'a, N> {
    /// The texturing of the segment `a`–`b` (a point when they are equal) whose ends have the
    /// slots `tex`.
    pub(super) fn new(
        units: &'a [ActiveUnit],
        secondary: bool,
        a: &super::line::LinePoint,
        b: &super::line::LinePoint,
        tex: &[[[f32; 4]; 2]; N],
    ) -> Self {
        let w = [a.inv_w as f32, b.inv_w as f32];
        let major = (b.x - a.x).abs().max((b.y - a.y).abs());
        LineTexture {
            units,
            secondary: secondary && N > SECONDARY,
            p: std::array::from_fn(|u| [tex[u][0].map(|c| c * w[0]), tex[u][1].map(|c| c * w[1])]),
            w,
            dt: if major > 0.0 {
                (1.0 / major) as f32
            } else {
                0.0
            },
        }
    }

    /// The fragment colour at window parameter t: the units applied to `primary`, then the
    /// secondary colour added.
    pub(super) fn color(&self, t: f32, primary: Rgba) -> Rgba {
        let mut cf = primary;
        for unit in self.units {
            let coords = |t: f32| -> [f32; 3] {
                let c = self.coords(unit.index, t);
                let q = if c[3] != 0.0 { c[3] } else { 1.0 };
                [c[0] / q, c[1] / q, c[2] / q]
            };
            let str = coords(t);
            let lambda = if unit.needs_lambda {
                let next = coords(t + self.dt);
                let rho = (0..unit.axes)
                    .map(|a| ((next[a] - str[a]) * unit.size[a]).abs())
                    .fold(0.0f32, f32::max);
                if rho > 0.0 {
                    rho.log2()
                } else {
                    0.0
                }
            } else {
                0.0
            };
            cf = unit.apply(primary, cf, str, lambda);
        }
        if self.secondary {
            let s = self.coords(SECONDARY, t);
            for (c, v) in cf.iter_mut().zip(s).take(3) {
                *c = (*c + v).min(1.0);
            }
        }
        cf
    }

    /// Slot `k`'s (s, t, r, q) at window parameter t, perspective-correct: the ends' values
    /// over w interpolated linearly, divided by the interpolated 1/w.
    #[inline]
    fn coords(&self, k: usize, t: f32) -> [f32; 4] {
        let (wa, wb) = ((1.0 - t) * self.w[0], t * self.w[1]);
        let den = wa + wb;
        let p = &self.p[k];
        let (la, lb) = ((1.0 - t), t);
        std::array::from_fn(|c| {
            let num = la * p[0][c] + lb * p[1][c];
            if den > 0.0 {
                num / den
            } else {
                num
            }
        })
    }
}
