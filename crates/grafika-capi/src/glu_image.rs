//! GLU's image entry points (glu.h, GLU 1.3 §3): gluScaleImage and the gluBuild*Mipmaps and
//! gluBuild*MipmapLevels calls, reading exactly the client image their size, format, type and
//! GL_UNPACK_* settings span (and writing gluScaleImage's under GL_PACK_*); and
//! gluCheckExtension and gluUnProject4.

use grafika::gl::quadric::consts as glu;
use grafika::math::{vec3, Mat4};

use crate::current::with_gl;
use crate::types::*;
use crate::{c_api, read, write};

/// The client image of `size`, `format`, `kind` as bytes (under GL_UNPACK_*): `None` for a null
/// pointer or arguments the layout refuses (the call then reports its own error).
///
/// # Safety
/// A non-null `data` must point to the whole image.
unsafe fn image<'a>(
    c: &grafika::gl::Context,
    size: [GLint; 3],
    format: GLenum,
    kind: GLenum,
    data: *const GLvoid,
) -> Option<&'a [u8]> {
    let n = c.glu_image_bytes(size, format, kind, false)?;
    (!data.is_null()).then(|| unsafe { std::slice::from_raw_parts(data.cast::<u8>(), n) })
}

/// A gluBuild call: the image read, then built (GLU_INVALID_VALUE for a null image).
///
/// # Safety
/// As for [`image`].
#[allow(clippy::too_many_arguments)]
unsafe fn build(
    dims: usize,
    target: GLenum,
    internal: GLint,
    size: [GLsizei; 3],
    format: GLenum,
    kind: GLenum,
    data: *const GLvoid,
    levels: Option<(GLint, GLint, GLint)>,
) -> GLint {
    with_gl(glu::GLU_INVALID_OPERATION as GLint, |c| {
        let mut s = size;
        for n in &mut s[dims..] {
            *n = 1;
        }
        if s.iter().any(|&n| n < 1) {
            return glu::GLU_INVALID_VALUE as GLint;
        }
        match unsafe { image(c, s, format, kind, data) } {
            Some(bytes) => {
                c.glu_build_mipmaps(dims, target, internal, s, format, kind, bytes, levels) as GLint
            }
            // A bad format or type, or no image.
            None => {
                c.glu_build_mipmaps(dims, target, internal, s, format, kind, &[], levels) as GLint
            }
        }
    })
}

c_api! {
    GLU_IMAGE;
    fn gluScaleImage(format: GLenum, wi: GLsizei, hi: GLsizei, type_in: GLenum, data_in: *const GLvoid, wo: GLsizei, ho: GLsizei, type_out: GLenum, data_out: *mut GLvoid) -> GLint {
        with_gl(glu::GLU_INVALID_OPERATION as GLint, |c| {
            if wi < 1 || hi < 1 || wo < 1 || ho < 1 {
                return glu::GLU_INVALID_VALUE as GLint;
            }
            let input = unsafe { image(c, [wi, hi, 1], format, type_in, data_in) };
            let out_n = c.glu_image_bytes([wo, ho, 1], format, type_out, true);
            match (input, out_n) {
                (Some(input), Some(n)) if !data_out.is_null() => {
                    // The output keeps the bytes its layout skips.
                    let out = unsafe { std::slice::from_raw_parts_mut(data_out.cast::<u8>(), n) };
                    c.glu_scale_image(format, [wi, hi], type_in, input, [wo, ho], type_out, out) as GLint
                }
                _ => {
                    // Arguments refused, or a null image: the call's own error.
                    let mut none = [];
                    let e = c.glu_scale_image(format, [wi, hi], type_in, &[], [wo, ho], type_out, &mut none);
                    if e == 0 { glu::GLU_INVALID_VALUE as GLint } else { e as GLint }
                }
            }
        })
    }
    fn gluBuild1DMipmaps(target: GLenum, internal: GLint, width: GLsizei, format: GLenum, kind: GLenum, data: *const GLvoid) -> GLint {
        unsafe { build(1, target, internal, [width, 1, 1], format, kind, data, None) }
    }
    fn gluBuild2DMipmaps(target: GLenum, internal: GLint, width: GLsizei, height: GLsizei, format: GLenum, kind: GLenum, data: *const GLvoid) -> GLint {
        unsafe { build(2, target, internal, [width, height, 1], format, kind, data, None) }
    }
    fn gluBuild3DMipmaps(target: GLenum, internal: GLint, width: GLsizei, height: GLsizei, depth: GLsizei, format: GLenum, kind: GLenum, data: *const GLvoid) -> GLint {
        unsafe { build(3, target, internal, [width, height, depth], format, kind, data, None) }
    }
    fn gluBuild1DMipmapLevels(target: GLenum, internal: GLint, width: GLsizei, format: GLenum, kind: GLenum, level: GLint, base: GLint, max: GLint, data: *const GLvoid) -> GLint {
        unsafe { build(1, target, internal, [width, 1, 1], format, kind, data, Some((level, base, max))) }
    }
    fn gluBuild2DMipmapLevels(target: GLenum, internal: GLint, width: GLsizei, height: GLsizei, format: GLenum, kind: GLenum, level: GLint, base: GLint, max: GLint, data: *const GLvoid) -> GLint {
        unsafe { build(2, target, internal, [width, height, 1], format, kind, data, Some((level, base, max))) }
    }
    fn gluBuild3DMipmapLevels(target: GLenum, internal: GLint, width: GLsizei, height: GLsizei, depth: GLsizei, format: GLenum, kind: GLenum, level: GLint, base: GLint, max: GLint, data: *const GLvoid) -> GLint {
        unsafe { build(3, target, internal, [width, height, depth], format, kind, data, Some((level, base, max))) }
    }
    fn gluCheckExtension(name: *const GLubyte, extensions: *const GLubyte) -> GLboolean {
        if name.is_null() || extensions.is_null() {
            return 0;
        }
        let text = |p: *const GLubyte| unsafe { std::ffi::CStr::from_ptr(p.cast()) }.to_string_lossy().into_owned();
        GLboolean::from(grafika::glu::check_extension(&text(name), &text(extensions)))
    }
    fn gluUnProject4(win_x: GLdouble, win_y: GLdouble, win_z: GLdouble, clip_w: GLdouble, model: *const GLdouble, proj: *const GLdouble, view: *const GLint, near: GLdouble, far: GLdouble, obj_x: *mut GLdouble, obj_y: *mut GLdouble, obj_z: *mut GLdouble, obj_w: *mut GLdouble) -> GLint {
        let (Some(m), Some(p), Some(v)) = (unsafe { read::<16, _>(model) }, unsafe { read::<16, _>(proj) }, unsafe { read::<4, _>(view) }) else {
            return 0;
        };
        match grafika::glu::un_project4(vec3(win_x, win_y, win_z), clip_w, &Mat4 { m }, &Mat4 { m: p }, v, near, far) {
            Some(o) => unsafe {
                write(obj_x, &[o.x]);
                write(obj_y, &[o.y]);
                write(obj_z, &[o.z]);
                write(obj_w, &[o.w]);
                1
            },
            None => 0,
        }
    }
}
