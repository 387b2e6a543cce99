//! A folded primitive keeps each distinct vertex once: the pictures are those of the calls
//! themselves, bit for bit, and the leading vertices that take attributes at call time are
//! never merged with later ones.

use super::{Item, List};
use crate::gl::consts as gl;
use crate::gl::Context;
use crate::scene::random::Lcg;

/// A lit, smooth-shaded grid of 12 × 12 quads as independent triangles, each corner repeated by
/// the triangles around it, coloured per corner, drawn into `c` as `mode`.
fn grid(c: &mut Context, mode: u32) {
    let mut rng = Lcg(7);
    let n = 12;
    let corner: Vec<Vec<[f32; 3]>> = (0..=n)
        .map(|_| {
            (0..=n)
                .map(|_| [rng.next() as f32, rng.next() as f32, rng.next() as f32])
                .collect()
        })
        .collect();
    c.begin(mode);
    for i in 0..n {
        for j in 0..n {
            for (di, dj) in [(0, 0), (1, 0), (1, 1), (0, 0), (1, 1), (0, 1)] {
                let (a, b) = (i + di, j + dj);
                let [r, g, bl] = corner[a][b];
                c.color3(r, g, bl);
                let (x, y) = (
                    a as f64 / n as f64 * 2.0 - 1.0,
                    b as f64 / n as f64 * 2.0 - 1.0,
                );
                c.normal3(x * 0.3, y * 0.3, 1.0);
                c.vertex3(x, y, x * y * 0.5);
            }
        }
    }
    c.end();
}

fn lit(c: &mut Context) {
    c.enable(gl::LIGHTING);
    c.enable(gl::LIGHT0);
    c.enable(gl::COLOR_MATERIAL);
    c.enable(gl::DEPTH_TEST);
    c.light(gl::LIGHT0, gl::POSITION, [0.3, 0.5, 1.0, 0.0]);
    c.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
}

/// The distinct vertices and the sequence length of each folded primitive of list `name`.
fn folded(c: &Context, name: u32) -> Vec<(usize, usize)> {
    let list: &List = &c.lists[&name];
    list.items
        .iter()
        .filter_map(|item| match item {
            Item::Primitive(p) => Some((p.vertices.len(), p.sequence.len())),
            _ => None,
        })
        .collect()
}

fn pixels(c: &Context) -> Vec<crate::Rgba8> {
    c.framebuffer().color.pixels().to_vec()
}

#[test]
fn a_listed_mesh_processes_each_corner_once_and_draws_what_its_calls_draw() {
    for mode in [gl::TRIANGLES, gl::LINES, gl::POINTS, gl::LINE_LOOP] {
        let mut direct = Context::new(48, 40).unwrap();
        lit(&mut direct);
        grid(&mut direct, mode);
        let mut listed = Context::new(48, 40).unwrap();
        lit(&mut listed);
        listed.new_list(1, gl::COMPILE);
        grid(&mut listed, mode);
        listed.end_list();
        listed.call_list(1);
        assert_eq!(listed.get_error(), gl::NO_ERROR);
        // 13 × 13 corners, 12 × 12 × 6 vertices in the sequence
        assert_eq!(folded(&listed, 1), vec![(169, 864)], "mode {mode:#x}");
        assert!(pixels(&direct) == pixels(&listed), "mode {mode:#x}");
        assert!(pixels(&direct).iter().any(|p| p.r > 0), "something drawn");
    }
}

#[test]
fn leading_vertices_are_not_merged_with_the_same_vertex_after_the_first_attribute() {
    // The first triangle's corners take the current colour and edge flag at call time; the
    // second repeats two of them after glColor and glEdgeFlag: same bits as stored, not the
    // same vertices when called.
    let record = |c: &mut Context| {
        c.begin(gl::TRIANGLES);
        c.vertex2(2.0, 2.0);
        c.vertex2(30.0, 2.0);
        c.vertex2(2.0, 30.0);
        c.color3(1.0, 1.0, 1.0);
        c.edge_flag(true);
        c.vertex2(2.0, 2.0);
        c.vertex2(30.0, 2.0);
        c.vertex2(30.0, 30.0);
        c.end();
    };
    let setup = |c: &mut Context| {
        c.matrix_mode(gl::PROJECTION);
        c.load_identity();
        c.ortho(0.0, 32.0, 0.0, 32.0, -1.0, 1.0);
        c.matrix_mode(gl::MODELVIEW);
        c.shade_model(gl::SMOOTH);
        c.polygon_mode(gl::FRONT_AND_BACK, gl::LINE);
    };
    let mut listed = Context::new(32, 32).unwrap();
    listed.new_list(1, gl::COMPILE);
    record(&mut listed);
    listed.end_list();
    assert_eq!(folded(&listed, 1), vec![(6, 6)]);
    for (color, flag) in [([1.0, 1.0, 1.0], true), ([0.0, 0.8, 0.2], false)] {
        let mut direct = Context::new(32, 32).unwrap();
        setup(&mut direct);
        direct.clear(gl::COLOR_BUFFER_BIT);
        direct.color3(color[0], color[1], color[2]);
        direct.edge_flag(flag);
        record(&mut direct);
        setup(&mut listed);
        listed.clear(gl::COLOR_BUFFER_BIT);
        listed.color3(color[0], color[1], color[2]);
        listed.edge_flag(flag);
        listed.call_list(1);
        assert!(
            pixels(&direct) == pixels(&listed),
            "colour {color:?}, edge flag {flag}"
        );
    }
}
