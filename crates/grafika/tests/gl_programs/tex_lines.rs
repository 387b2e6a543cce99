//! Textured lines and points (tests/c/gl_textures.c "tex_lines", call for call): a checker on
//! lines of width 1 and 3 and on points of size 1 and 5 (GL_MODULATE, NEAREST), a triangle's
//! edges in GL_LINE polygon mode, and a 1D ramp (LINEAR) along lines in perspective.

use super::textures::checker;
use super::*;

#[test]
fn textured_lines_and_points_match_mesa() {
    run("tex_lines", 250, 100, |c| {
        let texels = checker(16, 5);
        let ramp: Vec<u8> = (0..8u8).flat_map(|i| [i * 36, 255 - i * 30, 90]).collect();
        c.clear_color(0.1, 0.1, 0.15, 1.0);
        c.clear(gl::COLOR_BUFFER_BIT);
        let tex = c.gen_textures(2);
        rgba_texture_16(c, tex[0], gl::NEAREST, &texels);
        c.tex_envi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::MODULATE as i32);
        c.enable(gl::TEXTURE_2D);
        project_2d(c, 0.0, 250.0, 0.0, 100.0);
        c.matrix_mode(gl::MODELVIEW);
        c.load_identity();
        let v = |c: &mut Context, x: f32, y: f32| c.vertex2(x.into(), y.into());
        c.begin(gl::LINES);
        c.color3(1.0, 1.0, 1.0);
        c.tex_coord2(0.01, 0.1);
        v(c, 5.5, 90.5);
        c.color3(1.0, 1.0, 0.0);
        c.tex_coord2(3.01, 0.1);
        v(c, 95.5, 90.5);
        c.color3(1.0, 1.0, 1.0);
        c.tex_coord2(0.0, 0.0);
        v(c, 5.3, 10.2);
        c.color3(0.0, 1.0, 1.0);
        c.tex_coord2(2.0, 2.0);
        v(c, 80.7, 80.1);
        c.end();
        c.line_width(3.0);
        c.begin(gl::LINE_STRIP);
        c.color3(1.0, 1.0, 1.0);
        for (s, t, x, y) in [
            (0.0, 0.5, 20.0, 20.0),
            (1.5, 0.7, 95.0, 30.0),
            (2.5, 2.0, 90.0, 70.0),
        ] {
            c.tex_coord2(s, t);
            v(c, x, y);
        }
        c.end();
        c.line_width(1.0);
        c.point_size(5.0);
        c.begin(gl::POINTS);
        for k in 0..8 {
            c.tex_coord2(k as f32 / 8.0 + 0.03, 0.1);
            v(c, 110.5 + 8.0 * k as f32, 90.5);
        }
        c.end();
        c.point_size(1.0);
        c.begin(gl::POINTS);
        for k in 0..32 {
            c.tex_coord2(k as f32 / 16.0, k as f32 / 32.0);
            v(c, 110.5 + 2.0 * k as f32, 80.5);
        }
        c.end();
        c.polygon_mode(gl::FRONT_AND_BACK, gl::LINE);
        c.begin(gl::TRIANGLES);
        for (s, t, x, y) in [
            (0.0, 0.0, 110.0, 10.0),
            (2.0, 0.0, 180.0, 15.0),
            (1.0, 2.0, 140.0, 70.0),
        ] {
            c.tex_coord2(s, t);
            v(c, x, y);
        }
        c.end();
        c.polygon_mode(gl::FRONT_AND_BACK, gl::FILL);
        c.disable(gl::TEXTURE_2D);
        c.bind_texture(gl::TEXTURE_1D, tex[1]);
        c.tex_parameteri(gl::TEXTURE_1D, gl::TEXTURE_MIN_FILTER, gl::LINEAR as i32);
        c.tex_parameteri(gl::TEXTURE_1D, gl::TEXTURE_MAG_FILTER, gl::LINEAR as i32);
        c.tex_parameteri(gl::TEXTURE_1D, gl::TEXTURE_WRAP_S, gl::CLAMP_TO_EDGE as i32);
        let rgb = gl::RGB as i32;
        c.tex_image_1d(
            gl::TEXTURE_1D,
            0,
            rgb,
            8,
            0,
            gl::RGB,
            gl::UNSIGNED_BYTE,
            Some(&ramp),
        );
        c.tex_envi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
        c.enable(gl::TEXTURE_1D);
        c.viewport(190, 0, 60, 100);
        c.matrix_mode(gl::PROJECTION);
        c.load_identity();
        c.frustum(-0.3, 0.3, -0.5, 0.5, 1.0, 20.0);
        c.begin(gl::LINES);
        for k in 0..5 {
            let k = k as f32;
            c.tex_coord2(0.0, 0.0);
            c.vertex3(
                (-0.25f32 + 0.12 * k).into(),
                (-0.45f32).into(),
                (-1.05f32).into(),
            );
            c.tex_coord2(1.0, 0.0);
            c.vertex3((-2.5f32 + 1.2 * k).into(), 6.0, -15.0);
        }
        c.end();
        c.disable(gl::TEXTURE_1D);
    });
}
