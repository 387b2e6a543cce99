//! The hierarchy's boxes: axis-aligned boxes, the flattened inner nodes that hold two
//! children's boxes in f32 rounded outwards, the slab test of both at once, and the fixed
//! traversal stack.

use super::build::SAH_DEPTH;
use crate::math::{vec3, Vec3};
use crate::scene::camera::Ray;

/// An axis-aligned box.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aabb {
    /// The low corner.
    pub lo: Vec3,
    /// The high corner.
    pub hi: Vec3,
}

impl Aabb {
    /// The box of nothing (adding a point to it gives that point).
    pub const EMPTY: Aabb = Aabb {
        lo: vec3(f64::INFINITY, f64::INFINITY, f64::INFINITY),
        hi: vec3(f64::NEG_INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY),
    };

    /// The box grown to hold `p`.
    #[inline]
    pub fn grow(self, p: Vec3) -> Aabb {
        self.union(Aabb { lo: p, hi: p })
    }

    /// The box holding both (either may be [`Aabb::EMPTY`]).
    #[inline]
    pub fn union(self, o: Aabb) -> Aabb {
        // Plain comparisons (the coordinates are never NaN): one instruction each.
        let min = |a: f64, b: f64| if a < b { a } else { b };
        let max = |a: f64, b: f64| if a > b { a } else { b };
        Aabb {
            lo: vec3(
                min(self.lo.x, o.lo.x),
                min(self.lo.y, o.lo.y),
                min(self.lo.z, o.lo.z),
            ),
            hi: vec3(
                max(self.hi.x, o.hi.x),
                max(self.hi.y, o.hi.y),
                max(self.hi.z, o.hi.z),
            ),
        }
    }

    /// Half the surface area (0 for an empty box), the heuristic's measure.
    pub(super) fn half_area(&self) -> f64 {
        let e = self.hi - self.lo;
        if e.x < 0.0 || e.y < 0.0 || e.z < 0.0 {
            return 0.0;
        }
        e.x * e.y + e.y * e.z + e.z * e.x
    }

    /// The slab test: where the ray from `o` with inverse direction `inv` enters the box, if it
    /// does before `t_max` (and after 0).
    #[inline]
    pub fn entry(&self, o: Vec3, inv: Vec3, t_max: f64) -> Option<f64> {
        let (mut t0, mut t1) = (0.0f64, t_max);
        for (lo, hi, o, inv) in [
            (self.lo.x, self.hi.x, o.x, inv.x),
            (self.lo.y, self.hi.y, o.y, inv.y),
            (self.lo.z, self.hi.z, o.z, inv.z),
        ] {
            let (a, b) = ((lo - o) * inv, (hi - o) * inv);
            let (a, b) = if a <= b {
                (a, b)
            } else if a > b {
                (b, a)
            } else {
                // NaN: 0 · ∞, a ray lying in one of the slab's planes, so within the slab.
                continue;
            };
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

/// A reference to a subtree: an inner node (`count` 0) or a leaf's run of primitives.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) struct Child {
    /// Inner: the node's index; leaf: its first primitive.
    pub(super) index: u32,
    /// Leaf: how many primitives (> 0); inner: 0.
    pub(super) count: u32,
}

/// An inner node of the flattened hierarchy: the boxes of its two children, side by side so that
/// one pass of the slab test does both (two f64 lanes), and where they are. The boxes are stored
/// in f32 rounded outwards — each holds its f64 box, so no hit is lost, and a node fits one
/// 64-byte cache line — and tested in f64.
#[derive(Clone, Copy, Debug)]
#[repr(C, align(64))]
pub(super) struct Node {
    /// `bounds[0]` the low corners, `bounds[1]` the high ones: `[side][axis][child]`.
    bounds: [[[f32; 2]; 3]; 2],
    pub(super) child: [Child; 2],
}

/// The next f32 above `f` (a finite one, or −∞; the project's Rust 1.85 has no
/// `f32::next_up`).
fn next_up(f: f32) -> f32 {
    if f == f32::NEG_INFINITY {
        return f32::MIN;
    }
    if f == 0.0 {
        return f32::from_bits(1);
    }
    let bits = f.to_bits();
    f32::from_bits(if f > 0.0 { bits + 1 } else { bits - 1 })
}

/// The largest f32 at most `x` (−∞ below f32's range).
pub(crate) fn round_down(x: f64) -> f32 {
    let f = x as f32;
    if f64::from(f) > x {
        -next_up(-f)
    } else {
        f
    }
}

/// The smallest f32 at least `x` (+∞ above f32's range).
pub(crate) fn round_up(x: f64) -> f32 {
    let f = x as f32;
    if f64::from(f) < x {
        next_up(f)
    } else {
        f
    }
}

impl Node {
    pub(super) const EMPTY: Node = Node {
        bounds: [[[0.0; 2]; 3]; 2],
        child: [Child { index: 0, count: 0 }; 2],
    };

    pub(super) fn new(b: [Aabb; 2], child: [Child; 2]) -> Node {
        let lo = |k: usize| {
            [
                round_down(b[k].lo.x),
                round_down(b[k].lo.y),
                round_down(b[k].lo.z),
            ]
        };
        let hi = |k: usize| {
            [
                round_up(b[k].hi.x),
                round_up(b[k].hi.y),
                round_up(b[k].hi.z),
            ]
        };
        let (l, h) = ([lo(0), lo(1)], [hi(0), hi(1)]);
        Node {
            bounds: [
                [[l[0][0], l[1][0]], [l[0][1], l[1][1]], [l[0][2], l[1][2]]],
                [[h[0][0], h[1][0]], [h[0][1], h[1][1]], [h[0][2], h[1][2]]],
            ],
            child,
        }
    }

    pub(super) fn child_box(&self, k: usize) -> Aabb {
        let [lo, hi] = self.bounds.map(|side| {
            vec3(
                f64::from(side[0][k]),
                f64::from(side[1][k]),
                f64::from(side[2][k]),
            )
        });
        Aabb { lo, hi }
    }

    /// The slab test of both children against the ray: where each is entered, if it is
    /// within [0, `t_max`].
    #[inline(always)]
    pub(super) fn entries(&self, r: &RayData, t_max: f64) -> [f64; 2] {
        let mut t0 = [0.0f64; 2];
        let mut t1 = [t_max; 2];
        for axis in 0..3 {
            let (o, inv) = (r.origin[axis], r.inv[axis]);
            let near = &self.bounds[r.sign[axis]][axis];
            let far = &self.bounds[1 - r.sign[axis]][axis];
            for k in 0..2 {
                let a = (f64::from(near[k]) - o) * inv;
                let b = (f64::from(far[k]) - o) * inv;
                // Written so that NaN (0 · ∞: a ray in one of the slab's planes, so within
                // the slab) keeps the bounds.
                t0[k] = if a > t0[k] { a } else { t0[k] };
                t1[k] = if b < t1[k] { b } else { t1[k] };
            }
        }
        [0, 1].map(|k| if t0[k] <= t1[k] { t0[k] } else { f64::INFINITY })
    }
}

/// A ray prepared for the slab tests: the inverse direction and which side of each slab it
/// meets first.
pub(super) struct RayData {
    origin: [f64; 3],
    pub(super) inv: [f64; 3],
    sign: [usize; 3],
}

impl RayData {
    #[inline(always)]
    pub(super) fn new(ray: &Ray) -> RayData {
        let inv = [1.0 / ray.dir.x, 1.0 / ray.dir.y, 1.0 / ray.dir.z];
        RayData {
            origin: [ray.origin.x, ray.origin.y, ray.origin.z],
            inv,
            sign: inv.map(|i| usize::from(i < 0.0)),
        }
    }
}

/// A traversal stack of [`STACK`] entries that is not cleared when made (a zeroed array would
/// cost a memset of over a kilobyte per ray).
pub(super) struct Stack<T: Copy> {
    items: [std::mem::MaybeUninit<T>; STACK],
    len: usize,
}

impl<T: Copy> Stack<T> {
    #[inline(always)]
    pub(super) fn new() -> Stack<T> {
        Stack {
            items: [const { std::mem::MaybeUninit::uninit() }; STACK],
            len: 0,
        }
    }

    /// Pushes `x`; the hierarchy's depth bound keeps the stack from filling (the index check
    /// would stop it otherwise).
    #[inline(always)]
    pub(super) fn push(&mut self, x: T) {
        self.items[self.len].write(x);
        self.len += 1;
    }

    #[inline(always)]
    pub(super) fn pop(&mut self) -> Option<T> {
        if self.len == 0 {
            return None;
        }
        self.len -= 1;
        // SAFETY: entries below `len` were written by `push`, and `len` only shrinks here.
        Some(unsafe { self.items[self.len].assume_init() })
    }
}

/// The traversal stack: enough for [`SAH_DEPTH`] plus 32 median levels.
pub(super) const STACK: usize = SAH_DEPTH + 40;
