//! Clipping in homogeneous coordinates (OpenGL 1.5 specification §2.12; Foley et al. §6.5.4).
//!
//! A [`Volume`] is an intersection of half-spaces p · (x, y, z, w) ≥ 0. OpenGL's clip volume
//! −w ≤ x, y, z ≤ w ([`Volume::gl`]) has six; the canonical parallel and perspective volumes of
//! the PHIGS pipeline ([`Volume::canonical_parallel`], [`Volume::canonical_perspective`]) have
//! six too. Because clipping happens before the perspective divide, points behind the eye
//! (w < 0) are clipped away correctly: for them −w ≤ x ≤ w cannot hold. A lone point with
//! w = 0 is outside (it has no position).
//!
//! Lines are clipped by Liang–Barsky in 4D: each plane's values d₀ = p·A, d₁ = p·B at the ends
//! give the crossing t = d₀/(d₀ − d₁), entering where d₀ < 0, leaving where d₁ < 0. Polygons are
//! clipped by Sutherland–Hodgman, plane by plane. New vertices interpolate every attribute
//! linearly in clip coordinates, as the specification says (colour, normal, texture
//! coordinates — anything that implements [`Interpolate`]).

use crate::math::{vec4, Vec2, Vec3, Vec4};

/// Values that can be interpolated at a clipping intersection.
pub trait Interpolate: Clone {
    /// self at t = 0, `other` at t = 1.
    fn lerp(&self, other: &Self, t: f64) -> Self;
}

impl Interpolate for () {
    fn lerp(&self, _: &(), _: f64) {}
}

impl Interpolate for f64 {
    fn lerp(&self, o: &f64, t: f64) -> f64 {
        self + (o - self) * t
    }
}

impl Interpolate for Vec2 {
    fn lerp(&self, o: &Vec2, t: f64) -> Vec2 {
        Vec2::lerp(*self, *o, t)
    }
}

impl Interpolate for Vec3 {
    fn lerp(&self, o: &Vec3, t: f64) -> Vec3 {
        Vec3::lerp(*self, *o, t)
    }
}

impl Interpolate for Vec4 {
    fn lerp(&self, o: &Vec4, t: f64) -> Vec4 {
        Vec4::lerp(*self, *o, t)
    }
}

impl<const N: usize> Interpolate for [f64; N] {
    fn lerp(&self, o: &[f64; N], t: f64) -> [f64; N] {
        std::array::from_fn(|i| self[i] + (o[i] - self[i]) * t)
    }
}

/// Single-precision attributes (the 3D pipeline's colours, eye positions and normals) are
/// interpolated in double precision and rounded once.
impl<const N: usize> Interpolate for [f32; N] {
    fn lerp(&self, o: &[f32; N], t: f64) -> [f32; N] {
        std::array::from_fn(|i| {
            let (a, b) = (f64::from(self[i]), f64::from(o[i]));
            (a + (b - a) * t) as f32
        })
    }
}

impl<A: Interpolate, B: Interpolate> Interpolate for (A, B) {
    fn lerp(&self, o: &(A, B), t: f64) -> (A, B) {
        (self.0.lerp(&o.0, t), self.1.lerp(&o.1, t))
    }
}

/// A vertex in clip coordinates with its attributes.
#[derive(Clone, Debug, PartialEq)]
pub struct ClipVertex<A> {
    /// (x_c, y_c, z_c, w_c).
    pub position: Vec4,
    /// Colour, normal, texture coordinates, ….
    pub attributes: A,
}

impl<A: Interpolate> ClipVertex<A> {
    fn lerp(&self, o: &ClipVertex<A>, t: f64) -> ClipVertex<A> {
        ClipVertex {
            position: self.position.lerp(o.position, t),
            attributes: self.attributes.lerp(&o.attributes, t),
        }
    }
}

/// A convex volume: the points where every plane p has p · v ≥ 0.
#[derive(Clone, Debug, PartialEq)]
pub struct Volume {
    planes: Vec<Vec4>,
    /// Whether the planes are exactly [`Volume::gl`]'s (then [`Volume::contains`] compares
    /// coordinates instead of taking dot products, with the same results).
    gl_cube: bool,
}

impl Volume {
    /// OpenGL's clip volume: −w ≤ x ≤ w, −w ≤ y ≤ w, −w ≤ z ≤ w.
    pub fn gl() -> Volume {
        Volume {
            planes: vec![
                vec4(1.0, 0.0, 0.0, 1.0),
                vec4(-1.0, 0.0, 0.0, 1.0),
                vec4(0.0, 1.0, 0.0, 1.0),
                vec4(0.0, -1.0, 0.0, 1.0),
                vec4(0.0, 0.0, 1.0, 1.0),
                vec4(0.0, 0.0, -1.0, 1.0),
            ],
            gl_cube: true,
        }
    }

    /// The canonical parallel view volume −1 ≤ x, y ≤ 1, −1 ≤ z ≤ 0 (in homogeneous form).
    pub fn canonical_parallel() -> Volume {
        Volume {
            planes: vec![
                vec4(1.0, 0.0, 0.0, 1.0),
                vec4(-1.0, 0.0, 0.0, 1.0),
                vec4(0.0, 1.0, 0.0, 1.0),
                vec4(0.0, -1.0, 0.0, 1.0),
                vec4(0.0, 0.0, 1.0, 1.0),
                vec4(0.0, 0.0, -1.0, 0.0),
            ],
            gl_cube: false,
        }
    }

    /// The canonical perspective view volume x = ±z, y = ±z, −1 ≤ z ≤ z_min (z_min < 0).
    pub fn canonical_perspective(z_min: f64) -> Volume {
        Volume {
            planes: vec![
                vec4(1.0, 0.0, -1.0, 0.0),  // x ≥ z
                vec4(-1.0, 0.0, -1.0, 0.0), // x ≤ −z
                vec4(0.0, 1.0, -1.0, 0.0),
                vec4(0.0, -1.0, -1.0, 0.0),
                vec4(0.0, 0.0, 1.0, 1.0),    // z ≥ −1
                vec4(0.0, 0.0, -1.0, z_min), // z ≤ z_min
            ],
            gl_cube: false,
        }
    }

    /// The same volume cut by further planes (p · v ≥ 0 keeps v).
    pub fn with_planes(mut self, planes: impl IntoIterator<Item = Vec4>) -> Volume {
        let before = self.planes.len();
        self.planes.extend(planes);
        self.gl_cube &= self.planes.len() == before;
        self
    }

    /// The planes.
    pub fn planes(&self) -> &[Vec4] {
        &self.planes
    }

    /// Whether a point is inside (w = 0 counts as outside, NaN too).
    pub fn contains(&self, v: Vec4) -> bool {
        if !(v.is_finite() && v.w > 0.0) {
            return false;
        }
        if self.gl_cube {
            // (±1, 0, 0, 1) · v is (((0 ± x) + 0·y) + 0·z) + w: with finite coordinates the
            // zero terms change at most the sign of a zero, so it is w ± x, rounded once.
            return [
                v.w + v.x,
                v.w - v.x,
                v.w + v.y,
                v.w - v.y,
                v.w + v.z,
                v.w - v.z,
            ]
            .iter()
            .all(|&d| d >= 0.0);
        }
        self.planes.iter().all(|p| p.dot(v) >= 0.0)
    }

    /// The visible part of the segment a → b (Liang–Barsky in homogeneous coordinates), its
    /// ends interpolated; `None` if none is visible or a coordinate is not finite.
    pub fn clip_line<A: Interpolate>(
        &self,
        a: &ClipVertex<A>,
        b: &ClipVertex<A>,
    ) -> Option<(ClipVertex<A>, ClipVertex<A>)> {
        if !(a.position.is_finite() && b.position.is_finite()) {
            return None;
        }
        let (mut t0, mut t1) = (0.0f64, 1.0f64);
        for p in &self.planes {
            let (d0, d1) = (p.dot(a.position), p.dot(b.position));
            if d0 < 0.0 && d1 < 0.0 {
                return None;
            }
            if d0 < 0.0 {
                t0 = t0.max(d0 / (d0 - d1));
            } else if d1 < 0.0 {
                t1 = t1.min(d0 / (d0 - d1));
            }
        }
        if t0 > t1 {
            return None;
        }
        // Both ends on w ≤ 0 only survive as the degenerate origin; drop it.
        let (p, q) = (a.lerp(b, t0), a.lerp(b, t1));
        (p.position.w > 0.0 || q.position.w > 0.0).then_some((p, q))
    }

    /// The polygon clipped to the volume (Sutherland–Hodgman, plane by plane). Fewer than three
    /// vertices come back as empty.
    pub fn clip_polygon<A: Interpolate>(&self, polygon: &[ClipVertex<A>]) -> Vec<ClipVertex<A>> {
        if polygon.iter().any(|v| !v.position.is_finite()) {
            return Vec::new();
        }
        let mut current = polygon.to_vec();
        for p in &self.planes {
            let Some(last) = current.last() else { break };
            let mut next = Vec::with_capacity(current.len() + 2);
            let mut s = last.clone();
            let mut ds = p.dot(s.position);
            for v in &current {
                let dv = p.dot(v.position);
                if (ds >= 0.0) != (dv >= 0.0) {
                    next.push(s.lerp(v, ds / (ds - dv)));
                }
                if dv >= 0.0 {
                    next.push(v.clone());
                }
                s = v.clone();
                ds = dv;
            }
            current = next;
        }
        if current.len() < 3 {
            current.clear();
        }
        current
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::vec3;

    fn v(x: f64, y: f64, z: f64, w: f64, c: f64) -> ClipVertex<f64> {
        ClipVertex {
            position: vec4(x, y, z, w),
            attributes: c,
        }
    }

    /// The coordinate comparisons of the GL cube decide as the planes' dot products do, for
    /// coordinates of every size and sign, on and near the boundary, zeros of both signs and
    /// non-finite ones; the same volume given by its planes takes the dot products.
    #[test]
    fn the_gl_cube_compares_coordinates_as_its_planes_decide() {
        let gl = Volume::gl();
        let parallel = Volume::canonical_parallel().with_planes([]);
        let by_planes = Volume {
            planes: gl.planes.clone(),
            gl_cube: false,
        };
        assert!(!parallel.gl_cube && !gl.clone().with_planes([vec4(0.0, 0.0, 0.0, 1.0)]).gl_cube);
        assert!(gl.clone().with_planes([]).gl_cube);
        let mut rng = crate::scene::random::Lcg(19);
        let special = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            1e-300,
            -1e-300,
            1e300,
            f64::INFINITY,
            f64::NAN,
        ];
        for k in 0..200_000 {
            let mut c = [0.0f64; 4];
            for x in &mut c {
                let r = rng.next();
                *x = if k % 7 == 0 {
                    special[(r * special.len() as f64) as usize % special.len()]
                } else {
                    (r * 4.0 - 2.0) * 10f64.powi((rng.next() * 12.0) as i32 - 6)
                };
            }
            // Points on a boundary: x = ±w exactly, and one ulp either side.
            if k % 3 == 0 {
                let sign = if rng.next() < 0.5 { -1.0 } else { 1.0 };
                let bits = (sign * c[3]).to_bits();
                c[(k / 3) % 3] = f64::from_bits(bits.wrapping_add(k as u64 % 3).wrapping_sub(1));
            }
            let p = vec4(c[0], c[1], c[2], c[3]);
            assert_eq!(gl.contains(p), by_planes.contains(p), "{p:?}");
        }
    }

    #[test]
    fn points_and_w() {
        let gl = Volume::gl();
        assert!(gl.contains(vec4(0.5, -0.5, 0.9, 1.0)));
        assert!(gl.contains(vec4(2.0, 2.0, 2.0, 2.0)));
        assert!(!gl.contains(vec4(-0.5, 0.5, 0.0, -1.0)));
        assert!(!gl.contains(vec4(0.0, 0.0, 0.0, 0.0)));
        assert!(!gl.contains(vec4(f64::NAN, 0.0, 0.0, 1.0)));
    }

    #[test]
    fn lines_interpolate_their_attributes() {
        let gl = Volume::gl();
        let (a, b) = (v(-3.0, 0.0, 0.0, 1.0, 0.0), v(1.0, 0.0, 0.0, 1.0, 4.0));
        let (p, q) = gl.clip_line(&a, &b).unwrap();
        assert_eq!(p.position, vec4(-1.0, 0.0, 0.0, 1.0));
        assert_eq!(p.attributes, 2.0);
        assert_eq!(q, b);
        // A segment from behind the eye: the part with w < 0 is cut off.
        let (a, b) = (v(0.0, 0.0, 0.0, -1.0, 0.0), v(0.0, 0.0, 0.0, 1.0, 1.0));
        let (p, _) = gl.clip_line(&a, &b).unwrap();
        assert!(p.position.w >= 0.0 && p.attributes >= 0.5);
        assert!(gl
            .clip_line(&v(2.0, 0.0, 0.0, 1.0, 0.0), &v(3.0, 0.0, 0.0, 1.0, 0.0))
            .is_none());
    }

    #[test]
    fn a_big_triangle_becomes_the_square() {
        let gl = Volume::gl();
        let tri: Vec<ClipVertex<Vec3>> = [(-10.0, -10.0), (10.0, -10.0), (0.0, 20.0)]
            .iter()
            .map(|&(x, y)| ClipVertex {
                position: vec4(x, y, 0.0, 1.0),
                attributes: vec3(x, y, 0.0),
            })
            .collect();
        let out = gl.clip_polygon(&tri);
        assert_eq!(out.len(), 4);
        for c in &out {
            assert!(c.position.x.abs() <= 1.0 + 1e-12 && c.position.y.abs() <= 1.0 + 1e-12);
            // The attribute followed the position.
            assert!((c.attributes.x - c.position.x).abs() < 1e-12);
        }
        assert!(gl.clip_polygon(&tri[..2]).is_empty());
    }
}
