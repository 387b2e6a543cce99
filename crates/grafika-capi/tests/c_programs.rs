//! The C conformance suite: every program in `tests/c/` built both ways — against grafika's
//! headers and `-lGL -lGLU -lglut -lOSMesa` from a laid-out `target/gl`, and against Debian's
//! Mesa, GLU, freeglut and OSMesa (the drop-in way: the binary is not rebuilt, only
//! `LD_LIBRARY_PATH` points at grafika) — run on grafika, and each picture compared with Mesa's
//! reference under `tests/images/` within its sidecar tolerance. Then invalid use through the C
//! ABI: GL errors for null pointers and bad enums, no-ops without a context, and GLUT misuse
//! ending as freeglut ends it.
//!
//! Needs gcc, pkg-config and Debian's libgl-dev, libglu1-mesa-dev, freeglut3-dev and
//! libosmesa6-dev (`cargo xtask test` installs them); a missing one fails the test by name.

#[path = "../../grafika/tests/common/mod.rs"]
mod common;
#[path = "../../grafika/tests/common/window.rs"]
mod window;

#[path = "c_programs/glx.rs"]
mod glx;
#[path = "c_programs/memcheck.rs"]
mod memcheck;
#[path = "c_programs/pixel_buffers.rs"]
mod pixel_buffers;
#[path = "c_programs/soak.rs"]
mod soak;
#[path = "c_programs/threads.rs"]
mod threads;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::OnceLock;

use grafika::{Canvas, Rgba8};

/// The repository root.
fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// `target/release` (or whichever profile directory this test binary was built into).
fn profile_dir() -> PathBuf {
    let exe = std::env::current_exe().expect("the test's path");
    exe.parent()
        .and_then(Path::parent)
        .expect("target/<profile>/deps/<test>")
        .to_path_buf()
}

/// Fails, naming the Debian package, when something the suite needs is missing.
fn require(path: &str, package: &str) {
    assert!(
        Path::new(path).exists(),
        "{path} is missing: install the Debian package {package} (cargo xtask test does)"
    );
}

/// The laid-out library directory (like `cargo xtask gl`'s target/gl), made once.
fn gl_dir() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        require("/usr/bin/cc", "gcc");
        require("/usr/bin/pkg-config", "pkg-config");
        require("/usr/include/GL/gl.h", "libgl-dev");
        require("/usr/include/GL/glu.h", "libglu1-mesa-dev");
        require("/usr/include/GL/freeglut.h", "freeglut3-dev");
        require("/usr/include/GL/osmesa.h", "libosmesa6-dev");
        // cargo test builds the shared library beside the rlib this test links (in deps/; only
        // `cargo build` copies it up), from the same code.
        let library = profile_dir().join("deps/libgrafika_capi.so");
        assert!(library.exists(), "{} was not built", library.display());
        let dir = profile_dir().join("capi-tests/gl");
        grafika_capi::layout::lay_out(&library, &dir).expect("laying out the libraries");
        dir
    })
}

/// How a program is built.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Way {
    /// Against grafika's headers and libraries.
    Grafika,
    /// Against Debian's, then run on grafika through LD_LIBRARY_PATH.
    DropIn,
}

impl Way {
    fn dir(self) -> PathBuf {
        let d = profile_dir().join(match self {
            Way::Grafika => "capi-tests/grafika",
            Way::DropIn => "capi-tests/drop-in",
        });
        std::fs::create_dir_all(&d).unwrap();
        d
    }
}

/// Compiles `sources` (under tests/c/) into `name` the given way, linking `libs`.
fn build(way: Way, name: &str, sources: &[&str], libs: &[&str]) -> PathBuf {
    let out = way.dir().join(name);
    let mut cc = Command::new("cc");
    cc.args(["-O1", "-o"]).arg(&out);
    for s in sources {
        cc.arg(root().join("tests/c").join(s));
    }
    match way {
        Way::Grafika => {
            let gl = gl_dir();
            cc.arg("-I").arg(gl.join("include")).arg("-L").arg(gl);
        }
        Way::DropIn => {
            // Debian's headers and libraries only: nothing of grafika's.
        }
    }
    cc.args(libs).arg("-lm");
    let status = cc.status().expect("running cc");
    assert!(status.success(), "cc failed for {name} ({way:?})");
    out
}

/// Runs `exe` on grafika: LD_LIBRARY_PATH at the laid-out libraries, no display (so GLUT
/// windows render headless), `env` added.
fn run(exe: &Path, args: &[&str], env: &[(&str, &str)]) -> Output {
    let mut cmd = Command::new(exe);
    cmd.args(args)
        .env("LD_LIBRARY_PATH", gl_dir())
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .env_remove("GRAFIKA_OUTPUT")
        .env_remove("GRAFIKA_FRAMES");
    for (k, v) in env {
        cmd.env(k, v);
    }
    cmd.output().expect("running the program")
}

fn check_ok(what: &str, out: &Output) {
    assert!(
        out.status.success(),
        "{what}: {:?}\nstdout: {}\nstderr: {}",
        out.status,
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
}

/// [`check_ok`], and the program printed exactly "ok" (a C test that checks itself).
fn check_says_ok(what: &str, out: &Output) {
    check_ok(what, out);
    assert_eq!(String::from_utf8_lossy(&out.stdout), "ok\n", "{what}");
}

/// A binary PPM (P6) as a canvas.
fn read_ppm(path: &Path) -> Canvas {
    let data = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut fields = Vec::new();
    let mut pos = 0;
    while fields.len() < 4 {
        while data[pos].is_ascii_whitespace() {
            pos += 1;
        }
        let start = pos;
        while !data[pos].is_ascii_whitespace() {
            pos += 1;
        }
        fields.push(String::from_utf8_lossy(&data[start..pos]).into_owned());
    }
    pos += 1;
    assert_eq!(fields[0], "P6", "{}", path.display());
    let (w, h): (u32, u32) = (fields[1].parse().unwrap(), fields[2].parse().unwrap());
    let mut c = Canvas::new(w, h).unwrap();
    for y in 0..h {
        for x in 0..w {
            let i = pos + ((y * w + x) * 3) as usize;
            // PPM rows run top first; the canvas's from the bottom.
            c.set(
                x as i32,
                (h - 1 - y) as i32,
                Rgba8::rgb(data[i], data[i + 1], data[i + 2]),
            );
        }
    }
    c
}

/// The pictures each OSMesa program writes as PREFIX-NAME.ppm, with their reference area.
const OSMESA_PROGRAMS: &[(&str, &str, &[&str])] = &[
    (
        "gl_exercises",
        "gl",
        &[
            "gouraud_triangle",
            "three_points",
            "polygon",
            "line",
            "midpoint_circle",
            "stippled_pentagon",
            "die",
            "lit_die",
            "rainbow",
            "animation",
            "projected_shadow",
            "shadow_volume",
        ],
    ),
    (
        "gl_programs",
        "gl",
        &[
            "modes",
            "polygon_modes",
            "depth_funcs",
            "sizes",
            "matrix_stack",
            "projections",
            "display_lists",
            "vertex_arrays",
            "blending",
            "two_sided",
            "pixels",
            "pixel_formats",
            "read_formats",
            "alpha_test",
            "copy_pixels",
            "fog",
            "clip_planes",
            "stencil",
            "accum",
            "depth_of_field",
            "polygon_offset",
            "quadrics",
            "edge_flags",
            "color_material",
            "fragment_ops",
            "quad_lists",
            "attrib_stack",
            "client_arrays",
            "evaluators",
            "selection",
        ],
    ),
    (
        "gl_textures",
        "gl",
        &[
            "tex_filters",
            "tex_wrap",
            "tex_env",
            "tex_gen",
            "tex_units",
            "tex_copy",
            "tex_combine",
            "tex_cube",
            "tex_mipmaps",
            "tex_quadrics",
            "separate_specular",
            "tex_lines",
        ],
    ),
    ("gl_transfer", "gl", &["feedback", "pixel_transfer"]),
    (
        "glu_programs",
        "gl",
        &["tess_star", "nurbs_surface", "nurbs_sheet", "nurbs_curves"],
    ),
    ("lit_scenes", "pipeline", &["gouraud", "flat", "spot"]),
];

/// The GLUT programs of tests/c/glut_programs.c (they read back and save their own pictures).
const GLUT_PROGRAMS: &[&str] = &[
    "glut_solids",
    "glut_wires",
    "lighting",
    "glut_teapot",
    "glut_teaset",
    "teapot_sphere_map",
    "bitmap_text",
    "stroke_text",
];

/// The course's exercises as GLUT programs (tests/c/exercises/NAME.c) with the frame their
/// picture is, compared with the same references as the Rust examples: Mesa + freeglut draws
/// each exactly as OSMesa draws gl_exercises.c (make_references.sh checks that).
const EXERCISES: &[(&str, u32)] = &[
    ("three_points", 1),
    ("line", 1),
    ("gouraud_triangle", 1),
    ("polygon", 1),
    ("midpoint_circle", 1),
    ("stippled_pentagon", 1),
    ("die", 1),
    ("lit_die", 1),
    ("rainbow", 1),
    ("animation", 10),
    ("projected_shadow", 1),
    ("shadow_volume", 1),
];

const OSMESA_LIBS: &[&str] = &["-lOSMesa", "-lGLU", "-lGL"];
/// What tests/c/capi_errors.c needs: OSMesa and GLUT.
const ALL_LIBS: &[&str] = &["-lOSMesa", "-lglut", "-lGLU", "-lGL"];
const GLUT_LIBS: &[&str] = &["-lglut", "-lGLU", "-lGL"];

/// Builds and runs every program `way`, comparing each picture with Mesa's.
fn suite(way: Way) {
    let dir = way.dir();
    for (program, area, names) in OSMESA_PROGRAMS {
        let exe = build(way, program, &[&format!("{program}.c")], OSMESA_LIBS);
        let prefix = dir.join(program);
        check_ok(program, &run(&exe, &[prefix.to_str().unwrap()], &[]));
        for name in *names {
            let ppm = PathBuf::from(format!("{}-{name}.ppm", prefix.display()));
            common::compare(area, name, &read_ppm(&ppm));
            // A program that prints what it read back (selection's hit records, feedback's
            // buffer) is checked against Mesa's text too.
            let mesa = common::images(area).join(format!("{name}.txt"));
            if mesa.exists() {
                let ours = std::fs::read_to_string(format!("{}-{name}.txt", prefix.display()))
                    .unwrap_or_else(|e| panic!("{program} wrote no {name}.txt: {e}"));
                let mesa = std::fs::read_to_string(&mesa).unwrap();
                match *name {
                    "selection" => common::compare_hit_records(&ours, &mesa),
                    _ => common::compare_printed(&ours, &mesa),
                }
            }
        }
    }
    let exe = build(way, "glut_programs", &["glut_programs.c"], GLUT_LIBS);
    let prefix = dir.join("glut_programs");
    let unused = dir.join("glut_programs-unused.png");
    check_ok(
        "glut_programs",
        &run(
            &exe,
            &[prefix.to_str().unwrap()],
            &[("GRAFIKA_OUTPUT", unused.to_str().unwrap())],
        ),
    );
    for name in GLUT_PROGRAMS {
        let ppm = PathBuf::from(format!("{}-{name}.ppm", prefix.display()));
        common::compare("gl", name, &read_ppm(&ppm));
    }
    // freeglut's font metrics, as tests/c/glut_metrics.c prints them.
    let expected =
        std::fs::read_to_string(root().join("tests/data/glut_font_metrics.txt")).unwrap();
    let exe = build(way, "glut_metrics", &["glut_metrics.c"], GLUT_LIBS);
    let out = run(&exe, &[], &[]);
    check_ok("glut_metrics", &out);
    assert!(
        String::from_utf8_lossy(&out.stdout) == expected,
        "glut_metrics ({way:?}) differs"
    );
    // freeglut's extensions, as tests/c/glut_freeglut.c prints what happens: the same
    // transcript as Debian's freeglut on Mesa under Xvfb (headless here; GRAFIKA_FRAMES high
    // enough that the program's own loop, not its frames, ends the run).
    let expected = std::fs::read_to_string(root().join("tests/data/glut_freeglut.txt")).unwrap();
    let exe = build(way, "glut_freeglut", &["glut_freeglut.c"], GLUT_LIBS);
    let png = dir.join("glut_freeglut.png");
    let out = run(
        &exe,
        &[],
        &[
            ("GRAFIKA_OUTPUT", png.to_str().unwrap()),
            ("GRAFIKA_FRAMES", "50"),
        ],
    );
    check_ok("glut_freeglut", &out);
    assert_eq!(
        String::from_utf8_lossy(&out.stdout),
        expected,
        "glut_freeglut ({way:?}) differs from freeglut's transcript"
    );
    for (name, frame) in EXERCISES {
        let exe = build(way, name, &[&format!("exercises/{name}.c")], GLUT_LIBS);
        let png = dir.join(format!("{name}.png"));
        let out = run(
            &exe,
            &[],
            &[
                ("GRAFIKA_OUTPUT", png.to_str().unwrap()),
                ("GRAFIKA_FRAMES", &frame.to_string()),
            ],
        );
        check_ok(name, &out);
        common::compare("gl", name, &Canvas::read_png(&png).unwrap());
    }
}

#[test]
fn programs_compiled_against_grafika_match_mesa() {
    suite(Way::Grafika);
}

#[test]
fn binaries_built_against_debians_mesa_and_freeglut_run_on_grafika_unmodified() {
    suite(Way::DropIn);
    // A binary linked without PIE holds copies of the font variables (copy relocations): the
    // fonts are still recognized.
    let out = way_no_pie_metrics();
    assert!(
        String::from_utf8_lossy(&out.stdout)
            == std::fs::read_to_string(root().join("tests/data/glut_font_metrics.txt")).unwrap()
    );
    // The binary really ran on grafika: its vendor string says so.
    let exe = build(Way::DropIn, "capi_errors", &["capi_errors.c"], ALL_LIBS);
    let out = run(&exe, &["gl"], &[]);
    check_says_ok("capi_errors gl (drop-in)", &out);
}

/// tests/c/glut_metrics.c built the drop-in way without PIE, run on grafika.
fn way_no_pie_metrics() -> Output {
    let out = Way::DropIn.dir().join("glut_metrics_no_pie");
    let status = Command::new("cc")
        .args(["-O1", "-no-pie", "-o"])
        .arg(&out)
        .arg(root().join("tests/c/glut_metrics.c"))
        .args(["-lglut", "-lGL"])
        .status()
        .expect("running cc");
    assert!(status.success());
    let r = run(&out, &[], &[]);
    check_ok("glut_metrics (no PIE)", &r);
    r
}

/// tests/c/osmesa_formats.c: every OSMesa colour format's bytes where the format puts them, on
/// grafika; the four-byte formats' expectations checked on Mesa's own libOSMesa too.
#[test]
fn osmesa_writes_each_colour_format_s_bytes_in_its_order() {
    let exe = build(
        Way::DropIn,
        "osmesa_formats",
        &["osmesa_formats.c"],
        OSMESA_LIBS,
    );
    let out = run(&exe, &[], &[]);
    check_says_ok("osmesa_formats on grafika", &out);
    let mesa = Command::new(&exe)
        .args(["RGBA", "BGRA", "ARGB"])
        .env_remove("LD_LIBRARY_PATH")
        .output()
        .expect("running the program");
    check_says_ok("osmesa_formats on Mesa", &mesa);
}

#[test]
fn invalid_use_sets_gl_errors_or_ends_as_freeglut_does() {
    let exe = build(Way::Grafika, "capi_errors", &["capi_errors.c"], ALL_LIBS);
    let out = run(&exe, &["gl"], &[]);
    check_says_ok("capi_errors gl", &out);
    let frame = Way::Grafika.dir().join("capi_errors.png");
    let headless = [("GRAFIKA_OUTPUT", frame.to_str().unwrap())];
    // (case, environment, the message freeglut's would have).
    type Case<'a> = (&'a str, &'a [(&'a str, &'a str)], &'a str);
    let fatal: &[Case] = &[
        ("no-init", &headless, "without first calling 'glutInit'"),
        (
            "no-window",
            &headless,
            "<glutMainLoop> called with no current window",
        ),
        (
            "callback-without-window",
            &headless,
            "<glutDisplayFunc> called with no current window",
        ),
        (
            "null-display",
            &headless,
            "NULL display callback not permitted",
        ),
        (
            "no-display-callback",
            &headless,
            "No display callback registered",
        ),
        ("returns", &[], "GRAFIKA_OUTPUT"),
    ];
    for (case, env, message) in fatal {
        let out = run(&exe, &[case], env);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{case}: {stderr}");
        assert!(stderr.contains(message), "{case}: {stderr}");
    }
    // GLUT menus, made before and after the window and edited.
    let out = run(&exe, &["menus"], &headless);
    check_ok("capi_errors menus", &out);
    assert_eq!(String::from_utf8_lossy(&out.stdout), "menus ok\n");
    // Headless, a program whose main loop has nothing left to do ends with status 0.
    let out = run(&exe, &["returns"], &headless);
    assert_eq!(out.status.code(), Some(0), "{:?}", out);
    assert!(frame.exists());
}

#[test]
fn a_c_program_opens_a_real_window_both_ways() {
    for way in [Way::Grafika, Way::DropIn] {
        let exe = build(way, "win_rainbow", &["exercises/rainbow.c"], GLUT_LIBS);
        // Its headless picture first, then the same binary in a window on Xvfb.
        let png = way.dir().join("win_rainbow.png");
        check_ok(
            "rainbow (headless)",
            &run(&exe, &[], &[("GRAFIKA_OUTPUT", png.to_str().unwrap())]),
        );
        let want = Canvas::read_png(&png).unwrap();
        let mut cmd = Command::new(&exe);
        cmd.env("LD_LIBRARY_PATH", gl_dir())
            .env_remove("GRAFIKA_FRAMES");
        window::check_window(cmd, "rainbow", &want);
    }
}

/// GLUT menus in a real window on Xvfb: pressing the right button opens the pop-up at the
/// cursor (its pixels drawn over the picture), moving onto the submenu entry opens the
/// submenu, releasing over its second item calls the callback with that item's value; the menu
/// status callback hears the pop-up open and close.
#[test]
fn a_menu_pops_up_in_a_real_window_and_its_item_is_chosen() {
    let exe = build(Way::Grafika, "menu_popup", &["menu_popup.c"], GLUT_LIBS);
    window::require_x_tools();
    let (_server, display) = window::xvfb();
    let child = Command::new(&exe)
        .env("LD_LIBRARY_PATH", gl_dir())
        .env("DISPLAY", &display)
        .env_remove("GRAFIKA_OUTPUT")
        .stdout(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let mut program = window::Guard(child);
    let xdotool = |args: &[&str]| window::x_tool(&display, "xdotool", args).is_some();
    let start = std::time::Instant::now();
    while !xdotool(&["search", "--name", "menu_popup"]) {
        assert!(start.elapsed().as_secs() < 20, "no window appeared");
        std::thread::sleep(std::time::Duration::from_millis(100));
    }
    // The window is at the screen's top left (no window manager).
    let steps: [&[&str]; 5] = [
        &["mousemove", "20", "20"],
        &["mousedown", "3"],
        &["mousemove", "30", "43"],
        &["mousemove", "140", "64"],
        &["mouseup", "3"],
    ];
    for (k, step) in steps.iter().enumerate() {
        std::thread::sleep(std::time::Duration::from_millis(300));
        assert!(xdotool(step), "xdotool {step:?}");
        if k == 2 {
            // The pop-up at (20, 20), its second row ("Colour", under the cursor) highlighted.
            std::thread::sleep(std::time::Duration::from_millis(300));
            let (w, _, pixels) = window::screenshot(&display);
            let at = |x: usize, y: usize| pixels[y * w + x];
            assert_eq!(at(24, 24), [222, 222, 222], "the pop-up's face");
            assert_eq!(at(24, 42), [48, 80, 160], "the highlighted row");
            assert_eq!(at(150, 130), [51, 77, 128], "the picture beside it");
        }
    }
    let start = std::time::Instant::now();
    let status = loop {
        if let Some(status) = program.0.try_wait().unwrap() {
            break status;
        }
        assert!(
            start.elapsed().as_secs() < 20,
            "choosing did not end the program"
        );
        std::thread::sleep(std::time::Duration::from_millis(100));
    };
    let mut out = String::new();
    std::io::Read::read_to_string(program.0.stdout.as_mut().unwrap(), &mut out).unwrap();
    assert!(status.success(), "{status}");
    assert_eq!(out, "in use at 20 20\nnot in use at 140 64\nchose 8\n");
}

/// The functions a shared library defines (`nm -D --defined-only`, code only).
fn exported_functions(library: &Path) -> std::collections::BTreeSet<String> {
    require("/usr/bin/nm", "binutils");
    let out = Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(library)
        .output()
        .expect("running nm");
    assert!(out.status.success(), "nm {}", library.display());
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|l| match l.split_whitespace().collect::<Vec<_>>()[..] {
            [_, "T", name] => Some(name.to_string()),
            _ => None,
        })
        .collect()
}

/// No program linked against Debian's libraries stops on a missing symbol: grafika's library
/// exports every OpenGL 1.0–1.3 core function of Debian's gl.h (up to its extensions), every
/// function Debian's libGLU.so.1 and libglut.so export.
#[test]
fn every_function_debian_s_gl_glu_and_glut_export_is_exported() {
    require("/usr/include/GL/gl.h", "libgl-dev");
    require("/usr/lib/x86_64-linux-gnu/libGLU.so.1", "libglu1-mesa");
    require("/usr/lib/x86_64-linux-gnu/libglut.so", "freeglut3-dev");
    let ours = exported_functions(&profile_dir().join("deps/libgrafika_capi.so"));
    let mut wanted: Vec<String> = Vec::new();
    let gl_h = std::fs::read_to_string("/usr/include/GL/gl.h").unwrap();
    for line in gl_h.lines() {
        if line.contains("GL_ARB_multitexture") {
            break;
        }
        if let Some(rest) = line.strip_prefix("GLAPI ") {
            if let Some(name) = rest
                .split(|c: char| !c.is_ascii_alphanumeric() && c != '_')
                .find(|w| w.starts_with("gl") && w.len() > 2)
            {
                wanted.push(name.to_string());
            }
        }
    }
    assert!(
        wanted.len() > 330,
        "{} core functions in gl.h",
        wanted.len()
    );
    for (lib, prefix) in [
        ("/usr/lib/x86_64-linux-gnu/libGLU.so.1", "glu"),
        ("/usr/lib/x86_64-linux-gnu/libglut.so", "glut"),
    ] {
        wanted.extend(exported_functions(Path::new(lib)).into_iter().filter(|n| {
            n.starts_with(prefix) && n[prefix.len()..].starts_with(char::is_uppercase)
        }));
    }
    let missing: Vec<&String> = wanted.iter().filter(|n| !ours.contains(*n)).collect();
    assert!(missing.is_empty(), "not exported: {missing:?}");
}

/// Slide 23's event loop in C (tests/c/exercises/select_loop.c), one binary built against
/// Debian's Mesa and freeglut, in a real window on Xvfb — on Mesa, then on grafika: the same
/// clicks print the same selections, an arrow key moves the selected square, the two windows
/// show the same picture, and `q` exits with status 0.
#[test]
fn the_slide_23_event_loop_runs_the_same_on_mesa_and_on_grafika() {
    let exe = build(
        Way::DropIn,
        "select_loop",
        &["exercises/select_loop.c"],
        GLUT_LIBS,
    );
    window::require_x_tools();
    let mut pictures = Vec::new();
    for on_grafika in [false, true] {
        let (_server, display) = window::xvfb();
        let mut cmd = Command::new(&exe);
        if on_grafika {
            cmd.env("LD_LIBRARY_PATH", gl_dir());
        }
        let child = cmd
            .env("DISPLAY", &display)
            .env_remove("GRAFIKA_OUTPUT")
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::null())
            .spawn()
            .unwrap();
        let mut program = window::Guard(child);
        let lines = window::stdout_lines(&mut program);
        let xdotool = |args: &[&str]| window::x_tool(&display, "xdotool", args);
        let id = window::window_id(&display, "select_loop", &mut program);
        std::thread::sleep(std::time::Duration::from_millis(500));
        let wait = std::time::Duration::from_secs(20);
        let mut said = Vec::new();
        for (x, y) in [("150", "100"), ("10", "10"), ("150", "100")] {
            xdotool(&["mousemove", x, y, "click", "1"]).expect("xdotool click");
            said.push(lines.recv_timeout(wait).expect("a line on stdout"));
        }
        assert_eq!(
            said,
            ["selected green", "selected nothing", "selected green"]
        );
        xdotool(&["windowfocus", "--sync", &id]);
        xdotool(&["key", "--window", &id, "Right"]).expect("xdotool key");
        // The moved square: green at x 185, the background at x 125 (row 100 from the top).
        let start = std::time::Instant::now();
        let shot = loop {
            let (sw, _, pixels) = window::screenshot(&display);
            let at = |x: usize, y: usize| pixels[y * sw + x];
            let moved = at(185, 100)[1] > 150 && at(125, 100)[1] < 60;
            if moved {
                // (with a margin: the windows may be placed a pixel apart)
                let rows: Vec<[u8; 3]> = (0..204)
                    .flat_map(|y| (0..304).map(move |x| (x, y)))
                    .map(|(x, y)| at(x, y))
                    .collect();
                break rows;
            }
            assert!(
                start.elapsed() < wait,
                "the square did not move (grafika: {on_grafika})"
            );
            std::thread::sleep(std::time::Duration::from_millis(100));
        };
        pictures.push(shot);
        xdotool(&["key", "--window", &id, "q"]);
        window::ends_with_success(&mut program, "q");
    }
    // Without a window manager freeglut's window on Mesa and grafika's are placed up to two
    // pixels apart: the window's inside (its 296 × 196 pixels away from the edges) is compared
    // at the placement that matches best. Mesa's GLX window turns some float colours into
    // bytes one step lower than its OSMesa does (0.12 → 30 in one channel, 31 in another),
    // so a channel may differ by 1; anything more is a difference.
    let (mesa, ours) = (&pictures[0], &pictures[1]);
    let differing = |dx: i64, dy: i64| {
        (2..198i64)
            .flat_map(|y| (2..298i64).map(move |x| (x, y)))
            .filter(|&(x, y)| {
                let (a, b) = (
                    ours[(y * 304 + x) as usize],
                    mesa[((y + dy) * 304 + x + dx) as usize],
                );
                (0..3).any(|k| a[k].abs_diff(b[k]) > 1)
            })
            .count()
    };
    let best = (-2..=2i64)
        .flat_map(|dy| (-2..=2i64).map(move |dx| (dx, dy)))
        .map(|(dx, dy)| (differing(dx, dy), dx, dy))
        .min()
        .unwrap();
    assert_eq!(
        best.0, 0,
        "pixels of grafika's window that differ from Mesa's (best placement {}, {})",
        best.1, best.2
    );
}
