//! Colours and lighting (OpenGL 1.5 §2.14): the lights, the light model, materials, colour
//! material and the shade model.

use super::enums;
use crate::gl::consts as gl;
use crate::gl::{Context, MAX_LIGHTS};
use crate::math::{vec3, vec4};
use crate::pipeline::{ColorMaterial, Face, Shading};

/// glLight: position and spot direction are taken into eye coordinates by the current
/// modelview matrix, as the specification says.
pub(super) fn light(c: &mut Context, light: u32, pname: u32, p: [f32; 4]) {
    if !(gl::LIGHT0..gl::LIGHT0 + MAX_LIGHTS as u32).contains(&light) {
        return c.set_error(gl::INVALID_ENUM);
    }
    let modelview = c.top(0);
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
        _ => c.set_error(gl::INVALID_ENUM),
    }
}

/// glMaterial(face, pname, params): the shininess must lie in [0, 128].
pub(super) fn material(c: &mut Context, face: u32, pname: u32, params: [f32; 4]) {
    let faces: &[usize] = match enums::face(face) {
        Some(Face::Front) => &[0],
        Some(Face::Back) => &[1],
        Some(Face::FrontAndBack) => &[0, 1],
        None => return c.set_error(gl::INVALID_ENUM),
    };
    if pname == gl::SHININESS && !(0.0..=128.0).contains(&params[0]) {
        return c.set_error(gl::INVALID_VALUE);
    }
    for &k in faces {
        let m = &mut c.materials[k];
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
            _ => return c.set_error(gl::INVALID_ENUM),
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
    if enums::face(face).is_none() {
        return c.set_error(gl::INVALID_ENUM);
    }
    c.color_material_mode = m;
}

/// glShadeModel(mode).
pub(super) fn shade_model(c: &mut Context, mode: u32) {
    match mode {
        gl::FLAT => c.state.shading = Shading::Flat,
        gl::SMOOTH => c.state.shading = Shading::Gouraud,
        _ => c.set_error(gl::INVALID_ENUM),
    }
}
