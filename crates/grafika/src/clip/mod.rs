//! Clipping (slides 150–173) and homogeneous 3D clipping.
//!
//! - [`point`]: the point test of slide 153.
//! - [`line`](mod@line): four line clippers that must agree — by solving the line–edge equations (the slow
//!   reference, slides 154–157), Cohen–Sutherland with region codes (slides 158–163),
//!   Liang–Barsky for the rectangle and Cyrus–Beck for any convex window (slides 164–169).
//! - [`polygon`]: Sutherland–Hodgman, one window edge at a time (slide 173).
//! - [`conic`]: circles and ellipses: trivial bounding tests, otherwise the visible arcs
//!   (slides 170–171).
//! - [`homogeneous`]: points, lines (Liang–Barsky) and polygons (Sutherland–Hodgman) against
//!   OpenGL's clip volume −w ≤ x, y, z ≤ w and the canonical view volumes, interpolating vertex
//!   attributes.
//!
//! Windows are closed: a point on the window's boundary is inside.

pub mod conic;
pub mod homogeneous;
pub mod line;
pub mod polygon;

use crate::math::Vec2;
pub use crate::transform::d2::Rect as Window;

/// Slide 153: x_min ≤ x ≤ x_max and y_min ≤ y ≤ y_max.
pub fn point(p: Vec2, w: &Window) -> bool {
    (w.x_min..=w.x_max).contains(&p.x) && (w.y_min..=w.y_max).contains(&p.y)
}
