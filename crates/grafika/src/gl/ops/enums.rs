//! GLenum values to and from the pipeline's enums, each with the set the specification allows.

use crate::gl::consts as gl;
use crate::gl::MAX_CLIP_PLANES;
use crate::pipeline::{BlendFactor, Compare, Face, Mode, StencilOp};

pub(crate) fn mode(m: u32) -> Option<Mode> {
    Some(match m {
        gl::POINTS => Mode::Points,
        gl::LINES => Mode::Lines,
        gl::LINE_LOOP => Mode::LineLoop,
        gl::LINE_STRIP => Mode::LineStrip,
        gl::TRIANGLES => Mode::Triangles,
        gl::TRIANGLE_STRIP => Mode::TriangleStrip,
        gl::TRIANGLE_FAN => Mode::TriangleFan,
        gl::QUADS => Mode::Quads,
        gl::QUAD_STRIP => Mode::QuadStrip,
        gl::POLYGON => Mode::Polygon,
        _ => return None,
    })
}

pub(crate) fn compare(f: u32) -> Option<Compare> {
    Some(match f {
        gl::NEVER => Compare::Never,
        gl::LESS => Compare::Less,
        gl::EQUAL => Compare::Equal,
        gl::LEQUAL => Compare::LessEqual,
        gl::GREATER => Compare::Greater,
        gl::NOTEQUAL => Compare::NotEqual,
        gl::GEQUAL => Compare::GreaterEqual,
        gl::ALWAYS => Compare::Always,
        _ => return None,
    })
}

/// The GLenum of a comparison.
pub(crate) fn compare_enum(c: Compare) -> u32 {
    match c {
        Compare::Never => gl::NEVER,
        Compare::Less => gl::LESS,
        Compare::Equal => gl::EQUAL,
        Compare::LessEqual => gl::LEQUAL,
        Compare::Greater => gl::GREATER,
        Compare::NotEqual => gl::NOTEQUAL,
        Compare::GreaterEqual => gl::GEQUAL,
        Compare::Always => gl::ALWAYS,
    }
}

pub(crate) fn stencil_op(op: u32) -> Option<StencilOp> {
    Some(match op {
        gl::KEEP => StencilOp::Keep,
        gl::ZERO => StencilOp::Zero,
        gl::REPLACE => StencilOp::Replace,
        gl::INCR => StencilOp::Incr,
        gl::DECR => StencilOp::Decr,
        gl::INVERT => StencilOp::Invert,
        gl::INCR_WRAP => StencilOp::IncrWrap,
        gl::DECR_WRAP => StencilOp::DecrWrap,
        _ => return None,
    })
}

/// The GLenum of a stencil operation.
pub(crate) fn stencil_op_enum(op: StencilOp) -> u32 {
    match op {
        StencilOp::Keep => gl::KEEP,
        StencilOp::Zero => gl::ZERO,
        StencilOp::Replace => gl::REPLACE,
        StencilOp::Incr => gl::INCR,
        StencilOp::Decr => gl::DECR,
        StencilOp::Invert => gl::INVERT,
        StencilOp::IncrWrap => gl::INCR_WRAP,
        StencilOp::DecrWrap => gl::DECR_WRAP,
    }
}

/// GL_CLIP_PLANEi → i.
pub(crate) fn clip_plane_index(plane: u32) -> Option<usize> {
    plane
        .checked_sub(gl::CLIP_PLANE0)
        .map(|k| k as usize)
        .filter(|&k| k < MAX_CLIP_PLANES)
}

pub(crate) fn face(f: u32) -> Option<Face> {
    Some(match f {
        gl::FRONT => Face::Front,
        gl::BACK => Face::Back,
        gl::FRONT_AND_BACK => Face::FrontAndBack,
        _ => return None,
    })
}

pub(crate) fn blend_factor(f: u32, source: bool) -> Option<BlendFactor> {
    Some(match f {
        gl::ZERO => BlendFactor::Zero,
        gl::ONE => BlendFactor::One,
        gl::SRC_COLOR if !source => BlendFactor::SrcColor,
        gl::ONE_MINUS_SRC_COLOR if !source => BlendFactor::OneMinusSrcColor,
        gl::DST_COLOR if source => BlendFactor::DstColor,
        gl::ONE_MINUS_DST_COLOR if source => BlendFactor::OneMinusDstColor,
        gl::SRC_ALPHA => BlendFactor::SrcAlpha,
        gl::ONE_MINUS_SRC_ALPHA => BlendFactor::OneMinusSrcAlpha,
        gl::DST_ALPHA => BlendFactor::DstAlpha,
        gl::ONE_MINUS_DST_ALPHA => BlendFactor::OneMinusDstAlpha,
        gl::SRC_ALPHA_SATURATE if source => BlendFactor::SrcAlphaSaturate,
        _ => return None,
    })
}

pub(crate) fn finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}
