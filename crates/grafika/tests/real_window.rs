//! A course exercise in a real window on an X server (Xvfb): its screenshot (xwd) shows exactly
//! the picture it renders headless, and ESC (sent with xdotool) ends it with status 0.
//! `cargo xtask test` installs Xvfb, xdotool and xwd (Debian: xvfb, xdotool, x11-apps); without
//! them this test fails and names them.

#[path = "common/window.rs"]
mod window;

use std::path::PathBuf;
use std::process::Command;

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
    let name = "rainbow";
    let want = grafika::exercises::render(
        grafika::exercises::EXERCISES
            .iter()
            .find(|e| e.name == name)
            .unwrap(),
    )
    .unwrap();
    window::check_window(Command::new(example(name)), name, &want);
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
