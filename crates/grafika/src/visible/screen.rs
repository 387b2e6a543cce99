//! The facets in screen space, as the polygon algorithms take them: back faces culled, each
//! facet clipped to the view volume in eye coordinates (Sutherland–Hodgman against the near
//! plane and the four sides, with a margin of a few pixels), then projected to pixel
//! coordinates x (right), y (down) and a depth ζ in [0, 1] that grows away from the eye.
//!
//! ζ is the course's "depth after normalization" (slides 303–306): for a perspective camera
//! ζ = (1/n − 1/z)/(1/n − 1/f) with z the distance along the view direction, a projective map
//! like the perspective→parallel canonical matrix, so planes stay planes and every facet's
//! depth is a linear function ζ = a·x + b·y + c of the pixel position; for an orthographic
//! camera ζ = (z − n)/(f − n). The near and far distances n, f are fitted to the clipped
//! geometry (half the nearest and twice the farthest), so ζ uses its range well.

use crate::math::{vec3, Vec3};
use crate::scene::camera::View;
use crate::scene::tessellate::Facet;

use super::Stats;

/// A convex polygon in screen space.
#[derive(Clone, Debug, PartialEq)]
pub struct ScreenPolygon {
    /// Its vertices: pixel x, pixel y (from the top), depth ζ.
    pub points: Vec<Vec3>,
    /// The surface it shows.
    pub surface: u32,
    /// The face of that surface.
    pub face: u32,
    /// Its plane: ζ = `depth.0`·x + `depth.1`·y + `depth.2`.
    pub depth: (f64, f64, f64),
    /// The bounding box: x_min, x_max, y_min, y_max, ζ_min, ζ_max.
    pub bounds: [f64; 6],
}

impl ScreenPolygon {
    /// The polygon's depth at (x, y).
    #[inline]
    pub fn depth_at(&self, x: f64, y: f64) -> f64 {
        self.depth.0 * x + self.depth.1 * y + self.depth.2
    }

    /// Makes a polygon from its points (at least three, not all on one screen line): its
    /// plane and bounds. `None` when it covers no area on the screen (seen edge-on).
    pub fn new(points: Vec<Vec3>, surface: u32, face: u32) -> Option<ScreenPolygon> {
        if points.len() < 3 {
            return None;
        }
        let n = crate::scene::newell_normal(&points);
        let mut b = [
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ];
        for p in &points {
            b[0] = b[0].min(p.x);
            b[1] = b[1].max(p.x);
            b[2] = b[2].min(p.y);
            b[3] = b[3].max(p.y);
            b[4] = b[4].min(p.z);
            b[5] = b[5].max(p.z);
        }
        // Twice the screen area is |n.z|; below a millionth of a pixel it shows nothing.
        if n.z.is_nan() || n.z.abs() <= 1e-6 || !b.iter().all(|v| v.is_finite()) {
            return None;
        }
        let c = points.iter().fold(Vec3::default(), |s, &p| s + p) * (1.0 / points.len() as f64);
        let a = -n.x / n.z;
        let bb = -n.y / n.z;
        Some(ScreenPolygon {
            depth: (a, bb, c.z - a * c.x - bb * c.y),
            points,
            surface,
            face,
            bounds: b,
        })
    }
}

/// The screen polygons of `facets` for `view`, with the preliminaries counted in `stats`
/// (`polygons in`, `back faces culled`, `clipped away`, `polygons`).
pub fn project(facets: &[Facet], view: &View, stats: &mut Stats) -> Vec<ScreenPolygon> {
    stats.add("polygons in", facets.len() as u64);
    let (w, h) = (f64::from(view.width), f64::from(view.height));
    // A margin of 4 pixels beyond each side keeps the edge pixels' polygons whole.
    let (mx, my) = (view.sx * (1.0 + 8.0 / w), view.sy * (1.0 + 8.0 / h));
    let scale = facets
        .iter()
        .flat_map(|f| f.vertices.iter())
        .map(|&p| (p - view.eye).length())
        .filter(|d| d.is_finite())
        .fold(1.0f64, f64::max)
        .min(1e300);
    let z_min = if view.perspective { 1e-9 * scale } else { 1e-6 };
    let mut eye_space: Vec<(Vec<Vec3>, u32, u32)> = Vec::with_capacity(facets.len());
    let (mut culled, mut clipped) = (0u64, 0u64);
    for f in facets {
        if let Some(n) = f.outward {
            let to = if view.perspective {
                f.vertices[0] - view.eye
            } else {
                view.f
            };
            if n.dot(to) >= 0.0 {
                culled += 1;
                continue;
            }
        }
        let mut poly: Vec<Vec3> = f.vertices.iter().map(|&p| view.to_eye(p)).collect();
        // Keep z ≥ z_min, then |x| ≤ mx·z and |y| ≤ my·z (perspective) or |x| ≤ mx, |y| ≤ my.
        let planes: [(Vec3, f64); 5] = if view.perspective {
            [
                (vec3(0.0, 0.0, 1.0), -z_min),
                (vec3(-1.0, 0.0, mx), 0.0),
                (vec3(1.0, 0.0, mx), 0.0),
                (vec3(0.0, -1.0, my), 0.0),
                (vec3(0.0, 1.0, my), 0.0),
            ]
        } else {
            [
                (vec3(0.0, 0.0, 1.0), -z_min),
                (vec3(-1.0, 0.0, 0.0), mx),
                (vec3(1.0, 0.0, 0.0), mx),
                (vec3(0.0, -1.0, 0.0), my),
                (vec3(0.0, 1.0, 0.0), my),
            ]
        };
        for (n, d) in planes {
            poly = clip_to_half_space(&poly, n, d);
            if poly.len() < 3 {
                break;
            }
        }
        if poly.len() < 3 {
            clipped += 1;
            continue;
        }
        eye_space.push((poly, f.surface, f.face));
    }
    stats.add("back faces culled", culled);
    stats.add("clipped away", clipped);
    let zs = eye_space.iter().flat_map(|(p, _, _)| p.iter().map(|q| q.z));
    let (lo, hi) = zs.fold((f64::INFINITY, 0.0f64), |(lo, hi), z| {
        (lo.min(z), hi.max(z))
    });
    let (near, far) = if view.perspective {
        ((0.5 * lo).max(z_min), (2.0 * hi).max(lo * 4.0))
    } else {
        (lo - 1.0 - 0.5 * lo.abs(), hi + 1.0 + hi.abs())
    };
    let depth = |z: f64| {
        if view.perspective {
            (1.0 / near - 1.0 / z) / (1.0 / near - 1.0 / far)
        } else {
            (z - near) / (far - near)
        }
    };
    let out: Vec<ScreenPolygon> = eye_space
        .into_iter()
        .filter_map(|(poly, s, f)| {
            let points = poly
                .iter()
                .map(|&e| {
                    let (x, y) = view.to_pixel(e);
                    vec3(x, y, depth(e.z))
                })
                .collect();
            ScreenPolygon::new(points, s, f)
        })
        .collect();
    stats.add("polygons", out.len() as u64);
    out
}

/// Sutherland–Hodgman against one plane: keeps the part where n·p + d ≥ 0.
pub fn clip_to_half_space(poly: &[Vec3], n: Vec3, d: f64) -> Vec<Vec3> {
    let mut out = Vec::with_capacity(poly.len() + 2);
    let Some(&last) = poly.last() else {
        return out;
    };
    let mut a = last;
    let mut da = n.dot(a) + d;
    for &b in poly {
        let db = n.dot(b) + d;
        if da >= 0.0 {
            if db >= 0.0 {
                out.push(b);
            } else {
                out.push(a.lerp(b, da / (da - db)));
            }
        } else if db >= 0.0 {
            out.push(a.lerp(b, da / (da - db)));
            out.push(b);
        }
        (a, da) = (b, db);
    }
    out
}
