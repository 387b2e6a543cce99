//! 3D homogeneous transforms as 4×4 matrices (slides 196–208).

use crate::error::{Error, Result};
use crate::math::{vec3, Mat4, Vec3, Vec4};

/// T(dx, dy, dz) (slide 197).
pub fn translate(d: Vec3) -> Mat4 {
    Mat4::from_rows([
        [1.0, 0.0, 0.0, d.x],
        [0.0, 1.0, 0.0, d.y],
        [0.0, 0.0, 1.0, d.z],
        [0.0, 0.0, 0.0, 1.0],
    ])
}

/// S(sx, sy, sz) (slide 198).
pub fn scale(s: Vec3) -> Mat4 {
    Mat4::from_rows([
        [s.x, 0.0, 0.0, 0.0],
        [0.0, s.y, 0.0, 0.0],
        [0.0, 0.0, s.z, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ])
}

/// R_x(ξ) (slide 199).
pub fn rotate_x(angle: f64) -> Mat4 {
    let (s, c) = angle.sin_cos();
    Mat4::from_rows([
        [1.0, 0.0, 0.0, 0.0],
        [0.0, c, -s, 0.0],
        [0.0, s, c, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ])
}

/// R_y(ξ) (slide 199).
pub fn rotate_y(angle: f64) -> Mat4 {
    let (s, c) = angle.sin_cos();
    Mat4::from_rows([
        [c, 0.0, s, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [-s, 0.0, c, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ])
}

/// R_z(ξ) (slide 199).
pub fn rotate_z(angle: f64) -> Mat4 {
    let (s, c) = angle.sin_cos();
    Mat4::from_rows([
        [c, -s, 0.0, 0.0],
        [s, c, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ])
}

/// Rotation by `angle` radians counter-clockwise about the axis through the origin along `axis`
/// (looking from its tip), the matrix glRotate builds (OpenGL 1.5 specification §2.11.2):
/// with u the unit axis and S its cross-product matrix, R = uuᵀ + cos θ (I − uuᵀ) + sin θ S.
/// Errors for a zero or non-finite axis.
pub fn rotate(angle: f64, axis: Vec3) -> Result<Mat4> {
    let u = axis.normalized().ok_or_else(|| Error::Invalid {
        what: "rotation axis",
        detail: format!("({}, {}, {}) has no direction", axis.x, axis.y, axis.z),
    })?;
    let (s, c) = angle.sin_cos();
    let t = 1.0 - c;
    let (x, y, z) = (u.x, u.y, u.z);
    Ok(Mat4::from_rows([
        [x * x * t + c, x * y * t - z * s, x * z * t + y * s, 0.0],
        [y * x * t + z * s, y * y * t + c, y * z * t - x * s, 0.0],
        [z * x * t - y * s, z * y * t + x * s, z * z * t + c, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ]))
}

/// glRotate(angle in degrees, x, y, z).
pub fn rotate_gl(degrees: f64, x: f64, y: f64, z: f64) -> Result<Mat4> {
    rotate(degrees.to_radians(), vec3(x, y, z))
}

/// Rotation by `angle` about the axis through `p` along `axis`: T(p) R T(−p).
pub fn rotate_about(p: Vec3, angle: f64, axis: Vec3) -> Result<Mat4> {
    Ok(translate(p) * rotate(angle, axis)? * translate(-p))
}

/// SH_xy(sh_x, sh_y): x′ = x + sh_x·z, y′ = y + sh_y·z (slide 200).
pub fn shear_xy(sh_x: f64, sh_y: f64) -> Mat4 {
    Mat4::from_rows([
        [1.0, 0.0, sh_x, 0.0],
        [0.0, 1.0, sh_y, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ])
}

/// SH_xz(sh_x, sh_z): x′ = x + sh_x·y, z′ = z + sh_z·y.
pub fn shear_xz(sh_x: f64, sh_z: f64) -> Mat4 {
    Mat4::from_rows([
        [1.0, sh_x, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, sh_z, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ])
}

/// SH_yz(sh_y, sh_z): y′ = y + sh_y·x, z′ = z + sh_z·x.
pub fn shear_yz(sh_y: f64, sh_z: f64) -> Mat4 {
    Mat4::from_rows([
        [1.0, 0.0, 0.0, 0.0],
        [sh_y, 1.0, 0.0, 0.0],
        [sh_z, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ])
}

/// An elementary transform, which knows its cheap inverse (slides 197–199): T(d)⁻¹ = T(−d),
/// S(s)⁻¹ = S(1/s), R(θ)⁻¹ = R(−θ) = R(θ)ᵀ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Elementary {
    /// T(d).
    Translate(Vec3),
    /// S(s).
    Scale(Vec3),
    /// Rotation by an angle (radians) about an axis through the origin.
    Rotate(f64, Vec3),
}

impl Elementary {
    /// The matrix.
    pub fn matrix(&self) -> Result<Mat4> {
        match *self {
            Elementary::Translate(d) => Ok(translate(d)),
            Elementary::Scale(s) => Ok(scale(s)),
            Elementary::Rotate(a, axis) => rotate(a, axis),
        }
    }

    /// The inverse, without inverting a matrix. Errors for a zero scale factor.
    pub fn inverse(&self) -> Result<Elementary> {
        match *self {
            Elementary::Translate(d) => Ok(Elementary::Translate(-d)),
            Elementary::Scale(s) if s.x != 0.0 && s.y != 0.0 && s.z != 0.0 => {
                Ok(Elementary::Scale(vec3(1.0 / s.x, 1.0 / s.y, 1.0 / s.z)))
            }
            Elementary::Scale(s) => Err(Error::Invalid {
                what: "scaling",
                detail: format!("S({}, {}, {}) is singular", s.x, s.y, s.z),
            }),
            Elementary::Rotate(a, axis) => Ok(Elementary::Rotate(-a, axis)),
        }
    }
}

/// The matrix that transforms plane equations (A, B, C, D) and normals along with points
/// transformed by `m`: N′ = (M⁻¹)ᵀ N (slide 203). Errors when `m` is singular (a projection,
/// slide 203's warning).
pub fn normal_matrix(m: &Mat4) -> Result<Mat4> {
    m.inverse()
        .map(|inv| inv.transpose())
        .ok_or_else(|| Error::Invalid {
            what: "matrix",
            detail: "singular: planes and normals cannot follow it (slide 203)".into(),
        })
}

/// The plane (A, B, C, D) — the points with Ax + By + Cz + D = 0 — after `m` moves its points.
pub fn transform_plane(m: &Mat4, plane: Vec4) -> Result<Vec4> {
    Ok(normal_matrix(m)? * plane)
}

/// M_{world←frame}: the change of coordinate system from a frame with origin `origin` and axes
/// `u`, `v`, `n` (given in world coordinates) to the world (slides 204–207). Its columns are
/// u, v, n and the origin. The inverse, M_{frame←world}, is [`Mat4::inverse`] (or, for an
/// orthonormal frame, the transposed rotation after T(−origin)).
pub fn frame_to_world(origin: Vec3, u: Vec3, v: Vec3, n: Vec3) -> Mat4 {
    Mat4::from_rows([
        [u.x, v.x, n.x, origin.x],
        [u.y, v.y, n.y, origin.y],
        [u.z, v.z, n.z, origin.z],
        [0.0, 0.0, 0.0, 1.0],
    ])
}

/// M_{R←L} = M_{L←R}: between right- and left-handed systems with the same origin and axes,
/// z flips (slide 205).
pub fn flip_handedness() -> Mat4 {
    scale(vec3(1.0, 1.0, -1.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gl_rotate_matches_the_axis_rotations() {
        let a = 0.6;
        assert!(rotate(a, vec3(1.0, 0.0, 0.0))
            .unwrap()
            .approx_eq(&rotate_x(a), 1e-15));
        assert!(rotate(a, vec3(0.0, 2.0, 0.0))
            .unwrap()
            .approx_eq(&rotate_y(a), 1e-15));
        assert!(rotate(a, vec3(0.0, 0.0, -1.0))
            .unwrap()
            .approx_eq(&rotate_z(-a), 1e-15));
        assert!(rotate(a, vec3(0.0, 0.0, 0.0)).is_err());
        assert!(rotate_gl(90.0, f64::NAN, 0.0, 1.0).is_err());
    }

    #[test]
    fn cheap_inverses() {
        for e in [
            Elementary::Translate(vec3(1.0, -2.0, 3.0)),
            Elementary::Scale(vec3(2.0, 0.5, -4.0)),
            Elementary::Rotate(1.1, vec3(1.0, 2.0, 3.0)),
        ] {
            let m = e.matrix().unwrap();
            let cheap = e.inverse().unwrap().matrix().unwrap();
            assert!(cheap.approx_eq(&m.inverse().unwrap(), 1e-12), "{e:?}");
        }
        assert!(Elementary::Scale(vec3(1.0, 0.0, 1.0)).inverse().is_err());
    }

    #[test]
    fn planes_follow_their_points() {
        let m = translate(vec3(1.0, 2.0, 3.0))
            * rotate(0.4, vec3(1.0, 1.0, 0.0)).unwrap()
            * scale(vec3(2.0, 3.0, 0.5));
        // The plane z = 1: (0, 0, 1, −1).
        let plane = transform_plane(&m, crate::math::vec4(0.0, 0.0, 1.0, -1.0)).unwrap();
        for p in [
            vec3(0.0, 0.0, 1.0),
            vec3(5.0, -3.0, 1.0),
            vec3(-2.0, 7.0, 1.0),
        ] {
            let q = m.transform_point(p).unwrap();
            assert!(plane.dot(q.point()).abs() < 1e-12);
        }
        assert!(normal_matrix(&scale(vec3(1.0, 1.0, 0.0))).is_err());
    }

    #[test]
    fn frames_and_handedness() {
        let (o, u, v, n) = (
            vec3(1.0, 2.0, 3.0),
            vec3(0.0, 1.0, 0.0),
            vec3(-1.0, 0.0, 0.0),
            vec3(0.0, 0.0, 1.0),
        );
        let m = frame_to_world(o, u, v, n);
        assert_eq!(
            m.transform_point(vec3(1.0, 0.0, 0.0)),
            Some(vec3(1.0, 3.0, 3.0))
        );
        let back = m.inverse().unwrap();
        assert!(
            (back.transform_point(vec3(1.0, 3.0, 3.0)).unwrap() - vec3(1.0, 0.0, 0.0)).length()
                < 1e-12
        );
        assert_eq!(
            flip_handedness().transform_point(vec3(1.0, 2.0, 3.0)),
            Some(vec3(1.0, 2.0, -3.0))
        );
        assert!((flip_handedness() * flip_handedness()).approx_eq(&Mat4::identity(), 0.0));
    }
}
