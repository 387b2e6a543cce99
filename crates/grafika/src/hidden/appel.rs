//! Appel's quantitative invisibility (slides 282–284).
//!
//! Each point of an edge gets a whole number, its quantitative invisibility: how many covering
//! faces (front faces of closed solids, any face of an open surface) lie between it and the
//! eye. It changes only where the edge passes behind a contour line — an edge between a front
//! and a back face, or the border of an open surface — going up as the edge goes behind the
//! faces at the contour, down as it comes out. An edge is drawn where the count is 0.
//!
//! As the course's second form of the algorithm has it, the count is computed directly (by
//! counting the faces a line of sight crosses) at one vertex of each connected set of edges,
//! and then carried: along each edge, ±1 at every contour line in front of it that its
//! projection crosses (the faces of the contour edge on the side it enters, less those on the
//! side it leaves); across each vertex, corrected by the faces at that vertex that cover the
//! start of the next edge (which the contour crossings cannot see, since those faces' contour
//! edges meet the edge at the vertex itself).
//!
//! The counting is only right when faces do not pass through each other: an edge could then go
//! behind a face without crossing a contour line. Interpenetrating faces are refused, as the
//! course says (slide 284: "Egymáson átható poligonok nem megengedettek!").

use std::collections::HashMap;

use super::{crossing, grid, meet, Edge, Face, Model, Piece};
use crate::error::{Error, Result};
use crate::math::{vec2, Vec2, Vec3};
use crate::scene::intersect::moller_trumbore;
use crate::visible::Stats;

fn xy(p: Vec3) -> Vec2 {
    vec2(p.x, p.y)
}

/// A contour edge with what it takes to cross it.
struct Contour {
    edge: usize,
    /// Covering faces at the edge on its left and on its right (in the picture).
    left: i64,
    right: i64,
}

/// The visible and hidden pieces of every edge of `m`.
pub fn pieces(m: &Model, stats: &mut Stats) -> Result<Vec<Piece>> {
    check_interpenetration(m)?;
    let n = m.edges.len();
    // Which side of each edge its covering faces are on.
    let mut contours = Vec::new();
    for (k, e) in m.edges.iter().enumerate() {
        let (a, b) = (xy(m.screen[e.a as usize]), xy(m.screen[e.b as usize]));
        let (mut left, mut right) = (0, 0);
        for &f in e.faces.iter().flatten() {
            let face = &m.faces[f as usize];
            if !face.covers {
                continue;
            }
            match side_of_face(m, face, a, b) {
                Some(true) => left += 1,
                Some(false) => right += 1,
                None => {}
            }
        }
        if left != right {
            contours.push(Contour {
                edge: k,
                left,
                right,
            });
        }
    }
    stats.add("edges", n as u64);
    stats.add("contour edges", contours.len() as u64);
    // The contours sorted into a grid over the picture: an edge meets only those near it.
    let boxes: Vec<grid::Bounds> = contours.iter().map(|c| m.edge_bounds(c.edge)).collect();
    let mut near = grid::Grid::new(&boxes);
    let face_boxes: Vec<grid::Bounds> = m
        .faces
        .iter()
        .map(|f| {
            let inf = f64::INFINITY;
            f.vertices.iter().fold([inf, inf, -inf, -inf], |b, &v| {
                let q = m.screen[v as usize];
                [b[0].min(q.x), b[1].min(q.y), b[2].max(q.x), b[3].max(q.y)]
            })
        })
        .collect();
    let mut face_grid = grid::Grid::new(&face_boxes);
    // The faces and the edges at each vertex.
    let mut faces_at: HashMap<u32, Vec<u32>> = HashMap::new();
    for (k, f) in m.faces.iter().enumerate() {
        for &v in &f.vertices {
            faces_at.entry(v).or_default().push(k as u32);
        }
    }
    let mut edges_at: HashMap<u32, Vec<usize>> = HashMap::new();
    for (k, e) in m.edges.iter().enumerate() {
        edges_at.entry(e.a).or_default().push(k);
        edges_at.entry(e.b).or_default().push(k);
    }
    let screen_planes: Vec<Option<(f64, f64)>> =
        m.faces.iter().map(|f| screen_gradient(m, f)).collect();
    let at_vertex = |e: &Edge, v: u32| -> i64 {
        // Covering faces at v, not faces of e, that hide e's points next to v.
        let w = if e.a == v { e.b } else { e.a };
        let (pv, pw) = (m.screen[v as usize], m.screen[w as usize]);
        let d = xy(pw) - xy(pv);
        let dz = pw.z - pv.z;
        let mut c = 0;
        for &f in faces_at.get(&v).into_iter().flatten() {
            if e.faces.contains(&Some(f)) {
                continue;
            }
            let face = &m.faces[f as usize];
            let Some(g) = screen_planes[f as usize] else {
                continue;
            };
            if !face.covers || !in_wedge(m, face, v, d) {
                continue;
            }
            let dz_face = g.0 * d.x + g.1 * d.y;
            if dz_face < dz - 1e-12 * (dz_face.abs() + dz.abs()) {
                c += 1;
            }
        }
        c
    };
    let mut qi: Vec<Option<i64>> = vec![None; m.world.len()];
    let mut walked = vec![false; n];
    let mut out = Vec::new();
    let (mut crossings, mut mismatches, mut direct, mut negative) = (0u64, 0u64, 0u64, 0u64);
    for start in 0..n {
        if walked[start] {
            continue;
        }
        let v0 = m.edges[start].a;
        if qi[v0 as usize].is_none() {
            let p = m.world[v0 as usize];
            qi[v0 as usize] = Some(direct_count(m, p, Some(v0), &mut face_grid));
            direct += 1;
        }
        let mut stack = vec![v0];
        while let Some(v) = stack.pop() {
            for &k in edges_at.get(&v).into_iter().flatten() {
                if walked[k] {
                    continue;
                }
                walked[k] = true;
                let e = &m.edges[k];
                let w = if e.a == v { e.b } else { e.a };
                // The changes along a → b.
                let steps = changes(m, k, &contours, &mut near);
                crossings += steps.len() as u64;
                let total: i64 = steps.iter().map(|s| s.1).sum();
                let at_v = qi[v as usize].expect("set before it is stacked") + at_vertex(e, v);
                let at_a = if v == e.a { at_v } else { at_v - total };
                // The hidden parts along a → b, as screen fractions.
                let mut hidden = Vec::new();
                let mut q = at_a;
                let mut t = 0.0;
                for &(tc, dq) in steps.iter().chain(std::iter::once(&(1.0, 0))) {
                    if q > 0 {
                        hidden.push((m.s_of_t(e, t), m.s_of_t(e, tc)));
                    }
                    if q < 0 {
                        negative += 1;
                    }
                    q += dq;
                    t = tc;
                }
                let at_w_side = if w == e.b { q } else { at_a };
                let qw = at_w_side - at_vertex(e, w);
                match qi[w as usize] {
                    None => {
                        qi[w as usize] = Some(qw);
                        stack.push(w);
                    }
                    Some(x) if x != qw => mismatches += 1,
                    _ => {}
                }
                m.pieces_of(k as u32, hidden, &mut out);
            }
        }
    }
    stats.add("direct counts", direct);
    stats.add("contour crossings", crossings);
    if mismatches > 0 {
        stats.add("vertex mismatches", mismatches);
    }
    if negative > 0 {
        stats.add("negative counts", negative);
    }
    out.sort_by_key(|p| p.edge);
    Ok(out)
}

/// The crossings of edge `k`'s projection with the contour lines in front of it: (screen
/// fraction along a → b, change of the count), in order.
fn changes(m: &Model, k: usize, contours: &[Contour], near: &mut grid::Grid) -> Vec<(f64, i64)> {
    let e = &m.edges[k];
    let (qa, qb) = (m.screen[e.a as usize], m.screen[e.b as usize]);
    let mut out = Vec::new();
    let mut found = Vec::new();
    near.near(&m.edge_bounds(k), |c| found.push(c));
    for c in found.into_iter().map(|c| &contours[c]) {
        let ce = &m.edges[c.edge];
        if c.edge == k || meet(e, ce) {
            continue;
        }
        let (q0, q1) = (m.screen[ce.a as usize], m.screen[ce.b as usize]);
        let Some(x) = crossing((qa, qb), (q0, q1), true) else {
            continue;
        };
        if !x.nearer {
            continue; // the contour is behind the edge
        }
        // Going a → b the edge enters the contour's right side if a is on its left.
        let a_left = (xy(q1) - xy(q0)).cross(xy(qa) - xy(q0)) > 0.0;
        let dq = if a_left {
            c.right - c.left
        } else {
            c.left - c.right
        };
        out.push((x.t, dq));
    }
    out.sort_by(|x, y| x.0.total_cmp(&y.0));
    out
}

/// Which side of the picture's line a → b the face lies on (true: left), from its vertex
/// farthest from the line; `None` when it is seen edge-on.
fn side_of_face(m: &Model, f: &Face, a: Vec2, b: Vec2) -> Option<bool> {
    let r = b - a;
    let c = f
        .vertices
        .iter()
        .map(|&v| r.cross(xy(m.screen[v as usize]) - a))
        .max_by(|x, y| x.abs().total_cmp(&y.abs()))?;
    let tiny = 1e-12 * r.dot(r).max(1e-300);
    (c.abs() > tiny).then_some(c > 0.0)
}

/// The face's depth in the picture as ζ = g.0·x + g.1·y + const, if it is not seen edge-on.
fn screen_gradient(m: &Model, f: &Face) -> Option<(f64, f64)> {
    let pts: Vec<Vec3> = f.vertices.iter().map(|&v| m.screen[v as usize]).collect();
    let n = crate::scene::newell_normal(&pts);
    let scale = pts
        .iter()
        .map(|p| (p.x - pts[0].x).abs() + (p.y - pts[0].y).abs())
        .fold(0.0, f64::max);
    (n.z.abs() > 1e-12 * scale * scale).then(|| (-n.x / n.z, -n.y / n.z))
}

/// Whether direction `d` from vertex `v` of face `f` points into the face's projection.
fn in_wedge(m: &Model, f: &Face, v: u32, d: Vec2) -> bool {
    let k = f
        .vertices
        .iter()
        .position(|&x| x == v)
        .expect("v is a vertex of f");
    let len = f.vertices.len();
    let p = xy(m.screen[v as usize]);
    let next = xy(m.screen[f.vertices[(k + 1) % len] as usize]) - p;
    let prev = xy(m.screen[f.vertices[(k + len - 1) % len] as usize]) - p;
    let pts: Vec<Vec2> = f
        .vertices
        .iter()
        .map(|&x| xy(m.screen[x as usize]))
        .collect();
    let area: f64 = (0..len).map(|i| pts[i].cross(pts[(i + 1) % len])).sum();
    // The inside turns counter-clockwise from `next` to `prev` when the projection is
    // counter-clockwise.
    let (from, to) = if area > 0.0 {
        (next, prev)
    } else {
        (prev, next)
    };
    let angle = |u: Vec2| {
        let a = from.cross(u).atan2(from.dot(u));
        if a < 0.0 {
            a + std::f64::consts::TAU
        } else {
            a
        }
    };
    let (ad, at) = (angle(d), angle(to));
    ad > 1e-12 && ad < at - 1e-12
}

/// How many covering faces a line of sight from `p` to the eye crosses (faces with vertex
/// `skip` left out). The faces are in a grid of their screen boxes: the line of sight projects
/// to one point, so only the faces whose boxes hold that point can be crossed.
fn direct_count(m: &Model, p: Vec3, skip: Option<u32>, faces: &mut grid::Grid) -> i64 {
    let v = &m.view;
    let (dir, t_max) = if v.perspective {
        (v.eye - p, 1.0)
    } else {
        (-v.f, v.to_eye(p).z)
    };
    let q = m.pixel(p);
    let slack = 1e-6 * (1.0 + q.x.abs() + q.y.abs());
    let mut count = 0;
    faces.near(&[q.x - slack, q.y - slack, q.x + slack, q.y + slack], |k| {
        let f = &m.faces[k];
        if !f.covers || skip.is_some_and(|s| f.vertices.contains(&s)) {
            return;
        }
        let w = |i: usize| m.world[f.vertices[i] as usize];
        let hit = (1..f.vertices.len() - 1).any(|i| {
            moller_trumbore(p, dir, w(0), w(i) - w(0), w(i + 1) - w(0), 1e-9, t_max).is_some()
        });
        count += i64::from(hit);
    });
    count
}

/// Refuses faces that pass through each other (slide 284).
fn check_interpenetration(m: &Model) -> Result<()> {
    let eps = 1e-9 * m.scale;
    let tris: Vec<(usize, [u32; 3])> = m
        .faces
        .iter()
        .enumerate()
        .flat_map(|(k, f)| {
            (1..f.vertices.len() - 1)
                .map(move |i| (k, [f.vertices[0], f.vertices[i], f.vertices[i + 1]]))
        })
        .collect();
    let corners = |t: &[u32; 3]| t.map(|v| m.world[v as usize]);
    let mut boxes: Vec<(f64, f64, usize)> = tris
        .iter()
        .enumerate()
        .map(|(i, (_, t))| {
            let c = corners(t);
            let lo = c.iter().map(|p| p.x).fold(f64::INFINITY, f64::min);
            let hi = c.iter().map(|p| p.x).fold(f64::NEG_INFINITY, f64::max);
            (lo, hi, i)
        })
        .collect();
    boxes.sort_by(|a, b| a.0.total_cmp(&b.0));
    let bbox = |c: &[Vec3; 3]| {
        let f = |g: fn(&Vec3) -> f64| {
            (
                c.iter().map(g).fold(f64::INFINITY, f64::min),
                c.iter().map(g).fold(f64::NEG_INFINITY, f64::max),
            )
        };
        [f(|p| p.x), f(|p| p.y), f(|p| p.z)]
    };
    for (i, &(_, hi_x, ti)) in boxes.iter().enumerate() {
        let (fi, t1) = &tris[ti];
        let c1 = corners(t1);
        let b1 = bbox(&c1);
        for &(lo_x, _, tj) in &boxes[i + 1..] {
            if lo_x > hi_x + eps {
                break;
            }
            let (fj, t2) = &tris[tj];
            if fi == fj || t1.iter().any(|v| t2.contains(v)) {
                continue;
            }
            let c2 = corners(t2);
            let b2 = bbox(&c2);
            if (0..3).any(|k| b1[k].1 < b2[k].0 - eps || b2[k].1 < b1[k].0 - eps) {
                continue;
            }
            if penetrate(&c1, &c2, eps) {
                let (s1, s2) = (
                    &m.solids[m.faces[*fi].solid as usize].place,
                    &m.solids[m.faces[*fj].solid as usize].place,
                );
                let which = if s1 == s2 {
                    format!("two faces of {s1} pass through each other")
                } else {
                    format!("{s1} and {s2} pass through each other")
                };
                return Err(Error::Invalid {
                    what: "Appel's algorithm",
                    detail: format!("{which}: interpenetrating faces are not allowed (slide 284)"),
                });
            }
        }
    }
    Ok(())
}

/// Whether two triangles properly cross: each has corners strictly on both sides of the
/// other's plane and their cuts along the common line overlap by more than `eps` (touching
/// and resting on each other do not count).
fn penetrate(t1: &[Vec3; 3], t2: &[Vec3; 3], eps: f64) -> bool {
    let plane = |t: &[Vec3; 3]| {
        let n = (t[1] - t[0]).cross(t[2] - t[0]).normalized()?;
        Some((n, -n.dot(t[0])))
    };
    let (Some((n1, d1)), Some((n2, d2))) = (plane(t1), plane(t2)) else {
        return false;
    };
    let snap = |x: f64| if x.abs() <= eps { 0.0 } else { x };
    let dist = |t: &[Vec3; 3], n: Vec3, d: f64| t.map(|p| snap(n.dot(p) + d));
    let (da, db) = (dist(t1, n2, d2), dist(t2, n1, d1));
    let straddles = |d: &[f64; 3]| d.iter().any(|&x| x > 0.0) && d.iter().any(|&x| x < 0.0);
    if !straddles(&da) || !straddles(&db) {
        return false;
    }
    let dir = n1.cross(n2);
    let interval = |t: &[Vec3; 3], d: &[f64; 3]| {
        let mut lo = f64::INFINITY;
        let mut hi = f64::NEG_INFINITY;
        let mut see = |p: Vec3| {
            let s = p.dot(dir);
            lo = lo.min(s);
            hi = hi.max(s);
        };
        for i in 0..3 {
            let j = (i + 1) % 3;
            if d[i] == 0.0 {
                see(t[i]);
            }
            if (d[i] < 0.0 && d[j] > 0.0) || (d[i] > 0.0 && d[j] < 0.0) {
                see(t[i] + (t[j] - t[i]) * (d[i] / (d[i] - d[j])));
            }
        }
        (lo, hi)
    };
    let (i1, i2) = (interval(t1, &da), interval(t2, &db));
    i1.1.min(i2.1) - i1.0.max(i2.0) > eps * dir.length()
}
