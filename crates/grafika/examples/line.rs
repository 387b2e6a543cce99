//! A 5-pixel smooth-shaded line — slides 57–61: the course's program in Rust. glLineWidth(5) and
//! glShadeModel(GL_SMOOTH): the colour runs from the red end to the blue end.
//!
//! `cargo run --release --example line` opens its window (ESC closes it);
//! `GRAFIKA_OUTPUT=line.png cargo run --release --example line` writes its picture instead.
//! (The showcase and the comparison with Mesa's picture of the same program in C run this
//! file's `display` too: `grafika::exercises` includes it.)

use grafika::gl::{self, Context};
use grafika::glut::{Glut, GLUT_DEPTH, GLUT_RGB, GLUT_SINGLE};

/// Slides 57–61: a 5-pixel line from a red to a blue end, colours interpolated. (Slide 58's
/// `glClearColor(GL_COLOR_BUFFER_BIT)` is the course's slip for glClear.)
pub fn display(c: &mut Context) {
    c.matrix_mode(gl::PROJECTION);
    c.load_identity();
    c.glu_ortho_2d(0.0, 200.0, 0.0, 200.0);
    c.clear(gl::COLOR_BUFFER_BIT);
    c.line_width(5.0);
    c.shade_model(gl::SMOOTH);
    c.begin(gl::LINES);
    c.color3(1.0, 0.0, 0.0);
    c.vertex2(0.0, 0.0);
    c.color3(0.0, 0.0, 1.0);
    c.vertex2(200.0, 200.0);
    c.end();
    c.flush();
}

fn main() {
    let mut glut = Glut::create_window("line", GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH, 200, 200)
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
    eprintln!("line: {e}");
    std::process::exit(1)
}
