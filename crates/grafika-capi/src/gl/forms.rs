//! The typed forms of glVertex, glRasterPos, glColor, glNormal and glRect, each calling the
//! `Context` method of the same name (`glVertex3f` → `vertex3f`), which converts as OpenGL
//! 1.5 §2.7 says.

use super::{on, on_array};
use crate::types::*;
use crate::{c_api, read};
use grafika::gl::consts as gl;

c_api! {
    GL_FORMS;
    fn glVertex2s(x: GLshort, y: GLshort) { on(|c| c.vertex2s(x, y)) }
    fn glVertex2i(x: GLint, y: GLint) { on(|c| c.vertex2i(x, y)) }
    fn glVertex2f(x: GLfloat, y: GLfloat) { on(|c| c.vertex2f(x, y)) }
    fn glVertex2d(x: GLdouble, y: GLdouble) { on(|c| c.vertex2d(x, y)) }
    fn glVertex3s(x: GLshort, y: GLshort, z: GLshort) { on(|c| c.vertex3s(x, y, z)) }
    fn glVertex3i(x: GLint, y: GLint, z: GLint) { on(|c| c.vertex3i(x, y, z)) }
    fn glVertex3f(x: GLfloat, y: GLfloat, z: GLfloat) { on(|c| c.vertex3f(x, y, z)) }
    fn glVertex3d(x: GLdouble, y: GLdouble, z: GLdouble) { on(|c| c.vertex3d(x, y, z)) }
    fn glVertex4s(x: GLshort, y: GLshort, z: GLshort, w: GLshort) { on(|c| c.vertex4s(x, y, z, w)) }
    fn glVertex4i(x: GLint, y: GLint, z: GLint, w: GLint) { on(|c| c.vertex4i(x, y, z, w)) }
    fn glVertex4f(x: GLfloat, y: GLfloat, z: GLfloat, w: GLfloat) { on(|c| c.vertex4f(x, y, z, w)) }
    fn glVertex4d(x: GLdouble, y: GLdouble, z: GLdouble, w: GLdouble) { on(|c| c.vertex4d(x, y, z, w)) }
    fn glRasterPos2s(x: GLshort, y: GLshort) { on(|c| c.raster_pos2s(x, y)) }
    fn glRasterPos2i(x: GLint, y: GLint) { on(|c| c.raster_pos2i(x, y)) }
    fn glRasterPos2f(x: GLfloat, y: GLfloat) { on(|c| c.raster_pos2f(x, y)) }
    fn glRasterPos2d(x: GLdouble, y: GLdouble) { on(|c| c.raster_pos2d(x, y)) }
    fn glRasterPos3s(x: GLshort, y: GLshort, z: GLshort) { on(|c| c.raster_pos3s(x, y, z)) }
    fn glRasterPos3i(x: GLint, y: GLint, z: GLint) { on(|c| c.raster_pos3i(x, y, z)) }
    fn glRasterPos3f(x: GLfloat, y: GLfloat, z: GLfloat) { on(|c| c.raster_pos3f(x, y, z)) }
    fn glRasterPos3d(x: GLdouble, y: GLdouble, z: GLdouble) { on(|c| c.raster_pos3d(x, y, z)) }
    fn glRasterPos4s(x: GLshort, y: GLshort, z: GLshort, w: GLshort) { on(|c| c.raster_pos4s(x, y, z, w)) }
    fn glRasterPos4i(x: GLint, y: GLint, z: GLint, w: GLint) { on(|c| c.raster_pos4i(x, y, z, w)) }
    fn glRasterPos4f(x: GLfloat, y: GLfloat, z: GLfloat, w: GLfloat) { on(|c| c.raster_pos4f(x, y, z, w)) }
    fn glRasterPos4d(x: GLdouble, y: GLdouble, z: GLdouble, w: GLdouble) { on(|c| c.raster_pos4d(x, y, z, w)) }
    fn glColor3b(red: GLbyte, green: GLbyte, blue: GLbyte) { on(|c| c.color3b(red, green, blue)) }
    fn glColor3s(red: GLshort, green: GLshort, blue: GLshort) { on(|c| c.color3s(red, green, blue)) }
    fn glColor3i(red: GLint, green: GLint, blue: GLint) { on(|c| c.color3i(red, green, blue)) }
    fn glColor3f(red: GLfloat, green: GLfloat, blue: GLfloat) { on(|c| c.color3f(red, green, blue)) }
    fn glColor3d(red: GLdouble, green: GLdouble, blue: GLdouble) { on(|c| c.color3d(red, green, blue)) }
    fn glColor3ub(red: GLubyte, green: GLubyte, blue: GLubyte) { on(|c| c.color3ub(red, green, blue)) }
    fn glColor3us(red: GLushort, green: GLushort, blue: GLushort) { on(|c| c.color3us(red, green, blue)) }
    fn glColor3ui(red: GLuint, green: GLuint, blue: GLuint) { on(|c| c.color3ui(red, green, blue)) }
    fn glColor4b(red: GLbyte, green: GLbyte, blue: GLbyte, alpha: GLbyte) { on(|c| c.color4b(red, green, blue, alpha)) }
    fn glColor4s(red: GLshort, green: GLshort, blue: GLshort, alpha: GLshort) { on(|c| c.color4s(red, green, blue, alpha)) }
    fn glColor4i(red: GLint, green: GLint, blue: GLint, alpha: GLint) { on(|c| c.color4i(red, green, blue, alpha)) }
    fn glColor4f(red: GLfloat, green: GLfloat, blue: GLfloat, alpha: GLfloat) { on(|c| c.color4f(red, green, blue, alpha)) }
    fn glColor4d(red: GLdouble, green: GLdouble, blue: GLdouble, alpha: GLdouble) { on(|c| c.color4d(red, green, blue, alpha)) }
    fn glColor4ub(red: GLubyte, green: GLubyte, blue: GLubyte, alpha: GLubyte) { on(|c| c.color4ub(red, green, blue, alpha)) }
    fn glColor4us(red: GLushort, green: GLushort, blue: GLushort, alpha: GLushort) { on(|c| c.color4us(red, green, blue, alpha)) }
    fn glColor4ui(red: GLuint, green: GLuint, blue: GLuint, alpha: GLuint) { on(|c| c.color4ui(red, green, blue, alpha)) }
    fn glNormal3b(nx: GLbyte, ny: GLbyte, nz: GLbyte) { on(|c| c.normal3b(nx, ny, nz)) }
    fn glNormal3s(nx: GLshort, ny: GLshort, nz: GLshort) { on(|c| c.normal3s(nx, ny, nz)) }
    fn glNormal3i(nx: GLint, ny: GLint, nz: GLint) { on(|c| c.normal3i(nx, ny, nz)) }
    fn glNormal3f(nx: GLfloat, ny: GLfloat, nz: GLfloat) { on(|c| c.normal3f(nx, ny, nz)) }
    fn glNormal3d(nx: GLdouble, ny: GLdouble, nz: GLdouble) { on(|c| c.normal3d(nx, ny, nz)) }
    fn glRects(x1: GLshort, y1: GLshort, x2: GLshort, y2: GLshort) { on(|c| c.rects(x1, y1, x2, y2)) }
    fn glRecti(x1: GLint, y1: GLint, x2: GLint, y2: GLint) { on(|c| c.recti(x1, y1, x2, y2)) }
    fn glRectf(x1: GLfloat, y1: GLfloat, x2: GLfloat, y2: GLfloat) { on(|c| c.rectf(x1, y1, x2, y2)) }
    fn glRectd(x1: GLdouble, y1: GLdouble, x2: GLdouble, y2: GLdouble) { on(|c| c.rectd(x1, y1, x2, y2)) }
}

c_api! {
    GL_VECTOR_FORMS;
    fn glVertex2sv(v: *const GLshort) { unsafe { on_array::<2, _>(v, |c, a| c.vertex2sv(&a)) } }
    fn glVertex2iv(v: *const GLint) { unsafe { on_array::<2, _>(v, |c, a| c.vertex2iv(&a)) } }
    fn glVertex2fv(v: *const GLfloat) { unsafe { on_array::<2, _>(v, |c, a| c.vertex2fv(&a)) } }
    fn glVertex2dv(v: *const GLdouble) { unsafe { on_array::<2, _>(v, |c, a| c.vertex2dv(&a)) } }
    fn glVertex3sv(v: *const GLshort) { unsafe { on_array::<3, _>(v, |c, a| c.vertex3sv(&a)) } }
    fn glVertex3iv(v: *const GLint) { unsafe { on_array::<3, _>(v, |c, a| c.vertex3iv(&a)) } }
    fn glVertex3fv(v: *const GLfloat) { unsafe { on_array::<3, _>(v, |c, a| c.vertex3fv(&a)) } }
    fn glVertex3dv(v: *const GLdouble) { unsafe { on_array::<3, _>(v, |c, a| c.vertex3dv(&a)) } }
    fn glVertex4sv(v: *const GLshort) { unsafe { on_array::<4, _>(v, |c, a| c.vertex4sv(&a)) } }
    fn glVertex4iv(v: *const GLint) { unsafe { on_array::<4, _>(v, |c, a| c.vertex4iv(&a)) } }
    fn glVertex4fv(v: *const GLfloat) { unsafe { on_array::<4, _>(v, |c, a| c.vertex4fv(&a)) } }
    fn glVertex4dv(v: *const GLdouble) { unsafe { on_array::<4, _>(v, |c, a| c.vertex4dv(&a)) } }
    fn glRasterPos2sv(v: *const GLshort) { unsafe { on_array::<2, _>(v, |c, a| c.raster_pos2sv(&a)) } }
    fn glRasterPos2iv(v: *const GLint) { unsafe { on_array::<2, _>(v, |c, a| c.raster_pos2iv(&a)) } }
    fn glRasterPos2fv(v: *const GLfloat) { unsafe { on_array::<2, _>(v, |c, a| c.raster_pos2fv(&a)) } }
    fn glRasterPos2dv(v: *const GLdouble) { unsafe { on_array::<2, _>(v, |c, a| c.raster_pos2dv(&a)) } }
    fn glRasterPos3sv(v: *const GLshort) { unsafe { on_array::<3, _>(v, |c, a| c.raster_pos3sv(&a)) } }
    fn glRasterPos3iv(v: *const GLint) { unsafe { on_array::<3, _>(v, |c, a| c.raster_pos3iv(&a)) } }
    fn glRasterPos3fv(v: *const GLfloat) { unsafe { on_array::<3, _>(v, |c, a| c.raster_pos3fv(&a)) } }
    fn glRasterPos3dv(v: *const GLdouble) { unsafe { on_array::<3, _>(v, |c, a| c.raster_pos3dv(&a)) } }
    fn glRasterPos4sv(v: *const GLshort) { unsafe { on_array::<4, _>(v, |c, a| c.raster_pos4sv(&a)) } }
    fn glRasterPos4iv(v: *const GLint) { unsafe { on_array::<4, _>(v, |c, a| c.raster_pos4iv(&a)) } }
    fn glRasterPos4fv(v: *const GLfloat) { unsafe { on_array::<4, _>(v, |c, a| c.raster_pos4fv(&a)) } }
    fn glRasterPos4dv(v: *const GLdouble) { unsafe { on_array::<4, _>(v, |c, a| c.raster_pos4dv(&a)) } }
    fn glColor3bv(v: *const GLbyte) { unsafe { on_array::<3, _>(v, |c, a| c.color3bv(&a)) } }
    fn glColor3sv(v: *const GLshort) { unsafe { on_array::<3, _>(v, |c, a| c.color3sv(&a)) } }
    fn glColor3iv(v: *const GLint) { unsafe { on_array::<3, _>(v, |c, a| c.color3iv(&a)) } }
    fn glColor3fv(v: *const GLfloat) { unsafe { on_array::<3, _>(v, |c, a| c.color3fv(&a)) } }
    fn glColor3dv(v: *const GLdouble) { unsafe { on_array::<3, _>(v, |c, a| c.color3dv(&a)) } }
    fn glColor3ubv(v: *const GLubyte) { unsafe { on_array::<3, _>(v, |c, a| c.color3ubv(&a)) } }
    fn glColor3usv(v: *const GLushort) { unsafe { on_array::<3, _>(v, |c, a| c.color3usv(&a)) } }
    fn glColor3uiv(v: *const GLuint) { unsafe { on_array::<3, _>(v, |c, a| c.color3uiv(&a)) } }
    fn glColor4bv(v: *const GLbyte) { unsafe { on_array::<4, _>(v, |c, a| c.color4bv(&a)) } }
    fn glColor4sv(v: *const GLshort) { unsafe { on_array::<4, _>(v, |c, a| c.color4sv(&a)) } }
    fn glColor4iv(v: *const GLint) { unsafe { on_array::<4, _>(v, |c, a| c.color4iv(&a)) } }
    fn glColor4fv(v: *const GLfloat) { unsafe { on_array::<4, _>(v, |c, a| c.color4fv(&a)) } }
    fn glColor4dv(v: *const GLdouble) { unsafe { on_array::<4, _>(v, |c, a| c.color4dv(&a)) } }
    fn glColor4ubv(v: *const GLubyte) { unsafe { on_array::<4, _>(v, |c, a| c.color4ubv(&a)) } }
    fn glColor4usv(v: *const GLushort) { unsafe { on_array::<4, _>(v, |c, a| c.color4usv(&a)) } }
    fn glColor4uiv(v: *const GLuint) { unsafe { on_array::<4, _>(v, |c, a| c.color4uiv(&a)) } }
    fn glNormal3bv(v: *const GLbyte) { unsafe { on_array::<3, _>(v, |c, a| c.normal3bv(&a)) } }
    fn glNormal3sv(v: *const GLshort) { unsafe { on_array::<3, _>(v, |c, a| c.normal3sv(&a)) } }
    fn glNormal3iv(v: *const GLint) { unsafe { on_array::<3, _>(v, |c, a| c.normal3iv(&a)) } }
    fn glNormal3fv(v: *const GLfloat) { unsafe { on_array::<3, _>(v, |c, a| c.normal3fv(&a)) } }
    fn glNormal3dv(v: *const GLdouble) { unsafe { on_array::<3, _>(v, |c, a| c.normal3dv(&a)) } }
    fn glRectsv(v1: *const GLshort, v2: *const GLshort) {
        let (a, b) = unsafe { (read::<2, _>(v1), read::<2, _>(v2)) };
        on(|c| match (a, b) {
            (Some(a), Some(b)) => c.rectsv(&a, &b),
            _ => c.set_error(gl::INVALID_VALUE),
        })
    }
    fn glRectiv(v1: *const GLint, v2: *const GLint) {
        let (a, b) = unsafe { (read::<2, _>(v1), read::<2, _>(v2)) };
        on(|c| match (a, b) {
            (Some(a), Some(b)) => c.rectiv(&a, &b),
            _ => c.set_error(gl::INVALID_VALUE),
        })
    }
    fn glRectfv(v1: *const GLfloat, v2: *const GLfloat) {
        let (a, b) = unsafe { (read::<2, _>(v1), read::<2, _>(v2)) };
        on(|c| match (a, b) {
            (Some(a), Some(b)) => c.rectfv(&a, &b),
            _ => c.set_error(gl::INVALID_VALUE),
        })
    }
    fn glRectdv(v1: *const GLdouble, v2: *const GLdouble) {
        let (a, b) = unsafe { (read::<2, _>(v1), read::<2, _>(v2)) };
        on(|c| match (a, b) {
            (Some(a), Some(b)) => c.rectdv(&a, &b),
            _ => c.set_error(gl::INVALID_VALUE),
        })
    }
}
