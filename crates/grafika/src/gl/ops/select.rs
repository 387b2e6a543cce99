//! Selection (OpenGL 1.3 §5.2): glRenderMode(GL_SELECT) draws nothing; every primitive that
//! survives clipping and culling (and every valid raster position of glRasterPos, glBitmap,
//! glDrawPixels and glCopyPixels) sets the hit flag and widens the hit's window-depth range;
//! a change of the name stack (glInitNames, glPushName, glPopName, glLoadName) or leaving
//! selection mode writes the hit record — the stack's depth, the minimum and maximum depth
//! scaled to 2³² − 1, the names — into the buffer glSelectBuffer gave. glRenderMode, which
//! switches among rendering, selection and feedback (`feedback.rs`), is here.

use crate::gl::consts as gl;
use crate::gl::Context;

/// GL_MAX_NAME_STACK_DEPTH.
pub(crate) const MAX_NAMES: usize = 64;

/// The selection state of a context.
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct Selection {
    /// glSelectBuffer's size; `None` before the first call.
    size: Option<usize>,
    /// The values written so far (at most `size`).
    records: Vec<u32>,
    /// Whether a value did not fit.
    overflow: bool,
    hits: i32,
    names: Vec<u32>,
    /// The depth range of the primitives since the last record, if any hit.
    hit: Option<(f64, f64)>,
    /// The C ABI's address of the client's buffer (opaque here).
    client: usize,
}

impl Selection {
    fn write(&mut self, v: u32) {
        if self.records.len() < self.size.unwrap_or(0) {
            self.records.push(v);
        } else {
            self.overflow = true;
        }
    }

    /// Writes the pending hit record, if there is a hit. Depths are scaled as Mesa scales
    /// them: the single-precision product with 4294967295 converted through a 64-bit integer
    /// (so a depth of exactly 1 wraps to 0, as in Mesa's builds for x86-64).
    fn flush_hit(&mut self) {
        let Some((lo, hi)) = self.hit.take() else {
            return;
        };
        let scale = |z: f64| (4_294_967_295.0f32 * z as f32) as i64 as u32;
        self.write(self.names.len() as u32);
        self.write(scale(lo));
        self.write(scale(hi));
        for k in 0..self.names.len() {
            self.write(self.names[k]);
        }
        self.hits += 1;
    }
}

/// glInitNames().
pub(super) fn init_names(c: &mut Context) {
    if c.render_mode == gl::SELECT {
        c.select.flush_hit();
        c.select.names.clear();
    }
}

/// glPushName(name): GL_STACK_OVERFLOW beyond [`MAX_NAMES`].
pub(super) fn push_name(c: &mut Context, name: u32) {
    if c.render_mode != gl::SELECT {
        return;
    }
    c.select.flush_hit();
    if c.select.names.len() >= MAX_NAMES {
        return c.set_error(gl::STACK_OVERFLOW);
    }
    c.select.names.push(name);
}

/// glPopName(): GL_STACK_UNDERFLOW on an empty stack.
pub(super) fn pop_name(c: &mut Context) {
    if c.render_mode != gl::SELECT {
        return;
    }
    c.select.flush_hit();
    if c.select.names.pop().is_none() {
        c.set_error(gl::STACK_UNDERFLOW);
    }
}

/// glLoadName(name): GL_INVALID_OPERATION on an empty stack.
pub(super) fn load_name(c: &mut Context, name: u32) {
    if c.render_mode != gl::SELECT {
        return;
    }
    c.select.flush_hit();
    match c.select.names.last_mut() {
        Some(top) => *top = name,
        None => c.set_error(gl::INVALID_OPERATION),
    }
}

/// glSelectBuffer(size): GL_INVALID_OPERATION in selection mode.
pub(super) fn select_buffer(c: &mut Context, size: i32) {
    if c.render_mode == gl::SELECT {
        return c.set_error(gl::INVALID_OPERATION);
    }
    if size < 0 {
        return c.set_error(gl::INVALID_VALUE);
    }
    c.select.size = Some(size as usize);
    c.select.records.clear();
}

impl Context {
    /// The render mode now (GL_RENDER, GL_SELECT or GL_FEEDBACK), at any time — glGet of
    /// GL_RENDER_MODE is refused between glBegin and glEnd.
    pub fn current_render_mode(&self) -> u32 {
        self.render_mode
    }

    /// glRenderMode(mode): the number of hit records when leaving selection mode, of values
    /// when leaving feedback mode (−1 if the buffer overflowed), 0 otherwise;
    /// GL_INVALID_OPERATION entering selection or feedback without its buffer, or between
    /// glBegin and glEnd.
    pub fn render_mode(&mut self, mode: u32) -> i32 {
        if self.refused_in_begin() {
            return 0;
        }
        if !matches!(mode, gl::RENDER | gl::SELECT | gl::FEEDBACK) {
            self.set_error(gl::INVALID_ENUM);
            return 0;
        }
        if (mode == gl::FEEDBACK && !self.has_feedback_buffer())
            || (mode == gl::SELECT && self.select.size.is_none())
        {
            self.set_error(gl::INVALID_OPERATION);
            return 0;
        }
        let result = if self.render_mode == gl::SELECT {
            self.select.flush_hit();
            let n = if self.select.overflow {
                -1
            } else {
                self.select.hits
            };
            self.select.hits = 0;
            self.select.overflow = false;
            self.select.names.clear();
            n
        } else if self.render_mode == gl::FEEDBACK {
            self.end_feedback()
        } else {
            0
        };
        if mode == gl::SELECT {
            self.select.records.clear();
        }
        if mode == gl::FEEDBACK {
            self.begin_feedback();
        }
        self.render_mode = mode;
        self.derived = None;
        result
    }

    /// The selection buffer's values written since selection mode was last entered (what a
    /// C program reads from its glSelectBuffer array).
    pub fn select_records(&self) -> &[u32] {
        &self.select.records
    }

    /// The C ABI's record of the client's selection array (an address, opaque to the
    /// context).
    pub fn set_select_client(&mut self, address: usize) {
        self.select.client = address;
    }

    /// The address [`Context::set_select_client`] recorded.
    pub fn select_client(&self) -> usize {
        self.select.client
    }

    /// In selection mode: a hit at window depths `lo..=hi`.
    pub(in crate::gl) fn select_hit(&mut self, lo: f64, hi: f64) {
        let h = &mut self.select.hit;
        *h = Some(h.map_or((lo, hi), |(a, b)| (a.min(lo), b.max(hi))));
    }

    /// In selection mode: the hit of a valid raster position (glRasterPos, glBitmap,
    /// glDrawPixels, glCopyPixels); `true` when the mode draws nothing.
    pub(in crate::gl) fn selecting_raster(&mut self) -> bool {
        if self.render_mode != gl::SELECT {
            return false;
        }
        if let Some(z) = self.raster.map(|r| r.z) {
            self.select_hit(z, z);
        }
        true
    }

    /// The selection values of glGet (`None` for another `pname`).
    pub(crate) fn select_state(&self, pname: u32) -> Option<Vec<f64>> {
        Some(match pname {
            gl::RENDER_MODE => vec![f64::from(self.render_mode)],
            gl::NAME_STACK_DEPTH => vec![self.select.names.len() as f64],
            gl::MAX_NAME_STACK_DEPTH => vec![MAX_NAMES as f64],
            gl::SELECTION_BUFFER_SIZE => vec![self.select.size.unwrap_or(0) as f64],
            _ => return None,
        })
    }
}
