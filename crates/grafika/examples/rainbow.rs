//! A rainbow — slide 447: the course's program in Rust. Twelve smooth-shaded GL_QUAD_STRIP rings
//! with vertex colours converted from HSV, hue running from red outside to violet inside.
//!
//! `cargo run --release --example rainbow` opens its window (ESC closes it);
//! `GRAFIKA_OUTPUT=rainbow.png cargo run --release --example rainbow` writes its picture instead.
//! (The showcase and the comparison with Mesa's picture of the same program in C run this
//! file's `display` too: `grafika::exercises` includes it.)

use grafika::gl::{self, Context};
use grafika::glut::{Glut, GLUT_DEPTH, GLUT_RGB, GLUT_SINGLE};

/// Slide 447: a rainbow — twelve smooth-shaded GL_QUAD_STRIP rings from red outside to violet
/// inside, each vertex's colour converted from HSV (slide 446) at full saturation and value.
pub fn display(c: &mut Context) {
    use grafika::color::{Hsv, Rgb};
    c.clear_color(0.55, 0.75, 0.95, 0.0);
    c.matrix_mode(gl::PROJECTION);
    c.load_identity();
    c.glu_ortho_2d(0.0, 200.0, 0.0, 200.0);
    c.clear(gl::COLOR_BUFFER_BIT);
    c.shade_model(gl::SMOOTH);
    const RINGS: u32 = 12;
    let (outer, inner) = (95.0, 55.0);
    let ring = |i: u32| {
        let t = f64::from(i) / f64::from(RINGS);
        let rgb = Rgb::from(Hsv {
            h: 270.0 * t,
            s: 1.0,
            v: 1.0,
        });
        (outer + (inner - outer) * t, rgb)
    };
    for i in 0..RINGS {
        let ((r0, c0), (r1, c1)) = (ring(i), ring(i + 1));
        c.begin(gl::QUAD_STRIP);
        for k in 0..=36 {
            let a = std::f64::consts::PI * f64::from(k) / 36.0;
            c.color3(c0.r as f32, c0.g as f32, c0.b as f32);
            c.vertex2(100.0 + r0 * a.cos(), 20.0 + r0 * a.sin());
            c.color3(c1.r as f32, c1.g as f32, c1.b as f32);
            c.vertex2(100.0 + r1 * a.cos(), 20.0 + r1 * a.sin());
        }
        c.end();
    }
    c.flush();
}

fn main() {
    let mut glut = Glut::create_window("rainbow", GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH, 200, 200)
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
    eprintln!("rainbow: {e}");
    std::process::exit(1)
}
