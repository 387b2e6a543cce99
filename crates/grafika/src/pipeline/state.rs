//! The pipeline's state: everything that decides what drawing means, as the OpenGL layer sets
//! it. The per-fragment work is chosen from it once per draw call (the fragment path is a
//! monomorphized function picked by the `fragment` module), never tested per pixel.

use crate::light::{Light, LightModel, Material};
use crate::math::Mat4;
use crate::raster::style::LineStipple;

/// The ten primitive modes of glBegin.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Mode {
    /// GL_POINTS
    Points,
    /// GL_LINES
    Lines,
    /// GL_LINE_STRIP
    LineStrip,
    /// GL_LINE_LOOP
    LineLoop,
    /// GL_TRIANGLES
    Triangles,
    /// GL_TRIANGLE_STRIP
    TriangleStrip,
    /// GL_TRIANGLE_FAN
    TriangleFan,
    /// GL_QUADS
    Quads,
    /// GL_QUAD_STRIP
    QuadStrip,
    /// GL_POLYGON
    Polygon,
}

/// Which diagonal splits a GL_QUADS quad v0 v1 v2 v3 into two triangles. The specification
/// leaves it open; Mesa's llvmpipe splits immediate-mode and vertex-array quads along v0–v2,
/// and quads it compiled into a display list (as softpipe splits every quad) along v1–v3.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum QuadSplit {
    /// Triangles v0 v1 v2 and v0 v2 v3 (the default).
    #[default]
    V0V2,
    /// Triangles v0 v1 v3 and v1 v2 v3.
    V1V3,
}

/// The eight depth (and alpha/stencil) comparison functions.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Compare {
    /// GL_NEVER
    Never,
    /// GL_LESS (the default)
    #[default]
    Less,
    /// GL_EQUAL
    Equal,
    /// GL_LEQUAL
    LessEqual,
    /// GL_GREATER
    Greater,
    /// GL_NOTEQUAL
    NotEqual,
    /// GL_GEQUAL
    GreaterEqual,
    /// GL_ALWAYS
    Always,
}

impl Compare {
    /// Whether `incoming` passes against `stored`.
    #[inline]
    pub fn passes(self, incoming: f32, stored: f32) -> bool {
        match self {
            Compare::Never => false,
            Compare::Less => incoming < stored,
            Compare::Equal => incoming == stored,
            Compare::LessEqual => incoming <= stored,
            Compare::Greater => incoming > stored,
            Compare::NotEqual => incoming != stored,
            Compare::GreaterEqual => incoming >= stored,
            Compare::Always => true,
        }
    }
}

/// Which faces.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Face {
    /// GL_FRONT
    Front,
    /// GL_BACK
    Back,
    /// GL_FRONT_AND_BACK
    FrontAndBack,
}

/// Which winding is front-facing (in window coordinates, y up).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Winding {
    /// GL_CCW (the default)
    #[default]
    CounterClockwise,
    /// GL_CW
    Clockwise,
}

/// How a polygon face is drawn (glPolygonMode).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum PolygonMode {
    /// GL_POINT: its vertices.
    Point,
    /// GL_LINE: its boundary edges.
    Line,
    /// GL_FILL (the default).
    #[default]
    Fill,
}

/// How colours vary across a primitive.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Shading {
    /// Constant (GL_FLAT): the provoking vertex's colour.
    Flat,
    /// Gouraud (GL_SMOOTH, the default): colours computed per vertex, interpolated.
    #[default]
    Gouraud,
    /// Phong: normals interpolated and lit per pixel (lighting must be on).
    Phong,
}

/// glBlendFunc's factors.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BlendFactor {
    /// GL_ZERO
    Zero,
    /// GL_ONE
    One,
    /// GL_SRC_COLOR
    SrcColor,
    /// GL_ONE_MINUS_SRC_COLOR
    OneMinusSrcColor,
    /// GL_DST_COLOR
    DstColor,
    /// GL_ONE_MINUS_DST_COLOR
    OneMinusDstColor,
    /// GL_SRC_ALPHA
    SrcAlpha,
    /// GL_ONE_MINUS_SRC_ALPHA
    OneMinusSrcAlpha,
    /// GL_DST_ALPHA
    DstAlpha,
    /// GL_ONE_MINUS_DST_ALPHA
    OneMinusDstAlpha,
    /// GL_SRC_ALPHA_SATURATE
    SrcAlphaSaturate,
    /// GL_CONSTANT_COLOR: glBlendColor's colour.
    ConstantColor,
    /// GL_ONE_MINUS_CONSTANT_COLOR
    OneMinusConstantColor,
    /// GL_CONSTANT_ALPHA
    ConstantAlpha,
    /// GL_ONE_MINUS_CONSTANT_ALPHA
    OneMinusConstantAlpha,
}

/// glBlendEquation: how the weighted source S·s and destination D·d combine.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum BlendEquation {
    /// GL_FUNC_ADD (the default): S·s + D·d.
    #[default]
    Add,
    /// GL_FUNC_SUBTRACT: S·s − D·d.
    Subtract,
    /// GL_FUNC_REVERSE_SUBTRACT: D·d − S·s.
    ReverseSubtract,
    /// GL_MIN: min(s, d), the factors unused.
    Min,
    /// GL_MAX: max(s, d), the factors unused.
    Max,
}

/// glLogicOp's sixteen operations on the source s and destination d bits (OpenGL 1.5 §4.1.10).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum LogicOp {
    /// GL_CLEAR: 0.
    Clear,
    /// GL_AND: s ∧ d.
    And,
    /// GL_AND_REVERSE: s ∧ ¬d.
    AndReverse,
    /// GL_COPY (the default): s.
    #[default]
    Copy,
    /// GL_AND_INVERTED: ¬s ∧ d.
    AndInverted,
    /// GL_NOOP: d.
    Noop,
    /// GL_XOR: s xor d.
    Xor,
    /// GL_OR: s ∨ d.
    Or,
    /// GL_NOR: ¬(s ∨ d).
    Nor,
    /// GL_EQUIV: ¬(s xor d).
    Equiv,
    /// GL_INVERT: ¬d.
    Invert,
    /// GL_OR_REVERSE: s ∨ ¬d.
    OrReverse,
    /// GL_COPY_INVERTED: ¬s.
    CopyInverted,
    /// GL_OR_INVERTED: ¬s ∨ d.
    OrInverted,
    /// GL_NAND: ¬(s ∧ d).
    Nand,
    /// GL_SET: all ones.
    Set,
}

impl LogicOp {
    /// The operation on one byte of source and destination.
    #[inline]
    pub fn apply(self, s: u8, d: u8) -> u8 {
        match self {
            LogicOp::Clear => 0,
            LogicOp::And => s & d,
            LogicOp::AndReverse => s & !d,
            LogicOp::Copy => s,
            LogicOp::AndInverted => !s & d,
            LogicOp::Noop => d,
            LogicOp::Xor => s ^ d,
            LogicOp::Or => s | d,
            LogicOp::Nor => !(s | d),
            LogicOp::Equiv => !(s ^ d),
            LogicOp::Invert => !d,
            LogicOp::OrReverse => s | !d,
            LogicOp::CopyInverted => !s,
            LogicOp::OrInverted => !s | d,
            LogicOp::Nand => !(s & d),
            LogicOp::Set => 0xFF,
        }
    }
}

/// How normals are renormalized after the modelview (GL_NORMALIZE, GL_RESCALE_NORMAL).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum NormalFix {
    /// Neither: normals are used as transformed.
    #[default]
    None,
    /// GL_RESCALE_NORMAL: scaled by the factor that undoes a uniform scale in the modelview.
    Rescale,
    /// GL_NORMALIZE: made unit length.
    Normalize,
}

/// A pixel rectangle (viewport, scissor): x, y of the bottom-left corner, width, height.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Rect {
    /// Left.
    pub x: i32,
    /// Bottom.
    pub y: i32,
    /// Width.
    pub width: i32,
    /// Height.
    pub height: i32,
}

/// Lights, materials and the light model.
#[derive(Clone, Debug, PartialEq)]
pub struct LightingState {
    /// The enabled lights (at most 8), positions in eye coordinates.
    pub lights: Vec<Light>,
    /// The front material.
    pub front: Material,
    /// The back material (two-sided lighting).
    pub back: Material,
    /// The light model.
    pub model: LightModel,
    /// glColorMaterial: the vertex colour replaces these material colours, or `None`.
    pub color_material: Option<ColorMaterial>,
    /// glColorMaterial's face: whose material the vertex colour replaces.
    pub color_material_face: Face,
}

impl LightingState {
    /// The colour-material replacement for the front (`back` false) or back material.
    pub fn color_material_for(&self, back: bool) -> Option<ColorMaterial> {
        self.color_material
            .filter(|_| match self.color_material_face {
                Face::Front => !back,
                Face::Back => back,
                Face::FrontAndBack => true,
            })
    }
}

/// Which material colours glColorMaterial replaces.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ColorMaterial {
    /// GL_AMBIENT
    Ambient,
    /// GL_DIFFUSE
    Diffuse,
    /// GL_SPECULAR
    Specular,
    /// GL_EMISSION
    Emission,
    /// GL_AMBIENT_AND_DIFFUSE (the default mode)
    AmbientAndDiffuse,
}

/// glFog's equation for the fog factor f of a fragment at fog coordinate c = |z_eye|.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum FogMode {
    /// GL_LINEAR: f = (end − c)/(end − start).
    Linear,
    /// GL_EXP (the default): f = e^(−density·c).
    #[default]
    Exp,
    /// GL_EXP2: f = e^(−(density·c)²).
    Exp2,
}

/// Fog (OpenGL 1.5 §3.10): the fragment's colour becomes f·C + (1 − f)·C_fog, alpha unchanged.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fog {
    /// The equation.
    pub mode: FogMode,
    /// GL_FOG_DENSITY.
    pub density: f32,
    /// GL_FOG_START.
    pub start: f32,
    /// GL_FOG_END.
    pub end: f32,
    /// GL_FOG_COLOR, clamped to [0, 1].
    pub color: [f32; 4],
}

impl Fog {
    /// The fog factor at fog coordinate `c`, clamped to [0, 1].
    #[inline]
    pub fn factor(&self, c: f32) -> f32 {
        let f = match self.mode {
            FogMode::Linear => {
                let span = self.end - self.start;
                if span == 0.0 {
                    // Undefined by the specification; Mesa's 1/0 makes the step at start.
                    if c < self.end {
                        1.0
                    } else {
                        0.0
                    }
                } else {
                    (self.end - c) / span
                }
            }
            FogMode::Exp => (-self.density * c).exp(),
            FogMode::Exp2 => {
                let d = self.density * c;
                (-d * d).exp()
            }
        };
        if f.is_nan() {
            0.0
        } else {
            f.clamp(0.0, 1.0)
        }
    }

    /// The colour `c` fogged at fog coordinate `coord`.
    #[inline]
    pub fn apply(&self, c: [f32; 4], coord: f32) -> [f32; 4] {
        Fog::mix(c, self.color, self.factor(coord))
    }

    /// f·C + (1 − f)·C_fog for the colour channels; alpha unchanged.
    #[inline]
    pub fn mix(c: [f32; 4], fog: [f32; 4], f: f32) -> [f32; 4] {
        [
            f * c[0] + (1.0 - f) * fog[0],
            f * c[1] + (1.0 - f) * fog[1],
            f * c[2] + (1.0 - f) * fog[2],
            c[3],
        ]
    }
}

/// What glStencilOp does to the stored stencil value.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum StencilOp {
    /// GL_KEEP (the default).
    #[default]
    Keep,
    /// GL_ZERO.
    Zero,
    /// GL_REPLACE: the reference value.
    Replace,
    /// GL_INCR, saturating at 255.
    Incr,
    /// GL_DECR, saturating at 0.
    Decr,
    /// GL_INVERT: bitwise.
    Invert,
    /// GL_INCR_WRAP.
    IncrWrap,
    /// GL_DECR_WRAP.
    DecrWrap,
}

/// The stencil test and its updates (OpenGL 1.5 §4.1.5) on an 8-bit stencil buffer.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Stencil {
    /// glStencilFunc's comparison of (reference & mask) with (stored & mask).
    pub func: Compare,
    /// The reference value, clamped to [0, 255].
    pub reference: u8,
    /// glStencilFunc's mask.
    pub value_mask: u8,
    /// glStencilOp: when the stencil test fails.
    pub fail: StencilOp,
    /// … when the stencil test passes and the depth test fails.
    pub depth_fail: StencilOp,
    /// … when both pass (or the depth test is off).
    pub pass: StencilOp,
    /// glStencilMask: the bits that may be written.
    pub write_mask: u8,
}

impl Stencil {
    /// Whether the stored value `s` passes.
    #[inline]
    pub fn passes(&self, s: u8) -> bool {
        let (r, s) = (self.reference & self.value_mask, s & self.value_mask);
        self.func.passes(f32::from(r), f32::from(s))
    }

    /// The new stored value after `op` on `s`, through the write mask.
    #[inline]
    pub fn update(&self, op: StencilOp, s: u8) -> u8 {
        let v = match op {
            StencilOp::Keep => return s,
            StencilOp::Zero => 0,
            StencilOp::Replace => self.reference,
            StencilOp::Incr => s.saturating_add(1),
            StencilOp::Decr => s.saturating_sub(1),
            StencilOp::Invert => !s,
            StencilOp::IncrWrap => s.wrapping_add(1),
            StencilOp::DecrWrap => s.wrapping_sub(1),
        };
        (s & !self.write_mask) | (v & self.write_mask)
    }
}

/// glPolygonOffset and the modes it is enabled for: a polygon's window depths move by
/// factor·m + units·r, m its largest depth slope, r the smallest resolvable depth difference.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PolygonOffset {
    /// The slope factor.
    pub factor: f32,
    /// The constant, in units of r.
    pub units: f32,
    /// GL_POLYGON_OFFSET_POINT, _LINE, _FILL: for polygons drawn as points, lines, filled.
    pub point: bool,
    /// See `point`.
    pub line: bool,
    /// See `point`.
    pub fill: bool,
}

/// The smallest resolvable difference of window depth: one step of a 24-bit depth buffer (what
/// Mesa's visuals have; the f32 buffer here resolves at least that much).
pub const DEPTH_RESOLUTION: f64 = 1.0 / 16_777_215.0;

impl PolygonOffset {
    /// The offset for a polygon whose depth slopes are `dzdx`, `dzdy`, if it is drawn as `mode`.
    pub fn offset(&self, mode: PolygonMode, dzdx: f64, dzdy: f64) -> f64 {
        let on = match mode {
            PolygonMode::Point => self.point,
            PolygonMode::Line => self.line,
            PolygonMode::Fill => self.fill,
        };
        if !on {
            return 0.0;
        }
        let m = dzdx.abs().max(dzdy.abs());
        let o = f64::from(self.factor) * m + f64::from(self.units) * DEPTH_RESOLUTION;
        if o.is_finite() {
            o
        } else {
            0.0
        }
    }
}

/// Everything that decides what a draw call does.
#[derive(Clone, Debug, PartialEq)]
pub struct State {
    /// Eye from object.
    pub modelview: Mat4,
    /// Clip from eye.
    pub projection: Mat4,
    /// The viewport.
    pub viewport: Rect,
    /// glDepthRange (n, f), clamped to [0, 1].
    pub depth_range: (f64, f64),
    /// The alpha test (glAlphaFunc: comparison and reference in [0, 1]), if enabled.
    pub alpha_test: Option<(Compare, f32)>,
    /// The depth test, if enabled.
    pub depth_test: Option<Compare>,
    /// glDepthMask.
    pub depth_write: bool,
    /// Back-face culling, if enabled.
    pub cull: Option<Face>,
    /// glFrontFace.
    pub front_face: Winding,
    /// glPolygonMode for front and back faces.
    pub polygon_mode: [PolygonMode; 2],
    /// glShadeModel (plus Phong).
    pub shading: Shading,
    /// Lighting, if enabled.
    pub lighting: Option<LightingState>,
    /// Normal renormalization.
    pub normal_fix: NormalFix,
    /// The scissor box, if enabled.
    pub scissor: Option<Rect>,
    /// glBlendFunc (source, destination), if blending is enabled.
    pub blend: Option<(BlendFactor, BlendFactor)>,
    /// glBlendEquation (used when blending is enabled).
    pub blend_equation: BlendEquation,
    /// glBlendColor, clamped to [0, 1]: the constant colour of the CONSTANT factors.
    pub blend_color: [f32; 4],
    /// glLogicOp, if GL_COLOR_LOGIC_OP is enabled (it then replaces blending).
    pub logic_op: Option<LogicOp>,
    /// glColorMask: which of red, green, blue, alpha are written.
    pub color_mask: [bool; 4],
    /// glLineWidth.
    pub line_width: f32,
    /// glPointSize.
    pub point_size: f32,
    /// glLineStipple, if enabled.
    pub line_stipple: Option<LineStipple>,
    /// GL_LINE_SMOOTH.
    pub line_smooth: bool,
    /// GL_POINT_SMOOTH.
    pub point_smooth: bool,
    /// glPolygonStipple, if GL_POLYGON_STIPPLE is enabled: filled polygons keep only the
    /// fragments whose window position passes the 32 × 32 mask.
    pub polygon_stipple: Option<crate::raster::pattern::Stipple>,
    /// Fog, if GL_FOG is enabled.
    pub fog: Option<Fog>,
    /// The stencil test, if GL_STENCIL_TEST is enabled.
    pub stencil: Option<Stencil>,
    /// Polygon offset, if any of its three modes is enabled.
    pub polygon_offset: Option<PolygonOffset>,
    /// The enabled user clip planes (glClipPlane) in eye coordinates: a point e is kept where
    /// p · e ≥ 0 for every p.
    pub clip_planes: Vec<crate::math::Vec4>,
    /// How GL_QUADS are split.
    pub quad_split: QuadSplit,
    /// The texture units: `None` where texturing is disabled.
    pub texture_units: [Option<super::TextureUnit>; super::MAX_TEXTURE_UNITS],
}

impl State {
    /// OpenGL's initial state for a `width` × `height` window.
    pub fn new(width: i32, height: i32) -> State {
        State {
            modelview: Mat4::identity(),
            projection: Mat4::identity(),
            viewport: Rect {
                x: 0,
                y: 0,
                width,
                height,
            },
            depth_range: (0.0, 1.0),
            depth_test: None,
            depth_write: true,
            alpha_test: None,
            cull: None,
            front_face: Winding::CounterClockwise,
            polygon_mode: [PolygonMode::Fill; 2],
            shading: Shading::Gouraud,
            lighting: None,
            normal_fix: NormalFix::None,
            scissor: None,
            blend: None,
            blend_equation: BlendEquation::Add,
            blend_color: [0.0; 4],
            logic_op: None,
            color_mask: [true; 4],
            line_width: 1.0,
            point_size: 1.0,
            line_stipple: None,
            line_smooth: false,
            point_smooth: false,
            polygon_stipple: None,
            fog: None,
            stencil: None,
            polygon_offset: None,
            clip_planes: Vec::new(),
            quad_split: QuadSplit::V0V2,
            texture_units: Default::default(),
        }
    }
}
