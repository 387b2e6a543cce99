//! GL_LIGHT_MODEL_COLOR_CONTROL (tests/c/gl_textures.c "separate_specular", call for call):
//! lit, textured spheres with a white highlight under GL_SINGLE_COLOR and
//! GL_SEPARATE_SPECULAR_COLOR, smooth and flat, two-sided on a sphere cut open, and untextured.

use super::textures::checker;
use super::*;
use grafika::gl::quadric::Quadric;

#[test]
fn separate_specular_colour_matches_mesa() {
    run("separate_specular", 250, 100, |c| {
        let texels = checker(16, 3);
        c.clear_color(0.1, 0.1, 0.15, 1.0);
        c.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
        c.enable(gl::DEPTH_TEST);
        c.enable(gl::LIGHTING);
        c.enable(gl::LIGHT0);
        c.light(gl::LIGHT0, gl::POSITION, [-1.0, 1.0, 2.0, 0.0]);
        c.material(gl::FRONT_AND_BACK, gl::SPECULAR, [1.0; 4]);
        c.material(gl::FRONT_AND_BACK, gl::SHININESS, [20.0, 0.0, 0.0, 0.0]);
        let tex = c.gen_textures(1);
        rgba_texture_16(c, tex[0], gl::LINEAR, &texels);
        c.tex_envi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::MODULATE as i32);
        c.matrix_mode(gl::PROJECTION);
        c.load_identity();
        c.glu_perspective(40.0, 2.5, 1.0, 20.0);
        c.matrix_mode(gl::MODELVIEW);
        let mut q = Quadric::default();
        q.set_texture(true);
        let control = |mode: u32| [mode as f32; 4];
        for k in 0..5 {
            c.load_identity();
            if k == 3 {
                c.light_model(gl::LIGHT_MODEL_TWO_SIDE, [1.0; 4]);
                c.clip_plane(gl::CLIP_PLANE0, [0.0, 0.0, -1.0, -6.6]);
                c.enable(gl::CLIP_PLANE0);
            }
            c.translate(-4.4 + 2.2 * f64::from(k), 0.0, -7.0);
            c.rotate(-70.0, 1.0, 0.0, 0.0);
            let mode = if k == 0 {
                gl::SINGLE_COLOR
            } else {
                gl::SEPARATE_SPECULAR_COLOR
            };
            c.light_model(gl::LIGHT_MODEL_COLOR_CONTROL, control(mode));
            c.shade_model(if k == 2 { gl::FLAT } else { gl::SMOOTH });
            if k == 4 {
                c.disable(gl::TEXTURE_2D);
            } else {
                c.enable(gl::TEXTURE_2D);
            }
            c.glu_sphere(&mut q, 0.9, 16, 10);
            c.disable(gl::CLIP_PLANE0);
            c.light_model(gl::LIGHT_MODEL_TWO_SIDE, [0.0; 4]);
        }
        assert_eq!(
            c.get_integerv(gl::LIGHT_MODEL_COLOR_CONTROL),
            [gl::SEPARATE_SPECULAR_COLOR as i32]
        );
        c.light_model(gl::LIGHT_MODEL_COLOR_CONTROL, [gl::LIGHT0 as f32; 4]);
        assert_eq!(c.get_error(), gl::INVALID_ENUM);
        c.disable(gl::TEXTURE_2D);
        c.disable(gl::LIGHTING);
        c.shade_model(gl::SMOOTH);
        c.light_model(gl::LIGHT_MODEL_COLOR_CONTROL, control(gl::SINGLE_COLOR));
    });
}
