//! Filling areas (slides 78–108): rectangles, polygons, triangles and trapezoids, filled circles
//! and ellipses. Every filler yields [`Span`]s, half-open runs `x_start ≤ x < x_end` on a row.
//!
//! The model is the course's (slide 45): pixel (x, y) is the grid point (x, y), and it belongs to
//! an area when that point is inside. Points on a left or bottom boundary are inside, points on a
//! right or top boundary outside (slides 83–85), so areas that share an edge share no pixel and
//! leave no gap. For a polygon this is exactly the span rules of slides 91–95: a fractional
//! intersection is rounded inwards, an integer one belongs to a left end only, an edge's y_min
//! vertex counts and its y_max vertex does not, horizontal edges are skipped. The OpenGL layer
//! reaches the same code by shifting its pixel centres (x + ½, y + ½) onto the grid.
//!
//! Polygon vertices may be fractional: they are snapped to 1/256 pixel ([`SUBPIXEL_BITS`]) and
//! from then on everything is exact integer arithmetic, the course's numerator/denominator edge
//! walk (slide 100) in 1/256 units. Coordinates must be finite and within ±2³¹; anything else is
//! an error ([`crate::Error::Invalid`]).

mod conic;
mod polygon;
mod triangle;

pub use conic::{filled_circle, filled_ellipse, ring_circle, ring_ellipse};
pub use polygon::{AetEntry, EdgeTable, EtEntry, ScanlineStep, Spans};
pub use triangle::{trapezoid, triangle};

use crate::canvas::{PixelRect, Span};
use crate::error::{Error, Result};

/// Fractional bits of the fixed-point vertex coordinates.
pub const SUBPIXEL_BITS: u32 = 8;
/// One pixel in fixed-point units.
pub(crate) const ONE: i64 = 1 << SUBPIXEL_BITS;
/// The largest accepted |coordinate|.
pub const MAX_COORDINATE: f64 = 2147483648.0;

/// Which points of a self-overlapping area are inside.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum FillRule {
    /// The odd-parity rule (slide 80): inside when a ray crosses the boundary an odd number of
    /// times.
    #[default]
    EvenOdd,
    /// The non-zero winding rule: inside when the boundary winds around the point (font outlines).
    NonZero,
}

impl FillRule {
    /// Whether a winding number (or crossing count) is inside under this rule.
    pub fn inside(self, winding: i32) -> bool {
        match self {
            FillRule::EvenOdd => winding % 2 != 0,
            FillRule::NonZero => winding != 0,
        }
    }
}

impl std::str::FromStr for FillRule {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "even-odd" | "evenodd" | "parity" => Ok(FillRule::EvenOdd),
            "nonzero" | "non-zero" | "winding" => Ok(FillRule::NonZero),
            _ => Err(Error::Invalid {
                what: "fill rule",
                detail: format!("unknown rule '{s}' (expected even-odd or nonzero)"),
            }),
        }
    }
}

/// A vertex snapped to fixed point, after checking it is finite and in range.
pub(crate) fn snap(x: f64, y: f64) -> Result<(i64, i64)> {
    for v in [x, y] {
        if !v.is_finite() || v.abs() > MAX_COORDINATE {
            return Err(Error::Invalid {
                what: "vertex",
                detail: format!(
                    "({x}, {y}): coordinates must be finite and within ±{MAX_COORDINATE}"
                ),
            });
        }
    }
    let s = ONE as f64;
    Ok(((x * s).round() as i64, (y * s).round() as i64))
}

/// The smallest integer ≥ n/d, for d > 0.
pub(crate) fn ceil_div(n: i128, d: i128) -> i128 {
    -((-n).div_euclid(d))
}

/// The rectangle x0 ≤ x < x1, y0 ≤ y < y1 (corners in any order), as the course fills it
/// (slide 83): closed on the left and bottom, open on the right and top.
pub fn rectangle(x0: i32, y0: i32, x1: i32, y1: i32) -> impl Iterator<Item = Span> + Clone {
    let (x_start, x_end) = (x0.min(x1), x0.max(x1));
    let (y_start, y_end) = (y0.min(y1), y0.max(y1));
    (y_start..y_end).map(move |y| Span { y, x_start, x_end })
}

/// The part of the rectangle inside `clip`, in time proportional to its rows.
pub fn rectangle_clipped(
    x0: i32,
    y0: i32,
    x1: i32,
    y1: i32,
    clip: PixelRect,
) -> impl Iterator<Item = Span> + Clone {
    let x_start = x0.min(x1).max(clip.x_min);
    let x_end = i64::from(x0.max(x1)).min(i64::from(clip.x_max) + 1) as i32;
    let y_start = y0.min(y1).max(clip.y_min);
    let y_end = i64::from(y0.max(y1)).min(i64::from(clip.y_max) + 1) as i32;
    let rows = if x_start < x_end {
        y_start..y_end
    } else {
        0..0
    };
    rows.map(move |y| Span { y, x_start, x_end })
}

/// Cuts a span to the clip rectangle; `None` when nothing is left.
pub(crate) fn clip_span(y: i64, x_start: i64, x_end: i64, clip: &PixelRect) -> Option<Span> {
    if y < i64::from(clip.y_min) || y > i64::from(clip.y_max) {
        return None;
    }
    let x_start = x_start.max(i64::from(clip.x_min));
    let x_end = x_end.min(i64::from(clip.x_max) + 1);
    (x_start < x_end).then_some(Span {
        y: y as i32,
        x_start: x_start as i32,
        x_end: x_end as i32,
    })
}

/// The pixels of a list of spans, row by row.
pub fn pixels_of(spans: impl IntoIterator<Item = Span>) -> impl Iterator<Item = crate::Pixel> {
    spans
        .into_iter()
        .flat_map(|s| (s.x_start..s.x_end).map(move |x| crate::Pixel::new(x, s.y)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rectangles_sharing_an_edge_share_no_pixel() {
        let a: Vec<_> = pixels_of(rectangle(0, 0, 4, 3)).collect();
        let b: Vec<_> = pixels_of(rectangle(4, 3, 7, 0)).collect();
        assert_eq!(a.len(), 12);
        assert_eq!(b.len(), 9);
        assert!(a.iter().all(|p| !b.contains(p)));
        assert_eq!(rectangle(2, 2, 2, 9).count(), 7);
        assert_eq!(pixels_of(rectangle(2, 2, 2, 9)).count(), 0);
        let clip = PixelRect::of_size(10, 10).unwrap();
        let clipped: Vec<_> =
            rectangle_clipped(-1_000_000_000, 5, 1_000_000_000, 2_000_000_000, clip).collect();
        assert_eq!(clipped.len(), 5);
        assert!(clipped.iter().all(|s| s.x_start == 0 && s.x_end == 10));
    }

    #[test]
    fn snapping_refuses_bad_coordinates() {
        assert!(snap(f64::NAN, 0.0).is_err());
        assert!(snap(0.0, f64::INFINITY).is_err());
        assert!(snap(1e10, 0.0).is_err());
        assert_eq!(snap(1.5, -2.0).unwrap(), (384, -512));
        assert_eq!(ceil_div(7, 2), 4);
        assert_eq!(ceil_div(-7, 2), -3);
    }
}
