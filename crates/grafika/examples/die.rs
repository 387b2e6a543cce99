//! A die in perspective — slide 229: the course's program in Rust. A die of GL_QUADS faces, each
//! in its own colour, with pips as small polygons, seen through gluPerspective and gluLookAt with
//! the depth test on.
//!
//! `cargo run --release --example die` opens its window (ESC closes it);
//! `GRAFIKA_OUTPUT=die.png cargo run --release --example die` writes its picture instead.
//! (The showcase and the comparison with Mesa's picture of the same program in C run this
//! file's `display` too: `grafika::exercises` includes it.)

use grafika::gl::{self, Context};
use grafika::glut::{Glut, GLUT_DEPTH, GLUT_RGB, GLUT_SINGLE};

/// A face of the die: outward normal, the two axes spanning the face, its number of pips and
/// its colour.
type DieFace = ([f64; 3], [f64; 3], [f64; 3], u32, [f32; 3]);

/// The die's faces. Opposite faces add up to seven.
const DIE_FACES: [DieFace; 6] = [
    (
        [0.0, 0.0, 1.0],
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        1,
        [0.95, 0.3, 0.25],
    ),
    (
        [0.0, 0.0, -1.0],
        [-1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        6,
        [0.3, 0.75, 0.95],
    ),
    (
        [1.0, 0.0, 0.0],
        [0.0, 0.0, -1.0],
        [0.0, 1.0, 0.0],
        2,
        [0.95, 0.85, 0.3],
    ),
    (
        [-1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0],
        [0.0, 1.0, 0.0],
        5,
        [0.55, 0.35, 0.85],
    ),
    (
        [0.0, 1.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.0, 0.0, -1.0],
        3,
        [0.35, 0.85, 0.4],
    ),
    (
        [0.0, -1.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0],
        4,
        [0.95, 0.6, 0.2],
    ),
];

/// Where the pips of a face showing `n` sit, in the face's axes (units of the half side).
fn pips(n: u32) -> &'static [(f64, f64)] {
    const D: f64 = 0.5;
    match n {
        1 => &[(0.0, 0.0)],
        2 => &[(-D, -D), (D, D)],
        3 => &[(-D, -D), (0.0, 0.0), (D, D)],
        4 => &[(-D, -D), (D, -D), (-D, D), (D, D)],
        5 => &[(-D, -D), (D, -D), (0.0, 0.0), (-D, D), (D, D)],
        _ => &[(-D, -D), (D, -D), (-D, 0.0), (D, 0.0), (-D, D), (D, D)],
    }
}

/// The die of side 2 about the origin: each face a GL_QUADS square in its colour with its normal,
/// the pips black 12-sided GL_POLYGONs lifted 0.01 off the face so the depth test keeps them in
/// front.
pub fn draw_die(c: &mut Context) {
    for (n, u, v, count, rgb) in DIE_FACES {
        let at = |s: f64, t: f64, lift: f64| {
            [0, 1, 2].map(|k| n[k] * (1.0 + lift) + u[k] * s + v[k] * t)
        };
        c.normal3(n[0], n[1], n[2]);
        c.color3(rgb[0], rgb[1], rgb[2]);
        c.begin(gl::QUADS);
        for (s, t) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
            let p = at(s, t, 0.0);
            c.vertex3(p[0], p[1], p[2]);
        }
        c.end();
        c.color3(0.1, 0.1, 0.1);
        for &(ps, pt) in pips(count) {
            c.begin(gl::POLYGON);
            for k in 0..12 {
                let a = 2.0 * std::f64::consts::PI * f64::from(k) / 12.0;
                let p = at(ps + 0.17 * a.cos(), pt + 0.17 * a.sin(), 0.01);
                c.vertex3(p[0], p[1], p[2]);
            }
            c.end();
        }
    }
}

/// The die's camera: a 30° perspective from (4, 3, 5) towards the centre.
pub fn die_view(c: &mut Context) {
    c.clear_color(1.0, 1.0, 1.0, 0.0);
    c.enable(gl::DEPTH_TEST);
    c.matrix_mode(gl::PROJECTION);
    c.load_identity();
    c.glu_perspective(30.0, 1.0, 1.0, 20.0);
    c.matrix_mode(gl::MODELVIEW);
    c.load_identity();
    c.glu_look_at(4.0, 3.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    c.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
}

/// Slide 229: a perspective picture of a die, unlit (each face flat in its own colour).
pub fn display(c: &mut Context) {
    die_view(c);
    draw_die(c);
    c.flush();
}

fn main() {
    let mut glut = Glut::create_window("die", GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH, 200, 200)
        .unwrap_or_else(|e| fail(e));
    glut.display_func(|g| display(&mut g.gl));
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
    eprintln!("die: {e}");
    std::process::exit(1)
}
