//! The GLU entry points (glu.h): the matrix helpers, gluProject/gluUnProject, gluErrorString,
//! gluGetString and the quadrics.

use grafika::gl::consts as gl;
use grafika::gl::quadric::consts as glu;
use grafika::gl::quadric::Quadric;
use grafika::math::{vec3, Mat4};

use crate::current::with_gl;
use crate::gl::c_string;
use crate::types::*;
use crate::{c_api, read, write};

/// A GLU quadric object as C holds it (`GLUquadric *`): the quadric and its GLU_ERROR callback.
pub struct GLUquadric {
    quadric: Quadric,
    error_callback: GluErrorCallback,
}

/// gluQuadricCallback's GLU_ERROR callback: `void (*)(GLenum)`.
pub type GluErrorCallback = Option<unsafe extern "C" fn(GLenum)>;

/// Runs `f` with the quadric and the current context, then reports the quadric's error to its
/// callback. Nothing for a null quadric.
///
/// # Safety
/// A non-null `q` must come from gluNewQuadric and not be deleted.
unsafe fn with_quadric(
    q: *mut GLUquadric,
    f: impl FnOnce(&mut grafika::gl::Context, &mut Quadric),
) {
    let Some(q) = (unsafe { q.as_mut() }) else {
        return;
    };
    with_gl((), |c| f(c, &mut q.quadric));
    report(q);
}

/// Calls the GLU_ERROR callback with the quadric's pending error.
fn report(q: &mut GLUquadric) {
    if let Some(e) = q.quadric.take_error() {
        if let Some(cb) = q.error_callback {
            // SAFETY: the program registered this function for GLU errors.
            unsafe { cb(e) };
        }
    }
}

/// Calls `f` on a quadric (no context needed), then reports its error.
///
/// # Safety
/// As for [`with_quadric`].
unsafe fn set(q: *mut GLUquadric, f: impl FnOnce(&mut Quadric)) {
    if let Some(q) = unsafe { q.as_mut() } {
        f(&mut q.quadric);
        report(q);
    }
}

/// The matrices and viewport of gluProject and gluUnProject; `None` for a null pointer.
///
/// # Safety
/// Non-null pointers must point to 16, 16 and 4 values.
unsafe fn matrices(
    model: *const GLdouble,
    proj: *const GLdouble,
    view: *const GLint,
) -> Option<(Mat4, Mat4, [i32; 4])> {
    let (m, p, v) = unsafe {
        (
            read::<16, _>(model)?,
            read::<16, _>(proj)?,
            read::<4, _>(view)?,
        )
    };
    Some((Mat4 { m }, Mat4 { m: p }, v))
}

c_api! {
    GLU;
    fn gluOrtho2D(left: GLdouble, right: GLdouble, bottom: GLdouble, top: GLdouble) {
        with_gl((), |c| c.glu_ortho_2d(left, right, bottom, top))
    }
    fn gluPickMatrix(x: GLdouble, y: GLdouble, delX: GLdouble, delY: GLdouble, viewport: *mut GLint) {
        with_gl((), |c| {
            if let Some(v) = unsafe { crate::read::<4, GLint>(viewport.cast_const()) } {
                c.glu_pick_matrix(x, y, delX, delY, v)
            }
        })
    }
    fn gluPerspective(fovy: GLdouble, aspect: GLdouble, z_near: GLdouble, z_far: GLdouble) {
        with_gl((), |c| c.glu_perspective(fovy, aspect, z_near, z_far))
    }
    fn gluLookAt(eye_x: GLdouble, eye_y: GLdouble, eye_z: GLdouble, center_x: GLdouble, center_y: GLdouble, center_z: GLdouble, up_x: GLdouble, up_y: GLdouble, up_z: GLdouble) {
        with_gl((), |c| c.glu_look_at(eye_x, eye_y, eye_z, center_x, center_y, center_z, up_x, up_y, up_z))
    }
    fn gluProject(obj_x: GLdouble, obj_y: GLdouble, obj_z: GLdouble, model: *const GLdouble, proj: *const GLdouble, view: *const GLint, win_x: *mut GLdouble, win_y: *mut GLdouble, win_z: *mut GLdouble) -> GLint {
        let Some((m, p, v)) = (unsafe { matrices(model, proj, view) }) else {
            return gl::FALSE as GLint;
        };
        match grafika::glu::project(vec3(obj_x, obj_y, obj_z), &m, &p, v) {
            Some(w) => unsafe {
                write(win_x, &[w.x]);
                write(win_y, &[w.y]);
                write(win_z, &[w.z]);
                gl::TRUE as GLint
            },
            None => gl::FALSE as GLint,
        }
    }
    fn gluUnProject(win_x: GLdouble, win_y: GLdouble, win_z: GLdouble, model: *const GLdouble, proj: *const GLdouble, view: *const GLint, obj_x: *mut GLdouble, obj_y: *mut GLdouble, obj_z: *mut GLdouble) -> GLint {
        let Some((m, p, v)) = (unsafe { matrices(model, proj, view) }) else {
            return gl::FALSE as GLint;
        };
        match grafika::glu::un_project(vec3(win_x, win_y, win_z), &m, &p, v) {
            Some(o) => unsafe {
                write(obj_x, &[o.x]);
                write(obj_y, &[o.y]);
                write(obj_z, &[o.z]);
                gl::TRUE as GLint
            },
            None => gl::FALSE as GLint,
        }
    }
    fn gluErrorString(error: GLenum) -> *const GLubyte {
        let s = match error {
            glu::GLU_INVALID_ENUM => Some("invalid enumerant"),
            glu::GLU_INVALID_VALUE => Some("invalid value"),
            glu::GLU_OUT_OF_MEMORY => Some("out of memory"),
            glu::GLU_INCOMPATIBLE_GL_VERSION => Some("incompatible gl version"),
            glu::GLU_INVALID_OPERATION => Some("invalid operation"),
            glu::GLU_TESS_MISSING_BEGIN_POLYGON..=glu::GLU_TESS_NEED_COMBINE_CALLBACK => {
                grafika::gl::tess::error_string(error)
            }
            glu::GLU_NURBS_ERROR1..=glu::GLU_NURBS_ERROR37 => {
                grafika::gl::nurbs::nurbs_error_string(error)
            }
            e => grafika::glu::error_string(e),
        };
        s.map_or(std::ptr::null(), c_string)
    }
    fn gluGetString(name: GLenum) -> *const GLubyte {
        match name {
            glu::GLU_VERSION => c_string("1.3"),
            glu::GLU_EXTENSIONS => c_string(""),
            _ => std::ptr::null(),
        }
    }
    fn gluNewQuadric() -> *mut GLUquadric {
        Box::into_raw(Box::new(GLUquadric { quadric: Quadric::new(), error_callback: None }))
    }
    fn gluDeleteQuadric(quad: *mut GLUquadric) {
        if !quad.is_null() {
            drop(unsafe { Box::from_raw(quad) });
        }
    }
    fn gluQuadricCallback(quad: *mut GLUquadric, which: GLenum, callback: GluErrorCallback) {
        if let Some(q) = unsafe { quad.as_mut() } {
            if which == glu::GLU_ERROR {
                q.error_callback = callback;
            }
        }
    }
    fn gluQuadricDrawStyle(quad: *mut GLUquadric, draw: GLenum) { unsafe { set(quad, |q| q.set_draw_style(draw)) } }
    fn gluQuadricNormals(quad: *mut GLUquadric, normal: GLenum) { unsafe { set(quad, |q| q.set_normals(normal)) } }
    fn gluQuadricOrientation(quad: *mut GLUquadric, orientation: GLenum) { unsafe { set(quad, |q| q.set_orientation(orientation)) } }
    fn gluQuadricTexture(quad: *mut GLUquadric, texture: GLboolean) { unsafe { set(quad, |q| q.set_texture(texture != 0)) } }
    fn gluSphere(quad: *mut GLUquadric, radius: GLdouble, slices: GLint, stacks: GLint) {
        unsafe { with_quadric(quad, |c, q| c.glu_sphere(q, radius, slices, stacks)) }
    }
    fn gluCylinder(quad: *mut GLUquadric, base: GLdouble, top: GLdouble, height: GLdouble, slices: GLint, stacks: GLint) {
        unsafe { with_quadric(quad, |c, q| c.glu_cylinder(q, base, top, height, slices, stacks)) }
    }
    fn gluDisk(quad: *mut GLUquadric, inner: GLdouble, outer: GLdouble, slices: GLint, loops: GLint) {
        unsafe { with_quadric(quad, |c, q| c.glu_disk(q, inner, outer, slices, loops)) }
    }
    fn gluPartialDisk(quad: *mut GLUquadric, inner: GLdouble, outer: GLdouble, slices: GLint, loops: GLint, start: GLdouble, sweep: GLdouble) {
        unsafe { with_quadric(quad, |c, q| c.glu_partial_disk(q, inner, outer, slices, loops, start, sweep)) }
    }
}
