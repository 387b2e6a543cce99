//! freeglut's objects and fonts, the lighting variants, GLU's quadrics.

use super::*;

/// freeglut's solid objects (cube, sphere, cone, torus, the four Platonic solids, cylinder),
/// lit by one directional light with specular, back faces culled; the dodecahedron scaled
/// without GL_NORMALIZE, as freeglut's normals then are (too bright, in both pictures).
#[test]
fn glut_solids_match_freeglut() {
    run("glut_solids", 240, 240, |c| {
        lit_perspective_scene(c);
        c.enable(gl::CULL_FACE);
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

/// What tests/c/glut_programs.c's solids, teapot and tea-set programs start with: a cleared window with
/// depth, gluPerspective(40, 1, 1, 10), and light_scene()'s light and material.
fn lit_perspective_scene(c: &mut Context) {
    c.clear_color(0.1, 0.1, 0.15, 1.0);
    c.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    c.enable(gl::DEPTH_TEST);
    perspective_40(c);
    c.matrix_mode(gl::MODELVIEW);
    c.load_identity();
    light_scene(c);
}

/// tests/c/glut_programs.c's light_scene(): one light from the upper left front, white
/// specular, a material with shininess 40.
fn light_scene(c: &mut Context) {
    let white = [1.0; 4];
    c.enable(gl::LIGHTING);
    c.enable(gl::LIGHT0);
    c.light(gl::LIGHT0, gl::POSITION, [-2.0, 3.0, 4.0, 0.0]);
    c.light(gl::LIGHT0, gl::SPECULAR, white);
    c.material(gl::FRONT, gl::DIFFUSE, [0.8, 0.55, 0.3, 1.0]);
    c.material(gl::FRONT, gl::AMBIENT, [0.25, 0.2, 0.15, 1.0]);
    c.material(gl::FRONT, gl::SPECULAR, white);
    c.material(gl::FRONT, gl::SHININESS, one(40.0));
}

/// freeglut's teapot, solid and lit (the grid scene's light and material), then as a wire.
#[test]
pub(crate) fn glut_teapot_matches_freeglut() {
    run("glut_teapot", 240, 120, |c| {
        lit_perspective_scene(c);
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

/// freeglut's other objects (tests/c/glut_programs.c "glut_teaset"): the teacup, teaspoon,
/// rhombic dodecahedron and a three-level Sierpinski sponge, lit and as wires.
#[test]
pub(crate) fn glut_teaset_matches_freeglut() {
    run("glut_teaset", 320, 160, |c| {
        lit_perspective_scene(c);
        for k in 0..8 {
            let wire = k >= 4;
            if wire {
                c.disable(gl::LIGHTING);
            } else {
                c.enable(gl::LIGHTING);
            }
            c.color3(0.9, 0.9, 0.5);
            c.viewport(80 * (k % 4), if wire { 0 } else { 80 }, 80, 80);
            c.matrix_mode(gl::MODELVIEW);
            c.load_identity();
            c.translate(0.0, 0.0, -4.0);
            c.rotate(25.0, 1.0, 0.0, 0.0);
            c.rotate(-35.0, 0.0, 1.0, 0.0);
            match (k % 4, wire) {
                (0, false) => c.glut_solid_teacup(1.6),
                (0, true) => c.glut_wire_teacup(1.6),
                (1, false) => c.glut_solid_teaspoon(2.2),
                (1, true) => c.glut_wire_teaspoon(2.2),
                (2, false) => c.glut_solid_rhombic_dodecahedron(),
                (2, true) => c.glut_wire_rhombic_dodecahedron(),
                (_, false) => c.glut_solid_sierpinski_sponge(3, [0.0; 3], 1.2),
                (_, true) => c.glut_wire_sierpinski_sponge(3, [0.0; 3], 1.2),
            }
        }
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
pub(crate) fn text_page(c: &mut Context) {
    c.clear_color(0.1, 0.1, 0.15, 1.0);
    c.clear(gl::COLOR_BUFFER_BIT);
    project_2d(c, 0.0, 320.0, 0.0, 200.0);
    c.matrix_mode(gl::MODELVIEW);
    c.load_identity();
}

/// tests/c/glut_programs.c's bitmap_text: the seven GLUT bitmap fonts by glutBitmapString, a
/// two-line string, and glutBitmapCharacter runs; freeglut's pixels exactly.
#[test]
pub(crate) fn glut_bitmap_text_matches_freeglut() {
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
pub(crate) fn glut_stroke_text_matches_freeglut() {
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

/// Sphere-mapped teapots (tests/c/glut_programs.c "teapot_sphere_map"): glTexGen(GL_SPHERE_MAP)
/// from freeglut's normals on an environment texture, replacing the colour, then modulating
/// the lit colour.
#[test]
pub(crate) fn a_sphere_mapped_teapot_matches_freeglut() {
    run("teapot_sphere_map", 240, 120, |c| {
        let mut env = Vec::with_capacity(32 * 32 * 3);
        for j in 0..32u8 {
            for i in 0..32u8 {
                let on = (i / 4 + j / 4) % 2 == 1;
                env.extend([i * 8, j * 8, if on { 255 } else { 60 }]);
            }
        }
        c.clear_color(0.1, 0.1, 0.15, 1.0);
        c.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
        c.enable(gl::DEPTH_TEST);
        perspective_40(c);
        c.matrix_mode(gl::MODELVIEW);
        c.load_identity();
        let tex = c.gen_textures(1);
        c.bind_texture(gl::TEXTURE_2D, tex[0]);
        c.pixel_store(gl::UNPACK_ALIGNMENT, 1);
        let rgb = gl::RGB as i32;
        c.tex_image_2d(
            gl::TEXTURE_2D,
            0,
            rgb,
            32,
            32,
            0,
            gl::RGB,
            gl::UNSIGNED_BYTE,
            Some(&env),
        );
        c.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::LINEAR as i32);
        c.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::LINEAR as i32);
        for coord in [gl::S, gl::T] {
            c.tex_gen(
                coord,
                gl::TEXTURE_GEN_MODE,
                [f64::from(gl::SPHERE_MAP), 0.0, 0.0, 0.0],
            );
        }
        c.enable(gl::TEXTURE_GEN_S);
        c.enable(gl::TEXTURE_GEN_T);
        c.enable(gl::TEXTURE_2D);
        for k in 0..2 {
            c.viewport(120 * k, 0, 120, 120);
            c.load_identity();
            if k == 1 {
                light_scene(c);
            }
            let mode = if k == 1 { gl::MODULATE } else { gl::REPLACE };
            c.tex_envi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, mode as i32);
            c.translate(0.0, 0.0, -4.0);
            c.rotate(20.0, 1.0, 0.0, 0.0);
            c.rotate(-30.0 + 60.0 * f64::from(k), 0.0, 1.0, 0.0);
            c.glut_solid_teapot(0.8);
        }
        c.disable(gl::TEXTURE_2D);
        c.disable(gl::TEXTURE_GEN_S);
        c.disable(gl::TEXTURE_GEN_T);
        c.disable(gl::LIGHTING);
    });
}
