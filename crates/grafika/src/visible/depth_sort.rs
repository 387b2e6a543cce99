//! Depth sort, Newell–Newell–Sancha's refinement of the painter's algorithm (slides 328–332):
//! polygons are sorted by their farthest depth and painted back to front, after the order is
//! checked pair by pair.
//!
//! For the farthest polygon P, every Q whose depth extent overlaps P's is tested, in order,
//! until one test shows that P cannot hide Q:
//! 1. the depth extents do not overlap (Q is wholly nearer than P);
//! 2. the x extents, or the y extents, do not overlap;
//! 3. P lies wholly behind Q's plane (on the side away from the eye);
//! 4. Q lies wholly in front of P's plane;
//! 5. the projections do not overlap.
//!
//! If every test fails, P may hide Q. If Q could go before P (Q wholly behind P's plane, or P
//! wholly in front of Q's), Q is moved to the head of the list and marked. A Q that is already
//! marked was moved before: P, Q and maybe others form a cycle, broken by splitting Q by P's
//! plane (or P by Q's, when P's plane misses Q); and a Q for which neither order works (they interpenetrate) splits P by Q's plane. The
//! pieces go back into the sorted list.
//!
//! The work is in screen space with normalized depth ([`super::screen`]), where the perspective
//! has become parallel projection along ζ: "in front" means smaller ζ.

use super::screen::{clip_to_half_space, ScreenPolygon};
use super::{Stats, Visibility};
use crate::math::vec3;

/// Depths closer than this fraction of their size to a plane, or to each other, count as
/// equal (ζ = −1/z has the same relative precision at every distance).
const EPS: f64 = 1e-10;

/// The tolerance for comparing depths around `a` and `b`.
#[inline]
fn tol(a: f64, b: f64) -> f64 {
    EPS * a.abs().max(b.abs())
}

#[derive(Clone, Debug)]
struct Item {
    p: ScreenPolygon,
    marked: bool,
}

/// Which side of `q`'s plane the point lies: > 0 behind it (farther from the eye), with the
/// tolerance of the comparison.
#[inline]
fn side(q: &ScreenPolygon, v: crate::math::Vec3) -> (f64, f64) {
    let d = q.depth_at(v.x, v.y);
    (v.z - d, tol(v.z, d))
}

/// Whether `p` lies wholly behind `q`'s plane.
fn behind(p: &ScreenPolygon, q: &ScreenPolygon) -> bool {
    p.points.iter().all(|&v| {
        let (s, t) = side(q, v);
        s >= -t
    })
}

/// Whether `p` lies wholly in front of `q`'s plane.
fn in_front(p: &ScreenPolygon, q: &ScreenPolygon) -> bool {
    p.points.iter().all(|&v| {
        let (s, t) = side(q, v);
        s <= t
    })
}

/// Whether the projections of two convex polygons overlap in more than an edge or a point (the
/// separating-axis test on every edge normal of both).
pub(crate) fn projections_overlap(a: &ScreenPolygon, b: &ScreenPolygon) -> bool {
    let tol = 1e-9 * (1.0 + a.bounds[1].abs().max(a.bounds[3].abs()));
    for poly in [a, b] {
        let n = poly.points.len();
        for i in 0..n {
            let (p, q) = (poly.points[i], poly.points[(i + 1) % n]);
            let axis = (q.y - p.y, p.x - q.x);
            let range = |s: &ScreenPolygon| {
                s.points
                    .iter()
                    .map(|v| v.x * axis.0 + v.y * axis.1)
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), d| {
                        (lo.min(d), hi.max(d))
                    })
            };
            let (a0, a1) = range(a);
            let (b0, b1) = range(b);
            let len = (axis.0 * axis.0 + axis.1 * axis.1).sqrt();
            if a1 <= b0 + tol * len || b1 <= a0 + tol * len {
                return false;
            }
        }
    }
    true
}

/// The two parts of `p` on either side of `q`'s plane (behind, in front), those with area.
fn split(p: &ScreenPolygon, q: &ScreenPolygon) -> (Option<ScreenPolygon>, Option<ScreenPolygon>) {
    // side(q, v) = v.z − a·v.x − b·v.y − c.
    let (a, b, c) = q.depth;
    let n = vec3(-a, -b, 1.0);
    let back = clip_to_half_space(&p.points, n, -c);
    let front = clip_to_half_space(&p.points, -n, c);
    (p.piece(back), p.piece(front))
}

/// Where a Q P may hide is: in the head stack or in the sorted rest.
#[derive(Clone, Copy)]
enum At {
    Head(usize),
    Rest(usize),
}

/// Returns `q` to the place it was taken from: its place in the head, or its sorted place in
/// the rest (which pieces may have joined since).
fn put_back(head: &mut Vec<Item>, rest: &mut Vec<Item>, at: At, q: Item) {
    match at {
        At::Head(i) => head.insert(i, q),
        At::Rest(_) => {
            let i = rest.partition_point(|r| r.p.bounds[5] < q.p.bounds[5]);
            rest.insert(i, q);
        }
    }
}

/// The polygons in painting order, back to front, with the counters (`pairs tested`, `decided
/// by extents`, `decided by P behind Q's plane`, `decided by Q in front of P's plane`, `decided
/// by projections`, `swaps`, `loop-breaks` (cycle splits), `interpenetration splits`,
/// `unresolved`, `polygons after splits`).
pub fn order(polygons: Vec<ScreenPolygon>, stats: &mut Stats) -> Vec<ScreenPolygon> {
    let n = polygons.len();
    // The rest, sorted by farthest depth ascending: the farthest is last.
    let mut rest: Vec<Item> = polygons
        .into_iter()
        .map(|p| Item { p, marked: false })
        .collect();
    rest.sort_by(|a, b| a.p.bounds[5].total_cmp(&b.p.bounds[5]));
    // Polygons moved ahead of the rest; the last is the head of the list.
    let mut head: Vec<Item> = Vec::new();
    let mut out = Vec::with_capacity(n);
    let mut budget = 16 * n as u64 + 4096;
    let (mut pairs, mut by_extent, mut by_p_behind, mut by_q_front, mut by_projection) =
        (0u64, 0u64, 0u64, 0u64, 0u64);
    let (mut swaps, mut loop_breaks, mut penetrations, mut unresolved) = (0u64, 0u64, 0u64, 0u64);
    let insert = |rest: &mut Vec<Item>, p: ScreenPolygon| {
        let at = rest.partition_point(|r| r.p.bounds[5] < p.bounds[5]);
        rest.insert(at, Item { p, marked: false });
    };
    while let Some(p) = head.pop().or_else(|| rest.pop()) {
        // The first Q that P may hide.
        let mut hidden = None;
        let candidates = (0..head.len()).rev().map(At::Head).chain(
            (0..rest.len())
                .rev()
                .take_while(|&i| {
                    let (q, p) = (rest[i].p.bounds[5], p.p.bounds[4]);
                    q > p + tol(q, p)
                })
                .map(At::Rest),
        );
        for at in candidates {
            let q = match at {
                At::Head(i) => &head[i].p,
                At::Rest(i) => &rest[i].p,
            };
            let (pb, qb) = (&p.p.bounds, &q.bounds);
            // Test 1 (for the head's polygons; the rest's were chosen by it): Q lies wholly
            // nearer than P's nearest point. Only that way round — a P nearer than Q must wait.
            if qb[5] <= pb[4] + tol(qb[5], pb[4]) {
                continue;
            }
            pairs += 1;
            if pb[1] <= qb[0] || qb[1] <= pb[0] || pb[3] <= qb[2] || qb[3] <= pb[2] {
                by_extent += 1;
            } else if behind(&p.p, q) {
                by_p_behind += 1;
            } else if in_front(q, &p.p) {
                by_q_front += 1;
            } else if !projections_overlap(&p.p, q) {
                by_projection += 1;
            } else {
                hidden = Some(at);
                break;
            }
        }
        let Some(at) = hidden else {
            out.push(p.p);
            continue;
        };
        if budget == 0 {
            // Bounded work: paint P where it is.
            unresolved += 1;
            out.push(p.p);
            continue;
        }
        budget -= 1;
        let q = match at {
            At::Head(i) => head.remove(i),
            At::Rest(i) => rest.remove(i),
        };
        if q.marked {
            // A cycle: split Q by P's plane — or, when that plane misses Q, P by Q's.
            if let (Some(b), Some(f)) = split(&q.p, &p.p) {
                loop_breaks += 1;
                insert(&mut rest, b);
                insert(&mut rest, f);
                head.push(p);
            } else if let (Some(b), Some(f)) = split(&p.p, &q.p) {
                loop_breaks += 1;
                insert(&mut rest, b);
                insert(&mut rest, f);
                put_back(&mut head, &mut rest, at, q);
            } else if behind(&q.p, &p.p) || in_front(&p.p, &q.p) {
                // Neither plane cuts the other, and Q may go first: move it again (the work
                // budget bounds the moves).
                swaps += 1;
                head.push(p);
                head.push(q);
            } else {
                unresolved += 1;
                out.push(p.p);
                put_back(&mut head, &mut rest, at, q);
            }
        } else if behind(&q.p, &p.p) || in_front(&p.p, &q.p) {
            // Q can be painted before P: move it to the head, marked.
            swaps += 1;
            head.push(p);
            head.push(Item {
                p: q.p,
                marked: true,
            });
        } else {
            // They interpenetrate: split P by Q's plane.
            let (b, f) = split(&p.p, &q.p);
            if b.is_none() || f.is_none() {
                unresolved += 1;
                out.push(p.p);
                put_back(&mut head, &mut rest, at, q);
                continue;
            }
            penetrations += 1;
            insert(&mut rest, b.expect("checked"));
            insert(&mut rest, f.expect("checked"));
            put_back(&mut head, &mut rest, at, q);
        }
    }
    stats.add("pairs tested", pairs);
    stats.add("decided by extents", by_extent);
    stats.add("decided by P behind Q's plane", by_p_behind);
    stats.add("decided by Q in front of P's plane", by_q_front);
    stats.add("decided by projections", by_projection);
    stats.add("swaps", swaps);
    stats.add("loop-breaks", loop_breaks);
    stats.add("interpenetration splits", penetrations);
    stats.add("unresolved", unresolved);
    stats.add("polygons after splits", out.len() as u64);
    out
}

/// Paints the polygons back to front in depth-sort order (`pixels painted` counts the
/// overdraw).
pub fn visibility(
    polygons: Vec<ScreenPolygon>,
    width: u32,
    height: u32,
    stats: &mut Stats,
    progress: super::Progress,
) -> Visibility {
    let ordered = order(polygons, stats);
    progress(0.5);
    let mut out = Visibility::empty(width, height);
    let all = out.everywhere();
    let mut painted = 0;
    for (k, p) in ordered.iter().enumerate() {
        painted += out.paint(p, all);
        if k % 1024 == 1023 {
            progress(0.5 + 0.5 * (k + 1) as f64 / ordered.len() as f64);
        }
    }
    stats.add("pixels painted", painted);
    out
}
