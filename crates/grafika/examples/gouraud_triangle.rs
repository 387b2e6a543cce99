//! The Gouraud-shaded triangle — slide 110: the course's program in Rust. One GL_TRIANGLES
//! triangle with red, blue and green corners, colours interpolated across it.
//!
//! `cargo run --release --example gouraud_triangle` opens its window (ESC closes it);
//! `GRAFIKA_OUTPUT=gouraud_triangle.png cargo run --release --example gouraud_triangle` writes its picture instead.
//! (The showcase and the comparison with Mesa's picture of the same program in C run this
//! file's `display` too: `grafika::exercises` includes it.)

use grafika::gl::{self, Context};
use grafika::glut::{Glut, GLUT_DEPTH, GLUT_RGB, GLUT_SINGLE};

/// Slide 110: a triangle with red, blue and green corners, smooth-shaded.
pub fn display(c: &mut Context) {
    c.clear_color(1.0, 1.0, 1.0, 0.0);
    c.matrix_mode(gl::PROJECTION);
    c.load_identity();
    c.glu_ortho_2d(0.0, 200.0, 0.0, 200.0);
    c.clear(gl::COLOR_BUFFER_BIT);
    c.shade_model(gl::SMOOTH);
    c.begin(gl::TRIANGLES);
    c.color3(1.0, 0.0, 0.0);
    c.vertex3(5.0, 5.0, 0.0);
    c.color3(0.0, 0.0, 1.0);
    c.vertex3(195.0, 5.0, 0.0);
    c.color3(0.0, 1.0, 0.0);
    c.vertex3(100.0, 195.0, 0.0);
    c.end();
    c.flush();
}

fn main() {
    let mut glut = Glut::create_window(
        "gouraud_triangle",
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
    eprintln!("gouraud_triangle: {e}");
    std::process::exit(1)
}
