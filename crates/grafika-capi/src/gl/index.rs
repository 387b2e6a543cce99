//! Colour-index and multisample calls that RGBA mode without sample buffers keeps as state
//! only (gl.h): glIndex, glClearIndex, glIndexPointer, glSampleCoverage; and selection:
//! glSelectBuffer, glRenderMode (which copies the hit records or the feedback values into the
//! program's array when selection or feedback mode ends), the name stack; and feedback:
//! glFeedbackBuffer, glPassThrough.

use super::{on, on_array};
use crate::types::*;
use crate::{c_api, write};
use grafika::gl::consts as gl;

c_api! {
    GL_INDEX;
    fn glIndexs(c: GLshort) { on(|x| x.index(c.into())) }
    fn glIndexi(c: GLint) { on(|x| x.index(c as f32)) }
    fn glIndexf(c: GLfloat) { on(|x| x.index(c)) }
    fn glIndexd(c: GLdouble) { on(|x| x.index(c as f32)) }
    fn glIndexub(c: GLubyte) { on(|x| x.index(c.into())) }
    fn glIndexsv(c: *const GLshort) { unsafe { on_array::<1, _>(c, |x, c| x.index(c[0].into())) } }
    fn glIndexiv(c: *const GLint) { unsafe { on_array::<1, _>(c, |x, c| x.index(c[0] as f32)) } }
    fn glIndexfv(c: *const GLfloat) { unsafe { on_array::<1, _>(c, |x, c| x.index(c[0])) } }
    fn glIndexdv(c: *const GLdouble) { unsafe { on_array::<1, _>(c, |x, c| x.index(c[0] as f32)) } }
    fn glIndexubv(c: *const GLubyte) { unsafe { on_array::<1, _>(c, |x, c| x.index(c[0].into())) } }
    fn glClearIndex(c: GLfloat) { on(|x| x.clear_index(c)) }
    /// glIndexPointer: the type and stride checked; RGBA mode reads no colour indices.
    fn glIndexPointer(kind: GLenum, stride: GLsizei, ptr: *const GLvoid) {
        let _ = ptr; // no colour indices are read in RGBA mode
        on(|x| {
            if x.refused_in_begin() {
                return;
            }
            if !matches!(kind, gl::UNSIGNED_BYTE | gl::SHORT | gl::INT | gl::FLOAT | gl::DOUBLE) {
                x.set_error(gl::INVALID_ENUM)
            } else if stride < 0 {
                x.set_error(gl::INVALID_VALUE)
            }
        })
    }
    fn glSampleCoverage(value: GLclampf, invert: GLboolean) { on(|x| x.sample_coverage(value, invert != 0)) }
    fn glSelectBuffer(size: GLsizei, buffer: *mut GLuint) {
        on(|x| {
            if buffer.is_null() && size > 0 {
                return x.set_error(gl::INVALID_VALUE);
            }
            // The call succeeds outside selection mode with a size of at least 0.
            let ok = size >= 0 && x.current_render_mode() != gl::SELECT;
            x.select_buffer(size);
            if ok {
                x.set_select_client(buffer as usize);
            }
        })
    }
    fn glFeedbackBuffer(size: GLsizei, kind: GLenum, buffer: *mut GLfloat) {
        on(|x| {
            if buffer.is_null() && size > 0 {
                return x.set_error(gl::INVALID_VALUE);
            }
            // The call succeeds outside feedback mode with a size of at least 0 and a type.
            let ok = size >= 0
                && (gl::GL_2D..=gl::GL_4D_COLOR_TEXTURE).contains(&kind)
                && x.current_render_mode() != gl::FEEDBACK;
            x.feedback_buffer(size, kind);
            if ok {
                x.set_feedback_client(buffer as usize);
            }
        })
    }
    fn glPassThrough(token: GLfloat) { on(|x| x.pass_through(token)) }
    fn glRenderMode(mode: GLenum) -> GLint {
        crate::current::with_gl(0, |x| {
            let old = x.current_render_mode();
            let n = x.render_mode(mode);
            if x.current_render_mode() != old {
                // The buffer has room for what the context kept (it kept at most its size).
                if old == gl::SELECT {
                    unsafe { write(x.select_client() as *mut GLuint, x.select_records()) };
                } else if old == gl::FEEDBACK {
                    unsafe { write(x.feedback_client() as *mut GLfloat, x.feedback_values()) };
                }
            }
            n
        })
    }
    fn glInitNames() { on(|x| x.init_names()) }
    fn glLoadName(name: GLuint) { on(|x| x.load_name(name)) }
    fn glPushName(name: GLuint) { on(|x| x.push_name(name)) }
    fn glPopName() { on(|x| x.pop_name()) }
}
