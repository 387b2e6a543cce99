//! The course's OpenGL exercises, as the slides write them, on a [`Context`]: each function is
//! the exercise's `init` and `display` for a window of its size. The examples
//! (`cargo run --example NAME`), the showcase plates and the Mesa comparisons all run these, so
//! the picture a student sees is the one that is tested.

use crate::gl::{consts as gl, Context};

/// An exercise: its name, window size, slides, and drawing.
#[derive(Clone, Copy, Debug)]
pub struct Exercise {
    /// The example's name.
    pub name: &'static str,
    /// Window width and height.
    pub size: (u32, u32),
    /// The slides it comes from.
    pub slides: &'static str,
    /// init() and display() on a fresh context of `size`.
    pub draw: fn(&mut Context),
}

/// The exercises written so far.
pub const EXERCISES: &[Exercise] = &[
    Exercise {
        name: "three_points",
        size: (100, 100),
        slides: "27–43",
        draw: three_points,
    },
    Exercise {
        name: "line",
        size: (200, 200),
        slides: "57–61",
        draw: line,
    },
    Exercise {
        name: "gouraud_triangle",
        size: (200, 200),
        slides: "110",
        draw: gouraud_triangle,
    },
    Exercise {
        name: "polygon",
        size: (200, 200),
        slides: "111",
        draw: polygon,
    },
];

/// Slides 32–37: a red point at (10, 10), a green one at (50, 10), a blue one at (30, 80) in a
/// 100 × 100 window.
pub fn three_points(c: &mut Context) {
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

/// Slides 57–61: a 5-pixel line from a red to a blue end, colours interpolated. (Slide 58's
/// `glClearColor(GL_COLOR_BUFFER_BIT)` is the course's slip for glClear.)
pub fn line(c: &mut Context) {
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

/// Slide 110: a triangle with red, blue and green corners, smooth-shaded.
pub fn gouraud_triangle(c: &mut Context) {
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

/// Slide 111: a GL_POLYGON with five vertices.
pub fn polygon(c: &mut Context) {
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

/// Runs an exercise by name as a GLUT program: headless with `GRAFIKA_OUTPUT`, an error
/// otherwise (real windows are not written yet).
pub fn run(name: &str) -> crate::Result<()> {
    let ex = EXERCISES
        .iter()
        .find(|e| e.name == name)
        .ok_or_else(|| crate::Error::Invalid {
            what: "exercise",
            detail: format!("no exercise named {name}"),
        })?;
    let mut glut = crate::glut::Glut::create_window(
        ex.name,
        crate::glut::GLUT_SINGLE | crate::glut::GLUT_RGB,
        ex.size.0,
        ex.size.1,
    )?;
    let draw = ex.draw;
    glut.display_func(move |g| draw(&mut g.gl));
    glut.main_loop().map(|_| ())
}

/// The exercise's picture, drawn on a fresh context.
pub fn render(ex: &Exercise) -> crate::Result<crate::Canvas> {
    let mut c = Context::new(ex.size.0, ex.size.1)?;
    (ex.draw)(&mut c);
    Ok(c.framebuffer().color.clone())
}
