//! The stippled pentagon in OpenGL — slide 149: the course's program in Rust. A regular pentagon
//! of 2-pixel lines, each side with its own glLineStipple (factor, pattern): (1, 0x0101), (1,
//! 0x00FF), (1, 0x1C47), (2, 0x3F07), (3, 0xAAAA).
//!
//! `cargo run --release --example stippled_pentagon` opens its window (ESC closes it);
//! `GRAFIKA_OUTPUT=stippled_pentagon.png cargo run --release --example stippled_pentagon` writes its picture instead.
//! (The showcase and the comparison with Mesa's picture of the same program in C run this
//! file's `display` too: `grafika::exercises` includes it.)

use grafika::gl::{self, Context};
use grafika::glut::{Glut, GLUT_DEPTH, GLUT_RGB, GLUT_SINGLE};

/// The (factor, pattern) of each side of the stippled pentagon.
pub const PENTAGON_STIPPLES: [(i32, u16); 5] = [
    (1, 0x0101),
    (1, 0x00FF),
    (1, 0x1C47),
    (2, 0x3F07),
    (3, 0xAAAA),
];

/// Slide 149: a regular pentagon of radius 80, each side a 2-pixel line with its own
/// glLineStipple pattern.
pub fn display(c: &mut Context) {
    c.clear_color(1.0, 1.0, 1.0, 0.0);
    c.matrix_mode(gl::PROJECTION);
    c.load_identity();
    c.glu_ortho_2d(0.0, 200.0, 0.0, 200.0);
    c.clear(gl::COLOR_BUFFER_BIT);
    c.color3(0.0, 0.0, 0.0);
    c.line_width(2.0);
    c.enable(gl::LINE_STIPPLE);
    let corner = |i: usize| {
        let a = std::f64::consts::FRAC_PI_2 + 2.0 * std::f64::consts::PI * i as f64 / 5.0;
        (100.0 + 80.0 * a.cos(), 100.0 + 80.0 * a.sin())
    };
    for (i, &(factor, pattern)) in PENTAGON_STIPPLES.iter().enumerate() {
        c.line_stipple(factor, pattern);
        let ((x0, y0), (x1, y1)) = (corner(i), corner(i + 1));
        c.begin(gl::LINES);
        c.vertex2(x0, y0);
        c.vertex2(x1, y1);
        c.end();
    }
    c.disable(gl::LINE_STIPPLE);
    c.flush();
}

fn main() {
    let mut glut = Glut::create_window(
        "stippled_pentagon",
        GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH,
        200,
        200,
    )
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
    eprintln!("stippled_pentagon: {e}");
    std::process::exit(1)
}
