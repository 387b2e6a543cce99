//! The pipeline's state: everything that decides what drawing means, as the OpenGL layer sets
//! it. The per-fragment work is chosen from it once per draw call (the fragment path is a
//! monomorphized function picked by [`crate::pipeline::fragment`]), never tested per pixel.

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
            line_width: 1.0,
            point_size: 1.0,
            line_stipple: None,
            line_smooth: false,
            point_smooth: false,
            polygon_stipple: None,
        }
    }
}
