//! Reproducible random scenes for measuring and comparing the renderers: `n` flat-coloured
//! triangles in a box in front of the camera, each about `1/√n` of the box across, so the
//! picture's depth complexity stays about the same at every `n` and only the polygon count
//! grows. A seed chooses the scene; the same seed gives the same scene everywhere.

use super::camera::{Camera, Projection};
use super::{ImageSpec, Material, Object, ObjectKind, RenderSettings, Scene};
use crate::math::vec3;

/// A 64-bit LCG (Knuth's MMIX constants), top 53 bits as a number in [0, 1).
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / 9007199254740992.0
    }
}

/// `n` random triangles (see the module doc), `colors` distinct materials, seen from
/// (0, 0, 6) towards the origin with a 50° field of view, lit by ambient light only (each
/// triangle shows its material's colour), for a `width × height` picture.
pub fn triangles(n: usize, colors: usize, seed: u64, width: u32, height: u32) -> Scene {
    let mut r = Lcg(seed ^ 0x9E37_79B9_7F4A_7C15);
    let colors = colors.max(1);
    let size = 3.0 / (n.max(1) as f64).sqrt();
    let objects = (0..n)
        .map(|k| {
            let c = vec3(
                (r.next() - 0.5) * 4.0,
                (r.next() - 0.5) * 3.0,
                (r.next() - 0.5) * 3.0,
            );
            let mut corner =
                || c + vec3(r.next() - 0.5, r.next() - 0.5, r.next() - 0.5) * (2.0 * size);
            let vertices = vec![corner(), corner(), corner()];
            Object {
                name: None,
                kind: ObjectKind::Polygon {
                    vertices,
                    material: k % colors,
                },
            }
        })
        // Triangles without area would be refused by the reader; leave them out here too.
        .filter(|o| match &o.kind {
            ObjectKind::Polygon { vertices, .. } => super::parse::check_polygon(vertices).is_ok(),
            _ => true,
        })
        .collect();
    let materials = (0..colors)
        .map(|k| {
            let h = (k as u64 + 1).wrapping_mul(0x9E37_79B9_7F4A_7C15);
            let ch = |s: u32| 0.2 + 0.8 * ((h >> s) & 0xFF) as f64 / 255.0;
            (
                format!("m{k:04}"),
                Material {
                    color: vec3(ch(0), ch(8), ch(16)),
                    ka: 1.0,
                    kd: 0.0,
                    ks: 0.0,
                    shininess: 1.0,
                    kr: 0.0,
                    kt: 0.0,
                    ior: 1.0,
                },
            )
        })
        .collect();
    Scene {
        name: format!("{n} random triangles"),
        image: ImageSpec {
            width,
            height,
            samples_per_pixel: 1,
        },
        camera: Camera {
            eye: vec3(0.0, 0.0, 6.0),
            look_at: vec3(0.0, 0.0, 0.0),
            up: vec3(0.0, 1.0, 0.0),
            projection: Projection::Perspective { vfov_deg: 50.0 },
        },
        render: RenderSettings {
            ambient_light: vec3(1.0, 1.0, 1.0),
            ..RenderSettings::default()
        },
        lights: Vec::new(),
        materials,
        objects,
        base: Default::default(),
    }
}
