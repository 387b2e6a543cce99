//! Slide 110: a triangle with red, blue and green corners, colours interpolated (GL_SMOOTH).
//!
//! `GRAFIKA_OUTPUT=triangle.png cargo run --release --example gouraud_triangle`

use grafika::gl::consts as gl;
use grafika::glut::{Glut, GLUT_RGB, GLUT_SINGLE};

fn main() {
    let mut glut =
        Glut::create_window("gouraud", GLUT_SINGLE | GLUT_RGB, 200, 200).expect("a window");
    // init(): the clear colour and a 200 × 200 orthographic view.
    glut.gl.clear_color(1.0, 1.0, 1.0, 0.0);
    glut.gl.matrix_mode(gl::PROJECTION);
    glut.gl.load_identity();
    glut.gl.glu_ortho_2d(0.0, 200.0, 0.0, 200.0);
    glut.display_func(|g| {
        let gl_ = &mut g.gl;
        gl_.clear(gl::COLOR_BUFFER_BIT);
        gl_.shade_model(gl::SMOOTH);
        gl_.begin(gl::TRIANGLES);
        gl_.color3(1.0, 0.0, 0.0);
        gl_.vertex3(5.0, 5.0, 0.0);
        gl_.color3(0.0, 0.0, 1.0);
        gl_.vertex3(195.0, 5.0, 0.0);
        gl_.color3(0.0, 1.0, 0.0);
        gl_.vertex3(100.0, 195.0, 0.0);
        gl_.end();
        gl_.flush();
    });
    // A reshape that keeps init()'s projection (GLUT's default reshape sets only the viewport).
    glut.reshape_func(|g, w, h| g.gl.viewport(0, 0, w, h));
    if let Err(e) = glut.main_loop() {
        eprintln!("gouraud_triangle: {e}");
        std::process::exit(1);
    }
}
