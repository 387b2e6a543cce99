//! An OpenGL 1.x state machine over [`crate::pipeline`], with Rust naming.
//!
//! Every GL call is one entry of the op table ([`Op`], built by the `gl_ops!` macro below): its
//! OpenGL name, its arguments, and the [`Context`] method that issues it. Issuing a call goes
//! through one place, [`Context::call`], which either records the op into the display list being
//! compiled or executes it; the C ABI and the support matrix (`docs/gl-support.md`) come from
//! the same table ([`OPS`], [`MISSING`]).
//!
//! Enumerants are the standard `GLenum` values ([`consts`]), so a bad one is caught here and sets
//! GL_INVALID_ENUM, as the specification says; a rejected call changes no state. The first error
//! is kept until [`Context::get_error`] returns it.

pub mod arrays;
pub mod consts;
mod exec;
pub mod forms;
pub mod glu;
mod pixels;
pub mod quadric;

use std::collections::HashMap;

use crate::light::{Light, LightModel, Material, Rgba};
use crate::math::{vec3, Mat4, Vec3};
use crate::pipeline::{Framebuffer, Mode, Vertex};

pub use consts as gl;

/// The deepest stacks: modelview, projection, texture (the minimums the specification asks for
/// are 32, 2 and 2).
pub const STACK_DEPTHS: [usize; 3] = [32, 2, 2];
/// GL_MAX_LIGHTS.
pub const MAX_LIGHTS: usize = 8;
/// GL_MAX_CLIP_PLANES.
pub const MAX_CLIP_PLANES: usize = 6;

macro_rules! gl_ops {
    ($( $(#[doc = $doc:literal])* $name:literal => $variant:ident, $method:ident ( $($arg:ident : $ty:ty),* ); )*) => {
        /// One OpenGL call with its arguments: an entry of the op table.
        #[derive(Clone, Debug, PartialEq)]
        pub enum Op {
            $( $(#[doc = $doc])* $variant { $(#[allow(missing_docs)] $arg: $ty),* }, )*
        }

        /// The OpenGL names of every call in the op table, in table order.
        pub const OPS: &[&str] = &[$($name),*];

        impl Op {
            /// The call's OpenGL name.
            pub fn name(&self) -> &'static str {
                match self { $( Op::$variant { .. } => $name, )* }
            }
        }

        impl Context {
            // The methods take the C call's arguments, however many (glBitmap has seven).
            $( $(#[doc = $doc])* #[allow(clippy::too_many_arguments)] pub fn $method(&mut self, $($arg: $ty),*) { self.call(Op::$variant { $($arg),* }); } )*
        }
    };
}

gl_ops! {
    /// glBegin(mode).
    "glBegin" => Begin, begin(mode: u32);
    /// glEnd().
    "glEnd" => End, end();
    /// glVertex4f/d (all glVertex forms come here, z = 0 and w = 1 filled in).
    "glVertex" => Vertex, vertex4(x: f64, y: f64, z: f64, w: f64);
    /// glColor4f/d (all glColor forms come here, normalized to [0, 1]).
    "glColor" => Color, color4(r: f32, g: f32, b: f32, a: f32);
    /// glNormal3f/d.
    "glNormal" => Normal, normal3(x: f64, y: f64, z: f64);
    /// glEdgeFlag(flag): whether the edges that start at the next vertices are boundary edges.
    "glEdgeFlag" => EdgeFlag, edge_flag(flag: bool);
    /// glPolygonStipple(mask): 128 bytes, bottom row first, most significant bit leftmost.
    "glPolygonStipple" => PolygonStipple, polygon_stipple(mask: [u8; 128]);
    /// glRect(x1, y1, x2, y2).
    "glRect" => Rect, rect(x1: f64, y1: f64, x2: f64, y2: f64);
    /// glClear(mask).
    "glClear" => Clear, clear(mask: u32);
    /// glClearColor(r, g, b, a).
    "glClearColor" => ClearColor, clear_color(r: f32, g: f32, b: f32, a: f32);
    /// glClearDepth(depth).
    "glClearDepth" => ClearDepth, clear_depth(depth: f64);
    /// glMatrixMode(mode).
    "glMatrixMode" => MatrixMode, matrix_mode(mode: u32);
    /// glLoadIdentity().
    "glLoadIdentity" => LoadIdentity, load_identity();
    /// glLoadMatrixf/d(m), column-major.
    "glLoadMatrix" => LoadMatrix, load_matrix(m: [f64; 16]);
    /// glMultMatrixf/d(m), column-major.
    "glMultMatrix" => MultMatrix, mult_matrix(m: [f64; 16]);
    /// glRotatef/d(angle in degrees, x, y, z).
    "glRotate" => Rotate, rotate(angle: f64, x: f64, y: f64, z: f64);
    /// glTranslatef/d(x, y, z).
    "glTranslate" => Translate, translate(x: f64, y: f64, z: f64);
    /// glScalef/d(x, y, z).
    "glScale" => Scale, scale(x: f64, y: f64, z: f64);
    /// glPushMatrix().
    "glPushMatrix" => PushMatrix, push_matrix();
    /// glPopMatrix().
    "glPopMatrix" => PopMatrix, pop_matrix();
    /// glOrtho(l, r, b, t, n, f).
    "glOrtho" => Ortho, ortho(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64);
    /// glFrustum(l, r, b, t, n, f).
    "glFrustum" => Frustum, frustum(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64);
    /// glViewport(x, y, width, height).
    "glViewport" => Viewport, viewport(x: i32, y: i32, width: i32, height: i32);
    /// glDepthRange(near, far).
    "glDepthRange" => DepthRange, depth_range(near: f64, far: f64);
    /// glDepthFunc(func).
    "glDepthFunc" => DepthFunc, depth_func(func: u32);
    /// glDepthMask(flag).
    "glDepthMask" => DepthMask, depth_mask(flag: bool);
    /// glShadeModel(mode).
    "glShadeModel" => ShadeModel, shade_model(mode: u32);
    /// glPolygonMode(face, mode).
    "glPolygonMode" => PolygonMode, polygon_mode(face: u32, mode: u32);
    /// glFrontFace(mode).
    "glFrontFace" => FrontFace, front_face(mode: u32);
    /// glCullFace(mode).
    "glCullFace" => CullFace, cull_face(mode: u32);
    /// glEnable(cap).
    "glEnable" => Enable, enable(cap: u32);
    /// glDisable(cap).
    "glDisable" => Disable, disable(cap: u32);
    /// glLightfv(light, pname, params) (single-valued parameters read params[0]).
    "glLight" => Light, light(light: u32, pname: u32, params: [f32; 4]);
    /// glLightModelfv(pname, params).
    "glLightModel" => LightModel, light_model(pname: u32, params: [f32; 4]);
    /// glMaterialfv(face, pname, params).
    "glMaterial" => Material, material(face: u32, pname: u32, params: [f32; 4]);
    /// glColorMaterial(face, mode).
    "glColorMaterial" => ColorMaterial, color_material(face: u32, mode: u32);
    /// glLineWidth(width).
    "glLineWidth" => LineWidth, line_width(width: f32);
    /// glPointSize(size).
    "glPointSize" => PointSize, point_size(size: f32);
    /// glLineStipple(factor, pattern).
    "glLineStipple" => LineStipple, line_stipple(factor: i32, pattern: u16);
    /// glScissor(x, y, width, height).
    "glScissor" => Scissor, scissor(x: i32, y: i32, width: i32, height: i32);
    /// glAlphaFunc(func, ref): the reference is clamped to [0, 1].
    "glAlphaFunc" => AlphaFunc, alpha_func(func: u32, reference: f32);
    /// glBlendFunc(sfactor, dfactor).
    "glBlendFunc" => BlendFunc, blend_func(src: u32, dst: u32);
    /// glRasterPos4f/d (all glRasterPos forms come here, z = 0 and w = 1 filled in).
    "glRasterPos" => RasterPos, raster_pos4(x: f64, y: f64, z: f64, w: f64);
    /// glBitmap(width, height, xorig, yorig, xmove, ymove, bitmap): rows bottom first, each
    /// padded to GL_UNPACK_ALIGNMENT, most significant bit leftmost. The list keeps the bytes.
    "glBitmap" => Bitmap, bitmap(width: i32, height: i32, xorig: f32, yorig: f32, xmove: f32, ymove: f32, bits: Vec<u8>);
    /// glDrawPixels(width, height, format, GL_UNSIGNED_BYTE, data): GL_RGB, GL_RGBA or
    /// GL_LUMINANCE rows bottom first, each padded to GL_UNPACK_ALIGNMENT.
    "glDrawPixels" => DrawPixels, draw_pixels(width: i32, height: i32, format: u32, kind: u32, data: Vec<u8>);
    /// glCopyPixels(x, y, width, height, GL_COLOR): the colour rectangle drawn again at the
    /// raster position, zoomed, through the fragment operations (GL_DEPTH and GL_STENCIL
    /// copies are not implemented: GL_INVALID_ENUM).
    "glCopyPixels" => CopyPixels, copy_pixels(x: i32, y: i32, width: i32, height: i32, kind: u32);
    /// glPixelZoom(xfactor, yfactor).
    "glPixelZoom" => PixelZoom, pixel_zoom(x: f32, y: f32);
    /// glPixelStorei(pname, param): GL_UNPACK_ALIGNMENT and GL_PACK_ALIGNMENT (1, 2, 4 or 8).
    "glPixelStore" => PixelStore, pixel_store(pname: u32, param: i32);
    /// glFogfv/glFogi(pname, params): GL_FOG_MODE (GL_LINEAR, GL_EXP, GL_EXP2 as a number),
    /// GL_FOG_DENSITY, GL_FOG_START, GL_FOG_END (params[0]) or GL_FOG_COLOR.
    "glFog" => Fog, fog(pname: u32, params: [f32; 4]);
    /// glClipPlane(plane, equation): the plane (a, b, c, d) in object coordinates, stored in eye
    /// coordinates by the inverse of the current modelview matrix.
    "glClipPlane" => ClipPlane, clip_plane(plane: u32, equation: [f64; 4]);
    /// glPolygonOffset(factor, units).
    "glPolygonOffset" => PolygonOffset, polygon_offset(factor: f32, units: f32);
    /// glStencilFunc(func, ref, mask).
    "glStencilFunc" => StencilFunc, stencil_func(func: u32, reference: i32, mask: u32);
    /// glStencilOp(sfail, dpfail, dppass).
    "glStencilOp" => StencilOp, stencil_op(fail: u32, depth_fail: u32, pass: u32);
    /// glStencilMask(mask).
    "glStencilMask" => StencilMask, stencil_mask(mask: u32);
    /// glClearStencil(s).
    "glClearStencil" => ClearStencil, clear_stencil(s: i32);
    /// glCallList(list).
    "glCallList" => CallList, call_list(list: u32);
    /// glCallLists(n, type, lists): each name plus the list base, in order (the C ABI converts
    /// the typed array to these names).
    "glCallLists" => CallLists, call_lists(lists: Vec<u32>);
    /// glListBase(base).
    "glListBase" => ListBase, list_base(base: u32);
    /// glDrawBuffer(mode): GL_FRONT, GL_BACK, GL_LEFT, GL_FRONT_LEFT, GL_BACK_LEFT,
    /// GL_FRONT_AND_BACK or GL_NONE. There is one colour buffer (a double-buffered GLUT window
    /// presents it at glutSwapBuffers), so every mode draws into it.
    "glDrawBuffer" => DrawBuffer, draw_buffer(mode: u32);
    /// glReadBuffer(mode): GL_FRONT, GL_BACK, GL_LEFT, GL_FRONT_LEFT or GL_BACK_LEFT, all the one
    /// colour buffer.
    "glReadBuffer" => ReadBuffer, read_buffer(mode: u32);
    /// glHint(target, mode): checked and recorded; grafika always renders its nicest.
    "glHint" => Hint, hint(target: u32, mode: u32);
    /// glFlush().
    "glFlush" => Flush, flush();
    /// glFinish().
    "glFinish" => Finish, finish();
}

/// OpenGL 1.x calls the issues ask for that are not in the op table yet.
pub const MISSING: &[&str] = &[];

/// GLU and GLUT calls (issue 6) not written yet.
pub const MISSING_GLU_GLUT: &[&str] = &[];

/// The support matrix, `docs/gl-support.md`, generated from the op table.
pub fn support_matrix() -> String {
    let mut out = String::from(
        "# OpenGL, GLU and GLUT support\n\n\
         Generated from the op table in `crates/grafika/src/gl/mod.rs` (`OPS`, `MISSING`); \
         `crates/grafika/tests/gl_support.rs` checks this file against it \
         (`GRAFIKA_WRITE_DOCS=1 cargo test --release -p grafika --test gl_support` rewrites it).\n\n\
         | call | status |\n| --- | --- |\n",
    );
    for name in OPS {
        out.push_str(&format!("| `{name}` | implemented |\n"));
    }
    out.push_str("| `glGenLists`, `glNewList`, `glEndList`, `glDeleteLists`, `glIsList`, `glIsEnabled`, `glGet{Booleanv,Integerv,Floatv,Doublev}`, `glGetString`, `glGetError` | implemented (queries, outside the table) |\n");
    out.push_str("| `glVertexPointer`, `glColorPointer`, `glNormalPointer`, `glEnableClientState`, `glDisableClientState`, `glArrayElement`, `glDrawArrays`, `glDrawElements` | implemented (`gl::arrays`: borrowed client arrays, expanded into immediate mode as the specification defines them) |\n");
    out.push_str("| `glReadPixels` | implemented (returns the bytes, outside the table) |\n");
    out.push_str("| `gluOrtho2D`, `gluPerspective`, `gluLookAt`, `gluProject`, `gluUnProject`, `gluErrorString` | implemented (`gl::glu`) |\n");
    out.push_str("| `gluNewQuadric`, `gluDeleteQuadric`, `gluQuadricDrawStyle`, `gluQuadricNormals`, `gluQuadricOrientation`, `gluQuadricTexture`, `gluSphere`, `gluCylinder`, `gluDisk`, `gluPartialDisk` | implemented (`gl::quadric`: SGI GLU's primitives, vertices and normals; texture coordinates are not generated, as there is no texturing) |\n");
    out.push_str("| `glutWire`/`glutSolid` `Cube`, `Sphere`, `Cone`, `Cylinder`, `Torus`, `Tetrahedron`, `Octahedron`, `Dodecahedron`, `Icosahedron`, `Teapot` | implemented (`Context::glut_solid_sphere` …: freeglut 3's geometry, normals and draw calls) |\n");
    out.push_str("| `glVertex{2,3,4}{s,i,f,d}[v]`, `glColor{3,4}{b,s,i,f,d,ub,us,ui}[v]`, `glNormal3{b,s,i,f,d}[v]`, `glRasterPos{2,3,4}{s,i,f,d}[v]`, `glRect{s,i,f,d}[v]` | implemented (`gl::forms`: `vertex3f`, `color4ub`, …, converted as §2.7 says, onto the table's one entry) |\n");
    out.push_str("| `glGetClipPlane` | implemented (outside the table) |\n");
    out.push_str("| `glutBitmapCharacter`, `glutBitmapString`, `glutBitmapWidth`, `glutBitmapLength`, `glutBitmapHeight` with the seven GLUT bitmap fonts | implemented (`Context::glut_bitmap_character` …: freeglut 3.4's glyphs, `grafika::text`) |\n");
    out.push_str("| `glutStrokeCharacter`, `glutStrokeString`, `glutStrokeWidth[f]`, `glutStrokeLength[f]`, `glutStrokeHeight` with GLUT_STROKE_ROMAN and GLUT_STROKE_MONO_ROMAN | implemented (`Context::glut_stroke_character` …: freeglut 3.4's strokes, `grafika::text::stroke`) |\n");
    out.push_str("| `glutInit`, `glutInitDisplayMode` (GLUT_SINGLE/DOUBLE, RGB/RGBA, ALPHA, DEPTH, STENCIL), `glutInitWindowSize`, `glutInitWindowPosition`, `glutCreateWindow`, `glutDisplayFunc`, `glutReshapeFunc`, `glutKeyboardFunc`, `glutSpecialFunc`, `glutMouseFunc`, `glutMotionFunc`, `glutPassiveMotionFunc`, `glutIdleFunc`, `glutTimerFunc`, `glutPostRedisplay`, `glutSwapBuffers`, `glutMainLoop`, `glutLeaveMainLoop`, `glutGet`, `glutSetWindowTitle`, `glutReshapeWindow` | implemented (`grafika::glut`: a real window through winit + softbuffer, or headless with `GRAFIKA_OUTPUT`, `GRAFIKA_FRAMES` and virtual time) |\n");
    for name in MISSING.iter().chain(MISSING_GLU_GLUT) {
        out.push_str(&format!("| `{name}` | missing |\n"));
    }
    out
}

/// Flags set by glEnable.
#[derive(Clone, Debug, Default, PartialEq)]
struct Caps {
    depth_test: bool,
    cull_face: bool,
    lighting: bool,
    lights: [bool; MAX_LIGHTS],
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
    clip_planes: [bool; MAX_CLIP_PLANES],
    offset_point: bool,
    offset_line: bool,
    offset_fill: bool,
    stencil_test: bool,
    /// GL_DITHER (on initially): accepted, and without effect on 8-bit channels.
    dither: bool,
}

/// A display list being compiled.
#[derive(Clone, Debug)]
struct Compiling {
    list: u32,
    execute: bool,
    ops: Vec<Op>,
}

/// An OpenGL context with its framebuffer.
#[derive(Clone, Debug)]
pub struct Context {
    fb: Framebuffer,
    width: i32,
    height: i32,
    /// The pipeline state other than the matrices and lighting, kept as GL sets it.
    state: crate::pipeline::State,
    caps: Caps,
    stacks: [Vec<Mat4>; 3],
    matrix_mode: usize,
    color: Rgba,
    normal: Vec3,
    edge_flag: bool,
    polygon_stipple: crate::raster::pattern::Stipple,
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
    lights: [Light; MAX_LIGHTS],
    materials: [Material; 2],
    light_model: LightModel,
    color_material_mode: crate::pipeline::ColorMaterial,
    lists: HashMap<u32, Vec<Op>>,
    compiling: Option<Compiling>,
    next_list: u32,
    list_depth: u32,
    presented: u64,
    /// The current raster position (window x, y, depth) and colour; `None` when invalid.
    raster: Option<RasterPos>,
    list_base: u32,
    zoom: (f32, f32),
    unpack_alignment: usize,
    pack_alignment: usize,
    fog: crate::pipeline::Fog,
    /// The user clip planes in eye coordinates.
    clip_planes: [crate::math::Vec4; MAX_CLIP_PLANES],
    polygon_offset: (f32, f32),
    stencil: crate::pipeline::Stencil,
    clear_stencil: u8,
}

/// A valid raster position.
#[derive(Clone, Copy, Debug, PartialEq)]
struct RasterPos {
    x: f64,
    y: f64,
    z: f64,
    color: [f32; 4],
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
            width: w,
            height: h,
            state: crate::pipeline::State::new(w, h),
            caps: Caps {
                dither: true,
                ..Caps::default()
            },
            stacks: [
                vec![Mat4::identity()],
                vec![Mat4::identity()],
                vec![Mat4::identity()],
            ],
            matrix_mode: 0,
            color: [1.0; 4],
            normal: vec3(0.0, 0.0, 1.0),
            edge_flag: true,
            polygon_stipple: crate::raster::pattern::Stipple::from_gl_bytes(&[0xFF; 128])
                .expect("128 bytes"),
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
                distance: 0.0,
            }),
            zoom: (1.0, 1.0),
            list_base: 0,
            unpack_alignment: 4,
            pack_alignment: 4,
            fog: crate::pipeline::Fog {
                mode: crate::pipeline::FogMode::Exp,
                density: 1.0,
                start: 0.0,
                end: 1.0,
                color: [0.0; 4],
            },
            clip_planes: [crate::math::vec4(0.0, 0.0, 0.0, 0.0); MAX_CLIP_PLANES],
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
        })
    }

    /// The window changed size: a fresh framebuffer of `width` × `height` (its contents
    /// undefined by GL, cleared here), every other state kept — the viewport too, which the
    /// reshape callback usually sets. Errors for an empty or huge size, leaving all as it was.
    pub fn resize(&mut self, width: u32, height: u32) -> crate::Result<()> {
        self.fb = Framebuffer::new(width, height)?;
        (self.width, self.height) = (width as i32, height as i32);
        Ok(())
    }

    /// The framebuffer.
    pub fn framebuffer(&self) -> &Framebuffer {
        &self.fb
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

    /// glGetError: the pending error, cleared.
    pub fn get_error(&mut self) -> u32 {
        std::mem::replace(&mut self.error, consts::NO_ERROR)
    }

    /// Issues a call: into the display list being compiled, or executed (or both, for
    /// GL_COMPILE_AND_EXECUTE). Flush and Finish are never compiled (OpenGL 1.5 §5.4).
    pub fn call(&mut self, mut op: Op) {
        // Pixel data is unpacked when the call is made (§5.4: a list keeps the unpacked
        // image), so execution always sees tightly packed rows.
        self.unpack_rows(&mut op);
        // Not compiled (OpenGL 1.5 §5.4): glFlush, glFinish and the client state glPixelStore.
        let listable = !matches!(op, Op::Flush {} | Op::Finish {} | Op::PixelStore { .. });
        if let (Some(c), true) = (&mut self.compiling, listable) {
            c.ops.push(op.clone());
            if !c.execute {
                return;
            }
        }
        self.execute(op);
    }

    /// glGenLists(range): the first of `range` fresh list names (0 for range 0 or no space).
    pub fn gen_lists(&mut self, range: i32) -> u32 {
        if self.begin.is_some() {
            self.set_error(consts::INVALID_OPERATION);
            return 0;
        }
        if range < 0 {
            self.set_error(consts::INVALID_VALUE);
            return 0;
        }
        let Some(end) = self.next_list.checked_add(range as u32) else {
            self.set_error(consts::OUT_OF_MEMORY);
            return 0;
        };
        if range == 0 {
            return 0;
        }
        let first = self.next_list;
        for l in first..end {
            self.lists.insert(l, Vec::new());
        }
        self.next_list = end;
        first
    }

    /// glNewList(list, mode).
    pub fn new_list(&mut self, list: u32, mode: u32) {
        if self.begin.is_some() || self.compiling.is_some() {
            return self.set_error(consts::INVALID_OPERATION);
        }
        if list == 0 {
            return self.set_error(consts::INVALID_VALUE);
        }
        let execute = match mode {
            consts::COMPILE => false,
            consts::COMPILE_AND_EXECUTE => true,
            _ => return self.set_error(consts::INVALID_ENUM),
        };
        self.compiling = Some(Compiling {
            list,
            execute,
            ops: Vec::new(),
        });
    }

    /// glEndList().
    pub fn end_list(&mut self) {
        match (self.begin, self.compiling.take()) {
            (None, Some(c)) => {
                self.lists.insert(c.list, c.ops);
                self.next_list = self.next_list.max(c.list.saturating_add(1));
            }
            (_, c) => {
                self.compiling = c;
                self.set_error(consts::INVALID_OPERATION);
            }
        }
    }

    /// glDeleteLists(list, range).
    pub fn delete_lists(&mut self, list: u32, range: i32) {
        if range < 0 {
            return self.set_error(consts::INVALID_VALUE);
        }
        for l in list..list.saturating_add(range as u32) {
            self.lists.remove(&l);
        }
    }

    /// glIsList(list).
    pub fn is_list(&self, list: u32) -> bool {
        self.lists.contains_key(&list)
    }

    /// glIsEnabled(cap); GL_INVALID_ENUM (and false) for an unknown one.
    pub fn is_enabled(&mut self, cap: u32) -> bool {
        if self.begin.is_some() {
            self.set_error(consts::INVALID_OPERATION);
            return false;
        }
        match self.cap_mut(cap) {
            Some(flag) => *flag,
            None => {
                self.set_error(consts::INVALID_ENUM);
                false
            }
        }
    }

    /// glGetString(name): vendor "grafika".
    pub fn get_string(&mut self, name: u32) -> Option<&'static str> {
        match name {
            consts::VENDOR => Some("grafika"),
            consts::RENDERER => Some("grafika software rasterizer"),
            consts::VERSION => Some("1.5 grafika"),
            consts::EXTENSIONS => Some(""),
            _ => {
                self.set_error(consts::INVALID_ENUM);
                None
            }
        }
    }

    /// glGetDoublev(pname): the values, or empty with GL_INVALID_ENUM (GL_INVALID_OPERATION
    /// between glBegin and glEnd).
    pub fn get_doublev(&mut self, pname: u32) -> Vec<f64> {
        if self.begin.is_some() {
            self.set_error(consts::INVALID_OPERATION);
            return Vec::new();
        }
        let flag = |b: bool| vec![f64::from(u8::from(b))];
        let values = match pname {
            consts::MODELVIEW_MATRIX => self.top(0).m.to_vec(),
            consts::PROJECTION_MATRIX => self.top(1).m.to_vec(),
            consts::TEXTURE_MATRIX => self.top(2).m.to_vec(),
            consts::VIEWPORT => {
                let v = self.state.viewport;
                vec![v.x.into(), v.y.into(), v.width.into(), v.height.into()]
            }
            consts::MAX_MODELVIEW_STACK_DEPTH => vec![STACK_DEPTHS[0] as f64],
            consts::MAX_PROJECTION_STACK_DEPTH => vec![STACK_DEPTHS[1] as f64],
            consts::MAX_TEXTURE_STACK_DEPTH => vec![STACK_DEPTHS[2] as f64],
            consts::MODELVIEW_STACK_DEPTH => vec![self.stacks[0].len() as f64],
            consts::PROJECTION_STACK_DEPTH => vec![self.stacks[1].len() as f64],
            consts::TEXTURE_STACK_DEPTH => vec![self.stacks[2].len() as f64],
            consts::MAX_LIGHTS => vec![MAX_LIGHTS as f64],
            consts::POINT_SIZE_RANGE => vec![1.0, 255.0],
            consts::POINT_SIZE_GRANULARITY => vec![1.0],
            consts::LINE_WIDTH_RANGE => vec![1.0, 255.0],
            consts::LINE_WIDTH_GRANULARITY => vec![1.0],
            consts::POINT_SIZE => vec![self.state.point_size.into()],
            consts::LINE_WIDTH => vec![self.state.line_width.into()],
            consts::MATRIX_MODE => vec![f64::from(
                [consts::MODELVIEW, consts::PROJECTION, consts::TEXTURE][self.matrix_mode],
            )],
            consts::COLOR_CLEAR_VALUE => self.clear_color.iter().map(|&v| f64::from(v)).collect(),
            consts::CURRENT_COLOR => self.color.iter().map(|&v| f64::from(v)).collect(),
            consts::CURRENT_RASTER_POSITION => self
                .raster
                .map_or(vec![0.0, 0.0, 0.0, 1.0], |r| vec![r.x, r.y, r.z, 1.0]),
            consts::CURRENT_RASTER_POSITION_VALID => flag(self.raster.is_some()),
            consts::CURRENT_RASTER_DISTANCE => vec![self.raster.map_or(0.0, |r| r.distance)],
            consts::CURRENT_RASTER_COLOR => self
                .raster
                .map_or([1.0; 4], |r| r.color)
                .iter()
                .map(|&v| f64::from(v))
                .collect(),
            consts::ALPHA_TEST_FUNC => vec![f64::from(exec::compare_enum(self.alpha_func.0))],
            consts::ALPHA_TEST_REF => vec![self.alpha_func.1.into()],
            consts::LIST_BASE => vec![f64::from(self.list_base)],
            consts::ZOOM_X => vec![self.zoom.0.into()],
            consts::ZOOM_Y => vec![self.zoom.1.into()],
            consts::UNPACK_ALIGNMENT => vec![self.unpack_alignment as f64],
            consts::PACK_ALIGNMENT => vec![self.pack_alignment as f64],
            consts::FOG_MODE => vec![f64::from(match self.fog.mode {
                crate::pipeline::FogMode::Linear => consts::LINEAR,
                crate::pipeline::FogMode::Exp => consts::EXP,
                crate::pipeline::FogMode::Exp2 => consts::EXP2,
            })],
            consts::FOG_DENSITY => vec![self.fog.density.into()],
            consts::FOG_START => vec![self.fog.start.into()],
            consts::FOG_END => vec![self.fog.end.into()],
            consts::FOG_COLOR => self.fog.color.iter().map(|&v| f64::from(v)).collect(),
            consts::MAX_CLIP_PLANES => vec![MAX_CLIP_PLANES as f64],
            consts::POLYGON_OFFSET_FACTOR => vec![self.polygon_offset.0.into()],
            consts::POLYGON_OFFSET_UNITS => vec![self.polygon_offset.1.into()],
            consts::STENCIL_FUNC => vec![f64::from(exec::compare_enum(self.stencil.func))],
            consts::STENCIL_REF => vec![f64::from(self.stencil.reference)],
            consts::STENCIL_VALUE_MASK => vec![f64::from(self.stencil.value_mask)],
            consts::STENCIL_WRITEMASK => vec![f64::from(self.stencil.write_mask)],
            consts::STENCIL_FAIL => vec![f64::from(exec::stencil_op_enum(self.stencil.fail))],
            consts::STENCIL_PASS_DEPTH_FAIL => {
                vec![f64::from(exec::stencil_op_enum(self.stencil.depth_fail))]
            }
            consts::STENCIL_PASS_DEPTH_PASS => {
                vec![f64::from(exec::stencil_op_enum(self.stencil.pass))]
            }
            consts::STENCIL_CLEAR_VALUE => vec![f64::from(self.clear_stencil)],
            consts::RED_BITS | consts::GREEN_BITS | consts::BLUE_BITS | consts::ALPHA_BITS => {
                vec![8.0]
            }
            consts::DEPTH_BITS => vec![24.0],
            consts::STENCIL_BITS => vec![8.0],
            consts::CURRENT_NORMAL => vec![self.normal.x, self.normal.y, self.normal.z],
            consts::DEPTH_FUNC => vec![f64::from(exec::compare_enum(self.depth_func))],
            consts::SHADE_MODEL => vec![f64::from(
                if self.state.shading == crate::pipeline::Shading::Flat {
                    consts::FLAT
                } else {
                    consts::SMOOTH
                },
            )],
            other => match self.cap_mut(other) {
                Some(f) => flag(*f),
                None => {
                    self.set_error(consts::INVALID_ENUM);
                    Vec::new()
                }
            },
        };
        values
    }

    /// glGetIntegerv: [`Context::get_doublev`] rounded (colours scaled as the specification says
    /// are not needed by the state here).
    pub fn get_integerv(&mut self, pname: u32) -> Vec<i32> {
        self.get_doublev(pname)
            .into_iter()
            .map(|v| v.round().clamp(f64::from(i32::MIN), f64::from(i32::MAX)) as i32)
            .collect()
    }

    /// glGetFloatv.
    pub fn get_floatv(&mut self, pname: u32) -> Vec<f32> {
        self.get_doublev(pname)
            .into_iter()
            .map(|v| v as f32)
            .collect()
    }

    /// glGetBooleanv: non-zero is true.
    pub fn get_booleanv(&mut self, pname: u32) -> Vec<bool> {
        self.get_doublev(pname)
            .into_iter()
            .map(|v| v != 0.0)
            .collect()
    }

    /// glGetClipPlane(plane): the plane in eye coordinates; `None` with GL_INVALID_ENUM for a
    /// bad plane (GL_INVALID_OPERATION between glBegin and glEnd).
    pub fn get_clip_plane(&mut self, plane: u32) -> Option<[f64; 4]> {
        if self.begin.is_some() {
            self.set_error(consts::INVALID_OPERATION);
            return None;
        }
        match exec::clip_plane_index(plane) {
            Some(k) => {
                let p = self.clip_planes[k];
                Some([p.x, p.y, p.z, p.w])
            }
            None => {
                self.set_error(consts::INVALID_ENUM);
                None
            }
        }
    }

    /// The top of stack `k` (0 modelview, 1 projection, 2 texture).
    fn top(&self, k: usize) -> Mat4 {
        *self.stacks[k]
            .last()
            .expect("a matrix stack is never empty")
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
