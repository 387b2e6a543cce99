//! The framebuffer: an RGBA8 colour buffer (a [`Canvas`]), a depth buffer of f32 in [0, 1] and
//! an 8-bit stencil buffer, all with OpenGL's bottom-left origin.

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
    /// Stencil per pixel (8 bits), rows bottom first.
    pub stencil: Vec<u8>,
}

impl Framebuffer {
    /// A framebuffer cleared to black, depth 1 and stencil 0.
    pub fn new(width: u32, height: u32) -> Result<Framebuffer> {
        let color = Canvas::filled(width, height, Rgba8::BLACK)?;
        let n = width as usize * height as usize;
        Ok(Framebuffer {
            color,
            depth: vec![1.0; n],
            stencil: vec![0; n],
        })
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
