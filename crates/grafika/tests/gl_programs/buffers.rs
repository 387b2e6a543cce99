//! Fog, clip planes, the accumulation and stencil buffers, polygon offset, and the helpers of the GLUT pictures.

use super::*;

/// A floor of 2 × 16 checkered quads from z = −1 to −17, a width-3 line and size-4 points.
pub(crate) fn fog_scene(c: &mut Context) {
    c.begin(gl::QUADS);
    for i in 0..16 {
        for j in 0..2 {
            let k = if (i + j) % 2 == 1 { 2 } else { 7 };
            let (x, z) = (-2.0 + 2.0 * f64::from(j), -1.0 - f64::from(i));
            c.color3(COLOURS[k][0], COLOURS[k][1], COLOURS[k][2]);
            c.vertex3(x, -1.0, z);
            c.vertex3(x + 2.0, -1.0, z);
            c.vertex3(x + 2.0, -1.0, z - 1.0);
            c.vertex3(x, -1.0, z - 1.0);
        }
    }
    c.end();
    c.line_width(3.0);
    c.color3(1.0, 1.0, 1.0);
    c.begin(gl::LINES);
    c.vertex3(-1.5, 0.2, -1.5);
    c.vertex3(-1.5, 0.2, -17.0);
    c.end();
    c.point_size(4.0);
    c.color3(1.0, 1.0, 0.2);
    c.begin(gl::POINTS);
    for i in 0..8 {
        c.vertex3(1.2, 0.0, -2.0 - 2.0 * f64::from(i));
    }
    c.end();
}

/// glFog: the same perspective floor, line and points under linear fog (start 2, end 14),
/// exp (density 0.15) and exp2, one viewport each, towards a grey fog colour.
#[test]
pub(crate) fn fog_matches_mesa() {
    run("fog", 240, 100, |c| {
        let grey = [0.6, 0.65, 0.7, 1.0];
        c.clear_color(grey[0], grey[1], grey[2], 1.0);
        c.clear(gl::COLOR_BUFFER_BIT);
        c.matrix_mode(gl::PROJECTION);
        c.load_identity();
        c.glu_perspective(50.0, 0.8, 0.5, 30.0);
        c.matrix_mode(gl::MODELVIEW);
        c.load_identity();
        c.enable(gl::FOG);
        c.fog(gl::FOG_COLOR, grey);
        let scalar = |v: f32| [v, 0.0, 0.0, 0.0];
        c.viewport(0, 0, 80, 100);
        c.fog(gl::FOG_MODE, scalar(gl::LINEAR as f32));
        c.fog(gl::FOG_START, scalar(2.0));
        c.fog(gl::FOG_END, scalar(14.0));
        fog_scene(c);
        c.viewport(80, 0, 80, 100);
        c.fog(gl::FOG_MODE, scalar(gl::EXP as f32));
        c.fog(gl::FOG_DENSITY, scalar(0.15));
        fog_scene(c);
        c.viewport(160, 0, 80, 100);
        c.fog(gl::FOG_MODE, scalar(gl::EXP2 as f32));
        fog_scene(c);
    });
}

/// glClipPlane: three planes given under different modelview matrices (rotated 30°, identity,
/// translated), a shaded fan cut by two of them, then lines and points by another pair.
#[test]
fn clip_planes_match_mesa() {
    run("clip_planes", 200, 200, |c| {
        c.clear(gl::COLOR_BUFFER_BIT);
        project_2d(c, -100.0, 100.0, -100.0, 100.0);
        c.matrix_mode(gl::MODELVIEW);
        c.load_identity();
        c.push_matrix();
        c.rotate(30.0, 0.0, 0.0, 1.0);
        c.clip_plane(gl::CLIP_PLANE0, [1.0, 0.0, 0.0, 0.0]);
        c.pop_matrix();
        c.clip_plane(gl::CLIP_PLANE0 + 1, [0.0, -1.0, 0.0, 30.0]);
        c.translate(10.0, 0.0, 0.0);
        c.clip_plane(gl::CLIP_PLANE0 + 2, [-1.0, -1.0, 0.0, 60.0]);
        c.load_identity();
        c.enable(gl::CLIP_PLANE0);
        c.enable(gl::CLIP_PLANE0 + 1);
        c.shade_model(gl::SMOOTH);
        c.begin(gl::TRIANGLE_FAN);
        c.color3(1.0, 1.0, 1.0);
        c.vertex2(0.0, 0.0);
        for k in 0..=24 {
            let a = std::f64::consts::TAU * f64::from(k) / 24.0;
            let col = COLOURS[k as usize % 6];
            c.color3(col[0], col[1], col[2]);
            c.vertex2(80.0 * a.cos(), 80.0 * a.sin());
        }
        c.end();
        c.disable(gl::CLIP_PLANE0 + 1);
        c.enable(gl::CLIP_PLANE0 + 2);
        c.line_width(2.0);
        c.color3(1.0, 1.0, 0.2);
        c.begin(gl::LINES);
        for k in 0..10 {
            let x = -95.0 + 19.0 * f64::from(k);
            c.vertex2(x, -95.0);
            c.vertex2(x, 95.0);
        }
        c.end();
        c.point_size(5.0);
        c.color3(0.2, 1.0, 1.0);
        c.begin(gl::POINTS);
        for k in 0..10 {
            c.vertex2(-90.0 + 20.0 * f64::from(k), 90.0 - 20.0 * f64::from(k));
        }
        c.end();
    });
}

/// An axis-aligned quad at depth z (glOrtho −1…1) in the current colour.
pub(crate) fn quad_at(c: &mut Context, x0: f64, y0: f64, x1: f64, y1: f64, z: f64) {
    c.begin(gl::QUADS);
    for (x, y) in [(x0, y0), (x1, y0), (x1, y1), (x0, y1)] {
        c.vertex3(x, y, z);
    }
    c.end();
}

/// Eight sub-pixel jitters (tests/c/gl_programs.c's accum and depth_of_field).
pub(crate) const JITTER: [(f64, f64); 8] = [
    (-0.334818, 0.435331),
    (0.286438, -0.393495),
    (0.459462, 0.141540),
    (-0.414498, -0.192829),
    (-0.183790, 0.082102),
    (-0.079263, -0.317383),
    (0.102254, 0.299133),
    (0.164216, -0.054399),
];

/// The accumulation buffer: a triangle at eight sub-pixel jitters of the projection, each
/// frame added with weight 1/8 and returned (antialiasing); a square loaded, multiplied by ½,
/// ¼ added and returned inside a scissor box.
#[test]
pub(crate) fn accumulation_matches_mesa() {
    run("accum", 200, 100, |c| {
        c.clear_accum(0.0, 0.0, 0.0, 0.0);
        c.clear(gl::ACCUM_BUFFER_BIT);
        c.clear_color(0.1, 0.1, 0.2, 0.0);
        for (jx, jy) in JITTER {
            c.clear(gl::COLOR_BUFFER_BIT);
            c.matrix_mode(gl::PROJECTION);
            c.load_identity();
            c.ortho(-jx, 200.0 - jx, -jy, 100.0 - jy, -1.0, 1.0);
            c.begin(gl::TRIANGLES);
            c.color3(1.0, 0.8, 0.2);
            c.vertex2(10.0, 10.0);
            c.color3(0.9, 0.3, 0.3);
            c.vertex2(90.0, 30.0);
            c.color3(0.3, 0.5, 1.0);
            c.vertex2(40.0, 92.0);
            c.end();
            c.accum(gl::ACCUM, 0.125);
        }
        c.accum(gl::RETURN, 1.0);
        project_2d(c, 0.0, 200.0, 0.0, 100.0);
        c.color3(0.2, 0.9, 0.4);
        c.rect(110.0, 10.0, 190.0, 90.0);
        c.enable(gl::SCISSOR_TEST);
        c.scissor(120, 20, 60, 60);
        c.accum(gl::LOAD, 1.0);
        c.accum(gl::MULT, 0.5);
        c.accum(gl::ADD, 0.25);
        c.accum(gl::RETURN, 1.0);
        c.disable(gl::SCISSOR_TEST);
    });
}

/// The stencil buffer: three discs counting their overlaps with GL_INCR, each count shown
/// through GL_EQUAL; GL_REPLACE on depth fail where a far square hides behind a near one; and
/// the write and value masks with GL_INVERT on bit 0 only.
#[test]
pub(crate) fn stencil_matches_mesa() {
    run("stencil", 200, 200, |c| {
        c.clear_stencil(0);
        c.clear(gl::COLOR_BUFFER_BIT | gl::STENCIL_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
        c.matrix_mode(gl::PROJECTION);
        c.load_identity();
        c.ortho(0.0, 200.0, 0.0, 200.0, -1.0, 1.0);
        c.enable(gl::STENCIL_TEST);
        c.stencil_func(gl::ALWAYS, 0, 0xFF);
        c.stencil_op(gl::KEEP, gl::KEEP, gl::INCR);
        c.color3(0.25, 0.25, 0.25);
        disc(c, 60.0, 130.0, 45.0, 32);
        disc(c, 110.0, 130.0, 45.0, 32);
        disc(c, 85.0, 90.0, 45.0, 32);
        c.stencil_op(gl::KEEP, gl::KEEP, gl::KEEP);
        for n in 1..=3 {
            c.stencil_func(gl::EQUAL, n, 0xFF);
            let col = COLOURS[n as usize - 1];
            c.color3(col[0], col[1], col[2]);
            c.rect(0.0, 40.0, 200.0, 200.0);
        }
        c.enable(gl::DEPTH_TEST);
        c.stencil_func(gl::ALWAYS, 7, 0xFF);
        c.stencil_op(gl::KEEP, gl::KEEP, gl::KEEP);
        c.color3(0.5, 0.5, 0.5);
        quad_at(c, 150.0, 5.0, 190.0, 35.0, 0.5);
        c.stencil_op(gl::KEEP, gl::REPLACE, gl::ZERO);
        c.color3(0.2, 0.2, 0.6);
        quad_at(c, 130.0, 15.0, 170.0, 38.0, -0.5);
        c.disable(gl::DEPTH_TEST);
        c.stencil_func(gl::EQUAL, 7, 0xFF);
        c.stencil_op(gl::KEEP, gl::KEEP, gl::KEEP);
        c.color3(1.0, 0.3, 1.0);
        c.rect(0.0, 0.0, 200.0, 40.0);
        c.stencil_mask(0x01);
        c.stencil_func(gl::ALWAYS, 0, 0xFF);
        c.stencil_op(gl::KEEP, gl::KEEP, gl::INVERT);
        c.color3(0.1, 0.1, 0.1);
        c.rect(10.0, 5.0, 60.0, 35.0);
        c.rect(40.0, 10.0, 110.0, 30.0);
        c.stencil_mask(0xFF);
        c.stencil_func(gl::EQUAL, 1, 0x01);
        c.stencil_op(gl::KEEP, gl::KEEP, gl::KEEP);
        c.color3(0.2, 1.0, 1.0);
        c.rect(0.0, 0.0, 120.0, 40.0);
    });
}

/// The unit box's six faces (each in a darkened colour of its own).
pub(crate) fn offset_box(c: &mut Context) {
    let v = [
        [-1.0, -1.0, 1.0],
        [1.0, -1.0, 1.0],
        [1.0, 1.0, 1.0],
        [-1.0, 1.0, 1.0],
        [-1.0, -1.0, -1.0],
        [1.0, -1.0, -1.0],
        [1.0, 1.0, -1.0],
        [-1.0, 1.0, -1.0],
    ];
    let faces = [
        [0, 1, 2, 3],
        [1, 5, 6, 2],
        [5, 4, 7, 6],
        [4, 0, 3, 7],
        [3, 2, 6, 7],
        [4, 5, 1, 0],
    ];
    c.begin(gl::QUADS);
    for (i, f) in faces.iter().enumerate() {
        let col = COLOURS[i];
        c.color3(col[0] * 0.7, col[1] * 0.7, col[2] * 0.7);
        for &k in f {
            c.vertex3(v[k][0], v[k][1], v[k][2]);
        }
    }
    c.end();
}

/// glPolygonOffset: a box's faces pushed back (factor 1, units 1) under its white edges; a
/// decal in the plane of its front face pulled forward (−1, −2); the outline of a decal on its
/// top face with GL_POLYGON_OFFSET_LINE.
#[test]
pub(crate) fn polygon_offset_matches_mesa() {
    run("polygon_offset", 200, 100, |c| {
        c.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
        c.enable(gl::DEPTH_TEST);
        c.matrix_mode(gl::PROJECTION);
        c.load_identity();
        c.glu_perspective(40.0, 1.0, 1.0, 20.0);
        c.matrix_mode(gl::MODELVIEW);
        c.load_identity();
        c.glu_look_at(3.0, 4.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
        c.viewport(0, 0, 100, 100);
        c.enable(gl::POLYGON_OFFSET_FILL);
        c.polygon_offset(1.0, 1.0);
        offset_box(c);
        c.disable(gl::POLYGON_OFFSET_FILL);
        c.polygon_mode(gl::FRONT_AND_BACK, gl::LINE);
        c.color3(1.0, 1.0, 1.0);
        c.begin(gl::QUADS);
        for p in [
            [-1.0, -1.0, 1.0],
            [1.0, -1.0, 1.0],
            [1.0, 1.0, 1.0],
            [-1.0, 1.0, 1.0],
            [1.0, -1.0, 1.0],
            [1.0, -1.0, -1.0],
            [1.0, 1.0, -1.0],
            [1.0, 1.0, 1.0],
            [-1.0, 1.0, 1.0],
            [1.0, 1.0, 1.0],
            [1.0, 1.0, -1.0],
            [-1.0, 1.0, -1.0],
        ] {
            c.vertex3(p[0], p[1], p[2]);
        }
        c.end();
        c.polygon_mode(gl::FRONT_AND_BACK, gl::FILL);
        c.viewport(100, 0, 100, 100);
        offset_box(c);
        c.enable(gl::POLYGON_OFFSET_FILL);
        c.polygon_offset(-1.0, -2.0);
        c.color3(1.0, 1.0, 0.2);
        c.begin(gl::QUADS);
        for (x, y) in [(-0.6, -0.6), (0.6, -0.6), (0.6, 0.6), (-0.6, 0.6)] {
            c.vertex3(x, y, 1.0);
        }
        c.end();
        c.disable(gl::POLYGON_OFFSET_FILL);
        c.enable(gl::POLYGON_OFFSET_LINE);
        c.polygon_mode(gl::FRONT_AND_BACK, gl::LINE);
        c.color3(1.0, 1.0, 1.0);
        c.begin(gl::QUADS);
        for (x, z) in [(-0.6, 0.6), (0.6, 0.6), (0.6, -0.6), (-0.6, -0.6)] {
            c.vertex3(x, 1.0, z);
        }
        c.end();
    });
}

/// glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluPerspective(40, 1, 1, 10).
pub(crate) fn perspective_40(c: &mut Context) {
    c.matrix_mode(gl::PROJECTION);
    c.load_identity();
    c.glu_perspective(40.0, 1.0, 1.0, 10.0);
}

/// glLightf-style: a one-valued parameter.
pub(crate) fn one(v: f32) -> [f32; 4] {
    [v, 0.0, 0.0, 0.0]
}

/// The objects of tests/c/glut_programs.c's grid, one per 80 × 80 viewport.
pub(crate) fn glut_grid(c: &mut Context, wire: bool) {
    for k in 0..9 {
        c.viewport(80 * (k % 3), 80 * (2 - k / 3), 80, 80);
        c.matrix_mode(gl::MODELVIEW);
        c.load_identity();
        c.translate(0.0, 0.0, -5.0);
        c.rotate(25.0, 1.0, 0.0, 0.0);
        c.rotate(-35.0, 0.0, 1.0, 0.0);
        match (k, wire) {
            (0, false) => c.glut_solid_cube(1.5),
            (0, true) => c.glut_wire_cube(1.5),
            (1, false) => c.glut_solid_sphere(1.1, 16, 12),
            (1, true) => c.glut_wire_sphere(1.1, 16, 12),
            (2, _) => {
                c.rotate(-90.0, 1.0, 0.0, 0.0);
                c.translate(0.0, 0.0, -0.7);
                if wire {
                    c.glut_wire_cone(0.9, 1.6, 12, 4)
                } else {
                    c.glut_solid_cone(0.9, 1.6, 12, 4)
                }
            }
            (3, false) => c.glut_solid_torus(0.3, 0.8, 10, 18),
            (3, true) => c.glut_wire_torus(0.3, 0.8, 10, 18),
            (4, false) => c.glut_solid_tetrahedron(),
            (4, true) => c.glut_wire_tetrahedron(),
            (5, false) => c.glut_solid_octahedron(),
            (5, true) => c.glut_wire_octahedron(),
            (6, _) => {
                c.scale(0.6, 0.6, 0.6);
                if wire {
                    c.glut_wire_dodecahedron()
                } else {
                    c.glut_solid_dodecahedron()
                }
            }
            (7, false) => c.glut_solid_icosahedron(),
            (7, true) => c.glut_wire_icosahedron(),
            (_, _) => {
                c.translate(0.0, 0.0, -0.7);
                if wire {
                    c.glut_wire_cylinder(0.7, 1.4, 14, 3)
                } else {
                    c.glut_solid_cylinder(0.7, 1.4, 14, 3)
                }
            }
        }
    }
}
