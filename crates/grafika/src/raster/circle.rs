//! Circle scan conversion (slides 61–71). Each method computes part of the circle and mirrors
//! it: the explicit method a quarter (slide 61), the others an octant, x from 0 while x ≤ y,
//! mirrored eight ways (slide 63).
//!
//! - [`Algorithm::Explicit`]: y = √(R² − x²), rounded, for x from 0 to R (slide 61), mirrored
//!   four ways — exact integer square roots, so it is right for any radius. It is "not uniform":
//!   where the slope is steeper than −1 y jumps by more than a pixel per column, leaving gaps near
//!   the x axis.
//! - [`Algorithm::Polar`]: x = R·cos θ, y = R·sin θ for θ from 90° down to 45° in steps of 1/R
//!   radian and a last step onto 45° itself (slide 62), rounded, repeated points dropped; each
//!   step moves at most one pixel, so the outline has no gaps.
//! - [`Algorithm::Midpoint`]: the midpoint algorithm with first-order differences (slides
//!   64–69). Start (0, R) with h = 1 − R (h = d − ¼ keeps it integer, slide 68); choose E when
//!   h < 0 and add Δ_E = 2x_p + 3, otherwise SE and add Δ_SE = 2x_p − 2y_p + 5, where (x_p, y_p)
//!   is the pixel before the step (slide 66; slide 69's code increments x first, and its loop
//!   draws the x = y pixels twice — this follows the derivation). |x² + y² − R²| ≤ R for every
//!   pixel; 8-connected.
//! - [`Algorithm::Midpoint2`]: the same choices with second-order differences: Δ_E starts at 3
//!   and Δ_SE at 5 − 2R; every step adds 2 to Δ_E, and 2 (after E) or 4 (after SE) to Δ_SE.
//!
//! No pixel is yielded twice: points on the axes and the diagonal have only four distinct images.
//! Radii are 0 ≤ R ≤ i32::MAX with the whole circle inside `i32` coordinates; the arithmetic is
//! `i64` (`u128` for closed forms) and cannot overflow.
//!
//! Clipped drawing uses each algorithm's closed form: the midpoint pixel at column x is the y
//! with x² + (y − ½)² < R² ≤ x² + (y + ½)² (the choice rule, solved), which is what lets it
//! jump to where the circle enters a rectangle.

use super::symmetry::{check_reach, Clipped, ClosedPath, Symmetric, Symmetry};
use super::{ceil_sqrt, cell, partition_point, Move, TraceRow, EVERYWHERE};
use crate::canvas::{Pixel, PixelRect};
use crate::error::{Error, Result};

/// Which circle algorithm.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Algorithm {
    /// The midpoint algorithm, first-order differences.
    Midpoint,
    /// The midpoint algorithm, second-order differences.
    Midpoint2,
    /// The polar-coordinate method.
    Polar,
    /// The explicit y = √(R² − x²) method.
    Explicit,
}

impl Algorithm {
    /// All algorithms, in the slides' order of presentation.
    pub const ALL: [Algorithm; 4] = [
        Algorithm::Explicit,
        Algorithm::Polar,
        Algorithm::Midpoint,
        Algorithm::Midpoint2,
    ];

    /// The algorithm's command-line name.
    pub fn name(self) -> &'static str {
        match self {
            Algorithm::Midpoint => "midpoint",
            Algorithm::Midpoint2 => "midpoint2",
            Algorithm::Polar => "polar",
            Algorithm::Explicit => "explicit",
        }
    }

    /// Whether the algorithm promises an 8-connected outline.
    pub fn is_connected(self) -> bool {
        matches!(self, Algorithm::Midpoint | Algorithm::Midpoint2)
    }
}

impl std::str::FromStr for Algorithm {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        Algorithm::ALL
            .into_iter()
            .find(|a| a.name() == s)
            .ok_or_else(|| Error::Invalid {
                what: "circle algorithm",
                detail: format!(
                    "unknown algorithm '{s}' (expected midpoint, midpoint2, polar or explicit)"
                ),
            })
    }
}

/// The pixels of a circle, in the algorithm's order.
#[derive(Clone, Debug)]
pub struct Circle(Inner);

#[derive(Clone, Debug)]
enum Inner {
    First(Symmetric<MidpointOctant<false>>),
    Second(Symmetric<MidpointOctant<true>>),
    Midpoint(Clipped<MidpointArc>),
    Polar(Clipped<PolarArc>),
    Explicit(Clipped<ExplicitArc>),
}

impl Iterator for Circle {
    type Item = Pixel;

    #[inline]
    fn next(&mut self) -> Option<Pixel> {
        match &mut self.0 {
            Inner::First(it) => it.next(),
            Inner::Second(it) => it.next(),
            Inner::Midpoint(it) => it.next(),
            Inner::Polar(it) => it.next(),
            Inner::Explicit(it) => it.next(),
        }
    }
}

pub(crate) fn checked(centre: Pixel, r: i64) -> Result<(i64, i64)> {
    if r < 0 {
        return Err(Error::Negative {
            what: "radius",
            value: r,
        });
    }
    check_reach("circle", centre, r)?;
    Ok((centre.x.into(), centre.y.into()))
}

/// The whole circle of radius `r` about `centre`, by `algorithm`.
pub fn circle(algorithm: Algorithm, centre: impl Into<Pixel>, r: i64) -> Result<Circle> {
    let c = checked(centre.into(), r)?;
    Ok(Circle(match algorithm {
        Algorithm::Midpoint => {
            Inner::First(Symmetric::new(MidpointOctant::new(r), Symmetry::Eight, c))
        }
        Algorithm::Midpoint2 => {
            Inner::Second(Symmetric::new(MidpointOctant::new(r), Symmetry::Eight, c))
        }
        _ => closed_form(algorithm, r, c, EVERYWHERE),
    }))
}

/// The pixels of the circle that lie inside `rect`, in the same order as [`circle`], in time
/// proportional to their number (plus O(log R)).
pub fn clipped(
    algorithm: Algorithm,
    centre: impl Into<Pixel>,
    r: i64,
    rect: PixelRect,
) -> Result<Circle> {
    let c = checked(centre.into(), r)?;
    Ok(Circle(closed_form(algorithm, r, c, rect)))
}

/// The algorithm's pixels inside `rect` from its closed form.
fn closed_form(algorithm: Algorithm, r: i64, c: (i64, i64), rect: PixelRect) -> Inner {
    match algorithm {
        // Both midpoint forms choose the same pixels, so they share the closed form.
        Algorithm::Midpoint | Algorithm::Midpoint2 => {
            Inner::Midpoint(Clipped::new(MidpointArc::new(r), Symmetry::Eight, c, rect))
        }
        Algorithm::Polar => Inner::Polar(Clipped::new(PolarArc::new(r), Symmetry::Eight, c, rect)),
        Algorithm::Explicit => {
            Inner::Explicit(Clipped::new(ExplicitArc::new(r), Symmetry::Four, c, rect))
        }
    }
}

/// The midpoint algorithm on the first octant (u = x, v = y), as the slides run it;
/// `SECOND_ORDER` selects the second-order-difference form.
#[derive(Clone, Debug)]
pub struct MidpointOctant<const SECOND_ORDER: bool> {
    x: i64,
    y: i64,
    h: i64,
    /// Δ_E and Δ_SE (maintained incrementally in the second-order form).
    delta_e: i64,
    delta_se: i64,
    done: bool,
}

/// One step of the midpoint circle's trace (first octant).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CircleStep {
    /// Step number, 0 for (0, R).
    pub step: u64,
    /// The octant pixel drawn at this step (mirrored into eight).
    pub x: i64,
    /// The octant pixel drawn at this step.
    pub y: i64,
    /// The decision variable h = F(M) − ¼ that chose the next step (none at the diagonal).
    pub h: Option<i64>,
    /// E or SE (none when the octant ends on the diagonal).
    pub choice: Option<Move>,
    /// Δ_E = 2x + 3 at this pixel.
    pub delta_e: i64,
    /// Δ_SE = 2x − 2y + 5 at this pixel.
    pub delta_se: i64,
}

impl TraceRow for CircleStep {
    const HEADER: &'static [&'static str] =
        &["step", "x", "y", "h", "choice", "delta_E", "delta_SE"];
    fn cells(&self) -> Vec<String> {
        vec![
            self.step.to_string(),
            self.x.to_string(),
            self.y.to_string(),
            cell(self.h),
            cell(self.choice),
            self.delta_e.to_string(),
            self.delta_se.to_string(),
        ]
    }
}

impl<const SECOND_ORDER: bool> MidpointOctant<SECOND_ORDER> {
    /// The octant of radius `r ≥ 0`.
    pub fn new(r: i64) -> Self {
        MidpointOctant {
            x: 0,
            y: r,
            h: 1 - r,
            delta_e: 3,
            delta_se: 5 - 2 * r,
            done: false,
        }
    }

    /// The trace of the octant, one row per pixel.
    pub fn trace(self) -> impl Iterator<Item = CircleStep> {
        let mut octant = self;
        let mut step = 0;
        std::iter::from_fn(move || {
            if octant.done {
                return None;
            }
            let (x, y, h) = (octant.x, octant.y, octant.h);
            let (delta_e, delta_se) = if SECOND_ORDER {
                (octant.delta_e, octant.delta_se)
            } else {
                (2 * x + 3, 2 * x - 2 * y + 5)
            };
            octant.next();
            // The last step may lead past the diagonal (and so draw nothing); it is still shown.
            let stepped = octant.x != x;
            let choice = stepped.then_some(if octant.y < y { Move::SE } else { Move::E });
            let row = CircleStep {
                step,
                x,
                y,
                h: choice.map(|_| h),
                choice,
                delta_e,
                delta_se,
            };
            step += 1;
            Some(row)
        })
    }
}

impl<const SECOND_ORDER: bool> Iterator for MidpointOctant<SECOND_ORDER> {
    type Item = (i64, i64);

    #[inline]
    fn next(&mut self) -> Option<(i64, i64)> {
        if self.done {
            return None;
        }
        let point = (self.x, self.y);
        if self.x < self.y {
            if SECOND_ORDER {
                if self.h < 0 {
                    self.h += self.delta_e;
                    self.delta_se += 2;
                } else {
                    self.h += self.delta_se;
                    self.delta_se += 4;
                    self.y -= 1;
                }
                self.delta_e += 2;
            } else if self.h < 0 {
                self.h += 2 * self.x + 3;
            } else {
                self.h += 2 * (self.x - self.y) + 5;
                self.y -= 1;
            }
            self.x += 1;
        }
        // Past the diagonal the octant is done; its mirror image covers the rest.
        self.done = self.x > self.y || point == (self.x, self.y);
        Some(point)
    }
}

/// The number of octant columns 0..n with x ≤ y(x), for a non-increasing y.
fn octant_len(r: i64, y: impl Fn(i64) -> i64) -> u64 {
    partition_point(r as u64 + 1, |x| x as i64 <= y(x as i64))
}

/// The midpoint circle's octant in closed form.
#[derive(Clone, Debug)]
pub(crate) struct MidpointArc {
    r: i64,
    len: u64,
}

impl MidpointArc {
    pub(crate) fn new(r: i64) -> Self {
        MidpointArc {
            r,
            len: octant_len(r, |x| midpoint_y(r, x)),
        }
    }
}

/// The midpoint circle's y at column x: the y with (2y − 1)² < 4R² − 4x² ≤ (2y + 1)².
fn midpoint_y(r: i64, x: i64) -> i64 {
    let s = 4 * (r as u128 * r as u128) - 4 * (x as u128 * x as u128);
    let c = ceil_sqrt(s).max(1);
    let q = if c % 2 == 0 { c + 1 } else { c };
    ((q - 1) / 2) as i64
}

impl ClosedPath for MidpointArc {
    fn len(&self) -> u64 {
        self.len
    }
    fn at(&self, i: u64) -> (i64, i64) {
        (i as i64, midpoint_y(self.r, i as i64))
    }
}

/// The explicit method's quarter: y = round(√(R² − x²)) for x = 0 ..= R.
#[derive(Clone, Debug)]
struct ExplicitArc {
    r: i64,
}

impl ExplicitArc {
    fn new(r: i64) -> Self {
        ExplicitArc { r }
    }
}

/// ⌊√(R² − x²) + ½⌋ exactly: the largest y with (2y − 1)² ≤ 4(R² − x²).
fn explicit_y(r: i64, x: i64) -> i64 {
    let s = 4 * (r as u128 * r as u128 - x as u128 * x as u128);
    s.isqrt().div_ceil(2) as i64
}

impl ClosedPath for ExplicitArc {
    fn len(&self) -> u64 {
        self.r as u64 + 1
    }
    fn at(&self, i: u64) -> (i64, i64) {
        (i as i64, explicit_y(self.r, i as i64))
    }
}

/// The polar method's octant: θ = 90° − k/R for k = 0 ..= ⌊R·π/4⌋, then θ = 45°.
#[derive(Clone, Debug)]
struct PolarArc {
    r: i64,
}

impl PolarArc {
    fn new(r: i64) -> Self {
        PolarArc { r }
    }

    /// The angle from the y axis (90° − θ) of step k, in radians: k/R, and exactly 45° for the
    /// last step, so the octant ends on the diagonal and meets its mirror image without a gap.
    fn angle(&self, k: u64) -> f64 {
        if self.r == 0 {
            0.0
        } else {
            (k as f64 / self.r as f64).min(std::f64::consts::FRAC_PI_4)
        }
    }
}

impl ClosedPath for PolarArc {
    fn len(&self) -> u64 {
        if self.r == 0 {
            1
        } else {
            (self.r as f64 * std::f64::consts::FRAC_PI_4).floor() as u64 + 2
        }
    }
    fn at(&self, k: u64) -> (i64, i64) {
        let a = self.angle(k);
        let r = self.r as f64;
        ((r * a.sin()).round() as i64, (r * a.cos()).round() as i64)
    }
    fn repeats(&self, k: u64) -> bool {
        k > 0 && self.at(k) == self.at(k - 1)
    }
}

/// One step of the polar method's trace.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PolarStep {
    /// Step number k.
    pub step: u64,
    /// θ in degrees.
    pub theta: f64,
    /// The rounded octant point.
    pub x: i64,
    /// The rounded octant point.
    pub y: i64,
    /// Whether the point repeats the previous one (and is not drawn again).
    pub repeated: bool,
}

impl TraceRow for PolarStep {
    const HEADER: &'static [&'static str] = &["step", "theta", "x", "y", "drawn"];
    fn cells(&self) -> Vec<String> {
        vec![
            self.step.to_string(),
            format!("{:.4}", self.theta),
            self.x.to_string(),
            self.y.to_string(),
            if self.repeated { "no" } else { "yes" }.to_string(),
        ]
    }
}

/// One step of the explicit method's trace.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ExplicitStep {
    /// Step number (= x).
    pub step: u64,
    /// The column.
    pub x: i64,
    /// √(R² − x²).
    pub exact: f64,
    /// The rounded y.
    pub y: i64,
}

impl TraceRow for ExplicitStep {
    const HEADER: &'static [&'static str] = &["step", "x", "sqrt(R^2-x^2)", "y"];
    fn cells(&self) -> Vec<String> {
        vec![
            self.step.to_string(),
            self.x.to_string(),
            format!("{:.4}", self.exact),
            self.y.to_string(),
        ]
    }
}

/// The polar method's trace over its octant.
pub fn polar_trace(r: i64) -> Result<impl Iterator<Item = PolarStep>> {
    checked(Pixel::default(), r)?;
    let arc = PolarArc::new(r);
    Ok((0..arc.len()).map(move |k| {
        let (x, y) = arc.at(k);
        PolarStep {
            step: k,
            theta: 90.0 - arc.angle(k).to_degrees(),
            x,
            y,
            repeated: arc.repeats(k),
        }
    }))
}

/// The explicit method's trace over its quarter.
pub fn explicit_trace(r: i64) -> Result<impl Iterator<Item = ExplicitStep>> {
    checked(Pixel::default(), r)?;
    let arc = ExplicitArc::new(r);
    Ok((0..arc.len()).map(move |i| {
        let (x, y) = arc.at(i);
        ExplicitStep {
            step: i,
            x,
            exact: ((r as f64).powi(2) - (x as f64).powi(2)).sqrt(),
            y,
        }
    }))
}

/// The midpoint trace (first- or second-order form) over the octant.
pub fn midpoint_trace(r: i64, second_order: bool) -> Result<Box<dyn Iterator<Item = CircleStep>>> {
    checked(Pixel::default(), r)?;
    Ok(if second_order {
        Box::new(MidpointOctant::<true>::new(r).trace())
    } else {
        Box::new(MidpointOctant::<false>::new(r).trace())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn octant<const S: bool>(r: i64) -> Vec<(i64, i64)> {
        MidpointOctant::<S>::new(r).collect()
    }

    #[test]
    fn radius_eight_octant() {
        // R = 8: the step from (5, 6) goes SE to (6, 5), past the diagonal, which ends the octant.
        assert_eq!(
            octant::<false>(8),
            [(0, 8), (1, 8), (2, 8), (3, 7), (4, 7), (5, 6)]
        );
        assert_eq!(octant::<true>(8), octant::<false>(8));
    }

    #[test]
    fn small_radii() {
        assert_eq!(circle(Algorithm::Midpoint, (0, 0), 0).unwrap().count(), 1);
        let r1: Vec<_> = circle(Algorithm::Midpoint, (0, 0), 1).unwrap().collect();
        assert_eq!(r1.len(), 4);
        for a in Algorithm::ALL {
            assert_eq!(
                circle(a, (3, 4), 0).unwrap().collect::<Vec<_>>(),
                [Pixel::new(3, 4)]
            );
        }
    }

    #[test]
    fn trace_increments_follow_slide_66() {
        for second in [false, true] {
            for row in midpoint_trace(17, second).unwrap() {
                assert_eq!(row.delta_e, 2 * row.x + 3);
                assert_eq!(row.delta_se, 2 * row.x - 2 * row.y + 5);
            }
        }
        let first: Vec<_> = midpoint_trace(10, false).unwrap().collect();
        assert_eq!(first[0].h, Some(-9)); // h = 1 − R
    }

    #[test]
    fn bad_radii_are_errors() {
        assert!(circle(Algorithm::Midpoint, (0, 0), -1).is_err());
        assert!(circle(Algorithm::Polar, (i32::MAX, 0), 1).is_err());
        assert!(clipped(
            Algorithm::Midpoint,
            (0, 0),
            i64::from(i32::MAX) + 1,
            EVERYWHERE
        )
        .is_err());
        assert!("bresenham".parse::<Algorithm>().is_err());
    }

    #[test]
    fn huge_circle_clips_at_once() {
        let rect = PixelRect::of_size(256, 256).unwrap();
        let r = 1_000_000_000;
        let got: Vec<_> = clipped(Algorithm::Midpoint, (128, 128 - r as i32), r, rect)
            .unwrap()
            .collect();
        // The top of the circle crosses the canvas at y = 128: a nearly flat arc.
        assert!(got.len() >= 256 && got.len() < 300, "{}", got.len());
        assert!(got.iter().all(|p| rect.contains(*p)));
    }
}
