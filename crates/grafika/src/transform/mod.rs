//! Homogeneous transforms (slides 174–208): 2D with 3×3 matrices ([`d2`]), 3D with 4×4
//! ([`d3`]), their compositions and inverses, plane (normal) transforms, and changes of
//! coordinate system.
//!
//! Matrices act on column vectors, `P′ = M P`, so a composition applies right to left: `T * R`
//! rotates first, then translates (slide 187). Angles are in radians except where OpenGL's
//! degrees are named ([`d3::rotate_gl`]).

pub mod d2;
pub mod d3;
