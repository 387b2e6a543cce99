//! The course's OpenGL exercises, as the slides write them, on a [`Context`]: each function is
//! the exercise's `init` and `display` for a window of its size. The examples
//! (`cargo run --example NAME`), the showcase plates and the Mesa comparisons all run these, so
//! the picture a student sees is the one that is tested.

use crate::gl::{consts as gl, Context};
use crate::glut::{Glut, GLUT_DEPTH, GLUT_DOUBLE, GLUT_RGB, GLUT_SINGLE};
use std::cell::Cell;
use std::rc::Rc;

/// An exercise: its name, window size, slides, and drawing.
#[derive(Clone, Copy, Debug)]
pub struct Exercise {
    /// The example's name.
    pub name: &'static str,
    /// Window width and height.
    pub size: (u32, u32),
    /// The slides it comes from.
    pub slides: &'static str,
    /// A short title.
    pub title: &'static str,
    /// What the picture shows.
    pub caption: &'static str,
    /// The program.
    pub program: Program,
}

/// How an exercise runs.
#[derive(Clone, Copy, Debug)]
pub enum Program {
    /// A still picture: init() and display() on a fresh single-buffered context of the
    /// exercise's size, ending in glFlush.
    Still(fn(&mut Context)),
    /// A GLUT program: `setup` registers its callbacks on a window of display `mode`; its
    /// picture is presented frame `frame`.
    Glut {
        /// glutInitDisplayMode.
        mode: u32,
        /// main()'s work between glutCreateWindow and glutMainLoop.
        setup: fn(&mut Glut),
        /// The frame the showcase and the tests look at.
        frame: u64,
    },
}

/// The exercises written so far.
pub const EXERCISES: &[Exercise] = &[
    Exercise {
        name: "three_points",
        size: (100, 100),
        slides: "27–43",
        title: "Three points",
        caption: "glBegin(GL_POINTS) with a colour per point in a 100 × 100 window set up by gluOrtho2D: the course's first OpenGL program.",
        program: Program::Still(three_points),
    },
    Exercise {
        name: "line",
        size: (200, 200),
        slides: "57–61",
        title: "A 5-pixel smooth-shaded line",
        caption: "glLineWidth(5) and glShadeModel(GL_SMOOTH): the colour runs from the red end to the blue end.",
        program: Program::Still(line),
    },
    Exercise {
        name: "gouraud_triangle",
        size: (200, 200),
        slides: "110",
        title: "The Gouraud-shaded triangle",
        caption: "One GL_TRIANGLES triangle with red, blue and green corners, colours interpolated across it.",
        program: Program::Still(gouraud_triangle),
    },
    Exercise {
        name: "polygon",
        size: (200, 200),
        slides: "111",
        title: "GL_POLYGON",
        caption: "A five-vertex convex polygon in the default white.",
        program: Program::Still(polygon),
    },
    Exercise {
        name: "midpoint_circle",
        size: (200, 200),
        slides: "78",
        title: "The midpoint circle through OpenGL",
        caption: "The pixels the midpoint algorithm chooses for a circle of radius 80, sent to OpenGL as GL_POINTS.",
        program: Program::Still(midpoint_circle),
    },
    Exercise {
        name: "stippled_pentagon",
        size: (200, 200),
        slides: "149",
        title: "The stippled pentagon in OpenGL",
        caption: "A regular pentagon of 2-pixel lines, each side with its own glLineStipple (factor, pattern): (1, 0x0101), (1, 0x00FF), (1, 0x1C47), (2, 0x3F07), (3, 0xAAAA).",
        program: Program::Still(stippled_pentagon),
    },
    Exercise {
        name: "die",
        size: (200, 200),
        slides: "229",
        title: "A die in perspective",
        caption: "A die of GL_QUADS faces, each in its own colour, with pips as small polygons, seen through gluPerspective and gluLookAt with the depth test on.",
        program: Program::Still(die),
    },
    Exercise {
        name: "lit_die",
        size: (200, 200),
        slides: "378",
        title: "The lit die",
        caption: "The same die lit by one directional light, its faces in their own colours through glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE).",
        program: Program::Still(lit_die),
    },
    Exercise {
        name: "animation",
        size: (240, 200),
        slides: "230–233",
        title: "A double-buffered animation",
        caption: "A smooth-shaded square turning 5° per 40 ms timer tick, drawn between glPushMatrix and glPopMatrix and presented by glutSwapBuffers; reshape keeps it square. This is frame 10 (45°), in virtual time.",
        program: Program::Glut {
            mode: GLUT_DOUBLE | GLUT_RGB,
            setup: animation,
            frame: 10,
        },
    },
    Exercise {
        name: "rainbow",
        size: (200, 200),
        slides: "447",
        title: "A rainbow",
        caption: "Twelve smooth-shaded GL_QUAD_STRIP rings with vertex colours converted from HSV, hue running from red outside to violet inside.",
        program: Program::Still(rainbow),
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

/// Slide 78: a circle of radius 80 about (100, 100), its pixels chosen by the midpoint algorithm
/// (slides 70–74, [`crate::raster::circle`]) and drawn as GL_POINTS.
pub fn midpoint_circle(c: &mut Context) {
    use crate::raster::circle::{circle, Algorithm};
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

/// The (factor, pattern) of each side of the stippled pentagon.
pub const PENTAGON_STIPPLES: [(i32, u16); 5] = [
    (1, 0x0101),
    (1, 0x00FF),
    (1, 0x1C47),
    (2, 0x3F07),
    (3, 0xAAAA),
];

/// Slide 149: a regular pentagon of radius 80, each side a 2-pixel line with its own
/// glLineStipple pattern.
pub fn stippled_pentagon(c: &mut Context) {
    c.clear_color(1.0, 1.0, 1.0, 0.0);
    c.matrix_mode(gl::PROJECTION);
    c.load_identity();
    c.glu_ortho_2d(0.0, 200.0, 0.0, 200.0);
    c.clear(gl::COLOR_BUFFER_BIT);
    c.color3(0.0, 0.0, 0.0);
    c.line_width(2.0);
    c.enable(gl::LINE_STIPPLE);
    let corner = |i: usize| {
        let a = std::f64::consts::FRAC_PI_2 + 2.0 * std::f64::consts::PI * i as f64 / 5.0;
        (100.0 + 80.0 * a.cos(), 100.0 + 80.0 * a.sin())
    };
    for (i, &(factor, pattern)) in PENTAGON_STIPPLES.iter().enumerate() {
        c.line_stipple(factor, pattern);
        let ((x0, y0), (x1, y1)) = (corner(i), corner(i + 1));
        c.begin(gl::LINES);
        c.vertex2(x0, y0);
        c.vertex2(x1, y1);
        c.end();
    }
    c.disable(gl::LINE_STIPPLE);
    c.flush();
}

/// A face of the die: outward normal, the two axes spanning the face, its number of pips and
/// its colour.
type DieFace = ([f64; 3], [f64; 3], [f64; 3], u32, [f32; 3]);

/// The die's faces. Opposite faces add up to seven.
const DIE_FACES: [DieFace; 6] = [
    (
        [0.0, 0.0, 1.0],
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        1,
        [0.95, 0.3, 0.25],
    ),
    (
        [0.0, 0.0, -1.0],
        [-1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        6,
        [0.3, 0.75, 0.95],
    ),
    (
        [1.0, 0.0, 0.0],
        [0.0, 0.0, -1.0],
        [0.0, 1.0, 0.0],
        2,
        [0.95, 0.85, 0.3],
    ),
    (
        [-1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0],
        [0.0, 1.0, 0.0],
        5,
        [0.55, 0.35, 0.85],
    ),
    (
        [0.0, 1.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.0, 0.0, -1.0],
        3,
        [0.35, 0.85, 0.4],
    ),
    (
        [0.0, -1.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0],
        4,
        [0.95, 0.6, 0.2],
    ),
];

/// Where the pips of a face showing `n` sit, in the face's axes (units of the half side).
fn pips(n: u32) -> &'static [(f64, f64)] {
    const D: f64 = 0.5;
    match n {
        1 => &[(0.0, 0.0)],
        2 => &[(-D, -D), (D, D)],
        3 => &[(-D, -D), (0.0, 0.0), (D, D)],
        4 => &[(-D, -D), (D, -D), (-D, D), (D, D)],
        5 => &[(-D, -D), (D, -D), (0.0, 0.0), (-D, D), (D, D)],
        _ => &[(-D, -D), (D, -D), (-D, 0.0), (D, 0.0), (-D, D), (D, D)],
    }
}

/// The die of side 2 about the origin: each face a GL_QUADS square in its colour with its normal,
/// the pips black 12-sided GL_POLYGONs lifted 0.01 off the face so the depth test keeps them in
/// front.
fn draw_die(c: &mut Context) {
    for (n, u, v, count, rgb) in DIE_FACES {
        let at = |s: f64, t: f64, lift: f64| {
            [0, 1, 2].map(|k| n[k] * (1.0 + lift) + u[k] * s + v[k] * t)
        };
        c.normal3(n[0], n[1], n[2]);
        c.color3(rgb[0], rgb[1], rgb[2]);
        c.begin(gl::QUADS);
        for (s, t) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
            let p = at(s, t, 0.0);
            c.vertex3(p[0], p[1], p[2]);
        }
        c.end();
        c.color3(0.1, 0.1, 0.1);
        for &(ps, pt) in pips(count) {
            c.begin(gl::POLYGON);
            for k in 0..12 {
                let a = 2.0 * std::f64::consts::PI * f64::from(k) / 12.0;
                let p = at(ps + 0.17 * a.cos(), pt + 0.17 * a.sin(), 0.01);
                c.vertex3(p[0], p[1], p[2]);
            }
            c.end();
        }
    }
}

/// The die's camera: a 30° perspective from (4, 3, 5) towards the centre.
fn die_view(c: &mut Context) {
    c.clear_color(1.0, 1.0, 1.0, 0.0);
    c.enable(gl::DEPTH_TEST);
    c.matrix_mode(gl::PROJECTION);
    c.load_identity();
    c.glu_perspective(30.0, 1.0, 1.0, 20.0);
    c.matrix_mode(gl::MODELVIEW);
    c.load_identity();
    c.glu_look_at(4.0, 3.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    c.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
}

/// Slide 229: a perspective picture of a die, unlit (each face flat in its own colour).
pub fn die(c: &mut Context) {
    die_view(c);
    draw_die(c);
    c.flush();
}

/// Slide 378: the die lit by one directional light from the upper right front, its faces in
/// their own colours through glColorMaterial (ambient and diffuse follow glColor).
pub fn lit_die(c: &mut Context) {
    die_view(c);
    c.enable(gl::LIGHTING);
    c.enable(gl::LIGHT0);
    c.light(gl::LIGHT0, gl::POSITION, [2.0, 5.0, 3.0, 0.0]);
    c.light_model(gl::LIGHT_MODEL_AMBIENT, [0.3, 0.3, 0.3, 1.0]);
    c.enable(gl::COLOR_MATERIAL);
    c.color_material(gl::FRONT, gl::AMBIENT_AND_DIFFUSE);
    draw_die(c);
    c.flush();
}

/// Slide 447: a rainbow — twelve smooth-shaded GL_QUAD_STRIP rings from red outside to violet
/// inside, each vertex's colour converted from HSV (slide 446) at full saturation and value.
pub fn rainbow(c: &mut Context) {
    use crate::color::{Hsv, Rgb};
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

/// Slides 230–233: a double-buffered animation. A smooth-shaded square turns 5° every 40 ms
/// (glutTimerFunc re-arming itself and glutPostRedisplay); display pushes the modelview matrix,
/// rotates by the global angle, draws and pops, then glutSwapBuffers; reshape keeps the square
/// square in any window shape.
pub fn animation(g: &mut Glut) {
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
        animation_frame(&mut g.gl, shown.get());
        g.swap_buffers();
    });
    fn tick(g: &mut Glut, angle: Rc<Cell<f64>>) {
        angle.set((angle.get() + 5.0) % 360.0);
        g.post_redisplay();
        g.timer_func(40, move |g, _| tick(g, angle.clone()), 0);
    }
    g.timer_func(40, move |g, _| tick(g, angle.clone()), 0);
}

/// The animation's display at `angle` degrees (without the buffer swap).
pub fn animation_frame(c: &mut Context, angle: f64) {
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

/// Runs an exercise by name as a GLUT program: headless with `GRAFIKA_OUTPUT`, in a real window
/// otherwise (ESC leaves it), an error naming `GRAFIKA_OUTPUT` with neither.
pub fn run(name: &str) -> crate::Result<()> {
    let ex = EXERCISES
        .iter()
        .find(|e| e.name == name)
        .ok_or_else(|| crate::Error::Invalid {
            what: "exercise",
            detail: format!("no exercise named {name}"),
        })?;
    window(ex, Glut::create_window)?.main_loop().map(|_| ())
}

/// The exercise's window (made by `open`: a real one or offscreen) with its callbacks
/// registered, ready for glutMainLoop; ESC leaves the main loop, as the course's programs do.
fn window(
    ex: &Exercise,
    open: fn(&str, u32, u32, u32) -> crate::Result<Glut>,
) -> crate::Result<Glut> {
    let (w, h) = ex.size;
    let mode = match ex.program {
        Program::Still(_) => GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH,
        Program::Glut { mode, .. } => mode,
    };
    let mut g = open(ex.name, mode, w, h)?;
    g.keyboard_func(|g, key, _, _| {
        if key == 27 {
            g.leave_main_loop();
        }
    });
    match ex.program {
        Program::Still(draw) => g.display_func(move |g| draw(&mut g.gl)),
        Program::Glut { setup, .. } => setup(&mut g),
    }
    Ok(g)
}

/// The exercise's picture as its window shows it (for a GLUT program, its frame `frame`).
pub fn render(ex: &Exercise) -> crate::Result<crate::Canvas> {
    let frame = match ex.program {
        Program::Still(_) => 1,
        Program::Glut { frame, .. } => frame,
    };
    Ok(window(ex, Glut::offscreen)?.render_frame(frame))
}
