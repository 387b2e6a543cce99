//! The front and back colour buffers of a double-buffered context (OpenGL 1.3 §4.2.1,
//! glDrawBuffer and glReadBuffer; §4.3.2 for reading).
//!
//! The pipeline draws into one colour buffer, `Framebuffer::color`. A double-buffered context
//! keeps the other buffer beside it and exchanges the two when glDrawBuffer moves between
//! the front and the back, so drawing costs nothing extra. Drawing to both (GL_FRONT_AND_BACK,
//! GL_LEFT) draws into the back buffer and brings the front one up to date at the next point
//! that looks at it (a read, a swap, a change of buffer): every pixel the back buffer changed
//! since is copied — exact for writes that do not read the destination (no blending or logic
//! op over buffers that differed) — and glClear clears both. glXSwapBuffers and
//! glutSwapBuffers copy the back buffer to the front one, as Mesa's software drivers do (the
//! back buffer keeps its contents). A single-buffered context has one buffer, which every
//! mode draws into and reads.

use super::consts as gl;
use super::Context;
use crate::canvas::Canvas;
use crate::color::Rgba8;

/// The colour buffer the pipeline does not draw into at the moment, and where things stand.
#[derive(Clone, Debug, Default)]
pub(crate) struct ColorBuffers {
    /// Whether the context has a back buffer.
    pub double: bool,
    /// The other buffer: the front one while `Framebuffer::color` is the back one, and the
    /// other way round; allocated when first needed.
    other: Option<Canvas>,
    /// Whether `Framebuffer::color` holds the front buffer.
    front_in_fb: bool,
    /// glReadBuffer's buffer.
    pub read: u32,
    /// While drawing to both buffers: the back buffer as the front one last matched it.
    both: Option<Vec<Rgba8>>,
}

impl ColorBuffers {
    /// The buffers of a double- or single-buffered context, reading the back or the front one.
    pub fn new(double: bool) -> ColorBuffers {
        ColorBuffers {
            double,
            read: if double { gl::BACK } else { gl::FRONT },
            ..ColorBuffers::default()
        }
    }
}

/// Whether glDrawBuffer/glReadBuffer's `mode` names the front buffer only, or (`both`) also the
/// back one — for drawing; GL_LEFT reads the front buffer.
fn names(mode: u32) -> (bool, bool) {
    match mode {
        gl::FRONT | gl::FRONT_LEFT => (true, false),
        gl::FRONT_AND_BACK | gl::LEFT => (true, true),
        _ => (false, false),
    }
}

impl Context {
    /// Makes the context double-buffered (a back buffer beside the front one; glDrawBuffer
    /// and glReadBuffer start at GL_BACK) or single-buffered (GL_FRONT): what the window
    /// system's visual says — a GLUT_DOUBLE window, a GLX double-buffered visual.
    pub fn set_double_buffered(&mut self, double: bool) {
        self.sync_color_buffers();
        if self.colors.front_in_fb {
            self.exchange_color_buffers();
        }
        self.colors = ColorBuffers::new(double);
        self.draw_buffer = self.colors.read;
    }

    /// Whether the context is double-buffered.
    pub fn is_double_buffered(&self) -> bool {
        self.colors.double
    }

    /// The other buffer, allocated (black) if it was not.
    fn other_buffer(&mut self) -> &mut Canvas {
        let (w, h) = (self.fb.width(), self.fb.height());
        self.colors
            .other
            .get_or_insert_with(|| Canvas::filled(w, h, Rgba8::BLACK).expect("as large as fb"))
    }

    fn exchange_color_buffers(&mut self) {
        let mut other = std::mem::replace(
            self.other_buffer(),
            Canvas::filled(1, 1, Rgba8::BLACK).expect("1 × 1"),
        );
        std::mem::swap(&mut self.fb.color, &mut other);
        self.colors.other = Some(other);
        self.colors.front_in_fb = !self.colors.front_in_fb;
    }

    /// Puts the buffer glDrawBuffer names into the framebuffer (after glDrawBuffer, or
    /// glPopAttrib restoring it); for both buffers, the back one, watched.
    pub(super) fn place_draw_buffer(&mut self) {
        self.sync_color_buffers();
        self.colors.both = None;
        if !self.colors.double {
            return;
        }
        let (front, both) = names(self.draw_buffer);
        let want_front = front && !both;
        if want_front != self.colors.front_in_fb {
            self.exchange_color_buffers();
        }
        if both {
            self.other_buffer();
            self.colors.both = Some(self.fb.color.pixels().to_vec());
        }
    }

    /// Whether glDrawBuffer names both buffers of a double-buffered context.
    pub(super) fn draws_to_both(&self) -> bool {
        self.colors.both.is_some()
    }

    /// Brings the front buffer up to date with what was drawn to both since it last was (and
    /// allocates the other buffer of a double-buffered context, so that it can be read).
    pub fn sync_color_buffers(&mut self) {
        if self.colors.double {
            self.other_buffer();
        }
        let Some(mut seen) = self.colors.both.take() else {
            return;
        };
        let back = self.fb.color.pixels();
        if let Some(front) = self.colors.other.as_mut() {
            let front = front.pixels_mut();
            for ((f, s), &b) in front.iter_mut().zip(seen.iter_mut()).zip(back) {
                if *s != b {
                    *f = b;
                    *s = b;
                }
            }
        }
        self.colors.both = Some(seen);
    }

    /// glClear's colour part on the buffer not in the framebuffer too, when drawing to both:
    /// `clear` runs on each in turn.
    pub(super) fn clear_both(&mut self, clear: impl Fn(&mut Context)) {
        clear(self);
        if self.draws_to_both() {
            self.sync_color_buffers();
            self.exchange_color_buffers();
            clear(self);
            self.exchange_color_buffers();
            self.colors.both = Some(self.fb.color.pixels().to_vec());
        }
    }

    /// The colour buffer glReadBuffer names (after [`Context::sync_color_buffers`]).
    pub(super) fn read_color(&self) -> &Canvas {
        if !self.colors.double {
            return &self.fb.color;
        }
        let (front, _) = names(self.colors.read);
        if front == self.colors.front_in_fb {
            &self.fb.color
        } else {
            self.colors.other.as_ref().unwrap_or(&self.fb.color)
        }
    }

    /// The front buffer: what a window shows.
    pub fn front_buffer(&mut self) -> &Canvas {
        self.sync_color_buffers();
        if !self.colors.double || self.colors.front_in_fb {
            &self.fb.color
        } else {
            self.other_buffer()
        }
    }

    /// glXSwapBuffers / glutSwapBuffers: the back buffer copied to the front one (which is then
    /// shown); the back buffer keeps its contents. Nothing for a single-buffered context.
    pub fn swap_buffers(&mut self) {
        if !self.colors.double {
            return;
        }
        self.sync_color_buffers();
        self.other_buffer();
        let Context { fb, colors, .. } = self;
        let other = colors.other.as_mut().expect("allocated");
        if colors.front_in_fb {
            fb.color.pixels_mut().copy_from_slice(other.pixels());
        } else {
            other.pixels_mut().copy_from_slice(fb.color.pixels());
        }
        if let Some(seen) = colors.both.as_mut() {
            seen.copy_from_slice(fb.color.pixels());
        }
    }

    /// The buffers are the framebuffer's new size: the other one is dropped (reallocated
    /// black when next needed), and the framebuffer holds the back buffer again.
    pub(super) fn resize_color_buffers(&mut self) {
        self.colors.other = None;
        self.colors.front_in_fb = false;
        self.place_draw_buffer();
    }

    /// Sets aside the other buffer (for glPushAttrib's copy of the state, which holds none).
    pub(super) fn take_color_buffers(&mut self) -> (Option<Canvas>, Option<Vec<Rgba8>>) {
        (self.colors.other.take(), self.colors.both.take())
    }

    /// Puts back what [`Context::take_color_buffers`] set aside.
    pub(super) fn put_color_buffers(
        &mut self,
        (other, both): (Option<Canvas>, Option<Vec<Rgba8>>),
    ) {
        (self.colors.other, self.colors.both) = (other, both);
    }
}
