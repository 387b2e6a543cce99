//! The slide-23 event loop (examples/select_loop.rs) driven by events as the window system
//! delivers them: a click selects the square under it through GL selection mode, an arrow key
//! moves it, the picture follows the model, `q` leaves the loop.

#[path = "../examples/select_loop.rs"]
mod select_loop;

use grafika::glut::{self, Event, Glut};
use grafika::Rgba8;

fn at(c: &grafika::Canvas, x: i32, y_from_top: i32) -> Rgba8 {
    c.get(x, c.height() as i32 - 1 - y_from_top).unwrap()
}

fn click(g: &mut Glut, x: i32, y: i32) {
    for state in [glut::GLUT_DOWN, glut::GLUT_UP] {
        g.deliver(Event::Mouse {
            button: glut::GLUT_LEFT_BUTTON,
            state,
            x,
            y,
        });
    }
}

#[test]
fn a_click_selects_a_square_and_the_arrow_keys_move_it() {
    let (w, h) = select_loop::SIZE;
    let mut g = Glut::offscreen("select_loop", glut::GLUT_SINGLE | glut::GLUT_RGB, w, h).unwrap();
    let model = select_loop::setup(&mut g);
    let first = g.settle();
    let green = at(&first, 150, 100);
    assert!(green.g > 150 && green.r < 60, "{green:?}");
    let background = at(&first, 100, 100);
    // A click inside the green square (x 120–180, y 70–130 from the top) selects it.
    click(&mut g, 150, 100);
    assert_eq!(model.borrow().selected, Some(1));
    let picked = g.settle();
    assert_eq!(at(&picked, 120, 100), Rgba8::WHITE, "the outline");
    assert_eq!(at(&first, 120, 100), green);
    // Right: the square moves 10 pixels; the picture shows it where it now is.
    g.deliver(Event::Special {
        key: glut::GLUT_KEY_RIGHT,
        x: 0,
        y: 0,
    });
    assert_eq!(model.borrow().corners[1], (130.0, 70.0));
    let moved = g.settle();
    assert_eq!(at(&moved, 125, 100), background, "where it was");
    assert_eq!(at(&moved, 185, 100), green, "where it is");
    // A click on nothing selects nothing; the arrow keys then do nothing.
    click(&mut g, 10, 10);
    assert_eq!(model.borrow().selected, None);
    g.deliver(Event::Special {
        key: glut::GLUT_KEY_LEFT,
        x: 0,
        y: 0,
    });
    assert_eq!(model.borrow().corners[1], (130.0, 70.0));
    // The squares drawn again under the moved corner are found there.
    click(&mut g, 185, 100);
    assert_eq!(model.borrow().selected, Some(1));
    click(&mut g, 60, 100);
    assert_eq!(model.borrow().selected, Some(0));
    assert_eq!(
        model.borrow().said,
        [
            "selected green",
            "selected nothing",
            "selected green",
            "selected red"
        ]
    );
    g.deliver(Event::Key {
        key: b'q',
        x: 0,
        y: 0,
    });
    assert!(g.left_main_loop());
}
