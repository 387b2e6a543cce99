//! Texturing: filters, wrap modes and texture functions (tests/c/gl_textures.c, call for call).

use super::*;
use grafika::gl::quadric::Quadric;

/// The texels of a `size` × `size` checkerboard of 4-texel cells tinted by `level`.
pub(crate) fn checker(size: usize, level: usize) -> Vec<u8> {
    const TINT: [[u8; 3]; 7] = [
        [255, 255, 255],
        [255, 80, 80],
        [80, 255, 80],
        [80, 80, 255],
        [255, 255, 80],
        [80, 255, 255],
        [255, 80, 255],
    ];
    let cell = if size >= 4 { 4 } else { 1 };
    let mut out = Vec::with_capacity(size * size * 4);
    for j in 0..size {
        for i in 0..size {
            let on = (i / cell + j / cell) % 2 == 1;
            for &t in &TINT[level % 7] {
                out.push(if on { t } else { t / 5 });
            }
            out.push(255);
        }
    }
    out
}

/// A quad from (x0, y0) to (x1, y1) with texture coordinates from (s0, t0) to (s1, t1).
#[allow(clippy::too_many_arguments)]
pub(crate) fn quad(
    c: &mut Context,
    x0: f64,
    y0: f64,
    x1: f64,
    y1: f64,
    s0: f32,
    t0: f32,
    s1: f32,
    t1: f32,
) {
    c.begin(gl::QUADS);
    c.tex_coord2(s0, t0);
    c.vertex2(x0, y0);
    c.tex_coord2(s1, t0);
    c.vertex2(x1, y0);
    c.tex_coord2(s1, t1);
    c.vertex2(x1, y1);
    c.tex_coord2(s0, t1);
    c.vertex2(x0, y1);
    c.end();
}

/// Magnified 8 × 8 texels (nearest, linear, a shifted window), a 64 × 64 mipmapped checkerboard
/// minified onto 27 and 11 pixels by each of the six filters, and a perspective floor with
/// trilinear filtering.
#[test]
fn texture_filters_match_mesa() {
    run("tex_filters", 256, 160, |c| {
        let minify = [
            gl::NEAREST,
            gl::LINEAR,
            gl::NEAREST_MIPMAP_NEAREST,
            gl::LINEAR_MIPMAP_NEAREST,
            gl::NEAREST_MIPMAP_LINEAR,
            gl::LINEAR_MIPMAP_LINEAR,
        ];
        c.clear_color(0.1, 0.1, 0.15, 1.0);
        c.clear(gl::COLOR_BUFFER_BIT);
        let tex = c.gen_textures(2);
        c.bind_texture(gl::TEXTURE_2D, tex[0]);
        let mut texels = Vec::new();
        for j in 0..8u8 {
            for i in 0..8u8 {
                let b = if (i + j) % 2 == 1 { 255 } else { 40 };
                texels.extend([32u8.wrapping_mul(i), 32u8.wrapping_mul(j), b, 255]);
            }
        }
        let rgba = gl::RGBA as i32;
        c.tex_image_2d(
            gl::TEXTURE_2D,
            0,
            rgba,
            8,
            8,
            0,
            gl::RGBA,
            gl::UNSIGNED_BYTE,
            Some(&texels),
        );
        c.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
        c.bind_texture(gl::TEXTURE_2D, tex[1]);
        let (mut level, mut size) = (0, 64);
        while size >= 1 {
            let t = checker(size as usize, level as usize);
            c.tex_image_2d(
                gl::TEXTURE_2D,
                level,
                gl::RGB as i32,
                size,
                size,
                0,
                gl::RGBA,
                gl::UNSIGNED_BYTE,
                Some(&t),
            );
            level += 1;
            size /= 2;
        }
        c.enable(gl::TEXTURE_2D);
        c.matrix_mode(gl::PROJECTION);
        c.load_identity();
        c.ortho(0.0, 256.0, 0.0, 160.0, -1.0, 1.0);
        c.bind_texture(gl::TEXTURE_2D, tex[0]);
        c.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
        quad(c, 4.0, 98.0, 64.0, 158.0, 0.0, 0.0, 1.0, 1.0);
        c.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::LINEAR as i32);
        quad(c, 68.0, 98.0, 128.0, 158.0, 0.0, 0.0, 1.0, 1.0);
        quad(c, 132.0, 98.0, 192.0, 158.0, 0.3, 0.1, 0.8, 0.6);
        c.bind_texture(gl::TEXTURE_2D, tex[1]);
        c.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
        quad(c, 196.0, 98.0, 252.0, 158.0, 0.25, 0.25, 0.5, 0.5);
        for (k, &f) in minify.iter().enumerate() {
            let x = 42.0 * k as f64;
            c.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, f as i32);
            // A quarter pixel off the grid: no pixel centre exactly on a texel boundary.
            quad(c, 4.25 + x, 62.25, 31.25 + x, 89.25, 0.0, 0.0, 1.0, 1.0);
            quad(c, 4.25 + x, 48.25, 15.25 + x, 59.25, 0.0, 0.0, 1.0, 1.0);
            quad(c, 18.25 + x, 48.25, 38.25 + x, 59.25, 0.0, 0.0, 2.0, 1.0);
        }
        c.tex_parameteri(
            gl::TEXTURE_2D,
            gl::TEXTURE_MIN_FILTER,
            gl::LINEAR_MIPMAP_LINEAR as i32,
        );
        c.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::LINEAR as i32);
        c.viewport(0, 0, 256, 44);
        c.matrix_mode(gl::PROJECTION);
        c.load_identity();
        c.glu_perspective(40.0, 256.0 / 44.0, 0.5, 100.0);
        c.matrix_mode(gl::MODELVIEW);
        c.load_identity();
        c.begin(gl::QUADS);
        c.tex_coord2(0.0, 0.0);
        c.vertex3(-6.0, -1.0, -1.0);
        c.tex_coord2(6.0, 0.0);
        c.vertex3(6.0, -1.0, -1.0);
        c.tex_coord2(6.0, 24.0);
        c.vertex3(6.0, -1.0, -40.0);
        c.tex_coord2(0.0, 24.0);
        c.vertex3(-6.0, -1.0, -40.0);
        c.end();
        c.delete_textures(&tex);
    });
}

/// A 4 × 4 texture from (−1, −1) to (2, 2) under each wrap mode (t the next mode in the list)
/// with a border colour, nearest and linear.
#[test]
fn texture_wrap_modes_match_mesa() {
    run("tex_wrap", 250, 100, |c| {
        let wraps = [
            gl::REPEAT,
            gl::CLAMP,
            gl::CLAMP_TO_EDGE,
            gl::CLAMP_TO_BORDER,
            gl::MIRRORED_REPEAT,
        ];
        let mut texels = Vec::new();
        for j in 0..4u8 {
            for i in 0..4u8 {
                texels.extend([60 + 65 * i, 60 + 65 * j, if i == j { 255 } else { 30 }, 255]);
            }
        }
        c.clear_color(0.0, 0.0, 0.0, 1.0);
        c.clear(gl::COLOR_BUFFER_BIT);
        c.tex_image_2d(
            gl::TEXTURE_2D,
            0,
            gl::RGB8 as i32,
            4,
            4,
            0,
            gl::RGBA,
            gl::UNSIGNED_BYTE,
            Some(&texels),
        );
        c.tex_parameter(
            gl::TEXTURE_2D,
            gl::TEXTURE_BORDER_COLOR,
            [0.2, 0.3, 0.9, 1.0],
        );
        c.enable(gl::TEXTURE_2D);
        c.matrix_mode(gl::PROJECTION);
        c.load_identity();
        c.ortho(0.0, 250.0, 0.0, 100.0, -1.0, 1.0);
        for k in 0..5 {
            let x = 50.0 * k as f64;
            c.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_WRAP_S, wraps[k] as i32);
            c.tex_parameteri(
                gl::TEXTURE_2D,
                gl::TEXTURE_WRAP_T,
                wraps[(k + 1) % 5] as i32,
            );
            for (filter, y) in [(gl::NEAREST, 53.0), (gl::LINEAR, 3.0)] {
                c.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, filter as i32);
                c.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, filter as i32);
                quad(c, 3.0 + x, y, 47.0 + x, y + 44.0, -1.0, -1.0, 2.0, 2.0);
            }
        }
    });
}

/// Each texture function on each base format (one RGBA image read as ALPHA, LUMINANCE,
/// LUMINANCE_ALPHA, INTENSITY, RGB, RGBA) over Gouraud-coloured, blended quads with an
/// environment colour; DECAL only where it is defined.
#[test]
fn texture_functions_match_mesa() {
    run("tex_env", 240, 160, |c| {
        let formats = [
            gl::ALPHA,
            gl::LUMINANCE,
            gl::LUMINANCE_ALPHA,
            gl::INTENSITY,
            gl::RGB,
            gl::RGBA,
        ];
        let modes = [gl::MODULATE, gl::DECAL, gl::BLEND, gl::REPLACE, gl::ADD];
        let mut texels = Vec::new();
        for j in 0..4u8 {
            for i in 0..4u8 {
                texels.extend([40 + 70 * i, 250 - 60 * j, 30 + 50 * (i ^ j), 50 + 60 * j]);
            }
        }
        c.clear_color(0.5, 0.5, 0.5, 1.0);
        c.clear(gl::COLOR_BUFFER_BIT);
        c.matrix_mode(gl::PROJECTION);
        c.load_identity();
        c.ortho(0.0, 240.0, 0.0, 160.0, -1.0, 1.0);
        c.enable(gl::BLEND);
        c.blend_func(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA);
        c.enable(gl::TEXTURE_2D);
        c.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
        c.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
        c.tex_env(gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR, [0.2, 0.8, 0.3, 0.6]);
        for (f, &format) in formats.iter().enumerate() {
            c.tex_image_2d(
                gl::TEXTURE_2D,
                0,
                format as i32,
                4,
                4,
                0,
                gl::RGBA,
                gl::UNSIGNED_BYTE,
                Some(&texels),
            );
            for (m, &mode) in modes.iter().enumerate() {
                if mode == gl::DECAL && f < 4 {
                    continue;
                }
                c.tex_envi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, mode as i32);
                let (x, y) = (2.0 + 40.0 * f as f64, 2.0 + 32.0 * m as f64);
                c.begin(gl::QUADS);
                c.color4(1.0, 0.9, 0.2, 1.0);
                c.tex_coord2(0.0, 0.0);
                c.vertex2(x, y);
                c.color4(0.2, 0.6, 1.0, 0.8);
                c.tex_coord2(1.0, 0.0);
                c.vertex2(x + 36.0, y);
                c.color4(0.9, 0.2, 0.7, 0.5);
                c.tex_coord2(1.0, 1.0);
                c.vertex2(x + 36.0, y + 28.0);
                c.color4(0.3, 1.0, 0.4, 0.9);
                c.tex_coord2(0.0, 1.0);
                c.vertex2(x, y + 28.0);
                c.end();
            }
        }
        c.disable(gl::BLEND);
    });
}

/// glPushMatrix, `f`, glPopMatrix.
fn pushed(c: &mut Context, f: impl FnOnce(&mut Context)) {
    c.push_matrix();
    f(c);
    c.pop_matrix();
}

/// Texture coordinate generation on lit spheres: a sphere map, object-linear and eye-linear
/// stripes of a 1D texture, a normal map into a 3D texture (through a texture matrix), and
/// GLU's texture coordinates with and without an object-linear t.
#[test]
fn texture_coordinate_generation_matches_mesa() {
    run("tex_gen", 250, 100, |c| {
        let mut stripes = Vec::new();
        for i in 0..16u8 {
            stripes.extend([if i % 4 < 2 { 250 } else { 40 }, 16 * i, 90, 255]);
        }
        let mut env = Vec::new();
        for j in 0..32 {
            for i in 0..32 {
                let (dx, dy) = ((f64::from(i) - 15.5) / 16.0, (f64::from(j) - 15.5) / 16.0);
                env.extend([
                    (255.0 * (0.5 + 0.5 * dx)) as u8,
                    (255.0 * (0.5 + 0.5 * dy)) as u8,
                    if (i / 4 + j / 4) % 2 == 1 { 255 } else { 60 },
                    255,
                ]);
            }
        }
        let mut volume = Vec::new();
        for k in 0..8u8 {
            for j in 0..8u8 {
                for i in 0..8u8 {
                    volume.extend([36 * i, 36 * j, 36 * k, 255]);
                }
            }
        }
        let mut grid = Vec::new();
        for j in 0..16u8 {
            for i in 0..16u8 {
                let line = i % 4 == 0 || j % 4 == 0;
                grid.extend(if line {
                    [30, 30, 200, 255]
                } else {
                    [240, 15 * j, 15 * i, 255]
                });
            }
        }
        let s_plane = [2.0, 0.0, 1.0, 0.0];
        let t_plane = [0.0, 1.5, 0.5, 0.5];
        let nearest = |c: &mut Context, target: u32| {
            c.tex_parameteri(target, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
            c.tex_parameteri(target, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
        };
        let mode = |c: &mut Context, coord: u32, m: u32| {
            c.tex_gen(coord, gl::TEXTURE_GEN_MODE, [f64::from(m), 0.0, 0.0, 0.0])
        };
        let sphere =
            |c: &mut Context, q: &mut Quadric, r: f64, sl: i32, st: i32| c.glu_sphere(q, r, sl, st);
        let mut q = Quadric::new();
        c.clear_color(0.15, 0.15, 0.2, 1.0);
        c.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
        c.enable(gl::DEPTH_TEST);
        c.enable(gl::LIGHTING);
        c.enable(gl::LIGHT0);
        c.light(gl::LIGHT0, gl::POSITION, [0.5, 1.0, 1.0, 0.0]);
        c.matrix_mode(gl::PROJECTION);
        c.load_identity();
        c.ortho(-5.0, 5.0, -2.0, 2.0, -3.0, 3.0);
        c.matrix_mode(gl::MODELVIEW);
        c.load_identity();
        let tex = c.gen_textures(4);
        c.bind_texture(gl::TEXTURE_2D, tex[0]);
        c.tex_image_2d(
            gl::TEXTURE_2D,
            0,
            gl::RGB as i32,
            32,
            32,
            0,
            gl::RGBA,
            gl::UNSIGNED_BYTE,
            Some(&env),
        );
        c.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::LINEAR as i32);
        c.bind_texture(gl::TEXTURE_1D, tex[1]);
        c.tex_image_1d(
            gl::TEXTURE_1D,
            0,
            gl::RGBA as i32,
            16,
            0,
            gl::RGBA,
            gl::UNSIGNED_BYTE,
            Some(&stripes),
        );
        nearest(c, gl::TEXTURE_1D);
        c.bind_texture(gl::TEXTURE_3D, tex[2]);
        c.tex_image_3d(
            gl::TEXTURE_3D,
            0,
            gl::RGB as i32,
            [8, 8, 8],
            0,
            gl::RGBA,
            gl::UNSIGNED_BYTE,
            Some(&volume),
        );
        nearest(c, gl::TEXTURE_3D);
        c.bind_texture(gl::TEXTURE_2D, tex[0]);
        // 1: the sphere map.
        c.enable(gl::TEXTURE_2D);
        mode(c, gl::S, gl::SPHERE_MAP);
        mode(c, gl::T, gl::SPHERE_MAP);
        c.enable(gl::TEXTURE_GEN_S);
        c.enable(gl::TEXTURE_GEN_T);
        pushed(c, |c| {
            c.translate(-4.0, 0.0, 0.0);
            sphere(c, &mut q, 0.95, 24, 16);
        });
        c.disable(gl::TEXTURE_2D);
        // 2: object-linear stripes.
        c.enable(gl::TEXTURE_1D);
        mode(c, gl::S, gl::OBJECT_LINEAR);
        c.tex_gen(gl::S, gl::OBJECT_PLANE, s_plane);
        c.disable(gl::TEXTURE_GEN_T);
        pushed(c, |c| {
            c.translate(-2.0, 0.0, 0.0);
            c.rotate(50.0, 1.0, 1.0, 0.0);
            sphere(c, &mut q, 0.95, 24, 16);
        });
        // 3: eye-linear stripes, the plane given under a rotated modelview.
        pushed(c, |c| {
            c.rotate(30.0, 0.0, 0.0, 1.0);
            mode(c, gl::S, gl::EYE_LINEAR);
            c.tex_gen(gl::S, gl::EYE_PLANE, s_plane);
        });
        pushed(c, |c| {
            c.translate(0.0, 0.0, 0.0);
            c.rotate(50.0, 1.0, 1.0, 0.0);
            sphere(c, &mut q, 0.95, 24, 16);
        });
        c.disable(gl::TEXTURE_1D);
        // 4: the normal map into the 3D texture.
        c.enable(gl::TEXTURE_3D);
        for coord in [gl::S, gl::T, gl::R] {
            mode(c, coord, gl::NORMAL_MAP);
        }
        for g in [gl::TEXTURE_GEN_S, gl::TEXTURE_GEN_T, gl::TEXTURE_GEN_R] {
            c.enable(g);
        }
        c.matrix_mode(gl::TEXTURE);
        c.load_identity();
        c.translate(0.5, 0.5, 0.5);
        c.scale(0.5, 0.5, 0.5);
        c.matrix_mode(gl::MODELVIEW);
        pushed(c, |c| {
            c.translate(2.0, 0.0, 0.0);
            sphere(c, &mut q, 0.95, 24, 16);
        });
        for g in [gl::TEXTURE_GEN_S, gl::TEXTURE_GEN_T, gl::TEXTURE_GEN_R] {
            c.disable(g);
        }
        c.matrix_mode(gl::TEXTURE);
        c.load_identity();
        c.matrix_mode(gl::MODELVIEW);
        c.disable(gl::TEXTURE_3D);
        // 5: GLU's texture coordinates, then with an object-linear t.
        c.bind_texture(gl::TEXTURE_2D, tex[3]);
        c.tex_image_2d(
            gl::TEXTURE_2D,
            0,
            gl::RGB as i32,
            16,
            16,
            0,
            gl::RGBA,
            gl::UNSIGNED_BYTE,
            Some(&grid),
        );
        nearest(c, gl::TEXTURE_2D);
        c.enable(gl::TEXTURE_2D);
        q.set_texture(true);
        pushed(c, |c| {
            c.translate(4.0, 0.9, 0.0);
            c.rotate(-70.0, 1.0, 0.0, 0.0);
            sphere(c, &mut q, 0.85, 20, 10);
        });
        mode(c, gl::T, gl::OBJECT_LINEAR);
        c.tex_gen(gl::T, gl::OBJECT_PLANE, t_plane);
        c.enable(gl::TEXTURE_GEN_T);
        pushed(c, |c| {
            c.translate(4.0, -1.0, 0.0);
            c.rotate(-70.0, 1.0, 0.0, 0.0);
            sphere(c, &mut q, 0.85, 20, 10);
        });
        c.disable(gl::TEXTURE_GEN_T);
        c.disable(gl::TEXTURE_2D);
        c.delete_textures(&tex);
        c.disable(gl::LIGHTING);
        c.disable(gl::DEPTH_TEST);
    });
}

/// Multitexture: unit 0 modulates a checkerboard, unit 1 adds a luminance ramp (coordinates
/// from glMultiTexCoord through its rotated texture matrix), unit 2 blends a luminance texture
/// with its environment colour; then unit 1 alone on a perspective quad.
#[test]
fn multitexture_matches_mesa() {
    run("tex_units", 200, 100, |c| {
        let mut board = Vec::new();
        for j in 0..8 {
            for i in 0..8 {
                board.extend(if (i + j) % 2 == 1 {
                    [240, 200, 120, 255]
                } else {
                    [90, 60, 160, 255]
                });
            }
        }
        let ramp: Vec<u8> = (0..16u8).map(|i| i * 9).collect();
        let mut spots = Vec::new();
        for j in 0..16 {
            for i in 0..16 {
                let (dx, dy) = (f64::from(i % 8) - 3.5, f64::from(j % 8) - 3.5);
                spots.push(if dx * dx + dy * dy < 8.0 { 220 } else { 0 });
            }
        }
        assert!(c.get_integerv(gl::MAX_TEXTURE_UNITS)[0] >= 3);
        c.clear_color(0.0, 0.0, 0.0, 1.0);
        c.clear(gl::COLOR_BUFFER_BIT);
        let tex = c.gen_textures(3);
        c.active_texture(gl::TEXTURE0);
        c.bind_texture(gl::TEXTURE_2D, tex[0]);
        c.tex_image_2d(
            gl::TEXTURE_2D,
            0,
            gl::RGB as i32,
            8,
            8,
            0,
            gl::RGBA,
            gl::UNSIGNED_BYTE,
            Some(&board),
        );
        c.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
        c.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
        c.enable(gl::TEXTURE_2D);
        c.tex_envi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::MODULATE as i32);
        c.active_texture(gl::TEXTURE1);
        c.bind_texture(gl::TEXTURE_1D, tex[1]);
        c.tex_image_1d(
            gl::TEXTURE_1D,
            0,
            gl::LUMINANCE as i32,
            16,
            0,
            gl::LUMINANCE,
            gl::UNSIGNED_BYTE,
            Some(&ramp),
        );
        c.tex_parameteri(gl::TEXTURE_1D, gl::TEXTURE_MIN_FILTER, gl::LINEAR as i32);
        c.tex_parameteri(gl::TEXTURE_1D, gl::TEXTURE_WRAP_S, gl::CLAMP_TO_EDGE as i32);
        c.enable(gl::TEXTURE_1D);
        c.tex_envi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::ADD as i32);
        c.matrix_mode(gl::TEXTURE);
        c.load_identity();
        c.translate(0.5, 0.0, 0.0);
        c.rotate(30.0, 0.0, 0.0, 1.0);
        c.translate(-0.5, 0.0, 0.0);
        c.active_texture(gl::TEXTURE2);
        c.bind_texture(gl::TEXTURE_2D, tex[2]);
        c.tex_image_2d(
            gl::TEXTURE_2D,
            0,
            gl::LUMINANCE as i32,
            16,
            16,
            0,
            gl::LUMINANCE,
            gl::UNSIGNED_BYTE,
            Some(&spots),
        );
        c.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::LINEAR as i32);
        c.enable(gl::TEXTURE_2D);
        c.tex_envi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::BLEND as i32);
        c.tex_env(gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR, [0.1, 0.2, 0.9, 1.0]);
        c.matrix_mode(gl::PROJECTION);
        c.load_identity();
        c.ortho(0.0, 200.0, 0.0, 100.0, -1.0, 1.0);
        c.matrix_mode(gl::MODELVIEW);
        c.load_identity();
        let corners = [
            ([1.0, 1.0, 1.0], [0.0, 0.0], 0.0, [0.0, 0.0], (5.0, 5.0)),
            ([0.8, 1.0, 0.6], [2.0, 0.0], 1.0, [1.5, 0.0], (95.0, 5.0)),
            ([0.6, 0.8, 1.0], [2.0, 2.0], 1.0, [1.5, 1.5], (95.0, 95.0)),
            ([1.0, 0.7, 0.7], [0.0, 2.0], 0.0, [0.0, 1.5], (5.0, 95.0)),
        ];
        c.begin(gl::QUADS);
        for (col, t0, t1, t2, (x, y)) in corners {
            c.color3(col[0], col[1], col[2]);
            c.multi_tex_coord4(gl::TEXTURE0, t0[0], t0[1], 0.0, 1.0);
            c.multi_tex_coord4(gl::TEXTURE1, t1, 0.0, 0.0, 1.0);
            c.multi_tex_coord4(gl::TEXTURE2, t2[0], t2[1], 0.0, 1.0);
            c.vertex2(x, y);
        }
        c.end();
        c.active_texture(gl::TEXTURE2);
        c.disable(gl::TEXTURE_2D);
        c.active_texture(gl::TEXTURE0);
        c.disable(gl::TEXTURE_2D);
        c.viewport(100, 0, 100, 100);
        c.matrix_mode(gl::PROJECTION);
        c.load_identity();
        c.frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0);
        c.begin(gl::QUADS);
        c.color3(0.3, 0.1, 0.2);
        for (s, x, y, z) in [
            (0.0, -0.9, -0.9, -1.0),
            (1.0, 3.6, -3.6, -4.0),
            (1.0, 3.6, 3.6, -4.0),
            (0.0, -0.9, 0.9, -1.0),
        ] {
            c.multi_tex_coord4(gl::TEXTURE1, s, 0.0, 0.0, 1.0);
            c.vertex3(x, y, z);
        }
        c.end();
        c.active_texture(gl::TEXTURE1);
        c.disable(gl::TEXTURE_1D);
        c.matrix_mode(gl::TEXTURE);
        c.load_identity();
        c.matrix_mode(gl::MODELVIEW);
        c.active_texture(gl::TEXTURE0);
        c.delete_textures(&tex);
    });
}

/// Textures from the framebuffer (glCopyTexImage2D, glCopyTexSubImage2D), a glTexSubImage2D
/// patch, and a display list that binds the texture and draws it, called twice (the second
/// time under a texture matrix flipping s).
#[test]
fn texture_copies_and_lists_match_mesa() {
    run("tex_copy", 200, 100, |c| {
        let mut patch = Vec::new();
        for j in 0..8u8 {
            for i in 0..8u8 {
                patch.extend([255, 30 * i, 30 * j, 255]);
            }
        }
        c.clear_color(0.2, 0.2, 0.2, 1.0);
        c.clear(gl::COLOR_BUFFER_BIT);
        c.matrix_mode(gl::PROJECTION);
        c.load_identity();
        c.ortho(0.0, 200.0, 0.0, 100.0, -1.0, 1.0);
        c.begin(gl::TRIANGLES);
        c.color3(1.0, 0.0, 0.0);
        c.vertex2(4.0, 4.0);
        c.color3(0.0, 1.0, 0.0);
        c.vertex2(60.0, 10.0);
        c.color3(0.0, 0.0, 1.0);
        c.vertex2(30.0, 60.0);
        c.end();
        c.color3(1.0, 1.0, 0.3);
        c.rect(40.0, 40.0, 60.0, 60.0);
        let tex = c.gen_textures(1)[0];
        c.bind_texture(gl::TEXTURE_2D, tex);
        c.copy_tex_image_2d(gl::TEXTURE_2D, 0, gl::RGB as i32, 0, 0, 64, 64, 0);
        c.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
        c.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
        c.copy_tex_sub_image_2d(gl::TEXTURE_2D, 0, 0, 32, 4, 4, 32, 32);
        c.tex_sub_image_2d(
            gl::TEXTURE_2D,
            0,
            [28, 28],
            [8, 8],
            gl::RGBA,
            gl::UNSIGNED_BYTE,
            &patch,
        );
        let list = c.gen_lists(1);
        c.new_list(list, gl::COMPILE);
        c.bind_texture(gl::TEXTURE_2D, tex);
        c.enable(gl::TEXTURE_2D);
        c.color3(1.0, 1.0, 1.0);
        c.begin(gl::QUADS);
        // A tenth of a pixel off the grid (no pixel centre on a texel boundary).
        for (s, t, x, y) in [
            (0.0, 0.0, 70.1, 10.1),
            (1.0, 0.0, 150.1, 10.1),
            (1.0, 1.0, 150.1, 90.1),
            (0.0, 1.0, 70.1, 90.1),
        ] {
            c.tex_coord2(s, t);
            c.vertex2(x, y);
        }
        c.end();
        c.disable(gl::TEXTURE_2D);
        c.end_list();
        c.bind_texture(gl::TEXTURE_2D, 0);
        c.call_list(list);
        c.matrix_mode(gl::TEXTURE);
        c.load_identity();
        c.scale(-1.0, 1.0, 1.0);
        c.matrix_mode(gl::MODELVIEW);
        c.translate(85.0, 40.0, 0.0);
        c.scale(0.5, 0.5, 1.0);
        c.call_list(list);
        c.matrix_mode(gl::TEXTURE);
        c.load_identity();
        c.matrix_mode(gl::MODELVIEW);
        c.load_identity();
        c.delete_lists(list, 1);
        c.delete_textures(&[tex]);
    });
}
