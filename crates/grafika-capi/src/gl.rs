//! The OpenGL 1.x entry points (gl.h): each converts its C arguments and calls the
//! `grafika::gl::Context` method of the op-table entry (or the typed form, query or client-array
//! call) on the current context.

use std::collections::HashMap;
use std::ffi::CString;
use std::sync::Mutex;

use grafika::gl::arrays::{Array, ArraySource};
use grafika::gl::consts as gl;
use grafika::gl::forms::Component;
use grafika::gl::Context;

use crate::current::with_gl;
use crate::types::*;
use crate::{c_api, read, write};

mod eval;
mod ext;
mod forms;
mod index;
pub mod refused;
mod texture;
mod transfer;
pub use eval::GL_EVAL;
pub use ext::GL_EXT;
pub use forms::{GL_FORMS, GL_VECTOR_FORMS};
pub use index::GL_INDEX;
pub use refused::GL_REFUSED;
pub use texture::{GL_TEXTURE, GL_TEXTURE_VECTORS};
pub use transfer::GL_TRANSFER;

/// Runs `f` on the current context (nothing without one).
#[inline]
fn on(f: impl FnOnce(&mut Context)) {
    with_gl((), f)
}

/// Runs `f` with the `N` values at `p`, or sets GL_INVALID_VALUE for a null pointer.
///
/// # Safety
/// A non-null `p` must point to `N` readable values.
#[inline]
pub(crate) unsafe fn on_array<const N: usize, T: Copy>(
    p: *const T,
    f: impl FnOnce(&mut Context, [T; N]),
) {
    on(|c| match unsafe { read::<N, T>(p) } {
        Some(v) => f(c, v),
        None => c.set_error(gl::INVALID_VALUE),
    })
}

/// How many values glLight*v, glMaterial*v, glLightModel*v and glFog*v read for `pname`.
fn param_count(pname: GLenum) -> usize {
    match pname {
        gl::AMBIENT
        | gl::DIFFUSE
        | gl::SPECULAR
        | gl::POSITION
        | gl::EMISSION
        | gl::AMBIENT_AND_DIFFUSE
        | gl::LIGHT_MODEL_AMBIENT
        | gl::FOG_COLOR => 4,
        gl::SPOT_DIRECTION => 3,
        _ => 1,
    }
}

/// Whether `pname` is a colour, which integer forms map as signed normalized values
/// (OpenGL 1.5 §2.14.1: the largest integer to 1.0).
fn is_color(pname: GLenum) -> bool {
    matches!(
        pname,
        gl::AMBIENT
            | gl::DIFFUSE
            | gl::SPECULAR
            | gl::EMISSION
            | gl::AMBIENT_AND_DIFFUSE
            | gl::LIGHT_MODEL_AMBIENT
            | gl::FOG_COLOR
    )
}

/// The parameters of a vector call as the four floats the op table takes.
///
/// # Safety
/// A non-null `p` must point to as many values as `pname` has.
unsafe fn params_f(pname: GLenum, p: *const GLfloat) -> Option<[f32; 4]> {
    if p.is_null() {
        return None;
    }
    let mut out = [0.0; 4];
    for (i, o) in out.iter_mut().enumerate().take(param_count(pname)) {
        *o = unsafe { p.add(i).read_unaligned() };
    }
    Some(out)
}

/// The parameters of an integer vector call: colours normalized, the rest as they are.
///
/// # Safety
/// A non-null `p` must point to as many values as `pname` has.
unsafe fn params_i(pname: GLenum, p: *const GLint) -> Option<[f32; 4]> {
    if p.is_null() {
        return None;
    }
    let mut out = [0.0; 4];
    for (i, o) in out.iter_mut().enumerate().take(param_count(pname)) {
        let v = unsafe { p.add(i).read_unaligned() };
        *o = if is_color(pname) {
            v.normalized() as f32
        } else {
            v.coordinate() as f32
        };
    }
    Some(out)
}

/// Calls `f` with the parameters, or sets GL_INVALID_VALUE for a null pointer.
fn with_params(params: Option<[f32; 4]>, f: impl FnOnce(&mut Context, [f32; 4])) {
    on(|c| match params {
        Some(p) => f(c, p),
        None => c.set_error(gl::INVALID_VALUE),
    })
}

/// A matrix from 16 column-major values.
///
/// # Safety
/// A non-null `m` must point to 16 values.
unsafe fn matrix<T: Copy + Into<f64>>(m: *const T) -> Option<[f64; 16]> {
    unsafe { read::<16, T>(m) }.map(|v| v.map(Into::into))
}

/// `bytes` readable bytes at `p` as a vector (empty for a null pointer or no bytes).
///
/// # Safety
/// A non-null `p` must point to `bytes` readable bytes.
unsafe fn bytes(p: *const GLvoid, bytes: usize) -> Vec<u8> {
    if p.is_null() || bytes == 0 {
        Vec::new()
    } else {
        unsafe { std::slice::from_raw_parts(p.cast::<u8>(), bytes) }.to_vec()
    }
}

/// The `n` bytes a pixel call reads at `p`: from the buffer bound to GL_PIXEL_UNPACK_BUFFER
/// (`p` an offset into it) when one is bound — `None` after GL_INVALID_OPERATION for a range
/// outside it or a mapped buffer — else client memory: GL_INVALID_VALUE (and `None`) for a
/// null pointer to a non-empty image unless `null_ok`, nothing for an allowed one.
///
/// # Safety
/// A non-null `p` with no buffer bound must be readable for `n` bytes.
pub(crate) unsafe fn unpack_source(
    c: &mut Context,
    p: *const GLvoid,
    n: usize,
    null_ok: bool,
) -> Option<Vec<u8>> {
    if let Some(from_buffer) = c.unpack_buffer_bytes(p as usize, n) {
        return from_buffer;
    }
    if n > 0 && p.is_null() && !null_ok {
        c.set_error(gl::INVALID_VALUE);
        return None;
    }
    Some(unsafe { bytes(p, n) })
}

/// A pixel call packing `n` bytes at `p`: `fill` packs into them (they hold what was there:
/// the bytes the layout skips keep their values) and says whether it did. Into the buffer
/// bound to GL_PIXEL_PACK_BUFFER (`p` an offset; GL_INVALID_OPERATION for a range outside it
/// or a mapped buffer) when one is bound, else into client memory (GL_INVALID_VALUE for a null
/// pointer to a non-empty image).
///
/// # Safety
/// A non-null `p` with no buffer bound must be writable for `n` bytes.
pub(crate) unsafe fn pack_target(
    c: &mut Context,
    p: *mut GLvoid,
    n: usize,
    fill: impl FnOnce(&mut Context, &mut [u8]) -> bool,
) {
    match c.pack_buffer_bytes(p as usize, n) {
        Some(None) => {}
        Some(Some(mut data)) => {
            if fill(c, &mut data) {
                c.write_pack_buffer(p as usize, &data);
            }
        }
        None => {
            if n > 0 && p.is_null() {
                return c.set_error(gl::INVALID_VALUE);
            }
            let mut data = unsafe { bytes(p.cast_const(), n) };
            if fill(c, &mut data) && n > 0 {
                unsafe { write(p.cast::<u8>(), &data) };
            }
        }
    }
}

/// The NUL-terminated copies of the strings glGetString and gluErrorString return, made once
/// each and kept for the life of the program (as the specification requires of the pointers).
pub(crate) fn c_string(s: &'static str) -> *const GLubyte {
    static STRINGS: Mutex<Option<HashMap<&'static str, &'static std::ffi::CStr>>> =
        Mutex::new(None);
    let mut map = STRINGS.lock().unwrap_or_else(|e| e.into_inner());
    let c = map
        .get_or_insert_with(HashMap::new)
        .entry(s)
        .or_insert_with(|| {
            let owned = CString::new(s.replace('\0', "")).unwrap_or_default();
            Box::leak(owned.into_boxed_c_str())
        });
    c.as_ptr().cast()
}

/// A GL boolean.
fn boolean(b: bool) -> GLboolean {
    GLboolean::from(b)
}

/// What glFlush and glFinish do besides: an OSMesa context copies its picture to the user's
/// buffer; a single-buffered GLX context (or one drawing to the front) shows it in its window.
fn presented() {
    crate::osmesa::copy_out();
    crate::glx::flushed();
}

c_api! {
    GL;
    fn glBegin(mode: GLenum) { on(|c| c.begin(mode)) }
    fn glEnd() { on(|c| c.end()) }
    fn glEdgeFlag(flag: GLboolean) { on(|c| c.edge_flag(flag != 0)) }
    fn glEdgeFlagv(flag: *const GLboolean) { on_array::<1, _>(flag, |c, [f]| c.edge_flag(f != 0)) }
    fn glPolygonStipple(mask: *const GLubyte) { on_array::<128, _>(mask, |c, m| c.polygon_stipple(m)) }
    fn glClear(mask: GLbitfield) { on(|c| c.clear(mask)) }
    fn glClearColor(red: GLclampf, green: GLclampf, blue: GLclampf, alpha: GLclampf) {
        on(|c| c.clear_color(red, green, blue, alpha))
    }
    fn glClearDepth(depth: GLclampd) { on(|c| c.clear_depth(depth)) }
    fn glClearStencil(s: GLint) { on(|c| c.clear_stencil(s)) }
    fn glClearAccum(red: GLfloat, green: GLfloat, blue: GLfloat, alpha: GLfloat) {
        on(|c| c.clear_accum(red, green, blue, alpha))
    }
    fn glAccum(op: GLenum, value: GLfloat) { on(|c| c.accum(op, value)) }
    fn glMatrixMode(mode: GLenum) { on(|c| c.matrix_mode(mode)) }
    fn glLoadIdentity() { on(|c| c.load_identity()) }
    fn glLoadMatrixf(m: *const GLfloat) { with_matrix(unsafe { matrix(m) }, |c, m| c.load_matrix(m)) }
    fn glLoadMatrixd(m: *const GLdouble) { with_matrix(unsafe { matrix(m) }, |c, m| c.load_matrix(m)) }
    fn glMultMatrixf(m: *const GLfloat) { with_matrix(unsafe { matrix(m) }, |c, m| c.mult_matrix(m)) }
    fn glMultMatrixd(m: *const GLdouble) { with_matrix(unsafe { matrix(m) }, |c, m| c.mult_matrix(m)) }
    fn glRotatef(angle: GLfloat, x: GLfloat, y: GLfloat, z: GLfloat) {
        on(|c| c.rotate(angle.into(), x.into(), y.into(), z.into()))
    }
    fn glRotated(angle: GLdouble, x: GLdouble, y: GLdouble, z: GLdouble) { on(|c| c.rotate(angle, x, y, z)) }
    fn glTranslatef(x: GLfloat, y: GLfloat, z: GLfloat) { on(|c| c.translate(x.into(), y.into(), z.into())) }
    fn glTranslated(x: GLdouble, y: GLdouble, z: GLdouble) { on(|c| c.translate(x, y, z)) }
    fn glScalef(x: GLfloat, y: GLfloat, z: GLfloat) { on(|c| c.scale(x.into(), y.into(), z.into())) }
    fn glScaled(x: GLdouble, y: GLdouble, z: GLdouble) { on(|c| c.scale(x, y, z)) }
    fn glPushMatrix() { on(|c| c.push_matrix()) }
    fn glPopMatrix() { on(|c| c.pop_matrix()) }
    fn glOrtho(left: GLdouble, right: GLdouble, bottom: GLdouble, top: GLdouble, near_val: GLdouble, far_val: GLdouble) {
        on(|c| c.ortho(left, right, bottom, top, near_val, far_val))
    }
    fn glFrustum(left: GLdouble, right: GLdouble, bottom: GLdouble, top: GLdouble, near_val: GLdouble, far_val: GLdouble) {
        on(|c| c.frustum(left, right, bottom, top, near_val, far_val))
    }
    fn glViewport(x: GLint, y: GLint, width: GLsizei, height: GLsizei) { on(|c| c.viewport(x, y, width, height)) }
    fn glDepthRange(near_val: GLclampd, far_val: GLclampd) { on(|c| c.depth_range(near_val, far_val)) }
    fn glDepthFunc(func: GLenum) { on(|c| c.depth_func(func)) }
    fn glDepthMask(flag: GLboolean) { on(|c| c.depth_mask(flag != 0)) }
    fn glShadeModel(mode: GLenum) { on(|c| c.shade_model(mode)) }
    fn glPolygonMode(face: GLenum, mode: GLenum) { on(|c| c.polygon_mode(face, mode)) }
    fn glFrontFace(mode: GLenum) { on(|c| c.front_face(mode)) }
    fn glCullFace(mode: GLenum) { on(|c| c.cull_face(mode)) }
    fn glEnable(cap: GLenum) { on(|c| c.enable(cap)) }
    fn glDisable(cap: GLenum) { on(|c| c.disable(cap)) }
    fn glIsEnabled(cap: GLenum) -> GLboolean { with_gl(0, |c| boolean(c.is_enabled(cap))) }
    fn glLightf(light: GLenum, pname: GLenum, param: GLfloat) { on(|c| c.light(light, pname, [param; 4])) }
    fn glLighti(light: GLenum, pname: GLenum, param: GLint) { on(|c| c.light(light, pname, [param as f32; 4])) }
    fn glLightfv(light: GLenum, pname: GLenum, params: *const GLfloat) {
        with_params(unsafe { params_f(pname, params) }, |c, p| c.light(light, pname, p))
    }
    fn glLightiv(light: GLenum, pname: GLenum, params: *const GLint) {
        with_params(unsafe { params_i(pname, params) }, |c, p| c.light(light, pname, p))
    }
    fn glLightModelf(pname: GLenum, param: GLfloat) { on(|c| c.light_model(pname, [param; 4])) }
    fn glLightModeli(pname: GLenum, param: GLint) { on(|c| c.light_model(pname, [param as f32; 4])) }
    fn glLightModelfv(pname: GLenum, params: *const GLfloat) {
        with_params(unsafe { params_f(pname, params) }, |c, p| c.light_model(pname, p))
    }
    fn glLightModeliv(pname: GLenum, params: *const GLint) {
        with_params(unsafe { params_i(pname, params) }, |c, p| c.light_model(pname, p))
    }
    fn glMaterialf(face: GLenum, pname: GLenum, param: GLfloat) { on(|c| c.material(face, pname, [param; 4])) }
    fn glMateriali(face: GLenum, pname: GLenum, param: GLint) { on(|c| c.material(face, pname, [param as f32; 4])) }
    fn glMaterialfv(face: GLenum, pname: GLenum, params: *const GLfloat) {
        with_params(unsafe { params_f(pname, params) }, |c, p| c.material(face, pname, p))
    }
    fn glMaterialiv(face: GLenum, pname: GLenum, params: *const GLint) {
        with_params(unsafe { params_i(pname, params) }, |c, p| c.material(face, pname, p))
    }
    fn glColorMaterial(face: GLenum, mode: GLenum) { on(|c| c.color_material(face, mode)) }
    fn glLineWidth(width: GLfloat) { on(|c| c.line_width(width)) }
    fn glPointSize(size: GLfloat) { on(|c| c.point_size(size)) }
    fn glLineStipple(factor: GLint, pattern: GLushort) { on(|c| c.line_stipple(factor, pattern)) }
    fn glScissor(x: GLint, y: GLint, width: GLsizei, height: GLsizei) { on(|c| c.scissor(x, y, width, height)) }
    fn glAlphaFunc(func: GLenum, reference: GLclampf) { on(|c| c.alpha_func(func, reference)) }
    fn glBlendFunc(sfactor: GLenum, dfactor: GLenum) { on(|c| c.blend_func(sfactor, dfactor)) }
    fn glBitmap(width: GLsizei, height: GLsizei, xorig: GLfloat, yorig: GLfloat, xmove: GLfloat, ymove: GLfloat, bitmap: *const GLubyte) {
        on(|c| {
            let n = c.bitmap_bytes(width, height).unwrap_or(0);
            if let Some(bits) = unsafe { unpack_source(c, bitmap.cast(), n, false) } {
                c.bitmap(width, height, xorig, yorig, xmove, ymove, bits)
            }
        })
    }
    fn glDrawPixels(width: GLsizei, height: GLsizei, format: GLenum, kind: GLenum, pixels: *const GLvoid) {
        on(|c| {
            let n = c.image_bytes(width, height, format, kind, false).unwrap_or(0);
            if let Some(data) = unsafe { unpack_source(c, pixels, n, false) } {
                c.draw_pixels(width, height, format, kind, data)
            }
        })
    }
    fn glReadPixels(x: GLint, y: GLint, width: GLsizei, height: GLsizei, format: GLenum, kind: GLenum, pixels: *mut GLvoid) {
        on(|c| {
            let n = c.image_bytes(width, height, format, kind, true).unwrap_or(0);
            unsafe {
                pack_target(c, pixels, n, |c, out| c.read_pixels_into(x, y, width, height, format, kind, out))
            }
        })
    }
    fn glCopyPixels(x: GLint, y: GLint, width: GLsizei, height: GLsizei, kind: GLenum) {
        on(|c| c.copy_pixels(x, y, width, height, kind))
    }
    fn glPixelZoom(xfactor: GLfloat, yfactor: GLfloat) { on(|c| c.pixel_zoom(xfactor, yfactor)) }
    fn glPixelStorei(pname: GLenum, param: GLint) { on(|c| c.pixel_store(pname, param)) }
    fn glPixelStoref(pname: GLenum, param: GLfloat) { on(|c| c.pixel_store(pname, param.round() as GLint)) }
    fn glFogf(pname: GLenum, param: GLfloat) { on(|c| c.fog(pname, [param; 4])) }
    fn glFogi(pname: GLenum, param: GLint) { on(|c| c.fog(pname, [param as f32; 4])) }
    fn glFogfv(pname: GLenum, params: *const GLfloat) {
        with_params(unsafe { params_f(pname, params) }, |c, p| c.fog(pname, p))
    }
    fn glFogiv(pname: GLenum, params: *const GLint) {
        with_params(unsafe { params_i(pname, params) }, |c, p| c.fog(pname, p))
    }
    fn glClipPlane(plane: GLenum, equation: *const GLdouble) {
        on_array::<4, _>(equation, |c, e| c.clip_plane(plane, e))
    }
    fn glGetClipPlane(plane: GLenum, equation: *mut GLdouble) {
        on(|c| {
            if equation.is_null() {
                return c.set_error(gl::INVALID_VALUE);
            }
            if let Some(e) = c.get_clip_plane(plane) {
                unsafe { write(equation, &e) };
            }
        })
    }
    fn glPolygonOffset(factor: GLfloat, units: GLfloat) { on(|c| c.polygon_offset(factor, units)) }
    fn glStencilFunc(func: GLenum, reference: GLint, mask: GLuint) { on(|c| c.stencil_func(func, reference, mask)) }
    fn glStencilOp(fail: GLenum, zfail: GLenum, zpass: GLenum) { on(|c| c.stencil_op(fail, zfail, zpass)) }
    fn glStencilMask(mask: GLuint) { on(|c| c.stencil_mask(mask)) }
    fn glDrawBuffer(mode: GLenum) { on(|c| c.draw_buffer(mode)) }
    fn glReadBuffer(mode: GLenum) { on(|c| c.read_buffer(mode)) }
    fn glHint(target: GLenum, mode: GLenum) { on(|c| c.hint(target, mode)) }
    fn glNewList(list: GLuint, mode: GLenum) { on(|c| c.new_list(list, mode)) }
    fn glEndList() { on(|c| c.end_list()) }
    fn glGenLists(range: GLsizei) -> GLuint { with_gl(0, |c| c.gen_lists(range)) }
    fn glDeleteLists(list: GLuint, range: GLsizei) { on(|c| c.delete_lists(list, range)) }
    fn glIsList(list: GLuint) -> GLboolean { with_gl(0, |c| boolean(c.is_list(list))) }
    fn glListBase(base: GLuint) { on(|c| c.list_base(base)) }
    fn glCallList(list: GLuint) { on(|c| c.call_list(list)) }
    fn glCallLists(n: GLsizei, kind: GLenum, lists: *const GLvoid) {
        on(|c| match unsafe { list_names(n, kind, lists) } {
            Ok(names) => c.call_lists(names),
            Err(e) => c.set_error(e),
        })
    }
    fn glFlush() { on(|c| c.flush()); presented() }
    fn glFinish() { on(|c| c.finish()); presented() }
    fn glGetError() -> GLenum { with_gl(gl::NO_ERROR, |c| c.get_error()) }
    fn glGetString(name: GLenum) -> *const GLubyte {
        with_gl(std::ptr::null(), |c| c.get_string(name).map_or(std::ptr::null(), c_string))
    }
    fn glGetBooleanv(pname: GLenum, params: *mut GLboolean) {
        get(params, |c| c.get_booleanv(pname).into_iter().map(boolean).collect())
    }
    fn glGetIntegerv(pname: GLenum, params: *mut GLint) { get(params, |c| c.get_integerv(pname)) }
    fn glGetFloatv(pname: GLenum, params: *mut GLfloat) { get(params, |c| c.get_floatv(pname)) }
    fn glGetDoublev(pname: GLenum, params: *mut GLdouble) { get(params, |c| c.get_doublev(pname)) }
    fn glVertexPointer(size: GLint, kind: GLenum, stride: GLsizei, pointer: *const GLvoid) {
        on(|c| c.array_pointer(Array::Vertex, size, kind, stride, unsafe { ArraySource::raw(pointer.cast()) }))
    }
    fn glColorPointer(size: GLint, kind: GLenum, stride: GLsizei, pointer: *const GLvoid) {
        on(|c| c.array_pointer(Array::Color, size, kind, stride, unsafe { ArraySource::raw(pointer.cast()) }))
    }
    fn glNormalPointer(kind: GLenum, stride: GLsizei, pointer: *const GLvoid) {
        on(|c| c.array_pointer(Array::Normal, 3, kind, stride, unsafe { ArraySource::raw(pointer.cast()) }))
    }
    fn glEdgeFlagPointer(stride: GLsizei, pointer: *const GLvoid) {
        on(|c| c.array_pointer(Array::EdgeFlag, 1, gl::UNSIGNED_BYTE, stride, unsafe { ArraySource::raw(pointer.cast()) }))
    }
    fn glTexCoordPointer(size: GLint, kind: GLenum, stride: GLsizei, pointer: *const GLvoid) {
        on(|c| c.array_pointer(Array::TexCoord, size, kind, stride, unsafe { ArraySource::raw(pointer.cast()) }))
    }
    fn glInterleavedArrays(format: GLenum, stride: GLsizei, pointer: *const GLvoid) {
        on(|c| c.interleaved_arrays(format, stride, unsafe { ArraySource::raw(pointer.cast()) }))
    }
    fn glGetPointerv(pname: GLenum, params: *mut *mut GLvoid) {
        on(|c| {
            if params.is_null() {
                return c.set_error(gl::INVALID_VALUE);
            }
            if let Some(p) = c.get_pointer(pname) {
                unsafe { write(params, &[p.cast_mut().cast()]) };
            }
        })
    }
    fn glEnableClientState(array: GLenum) { on(|c| c.enable_client_state(array)) }
    fn glDisableClientState(array: GLenum) { on(|c| c.disable_client_state(array)) }
    fn glArrayElement(i: GLint) { on(|c| c.array_element(i)) }
    fn glDrawArrays(mode: GLenum, first: GLint, count: GLsizei) { on(|c| c.draw_arrays(mode, first, count)) }
    fn glDrawElements(mode: GLenum, count: GLsizei, kind: GLenum, indices: *const GLvoid) {
        on(|c| unsafe { draw_elements(c, mode, None, count, kind, indices) })
    }
    fn glDrawRangeElements(mode: GLenum, start: GLuint, end: GLuint, count: GLsizei, kind: GLenum, indices: *const GLvoid) {
        on(|c| unsafe { draw_elements(c, mode, Some((start, end)), count, kind, indices) })
    }
    fn glPushAttrib(mask: GLbitfield) { on(|c| c.push_attrib(mask)) }
    fn glPopAttrib() { on(|c| c.pop_attrib()) }
    fn glPushClientAttrib(mask: GLbitfield) { on(|c| c.push_client_attrib(mask)) }
    fn glPopClientAttrib() { on(|c| c.pop_client_attrib()) }
    fn glColorMask(red: GLboolean, green: GLboolean, blue: GLboolean, alpha: GLboolean) {
        on(|c| c.color_mask(red != 0, green != 0, blue != 0, alpha != 0))
    }
    fn glIndexMask(mask: GLuint) { on(|c| c.index_mask(mask)) }
    fn glLogicOp(opcode: GLenum) { on(|c| c.logic_op(opcode)) }
    fn glBlendColor(red: GLclampf, green: GLclampf, blue: GLclampf, alpha: GLclampf) {
        on(|c| c.blend_color(red, green, blue, alpha))
    }
    fn glBlendEquation(mode: GLenum) { on(|c| c.blend_equation(mode)) }
    fn glLoadTransposeMatrixf(m: *const GLfloat) { with_matrix(unsafe { matrix(m) }, |c, m| c.load_transpose_matrix(m)) }
    fn glLoadTransposeMatrixd(m: *const GLdouble) { with_matrix(unsafe { matrix(m) }, |c, m| c.load_transpose_matrix(m)) }
    fn glMultTransposeMatrixf(m: *const GLfloat) { with_matrix(unsafe { matrix(m) }, |c, m| c.mult_transpose_matrix(m)) }
    fn glMultTransposeMatrixd(m: *const GLdouble) { with_matrix(unsafe { matrix(m) }, |c, m| c.mult_transpose_matrix(m)) }
    fn glGetMaterialfv(face: GLenum, pname: GLenum, params: *mut GLfloat) {
        get_into(params, |c| c.get_material(face, pname), |v| v)
    }
    fn glGetMaterialiv(face: GLenum, pname: GLenum, params: *mut GLint) {
        get_into(params, |c| c.get_material(face, pname), |v| float_to_int(pname, v))
    }
    fn glGetLightfv(light: GLenum, pname: GLenum, params: *mut GLfloat) {
        get_into(params, |c| c.get_light(light, pname), |v| v)
    }
    fn glGetLightiv(light: GLenum, pname: GLenum, params: *mut GLint) {
        get_into(params, |c| c.get_light(light, pname), |v| float_to_int(pname, v))
    }
    fn glGetPolygonStipple(mask: *mut GLubyte) {
        on(|c| {
            if mask.is_null() {
                return c.set_error(gl::INVALID_VALUE);
            }
            if let Some(m) = c.get_polygon_stipple() {
                unsafe { write(mask, &m) };
            }
        })
    }
}

/// glDrawElements and glDrawRangeElements (with `range`): the indices read as their type,
/// the arrays gathered as far as the largest index.
///
/// # Safety
/// A non-null `indices` must point to `count` indices of type `kind`.
unsafe fn draw_elements(
    c: &mut Context,
    mode: GLenum,
    range: Option<(GLuint, GLuint)>,
    count: GLsizei,
    kind: GLenum,
    indices: *const GLvoid,
) {
    let Ok(n) = usize::try_from(count) else {
        return c.set_error(gl::INVALID_VALUE);
    };
    let size = match kind {
        gl::UNSIGNED_BYTE => 1,
        gl::UNSIGNED_SHORT => 2,
        gl::UNSIGNED_INT => 4,
        _ => return c.set_error(gl::INVALID_ENUM),
    };
    let Some(len) = n.checked_mul(size) else {
        return c.set_error(gl::INVALID_VALUE);
    };
    // With a buffer bound to GL_ELEMENT_ARRAY_BUFFER the pointer is an offset into it.
    let raw = match c.element_buffer_bytes(indices as usize, len) {
        Some(Some(b)) => b,
        Some(None) => return, // mapped, or out of the buffer: the error is set
        None if n > 0 && indices.is_null() => return c.set_error(gl::INVALID_VALUE),
        None => unsafe { bytes(indices, len) },
    };
    let index: Vec<u32> = raw
        .chunks_exact(size)
        .map(|b| match size {
            1 => u32::from(b[0]),
            2 => u32::from(u16::from_ne_bytes([b[0], b[1]])),
            _ => u32::from_ne_bytes([b[0], b[1], b[2], b[3]]),
        })
        .collect();
    match range {
        None => c.draw_elements(mode, &index),
        Some((start, last)) => c.draw_range_elements(mode, start, last, &index),
    }
}

/// glGetMaterialiv and glGetLightiv: colours map [-1, 1] to the integer range (§6.1.2), the
/// rest round to the nearest integer.
fn float_to_int(pname: GLenum, v: f32) -> GLint {
    if is_color(pname) {
        let x = f64::from(v.clamp(-1.0, 1.0)) * f64::from(i32::MAX);
        x.round() as GLint
    } else {
        f64::from(v)
            .round()
            .clamp(f64::from(i32::MIN), f64::from(i32::MAX)) as GLint
    }
}

/// glGet{Material,Light}{f,i}v: the query's values converted and written to `params`
/// (GL_INVALID_VALUE for null; nothing written when the query fails).
fn get_into<T: Copy>(
    params: *mut T,
    query: impl FnOnce(&mut Context) -> Option<Vec<f32>>,
    convert: impl Fn(f32) -> T,
) {
    on(|c| {
        if params.is_null() {
            return c.set_error(gl::INVALID_VALUE);
        }
        if let Some(v) = query(c) {
            let out: Vec<T> = v.into_iter().map(convert).collect();
            unsafe { write(params, &out) };
        }
    })
}

/// Calls `f` with a matrix, or sets GL_INVALID_VALUE for a null pointer.
fn with_matrix(m: Option<[f64; 16]>, f: impl FnOnce(&mut Context, [f64; 16])) {
    on(|c| match m {
        Some(m) => f(c, m),
        None => c.set_error(gl::INVALID_VALUE),
    })
}

/// glGet*v: the query's values written to `params` (GL_INVALID_VALUE for null).
fn get<T: Copy>(params: *mut T, f: impl FnOnce(&mut Context) -> Vec<T>) {
    on(|c| {
        if params.is_null() {
            return c.set_error(gl::INVALID_VALUE);
        }
        let values = f(c);
        unsafe { write(params, &values) };
    })
}

/// glCallLists' names of `kind` at `lists`.
///
/// # Safety
/// A non-null `lists` must hold `n` names of `kind`.
unsafe fn list_names(n: GLsizei, kind: GLenum, lists: *const GLvoid) -> Result<Vec<u32>, GLenum> {
    let n = usize::try_from(n).map_err(|_| gl::INVALID_VALUE)?;
    let size = match kind {
        gl::BYTE | gl::UNSIGNED_BYTE => 1,
        gl::SHORT | gl::UNSIGNED_SHORT | gl::BYTES_2 => 2,
        gl::BYTES_3 => 3,
        gl::INT | gl::UNSIGNED_INT | gl::FLOAT | gl::BYTES_4 => 4,
        _ => return Err(gl::INVALID_ENUM),
    };
    if n == 0 {
        return Ok(Vec::new());
    }
    if lists.is_null() {
        return Err(gl::INVALID_VALUE);
    }
    let raw = unsafe { bytes(lists, n * size) };
    Ok(raw
        .chunks_exact(size)
        .map(|b| match kind {
            gl::BYTE => b[0] as i8 as u32,
            gl::UNSIGNED_BYTE => u32::from(b[0]),
            gl::SHORT => i16::from_ne_bytes([b[0], b[1]]) as u32,
            gl::UNSIGNED_SHORT => u32::from(u16::from_ne_bytes([b[0], b[1]])),
            gl::INT => i32::from_ne_bytes([b[0], b[1], b[2], b[3]]) as u32,
            gl::UNSIGNED_INT => u32::from_ne_bytes([b[0], b[1], b[2], b[3]]),
            gl::FLOAT => f32::from_ne_bytes([b[0], b[1], b[2], b[3]]) as u32,
            // GL_2_BYTES, GL_3_BYTES, GL_4_BYTES: big-endian unsigned bytes.
            _ => b.iter().fold(0u32, |a, &x| (a << 8) | u32::from(x)),
        })
        .collect())
}
