//! Shadow volumes — slides 396–397: the course's program in Rust. The scene of
//! `projected_shadow` drawn by ambient light alone; then, with colour and depth writes off, the
//! shadow volumes of both boxes (each silhouette edge extruded away from the light) counted in
//! the stencil buffer — front faces add 1 where they are in front of the scene, back faces take
//! 1 away (z-pass: the eye is outside every volume); then the scene again, lit, where the count
//! is 0 and the depth equal to the first pass's. Unlike projected shadows, the slab's shadow
//! falls on the cube too.
//!
//! `cargo run --release --example shadow_volume` opens its window (ESC closes it);
//! `GRAFIKA_OUTPUT=shadow_volume.png cargo run --release --example shadow_volume` writes its
//! picture instead. (The showcase and the comparison with Mesa's picture of the same program in
//! C, tests/c/exercises/shadows.h, run this file's `display` too.)

use grafika::gl::{self, Context};
use grafika::glut::{Glut, GLUT_DEPTH, GLUT_RGB, GLUT_SINGLE, GLUT_STENCIL};

/// The scene: the previous exercise's.
#[path = "projected_shadow.rs"]
#[allow(dead_code, clippy::duplicate_mod)]
mod projected_shadow;

use projected_shadow::{corner, draw_boxes, draw_ground, shadow_view, FACES, LIGHT};

/// Box `b`'s shadow volume from the light: each silhouette edge (between a face turned away
/// from the light and one turned towards it) extruded away from the light 20 times its
/// distance, as a quad turned out of the volume (the edge in the order of the face turned
/// away).
pub fn draw_volume(c: &mut Context, b: usize) {
    let l = LIGHT.map(f64::from);
    let lit: Vec<bool> = FACES
        .iter()
        .map(|(corners, n)| {
            let p = corner(b, corners[0]);
            n[0] * (l[0] - p[0]) + n[1] * (l[1] - p[1]) + n[2] * (l[2] - p[2]) > 0.0
        })
        .collect();
    c.begin(gl::QUADS);
    for (f, (corners, _)) in FACES.iter().enumerate() {
        if lit[f] {
            continue;
        }
        for e in 0..4 {
            let (u, v) = (corners[e], corners[(e + 1) % 4]);
            // The other face with both corners.
            let across = (0..6)
                .filter(|&g| g != f)
                .find(|&g| FACES[g].0.iter().filter(|&&k| k == u || k == v).count() == 2)
                .expect("every edge has two faces");
            if !lit[across] {
                continue;
            }
            let (a, cc) = (corner(b, u), corner(b, v));
            let far = |p: [f64; 3]| [0, 1, 2].map(|k| p[k] + 20.0 * (p[k] - l[k]));
            let (fa, fc) = (far(a), far(cc));
            c.vertex3(a[0], a[1], a[2]);
            c.vertex3(cc[0], cc[1], cc[2]);
            c.vertex3(fc[0], fc[1], fc[2]);
            c.vertex3(fa[0], fa[1], fa[2]);
        }
    }
    c.end();
}

/// Slides 396–397: ambient pass, the volumes counted (z-pass), the lit pass where the count
/// is 0.
pub fn display(c: &mut Context) {
    shadow_view(c);
    c.disable(gl::LIGHT0);
    c.color3(0.75, 0.78, 0.72);
    draw_ground(c);
    draw_boxes(c);
    c.color_mask(false, false, false, false);
    c.depth_mask(false);
    c.enable(gl::STENCIL_TEST);
    c.stencil_func(gl::ALWAYS, 0, 0xFF);
    c.enable(gl::CULL_FACE);
    c.cull_face(gl::BACK);
    c.stencil_op(gl::KEEP, gl::KEEP, gl::INCR);
    draw_volume(c, 0);
    draw_volume(c, 1);
    c.cull_face(gl::FRONT);
    c.stencil_op(gl::KEEP, gl::KEEP, gl::DECR);
    draw_volume(c, 0);
    draw_volume(c, 1);
    c.disable(gl::CULL_FACE);
    c.color_mask(true, true, true, true);
    c.depth_mask(true);
    c.depth_func(gl::EQUAL);
    c.stencil_func(gl::EQUAL, 0, 0xFF);
    c.stencil_op(gl::KEEP, gl::KEEP, gl::KEEP);
    c.enable(gl::LIGHT0);
    c.color3(0.75, 0.78, 0.72);
    draw_ground(c);
    draw_boxes(c);
    c.depth_func(gl::LESS);
    c.disable(gl::STENCIL_TEST);
    c.flush();
}

/// The volumes made visible (the showcase's plate): the shadowed picture, then every volume
/// quad blended in translucent orange over it, both sides, depth-tested but not writing depth,
/// and its edges drawn as lines.
pub fn show_volumes(c: &mut Context) {
    display(c);
    c.disable(gl::LIGHTING);
    c.depth_mask(false);
    c.enable(gl::BLEND);
    c.blend_func(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA);
    c.color4(1.0, 0.5, 0.1, 0.22);
    draw_volume(c, 0);
    draw_volume(c, 1);
    c.disable(gl::BLEND);
    c.polygon_mode(gl::FRONT_AND_BACK, gl::LINE);
    c.color3(0.8, 0.35, 0.05);
    draw_volume(c, 0);
    draw_volume(c, 1);
    c.polygon_mode(gl::FRONT_AND_BACK, gl::FILL);
    c.depth_mask(true);
    c.flush();
}

/// main()'s work between glutCreateWindow and glutMainLoop: the display callback.
pub fn setup(g: &mut Glut) {
    g.display_func(|g| display(&mut g.gl));
}

fn main() {
    let mode = GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH | GLUT_STENCIL;
    let mut glut = Glut::create_window("shadow_volume", mode, 200, 200).unwrap_or_else(|e| fail(e));
    setup(&mut glut);
    glut.keyboard_func(|g, key, _, _| {
        if key == 27 {
            g.leave_main_loop();
        }
    });
    if let Err(e) = glut.main_loop() {
        fail(e);
    }
}

fn fail(e: grafika::Error) -> ! {
    eprintln!("shadow_volume: {e}");
    std::process::exit(1)
}
