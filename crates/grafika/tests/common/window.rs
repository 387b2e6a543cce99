//! Real windows on an X server for the tests: an Xvfb on a free display, X clients run with a
//! bound, XWD screenshots, and the whole check that a program's window shows a given picture
//! and that ESC ends it with status 0. Used by crates/grafika/tests/real_window.rs and
//! crates/grafika-capi/tests/c_programs.rs.
#![allow(dead_code)] // not every test file uses every helper

use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// Fails, naming the Debian packages, unless Xvfb, xdotool and xwd are there.
pub fn require_x_tools() {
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
}

pub fn on_path(program: &str) -> bool {
    std::env::var_os("PATH").is_some_and(|paths| {
        std::env::split_paths(&paths).any(|dir| Path::new(&dir).join(program).is_file())
    })
}

/// Kills the child when dropped.
pub struct Guard(pub Child);

impl Drop for Guard {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

/// A running Xvfb: killed when dropped, and its lock file and socket removed (a killed server
/// leaves them, and stale locks would use up the display numbers).
pub struct XServer {
    server: Guard,
    number: u32,
}

impl Drop for XServer {
    fn drop(&mut self) {
        let _ = self.server.0.kill();
        let _ = self.server.0.wait();
        let _ = std::fs::remove_file(format!("/tmp/.X{}-lock", self.number));
        let _ = std::fs::remove_file(format!("/tmp/.X11-unix/X{}", self.number));
    }
}

/// An X server on a free display number, accepting connections, and that number (a screen
/// of 640 × 480).
pub fn xvfb() -> (XServer, String) {
    xvfb_of("640x480x24")
}

/// [`xvfb`] with the screen `screen` (WIDTHxHEIGHTxDEPTH).
pub fn xvfb_of(screen: &str) -> (XServer, String) {
    for n in 90..190 {
        if Path::new(&format!("/tmp/.X{n}-lock")).exists() {
            continue;
        }
        // A socket without a lock file is left over from a killed server.
        let socket = format!("/tmp/.X11-unix/X{n}");
        let _ = std::fs::remove_file(&socket);
        let child = Command::new("Xvfb")
            .args([
                &format!(":{n}"),
                "-screen",
                "0",
                screen,
                "-nolisten",
                "tcp",
                // Without it the server resets when its last client leaves — right after the
                // readiness probe below — and a client connecting meanwhile is refused.
                "-noreset",
            ])
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .expect("Xvfb runs");
        let mut guard = Guard(child);
        let display = format!(":{n}");
        let start = Instant::now();
        while start.elapsed() < Duration::from_secs(10) {
            // Ready when a client gets an answer, not merely when the socket appears.
            if Path::new(&socket).exists()
                && x_tool(&display, "xdotool", &["getdisplaygeometry"]).is_some()
            {
                return (
                    XServer {
                        server: guard,
                        number: n,
                    },
                    display,
                );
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

/// Runs an X client to completion (bounded) and returns its standard output (which, like its
/// standard error, must be small: both are read after the client ends).
pub fn x_tool(display: &str, program: &str, args: &[&str]) -> Option<Vec<u8>> {
    x_tool_result(display, program, args).ok()
}

/// [`x_tool`], or why it failed: the client's exit status and standard error, or the time-out.
pub fn x_tool_result(display: &str, program: &str, args: &[&str]) -> Result<Vec<u8>, String> {
    let mut child = Command::new(program)
        .args(args)
        .env("DISPLAY", display)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| format!("{program} did not start: {e}"))?;
    let start = Instant::now();
    loop {
        if let Some(status) = child.try_wait().map_err(|e| e.to_string())? {
            let (mut out, mut err) = (Vec::new(), String::new());
            if let Some(o) = child.stdout.as_mut() {
                let _ = std::io::Read::read_to_end(o, &mut out);
            }
            if let Some(e) = child.stderr.as_mut() {
                let _ = std::io::Read::read_to_string(e, &mut err);
            }
            return if status.success() {
                Ok(out)
            } else {
                Err(format!("{program} {args:?}: {status}: {}", err.trim()))
            };
        }
        if start.elapsed() > Duration::from_secs(30) {
            let _ = child.kill();
            let _ = child.wait();
            return Err(format!("{program} {args:?} did not end within 30 s"));
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// A screenshot of the whole screen (width, height, RGB rows top first), by xwd. A loaded
/// machine (the memcheck tests run beside these) can make one xwd fail or stall, so it is tried
/// up to three times; the error names xwd's own message.
pub fn screenshot(display: &str) -> (usize, usize, Vec<[u8; 3]>) {
    // One file per screenshot: tests in parallel threads of one process take theirs at once.
    static SHOTS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let mut errors = Vec::new();
    for _ in 0..3 {
        let n = SHOTS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let file =
            std::env::temp_dir().join(format!("grafika-shot-{}-{n}.xwd", std::process::id()));
        let path = file.to_str().unwrap();
        let taken = x_tool_result(display, "xwd", &["-root", "-silent", "-out", path]);
        let shot = std::fs::read(&file);
        let _ = std::fs::remove_file(&file);
        match (taken, shot) {
            (Ok(_), Ok(shot)) => return parse_xwd(&shot),
            (Err(e), _) => errors.push(e),
            (Ok(_), Err(e)) => errors.push(format!("xwd wrote no file: {e}")),
        }
        std::thread::sleep(Duration::from_millis(200));
    }
    panic!("xwd failed three times: {errors:?}");
}

/// The pixel rows of an XWD screenshot (ZPixmap, 32 or 24 bits per pixel: xwd reports 24
/// when a window of another visual is on the screen), top row first, as RGB.
pub fn parse_xwd(d: &[u8]) -> (usize, usize, Vec<[u8; 3]>) {
    let word = |i: usize| u32::from_be_bytes(d[4 * i..4 * i + 4].try_into().unwrap()) as usize;
    let (header, width, height) = (word(0), word(4), word(5));
    let (byte_order, bits, line, colours) = (word(7), word(11), word(12), word(19));
    assert!(
        bits == 32 || bits == 24,
        "a 24-bit Xvfb screen: {bits} bits per pixel"
    );
    let bytes = bits / 8;
    let start = header + 12 * colours;
    let mut pixels = Vec::with_capacity(width * height);
    for y in 0..height {
        for x in 0..width {
            let mut p = [0u8; 4];
            let at = start + y * line + bytes * x;
            if byte_order == 0 {
                p[..bytes].copy_from_slice(&d[at..at + bytes]);
            } else {
                p[4 - bytes..].copy_from_slice(&d[at..at + bytes]);
            }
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

/// The lines the child writes on its (piped) standard output, as they come.
pub fn stdout_lines(program: &mut Guard) -> std::sync::mpsc::Receiver<String> {
    let out = program.0.stdout.take().expect("stdout piped");
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        use std::io::BufRead;
        for line in std::io::BufReader::new(out).lines() {
            if tx.send(line.unwrap_or_default()).is_err() {
                break;
            }
        }
    });
    rx
}

/// The id of the window titled `title` once it appears (within 20 s); fails if `program`
/// exits first.
pub fn window_id(display: &str, title: &str, program: &mut Guard) -> String {
    let start = Instant::now();
    loop {
        if let Some(out) = x_tool(display, "xdotool", &["search", "--name", title]) {
            if let Some(id) = String::from_utf8_lossy(&out).split_whitespace().next() {
                return id.to_string();
            }
        }
        assert!(
            start.elapsed() < Duration::from_secs(20),
            "no window appeared"
        );
        if let Some(status) = program.0.try_wait().unwrap() {
            let mut err = String::new();
            if let Some(e) = program.0.stderr.as_mut() {
                let _ = std::io::Read::read_to_string(e, &mut err);
            }
            panic!("the program exited ({status}) before opening its window: {err}");
        }
        std::thread::sleep(Duration::from_millis(100));
    }
}

/// Waits (10 s at most) for `program` to end after `what`, and checks it ended with status 0.
pub fn ends_with_success(program: &mut Guard, what: &str) {
    let start = Instant::now();
    let status = loop {
        if let Some(status) = program.0.try_wait().unwrap() {
            break status;
        }
        assert!(
            start.elapsed() < Duration::from_secs(10),
            "{what} did not end the program"
        );
        std::thread::sleep(Duration::from_millis(50));
    };
    assert!(status.success(), "exit status {status} after {what}");
}

/// Runs `cmd` (with DISPLAY set to a fresh Xvfb) and checks that a window titled `title`
/// appears, that the screen's top-left corner becomes exactly `want`, and that ESC sent to the
/// window ends the program with status 0.
pub fn check_window(mut cmd: Command, title: &str, want: &grafika::Canvas) {
    require_x_tools();
    let (_server, display) = xvfb();
    let child = cmd
        .env("DISPLAY", &display)
        .env_remove("GRAFIKA_OUTPUT")
        .env_remove("WAYLAND_DISPLAY")
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the program starts");
    let mut program = Guard(child);
    // Wait for the window, then for its picture: the screenshot's top left (no window manager
    // places it elsewhere) must become exactly the headless rendering.
    let id = window_id(&display, title, &mut program);
    let start = Instant::now();
    let (w, h) = (want.width() as usize, want.height() as usize);
    let mut differing = usize::MAX;
    while start.elapsed() < Duration::from_secs(20) {
        let (sw, _, pixels) = screenshot(&display);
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
    // ESC: the keyboard callback leaves the main loop (or exits); the program ends with 0.
    x_tool(&display, "xdotool", &["windowfocus", "--sync", &id]);
    x_tool(&display, "xdotool", &["key", "--window", &id, "Escape"]);
    ends_with_success(&mut program, "ESC");
}
