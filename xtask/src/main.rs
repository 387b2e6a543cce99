//! `cargo xtask test [ARGS]`: installs the system packages the tests need when they are
//! missing (Xvfb, xdotool and xwd for the real-window tests, Slurm, munge and GNU parallel for
//! the cluster test, glxgears, the X client libraries
//! a winit window loads at run time, and gcc with Debian's Mesa, GLU, freeglut and OSMesa development
//! packages for the C programs built the drop-in way, through apt-get), then runs `cargo test
//! --workspace --release [ARGS]` (the C tests lay out their own copy of target/gl).
//!
//! `cargo xtask piglit`: installs Debian's piglit (and Xvfb) when missing, lays out
//! `target/gl`, and runs piglit's OpenGL 1.0–1.3 tests on grafika's libGL.so.1 against the
//! expected results `tests/piglit/expected.txt` (`tests/piglit/run.py --check`): any change —
//! a new failure, or a listed one that now passes — fails it.
//!
//! `cargo xtask fuzz [--calls N] [--seed S] [--target …]`: runs `crates/grafika-fuzz` in release
//! mode (long random call sequences through the GL context and the parsers; see its docs).
//!
//! `cargo xtask gl`: builds grafika-capi in release mode and lays out `target/gl/` —
//! `libGL.so.1`, `libGLU.so.1`, `libglut.so.3` (and `.3.12`), `libOSMesa.so.8`, the unversioned
//! `.so` names, `include/GL/{gl,glu,glut,freeglut,osmesa}.h` and `grafika-gl.pc`.

use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

/// The programs the tests run, with the Debian packages that have them.
const PROGRAMS: &[(&str, &str)] = &[
    ("Xvfb", "xvfb"),
    ("xdotool", "xdotool"),
    ("xwd", "x11-apps"),
    ("glxgears", "mesa-utils"),
    ("cc", "gcc"),
    ("nm", "binutils"),
    ("pkg-config", "pkg-config"),
    ("valgrind", "valgrind"),
    ("chromium", "chromium"),
    ("sbatch", "slurm-wlm"),
    ("munge", "munge"),
    ("parallel", "parallel"),
];

/// The web explorer's browser test: its npm packages (playwright-core, locked in
/// package-lock.json), installed with `npm ci` when missing.
const WEB_TESTS: &str = "crates/grafika-cli/web/tests";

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
    // Debian's OpenGL, GLU, freeglut and OSMesa headers and libraries: the C tests build
    // programs against them and run the binaries on grafika unmodified.
    "libgl-dev",
    "libglu1-mesa-dev",
    "freeglut3-dev",
    "libosmesa6-dev",
    // Xlib's headers, for the GLX test program.
    "libx11-dev",
    // libXext, which GLX presentation opens for MIT-SHM (without it, XPutImage serves).
    "libxext6",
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

/// Installs the missing packages the tests need with apt-get (as root, or through sudo).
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
    install(missing)?;
    // Node and npm by what is on the PATH only: a Node from elsewhere (nodesource) brings its
    // own npm, which Debian's npm package would conflict with.
    if !on_path("node") {
        install(vec!["nodejs", "npm"])?;
    } else if !on_path("npm") {
        install(vec!["npm"])?;
    }
    let web = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join(WEB_TESTS);
    if !web.join("node_modules/playwright-core").exists() {
        eprintln!("xtask: npm ci in {WEB_TESTS}");
        run(Command::new("npm")
            .args(["ci", "--no-audit", "--no-fund"])
            .current_dir(&web))?;
    }
    Ok(())
}

/// Installs `missing` with apt-get (as root, or through sudo); nothing when it is empty.
fn install(missing: Vec<&str>) -> Result<(), String> {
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

fn cargo() -> Command {
    Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()))
}

/// The workspace's target directory.
fn target_dir() -> PathBuf {
    match std::env::var_os("CARGO_TARGET_DIR") {
        Some(d) => PathBuf::from(d),
        None => Path::new(env!("CARGO_MANIFEST_DIR")).join("../target"),
    }
}

/// `cargo xtask gl`: builds the C ABI library and lays out target/gl.
fn gl() -> Result<PathBuf, String> {
    run(cargo().args(["build", "--release", "--package", "grafika-capi"]))?;
    let target = target_dir();
    let library = target.join("release/libgrafika_capi.so");
    let dir = target.join("gl");
    grafika_capi::layout::lay_out(&library, &dir)
        .map_err(|e| format!("laying out {}: {e}", dir.display()))?;
    Ok(dir.canonicalize().unwrap_or(dir))
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("test") => install_missing().and_then(|()| gl()).and_then(|_| {
            run(cargo()
                .args(["test", "--workspace", "--release"])
                .args(&args[1..]))
        }),
        Some("gl") => gl().map(|dir| eprintln!("xtask: grafika's GL is in {}", dir.display())),
        Some("piglit") => piglit(&args[1..]),
        // The fuzzer (crates/grafika-fuzz) in release mode; its options as they are.
        Some("fuzz") => run(cargo()
            .args(["run", "--release", "--quiet", "-p", "grafika-fuzz", "--"])
            .args(&args[1..])),
        _ => {
            eprintln!(
                "usage: cargo xtask test [ARGS for cargo test] | cargo xtask gl | cargo xtask piglit | cargo xtask fuzz [--calls N] [--seed S] [--target rust|scene|obj|events|plot|all]"
            );
            return ExitCode::from(2);
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("xtask: {e}");
            ExitCode::FAILURE
        }
    }
}

/// `cargo xtask piglit [ARGS for run.py]`: piglit's OpenGL 1.0–1.3 tests on grafika, checked
/// against `tests/piglit/expected.txt`.
fn piglit(args: &[String]) -> Result<(), String> {
    let missing = [
        ("/usr/lib/x86_64-linux-gnu/piglit/bin/glinfo", "piglit"),
        ("/usr/bin/xvfb-run", "xvfb"),
    ]
    .into_iter()
    .filter(|(path, _)| !Path::new(path).exists())
    .map(|(_, package)| package)
    .collect();
    install(missing)?;
    gl()?;
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    run(Command::new("python3")
        .arg(root.join("tests/piglit/run.py"))
        .args(["--grafika-only", "--check"])
        .arg(root.join("tests/piglit/expected.txt"))
        .args(args))
}
