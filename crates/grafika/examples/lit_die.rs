//! The lit die — slide 378: the course's program in Rust. The same die lit by one directional
//! light, its faces in their own colours through glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE).
//!
//! `cargo run --release --example lit_die` opens its window (ESC closes it);
//! `GRAFIKA_OUTPUT=lit_die.png cargo run --release --example lit_die` writes its picture instead.
//! (The showcase and the comparison with Mesa's picture of the same program in C run this
//! file's `display` too: `grafika::exercises` includes it.)

use grafika::gl::{self, Context};
use grafika::glut::{Glut, GLUT_DEPTH, GLUT_RGB, GLUT_SINGLE};

/// The die itself: the previous exercise's.
#[path = "die.rs"]
#[allow(dead_code, clippy::duplicate_mod)]
mod die;

/// Slide 378: the die lit by one directional light from the upper right front, its faces in
/// their own colours through glColorMaterial (ambient and diffuse follow glColor).
pub fn display(c: &mut Context) {
    die::die_view(c);
    c.enable(gl::LIGHTING);
    c.enable(gl::LIGHT0);
    c.light(gl::LIGHT0, gl::POSITION, [2.0, 5.0, 3.0, 0.0]);
    c.light_model(gl::LIGHT_MODEL_AMBIENT, [0.3, 0.3, 0.3, 1.0]);
    c.enable(gl::COLOR_MATERIAL);
    c.color_material(gl::FRONT, gl::AMBIENT_AND_DIFFUSE);
    die::draw_die(c);
    c.flush();
}

fn main() {
    let mut glut = Glut::create_window("lit_die", GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH, 200, 200)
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
    eprintln!("lit_die: {e}");
    std::process::exit(1)
}
