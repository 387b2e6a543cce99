//! The plates of filling, patterns, thick primitives and line styles (slides 78–149).

use super::{rows_of, side_by_side, BLUE, GREEN, IDEAL, INK, ORANGE};
use crate::canvas::{Canvas, Pixel, PixelRect, Solid};
use crate::color::Rgba8;
use crate::error::Result;
use crate::figure::GridFigure;
use crate::raster::fill::{self, EdgeTable, FillRule};
use crate::raster::pattern::{Anchor, Bitmap, Pattern, RasterOp};
use crate::raster::smooth::smooth_line;
use crate::raster::style::{stippled_strip, LineStipple};
use crate::raster::thick::{self, Brush};
use crate::raster::{line, EVERYWHERE};

fn grid(x_max: i32, y_max: i32) -> PixelRect {
    PixelRect {
        x_min: 0,
        y_min: 0,
        x_max,
        y_max,
    }
}

fn closed(c: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let mut v = c.to_vec();
    v.extend(c.first());
    v
}

/// A magnified figure of a polygon's fill with its outline.
fn polygon_figure(
    contours: &[Vec<(f64, f64)>],
    rule: FillRule,
    bounds: PixelRect,
    scale: u32,
) -> Result<Canvas> {
    let mut fig = GridFigure::new(bounds, scale)?;
    fig.light_all(
        fill::pixels_of(EdgeTable::new(contours, rule)?.spans()),
        INK,
    );
    for c in contours {
        fig.curve(closed(c), IDEAL);
    }
    fig.render()
}

fn star(cx: f64, cy: f64, r: f64) -> Vec<(f64, f64)> {
    (0..5)
        .map(|k| {
            let t = std::f64::consts::FRAC_PI_2 + f64::from(k * 2) * std::f64::consts::TAU / 5.0;
            (cx + r * t.cos(), cy + r * t.sin())
        })
        .collect()
}

pub(super) fn fill_polygons() -> Result<Canvas> {
    let convex = vec![vec![
        (2.0, 2.0),
        (16.0, 3.0),
        (18.0, 12.0),
        (9.0, 18.0),
        (1.0, 11.0),
    ]];
    let concave = vec![vec![
        (2.0, 2.0),
        (18.0, 2.0),
        (18.0, 6.0),
        (7.0, 6.0),
        (7.0, 13.0),
        (18.0, 13.0),
        (18.0, 18.0),
        (2.0, 18.0),
    ]];
    let crossing = vec![star(10.0, 10.0, 9.0)];
    let holed = vec![
        vec![(2.0, 2.0), (18.0, 2.0), (18.0, 18.0), (2.0, 18.0)],
        vec![(6.0, 6.0), (14.0, 6.0), (14.0, 14.0), (6.0, 14.0)],
    ];
    let shapes = [convex, concave, crossing, holed];
    let mut rows = Vec::new();
    for rule in [FillRule::EvenOdd, FillRule::NonZero] {
        rows.push(
            shapes
                .iter()
                .map(|s| polygon_figure(s, rule, grid(20, 20), 9))
                .collect::<Result<Vec<_>>>()?,
        );
    }
    rows_of(rows, 14)
}

pub(super) fn fill_slivers() -> Result<Canvas> {
    let slivers = vec![
        vec![(1.0, 1.0), (30.0, 3.0), (30.0, 4.0)],
        vec![(1.0, 6.5), (30.0, 7.2), (1.0, 7.6)],
        vec![(3.0, 12.0), (4.0, 12.0), (18.0, 9.6)],
    ];
    polygon_figure(&slivers, FillRule::EvenOdd, grid(31, 13), 14)
}

pub(super) fn et_aet() -> Result<Canvas> {
    let polygon = vec![vec![
        (2.0, 3.0),
        (7.0, 1.0),
        (13.0, 5.0),
        (13.0, 11.0),
        (7.0, 7.0),
        (2.0, 9.0),
    ]];
    let et = EdgeTable::new(&polygon, FillRule::EvenOdd)?;
    let mut fig = GridFigure::new(grid(15, 12), 26)?;
    for s in et.spans() {
        let color = if s.y == 8 { BLUE } else { INK };
        fig.light_all(fill::pixels_of([s]), color);
    }
    fig.curve(closed(&polygon[0]), IDEAL);
    // Scanline 8 and its four AÉT intersections x = 2, 4.5, 8.5, 13.
    fig.curve(vec![(0.0, 8.0), (15.0, 8.0)], GREEN);
    for x in [2.0, 4.5, 8.5, 13.0] {
        fig.curve(vec![(x, 7.6), (x, 8.4)], ORANGE);
    }
    fig.render()
}

/// The course's brick house (slide 119), assembled from bitmaps with raster operations.
pub(super) fn brick_house() -> Result<Canvas> {
    let (w, h) = (96u32, 72u32);
    let draw = |spans: &mut dyn Iterator<Item = crate::canvas::Span>| -> Result<Bitmap> {
        let mut b = Bitmap::new(w, h)?;
        for s in spans {
            crate::canvas::Sink::span(&mut b, s);
        }
        Ok(b)
    };
    let mountains = vec![vec![
        (0.0, 0.0),
        (96.0, 0.0),
        (96.0, 38.0),
        (78.0, 58.0),
        (60.0, 36.0),
        (40.0, 66.0),
        (18.0, 40.0),
        (0.0, 52.0),
    ]];
    let house = vec![vec![
        (30.0, 4.0),
        (70.0, 4.0),
        (70.0, 34.0),
        (50.0, 52.0),
        (30.0, 34.0),
    ]];
    // (a) the mountains, (c) the house filled.
    let a = draw(&mut EdgeTable::new(&mountains, FillRule::EvenOdd)?.spans())?;
    let c = draw(&mut EdgeTable::new(&house, FillRule::EvenOdd)?.spans())?;
    // (b) the house's lines: its outline, the roof line and a door.
    let mut b = Bitmap::new(w, h)?;
    let corners = [(30, 4), (69, 4), (69, 34), (50, 51), (30, 34), (30, 4)];
    for seg in corners.windows(2) {
        for p in line::Midpoint::new(seg[0], seg[1]) {
            crate::canvas::Sink::plot(&mut b, p);
        }
    }
    for (p, q) in [
        ((30, 34), (69, 34)),
        ((44, 4), (44, 20)),
        ((44, 20), (54, 20)),
        ((54, 20), (54, 4)),
    ] {
        for px in line::Midpoint::new(p, q) {
            crate::canvas::Sink::plot(&mut b, px);
        }
    }
    // (d) the house's shape erased from the mountains.
    let mut d = a.clone();
    d.blit(&c, 0, 0, RasterOp::AndNot);
    // (e) the brick pattern, (f) the house filled with bricks and its lines on top.
    let e = Bitmap::tiled(w, h, &Pattern::bricks(), Anchor::Screen)?;
    let mut f = e.clone();
    f.blit(&c, 0, 0, RasterOp::And);
    f.blit(&b, 0, 0, RasterOp::Or);
    // (g) (f) written into (d).
    let mut g = d.clone();
    g.blit(&f, 0, 0, RasterOp::Or);
    let panel = |bm: &Bitmap| bm.to_canvas(INK, Rgba8::WHITE).and_then(|c| c.magnified(2));
    rows_of(
        vec![
            vec![panel(&a)?, panel(&b)?, panel(&c)?, panel(&d)?],
            vec![panel(&e)?, panel(&f)?, panel(&g)?],
        ],
        12,
    )
}

pub(super) fn thick_lines() -> Result<Canvas> {
    let w = 5u32;
    let ends: Vec<(Pixel, Pixel)> = [0.0f64, 22.5, 45.0, 67.5, 90.0]
        .iter()
        .map(|deg| {
            let t = deg.to_radians();
            let at = |r: f64| {
                Pixel::new(
                    (3.0 + r * t.cos()).round() as i32,
                    (3.0 + r * t.sin()).round() as i32,
                )
            };
            (at(9.0), at(30.0))
        })
        .collect();
    let mut panels = Vec::new();
    for method in 0..4 {
        let mut fig = GridFigure::new(grid(34, 34), 6)?;
        for &(p, q) in &ends {
            let spans = match method {
                0 => thick::replicate(p, q, w)?,
                1 => thick::pen(p, q, Brush::Square(w))?,
                2 => thick::pen(p, q, Brush::Circle(w))?,
                _ => thick::area(
                    (p.x.into(), p.y.into()),
                    (q.x.into(), q.y.into()),
                    f64::from(w),
                )?,
            };
            fig.light_all(fill::pixels_of(spans), INK);
            fig.curve(
                vec![(p.x.into(), p.y.into()), (q.x.into(), q.y.into())],
                IDEAL,
            );
        }
        panels.push(fig.render()?);
    }
    side_by_side(&panels, 14)
}

pub(super) fn stippled_pentagon() -> Result<Canvas> {
    let pentagon: Vec<Pixel> = (0..5)
        .map(|k| {
            let t = std::f64::consts::FRAC_PI_2 + f64::from(k) * std::f64::consts::TAU / 5.0;
            Pixel::new(
                (50.0 + 44.0 * t.cos()).round() as i32,
                (47.0 + 44.0 * t.sin()).round() as i32,
            )
        })
        .collect();
    let stipples = [
        (1, 0x0101),
        (1, 0x00FF),
        (1, 0x1C47),
        (2, 0x3F07),
        (3, 0xAAAA),
    ];
    let mut panels = Vec::new();
    for (factor, pattern) in stipples {
        let mut c = Canvas::filled(100, 96, Rgba8::WHITE)?;
        c.plot_all(
            stippled_strip(&pentagon, LineStipple::new(factor, pattern), true),
            &Solid(INK),
        );
        panels.push(c.magnified(2)?);
    }
    side_by_side(&panels, 12)
}

pub(super) fn antialiased_lines() -> Result<Canvas> {
    let size = 64;
    let fan: Vec<((f64, f64), (f64, f64))> = (0..7)
        .map(|k| {
            let t = (f64::from(k) * 15.0).to_radians();
            (
                (4.0 + 8.0 * t.cos(), 4.0 + 8.0 * t.sin()),
                (4.0 + 56.0 * t.cos(), 4.0 + 56.0 * t.sin()),
            )
        })
        .collect();
    let mut aliased = Canvas::filled(size, size, Rgba8::WHITE)?;
    for &(p, q) in &fan {
        let (p, q) = (
            Pixel::new(p.0.round() as i32, p.1.round() as i32),
            Pixel::new(q.0.round() as i32, q.1.round() as i32),
        );
        aliased.plot_all(line::Midpoint::clipped(p, q, EVERYWHERE), &Solid(INK));
    }
    let mut panels = vec![aliased.magnified(4)?];
    for width in [1.0, 2.5] {
        let mut smooth = Canvas::filled(size, size, Rgba8::WHITE)?;
        for &(p, q) in &fan {
            for c in smooth_line(p, q, width)? {
                smooth.blend(c.pixel, INK, c.coverage);
            }
        }
        panels.push(smooth.magnified(4)?);
    }
    side_by_side(&panels, 14)
}
