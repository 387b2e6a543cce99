//! Three points — slides 27–43: the course's program in Rust. glBegin(GL_POINTS) with a colour per
//! point in a 100 × 100 window set up by gluOrtho2D: the course's first OpenGL program.
//!
//! `cargo run --release --example three_points` opens its window (ESC closes it);
//! `GRAFIKA_OUTPUT=three_points.png cargo run --release --example three_points` writes its picture instead.
//! (The showcase and the comparison with Mesa's picture of the same program in C run this
//! file's `display` too: `grafika::exercises` includes it.)

use grafika::gl::{self, Context};
use grafika::glut::{Glut, GLUT_DEPTH, GLUT_RGB, GLUT_SINGLE};

/// Slides 32–37: a red point at (10, 10), a green one at (50, 10), a blue one at (30, 80) in a
/// 100 × 100 window.
pub fn display(c: &mut Context) {
    c.clear_color(0.0, 0.0, 0.0, 0.0);
    c.matrix_mode(gl::PROJECTION);
    c.load_identity();
    c.glu_ortho_2d(0.0, 100.0, 0.0, 100.0);
    c.clear(gl::COLOR_BUFFER_BIT);
    c.begin(gl::POINTS);
    c.color3(1.0, 0.0, 0.0);
    c.vertex2(10.0, 10.0);
    c.color3(0.0, 1.0, 0.0);
    c.vertex2(50.0, 10.0);
    c.color3(0.0, 0.0, 1.0);
    c.vertex2(30.0, 80.0);
    c.end();
    c.flush();
}

fn main() {
    let mut glut = Glut::create_window(
        "three_points",
        GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH,
        100,
        100,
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
    eprintln!("three_points: {e}");
    std::process::exit(1)
}
