//! The queries (OpenGL 1.5 §6): glIsEnabled, glGetString, glGet* and the per-object getters
//! (glGetClipPlane, glGetMaterial, glGetLight, glGetPolygonStipple). Between glBegin and glEnd
//! each sets GL_INVALID_OPERATION; an unknown name sets GL_INVALID_ENUM.

use super::{arrays, consts, ops, Context, MatrixStack, CLIP_PLANES, LIGHTS};

/// GL_EXTENSIONS: the extensions grafika implements in full — the ARB extensions OpenGL 1.3
/// took into its core with their ARB-suffixed entry points and enums (the same values), and
/// the older ones of the pixel and texture paths whose enums are the core ones, and the 1.x-era
/// extensions of `grafika-capi`'s glext entry points (3D textures, window positions, counted
/// vertex arrays, buffer objects).
pub const EXTENSION_NAMES: &str = "GL_ARB_multitexture GL_ARB_texture_cube_map \
     GL_ARB_texture_env_add GL_ARB_texture_env_combine GL_ARB_texture_env_dot3 \
     GL_ARB_texture_border_clamp GL_ARB_texture_mirrored_repeat GL_EXT_bgra \
     GL_EXT_packed_pixels GL_EXT_rescale_normal GL_EXT_texture_edge_clamp \
     GL_SGIS_texture_edge_clamp GL_SGIS_texture_lod GL_EXT_texture3D GL_ARB_window_pos \
     GL_EXT_vertex_array GL_ARB_vertex_buffer_object GL_EXT_packed_depth_stencil GL_SGIS_generate_mipmap GL_ARB_pixel_buffer_object \
     GL_ARB_map_buffer_range";

impl Context {
    /// glIsEnabled(cap); GL_INVALID_ENUM (and false) for an unknown one.
    pub fn is_enabled(&mut self, cap: u32) -> bool {
        if self.refused_in_begin() {
            return false;
        }
        if let Some(a) = arrays::Array::from_gl(cap) {
            return self.client_state_enabled(a);
        }
        match self.cap_mut(cap) {
            Some(flag) => *flag,
            None => {
                self.set_error(consts::INVALID_ENUM);
                false
            }
        }
    }

    /// glGetString(name): vendor "grafika", version 1.3, and the extensions whose every entry
    /// point and enum grafika has ([`EXTENSION_NAMES`]).
    pub fn get_string(&mut self, name: u32) -> Option<&'static str> {
        if self.refused_in_begin() {
            return None;
        }
        match name {
            consts::VENDOR => Some("grafika"),
            consts::RENDERER => Some("grafika software rasterizer"),
            consts::VERSION => Some("1.3 grafika"),
            consts::EXTENSIONS => Some(EXTENSION_NAMES),
            _ => {
                self.set_error(consts::INVALID_ENUM);
                None
            }
        }
    }

    /// glGetDoublev(pname): the values, or empty with GL_INVALID_ENUM (GL_INVALID_OPERATION
    /// between glBegin and glEnd).
    pub fn get_doublev(&mut self, pname: u32) -> Vec<f64> {
        if self.refused_in_begin() {
            return Vec::new();
        }
        let flag = |b: bool| vec![f64::from(u8::from(b))];
        let values = match pname {
            consts::MODELVIEW_MATRIX => self.top(MatrixStack::Modelview).m.to_vec(),
            consts::TRANSPOSE_MODELVIEW_MATRIX => {
                self.top(MatrixStack::Modelview).transpose().m.to_vec()
            }
            consts::TRANSPOSE_PROJECTION_MATRIX => {
                self.top(MatrixStack::Projection).transpose().m.to_vec()
            }
            consts::TRANSPOSE_TEXTURE_MATRIX => {
                self.top(MatrixStack::Texture).transpose().m.to_vec()
            }
            consts::COLOR_WRITEMASK => self.color_mask.map(|b| f64::from(u8::from(b))).to_vec(),
            consts::INDEX_WRITEMASK => vec![f64::from(self.index_mask)],
            consts::LOGIC_OP_MODE => vec![f64::from(ops::enums::logic_op_enum(self.logic_op))],
            consts::BLEND_COLOR => self.blend_color.iter().map(|&v| f64::from(v)).collect(),
            consts::BLEND_EQUATION => {
                vec![f64::from(ops::enums::blend_equation_enum(
                    self.blend_equation,
                ))]
            }
            consts::BLEND_SRC => vec![f64::from(ops::enums::blend_factor_enum(self.blend_func.0))],
            consts::BLEND_DST => vec![f64::from(ops::enums::blend_factor_enum(self.blend_func.1))],
            consts::EDGE_FLAG => flag(self.edge_flag),
            consts::ATTRIB_STACK_DEPTH => vec![self.attrib_stack.len() as f64],
            consts::CLIENT_ATTRIB_STACK_DEPTH => vec![self.client_attrib_stack.len() as f64],
            consts::MAX_ATTRIB_STACK_DEPTH | consts::MAX_CLIENT_ATTRIB_STACK_DEPTH => {
                vec![ops::attrib::MAX_DEPTH as f64]
            }
            consts::PROJECTION_MATRIX => self.top(MatrixStack::Projection).m.to_vec(),
            consts::TEXTURE_MATRIX => self.top(MatrixStack::Texture).m.to_vec(),
            consts::VIEWPORT => {
                let v = self.viewport;
                vec![v.x.into(), v.y.into(), v.width.into(), v.height.into()]
            }
            consts::MAX_MODELVIEW_STACK_DEPTH => vec![MatrixStack::Modelview.max_depth() as f64],
            consts::MAX_PROJECTION_STACK_DEPTH => {
                vec![MatrixStack::Projection.max_depth() as f64]
            }
            consts::MAX_TEXTURE_STACK_DEPTH => vec![MatrixStack::Texture.max_depth() as f64],
            consts::MODELVIEW_STACK_DEPTH => vec![self.stack(MatrixStack::Modelview).len() as f64],
            consts::PROJECTION_STACK_DEPTH => {
                vec![self.stack(MatrixStack::Projection).len() as f64]
            }
            consts::TEXTURE_STACK_DEPTH => vec![self.stack(MatrixStack::Texture).len() as f64],
            consts::MAX_LIGHTS => vec![LIGHTS as f64],
            consts::DRAW_BUFFER => vec![f64::from(self.draw_buffer)],
            consts::READ_BUFFER => vec![f64::from(self.colors.read)],
            consts::DOUBLEBUFFER => vec![f64::from(u8::from(self.colors.double))],
            consts::LIGHT_MODEL_AMBIENT => self.light_model.ambient.map(f64::from).to_vec(),
            consts::LIGHT_MODEL_LOCAL_VIEWER => flag(self.light_model.local_viewer),
            consts::LIGHT_MODEL_TWO_SIDE => flag(self.light_model.two_side),
            consts::LIGHT_MODEL_COLOR_CONTROL => {
                vec![f64::from(if self.light_model.separate_specular {
                    consts::SEPARATE_SPECULAR_COLOR
                } else {
                    consts::SINGLE_COLOR
                })]
            }
            consts::POINT_SIZE_RANGE => vec![1.0, 255.0],
            consts::POINT_SIZE_GRANULARITY => vec![1.0],
            consts::LINE_WIDTH_RANGE => vec![1.0, 255.0],
            consts::LINE_WIDTH_GRANULARITY => vec![1.0],
            consts::POINT_SIZE => vec![self.point_size.into()],
            consts::LINE_WIDTH => vec![self.line_width.into()],
            consts::MATRIX_MODE => vec![f64::from(self.matrix_mode.gl_enum())],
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
            consts::ALPHA_TEST_FUNC => vec![f64::from(ops::enums::compare_enum(self.alpha_func.0))],
            consts::ALPHA_TEST_REF => vec![self.alpha_func.1.into()],
            consts::LIST_BASE => vec![f64::from(self.list_base)],
            other if self.transfer_state(other).is_some() => {
                self.transfer_state(other).expect("checked")
            }
            consts::ZOOM_X => vec![self.zoom.0.into()],
            consts::ZOOM_Y => vec![self.zoom.1.into()],
            consts::UNPACK_ALIGNMENT => vec![self.unpack.alignment as f64],
            consts::PACK_ALIGNMENT => vec![self.pack.alignment as f64],
            consts::UNPACK_ROW_LENGTH => vec![self.unpack.row_length as f64],
            consts::UNPACK_SKIP_ROWS => vec![self.unpack.skip_rows as f64],
            consts::UNPACK_SKIP_PIXELS => vec![self.unpack.skip_pixels as f64],
            consts::UNPACK_SKIP_IMAGES => vec![self.unpack.skip_images as f64],
            consts::UNPACK_IMAGE_HEIGHT => vec![self.unpack.image_height as f64],
            consts::UNPACK_SWAP_BYTES => vec![f64::from(u8::from(self.unpack.swap_bytes))],
            consts::UNPACK_LSB_FIRST => vec![f64::from(u8::from(self.unpack.lsb_first))],
            consts::PACK_ROW_LENGTH => vec![self.pack.row_length as f64],
            consts::PACK_SKIP_ROWS => vec![self.pack.skip_rows as f64],
            consts::PACK_SKIP_PIXELS => vec![self.pack.skip_pixels as f64],
            consts::PACK_SKIP_IMAGES => vec![self.pack.skip_images as f64],
            consts::PACK_IMAGE_HEIGHT => vec![self.pack.image_height as f64],
            consts::PACK_SWAP_BYTES => vec![f64::from(u8::from(self.pack.swap_bytes))],
            consts::PACK_LSB_FIRST => vec![f64::from(u8::from(self.pack.lsb_first))],
            consts::FOG_MODE => vec![f64::from(match self.fog.mode {
                crate::pipeline::FogMode::Linear => consts::LINEAR,
                crate::pipeline::FogMode::Exp => consts::EXP,
                crate::pipeline::FogMode::Exp2 => consts::EXP2,
            })],
            consts::FOG_DENSITY => vec![self.fog.density.into()],
            consts::FOG_START => vec![self.fog.start.into()],
            consts::FOG_END => vec![self.fog.end.into()],
            consts::FOG_COLOR => self.fog.color.iter().map(|&v| f64::from(v)).collect(),
            consts::MAX_CLIP_PLANES => vec![CLIP_PLANES as f64],
            consts::POLYGON_OFFSET_FACTOR => vec![self.polygon_offset.0.into()],
            consts::POLYGON_OFFSET_UNITS => vec![self.polygon_offset.1.into()],
            consts::STENCIL_FUNC => vec![f64::from(ops::enums::compare_enum(self.stencil.func))],
            consts::STENCIL_REF => vec![f64::from(self.stencil.reference)],
            consts::STENCIL_VALUE_MASK => vec![f64::from(self.stencil.value_mask)],
            consts::STENCIL_WRITEMASK => vec![f64::from(self.stencil.write_mask)],
            consts::STENCIL_FAIL => vec![f64::from(ops::enums::stencil_op_enum(self.stencil.fail))],
            consts::STENCIL_PASS_DEPTH_FAIL => {
                vec![f64::from(ops::enums::stencil_op_enum(
                    self.stencil.depth_fail,
                ))]
            }
            consts::STENCIL_PASS_DEPTH_PASS => {
                vec![f64::from(ops::enums::stencil_op_enum(self.stencil.pass))]
            }
            consts::STENCIL_CLEAR_VALUE => vec![f64::from(self.clear_stencil)],
            consts::ACCUM_CLEAR_VALUE => self.clear_accum.iter().map(|&v| f64::from(v)).collect(),
            consts::ACCUM_RED_BITS
            | consts::ACCUM_GREEN_BITS
            | consts::ACCUM_BLUE_BITS
            | consts::ACCUM_ALPHA_BITS => vec![16.0],
            consts::RED_BITS | consts::GREEN_BITS | consts::BLUE_BITS | consts::ALPHA_BITS => {
                vec![8.0]
            }
            consts::DEPTH_BITS => vec![24.0],
            consts::STENCIL_BITS => vec![8.0],
            consts::CURRENT_NORMAL => vec![self.normal.x, self.normal.y, self.normal.z],
            consts::CURRENT_INDEX => vec![self.index.into()],
            consts::INDEX_CLEAR_VALUE => vec![self.clear_index.into()],
            consts::SAMPLE_COVERAGE_VALUE => vec![self.sample_coverage.0.into()],
            consts::SAMPLE_COVERAGE_INVERT => flag(self.sample_coverage.1),
            consts::SAMPLE_BUFFERS | consts::SAMPLES => vec![0.0],
            consts::DEPTH_FUNC => vec![f64::from(ops::enums::compare_enum(self.depth_func))],
            consts::SHADE_MODEL => vec![f64::from(
                if self.shading == crate::pipeline::Shading::Flat {
                    consts::FLAT
                } else {
                    consts::SMOOTH
                },
            )],
            other if self.texture_state(other).is_some() => {
                self.texture_state(other).expect("checked")
            }
            other if self.eval_state(other).is_some() => self.eval_state(other).expect("checked"),
            consts::CURRENT_RASTER_TEXTURE_COORDS => self
                .raster
                .map_or(crate::pipeline::DEFAULT_TEX_COORD, |r| {
                    r.tex[self.tex.active]
                })
                .iter()
                .map(|&v| f64::from(v))
                .collect(),
            other if self.feedback_state(other).is_some() => {
                self.feedback_state(other).expect("checked")
            }
            other if self.select_state(other).is_some() => {
                self.select_state(other).expect("checked")
            }
            other if self.array_state(other).is_some() => self.array_state(other).expect("checked"),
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
        if self.refused_in_begin() {
            return None;
        }
        match ops::enums::clip_plane_index(plane) {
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

    /// glGetMaterialfv(face, pname): GL_FRONT or GL_BACK; four values for colours, one for
    /// GL_SHININESS; `None` with GL_INVALID_ENUM for anything else.
    pub fn get_material(&mut self, face: u32, pname: u32) -> Option<Vec<f32>> {
        if self.refused_in_begin() {
            return None;
        }
        let k = match face {
            consts::FRONT => 0,
            consts::BACK => 1,
            _ => {
                self.set_error(consts::INVALID_ENUM);
                return None;
            }
        };
        let m = &self.materials[k];
        Some(match pname {
            consts::AMBIENT => m.ambient.to_vec(),
            consts::DIFFUSE => m.diffuse.to_vec(),
            consts::SPECULAR => m.specular.to_vec(),
            consts::EMISSION => m.emission.to_vec(),
            consts::SHININESS => vec![m.shininess],
            _ => {
                self.set_error(consts::INVALID_ENUM);
                return None;
            }
        })
    }

    /// glGetLightfv(light, pname): the values as glLight set them, positions and directions
    /// in eye coordinates; `None` with GL_INVALID_ENUM for a bad light or name.
    pub fn get_light(&mut self, light: u32, pname: u32) -> Option<Vec<f32>> {
        if self.refused_in_begin() {
            return None;
        }
        let Some(l) = light
            .checked_sub(consts::LIGHT0)
            .and_then(|k| self.lights.get(k as usize))
        else {
            self.set_error(consts::INVALID_ENUM);
            return None;
        };
        let p = l.position;
        let d = l.spot_direction;
        Some(match pname {
            consts::AMBIENT => l.ambient.to_vec(),
            consts::DIFFUSE => l.diffuse.to_vec(),
            consts::SPECULAR => l.specular.to_vec(),
            consts::POSITION => [p.x, p.y, p.z, p.w].map(|v| v as f32).to_vec(),
            consts::SPOT_DIRECTION => [d.x, d.y, d.z].map(|v| v as f32).to_vec(),
            consts::SPOT_EXPONENT => vec![l.spot_exponent],
            consts::SPOT_CUTOFF => vec![l.spot_cutoff],
            consts::CONSTANT_ATTENUATION => vec![l.attenuation[0]],
            consts::LINEAR_ATTENUATION => vec![l.attenuation[1]],
            consts::QUADRATIC_ATTENUATION => vec![l.attenuation[2]],
            _ => {
                self.set_error(consts::INVALID_ENUM);
                return None;
            }
        })
    }

    /// glGetPolygonStipple: the 128 bytes, bottom row first, most significant bit leftmost.
    pub fn get_polygon_stipple(&mut self) -> Option<[u8; 128]> {
        if self.refused_in_begin() {
            return None;
        }
        Some(self.polygon_stipple.to_gl_bytes())
    }
}
