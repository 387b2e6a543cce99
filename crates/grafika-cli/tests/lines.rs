//! `grafika plot` (function plots by the horizon-line algorithm) and the hidden-line
//! algorithms of `grafika render`, as a user runs them.

mod common;

use common::{grafika, scratch, stderr};

fn inked(png: &std::path::Path) -> usize {
    let c = grafika::Canvas::read_png(png).unwrap();
    c.pixels().iter().filter(|p| p.r < 128).count()
}

#[test]
fn plot_writes_png_and_svg() {
    let dir = scratch("plot");
    let (png, svg) = (dir.join("p.png"), dir.join("p.svg"));
    let o = grafika(&[
        "plot",
        "sin(x) * cos(z)",
        "--x",
        "-3",
        "3",
        "--z",
        "-2",
        "2",
        "--grid",
        "21",
        "15",
        "--lines",
        "both",
        "--view",
        "-40",
        "25",
        "--width",
        "320",
        "--height",
        "240",
        "--png",
        png.to_str().unwrap(),
        "--svg",
        svg.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("21 × 15 samples (0 not finite)"),
        "{}",
        stderr(&o)
    );
    let c = grafika::Canvas::read_png(&png).unwrap();
    assert_eq!((c.width(), c.height()), (320, 240));
    assert!(inked(&png) > 2000);
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.starts_with("<svg") && text.matches("<line").count() > 300);
    // Fewer lines, less ink.
    let xs = dir.join("x.png");
    let o = grafika(&[
        "plot",
        "sin(x) * cos(z)",
        "--grid",
        "21",
        "15",
        "--lines",
        "x",
        "--width",
        "320",
        "--height",
        "240",
        "--png",
        xs.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(inked(&xs) < inked(&png));
}

#[test]
fn plot_breaks_lines_at_samples_that_are_not_finite() {
    let dir = scratch("plot-nan");
    let png = dir.join("ln.png");
    let o = grafika(&[
        "plot",
        "ln(x) + 1/z",
        "--x",
        "-1",
        "2",
        "--grid",
        "13",
        "10",
        "--png",
        png.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("not finite"), "{}", stderr(&o));
    assert!(!stderr(&o).contains("(0 not finite)"));
    assert!(inked(&png) > 100);
}

#[test]
fn plot_refuses_bad_input_with_exit_1() {
    let dir = scratch("plot-bad");
    let png = dir.join("bad.png");
    let png = png.to_str().unwrap();
    for (args, says) in [
        (vec!["plot", "sin(x", "--png", png], "column"),
        (vec!["plot", "x + y", "--png", png], "column"),
        (vec!["plot", "x", "--x", "2", "1", "--png", png], "ranges"),
        (vec!["plot", "x", "--grid", "1", "5", "--png", png], "grid"),
        (
            vec!["plot", "x", "--view", "0", "90", "--png", png],
            "elevation",
        ),
        (
            vec!["plot", "x", "--view", "0", "30", "--png", png],
            "edge-on",
        ),
        (
            vec!["plot", "x", "--lines", "diagonal", "--png", png],
            "--lines",
        ),
        (vec!["plot", "x"], "nothing to write"),
        (
            vec!["plot", "x", "--x", "a", "2", "--png", png],
            "invalid value",
        ),
    ] {
        let o = grafika(&args);
        assert_eq!(o.status.code(), Some(1), "{args:?}");
        assert!(stderr(&o).contains(says), "{args:?}: {}", stderr(&o));
    }
}

const BOXES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenes/boxes.json");

#[test]
fn hidden_line_algorithms_draw_the_boxes() {
    let dir = scratch("hidden");
    let mut lengths = Vec::new();
    for (algorithm, hidden) in [
        ("roberts", "none"),
        ("appel", "none"),
        ("roberts", "dashed"),
        ("appel", "faint"),
        ("haloed", "none"),
    ] {
        let png = dir.join(format!("{algorithm}-{hidden}.png"));
        let svg = dir.join(format!("{algorithm}-{hidden}.svg"));
        let o = grafika(&[
            "render",
            BOXES,
            "--algorithm",
            algorithm,
            "--hidden",
            hidden,
            "--png",
            png.to_str().unwrap(),
            "--svg",
            svg.to_str().unwrap(),
            "--stats",
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        let err = stderr(&o);
        assert!(err.contains(&format!("{algorithm}: 70 edges")), "{err}");
        lengths.push(inked(&png));
        let text = std::fs::read_to_string(&svg).unwrap();
        assert_eq!(
            text.contains("stroke-dasharray"),
            hidden == "dashed",
            "{algorithm} {hidden}"
        );
    }
    // Roberts and Appel draw the same lines; dashed hidden lines add ink; all haloed lines
    // more than the visible ones.
    assert_eq!(lengths[0], lengths[1]);
    assert!(lengths[2] > lengths[0] + 500);
    assert!(lengths[4] > lengths[0]);
}

#[test]
fn hidden_line_algorithms_refuse_what_they_cannot_draw() {
    let dir = scratch("hidden-bad");
    let png = dir.join("x.png");
    let png = png.to_str().unwrap();
    let spheres = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenes/spheres.json");
    for (args, says) in [
        (
            vec!["render", spheres, "--algorithm", "appel", "--png", png],
            "is a plane: the hidden-line algorithms draw polyhedra",
        ),
        (
            vec![
                "render",
                BOXES,
                "--algorithm",
                "appel",
                "--hidden",
                "wavy",
                "--png",
                png,
            ],
            "--hidden",
        ),
        (
            vec![
                "render",
                BOXES,
                "--algorithm",
                "haloed",
                "--halo",
                "-2",
                "--png",
                png,
            ],
            "halo",
        ),
        (
            vec!["render", BOXES, "--algorithm", "hidden", "--png", png],
            "roberts, appel, haloed",
        ),
    ] {
        let o = grafika(&args);
        assert_eq!(o.status.code(), Some(1), "{args:?}");
        assert!(stderr(&o).contains(says), "{args:?}: {}", stderr(&o));
    }
}
