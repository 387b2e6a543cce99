use super::*;
use crate::glut::Event;
use crate::scene::examples;

fn whitted() -> Viewer {
    let scene = examples::by_name("whitted", None).unwrap();
    Viewer::new(
        scene,
        std::env::temp_dir().join("never-saved.json"),
        "t".into(),
    )
}

/// The bounding box (x0, y0, x1, y1 in window pixels from the top left) of the pixels whose
/// colour is `c` in `image`.
fn bbox_of(image: &Canvas, c: Rgba8) -> Option<(i32, i32, i32, i32)> {
    let (w, h) = (image.width() as i32, image.height() as i32);
    let mut b: Option<(i32, i32, i32, i32)> = None;
    for y in 0..h {
        for x in 0..w {
            if image.get(x, h - 1 - y) == Some(c) {
                b = Some(match b {
                    None => (x, y, x, y),
                    Some((a, bb, cc, d)) => (a.min(x), bb.min(y), cc.max(x), d.max(y)),
                });
            }
        }
    }
    b
}

/// A click on the mirror ball picks it (its name and structure path), an arrow key moves its
/// outline 16 pixels to the right, and the picture changes only where the ball was and is.
#[test]
fn a_click_picks_and_an_arrow_key_moves_only_the_picked_object() {
    let mut v = whitted();
    let line = v.click(320, 240);
    assert_eq!(
        line,
        "picked mirror ball: mirror ball (structure 0, element 5)"
    );
    let before = v.frame(false).unwrap().image.clone();
    let (x0, y0, x1, y1) = bbox_of(&before, OUTLINE).expect("the outline is drawn");
    assert!(x0 < 320 && 320 < x1 && y0 < 240 && 240 < y1);
    v.special(glut::GLUT_KEY_RIGHT).unwrap();
    let after = v.frame(false).unwrap().image.clone();
    let (a0, b0, a1, b1) = bbox_of(&after, OUTLINE).unwrap();
    // 16 pixels at the depth of the clicked point, its front: the outline, about the farther
    // centre, moves a little less (13.5 pixels).
    let shift = (a0 + a1 - x0 - x1) as f64 / 2.0;
    assert!((12.0..=16.0).contains(&shift), "moved {shift} pixels");
    assert!(((b0 + b1 - y0 - y1) as f64 / 2.0).abs() <= 1.0);
    let (w, h) = (before.width() as i32, before.height() as i32);
    for y in 0..h {
        for x in 0..w {
            let inside = x >= x0.min(a0) - 1
                && x <= x1.max(a1) + 1
                && y >= y0.min(b0) - 1
                && y <= y1.max(b1) + 1;
            if !inside {
                assert_eq!(
                    before.get(x, h - 1 - y),
                    after.get(x, h - 1 - y),
                    "({x}, {y}) changed, away from the ball"
                );
            }
        }
    }
    assert!(v
        .frame(false)
        .unwrap()
        .status
        .contains("picked mirror ball"));
    // A click on the sky picks nothing.
    assert_eq!(v.click(400, 20), "picked nothing at (400, 20)");
    assert!(v.picked().is_none());
    v.special(glut::GLUT_KEY_RIGHT).unwrap();
}

/// Each renderer key names its renderer on the status line; a renderer that cannot draw the
/// scene says why there and the viewer goes on.
#[test]
fn renderer_keys_switch_the_renderer_and_the_status_line_names_it() {
    let mut v = whitted();
    v.size = (80, 60);
    v.changed();
    let keys: [(u8, &str); 7] = [
        (b'1', "z-buffer"),
        (b'2', "depth-sort"),
        (b'3', "bsp"),
        (b'4', "warnock"),
        (b'5', "scanline"),
        (b'6', "ray-cast"),
        (b'7', "ray-trace"),
    ];
    for (key, name) in keys {
        v.key(key).unwrap();
        let status = v.frame(false).unwrap().status.clone();
        assert!(status.starts_with(&format!("{name} | ")), "{status}");
    }
    v.key(b'8').unwrap();
    let status = v.frame(false).unwrap().status.clone();
    assert!(
        status.starts_with("roberts: ") && status.contains("plane"),
        "{status}"
    );
    v.key(b'1').unwrap();
    for (k, name) in [(glut::GLUT_KEY_F2, "projected"), (glut::GLUT_KEY_F6, "map")] {
        v.special(k).unwrap();
        let status = v.frame(false).unwrap().status.clone();
        assert!(
            status.starts_with(&format!("z-buffer + {name} shadows | ")),
            "{status}"
        );
    }
    v.special(glut::GLUT_KEY_F1).unwrap();
    assert_eq!(
        v.renderer(),
        Renderer::Surfaces(visible::Algorithm::ZBuffer, None)
    );
    assert_eq!(v.key(b'q').unwrap(), (true, None));
    assert_eq!(v.key(27).unwrap(), (true, None));
}

/// The ray tracer's first frame is coarse: blocks of COARSE × COARSE pixels.
#[test]
fn the_ray_tracer_refines_progressively() {
    let mut v = whitted();
    v.size = (64, 48);
    v.key(b'7').unwrap();
    let coarse = v.frame(true).unwrap().clone();
    assert!(coarse.coarse && coarse.status.contains("coarse"));
    let img = &coarse.image;
    for y in 0..48 {
        for x in 0..64 {
            let top = 47 - y;
            let corner = ((x / 8) * 8, 47 - (top / 8) * 8);
            assert_eq!(img.get(x, y), img.get(corner.0, corner.1), "({x}, {y})");
        }
    }
    let full = v.frame(false).unwrap().clone();
    assert!(!full.coarse);
    assert_ne!(full.image.pixels(), coarse.image.pixels());
}

/// Orbit, pan and zoom move the camera as they say, and keep it looking at its point.
#[test]
fn orbit_pan_and_zoom() {
    let mut v = whitted();
    let c0 = v.shell.camera;
    let d0 = (c0.eye - c0.look_at).length();
    v.orbit(40, 0);
    let c1 = v.shell.camera;
    assert!(
        ((c1.eye - c1.look_at).length() - d0).abs() < 1e-9,
        "the distance stays"
    );
    // about the up direction: the height above the point stays, the rest turns by 20°
    let up = c0.up.normalized().unwrap();
    let (o0, o1) = (c0.eye - c0.look_at, c1.eye - c1.look_at);
    assert!((o0.dot(up) - o1.dot(up)).abs() < 1e-9);
    let (h0, h1) = (o0 - up * o0.dot(up), o1 - up * o1.dot(up));
    let turned = h0.normalized().unwrap().dot(h1.normalized().unwrap());
    assert!(
        (turned - 20f64.to_radians().cos()).abs() < 1e-9,
        "20° about up: {turned}"
    );
    v.pan(10, 0);
    let c2 = v.shell.camera;
    assert!(((c2.eye - c1.eye) - (c2.look_at - c1.look_at)).length() < 1e-12);
    v.zoom(1);
    let c3 = v.shell.camera;
    assert!(((c3.eye - c3.look_at).length() - 0.9 * d0).abs() < 1e-9);
    // A drag over many pixels cannot turn the view over the pole.
    v.orbit(0, 10_000);
    let c4 = v.shell.camera;
    let f = (c4.look_at - c4.eye).normalized().unwrap();
    assert!(f.dot(c4.up.normalized().unwrap()).abs() < 0.999);
}

/// Events files: every kind read; a garbage line, a bad number and a click outside the
/// window are errors naming the line.
#[test]
fn events_files_are_read_and_bad_lines_named() {
    let ev = parse_events(
        "# a comment\n\nclick 10 20\nkey Right\nkey 3\nkey F2\nkey Escape\nwheel -2\ndrag 0 0 16 0\npan 5 5 6 6\n",
        "e.txt",
        640,
        480,
    )
    .unwrap();
    assert_eq!(
        ev[0],
        Event::Mouse {
            button: glut::GLUT_LEFT_BUTTON,
            state: glut::GLUT_DOWN,
            x: 10,
            y: 20
        }
    );
    assert_eq!(
        ev[1],
        Event::Mouse {
            button: glut::GLUT_LEFT_BUTTON,
            state: glut::GLUT_UP,
            x: 10,
            y: 20
        }
    );
    assert_eq!(
        ev[2],
        Event::Special {
            key: glut::GLUT_KEY_RIGHT,
            x: 320,
            y: 240
        }
    );
    assert_eq!(
        ev[3],
        Event::Key {
            key: b'3',
            x: 320,
            y: 240
        }
    );
    assert_eq!(
        ev[4],
        Event::Special {
            key: glut::GLUT_KEY_F2,
            x: 320,
            y: 240
        }
    );
    assert_eq!(
        ev[5],
        Event::Key {
            key: 27,
            x: 320,
            y: 240
        }
    );
    assert_eq!(
        ev[6],
        Event::Wheel {
            direction: -1,
            x: 320,
            y: 240
        }
    );
    assert_eq!(ev[7], ev[6]);
    assert_eq!(
        ev[9],
        Event::Motion {
            dragging: true,
            x: 8,
            y: 0
        }
    );
    for (text, want) in [
        ("click 1 2\nclik 3 4\n", "e.txt:2: unknown event"),
        ("click 1\n", "e.txt:1: click takes 2 numbers"),
        ("\n\nclick 1 x\n", "e.txt:3: \"x\" is not a whole number"),
        (
            "click 640 10\n",
            "e.txt:1: (640, 10) is outside the 640 × 480 window",
        ),
        ("drag 0 0 -1 5\n", "outside"),
        ("key Hyper\n", "e.txt:1: unknown key"),
        ("wheel 100000\n", "at most 100"),
        ("\u{0}\u{1}garbage\n", "e.txt:1: unknown event"),
    ] {
        let e = parse_events(text, "e.txt", 640, 480)
            .unwrap_err()
            .to_string();
        assert!(e.contains(want), "{text:?}: {e}");
    }
}

/// The scene the viewer saves reads back as the scene it shows, the moved object moved.
#[test]
fn saving_writes_the_edited_scene() {
    let dir = std::env::temp_dir().join(format!("grafika-viewer-save-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("saved.json");
    let scene = examples::by_name("whitted", None).unwrap();
    let mut v = Viewer::new(scene.clone(), path.clone(), "t".into());
    v.click(320, 240);
    v.special(glut::GLUT_KEY_UP).unwrap();
    assert_eq!(
        v.key(b's').unwrap().1.unwrap(),
        format!("saved {}", path.display())
    );
    let back = Scene::load(&path).unwrap();
    assert_eq!(back.objects.len(), scene.objects.len());
    assert_eq!(back.camera, scene.camera);
    let moved = |s: &Scene| {
        s.objects
            .iter()
            .find(|o| o.name.as_deref() == Some("mirror ball"))
            .map(|o| match &o.kind {
                crate::scene::ObjectKind::Sphere { center, .. } => *center,
                _ => panic!("a sphere"),
            })
            .unwrap()
    };
    assert!(moved(&back).y > moved(&scene).y, "moved up");
    assert_eq!(back.objects[0], scene.objects[0], "the others as they were");
    std::fs::remove_dir_all(&dir).unwrap();
}
