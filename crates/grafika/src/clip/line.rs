//! Line clipping against a rectangle (slides 154–169) and against a convex polygon.
//!
//! Every clipper returns the visible part of the segment p₀p₁ in the input's direction, or
//! `None`, and a trace of its steps. They agree (up to rounding) with each other and with a
//! brute-force sampling of the segment, which the tests check.

use super::Window;
use crate::error::{Error, Result};
use crate::math::{vec2, Vec2};

/// A clipped segment: the visible part, or `None` when nothing is visible.
pub type Segment = Option<(Vec2, Vec2)>;

/// Which line clipper.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Algorithm {
    /// Solving the line–edge equations.
    Equations,
    /// Cohen–Sutherland region codes.
    CohenSutherland,
    /// Liang–Barsky (the parametric clipper for the rectangle).
    LiangBarsky,
    /// Cyrus–Beck (the parametric clipper for any convex window; here the rectangle's four edges).
    CyrusBeck,
}

impl Algorithm {
    /// All four.
    pub const ALL: [Algorithm; 4] = [
        Algorithm::Equations,
        Algorithm::CohenSutherland,
        Algorithm::LiangBarsky,
        Algorithm::CyrusBeck,
    ];
}

/// Clips with the chosen algorithm; returns the segment and the trace.
pub fn clip(algorithm: Algorithm, p0: Vec2, p1: Vec2, w: &Window) -> (Segment, Vec<String>) {
    match algorithm {
        Algorithm::Equations => equations(p0, p1, w),
        Algorithm::CohenSutherland => cohen_sutherland(p0, p1, w),
        Algorithm::LiangBarsky => liang_barsky(p0, p1, w),
        Algorithm::CyrusBeck => {
            let window = ConvexWindow::from_rect(w);
            cyrus_beck(p0, p1, &window)
        }
    }
}

fn fmt(p: Vec2) -> String {
    format!("({}, {})", p.x, p.y)
}

/// The slow reference (slides 155–157): accept if both ends are inside; otherwise intersect
/// the segment with each of the four edges by solving for both parameters (t on the edge,
/// s on the segment, both in [0, 1]), and keep the segment between the extreme parameters of
/// the intersections and the inside endpoints.
pub fn equations(p0: Vec2, p1: Vec2, w: &Window) -> (Segment, Vec<String>) {
    let mut trace = Vec::new();
    if !(p0.is_finite() && p1.is_finite()) {
        trace.push("non-finite endpoint: reject".into());
        return (None, trace);
    }
    let (in0, in1) = (super::point(p0, w), super::point(p1, w));
    trace.push(format!(
        "p0 {} is {}, p1 {} is {}",
        fmt(p0),
        side(in0),
        fmt(p1),
        side(in1)
    ));
    if in0 && in1 {
        trace.push("both inside: accept".into());
        return (Some((p0, p1)), trace);
    }
    let corners = [
        vec2(w.x_min, w.y_min),
        vec2(w.x_max, w.y_min),
        vec2(w.x_max, w.y_max),
        vec2(w.x_min, w.y_max),
    ];
    let names = ["bottom", "right", "top", "left"];
    let d = p1 - p0;
    let mut ts: Vec<f64> = Vec::new();
    if in0 {
        ts.push(0.0);
    }
    if in1 {
        ts.push(1.0);
    }
    for k in 0..4 {
        let (a, b) = (corners[k], corners[(k + 1) % 4]);
        let e = b - a;
        // p0 + s·d = a + t·e  ⇔  s·d − t·e = a − p0; by Cramer's rule.
        let det = d.x * -e.y - d.y * -e.x;
        if det == 0.0 {
            trace.push(format!("{}: parallel, no single intersection", names[k]));
            continue;
        }
        let r = a - p0;
        let s = (r.x * -e.y - r.y * -e.x) / det;
        let t = (d.x * r.y - d.y * r.x) / det;
        let hit = (0.0..=1.0).contains(&s) && (0.0..=1.0).contains(&t);
        trace.push(format!(
            "{}: t_edge = {t:.6}, t_line = {s:.6}{}",
            names[k],
            if hit { " — on both" } else { "" }
        ));
        if hit {
            ts.push(s);
        }
    }
    if ts.is_empty() {
        trace.push("no intersection: reject".into());
        return (None, trace);
    }
    let (lo, hi) = ts
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &t| {
            (a.min(t), b.max(t))
        });
    let (a, b) = (p0 + d * lo, p0 + d * hi);
    // A segment that only grazes a corner has one intersection: a single point.
    trace.push(format!("visible from t = {lo:.6} to t = {hi:.6}"));
    (Some((a, b)), trace)
}

fn side(inside: bool) -> &'static str {
    if inside {
        "inside"
    } else {
        "outside"
    }
}

/// Region code bits (slide 158), in the slide's order top, bottom, right, left.
pub const TOP: u8 = 0b1000;
/// y < y_min.
pub const BOTTOM: u8 = 0b0100;
/// x > x_max.
pub const RIGHT: u8 = 0b0010;
/// x < x_min.
pub const LEFT: u8 = 0b0001;

/// The 4-bit region code of a point (slide 158): TBRL.
pub fn region_code(p: Vec2, w: &Window) -> u8 {
    let mut c = 0;
    if p.y > w.y_max {
        c |= TOP;
    } else if p.y < w.y_min {
        c |= BOTTOM;
    }
    if p.x > w.x_max {
        c |= RIGHT;
    } else if p.x < w.x_min {
        c |= LEFT;
    }
    c
}

/// Cohen–Sutherland (slides 158–163): trivially accept when both codes are 0000, trivially
/// reject when code₀ AND code₁ ≠ 0; otherwise take an outside endpoint (p₀ if it is outside),
/// cut it back to the first window edge its code names, in the order top, bottom, right, left,
/// and repeat.
pub fn cohen_sutherland(p0: Vec2, p1: Vec2, w: &Window) -> (Segment, Vec<String>) {
    let mut trace = Vec::new();
    let (mut a, mut b) = (p0, p1);
    if !(a.is_finite() && b.is_finite()) {
        trace.push("non-finite endpoint: reject".into());
        return (None, trace);
    }
    // Each cut clears a bit of one endpoint's code; eight cuts are more than enough.
    for _ in 0..8 {
        let (ca, cb) = (region_code(a, w), region_code(b, w));
        trace.push(format!(
            "p0 {} code {ca:04b}, p1 {} code {cb:04b}",
            fmt(a),
            fmt(b)
        ));
        if ca | cb == 0 {
            trace.push("both 0000: accept".into());
            return (Some((a, b)), trace);
        }
        if ca & cb != 0 {
            trace.push(format!("{ca:04b} AND {cb:04b} = {:04b}: reject", ca & cb));
            return (None, trace);
        }
        let (out_is_a, code) = if ca != 0 { (true, ca) } else { (false, cb) };
        let d = b - a;
        let (p, edge) = if code & TOP != 0 {
            (vec2(a.x + d.x * (w.y_max - a.y) / d.y, w.y_max), "top")
        } else if code & BOTTOM != 0 {
            (vec2(a.x + d.x * (w.y_min - a.y) / d.y, w.y_min), "bottom")
        } else if code & RIGHT != 0 {
            (vec2(w.x_max, a.y + d.y * (w.x_max - a.x) / d.x), "right")
        } else {
            (vec2(w.x_min, a.y + d.y * (w.x_min - a.x) / d.x), "left")
        };
        trace.push(format!(
            "cut {} at the {edge} edge: {}",
            if out_is_a { "p0" } else { "p1" },
            fmt(p)
        ));
        if out_is_a {
            a = p;
        } else {
            b = p;
        }
    }
    // Rounding kept a point hair-width outside: what is left is at most a hair.
    let (ca, cb) = (region_code(a, w), region_code(b, w));
    if ca | cb == 0 {
        (Some((a, b)), trace)
    } else {
        trace.push("no progress: reject".into());
        (None, trace)
    }
}

/// Liang–Barsky (slides 164–169 for the rectangle): with D = p₁ − p₀, each edge i gives
/// t = N_i·(p₀ − P_Ei)/(−N_i·D); N_i·D < 0 potentially entering (t_E = max), > 0 potentially
/// leaving (t_L = min), = 0 parallel (rejected if outside). Visible when t_E ≤ t_L.
pub fn liang_barsky(p0: Vec2, p1: Vec2, w: &Window) -> (Segment, Vec<String>) {
    let d = p1 - p0;
    // (name, N·D, N·(p0 − P_E)) for left, right, bottom, top (slide 168's table).
    let edges = [
        ("left", -d.x, -(p0.x - w.x_min)),
        ("right", d.x, p0.x - w.x_max),
        ("bottom", -d.y, -(p0.y - w.y_min)),
        ("top", d.y, p0.y - w.y_max),
    ];
    parametric(
        p0,
        d,
        edges.iter().map(|&(n, nd, np)| (n.to_string(), nd, np)),
    )
}

/// The parametric clip given, per edge, N·D and N·(p₀ − P_E) (outward normals N).
fn parametric(
    p0: Vec2,
    d: Vec2,
    edges: impl Iterator<Item = (String, f64, f64)>,
) -> (Segment, Vec<String>) {
    let mut trace = Vec::new();
    let (mut t_e, mut t_l) = (0.0f64, 1.0f64);
    if !(p0.is_finite() && d.is_finite()) {
        trace.push("non-finite endpoint: reject".into());
        return (None, trace);
    }
    for (name, nd, np) in edges {
        if nd == 0.0 {
            if np > 0.0 {
                trace.push(format!("{name}: parallel and outside: reject"));
                return (None, trace);
            }
            trace.push(format!("{name}: parallel, inside"));
            continue;
        }
        let t = np / -nd;
        if nd < 0.0 {
            t_e = t_e.max(t);
            trace.push(format!(
                "{name}: N·D = {nd} < 0, PE at t = {t:.6}; t_E = {t_e:.6}"
            ));
        } else {
            t_l = t_l.min(t);
            trace.push(format!(
                "{name}: N·D = {nd} > 0, PL at t = {t:.6}; t_L = {t_l:.6}"
            ));
        }
    }
    if t_e > t_l {
        trace.push(format!("t_E = {t_e:.6} > t_L = {t_l:.6}: reject"));
        return (None, trace);
    }
    trace.push(format!("visible from t_E = {t_e:.6} to t_L = {t_l:.6}"));
    (Some((p0 + d * t_e, p0 + d * t_l)), trace)
}

/// A convex clipping window: its vertices counter-clockwise.
#[derive(Clone, Debug, PartialEq)]
pub struct ConvexWindow {
    vertices: Vec<Vec2>,
}

impl ConvexWindow {
    /// A convex window from its vertices in either order. Errors for fewer than three distinct
    /// vertices, a non-convex or degenerate polygon, or non-finite coordinates.
    pub fn new(vertices: &[Vec2]) -> Result<ConvexWindow> {
        let bad = |detail: &str| Error::Invalid {
            what: "convex window",
            detail: detail.to_string(),
        };
        if vertices.len() < 3 || !vertices.iter().all(|v| v.is_finite()) {
            return Err(bad("needs at least three finite vertices"));
        }
        let n = vertices.len();
        let area: f64 = (0..n)
            .map(|i| vertices[i].cross(vertices[(i + 1) % n]))
            .sum();
        if area == 0.0 {
            return Err(bad("has no area"));
        }
        let mut v = vertices.to_vec();
        if area < 0.0 {
            v.reverse();
        }
        for i in 0..n {
            let (a, b, c) = (v[i], v[(i + 1) % n], v[(i + 2) % n]);
            if (b - a).cross(c - b) < 0.0 {
                return Err(bad("is not convex"));
            }
        }
        Ok(ConvexWindow { vertices: v })
    }

    /// The rectangle as a convex window.
    pub fn from_rect(w: &Window) -> ConvexWindow {
        ConvexWindow {
            vertices: vec![
                vec2(w.x_min, w.y_min),
                vec2(w.x_max, w.y_min),
                vec2(w.x_max, w.y_max),
                vec2(w.x_min, w.y_max),
            ],
        }
    }

    /// The vertices, counter-clockwise.
    pub fn vertices(&self) -> &[Vec2] {
        &self.vertices
    }

    /// Each edge as (a point on it P_E, its outward normal N).
    pub fn edges(&self) -> impl Iterator<Item = (Vec2, Vec2)> + '_ {
        let n = self.vertices.len();
        (0..n).map(move |i| {
            let (a, b) = (self.vertices[i], self.vertices[(i + 1) % n]);
            let e = b - a;
            (a, vec2(e.y, -e.x))
        })
    }
}

/// Cyrus–Beck (slides 164–169) against any convex window: the parametric clip with each edge's
/// outward normal N_i and a point P_Ei on it.
pub fn cyrus_beck(p0: Vec2, p1: Vec2, window: &ConvexWindow) -> (Segment, Vec<String>) {
    let d = p1 - p0;
    let edges: Vec<(String, f64, f64)> = window
        .edges()
        .enumerate()
        .map(|(i, (pe, n))| (format!("edge {i}"), n.dot(d), n.dot(p0 - pe)))
        .collect();
    parametric(p0, d, edges.into_iter())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn w() -> Window {
        Window::new(0.0, 0.0, 10.0, 8.0).unwrap()
    }

    #[test]
    fn region_codes_of_slide_158() {
        let w = w();
        assert_eq!(region_code(vec2(-1.0, 9.0), &w), 0b1001);
        assert_eq!(region_code(vec2(5.0, 9.0), &w), 0b1000);
        assert_eq!(region_code(vec2(11.0, 9.0), &w), 0b1010);
        assert_eq!(region_code(vec2(-1.0, 4.0), &w), 0b0001);
        assert_eq!(region_code(vec2(5.0, 4.0), &w), 0b0000);
        assert_eq!(region_code(vec2(11.0, 4.0), &w), 0b0010);
        assert_eq!(region_code(vec2(-1.0, -1.0), &w), 0b0101);
        assert_eq!(region_code(vec2(5.0, -1.0), &w), 0b0100);
        assert_eq!(region_code(vec2(11.0, -1.0), &w), 0b0110);
    }

    #[test]
    fn the_clippers_agree_on_examples() {
        let cases = [
            (
                vec2(-5.0, 4.0),
                vec2(15.0, 4.0),
                Some((vec2(0.0, 4.0), vec2(10.0, 4.0))),
            ),
            (
                vec2(15.0, 4.0),
                vec2(-5.0, 4.0),
                Some((vec2(10.0, 4.0), vec2(0.0, 4.0))),
            ),
            (vec2(-5.0, -5.0), vec2(-1.0, 20.0), None),
            (
                vec2(2.0, 2.0),
                vec2(3.0, 3.0),
                Some((vec2(2.0, 2.0), vec2(3.0, 3.0))),
            ),
            (
                vec2(-2.0, 6.0),
                vec2(4.0, 12.0),
                Some((vec2(0.0, 8.0), vec2(0.0, 8.0))),
            ),
            (
                vec2(0.0, -3.0),
                vec2(0.0, 20.0),
                Some((vec2(0.0, 0.0), vec2(0.0, 8.0))),
            ),
        ];
        for (p0, p1, want) in cases {
            for alg in Algorithm::ALL {
                let (got, trace) = clip(alg, p0, p1, &w());
                assert!(!trace.is_empty());
                match (got, want) {
                    (None, None) => {}
                    (Some((a, b)), Some((c, d))) => assert!(
                        (a - c).length() < 1e-9 && (b - d).length() < 1e-9,
                        "{alg:?} {p0:?} {p1:?}: {a:?} {b:?}"
                    ),
                    _ => panic!("{alg:?} {p0:?}→{p1:?}: {got:?} vs {want:?}"),
                }
            }
        }
    }

    #[test]
    fn convex_windows() {
        assert!(ConvexWindow::new(&[vec2(0.0, 0.0), vec2(1.0, 0.0)]).is_err());
        assert!(ConvexWindow::new(&[
            vec2(0.0, 0.0),
            vec2(4.0, 0.0),
            vec2(1.0, 1.0),
            vec2(0.0, 4.0)
        ])
        .is_err());
        let tri = ConvexWindow::new(&[vec2(0.0, 0.0), vec2(0.0, 10.0), vec2(10.0, 0.0)]).unwrap();
        let (seg, _) = cyrus_beck(vec2(-5.0, 2.0), vec2(20.0, 2.0), &tri);
        let (a, b) = seg.unwrap();
        assert!((a - vec2(0.0, 2.0)).length() < 1e-12 && (b - vec2(8.0, 2.0)).length() < 1e-12);
    }
}
