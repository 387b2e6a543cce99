//! The OSMesa entry points (osmesa.h): off-screen contexts that render into the program's own
//! buffer, as Mesa's OSMesa does. grafika renders into its framebuffer and copies the picture to
//! the buffer (rows bottom first, in the context's format) at glFlush and glFinish — the points
//! where Mesa's buffer is guaranteed to hold it.

use grafika::gl::consts as gl;
use grafika::gl::Context;
use grafika::Rgba8;

use crate::c_api;
use crate::current::{self, Current};
use crate::types::*;

/// OSMESA_RGBA (= GL_RGBA).
pub const OSMESA_RGBA: GLenum = 0x1908;
/// OSMESA_BGRA.
pub const OSMESA_BGRA: GLenum = 0x1;
/// OSMESA_ARGB.
pub const OSMESA_ARGB: GLenum = 0x2;
/// OSMESA_RGB (= GL_RGB).
pub const OSMESA_RGB: GLenum = 0x1907;
/// OSMESA_BGR.
pub const OSMESA_BGR: GLenum = 0x4;

/// The largest buffer side OSMesaMakeCurrent accepts (Mesa's OSMESA_MAX_WIDTH/HEIGHT).
const MAX_SIDE: GLsizei = 16384;

/// An OSMesa context: a GL context (made at the first OSMesaMakeCurrent) and the buffer it
/// renders into.
pub struct OsMesa {
    pub(crate) context: Option<Context>,
    format: GLenum,
    buffer: *mut GLvoid,
    width: usize,
    height: usize,
}

/// `OSMesaContext`: a pointer to an [`OsMesa`].
pub type OSMesaContext = *mut OsMesa;

/// Copies the current OSMesa context's picture to its buffer (nothing for other contexts).
pub(crate) fn copy_out() {
    let Current::OsMesa(p) = current::get() else {
        return;
    };
    // SAFETY: the current pointer is live; the buffer holds width × height pixels of the
    // format, as the program promised OSMesaMakeCurrent.
    let o = unsafe { &mut *p };
    let (Some(c), false) = (o.context.as_ref(), o.buffer.is_null()) else {
        return;
    };
    let pixels = c.framebuffer().color.pixels();
    let bytes = |n: usize| {
        // SAFETY: as above, the buffer holds width × height pixels of n bytes.
        unsafe { std::slice::from_raw_parts_mut(o.buffer.cast::<u8>(), o.width * o.height * n) }
    };
    // Each format's byte order as a function the compiler sees whole (a loop it can vectorize),
    // not an order looked up per byte.
    match o.format {
        OSMESA_BGRA => store(pixels, bytes(4), |p| [p.b, p.g, p.r, p.a]),
        OSMESA_ARGB => store(pixels, bytes(4), |p| [p.a, p.r, p.g, p.b]),
        OSMESA_RGB => store(pixels, bytes(3), |p| [p.r, p.g, p.b]),
        OSMESA_BGR => store(pixels, bytes(3), |p| [p.b, p.g, p.r]),
        _ => store(pixels, bytes(4), |p| [p.r, p.g, p.b, p.a]),
    }
}

/// Writes each pixel's `N` bytes `order(pixel)` to `out`, pixel after pixel.
#[inline(always)]
fn store<const N: usize>(pixels: &[Rgba8], out: &mut [u8], order: impl Fn(&Rgba8) -> [u8; N]) {
    for (px, dst) in pixels.iter().zip(out.chunks_exact_mut(N)) {
        dst.copy_from_slice(&order(px));
    }
}

fn create(format: GLenum) -> OSMesaContext {
    if ![
        OSMESA_RGBA,
        OSMESA_BGRA,
        OSMESA_ARGB,
        OSMESA_RGB,
        OSMESA_BGR,
    ]
    .contains(&format)
    {
        return std::ptr::null_mut();
    }
    Box::into_raw(Box::new(OsMesa {
        context: None,
        format,
        buffer: std::ptr::null_mut(),
        width: 0,
        height: 0,
    }))
}

c_api! {
    OSMESA;
    fn OSMesaCreateContext(format: GLenum, sharelist: OSMesaContext) -> OSMesaContext {
        let _ = sharelist;
        create(format)
    }
    fn OSMesaCreateContextExt(format: GLenum, depth_bits: GLint, stencil_bits: GLint, accum_bits: GLint, sharelist: OSMesaContext) -> OSMesaContext {
        // The framebuffer always has a 24-bit-or-better depth and an 8-bit stencil buffer.
        let _ = (depth_bits, stencil_bits, accum_bits, sharelist);
        create(format)
    }
    fn OSMesaDestroyContext(ctx: OSMesaContext) {
        if ctx.is_null() {
            return;
        }
        if current::get() == Current::OsMesa(ctx) {
            current::set(Current::None);
        }
        drop(unsafe { Box::from_raw(ctx) });
    }
    fn OSMesaMakeCurrent(ctx: OSMesaContext, buffer: *mut GLvoid, kind: GLenum, width: GLsizei, height: GLsizei) -> GLboolean {
        // No context and no buffer: this thread lets go of its context (as Mesa's does), so
        // that another thread may make it current.
        if ctx.is_null() && buffer.is_null() {
            if matches!(current::get(), Current::OsMesa(_)) {
                current::set(Current::None);
            }
            return 1;
        }
        let Some(o) = (unsafe { ctx.as_mut() }) else {
            return 0;
        };
        if buffer.is_null() || kind != gl::UNSIGNED_BYTE || !(1..=MAX_SIDE).contains(&width) || !(1..=MAX_SIDE).contains(&height) {
            return 0;
        }
        let (w, h) = (width as u32, height as u32);
        match o.context.as_mut() {
            None => match Context::new(w, h) {
                Ok(c) => o.context = Some(c),
                Err(_) => return 0,
            },
            Some(c) if (o.width, o.height) != (w as usize, h as usize) => {
                if c.resize(w, h).is_err() {
                    return 0;
                }
            }
            Some(_) => {}
        }
        (o.buffer, o.width, o.height) = (buffer, w as usize, h as usize);
        current::set(Current::OsMesa(ctx));
        1
    }
    fn OSMesaGetCurrentContext() -> OSMesaContext {
        match current::get() {
            Current::OsMesa(p) => p,
            _ => std::ptr::null_mut(),
        }
    }
}
