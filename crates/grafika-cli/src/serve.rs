//! `grafika serve`: the web explorer's server — one page (embedded: `web/index.html`) and a
//! JSON/PNG API over the library, the same pixels and trace rows as `grafika raster … --trace`
//! and `grafika clip line --trace`. Requests are answered by [`handle`], a function of the URL
//! alone; [`run`] serves it over HTTP on 127.0.0.1 by default, four requests at a time.
//!
//! Endpoints (GET; add `format=png&scale=K` for the magnified picture instead of JSON):
//! `/api/raster/line?x0=&y0=&x1=&y1=&algorithm=midpoint|dda`,
//! `/api/raster/circle?xc=&yc=&r=&algorithm=midpoint|midpoint2|polar|explicit`,
//! `/api/raster/ellipse?xc=&yc=&a=&b=`,
//! `/api/raster/polygon?vertices=X,Y+X,Y…[;X,Y+…]&rule=even-odd|nonzero`,
//! `/api/raster/thick-line?x0=&y0=&x1=&y1=&width=&method=replicate|pen-square|pen-circle|area`
//! (no trace),
//! `/api/clip/line?x0=&y0=&x1=&y1=&window=XMIN,YMIN,XMAX,YMAX&algorithm=cohen-sutherland|liang-barsky|cyrus-beck|equations`,
//! `/api/clip/polygon?vertices=X,Y+…&window=…` (Sutherland–Hodgman: the polygon after each
//! window edge, and the result as `"polygon"`),
//! `/api/scene/render?scene=whitted|boxes|shadows|sphere-field|terrain&algorithm=…&width=&height=`
//! (a small example scene by any visible-surface, ray-tracing or hidden-line algorithm: PNG, or
//! with `format=json` the counters as the trace).
//! JSON: `{"pixels": [[x, y], …], "trace": [{column: value, …}, …], "columns": [names in
//! the CLI's order]}` (a polygon adds `"edge_table"` and `"edge_table_columns"`, a clipped line
//! `"segment"`; its trace is the CLI's lines of text). A bad parameter is HTTP 400 with
//! `{"error": "…"}`; sizes are capped ([`LIMIT`], [`RADIUS_LIMIT`], [`POLYGON_LIMIT`],
//! [`SCALE_LIMIT`]) so that every answer is bounded.

use std::collections::HashMap;

use grafika::canvas::Pixel;
use grafika::clip::Window;
use grafika::figure::GridFigure;
use grafika::math::vec2;
use grafika::raster::fill::{self, EdgeTable, FillRule};
use grafika::raster::{circle, ellipse, line, TraceRow};
use serde_json::{json, Value};

/// The largest |coordinate| of a line's ends (and a clipped line's).
pub const LIMIT: i64 = 65_536;
/// The largest circle radius or ellipse semi-axis.
pub const RADIUS_LIMIT: i64 = 4_096;
/// The largest |coordinate| of a polygon vertex (its fill has at most 1024² pixels).
pub const POLYGON_LIMIT: f64 = 512.0;
/// The most vertices of a polygon.
pub const VERTEX_LIMIT: usize = 1_000;
/// The largest |coordinate| of a thick line's ends.
pub const THICK_LIMIT: i64 = 4_096;
/// The widest thick line.
pub const WIDTH_LIMIT: f64 = 64.0;
/// The largest magnification of a picture.
pub const SCALE_LIMIT: u32 = 64;

/// The page.
const PAGE: &str = include_str!("../web/index.html");

/// An answer: status, content type, body.
#[derive(Debug, Clone, PartialEq)]
pub struct Reply {
    /// HTTP status.
    pub status: u16,
    /// Content-Type.
    pub content_type: &'static str,
    /// The body.
    pub body: Vec<u8>,
}

impl Reply {
    fn json(v: &Value) -> Reply {
        Reply {
            status: 200,
            content_type: "application/json",
            body: v.to_string().into_bytes(),
        }
    }

    fn error(status: u16, message: &str) -> Reply {
        Reply {
            status,
            content_type: "application/json",
            body: json!({ "error": message }).to_string().into_bytes(),
        }
    }
}

/// `%XX` decoded (a `+` stays a `+`: it separates a polygon's vertices).
fn decode(s: &str) -> Result<String, String> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut k = 0;
    while k < b.len() {
        if b[k] == b'%' {
            let hex = s
                .get(k + 1..k + 3)
                .and_then(|h| u8::from_str_radix(h, 16).ok())
                .ok_or_else(|| format!("a bad escape at {k} of the query"))?;
            out.push(hex);
            k += 3;
        } else {
            out.push(b[k]);
            k += 1;
        }
    }
    String::from_utf8(out).map_err(|_| "the query is not UTF-8".to_string())
}

/// The query's parameters.
struct Query(HashMap<String, String>);

impl Query {
    fn parse(q: &str) -> Result<Query, String> {
        let mut m = HashMap::new();
        for pair in q.split('&').filter(|p| !p.is_empty()) {
            let (k, v) = pair.split_once('=').unwrap_or((pair, ""));
            m.insert(decode(k)?, decode(v)?);
        }
        Ok(Query(m))
    }

    fn text(&self, name: &str) -> Result<&str, String> {
        self.0
            .get(name)
            .map(String::as_str)
            .ok_or_else(|| format!("missing parameter {name}"))
    }

    fn or<'a>(&'a self, name: &str, default: &'a str) -> &'a str {
        self.0.get(name).map_or(default, String::as_str)
    }

    /// A whole number in [-limit, limit].
    fn int(&self, name: &str, limit: i64) -> Result<i64, String> {
        let t = self.text(name)?;
        let v: i64 = t
            .trim()
            .parse()
            .map_err(|_| format!("{name}=\"{t}\" is not a whole number"))?;
        if v.abs() > limit {
            return Err(format!("{name}={v} is too large (at most {limit} in size)"));
        }
        Ok(v)
    }

    /// A finite number in [-limit, limit].
    fn number(&self, name: &str, limit: f64) -> Result<f64, String> {
        let t = self.text(name)?;
        number(t, name, limit)
    }
}

fn number(t: &str, name: &str, limit: f64) -> Result<f64, String> {
    let v: f64 = t
        .trim()
        .parse()
        .map_err(|_| format!("{name}: \"{t}\" is not a number"))?;
    if !v.is_finite() {
        return Err(format!("{name}: \"{t}\" is not finite"));
    }
    if v.abs() > limit {
        return Err(format!(
            "{name}: {v} is too large (at most {limit} in size)"
        ));
    }
    Ok(v)
}

/// A trace cell as JSON: a number where it is one, null for "-", the text otherwise.
fn cell(c: &str) -> Value {
    if c == "-" {
        return Value::Null;
    }
    if let Ok(v) = c.parse::<i64>() {
        return json!(v);
    }
    match c.parse::<f64>() {
        Ok(v) if v.is_finite() => json!(v),
        _ => json!(c),
    }
}

/// The rows of a trace as objects keyed by the column names, and the names in the CLI's order
/// (the objects do not keep it).
fn rows<R: TraceRow>(rows: impl Iterator<Item = R>) -> (Value, Value) {
    let rows = Value::Array(
        rows.map(|r| {
            let mut o = serde_json::Map::new();
            for (h, c) in R::HEADER.iter().zip(r.cells()) {
                o.insert(h.to_string(), cell(&c));
            }
            Value::Object(o)
        })
        .collect(),
    );
    (rows, json!(R::HEADER))
}

/// The JSON answer: `pixels`, `trace` and its `columns`, and `more` fields.
fn answer(pixels: Value, (trace, columns): (Value, Value), more: &[(&str, Value)]) -> Reply {
    let mut o = serde_json::Map::new();
    o.insert("pixels".into(), pixels);
    o.insert("trace".into(), trace);
    o.insert("columns".into(), columns);
    for (k, v) in more {
        o.insert(k.to_string(), v.clone());
    }
    Reply::json(&Value::Object(o))
}

fn pixels(p: impl Iterator<Item = Pixel>) -> Value {
    Value::Array(p.map(|p| json!([p.x, p.y])).collect())
}

/// The PNG answer of a figure, when the query asks for one.
fn png_of(
    q: &Query,
    make: impl FnOnce(u32) -> Result<grafika::Canvas, String>,
) -> Option<Result<Reply, String>> {
    if q.or("format", "json") != "png" {
        return None;
    }
    Some((|| {
        let scale = q.or("scale", "20");
        let scale: u32 = scale
            .parse()
            .ok()
            .filter(|k| (1..=SCALE_LIMIT).contains(k))
            .ok_or_else(|| {
                format!("scale=\"{scale}\" must be a whole number from 1 to {SCALE_LIMIT}")
            })?;
        let picture = make(scale)?;
        let body = picture.to_png().map_err(|e| e.to_string())?;
        Ok(Reply {
            status: 200,
            content_type: "image/png",
            body,
        })
    })())
}

fn raster_line(q: &Query) -> Result<Reply, String> {
    let (x0, y0, x1, y1) = (
        q.int("x0", LIMIT)? as i32,
        q.int("y0", LIMIT)? as i32,
        q.int("x1", LIMIT)? as i32,
        q.int("y1", LIMIT)? as i32,
    );
    let (p0, p1) = (Pixel::new(x0, y0), Pixel::new(x1, y1));
    let dda = match q.or("algorithm", "midpoint") {
        "midpoint" => false,
        "dda" => true,
        other => return Err(format!("algorithm=\"{other}\": one of midpoint, dda")),
    };
    let all = || -> Box<dyn Iterator<Item = Pixel>> {
        if dda {
            Box::new(line::Dda::new(p0, p1))
        } else {
            Box::new(line::Midpoint::new(p0, p1))
        }
    };
    let ideal = vec![
        (f64::from(x0), f64::from(y0)),
        (f64::from(x1), f64::from(y1)),
    ];
    if let Some(r) = png_of(q, |scale| {
        let extent = GridFigure::fit([p0, p1], &ideal, 1);
        crate::raster::figure(all(), extent, scale, vec![ideal.clone()])
    }) {
        return r;
    }
    let trace = if dda {
        rows(line::Dda::new(p0, p1).trace())
    } else {
        rows(line::Midpoint::new(p0, p1).trace())
    };
    Ok(answer(pixels(all()), trace, &[]))
}

fn raster_circle(q: &Query) -> Result<Reply, String> {
    let (xc, yc, r) = (
        q.int("xc", LIMIT)? as i32,
        q.int("yc", LIMIT)? as i32,
        q.int("r", RADIUS_LIMIT)?,
    );
    let (alg, second) = match q.or("algorithm", "midpoint") {
        "midpoint" => (circle::Algorithm::Midpoint, false),
        "midpoint2" => (circle::Algorithm::Midpoint2, true),
        "polar" => (circle::Algorithm::Polar, false),
        "explicit" => (circle::Algorithm::Explicit, false),
        other => {
            return Err(format!(
                "algorithm=\"{other}\": one of midpoint, midpoint2, polar, explicit"
            ))
        }
    };
    let err = |e: grafika::Error| e.to_string();
    circle::circle(alg, (xc, yc), r).map_err(err)?;
    let all = || circle::circle(alg, (xc, yc), r).expect("checked above");
    if let Some(reply) = png_of(q, |scale| ellipse_figure(all(), (xc, yc), r, r, scale)) {
        return reply;
    }
    let trace = match alg {
        circle::Algorithm::Midpoint | circle::Algorithm::Midpoint2 => {
            rows(circle::midpoint_trace(r, second).map_err(err)?)
        }
        circle::Algorithm::Polar => rows(circle::polar_trace(r).map_err(err)?),
        circle::Algorithm::Explicit => rows(circle::explicit_trace(r).map_err(err)?),
    };
    Ok(answer(pixels(all()), trace, &[]))
}

fn ellipse_figure(
    p: impl Iterator<Item = Pixel>,
    (xc, yc): (i32, i32),
    a: i64,
    b: i64,
    scale: u32,
) -> Result<grafika::Canvas, String> {
    let (x, y, af, bf) = (f64::from(xc), f64::from(yc), a as f64, b as f64);
    let extent = GridFigure::fit([], &[(x - af, y - bf), (x + af, y + bf)], 1);
    let n = crate::raster::curve_points(af.max(bf));
    crate::raster::figure(
        p,
        extent,
        scale,
        vec![grafika::figure::ellipse_points(x, y, af, bf, n)],
    )
}

fn raster_ellipse(q: &Query) -> Result<Reply, String> {
    let (xc, yc, a, b) = (
        q.int("xc", LIMIT)? as i32,
        q.int("yc", LIMIT)? as i32,
        q.int("a", RADIUS_LIMIT)?,
        q.int("b", RADIUS_LIMIT)?,
    );
    let err = |e: grafika::Error| e.to_string();
    ellipse::ellipse((xc, yc), a, b).map_err(err)?;
    let all = || ellipse::ellipse((xc, yc), a, b).expect("checked above");
    if let Some(reply) = png_of(q, |scale| ellipse_figure(all(), (xc, yc), a, b, scale)) {
        return reply;
    }
    let trace = rows(ellipse::trace(a, b).map_err(err)?);
    Ok(answer(pixels(all()), trace, &[]))
}

fn raster_polygon(q: &Query) -> Result<Reply, String> {
    let text = q.text("vertices")?.replace('+', " ");
    let contours = crate::area::parse_contours(&text)?;
    let count: usize = contours.iter().map(Vec::len).sum();
    if count > VERTEX_LIMIT {
        return Err(format!("{count} vertices: at most {VERTEX_LIMIT}"));
    }
    for &(x, y) in contours.iter().flatten() {
        number(&x.to_string(), "a vertex's x", POLYGON_LIMIT)?;
        number(&y.to_string(), "a vertex's y", POLYGON_LIMIT)?;
    }
    let rule = match q.or("rule", "even-odd") {
        "even-odd" => FillRule::EvenOdd,
        "nonzero" => FillRule::NonZero,
        other => return Err(format!("rule=\"{other}\": one of even-odd, nonzero")),
    };
    let et = EdgeTable::new(&contours, rule).map_err(|e| e.to_string())?;
    let all = || fill::pixels_of(et.spans());
    if let Some(reply) = png_of(q, |scale| {
        let points: Vec<(f64, f64)> = contours.iter().flatten().copied().collect();
        let extent = GridFigure::fit([], &points, 1);
        let ideal = contours.iter().cloned().map(crate::area::closed).collect();
        crate::raster::figure(all(), extent, scale, ideal)
    }) {
        return reply;
    }
    let (entries, entry_columns) = rows(et.entries().into_iter());
    Ok(answer(
        pixels(all()),
        rows(et.trace()),
        &[
            ("edge_table", entries),
            ("edge_table_columns", entry_columns),
        ],
    ))
}

fn raster_thick_line(q: &Query) -> Result<Reply, String> {
    let l = THICK_LIMIT;
    let ends = [
        q.int("x0", l)? as i32,
        q.int("y0", l)? as i32,
        q.int("x1", l)? as i32,
        q.int("y1", l)? as i32,
    ];
    let width = q.number("width", WIDTH_LIMIT)?;
    use crate::area::ThickMethod;
    let method = match q.or("method", "area") {
        "replicate" => ThickMethod::Replicate,
        "pen-square" => ThickMethod::PenSquare,
        "pen-circle" => ThickMethod::PenCircle,
        "area" => ThickMethod::Area,
        other => {
            return Err(format!(
                "method=\"{other}\": one of replicate, pen-square, pen-circle, area"
            ))
        }
    };
    let (p, ideal) = crate::area::thick_line(ends, width, method, None)?;
    if let Some(reply) = png_of(q, |scale| {
        let extent = GridFigure::fit(p.iter().copied(), &ideal[1], 1);
        crate::raster::figure(p.iter().copied(), extent, scale, ideal.clone())
    }) {
        return reply;
    }
    Ok(answer(pixels(p.into_iter()), (json!([]), json!([])), &[]))
}

/// The window of a clipping request.
fn window_of(q: &Query) -> Result<Window, String> {
    let l = LIMIT as f64;
    let w: Vec<f64> = q
        .text("window")?
        .split(',')
        .map(|v| number(v, "window", l))
        .collect::<Result<_, _>>()?;
    if w.len() != 4 {
        return Err("window=XMIN,YMIN,XMAX,YMAX: four numbers".into());
    }
    Window::new(w[0], w[1], w[2], w[3]).map_err(|e| e.to_string())
}

fn clip_polygon(q: &Query) -> Result<Reply, String> {
    let window = window_of(q)?;
    let text = q.text("vertices")?.replace('+', " ");
    let points: Vec<grafika::math::Vec2> = text
        .split_whitespace()
        .map(|pair| {
            let (x, y) = crate::area::parse_vertex(pair)?;
            Ok(vec2(
                number(&x.to_string(), "a vertex's x", LIMIT as f64)?,
                number(&y.to_string(), "a vertex's y", LIMIT as f64)?,
            ))
        })
        .collect::<Result<_, String>>()?;
    if points.len() > VERTEX_LIMIT {
        return Err(format!("{} vertices: at most {VERTEX_LIMIT}", points.len()));
    }
    let (clipped, stages) = grafika::clip::polygon::sutherland_hodgman(&points, &window);
    if let Some(reply) = png_of(q, |_| {
        crate::geometry::clip_picture(&window, &points, true, &clipped)
    }) {
        return reply;
    }
    let xy = |v: &[grafika::math::Vec2]| json!(v.iter().map(|p| [p.x, p.y]).collect::<Vec<_>>());
    let trace: Vec<Value> = stages
        .iter()
        .map(|(edge, pts)| json!({ "edge": edge.to_string(), "polygon": xy(pts) }))
        .collect();
    Ok(answer(
        json!([]),
        (json!(trace), json!(["edge", "polygon"])),
        &[("polygon", xy(&clipped))],
    ))
}

fn clip_line(q: &Query) -> Result<Reply, String> {
    let l = LIMIT as f64;
    let (x0, y0, x1, y1) = (
        q.number("x0", l)?,
        q.number("y0", l)?,
        q.number("x1", l)?,
        q.number("y1", l)?,
    );
    let window = window_of(q)?;
    use grafika::clip::line::Algorithm;
    let alg = match q.or("algorithm", "cohen-sutherland") {
        "cohen-sutherland" => Algorithm::CohenSutherland,
        "liang-barsky" => Algorithm::LiangBarsky,
        "cyrus-beck" => Algorithm::CyrusBeck,
        "equations" => Algorithm::Equations,
        other => {
            return Err(format!(
            "algorithm=\"{other}\": one of cohen-sutherland, liang-barsky, cyrus-beck, equations"
        ))
        }
    };
    let (p0, p1) = (vec2(x0, y0), vec2(x1, y1));
    let (segment, steps) = grafika::clip::line::clip(alg, p0, p1, &window);
    if let Some(reply) = png_of(q, |_| {
        let result: Vec<_> = segment.map(|(a, b)| vec![a, b]).unwrap_or_default();
        crate::geometry::clip_picture(&window, &[p0, p1], false, &result)
    }) {
        return reply;
    }
    // The visible part's pixels: the midpoint line between its rounded ends.
    let visible = match segment {
        Some((a, b)) => {
            let px = |v: f64| v.round() as i32;
            pixels(line::Midpoint::new(
                Pixel::new(px(a.x), px(a.y)),
                Pixel::new(px(b.x), px(b.y)),
            ))
        }
        None => json!([]),
    };
    Ok(answer(
        visible,
        (json!(steps), json!(["step"])),
        &[("segment", json!(segment.map(|(a, b)| [a.x, a.y, b.x, b.y])))],
    ))
}

/// The example scenes the scene page offers, with the sizes it renders them at.
const SCENES: [(&str, Option<usize>); 5] = [
    ("whitted", None),
    ("boxes", None),
    ("shadows", None),
    ("sphere-field", Some(64)),
    ("terrain", Some(2_000)),
];
/// The largest scene picture.
pub const SCENE_LIMIT: (i64, i64) = (640, 480);

/// A small example scene rendered by a visible-surface algorithm, the ray tracer or a
/// hidden-line algorithm: the PNG, or with `format=json` the algorithm's counters and the time.
fn scene_render(q: &Query) -> Result<Reply, String> {
    let name = q.or("scene", "whitted");
    let &(_, n) = SCENES.iter().find(|(s, _)| *s == name).ok_or_else(|| {
        let names: Vec<&str> = SCENES.iter().map(|s| s.0).collect();
        format!("scene=\"{name}\": one of {}", names.join(", "))
    })?;
    let scene = grafika::scene::examples::by_name(name, n).expect("a known example");
    let size = |key: &str, limit: i64, default: &str| -> Result<u32, String> {
        let t = q.or(key, default);
        t.parse::<i64>()
            .ok()
            .filter(|v| (16..=limit).contains(v))
            .map(|v| v as u32)
            .ok_or_else(|| format!("{key}=\"{t}\" must be a whole number from 16 to {limit}"))
    };
    let (w, h) = (
        size("width", SCENE_LIMIT.0, "320")?,
        size("height", SCENE_LIMIT.1, "240")?,
    );
    let algorithm = q.or("algorithm", "z-buffer");
    let start = std::time::Instant::now();
    let err = |e: grafika::Error| e.to_string();
    let (image, stats) = if let Some(a) = grafika::visible::Algorithm::from_name(algorithm) {
        let r = grafika::visible::render(&scene, a, w, h).map_err(err)?;
        (r.image, r.stats)
    } else if let Some(a) = grafika::hidden::Algorithm::from_name(algorithm) {
        let r = grafika::hidden::lines(&scene, a, w, h, 4.0).map_err(err)?;
        let image = r
            .drawing(grafika::hidden::Hidden::None)
            .to_canvas(&grafika::drawing::Pen::default())
            .map_err(err)?;
        (image, r.stats)
    } else if algorithm == "ray-trace" {
        let r = grafika::trace::render(
            &scene,
            w,
            h,
            &grafika::trace::Options::default(),
            grafika::visible::NO_PROGRESS,
        )
        .map_err(err)?;
        let mut stats = grafika::visible::Stats::default();
        stats.add("rays", r.counts.total());
        (r.image, stats)
    } else {
        return Err(format!(
            "algorithm=\"{algorithm}\": one of z-buffer, depth-sort, bsp, warnock, scanline, ray-cast, ray-trace, roberts, appel, haloed"
        ));
    };
    if q.or("format", "png") == "json" {
        let stats: Vec<Value> = stats
            .entries
            .iter()
            .map(|(k, v)| json!({ "counter": k, "value": v }))
            .collect();
        return Ok(answer(
            json!([]),
            (json!(stats), json!(["counter", "value"])),
            &[("milliseconds", json!(start.elapsed().as_millis() as u64))],
        ));
    }
    Ok(Reply {
        status: 200,
        content_type: "image/png",
        body: image.to_png().map_err(err)?,
    })
}

/// The answer to a GET of `url` (path and query).
pub fn handle(url: &str) -> Reply {
    let (path, query) = url.split_once('?').unwrap_or((url, ""));
    if path == "/" || path == "/index.html" {
        return Reply {
            status: 200,
            content_type: "text/html; charset=utf-8",
            body: PAGE.as_bytes().to_vec(),
        };
    }
    let route: fn(&Query) -> Result<Reply, String> = match path {
        "/api/raster/line" => raster_line,
        "/api/raster/circle" => raster_circle,
        "/api/raster/ellipse" => raster_ellipse,
        "/api/raster/polygon" => raster_polygon,
        "/api/raster/thick-line" => raster_thick_line,
        "/api/clip/line" => clip_line,
        "/api/clip/polygon" => clip_polygon,
        "/api/scene/render" => scene_render,
        _ => return Reply::error(404, &format!("no such page: {path}")),
    };
    match Query::parse(query).and_then(|q| route(&q)) {
        Ok(r) => r,
        Err(e) => Reply::error(400, &e),
    }
}

/// Serves [`handle`] on `host:port` (port 0: any free one) until killed; prints
/// `listening on http://HOST:PORT/` first, and opens it in a browser with `open`.
pub fn run(host: &str, port: u16, open: bool) -> Result<(), String> {
    let server =
        tiny_http::Server::http((host, port)).map_err(|e| format!("{host}:{port}: {e}"))?;
    let addr = server
        .server_addr()
        .to_ip()
        .ok_or("the server has no IP address")?;
    let url = format!("http://{addr}/");
    println!("listening on {url}");
    use std::io::Write;
    let _ = std::io::stdout().flush();
    if open {
        if let Err(e) = std::process::Command::new("xdg-open").arg(&url).spawn() {
            eprintln!("could not open a browser (xdg-open: {e}); open {url}");
        }
    }
    let server = std::sync::Arc::new(server);
    let workers: Vec<_> = (0..4)
        .map(|_| {
            let server = server.clone();
            std::thread::spawn(move || {
                while let Ok(request) = server.recv() {
                    let reply = if *request.method() == tiny_http::Method::Get {
                        handle(request.url())
                    } else {
                        Reply::error(405, "only GET")
                    };
                    let header = tiny_http::Header::from_bytes(
                        &b"Content-Type"[..],
                        reply.content_type.as_bytes(),
                    )
                    .expect("a valid header");
                    let response = tiny_http::Response::from_data(reply.body)
                        .with_status_code(reply.status)
                        .with_header(header);
                    let _ = request.respond(response);
                }
            })
        })
        .collect();
    for w in workers {
        let _ = w.join();
    }
    Ok(())
}
