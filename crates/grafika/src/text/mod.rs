//! Characters (slides 421–437): bitmap fonts — the GLUT fonts, as freeglut draws them with
//! glBitmap — and, to come, stroke and outline fonts, font attributes and X logical font names.

pub mod bitmap;
mod glut_bitmap_fonts;

pub use bitmap::{BitmapFont, GlutBitmapFont, Glyph};
