//! Reproducible random scenes for measuring and comparing the renderers: `n` flat-coloured
//! triangles in a box in front of the camera, each about `1/√n` of the box across, so the
//! picture's depth complexity stays about the same at every `n` and only the polygon count
//! grows. A seed chooses the scene; the same seed gives the same scene everywhere.

use super::camera::{Camera, Projection};
use super::{ImageSpec, Material, Object, ObjectKind, RenderSettings, Scene};
use crate::math::{vec3, Vec3};

/// A 64-bit LCG (Knuth's MMIX constants), top 53 bits as a number in [0, 1).
pub(crate) struct Lcg(pub(crate) u64);

impl Lcg {
    pub(crate) fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / 9007199254740992.0
    }
}

/// `n` distinct colours, reproducibly spread over the RGB cube (each channel in [0.2, 1]).
pub fn palette(n: usize) -> Vec<Vec3> {
    (0..n)
        .map(|k| {
            let h = (k as u64 + 1).wrapping_mul(0x9E37_79B9_7F4A_7C15);
            let ch = |s: u32| 0.2 + 0.8 * ((h >> s) & 0xFF) as f64 / 255.0;
            vec3(ch(0), ch(8), ch(16))
        })
        .collect()
}

/// A scene of flat-coloured polygons: polygon k with vertices `polygons[k].0` in colour
/// `colors[polygons[k].1]`, lit by ambient light only (ka = 1, no lights: each shows its
/// colour), seen from (0, 0, 6) towards the origin with a 50° field of view, for a
/// `width × height` picture. Polygons the scene reader would refuse (no area, not planar) are
/// left out.
pub fn flat(polygons: Vec<(Vec<Vec3>, usize)>, colors: &[Vec3], width: u32, height: u32) -> Scene {
    let materials = colors
        .iter()
        .enumerate()
        .map(|(k, &color)| {
            (
                format!("m{k:04}"),
                Material {
                    color,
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
    let objects = polygons
        .into_iter()
        .filter(|(v, m)| *m < colors.len() && super::parse::check_polygon(v).is_ok())
        .map(|(vertices, material)| Object {
            name: None,
            kind: ObjectKind::Polygon { vertices, material },
        })
        .collect();
    Scene {
        name: "flat polygons".into(),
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
        animation: None,
    }
}

/// `n` random triangles (see the module doc) in `colors` distinct colours ([`palette`]), as
/// [`flat`] sets them up.
pub fn triangles(n: usize, colors: usize, seed: u64, width: u32, height: u32) -> Scene {
    let mut r = Lcg(seed ^ 0x9E37_79B9_7F4A_7C15);
    let colors = colors.max(1);
    let size = 3.0 / (n.max(1) as f64).sqrt();
    let polygons = (0..n)
        .map(|k| {
            let c = vec3(
                (r.next() - 0.5) * 4.0,
                (r.next() - 0.5) * 3.0,
                (r.next() - 0.5) * 3.0,
            );
            let mut corner =
                || c + vec3(r.next() - 0.5, r.next() - 0.5, r.next() - 0.5) * (2.0 * size);
            (vec![corner(), corner(), corner()], k % colors)
        })
        .collect();
    let mut scene = flat(polygons, &palette(colors), width, height);
    scene.name = format!("{n} random triangles");
    scene
}
