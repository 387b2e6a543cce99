//! Evaluators (tests/c/gl_programs.c "evaluators", call for call).

use super::*;

/// A cubic Bézier curve with a colour map (glEvalMesh1) and its points (glEvalCoord1), a lit
/// bicubic patch with GL_AUTO_NORMAL (glEvalMesh2 fill), and a coloured patch as lines with
/// grid points (glEvalMesh2 line, glEvalPoint2).
#[test]
fn evaluators_match_mesa() {
    run("evaluators", 250, 125, |c| {
        let curve = [
            -4.5, -1.5, 0.0, -3.5, 1.8, 0.0, -1.5, -1.8, 0.0, -0.5, 1.5, 0.0,
        ];
        let curve_colour = [1.0, 0.2, 0.2, 1.0, 0.2, 0.4, 1.0, 1.0];
        let patch_colour = [
            1.0, 1.0, 0.0, 1.0, 0.0, 1.0, 1.0, 1.0, 1.0, 0.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0,
        ];
        let mut patch = Vec::new();
        for i in 0..4 {
            for j in 0..4 {
                let bump = (i == 1 || i == 2) && (j == 1 || j == 2);
                let z = if bump { 2.0 } else { -0.5 * (i % 3) as f32 };
                patch.extend([-1.5 + i as f32, -1.5 + j as f32, z].map(f64::from));
            }
        }
        let f32s = |v: &[f32]| v.iter().map(|&x| f64::from(x)).collect::<Vec<f64>>();
        c.clear_color(0.05, 0.05, 0.1, 1.0);
        c.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
        c.matrix_mode(gl::PROJECTION);
        c.load_identity();
        c.ortho(-5.0, 5.0, -2.5, 2.5, -5.0, 5.0);
        c.matrix_mode(gl::MODELVIEW);
        c.load_identity();
        c.map1(gl::MAP1_VERTEX_3, 0.0, 1.0, 3, 4, f32s(&curve));
        c.map1(gl::MAP1_COLOR_4, 0.0, 1.0, 4, 2, f32s(&curve_colour));
        c.enable(gl::MAP1_VERTEX_3);
        c.enable(gl::MAP1_COLOR_4);
        c.map_grid1(30, 0.0, 1.0);
        c.line_width(2.0);
        c.eval_mesh1(gl::LINE, 0, 30);
        c.point_size(5.0);
        c.disable(gl::MAP1_COLOR_4);
        c.color3(1.0, 1.0, 0.3);
        c.begin(gl::POINTS);
        for i in 0..=8 {
            c.eval_coord1(f64::from(i as f32 / 8.0));
        }
        c.end();
        c.disable(gl::MAP1_VERTEX_3);
        c.enable(gl::DEPTH_TEST);
        c.enable(gl::LIGHTING);
        c.enable(gl::LIGHT0);
        c.light(gl::LIGHT0, gl::POSITION, [0.3, 0.6, 1.0, 0.0]);
        c.enable(gl::AUTO_NORMAL);
        c.enable(gl::NORMALIZE);
        c.map2d(
            gl::MAP2_VERTEX_3,
            (0.0, 1.0, 3, 4),
            (0.0, 1.0, 12, 4),
            &patch,
        );
        c.enable(gl::MAP2_VERTEX_3);
        c.map_grid2(12, 0.0, 1.0, 10, 0.0, 1.0);
        c.push_matrix();
        c.translate(1.2, 0.0, 0.0);
        c.rotate(-130.0, 1.0, 0.0, 0.0);
        c.rotate(20.0, 0.0, 0.0, 1.0);
        c.scale(0.7, 0.7, 0.7);
        c.eval_mesh2(gl::FILL, 0, 12, 0, 10);
        c.pop_matrix();
        c.disable(gl::LIGHTING);
        c.disable(gl::AUTO_NORMAL);
        c.map2d(
            gl::MAP2_COLOR_4,
            (0.0, 1.0, 4, 2),
            (0.0, 1.0, 8, 2),
            &f32s(&patch_colour),
        );
        c.enable(gl::MAP2_COLOR_4);
        c.map_grid2(8, 0.0, 1.0, 6, 0.0, 1.0);
        c.line_width(1.0);
        c.push_matrix();
        c.translate(3.8, 0.0, 0.0);
        c.rotate(-40.0, 1.0, 0.0, 0.0);
        c.scale(0.45, 0.6, 0.6);
        c.eval_mesh2(gl::LINE, 0, 8, 0, 6);
        c.point_size(3.0);
        c.begin(gl::POINTS);
        for j in (0..=6).step_by(2) {
            for i in (0..=8).step_by(2) {
                c.eval_point2(i, j);
            }
        }
        c.end();
        c.pop_matrix();
        c.disable(gl::MAP2_COLOR_4);
        c.disable(gl::MAP2_VERTEX_3);
        c.disable(gl::DEPTH_TEST);
        c.disable(gl::NORMALIZE);
        c.line_width(1.0);
        c.point_size(1.0);
    });
}
