//! The framebuffer: an RGBA8 colour buffer (a [`Canvas`]) and a depth buffer of f32 in
//! [0, 1], both with OpenGL's bottom-left origin.

use crate::canvas::Canvas;
use crate::color::Rgba8;
use crate::error::Result;

/// Colour and depth.
#[derive(Clone, Debug)]
pub struct Framebuffer {
    /// The colour buffer.
    pub color: Canvas,
    /// Depth per pixel, rows bottom first.
    pub depth: Vec<f32>,
}

impl Framebuffer {
    /// A framebuffer cleared to black and depth 1.
    pub fn new(width: u32, height: u32) -> Result<Framebuffer> {
        let color = Canvas::filled(width, height, Rgba8::BLACK)?;
        let depth = vec![1.0; width as usize * height as usize];
        Ok(Framebuffer { color, depth })
    }

    /// Width.
    pub fn width(&self) -> u32 {
        self.color.width()
    }

    /// Height.
    pub fn height(&self) -> u32 {
        self.color.height()
    }

    /// glClear(GL_COLOR_BUFFER_BIT).
    pub fn clear_color(&mut self, c: Rgba8) {
        self.color.clear(c);
    }

    /// glClear(GL_DEPTH_BUFFER_BIT) with glClearDepth(d) (clamped to [0, 1]).
    pub fn clear_depth(&mut self, d: f32) {
        self.depth.fill(d.clamp(0.0, 1.0));
    }
}
