//! Projected shadows — slides 383–384: the course's program in Rust. A slab held up over a
//! ground of 10 × 10 quads, a cube under it, one point light; each box squashed onto the
//! ground by Blinn's shadow matrix (glMultMatrix), drawn half-transparent black where the
//! stencil buffer says the ground is seen, and the stencil cleared as it goes so that each pixel
//! darkens once however many shadow polygons cover it.
//!
//! `cargo run --release --example projected_shadow` opens its window (ESC closes it);
//! `GRAFIKA_OUTPUT=projected_shadow.png cargo run --release --example projected_shadow` writes
//! its picture instead. (The showcase and the comparison with Mesa's picture of the same
//! program in C, tests/c/exercises/shadows.h, run this file's `display` too.)

use grafika::gl::{self, Context};
use grafika::glut::{Glut, GLUT_DEPTH, GLUT_RGB, GLUT_SINGLE, GLUT_STENCIL};

/// The light, in world coordinates (w = 1: a point light).
pub const LIGHT: [f32; 4] = [-2.0, 6.0, 1.5, 1.0];

/// The two boxes: centre and half sizes, and their colours.
pub const BOXES: [([f64; 3], [f64; 3], [f32; 3]); 2] = [
    ([0.0, 2.2, 0.0], [1.0, 0.12, 0.7], [0.9, 0.75, 0.35]),
    ([1.2, 0.45, -0.6], [0.45, 0.45, 0.45], [0.4, 0.6, 0.9]),
];

/// A box's faces by corner (bit 0 of a corner's index is x, bit 1 y, bit 2 z; 0 the low side),
/// counter-clockwise seen from outside, and their outward normals.
pub const FACES: [([usize; 4], [f64; 3]); 6] = [
    ([0, 4, 6, 2], [-1.0, 0.0, 0.0]),
    ([1, 3, 7, 5], [1.0, 0.0, 0.0]),
    ([0, 1, 5, 4], [0.0, -1.0, 0.0]),
    ([2, 6, 7, 3], [0.0, 1.0, 0.0]),
    ([0, 2, 3, 1], [0.0, 0.0, -1.0]),
    ([4, 5, 7, 6], [0.0, 0.0, 1.0]),
];

/// Corner `i` of box `b`.
pub fn corner(b: usize, i: usize) -> [f64; 3] {
    let (c, h, _) = BOXES[b];
    [0, 1, 2].map(|k| c[k] + if (i >> k) & 1 == 1 { 1.0 } else { -1.0 } * h[k])
}

/// Box `b` as six GL_QUADS with their normals.
pub fn draw_box(c: &mut Context, b: usize) {
    c.begin(gl::QUADS);
    for (corners, n) in FACES {
        c.normal3(n[0], n[1], n[2]);
        for i in corners {
            let p = corner(b, i);
            c.vertex3(p[0], p[1], p[2]);
        }
    }
    c.end();
}

/// The ground y = 0 from −4 to 4, in 10 × 10 quads so that the lighting varies over it.
pub fn draw_ground(c: &mut Context) {
    c.normal3(0.0, 1.0, 0.0);
    c.begin(gl::QUADS);
    for i in 0..10 {
        for j in 0..10 {
            let (x0, z0) = (-4.0 + 0.8 * f64::from(i), -4.0 + 0.8 * f64::from(j));
            let (x1, z1) = (x0 + 0.8, z0 + 0.8);
            c.vertex3(x0, 0.0, z1);
            c.vertex3(x1, 0.0, z1);
            c.vertex3(x1, 0.0, z0);
            c.vertex3(x0, 0.0, z0);
        }
    }
    c.end();
}

/// The boxes in their colours.
pub fn draw_boxes(c: &mut Context) {
    for (b, (_, _, rgb)) in BOXES.iter().enumerate() {
        c.color3(rgb[0], rgb[1], rgb[2]);
        draw_box(c, b);
    }
}

/// The camera, the light and the colour material: a 35° perspective from (5, 5.5, 7); the
/// buffers cleared.
pub fn shadow_view(c: &mut Context) {
    c.clear_color(0.85, 0.9, 1.0, 0.0);
    c.clear_stencil(0);
    c.enable(gl::DEPTH_TEST);
    c.matrix_mode(gl::PROJECTION);
    c.load_identity();
    c.glu_perspective(35.0, 1.0, 1.0, 40.0);
    c.matrix_mode(gl::MODELVIEW);
    c.load_identity();
    c.glu_look_at(5.0, 5.5, 7.0, 0.0, 0.8, 0.0, 0.0, 1.0, 0.0);
    c.light(gl::LIGHT0, gl::POSITION, LIGHT);
    c.light_model(gl::LIGHT_MODEL_AMBIENT, [0.3, 0.3, 0.3, 1.0]);
    c.enable(gl::LIGHTING);
    c.enable(gl::LIGHT0);
    c.enable(gl::COLOR_MATERIAL);
    c.color_material(gl::FRONT, gl::AMBIENT_AND_DIFFUSE);
    c.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT);
}

/// Blinn's shadow matrix (slide 384): projects from the light `l` onto the plane
/// p₀x + p₁y + p₂z + p₃ = 0, M = (p·l) I − l pᵀ, column by column as glMultMatrix takes it.
/// With l₃ = 0 the light is at infinity and the projection parallel.
pub fn shadow_matrix(p: [f64; 4], l: [f32; 4]) -> [f64; 16] {
    let l = l.map(f64::from);
    let dot = p[0] * l[0] + p[1] * l[1] + p[2] * l[2] + p[3] * l[3];
    let mut m = [0.0; 16];
    for col in 0..4 {
        for row in 0..4 {
            m[col * 4 + row] = if row == col { dot } else { 0.0 } - l[row] * p[col];
        }
    }
    m
}

/// Slides 383–384: the ground marked 1 in the stencil buffer where it is seen; the boxes
/// squashed onto it by the shadow matrix, half-transparent black with the depth test off,
/// where the stencil is 1, setting it to 0; then the boxes themselves.
pub fn display(c: &mut Context) {
    shadow_view(c);
    c.enable(gl::STENCIL_TEST);
    c.stencil_func(gl::ALWAYS, 1, 0xFF);
    c.stencil_op(gl::KEEP, gl::KEEP, gl::REPLACE);
    c.color3(0.75, 0.78, 0.72);
    draw_ground(c);
    c.disable(gl::LIGHTING);
    c.disable(gl::DEPTH_TEST);
    c.enable(gl::BLEND);
    c.blend_func(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA);
    c.stencil_func(gl::EQUAL, 1, 0xFF);
    c.stencil_op(gl::KEEP, gl::KEEP, gl::ZERO);
    c.color4(0.0, 0.0, 0.0, 0.5);
    c.push_matrix();
    c.mult_matrix(shadow_matrix([0.0, 1.0, 0.0, 0.0], LIGHT));
    draw_box(c, 0);
    draw_box(c, 1);
    c.pop_matrix();
    c.disable(gl::BLEND);
    c.disable(gl::STENCIL_TEST);
    c.enable(gl::DEPTH_TEST);
    c.enable(gl::LIGHTING);
    draw_boxes(c);
    c.flush();
}

/// main()'s work between glutCreateWindow and glutMainLoop: the display callback.
pub fn setup(g: &mut Glut) {
    g.display_func(|g| display(&mut g.gl));
}

fn main() {
    let mode = GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH | GLUT_STENCIL;
    let mut glut =
        Glut::create_window("projected_shadow", mode, 200, 200).unwrap_or_else(|e| fail(e));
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
    eprintln!("projected_shadow: {e}");
    std::process::exit(1)
}
