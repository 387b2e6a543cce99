//! Triangle rasterization by edge functions (OpenGL 1.5 §3.5.1).
//!
//! Window x and y are snapped to 1/256 pixel ([`SUBPIXEL`]); each edge a → b has the integer
//! edge function E(P) = (x_b − x_a)(y_P − y_a) − (y_b − y_a)(x_P − x_a), positive inside a
//! counter-clockwise triangle, stepped incrementally from pixel centre to pixel centre. A
//! pixel centre exactly on an edge belongs to the triangle when the edge is a left edge (going
//! down) or a bottom edge (horizontal, going right) — the course's rule for filled areas
//! (slide 84), so triangles that share an edge share no pixel and leave no gap.
//!
//! The barycentric weights λᵢ = Eᵢ/A (A the doubled area) interpolate window depth linearly and
//! every other attribute perspective-correctly: bᵢ = λᵢ/wᵢ / Σ λⱼ/wⱼ.

use super::fragment::{Ops, Target};
use crate::light::Rgba;

/// Sub-pixel bits of window x and y.
pub const SUBPIXEL_BITS: u32 = 8;
const SUBPIXEL: i64 = 1 << SUBPIXEL_BITS;
/// Window coordinates beyond ±2²⁴ pixels are not rasterized (they cannot come out of the clip
/// volume with a sane viewport, and their products would overflow).
const LIMIT: f64 = (1u64 << 24) as f64;

/// A vertex in window coordinates with 1/w for perspective correction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct WindowVertex {
    pub(crate) x: f64,
    pub(crate) y: f64,
    pub(crate) z: f64,
    pub(crate) inv_w: f64,
    /// The fog coordinate |z_eye|.
    pub(crate) fog: f32,
}

/// What colour a fragment gets, from its perspective-correct barycentric weights.
pub(crate) trait Shade {
    /// Whether the colour is an affine function of the weights (then it can be stepped).
    const LINEAR: bool;
    fn color(&self, b: [f32; 3]) -> Rgba;
    /// The colour at screen-linear weights `l` whose perspective-correct weights are `b` (a
    /// texture's level of detail needs both); most shades need only `b`.
    #[inline(always)]
    fn color_at(&self, _l: [f32; 3], b: [f32; 3]) -> Rgba {
        self.color(b)
    }
    /// For a linear shade, the change of colour for a change `db` of the weights.
    fn delta(&self, _db: [f32; 3]) -> Rgba {
        [0.0; 4]
    }
}

/// One colour (flat shading).
pub(crate) struct Flat(pub(crate) Rgba);

impl Shade for Flat {
    const LINEAR: bool = true;
    #[inline(always)]
    fn color(&self, _: [f32; 3]) -> Rgba {
        self.0
    }
}

/// Interpolated vertex colours (Gouraud), as c₀ + λ₁(c₁ − c₀) + λ₂(c₂ − c₀): exactly c₀ where
/// the corners agree (an alpha of exactly ½ stays ½ for glAlphaFunc).
pub(crate) struct Gouraud {
    base: Rgba,
    d1: Rgba,
    d2: Rgba,
}

impl Gouraud {
    /// The shade of a triangle with corner colours `c`.
    pub(crate) fn new(c: [Rgba; 3]) -> Gouraud {
        Gouraud {
            base: c[0],
            d1: std::array::from_fn(|i| c[1][i] - c[0][i]),
            d2: std::array::from_fn(|i| c[2][i] - c[0][i]),
        }
    }
}

impl Shade for Gouraud {
    const LINEAR: bool = true;
    #[inline(always)]
    fn color(&self, b: [f32; 3]) -> Rgba {
        std::array::from_fn(|i| self.base[i] + b[1] * self.d1[i] + b[2] * self.d2[i])
    }
    fn delta(&self, db: [f32; 3]) -> Rgba {
        std::array::from_fn(|i| db[1] * self.d1[i] + db[2] * self.d2[i])
    }
}

/// A shade with fog applied to its colours, the fog coordinate interpolated with the other
/// attributes.
pub(crate) struct Fogged<'a, S> {
    pub(crate) inner: &'a S,
    pub(crate) coord: [f32; 3],
    pub(crate) fog: &'a crate::pipeline::Fog,
}

impl<S: Shade> Shade for Fogged<'_, S> {
    const LINEAR: bool = false;
    #[inline(always)]
    fn color(&self, b: [f32; 3]) -> Rgba {
        self.color_at(b, b)
    }
    #[inline(always)]
    fn color_at(&self, l: [f32; 3], b: [f32; 3]) -> Rgba {
        let c = b[0] * self.coord[0] + b[1] * self.coord[1] + b[2] * self.coord[2];
        self.fog.apply(self.inner.color_at(l, b), c)
    }
}

/// The depth slopes ∂z/∂x and ∂z/∂y of the triangle's plane in window coordinates (zero for a
/// degenerate triangle).
pub(crate) fn depth_slopes(v: &[WindowVertex; 3]) -> (f64, f64) {
    let a = signed_area(v);
    if a == 0.0 || !a.is_finite() {
        return (0.0, 0.0);
    }
    let (x1, y1, z1) = (v[1].x - v[0].x, v[1].y - v[0].y, v[1].z - v[0].z);
    let (x2, y2, z2) = (v[2].x - v[0].x, v[2].y - v[0].y, v[2].z - v[0].z);
    ((z1 * y2 - z2 * y1) / a, (z2 * x1 - z1 * x2) / a)
}

/// The signed doubled area of the triangle in window coordinates (positive counter-clockwise).
pub(crate) fn signed_area(v: &[WindowVertex; 3]) -> f64 {
    (v[1].x - v[0].x) * (v[2].y - v[0].y) - (v[2].x - v[0].x) * (v[1].y - v[0].y)
}

/// `$body` with `$passes` bound to the depth test of `$ops` (incoming, stored), chosen once for
/// the fragments the body makes: its own closure for GL_LESS and GL_LEQUAL, the common ones, so
/// the comparison is inlined into the body's loop (written out once for each); the general
/// comparison otherwise, or when `$depth` (the depth test) is off.
macro_rules! with_depth_test {
    ($ops:expr, $depth:expr, |$passes:ident| $body:expr) => {
        match $ops.depth {
            super::state::Compare::Less if $depth => {
                let $passes = |a: f32, b: f32| a < b;
                $body
            }
            super::state::Compare::LessEqual if $depth => {
                let $passes = |a: f32, b: f32| a <= b;
                $body
            }
            _ => {
                let $passes = |a: f32, b: f32| $ops.depth.passes(a, b);
                $body
            }
        }
    };
}

/// Rasterizes one triangle into `target` (either winding).
pub(crate) fn rasterize<S: Shade, const DEPTH: bool, const BLEND: bool>(
    v: [WindowVertex; 3],
    shade: &S,
    ops: &Ops,
    target: &mut Target,
) {
    if !v
        .iter()
        .all(|p| p.x.abs() < LIMIT && p.y.abs() < LIMIT && p.z.is_finite() && p.inv_w.is_finite())
    {
        return;
    }
    // (|x|, |y| < 2²⁴: their multiples of 2⁸ round without checks)
    let fx = |p: &WindowVertex| {
        (
            crate::math::round_to_int(p.x * SUBPIXEL as f64),
            crate::math::round_to_int(p.y * SUBPIXEL as f64),
        )
    };
    let p = [fx(&v[0]), fx(&v[1]), fx(&v[2])];
    let signed = (p[1].0 - p[0].0) * (p[2].1 - p[0].1) - (p[2].0 - p[0].0) * (p[1].1 - p[0].1);
    if signed == 0 {
        return;
    }
    // A clockwise triangle is walked with its edge functions negated, which is the same as
    // walking its edges the other way round: λᵢ = Eᵢ/A stays vertex i's weight.
    let sign = signed.signum();
    let area = signed.abs();
    let (z, iw) = (v.map(|q| q.z), v.map(|q| q.inv_w));
    // The pixels whose centres can be inside, cut to the target.
    let min_x = p.iter().map(|q| q.0).min().unwrap();
    let max_x = p.iter().map(|q| q.0).max().unwrap();
    let min_y = p.iter().map(|q| q.1).min().unwrap();
    let max_y = p.iter().map(|q| q.1).max().unwrap();
    let half = SUBPIXEL / 2;
    let x_lo = ((min_x - half).div_euclid(SUBPIXEL) as i32).max(target.x0);
    let x_hi = ((max_x - half).div_euclid(SUBPIXEL) as i32 + 1).min(target.x1);
    let y_lo = ((min_y - half).div_euclid(SUBPIXEL) as i32).max(target.y0);
    let y_hi = ((max_y - half).div_euclid(SUBPIXEL) as i32 + 1).min(target.y1);
    if x_lo >= x_hi || y_lo >= y_hi {
        return;
    }
    // Edge i is opposite vertex i: from p[i + 1] to p[i + 2].
    let mut step_x = [0i64; 3];
    let mut step_y = [0i64; 3];
    let mut row_start = [0i64; 3];
    let mut bias = [0i64; 3];
    let (sx, sy) = (
        i64::from(x_lo) * SUBPIXEL + half,
        i64::from(y_lo) * SUBPIXEL + half,
    );
    for i in 0..3 {
        let (a, b) = (p[(i + 1) % 3], p[(i + 2) % 3]);
        let (dx, dy) = (sign * (b.0 - a.0), sign * (b.1 - a.1));
        step_x[i] = -dy * SUBPIXEL;
        step_y[i] = dx * SUBPIXEL;
        row_start[i] = dx * (sy - a.1) - dy * (sx - a.0);
        // Left (going down) and bottom (horizontal, going right) edges of the counter-clockwise
        // walk keep their pixels (tested without branches: which edges these are is random).
        let keeps = (dy < 0) | ((dy == 0) & (dx > 0));
        bias[i] = i64::from(!keeps);
    }
    let inv_area = 1.0 / area as f64;
    let iwf = iw.map(|v| v as f32);
    // Depth as z₀ + λ₁(z₁ − z₀) + λ₂(z₂ − z₀): exactly z₀ wherever the three are equal, so
    // coplanar primitives at one depth compare equal (GL_EQUAL, GL_LEQUAL) at every pixel.
    let (z0, dz1, dz2) = (z[0] as f32, (z[1] - z[0]) as f32, (z[2] - z[0]) as f32);
    // Equal 1/w (an orthographic projection): screen-space weights are already correct.
    let affine = iw[0] == iw[1] && iw[1] == iw[2];
    let dl_dx = step_x.map(|s| (s as f64 * inv_area) as f32);
    let width = i64::from(x_hi - x_lo);
    for y in y_lo..y_hi {
        // The pixels of this row where every biased edge function is ≥ 0: each edge bounds the
        // row on one side (or leaves it all in or all out), so only the span is visited.
        let (mut lo, mut hi) = (0i64, width - 1);
        if width <= 8 {
            // Narrow: every pixel of the row tested (cheaper than divisions), into a mask of
            // those inside (all three biased edge functions ≥ 0: their OR's sign bit clear),
            // without branches — a small triangle's rows start and end anywhere.
            let mut inside = 0u32;
            for k in 0..width {
                let e = |i: usize| row_start[i] - bias[i] + k * step_x[i];
                inside |= u32::from((e(0) | e(1) | e(2)) >= 0) << k;
            }
            // (the inside pixels are consecutive: the triangle is convex)
            if inside == 0 {
                hi = -1;
            } else {
                lo = i64::from(inside.trailing_zeros());
                hi = i64::from(31 - inside.leading_zeros());
            }
        } else {
            for i in 0..3 {
                let (e, sx) = (row_start[i] - bias[i], step_x[i]);
                if sx == 0 {
                    if e < 0 {
                        hi = -1;
                    }
                } else if sx > 0 {
                    lo = lo.max((-e).div_euclid(sx) + i64::from((-e).rem_euclid(sx) != 0));
                } else {
                    hi = hi.min(e.div_euclid(-sx));
                }
            }
        }
        if lo <= hi {
            let mut e = [0i64; 3];
            for i in 0..3 {
                e[i] = row_start[i] + lo * step_x[i];
            }
            let (first, last) = (x_lo + lo as i32, x_lo + hi as i32);
            if affine && S::LINEAR {
                // Colour and depth are affine in x along the span: start exactly, then step.
                let l = [
                    (e[0] as f64 * inv_area) as f32,
                    (e[1] as f64 * inv_area) as f32,
                    (e[2] as f64 * inv_area) as f32,
                ];
                let depth = z0 + l[1] * dz1 + l[2] * dz2;
                let color = shade.color(l);
                let dl = [dl_dx[0], dl_dx[1], dl_dx[2]];
                let step = (dl[1] * dz1 + dl[2] * dz2, shade.delta(dl));
                let start = target.index(first, y);
                let span = Span {
                    pixels: start..start + (last - first + 1) as usize,
                    first,
                    y,
                    depth,
                    color,
                    step,
                };
                with_depth_test!(ops, DEPTH, |passes| span
                    .run::<DEPTH, BLEND>(ops, target, passes))
            } else {
                // Each pixel's weights from its edge functions (perspective-correct where 1/w
                // differs).
                with_depth_test!(ops, DEPTH, |passes| {
                    for x in first..=last {
                        let l = [
                            (e[0] as f64 * inv_area) as f32,
                            (e[1] as f64 * inv_area) as f32,
                            (e[2] as f64 * inv_area) as f32,
                        ];
                        let depth = (z0 + l[1] * dz1 + l[2] * dz2).clamp(0.0, 1.0);
                        let b = if affine {
                            l
                        } else {
                            let q = [l[0] * iwf[0], l[1] * iwf[1], l[2] * iwf[2]];
                            let s = 1.0 / (q[0] + q[1] + q[2]);
                            [q[0] * s, q[1] * s, q[2] * s]
                        };
                        if target.stipple.as_ref().is_none_or(|s| s.is_set(x, y)) {
                            let (i, color) = (target.index(x, y), shade.color_at(l, b));
                            target.fragment_by::<DEPTH, BLEND>(ops, i, depth, color, passes);
                        }
                        for i in 0..3 {
                            e[i] += step_x[i];
                        }
                    }
                })
            }
        }
        for i in 0..3 {
            row_start[i] += step_y[i];
        }
    }
}

/// A span of an affine triangle whose colour is linear: its buffer indices, its first pixel's
/// x and its row, the depth and colour there, and their change per pixel.
struct Span {
    pixels: std::ops::Range<usize>,
    first: i32,
    y: i32,
    depth: f32,
    color: Rgba,
    step: (f32, Rgba),
}

impl Span {
    /// Runs the span's fragments with the depth test `depth_passes`: colour and depth start
    /// exactly and are stepped.
    #[inline(always)]
    fn run<const DEPTH: bool, const BLEND: bool>(
        self,
        ops: &Ops,
        target: &mut Target,
        depth_passes: impl Fn(f32, f32) -> bool + Copy,
    ) {
        let Span {
            pixels,
            first,
            y,
            mut depth,
            mut color,
            step: (dz, dc),
        } = self;
        let mut next = |target: &mut Target, i: usize, write: bool| {
            if write {
                let z = depth.clamp(0.0, 1.0);
                target.fragment_by::<DEPTH, BLEND>(ops, i, z, color, depth_passes);
            }
            depth += dz;
            for (c, d) in color.iter_mut().zip(dc) {
                *c += d;
            }
        };
        // The stipple tested outside the loop: without one, every pixel is written.
        match target.stipple {
            None => pixels.for_each(|i| next(target, i, true)),
            Some(st) => {
                for (i, x) in pixels.zip(first..) {
                    next(target, i, st.is_set(x, y));
                }
            }
        }
    }
}
