//! Plots of functions y = f(x, z) with the horizon-line algorithm (slides 295–305).
//!
//! The function is sampled on an M × N grid over [x_min, x_max] × [z_min, z_max] (the matrix Y
//! of slide 296) and seen in parallel projection from an azimuth (a turn about the y axis) and
//! an elevation. The grid's lines are drawn from the front to the back against the
//! [`horizon::Horizon`], the upper and lower silhouette of what is drawn so far; only what is
//! above or below it shows:
//!
//! - [`Lines::X`]: the lines of constant z (along x), front to back (slides 297–300);
//! - [`Lines::Z`]: the lines of constant x, the same way (slide 301);
//! - [`Lines::Both`]: the x-lines front to back, and after each one the pieces of the z-lines
//!   between it and the previous x-line (slide 304) — each band tested against the silhouette
//!   of the bands before it, then taken into it;
//! - [`Lines::Overlaid`]: the x-line and the z-line pictures drawn over each other, the wrong
//!   picture of slide 303 (a z-line shows through where only x-lines hid it).
//!
//! Why front to back works: at a fixed screen x, the points of every line of constant z lie in
//! one vertical plane, ordered in depth by z alone; so at each screen x the lines come in
//! depth order and a line's point is hidden exactly when it lies between the lowest and the
//! highest point drawn there before it. The lines must not be seen edge-on: x-lines need an
//! azimuth that is not ±90°, z-lines one that is not 0° or 180°.
//!
//! Samples that are not finite (ln of a negative, division by zero) break the lines there: no
//! segment touching such a sample is drawn. [`expr::Expr`] is the expression language of
//! `grafika plot "EXPR"`.

pub mod expr;
pub mod horizon;

use crate::drawing::{Drawing, Style};
use crate::error::{Error, Result};
use crate::math::{vec2, Vec2};
use horizon::Horizon;

/// Which lines of the grid are drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Lines {
    /// Lines of constant z (along x).
    X,
    /// Lines of constant x (along z).
    Z,
    /// Both, combined correctly (slide 304).
    Both,
    /// The x-line and z-line pictures overlaid: slide 303's wrong picture.
    Overlaid,
}

impl Lines {
    /// The command-line names: `x`, `z`, `both`, `overlay`.
    pub fn from_name(name: &str) -> Option<Lines> {
        Some(match name {
            "x" => Lines::X,
            "z" => Lines::Z,
            "both" => Lines::Both,
            "overlay" => Lines::Overlaid,
            _ => return None,
        })
    }
}

/// What to plot and how.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spec {
    /// The x range.
    pub x: (f64, f64),
    /// The z range.
    pub z: (f64, f64),
    /// Samples along x (M) and along z (N), each at least 2.
    pub grid: (usize, usize),
    /// Which lines.
    pub lines: Lines,
    /// Azimuth and elevation in degrees: the view turns the grid by the azimuth about the y
    /// axis, then looks down at it from the elevation (|elevation| < 90).
    pub view: (f64, f64),
    /// The picture's size in pixels.
    pub size: (u32, u32),
}

impl Default for Spec {
    fn default() -> Spec {
        Spec {
            x: (-3.0, 3.0),
            z: (-3.0, 3.0),
            grid: (41, 41),
            lines: Lines::Both,
            view: (30.0, 30.0),
            size: (800, 600),
        }
    }
}

/// Which line of the grid a segment belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Line {
    /// The line of constant z = the grid's `k`-th z.
    X(usize),
    /// The line of constant x = the grid's `k`-th x.
    Z(usize),
}

/// A visible piece of a grid line, in pixels (y down).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment {
    /// Where it starts.
    pub a: Vec2,
    /// Where it ends.
    pub b: Vec2,
    /// The line it is a piece of.
    pub line: Line,
}

/// A finished plot.
#[derive(Clone, Debug, PartialEq)]
pub struct Plot {
    /// The picture's size.
    pub size: (u32, u32),
    /// The visible pieces, in the order they were found (front to back).
    pub segments: Vec<Segment>,
    /// The grid's points in pixels (y down), `points[j][i]` at the `i`-th x and `j`-th z;
    /// `None` where the sample is not finite.
    pub points: Vec<Vec<Option<Vec2>>>,
    /// The break points of the final upper and lower silhouette (of the last pass).
    pub break_points: usize,
}

impl Plot {
    /// The visible pieces as a drawing.
    pub fn drawing(&self) -> Drawing {
        let mut d = Drawing::new(self.size.0, self.size.1);
        for s in &self.segments {
            d.push(s.a, s.b, Style::Solid);
        }
        d
    }
}

/// The largest grid (M · N) accepted.
pub const MAX_SAMPLES: usize = 1 << 22;

/// The segments of one band, each with its line (`None`: a side of the surface, which hides
/// but is not drawn): drawn against the silhouette of the bands before it.
type Band = Vec<(Vec2, Vec2, Option<Line>)>;

/// Plots `f` (an expression's [`expr::Expr::eval`], or any function of x and z).
pub fn plot(f: impl Fn(f64, f64) -> f64, spec: &Spec) -> Result<Plot> {
    let invalid = |detail: String| Error::Invalid {
        what: "plot",
        detail,
    };
    let (m, n) = spec.grid;
    let range_ok = |r: (f64, f64)| r.0.is_finite() && r.1.is_finite() && r.0 < r.1;
    if !range_ok(spec.x) || !range_ok(spec.z) {
        return Err(invalid(format!(
            "ranges x {:?}, z {:?}: each needs finite ends, the first below the second",
            spec.x, spec.z
        )));
    }
    if m < 2 || n < 2 || m.saturating_mul(n) > MAX_SAMPLES {
        return Err(invalid(format!(
            "grid {m} × {n}: each side at least 2, at most {MAX_SAMPLES} samples"
        )));
    }
    let (w, h) = spec.size;
    if w == 0 || h == 0 || u64::from(w) * u64::from(h) > crate::canvas::MAX_PIXELS {
        return Err(invalid(format!("picture size {w}×{h}")));
    }
    let (az, el) = spec.view;
    if !(az.is_finite() && el.is_finite() && el.abs() < 90.0) {
        return Err(invalid(format!(
            "view {az} {el}: a finite azimuth and an elevation strictly between -90 and 90"
        )));
    }
    let (sa, ca) = az.to_radians().sin_cos();
    let (se, ce) = el.to_radians().sin_cos();
    let x_lines = spec.lines != Lines::Z;
    let z_lines = spec.lines != Lines::X;
    if x_lines && ca.abs() < 1e-6 {
        return Err(invalid(format!(
            "azimuth {az}: the x-lines are seen edge-on (choose one away from ±90°)"
        )));
    }
    if z_lines && sa.abs() < 1e-6 {
        return Err(invalid(format!(
            "azimuth {az}: the z-lines are seen edge-on (choose one away from 0° and 180°)"
        )));
    }

    // Sample and project: screen x = u, screen y (up) = y·cos(el) + w·sin(el), with (u, w) the
    // grid turned by the azimuth (w grows away from the viewer).
    let xs: Vec<f64> = (0..m)
        .map(|i| spec.x.0 + (spec.x.1 - spec.x.0) * i as f64 / (m - 1) as f64)
        .collect();
    let zs: Vec<f64> = (0..n)
        .map(|j| spec.z.0 + (spec.z.1 - spec.z.0) * j as f64 / (n - 1) as f64)
        .collect();
    let mut up: Vec<Vec<Option<Vec2>>> = Vec::with_capacity(n);
    let (mut lo, mut hi) = (
        vec2(f64::INFINITY, f64::INFINITY),
        vec2(f64::NEG_INFINITY, f64::NEG_INFINITY),
    );
    for &z in &zs {
        let row: Vec<Option<Vec2>> = xs
            .iter()
            .map(|&x| {
                let y = f(x, z);
                let (u, wd) = (x * ca - z * sa, x * sa + z * ca);
                let p = vec2(u, y * ce + wd * se);
                (y.is_finite() && p.is_finite()).then_some(p)
            })
            .collect();
        for p in row.iter().flatten() {
            lo = vec2(lo.x.min(p.x), lo.y.min(p.y));
            hi = vec2(hi.x.max(p.x), hi.y.max(p.y));
        }
        up.push(row);
    }
    // Fit into the picture with a margin, keeping the aspect; y turned to point down.
    let (fw, fh) = (f64::from(w), f64::from(h));
    let margin = 0.05 * fw.min(fh);
    let span = hi - lo;
    let scale = [(fw - 2.0 * margin) / span.x, (fh - 2.0 * margin) / span.y]
        .into_iter()
        .filter(|s| s.is_finite() && *s > 0.0)
        .fold(f64::INFINITY, f64::min);
    let scale = if scale.is_finite() { scale } else { 1.0 };
    let centre = vec2(0.5 * (lo.x + hi.x), 0.5 * (lo.y + hi.y));
    let to_pixel = |p: Vec2| {
        vec2(
            fw / 2.0 + (p.x - centre.x) * scale,
            fh / 2.0 - (p.y - centre.y) * scale,
        )
    };
    let points: Vec<Vec<Option<Vec2>>> = up
        .iter()
        .map(|row| row.iter().map(|p| p.map(to_pixel)).collect())
        .collect();
    // The horizon works with y up, in pixels.
    let upward = |p: Vec2| vec2(p.x, fh - p.y);
    let at = |i: usize, j: usize| points[j][i].map(upward);
    let seg = |p: Option<Vec2>, q: Option<Vec2>| p.zip(q);

    // The bands, front to back: x-lines in the order of growing w at each screen x (by z, or
    // by −z when the azimuth turns the grid round), z-lines by x likewise.
    let z_order: Vec<usize> = if ca > 0.0 {
        (0..n).collect()
    } else {
        (0..n).rev().collect()
    };
    let x_order: Vec<usize> = if sa > 0.0 {
        (0..m).collect()
    } else {
        (0..m).rev().collect()
    };
    let x_line = |j: usize| -> Band {
        (0..m - 1)
            .filter_map(|i| seg(at(i, j), at(i + 1, j)).map(|(p, q)| (p, q, Some(Line::X(j)))))
            .collect()
    };
    let z_line = |i: usize| -> Band {
        (0..n - 1)
            .filter_map(|j| seg(at(i, j), at(i, j + 1)).map(|(p, q)| (p, q, Some(Line::Z(i)))))
            .collect()
    };
    // The surface between two consecutive lines hides what is behind it up to its sides: the
    // edges that join the lines' ends (where a line ends or breaks) go into the silhouette
    // without being drawn, so that nothing shows through the gap beyond a line's end.
    let sides = |ends: &dyn Fn(usize) -> (Option<Vec2>, Option<Vec2>), len: usize| -> Band {
        (0..len)
            .filter(|&k| {
                let end = |k: Option<usize>| {
                    k.and_then(|k| (k < len).then(|| ends(k)))
                        .is_none_or(|(p, q)| p.is_none() || q.is_none())
                };
                end(k.checked_sub(1)) || end(Some(k + 1))
            })
            .filter_map(|k| {
                let (p, q) = ends(k);
                seg(p, q).map(|(p, q)| (p, q, None))
            })
            .collect()
    };
    let x_band = |prev: Option<usize>, j: usize, z_pieces: bool| -> Band {
        let mut band = x_line(j);
        if let Some(prev) = prev {
            let rungs = |i: usize| (at(i, prev), at(i, j));
            if z_pieces {
                band.extend((0..m).filter_map(|i| {
                    seg(at(i, prev), at(i, j)).map(|(p, q)| (p, q, Some(Line::Z(i))))
                }));
            } else {
                band.extend(sides(&rungs, m));
            }
        }
        band
    };
    let z_band = |prev: Option<usize>, i: usize| -> Band {
        let mut band = z_line(i);
        if let Some(prev) = prev {
            band.extend(sides(&|j: usize| (at(prev, j), at(i, j)), n));
        }
        band
    };
    let x_bands = |z_pieces: bool| -> Vec<Band> {
        z_order
            .iter()
            .enumerate()
            .map(|(k, &j)| x_band(k.checked_sub(1).map(|k| z_order[k]), j, z_pieces))
            .collect()
    };
    let z_bands = || -> Vec<Band> {
        x_order
            .iter()
            .enumerate()
            .map(|(k, &i)| z_band(k.checked_sub(1).map(|k| x_order[k]), i))
            .collect()
    };
    let passes: Vec<Vec<Band>> = match spec.lines {
        Lines::X => vec![x_bands(false)],
        Lines::Z => vec![z_bands()],
        Lines::Overlaid => vec![x_bands(false), z_bands()],
        Lines::Both => vec![x_bands(true)],
    };
    let eps = 1e-9 * fw.max(fh);
    let mut segments = Vec::new();
    let mut break_points = 0;
    for bands in passes {
        let mut horizon = Horizon::new();
        for band in bands {
            for &(p, q, line) in &band {
                let Some(line) = line else { continue };
                for (t0, t1) in horizon.visible(p, q, eps) {
                    let (a, b) = (horizon::point_at(p, q, t0), horizon::point_at(p, q, t1));
                    if (b - a).length() > eps {
                        segments.push(Segment {
                            a: upward(a),
                            b: upward(b),
                            line,
                        });
                    }
                }
            }
            // The band's own silhouette first (it is short), then one pass over the whole.
            let own: Vec<(Vec2, Vec2)> = band.iter().map(|&(p, q, _)| (p, q)).collect();
            horizon = horizon.merge(&Horizon::of_segments(&own));
        }
        break_points = horizon.break_points();
    }
    Ok(Plot {
        size: spec.size,
        segments,
        points,
        break_points,
    })
}

#[cfg(test)]
mod tests;
