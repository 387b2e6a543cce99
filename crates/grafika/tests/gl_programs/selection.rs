//! Selection (tests/c/gl_programs.c "selection", call for call): the hit records as text
//! against Mesa's (tests/images/gl/selection.txt) and the scene's picture.

use super::*;

/// Named objects: a quad, a triangle, a line and a point under a pushed name, a culled quad,
/// and a rectangle outside the window.
fn select_scene(c: &mut Context) {
    c.load_name(1);
    c.begin(gl::QUADS);
    for (x, y, z) in [
        (10.0, 10.0, -0.5),
        (60.0, 10.0, -0.5),
        (60.0, 60.0, 0.2),
        (10.0, 60.0, 0.2),
    ] {
        c.vertex3(x, y, z);
    }
    c.end();
    c.load_name(2);
    c.begin(gl::TRIANGLES);
    for (x, y, z) in [(40.0, 30.0, 0.6), (120.0, 40.0, -0.3), (70.0, 90.0, 0.1)] {
        c.vertex3(x, y, z);
    }
    c.end();
    c.push_name(20);
    c.begin(gl::LINES);
    c.vertex3(130.0, 10.0, 0.9);
    c.vertex3(190.0, 80.0, -0.9);
    c.end();
    c.load_name(21);
    c.begin(gl::POINTS);
    c.vertex3(150.0, 70.0, 0.0);
    c.end();
    c.pop_name();
    c.load_name(3);
    c.enable(gl::CULL_FACE);
    c.begin(gl::QUADS);
    for (x, y) in [(150.0, 20.0), (150.0, 50.0), (180.0, 50.0), (180.0, 20.0)] {
        c.vertex3(x, y, 0.0);
    }
    c.end();
    c.disable(gl::CULL_FACE);
    c.load_name(4);
    c.rect(250.0, 10.0, 300.0, 50.0);
}

/// The whole window selected, then picks at (50, 50) and (150, 70) through gluPickMatrix: the
/// hit records (names, scaled depth range) equal Mesa's, and the scene drawn after equals its
/// picture.
#[test]
fn selection_hit_records_match_mesa() {
    let mut text = String::new();
    run("selection", 200, 100, |c| {
        let viewport = [0, 0, 200, 100];
        for pick in 0..3 {
            c.select_buffer(256);
            c.render_mode(gl::SELECT);
            c.init_names();
            c.push_name(0);
            c.matrix_mode(gl::PROJECTION);
            c.load_identity();
            if pick == 1 {
                c.glu_pick_matrix(50.0, 50.0, 6.0, 6.0, viewport);
            }
            if pick == 2 {
                c.glu_pick_matrix(150.0, 70.0, 4.0, 4.0, viewport);
            }
            c.ortho(0.0, 200.0, 0.0, 100.0, -1.0, 1.0);
            c.matrix_mode(gl::MODELVIEW);
            c.load_identity();
            select_scene(c);
            let n = c.render_mode(gl::RENDER);
            let hits = c.select_records().to_vec();
            text += &format!("pick {pick}: {n} hits\n");
            let mut k = 0;
            for _ in 0..n {
                let names = hits[k] as usize;
                text += &format!("  {names} names, z {}..{}:", hits[k + 1], hits[k + 2]);
                for name in &hits[k + 3..k + 3 + names] {
                    text += &format!(" {name}");
                }
                text += "\n";
                k += 3 + names;
            }
        }
        c.matrix_mode(gl::PROJECTION);
        c.load_identity();
        c.ortho(0.0, 200.0, 0.0, 100.0, -1.0, 1.0);
        c.matrix_mode(gl::MODELVIEW);
        c.load_identity();
        c.clear(gl::COLOR_BUFFER_BIT);
        c.color3(0.9, 0.8, 0.3);
        c.point_size(3.0);
        select_scene(c);
        c.point_size(1.0);
    });
    let mesa = std::fs::read_to_string(common::images("gl").join("selection.txt")).unwrap();
    common::compare_hit_records(&text, &mesa);
}
