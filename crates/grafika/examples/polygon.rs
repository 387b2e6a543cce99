//! GL_POLYGON — slide 111: the course's program in Rust. A five-vertex convex polygon in the
//! default white.
//!
//! `cargo run --release --example polygon` opens its window (ESC closes it);
//! `GRAFIKA_OUTPUT=polygon.png cargo run --release --example polygon` writes its picture instead.
//! (The showcase and the comparison with Mesa's picture of the same program in C run this
//! file's `display` too: `grafika::exercises` includes it.)

use grafika::gl::{self, Context};
use grafika::glut::{Glut, GLUT_DEPTH, GLUT_RGB, GLUT_SINGLE};

/// Slide 111: a GL_POLYGON with five vertices.
pub fn display(c: &mut Context) {
    c.matrix_mode(gl::PROJECTION);
    c.load_identity();
    c.glu_ortho_2d(0.0, 200.0, 0.0, 200.0);
    c.clear(gl::COLOR_BUFFER_BIT);
    c.begin(gl::POLYGON);
    for (x, y) in [
        (0.0, 100.0),
        (50.0, 100.0),
        (100.0, 50.0),
        (100.0, 0.0),
        (0.0, 0.0),
    ] {
        c.vertex3(x, y, 0.0);
    }
    c.end();
    c.flush();
}

fn main() {
    let mut glut = Glut::create_window("polygon", GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH, 200, 200)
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
    eprintln!("polygon: {e}");
    std::process::exit(1)
}
