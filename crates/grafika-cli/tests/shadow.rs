//! `grafika render --shadows`, as a user runs it.

mod common;

use common::{grafika, scratch, stderr};

const WHITTED: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenes/whitted.json");
const SHADOWS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenes/shadows.json");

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

/// Every method on `scenes/shadows.json` with both visible-surface algorithms the issue names:
/// each darkens the picture by about as much as the others, and reports its own counters.
#[test]
fn every_method_shadows_the_shadow_scene() {
    let dir = scratch("shadow-all");
    let none = dir.join("none.png");
    let mut dark = Vec::new();
    for (shadows, counter) in [
        ("none", "polygons"),
        ("projected", "shadow polygons"),
        ("scanline", "spans split"),
        ("two-pass", "lit detail polygons"),
        ("volumes", "volume faces"),
        ("map", "map texels"),
    ] {
        for algorithm in ["z-buffer", "scanline"] {
            let png = dir.join(format!("{shadows}-{algorithm}.png"));
            let o = grafika(&[
                "render",
                SHADOWS,
                "--algorithm",
                algorithm,
                "--shadows",
                shadows,
                "--width",
                "160",
                "--height",
                "120",
                "--stats",
                "--png",
                png.to_str().unwrap(),
            ]);
            assert!(o.status.success(), "{shadows}: {}", stderr(&o));
            assert!(stderr(&o).contains(counter), "{shadows}: {}", stderr(&o));
            if shadows == "none" {
                std::fs::copy(&png, &none).unwrap();
            } else {
                dark.push((shadows, brightness(&png)));
            }
        }
    }
    let lit = brightness(&none);
    for (shadows, b) in &dark {
        // Projected shadows fall on the ground only, so they darken less.
        let most = if *shadows == "projected" { 98 } else { 96 };
        assert!(*b < lit * most / 100, "{shadows}: {b} of {lit}");
    }
    let solid: Vec<u64> = dark
        .iter()
        .filter(|(s, _)| *s != "projected")
        .map(|(_, b)| *b)
        .collect();
    let (lo, hi) = (solid.iter().min().unwrap(), solid.iter().max().unwrap());
    assert!(hi - lo < lit / 100, "the methods disagree: {dark:?}");
}

#[test]
fn shadow_options_are_checked() {
    let dir = scratch("shadow-bad");
    let png = dir.join("x.png");
    let png = png.to_str().unwrap();
    for (args, says) in [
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
