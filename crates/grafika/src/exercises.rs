//! The course's OpenGL exercises. Each is a program in `crates/grafika/examples/` — the
//! course's program written in Rust, `cargo run --release --example NAME` — and this module
//! includes those files, so that the showcase plates and the comparisons with Mesa run the very
//! code a reader finds there: the picture a student sees is the one that is tested.

use crate::gl::Context;
use crate::glut::{Glut, GLUT_DEPTH, GLUT_DOUBLE, GLUT_RGB, GLUT_SINGLE, GLUT_STENCIL};

// The example programs, included (their `main` is the example's, unused here).
#[path = "../examples/animation.rs"]
#[allow(dead_code)]
mod animation;
#[path = "../examples/die.rs"]
#[allow(dead_code, clippy::duplicate_mod)]
mod die;
#[path = "../examples/gouraud_triangle.rs"]
#[allow(dead_code)]
mod gouraud_triangle;
#[path = "../examples/line.rs"]
#[allow(dead_code)]
mod line;
#[path = "../examples/lit_die.rs"]
#[allow(dead_code, clippy::duplicate_mod)]
mod lit_die;
#[path = "../examples/midpoint_circle.rs"]
#[allow(dead_code)]
mod midpoint_circle;
#[path = "../examples/polygon.rs"]
#[allow(dead_code)]
mod polygon;
#[path = "../examples/projected_shadow.rs"]
#[allow(dead_code, clippy::duplicate_mod)]
mod projected_shadow;
#[path = "../examples/rainbow.rs"]
#[allow(dead_code)]
mod rainbow;
#[path = "../examples/shadow_volume.rs"]
#[allow(dead_code)]
mod shadow_volume;
#[path = "../examples/stippled_pentagon.rs"]
#[allow(dead_code)]
mod stippled_pentagon;
#[path = "../examples/three_points.rs"]
#[allow(dead_code)]
mod three_points;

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
        program: Program::Still(three_points::display),
    },
    Exercise {
        name: "line",
        size: (200, 200),
        slides: "57–61",
        title: "A 5-pixel smooth-shaded line",
        caption: "glLineWidth(5) and glShadeModel(GL_SMOOTH): the colour runs from the red end to the blue end.",
        program: Program::Still(line::display),
    },
    Exercise {
        name: "gouraud_triangle",
        size: (200, 200),
        slides: "110",
        title: "The Gouraud-shaded triangle",
        caption: "One GL_TRIANGLES triangle with red, blue and green corners, colours interpolated across it.",
        program: Program::Still(gouraud_triangle::display),
    },
    Exercise {
        name: "polygon",
        size: (200, 200),
        slides: "111",
        title: "GL_POLYGON",
        caption: "A five-vertex convex polygon in the default white.",
        program: Program::Still(polygon::display),
    },
    Exercise {
        name: "midpoint_circle",
        size: (200, 200),
        slides: "78",
        title: "The midpoint circle through OpenGL",
        caption: "The pixels the midpoint algorithm chooses for a circle of radius 80, sent to OpenGL as GL_POINTS.",
        program: Program::Still(midpoint_circle::display),
    },
    Exercise {
        name: "stippled_pentagon",
        size: (200, 200),
        slides: "149",
        title: "The stippled pentagon in OpenGL",
        caption: "A regular pentagon of 2-pixel lines, each side with its own glLineStipple (factor, pattern): (1, 0x0101), (1, 0x00FF), (1, 0x1C47), (2, 0x3F07), (3, 0xAAAA).",
        program: Program::Still(stippled_pentagon::display),
    },
    Exercise {
        name: "die",
        size: (200, 200),
        slides: "229",
        title: "A die in perspective",
        caption: "A die of GL_QUADS faces, each in its own colour, with pips as small polygons, seen through gluPerspective and gluLookAt with the depth test on.",
        program: Program::Still(die::display),
    },
    Exercise {
        name: "lit_die",
        size: (200, 200),
        slides: "378",
        title: "The lit die",
        caption: "The same die lit by one directional light, its faces in their own colours through glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE).",
        program: Program::Still(lit_die::display),
    },
    Exercise {
        name: "animation",
        size: (240, 200),
        slides: "230–233",
        title: "A double-buffered animation",
        caption: "A smooth-shaded square turning 5° per 40 ms timer tick, drawn between glPushMatrix and glPopMatrix and presented by glutSwapBuffers; reshape keeps it square. This is frame 10 (45°), in virtual time.",
        program: Program::Glut {
            mode: GLUT_DOUBLE | GLUT_RGB,
            setup: animation::setup,
            frame: 10,
        },
    },
    Exercise {
        name: "rainbow",
        size: (200, 200),
        slides: "447",
        title: "A rainbow",
        caption: "Twelve smooth-shaded GL_QUAD_STRIP rings with vertex colours converted from HSV, hue running from red outside to violet inside.",
        program: Program::Still(rainbow::display),
    },
    Exercise {
        name: "projected_shadow",
        size: (200, 200),
        slides: "383–384",
        title: "Projected shadows",
        caption: "A slab over a ground of quads and a cube under it, one point light: each box squashed onto the ground by Blinn's shadow matrix through glMultMatrix, drawn half-transparent black where the stencil buffer marks the ground, clearing the mark so that no pixel darkens twice.",
        program: Program::Glut {
            mode: GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH | GLUT_STENCIL,
            setup: projected_shadow::setup,
            frame: 1,
        },
    },
    Exercise {
        name: "shadow_volume",
        size: (200, 200),
        slides: "396–397",
        title: "Shadow volumes with the stencil buffer",
        caption: "The same scene by ambient light; the boxes' silhouette edges extruded from the light, front faces adding 1 to the stencil and back faces taking 1 (z-pass); the scene lit again where the count is 0. The slab's shadow falls on the cube too.",
        program: Program::Glut {
            mode: GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH | GLUT_STENCIL,
            setup: shadow_volume::setup,
            frame: 1,
        },
    },
];

/// The shadow-volume exercise's volumes drawn as translucent geometry over its picture
/// (`examples/shadow_volume.rs`, `show_volumes`), for the showcase.
pub(crate) fn shadow_volumes_shown(c: &mut Context) {
    shadow_volume::show_volumes(c);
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

#[cfg(test)]
mod tests {
    /// Blinn's shadow matrix of the projected-shadow exercise puts each point on the plane, on
    /// the line from a point light through it — or along the direction of a light at infinity
    /// (w = 0: a parallel projection) — for a tilted plane.
    #[test]
    fn the_shadow_matrix_projects_onto_the_plane_from_the_light() {
        let plane = [0.3, 1.0, -0.2, 0.5];
        for light in [[-2.0f32, 6.0, 1.5, 1.0], [1.0, 2.0, 0.5, 0.0]] {
            let m = super::projected_shadow::shadow_matrix(plane, light);
            let l = light.map(f64::from);
            for p in [
                [0.5, 1.0, 0.2, 1.0],
                [2.0, 3.0, -1.0, 1.0],
                [-1.5, 0.4, 2.5, 1.0],
            ] {
                let q: Vec<f64> = (0..4)
                    .map(|r| (0..4).map(|c| m[c * 4 + r] * p[c]).sum())
                    .collect();
                let q: Vec<f64> = q.iter().map(|v| v / q[3]).collect();
                let on = plane[0] * q[0] + plane[1] * q[1] + plane[2] * q[2] + plane[3];
                assert!(on.abs() < 1e-9, "{light:?} {p:?}: {on}");
                // q − p along the light's ray through p.
                let d = if l[3] == 0.0 {
                    [l[0], l[1], l[2]]
                } else {
                    [p[0] - l[0], p[1] - l[1], p[2] - l[2]]
                };
                let e = [q[0] - p[0], q[1] - p[1], q[2] - p[2]];
                let cross = [
                    d[1] * e[2] - d[2] * e[1],
                    d[2] * e[0] - d[0] * e[2],
                    d[0] * e[1] - d[1] * e[0],
                ];
                assert!(cross.iter().all(|c| c.abs() < 1e-9), "{light:?} {p:?}");
            }
        }
    }
}
