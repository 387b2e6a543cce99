//! The evaluator entry points (gl.h, OpenGL 1.0 §5.1): glMap1/glMap2 read exactly the control
//! points their target, strides and orders span, glMapGrid, glEvalCoord, glEvalPoint,
//! glEvalMesh and glGetMap.

use super::{on, on_array};
use crate::types::*;
use crate::{c_api, write};
use grafika::eval::components;

/// How many values a map's control points span: (order − 1)·stride + k per dimension, 0 for
/// an unknown target or a bad size (the call then reports the error).
fn span(target: GLenum, layouts: &[(GLint, GLint)]) -> usize {
    let Some(k) = components(target) else {
        return 0;
    };
    let mut last = k;
    for &(stride, order) in layouts {
        if stride < 0 || !(1..=grafika::eval::MAX_ORDER as GLint).contains(&order) {
            return 0;
        }
        last += (order as usize - 1) * stride as usize;
    }
    last
}

/// `n` values at `p` as f64 (empty for a null pointer).
///
/// # Safety
/// A non-null `p` must point to `n` readable values.
unsafe fn values<T: Copy + Into<f64>>(p: *const T, n: usize) -> Vec<f64> {
    if p.is_null() {
        return Vec::new();
    }
    (0..n)
        .map(|i| unsafe { p.add(i).read_unaligned() }.into())
        .collect()
}

c_api! {
    GL_EVAL;
    fn glMap1f(target: GLenum, u1: GLfloat, u2: GLfloat, stride: GLint, order: GLint, points: *const GLfloat) {
        let n = span(target, &[(stride, order)]);
        on(|c| c.map1(target, u1.into(), u2.into(), stride, order, unsafe { values(points, n) }))
    }
    fn glMap1d(target: GLenum, u1: GLdouble, u2: GLdouble, stride: GLint, order: GLint, points: *const GLdouble) {
        let n = span(target, &[(stride, order)]);
        on(|c| c.map1(target, u1, u2, stride, order, unsafe { values(points, n) }))
    }
    fn glMap2f(target: GLenum, u1: GLfloat, u2: GLfloat, ustride: GLint, uorder: GLint, v1: GLfloat, v2: GLfloat, vstride: GLint, vorder: GLint, points: *const GLfloat) {
        let n = span(target, &[(ustride, uorder), (vstride, vorder)]);
        on(|c| c.map2d(target, (u1.into(), u2.into(), ustride, uorder), (v1.into(), v2.into(), vstride, vorder), &unsafe { values(points, n) }))
    }
    fn glMap2d(target: GLenum, u1: GLdouble, u2: GLdouble, ustride: GLint, uorder: GLint, v1: GLdouble, v2: GLdouble, vstride: GLint, vorder: GLint, points: *const GLdouble) {
        let n = span(target, &[(ustride, uorder), (vstride, vorder)]);
        on(|c| c.map2d(target, (u1, u2, ustride, uorder), (v1, v2, vstride, vorder), &unsafe { values(points, n) }))
    }
    fn glMapGrid1f(un: GLint, u1: GLfloat, u2: GLfloat) { on(|c| c.map_grid1(un, u1, u2)) }
    fn glMapGrid1d(un: GLint, u1: GLdouble, u2: GLdouble) { on(|c| c.map_grid1(un, u1 as f32, u2 as f32)) }
    fn glMapGrid2f(un: GLint, u1: GLfloat, u2: GLfloat, vn: GLint, v1: GLfloat, v2: GLfloat) { on(|c| c.map_grid2(un, u1, u2, vn, v1, v2)) }
    fn glMapGrid2d(un: GLint, u1: GLdouble, u2: GLdouble, vn: GLint, v1: GLdouble, v2: GLdouble) {
        on(|c| c.map_grid2(un, u1 as f32, u2 as f32, vn, v1 as f32, v2 as f32))
    }
    fn glEvalCoord1f(u: GLfloat) { on(|c| c.eval_coord1(u.into())) }
    fn glEvalCoord1d(u: GLdouble) { on(|c| c.eval_coord1(u)) }
    fn glEvalCoord1fv(u: *const GLfloat) { unsafe { on_array::<1, _>(u, |c, u| c.eval_coord1(u[0].into())) } }
    fn glEvalCoord1dv(u: *const GLdouble) { unsafe { on_array::<1, _>(u, |c, u| c.eval_coord1(u[0])) } }
    fn glEvalCoord2f(u: GLfloat, v: GLfloat) { on(|c| c.eval_coord2(u.into(), v.into())) }
    fn glEvalCoord2d(u: GLdouble, v: GLdouble) { on(|c| c.eval_coord2(u, v)) }
    fn glEvalCoord2fv(u: *const GLfloat) { unsafe { on_array::<2, _>(u, |c, u| c.eval_coord2(u[0].into(), u[1].into())) } }
    fn glEvalCoord2dv(u: *const GLdouble) { unsafe { on_array::<2, _>(u, |c, u| c.eval_coord2(u[0], u[1])) } }
    fn glEvalPoint1(i: GLint) { on(|c| c.eval_point1(i)) }
    fn glEvalPoint2(i: GLint, j: GLint) { on(|c| c.eval_point2(i, j)) }
    fn glEvalMesh1(mode: GLenum, i1: GLint, i2: GLint) { on(|c| c.eval_mesh1(mode, i1, i2)) }
    fn glEvalMesh2(mode: GLenum, i1: GLint, i2: GLint, j1: GLint, j2: GLint) { on(|c| c.eval_mesh2(mode, i1, i2, j1, j2)) }
    fn glGetMapdv(target: GLenum, query: GLenum, v: *mut GLdouble) {
        on(|c| { let out = c.get_mapdv(target, query); unsafe { write(v, &out) } })
    }
    fn glGetMapfv(target: GLenum, query: GLenum, v: *mut GLfloat) {
        on(|c| { let out: Vec<f32> = c.get_mapdv(target, query).iter().map(|&x| x as f32).collect(); unsafe { write(v, &out) } })
    }
    fn glGetMapiv(target: GLenum, query: GLenum, v: *mut GLint) {
        on(|c| { let out: Vec<GLint> = c.get_mapdv(target, query).iter().map(|&x| x.round() as GLint).collect(); unsafe { write(v, &out) } })
    }
}
