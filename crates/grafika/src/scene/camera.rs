//! The scene's camera: one ray through each pixel centre (`docs/scene-format.md`, "Camera"),
//! and the same frame as a map from world points to pixel coordinates for the polygon
//! algorithms.

use crate::math::Vec3;

/// How the camera projects.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Projection {
    /// A pinhole with this vertical field of view.
    Perspective {
        /// Degrees, in (0, 180).
        vfov_deg: f64,
    },
    /// Parallel rays; the view is `height` tall.
    Orthographic {
        /// World units.
        height: f64,
    },
}

/// The camera of a scene.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// The eye point.
    pub eye: Vec3,
    /// The point looked at.
    pub look_at: Vec3,
    /// The up direction.
    pub up: Vec3,
    /// The projection.
    pub projection: Projection,
}

/// A ray: origin and unit direction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ray {
    /// Where it starts.
    pub origin: Vec3,
    /// Its unit direction.
    pub dir: Vec3,
}

impl Ray {
    /// The point at parameter `t`.
    pub fn at(&self, t: f64) -> Vec3 {
        self.origin + self.dir * t
    }
}

/// The camera set up for a `width` × `height` picture.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct View {
    /// The eye.
    pub eye: Vec3,
    /// Forward (unit).
    pub f: Vec3,
    /// Right (unit).
    pub r: Vec3,
    /// Up (unit).
    pub u: Vec3,
    /// Half the view's width and height: tangents for perspective, world units for
    /// orthographic.
    pub sx: f64,
    /// See `sx`.
    pub sy: f64,
    /// Whether the projection is perspective.
    pub perspective: bool,
    /// The picture's width in pixels.
    pub width: u32,
    /// The picture's height in pixels.
    pub height: u32,
}

impl Camera {
    /// Orbits the eye about the point looked at: `yaw` degrees about the up direction, then
    /// `pitch` degrees about the view's right direction (for a `size` picture) — but not over
    /// the pole: a pitch that would bring the view within about 6° of up is left out.
    pub fn orbit(&mut self, yaw: f64, pitch: f64, size: (u32, u32)) {
        let v = self.view(size.0, size.1);
        let up = self.up.normalized().unwrap_or(v.u);
        let turned = rotate(self.eye - self.look_at, up, yaw);
        let pitched = rotate(turned, v.r, pitch);
        let next = if pitched
            .normalized()
            .is_some_and(|p| p.dot(up).abs() < 0.995)
        {
            pitched
        } else {
            turned
        };
        self.eye = self.look_at + next;
    }

    /// The camera's frame for a `width` × `height` picture. The scene reader has checked that
    /// the frame exists (look_at ≠ eye, up not along the view).
    pub fn view(&self, width: u32, height: u32) -> View {
        let f = (self.look_at - self.eye)
            .normalized()
            .unwrap_or(crate::math::vec3(0.0, 0.0, -1.0));
        let r = f
            .cross(self.up)
            .normalized()
            .unwrap_or(crate::math::vec3(1.0, 0.0, 0.0));
        let u = r.cross(f);
        let aspect = f64::from(width) / f64::from(height);
        let (sy, perspective) = match self.projection {
            Projection::Perspective { vfov_deg } => ((vfov_deg.to_radians() / 2.0).tan(), true),
            Projection::Orthographic { height } => (height / 2.0, false),
        };
        View {
            eye: self.eye,
            f,
            r,
            u,
            sx: sy * aspect,
            sy,
            perspective,
            width,
            height,
        }
    }
}

impl View {
    /// The ray through the point (x, y) of the picture, in pixels from its top-left corner
    /// (the centre of pixel (i, j) is (i + 0.5, j + 0.5)).
    #[inline]
    pub fn ray_at(&self, x: f64, y: f64) -> Ray {
        let px = (2.0 * x / f64::from(self.width) - 1.0) * self.sx;
        let py = (1.0 - 2.0 * y / f64::from(self.height)) * self.sy;
        if self.perspective {
            let d = self.f + self.r * px + self.u * py;
            Ray {
                origin: self.eye,
                dir: d * (1.0 / d.length()),
            }
        } else {
            Ray {
                origin: self.eye + self.r * px + self.u * py,
                dir: self.f,
            }
        }
    }

    /// The ray through the centre of pixel (i, j), row 0 at the top.
    #[inline]
    pub fn ray(&self, i: u32, j: u32) -> Ray {
        self.ray_at(f64::from(i) + 0.5, f64::from(j) + 0.5)
    }

    /// A world point in eye coordinates: along right, up and forward.
    #[inline]
    pub fn to_eye(&self, p: Vec3) -> Vec3 {
        let d = p - self.eye;
        crate::math::vec3(d.dot(self.r), d.dot(self.u), d.dot(self.f))
    }

    /// An eye-space point (forward distance `e.z` > 0 for perspective) in pixel coordinates
    /// from the top-left corner: the inverse of [`View::ray_at`].
    #[inline]
    pub fn to_pixel(&self, e: Vec3) -> (f64, f64) {
        let (px, py) = if self.perspective {
            (e.x / e.z, e.y / e.z)
        } else {
            (e.x, e.y)
        };
        (
            (px / self.sx + 1.0) * f64::from(self.width) / 2.0,
            (1.0 - py / self.sy) * f64::from(self.height) / 2.0,
        )
    }
}

/// `v` turned by `degrees` about the unit `axis` (Rodrigues).
fn rotate(v: Vec3, axis: Vec3, degrees: f64) -> Vec3 {
    let (s, c) = degrees.to_radians().sin_cos();
    v * c + axis.cross(v) * s + axis * (axis.dot(v) * (1.0 - c))
}
