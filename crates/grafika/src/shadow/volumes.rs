//! Shadow volumes (Crow; slides 396–397): the region an object keeps the light from, bounded
//! by polygons, and a pixel in shadow when the point seen there lies inside such a region —
//! found by counting, along the ray from the eye, the volume faces passed, as the stencil
//! buffer does.
//!
//! **The volumes.** For a closed mesh, the triangles turned away from the light make the
//! volume's near cap; its **silhouette edges** (edges between a triangle turned away and one
//! turned towards the light) are extruded away from the light into quads; the cap pushed far
//! out along the rays from the light closes it (a capped volume). The lit side then lies
//! outside its own volume and never shadows itself. Every other facet (an open mesh's
//! triangle, a polygon, a sphere's facet turned away) gets a volume of its own, its edges
//! all silhouette edges. Infinite planes cast none ([`super::cast`]). Every face is oriented
//! with its normal out of its volume, so a ray entering a volume crosses a face turned
//! towards it.
//!
//! The far cap lies at distance R from the light, R twice the farthest visible point or
//! vertex — more where a polygon spans a wide angle from the light, so that even the flat
//! middle of a far face stays beyond every visible point (R / cos of half that angle).
//!
//! **The counting** (one counter per pixel and light, the stencil buffer):
//! - **z-pass**: each volume face nearer than the visible point adds 1 if it faces the eye
//!   and takes 1 away if it does not; the point is in shadow when the count is not 0. Right
//!   when the eye is outside every volume;
//! - **z-fail** (Carmack's reverse): each face beyond the visible point (or through it) adds 1
//!   if it faces away from the eye and takes 1 if it faces it — the same count from the far
//!   side, which needs the caps but not the eye outside. Used for a light whose volumes hold
//!   the eye (found by counting the faces crossed by a ray from the eye to beyond the far
//!   caps), and always for an orthographic camera, whose rays come from infinitely far.

use super::cast::is_closed;
use crate::math::Vec3;
use crate::scene::shade::SurfacePoint;
use crate::scene::tessellate::Facet;
use crate::scene::{newell_normal, Scene, Shape, Surface};
use crate::visible::{for_each_span, Stats, Visibility};

/// The counting rule.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Counting {
    /// z-pass where the eye is outside every volume, z-fail where it is not.
    Auto,
    /// Always z-pass (wrong where the eye is in shadow).
    ZPass,
    /// Always z-fail.
    ZFail,
}

/// The faces of the shadow volumes of every caster from `light`, each with its normal out of
/// its volume, the far caps at distance `base` from the light (or more, see the module
/// doc); also how many silhouette edges were extruded.
pub fn faces(
    surfaces: &[Surface],
    facets: &[Facet],
    light: Vec3,
    base: f64,
) -> (Vec<Vec<Vec3>>, u64) {
    let mut out = Vec::new();
    let mut silhouette = 0u64;
    let closed: Vec<bool> = surfaces.iter().map(is_closed).collect();
    // Each closed mesh: its away triangles and their silhouette.
    for (k, s) in surfaces.iter().enumerate() {
        let Shape::Mesh(m) = &s.shape else { continue };
        if !closed[k] {
            continue;
        }
        let away: Vec<usize> = (0..m.triangles.len())
            .filter(|&t| {
                m.face_normals[t].dot(m.positions[m.triangles[t][0] as usize] - light) > 0.0
            })
            .collect();
        let corners: Vec<Vec<Vec3>> = away
            .iter()
            .map(|&t| {
                m.triangles[t]
                    .iter()
                    .map(|&v| m.positions[v as usize])
                    .collect()
            })
            .collect();
        let Some(r) = reach(light, &corners, base) else {
            continue;
        };
        let directed: std::collections::HashSet<(u32, u32)> = away
            .iter()
            .flat_map(|&t| {
                let [a, b, c] = m.triangles[t];
                [(a, b), (b, c), (c, a)]
            })
            .collect();
        let far = |p: Vec3| light + (p - light) * (r / (p - light).length());
        for (&t, cap) in away.iter().zip(&corners) {
            let [a, b, c] = m.triangles[t];
            for (u, v) in [(a, b), (b, c), (c, a)] {
                if !directed.contains(&(v, u)) {
                    silhouette += 1;
                    let (pu, pv) = (m.positions[u as usize], m.positions[v as usize]);
                    out.push(vec![pu, pv, far(pv), far(pu)]);
                }
            }
            out.push(cap.iter().rev().copied().collect());
            out.push(cap.iter().map(|&p| far(p)).collect());
        }
    }
    // Every other facet on its own.
    for f in facets {
        let s = &surfaces[f.surface as usize];
        if closed[f.surface as usize] || matches!(s.shape, Shape::Plane { .. }) {
            continue;
        }
        let n = f.outward.unwrap_or_else(|| newell_normal(&f.vertices));
        let side = n.dot(f.vertices[0] - light);
        let size = f
            .vertices
            .iter()
            .map(|&p| (p - light).length())
            .fold(0.0, f64::max);
        if f.outward.is_some() && side <= 0.0 || side.abs() <= 1e-12 * size * n.length() {
            continue; // a sphere's facet towards the light, or a facet seen edge-on
        }
        // Turned away from the light.
        let cap: Vec<Vec3> = if side > 0.0 {
            f.vertices.clone()
        } else {
            f.vertices.iter().rev().copied().collect()
        };
        let Some(r) = reach(light, std::slice::from_ref(&cap), base) else {
            continue;
        };
        let far = |p: Vec3| light + (p - light) * (r / (p - light).length());
        let m = cap.len();
        for i in 0..m {
            let (pu, pv) = (cap[i], cap[(i + 1) % m]);
            out.push(vec![pu, pv, far(pv), far(pu)]);
        }
        silhouette += m as u64;
        out.push(cap.iter().rev().copied().collect());
        out.push(cap.iter().map(|&p| far(p)).collect());
    }
    (out, silhouette)
}

/// The far caps' distance from the light for a volume whose near cap is `polygons`: `base`
/// over the cosine of half the widest angle a polygon spans from the light (at least 1/20);
/// `None` when the light touches a polygon.
fn reach(light: Vec3, polygons: &[Vec<Vec3>], base: f64) -> Option<f64> {
    let mut cos_min: f64 = 1.0;
    for p in polygons {
        let dirs: Vec<Vec3> = p.iter().filter_map(|&q| (q - light).normalized()).collect();
        if dirs.len() < p.len() {
            return None;
        }
        for (i, a) in dirs.iter().enumerate() {
            for b in &dirs[i + 1..] {
                cos_min = cos_min.min(a.dot(*b));
            }
        }
    }
    // cos(θ/2) = √((1 + cos θ)/2).
    let half = ((1.0 + cos_min.clamp(-1.0, 1.0)) / 2.0).sqrt();
    Some(base / half.max(0.05))
}

/// How many volumes hold `p`: the faces a ray from `p` (in a direction unlikely to graze an
/// edge) leaves by, less those it enters by; the far caps close every volume.
fn inside_count(p: Vec3, faces: &[Vec<Vec3>]) -> i64 {
    let dir = Vec3 {
        x: 0.312_453,
        y: 0.813_275,
        z: -0.490_917,
    }
    .normalized()
    .expect("not zero");
    let mut count = 0i64;
    for f in faces {
        let n = newell_normal(f);
        let denom = n.dot(dir);
        if denom == 0.0 {
            continue;
        }
        let t = n.dot(f[0] - p) / denom;
        if t.is_nan() || t <= 0.0 {
            continue;
        }
        let x = p + dir * t;
        // Inside the convex face: on the inner side of every edge.
        let m = f.len();
        let inside = (0..m).all(|i| {
            let (a, b) = (f[i], f[(i + 1) % m]);
            n.dot((b - a).cross(x - a)) >= 0.0
        });
        if inside {
            count += if denom > 0.0 { 1 } else { -1 };
        }
    }
    count
}

/// Per pixel (row 0 at the top) and light, whether the point seen there is inside a shadow
/// volume. `points` are the visible points, pixel by pixel ([`super::points`]).
pub fn shadowed(
    scene: &Scene,
    surfaces: &[Surface],
    visibility: &Visibility,
    points: &[Option<SurfacePoint>],
    counting: Counting,
    stats: &mut Stats,
) -> Vec<bool> {
    let w = visibility.width as usize;
    let lights = scene.lights.len();
    let mut dark = vec![false; points.len() * lights];
    let super::cast::Setting {
        view,
        facets,
        projector,
        scale,
    } = super::cast::Setting::new(scene, surfaces, visibility);
    // The depth ζ of each visible point, as the projector computes it for the faces.
    let zeta: Vec<f64> = points
        .iter()
        .map(|p| match p {
            Some(p) => {
                let z = view.to_eye(p.p).z;
                if view.perspective {
                    -1.0 / z
                } else {
                    z
                }
            }
            None => f64::NAN,
        })
        .collect();
    let mut counter = vec![0i32; points.len()];
    for (l, light) in scene.lights.iter().enumerate() {
        let light = light.position;
        let far = points
            .iter()
            .flatten()
            .map(|p| (p.p - light).length())
            .chain(
                facets
                    .iter()
                    .filter(|f| !matches!(surfaces[f.surface as usize].shape, Shape::Plane { .. }))
                    .flat_map(|f| f.vertices.iter().map(|&v| (v - light).length())),
            )
            .filter(|d| d.is_finite())
            .fold(scale, f64::max);
        let (faces, silhouette) = faces(surfaces, &facets, light, 2.0 * far);
        stats.add("volume faces", faces.len() as u64);
        stats.add("silhouette edges", silhouette);
        let z_fail = match counting {
            Counting::ZPass => false,
            Counting::ZFail => true,
            Counting::Auto => !view.perspective || inside_count(view.eye, &faces) != 0,
        };
        stats.add("z-fail lights", u64::from(z_fail));
        counter.iter_mut().for_each(|c| *c = 0);
        for f in faces {
            let n = newell_normal(&f);
            let towards_eye = if view.perspective {
                n.dot(view.eye - f[0]) > 0.0
            } else {
                n.dot(view.f) < 0.0
            };
            let Some(sp) = projector.project(&Facet {
                vertices: f,
                surface: 0,
                face: 0,
                outward: None,
            }) else {
                continue;
            };
            let step = match (z_fail, towards_eye) {
                (false, true) | (true, false) => 1,
                _ => -1,
            };
            for_each_span(&sp, visibility.everywhere(), |row, first, last| {
                for c in first..=last {
                    let k = row * w + c;
                    let z = zeta[k];
                    if z.is_nan() {
                        continue;
                    }
                    let at = sp.depth_at(c as f64 + 0.5, row as f64 + 0.5);
                    let tol = 1e-7 * z.abs() + if view.perspective { 0.0 } else { 1e-9 * scale };
                    // z-pass counts the faces strictly in front; z-fail the rest.
                    if (at < z - tol) != z_fail {
                        counter[k] += step;
                    }
                }
            });
        }
        for (k, &c) in counter.iter().enumerate() {
            dark[k * lights + l] = c != 0;
        }
    }
    dark
}
