//! Characters (slides 421–437): bitmap fonts — the GLUT fonts, as freeglut draws them with
//! glBitmap — stroke fonts — GLUT's, as line strips through the transform pipeline — outline
//! fonts filled by grafika's scanline fill with kerning, font attributes (synthetic bold and
//! italic, underline, letter and line spacing, in [`render`]), and X logical font names.

pub mod bitmap;
mod glut_bitmap_fonts;
mod glut_stroke_fonts;
pub mod outline;
pub mod render;
pub mod stroke;
pub mod xlfd;

pub use bitmap::{BitmapFont, GlutBitmapFont, Glyph};
pub use outline::OutlineFont;
pub use stroke::{GlutStrokeFont, StrokeChar, StrokeFont};
pub use xlfd::Xlfd;
