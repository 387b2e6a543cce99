//! `grafika render --tile I/N` and `grafika merge`, as a scheduler runs them: every tile is the
//! same region of the one-process picture, for every algorithm, thread count and N; the merged
//! file is the one-process PNG byte for byte; a rerun keeps valid tiles; a missing, truncated or
//! foreign tile makes the merge say so and write nothing.

mod common;

use std::path::{Path, PathBuf};

use common::{grafika, scratch, stderr, stdout};

const WHITTED: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenes/whitted.json");

/// `grafika render SCENE --algorithm ALG --width 96 --height 72 [MORE] --png PNG`.
fn render(scene: &Path, algorithm: &str, png: &Path, more: &[&str]) -> String {
    let mut args = vec![
        "render",
        scene.to_str().unwrap(),
        "--algorithm",
        algorithm,
        "--width",
        "96",
        "--height",
        "72",
        "--png",
        png.to_str().unwrap(),
    ];
    args.extend(more);
    let o = grafika(&args);
    assert!(o.status.success(), "{args:?}: {}", stderr(&o));
    stdout(&o)
}

/// Renders the N tiles (last first), checks each against the whole picture's region and its
/// header, merges them and checks the merged file is the whole file byte for byte.
fn tiles_match(scene: &Path, algorithm: &str, n: u32, threads: &str, dir: &Path) {
    let whole = dir.join(format!("{algorithm}-whole.png"));
    if !whole.exists() {
        render(scene, algorithm, &whole, &[]);
    }
    let picture = grafika::Canvas::read_png(&whole).unwrap();
    let mut tiles: Vec<PathBuf> = Vec::new();
    for i in (0..n).rev() {
        let png = dir.join(format!("{algorithm}-{n}-{threads}-{i}.png"));
        let spec = format!("{i}/{n}");
        render(
            scene,
            algorithm,
            &png,
            &["--tile", &spec, "--threads", threads],
        );
        let (part, header) = grafika::tile::read(&png).unwrap();
        let r = header.region;
        assert_eq!((header.index, header.count, header.image), (i, n, (96, 72)));
        assert_eq!(
            part.pixels(),
            picture
                .region(r.x, r.y, r.width, r.height)
                .unwrap()
                .pixels(),
            "{algorithm}: tile {i}/{n} on {threads} threads"
        );
        tiles.push(png);
    }
    let merged = dir.join(format!("{algorithm}-{n}-{threads}-merged.png"));
    let mut args = vec!["merge"];
    args.extend(tiles.iter().map(|t| t.to_str().unwrap()));
    args.extend(["--png", merged.to_str().unwrap()]);
    let o = grafika(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(
        std::fs::read(&merged).unwrap(),
        std::fs::read(&whole).unwrap(),
        "{algorithm}: {n} tiles merged"
    );
}

#[test]
fn every_algorithm_s_tiles_are_the_one_process_picture() {
    let dir = scratch("tiles");
    // Hidden lines draw polyhedra: the boxes example.
    let boxes = dir.join("boxes.json");
    let o = grafika(&["scene", "boxes", "--json", boxes.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let whitted = PathBuf::from(WHITTED);
    let mut algorithms: Vec<(&str, &Path)> = grafika::visible::Algorithm::ALL
        .iter()
        .map(|a| (a.name(), whitted.as_path()))
        .collect();
    algorithms.push(("ray-trace", &whitted));
    for a in grafika::hidden::Algorithm::ALL {
        algorithms.push((a.name(), &boxes));
    }
    for (algorithm, scene) in algorithms {
        for (n, threads) in [(3, "1"), (16, "2")] {
            tiles_match(scene, algorithm, n, threads, &dir);
        }
    }
    // The ray tracer traces each tile's pixels only: one tile, a 2 × 2 grid, 64 tiles.
    for (n, threads) in [(1, "2"), (4, "1"), (64, "2")] {
        tiles_match(&whitted, "ray-trace", n, threads, &dir);
    }
}

#[test]
fn reruns_keep_valid_tiles_and_merges_name_what_is_wrong() {
    let dir = scratch("tiles-faults");
    let scene = PathBuf::from(WHITTED);
    let tile = |i: u32| dir.join(format!("t{i}.png"));
    for i in 0..4 {
        render(&scene, "z-buffer", &tile(i), &["--tile", &format!("{i}/4")]);
    }
    // Idempotent: a valid tile is kept, a broken one rendered again.
    let before = std::fs::metadata(tile(1)).unwrap().modified().unwrap();
    let out = render(&scene, "z-buffer", &tile(1), &["--tile", "1/4"]);
    assert!(out.contains("skipped"), "{out}");
    assert_eq!(
        std::fs::metadata(tile(1)).unwrap().modified().unwrap(),
        before
    );
    let good = std::fs::read(tile(2)).unwrap();
    std::fs::write(tile(2), &good[..good.len() / 3]).unwrap();
    let out = render(&scene, "z-buffer", &tile(2), &["--tile", "2/4"]);
    assert!(out.contains("wrote"), "{out}");
    assert_eq!(std::fs::read(tile(2)).unwrap(), good);
    // Another algorithm's tile is another job: rendered, not kept.
    let out = render(&scene, "warnock", &tile(3), &["--tile", "3/4"]);
    assert!(out.contains("wrote"), "{out}");
    let merged = dir.join("merged.png");
    let merge = |tiles: &[PathBuf]| {
        let mut args = vec!["merge".to_string()];
        args.extend(tiles.iter().map(|t| t.to_str().unwrap().to_string()));
        args.extend(["--png".into(), merged.to_str().unwrap().into()]);
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        grafika(&args)
    };
    let o = merge(&[tile(0), tile(1), tile(2), tile(3)]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("t3.png: tile of 4"), "{}", stderr(&o));
    render(&scene, "z-buffer", &tile(3), &["--tile", "3/4"]);
    // Missing and truncated tiles are named, and nothing is written.
    let cut = dir.join("cut.png");
    let bytes = std::fs::read(tile(1)).unwrap();
    std::fs::write(&cut, &bytes[..bytes.len() - 20]).unwrap();
    let o = merge(&[tile(0), cut.clone(), tile(3)]);
    assert_eq!(o.status.code(), Some(1));
    let err = stderr(&o);
    assert!(
        err.contains("missing tiles 1, 2") && err.contains("cut.png"),
        "{err}"
    );
    assert!(!merged.exists());
    let o = merge(&[tile(0), tile(1), tile(2), tile(3)]);
    assert!(o.status.success(), "{}", stderr(&o));
    // Bad specifications.
    for bad in ["4/4", "1/0", "x", "-1/3", "2"] {
        let png = dir.join("bad.png");
        let tile = format!("--tile={bad}");
        let o = grafika(&["render", WHITTED, "--png", png.to_str().unwrap(), &tile]);
        assert_eq!(o.status.code(), Some(1), "{bad}");
        assert!(stderr(&o).contains("--tile"), "{bad}: {}", stderr(&o));
    }
    let o = grafika(&[
        "render", WHITTED, "--width", "4", "--height", "4", "--png", "x.png", "--tile", "0/25",
    ]);
    assert!(
        stderr(&o).contains("more than the 4 × 4 picture"),
        "{}",
        stderr(&o)
    );
}

const TURNTABLE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenes/turntable.json");

#[test]
fn frames_in_pieces_are_the_one_process_frames() {
    let dir = scratch("frames");
    let scene = PathBuf::from(TURNTABLE);
    let frame = |run: &str, f: u32| dir.join(format!("{run}-{f:03}.png"));
    for algorithm in ["z-buffer", "ray-trace", "appel"] {
        // One process renders the eight frames; two others four each.
        let all = dir.join(format!("{algorithm}-one-###.png"));
        render(&scene, algorithm, &all, &["--frames", "0..7"]);
        for range in ["0..3", "4..7"] {
            let part = dir.join(format!("{algorithm}-split-###.png"));
            render(
                &scene,
                algorithm,
                &part,
                &["--frames", range, "--threads", "1"],
            );
        }
        let still = grafika::scene::Scene::load(&scene).unwrap();
        for f in 0..8 {
            let one = std::fs::read(frame(&format!("{algorithm}-one"), f)).unwrap();
            let split = std::fs::read(frame(&format!("{algorithm}-split"), f)).unwrap();
            assert_eq!(one, split, "{algorithm} frame {f}");
            // Each frame is the library's picture of that frame's still scene.
            if algorithm == "z-buffer" {
                let want = grafika::visible::render(
                    &still.frame(f).unwrap(),
                    grafika::visible::Algorithm::ZBuffer,
                    96,
                    72,
                )
                .unwrap();
                let (got, header) = grafika::tile::read(frame("z-buffer-one", f)).unwrap();
                assert_eq!(got.pixels(), want.image.pixels(), "frame {f}");
                assert_eq!((header.index, header.count), (0, 1));
            }
        }
        // The frames differ: the table turns.
        assert_ne!(
            std::fs::read(frame(&format!("{algorithm}-one"), 0)).unwrap(),
            std::fs::read(frame(&format!("{algorithm}-one"), 7)).unwrap()
        );
    }
    // A rerun keeps the frames that are there; one frame in four tiles merges into its frame.
    let all = dir.join("z-buffer-one-###.png");
    let out = render(&scene, "z-buffer", &all, &["--frames", "0..7"]);
    assert_eq!(out.matches("skipped").count(), 8, "{out}");
    let mut tiles = Vec::new();
    for i in 0..4 {
        let t = dir.join(format!("tiled-{i}-#.png"));
        render(
            &scene,
            "z-buffer",
            &t,
            &["--frames", "5..5", "--tile", &format!("{i}/4")],
        );
        tiles.push(dir.join(format!("tiled-{i}-5.png")));
    }
    let merged = dir.join("merged-5.png");
    let mut args = vec!["merge"];
    args.extend(tiles.iter().map(|t| t.to_str().unwrap()));
    args.extend(["--png", merged.to_str().unwrap()]);
    assert!(grafika(&args).status.success());
    let (five, _) = grafika::tile::read(frame("z-buffer-one", 5)).unwrap();
    assert_eq!(
        grafika::Canvas::read_png(&merged).unwrap().pixels(),
        five.pixels()
    );
    // Bad ranges and names.
    for (frames, png, want) in [
        ("5..2", "f-#.png", "A ≤ B"),
        ("0..8", "f-#.png", "frames 0 to 7"),
        ("x..2", "f-#.png", "not a frame number"),
        ("3", "f-#.png", "A..B"),
        ("0..1", "f.png", "run of #"),
    ] {
        let png = dir.join(png);
        let o = grafika(&[
            "render",
            TURNTABLE,
            "--png",
            png.to_str().unwrap(),
            "--frames",
            frames,
        ]);
        assert_eq!(o.status.code(), Some(1), "{frames}");
        assert!(stderr(&o).contains(want), "{frames}: {}", stderr(&o));
    }
}
