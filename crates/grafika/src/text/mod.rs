//! Characters (slides 421–437): bitmap fonts — the GLUT fonts, as freeglut draws them with
//! glBitmap — stroke fonts — GLUT's, as line strips through the transform pipeline — and X
//! logical font names; to come: outline fonts and font attributes.

pub mod bitmap;
mod glut_bitmap_fonts;
mod glut_stroke_fonts;
pub mod stroke;
pub mod xlfd;

pub use bitmap::{BitmapFont, GlutBitmapFont, Glyph};
pub use stroke::{GlutStrokeFont, StrokeChar, StrokeFont};
pub use xlfd::Xlfd;
