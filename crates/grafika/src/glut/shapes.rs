//! GLUT's geometric objects with freeglut's geometry: the same vertices, normals, winding and
//! draw calls (freeglut 3's fg_geometry.c conventions), so lit pictures match a freeglut program's.
//!
//! Every shape is an array of positions and normals (single precision, computed the way freeglut
//! computes them) drawn with glDrawArrays or glDrawElements ([`crate::gl::arrays`]):
//! - the polyhedra have one normal per face; solids are triangles (quads and pentagons split
//!   as 0-1-2, 0-2-3 and 0-1-2, 0-2-4, 4-2-3), wires one GL_LINE_LOOP per face;
//! - the sphere, cone, cylinder and torus are triangle strips, one per stack (side), and their
//!   wires are line strips or loops along both subdivisions.
//!
//! The teapot, teacup and teaspoon are freeglut's (`teaset.rs`): Newell's Bézier patches
//! ([`super::teapot_data`]) evaluated on an 8 × 8 (solid) or 10 × 10 (wire) grid per patch,
//! normals from the cross product of the two partial derivatives.
//!
//! Sizes: the cube has edge `size`; the tetrahedron, octahedron and icosahedron have
//! circumradius 1, the dodecahedron √3 (its vertices include (±1, ±1, ±1)).

use crate::gl::arrays::{ArrayData, ClientArray, ClientArrays};
use crate::gl::{consts as gl, Context};

/// The most vertices a round object may have: more is refused (freeglut's 16-bit indices would
/// wrap long before), so that a huge subdivision count costs no memory or time.
const MAX_VERTICES: u64 = 1 << 22;

/// Whether `a` × `b` subdivisions stay within [`MAX_VERTICES`].
fn bounded(a: i32, b: i32) -> bool {
    (a.max(0) as u64) * (b.max(0) as u64 + 3) <= MAX_VERTICES
}

/// Positions and normals, three floats per vertex (and texture coordinates, two a vertex,
/// where the shape has them).
struct Mesh {
    vertices: Vec<f32>,
    normals: Vec<f32>,
    tex_coords: Vec<f32>,
}

impl Mesh {
    fn with_capacity(n: usize) -> Mesh {
        Mesh {
            vertices: Vec::with_capacity(3 * n),
            normals: Vec::with_capacity(3 * n),
            tex_coords: Vec::new(),
        }
    }

    fn push(&mut self, v: [f32; 3], n: [f32; 3]) {
        self.vertices.extend_from_slice(&v);
        self.normals.extend_from_slice(&n);
    }

    fn arrays(&self) -> ClientArrays<'_> {
        fn array(data: &[f32], size: usize) -> ClientArray<'_> {
            ClientArray {
                size,
                stride: 0,
                data: ArrayData::F32(data),
            }
        }
        ClientArrays {
            vertex: Some(array(&self.vertices, 3)),
            color: None,
            normal: Some(array(&self.normals, 3)),
            edge_flag: None,
            tex_coords: [
                (!self.tex_coords.is_empty()).then(|| array(&self.tex_coords, 2)),
                None,
                None,
                None,
            ],
        }
    }
}

/// freeglut's circle table: n + 1 samples (cos, sin) of a full circle — or a half one — in
/// steps of (2)π/n computed in single precision; a negative n walks it the other way; the last
/// sample repeats the first (or is exactly (−1, 0) for the half circle).
fn circle_table(n: i32, half: bool) -> (Vec<f32>, Vec<f32>) {
    let size = n.unsigned_abs() as usize;
    let turn = if half { 1.0f32 } else { 2.0f32 };
    let angle = turn * std::f32::consts::PI / (if n == 0 { 1 } else { n }) as f32;
    let mut sin = vec![0.0f32; size + 1];
    let mut cos = vec![1.0f32; size + 1];
    for i in 1..size {
        let a = angle * i as f32;
        sin[i] = f64::from(a).sin() as f32;
        cos[i] = f64::from(a).cos() as f32;
    }
    if half {
        sin[size] = 0.0;
        cos[size] = -1.0;
    } else {
        sin[size] = sin[0];
        cos[size] = cos[0];
    }
    (cos, sin)
}

/// The sphere: the poles and `stacks − 1` rings of `slices` vertices (glutSolidSphere).
fn sphere(radius: f32, slices: i32, stacks: i32) -> Option<(Mesh, usize)> {
    if slices < 1 || stacks < 2 || !bounded(slices, stacks) {
        return None;
    }
    let (slices, stacks) = (slices as usize, stacks as usize);
    let n = slices * (stacks - 1) + 2;
    let (cos1, sin1) = circle_table(-(slices as i32), false);
    let (cos2, sin2) = circle_table(stacks as i32, true);
    let mut m = Mesh::with_capacity(n);
    m.push([0.0, 0.0, radius], [0.0, 0.0, 1.0]);
    for i in 1..stacks {
        for j in 0..slices {
            let (x, y, z) = (cos1[j] * sin2[i], sin1[j] * sin2[i], cos2[i]);
            m.push([x * radius, y * radius, z * radius], [x, y, z]);
        }
    }
    m.push([0.0, 0.0, -radius], [0.0, 0.0, -1.0]);
    Some((m, n))
}

/// The cone: its base disc (normals −z) and `stacks + 1` rings up to the apex.
fn cone(base: f32, height: f32, slices: i32, stacks: i32) -> Option<Mesh> {
    if slices < 1 || stacks < 1 || !bounded(slices, stacks) {
        return None;
    }
    let slices_u = slices as usize;
    let z_step = height / stacks as f32;
    let r_step = base / stacks as f32;
    let hyp = f64::from(height * height + base * base).sqrt();
    let (cosn, sinn) = (
        (f64::from(height) / hyp) as f32,
        (f64::from(base) / hyp) as f32,
    );
    let (cos, sin) = circle_table(-slices, false);
    let mut m = Mesh::with_capacity(slices_u * (stacks as usize + 2) + 1);
    let (mut z, mut r) = (0.0f32, base);
    m.push([0.0, 0.0, z], [0.0, 0.0, -1.0]);
    for j in 0..slices_u {
        m.push([cos[j] * r, sin[j] * r, z], [0.0, 0.0, -1.0]);
    }
    for _ in 0..=stacks {
        for j in 0..slices_u {
            m.push(
                [cos[j] * r, sin[j] * r, z],
                [cos[j] * cosn, sin[j] * cosn, sinn],
            );
        }
        z += z_step;
        r -= r_step;
    }
    Some(m)
}

/// The cylinder: its bottom disc, `stacks + 1` rings and its top disc.
fn cylinder(radius: f32, height: f32, slices: i32, stacks: i32) -> Option<(Mesh, usize)> {
    if slices < 1 || stacks < 1 || !bounded(slices, stacks) {
        return None;
    }
    let slices_u = slices as usize;
    let n = slices_u * (stacks as usize + 3) + 2;
    let z_step = height / stacks as f32;
    let (cos, sin) = circle_table(-slices, false);
    let mut m = Mesh::with_capacity(n);
    let mut z = 0.0f32;
    m.push([0.0, 0.0, 0.0], [0.0, 0.0, -1.0]);
    for j in 0..slices_u {
        m.push([cos[j] * radius, sin[j] * radius, z], [0.0, 0.0, -1.0]);
    }
    for _ in 0..=stacks {
        for j in 0..slices_u {
            m.push([cos[j] * radius, sin[j] * radius, z], [cos[j], sin[j], 0.0]);
        }
        z += z_step;
    }
    z -= z_step;
    for j in 0..slices_u {
        m.push([cos[j] * radius, sin[j] * radius, z], [0.0, 0.0, 1.0]);
    }
    m.push([0.0, 0.0, height], [0.0, 0.0, 1.0]);
    Some((m, n))
}

/// The torus: `rings` rings of `sides` vertices.
fn torus(inner: f32, outer: f32, sides: i32, rings: i32) -> Option<Mesh> {
    if sides < 2 || rings < 2 || !bounded(sides, rings) {
        return None;
    }
    let (cpsi, spsi) = circle_table(rings, false);
    let (cphi, sphi) = circle_table(-sides, false);
    let mut m = Mesh::with_capacity(sides as usize * rings as usize);
    for j in 0..rings as usize {
        for i in 0..sides as usize {
            let d = outer + cphi[i] * inner;
            m.push(
                [cpsi[j] * d, spsi[j] * d, sphi[i] * inner],
                [cpsi[j] * cphi[i], spsi[j] * cphi[i], sphi[i]],
            );
        }
    }
    Some(m)
}

/// Draws `parts` index runs of `per_part` indices each as `mode`.
fn draw_parts(c: &mut Context, mode: u32, indices: &[u32], per_part: usize, arrays: &ClientArrays) {
    for part in indices.chunks(per_part.max(1)) {
        c.draw_elements_from(mode, part, arrays);
    }
}

/// A strip closing a ring: (a(j), b(j)) for j in 0..n, then (a(0), b(0)) again.
fn closed_strip(n: usize, a: impl Fn(usize) -> u32, b: impl Fn(usize) -> u32, out: &mut Vec<u32>) {
    for j in (0..n).chain(std::iter::once(0)) {
        out.push(a(j));
        out.push(b(j));
    }
}

/// The GLUT objects (freeglut's geometry), drawn into the current context.
impl Context {
    /// glutSolidCube(size).
    pub fn glut_solid_cube(&mut self, size: f64) {
        cube().draw(self, false, size as f32);
    }

    /// glutWireCube(size).
    pub fn glut_wire_cube(&mut self, size: f64) {
        cube().draw(self, true, size as f32);
    }

    /// glutSolidTetrahedron().
    pub fn glut_solid_tetrahedron(&mut self) {
        tetrahedron().draw(self, false, 1.0);
    }

    /// glutWireTetrahedron().
    pub fn glut_wire_tetrahedron(&mut self) {
        tetrahedron().draw(self, true, 1.0);
    }

    /// glutSolidOctahedron().
    pub fn glut_solid_octahedron(&mut self) {
        octahedron().draw(self, false, 1.0);
    }

    /// glutWireOctahedron().
    pub fn glut_wire_octahedron(&mut self) {
        octahedron().draw(self, true, 1.0);
    }

    /// glutSolidDodecahedron().
    pub fn glut_solid_dodecahedron(&mut self) {
        dodecahedron().draw(self, false, 1.0);
    }

    /// glutWireDodecahedron().
    pub fn glut_wire_dodecahedron(&mut self) {
        dodecahedron().draw(self, true, 1.0);
    }

    /// glutSolidIcosahedron().
    pub fn glut_solid_icosahedron(&mut self) {
        icosahedron().draw(self, false, 1.0);
    }

    /// glutWireIcosahedron().
    pub fn glut_wire_icosahedron(&mut self) {
        icosahedron().draw(self, true, 1.0);
    }

    /// glutSolidRhombicDodecahedron() (freeglut).
    pub fn glut_solid_rhombic_dodecahedron(&mut self) {
        rhombic_dodecahedron().draw(self, false, 1.0);
    }

    /// glutWireRhombicDodecahedron() (freeglut).
    pub fn glut_wire_rhombic_dodecahedron(&mut self) {
        rhombic_dodecahedron().draw(self, true, 1.0);
    }

    /// glutSolidSierpinskiSponge(levels, offset, scale) (freeglut): 4^levels tetrahedra;
    /// nothing for a negative level or more than 10.
    pub fn glut_solid_sierpinski_sponge(&mut self, levels: i32, offset: [f64; 3], scale: f64) {
        if let Some(s) = sierpinski_sponge(levels, offset, scale as f32) {
            s.draw(self, false, 1.0);
        }
    }

    /// glutWireSierpinskiSponge(levels, offset, scale) (freeglut).
    pub fn glut_wire_sierpinski_sponge(&mut self, levels: i32, offset: [f64; 3], scale: f64) {
        if let Some(s) = sierpinski_sponge(levels, offset, scale as f32) {
            s.draw(self, true, 1.0);
        }
    }

    /// glutSolidSphere(radius, slices, stacks): one triangle strip per stack, from +z down.
    pub fn glut_solid_sphere(&mut self, radius: f64, slices: i32, stacks: i32) {
        let Some((m, n)) = sphere(radius as f32, slices, stacks) else {
            return;
        };
        let (sl, st, last) = (slices as u32, stacks as usize, n as u32 - 1);
        let mut idx = Vec::with_capacity((sl as usize + 1) * 2 * st);
        closed_strip(sl as usize, |j| j as u32 + 1, |_| 0, &mut idx);
        for i in 0..st as u32 - 2 {
            let o = 1 + i * sl;
            closed_strip(
                sl as usize,
                |j| o + j as u32 + sl,
                |j| o + j as u32,
                &mut idx,
            );
        }
        let o = 1 + (st as u32 - 2) * sl;
        closed_strip(sl as usize, |_| last, |j| o + j as u32, &mut idx);
        draw_parts(
            self,
            gl::TRIANGLE_STRIP,
            &idx,
            (sl as usize + 1) * 2,
            &m.arrays(),
        );
    }

    /// glutWireSphere(radius, slices, stacks): a line strip from pole to pole per slice, a line
    /// loop per stack.
    pub fn glut_wire_sphere(&mut self, radius: f64, slices: i32, stacks: i32) {
        let Some((m, n)) = sphere(radius as f32, slices, stacks) else {
            return;
        };
        let (sl, st) = (slices as u32, stacks as u32);
        let arrays = m.arrays();
        let mut slice_idx = Vec::new();
        for i in 0..sl {
            slice_idx.push(0);
            slice_idx.extend((0..st - 1).map(|j| 1 + i + j * sl));
            slice_idx.push(n as u32 - 1);
        }
        draw_parts(self, gl::LINE_STRIP, &slice_idx, st as usize + 1, &arrays);
        let stack_idx: Vec<u32> = (0..st - 1)
            .flat_map(|i| (0..sl).map(move |j| 1 + i * sl + j))
            .collect();
        draw_parts(self, gl::LINE_LOOP, &stack_idx, sl as usize, &arrays);
    }

    /// glutSolidCone(base, height, slices, stacks): the base disc, then a strip per stack.
    pub fn glut_solid_cone(&mut self, base: f64, height: f64, slices: i32, stacks: i32) {
        let Some(m) = cone(base as f32, height as f32, slices, stacks) else {
            return;
        };
        let sl = slices as u32;
        let mut idx = Vec::new();
        closed_strip(sl as usize, |_| 0, |j| j as u32 + 1, &mut idx);
        for i in 0..stacks as u32 {
            let o = 1 + (i + 1) * sl;
            closed_strip(
                sl as usize,
                |j| o + j as u32,
                |j| o + j as u32 + sl,
                &mut idx,
            );
        }
        draw_parts(
            self,
            gl::TRIANGLE_STRIP,
            &idx,
            (sl as usize + 1) * 2,
            &m.arrays(),
        );
    }

    /// glutWireCone(base, height, slices, stacks): a line from the base to the apex per slice,
    /// a loop per stack.
    pub fn glut_wire_cone(&mut self, base: f64, height: f64, slices: i32, stacks: i32) {
        let Some(m) = cone(base as f32, height as f32, slices, stacks) else {
            return;
        };
        self.wire_rings(&m, slices as u32, stacks as u32, stacks as u32);
    }

    /// glutSolidCylinder(radius, height, slices, stacks): bottom disc, a strip per stack, top
    /// disc.
    pub fn glut_solid_cylinder(&mut self, radius: f64, height: f64, slices: i32, stacks: i32) {
        let Some((m, n)) = cylinder(radius as f32, height as f32, slices, stacks) else {
            return;
        };
        let (sl, last) = (slices as u32, n as u32 - 1);
        let mut idx = Vec::new();
        closed_strip(sl as usize, |_| 0, |j| j as u32 + 1, &mut idx);
        for i in 0..stacks as u32 {
            let o = 1 + (i + 1) * sl;
            closed_strip(
                sl as usize,
                |j| o + j as u32,
                |j| o + j as u32 + sl,
                &mut idx,
            );
        }
        let o = 1 + (stacks as u32 + 2) * sl;
        closed_strip(sl as usize, |j| o + j as u32, |_| last, &mut idx);
        draw_parts(
            self,
            gl::TRIANGLE_STRIP,
            &idx,
            (sl as usize + 1) * 2,
            &m.arrays(),
        );
    }

    /// glutWireCylinder(radius, height, slices, stacks).
    pub fn glut_wire_cylinder(&mut self, radius: f64, height: f64, slices: i32, stacks: i32) {
        let Some((m, _)) = cylinder(radius as f32, height as f32, slices, stacks) else {
            return;
        };
        self.wire_rings(&m, slices as u32, stacks as u32, stacks as u32 + 1);
    }

    /// The cone's and cylinder's wire: GL_LINES along each slice from the first ring to ring
    /// `stacks`, then `loops` ring loops.
    fn wire_rings(&mut self, m: &Mesh, slices: u32, stacks: u32, loops: u32) {
        let arrays = m.arrays();
        let lines: Vec<u32> = (0..slices)
            .flat_map(|i| [1 + i + slices, 1 + i + (stacks + 1) * slices])
            .collect();
        self.draw_elements_from(gl::LINES, &lines, &arrays);
        let rings: Vec<u32> = (0..loops)
            .flat_map(|i| (0..slices).map(move |j| 1 + (i + 1) * slices + j))
            .collect();
        draw_parts(self, gl::LINE_LOOP, &rings, slices as usize, &arrays);
    }

    /// glutSolidTorus(inner, outer, sides, rings): a strip around the ring per side.
    pub fn glut_solid_torus(&mut self, inner: f64, outer: f64, sides: i32, rings: i32) {
        let Some(m) = torus(inner as f32, outer as f32, sides, rings) else {
            return;
        };
        let (ns, nr) = (sides as u32, rings as u32);
        let mut idx = Vec::new();
        for i in 0..ns {
            let next = if i == ns - 1 { 0 } else { i + 1 };
            closed_strip(
                nr as usize,
                |j| j as u32 * ns + i,
                |j| j as u32 * ns + next,
                &mut idx,
            );
        }
        draw_parts(
            self,
            gl::TRIANGLE_STRIP,
            &idx,
            (nr as usize + 1) * 2,
            &m.arrays(),
        );
    }

    /// glutWireTorus(inner, outer, sides, rings): a loop per ring, then a loop per side.
    pub fn glut_wire_torus(&mut self, inner: f64, outer: f64, sides: i32, rings: i32) {
        let Some(m) = torus(inner as f32, outer as f32, sides, rings) else {
            return;
        };
        let (ns, nr) = (sides as u32, rings as u32);
        let arrays = m.arrays();
        let ring_idx: Vec<u32> = (0..nr * ns).collect();
        draw_parts(self, gl::LINE_LOOP, &ring_idx, ns as usize, &arrays);
        let side_idx: Vec<u32> = (0..ns)
            .flat_map(|i| (0..nr).map(move |j| j * ns + i))
            .collect();
        draw_parts(self, gl::LINE_LOOP, &side_idx, nr as usize, &arrays);
    }
}

mod polyhedra;
mod teaset;
use polyhedra::{
    cube, dodecahedron, icosahedron, octahedron, rhombic_dodecahedron, sierpinski_sponge,
    tetrahedron,
};

#[cfg(test)]
mod tests;
