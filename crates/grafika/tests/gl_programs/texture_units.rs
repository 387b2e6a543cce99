//! GL_COMBINE and cube maps (tests/c/gl_textures.c "tex_combine" and "tex_cube", call for
//! call).

use super::*;
use grafika::gl::quadric::Quadric;

/// glTexEnv(GL_COMBINE) with the colour and alpha functions, the three sources and colour
/// operands, and GL_RGB_SCALE.
fn set_combine(c: &mut Context, rgb: u32, alpha: u32, src: [u32; 3], op: [u32; 3], scale: f32) {
    let sources = [gl::SOURCE0_RGB, gl::SOURCE1_RGB, gl::SOURCE2_RGB];
    let operands = [gl::OPERAND0_RGB, gl::OPERAND1_RGB, gl::OPERAND2_RGB];
    c.tex_envi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::COMBINE as i32);
    c.tex_envi(gl::TEXTURE_ENV, gl::COMBINE_RGB, rgb as i32);
    c.tex_envi(gl::TEXTURE_ENV, gl::COMBINE_ALPHA, alpha as i32);
    for k in 0..3 {
        c.tex_envi(gl::TEXTURE_ENV, sources[k], src[k] as i32);
        c.tex_envi(gl::TEXTURE_ENV, operands[k], op[k] as i32);
    }
    c.tex_env(gl::TEXTURE_ENV, gl::RGB_SCALE, [scale, 0.0, 0.0, 0.0]);
}

/// Each GL_COMBINE function with its sources, operands and scales on Gouraud-coloured quads;
/// the last two cells chain two units (PREVIOUS).
#[test]
fn texture_combine_matches_mesa() {
    run("tex_combine", 240, 100, |c| {
        let tex_prim_const = [gl::TEXTURE, gl::PRIMARY_COLOR, gl::CONSTANT];
        let tex_const_prim = [gl::TEXTURE, gl::CONSTANT, gl::PRIMARY_COLOR];
        let prev_tex_prim = [gl::PREVIOUS, gl::TEXTURE, gl::PRIMARY_COLOR];
        let colour_ops = [gl::SRC_COLOR, gl::SRC_COLOR, gl::SRC_ALPHA];
        let minus_ops = [gl::SRC_COLOR, gl::ONE_MINUS_SRC_COLOR, gl::SRC_ALPHA];
        let mut texels = Vec::new();
        for j in 0..4u8 {
            for i in 0..4u8 {
                texels.extend([
                    30 + 70 * i,
                    230 - 60 * j,
                    100 + 40 * ((i + j) % 3),
                    60 + 60 * ((i * j) % 4),
                ]);
            }
        }
        c.clear_color(0.3, 0.3, 0.3, 1.0);
        c.clear(gl::COLOR_BUFFER_BIT);
        c.matrix_mode(gl::PROJECTION);
        c.load_identity();
        c.ortho(0.0, 240.0, 0.0, 100.0, -1.0, 1.0);
        let tex = c.gen_textures(2);
        for (u, &t) in tex.iter().enumerate() {
            c.active_texture(gl::TEXTURE0 + u as u32);
            c.bind_texture(gl::TEXTURE_2D, t);
            c.tex_image_2d(
                gl::TEXTURE_2D,
                0,
                gl::RGBA as i32,
                4,
                4,
                0,
                gl::RGBA,
                gl::UNSIGNED_BYTE,
                Some(&texels),
            );
            c.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
            let mag = if u == 1 { gl::LINEAR } else { gl::NEAREST };
            c.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, mag as i32);
            let colour = if u == 1 {
                [0.8, 0.7, 0.9, 1.0]
            } else {
                [0.9, 0.5, 0.2, 0.3]
            };
            c.tex_env(gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR, colour);
        }
        c.active_texture(gl::TEXTURE0);
        c.enable(gl::TEXTURE_2D);
        for cell in 0..12 {
            c.active_texture(gl::TEXTURE1);
            c.disable(gl::TEXTURE_2D);
            c.active_texture(gl::TEXTURE0);
            match cell {
                0 => set_combine(c, gl::REPLACE, gl::REPLACE, tex_prim_const, colour_ops, 1.0),
                1 => set_combine(
                    c,
                    gl::MODULATE,
                    gl::MODULATE,
                    tex_prim_const,
                    colour_ops,
                    2.0,
                ),
                2 => set_combine(c, gl::ADD, gl::ADD, tex_prim_const, colour_ops, 1.0),
                3 => set_combine(
                    c,
                    gl::ADD_SIGNED,
                    gl::ADD_SIGNED,
                    tex_prim_const,
                    colour_ops,
                    2.0,
                ),
                4 => set_combine(
                    c,
                    gl::INTERPOLATE,
                    gl::INTERPOLATE,
                    tex_prim_const,
                    colour_ops,
                    1.0,
                ),
                5 => set_combine(
                    c,
                    gl::SUBTRACT,
                    gl::SUBTRACT,
                    tex_prim_const,
                    minus_ops,
                    1.0,
                ),
                6 => set_combine(
                    c,
                    gl::DOT3_RGB,
                    gl::REPLACE,
                    tex_const_prim,
                    colour_ops,
                    1.0,
                ),
                7 => set_combine(
                    c,
                    gl::DOT3_RGBA,
                    gl::REPLACE,
                    tex_const_prim,
                    colour_ops,
                    1.0,
                ),
                8 => {
                    set_combine(
                        c,
                        gl::INTERPOLATE,
                        gl::MODULATE,
                        tex_const_prim,
                        minus_ops,
                        4.0,
                    );
                    c.tex_envi(
                        gl::TEXTURE_ENV,
                        gl::OPERAND2_RGB,
                        gl::ONE_MINUS_SRC_ALPHA as i32,
                    );
                    c.tex_envi(
                        gl::TEXTURE_ENV,
                        gl::OPERAND0_ALPHA,
                        gl::ONE_MINUS_SRC_ALPHA as i32,
                    );
                    c.tex_env(gl::TEXTURE_ENV, gl::ALPHA_SCALE, [2.0, 0.0, 0.0, 0.0]);
                }
                9 => {
                    set_combine(c, gl::MODULATE, gl::ADD, tex_prim_const, colour_ops, 1.0);
                    c.tex_envi(gl::TEXTURE_ENV, gl::SOURCE1_ALPHA, gl::CONSTANT as i32);
                    c.tex_env(gl::TEXTURE_ENV, gl::ALPHA_SCALE, [1.0, 0.0, 0.0, 0.0]);
                }
                _ => {
                    set_combine(
                        c,
                        gl::MODULATE,
                        gl::MODULATE,
                        tex_prim_const,
                        colour_ops,
                        1.0,
                    );
                    c.active_texture(gl::TEXTURE1);
                    c.enable(gl::TEXTURE_2D);
                    if cell == 10 {
                        set_combine(
                            c,
                            gl::INTERPOLATE,
                            gl::REPLACE,
                            prev_tex_prim,
                            colour_ops,
                            1.0,
                        );
                    } else {
                        set_combine(
                            c,
                            gl::ADD_SIGNED,
                            gl::MODULATE,
                            prev_tex_prim,
                            colour_ops,
                            2.0,
                        );
                    }
                    c.active_texture(gl::TEXTURE0);
                }
            }
            // A tenth of a pixel off the grid: no pixel centre on a texel boundary.
            let (x, y) = (
                2.1 + 40.0 * f64::from(cell % 6),
                2.1 + 50.0 * f64::from(cell / 6),
            );
            let corners = [
                ([1.0, 0.9, 0.2, 1.0], [0.0, 0.0], [0.0, 1.0], (x, y)),
                ([0.2, 0.6, 1.0, 0.6], [1.0, 0.0], [0.0, 0.0], (x + 36.0, y)),
                (
                    [0.9, 0.2, 0.7, 0.2],
                    [1.0, 1.0],
                    [1.0, 0.0],
                    (x + 36.0, y + 46.0),
                ),
                ([0.3, 1.0, 0.4, 0.8], [0.0, 1.0], [1.0, 1.0], (x, y + 46.0)),
            ];
            c.begin(gl::QUADS);
            for (col, t0, t1, (vx, vy)) in corners {
                c.color4(col[0], col[1], col[2], col[3]);
                c.multi_tex_coord4(gl::TEXTURE0, t0[0], t0[1], 0.0, 1.0);
                c.multi_tex_coord4(gl::TEXTURE1, t1[0], t1[1], 0.0, 1.0);
                c.vertex2(vx, vy);
            }
            c.end();
        }
        c.active_texture(gl::TEXTURE1);
        c.disable(gl::TEXTURE_2D);
        c.active_texture(gl::TEXTURE0);
        c.disable(gl::TEXTURE_2D);
        c.delete_textures(&tex);
    });
}

/// A cube map of six crossed faces looked up by explicit (s, t, r) on quads (nearest, then
/// linear), by the reflection vector and by the normal on lit spheres.
#[test]
fn cube_maps_match_mesa() {
    run("tex_cube", 250, 100, |c| {
        let colour: [[u8; 3]; 6] = [
            [230, 60, 60],
            [60, 230, 230],
            [60, 230, 60],
            [230, 60, 230],
            [60, 60, 230],
            [230, 230, 60],
        ];
        let mut q = Quadric::new();
        let tex = c.gen_textures(1)[0];
        c.bind_texture(gl::TEXTURE_CUBE_MAP, tex);
        for (f, col) in colour.iter().enumerate() {
            let mut face = Vec::new();
            for j in 0..8 {
                for i in 0..8 {
                    let cross = i == 1 || j == 2;
                    face.extend(col.map(|v| if cross { v / 3 } else { v }));
                    face.push(255);
                }
            }
            let target = gl::TEXTURE_CUBE_MAP_POSITIVE_X + f as u32;
            c.tex_image_2d(
                target,
                0,
                gl::RGB as i32,
                8,
                8,
                0,
                gl::RGBA,
                gl::UNSIGNED_BYTE,
                Some(&face),
            );
        }
        let param =
            |c: &mut Context, p: u32, v: u32| c.tex_parameteri(gl::TEXTURE_CUBE_MAP, p, v as i32);
        param(c, gl::TEXTURE_MIN_FILTER, gl::NEAREST);
        param(c, gl::TEXTURE_MAG_FILTER, gl::NEAREST);
        param(c, gl::TEXTURE_WRAP_S, gl::CLAMP_TO_EDGE);
        param(c, gl::TEXTURE_WRAP_T, gl::CLAMP_TO_EDGE);
        c.clear_color(0.1, 0.1, 0.1, 1.0);
        c.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
        c.enable(gl::TEXTURE_CUBE_MAP);
        c.tex_envi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::MODULATE as i32);
        c.matrix_mode(gl::PROJECTION);
        c.load_identity();
        c.ortho(-5.0, 5.0, -2.0, 2.0, -3.0, 3.0);
        c.matrix_mode(gl::MODELVIEW);
        c.load_identity();
        for f in 0..6 {
            let (x, y) = (-4.9 + 1.6 * f as f64, 0.1);
            let d: Vec<[f32; 3]> = (0..4)
                .map(|k| {
                    let a: f32 = if k == 1 || k == 2 { 0.9 } else { -0.9 };
                    let b: f32 = if k >= 2 { 0.9 } else { -0.9 };
                    let axis = f / 2;
                    let mut v = [0.0f32; 3];
                    v[axis] = if f % 2 == 1 { -1.0 } else { 1.0 };
                    v[(axis + 1) % 3] = a;
                    v[(axis + 2) % 3] = b;
                    v
                })
                .collect();
            if f == 4 {
                param(c, gl::TEXTURE_MAG_FILTER, gl::LINEAR);
            }
            c.begin(gl::QUADS);
            c.color3(1.0, 1.0, 1.0);
            for (k, (vx, vy)) in [(x, y), (x + 1.5, y), (x + 1.5, y + 1.5), (x, y + 1.5)]
                .into_iter()
                .enumerate()
            {
                c.tex_coord4(d[k][0], d[k][1], d[k][2], 1.0);
                c.vertex2(vx, vy);
            }
            c.end();
        }
        param(c, gl::TEXTURE_MAG_FILTER, gl::NEAREST);
        c.enable(gl::DEPTH_TEST);
        c.enable(gl::LIGHTING);
        c.enable(gl::LIGHT0);
        c.light(gl::LIGHT0, gl::POSITION, [0.3, 0.5, 1.0, 0.0]);
        for g in [gl::TEXTURE_GEN_S, gl::TEXTURE_GEN_T, gl::TEXTURE_GEN_R] {
            c.enable(g);
        }
        for k in 0..2 {
            let mode = if k == 1 {
                gl::NORMAL_MAP
            } else {
                gl::REFLECTION_MAP
            };
            for coord in [gl::S, gl::T, gl::R] {
                c.tex_gen(
                    coord,
                    gl::TEXTURE_GEN_MODE,
                    [f64::from(mode), 0.0, 0.0, 0.0],
                );
            }
            c.push_matrix();
            c.translate(-2.5 + 5.0 * f64::from(k), -1.0, 0.0);
            c.rotate(35.0, 1.0, 0.5, 0.0);
            c.glu_sphere(&mut q, 0.95, 24, 16);
            c.pop_matrix();
        }
        for g in [gl::TEXTURE_GEN_S, gl::TEXTURE_GEN_T, gl::TEXTURE_GEN_R] {
            c.disable(g);
        }
        c.disable(gl::LIGHTING);
        c.disable(gl::DEPTH_TEST);
        c.disable(gl::TEXTURE_CUBE_MAP);
        c.delete_textures(&[tex]);
    });
}
