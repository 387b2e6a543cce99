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
    // Each edge's inward half-space, inward·p ≥ offset (edges of no length left out).
    let edges = inward_edges(&hole, n);
    let area = |p: &[Vec3]| 0.5 * newell_normal(p).length();
    let mut out = Vec::with_capacity(pieces.len());
    for piece in pieces {
        // Separated by one of the hole's edges, or by one of the piece's own: untouched.
        let apart_by_hole = edges
            .iter()
            .any(|&(e, o)| piece.iter().all(|&p| e.dot(p) <= o));
        let mut ccw = piece.clone();
        if newell_normal(&ccw).dot(n) < 0.0 {
            ccw.reverse();
        }
        let apart_by_piece = inward_edges(&ccw, n)
            .iter()
            .any(|&(e, o)| hole.iter().all(|&p| e.dot(p) <= o));
        if apart_by_hole || apart_by_piece {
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

/// The inward half-spaces (inward·p ≥ offset) of the edges of the convex polygon `p`, counter-
/// clockwise about `n`; edges too short to have a direction are left out.
fn inward_edges(p: &[Vec3], n: Vec3) -> Vec<(Vec3, f64)> {
    let m = p.len();
    let size = p
        .iter()
        .map(|q| q.x.abs().max(q.y.abs()).max(q.z.abs()))
        .fold(0.0, f64::max);
    (0..m)
        .filter_map(|i| {
            let (a, b) = (p[i], p[(i + 1) % m]);
            let inward = n.cross(b - a);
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
                let mut pieces = vec![a.vertices.clone()];
                for s in &shadows {
                    pieces = subtract(pieces, s, n, min_area);
                    if pieces.len() > MAX_PIECES {
                        return Err(Error::Invalid {
                            what: "two-pass shadows",
                            detail: format!(
                            "a polygon of surface {} is cut into more than {MAX_PIECES} lit pieces",
                            a.surface
                        ),
                        });
                    }
                    if pieces.is_empty() {
                        break;
                    }
                }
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
}
