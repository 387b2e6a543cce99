//! `grafika raster ...`: pixels, traces and magnified figures of the raster algorithms. Lines,
//! circles and ellipses are run here; the area primitives (fills, thick and styled lines) in
//! [`crate::area`].

use std::io::{self, BufWriter, Write};
use std::path::PathBuf;

use clap::{Args, Subcommand, ValueEnum};
use grafika::canvas::{Pixel, PixelRect};
use grafika::figure::{self, GridFigure};
use grafika::raster::{circle, ellipse, line, TraceRow};
use grafika::Rgba8;

#[derive(Subcommand, Debug)]
pub enum Primitive {
    #[command(flatten)]
    Area(crate::area::AreaPrimitive),
    /// A line from (X0, Y0) to (X1, Y1).
    #[command(allow_negative_numbers = true)]
    Line {
        x0: i32,
        y0: i32,
        x1: i32,
        y1: i32,
        /// The line algorithm.
        #[arg(long, value_enum, default_value_t = LineAlgorithm::Midpoint)]
        algorithm: LineAlgorithm,
        #[command(flatten)]
        output: Output,
    },
    /// A circle of radius R about (XC, YC).
    #[command(allow_negative_numbers = true)]
    Circle {
        xc: i32,
        yc: i32,
        r: i64,
        /// The circle algorithm.
        #[arg(long, value_enum, default_value_t = CircleAlgorithm::Midpoint)]
        algorithm: CircleAlgorithm,
        #[command(flatten)]
        output: Output,
    },
    /// An axis-aligned ellipse with semi-axes A (along x) and B (along y) about (XC, YC), by the
    /// midpoint (Da Silva) algorithm.
    #[command(allow_negative_numbers = true)]
    Ellipse {
        xc: i32,
        yc: i32,
        a: i64,
        b: i64,
        #[command(flatten)]
        output: Output,
    },
}

#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum LineAlgorithm {
    /// The midpoint (Bresenham) algorithm, integer arithmetic only.
    Midpoint,
    /// The basic incremental algorithm (DDA), with rounding.
    Dda,
}

#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum CircleAlgorithm {
    /// Midpoint, first-order differences.
    Midpoint,
    /// Midpoint, second-order differences.
    Midpoint2,
    /// Polar coordinates, x = R cos θ, y = R sin θ.
    Polar,
    /// Explicit, y = √(R² − x²).
    Explicit,
}

impl From<CircleAlgorithm> for circle::Algorithm {
    fn from(a: CircleAlgorithm) -> Self {
        match a {
            CircleAlgorithm::Midpoint => circle::Algorithm::Midpoint,
            CircleAlgorithm::Midpoint2 => circle::Algorithm::Midpoint2,
            CircleAlgorithm::Polar => circle::Algorithm::Polar,
            CircleAlgorithm::Explicit => circle::Algorithm::Explicit,
        }
    }
}

#[derive(Args, Debug)]
pub struct Output {
    /// Keep only the pixels inside a W×H canvas, [0, W) × [0, H), computed without visiting the
    /// rest of the primitive.
    #[arg(long, value_name = "WxH", value_parser = parse_size)]
    pub clip: Option<PixelRect>,
    /// Print the algorithm's steps (decision variable, choice, …) as a table instead of pixels.
    #[arg(long, conflicts_with = "png")]
    pub trace: bool,
    /// Write a magnified picture of the pixel grid to FILE instead of printing pixels.
    #[arg(long, value_name = "FILE")]
    pub png: Option<PathBuf>,
    /// Picture pixels per grid cell (with --png).
    #[arg(long, value_name = "K", default_value_t = 20, requires = "png")]
    pub scale: u32,
}

fn parse_size(s: &str) -> Result<PixelRect, String> {
    let (w, h) = s
        .split_once(['x', 'X'])
        .ok_or_else(|| format!("'{s}' is not a size like 256x256"))?;
    let parse = |v: &str| {
        v.trim()
            .parse::<u32>()
            .map_err(|_| format!("'{v}' in '{s}' is not a positive whole number"))
    };
    let (w, h) = (parse(w)?, parse(h)?);
    PixelRect::of_size(w, h)
        .ok_or_else(|| format!("'{s}': both sides must be between 1 and {}", i32::MAX))
}

const INK: Rgba8 = Rgba8::rgb(40, 40, 60);
const IDEAL: Rgba8 = Rgba8::rgb(220, 30, 40);

pub fn run(primitive: Primitive) -> Result<(), String> {
    let err = |e: grafika::Error| e.to_string();
    match primitive {
        Primitive::Area(area) => crate::area::run(area),
        Primitive::Line {
            x0,
            y0,
            x1,
            y1,
            algorithm,
            output,
        } => {
            let (p0, p1) = (Pixel::new(x0, y0), Pixel::new(x1, y1));
            let rect = output.clip;
            let pixels = move || -> Box<dyn Iterator<Item = Pixel>> {
                match (algorithm, rect) {
                    (LineAlgorithm::Midpoint, None) => Box::new(line::Midpoint::new(p0, p1)),
                    (LineAlgorithm::Midpoint, Some(r)) => {
                        Box::new(line::Midpoint::clipped(p0, p1, r))
                    }
                    (LineAlgorithm::Dda, None) => Box::new(line::Dda::new(p0, p1)),
                    (LineAlgorithm::Dda, Some(r)) => Box::new(line::Dda::clipped(p0, p1, r)),
                }
            };
            if output.trace {
                return match (algorithm, rect) {
                    (LineAlgorithm::Midpoint, None) => {
                        print_trace(line::Midpoint::new(p0, p1).trace())
                    }
                    (LineAlgorithm::Midpoint, Some(r)) => {
                        print_trace(line::Midpoint::clipped(p0, p1, r).trace())
                    }
                    (LineAlgorithm::Dda, None) => print_trace(line::Dda::new(p0, p1).trace()),
                    (LineAlgorithm::Dda, Some(r)) => {
                        print_trace(line::Dda::clipped(p0, p1, r).trace())
                    }
                };
            }
            let ideal = vec![
                (f64::from(x0), f64::from(y0)),
                (f64::from(x1), f64::from(y1)),
            ];
            let extent = GridFigure::fit([p0, p1], &ideal, 1);
            emit(&output, pixels, extent, vec![ideal])
        }
        Primitive::Circle {
            xc,
            yc,
            r,
            algorithm,
            output,
        } => {
            let alg = circle::Algorithm::from(algorithm);
            // Validate once up front, so every later call succeeds.
            circle::circle(alg, (xc, yc), r).map_err(err)?;
            if output.trace {
                no_clip_with_trace(&output)?;
                return match algorithm {
                    CircleAlgorithm::Midpoint => {
                        print_trace(circle::midpoint_trace(r, false).map_err(err)?)
                    }
                    CircleAlgorithm::Midpoint2 => {
                        print_trace(circle::midpoint_trace(r, true).map_err(err)?)
                    }
                    CircleAlgorithm::Polar => print_trace(circle::polar_trace(r).map_err(err)?),
                    CircleAlgorithm::Explicit => {
                        print_trace(circle::explicit_trace(r).map_err(err)?)
                    }
                };
            }
            let rect = output.clip;
            let pixels = move || match rect {
                None => circle::circle(alg, (xc, yc), r).expect("validated above"),
                Some(rect) => circle::clipped(alg, (xc, yc), r, rect).expect("validated above"),
            };
            emit_ellipse(&output, pixels, (xc, yc), r, r)
        }
        Primitive::Ellipse {
            xc,
            yc,
            a,
            b,
            output,
        } => {
            ellipse::ellipse((xc, yc), a, b).map_err(err)?;
            if output.trace {
                no_clip_with_trace(&output)?;
                return print_trace(ellipse::trace(a, b).map_err(err)?);
            }
            let rect = output.clip;
            let pixels = move || match rect {
                None => ellipse::ellipse((xc, yc), a, b).expect("validated above"),
                Some(rect) => ellipse::clipped((xc, yc), a, b, rect).expect("validated above"),
            };
            emit_ellipse(&output, pixels, (xc, yc), a, b)
        }
    }
}

pub(crate) fn no_clip_with_trace(output: &Output) -> Result<(), String> {
    if output.clip.is_some() {
        return Err("--trace shows the octant or quadrant the algorithm computes; it cannot be combined with --clip".into());
    }
    Ok(())
}

/// Enough polyline points for a smooth ideal curve of size `r` in the figure.
pub(crate) fn curve_points(r: f64) -> usize {
    ((r * 16.0) as usize).clamp(64, 4096)
}

/// [`emit`] for a circle or ellipse about `centre` with semi-axes `a`, `b`: the figure is fitted
/// to it and the ideal curve drawn over the pixels.
pub(crate) fn emit_ellipse<I: Iterator<Item = Pixel>>(
    output: &Output,
    pixels: impl Fn() -> I,
    centre: (i32, i32),
    a: i64,
    b: i64,
) -> Result<(), String> {
    let (x, y, af, bf) = (f64::from(centre.0), f64::from(centre.1), a as f64, b as f64);
    let extent = GridFigure::fit([], &[(x - af, y - bf), (x + af, y + bf)], 1);
    emit(
        output,
        pixels,
        extent,
        vec![figure::ellipse_points(
            x,
            y,
            af,
            bf,
            curve_points(af.max(bf)),
        )],
    )
}

/// Prints the pixels, or writes the figure when --png is given.
pub(crate) fn emit<I: Iterator<Item = Pixel>>(
    output: &Output,
    pixels: impl Fn() -> I,
    extent: Option<PixelRect>,
    ideal: Vec<Vec<(f64, f64)>>,
) -> Result<(), String> {
    let Some(path) = &output.png else {
        return print_pixels(pixels());
    };
    figure(pixels(), output.clip.or(extent), output.scale, ideal)?
        .write_png(path)
        .map_err(|e| e.to_string())?;
    println!("wrote {}", path.display());
    Ok(())
}

/// The magnified picture of `pixels` on the grid `bounds` (`None`: nothing to draw), `scale`
/// picture pixels a cell, the ideal curves drawn over them.
pub(crate) fn figure(
    pixels: impl Iterator<Item = Pixel>,
    bounds: Option<PixelRect>,
    scale: u32,
    ideal: Vec<Vec<(f64, f64)>>,
) -> Result<grafika::Canvas, String> {
    let bounds = bounds.ok_or("nothing to draw")?;
    let mut fig = GridFigure::new(bounds, scale).map_err(|e| e.to_string())?;
    fig.light_all(pixels, INK);
    for curve in ideal {
        fig.curve(curve, IDEAL);
    }
    fig.render().map_err(|e| e.to_string())
}

/// A closed pipe (`| head`) ends the output quietly; other write errors are reported.
fn finish(result: io::Result<()>) -> Result<(), String> {
    match result {
        Err(e) if e.kind() != io::ErrorKind::BrokenPipe => {
            Err(format!("writing to standard output: {e}"))
        }
        _ => Ok(()),
    }
}

pub(crate) fn print_pixels(pixels: impl Iterator<Item = Pixel>) -> Result<(), String> {
    let mut out = BufWriter::new(io::stdout().lock());
    let result = (|| {
        for p in pixels {
            writeln!(out, "{} {}", p.x, p.y)?;
        }
        out.flush()
    })();
    finish(result)
}

pub(crate) fn print_trace<R: TraceRow>(rows: impl Iterator<Item = R>) -> Result<(), String> {
    let widths: Vec<usize> = R::HEADER.iter().map(|h| h.len().max(6)).collect();
    let format = |cells: &[String]| {
        let text: Vec<String> = cells
            .iter()
            .zip(&widths)
            .map(|(c, w)| format!("{c:>w$}"))
            .collect();
        text.join("  ").trim_end().to_string()
    };
    let mut out = BufWriter::new(io::stdout().lock());
    let result = (|| {
        let header: Vec<String> = R::HEADER.iter().map(|h| h.to_string()).collect();
        writeln!(out, "{}", format(&header))?;
        for row in rows {
            writeln!(out, "{}", format(&row.cells()))?;
        }
        out.flush()
    })();
    finish(result)
}
