//! The figure endpoints: lines, circles, ellipses, polygons, thick lines, clipping.

use grafika::canvas::Pixel;
use grafika::clip::Window;
use grafika::figure::GridFigure;
use grafika::math::vec2;
use grafika::raster::fill::{self, EdgeTable, FillRule};
use grafika::raster::{circle, ellipse, line};
use serde_json::json;

use super::*;

pub(super) fn raster_line(q: &Query) -> Result<Reply, String> {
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

pub(super) fn raster_circle(q: &Query) -> Result<Reply, String> {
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

pub(super) fn raster_ellipse(q: &Query) -> Result<Reply, String> {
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

pub(super) fn raster_polygon(q: &Query) -> Result<Reply, String> {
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

pub(super) fn raster_thick_line(q: &Query) -> Result<Reply, String> {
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

pub(super) fn clip_polygon(q: &Query) -> Result<Reply, String> {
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

pub(super) fn clip_line(q: &Query) -> Result<Reply, String> {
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
        (
            steps
                .iter()
                .enumerate()
                .map(|(k, text)| json!({ "step": k, "text": text }))
                .collect(),
            json!(["step", "text"]),
        ),
        &[("segment", json!(segment.map(|(a, b)| [a.x, a.y, b.x, b.y])))],
    ))
}
