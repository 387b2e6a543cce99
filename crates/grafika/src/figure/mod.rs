//! Magnified pixel-grid figures, drawn as the course draws them (slides 45, 53, 64, 72): the
//! raster's pixels are dots at the points of the integer grid, lit pixels are filled discs, and
//! the ideal curve is drawn thin over them.
//!
//! A [`GridFigure`] covers an inclusive rectangle of grid points at `scale` image pixels per grid
//! cell; grid point (x, y) sits at the centre of its cell. Lit pixels outside the rectangle are
//! dropped. The figure is rendered into a [`Canvas`] (origin bottom-left, like the grid).
//!
//! [`Plot`] draws in world coordinates instead (clipping and projection pictures).

mod plot;

pub use plot::{bounds, Plot};

use crate::canvas::{Canvas, Pixel, PixelRect};
use crate::color::Rgba8;
use crate::error::{Error, Result};

/// The largest figure side, in image pixels.
pub const MAX_SIDE: u64 = 8192;

/// Paper colour.
const PAPER: Rgba8 = Rgba8::rgb(255, 255, 255);
/// Grid lines.
const GRID: Rgba8 = Rgba8::rgb(215, 215, 222);
/// The axes x = 0 and y = 0 when they are in view.
const AXIS: Rgba8 = Rgba8::rgb(150, 150, 165);
/// Unlit pixel dots.
const DOT: Rgba8 = Rgba8::rgb(170, 170, 180);

/// A magnified grid with lit pixels and ideal curves.
#[derive(Clone, Debug)]
pub struct GridFigure {
    bounds: PixelRect,
    scale: u32,
    lit: Vec<(Pixel, Rgba8)>,
    curves: Vec<(Vec<(f64, f64)>, Rgba8)>,
}

impl GridFigure {
    /// A figure of the grid points in `bounds` at `scale` image pixels per cell (at least 4).
    /// Errors if the image would be larger than [`MAX_SIDE`] on a side.
    pub fn new(bounds: PixelRect, scale: u32) -> Result<GridFigure> {
        if scale < 4 {
            return Err(Error::Invalid {
                what: "figure scale",
                detail: format!("{scale} pixels per cell is too small to draw dots (at least 4)"),
            });
        }
        let cells_x = i64::from(bounds.x_max) - i64::from(bounds.x_min) + 1;
        let cells_y = i64::from(bounds.y_max) - i64::from(bounds.y_min) + 1;
        if cells_x <= 0 || cells_y <= 0 {
            return Err(Error::Invalid {
                what: "figure bounds",
                detail: format!("{bounds:?} is empty"),
            });
        }
        let (w, h) = (
            cells_x as u64 * u64::from(scale),
            cells_y as u64 * u64::from(scale),
        );
        if w > MAX_SIDE || h > MAX_SIDE {
            return Err(Error::TooLarge {
                what: "figure",
                detail: format!(
                    "{cells_x}×{cells_y} grid cells at scale {scale} would be {w}×{h} pixels \
                     (at most {MAX_SIDE} a side): use a smaller scale or clip"
                ),
            });
        }
        Ok(GridFigure {
            bounds,
            scale,
            lit: Vec::new(),
            curves: Vec::new(),
        })
    }

    /// The smallest figure bounds holding `pixels` and the points of `curves`, with a margin of
    /// `margin` cells. `None` when there is nothing to hold.
    pub fn fit<'a>(
        pixels: impl IntoIterator<Item = Pixel>,
        points: impl IntoIterator<Item = &'a (f64, f64)>,
        margin: i32,
    ) -> Option<PixelRect> {
        let mut r: Option<(i64, i64, i64, i64)> = None;
        let mut grow = |x: i64, y: i64| {
            r = Some(match r {
                None => (x, y, x, y),
                Some((x0, y0, x1, y1)) => (x0.min(x), y0.min(y), x1.max(x), y1.max(y)),
            });
        };
        for p in pixels {
            grow(p.x.into(), p.y.into());
        }
        for &(x, y) in points {
            if x.is_finite() && y.is_finite() {
                grow(x.floor() as i64, y.floor() as i64);
                grow(x.ceil() as i64, y.ceil() as i64);
            }
        }
        let (x0, y0, x1, y1) = r?;
        let m = i64::from(margin);
        let clamp = |v: i64| v.clamp(i64::from(i32::MIN), i64::from(i32::MAX)) as i32;
        Some(PixelRect {
            x_min: clamp(x0 - m),
            y_min: clamp(y0 - m),
            x_max: clamp(x1 + m),
            y_max: clamp(y1 + m),
        })
    }

    /// Lights a grid pixel in `color`.
    pub fn light(&mut self, p: Pixel, color: Rgba8) {
        if self.bounds.contains(p) {
            self.lit.push((p, color));
        }
    }

    /// Lights every pixel of an algorithm in `color`.
    pub fn light_all(&mut self, pixels: impl IntoIterator<Item = Pixel>, color: Rgba8) {
        for p in pixels {
            self.light(p, color);
        }
    }

    /// Adds an ideal curve: a polyline through points in grid coordinates.
    pub fn curve(&mut self, points: Vec<(f64, f64)>, color: Rgba8) {
        self.curves.push((points, color));
    }

    /// Image coordinates of a grid position.
    fn to_image(&self, x: f64, y: f64) -> (f64, f64) {
        let s = f64::from(self.scale);
        (
            (x - f64::from(self.bounds.x_min)) * s + s / 2.0,
            (y - f64::from(self.bounds.y_min)) * s + s / 2.0,
        )
    }

    /// Draws the figure.
    pub fn render(&self) -> Result<Canvas> {
        let s = self.scale;
        let cells_x = (i64::from(self.bounds.x_max) - i64::from(self.bounds.x_min) + 1) as u32;
        let cells_y = (i64::from(self.bounds.y_max) - i64::from(self.bounds.y_min) + 1) as u32;
        let mut canvas = Canvas::filled(cells_x * s, cells_y * s, PAPER)?;
        let half = (s / 2) as i32;
        // Grid lines through the grid points, the axes darker.
        for i in 0..cells_x {
            let gx = i64::from(self.bounds.x_min) + i64::from(i);
            let color = if gx == 0 { AXIS } else { GRID };
            let x = (i * s) as i32 + half;
            for y in 0..canvas.height() as i32 {
                canvas.set(x, y, color);
            }
        }
        for j in 0..cells_y {
            let gy = i64::from(self.bounds.y_min) + i64::from(j);
            let color = if gy == 0 { AXIS } else { GRID };
            let y = (j * s) as i32 + half;
            for x in 0..canvas.width() as i32 {
                canvas.set(x, y, color);
            }
        }
        let sf = f64::from(s);
        for j in 0..cells_y {
            for i in 0..cells_x {
                let (cx, cy) = (f64::from(i * s) + sf / 2.0, f64::from(j * s) + sf / 2.0);
                disc(&mut canvas, cx, cy, (sf * 0.1).max(1.0), DOT);
            }
        }
        for &(p, color) in &self.lit {
            let (cx, cy) = self.to_image(p.x.into(), p.y.into());
            disc(&mut canvas, cx, cy, sf * 0.36, color);
        }
        let width = (sf / 16.0).max(1.2);
        for (points, color) in &self.curves {
            let image: Vec<_> = points.iter().map(|&(x, y)| self.to_image(x, y)).collect();
            for w in image.windows(2) {
                segment(&mut canvas, w[0], w[1], width, *color);
            }
        }
        Ok(canvas)
    }
}

/// Blends `color` over the pixel with coverage `alpha` in [0, 1].
fn blend(canvas: &mut Canvas, x: i32, y: i32, color: Rgba8, alpha: f64) {
    if alpha <= 0.0 {
        return;
    }
    if let Some(under) = canvas.get(x, y) {
        canvas.set(x, y, under.lerp(color, alpha));
    }
}

/// An antialiased filled disc (coverage from the distance to the centre).
fn disc(canvas: &mut Canvas, cx: f64, cy: f64, r: f64, color: Rgba8) {
    let (x0, x1) = ((cx - r - 1.0).floor() as i32, (cx + r + 1.0).ceil() as i32);
    let (y0, y1) = ((cy - r - 1.0).floor() as i32, (cy + r + 1.0).ceil() as i32);
    for y in y0..=y1 {
        for x in x0..=x1 {
            let d = (f64::from(x) + 0.5 - cx).hypot(f64::from(y) + 0.5 - cy);
            blend(canvas, x, y, color, (r + 0.5 - d).clamp(0.0, 1.0));
        }
    }
}

/// An antialiased thin segment (coverage from the distance to the segment).
fn segment(
    canvas: &mut Canvas,
    (ax, ay): (f64, f64),
    (bx, by): (f64, f64),
    width: f64,
    color: Rgba8,
) {
    if ![ax, ay, bx, by].iter().all(|v| v.is_finite()) {
        return;
    }
    let reach = width / 2.0 + 1.0;
    let clamp_x = |v: f64| v.clamp(-1.0, f64::from(canvas.width()) + 1.0);
    let clamp_y = |v: f64| v.clamp(-1.0, f64::from(canvas.height()) + 1.0);
    let (x0, x1) = (
        clamp_x(ax.min(bx) - reach) as i32,
        clamp_x(ax.max(bx) + reach) as i32,
    );
    let (y0, y1) = (
        clamp_y(ay.min(by) - reach) as i32,
        clamp_y(ay.max(by) + reach) as i32,
    );
    let (dx, dy) = (bx - ax, by - ay);
    let len2 = dx * dx + dy * dy;
    for y in y0..=y1 {
        for x in x0..=x1 {
            let (px, py) = (f64::from(x) + 0.5, f64::from(y) + 0.5);
            let t = if len2 > 0.0 {
                (((px - ax) * dx + (py - ay) * dy) / len2).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let d = (px - ax - t * dx).hypot(py - ay - t * dy);
            let alpha = (width / 2.0 + 0.5 - d).clamp(0.0, 1.0);
            // Segments of a polyline overlap at their joints; keep the darker coverage.
            if let Some(under) = canvas.get(x, y) {
                let over = under.lerp(color, alpha);
                if alpha > 0.0 && distance(over, color) < distance(under, color) {
                    canvas.set(x, y, over);
                }
            }
        }
    }
}

fn distance(a: Rgba8, b: Rgba8) -> i32 {
    (i32::from(a.r) - i32::from(b.r)).abs()
        + (i32::from(a.g) - i32::from(b.g)).abs()
        + (i32::from(a.b) - i32::from(b.b)).abs()
}

/// `n + 1` points of the circle x² + y² = r² about (xc, yc).
pub fn circle_points(xc: f64, yc: f64, r: f64, n: usize) -> Vec<(f64, f64)> {
    ellipse_points(xc, yc, r, r, n)
}

/// `n + 1` points of the ellipse x²/a² + y²/b² = 1 about (xc, yc), closed.
pub fn ellipse_points(xc: f64, yc: f64, a: f64, b: f64, n: usize) -> Vec<(f64, f64)> {
    let n = n.max(4);
    (0..=n)
        .map(|k| {
            let t = std::f64::consts::TAU * k as f64 / n as f64;
            (xc + a * t.cos(), yc + b * t.sin())
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lit_pixels_are_discs_at_grid_points() {
        let bounds = PixelRect {
            x_min: 0,
            y_min: 0,
            x_max: 3,
            y_max: 2,
        };
        let mut f = GridFigure::new(bounds, 10).unwrap();
        f.light(Pixel::new(1, 2), Rgba8::BLACK);
        f.light(Pixel::new(50, 50), Rgba8::BLACK); // outside: dropped
        let c = f.render().unwrap();
        assert_eq!((c.width(), c.height()), (40, 30));
        // The disc's centre is at image (15, 25); the next cell's centre is only a grid dot.
        assert_eq!(c.get(15, 25), Some(Rgba8::BLACK));
        assert_ne!(c.get(25, 25), Some(Rgba8::BLACK));
    }

    #[test]
    fn oversized_figures_are_refused() {
        let huge = PixelRect {
            x_min: -100_000,
            y_min: 0,
            x_max: 100_000,
            y_max: 3,
        };
        assert!(GridFigure::new(huge, 16).is_err());
        assert!(GridFigure::new(PixelRect::of_size(4, 4).unwrap(), 2).is_err());
    }
}
