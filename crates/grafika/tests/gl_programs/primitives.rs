//! The primitives and their state: the ten modes, polygon modes and culling, depth functions, sizes, matrices and projections, display lists, vertex arrays, blending, two-sided lighting, pixel rectangles, the alpha test, glCopyPixels.

use super::*;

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
pub(crate) fn matrix_stack_matches_mesa() {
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
pub(crate) fn disc(c: &mut Context, cx: f64, cy: f64, r: f64, n: u32) {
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
pub(crate) fn blending_matches_mesa() {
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
pub(crate) fn two_sided_lighting_matches_mesa() {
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
pub(crate) fn alpha_test_matches_mesa() {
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
