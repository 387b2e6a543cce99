//! Building the hierarchy: top-down, each node split where the surface-area heuristic over 16
//! bins per axis is least, or kept a leaf where testing its primitives costs less.

use super::{Aabb, Child, Node};
use crate::math::Vec3;

/// Bins per axis of the heuristic.
const BINS: usize = 16;
/// Primitives in a leaf at most.
const MAX_LEAF: usize = 8;
/// Below this depth the heuristic chooses; deeper, splits are at the median (which bounds the
/// depth, and the traversal stack, whatever the input).
pub(super) const SAH_DEPTH: usize = 64;
/// From how many primitives a node is binned along its longest side only.
const LARGE: usize = 4096;
/// A primitive while the hierarchy is built.
#[derive(Clone, Copy)]
pub(super) struct Item {
    pub(super) bounds: Aabb,
    pub(super) prim: u32,
}

impl Item {
    /// Twice the centre of the box (the binning only compares centres).
    #[inline]
    fn key(&self) -> Vec3 {
        self.bounds.lo + self.bounds.hi
    }
}

/// From how many primitives the two halves of a node are built on two threads.
const PARALLEL: usize = 1 << 15;

/// Builds the subtree over `items` (which it reorders; they start at `offset` of the whole
/// list), on two threads of the current pool where `parallel` says so, appending its inner nodes to `nodes` depth-first (a node before its first child's
/// subtree, that before its second's); returns the subtree's box and its root.
pub(super) fn build(
    items: &mut [Item],
    bounds: Aabb,
    offset: usize,
    depth: usize,
    parallel: bool,
    nodes: &mut Vec<Node>,
) -> (Aabb, Child) {
    let n = items.len();
    let leaf = (
        bounds,
        Child {
            index: offset as u32,
            count: n as u32,
        },
    );
    if n == 1 {
        return leaf;
    }
    let mid = match (depth < SAH_DEPTH)
        .then(|| sah_split(items, &bounds))
        .flatten()
    {
        Some(Split::Leaf) => return leaf,
        Some(Split::At(mid, boxes)) => (mid, boxes),
        None => {
            if n <= MAX_LEAF {
                return leaf;
            }
            let mid = median_split(items);
            let fold = |items: &[Item]| items.iter().fold(Aabb::EMPTY, |b, it| b.union(it.bounds));
            (mid, [fold(&items[..mid]), fold(&items[mid..])])
        }
    };
    let (mid, [left_box, right_box]) = mid;
    let me = nodes.len();
    nodes.push(Node::EMPTY);
    let (left, right) = items.split_at_mut(mid);
    let (a, b) = if parallel && n >= PARALLEL {
        // Each half into a list of its own, appended in the serial order with the inner
        // references moved along: the same nodes, in the same order, as one thread makes.
        let ((a, mut l), (b, mut r)) = join(
            || {
                let mut l = Vec::new();
                (build(left, left_box, offset, depth + 1, true, &mut l), l)
            },
            || {
                let mut r = Vec::new();
                (
                    build(right, right_box, offset + mid, depth + 1, true, &mut r),
                    r,
                )
            },
        );
        let shift = |nodes: &mut [Node], by: usize| {
            for node in nodes {
                for c in &mut node.child {
                    if c.count == 0 {
                        c.index += by as u32;
                    }
                }
            }
        };
        let (lb, rb) = (nodes.len(), nodes.len() + l.len());
        shift(&mut l, lb);
        shift(&mut r, rb);
        let moved = |(bounds, c): (Aabb, Child), by: usize| {
            (
                bounds,
                Child {
                    index: if c.count == 0 {
                        c.index + by as u32
                    } else {
                        c.index
                    },
                    count: c.count,
                },
            )
        };
        nodes.append(&mut l);
        nodes.append(&mut r);
        (moved(a, lb), moved(b, rb))
    } else {
        let a = build(left, left_box, offset, depth + 1, parallel, nodes);
        let b = build(right, right_box, offset + mid, depth + 1, parallel, nodes);
        (a, b)
    };
    nodes[me] = Node::new([a.0, b.0], [a.1, b.1]);
    (
        bounds,
        Child {
            index: me as u32,
            count: 0,
        },
    )
}

#[cfg(feature = "parallel")]
fn join<A: Send, B: Send>(a: impl FnOnce() -> A + Send, b: impl FnOnce() -> B + Send) -> (A, B) {
    rayon::join(a, b)
}

#[cfg(not(feature = "parallel"))]
fn join<A, B>(a: impl FnOnce() -> A, b: impl FnOnce() -> B) -> (A, B) {
    (a(), b())
}

enum Split {
    Leaf,
    /// The first `.0` items go left; the two sides' boxes.
    At(usize, [Aabb; 2]),
}

/// The heuristic's choice for `items` (in a node of `bounds`): a leaf, a split (items
/// partitioned, the first `mid` going left), or `None` when the centres coincide and no plane
/// separates them.
fn sah_split(items: &mut [Item], bounds: &Aabb) -> Option<Split> {
    let cb = items.iter().fold(Aabb::EMPTY, |b, it| b.grow(it.key()));
    let extent = cb.hi - cb.lo;
    let ext = [extent.x, extent.y, extent.z];
    let lo = [cb.lo.x, cb.lo.y, cb.lo.z];
    let coord = |c: Vec3, axis: usize| [c.x, c.y, c.z][axis];
    let n = items.len();
    // (cost, axis, bins on the left, the two sides' boxes)
    let mut best: Option<(f64, usize, usize, [Aabb; 2])> = None;
    let scale: [f64; 3] = std::array::from_fn(|a| {
        if ext[a] > 0.0 {
            BINS as f64 / ext[a]
        } else {
            0.0
        }
    });
    let bin_of =
        |c: Vec3, axis: usize| (((coord(c, axis) - lo[axis]) * scale[axis]) as usize).min(BINS - 1);
    // One pass over the items bins them along all three axes; a large node only along the
    // longest side of its centres' box (a third of the work, hardly a worse split).
    let longest = if ext[0] >= ext[1] && ext[0] >= ext[2] {
        0
    } else if ext[1] >= ext[2] {
        1
    } else {
        2
    };
    let axes = if n > LARGE {
        longest..longest + 1
    } else {
        0..3
    };
    let mut count = [[0usize; BINS]; 3];
    let mut bb = [[Aabb::EMPTY; BINS]; 3];
    for it in items.iter() {
        for axis in axes.clone() {
            let b = bin_of(it.key(), axis);
            count[axis][b] += 1;
            bb[axis][b] = bb[axis][b].union(it.bounds);
        }
    }
    for axis in axes {
        if scale[axis] == 0.0 {
            continue;
        }
        let (count, bb) = (&count[axis], &bb[axis]);
        // Sweep from the right: the area and count of bins k.. for each k.
        let mut right_box = [Aabb::EMPTY; BINS];
        let mut right_count = [0usize; BINS];
        let (mut acc, mut c) = (Aabb::EMPTY, 0);
        for k in (1..BINS).rev() {
            acc = acc.union(bb[k]);
            c += count[k];
            right_box[k] = acc;
            right_count[k] = c;
        }
        let (mut acc, mut c) = (Aabb::EMPTY, 0);
        for k in 1..BINS {
            acc = acc.union(bb[k - 1]);
            c += count[k - 1];
            if c == 0 || right_count[k] == 0 {
                continue;
            }
            let cost =
                acc.half_area() * c as f64 + right_box[k].half_area() * right_count[k] as f64;
            if best.is_none_or(|b| cost < b.0) {
                best = Some((cost, axis, k, [acc, right_box[k]]));
            }
        }
    }
    let (cost, axis, k, boxes) = best?;
    // Traversal costs about one primitive test; a leaf costs one test per primitive.
    let area = bounds.half_area();
    let split_cost = 1.0 + if area > 0.0 { cost / area } else { n as f64 };
    if n <= MAX_LEAF && n as f64 <= split_cost {
        return Some(Split::Leaf);
    }
    let left = |it: &Item| bin_of(it.key(), axis) < k;
    // Partition in place: the left ones first.
    let mut mid = 0;
    for i in 0..n {
        if left(&items[i]) {
            items.swap(i, mid);
            mid += 1;
        }
    }
    (mid > 0 && mid < n).then_some(Split::At(mid, boxes))
}

/// Splits at the median centre along the longest side of the centres' box (or, centres all
/// equal, by position in the list).
fn median_split(items: &mut [Item]) -> usize {
    let cb = items.iter().fold(Aabb::EMPTY, |b, it| b.grow(it.key()));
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
            [a.key().x, a.key().y, a.key().z],
            [b.key().x, b.key().y, b.key().z],
        );
        a[axis].total_cmp(&b[axis])
    });
    mid
}
