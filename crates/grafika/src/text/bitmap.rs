//! Bitmap fonts (slides 425–427): each glyph a bit matrix with its advance, drawn at the raster
//! position by glBitmap (slide 427's character as a rectangle of bits, the origin below-left of
//! the box). The GLUT fonts are freeglut's (`make_glut_bitmap_fonts.py` converts them), so
//! glutBitmapCharacter puts down exactly freeglut's pixels and glutBitmapWidth/Length/Height
//! answer what freeglut answers.

use super::glut_bitmap_fonts as data;

/// A bitmap font: a fixed height, a glyph origin, and per character code 0–255 its advance and
/// bit matrix.
#[derive(Debug)]
pub struct BitmapFont {
    /// The X logical font name the glyphs come from.
    pub name: &'static str,
    /// Rows of every glyph's bitmap (the line height).
    pub height: u32,
    /// glBitmap's xorig: where the glyph box starts left of the pen.
    pub xorig: f32,
    /// glBitmap's yorig: how far the box reaches below the baseline.
    pub yorig: f32,
    /// Where each character's record starts in `data`.
    pub(crate) offsets: &'static [u32],
    /// Records: the advance (= the bitmap's width), then `height` rows of ⌈width / 8⌉ bytes,
    /// bottom row first, most significant bit leftmost.
    pub(crate) data: &'static [u8],
}

/// One character's bitmap.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Glyph {
    /// The bitmap's width in pixels, which is also the pen's advance.
    pub width: u32,
    /// The bitmap's height (the font's).
    pub height: u32,
    /// `height` rows of ⌈width / 8⌉ bytes, bottom row first, most significant bit leftmost —
    /// glBitmap's layout with GL_UNPACK_ALIGNMENT 1.
    pub rows: &'static [u8],
}

impl Glyph {
    /// Whether pixel (x, y) of the glyph box (y up from the bottom row) is set.
    pub fn bit(&self, x: u32, y: u32) -> bool {
        let stride = self.width.div_ceil(8) as usize;
        x < self.width
            && y < self.height
            && self.rows[y as usize * stride + x as usize / 8] & (0x80 >> (x % 8)) != 0
    }
}

impl BitmapFont {
    /// The glyph of character code `c`.
    pub fn glyph(&self, c: u8) -> Glyph {
        let at = self.offsets[usize::from(c)] as usize;
        let width = u32::from(self.data[at]);
        let len = width.div_ceil(8) as usize * self.height as usize;
        Glyph {
            width,
            height: self.height,
            rows: &self.data[at + 1..at + 1 + len],
        }
    }

    /// The advance of character code `c` (glutBitmapWidth).
    pub fn width(&self, c: u8) -> u32 {
        u32::from(self.data[self.offsets[usize::from(c)] as usize])
    }

    /// glutBitmapWidth(font, character): the advance of codes 1–255, 0 for anything else.
    pub fn width_of(&self, character: i32) -> i32 {
        match u8::try_from(character) {
            Ok(c) if c > 0 => self.width(c) as i32,
            _ => 0,
        }
    }

    /// The width of the longest line of `text` (glutBitmapLength: lines end at '\n').
    pub fn length(&self, text: &[u8]) -> u32 {
        text.split(|&c| c == b'\n')
            .map(|line| line.iter().map(|&c| self.width(c)).sum::<u32>())
            .max()
            .unwrap_or(0)
    }
}

/// The seven GLUT bitmap fonts.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum GlutBitmapFont {
    /// GLUT_BITMAP_8_BY_13: misc-fixed 13 pixels.
    Fixed8By13,
    /// GLUT_BITMAP_9_BY_15: misc-fixed 15 pixels.
    Fixed9By15,
    /// GLUT_BITMAP_TIMES_ROMAN_10.
    TimesRoman10,
    /// GLUT_BITMAP_TIMES_ROMAN_24.
    TimesRoman24,
    /// GLUT_BITMAP_HELVETICA_10.
    Helvetica10,
    /// GLUT_BITMAP_HELVETICA_12.
    Helvetica12,
    /// GLUT_BITMAP_HELVETICA_18.
    Helvetica18,
}

impl GlutBitmapFont {
    /// All of them, in GLUT's order.
    pub const ALL: [GlutBitmapFont; 7] = [
        GlutBitmapFont::Fixed8By13,
        GlutBitmapFont::Fixed9By15,
        GlutBitmapFont::TimesRoman10,
        GlutBitmapFont::TimesRoman24,
        GlutBitmapFont::Helvetica10,
        GlutBitmapFont::Helvetica12,
        GlutBitmapFont::Helvetica18,
    ];

    /// The font's data.
    pub fn font(self) -> &'static BitmapFont {
        match self {
            GlutBitmapFont::Fixed8By13 => &data::FIXED_8_BY_13,
            GlutBitmapFont::Fixed9By15 => &data::FIXED_9_BY_15,
            GlutBitmapFont::TimesRoman10 => &data::TIMES_ROMAN_10,
            GlutBitmapFont::TimesRoman24 => &data::TIMES_ROMAN_24,
            GlutBitmapFont::Helvetica10 => &data::HELVETICA_10,
            GlutBitmapFont::Helvetica12 => &data::HELVETICA_12,
            GlutBitmapFont::Helvetica18 => &data::HELVETICA_18,
        }
    }

    /// The GLUT constant's name.
    pub fn glut_name(self) -> &'static str {
        match self {
            GlutBitmapFont::Fixed8By13 => "GLUT_BITMAP_8_BY_13",
            GlutBitmapFont::Fixed9By15 => "GLUT_BITMAP_9_BY_15",
            GlutBitmapFont::TimesRoman10 => "GLUT_BITMAP_TIMES_ROMAN_10",
            GlutBitmapFont::TimesRoman24 => "GLUT_BITMAP_TIMES_ROMAN_24",
            GlutBitmapFont::Helvetica10 => "GLUT_BITMAP_HELVETICA_10",
            GlutBitmapFont::Helvetica12 => "GLUT_BITMAP_HELVETICA_12",
            GlutBitmapFont::Helvetica18 => "GLUT_BITMAP_HELVETICA_18",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_fonts_have_x11s_names_and_metrics() {
        let f = GlutBitmapFont::Fixed8By13.font();
        assert_eq!(
            f.name,
            "-misc-fixed-medium-r-normal--13-120-75-75-C-80-iso8859-1"
        );
        assert_eq!((f.height, f.xorig, f.yorig), (14, 0.0, 3.0));
        // A fixed font: every printable character advances 8.
        assert!((32..127).all(|c| f.width(c) == 8));
        // 'A' of 8x13: the crossbar is row 7 from the bottom of the 14-row box (3 below the
        // baseline), all 6 middle bits set.
        let a = f.glyph(b'A');
        assert_eq!((a.width, a.rows.len()), (8, 14));
        assert_eq!(a.rows[6], 0b0111_1110);
        assert!(a.bit(1, 6) && !a.bit(0, 6) && !a.bit(7, 6));
        let t = GlutBitmapFont::TimesRoman24.font();
        assert_eq!(t.height, 29);
        assert!(t.width(b'W') > t.width(b'i'));
        assert_eq!(
            t.length(b"ab\nabc"),
            t.width(b'a') + t.width(b'b') + t.width(b'c')
        );
        assert_eq!(t.length(b""), 0);
        for font in GlutBitmapFont::ALL {
            let f = font.font();
            assert_eq!(f.offsets.len(), 256, "{}", font.glut_name());
            for c in 0..=255u8 {
                let g = f.glyph(c);
                assert_eq!(
                    g.rows.len(),
                    g.width.div_ceil(8) as usize * f.height as usize
                );
            }
        }
    }
}
