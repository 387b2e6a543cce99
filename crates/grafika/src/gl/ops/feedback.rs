//! Feedback (OpenGL 1.3 §5.3): glRenderMode(GL_FEEDBACK) draws nothing; every primitive that
//! would be rasterized is written into the buffer glFeedbackBuffer gave, as a token and its
//! vertices — window x and y, then as the buffer's type asks depth, clip w, the colour and unit
//! 0's texture coordinates ([`crate::pipeline::feedback`]). glBitmap, glDrawPixels and
//! glCopyPixels at a valid raster position write their token and the raster position;
//! glPassThrough writes its marker. Values past the buffer's size are counted, not written, and
//! leaving the mode then returns −1.

use crate::gl::consts as gl;
use crate::gl::Context;
use crate::pipeline::{FeedbackPrimitive, FeedbackVertex};

/// The feedback state of a context.
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct Feedback {
    /// glFeedbackBuffer's size and type; `None` before the first call.
    buffer: Option<(usize, u32)>,
    /// The values written so far (at most the buffer's size).
    values: Vec<f32>,
    /// How many values the primitives made (more than `values` holds after an overflow).
    count: usize,
    /// The C ABI's address of the client's buffer (opaque here).
    client: usize,
}

impl Feedback {
    fn write(&mut self, v: f32) {
        if self.values.len() < self.buffer.map_or(0, |b| b.0) {
            self.values.push(v);
        }
        self.count += 1;
    }

    fn write_vertex(&mut self, v: &FeedbackVertex) {
        let kind = self.buffer.map_or(gl::GL_2D, |b| b.1);
        let [x, y, z, w] = v.position.map(|c| c as f32);
        self.write(x);
        self.write(y);
        if kind != gl::GL_2D {
            self.write(z);
        }
        if kind == gl::GL_4D_COLOR_TEXTURE {
            self.write(w);
        }
        if matches!(
            kind,
            gl::GL_3D_COLOR | gl::GL_3D_COLOR_TEXTURE | gl::GL_4D_COLOR_TEXTURE
        ) {
            v.color.iter().for_each(|&c| self.write(c));
        }
        if matches!(kind, gl::GL_3D_COLOR_TEXTURE | gl::GL_4D_COLOR_TEXTURE) {
            v.tex.iter().for_each(|&c| self.write(c));
        }
    }

    fn write_token(&mut self, token: u32) {
        self.write(token as f32);
    }
}

/// glFeedbackBuffer(size, type): GL_INVALID_OPERATION in feedback mode, GL_INVALID_ENUM for
/// another type, GL_INVALID_VALUE for a negative size.
pub(super) fn feedback_buffer(c: &mut Context, size: i32, kind: u32) {
    if c.render_mode == gl::FEEDBACK {
        return c.set_error(gl::INVALID_OPERATION);
    }
    if !(gl::GL_2D..=gl::GL_4D_COLOR_TEXTURE).contains(&kind) {
        return c.set_error(gl::INVALID_ENUM);
    }
    if size < 0 {
        return c.set_error(gl::INVALID_VALUE);
    }
    c.feedback.buffer = Some((size as usize, kind));
    c.feedback.values.clear();
    c.feedback.count = 0;
}

/// glPassThrough(token): in feedback mode, GL_PASS_THROUGH_TOKEN and the value.
pub(super) fn pass_through(c: &mut Context, token: f32) {
    if c.render_mode == gl::FEEDBACK {
        c.feedback.write_token(gl::PASS_THROUGH_TOKEN);
        c.feedback.write(token);
    }
}

impl Context {
    /// Whether a glRenderMode(GL_FEEDBACK) may begin (a buffer was given).
    pub(super) fn has_feedback_buffer(&self) -> bool {
        self.feedback.buffer.is_some()
    }

    /// Enters feedback mode: the buffer starts empty.
    pub(super) fn begin_feedback(&mut self) {
        self.feedback.values.clear();
        self.feedback.count = 0;
    }

    /// Leaves feedback mode: the number of values written, or −1 when they overflowed the
    /// buffer.
    pub(super) fn end_feedback(&mut self) -> i32 {
        let f = &mut self.feedback;
        let n = if f.count > f.values.len() {
            -1
        } else {
            f.count as i32
        };
        f.count = 0;
        n
    }

    /// The feedback buffer's values written since feedback mode was last entered (what a C
    /// program reads from its glFeedbackBuffer array).
    pub fn feedback_values(&self) -> &[f32] {
        &self.feedback.values
    }

    /// The C ABI's record of the client's feedback array (an address, opaque to the context).
    pub fn set_feedback_client(&mut self, address: usize) {
        self.feedback.client = address;
    }

    /// The address [`Context::set_feedback_client`] recorded.
    pub fn feedback_client(&self) -> usize {
        self.feedback.client
    }

    /// In feedback mode: writes the primitives' tokens and vertices.
    pub(in crate::gl) fn feedback_primitives(&mut self, primitives: &[FeedbackPrimitive]) {
        let f = &mut self.feedback;
        for p in primitives {
            match p {
                FeedbackPrimitive::Point(v) => {
                    f.write_token(gl::POINT_TOKEN);
                    f.write_vertex(v);
                }
                FeedbackPrimitive::Line { from, to, reset } => {
                    f.write_token(if *reset {
                        gl::LINE_RESET_TOKEN
                    } else {
                        gl::LINE_TOKEN
                    });
                    f.write_vertex(from);
                    f.write_vertex(to);
                }
                FeedbackPrimitive::Polygon(vs) => {
                    f.write_token(gl::POLYGON_TOKEN);
                    f.write(3.0);
                    vs.iter().for_each(|v| f.write_vertex(v));
                }
            }
        }
    }

    /// In feedback mode: `token` (GL_BITMAP_TOKEN, GL_DRAW_PIXEL_TOKEN, GL_COPY_PIXEL_TOKEN)
    /// and the raster position, if it is valid; `true` when the mode draws nothing.
    pub(in crate::gl) fn feedback_raster(&mut self, token: u32) -> bool {
        if self.render_mode != gl::FEEDBACK {
            return false;
        }
        if let Some(r) = self.raster {
            self.feedback.write_token(token);
            self.feedback.write_vertex(&FeedbackVertex {
                position: [r.x, r.y, r.z, 1.0],
                color: r.color,
                tex: r.tex[0],
            });
        }
        true
    }

    /// The feedback values of glGet (`None` for another `pname`).
    pub(crate) fn feedback_state(&self, pname: u32) -> Option<Vec<f64>> {
        let (size, kind) = self.feedback.buffer.unwrap_or((0, gl::GL_2D));
        Some(match pname {
            gl::FEEDBACK_BUFFER_SIZE => vec![size as f64],
            gl::FEEDBACK_BUFFER_TYPE => vec![f64::from(kind)],
            _ => return None,
        })
    }
}
