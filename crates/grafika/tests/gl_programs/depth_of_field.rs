//! Depth of field through the accumulation buffer (tests/c/gl_programs.c "depth_of_field",
//! call for call): five lit boxes drawn from eight eyes jittered about the axis, each frustum
//! sheared to keep the focal plane fixed, accumulated with weight 1/8.

use super::*;

#[test]
fn depth_of_field_matches_mesa() {
    const COLOURS: [[f32; 4]; 5] = [
        [1.0, 0.3, 0.3, 1.0],
        [1.0, 0.8, 0.2, 1.0],
        [0.3, 1.0, 0.4, 1.0],
        [0.3, 0.6, 1.0, 1.0],
        [0.9, 0.4, 1.0, 1.0],
    ];
    const FACES: [[usize; 4]; 6] = [
        [0, 1, 3, 2],
        [4, 6, 7, 5],
        [0, 4, 5, 1],
        [2, 3, 7, 6],
        [0, 2, 6, 4],
        [1, 5, 7, 3],
    ];
    const NORMALS: [[f64; 3]; 6] = [
        [-1.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.0, -1.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, -1.0],
        [0.0, 0.0, 1.0],
    ];
    run("depth_of_field", 200, 100, |c| {
        let (near, far, focus, aperture, fovy) = (1.0, 30.0, 6.0, 0.18, 0.5);
        c.clear_accum(0.0, 0.0, 0.0, 0.0);
        c.clear(gl::ACCUM_BUFFER_BIT);
        c.clear_color(0.1, 0.1, 0.15, 1.0);
        for cap in [
            gl::DEPTH_TEST,
            gl::LIGHTING,
            gl::LIGHT0,
            gl::COLOR_MATERIAL,
            gl::NORMALIZE,
        ] {
            c.enable(cap);
        }
        for (jx, jy) in JITTER {
            let (ex, ey) = (aperture * jx, aperture * jy);
            c.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
            c.matrix_mode(gl::PROJECTION);
            c.load_identity();
            let top = near * fovy;
            let right = top * 2.0;
            let (dx, dy) = (-ex * near / focus, -ey * near / focus);
            c.frustum(-right + dx, right + dx, -top + dy, top + dy, near, far);
            c.matrix_mode(gl::MODELVIEW);
            c.load_identity();
            c.translate(-ex, -ey, 0.0);
            c.light(gl::LIGHT0, gl::POSITION, [0.4, 1.0, 1.0, 0.0]);
            for (b, colour) in COLOURS.iter().enumerate() {
                let b = b as f64;
                c.push_matrix();
                c.translate(-2.4 + 1.2 * b, -0.2 + 0.1 * b, -3.0 - 1.5 * b);
                c.rotate(30.0 + 15.0 * b, 0.3, 1.0, 0.2);
                c.color4(colour[0], colour[1], colour[2], colour[3]);
                c.begin(gl::QUADS);
                for (face, n) in FACES.iter().zip(NORMALS) {
                    c.normal3(n[0], n[1], n[2]);
                    for &k in face {
                        let at = |bit: usize| if k & bit != 0 { 0.4 } else { -0.4 };
                        c.vertex3(at(4), at(2), at(1));
                    }
                }
                c.end();
                c.pop_matrix();
            }
            c.accum(gl::ACCUM, 0.125);
        }
        c.accum(gl::RETURN, 1.0);
        for cap in [
            gl::DEPTH_TEST,
            gl::LIGHTING,
            gl::LIGHT0,
            gl::COLOR_MATERIAL,
            gl::NORMALIZE,
        ] {
            c.disable(cap);
        }
    });
}
