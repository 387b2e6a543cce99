//! Colour-index and multisample calls that RGBA mode without sample buffers keeps as state
//! only (gl.h): glIndex, glClearIndex, glIndexPointer, glSampleCoverage.

use super::{on, on_array};
use crate::c_api;
use crate::types::*;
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
}
