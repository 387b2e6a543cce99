//! Antialiased lines (slide 142): each pixel's intensity is the exact area of its square that
//! the ideal thick line covers.
//!
//! The line from `p0` to `p1` of real width w > 0 is the rectangle of its points within w/2 of
//! the segment, measured across it, with flat ends (OpenGL's antialiased-line shape). Pixel (x, y)
//! is the unit square centred on its grid point, [x − ½, x + ½] × [y − ½, y + ½]; its coverage is
//! the area of square ∩ rectangle, computed by clipping the square against the rectangle's four
//! sides (a convex polygon clip) and taking the clipped polygon's area. Only pixels that the
//! rectangle touches are visited, row by row. [`crate::Canvas::blend`] puts the result on a
//! canvas with coverage as alpha.

use crate::canvas::Pixel;
use crate::error::{Error, Result};

/// A pixel and the fraction of it that the line covers, in (0, 1].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Coverage {
    /// The pixel.
    pub pixel: Pixel,
    /// Covered area, 0 < coverage ≤ 1.
    pub coverage: f64,
}

/// The antialiased line of width `w` from `p0` to `p1`: every pixel it touches with its coverage,
/// bottom row first. Errors on non-finite input, w ≤ 0, or a line longer than 10⁶ pixels.
pub fn smooth_line(p0: (f64, f64), p1: (f64, f64), w: f64) -> Result<Vec<Coverage>> {
    let finite = [p0.0, p0.1, p1.0, p1.1, w].iter().all(|v| v.is_finite());
    let (dx, dy) = (p1.0 - p0.0, p1.1 - p0.1);
    let len = dx.hypot(dy);
    if !finite || w <= 0.0 || w > 1e6 || len > 1e6 {
        return Err(Error::Invalid {
            what: "smooth line",
            detail: format!("({}, {}) → ({}, {}) width {w}: needs finite points at most 10⁶ apart and 0 < w ≤ 10⁶", p0.0, p0.1, p1.0, p1.1),
        });
    }
    let h = w / 2.0;
    // A zero-length line is a w × w square about its point.
    let (ux, uy) = if len > 0.0 {
        (dx / len, dy / len)
    } else {
        (1.0, 0.0)
    };
    let (a, b) = if len > 0.0 {
        (p0, p1)
    } else {
        ((p0.0 - h, p0.1), (p0.0 + h, p0.1))
    };
    let (nx, ny) = (-uy * h, ux * h);
    let rect = [
        (a.0 - nx, a.1 - ny),
        (b.0 - nx, b.1 - ny),
        (b.0 + nx, b.1 + ny),
        (a.0 + nx, a.1 + ny),
    ];
    let y_lo = rect.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
    let y_hi = rect.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max);
    let mut out = Vec::new();
    for y in (y_lo - 0.5).ceil() as i64..=(y_hi + 0.5).floor() as i64 {
        // The rectangle's x extent within this row's strip.
        let strip = clip(&rect, (0.0, 1.0), y as f64 - 0.5);
        let strip = clip(&strip, (0.0, -1.0), -(y as f64 + 0.5));
        if strip.len() < 3 {
            continue;
        }
        let x_lo = strip.iter().map(|p| p.0).fold(f64::INFINITY, f64::min);
        let x_hi = strip.iter().map(|p| p.0).fold(f64::NEG_INFINITY, f64::max);
        for x in (x_lo - 0.5).ceil() as i64..=(x_hi + 0.5).floor() as i64 {
            let (cx, cy) = (x as f64, y as f64);
            let mut cell = vec![
                (cx - 0.5, cy - 0.5),
                (cx + 0.5, cy - 0.5),
                (cx + 0.5, cy + 0.5),
                (cx - 0.5, cy + 0.5),
            ];
            for k in 0..4 {
                let (p, q) = (rect[k], rect[(k + 1) % 4]);
                // Keep the left side of p → q (the rectangle is counter-clockwise).
                let normal = (-(q.1 - p.1), q.0 - p.0);
                cell = clip(&cell, normal, normal.0 * p.0 + normal.1 * p.1);
                if cell.len() < 3 {
                    break;
                }
            }
            let coverage = area(&cell).min(1.0);
            if coverage > 1e-12 {
                if let (Ok(x), Ok(y)) = (i32::try_from(x), i32::try_from(y)) {
                    out.push(Coverage {
                        pixel: Pixel::new(x, y),
                        coverage,
                    });
                }
            }
        }
    }
    Ok(out)
}

/// The part of a convex polygon where n · p ≥ c (one Sutherland–Hodgman step).
fn clip(poly: &[(f64, f64)], n: (f64, f64), c: f64) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(poly.len() + 1);
    let side = |p: (f64, f64)| n.0 * p.0 + n.1 * p.1 - c;
    for i in 0..poly.len() {
        let (p, q) = (poly[i], poly[(i + 1) % poly.len()]);
        let (sp, sq) = (side(p), side(q));
        if sp >= 0.0 {
            out.push(p);
        }
        if (sp >= 0.0) != (sq >= 0.0) {
            let t = sp / (sp - sq);
            out.push((p.0 + t * (q.0 - p.0), p.1 + t * (q.1 - p.1)));
        }
    }
    out
}

/// The area of a simple polygon (shoelace), non-negative for counter-clockwise ones.
fn area(poly: &[(f64, f64)]) -> f64 {
    let n = poly.len();
    (0..n)
        .map(|i| {
            let (p, q) = (poly[i], poly[(i + 1) % n]);
            p.0 * q.1 - q.0 * p.1
        })
        .sum::<f64>()
        / 2.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn total_coverage_is_the_rectangle_area() {
        for (p0, p1, w) in [
            ((0.0, 0.0), (10.0, 0.0), 1.0),
            ((0.3, 0.7), (17.2, 9.1), 2.5),
            ((5.0, 5.0), (5.0, -7.0), 0.4),
            ((-3.0, 2.0), (8.0, 13.0), 6.0),
        ] {
            let total: f64 = smooth_line(p0, p1, w)
                .unwrap()
                .iter()
                .map(|c| c.coverage)
                .sum();
            let expected = f64::hypot(p1.0 - p0.0, p1.1 - p0.1) * w;
            assert!((total - expected).abs() < 1e-9, "{total} vs {expected}");
        }
    }

    #[test]
    fn a_horizontal_line_on_pixel_centres_covers_its_row_fully() {
        let c = smooth_line((0.0, 0.0), (4.0, 0.0), 1.0).unwrap();
        // Pixels 1, 2, 3 fully, the end pixels half.
        let row: Vec<f64> = c.iter().map(|c| c.coverage).collect();
        assert_eq!(row, [0.5, 1.0, 1.0, 1.0, 0.5]);
        // Width 2 between rows: each neighbouring row half covered.
        let c = smooth_line((0.0, 0.0), (2.0, 0.0), 2.0).unwrap();
        assert!(c.iter().all(|c| c.pixel.y.abs() <= 1));
        let middle: f64 = c
            .iter()
            .filter(|c| c.pixel == Pixel::new(1, 1))
            .map(|c| c.coverage)
            .sum();
        assert_eq!(middle, 0.5);
    }

    #[test]
    fn bad_input_is_an_error() {
        assert!(smooth_line((0.0, 0.0), (f64::NAN, 1.0), 1.0).is_err());
        assert!(smooth_line((0.0, 0.0), (1.0, 1.0), 0.0).is_err());
        assert!(smooth_line((0.0, 0.0), (1e9, 1.0), 1.0).is_err());
        assert_eq!(smooth_line((2.0, 2.0), (2.0, 2.0), 1.0).unwrap().len(), 1);
    }
}
