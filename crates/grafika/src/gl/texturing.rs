//! The context's texturing state (OpenGL 1.3 §3.8, §2.11.4, §2.7): texture objects by name,
//! the default texture of each target (name 0), and per texture unit the enabled targets, the
//! bound textures, the texture function, coordinate generation, the current texture
//! coordinates and the texture matrix stack. The handlers are in `ops/texture.rs`.
//!
//! Texture objects are shared immutable values ([`Arc`]); a call that changes one changes the
//! context's copy (copied only if a draw still holds it, which the derived state released
//! before the call).

use std::collections::HashMap;
use std::sync::Arc;

use super::consts as gl;
use super::Stack;
use crate::math::{vec4, Mat4, Vec4};
use crate::pipeline::{TexEnv, TexGen, TextureUnit, DEFAULT_TEX_COORD, MAX_TEXTURE_UNITS};
use crate::texture::{Dims, Texture};

/// The texture targets of a unit by index, in precedence order from lowest: 1D, 2D, 3D, cube.
pub(crate) const TARGETS: usize = 4;

/// The index of a texture target (GL_TEXTURE_1D, 2D, 3D, CUBE_MAP), or of its proxy
/// (`proxy` true): what glBindTexture, glTexParameter and glEnable take.
pub(crate) fn target_index(target: u32) -> Option<(usize, bool)> {
    Some(match target {
        gl::TEXTURE_1D => (0, false),
        gl::TEXTURE_2D => (1, false),
        gl::TEXTURE_3D => (2, false),
        gl::TEXTURE_CUBE_MAP => (3, false),
        gl::PROXY_TEXTURE_1D => (0, true),
        gl::PROXY_TEXTURE_2D => (1, true),
        gl::PROXY_TEXTURE_3D => (2, true),
        gl::PROXY_TEXTURE_CUBE_MAP => (3, true),
        _ => return None,
    })
}

/// The target index, proxy flag and cube face of an image target (what glTexImage and the
/// level queries take: a cube map's images are its faces, GL_TEXTURE_CUBE_MAP_POSITIVE_X …).
pub(crate) fn image_target(target: u32) -> Option<(usize, bool, usize)> {
    if (gl::TEXTURE_CUBE_MAP_POSITIVE_X..=gl::TEXTURE_CUBE_MAP_NEGATIVE_Z).contains(&target) {
        return Some((
            3,
            false,
            (target - gl::TEXTURE_CUBE_MAP_POSITIVE_X) as usize,
        ));
    }
    match target_index(target)? {
        (3, false) => None,
        (k, proxy) => Some((k, proxy, 0)),
    }
}

/// The dimensionality of target index `k`.
pub(crate) fn dims_of(k: usize) -> Dims {
    [Dims::One, Dims::Two, Dims::Three, Dims::Cube][k]
}

/// glTexGen's state of one coordinate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct GenCoord {
    /// GL_TEXTURE_GEN_S … Q enabled.
    pub(crate) enabled: bool,
    /// GL_TEXTURE_GEN_MODE.
    pub(crate) mode: u32,
    /// GL_OBJECT_PLANE.
    pub(crate) object_plane: Vec4,
    /// GL_EYE_PLANE, in eye coordinates.
    pub(crate) eye_plane: Vec4,
}

/// One texture unit's state.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Unit {
    /// GL_TEXTURE_1D, 2D, 3D, CUBE_MAP enabled.
    pub(crate) enabled: [bool; TARGETS],
    /// The texture names bound to 1D, 2D, 3D.
    pub(crate) bound: [u32; TARGETS],
    pub(crate) env: TexEnv,
    pub(crate) gen: [GenCoord; 4],
    /// The current texture coordinates (glTexCoord, glMultiTexCoord).
    pub(crate) current: [f32; 4],
    /// The texture matrix stack.
    pub(crate) stack: Stack,
}

impl Default for Unit {
    fn default() -> Unit {
        let plane = |k: usize| {
            let mut p = [0.0; 4];
            if k < 2 {
                p[k] = 1.0;
            }
            vec4(p[0], p[1], p[2], p[3])
        };
        Unit {
            enabled: [false; TARGETS],
            bound: [0; TARGETS],
            env: TexEnv::default(),
            gen: std::array::from_fn(|k| GenCoord {
                enabled: false,
                mode: gl::EYE_LINEAR,
                object_plane: plane(k),
                eye_plane: plane(k),
            }),
            current: DEFAULT_TEX_COORD,
            stack: Stack(vec![Mat4::identity()]),
        }
    }
}

/// The texturing state of a context.
#[derive(Clone, Debug)]
pub(crate) struct Textures {
    /// The named texture objects (a name from glGenTextures has no object until first bound).
    pub(crate) objects: HashMap<u32, Arc<Texture>>,
    /// Names glGenTextures gave out that are not bound yet.
    pub(crate) reserved: std::collections::HashSet<u32>,
    /// The default textures (name 0) of 1D, 2D, 3D.
    pub(crate) defaults: [Arc<Texture>; TARGETS],
    /// The proxy textures of 1D, 2D, 3D: only their level sizes are kept.
    pub(crate) proxies: [Texture; TARGETS],
    pub(crate) units: [Unit; MAX_TEXTURE_UNITS],
    /// glActiveTexture's unit.
    pub(crate) active: usize,
    /// glClientActiveTexture's unit.
    pub(crate) client_active: usize,
    pub(crate) next_name: u32,
}

impl Default for Textures {
    fn default() -> Textures {
        Textures {
            objects: HashMap::new(),
            reserved: Default::default(),
            defaults: std::array::from_fn(|k| Arc::new(Texture::new(dims_of(k)))),
            proxies: std::array::from_fn(|k| Texture::new(dims_of(k))),
            units: Default::default(),
            active: 0,
            client_active: 0,
            next_name: 1,
        }
    }
}

impl Textures {
    /// The texture bound to target index `k` of unit `u`.
    pub(crate) fn bound(&self, u: usize, k: usize) -> &Arc<Texture> {
        let name = self.units[u].bound[k];
        if name == 0 {
            &self.defaults[k]
        } else {
            self.objects.get(&name).unwrap_or(&self.defaults[k])
        }
    }

    /// The texture bound to target index `k` of the active unit, to change.
    pub(crate) fn bound_mut(&mut self, k: usize) -> &mut Texture {
        let name = self.units[self.active].bound[k];
        let t = if name == 0 {
            &mut self.defaults[k]
        } else {
            self.objects
                .entry(name)
                .or_insert_with(|| Arc::new(Texture::new(dims_of(k))))
        };
        Arc::make_mut(t)
    }

    /// glPopAttrib's restoring of the texturing state `s` saved: the current coordinates
    /// (GL_CURRENT_BIT), the texture and generation enables (GL_ENABLE_BIT), and with
    /// GL_TEXTURE_BIT everything of the texture group — the active unit, each unit's enables,
    /// bindings, function and generation, and the sampling parameters of the textures bound
    /// (of those that still exist).
    pub(crate) fn restore(&mut self, s: &Textures, current: bool, enable: bool, texture: bool) {
        for (d, u) in self.units.iter_mut().zip(&s.units) {
            if current {
                d.current = u.current;
            }
            if enable || texture {
                d.enabled = u.enabled;
                for (g, h) in d.gen.iter_mut().zip(&u.gen) {
                    g.enabled = h.enabled;
                }
            }
            if texture {
                d.bound = u.bound;
                d.env = u.env;
                d.gen = u.gen;
            }
        }
        if texture {
            self.active = s.active;
            for u in 0..MAX_TEXTURE_UNITS {
                for k in 0..TARGETS {
                    let params = s.bound(u, k).params;
                    let name = self.units[u].bound[k];
                    let t = if name == 0 {
                        &mut self.defaults[k]
                    } else if let Some(t) = self.objects.get_mut(&name) {
                        t
                    } else {
                        continue;
                    };
                    if t.params != params {
                        Arc::make_mut(t).params = params;
                    }
                }
            }
        }
    }

    /// The pipeline's texture units: each enabled unit's texture of the highest enabled
    /// target, with its function, generation and matrix.
    pub(crate) fn pipeline_units(&self) -> [Option<TextureUnit>; MAX_TEXTURE_UNITS] {
        std::array::from_fn(|u| {
            let k = (0..TARGETS).rev().find(|&k| self.units[u].enabled[k])?;
            Some(self.unit_for(u, k))
        })
    }

    /// Unit `u` as it makes texture coordinates (its generation and matrix; the 2D texture
    /// bound to it), whether or not a target is enabled: what feedback and the raster position
    /// report.
    pub(crate) fn coordinate_unit(&self, u: usize) -> TextureUnit {
        self.unit_for(u, 1)
    }

    /// Unit `u` sampling its texture of target index `k`.
    fn unit_for(&self, u: usize, k: usize) -> TextureUnit {
        let unit = &self.units[u];
        let gen = std::array::from_fn(|c| {
            let g = &unit.gen[c];
            g.enabled.then_some(match g.mode {
                gl::OBJECT_LINEAR => TexGen::ObjectLinear(g.object_plane),
                gl::SPHERE_MAP => TexGen::SphereMap,
                gl::REFLECTION_MAP => TexGen::ReflectionMap,
                gl::NORMAL_MAP => TexGen::NormalMap,
                _ => TexGen::EyeLinear(g.eye_plane),
            })
        });
        TextureUnit {
            texture: self.bound(u, k).clone(),
            env: unit.env,
            gen,
            matrix: *unit.stack.0.last().expect("a matrix stack is never empty"),
        }
    }
}

use crate::gl::ops::texture_image::{MAX_3D_SIZE, MAX_SIZE};
use crate::gl::Context;
use crate::texture::{env::Mode, Filter, Wrap};

/// The GL enum of a filter.
fn filter_enum(f: Filter) -> u32 {
    match f {
        Filter::Nearest => gl::NEAREST,
        Filter::Linear => gl::LINEAR,
        Filter::NearestMipmapNearest => gl::NEAREST_MIPMAP_NEAREST,
        Filter::LinearMipmapNearest => gl::LINEAR_MIPMAP_NEAREST,
        Filter::NearestMipmapLinear => gl::NEAREST_MIPMAP_LINEAR,
        Filter::LinearMipmapLinear => gl::LINEAR_MIPMAP_LINEAR,
    }
}

/// The GL enum of a wrap mode.
fn wrap_enum(w: Wrap) -> u32 {
    match w {
        Wrap::Repeat => gl::REPEAT,
        Wrap::Clamp => gl::CLAMP,
        Wrap::ClampToEdge => gl::CLAMP_TO_EDGE,
        Wrap::ClampToBorder => gl::CLAMP_TO_BORDER,
        Wrap::MirroredRepeat => gl::MIRRORED_REPEAT,
    }
}

/// A GL_COMBINE parameter of glGetTexEnv (`None` for another `pname`).
fn combine_value(c: &crate::texture::combine::Combine, pname: u32) -> Option<f32> {
    use crate::gl::ops::texture::{FUNCTIONS, OPERANDS, SOURCES};
    fn find<T: PartialEq>(table: &[(u32, T)], v: &T) -> f32 {
        table.iter().find(|p| &p.1 == v).map_or(0.0, |p| p.0 as f32)
    }
    Some(match pname {
        gl::COMBINE_RGB => find(&FUNCTIONS, &c.rgb),
        gl::COMBINE_ALPHA => find(&FUNCTIONS, &c.alpha),
        gl::SOURCE0_RGB | gl::SOURCE1_RGB | gl::SOURCE2_RGB => {
            find(&SOURCES, &c.rgb_sources[(pname - gl::SOURCE0_RGB) as usize])
        }
        gl::SOURCE0_ALPHA | gl::SOURCE1_ALPHA | gl::SOURCE2_ALPHA => find(
            &SOURCES,
            &c.alpha_sources[(pname - gl::SOURCE0_ALPHA) as usize],
        ),
        gl::OPERAND0_RGB | gl::OPERAND1_RGB | gl::OPERAND2_RGB => find(
            &OPERANDS,
            &c.rgb_operands[(pname - gl::OPERAND0_RGB) as usize],
        ),
        gl::OPERAND0_ALPHA | gl::OPERAND1_ALPHA | gl::OPERAND2_ALPHA => find(
            &OPERANDS,
            &c.alpha_operands[(pname - gl::OPERAND0_ALPHA) as usize],
        ),
        gl::RGB_SCALE => c.rgb_scale,
        gl::ALPHA_SCALE => c.alpha_scale,
        _ => return None,
    })
}

impl Context {
    /// The texturing values of glGet (`None` for another `pname`).
    pub(crate) fn texture_state(&self, pname: u32) -> Option<Vec<f64>> {
        let t = &self.tex;
        let unit = &t.units[t.active];
        Some(match pname {
            gl::TEXTURE_BINDING_1D => vec![f64::from(unit.bound[0])],
            gl::TEXTURE_BINDING_2D => vec![f64::from(unit.bound[1])],
            gl::TEXTURE_BINDING_3D => vec![f64::from(unit.bound[2])],
            gl::TEXTURE_BINDING_CUBE_MAP => vec![f64::from(unit.bound[3])],
            gl::MAX_CUBE_MAP_TEXTURE_SIZE => {
                vec![f64::from(crate::gl::ops::texture_image::MAX_CUBE_SIZE)]
            }
            gl::ACTIVE_TEXTURE => vec![f64::from(gl::TEXTURE0 + t.active as u32)],
            gl::CLIENT_ACTIVE_TEXTURE => vec![f64::from(gl::TEXTURE0 + t.client_active as u32)],
            gl::MAX_TEXTURE_UNITS => vec![MAX_TEXTURE_UNITS as f64],
            gl::MAX_TEXTURE_SIZE => vec![f64::from(MAX_SIZE)],
            gl::MAX_3D_TEXTURE_SIZE => vec![f64::from(MAX_3D_SIZE)],
            gl::CURRENT_TEXTURE_COORDS => unit.current.map(f64::from).to_vec(),
            gl::NUM_COMPRESSED_TEXTURE_FORMATS => vec![0.0],
            gl::COMPRESSED_TEXTURE_FORMATS => Vec::new(),
            _ => return None,
        })
    }

    /// glGetTexParameter{if}v(target, pname): the bound texture's parameter, or empty with
    /// GL_INVALID_ENUM.
    pub fn get_tex_parameterfv(&mut self, target: u32, pname: u32) -> Vec<f32> {
        if self.refused_in_begin() {
            return Vec::new();
        }
        let Some((k, false)) = target_index(target) else {
            self.set_error(gl::INVALID_ENUM);
            return Vec::new();
        };
        let p = self.tex.bound(self.tex.active, k).params;
        let e = |v: u32| vec![v as f32];
        match pname {
            gl::TEXTURE_MIN_FILTER => e(filter_enum(p.min_filter)),
            gl::TEXTURE_MAG_FILTER => e(filter_enum(p.mag_filter)),
            gl::TEXTURE_WRAP_S => e(wrap_enum(p.wrap[0])),
            gl::TEXTURE_WRAP_T => e(wrap_enum(p.wrap[1])),
            gl::TEXTURE_WRAP_R => e(wrap_enum(p.wrap[2])),
            gl::TEXTURE_BORDER_COLOR => p.border.to_vec(),
            gl::TEXTURE_MIN_LOD => vec![p.lod.0],
            gl::TEXTURE_MAX_LOD => vec![p.lod.1],
            gl::TEXTURE_BASE_LEVEL => vec![p.levels.0 as f32],
            gl::TEXTURE_MAX_LEVEL => vec![p.levels.1 as f32],
            gl::GENERATE_MIPMAP => vec![f32::from(u8::from(p.generate_mipmap))],
            gl::TEXTURE_PRIORITY | gl::TEXTURE_RESIDENT => vec![1.0],
            _ => {
                self.set_error(gl::INVALID_ENUM);
                Vec::new()
            }
        }
    }

    /// glGetTexLevelParameter{if}v(target, level, pname): the level's size, format and
    /// component sizes (zeros for a level not specified), or empty with the GL error.
    pub fn get_tex_level_parameteriv(&mut self, target: u32, level: i32, pname: u32) -> Vec<i32> {
        if self.refused_in_begin() {
            return Vec::new();
        }
        let Some((k, proxy, face)) = image_target(target) else {
            self.set_error(gl::INVALID_ENUM);
            return Vec::new();
        };
        if !(0..=15).contains(&level) {
            self.set_error(gl::INVALID_VALUE);
            return Vec::new();
        }
        let t = if proxy {
            &self.tex.proxies[k]
        } else {
            &**self.tex.bound(self.tex.active, k)
        };
        let img = t.image(level as u32, if proxy { 0 } else { face });
        let bits = img.map_or(0, |i| {
            crate::texture::Base::of_internal_format(i.internal_format).map_or(8, |b| b.1 as i32)
        });
        let has = |f: fn(crate::texture::Base) -> bool| {
            vec![img.map_or(0, |i| if f(i.base) { bits } else { 0 })]
        };
        use crate::texture::Base as B;
        match pname {
            gl::TEXTURE_WIDTH => vec![img.map_or(0, |i| i.width as i32)],
            gl::TEXTURE_HEIGHT => vec![img.map_or(0, |i| i.height as i32)],
            gl::TEXTURE_DEPTH => vec![img.map_or(0, |i| i.depth as i32)],
            gl::TEXTURE_BORDER => vec![0],
            gl::TEXTURE_INTERNAL_FORMAT => vec![img.map_or(1, |i| i.internal_format)],
            gl::TEXTURE_RED_SIZE | gl::TEXTURE_GREEN_SIZE | gl::TEXTURE_BLUE_SIZE => {
                has(|b| matches!(b, B::Rgb | B::Rgba))
            }
            gl::TEXTURE_ALPHA_SIZE => has(|b| matches!(b, B::Alpha | B::LuminanceAlpha | B::Rgba)),
            gl::TEXTURE_LUMINANCE_SIZE => has(|b| matches!(b, B::Luminance | B::LuminanceAlpha)),
            gl::TEXTURE_INTENSITY_SIZE => has(|b| b == B::Intensity),
            gl::TEXTURE_COMPRESSED => vec![0],
            // No texture holds depth or stencil (the queries of GL_ARB_depth_texture and
            // GL_EXT_packed_depth_stencil, which Mesa answers in every context).
            gl::TEXTURE_DEPTH_SIZE | gl::TEXTURE_STENCIL_SIZE => vec![0],
            _ => {
                self.set_error(gl::INVALID_ENUM);
                Vec::new()
            }
        }
    }

    /// glGetTexEnv{if}v(GL_TEXTURE_ENV, pname).
    pub fn get_tex_envfv(&mut self, target: u32, pname: u32) -> Vec<f32> {
        if self.refused_in_begin() {
            return Vec::new();
        }
        let env = self.tex.units[self.tex.active].env;
        match (target, pname) {
            (gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE) => vec![match env.mode {
                Mode::Modulate => gl::MODULATE,
                Mode::Decal => gl::DECAL,
                Mode::Blend => gl::BLEND,
                Mode::Replace => gl::REPLACE,
                Mode::Add => gl::ADD,
                Mode::Combine => gl::COMBINE,
            } as f32],
            (gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR) => env.color.to_vec(),
            (gl::TEXTURE_ENV, p) if combine_value(&env.combine, p).is_some() => {
                vec![combine_value(&env.combine, p).expect("checked")]
            }
            _ => {
                self.set_error(gl::INVALID_ENUM);
                Vec::new()
            }
        }
    }

    /// glGetTexGen{ifd}v(coord, pname).
    pub fn get_tex_gendv(&mut self, coord: u32, pname: u32) -> Vec<f64> {
        if self.refused_in_begin() {
            return Vec::new();
        }
        let k = match coord {
            gl::S => 0,
            gl::T => 1,
            gl::R => 2,
            gl::Q => 3,
            _ => {
                self.set_error(gl::INVALID_ENUM);
                return Vec::new();
            }
        };
        let g = self.tex.units[self.tex.active].gen[k];
        let plane = |p: Vec4| vec![p.x, p.y, p.z, p.w];
        match pname {
            gl::TEXTURE_GEN_MODE => vec![f64::from(g.mode)],
            gl::OBJECT_PLANE => plane(g.object_plane),
            gl::EYE_PLANE => plane(g.eye_plane),
            _ => {
                self.set_error(gl::INVALID_ENUM);
                Vec::new()
            }
        }
    }
}
