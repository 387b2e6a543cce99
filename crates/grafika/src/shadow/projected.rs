//! Blinn's projected shadows (slides 383–384): each object's shadow on a receiving plane is the
//! object projected onto that plane from the light.
//!
//! For a point light L and the plane n·x + d = 0, a point P on the light's side and nearer the
//! plane than the light goes to the point where the ray from L through P meets the plane:
//! X = L + t·(P − L) with t = dist(L) / (dist(L) − dist(P)) — the shadow matrix's projection
//! (dist(L)·I − L·[n, d] in homogeneous coordinates). Each facet of every other object is first
//! clipped to the part of space where that holds (on the light's side of the plane, and below
//! the light), so no piece projects through infinity or behind the light.
//!
//! The shadow polygons are then scan-converted into the picture, and a pixel is darkened for a
//! light when the receiving plane is what is seen there and a shadow polygon covers it — once,
//! however many cover it: what the stencil buffer does in the OpenGL version (no
//! double-darkening, and no fight over depth, since the test is "this plane is seen here", not
//! a depth comparison). Shadows fall on the scene's planes only; infinite planes cast none. A
//! light on a plane (within 10⁻⁹ of the scene's size) casts none on it.

use super::cast::shadow_on_plane;
use crate::scene::{Scene, Shape, Surface};
use crate::visible::{for_each_span, Stats, Visibility};

/// Per pixel (row 0 at the top) and light, whether a projected shadow darkens it.
pub fn shadowed(
    scene: &Scene,
    surfaces: &[Surface],
    visibility: &Visibility,
    stats: &mut Stats,
) -> Vec<bool> {
    let (w, h) = (visibility.width, visibility.height);
    let lights = scene.lights.len();
    let mut dark = vec![false; w as usize * h as usize * lights];
    let super::cast::Setting {
        facets,
        projector,
        scale,
        ..
    } = super::cast::Setting::new(scene, surfaces, visibility);
    let area = visibility.everywhere();
    for (l, light) in scene.lights.iter().enumerate() {
        let light = light.position;
        for (k, receiver) in surfaces.iter().enumerate() {
            let Shape::Plane { point, normal, .. } = &receiver.shape else {
                continue;
            };
            if normal.dot(light - *point).abs() <= 1e-9 * scale {
                continue; // the light lies on the plane
            }
            for f in &facets {
                if matches!(surfaces[f.surface as usize].shape, Shape::Plane { .. }) {
                    continue;
                }
                let Some(on_plane) = shadow_on_plane(light, *normal, *point, &f.vertices, 0.0)
                else {
                    continue;
                };
                // Into the picture, clipped to the view.
                let Some(sp) = super::cast::on_screen(&projector, f, on_plane) else {
                    continue;
                };
                stats.add("shadow polygons", 1);
                for_each_span(&sp, area, |row, first, last| {
                    for c in first..=last {
                        let seen = visibility.at(c as u32, row as u32);
                        if seen.is_some_and(|hit| hit.surface as usize == k) {
                            dark[(row * w as usize + c) * lights + l] = true;
                        }
                    }
                });
            }
        }
    }
    dark
}
