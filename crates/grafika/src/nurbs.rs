//! NURBS curves and surfaces (GLU 1.3 §7) as algorithms: knot vectors checked as GLU checks
//! them, B-splines cut into their Bézier pieces, the number of samples a piece needs for a
//! sampling tolerance, and a trimmed parameter domain cut into grid cells and triangles
//! ([`trim`]). The GLU object that draws them through the GL calls is `gl::nurbs`.
//!
//! A B-spline of order k (degree p = k − 1) over the knots t₀ ≤ t₁ ≤ … ≤ t_{n+p} with control
//! points d₀ … d_{n−1} is, on each span [tᵢ, tᵢ₊₁) with p ≤ i < n, a polynomial of degree p that
//! depends on d_{i−p} … dᵢ only. Its Bézier control points over the span [a, b] are the values
//! of the span's blossom f(a, …, a, b, …, b) (p − j a's and j b's for the j-th point), each
//! computed by de Boor's algorithm with a different parameter at each level:
//! d_m ← (1 − α) d_{m−1} + α d_m, α = (u_r − t_m)/(t_{m+p+1−r} − t_m), for r = 1 … p and
//! m = i … i − p + r. Rational curves and surfaces are given in homogeneous coordinates
//! (x·w, y·w, z·w, w), in which all of this is linear.
//!
//! Sampling (GLU's rules): each Bézier piece is projected by the sampling matrices (the
//! modelview and projection matrices and the viewport, or none for the object-space methods);
//! an upper bound of its first (path length) or second (parametric error) derivative is the
//! largest difference of neighbouring projected control points times p over the piece's length
//! (times (p − 1)/length again for the second); the step is the tolerance over that bound
//! (√(8 · tolerance / bound) for the error), and the piece gets 1 + ⌊length / step⌋ steps;
//! GLU_DOMAIN_DISTANCE gives it the U or V step count per unit of parameter length.

pub mod trim;

use crate::math::{vec4, Mat4, Vec4};

#[cfg(test)]
mod tests;

/// GLU's largest order.
pub const MAX_ORDER: usize = 24;

/// Knots nearer than this count as one (GLU's tolerance).
const KNOT_TOLERANCE: f64 = 1.0e-5;

/// What is wrong with a knot vector: GLU's NURBS errors 1 … 5 ([`KnotError::number`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum KnotError {
    /// An order below 1 or above [`MAX_ORDER`] ("spline order un-supported").
    Order,
    /// Fewer than twice the order knots ("too few knots").
    TooFew,
    /// The valid range t_p … t_n is empty ("valid knot range is empty").
    EmptyRange,
    /// A knot below its predecessor ("decreasing knot sequence").
    Decreasing,
    /// An inner knot repeated more than the order ("knot multiplicity greater than order").
    Multiplicity,
}

impl KnotError {
    /// The number n of GLU_NURBS_ERRORn.
    pub fn number(self) -> u32 {
        match self {
            KnotError::Order => 1,
            KnotError::TooFew => 2,
            KnotError::EmptyRange => 3,
            KnotError::Decreasing => 4,
            KnotError::Multiplicity => 5,
        }
    }
}

/// Checks a knot vector for a spline of `order`, as GLU does (a non-finite knot counts as a
/// decreasing sequence).
pub fn check_knots(knots: &[f64], order: usize) -> Result<(), KnotError> {
    if !(1..=MAX_ORDER).contains(&order) {
        return Err(KnotError::Order);
    }
    if knots.len() < 2 * order {
        return Err(KnotError::TooFew);
    }
    if knots.iter().any(|k| !k.is_finite()) || knots.windows(2).any(|w| w[0] > w[1]) {
        return Err(KnotError::Decreasing);
    }
    let last = knots.len() - 1;
    if (knots[last - (order - 1)] - knots[order - 1]).abs() < KNOT_TOLERANCE {
        return Err(KnotError::EmptyRange);
    }
    // multiplicities of the knots but the first and the last
    let mut run = 1;
    for i in (2..last).rev() {
        if knots[i] - knots[i - 1] < KNOT_TOLERANCE {
            run += 1;
            if run > order {
                return Err(KnotError::Multiplicity);
            }
        } else {
            run = 1;
        }
    }
    Ok(())
}

/// One Bézier piece of a B-spline curve: its parameter span and its `order` control points.
#[derive(Clone, Debug, PartialEq)]
pub struct Piece {
    /// The span [a, b] of the curve's parameter.
    pub span: (f64, f64),
    /// The Bézier control points over the span.
    pub points: Vec<Vec<f64>>,
}

/// The spans of the valid range a knot vector cuts into pieces: (i, a, b) for each
/// tᵢ < tᵢ₊₁ with order − 1 ≤ i < knots − order (knots nearer than GLU's tolerance are one).
pub fn spans(knots: &[f64], order: usize) -> Vec<(usize, f64, f64)> {
    let n = knots.len() - order;
    (order - 1..n)
        .filter(|&i| knots[i + 1] - knots[i] >= KNOT_TOLERANCE)
        .map(|i| (i, knots[i], knots[i + 1]))
        .collect()
}

/// The blossom of the span i of a B-spline of degree p at the parameters `u` (p of them).
fn blossom(knots: &[f64], p: usize, i: usize, points: &[Vec<f64>], u: &[f64]) -> Vec<f64> {
    let mut d: Vec<Vec<f64>> = points[i - p..=i].to_vec();
    for (r, &ur) in u.iter().enumerate().map(|(r, u)| (r + 1, u)) {
        for m in (i - p + r..=i).rev() {
            let (lo, hi) = (knots[m], knots[m + p + 1 - r]);
            let a = (ur - lo) / (hi - lo);
            let k = m - (i - p);
            for c in 0..d[k].len() {
                d[k][c] = (1.0 - a) * d[k - 1][c] + a * d[k][c];
            }
        }
    }
    d.pop().expect("p + 1 points")
}

/// The Bézier control points of span i over [a, b] (within the span, or beyond it: the
/// span's polynomial).
fn piece(knots: &[f64], order: usize, points: &[Vec<f64>], (i, a, b): (usize, f64, f64)) -> Piece {
    let p = order - 1;
    let points = (0..order)
        .map(|j| {
            let u: Vec<f64> = (0..p).map(|r| if r < p - j { a } else { b }).collect();
            blossom(knots, p, i, points, &u)
        })
        .collect();
    Piece {
        span: (a, b),
        points,
    }
}

/// The breakpoints of a knot vector: the ends of its [`spans`], in order.
pub fn breakpoints(knots: &[f64], order: usize) -> Vec<f64> {
    let s = spans(knots, order);
    let mut out: Vec<f64> = s.iter().map(|&(_, a, _)| a).collect();
    out.extend(s.last().map(|&(_, _, b)| b));
    out
}

/// The sorted union of breakpoint lists within [lo, hi] (nearer than GLU's knot tolerance
/// counts as one; lo and hi themselves included).
pub fn merge_breakpoints(lists: &[Vec<f64>], lo: f64, hi: f64) -> Vec<f64> {
    let mut all: Vec<f64> = lists
        .iter()
        .flatten()
        .copied()
        .filter(|&t| t > lo && t < hi)
        .collect();
    all.push(lo);
    all.push(hi);
    all.sort_by(f64::total_cmp);
    all.dedup_by(|b, a| *b - *a < KNOT_TOLERANCE);
    if let Some(last) = all.last_mut() {
        *last = hi;
    }
    all
}

/// A B-spline curve's Bézier pieces over each pair of consecutive `breaks` (each piece is the
/// polynomial of the span that holds its middle, or the nearest valid span). The knots must
/// pass [`check_knots`] and there must be knots − order control points.
pub fn bezier_pieces_at(
    knots: &[f64],
    order: usize,
    points: &[Vec<f64>],
    breaks: &[f64],
) -> Vec<Piece> {
    assert_eq!(
        points.len() + order,
        knots.len(),
        "knots − order control points"
    );
    let s = spans(knots, order);
    breaks
        .windows(2)
        .map(|w| {
            let mid = (w[0] + w[1]) / 2.0;
            let k = s.partition_point(|&(_, a, _)| a <= mid).saturating_sub(1);
            piece(knots, order, points, (s[k].0, w[0], w[1]))
        })
        .collect()
}

/// A B-spline curve's Bézier pieces, in parameter order, one per span of its knots.
pub fn bezier_pieces(knots: &[f64], order: usize, points: &[Vec<f64>]) -> Vec<Piece> {
    bezier_pieces_at(knots, order, points, &breakpoints(knots, order))
}

/// One Bézier patch of a B-spline surface: its spans and its control net (u-major).
#[derive(Clone, Debug, PartialEq)]
pub struct Patch {
    /// The span [a, b] of u.
    pub u: (f64, f64),
    /// The span [c, d] of v.
    pub v: (f64, f64),
    /// `points[i][j]`: the i-th along u, the j-th along v.
    pub points: Vec<Vec<Vec<f64>>>,
}

/// A B-spline surface's Bézier patches over the cells of `u_breaks` × `v_breaks`, u-major:
/// `points[i][j]` (u-major) over the two knot vectors, each passing [`check_knots`].
pub fn bezier_patches_at(
    (u_knots, u_order): (&[f64], usize),
    (v_knots, v_order): (&[f64], usize),
    points: &[Vec<Vec<f64>>],
    (u_breaks, v_breaks): (&[f64], &[f64]),
) -> Vec<Patch> {
    let nv = v_knots.len() - v_order;
    // along u for each column j: columns[j][piece]
    let columns: Vec<Vec<Piece>> = (0..nv)
        .map(|j| {
            let column: Vec<Vec<f64>> = points.iter().map(|row| row[j].clone()).collect();
            bezier_pieces_at(u_knots, u_order, &column, u_breaks)
        })
        .collect();
    let mut out = Vec::new();
    for (su, w) in u_breaks.windows(2).enumerate() {
        // the rows of this u-piece, each a B-spline along v
        let rows: Vec<Vec<Piece>> = (0..u_order)
            .map(|i| {
                let row: Vec<Vec<f64>> = columns.iter().map(|c| c[su].points[i].clone()).collect();
                bezier_pieces_at(v_knots, v_order, &row, v_breaks)
            })
            .collect();
        for (sv, x) in v_breaks.windows(2).enumerate() {
            out.push(Patch {
                u: (w[0], w[1]),
                v: (x[0], x[1]),
                points: rows.iter().map(|r| r[sv].points.clone()).collect(),
            });
        }
    }
    out
}

/// A B-spline surface's Bézier patches, one per pair of spans of its knots, u-major.
pub fn bezier_patches(
    u: (&[f64], usize),
    v: (&[f64], usize),
    points: &[Vec<Vec<f64>>],
) -> Vec<Patch> {
    let (ub, vb) = (breakpoints(u.0, u.1), breakpoints(v.0, v.1));
    bezier_patches_at(u, v, points, (&ub, &vb))
}

/// How GLU chooses the number of samples (GLU_SAMPLING_METHOD).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Sampling {
    /// GLU_PATH_LENGTH / GLU_OBJECT_PATH_LENGTH: at most this length (pixels, or object units)
    /// between samples.
    PathLength(f64),
    /// GLU_PARAMETRIC_ERROR / GLU_OBJECT_PARAMETRIC_ERROR: at most this distance (pixels or
    /// object units) between the curve and its polyline.
    ParametricError(f64),
    /// GLU_DOMAIN_DISTANCE: this many samples per unit of the parameter.
    Domain(f64),
}

/// The number of steps a Bézier piece over a parameter range of `length` needs, from its
/// control points as the sampling sees them (projected to pixels, or in object space,
/// homogeneous coordinates divided out): at least 1, at most 2¹⁶.
pub fn steps(points: &[Vec<f64>], length: f64, sampling: Sampling) -> usize {
    const MOST: f64 = 65536.0;
    let count = |n: f64| -> usize {
        if n.is_nan() {
            1
        } else {
            n.clamp(1.0, MOST) as usize
        }
    };
    let p = points.len().saturating_sub(1) as f64;
    // the largest `order`-th difference of the points
    let bound = |order: usize| -> f64 {
        let mut d: Vec<Vec<f64>> = points.to_vec();
        for _ in 0..order {
            d = d
                .windows(2)
                .map(|w| w[1].iter().zip(&w[0]).map(|(b, a)| b - a).collect())
                .collect();
        }
        d.iter()
            .map(|v| v.iter().map(|c| c * c).sum::<f64>().sqrt())
            .fold(0.0, f64::max)
    };
    match sampling {
        Sampling::Domain(rate) => count(rate * length),
        Sampling::PathLength(tolerance) => {
            let velocity = bound(1) * p / length;
            match (velocity > 0.0, tolerance > 0.0) {
                (true, true) => count(1.0 + (velocity * length / tolerance).floor()),
                (true, false) => count(MOST),
                (false, _) => 1,
            }
        }
        Sampling::ParametricError(tolerance) => {
            let acceleration = bound(2) * p * (p - 1.0) / (length * length);
            match (acceleration > 0.0, tolerance > 0.0) {
                (true, true) => {
                    let step = (8.0 * tolerance / acceleration).sqrt();
                    count(1.0 + (length / step).floor())
                }
                (true, false) => count(MOST),
                (false, _) => 1,
            }
        }
    }
}

/// A control point (3 components, w = 1, or 4 homogeneous) as a homogeneous point.
pub fn homogeneous(p: &[f64]) -> Vec4 {
    let at = |k: usize| p.get(k).copied().unwrap_or(0.0);
    vec4(at(0), at(1), at(2), if p.len() == 4 { p[3] } else { 1.0 })
}

/// Homogeneous points projected by `m` (projection × modelview) to pixels: x and y scaled by
/// half the viewport's size, z dropped, the w divided out (or, without `m`, in object space).
/// `None` if the points' w change sign or vanish (the piece crosses infinity).
pub fn project(points: &[Vec<f64>], m: Option<&Mat4>, viewport: [i32; 4]) -> Option<Vec<Vec<f64>>> {
    let mut sign = 0.0f64;
    points
        .iter()
        .map(|p| {
            let h = homogeneous(p);
            let q = match m {
                Some(m) => {
                    let c = *m * h;
                    vec4(
                        c.x * 0.5 * f64::from(viewport[2]),
                        c.y * 0.5 * f64::from(viewport[3]),
                        0.0,
                        c.w,
                    )
                }
                None => h,
            };
            if q.w == 0.0 || !q.w.is_finite() || (sign != 0.0 && q.w.signum() != sign) {
                return None;
            }
            sign = q.w.signum();
            Some(vec![q.x / q.w, q.y / q.w, q.z / q.w])
        })
        .collect()
}
