//! Sampling (OpenGL 1.3 §3.8.5–3.8.9): the wrap modes, nearest and linear filtering within
//! a level, the level of detail and the choice and blend of mipmap levels.

use super::cube_face;
use super::{Dims, Filter, Image, Texture, Wrap};

/// The texel coordinate along one axis of `n` texels for coordinate `s` under `wrap`, before
/// nearest or linear filtering picks texels: u = n·s after the wrap's clamping.
#[inline(always)]
fn wrapped_u(s: f32, n: u32, wrap: Wrap) -> f32 {
    let nf = n as f32;
    match wrap {
        Wrap::Repeat | Wrap::MirroredRepeat => nf * s,
        Wrap::Clamp => nf * s.clamp(0.0, 1.0),
        Wrap::ClampToEdge => nf * s.clamp(0.5 / nf, 1.0 - 0.5 / nf),
        Wrap::ClampToBorder => nf * s.clamp(-0.5 / nf, 1.0 + 0.5 / nf),
    }
}

/// ⌊x⌋ for |x| up to 2⁴⁸ (beyond, x is clamped there; NaN gives 0), without a call to libm's
/// floorf.
#[inline(always)]
fn floor_i(x: f32) -> i64 {
    let x = x.clamp(-2.8e14, 2.8e14);
    let i = x as i64;
    i - i64::from((i as f32) > x)
}

/// `i` mod `n` in [0, n) (a mask for the power-of-two sizes OpenGL 1.3 has).
#[inline(always)]
fn modulo(i: i64, n: i64) -> i64 {
    if n & (n - 1) == 0 {
        i & (n - 1)
    } else {
        i.rem_euclid(n)
    }
}

/// Texel index `i` along an axis of `n` under `wrap`: `None` for the border.
#[inline(always)]
fn index(i: i64, n: u32, wrap: Wrap) -> Option<i64> {
    let n = i64::from(n);
    match wrap {
        Wrap::Repeat => Some(modulo(i, n)),
        Wrap::MirroredRepeat => {
            let m = modulo(i, 2 * n);
            Some(if m < n { m } else { 2 * n - 1 - m })
        }
        Wrap::ClampToEdge => Some(i.clamp(0, n - 1)),
        Wrap::Clamp | Wrap::ClampToBorder => (0..n).contains(&i).then_some(i),
    }
}

impl Texture {
    /// The texel colour at coordinates `str` with level of detail `lambda` (log₂ of the scale
    /// factor, before the LOD clamp). An incomplete texture samples as if texturing were off:
    /// `None`.
    pub fn sample(&self, str: [f32; 3], lambda: f32) -> Option<[f32; 4]> {
        self.is_complete()
            .then(|| self.sample_complete(str, lambda))
    }

    /// [`Texture::sample`] of a texture known to be complete (the pipeline checks once per
    /// draw, not per fragment).
    pub(crate) fn sample_complete(&self, str: [f32; 3], lambda: f32) -> [f32; 4] {
        if self.dims == Dims::Cube {
            let (face, [s, t]) = cube_face(str);
            return self.sample_images(Dims::Two, face, [s, t, 0.0], lambda);
        }
        self.sample_images(self.dims, 0, str, lambda)
    }

    /// Sampling of face `face`'s levels as a texture of `dims`.
    #[inline(always)]
    fn sample_images(&self, dims: Dims, face: usize, str: [f32; 3], lambda: f32) -> [f32; 4] {
        let p = &self.params;
        let lambda = lambda.clamp(p.lod.0, p.lod.1);
        let c = if p.mag_filter == Filter::Linear
            && matches!(
                p.min_filter,
                Filter::NearestMipmapNearest | Filter::NearestMipmapLinear
            ) {
            0.5
        } else {
            0.0
        };
        let base = p.levels.0;
        let level = |d: u32| self.image(d, face).expect("complete");
        if lambda <= c || lambda.is_nan() {
            return self.filtered(dims, level(base), str, p.mag_filter);
        }
        let within = p.min_filter.within_level();
        let q = self.last_level();
        let at = base as f32 + lambda;
        match p.min_filter {
            Filter::Nearest | Filter::Linear => self.filtered(dims, level(base), str, p.min_filter),
            Filter::NearestMipmapNearest | Filter::LinearMipmapNearest => {
                let d = if lambda <= 0.5 {
                    base
                } else if at <= q as f32 + 0.5 {
                    (-floor_i(-(at + 0.5)) as u32)
                        .saturating_sub(1)
                        .clamp(base, q)
                } else {
                    q
                };
                self.filtered(dims, level(d), str, within)
            }
            Filter::NearestMipmapLinear | Filter::LinearMipmapLinear => {
                if at >= q as f32 {
                    self.filtered(dims, level(q), str, within)
                } else {
                    let d1 = floor_i(at) as u32;
                    let f = at - d1 as f32;
                    let t1 = self.filtered(dims, level(d1), str, within);
                    let t2 = self.filtered(dims, level(d1 + 1), str, within);
                    let mut out = [0.0f32; 4];
                    for k in 0..4 {
                        out[k] = (1.0 - f) * t1[k] + f * t2[k];
                    }
                    out
                }
            }
        }
    }

    /// `img` sampled at `str` by `filter` (Nearest or Linear) as an image of `dims`.
    #[inline]
    fn filtered(&self, dims: Dims, img: &Image, str: [f32; 3], filter: Filter) -> [f32; 4] {
        if dims == Dims::Two {
            return self.filtered_2d(img, str[0], str[1], filter);
        }
        self.filtered_any(dims, img, str, filter)
    }

    /// The texel of nearest filtering along an axis of `n` at texel coordinate `u`: ⌊u⌋,
    /// except that u = n exactly under a clamping mode falls in the last texel.
    #[inline(always)]
    fn nearest(u: f32, n: u32, wrap: Wrap) -> i64 {
        let i = floor_i(u);
        let repeats = matches!(wrap, Wrap::Repeat | Wrap::MirroredRepeat);
        if !repeats && i == i64::from(n) && u == n as f32 {
            i - 1
        } else {
            i
        }
    }

    /// [`Texture::filtered`] of a 2D texture: the same rules, without the loops over axes.
    #[inline(always)]
    fn filtered_2d(&self, img: &Image, s: f32, t: f32, filter: Filter) -> [f32; 4] {
        let p = &self.params;
        let (w, h) = (img.width, img.height);
        if filter == Filter::Linear && p.wrap[0] == Wrap::Repeat && p.wrap[1] == Wrap::Repeat {
            return repeated_bilinear(img, s, t);
        }
        let (u, v) = (wrapped_u(s, w, p.wrap[0]), wrapped_u(t, h, p.wrap[1]));
        let row = i64::from(w);
        // The border colour only where a texel lies beyond the image: no work per sample.
        let fetch = |i: Option<i64>, j: Option<i64>| match (i, j) {
            (Some(i), Some(j)) => img.texels[(j * row + i) as usize],
            _ => img.base.select(p.border),
        };
        if filter == Filter::Nearest {
            let i = index(Self::nearest(u, w, p.wrap[0]), w, p.wrap[0]);
            let j = index(Self::nearest(v, h, p.wrap[1]), h, p.wrap[1]);
            return fetch(i, j);
        }
        let (x, y) = (u - 0.5, v - 0.5);
        let (i0, j0) = (floor_i(x), floor_i(y));
        let (a, b) = (x - i0 as f32, y - j0 as f32);
        let (i0, i1) = (index(i0, w, p.wrap[0]), index(i0 + 1, w, p.wrap[0]));
        let (j0, j1) = (index(j0, h, p.wrap[1]), index(j0 + 1, h, p.wrap[1]));
        bilinear(
            [a, b],
            [fetch(i0, j0), fetch(i1, j0), fetch(i0, j1), fetch(i1, j1)],
        )
    }

    /// [`Texture::filtered`] for any number of coordinates.
    fn filtered_any(&self, dims: Dims, img: &Image, str: [f32; 3], filter: Filter) -> [f32; 4] {
        let p = &self.params;
        let axes = dims.coordinates();
        let sizes = [img.width, img.height, img.depth];
        let mut u = [0.0f32; 3];
        for a in 0..axes {
            u[a] = wrapped_u(str[a], sizes[a], p.wrap[a]);
        }
        let fetch = |ijk: [i64; 3]| -> [f32; 4] {
            let mut at = [0i64; 3];
            for a in 0..3 {
                if a >= axes {
                    at[a] = 0;
                    continue;
                }
                match index(ijk[a], sizes[a], p.wrap[a]) {
                    Some(i) => at[a] = i,
                    None => return img.base.select(p.border),
                }
            }
            img.texel(at[0], at[1], at[2])
        };
        if filter == Filter::Nearest {
            let mut ijk = [0i64; 3];
            for a in 0..axes {
                // s = 1 exactly, clamped, falls in the last texel (REPEAT wraps it to 0).
                ijk[a] = Self::nearest(u[a], sizes[a], p.wrap[a]);
            }
            return fetch(ijk);
        }
        // Linear: the texels around u − ½ on each axis, weighted.
        let mut lo = [0i64; 3];
        let mut frac = [0.0f32; 3];
        for a in 0..axes {
            let x = u[a] - 0.5;
            lo[a] = floor_i(x);
            frac[a] = x - lo[a] as f32;
        }
        let mut out = [0.0f32; 4];
        let corners = 1usize << axes;
        for corner in 0..corners {
            let mut ijk = lo;
            let mut weight = 1.0f32;
            for a in 0..axes {
                let up = (corner >> a) & 1 == 1;
                ijk[a] += i64::from(up);
                weight *= if up { frac[a] } else { 1.0 - frac[a] };
            }
            let t = fetch(ijk);
            for k in 0..4 {
                out[k] += weight * t[k];
            }
        }
        out
    }
}

/// The four texels `[t00, t10, t01, t11]` around a sample weighted by its fractions `[a, b]`
/// along s and t.
#[inline(always)]
fn bilinear([a, b]: [f32; 2], [t00, t10, t01, t11]: [[f32; 4]; 4]) -> [f32; 4] {
    let (w00, w10, w01, w11) = ((1.0 - a) * (1.0 - b), a * (1.0 - b), (1.0 - a) * b, a * b);
    let mut out = [0.0f32; 4];
    for k in 0..4 {
        out[k] = w00 * t00[k] + w10 * t10[k] + w01 * t01[k] + w11 * t11[k];
    }
    out
}

/// Linear filtering of a 2D image under GL_REPEAT on both axes — the common case, with no
/// border and no per-texel test of the wrap modes: the general path's arithmetic exactly.
#[inline(always)]
fn repeated_bilinear(img: &Image, s: f32, t: f32) -> [f32; 4] {
    let (w, h) = (i64::from(img.width), i64::from(img.height));
    let (x, y) = (img.width as f32 * s - 0.5, img.height as f32 * t - 0.5);
    let (i0, j0) = (floor_i(x), floor_i(y));
    let (a, b) = (x - i0 as f32, y - j0 as f32);
    let (i0, i1) = (modulo(i0, w), modulo(i0 + 1, w));
    let (j0, j1) = (modulo(j0, h) * w, modulo(j0 + 1, h) * w);
    let at = |i: i64, j: i64| img.texels[(j + i) as usize];
    bilinear([a, b], [at(i0, j0), at(i1, j0), at(i0, j1), at(i1, j1)])
}

/// The level of detail λ = log₂ ρ of a fragment whose texel coordinates (u, v, w) change by
/// `dx` per pixel step in x and `dy` per step in y.
pub fn lambda(dx: [f32; 3], dy: [f32; 3]) -> f32 {
    let len = |d: [f32; 3]| (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
    len(dx).max(len(dy)).log2()
}
