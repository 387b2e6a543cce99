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
        let images = Images {
            texture: self,
            dims,
            face,
            str,
        };
        choose_levels(&self.params, || self.last_level(), lambda, &images)
    }

    /// [`Texture::sample_complete`] of a 2D texture under GL_REPEAT on s and t whose reachable
    /// levels have power-of-two sizes, with those levels prepared by [`Texture::repeat_2d`]:
    /// the same arithmetic, bit for bit, without the per-sample tests of the general path.
    #[inline]
    pub(crate) fn sample_repeat_2d(
        &self,
        plan: &Repeat2d,
        s: f32,
        t: f32,
        lambda: f32,
    ) -> [f32; 4] {
        let levels = RepeatLevels {
            texture: self,
            plan,
            s,
            t,
        };
        choose_levels(&self.params, || plan.last, lambda, &levels)
    }

    /// The preparation of [`Texture::sample_repeat_2d`], for a complete 2D texture under
    /// GL_REPEAT on s and t whose reachable levels are all powers of two on both axes; `None`
    /// for any other texture (which samples by [`Texture::sample_complete`]).
    pub(crate) fn repeat_2d(&self) -> Option<Repeat2d> {
        let p = &self.params;
        if self.dims != Dims::Two || p.wrap[0] != Wrap::Repeat || p.wrap[1] != Wrap::Repeat {
            return None;
        }
        if !self.is_complete() {
            return None;
        }
        let (base, last) = (p.levels.0, self.last_level());
        let reached = if p.min_filter.mipmapped() { last } else { base };
        let mut levels = vec![Level2d::default(); reached as usize + 1];
        for (d, level) in levels.iter_mut().enumerate().skip(base as usize) {
            let img = self.image(d as u32, 0)?;
            // (i32 texel indices: at most 2³⁰ texels)
            let pow2 = |n: u32| n.is_power_of_two() && n <= 1 << 15;
            if !pow2(img.width) || !pow2(img.height) || img.depth != 1 {
                return None;
            }
            *level = Level2d {
                size: [img.width as f32, img.height as f32],
                mask: [img.width as i32 - 1, img.height as i32 - 1],
            };
        }
        Some(Repeat2d { last, levels })
    }
}

/// A mipmap level as [`Texture::sample_repeat_2d`] addresses it.
#[derive(Clone, Copy, Debug, Default)]
struct Level2d {
    /// Width and height as floats (u = width · s).
    size: [f32; 2],
    /// Width − 1 and height − 1: i mod n for the power-of-two n.
    mask: [i32; 2],
}

/// What [`Texture::repeat_2d`] prepares: the last level q and each reachable level's sizes.
#[derive(Clone, Debug)]
pub(crate) struct Repeat2d {
    last: u32,
    levels: Vec<Level2d>,
}

/// How the levels of a texture are filtered, for the choice of levels ([`choose_levels`]).
trait Levels {
    /// Level `d` filtered by `filter` (Nearest or Linear).
    fn one(&self, d: u32, filter: Filter) -> [f32; 4];
    /// Levels `d` and `d + 1` filtered by `filter`.
    #[inline(always)]
    fn two(&self, d: u32, filter: Filter) -> ([f32; 4], [f32; 4]) {
        (self.one(d, filter), self.one(d + 1, filter))
    }
}

/// The texel colour at level of detail `lambda` (§3.8.8–3.8.9): magnification or
/// minification, and for minification the level or the two levels the filter takes and their
/// blend. `last` gives q, the last level.
#[inline(always)]
fn choose_levels<L: Levels>(
    p: &super::Params,
    last: impl Fn() -> u32,
    lambda: f32,
    levels: &L,
) -> [f32; 4] {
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
    if lambda <= c || lambda.is_nan() {
        return levels.one(base, p.mag_filter);
    }
    let within = p.min_filter.within_level();
    let q = last();
    let at = base as f32 + lambda;
    match p.min_filter {
        Filter::Nearest | Filter::Linear => levels.one(base, p.min_filter),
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
            levels.one(d, within)
        }
        Filter::NearestMipmapLinear | Filter::LinearMipmapLinear => {
            if at >= q as f32 {
                levels.one(q, within)
            } else {
                let d1 = floor_i(at) as u32;
                let f = at - d1 as f32;
                let (t1, t2) = levels.two(d1, within);
                let mut out = [0.0f32; 4];
                for k in 0..4 {
                    out[k] = (1.0 - f) * t1[k] + f * t2[k];
                }
                out
            }
        }
    }
}

/// The levels of face `face` of a texture sampled as `dims` at `str`: the general path.
struct Images<'a> {
    texture: &'a Texture,
    dims: Dims,
    face: usize,
    str: [f32; 3],
}

impl Levels for Images<'_> {
    #[inline(always)]
    fn one(&self, d: u32, filter: Filter) -> [f32; 4] {
        let img = self.texture.image(d, self.face).expect("complete");
        self.texture.filtered(self.dims, img, self.str, filter)
    }
}

/// The levels of a texture prepared by [`Texture::repeat_2d`], sampled at (s, t).
struct RepeatLevels<'a> {
    texture: &'a Texture,
    plan: &'a Repeat2d,
    s: f32,
    t: f32,
}

impl RepeatLevels<'_> {
    /// The texels of level `d` (of a 2D texture: `levels[d]`).
    #[inline(always)]
    fn texels(&self, d: u32) -> &[[f32; 4]] {
        match self.texture.levels.get(d as usize) {
            Some(Some(img)) => &img.texels,
            _ => unreachable!("a complete texture has its levels"),
        }
    }

    /// Row `j` (wrapped) of level `d`, whose width is `mask + 1`.
    #[inline(always)]
    fn row(&self, d: u32, j: i32) -> &[[f32; 4]] {
        let level = &self.plan.levels[d as usize];
        let width = level.mask[0] as usize + 1;
        let start = (j & level.mask[1]) as usize * width;
        &self.texels(d)[start..start + width]
    }

    /// Bilinear filtering of level `d` around the texel coordinates (x, y) = (u − ½, v − ½)
    /// whose floors are (i0, j0): the arithmetic of [`repeated_bilinear`].
    #[inline(always)]
    fn bilinear_at(&self, d: u32, [x, y]: [f32; 2], [i0, j0]: [i32; 2]) -> [f32; 4] {
        let wm = self.plan.levels[d as usize].mask[0];
        let (a, b) = (x - i0 as f32, y - j0 as f32);
        // (i & wm ≤ wm < the row's length: no further bounds checks)
        let (i0, i1) = ((i0 & wm) as usize, ((i0 + 1) & wm) as usize);
        let (r0, r1) = (self.row(d, j0), self.row(d, j0 + 1));
        bilinear([a, b], [r0[i0], r0[i1], r1[i0], r1[i1]])
    }

    /// (u − ½, v − ½) on level `d`.
    #[inline(always)]
    fn corner(&self, d: u32) -> [f32; 2] {
        let [w, h] = self.plan.levels[d as usize].size;
        [w * self.s - 0.5, h * self.t - 0.5]
    }
}

impl Levels for RepeatLevels<'_> {
    #[inline(always)]
    fn one(&self, d: u32, filter: Filter) -> [f32; 4] {
        let level = &self.plan.levels[d as usize];
        if filter == Filter::Nearest {
            // Nearest under REPEAT: ⌊u⌋ and ⌊v⌋ wrapped (no clamping rule applies).
            let [w, h] = level.size;
            let i = floor_i(w * self.s) as i32 & level.mask[0];
            return self.row(d, floor_i(h * self.t) as i32)[i as usize];
        }
        let [x, y] = self.corner(d);
        match floor4([x, y, x, y]) {
            Some([i, j, _, _]) => self.bilinear_at(d, [x, y], [i, j]),
            None => repeated_bilinear(self.texture.image(d, 0).expect("complete"), self.s, self.t),
        }
    }

    #[inline(always)]
    fn two(&self, d: u32, filter: Filter) -> ([f32; 4], [f32; 4]) {
        if filter == Filter::Nearest {
            return (self.one(d, filter), self.one(d + 1, filter));
        }
        let ([x1, y1], [x2, y2]) = (self.corner(d), self.corner(d + 1));
        match floor4([x1, y1, x2, y2]) {
            Some([i1, j1, i2, j2]) => (
                self.bilinear_at(d, [x1, y1], [i1, j1]),
                self.bilinear_at(d + 1, [x2, y2], [i2, j2]),
            ),
            None => (self.one(d, filter), self.one(d + 1, filter)),
        }
    }
}

/// ⌊x⌋ of four values of magnitude below 2³⁰ (where it equals [`floor_i`]'s); `None` if any
/// is larger or NaN. On x86-64 in one SSE2 vector: truncation, and one less where that rose.
#[inline(always)]
fn floor4(x: [f32; 4]) -> Option<[i32; 4]> {
    const LIMIT: f32 = (1u32 << 30) as f32;
    #[cfg(target_arch = "x86_64")]
    {
        use std::arch::x86_64::*;
        // SAFETY: SSE2 is part of x86-64's baseline, so these instructions exist on every
        // x86-64 processor; the one store writes the 16 bytes of a local [i32; 4].
        unsafe {
            let v = _mm_set_ps(x[3], x[2], x[1], x[0]);
            let magnitude = _mm_andnot_ps(_mm_set1_ps(-0.0), v);
            // false for NaN
            if _mm_movemask_ps(_mm_cmplt_ps(magnitude, _mm_set1_ps(LIMIT))) != 0b1111 {
                return None;
            }
            let i = _mm_cvttps_epi32(v);
            let rose = _mm_castps_si128(_mm_cmpgt_ps(_mm_cvtepi32_ps(i), v));
            let i = _mm_add_epi32(i, rose);
            let mut out = [0i32; 4];
            _mm_storeu_si128(out.as_mut_ptr().cast(), i);
            Some(out)
        }
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        if x.iter().all(|v| v.abs() < LIMIT) {
            Some(x.map(|v| floor_i(v) as i32))
        } else {
            None
        }
    }
}

impl Texture {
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
