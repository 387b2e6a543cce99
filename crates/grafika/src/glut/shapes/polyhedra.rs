//! The polyhedra of GLUT (cube, tetrahedron, octahedron, dodecahedron, icosahedron) with
//! freeglut's vertices, faces, normals and draw calls.

use super::*;

/// A polyhedron: vertices, faces (counter-clockwise seen from outside) and one normal per face.
pub(super) struct Polyhedron {
    pub(super) vertices: Vec<[f32; 3]>,
    pub(super) faces: Vec<Vec<usize>>,
    pub(super) normals: Vec<[f32; 3]>,
}

impl Polyhedron {
    /// Draws it: solid as triangles, wire as one line loop per face.
    pub(super) fn draw(&self, c: &mut Context, wire: bool, scale: f32) {
        let corners: usize = self.faces.iter().map(Vec::len).sum();
        let mut mesh = Mesh::with_capacity(corners);
        for (face, n) in self.faces.iter().zip(&self.normals) {
            for &k in face {
                let v = self.vertices[k];
                let v = if scale != 1.0 {
                    [scale * v[0], scale * v[1], scale * v[2]]
                } else {
                    v
                };
                mesh.push(v, *n);
            }
        }
        let arrays = mesh.arrays();
        let per_face = self.faces[0].len();
        if wire {
            for f in 0..self.faces.len() {
                c.draw_arrays_from(
                    gl::LINE_LOOP,
                    (f * per_face) as i32,
                    per_face as i32,
                    &arrays,
                );
            }
            return;
        }
        let split: &[u32] = match per_face {
            3 => return c.draw_arrays_from(gl::TRIANGLES, 0, corners as i32, &arrays),
            4 => &[0, 1, 2, 0, 2, 3],
            _ => &[0, 1, 2, 0, 2, 4, 4, 2, 3],
        };
        let indices: Vec<u32> = (0..self.faces.len() as u32)
            .flat_map(|f| split.iter().map(move |&k| f * per_face as u32 + k))
            .collect();
        c.draw_elements_from(gl::TRIANGLES, &indices, &arrays);
    }
}

fn to_f32(v: [f64; 3]) -> [f32; 3] {
    v.map(|x| x as f32)
}

/// The unit normal of a face (for the polyhedra whose normals freeglut keeps unit length).
fn unit_normal(v: &[[f64; 3]], face: &[usize]) -> [f32; 3] {
    let n = cross(v[face[0]], v[face[1]], v[face[2]]);
    let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
    to_f32(n.map(|x| x / len))
}

/// (b − a) × (c − a).
fn cross(a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> [f64; 3] {
    let (u, w) = (
        [b[0] - a[0], b[1] - a[1], b[2] - a[2]],
        [c[0] - a[0], c[1] - a[1], c[2] - a[2]],
    );
    [
        u[1] * w[2] - u[2] * w[1],
        u[2] * w[0] - u[0] * w[2],
        u[0] * w[1] - u[1] * w[0],
    ]
}

fn polyhedron(
    vertices: Vec<[f64; 3]>,
    faces: &[&[usize]],
    normal: impl Fn(&[[f64; 3]], &[usize]) -> [f32; 3],
) -> Polyhedron {
    Polyhedron {
        normals: faces.iter().map(|f| normal(&vertices, f)).collect(),
        faces: faces.iter().map(|f| f.to_vec()).collect(),
        vertices: vertices.into_iter().map(to_f32).collect(),
    }
}

pub(super) fn cube() -> Polyhedron {
    let h = 0.5;
    let v = vec![
        [h, h, h],
        [-h, h, h],
        [-h, -h, h],
        [h, -h, h],
        [h, -h, -h],
        [h, h, -h],
        [-h, h, -h],
        [-h, -h, -h],
    ];
    let faces: &[&[usize]] = &[
        &[0, 1, 2, 3],
        &[0, 3, 4, 5],
        &[0, 5, 6, 1],
        &[1, 6, 7, 2],
        &[7, 4, 3, 2],
        &[4, 7, 6, 5],
    ];
    polyhedron(v, faces, unit_normal)
}

pub(super) fn tetrahedron() -> Polyhedron {
    // Circumradius 1: one vertex on +x, the others below it at x = −1/3.
    let (a, b, c) = (
        (8.0f64).sqrt() / 3.0,
        (2.0f64).sqrt() / 3.0,
        (6.0f64).sqrt() / 3.0,
    );
    let t = -1.0 / 3.0;
    let v = vec![[1.0, 0.0, 0.0], [t, a, 0.0], [t, -b, c], [t, -b, -c]];
    let faces: &[&[usize]] = &[&[1, 3, 2], &[0, 2, 3], &[0, 3, 1], &[0, 1, 2]];
    polyhedron(v, faces, unit_normal)
}

pub(super) fn octahedron() -> Polyhedron {
    let v = vec![
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
        [-1.0, 0.0, 0.0],
        [0.0, -1.0, 0.0],
        [0.0, 0.0, -1.0],
    ];
    let faces: &[&[usize]] = &[
        &[0, 1, 2],
        &[0, 5, 1],
        &[0, 2, 4],
        &[0, 4, 5],
        &[3, 2, 1],
        &[3, 1, 5],
        &[3, 4, 2],
        &[3, 5, 4],
    ];
    polyhedron(v, faces, unit_normal)
}

pub(super) fn dodecahedron() -> Polyhedron {
    // The cube (±1, ±1, ±1) with two pentagons on each face: (0, ±φ, ±1/φ) and its cyclic
    // permutations.
    let phi = (1.0 + 5.0f64.sqrt()) / 2.0;
    let x = phi - 1.0;
    let v = vec![
        [0.0, phi, x],
        [-1.0, 1.0, 1.0],
        [-x, 0.0, phi],
        [x, 0.0, phi],
        [1.0, 1.0, 1.0],
        [0.0, phi, -x],
        [1.0, 1.0, -1.0],
        [x, 0.0, -phi],
        [-x, 0.0, -phi],
        [-1.0, 1.0, -1.0],
        [0.0, -phi, x],
        [1.0, -1.0, 1.0],
        [-1.0, -1.0, 1.0],
        [0.0, -phi, -x],
        [-1.0, -1.0, -1.0],
        [1.0, -1.0, -1.0],
        [phi, -x, 0.0],
        [phi, x, 0.0],
        [-phi, x, 0.0],
        [-phi, -x, 0.0],
    ];
    let faces: &[&[usize]] = &[
        &[0, 1, 2, 3, 4],
        &[5, 6, 7, 8, 9],
        &[10, 11, 3, 2, 12],
        &[13, 14, 8, 7, 15],
        &[3, 11, 16, 17, 4],
        &[2, 1, 18, 19, 12],
        &[7, 6, 17, 16, 15],
        &[8, 14, 19, 18, 9],
        &[17, 6, 5, 0, 4],
        &[16, 11, 10, 13, 15],
        &[18, 1, 0, 5, 9],
        &[19, 14, 13, 10, 12],
    ];
    polyhedron(v, faces, unit_normal)
}

pub(super) fn icosahedron() -> Polyhedron {
    // Circumradius 1: vertices on ±x and two pentagons of radius 2/√5 at x = ±1/√5, the upper
    // one at angles 72°·k from +y towards +z, the lower at 180° − 72°·k.
    let s = 1.0 / 5.0f64.sqrt();
    let ring = |x: f64, degrees: f64| {
        let a = degrees.to_radians();
        [x, 2.0 * s * a.cos(), 2.0 * s * a.sin()]
    };
    let mut v = vec![[1.0, 0.0, 0.0]];
    v.extend((0..5).map(|k| ring(s, 72.0 * f64::from(k))));
    v.extend((0..5).map(|k| ring(-s, 180.0 - 72.0 * f64::from(k))));
    v.push([-1.0, 0.0, 0.0]);
    let faces: &[&[usize]] = &[
        &[0, 1, 2],
        &[0, 2, 3],
        &[0, 3, 4],
        &[0, 4, 5],
        &[0, 5, 1],
        &[1, 8, 2],
        &[2, 7, 3],
        &[3, 6, 4],
        &[4, 10, 5],
        &[5, 9, 1],
        &[1, 9, 8],
        &[2, 8, 7],
        &[3, 7, 6],
        &[4, 6, 10],
        &[5, 10, 9],
        &[11, 9, 10],
        &[11, 8, 9],
        &[11, 7, 8],
        &[11, 6, 7],
        &[11, 10, 6],
    ];
    // freeglut's icosahedron normals are the edge cross products, not unit length.
    polyhedron(v, faces, |v, f| to_f32(cross(v[f[0]], v[f[1]], v[f[2]])))
}

/// freeglut's rhombic dodecahedron: 14 vertices at distance 1 (the axis ones) or √2/2 · √2
/// from the centre, 12 rhombi with freeglut's (not unit-length) face normals.
pub(super) fn rhombic_dodecahedron() -> Polyhedron {
    let r = std::f64::consts::FRAC_1_SQRT_2;
    let v = vec![
        [0.0, 0.0, 1.0],
        [r, 0.0, 0.5],
        [0.0, r, 0.5],
        [-r, 0.0, 0.5],
        [0.0, -r, 0.5],
        [r, r, 0.0],
        [-r, r, 0.0],
        [-r, -r, 0.0],
        [r, -r, 0.0],
        [r, 0.0, -0.5],
        [0.0, r, -0.5],
        [-r, 0.0, -0.5],
        [0.0, -r, -0.5],
        [0.0, 0.0, -1.0],
    ];
    let faces: &[&[usize]] = &[
        &[0, 1, 5, 2],
        &[0, 2, 6, 3],
        &[0, 3, 7, 4],
        &[0, 4, 8, 1],
        &[5, 10, 6, 2],
        &[6, 11, 7, 3],
        &[7, 12, 8, 4],
        &[8, 9, 5, 1],
        &[5, 9, 13, 10],
        &[6, 10, 13, 11],
        &[7, 11, 13, 12],
        &[8, 12, 13, 9],
    ];
    // The normal of each rhombus's plane scaled as freeglut's table has it: (±√2/4, ±√2/4,
    // ±1/2) for the eight slanted faces, unit axes for the four upright ones.
    let q = std::f64::consts::SQRT_2 / 4.0;
    let normals: [[f64; 3]; 12] = [
        [q, q, 0.5],
        [-q, q, 0.5],
        [-q, -q, 0.5],
        [q, -q, 0.5],
        [0.0, 1.0, 0.0],
        [-1.0, 0.0, 0.0],
        [0.0, -1.0, 0.0],
        [1.0, 0.0, 0.0],
        [q, q, -0.5],
        [-q, q, -0.5],
        [-q, -q, -0.5],
        [q, -q, -0.5],
    ];
    Polyhedron {
        normals: normals.into_iter().map(to_f32).collect(),
        faces: faces.iter().map(|f| f.to_vec()).collect(),
        vertices: v.into_iter().map(to_f32).collect(),
    }
}

/// freeglut's Sierpinski sponge of `levels` levels: 4^levels tetrahedra (circumradius `scale`
/// / 2^levels) around `offset`, each at the corners of its parent scaled by half; `None` for a
/// negative level or one beyond [`MAX_VERTICES`].
pub(super) fn sierpinski_sponge(levels: i32, offset: [f64; 3], scale: f32) -> Option<Polyhedron> {
    let t = tetrahedron();
    if !(0..=10).contains(&levels) || 12u64 << (2 * levels) > MAX_VERTICES {
        return None;
    }
    let mut sponge = Polyhedron {
        vertices: Vec::new(),
        faces: Vec::new(),
        normals: Vec::new(),
    };
    fn place(t: &Polyhedron, levels: i32, offset: [f64; 3], scale: f32, out: &mut Polyhedron) {
        if levels == 0 {
            for (face, n) in t.faces.iter().zip(&t.normals) {
                let base = out.vertices.len();
                for &k in face {
                    let v = t.vertices[k];
                    out.vertices
                        .push(std::array::from_fn(|i| offset[i] as f32 + scale * v[i]));
                }
                out.faces.push((base..base + face.len()).collect());
                out.normals.push(*n);
            }
            return;
        }
        // As freeglut: the half scale in single precision, the offsets in double.
        let half = scale / 2.0;
        for v in &t.vertices {
            let o = std::array::from_fn(|i| offset[i] + f64::from(half * v[i]));
            place(t, levels - 1, o, half, out);
        }
    }
    place(&t, levels, offset, scale, &mut sponge);
    Some(sponge)
}
