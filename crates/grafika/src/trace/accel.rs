//! What the tracer intersects, prepared once (slide 413: precompute what every ray would
//! otherwise recompute), in a bounding-volume hierarchy (slides 413–414).
//!
//! Every finite face of the scene becomes a [`Prim`]: a triangle as its corner and two edges
//! (for [`moller_trumbore`]), a sphere as its centre and squared radius, a polygon as its plane
//! and its vertices already projected onto the coordinate plane it is most parallel to, an
//! ellipsoid (a sphere under a non-uniform scale) as the inverse of its transform. Infinite
//! planes stay outside the hierarchy and every ray tests them.
//!
//! The hierarchy is built top-down with the surface-area heuristic over 16 bins per axis: a
//! node is split where `A_left·N_left + A_right·N_right` is least, and stays a leaf where that
//! costs more than testing its primitives. It is flattened depth-first (a node's first child
//! follows it, the second is named), with the primitives in leaf order. A nearest-hit search
//! visits the nearer child first and skips any node that starts beyond the best hit so far; a
//! shadow search ([`Accel::transmission`]) stops at the first opaque crossing.

use crate::math::{vec3, Mat4, Vec3};
use crate::scene::camera::Ray;
use crate::scene::intersect::{dominant_projection, even_odd, moller_trumbore, sphere_ts};
use crate::scene::{Shape, Surface};

mod boxes;
mod build;
pub use boxes::Aabb;
#[cfg(test)]
pub(crate) use boxes::{round_down, round_up};
use boxes::{Child, Node, RayData, Stack};
use build::{build, Item};

/// A prepared primitive and the face it stands for.
#[derive(Clone, Copy, Debug)]
pub struct Prim {
    /// Its geometry.
    pub kind: Kind,
    /// Index into the surfaces it was made from.
    pub surface: u32,
    /// The face of that surface (a mesh's triangle; 0 for the others).
    pub face: u32,
}

/// The prepared geometry of a [`Prim`].
#[derive(Clone, Copy, Debug)]
pub enum Kind {
    /// A triangle: a corner and the two edges from it.
    Triangle {
        /// The first corner.
        v0: Vec3,
        /// Second corner minus the first.
        e1: Vec3,
        /// Third corner minus the first.
        e2: Vec3,
    },
    /// A sphere in world coordinates.
    Sphere {
        /// The centre.
        center: Vec3,
        /// The radius.
        radius: f64,
    },
    /// A sphere under a transform: [`Accel`]'s ellipsoid `index`.
    Ellipsoid {
        /// Index into the accelerator's ellipsoids.
        index: u32,
    },
    /// A planar polygon: its plane `n·p = d` and [`Accel`]'s projected outline `index`.
    Polygon {
        /// The unit normal.
        n: Vec3,
        /// The plane's offset.
        d: f64,
        /// Index into the accelerator's outlines.
        index: u32,
    },
    /// An infinite plane `n·p = d`.
    Plane {
        /// The unit normal.
        n: Vec3,
        /// The plane's offset.
        d: f64,
    },
}

/// A sphere under a transform, tested in its own coordinates.
#[derive(Clone, Copy, Debug)]
struct Ellipsoid {
    to_local: Mat4,
    center: Vec3,
    radius: f64,
}

/// A polygon's outline projected onto its dominant coordinate plane.
#[derive(Clone, Debug)]
struct Outline {
    points: Vec<(f64, f64)>,
}

/// Counts of what a search did (the ray caster reports them); `()` counts nothing.
pub trait Tally {
    /// A box was tested.
    fn box_test(&mut self) {}
    /// A primitive was tested.
    fn prim_test(&mut self) {}
}

impl Tally for () {}

/// Boxes and primitives tested.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Counts {
    /// Boxes tested.
    pub box_tests: u64,
    /// Primitives tested.
    pub prim_tests: u64,
}

impl Tally for Counts {
    #[inline]
    fn box_test(&mut self) {
        self.box_tests += 1;
    }
    #[inline]
    fn prim_test(&mut self) {
        self.prim_tests += 1;
    }
}

/// The primitives of a scene in their hierarchy.
#[derive(Clone, Debug)]
pub struct Accel {
    nodes: Vec<Node>,
    root: Child,
    root_bounds: Aabb,
    prims: Vec<Prim>,
    planes: Vec<Prim>,
    ellipsoids: Vec<Ellipsoid>,
    outlines: Vec<Outline>,
}

impl Accel {
    /// Prepares every face of `surfaces` and builds the hierarchy over the finite ones, on
    /// the pipeline's threads ([`crate::pipeline::threads`]).
    pub fn new(surfaces: &[Surface]) -> Accel {
        Accel::build(surfaces, crate::pipeline::threads() > 1)
    }

    /// [`Accel::new`], the top of the hierarchy built on two threads of the current rayon pool
    /// when `parallel` (the same hierarchy either way).
    pub fn build(surfaces: &[Surface], parallel: bool) -> Accel {
        let mut a = Accel {
            nodes: Vec::new(),
            root: Child { index: 0, count: 0 },
            root_bounds: Aabb::EMPTY,
            prims: Vec::new(),
            planes: Vec::new(),
            ellipsoids: Vec::new(),
            outlines: Vec::new(),
        };
        let faces: usize = surfaces.iter().map(Surface::faces).sum();
        let mut prims = Vec::with_capacity(faces);
        let mut items = Vec::with_capacity(faces);
        for (k, s) in surfaces.iter().enumerate() {
            let surface = k as u32;
            let mut push = |kind: Kind, face: u32, bounds: Aabb| {
                items.push(Item {
                    bounds,
                    prim: prims.len() as u32,
                });
                prims.push(Prim {
                    kind,
                    surface,
                    face,
                });
            };
            match &s.shape {
                Shape::Plane { point, normal, .. } => a.planes.push(Prim {
                    kind: Kind::Plane {
                        n: *normal,
                        d: normal.dot(*point),
                    },
                    surface,
                    face: 0,
                }),
                Shape::Sphere {
                    center,
                    radius,
                    to_world: None,
                } => {
                    let r = Vec3::splat(*radius);
                    push(
                        Kind::Sphere {
                            center: *center,
                            radius: *radius,
                        },
                        0,
                        Aabb {
                            lo: *center - r,
                            hi: *center + r,
                        },
                    );
                }
                Shape::Sphere {
                    center,
                    radius,
                    to_world: Some((m, inv)),
                } => {
                    let bounds = (0..8).fold(Aabb::EMPTY, |b, k| {
                        let c = vec3(
                            if k & 1 == 0 { -1.0 } else { 1.0 },
                            if k & 2 == 0 { -1.0 } else { 1.0 },
                            if k & 4 == 0 { -1.0 } else { 1.0 },
                        );
                        let p = *center + c * *radius;
                        b.grow(m.transform_point(p).unwrap_or(p))
                    });
                    let index = a.ellipsoids.len() as u32;
                    a.ellipsoids.push(Ellipsoid {
                        to_local: *inv,
                        center: *center,
                        radius: *radius,
                    });
                    push(Kind::Ellipsoid { index }, 0, bounds);
                }
                Shape::Polygon { vertices, normal } => {
                    let index = a.outlines.len() as u32;
                    a.outlines.push(Outline {
                        points: vertices
                            .iter()
                            .map(|&v| dominant_projection(v, *normal))
                            .collect(),
                    });
                    let bounds = vertices.iter().fold(Aabb::EMPTY, |b, &p| b.grow(p));
                    push(
                        Kind::Polygon {
                            n: *normal,
                            d: normal.dot(vertices[0]),
                            index,
                        },
                        0,
                        bounds,
                    );
                }
                Shape::Mesh(m) => {
                    for (f, t) in m.triangles.iter().enumerate() {
                        let [v0, v1, v2] = t.map(|v| m.positions[v as usize]);
                        push(
                            Kind::Triangle {
                                v0,
                                e1: v1 - v0,
                                e2: v2 - v0,
                            },
                            f as u32,
                            Aabb::EMPTY.grow(v0).grow(v1).grow(v2),
                        );
                    }
                }
            }
        }
        if !items.is_empty() {
            a.nodes.reserve(items.len() / 2);
            let bounds = items.iter().fold(Aabb::EMPTY, |b, it| b.union(it.bounds));
            (a.root_bounds, a.root) = build(
                &mut items,
                bounds,
                0,
                0,
                parallel && cfg!(feature = "parallel"),
                &mut a.nodes,
            );
        }
        a.prims = items.iter().map(|it| prims[it.prim as usize]).collect();
        a
    }

    /// The primitives in the hierarchy, in leaf order ([`Accel::nearest`]'s index).
    pub fn prims(&self) -> &[Prim] {
        &self.prims
    }

    /// The infinite planes ([`Accel::nearest`]'s index counts them after the primitives).
    pub fn planes(&self) -> &[Prim] {
        &self.planes
    }

    /// Primitive `index` of a hit.
    #[inline]
    pub fn prim(&self, index: u32) -> &Prim {
        let i = index as usize;
        if i < self.prims.len() {
            &self.prims[i]
        } else {
            &self.planes[i - self.prims.len()]
        }
    }

    /// How many boxes the hierarchy has (inner nodes and leaves).
    pub fn node_count(&self) -> usize {
        if self.prims.is_empty() {
            0
        } else {
            2 * self.nodes.len() + 1
        }
    }

    /// The bytes the prepared primitives and the hierarchy take.
    pub fn memory(&self) -> usize {
        use std::mem::size_of;
        self.nodes.capacity() * size_of::<Node>()
            + (self.prims.capacity() + self.planes.capacity()) * size_of::<Prim>()
            + self.ellipsoids.capacity() * size_of::<Ellipsoid>()
            + self
                .outlines
                .iter()
                .map(|o| size_of::<Outline>() + o.points.capacity() * 16)
                .sum::<usize>()
    }

    /// Every box of the hierarchy with its depth (the root is 0) and whether it is a leaf, for
    /// drawing the hierarchy.
    pub fn boxes(&self) -> Vec<(Aabb, usize, bool)> {
        let mut out = Vec::with_capacity(self.node_count());
        if self.prims.is_empty() {
            return out;
        }
        let mut stack = vec![(self.root_bounds, self.root, 0usize)];
        while let Some((b, c, depth)) = stack.pop() {
            out.push((b, depth, c.count > 0));
            if c.count == 0 {
                let node = &self.nodes[c.index as usize];
                for k in [1, 0] {
                    stack.push((node.child_box(k), node.child[k], depth + 1));
                }
            }
        }
        out
    }

    /// The nearest hit of `ray` with `t > t_min`: (t, primitive index for [`Accel::prim`]).
    #[inline]
    pub fn nearest(&self, ray: &Ray, t_min: f64, tally: &mut impl Tally) -> Option<(f64, u32)> {
        let mut best = None;
        let mut t_best = f64::INFINITY;
        for (k, p) in self.planes.iter().enumerate() {
            tally.prim_test();
            if let Some(t) = self.hit(p, ray, t_min, t_best) {
                t_best = t;
                best = Some((t, (self.prims.len() + k) as u32));
            }
        }
        if self.prims.is_empty() {
            return best;
        }
        let r = RayData::new(ray);
        tally.box_test();
        if self
            .root_bounds
            .entry(ray.origin, vec3(r.inv[0], r.inv[1], r.inv[2]), t_best)
            .is_none()
        {
            return best;
        }
        let mut stack = Stack::<(Child, f64)>::new();
        let mut current = self.root;
        loop {
            if current.count > 0 {
                let first = current.index as usize;
                for (k, p) in self.prims[first..first + current.count as usize]
                    .iter()
                    .enumerate()
                {
                    tally.prim_test();
                    if let Some(t) = self.hit(p, ray, t_min, t_best) {
                        t_best = t;
                        best = Some((t, (first + k) as u32));
                    }
                }
            } else {
                let node = &self.nodes[current.index as usize];
                tally.box_test();
                tally.box_test();
                let [ta, tb] = node.entries(&r, t_best);
                let (a, b) = (ta < f64::INFINITY, tb < f64::INFINITY);
                if a && b {
                    // The nearer first; the farther waits with where it starts.
                    let (near, far, t_far) = if ta <= tb {
                        (node.child[0], node.child[1], tb)
                    } else {
                        (node.child[1], node.child[0], ta)
                    };
                    stack.push((far, t_far));
                    current = near;
                    continue;
                } else if a {
                    current = node.child[0];
                    continue;
                } else if b {
                    current = node.child[1];
                    continue;
                }
            }
            // Next: the nearest waiting subtree that may still hold a nearer hit.
            loop {
                let Some((c, t)) = stack.pop() else {
                    return best;
                };
                if t <= t_best {
                    current = c;
                    break;
                }
            }
        }
    }

    /// The light that gets through along `ray` between `t_lo` and `t_hi`: the product of
    /// `kt(surface)` over every surface crossing in that open interval (a sphere crossed twice
    /// counts twice), 0 as soon as an opaque one (kt = 0) is met.
    pub fn transmission(
        &self,
        ray: &Ray,
        t_lo: f64,
        t_hi: f64,
        kt: &[f64],
        tally: &mut impl Tally,
    ) -> f64 {
        let mut s = 1.0;
        let mut cross = |p: &Prim| -> bool {
            let n = self.crossings(p, ray, t_lo, t_hi);
            if n > 0 {
                let k = kt[p.surface as usize];
                s *= k.powi(n as i32);
            }
            s != 0.0
        };
        for p in &self.planes {
            tally.prim_test();
            if !cross(p) {
                return 0.0;
            }
        }
        if self.prims.is_empty() {
            return s;
        }
        let r = RayData::new(ray);
        tally.box_test();
        if self
            .root_bounds
            .entry(ray.origin, vec3(r.inv[0], r.inv[1], r.inv[2]), t_hi)
            .is_none()
        {
            return s;
        }
        let mut stack = Stack::<Child>::new();
        let mut current = self.root;
        loop {
            if current.count > 0 {
                let first = current.index as usize;
                for p in &self.prims[first..first + current.count as usize] {
                    tally.prim_test();
                    if !cross(p) {
                        return 0.0;
                    }
                }
            } else {
                let node = &self.nodes[current.index as usize];
                tally.box_test();
                tally.box_test();
                let [ta, tb] = node.entries(&r, t_hi);
                let (a, b) = (ta < f64::INFINITY, tb < f64::INFINITY);
                if a {
                    if b {
                        stack.push(node.child[1]);
                    }
                    current = node.child[0];
                    continue;
                } else if b {
                    current = node.child[1];
                    continue;
                }
            }
            let Some(c) = stack.pop() else {
                return s;
            };
            current = c;
        }
    }

    /// The nearest hit of `ray` on `p` with `t_min < t < t_max`.
    #[inline]
    pub fn hit(&self, p: &Prim, ray: &Ray, t_min: f64, t_max: f64) -> Option<f64> {
        match p.kind {
            Kind::Triangle { v0, e1, e2 } => {
                moller_trumbore(ray.origin, ray.dir, v0, e1, e2, t_min, t_max).map(|h| h.0)
            }
            Kind::Sphere { center, radius } => {
                let (t0, t1) = sphere_ts(ray.origin, ray.dir, center, radius)?;
                first_between(t0, t1, t_min, t_max)
            }
            Kind::Ellipsoid { index } => {
                let (t0, t1) = self.ellipsoid_ts(index, ray)?;
                first_between(t0, t1, t_min, t_max)
            }
            Kind::Polygon { n, d, index } => {
                let t = plane_hit(n, d, ray)?;
                (t > t_min && t < t_max && self.inside(index, ray.at(t), n)).then_some(t)
            }
            Kind::Plane { n, d } => plane_hit(n, d, ray).filter(|&t| t > t_min && t < t_max),
        }
    }

    /// How many times `ray` crosses `p` with `t_lo < t < t_hi`.
    fn crossings(&self, p: &Prim, ray: &Ray, t_lo: f64, t_hi: f64) -> u32 {
        let within = |t: f64| u32::from(t > t_lo && t < t_hi);
        match p.kind {
            Kind::Sphere { center, radius } => sphere_ts(ray.origin, ray.dir, center, radius)
                .map_or(0, |(t0, t1)| within(t0) + within(t1)),
            Kind::Ellipsoid { index } => self
                .ellipsoid_ts(index, ray)
                .map_or(0, |(t0, t1)| within(t0) + within(t1)),
            _ => u32::from(self.hit(p, ray, t_lo, t_hi).is_some()),
        }
    }

    fn ellipsoid_ts(&self, index: u32, ray: &Ray) -> Option<(f64, f64)> {
        let e = &self.ellipsoids[index as usize];
        let o = e.to_local.transform_point(ray.origin)?;
        // With the direction not unit in the sphere's coordinates the parameters are still
        // the world ray's.
        let d = e.to_local.transform_direction(ray.dir);
        sphere_ts(o, d, e.center, e.radius)
    }

    /// The even-odd test of `p` against outline `index` (as
    /// [`crate::scene::intersect::inside_polygon`], with the projection made once).
    fn inside(&self, index: u32, p: Vec3, n: Vec3) -> bool {
        let points = &self.outlines[index as usize].points;
        even_odd(
            dominant_projection(p, n),
            points[points.len() - 1],
            points.iter().copied(),
        )
    }
}

#[inline]
fn first_between(t0: f64, t1: f64, t_min: f64, t_max: f64) -> Option<f64> {
    if t0 > t_min {
        (t0 < t_max).then_some(t0)
    } else {
        (t1 > t_min && t1 < t_max).then_some(t1)
    }
}

#[inline]
fn plane_hit(n: Vec3, d: f64, ray: &Ray) -> Option<f64> {
    let denom = n.dot(ray.dir);
    if denom == 0.0 {
        return None;
    }
    let t = (d - n.dot(ray.origin)) / denom;
    t.is_finite().then_some(t)
}
