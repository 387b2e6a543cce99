//! `grafika view`: the interactive viewer headless (`GRAFIKA_OUTPUT`, `--events`) and in a real
//! window on Xvfb driven by xdotool — the window shows what the headless run of the same events
//! writes (the status line's frame time aside), a click prints the picked object, an arrow key
//! moves it, each renderer key changes the status line, `p` writes the screenshot and ESC ends
//! the viewer with status 0. `cargo xtask test` installs Xvfb, xdotool and xwd.

mod common;

#[path = "../../grafika/tests/common/window.rs"]
mod window;

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use common::{scratch, stderr, stdout};
use grafika::canvas::Canvas;
use grafika::viewer::STATUS_HEIGHT;

const WHITTED: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenes/whitted.json");
const PICKED: &str = "picked mirror ball: mirror ball (structure 0, element 5)";

/// `grafika view WHITTED --events` with `events`, headless into `dir/NAME.png`: its output and
/// its picture.
fn headless(dir: &Path, name: &str, events: &str) -> (std::process::Output, PathBuf) {
    let ev = dir.join(format!("{name}.txt"));
    std::fs::write(&ev, events).unwrap();
    let png = dir.join(format!("{name}.png"));
    let o = Command::new(env!("CARGO_BIN_EXE_grafika"))
        .args(["view", WHITTED, "--events", ev.to_str().unwrap()])
        .env("GRAFIKA_OUTPUT", &png)
        .current_dir(dir)
        .output()
        .unwrap();
    (o, png)
}

fn picture(dir: &Path, name: &str, events: &str) -> Canvas {
    let (o, png) = headless(dir, name, events);
    assert!(o.status.success(), "{}", stderr(&o));
    Canvas::read_png(png).unwrap()
}

#[test]
fn headless_events_pick_move_and_write_the_last_frame() {
    let dir = scratch("view-headless");
    let (o, png) = headless(&dir, "pick", "click 320 240\nkey Right\n");
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(stdout(&o).trim(), PICKED);
    let moved = Canvas::read_png(&png).unwrap();
    assert_eq!((moved.width(), moved.height()), (800, 600));
    let still = picture(&dir, "still", "click 320 240\n");
    assert_ne!(moved.pixels(), still.pixels(), "the ball moved");
    // q ends the run early, with status 0: what follows it is not read
    let (o, _) = headless(&dir, "quit", "key q\nclick 320 240\n");
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(stdout(&o), "");
}

#[test]
fn bad_events_and_bad_scenes_are_errors_with_status_1() {
    let dir = scratch("view-bad");
    for (events, want) in [
        ("click 10 10\nflap 3\n", "bad.txt:2: unknown event"),
        (
            "click 900 20\n",
            "bad.txt:1: (900, 20) is outside the 800 × 600 window",
        ),
        ("key 1 2\n", "bad.txt:1: key takes one name"),
    ] {
        let (o, _) = headless(&dir, "bad", events);
        assert_eq!(o.status.code(), Some(1), "{events:?}");
        assert!(stderr(&o).contains(want), "{events:?}: {}", stderr(&o));
    }
    let broken = dir.join("broken.json");
    std::fs::write(&broken, "{\"schema\": \"grafika-scene/1\", \"objects\": 3}").unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_grafika"))
        .args(["view", broken.to_str().unwrap()])
        .env("GRAFIKA_OUTPUT", dir.join("x.png"))
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("broken.json"), "{}", stderr(&o));
    let o = Command::new(env!("CARGO_BIN_EXE_grafika"))
        .args(["view", WHITTED, "--events", "/nonexistent/events.txt"])
        .env("GRAFIKA_OUTPUT", dir.join("x.png"))
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("/nonexistent/events.txt"),
        "{}",
        stderr(&o)
    );
}

/// The screen's top-left `want`-sized area as a canvas (rows bottom first).
fn screen(display: &str, w: u32, h: u32) -> Canvas {
    let (sw, _, pixels) = window::screenshot(display);
    let mut c = Canvas::new(w, h).unwrap();
    for y in 0..h as usize {
        for x in 0..w as usize {
            let [r, g, b] = pixels[y * sw + x];
            c.set(
                x as i32,
                (h as usize - 1 - y) as i32,
                grafika::Rgba8::rgb(r, g, b),
            );
        }
    }
    c
}

/// How many pixels of rows `rows` (from the top) and columns `cols` differ.
fn differing(
    a: &Canvas,
    b: &Canvas,
    rows: std::ops::Range<u32>,
    cols: std::ops::Range<u32>,
) -> usize {
    let h = a.height();
    rows.flat_map(|y| cols.clone().map(move |x| (x, y)))
        .filter(|&(x, y)| {
            a.get(x as i32, (h - 1 - y) as i32) != b.get(x as i32, (h - 1 - y) as i32)
        })
        .count()
}

/// Waits until the window's picture (all but the status line) is `want`'s.
fn wait_for(display: &str, want: &Canvas, what: &str) -> Canvas {
    let (w, h) = (want.width(), want.height());
    let start = Instant::now();
    loop {
        let shot = screen(display, w, h);
        let n = differing(&shot, want, 0..h - STATUS_HEIGHT, 0..w);
        if n == 0 {
            return shot;
        }
        assert!(
            start.elapsed() < Duration::from_secs(30),
            "{what}: {n} pixels of the window differ from the headless picture"
        );
        std::thread::sleep(Duration::from_millis(100));
    }
}

#[test]
fn the_viewer_in_a_real_window_picks_moves_switches_and_exits() {
    window::require_x_tools();
    let dir = scratch("view-window");
    let (_server, display) = window::xvfb_of("1024x768x24");
    let child = Command::new(env!("CARGO_BIN_EXE_grafika"))
        .args(["view", WHITTED])
        .env("DISPLAY", &display)
        .env_remove("GRAFIKA_OUTPUT")
        .env_remove("WAYLAND_DISPLAY")
        .current_dir(&dir)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut viewer = window::Guard(child);
    let lines = window::stdout_lines(&mut viewer);
    let id = window::window_id(&display, "grafika view", &mut viewer);
    let xdo = |args: &[&str]| {
        window::x_tool_result(&display, "xdotool", args).unwrap();
    };
    // The first frame.
    let first = picture(&dir, "first", "");
    wait_for(&display, &first, "the first frame");
    // A click on the mirror ball prints it.
    xdo(&["mousemove", "--window", &id, "320", "240"]);
    xdo(&["click", "1"]);
    let line = lines
        .recv_timeout(Duration::from_secs(20))
        .expect("a line on stdout");
    assert_eq!(line, PICKED);
    let picked = picture(&dir, "picked", "click 320 240\n");
    let before = wait_for(&display, &picked, "the picked ball outlined");
    // An arrow key moves it: the window shows the headless picture of the same events, which
    // differs from the one before only about the ball.
    xdo(&["windowfocus", "--sync", &id]);
    xdo(&["key", "--window", &id, "Right"]);
    let moved = picture(&dir, "moved", "click 320 240\nkey Right\n");
    let after = wait_for(&display, &moved, "the ball moved");
    let (w, h) = (first.width(), first.height());
    let changed = differing(&before, &after, 0..h - STATUS_HEIGHT, 0..w);
    let near_ball = differing(&before, &after, 130..400, 160..470);
    assert!(
        changed > 500 && changed == near_ball,
        "{changed} pixels changed, {near_ball} about the ball"
    );
    // Each renderer key: the status line's renderer name as the headless run draws it.
    let mut events = String::from("click 320 240\nkey Right\n");
    let mut names_seen = Vec::new();
    for (key, name) in [
        ("2", "depth-sort"),
        ("3", "bsp"),
        ("6", "ray-cast"),
        ("1", "z-buffer"),
    ] {
        xdo(&["key", "--window", &id, key]);
        events.push_str(&format!("key {key}\n"));
        let want = picture(&dir, &format!("key{key}"), &events);
        let shot = wait_for(&display, &want, name);
        // the name and the separator after it: 8 pixels a character from x = 4
        let cols = 0..4 + 8 * (name.len() as u32 + 2);
        let status_rows = h - STATUS_HEIGHT..h;
        let start = Instant::now();
        let mut shot = shot;
        while differing(&shot, &want, status_rows.clone(), cols.clone()) != 0 {
            assert!(
                start.elapsed() < Duration::from_secs(20),
                "{name}: the status line"
            );
            std::thread::sleep(Duration::from_millis(100));
            shot = screen(&display, w, h);
        }
        names_seen.push(shot);
    }
    for pair in names_seen.windows(2) {
        assert_ne!(
            differing(&pair[0], &pair[1], h - STATUS_HEIGHT..h, 0..4 + 8 * 12),
            0,
            "the status line changes with the renderer"
        );
    }
    // p writes the screenshot: the window's picture.
    xdo(&["key", "--window", &id, "p"]);
    let line = lines
        .recv_timeout(Duration::from_secs(20))
        .expect("a line on stdout");
    assert_eq!(line, "wrote whitted-1.png");
    let shot = Canvas::read_png(dir.join("whitted-1.png")).unwrap();
    let want = picture(&dir, "last", &events);
    assert_eq!(differing(&shot, &want, 0..h - STATUS_HEIGHT, 0..w), 0);
    // ESC ends it with status 0 (xdotool's key release may then find no window: not checked).
    window::x_tool(&display, "xdotool", &["key", "--window", &id, "Escape"]);
    window::ends_with_success(&mut viewer, "ESC");
}
