//! What the object-space shadow methods share: the facets that cast shadows, the shadow one
//! polygon casts on another's plane, and the light-sphere pre-filter (slides 385–389).
//!
//! - A **caster** is a facet of a finite surface ([`crate::scene::tessellate`]); infinite
//!   planes cast none (a point on the far side of a plane from the light is found in shadow by
//!   [`beyond_a_plane`] instead). Of a closed surface only the facets turned away from the
//!   light cast: a closed solid's shadow is that of its far side, and its lit side then never
//!   shadows itself.
//! - The **shadow polygon** of a caster on a plane is the part of it on the light's side of the
//!   plane and nearer to the plane than the light, projected from the light onto the plane:
//!   X = L + t·(P − L) with t = dist(L) / (dist(L) − dist(P)). Clipping first is what keeps a
//!   piece behind the light or beyond the plane from projecting through infinity. The
//!   scanline and two-pass methods keep only what is more than 10⁻⁶ of the scene's size off the
//!   plane: a caster coplanar with the receiver casts nothing on it, so the pieces of one face
//!   never shadow each other, and a solid standing on the ground casts nothing on the ground
//!   under its base (which it hides anyway).
//! - The **light-sphere pre-filter**: each polygon projected onto a sphere about the light is
//!   bounded by a cap (a cone from the light); two polygons whose caps do not meet cannot
//!   shadow one another, and the pair is dropped before any clipping.

use crate::error::Result;
use crate::math::Vec3;
use crate::scene::camera::View;
use crate::scene::tessellate::{self, Facet};
use crate::scene::{Scene, Shape, Surface};
use crate::visible::screen::{clip_to_half_space, Projector, ScreenPolygon};
use crate::visible::{for_each_span_within, Stats, Visibility};

/// What every object-space method starts from: the picture's view, the scene's facets for
/// it, their projector onto the picture, and the scene's size (the longest distance from the
/// eye to a finite surface).
pub struct Setting {
    /// The camera's view of the picture.
    pub view: View,
    /// The surfaces as convex polygons ([`crate::scene::tessellate`]).
    pub facets: Vec<Facet>,
    /// Puts polygons on the picture, clipped.
    pub projector: Projector,
    /// The scene's size.
    pub scale: f64,
}

impl Setting {
    /// The setting of `scene` seen as `visibility` was.
    pub fn new(scene: &Scene, surfaces: &[Surface], visibility: &Visibility) -> Setting {
        let view = scene.camera.view(visibility.width, visibility.height);
        let facets = tessellate::facets(surfaces, &view);
        let projector = Projector::new(&facets, &view);
        let scale = tessellate::scene_scale(surfaces, view.eye);
        Setting {
            view,
            facets,
            projector,
            scale,
        }
    }
}

/// A cone from the light bounding a polygon: its axis and the cosine and sine of its half
/// angle (cosine −1 when the polygon surrounds the light).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cone {
    axis: Vec3,
    cos: f64,
    sin: f64,
}

impl Cone {
    /// The cone from `light` around `points`.
    pub fn around(light: Vec3, points: &[Vec3]) -> Cone {
        let dirs: Vec<Vec3> = points
            .iter()
            .filter_map(|&p| (p - light).normalized())
            .collect();
        let whole = Cone {
            axis: Vec3::default(),
            cos: -1.0,
            sin: 0.0,
        };
        if dirs.len() < points.len() {
            return whole; // the light is on the polygon
        }
        let Some(axis) = dirs
            .iter()
            .fold(Vec3::default(), |s, &d| s + d)
            .normalized()
        else {
            return whole;
        };
        let cos = dirs.iter().map(|d| d.dot(axis)).fold(1.0f64, f64::min);
        // A polygon bounded by directions within 90° of the axis lies in the cone of its
        // vertices; one spread wider may also hold directions outside it, so it gets all.
        if cos <= 1e-3 {
            return whole;
        }
        // A little wider, against rounding.
        let cos = (cos - 1e-9).clamp(-1.0, 1.0);
        Cone {
            axis,
            cos,
            sin: (1.0 - cos * cos).sqrt(),
        }
    }

    /// Whether the two cones may share a direction.
    pub fn meets(&self, other: &Cone) -> bool {
        if self.cos <= -1.0 || other.cos <= -1.0 {
            return true;
        }
        // The angle between the axes against the sum of the half angles (each below 90°, so
        // the sum is below 180° and comparing cosines compares angles): cos(a + b).
        let cos_sum = self.cos * other.cos - self.sin * other.sin;
        self.axis.dot(other.axis) >= cos_sum
    }
}

/// The outward normal of `facet` when its surface is closed (a sphere, a closed mesh):
/// `closed[k]` says which surfaces are.
pub fn outward(surfaces: &[Surface], closed: &[bool], facet: &Facet) -> Option<Vec3> {
    facet
        .outward
        .or_else(|| match &surfaces[facet.surface as usize].shape {
            Shape::Mesh(m) if closed[facet.surface as usize] => {
                Some(m.face_normals[facet.face as usize])
            }
            _ => None,
        })
}

/// Whether a surface is a closed mesh: every edge shared by exactly two triangles.
pub fn is_closed(s: &Surface) -> bool {
    let Shape::Mesh(m) = &s.shape else {
        return false;
    };
    let mut count: std::collections::HashMap<(u32, u32), u32> = std::collections::HashMap::new();
    for t in &m.triangles {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            *count.entry((a.min(b), a.max(b))).or_default() += 1;
        }
    }
    !count.is_empty() && count.values().all(|&c| c == 2)
}

/// The facets that cast shadows from `light`, each with its cone from the light.
pub fn casters(surfaces: &[Surface], facets: &[Facet], light: Vec3) -> Vec<(usize, Cone)> {
    let closed: Vec<bool> = surfaces.iter().map(is_closed).collect();
    facets
        .iter()
        .enumerate()
        .filter(|(_, f)| !matches!(surfaces[f.surface as usize].shape, Shape::Plane { .. }))
        .filter(|(_, f)| {
            outward(surfaces, &closed, f).is_none_or(|n| n.dot(f.vertices[0] - light) >= 0.0)
        })
        .map(|(k, f)| (k, Cone::around(light, &f.vertices)))
        .collect()
}

/// The shadow `poly` casts from `light` on the plane through `o` with unit normal `n`: the part
/// of it on the light's side, more than `gap` off the plane and nearer to it than the light,
/// projected from the light onto the plane. `None` when nothing is left, or the light is
/// within `gap` of the plane.
pub fn shadow_on_plane(
    light: Vec3,
    n: Vec3,
    o: Vec3,
    poly: &[Vec3],
    gap: f64,
) -> Option<Vec<Vec3>> {
    let dist = |p: Vec3| n.dot(p - o);
    let dl = dist(light);
    if dl.abs() <= gap || dl.is_nan() {
        return None;
    }
    let side = dl.signum();
    let (m, at) = (n * side, side * n.dot(o));
    // Quick reject: every vertex on the plane or beyond it.
    if poly.iter().all(|&p| side * dist(p) <= gap) {
        return None;
    }
    let kept = clip_to_half_space(poly, m, -at - gap);
    let kept = clip_to_half_space(&kept, -m, at + dl.abs() * (1.0 - 1e-6));
    if kept.len() < 3 {
        return None;
    }
    let out: Vec<Vec3> = kept
        .iter()
        .map(|&p| light + (p - light) * (dl / (dl - dist(p))))
        .collect();
    out.iter().all(|p| p.is_finite()).then_some(out)
}

/// The scene's infinite planes, as (point, normal).
pub fn planes(surfaces: &[Surface]) -> Vec<(Vec3, Vec3)> {
    surfaces
        .iter()
        .filter_map(|s| match &s.shape {
            Shape::Plane { point, normal, .. } => Some((*point, *normal)),
            _ => None,
        })
        .collect()
}

/// Whether `p` and `light` lie on opposite sides of one of the `planes` (by more than `gap`):
/// then the plane blocks the light.
pub fn beyond_a_plane(planes: &[(Vec3, Vec3)], p: Vec3, light: Vec3, gap: f64) -> bool {
    planes.iter().any(|&(point, normal)| {
        let (a, b) = (normal.dot(p - point), normal.dot(light - point));
        (a < -gap && b > gap) || (a > gap && b < -gap)
    })
}

/// For each facet that can receive light from `light` (every facet but those of closed surfaces
/// turned away from it, which are in their own attached shadow), calls
/// `receive(k, shadows)` with its index and the shadow polygons every caster whose cone meets
/// its own casts on its plane. Counts `shadow polygons` and `pairs culled by the light sphere`.
pub fn receivers(
    surfaces: &[Surface],
    facets: &[Facet],
    light: Vec3,
    gap: f64,
    stats: &mut Stats,
    mut receive: impl FnMut(usize, Vec<Vec<Vec3>>) -> Result<()>,
) -> Result<()> {
    let closed: Vec<bool> = surfaces.iter().map(is_closed).collect();
    let casters = casters(surfaces, facets, light);
    let (mut made, mut culled) = (0u64, 0u64);
    for (k, a) in facets.iter().enumerate() {
        if outward(surfaces, &closed, a).is_some_and(|n| n.dot(a.vertices[0] - light) >= 0.0) {
            continue;
        }
        let Some(n) = crate::scene::newell_normal(&a.vertices).normalized() else {
            continue;
        };
        let cone = Cone::around(light, &a.vertices);
        let mut shadows = Vec::new();
        for (b, cb) in &casters {
            if *b == k {
                continue;
            }
            if !cone.meets(cb) {
                culled += 1;
                continue;
            }
            if let Some(s) = shadow_on_plane(light, n, a.vertices[0], &facets[*b].vertices, gap) {
                shadows.push(s);
            }
        }
        made += shadows.len() as u64;
        receive(k, shadows)?;
    }
    stats.add("shadow polygons", made);
    stats.add("pairs culled by the light sphere", culled);
    Ok(())
}

/// How far outside a polygon's edges (in pixels) a pixel centre still counts as covered when a
/// shadow method asks which pixels a visible polygon (or a lit piece of it) owns: the
/// z-buffer snaps vertices to 1/256 pixel, so the pixels it gives a polygon can lie up to
/// 1/512 pixel outside the polygon's exact edges.
pub const OWNER_SLACK: f64 = 1.0 / 64.0;

/// Calls `run(row, first, last)` for each run of pixels inside the screen polygon `sp` (within
/// [`OWNER_SLACK`]) where its face is the one `visibility` sees.
pub fn visible_runs(
    sp: &ScreenPolygon,
    visibility: &Visibility,
    mut run: impl FnMut(usize, usize, usize),
) {
    let hit = sp.hit();
    for_each_span_within(
        sp,
        visibility.everywhere(),
        OWNER_SLACK,
        |row, first, last| {
            let mut start = None;
            for c in first..=last + 1 {
                let mine = c <= last && visibility.at(c as u32, row as u32) == Some(hit);
                match (mine, start) {
                    (true, None) => start = Some(c),
                    (false, Some(a)) => {
                        run(row, a, c - 1);
                        start = None;
                    }
                    _ => {}
                }
            }
        },
    );
}

/// The polygon `poly` (world coordinates) of facet `of` on the screen, clipped to the view.
pub fn on_screen(projector: &Projector, of: &Facet, poly: Vec<Vec3>) -> Option<ScreenPolygon> {
    projector.project(&Facet {
        vertices: poly,
        surface: of.surface,
        face: of.face,
        outward: None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::vec3;

    #[test]
    fn cones_bound_their_polygons_and_meet_only_when_they_may_overlap() {
        let l = vec3(0.0, 10.0, 0.0);
        let a = [
            vec3(0.0, 0.0, 0.0),
            vec3(1.0, 0.0, 0.0),
            vec3(0.0, 0.0, 1.0),
        ];
        let near = [
            vec3(0.5, 5.0, 0.2),
            vec3(0.7, 5.0, 0.2),
            vec3(0.5, 5.0, 0.4),
        ];
        let far = [
            vec3(8.0, 5.0, 0.0),
            vec3(9.0, 5.0, 0.0),
            vec3(8.0, 5.0, 1.0),
        ];
        let (ca, cn, cf) = (
            Cone::around(l, &a),
            Cone::around(l, &near),
            Cone::around(l, &far),
        );
        assert!(ca.meets(&cn) && cn.meets(&ca));
        assert!(!ca.meets(&cf) && !cf.meets(&ca));
        // A polygon about the light meets everything.
        let around = [
            vec3(-5.0, 10.0, -5.0),
            vec3(5.0, 10.0, -5.0),
            vec3(0.0, 10.0, 5.0),
        ];
        assert!(Cone::around(l, &around).meets(&cf));
    }

    #[test]
    fn a_shadow_polygon_is_the_projection_of_the_part_below_the_light() {
        let l = vec3(0.0, 4.0, 0.0);
        let up = vec3(0.0, 1.0, 0.0);
        let sq = [
            vec3(-1.0, 2.0, -1.0),
            vec3(1.0, 2.0, -1.0),
            vec3(1.0, 2.0, 1.0),
            vec3(-1.0, 2.0, 1.0),
        ];
        let s = shadow_on_plane(l, up, Vec3::default(), &sq, 0.0).unwrap();
        // Halfway between the light and the ground: twice as large.
        for (p, q) in s.iter().zip(&sq) {
            assert!((p.x - 2.0 * q.x).abs() < 1e-12 && p.y.abs() < 1e-12);
        }
        // Above the light, below the plane, on the plane: nothing.
        let above: Vec<Vec3> = sq.iter().map(|&p| p + vec3(0.0, 3.0, 0.0)).collect();
        assert!(shadow_on_plane(l, up, Vec3::default(), &above, 0.0).is_none());
        let below: Vec<Vec3> = sq.iter().map(|&p| p - vec3(0.0, 3.0, 0.0)).collect();
        assert!(shadow_on_plane(l, up, Vec3::default(), &below, 0.0).is_none());
        let on: Vec<Vec3> = sq.iter().map(|&p| p - vec3(0.0, 2.0, 0.0)).collect();
        assert!(shadow_on_plane(l, up, Vec3::default(), &on, 1e-9).is_none());
        // The light on the plane casts nothing on it.
        assert!(shadow_on_plane(vec3(0.0, 0.0, 0.0), up, Vec3::default(), &sq, 1e-9).is_none());
    }
}
