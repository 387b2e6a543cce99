//! Line scan conversion (slides 45–56): the basic incremental algorithm ([`Dda`]) and the
//! midpoint algorithm ([`Midpoint`], Bresenham's), in all eight octants.
//!
//! Both step one pixel at a time along the *major* axis (the one with the larger |Δ|; x when
//! |Δx| = |Δy|) from `p0` to `p1`, so a line has max(|Δx|, |Δy|) + 1 pixels, both endpoints
//! included, 8-connected, each within half a pixel of the ideal line along the minor axis.
//!
//! **Midpoint** works in integers only. With a = |Δmajor|, b = |Δminor| the decision variable
//! is 2F at the midpoint: d_start = 2b − a (slide 51, 2dy − dx), then d += 2b after a straight
//! step (slide 50's Δ_E = dy, doubled) and d += 2(b − a) after a diagonal one (Δ_NE = dy − dx,
//! doubled). When the ideal line passes exactly through the midpoint (d = 0) the choice depends on
//! the direction, as slide 55 asks: going right (or up, for steep lines) the straight pixel is
//! chosen (E), going left (down) the diagonal one (SW), so a line and its reverse light the same
//! pixels.
//!
//! **DDA** (slide 47) adds the slope m to the minor coordinate each step and rounds,
//! Round(y) = ⌊y + ½⌋. The running coordinate is kept in 48.80 fixed point with m rounded up,
//! so the accumulated value never falls below the ideal one and stays within 2⁻⁴⁰ of it on any
//! line: the result is the ideal line rounded half up, identical to the midpoint line except
//! where the ideal line passes exactly through a midpoint. (In `f64`, as on the slide, a long
//! line drifts by many pixels.)
//!
//! Coordinates are `i32`; all arithmetic is `i64`/`i128` and cannot overflow, so every line is
//! accepted. [`Midpoint::clipped`] and [`Dda::clipped`] yield only the pixels in a rectangle, in
//! time proportional to them.

use super::{cell, monotone_range, Move, TraceRow};
use crate::canvas::{Pixel, PixelRect};

/// The geometry shared by both algorithms: which axis is major and the step signs.
#[derive(Clone, Copy, Debug)]
struct Axes {
    /// Start on the major and minor axes.
    major0: i64,
    minor0: i64,
    /// Step signs (±1) along the major and minor axes.
    major_step: i64,
    minor_step: i64,
    /// |Δmajor| and |Δminor| (b ≤ a).
    a: i64,
    b: i64,
    /// Whether x is the major axis.
    x_major: bool,
}

impl Axes {
    fn new(p0: Pixel, p1: Pixel) -> Axes {
        let dx = i64::from(p1.x) - i64::from(p0.x);
        let dy = i64::from(p1.y) - i64::from(p0.y);
        let x_major = dx.abs() >= dy.abs();
        let (major0, minor0, dmajor, dminor) = if x_major {
            (p0.x.into(), p0.y.into(), dx, dy)
        } else {
            (p0.y.into(), p0.x.into(), dy, dx)
        };
        Axes {
            major0,
            minor0,
            major_step: if dmajor < 0 { -1 } else { 1 },
            minor_step: if dminor < 0 { -1 } else { 1 },
            a: dmajor.abs(),
            b: dminor.abs(),
            x_major,
        }
    }

    /// Going right (x-major) or up (y-major): the direction in which a tie takes the straight
    /// pixel (slide 55).
    fn forward(&self) -> bool {
        self.major_step > 0
    }

    fn pixel(&self, major: i64, minor: i64) -> Pixel {
        // Every pixel lies between the i32 endpoints, so the casts are exact.
        if self.x_major {
            Pixel::new(major as i32, minor as i32)
        } else {
            Pixel::new(minor as i32, major as i32)
        }
    }

    /// The steps `i` in `0..=a` whose pixel lies inside `rect`, given the minor offset m(i)
    /// (non-decreasing in i) of the algorithm.
    fn visible_steps(
        &self,
        rect: &PixelRect,
        minor_offset: impl Fn(u64) -> i64,
    ) -> std::ops::Range<u64> {
        let n = self.a as u64 + 1;
        let (major_lo, major_hi, minor_lo, minor_hi) = if self.x_major {
            (rect.x_min, rect.x_max, rect.y_min, rect.y_max)
        } else {
            (rect.y_min, rect.y_max, rect.x_min, rect.x_max)
        };
        let along = monotone_range(
            n,
            |i| self.major0 + self.major_step * i as i64,
            self.major_step > 0,
            major_lo.into(),
            major_hi.into(),
        );
        let across = monotone_range(
            n,
            |i| self.minor0 + self.minor_step * minor_offset(i),
            self.minor_step > 0,
            minor_lo.into(),
            minor_hi.into(),
        );
        along.start.max(across.start)..along.end.min(across.end)
    }
}

/// The midpoint (Bresenham) line from `p0` to `p1`: an iterator of its pixels in order.
#[derive(Clone, Debug)]
pub struct Midpoint {
    axes: Axes,
    /// The current pixel on the major and minor axes.
    major: i64,
    minor: i64,
    /// 2F at the next midpoint.
    d: i64,
    /// The diagonal step is taken when d > threshold: 0 going forward, −1 (d ≥ 0) going back.
    threshold: i64,
    /// The step index of the current pixel and one past the last step to yield.
    step: u64,
    end: u64,
}

/// One step of the midpoint line's trace.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LineStep {
    /// Step number, 0 for the first pixel.
    pub step: u64,
    /// The pixel drawn at this step.
    pub x: i32,
    /// The pixel drawn at this step.
    pub y: i32,
    /// The decision variable 2F(M) at the midpoint towards the next pixel (none after the last).
    pub d: Option<i64>,
    /// The move to the next pixel (none after the last).
    pub choice: Option<Move>,
}

impl TraceRow for LineStep {
    const HEADER: &'static [&'static str] = &["step", "x", "y", "d", "choice"];
    fn cells(&self) -> Vec<String> {
        vec![
            self.step.to_string(),
            self.x.to_string(),
            self.y.to_string(),
            cell(self.d),
            cell(self.choice),
        ]
    }
}

impl Midpoint {
    /// The whole line.
    pub fn new(p0: impl Into<Pixel>, p1: impl Into<Pixel>) -> Midpoint {
        let axes = Axes::new(p0.into(), p1.into());
        Midpoint::starting_at(axes, 0, axes.a as u64 + 1)
    }

    /// The pixels of the line from `p0` to `p1` that lie inside `rect`, in the same order, in
    /// time proportional to their number.
    pub fn clipped(p0: impl Into<Pixel>, p1: impl Into<Pixel>, rect: PixelRect) -> Midpoint {
        let axes = Axes::new(p0.into(), p1.into());
        let steps = axes.visible_steps(&rect, |i| midpoint_offset(&axes, i));
        Midpoint::starting_at(axes, steps.start, steps.end)
    }

    /// The algorithm's state at step `i`, computed exactly (i128) rather than by iterating.
    fn starting_at(axes: Axes, i: u64, end: u64) -> Midpoint {
        let m = midpoint_offset(&axes, i);
        let (a, b) = (i128::from(axes.a), i128::from(axes.b));
        // d_i = 2F at the midpoint after pixel i = 2b(i+1) − 2a·m_i − a; |d_i| ≤ 2a.
        let d = 2 * b * (i128::from(i) + 1) - 2 * a * i128::from(m) - a;
        Midpoint {
            axes,
            major: axes.major0 + axes.major_step * i as i64,
            minor: axes.minor0 + axes.minor_step * m,
            d: d as i64,
            threshold: if axes.forward() { 0 } else { -1 },
            step: i,
            end,
        }
    }

    /// The start value of the decision variable, d_start = 2·|Δminor| − |Δmajor| (slide 51).
    pub fn d_start(&self) -> i64 {
        2 * self.axes.b - self.axes.a
    }

    /// The increments of d after a straight and after a diagonal step: 2b and 2(b − a), the
    /// slides' Δ_E = dy and Δ_NE = dy − dx, doubled.
    pub fn increments(&self) -> (i64, i64) {
        (2 * self.axes.b, 2 * (self.axes.b - self.axes.a))
    }

    /// The trace: one row per pixel with the decision variable and the move it chooses (also
    /// at the last pixel of a clipped line, whose next pixel lies outside).
    pub fn trace(self) -> impl Iterator<Item = LineStep> {
        let mut line = self;
        std::iter::from_fn(move || {
            let pixel = line.peek()?;
            let (step, d) = (line.step, line.d);
            let choice = (step < line.axes.a as u64).then(|| {
                let minor = line.minor
                    + if d > line.threshold {
                        line.axes.minor_step
                    } else {
                        0
                    };
                let next = line.axes.pixel(line.major + line.axes.major_step, minor);
                Move::between(pixel, next).expect("a step moves to a neighbour")
            });
            line.next();
            Some(LineStep {
                step,
                x: pixel.x,
                y: pixel.y,
                d: choice.map(|_| d),
                choice,
            })
        })
    }

    fn peek(&self) -> Option<Pixel> {
        (self.step < self.end).then(|| self.axes.pixel(self.major, self.minor))
    }
}

/// The midpoint algorithm's minor-axis offset after `i` steps: the integer nearest to b·i/a,
/// ties towards the start going forward and away from it going back (slide 55).
fn midpoint_offset(axes: &Axes, i: u64) -> i64 {
    if axes.a == 0 {
        return 0;
    }
    let (a, b, i) = (i128::from(axes.a), i128::from(axes.b), i128::from(i));
    let m = if axes.forward() {
        // ⌈(2bi − a) / 2a⌉
        -((a - 2 * b * i).div_euclid(2 * a))
    } else {
        // ⌊(2bi + a) / 2a⌋
        (2 * b * i + a).div_euclid(2 * a)
    };
    m as i64
}

impl Iterator for Midpoint {
    type Item = Pixel;

    #[inline]
    fn next(&mut self) -> Option<Pixel> {
        if self.step >= self.end {
            return None;
        }
        let p = self.axes.pixel(self.major, self.minor);
        self.step += 1;
        self.major += self.axes.major_step;
        if self.d > self.threshold {
            self.minor += self.axes.minor_step;
            self.d += 2 * (self.axes.b - self.axes.a);
        } else {
            self.d += 2 * self.axes.b;
        }
        Some(p)
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        let n = usize::try_from(self.end.saturating_sub(self.step)).unwrap_or(usize::MAX);
        (n, Some(n))
    }
}

/// Fractional bits of the DDA's fixed-point minor coordinate.
const DDA_FRACTION_BITS: u32 = 80;

/// The basic incremental (DDA) line from `p0` to `p1`: an iterator of its pixels in order.
#[derive(Clone, Debug)]
pub struct Dda {
    axes: Axes,
    major: i64,
    /// The exact-so-far minor coordinate in 48.80 fixed point, and its per-step increment m.
    minor: i128,
    slope: i128,
    step: u64,
    end: u64,
}

/// One step of the DDA's trace.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DdaStep {
    /// Step number, 0 for the first pixel.
    pub step: u64,
    /// The pixel drawn at this step.
    pub x: i32,
    /// The pixel drawn at this step.
    pub y: i32,
    /// The running (unrounded) minor coordinate: y for shallow lines, x for steep ones.
    pub minor: f64,
    /// The slope m added each step.
    pub m: f64,
}

impl TraceRow for DdaStep {
    const HEADER: &'static [&'static str] = &["step", "x", "y", "minor", "m"];
    fn cells(&self) -> Vec<String> {
        vec![
            self.step.to_string(),
            self.x.to_string(),
            self.y.to_string(),
            format!("{:.4}", self.minor),
            format!("{:.4}", self.m),
        ]
    }
}

impl Dda {
    /// The whole line.
    pub fn new(p0: impl Into<Pixel>, p1: impl Into<Pixel>) -> Dda {
        let axes = Axes::new(p0.into(), p1.into());
        Dda::starting_at(axes, 0, axes.a as u64 + 1)
    }

    /// The pixels of the line inside `rect`, in order, in time proportional to their number.
    pub fn clipped(p0: impl Into<Pixel>, p1: impl Into<Pixel>, rect: PixelRect) -> Dda {
        let axes = Axes::new(p0.into(), p1.into());
        let slope = dda_slope(&axes);
        // The pixel's minor coordinate is minor0 + Round(m·i); the offset counts along minor_step.
        let steps = axes.visible_steps(&rect, |i| {
            round_fixed(slope * i128::from(i)) as i64 * axes.minor_step
        });
        Dda::starting_at(axes, steps.start, steps.end)
    }

    fn starting_at(axes: Axes, i: u64, end: u64) -> Dda {
        let slope = dda_slope(&axes);
        Dda {
            axes,
            major: axes.major0 + axes.major_step * i as i64,
            minor: (i128::from(axes.minor0) << DDA_FRACTION_BITS) + slope * i128::from(i),
            slope,
            step: i,
            end,
        }
    }

    /// The trace: one row per pixel with the running coordinate before rounding.
    pub fn trace(self) -> impl Iterator<Item = DdaStep> {
        let mut line = self;
        let scale = (1u128 << DDA_FRACTION_BITS) as f64;
        std::iter::from_fn(move || {
            let (step, minor, m) = (
                line.step,
                line.minor as f64 / scale,
                line.slope as f64 / scale,
            );
            let p = line.next()?;
            Some(DdaStep {
                step,
                x: p.x,
                y: p.y,
                minor,
                m,
            })
        })
    }
}

/// m = Δminor/Δmajor in fixed point, rounded up (so the running value never undershoots).
fn dda_slope(axes: &Axes) -> i128 {
    if axes.a == 0 {
        return 0;
    }
    let num = i128::from(axes.b * axes.minor_step) << DDA_FRACTION_BITS;
    let a = i128::from(axes.a);
    -((-num).div_euclid(a))
}

/// ⌊v + ½⌋ of a fixed-point value.
fn round_fixed(v: i128) -> i128 {
    (v + (1i128 << (DDA_FRACTION_BITS - 1))) >> DDA_FRACTION_BITS
}

impl Iterator for Dda {
    type Item = Pixel;

    #[inline]
    fn next(&mut self) -> Option<Pixel> {
        if self.step >= self.end {
            return None;
        }
        let p = self.axes.pixel(self.major, round_fixed(self.minor) as i64);
        self.step += 1;
        self.major += self.axes.major_step;
        self.minor += self.slope;
        Some(p)
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        let n = usize::try_from(self.end.saturating_sub(self.step)).unwrap_or(usize::MAX);
        (n, Some(n))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pixels(it: impl Iterator<Item = Pixel>) -> Vec<(i32, i32)> {
        it.map(|p| (p.x, p.y)).collect()
    }

    #[test]
    fn slide_example_0_0_to_8_3() {
        // d_start = 2·3 − 8 = −2; Δ_E = 6, Δ_NE = −10.
        let line = Midpoint::new((0, 0), (8, 3));
        assert_eq!(line.d_start(), -2);
        assert_eq!(line.increments(), (6, -10));
        assert_eq!(
            pixels(line),
            [
                (0, 0),
                (1, 0),
                (2, 1),
                (3, 1),
                (4, 1),
                (5, 2),
                (6, 2),
                (7, 3),
                (8, 3)
            ]
        );
        let trace: Vec<_> = Midpoint::new((0, 0), (8, 3)).trace().collect();
        let ds: Vec<_> = trace.iter().map(|s| s.d).collect();
        assert_eq!(
            ds,
            [
                Some(-2),
                Some(4),
                Some(-6),
                Some(0),
                Some(6),
                Some(-4),
                Some(2),
                Some(-8),
                None
            ]
        );
        assert_eq!(trace[3].choice, Some(Move::E)); // d = 0 going right: E
    }

    #[test]
    fn ties_are_broken_towards_the_same_pixels_both_ways() {
        // 0 0 → 4 2 passes through the midpoints (1, ½) and (3, 1½).
        let forward = pixels(Midpoint::new((0, 0), (4, 2)));
        assert_eq!(forward, [(0, 0), (1, 0), (2, 1), (3, 1), (4, 2)]);
        let mut back = pixels(Midpoint::new((4, 2), (0, 0)));
        back.reverse();
        assert_eq!(back, forward);
        let trace: Vec<_> = Midpoint::new((4, 2), (0, 0)).trace().collect();
        assert_eq!((trace[0].d, trace[0].choice), (Some(0), Some(Move::SW)));
    }

    #[test]
    fn single_points_and_axis_lines() {
        assert_eq!(pixels(Midpoint::new((5, 5), (5, 5))), [(5, 5)]);
        assert_eq!(pixels(Dda::new((5, 5), (5, 5))), [(5, 5)]);
        assert_eq!(
            pixels(Midpoint::new((0, 3), (0, 0))),
            [(0, 3), (0, 2), (0, 1), (0, 0)]
        );
        assert_eq!(
            pixels(Dda::new((2, 1), (-1, 1))),
            [(2, 1), (1, 1), (0, 1), (-1, 1)]
        );
        assert_eq!(
            pixels(Midpoint::new((0, 0), (-2, -2))),
            [(0, 0), (-1, -1), (-2, -2)]
        );
    }

    #[test]
    fn dda_rounds_half_up() {
        // 0 0 → 4 2: y = ½ at x = 1 rounds up to 1.
        assert_eq!(
            pixels(Dda::new((0, 0), (4, 2))),
            [(0, 0), (1, 1), (2, 1), (3, 2), (4, 2)]
        );
    }

    #[test]
    fn huge_lines_clip_at_once() {
        let rect = PixelRect::of_size(256, 256).unwrap();
        let (p0, p1) = (
            Pixel::new(-1_000_000_000, -1_000_000_000),
            Pixel::new(1_000_000_000, 1_000_000_000),
        );
        let got = pixels(Midpoint::clipped(p0, p1, rect));
        assert_eq!(got, (0..256).map(|i| (i, i)).collect::<Vec<_>>());
        let extreme = pixels(Midpoint::clipped(
            Pixel::new(i32::MIN, i32::MIN + 7),
            Pixel::new(i32::MAX, i32::MAX - 3),
            rect,
        ));
        assert!(!extreme.is_empty() && extreme.len() <= 256);
        assert!(pixels(Dda::clipped(p0, Pixel::new(1_000_000_000, -5), rect)).is_empty());
    }
}
