use super::*;
use crate::gl::consts as gl;

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("grafika-glut-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn a_single_buffered_program_writes_its_first_flush() {
    let dir = scratch("single");
    let mut g = Glut::offscreen("t", GLUT_SINGLE | GLUT_RGB, 40, 30).unwrap();
    g.reshape_func(|g, w, h| {
        g.gl.viewport(0, 0, w, h);
        g.gl.matrix_mode(gl::PROJECTION);
        g.gl.load_identity();
        g.gl.glu_ortho_2d(0.0, f64::from(w), 0.0, f64::from(h));
    });
    g.display_func(|g| {
        g.gl.clear_color(1.0, 1.0, 1.0, 1.0);
        g.gl.clear(gl::COLOR_BUFFER_BIT);
        g.gl.color3(1.0, 0.0, 0.0);
        g.gl.rect(5.0, 5.0, 15.0, 10.0);
        g.gl.flush();
    });
    let h = Headless {
        output: dir.join("out.png"),
        frames: 1,
    };
    assert_eq!(g.main_loop_headless(&h).unwrap(), 1);
    let png = crate::Canvas::read_png(dir.join("out.png")).unwrap();
    assert_eq!((png.width(), png.height()), (40, 30));
    assert_eq!(png.get(7, 7), Some(crate::Rgba8::rgb(255, 0, 0)));
    assert_eq!(png.get(20, 20), Some(crate::Rgba8::rgb(255, 255, 255)));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_png_has_alpha_only_with_glut_alpha() {
    let dir = scratch("alpha");
    for (mode, alpha) in [(GLUT_RGB, 255), (GLUT_RGBA | GLUT_ALPHA, 51)] {
        let mut g = Glut::offscreen("t", mode, 4, 4).unwrap();
        g.display_func(|g| {
            g.gl.clear_color(0.0, 1.0, 0.0, 0.2);
            g.gl.clear(gl::COLOR_BUFFER_BIT);
            g.gl.flush();
        });
        let h = Headless {
            output: dir.join("out.png"),
            frames: 1,
        };
        g.main_loop_headless(&h).unwrap();
        let png = crate::Canvas::read_png(dir.join("out.png")).unwrap();
        assert_eq!(png.get(1, 1), Some(crate::Rgba8::new(0, 255, 0, alpha)));
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn timers_run_in_virtual_time_and_frames_are_numbered() {
    let dir = scratch("timer");
    let mut g = Glut::offscreen("t", GLUT_DOUBLE | GLUT_RGB, 8, 8).unwrap();
    fn tick(g: &mut Glut, v: i32) {
        g.post_redisplay();
        g.timer_func(40, tick, v + 1);
    }
    g.display_func(|g| {
        let t = g.get(GLUT_ELAPSED_TIME) as f32 / 400.0;
        g.gl.clear_color(t.min(1.0), 0.0, 0.0, 1.0);
        g.gl.clear(gl::COLOR_BUFFER_BIT);
        g.swap_buffers();
    });
    g.timer_func(40, tick, 0);
    let h = Headless {
        output: dir.join("f%d.png"),
        frames: 4,
    };
    let start = std::time::Instant::now();
    assert_eq!(g.main_loop_headless(&h).unwrap(), 4);
    assert!(
        start.elapsed().as_millis() < 100,
        "virtual time does not wait"
    );
    assert_eq!(g.get(GLUT_ELAPSED_TIME), 120);
    for k in 1..=4 {
        assert!(dir.join(format!("f{k}.png")).exists());
    }
    let last = crate::Canvas::read_png(dir.join("f4.png")).unwrap();
    assert_eq!(
        last.get(0, 0).unwrap().r,
        (120.0f32 / 400.0 * 255.0 + 0.5) as u8
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_program_with_nothing_left_to_do_ends() {
    let dir = scratch("idle");
    let mut g = Glut::offscreen("t", GLUT_DOUBLE, 4, 4).unwrap();
    g.display_func(|g| g.swap_buffers());
    let h = Headless {
        output: dir.join("o.png"),
        frames: 5,
    };
    assert_eq!(g.main_loop_headless(&h).unwrap(), 1);
    assert!(dir.join("o.png").exists());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn reshape_window_resizes_and_reshapes_before_the_next_display() {
    use std::cell::RefCell;
    use std::rc::Rc;
    let seen = Rc::new(RefCell::new(Vec::new()));
    let mut g = Glut::offscreen("t", GLUT_DOUBLE | GLUT_DEPTH | GLUT_STENCIL, 8, 6).unwrap();
    let s = seen.clone();
    g.reshape_func(move |g, w, h| {
        s.borrow_mut().push((w, h));
        g.gl.viewport(0, 0, w, h);
    });
    g.display_func(|g| {
        if g.get(GLUT_WINDOW_WIDTH) == 8 {
            g.reshape_window(20, 10);
            g.post_redisplay();
        }
        g.swap_buffers();
    });
    let frame = g.render_frame(2);
    assert_eq!((frame.width(), frame.height()), (20, 10));
    assert_eq!(*seen.borrow(), [(8, 6), (20, 10)]);
    assert_eq!(g.get(GLUT_INIT_WINDOW_WIDTH), 8);
    assert_eq!(g.get(GLUT_WINDOW_DOUBLEBUFFER), 1);
    assert_eq!(g.get(GLUT_WINDOW_DEPTH_SIZE), 24);
    assert_eq!(g.get(GLUT_WINDOW_STENCIL_SIZE), 8);
    assert_eq!(g.get(GLUT_WINDOW_ALPHA_SIZE), 0);
    assert_eq!(g.gl.get_integerv(gl::VIEWPORT), [0, 0, 20, 10]);
}

#[test]
fn input_callbacks_receive_glut_s_arguments() {
    use std::cell::RefCell;
    use std::rc::Rc;
    let log = Rc::new(RefCell::new(Vec::<String>::new()));
    let mut g = Glut::offscreen("t", GLUT_SINGLE, 4, 4).unwrap();
    let l = log.clone();
    g.keyboard_func(move |_, k, x, y| l.borrow_mut().push(format!("key {k} {x} {y}")));
    let l = log.clone();
    g.special_func(move |_, k, x, y| l.borrow_mut().push(format!("special {k} {x} {y}")));
    let l = log.clone();
    g.mouse_func(move |_, b, s, x, y| l.borrow_mut().push(format!("mouse {b} {s} {x} {y}")));
    let l = log.clone();
    g.motion_func(move |_, x, y| l.borrow_mut().push(format!("motion {x} {y}")));
    let l = log.clone();
    g.passive_motion_func(move |_, x, y| l.borrow_mut().push(format!("passive {x} {y}")));
    g.key_down(27, 1, 2);
    g.special_down(GLUT_KEY_UP, 3, 4);
    g.mouse_button(GLUT_LEFT_BUTTON, GLUT_DOWN, 5, 6);
    g.mouse_moved(true, 7, 8);
    g.mouse_moved(false, 9, 10);
    assert_eq!(
        *log.borrow(),
        [
            "key 27 1 2",
            "special 101 3 4",
            "mouse 0 0 5 6",
            "motion 7 8",
            "passive 9 10"
        ]
    );
    g.init_window_position(30, 40);
    assert_eq!((g.get(GLUT_INIT_WINDOW_X), g.get(GLUT_WINDOW_Y)), (30, 40));
}

/// freeglut's further callbacks, headless: the window is shown after its first reshape
/// (glutVisibilityFunc and glutWindowStatusFunc each take the other's place), hiding and
/// iconifying tell them, glutPositionWindow tells glutPositionFunc's, the wheel goes to
/// glutMouseWheelFunc's or else to buttons 3 and 4, and glutMainLoopEvent never runs the idle
/// callback.
#[test]
fn freeglut_callbacks_headless() {
    use std::cell::RefCell;
    use std::rc::Rc;
    let log = Rc::new(RefCell::new(Vec::<String>::new()));
    let mut g = Glut::offscreen("t", GLUT_DOUBLE, 20, 10).unwrap();
    let l = log.clone();
    g.reshape_func(move |_, w, h| l.borrow_mut().push(format!("reshape {w} {h}")));
    let l = log.clone();
    g.window_status_func(move |_, s| l.borrow_mut().push(format!("status {s}")));
    let l = log.clone();
    g.visibility_func(move |_, v| l.borrow_mut().push(format!("visibility {v}")));
    let l = log.clone();
    g.display_func(move |g| {
        l.borrow_mut().push("display".into());
        g.swap_buffers();
    });
    let l = log.clone();
    g.idle_func(move |_| l.borrow_mut().push("idle".into()));
    let l = log.clone();
    g.position_func(move |_, x, y| l.borrow_mut().push(format!("position {x} {y}")));
    let l = log.clone();
    g.mouse_func(move |_, b, s, _, _| l.borrow_mut().push(format!("button {b} {s}")));
    for _ in 0..3 {
        assert!(!g.main_loop_event(None).unwrap());
    }
    g.iconify_window();
    g.show_window(true);
    g.position_window(5, 6);
    assert_eq!((g.get(GLUT_WINDOW_X), g.get(GLUT_WINDOW_Y)), (5, 6));
    g.wheel(1, 0, 0);
    let l = log.clone();
    g.mouse_wheel_func(move |_, w, d, _, _| l.borrow_mut().push(format!("wheel {w} {d}")));
    g.wheel(-1, 0, 0);
    g.full_screen_toggle();
    g.full_screen_toggle();
    g.set_cursor(GLUT_CURSOR_CROSSHAIR);
    assert_eq!(g.get(GLUT_WINDOW_CURSOR), GLUT_CURSOR_CROSSHAIR);
    assert_eq!(
        *log.borrow(),
        [
            "reshape 20 10",
            "visibility 1",
            "display",
            "visibility 0",
            "visibility 1",
            "position 5 6",
            "button 3 0",
            "button 3 1",
            "wheel 0 -1",
        ]
    );
    assert_eq!(device_get(GLUT_NUM_MOUSE_BUTTONS, false, 0), 3);
    assert_eq!(layer_get(GLUT_OVERLAY_POSSIBLE), 0);
}
