//! Per-fragment state (OpenGL 1.5 §3.10, §4.1): fog, the scissor, alpha, stencil and depth
//! tests, blending.

use super::enums;
use crate::gl::consts as gl;
use crate::gl::Context;
use crate::pipeline::{self, FogMode};

/// glScissor(x, y, width, height).
pub(super) fn scissor(c: &mut Context, x: i32, y: i32, width: i32, height: i32) {
    if width < 0 || height < 0 {
        return c.set_error(gl::INVALID_VALUE);
    }
    c.scissor_box = pipeline::Rect {
        x,
        y,
        width,
        height,
    };
}

/// glAlphaFunc: the reference clamped to [0, 1].
pub(super) fn alpha_func(c: &mut Context, func: u32, reference: f32) {
    match enums::compare(func) {
        Some(f) => {
            let r = if reference.is_nan() {
                0.0
            } else {
                reference.clamp(0.0, 1.0)
            };
            c.alpha_func = (f, r);
        }
        None => c.set_error(gl::INVALID_ENUM),
    }
}

/// glStencilFunc(func, ref, mask): the reference clamped to the 8 bits there are.
pub(super) fn stencil_func(c: &mut Context, func: u32, reference: i32, mask: u32) {
    match enums::compare(func) {
        Some(f) => {
            c.stencil.func = f;
            c.stencil.reference = reference.clamp(0, 255) as u8;
            c.stencil.value_mask = (mask & 0xFF) as u8;
        }
        None => c.set_error(gl::INVALID_ENUM),
    }
}

/// glStencilOp(sfail, dpfail, dppass).
pub(super) fn stencil_op(c: &mut Context, fail: u32, depth_fail: u32, pass: u32) {
    match (
        enums::stencil_op(fail),
        enums::stencil_op(depth_fail),
        enums::stencil_op(pass),
    ) {
        (Some(f), Some(d), Some(p)) => {
            c.stencil.fail = f;
            c.stencil.depth_fail = d;
            c.stencil.pass = p;
        }
        _ => c.set_error(gl::INVALID_ENUM),
    }
}

/// glDepthFunc(func).
pub(super) fn depth_func(c: &mut Context, func: u32) {
    match enums::compare(func) {
        Some(f) => c.depth_func = f,
        None => c.set_error(gl::INVALID_ENUM),
    }
}

/// glBlendFunc(sfactor, dfactor).
pub(super) fn blend_func(c: &mut Context, src: u32, dst: u32) {
    match (
        enums::blend_factor(src, true),
        enums::blend_factor(dst, false),
    ) {
        (Some(s), Some(d)) => c.blend_func = (s, d),
        _ => c.set_error(gl::INVALID_ENUM),
    }
}

/// glFog: the specification's errors, then the parameter.
pub(super) fn fog(c: &mut Context, pname: u32, p: [f32; 4]) {
    match pname {
        gl::FOG_MODE => {
            c.fog.mode = match p[0] {
                m if m == gl::LINEAR as f32 => FogMode::Linear,
                m if m == gl::EXP as f32 => FogMode::Exp,
                m if m == gl::EXP2 as f32 => FogMode::Exp2,
                _ => return c.set_error(gl::INVALID_ENUM),
            }
        }
        gl::FOG_DENSITY if p[0].is_nan() || p[0] < 0.0 => c.set_error(gl::INVALID_VALUE),
        gl::FOG_DENSITY => c.fog.density = p[0],
        gl::FOG_START | gl::FOG_END if !p[0].is_finite() => c.set_error(gl::INVALID_VALUE),
        gl::FOG_START => c.fog.start = p[0],
        gl::FOG_END => c.fog.end = p[0],
        gl::FOG_COLOR => c.fog.color = p.map(|v| if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) }),
        _ => c.set_error(gl::INVALID_ENUM),
    }
}

/// glLogicOp(opcode): used while GL_COLOR_LOGIC_OP is on.
pub(super) fn logic_op(c: &mut Context, opcode: u32) {
    match enums::logic_op(opcode) {
        Some(op) => c.logic_op = op,
        None => c.set_error(gl::INVALID_ENUM),
    }
}

/// glBlendColor: clamped to [0, 1], NaN as 0.
pub(super) fn blend_color(c: &mut Context, r: f32, g: f32, b: f32, a: f32) {
    c.blend_color = [r, g, b, a].map(|v| if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) });
}

/// glBlendEquation(mode).
pub(super) fn blend_equation(c: &mut Context, mode: u32) {
    match enums::blend_equation(mode) {
        Some(e) => c.blend_equation = e,
        None => c.set_error(gl::INVALID_ENUM),
    }
}

/// glSampleCoverage(value, invert): the value clamped to [0, 1] and kept; without sample
/// buffers (GL_SAMPLE_BUFFERS is 0) multisampling does nothing (OpenGL 1.3 §3.2.1).
pub(super) fn sample_coverage(c: &mut Context, value: f32, invert: bool) {
    let v = if value.is_nan() {
        0.0
    } else {
        value.clamp(0.0, 1.0)
    };
    c.sample_coverage = (v, invert);
}
