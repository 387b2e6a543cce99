//! `grafika render --shadows`, as a user runs it.

mod common;

use common::{grafika, scratch, stderr};

const WHITTED: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenes/whitted.json");

fn brightness(png: &std::path::Path) -> u64 {
    let c = grafika::Canvas::read_png(png).unwrap();
    c.pixels()
        .iter()
        .map(|p| u64::from(p.r) + u64::from(p.g))
        .sum()
}

#[test]
fn shadow_maps_darken_the_floor() {
    let dir = scratch("shadow");
    let (none, map) = (dir.join("none.png"), dir.join("map.png"));
    for (png, shadows) in [(&none, "none"), (&map, "map")] {
        let o = grafika(&[
            "render",
            WHITTED,
            "--algorithm",
            "z-buffer",
            "--shadows",
            shadows,
            "--map-size",
            "256",
            "--width",
            "160",
            "--height",
            "120",
            "--stats",
            "--png",
            png.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        if shadows == "map" {
            assert!(stderr(&o).contains("map texels: 786432"), "{}", stderr(&o));
        }
    }
    assert!(brightness(&map) < brightness(&none) * 97 / 100);
}

#[test]
fn shadow_options_are_checked() {
    let dir = scratch("shadow-bad");
    let png = dir.join("x.png");
    let png = png.to_str().unwrap();
    for (args, says) in [
        (
            vec!["--algorithm", "z-buffer", "--shadows", "volumes"],
            "not built yet",
        ),
        (
            vec!["--algorithm", "z-buffer", "--shadows", "sunny"],
            "unknown --shadows",
        ),
        (
            vec!["--algorithm", "ray-trace", "--shadows", "map"],
            "shadow rays",
        ),
        (
            vec![
                "--algorithm",
                "z-buffer",
                "--shadows",
                "map",
                "--map-size",
                "0",
            ],
            "shadow map",
        ),
    ] {
        let mut all = vec![
            "render", WHITTED, "--width", "40", "--height", "30", "--png", png,
        ];
        all.extend(args.iter());
        let o = grafika(&all);
        assert_eq!(o.status.code(), Some(1), "{args:?}");
        assert!(stderr(&o).contains(says), "{args:?}: {}", stderr(&o));
    }
}
