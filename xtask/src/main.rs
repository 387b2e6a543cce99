//! `cargo xtask test [ARGS]`: installs the system packages the tests need when they are
//! missing (Xvfb, xdotool and xwd for the real-window test, and the X client libraries a winit
//! window loads at run time, through apt-get), then runs `cargo test --workspace --release
//! [ARGS]`.

use std::path::Path;
use std::process::{Command, ExitCode};

/// The programs the tests run, with the Debian packages that have them.
const PROGRAMS: &[(&str, &str)] = &[
    ("Xvfb", "xvfb"),
    ("xdotool", "xdotool"),
    ("xwd", "x11-apps"),
];

/// The libraries winit and softbuffer open at run time for an X11 window (libX11, libX11-xcb,
/// libXcursor, libXi, libxkbcommon, libxkbcommon-x11, libxcb).
const LIBRARIES: &[&str] = &[
    "libx11-6",
    "libx11-xcb1",
    "libxcursor1",
    "libxi6",
    "libxkbcommon0",
    "libxkbcommon-x11-0",
    "libxcb1",
];

/// Whether dpkg knows the package as installed.
fn installed(package: &str) -> bool {
    Command::new("dpkg-query")
        .args(["-W", "-f=${Status}", package])
        .output()
        .is_ok_and(|o| o.stdout.ends_with(b"install ok installed"))
}

fn on_path(program: &str) -> bool {
    std::env::var_os("PATH").is_some_and(|paths| {
        std::env::split_paths(&paths).any(|dir| Path::new(&dir).join(program).is_file())
    })
}

fn run(cmd: &mut Command) -> Result<(), String> {
    let status = cmd.status().map_err(|e| format!("{cmd:?}: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("{cmd:?} failed ({status})"))
    }
}

/// Installs the missing packages with apt-get (as root, or through sudo).
fn install_missing() -> Result<(), String> {
    let dpkg = on_path("dpkg-query");
    let missing: Vec<&str> = PROGRAMS
        .iter()
        .filter(|(program, package)| !on_path(program) || (dpkg && !installed(package)))
        .map(|&(_, package)| package)
        .chain(
            LIBRARIES
                .iter()
                .copied()
                .filter(|package| dpkg && !installed(package)),
        )
        .collect();
    if missing.is_empty() {
        return Ok(());
    }
    eprintln!("xtask: installing {}", missing.join(" "));
    if !on_path("apt-get") {
        return Err(format!(
            "the tests need the Debian packages {} and there is no apt-get to install them",
            missing.join(" ")
        ));
    }
    let root = Command::new("id")
        .arg("-u")
        .output()
        .is_ok_and(|o| o.stdout.starts_with(b"0"));
    let apt = |args: &[&str]| {
        let mut c = if root {
            Command::new("apt-get")
        } else {
            let mut c = Command::new("sudo");
            c.arg("apt-get");
            c
        };
        c.args(args).env("DEBIAN_FRONTEND", "noninteractive");
        c
    };
    run(&mut apt(&["update", "-q"]))?;
    let mut install = apt(&["install", "-y", "-q", "--no-install-recommends"]);
    install.args(&missing);
    run(&mut install)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.first().map(String::as_str) {
        Some("test") => {
            if let Err(e) = install_missing() {
                eprintln!("xtask: {e}");
                return ExitCode::FAILURE;
            }
            let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
            let mut test = Command::new(cargo);
            test.args(["test", "--workspace", "--release"])
                .args(&args[1..]);
            match run(&mut test) {
                Ok(()) => ExitCode::SUCCESS,
                Err(e) => {
                    eprintln!("xtask: {e}");
                    ExitCode::FAILURE
                }
            }
        }
        _ => {
            eprintln!("usage: cargo xtask test [ARGS for cargo test]");
            ExitCode::from(2)
        }
    }
}
