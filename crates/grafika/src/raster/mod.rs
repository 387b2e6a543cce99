//! 2D scan conversion (course slides 44–149): lines, circles and ellipses; filling, patterns,
//! thick primitives, line styles and antialiased lines.
//!
//! Every algorithm is an iterator of [`Pixel`]s in the algorithm's own order, and can also yield
//! its trace — one row per step with the decision variable and the choice, like the slides'
//! worked examples ([`TraceRow`]). None of them writes pixels: a [`crate::canvas::Sink`] or
//! [`crate::Canvas::plot_all`] does.
//!
//! Each algorithm also has a *clipped* form that yields only the pixels inside a
//! [`PixelRect`], in time proportional to those pixels, not to the primitive's size: it jumps to
//! where the primitive enters the rectangle and starts its decision variable at the exact value
//! the unclipped algorithm would have there, so the clipped pixels are exactly the unclipped ones
//! restricted to the rectangle.

pub mod circle;
pub mod ellipse;
pub mod fill;
pub mod line;
pub mod pattern;
pub mod smooth;
pub mod style;
mod symmetry;
pub mod thick;

use crate::canvas::{Pixel, PixelRect};

/// A move from one pixel to the next, named by compass direction (E is +x, N is +y), as the
/// slides name the midpoint algorithms' choices (E/NE for lines, E/SE for circles).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Move {
    /// +x.
    E,
    /// +x, +y.
    NE,
    /// +y.
    N,
    /// −x, +y.
    NW,
    /// −x.
    W,
    /// −x, −y.
    SW,
    /// −y.
    S,
    /// +x, −y.
    SE,
}

impl Move {
    /// The move between two 8-adjacent pixels, `None` if they are not distinct neighbours.
    pub fn between(from: Pixel, to: Pixel) -> Option<Move> {
        let dx = i64::from(to.x) - i64::from(from.x);
        let dy = i64::from(to.y) - i64::from(from.y);
        Some(match (dx, dy) {
            (1, 0) => Move::E,
            (1, 1) => Move::NE,
            (0, 1) => Move::N,
            (-1, 1) => Move::NW,
            (-1, 0) => Move::W,
            (-1, -1) => Move::SW,
            (0, -1) => Move::S,
            (1, -1) => Move::SE,
            _ => return None,
        })
    }

    /// The slides' name of the move.
    pub fn name(self) -> &'static str {
        match self {
            Move::E => "E",
            Move::NE => "NE",
            Move::N => "N",
            Move::NW => "NW",
            Move::W => "W",
            Move::SW => "SW",
            Move::S => "S",
            Move::SE => "SE",
        }
    }
}

impl std::fmt::Display for Move {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// One row of an algorithm's trace, printable as a table.
pub trait TraceRow {
    /// The column names, in order.
    const HEADER: &'static [&'static str];
    /// The row's cells, one per column.
    fn cells(&self) -> Vec<String>;
}

/// `Some(v)` as text, `None` as "-".
pub(crate) fn cell<T: std::fmt::Display>(v: Option<T>) -> String {
    v.map_or_else(|| "-".to_string(), |v| v.to_string())
}

/// The pixel rectangle of all representable coordinates: "no clipping".
pub const EVERYWHERE: PixelRect = PixelRect {
    x_min: i32::MIN,
    y_min: i32::MIN,
    x_max: i32::MAX,
    y_max: i32::MAX,
};

/// The indices `i` in `0..n` where `lo ≤ f(i) ≤ hi`, for `f` monotone (non-decreasing when
/// `increasing`, non-increasing otherwise): a half-open range, found by binary search in
/// O(log n) evaluations of `f`.
pub(crate) fn monotone_range(
    n: u64,
    f: impl Fn(u64) -> i64,
    increasing: bool,
    lo: i64,
    hi: i64,
) -> std::ops::Range<u64> {
    // g is f made non-decreasing; the wanted set is g ∈ [glo, ghi].
    let g = |i: u64| if increasing { f(i) } else { -f(i) };
    let (glo, ghi) = if increasing { (lo, hi) } else { (-hi, -lo) };
    let start = partition_point(n, |i| g(i) < glo);
    let end = partition_point(n, |i| g(i) <= ghi);
    start..end.max(start)
}

/// The first index in `0..n` where `pred` turns false (`pred` true on a prefix).
pub(crate) fn partition_point(n: u64, pred: impl Fn(u64) -> bool) -> u64 {
    let (mut lo, mut hi) = (0u64, n);
    while lo < hi {
        let mid = lo + (hi - lo) / 2;
        if pred(mid) {
            lo = mid + 1;
        } else {
            hi = mid;
        }
    }
    lo
}

/// The smallest integer c ≥ 0 with c² ≥ s.
pub(crate) fn ceil_sqrt(s: u128) -> u128 {
    let r = s.isqrt();
    if r * r == s {
        r
    } else {
        r + 1
    }
}

/// The smallest integer c ≥ 0 with c²·den ≥ num (den > 0): ⌈√(num/den)⌉ in exact arithmetic.
/// `num` and `den` must be below 2¹²⁴ so the products cannot overflow.
pub(crate) fn ceil_sqrt_ratio(num: u128, den: u128) -> u128 {
    let mut c = ceil_sqrt(num / den);
    // ⌈√⌊num/den⌋⌉ is at most one below or one above the answer; settle it exactly.
    while c > 0 && (c - 1) * (c - 1) * den >= num {
        c -= 1;
    }
    while c * c * den < num {
        c += 1;
    }
    c
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn monotone_range_finds_the_window() {
        let squares = |i: u64| (i * i) as i64;
        assert_eq!(monotone_range(10, squares, true, 5, 50), 3..8);
        assert_eq!(monotone_range(10, squares, true, 100, 200), 10..10);
        let down = |i: u64| 100 - i as i64;
        assert_eq!(monotone_range(50, down, false, 60, 70), 30..41);
        assert!(monotone_range(50, down, false, 200, 300).is_empty());
    }

    #[test]
    fn exact_square_roots() {
        assert_eq!(ceil_sqrt(0), 0);
        assert_eq!(ceil_sqrt(16), 4);
        assert_eq!(ceil_sqrt(17), 5);
        assert_eq!(ceil_sqrt(u128::MAX >> 4), 1u128 << 62);
        for num in 0..300u128 {
            for den in 1..20u128 {
                let c = ceil_sqrt_ratio(num, den);
                assert!(c * c * den >= num);
                assert!(c == 0 || (c - 1) * (c - 1) * den < num);
            }
        }
    }
}
