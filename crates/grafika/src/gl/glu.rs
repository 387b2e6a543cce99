//! GLU's matrix helpers and projections (GLU 1.3 §4): gluOrtho2D, gluPerspective, gluLookAt
//! multiply the current matrix, as GLU does; gluProject and gluUnProject map between object and
//! window coordinates; gluErrorString names the errors.

use super::consts as gl;
use super::Context;
use crate::math::{vec3, vec4, Mat4, Vec3};
use crate::view;

impl Context {
    /// gluOrtho2D(left, right, bottom, top).
    pub fn glu_ortho_2d(&mut self, l: f64, r: f64, b: f64, t: f64) {
        self.ortho(l, r, b, t, -1.0, 1.0);
    }

    /// gluPickMatrix(x, y, width, height, viewport): the projection that maps the
    /// `width` × `height` window region centred at (x, y) onto the whole viewport (multiplied
    /// onto the current matrix); nothing for a region that is not positive.
    pub fn glu_pick_matrix(&mut self, x: f64, y: f64, width: f64, height: f64, viewport: [i32; 4]) {
        if width.is_nan() || height.is_nan() || width <= 0.0 || height <= 0.0 {
            return;
        }
        let [vx, vy, vw, vh] = viewport.map(f64::from);
        self.translate(
            (vw - 2.0 * (x - vx)) / width,
            (vh - 2.0 * (y - vy)) / height,
            0.0,
        );
        self.scale(vw / width, vh / height, 1.0);
    }

    /// gluPerspective(fovy, aspect, near, far); does nothing for parameters GLU ignores.
    pub fn glu_perspective(&mut self, fovy: f64, aspect: f64, near: f64, far: f64) {
        if let Ok(m) = view::gl::perspective(fovy, aspect, near, far) {
            self.mult_matrix(m.m);
        }
    }

    /// gluLookAt(eye, center, up); does nothing when eye = center or up is along the view.
    #[allow(clippy::too_many_arguments)]
    pub fn glu_look_at(
        &mut self,
        ex: f64,
        ey: f64,
        ez: f64,
        cx: f64,
        cy: f64,
        cz: f64,
        ux: f64,
        uy: f64,
        uz: f64,
    ) {
        if let Ok(m) = view::gl::look_at(vec3(ex, ey, ez), vec3(cx, cy, cz), vec3(ux, uy, uz)) {
            self.mult_matrix(m.m);
        }
    }
}

/// gluProject: object coordinates to window coordinates under `modelview`, `projection` and
/// `viewport` (x, y, width, height); `None` where w = 0.
pub fn project(p: Vec3, modelview: &Mat4, projection: &Mat4, viewport: [i32; 4]) -> Option<Vec3> {
    let clip = *projection * (*modelview * p.point());
    let ndc = clip.project()?;
    Some(vec3(
        f64::from(viewport[0]) + f64::from(viewport[2]) * (ndc.x + 1.0) / 2.0,
        f64::from(viewport[1]) + f64::from(viewport[3]) * (ndc.y + 1.0) / 2.0,
        (ndc.z + 1.0) / 2.0,
    ))
}

/// gluUnProject: window coordinates back to object coordinates; `None` when the matrices are
/// singular or the viewport empty.
pub fn un_project(
    win: Vec3,
    modelview: &Mat4,
    projection: &Mat4,
    viewport: [i32; 4],
) -> Option<Vec3> {
    if viewport[2] == 0 || viewport[3] == 0 {
        return None;
    }
    let inv = (*projection * *modelview).inverse()?;
    let ndc = vec4(
        (win.x - f64::from(viewport[0])) / f64::from(viewport[2]) * 2.0 - 1.0,
        (win.y - f64::from(viewport[1])) / f64::from(viewport[3]) * 2.0 - 1.0,
        win.z * 2.0 - 1.0,
        1.0,
    );
    (inv * ndc).project()
}

/// gluUnProject4: the window point (x, y, z) with clip coordinate w `clip_w` back to object
/// coordinates (x, y, z, w), the depth range [`near`, `far`] undone; `None` for a singular
/// matrix or an empty viewport.
pub fn un_project4(
    win: Vec3,
    clip_w: f64,
    modelview: &Mat4,
    projection: &Mat4,
    viewport: [i32; 4],
    near: f64,
    far: f64,
) -> Option<crate::math::Vec4> {
    if viewport[2] == 0 || viewport[3] == 0 || near == far {
        return None;
    }
    let inv = (*projection * *modelview).inverse()?;
    let ndc = vec4(
        (win.x - f64::from(viewport[0])) / f64::from(viewport[2]) * 2.0 - 1.0,
        (win.y - f64::from(viewport[1])) / f64::from(viewport[3]) * 2.0 - 1.0,
        (win.z - near) / (far - near) * 2.0 - 1.0,
        clip_w,
    );
    let o = inv * ndc;
    [o.x, o.y, o.z, o.w]
        .iter()
        .all(|v| v.is_finite())
        .then_some(o)
}

/// gluCheckExtension(name, extensions): whether `name` is one of the space-separated words of
/// `extensions`.
pub fn check_extension(name: &str, extensions: &str) -> bool {
    !name.is_empty() && extensions.split(' ').any(|e| e == name)
}

/// gluErrorString for the GL errors.
pub fn error_string(code: u32) -> Option<&'static str> {
    Some(match code {
        gl::NO_ERROR => "no error",
        gl::INVALID_ENUM => "invalid enumerant",
        gl::INVALID_VALUE => "invalid value",
        gl::INVALID_OPERATION => "invalid operation",
        gl::STACK_OVERFLOW => "stack overflow",
        gl::STACK_UNDERFLOW => "stack underflow",
        gl::OUT_OF_MEMORY => "out of memory",
        _ => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn project_and_un_project_are_inverse() {
        let mv = view::gl::look_at(
            vec3(1.0, 2.0, 5.0),
            vec3(0.0, 0.0, 0.0),
            vec3(0.0, 1.0, 0.0),
        )
        .unwrap();
        let pr = view::gl::perspective(50.0, 1.5, 1.0, 30.0).unwrap();
        let vp = [10, 20, 300, 200];
        let p = vec3(0.3, -0.4, 0.2);
        let w = project(p, &mv, &pr, vp).unwrap();
        assert!((0.0..=1.0).contains(&w.z));
        let back = un_project(w, &mv, &pr, vp).unwrap();
        assert!((back - p).length() < 1e-9);
        assert!(un_project(w, &mv, &Mat4::from_gl([0.0; 16]), vp).is_none());
        assert_eq!(error_string(gl::STACK_OVERFLOW), Some("stack overflow"));
        assert_eq!(error_string(12345), None);
    }

    #[test]
    fn glu_calls_multiply_the_current_matrix() {
        let mut c = Context::new(8, 8).unwrap();
        c.matrix_mode(gl::PROJECTION);
        c.glu_perspective(60.0, 1.5, 1.0, 400.0);
        let want = view::gl::perspective(60.0, 1.5, 1.0, 400.0).unwrap();
        assert_eq!(c.get_doublev(gl::PROJECTION_MATRIX), want.m.to_vec());
        c.load_identity();
        c.glu_ortho_2d(0.0, 200.0, 0.0, 200.0);
        assert_eq!(
            c.get_doublev(gl::PROJECTION_MATRIX),
            view::gl::ortho_2d(0.0, 200.0, 0.0, 200.0)
                .unwrap()
                .m
                .to_vec()
        );
        c.matrix_mode(gl::MODELVIEW);
        c.glu_look_at(0.0, 0.0, 2.0, 0.0, 0.0, 2.0, 0.0, 1.0, 0.0); // eye = center: ignored
        assert_eq!(
            c.get_doublev(gl::MODELVIEW_MATRIX),
            Mat4::identity().m.to_vec()
        );
        assert_eq!(c.get_error(), gl::NO_ERROR);
    }
}
