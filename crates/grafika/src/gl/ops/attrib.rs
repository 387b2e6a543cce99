//! The attribute stacks (OpenGL 1.5 §6.1.14): glPushAttrib saves the groups of server state its
//! mask names, glPopAttrib restores them; glPushClientAttrib and glPopClientAttrib do the same
//! for client state. Each group is the state of the specification's table 6.x for it that
//! grafika has (the hints have none yet; the evaluator group is its enables and grids, the
//! maps themselves are not pushed, as Mesa does not push them).

use crate::gl::consts as gl;
use crate::gl::Context;
use crate::pipeline::Framebuffer;

/// GL_MAX_ATTRIB_STACK_DEPTH and GL_MAX_CLIENT_ATTRIB_STACK_DEPTH (the specification's minimum).
pub(in crate::gl) const MAX_DEPTH: usize = 16;

/// A glPushAttrib entry: the mask and the state as it was.
#[derive(Clone, Debug)]
pub(in crate::gl) struct Saved {
    mask: u32,
    state: Box<Context>,
}

/// A glPushClientAttrib entry.
#[derive(Clone, Debug)]
pub(in crate::gl) struct SavedClient {
    mask: u32,
    unpack: crate::pixels::Store,
    pack: crate::pixels::Store,
    arrays: crate::gl::arrays::ClientState,
    /// glClientActiveTexture's unit (vertex-array state, OpenGL 1.3 table 6.6).
    client_active: usize,
}

/// glPushAttrib(mask): GL_STACK_OVERFLOW when the stack is full.
pub(super) fn push_attrib(c: &mut Context, mask: u32) {
    if c.attrib_stack.len() >= MAX_DEPTH {
        return c.set_error(gl::STACK_OVERFLOW);
    }
    let state = c.snapshot();
    c.attrib_stack.push(Saved { mask, state });
}

/// glPopAttrib(): GL_STACK_UNDERFLOW when the stack is empty.
pub(super) fn pop_attrib(c: &mut Context) {
    let Some(saved) = c.attrib_stack.pop() else {
        return c.set_error(gl::STACK_UNDERFLOW);
    };
    c.restore(saved.mask, &saved.state);
}

/// glPushClientAttrib(mask): the pixel-store state and the vertex arrays.
pub(super) fn push_client_attrib(c: &mut Context, mask: u32) {
    if c.client_attrib_stack.len() >= MAX_DEPTH {
        return c.set_error(gl::STACK_OVERFLOW);
    }
    c.client_attrib_stack.push(SavedClient {
        mask,
        unpack: c.unpack,
        pack: c.pack,
        arrays: c.client_arrays().clone(),
        client_active: c.tex.client_active,
    });
}

/// glPopClientAttrib().
pub(super) fn pop_client_attrib(c: &mut Context) {
    let Some(s) = c.client_attrib_stack.pop() else {
        return c.set_error(gl::STACK_UNDERFLOW);
    };
    if s.mask & gl::CLIENT_PIXEL_STORE_BIT != 0 {
        c.unpack = s.unpack;
        c.pack = s.pack;
    }
    if s.mask & gl::CLIENT_VERTEX_ARRAY_BIT != 0 {
        c.set_client_arrays(s.arrays);
        c.tex.client_active = s.client_active;
    }
}

/// Copies each named field from `src` into `dst`.
macro_rules! copy {
    ($dst:ident, $src:ident; $($($field:ident).+),* $(,)?) => {
        $( $dst.$($field).+ = $src.$($field).+.clone(); )*
    };
}

impl Context {
    /// glXCopyContext: the groups of `mask` (glPushAttrib's bits) copied from `src`.
    pub fn copy_attribs_from(&mut self, src: &Context, mask: u32) {
        self.restore(mask, src);
        self.derived = None;
    }

    /// Whether glDrawBuffer names the front buffer (GL_FRONT, GL_FRONT_LEFT, GL_LEFT or
    /// GL_FRONT_AND_BACK).
    pub fn draws_to_front(&self) -> bool {
        matches!(
            self.draw_buffer,
            gl::FRONT | gl::FRONT_LEFT | gl::LEFT | gl::FRONT_AND_BACK
        )
    }

    /// A copy of the state without the buffers, lists and stacks (which no group holds).
    fn snapshot(&mut self) -> Box<Context> {
        let fb = std::mem::replace(&mut self.fb, Framebuffer::new(1, 1).expect("1 × 1"));
        let lists = std::mem::take(&mut self.lists);
        let vertices = std::mem::take(&mut self.vertices);
        let compiling = self.compiling.take();
        let stack = std::mem::take(&mut self.attrib_stack);
        let buffers = self.take_color_buffers();
        let copy = Box::new(self.clone());
        self.put_color_buffers(buffers);
        (self.fb, self.lists, self.vertices) = (fb, lists, vertices);
        (self.compiling, self.attrib_stack) = (compiling, stack);
        copy
    }

    /// Restores the groups of `mask` from `s`.
    fn restore(&mut self, mask: u32, s: &Context) {
        let d = self;
        let on = |bit: u32| mask & bit != 0;
        if on(gl::CURRENT_BIT) {
            copy!(d, s; color, normal, edge_flag, raster);
        }
        if on(gl::POINT_BIT) {
            copy!(d, s; point_size, caps.point_smooth);
        }
        if on(gl::LINE_BIT) {
            copy!(d, s; line_width, caps.line_smooth, caps.line_stipple, stipple);
        }
        if on(gl::POLYGON_BIT) {
            copy!(d, s; caps.cull_face, cull_face, front_face, polygon_mode,
                caps.polygon_stipple, caps.offset_point, caps.offset_line, caps.offset_fill,
                polygon_offset);
        }
        if on(gl::POLYGON_STIPPLE_BIT) {
            copy!(d, s; polygon_stipple);
        }
        if on(gl::PIXEL_MODE_BIT) {
            copy!(d, s; zoom, transfer);
            d.colors.read = s.colors.read;
        }
        if on(gl::LIGHTING_BIT) {
            copy!(d, s; caps.color_material, color_material_mode, color_material_face,
                materials, light_model, caps.lighting, lights, caps.lights, shading);
        }
        if on(gl::FOG_BIT) {
            copy!(d, s; caps.fog, fog);
        }
        if on(gl::DEPTH_BUFFER_BIT) {
            copy!(d, s; caps.depth_test, depth_func, clear_depth, depth_write);
        }
        if on(gl::ACCUM_BUFFER_BIT) {
            copy!(d, s; clear_accum);
        }
        if on(gl::STENCIL_BUFFER_BIT) {
            copy!(d, s; caps.stencil_test, stencil, clear_stencil);
        }
        if on(gl::VIEWPORT_BIT) {
            copy!(d, s; viewport, depth_range);
        }
        if on(gl::TRANSFORM_BIT) {
            copy!(d, s; matrix_mode, clip_planes, caps.clip_planes, caps.normalize,
                caps.rescale_normal);
        }
        if on(gl::ENABLE_BIT) {
            copy!(d, s; caps);
        }
        if on(gl::COLOR_BUFFER_BIT) {
            copy!(d, s; caps.alpha_test, alpha_func, caps.blend, blend_func,
                blend_equation, blend_color, caps.dither, caps.color_logic_op,
                caps.index_logic_op, logic_op, clear_color, color_mask, index_mask, draw_buffer);
            d.place_draw_buffer();
        }
        if on(gl::LIST_BIT) {
            copy!(d, s; list_base);
        }
        if on(gl::SCISSOR_BIT) {
            copy!(d, s; caps.scissor, scissor_box);
        }
        if on(gl::MULTISAMPLE_BIT) || on(gl::ENABLE_BIT) {
            copy!(d, s; caps.multisample, caps.sample_alpha_to_coverage,
                caps.sample_alpha_to_one, caps.sample_coverage);
        }
        if on(gl::MULTISAMPLE_BIT) {
            copy!(d, s; sample_coverage);
        }
        if on(gl::CURRENT_BIT) {
            copy!(d, s; index);
        }
        if on(gl::COLOR_BUFFER_BIT) {
            copy!(d, s; clear_index);
        }
        if on(gl::EVAL_BIT) || on(gl::ENABLE_BIT) {
            copy!(d, s; eval.enabled1, eval.enabled2, eval.auto_normal);
        }
        if on(gl::EVAL_BIT) {
            copy!(d, s; eval.grid1, eval.grid2);
        }
        d.tex.restore(
            &s.tex,
            on(gl::CURRENT_BIT),
            on(gl::ENABLE_BIT),
            on(gl::TEXTURE_BIT),
        );
    }
}
