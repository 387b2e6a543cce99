//! Executing the op table's calls: validation (the specification's errors), state changes, and
//! drawing through the pipeline at glEnd.

use super::consts as gl;
use super::{Context, Op, MAX_CLIP_PLANES, MAX_LIGHTS, STACK_DEPTHS};
use crate::color::Rgba8;
use crate::math::{vec3, vec4, Mat4};
use crate::pipeline::{
    self, BlendFactor, ColorMaterial, Compare, Face, FogMode, LightingState, Mode, NormalFix,
    PolygonMode, Shading, StencilOp, Vertex, Winding,
};
use crate::raster::style::LineStipple;
use crate::transform::d3;
use crate::view;

fn mode(m: u32) -> Option<Mode> {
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

fn compare(f: u32) -> Option<Compare> {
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
pub(super) fn compare_enum(c: Compare) -> u32 {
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

fn stencil_op(op: u32) -> Option<StencilOp> {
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
pub(super) fn stencil_op_enum(op: StencilOp) -> u32 {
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
pub(super) fn clip_plane_index(plane: u32) -> Option<usize> {
    plane
        .checked_sub(gl::CLIP_PLANE0)
        .map(|k| k as usize)
        .filter(|&k| k < MAX_CLIP_PLANES)
}

fn face(f: u32) -> Option<Face> {
    Some(match f {
        gl::FRONT => Face::Front,
        gl::BACK => Face::Back,
        gl::FRONT_AND_BACK => Face::FrontAndBack,
        _ => return None,
    })
}

fn blend_factor(f: u32, source: bool) -> Option<BlendFactor> {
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

/// Calls allowed between glBegin and glEnd (OpenGL 1.5 §2.6.3).
fn allowed_in_begin(op: &Op) -> bool {
    matches!(
        op,
        Op::Vertex { .. }
            | Op::Color { .. }
            | Op::Normal { .. }
            | Op::Material { .. }
            | Op::CallList { .. }
            | Op::CallLists { .. }
            | Op::End {}
    )
}

fn finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}

impl Context {
    /// The flag of an enable-able capability.
    pub(super) fn cap_mut(&mut self, cap: u32) -> Option<&mut bool> {
        let c = &mut self.caps;
        Some(match cap {
            gl::DEPTH_TEST => &mut c.depth_test,
            gl::CULL_FACE => &mut c.cull_face,
            gl::LIGHTING => &mut c.lighting,
            gl::BLEND => &mut c.blend,
            gl::ALPHA_TEST => &mut c.alpha_test,
            gl::SCISSOR_TEST => &mut c.scissor,
            gl::LINE_STIPPLE => &mut c.line_stipple,
            gl::POLYGON_STIPPLE => &mut c.polygon_stipple,
            gl::LINE_SMOOTH => &mut c.line_smooth,
            gl::POINT_SMOOTH => &mut c.point_smooth,
            gl::NORMALIZE => &mut c.normalize,
            gl::RESCALE_NORMAL => &mut c.rescale_normal,
            gl::COLOR_MATERIAL => &mut c.color_material,
            gl::FOG => &mut c.fog,
            gl::POLYGON_OFFSET_POINT => &mut c.offset_point,
            gl::POLYGON_OFFSET_LINE => &mut c.offset_line,
            gl::POLYGON_OFFSET_FILL => &mut c.offset_fill,
            gl::STENCIL_TEST => &mut c.stencil_test,
            gl::DITHER => &mut c.dither,
            p if clip_plane_index(p).is_some() => {
                &mut c.clip_planes[clip_plane_index(p).expect("checked")]
            }
            l if (gl::LIGHT0..gl::LIGHT0 + MAX_LIGHTS as u32).contains(&l) => {
                &mut c.lights[(l - gl::LIGHT0) as usize]
            }
            _ => return None,
        })
    }

    fn current_stack(&mut self) -> &mut Vec<Mat4> {
        &mut self.stacks[self.matrix_mode]
    }

    /// Multiplies the current matrix by `m` on the right (as every GL matrix call does).
    fn multiply(&mut self, m: Mat4) {
        let top = self.current_stack().last_mut().expect("never empty");
        *top = *top * m;
    }

    pub(super) fn execute(&mut self, op: Op) {
        if self.begin.is_some() && !allowed_in_begin(&op) {
            return self.set_error(gl::INVALID_OPERATION);
        }
        match op {
            Op::Begin { mode: m } => match mode(m) {
                None => self.set_error(gl::INVALID_ENUM),
                Some(m) => {
                    self.vertices.clear();
                    self.begin = Some(m);
                }
            },
            Op::End {} => match self.begin.take() {
                None => self.set_error(gl::INVALID_OPERATION),
                Some(m) => {
                    let vertices = std::mem::take(&mut self.vertices);
                    self.draw(m, &vertices);
                    self.vertices = vertices;
                }
            },
            Op::Vertex { x, y, z, w } => {
                // Outside glBegin/glEnd a vertex does nothing (it is undefined; ignoring is safe).
                if self.begin.is_some() {
                    self.push_vertex(x, y, z, w);
                }
            }
            Op::Color { r, g, b, a } => self.set_color([r, g, b, a]),
            Op::Normal { x, y, z } => self.normal = vec3(x, y, z),
            Op::EdgeFlag { flag } => self.edge_flag = flag,
            Op::PolygonStipple { mask } => {
                self.polygon_stipple =
                    crate::raster::pattern::Stipple::from_gl_bytes(&mask).expect("128 bytes")
            }
            Op::Rect { x1, y1, x2, y2 } => {
                // glRect = a polygon (x1, y1), (x2, y1), (x2, y2), (x1, y2) at z = 0.
                let corners = [(x1, y1), (x2, y1), (x2, y2), (x1, y2)];
                let vertices: Vec<Vertex> = corners
                    .iter()
                    .map(|&(x, y)| Vertex {
                        position: vec4(x, y, 0.0, 1.0),
                        color: self.color,
                        normal: self.normal,
                        edge_flag: true,
                    })
                    .collect();
                self.draw(Mode::Polygon, &vertices);
            }
            Op::Clear { mask } => {
                let known = gl::COLOR_BUFFER_BIT
                    | gl::DEPTH_BUFFER_BIT
                    | gl::STENCIL_BUFFER_BIT
                    | gl::ACCUM_BUFFER_BIT;
                if mask & !known != 0 {
                    return self.set_error(gl::INVALID_VALUE);
                }
                if mask & gl::COLOR_BUFFER_BIT != 0 {
                    let c = self.clear_color.map(crate::color::to_byte_f32);
                    let color = Rgba8::new(c[0], c[1], c[2], c[3]);
                    self.clear_region(|fb, i| fb.color.pixels_mut()[i] = color);
                }
                if mask & gl::DEPTH_BUFFER_BIT != 0 && self.state.depth_write {
                    let d = self.clear_depth as f32;
                    self.clear_region(|fb, i| fb.depth[i] = d);
                }
                if mask & gl::STENCIL_BUFFER_BIT != 0 && !self.fb.stencil.is_empty() {
                    let (value, keep) = (self.clear_stencil, !self.stencil.write_mask);
                    self.clear_region(|fb, i| {
                        let s = &mut fb.stencil[i];
                        *s = (*s & keep) | (value & !keep);
                    });
                }
            }
            Op::ClearColor { r, g, b, a } => {
                self.clear_color =
                    [r, g, b, a].map(|c| if c.is_nan() { 0.0 } else { c.clamp(0.0, 1.0) })
            }
            Op::ClearDepth { depth } => {
                self.clear_depth = if depth.is_nan() {
                    0.0
                } else {
                    depth.clamp(0.0, 1.0)
                }
            }
            Op::MatrixMode { mode } => match mode {
                gl::MODELVIEW => self.matrix_mode = 0,
                gl::PROJECTION => self.matrix_mode = 1,
                gl::TEXTURE => self.matrix_mode = 2,
                _ => self.set_error(gl::INVALID_ENUM),
            },
            Op::LoadIdentity {} => {
                *self.current_stack().last_mut().expect("never empty") = Mat4::identity()
            }
            Op::LoadMatrix { m } => {
                *self.current_stack().last_mut().expect("never empty") = Mat4::from_gl(m)
            }
            Op::MultMatrix { m } => self.multiply(Mat4::from_gl(m)),
            Op::Rotate { angle, x, y, z } => {
                // A zero axis leaves the matrix as it is (Mesa's behaviour; the result is undefined).
                if let Ok(r) = d3::rotate_gl(angle, x, y, z) {
                    if finite(&[angle]) {
                        self.multiply(r);
                    }
                }
            }
            Op::Translate { x, y, z } => self.multiply(d3::translate(vec3(x, y, z))),
            Op::Scale { x, y, z } => self.multiply(d3::scale(vec3(x, y, z))),
            Op::PushMatrix {} => {
                let (k, top) = (self.matrix_mode, self.top(self.matrix_mode));
                if self.stacks[k].len() >= STACK_DEPTHS[k] {
                    return self.set_error(gl::STACK_OVERFLOW);
                }
                self.stacks[k].push(top);
            }
            Op::PopMatrix {} => {
                let k = self.matrix_mode;
                if self.stacks[k].len() <= 1 {
                    return self.set_error(gl::STACK_UNDERFLOW);
                }
                self.stacks[k].pop();
            }
            Op::Ortho { l, r, b, t, n, f } => match view::gl::ortho(l, r, b, t, n, f) {
                Ok(m) => self.multiply(m),
                Err(_) => self.set_error(gl::INVALID_VALUE),
            },
            Op::Frustum { l, r, b, t, n, f } => match view::gl::frustum(l, r, b, t, n, f) {
                Ok(m) => self.multiply(m),
                Err(_) => self.set_error(gl::INVALID_VALUE),
            },
            Op::Viewport {
                x,
                y,
                width,
                height,
            } => {
                if width < 0 || height < 0 {
                    return self.set_error(gl::INVALID_VALUE);
                }
                // Clamped to the implementation's maximum, as the specification allows.
                self.state.viewport = pipeline::Rect {
                    x,
                    y,
                    width: width.min(16384),
                    height: height.min(16384),
                };
            }
            Op::DepthRange { near, far } => {
                let c = |v: f64| if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) };
                self.state.depth_range = (c(near), c(far));
            }
            Op::DepthFunc { func } => match compare(func) {
                Some(c) => self.depth_func = c,
                None => self.set_error(gl::INVALID_ENUM),
            },
            Op::DepthMask { flag } => self.state.depth_write = flag,
            Op::AlphaFunc { func, reference } => match compare(func) {
                Some(c) => {
                    let r = if reference.is_nan() {
                        0.0
                    } else {
                        reference.clamp(0.0, 1.0)
                    };
                    self.alpha_func = (c, r);
                }
                None => self.set_error(gl::INVALID_ENUM),
            },
            Op::ShadeModel { mode } => match mode {
                gl::FLAT => self.state.shading = Shading::Flat,
                gl::SMOOTH => self.state.shading = Shading::Gouraud,
                _ => self.set_error(gl::INVALID_ENUM),
            },
            Op::PolygonMode { face: f, mode } => {
                let m = match mode {
                    gl::POINT => PolygonMode::Point,
                    gl::LINE => PolygonMode::Line,
                    gl::FILL => PolygonMode::Fill,
                    _ => return self.set_error(gl::INVALID_ENUM),
                };
                match face(f) {
                    Some(Face::Front) => self.state.polygon_mode[0] = m,
                    Some(Face::Back) => self.state.polygon_mode[1] = m,
                    Some(Face::FrontAndBack) => self.state.polygon_mode = [m; 2],
                    None => self.set_error(gl::INVALID_ENUM),
                }
            }
            Op::FrontFace { mode } => match mode {
                gl::CCW => self.state.front_face = Winding::CounterClockwise,
                gl::CW => self.state.front_face = Winding::Clockwise,
                _ => self.set_error(gl::INVALID_ENUM),
            },
            Op::CullFace { mode } => match face(mode) {
                Some(f) => self.cull_face = f,
                None => self.set_error(gl::INVALID_ENUM),
            },
            Op::Enable { cap } | Op::Disable { cap } => {
                let on = matches!(op, Op::Enable { .. });
                match self.cap_mut(cap) {
                    Some(flag) => *flag = on,
                    None => self.set_error(gl::INVALID_ENUM),
                }
            }
            Op::Light {
                light,
                pname,
                params,
            } => self.set_light(light, pname, params),
            Op::LightModel { pname, params } => match pname {
                gl::LIGHT_MODEL_AMBIENT => self.light_model.ambient = params,
                gl::LIGHT_MODEL_LOCAL_VIEWER => self.light_model.local_viewer = params[0] != 0.0,
                gl::LIGHT_MODEL_TWO_SIDE => self.light_model.two_side = params[0] != 0.0,
                _ => self.set_error(gl::INVALID_ENUM),
            },
            Op::Material {
                face: f,
                pname,
                params,
            } => {
                let faces: &[usize] = match face(f) {
                    Some(Face::Front) => &[0],
                    Some(Face::Back) => &[1],
                    Some(Face::FrontAndBack) => &[0, 1],
                    None => return self.set_error(gl::INVALID_ENUM),
                };
                if pname == gl::SHININESS && !(0.0..=128.0).contains(&params[0]) {
                    return self.set_error(gl::INVALID_VALUE);
                }
                for &k in faces {
                    let m = &mut self.materials[k];
                    match pname {
                        gl::AMBIENT => m.ambient = params,
                        gl::DIFFUSE => m.diffuse = params,
                        gl::SPECULAR => m.specular = params,
                        gl::EMISSION => m.emission = params,
                        gl::SHININESS => m.shininess = params[0],
                        gl::AMBIENT_AND_DIFFUSE => {
                            m.ambient = params;
                            m.diffuse = params;
                        }
                        _ => return self.set_error(gl::INVALID_ENUM),
                    }
                }
            }
            Op::ColorMaterial { face: f, mode } => {
                let m = match mode {
                    gl::AMBIENT => ColorMaterial::Ambient,
                    gl::DIFFUSE => ColorMaterial::Diffuse,
                    gl::SPECULAR => ColorMaterial::Specular,
                    gl::EMISSION => ColorMaterial::Emission,
                    gl::AMBIENT_AND_DIFFUSE => ColorMaterial::AmbientAndDiffuse,
                    _ => return self.set_error(gl::INVALID_ENUM),
                };
                if face(f).is_none() {
                    return self.set_error(gl::INVALID_ENUM);
                }
                self.color_material_mode = m;
            }
            Op::LineWidth { width } => {
                if width.is_nan() || width <= 0.0 {
                    return self.set_error(gl::INVALID_VALUE);
                }
                self.state.line_width = width.min(255.0);
            }
            Op::PointSize { size } => {
                if size.is_nan() || size <= 0.0 {
                    return self.set_error(gl::INVALID_VALUE);
                }
                self.state.point_size = size.min(255.0);
            }
            Op::LineStipple { factor, pattern } => self.stipple = LineStipple::new(factor, pattern),
            Op::Scissor {
                x,
                y,
                width,
                height,
            } => {
                if width < 0 || height < 0 {
                    return self.set_error(gl::INVALID_VALUE);
                }
                self.scissor_box = pipeline::Rect {
                    x,
                    y,
                    width,
                    height,
                };
            }
            Op::BlendFunc { src, dst } => match (blend_factor(src, true), blend_factor(dst, false))
            {
                (Some(s), Some(d)) => self.blend_func = (s, d),
                _ => self.set_error(gl::INVALID_ENUM),
            },
            Op::CallList { list } => {
                // Nesting is bounded (GL_MAX_LIST_NESTING is at least 64).
                if self.list_depth >= 64 {
                    return;
                }
                if let Some(ops) = self.lists.get(&list).cloned() {
                    self.list_depth += 1;
                    for op in ops {
                        self.execute(op);
                    }
                    self.list_depth -= 1;
                }
            }
            Op::RasterPos { x, y, z, w } => self.set_raster_pos(x, y, z, w),
            Op::Bitmap {
                width,
                height,
                xorig,
                yorig,
                xmove,
                ymove,
                bits,
            } => self.draw_bitmap(width, height, (xorig, yorig), (xmove, ymove), &bits),
            Op::DrawPixels {
                width,
                height,
                format,
                kind,
                data,
            } => self.draw_pixel_rect(width, height, format, kind, &data),
            Op::CopyPixels {
                x,
                y,
                width,
                height,
                kind,
            } => self.copy_pixel_rect(x, y, width, height, kind),
            Op::PixelZoom { x, y } => {
                if x.is_finite() && y.is_finite() {
                    self.zoom = (x, y);
                }
            }
            Op::PixelStore { pname, param } => self.set_pixel_store(pname, param),
            Op::CallLists { lists } => {
                for name in lists {
                    self.execute(Op::CallList {
                        list: name.wrapping_add(self.list_base),
                    });
                }
            }
            Op::ListBase { base } => self.list_base = base,
            Op::Fog { pname, params } => self.set_fog(pname, params),
            Op::ClipPlane { plane, equation } => {
                let Some(k) = clip_plane_index(plane) else {
                    return self.set_error(gl::INVALID_ENUM);
                };
                // p_eye = p_obj · M⁻¹ (OpenGL 1.5 §2.11); a singular modelview keeps the plane
                // as given (the result is undefined).
                let p = vec4(equation[0], equation[1], equation[2], equation[3]);
                self.clip_planes[k] = match self.top(0).inverse() {
                    Some(inv) => inv.transpose() * p,
                    None => p,
                };
            }
            Op::PolygonOffset { factor, units } => {
                let f = |v: f32| if v.is_nan() { 0.0 } else { v };
                self.polygon_offset = (f(factor), f(units));
            }
            Op::StencilFunc {
                func,
                reference,
                mask,
            } => match compare(func) {
                Some(c) => {
                    self.stencil.func = c;
                    self.stencil.reference = reference.clamp(0, 255) as u8;
                    self.stencil.value_mask = (mask & 0xFF) as u8;
                }
                None => self.set_error(gl::INVALID_ENUM),
            },
            Op::StencilOp {
                fail,
                depth_fail,
                pass,
            } => match (stencil_op(fail), stencil_op(depth_fail), stencil_op(pass)) {
                (Some(f), Some(d), Some(p)) => {
                    self.stencil.fail = f;
                    self.stencil.depth_fail = d;
                    self.stencil.pass = p;
                }
                _ => self.set_error(gl::INVALID_ENUM),
            },
            Op::StencilMask { mask } => self.stencil.write_mask = (mask & 0xFF) as u8,
            Op::ClearStencil { s } => self.clear_stencil = (s & 0xFF) as u8,
            Op::Flush {} | Op::Finish {} => self.presented += 1,
            Op::DrawBuffer { mode } => {
                if !matches!(
                    mode,
                    gl::NONE
                        | gl::FRONT
                        | gl::BACK
                        | gl::LEFT
                        | gl::FRONT_LEFT
                        | gl::BACK_LEFT
                        | gl::FRONT_AND_BACK
                ) {
                    self.set_error(gl::INVALID_ENUM);
                }
            }
            Op::ReadBuffer { mode } => {
                if !matches!(
                    mode,
                    gl::FRONT | gl::BACK | gl::LEFT | gl::FRONT_LEFT | gl::BACK_LEFT
                ) {
                    self.set_error(gl::INVALID_ENUM);
                }
            }
            Op::Hint { target, mode } => {
                let targets = [
                    gl::PERSPECTIVE_CORRECTION_HINT,
                    gl::POINT_SMOOTH_HINT,
                    gl::LINE_SMOOTH_HINT,
                    gl::POLYGON_SMOOTH_HINT,
                    gl::FOG_HINT,
                ];
                if !targets.contains(&target)
                    || !matches!(mode, gl::DONT_CARE | gl::FASTEST | gl::NICEST)
                {
                    self.set_error(gl::INVALID_ENUM);
                }
            }
        }
    }

    /// glLight: position and spot direction are taken into eye coordinates by the current
    /// modelview matrix, as the specification says.
    fn set_light(&mut self, light: u32, pname: u32, p: [f32; 4]) {
        if !(gl::LIGHT0..gl::LIGHT0 + MAX_LIGHTS as u32).contains(&light) {
            return self.set_error(gl::INVALID_ENUM);
        }
        let modelview = self.top(0);
        let l = &mut self.lights[(light - gl::LIGHT0) as usize];
        let f = |v: f32| f64::from(v);
        match pname {
            gl::AMBIENT => l.ambient = p,
            gl::DIFFUSE => l.diffuse = p,
            gl::SPECULAR => l.specular = p,
            gl::POSITION => l.position = modelview * vec4(f(p[0]), f(p[1]), f(p[2]), f(p[3])),
            gl::SPOT_DIRECTION => {
                l.spot_direction = modelview.transform_direction(vec3(f(p[0]), f(p[1]), f(p[2])))
            }
            gl::SPOT_EXPONENT if (0.0..=128.0).contains(&p[0]) => l.spot_exponent = p[0],
            gl::SPOT_CUTOFF if (0.0..=90.0).contains(&p[0]) || p[0] == 180.0 => {
                l.spot_cutoff = p[0]
            }
            gl::CONSTANT_ATTENUATION if p[0] >= 0.0 => l.attenuation[0] = p[0],
            gl::LINEAR_ATTENUATION if p[0] >= 0.0 => l.attenuation[1] = p[0],
            gl::QUADRATIC_ATTENUATION if p[0] >= 0.0 => l.attenuation[2] = p[0],
            gl::SPOT_EXPONENT
            | gl::SPOT_CUTOFF
            | gl::CONSTANT_ATTENUATION
            | gl::LINEAR_ATTENUATION
            | gl::QUADRATIC_ATTENUATION => self.set_error(gl::INVALID_VALUE),
            _ => self.set_error(gl::INVALID_ENUM),
        }
    }

    /// glFog: the specification's errors, then the parameter.
    fn set_fog(&mut self, pname: u32, p: [f32; 4]) {
        match pname {
            gl::FOG_MODE => {
                self.fog.mode = match p[0] {
                    m if m == gl::LINEAR as f32 => FogMode::Linear,
                    m if m == gl::EXP as f32 => FogMode::Exp,
                    m if m == gl::EXP2 as f32 => FogMode::Exp2,
                    _ => return self.set_error(gl::INVALID_ENUM),
                }
            }
            gl::FOG_DENSITY if p[0].is_nan() || p[0] < 0.0 => self.set_error(gl::INVALID_VALUE),
            gl::FOG_DENSITY => self.fog.density = p[0],
            gl::FOG_START | gl::FOG_END if !p[0].is_finite() => self.set_error(gl::INVALID_VALUE),
            gl::FOG_START => self.fog.start = p[0],
            gl::FOG_END => self.fog.end = p[0],
            gl::FOG_COLOR => {
                self.fog.color = p.map(|c| if c.is_nan() { 0.0 } else { c.clamp(0.0, 1.0) })
            }
            _ => self.set_error(gl::INVALID_ENUM),
        }
    }

    /// Writes every pixel of the framebuffer inside the scissor box (when enabled).
    fn clear_region(&mut self, mut write: impl FnMut(&mut pipeline::Framebuffer, usize)) {
        let w = self.width;
        let scissor = self.caps.scissor.then_some(self.scissor_box);
        let (x0, y0, x1, y1) = pipeline::writable_rect(w, self.height, scissor);
        for y in y0..y1 {
            for x in x0..x1 {
                write(&mut self.fb, (y * w + x) as usize);
            }
        }
    }

    /// The pipeline state for the current GL state (the derived state, computed per draw).
    pub(super) fn pipeline_state(&self) -> pipeline::State {
        let mut st = self.state.clone();
        st.modelview = self.top(0);
        st.projection = self.top(1);
        st.depth_test = self.caps.depth_test.then_some(self.depth_func);
        st.alpha_test = self.caps.alpha_test.then_some(self.alpha_func);
        st.cull = self.caps.cull_face.then_some(self.cull_face);
        st.blend = self.caps.blend.then_some(self.blend_func);
        st.scissor = self.caps.scissor.then_some(self.scissor_box);
        st.line_stipple = self.caps.line_stipple.then_some(self.stipple);
        st.polygon_stipple = self.caps.polygon_stipple.then_some(self.polygon_stipple);
        st.line_smooth = self.caps.line_smooth;
        st.point_smooth = self.caps.point_smooth;
        st.fog = self.caps.fog.then_some(self.fog);
        st.stencil = self.caps.stencil_test.then_some(self.stencil);
        let c = &self.caps;
        st.polygon_offset =
            (c.offset_point || c.offset_line || c.offset_fill).then_some(pipeline::PolygonOffset {
                factor: self.polygon_offset.0,
                units: self.polygon_offset.1,
                point: c.offset_point,
                line: c.offset_line,
                fill: c.offset_fill,
            });
        st.clip_planes = (0..MAX_CLIP_PLANES)
            .filter(|&k| c.clip_planes[k])
            .map(|k| self.clip_planes[k])
            .collect();
        st.normal_fix = if self.caps.normalize {
            NormalFix::Normalize
        } else if self.caps.rescale_normal {
            NormalFix::Rescale
        } else {
            NormalFix::None
        };
        st.lighting = self.caps.lighting.then(|| LightingState {
            lights: (0..MAX_LIGHTS)
                .filter(|&i| self.caps.lights[i])
                .map(|i| self.lights[i])
                .collect(),
            front: self.materials[0],
            back: self.materials[1],
            model: self.light_model,
            color_material: self.caps.color_material.then_some(self.color_material_mode),
        });
        st
    }

    /// glColor's effect: the current colour, clamped (NaN as 0).
    pub(super) fn set_color(&mut self, c: [f32; 4]) {
        self.color = c.map(|c| if c.is_nan() { 0.0 } else { c.clamp(0.0, 1.0) });
    }

    /// glVertex's effect inside glBegin/glEnd: a vertex with the current colour and normal.
    pub(super) fn push_vertex(&mut self, x: f64, y: f64, z: f64, w: f64) {
        let v = Vertex {
            position: vec4(x, y, z, w),
            color: self.color,
            normal: self.normal,
            edge_flag: true,
        };
        self.vertices.push(v);
    }

    fn draw(&mut self, m: Mode, vertices: &[Vertex]) {
        let st = self.pipeline_state();
        pipeline::draw(&mut self.fb, &st, m, vertices);
    }
}
