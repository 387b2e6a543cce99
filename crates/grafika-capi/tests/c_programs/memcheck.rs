//! valgrind memcheck on C programs running on grafika: OSMesa and GLUT programs, the C ABI's
//! misuse cases, and an animation whose memory at exit must not grow with its frames (the GLX
//! programs' memcheck runs under Xvfb, in `glx.rs`).

use super::*;

/// Runs `exe` under valgrind memcheck on grafika; returns valgrind's report (stderr).
fn memcheck(exe: &Path, args: &[&str], env: &[(&str, &str)]) -> String {
    require("/usr/bin/valgrind", "valgrind");
    gl_dir();
    let mut cmd = Command::new("valgrind");
    cmd.args([
        "--error-exitcode=9",
        "--leak-check=full",
        "--errors-for-leak-kinds=definite",
    ])
    .arg(exe)
    .args(args)
    .env("LD_LIBRARY_PATH", gl_dir())
    .env_remove("DISPLAY")
    .env_remove("WAYLAND_DISPLAY");
    for (k, v) in env {
        cmd.env(k, v);
    }
    let out = cmd.output().expect("running valgrind");
    let report = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(
        out.status.success(),
        "{} under memcheck: {:?}\n{report}",
        exe.display(),
        out.status
    );
    assert!(report.contains("ERROR SUMMARY: 0 errors"), "{report}");
    report
}

/// The bytes still allocated at exit, from valgrind's heap summary.
fn in_use_at_exit(report: &str) -> u64 {
    let line = report
        .lines()
        .find(|l| l.contains("in use at exit:"))
        .expect("a heap summary");
    let n = line.split("in use at exit:").nth(1).unwrap().trim();
    n.split_whitespace()
        .next()
        .unwrap()
        .replace(',', "")
        .parse()
        .unwrap()
}

#[test]
fn memcheck_finds_no_errors_and_no_leak_that_grows_with_frames() {
    let dir = Way::Grafika.dir();
    for program in ["gl_programs", "gl_exercises"] {
        let exe = build(
            Way::Grafika,
            &format!("vg_{program}"),
            &[&format!("{program}.c")],
            OSMESA_LIBS,
        );
        let prefix = dir.join(format!("vg_{program}"));
        memcheck(&exe, &[prefix.to_str().unwrap()], &[]);
    }
    let exe = build(Way::Grafika, "vg_capi_errors", &["capi_errors.c"], ALL_LIBS);
    memcheck(&exe, &["gl"], &[]);
    let exe = build(
        Way::Grafika,
        "vg_glut_programs",
        &["glut_programs.c"],
        GLUT_LIBS,
    );
    let prefix = dir.join("vg_glut_programs");
    let unused = dir.join("vg_glut_programs.png");
    memcheck(
        &exe,
        &[prefix.to_str().unwrap()],
        &[("GRAFIKA_OUTPUT", unused.to_str().unwrap())],
    );
    // The animation for 3 and for 30 frames leaves the same memory allocated at exit (the
    // rayon pool's threads, which live until the process ends).
    let exe = build(
        Way::Grafika,
        "vg_animation",
        &["exercises/animation.c"],
        GLUT_LIBS,
    );
    let png = dir.join("vg_animation.png");
    let at = |frames: &str| {
        in_use_at_exit(&memcheck(
            &exe,
            &[],
            &[
                ("GRAFIKA_OUTPUT", png.to_str().unwrap()),
                ("GRAFIKA_FRAMES", frames),
            ],
        ))
    };
    let (few, many) = (at("3"), at("30"));
    assert_eq!(few, many, "memory in use at exit grows with the frames");
}
