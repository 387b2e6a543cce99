//! A string set in any of grafika's fonts into a picture (what `grafika text` draws): outline
//! fonts filled by the scanline fill (antialiased), GLUT bitmap fonts bit by bit, GLUT stroke
//! fonts as antialiased lines; size in points at a resolution (1 pt = 1/72 inch), bold and
//! italic, lines broken at '\n'.
//!
//! Bold and italic are the classic synthetic attributes (slides 423–424): bold strikes the
//! glyph again one stroke-weight to the right (outline and bitmap) or thickens the strokes;
//! italic shears x by y · tan 12°. Underline, letter spacing (extra points after every
//! character) and line spacing (a factor on the font's line height) complete them; outline
//! fonts are kerned by their `kern` table where they have one (the embedded font has none).

use super::outline::{fill_outline, OutlineFont};
use super::{GlutBitmapFont, GlutStrokeFont};
use crate::canvas::Canvas;
use crate::color::Rgba8;
use crate::error::{Error, Result};

/// A font to set text in.
#[derive(Clone, Debug)]
pub enum Font {
    /// A TrueType/OpenType outline font.
    Outline(OutlineFont),
    /// One of GLUT's bitmap fonts (their size is fixed).
    Bitmap(GlutBitmapFont),
    /// One of GLUT's stroke fonts.
    Stroke(GlutStrokeFont),
}

impl Font {
    /// A font by name: `default` (the embedded outline font), a GLUT constant
    /// (`GLUT_BITMAP_9_BY_15`, `GLUT_STROKE_ROMAN`, …) or a short name (`8x13`, `9x15`,
    /// `times-10`, `times-24`, `helvetica-10`, `helvetica-12`, `helvetica-18`, `roman`,
    /// `mono-roman`), an XLFD pattern matching a GLUT bitmap font's X name
    /// (`-*-helvetica-*-12-*`), or the path of a .ttf/.otf file.
    pub fn by_name(name: &str) -> Result<Font> {
        let short = [
            ("8x13", GlutBitmapFont::Fixed8By13),
            ("9x15", GlutBitmapFont::Fixed9By15),
            ("times-10", GlutBitmapFont::TimesRoman10),
            ("times-24", GlutBitmapFont::TimesRoman24),
            ("helvetica-10", GlutBitmapFont::Helvetica10),
            ("helvetica-12", GlutBitmapFont::Helvetica12),
            ("helvetica-18", GlutBitmapFont::Helvetica18),
        ];
        if name == "default" {
            return Ok(Font::Outline(OutlineFont::default_font()));
        }
        for (s, f) in short {
            if name.eq_ignore_ascii_case(s) || name.eq_ignore_ascii_case(f.glut_name()) {
                return Ok(Font::Bitmap(f));
            }
        }
        for f in GlutStrokeFont::ALL {
            let s = if f == GlutStrokeFont::Roman {
                "roman"
            } else {
                "mono-roman"
            };
            if name.eq_ignore_ascii_case(s) || name.eq_ignore_ascii_case(f.glut_name()) {
                return Ok(Font::Stroke(f));
            }
        }
        if name.starts_with('-') {
            return GlutBitmapFont::ALL
                .into_iter()
                .find(|f| super::xlfd::matches(name, f.font().name))
                .map(Font::Bitmap)
                .ok_or_else(|| Error::Invalid {
                    what: "font",
                    detail: format!("no font matches the XLFD pattern {name:?}"),
                });
        }
        OutlineFont::open(name).map(Font::Outline)
    }
}

/// How to set the text.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Style {
    /// The size in points (ignored by bitmap fonts).
    pub points: f64,
    /// Dots per inch: pixels per em = points · dpi / 72.
    pub dpi: f64,
    /// Synthetic bold.
    pub bold: bool,
    /// Synthetic italic (a 12° shear).
    pub italic: bool,
    /// A line under each line of text.
    pub underline: bool,
    /// Extra space after every character, in points (may be negative).
    pub letter_spacing: f64,
    /// The distance between baselines as a multiple of the font's line height.
    pub line_spacing: f64,
    /// The ink.
    pub color: Rgba8,
    /// The paper.
    pub background: Rgba8,
}

impl Default for Style {
    fn default() -> Style {
        Style {
            points: 24.0,
            dpi: 96.0,
            bold: false,
            italic: false,
            underline: false,
            letter_spacing: 0.0,
            line_spacing: 1.0,
            color: Rgba8::BLACK,
            background: Rgba8::WHITE,
        }
    }
}

/// The italic shear: x moves right by y · tan 12°.
const SLANT: f64 = 0.212_556_561_670_022_1;

/// Sets `text` in `font` and returns the picture (a margin of 4 pixels around the lines).
pub fn render(text: &str, font: &Font, style: &Style) -> Result<Canvas> {
    let px = style.points * style.dpi / 72.0;
    if !(px.is_finite() && px > 0.0 && px <= 2000.0) {
        return Err(Error::Invalid {
            what: "text size",
            detail: format!(
                "{} pt at {} dpi is {px} pixels: it must be in (0, 2000]",
                style.points, style.dpi
            ),
        });
    }
    // Line metrics: the height above the baseline, below it, and the line advance.
    let (ascent, descent) = match font {
        Font::Outline(f) => {
            let (a, d) = f.vertical_metrics(px)?;
            (a, -d)
        }
        Font::Bitmap(b) => {
            let f = b.font();
            (f64::from(f.height) - f64::from(f.yorig), f64::from(f.yorig))
        }
        Font::Stroke(_) => (px * 119.05 / 152.381, px * 33.33 / 152.381),
    };
    let lines: Vec<&str> = text.split('\n').collect();
    let spacing_ok = style.letter_spacing.is_finite()
        && style.letter_spacing.abs() <= 1000.0
        && style.line_spacing.is_finite()
        && (0.1..=10.0).contains(&style.line_spacing);
    if !spacing_ok {
        return Err(Error::Invalid {
            what: "text spacing",
            detail: format!(
                "letter spacing {} pt (|…| ≤ 1000) and line spacing {} (0.1 to 10)",
                style.letter_spacing, style.line_spacing
            ),
        });
    }
    let tracking = style.letter_spacing * style.dpi / 72.0;
    let line_height = ((ascent + descent) * style.line_spacing).ceil();
    let bold_shift = if style.bold {
        (px / 24.0).max(1.0)
    } else {
        0.0
    };
    let slant = if style.italic { SLANT * ascent } else { 0.0 };
    let widths: Vec<f64> = lines
        .iter()
        .map(|l| Ok(line_width(l, font, px)? + tracking * l.chars().count() as f64))
        .collect::<Result<_>>()?;
    let width = widths.iter().copied().fold(0.0, f64::max).max(0.0) + bold_shift + slant + 8.0;
    let height = line_height * (lines.len() - 1) as f64 + (ascent + descent).ceil() + 8.0;
    if width * height > 64e6 {
        return Err(Error::Invalid {
            what: "text",
            detail: format!("the picture would be {width:.0} × {height:.0} pixels"),
        });
    }
    let mut canvas = Canvas::filled(width.ceil() as u32, height.ceil() as u32, style.background)?;
    for (k, line) in lines.iter().enumerate() {
        let baseline = (height - 4.0 - ascent - line_height * k as f64).round();
        draw_line(
            &mut canvas,
            line,
            font,
            style,
            px,
            tracking,
            (4.0, baseline),
        )?;
        if style.underline {
            // A rule of a twelfth of the size, a fifth of the descent below the baseline.
            let thickness = (px / 12.0).max(1.0).round() as i32;
            let top = (baseline - (descent * 0.2).max(1.0)).round() as i32;
            let (x0, x1) = (4, (4.0 + widths[k] + bold_shift).round() as i32);
            for y in top - thickness..top {
                for x in x0..x1 {
                    canvas.set(x, y, style.color);
                }
            }
        }
    }
    Ok(canvas)
}

/// The advance width of one line.
fn line_width(line: &str, font: &Font, px: f64) -> Result<f64> {
    Ok(match font {
        Font::Outline(f) => {
            let mut w = 0.0;
            let mut previous = None;
            for c in line.chars() {
                w += f.advance(c, px)?;
                if let Some(p) = previous {
                    w += f.kerning(p, c, px);
                }
                previous = Some(c);
            }
            w
        }
        Font::Bitmap(b) => f64::from(b.font().length(line.as_bytes())),
        Font::Stroke(s) => f64::from(s.font().length(line.as_bytes())) * px / 152.381,
    })
}

fn draw_line(
    canvas: &mut Canvas,
    line: &str,
    font: &Font,
    style: &Style,
    px: f64,
    tracking: f64,
    (x0, baseline): (f64, f64),
) -> Result<()> {
    let shear = if style.italic { SLANT } else { 0.0 };
    let strikes: &[f64] = if style.bold { &[0.0, 1.0] } else { &[0.0] };
    let bold = (px / 24.0).max(1.0);
    match font {
        Font::Outline(f) => {
            let mut x = x0;
            let mut previous = None;
            for c in line.chars() {
                if let Some(p) = previous {
                    x += f.kerning(p, c, px);
                }
                previous = Some(c);
                let g = f.glyph(c, px, 0.1)?;
                for &s in strikes {
                    let contours: Vec<Vec<(f64, f64)>> = g
                        .contours
                        .iter()
                        .map(|c| {
                            c.iter()
                                .map(|&(gx, gy)| (x + gx + gy * shear + s * bold, baseline + gy))
                                .collect()
                        })
                        .collect();
                    fill_outline(canvas, &contours, style.color, true)?;
                }
                x += g.advance + tracking;
            }
        }
        Font::Bitmap(b) => {
            let f = b.font();
            let mut x = x0;
            for &c in line.as_bytes() {
                let g = f.glyph(c);
                for row in 0..g.height {
                    let gy = f64::from(row) - f64::from(f.yorig);
                    let dx = (gy * shear).round() as i32;
                    for col in 0..g.width {
                        if g.bit(col, row) {
                            for &s in strikes {
                                canvas.set(
                                    x as i32 + col as i32 + dx + s as i32,
                                    (baseline + gy) as i32,
                                    style.color,
                                );
                            }
                        }
                    }
                }
                x += f64::from(g.width) + tracking;
            }
        }
        Font::Stroke(s) => {
            let f = s.font();
            let scale = px / 152.381;
            let width = if style.bold {
                scale * 14.0
            } else {
                scale * 7.0
            }
            .max(1.0);
            let mut x = x0;
            for &c in line.as_bytes() {
                let Some(g) = f.glyph(i32::from(c)) else {
                    continue;
                };
                let at = |p: [f32; 2]| {
                    let (gx, gy) = (f64::from(p[0]) * scale, f64::from(p[1]) * scale);
                    (x + gx + gy * shear, baseline + gy)
                };
                for strip in g.strips {
                    for pair in strip.windows(2) {
                        for cov in
                            crate::raster::smooth::smooth_line(at(pair[0]), at(pair[1]), width)?
                        {
                            canvas.blend(cov.pixel, style.color, cov.coverage);
                        }
                    }
                }
                x += f64::from(g.right) * scale + tracking;
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ink_rows(c: &Canvas) -> Vec<i32> {
        (0..c.height() as i32)
            .filter(|&y| (0..c.width() as i32).any(|x| c.get(x, y).is_some_and(|p| p.r < 128)))
            .collect()
    }

    #[test]
    fn attributes_change_the_picture_as_they_say() {
        let font = Font::Outline(OutlineFont::default_font());
        let plain = render("ace", &font, &Style::default()).unwrap();
        // Underline: ink below the lowest ink of "ace" (no descenders).
        let under = render(
            "ace",
            &font,
            &Style {
                underline: true,
                ..Style::default()
            },
        )
        .unwrap();
        assert!(ink_rows(&under)[0] < ink_rows(&plain)[0]);
        // Letter spacing: 3 characters × 6 pt at 96 dpi = 24 pixels wider.
        let spaced = render(
            "ace",
            &font,
            &Style {
                letter_spacing: 6.0,
                ..Style::default()
            },
        )
        .unwrap();
        assert_eq!(spaced.width(), plain.width() + 24);
        // Line spacing: a second line 1.5 line heights down instead of 1.
        let (a, d) = OutlineFont::default_font().vertical_metrics(32.0).unwrap();
        let lh = a - d;
        let two = |f: f64| {
            render(
                "a\na",
                &font,
                &Style {
                    line_spacing: f,
                    ..Style::default()
                },
            )
            .unwrap()
            .height() as f64
        };
        assert!(((two(1.5) - two(1.0)) - 0.5 * lh).abs() <= 1.5);
        // Bad sizes and spacings are errors.
        for bad in [
            Style {
                points: f64::NAN,
                ..Style::default()
            },
            Style {
                line_spacing: 0.0,
                ..Style::default()
            },
            Style {
                letter_spacing: f64::INFINITY,
                ..Style::default()
            },
        ] {
            assert!(render("x", &font, &bad).is_err());
        }
        // Fonts by name.
        assert!(matches!(Font::by_name("9x15"), Ok(Font::Bitmap(_))));
        assert!(matches!(
            Font::by_name("GLUT_STROKE_ROMAN"),
            Ok(Font::Stroke(_))
        ));
        assert!(matches!(
            Font::by_name("-*-times-*-24-*"),
            Ok(Font::Bitmap(GlutBitmapFont::TimesRoman24))
        ));
        assert!(Font::by_name("-*-comic-*").is_err());
        assert!(Font::by_name("/no/such.ttf").is_err());
    }
}
