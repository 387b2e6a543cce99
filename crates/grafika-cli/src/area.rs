//! `grafika raster polygon|rect|fill-circle|fill-ellipse|thick-line|styled-line`: the area
//! primitives, with the same output forms as lines and circles.

use clap::{Subcommand, ValueEnum};
use grafika::canvas::{Pixel, PixelRect, Span};
use grafika::figure::GridFigure;
use grafika::raster::fill::{self, EdgeTable, FillRule};
use grafika::raster::style::{self, LineStipple};
use grafika::raster::thick::{self, Brush};
use grafika::raster::EVERYWHERE;

use crate::raster::{emit, emit_ellipse, print_trace, Output};

#[derive(Subcommand, Debug)]
pub enum AreaPrimitive {
    /// A filled polygon: "X,Y X,Y ..." with contours separated by ';' (holes are contours).
    #[command(allow_negative_numbers = true)]
    Polygon {
        /// The vertices, e.g. "0,0 10,0 5,8; 3,2 7,2 5,5".
        #[arg(allow_hyphen_values = true)]
        vertices: String,
        /// Which points of overlapping contours are inside.
        #[arg(long, value_enum, default_value_t = Rule::EvenOdd)]
        rule: Rule,
        #[command(flatten)]
        output: Output,
    },
    /// The filled rectangle X0 ≤ x < X1, Y0 ≤ y < Y1.
    #[command(allow_negative_numbers = true)]
    Rect {
        x0: i32,
        y0: i32,
        x1: i32,
        y1: i32,
        #[command(flatten)]
        output: Output,
    },
    /// A filled midpoint circle.
    #[command(name = "fill-circle", allow_negative_numbers = true)]
    FillCircle {
        xc: i32,
        yc: i32,
        r: i64,
        #[command(flatten)]
        output: Output,
    },
    /// A filled midpoint ellipse.
    #[command(name = "fill-ellipse", allow_negative_numbers = true)]
    FillEllipse {
        xc: i32,
        yc: i32,
        a: i64,
        b: i64,
        #[command(flatten)]
        output: Output,
    },
    /// A thick line by one of the course's four methods.
    #[command(name = "thick-line", allow_negative_numbers = true)]
    ThickLine {
        x0: i32,
        y0: i32,
        x1: i32,
        y1: i32,
        /// The width in pixels.
        #[arg(long)]
        width: f64,
        /// How the thickness is made.
        #[arg(long, value_enum, default_value_t = ThickMethod::Area)]
        method: ThickMethod,
        #[command(flatten)]
        output: Output,
    },
    /// A midpoint line with glLineStipple's pattern and factor.
    #[command(name = "styled-line", allow_negative_numbers = true)]
    StyledLine {
        x0: i32,
        y0: i32,
        x1: i32,
        y1: i32,
        /// The 16-bit pattern, low bit first (decimal or 0x hex).
        #[arg(long, value_parser = parse_pattern)]
        pattern: u16,
        /// Each bit repeats this many times (clamped to 1..=256).
        #[arg(long, default_value_t = 1)]
        factor: i32,
        #[command(flatten)]
        output: Output,
    },
}

#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum Rule {
    /// Odd parity.
    EvenOdd,
    /// Non-zero winding.
    Nonzero,
}

#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum ThickMethod {
    /// Pixel replication in columns (|m| ≤ 1) or rows.
    Replicate,
    /// A moving square pen.
    PenSquare,
    /// A moving circular pen.
    PenCircle,
    /// Area fill of the w-wide rectangle.
    Area,
}

fn parse_pattern(s: &str) -> Result<u16, String> {
    let t = s.trim();
    let parsed = match t.strip_prefix("0x").or_else(|| t.strip_prefix("0X")) {
        Some(hex) => u16::from_str_radix(hex, 16),
        None => t.parse(),
    };
    parsed.map_err(|_| format!("'{s}' is not a 16-bit pattern (e.g. 0x3F07 or 16135)"))
}

/// Parses one vertex "X,Y".
pub(crate) fn parse_vertex(pair: &str) -> Result<(f64, f64), String> {
    let (x, y) = pair
        .split_once(',')
        .ok_or_else(|| format!("'{pair}' is not a vertex like 3,4"))?;
    let num = |v: &str| {
        v.trim()
            .parse::<f64>()
            .map_err(|_| format!("'{v}' in '{pair}' is not a number"))
    };
    Ok((num(x)?, num(y)?))
}

/// Parses "X,Y X,Y ...; X,Y ..." into contours (empty contours dropped).
pub(crate) fn parse_contours(s: &str) -> Result<Vec<Vec<(f64, f64)>>, String> {
    s.split(';')
        .map(|contour| {
            contour
                .split_whitespace()
                .map(parse_vertex)
                .collect::<Result<Vec<_>, _>>()
        })
        .filter(|c| c.as_ref().map_or(true, |c| !c.is_empty()))
        .collect()
}

fn no_trace(output: &Output, what: &str) -> Result<(), String> {
    if output.trace {
        return Err(format!("{what} has no decisions to trace (--trace is for lines, circles, ellipses, polygons and styled lines)"));
    }
    Ok(())
}

/// Polylines of a figure's ideal shapes, in grid coordinates.
pub(crate) type Curves = Vec<Vec<(f64, f64)>>;

/// The pixels of the thick line from (x0, y0) to (x1, y1) of `width` by `method` (within
/// `clip`), and its ideal figure: the centre line and the w-wide outline.
pub(crate) fn thick_line(
    [x0, y0, x1, y1]: [i32; 4],
    width: f64,
    method: ThickMethod,
    clip: Option<PixelRect>,
) -> Result<(Vec<Pixel>, Curves), String> {
    let err = |e: grafika::Error| e.to_string();
    let whole = |w: f64| -> Result<u32, String> {
        if w.fract() != 0.0 || !(1.0..=10_000.0).contains(&w) {
            return Err(format!(
                "width {w}: this method needs a whole number of pixels from 1 to 10000"
            ));
        }
        Ok(w as u32)
    };
    let (p0, p1) = (Pixel::new(x0, y0), Pixel::new(x1, y1));
    let spans = match method {
        ThickMethod::Replicate => thick::replicate(p0, p1, whole(width)?),
        ThickMethod::PenSquare => thick::pen(p0, p1, Brush::Square(whole(width)?)),
        ThickMethod::PenCircle => thick::pen(p0, p1, Brush::Circle(whole(width)?)),
        ThickMethod::Area => thick::area((x0.into(), y0.into()), (x1.into(), y1.into()), width),
    }
    .map_err(err)?;
    let pixels = spans_in(spans, clip);
    let (a, b) = (
        (f64::from(x0), f64::from(y0)),
        (f64::from(x1), f64::from(y1)),
    );
    let len = (b.0 - a.0).hypot(b.1 - a.1).max(1e-9);
    let (nx, ny) = (
        -(b.1 - a.1) / len * width / 2.0,
        (b.0 - a.0) / len * width / 2.0,
    );
    let outline = closed(vec![
        (a.0 - nx, a.1 - ny),
        (b.0 - nx, b.1 - ny),
        (b.0 + nx, b.1 + ny),
        (a.0 + nx, a.1 + ny),
    ]);
    Ok((pixels, vec![vec![a, b], outline]))
}

fn spans_in(spans: impl IntoIterator<Item = Span>, clip: Option<PixelRect>) -> Vec<Pixel> {
    let clip = clip.unwrap_or(EVERYWHERE);
    fill::pixels_of(spans)
        .filter(|p| clip.contains(*p))
        .collect()
}

pub(crate) fn closed(mut points: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    if let Some(&first) = points.first() {
        points.push(first);
    }
    points
}

pub fn run(primitive: AreaPrimitive) -> Result<(), String> {
    let err = |e: grafika::Error| e.to_string();
    match primitive {
        AreaPrimitive::Polygon {
            vertices,
            rule,
            output,
        } => {
            let contours = parse_contours(&vertices)?;
            let rule = match rule {
                Rule::EvenOdd => FillRule::EvenOdd,
                Rule::Nonzero => FillRule::NonZero,
            };
            let et = EdgeTable::new(&contours, rule).map_err(err)?;
            if output.trace {
                crate::raster::no_clip_with_trace(&output)?;
                println!("edge table (ET): one list per lowest scanline");
                print_trace(et.entries().into_iter())?;
                println!();
                println!("active edge table (AET) and spans, scanline by scanline");
                return print_trace(et.trace());
            }
            let clip = output.clip;
            let pixels = || {
                fill::pixels_of(match clip {
                    Some(c) => et.spans_clipped(c),
                    None => et.spans(),
                })
            };
            let all: Vec<(f64, f64)> = contours.iter().flatten().copied().collect();
            let extent = GridFigure::fit([], &all, 1);
            emit(
                &output,
                pixels,
                extent,
                contours.into_iter().map(closed).collect(),
            )
        }
        AreaPrimitive::Rect {
            x0,
            y0,
            x1,
            y1,
            output,
        } => {
            no_trace(&output, "rect")?;
            let clip = output.clip.unwrap_or(EVERYWHERE);
            let pixels = || fill::pixels_of(fill::rectangle_clipped(x0, y0, x1, y1, clip));
            let (a, b) = (
                (f64::from(x0), f64::from(y0)),
                (f64::from(x1), f64::from(y1)),
            );
            let outline = closed(vec![a, (b.0, a.1), b, (a.0, b.1)]);
            let extent = GridFigure::fit([], &outline, 1);
            emit(&output, pixels, extent, vec![outline])
        }
        AreaPrimitive::FillCircle { xc, yc, r, output } => {
            no_trace(&output, "fill-circle")?;
            let _validated = fill::filled_circle((xc, yc), r, None).map_err(err)?;
            let clip = output.clip;
            let pixels = || {
                fill::pixels_of(fill::filled_circle((xc, yc), r, clip).expect("validated above"))
            };
            emit_ellipse(&output, pixels, (xc, yc), r, r)
        }
        AreaPrimitive::FillEllipse {
            xc,
            yc,
            a,
            b,
            output,
        } => {
            no_trace(&output, "fill-ellipse")?;
            let _validated = fill::filled_ellipse((xc, yc), a, b, None).map_err(err)?;
            let clip = output.clip;
            let pixels = || {
                fill::pixels_of(
                    fill::filled_ellipse((xc, yc), a, b, clip).expect("validated above"),
                )
            };
            emit_ellipse(&output, pixels, (xc, yc), a, b)
        }
        AreaPrimitive::ThickLine {
            x0,
            y0,
            x1,
            y1,
            width,
            method,
            output,
        } => {
            no_trace(&output, "thick-line")?;
            let (pixels, ideal) = thick_line([x0, y0, x1, y1], width, method, output.clip)?;
            let extent = GridFigure::fit(pixels.iter().copied(), &ideal[1], 1);
            emit(&output, || pixels.iter().copied(), extent, ideal)
        }
        AreaPrimitive::StyledLine {
            x0,
            y0,
            x1,
            y1,
            pattern,
            factor,
            output,
        } => {
            let stipple = LineStipple::new(factor, pattern);
            let rect = output.clip.unwrap_or(EVERYWHERE);
            if output.trace {
                return print_trace(style::stippled_trace((x0, y0), (x1, y1), stipple, rect));
            }
            let pixels = || {
                style::stippled_trace((x0, y0), (x1, y1), stipple, rect)
                    .filter(|s| s.drawn)
                    .map(|s| Pixel::new(s.x, s.y))
            };
            let ideal = vec![
                (f64::from(x0), f64::from(y0)),
                (f64::from(x1), f64::from(y1)),
            ];
            let extent = GridFigure::fit([Pixel::new(x0, y0), Pixel::new(x1, y1)], &ideal, 1);
            emit(&output, pixels, extent, vec![ideal])
        }
    }
}
