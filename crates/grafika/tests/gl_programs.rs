//! Small OpenGL programs, each covering a part of the GL interface, against Mesa's pictures of
//! the same programs in C: tests/c/gl_programs.c, call for call (references in
//! tests/images/gl/, made by tests/images/gl/make_references.sh; tolerances in the .toml files).

mod common;

use grafika::gl::{consts as gl, Context};

/// Eight vertex colours, cycled.
const COLOURS: [[f32; 3]; 8] = [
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
const COMPARISONS: [u32; 8] = [
    gl::NEVER,
    gl::LESS,
    gl::EQUAL,
    gl::LEQUAL,
    gl::GREATER,
    gl::NOTEQUAL,
    gl::GEQUAL,
    gl::ALWAYS,
];

/// glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluOrtho2D(l, r, b, t).
fn project_2d(c: &mut Context, l: f64, r: f64, b: f64, t: f64) {
    c.matrix_mode(gl::PROJECTION);
    c.load_identity();
    c.glu_ortho_2d(l, r, b, t);
}

fn run(name: &str, width: u32, height: u32, program: impl FnOnce(&mut Context)) {
    let mut c = Context::new(width, height).unwrap();
    c.viewport(0, 0, width as i32, height as i32);
    program(&mut c);
    c.finish();
    assert_eq!(c.get_error(), gl::NO_ERROR, "{name}");
    common::compare("gl", name, &c.framebuffer().color);
}

/// The ten glBegin modes, one per 50 × 50 viewport (bottom row first): a zigzag of six
/// vertices for the point, line, triangle and quad-strip modes, eight points of a circle for
/// the fan, quads and polygon; smooth colours, points of size 3.
#[test]
fn all_ten_modes_match_mesa() {
    run("modes", 250, 100, |c| {
        c.clear(gl::COLOR_BUFFER_BIT);
        project_2d(c, 0.0, 10.0, 0.0, 10.0);
        c.shade_model(gl::SMOOTH);
        c.point_size(3.0);
        let zigzag = [
            (1.0, 1.2),
            (3.0, 8.7),
            (5.1, 1.3),
            (7.0, 8.8),
            (8.9, 1.1),
            (9.3, 8.1),
        ];
        let circle: Vec<(f64, f64)> = (0..8)
            .map(|k| {
                let a = std::f64::consts::TAU * f64::from(k) / 8.0 + 0.3;
                (5.0 + 4.1 * a.cos(), 5.0 + 4.1 * a.sin())
            })
            .collect();
        let modes = [
            gl::POINTS,
            gl::LINES,
            gl::LINE_STRIP,
            gl::LINE_LOOP,
            gl::TRIANGLES,
            gl::TRIANGLE_STRIP,
            gl::TRIANGLE_FAN,
            gl::QUADS,
            gl::QUAD_STRIP,
            gl::POLYGON,
        ];
        for (i, &mode) in modes.iter().enumerate() {
            c.viewport(50 * (i as i32 % 5), 50 * (i as i32 / 5), 50, 50);
            let round = matches!(mode, gl::TRIANGLE_FAN | gl::QUADS | gl::POLYGON);
            let points: &[(f64, f64)] = if round { &circle } else { &zigzag };
            c.begin(mode);
            for (k, &(x, y)) in points.iter().enumerate() {
                let [r, g, b] = COLOURS[k % 8];
                c.color3(r, g, b);
                c.vertex2(x, y);
            }
            c.end();
        }
    });
}

/// glPolygonMode and culling on a counter-clockwise and a clockwise triangle, one quadrant
/// each: front as lines and back filled; both as points of size 3; back faces culled; front
/// face set to clockwise and front faces culled.
#[test]
fn polygon_modes_and_culling_match_mesa() {
    run("polygon_modes", 200, 200, |c| {
        c.clear(gl::COLOR_BUFFER_BIT);
        project_2d(c, 0.0, 10.0, 0.0, 10.0);
        c.point_size(3.0);
        let pair = |c: &mut Context| {
            c.begin(gl::TRIANGLES);
            c.color3(1.0, 0.8, 0.2);
            for (x, y) in [(0.7, 1.1), (4.6, 2.2), (2.1, 8.6)] {
                c.vertex2(x, y); // counter-clockwise
            }
            c.color3(0.3, 0.7, 1.0);
            for (x, y) in [(5.4, 1.2), (7.3, 8.9), (9.4, 3.1)] {
                c.vertex2(x, y); // clockwise
            }
            c.end();
        };
        c.viewport(0, 100, 100, 100);
        c.polygon_mode(gl::FRONT, gl::LINE);
        c.polygon_mode(gl::BACK, gl::FILL);
        pair(c);
        c.viewport(100, 100, 100, 100);
        c.polygon_mode(gl::FRONT_AND_BACK, gl::POINT);
        pair(c);
        c.polygon_mode(gl::FRONT_AND_BACK, gl::FILL);
        c.viewport(0, 0, 100, 100);
        c.enable(gl::CULL_FACE);
        c.cull_face(gl::BACK);
        pair(c);
        c.viewport(100, 0, 100, 100);
        c.front_face(gl::CW);
        c.cull_face(gl::FRONT);
        pair(c);
    });
}

/// The eight depth functions, one per 50 × 50 viewport: a red square at depth ½ drawn with
/// GL_LESS, then with the function under test a green square in the same plane over its lower
/// left and a blue square tilted through it over its upper part.
#[test]
fn depth_functions_match_mesa() {
    run("depth_funcs", 200, 100, |c| {
        c.enable(gl::DEPTH_TEST);
        c.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
        c.matrix_mode(gl::PROJECTION);
        c.load_identity();
        c.ortho(0.0, 10.0, 0.0, 10.0, -1.0, 1.0);
        for (i, &func) in COMPARISONS.iter().enumerate() {
            c.viewport(50 * (i as i32 % 4), 50 * (i as i32 / 4), 50, 50);
            c.depth_func(gl::LESS);
            c.color3(0.9, 0.2, 0.2);
            c.rect(1.0, 1.0, 9.0, 9.0);
            c.depth_func(func);
            c.color3(0.2, 0.9, 0.2);
            c.rect(0.5, 0.5, 5.5, 5.5);
            c.color3(0.3, 0.4, 1.0);
            c.begin(gl::QUADS);
            c.vertex3(0.5, 6.0, -0.9);
            c.vertex3(9.5, 6.0, 0.9);
            c.vertex3(9.5, 9.5, 0.9);
            c.vertex3(0.5, 9.5, -0.9);
            c.end();
        }
    });
}

/// Points of sizes 1 to 8 in a row, and lines of widths 1 to 8 at three slopes.
#[test]
fn point_sizes_and_line_widths_match_mesa() {
    run("sizes", 200, 120, |c| {
        c.clear_color(1.0, 1.0, 1.0, 1.0);
        c.clear(gl::COLOR_BUFFER_BIT);
        project_2d(c, 0.0, 200.0, 0.0, 120.0);
        c.color3(0.0, 0.0, 0.0);
        for i in 0..8 {
            let x = 12.3 + 24.0 * f64::from(i);
            c.point_size(1.0 + i as f32);
            c.begin(gl::POINTS);
            c.vertex2(x, 108.4);
            c.end();
            c.line_width(1.0 + i as f32);
            c.begin(gl::LINES);
            c.vertex2(x - 6.0, 70.2);
            c.vertex2(x + 9.0, 95.6); // y-major
            c.vertex2(x - 7.0, 40.3);
            c.vertex2(x + 10.0, 52.7); // x-major
            c.vertex2(x - 7.2, 10.5);
            c.vertex2(x + 10.1, 25.9); // near the diagonal
            c.end();
        }
    });
}

/// The matrix stack: a two-jointed arm of glRect segments under nested glPushMatrix /
/// glTranslate / glRotate / glScale / glPopMatrix, drawn three times at different angles.
#[test]
fn matrix_stack_matches_mesa() {
    run("matrix_stack", 200, 200, |c| {
        c.clear(gl::COLOR_BUFFER_BIT);
        project_2d(c, -100.0, 100.0, -100.0, 100.0);
        c.matrix_mode(gl::MODELVIEW);
        c.load_identity();
        for (k, (shoulder, elbow)) in [(20.0, 30.0), (70.0, -45.0), (150.0, 60.0)]
            .into_iter()
            .enumerate()
        {
            let [r, g, b] = COLOURS[k];
            c.color3(r, g, b);
            c.push_matrix();
            c.translate(0.0, -60.0, 0.0);
            c.rotate(shoulder, 0.0, 0.0, 1.0);
            c.push_matrix();
            c.scale(60.0, 8.0, 1.0);
            c.rect(0.0, -1.0, 1.0, 1.0);
            c.pop_matrix();
            c.translate(60.0, 0.0, 0.0);
            c.rotate(elbow, 0.0, 0.0, 1.0);
            c.push_matrix();
            c.scale(45.0, 6.0, 1.0);
            c.rect(0.0, -1.0, 1.0, 1.0);
            c.pop_matrix();
            c.pop_matrix();
        }
    });
}

/// The same rotated wire cube through glFrustum (left) and glOrtho (right).
#[test]
fn frustum_and_ortho_match_mesa() {
    run("projections", 240, 120, |c| {
        c.clear(gl::COLOR_BUFFER_BIT);
        for (i, perspective) in [true, false].into_iter().enumerate() {
            c.viewport(120 * i as i32, 0, 120, 120);
            c.matrix_mode(gl::PROJECTION);
            c.load_identity();
            if perspective {
                c.frustum(-1.0, 1.0, -1.0, 1.0, 2.0, 10.0);
            } else {
                c.ortho(-2.0, 2.0, -2.0, 2.0, 2.0, 10.0);
            }
            c.matrix_mode(gl::MODELVIEW);
            c.load_identity();
            c.translate(0.0, 0.0, -5.0);
            c.rotate(30.0, 1.0, 0.0, 0.0);
            c.rotate(-35.0, 0.0, 1.0, 0.0);
            let corner = |k: usize| {
                [
                    if k & 1 != 0 { 1.0 } else { -1.0 },
                    if k & 2 != 0 { 1.0 } else { -1.0 },
                    if k & 4 != 0 { 1.0 } else { -1.0 },
                ]
            };
            c.color3(1.0, 1.0, 1.0);
            c.begin(gl::LINES);
            for a in 0..8usize {
                for bit in [1, 2, 4] {
                    if a & bit == 0 {
                        let (p, q) = (corner(a), corner(a | bit));
                        c.vertex3(p[0], p[1], p[2]);
                        c.vertex3(q[0], q[1], q[2]);
                    }
                }
            }
            c.end();
        }
    });
}

/// A disc of `n` triangles about (cx, cy) as one GL_TRIANGLE_FAN in the current colour.
fn disc(c: &mut Context, cx: f64, cy: f64, r: f64, n: u32) {
    c.begin(gl::TRIANGLE_FAN);
    c.vertex2(cx, cy);
    for k in 0..=n {
        let a = std::f64::consts::TAU * f64::from(k) / f64::from(n);
        c.vertex2(cx + r * a.cos(), cy + r * a.sin());
    }
    c.end();
}

/// Display lists: a list holding a shaded fan, a second list that calls it twice under its own
/// transforms (nested), one list compiled with GL_COMPILE_AND_EXECUTE, and glCallList under
/// four modelview rotations.
#[test]
fn display_lists_match_mesa() {
    run("display_lists", 200, 200, |c| {
        c.clear(gl::COLOR_BUFFER_BIT);
        project_2d(c, -100.0, 100.0, -100.0, 100.0);
        c.matrix_mode(gl::MODELVIEW);
        c.load_identity();
        c.shade_model(gl::SMOOTH);
        let base = c.gen_lists(3);
        c.new_list(base, gl::COMPILE);
        c.begin(gl::TRIANGLE_FAN);
        c.color3(1.0, 1.0, 1.0);
        c.vertex2(0.0, 0.0);
        for k in 0..=6 {
            let a = std::f64::consts::TAU * f64::from(k) / 6.0;
            let [r, g, b] = COLOURS[k as usize % 6];
            c.color3(r, g, b);
            c.vertex2(18.0 * a.cos(), 18.0 * a.sin());
        }
        c.end();
        c.end_list();
        c.new_list(base + 1, gl::COMPILE);
        c.push_matrix();
        c.translate(40.0, 20.0, 0.0);
        c.call_list(base);
        c.translate(25.0, 30.0, 0.0);
        c.scale(0.6, 0.6, 1.0);
        c.call_list(base);
        c.pop_matrix();
        c.end_list();
        c.new_list(base + 2, gl::COMPILE_AND_EXECUTE);
        c.color3(0.8, 0.8, 0.8);
        c.rect(-8.0, -8.0, 8.0, 8.0);
        c.end_list();
        for k in 0..4 {
            c.push_matrix();
            c.rotate(90.0 * f64::from(k) + 10.0, 0.0, 0.0, 1.0);
            c.call_list(base + 1);
            c.pop_matrix();
        }
        c.translate(0.0, -90.0, 0.0);
        c.call_list(base + 2);
    });
}

/// Vertex arrays: a smooth GL_TRIANGLE_STRIP band by glDrawArrays from f32 positions and
/// unsigned-byte colours, and a hexagon by glDrawElements with an index list.
#[test]
fn vertex_arrays_match_mesa() {
    use grafika::gl::arrays::Array;
    run("vertex_arrays", 200, 200, |c| {
        c.clear(gl::COLOR_BUFFER_BIT);
        project_2d(c, 0.0, 200.0, 0.0, 200.0);
        c.shade_model(gl::SMOOTH);
        let mut band = Vec::new();
        let mut band_rgb = Vec::new();
        for k in 0..10u8 {
            let x = 10.0 + 20.0 * f32::from(k);
            band.extend_from_slice(&[x, 20.0 + 3.0 * f32::from(k), x + 5.0, 70.0]);
            band_rgb.extend_from_slice(&[25 * k, 255 - 25 * k, 128, 255, 25 * k, 40]);
        }
        // The client state, as the C program sets it: glVertexPointer, glColorPointer,
        // glEnableClientState, then glDrawArrays and glDrawElements.
        c.array_pointer(Array::Vertex, 2, gl::FLOAT, 0, band.as_slice().into());
        c.array_pointer(
            Array::Color,
            3,
            gl::UNSIGNED_BYTE,
            0,
            band_rgb.as_slice().into(),
        );
        c.enable_client_state(gl::VERTEX_ARRAY);
        c.enable_client_state(gl::COLOR_ARRAY);
        c.draw_arrays(gl::TRIANGLE_STRIP, 0, 20);
        let mut hex = vec![130.0f32, 140.0];
        let mut hex_rgb = vec![255u8, 255, 255];
        for k in 0..6 {
            let a = std::f32::consts::TAU * k as f32 / 6.0;
            hex.extend_from_slice(&[130.0 + 50.0 * a.cos(), 140.0 + 50.0 * a.sin()]);
            hex_rgb.extend_from_slice(&[[255, 0, 0], [0, 255, 0], [0, 0, 255]][k % 3]);
        }
        c.array_pointer(Array::Vertex, 2, gl::FLOAT, 0, hex.as_slice().into());
        c.array_pointer(
            Array::Color,
            3,
            gl::UNSIGNED_BYTE,
            0,
            hex_rgb.as_slice().into(),
        );
        let indices = [0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5, 0, 5, 6, 0, 6, 1];
        c.draw_elements(gl::TRIANGLES, &indices);
    });
}

/// Blending: translucent discs (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA) over a checkerboard of
/// glRects, and additive discs (GL_ONE, GL_ONE) in the bottom strip.
#[test]
fn blending_matches_mesa() {
    run("blending", 200, 200, |c| {
        c.clear(gl::COLOR_BUFFER_BIT);
        project_2d(c, 0.0, 200.0, 0.0, 200.0);
        for j in 0..10 {
            for i in 0..10 {
                let v = if (i + j) % 2 == 0 { 0.8 } else { 0.35 };
                c.color3(v, v, v);
                let (x, y) = (20.0 * f64::from(i), 20.0 * f64::from(j));
                c.rect(x, y, x + 20.0, y + 20.0);
            }
        }
        c.enable(gl::BLEND);
        c.blend_func(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA);
        for (k, (x, y)) in [(75.0, 130.0), (125.0, 130.0), (100.0, 90.0)]
            .into_iter()
            .enumerate()
        {
            let [r, g, b] = COLOURS[k];
            c.color4(r, g, b, 0.5);
            disc(c, x, y, 40.0, 32);
        }
        c.blend_func(gl::ONE, gl::ONE);
        for (k, x) in [40.0, 70.0, 100.0].into_iter().enumerate() {
            let [r, g, b] = COLOURS[k];
            c.color4(r * 0.6, g * 0.6, b * 0.6, 1.0);
            disc(c, x, 30.0, 22.0, 24);
        }
    });
}

/// Two-sided lighting: an open cylinder of GL_QUAD_STRIP with outward normals, red in front
/// and blue behind (glMaterial per face, GL_LIGHT_MODEL_TWO_SIDE), a white positional light with
/// specular highlights, seen from above through gluPerspective so its inside shows.
#[test]
fn two_sided_lighting_matches_mesa() {
    run("two_sided", 200, 200, |c| {
        c.clear_color(0.1, 0.1, 0.15, 1.0);
        c.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
        c.enable(gl::DEPTH_TEST);
        c.matrix_mode(gl::PROJECTION);
        c.load_identity();
        c.glu_perspective(40.0, 1.0, 1.0, 20.0);
        c.matrix_mode(gl::MODELVIEW);
        c.load_identity();
        c.glu_look_at(0.0, 4.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
        c.enable(gl::LIGHTING);
        c.enable(gl::LIGHT0);
        c.light(gl::LIGHT0, gl::POSITION, [2.0, 4.0, 3.0, 1.0]);
        c.light(gl::LIGHT0, gl::SPECULAR, [1.0, 1.0, 1.0, 1.0]);
        c.light_model(gl::LIGHT_MODEL_TWO_SIDE, [1.0, 0.0, 0.0, 0.0]);
        c.material(gl::FRONT, gl::AMBIENT_AND_DIFFUSE, [0.9, 0.25, 0.2, 1.0]);
        c.material(gl::BACK, gl::AMBIENT_AND_DIFFUSE, [0.2, 0.4, 0.95, 1.0]);
        c.material(gl::FRONT_AND_BACK, gl::SPECULAR, [0.6, 0.6, 0.6, 1.0]);
        c.material(gl::FRONT_AND_BACK, gl::SHININESS, [30.0, 0.0, 0.0, 0.0]);
        c.shade_model(gl::SMOOTH);
        c.begin(gl::QUAD_STRIP);
        for k in 0..=32 {
            let a = std::f64::consts::TAU * f64::from(k) / 32.0;
            let (x, z) = (a.cos(), -a.sin());
            c.normal3(x, 0.0, z);
            c.vertex3(1.2 * x, 0.6, 1.2 * z);
            c.vertex3(1.2 * x, -0.6, 1.2 * z);
        }
        c.end();
    });
}

/// Pixel rectangles: glRasterPos and glBitmap (a 10 × 12 letter F, stepped along a row, the
/// raster colour taken at glRasterPos; rows byte-aligned), glDrawPixels of a 30 × 20 RGB gradient with rows padded
/// to the default 4-byte alignment, at zoom 1 and (2, 1.5), and a region read back with
/// glReadPixels (GL_RGBA) and drawn again elsewhere.
#[test]
fn pixel_rectangles_match_mesa() {
    run("pixels", 200, 200, |c| {
        c.clear(gl::COLOR_BUFFER_BIT);
        project_2d(c, 0.0, 200.0, 0.0, 200.0);
        let letter_f = vec![
            0xc0, 0x00, 0xc0, 0x00, 0xc0, 0x00, 0xc0, 0x00, 0xc0, 0x00, 0xff, 0x00, 0xff, 0x00,
            0xc0, 0x00, 0xc0, 0x00, 0xc0, 0x00, 0xff, 0xc0, 0xff, 0xc0,
        ];
        c.pixel_store(gl::UNPACK_ALIGNMENT, 1); // the letter's rows are 2 bytes
        c.color3(1.0, 1.0, 0.3);
        c.raster_pos4(10.0, 170.0, 0.0, 1.0);
        c.color3(0.0, 0.0, 1.0); // not the raster colour: that was taken above
        for _ in 0..6 {
            c.bitmap(10, 12, 0.0, 0.0, 14.0, 2.0, letter_f.clone());
        }
        c.color3(0.3, 1.0, 1.0);
        c.raster_pos4(120.0, 150.5, 0.0, 1.0);
        c.bitmap(10, 12, 4.0, 6.0, 0.0, 0.0, letter_f);
        c.pixel_store(gl::UNPACK_ALIGNMENT, 4);
        let (w, h) = (30usize, 20usize);
        let stride = (w * 3).div_ceil(4) * 4;
        let mut image = vec![0u8; stride * h];
        for j in 0..h {
            for i in 0..w {
                let p = &mut image[j * stride + i * 3..][..3];
                p.copy_from_slice(&[(i * 8) as u8, (j * 12) as u8, (255 - i * 8) as u8]);
            }
        }
        c.raster_pos4(10.0, 100.0, 0.0, 1.0);
        c.draw_pixels(
            w as i32,
            h as i32,
            gl::RGB,
            gl::UNSIGNED_BYTE,
            image.clone(),
        );
        c.pixel_zoom(2.0, 1.5);
        c.raster_pos4(60.0, 90.0, 0.0, 1.0);
        c.draw_pixels(w as i32, h as i32, gl::RGB, gl::UNSIGNED_BYTE, image);
        c.pixel_zoom(1.0, 1.0);
        let block = c
            .read_pixels(60, 90, 40, 30, gl::RGBA, gl::UNSIGNED_BYTE)
            .unwrap();
        c.raster_pos4(130.0, 20.0, 0.0, 1.0);
        c.draw_pixels(40, 30, gl::RGBA, gl::UNSIGNED_BYTE, block);
    });
}

/// The alpha test: the eight glAlphaFunc comparisons against 0.5, one per 50 × 50 viewport,
/// on a square whose alpha runs from 0 at the left to 1 at the right (and a flat alpha-0.5
/// strip along the bottom for the equality cases).
#[test]
fn alpha_test_matches_mesa() {
    run("alpha_test", 200, 100, |c| {
        c.clear(gl::COLOR_BUFFER_BIT);
        project_2d(c, 0.0, 10.0, 0.0, 10.0);
        c.shade_model(gl::SMOOTH);
        c.enable(gl::ALPHA_TEST);
        for (i, &func) in COMPARISONS.iter().enumerate() {
            c.viewport(50 * (i as i32 % 4), 50 * (i as i32 / 4), 50, 50);
            c.alpha_func(func, 0.5);
            c.begin(gl::QUADS);
            c.color4(1.0, 0.8, 0.2, 0.0);
            c.vertex2(0.6, 2.6);
            c.color4(0.2, 0.6, 1.0, 1.0);
            c.vertex2(9.4, 2.6);
            c.vertex2(9.4, 9.4);
            c.color4(1.0, 0.8, 0.2, 0.0);
            c.vertex2(0.6, 9.4);
            c.end();
            c.color4(1.0, 1.0, 1.0, 0.5);
            c.rect(0.6, 0.6, 9.4, 2.0);
        }
    });
}

/// glCopyPixels: a Gouraud triangle copied at zoom 1 and mirrored upside down by zoom (1, −1)
/// through additive blending. (A fractional zoom is left out: llvmpipe's glCopyPixels gives a
/// destination row whose centre lies on a zoomed boundary to the upper source row, its
/// glDrawPixels to the lower — grafika follows glDrawPixels for both.)
#[test]
fn copy_pixels_match_mesa() {
    run("copy_pixels", 200, 200, |c| {
        c.clear(gl::COLOR_BUFFER_BIT);
        project_2d(c, 0.0, 200.0, 0.0, 200.0);
        c.shade_model(gl::SMOOTH);
        c.begin(gl::TRIANGLES);
        c.color3(1.0, 0.2, 0.2);
        c.vertex2(5.0, 5.0);
        c.color3(0.2, 1.0, 0.2);
        c.vertex2(65.0, 8.0);
        c.color3(0.3, 0.4, 1.0);
        c.vertex2(30.0, 60.0);
        c.end();
        c.raster_pos4(120.0, 10.0, 0.0, 1.0);
        c.copy_pixels(0, 0, 70, 64, gl::COLOR);
        c.pixel_zoom(1.0, -1.0);
        c.enable(gl::BLEND);
        c.blend_func(gl::ONE, gl::ONE);
        c.raster_pos4(120.0, 190.0, 0.0, 1.0);
        c.copy_pixels(0, 0, 70, 64, gl::COLOR);
    });
}

/// A floor of 2 × 16 checkered quads from z = −1 to −17, a width-3 line and size-4 points.
fn fog_scene(c: &mut Context) {
    c.begin(gl::QUADS);
    for i in 0..16 {
        for j in 0..2 {
            let k = if (i + j) % 2 == 1 { 2 } else { 7 };
            let (x, z) = (-2.0 + 2.0 * f64::from(j), -1.0 - f64::from(i));
            c.color3(COLOURS[k][0], COLOURS[k][1], COLOURS[k][2]);
            c.vertex3(x, -1.0, z);
            c.vertex3(x + 2.0, -1.0, z);
            c.vertex3(x + 2.0, -1.0, z - 1.0);
            c.vertex3(x, -1.0, z - 1.0);
        }
    }
    c.end();
    c.line_width(3.0);
    c.color3(1.0, 1.0, 1.0);
    c.begin(gl::LINES);
    c.vertex3(-1.5, 0.2, -1.5);
    c.vertex3(-1.5, 0.2, -17.0);
    c.end();
    c.point_size(4.0);
    c.color3(1.0, 1.0, 0.2);
    c.begin(gl::POINTS);
    for i in 0..8 {
        c.vertex3(1.2, 0.0, -2.0 - 2.0 * f64::from(i));
    }
    c.end();
}

/// glFog: the same perspective floor, line and points under linear fog (start 2, end 14),
/// exp (density 0.15) and exp2, one viewport each, towards a grey fog colour.
#[test]
fn fog_matches_mesa() {
    run("fog", 240, 100, |c| {
        let grey = [0.6, 0.65, 0.7, 1.0];
        c.clear_color(grey[0], grey[1], grey[2], 1.0);
        c.clear(gl::COLOR_BUFFER_BIT);
        c.matrix_mode(gl::PROJECTION);
        c.load_identity();
        c.glu_perspective(50.0, 0.8, 0.5, 30.0);
        c.matrix_mode(gl::MODELVIEW);
        c.load_identity();
        c.enable(gl::FOG);
        c.fog(gl::FOG_COLOR, grey);
        let scalar = |v: f32| [v, 0.0, 0.0, 0.0];
        c.viewport(0, 0, 80, 100);
        c.fog(gl::FOG_MODE, scalar(gl::LINEAR as f32));
        c.fog(gl::FOG_START, scalar(2.0));
        c.fog(gl::FOG_END, scalar(14.0));
        fog_scene(c);
        c.viewport(80, 0, 80, 100);
        c.fog(gl::FOG_MODE, scalar(gl::EXP as f32));
        c.fog(gl::FOG_DENSITY, scalar(0.15));
        fog_scene(c);
        c.viewport(160, 0, 80, 100);
        c.fog(gl::FOG_MODE, scalar(gl::EXP2 as f32));
        fog_scene(c);
    });
}

/// glClipPlane: three planes given under different modelview matrices (rotated 30°, identity,
/// translated), a shaded fan cut by two of them, then lines and points by another pair.
#[test]
fn clip_planes_match_mesa() {
    run("clip_planes", 200, 200, |c| {
        c.clear(gl::COLOR_BUFFER_BIT);
        project_2d(c, -100.0, 100.0, -100.0, 100.0);
        c.matrix_mode(gl::MODELVIEW);
        c.load_identity();
        c.push_matrix();
        c.rotate(30.0, 0.0, 0.0, 1.0);
        c.clip_plane(gl::CLIP_PLANE0, [1.0, 0.0, 0.0, 0.0]);
        c.pop_matrix();
        c.clip_plane(gl::CLIP_PLANE0 + 1, [0.0, -1.0, 0.0, 30.0]);
        c.translate(10.0, 0.0, 0.0);
        c.clip_plane(gl::CLIP_PLANE0 + 2, [-1.0, -1.0, 0.0, 60.0]);
        c.load_identity();
        c.enable(gl::CLIP_PLANE0);
        c.enable(gl::CLIP_PLANE0 + 1);
        c.shade_model(gl::SMOOTH);
        c.begin(gl::TRIANGLE_FAN);
        c.color3(1.0, 1.0, 1.0);
        c.vertex2(0.0, 0.0);
        for k in 0..=24 {
            let a = std::f64::consts::TAU * f64::from(k) / 24.0;
            let col = COLOURS[k as usize % 6];
            c.color3(col[0], col[1], col[2]);
            c.vertex2(80.0 * a.cos(), 80.0 * a.sin());
        }
        c.end();
        c.disable(gl::CLIP_PLANE0 + 1);
        c.enable(gl::CLIP_PLANE0 + 2);
        c.line_width(2.0);
        c.color3(1.0, 1.0, 0.2);
        c.begin(gl::LINES);
        for k in 0..10 {
            let x = -95.0 + 19.0 * f64::from(k);
            c.vertex2(x, -95.0);
            c.vertex2(x, 95.0);
        }
        c.end();
        c.point_size(5.0);
        c.color3(0.2, 1.0, 1.0);
        c.begin(gl::POINTS);
        for k in 0..10 {
            c.vertex2(-90.0 + 20.0 * f64::from(k), 90.0 - 20.0 * f64::from(k));
        }
        c.end();
    });
}

/// An axis-aligned quad at depth z (glOrtho −1…1) in the current colour.
fn quad_at(c: &mut Context, x0: f64, y0: f64, x1: f64, y1: f64, z: f64) {
    c.begin(gl::QUADS);
    for (x, y) in [(x0, y0), (x1, y0), (x1, y1), (x0, y1)] {
        c.vertex3(x, y, z);
    }
    c.end();
}

/// The accumulation buffer: a triangle at eight sub-pixel jitters of the projection, each
/// frame added with weight 1/8 and returned (antialiasing); a square loaded, multiplied by ½,
/// ¼ added and returned inside a scissor box.
#[test]
fn accumulation_matches_mesa() {
    const JITTER: [(f64, f64); 8] = [
        (-0.334818, 0.435331),
        (0.286438, -0.393495),
        (0.459462, 0.141540),
        (-0.414498, -0.192829),
        (-0.183790, 0.082102),
        (-0.079263, -0.317383),
        (0.102254, 0.299133),
        (0.164216, -0.054399),
    ];
    run("accum", 200, 100, |c| {
        c.clear_accum(0.0, 0.0, 0.0, 0.0);
        c.clear(gl::ACCUM_BUFFER_BIT);
        c.clear_color(0.1, 0.1, 0.2, 0.0);
        for (jx, jy) in JITTER {
            c.clear(gl::COLOR_BUFFER_BIT);
            c.matrix_mode(gl::PROJECTION);
            c.load_identity();
            c.ortho(-jx, 200.0 - jx, -jy, 100.0 - jy, -1.0, 1.0);
            c.begin(gl::TRIANGLES);
            c.color3(1.0, 0.8, 0.2);
            c.vertex2(10.0, 10.0);
            c.color3(0.9, 0.3, 0.3);
            c.vertex2(90.0, 30.0);
            c.color3(0.3, 0.5, 1.0);
            c.vertex2(40.0, 92.0);
            c.end();
            c.accum(gl::ACCUM, 0.125);
        }
        c.accum(gl::RETURN, 1.0);
        project_2d(c, 0.0, 200.0, 0.0, 100.0);
        c.color3(0.2, 0.9, 0.4);
        c.rect(110.0, 10.0, 190.0, 90.0);
        c.enable(gl::SCISSOR_TEST);
        c.scissor(120, 20, 60, 60);
        c.accum(gl::LOAD, 1.0);
        c.accum(gl::MULT, 0.5);
        c.accum(gl::ADD, 0.25);
        c.accum(gl::RETURN, 1.0);
        c.disable(gl::SCISSOR_TEST);
    });
}

/// The stencil buffer: three discs counting their overlaps with GL_INCR, each count shown
/// through GL_EQUAL; GL_REPLACE on depth fail where a far square hides behind a near one; and
/// the write and value masks with GL_INVERT on bit 0 only.
#[test]
fn stencil_matches_mesa() {
    run("stencil", 200, 200, |c| {
        c.clear_stencil(0);
        c.clear(gl::COLOR_BUFFER_BIT | gl::STENCIL_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
        c.matrix_mode(gl::PROJECTION);
        c.load_identity();
        c.ortho(0.0, 200.0, 0.0, 200.0, -1.0, 1.0);
        c.enable(gl::STENCIL_TEST);
        c.stencil_func(gl::ALWAYS, 0, 0xFF);
        c.stencil_op(gl::KEEP, gl::KEEP, gl::INCR);
        c.color3(0.25, 0.25, 0.25);
        disc(c, 60.0, 130.0, 45.0, 32);
        disc(c, 110.0, 130.0, 45.0, 32);
        disc(c, 85.0, 90.0, 45.0, 32);
        c.stencil_op(gl::KEEP, gl::KEEP, gl::KEEP);
        for n in 1..=3 {
            c.stencil_func(gl::EQUAL, n, 0xFF);
            let col = COLOURS[n as usize - 1];
            c.color3(col[0], col[1], col[2]);
            c.rect(0.0, 40.0, 200.0, 200.0);
        }
        c.enable(gl::DEPTH_TEST);
        c.stencil_func(gl::ALWAYS, 7, 0xFF);
        c.stencil_op(gl::KEEP, gl::KEEP, gl::KEEP);
        c.color3(0.5, 0.5, 0.5);
        quad_at(c, 150.0, 5.0, 190.0, 35.0, 0.5);
        c.stencil_op(gl::KEEP, gl::REPLACE, gl::ZERO);
        c.color3(0.2, 0.2, 0.6);
        quad_at(c, 130.0, 15.0, 170.0, 38.0, -0.5);
        c.disable(gl::DEPTH_TEST);
        c.stencil_func(gl::EQUAL, 7, 0xFF);
        c.stencil_op(gl::KEEP, gl::KEEP, gl::KEEP);
        c.color3(1.0, 0.3, 1.0);
        c.rect(0.0, 0.0, 200.0, 40.0);
        c.stencil_mask(0x01);
        c.stencil_func(gl::ALWAYS, 0, 0xFF);
        c.stencil_op(gl::KEEP, gl::KEEP, gl::INVERT);
        c.color3(0.1, 0.1, 0.1);
        c.rect(10.0, 5.0, 60.0, 35.0);
        c.rect(40.0, 10.0, 110.0, 30.0);
        c.stencil_mask(0xFF);
        c.stencil_func(gl::EQUAL, 1, 0x01);
        c.stencil_op(gl::KEEP, gl::KEEP, gl::KEEP);
        c.color3(0.2, 1.0, 1.0);
        c.rect(0.0, 0.0, 120.0, 40.0);
    });
}

/// The unit box's six faces (each in a darkened colour of its own).
fn offset_box(c: &mut Context) {
    let v = [
        [-1.0, -1.0, 1.0],
        [1.0, -1.0, 1.0],
        [1.0, 1.0, 1.0],
        [-1.0, 1.0, 1.0],
        [-1.0, -1.0, -1.0],
        [1.0, -1.0, -1.0],
        [1.0, 1.0, -1.0],
        [-1.0, 1.0, -1.0],
    ];
    let faces = [
        [0, 1, 2, 3],
        [1, 5, 6, 2],
        [5, 4, 7, 6],
        [4, 0, 3, 7],
        [3, 2, 6, 7],
        [4, 5, 1, 0],
    ];
    c.begin(gl::QUADS);
    for (i, f) in faces.iter().enumerate() {
        let col = COLOURS[i];
        c.color3(col[0] * 0.7, col[1] * 0.7, col[2] * 0.7);
        for &k in f {
            c.vertex3(v[k][0], v[k][1], v[k][2]);
        }
    }
    c.end();
}

/// glPolygonOffset: a box's faces pushed back (factor 1, units 1) under its white edges; a
/// decal in the plane of its front face pulled forward (−1, −2); the outline of a decal on its
/// top face with GL_POLYGON_OFFSET_LINE.
#[test]
fn polygon_offset_matches_mesa() {
    run("polygon_offset", 200, 100, |c| {
        c.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
        c.enable(gl::DEPTH_TEST);
        c.matrix_mode(gl::PROJECTION);
        c.load_identity();
        c.glu_perspective(40.0, 1.0, 1.0, 20.0);
        c.matrix_mode(gl::MODELVIEW);
        c.load_identity();
        c.glu_look_at(3.0, 4.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
        c.viewport(0, 0, 100, 100);
        c.enable(gl::POLYGON_OFFSET_FILL);
        c.polygon_offset(1.0, 1.0);
        offset_box(c);
        c.disable(gl::POLYGON_OFFSET_FILL);
        c.polygon_mode(gl::FRONT_AND_BACK, gl::LINE);
        c.color3(1.0, 1.0, 1.0);
        c.begin(gl::QUADS);
        for p in [
            [-1.0, -1.0, 1.0],
            [1.0, -1.0, 1.0],
            [1.0, 1.0, 1.0],
            [-1.0, 1.0, 1.0],
            [1.0, -1.0, 1.0],
            [1.0, -1.0, -1.0],
            [1.0, 1.0, -1.0],
            [1.0, 1.0, 1.0],
            [-1.0, 1.0, 1.0],
            [1.0, 1.0, 1.0],
            [1.0, 1.0, -1.0],
            [-1.0, 1.0, -1.0],
        ] {
            c.vertex3(p[0], p[1], p[2]);
        }
        c.end();
        c.polygon_mode(gl::FRONT_AND_BACK, gl::FILL);
        c.viewport(100, 0, 100, 100);
        offset_box(c);
        c.enable(gl::POLYGON_OFFSET_FILL);
        c.polygon_offset(-1.0, -2.0);
        c.color3(1.0, 1.0, 0.2);
        c.begin(gl::QUADS);
        for (x, y) in [(-0.6, -0.6), (0.6, -0.6), (0.6, 0.6), (-0.6, 0.6)] {
            c.vertex3(x, y, 1.0);
        }
        c.end();
        c.disable(gl::POLYGON_OFFSET_FILL);
        c.enable(gl::POLYGON_OFFSET_LINE);
        c.polygon_mode(gl::FRONT_AND_BACK, gl::LINE);
        c.color3(1.0, 1.0, 1.0);
        c.begin(gl::QUADS);
        for (x, z) in [(-0.6, 0.6), (0.6, 0.6), (0.6, -0.6), (-0.6, -0.6)] {
            c.vertex3(x, 1.0, z);
        }
        c.end();
    });
}

/// glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluPerspective(40, 1, 1, 10).
fn perspective_40(c: &mut Context) {
    c.matrix_mode(gl::PROJECTION);
    c.load_identity();
    c.glu_perspective(40.0, 1.0, 1.0, 10.0);
}

/// glLightf-style: a one-valued parameter.
fn one(v: f32) -> [f32; 4] {
    [v, 0.0, 0.0, 0.0]
}

/// The objects of tests/c/glut_programs.c's grid, one per 80 × 80 viewport.
fn glut_grid(c: &mut Context, wire: bool) {
    for k in 0..9 {
        c.viewport(80 * (k % 3), 80 * (2 - k / 3), 80, 80);
        c.matrix_mode(gl::MODELVIEW);
        c.load_identity();
        c.translate(0.0, 0.0, -5.0);
        c.rotate(25.0, 1.0, 0.0, 0.0);
        c.rotate(-35.0, 0.0, 1.0, 0.0);
        match (k, wire) {
            (0, false) => c.glut_solid_cube(1.5),
            (0, true) => c.glut_wire_cube(1.5),
            (1, false) => c.glut_solid_sphere(1.1, 16, 12),
            (1, true) => c.glut_wire_sphere(1.1, 16, 12),
            (2, _) => {
                c.rotate(-90.0, 1.0, 0.0, 0.0);
                c.translate(0.0, 0.0, -0.7);
                if wire {
                    c.glut_wire_cone(0.9, 1.6, 12, 4)
                } else {
                    c.glut_solid_cone(0.9, 1.6, 12, 4)
                }
            }
            (3, false) => c.glut_solid_torus(0.3, 0.8, 10, 18),
            (3, true) => c.glut_wire_torus(0.3, 0.8, 10, 18),
            (4, false) => c.glut_solid_tetrahedron(),
            (4, true) => c.glut_wire_tetrahedron(),
            (5, false) => c.glut_solid_octahedron(),
            (5, true) => c.glut_wire_octahedron(),
            (6, _) => {
                c.scale(0.6, 0.6, 0.6);
                if wire {
                    c.glut_wire_dodecahedron()
                } else {
                    c.glut_solid_dodecahedron()
                }
            }
            (7, false) => c.glut_solid_icosahedron(),
            (7, true) => c.glut_wire_icosahedron(),
            (_, _) => {
                c.translate(0.0, 0.0, -0.7);
                if wire {
                    c.glut_wire_cylinder(0.7, 1.4, 14, 3)
                } else {
                    c.glut_solid_cylinder(0.7, 1.4, 14, 3)
                }
            }
        }
    }
}

/// freeglut's solid objects (cube, sphere, cone, torus, the four Platonic solids, cylinder),
/// lit by one directional light with specular, back faces culled; the dodecahedron scaled
/// without GL_NORMALIZE, as freeglut's normals then are (too bright, in both pictures).
#[test]
fn glut_solids_match_freeglut() {
    run("glut_solids", 240, 240, |c| {
        c.clear_color(0.1, 0.1, 0.15, 1.0);
        c.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
        c.enable(gl::DEPTH_TEST);
        c.enable(gl::CULL_FACE);
        perspective_40(c);
        c.matrix_mode(gl::MODELVIEW);
        c.load_identity();
        let white = [1.0; 4];
        c.enable(gl::LIGHTING);
        c.enable(gl::LIGHT0);
        c.light(gl::LIGHT0, gl::POSITION, [-2.0, 3.0, 4.0, 0.0]);
        c.light(gl::LIGHT0, gl::SPECULAR, white);
        c.material(gl::FRONT, gl::DIFFUSE, [0.8, 0.55, 0.3, 1.0]);
        c.material(gl::FRONT, gl::AMBIENT, [0.25, 0.2, 0.15, 1.0]);
        c.material(gl::FRONT, gl::SPECULAR, white);
        c.material(gl::FRONT, gl::SHININESS, one(40.0));
        glut_grid(c, false);
    });
}

/// freeglut's wire objects, unlit.
#[test]
fn glut_wires_match_freeglut() {
    run("glut_wires", 240, 240, |c| {
        c.clear(gl::COLOR_BUFFER_BIT);
        perspective_40(c);
        c.color3(0.9, 0.9, 0.5);
        glut_grid(c, true);
    });
}

/// Lighting variants on freeglut objects: a spotlight (cutoff 12°, exponent 8); a positional
/// light near the surface with constant, linear and quadratic attenuation; two coloured
/// directional lights with a local viewer on a torus; glColorMaterial(GL_DIFFUSE) with
/// GL_NORMALIZE on a scaled dodecahedron.
#[test]
fn lighting_variants_match_mesa() {
    run("lighting", 160, 160, |c| {
        let (white, grey, none) = ([1.0; 4], [0.6, 0.6, 0.6, 1.0], [0.0, 0.0, 0.0, 1.0]);
        c.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
        c.enable(gl::DEPTH_TEST);
        perspective_40(c);
        c.matrix_mode(gl::MODELVIEW);
        c.load_identity();
        c.enable(gl::LIGHTING);
        c.light_model(gl::LIGHT_MODEL_AMBIENT, none);
        c.material(gl::FRONT, gl::AMBIENT_AND_DIFFUSE, grey);
        c.material(gl::FRONT, gl::SPECULAR, white);
        c.material(gl::FRONT, gl::SHININESS, one(20.0));
        let l0 = gl::LIGHT0;
        c.viewport(0, 80, 80, 80);
        c.enable(l0);
        c.light(l0, gl::POSITION, [0.0, 0.0, 0.0, 1.0]);
        c.light(l0, gl::SPOT_DIRECTION, [0.1, -0.15, -1.0, 0.0]);
        c.light(l0, gl::SPOT_CUTOFF, one(12.0));
        c.light(l0, gl::SPOT_EXPONENT, one(8.0));
        c.load_identity();
        c.translate(0.0, 0.0, -5.0);
        c.glut_solid_sphere(1.2, 32, 24);
        c.light(l0, gl::SPOT_CUTOFF, one(180.0));
        c.light(l0, gl::SPOT_EXPONENT, one(0.0));
        c.viewport(80, 80, 80, 80);
        c.load_identity();
        c.light(l0, gl::POSITION, [0.9, 0.9, -3.2, 1.0]);
        c.light(l0, gl::CONSTANT_ATTENUATION, one(0.2));
        c.light(l0, gl::LINEAR_ATTENUATION, one(0.5));
        c.light(l0, gl::QUADRATIC_ATTENUATION, one(0.8));
        c.translate(0.0, 0.0, -5.0);
        c.glut_solid_sphere(1.2, 32, 24);
        c.light(l0, gl::CONSTANT_ATTENUATION, one(1.0));
        c.light(l0, gl::LINEAR_ATTENUATION, one(0.0));
        c.light(l0, gl::QUADRATIC_ATTENUATION, one(0.0));
        c.viewport(0, 0, 80, 80);
        let (red, blue) = ([1.0, 0.2, 0.2, 1.0], [0.2, 0.4, 1.0, 1.0]);
        let l1 = gl::LIGHT0 + 1;
        c.load_identity();
        c.light(l0, gl::POSITION, [-1.0, 1.0, 1.0, 0.0]);
        c.light(l0, gl::DIFFUSE, red);
        c.light(l0, gl::SPECULAR, red);
        c.enable(l1);
        c.light(l1, gl::POSITION, [1.0, -0.5, 1.0, 0.0]);
        c.light(l1, gl::DIFFUSE, blue);
        c.light(l1, gl::SPECULAR, blue);
        c.light_model(gl::LIGHT_MODEL_LOCAL_VIEWER, one(1.0));
        c.translate(0.0, 0.0, -5.0);
        c.glut_solid_torus(0.4, 0.8, 16, 24);
        c.disable(l1);
        c.light(l0, gl::DIFFUSE, white);
        c.light(l0, gl::SPECULAR, white);
        c.light_model(gl::LIGHT_MODEL_LOCAL_VIEWER, one(0.0));
        c.viewport(80, 0, 80, 80);
        c.load_identity();
        c.light(l0, gl::POSITION, [-1.0, 2.0, 2.0, 0.0]);
        c.enable(gl::COLOR_MATERIAL);
        c.color_material(gl::FRONT, gl::DIFFUSE);
        c.color3(0.2, 0.8, 0.3);
        c.translate(0.0, 0.0, -5.0);
        c.rotate(30.0, 1.0, 1.0, 0.0);
        c.scale(0.7, 0.7, 0.7);
        c.enable(gl::NORMALIZE);
        c.glut_solid_dodecahedron();
    });
}

/// freeglut's teapot, solid and lit (the grid scene's light and material), then as a wire.
#[test]
fn glut_teapot_matches_freeglut() {
    run("glut_teapot", 240, 120, |c| {
        c.clear_color(0.1, 0.1, 0.15, 1.0);
        c.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
        c.enable(gl::DEPTH_TEST);
        perspective_40(c);
        c.matrix_mode(gl::MODELVIEW);
        c.load_identity();
        let white = [1.0; 4];
        c.enable(gl::LIGHTING);
        c.enable(gl::LIGHT0);
        c.light(gl::LIGHT0, gl::POSITION, [-2.0, 3.0, 4.0, 0.0]);
        c.light(gl::LIGHT0, gl::SPECULAR, white);
        c.material(gl::FRONT, gl::DIFFUSE, [0.8, 0.55, 0.3, 1.0]);
        c.material(gl::FRONT, gl::AMBIENT, [0.25, 0.2, 0.15, 1.0]);
        c.material(gl::FRONT, gl::SPECULAR, white);
        c.material(gl::FRONT, gl::SHININESS, one(40.0));
        c.viewport(0, 0, 120, 120);
        c.translate(0.0, 0.0, -4.0);
        c.rotate(20.0, 1.0, 0.0, 0.0);
        c.rotate(-30.0, 0.0, 1.0, 0.0);
        c.glut_solid_teapot(0.8);
        c.disable(gl::LIGHTING);
        c.viewport(120, 0, 120, 120);
        c.color3(0.9, 0.9, 0.5);
        c.glut_wire_teapot(0.8);
    });
}

/// GLU quadrics, one per 80 × 80 viewport: spheres filled smooth, as lines and as points; a
/// cone with flat normals and a cylinder's silhouette; a disk with a hole; partial disks filled
/// and as lines (a negative sweep); a sphere seen from inside with back faces culled.
#[test]
fn quadrics_match_mesa() {
    use grafika::gl::quadric::{consts::*, Quadric};
    run("quadrics", 240, 240, |c| {
        let white = [1.0; 4];
        let mut q = Quadric::new();
        c.clear_color(0.1, 0.1, 0.1, 1.0);
        c.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
        c.enable(gl::DEPTH_TEST);
        perspective_40(c);
        c.matrix_mode(gl::MODELVIEW);
        c.load_identity();
        c.light(gl::LIGHT0, gl::POSITION, [-2.0, 3.0, 4.0, 0.0]);
        c.light(gl::LIGHT0, gl::SPECULAR, white);
        c.enable(gl::LIGHT0);
        c.material(gl::FRONT_AND_BACK, gl::DIFFUSE, [0.3, 0.6, 0.9, 1.0]);
        c.material(gl::FRONT_AND_BACK, gl::SPECULAR, white);
        c.material(gl::FRONT_AND_BACK, gl::SHININESS, one(30.0));
        c.color3(1.0, 1.0, 0.4);
        for k in 0..9 {
            let lit = [0, 3, 5, 6, 8].contains(&k);
            c.viewport(80 * (k % 3), 80 * (2 - k / 3), 80, 80);
            c.load_identity();
            c.translate(0.0, 0.0, -5.0);
            c.rotate(-60.0, 1.0, 0.0, 0.0);
            c.rotate(20.0, 0.0, 0.0, 1.0);
            if lit {
                c.enable(gl::LIGHTING);
            } else {
                c.disable(gl::LIGHTING);
            }
            q.set_draw_style(GLU_FILL);
            q.set_normals(GLU_SMOOTH);
            q.set_orientation(GLU_OUTSIDE);
            match k {
                0 => c.glu_sphere(&mut q, 1.2, 20, 14),
                1 => {
                    q.set_draw_style(GLU_LINE);
                    c.glu_sphere(&mut q, 1.2, 12, 8);
                }
                2 => {
                    c.point_size(2.0);
                    q.set_draw_style(GLU_POINT);
                    c.glu_sphere(&mut q, 1.2, 12, 8);
                }
                3 => {
                    q.set_normals(GLU_FLAT);
                    c.translate(0.0, 0.0, -0.8);
                    c.glu_cylinder(&mut q, 1.0, 0.0, 1.8, 12, 3);
                }
                4 => {
                    q.set_draw_style(GLU_SILHOUETTE);
                    c.translate(0.0, 0.0, -0.8);
                    c.glu_cylinder(&mut q, 0.9, 0.6, 1.6, 16, 4);
                }
                5 => c.glu_disk(&mut q, 0.5, 1.3, 24, 3),
                6 => c.glu_partial_disk(&mut q, 0.0, 1.3, 16, 2, 30.0, 250.0),
                7 => {
                    q.set_draw_style(GLU_LINE);
                    c.glu_partial_disk(&mut q, 0.4, 1.3, 10, 3, -45.0, -120.0);
                }
                _ => {
                    q.set_orientation(GLU_INSIDE);
                    c.enable(gl::CULL_FACE);
                    c.glu_sphere(&mut q, 1.2, 16, 10);
                    c.disable(gl::CULL_FACE);
                }
            }
        }
        assert_eq!(q.take_error(), None);
    });
}

/// The text programs' page: a dark 320 × 200 window in window coordinates.
fn text_page(c: &mut Context) {
    c.clear_color(0.1, 0.1, 0.15, 1.0);
    c.clear(gl::COLOR_BUFFER_BIT);
    project_2d(c, 0.0, 320.0, 0.0, 200.0);
    c.matrix_mode(gl::MODELVIEW);
    c.load_identity();
}

/// tests/c/glut_programs.c's bitmap_text: the seven GLUT bitmap fonts by glutBitmapString, a
/// two-line string, and glutBitmapCharacter runs; freeglut's pixels exactly.
#[test]
fn glut_bitmap_text_matches_freeglut() {
    use grafika::text::GlutBitmapFont;
    run("bitmap_text", 320, 200, |c| {
        text_page(c);
        for (k, font) in GlutBitmapFont::ALL.into_iter().enumerate() {
            let k = k as f32;
            c.color3(1.0, 1.0 - 0.1 * k, 0.6 + 0.05 * k);
            c.raster_pos2i(4, 186 - 22 * k as i32);
            c.glut_bitmap_string(font, b"Grafika: AVWijg 0123 {[(&)]}");
        }
        c.color3(0.4, 1.0, 0.4);
        c.raster_pos2f(180.5, 40.25);
        c.glut_bitmap_string(GlutBitmapFont::Helvetica12, b"two\nlines");
        c.raster_pos2i(230, 10);
        for ch in b'a'..=b'h' {
            let t = f32::from(ch - b'a') / 7.0;
            c.color3(t, 0.5, 1.0 - t);
            c.raster_pos2i(230 + 10 * i32::from(ch - b'a'), 10);
            c.glut_bitmap_character(GlutBitmapFont::Fixed9By15, i32::from(ch));
        }
    });
}

/// tests/c/glut_programs.c's stroke_text: GLUT's stroke fonts scaled, rotated, over two lines
/// and as a glutStrokeCharacter run, at line widths 1 and 2.
#[test]
fn glut_stroke_text_matches_freeglut() {
    use grafika::text::GlutStrokeFont;
    run("stroke_text", 320, 200, |c| {
        text_page(c);
        c.color3(1.0, 0.9, 0.6);
        c.push_matrix();
        c.translate(8.0, 168.0, 0.0);
        c.scale(f64::from(0.16f32), f64::from(0.16f32), 1.0);
        c.glut_stroke_string(GlutStrokeFont::Roman, b"Grafika AVW {&}");
        c.pop_matrix();
        c.color3(0.6, 0.9, 1.0);
        c.line_width(2.0);
        c.push_matrix();
        c.translate(20.0, 70.0, 0.0);
        c.rotate(15.0, 0.0, 0.0, 1.0);
        c.scale(f64::from(0.12f32), f64::from(0.12f32), 1.0);
        c.glut_stroke_string(GlutStrokeFont::MonoRoman, b"mono 0123\nsecond line");
        c.pop_matrix();
        c.line_width(1.0);
        c.push_matrix();
        c.translate(200.0, 12.0, 0.0);
        c.scale(f64::from(0.2f32), f64::from(0.3f32), 1.0);
        for ch in b'a'..=b'e' {
            c.color3(f32::from(ch - b'a') / 4.0, 1.0, 0.5);
            c.glut_stroke_character(GlutStrokeFont::Roman, i32::from(ch));
        }
        c.pop_matrix();
    });
}

/// Edge flags (tests/c/gl_programs.c "edge_flags"): in GL_LINE mode a square of two triangles
/// without its diagonal and a pentagon with two hidden edges; in GL_POINT mode only the
/// vertices that start a boundary edge.
#[test]
fn edge_flags_match_mesa() {
    run("edge_flags", 200, 100, |c| {
        c.clear(gl::COLOR_BUFFER_BIT);
        project_2d(c, 0.0, 10.0, 0.0, 10.0);
        c.point_size(3.0);
        c.polygon_mode(gl::FRONT_AND_BACK, gl::LINE);
        c.viewport(0, 0, 100, 100);
        c.color3(1.0, 0.8, 0.2);
        c.begin(gl::TRIANGLES);
        c.edge_flag(true);
        c.vertex2(1.2, 1.3);
        c.vertex2(8.7, 1.1);
        c.edge_flag(false);
        c.vertex2(8.9, 8.8);
        c.vertex2(1.2, 1.3);
        c.edge_flag(true);
        c.vertex2(8.9, 8.8);
        c.vertex2(1.1, 8.6);
        c.end();
        c.viewport(100, 0, 100, 100);
        c.color3(0.3, 0.7, 1.0);
        c.begin(gl::POLYGON);
        for (flag, x, y) in [
            (true, 5.0, 0.8),
            (false, 9.1, 4.0),
            (true, 7.6, 9.0),
            (true, 2.4, 9.1),
            (false, 0.9, 4.2),
        ] {
            c.edge_flag(flag);
            c.vertex2(x, y);
        }
        c.end();
        c.polygon_mode(gl::FRONT_AND_BACK, gl::POINT);
        c.color3(1.0, 0.3, 1.0);
        c.begin(gl::QUADS);
        for (flag, x, y) in [
            (true, 3.5, 3.4),
            (false, 6.5, 3.6),
            (true, 6.4, 6.5),
            (false, 3.6, 6.4),
        ] {
            c.edge_flag(flag);
            c.vertex2(x, y);
        }
        c.end();
        c.edge_flag(true);
    });
}

/// A lit unit square in cell `cell` of a 4 × 2 grid of 50 × 50 viewports (top row first).
fn lit_square(c: &mut Context, cell: i32) {
    c.viewport(50 * (cell % 4), 50 * (1 - cell / 4), 50, 50);
    c.normal3(0.0, 0.0, 1.0);
    c.rect(-0.8, -0.8, 0.8, 0.8);
}

/// glColorMaterial as Mesa applies it (tests/c/gl_programs.c "color_material"): a diffuse set
/// before enabling survives the enable; glColor while enabled sets the tracked colour; the
/// material keeps it when disabled; enabling and changing the mode copy the current colour;
/// glMaterial of a tracked colour is ignored; per-vertex colours; two-sided from the back.
#[test]
fn color_material_matches_mesa() {
    run("color_material", 200, 100, |c| {
        let half = [0.5, 0.5, 0.5, 1.0];
        let grey = [0.25, 0.25, 0.25, 1.0];
        c.clear(gl::COLOR_BUFFER_BIT);
        c.matrix_mode(gl::PROJECTION);
        c.load_identity();
        c.enable(gl::LIGHTING);
        c.enable(gl::LIGHT0);
        c.material(gl::FRONT, gl::DIFFUSE, half);
        c.color_material(gl::FRONT, gl::DIFFUSE);
        c.enable(gl::COLOR_MATERIAL);
        lit_square(c, 0);
        c.color3(0.3, 0.6, 0.9);
        lit_square(c, 1);
        c.disable(gl::COLOR_MATERIAL);
        c.color3(1.0, 1.0, 1.0);
        c.material(gl::FRONT, gl::AMBIENT, grey);
        lit_square(c, 2);
        c.enable(gl::COLOR_MATERIAL);
        c.color_material(gl::FRONT, gl::EMISSION);
        c.color3(0.3, 0.1, 0.1);
        lit_square(c, 3);
        c.material(gl::FRONT, gl::EMISSION, grey);
        lit_square(c, 4);
        c.viewport(50, 0, 50, 50);
        c.begin(gl::QUADS);
        let quad = [
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
            [1.0, 1.0, 0.0],
        ];
        for (k, q) in quad.iter().enumerate() {
            c.color3(q[0], q[1], q[2]);
            let x = if k == 0 || k == 3 { -0.8 } else { 0.8 };
            c.vertex2(x, if k < 2 { -0.8 } else { 0.8 });
        }
        c.end();
        c.disable(gl::COLOR_MATERIAL);
        c.color3(0.0, 0.0, 0.0);
        lit_square(c, 6);
        c.color_material(gl::FRONT_AND_BACK, gl::AMBIENT_AND_DIFFUSE);
        c.light_model(gl::LIGHT_MODEL_TWO_SIDE, [1.0; 4]);
        c.enable(gl::COLOR_MATERIAL);
        c.color3(0.9, 0.5, 0.2);
        c.viewport(150, 0, 50, 50);
        c.normal3(0.0, 0.0, -1.0);
        c.rect(0.8, -0.8, -0.8, 0.8);
    });
}

/// glColorMask (also on a scissored glClear), glLogicOp (XOR, AND_REVERSE, INVERT),
/// glBlendEquation (SUBTRACT, REVERSE_SUBTRACT, MIN, MAX), glBlendColor with the CONSTANT
/// factors, and the projection as a transposed matrix (tests/c/gl_programs.c "fragment_ops").
#[test]
fn fragment_operations_match_mesa() {
    run("fragment_ops", 250, 100, |c| {
        let ortho_rows = [
            0.2, 0.0, 0.0, -1.0, 0.0, 0.2, 0.0, -1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
        ];
        let shift_rows = [
            1.0, 0.0, 0.0, 0.5, 0.0, 1.0, 0.0, 0.5, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
        ];
        c.clear_color(0.1, 0.1, 0.1, 1.0);
        c.clear(gl::COLOR_BUFFER_BIT);
        c.matrix_mode(gl::PROJECTION);
        c.load_transpose_matrix(ortho_rows);
        c.matrix_mode(gl::MODELVIEW);
        c.load_identity();
        c.mult_transpose_matrix(shift_rows);
        c.enable(gl::SCISSOR_TEST);
        for i in 0..10 {
            let (x, y) = (50 * (i % 5), 50 * (1 - i / 5));
            c.viewport(x, y, 50, 50);
            c.scissor(x, y, 50, 50);
            c.begin(gl::POLYGON);
            c.color4(1.0, 0.2, 0.2, 0.3);
            c.vertex2(0.0, 0.0);
            c.color4(0.2, 1.0, 0.2, 0.9);
            c.vertex2(9.0, 0.0);
            c.color4(0.3, 0.4, 1.0, 0.6);
            c.vertex2(9.0, 9.0);
            c.color4(1.0, 1.0, 0.2, 0.1);
            c.vertex2(0.0, 9.0);
            c.end();
            let blend = |c: &mut Context, s, d, e| {
                c.enable(gl::BLEND);
                c.blend_func(s, d);
                c.blend_equation(e);
            };
            match i {
                0 => c.color_mask(false, true, true, true),
                1..=3 => {
                    c.enable(gl::COLOR_LOGIC_OP);
                    c.logic_op([gl::XOR, gl::AND_REVERSE, gl::INVERT][i as usize - 1]);
                }
                4 => blend(c, gl::ONE, gl::ONE, gl::FUNC_SUBTRACT),
                5 => blend(c, gl::SRC_ALPHA, gl::ONE, gl::FUNC_REVERSE_SUBTRACT),
                6 => blend(c, gl::ONE, gl::ZERO, gl::MIN),
                7 => blend(c, gl::ONE, gl::ZERO, gl::MAX),
                8 => {
                    c.blend_color(0.2, 0.5, 0.8, 0.25);
                    blend(
                        c,
                        gl::CONSTANT_COLOR,
                        gl::ONE_MINUS_CONSTANT_COLOR,
                        gl::FUNC_ADD,
                    );
                }
                _ => {
                    c.blend_color(0.2, 0.5, 0.8, 0.25);
                    blend(
                        c,
                        gl::CONSTANT_ALPHA,
                        gl::ONE_MINUS_CONSTANT_ALPHA,
                        gl::FUNC_ADD,
                    );
                }
            }
            c.color4(0.8, 0.4, 0.2, 0.6);
            c.rect(2.0, 2.0, 7.0, 5.0);
            if i == 0 {
                c.clear_color(1.0, 1.0, 1.0, 1.0);
                c.scissor(x + 5, y + 35, 40, 10);
                c.clear(gl::COLOR_BUFFER_BIT);
            }
            c.color_mask(true, true, true, true);
            c.disable(gl::COLOR_LOGIC_OP);
            c.disable(gl::BLEND);
            c.blend_equation(gl::FUNC_ADD);
            c.blend_func(gl::ONE, gl::ZERO);
        }
        c.disable(gl::SCISSOR_TEST);
    });
}

/// A smooth quad red, green, blue, yellow split as Mesa's llvmpipe splits it: along v0–v2 in
/// immediate mode (left), along v1–v3 from a display list (right) (tests/c/gl_programs.c
/// "quad_lists").
#[test]
fn quads_split_as_mesa_splits_them() {
    run("quad_lists", 100, 50, |c| {
        let colour = [
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
            [1.0, 1.0, 0.0],
        ];
        let corner = [(0.5, 0.5), (9.5, 0.5), (9.5, 9.5), (0.5, 9.5)];
        let quad = |c: &mut Context| {
            c.begin(gl::QUADS);
            for (k, &(x, y)) in corner.iter().enumerate() {
                c.color3(colour[k][0], colour[k][1], colour[k][2]);
                c.vertex2(x, y);
            }
            c.end();
        };
        let list = c.gen_lists(1);
        c.clear(gl::COLOR_BUFFER_BIT);
        project_2d(c, 0.0, 10.0, 0.0, 10.0);
        c.new_list(list, gl::COMPILE);
        quad(c);
        c.end_list();
        c.viewport(0, 0, 50, 50);
        quad(c);
        c.viewport(50, 0, 50, 50);
        c.call_list(list);
        c.delete_lists(list, 1);
    });
}

/// glPushAttrib/glPopAttrib of single groups, nested, of everything and inside a display list
/// (tests/c/gl_programs.c "attrib_stack").
#[test]
fn attribute_stack_matches_mesa() {
    run("attrib_stack", 200, 100, |c| {
        let cell = |c: &mut Context, i: i32| c.viewport(50 * i, 0, 50, 100);
        let list = c.gen_lists(1);
        c.clear(gl::COLOR_BUFFER_BIT);
        project_2d(c, 0.0, 10.0, 0.0, 20.0);
        c.matrix_mode(gl::MODELVIEW);
        c.load_identity();
        c.line_width(3.0);
        c.color3(1.0, 0.5, 0.1);
        cell(c, 0);
        c.push_attrib(gl::LINE_BIT | gl::CURRENT_BIT);
        c.line_width(1.0);
        c.color3(0.2, 0.4, 1.0);
        let line = |c: &mut Context, y: f64| {
            c.begin(gl::LINES);
            c.vertex2(1.0, y);
            c.vertex2(9.0, y + 2.0);
            c.end();
        };
        line(c, 16.0);
        c.pop_attrib();
        line(c, 12.0);
        cell(c, 1);
        c.push_attrib(gl::ENABLE_BIT);
        c.enable(gl::LIGHTING);
        c.enable(gl::LIGHT0);
        c.normal3(0.0, 0.0, 1.0);
        c.rect(1.0, 11.0, 9.0, 19.0);
        c.pop_attrib();
        c.rect(1.0, 1.0, 9.0, 9.0);
        cell(c, 2);
        c.push_attrib(gl::POLYGON_BIT);
        c.polygon_mode(gl::FRONT_AND_BACK, gl::LINE);
        c.push_attrib(gl::COLOR_BUFFER_BIT);
        c.enable(gl::BLEND);
        c.blend_func(gl::ONE, gl::ONE);
        c.color3(0.3, 0.3, 0.9);
        c.rect(1.0, 11.0, 9.0, 19.0);
        c.pop_attrib();
        c.rect(2.0, 12.0, 8.0, 18.0);
        c.pop_attrib();
        c.rect(2.0, 2.0, 8.0, 8.0);
        cell(c, 3);
        c.new_list(list, gl::COMPILE);
        c.push_attrib(gl::ALL_ATTRIB_BITS);
        c.viewport(150, 50, 25, 25);
        c.matrix_mode(gl::PROJECTION);
        c.load_identity();
        c.glu_ortho_2d(0.0, 10.0, 0.0, 10.0);
        c.enable(gl::FOG);
        c.fog(gl::FOG_MODE, [gl::LINEAR as f32; 4]);
        c.fog(gl::FOG_END, [2.0; 4]);
        c.shade_model(gl::FLAT);
        let triangle = |c: &mut Context, a: [f32; 3], b: [f32; 3], top: f64| {
            c.begin(gl::TRIANGLES);
            c.color3(a[0], a[1], a[2]);
            c.vertex2(1.0, 1.0);
            c.vertex2(9.0, 1.0);
            c.color3(b[0], b[1], b[2]);
            c.vertex2(5.0, top);
            c.end();
        };
        triangle(c, [0.9, 0.9, 0.2], [0.2, 0.9, 0.9], 9.0);
        c.pop_attrib();
        c.end_list();
        c.call_list(list);
        c.translate(0.0, -0.5, 0.0);
        triangle(c, [0.9, 0.2, 0.2], [0.2, 0.9, 0.2], 4.0);
        c.delete_lists(list, 1);
    });
}

/// Bytes in the machine's order, as a C struct array lays them out.
fn bytes_of(parts: &[&[u8]]) -> std::sync::Arc<[u8]> {
    parts.concat().into()
}

fn f32s(v: &[f32]) -> Vec<u8> {
    v.iter().flat_map(|x| x.to_ne_bytes()).collect()
}

/// Client arrays in every OpenGL 1.1 form: interleaved formats, a shared stride over short
/// vertices, byte normals and edge flags, glDrawRangeElements, glPushClientAttrib
/// (tests/c/gl_programs.c "client_arrays").
#[test]
fn client_arrays_match_mesa() {
    use grafika::gl::arrays::{Array, ArraySource};
    run("client_arrays", 100, 100, |c| {
        let c4ub_v3f: Vec<u8> = [
            ([255, 40, 40, 255], [0.5, 0.5, 0.0]),
            ([40, 255, 40, 255], [4.5, 0.8, 0.0]),
            ([40, 40, 255, 255], [4.2, 4.6, 0.0]),
            ([255, 255, 40, 255], [0.7, 4.4, 0.0]),
        ]
        .iter()
        .flat_map(|(rgba, v)| [rgba.to_vec(), f32s(v)].concat())
        .collect();
        let n3f_v3f: [f32; 24] = [
            0.0, 0.0, 1.0, 5.5, 0.5, 0.0, 0.6, 0.0, 0.8, 9.5, 0.5, 0.0, 0.0, 0.6, 0.8, 9.5, 4.5,
            0.0, -0.6, 0.0, 0.8, 5.5, 4.5, 0.0,
        ];
        let t2f_c3f_v3f: [f32; 24] = [
            0.0, 0.0, 1.0, 0.5, 0.0, 0.5, 5.5, 0.0, 1.0, 0.0, 0.0, 1.0, 0.5, 4.5, 5.5, 0.0, 1.0,
            1.0, 0.5, 0.0, 1.0, 2.5, 9.5, 0.0,
        ];
        // struct { short xy[2]; signed char n[3]; unsigned char edge; }: 8 bytes.
        let stridden: Vec<u8> = [
            ([6i16, 6], [0i8, 0, 127], 1u8),
            ([9, 6], [0, 0, 127], 0),
            ([9, 9], [0, 90, 90], 1),
            ([6, 9], [90, 0, 90], 0),
        ]
        .iter()
        .flat_map(|(xy, n, e)| {
            let mut b: Vec<u8> = xy.iter().flat_map(|v| v.to_ne_bytes()).collect();
            b.extend(n.iter().map(|&v| v as u8));
            b.push(*e);
            b
        })
        .collect();
        c.clear(gl::COLOR_BUFFER_BIT);
        project_2d(c, 0.0, 10.0, 0.0, 10.0);
        c.interleaved_arrays(gl::C4UB_V3F, 0, ArraySource::Shared(c4ub_v3f.into()));
        c.draw_arrays(gl::QUADS, 0, 4);
        c.enable(gl::LIGHTING);
        c.enable(gl::LIGHT0);
        c.interleaved_arrays(gl::N3F_V3F, 0, n3f_v3f.as_slice().into());
        c.draw_range_elements(gl::TRIANGLES, 0, 3, &[0, 1, 2, 0, 2, 3]);
        c.disable(gl::LIGHTING);
        c.push_client_attrib(gl::CLIENT_VERTEX_ARRAY_BIT);
        c.interleaved_arrays(gl::T2F_C3F_V3F, 0, t2f_c3f_v3f.as_slice().into());
        c.draw_arrays(gl::TRIANGLES, 0, 3);
        c.pop_client_attrib();
        c.disable_client_state(gl::NORMAL_ARRAY);
        let s = ArraySource::Shared(bytes_of(&[&stridden]));
        let at = |offset: usize| ArraySource::Shared(bytes_of(&[&stridden[offset..]]));
        c.array_pointer(Array::Vertex, 2, gl::SHORT, 8, s);
        c.array_pointer(Array::Normal, 3, gl::BYTE, 8, at(4));
        c.array_pointer(Array::EdgeFlag, 1, gl::UNSIGNED_BYTE, 8, at(7));
        c.enable_client_state(gl::NORMAL_ARRAY);
        c.enable_client_state(gl::EDGE_FLAG_ARRAY);
        c.enable(gl::LIGHTING);
        c.polygon_mode(gl::FRONT_AND_BACK, gl::LINE);
        c.draw_arrays(gl::POLYGON, 0, 4);
        c.polygon_mode(gl::FRONT_AND_BACK, gl::FILL);
        c.disable(gl::LIGHTING);
        for a in [gl::EDGE_FLAG_ARRAY, gl::NORMAL_ARRAY, gl::VERTEX_ARRAY] {
            c.disable_client_state(a);
        }
    });
}
