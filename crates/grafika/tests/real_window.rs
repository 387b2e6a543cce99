//! A course exercise in a real window on an X server (Xvfb): its screenshot (xwd) shows exactly
//! the picture it renders headless, and ESC (sent with xdotool) ends it with status 0.
//! `cargo xtask test` installs Xvfb, xdotool and xwd (Debian: xvfb, xdotool, x11-apps); without
//! them this test fails and names them.

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

fn on_path(program: &str) -> bool {
    std::env::var_os("PATH").is_some_and(|paths| {
        std::env::split_paths(&paths).any(|dir| Path::new(&dir).join(program).is_file())
    })
}

/// Kills the child when dropped.
struct Guard(Child);

impl Drop for Guard {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

/// An X server on a free display number, and that number.
fn xvfb() -> (Guard, String) {
    for n in 90..190 {
        if Path::new(&format!("/tmp/.X{n}-lock")).exists() {
            continue;
        }
        let child = Command::new("Xvfb")
            .args([
                &format!(":{n}"),
                "-screen",
                "0",
                "640x480x24",
                "-nolisten",
                "tcp",
            ])
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .expect("Xvfb runs");
        let mut guard = Guard(child);
        let socket = format!("/tmp/.X11-unix/X{n}");
        let start = Instant::now();
        while start.elapsed() < Duration::from_secs(10) {
            if Path::new(&socket).exists() {
                return (guard, format!(":{n}"));
            }
            if guard.0.try_wait().ok().flatten().is_some() {
                break; // the number was taken after all: try the next one
            }
            std::thread::sleep(Duration::from_millis(50));
        }
        drop(guard);
    }
    panic!("no X display could be started with Xvfb");
}

/// Runs an X client to completion (bounded) and returns its standard output (which must be
/// small: it is read after the client ends).
fn x_tool(display: &str, program: &str, args: &[&str]) -> Option<Vec<u8>> {
    let mut child = Command::new(program)
        .args(args)
        .env("DISPLAY", display)
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .ok()?;
    let start = Instant::now();
    loop {
        if let Some(status) = child.try_wait().ok()? {
            let mut out = Vec::new();
            std::io::Read::read_to_end(child.stdout.as_mut()?, &mut out).ok()?;
            return status.success().then_some(out);
        }
        if start.elapsed() > Duration::from_secs(10) {
            let _ = child.kill();
            return None;
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// The pixel rows of an XWD screenshot (ZPixmap, 32 bits per pixel), top row first, as RGB.
fn parse_xwd(d: &[u8]) -> (usize, usize, Vec<[u8; 3]>) {
    let word = |i: usize| u32::from_be_bytes(d[4 * i..4 * i + 4].try_into().unwrap()) as usize;
    let (header, width, height) = (word(0), word(4), word(5));
    let (byte_order, bits, line, colours) = (word(7), word(11), word(12), word(19));
    assert_eq!(bits, 32, "a 24-bit Xvfb screen has 32-bit pixels");
    let start = header + 12 * colours;
    let mut pixels = Vec::with_capacity(width * height);
    for y in 0..height {
        for x in 0..width {
            let p: [u8; 4] = d[start + y * line + 4 * x..][..4].try_into().unwrap();
            let v = if byte_order == 0 {
                u32::from_le_bytes(p)
            } else {
                u32::from_be_bytes(p)
            };
            pixels.push([(v >> 16) as u8, (v >> 8) as u8, v as u8]);
        }
    }
    (width, height, pixels)
}

fn example(name: &str) -> PathBuf {
    // target/<profile>/deps/real_window-… → target/<profile>/examples/<name>
    let exe = std::env::current_exe().unwrap();
    let path = exe
        .parent()
        .unwrap()
        .parent()
        .unwrap()
        .join("examples")
        .join(name);
    assert!(
        path.exists(),
        "{} is missing: cargo test builds the examples first",
        path.display()
    );
    path
}

#[test]
fn an_exercise_runs_in_a_real_window_and_esc_ends_it() {
    for (program, package) in [
        ("Xvfb", "xvfb"),
        ("xdotool", "xdotool"),
        ("xwd", "x11-apps"),
    ] {
        assert!(
            on_path(program),
            "the real-window test needs {program} (Debian package {package}): run `cargo xtask test`, which installs it"
        );
    }
    let name = "rainbow";
    let want = grafika::exercises::render(
        grafika::exercises::EXERCISES
            .iter()
            .find(|e| e.name == name)
            .unwrap(),
    )
    .unwrap();
    let (_server, display) = xvfb();
    let child = Command::new(example(name))
        .env("DISPLAY", &display)
        .env_remove("GRAFIKA_OUTPUT")
        .env_remove("WAYLAND_DISPLAY")
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the example starts");
    let mut program = Guard(child);
    // Wait for the window, then for its picture: the screenshot's top left (no window manager
    // places it elsewhere) must become exactly the headless rendering.
    let start = Instant::now();
    let id = loop {
        if let Some(out) = x_tool(&display, "xdotool", &["search", "--name", name]) {
            if let Some(id) = String::from_utf8_lossy(&out).split_whitespace().next() {
                break id.to_string();
            }
        }
        assert!(
            start.elapsed() < Duration::from_secs(20),
            "no window appeared"
        );
        if let Some(status) = program.0.try_wait().unwrap() {
            let mut err = String::new();
            std::io::Read::read_to_string(program.0.stderr.as_mut().unwrap(), &mut err).unwrap();
            panic!("the example exited ({status}) before opening its window: {err}");
        }
        std::thread::sleep(Duration::from_millis(100));
    };
    let (w, h) = (want.width() as usize, want.height() as usize);
    let mut differing = usize::MAX;
    while start.elapsed() < Duration::from_secs(20) {
        let file = std::env::temp_dir().join(format!("grafika-shot-{}.xwd", std::process::id()));
        let path = file.to_str().unwrap();
        x_tool(&display, "xwd", &["-root", "-silent", "-out", path]).expect("xwd works");
        let shot = std::fs::read(&file).unwrap();
        let _ = std::fs::remove_file(&file);
        let (sw, _, pixels) = parse_xwd(&shot);
        differing = (0..h)
            .flat_map(|y| (0..w).map(move |x| (x, y)))
            .filter(|&(x, y)| {
                let p = want.get(x as i32, (h - 1 - y) as i32).unwrap();
                pixels[y * sw + x] != [p.r, p.g, p.b]
            })
            .count();
        if differing == 0 {
            break;
        }
        std::thread::sleep(Duration::from_millis(100));
    }
    assert_eq!(
        differing, 0,
        "pixels of the window that differ from the headless picture"
    );
    // ESC: the exercise's keyboard callback leaves the main loop; the program exits with 0.
    x_tool(&display, "xdotool", &["windowfocus", "--sync", &id]);
    x_tool(&display, "xdotool", &["key", "--window", &id, "Escape"]);
    let start = Instant::now();
    let status = loop {
        if let Some(status) = program.0.try_wait().unwrap() {
            break status;
        }
        assert!(
            start.elapsed() < Duration::from_secs(10),
            "ESC did not end the program"
        );
        std::thread::sleep(Duration::from_millis(50));
    };
    assert!(status.success(), "exit status {status}");
}

#[test]
fn with_neither_a_display_nor_grafika_output_an_exercise_says_so_and_fails() {
    let out = Command::new(example("gouraud_triangle"))
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .env_remove("GRAFIKA_OUTPUT")
        .output()
        .expect("the example runs");
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("GRAFIKA_OUTPUT"), "{err}");
}
