//! Roberts' algorithm for convex polyhedra (slide 281).
//!
//! 1. The back faces are found ([`super::Face::front`]).
//! 2. An edge between two back faces is hidden by its own solid: it is not compared further.
//! 3. Every other edge is compared with every other solid; extent tests first (the solid's
//!    screen box misses the edge's, or the whole solid lies behind the edge's nearest point),
//!    and otherwise the part of the edge the solid hides is computed exactly. A uniform grid
//!    over the picture ([`super::grid`]) hands each edge only the solids near it, so the
//!    solids far away in the picture are not even extent-tested.
//!
//! A convex solid is the intersection of the half-spaces behind its faces' planes, so the
//! points between the eye and the edge that lie inside it form a convex set: the triangle
//! spanned by the eye and the edge (for an orthographic camera, the band swept by the edge
//! towards the eye plane), cut by each face's plane in turn. Its shadow on the edge — one
//! interval, the edge's points whose line of sight passes through the solid — is what the solid
//! hides: so each solid leaves none, one or two visible pieces of an edge. A line of sight that
//! only grazes a face (within 10⁻⁹ of the scene's size) does not hide.

use super::{grid, Edge, Model, Piece, Solid};
use crate::error::{Error, Result};
use crate::math::{vec2, vec3, Vec2, Vec3};
use crate::visible::screen::clip_to_half_space;
use crate::visible::Stats;

/// The visible and hidden pieces of every edge of `m`, whose solids must be closed and
/// convex.
pub fn pieces(m: &Model, stats: &mut Stats) -> Result<Vec<Piece>> {
    let tol = 1e-9 * m.scale;
    for s in &m.solids {
        let refuse = |why: &str| {
            Error::Invalid {
            what: "Roberts' algorithm",
            detail: format!(
                "{} {why}: Roberts' algorithm needs closed convex polyhedra (--algorithm appel draws any)",
                s.place
            ),
        }
        };
        if !s.closed {
            return Err(refuse("is not closed"));
        }
        for f in &m.faces[s.faces.clone()] {
            if s.vertices
                .iter()
                .any(|&v| f.normal.dot(m.world[v as usize]) + f.d > tol)
            {
                return Err(refuse("is not convex"));
            }
        }
        if m.view.perspective
            && m.faces[s.faces.clone()]
                .iter()
                .all(|f| f.normal.dot(m.view.eye) + f.d < 0.0)
        {
            return Err(refuse("has the eye inside it"));
        }
    }
    let mut out = Vec::new();
    let boxes: Vec<grid::Bounds> = m
        .solids
        .iter()
        .map(|s| [s.min.x, s.min.y, s.max.x, s.max.y])
        .collect();
    let mut near = grid::Grid::new(&boxes);
    let mut candidates = Vec::new();
    for (k, e) in m.edges.iter().enumerate() {
        stats.add("edges", 1);
        if m.is_back(e) {
            stats.add("back edges", 1);
            m.pieces_of(k as u32, vec![(0.0, 1.0)], &mut out);
            continue;
        }
        let (qa, qb) = (m.screen[e.a as usize], m.screen[e.b as usize]);
        let mut hidden = Vec::new();
        // The solids whose screen boxes share a cell of the grid with the edge's.
        candidates.clear();
        near.near(&m.edge_bounds(k), |j| candidates.push(j));
        candidates.sort_unstable();
        for &j in &candidates {
            let s = &m.solids[j];
            if j == e.solid as usize {
                continue;
            }
            stats.add("comparisons", 1);
            let disjoint = s.max.x < qa.x.min(qb.x)
                || s.min.x > qa.x.max(qb.x)
                || s.max.y < qa.y.min(qb.y)
                || s.min.y > qa.y.max(qb.y)
                || s.min.z >= qa.z.max(qb.z);
            if disjoint {
                stats.add("extent rejections", 1);
                continue;
            }
            if let Some(r) = hidden_by(m, e, s, tol) {
                stats.add("hidden intervals", 1);
                hidden.push(r);
            }
        }
        m.pieces_of(k as u32, hidden, &mut out);
    }
    Ok(out)
}

/// The interval of 3D parameters of `e` that the convex solid `s` hides, if any.
fn hidden_by(m: &Model, e: &Edge, s: &Solid, eps: f64) -> Option<(f64, f64)> {
    let (a, b) = (m.world[e.a as usize], m.world[e.b as usize]);
    let v = &m.view;
    // The points X(α, β) between the eye and the edge, as a polygon of (α, β), and the edge's
    // parameter of the line of sight through each.
    let (origin, da, db, mut poly): (Vec3, Vec3, Vec3, Vec<Vec2>) = if v.perspective {
        // X = E + α(A − E) + β(B − E), α, β ≥ 0, α + β ≤ 1: the triangle eye–A–B.
        (
            v.eye,
            a - v.eye,
            b - v.eye,
            vec![vec2(0.0, 0.0), vec2(1.0, 0.0), vec2(0.0, 1.0)],
        )
    } else {
        // X = A + α(B − A) − β·forward, 0 ≤ β ≤ the depth of the edge's point.
        let (za, zb) = (m.depth[e.a as usize], m.depth[e.b as usize]);
        (
            a,
            b - a,
            -v.f,
            vec![vec2(0.0, 0.0), vec2(1.0, 0.0), vec2(1.0, zb), vec2(0.0, za)],
        )
    };
    for f in &m.faces[s.faces.clone()] {
        // h = n·X + d is linear in (α, β); keep h ≤ −eps (strictly inside).
        let h0 = f.normal.dot(origin) + f.d + eps;
        let (ha, hb) = (f.normal.dot(da), f.normal.dot(db));
        // The polygon of (α, β) as points (α, β, 0), cut to the half-plane −h ≥ 0.
        let flat: Vec<Vec3> = poly.iter().map(|p| vec3(p.x, p.y, 0.0)).collect();
        poly = clip_to_half_space(&flat, vec3(-ha, -hb, 0.0), -h0)
            .into_iter()
            .map(|p| vec2(p.x, p.y))
            .collect();
        if poly.len() < 3 {
            return None;
        }
    }
    let s_of = |p: Vec2| {
        if v.perspective {
            p.y / (p.x + p.y)
        } else {
            p.x
        }
    };
    let (lo, hi) = poly
        .iter()
        .map(|&p| s_of(p))
        .filter(|s| s.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), s| {
            (l.min(s), h.max(s))
        });
    (hi > lo).then_some((lo.max(0.0), hi.min(1.0)))
}
