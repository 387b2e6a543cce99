//! The view endpoints: a scene by any renderer, and the projections of `grafika project`.

use serde_json::{json, Value};

use super::*;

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
/// hidden-line algorithm, its camera orbited `turn` degrees about up and `tilt` about right
/// ([`grafika::scene::Camera::orbit`]): the PNG, or with `format=json` the algorithm's
/// counters and the time.
pub(super) fn scene_render(q: &Query) -> Result<Reply, String> {
    let name = q.or("scene", "whitted");
    let &(_, n) = SCENES.iter().find(|(s, _)| *s == name).ok_or_else(|| {
        let names: Vec<&str> = SCENES.iter().map(|s| s.0).collect();
        format!("scene=\"{name}\": one of {}", names.join(", "))
    })?;
    let mut scene = grafika::scene::examples::by_name(name, n).expect("a known example");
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
    // The camera orbited about the point it looks at, as `grafika view`'s drag does.
    let turn = number(q.or("turn", "0"), "turn", 3600.0)?;
    let tilt = number(q.or("tilt", "0"), "tilt", 3600.0)?;
    scene.camera.orbit(turn, tilt, (w, h));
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

/// The kinds whose matrix ends in normalized device coordinates (or the canonical volumes):
/// their x/w, y/w from −1 to 1 fill the grid.
const NORMALIZED: [&str; 6] = [
    "ortho",
    "frustum",
    "ortho2d",
    "perspective",
    "phigs",
    "canonical-to-parallel",
];
/// The grid the page draws on (32 × 32 cells; a cell's centre at whole coordinates).
const GRID: f64 = 32.0;
/// The largest |coordinate| of the house's placement, and its largest size.
pub const PLACE_LIMIT: f64 = 1_000.0;

/// Foley's house projected by one of `grafika project`'s matrices. The query names the kind
/// (`kind=frustum`) and its arguments by their long option names (`left=-1&right=1…`;
/// three-number options as `eye=X,Y,Z`; `perspective=1` for the PHIGS flag), and places the
/// house: `at=X,Y,Z` (its centre), `size=` (its width, 16), `turn=`/`tilt=` (degrees about y,
/// then about x). The answer: the `matrix` (rows), each vertex as a trace row (world point,
/// homogeneous image, x/w y/w z/w, grid position), the `edges`, the grid `points`, and the
/// edges' pixels (midpoint lines between the rounded grid positions, clipped to the grid).
/// The grid maps x/w, y/w ∈ [−1, 1] onto the 32 cells for the kinds that end in normalized
/// coordinates, window coordinates one to a cell for `viewport`, and one unit to a cell about
/// the grid's centre for the others. A vertex with w ≤ 0 is behind the centre of projection:
/// no point, and its edges are not drawn.
pub(super) fn project(q: &Query) -> Result<Reply, String> {
    let kind = q.text("kind")?;
    let mut args = vec![kind.to_string()];
    for (k, v) in &q.0 {
        if matches!(
            k.as_str(),
            "kind" | "at" | "size" | "turn" | "tilt" | "format"
        ) {
            continue;
        }
        if k == "perspective" {
            if !matches!(v.as_str(), "" | "0" | "false") {
                args.push("--perspective".into());
            }
            continue;
        }
        args.push(format!("--{k}"));
        for part in v.split(',') {
            // Numbers only (so that no value reads as an option); q may be inf.
            let value = if k == "q" && part.trim() == "inf" {
                f64::INFINITY
            } else {
                number(part, k, 1e9)?
            };
            args.push(value.to_string());
        }
    }
    let m = crate::geometry::project_matrix(crate::geometry::project_kind_from(&args)?)?;
    let at = q.or("at", "0,0,0");
    let at: Vec<f64> = at
        .split(',')
        .map(|t| number(t, "at", PLACE_LIMIT))
        .collect::<Result<_, _>>()?;
    let &[ax, ay, az] = at.as_slice() else {
        return Err("at: three numbers X,Y,Z".into());
    };
    let size = number(q.or("size", "16"), "size", PLACE_LIMIT)?;
    if size <= 0.0 {
        return Err(format!("size: {size} must be positive"));
    }
    let turn = number(q.or("turn", "0"), "turn", 3600.0)?;
    let tilt = number(q.or("tilt", "0"), "tilt", 3600.0)?;
    use grafika::math::{vec2, vec3};
    use grafika::transform::d3;
    // The house about its centre, sized, turned and placed.
    let place = d3::translate(vec3(ax, ay, az))
        * d3::rotate_x(tilt.to_radians())
        * d3::rotate_y(turn.to_radians())
        * d3::scale(vec3(size / 16.0, size / 16.0, size / 16.0))
        * d3::translate(vec3(-8.0, -8.0, 12.0));
    let to_grid = |x: f64, y: f64| -> (f64, f64) {
        if NORMALIZED.contains(&kind) {
            ((x + 1.0) * GRID / 2.0 - 0.5, (y + 1.0) * GRID / 2.0 - 0.5)
        } else if kind == "viewport" {
            (x - 0.5, y - 0.5)
        } else {
            (x + GRID / 2.0, y + GRID / 2.0)
        }
    };
    let (vertices, edges) = grafika::view::projection::house();
    let mut rows = Vec::new();
    let mut points = Vec::new();
    for (i, &v) in vertices.iter().enumerate() {
        let world = place.transform_point(v).expect("an affine placement");
        let h = m * world.point();
        let image = (h.w > 0.0).then(|| h.project()).flatten();
        let grid = image.map(|p| to_grid(p.x, p.y));
        let or_dash = |v: Option<f64>| v.map_or(Value::Null, |v| json!(v));
        rows.push(json!({
            "vertex": i, "x": world.x, "y": world.y, "z": world.z,
            "xh": h.x, "yh": h.y, "zh": h.z, "w": h.w,
            "x/w": or_dash(image.map(|p| p.x)), "y/w": or_dash(image.map(|p| p.y)),
            "z/w": or_dash(image.map(|p| p.z)),
            "grid x": or_dash(grid.map(|g| g.0)), "grid y": or_dash(grid.map(|g| g.1)),
        }));
        points.push(grid.map(|(x, y)| vec2(x, y)));
    }
    let window = grafika::clip::Window::new(-0.5, -0.5, GRID - 0.5, GRID - 0.5)
        .expect("the grid is a window");
    let mut seen = std::collections::HashSet::new();
    let mut drawn = Vec::new();
    for &(a, b) in &edges {
        let (Some(p), Some(r)) = (points[a], points[b]) else {
            continue;
        };
        let (segment, _) = grafika::clip::line::cohen_sutherland(p, r, &window);
        if let Some((p, r)) = segment {
            let end = |v: grafika::math::Vec2| {
                grafika::canvas::Pixel::new(v.x.round() as i32, v.y.round() as i32)
            };
            for px in grafika::raster::line::Midpoint::new(end(p), end(r)) {
                if seen.insert((px.x, px.y)) {
                    drawn.push(px);
                }
            }
        }
    }
    Ok(answer(
        pixels(drawn.into_iter()),
        (
            json!(rows),
            json!([
                "vertex", "x", "y", "z", "xh", "yh", "zh", "w", "x/w", "y/w", "z/w", "grid x",
                "grid y"
            ]),
        ),
        &[
            ("matrix", json!(m.rows())),
            ("edges", json!(edges)),
            (
                "points",
                json!(points
                    .iter()
                    .map(|p| p.map(|p| [p.x, p.y]))
                    .collect::<Vec<_>>()),
            ),
        ],
    ))
}
