//! Texturing calls (OpenGL 1.3 §3.8, §2.11.4): texture objects, glTexParameter, glTexEnv,
//! glTexGen, texture units and the current texture coordinates; the images are in
//! `texture_image.rs`. The state is in `gl/texturing.rs`; the sampling and the texture
//! functions in [`crate::texture`], the per-fragment work in the pipeline.

use crate::gl::consts as gl;
use crate::gl::texturing::{dims_of, target_index};
use crate::gl::Context;
use crate::math::vec4;
use crate::pipeline::MAX_TEXTURE_UNITS;
use crate::texture::combine::{Function, Operand, Source};
use crate::texture::{env, Filter, Wrap};

/// glBindTexture(target, texture): GL_INVALID_OPERATION when the name's texture has other
/// dimensions.
pub(super) fn bind_texture(c: &mut Context, target: u32, texture: u32) {
    let Some((k, false)) = target_index(target) else {
        return c.set_error(gl::INVALID_ENUM);
    };
    let t = &mut c.tex;
    if texture != 0 {
        match t.objects.get(&texture) {
            Some(obj) if obj.dims != dims_of(k) => return c.set_error(gl::INVALID_OPERATION),
            Some(_) => {}
            None => {
                t.reserved.remove(&texture);
                t.objects.insert(
                    texture,
                    std::sync::Arc::new(crate::texture::Texture::new(dims_of(k))),
                );
            }
        }
    }
    t.units[t.active].bound[k] = texture;
}

/// glPrioritizeTextures: accepted (every texture is resident).
pub(super) fn prioritize_textures(c: &mut Context, textures: Vec<u32>, priorities: Vec<u32>) {
    if textures.len() != priorities.len() {
        c.set_error(gl::INVALID_VALUE);
    }
}

/// glTexParameter{if}\[v\](target, pname, params).
pub(super) fn tex_parameter(c: &mut Context, target: u32, pname: u32, params: [f32; 4]) {
    let Some((k, false)) = target_index(target) else {
        return c.set_error(gl::INVALID_ENUM);
    };
    let v = params[0];
    let e = v as u32;
    let filter = |e: u32| {
        Some(match e {
            gl::NEAREST => Filter::Nearest,
            gl::LINEAR => Filter::Linear,
            gl::NEAREST_MIPMAP_NEAREST => Filter::NearestMipmapNearest,
            gl::LINEAR_MIPMAP_NEAREST => Filter::LinearMipmapNearest,
            gl::NEAREST_MIPMAP_LINEAR => Filter::NearestMipmapLinear,
            gl::LINEAR_MIPMAP_LINEAR => Filter::LinearMipmapLinear,
            _ => return None,
        })
    };
    let wrap = |e: u32| {
        Some(match e {
            gl::REPEAT => Wrap::Repeat,
            gl::CLAMP => Wrap::Clamp,
            gl::CLAMP_TO_EDGE => Wrap::ClampToEdge,
            gl::CLAMP_TO_BORDER => Wrap::ClampToBorder,
            gl::MIRRORED_REPEAT => Wrap::MirroredRepeat,
            _ => return None,
        })
    };
    // Validate first: a refused call changes nothing.
    enum Set {
        Min(Filter),
        Mag(Filter),
        Wrap(usize, Wrap),
        Border([f32; 4]),
        MinLod(f32),
        MaxLod(f32),
        Base(u32),
        MaxLevel(u32),
        Generate(bool),
        Priority,
    }
    let set = match pname {
        gl::TEXTURE_MIN_FILTER => filter(e).map(Set::Min),
        gl::TEXTURE_MAG_FILTER => match filter(e) {
            Some(f @ (Filter::Nearest | Filter::Linear)) => Some(Set::Mag(f)),
            _ => None,
        },
        gl::TEXTURE_WRAP_S => wrap(e).map(|w| Set::Wrap(0, w)),
        gl::TEXTURE_WRAP_T => wrap(e).map(|w| Set::Wrap(1, w)),
        gl::TEXTURE_WRAP_R => wrap(e).map(|w| Set::Wrap(2, w)),
        gl::TEXTURE_BORDER_COLOR => Some(Set::Border(Context::clamped_color(params))),
        gl::TEXTURE_PRIORITY => Some(Set::Priority),
        gl::TEXTURE_MIN_LOD | gl::TEXTURE_MAX_LOD if v.is_nan() => {
            return c.set_error(gl::INVALID_VALUE)
        }
        gl::TEXTURE_MIN_LOD => Some(Set::MinLod(v)),
        gl::TEXTURE_MAX_LOD => Some(Set::MaxLod(v)),
        gl::TEXTURE_BASE_LEVEL | gl::TEXTURE_MAX_LEVEL if v.is_nan() || v < 0.0 => {
            return c.set_error(gl::INVALID_VALUE)
        }
        gl::TEXTURE_BASE_LEVEL => Some(Set::Base(v.min(1e6) as u32)),
        gl::TEXTURE_MAX_LEVEL => Some(Set::MaxLevel(v.min(1e6) as u32)),
        gl::GENERATE_MIPMAP => Some(Set::Generate(v != 0.0)),
        _ => None,
    };
    let Some(set) = set else {
        return c.set_error(gl::INVALID_ENUM);
    };
    let p = &mut c.tex.bound_mut(k).params;
    match set {
        Set::Min(f) => p.min_filter = f,
        Set::Mag(f) => p.mag_filter = f,
        Set::Wrap(a, w) => p.wrap[a] = w,
        Set::Border(b) => p.border = b,
        Set::MinLod(v) => p.lod.0 = v,
        Set::MaxLod(v) => p.lod.1 = v,
        Set::Base(v) => p.levels.0 = v,
        Set::MaxLevel(v) => p.levels.1 = v,
        Set::Generate(v) => p.generate_mipmap = v,
        Set::Priority => {}
    }
}

/// The GL_COMBINE function of an enum (the DOT3 ones only for colour).
pub(crate) fn combine_function(e: u32, rgb: bool) -> Option<Function> {
    Some(match e {
        gl::REPLACE => Function::Replace,
        gl::MODULATE => Function::Modulate,
        gl::ADD => Function::Add,
        gl::ADD_SIGNED => Function::AddSigned,
        gl::INTERPOLATE => Function::Interpolate,
        gl::SUBTRACT => Function::Subtract,
        gl::DOT3_RGB if rgb => Function::Dot3Rgb,
        gl::DOT3_RGBA if rgb => Function::Dot3Rgba,
        _ => return None,
    })
}

/// The pairs of (enum, value) glTexEnv's combine parameters take: the functions, sources and
/// operands.
pub(crate) const SOURCES: [(u32, Source); 4] = [
    (gl::TEXTURE, Source::Texture),
    (gl::CONSTANT, Source::Constant),
    (gl::PRIMARY_COLOR, Source::PrimaryColor),
    (gl::PREVIOUS, Source::Previous),
];
pub(crate) const OPERANDS: [(u32, Operand); 4] = [
    (gl::SRC_COLOR, Operand::SrcColor),
    (gl::ONE_MINUS_SRC_COLOR, Operand::OneMinusSrcColor),
    (gl::SRC_ALPHA, Operand::SrcAlpha),
    (gl::ONE_MINUS_SRC_ALPHA, Operand::OneMinusSrcAlpha),
];
pub(crate) const FUNCTIONS: [(u32, Function); 8] = [
    (gl::REPLACE, Function::Replace),
    (gl::MODULATE, Function::Modulate),
    (gl::ADD, Function::Add),
    (gl::ADD_SIGNED, Function::AddSigned),
    (gl::INTERPOLATE, Function::Interpolate),
    (gl::SUBTRACT, Function::Subtract),
    (gl::DOT3_RGB, Function::Dot3Rgb),
    (gl::DOT3_RGBA, Function::Dot3Rgba),
];

/// glTexEnv{if}\[v\](GL_TEXTURE_ENV, pname, params): the mode, the colour and GL_COMBINE's
/// functions, sources, operands and scales.
pub(super) fn tex_env(c: &mut Context, target: u32, pname: u32, params: [f32; 4]) {
    if target != gl::TEXTURE_ENV {
        return c.set_error(gl::INVALID_ENUM);
    }
    let e = params[0] as u32;
    let lookup = |table: &[(u32, Source)]| table.iter().find(|p| p.0 == e).map(|p| p.1);
    let operand = OPERANDS.iter().find(|p| p.0 == e).map(|p| p.1);
    let unit = &mut c.tex.units[c.tex.active];
    let cm = &mut unit.env.combine;
    let refused = match pname {
        gl::TEXTURE_ENV_MODE => {
            unit.env.mode = match e {
                gl::MODULATE => env::Mode::Modulate,
                gl::DECAL => env::Mode::Decal,
                gl::BLEND => env::Mode::Blend,
                gl::REPLACE => env::Mode::Replace,
                gl::ADD => env::Mode::Add,
                gl::COMBINE => env::Mode::Combine,
                _ => return c.set_error(gl::INVALID_ENUM),
            };
            None
        }
        gl::TEXTURE_ENV_COLOR => {
            unit.env.color = Context::clamped_color(params);
            None
        }
        gl::COMBINE_RGB => combine_function(e, true).map(|f| cm.rgb = f).xor(Some(())),
        gl::COMBINE_ALPHA => combine_function(e, false)
            .map(|f| cm.alpha = f)
            .xor(Some(())),
        gl::SOURCE0_RGB | gl::SOURCE1_RGB | gl::SOURCE2_RGB => lookup(&SOURCES)
            .map(|s| cm.rgb_sources[(pname - gl::SOURCE0_RGB) as usize] = s)
            .xor(Some(())),
        gl::SOURCE0_ALPHA | gl::SOURCE1_ALPHA | gl::SOURCE2_ALPHA => lookup(&SOURCES)
            .map(|s| cm.alpha_sources[(pname - gl::SOURCE0_ALPHA) as usize] = s)
            .xor(Some(())),
        gl::OPERAND0_RGB | gl::OPERAND1_RGB | gl::OPERAND2_RGB => operand
            .map(|o| cm.rgb_operands[(pname - gl::OPERAND0_RGB) as usize] = o)
            .xor(Some(())),
        gl::OPERAND0_ALPHA | gl::OPERAND1_ALPHA | gl::OPERAND2_ALPHA => operand
            .filter(|o| matches!(o, Operand::SrcAlpha | Operand::OneMinusSrcAlpha))
            .map(|o| cm.alpha_operands[(pname - gl::OPERAND0_ALPHA) as usize] = o)
            .xor(Some(())),
        gl::RGB_SCALE | gl::ALPHA_SCALE => {
            let v = params[0];
            if v != 1.0 && v != 2.0 && v != 4.0 {
                return c.set_error(gl::INVALID_VALUE);
            }
            if pname == gl::RGB_SCALE {
                cm.rgb_scale = v;
            } else {
                cm.alpha_scale = v;
            }
            None
        }
        _ => Some(()),
    };
    if refused.is_some() {
        c.set_error(gl::INVALID_ENUM);
    }
}

/// glTexGen{ifd}\[v\](coord, pname, params).
pub(super) fn tex_gen(c: &mut Context, coord: u32, pname: u32, params: [f64; 4]) {
    let k = match coord {
        gl::S => 0,
        gl::T => 1,
        gl::R => 2,
        gl::Q => 3,
        _ => return c.set_error(gl::INVALID_ENUM),
    };
    let inverse_modelview = c
        .top(crate::gl::MatrixStack::Modelview)
        .inverse()
        .unwrap_or(crate::math::Mat4::identity());
    let g = &mut c.tex.units[c.tex.active].gen[k];
    let plane = vec4(params[0], params[1], params[2], params[3]);
    match pname {
        gl::TEXTURE_GEN_MODE => {
            let mode = params[0] as u32;
            let ok = match mode {
                gl::OBJECT_LINEAR | gl::EYE_LINEAR => true,
                gl::SPHERE_MAP => k < 2,
                gl::NORMAL_MAP | gl::REFLECTION_MAP => k < 3,
                _ => false,
            };
            if !ok {
                return c.set_error(gl::INVALID_ENUM);
            }
            g.mode = mode;
        }
        gl::OBJECT_PLANE => g.object_plane = plane,
        // p_eye = p · M⁻¹ (as a row vector), i.e. M⁻ᵀ p.
        gl::EYE_PLANE => g.eye_plane = inverse_modelview.transpose() * plane,
        _ => c.set_error(gl::INVALID_ENUM),
    }
}

/// glMultiTexCoord(target, s, t, r, q).
pub(super) fn multi_tex_coord(c: &mut Context, target: u32, s: f32, t: f32, r: f32, q: f32) {
    match unit_index(target) {
        Some(u) => c.tex.units[u].current = [s, t, r, q],
        None => c.set_error(gl::INVALID_ENUM),
    }
}

/// glTexCoord(s, t, r, q): unit 0's coordinates.
pub(super) fn tex_coord(c: &mut Context, s: f32, t: f32, r: f32, q: f32) {
    c.tex.units[0].current = [s, t, r, q];
}

/// glActiveTexture(texture).
pub(super) fn active_texture(c: &mut Context, texture: u32) {
    match unit_index(texture) {
        Some(u) => c.tex.active = u,
        None => c.set_error(gl::INVALID_ENUM),
    }
}

/// glClientActiveTexture(texture).
pub(super) fn client_active_texture(c: &mut Context, texture: u32) {
    match unit_index(texture) {
        Some(u) => c.tex.client_active = u,
        None => c.set_error(gl::INVALID_ENUM),
    }
}

/// The unit of GL_TEXTUREi.
fn unit_index(texture: u32) -> Option<usize> {
    let u = texture.checked_sub(gl::TEXTURE0)? as usize;
    (u < MAX_TEXTURE_UNITS).then_some(u)
}

impl Context {
    /// glGenTextures(n): `n` names not in use.
    pub fn gen_textures(&mut self, n: i32) -> Vec<u32> {
        if self.refused_in_begin() {
            return Vec::new();
        }
        if n < 0 {
            self.set_error(gl::INVALID_VALUE);
            return Vec::new();
        }
        let t = &mut self.tex;
        let mut names = Vec::with_capacity((n as usize).min(1 << 16));
        while names.len() < n as usize {
            let name = t.next_name;
            t.next_name = t.next_name.checked_add(1).unwrap_or(1).max(1);
            if !t.objects.contains_key(&name) && t.reserved.insert(name) {
                names.push(name);
            }
            if names.len() as u64 > u64::from(u32::MAX) / 2 {
                break;
            }
        }
        names
    }

    /// glDeleteTextures(names): units that had one bound fall back to the default texture.
    pub fn delete_textures(&mut self, names: &[u32]) {
        if self.refused_in_begin() {
            return;
        }
        self.derived = None;
        let t = &mut self.tex;
        for &name in names {
            if name == 0 {
                continue;
            }
            t.reserved.remove(&name);
            if t.objects.remove(&name).is_some() {
                for u in &mut t.units {
                    for b in &mut u.bound {
                        if *b == name {
                            *b = 0;
                        }
                    }
                }
            }
        }
    }

    /// glIsTexture(name): whether it names a texture that has been bound.
    pub fn is_texture(&mut self, name: u32) -> bool {
        if self.refused_in_begin() {
            return false;
        }
        name != 0 && self.tex.objects.contains_key(&name)
    }

    /// glAreTexturesResident(names): every texture is resident (true) — GL_INVALID_VALUE for a
    /// name that is not a texture.
    pub fn are_textures_resident(&mut self, names: &[u32]) -> bool {
        if names
            .iter()
            .any(|&n| n == 0 || !self.tex.objects.contains_key(&n))
        {
            self.set_error(gl::INVALID_VALUE);
            return false;
        }
        true
    }
}

impl Context {
    /// glTexParameteri / glTexParameterf with one value.
    pub fn tex_parameteri(&mut self, target: u32, pname: u32, param: i32) {
        self.tex_parameter(target, pname, [param as f32, 0.0, 0.0, 0.0]);
    }

    /// glTexEnvi / glTexEnvf with one value.
    pub fn tex_envi(&mut self, target: u32, pname: u32, param: i32) {
        self.tex_env(target, pname, [param as f32, 0.0, 0.0, 0.0]);
    }

    /// glTexCoord2f: r = 0, q = 1.
    pub fn tex_coord2(&mut self, s: f32, t: f32) {
        self.tex_coord4(s, t, 0.0, 1.0);
    }
}
