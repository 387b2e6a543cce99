//! Rays against the scene's surfaces (slides 411–417): the sphere by the quadratic, planes by
//! the plane equation, polygons by their plane and then the inside test in the projection onto
//! the coordinate plane the polygon is most parallel to (drop the largest normal component, count
//! edge crossings of a half-line), mesh triangles the same way; [`moller_trumbore`] is the
//! faster triangle test the ray tracer uses for meshes.

use super::camera::Ray;
use super::{Shape, Surface};
use crate::math::{vec3, Vec3};

/// Camera and secondary rays keep hits with t above this (`docs/scene-format.md`).
pub const T_MIN: f64 = 1e-6;

/// Where a ray meets the plane through `point` with normal `n`: its parameter, if the ray is
/// not parallel to the plane.
#[inline]
pub fn plane_t(ray: &Ray, point: Vec3, n: Vec3) -> Option<f64> {
    let denom = n.dot(ray.dir);
    if denom == 0.0 {
        return None;
    }
    let t = (point - ray.origin).dot(n) / denom;
    t.is_finite().then_some(t)
}

/// The point `q` in the coordinate plane a polygon with normal `n` is most parallel to: `q`
/// without the coordinate of `n`'s largest component, the other two in cyclic order (so the
/// projection keeps the orientation seen from the side `n` points to).
#[inline]
pub fn dominant_projection(q: Vec3, n: Vec3) -> (f64, f64) {
    let (ax, ay, az) = (n.x.abs(), n.y.abs(), n.z.abs());
    if ax >= ay && ax >= az {
        (q.y, q.z)
    } else if ay >= az {
        (q.z, q.x)
    } else {
        (q.x, q.y)
    }
}

/// Whether `p`, on the plane of polygon `v` with normal `n`, lies inside it (even-odd rule in
/// the projection that drops `n`'s largest component).
pub fn inside_polygon(p: Vec3, v: &[Vec3], n: Vec3) -> bool {
    let proj = |q: Vec3| dominant_projection(q, n);
    even_odd(proj(p), proj(v[v.len() - 1]), v.iter().map(|&q| proj(q)))
}

/// The even-odd test of the point `p` against a closed outline in the plane: its points in
/// order, `last` the final one (where the first edge starts). A half-line from `p` towards +x
/// is crossed by the edges that straddle it (half-open in y) right of `p`.
#[inline]
pub fn even_odd(
    p: (f64, f64),
    last: (f64, f64),
    outline: impl IntoIterator<Item = (f64, f64)>,
) -> bool {
    let (px, py) = p;
    let mut inside = false;
    let mut a = last;
    for b in outline {
        if (a.1 > py) != (b.1 > py) {
            let x = a.0 + (py - a.1) * (b.0 - a.0) / (b.1 - a.1);
            if x > px {
                inside = !inside;
            }
        }
        a = b;
    }
    inside
}

/// Where a ray meets a triangle, if it does beyond `t_min`.
#[inline]
pub fn triangle_t(ray: &Ray, t: [Vec3; 3], n: Vec3, t_min: f64) -> Option<f64> {
    let s = plane_t(ray, t[0], n)?;
    (s > t_min && inside_polygon(ray.at(s), &t, n)).then_some(s)
}

/// Möller and Trumbore's ray–triangle test: where the ray from `origin` along `dir` meets the
/// triangle with corner `v0` and edges `e1 = v1 − v0`, `e2 = v2 − v0`, as (t, u, v) with the
/// point `v0 + u·e1 + v·e2`, if it does with `t_min < t < t_max`. It solves
/// `origin + t·dir = v0 + u·e1 + v·e2` by Cramer's rule with scalar triple products, so it
/// needs neither the plane nor a projection; a ray parallel to the triangle's plane (or a
/// degenerate triangle) misses.
#[inline]
pub fn moller_trumbore(
    origin: Vec3,
    dir: Vec3,
    v0: Vec3,
    e1: Vec3,
    e2: Vec3,
    t_min: f64,
    t_max: f64,
) -> Option<(f64, f64, f64)> {
    let p = dir.cross(e2);
    let det = e1.dot(p);
    if det == 0.0 || !det.is_finite() {
        return None;
    }
    let inv = 1.0 / det;
    let s = origin - v0;
    let u = s.dot(p) * inv;
    if !(0.0..=1.0).contains(&u) {
        return None;
    }
    let q = s.cross(e1);
    let v = dir.dot(q) * inv;
    if v < 0.0 || u + v > 1.0 {
        return None;
    }
    let t = e2.dot(q) * inv;
    (t > t_min && t < t_max).then_some((t, u, v))
}

/// The parameters where the ray from `origin` along `dir` (any length) enters and leaves the
/// sphere of `radius` about `center`, from the quadratic `|origin + t·dir − center|² = r²`
/// (its roots taken in the numerically stable way); `None` if it misses.
#[inline]
pub fn sphere_ts(origin: Vec3, dir: Vec3, center: Vec3, radius: f64) -> Option<(f64, f64)> {
    let oc = origin - center;
    let a = dir.dot(dir);
    let b = oc.dot(dir);
    let c = oc.dot(oc) - radius * radius;
    let disc = b * b - a * c;
    if disc < 0.0 {
        return None;
    }
    let s = disc.sqrt();
    // The numerically stable pair of roots.
    let q = if b > 0.0 { -b - s } else { -b + s };
    let (t0, t1) = if q == 0.0 {
        (-b / a, -b / a)
    } else {
        let (x, y) = (q / a, c / q);
        (x.min(y), x.max(y))
    };
    Some((t0, t1))
}

impl Surface {
    /// How many faces the surface has (a mesh's triangles; 1 for the others).
    pub fn faces(&self) -> usize {
        match &self.shape {
            Shape::Mesh(m) => m.triangles.len(),
            _ => 1,
        }
    }

    /// The nearest hit of `ray` on face `face` beyond `t_min`.
    pub fn intersect_face(&self, ray: &Ray, face: usize, t_min: f64) -> Option<f64> {
        match &self.shape {
            Shape::Sphere {
                center,
                radius,
                to_world,
            } => {
                let (o, d) = match to_world {
                    Some((_, inv)) => (
                        inv.transform_point(ray.origin).unwrap_or(ray.origin),
                        inv.transform_direction(ray.dir),
                    ),
                    None => (ray.origin, ray.dir),
                };
                // With `d` not unit the parameters are still the world ray's.
                let (t0, t1) = sphere_ts(o, d, *center, *radius)?;
                if t0 > t_min {
                    Some(t0)
                } else if t1 > t_min {
                    Some(t1)
                } else {
                    None
                }
            }
            Shape::Plane { point, normal, .. } => {
                plane_t(ray, *point, *normal).filter(|&t| t > t_min)
            }
            Shape::Polygon { vertices, normal } => plane_t(ray, vertices[0], *normal)
                .filter(|&t| t > t_min && inside_polygon(ray.at(t), vertices, *normal)),
            Shape::Mesh(m) => {
                let tri = m.triangles[face].map(|v| m.positions[v as usize]);
                triangle_t(ray, tri, m.face_normals[face], t_min)
            }
        }
    }

    /// The nearest hit of `ray` on the surface beyond `t_min`: (t, face). Tries every face of a
    /// mesh (the ray caster's hierarchy avoids that).
    pub fn intersect(&self, ray: &Ray, t_min: f64) -> Option<(f64, usize)> {
        (0..self.faces())
            .filter_map(|f| self.intersect_face(ray, f, t_min).map(|t| (t, f)))
            .min_by(|a, b| a.0.total_cmp(&b.0))
    }

    /// Where on face `face` the ray through a pixel meets it, for shading a pixel a polygon
    /// algorithm found the face visible at: the hit if there is one, else (the pixel lies on
    /// the face's edge, or on a tessellated sphere's silhouette) the face's plane, or the
    /// sphere point nearest the ray.
    pub fn locate(&self, ray: &Ray, face: usize) -> Option<f64> {
        if let Some(t) = self.intersect_face(ray, face, 0.0) {
            return Some(t);
        }
        match &self.shape {
            Shape::Sphere {
                center, to_world, ..
            } => {
                let c = match to_world {
                    Some((m, _)) => m.transform_point(*center).unwrap_or(*center),
                    None => *center,
                };
                Some((c - ray.origin).dot(ray.dir).max(0.0))
            }
            Shape::Plane { point, normal, .. } => plane_t(ray, *point, *normal),
            Shape::Polygon { vertices, normal } => plane_t(ray, vertices[0], *normal),
            Shape::Mesh(m) => {
                let v = m.positions[m.triangles[face][0] as usize];
                plane_t(ray, v, m.face_normals[face])
            }
        }
        .filter(|t| *t >= 0.0)
    }

    /// The unit normal at `p` on face `face` (not yet turned towards any ray): the sphere's
    /// through the inverse transpose, a smooth mesh's interpolated one.
    pub fn normal_at(&self, p: Vec3, face: usize) -> Vec3 {
        let up = vec3(0.0, 0.0, 1.0);
        match &self.shape {
            Shape::Sphere {
                center, to_world, ..
            } => match to_world {
                Some((_, inv)) => {
                    let local = inv.transform_point(p).unwrap_or(p) - *center;
                    inv.transpose()
                        .transform_direction(local)
                        .normalized()
                        .unwrap_or(up)
                }
                None => (p - *center).normalized().unwrap_or(up),
            },
            Shape::Plane { normal, .. } => *normal,
            Shape::Polygon { normal, .. } => *normal,
            Shape::Mesh(m) => {
                let n = m.face_normals[face];
                if m.corner_normals.is_empty() {
                    return n;
                }
                let [a, b, c] = m.triangles[face].map(|v| m.positions[v as usize]);
                // Barycentric weights by sub-triangle areas along the face normal.
                let area = (b - a).cross(c - a).dot(n);
                let wa = (b - p).cross(c - p).dot(n) / area;
                let wb = (c - p).cross(a - p).dot(n) / area;
                let wc = 1.0 - wa - wb;
                let [na, nb, nc] = m.corner_normals[face];
                (na * wa + nb * wb + nc * wc).normalized().unwrap_or(n)
            }
        }
    }
}
