//! Ellipse scan conversion: the midpoint (Da Silva) algorithm (slides 72–77) for axis-aligned
//! ellipses x²/a² + y²/b² = 1 with integer semi-axes, with 4-way symmetry.
//!
//! The first quadrant is split where the slope passes −1 (slide 73). In region 1 x is the major
//! axis: the midpoint (x_p + 1, y_p − ½) decides between E (inside, d₁ < 0) and SE; slide 74
//! prints the two choices the other way round — the derivation (and slide 77's code) is followed.
//! Region 1 lasts while a²(y_p − ½) > b²(x_p + 1). In region 2 y is the major axis: the midpoint
//! (x_p + ½, y_p − 1) decides between SE (inside, d₂ < 0) and S, down to y = 0.
//!
//! Everything is integer: the decision variables are 4F, F(x, y) = b²x² + a²y² − a²b², so the
//! halves vanish (slide 76's hint; slide 77's code computes `1/2` in integer arithmetic, which is
//! 0, and drops a square in d₂):
//!
//! - d₁ starts at 4F(1, b − ½) = 4b² − 4a²b + a²; Δ_E = 4b²(2x_p + 3),
//!   Δ_SE = 4b²(2x_p + 3) + 4a²(2 − 2y_p);
//! - d₂ starts at 4F(x_p + ½, y_p − 1) = b²(2x_p + 1)² + 4a²(y_p − 1)² − 4a²b²;
//!   Δ_SE = 4b²(2x_p + 2) + 4a²(3 − 2y_p), Δ_S = 4a²(3 − 2y_p).
//!
//! One correction at the region change: region 1 hands over at a pixel chosen for its y, which
//! can lie left of the curve on its row; region 2 then moves right at most one pixel a row and
//! would trail the curve by more than half a pixel for a few rows, and on flat ellipses (b ≪ a)
//! it would stop short of (a, 0) altogether. So before region 2 starts, the row is continued
//! eastwards while the midpoint (x_p + ½, y_p) is inside (the "catch-up", region `1+` in the
//! trace); should region 2 still end left of a, a tail along y = 0 completes it. The
//! outline then spans [−a, a] × [−b, b], and every pixel is within half a pixel of the curve
//! along x or along y (at the region change, where the region test is made at the midpoint
//! rather than on the curve, by a hair more: at most 0.0001 px over all a, b < 320). a = 0 or
//! b = 0 gives a segment. No pixel is yielded twice; the outline is 8-connected.
//!
//! The decision variables are `i64` for semi-axes up to 2¹³ and `i128` beyond; semi-axes above
//! 2³⁰ are rejected ([`Error::TooLarge`]) because 4F would overflow even `i128`.

use std::ops::{Add, AddAssign, Mul, Sub};

use super::symmetry::{check_reach, Clipped, ClosedPath, Symmetric, Symmetry};
use super::{ceil_sqrt_ratio, cell, partition_point, Move, TraceRow};
use crate::canvas::{Pixel, PixelRect};
use crate::error::{Error, Result};

/// The largest accepted semi-axis.
pub const MAX_SEMI_AXIS: i64 = 1 << 30;

/// Semi-axes up to this use `i64` decision variables.
const NARROW_LIMIT: i64 = 1 << 13;

/// The integer types the decision variables are computed in.
pub trait Decision:
    Copy
    + Ord
    + From<i64>
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + AddAssign
    + Into<i128>
{
}
impl Decision for i64 {}
impl Decision for i128 {}

/// Which part of the quadrant a step belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Region {
    /// Slope above −1: x steps every time (E or SE).
    One,
    /// The catch-up along the row where region 1 handed over (E).
    CatchUp,
    /// Slope below −1: y steps every time (SE or S).
    Two,
    /// The completion along y = 0 when region 2 ends left of a (E).
    Tail,
}

impl std::fmt::Display for Region {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Region::One => "1",
            Region::CatchUp => "1+",
            Region::Two => "2",
            Region::Tail => "tail",
        })
    }
}

/// The midpoint algorithm on the first quadrant, yielding (x, y) from (0, b) to (a, 0).
#[derive(Clone, Debug)]
pub struct MidpointQuadrant<T> {
    a: i64,
    a2: T,
    b2: T,
    x: i64,
    y: i64,
    d: T,
    region: Region,
    done: bool,
}

/// One step of the ellipse's trace (first quadrant).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct EllipseStep {
    /// Step number, 0 for (0, b).
    pub step: u64,
    /// The region whose decision leaves this pixel.
    pub region: Region,
    /// The quadrant pixel drawn at this step (mirrored into four).
    pub x: i64,
    /// The quadrant pixel drawn at this step.
    pub y: i64,
    /// The decision variable 4F(M) used for the next move (none in the tail and at the end).
    pub d: Option<i128>,
    /// The move to the next pixel (none after the last).
    pub choice: Option<Move>,
}

impl TraceRow for EllipseStep {
    const HEADER: &'static [&'static str] = &["step", "region", "x", "y", "d", "choice"];
    fn cells(&self) -> Vec<String> {
        vec![
            self.step.to_string(),
            self.region.to_string(),
            self.x.to_string(),
            self.y.to_string(),
            cell(self.d),
            cell(self.choice),
        ]
    }
}

impl<T: Decision> MidpointQuadrant<T> {
    fn new(a: i64, b: i64) -> Self {
        let (a2, b2) = (T::from(a * a), T::from(b * b));
        let four = T::from(4);
        let b_t = T::from(b);
        MidpointQuadrant {
            a,
            a2,
            b2,
            x: 0,
            y: b,
            // 4F(1, b − ½) = 4b² − 4a²b + a²
            d: four * b2 - four * a2 * b_t + a2,
            region: Region::One,
            done: false,
        }
    }

    /// Moves to the next pixel; returns the region and decision value used, or `None` at the end.
    fn advance(&mut self) -> Option<(Region, Option<T>)> {
        let four = T::from(4);
        let (x, y) = (T::from(self.x), T::from(self.y));
        if self.region == Region::One {
            // The region-1 condition a²(y − ½) > b²(x + 1), doubled.
            if self.a2 * T::from(2 * self.y - 1) > T::from(2) * self.b2 * T::from(self.x + 1) {
                let d = self.d;
                let delta_e = four * self.b2 * (T::from(2) * x + T::from(3));
                if d < T::from(0) {
                    self.d += delta_e;
                } else {
                    self.d += delta_e + four * self.a2 * (T::from(2) - T::from(2) * y);
                    self.y -= 1;
                }
                self.x += 1;
                return Some((Region::One, Some(d)));
            }
            self.region = Region::CatchUp;
        }
        if self.region == Region::CatchUp {
            // 4F(x + ½, y): is the midpoint to the right on this row still inside?
            let two_x1 = T::from(2 * self.x + 1);
            let f = self.b2 * two_x1 * two_x1 + four * self.a2 * y * y - four * self.a2 * self.b2;
            if f < T::from(0) && self.x < self.a {
                self.x += 1;
                return Some((Region::CatchUp, Some(f)));
            }
            self.region = Region::Two;
            // 4F(x + ½, y − 1) = b²(2x + 1)² + 4a²(y − 1)² − 4a²b²
            let y1 = T::from(self.y - 1);
            self.d =
                self.b2 * two_x1 * two_x1 + four * self.a2 * y1 * y1 - four * self.a2 * self.b2;
        }
        if self.region == Region::Two {
            if self.y > 0 {
                let d = self.d;
                let delta_s = four * self.a2 * (T::from(3) - T::from(2) * y);
                if d < T::from(0) {
                    self.d += four * self.b2 * (T::from(2) * x + T::from(2)) + delta_s;
                    self.x += 1;
                } else {
                    self.d += delta_s;
                }
                self.y -= 1;
                return Some((Region::Two, Some(d)));
            }
            self.region = Region::Tail;
        }
        if self.x < self.a {
            self.x += 1;
            return Some((Region::Tail, None));
        }
        None
    }

    /// The trace of the quadrant, one row per pixel.
    pub fn trace(self) -> impl Iterator<Item = EllipseStep> {
        let mut q = self;
        let mut step = 0;
        std::iter::from_fn(move || {
            if q.done {
                return None;
            }
            let (x, y, region) = (q.x, q.y, q.region);
            let taken = q.advance();
            q.done = taken.is_none();
            let choice = taken.and_then(|_| {
                Move::between(
                    Pixel::new(x as i32, y as i32),
                    Pixel::new(q.x as i32, q.y as i32),
                )
            });
            let row = EllipseStep {
                step,
                region: taken.map_or(region, |(r, _)| r),
                x,
                y,
                d: taken.and_then(|(_, d)| d).map(Into::into),
                choice,
            };
            step += 1;
            Some(row)
        })
    }
}

impl<T: Decision> Iterator for MidpointQuadrant<T> {
    type Item = (i64, i64);

    #[inline]
    fn next(&mut self) -> Option<(i64, i64)> {
        if self.done {
            return None;
        }
        let point = (self.x, self.y);
        self.done = self.advance().is_none();
        Some(point)
    }
}

/// The pixels of an ellipse, in the algorithm's order.
#[derive(Clone, Debug)]
pub struct Ellipse(Inner);

#[derive(Clone, Debug)]
enum Inner {
    Narrow(Symmetric<MidpointQuadrant<i64>>),
    Wide(Symmetric<MidpointQuadrant<i128>>),
    Clipped(Clipped<EllipseArc>),
}

impl Iterator for Ellipse {
    type Item = Pixel;

    #[inline]
    fn next(&mut self) -> Option<Pixel> {
        match &mut self.0 {
            Inner::Narrow(it) => it.next(),
            Inner::Wide(it) => it.next(),
            Inner::Clipped(it) => it.next(),
        }
    }
}

pub(crate) fn checked(centre: Pixel, a: i64, b: i64) -> Result<(i64, i64)> {
    for (what, v) in [("semi-axis a", a), ("semi-axis b", b)] {
        if v < 0 {
            return Err(Error::Negative { what, value: v });
        }
        if v > MAX_SEMI_AXIS {
            return Err(Error::TooLarge {
                what,
                detail: format!(
                    "{v} exceeds {MAX_SEMI_AXIS}, where 4F would overflow 128-bit integers"
                ),
            });
        }
    }
    check_reach("ellipse", centre, a.max(b))?;
    Ok((centre.x.into(), centre.y.into()))
}

/// The whole ellipse with semi-axes `a` (along x) and `b` (along y) about `centre`.
pub fn ellipse(centre: impl Into<Pixel>, a: i64, b: i64) -> Result<Ellipse> {
    let c = checked(centre.into(), a, b)?;
    Ok(Ellipse(if a.max(b) <= NARROW_LIMIT {
        Inner::Narrow(Symmetric::new(
            MidpointQuadrant::new(a, b),
            Symmetry::Four,
            c,
        ))
    } else {
        Inner::Wide(Symmetric::new(
            MidpointQuadrant::new(a, b),
            Symmetry::Four,
            c,
        ))
    }))
}

/// The pixels of the ellipse inside `rect`, in the same order as [`ellipse`], in time
/// proportional to their number (plus O(log(a + b))).
pub fn clipped(centre: impl Into<Pixel>, a: i64, b: i64, rect: PixelRect) -> Result<Ellipse> {
    let c = checked(centre.into(), a, b)?;
    Ok(Ellipse(Inner::Clipped(Clipped::new(
        EllipseArc::new(a, b),
        Symmetry::Four,
        c,
        rect,
    ))))
}

/// The trace of the first quadrant.
pub fn trace(a: i64, b: i64) -> Result<Box<dyn Iterator<Item = EllipseStep>>> {
    checked(Pixel::default(), a, b)?;
    Ok(if a.max(b) <= NARROW_LIMIT {
        Box::new(MidpointQuadrant::<i64>::new(a, b).trace())
    } else {
        Box::new(MidpointQuadrant::<i128>::new(a, b).trace())
    })
}

/// The quadrant in closed form, for clipping.
///
/// Away from the 45° point the algorithm follows the nearest pixels exactly, so its pixels have
/// closed forms: in region 1 the pixel at column x is the smallest y with 4F(x, y + ½) ≥ 0 (E is
/// chosen exactly while the midpoint is inside), and in region 2 the pixel on row y is the
/// smallest x with 4F(x + ½, y) ≥ 0, but never left of where region 2 caught up. Around the
/// 45° point — a few pixels on either side of the region change, where region 1 may lag behind
/// the curve and region 2 catches up one pixel a row — the incremental algorithm itself is run
/// from an exact state, and its pixels are kept.
#[derive(Clone, Debug)]
pub(crate) struct EllipseArc {
    a: u128,
    b: u128,
    /// Region 1's closed form covers columns 0..x_a.
    x_a: u64,
    /// The pixels the algorithm visits from column x_a until region 2 has caught up.
    walked: Vec<(i64, i64)>,
    /// Below the walked pixels, rows y_w − 1 down to 0 follow region 2's closed form, never
    /// left of x_w.
    x_w: u64,
    y_w: u64,
    len: u64,
}

impl EllipseArc {
    pub(crate) fn new(a: i64, b: i64) -> Self {
        let mut arc = EllipseArc {
            a: a as u128,
            b: b as u128,
            x_a: 0,
            walked: Vec::new(),
            x_w: 0,
            y_w: 0,
            len: a.max(b) as u64 + 1,
        };
        if a == 0 || b == 0 {
            return arc;
        }
        let (af, bf) = (a as f64, b as f64);
        let hypot = af.hypot(bf);
        // Columns well before the 45° point, x* = a²/√(a² + b²), where region 1 cannot lag.
        let x_45 = (af * af / hypot).floor() as u64;
        let safe = x_45.saturating_sub(3);
        // ... and before region 1 ends, in case it ends even earlier.
        let (a2, b2) = (arc.a * arc.a, arc.b * arc.b);
        let continues = |x: u64| {
            let y = arc.region1_y(x) as i128;
            a2 as i128 * (2 * y - 1) > (2 * b2 * (x as u128 + 1)) as i128
        };
        arc.x_a = partition_point(safe + 1, continues).min(safe);
        // Walk the incremental algorithm from the exact state at column x_a.
        let (x, y) = (arc.x_a as i64, arc.region1_y(arc.x_a) as i64);
        let mut walk = MidpointQuadrant::<i128>::new(a, b);
        walk.x = x;
        walk.y = y;
        // d₁ = 4F(x + 1, y − ½) = 4b²(x + 1)² + a²(2y − 1)² − 4a²b²
        let (x1, y1) = (i128::from(x + 1), i128::from(2 * y - 1));
        walk.d = 4 * b2 as i128 * x1 * x1 + a2 as i128 * y1 * y1 - 4 * (a2 * b2) as i128;
        // Rows strictly below the 45° row y* = b²/√(a² + b²) cannot make region 2 lag.
        let y_45 = (bf * bf / hypot).floor() as i64;
        loop {
            let point = (walk.x, walk.y);
            arc.walked.push(point);
            let caught_up = walk.region == Region::Two
                && point.1 < y_45
                && arc.region2_x(point.1 as u64) <= point.0 as u64;
            if caught_up || walk.advance().is_none() {
                if caught_up {
                    (arc.x_w, arc.y_w) = (point.0 as u64, point.1 as u64);
                }
                break;
            }
        }
        arc.len = arc.x_a + arc.walked.len() as u64 + arc.y_w;
        arc
    }

    /// The smallest y ≥ 0 with a²(2y + 1)² ≥ 4b²(a² − x²).
    fn region1_y(&self, x: u64) -> u64 {
        let (a, b, x) = (self.a, self.b, x as u128);
        smallest_odd_at_least(ceil_sqrt_ratio(4 * b * b * (a * a - x * x), a * a)) / 2
    }

    /// The smallest x ≥ 0 with b²(2x + 1)² ≥ 4a²(b² − y²).
    fn region2_x(&self, y: u64) -> u64 {
        let (a, b, y) = (self.a, self.b, y as u128);
        smallest_odd_at_least(ceil_sqrt_ratio(4 * a * a * (b * b - y * y), b * b)) / 2
    }
}

/// The smallest odd number ≥ c, as u64 (c is at most 2³¹ + 1 here).
fn smallest_odd_at_least(c: u128) -> u64 {
    (if c % 2 == 0 { c + 1 } else { c }) as u64
}

impl ClosedPath for EllipseArc {
    fn len(&self) -> u64 {
        self.len
    }

    fn at(&self, i: u64) -> (i64, i64) {
        let (a, b) = (self.a as i64, self.b as i64);
        if a == 0 {
            return (0, b - i as i64);
        }
        if b == 0 {
            return (i as i64, 0);
        }
        if i < self.x_a {
            return (i as i64, self.region1_y(i) as i64);
        }
        let w = i - self.x_a;
        if let Some(&p) = self.walked.get(w as usize) {
            return p;
        }
        let y = self.y_w - (w - self.walked.len() as u64 + 1);
        (self.x_w.max(self.region2_x(y)) as i64, y as i64)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn quadrant(a: i64, b: i64) -> Vec<(i64, i64)> {
        MidpointQuadrant::<i64>::new(a, b).collect()
    }

    #[test]
    fn degenerate_ellipses_are_segments() {
        assert_eq!(quadrant(0, 3), [(0, 3), (0, 2), (0, 1), (0, 0)]);
        assert_eq!(quadrant(3, 0), [(0, 0), (1, 0), (2, 0), (3, 0)]);
        assert_eq!(quadrant(0, 0), [(0, 0)]);
        assert_eq!(ellipse((0, 0), 2, 0).unwrap().count(), 5);
    }

    #[test]
    fn flat_ellipses_reach_their_ends() {
        // Region 1 jumps to y = 0 at x = 9; the catch-up completes the run to (10, 0).
        assert_eq!(
            quadrant(10, 1),
            [
                (0, 1),
                (1, 1),
                (2, 1),
                (3, 1),
                (4, 1),
                (5, 1),
                (6, 1),
                (7, 1),
                (8, 1),
                (9, 0),
                (10, 0)
            ]
        );
        // Region 1 stops at (4, 1); the midpoint (4½, 1) is inside, so row 1 continues to x = 5.
        assert_eq!(
            quadrant(6, 2),
            [(0, 2), (1, 2), (2, 2), (3, 2), (4, 1), (5, 1), (6, 0)]
        );
    }

    #[test]
    fn region_change_condition_of_slide_73() {
        for (a, b) in [(8, 6), (20, 5), (5, 20), (100, 37)] {
            let steps: Vec<_> = MidpointQuadrant::<i64>::new(a, b).trace().collect();
            let region1 = |s: &EllipseStep| a * a * (2 * s.y - 1) > 2 * b * b * (s.x + 1);
            let ones = steps.iter().take_while(|s| s.region == Region::One);
            assert!(ones.clone().all(region1));
            let next = &steps[ones.count()];
            assert!(next.region != Region::One && !region1(next));
            // d₁ starts at 4F(1, b − ½) = 4b² − 4a²b + a².
            assert_eq!(
                steps[0].d,
                Some(i128::from(4 * b * b - 4 * a * a * b + a * a))
            );
        }
    }

    #[test]
    fn narrow_and_wide_arithmetic_agree() {
        for (a, b) in [(7, 3), (20, 13), (1, 9), (100, 99)] {
            let narrow: Vec<_> = MidpointQuadrant::<i64>::new(a, b).collect();
            let wide: Vec<_> = MidpointQuadrant::<i128>::new(a, b).collect();
            assert_eq!(narrow, wide);
        }
    }

    #[test]
    fn bad_semi_axes_are_errors() {
        assert!(ellipse((0, 0), -1, 2).is_err());
        assert!(ellipse((0, 0), 2, MAX_SEMI_AXIS + 1).is_err());
        assert!(ellipse((i32::MIN, 0), 1, 1).is_err());
        assert!(trace(-3, 3).is_err());
    }
}
