//! Rasterization state (OpenGL 1.5 §3.3–3.5): point size, line width and stipple, polygon
//! facing, culling, polygon mode, offset and stipple, and glHint.

use super::enums;
use crate::gl::consts as gl;
use crate::gl::Context;
use crate::pipeline::{Face, PolygonMode, Winding};
use crate::raster::pattern::Stipple;
use crate::raster::style::LineStipple;

/// glPolygonStipple(mask).
#[allow(clippy::boxed_local)] // the op table stores the array boxed
pub(super) fn polygon_stipple(c: &mut Context, mask: Box<[u8; 128]>) {
    c.polygon_stipple = Stipple::from_gl_bytes(&mask[..]).expect("128 bytes");
}

/// glPolygonMode(face, mode).
pub(super) fn polygon_mode(c: &mut Context, face: u32, mode: u32) {
    let m = match mode {
        gl::POINT => PolygonMode::Point,
        gl::LINE => PolygonMode::Line,
        gl::FILL => PolygonMode::Fill,
        _ => return c.set_error(gl::INVALID_ENUM),
    };
    match enums::face(face) {
        Some(Face::Front) => c.polygon_mode[0] = m,
        Some(Face::Back) => c.polygon_mode[1] = m,
        Some(Face::FrontAndBack) => c.polygon_mode = [m; 2],
        None => c.set_error(gl::INVALID_ENUM),
    }
}

/// glFrontFace(mode).
pub(super) fn front_face(c: &mut Context, mode: u32) {
    match mode {
        gl::CCW => c.front_face = Winding::CounterClockwise,
        gl::CW => c.front_face = Winding::Clockwise,
        _ => c.set_error(gl::INVALID_ENUM),
    }
}

/// glCullFace(mode).
pub(super) fn cull_face(c: &mut Context, mode: u32) {
    match enums::face(mode) {
        Some(f) => c.cull_face = f,
        None => c.set_error(gl::INVALID_ENUM),
    }
}

/// glLineWidth: positive; clamped to 255.
pub(super) fn line_width(c: &mut Context, width: f32) {
    if width.is_nan() || width <= 0.0 {
        return c.set_error(gl::INVALID_VALUE);
    }
    c.line_width = width.min(255.0);
}

/// glPointSize: positive; clamped to 255.
pub(super) fn point_size(c: &mut Context, size: f32) {
    if size.is_nan() || size <= 0.0 {
        return c.set_error(gl::INVALID_VALUE);
    }
    c.point_size = size.min(255.0);
}

/// glLineStipple(factor, pattern).
pub(super) fn line_stipple(c: &mut Context, factor: i32, pattern: u16) {
    c.stipple = LineStipple::new(factor, pattern);
}

/// glPolygonOffset: NaN as 0.
pub(super) fn polygon_offset(c: &mut Context, factor: f32, units: f32) {
    let f = |v: f32| if v.is_nan() { 0.0 } else { v };
    c.polygon_offset = (f(factor), f(units));
}

/// glHint: checked and recorded; grafika always renders its nicest.
pub(super) fn hint(c: &mut Context, target: u32, mode: u32) {
    let targets = [
        gl::PERSPECTIVE_CORRECTION_HINT,
        gl::POINT_SMOOTH_HINT,
        gl::LINE_SMOOTH_HINT,
        gl::POLYGON_SMOOTH_HINT,
        gl::FOG_HINT,
        gl::GENERATE_MIPMAP_HINT,
    ];
    if !targets.contains(&target) || !matches!(mode, gl::DONT_CARE | gl::FASTEST | gl::NICEST) {
        c.set_error(gl::INVALID_ENUM);
    }
}
