//! Stroke fonts (slide 436): each glyph a few polylines in font units, drawn through the
//! transform pipeline as GL_LINE_STRIPs, so text scales and rotates with the modelview matrix.
//! The GLUT fonts are freeglut's (`make_glut_stroke_fonts.py`): GLUT_STROKE_ROMAN
//! (proportional) and GLUT_STROKE_MONO_ROMAN (every advance 104.76), capitals 100 units high,
//! descenders to −33.33, line height 152.38.

use super::glut_stroke_fonts as data;

/// One glyph: its advance and its polylines.
#[derive(Debug)]
pub struct StrokeChar {
    /// How far the pen moves right after the glyph.
    pub right: f32,
    /// The polylines (GL_LINE_STRIPs), in font units.
    pub strips: &'static [&'static [[f32; 2]]],
}

/// A stroke font: glyphs for codes 0–127 (missing ones are `None`) and a line height.
#[derive(Debug)]
pub struct StrokeFont {
    /// The font's name.
    pub name: &'static str,
    /// The distance between lines, in font units.
    pub height: f32,
    pub(crate) chars: &'static [Option<StrokeChar>],
}

impl StrokeFont {
    /// The glyph of `character` (`None` outside 0–127 or where the font has none).
    pub fn glyph(&self, character: i32) -> Option<&'static StrokeChar> {
        usize::try_from(character)
            .ok()
            .and_then(|c| self.chars.get(c))
            .and_then(Option::as_ref)
    }

    /// glutStrokeWidthf: the advance of `character` (0 where there is no glyph).
    pub fn width(&self, character: i32) -> f32 {
        self.glyph(character).map_or(0.0, |g| g.right)
    }

    /// glutStrokeWidth: the advance rounded as freeglut rounds it, ⌊w + ½⌋.
    pub fn width_rounded(&self, character: i32) -> i32 {
        (self.width(character) + 0.5) as i32
    }

    /// glutStrokeLength: the length rounded as freeglut rounds it.
    pub fn length_rounded(&self, text: &[u8]) -> i32 {
        (self.length(text) + 0.5) as i32
    }

    /// glutStrokeLengthf: the width of the longest line of `text` (lines end at '\n').
    pub fn length(&self, text: &[u8]) -> f32 {
        let (mut longest, mut line) = (0.0f32, 0.0f32);
        for &c in text.iter().take_while(|&&c| c != 0) {
            if c == b'\n' {
                longest = longest.max(line);
                line = 0.0;
            } else {
                line += self.width(i32::from(c));
            }
        }
        longest.max(line)
    }
}

/// GLUT's two stroke fonts.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum GlutStrokeFont {
    /// GLUT_STROKE_ROMAN.
    Roman,
    /// GLUT_STROKE_MONO_ROMAN.
    MonoRoman,
}

impl GlutStrokeFont {
    /// Both, in GLUT's order.
    pub const ALL: [GlutStrokeFont; 2] = [GlutStrokeFont::Roman, GlutStrokeFont::MonoRoman];

    /// The font's data.
    pub fn font(self) -> &'static StrokeFont {
        match self {
            GlutStrokeFont::Roman => &data::ROMAN,
            GlutStrokeFont::MonoRoman => &data::MONO_ROMAN,
        }
    }

    /// The GLUT constant's name.
    pub fn glut_name(self) -> &'static str {
        match self {
            GlutStrokeFont::Roman => "GLUT_STROKE_ROMAN",
            GlutStrokeFont::MonoRoman => "GLUT_STROKE_MONO_ROMAN",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn glut_s_units() {
        let mono = GlutStrokeFont::MonoRoman.font();
        assert!((32..127).all(|c| (mono.width(c) - 104.76).abs() < 0.01));
        let roman = GlutStrokeFont::Roman.font();
        assert!((roman.height - 152.381).abs() < 1e-3);
        // Every point lies within GLUT's box: up to 119.05 above the baseline, 33.33 below.
        for font in GlutStrokeFont::ALL {
            for c in 0..128 {
                for strip in font.font().glyph(c).map_or(&[][..], |g| g.strips) {
                    assert!(strip.len() >= 2);
                    for p in *strip {
                        assert!((-33.34..=119.06).contains(&p[1]), "{font:?} {c} {p:?}");
                    }
                }
            }
        }
        // 'A' of Roman: three strips (two legs, the bar), 100 units high.
        let a = roman.glyph(i32::from(b'A')).unwrap();
        assert_eq!(a.strips.len(), 3);
        let top = a
            .strips
            .iter()
            .flat_map(|s| s.iter())
            .map(|p| p[1])
            .fold(0.0, f32::max);
        assert_eq!(top, 100.0);
        assert_eq!(roman.width(200), 0.0);
        assert_eq!(roman.length(b"AB\nA"), roman.width(65) + roman.width(66));
    }
}
