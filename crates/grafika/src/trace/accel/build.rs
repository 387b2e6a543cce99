//! Building the hierarchy: top-down, each node split where the surface-area heuristic over 16
//! bins per axis is least, or kept a leaf where testing its primitives costs less.

use super::{Aabb, Node};
use crate::math::Vec3;

/// Bins per axis of the heuristic.
const BINS: usize = 16;
/// Primitives in a leaf at most.
const MAX_LEAF: usize = 8;
/// Below this depth the heuristic chooses; deeper, splits are at the median (which bounds the
/// depth, and the traversal stack, whatever the input).
pub(super) const SAH_DEPTH: usize = 64;
/// A primitive while the hierarchy is built.
#[derive(Clone, Copy)]
pub(super) struct Item {
    pub(super) bounds: Aabb,
    pub(super) center: Vec3,
    pub(super) prim: u32,
}

/// Builds the subtree over `items` (which it reorders; they start at `offset` of the whole
/// list), appending its nodes depth-first.
pub(super) fn build(items: &mut [Item], offset: usize, depth: usize, nodes: &mut Vec<Node>) {
    let bounds = items.iter().fold(Aabb::EMPTY, |b, it| b.union(it.bounds));
    let me = nodes.len();
    nodes.push(Node {
        bounds,
        start: offset as u32,
        count: items.len() as u32,
    });
    let n = items.len();
    if n == 1 {
        return;
    }
    let mid = match (depth < SAH_DEPTH)
        .then(|| sah_split(items, &bounds))
        .flatten()
    {
        Some(Split::Leaf) => return,
        Some(Split::At(mid)) => mid,
        None => {
            if n <= MAX_LEAF {
                return;
            }
            median_split(items)
        }
    };
    let (left, right) = items.split_at_mut(mid);
    build(left, offset, depth + 1, nodes);
    let second = nodes.len();
    build(right, offset + mid, depth + 1, nodes);
    nodes[me].start = second as u32;
    nodes[me].count = 0;
}

enum Split {
    Leaf,
    At(usize),
}

/// The heuristic's choice for `items` (in a node of `bounds`): a leaf, a split (items
/// partitioned, the first `mid` going left), or `None` when the centres coincide and no plane
/// separates them.
fn sah_split(items: &mut [Item], bounds: &Aabb) -> Option<Split> {
    let cb = items.iter().fold(Aabb::EMPTY, |b, it| b.grow(it.center));
    let extent = cb.hi - cb.lo;
    let ext = [extent.x, extent.y, extent.z];
    let lo = [cb.lo.x, cb.lo.y, cb.lo.z];
    let coord = |c: Vec3, axis: usize| [c.x, c.y, c.z][axis];
    let n = items.len();
    let mut best: Option<(f64, usize, usize)> = None; // (cost, axis, bins on the left)
    for axis in 0..3 {
        if ext[axis].is_nan() || ext[axis] <= 0.0 {
            continue;
        }
        let scale = BINS as f64 / ext[axis];
        let bin_of = |c: Vec3| (((coord(c, axis) - lo[axis]) * scale) as usize).min(BINS - 1);
        let mut count = [0usize; BINS];
        let mut bb = [Aabb::EMPTY; BINS];
        for it in items.iter() {
            let b = bin_of(it.center);
            count[b] += 1;
            bb[b] = bb[b].union(it.bounds);
        }
        // Sweep from the right: the area and count of bins k.. for each k.
        let mut right_area = [0.0; BINS];
        let mut right_count = [0usize; BINS];
        let (mut acc, mut c) = (Aabb::EMPTY, 0);
        for k in (1..BINS).rev() {
            acc = acc.union(bb[k]);
            c += count[k];
            right_area[k] = acc.half_area();
            right_count[k] = c;
        }
        let (mut acc, mut c) = (Aabb::EMPTY, 0);
        for k in 1..BINS {
            acc = acc.union(bb[k - 1]);
            c += count[k - 1];
            if c == 0 || right_count[k] == 0 {
                continue;
            }
            let cost = acc.half_area() * c as f64 + right_area[k] * right_count[k] as f64;
            if best.is_none_or(|b| cost < b.0) {
                best = Some((cost, axis, k));
            }
        }
    }
    let (cost, axis, k) = best?;
    // Traversal costs about one primitive test; a leaf costs one test per primitive.
    let area = bounds.half_area();
    let split_cost = 1.0 + if area > 0.0 { cost / area } else { n as f64 };
    if n <= MAX_LEAF && n as f64 <= split_cost {
        return Some(Split::Leaf);
    }
    let scale = BINS as f64 / ext[axis];
    let left =
        |it: &Item| ((((coord(it.center, axis) - lo[axis]) * scale) as usize).min(BINS - 1)) < k;
    // Partition in place: the left ones first.
    let mut mid = 0;
    for i in 0..n {
        if left(&items[i]) {
            items.swap(i, mid);
            mid += 1;
        }
    }
    (mid > 0 && mid < n).then_some(Split::At(mid))
}

/// Splits at the median centre along the longest side of the centres' box (or, centres all
/// equal, by position in the list).
fn median_split(items: &mut [Item]) -> usize {
    let cb = items.iter().fold(Aabb::EMPTY, |b, it| b.grow(it.center));
    let e = cb.hi - cb.lo;
    let axis = if e.x >= e.y && e.x >= e.z {
        0
    } else if e.y >= e.z {
        1
    } else {
        2
    };
    let mid = items.len() / 2;
    items.select_nth_unstable_by(mid, |a, b| {
        let (a, b) = (
            [a.center.x, a.center.y, a.center.z],
            [b.center.x, b.center.y, b.center.z],
        );
        a[axis].total_cmp(&b[axis])
    });
    mid
}
