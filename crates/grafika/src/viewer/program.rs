//! The viewer as a GLUT program: its callbacks, the frame drawn into the window's context, and
//! the scripted events delivered before the loop (headless: each followed by the redisplays it
//! causes).

use std::cell::RefCell;
use std::rc::Rc;

use crate::error::{Error, Result};
use crate::glut::{self, Event, Glut};

use super::{Frame, Viewer, STATUS_HEIGHT};

/// Draws `frame` into the window's context: the picture (copied in), then the status line over
/// its bottom rows (a GL rectangle and GLUT bitmap text).
fn draw(g: &mut Glut, frame: &Frame) {
    let (w, h) = (frame.image.width(), frame.image.height());
    let c = &mut g.gl;
    use crate::gl;
    c.viewport(0, 0, w as i32, h as i32);
    c.matrix_mode(gl::PROJECTION);
    c.load_identity();
    c.glu_ortho_2d(0.0, f64::from(w), 0.0, f64::from(h));
    c.matrix_mode(gl::MODELVIEW);
    c.load_identity();
    c.disable(gl::DEPTH_TEST);
    c.put_picture(&frame.image);
    c.color3(0.12, 0.12, 0.16);
    c.rect(0.0, 0.0, f64::from(w), f64::from(STATUS_HEIGHT));
    c.color3(1.0, 1.0, 1.0);
    c.raster_pos2d(4.0, 4.0);
    c.glut_bitmap_string(
        crate::text::GlutBitmapFont::Fixed8By13,
        frame.status.as_bytes(),
    );
}

/// Runs the viewer of `viewer` with the scripted `events` first: in a window, or headless
/// when `GRAFIKA_OUTPUT` names a PNG (then the last frame is written there). Lines the viewer
/// prints (picks, saves, screenshots) go to stdout.
pub fn run(viewer: Viewer, events: Vec<Event>) -> Result<()> {
    let (w, h) = viewer.size;
    let title = format!("grafika view: {}", viewer.shell.name);
    let mut g = Glut::create_window(&title, glut::GLUT_DOUBLE | glut::GLUT_RGB, w, h)?;
    let v = Rc::new(RefCell::new(viewer));
    let failure: Rc<RefCell<Option<Error>>> = Rc::new(RefCell::new(None));
    let fail = {
        let failure = failure.clone();
        move |g: &mut Glut, e: Error| {
            failure.borrow_mut().get_or_insert(e);
            g.leave_main_loop();
        }
    };
    {
        let v = v.clone();
        // (GLUT redisplays after a reshape by itself)
        g.reshape_func(move |_, w, h| {
            let mut v = v.borrow_mut();
            let size = (w.max(1) as u32, h.max(1) as u32);
            if size != v.size {
                v.size = size;
                v.changed();
            }
        });
    }
    {
        let v = v.clone();
        let fail = fail.clone();
        g.display_func(move |g| {
            // drawn from the viewer's own frame (no copy of the picture)
            let shown = {
                let mut vb = v.borrow_mut();
                vb.frame(true).map(|frame| {
                    draw(g, frame);
                    frame.coarse
                })
            };
            let coarse = match shown {
                Ok(coarse) => coarse,
                Err(e) => return fail(g, e),
            };
            g.swap_buffers();
            if coarse {
                // the full picture right after the coarse one is shown
                let v = v.clone();
                let fail = fail.clone();
                g.timer_func(
                    0,
                    move |g, _| {
                        let r = v.borrow_mut().frame(false).map(|_| ());
                        match r {
                            Ok(()) => g.post_redisplay(),
                            Err(e) => fail(g, e),
                        }
                    },
                    0,
                );
            }
        });
    }
    {
        let v = v.clone();
        let fail = fail.clone();
        g.keyboard_func(move |g, key, _, _| {
            if key == b'p' {
                let path = v.borrow_mut().next_screenshot();
                let mut shot = g.gl.front_buffer().clone();
                shot.make_opaque();
                match shot.write_png(&path) {
                    Ok(()) => println!("wrote {}", path.display()),
                    Err(e) => fail(g, e),
                }
                return;
            }
            let r = v.borrow_mut().key(key);
            match r {
                Ok((quit, line)) => {
                    if let Some(line) = line {
                        println!("{line}");
                    }
                    if quit {
                        g.leave_main_loop();
                    }
                    g.post_redisplay();
                }
                Err(e) => fail(g, e),
            }
        });
    }
    {
        let v = v.clone();
        let fail = fail.clone();
        g.special_func(move |g, key, _, _| {
            let r = v.borrow_mut().special(key);
            match r {
                Ok(()) => g.post_redisplay(),
                Err(e) => fail(g, e),
            }
        });
    }
    {
        let v = v.clone();
        g.mouse_func(move |g, button, state, x, y| {
            let line = v.borrow_mut().mouse(button, state, x, y);
            if let Some(line) = line {
                println!("{line}");
            }
            g.post_redisplay();
        });
    }
    {
        let v = v.clone();
        g.motion_func(move |g, x, y| {
            v.borrow_mut().motion(x, y);
            g.post_redisplay();
        });
    }
    let headless = glut::Headless::from_env();
    if headless.is_some() {
        // the first frame, as the window would show it before any input
        g.settle();
    }
    for e in events {
        if g.left_main_loop() {
            break;
        }
        g.deliver(e);
        if headless.is_some() {
            g.settle();
        }
    }
    if let Some(e) = failure.borrow_mut().take() {
        return Err(e);
    }
    match headless {
        Some(h) => {
            let image = g.settle();
            image.write_png(&h.output)?;
        }
        None => {
            if !g.left_main_loop() {
                g.main_loop()?;
            }
        }
    }
    if let Some(e) = failure.borrow_mut().take() {
        return Err(e);
    }
    Ok(())
}
