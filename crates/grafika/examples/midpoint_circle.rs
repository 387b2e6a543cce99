//! The midpoint circle through OpenGL — slide 78: the course's program in Rust. The pixels the
//! midpoint algorithm chooses for a circle of radius 80, sent to OpenGL as GL_POINTS.
//!
//! `cargo run --release --example midpoint_circle` opens its window (ESC closes it);
//! `GRAFIKA_OUTPUT=midpoint_circle.png cargo run --release --example midpoint_circle` writes its picture instead.
//! (The showcase and the comparison with Mesa's picture of the same program in C run this
//! file's `display` too: `grafika::exercises` includes it.)

use grafika::gl::{self, Context};
use grafika::glut::{Glut, GLUT_DEPTH, GLUT_RGB, GLUT_SINGLE};

/// Slide 78: a circle of radius 80 about (100, 100), its pixels chosen by the midpoint algorithm
/// (slides 70–74, [`grafika::raster::circle`]) and drawn as GL_POINTS.
pub fn display(c: &mut Context) {
    use grafika::raster::circle::{circle, Algorithm};
    c.clear_color(1.0, 1.0, 1.0, 0.0);
    c.matrix_mode(gl::PROJECTION);
    c.load_identity();
    c.glu_ortho_2d(0.0, 200.0, 0.0, 200.0);
    c.clear(gl::COLOR_BUFFER_BIT);
    c.color3(0.0, 0.0, 0.0);
    c.begin(gl::POINTS);
    for p in circle(Algorithm::Midpoint, (100, 100), 80).expect("radius 80 fits") {
        c.vertex2(f64::from(p.x), f64::from(p.y));
    }
    c.end();
    c.flush();
}

fn main() {
    let mut glut = Glut::create_window(
        "midpoint_circle",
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
    eprintln!("midpoint_circle: {e}");
    std::process::exit(1)
}
