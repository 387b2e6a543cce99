//! GLX programs built against Debian's libGL and libX11, run on grafika's libGL.so.1 under
//! Xvfb: drawing into their windows, and misuse and hostile conditions (destroyed contexts
//! and windows, two threads, a window closed by another client, a killed connection).

use super::*;

/// GLX: a program built against Debian's libGL and libX11 runs on grafika's libGL.so.1 under
/// Xvfb — windows from glXChooseVisual and glXChooseFBConfig drawn, swapped and read back from
/// the X server, a single-buffered one shown at glFlush, a resized window followed, a pbuffer,
/// glXGetProcAddress and the queries (tests/c/glx_basic.c; its transcript
/// tests/data/glx_basic.txt) — the same through MIT-SHM and through XPutImage.
#[test]
fn a_glx_program_draws_into_its_x_windows() {
    require("/usr/bin/xvfb-run", "xvfb");
    require("/usr/include/X11/Xlib.h", "libx11-dev");
    let exe = build(
        Way::DropIn,
        "glx_basic",
        &["glx_basic.c"],
        &["-lGL", "-lX11"],
    );
    let want = std::fs::read_to_string(root().join("tests/data/glx_basic.txt")).unwrap();
    // Presented through MIT-SHM (Xvfb has it) and, with GRAFIKA_XSHM=0, through XPutImage.
    for shm in ["1", "0"] {
        let out = Command::new("xvfb-run")
            .args(["-a", "-s", "-screen 0 320x240x24"])
            .arg(&exe)
            .env("LD_LIBRARY_PATH", gl_dir())
            .env("GRAFIKA_XSHM", shm)
            .output()
            .expect("running xvfb-run");
        check_ok("glx_basic", &out);
        assert_eq!(
            String::from_utf8_lossy(&out.stdout),
            want,
            "GRAFIKA_XSHM={shm}"
        );
    }
}

/// The lines `glx_robust CASE` prints on grafika under Xvfb, and its exit status.
fn robust(case: &str) -> (String, Option<i32>) {
    require("/usr/bin/xvfb-run", "xvfb");
    require("/usr/include/X11/Xlib.h", "libx11-dev");
    let exe = build(
        Way::DropIn,
        "glx_robust",
        &["glx_robust.c"],
        &["-lGL", "-lX11", "-lpthread"],
    );
    let out = Command::new("xvfb-run")
        .args(["-a", "-s", "-screen 0 320x240x24"])
        .arg(&exe)
        .arg(case)
        .env("LD_LIBRARY_PATH", gl_dir())
        .output()
        .expect("running xvfb-run");
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    (stdout, out.status.code())
}

/// GLX errors or a clean exit, never a crash (tests/c/glx_robust.c): a destroyed context and
/// a destroyed window are refused by glXMakeCurrent (False, the window's an X error the
/// program's handler hears) and the program draws on; two contexts draw on two threads at
/// once, each into its own window; a window another client destroys gives X errors while the
/// program goes on swapping; a connection another client kills ends the program through its
/// I/O error handler (exit status 3), not by a signal.
#[test]
fn glx_misuse_and_lost_windows_give_errors_or_a_clean_exit() {
    let (out, status) = robust("destroyed");
    assert_eq!(
        out,
        "make current with a destroyed context: 0\nmake current: 1\ndrawn 0 255 0\n\
         make current with a destroyed window: 0\nan X error was reported: 1\n\
         current context after the refusal: none\n",
    );
    assert_eq!(status, Some(0));
    let (out, status) = robust("threads");
    assert_eq!(
        out,
        "both threads drew: 1 1\nfirst window 255 0 0\nsecond window 0 0 255\n\
         first window's centre is white: 1\n",
    );
    assert_eq!(status, Some(0));
    let (out, status) = robust("closed");
    assert_eq!(
        out,
        "make current: 1\nX errors were reported: 1\nstill running: 1\n"
    );
    assert_eq!(status, Some(0));
    let (out, status) = robust("lost");
    assert_eq!(out, "make current: 1\nconnection lost\n");
    assert_eq!(
        status,
        Some(3),
        "ended by the I/O error handler, not a signal"
    );
}

/// glxgears (Debian's mesa-utils, unmodified) on `gl` (grafika's target/gl, or Mesa llvmpipe
/// for `None`) in a fresh Xvfb: its first frames-per-second report and the 300 × 300 window's
/// pixels, taken once the report is out (5 s of frames).
fn glxgears(gl: Option<&Path>) -> (String, Vec<[u8; 3]>) {
    use std::io::BufRead;
    window::require_x_tools();
    require("/usr/bin/glxgears", "mesa-utils");
    let (_server, display) = window::xvfb();
    let mut cmd = Command::new("glxgears");
    cmd.env("DISPLAY", &display)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::null());
    match gl {
        Some(dir) => cmd.env("LD_LIBRARY_PATH", dir),
        None => cmd
            .env_remove("LD_LIBRARY_PATH")
            .env("LIBGL_ALWAYS_SOFTWARE", "1")
            .env("GALLIUM_DRIVER", "llvmpipe"),
    };
    let mut program = window::Guard(cmd.spawn().expect("glxgears starts"));
    let stdout = program.0.stdout.take().unwrap();
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        for line in std::io::BufReader::new(stdout)
            .lines()
            .map_while(Result::ok)
        {
            if line.contains("frames in") {
                let _ = tx.send(line);
                return;
            }
        }
    });
    let report = rx
        .recv_timeout(std::time::Duration::from_secs(30))
        .expect("glxgears reports its frame rate");
    let (w, _, pixels) = window::screenshot(&display);
    // The window is at the screen's top left (no window manager).
    let window = (0..300 * 300)
        .map(|k| pixels[(k / 300) * w + k % 300])
        .collect();
    (report, window)
}

/// Per gear colour (red, green, blue: whichever channel dominates a lit pixel): how many
/// pixels, and their centroid.
fn gears(pixels: &[[u8; 3]]) -> [(usize, f64, f64); 3] {
    let mut out = [(0usize, 0.0f64, 0.0f64); 3];
    for (k, p) in pixels.iter().enumerate() {
        let (hi, c) = (0..3).map(|c| (p[c], c)).max().unwrap();
        let others = (0..3).filter(|&o| o != c).map(|o| p[o]).max().unwrap();
        if hi >= 40 && hi >= others.saturating_mul(2) {
            let g = &mut out[c];
            g.0 += 1;
            g.1 += (k % 300) as f64;
            g.2 += (k / 300) as f64;
        }
    }
    out.map(|(n, x, y)| (n, x / n.max(1) as f64, y / n.max(1) as f64))
}

/// glxgears runs unmodified on grafika's libGL.so.1 in a real (Xvfb) window: it reports its
/// frame rate, and its window shows the three gears where Mesa's llvmpipe shows them. The
/// gears turn by the clock (glxgears advances the angle by the time each frame took), so the
/// two screenshots are of different angles: the comparison is of what does not depend on the
/// angle — each gear's pixel count within 5 % of Mesa's (the teeth, a small part of a gear's
/// area, move; the body does not: measured 0.1–0.5 % apart) and its centroid within 2 pixels
/// (a gear's centroid hardly moves as it turns, its teeth evenly spread: measured 0.1 px).
#[test]
fn glxgears_draws_its_gears_where_mesa_does() {
    let (report, ours) = glxgears(Some(gl_dir()));
    let (mesa_report, mesa) = glxgears(None);
    eprintln!("grafika: {report}\nllvmpipe: {mesa_report}");
    let fps: f64 = report
        .split(" = ")
        .nth(1)
        .and_then(|s| s.split_whitespace().next())
        .and_then(|s| s.parse().ok())
        .expect("glxgears' report ends in `= N FPS`");
    assert!(fps > 1.0, "{report}");
    for (k, (a, b)) in gears(&ours).iter().zip(gears(&mesa)).enumerate() {
        let name = ["red", "green", "blue"][k];
        eprintln!("{name} gear: grafika {a:?}, llvmpipe {b:?}");
        assert!(b.0 > 2000, "Mesa's {name} gear is there");
        let ratio = a.0 as f64 / b.0 as f64;
        assert!(
            (0.95..=1.05).contains(&ratio),
            "{name} gear's area: {a:?} vs {b:?}"
        );
        let off = ((a.1 - b.1).powi(2) + (a.2 - b.2).powi(2)).sqrt();
        assert!(off < 2.0, "{name} gear's centroid {off:.1} px from Mesa's");
    }
}

/// valgrind memcheck on GLX programs on grafika under Xvfb: glx_basic (windows, swaps, a resize,
/// a pbuffer, the queries) and glx_robust's destroyed-context and two-thread cases — no error,
/// nothing definitely lost (valgrind exits 9 otherwise).
#[test]
fn memcheck_is_clean_on_glx_programs() {
    require("/usr/bin/valgrind", "valgrind");
    require("/usr/bin/xvfb-run", "xvfb");
    let basic = build(
        Way::DropIn,
        "vg_glx_basic",
        &["glx_basic.c"],
        &["-lGL", "-lX11"],
    );
    let robust = build(
        Way::DropIn,
        "vg_glx_robust",
        &["glx_robust.c"],
        &["-lGL", "-lX11", "-lpthread"],
    );
    for (exe, args) in [
        (&basic, vec![]),
        (&robust, vec!["destroyed"]),
        (&robust, vec!["threads"]),
    ] {
        let out = Command::new("xvfb-run")
            .args(["-a", "-s", "-screen 0 320x240x24", "valgrind"])
            .args([
                "--error-exitcode=9",
                "--leak-check=full",
                "--errors-for-leak-kinds=definite",
            ])
            .arg(exe)
            .args(&args)
            .env("LD_LIBRARY_PATH", gl_dir())
            .output()
            .expect("running xvfb-run valgrind");
        let report = String::from_utf8_lossy(&out.stderr);
        assert!(
            out.status.success() && report.contains("ERROR SUMMARY: 0 errors"),
            "{} {args:?} under memcheck: {:?}\n{report}",
            exe.display(),
            out.status
        );
    }
}
