//! Thick primitives (slides 123–133).
//!
//! - [`replicate`]: pixel replication — the midpoint line with each pixel repeated in its column
//!   (|m| ≤ 1) or row (|m| > 1), `w` pixels; fast, but the ends are horizontal or vertical and the
//!   thickness, measured across the line, shrinks by cos θ with the slope, and an even width is
//!   thicker on one side (slide 126).
//! - [`pen`]: the moving pen — a square or circular [`Brush`] stamped at every pixel of the thin
//!   line (slides 127–129); the square's thickness also depends on the slope, the circle's not.
//! - [`area`]: the line as a filled rectangle w wide (slides 130–131): the thickness does not
//!   depend on the slope. [`polyline`] joins such rectangles with miter, bevel or round joins and
//!   ends them with butt, square or round caps (slide 133's thick-segment approximation).
//!   (Thick circles and ellipses as the area between inner and outer boundaries are
//!   [`crate::raster::fill::ring_circle`] and [`crate::raster::fill::ring_ellipse`].)
//!
//! All of them yield spans without duplicates: what a method covers is merged row by row.

use std::collections::BTreeMap;

use super::fill::{EdgeTable, FillRule};
use super::line;
use crate::canvas::{Pixel, Span};
use crate::error::{Error, Result};

/// The offsets −⌊(w − 1)/2⌋ ..= ⌊w/2⌋ of a w-pixel run about its centre pixel: an even width is
/// one pixel thicker on the positive side (slide 126's "doubling does not work").
fn run(w: u32) -> std::ops::RangeInclusive<i32> {
    let w = w.max(1) as i32;
    -((w - 1) / 2)..=w / 2
}

/// Merges runs per row into disjoint spans, bottom row first.
#[derive(Default)]
struct RowUnion {
    rows: BTreeMap<i32, Vec<(i32, i32)>>,
}

impl RowUnion {
    fn add(&mut self, y: i32, x_start: i32, x_end: i32) {
        if x_start < x_end {
            self.rows.entry(y).or_default().push((x_start, x_end));
        }
    }

    fn spans(self) -> Vec<Span> {
        let mut out = Vec::new();
        for (y, mut runs) in self.rows {
            runs.sort_unstable();
            let mut current: Option<(i32, i32)> = None;
            for (a, b) in runs {
                match &mut current {
                    Some((_, end)) if a <= *end => *end = (*end).max(b),
                    _ => {
                        if let Some((s, e)) = current {
                            out.push(Span {
                                y,
                                x_start: s,
                                x_end: e,
                            });
                        }
                        current = Some((a, b));
                    }
                }
            }
            if let Some((s, e)) = current {
                out.push(Span {
                    y,
                    x_start: s,
                    x_end: e,
                });
            }
        }
        out
    }
}

fn check_width(w: f64) -> Result<()> {
    if !(w.is_finite() && w > 0.0 && w <= 1e6) {
        return Err(Error::Invalid {
            what: "line width",
            detail: format!("{w}: must be positive and at most 10⁶"),
        });
    }
    Ok(())
}

/// The shortest the primitive may be drawn with: a million pixels along its major axis.
const MAX_THICK_LENGTH: i64 = 1_000_000;

fn check_length(p0: Pixel, p1: Pixel) -> Result<()> {
    let (dx, dy) = (
        (i64::from(p1.x) - i64::from(p0.x)).abs(),
        (i64::from(p1.y) - i64::from(p0.y)).abs(),
    );
    if dx.max(dy) > MAX_THICK_LENGTH {
        return Err(Error::TooLarge {
            what: "thick line",
            detail: format!(
                "{} pixels long (at most {MAX_THICK_LENGTH}); clip it first",
                dx.max(dy)
            ),
        });
    }
    Ok(())
}

/// Pixel replication: each midpoint pixel repeated `w` times across the major axis.
pub fn replicate(p0: impl Into<Pixel>, p1: impl Into<Pixel>, w: u32) -> Result<Vec<Span>> {
    let (p0, p1) = (p0.into(), p1.into());
    check_length(p0, p1)?;
    check_width(w.into())?;
    let x_major =
        (i64::from(p1.x) - i64::from(p0.x)).abs() >= (i64::from(p1.y) - i64::from(p0.y)).abs();
    let mut union = RowUnion::default();
    for p in line::Midpoint::new(p0, p1) {
        if x_major {
            // A column of w pixels.
            for dy in run(w) {
                union.add(p.y.saturating_add(dy), p.x, p.x.saturating_add(1));
            }
        } else {
            // A row of w pixels.
            union.add(
                p.y,
                p.x.saturating_add(*run(w).start()),
                p.x.saturating_add(*run(w).end() + 1),
            );
        }
    }
    Ok(union.spans())
}

/// A pen's brush.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Brush {
    /// A w × w square, not turning with the line (slide 127).
    Square(u32),
    /// A disc of diameter d: the pixels within d/2 of its centre (the pixel for odd d, the
    /// corner between four pixels for even d).
    Circle(u32),
}

impl Brush {
    /// The brush's rows: (dy, dx_start, dx_end) half-open.
    fn rows(self) -> Vec<(i32, i32, i32)> {
        match self {
            Brush::Square(w) => run(w)
                .map(|dy| (dy, *run(w).start(), run(w).end() + 1))
                .collect(),
            Brush::Circle(d) => {
                let d = d.max(1) as i64;
                let c = (d + 1) % 2; // 0: centred on a pixel; 1: on a corner (doubled coordinates)
                run(d as u32)
                    .filter_map(|j| {
                        let cols: Vec<i32> = run(d as u32)
                            .filter(|&i| {
                                (2 * i64::from(i) - c).pow(2) + (2 * i64::from(j) - c).pow(2)
                                    <= d * d
                            })
                            .collect();
                        Some((j, *cols.first()?, cols.last()? + 1))
                    })
                    .collect()
            }
        }
    }
}

/// The moving pen: the brush stamped at every pixel of the midpoint line.
pub fn pen(p0: impl Into<Pixel>, p1: impl Into<Pixel>, brush: Brush) -> Result<Vec<Span>> {
    let (p0, p1) = (p0.into(), p1.into());
    check_length(p0, p1)?;
    let size = match brush {
        Brush::Square(w) | Brush::Circle(w) => w,
    };
    check_width(size.into())?;
    let rows = brush.rows();
    let mut union = RowUnion::default();
    for p in line::Midpoint::new(p0, p1) {
        for &(dy, a, b) in &rows {
            union.add(
                p.y.saturating_add(dy),
                p.x.saturating_add(a),
                p.x.saturating_add(b),
            );
        }
    }
    Ok(union.spans())
}

/// How two thick segments meet.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Join {
    /// The outer edges extended until they meet, if that point is within `limit` × w/2 of the
    /// vertex (the miter limit); a bevel otherwise.
    Miter(f64),
    /// The outer corners joined by a straight edge.
    Bevel,
    /// A disc of diameter w at the vertex.
    Round,
}

/// How a thick open polyline ends.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Cap {
    /// Square at the endpoint.
    Butt,
    /// Extended by w/2 beyond the endpoint.
    Square,
    /// A half-disc of diameter w.
    Round,
}

/// The line from `p0` to `p1` as a filled rectangle `w` wide, butt ends (area fill).
pub fn area(p0: (f64, f64), p1: (f64, f64), w: f64) -> Result<Vec<Span>> {
    Ok(polyline(&[p0, p1], w, Join::Bevel, Cap::Butt, false)?
        .spans()
        .collect())
}

/// A polyline `w` wide as one polygon: each segment a rectangle, joins and caps added as further
/// contours, all counter-clockwise, filled with the non-zero rule so overlaps count once. With
/// `closed`, the last point joins the first. Consecutive repeated points are ignored.
pub fn polyline(
    points: &[(f64, f64)],
    w: f64,
    join: Join,
    cap: Cap,
    closed: bool,
) -> Result<EdgeTable> {
    check_width(w)?;
    let mut pts: Vec<(f64, f64)> = Vec::with_capacity(points.len());
    for &p in points {
        if !(p.0.is_finite() && p.1.is_finite()) {
            return Err(Error::Invalid {
                what: "polyline vertex",
                detail: format!("({}, {}) is not finite", p.0, p.1),
            });
        }
        if pts.last() != Some(&p) {
            pts.push(p);
        }
    }
    if closed && pts.len() > 2 && pts.first() == pts.last() {
        pts.pop();
    }
    let h = w / 2.0;
    let mut contours: Vec<Vec<(f64, f64)>> = Vec::new();
    let disc = |c: (f64, f64)| {
        let n = ((h * 4.0).ceil() as usize).clamp(8, 256);
        (0..n)
            .map(|k| {
                let t = std::f64::consts::TAU * k as f64 / n as f64;
                (c.0 + h * t.cos(), c.1 + h * t.sin())
            })
            .collect::<Vec<_>>()
    };
    if pts.len() == 1 {
        // A single point: a square or round dot (butt caps draw nothing).
        match cap {
            Cap::Butt => {}
            Cap::Square => {
                let (x, y) = pts[0];
                contours.push(vec![
                    (x - h, y - h),
                    (x + h, y - h),
                    (x + h, y + h),
                    (x - h, y + h),
                ]);
            }
            Cap::Round => contours.push(disc(pts[0])),
        }
        return EdgeTable::new(&contours, FillRule::NonZero);
    }
    let n = pts.len();
    let segments = if closed { n } else { n - 1 };
    let unit = |a: (f64, f64), b: (f64, f64)| {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let len = dx.hypot(dy);
        (dx / len, dy / len)
    };
    for s in 0..segments {
        let (a, b) = (pts[s], pts[(s + 1) % n]);
        let (ux, uy) = unit(a, b);
        let (nx, ny) = (-uy * h, ux * h);
        // Square caps extend the end segments by w/2.
        let ext_a = if !closed && s == 0 && cap == Cap::Square {
            h
        } else {
            0.0
        };
        let ext_b = if !closed && s == segments - 1 && cap == Cap::Square {
            h
        } else {
            0.0
        };
        let a = (a.0 - ux * ext_a, a.1 - uy * ext_a);
        let b = (b.0 + ux * ext_b, b.1 + uy * ext_b);
        contours.push(vec![
            (a.0 - nx, a.1 - ny),
            (b.0 - nx, b.1 - ny),
            (b.0 + nx, b.1 + ny),
            (a.0 + nx, a.1 + ny),
        ]);
    }
    // Joins at interior vertices (all of them when closed).
    let joints: Vec<usize> = if closed {
        (0..n).collect()
    } else {
        (1..n - 1).collect()
    };
    for i in joints {
        let (prev, v, next) = (pts[(i + n - 1) % n], pts[i], pts[(i + 1) % n]);
        let (u0, u1) = (unit(prev, v), unit(v, next));
        let cross = u0.0 * u1.1 - u0.1 * u1.0;
        if cross.abs() < 1e-12 && u0.0 * u1.0 + u0.1 * u1.1 > 0.0 {
            continue; // straight on
        }
        if join == Join::Round {
            contours.push(disc(v));
            continue;
        }
        // The outer side is to the right of a left turn (cross > 0) and to the left otherwise.
        let side = if cross > 0.0 { -1.0 } else { 1.0 };
        let o0 = (v.0 - u0.1 * h * side, v.1 + u0.0 * h * side);
        let o1 = (v.0 - u1.1 * h * side, v.1 + u1.0 * h * side);
        let mut piece = vec![v, o0];
        if let Join::Miter(limit) = join {
            // The miter tip lies along the bisector at h / cos(φ/2) from the vertex.
            let (bx, by) = (o0.0 + o1.0 - 2.0 * v.0, o0.1 + o1.1 - 2.0 * v.1);
            let blen = bx.hypot(by);
            if blen > 1e-12 {
                let cos_half = blen / (2.0 * h);
                let reach = h / cos_half;
                if reach <= limit * h {
                    piece.push((v.0 + bx / blen * reach, v.1 + by / blen * reach));
                }
            }
        }
        piece.push(o1);
        contours.push(piece);
    }
    if !closed && cap == Cap::Round {
        contours.push(disc(pts[0]));
        contours.push(disc(pts[n - 1]));
    }
    for c in &mut contours {
        let area2: f64 = (0..c.len())
            .map(|k| {
                let (p, q) = (c[k], c[(k + 1) % c.len()]);
                p.0 * q.1 - q.0 * p.1
            })
            .sum();
        if area2 < 0.0 {
            c.reverse();
        }
    }
    EdgeTable::new(&contours, FillRule::NonZero)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::fill::pixels_of;
    use std::collections::HashSet;

    fn pixels(spans: Vec<Span>) -> HashSet<Pixel> {
        pixels_of(spans).collect()
    }

    #[test]
    fn replication_repeats_across_the_major_axis() {
        let p = pixels(replicate((0, 0), (10, 3), 3).unwrap());
        assert_eq!(p.len(), 11 * 3);
        assert!(
            p.contains(&Pixel::new(0, -1))
                && p.contains(&Pixel::new(0, 1))
                && !p.contains(&Pixel::new(-1, 0))
        );
        let steep = pixels(replicate((0, 0), (2, 10), 2).unwrap());
        assert_eq!(steep.len(), 11 * 2);
        assert!(steep.contains(&Pixel::new(1, 0)) && !steep.contains(&Pixel::new(-1, 0)));
    }

    #[test]
    fn brushes() {
        assert_eq!(
            pixels(pen((0, 0), (0, 0), Brush::Square(3)).unwrap()).len(),
            9
        );
        assert_eq!(
            pixels(pen((0, 0), (0, 0), Brush::Circle(5)).unwrap()).len(),
            21
        );
        assert_eq!(
            pixels(pen((0, 0), (0, 0), Brush::Circle(4)).unwrap()).len(),
            12
        );
        assert_eq!(
            pixels(pen((0, 0), (5, 0), Brush::Square(3)).unwrap()).len(),
            6 * 3 + 2 * 3
        );
    }

    #[test]
    fn area_fill_is_the_rectangle() {
        // Horizontal, 4 wide: rows −2, −1, 0, 1 (bottom closed, top open), x in [0, 10).
        let p = pixels(area((0.0, 0.0), (10.0, 0.0), 4.0).unwrap());
        assert_eq!(p.len(), 40);
        assert!(
            p.contains(&Pixel::new(0, -2))
                && !p.contains(&Pixel::new(0, 2))
                && !p.contains(&Pixel::new(10, 0))
        );
    }

    #[test]
    fn joins_and_caps() {
        let pts = [(0.0, 0.0), (20.0, 0.0), (20.0, 20.0)];
        let count =
            |join, cap| pixels_of(polyline(&pts, 6.0, join, cap, false).unwrap().spans()).count();
        let (bevel, miter, round) = (
            count(Join::Bevel, Cap::Butt),
            count(Join::Miter(4.0), Cap::Butt),
            count(Join::Round, Cap::Butt),
        );
        assert!(bevel < round && round < miter, "{bevel} {round} {miter}");
        // A right-angle miter fills the 3 × 3 corner square: 4.5 px² more than the bevel.
        assert!(
            (miter as i64 - bevel as i64 - 4).abs() <= 2,
            "{bevel} {miter}"
        );
        // A miter limit below √2 turns the right-angle miter into a bevel.
        assert_eq!(count(Join::Miter(1.2), Cap::Butt), bevel);
        assert!(count(Join::Bevel, Cap::Square) > count(Join::Bevel, Cap::Round));
        assert!(count(Join::Bevel, Cap::Round) > bevel);
        assert!(polyline(
            &[(0.0, 0.0), (f64::NAN, 1.0)],
            2.0,
            Join::Bevel,
            Cap::Butt,
            false
        )
        .is_err());
        assert!(polyline(&pts, 0.0, Join::Bevel, Cap::Butt, false).is_err());
        // A round dot of diameter 4: the 9 points within distance 2 plus the left vertex (1, 3);
        // the bottom vertex (3, 1) opens an empty span, right and top are outside.
        let dot = polyline(&[(3.0, 3.0)], 4.0, Join::Round, Cap::Round, false).unwrap();
        assert_eq!(pixels_of(dot.spans()).count(), 10);
    }
}
