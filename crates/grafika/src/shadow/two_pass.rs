//! The two-pass object-space method (Atherton, Weiler and Greenberg; slides 390–393).
//!
//! **First pass, from the light**: each polygon that can face the light is cut into the parts
//! the light sees — the polygon minus the shadow polygons that the polygons nearer the light
//! cast on its plane ([`super::cast`], after the light-sphere pre-filter). What is left are the
//! **lit detail polygons**, kept with the polygon they lie on: merged into the model, as
//! surface detail that does not change its shape.
//!
//! **Second pass, from the eye**: the visible-surface picture as before; a pixel is lit by the
//! light when a lit detail polygon of the polygon seen there covers it.
//!
//! Taking a convex polygon Q away from a convex polygon P leaves convex pieces: for each edge
//! of Q in turn, the part of what is left of P outside that edge is a piece, and what is inside
//! goes on to the next edge; what is inside every edge is in shadow. Pieces of no area are
//! dropped; a polygon cut into more than [`MAX_PIECES`] pieces is refused with an error (the
//! number can grow with the product of the shadow polygons' edges).

use super::cast;
use crate::error::{Error, Result};
use crate::math::Vec3;
use crate::scene::{newell_normal, Scene, Surface};
use crate::visible::screen::clip_to_half_space;
use crate::visible::{for_each_span_within, Stats, Visibility};

/// The most lit detail polygons one polygon may be cut into.
pub const MAX_PIECES: usize = 100_000;

/// `pieces` (convex, on the plane of unit normal `n`) minus the convex polygon `hole` on the
/// same plane; pieces under `min_area` dropped.
pub fn subtract(pieces: Vec<Vec<Vec3>>, hole: &[Vec3], n: Vec3, min_area: f64) -> Vec<Vec<Vec3>> {
    let mut hole = hole.to_vec();
    if newell_normal(&hole).dot(n) < 0.0 {
        hole.reverse();
    }
    let (lo, hi) = bounds(&hole);
    let size = (0..3).map(|k| hi[k] - lo[k]).fold(0.0, f64::max);
    // Each edge's inward half-space, inward·p ≥ offset (edges of no length left out).
    let edges = inward_edges(&hole, n, 1.0);
    let area = |p: &[Vec3]| 0.5 * newell_normal(p).length();
    let mut out = Vec::with_capacity(pieces.len());
    for piece in pieces {
        // Apart by their boxes, by one of the hole's edges, or by one of the piece's own:
        // untouched.
        let (plo, phi) = bounds(&piece);
        let slack = 1e-9 * size;
        let boxes_apart = (0..3).any(|k| plo[k] > hi[k] + slack || phi[k] < lo[k] - slack);
        if boxes_apart
            || edges
                .iter()
                .any(|&(e, o)| piece.iter().all(|&p| e.dot(p) <= o))
            || inward_edges(&piece, n, newell_normal(&piece).dot(n).signum())
                .iter()
                .any(|&(e, o)| hole.iter().all(|&p| e.dot(p) <= o))
        {
            out.push(piece);
            continue;
        }
        let mut rest = piece;
        for &(e, o) in &edges {
            let outside = clip_to_half_space(&rest, -e, o);
            if outside.len() >= 3 && area(&outside) > min_area {
                out.push(outside);
            }
            rest = clip_to_half_space(&rest, e, -o);
            if rest.len() < 3 {
                break;
            }
        }
    }
    out
}

/// The convex polygon `a` (unit normal `n`) minus every one of `holes`: its lit detail
/// polygons. Many holes are first sorted into a grid of cells over their bounds on the plane,
/// so that each cell of `a` is cut only by the holes over it (and the part of `a` outside the
/// grid by none). `None` beyond [`MAX_PIECES`] pieces.
pub fn lit_pieces(
    a: &[Vec3],
    n: Vec3,
    holes: &[Vec<Vec3>],
    min_area: f64,
) -> Option<Vec<Vec<Vec3>>> {
    let sequential = |piece: Vec<Vec3>, holes: &mut dyn Iterator<Item = &Vec<Vec3>>| {
        let mut pieces = vec![piece];
        for h in holes {
            pieces = subtract(pieces, h, n, min_area);
            if pieces.len() > MAX_PIECES {
                return None;
            }
            if pieces.is_empty() {
                break;
            }
        }
        Some(pieces)
    };
    // Axes on the plane, and each hole's box in them.
    let u = n.cross(if n.x.abs() < 0.9 {
        Vec3 {
            x: 1.0,
            y: 0.0,
            z: 0.0,
        }
    } else {
        Vec3 {
            x: 0.0,
            y: 1.0,
            z: 0.0,
        }
    });
    let u = u.normalized()?;
    let v = n.cross(u);
    let boxes: Vec<[f64; 4]> = holes
        .iter()
        .map(|h| {
            h.iter().fold(
                [
                    f64::INFINITY,
                    f64::NEG_INFINITY,
                    f64::INFINITY,
                    f64::NEG_INFINITY,
                ],
                |b, &p| {
                    let (x, y) = (p.dot(u), p.dot(v));
                    [b[0].min(x), b[1].max(x), b[2].min(y), b[3].max(y)]
                },
            )
        })
        .collect();
    let all = boxes.iter().fold(
        [
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ],
        |b, h| {
            [
                b[0].min(h[0]),
                b[1].max(h[1]),
                b[2].min(h[2]),
                b[3].max(h[3]),
            ]
        },
    );
    let (du, dv) = (all[1] - all[0], all[3] - all[2]);
    if holes.len() <= 16 || !(du > 0.0 && dv > 0.0 && du.is_finite() && dv.is_finite()) {
        return sequential(a.to_vec(), &mut holes.iter());
    }
    let g = ((holes.len() as f64 / 8.0).sqrt().ceil() as usize).clamp(2, 64);
    let (cu, cv) = (du / g as f64, dv / g as f64);
    let mut cells: Vec<Vec<usize>> = vec![Vec::new(); g * g];
    for (k, b) in boxes.iter().enumerate() {
        let cell = |x: f64, lo: f64, c: f64| (((x - lo) / c).floor().max(0.0) as usize).min(g - 1);
        for i in cell(b[0], all[0], cu)..=cell(b[1], all[0], cu) {
            for j in cell(b[2], all[2], cv)..=cell(b[3], all[2], cv) {
                cells[j * g + i].push(k);
            }
        }
    }
    // x ≥ at along `axis` keeps clip(axis, −at); x ≤ at keeps clip(−axis, at).
    let at_least = |p: &[Vec3], axis: Vec3, at: f64| clip_to_half_space(p, axis, -at);
    let at_most = |p: &[Vec3], axis: Vec3, at: f64| clip_to_half_space(p, -axis, at);
    let mut out = Vec::new();
    let keep = |p: Vec<Vec3>, out: &mut Vec<Vec<Vec3>>| {
        if p.len() >= 3 && 0.5 * newell_normal(&p).length() > min_area {
            out.push(p);
        }
    };
    // Outside the grid: left, right, and below and above between them.
    keep(at_most(a, u, all[0]), &mut out);
    keep(at_least(a, u, all[1]), &mut out);
    let middle = at_most(&at_least(a, u, all[0]), u, all[1]);
    keep(at_most(&middle, v, all[2]), &mut out);
    keep(at_least(&middle, v, all[3]), &mut out);
    for j in 0..g {
        let row = at_most(
            &at_least(&middle, v, all[2] + cv * j as f64),
            v,
            if j + 1 == g {
                all[3]
            } else {
                all[2] + cv * (j + 1) as f64
            },
        );
        if row.len() < 3 {
            continue;
        }
        for i in 0..g {
            let cell = at_most(
                &at_least(&row, u, all[0] + cu * i as f64),
                u,
                if i + 1 == g {
                    all[1]
                } else {
                    all[0] + cu * (i + 1) as f64
                },
            );
            if cell.len() < 3 {
                continue;
            }
            let pieces = sequential(cell, &mut cells[j * g + i].iter().map(|&k| &holes[k]))?;
            for p in pieces {
                keep(p, &mut out);
            }
            if out.len() > MAX_PIECES {
                return None;
            }
        }
    }
    Some(out)
}

/// The corners of the box about `p`.
fn bounds(p: &[Vec3]) -> ([f64; 3], [f64; 3]) {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for q in p {
        for (k, v) in [q.x, q.y, q.z].into_iter().enumerate() {
            lo[k] = lo[k].min(v);
            hi[k] = hi[k].max(v);
        }
    }
    (lo, hi)
}

/// The inward half-spaces (inward·p ≥ offset) of the edges of the convex polygon `p`, which
/// runs counter-clockwise about `n` when `turn` is 1 and clockwise when it is −1; edges too
/// short to have a direction are left out.
fn inward_edges(p: &[Vec3], n: Vec3, turn: f64) -> Vec<(Vec3, f64)> {
    let m = p.len();
    let size = p
        .iter()
        .map(|q| q.x.abs().max(q.y.abs()).max(q.z.abs()))
        .fold(0.0, f64::max);
    (0..m)
        .filter_map(|i| {
            let (a, b) = (p[i], p[(i + 1) % m]);
            let inward = n.cross(b - a) * turn;
            (inward.length() > 1e-12 * size).then(|| (inward, inward.dot(a)))
        })
        .collect()
}

/// Per pixel (row 0 at the top) and light, whether no lit detail polygon of the polygon seen
/// there covers the pixel.
pub fn shadowed(
    scene: &Scene,
    surfaces: &[Surface],
    visibility: &Visibility,
    stats: &mut Stats,
) -> Result<Vec<bool>> {
    let w = visibility.width as usize;
    let lights = scene.lights.len();
    let mut dark = vec![false; visibility.hits.len() * lights];
    let cast::Setting {
        facets,
        projector,
        scale,
        ..
    } = cast::Setting::new(scene, surfaces, visibility);
    let gap = 1e-6 * scale;
    let min_area = 1e-12 * scale * scale;
    let mut details = 0u64;
    for (l, light) in scene.lights.iter().enumerate() {
        // First pass: the lit detail polygons of every polygon.
        let mut lit: Vec<(usize, Vec<Vec<Vec3>>)> = Vec::new();
        cast::receivers(
            surfaces,
            &facets,
            light.position,
            gap,
            stats,
            |k, shadows| {
                let a = &facets[k];
                let Some(n) = newell_normal(&a.vertices).normalized() else {
                    return Ok(());
                };
                let pieces = lit_pieces(&a.vertices, n, &shadows, min_area).ok_or_else(|| {
                    Error::Invalid {
                        what: "two-pass shadows",
                        detail: format!(
                            "a polygon of surface {} is cut into more than {MAX_PIECES} lit pieces",
                            a.surface
                        ),
                    }
                })?;
                details += pieces.len() as u64;
                lit.push((k, pieces));
                Ok(())
            },
        )?;
        // Second pass: from the eye, every pixel seen is dark unless lit detail covers it.
        for (k, hit) in visibility.hits.iter().enumerate() {
            dark[k * lights + l] = hit.is_some();
        }
        for (k, pieces) in lit {
            let a = &facets[k];
            for piece in pieces {
                let Some(sp) = cast::on_screen(&projector, a, piece) else {
                    continue;
                };
                let hit = sp.hit();
                let all = visibility.everywhere();
                for_each_span_within(&sp, all, cast::OWNER_SLACK, |row, first, last| {
                    for c in first..=last {
                        if visibility.at(c as u32, row as u32) == Some(hit) {
                            dark[(row * w + c) * lights + l] = false;
                        }
                    }
                });
            }
        }
    }
    stats.add("lit detail polygons", details);
    Ok(dark)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::vec3;

    fn square(x0: f64, y0: f64, x1: f64, y1: f64) -> Vec<Vec3> {
        vec![
            vec3(x0, y0, 0.0),
            vec3(x1, y0, 0.0),
            vec3(x1, y1, 0.0),
            vec3(x0, y1, 0.0),
        ]
    }

    fn total(pieces: &[Vec<Vec3>]) -> f64 {
        pieces.iter().map(|p| 0.5 * newell_normal(p).length()).sum()
    }

    #[test]
    fn a_hole_takes_its_area_away_and_the_pieces_stay_outside_it() {
        let z = vec3(0.0, 0.0, 1.0);
        let p = vec![square(0.0, 0.0, 4.0, 4.0)];
        // A hole inside: 16 − 1, in four pieces; one across a corner: 16 − 1; one apart: 16.
        let inside = subtract(p.clone(), &square(1.0, 1.0, 2.0, 2.0), z, 1e-12);
        assert!((total(&inside) - 15.0).abs() < 1e-9 && inside.len() == 4);
        let corner = subtract(p.clone(), &square(3.0, 3.0, 5.0, 5.0), z, 1e-12);
        assert!((total(&corner) - 15.0).abs() < 1e-9);
        let apart = subtract(p.clone(), &square(5.0, 5.0, 6.0, 6.0), z, 1e-12);
        assert_eq!(apart, p);
        // Reversed orientation, and a hole covering everything.
        let mut rev = square(1.0, 1.0, 2.0, 2.0);
        rev.reverse();
        assert!((total(&subtract(p.clone(), &rev, z, 1e-12)) - 15.0).abs() < 1e-9);
        assert!(subtract(p.clone(), &square(-1.0, -1.0, 5.0, 5.0), z, 1e-12).is_empty());
        // Repeated vertices (clipping makes them) neither hide a hole nor its piece.
        let mut doubled = square(1.0, 1.0, 2.0, 2.0);
        doubled.insert(1, doubled[0]);
        let mut piece = square(0.0, 0.0, 4.0, 4.0);
        piece.insert(2, piece[2]);
        assert!((total(&subtract(vec![piece], &doubled, z, 1e-12)) - 15.0).abs() < 1e-9);
        // No piece's middle lies in the hole.
        for piece in &inside {
            let c = piece.iter().fold(Vec3::default(), |s, &q| s + q) * (1.0 / piece.len() as f64);
            assert!(!(c.x > 1.0 && c.x < 2.0 && c.y > 1.0 && c.y < 2.0), "{c:?}");
        }
    }

    #[test]
    fn many_holes_through_the_grid_leave_what_one_by_one_leaves() {
        let z = vec3(0.0, 0.0, 1.0);
        let a = square(0.0, 0.0, 10.0, 10.0);
        // 40 disjoint holes: 100 − 40 · ¼.
        let disjoint: Vec<Vec<Vec3>> = (0..40)
            .map(|k| {
                let (x, y) = (0.5 + 1.2 * (k % 8) as f64, 0.5 + 1.9 * (k / 8) as f64);
                square(x, y, x + 0.5, y + 0.5)
            })
            .collect();
        let got = lit_pieces(&a, z, &disjoint, 1e-12).unwrap();
        assert!((total(&got) - 90.0).abs() < 1e-9, "{}", total(&got));
        // Overlapping triangles: the grid agrees with subtracting them one by one.
        let overlapping: Vec<Vec<Vec3>> = (0..60)
            .map(|k| {
                let t = k as f64 * 0.7;
                let (x, y) = (5.0 + 4.0 * t.cos() * 0.9, 5.0 + 3.0 * (1.3 * t).sin());
                vec![
                    vec3(x, y, 0.0),
                    vec3(x + 1.3, y + 0.2, 0.0),
                    vec3(x + 0.4, y + 1.1, 0.0),
                ]
            })
            .collect();
        let grid = lit_pieces(&a, z, &overlapping, 1e-12).unwrap();
        let mut one_by_one = vec![a.clone()];
        for h in &overlapping {
            one_by_one = subtract(one_by_one, h, z, 1e-12);
        }
        assert!(
            (total(&grid) - total(&one_by_one)).abs() < 1e-9,
            "{} {}",
            total(&grid),
            total(&one_by_one)
        );
        assert!(total(&grid) < 95.0);
    }
}
