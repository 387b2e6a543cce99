//! The format's local shading model (`docs/scene-format.md`, "Shading model"):
//!
//! `I = ka·C·Ia + Σ S·(kd·C·(N·L) + ks·max(0, R·V)^shininess)·Il`, with N the unit normal
//! turned towards the ray, L towards the light, V = −D, R = 2(N·L)N − L; a light counts only
//! where N·L > 1e-10; no fall-off, and the highlight is not tinted by C. Output: clamp to [0, 1]
//! and `floor(255·c + 0.5)`.

use super::camera::Ray;
use super::{Scene, Shape, Surface};
use crate::color::Rgba8;
use crate::math::Vec3;

/// The colour at the hit `t` of `ray` on face `face` of `surface`, with the shadow factor
/// `shadow(light index, P, N)` (1 for no shadows).
pub fn local(
    scene: &Scene,
    surface: &Surface,
    face: usize,
    ray: &Ray,
    t: f64,
    shadow: impl Fn(usize, Vec3, Vec3) -> f64,
) -> Vec3 {
    let p = ray.at(t);
    let mut n = surface.normal_at(p, face);
    if n.dot(ray.dir) > 0.0 {
        n = -n;
    }
    let m = scene.material(surface.material);
    let c = match &surface.shape {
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
        _ => m.color,
    };
    let v = -ray.dir;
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
        let s = shadow(k, p, n);
        if s == 0.0 {
            continue;
        }
        let r = n * (2.0 * nl) - l;
        let spec = if m.ks > 0.0 {
            m.ks * r.dot(v).max(0.0).powf(m.shininess)
        } else {
            0.0
        };
        let diffuse = c * (m.kd * nl);
        out = out
            + (diffuse
                + Vec3 {
                    x: spec,
                    y: spec,
                    z: spec,
                })
            .mul_elem(light.color)
                * s;
    }
    out
}

/// The colour with no shadows (S = 1): what every visible-surface algorithm shows.
pub fn unshadowed(scene: &Scene, surface: &Surface, face: usize, ray: &Ray, t: f64) -> Vec3 {
    local(scene, surface, face, ray, t, |_, _, _| 1.0)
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
