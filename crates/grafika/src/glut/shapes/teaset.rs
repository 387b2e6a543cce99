//! Newell's tea set as freeglut draws it: the teapot, teacup and teaspoon's Bézier patches
//! ([`super::super::teapot_data`]) evaluated on an 8 × 8 (solid) or 10 × 10 (wire) grid per
//! patch in single precision, normals from the cross product of the two partial derivatives,
//! the teapot's and teacup's first six patches turned to the other three quadrants and the
//! others mirrored; solids with freeglut's texture coordinates (u, v per patch).

use super::*;
use crate::glut::teapot_data as data;

/// One piece of the tea set: its data and how freeglut places it.
struct Piece {
    patches: &'static [[u8; 16]],
    points: &'static [[f32; 3]],
    /// Subtracted from the original z (up) before scaling: centres the piece.
    z_offset: f32,
    /// Turn the first six patches and mirror the others (teapot, teacup).
    rot_flip: bool,
    /// The teapot's degenerate first rows (lid top, bottom centre) get straight normals.
    normal_fix: bool,
    /// The size freeglut divides by (the teacup and teaspoon are drawn at size / 2.5).
    divisor: f32,
}

const TEAPOT: Piece = Piece {
    patches: &data::TEAPOT_PATCHES,
    points: &data::TEAPOT_POINTS,
    z_offset: 1.575,
    rot_flip: true,
    normal_fix: true,
    divisor: 1.0,
};

const TEACUP: Piece = Piece {
    patches: &data::TEACUP_PATCHES,
    points: &data::TEACUP_POINTS,
    z_offset: 1.5121,
    rot_flip: true,
    normal_fix: false,
    divisor: 2.5,
};

const TEASPOON: Piece = Piece {
    patches: &data::TEASPOON_PATCHES,
    points: &data::TEASPOON_POINTS,
    z_offset: -0.0315,
    rot_flip: false,
    normal_fix: false,
    divisor: 2.5,
};

/// The cubic Bernstein polynomial `i` and its derivative at `x`, in freeglut's single-precision
/// operation order.
fn bernstein3(i: usize, x: f32) -> (f32, f32) {
    let inv = 1.0 - x;
    match i {
        0 => {
            let t = inv * inv;
            (inv * t, -3.0 * t)
        }
        1 => {
            let t = inv * inv;
            (3.0 * x * t, 3.0 * t - 6.0 * x * inv)
        }
        2 => {
            let t = x * x;
            (3.0 * t * inv, 6.0 * x * inv - 3.0 * t)
        }
        _ => {
            let t = x * x;
            (x * t, 3.0 * t)
        }
    }
}

/// The piece's vertices and normals: each input patch evaluated on an n × n grid, then (with
/// `rot_flip`) turned to the other three quadrants (the first six patches) or mirrored in z
/// (the others).
fn evaluate(piece: &Piece, size: f32, n: usize) -> Mesh {
    let scale = size / piece.divisor;
    let mut b0 = vec![[0.0f32; 4]; n];
    let mut b1 = vec![[0.0f32; 4]; n];
    for s in 0..n {
        let x = s as f32 / (n as f32 - 1.0);
        for i in 0..4 {
            (b0[s][i], b1[s][i]) = bernstein3(i, x);
        }
    }
    let mut m = Mesh::with_capacity(n * n * 4 * piece.patches.len());
    for (p, patch) in piece.patches.iter().enumerate() {
        // The original's glRotated(270, 1, 0, 0), glScaled(scale/2) and translation along z,
        // folded into the control points.
        let mut cp = [[[0.0f32; 3]; 4]; 4];
        for (k, &index) in patch.iter().enumerate() {
            let q = piece.points[usize::from(index)];
            cp[k / 4][k % 4] = [
                q[0] * scale / 2.0,
                (q[2] - piece.z_offset) * scale / 2.0,
                -q[1] * scale / 2.0,
            ];
        }
        let start = m.vertices.len();
        for u in 0..n {
            for v in 0..n {
                let (mut pos, mut t1, mut t2) = ([0.0f32; 3], [0.0f32; 3], [0.0f32; 3]);
                for (i, row) in cp.iter().enumerate() {
                    let (mut p0, mut p1) = ([0.0f32; 3], [0.0f32; 3]);
                    for (j, c) in row.iter().enumerate() {
                        for k in 0..3 {
                            p0[k] += b0[v][j] * c[k];
                            p1[k] += b1[v][j] * c[k];
                        }
                    }
                    for k in 0..3 {
                        pos[k] += b0[u][i] * p0[k];
                        t1[k] += b0[u][i] * p1[k];
                        t2[k] += b1[u][i] * p0[k];
                    }
                }
                let mut nrm = [
                    t1[1] * t2[2] - t1[2] * t2[1],
                    t1[2] * t2[0] - t1[0] * t2[2],
                    t1[0] * t2[1] - t1[1] * t2[0],
                ];
                let len =
                    f64::from(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]).sqrt() as f32;
                for c in &mut nrm {
                    *c /= len;
                }
                // The first row of the teapot lid's top (patch 3) and of its bottom's centre
                // (patch 5) is degenerate: freeglut sets its normals straight up or down.
                if piece.normal_fix && u == 0 && (p == 3 || p == 5) {
                    nrm = [0.0, if p == 3 { 1.0 } else { -1.0 }, 0.0];
                }
                m.push(pos, nrm);
            }
        }
        let end = m.vertices.len();
        if !piece.rot_flip {
            continue;
        }
        if p < 6 {
            // 90°, 180° and 270° about the y axis.
            for turn in 0..3 {
                for o in (start..end).step_by(3) {
                    let (v, nv) = (&m.vertices[o..o + 3], &m.normals[o..o + 3]);
                    let rot = |a: &[f32]| match turn {
                        0 => [a[2], a[1], -a[0]],
                        1 => [-a[0], a[1], -a[2]],
                        _ => [-a[2], a[1], a[0]],
                    };
                    let (rv, rn) = (rot(v), rot(nv));
                    m.push(rv, rn);
                }
            }
        } else {
            // Mirrored in z, rows in reverse order to keep the winding.
            for u in 0..n {
                let row = start + (n - u - 1) * n * 3;
                for o in (row..row + n * 3).step_by(3) {
                    let (v, nv) = (&m.vertices[o..o + 3], &m.normals[o..o + 3]);
                    let (rv, rn) = ([v[0], v[1], -v[2]], [nv[0], nv[1], -nv[2]]);
                    m.push(rv, rn);
                }
            }
        }
    }
    m
}

impl Context {
    /// A solid piece: two triangles per grid square of each patch, with freeglut's texture
    /// coordinates (u down the rows, v along them, 0 to 1 in each patch).
    fn solid_piece(&mut self, piece: &Piece, size: f64) {
        const N: u32 = 8;
        let mut m = evaluate(piece, size as f32, N as usize);
        let patches = m.vertices.len() as u32 / 3 / (N * N);
        let mut idx = Vec::with_capacity((patches * (N - 1) * (N - 1) * 6) as usize);
        for p in 0..patches {
            for r in 0..N - 1 {
                for c in 0..N - 1 {
                    let a = p * N * N + r * N + c;
                    let b = a + N;
                    idx.extend_from_slice(&[a, b, b + 1, a, b + 1, a + 1]);
                }
            }
        }
        let last = (N - 1) as f32;
        m.tex_coords = Vec::with_capacity((patches * N * N * 2) as usize);
        for _ in 0..patches {
            for k in 0..N * N {
                m.tex_coords
                    .extend_from_slice(&[(k / N) as f32 / last, (k % N) as f32 / last]);
            }
        }
        self.draw_elements_from(gl::TRIANGLES, &idx, &m.arrays());
    }

    /// A wire piece: line strips along both parameters of each patch.
    fn wire_piece(&mut self, piece: &Piece, size: f64) {
        const N: u32 = 10;
        let m = evaluate(piece, size as f32, N as usize);
        let patches = m.vertices.len() as u32 / 3 / (N * N);
        let mut idx = Vec::with_capacity((patches * N * N * 2) as usize);
        for p in 0..patches {
            for c in 0..N {
                idx.extend((0..N).map(|r| p * N * N + r * N + c));
            }
        }
        for p in 0..patches {
            idx.extend((0..N * N).map(|k| p * N * N + k));
        }
        draw_parts(self, gl::LINE_STRIP, &idx, N as usize, &m.arrays());
    }

    /// glutSolidTeapot(size).
    pub fn glut_solid_teapot(&mut self, size: f64) {
        self.solid_piece(&TEAPOT, size);
    }

    /// glutWireTeapot(size).
    pub fn glut_wire_teapot(&mut self, size: f64) {
        self.wire_piece(&TEAPOT, size);
    }

    /// glutSolidTeacup(size) (freeglut).
    pub fn glut_solid_teacup(&mut self, size: f64) {
        self.solid_piece(&TEACUP, size);
    }

    /// glutWireTeacup(size) (freeglut).
    pub fn glut_wire_teacup(&mut self, size: f64) {
        self.wire_piece(&TEACUP, size);
    }

    /// glutSolidTeaspoon(size) (freeglut).
    pub fn glut_solid_teaspoon(&mut self, size: f64) {
        self.solid_piece(&TEASPOON, size);
    }

    /// glutWireTeaspoon(size) (freeglut).
    pub fn glut_wire_teaspoon(&mut self, size: f64) {
        self.wire_piece(&TEASPOON, size);
    }
}
