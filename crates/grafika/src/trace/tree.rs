//! The ray tree of one pixel (slide 401's figure): which ray spawned which, where each ended,
//! and the shadow rays towards the lights, recorded while the tracer computes the pixel.

use super::{RayCounts, RayKind, Record, Tracer};
use crate::math::Vec3;
use crate::scene::camera::{Ray, View};

/// One traced ray of the tree.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RayNode {
    /// Why it was cast.
    pub kind: RayKind,
    /// Its level (the camera ray: 1).
    pub level: u32,
    /// The ray.
    pub ray: Ray,
    /// Where it hit (`None`: nothing, it sees the background).
    pub end: Option<Vec3>,
    /// The ray that spawned it (`None` for the camera ray).
    pub parent: Option<usize>,
    /// The colour it brought back.
    pub color: Vec3,
}

/// A shadow ray of the tree.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShadowRay {
    /// The ray at whose hit it starts.
    pub parent: usize,
    /// Where it starts.
    pub from: Vec3,
    /// The light it goes to.
    pub light: usize,
    /// The fraction of the light that got through.
    pub transmitted: f64,
}

/// The rays behind one pixel, in the order they were cast.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RayTree {
    /// The traced rays; the first is the camera ray.
    pub rays: Vec<RayNode>,
    /// The shadow rays.
    pub shadows: Vec<ShadowRay>,
    open: Vec<usize>,
}

impl Record for RayTree {
    fn enter(&mut self, kind: RayKind, ray: &Ray, level: u32) {
        self.rays.push(RayNode {
            kind,
            level,
            ray: *ray,
            end: None,
            parent: self.open.last().copied(),
            color: Vec3::default(),
        });
        self.open.push(self.rays.len() - 1);
    }

    fn hit(&mut self, at: Option<Vec3>) {
        if let Some(&k) = self.open.last() {
            self.rays[k].end = at;
        }
    }

    fn shadow(&mut self, from: Vec3, light: usize, s: f64) {
        if let Some(&parent) = self.open.last() {
            self.shadows.push(ShadowRay {
                parent,
                from,
                light,
                transmitted: s,
            });
        }
    }

    fn leave(&mut self, color: Vec3) {
        if let Some(k) = self.open.pop() {
            self.rays[k].color = color;
        }
    }
}

/// Traces pixel (i, j) of `view` (row 0 at the top) through its centre, recording its tree;
/// returns the pixel's colour too (the same as the picture's).
pub fn ray_tree(tracer: &Tracer, view: &View, i: u32, j: u32) -> (Vec3, RayTree) {
    let mut tree = RayTree::default();
    let mut counts = RayCounts::default();
    let c = tracer.trace(&view.ray(i, j), RayKind::Camera, 1, &mut counts, &mut tree);
    (c, tree)
}
