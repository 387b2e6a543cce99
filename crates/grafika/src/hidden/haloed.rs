//! Haloed lines (slides 286–287): every line is drawn, but each masks a band — its halo —
//! around itself, so that a line passing behind it is interrupted near the crossing and the
//! nearer line stands out (picture (b) of slide 286, between (a) all lines and (c) the visible
//! lines only).
//!
//! As slide 287 has it: for each line, the lines in front of it are found (those whose
//! projection crosses its own, nearer at the crossing); around each such crossing the part of
//! the line within the halo's width of the nearer line is cut out; once every crossing is
//! done, what is left is drawn. Lines meeting at a vertex do not cut each other.

use super::{crossing, grid, meet, Model, Piece};
use crate::error::{Error, Result};
use crate::math::{vec2, Vec2, Vec3};
use crate::visible::Stats;

fn xy(p: Vec3) -> Vec2 {
    vec2(p.x, p.y)
}

/// The parameters t where a + t·r is within `h` of the segment c0–c1: an interval, or `None`.
fn capsule(a: Vec2, r: Vec2, c0: Vec2, c1: Vec2, h: f64) -> Option<(f64, f64)> {
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    let mut take = |i: Option<(f64, f64)>| {
        if let Some((x, y)) = i.filter(|(x, y)| x <= y) {
            lo = lo.min(x);
            hi = hi.max(y);
        }
    };
    let rr = r.dot(r);
    if rr == 0.0 {
        return None;
    }
    // The two discs: |a + t·r − p|² ≤ h².
    for p in [c0, c1] {
        let d = a - p;
        let (b, c) = (d.dot(r), d.dot(d) - h * h);
        let disc = b * b - rr * c;
        if disc >= 0.0 {
            let s = disc.sqrt();
            take(Some(((-b - s) / rr, (-b + s) / rr)));
        }
    }
    // The band: across the segment's line within h, along it within its length.
    let d = c1 - c0;
    let l = d.length();
    if l > 0.0 {
        let (u, n) = (d * (1.0 / l), vec2(-d.y / l, d.x / l));
        let within = |f0: f64, f1: f64, lo: f64, hi: f64| -> Option<(f64, f64)> {
            // lo ≤ f0 + t·f1 ≤ hi
            if f1 == 0.0 {
                return (lo <= f0 && f0 <= hi).then_some((f64::NEG_INFINITY, f64::INFINITY));
            }
            let (x, y) = ((lo - f0) / f1, (hi - f0) / f1);
            Some((x.min(y), x.max(y)))
        };
        let across = within(n.dot(a - c0), n.dot(r), -h, h);
        let along = within(u.dot(a - c0), u.dot(r), 0.0, l);
        if let (Some(p), Some(q)) = (across, along) {
            take(Some((p.0.max(q.0), p.1.min(q.1))));
        }
    }
    (lo <= hi).then_some((lo, hi))
}

/// Every edge of `m`, interrupted within `halo` pixels of the nearer edges that cross it. The
/// gaps are the pieces marked not visible.
pub fn pieces(m: &Model, halo: f64, stats: &mut Stats) -> Result<Vec<Piece>> {
    if !(halo.is_finite() && (0.0..=1e4).contains(&halo)) {
        return Err(Error::Invalid {
            what: "halo",
            detail: format!("{halo}: a width in pixels from 0 to 10000"),
        });
    }
    let mut out = Vec::new();
    let (mut crossings, mut gaps) = (0u64, 0u64);
    let ends: Vec<(Vec3, Vec3)> = m
        .edges
        .iter()
        .map(|e| (m.screen[e.a as usize], m.screen[e.b as usize]))
        .collect();
    let boxes: Vec<grid::Bounds> = (0..m.edges.len()).map(|k| m.edge_bounds(k)).collect();
    let mut near = grid::Grid::new(&boxes);
    let mut candidates = Vec::new();
    for (k, e) in m.edges.iter().enumerate() {
        let (qa, qb) = ends[k];
        let (a, b) = (xy(qa), xy(qb));
        let r = b - a;
        let mut cut = Vec::new();
        // Only the edges near it in the picture can cross it.
        candidates.clear();
        near.near(&boxes[k], |j| candidates.push(j));
        for &j in &candidates {
            let c = &m.edges[j];
            if j == k || meet(e, c) {
                continue;
            }
            let (q0, q1) = ends[j];
            let (c0, c1) = (xy(q0), xy(q1));
            let Some(x) = crossing((qa, qb), (q0, q1), false) else {
                continue;
            };
            if !x.nearer {
                continue; // this line is the nearer one here
            }
            let t = x.t;
            crossings += 1;
            // The points of this line within `halo` of the nearer one: the line meets the
            // capsule about the nearer segment (a band and two discs, convex) in one interval
            // about t.
            let Some((t0, t1)) = capsule(a, r, c0, c1, halo) else {
                continue;
            };
            let (t0, t1) = (t0.clamp(0.0, 1.0).min(t), t1.clamp(0.0, 1.0).max(t));
            gaps += 1;
            cut.push((m.s_of_t(e, t0), m.s_of_t(e, t1)));
        }
        m.pieces_of(k as u32, cut, &mut out);
    }
    stats.add("edges", m.edges.len() as u64);
    stats.add("crossings behind", crossings);
    stats.add("gaps", gaps);
    Ok(out)
}
