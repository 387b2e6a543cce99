//! The plates of lines, circles and ellipses (slides 45–77).

use super::{centred, side_by_side, BLUE, GREEN, GREY, IDEAL, INK, ORANGE};
use crate::canvas::{Canvas, Pixel, PixelRect};
use crate::color::Rgba8;
use crate::error::Result;
use crate::figure::{self, GridFigure};
use crate::raster::{circle, ellipse, line};

pub(super) fn lines_octants() -> Result<Canvas> {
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

pub(super) fn line_density() -> Result<Canvas> {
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

pub(super) fn circle_midpoint() -> Result<Canvas> {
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

pub(super) fn circle_algorithms() -> Result<Canvas> {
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

pub(super) fn ellipse_midpoint() -> Result<Canvas> {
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
