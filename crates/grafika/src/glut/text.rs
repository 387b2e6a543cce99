//! GLUT's text calls on a [`Context`], as freeglut 3.4 does them.
//!
//! Bitmap text (glutBitmapCharacter, glutBitmapString, glutBitmapWidth, glutBitmapLength,
//! glutBitmapHeight): each character is one glBitmap of the glyph (width × font height, origin
//! (xorig, yorig), advance (width, 0)) with GL_UNPACK_ALIGNMENT 1 for the call and the program's
//! alignment restored after; a newline in a string moves the raster position back to where the
//! line started and down one font height.
//!
//! Stroke text (glutStrokeCharacter, glutStrokeString, glutStrokeWidth[f], glutStrokeLength[f],
//! glutStrokeHeight): each strip of the glyph is a GL_LINE_STRIP in font units, then the
//! modelview matrix is translated by the advance; a newline translates back by the line's length
//! and down by the font height.

use crate::gl::{consts as gl, Context};
use crate::text::{GlutBitmapFont, GlutStrokeFont};

impl Context {
    /// glBitmap with tightly packed rows, whatever GL_UNPACK_ALIGNMENT says (restored after).
    fn packed_bitmap(&mut self, w: i32, h: i32, orig: (f32, f32), mv: (f32, f32), bits: &[u8]) {
        let alignment = self.get_integerv(gl::UNPACK_ALIGNMENT).first().copied();
        self.pixel_store(gl::UNPACK_ALIGNMENT, 1);
        self.bitmap(w, h, orig.0, orig.1, mv.0, mv.1, bits.to_vec());
        if let Some(a) = alignment {
            self.pixel_store(gl::UNPACK_ALIGNMENT, a);
        }
    }

    /// glutBitmapCharacter(font, character): codes 1–255 (others are ignored, as freeglut
    /// ignores them).
    pub fn glut_bitmap_character(&mut self, font: GlutBitmapFont, character: i32) {
        let Ok(c) = u8::try_from(character) else {
            return;
        };
        if c == 0 {
            return;
        }
        let f = font.font();
        let g = f.glyph(c);
        let w = g.width as i32;
        self.packed_bitmap(
            w,
            f.height as i32,
            (f.xorig, f.yorig),
            (w as f32, 0.0),
            g.rows,
        );
    }

    /// glutBitmapString(font, string): the characters one after the other; '\n' starts a new
    /// line one font height lower.
    pub fn glut_bitmap_string(&mut self, font: GlutBitmapFont, text: &[u8]) {
        let f = font.font();
        let mut x = 0.0f32;
        for &c in text.iter().take_while(|&&c| c != 0) {
            if c == b'\n' {
                self.packed_bitmap(0, 0, (0.0, 0.0), (-x, -(f.height as f32)), &[]);
                x = 0.0;
            } else {
                self.glut_bitmap_character(font, i32::from(c));
                x += f.width(c) as f32;
            }
        }
    }

    /// glutBitmapWidth(font, character): the advance (0 outside 1–255).
    pub fn glut_bitmap_width(&self, font: GlutBitmapFont, character: i32) -> i32 {
        font.font().width_of(character)
    }

    /// glutBitmapLength(font, string): the width of its longest line.
    pub fn glut_bitmap_length(&self, font: GlutBitmapFont, text: &[u8]) -> i32 {
        let end = text.iter().position(|&c| c == 0).unwrap_or(text.len());
        font.font().length(&text[..end]) as i32
    }

    /// glutBitmapHeight(font): the font's line height.
    pub fn glut_bitmap_height(&self, font: GlutBitmapFont) -> i32 {
        font.font().height as i32
    }

    /// The strips of one stroke glyph, then the pen moves by its advance.
    fn stroke_glyph(&mut self, glyph: &crate::text::StrokeChar) {
        for strip in glyph.strips {
            self.begin(gl::LINE_STRIP);
            for p in *strip {
                self.vertex2f(p[0], p[1]);
            }
            self.end();
        }
        self.translate(f64::from(glyph.right), 0.0, 0.0);
    }

    /// glutStrokeCharacter(font, character): codes 0–127 that have a glyph (others draw
    /// nothing and do not move).
    pub fn glut_stroke_character(&mut self, font: GlutStrokeFont, character: i32) {
        if let Some(g) = font.font().glyph(character) {
            self.stroke_glyph(g);
        }
    }

    /// glutStrokeString(font, string).
    pub fn glut_stroke_string(&mut self, font: GlutStrokeFont, text: &[u8]) {
        let f = font.font();
        let mut length = 0.0f32;
        for &c in text.iter().take_while(|&&c| c != 0) {
            if c == b'\n' {
                self.translate(-f64::from(length), -f64::from(f.height), 0.0);
                length = 0.0;
            } else if let Some(g) = f.glyph(i32::from(c)) {
                self.stroke_glyph(g);
                length += g.right;
            }
        }
    }

    /// glutStrokeWidthf(font, character): the advance in font units.
    pub fn glut_stroke_widthf(&self, font: GlutStrokeFont, character: i32) -> f32 {
        font.font().width(character)
    }

    /// glutStrokeWidth(font, character): the advance rounded, as freeglut rounds it.
    pub fn glut_stroke_width(&self, font: GlutStrokeFont, character: i32) -> i32 {
        font.font().width_rounded(character)
    }

    /// glutStrokeLengthf(font, string): the longest line's width in font units.
    pub fn glut_stroke_lengthf(&self, font: GlutStrokeFont, text: &[u8]) -> f32 {
        font.font().length(text)
    }

    /// glutStrokeLength(font, string): rounded, as freeglut rounds it.
    pub fn glut_stroke_length(&self, font: GlutStrokeFont, text: &[u8]) -> i32 {
        font.font().length_rounded(text)
    }

    /// glutStrokeHeight(font): the line height in font units.
    pub fn glut_stroke_height(&self, font: GlutStrokeFont) -> f32 {
        font.font().height
    }
}
