//! OpenGL's projection and viewing matrices (OpenGL 1.5 specification §2.11; GLU 1.3 §4.1).
//!
//! Each returns the matrix that the call multiplies onto the current one. Parameters that the
//! specification rejects (GL_INVALID_VALUE) or that GLU ignores are errors here.

use super::{finite, invalid};
use crate::error::Result;
use crate::math::{vec3, Mat4, Vec3};
use crate::transform::d3;

/// glOrtho(l, r, b, t, n, f). Errors when l = r, b = t or n = f.
pub fn ortho(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> Result<Mat4> {
    finite("glOrtho", &[l, r, b, t, n, f])?;
    if l == r || b == t || n == f {
        return Err(invalid(
            "glOrtho",
            format!("l = r, b = t or n = f in ({l}, {r}, {b}, {t}, {n}, {f})"),
        ));
    }
    Ok(Mat4::from_rows([
        [2.0 / (r - l), 0.0, 0.0, -(r + l) / (r - l)],
        [0.0, 2.0 / (t - b), 0.0, -(t + b) / (t - b)],
        [0.0, 0.0, -2.0 / (f - n), -(f + n) / (f - n)],
        [0.0, 0.0, 0.0, 1.0],
    ]))
}

/// glFrustum(l, r, b, t, n, f). Errors when n ≤ 0, f ≤ 0, l = r, b = t or n = f.
pub fn frustum(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> Result<Mat4> {
    finite("glFrustum", &[l, r, b, t, n, f])?;
    if n <= 0.0 || f <= 0.0 || l == r || b == t || n == f {
        return Err(invalid(
            "glFrustum",
            format!("needs 0 < near ≠ far, l ≠ r, b ≠ t: ({l}, {r}, {b}, {t}, {n}, {f})"),
        ));
    }
    Ok(Mat4::from_rows([
        [2.0 * n / (r - l), 0.0, (r + l) / (r - l), 0.0],
        [0.0, 2.0 * n / (t - b), (t + b) / (t - b), 0.0],
        [0.0, 0.0, -(f + n) / (f - n), -2.0 * f * n / (f - n)],
        [0.0, 0.0, -1.0, 0.0],
    ]))
}

/// gluPerspective(fovy in degrees, aspect, near, far). Errors where GLU leaves the matrix alone
/// (near = far, sin(fovy/2) = 0, aspect = 0).
pub fn perspective(fovy: f64, aspect: f64, n: f64, f: f64) -> Result<Mat4> {
    finite("gluPerspective", &[fovy, aspect, n, f])?;
    let half = (fovy / 2.0).to_radians();
    if f == n || half.sin() == 0.0 || aspect == 0.0 {
        return Err(invalid(
            "gluPerspective",
            format!("({fovy}, {aspect}, {n}, {f}) makes no projection"),
        ));
    }
    let cot = half.cos() / half.sin();
    Ok(Mat4::from_rows([
        [cot / aspect, 0.0, 0.0, 0.0],
        [0.0, cot, 0.0, 0.0],
        [0.0, 0.0, (f + n) / (n - f), 2.0 * f * n / (n - f)],
        [0.0, 0.0, -1.0, 0.0],
    ]))
}

/// gluLookAt(eye, center, up): the eye at `eye` looking at `center`, `up` pointing up.
/// Errors when eye = center or up is parallel to the viewing direction.
pub fn look_at(eye: Vec3, center: Vec3, up: Vec3) -> Result<Mat4> {
    finite(
        "gluLookAt",
        &[
            eye.x, eye.y, eye.z, center.x, center.y, center.z, up.x, up.y, up.z,
        ],
    )?;
    let forward = (center - eye).normalized().ok_or_else(|| {
        invalid(
            "gluLookAt",
            "the eye is at the centre: no viewing direction".into(),
        )
    })?;
    let side = forward.cross(up).normalized().ok_or_else(|| {
        invalid(
            "gluLookAt",
            "up is zero or parallel to the viewing direction".into(),
        )
    })?;
    let true_up = side.cross(forward);
    let rotation = Mat4::from_rows([
        [side.x, side.y, side.z, 0.0],
        [true_up.x, true_up.y, true_up.z, 0.0],
        [-forward.x, -forward.y, -forward.z, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ]);
    Ok(rotation * d3::translate(-eye))
}

/// gluOrtho2D(l, r, b, t) = glOrtho(l, r, b, t, −1, 1).
pub fn ortho_2d(l: f64, r: f64, b: f64, t: f64) -> Result<Mat4> {
    ortho(l, r, b, t, -1.0, 1.0)
}

/// The viewport and depth-range transform from normalized device coordinates to window
/// coordinates (§2.11.1): x_w = (x + 1)·w/2 + x₀, y_w = (y + 1)·h/2 + y₀,
/// z_w = z·(f − n)/2 + (n + f)/2. Errors for a negative width or height.
pub fn window_from_ndc(
    x0: f64,
    y0: f64,
    width: f64,
    height: f64,
    near: f64,
    far: f64,
) -> Result<Mat4> {
    finite("glViewport", &[x0, y0, width, height, near, far])?;
    if width < 0.0 || height < 0.0 {
        return Err(invalid(
            "glViewport",
            format!("negative size {width}×{height}"),
        ));
    }
    // glDepthRange clamps to [0, 1].
    let (n, f) = (near.clamp(0.0, 1.0), far.clamp(0.0, 1.0));
    Ok(Mat4::from_rows([
        [width / 2.0, 0.0, 0.0, x0 + width / 2.0],
        [0.0, height / 2.0, 0.0, y0 + height / 2.0],
        [0.0, 0.0, (f - n) / 2.0, (n + f) / 2.0],
        [0.0, 0.0, 0.0, 1.0],
    ]))
}

/// The eye direction the default OpenGL camera looks along (−z).
pub const LOOK_DIRECTION: Vec3 = vec3(0.0, 0.0, -1.0);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_parameters_are_errors() {
        assert!(ortho(1.0, 1.0, 0.0, 1.0, 0.0, 1.0).is_err());
        assert!(frustum(-1.0, 1.0, -1.0, 1.0, 0.0, 10.0).is_err());
        assert!(frustum(-1.0, 1.0, -1.0, 1.0, 2.0, 2.0).is_err());
        assert!(perspective(0.0, 1.0, 1.0, 10.0).is_err());
        assert!(perspective(60.0, 1.0, f64::NAN, 10.0).is_err());
        assert!(look_at(
            vec3(0.0, 0.0, 1.0),
            vec3(0.0, 0.0, 1.0),
            vec3(0.0, 1.0, 0.0)
        )
        .is_err());
        assert!(look_at(
            vec3(0.0, 0.0, 1.0),
            vec3(0.0, 0.0, 0.0),
            vec3(0.0, 0.0, 5.0)
        )
        .is_err());
        assert!(window_from_ndc(0.0, 0.0, -1.0, 10.0, 0.0, 1.0).is_err());
    }

    #[test]
    fn frustum_maps_its_corners_to_the_cube() {
        let m = frustum(-2.0, 1.0, -1.0, 3.0, 1.5, 20.0).unwrap();
        let near_corner = m.transform_point(vec3(-2.0, -1.0, -1.5)).unwrap();
        assert!((near_corner - vec3(-1.0, -1.0, -1.0)).length() < 1e-12);
        let far_corner = m
            .transform_point(vec3(1.0 * 20.0 / 1.5, 3.0 * 20.0 / 1.5, -20.0))
            .unwrap();
        assert!((far_corner - vec3(1.0, 1.0, 1.0)).length() < 1e-12);
        let v = window_from_ndc(10.0, 20.0, 640.0, 480.0, 0.0, 1.0).unwrap();
        assert_eq!(
            v.transform_point(vec3(-1.0, -1.0, -1.0)),
            Some(vec3(10.0, 20.0, 0.0))
        );
        assert_eq!(
            v.transform_point(vec3(1.0, 1.0, 1.0)),
            Some(vec3(650.0, 500.0, 1.0))
        );
    }

    #[test]
    fn look_at_puts_the_eye_at_the_origin_looking_down_minus_z() {
        let (eye, center) = (vec3(3.0, 4.0, 5.0), vec3(-1.0, 0.0, 2.0));
        let m = look_at(eye, center, vec3(0.0, 1.0, 0.0)).unwrap();
        assert!(m.transform_point(eye).unwrap().length() < 1e-12);
        let dir = m.transform_point(center).unwrap().normalized().unwrap();
        assert!((dir - LOOK_DIRECTION).length() < 1e-12);
    }
}
