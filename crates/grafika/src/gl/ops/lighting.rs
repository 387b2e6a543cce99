//! Colours and lighting (OpenGL 1.5 §2.14): the lights, the light model, materials, colour
//! material and the shade model.

use super::enums;
use crate::gl::consts as gl;
use crate::gl::{Context, MatrixStack, LIGHTS};
use crate::math::{vec3, vec4};
use crate::pipeline::{ColorMaterial, Face, Shading};

/// glLight: position and spot direction are taken into eye coordinates by the current
/// modelview matrix, as the specification says.
pub(super) fn light(c: &mut Context, light: u32, pname: u32, p: [f32; 4]) {
    if !(gl::LIGHT0..gl::LIGHT0 + LIGHTS as u32).contains(&light) {
        return c.set_error(gl::INVALID_ENUM);
    }
    let modelview = c.top(MatrixStack::Modelview);
    let l = &mut c.lights[(light - gl::LIGHT0) as usize];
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
        gl::SPOT_CUTOFF if (0.0..=90.0).contains(&p[0]) || p[0] == 180.0 => l.spot_cutoff = p[0],
        gl::CONSTANT_ATTENUATION if p[0] >= 0.0 => l.attenuation[0] = p[0],
        gl::LINEAR_ATTENUATION if p[0] >= 0.0 => l.attenuation[1] = p[0],
        gl::QUADRATIC_ATTENUATION if p[0] >= 0.0 => l.attenuation[2] = p[0],
        gl::SPOT_EXPONENT
        | gl::SPOT_CUTOFF
        | gl::CONSTANT_ATTENUATION
        | gl::LINEAR_ATTENUATION
        | gl::QUADRATIC_ATTENUATION => c.set_error(gl::INVALID_VALUE),
        _ => c.set_error(gl::INVALID_ENUM),
    }
}

/// glLightModel(pname, params).
pub(super) fn light_model(c: &mut Context, pname: u32, params: [f32; 4]) {
    match pname {
        gl::LIGHT_MODEL_AMBIENT => c.light_model.ambient = params,
        gl::LIGHT_MODEL_LOCAL_VIEWER => c.light_model.local_viewer = params[0] != 0.0,
        gl::LIGHT_MODEL_TWO_SIDE => c.light_model.two_side = params[0] != 0.0,
        gl::LIGHT_MODEL_COLOR_CONTROL => match params[0] {
            v if v == gl::SINGLE_COLOR as f32 => c.light_model.separate_specular = false,
            v if v == gl::SEPARATE_SPECULAR_COLOR as f32 => c.light_model.separate_specular = true,
            _ => c.set_error(gl::INVALID_ENUM),
        },
        _ => c.set_error(gl::INVALID_ENUM),
    }
}

/// Bits naming material colours, for colour material's bookkeeping.
pub(in crate::gl) struct MaterialBits;

impl MaterialBits {
    const AMBIENT: u8 = 1;
    const DIFFUSE: u8 = 2;
    const SPECULAR: u8 = 4;
    const EMISSION: u8 = 8;

    /// The colours glColorMaterial's `mode` names.
    fn of(mode: ColorMaterial) -> u8 {
        match mode {
            ColorMaterial::Ambient => Self::AMBIENT,
            ColorMaterial::Diffuse => Self::DIFFUSE,
            ColorMaterial::Specular => Self::SPECULAR,
            ColorMaterial::Emission => Self::EMISSION,
            ColorMaterial::AmbientAndDiffuse => Self::AMBIENT | Self::DIFFUSE,
        }
    }
}

/// The faces (0 front, 1 back) `face` names.
fn faces(face: Face) -> &'static [usize] {
    match face {
        Face::Front => &[0],
        Face::Back => &[1],
        Face::FrontAndBack => &[0, 1],
    }
}

/// glMaterial(face, pname, params): the shininess must lie in [0, 128]. While colour material
/// is on, the colours it tracks are not set (Mesa ignores them; the current colour rules).
pub(super) fn material(c: &mut Context, face: u32, pname: u32, params: [f32; 4]) {
    let Some(face) = enums::face(face) else {
        return c.set_error(gl::INVALID_ENUM);
    };
    if pname == gl::SHININESS && !(0.0..=128.0).contains(&params[0]) {
        return c.set_error(gl::INVALID_VALUE);
    }
    let bits = match pname {
        gl::AMBIENT => MaterialBits::AMBIENT,
        gl::DIFFUSE => MaterialBits::DIFFUSE,
        gl::SPECULAR => MaterialBits::SPECULAR,
        gl::EMISSION => MaterialBits::EMISSION,
        gl::AMBIENT_AND_DIFFUSE => MaterialBits::AMBIENT | MaterialBits::DIFFUSE,
        gl::SHININESS => 0,
        _ => return c.set_error(gl::INVALID_ENUM),
    };
    if c.begin.is_some() && c.begin_materials.is_empty() {
        c.begin_materials.push((0, c.materials));
    }
    let tracked = c.tracked_material_bits();
    for &k in faces(face) {
        let bits = bits & !tracked[k];
        let m = &mut c.materials[k];
        if pname == gl::SHININESS {
            m.shininess = params[0];
        }
        if bits & MaterialBits::AMBIENT != 0 {
            m.ambient = params;
        }
        if bits & MaterialBits::DIFFUSE != 0 {
            m.diffuse = params;
        }
        if bits & MaterialBits::SPECULAR != 0 {
            m.specular = params;
        }
        if bits & MaterialBits::EMISSION != 0 {
            m.emission = params;
        }
        c.material_pending[k] |= bits;
    }
    // Between glBegin and glEnd the new material lights the vertices from the next one on.
    if c.begin.is_some() {
        let at = c.vertices.len();
        match c.begin_materials.last_mut() {
            Some(last) if last.0 == at => last.1 = c.materials,
            _ => c.begin_materials.push((at, c.materials)),
        }
    }
}

/// glColorMaterial(face, mode).
pub(super) fn color_material(c: &mut Context, face: u32, mode: u32) {
    let m = match mode {
        gl::AMBIENT => ColorMaterial::Ambient,
        gl::DIFFUSE => ColorMaterial::Diffuse,
        gl::SPECULAR => ColorMaterial::Specular,
        gl::EMISSION => ColorMaterial::Emission,
        gl::AMBIENT_AND_DIFFUSE => ColorMaterial::AmbientAndDiffuse,
        _ => return c.set_error(gl::INVALID_ENUM),
    };
    let Some(face) = enums::face(face) else {
        return c.set_error(gl::INVALID_ENUM);
    };
    if (c.color_material_mode, c.color_material_face) == (m, face) {
        return;
    }
    c.color_material_mode = m;
    c.color_material_face = face;
    if c.caps.color_material {
        c.track_color_material();
    }
}

impl Context {
    /// Per face, the material colours colour material replaces now (none while it is off).
    fn tracked_material_bits(&self) -> [u8; 2] {
        let mut out = [0; 2];
        if self.caps.color_material {
            for &k in faces(self.color_material_face) {
                out[k] = MaterialBits::of(self.color_material_mode);
            }
        }
        out
    }

    /// Colour material's copy of the current colour into the material colours it tracks, as
    /// Mesa makes it when colour material is enabled, its mode changes or glColor is called:
    /// colours glMaterial set since the last draw keep their value, this once.
    pub(in crate::gl) fn track_color_material(&mut self) {
        self.derived = None;
        let tracked = self.tracked_material_bits();
        for (k, m) in self.materials.iter_mut().enumerate() {
            let bits = tracked[k] & !self.material_pending[k];
            if bits & MaterialBits::AMBIENT != 0 {
                m.ambient = self.color;
            }
            if bits & MaterialBits::DIFFUSE != 0 {
                m.diffuse = self.color;
            }
            if bits & MaterialBits::SPECULAR != 0 {
                m.specular = self.color;
            }
            if bits & MaterialBits::EMISSION != 0 {
                m.emission = self.color;
            }
        }
        self.material_pending = [0; 2];
    }
}

/// glShadeModel(mode).
pub(super) fn shade_model(c: &mut Context, mode: u32) {
    match mode {
        gl::FLAT => c.shading = Shading::Flat,
        gl::SMOOTH => c.shading = Shading::Gouraud,
        _ => c.set_error(gl::INVALID_ENUM),
    }
}
