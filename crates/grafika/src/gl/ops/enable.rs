//! glEnable and glDisable: the capabilities and their flags.

use super::enums;
use crate::gl::consts as gl;
use crate::gl::{Context, LIGHTS};

/// glEnable(cap).
pub(super) fn enable(c: &mut Context, cap: u32) {
    set(c, cap, true);
}

/// glDisable(cap).
pub(super) fn disable(c: &mut Context, cap: u32) {
    set(c, cap, false);
}

fn set(c: &mut Context, cap: u32, on: bool) {
    // The client arrays through glEnable/glDisable, as Mesa takes them (OpenGL 1.1 names
    // them client state; programs written against Mesa, piglit's among them, enable them so).
    if crate::gl::arrays::Array::from_gl(cap).is_some() {
        return c.client_state(cap, on);
    }
    match c.cap_mut(cap) {
        Some(flag) => {
            let was = std::mem::replace(flag, on);
            // Enabling colour material copies the current colour into the material at once
            // (OpenGL 1.5 §2.14.3; Mesa does the same).
            if cap == gl::COLOR_MATERIAL && on && !was {
                c.track_color_material();
            }
        }
        None => c.set_error(gl::INVALID_ENUM),
    }
}

impl Context {
    /// The flag of an enable-able capability.
    pub(in crate::gl) fn cap_mut(&mut self, cap: u32) -> Option<&mut bool> {
        if cap == gl::AUTO_NORMAL || super::eval::map_index(cap).is_some() {
            return self.eval_cap_mut(cap);
        }
        let unit = &mut self.tex.units[self.tex.active];
        match cap {
            gl::TEXTURE_1D => return Some(&mut unit.enabled[0]),
            gl::TEXTURE_2D => return Some(&mut unit.enabled[1]),
            gl::TEXTURE_3D => return Some(&mut unit.enabled[2]),
            gl::TEXTURE_CUBE_MAP => return Some(&mut unit.enabled[3]),
            gl::TEXTURE_GEN_S => return Some(&mut unit.gen[0].enabled),
            gl::TEXTURE_GEN_T => return Some(&mut unit.gen[1].enabled),
            gl::TEXTURE_GEN_R => return Some(&mut unit.gen[2].enabled),
            gl::TEXTURE_GEN_Q => return Some(&mut unit.gen[3].enabled),
            _ => {}
        }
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
            gl::COLOR_LOGIC_OP => &mut c.color_logic_op,
            gl::INDEX_LOGIC_OP => &mut c.index_logic_op,
            gl::MULTISAMPLE => &mut c.multisample,
            gl::SAMPLE_ALPHA_TO_COVERAGE => &mut c.sample_alpha_to_coverage,
            gl::SAMPLE_ALPHA_TO_ONE => &mut c.sample_alpha_to_one,
            gl::SAMPLE_COVERAGE => &mut c.sample_coverage,
            p if enums::clip_plane_index(p).is_some() => {
                &mut c.clip_planes[enums::clip_plane_index(p).expect("checked")]
            }
            l if (gl::LIGHT0..gl::LIGHT0 + LIGHTS as u32).contains(&l) => {
                &mut c.lights[(l - gl::LIGHT0) as usize]
            }
            _ => return None,
        })
    }
}
