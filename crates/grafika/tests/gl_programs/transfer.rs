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
    common::compare_printed(&text, &mesa);
}

/// Pixel transfer (tests/c/gl_transfer.c "pixel_transfer", call for call): scale and bias on
/// glDrawPixels, glCopyPixels and glReadPixels, colour maps on a texture upload, colour
/// indices through the I_TO_* maps, stencil indices, a depth copy; the picture equals Mesa's.
#[test]
fn pixel_transfer_matches_mesa() {
    run("pixel_transfer", 200, 100, |c| {
        let mut ramp = vec![0u8; 32 * 16 * 3];
        for j in 0..16 {
            for i in 0..32 {
                let p = &mut ramp[3 * (j * 32 + i)..][..3];
                p.copy_from_slice(&[(i * 8) as u8, (j * 16) as u8, (255 - i * 8) as u8]);
            }
        }
        let index: Vec<u8> = (0..256)
            .map(|k| ((k % 16 / 4 + k / 16 / 4) % 4) as u8)
            .collect();
        let stencil: Vec<u8> = (0..256).map(|k| ((k % 16 + k / 16) / 8) as u8).collect();
        c.clear_color(0.1, 0.1, 0.15, 1.0);
        c.clear_stencil(0);
        c.clear_depth(1.0);
        c.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT);
        ortho_window(c);
        c.pixel_store(gl::UNPACK_ALIGNMENT, 1);
        c.pixel_store(gl::PACK_ALIGNMENT, 1);
        let at = |c: &mut Context, x: f64, y: f64| c.raster_pos4(x, y, 0.0, 1.0);
        // 1. The ramp as it is, then scaled and biased.
        at(c, 4.0, 80.0);
        c.draw_pixels(32, 16, gl::RGB, gl::UNSIGNED_BYTE, ramp.clone());
        for (p, v) in [
            (gl::RED_SCALE, 0.5),
            (gl::GREEN_BIAS, 0.25),
            (gl::BLUE_SCALE, 2.0),
            (gl::BLUE_BIAS, -0.5),
        ] {
            c.pixel_transfer(p, v);
        }
        at(c, 40.0, 80.0);
        c.draw_pixels(32, 16, gl::RGB, gl::UNSIGNED_BYTE, ramp.clone());
        for (p, v) in [
            (gl::RED_SCALE, 1.0),
            (gl::GREEN_BIAS, 0.0),
            (gl::BLUE_SCALE, 1.0),
            (gl::BLUE_BIAS, 0.0),
        ] {
            c.pixel_transfer(p, v);
        }
        // 2, 3. A texture made under colour maps, drawn without them.
        let f32s = |v: Vec<f32>| v.into_iter().map(f64::from).collect::<Vec<f64>>();
        let red: Vec<f32> = (0..8).map(|i| 1.0 - i as f32 / 7.0).collect();
        let blue: Vec<f32> = (0..256).map(|i| i as f32 / 255.0).collect();
        c.pixel_map(gl::PIXEL_MAP_R_TO_R, f32s(red));
        c.pixel_map(gl::PIXEL_MAP_G_TO_G, f32s(vec![0.2, 0.9]));
        c.pixel_map(gl::PIXEL_MAP_B_TO_B, f32s(blue));
        c.pixel_transfer(gl::MAP_COLOR, 1.0);
        let tex = c.gen_textures(1)[0];
        c.bind_texture(gl::TEXTURE_2D, tex);
        for p in [gl::TEXTURE_MIN_FILTER, gl::TEXTURE_MAG_FILTER] {
            c.tex_parameter(gl::TEXTURE_2D, p, [gl::NEAREST as f32, 0.0, 0.0, 0.0]);
        }
        c.tex_image_2d(
            gl::TEXTURE_2D,
            0,
            gl::RGB as i32,
            32,
            16,
            0,
            gl::RGB,
            gl::UNSIGNED_BYTE,
            Some(&ramp),
        );
        c.pixel_transfer(gl::MAP_COLOR, 0.0);
        c.enable(gl::TEXTURE_2D);
        c.tex_envi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
        c.begin(gl::QUADS);
        for (s, t, x, y) in [
            (0.0, 0.0, 112.1, 80.1),
            (1.0, 0.0, 144.1, 80.1),
            (1.0, 1.0, 144.1, 96.1),
            (0.0, 1.0, 112.1, 96.1),
        ] {
            c.tex_coord2(s, t);
            c.vertex2(f64::from(x as f32), f64::from(y as f32));
        }
        c.end();
        c.disable(gl::TEXTURE_2D);
        // 4. Colour indices through a four-colour palette.
        for (map, v) in [
            (gl::PIXEL_MAP_I_TO_R, [1.0, 0.0, 0.0, 1.0]),
            (gl::PIXEL_MAP_I_TO_G, [0.0, 1.0, 0.0, 1.0]),
            (gl::PIXEL_MAP_I_TO_B, [0.0, 0.0, 1.0, 0.0]),
            (gl::PIXEL_MAP_I_TO_A, [1.0; 4]),
        ] {
            c.pixel_map(map, v.to_vec());
        }
        at(c, 150.0, 80.0);
        c.draw_pixels(16, 16, gl::COLOR_INDEX, gl::UNSIGNED_BYTE, index);
        // 5. Stencil indices, then a quad where the stencil is 3.
        c.pixel_map(
            gl::PIXEL_MAP_S_TO_S,
            vec![0.0, 3.0, 0.0, 3.0, 1.0, 1.0, 1.0, 1.0],
        );
        at(c, 4.0, 50.0);
        c.draw_pixels(16, 16, gl::STENCIL_INDEX, gl::UNSIGNED_BYTE, stencil);
        c.enable(gl::STENCIL_TEST);
        c.stencil_func(gl::EQUAL, 3, 0xff);
        c.color3(1.0, 0.8, 0.2);
        c.rect(0.0, 45.0, 30.0, 70.0);
        c.disable(gl::STENCIL_TEST);
        // 6. glCopyPixels with a red scale.
        c.pixel_transfer(gl::RED_SCALE, 3.0);
        at(c, 40.0, 50.0);
        c.copy_pixels(4, 80, 32, 16, gl::COLOR);
        c.pixel_transfer(gl::RED_SCALE, 1.0);
        // 7. glReadPixels with a green scale and an alpha bias, drawn back as read.
        c.pixel_transfer(gl::GREEN_SCALE, 0.0);
        c.pixel_transfer(gl::ALPHA_BIAS, -0.5);
        let back = c
            .read_pixels(40, 80, 24, 24, gl::RGBA, gl::UNSIGNED_BYTE)
            .unwrap();
        c.pixel_transfer(gl::GREEN_SCALE, 1.0);
        c.pixel_transfer(gl::ALPHA_BIAS, 0.0);
        c.enable(gl::BLEND);
        c.blend_func(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA);
        at(c, 76.0, 45.0);
        c.draw_pixels(24, 24, gl::RGBA, gl::UNSIGNED_BYTE, back);
        c.disable(gl::BLEND);
        // 8. A triangle's depths copied through the depth test.
        c.enable(gl::DEPTH_TEST);
        c.color3(0.3, 0.3, 0.8);
        c.begin(gl::TRIANGLES);
        c.vertex3(110.0, 10.0, 0.5);
        c.vertex3(150.0, 10.0, -0.5);
        c.vertex3(130.0, 40.0, 0.0);
        c.end();
        c.color3(0.9, 0.3, 0.6);
        at(c, 155.0, 10.0);
        c.copy_pixels(110, 10, 40, 32, gl::DEPTH);
        c.disable(gl::DEPTH_TEST);
        // The maps and the state read back (the C program prints them, also as integers).
        assert_eq!(c.get_integerv(gl::PIXEL_MAP_R_TO_R_SIZE), [8]);
        assert_eq!(c.get_pixel_map(gl::PIXEL_MAP_S_TO_S).unwrap()[1], 3.0);
        assert_eq!(c.get_integerv(gl::MAX_PIXEL_MAP_TABLE), [256]);
        c.pixel_map(gl::PIXEL_MAP_I_TO_R, vec![0.0; 3]);
        assert_eq!(c.get_error(), gl::INVALID_VALUE);
        c.pixel_map(gl::PIXEL_MAP_R_TO_R, Vec::new());
        assert_eq!(c.get_error(), gl::INVALID_VALUE);
        c.pixel_map(gl::PIXEL_MAP_R_TO_R + 4, vec![0.0]);
        assert_eq!(c.get_error(), gl::INVALID_ENUM);
        c.pixel_transfer(gl::ZOOM_X, 1.0);
        assert_eq!(c.get_error(), gl::INVALID_ENUM);
    });
}
