//! The course's event-driven loop (slide 23) in GLUT: the initial screen, then wait for the
//! user's choice and act on it — a click selects one of three squares (by OpenGL's selection
//! mode: glRenderMode(GL_SELECT) with gluPickMatrix about the pointer), the arrow keys move the
//! selected square, the model changes and the picture is redrawn; `q` or ESC quits. The C
//! program tests/c/exercises/select_loop.c is the same, line for line.
//!
//! `cargo run --release --example select_loop` opens its window (it prints what is selected);
//! headless, `GRAFIKA_OUTPUT=select.png` writes the initial screen.

use std::cell::RefCell;
use std::rc::Rc;

use grafika::gl::{self, Context};
use grafika::glut::{Glut, GLUT_DOWN, GLUT_KEY_DOWN, GLUT_KEY_LEFT, GLUT_KEY_RIGHT, GLUT_KEY_UP};
use grafika::glut::{GLUT_LEFT_BUTTON, GLUT_RGB, GLUT_SINGLE};

/// The window's size.
pub const SIZE: (u32, u32) = (300, 200);

/// The user model: the squares (lower-left corner, colour, name) and the selected one.
#[derive(Clone, Debug, PartialEq)]
pub struct Model {
    /// Lower-left corners, in window pixels from the bottom left.
    pub corners: Vec<(f64, f64)>,
    /// The selected square.
    pub selected: Option<usize>,
    /// What the program printed, one line per choice.
    pub said: Vec<String>,
}

const SIDE: f64 = 60.0;
const COLORS: [[f32; 3]; 3] = [[0.91, 0.12, 0.12], [0.12, 0.81, 0.22], [0.22, 0.32, 0.92]];
const NAMES: [&str; 3] = ["red", "green", "blue"];

/// The initial screen: three squares in a row, none selected.
pub fn model() -> Model {
    Model {
        corners: vec![(30.0, 70.0), (120.0, 70.0), (210.0, 70.0)],
        selected: None,
        said: Vec::new(),
    }
}

/// The squares, each under its name (its index + 1) for selection mode.
fn squares(c: &mut Context, m: &Model) {
    for (k, &(x, y)) in m.corners.iter().enumerate() {
        c.load_name(k as u32 + 1);
        let [r, g, b] = COLORS[k];
        c.color3(r, g, b);
        c.rect(x, y, x + SIDE, y + SIDE);
    }
}

fn display(c: &mut Context, m: &Model) {
    c.clear(gl::COLOR_BUFFER_BIT);
    c.init_names();
    c.push_name(0);
    squares(c, m);
    if let Some(k) = m.selected {
        let (x, y) = m.corners[k];
        c.color3(1.0, 1.0, 1.0);
        c.line_width(3.0);
        c.begin(gl::LINE_LOOP);
        c.vertex2(x, y);
        c.vertex2(x + SIDE, y);
        c.vertex2(x + SIDE, y + SIDE);
        c.vertex2(x, y + SIDE);
        c.end();
        c.line_width(1.0);
    }
    c.flush();
}

/// The square under window pixel (x, y) (top-left origin, as GLUT gives it), by selection
/// mode: the squares drawn again through gluPickMatrix of 3 × 3 pixels about the pointer.
fn select(c: &mut Context, m: &Model, x: i32, y: i32) -> Option<usize> {
    let viewport = [0, 0, SIZE.0 as i32, SIZE.1 as i32];
    c.select_buffer(64);
    c.render_mode(gl::SELECT);
    c.init_names();
    c.push_name(0);
    c.matrix_mode(gl::PROJECTION);
    c.push_matrix();
    c.load_identity();
    c.glu_pick_matrix(f64::from(x), f64::from(viewport[3] - y), 3.0, 3.0, viewport);
    c.glu_ortho_2d(0.0, f64::from(SIZE.0), 0.0, f64::from(SIZE.1));
    squares(c, m);
    c.matrix_mode(gl::PROJECTION);
    c.pop_matrix();
    c.matrix_mode(gl::MODELVIEW);
    let hits = c.render_mode(gl::RENDER);
    // Each hit: the number of names, the depth range, the names; the last name drawn wins.
    let records = c.select_records().to_vec();
    let mut at = 0;
    let mut chosen = None;
    for _ in 0..hits.max(0) {
        let n = records[at] as usize;
        if n > 0 && records[at + 2 + n] > 0 {
            chosen = Some(records[at + 2 + n] as usize - 1);
        }
        at += 3 + n;
    }
    chosen
}

/// main()'s work between glutCreateWindow and glutMainLoop; the model it edits.
pub fn setup(g: &mut Glut) -> Rc<RefCell<Model>> {
    let m = Rc::new(RefCell::new(model()));
    let c = &mut g.gl;
    c.clear_color(0.15, 0.15, 0.2, 0.0);
    c.disable(gl::DITHER); // the same bytes on every implementation
    c.matrix_mode(gl::PROJECTION);
    c.load_identity();
    c.glu_ortho_2d(0.0, f64::from(SIZE.0), 0.0, f64::from(SIZE.1));
    c.matrix_mode(gl::MODELVIEW);
    let shown = m.clone();
    g.display_func(move |g| display(&mut g.gl, &shown.borrow()));
    let clicked = m.clone();
    g.mouse_func(move |g, button, state, x, y| {
        if button != GLUT_LEFT_BUTTON || state != GLUT_DOWN {
            return;
        }
        let mut m = clicked.borrow_mut();
        m.selected = select(&mut g.gl, &m, x, y);
        let line = match m.selected {
            Some(k) => format!("selected {}", NAMES[k]),
            None => "selected nothing".into(),
        };
        println!("{line}");
        m.said.push(line);
        g.post_redisplay();
    });
    let moved = m.clone();
    g.special_func(move |g, key, _, _| {
        let mut m = moved.borrow_mut();
        let Some(k) = m.selected else { return };
        let (dx, dy) = match key {
            GLUT_KEY_LEFT => (-10.0, 0.0),
            GLUT_KEY_RIGHT => (10.0, 0.0),
            GLUT_KEY_UP => (0.0, 10.0),
            GLUT_KEY_DOWN => (0.0, -10.0),
            _ => return,
        };
        m.corners[k].0 += dx;
        m.corners[k].1 += dy;
        g.post_redisplay();
    });
    g.keyboard_func(|g, key, _, _| {
        if key == b'q' || key == 27 {
            g.leave_main_loop();
        }
    });
    m
}

#[allow(dead_code)] // the tests include this file for `setup`
fn main() -> grafika::Result<()> {
    let mut g = Glut::create_window("select_loop", GLUT_SINGLE | GLUT_RGB, SIZE.0, SIZE.1)?;
    setup(&mut g);
    g.main_loop()?;
    Ok(())
}
