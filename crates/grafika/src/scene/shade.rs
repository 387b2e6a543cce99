//! The format's local shading model (`docs/scene-format.md`, "Shading model"):
//!
//! `I = ka·C·Ia + Σ S·(kd·C·(N·L) + ks·max(0, R·V)^shininess)·Il`, with N the unit normal
//! turned towards the ray, L towards the light, V = −D, R = 2(N·L)N − L; a light counts only
//! where N·L > 1e-10; no fall-off, and the highlight is not tinted by C. Output: clamp to [0, 1]
//! and `floor(255·c + 0.5)`.

use super::camera::Ray;
use super::{Material, Scene, Shape, Surface};
use crate::color::Rgba8;
use crate::math::Vec3;

/// What the model needs to know of a hit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfacePoint {
    /// The point P.
    pub p: Vec3,
    /// The unit normal N, turned to face the ray.
    pub n: Vec3,
    /// Whether the ray meets the surface from the side its own normal points to (a ray
    /// entering a sphere; `D·N_outward < 0`).
    pub entering: bool,
    /// C: the material's colour, or the checkerboard's there.
    pub color: Vec3,
}

/// The point at parameter `t` of `ray` on face `face` of `surface`, its normal and colour.
pub fn surface_point(
    scene: &Scene,
    surface: &Surface,
    face: usize,
    ray: &Ray,
    t: f64,
) -> SurfacePoint {
    let p = ray.at(t);
    let outward = surface.normal_at(p, face);
    let entering = outward.dot(ray.dir) < 0.0;
    let color = match &surface.shape {
        Shape::Plane {
            checker: Some((checker, to_local)),
            ..
        } => {
            let q = match to_local {
                Some(inv) => inv.transform_point(p).unwrap_or(p),
                None => p,
            };
            checker.color_at(q)
        }
        _ => scene.material(surface.material).color,
    };
    SurfacePoint {
        p,
        n: if outward.dot(ray.dir) > 0.0 {
            -outward
        } else {
            outward
        },
        entering,
        color,
    }
}

/// The local colour at `at` seen along `dir` on material `m`, with the shadow factor
/// `shadow(light index, P)` (asked only for the lights that face the point).
pub fn phong(
    scene: &Scene,
    m: &Material,
    at: &SurfacePoint,
    dir: Vec3,
    mut shadow: impl FnMut(usize, Vec3) -> f64,
) -> Vec3 {
    let (p, n, c) = (at.p, at.n, at.color);
    let v = -dir;
    let mut out = c.mul_elem(scene.render.ambient_light) * m.ka;
    for (k, light) in scene.lights.iter().enumerate() {
        let to_light = light.position - p;
        let Some(l) = to_light.normalized() else {
            continue;
        };
        let nl = n.dot(l);
        if nl <= 1e-10 {
            continue;
        }
        let s = shadow(k, p);
        if s == 0.0 {
            continue;
        }
        let spec = if m.ks > 0.0 {
            let r = n * (2.0 * nl) - l;
            m.ks * r.dot(v).max(0.0).powf(m.shininess)
        } else {
            0.0
        };
        let lit = c * (m.kd * nl) + Vec3::splat(spec);
        out = out + lit.mul_elem(light.color) * s;
    }
    out
}

/// The colour at the hit `t` of `ray` on face `face` of `surface`, with the shadow factor
/// `shadow(light index, P)` (1 for no shadows).
pub fn local(
    scene: &Scene,
    surface: &Surface,
    face: usize,
    ray: &Ray,
    t: f64,
    shadow: impl FnMut(usize, Vec3) -> f64,
) -> Vec3 {
    let at = surface_point(scene, surface, face, ray, t);
    phong(
        scene,
        scene.material(surface.material),
        &at,
        ray.dir,
        shadow,
    )
}

/// The colour with no shadows (S = 1): what every visible-surface algorithm shows.
pub fn unshadowed(scene: &Scene, surface: &Surface, face: usize, ray: &Ray, t: f64) -> Vec3 {
    local(scene, surface, face, ray, t, |_, _| 1.0)
}

/// A linear colour as the output stores it: clamped to [0, 1], `floor(255·c + 0.5)`, opaque.
pub fn to_rgba8(c: Vec3) -> Rgba8 {
    let q = |x: f64| {
        let x = if x.is_nan() { 0.0 } else { x.clamp(0.0, 1.0) };
        (255.0 * x + 0.5).floor() as u8
    };
    Rgba8 {
        r: q(c.x),
        g: q(c.y),
        b: q(c.z),
        a: 255,
    }
}
