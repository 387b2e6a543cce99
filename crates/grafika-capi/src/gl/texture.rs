//! The texturing entry points (gl.h, OpenGL 1.1–1.3 and the ARB_multitexture aliases that
//! Debian's libGL also exports): texture objects, images, parameters, the texture environment,
//! coordinate generation, texture units and the typed forms of glTexCoord and glMultiTexCoord.

use super::{bytes, on, on_array, pack_target, unpack_source, with_params};
use crate::types::*;
use crate::{c_api, write};
use grafika::gl::consts as gl;
use grafika::gl::{Context, TexImage, TexSubImage};

/// How many values glTexParameter*v, glTexEnv*v and glTexGen*v read for `pname`.
fn count(pname: GLenum) -> usize {
    match pname {
        gl::TEXTURE_BORDER_COLOR | gl::TEXTURE_ENV_COLOR | gl::OBJECT_PLANE | gl::EYE_PLANE => 4,
        _ => 1,
    }
}

/// `count(pname)` values at `p` widened to four (`None` for a null pointer).
///
/// # Safety
/// A non-null `p` must point to as many values as `pname` has.
unsafe fn values<T: Copy>(pname: GLenum, p: *const T, zero: T) -> Option<[T; 4]> {
    if p.is_null() {
        return None;
    }
    let mut out = [zero; 4];
    for (i, o) in out.iter_mut().enumerate().take(count(pname)) {
        *o = unsafe { p.add(i).read_unaligned() };
    }
    Some(out)
}

/// Integer parameters: colours (border, environment) normalized, the rest as they are.
fn int_params(pname: GLenum, v: [GLint; 4]) -> [f32; 4] {
    let colour = matches!(pname, gl::TEXTURE_BORDER_COLOR | gl::TEXTURE_ENV_COLOR);
    v.map(|x| {
        if colour {
            ((2.0 * f64::from(x) + 1.0) / f64::from(u32::MAX)) as f32
        } else {
            x as f32
        }
    })
}

/// The client image glTexImage reads (`None` for a null pointer, which allocates the level).
///
/// # Safety
/// A non-null `pixels` must point to the image the unpack settings describe.
unsafe fn image(
    c: &mut Context,
    size: [i32; 3],
    format: GLenum,
    kind: GLenum,
    pixels: *const GLvoid,
) -> Result<Option<Vec<u8>>, ()> {
    let n = c.texture_image_bytes(size, format, kind).unwrap_or(0);
    if let Some(from_buffer) = c.unpack_buffer_bytes(pixels as usize, n) {
        return from_buffer.map(Some).ok_or(());
    }
    if pixels.is_null() {
        return Ok(None);
    }
    Ok(Some(unsafe { bytes(pixels, n) }))
}

/// Writes a query's values (nothing for a null pointer or an empty answer).
///
/// # Safety
/// A non-null `p` must have room for the values.
unsafe fn answer<T: Copy>(p: *mut T, values: &[T]) {
    unsafe { write(p, values) }
}

#[allow(clippy::too_many_arguments)]
fn tex_image(
    c: &mut Context,
    dims: usize,
    target: GLenum,
    level: GLint,
    internal_format: GLint,
    size: [i32; 3],
    border: GLint,
    format: GLenum,
    kind: GLenum,
    pixels: *const GLvoid,
) {
    let Ok(data) = (unsafe { image(c, size, format, kind, pixels) }) else {
        return;
    };
    let a = TexImage {
        target,
        level,
        internal_format,
        size,
        border,
        format,
        kind,
        data,
    };
    match dims {
        1 => c.tex_image_1d_call(a),
        2 => c.tex_image_2d_call(a),
        _ => c.tex_image_3d_call(a),
    }
}

#[allow(clippy::too_many_arguments)]
fn tex_sub_image(
    c: &mut Context,
    dims: usize,
    target: GLenum,
    level: GLint,
    offset: [i32; 3],
    size: [i32; 3],
    format: GLenum,
    kind: GLenum,
    pixels: *const GLvoid,
) {
    // A null pointer is checked as the call and writes nothing (as Mesa does).
    let n = c.texture_image_bytes(size, format, kind).unwrap_or(0);
    let Some(data) = (unsafe { unpack_source(c, pixels, n, true) }) else {
        return;
    };
    let a = TexSubImage {
        target,
        level,
        offset,
        size,
        format,
        kind,
        data,
    };
    match dims {
        1 => c.tex_sub_image_1d_call(a),
        2 => c.tex_sub_image_2d_call(a),
        _ => c.tex_sub_image_3d_call(a),
    }
}

/// Reads `n` names (nothing for a null pointer or n ≤ 0).
///
/// # Safety
/// A non-null `p` must point to `n` names.
unsafe fn names(n: GLsizei, p: *const GLuint) -> Vec<u32> {
    if p.is_null() || n <= 0 {
        return Vec::new();
    }
    (0..n as usize)
        .map(|i| unsafe { p.add(i).read_unaligned() })
        .collect()
}

c_api! {
    GL_TEXTURE;
    fn glGenTextures(n: GLsizei, textures: *mut GLuint) {
        on(|c| {
            if textures.is_null() && n > 0 {
                return c.set_error(gl::INVALID_VALUE);
            }
            let v = c.gen_textures(n);
            unsafe { write(textures, &v) };
        })
    }
    fn glDeleteTextures(n: GLsizei, textures: *const GLuint) {
        on(|c| {
            if n < 0 {
                return c.set_error(gl::INVALID_VALUE);
            }
            c.delete_textures(&unsafe { names(n, textures) })
        })
    }
    fn glIsTexture(texture: GLuint) -> GLboolean { crate::current::with_gl(0, |c| GLboolean::from(c.is_texture(texture))) }
    fn glAreTexturesResident(n: GLsizei, textures: *const GLuint, residences: *mut GLboolean) -> GLboolean {
        crate::current::with_gl(0, |c| {
            if n < 0 {
                c.set_error(gl::INVALID_VALUE);
                return 0;
            }
            let all = c.are_textures_resident(&unsafe { names(n, textures) });
            if !all && !residences.is_null() {
                unsafe { write(residences, &vec![0; n as usize]) };
            }
            GLboolean::from(all)
        })
    }
    fn glPrioritizeTextures(n: GLsizei, textures: *const GLuint, priorities: *const GLclampf) {
        on(|c| {
            if n < 0 {
                return c.set_error(gl::INVALID_VALUE);
            }
            let t = unsafe { names(n, textures) };
            let p = if priorities.is_null() { Vec::new() } else { vec![0; t.len()] };
            c.prioritize_textures(t, p)
        })
    }
    fn glBindTexture(target: GLenum, texture: GLuint) { on(|c| c.bind_texture(target, texture)) }
    fn glTexImage1D(target: GLenum, level: GLint, internalformat: GLint, width: GLsizei, border: GLint, format: GLenum, kind: GLenum, pixels: *const GLvoid) {
        on(|c| tex_image(c, 1, target, level, internalformat, [width, 1, 1], border, format, kind, pixels))
    }
    fn glTexImage2D(target: GLenum, level: GLint, internalformat: GLint, width: GLsizei, height: GLsizei, border: GLint, format: GLenum, kind: GLenum, pixels: *const GLvoid) {
        on(|c| tex_image(c, 2, target, level, internalformat, [width, height, 1], border, format, kind, pixels))
    }
    fn glTexImage3D(target: GLenum, level: GLint, internalformat: GLint, width: GLsizei, height: GLsizei, depth: GLsizei, border: GLint, format: GLenum, kind: GLenum, pixels: *const GLvoid) {
        on(|c| tex_image(c, 3, target, level, internalformat, [width, height, depth], border, format, kind, pixels))
    }
    fn glTexSubImage1D(target: GLenum, level: GLint, xoffset: GLint, width: GLsizei, format: GLenum, kind: GLenum, pixels: *const GLvoid) {
        on(|c| tex_sub_image(c, 1, target, level, [xoffset, 0, 0], [width, 1, 1], format, kind, pixels))
    }
    fn glTexSubImage2D(target: GLenum, level: GLint, xoffset: GLint, yoffset: GLint, width: GLsizei, height: GLsizei, format: GLenum, kind: GLenum, pixels: *const GLvoid) {
        on(|c| tex_sub_image(c, 2, target, level, [xoffset, yoffset, 0], [width, height, 1], format, kind, pixels))
    }
    fn glTexSubImage3D(target: GLenum, level: GLint, xoffset: GLint, yoffset: GLint, zoffset: GLint, width: GLsizei, height: GLsizei, depth: GLsizei, format: GLenum, kind: GLenum, pixels: *const GLvoid) {
        on(|c| tex_sub_image(c, 3, target, level, [xoffset, yoffset, zoffset], [width, height, depth], format, kind, pixels))
    }
    fn glCopyTexImage1D(target: GLenum, level: GLint, internalformat: GLenum, x: GLint, y: GLint, width: GLsizei, border: GLint) {
        on(|c| c.copy_tex_image_1d(target, level, internalformat as i32, x, y, width, border))
    }
    fn glCopyTexImage2D(target: GLenum, level: GLint, internalformat: GLenum, x: GLint, y: GLint, width: GLsizei, height: GLsizei, border: GLint) {
        on(|c| c.copy_tex_image_2d(target, level, internalformat as i32, x, y, width, height, border))
    }
    fn glCopyTexSubImage1D(target: GLenum, level: GLint, xoffset: GLint, x: GLint, y: GLint, width: GLsizei) {
        on(|c| c.copy_tex_sub_image_1d(target, level, xoffset, x, y, width))
    }
    fn glCopyTexSubImage2D(target: GLenum, level: GLint, xoffset: GLint, yoffset: GLint, x: GLint, y: GLint, width: GLsizei, height: GLsizei) {
        on(|c| c.copy_tex_sub_image_2d(target, level, xoffset, yoffset, x, y, width, height))
    }
    fn glCopyTexSubImage3D(target: GLenum, level: GLint, xoffset: GLint, yoffset: GLint, zoffset: GLint, x: GLint, y: GLint, width: GLsizei, height: GLsizei) {
        on(|c| c.copy_tex_sub_image_3d(target, level, xoffset, yoffset, zoffset, x, y, width, height))
    }
    fn glTexParameteri(target: GLenum, pname: GLenum, param: GLint) { on(|c| c.tex_parameter(target, pname, [param as f32, 0.0, 0.0, 0.0])) }
    fn glTexParameterf(target: GLenum, pname: GLenum, param: GLfloat) { on(|c| c.tex_parameter(target, pname, [param, 0.0, 0.0, 0.0])) }
    fn glTexParameteriv(target: GLenum, pname: GLenum, params: *const GLint) {
        with_params(unsafe { values(pname, params, 0) }.map(|v| int_params(pname, v)), |c, p| c.tex_parameter(target, pname, p))
    }
    fn glTexParameterfv(target: GLenum, pname: GLenum, params: *const GLfloat) {
        with_params(unsafe { values(pname, params, 0.0) }, |c, p| c.tex_parameter(target, pname, p))
    }
    fn glTexEnvi(target: GLenum, pname: GLenum, param: GLint) { on(|c| c.tex_env(target, pname, [param as f32, 0.0, 0.0, 0.0])) }
    fn glTexEnvf(target: GLenum, pname: GLenum, param: GLfloat) { on(|c| c.tex_env(target, pname, [param, 0.0, 0.0, 0.0])) }
    fn glTexEnviv(target: GLenum, pname: GLenum, params: *const GLint) {
        with_params(unsafe { values(pname, params, 0) }.map(|v| int_params(pname, v)), |c, p| c.tex_env(target, pname, p))
    }
    fn glTexEnvfv(target: GLenum, pname: GLenum, params: *const GLfloat) {
        with_params(unsafe { values(pname, params, 0.0) }, |c, p| c.tex_env(target, pname, p))
    }
    fn glTexGeni(coord: GLenum, pname: GLenum, param: GLint) { on(|c| c.tex_gen(coord, pname, [f64::from(param), 0.0, 0.0, 0.0])) }
    fn glTexGenf(coord: GLenum, pname: GLenum, param: GLfloat) { on(|c| c.tex_gen(coord, pname, [f64::from(param), 0.0, 0.0, 0.0])) }
    fn glTexGend(coord: GLenum, pname: GLenum, param: GLdouble) { on(|c| c.tex_gen(coord, pname, [param, 0.0, 0.0, 0.0])) }
    fn glTexGeniv(coord: GLenum, pname: GLenum, params: *const GLint) {
        on(|c| match unsafe { values(pname, params, 0) } {
            Some(v) => c.tex_gen(coord, pname, v.map(f64::from)),
            None => c.set_error(gl::INVALID_VALUE),
        })
    }
    fn glTexGenfv(coord: GLenum, pname: GLenum, params: *const GLfloat) {
        on(|c| match unsafe { values(pname, params, 0.0) } {
            Some(v) => c.tex_gen(coord, pname, v.map(f64::from)),
            None => c.set_error(gl::INVALID_VALUE),
        })
    }
    fn glTexGendv(coord: GLenum, pname: GLenum, params: *const GLdouble) {
        on(|c| match unsafe { values(pname, params, 0.0) } {
            Some(v) => c.tex_gen(coord, pname, v),
            None => c.set_error(gl::INVALID_VALUE),
        })
    }
    fn glGetTexParameterfv(target: GLenum, pname: GLenum, params: *mut GLfloat) {
        on(|c| { let v = c.get_tex_parameterfv(target, pname); unsafe { answer(params, &v) } })
    }
    fn glGetTexParameteriv(target: GLenum, pname: GLenum, params: *mut GLint) {
        on(|c| {
            let colour = pname == gl::TEXTURE_BORDER_COLOR;
            let v: Vec<GLint> = c.get_tex_parameterfv(target, pname).iter().map(|&x| {
                if colour { (f64::from(x) * f64::from(i32::MAX)).round() as GLint } else { x as GLint }
            }).collect();
            unsafe { answer(params, &v) }
        })
    }
    fn glGetTexLevelParameteriv(target: GLenum, level: GLint, pname: GLenum, params: *mut GLint) {
        on(|c| { let v = c.get_tex_level_parameteriv(target, level, pname); unsafe { answer(params, &v) } })
    }
    fn glGetTexLevelParameterfv(target: GLenum, level: GLint, pname: GLenum, params: *mut GLfloat) {
        on(|c| {
            let v: Vec<f32> = c.get_tex_level_parameteriv(target, level, pname).iter().map(|&x| x as f32).collect();
            unsafe { answer(params, &v) }
        })
    }
    fn glGetTexEnvfv(target: GLenum, pname: GLenum, params: *mut GLfloat) {
        on(|c| { let v = c.get_tex_envfv(target, pname); unsafe { answer(params, &v) } })
    }
    fn glGetTexEnviv(target: GLenum, pname: GLenum, params: *mut GLint) {
        on(|c| {
            let colour = pname == gl::TEXTURE_ENV_COLOR;
            let v: Vec<GLint> = c.get_tex_envfv(target, pname).iter().map(|&x| {
                if colour { (f64::from(x) * f64::from(i32::MAX)).round() as GLint } else { x as GLint }
            }).collect();
            unsafe { answer(params, &v) }
        })
    }
    fn glGetTexGendv(coord: GLenum, pname: GLenum, params: *mut GLdouble) {
        on(|c| { let v = c.get_tex_gendv(coord, pname); unsafe { answer(params, &v) } })
    }
    fn glGetTexGenfv(coord: GLenum, pname: GLenum, params: *mut GLfloat) {
        on(|c| { let v: Vec<f32> = c.get_tex_gendv(coord, pname).iter().map(|&x| x as f32).collect(); unsafe { answer(params, &v) } })
    }
    fn glGetTexGeniv(coord: GLenum, pname: GLenum, params: *mut GLint) {
        on(|c| { let v: Vec<GLint> = c.get_tex_gendv(coord, pname).iter().map(|&x| x as GLint).collect(); unsafe { answer(params, &v) } })
    }
    fn glGetTexImage(target: GLenum, level: GLint, format: GLenum, kind: GLenum, pixels: *mut GLvoid) {
        on(|c| {
            let n = c.tex_image_bytes(target, level, format, kind).unwrap_or(0);
            unsafe { pack_target(c, pixels, n, |c, out| c.get_tex_image_into(target, level, format, kind, out)) }
        })
    }
    fn glActiveTexture(texture: GLenum) { on(|c| c.active_texture(texture)) }
    fn glActiveTextureARB(texture: GLenum) { on(|c| c.active_texture(texture)) }
    fn glClientActiveTexture(texture: GLenum) { on(|c| c.client_active_texture(texture)) }
    fn glClientActiveTextureARB(texture: GLenum) { on(|c| c.client_active_texture(texture)) }
    fn glTexCoord1s(s: GLshort) { on(|c| c.tex_coord4(f32::from(s), 0.0, 0.0, 1.0)) }
    fn glMultiTexCoord1s(target: GLenum, s: GLshort) { on(|c| c.multi_tex_coord4(target, f32::from(s), 0.0, 0.0, 1.0)) }
    fn glMultiTexCoord1sARB(target: GLenum, s: GLshort) { on(|c| c.multi_tex_coord4(target, f32::from(s), 0.0, 0.0, 1.0)) }
    fn glTexCoord1i(s: GLint) { on(|c| c.tex_coord4(s as f32, 0.0, 0.0, 1.0)) }
    fn glMultiTexCoord1i(target: GLenum, s: GLint) { on(|c| c.multi_tex_coord4(target, s as f32, 0.0, 0.0, 1.0)) }
    fn glMultiTexCoord1iARB(target: GLenum, s: GLint) { on(|c| c.multi_tex_coord4(target, s as f32, 0.0, 0.0, 1.0)) }
    fn glTexCoord1f(s: GLfloat) { on(|c| c.tex_coord4(s, 0.0, 0.0, 1.0)) }
    fn glMultiTexCoord1f(target: GLenum, s: GLfloat) { on(|c| c.multi_tex_coord4(target, s, 0.0, 0.0, 1.0)) }
    fn glMultiTexCoord1fARB(target: GLenum, s: GLfloat) { on(|c| c.multi_tex_coord4(target, s, 0.0, 0.0, 1.0)) }
    fn glTexCoord1d(s: GLdouble) { on(|c| c.tex_coord4(s as f32, 0.0, 0.0, 1.0)) }
    fn glMultiTexCoord1d(target: GLenum, s: GLdouble) { on(|c| c.multi_tex_coord4(target, s as f32, 0.0, 0.0, 1.0)) }
    fn glMultiTexCoord1dARB(target: GLenum, s: GLdouble) { on(|c| c.multi_tex_coord4(target, s as f32, 0.0, 0.0, 1.0)) }
    fn glTexCoord2s(s: GLshort, t: GLshort) { on(|c| c.tex_coord4(f32::from(s), f32::from(t), 0.0, 1.0)) }
    fn glMultiTexCoord2s(target: GLenum, s: GLshort, t: GLshort) { on(|c| c.multi_tex_coord4(target, f32::from(s), f32::from(t), 0.0, 1.0)) }
    fn glMultiTexCoord2sARB(target: GLenum, s: GLshort, t: GLshort) { on(|c| c.multi_tex_coord4(target, f32::from(s), f32::from(t), 0.0, 1.0)) }
    fn glTexCoord2i(s: GLint, t: GLint) { on(|c| c.tex_coord4(s as f32, t as f32, 0.0, 1.0)) }
    fn glMultiTexCoord2i(target: GLenum, s: GLint, t: GLint) { on(|c| c.multi_tex_coord4(target, s as f32, t as f32, 0.0, 1.0)) }
    fn glMultiTexCoord2iARB(target: GLenum, s: GLint, t: GLint) { on(|c| c.multi_tex_coord4(target, s as f32, t as f32, 0.0, 1.0)) }
    fn glTexCoord2f(s: GLfloat, t: GLfloat) { on(|c| c.tex_coord4(s, t, 0.0, 1.0)) }
    fn glMultiTexCoord2f(target: GLenum, s: GLfloat, t: GLfloat) { on(|c| c.multi_tex_coord4(target, s, t, 0.0, 1.0)) }
    fn glMultiTexCoord2fARB(target: GLenum, s: GLfloat, t: GLfloat) { on(|c| c.multi_tex_coord4(target, s, t, 0.0, 1.0)) }
    fn glTexCoord2d(s: GLdouble, t: GLdouble) { on(|c| c.tex_coord4(s as f32, t as f32, 0.0, 1.0)) }
    fn glMultiTexCoord2d(target: GLenum, s: GLdouble, t: GLdouble) { on(|c| c.multi_tex_coord4(target, s as f32, t as f32, 0.0, 1.0)) }
    fn glMultiTexCoord2dARB(target: GLenum, s: GLdouble, t: GLdouble) { on(|c| c.multi_tex_coord4(target, s as f32, t as f32, 0.0, 1.0)) }
    fn glTexCoord3s(s: GLshort, t: GLshort, r: GLshort) { on(|c| c.tex_coord4(f32::from(s), f32::from(t), f32::from(r), 1.0)) }
    fn glMultiTexCoord3s(target: GLenum, s: GLshort, t: GLshort, r: GLshort) { on(|c| c.multi_tex_coord4(target, f32::from(s), f32::from(t), f32::from(r), 1.0)) }
    fn glMultiTexCoord3sARB(target: GLenum, s: GLshort, t: GLshort, r: GLshort) { on(|c| c.multi_tex_coord4(target, f32::from(s), f32::from(t), f32::from(r), 1.0)) }
    fn glTexCoord3i(s: GLint, t: GLint, r: GLint) { on(|c| c.tex_coord4(s as f32, t as f32, r as f32, 1.0)) }
    fn glMultiTexCoord3i(target: GLenum, s: GLint, t: GLint, r: GLint) { on(|c| c.multi_tex_coord4(target, s as f32, t as f32, r as f32, 1.0)) }
    fn glMultiTexCoord3iARB(target: GLenum, s: GLint, t: GLint, r: GLint) { on(|c| c.multi_tex_coord4(target, s as f32, t as f32, r as f32, 1.0)) }
    fn glTexCoord3f(s: GLfloat, t: GLfloat, r: GLfloat) { on(|c| c.tex_coord4(s, t, r, 1.0)) }
    fn glMultiTexCoord3f(target: GLenum, s: GLfloat, t: GLfloat, r: GLfloat) { on(|c| c.multi_tex_coord4(target, s, t, r, 1.0)) }
    fn glMultiTexCoord3fARB(target: GLenum, s: GLfloat, t: GLfloat, r: GLfloat) { on(|c| c.multi_tex_coord4(target, s, t, r, 1.0)) }
    fn glTexCoord3d(s: GLdouble, t: GLdouble, r: GLdouble) { on(|c| c.tex_coord4(s as f32, t as f32, r as f32, 1.0)) }
    fn glMultiTexCoord3d(target: GLenum, s: GLdouble, t: GLdouble, r: GLdouble) { on(|c| c.multi_tex_coord4(target, s as f32, t as f32, r as f32, 1.0)) }
    fn glMultiTexCoord3dARB(target: GLenum, s: GLdouble, t: GLdouble, r: GLdouble) { on(|c| c.multi_tex_coord4(target, s as f32, t as f32, r as f32, 1.0)) }
    fn glTexCoord4s(s: GLshort, t: GLshort, r: GLshort, q: GLshort) { on(|c| c.tex_coord4(f32::from(s), f32::from(t), f32::from(r), f32::from(q))) }
    fn glMultiTexCoord4s(target: GLenum, s: GLshort, t: GLshort, r: GLshort, q: GLshort) { on(|c| c.multi_tex_coord4(target, f32::from(s), f32::from(t), f32::from(r), f32::from(q))) }
    fn glMultiTexCoord4sARB(target: GLenum, s: GLshort, t: GLshort, r: GLshort, q: GLshort) { on(|c| c.multi_tex_coord4(target, f32::from(s), f32::from(t), f32::from(r), f32::from(q))) }
    fn glTexCoord4i(s: GLint, t: GLint, r: GLint, q: GLint) { on(|c| c.tex_coord4(s as f32, t as f32, r as f32, q as f32)) }
    fn glMultiTexCoord4i(target: GLenum, s: GLint, t: GLint, r: GLint, q: GLint) { on(|c| c.multi_tex_coord4(target, s as f32, t as f32, r as f32, q as f32)) }
    fn glMultiTexCoord4iARB(target: GLenum, s: GLint, t: GLint, r: GLint, q: GLint) { on(|c| c.multi_tex_coord4(target, s as f32, t as f32, r as f32, q as f32)) }
    fn glTexCoord4f(s: GLfloat, t: GLfloat, r: GLfloat, q: GLfloat) { on(|c| c.tex_coord4(s, t, r, q)) }
    fn glMultiTexCoord4f(target: GLenum, s: GLfloat, t: GLfloat, r: GLfloat, q: GLfloat) { on(|c| c.multi_tex_coord4(target, s, t, r, q)) }
    fn glMultiTexCoord4fARB(target: GLenum, s: GLfloat, t: GLfloat, r: GLfloat, q: GLfloat) { on(|c| c.multi_tex_coord4(target, s, t, r, q)) }
    fn glTexCoord4d(s: GLdouble, t: GLdouble, r: GLdouble, q: GLdouble) { on(|c| c.tex_coord4(s as f32, t as f32, r as f32, q as f32)) }
    fn glMultiTexCoord4d(target: GLenum, s: GLdouble, t: GLdouble, r: GLdouble, q: GLdouble) { on(|c| c.multi_tex_coord4(target, s as f32, t as f32, r as f32, q as f32)) }
    fn glMultiTexCoord4dARB(target: GLenum, s: GLdouble, t: GLdouble, r: GLdouble, q: GLdouble) { on(|c| c.multi_tex_coord4(target, s as f32, t as f32, r as f32, q as f32)) }
}

c_api! {
    GL_TEXTURE_VECTORS;
    fn glTexCoord1sv(v: *const GLshort) { unsafe { on_array::<1, _>(v, |c, v| c.tex_coord4(f32::from(v[0]), 0.0, 0.0, 1.0)) } }
    fn glMultiTexCoord1sv(target: GLenum, v: *const GLshort) { unsafe { on_array::<1, _>(v, |c, v| c.multi_tex_coord4(target, f32::from(v[0]), 0.0, 0.0, 1.0)) } }
    fn glMultiTexCoord1svARB(target: GLenum, v: *const GLshort) { unsafe { on_array::<1, _>(v, |c, v| c.multi_tex_coord4(target, f32::from(v[0]), 0.0, 0.0, 1.0)) } }
    fn glTexCoord1iv(v: *const GLint) { unsafe { on_array::<1, _>(v, |c, v| c.tex_coord4(v[0] as f32, 0.0, 0.0, 1.0)) } }
    fn glMultiTexCoord1iv(target: GLenum, v: *const GLint) { unsafe { on_array::<1, _>(v, |c, v| c.multi_tex_coord4(target, v[0] as f32, 0.0, 0.0, 1.0)) } }
    fn glMultiTexCoord1ivARB(target: GLenum, v: *const GLint) { unsafe { on_array::<1, _>(v, |c, v| c.multi_tex_coord4(target, v[0] as f32, 0.0, 0.0, 1.0)) } }
    fn glTexCoord1fv(v: *const GLfloat) { unsafe { on_array::<1, _>(v, |c, v| c.tex_coord4(v[0], 0.0, 0.0, 1.0)) } }
    fn glMultiTexCoord1fv(target: GLenum, v: *const GLfloat) { unsafe { on_array::<1, _>(v, |c, v| c.multi_tex_coord4(target, v[0], 0.0, 0.0, 1.0)) } }
    fn glMultiTexCoord1fvARB(target: GLenum, v: *const GLfloat) { unsafe { on_array::<1, _>(v, |c, v| c.multi_tex_coord4(target, v[0], 0.0, 0.0, 1.0)) } }
    fn glTexCoord1dv(v: *const GLdouble) { unsafe { on_array::<1, _>(v, |c, v| c.tex_coord4(v[0] as f32, 0.0, 0.0, 1.0)) } }
    fn glMultiTexCoord1dv(target: GLenum, v: *const GLdouble) { unsafe { on_array::<1, _>(v, |c, v| c.multi_tex_coord4(target, v[0] as f32, 0.0, 0.0, 1.0)) } }
    fn glMultiTexCoord1dvARB(target: GLenum, v: *const GLdouble) { unsafe { on_array::<1, _>(v, |c, v| c.multi_tex_coord4(target, v[0] as f32, 0.0, 0.0, 1.0)) } }
    fn glTexCoord2sv(v: *const GLshort) { unsafe { on_array::<2, _>(v, |c, v| c.tex_coord4(f32::from(v[0]), f32::from(v[1]), 0.0, 1.0)) } }
    fn glMultiTexCoord2sv(target: GLenum, v: *const GLshort) { unsafe { on_array::<2, _>(v, |c, v| c.multi_tex_coord4(target, f32::from(v[0]), f32::from(v[1]), 0.0, 1.0)) } }
    fn glMultiTexCoord2svARB(target: GLenum, v: *const GLshort) { unsafe { on_array::<2, _>(v, |c, v| c.multi_tex_coord4(target, f32::from(v[0]), f32::from(v[1]), 0.0, 1.0)) } }
    fn glTexCoord2iv(v: *const GLint) { unsafe { on_array::<2, _>(v, |c, v| c.tex_coord4(v[0] as f32, v[1] as f32, 0.0, 1.0)) } }
    fn glMultiTexCoord2iv(target: GLenum, v: *const GLint) { unsafe { on_array::<2, _>(v, |c, v| c.multi_tex_coord4(target, v[0] as f32, v[1] as f32, 0.0, 1.0)) } }
    fn glMultiTexCoord2ivARB(target: GLenum, v: *const GLint) { unsafe { on_array::<2, _>(v, |c, v| c.multi_tex_coord4(target, v[0] as f32, v[1] as f32, 0.0, 1.0)) } }
    fn glTexCoord2fv(v: *const GLfloat) { unsafe { on_array::<2, _>(v, |c, v| c.tex_coord4(v[0], v[1], 0.0, 1.0)) } }
    fn glMultiTexCoord2fv(target: GLenum, v: *const GLfloat) { unsafe { on_array::<2, _>(v, |c, v| c.multi_tex_coord4(target, v[0], v[1], 0.0, 1.0)) } }
    fn glMultiTexCoord2fvARB(target: GLenum, v: *const GLfloat) { unsafe { on_array::<2, _>(v, |c, v| c.multi_tex_coord4(target, v[0], v[1], 0.0, 1.0)) } }
    fn glTexCoord2dv(v: *const GLdouble) { unsafe { on_array::<2, _>(v, |c, v| c.tex_coord4(v[0] as f32, v[1] as f32, 0.0, 1.0)) } }
    fn glMultiTexCoord2dv(target: GLenum, v: *const GLdouble) { unsafe { on_array::<2, _>(v, |c, v| c.multi_tex_coord4(target, v[0] as f32, v[1] as f32, 0.0, 1.0)) } }
    fn glMultiTexCoord2dvARB(target: GLenum, v: *const GLdouble) { unsafe { on_array::<2, _>(v, |c, v| c.multi_tex_coord4(target, v[0] as f32, v[1] as f32, 0.0, 1.0)) } }
    fn glTexCoord3sv(v: *const GLshort) { unsafe { on_array::<3, _>(v, |c, v| c.tex_coord4(f32::from(v[0]), f32::from(v[1]), f32::from(v[2]), 1.0)) } }
    fn glMultiTexCoord3sv(target: GLenum, v: *const GLshort) { unsafe { on_array::<3, _>(v, |c, v| c.multi_tex_coord4(target, f32::from(v[0]), f32::from(v[1]), f32::from(v[2]), 1.0)) } }
    fn glMultiTexCoord3svARB(target: GLenum, v: *const GLshort) { unsafe { on_array::<3, _>(v, |c, v| c.multi_tex_coord4(target, f32::from(v[0]), f32::from(v[1]), f32::from(v[2]), 1.0)) } }
    fn glTexCoord3iv(v: *const GLint) { unsafe { on_array::<3, _>(v, |c, v| c.tex_coord4(v[0] as f32, v[1] as f32, v[2] as f32, 1.0)) } }
    fn glMultiTexCoord3iv(target: GLenum, v: *const GLint) { unsafe { on_array::<3, _>(v, |c, v| c.multi_tex_coord4(target, v[0] as f32, v[1] as f32, v[2] as f32, 1.0)) } }
    fn glMultiTexCoord3ivARB(target: GLenum, v: *const GLint) { unsafe { on_array::<3, _>(v, |c, v| c.multi_tex_coord4(target, v[0] as f32, v[1] as f32, v[2] as f32, 1.0)) } }
    fn glTexCoord3fv(v: *const GLfloat) { unsafe { on_array::<3, _>(v, |c, v| c.tex_coord4(v[0], v[1], v[2], 1.0)) } }
    fn glMultiTexCoord3fv(target: GLenum, v: *const GLfloat) { unsafe { on_array::<3, _>(v, |c, v| c.multi_tex_coord4(target, v[0], v[1], v[2], 1.0)) } }
    fn glMultiTexCoord3fvARB(target: GLenum, v: *const GLfloat) { unsafe { on_array::<3, _>(v, |c, v| c.multi_tex_coord4(target, v[0], v[1], v[2], 1.0)) } }
    fn glTexCoord3dv(v: *const GLdouble) { unsafe { on_array::<3, _>(v, |c, v| c.tex_coord4(v[0] as f32, v[1] as f32, v[2] as f32, 1.0)) } }
    fn glMultiTexCoord3dv(target: GLenum, v: *const GLdouble) { unsafe { on_array::<3, _>(v, |c, v| c.multi_tex_coord4(target, v[0] as f32, v[1] as f32, v[2] as f32, 1.0)) } }
    fn glMultiTexCoord3dvARB(target: GLenum, v: *const GLdouble) { unsafe { on_array::<3, _>(v, |c, v| c.multi_tex_coord4(target, v[0] as f32, v[1] as f32, v[2] as f32, 1.0)) } }
    fn glTexCoord4sv(v: *const GLshort) { unsafe { on_array::<4, _>(v, |c, v| c.tex_coord4(f32::from(v[0]), f32::from(v[1]), f32::from(v[2]), f32::from(v[3]))) } }
    fn glMultiTexCoord4sv(target: GLenum, v: *const GLshort) { unsafe { on_array::<4, _>(v, |c, v| c.multi_tex_coord4(target, f32::from(v[0]), f32::from(v[1]), f32::from(v[2]), f32::from(v[3]))) } }
    fn glMultiTexCoord4svARB(target: GLenum, v: *const GLshort) { unsafe { on_array::<4, _>(v, |c, v| c.multi_tex_coord4(target, f32::from(v[0]), f32::from(v[1]), f32::from(v[2]), f32::from(v[3]))) } }
    fn glTexCoord4iv(v: *const GLint) { unsafe { on_array::<4, _>(v, |c, v| c.tex_coord4(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32)) } }
    fn glMultiTexCoord4iv(target: GLenum, v: *const GLint) { unsafe { on_array::<4, _>(v, |c, v| c.multi_tex_coord4(target, v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32)) } }
    fn glMultiTexCoord4ivARB(target: GLenum, v: *const GLint) { unsafe { on_array::<4, _>(v, |c, v| c.multi_tex_coord4(target, v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32)) } }
    fn glTexCoord4fv(v: *const GLfloat) { unsafe { on_array::<4, _>(v, |c, v| c.tex_coord4(v[0], v[1], v[2], v[3])) } }
    fn glMultiTexCoord4fv(target: GLenum, v: *const GLfloat) { unsafe { on_array::<4, _>(v, |c, v| c.multi_tex_coord4(target, v[0], v[1], v[2], v[3])) } }
    fn glMultiTexCoord4fvARB(target: GLenum, v: *const GLfloat) { unsafe { on_array::<4, _>(v, |c, v| c.multi_tex_coord4(target, v[0], v[1], v[2], v[3])) } }
    fn glTexCoord4dv(v: *const GLdouble) { unsafe { on_array::<4, _>(v, |c, v| c.tex_coord4(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32)) } }
    fn glMultiTexCoord4dv(target: GLenum, v: *const GLdouble) { unsafe { on_array::<4, _>(v, |c, v| c.multi_tex_coord4(target, v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32)) } }
    fn glMultiTexCoord4dvARB(target: GLenum, v: *const GLdouble) { unsafe { on_array::<4, _>(v, |c, v| c.multi_tex_coord4(target, v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32)) } }
}
