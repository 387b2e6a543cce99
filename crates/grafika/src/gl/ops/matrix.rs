//! Coordinate transformations (OpenGL 1.5 §2.11–2.12): the matrix stacks and the calls that
//! multiply onto them, the viewport and depth range, and the user clip planes (stored in eye
//! coordinates, so they belong with the modelview matrix that takes them there).

use super::enums;
use crate::gl::consts as gl;
use crate::gl::{Context, MatrixStack};
use crate::math::{vec3, vec4, Mat4};
use crate::pipeline;
use crate::transform::d3;
use crate::view;

/// glMatrixMode(mode).
pub(super) fn matrix_mode(c: &mut Context, mode: u32) {
    match MatrixStack::ALL.iter().find(|s| s.gl_enum() == mode) {
        Some(&s) => c.matrix_mode = s,
        None => c.set_error(gl::INVALID_ENUM),
    }
}

/// glLoadIdentity().
pub(super) fn load_identity(c: &mut Context) {
    *c.current_top() = Mat4::identity();
}

/// glLoadMatrix(m).
#[allow(clippy::boxed_local)] // the op table stores the array boxed
pub(super) fn load_matrix(c: &mut Context, m: Box<[f64; 16]>) {
    *c.current_top() = Mat4::from_gl(*m);
}

/// glMultMatrix(m).
#[allow(clippy::boxed_local)] // the op table stores the array boxed
pub(super) fn mult_matrix(c: &mut Context, m: Box<[f64; 16]>) {
    c.multiply(Mat4::from_gl(*m));
}

/// glLoadTransposeMatrix(m): m in row-major order (OpenGL 1.3).
#[allow(clippy::boxed_local)] // the op table stores the array boxed
pub(super) fn load_transpose_matrix(c: &mut Context, m: Box<[f64; 16]>) {
    *c.current_top() = Mat4::from_gl(*m).transpose();
}

/// glMultTransposeMatrix(m): m in row-major order (OpenGL 1.3).
#[allow(clippy::boxed_local)] // the op table stores the array boxed
pub(super) fn mult_transpose_matrix(c: &mut Context, m: Box<[f64; 16]>) {
    c.multiply(Mat4::from_gl(*m).transpose());
}

/// glRotate: a zero axis leaves the matrix as it is (Mesa's behaviour; the result is undefined).
pub(super) fn rotate(c: &mut Context, angle: f64, x: f64, y: f64, z: f64) {
    if let Ok(r) = d3::rotate_gl(angle, x, y, z) {
        if enums::finite(&[angle]) {
            c.multiply(r);
        }
    }
}

/// glTranslate.
pub(super) fn translate(c: &mut Context, x: f64, y: f64, z: f64) {
    c.multiply(d3::translate(vec3(x, y, z)));
}

/// glScale.
pub(super) fn scale(c: &mut Context, x: f64, y: f64, z: f64) {
    c.multiply(d3::scale(vec3(x, y, z)));
}

/// glPushMatrix: GL_STACK_OVERFLOW at the stack's depth.
pub(super) fn push_matrix(c: &mut Context) {
    let (k, top) = (c.matrix_mode, c.top(c.matrix_mode));
    if c.stack(k).len() >= k.max_depth() {
        return c.set_error(gl::STACK_OVERFLOW);
    }
    c.stack_mut(k).push(top);
}

/// glPopMatrix: GL_STACK_UNDERFLOW with one matrix left.
pub(super) fn pop_matrix(c: &mut Context) {
    let k = c.matrix_mode;
    if c.stack(k).len() <= 1 {
        return c.set_error(gl::STACK_UNDERFLOW);
    }
    c.stack_mut(k).pop();
}

/// glOrtho.
pub(super) fn ortho(c: &mut Context, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) {
    match view::gl::ortho(l, r, b, t, n, f) {
        Ok(m) => c.multiply(m),
        Err(_) => c.set_error(gl::INVALID_VALUE),
    }
}

/// glFrustum.
pub(super) fn frustum(c: &mut Context, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) {
    match view::gl::frustum(l, r, b, t, n, f) {
        Ok(m) => c.multiply(m),
        Err(_) => c.set_error(gl::INVALID_VALUE),
    }
}

/// glViewport: clamped to the implementation's maximum, as the specification allows.
pub(super) fn viewport(c: &mut Context, x: i32, y: i32, width: i32, height: i32) {
    if width < 0 || height < 0 {
        return c.set_error(gl::INVALID_VALUE);
    }
    c.viewport = pipeline::Rect {
        x,
        y,
        width: width.min(16384),
        height: height.min(16384),
    };
}

/// glDepthRange: both clamped to [0, 1].
pub(super) fn depth_range(c: &mut Context, near: f64, far: f64) {
    let f = |v: f64| if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) };
    c.depth_range = (f(near), f(far));
}

/// glClipPlane: p_eye = p_obj · M⁻¹ (OpenGL 1.5 §2.11); a singular modelview keeps the plane
/// as given (the result is undefined).
pub(super) fn clip_plane(c: &mut Context, plane: u32, equation: [f64; 4]) {
    let Some(k) = enums::clip_plane_index(plane) else {
        return c.set_error(gl::INVALID_ENUM);
    };
    let p = vec4(equation[0], equation[1], equation[2], equation[3]);
    c.clip_planes[k] = match c.top(MatrixStack::Modelview).inverse() {
        Some(inv) => inv.transpose() * p,
        None => p,
    };
}

impl Context {
    /// The top of the current matrix stack.
    fn current_top(&mut self) -> &mut Mat4 {
        self.stack_mut(self.matrix_mode)
            .last_mut()
            .expect("a matrix stack is never empty")
    }

    /// Multiplies the current matrix by `m` on the right (as every GL matrix call does).
    fn multiply(&mut self, m: Mat4) {
        let top = self.current_top();
        *top = *top * m;
    }
}
