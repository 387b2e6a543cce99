//! Binary space partitioning (slides 333–339): a tree of the scene's facets built once, in world
//! coordinates, independent of the view. Each node holds a facet's plane with the facets that lie
//! in it; the facets wholly in front of the plane go to the front subtree, those wholly behind
//! to the back subtree, and those the plane cuts are split in two (Sutherland–Hodgman against
//! each side). Traversed from any eye point — back subtree, node, front subtree when the eye is
//! in front of the node's plane, the other way round when it is behind — the facets come out
//! back to front, and painting them in that order shows the visible surfaces.
//!
//! The root of each subtree is chosen among a few candidates spread over its facets as the one
//! whose plane splits the fewest of the others (the course's advice for keeping the tree
//! small); the counters report the splits. Two refinements keep a tessellated sphere from
//! turning the tree into a chain of one node per facet: facets of one closed convex surface
//! (whose front faces never hide each other) end in one leaf painted in any order, and
//! several such surfaces are first divided by a plane between their centres. The splits are
//! bounded (8 per facet); past that, lists are left unordered and counted.

use super::screen::{clip_to_half_space, Projector};
use super::{Stats, Visibility};
use crate::math::Vec3;
use crate::scene::camera::View;
use crate::scene::tessellate::Facet;

/// How many candidate roots each subtree tries.
const CANDIDATES: usize = 8;

/// How many of a list's facets a candidate root is judged against.
const SAMPLE: usize = 256;

/// A node: a plane n·p + d = 0 (n unit), the facets in it, the subtrees; or a leaf of facets
/// painted in any order (a piece of one convex closed surface, whose front faces never hide
/// one another).
#[derive(Clone, Debug)]
struct Node {
    n: Vec3,
    d: f64,
    facets: Vec<Facet>,
    front: Option<u32>,
    back: Option<u32>,
    leaf: bool,
}

/// What [`Bsp::node`] tells about a node.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct NodeInfo {
    /// The front subtree's root.
    pub front: Option<u32>,
    /// The back subtree's root.
    pub back: Option<u32>,
    /// The surface of each facet in the node.
    pub surfaces: Vec<u32>,
    /// A leaf of one convex surface's facets (painted in any order).
    pub leaf: bool,
}

/// A subtree still to build: its facets, its parent and side (front?), its depth.
type Subtree = (Vec<Facet>, Option<(u32, bool)>, u64);

/// A BSP tree of facets.
#[derive(Clone, Debug, Default)]
pub struct Bsp {
    nodes: Vec<Node>,
    /// Facets split while building.
    pub splits: u64,
    /// The deepest path from the root.
    pub depth: u64,
    /// Leaves holding (part of) one convex closed surface.
    pub convex_leaves: u64,
    /// Lists left unordered because the splits reached their bound (8 per facet).
    pub unordered: u64,
}

/// Where a facet lies relative to a plane.
enum Side {
    On,
    Front,
    Back,
    Both,
}

/// The facet's plane: unit normal and offset; `None` without area.
fn plane(f: &Facet) -> Option<(Vec3, f64)> {
    let n = crate::scene::newell_normal(&f.vertices).normalized()?;
    let c =
        f.vertices.iter().fold(Vec3::default(), |s, &p| s + p) * (1.0 / f.vertices.len() as f64);
    Some((n, -n.dot(c)))
}

/// The tolerance for "on the plane" at point `p`.
#[inline]
fn tol(p: Vec3, d: f64) -> f64 {
    1e-9 * (1.0 + p.x.abs().max(p.y.abs()).max(p.z.abs()).max(d.abs()))
}

fn classify(f: &Facet, n: Vec3, d: f64) -> Side {
    let (mut front, mut back) = (false, false);
    for &p in &f.vertices {
        let s = n.dot(p) + d;
        let t = tol(p, d);
        if s > t {
            front = true;
        } else if s < -t {
            back = true;
        }
    }
    match (front, back) {
        (false, false) => Side::On,
        (true, false) => Side::Front,
        (false, true) => Side::Back,
        (true, true) => Side::Both,
    }
}

/// The parts of `f` in front of and behind the plane.
fn split(f: &Facet, n: Vec3, d: f64) -> (Facet, Facet) {
    let part = |vertices| Facet {
        vertices,
        surface: f.surface,
        face: f.face,
        outward: f.outward,
    };
    (
        part(clip_to_half_space(&f.vertices, n, d)),
        part(clip_to_half_space(&f.vertices, -n, -d)),
    )
}

impl Bsp {
    /// The tree of `facets` (those without area are left out).
    pub fn build(facets: Vec<Facet>) -> Bsp {
        let mut tree = Bsp::default();
        let facets: Vec<Facet> = facets.into_iter().filter(|f| plane(f).is_some()).collect();
        if facets.is_empty() {
            return tree;
        }
        // Work list: (facets, parent node and which side, depth). Iterative, so a deep tree
        // cannot overflow the stack.
        let mut work: Vec<Subtree> = vec![(facets, None, 1)];
        let split_budget = 8 * work[0].0.len() as u64 + 10_000;
        while let Some((facets, parent, depth)) = work.pop() {
            tree.depth = tree.depth.max(depth);
            let convex = facets
                .iter()
                .all(|f| f.outward.is_some() && f.surface == facets[0].surface);
            if convex || tree.splits >= split_budget {
                if !convex {
                    tree.unordered += 1;
                } else {
                    tree.convex_leaves += 1;
                }
                tree.push(
                    Node {
                        n: Vec3::default(),
                        d: 0.0,
                        facets,
                        front: None,
                        back: None,
                        leaf: true,
                    },
                    parent,
                );
                continue;
            }
            let (n, d, root) = match separating_plane(&facets) {
                Some((n, d)) => (n, d, None),
                None => {
                    let root = choose_root(&facets);
                    let (n, d) = plane(&facets[root]).expect("facets have area");
                    (n, d, Some(root))
                }
            };
            let (mut on, mut front, mut back) = (Vec::new(), Vec::new(), Vec::new());
            for (k, f) in facets.into_iter().enumerate() {
                if Some(k) == root {
                    on.push(f);
                    continue;
                }
                match classify(&f, n, d) {
                    Side::On => on.push(f),
                    Side::Front => front.push(f),
                    Side::Back => back.push(f),
                    Side::Both => {
                        tree.splits += 1;
                        let (a, b) = split(&f, n, d);
                        if a.vertices.len() >= 3 {
                            front.push(a);
                        }
                        if b.vertices.len() >= 3 {
                            back.push(b);
                        }
                    }
                }
            }
            let me = tree.push(
                Node {
                    n,
                    d,
                    facets: on,
                    front: None,
                    back: None,
                    leaf: false,
                },
                parent,
            );
            for (list, is_front) in [(front, true), (back, false)] {
                let list: Vec<Facet> = list.into_iter().filter(|f| plane(f).is_some()).collect();
                if !list.is_empty() {
                    work.push((list, Some((me, is_front)), depth + 1));
                }
            }
        }
        tree
    }

    /// Appends `node` as its parent's front or back child; its index.
    fn push(&mut self, node: Node, parent: Option<(u32, bool)>) -> u32 {
        let me = self.nodes.len() as u32;
        self.nodes.push(node);
        if let Some((p, is_front)) = parent {
            let p = &mut self.nodes[p as usize];
            if is_front {
                p.front = Some(me);
            } else {
                p.back = Some(me);
            }
        }
        me
    }

    /// How many nodes the tree has.
    pub fn nodes(&self) -> usize {
        self.nodes.len()
    }

    /// Node `k` (0 is the root; `k` < [`Bsp::nodes`]): its front and back children, the
    /// surfaces of the facets it holds, and whether it is a convex leaf.
    pub fn node(&self, k: usize) -> NodeInfo {
        let n = &self.nodes[k];
        NodeInfo {
            front: n.front,
            back: n.back,
            surfaces: n.facets.iter().map(|f| f.surface).collect(),
            leaf: n.leaf,
        }
    }

    /// Calls `visit` on every facet, back to front as seen from `view`'s eye (for an
    /// orthographic view, from infinitely far against the view direction).
    pub fn back_to_front(&self, view: &View, mut visit: impl FnMut(&Facet)) {
        if self.nodes.is_empty() {
            return;
        }
        // An explicit stack of (node, expanded?).
        let mut stack = vec![(0u32, false)];
        while let Some((k, expanded)) = stack.pop() {
            let node = &self.nodes[k as usize];
            if expanded || node.leaf {
                node.facets.iter().for_each(&mut visit);
                continue;
            }
            let eye_in_front = if view.perspective {
                node.n.dot(view.eye) + node.d > 0.0
            } else {
                node.n.dot(view.f) < 0.0
            };
            // The far side first: pushed last of the three, so popped first.
            let (near, far) = if eye_in_front {
                (node.front, node.back)
            } else {
                (node.back, node.front)
            };
            if let Some(n) = near {
                stack.push((n, false));
            }
            stack.push((k, true));
            if let Some(f) = far {
                stack.push((f, false));
            }
        }
    }
}

/// When every facet belongs to a convex closed surface and there are several surfaces: a
/// plane between them (across the longest spread of their centres, at the median), which keeps
/// each surface whole where it can; `None` otherwise or when it would not divide the list.
fn separating_plane(facets: &[Facet]) -> Option<(Vec3, f64)> {
    if !facets.iter().all(|f| f.outward.is_some()) {
        return None;
    }
    let mut centres: Vec<(u32, Vec3, usize)> = Vec::new();
    for f in facets {
        let c = f.vertices[0];
        match centres.iter_mut().find(|(s, _, _)| *s == f.surface) {
            Some((_, sum, k)) => {
                *sum = *sum + c;
                *k += 1;
            }
            None => centres.push((f.surface, c, 1)),
        }
    }
    if centres.len() < 2 {
        return None;
    }
    let points: Vec<Vec3> = centres
        .iter()
        .map(|&(_, s, k)| s * (1.0 / k as f64))
        .collect();
    let axis = |a: usize| -> Vec<f64> { points.iter().map(|p| [p.x, p.y, p.z][a]).collect() };
    let spread = |v: &[f64]| {
        v.iter().cloned().fold(f64::NEG_INFINITY, f64::max)
            - v.iter().cloned().fold(f64::INFINITY, f64::min)
    };
    let a = (0..3)
        .max_by(|&a, &b| spread(&axis(a)).total_cmp(&spread(&axis(b))))
        .expect("three axes");
    let mut values = axis(a);
    values.sort_by(f64::total_cmp);
    // Between the two middle centres.
    let m = values.len() / 2;
    let cut = (values[m - 1] + values[m]) / 2.0;
    let n = [
        crate::math::vec3(1.0, 0.0, 0.0),
        crate::math::vec3(0.0, 1.0, 0.0),
        crate::math::vec3(0.0, 0.0, 1.0),
    ][a];
    (values[m - 1] < cut && cut < values[m]).then_some((n, -cut))
}

/// Among up to [`CANDIDATES`] facets spread over the list — those of open surfaces when there
/// are any (a closed convex surface's plane leaves all its other facets on one side, and a
/// tree of such planes is a chain) — the one whose plane splits the fewest others (ties: the
/// more even division), counted on up to [`SAMPLE`] facets spread over the list.
fn choose_root(facets: &[Facet]) -> usize {
    if facets.len() <= 2 {
        return 0;
    }
    let open: Vec<usize> = (0..facets.len())
        .filter(|&k| facets[k].outward.is_none())
        .collect();
    let pool: Vec<usize> = if open.is_empty() {
        (0..facets.len()).collect()
    } else {
        open
    };
    let step = (pool.len() / CANDIDATES).max(1);
    pool.iter()
        .copied()
        .step_by(step)
        .take(CANDIDATES)
        .min_by_key(|&c| {
            let (n, d) = plane(&facets[c]).expect("facets have area");
            let (mut splits, mut front, mut back) = (0usize, 0i64, 0i64);
            // Judged on at most SAMPLE facets spread over the list: the estimate is as good for
            // choosing, and the build stays n log n instead of a full pass per candidate.
            let every = (facets.len() / SAMPLE).max(1);
            for (k, f) in facets.iter().enumerate().step_by(every) {
                if k == c {
                    continue;
                }
                match classify(f, n, d) {
                    Side::Both => splits += 1,
                    Side::Front => front += 1,
                    Side::Back => back += 1,
                    Side::On => {}
                }
            }
            (splits, (front - back).unsigned_abs())
        })
        .unwrap_or(0)
}

/// The facets painted back to front from the tree's traversal (`BSP nodes`, `BSP splits`,
/// `tree depth`, `back faces culled`, `pixels painted`).
pub fn visibility(
    facets: Vec<Facet>,
    view: &View,
    stats: &mut Stats,
    progress: super::Progress,
) -> Visibility {
    stats.add("polygons in", facets.len() as u64);
    let projector = Projector::new(&facets, view);
    let tree = Bsp::build(facets);
    progress(0.5);
    let total: usize = tree.nodes.iter().map(|n| n.facets.len()).sum();
    let mut seen = 0usize;
    stats.add("BSP nodes", tree.nodes() as u64);
    stats.add("BSP splits", tree.splits);
    stats.add("tree depth", tree.depth);
    stats.add("convex leaves", tree.convex_leaves);
    stats.add("unordered (work bound)", tree.unordered);
    let mut out = Visibility::empty(view.width, view.height);
    let all = out.everywhere();
    let (mut culled, mut painted, mut drawn) = (0u64, 0u64, 0u64);
    tree.back_to_front(view, |f| {
        seen += 1;
        if seen % 1024 == 0 {
            progress(0.5 + 0.5 * seen as f64 / total as f64);
        }
        if projector.is_back_face(f) {
            culled += 1;
        } else if let Some(p) = projector.project(f) {
            drawn += 1;
            painted += out.paint(&p, all);
        }
    });
    stats.add("back faces culled", culled);
    stats.add("polygons painted", drawn);
    stats.add("pixels painted", painted);
    out
}
