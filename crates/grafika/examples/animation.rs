//! A double-buffered animation — slides 230–233: the course's program in Rust. A smooth-shaded
//! square turns 5° per 40 ms timer tick, drawn between glPushMatrix and glPopMatrix and presented
//! by glutSwapBuffers; reshape keeps it square.
//!
//! `cargo run --release --example animation` opens its window (ESC closes it);
//! `GRAFIKA_FRAMES=10 GRAFIKA_OUTPUT=frame%d.png cargo run --release --example animation` writes
//! its first ten frames instead (in virtual time: the timers do not wait). (The showcase and the
//! comparison with Mesa's picture of frame 10 run this file's `setup` too: `grafika::exercises`
//! includes it.)

use std::cell::Cell;
use std::rc::Rc;

use grafika::gl::{self, Context};
use grafika::glut::{Glut, GLUT_DOUBLE, GLUT_RGB};

/// main()'s work between glutCreateWindow and glutMainLoop: the reshape, display and timer
/// callbacks. The timer turns the square by 5°, asks for a redisplay and arms itself again.
pub fn setup(g: &mut Glut) {
    let angle = Rc::new(Cell::new(0.0f64));
    g.reshape_func(|g, w, h| {
        let c = &mut g.gl;
        c.viewport(0, 0, w, h);
        c.matrix_mode(gl::PROJECTION);
        c.load_identity();
        let (w, h) = (f64::from(w.max(1)), f64::from(h.max(1)));
        if w >= h {
            c.glu_ortho_2d(-100.0 * w / h, 100.0 * w / h, -100.0, 100.0);
        } else {
            c.glu_ortho_2d(-100.0, 100.0, -100.0 * h / w, 100.0 * h / w);
        }
        c.matrix_mode(gl::MODELVIEW);
        c.load_identity();
    });
    let shown = angle.clone();
    g.display_func(move |g| {
        frame(&mut g.gl, shown.get());
        g.swap_buffers();
    });
    fn tick(g: &mut Glut, angle: Rc<Cell<f64>>) {
        angle.set((angle.get() + 5.0) % 360.0);
        g.post_redisplay();
        g.timer_func(40, move |g, _| tick(g, angle.clone()), 0);
    }
    g.timer_func(40, move |g, _| tick(g, angle.clone()), 0);
}

/// The display at `angle` degrees (without the buffer swap).
pub fn frame(c: &mut Context, angle: f64) {
    c.clear_color(0.1, 0.1, 0.2, 0.0);
    c.clear(gl::COLOR_BUFFER_BIT);
    c.shade_model(gl::SMOOTH);
    c.push_matrix();
    c.rotate(angle, 0.0, 0.0, 1.0);
    c.begin(gl::QUADS);
    for (x, y, rgb) in [
        (-60.0, -60.0, [1.0, 0.2, 0.2]),
        (60.0, -60.0, [0.2, 1.0, 0.2]),
        (60.0, 60.0, [0.2, 0.3, 1.0]),
        (-60.0, 60.0, [1.0, 1.0, 0.2]),
    ] {
        c.color3(rgb[0], rgb[1], rgb[2]);
        c.vertex2(x, y);
    }
    c.end();
    c.pop_matrix();
}

fn main() {
    let mut glut = Glut::create_window("animation", GLUT_DOUBLE | GLUT_RGB, 240, 200)
        .unwrap_or_else(|e| fail(e));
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
    eprintln!("animation: {e}");
    std::process::exit(1)
}
