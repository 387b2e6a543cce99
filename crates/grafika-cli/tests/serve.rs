//! `grafika serve`: the web explorer's API over HTTP, as a browser uses it — the same pixels and
//! trace rows as `grafika raster … --trace`, HTTP 400 with a JSON message for bad or oversized
//! parameters, 100 requests at once without an error, and the page itself.

mod common;

use std::io::{Read, Write};
use std::net::TcpStream;

use common::{grafika, printed_matrix, printed_pixels, stdout};

fn serve() -> common::Server {
    let s = common::serve();
    assert!(
        s.1.starts_with("127.0.0.1:"),
        "binds to 127.0.0.1 by default: {}",
        s.1
    );
    s
}

/// GET `path` from the server: status, content type, body.
fn get(addr: &str, path: &str) -> (u16, String, Vec<u8>) {
    let mut s = TcpStream::connect(addr).unwrap();
    write!(
        s,
        "GET {path} HTTP/1.1\r\nHost: {addr}\r\nConnection: close\r\n\r\n"
    )
    .unwrap();
    let mut raw = Vec::new();
    s.read_to_end(&mut raw).unwrap();
    let split = raw
        .windows(4)
        .position(|w| w == b"\r\n\r\n")
        .expect("a header");
    let head = String::from_utf8_lossy(&raw[..split]).into_owned();
    let status = head.split_whitespace().nth(1).unwrap().parse().unwrap();
    let content_type = head
        .lines()
        .find_map(|l| {
            l.to_ascii_lowercase()
                .strip_prefix("content-type:")
                .map(|v| v.trim().to_string())
        })
        .unwrap_or_default();
    let mut body = raw[split + 4..].to_vec();
    if head
        .to_ascii_lowercase()
        .contains("transfer-encoding: chunked")
    {
        body = unchunk(&body);
    }
    (status, content_type, body)
}

fn unchunk(mut b: &[u8]) -> Vec<u8> {
    let mut out = Vec::new();
    loop {
        let end = b.windows(2).position(|w| w == b"\r\n").unwrap();
        let n = usize::from_str_radix(std::str::from_utf8(&b[..end]).unwrap().trim(), 16).unwrap();
        if n == 0 {
            return out;
        }
        out.extend_from_slice(&b[end + 2..end + 2 + n]);
        b = &b[end + 2 + n + 2..];
    }
}

fn json(addr: &str, path: &str) -> serde_json::Value {
    let (status, ct, body) = get(addr, path);
    assert_eq!(status, 200, "{path}: {}", String::from_utf8_lossy(&body));
    assert_eq!(ct, "application/json");
    serde_json::from_slice(&body).unwrap()
}

fn api_pixels(v: &serde_json::Value) -> Vec<(i64, i64)> {
    v["pixels"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| (p[0].as_i64().unwrap(), p[1].as_i64().unwrap()))
        .collect()
}

/// A cell as a number where it is one (the API's numbers are the CLI's cells, not their
/// formatting: 2.0000 there is 2.0 here), else its text.
fn cell(s: &str) -> String {
    match s.parse::<f64>() {
        Ok(v) => format!("{v}"),
        Err(_) => s.to_string(),
    }
}

/// The trace's rows as the CLI prints them: the cells in the columns' order, `-` for none.
fn api_rows(v: &serde_json::Value) -> Vec<Vec<String>> {
    let cols: Vec<&str> = v["columns"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c.as_str().unwrap())
        .collect();
    v["trace"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| {
            cols.iter()
                .map(|c| match &r[*c] {
                    serde_json::Value::Null => "-".to_string(),
                    serde_json::Value::String(s) => cell(s),
                    n => cell(&n.to_string()),
                })
                .collect()
        })
        .collect()
}

fn cli_rows(args: &[&str]) -> Vec<Vec<String>> {
    let o = grafika(args);
    assert!(o.status.success());
    stdout(&o)
        .lines()
        .skip(1)
        .map(|l| l.split_whitespace().map(cell).collect())
        .collect()
}

#[test]
fn every_endpoint_answers_as_the_command_line_does() {
    let s = serve();
    let a = &s.1;
    for alg in ["midpoint", "dda"] {
        let v = json(
            a,
            &format!("/api/raster/line?x0=-3&y0=2&x1=17&y1=9&algorithm={alg}"),
        );
        let args = ["raster", "line", "-3", "2", "17", "9", "--algorithm", alg];
        assert_eq!(api_pixels(&v), printed_pixels(&args), "{alg}");
        let mut traced = args.to_vec();
        traced.push("--trace");
        assert_eq!(api_rows(&v), cli_rows(&traced), "{alg} trace");
    }
    for alg in ["midpoint", "midpoint2", "polar", "explicit"] {
        let v = json(
            a,
            &format!("/api/raster/circle?xc=5&yc=-4&r=13&algorithm={alg}"),
        );
        let args = ["raster", "circle", "5", "-4", "13", "--algorithm", alg];
        assert_eq!(api_pixels(&v), printed_pixels(&args), "{alg}");
        let mut traced = args.to_vec();
        traced.push("--trace");
        assert_eq!(api_rows(&v), cli_rows(&traced), "{alg} trace");
    }
    let v = json(a, "/api/raster/ellipse?xc=1&yc=2&a=12&b=5");
    assert_eq!(
        api_pixels(&v),
        printed_pixels(&["raster", "ellipse", "1", "2", "12", "5"])
    );
    assert_eq!(
        api_rows(&v),
        cli_rows(&["raster", "ellipse", "1", "2", "12", "5", "--trace"])
    );
    for rule in ["even-odd", "nonzero"] {
        let v = json(
            a,
            &format!("/api/raster/polygon?vertices=0,0+20,0+20,12+3,15%3B5,3+9,3+9,7&rule={rule}"),
        );
        let cli = printed_pixels(&[
            "raster",
            "polygon",
            "0,0 20,0 20,12 3,15; 5,3 9,3 9,7",
            "--rule",
            rule,
        ]);
        assert_eq!(api_pixels(&v), cli, "{rule}");
        assert!(!v["edge_table"].as_array().unwrap().is_empty());
        assert!(v["trace"].as_array().unwrap().len() > 10);
    }
    for alg in [
        "cohen-sutherland",
        "liang-barsky",
        "cyrus-beck",
        "equations",
    ] {
        let v = json(
            a,
            &format!("/api/clip/line?x0=-5&y0=1&x1=25&y1=14&window=0,0,20,10&algorithm={alg}"),
        );
        let o = grafika(&[
            "clip",
            "line",
            "-5",
            "1",
            "25",
            "14",
            "--window",
            "0",
            "0",
            "20",
            "10",
            "--algorithm",
            alg,
            "--trace",
        ]);
        let lines: Vec<String> = stdout(&o).lines().map(String::from).collect();
        let steps: Vec<String> = v["trace"]
            .as_array()
            .unwrap()
            .iter()
            .map(|s| s["text"].as_str().unwrap().to_string())
            .collect();
        assert_eq!(steps, lines[..lines.len() - 1], "{alg}");
        let seg: Vec<String> = v["segment"]
            .as_array()
            .unwrap()
            .iter()
            .map(|n| n.as_f64().unwrap().to_string())
            .collect();
        assert_eq!(seg.join(" "), lines[lines.len() - 1], "{alg}");
    }
    for method in ["area", "replicate", "pen-square", "pen-circle"] {
        let v = json(
            a,
            &format!("/api/raster/thick-line?x0=-2&y0=1&x1=19&y1=9&width=5&method={method}"),
        );
        let cli = printed_pixels(&[
            "raster",
            "thick-line",
            "-2",
            "1",
            "19",
            "9",
            "--width",
            "5",
            "--method",
            method,
        ]);
        assert_eq!(api_pixels(&v), cli, "{method}");
    }
    let v = json(
        a,
        "/api/clip/polygon?vertices=-5,-5+25,3+10,18&window=0,0,20,10",
    );
    let o = grafika(&[
        "clip",
        "polygon",
        "-5,-5 25,3 10,18",
        "--window",
        "0",
        "0",
        "20",
        "10",
        "--trace",
    ]);
    let lines: Vec<String> = stdout(&o).lines().map(String::from).collect();
    let show = |p: &serde_json::Value| {
        let pts: Vec<String> = p
            .as_array()
            .unwrap()
            .iter()
            .map(|q| format!("{},{}", q[0].as_f64().unwrap(), q[1].as_f64().unwrap()))
            .collect();
        if pts.is_empty() {
            "empty".to_string()
        } else {
            pts.join(" ")
        }
    };
    let stages: Vec<String> = v["trace"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| {
            format!(
                "after {}: {}",
                s["edge"].as_str().unwrap(),
                show(&s["polygon"])
            )
        })
        .collect();
    assert_eq!(stages, lines[..lines.len() - 1]);
    assert_eq!(show(&v["polygon"]), lines[lines.len() - 1]);
    // A scene picture is the library's render of it, byte for byte.
    let (status, ct, body) = get(
        a,
        "/api/scene/render?scene=boxes&algorithm=warnock&width=96&height=64",
    );
    assert_eq!((status, ct.as_str()), (200, "image/png"));
    let dir = common::scratch("serve-scene");
    std::fs::write(dir.join("api.png"), &body).unwrap();
    let api = grafika::canvas::Canvas::read_png(dir.join("api.png")).unwrap();
    let scene = grafika::scene::examples::by_name("boxes", None).unwrap();
    let want =
        grafika::visible::render(&scene, grafika::visible::Algorithm::Warnock, 96, 64).unwrap();
    assert_eq!(api.pixels(), want.image.pixels());
    // Orbited as `grafika view`'s drag orbits the camera.
    let (status, _, body) = get(
        a,
        "/api/scene/render?scene=boxes&algorithm=z-buffer&width=96&height=64&turn=30&tilt=-12",
    );
    assert_eq!(status, 200);
    std::fs::write(dir.join("orbited.png"), &body).unwrap();
    let api = grafika::canvas::Canvas::read_png(dir.join("orbited.png")).unwrap();
    let mut orbited = scene.clone();
    orbited.camera.orbit(30.0, -12.0, (96, 64));
    let want =
        grafika::visible::render(&orbited, grafika::visible::Algorithm::ZBuffer, 96, 64).unwrap();
    assert_eq!(api.pixels(), want.image.pixels());
    assert_ne!(
        api.pixels(),
        grafika::visible::render(&scene, grafika::visible::Algorithm::ZBuffer, 96, 64)
            .unwrap()
            .image
            .pixels(),
        "the orbit moves the camera"
    );
    let v = json(
        a,
        "/api/scene/render?scene=whitted&algorithm=ray-trace&width=64&height=48&format=json",
    );
    assert_eq!(v["trace"][0]["counter"], "rays");
    // Pictures: PNG files of the figure.
    for path in [
        "/api/raster/line?x0=0&y0=0&x1=8&y1=3&format=png&scale=10",
        "/api/raster/circle?xc=0&yc=0&r=6&format=png",
        "/api/raster/polygon?vertices=0,0+9,0+4,7&format=png&scale=4",
        "/api/clip/line?x0=0&y0=0&x1=10&y1=10&window=2,2,8,6&format=png",
        "/api/raster/thick-line?x0=0&y0=0&x1=9&y1=4&width=3&format=png",
        "/api/clip/polygon?vertices=-5,-5+25,3+10,18&window=0,0,20,10&format=png",
    ] {
        let (status, ct, body) = get(a, path);
        assert_eq!((status, ct.as_str()), (200, "image/png"), "{path}");
        assert_eq!(&body[..8], b"\x89PNG\r\n\x1a\n", "{path}");
    }
    let (status, ct, body) = get(a, "/");
    assert_eq!((status, ct.as_str()), (200, "text/html; charset=utf-8"));
    assert!(String::from_utf8_lossy(&body).contains("/api/raster/line"));
}

#[test]
fn bad_and_oversized_requests_get_400_with_a_message() {
    let s = serve();
    let a = &s.1;
    for (path, want) in [
        ("/api/raster/line?x0=1&y0=2&x1=3", "missing parameter y1"),
        (
            "/api/raster/line?x0=a&y0=2&x1=3&y1=4",
            "x0=\"a\" is not a whole number",
        ),
        ("/api/raster/line?x0=0&y0=0&x1=9999999&y1=4", "too large"),
        (
            "/api/raster/line?x0=0&y0=0&x1=1&y1=4&algorithm=magic",
            "one of midpoint, dda",
        ),
        ("/api/raster/circle?xc=0&yc=0&r=-3", "radius"),
        ("/api/raster/circle?xc=0&yc=0&r=100000", "too large"),
        (
            "/api/raster/ellipse?xc=0&yc=0&a=3&b=NaN",
            "not a whole number",
        ),
        ("/api/raster/polygon?vertices=0,0+1e9,0+5,5", "too large"),
        ("/api/raster/polygon?vertices=0,0+x,0+5,5", "x"),
        (
            "/api/raster/polygon?vertices=0,0+3,0+5,5&rule=odd",
            "one of even-odd, nonzero",
        ),
        (
            "/api/clip/line?x0=0&y0=0&x1=1&y1=1&window=1,2,3",
            "four numbers",
        ),
        (
            "/api/clip/line?x0=0&y0=0&x1=1&y1=1&window=5,5,1,1",
            "min < max",
        ),
        (
            "/api/clip/line?x0=inf&y0=0&x1=1&y1=1&window=0,0,2,2",
            "not finite",
        ),
        (
            "/api/raster/line?x0=0&y0=0&x1=8&y1=3&format=png&scale=100000",
            "scale",
        ),
        ("/api/raster/line?x0=%ZZ", "escape"),
        (
            "/api/raster/thick-line?x0=0&y0=0&x1=9&y1=4&width=1000",
            "too large",
        ),
        (
            "/api/raster/thick-line?x0=0&y0=0&x1=9&y1=4&width=2.5&method=replicate",
            "whole number",
        ),
        ("/api/clip/polygon?vertices=0,0+5,5+q&window=0,0,2,2", "q"),
        ("/api/scene/render?scene=moon", "one of whitted"),
        ("/api/scene/render?scene=boxes&width=5000", "from 16 to 640"),
        (
            "/api/scene/render?scene=boxes&algorithm=paint",
            "one of z-buffer",
        ),
        ("/api/scene/render?scene=whitted&algorithm=roberts", "plane"),
        ("/api/scene/render?scene=boxes&turn=x", "turn"),
        ("/api/scene/render?scene=boxes&tilt=1e9", "too large"),
        ("/api/project?kind=fisheye", "one of ortho, frustum"),
        ("/api/project", "missing parameter kind"),
        ("/api/project?kind=frustum&left=1", "--right"),
        ("/api/project?kind=front&left=--help", "not a number"),
        ("/api/project?kind=front&help=", "not a number"),
        (
            "/api/project?kind=front&zoom=2",
            "unexpected argument '--zoom'",
        ),
        ("/api/project?kind=isometric&octant=1,1", "3 values"),
        ("/api/project?kind=perspective-d&d=0", "d = 0"),
        (
            "/api/project?kind=rotate&angle=nan&axis=0,1,0",
            "not finite",
        ),
        ("/api/project?kind=front&at=1,2", "three numbers"),
        ("/api/project?kind=front&size=-1", "positive"),
        ("/api/project?kind=front&at=1e300,0,0", "too large"),
    ] {
        let (status, ct, body) = get(a, path);
        let text = String::from_utf8_lossy(&body).into_owned();
        assert_eq!(status, 400, "{path}: {text}");
        assert_eq!(ct, "application/json", "{path}");
        let v: serde_json::Value = serde_json::from_str(&text).unwrap();
        let message = v["error"].as_str().unwrap_or_default();
        assert!(message.contains(want), "{path}: {message}");
    }
    let (status, _, _) = get(a, "/nowhere");
    assert_eq!(status, 404);
    // A long polygon is refused, not drawn.
    let many: Vec<String> = (0..2000)
        .map(|k| format!("{},{}", k % 500, (k * 7) % 500))
        .collect();
    let (status, _, body) = get(
        a,
        &format!("/api/raster/polygon?vertices={}", many.join("+")),
    );
    assert_eq!(status, 400, "{}", String::from_utf8_lossy(&body));
}

#[test]
fn a_hundred_requests_at_once_all_succeed() {
    let s = serve();
    let a = s.1.clone();
    let want = json(&a, "/api/raster/circle?xc=0&yc=0&r=40");
    let threads: Vec<_> = (0..100)
        .map(|k| {
            let a = a.clone();
            std::thread::spawn(move || {
                if k % 2 == 0 {
                    json(&a, "/api/raster/circle?xc=0&yc=0&r=40")
                } else {
                    json(&a, &format!("/api/raster/line?x0=0&y0=0&x1={k}&y1=7"))
                }
            })
        })
        .collect();
    for (k, t) in threads.into_iter().enumerate() {
        let v = t.join().expect("the request thread");
        if k % 2 == 0 {
            assert_eq!(v, want);
        } else {
            assert_eq!(v["pixels"].as_array().unwrap().len(), k.max(7) + 1);
        }
    }
}

/// The explorer's projection page's kinds with the arguments it starts them with.
const PROJECTIONS: [(&str, &str); 20] = [
    ("perspective", "fovy=50&aspect=1&near=1&far=200&at=0,0,-40"),
    ("frustum", "left=-1&right=1&bottom=-1&top=1&near=2&far=100&at=0,0,-40"),
    ("ortho", "left=-20&right=20&bottom=-20&top=20&near=-50&far=50"),
    ("ortho2d", "left=-20&right=20&bottom=-20&top=20"),
    ("look-at", "eye=30,20,40&center=0,0,0&up=0,1,0&size=14"),
    ("rotate", "angle=30&axis=0,1,0"),
    ("viewport", "rect=0,0,32,32&near=0&far=1&size=1"),
    ("perspective-d", "d=30&at=0,0,40"),
    ("perspective-zero", "d=40&at=0,0,30"),
    ("orthographic", ""),
    ("general", "zp=0&q=40&dop=0,0,-1&at=0,0,30"),
    ("front", ""),
    ("top", "size=14"),
    ("side", "size=14"),
    ("axonometric", "about-y=30&about-x=20"),
    ("isometric", "octant=1,1,1&size=14"),
    ("cavalier", "phi=30&at=0,-3,0&size=12"),
    ("cabinet", "phi=30&at=0,-2,0&size=14"),
    (
        "phigs",
        "vrp=0,0,0&vpn=0,0,1&vup=0,1,0&prp=0,0,60&window=-20,20,-20,20&front=30&back=-30&perspective=1",
    ),
    ("canonical-to-parallel", "z-min=-0.3&at=0,0.05,-0.6&size=0.3"),
];

#[test]
fn projections_are_grafika_project_s_matrices_applied_to_the_house() {
    let s = serve();
    let a = &s.1;
    for (kind, args) in PROJECTIONS {
        let v = json(
            a,
            &format!("/api/project?kind={kind}&{args}&turn=30&tilt=15"),
        );
        // The matrix is the one `grafika project` prints for the same arguments.
        let mut cli_args = vec!["project".to_string(), kind.to_string()];
        for pair in args.split('&').filter(|p| !p.is_empty()) {
            let (k, val) = pair.split_once('=').unwrap();
            if matches!(k, "at" | "size") {
                continue;
            }
            if k == "perspective" {
                cli_args.push("--perspective".into());
                continue;
            }
            cli_args.push(format!("--{k}"));
            cli_args.extend(val.split(',').map(String::from));
        }
        let cli_args: Vec<&str> = cli_args.iter().map(String::as_str).collect();
        let cli = printed_matrix(&cli_args);
        let m: Vec<Vec<f64>> = v["matrix"]
            .as_array()
            .unwrap()
            .iter()
            .map(|r| {
                r.as_array()
                    .unwrap()
                    .iter()
                    .map(|x| x.as_f64().unwrap())
                    .collect()
            })
            .collect();
        assert_eq!(m, cli, "{kind}");
        // Each vertex: its homogeneous image is the matrix times the world point, then divided.
        let rows = v["trace"].as_array().unwrap();
        assert_eq!(rows.len(), 10, "{kind}: the house's vertices");
        let f = |r: &serde_json::Value, k: &str| r[k].as_f64().unwrap();
        let mut inside = 0;
        for r in rows {
            let h = common::apply(&m, [f(r, "x"), f(r, "y"), f(r, "z")]);
            for (i, k) in ["xh", "yh", "zh", "w"].iter().enumerate() {
                assert!(
                    (h[i] - f(r, k)).abs() <= 1e-9 * (1.0 + h[i].abs()),
                    "{kind} {k}: {r}"
                );
            }
            assert!(h[3] > 0.0, "{kind}: every vertex is in front: {r}");
            assert!((f(r, "x/w") - h[0] / h[3]).abs() < 1e-9 * (1.0 + f(r, "x/w").abs()));
            assert!((f(r, "y/w") - h[1] / h[3]).abs() < 1e-9 * (1.0 + f(r, "y/w").abs()));
            // The vertex's grid cell is drawn when it is on the grid.
            let g = (f(r, "grid x").round() as i64, f(r, "grid y").round() as i64);
            if (0..32).contains(&g.0) && (0..32).contains(&g.1) {
                inside += 1;
                assert!(api_pixels(&v).contains(&g), "{kind}: vertex {r} not drawn");
            }
        }
        assert_eq!(
            inside, 10,
            "{kind}: the page's arguments frame the whole house"
        );
        // An edge is the midpoint line between its ends' cells (all of it on the grid here).
        let edge = &v["edges"][0];
        let end = |i: &serde_json::Value| {
            let r = &rows[i.as_u64().unwrap() as usize];
            (f(r, "grid x").round() as i64).to_string()
                + " "
                + &(f(r, "grid y").round() as i64).to_string()
        };
        let (e0, e1) = (end(&edge[0]), end(&edge[1]));
        let mut line: Vec<&str> = vec!["raster", "line"];
        line.extend(e0.split(' '));
        line.extend(e1.split(' '));
        let drawn = api_pixels(&v);
        for p in printed_pixels(&line) {
            assert!(drawn.contains(&p), "{kind}: {p:?} of the edge {edge}");
        }
    }
    // Behind the centre of projection: those vertices have no image, their edges are not drawn.
    let v = json(a, "/api/project?kind=perspective-d&d=30&at=0,0,0");
    let rows = v["trace"].as_array().unwrap();
    let behind = rows
        .iter()
        .filter(|r| r["w"].as_f64().unwrap() <= 0.0)
        .count();
    assert!(behind > 0 && behind < 10, "{behind}");
    for (r, p) in rows.iter().zip(v["points"].as_array().unwrap()) {
        assert_eq!(r["w"].as_f64().unwrap() <= 0.0, p.is_null(), "{r}");
    }
}
