//! Projections and viewing (slides 209–278, 308–309).
//!
//! - [`gl`]: OpenGL's and GLU's matrices exactly as the specification and GLU define them —
//!   glOrtho, glFrustum, gluPerspective, gluLookAt, gluOrtho2D, and the viewport and depth-range
//!   transform — checked against Mesa's own matrices.
//! - [`projection`]: the course's projection matrices: perspective onto z = d and onto z = 0,
//!   orthographic, the general M_gen(z_p, Q, d) of slides 270–274, axonometric, isometric,
//!   oblique (cavalier, cabinet), and the 1-, 2- and 3-point perspective set-ups.
//! - [`phigs`]: the PHIGS-style view specification (VRP, VPN, VUP, PRP, window, front and back
//!   planes) with its normalizing transforms into the canonical view volumes.

pub mod gl;
pub mod phigs;
pub mod projection;

use crate::error::{Error, Result};

/// An error for a parameter set that makes no projection.
pub(crate) fn invalid(what: &'static str, detail: String) -> Error {
    Error::Invalid { what, detail }
}

/// Errors unless every value is finite.
pub(crate) fn finite(what: &'static str, values: &[f64]) -> Result<()> {
    if values.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(invalid(
            what,
            format!("{values:?}: parameters must be finite"),
        ))
    }
}
