//! The framebuffer as a whole (OpenGL 1.5 §4.2, §5.5): clearing and its values, the write
//! masks, the draw and read buffers, glFlush and glFinish.

use crate::color::Rgba8;
use crate::gl::consts as gl;
use crate::gl::Context;
use crate::pipeline;

/// glClear(mask): every buffer named, inside the scissor box when it is on; depth only
/// where glDepthMask allows, stencil through glStencilMask.
pub(super) fn clear(c: &mut Context, mask: u32) {
    let known =
        gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT | gl::ACCUM_BUFFER_BIT;
    if mask & !known != 0 {
        return c.set_error(gl::INVALID_VALUE);
    }
    if c.render_mode != gl::RENDER {
        return; // selection and feedback draw nothing, glClear included (as Mesa does)
    }
    if mask & gl::COLOR_BUFFER_BIT != 0 && c.draw_buffer != gl::NONE {
        let v = c.clear_color.map(crate::color::to_byte_f32);
        let color = Rgba8::new(v[0], v[1], v[2], v[3]);
        let m = c.color_mask;
        c.clear_both(|c| {
            if m == [true; 4] {
                c.clear_region(|fb, i| fb.color.pixels_mut()[i] = color);
            } else {
                // glColorMask applies to glClear too (§4.2.3).
                c.clear_region(|fb, i| {
                    let p = &mut fb.color.pixels_mut()[i];
                    *p = Rgba8::new(
                        if m[0] { color.r } else { p.r },
                        if m[1] { color.g } else { p.g },
                        if m[2] { color.b } else { p.b },
                        if m[3] { color.a } else { p.a },
                    );
                });
            }
        });
    }
    if mask & gl::DEPTH_BUFFER_BIT != 0 && c.depth_write {
        let d = c.clear_depth as f32;
        c.clear_region(|fb, i| fb.depth[i] = d);
    }
    if mask & gl::ACCUM_BUFFER_BIT != 0 {
        let v = c.clear_accum;
        c.each_accum(|a, _| *a = v);
    }
    if mask & gl::STENCIL_BUFFER_BIT != 0 && !c.fb.stencil.is_empty() {
        let (value, keep) = (c.clear_stencil, !c.stencil.write_mask);
        c.clear_region(|fb, i| {
            let s = &mut fb.stencil[i];
            *s = (*s & keep) | (value & !keep);
        });
    }
}

/// glClearColor: clamped to [0, 1], NaN as 0.
pub(super) fn clear_color(c: &mut Context, r: f32, g: f32, b: f32, a: f32) {
    c.clear_color = [r, g, b, a].map(|v| if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) });
}

/// glClearDepth: clamped to [0, 1], NaN as 0.
pub(super) fn clear_depth(c: &mut Context, depth: f64) {
    c.clear_depth = if depth.is_nan() {
        0.0
    } else {
        depth.clamp(0.0, 1.0)
    };
}

/// glClearStencil: the low 8 bits.
pub(super) fn clear_stencil(c: &mut Context, s: i32) {
    c.clear_stencil = (s & 0xFF) as u8;
}

/// glClearAccum: clamped to [−1, 1], NaN as 0.
pub(super) fn clear_accum(c: &mut Context, r: f32, g: f32, b: f32, a: f32) {
    c.clear_accum = [r, g, b, a].map(|v| if v.is_nan() { 0.0 } else { v.clamp(-1.0, 1.0) });
}

/// glAccum(op, value) (OpenGL 1.3 §4.2.4), on the pixels inside the scissor box when it is
/// on: GL_ACCUM adds value × the colour buffer to the accumulation buffer, GL_LOAD replaces it
/// with that, GL_ADD adds value, GL_MULT multiplies by value (each kept in [−1, 1], as Mesa's
/// 16-bit signed buffer keeps it), GL_RETURN writes value × the accumulation buffer, clamped
/// to [0, 1], into the colour buffer through glColorMask. A NaN value counts as 0.
pub(super) fn accum(c: &mut Context, op: u32, value: f32) {
    if !matches!(op, gl::ACCUM | gl::LOAD | gl::RETURN | gl::MULT | gl::ADD) {
        return c.set_error(gl::INVALID_ENUM);
    }
    let v = if value.is_nan() { 0.0 } else { value };
    let keep = |x: f32| x.clamp(-1.0, 1.0);
    if op == gl::RETURN {
        let m = c.color_mask;
        let pixels: Vec<(usize, [f32; 4])> = {
            let mut out = Vec::new();
            c.each_accum(|a, i| out.push((i, *a)));
            out
        };
        let px = c.fb.color.pixels_mut();
        for (i, a) in pixels {
            let b = a.map(|x| crate::color::to_byte_f32((v * x).clamp(0.0, 1.0)));
            let p = &mut px[i];
            *p = Rgba8::new(
                if m[0] { b[0] } else { p.r },
                if m[1] { b[1] } else { p.g },
                if m[2] { b[2] } else { p.b },
                if m[3] { b[3] } else { p.a },
            );
        }
        return;
    }
    let colors: Vec<[f32; 4]> =
        c.fb.color
            .pixels()
            .iter()
            .map(|p| [p.r, p.g, p.b, p.a].map(|x| f32::from(x) / 255.0))
            .collect();
    c.each_accum(|a, i| {
        let col = colors[i];
        for k in 0..4 {
            a[k] = keep(match op {
                gl::ACCUM => a[k] + v * col[k],
                gl::LOAD => v * col[k],
                gl::ADD => a[k] + v,
                _ => a[k] * v,
            });
        }
    });
}

/// glDepthMask(flag).
pub(super) fn depth_mask(c: &mut Context, flag: bool) {
    c.depth_write = flag;
}

/// glColorMask(red, green, blue, alpha): which channels fragments and glClear write.
pub(super) fn color_mask(c: &mut Context, red: bool, green: bool, blue: bool, alpha: bool) {
    c.color_mask = [red, green, blue, alpha];
}

/// glIndexMask: colour-index mode only; recorded for glGet, without effect in RGBA.
pub(super) fn index_mask(c: &mut Context, mask: u32) {
    c.index_mask = mask;
}

/// glStencilMask: the low 8 bits.
pub(super) fn stencil_mask(c: &mut Context, mask: u32) {
    c.stencil.write_mask = (mask & 0xFF) as u8;
}

/// glDrawBuffer: the front buffer, the back one, both (GL_FRONT_AND_BACK, GL_LEFT) or none
/// ([`crate::gl::Context::set_double_buffered`]; a single-buffered context draws every mode but
/// GL_NONE into its one buffer). A GLX window shows a picture drawn to the front at glFlush.
pub(super) fn draw_buffer(c: &mut Context, mode: u32) {
    match mode {
        gl::NONE
        | gl::FRONT
        | gl::BACK
        | gl::LEFT
        | gl::FRONT_LEFT
        | gl::BACK_LEFT
        | gl::FRONT_AND_BACK => {
            c.draw_buffer = mode;
            c.place_draw_buffer();
        }
        _ => c.set_error(gl::INVALID_ENUM),
    }
}

/// glReadBuffer: the buffer glReadPixels, glCopyPixels and glCopyTexImage read.
pub(super) fn read_buffer(c: &mut Context, mode: u32) {
    if matches!(
        mode,
        gl::FRONT | gl::BACK | gl::LEFT | gl::FRONT_LEFT | gl::BACK_LEFT
    ) {
        c.colors.read = mode;
    } else {
        c.set_error(gl::INVALID_ENUM);
    }
}

/// glFlush: the frame is presented (OSMesa copies it out, a single-buffered window shows it).
pub(super) fn flush(c: &mut Context) {
    c.presented += 1;
}

/// glFinish: as glFlush.
pub(super) fn finish(c: &mut Context) {
    c.presented += 1;
}

impl Context {
    /// Calls `f` on every accumulation-buffer pixel inside the scissor box (when enabled),
    /// with its index; the buffer is made (zero) at its first use.
    fn each_accum(&mut self, mut f: impl FnMut(&mut [f32; 4], usize)) {
        let (w, h) = (self.width, self.height);
        let n = (w.max(0) as usize) * (h.max(0) as usize);
        if self.accum.len() != n {
            self.accum = vec![[0.0; 4]; n];
        }
        let scissor = self.caps.scissor.then_some(self.scissor_box);
        let (x0, y0, x1, y1) = pipeline::writable_rect(w, h, scissor);
        for y in y0..y1 {
            for x in x0..x1 {
                let i = (y * w + x) as usize;
                f(&mut self.accum[i], i);
            }
        }
    }

    /// Writes every pixel of the framebuffer inside the scissor box (when enabled).
    fn clear_region(&mut self, mut write: impl FnMut(&mut pipeline::Framebuffer, usize)) {
        let w = self.width;
        let scissor = self.caps.scissor.then_some(self.scissor_box);
        let (x0, y0, x1, y1) = pipeline::writable_rect(w, self.height, scissor);
        for y in y0..y1 {
            for x in x0..x1 {
                write(&mut self.fb, (y * w + x) as usize);
            }
        }
    }
}

/// glClearIndex: the colour index glClear would write in colour-index mode (no effect in RGBA
/// mode; kept for glGet).
pub(super) fn clear_index(c: &mut Context, index: f32) {
    c.clear_index = index;
}
