//! Surfaces as convex polygons, for the polygon algorithms (`docs/scene-format.md`, "Renderers
//! other than the ray tracer"): a sphere as latitude–longitude facets fine enough, and pushed
//! out enough, that the silhouette lies within about a quarter pixel of the true one, a plane as a square far larger than
//! the scene (the projection clips it to the view volume), a convex polygon as itself, a
//! concave one cut into triangles by ear clipping, a mesh as its triangles.
//!
//! Every facet keeps the surface and face it came from, so a pixel a polygon algorithm finds it
//! visible at is shaded exactly as the ray caster shades that face.

use std::f64::consts::PI;

use super::camera::View;
use super::{Shape, Surface};
use crate::math::{vec3, Vec3};

/// A convex planar polygon of a surface, in world coordinates.
#[derive(Clone, Debug, PartialEq)]
pub struct Facet {
    /// The vertices, in order.
    pub vertices: Vec<Vec3>,
    /// Index of the surface.
    pub surface: u32,
    /// The face of that surface (a mesh's triangle; 0 otherwise).
    pub face: u32,
    /// For a facet of a closed surface, its outward normal: it faces away from the eye when
    /// the eye is behind it, and then cannot be seen (back-face culling).
    pub outward: Option<Vec3>,
}

/// The longest distance from the eye to a finite surface's point (at least 1): the scale that
/// the plane squares are made far larger than.
pub fn scene_scale(surfaces: &[Surface], eye: Vec3) -> f64 {
    let mut d: f64 = 1.0;
    let mut see = |p: Vec3, r: f64| d = d.max((p - eye).length() + r);
    for s in surfaces {
        match &s.shape {
            Shape::Sphere {
                center,
                radius,
                to_world,
            } => {
                let (c, r) = match to_world {
                    Some((m, _)) => (
                        m.transform_point(*center).unwrap_or(*center),
                        radius * max_scale(m),
                    ),
                    None => (*center, *radius),
                };
                see(c, r);
            }
            Shape::Plane { .. } => {}
            Shape::Polygon { vertices, .. } => vertices.iter().for_each(|&p| see(p, 0.0)),
            Shape::Mesh(m) => m.positions.iter().for_each(|&p| see(p, 0.0)),
        }
    }
    d
}

/// The largest factor by which the 3×3 part of `m` stretches (bounded by its largest column
/// norm times √3).
fn max_scale(m: &crate::math::Mat4) -> f64 {
    let col = |c: usize| vec3(m.get(0, c), m.get(1, c), m.get(2, c)).length();
    col(0).max(col(1)).max(col(2)) * 3f64.sqrt()
}

/// How many longitude segments a sphere of projected radius `r_px` pixels needs for its
/// silhouette to stay within a quarter pixel of the circle (with the vertices pushed out as
/// [`facets`] does; an inscribed polyhedron with as many would err by up to half a pixel).
pub fn sphere_segments(r_px: f64) -> usize {
    if r_px.is_nan() || r_px <= 1.0 {
        return 8;
    }
    let n = PI / (1.0 - 0.25 / r_px).acos();
    (n.ceil() as usize).clamp(8, 1024)
}

/// The facets of every surface for `view`.
pub fn facets(surfaces: &[Surface], view: &View) -> Vec<Facet> {
    let scale = scene_scale(surfaces, view.eye);
    let mut out = Vec::new();
    for (k, s) in surfaces.iter().enumerate() {
        let k = k as u32;
        match &s.shape {
            Shape::Sphere {
                center,
                radius,
                to_world,
            } => sphere(
                *center,
                *radius,
                to_world.map(|(m, _)| m),
                view,
                k,
                &mut out,
            ),
            Shape::Plane { point, normal, .. } => {
                // A square about the point of the plane nearest the eye.
                let c = view.eye - *normal * (view.eye - *point).dot(*normal);
                let a = if normal.x.abs() < 0.9 {
                    vec3(1.0, 0.0, 0.0)
                } else {
                    vec3(0.0, 1.0, 0.0)
                };
                let u = normal
                    .cross(a)
                    .normalized()
                    .expect("a is not along the normal");
                let v = normal.cross(u);
                let l = 1e4 * scale;
                out.push(Facet {
                    vertices: vec![
                        c + (u + v) * l,
                        c + (v - u) * l,
                        c - (u + v) * l,
                        c + (u - v) * l,
                    ],
                    surface: k,
                    face: 0,
                    outward: None,
                });
            }
            Shape::Polygon { vertices, normal } => {
                for piece in convex_pieces(vertices, *normal) {
                    out.push(Facet {
                        vertices: piece,
                        surface: k,
                        face: 0,
                        outward: None,
                    });
                }
            }
            Shape::Mesh(m) => {
                for (f, t) in m.triangles.iter().enumerate() {
                    out.push(Facet {
                        vertices: t.iter().map(|&v| m.positions[v as usize]).collect(),
                        surface: k,
                        face: f as u32,
                        outward: None,
                    });
                }
            }
        }
    }
    out
}

fn sphere(
    center: Vec3,
    radius: f64,
    to_world: Option<crate::math::Mat4>,
    view: &View,
    k: u32,
    out: &mut Vec<Facet>,
) {
    let world = |p: Vec3| match to_world {
        Some(m) => m.transform_point(p).unwrap_or(p),
        None => p,
    };
    let (c, r) = match &to_world {
        Some(m) => (world(center), radius * max_scale(m)),
        None => (center, radius),
    };
    let pixels_per_unit = f64::from(view.height) / (2.0 * view.sy);
    let r_px = if view.perspective {
        let d = (c - view.eye).length() - r;
        if d <= r * 1e-3 {
            f64::INFINITY
        } else {
            r / d * pixels_per_unit
        }
    } else {
        r * pixels_per_unit
    };
    let n_lon = sphere_segments(r_px);
    let n_lat = (n_lon / 2).max(4);
    // The vertices lie a little outside the sphere and the facets' middles as far inside
    // (the factor 2/(1 + c), c the cosine product at a facet's middle), which halves the
    // silhouette's largest distance from the true one.
    let mid = (PI / n_lon as f64).cos() * (PI / (2.0 * n_lat as f64)).cos();
    let pushed = radius * 2.0 / (1.0 + mid);
    let at = |i: usize, j: usize| {
        let t = PI * i as f64 / n_lat as f64;
        let f = 2.0 * PI * j as f64 / n_lon as f64;
        center + vec3(t.sin() * f.cos(), t.cos(), t.sin() * f.sin()) * pushed
    };
    for i in 0..n_lat {
        for j in 0..n_lon {
            let mut v = vec![at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)];
            if i == 0 {
                v.remove(0);
            } else if i == n_lat - 1 {
                v.remove(1);
            }
            let v: Vec<Vec3> = v.into_iter().map(world).collect();
            // The centre lies inside the (convex) inscribed polyhedron, so the facet's outward
            // side is the one away from it, under any affine map too.
            let centroid = v.iter().fold(Vec3::default(), |s, &p| s + p) * (1.0 / v.len() as f64);
            let mut wn = super::newell_normal(&v);
            if wn.dot(centroid - c) < 0.0 {
                wn = -wn;
            }
            out.push(Facet {
                vertices: v,
                surface: k,
                face: 0,
                outward: Some(wn),
            });
        }
    }
}

/// The polygon itself when it is convex, else its ear-clipped triangles.
pub fn convex_pieces(v: &[Vec3], n: Vec3) -> Vec<Vec<Vec3>> {
    convex_piece_corners(v, n)
        .into_iter()
        .map(|piece| piece.into_iter().map(|i| v[i]).collect())
        .collect()
}

/// [`convex_pieces`] as indices into `v`: all of them when the polygon (normal `n`) is convex,
/// else the corners of its ear-clipped triangles.
pub fn convex_piece_corners(v: &[Vec3], n: Vec3) -> Vec<Vec<usize>> {
    let p = project(v, n);
    let m = p.len();
    let turn = |a: (f64, f64), b: (f64, f64), c: (f64, f64)| {
        (b.0 - a.0) * (c.1 - b.1) - (b.1 - a.1) * (c.0 - b.0)
    };
    let area: f64 = (0..m)
        .map(|i| {
            let (a, b) = (p[i], p[(i + 1) % m]);
            a.0 * b.1 - a.1 * b.0
        })
        .sum();
    let sign = area.signum();
    let convex = (0..m).all(|i| turn(p[i], p[(i + 1) % m], p[(i + 2) % m]) * sign >= 0.0);
    if convex {
        return vec![(0..m).collect()];
    }
    // Ear clipping: cut off a convex corner with no other vertex inside, until three remain.
    let mut idx: Vec<usize> = (0..m).collect();
    let mut out = Vec::new();
    let mut guard = 0;
    while idx.len() > 3 && guard < 4 * m * m {
        guard += 1;
        let l = idx.len();
        let mut cut = None;
        for k in 0..l {
            let (a, b, c) = (idx[(k + l - 1) % l], idx[k], idx[(k + 1) % l]);
            if turn(p[a], p[b], p[c]) * sign <= 0.0 {
                continue;
            }
            let inside = idx.iter().any(|&q| {
                q != a && q != b && q != c && {
                    let s1 = turn(p[a], p[b], p[q]) * sign;
                    let s2 = turn(p[b], p[c], p[q]) * sign;
                    let s3 = turn(p[c], p[a], p[q]) * sign;
                    s1 >= 0.0 && s2 >= 0.0 && s3 >= 0.0
                }
            });
            if !inside {
                cut = Some(k);
                break;
            }
        }
        // A self-touching polygon may have no clean ear: cut any convex corner.
        let k = cut.unwrap_or(0);
        let (a, b, c) = (idx[(k + l - 1) % l], idx[k], idx[(k + 1) % l]);
        out.push(vec![a, b, c]);
        idx.remove(k);
    }
    if idx.len() == 3 {
        out.push(idx);
    }
    out
}

/// The polygon in the coordinate plane its normal is most along.
fn project(v: &[Vec3], n: Vec3) -> Vec<(f64, f64)> {
    v.iter()
        .map(|&q| super::intersect::dominant_projection(q, n))
        .collect()
}
