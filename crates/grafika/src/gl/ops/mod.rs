//! The op table: every OpenGL call of grafika's context, one entry each.
//!
//! An entry is one line of the `gl_ops!` table below:
//!
//! ```text
//! /// glDepthFunc(func).
//! "glDepthFunc" => DepthFunc, depth_func(func: u32) => fragment::depth_func [];
//! ```
//!
//! — the call's OpenGL name, its [`Op`] variant, the [`Context`] method that issues it with its
//! arguments, its handler (a function `fn(&mut Context, args…)` in the file of its topic beside
//! this one: `fragment.rs` here) and its [flags]. From the table come the [`Op`] enum, the
//! issuing methods, the dispatch from an op to its handler, [`TABLE`] (what the support matrix
//! `docs/gl-support.md` and the C ABI's checks read) and the rules of [`Context::call`]: which
//! calls may stand between glBegin and glEnd, which are compiled into display lists, whose pixel
//! data is unpacked when the call is made. Adding a GL call is one table line and one handler.
//!
//! A handler validates its arguments (a bad enum sets GL_INVALID_ENUM and changes nothing, as
//! the specification says) and then changes the state or draws.

pub(super) mod attrib;
pub(super) mod enable;
pub(super) mod enums;
pub(super) mod eval;
pub(super) mod feedback;
pub(super) mod fragment;
pub(super) mod frame;
pub mod fuzz;
pub(super) mod lighting;
pub(super) mod lists;
pub(super) mod matrix;
pub(super) mod pixels;
pub(super) mod raster;
pub(super) mod select;
pub(super) mod texture;
pub(super) mod texture_copy;
pub(super) mod texture_image;
pub(super) mod vertex;

pub use eval::Map2Call;
pub use texture_image::{TexImage, TexSubImage};

use super::consts as gl;
use super::Context;

/// The flags of a table entry.
pub mod flags {
    /// Allowed between glBegin and glEnd (OpenGL 1.5 §2.6.3); any other call there sets
    /// GL_INVALID_OPERATION.
    pub const IN_BEGIN: u8 = 1;
    /// Executed immediately, never compiled into a display list (§5.4: glFlush, glFinish).
    pub const IMMEDIATE: u8 = 2;
    /// Client state (§5.4, glPushClientAttrib): executed immediately, never compiled.
    pub const CLIENT: u8 = 4;
    /// Takes pixel data that is unpacked under glPixelStore when the call is made, so a display
    /// list keeps the image as it was unpacked then.
    pub const UNPACK: u8 = 8;
    /// Changes no state the pipeline derives from (it draws, or sets a current vertex
    /// attribute), so the derived state ([`crate::pipeline::Derived`]) is kept; every other call
    /// discards it, to be made again at the next draw.
    pub const KEEPS_DERIVED: u8 = 16;
}

/// What the op table says of one call.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct OpInfo {
    /// The OpenGL name (of the call family: "glVertex" for every glVertex form).
    pub name: &'static str,
    /// The [`Context`] method that issues it.
    pub method: &'static str,
    /// The handler's topic: the file `crates/grafika/src/gl/ops/<topic>.rs`.
    pub topic: &'static str,
    /// The handler's function name in that file.
    pub handler: &'static str,
    /// [`flags`], or-ed.
    pub flags: u8,
}

impl OpInfo {
    /// Allowed between glBegin and glEnd.
    pub fn in_begin(&self) -> bool {
        self.flags & flags::IN_BEGIN != 0
    }

    /// Compiled into a display list being defined (else executed immediately).
    pub fn listable(&self) -> bool {
        self.flags & (flags::IMMEDIATE | flags::CLIENT) == 0
    }

    /// Client state.
    pub fn client(&self) -> bool {
        self.flags & flags::CLIENT != 0
    }

    /// Unpacks pixel data when called.
    pub fn unpacks(&self) -> bool {
        self.flags & flags::UNPACK != 0
    }

    /// Keeps the derived state.
    pub fn keeps_derived(&self) -> bool {
        self.flags & flags::KEEPS_DERIVED != 0
    }
}

/// The type an op stores an argument as: the argument's own type, or the one after `as` (a
/// `Box` for the few large arrays, so that an [`Op`] stays small to move: every call moves one).
macro_rules! stored {
    ($ty:ty) => {
        $ty
    };
    ($ty:ty, $store:ty) => {
        $store
    };
}

macro_rules! gl_ops {
    ($( $(#[doc = $doc:literal])* $name:literal => $variant:ident, $method:ident ( $($arg:ident : $ty:ty $(as $store:ty)?),* ) => $topic:ident :: $handler:ident [$($flag:ident)*]; )*) => {
        /// One OpenGL call with its arguments: an entry of the op table.
        #[derive(Clone, Debug, PartialEq)]
        pub enum Op {
            $( $(#[doc = $doc])* $variant { $(#[allow(missing_docs)] $arg: stored!($ty $(, $store)?)),* }, )*
        }

        /// The op table, in table order.
        pub const TABLE: &[OpInfo] = &[$(OpInfo {
            name: $name,
            method: stringify!($method),
            topic: stringify!($topic),
            handler: stringify!($handler),
            flags: 0 $(| flags::$flag)*,
        }),*];

        /// Random calls ([`fuzz`]): one constructor per table entry, in table order.
        const FUZZERS: &[fn(&mut fuzz::Fuzz) -> Op] = &[$(
            |_f: &mut fuzz::Fuzz| Op::$variant { $($arg: <$ty as fuzz::FuzzArg>::fuzz(_f).into()),* }
        ),*];

        impl Op {
            /// One call of every table entry, with arguments made by [`SampleArg`]: what the
            /// test that calls every entry runs.
            #[cfg(test)]
            pub(crate) fn samples(k: u64) -> Vec<Op> {
                vec![$( Op::$variant { $($arg: <$ty as SampleArg>::sample(k).into()),* } ),*]
            }

            /// The call's table entry.
            #[inline]
            pub fn info(&self) -> &'static OpInfo {
                match self {
                    $( Op::$variant { .. } => &OpInfo {
                        name: $name,
                        method: stringify!($method),
                        topic: stringify!($topic),
                        handler: stringify!($handler),
                        flags: 0 $(| flags::$flag)*,
                    }, )*
                }
            }
        }

        impl Context {
            // The methods take the C call's arguments, however many (glBitmap has seven).
            // Outside a display list a call that unpacks nothing runs its handler at once, with
            // `execute`'s two rules applied from its flags known here: no op is made, looked up
            // and matched (what immediate mode's millions of glVertex calls pay for otherwise).
            $( $(#[doc = $doc])* #[allow(clippy::too_many_arguments)] pub fn $method(&mut self, $($arg: $ty),*) {
                const FLAGS: u8 = 0 $(| flags::$flag)*;
                if FLAGS & flags::UNPACK != 0 || self.compiling.is_some() {
                    return self.call(Op::$variant { $($arg: $arg.into()),* });
                }
                if FLAGS & flags::IN_BEGIN == 0 && self.begin.is_some() {
                    return self.set_error(gl::INVALID_OPERATION);
                }
                if FLAGS & flags::KEEPS_DERIVED == 0 {
                    self.derived = None;
                }
                $topic::$handler(self, $({ let v: stored!($ty $(, $store)?) = $arg.into(); v }),*)
            } )*

            /// Runs the op's handler.
            fn dispatch(&mut self, op: Op) {
                match op {
                    $( Op::$variant { $($arg),* } => $topic::$handler(self, $($arg),*), )*
                }
            }
        }
    };
}

gl_ops! {
    /// glBegin(mode).
    "glBegin" => Begin, begin(mode: u32) => vertex::begin [KEEPS_DERIVED];
    /// glEnd().
    "glEnd" => End, end() => vertex::end [IN_BEGIN KEEPS_DERIVED];
    /// glVertex4f/d (all glVertex forms come here, z = 0 and w = 1 filled in).
    "glVertex" => Vertex, vertex4(x: f64, y: f64, z: f64, w: f64) => vertex::vertex [IN_BEGIN KEEPS_DERIVED];
    /// glColor4f/d (all glColor forms come here, normalized to [0, 1]).
    "glColor" => Color, color4(r: f32, g: f32, b: f32, a: f32) => vertex::color [IN_BEGIN KEEPS_DERIVED];
    /// glNormal3f/d.
    "glNormal" => Normal, normal3(x: f64, y: f64, z: f64) => vertex::normal [IN_BEGIN KEEPS_DERIVED];
    /// glEdgeFlag(flag): whether the edges that start at the next vertices are boundary edges
    /// (drawn in GL_LINE and GL_POINT polygon modes).
    "glEdgeFlag" => EdgeFlag, edge_flag(flag: bool) => vertex::edge_flag [IN_BEGIN KEEPS_DERIVED];
    /// glPolygonStipple(mask): 128 bytes, bottom row first, most significant bit leftmost.
    "glPolygonStipple" => PolygonStipple, polygon_stipple(mask: [u8; 128] as Box<[u8; 128]>) => raster::polygon_stipple [];
    /// glRect(x1, y1, x2, y2).
    "glRect" => Rect, rect(x1: f64, y1: f64, x2: f64, y2: f64) => vertex::rect [KEEPS_DERIVED];
    /// glClear(mask).
    "glClear" => Clear, clear(mask: u32) => frame::clear [KEEPS_DERIVED];
    /// glClearColor(r, g, b, a).
    "glClearColor" => ClearColor, clear_color(r: f32, g: f32, b: f32, a: f32) => frame::clear_color [KEEPS_DERIVED];
    /// glClearDepth(depth).
    "glClearDepth" => ClearDepth, clear_depth(depth: f64) => frame::clear_depth [KEEPS_DERIVED];
    /// glMatrixMode(mode).
    "glMatrixMode" => MatrixMode, matrix_mode(mode: u32) => matrix::matrix_mode [KEEPS_DERIVED];
    /// glLoadIdentity().
    "glLoadIdentity" => LoadIdentity, load_identity() => matrix::load_identity [];
    /// glLoadMatrixf/d(m), column-major.
    "glLoadMatrix" => LoadMatrix, load_matrix(m: [f64; 16] as Box<[f64; 16]>) => matrix::load_matrix [];
    /// glMultMatrixf/d(m), column-major.
    "glMultMatrix" => MultMatrix, mult_matrix(m: [f64; 16] as Box<[f64; 16]>) => matrix::mult_matrix [];
    /// glRotatef/d(angle in degrees, x, y, z).
    "glRotate" => Rotate, rotate(angle: f64, x: f64, y: f64, z: f64) => matrix::rotate [];
    /// glTranslatef/d(x, y, z).
    "glTranslate" => Translate, translate(x: f64, y: f64, z: f64) => matrix::translate [];
    /// glScalef/d(x, y, z).
    "glScale" => Scale, scale(x: f64, y: f64, z: f64) => matrix::scale [];
    /// glPushMatrix().
    "glPushMatrix" => PushMatrix, push_matrix() => matrix::push_matrix [KEEPS_DERIVED];
    /// glPopMatrix().
    "glPopMatrix" => PopMatrix, pop_matrix() => matrix::pop_matrix [];
    /// glOrtho(l, r, b, t, n, f).
    "glOrtho" => Ortho, ortho(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) => matrix::ortho [];
    /// glFrustum(l, r, b, t, n, f).
    "glFrustum" => Frustum, frustum(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) => matrix::frustum [];
    /// glViewport(x, y, width, height).
    "glViewport" => Viewport, viewport(x: i32, y: i32, width: i32, height: i32) => matrix::viewport [];
    /// glDepthRange(near, far).
    "glDepthRange" => DepthRange, depth_range(near: f64, far: f64) => matrix::depth_range [];
    /// glDepthFunc(func).
    "glDepthFunc" => DepthFunc, depth_func(func: u32) => fragment::depth_func [];
    /// glDepthMask(flag).
    "glDepthMask" => DepthMask, depth_mask(flag: bool) => frame::depth_mask [];
    /// glShadeModel(mode).
    "glShadeModel" => ShadeModel, shade_model(mode: u32) => lighting::shade_model [];
    /// glPolygonMode(face, mode).
    "glPolygonMode" => PolygonMode, polygon_mode(face: u32, mode: u32) => raster::polygon_mode [];
    /// glFrontFace(mode).
    "glFrontFace" => FrontFace, front_face(mode: u32) => raster::front_face [];
    /// glCullFace(mode).
    "glCullFace" => CullFace, cull_face(mode: u32) => raster::cull_face [];
    /// glEnable(cap).
    "glEnable" => Enable, enable(cap: u32) => enable::enable [];
    /// glDisable(cap).
    "glDisable" => Disable, disable(cap: u32) => enable::disable [];
    /// glLightfv(light, pname, params) (single-valued parameters read `params[0]`).
    "glLight" => Light, light(light: u32, pname: u32, params: [f32; 4]) => lighting::light [];
    /// glLightModelfv(pname, params).
    "glLightModel" => LightModel, light_model(pname: u32, params: [f32; 4]) => lighting::light_model [];
    /// glMaterialfv(face, pname, params).
    "glMaterial" => Material, material(face: u32, pname: u32, params: [f32; 4]) => lighting::material [IN_BEGIN];
    /// glColorMaterial(face, mode).
    "glColorMaterial" => ColorMaterial, color_material(face: u32, mode: u32) => lighting::color_material [];
    /// glLineWidth(width).
    "glLineWidth" => LineWidth, line_width(width: f32) => raster::line_width [];
    /// glPointSize(size).
    "glPointSize" => PointSize, point_size(size: f32) => raster::point_size [];
    /// glLineStipple(factor, pattern).
    "glLineStipple" => LineStipple, line_stipple(factor: i32, pattern: u16) => raster::line_stipple [];
    /// glScissor(x, y, width, height).
    "glScissor" => Scissor, scissor(x: i32, y: i32, width: i32, height: i32) => fragment::scissor [];
    /// glAlphaFunc(func, ref): the reference is clamped to [0, 1].
    "glAlphaFunc" => AlphaFunc, alpha_func(func: u32, reference: f32) => fragment::alpha_func [];
    /// glBlendFunc(sfactor, dfactor).
    "glBlendFunc" => BlendFunc, blend_func(src: u32, dst: u32) => fragment::blend_func [];
    /// glRasterPos4f/d (all glRasterPos forms come here, z = 0 and w = 1 filled in).
    "glRasterPos" => RasterPos, raster_pos4(x: f64, y: f64, z: f64, w: f64) => pixels::raster_pos [KEEPS_DERIVED];
    /// glWindowPos3d (GL_ARB_window_pos; all glWindowPos*ARB forms come here, z = 0 filled
    /// in): the raster position in window coordinates, always valid, z mapped into the depth
    /// range, the current colour and texture coordinates taken as they are.
    "glWindowPos" => WindowPos, window_pos3(x: f64, y: f64, z: f64) => pixels::window_pos [KEEPS_DERIVED];
    /// glBitmap(width, height, xorig, yorig, xmove, ymove, bitmap): rows bottom first, read
    /// under glPixelStore's GL_UNPACK_* settings (most significant bit leftmost unless
    /// GL_UNPACK_LSB_FIRST). The list keeps the bits as they were read.
    "glBitmap" => Bitmap, bitmap(width: i32, height: i32, xorig: f32, yorig: f32, xmove: f32, ymove: f32, bits: Vec<u8>) => pixels::bitmap [UNPACK KEEPS_DERIVED];
    /// glDrawPixels(width, height, format, type, data): every format and type of OpenGL 1.2
    /// (colour, depth, stencil, colour index under the default maps), rows bottom first, read
    /// under glPixelStore's GL_UNPACK_* settings ([`crate::pixels`]).
    "glDrawPixels" => DrawPixels, draw_pixels(width: i32, height: i32, format: u32, kind: u32, data: Vec<u8>) => pixels::draw_pixels [UNPACK KEEPS_DERIVED];
    /// glCopyPixels(x, y, width, height, GL_COLOR): the colour rectangle drawn again at the
    /// raster position, zoomed, through the fragment operations (GL_DEPTH and GL_STENCIL
    /// copies are not implemented: GL_INVALID_ENUM).
    "glCopyPixels" => CopyPixels, copy_pixels(x: i32, y: i32, width: i32, height: i32, kind: u32) => pixels::copy_pixels [KEEPS_DERIVED];
    /// glPixelZoom(xfactor, yfactor).
    "glPixelTransfer" => PixelTransfer, pixel_transfer(pname: u32, param: f64) => pixels::pixel_transfer [KEEPS_DERIVED];
    /// glPixelMap{fv,uiv,usv}(map, size, values): `values` as floats (the C ABI converts the
    /// integer forms).
    "glPixelMap" => PixelMap, pixel_map(map: u32, values: Vec<f64>) => pixels::pixel_map [KEEPS_DERIVED];
    /// glPixelZoom(x, y).
    "glPixelZoom" => PixelZoom, pixel_zoom(x: f32, y: f32) => pixels::pixel_zoom [KEEPS_DERIVED];
    /// glPixelStorei(pname, param): every GL_UNPACK_* and GL_PACK_* parameter (alignment 1, 2,
    /// 4 or 8; the counts not negative).
    "glPixelStore" => PixelStore, pixel_store(pname: u32, param: i32) => pixels::pixel_store [CLIENT KEEPS_DERIVED];
    /// glFogfv/glFogi(pname, params): GL_FOG_MODE (GL_LINEAR, GL_EXP, GL_EXP2 as a number),
    /// GL_FOG_DENSITY, GL_FOG_START, GL_FOG_END (`params[0]`) or GL_FOG_COLOR.
    "glFog" => Fog, fog(pname: u32, params: [f32; 4]) => fragment::fog [];
    /// glClipPlane(plane, equation): the plane (a, b, c, d) in object coordinates, stored in eye
    /// coordinates by the inverse of the current modelview matrix.
    "glClipPlane" => ClipPlane, clip_plane(plane: u32, equation: [f64; 4]) => matrix::clip_plane [];
    /// glPolygonOffset(factor, units).
    "glPolygonOffset" => PolygonOffset, polygon_offset(factor: f32, units: f32) => raster::polygon_offset [];
    /// glStencilFunc(func, ref, mask).
    "glStencilFunc" => StencilFunc, stencil_func(func: u32, reference: i32, mask: u32) => fragment::stencil_func [];
    /// glStencilOp(sfail, dpfail, dppass).
    "glStencilOp" => StencilOp, stencil_op(fail: u32, depth_fail: u32, pass: u32) => fragment::stencil_op [];
    /// glStencilMask(mask).
    "glStencilMask" => StencilMask, stencil_mask(mask: u32) => frame::stencil_mask [];
    /// glClearStencil(s).
    "glClearStencil" => ClearStencil, clear_stencil(s: i32) => frame::clear_stencil [KEEPS_DERIVED];
    /// glClearAccum(r, g, b, a).
    "glClearAccum" => ClearAccum, clear_accum(r: f32, g: f32, b: f32, a: f32) => frame::clear_accum [KEEPS_DERIVED];
    /// glAccum(op, value).
    "glAccum" => Accum, accum(op: u32, value: f32) => frame::accum [KEEPS_DERIVED];
    /// glCallList(list).
    "glCallList" => CallList, call_list(list: u32) => lists::call_list [IN_BEGIN KEEPS_DERIVED];
    /// glCallLists(n, type, lists): each name plus the list base, in order (the C ABI converts
    /// the typed array to these names).
    "glCallLists" => CallLists, call_lists(lists: Vec<u32>) => lists::call_lists [IN_BEGIN KEEPS_DERIVED];
    /// glListBase(base).
    "glListBase" => ListBase, list_base(base: u32) => lists::list_base [KEEPS_DERIVED];
    /// glDrawBuffer(mode): GL_FRONT, GL_BACK, GL_LEFT, GL_FRONT_LEFT, GL_BACK_LEFT,
    /// GL_FRONT_AND_BACK or GL_NONE. There is one colour buffer (a double-buffered GLUT window
    /// presents it at glutSwapBuffers), so every mode draws into it.
    "glDrawBuffer" => DrawBuffer, draw_buffer(mode: u32) => frame::draw_buffer [];
    /// glReadBuffer(mode): GL_FRONT, GL_BACK, GL_LEFT, GL_FRONT_LEFT or GL_BACK_LEFT, all the one
    /// colour buffer.
    "glReadBuffer" => ReadBuffer, read_buffer(mode: u32) => frame::read_buffer [KEEPS_DERIVED];
    /// glHint(target, mode): checked and recorded; grafika always renders its nicest.
    "glHint" => Hint, hint(target: u32, mode: u32) => raster::hint [KEEPS_DERIVED];
    /// glColorMask(red, green, blue, alpha).
    "glColorMask" => ColorMask, color_mask(red: bool, green: bool, blue: bool, alpha: bool) => frame::color_mask [];
    /// glIndexMask(mask): colour-index mode only; without effect here.
    "glIndexMask" => IndexMask, index_mask(mask: u32) => frame::index_mask [KEEPS_DERIVED];
    /// glLogicOp(opcode).
    "glLogicOp" => LogicOp, logic_op(opcode: u32) => fragment::logic_op [];
    /// glBlendColor(r, g, b, a).
    "glBlendColor" => BlendColor, blend_color(r: f32, g: f32, b: f32, a: f32) => fragment::blend_color [];
    /// glBlendEquation(mode).
    "glBlendEquation" => BlendEquation, blend_equation(mode: u32) => fragment::blend_equation [];
    /// glLoadTransposeMatrixf/d(m), row-major.
    "glLoadTransposeMatrix" => LoadTransposeMatrix, load_transpose_matrix(m: [f64; 16] as Box<[f64; 16]>) => matrix::load_transpose_matrix [];
    /// glMultTransposeMatrixf/d(m), row-major.
    "glMultTransposeMatrix" => MultTransposeMatrix, mult_transpose_matrix(m: [f64; 16] as Box<[f64; 16]>) => matrix::mult_transpose_matrix [];
    /// glPushAttrib(mask): the attribute groups of `mask` saved.
    "glPushAttrib" => PushAttrib, push_attrib(mask: u32) => attrib::push_attrib [KEEPS_DERIVED];
    /// glPopAttrib(): the groups the matching glPushAttrib saved restored.
    "glPopAttrib" => PopAttrib, pop_attrib() => attrib::pop_attrib [];
    /// glPushClientAttrib(mask): GL_CLIENT_PIXEL_STORE_BIT saves the pixel-store state,
    /// GL_CLIENT_VERTEX_ARRAY_BIT the vertex arrays.
    "glPushClientAttrib" => PushClientAttrib, push_client_attrib(mask: u32) => attrib::push_client_attrib [CLIENT KEEPS_DERIVED];
    /// glPopClientAttrib().
    "glPopClientAttrib" => PopClientAttrib, pop_client_attrib() => attrib::pop_client_attrib [CLIENT KEEPS_DERIVED];
    /// glTexCoord{1234}{sifd}\[v\](s, t, r, q): texture unit 0's current coordinates.
    "glTexCoord" => TexCoord, tex_coord4(s: f32, t: f32, r: f32, q: f32) => texture::tex_coord [IN_BEGIN KEEPS_DERIVED];
    /// glMultiTexCoord{1234}{sifd}\[v\](target, s, t, r, q) (OpenGL 1.3).
    "glMultiTexCoord" => MultiTexCoord, multi_tex_coord4(target: u32, s: f32, t: f32, r: f32, q: f32) => texture::multi_tex_coord [IN_BEGIN KEEPS_DERIVED];
    /// glActiveTexture(texture): the unit texture state calls address (OpenGL 1.3).
    "glActiveTexture" => ActiveTexture, active_texture(texture: u32) => texture::active_texture [KEEPS_DERIVED];
    /// glClientActiveTexture(texture): the unit glTexCoordPointer addresses (OpenGL 1.3).
    "glClientActiveTexture" => ClientActiveTexture, client_active_texture(texture: u32) => texture::client_active_texture [CLIENT KEEPS_DERIVED];
    /// glBindTexture(target, texture).
    "glBindTexture" => BindTexture, bind_texture(target: u32, texture: u32) => texture::bind_texture [];
    /// glPrioritizeTextures(n, textures, priorities): accepted; every texture is resident.
    "glPrioritizeTextures" => PrioritizeTextures, prioritize_textures(textures: Vec<u32>, priorities: Vec<u32>) => texture::prioritize_textures [KEEPS_DERIVED];
    /// glTexImage1D(target, level, internalformat, width, border, format, type, pixels).
    "glTexImage1D" => TexImage1D, tex_image_1d_call(a: TexImage as Box<TexImage>) => texture_image::tex_image_1d [UNPACK];
    /// glTexImage2D(target, level, internalformat, width, height, border, format, type, pixels).
    "glTexImage2D" => TexImage2D, tex_image_2d_call(a: TexImage as Box<TexImage>) => texture_image::tex_image_2d [UNPACK];
    /// glTexImage3D(target, level, internalformat, width, height, depth, border, format, type, pixels).
    "glTexImage3D" => TexImage3D, tex_image_3d_call(a: TexImage as Box<TexImage>) => texture_image::tex_image_3d [UNPACK];
    /// glTexSubImage1D(target, level, xoffset, width, format, type, pixels). For each
    /// glTexSubImage, empty data (a C null pointer) is checked as the call and writes nothing.
    "glTexSubImage1D" => TexSubImage1D, tex_sub_image_1d_call(a: TexSubImage as Box<TexSubImage>) => texture_image::tex_sub_image_1d [UNPACK];
    /// glTexSubImage2D(target, level, xoffset, yoffset, width, height, format, type, pixels).
    "glTexSubImage2D" => TexSubImage2D, tex_sub_image_2d_call(a: TexSubImage as Box<TexSubImage>) => texture_image::tex_sub_image_2d [UNPACK];
    /// glTexSubImage3D(target, level, xoffset, yoffset, zoffset, width, height, depth, format, type, pixels).
    "glTexSubImage3D" => TexSubImage3D, tex_sub_image_3d_call(a: TexSubImage as Box<TexSubImage>) => texture_image::tex_sub_image_3d [UNPACK];
    /// glCopyTexImage1D(target, level, internalformat, x, y, width, border).
    "glCopyTexImage1D" => CopyTexImage1D, copy_tex_image_1d(target: u32, level: i32, internal_format: i32, x: i32, y: i32, width: i32, border: i32) => texture_copy::copy_tex_image_1d [];
    /// glCopyTexImage2D(target, level, internalformat, x, y, width, height, border).
    "glCopyTexImage2D" => CopyTexImage2D, copy_tex_image_2d(target: u32, level: i32, internal_format: i32, x: i32, y: i32, width: i32, height: i32, border: i32) => texture_copy::copy_tex_image_2d [];
    /// glCopyTexSubImage1D(target, level, xoffset, x, y, width).
    "glCopyTexSubImage1D" => CopyTexSubImage1D, copy_tex_sub_image_1d(target: u32, level: i32, xoffset: i32, x: i32, y: i32, width: i32) => texture_copy::copy_tex_sub_image_1d [];
    /// glCopyTexSubImage2D(target, level, xoffset, yoffset, x, y, width, height).
    "glCopyTexSubImage2D" => CopyTexSubImage2D, copy_tex_sub_image_2d(target: u32, level: i32, xoffset: i32, yoffset: i32, x: i32, y: i32, width: i32, height: i32) => texture_copy::copy_tex_sub_image_2d [];
    /// glCopyTexSubImage3D(target, level, xoffset, yoffset, zoffset, x, y, width, height).
    "glCopyTexSubImage3D" => CopyTexSubImage3D, copy_tex_sub_image_3d(target: u32, level: i32, xoffset: i32, yoffset: i32, zoffset: i32, x: i32, y: i32, width: i32, height: i32) => texture_copy::copy_tex_sub_image_3d [];
    /// glTexParameter{if}\[v\](target, pname, params): enums as their values.
    "glTexParameter" => TexParameter, tex_parameter(target: u32, pname: u32, params: [f32; 4]) => texture::tex_parameter [];
    /// glTexEnv{if}\[v\](GL_TEXTURE_ENV, pname, params).
    "glTexEnv" => TexEnv, tex_env(target: u32, pname: u32, params: [f32; 4]) => texture::tex_env [];
    /// glTexGen{ifd}\[v\](coord, pname, params).
    "glTexGen" => TexGen, tex_gen(coord: u32, pname: u32, params: [f64; 4]) => texture::tex_gen [];
    /// glMap1{fd}(target, u1, u2, stride, order, points).
    "glMap1" => Map1, map1(target: u32, u1: f64, u2: f64, stride: i32, order: i32, points: Vec<f64>) => eval::map1 [];
    /// glMap2{fd}(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points).
    "glMap2" => Map2, map2_call(a: Map2Call as Box<Map2Call>) => eval::map2 [];
    /// glMapGrid1{fd}(n, u1, u2).
    "glMapGrid1" => MapGrid1, map_grid1(n: i32, u1: f32, u2: f32) => eval::map_grid1 [];
    /// glMapGrid2{fd}(nu, u1, u2, nv, v1, v2).
    "glMapGrid2" => MapGrid2, map_grid2(nu: i32, u1: f32, u2: f32, nv: i32, v1: f32, v2: f32) => eval::map_grid2 [];
    /// glEvalCoord1{fd}\[v\](u): a vertex from the enabled one-dimensional maps.
    "glEvalCoord1" => EvalCoord1, eval_coord1(u: f64) => eval::eval_coord1 [IN_BEGIN KEEPS_DERIVED];
    /// glEvalCoord2{fd}\[v\](u, v): a vertex from the enabled two-dimensional maps.
    "glEvalCoord2" => EvalCoord2, eval_coord2(u: f64, v: f64) => eval::eval_coord2 [IN_BEGIN KEEPS_DERIVED];
    /// glEvalPoint1(i).
    "glEvalPoint1" => EvalPoint1, eval_point1(i: i32) => eval::eval_point1 [IN_BEGIN KEEPS_DERIVED];
    /// glEvalPoint2(i, j).
    "glEvalPoint2" => EvalPoint2, eval_point2(i: i32, j: i32) => eval::eval_point2 [IN_BEGIN KEEPS_DERIVED];
    /// glEvalMesh1(mode, i1, i2).
    "glEvalMesh1" => EvalMesh1, eval_mesh1(mode: u32, i1: i32, i2: i32) => eval::eval_mesh1 [KEEPS_DERIVED];
    /// glEvalMesh2(mode, i1, i2, j1, j2).
    "glEvalMesh2" => EvalMesh2, eval_mesh2(mode: u32, i1: i32, i2: i32, j1: i32, j2: i32) => eval::eval_mesh2 [KEEPS_DERIVED];
    /// glSampleCoverage(value, invert).
    "glSampleCoverage" => SampleCoverage, sample_coverage(value: f32, invert: bool) => fragment::sample_coverage [];
    /// glIndex{sifdub}\[v\](c): the current colour index (RGBA mode: kept, without effect).
    "glIndex" => Index, index(c: f32) => vertex::index [IN_BEGIN KEEPS_DERIVED];
    /// glClearIndex(c): RGBA mode: kept, without effect.
    "glClearIndex" => ClearIndex, clear_index(c: f32) => frame::clear_index [KEEPS_DERIVED];
    /// glSelectBuffer(size, buffer): the buffer itself is the C ABI's; here its size.
    "glSelectBuffer" => SelectBuffer, select_buffer(size: i32) => select::select_buffer [IMMEDIATE KEEPS_DERIVED];
    /// glFeedbackBuffer(size, type, buffer): the buffer itself is the C ABI's; here its size
    /// and type.
    "glFeedbackBuffer" => FeedbackBuffer, feedback_buffer(size: i32, kind: u32) => feedback::feedback_buffer [IMMEDIATE KEEPS_DERIVED];
    /// glPassThrough(token).
    "glPassThrough" => PassThrough, pass_through(token: f32) => feedback::pass_through [KEEPS_DERIVED];
    /// glInitNames().
    "glInitNames" => InitNames, init_names() => select::init_names [KEEPS_DERIVED];
    /// glPushName(name).
    "glPushName" => PushName, push_name(name: u32) => select::push_name [KEEPS_DERIVED];
    /// glPopName().
    "glPopName" => PopName, pop_name() => select::pop_name [KEEPS_DERIVED];
    /// glLoadName(name).
    "glLoadName" => LoadName, load_name(name: u32) => select::load_name [KEEPS_DERIVED];
    /// glFlush().
    "glFlush" => Flush, flush() => frame::flush [IMMEDIATE KEEPS_DERIVED];
    /// glFinish().
    "glFinish" => Finish, finish() => frame::finish [IMMEDIATE KEEPS_DERIVED];
}

impl Op {
    /// The call's OpenGL name.
    pub fn name(&self) -> &'static str {
        self.info().name
    }
}

impl Context {
    /// Issues a call: into the display list being compiled, or executed (or both, for
    /// GL_COMPILE_AND_EXECUTE), as its table entry says.
    #[inline]
    pub fn call(&mut self, mut op: Op) {
        let info = op.info();
        // Pixel data is unpacked when the call is made (§5.4: a list keeps the unpacked
        // image), so execution always sees tightly packed rows.
        if info.unpacks() {
            pixels::unpack_rows(self, &mut op);
            texture_image::unpack_op(self, &mut op);
        }
        if let (Some(c), true) = (&mut self.compiling, info.listable()) {
            c.ops.push(op.clone());
            if !c.execute {
                return;
            }
        }
        self.execute(op);
    }

    /// Executes a call (also a display list's ops as glCallList replays them).
    #[inline]
    pub(super) fn execute(&mut self, op: Op) {
        let info = op.info();
        if self.begin.is_some() && !info.in_begin() {
            return self.set_error(gl::INVALID_OPERATION);
        }
        if !info.keeps_derived() {
            self.derived = None;
        }
        self.dispatch(op);
    }
}

/// Arguments for the test that calls every table entry: a value per seed `k` (0 the type's
/// plainest, others spread over valid and invalid values).
#[cfg(test)]
pub(crate) trait SampleArg {
    fn sample(k: u64) -> Self;
}

#[cfg(test)]
mod samples {
    use super::SampleArg;
    const ENUMS: [u32; 12] = [
        0, 0x0001, 0x0004, 0x0B71, 0x0BE2, 0x1700, 0x1701, 0x4000, 0x0404, 0x1B02, 0x8006, 0xFFFF,
    ];
    const VALUES: [f64; 8] = [0.0, 1.0, -1.0, 0.5, 100.0, f64::NAN, f64::INFINITY, -1e30];
    impl SampleArg for u32 {
        fn sample(k: u64) -> u32 {
            ENUMS[k as usize % ENUMS.len()]
        }
    }
    impl SampleArg for i32 {
        fn sample(k: u64) -> i32 {
            [0, 1, -1, 7, 64, i32::MAX, i32::MIN, 3][k as usize % 8]
        }
    }
    impl SampleArg for u16 {
        fn sample(k: u64) -> u16 {
            [0xFFFF, 0x0F0F, 0, 1][k as usize % 4]
        }
    }
    impl SampleArg for bool {
        fn sample(k: u64) -> bool {
            k % 2 == 0
        }
    }
    impl SampleArg for f64 {
        fn sample(k: u64) -> f64 {
            VALUES[k as usize % VALUES.len()]
        }
    }
    impl SampleArg for f32 {
        fn sample(k: u64) -> f32 {
            VALUES[k as usize % VALUES.len()] as f32
        }
    }
    impl<const N: usize> SampleArg for [f64; N] {
        fn sample(k: u64) -> [f64; N] {
            std::array::from_fn(|i| f64::sample(k + i as u64))
        }
    }
    impl<const N: usize> SampleArg for [f32; N] {
        fn sample(k: u64) -> [f32; N] {
            std::array::from_fn(|i| f32::sample(k + i as u64))
        }
    }
    impl<const N: usize> SampleArg for [u8; N] {
        fn sample(k: u64) -> [u8; N] {
            std::array::from_fn(|i| (k as usize * 31 + i) as u8)
        }
    }
    impl SampleArg for Vec<u8> {
        fn sample(k: u64) -> Vec<u8> {
            vec![0xA5; (k as usize * 37) % 200]
        }
    }
    impl SampleArg for super::TexImage {
        fn sample(k: u64) -> super::TexImage {
            let n = [0, 1, 4, 3, 64, -1, 8, 2][k as usize % 8];
            super::TexImage {
                target: [0x0DE0, 0x0DE1, 0x806F, 0x8064, 0][k as usize % 5],
                level: i32::sample(k / 3),
                internal_format: [4, 0x1908, 0x1907, 0x8040, 0, 7][k as usize % 6],
                size: [n, n / 2 + 1, 1],
                border: [0, 1, 2][k as usize % 3],
                format: [0x1908, 0x1907, 0x1909, 0x1902, 0][k as usize % 5],
                kind: [0x1401, 0x1406, 0x8033, 0][k as usize % 4],
                data: (k % 4 != 3).then(|| Vec::<u8>::sample(k)),
            }
        }
    }
    impl SampleArg for super::TexSubImage {
        fn sample(k: u64) -> super::TexSubImage {
            let t = super::TexImage::sample(k);
            super::TexSubImage {
                target: t.target,
                level: t.level,
                offset: [i32::sample(k + 1), i32::sample(k + 2), 0],
                size: t.size,
                format: t.format,
                kind: t.kind,
                data: t.data.unwrap_or_default(),
            }
        }
    }
    impl SampleArg for Vec<f64> {
        fn sample(k: u64) -> Vec<f64> {
            (0..k as usize % 40)
                .map(|i| f64::sample(k + i as u64))
                .collect()
        }
    }
    impl SampleArg for super::Map2Call {
        fn sample(k: u64) -> super::Map2Call {
            super::Map2Call {
                target: [0x0DB7, 0x0DB0, 0x0D97, 0][k as usize % 4],
                u: [f64::sample(k), f64::sample(k + 1)],
                u_layout: [i32::sample(k), [3, 1, 4][k as usize % 3]],
                v: [f64::sample(k + 2), f64::sample(k + 3)],
                v_layout: [[12, 3, -1][k as usize % 3], i32::sample(k + 1)],
                points: Vec::<f64>::sample(k),
            }
        }
    }
    impl SampleArg for Vec<u32> {
        fn sample(k: u64) -> Vec<u32> {
            (0..k as u32 % 5).collect()
        }
    }
}

#[cfg(test)]
mod size {
    /// Every call moves an op (into the list being compiled, into its handler): the large
    /// arrays are boxed so that moving one stays a few words.
    #[test]
    fn an_op_is_small() {
        let size = std::mem::size_of::<super::Op>();
        assert!(size <= 56, "Op is {size} bytes");
    }
}
