//! `grafika plot`: a function of x and z drawn with the horizon-line algorithm.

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
    out.write(&p.drawing(), pen, "horizon-line plot")
}
