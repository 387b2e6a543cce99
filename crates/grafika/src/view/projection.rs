//! The course's projection matrices (slides 239–274).

use super::{finite, invalid};
use crate::error::Result;
use crate::math::{vec3, Mat4, Vec3};
use crate::transform::d3;

/// M_per: perspective onto the plane z = d with the centre of projection at the origin
/// (slide 266): (x, y, z, 1) ↦ (x, y, z, z/d). Errors for d = 0.
pub fn perspective_plane_d(d: f64) -> Result<Mat4> {
    finite("M_per", &[d])?;
    if d == 0.0 {
        return Err(invalid(
            "M_per",
            "d = 0: the plane passes through the centre of projection".into(),
        ));
    }
    Ok(Mat4::from_rows([
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0 / d, 0.0],
    ]))
}

/// M′_per: perspective onto the plane z = 0 with the centre of projection at z = −d
/// (slide 268): (x, y, z, 1) ↦ (x, y, 0, z/d + 1). Errors for d = 0.
pub fn perspective_plane_0(d: f64) -> Result<Mat4> {
    finite("M'_per", &[d])?;
    if d == 0.0 {
        return Err(invalid(
            "M'_per",
            "d = 0: the centre of projection is on the plane".into(),
        ));
    }
    Ok(Mat4::from_rows([
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 0.0, 0.0],
        [0.0, 0.0, 1.0 / d, 1.0],
    ]))
}

/// M_ort: orthographic projection onto z = 0 (slide 269).
pub fn orthographic() -> Mat4 {
    Mat4::from_rows([
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 0.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ])
}

/// M_gen(z_p, Q, (d_x, d_y, d_z)) (slides 270–274): projection onto the plane z = z_p from the
/// centre of projection at (0, 0, z_p) + Q·(d_x, d_y, d_z); `q` = ∞ gives the parallel
/// projection along (d_x, d_y, d_z). It contains M_per (z_p = d, Q = d, d = (0, 0, −1)), M′_per
/// (z_p = 0, Q = d) and M_ort (z_p = 0, Q = ∞). Errors for d_z = 0 or Q = 0.
pub fn general(z_p: f64, q: f64, d: Vec3) -> Result<Mat4> {
    finite("M_gen", &[z_p, d.x, d.y, d.z])?;
    if q.is_nan() || q == 0.0 || d.z == 0.0 {
        return Err(invalid(
            "M_gen",
            format!(
                "z_p = {z_p}, Q = {q}, d = ({}, {}, {}): needs Q ≠ 0 and d_z ≠ 0",
                d.x, d.y, d.z
            ),
        ));
    }
    let (ax, ay) = (d.x / d.z, d.y / d.z);
    // 1/(Q·d_z), which is 0 for a parallel projection.
    let k = if q.is_infinite() {
        0.0
    } else {
        1.0 / (q * d.z)
    };
    Ok(Mat4::from_rows([
        [1.0, 0.0, -ax, z_p * ax],
        [0.0, 1.0, -ay, z_p * ay],
        [0.0, 0.0, -z_p * k, z_p * z_p * k + z_p],
        [0.0, 0.0, -k, z_p * k + 1.0],
    ]))
}

/// The three principal orthographic views (slide 246).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Principal {
    /// Looking along −z.
    Front,
    /// Looking down along −y.
    Top,
    /// Looking along −x (from the right).
    Side,
}

/// An orthographic front, top or side view: the rotation bringing that view direction onto −z,
/// then M_ort.
pub fn principal(view: Principal) -> Mat4 {
    let r = match view {
        Principal::Front => Mat4::identity(),
        Principal::Top => d3::rotate_x(std::f64::consts::FRAC_PI_2),
        Principal::Side => d3::rotate_y(-std::f64::consts::FRAC_PI_2),
    };
    orthographic() * r
}

/// An axonometric projection (slide 249): rotate about y by `about_y`, then about x by
/// `about_x`, then project orthographically.
pub fn axonometric(about_y: f64, about_x: f64) -> Mat4 {
    orthographic() * d3::rotate_x(about_x) * d3::rotate_y(about_y)
}

/// The isometric projection seen from the octant (s_x, s_y, s_z), each ±1 — the eight
/// directions with |d_x| = |d_y| = |d_z| (slide 249): the view rotation that brings the
/// direction (s_x, s_y, s_z) onto +z (so the viewer looks along −(s_x, s_y, s_z)) with y kept
/// upright, then M_ort. The three axes are foreshortened equally, by √(2/3).
pub fn isometric(sx: f64, sy: f64, sz: f64) -> Result<Mat4> {
    for s in [sx, sy, sz] {
        if s != 1.0 && s != -1.0 {
            return Err(invalid(
                "isometric direction",
                format!("({sx}, {sy}, {sz}): each component must be +1 or −1"),
            ));
        }
    }
    let view = super::gl::look_at(vec3(sx, sy, sz), vec3(0.0, 0.0, 0.0), vec3(0.0, 1.0, 0.0))?;
    // look_at also moves the eye to the origin; a parallel projection does not care, so keep
    // only its rotation.
    let mut rotation = view;
    rotation.m[12] = 0.0;
    rotation.m[13] = 0.0;
    rotation.m[14] = 0.0;
    Ok(orthographic() * rotation)
}

/// An oblique parallel projection onto z = 0 (slides 251–253) whose projectors meet the plane at
/// `alpha`; the z axis appears at angle `phi` with length 1/tan α: x′ = x + z·cos φ/tan α,
/// y′ = y + z·sin φ/tan α. Errors unless 0 < α < 90°.
pub fn oblique(alpha: f64, phi: f64) -> Result<Mat4> {
    finite("oblique projection", &[alpha, phi])?;
    if !(alpha > 0.0 && alpha < std::f64::consts::FRAC_PI_2) {
        return Err(invalid(
            "oblique projection",
            format!("α = {alpha} rad must be between 0 and π/2"),
        ));
    }
    let l = 1.0 / alpha.tan();
    Ok(Mat4::from_rows([
        [1.0, 0.0, l * phi.cos(), 0.0],
        [0.0, 1.0, l * phi.sin(), 0.0],
        [0.0, 0.0, 0.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ]))
}

/// The cavalier projection (slide 252): projectors at 45°, so lengths along z are kept.
pub fn cavalier(phi: f64) -> Result<Mat4> {
    oblique(std::f64::consts::FRAC_PI_4, phi)
}

/// The cabinet projection (slide 253): projectors at arctan 2 ≈ 63.4°, z lengths halved.
pub fn cabinet(phi: f64) -> Result<Mat4> {
    oblique(2f64.atan(), phi)
}

/// A camera for an n-point perspective of an axis-aligned object around the origin (slides
/// 242–244): n = 1 faces it (only the z axis converges), n = 2 turns it 30° about y (x and z
/// converge), n = 3 also tilts it 25° about x (all three converge). The object is moved to
/// `distance` in front of the eye; combine with a perspective matrix. Errors unless n is 1, 2
/// or 3.
pub fn n_point_view(n: u32, distance: f64) -> Result<Mat4> {
    let turn = match n {
        1 => Mat4::identity(),
        2 => d3::rotate_y(30f64.to_radians()),
        3 => d3::rotate_x(25f64.to_radians()) * d3::rotate_y(30f64.to_radians()),
        _ => {
            return Err(invalid(
                "perspective set-up",
                format!("{n}-point: only 1, 2 or 3 principal vanishing points exist"),
            ))
        }
    };
    Ok(d3::translate(vec3(0.0, 0.0, -distance)) * turn)
}

/// Foley's house, the course's object for projections: a pentagonal front at z = 0 (x from 0
/// to 16, the eaves at y = 10, the ridge at y = 16), the back at z = −24; its 10 vertices (the
/// front's five, then the back's) and 15 edges.
pub fn house() -> (Vec<Vec3>, Vec<(usize, usize)>) {
    let front = [
        (0.0, 0.0),
        (16.0, 0.0),
        (16.0, 10.0),
        (8.0, 16.0),
        (0.0, 10.0),
    ];
    let mut v: Vec<Vec3> = front.iter().map(|&(x, y)| vec3(x, y, 0.0)).collect();
    v.extend(front.iter().map(|&(x, y)| vec3(x, y, -24.0)));
    let mut e = Vec::new();
    for i in 0..5 {
        e.push((i, (i + 1) % 5));
        e.push((5 + i, 5 + (i + 1) % 5));
        e.push((i, 5 + i));
    }
    (v, e)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn m_gen_contains_the_special_cases() {
        let d = 2.5;
        let down = vec3(0.0, 0.0, -1.0);
        assert!(general(d, d, down)
            .unwrap()
            .approx_eq(&perspective_plane_d(d).unwrap(), 1e-15));
        assert!(general(0.0, d, down)
            .unwrap()
            .approx_eq(&perspective_plane_0(d).unwrap(), 1e-15));
        assert!(general(0.0, f64::INFINITY, down)
            .unwrap()
            .approx_eq(&orthographic(), 1e-15));
        assert!(general(1.0, 2.0, vec3(1.0, 0.0, 0.0)).is_err());
        assert!(general(1.0, 0.0, down).is_err());
        assert!(perspective_plane_d(0.0).is_err());
    }

    #[test]
    fn the_course_projections_project() {
        // M_per sends (x, y, z) to (x·d/z, y·d/z, d).
        let p = perspective_plane_d(2.0)
            .unwrap()
            .transform_point(vec3(3.0, 4.0, 8.0))
            .unwrap();
        assert!((p - vec3(0.75, 1.0, 2.0)).length() < 1e-12);
        // Cavalier keeps z lengths, cabinet halves them.
        let cav = cavalier(0.5)
            .unwrap()
            .transform_point(vec3(0.0, 0.0, 1.0))
            .unwrap();
        let cab = cabinet(0.5)
            .unwrap()
            .transform_point(vec3(0.0, 0.0, 1.0))
            .unwrap();
        assert!((cav.length() - 1.0).abs() < 1e-12 && (cab.length() - 0.5).abs() < 1e-12);
        assert!(oblique(0.0, 0.0).is_err());
    }

    #[test]
    fn isometric_foreshortens_every_axis_alike_in_all_eight_directions() {
        for sx in [-1.0, 1.0] {
            for sy in [-1.0, 1.0] {
                for sz in [-1.0, 1.0] {
                    let m = isometric(sx, sy, sz).unwrap();
                    for axis in [
                        vec3(1.0, 0.0, 0.0),
                        vec3(0.0, 1.0, 0.0),
                        vec3(0.0, 0.0, 1.0),
                    ] {
                        let l = m.transform_direction(axis).length();
                        assert!(
                            (l - (2.0f64 / 3.0).sqrt()).abs() < 1e-12,
                            "{sx} {sy} {sz}: {l}"
                        );
                    }
                }
            }
        }
        assert!(isometric(1.0, 0.5, 1.0).is_err());
        assert!(n_point_view(4, 5.0).is_err());
    }
}
