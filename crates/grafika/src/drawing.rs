//! Line drawings: what the hidden-line algorithms ([`crate::hidden`]) and the function plots
//! ([`crate::plot`]) produce — a list of 2D strokes — drawn afterwards, on a canvas with
//! grafika's own lines (antialiased, [`crate::raster::smooth`], or the midpoint line,
//! [`crate::raster::line`]) or written as SVG, the vector form a line drawing is wanted in.
//!
//! Coordinates are pixels from the picture's top-left corner, x to the right and y down (what
//! [`crate::scene::camera::View::to_pixel`] gives): the centre of the top-left pixel is
//! (0.5, 0.5). Hidden parts can be kept as dashed, dotted or faint strokes (slide 285).

use crate::canvas::{Canvas, Pixel};
use crate::clip::{line::cohen_sutherland, Window};
use crate::color::Rgba8;
use crate::error::Result;
use crate::math::Vec2;
use crate::raster::{line::Midpoint, smooth::smooth_line};

/// How a stroke is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Style {
    /// A full line: a visible part.
    Solid,
    /// In dashes ([`Pen::dash`]).
    Dashed,
    /// In dots ([`Pen::dot`]).
    Dotted,
    /// A full line in [`Pen::faint`].
    Faint,
}

/// One straight stroke.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stroke {
    /// Where it starts, in pixels (y down).
    pub a: Vec2,
    /// Where it ends.
    pub b: Vec2,
    /// How it is drawn.
    pub style: Style,
}

/// A picture made of strokes.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Drawing {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// The strokes, drawn in order.
    pub strokes: Vec<Stroke>,
}

/// How strokes are put on a canvas or into SVG.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pen {
    /// Antialiased lines of [`Pen::width`] (true) or one-pixel midpoint lines (false).
    pub antialias: bool,
    /// The antialiased line's width in pixels (SVG's stroke width).
    pub width: f64,
    /// The colour of solid, dashed and dotted strokes.
    pub color: Rgba8,
    /// The colour of faint strokes.
    pub faint: Rgba8,
    /// The paper.
    pub background: Rgba8,
    /// Dashes: drawn length, gap, in pixels, measured from each stroke's start.
    pub dash: [f64; 2],
    /// Dots: drawn length, gap.
    pub dot: [f64; 2],
}

impl Default for Pen {
    fn default() -> Pen {
        Pen {
            antialias: true,
            width: 1.25,
            color: Rgba8::BLACK,
            faint: Rgba8::rgb(178, 178, 178),
            background: Rgba8::WHITE,
            dash: [6.0, 4.0],
            dot: [1.25, 3.0],
        }
    }
}

impl Pen {
    /// The pieces of `s` that are inked, clipped to a window a few pixels larger than the
    /// `width × height` picture (so nothing far outside it is ever rasterized).
    fn pieces(&self, s: &Stroke, width: u32, height: u32) -> Vec<(Vec2, Vec2)> {
        let margin = 2.0 + self.width;
        let window = Window {
            x_min: -margin,
            y_min: -margin,
            x_max: f64::from(width) + margin,
            y_max: f64::from(height) + margin,
        };
        // Cohen–Sutherland cuts at the window's edges by their own coordinates, exact however far
        // away the ends are (a parametric clip loses the piece in rounding).
        let Some((a, b)) = cohen_sutherland(s.a, s.b, &window).0 else {
            return Vec::new();
        };
        let pattern = match s.style {
            Style::Solid | Style::Faint => return vec![(a, b)],
            Style::Dashed => self.dash,
            Style::Dotted => self.dot,
        };
        // The pattern is measured from the stroke's own start, clipped or not: the clipped
        // piece starts `phase` into a period.
        let len = (s.b - s.a).length();
        let period = pattern[0] + pattern[1];
        if !(len.is_finite() && period > 0.0 && pattern[0] > 0.0) {
            return vec![(a, b)];
        }
        let phase = (a - s.a).length().rem_euclid(period);
        let piece = b - a;
        let l = piece.length();
        if l == 0.0 {
            return Vec::new();
        }
        let mut out = Vec::new();
        // The clipped piece is at most the picture's diagonal long: a bounded loop.
        let mut t = -phase;
        while t < l {
            let (lo, hi) = (t.max(0.0), (t + pattern[0]).min(l));
            if hi > lo {
                out.push((a + piece * (lo / l), a + piece * (hi / l)));
            }
            t += period;
        }
        out
    }

    fn color_of(&self, style: Style) -> Rgba8 {
        match style {
            Style::Faint => self.faint,
            _ => self.color,
        }
    }
}

impl Drawing {
    /// An empty drawing of the given size.
    pub fn new(width: u32, height: u32) -> Drawing {
        Drawing {
            width,
            height,
            strokes: Vec::new(),
        }
    }

    /// Adds a stroke.
    pub fn push(&mut self, a: Vec2, b: Vec2, style: Style) {
        self.strokes.push(Stroke { a, b, style });
    }

    /// The drawing on a canvas with `pen`. Faint strokes go down first, so that full lines
    /// cross over them.
    pub fn to_canvas(&self, pen: &Pen) -> Result<Canvas> {
        let (w, h) = (self.width, self.height);
        let mut c = Canvas::filled(w, h, pen.background)?;
        let faint_first = self
            .strokes
            .iter()
            .filter(|s| s.style == Style::Faint)
            .chain(self.strokes.iter().filter(|s| s.style != Style::Faint));
        for s in faint_first {
            let color = pen.color_of(s.style);
            for (a, b) in pen.pieces(s, w, h) {
                // Canvas pixel (i, j) is the unit square about (i, j), rows bottom first.
                let to_canvas = |p: Vec2| (p.x - 0.5, f64::from(h) - p.y - 0.5);
                let (a, b) = (to_canvas(a), to_canvas(b));
                if pen.antialias {
                    for cov in smooth_line(a, b, pen.width)? {
                        c.blend(cov.pixel, color, cov.coverage);
                    }
                } else {
                    let px = |p: (f64, f64)| Pixel::new(p.0.round() as i32, p.1.round() as i32);
                    let (pa, pb) = (px(a), px(b));
                    for p in Midpoint::clipped(pa, pb, c.rect()) {
                        c.set(p.x, p.y, color);
                    }
                }
            }
        }
        Ok(c)
    }

    /// The drawing as an SVG document: one `<line>` per stroke (dashes as `stroke-dasharray`),
    /// in the same coordinates.
    pub fn to_svg(&self, pen: &Pen) -> String {
        use std::fmt::Write;
        let hex = |c: Rgba8| format!("#{:02x}{:02x}{:02x}", c.r, c.g, c.b);
        let mut s = String::new();
        let (w, h) = (self.width, self.height);
        let _ = writeln!(
            s,
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\">"
        );
        let _ = writeln!(
            s,
            "<rect width=\"{w}\" height=\"{h}\" fill=\"{}\"/>",
            hex(pen.background)
        );
        let _ = writeln!(
            s,
            "<g stroke=\"{}\" stroke-width=\"{}\" stroke-linecap=\"butt\" fill=\"none\">",
            hex(pen.color),
            pen.width
        );
        let ordered = self
            .strokes
            .iter()
            .filter(|s| s.style == Style::Faint)
            .chain(self.strokes.iter().filter(|s| s.style != Style::Faint));
        for st in ordered {
            if !(st.a.is_finite() && st.b.is_finite()) {
                continue;
            }
            let extra = match st.style {
                Style::Solid => String::new(),
                Style::Faint => format!(" stroke=\"{}\"", hex(pen.faint)),
                Style::Dashed => format!(" stroke-dasharray=\"{} {}\"", pen.dash[0], pen.dash[1]),
                Style::Dotted => format!(" stroke-dasharray=\"{} {}\"", pen.dot[0], pen.dot[1]),
            };
            let _ = writeln!(
                s,
                "<line x1=\"{:.3}\" y1=\"{:.3}\" x2=\"{:.3}\" y2=\"{:.3}\"{extra}/>",
                st.a.x, st.a.y, st.b.x, st.b.y
            );
        }
        s.push_str("</g>\n</svg>\n");
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::vec2;

    fn inked(c: &Canvas) -> usize {
        c.pixels().iter().filter(|p| p.r < 128).count()
    }

    #[test]
    fn a_horizontal_stroke_inks_its_row() {
        let mut d = Drawing::new(20, 10);
        d.push(vec2(2.5, 3.5), vec2(12.5, 3.5), Style::Solid);
        for antialias in [false, true] {
            let pen = Pen {
                antialias,
                width: 1.0,
                ..Pen::default()
            };
            let c = d.to_canvas(&pen).unwrap();
            // Row 3 from the top is canvas row 6.
            for x in 3..12 {
                assert_eq!(
                    c.get(x, 6),
                    Some(Rgba8::BLACK),
                    "x {x} antialias {antialias}"
                );
                assert_eq!(c.get(x, 5), Some(Rgba8::WHITE));
            }
        }
    }

    #[test]
    fn dashes_ink_about_their_share() {
        let mut solid = Drawing::new(220, 10);
        solid.push(vec2(10.0, 5.0), vec2(210.0, 5.0), Style::Solid);
        let mut dashed = solid.clone();
        dashed.strokes[0].style = Style::Dashed;
        let pen = Pen {
            antialias: false,
            ..Pen::default()
        };
        let (s, d) = (
            inked(&solid.to_canvas(&pen).unwrap()),
            inked(&dashed.to_canvas(&pen).unwrap()),
        );
        // 6 of every 10 pixels, give or take a pixel per dash.
        assert!((d as f64 - 0.6 * s as f64).abs() < 22.0, "{d} of {s}");
        let pieces = pen.pieces(&dashed.strokes[0], 220, 10);
        assert_eq!(pieces.len(), 20);
        assert!((pieces[1].0.x - 20.0).abs() < 1e-12 && (pieces[1].1.x - 26.0).abs() < 1e-12);
    }

    #[test]
    fn far_and_broken_strokes_are_bounded() {
        let mut d = Drawing::new(16, 16);
        d.push(vec2(-1e300, 3.0), vec2(1e300, 3.0), Style::Dashed);
        d.push(vec2(f64::NAN, 3.0), vec2(4.0, 3.0), Style::Solid);
        d.push(vec2(1e9, 1e9), vec2(2e9, 1e9), Style::Solid);
        for antialias in [false, true] {
            let pen = Pen {
                antialias,
                ..Pen::default()
            };
            let c = d.to_canvas(&pen).unwrap();
            assert!(inked(&c) >= 8);
        }
        let svg = d.to_svg(&Pen::default());
        assert_eq!(svg.matches("<line").count(), 2, "{svg}");
        assert!(svg.starts_with("<svg") && svg.ends_with("</svg>\n"));
    }
}
