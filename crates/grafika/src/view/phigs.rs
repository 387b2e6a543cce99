//! The PHIGS-style view specification (slides 254–262, 275–278) and its normalizing
//! transforms, after Foley, van Dam, Feiner and Hughes §6.5.
//!
//! The view plane passes through the view reference point VRP with normal VPN; the viewing
//! reference coordinate system (VRC) has its origin at VRP, n along VPN, v along the projection
//! of VUP onto the plane, and u completing a right-handed u, v, n. The window
//! [u_min, u_max] × [v_min, v_max], the projection reference point PRP and the front and back
//! planes n = F and n = B (F > B) are given in VRC. A perspective projection has its centre at
//! PRP; a parallel one projects along DOP = CW − PRP, CW being the window's centre.
//!
//! [`ViewSpec::normalizing`] maps the view volume onto the canonical one: for parallel
//! projection the box −1 ≤ x, y ≤ 1, −1 ≤ z ≤ 0 (N_par = S_par T_par SH_par R T(−VRP)); for
//! perspective the frustum x = ±z, y = ±z, −1 ≤ z ≤ z_min (N_per = S_per SH_par T(−PRP) R
//! T(−VRP)). [`perspective_to_parallel`] is slide 309's matrix taking the perspective canonical
//! volume onto the parallel one.

use super::{finite, invalid};
use crate::error::Result;
use crate::math::{vec3, Mat4, Vec3};
use crate::transform::d3;

/// Parallel or perspective.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Projection {
    /// Projectors parallel to DOP = CW − PRP.
    Parallel,
    /// Projectors through PRP.
    Perspective,
}

/// A 3D view specification.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ViewSpec {
    /// View reference point (world).
    pub vrp: Vec3,
    /// View-plane normal (world).
    pub vpn: Vec3,
    /// View-up vector (world).
    pub vup: Vec3,
    /// Projection reference point (VRC).
    pub prp: Vec3,
    /// Window on the view plane (VRC): u_min, u_max, v_min, v_max.
    pub window: [f64; 4],
    /// Front clipping plane n = F (VRC).
    pub front: f64,
    /// Back clipping plane n = B (VRC), B < F.
    pub back: f64,
    /// The projection.
    pub projection: Projection,
}

impl ViewSpec {
    /// The VRC axes u, v, n in world coordinates. Errors for a zero VPN or a VUP parallel to it.
    pub fn axes(&self) -> Result<(Vec3, Vec3, Vec3)> {
        let n = self
            .vpn
            .normalized()
            .ok_or_else(|| invalid("VPN", "the view-plane normal is zero".into()))?;
        let u = self.vup.cross(n).normalized().ok_or_else(|| {
            invalid(
                "VUP",
                "the view-up vector is zero or parallel to VPN".into(),
            )
        })?;
        Ok((u, n.cross(u), n))
    }

    fn check(&self) -> Result<()> {
        let [umin, umax, vmin, vmax] = self.window;
        let p = [self.vrp, self.vpn, self.vup, self.prp];
        finite(
            "view specification",
            &[umin, umax, vmin, vmax, self.front, self.back],
        )?;
        if !p.iter().all(|v| v.is_finite()) {
            return Err(invalid(
                "view specification",
                "VRP, VPN, VUP and PRP must be finite".into(),
            ));
        }
        if umin >= umax || vmin >= vmax {
            return Err(invalid(
                "window",
                format!("[{umin}, {umax}] × [{vmin}, {vmax}] is empty"),
            ));
        }
        if self.front <= self.back {
            return Err(invalid(
                "clipping planes",
                format!(
                    "front F = {} must be in front of back B = {}",
                    self.front, self.back
                ),
            ));
        }
        match self.projection {
            Projection::Perspective if self.prp.z <= self.front => Err(invalid(
                "PRP",
                format!(
                    "the centre of projection (n = {}) must be in front of the front plane F = {}",
                    self.prp.z, self.front
                ),
            )),
            Projection::Parallel if self.dop().z == 0.0 => Err(invalid(
                "PRP",
                "DOP = CW − PRP is parallel to the view plane".into(),
            )),
            _ => Ok(()),
        }
    }

    /// The window's centre CW (VRC).
    pub fn window_centre(&self) -> Vec3 {
        let [umin, umax, vmin, vmax] = self.window;
        vec3((umin + umax) / 2.0, (vmin + vmax) / 2.0, 0.0)
    }

    /// The direction of projection DOP = CW − PRP (VRC).
    pub fn dop(&self) -> Vec3 {
        self.window_centre() - self.prp
    }

    /// R · T(−VRP): world into VRC.
    pub fn vrc_from_world(&self) -> Result<Mat4> {
        let (u, v, n) = self.axes()?;
        let r = Mat4::from_rows([
            [u.x, u.y, u.z, 0.0],
            [v.x, v.y, v.z, 0.0],
            [n.x, n.y, n.z, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ]);
        Ok(r * d3::translate(-self.vrp))
    }

    /// SH_par: the shear that makes the view volume's centre line parallel to the n axis.
    fn shear(&self) -> Mat4 {
        let dop = self.dop();
        d3::shear_xy(-dop.x / dop.z, -dop.y / dop.z)
    }

    /// The perspective canonical volume's front plane z_min = −(vrp′_z + F)/(vrp′_z + B), where
    /// vrp′_z = −PRP_n.
    pub fn z_min(&self) -> f64 {
        let vz = -self.prp.z;
        -(vz + self.front) / (vz + self.back)
    }

    /// N_par or N_per: the view volume onto the canonical volume of its projection.
    pub fn normalizing(&self) -> Result<Mat4> {
        self.check()?;
        let [umin, umax, vmin, vmax] = self.window;
        let vrc = self.vrc_from_world()?;
        Ok(match self.projection {
            Projection::Parallel => {
                let t_par = d3::translate(vec3(
                    -(umax + umin) / 2.0,
                    -(vmax + vmin) / 2.0,
                    -self.front,
                ));
                let s_par = d3::scale(vec3(
                    2.0 / (umax - umin),
                    2.0 / (vmax - vmin),
                    1.0 / (self.front - self.back),
                ));
                s_par * t_par * self.shear() * vrc
            }
            Projection::Perspective => {
                let vz = -self.prp.z;
                let d = vz + self.back;
                let s_per = d3::scale(vec3(
                    2.0 * vz / ((umax - umin) * d),
                    2.0 * vz / ((vmax - vmin) * d),
                    -1.0 / d,
                ));
                s_per * self.shear() * d3::translate(-self.prp) * vrc
            }
        })
    }

    /// The view volume's eight corners in world coordinates: the window's corners carried to the
    /// front plane (first four) and to the back plane, along the projectors.
    pub fn corners(&self) -> Result<[Vec3; 8]> {
        self.check()?;
        let (u, v, n) = self.axes()?;
        let [umin, umax, vmin, vmax] = self.window;
        let mut out = [Vec3::default(); 8];
        let mut k = 0;
        for plane in [self.front, self.back] {
            for (wu, wv) in [(umin, vmin), (umax, vmin), (umax, vmax), (umin, vmax)] {
                let w = vec3(wu, wv, 0.0);
                let p = match self.projection {
                    // Along DOP from the window point to n = plane.
                    Projection::Parallel => w + self.dop() * (plane / self.dop().z),
                    // On the ray from PRP through the window point.
                    Projection::Perspective => {
                        self.prp + (w - self.prp) * ((self.prp.z - plane) / self.prp.z)
                    }
                };
                out[k] = self.vrp + u * p.x + v * p.y + n * p.z;
                k += 1;
            }
        }
        Ok(out)
    }
}

/// Slide 309: the matrix taking the perspective canonical volume (x = ±z, y = ±z,
/// −1 ≤ z ≤ z_min) onto the parallel one (−1 ≤ x, y ≤ 1, −1 ≤ z ≤ 0), so depth can be compared
/// along parallel projectors. Errors for z_min = −1 (a volume of no depth) or z_min ≥ 0.
pub fn perspective_to_parallel(z_min: f64) -> Result<Mat4> {
    finite("z_min", &[z_min])?;
    if z_min <= -1.0 || z_min >= 0.0 {
        return Err(invalid(
            "z_min",
            format!("{z_min}: must be between −1 and 0"),
        ));
    }
    let k = 1.0 + z_min;
    Ok(Mat4::from_rows([
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0 / k, -z_min / k],
        [0.0, 0.0, -1.0, 0.0],
    ]))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(projection: Projection) -> ViewSpec {
        ViewSpec {
            vrp: vec3(0.0, 0.0, 0.0),
            vpn: vec3(0.0, 0.0, 1.0),
            vup: vec3(0.0, 1.0, 0.0),
            prp: vec3(8.0, 6.0, 84.0),
            window: [-50.0, 50.0, -50.0, 50.0],
            front: 60.0,
            back: -50.0,
            projection,
        }
    }

    #[test]
    fn bad_specifications_are_errors() {
        let mut s = spec(Projection::Perspective);
        s.vpn = vec3(0.0, 0.0, 0.0);
        assert!(s.normalizing().is_err());
        let mut s = spec(Projection::Perspective);
        s.vup = vec3(0.0, 0.0, 2.0);
        assert!(s.normalizing().is_err());
        let mut s = spec(Projection::Perspective);
        s.front = s.back;
        assert!(s.normalizing().is_err());
        let mut s = spec(Projection::Perspective);
        s.prp.z = 10.0;
        assert!(s.normalizing().is_err());
        let mut s = spec(Projection::Parallel);
        s.prp = vec3(0.0, 0.0, 0.0);
        assert!(s.normalizing().is_err());
        s.prp = vec3(f64::NAN, 0.0, 1.0);
        assert!(s.normalizing().is_err());
        assert!(perspective_to_parallel(-1.0).is_err());
    }

    #[test]
    fn slide_309_maps_the_canonical_frusta() {
        // (x, y, z) goes to (x/−z, y/−z, (z − z_min)/((1 + z_min)(−z))).
        let z_min = -0.3;
        let m = perspective_to_parallel(z_min).unwrap();
        for (p, q) in [
            (vec3(z_min, -z_min, z_min), vec3(-1.0, 1.0, 0.0)),
            (vec3(-1.0, 1.0, -1.0), vec3(-1.0, 1.0, -1.0)),
            (vec3(0.0, 0.0, z_min), vec3(0.0, 0.0, 0.0)),
        ] {
            assert!(
                (m.transform_point(p).unwrap() - q).length() < 1e-12,
                "{p:?}"
            );
        }
    }
}
