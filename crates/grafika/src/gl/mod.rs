//! An OpenGL 1.x state machine over [`crate::pipeline`], with Rust naming.
//!
//! Every GL call is one entry of the op table ([`ops`]: the [`Op`] enum and [`TABLE`]): its
//! OpenGL name, its arguments, the [`Context`] method that issues it, its handler and its flags.
//! Issuing a call goes through one place, [`Context::call`], which records the op into the
//! display list being compiled or executes it, as the entry's flags say; the C ABI and the
//! support matrix (`docs/gl-support.md`) come from the same table.
//!
//! Enumerants are the standard `GLenum` values ([`consts`]), so a bad one is caught here and sets
//! GL_INVALID_ENUM, as the specification says; a rejected call changes no state. The first error
//! is kept until [`Context::get_error`] returns it.

pub mod arrays;
mod buffers;
mod color_buffers;
pub mod consts;
pub mod forms;
pub mod glu;
pub mod glu_consts;
mod glu_mipmap;
pub mod nurbs;
pub mod ops;
pub mod quadric;
mod query;
pub mod tess;
pub use query::EXTENSION_NAMES;
mod texturing;

use std::collections::HashMap;

pub use ops::{Map2Call, Op, OpInfo, TexImage, TexSubImage, TABLE};

use crate::light::{Light, LightModel, Material, Rgba};
use crate::math::{vec3, Mat4, Vec3};
use crate::pipeline::{self, Framebuffer, LightingState, Mode, NormalFix, Vertex};

pub use consts as gl;
/// The enumerants are also reachable as `grafika::gl::COLOR_BUFFER_BIT` and the like.
pub use consts::*;

/// The three matrix stacks glMatrixMode chooses between.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum MatrixStack {
    /// GL_MODELVIEW: eye from object.
    Modelview,
    /// GL_PROJECTION: clip from eye.
    Projection,
    /// GL_TEXTURE.
    Texture,
}

impl MatrixStack {
    /// The three, in glMatrixMode's enum order.
    pub const ALL: [MatrixStack; 3] = [
        MatrixStack::Modelview,
        MatrixStack::Projection,
        MatrixStack::Texture,
    ];

    /// The stack's glMatrixMode enum.
    pub fn gl_enum(self) -> u32 {
        [consts::MODELVIEW, consts::PROJECTION, consts::TEXTURE][self as usize]
    }

    /// How deep the stack goes (the specification's minimums are 32, 2 and 2).
    pub fn max_depth(self) -> usize {
        [32, 2, 2][self as usize]
    }
}

/// A matrix stack: never empty, at most its maximum depth.
#[derive(Clone, Debug, PartialEq)]
struct Stack(pub(crate) Vec<Mat4>);
/// How many lights there are (GL_MAX_LIGHTS).
pub const LIGHTS: usize = 8;
/// How many user clip planes there are (GL_MAX_CLIP_PLANES).
pub const CLIP_PLANES: usize = 6;

/// Flags set by glEnable.
#[derive(Clone, Debug, Default, PartialEq)]
struct Caps {
    depth_test: bool,
    cull_face: bool,
    lighting: bool,
    lights: [bool; LIGHTS],
    blend: bool,
    alpha_test: bool,
    scissor: bool,
    line_stipple: bool,
    polygon_stipple: bool,
    line_smooth: bool,
    point_smooth: bool,
    normalize: bool,
    rescale_normal: bool,
    color_material: bool,
    fog: bool,
    clip_planes: [bool; CLIP_PLANES],
    offset_point: bool,
    offset_line: bool,
    offset_fill: bool,
    stencil_test: bool,
    /// GL_DITHER (on initially): accepted, and without effect on 8-bit channels.
    dither: bool,
    /// GL_COLOR_LOGIC_OP.
    color_logic_op: bool,
    /// GL_INDEX_LOGIC_OP: accepted, and without effect in RGBA mode.
    index_logic_op: bool,
    /// GL_MULTISAMPLE (on initially), GL_SAMPLE_ALPHA_TO_COVERAGE, GL_SAMPLE_ALPHA_TO_ONE,
    /// GL_SAMPLE_COVERAGE: accepted, and without effect (there are no sample buffers).
    multisample: bool,
    sample_alpha_to_coverage: bool,
    sample_alpha_to_one: bool,
    sample_coverage: bool,
}

/// A display list being compiled.
#[derive(Clone, Debug)]
struct Compiling {
    list: u32,
    execute: bool,
    ops: Vec<Op>,
    /// The ranges of `ops` that glDrawArrays and glDrawElements recorded (each glBegin, the
    /// elements, glEnd): called inside glBegin/glEnd such a draw is refused as a whole.
    draws: Vec<std::ops::Range<usize>>,
}

/// An OpenGL context with its framebuffer.
#[derive(Clone, Debug)]
pub struct Context {
    fb: Framebuffer,
    /// The colour buffer beside `fb.color` of a double-buffered context, and glReadBuffer.
    colors: color_buffers::ColorBuffers,
    width: i32,
    height: i32,
    caps: Caps,
    /// The modelview and projection stacks (each texture unit has its texture stack).
    stacks: [Stack; 2],
    matrix_mode: MatrixStack,
    color: Rgba,
    normal: Vec3,
    edge_flag: bool,
    polygon_stipple: crate::raster::pattern::Stipple,
    viewport: pipeline::Rect,
    /// glDepthRange (n, f), clamped to [0, 1].
    depth_range: (f64, f64),
    /// glDepthMask.
    depth_write: bool,
    front_face: pipeline::Winding,
    /// glPolygonMode for front and back faces.
    polygon_mode: [pipeline::PolygonMode; 2],
    shading: pipeline::Shading,
    blend_equation: pipeline::BlendEquation,
    /// glBlendColor, clamped to [0, 1].
    blend_color: [f32; 4],
    /// glColorMask: red, green, blue, alpha.
    color_mask: [bool; 4],
    line_width: f32,
    point_size: f32,
    begin: Option<Mode>,
    vertices: Vec<Vertex>,
    error: u32,
    clear_color: Rgba,
    clear_depth: f64,
    depth_func: crate::pipeline::Compare,
    alpha_func: (crate::pipeline::Compare, f32),
    cull_face: crate::pipeline::Face,
    blend_func: (crate::pipeline::BlendFactor, crate::pipeline::BlendFactor),
    scissor_box: crate::pipeline::Rect,
    stipple: crate::raster::style::LineStipple,
    lights: [Light; LIGHTS],
    materials: [Material; 2],
    light_model: LightModel,
    color_material_mode: crate::pipeline::ColorMaterial,
    color_material_face: crate::pipeline::Face,
    /// glLogicOp's operation.
    logic_op: crate::pipeline::LogicOp,
    /// glDrawBuffer's buffer (`color_buffers` places it in `fb.color`).
    draw_buffer: u32,
    /// glIndexMask (no effect in RGBA mode; kept for glGet).
    index_mask: u32,
    /// Whether glColor was called since glBegin: only then does colour material follow the
    /// vertices' colours; otherwise the material, which tracks the current colour, serves.
    color_in_begin: bool,
    /// Per face, the material colours glMaterial set since the last draw or colour-material
    /// copy ([`lighting::MaterialBits`]): a colour-material copy skips them, as Mesa does.
    material_pending: [u8; 2],
    /// Whether the primitive being specified was begun by a display list (its quads are then
    /// split as Mesa splits the quads it compiled).
    begun_in_list: bool,
    /// The materials of the primitive being specified when glMaterial changed them between
    /// glBegin and glEnd: (the first vertex they light, front and back), the ones of glBegin
    /// first; empty when nothing changed.
    begin_materials: Vec<(usize, [Material; 2])>,
    /// The pipeline's derived state for the current GL state and the (colour in glBegin, begun
    /// in a list) flags it was made with; discarded by every call that changes the state.
    derived: Option<((bool, bool), std::sync::Arc<pipeline::Derived>)>,
    /// Tests: derive the state at every draw, to check the kept one is always right.
    #[cfg(test)]
    derive_every_draw: bool,
    lists: HashMap<u32, std::sync::Arc<ops::lists::List>>,
    compiling: Option<Compiling>,
    next_list: u32,
    list_depth: u32,
    presented: u64,
    /// The current raster position (window x, y, depth) and colour; `None` when invalid.
    raster: Option<RasterPos>,
    list_base: u32,
    zoom: (f32, f32),
    /// glPixelTransfer and glPixelMap.
    transfer: crate::pixels::Transfer,
    /// glPixelStore's unpacking settings (GL_UNPACK_*).
    unpack: crate::pixels::Store,
    /// glPixelStore's packing settings (GL_PACK_*; glReadPixels honours the alignment).
    pack: crate::pixels::Store,
    fog: crate::pipeline::Fog,
    /// The user clip planes in eye coordinates.
    clip_planes: [crate::math::Vec4; CLIP_PLANES],
    polygon_offset: (f32, f32),
    stencil: crate::pipeline::Stencil,
    clear_stencil: u8,
    /// glClearAccum's value.
    clear_accum: [f32; 4],
    /// The accumulation buffer, RGBA per pixel in [−1, 1], rows bottom first; empty until
    /// glAccum or glClear first uses it.
    accum: Vec<[f32; 4]>,
    /// glPushAttrib's stack.
    attrib_stack: Vec<ops::attrib::Saved>,
    /// glPushClientAttrib's stack.
    client_attrib_stack: Vec<ops::attrib::SavedClient>,
    /// The client arrays (glVertexPointer, glEnableClientState …).
    client: arrays::ClientState,
    /// The buffer objects (GL_ARB_vertex_buffer_object).
    buffers: buffers::Buffers,
    /// Texture objects and units.
    tex: texturing::Textures,
    /// The evaluators' maps, enables and grids.
    eval: ops::eval::Evaluators,
    /// glSampleCoverage (value, invert): kept for glGet; without sample buffers it does
    /// nothing.
    sample_coverage: (f32, bool),
    /// glIndex and glClearIndex: colour-index state, kept for glGet (no effect in RGBA mode).
    index: f32,
    clear_index: f32,
    /// glRenderMode: GL_RENDER or GL_SELECT.
    render_mode: u32,
    /// Selection's buffer, name stack and pending hit.
    select: ops::select::Selection,
    feedback: ops::feedback::Feedback,
}

/// A valid raster position.
#[derive(Clone, Copy, Debug, PartialEq)]
struct RasterPos {
    x: f64,
    y: f64,
    z: f64,
    color: [f32; 4],
    /// GL_CURRENT_RASTER_TEXTURE_COORDS: each texture unit's coordinates.
    tex: [[f32; 4]; pipeline::MAX_TEXTURE_UNITS],
    /// GL_CURRENT_RASTER_DISTANCE: the fog coordinate of the fragments drawn from here.
    distance: f64,
}

impl Context {
    /// A context with a `width` × `height` framebuffer in OpenGL's initial state. Errors for an
    /// empty or huge size.
    pub fn new(width: u32, height: u32) -> crate::Result<Context> {
        let fb = Framebuffer::new(width, height)?;
        let (w, h) = (width as i32, height as i32);
        Ok(Context {
            fb,
            colors: color_buffers::ColorBuffers::new(false),
            width: w,
            height: h,
            caps: Caps {
                dither: true,
                multisample: true,
                ..Caps::default()
            },
            stacks: std::array::from_fn(|_| Stack(vec![Mat4::identity()])),
            matrix_mode: MatrixStack::Modelview,
            color: [1.0; 4],
            normal: vec3(0.0, 0.0, 1.0),
            edge_flag: true,
            polygon_stipple: crate::raster::pattern::Stipple::from_gl_bytes(&[0xFF; 128])
                .expect("128 bytes"),
            viewport: pipeline::Rect {
                x: 0,
                y: 0,
                width: w,
                height: h,
            },
            depth_range: (0.0, 1.0),
            depth_write: true,
            front_face: pipeline::Winding::CounterClockwise,
            polygon_mode: [pipeline::PolygonMode::Fill; 2],
            shading: pipeline::Shading::Gouraud,
            blend_equation: pipeline::BlendEquation::Add,
            blend_color: [0.0; 4],
            color_mask: [true; 4],
            line_width: 1.0,
            point_size: 1.0,
            begin: None,
            vertices: Vec::new(),
            error: consts::NO_ERROR,
            clear_color: [0.0, 0.0, 0.0, 0.0],
            clear_depth: 1.0,
            depth_func: crate::pipeline::Compare::Less,
            alpha_func: (crate::pipeline::Compare::Always, 0.0),
            cull_face: crate::pipeline::Face::Back,
            blend_func: (
                crate::pipeline::BlendFactor::One,
                crate::pipeline::BlendFactor::Zero,
            ),
            scissor_box: crate::pipeline::Rect {
                x: 0,
                y: 0,
                width: w,
                height: h,
            },
            stipple: crate::raster::style::LineStipple::new(1, 0xFFFF),
            lights: std::array::from_fn(Light::gl_default),
            materials: [Material::default(); 2],
            light_model: LightModel::default(),
            color_material_mode: crate::pipeline::ColorMaterial::AmbientAndDiffuse,
            color_material_face: crate::pipeline::Face::FrontAndBack,
            logic_op: crate::pipeline::LogicOp::Copy,
            draw_buffer: consts::FRONT,
            index_mask: u32::MAX,
            color_in_begin: false,
            material_pending: [0; 2],
            begun_in_list: false,
            begin_materials: Vec::new(),
            derived: None,
            #[cfg(test)]
            derive_every_draw: false,
            lists: HashMap::new(),
            compiling: None,
            next_list: 1,
            list_depth: 0,
            presented: 0,
            raster: Some(RasterPos {
                x: 0.0,
                y: 0.0,
                z: 0.0,
                color: [1.0; 4],
                tex: [crate::pipeline::DEFAULT_TEX_COORD; pipeline::MAX_TEXTURE_UNITS],
                distance: 0.0,
            }),
            zoom: (1.0, 1.0),
            transfer: Default::default(),
            list_base: 0,
            unpack: crate::pixels::Store::default(),
            pack: crate::pixels::Store::default(),
            fog: crate::pipeline::Fog {
                mode: crate::pipeline::FogMode::Exp,
                density: 1.0,
                start: 0.0,
                end: 1.0,
                color: [0.0; 4],
            },
            clip_planes: [crate::math::vec4(0.0, 0.0, 0.0, 0.0); CLIP_PLANES],
            polygon_offset: (0.0, 0.0),
            stencil: crate::pipeline::Stencil {
                func: crate::pipeline::Compare::Always,
                reference: 0,
                value_mask: 0xFF,
                fail: crate::pipeline::StencilOp::Keep,
                depth_fail: crate::pipeline::StencilOp::Keep,
                pass: crate::pipeline::StencilOp::Keep,
                write_mask: 0xFF,
            },
            clear_stencil: 0,
            clear_accum: [0.0; 4],
            accum: Vec::new(),
            attrib_stack: Vec::new(),
            client_attrib_stack: Vec::new(),
            buffers: Default::default(),
            client: arrays::ClientState::default(),
            tex: texturing::Textures::default(),
            eval: ops::eval::Evaluators::default(),
            sample_coverage: (1.0, false),
            index: 1.0,
            clear_index: 0.0,
            render_mode: consts::RENDER,
            select: Default::default(),
            feedback: Default::default(),
        })
    }

    /// The window changed size: a fresh framebuffer of `width` × `height` (its contents
    /// undefined by GL, cleared here), every other state kept — the viewport too, which the
    /// reshape callback usually sets. Errors for an empty or huge size, leaving all as it was.
    pub fn resize(&mut self, width: u32, height: u32) -> crate::Result<()> {
        self.fb = Framebuffer::new(width, height)?;
        self.resize_color_buffers();
        self.accum = Vec::new();
        self.derived = None;
        (self.width, self.height) = (width as i32, height as i32);
        Ok(())
    }

    /// The framebuffer: colour, depth and stencil buffers.
    pub fn framebuffer(&self) -> &Framebuffer {
        &self.fb
    }

    /// The picture drawn so far: the colour buffer being drawn into (`picture().write_png(path)`
    /// saves it) — the back buffer of a double-buffered context unless glDrawBuffer chose the
    /// front one; [`Context::front_buffer`] is what a window shows.
    pub fn picture(&self) -> &crate::Canvas {
        &self.fb.color
    }

    /// Puts `image` into the colour buffer being drawn into, its bottom-left corner at the
    /// buffer's (clipped to the buffer): what glDrawPixels of its RGBA bytes at raster position
    /// (0, 0) does with the initial pixel-transfer state and no fragment operations on, as one
    /// copy (the viewer shows its renderers' pictures so).
    pub(crate) fn put_picture(&mut self, image: &crate::Canvas) {
        self.fb.color.blit(image, 0, 0);
    }

    /// How many frames glFlush and glFinish have presented.
    pub fn presented(&self) -> u64 {
        self.presented
    }

    /// Records `code` unless an error is already pending (the specification keeps the first).
    /// Public for the C ABI, which sets GL_INVALID_VALUE for null pointers.
    pub fn set_error(&mut self, code: u32) {
        if self.error == consts::NO_ERROR {
            self.error = code;
        }
    }

    /// GL_INVALID_OPERATION (and `true`) between glBegin and glEnd, where only the calls that
    /// specify vertices may stand (OpenGL 1.5 §2.6.3): what the calls outside the op table
    /// (queries, client state) check first.
    pub fn refused_in_begin(&mut self) -> bool {
        let inside = self.begin.is_some();
        if inside {
            self.set_error(consts::INVALID_OPERATION);
        }
        inside
    }

    /// Whether a glBegin is open (until its glEnd only the calls allowed there are taken, and
    /// glGetError is not among them): what a caller that checks errors after each call — a
    /// fuzzer, a debugging layer — must know first.
    pub fn inside_begin(&self) -> bool {
        self.begin.is_some()
    }

    /// Whether a display list is being compiled (glNewList … glEndList), and whether its calls
    /// are also executed (GL_COMPILE_AND_EXECUTE).
    pub fn compiling(&self) -> Option<bool> {
        self.compiling.as_ref().map(|c| c.execute)
    }

    /// glGetError: the pending error, cleared. Between glBegin and glEnd it is itself an error
    /// (OpenGL 1.5 §2.5): it answers GL_NO_ERROR and leaves GL_INVALID_OPERATION pending, as
    /// Mesa does.
    pub fn get_error(&mut self) -> u32 {
        if self.refused_in_begin() {
            return consts::NO_ERROR;
        }
        std::mem::replace(&mut self.error, consts::NO_ERROR)
    }

    /// The top of stack `k` (0 modelview, 1 projection, 2 texture).
    fn top(&self, k: MatrixStack) -> Mat4 {
        *self.stack(k).last().expect("a matrix stack is never empty")
    }

    /// Matrix stack `k` (the texture stack of the active texture unit).
    fn stack(&self, k: MatrixStack) -> &Vec<Mat4> {
        match k {
            MatrixStack::Texture => &self.tex.units[self.tex.active].stack.0,
            _ => &self.stacks[k as usize].0,
        }
    }

    /// Matrix stack `k`, to change.
    fn stack_mut(&mut self, k: MatrixStack) -> &mut Vec<Mat4> {
        match k {
            MatrixStack::Texture => &mut self.tex.units[self.tex.active].stack.0,
            _ => &mut self.stacks[k as usize].0,
        }
    }

    /// The derived state for the current GL state: the one kept since the last change, or
    /// made now.
    pub(crate) fn derived(&mut self) -> std::sync::Arc<pipeline::Derived> {
        let key = (self.color_in_begin, self.begun_in_list);
        let has_stencil = !self.fb.stencil.is_empty();
        #[cfg(test)]
        if self.derive_every_draw {
            self.derived = None;
        }
        match &self.derived {
            Some((k, d)) if *k == key && d.has_stencil() == has_stencil => d.clone(),
            _ => {
                let d =
                    std::sync::Arc::new(pipeline::Derived::new(self.pipeline_state(), has_stencil));
                self.derived = Some((key, d.clone()));
                d
            }
        }
    }

    /// The pipeline state for the current GL state: made from the Context's fields, which hold
    /// each GL value once (an enable flag in [`Caps`] beside the value it enables).
    pub(crate) fn pipeline_state(&self) -> pipeline::State {
        let c = &self.caps;
        pipeline::State {
            modelview: self.top(MatrixStack::Modelview),
            projection: self.top(MatrixStack::Projection),
            viewport: self.viewport,
            depth_range: self.depth_range,
            alpha_test: c.alpha_test.then_some(self.alpha_func),
            depth_test: c.depth_test.then_some(self.depth_func),
            depth_write: self.depth_write,
            cull: c.cull_face.then_some(self.cull_face),
            front_face: self.front_face,
            polygon_mode: self.polygon_mode,
            shading: self.shading,
            lighting: c.lighting.then(|| LightingState {
                lights: (0..LIGHTS)
                    .filter(|&i| c.lights[i])
                    .map(|i| self.lights[i])
                    .collect(),
                front: self.materials[0],
                back: self.materials[1],
                model: self.light_model,
                color_material: (c.color_material && self.color_in_begin)
                    .then_some(self.color_material_mode),
                color_material_face: self.color_material_face,
            }),
            normal_fix: if c.normalize {
                NormalFix::Normalize
            } else if c.rescale_normal {
                NormalFix::Rescale
            } else {
                NormalFix::None
            },
            scissor: c.scissor.then_some(self.scissor_box),
            blend: c.blend.then_some(self.blend_func),
            blend_equation: self.blend_equation,
            blend_color: self.blend_color,
            logic_op: c.color_logic_op.then_some(self.logic_op),
            // GL_NONE draws into no colour buffer.
            color_mask: if self.draw_buffer == consts::NONE {
                [false; 4]
            } else {
                self.color_mask
            },
            line_width: self.line_width,
            point_size: self.point_size,
            line_stipple: c.line_stipple.then_some(self.stipple),
            line_smooth: c.line_smooth,
            point_smooth: c.point_smooth,
            polygon_stipple: c.polygon_stipple.then_some(self.polygon_stipple),
            fog: c.fog.then_some(self.fog),
            stencil: c.stencil_test.then_some(self.stencil),
            polygon_offset: (c.offset_point || c.offset_line || c.offset_fill).then_some(
                pipeline::PolygonOffset {
                    factor: self.polygon_offset.0,
                    units: self.polygon_offset.1,
                    point: c.offset_point,
                    line: c.offset_line,
                    fill: c.offset_fill,
                },
            ),
            clip_planes: (0..CLIP_PLANES)
                .filter(|&k| c.clip_planes[k])
                .map(|k| self.clip_planes[k])
                .collect(),
            quad_split: if self.begun_in_list {
                pipeline::QuadSplit::V1V3
            } else {
                pipeline::QuadSplit::V0V2
            },
            texture_units: self.tex.pipeline_units(),
        }
    }

    // Convenience forms with Rust types and the glVertex/glColor families' defaults.

    /// glVertex2f/d: z = 0, w = 1.
    pub fn vertex2(&mut self, x: f64, y: f64) {
        self.vertex4(x, y, 0.0, 1.0);
    }

    /// glVertex3f/d: w = 1.
    pub fn vertex3(&mut self, x: f64, y: f64, z: f64) {
        self.vertex4(x, y, z, 1.0);
    }

    /// glColor3f/d: alpha 1.
    pub fn color3(&mut self, r: f32, g: f32, b: f32) {
        self.color4(r, g, b, 1.0);
    }
}

#[cfg(test)]
mod tests;
