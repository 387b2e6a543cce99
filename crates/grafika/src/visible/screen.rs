//! The facets in screen space, as the polygon algorithms take them: back faces culled, each
//! facet clipped to the view volume in eye coordinates (Sutherland–Hodgman against the near
//! plane and the four sides, with a margin of a few pixels), then projected to pixel
//! coordinates x (right), y (down) and a depth ζ in [0, 1] that grows away from the eye.
//!
//! ζ is the course's "depth after normalization" (slides 303–306): for a perspective camera
//! ζ = −1/z with z the distance along the view direction, a projective map like the
//! perspective→parallel canonical matrix (x/z, y/z and 1/z share the denominator), so planes
//! stay planes and every facet's depth is a linear function ζ = a·x + b·y + c of the pixel
//! position; for an orthographic camera ζ = z. It grows away from the eye. It is not squeezed
//! into [0, 1]: near 1, doubles are 1e-16 apart however far the surfaces are, while −1/z keeps
//! its relative precision at every distance. [`DepthMap`] maps it into [0, 1] for a depth
//! buffer.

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
    /// The face it shows, as a pixel of a [`super::Visibility`] records it.
    #[inline]
    pub fn hit(&self) -> super::Hit {
        super::Hit {
            surface: self.surface,
            face: self.face,
        }
    }

    /// The polygon's depth at (x, y).
    #[inline]
    pub fn depth_at(&self, x: f64, y: f64) -> f64 {
        self.depth.0 * x + self.depth.1 * y + self.depth.2
    }

    /// A piece of this polygon (from a split): its points, on this polygon's plane, which it
    /// keeps (a thin piece's own points would fit a plane badly). `None` for fewer than three
    /// points or no area.
    pub fn piece(&self, points: Vec<Vec3>) -> Option<ScreenPolygon> {
        let mut p = ScreenPolygon::new(points, self.surface, self.face)?;
        p.depth = self.depth;
        Some(p)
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

/// ζ mapped into [0, 1] for a depth buffer, larger nearer ("reversed z"): n/z for a
/// perspective camera (n fitted by [`project`] to half the nearest clipped distance, so the
/// nearest surface is at most ½), and (f − z)/(f − n) for an orthographic one. A float buffer keeps n/z to the
/// same relative precision at every distance.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DepthMap {
    perspective: bool,
    near: f64,
    far: f64,
}

impl DepthMap {
    /// The buffer depth of ζ.
    #[inline]
    pub fn buffer(&self, zeta: f64) -> f64 {
        if self.perspective {
            (-zeta * self.near).clamp(0.0, 1.0)
        } else {
            ((self.far - zeta) / (self.far - self.near)).clamp(0.0, 1.0)
        }
    }
}

/// The map from world facets to screen polygons for one view: the clipping volume (its near
/// plane scaled to the facets).
#[derive(Clone, Debug)]
pub struct Projector {
    view: View,
    /// Half-extents of the clipping volume (tangents, or world units when orthographic).
    mx: f64,
    my: f64,
    z_min: f64,
}

impl Projector {
    /// The projector for `view`, its near plane a billionth of the farthest facet's distance.
    pub fn new(facets: &[Facet], view: &View) -> Projector {
        let (w, h) = (f64::from(view.width), f64::from(view.height));
        let scale = facets
            .iter()
            .flat_map(|f| f.vertices.iter())
            .map(|&p| (p - view.eye).length())
            .filter(|d| d.is_finite())
            .fold(1.0f64, f64::max)
            .min(1e300);
        // A margin of 4 pixels beyond each side keeps the edge pixels' polygons whole.
        Projector {
            view: *view,
            mx: view.sx * (1.0 + 8.0 / w),
            my: view.sy * (1.0 + 8.0 / h),
            z_min: if view.perspective { 1e-9 * scale } else { 1e-6 },
        }
    }

    /// Whether `f` faces away from the eye (a facet of a closed surface seen from behind).
    pub fn is_back_face(&self, f: &Facet) -> bool {
        f.outward.is_some_and(|n| {
            let to = if self.view.perspective {
                f.vertices[0] - self.view.eye
            } else {
                self.view.f
            };
            n.dot(to) >= 0.0
        })
    }

    /// Whether the eye lies in the facet's plane (perspective) or the view direction does
    /// (orthographic), to within 1e-9 of the facet's size: then every ray meets the plane at the
    /// eye or never, and the facet is seen as a line, which no pixel centre sees.
    fn is_edge_on(&self, f: &Facet) -> bool {
        let n = crate::scene::newell_normal(&f.vertices);
        let len = n.length();
        if len.is_nan() || len == 0.0 {
            return true;
        }
        let n = n * (1.0 / len);
        if self.view.perspective {
            let far = f
                .vertices
                .iter()
                .map(|&p| (p - self.view.eye).length())
                .fold(0.0, f64::max);
            (f.vertices[0] - self.view.eye).dot(n).abs() <= 1e-9 * far
        } else {
            n.dot(self.view.f).abs() <= 1e-9
        }
    }

    /// The facet in eye coordinates clipped to the view volume: keep z ≥ z_min, then
    /// |x| ≤ mx·z and |y| ≤ my·z (perspective) or |x| ≤ mx and |y| ≤ my. `None` if nothing is
    /// left.
    fn clip(&self, f: &Facet) -> Option<Vec<Vec3>> {
        let (mx, my) = (self.mx, self.my);
        let planes: [(Vec3, f64); 5] = if self.view.perspective {
            [
                (vec3(0.0, 0.0, 1.0), -self.z_min),
                (vec3(-1.0, 0.0, mx), 0.0),
                (vec3(1.0, 0.0, mx), 0.0),
                (vec3(0.0, -1.0, my), 0.0),
                (vec3(0.0, 1.0, my), 0.0),
            ]
        } else {
            [
                (vec3(0.0, 0.0, 1.0), -self.z_min),
                (vec3(-1.0, 0.0, 0.0), mx),
                (vec3(1.0, 0.0, 0.0), mx),
                (vec3(0.0, -1.0, 0.0), my),
                (vec3(0.0, 1.0, 0.0), my),
            ]
        };
        let mut poly: Vec<Vec3> = f.vertices.iter().map(|&p| self.view.to_eye(p)).collect();
        for (n, d) in planes {
            poly = clip_to_half_space(&poly, n, d);
            if poly.len() < 3 {
                return None;
            }
        }
        Some(poly)
    }

    /// The normalized depth ζ of eye distance z.
    #[inline]
    fn depth(&self, z: f64) -> f64 {
        if self.view.perspective {
            -1.0 / z
        } else {
            z
        }
    }

    /// The facet on the screen, clipped; `None` if nothing of it is left or it is seen
    /// edge-on (back faces are not culled here).
    pub fn project(&self, f: &Facet) -> Option<ScreenPolygon> {
        self.to_screen(&self.eye_polygon(f)?, f)
    }

    /// The facet in eye coordinates, clipped; `None` if nothing is left or it is seen edge-on.
    fn eye_polygon(&self, f: &Facet) -> Option<Vec<Vec3>> {
        if self.is_edge_on(f) {
            return None;
        }
        self.clip(f)
    }

    /// The clipped eye-space polygon `poly` of `f` on the screen.
    fn to_screen(&self, poly: &[Vec3], f: &Facet) -> Option<ScreenPolygon> {
        let points = poly
            .iter()
            .map(|&e| {
                let (x, y) = self.view.to_pixel(e);
                vec3(x, y, self.depth(e.z))
            })
            .collect();
        ScreenPolygon::new(points, f.surface, f.face)
    }
}

/// The screen polygons of `facets` for `view` and their depth map, with the preliminaries
/// counted in `stats` (`polygons in`, `back faces culled`, `clipped away or edge-on`,
/// `polygons`).
pub fn project(facets: &[Facet], view: &View, stats: &mut Stats) -> (Vec<ScreenPolygon>, DepthMap) {
    stats.add("polygons in", facets.len() as u64);
    let projector = Projector::new(facets, view);
    // Each facet culled or clipped once (in parallel: facets are independent), in order.
    enum Fate {
        Culled,
        Clipped,
        Kept(Vec<Vec3>),
    }
    let fates = super::par_map(facets, |f| {
        if projector.is_back_face(f) {
            Fate::Culled
        } else {
            projector.eye_polygon(f).map_or(Fate::Clipped, Fate::Kept)
        }
    });
    let (mut culled, mut clipped) = (0u64, 0u64);
    // The depth buffer's near and far fitted to what is kept (half the nearest and twice the
    // farthest distance).
    let mut kept = Vec::with_capacity(facets.len());
    let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
    for (fate, f) in fates.into_iter().zip(facets) {
        match fate {
            Fate::Culled => culled += 1,
            Fate::Clipped => clipped += 1,
            Fate::Kept(e) => {
                for q in &e {
                    lo = lo.min(q.z);
                    hi = hi.max(q.z);
                }
                kept.push((e, f));
            }
        }
    }
    let screen = super::par_map(&kept, |(e, f)| projector.to_screen(e, f));
    let mut out = Vec::with_capacity(kept.len());
    for p in screen {
        match p {
            Some(p) => out.push(p),
            None => clipped += 1,
        }
    }
    let (near, far) = if !lo.is_finite() {
        (1.0, 2.0)
    } else if view.perspective {
        ((0.5 * lo).max(projector.z_min), (2.0 * hi).max(lo * 4.0))
    } else {
        (lo - 1.0 - 0.5 * lo.abs(), hi + 1.0 + hi.abs())
    };
    stats.add("back faces culled", culled);
    stats.add("clipped away or edge-on", clipped);
    stats.add("polygons", out.len() as u64);
    let depth_map = DepthMap {
        perspective: view.perspective,
        near,
        far,
    };
    (out, depth_map)
}

/// Where the edge a–b (signed distances da, db of opposite signs) meets the plane, computed
/// from the lexicographically smaller end: the same point bit for bit whichever way round the
/// edge is walked and whichever side is kept, so the pieces of a split, and neighbours clipped
/// separately, share their new vertices exactly (no cracks between them).
#[inline]
fn crossing(a: Vec3, da: f64, b: Vec3, db: f64) -> Vec3 {
    if (a.x, a.y, a.z) <= (b.x, b.y, b.z) {
        a.lerp(b, da / (da - db))
    } else {
        b.lerp(a, db / (db - da))
    }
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
                out.push(crossing(a, da, b, db));
            }
        } else if db >= 0.0 {
            out.push(crossing(a, da, b, db));
            out.push(b);
        }
        (a, da) = (b, db);
    }
    out
}
