//! Lines and points in window coordinates (OpenGL 1.5 §3.3–3.4): a width-1 line has one
//! fragment for each pixel column (row) whose centre its major extent covers, half-open (a
//! segment's last pixel is the next one's first) — the diamond-exit rule sampled at pixel
//! centres; wider lines are offset by (w − 1)/2 and replicate each fragment across the minor
//! axis; stipples count fragments with [`LineStipple`]; smooth lines take the exact area
//! coverage of [`crate::raster::smooth`] as alpha. Points are squares of the rounded size
//! (centred as §3.3.1 says), or discs with coverage when smooth.

use super::fragment::{Ops, Target};
use crate::light::Rgba;
use crate::math::{ceil, floor, round};
use crate::raster::smooth::smooth_line;
use crate::raster::style::LineStipple;

/// An endpoint: window position and colour.
#[derive(Clone, Copy, Debug)]
pub(crate) struct LinePoint {
    pub(crate) x: f64,
    pub(crate) y: f64,
    pub(crate) z: f64,
    pub(crate) color: Rgba,
    /// The fog coordinate |z_eye|.
    pub(crate) fog: f32,
    /// 1/w_clip, for perspective-correct colours and fog.
    pub(crate) inv_w: f64,
}

fn mix(a: Rgba, b: Rgba, t: f32) -> Rgba {
    std::array::from_fn(|i| a[i] + (b[i] - a[i]) * t)
}

fn finite(p: &LinePoint) -> bool {
    p.x.abs() < 1e7 && p.y.abs() < 1e7 && p.z.is_finite()
}

/// A non-smooth segment's fragments: along the major axis, one for each pixel column (row)
/// whose centre lies in [start, end) — the diamond-exit rule of OpenGL 1.5 §3.4.1 sampled at
/// pixel centres — at the minor position the segment has there. A line of width w is first
/// offset by (w − 1)/2 in its minor direction, and each fragment becomes a column (row) of w
/// going back up (right), as §3.4.2 says.
#[derive(Clone, Copy, Debug)]
struct Span {
    x_major: bool,
    /// First major pixel, and +1 or −1 towards the end.
    first: i64,
    step: i64,
    /// Number of fragments.
    n: i64,
    /// The minor coordinate and the parameter t at the first fragment's centre, and their
    /// changes per fragment.
    s_first: f64,
    ds: f64,
    t_first: f64,
    dt: f64,
}

impl Span {
    fn new(a: &LinePoint, b: &LinePoint, width: i32) -> Span {
        // Window positions snap to the triangles' 1/256-pixel grid, so that a segment through
        // a pixel boundary is exactly on it (and takes the lower pixel, as llvmpipe does)
        // rather than a rounding error to either side.
        let grid = f64::from(1u32 << super::SUBPIXEL_BITS);
        let snap = |v: f64| round(v * grid) / grid;
        let ((ax, ay), (bx, by)) = ((snap(a.x), snap(a.y)), (snap(b.x), snap(b.y)));
        let x_major = (bx - ax).abs() >= (by - ay).abs();
        let shift = f64::from(width - 1) / 2.0;
        let ((m0, s0), (m1, s1)) = if x_major {
            ((ax, ay - shift), (bx, by - shift))
        } else {
            ((ay, ax - shift), (by, bx - shift))
        };
        let (mut first, step, mut n) = if m1 >= m0 {
            let first = ceil(m0 - 0.5) as i64;
            (first, 1, ceil(m1 - 0.5) as i64 - first)
        } else {
            let first = floor(m0 - 0.5) as i64;
            (first, -1, first - floor(m1 - 0.5) as i64)
        };
        let length = m1 - m0;
        let (slope, per_t) = if length != 0.0 {
            ((s1 - s0) / length, 1.0 / length)
        } else {
            (0.0, 0.0)
        };
        // The diamond-exit corrections at the ends: a start point inside the diamond of its
        // pixel makes that pixel a fragment (the segment leaves it) even where its centre is
        // behind the start; an end point inside the last pixel's diamond takes that fragment
        // away (the segment never leaves it).
        // The test is on the segment itself, before the width offset (as llvmpipe does it).
        let in_diamond = |major: i64, minor: f64, m: f64, s: f64| {
            let (minor, s) = (minor + shift, s + shift);
            (major as f64 + 0.5 - m).abs() + ((ceil(minor) - 1.0) + 0.5 - s).abs() < 0.5
        };
        if in_diamond(first - step, s0, m0, s0) && floor(m0) as i64 == first - step {
            first -= step;
            n += 1;
        }
        let minor_at = |major: i64| s0 + slope * (major as f64 + 0.5 - m0);
        let last = first + step * (n - 1);
        if n > 0 && in_diamond(last, minor_at(last), m1, s1) {
            n -= 1;
        }
        let d = first as f64 + 0.5 - m0;
        let step_f = step as f64;
        Span {
            x_major,
            first,
            step,
            n: n.max(0),
            s_first: s0 + slope * d,
            ds: slope * step_f,
            t_first: d * per_t,
            dt: per_t * step_f,
        }
    }

    /// The fragments (a range of k) that may fall in [x0, x1) × [y0, y1) — a band of rows, the
    /// window and the scissor box — for a line `w` wide: the major coordinate exactly, the
    /// minor one with a pixel to spare (each fragment is still tested). So a band draws its
    /// share of a long line, not all of it.
    fn within(&self, w: i32, (x0, x1): (i32, i32), (y0, y1): (i32, i32)) -> std::ops::Range<i64> {
        let ((lo, hi), (minor_lo, minor_hi)) = if self.x_major {
            ((x0, x1), (y0, y1))
        } else {
            ((y0, y1), (x0, x1))
        };
        let (lo, hi) = (i64::from(lo), i64::from(hi));
        // The major coordinate first + step·k in [lo, hi).
        let (mut k0, mut k1) = if self.step > 0 {
            (lo - self.first, hi - self.first)
        } else {
            (self.first - hi + 1, self.first - lo + 1)
        };
        // The minor coordinate ⌈s_first + ds·k⌉ − 1 .. + w − 1 meeting [minor_lo, minor_hi):
        // s_first + ds·k in [minor_lo − w − 1, minor_hi + 1].
        let (s_lo, s_hi) = (
            f64::from(minor_lo) - f64::from(w) - 1.0,
            f64::from(minor_hi) + 1.0,
        );
        if self.ds == 0.0 {
            if !(s_lo..=s_hi).contains(&self.s_first) {
                return 0..0;
            }
        } else {
            let (a, b) = (
                (s_lo - self.s_first) / self.ds,
                (s_hi - self.s_first) / self.ds,
            );
            let (a, b) = if a <= b { (a, b) } else { (b, a) };
            let clamp = |v: f64| v.clamp(-1e15, 1e15) as i64;
            k0 = k0.max(clamp(floor(a)) - 1);
            k1 = k1.min(clamp(ceil(b)) + 2);
        }
        k0.max(0)..k1.min(self.n).max(k0.max(0))
    }

    /// The k-th fragment's pixel (its column's or row's first) and parameter t along the segment.
    #[inline]
    fn fragment(&self, k: i64) -> (i32, i32, f32) {
        let major = (self.first + self.step * k) as i32;
        let kf = k as f64;
        let minor = (ceil(self.s_first + self.ds * kf) - 1.0) as i32;
        let t = (self.t_first + self.dt * kf).clamp(0.0, 1.0) as f32;
        if self.x_major {
            (major, minor, t)
        } else {
            (minor, major, t)
        }
    }
}

/// How many fragments the segment has along its major axis (its share of the stipple counter).
pub(crate) fn fragment_count(a: &LinePoint, b: &LinePoint, width: f32) -> u64 {
    if !(finite(a) && finite(b)) {
        return 0;
    }
    Span::new(a, b, width.round().max(1.0) as i32).n as u64
}

/// Draws a line segment; `counter` is the stipple counter, carried across a strip's segments;
/// `texture(t, colour)` is the texturing at the window parameter t (before fog; the identity
/// for an untextured draw).
#[allow(clippy::too_many_arguments)]
pub(crate) fn line<const DEPTH: bool, const BLEND: bool>(
    a: LinePoint,
    b: LinePoint,
    flat: Option<Rgba>,
    texture: impl Fn(f32, Rgba) -> Rgba,
    width: f32,
    smooth: bool,
    stipple: Option<LineStipple>,
    counter: &mut u64,
    ops: &Ops,
    target: &mut Target,
) {
    if !(finite(&a) && finite(&b)) {
        return;
    }
    // Colour and fog vary perspective-correctly along the segment: the window parameter t
    // becomes t/w_b / ((1 − t)/w_a + t/w_b). Depth varies linearly in t.
    let (wa, wb) = (a.inv_w as f32, b.inv_w as f32);
    let perspective = |t: f32| {
        if wa == wb {
            return t;
        }
        let (p, q) = ((1.0 - t) * wa, t * wb);
        if p + q > 0.0 {
            q / (p + q)
        } else {
            t
        }
    };
    // The fragment colour at t, fogged when fog is on.
    let color_at = |t: f32| {
        let c = texture(
            t,
            flat.unwrap_or_else(|| mix(a.color, b.color, perspective(t))),
        );
        match &ops.fog {
            None => c,
            Some(f) => f.apply(c, a.fog + (b.fog - a.fog) * perspective(t)),
        }
    };
    if smooth {
        // The coverage module's pixel (x, y) is the unit square about the grid point (x, y);
        // window pixel (x, y) is the square about (x + ½, y + ½): shift by half a pixel.
        let Ok(cover) = smooth_line(
            (a.x - 0.5, a.y - 0.5),
            (b.x - 0.5, b.y - 0.5),
            f64::from(width.max(0.01)),
        ) else {
            return;
        };
        let (dx, dy) = (b.x - a.x, b.y - a.y);
        let len2 = (dx * dx + dy * dy).max(1e-12);
        for c in cover {
            let (cx, cy) = (f64::from(c.pixel.x) + 0.5, f64::from(c.pixel.y) + 0.5);
            let t = (((cx - a.x) * dx + (cy - a.y) * dy) / len2).clamp(0.0, 1.0);
            let mut col = color_at(t as f32);
            col[3] *= c.coverage as f32;
            let z = ((a.z + (b.z - a.z) * t) as f32).clamp(0.0, 1.0);
            if target.owns(c.pixel.x, c.pixel.y) {
                target.fragment::<DEPTH, BLEND>(ops, c.pixel.x, c.pixel.y, z, col);
            }
        }
        return;
    }
    let w = width.round().max(1.0) as i32;
    let span = Span::new(&a, &b, w);
    let z = (a.z, b.z);
    if wa == wb && ops.fog.is_none() {
        // The common case (no perspective, no fog): colours linear in t.
        let linear = |t: f32| texture(t, flat.unwrap_or_else(|| mix(a.color, b.color, t)));
        fragments::<DEPTH, BLEND>(&span, w, z, linear, stipple, counter, ops, target);
    } else {
        fragments::<DEPTH, BLEND>(&span, w, z, color_at, stipple, counter, ops, target);
    }
}

/// The fragments of a non-smooth segment: `span`'s, each a column (row) of `w`, depth linear
/// between `z.0` and `z.1`, coloured by `color_at(t)`.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn fragments<const DEPTH: bool, const BLEND: bool>(
    span: &Span,
    w: i32,
    z: (f64, f64),
    color_at: impl Fn(f32) -> Rgba,
    stipple: Option<LineStipple>,
    counter: &mut u64,
    ops: &Ops,
    target: &mut Target,
) {
    // The stipple counter counts every fragment of the segment, those of other bands too.
    let base = *counter;
    *counter += span.n.max(0) as u64;
    for k in span.within(w, (target.x0, target.x1), (target.y0, target.y1)) {
        if stipple.is_some_and(|st| !st.is_on(base + k as u64)) {
            continue;
        }
        let (px, py, t) = span.fragment(k);
        let col = color_at(t);
        let depth = ((z.0 + (z.1 - z.0) * f64::from(t)) as f32).clamp(0.0, 1.0);
        for o in 0..w {
            let (x, y) = if span.x_major {
                (px, py.saturating_add(o))
            } else {
                (px.saturating_add(o), py)
            };
            if target.owns(x, y) {
                target.fragment::<DEPTH, BLEND>(ops, x, y, depth, col);
            }
        }
    }
}

/// Draws a point of `size` pixels, its colour textured by `texture` (before fog).
pub(crate) fn point<const DEPTH: bool, const BLEND: bool>(
    p: LinePoint,
    texture: impl Fn(Rgba) -> Rgba,
    size: f32,
    smooth: bool,
    ops: &Ops,
    target: &mut Target,
) {
    if !finite(&p) {
        return;
    }
    let z = (p.z as f32).clamp(0.0, 1.0);
    let color = ops.fogged(texture(p.color), p.fog);
    if smooth {
        let r = f64::from(size.max(0.01)) / 2.0;
        for y in (p.y - r - 1.0).floor() as i32..=(p.y + r + 1.0).ceil() as i32 {
            for x in (p.x - r - 1.0).floor() as i32..=(p.x + r + 1.0).ceil() as i32 {
                let d = (f64::from(x) + 0.5 - p.x).hypot(f64::from(y) + 0.5 - p.y);
                let cover = (r + 0.5 - d).clamp(0.0, 1.0) as f32;
                if cover > 0.0 && target.owns(x, y) {
                    let mut c = color;
                    c[3] *= cover;
                    target.fragment::<DEPTH, BLEND>(ops, x, y, z, c);
                }
            }
        }
        return;
    }
    // OpenGL 1.5 §3.3.1: an odd size centres the square on the pixel holding the point, an
    // even one on the pixel corner nearest to it. The position is first snapped to the
    // triangles' 1/256-pixel grid, so a point at an integer coordinate that the transform left a
    // rounding error below it still lands on the pixel it names (as llvmpipe's does).
    let s = size.round().max(1.0) as i32;
    let grid = f64::from(1u32 << super::SUBPIXEL_BITS);
    let first = |c: f64| {
        let c = (c * grid).round() / grid;
        if s % 2 == 1 {
            c.floor() as i32 - (s - 1) / 2
        } else {
            (c + 0.5).floor() as i32 - s / 2
        }
    };
    let (x0, y0) = (first(p.x), first(p.y));
    for y in y0..y0.saturating_add(s) {
        for x in x0..x0.saturating_add(s) {
            if target.owns(x, y) {
                target.fragment::<DEPTH, BLEND>(ops, x, y, z, color);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `Span::within` leaves out no fragment that falls in the box: checked against every
    /// fragment of random segments, widths and boxes.
    #[test]
    fn within_keeps_every_fragment_in_the_box() {
        let mut r = 7u64;
        let mut rnd = |scale: f64| {
            r = r
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (r >> 11) as f64 / (1u64 << 53) as f64 * scale
        };
        let point = |x, y| LinePoint {
            x,
            y,
            z: 0.0,
            color: [1.0; 4],
            fog: 0.0,
            inv_w: 1.0,
        };
        let mut kept = 0;
        for case in 0..3000 {
            let a = point(rnd(300.0) - 50.0, rnd(300.0) - 50.0);
            // Some horizontal and vertical ones too.
            let b = match case % 5 {
                0 => point(rnd(300.0) - 50.0, a.y),
                1 => point(a.x, rnd(300.0) - 50.0),
                _ => point(rnd(300.0) - 50.0, rnd(300.0) - 50.0),
            };
            let w = 1 + case % 4;
            let span = Span::new(&a, &b, w);
            let x0 = rnd(200.0) as i32;
            let y0 = rnd(200.0) as i32;
            let (x1, y1) = (x0 + 1 + rnd(60.0) as i32, y0 + 1 + rnd(8.0) as i32);
            let range = span.within(w, (x0, x1), (y0, y1));
            for k in 0..span.n {
                let (px, py, _) = span.fragment(k);
                let inside = (0..w).any(|o| {
                    let (x, y) = if span.x_major {
                        (px, py + o)
                    } else {
                        (px + o, py)
                    };
                    (x0..x1).contains(&x) && (y0..y1).contains(&y)
                });
                if inside {
                    kept += 1;
                    assert!(range.contains(&k), "case {case}: k {k} outside {range:?}");
                }
            }
        }
        assert!(kept > 1000, "{kept}");
    }
}
