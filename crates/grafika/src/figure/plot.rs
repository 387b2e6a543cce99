//! Plots in world coordinates: a canvas with a window-to-viewport transform (slides 189–192),
//! for pictures of clipping and projections. Segments are clipped to the canvas
//! (Liang–Barsky) before they are rounded to pixels, so any coordinates draw in bounded time;
//! lines are midpoint lines (thick ones area-filled), polygons are scanline fills.

use crate::canvas::{Canvas, Pixel, Solid};
use crate::clip::line::liang_barsky;
use crate::clip::Window;
use crate::color::Rgba8;
use crate::error::Result;
use crate::math::{vec2, Mat3, Vec2};
use crate::raster::fill::{self, EdgeTable, FillRule};
use crate::raster::{line, thick};
use crate::transform::d2::{window_to_viewport, Rect};

/// A canvas addressed in world coordinates.
pub struct Plot {
    canvas: Canvas,
    screen_from_world: Mat3,
}

impl Plot {
    /// A `width` × `height` plot showing `world` (with `margin` pixels around it, the aspect
    /// ratio kept, centred), cleared to `background`.
    pub fn new(
        world: Rect,
        width: u32,
        height: u32,
        margin: u32,
        background: Rgba8,
    ) -> Result<Plot> {
        let canvas = Canvas::filled(width, height, background)?;
        let (w, h) = (
            f64::from(width.saturating_sub(2 * margin).max(1)),
            f64::from(height.saturating_sub(2 * margin).max(1)),
        );
        let (ww, wh) = (world.x_max - world.x_min, world.y_max - world.y_min);
        let s = (w / ww).min(h / wh);
        let (ox, oy) = (
            f64::from(margin) + (w - ww * s) / 2.0,
            f64::from(margin) + (h - wh * s) / 2.0,
        );
        let viewport = Rect::new(ox, oy, ox + ww * s, oy + wh * s)?;
        Ok(Plot {
            canvas,
            screen_from_world: window_to_viewport(&world, &viewport),
        })
    }

    /// The canvas drawn on, to draw on it directly (a picture under the plot's lines).
    pub fn canvas_mut(&mut self) -> &mut Canvas {
        &mut self.canvas
    }

    /// A world point's position on the canvas.
    pub fn to_screen(&self, p: Vec2) -> Vec2 {
        self.screen_from_world.transform_affine(p)
    }

    /// The segment in screen coordinates, clipped to a little beyond the canvas.
    fn screen_segment(&self, a: Vec2, b: Vec2) -> Option<(Vec2, Vec2)> {
        let bounds = Window::new(
            -8.0,
            -8.0,
            f64::from(self.canvas.width()) + 8.0,
            f64::from(self.canvas.height()) + 8.0,
        )
        .ok()?;
        liang_barsky(self.to_screen(a), self.to_screen(b), &bounds).0
    }

    fn pixel(p: Vec2) -> Pixel {
        Pixel::new(p.x.round() as i32, p.y.round() as i32)
    }

    /// A thin line.
    pub fn line(&mut self, a: Vec2, b: Vec2, color: Rgba8) {
        if let Some((p, q)) = self.screen_segment(a, b) {
            let rect = self.canvas.rect();
            self.canvas.plot_all(
                line::Midpoint::clipped(Self::pixel(p), Self::pixel(q), rect),
                &Solid(color),
            );
        }
    }

    /// A line `width` pixels wide.
    pub fn thick_line(&mut self, a: Vec2, b: Vec2, width: f64, color: Rgba8) {
        if let Some((p, q)) = self.screen_segment(a, b) {
            if let Ok(spans) = thick::area((p.x, p.y), (q.x, q.y), width) {
                self.canvas.fill_spans(spans, &Solid(color));
            }
        }
    }

    /// A dashed line: `dash` pixels drawn, `dash` skipped, measured along the line.
    pub fn dashed(&mut self, a: Vec2, b: Vec2, dash: f64, color: Rgba8) {
        if let Some((p, q)) = self.screen_segment(a, b) {
            if let Ok(pixels) =
                crate::raster::style::dashed(Self::pixel(p), Self::pixel(q), &[dash, dash])
            {
                self.canvas.plot_all(pixels, &Solid(color));
            }
        }
    }

    /// A polyline, closed or open.
    pub fn polyline(&mut self, points: &[Vec2], closed: bool, color: Rgba8) {
        let n = points.len();
        let segments = if closed { n } else { n.saturating_sub(1) };
        for i in 0..segments {
            self.line(points[i], points[(i + 1) % n], color);
        }
    }

    /// A filled polygon (parity rule).
    pub fn fill_polygon(&mut self, points: &[Vec2], color: Rgba8) {
        let contour: Vec<(f64, f64)> = points
            .iter()
            .map(|&p| {
                let s = self.to_screen(p);
                (s.x, s.y)
            })
            .collect();
        if let Ok(et) = EdgeTable::new(&[contour], FillRule::EvenOdd) {
            let rect = self.canvas.rect();
            et.fill_into(rect, &mut self.canvas.painter(Solid(color)));
        }
    }

    /// A dot of radius `r` pixels.
    pub fn dot(&mut self, p: Vec2, r: i64, color: Rgba8) {
        let s = self.to_screen(p);
        if s.x.abs() < 1e6 && s.y.abs() < 1e6 {
            if let Ok(spans) = fill::filled_circle(Self::pixel(s), r, Some(self.canvas.rect())) {
                self.canvas.fill_spans(spans, &Solid(color));
            }
        }
    }

    /// The picture.
    pub fn into_canvas(self) -> Canvas {
        self.canvas
    }
}

/// The smallest rectangle holding the points, grown by `pad` on every side.
pub fn bounds(points: &[Vec2], pad: f64) -> Result<Rect> {
    let (mut lo, mut hi) = (
        vec2(f64::INFINITY, f64::INFINITY),
        vec2(f64::NEG_INFINITY, f64::NEG_INFINITY),
    );
    for p in points.iter().filter(|p| p.is_finite()) {
        lo = vec2(lo.x.min(p.x), lo.y.min(p.y));
        hi = vec2(hi.x.max(p.x), hi.y.max(p.y));
    }
    Rect::new(lo.x - pad, lo.y - pad, hi.x + pad, hi.y + pad)
}
