//! `grafika render`: scene files through the visible-surface algorithms, as a user runs it.

mod common;

use common::{grafika, scratch, stderr};

const EXAMPLE_SCENE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenes/spheres.json");

#[test]
fn render_writes_the_picture_and_prints_the_counters() {
    let dir = scratch("render");
    for algorithm in [
        "z-buffer",
        "depth-sort",
        "bsp",
        "warnock",
        "scanline",
        "ray-cast",
    ] {
        let png = dir.join(format!("{algorithm}.png"));
        let o = grafika(&[
            "render",
            EXAMPLE_SCENE,
            "--algorithm",
            algorithm,
            "--png",
            png.to_str().unwrap(),
            "--width",
            "80",
            "--height",
            "60",
            "--stats",
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        let picture = grafika::canvas::Canvas::read_png(&png).unwrap();
        assert_eq!((picture.width(), picture.height()), (80, 60));
        let err = stderr(&o);
        // One `name: value` per line.
        assert!(err.lines().count() >= 3, "{err}");
        for line in err.lines() {
            let (name, value) = line.split_once(": ").expect(line);
            assert!(!name.is_empty() && value.parse::<u64>().is_ok(), "{line}");
        }
    }
    let rays = stderr(&grafika(&[
        "render",
        EXAMPLE_SCENE,
        "--algorithm",
        "ray-cast",
        "--png",
        dir.join("r.png").to_str().unwrap(),
        "--width",
        "10",
        "--height",
        "10",
        "--stats",
    ]));
    assert!(rays.contains("rays cast: 100\n"), "{rays}");
}

#[test]
fn bad_scenes_and_arguments_exit_with_status_1_and_a_message() {
    let dir = scratch("bad-scenes");
    let good = std::fs::read_to_string(EXAMPLE_SCENE).unwrap();
    let cases = [
        ("missing.json", None, "missing.json"),
        (
            "syntax.json",
            Some("{ \"schema\": ".to_string()),
            "not valid JSON",
        ),
        (
            "radius.json",
            Some(good.replace("\"radius\": 0.7", "\"radius\": -0.7")),
            "objects[2] \"green ball\": key \"radius\"",
        ),
        (
            "mesh.json",
            Some(good.replace(
                "{ \"type\": \"sphere\", \"name\": \"red ball\"",
                "{ \"type\": \"mesh\", \"file\": \"nowhere.obj\", \"name\": \"red ball\"",
            )),
            "nowhere.obj",
        ),
    ];
    for (name, text, message) in cases {
        let path = dir.join(name);
        if let Some(t) = text {
            std::fs::write(&path, t).unwrap();
        }
        let o = grafika(&[
            "render",
            path.to_str().unwrap(),
            "--png",
            dir.join("out.png").to_str().unwrap(),
        ]);
        assert_eq!(o.status.code(), Some(1), "{name}");
        assert!(stderr(&o).contains(message), "{name}: {}", stderr(&o));
    }
    let o = grafika(&[
        "render",
        EXAMPLE_SCENE,
        "--algorithm",
        "painter",
        "--png",
        dir.join("out.png").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("unknown algorithm"), "{}", stderr(&o));
}
