//! Line styles (slides 143–149).
//!
//! [`LineStipple`] is glLineStipple's: a 16-bit pattern and a repeat factor (clamped to
//! 1..=256, as OpenGL does). A counter s counts the pixels drawn; pixel s is drawn when bit
//! ⌊s / factor⌋ mod 16 is set, starting from the low-order bit (slide 148: 0x3F07 reads
//! 1110000011111100 from the first pixel on). The counter continues across the segments of a
//! strip or loop and restarts with each new primitive ([`stippled_strip`]).
//!
//! A mask counted in pixels makes dashes longer on diagonals (a pixel step there is √2 long,
//! slide 146). [`dashed`] is the slides' remedy: dashes measured by length along the line.

use super::line;
use crate::canvas::Pixel;
use crate::error::{Error, Result};

/// glLineStipple's state: factor and pattern.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct LineStipple {
    factor: u32,
    pattern: u16,
}

impl LineStipple {
    /// A stipple; the factor is clamped to [1, 256] as glLineStipple does.
    pub fn new(factor: i32, pattern: u16) -> LineStipple {
        LineStipple {
            factor: factor.clamp(1, 256) as u32,
            pattern,
        }
    }

    /// The repeat factor.
    pub fn factor(&self) -> u32 {
        self.factor
    }

    /// The pattern.
    pub fn pattern(&self) -> u16 {
        self.pattern
    }

    /// Whether the pixel with counter value `s` is drawn.
    #[inline]
    pub fn is_on(&self, s: u64) -> bool {
        self.pattern >> ((s / u64::from(self.factor)) % 16) & 1 == 1
    }

    /// The pattern as the slides write it: the first pixel's bit first, `factor` times each.
    pub fn as_bits(&self) -> String {
        (0..16 * u64::from(self.factor))
            .map(|s| if self.is_on(s) { '1' } else { '0' })
            .collect()
    }
}

/// The midpoint line from `p0` to `p1` with the stipple applied, counter starting at 0.
pub fn stippled_line(
    p0: impl Into<Pixel>,
    p1: impl Into<Pixel>,
    stipple: LineStipple,
) -> impl Iterator<Item = Pixel> {
    line::Midpoint::new(p0, p1)
        .zip(0u64..)
        .filter_map(move |(p, s)| stipple.is_on(s).then_some(p))
}

/// One pixel of a stippled line's trace.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StippleStep {
    /// The stipple counter s (the pixel's step along the line).
    pub step: u64,
    /// The pixel.
    pub x: i32,
    /// The pixel.
    pub y: i32,
    /// The pattern bit that decides it, ⌊s / factor⌋ mod 16.
    pub bit: u32,
    /// Whether it is drawn.
    pub drawn: bool,
}

impl super::TraceRow for StippleStep {
    const HEADER: &'static [&'static str] = &["step", "x", "y", "bit", "drawn"];
    fn cells(&self) -> Vec<String> {
        vec![
            self.step.to_string(),
            self.x.to_string(),
            self.y.to_string(),
            self.bit.to_string(),
            if self.drawn { "yes" } else { "no" }.to_string(),
        ]
    }
}

/// The trace of a stippled line inside `rect`: every pixel of the line there with its counter
/// and pattern bit (the counter is the step along the whole line, so clipping does not shift the
/// pattern).
pub fn stippled_trace(
    p0: impl Into<Pixel>,
    p1: impl Into<Pixel>,
    stipple: LineStipple,
    rect: crate::canvas::PixelRect,
) -> impl Iterator<Item = StippleStep> {
    line::Midpoint::clipped(p0, p1, rect)
        .trace()
        .map(move |s| StippleStep {
            step: s.step,
            x: s.x,
            y: s.y,
            bit: ((s.step / u64::from(stipple.factor)) % 16) as u32,
            drawn: stipple.is_on(s.step),
        })
}

/// A stippled line strip (or loop when `closed`): one counter across all its segments. A
/// segment's first pixel is the previous segment's last one, so it is drawn (and counted) once.
pub fn stippled_strip(points: &[Pixel], stipple: LineStipple, closed: bool) -> Vec<Pixel> {
    let mut out = Vec::new();
    let mut s = 0u64;
    let n = points.len();
    let segments = match n {
        0 => 0,
        1 => {
            if stipple.is_on(0) {
                out.push(points[0]);
            }
            0
        }
        _ if closed => n,
        _ => n - 1,
    };
    for k in 0..segments {
        let (a, b) = (points[k], points[(k + 1) % n]);
        let skip_first = k > 0;
        // A closed loop's last pixel is its first: not drawn twice.
        let skip_last = closed && k == segments - 1;
        let pixels: Vec<Pixel> = line::Midpoint::new(a, b).collect();
        let end = pixels.len() - usize::from(skip_last && pixels.len() > 1);
        for &p in &pixels[usize::from(skip_first)..end.max(usize::from(skip_first))] {
            if stipple.is_on(s) {
                out.push(p);
            }
            s += 1;
        }
    }
    out
}

/// OpenGL's line primitives.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum LineMode {
    /// GL_LINES: separate segments from consecutive pairs of points; the counter restarts for
    /// each.
    Lines,
    /// GL_LINE_STRIP: one counter along the whole strip.
    Strip,
    /// GL_LINE_LOOP: a strip closed back to its first point.
    Loop,
}

/// Stippled lines as OpenGL draws them between pixel centres: every segment is half-open — its
/// first pixel drawn, its last not (the diamond-exit rule of the specification, §3.5, for
/// endpoints at pixel centres) — and the stipple counter restarts with each primitive (each
/// segment for [`LineMode::Lines`], once for strips and loops). Segments use the midpoint line,
/// which for horizontal, vertical and diagonal segments is exactly OpenGL's pixel set.
pub fn gl_stippled(points: &[Pixel], stipple: Option<LineStipple>, mode: LineMode) -> Vec<Pixel> {
    let segments: Vec<(Pixel, Pixel)> = match mode {
        LineMode::Lines => points.chunks_exact(2).map(|p| (p[0], p[1])).collect(),
        LineMode::Strip => points.windows(2).map(|p| (p[0], p[1])).collect(),
        LineMode::Loop if points.len() > 1 => (0..points.len())
            .map(|i| (points[i], points[(i + 1) % points.len()]))
            .collect(),
        LineMode::Loop => Vec::new(),
    };
    let mut out = Vec::new();
    let mut s = 0u64;
    for (a, b) in segments {
        if mode == LineMode::Lines {
            s = 0;
        }
        let n = line::Midpoint::new(a, b).count();
        for p in line::Midpoint::new(a, b).take(n - 1) {
            if stipple.is_none_or(|st| st.is_on(s)) {
                out.push(p);
            }
            s += 1;
        }
    }
    out
}

/// The midpoint line drawn in dashes measured along it: `pattern` alternates drawn and skipped
/// lengths in pixels (starting with drawn), repeated; pixel i, at distance i·L/n from `p0` along
/// the line (L its length, n its steps), is drawn when that distance falls in a drawn length.
/// Errors unless the lengths are finite, non-negative and sum to more than 0.
pub fn dashed(
    p0: impl Into<Pixel>,
    p1: impl Into<Pixel>,
    pattern: &[f64],
) -> Result<impl Iterator<Item = Pixel>> {
    let period: f64 = pattern.iter().sum();
    if pattern.is_empty()
        || pattern.iter().any(|v| !v.is_finite() || *v < 0.0)
        || period <= 0.0
        || !period.is_finite()
    {
        return Err(Error::Invalid {
            what: "dash pattern",
            detail: format!("{pattern:?}: lengths must be finite, non-negative and not all 0"),
        });
    }
    let (p0, p1) = (p0.into(), p1.into());
    let (dx, dy) = (
        f64::from(p1.x) - f64::from(p0.x),
        f64::from(p1.y) - f64::from(p0.y),
    );
    let steps = dx.abs().max(dy.abs());
    let step_length = if steps > 0.0 {
        dx.hypot(dy) / steps
    } else {
        0.0
    };
    let pattern = pattern.to_vec();
    Ok(line::Midpoint::new(p0, p1)
        .zip(0u64..)
        .filter_map(move |(p, i)| {
            let mut d = (i as f64 * step_length) % period;
            for (k, &len) in pattern.iter().enumerate() {
                if d < len {
                    return (k % 2 == 0).then_some(p);
                }
                d -= len;
            }
            None
        }))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slide_148_patterns() {
        assert_eq!(LineStipple::new(1, 0x3F07).as_bits(), "1110000011111100");
        assert_eq!(
            LineStipple::new(2, 0x3F07).as_bits(),
            "11111100000000001111111111110000"
        );
        assert_eq!(LineStipple::new(0, 0xFFFF).factor(), 1);
        assert_eq!(LineStipple::new(1000, 1).factor(), 256);
    }

    #[test]
    fn the_counter_runs_across_a_strip() {
        let st = LineStipple::new(1, 0x5555); // every other pixel
        let strip = stippled_strip(
            &[Pixel::new(0, 0), Pixel::new(4, 0), Pixel::new(4, 4)],
            st,
            false,
        );
        // 9 distinct pixels counted 0..8: even counters drawn.
        assert_eq!(
            strip,
            [
                Pixel::new(0, 0),
                Pixel::new(2, 0),
                Pixel::new(4, 0),
                Pixel::new(4, 2),
                Pixel::new(4, 4)
            ]
        );
        // Two separate lines each restart the counter.
        let a: Vec<_> = stippled_line((0, 0), (3, 0), st).collect();
        assert_eq!(a, [Pixel::new(0, 0), Pixel::new(2, 0)]);
        let square = stippled_strip(
            &[
                Pixel::new(0, 0),
                Pixel::new(4, 0),
                Pixel::new(4, 4),
                Pixel::new(0, 4),
            ],
            LineStipple::new(1, 0xFFFF),
            true,
        );
        assert_eq!(square.len(), 16);
    }

    #[test]
    fn gl_segments_are_half_open() {
        let pts = [Pixel::new(0, 0), Pixel::new(3, 0), Pixel::new(3, 2)];
        let strip = gl_stippled(&pts, None, LineMode::Strip);
        assert_eq!(
            strip,
            [
                Pixel::new(0, 0),
                Pixel::new(1, 0),
                Pixel::new(2, 0),
                Pixel::new(3, 0),
                Pixel::new(3, 1)
            ]
        );
        assert_eq!(gl_stippled(&pts, None, LineMode::Loop).len(), 3 + 2 + 3);
        // GL_LINES restarts the counter: pattern 0x0001 draws only each segment's first pixel.
        let lines = gl_stippled(
            &[
                Pixel::new(0, 0),
                Pixel::new(5, 0),
                Pixel::new(0, 1),
                Pixel::new(5, 1),
            ],
            Some(LineStipple::new(1, 1)),
            LineMode::Lines,
        );
        assert_eq!(lines, [Pixel::new(0, 0), Pixel::new(0, 1)]);
    }

    #[test]
    fn dashes_are_measured_by_length() {
        // 10 on, 10 off along a horizontal and a diagonal line: the horizontal dash has 10 pixels,
        // the diagonal one 10/√2 ≈ 7.
        let flat: Vec<_> = dashed((0, 0), (40, 0), &[10.0, 10.0]).unwrap().collect();
        let diagonal: Vec<_> = dashed((0, 0), (40, 40), &[10.0, 10.0])
            .unwrap()
            .take_while(|p| p.x < 10)
            .collect();
        assert_eq!(flat.iter().filter(|p| p.x < 20).count(), 10);
        assert_eq!(diagonal.len(), 8);
        assert!(dashed((0, 0), (1, 1), &[]).is_err());
        assert!(dashed((0, 0), (1, 1), &[f64::NAN]).is_err());
        assert!(dashed((0, 0), (1, 1), &[0.0, 0.0]).is_err());
    }
}
