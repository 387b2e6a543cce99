//! Small OpenGL programs, each covering a part of the GL interface, against Mesa's pictures of
//! the same programs in C: tests/c/gl_programs.c, call for call (references in
//! tests/images/gl/, made by tests/images/gl/make_references.sh; tolerances in the .toml files).

#[path = "../common/mod.rs"]
mod common;

mod buffers;
mod depth_of_field;
mod eval;
mod glu_mipmaps;
mod glu_nurbs;
mod glu_tess;
mod glut_and_glu;
mod pixels;
mod primitives;
mod selection;
mod separate_specular;
mod state;
mod tex_lines;
mod texture_units;
mod textures;
mod transfer;

pub(crate) use buffers::*;
pub(crate) use primitives::*;

pub(crate) use grafika::gl::{consts as gl, Context};

/// Eight vertex colours, cycled.
pub(crate) const COLOURS: [[f32; 3]; 8] = [
    [1.0, 0.2, 0.2],
    [0.2, 1.0, 0.2],
    [0.3, 0.4, 1.0],
    [1.0, 1.0, 0.2],
    [0.2, 1.0, 1.0],
    [1.0, 0.3, 1.0],
    [1.0, 1.0, 1.0],
    [1.0, 0.6, 0.1],
];

/// The eight comparison functions, in their enum order (glDepthFunc, glAlphaFunc).
pub(crate) const COMPARISONS: [u32; 8] = [
    gl::NEVER,
    gl::LESS,
    gl::EQUAL,
    gl::LEQUAL,
    gl::GREATER,
    gl::NOTEQUAL,
    gl::GEQUAL,
    gl::ALWAYS,
];

/// A 16 × 16 RGBA byte image bound as texture `name` (GL_TEXTURE_2D), both filters `filter`:
/// glBindTexture, glTexParameteri ×2, glTexImage2D — as the C programs write it.
pub(crate) fn rgba_texture_16(c: &mut Context, name: u32, filter: u32, texels: &[u8]) {
    c.bind_texture(gl::TEXTURE_2D, name);
    c.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, filter as i32);
    c.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, filter as i32);
    let rgba = gl::RGBA as i32;
    c.tex_image_2d(
        gl::TEXTURE_2D,
        0,
        rgba,
        16,
        16,
        0,
        gl::RGBA,
        gl::UNSIGNED_BYTE,
        Some(texels),
    );
}

/// glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluOrtho2D(l, r, b, t).
pub(crate) fn project_2d(c: &mut Context, l: f64, r: f64, b: f64, t: f64) {
    c.matrix_mode(gl::PROJECTION);
    c.load_identity();
    c.glu_ortho_2d(l, r, b, t);
}

pub(crate) fn run(name: &str, width: u32, height: u32, program: impl FnOnce(&mut Context)) {
    let mut c = Context::new(width, height).unwrap();
    c.viewport(0, 0, width as i32, height as i32);
    program(&mut c);
    c.finish();
    assert_eq!(c.get_error(), gl::NO_ERROR, "{name}");
    common::compare("gl", name, &c.framebuffer().color);
}
