//! Entry points that exist so that programs linking them load, and that refuse their work as
//! Mesa does when it lacks the feature: the ARB_imaging subset of OpenGL 1.2 (colour tables,
//! convolution, histogram, minmax) sets GL_INVALID_OPERATION, as Mesa's llvmpipe does (it does
//! not export ARB_imaging); the compressed-texture calls of 1.3 set GL_INVALID_ENUM, since
//! grafika has no compressed internal formats (GL_NUM_COMPRESSED_TEXTURE_FORMATS is 0), and
//! glGetCompressedTexImage GL_INVALID_OPERATION (no texture is compressed).
//! `grafika_capi::support` lists them as refused.

// The parameters are named as gl.h names them (the prototype table and the generated header
// show the names); the calls use none of them.
#![allow(unused_variables)]

use super::on;
use crate::c_api;
use crate::types::*;
use grafika::gl::consts as gl;

/// The ARB_imaging subset's answer.
fn imaging() {
    on(|c| c.set_error(gl::INVALID_OPERATION))
}

/// The compressed-texture calls' answer: no compressed internal format exists.
fn compressed() {
    on(|c| c.set_error(gl::INVALID_ENUM))
}

c_api! {
    GL_REFUSED;
    fn glColorTable(target: GLenum, internalformat: GLenum, width: GLsizei, format: GLenum, kind: GLenum, table: *const GLvoid) { imaging() }
    fn glColorSubTable(target: GLenum, start: GLsizei, count: GLsizei, format: GLenum, kind: GLenum, data: *const GLvoid) { imaging() }
    fn glColorTableParameteriv(target: GLenum, pname: GLenum, params: *const GLint) { imaging() }
    fn glColorTableParameterfv(target: GLenum, pname: GLenum, params: *const GLfloat) { imaging() }
    fn glCopyColorSubTable(target: GLenum, start: GLsizei, x: GLint, y: GLint, width: GLsizei) { imaging() }
    fn glCopyColorTable(target: GLenum, internalformat: GLenum, x: GLint, y: GLint, width: GLsizei) { imaging() }
    fn glGetColorTable(target: GLenum, format: GLenum, kind: GLenum, table: *mut GLvoid) { imaging() }
    fn glGetColorTableParameterfv(target: GLenum, pname: GLenum, params: *mut GLfloat) { imaging() }
    fn glGetColorTableParameteriv(target: GLenum, pname: GLenum, params: *mut GLint) { imaging() }
    fn glHistogram(target: GLenum, width: GLsizei, internalformat: GLenum, sink: GLboolean) { imaging() }
    fn glResetHistogram(target: GLenum) { imaging() }
    fn glGetHistogram(target: GLenum, reset: GLboolean, format: GLenum, kind: GLenum, values: *mut GLvoid) { imaging() }
    fn glGetHistogramParameterfv(target: GLenum, pname: GLenum, params: *mut GLfloat) { imaging() }
    fn glGetHistogramParameteriv(target: GLenum, pname: GLenum, params: *mut GLint) { imaging() }
    fn glMinmax(target: GLenum, internalformat: GLenum, sink: GLboolean) { imaging() }
    fn glResetMinmax(target: GLenum) { imaging() }
    fn glGetMinmax(target: GLenum, reset: GLboolean, format: GLenum, types: GLenum, values: *mut GLvoid) { imaging() }
    fn glGetMinmaxParameterfv(target: GLenum, pname: GLenum, params: *mut GLfloat) { imaging() }
    fn glGetMinmaxParameteriv(target: GLenum, pname: GLenum, params: *mut GLint) { imaging() }
    fn glConvolutionFilter1D(target: GLenum, internalformat: GLenum, width: GLsizei, format: GLenum, kind: GLenum, image: *const GLvoid) { imaging() }
    fn glConvolutionFilter2D(target: GLenum, internalformat: GLenum, width: GLsizei, height: GLsizei, format: GLenum, kind: GLenum, image: *const GLvoid) { imaging() }
    fn glConvolutionParameterf(target: GLenum, pname: GLenum, params: GLfloat) { imaging() }
    fn glConvolutionParameterfv(target: GLenum, pname: GLenum, params: *const GLfloat) { imaging() }
    fn glConvolutionParameteri(target: GLenum, pname: GLenum, params: GLint) { imaging() }
    fn glConvolutionParameteriv(target: GLenum, pname: GLenum, params: *const GLint) { imaging() }
    fn glCopyConvolutionFilter1D(target: GLenum, internalformat: GLenum, x: GLint, y: GLint, width: GLsizei) { imaging() }
    fn glCopyConvolutionFilter2D(target: GLenum, internalformat: GLenum, x: GLint, y: GLint, width: GLsizei, height: GLsizei) { imaging() }
    fn glGetConvolutionFilter(target: GLenum, format: GLenum, kind: GLenum, image: *mut GLvoid) { imaging() }
    fn glGetConvolutionParameterfv(target: GLenum, pname: GLenum, params: *mut GLfloat) { imaging() }
    fn glGetConvolutionParameteriv(target: GLenum, pname: GLenum, params: *mut GLint) { imaging() }
    fn glSeparableFilter2D(target: GLenum, internalformat: GLenum, width: GLsizei, height: GLsizei, format: GLenum, kind: GLenum, row: *const GLvoid, column: *const GLvoid) { imaging() }
    fn glGetSeparableFilter(target: GLenum, format: GLenum, kind: GLenum, row: *mut GLvoid, column: *mut GLvoid, span: *mut GLvoid) { imaging() }
    fn glCompressedTexImage1D(target: GLenum, level: GLint, internalformat: GLenum, width: GLsizei, border: GLint, imageSize: GLsizei, data: *const GLvoid) { compressed() }
    fn glCompressedTexImage2D(target: GLenum, level: GLint, internalformat: GLenum, width: GLsizei, height: GLsizei, border: GLint, imageSize: GLsizei, data: *const GLvoid) { compressed() }
    fn glCompressedTexImage3D(target: GLenum, level: GLint, internalformat: GLenum, width: GLsizei, height: GLsizei, depth: GLsizei, border: GLint, imageSize: GLsizei, data: *const GLvoid) { compressed() }
    fn glCompressedTexSubImage1D(target: GLenum, level: GLint, xoffset: GLint, width: GLsizei, format: GLenum, imageSize: GLsizei, data: *const GLvoid) { compressed() }
    fn glCompressedTexSubImage2D(target: GLenum, level: GLint, xoffset: GLint, yoffset: GLint, width: GLsizei, height: GLsizei, format: GLenum, imageSize: GLsizei, data: *const GLvoid) { compressed() }
    fn glCompressedTexSubImage3D(target: GLenum, level: GLint, xoffset: GLint, yoffset: GLint, zoffset: GLint, width: GLsizei, height: GLsizei, depth: GLsizei, format: GLenum, imageSize: GLsizei, data: *const GLvoid) { compressed() }
    fn glGetCompressedTexImage(target: GLenum, lod: GLint, img: *mut GLvoid) { on(|c| c.set_error(gl::INVALID_OPERATION)) }
}

/// The names of this module's entry points (the support matrix marks them refused).
pub fn names() -> impl Iterator<Item = &'static str> {
    GL_REFUSED.iter().map(|p| p.name)
}
