//! 2D homogeneous transforms as 3×3 matrices (slides 178–195).

use crate::error::{Error, Result};
use crate::math::{Mat3, Vec2};

/// T(dx, dy).
pub fn translate(dx: f64, dy: f64) -> Mat3 {
    Mat3::from_rows([[1.0, 0.0, dx], [0.0, 1.0, dy], [0.0, 0.0, 1.0]])
}

/// S(sx, sy) about the origin.
pub fn scale(sx: f64, sy: f64) -> Mat3 {
    Mat3::from_rows([[sx, 0.0, 0.0], [0.0, sy, 0.0], [0.0, 0.0, 1.0]])
}

/// R(ζ) about the origin, counter-clockwise (slide 184).
pub fn rotate(angle: f64) -> Mat3 {
    let (s, c) = angle.sin_cos();
    Mat3::from_rows([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
}

/// SH_x(a): x′ = x + a·y (slide 185).
pub fn shear_x(a: f64) -> Mat3 {
    Mat3::from_rows([[1.0, a, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
}

/// SH_y(b): y′ = y + b·x (slide 185).
pub fn shear_y(b: f64) -> Mat3 {
    Mat3::from_rows([[1.0, 0.0, 0.0], [b, 1.0, 0.0], [0.0, 0.0, 1.0]])
}

/// Rotation by ζ about the point p: T(p) R(ζ) T(−p) (slide 187).
pub fn rotate_about(p: Vec2, angle: f64) -> Mat3 {
    translate(p.x, p.y) * rotate(angle) * translate(-p.x, -p.y)
}

/// Scaling about the point p: T(p) S(sx, sy) T(−p) (slide 188).
pub fn scale_about(p: Vec2, sx: f64, sy: f64) -> Mat3 {
    translate(p.x, p.y) * scale(sx, sy) * translate(-p.x, -p.y)
}

/// An axis-aligned rectangle [x_min, x_max] × [y_min, y_max].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rect {
    /// Left.
    pub x_min: f64,
    /// Bottom.
    pub y_min: f64,
    /// Right.
    pub x_max: f64,
    /// Top.
    pub y_max: f64,
}

impl Rect {
    /// A rectangle; errors unless the bounds are finite and x_min < x_max, y_min < y_max.
    pub fn new(x_min: f64, y_min: f64, x_max: f64, y_max: f64) -> Result<Rect> {
        let ok = [x_min, y_min, x_max, y_max].iter().all(|v| v.is_finite())
            && x_min < x_max
            && y_min < y_max;
        if !ok {
            return Err(Error::Invalid {
                what: "rectangle",
                detail: format!(
                    "[{x_min}, {x_max}] × [{y_min}, {y_max}]: needs finite bounds with min < max"
                ),
            });
        }
        Ok(Rect {
            x_min,
            y_min,
            x_max,
            y_max,
        })
    }
}

/// The window-to-viewport transform (slides 189–192): T(u_min, v_min) S(Δu/Δx, Δv/Δy)
/// T(−x_min, −y_min), mapping `window` (world coordinates) onto `viewport` (screen).
pub fn window_to_viewport(window: &Rect, viewport: &Rect) -> Mat3 {
    let sx = (viewport.x_max - viewport.x_min) / (window.x_max - window.x_min);
    let sy = (viewport.y_max - viewport.y_min) / (window.y_max - window.y_min);
    translate(viewport.x_min, viewport.y_min)
        * scale(sx, sy)
        * translate(-window.x_min, -window.y_min)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::vec2;

    #[test]
    fn slide_187_closed_form() {
        let (p, z) = (vec2(3.0, -2.0), 0.7f64);
        let (s, c) = z.sin_cos();
        let closed = Mat3::from_rows([
            [c, -s, p.x * (1.0 - c) + p.y * s],
            [s, c, p.y * (1.0 - c) - p.x * s],
            [0.0, 0.0, 1.0],
        ]);
        assert!(rotate_about(p, z).approx_eq(&closed, 1e-12));
        assert!((rotate_about(p, z).transform_affine(p) - p).length() < 1e-12);
    }

    #[test]
    fn slide_192_window_to_viewport() {
        let w = Rect::new(-2.0, 1.0, 6.0, 5.0).unwrap();
        let v = Rect::new(10.0, 20.0, 410.0, 220.0).unwrap();
        let m = window_to_viewport(&w, &v);
        let p = vec2(1.5, 2.25);
        let expected = vec2(
            (p.x - w.x_min) * 400.0 / 8.0 + 10.0,
            (p.y - w.y_min) * 200.0 / 4.0 + 20.0,
        );
        let got = m.transform_affine(p);
        assert!((got - expected).length() < 1e-12);
        assert!(Rect::new(0.0, 0.0, 0.0, 1.0).is_err());
        assert!(Rect::new(0.0, f64::NAN, 1.0, 1.0).is_err());
    }
}
