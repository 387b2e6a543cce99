//! A trimmed parameter domain cut into what a renderer draws: whole grid cells, and triangles
//! where the trimming curves cross cells.
//!
//! The trimming loops are closed polylines in (u, v); the region kept is where their winding
//! number is positive (GLU: the region to the left of each curve — an outer loop runs
//! counter-clockwise, a hole clockwise). The grid lines `us` × `vs` make cells:
//!
//! 1. A cell whose open interior no loop edge crosses has one winding number inside; it is the
//!    winding number of its centre, found per row from the edges' crossings of the row's middle
//!    line (each crossing to the right counts +1 going up, −1 going down). An edge lying on a
//!    cell's side does not cross its interior: a loop along the domain's border keeps the border
//!    cells whole.
//! 2. A cell that an edge crosses (the chord of the edge through the closed cell has its midpoint
//!    inside the open cell) is cut: each loop whose bounding box meets the cell is clipped to the
//!    cell (Sutherland–Hodgman, which keeps the winding numbers inside the cell; a loop that only
//!    runs along the sides leaves a piece of no area, dropped), and the pieces go to GLU's
//!    tessellator (`gl::tess`) under the positive winding rule. Neighbouring cells compute the
//!    point where an edge crosses their common side by the same formula, so the triangles meet
//!    without cracks.

use crate::gl::tess::{self, Settings, Winding};

/// A point of the parameter domain (u, v).
pub type P2 = [f64; 2];

/// What [`tile`] gives.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Tiling {
    /// Runs of whole cells: (j, i₀, i₁) for the cells i₀ … i₁ − 1 of row j (between vs\[j\] and
    /// vs\[j + 1\]).
    pub runs: Vec<(usize, usize, usize)>,
    /// The triangles of the cut cells, counter-clockwise in (u, v).
    pub triangles: Vec<[P2; 3]>,
}

/// The signed area of a closed polygon (positive counter-clockwise).
pub fn area(p: &[P2]) -> f64 {
    let n = p.len();
    (0..n)
        .map(|k| {
            let (a, b) = (p[k], p[(k + 1) % n]);
            a[0] * b[1] - b[0] * a[1]
        })
        .sum::<f64>()
        / 2.0
}

/// The edges of a closed loop (a last point equal to the first adds no edge).
fn edges(lp: &[P2]) -> impl Iterator<Item = (P2, P2)> + '_ {
    let n = lp.len();
    (0..n)
        .map(move |k| (lp[k], lp[(k + 1) % n]))
        .filter(|(a, b)| a != b)
}

/// Whether the segment a–b crosses the open rectangle [u₀, u₁] × [v₀, v₁] (Liang–Barsky: the
/// chord's midpoint is strictly inside).
fn crosses(a: P2, b: P2, lo: P2, hi: P2) -> bool {
    let d = [b[0] - a[0], b[1] - a[1]];
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for k in 0..2 {
        for (p, q) in [(-d[k], a[k] - lo[k]), (d[k], hi[k] - a[k])] {
            if p == 0.0 {
                if q < 0.0 {
                    return false;
                }
            } else {
                let r = q / p;
                if p < 0.0 {
                    t0 = t0.max(r);
                } else {
                    t1 = t1.min(r);
                }
            }
        }
    }
    if t0 > t1 {
        return false;
    }
    let t = (t0 + t1) / 2.0;
    let m = [a[0] + t * d[0], a[1] + t * d[1]];
    (0..2).all(|k| m[k] > lo[k] && m[k] < hi[k])
}

/// The point where a–b meets the line `coord[k] = at`, computed from the segment's ends in
/// the order given (the same for the two cells beside the line).
fn meet(a: P2, b: P2, k: usize, at: f64) -> P2 {
    let t = (at - a[k]) / (b[k] - a[k]);
    let mut p = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
    p[k] = at;
    p
}

/// A closed loop clipped to the rectangle (Sutherland–Hodgman, side by side).
fn clip(lp: &[P2], lo: P2, hi: P2) -> Vec<P2> {
    let mut out: Vec<P2> = lp.to_vec();
    for (k, at, keep_above) in [
        (0, lo[0], true),
        (0, hi[0], false),
        (1, lo[1], true),
        (1, hi[1], false),
    ] {
        let inside = |p: &P2| if keep_above { p[k] >= at } else { p[k] <= at };
        let input = std::mem::take(&mut out);
        let n = input.len();
        for m in 0..n {
            let (a, b) = (input[m], input[(m + 1) % n]);
            match (inside(&a), inside(&b)) {
                (true, true) => out.push(b),
                (true, false) => out.push(meet(a, b, k, at)),
                (false, true) => {
                    out.push(meet(a, b, k, at));
                    out.push(b);
                }
                (false, false) => {}
            }
        }
        if out.is_empty() {
            break;
        }
    }
    out
}

/// The bounding box of a loop.
fn bounds(lp: &[P2]) -> (P2, P2) {
    lp.iter().fold(
        ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]),
        |(lo, hi), p| {
            (
                [lo[0].min(p[0]), lo[1].min(p[1])],
                [hi[0].max(p[0]), hi[1].max(p[1])],
            )
        },
    )
}

/// The cells of the grid `us` × `vs` (strictly increasing) inside the region the `loops`
/// keep, and the triangles of the cells they cut. Non-finite points are left out of the loops.
pub fn tile(loops: &[Vec<P2>], us: &[f64], vs: &[f64]) -> Tiling {
    let loops: Vec<Vec<P2>> = loops
        .iter()
        .map(|l| {
            l.iter()
                .copied()
                .filter(|p| p.iter().all(|c| c.is_finite()))
                .collect::<Vec<_>>()
        })
        .filter(|l: &Vec<P2>| l.len() >= 2)
        .collect();
    let boxes: Vec<(P2, P2)> = loops.iter().map(|l| bounds(l)).collect();
    let (nu, nv) = (us.len().saturating_sub(1), vs.len().saturating_sub(1));
    let mut out = Tiling::default();
    if nu == 0 || nv == 0 {
        return out;
    }
    // which cells an edge crosses
    let mut cut = vec![false; nu * nv];
    let cell_of = |lines: &[f64], x: f64| -> usize {
        lines
            .partition_point(|&l| l <= x)
            .saturating_sub(1)
            .min(lines.len() - 2)
    };
    for lp in &loops {
        for (a, b) in edges(lp) {
            let (i0, i1) = (cell_of(us, a[0].min(b[0])), cell_of(us, a[0].max(b[0])));
            let (j0, j1) = (cell_of(vs, a[1].min(b[1])), cell_of(vs, a[1].max(b[1])));
            for j in j0..=j1 {
                for i in i0..=i1 {
                    if !cut[j * nu + i] && crosses(a, b, [us[i], vs[j]], [us[i + 1], vs[j + 1]]) {
                        cut[j * nu + i] = true;
                    }
                }
            }
        }
    }
    let settings = Settings {
        winding: Winding::Positive,
        boundary_only: false,
        normal: [0.0, 0.0, 1.0],
    };
    for j in 0..nv {
        // the winding number of each cell's centre, from the row's middle line
        let v = (vs[j] + vs[j + 1]) / 2.0;
        let mut crossings: Vec<(f64, i64)> = Vec::new();
        for lp in &loops {
            for (a, b) in edges(lp) {
                if (a[1] <= v) != (b[1] <= v) {
                    let u = meet(a, b, 1, v)[0];
                    crossings.push((u, if b[1] > a[1] { 1 } else { -1 }));
                }
            }
        }
        crossings.sort_by(|x, y| x.0.total_cmp(&y.0));
        let mut right = crossings.len();
        let mut winding: i64 = 0;
        let mut inside = vec![false; nu];
        for i in (0..nu).rev() {
            let u = (us[i] + us[i + 1]) / 2.0;
            while right > 0 && crossings[right - 1].0 > u {
                right -= 1;
                winding += crossings[right].1;
            }
            inside[i] = winding > 0;
        }
        let mut run: Option<usize> = None;
        for i in 0..=nu {
            let whole = i < nu && !cut[j * nu + i] && inside[i];
            match (whole, run) {
                (true, None) => run = Some(i),
                (false, Some(i0)) => {
                    out.runs.push((j, i0, i));
                    run = None;
                }
                _ => {}
            }
            if i < nu && cut[j * nu + i] {
                let (lo, hi) = ([us[i], vs[j]], [us[i + 1], vs[j + 1]]);
                let cell_area = (hi[0] - lo[0]) * (hi[1] - lo[1]);
                let mut points: Vec<[f64; 3]> = Vec::new();
                let mut contours: Vec<Vec<usize>> = Vec::new();
                for (lp, (blo, bhi)) in loops.iter().zip(&boxes) {
                    if blo[0] > hi[0] || bhi[0] < lo[0] || blo[1] > hi[1] || bhi[1] < lo[1] {
                        continue;
                    }
                    let piece = clip(lp, lo, hi);
                    if piece.len() < 3 || area(&piece).abs() <= 1e-12 * cell_area {
                        continue;
                    }
                    contours.push((points.len()..points.len() + piece.len()).collect());
                    points.extend(piece.iter().map(|p| [p[0], p[1], 0.0]));
                }
                let Some(t) = tess::tessellate(&points, &contours, &settings, true) else {
                    continue;
                };
                let at = |k: usize| -> P2 {
                    let p = if k < points.len() {
                        points[k]
                    } else {
                        t.combined[k - points.len()].coords
                    };
                    [p[0], p[1]]
                };
                for tri in &t.triangles {
                    let mut c = [at(tri[0].0), at(tri[1].0), at(tri[2].0)];
                    let a = area(&c);
                    if a.abs() <= 1e-14 * cell_area {
                        continue;
                    }
                    if a < 0.0 {
                        c.swap(1, 2);
                    }
                    out.triangles.push(c);
                }
            }
        }
    }
    out
}
