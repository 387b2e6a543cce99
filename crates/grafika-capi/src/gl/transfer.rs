//! Pixel transfer (gl.h, OpenGL 1.0 §3.6.3): glPixelTransfer, glPixelMap reading exactly the
//! `mapsize` values given (integer forms scaled to [0, 1] for colour maps, taken as they are for
//! the index maps), and glGetPixelMap writing the map's size of values.

use super::on;
use crate::types::*;
use crate::{c_api, write};
use grafika::gl::consts as gl;
use grafika::pixels::{is_index_map, MAX_PIXEL_MAP};

/// glPixelMap's `n` values at `p`, each converted by `f` (`None`, with the GL error, for a
/// null pointer or a size outside [1, GL_MAX_PIXEL_MAP_TABLE] — nothing is read then).
///
/// # Safety
/// A non-null `p` must point to `n` readable values.
unsafe fn read_map<T: Copy>(map: GLenum, n: GLsizei, p: *const T, f: impl Fn(T) -> f64) {
    on(|x| {
        if !(1..=MAX_PIXEL_MAP as GLsizei).contains(&n) || p.is_null() {
            // An empty map gives the call's own error (GL_INVALID_ENUM before GL_INVALID_VALUE).
            return x.pixel_map(map, Vec::new());
        }
        let values = (0..n as usize)
            .map(|i| f(unsafe { p.add(i).read_unaligned() }))
            .collect();
        x.pixel_map(map, values);
    })
}

/// glGetPixelMap: the map's entries converted by `f` written to `p`.
///
/// # Safety
/// A non-null `p` must have room for the map's size of values.
unsafe fn write_map<T: Copy>(map: GLenum, p: *mut T, f: impl Fn(f64) -> T) {
    on(|x| {
        if let Some(values) = x.get_pixel_map(map) {
            if p.is_null() {
                return x.set_error(gl::INVALID_VALUE);
            }
            let out: Vec<T> = values.into_iter().map(f).collect();
            unsafe { write(p, &out) };
        }
    })
}

/// An integer entry as glPixelMapuiv/usv give it: the value itself for an index map, else
/// scaled from [0, `max`] to [0, 1].
fn from_integer(map: GLenum, v: f64, max: f64) -> f64 {
    if is_index_map(map) {
        v
    } else {
        v / max
    }
}

/// An entry as glGetPixelMapuiv/usv return it: the index (saturated) for an index map, else
/// scaled from [0, 1] to [0, `max`] and rounded.
fn to_integer(map: GLenum, v: f64, max: f64) -> f64 {
    if is_index_map(map) {
        v.clamp(0.0, max)
    } else {
        (v * max).round().clamp(0.0, max)
    }
}

c_api! {
    GL_TRANSFER;
    fn glPixelTransferf(pname: GLenum, param: GLfloat) { on(|x| x.pixel_transfer(pname, param.into())) }
    fn glPixelTransferi(pname: GLenum, param: GLint) { on(|x| x.pixel_transfer(pname, param.into())) }
    fn glPixelMapfv(map: GLenum, mapsize: GLsizei, values: *const GLfloat) {
        unsafe { read_map(map, mapsize, values, f64::from) }
    }
    fn glPixelMapuiv(map: GLenum, mapsize: GLsizei, values: *const GLuint) {
        unsafe { read_map(map, mapsize, values, |v| from_integer(map, v.into(), u32::MAX.into())) }
    }
    fn glPixelMapusv(map: GLenum, mapsize: GLsizei, values: *const GLushort) {
        unsafe { read_map(map, mapsize, values, |v| from_integer(map, v.into(), u16::MAX.into())) }
    }
    fn glGetPixelMapfv(map: GLenum, values: *mut GLfloat) {
        unsafe { write_map(map, values, |v| v as f32) }
    }
    fn glGetPixelMapuiv(map: GLenum, values: *mut GLuint) {
        unsafe { write_map(map, values, |v| to_integer(map, v, u32::MAX.into()) as u32) }
    }
    fn glGetPixelMapusv(map: GLenum, values: *mut GLushort) {
        unsafe { write_map(map, values, |v| to_integer(map, v, u16::MAX.into()) as u16) }
    }
}
