//! Lines and points in window coordinates (OpenGL 1.5 §3.3–3.4): width-1 lines between the
//! pixels that hold their endpoints, half-open (a segment's last pixel is the next one's
//! first), which is what the diamond-exit rule gives for endpoints at pixel centres; wider lines
//! replicate each fragment across the minor axis (the raster module's pixel replication);
//! stipples count fragments with [`LineStipple`]; smooth lines take the exact area coverage of
//! [`crate::raster::smooth`] as alpha. Points are squares of the rounded size (centred as §3.3.1 says), or discs
//! with coverage when smooth.

use super::fragment::{Ops, Target};
use crate::canvas::Pixel;
use crate::light::Rgba;
use crate::raster::line::Midpoint;
use crate::raster::smooth::smooth_line;
use crate::raster::style::LineStipple;

/// An endpoint: window position and colour.
#[derive(Clone, Copy, Debug)]
pub(crate) struct LinePoint {
    pub(crate) x: f64,
    pub(crate) y: f64,
    pub(crate) z: f64,
    pub(crate) color: Rgba,
}

fn mix(a: Rgba, b: Rgba, t: f32) -> Rgba {
    std::array::from_fn(|i| a[i] + (b[i] - a[i]) * t)
}

fn finite(p: &LinePoint) -> bool {
    p.x.abs() < 1e7 && p.y.abs() < 1e7 && p.z.is_finite()
}

/// The pixels a non-smooth segment's endpoints fall in.
fn end_pixels(a: &LinePoint, b: &LinePoint) -> (Pixel, Pixel) {
    (
        Pixel::new(a.x.floor() as i32, a.y.floor() as i32),
        Pixel::new(b.x.floor() as i32, b.y.floor() as i32),
    )
}

/// How many fragments the segment has along its major axis (its share of the stipple counter).
pub(crate) fn fragment_count(a: &LinePoint, b: &LinePoint) -> u64 {
    if !(finite(a) && finite(b)) {
        return 0;
    }
    let (p0, p1) = end_pixels(a, b);
    (i64::from(p1.x) - i64::from(p0.x))
        .abs()
        .max((i64::from(p1.y) - i64::from(p0.y)).abs()) as u64
}

/// Draws a line segment; `counter` is the stipple counter, carried across a strip's segments.
#[allow(clippy::too_many_arguments)]
pub(crate) fn line<const DEPTH: bool, const BLEND: bool>(
    a: LinePoint,
    b: LinePoint,
    flat: Option<Rgba>,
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
    let color_at = |t: f32| flat.unwrap_or_else(|| mix(a.color, b.color, t));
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
            let z = (a.z + (b.z - a.z) * t) as f32;
            if target.owns(c.pixel.x, c.pixel.y) {
                target.fragment::<DEPTH, BLEND>(ops, c.pixel.x, c.pixel.y, z, col);
            }
        }
        return;
    }
    let (p0, p1) = (
        Pixel::new(a.x.floor() as i32, a.y.floor() as i32),
        Pixel::new(b.x.floor() as i32, b.y.floor() as i32),
    );
    let n = (i64::from(p1.x) - i64::from(p0.x))
        .abs()
        .max((i64::from(p1.y) - i64::from(p0.y)).abs());
    let x_major = (p1.x - p0.x).abs() >= (p1.y - p0.y).abs();
    let w = width.round().max(1.0) as i32;
    let (lo, hi) = (-((w - 1) / 2), w / 2);
    for (k, p) in Midpoint::new(p0, p1).take(n as usize).enumerate() {
        let s = *counter;
        *counter += 1;
        if stipple.is_some_and(|st| !st.is_on(s)) {
            continue;
        }
        let t = if n > 0 { k as f32 / n as f32 } else { 0.0 };
        let (col, z) = (color_at(t), (a.z + (b.z - a.z) * f64::from(t)) as f32);
        for o in lo..=hi {
            let (x, y) = if x_major {
                (p.x, p.y + o)
            } else {
                (p.x + o, p.y)
            };
            if target.owns(x, y) {
                target.fragment::<DEPTH, BLEND>(ops, x, y, z, col);
            }
        }
    }
}

/// Draws a point of `size` pixels.
pub(crate) fn point<const DEPTH: bool, const BLEND: bool>(
    p: LinePoint,
    size: f32,
    smooth: bool,
    ops: &Ops,
    target: &mut Target,
) {
    if !finite(&p) {
        return;
    }
    let z = p.z as f32;
    if smooth {
        let r = f64::from(size.max(0.01)) / 2.0;
        for y in (p.y - r - 1.0).floor() as i32..=(p.y + r + 1.0).ceil() as i32 {
            for x in (p.x - r - 1.0).floor() as i32..=(p.x + r + 1.0).ceil() as i32 {
                let d = (f64::from(x) + 0.5 - p.x).hypot(f64::from(y) + 0.5 - p.y);
                let cover = (r + 0.5 - d).clamp(0.0, 1.0) as f32;
                if cover > 0.0 && target.owns(x, y) {
                    let mut c = p.color;
                    c[3] *= cover;
                    target.fragment::<DEPTH, BLEND>(ops, x, y, z, c);
                }
            }
        }
        return;
    }
    // OpenGL 1.5 §3.3.1: an odd size centres the square on the pixel holding the point, an
    // even one on the pixel corner nearest to it.
    let s = size.round().max(1.0) as i32;
    let first = |c: f64| {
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
                target.fragment::<DEPTH, BLEND>(ops, x, y, z, p.color);
            }
        }
    }
}
