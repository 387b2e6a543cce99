//! The `grafika` command as a user runs it.

mod common;

use common::{grafika, scratch, stdout};

#[test]
fn midpoint_line_of_the_slides() {
    let o = grafika(&["raster", "line", "0", "0", "8", "3"]);
    assert!(o.status.success());
    assert_eq!(stdout(&o), "0 0\n1 0\n2 1\n3 1\n4 1\n5 2\n6 2\n7 3\n8 3\n");
}

#[test]
fn negative_coordinates_and_algorithms() {
    let o = grafika(&["raster", "line", "-2", "-1", "2", "1", "--algorithm", "dda"]);
    // y = −1 + ½·i, rounded half up: −½ rounds to 0.
    assert_eq!(stdout(&o), "-2 -1\n-1 0\n0 0\n1 1\n2 1\n");
    let o = grafika(&["raster", "circle", "-5", "5", "1", "--algorithm", "polar"]);
    assert_eq!(
        stdout(&o),
        "-5 6\n-4 5\n-5 4\n-6 5\n-4 6\n-4 4\n-6 4\n-6 6\n"
    );
    let o = grafika(&["raster", "ellipse", "0", "0", "2", "0"]);
    assert_eq!(stdout(&o), "0 0\n1 0\n-1 0\n2 0\n-2 0\n");
}

#[test]
fn traces_are_tables_with_a_header() {
    let o = grafika(&["raster", "line", "0", "0", "8", "3", "--trace"]);
    let text = stdout(&o);
    let mut lines = text.lines();
    let header: Vec<_> = lines.next().unwrap().split_whitespace().collect();
    assert_eq!(header, ["step", "x", "y", "d", "choice"]);
    let first: Vec<_> = lines.next().unwrap().split_whitespace().collect();
    assert_eq!(first, ["0", "0", "0", "-2", "E"]);
    assert_eq!(text.lines().count(), 10);
    for (args, columns) in [
        (
            vec!["circle", "0", "0", "10", "--trace"],
            "step x y h choice delta_E delta_SE",
        ),
        (
            vec![
                "circle",
                "0",
                "0",
                "10",
                "--trace",
                "--algorithm",
                "midpoint2",
            ],
            "step x y h choice delta_E delta_SE",
        ),
        (
            vec!["circle", "0", "0", "10", "--trace", "--algorithm", "polar"],
            "step theta x y drawn",
        ),
        (
            vec!["ellipse", "0", "0", "8", "6", "--trace"],
            "step region x y d choice",
        ),
        (
            vec!["line", "0", "0", "5", "2", "--trace", "--algorithm", "dda"],
            "step x y minor m",
        ),
    ] {
        let mut full = vec!["raster"];
        full.extend(args);
        let o = grafika(&full);
        assert!(o.status.success(), "{full:?}");
        let text = stdout(&o);
        let header = text
            .lines()
            .next()
            .unwrap()
            .split_whitespace()
            .collect::<Vec<_>>()
            .join(" ");
        assert_eq!(header, columns);
    }
}

#[test]
fn clipping_huge_primitives_is_immediate() {
    let o = grafika(&[
        "raster",
        "line",
        "-1000000000",
        "-1000000000",
        "1000000000",
        "1000000000",
        "--clip",
        "256x256",
    ]);
    assert!(o.status.success());
    let text = stdout(&o);
    assert_eq!(text.lines().count(), 256);
    assert!(text.starts_with("0 0\n1 1\n") && text.ends_with("255 255\n"));
    let o = grafika(&[
        "raster",
        "circle",
        "128",
        "-999999872",
        "1000000000",
        "--clip",
        "256x256",
    ]);
    assert!(o.status.success());
    assert_eq!(stdout(&o).lines().count(), 256);
    // A trace of a clipped line starts where the line enters, with the exact decision variable.
    let o = grafika(&[
        "raster", "line", "-8", "-3", "8", "3", "--clip", "4x4", "--trace",
    ]);
    let text = stdout(&o);
    let full = stdout(&grafika(&[
        "raster", "line", "-8", "-3", "8", "3", "--trace",
    ]));
    assert_eq!(text.lines().count(), 1 + 4);
    let row = text
        .lines()
        .nth(1)
        .unwrap()
        .split_whitespace()
        .collect::<Vec<_>>();
    let same = full
        .lines()
        .map(|l| l.split_whitespace().collect::<Vec<_>>())
        .find(|r| r.get(1) == row.get(1) && r.get(2) == row.get(2))
        .unwrap();
    assert_eq!(row[1..], same[1..]);
}

#[test]
fn bad_input_is_refused_clearly() {
    for (args, needle) in [
        (
            vec!["raster", "line", "zero", "0", "1", "1"],
            "invalid value",
        ),
        (
            vec!["raster", "circle", "0", "0", "-3"],
            "radius must be non-negative",
        ),
        (
            vec![
                "raster",
                "circle",
                "0",
                "0",
                "3",
                "--algorithm",
                "bresenham",
            ],
            "bresenham",
        ),
        (
            vec!["raster", "ellipse", "0", "0", "3", "-1"],
            "semi-axis b",
        ),
        (
            vec!["raster", "ellipse", "0", "0", "3", "99999999999"],
            "too large",
        ),
        (
            vec!["raster", "line", "0", "0", "1", "1", "--clip", "0x5"],
            "both sides",
        ),
        (
            vec!["raster", "line", "0", "0", "1", "1", "--clip", "wide"],
            "not a size",
        ),
        (
            vec![
                "raster", "circle", "0", "0", "3", "--clip", "8x8", "--trace",
            ],
            "cannot be combined",
        ),
        (
            vec![
                "raster",
                "line",
                "0",
                "0",
                "99999",
                "0",
                "--png",
                "/tmp/never.png",
            ],
            "too large",
        ),
    ] {
        let o = grafika(&args);
        assert!(!o.status.success(), "{args:?} succeeded");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains(needle), "{args:?}: {err}");
        assert!(o.stdout.is_empty(), "{args:?}");
    }
}

#[test]
fn png_figures_are_written() {
    let dir = scratch("png");
    let file = dir.join("circle.png");
    let o = grafika(&[
        "raster",
        "circle",
        "0",
        "0",
        "5",
        "--png",
        file.to_str().unwrap(),
        "--scale",
        "10",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let c = grafika::Canvas::read_png(&file).unwrap();
    // Fitted to the circle with one cell of margin: 13 × 13 cells of 10 pixels.
    assert_eq!((c.width(), c.height()), (130, 130));
    let clipped = dir.join("clipped.png");
    let o = grafika(&[
        "raster",
        "line",
        "-50",
        "-20",
        "50",
        "20",
        "--clip",
        "8x6",
        "--png",
        clipped.to_str().unwrap(),
    ]);
    assert!(o.status.success());
    let c = grafika::Canvas::read_png(&clipped).unwrap();
    assert_eq!((c.width(), c.height()), (160, 120));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn showcase_writes_every_plate_and_an_index() {
    let dir = scratch("showcase");
    let out = dir.join("gallery");
    let o = grafika(&["showcase", "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let index = std::fs::read_to_string(out.join("index.html")).unwrap();
    for plate in grafika::showcase::PLATES {
        let png = out.join(format!("{}.png", plate.name));
        assert!(png.exists(), "{}", plate.name);
        assert!(index.contains(&format!("src=\"{}.png\"", plate.name)));
        assert!(stdout(&o).contains(&format!("{}.png", plate.name)));
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn area_primitives_print_their_pixels() {
    let o = grafika(&["raster", "rect", "0", "0", "3", "2"]);
    assert_eq!(stdout(&o), "0 0\n1 0\n2 0\n0 1\n1 1\n2 1\n");
    // A triangle with integer vertices: bottom and left edges in, right and top out.
    let o = grafika(&["raster", "polygon", "0,0 4,0 0,4"]);
    assert!(o.status.success());
    assert_eq!(stdout(&o).lines().count(), 4 + 3 + 2 + 1);
    // A hole: even-odd leaves it out, non-zero (same winding) fills it.
    let square = "0,0 6,0 6,6 0,6; 2,2 4,2 4,4 2,4";
    let even = grafika(&["raster", "polygon", square]);
    let nonzero = grafika(&["raster", "polygon", square, "--rule", "nonzero"]);
    assert_eq!(stdout(&even).lines().count(), 36 - 4);
    assert_eq!(stdout(&nonzero).lines().count(), 36);
    let o = grafika(&["raster", "fill-circle", "0", "0", "1"]);
    assert_eq!(stdout(&o).lines().count(), 5);
    let o = grafika(&["raster", "fill-ellipse", "0", "0", "3", "0"]);
    assert_eq!(stdout(&o).lines().count(), 7);
    for method in ["replicate", "pen-square", "pen-circle", "area"] {
        let o = grafika(&[
            "raster",
            "thick-line",
            "0",
            "0",
            "20",
            "5",
            "--width",
            "3",
            "--method",
            method,
        ]);
        assert!(o.status.success(), "{method}");
        let n = stdout(&o).lines().count();
        assert!((50..=110).contains(&n), "{method}: {n}");
    }
    // Slide 148: 0x3F07 draws 3 on, 5 off, 6 on, 2 off.
    let o = grafika(&[
        "raster",
        "styled-line",
        "0",
        "0",
        "15",
        "0",
        "--pattern",
        "0x3F07",
    ]);
    let xs: Vec<String> = stdout(&o)
        .lines()
        .map(|l| l.split(' ').next().unwrap().to_string())
        .collect();
    assert_eq!(xs, ["0", "1", "2", "8", "9", "10", "11", "12", "13"]);
}

#[test]
fn polygon_trace_shows_the_edge_tables() {
    let o = grafika(&["raster", "polygon", "2,3 7,1 13,5 13,11 7,7 2,9", "--trace"]);
    assert!(o.status.success());
    let text = stdout(&o);
    assert!(text.contains("edge table (ET)") && text.contains("active edge table (AET)"));
    let row8 = text
        .lines()
        .find(|l| l.trim_start().starts_with("8 "))
        .unwrap();
    assert!(
        row8.contains("2.000/9 4.500/9 8.500/11 13.000/11") && row8.contains("[2,5) [9,13)"),
        "{row8}"
    );
    let o = grafika(&[
        "raster",
        "styled-line",
        "0",
        "0",
        "4",
        "0",
        "--pattern",
        "5",
        "--trace",
    ]);
    assert!(stdout(&o).starts_with("  step"));
}

#[test]
fn area_primitives_refuse_bad_input() {
    for (args, needle) in [
        (vec!["raster", "polygon", "0,0 1,x"], "not a number"),
        (vec!["raster", "polygon", "0,0 nan,1 2,2"], "finite"),
        (
            vec!["raster", "thick-line", "0", "0", "5", "5", "--width", "0"],
            "width",
        ),
        (
            vec![
                "raster",
                "thick-line",
                "0",
                "0",
                "5",
                "5",
                "--width",
                "2.5",
                "--method",
                "replicate",
            ],
            "whole number",
        ),
        (
            vec![
                "raster",
                "styled-line",
                "0",
                "0",
                "5",
                "5",
                "--pattern",
                "0x1FFFF",
            ],
            "16-bit",
        ),
        (
            vec!["raster", "rect", "0", "0", "5", "5", "--trace"],
            "no decisions",
        ),
        (
            vec!["raster", "fill-circle", "0", "0", "-2"],
            "non-negative",
        ),
    ] {
        let o = grafika(&args);
        assert!(!o.status.success(), "{args:?}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains(needle), "{args:?}: {err}");
    }
    // Huge coordinates are clipped in bounded time.
    let o = grafika(&[
        "raster",
        "polygon",
        "-1e9,-1e9 1e9,-1e9 0,1e9",
        "--clip",
        "16x16",
    ]);
    assert!(o.status.success());
    assert_eq!(stdout(&o).lines().count(), 256);
}

#[test]
fn clip_commands() {
    let o = grafika(&[
        "clip", "line", "-5", "4", "15", "6", "--window", "0", "0", "10", "8",
    ]);
    assert_eq!(stdout(&o), "0 4.5 10 5.5\n");
    // Reversed input, reversed output.
    let o = grafika(&[
        "clip",
        "line",
        "15",
        "6",
        "-5",
        "4",
        "--window",
        "0",
        "0",
        "10",
        "8",
        "--algorithm",
        "liang-barsky",
    ]);
    assert_eq!(stdout(&o), "10 5.5 0 4.5\n");
    for alg in [
        "cohen-sutherland",
        "liang-barsky",
        "cyrus-beck",
        "equations",
    ] {
        let o = grafika(&[
            "clip",
            "line",
            "-5",
            "-5",
            "-1",
            "20",
            "--window",
            "0",
            "0",
            "10",
            "8",
            "--algorithm",
            alg,
        ]);
        assert_eq!(stdout(&o), "rejected\n", "{alg}");
    }
    let o = grafika(&[
        "clip", "line", "-5", "4", "15", "6", "--window", "0", "0", "10", "8", "--trace",
    ]);
    let text = stdout(&o);
    assert!(
        text.contains("code 0001")
            && text.contains("code 0010")
            && text.ends_with("0 4.5 10 5.5\n"),
        "{text}"
    );
    let o = grafika(&[
        "clip",
        "polygon",
        "5,5 15,5 5,15",
        "--window",
        "0",
        "0",
        "10",
        "10",
    ]);
    assert_eq!(stdout(&o), "5,10 5,5 10,5 10,10\n");
    let o = grafika(&[
        "clip",
        "polygon",
        "20,20 30,20 25,30",
        "--window",
        "0",
        "0",
        "10",
        "10",
        "--trace",
    ]);
    let text = stdout(&o);
    assert!(
        text.starts_with("after left:") && text.ends_with("empty\n"),
        "{text}"
    );
    let o = grafika(&[
        "clip", "line", "0", "0", "1", "1", "--window", "0", "0", "-1", "5",
    ]);
    assert!(!o.status.success());
    let dir = scratch("clip");
    let png = dir.join("c.png");
    let o = grafika(&[
        "clip",
        "polygon",
        "5,5 15,5 5,15",
        "--window",
        "0",
        "0",
        "10",
        "10",
        "--png",
        png.to_str().unwrap(),
    ]);
    assert!(o.status.success());
    assert_eq!(grafika::Canvas::read_png(&png).unwrap().width(), 512);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn project_commands_print_four_rows() {
    let rows = common::printed_matrix;
    let m = rows(&[
        "project",
        "perspective",
        "--fovy",
        "60",
        "--aspect",
        "1.5",
        "--near",
        "1",
        "--far",
        "400",
    ]);
    assert_eq!(m.len(), 4);
    assert!((m[1][1] - 3f64.sqrt()).abs() < 1e-12 && (m[0][0] - 3f64.sqrt() / 1.5).abs() < 1e-12);
    assert_eq!(m[3], [0.0, 0.0, -1.0, 0.0]);
    let m = rows(&[
        "project", "look-at", "--eye", "0", "0", "2", "--center", "0", "0", "0", "--up", "0", "1",
        "0",
    ]);
    assert_eq!(m[2], [0.0, 0.0, 1.0, -2.0]);
    let m = rows(&["project", "cabinet"]);
    assert!((m[0][2].hypot(m[1][2]) - 0.5).abs() < 1e-12);
    let m = rows(&[
        "project", "general", "--zp", "0", "--q", "inf", "--dop", "0", "0", "-1",
    ]);
    assert_eq!(m, rows(&["project", "orthographic"]));
    let m = rows(&[
        "project",
        "phigs",
        "--vrp",
        "0",
        "0",
        "0",
        "--vpn",
        "0",
        "0",
        "1",
        "--vup",
        "0",
        "1",
        "0",
        "--prp",
        "0",
        "0",
        "10",
        "--window",
        "-1",
        "1",
        "-1",
        "1",
        "--front",
        "5",
        "--back",
        "-5",
        "--perspective",
    ]);
    assert_eq!(m.len(), 4);
    for bad in [
        vec![
            "project", "frustum", "--left", "-1", "--right", "1", "--bottom", "-1", "--top", "1",
            "--near", "0", "--far", "5",
        ],
        vec![
            "project",
            "perspective",
            "--fovy",
            "60",
            "--aspect",
            "1",
            "--near",
            "2",
            "--far",
            "2",
        ],
        vec![
            "project", "look-at", "--eye", "0", "0", "2", "--center", "0", "0", "2", "--up", "0",
            "1", "0",
        ],
        vec![
            "project", "phigs", "--vrp", "0", "0", "0", "--vpn", "0", "0", "0", "--vup", "0", "1",
            "0", "--prp", "0", "0", "10", "--window", "-1", "1", "-1", "1", "--front", "5",
            "--back", "-5",
        ],
        vec![
            "project",
            "perspective",
            "--fovy",
            "nan",
            "--aspect",
            "1",
            "--near",
            "1",
            "--far",
            "2",
        ],
    ] {
        let o = grafika(&bad);
        assert!(!o.status.success(), "{bad:?}");
        assert!(
            String::from_utf8_lossy(&o.stderr).contains("error"),
            "{bad:?}"
        );
    }
}

#[test]
fn text_sets_a_string_in_every_kind_of_font() {
    let dir = scratch("text");
    for (font, extra) in [
        ("default", &["--bold", "--italic"][..]),
        ("9x15", &[][..]),
        ("GLUT_BITMAP_TIMES_ROMAN_24", &["--bold"][..]),
        ("roman", &["--italic"][..]),
        ("--font=-*-helvetica-*-12-*", &[][..]),
    ] {
        let png = dir.join("t.png");
        let font_arg = if font.starts_with("--") {
            font.to_string()
        } else {
            format!("--font={font}")
        };
        let mut args = vec!["text", "Grafika jg\\nTwo", &font_arg, "--size", "20"];
        args.extend_from_slice(extra);
        let png_s = png.to_string_lossy().into_owned();
        args.extend(["--png", &png_s]);
        let out = grafika(&args);
        assert!(
            out.status.success(),
            "{font}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let picture = grafika::Canvas::read_png(&png).unwrap();
        let ink = picture.pixels().iter().filter(|p| p.r < 128).count();
        assert!(ink > 50, "{font}: only {ink} dark pixels");
        // Two lines: taller than wide per line would be odd; the picture is wider than tall.
        assert!(picture.width() > picture.height(), "{font}");
    }
    for bad in [
        &[
            "text",
            "x",
            "--font",
            "/no/such/font.ttf",
            "--png",
            "/tmp/x.png",
        ][..],
        &[
            "text",
            "x",
            "--font=-*-nosuchfamily-*",
            "--png",
            "/tmp/x.png",
        ][..],
        &["text", "x", "--size", "-3", "--png", "/tmp/x.png"][..],
        &["text", "x", "--size", "NaN", "--png", "/tmp/x.png"][..],
    ] {
        let out = grafika(bad);
        assert!(!out.status.success(), "{bad:?}");
        assert!(
            String::from_utf8_lossy(&out.stderr).contains("error"),
            "{bad:?}"
        );
    }
}
