//! Haloed lines (slides 286–287): every line is drawn, but each masks a band — its halo —
//! around itself, so that a line passing behind it is interrupted near the crossing and the
//! nearer line stands out (picture (b) of slide 286, between (a) all lines and (c) the visible
//! lines only).
//!
//! As slide 287 has it: for each line, the lines in front of it are found (those whose
//! projection crosses its own, nearer at the crossing); around each such crossing the part of
//! the line within the halo's width of the nearer line is cut out; once every crossing is
//! done, what is left is drawn. Lines meeting at a vertex do not cut each other.

use super::{crossing, meet, Model, Piece};
use crate::error::{Error, Result};
use crate::math::{vec2, Vec2, Vec3};
use crate::visible::Stats;

fn xy(p: Vec3) -> Vec2 {
    vec2(p.x, p.y)
}

/// The distance from `p` to the segment a–b.
fn distance(p: Vec2, a: Vec2, b: Vec2) -> f64 {
    let d = b - a;
    let l = d.dot(d);
    let t = if l > 0.0 {
        ((p - a).dot(d) / l).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p - (a + d * t)).length()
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
    for (k, e) in m.edges.iter().enumerate() {
        let (qa, qb) = ends[k];
        let (a, b) = (xy(qa), xy(qb));
        let r = b - a;
        let mut cut = Vec::new();
        for (j, c) in m.edges.iter().enumerate() {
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
            // The points of this line within `halo` of the nearer one: an interval about t
            // (the distance to a segment is convex along a line), found by bisection.
            let near = |t: f64| distance(a + r * t, c0, c1) <= halo;
            let edge_of = |mut inside: f64, mut outside: f64| {
                if near(outside) {
                    return outside;
                }
                for _ in 0..60 {
                    let mid = 0.5 * (inside + outside);
                    if near(mid) {
                        inside = mid;
                    } else {
                        outside = mid;
                    }
                }
                inside
            };
            let (t0, t1) = (edge_of(t, 0.0), edge_of(t, 1.0));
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
