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
//! with `format=json` the counters as the trace),
//! `/api/project?kind=KIND&OPTION=VALUE…&at=X,Y,Z&size=&turn=&tilt=` (Foley's house by one of
//! `grafika project`'s matrices, the options read by the command's own parser: the `matrix`,
//! a trace row per vertex, the `edges`, the grid `points`, the edges' pixels; see
//! `views::project`).
//! JSON: `{"pixels": [[x, y], …], "trace": [{column: value, …}, …], "columns": [names in
//! the CLI's order]}` (a polygon adds `"edge_table"` and `"edge_table_columns"`, a clipped line
//! `"segment"`, its trace rows the CLI's lines as `{"step", "text"}`). A bad parameter is HTTP 400 with
//! `{"error": "…"}`; sizes are capped ([`LIMIT`], [`RADIUS_LIMIT`], [`POLYGON_LIMIT`],
//! [`SCALE_LIMIT`]) so that every answer is bounded.

use std::collections::HashMap;

use grafika::canvas::Pixel;
use grafika::raster::TraceRow;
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
const PAGE: &str = include_str!("../../web/index.html");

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

mod figures;
mod views;
use figures::*;
use views::*;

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
        "/api/project" => project,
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
