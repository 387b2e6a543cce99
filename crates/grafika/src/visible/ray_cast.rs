//! Visible surfaces by ray casting (slides 411–417): through each pixel centre one ray, and the
//! nearest surface it hits is the one seen there. Finite faces sit in a bounding-volume
//! hierarchy of axis-aligned boxes (slide 417's "hierarchical bounding"), so a ray tests only
//! the faces whose boxes it passes through, nearest boxes first; infinite planes are tested by
//! every ray.

use crate::math::{vec3, Vec3};
use crate::scene::camera::{Ray, View};
use crate::scene::intersect::T_MIN;
use crate::scene::{Shape, Surface};

use super::{Hit, Stats, Visibility};

/// An axis-aligned box.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aabb {
    /// The low corner.
    pub lo: Vec3,
    /// The high corner.
    pub hi: Vec3,
}

impl Aabb {
    const EMPTY: Aabb = Aabb {
        lo: vec3(f64::INFINITY, f64::INFINITY, f64::INFINITY),
        hi: vec3(f64::NEG_INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY),
    };

    fn add(self, p: Vec3) -> Aabb {
        Aabb {
            lo: vec3(self.lo.x.min(p.x), self.lo.y.min(p.y), self.lo.z.min(p.z)),
            hi: vec3(self.hi.x.max(p.x), self.hi.y.max(p.y), self.hi.z.max(p.z)),
        }
    }

    fn union(self, o: Aabb) -> Aabb {
        self.add(o.lo).add(o.hi)
    }

    fn center(&self) -> Vec3 {
        (self.lo + self.hi) * 0.5
    }

    /// The slab test: where the ray enters the box, if it does before `t_max`.
    #[inline]
    fn entry(&self, o: Vec3, inv: Vec3, t_max: f64) -> Option<f64> {
        let (mut t0, mut t1) = (0.0f64, t_max);
        for (lo, hi, o, inv) in [
            (self.lo.x, self.hi.x, o.x, inv.x),
            (self.lo.y, self.hi.y, o.y, inv.y),
            (self.lo.z, self.hi.z, o.z, inv.z),
        ] {
            let (a, b) = ((lo - o) * inv, (hi - o) * inv);
            let (a, b) = if a <= b { (a, b) } else { (b, a) };
            // NaN (0 · ∞ for a ray in the slab's plane) keeps the old bounds.
            if a > t0 {
                t0 = a;
            }
            if b < t1 {
                t1 = b;
            }
            if t0 > t1 {
                return None;
            }
        }
        Some(t0)
    }
}

/// A node of the hierarchy: a box with either two children or a run of items.
#[derive(Clone, Copy, Debug)]
struct Node {
    bounds: Aabb,
    /// Leaf: first item and count; inner: the second child's index (the first follows the
    /// node) and count 0.
    start: u32,
    count: u32,
}

/// The bounding-volume hierarchy over a scene's finite faces.
#[derive(Clone, Debug)]
pub struct Bvh {
    nodes: Vec<Node>,
    items: Vec<Hit>,
    planes: Vec<u32>,
}

/// Faces per leaf at most.
const LEAF: usize = 4;

/// The bounding box of face `face` of `s`; `None` for a plane.
pub fn face_bounds(s: &Surface, face: usize) -> Option<Aabb> {
    Some(match &s.shape {
        Shape::Sphere {
            center,
            radius,
            to_world,
        } => {
            let r = vec3(*radius, *radius, *radius);
            match to_world {
                None => Aabb {
                    lo: *center - r,
                    hi: *center + r,
                },
                Some((m, _)) => (0..8).fold(Aabb::EMPTY, |b, k| {
                    let c = vec3(
                        if k & 1 == 0 { -1.0 } else { 1.0 },
                        if k & 2 == 0 { -1.0 } else { 1.0 },
                        if k & 4 == 0 { -1.0 } else { 1.0 },
                    );
                    let p = *center + c.mul_elem(r);
                    b.add(m.transform_point(p).unwrap_or(p))
                }),
            }
        }
        Shape::Plane { .. } => return None,
        Shape::Polygon { vertices, .. } => vertices.iter().fold(Aabb::EMPTY, |b, &p| b.add(p)),
        Shape::Mesh(m) => m.triangles[face]
            .iter()
            .fold(Aabb::EMPTY, |b, &v| b.add(m.positions[v as usize])),
    })
}

impl Bvh {
    /// The hierarchy over every face of `surfaces`.
    pub fn new(surfaces: &[Surface]) -> Bvh {
        let mut planes = Vec::new();
        let mut items: Vec<(Hit, Aabb)> = Vec::new();
        for (k, s) in surfaces.iter().enumerate() {
            for f in 0..s.faces() {
                let hit = Hit {
                    surface: k as u32,
                    face: f as u32,
                };
                match face_bounds(s, f) {
                    Some(b) => items.push((hit, b)),
                    None => planes.push(k as u32),
                }
            }
        }
        let mut nodes = Vec::with_capacity(2 * items.len() / LEAF + 1);
        if !items.is_empty() {
            build(&mut items, 0, &mut nodes);
        }
        Bvh {
            nodes,
            items: items.into_iter().map(|(h, _)| h).collect(),
            planes,
        }
    }

    /// The nearest hit of `ray` beyond `t_min`: (t, what).
    pub fn nearest(
        &self,
        surfaces: &[Surface],
        ray: &Ray,
        t_min: f64,
        stats: &mut RayStats,
    ) -> Option<(f64, Hit)> {
        let mut best: Option<(f64, Hit)> = None;
        let mut t_best = f64::INFINITY;
        for &p in &self.planes {
            stats.tests += 1;
            if let Some(t) = surfaces[p as usize].intersect_face(ray, 0, t_min) {
                if t < t_best {
                    t_best = t;
                    best = Some((
                        t,
                        Hit {
                            surface: p,
                            face: 0,
                        },
                    ));
                }
            }
        }
        if self.nodes.is_empty() {
            return best;
        }
        let inv = vec3(1.0 / ray.dir.x, 1.0 / ray.dir.y, 1.0 / ray.dir.z);
        let mut stack: Vec<u32> = Vec::with_capacity(64);
        stats.box_tests += 1;
        if self.nodes[0]
            .bounds
            .entry(ray.origin, inv, t_best)
            .is_some()
        {
            stack.push(0);
        }
        while let Some(n) = stack.pop() {
            let node = self.nodes[n as usize];
            if node.count > 0 {
                for h in &self.items[node.start as usize..(node.start + node.count) as usize] {
                    stats.tests += 1;
                    let s = &surfaces[h.surface as usize];
                    if let Some(t) = s.intersect_face(ray, h.face as usize, t_min) {
                        if t < t_best {
                            t_best = t;
                            best = Some((t, *h));
                        }
                    }
                }
                continue;
            }
            let (a, b) = (n + 1, node.start);
            stats.box_tests += 2;
            let ta = self.nodes[a as usize].bounds.entry(ray.origin, inv, t_best);
            let tb = self.nodes[b as usize].bounds.entry(ray.origin, inv, t_best);
            // Push the farther first, so the nearer is searched first.
            match (ta, tb) {
                (Some(x), Some(y)) if x <= y => stack.extend([b, a]),
                (Some(_), Some(_)) => stack.extend([a, b]),
                (Some(_), None) => stack.push(a),
                (None, Some(_)) => stack.push(b),
                (None, None) => {}
            }
        }
        best
    }
}

/// Builds the subtree over `items` (which it reorders); returns nothing, appends nodes.
fn build(items: &mut [(Hit, Aabb)], offset: usize, nodes: &mut Vec<Node>) {
    let bounds = items.iter().fold(Aabb::EMPTY, |b, (_, x)| b.union(*x));
    let me = nodes.len();
    nodes.push(Node {
        bounds,
        start: offset as u32,
        count: items.len() as u32,
    });
    if items.len() <= LEAF {
        return;
    }
    // Split at the median centre along the longest side of the centres' box.
    let cb = items
        .iter()
        .fold(Aabb::EMPTY, |b, (_, x)| b.add(x.center()));
    let e = cb.hi - cb.lo;
    let axis = if e.x >= e.y && e.x >= e.z {
        0
    } else if e.y >= e.z {
        1
    } else {
        2
    };
    let key = |b: &Aabb| {
        let c = b.center();
        [c.x, c.y, c.z][axis]
    };
    let mid = items.len() / 2;
    items.select_nth_unstable_by(mid, |a, b| key(&a.1).total_cmp(&key(&b.1)));
    let (left, right) = items.split_at_mut(mid);
    build(left, offset, nodes);
    let second = nodes.len();
    build(right, offset + mid, nodes);
    nodes[me].start = second as u32;
    nodes[me].count = 0;
}

/// Counters of one ray's search.
#[derive(Clone, Copy, Debug, Default)]
pub struct RayStats {
    /// Boxes tested.
    pub box_tests: u64,
    /// Faces tested.
    pub tests: u64,
}

/// The face nearest along each pixel centre's ray (`rays cast`, `box tests`, `intersection
/// tests`, `pixels hit`).
pub fn visibility(
    surfaces: &[Surface],
    view: &View,
    stats: &mut Stats,
    progress: super::Progress,
) -> Visibility {
    let bvh = Bvh::new(surfaces);
    let mut out = Visibility::empty(view.width, view.height);
    let rows_done = std::sync::atomic::AtomicU32::new(0);
    let per_row = super::par_rows(&mut out.hits, view.width as usize, |j, row| {
        let mut rs = RayStats::default();
        let mut hit = 0u64;
        for (i, slot) in row.iter_mut().enumerate() {
            let ray = view.ray(i as u32, j as u32);
            if let Some((_, h)) = bvh.nearest(surfaces, &ray, T_MIN, &mut rs) {
                *slot = Some(h);
                hit += 1;
            }
        }
        let done = rows_done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
        progress(f64::from(done) / f64::from(view.height));
        (rs, hit)
    });
    let (rs, hit) = per_row
        .iter()
        .fold((RayStats::default(), 0u64), |(a, h), (r, k)| {
            (
                RayStats {
                    box_tests: a.box_tests + r.box_tests,
                    tests: a.tests + r.tests,
                },
                h + k,
            )
        });
    stats.add("faces", bvh.items.len() as u64 + bvh.planes.len() as u64);
    stats.add("hierarchy nodes", bvh.nodes.len() as u64);
    stats.add("rays cast", u64::from(view.width) * u64::from(view.height));
    stats.add("box tests", rs.box_tests);
    stats.add("intersection tests", rs.tests);
    stats.add("pixels hit", hit);
    out
}
