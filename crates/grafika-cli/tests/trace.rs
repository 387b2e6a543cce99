//! `grafika render --algorithm ray-trace`, `grafika scene` and `grafika povray`, as a user runs
//! them.

mod common;

use common::{grafika, scratch, stderr, stdout};

const WHITTED: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenes/whitted.json");

fn trace(scene: &str, png: &std::path::Path, extra: &[&str]) -> std::process::Output {
    let mut args = vec![
        "render",
        scene,
        "--algorithm",
        "ray-trace",
        "--png",
        png.to_str().unwrap(),
        "--width",
        "80",
        "--height",
        "60",
    ];
    args.extend_from_slice(extra);
    grafika(&args)
}

#[test]
fn ray_trace_writes_the_picture_and_one_line_of_rays() {
    let dir = scratch("trace");
    let one = dir.join("one.png");
    let o = trace(WHITTED, &one, &["--threads", "1"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let err = stderr(&o);
    // "ray-trace: N rays cast (camera C, reflected R, refracted T, shadow S) in X s, Y Mrays/s; ..."
    let line = err
        .lines()
        .find(|l| l.starts_with("ray-trace: "))
        .expect(&err);
    let number = |after: &str| -> u64 {
        let rest = &line[line
            .find(after)
            .unwrap_or_else(|| panic!("{after} in {line}"))
            + after.len()..];
        rest.split(|c: char| !c.is_ascii_digit())
            .next()
            .unwrap()
            .parse()
            .unwrap()
    };
    let (camera, reflected, refracted, shadow) = (
        number("camera "),
        number("reflected "),
        number("refracted "),
        number("shadow "),
    );
    assert_eq!(camera, 80 * 60);
    assert!(reflected > 0 && refracted > 0 && shadow > 0, "{line}");
    assert_eq!(
        number("ray-trace: "),
        camera + reflected + refracted + shadow
    );
    assert!(line.contains("Mrays/s"), "{line}");
    assert!(stdout(&o).contains("ray-trace"), "{}", stdout(&o));
    // Two threads (flag and environment variable alike), the same bytes.
    let two = dir.join("two.png");
    assert!(trace(WHITTED, &two, &["--threads", "2"]).status.success());
    assert_eq!(std::fs::read(&one).unwrap(), std::fs::read(&two).unwrap());
    let env = dir.join("env.png");
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_grafika"))
        .args([
            "render",
            WHITTED,
            "--algorithm",
            "ray-trace",
            "--png",
            env.to_str().unwrap(),
            "--width",
            "80",
            "--height",
            "60",
        ])
        .env("GRAFIKA_THREADS", "2")
        .output()
        .unwrap();
    assert!(o.status.success());
    assert_eq!(std::fs::read(&one).unwrap(), std::fs::read(&env).unwrap());
    // The picture: the blue sky at the top, the checkerboard at the bottom.
    let p = grafika::canvas::Canvas::read_png(&one).unwrap();
    let top = p.get(40, 59).unwrap();
    assert!(top.b > top.r, "{top:?}");
    let o = trace(WHITTED, &dir.join("x.png"), &["--threads", "0"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("--threads"), "{}", stderr(&o));
}

#[test]
fn the_unknown_algorithm_message_names_the_ray_tracer() {
    let dir = scratch("trace-unknown");
    let o = grafika(&[
        "render",
        WHITTED,
        "--algorithm",
        "radiosity",
        "--png",
        dir.join("x.png").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("ray-trace"), "{}", stderr(&o));
}

#[test]
fn example_scenes_are_written_and_trace() {
    let dir = scratch("scene");
    for (name, n) in [
        ("whitted", None),
        ("sphere-field", Some("9")),
        ("terrain", Some("200")),
    ] {
        let json = dir.join(format!("{name}.json"));
        let mut args = vec!["scene", name, "--json", json.to_str().unwrap()];
        if let Some(n) = n {
            args.extend(["--n", n]);
        }
        let o = grafika(&args);
        assert!(o.status.success(), "{}", stderr(&o));
        let o = trace(
            json.to_str().unwrap(),
            &dir.join(format!("{name}.png")),
            &[],
        );
        assert!(o.status.success(), "{name}: {}", stderr(&o));
    }
    assert!(dir.join("terrain.obj").exists());
    // The committed example scenes are what the command writes.
    let committed = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenes");
    for (name, files) in [
        ("boxes", &["boxes.json", "boxes.obj"][..]),
        (
            "shadows",
            &["shadows.json", "shadow-solids.obj", "shadow-slab.obj"][..],
        ),
    ] {
        let json = dir.join(format!("{name}.json"));
        let o = grafika(&["scene", name, "--json", json.to_str().unwrap()]);
        assert!(o.status.success(), "{}", stderr(&o));
        for f in files {
            let want = std::fs::read_to_string(format!("{committed}/{f}")).unwrap();
            let got = std::fs::read_to_string(dir.join(f)).unwrap();
            assert!(
                got == want,
                "scenes/{f} is not what `grafika scene {name}` writes"
            );
        }
    }
    let o = grafika(&[
        "scene",
        "teapot",
        "--json",
        dir.join("t.json").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("sphere-field"), "{}", stderr(&o));
}

#[test]
fn povray_writes_a_pov_file_for_the_scene() {
    let dir = scratch("povray");
    let pov = dir.join("w.pov");
    let o = grafika(&["povray", WHITTED, "--pov", pov.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(&pov).unwrap();
    for needed in [
        "#version 3.7;",
        "assumed_gamma 1.0",
        "max_trace_level 5",
        "adc_bailout 0",
        "camera { perspective",
        "checker",
        "interior { ior 1.5 }",
    ] {
        assert!(text.contains(needed), "{needed} in\n{text}");
    }
    assert_eq!(text.matches("light_source").count(), 2);
    assert_eq!(text.matches("sphere {").count(), 2);
}
