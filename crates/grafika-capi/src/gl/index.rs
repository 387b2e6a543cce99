//! Colour-index and multisample calls that RGBA mode without sample buffers keeps as state
//! only (gl.h): glIndex, glClearIndex, glIndexPointer, glSampleCoverage; and selection:
//! glSelectBuffer, glRenderMode (which copies the hit records into the program's array when
//! selection mode ends), the name stack.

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
            let ok = size >= 0 && x.get_integerv(gl::RENDER_MODE) != [gl::SELECT as GLint];
            x.select_buffer(size);
            if ok {
                x.set_select_client(buffer as usize);
            }
        })
    }
    fn glRenderMode(mode: GLenum) -> GLint {
        crate::current::with_gl(0, |x| {
            let selecting = x.get_integerv(gl::RENDER_MODE) == [gl::SELECT as GLint];
            let n = x.render_mode(mode);
            if selecting && x.get_integerv(gl::RENDER_MODE) != [gl::SELECT as GLint] {
                // The buffer has room for what the context kept (it kept at most its size).
                let p = x.select_client() as *mut GLuint;
                unsafe { write(p, x.select_records()) };
            }
            n
        })
    }
    fn glInitNames() { on(|x| x.init_names()) }
    fn glLoadName(name: GLuint) { on(|x| x.load_name(name)) }
    fn glPushName(name: GLuint) { on(|x| x.push_name(name)) }
    fn glPopName() { on(|x| x.pop_name()) }
}
