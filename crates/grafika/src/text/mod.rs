//! Characters (slides 421–437): bitmap fonts — the GLUT fonts, as freeglut draws them with
//! glBitmap — and stroke fonts — GLUT's, as line strips through the transform pipeline; to
//! come: outline fonts, font attributes and X logical font names.

pub mod bitmap;
mod glut_bitmap_fonts;
mod glut_stroke_fonts;
pub mod stroke;

pub use bitmap::{BitmapFont, GlutBitmapFont, Glyph};
pub use stroke::{GlutStrokeFont, StrokeChar, StrokeFont};
