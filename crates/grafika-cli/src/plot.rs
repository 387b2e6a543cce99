//! Line drawings: `grafika plot` (a function of x and z by the horizon-line algorithm) and
//! `grafika render --algorithm roberts|appel|haloed` (hidden lines of a scene's polyhedra).

use grafika::drawing::Pen;
use grafika::plot::{self, expr::Expr, Lines, Spec};

use crate::Output;

/// Parses, samples, plots and writes.
#[allow(clippy::too_many_arguments)]
pub fn run(
    text: &str,
    [x0, x1, z0, z1]: [f64; 4],
    grid: (usize, usize),
    lines: &str,
    view: (f64, f64),
    size: (u32, u32),
    pen: &Pen,
    out: Output,
) -> Result<(), String> {
    out.check()?;
    let expr = Expr::parse(text).map_err(|e| format!("{e}\n  {text}"))?;
    let lines = Lines::from_name(lines)
        .ok_or_else(|| format!("unknown --lines \"{lines}\" (one of: x, z, both, overlay)"))?;
    let spec = Spec {
        x: (x0, x1),
        z: (z0, z1),
        grid,
        lines,
        view,
        size,
    };
    let start = std::time::Instant::now();
    let p = plot::plot(|x, z| expr.eval(x, z), &spec).map_err(|e| e.to_string())?;
    let elapsed = start.elapsed();
    let missing = p.points.iter().flatten().filter(|q| q.is_none()).count();
    eprintln!(
        "plot: {} × {} samples ({missing} not finite), {} visible pieces, {} silhouette break points, {:.3} s",
        grid.0,
        grid.1,
        p.segments.len(),
        p.break_points,
        elapsed.as_secs_f64()
    );
    out.write(&p.drawing(), pen, "horizon-line plot", None)
}

/// `grafika render SCENE --algorithm roberts|appel|haloed`.
#[allow(clippy::too_many_arguments)]
pub fn hidden_lines(
    scene: &std::path::Path,
    algorithm: grafika::hidden::Algorithm,
    (width, height): (Option<u32>, Option<u32>),
    hidden: &str,
    halo: f64,
    antialias: bool,
    stats: bool,
    out: Output,
) -> Result<(), String> {
    use grafika::hidden::{lines, Hidden};
    let style = Hidden::from_name(hidden).ok_or_else(|| {
        format!("unknown --hidden \"{hidden}\" (one of: none, dashed, dotted, faint)")
    })?;
    if algorithm == grafika::hidden::Algorithm::Haloed && style != Hidden::None {
        return Err(format!(
            "--hidden {hidden}: haloed lines have no hidden parts, only gaps (--hidden applies to roberts and appel)"
        ));
    }
    let scene_path = scene;
    let scene = grafika::scene::Scene::load(scene).map_err(|e| e.to_string())?;
    let (w, h) = (
        width.unwrap_or(scene.image.width),
        height.unwrap_or(scene.image.height),
    );
    let arguments = format!("{} {w}x{h} {hidden} {halo} {antialias}", algorithm.name());
    if (out.tile.is_some() || out.frames.is_some()) && out.svg.is_some() {
        return Err("--svg with --tile or --frames: a drawing is not cut into pieces".into());
    }
    let png = out.png.clone().ok_or("nothing to write: give --png")?;
    let job = crate::pieces::Job {
        scene: scene_path,
        png: &png,
        tile: out.tile.as_deref(),
        size: (w, h),
        arguments: &arguments,
    };
    crate::pieces::for_each_frame(out.frames.as_deref(), &scene, &job, |scene, png, piece| {
        let start = std::time::Instant::now();
        let r = lines(scene, algorithm, w, h, halo).map_err(|e| e.to_string())?;
        let elapsed = start.elapsed();
        if stats {
            eprint!("{}", r.stats);
            eprintln!("milliseconds: {}", elapsed.as_millis());
        }
        eprintln!(
            "{}: {} edges, {} pieces ({:.0} px visible, {:.0} px hidden) in {:.3} s",
            algorithm.name(),
            r.model.edges.len(),
            r.pieces.len(),
            r.length(true),
            r.length(false),
            elapsed.as_secs_f64()
        );
        let pen = Pen {
            antialias,
            ..Pen::default()
        };
        let here = Output {
            png: Some(png.to_path_buf()),
            svg: out.svg.clone(),
            tile: None,
            frames: None,
        };
        here.write(&r.drawing(style), &pen, algorithm.name(), piece.as_ref())
    })
}
