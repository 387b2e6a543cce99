//! The showcase: a registry of plates, each one picture of what grafika does, with the course
//! chapter it illustrates. [`write_showcase`] renders every plate into a folder as PNG files
//! with an `index.html` gallery; adding a plate to [`PLATES`] adds it to the command, the gallery
//! and the test that every plate renders.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use crate::canvas::{Canvas, Pixel, PixelRect};
use crate::color::{Cmyk, Hsv, Rgb, Rgba8};
use crate::error::{Error, Result};
use crate::figure::{self, GridFigure};
use crate::raster::{circle, ellipse, line};

/// One picture of the showcase.
#[derive(Clone, Copy, Debug)]
pub struct Plate {
    /// File name stem (`<name>.png`).
    pub name: &'static str,
    /// A short title.
    pub title: &'static str,
    /// What the picture shows.
    pub caption: &'static str,
    /// The course chapter and slides it illustrates.
    pub chapter: &'static str,
    /// Draws the plate.
    pub render: fn() -> Result<Canvas>,
}

/// Every plate, in the course's order.
pub const PLATES: &[Plate] = &[
    Plate {
        name: "lines-octants",
        title: "Lines in all eight octants",
        caption: "Sixteen lines from the centre into every octant, along the axes and the diagonals, \
                  magnified. Left: the midpoint (Bresenham) algorithm; right: the basic incremental \
                  algorithm (DDA). Orange pixels are where they differ: only where the ideal line \
                  passes exactly through a midpoint, which the midpoint algorithm resolves towards \
                  the start (E going right) and the DDA rounds up.",
        chapter: "Lines, slides 45–55",
        render: lines_octants,
    },
    Plate {
        name: "line-density",
        title: "Pixel density depends on the slope",
        caption: "A fan of equally long lines, 0° to 90°, drawn by the midpoint algorithm and \
                  magnified 3×. Left: every pixel at full intensity — the diagonal has as many \
                  pixels as the horizontal line but is √2 times longer, so it looks fainter. \
                  Right: the remedy of slide 56, intensity scaled by the length each pixel covers.",
        chapter: "Lines, slide 56",
        render: line_density,
    },
    Plate {
        name: "circle-midpoint",
        title: "Midpoint circle, R = 10",
        caption: "The midpoint circle with the ideal circle over it. Blue: the octant the algorithm \
                  computes (x from 0 while x ≤ y, choosing E or SE by the sign of h); grey: its seven \
                  mirror images.",
        chapter: "Circles, slides 63–69",
        render: circle_midpoint,
    },
    Plate {
        name: "circle-algorithms",
        title: "Three ways to draw a circle, R = 9",
        caption: "Left to right: the explicit method y = √(R² − x²) for x from 0 to R, mirrored four \
                  ways; the polar method and the midpoint method, each on one octant mirrored eight \
                  ways. The explicit method is not uniform: where the circle is steep, y jumps by \
                  more than a pixel per column and leaves gaps.",
        chapter: "Circles, slides 61–69",
        render: circle_algorithms,
    },
    Plate {
        name: "ellipse-midpoint",
        title: "Midpoint (Da Silva) ellipse, a = 15, b = 7",
        caption: "Blue: region 1, where x steps every time (E or SE); green: the catch-up along the \
                  row where region 1 hands over; orange: region 2, where y steps every time (SE or \
                  S). The ideal ellipse is drawn over the pixels.",
        chapter: "Ellipses, slides 72–77",
        render: ellipse_midpoint,
    },
    Plate {
        name: "rgb-cube",
        title: "The RGB cube, unfolded",
        caption: "The six faces of the RGB colour cube: black at (0, 0, 0), white at (1, 1, 1); the \
                  centre row holds the faces B = 0, R = 1, B = 1, R = 0, with G = 1 above and G = 0 \
                  below.",
        chapter: "Colour models, slides 439–440",
        render: rgb_cube,
    },
    Plate {
        name: "hsv-wheel",
        title: "HSV: hue and saturation",
        caption: "Hue is the angle (0° red, 120° green, 240° blue), saturation the distance from the \
                  centre, value 1. Below, value falls from 1 to 0 at full saturation.",
        chapter: "Colour models, slide 446",
        render: hsv_wheel,
    },
    Plate {
        name: "cmyk-separations",
        title: "CMYK separations",
        caption: "An image (left) and its four printing plates: cyan, magenta, yellow and black, with \
                  K = min(C, M, Y) taken out of the other three, each shown as its ink on white.",
        chapter: "Colour models, slides 441–445",
        render: cmyk_separations,
    },
];

/// Renders every plate into `dir` (created if missing) with an `index.html`; returns the files
/// written, the index last.
pub fn write_showcase(dir: &Path) -> Result<Vec<PathBuf>> {
    std::fs::create_dir_all(dir).map_err(|source| Error::Io {
        path: dir.to_path_buf(),
        source,
    })?;
    let mut written = Vec::new();
    let mut html = String::from(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>grafika showcase</title>\n\
         <style>body{font-family:sans-serif;max-width:60em;margin:2em auto;color:#223}\
         figure{margin:2em 0}img{max-width:100%;image-rendering:pixelated;border:1px solid #ccd}\
         .chapter{color:#667;font-size:90%}</style>\n</head>\n<body>\n<h1>grafika showcase</h1>\n",
    );
    for plate in PLATES {
        let canvas = (plate.render)()?;
        let file = dir.join(format!("{}.png", plate.name));
        canvas.write_png(&file)?;
        written.push(file);
        let _ = write!(
            html,
            "<figure id=\"{name}\">\n<h2>{title}</h2>\n<img src=\"{name}.png\" width=\"{w}\" height=\"{h}\" alt=\"{title}\">\n\
             <figcaption>{caption}<br><span class=\"chapter\">{chapter}</span></figcaption>\n</figure>\n",
            name = plate.name,
            title = escape(plate.title),
            caption = escape(plate.caption),
            chapter = escape(plate.chapter),
            w = canvas.width(),
            h = canvas.height(),
        );
    }
    html.push_str("</body>\n</html>\n");
    let index = dir.join("index.html");
    std::fs::write(&index, html).map_err(|source| Error::Io {
        path: index.clone(),
        source,
    })?;
    written.push(index);
    Ok(written)
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

const INK: Rgba8 = Rgba8::rgb(40, 40, 60);
const BLUE: Rgba8 = Rgba8::rgb(40, 90, 200);
const ORANGE: Rgba8 = Rgba8::rgb(235, 130, 20);
const GREEN: Rgba8 = Rgba8::rgb(40, 160, 80);
const GREY: Rgba8 = Rgba8::rgb(110, 110, 125);
const IDEAL: Rgba8 = Rgba8::rgb(220, 30, 40);
const BACKDROP: Rgba8 = Rgba8::rgb(255, 255, 255);

/// Panels side by side, bottoms aligned, `gap` pixels apart.
fn side_by_side(panels: &[Canvas], gap: u32) -> Result<Canvas> {
    let w = panels.iter().map(Canvas::width).sum::<u32>()
        + gap * (panels.len() as u32).saturating_sub(1);
    let h = panels.iter().map(Canvas::height).max().unwrap_or(1);
    let mut out = Canvas::filled(w.max(1), h, BACKDROP)?;
    let mut x = 0;
    for p in panels {
        out.blit(p, x as i32, 0);
        x += p.width() + gap;
    }
    Ok(out)
}

fn centred(r: i32) -> PixelRect {
    PixelRect {
        x_min: -r,
        y_min: -r,
        x_max: r,
        y_max: r,
    }
}

fn lines_octants() -> Result<Canvas> {
    let ends: Vec<Pixel> = [
        (12, 0),
        (12, 3),
        (12, 12),
        (3, 12),
        (0, 12),
        (-3, 12),
        (-12, 12),
        (-12, 3),
        (-12, 0),
        (-12, -3),
        (-12, -12),
        (-3, -12),
        (0, -12),
        (3, -12),
        (12, -12),
        (12, -3),
    ]
    .into_iter()
    .map(Pixel::from)
    .collect();
    let mut panels = Vec::new();
    for dda in [false, true] {
        let mut fig = GridFigure::new(centred(13), 12)?;
        for &end in &ends {
            let mid: Vec<_> = line::Midpoint::new((0, 0), end).collect();
            let other: Vec<_> = line::Dda::new((0, 0), end).collect();
            let (mine, theirs) = if dda { (&other, &mid) } else { (&mid, &other) };
            for (p, q) in mine.iter().zip(theirs) {
                fig.light(*p, if p == q { INK } else { ORANGE });
            }
            fig.curve(vec![(0.0, 0.0), (end.x.into(), end.y.into())], IDEAL);
        }
        panels.push(fig.render()?);
    }
    side_by_side(&panels, 24)
}

fn line_density() -> Result<Canvas> {
    let mut panels = Vec::new();
    for compensate in [false, true] {
        let mut c = Canvas::filled(120, 120, Rgba8::BLACK)?;
        for k in 0..=18 {
            let angle = f64::from(k) * 5.0_f64.to_radians();
            // Lines of equal length from radius 30 to 112, so they do not merge at the centre.
            let at = |r: f64| {
                Pixel::new(
                    (4.0 + r * angle.cos()).round() as i32,
                    (4.0 + r * angle.sin()).round() as i32,
                )
            };
            let (start, end) = (at(30.0), at(112.0));
            let (dx, dy) = (f64::from(end.x - start.x), f64::from(end.y - start.y));
            // Each pixel stands for length / pixels of line: 1 for axis lines, √2 on the diagonal.
            let per_pixel = dx.hypot(dy) / dx.abs().max(dy.abs());
            let level = if compensate {
                (255.0 * per_pixel / 2f64.sqrt()).round() as u8
            } else {
                255
            };
            c.plot_all(
                line::Midpoint::clipped(start, end, c.rect()),
                &crate::canvas::Solid(Rgba8::rgb(level, level, level)),
            );
        }
        panels.push(c.magnified(3)?);
    }
    side_by_side(&panels, 18)
}

fn circle_midpoint() -> Result<Canvas> {
    let r = 10;
    let mut fig = GridFigure::new(centred(r + 1), 16)?;
    let octant: Vec<Pixel> = circle::midpoint_trace(i64::from(r), false)?
        .map(|s| Pixel::new(s.x as i32, s.y as i32))
        .collect();
    for p in circle::circle(circle::Algorithm::Midpoint, (0, 0), r.into())? {
        fig.light(p, if octant.contains(&p) { BLUE } else { GREY });
    }
    fig.curve(figure::circle_points(0.0, 0.0, f64::from(r), 256), IDEAL);
    fig.render()
}

fn circle_algorithms() -> Result<Canvas> {
    let r = 9;
    let mut panels = Vec::new();
    for alg in [
        circle::Algorithm::Explicit,
        circle::Algorithm::Polar,
        circle::Algorithm::Midpoint,
    ] {
        let mut fig = GridFigure::new(centred(r + 1), 12)?;
        fig.light_all(circle::circle(alg, (0, 0), r.into())?, INK);
        fig.curve(figure::circle_points(0.0, 0.0, f64::from(r), 256), IDEAL);
        panels.push(fig.render()?);
    }
    side_by_side(&panels, 18)
}

fn ellipse_midpoint() -> Result<Canvas> {
    let (a, b) = (15i32, 7i32);
    let bounds = PixelRect {
        x_min: -a - 1,
        y_min: -b - 1,
        x_max: a + 1,
        y_max: b + 1,
    };
    let mut fig = GridFigure::new(bounds, 16)?;
    // Colour each quadrant pixel by the region whose step placed it.
    let mut region = ellipse::Region::One;
    for step in ellipse::trace(a.into(), b.into())? {
        let color = match region {
            ellipse::Region::One => BLUE,
            ellipse::Region::CatchUp => GREEN,
            _ => ORANGE,
        };
        let (x, y) = (step.x as i32, step.y as i32);
        for (sx, sy) in [(1, 1), (-1, 1), (1, -1), (-1, -1)] {
            fig.light(Pixel::new(sx * x, sy * y), color);
        }
        region = step.region;
    }
    fig.curve(
        figure::ellipse_points(0.0, 0.0, a.into(), b.into(), 256),
        IDEAL,
    );
    fig.render()
}

fn face(size: u32, color: impl Fn(f64, f64) -> Rgb) -> Result<Canvas> {
    let mut c = Canvas::new(size, size)?;
    let n = f64::from(size - 1);
    for y in 0..size {
        for x in 0..size {
            c.set(
                x as i32,
                y as i32,
                color(f64::from(x) / n, f64::from(y) / n).to_rgba8(),
            );
        }
    }
    Ok(c)
}

fn rgb_cube() -> Result<Canvas> {
    let s = 128;
    let gap = 4;
    let mut out = Canvas::filled(4 * s + 3 * gap, 3 * s + 2 * gap, BACKDROP)?;
    // The cross: (column, row, face), rows counted upwards. Neighbouring faces share edges.
    let faces: [(u32, u32, Canvas); 6] = [
        (1, 1, face(s, |u, v| Rgb::new(u, v, 0.0))?), // B = 0: x = R, y = G
        (2, 1, face(s, |u, v| Rgb::new(1.0, v, u))?), // R = 1: x = B, y = G
        (3, 1, face(s, |u, v| Rgb::new(1.0 - u, v, 1.0))?), // B = 1
        (0, 1, face(s, |u, v| Rgb::new(0.0, v, 1.0 - u))?), // R = 0
        (1, 2, face(s, |u, v| Rgb::new(u, 1.0, v))?), // G = 1
        (1, 0, face(s, |u, v| Rgb::new(u, 0.0, 1.0 - v))?), // G = 0
    ];
    for (col, row, c) in &faces {
        out.blit(c, (col * (s + gap)) as i32, (row * (s + gap)) as i32);
    }
    Ok(out)
}

fn hsv_wheel() -> Result<Canvas> {
    let size = 256u32;
    let bar = 24u32;
    let mut c = Canvas::filled(size, size + bar + 8, BACKDROP)?;
    let r = f64::from(size) / 2.0 - 2.0;
    let centre = f64::from(size) / 2.0;
    let top = (bar + 8) as i32;
    for y in 0..size {
        for x in 0..size {
            let (dx, dy) = (f64::from(x) + 0.5 - centre, f64::from(y) + 0.5 - centre);
            let d = dx.hypot(dy);
            if d <= r {
                let h = dy.atan2(dx).to_degrees();
                let color = Rgb::from(Hsv {
                    h,
                    s: d / r,
                    v: 1.0,
                });
                c.set(x as i32, y as i32 + top, color.to_rgba8());
            }
        }
    }
    for y in 0..bar {
        for x in 0..size {
            let v = 1.0 - f64::from(x) / f64::from(size - 1);
            let h = 360.0 * f64::from(x) / f64::from(size);
            c.set(
                x as i32,
                y as i32,
                Rgb::from(Hsv { h, s: 1.0, v }).to_rgba8(),
            );
        }
    }
    Ok(c)
}

fn cmyk_separations() -> Result<Canvas> {
    let s = 160u32;
    // The source: the hues across at full saturation, darker towards the bottom; a grey ramp on top.
    let source = |u: f64, v: f64| {
        if v > 0.85 {
            Rgb::new(u, u, u)
        } else {
            Rgb::from(Hsv {
                h: 360.0 * u,
                s: 1.0,
                v: 0.2 + 0.8 * v / 0.85,
            })
        }
    };
    let ink = |level: f64, ink: Rgb| {
        Rgb::new(
            1.0 - level * (1.0 - ink.r),
            1.0 - level * (1.0 - ink.g),
            1.0 - level * (1.0 - ink.b),
        )
    };
    let panels = [
        face(s, source)?,
        face(s, |u, v| {
            ink(Cmyk::from(source(u, v)).c, Rgb::new(0.0, 1.0, 1.0))
        })?,
        face(s, |u, v| {
            ink(Cmyk::from(source(u, v)).m, Rgb::new(1.0, 0.0, 1.0))
        })?,
        face(s, |u, v| {
            ink(Cmyk::from(source(u, v)).y, Rgb::new(1.0, 1.0, 0.0))
        })?,
        face(s, |u, v| {
            ink(Cmyk::from(source(u, v)).k, Rgb::new(0.0, 0.0, 0.0))
        })?,
    ];
    side_by_side(&panels, 8)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plate_names_are_unique_file_stems() {
        for (i, p) in PLATES.iter().enumerate() {
            assert!(p
                .name
                .chars()
                .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-'));
            assert!(PLATES[..i].iter().all(|q| q.name != p.name), "{}", p.name);
        }
    }
}
