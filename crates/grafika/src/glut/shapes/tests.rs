use super::*;

#[test]
fn polyhedra_are_closed_and_wound_outwards() {
    for p in [
        cube(),
        tetrahedron(),
        octahedron(),
        dodecahedron(),
        icosahedron(),
    ] {
        // Every edge is shared by exactly two faces, walked once each way.
        let mut edges = std::collections::HashMap::new();
        for f in &p.faces {
            for k in 0..f.len() {
                *edges.entry((f[k], f[(k + 1) % f.len()])).or_insert(0) += 1;
            }
        }
        for (&(a, b), &n) in &edges {
            assert_eq!(n, 1);
            assert_eq!(edges.get(&(b, a)), Some(&1));
        }
        // Each face normal points away from the centre, along the face's own winding.
        for (f, n) in p.faces.iter().zip(&p.normals) {
            let c = f.iter().fold([0.0f32; 3], |s, &k| {
                std::array::from_fn(|i| s[i] + p.vertices[k][i])
            });
            let dot: f32 = (0..3).map(|i| c[i] * n[i]).sum();
            assert!(dot > 0.0);
        }
    }
    // The radii freeglut uses.
    let r = |v: [f32; 3]| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    assert!(icosahedron()
        .vertices
        .iter()
        .all(|&v| (r(v) - 1.0).abs() < 1e-6));
    assert!(tetrahedron()
        .vertices
        .iter()
        .all(|&v| (r(v) - 1.0).abs() < 1e-6));
    assert!(dodecahedron()
        .vertices
        .iter()
        .all(|&v| (r(v) - 3.0f32.sqrt()).abs() < 1e-6));
}

#[test]
fn round_objects_have_freeglut_s_vertex_counts() {
    assert_eq!(sphere(1.0, 16, 12).unwrap().1, 16 * 11 + 2);
    assert_eq!(cylinder(1.0, 2.0, 14, 3).unwrap().1, 14 * 6 + 2);
    assert_eq!(
        cone(1.0, 2.0, 12, 4).unwrap().vertices.len(),
        3 * (12 * 6 + 1)
    );
    assert_eq!(torus(0.3, 1.0, 10, 18).unwrap().vertices.len(), 3 * 180);
    let (cos, sin) = circle_table(-4, false);
    assert_eq!((cos[4], sin[4]), (1.0, 0.0));
    assert!(sin[1] < 0.0, "a negative count walks clockwise");
}

#[test]
fn bad_sizes_draw_nothing_in_bounded_time() {
    let mut c = Context::new(16, 16).unwrap();
    c.glut_solid_sphere(1.0, -3, 10);
    c.glut_wire_sphere(1.0, 0, 0);
    c.glut_solid_torus(0.2, 1.0, 1, 1);
    c.glut_solid_cone(1.0, 1.0, i32::MAX, i32::MAX);
    c.glut_wire_cylinder(f64::NAN, f64::INFINITY, 8, 2);
    c.glut_solid_cube(f64::NAN);
    assert!(c.framebuffer().color.pixels().iter().all(|p| p.r == 0));
    assert_eq!(c.get_error(), gl::NO_ERROR);
    // Inside glBegin/glEnd a shape's draw calls are errors, as freeglut's would be.
    c.begin(gl::TRIANGLES);
    c.glut_solid_octahedron();
    c.end();
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
}
