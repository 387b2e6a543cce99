//! The entry points of the OpenGL 1.x-era extensions grafika advertises beyond OpenGL 1.3's own
//! (glext.h): GL_ARB_window_pos's glWindowPos*ARB, GL_EXT_vertex_array's *EXT calls (the
//! 1.1 vertex arrays with an element count, which grafika checks and otherwise ignores, as
//! the extension allows), GL_EXT_texture3D's aliases of OpenGL 1.2's 3D texture calls,
//! GL_ARB_vertex_buffer_object's buffer objects and GL_ARB_map_buffer_range's mapping of part of
//! one. (GL_ARB_pixel_buffer_object has no calls of its own: the pixel calls read and write
//! the bound buffer, `super::unpack_source` and `super::pack_target`.)

use super::{index::glIndexPointer, on, on_array};
use crate::current::with_gl;
use crate::types::*;
use crate::{c_api, write};
use grafika::gl::consts as gl;

/// GL_INVALID_VALUE for a negative GL_EXT_vertex_array count; `true` when it is valid.
fn count_ok(count: GLsizei) -> bool {
    if count < 0 {
        on(|c| c.set_error(gl::INVALID_VALUE));
    }
    count >= 0
}

c_api! {
    GL_EXT;
    fn glWindowPos2sARB(x: GLshort, y: GLshort) { on(|c| c.window_pos3(x.into(), y.into(), 0.0)) }
    fn glWindowPos2iARB(x: GLint, y: GLint) { on(|c| c.window_pos3(x.into(), y.into(), 0.0)) }
    fn glWindowPos2fARB(x: GLfloat, y: GLfloat) { on(|c| c.window_pos3(x.into(), y.into(), 0.0)) }
    fn glWindowPos2dARB(x: GLdouble, y: GLdouble) { on(|c| c.window_pos3(x, y, 0.0)) }
    fn glWindowPos3sARB(x: GLshort, y: GLshort, z: GLshort) { on(|c| c.window_pos3(x.into(), y.into(), z.into())) }
    fn glWindowPos3iARB(x: GLint, y: GLint, z: GLint) { on(|c| c.window_pos3(x.into(), y.into(), z.into())) }
    fn glWindowPos3fARB(x: GLfloat, y: GLfloat, z: GLfloat) { on(|c| c.window_pos3(x.into(), y.into(), z.into())) }
    fn glWindowPos3dARB(x: GLdouble, y: GLdouble, z: GLdouble) { on(|c| c.window_pos3(x, y, z)) }
    fn glWindowPos2svARB(v: *const GLshort) { unsafe { on_array::<2, _>(v, |c, a| c.window_pos3(a[0].into(), a[1].into(), 0.0)) } }
    fn glWindowPos2ivARB(v: *const GLint) { unsafe { on_array::<2, _>(v, |c, a| c.window_pos3(a[0].into(), a[1].into(), 0.0)) } }
    fn glWindowPos2fvARB(v: *const GLfloat) { unsafe { on_array::<2, _>(v, |c, a| c.window_pos3(a[0].into(), a[1].into(), 0.0)) } }
    fn glWindowPos2dvARB(v: *const GLdouble) { unsafe { on_array::<2, _>(v, |c, a| c.window_pos3(a[0], a[1], 0.0)) } }
    fn glWindowPos3svARB(v: *const GLshort) { unsafe { on_array::<3, _>(v, |c, a| c.window_pos3(a[0].into(), a[1].into(), a[2].into())) } }
    fn glWindowPos3ivARB(v: *const GLint) { unsafe { on_array::<3, _>(v, |c, a| c.window_pos3(a[0].into(), a[1].into(), a[2].into())) } }
    fn glWindowPos3fvARB(v: *const GLfloat) { unsafe { on_array::<3, _>(v, |c, a| c.window_pos3(a[0].into(), a[1].into(), a[2].into())) } }
    fn glWindowPos3dvARB(v: *const GLdouble) { unsafe { on_array::<3, _>(v, |c, a| c.window_pos3(a[0], a[1], a[2])) } }
    fn glArrayElementEXT(i: GLint) { unsafe { super::glArrayElement(i) } }
    fn glDrawArraysEXT(mode: GLenum, first: GLint, count: GLsizei) { unsafe { super::glDrawArrays(mode, first, count) } }
    fn glGetPointervEXT(pname: GLenum, params: *mut *mut GLvoid) { unsafe { super::glGetPointerv(pname, params) } }
    fn glVertexPointerEXT(size: GLint, kind: GLenum, stride: GLsizei, count: GLsizei, pointer: *const GLvoid) {
        if count_ok(count) { unsafe { super::glVertexPointer(size, kind, stride, pointer) } }
    }
    fn glNormalPointerEXT(kind: GLenum, stride: GLsizei, count: GLsizei, pointer: *const GLvoid) {
        if count_ok(count) { unsafe { super::glNormalPointer(kind, stride, pointer) } }
    }
    fn glColorPointerEXT(size: GLint, kind: GLenum, stride: GLsizei, count: GLsizei, pointer: *const GLvoid) {
        if count_ok(count) { unsafe { super::glColorPointer(size, kind, stride, pointer) } }
    }
    fn glIndexPointerEXT(kind: GLenum, stride: GLsizei, count: GLsizei, pointer: *const GLvoid) {
        if count_ok(count) { unsafe { glIndexPointer(kind, stride, pointer) } }
    }
    fn glTexCoordPointerEXT(size: GLint, kind: GLenum, stride: GLsizei, count: GLsizei, pointer: *const GLvoid) {
        if count_ok(count) { unsafe { super::glTexCoordPointer(size, kind, stride, pointer) } }
    }
    fn glEdgeFlagPointerEXT(stride: GLsizei, count: GLsizei, pointer: *const GLboolean) {
        if count_ok(count) { unsafe { super::glEdgeFlagPointer(stride, pointer.cast()) } }
    }
    fn glTexImage3DEXT(target: GLenum, level: GLint, internalformat: GLenum, width: GLsizei, height: GLsizei, depth: GLsizei, border: GLint, format: GLenum, kind: GLenum, pixels: *const GLvoid) {
        // An enum beyond GLint's range is no internal format: -1 is refused as one.
        let internalformat = GLint::try_from(internalformat).unwrap_or(-1);
        unsafe { super::texture::glTexImage3D(target, level, internalformat, width, height, depth, border, format, kind, pixels) }
    }
    fn glTexSubImage3DEXT(target: GLenum, level: GLint, xoffset: GLint, yoffset: GLint, zoffset: GLint, width: GLsizei, height: GLsizei, depth: GLsizei, format: GLenum, kind: GLenum, pixels: *const GLvoid) {
        unsafe { super::texture::glTexSubImage3D(target, level, xoffset, yoffset, zoffset, width, height, depth, format, kind, pixels) }
    }
    fn glGenBuffersARB(n: GLsizei, buffers: *mut GLuint) {
        on(|c| {
            let names = c.gen_buffers(n);
            if !names.is_empty() {
                if buffers.is_null() {
                    return c.set_error(gl::INVALID_VALUE);
                }
                unsafe { write(buffers, &names) };
            }
        })
    }
    fn glDeleteBuffersARB(n: GLsizei, buffers: *const GLuint) {
        on(|c| match usize::try_from(n) {
            Err(_) => c.set_error(gl::INVALID_VALUE),
            Ok(0) => {}
            Ok(_) if buffers.is_null() => c.set_error(gl::INVALID_VALUE),
            Ok(n) => c.delete_buffers(unsafe { std::slice::from_raw_parts(buffers, n) }),
        })
    }
    fn glIsBufferARB(buffer: GLuint) -> GLboolean { with_gl(0, |c| c.is_buffer(buffer).into()) }
    fn glBindBufferARB(target: GLenum, buffer: GLuint) { on(|c| c.bind_buffer(target, buffer)) }
    fn glBufferDataARB(target: GLenum, size: GLsizeiptrARB, data: *const GLvoid, usage: GLenum) {
        on(|c| {
            let bytes = (!data.is_null() && size > 0)
                .then(|| unsafe { std::slice::from_raw_parts(data.cast::<u8>(), size as usize) });
            c.buffer_data(target, size, bytes, usage)
        })
    }
    fn glBufferSubDataARB(target: GLenum, offset: GLintptrARB, size: GLsizeiptrARB, data: *const GLvoid) {
        on(|c| match usize::try_from(size) {
            Err(_) => c.set_error(gl::INVALID_VALUE),
            Ok(n) if n > 0 && data.is_null() => c.set_error(gl::INVALID_VALUE),
            Ok(0) => c.buffer_sub_data(target, offset, &[]),
            Ok(n) => c.buffer_sub_data(target, offset, unsafe { std::slice::from_raw_parts(data.cast::<u8>(), n) }),
        })
    }
    fn glGetBufferSubDataARB(target: GLenum, offset: GLintptrARB, size: GLsizeiptrARB, data: *mut GLvoid) {
        on(|c| {
            if let Some(bytes) = c.get_buffer_sub_data(target, offset, size) {
                if !bytes.is_empty() {
                    if data.is_null() {
                        return c.set_error(gl::INVALID_VALUE);
                    }
                    unsafe { write(data.cast::<u8>(), &bytes) };
                }
            }
        })
    }
    fn glMapBufferARB(target: GLenum, access: GLenum) -> *mut GLvoid {
        with_gl(std::ptr::null_mut(), |c| c.map_buffer(target, access).cast())
    }
    fn glUnmapBufferARB(target: GLenum) -> GLboolean { with_gl(0, |c| c.unmap_buffer(target).into()) }
    fn glMapBufferRange(target: GLenum, offset: GLintptr, length: GLsizeiptr, access: GLbitfield) -> *mut GLvoid {
        with_gl(std::ptr::null_mut(), |c| c.map_buffer_range(target, offset, length, access).cast())
    }
    fn glFlushMappedBufferRange(target: GLenum, offset: GLintptr, length: GLsizeiptr) {
        on(|c| c.flush_mapped_buffer_range(target, offset, length))
    }
    fn glGetBufferParameterivARB(target: GLenum, pname: GLenum, params: *mut GLint) {
        on(|c| {
            if let Some(v) = c.get_buffer_parameter(target, pname) {
                if params.is_null() {
                    return c.set_error(gl::INVALID_VALUE);
                }
                unsafe { write(params, &[v.clamp(0, i64::from(GLint::MAX)) as GLint]) };
            }
        })
    }
    fn glGetBufferPointervARB(target: GLenum, pname: GLenum, params: *mut *mut GLvoid) {
        on(|c| {
            if let Some(p) = c.get_buffer_pointer(target, pname) {
                if params.is_null() {
                    return c.set_error(gl::INVALID_VALUE);
                }
                unsafe { write(params, &[p.cast::<GLvoid>()]) };
            }
        })
    }
}
