//! Feedback (tests/c/gl_transfer.c "feedback", call for call): the feedback buffer printed as
//! text against Mesa's (tests/images/gl/feedback.txt) and the scene's picture.

use super::*;

/// The feedback buffer's `values`, one primitive a line, as tests/c/gl_transfer.c prints them.
fn print_feedback(kind: u32, b: &[f32]) -> String {
    let k = match kind {
        gl::GL_2D => 2,
        gl::GL_3D => 3,
        gl::GL_3D_COLOR => 7,
        gl::GL_3D_COLOR_TEXTURE => 11,
        _ => 12,
    };
    let mut out = String::new();
    let mut i = 0;
    while i < b.len() {
        let token = b[i] as u32;
        i += 1;
        let vertices = match token {
            gl::POINT_TOKEN => {
                out += "point";
                1
            }
            gl::LINE_TOKEN => {
                out += "line";
                2
            }
            gl::LINE_RESET_TOKEN => {
                out += "line-reset";
                2
            }
            gl::POLYGON_TOKEN => {
                let n = b[i] as usize;
                i += 1;
                out += &format!("polygon {n}");
                n
            }
            gl::BITMAP_TOKEN => {
                out += "bitmap";
                1
            }
            gl::DRAW_PIXEL_TOKEN => {
                out += "draw-pixel";
                1
            }
            gl::COPY_PIXEL_TOKEN => {
                out += "copy-pixel";
                1
            }
            gl::PASS_THROUGH_TOKEN => {
                out += &format!("pass-through {:.3}\n", b[i]);
                i += 1;
                continue;
            }
            _ => panic!("unknown token {token}"),
        };
        for _ in 0..vertices {
            out += " |";
            for v in &b[i..i + k] {
                out += &format!(" {v:.3}");
            }
            i += k;
        }
        out += "\n";
    }
    out
}

/// Everything feedback reports, as gl_transfer.c's feedback_scene draws it.
fn feedback_scene(c: &mut Context) {
    let bits = vec![0xff, 0, 0, 0, 0xff, 0, 0, 0]; // rows padded to 4 bytes
    let pixel = vec![255, 0, 0, 255];
    c.pass_through(1.0);
    c.begin(gl::TRIANGLES);
    for (colour, st, p) in [
        ([1.0, 0.0, 0.0], [0.0, 0.0], [10.0, 10.0, 0.5]),
        ([0.0, 1.0, 0.0], [1.0, 0.0], [60.0, 12.0, 0.0]),
        ([0.0, 0.0, 1.0], [0.0, 1.0], [30.0, 50.0, -0.5]),
    ] {
        c.color3(colour[0], colour[1], colour[2]);
        c.tex_coord2(st[0], st[1]);
        c.vertex3(p[0], p[1], p[2]);
    }
    for (x, y) in [(10.0, 60.0), (30.0, 90.0), (50.0, 60.0)] {
        c.vertex3(x, y, 0.0);
    }
    c.end();
    c.color4(0.2, 0.4, 0.6, 0.8);
    c.begin(gl::QUADS);
    c.tex_coord4(0.5, 0.25, 0.0, 2.0);
    for (x, y) in [(70.0, 10.0), (100.0, 10.0), (100.0, 40.0), (70.0, 40.0)] {
        c.vertex2(x, y);
    }
    c.end();
    c.pass_through(2.5);
    c.begin(gl::LINE_STRIP);
    for (colour, (x, y)) in [
        ([1.0, 1.0, 0.0], (110.0, 10.0)),
        ([0.0, 1.0, 1.0], (150.0, 20.0)),
        ([1.0, 0.0, 1.0], (130.0, 50.0)),
    ] {
        c.color3(colour[0], colour[1], colour[2]);
        c.vertex2(x, y);
    }
    c.end();
    c.begin(gl::LINES);
    for (x, y) in [
        (160.0, 10.0),
        (190.0, 40.0),
        (180.0, 60.0),
        (260.0, 90.0),
        (-50.0, 5.0),
        (-10.0, 5.0),
        (160.0, 80.0),
        (190.0, 70.0),
    ] {
        c.vertex2(x, y);
    }
    c.end();
    c.begin(gl::LINE_LOOP);
    for (x, y) in [(20.0, 70.0), (40.0, 70.0), (30.0, 85.0)] {
        c.vertex2(x, y);
    }
    c.end();
    c.begin(gl::POINTS);
    c.vertex3(120.0, 80.0, 0.25);
    c.vertex2(300.0, 50.0);
    c.vertex2(140.0, 90.0);
    c.end();
    c.color3(0.5, 0.5, 0.5);
    c.tex_coord2(0.75, 0.5);
    c.raster_pos4(60.0, 70.0, 0.0, 1.0);
    c.bitmap(8, 2, 0.0, 0.0, 10.0, 0.0, bits.clone());
    c.raster_pos4(80.0, 75.0, 0.5, 1.0);
    c.draw_pixels(1, 1, gl::RGBA, gl::UNSIGNED_BYTE, pixel.clone());
    c.raster_pos4(90.0, 60.0, 0.0, 1.0);
    c.copy_pixels(0, 0, 4, 4, gl::COLOR);
    c.raster_pos4(500.0, 60.0, 0.0, 1.0);
    c.bitmap(8, 2, 0.0, 0.0, 10.0, 0.0, bits);
    c.draw_pixels(1, 1, gl::RGBA, gl::UNSIGNED_BYTE, pixel);
}

fn ortho_window(c: &mut Context) {
    c.matrix_mode(gl::PROJECTION);
    c.load_identity();
    c.ortho(0.0, 200.0, 0.0, 100.0, -1.0, 1.0);
    c.matrix_mode(gl::MODELVIEW);
    c.load_identity();
}

/// Every feedback type, lit and texture-generated coordinates in 4D_COLOR_TEXTURE, a two-sided
/// back face, an overflowing buffer: the text equals Mesa's (numbers within 0.002, the reset
/// tokens Mesa does not report read as line tokens), and the scene drawn after, its picture.
#[test]
fn feedback_matches_mesa() {
    let mut text = String::new();
    run("feedback", 200, 100, |c| {
        ortho_window(c);
        c.enable(gl::CULL_FACE);
        let types = [
            (gl::GL_2D, "2D"),
            (gl::GL_3D, "3D"),
            (gl::GL_3D_COLOR, "3D_COLOR"),
            (gl::GL_3D_COLOR_TEXTURE, "3D_COLOR_TEXTURE"),
            (gl::GL_4D_COLOR_TEXTURE, "4D_COLOR_TEXTURE"),
        ];
        for (t, (kind, name)) in types.into_iter().enumerate() {
            c.feedback_buffer(4096, kind);
            c.render_mode(gl::FEEDBACK);
            if t == 1 {
                c.enable(gl::LINE_STIPPLE);
            }
            feedback_scene(c);
            c.disable(gl::LINE_STIPPLE);
            let n = c.render_mode(gl::RENDER);
            text += &format!("{name}: {n} values\n");
            text += &print_feedback(kind, &c.feedback_values()[..n as usize]);
        }
        c.disable(gl::CULL_FACE);

        let texel = [255u8; 4];
        let tex = c.gen_textures(1)[0];
        c.bind_texture(gl::TEXTURE_2D, tex);
        c.tex_parameter(
            gl::TEXTURE_2D,
            gl::TEXTURE_MIN_FILTER,
            [gl::NEAREST as f32, 0.0, 0.0, 0.0],
        );
        c.tex_image_2d(
            gl::TEXTURE_2D,
            0,
            gl::RGBA as i32,
            1,
            1,
            0,
            gl::RGBA,
            gl::UNSIGNED_BYTE,
            Some(&texel),
        );
        c.feedback_buffer(4096, gl::GL_4D_COLOR_TEXTURE);
        c.render_mode(gl::FEEDBACK);
        c.matrix_mode(gl::PROJECTION);
        c.load_identity();
        c.glu_perspective(50.0, 2.0, 1.0, 10.0);
        c.matrix_mode(gl::MODELVIEW);
        c.load_identity();
        c.translate(0.0, 0.0, -4.0);
        c.matrix_mode(gl::TEXTURE);
        c.load_identity();
        c.translate(0.25, 0.0, 0.0);
        c.scale(2.0, 1.0, 1.0);
        c.matrix_mode(gl::MODELVIEW);
        let mode = |m: u32| [f64::from(m), 0.0, 0.0, 0.0];
        c.tex_gen(gl::S, gl::TEXTURE_GEN_MODE, mode(gl::OBJECT_LINEAR));
        c.tex_gen(gl::S, gl::OBJECT_PLANE, [0.5, 0.0, 0.0, 0.5]);
        c.tex_gen(gl::T, gl::TEXTURE_GEN_MODE, mode(gl::EYE_LINEAR));
        c.tex_gen(gl::T, gl::EYE_PLANE, [0.0, 0.25, 0.25, 0.0]);
        c.enable(gl::TEXTURE_GEN_S);
        c.enable(gl::TEXTURE_GEN_T);
        c.enable(gl::TEXTURE_2D);
        c.enable(gl::LIGHTING);
        c.enable(gl::LIGHT0);
        c.begin(gl::TRIANGLES);
        c.normal3(0.0, 0.0, 1.0);
        c.vertex3(-1.0, -1.0, 0.0);
        c.normal3(0.6, 0.0, 0.8);
        c.vertex3(1.0, -1.0, -1.0);
        c.normal3(0.0, 0.6, 0.8);
        c.vertex3(0.0, 1.0, 0.5);
        c.end();
        c.disable(gl::TEXTURE_GEN_S);
        c.disable(gl::TEXTURE_GEN_T);
        c.disable(gl::TEXTURE_2D);
        c.matrix_mode(gl::TEXTURE);
        c.load_identity();
        c.matrix_mode(gl::MODELVIEW);
        c.light_model(gl::LIGHT_MODEL_TWO_SIDE, [1.0, 0.0, 0.0, 0.0]);
        c.material(gl::BACK, gl::AMBIENT_AND_DIFFUSE, [0.1, 0.9, 0.2, 1.0]);
        c.begin(gl::TRIANGLES);
        c.normal3(0.0, 0.0, 1.0);
        c.vertex3(-1.0, 0.0, 0.0);
        c.vertex3(-1.0, 1.0, 0.0);
        c.vertex3(0.0, 0.0, 0.0);
        c.end();
        c.disable(gl::LIGHTING);
        let n = c.render_mode(gl::RENDER);
        text += &format!("lit: {n} values\n");
        text += &print_feedback(gl::GL_4D_COLOR_TEXTURE, &c.feedback_values()[..n as usize]);

        // Too small a buffer: -1, and what fits is written.
        c.feedback_buffer(10, gl::GL_2D);
        c.render_mode(gl::FEEDBACK);
        c.begin(gl::TRIANGLES);
        for _ in 0..2 {
            c.vertex3(-1.0, -1.0, 0.0);
            c.vertex3(1.0, -1.0, 0.0);
            c.vertex3(0.0, 1.0, 0.0);
        }
        c.end();
        let n = c.render_mode(gl::RENDER);
        text += &format!("overflow: {n}\n");
        let mut values = c.feedback_values().to_vec();
        values.resize(12, -7.0);
        for v in values {
            text += &format!(" {v:.3}");
        }
        text += "\n";
        c.pass_through(9.0);

        ortho_window(c);
        c.clear_color(0.1, 0.1, 0.1, 1.0);
        c.clear(gl::COLOR_BUFFER_BIT);
        c.enable(gl::CULL_FACE);
        feedback_scene(c);
        c.disable(gl::CULL_FACE);
    });
    let mesa = std::fs::read_to_string(common::images("gl").join("feedback.txt")).unwrap();
    common::compare_feedback(&text, &mesa);
}
