//! GLenum values to and from the pipeline's enums, each with the set the specification allows.

use crate::gl::consts as gl;
use crate::gl::CLIP_PLANES;
use crate::pipeline::{BlendEquation, BlendFactor, Compare, Face, LogicOp, Mode, StencilOp};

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

/// The GLenum of a mode (glBegin's argument).
pub(crate) fn mode_enum(m: Mode) -> u32 {
    match m {
        Mode::Points => gl::POINTS,
        Mode::Lines => gl::LINES,
        Mode::LineLoop => gl::LINE_LOOP,
        Mode::LineStrip => gl::LINE_STRIP,
        Mode::Triangles => gl::TRIANGLES,
        Mode::TriangleStrip => gl::TRIANGLE_STRIP,
        Mode::TriangleFan => gl::TRIANGLE_FAN,
        Mode::Quads => gl::QUADS,
        Mode::QuadStrip => gl::QUAD_STRIP,
        Mode::Polygon => gl::POLYGON,
    }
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
        .filter(|&k| k < CLIP_PLANES)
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
        gl::CONSTANT_COLOR => BlendFactor::ConstantColor,
        gl::ONE_MINUS_CONSTANT_COLOR => BlendFactor::OneMinusConstantColor,
        gl::CONSTANT_ALPHA => BlendFactor::ConstantAlpha,
        gl::ONE_MINUS_CONSTANT_ALPHA => BlendFactor::OneMinusConstantAlpha,
        _ => return None,
    })
}

pub(crate) fn finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// The GLenum of a blend factor.
pub(crate) fn blend_factor_enum(f: BlendFactor) -> u32 {
    match f {
        BlendFactor::Zero => gl::ZERO,
        BlendFactor::One => gl::ONE,
        BlendFactor::SrcColor => gl::SRC_COLOR,
        BlendFactor::OneMinusSrcColor => gl::ONE_MINUS_SRC_COLOR,
        BlendFactor::DstColor => gl::DST_COLOR,
        BlendFactor::OneMinusDstColor => gl::ONE_MINUS_DST_COLOR,
        BlendFactor::SrcAlpha => gl::SRC_ALPHA,
        BlendFactor::OneMinusSrcAlpha => gl::ONE_MINUS_SRC_ALPHA,
        BlendFactor::DstAlpha => gl::DST_ALPHA,
        BlendFactor::OneMinusDstAlpha => gl::ONE_MINUS_DST_ALPHA,
        BlendFactor::SrcAlphaSaturate => gl::SRC_ALPHA_SATURATE,
        BlendFactor::ConstantColor => gl::CONSTANT_COLOR,
        BlendFactor::OneMinusConstantColor => gl::ONE_MINUS_CONSTANT_COLOR,
        BlendFactor::ConstantAlpha => gl::CONSTANT_ALPHA,
        BlendFactor::OneMinusConstantAlpha => gl::ONE_MINUS_CONSTANT_ALPHA,
    }
}

/// The five blend equations, with their GLenums.
const BLEND_EQUATIONS: [(u32, BlendEquation); 5] = [
    (gl::FUNC_ADD, BlendEquation::Add),
    (gl::FUNC_SUBTRACT, BlendEquation::Subtract),
    (gl::FUNC_REVERSE_SUBTRACT, BlendEquation::ReverseSubtract),
    (gl::MIN, BlendEquation::Min),
    (gl::MAX, BlendEquation::Max),
];

/// glBlendEquation's mode.
pub(crate) fn blend_equation(mode: u32) -> Option<BlendEquation> {
    BLEND_EQUATIONS.iter().find(|e| e.0 == mode).map(|e| e.1)
}

/// The GLenum of a blend equation.
pub(crate) fn blend_equation_enum(e: BlendEquation) -> u32 {
    BLEND_EQUATIONS
        .iter()
        .find(|x| x.1 == e)
        .map_or(gl::FUNC_ADD, |x| x.0)
}

/// The sixteen logic ops in GLenum order, GL_CLEAR (0x1500) to GL_SET (0x150F).
const LOGIC_OPS: [LogicOp; 16] = [
    LogicOp::Clear,
    LogicOp::And,
    LogicOp::AndReverse,
    LogicOp::Copy,
    LogicOp::AndInverted,
    LogicOp::Noop,
    LogicOp::Xor,
    LogicOp::Or,
    LogicOp::Nor,
    LogicOp::Equiv,
    LogicOp::Invert,
    LogicOp::OrReverse,
    LogicOp::CopyInverted,
    LogicOp::OrInverted,
    LogicOp::Nand,
    LogicOp::Set,
];

/// glLogicOp's opcode.
pub(crate) fn logic_op(opcode: u32) -> Option<LogicOp> {
    let k = opcode.checked_sub(gl::CLEAR)? as usize;
    LOGIC_OPS.get(k).copied()
}

/// The GLenum of a logic op.
pub(crate) fn logic_op_enum(op: LogicOp) -> u32 {
    gl::CLEAR + LOGIC_OPS.iter().position(|&o| o == op).unwrap_or(3) as u32
}
