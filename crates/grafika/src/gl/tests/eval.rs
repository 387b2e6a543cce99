//! Evaluators through the GL layer: errors, queries, the current values kept, lists.

use super::*;

#[test]
fn maps_are_checked_and_read_back() {
    let mut c = ctx();
    let line = vec![0.0, 0.0, 0.0, 1.0, 2.0, 0.0];
    c.map1(gl::MAP1_VERTEX_3, 0.0, 0.0, 3, 2, line.clone());
    assert_eq!(c.get_error(), gl::INVALID_VALUE, "an empty domain");
    c.map1(gl::MAP1_VERTEX_3, 0.0, 1.0, 3, 0, line.clone());
    assert_eq!(c.get_error(), gl::INVALID_VALUE, "order 0");
    c.map1(gl::MAP1_VERTEX_3, 0.0, 1.0, 2, 2, line.clone());
    assert_eq!(
        c.get_error(),
        gl::INVALID_VALUE,
        "a stride below the components"
    );
    c.map1(gl::MAP1_VERTEX_3, 0.0, 1.0, 3, 3, line.clone());
    assert_eq!(c.get_error(), gl::INVALID_VALUE, "too few points");
    c.map1(gl::MAP2_VERTEX_3, 0.0, 1.0, 3, 2, line.clone());
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    c.map1(gl::MAP1_VERTEX_3, 2.0, 4.0, 3, 2, line.clone());
    assert_eq!(c.get_error(), gl::NO_ERROR);
    assert_eq!(c.get_mapdv(gl::MAP1_VERTEX_3, gl::ORDER), [2.0]);
    assert_eq!(c.get_mapdv(gl::MAP1_VERTEX_3, gl::DOMAIN), [2.0, 4.0]);
    assert_eq!(c.get_mapdv(gl::MAP1_VERTEX_3, gl::COEFF), line);
    assert_eq!(c.get_mapdv(gl::MAP2_NORMAL, gl::COEFF), [0.0, 0.0, 1.0]);
    assert_eq!(c.get_mapdv(gl::MAP2_NORMAL, gl::ORDER), [1.0, 1.0]);
    assert!(c.get_mapdv(gl::MAP1_VERTEX_3, gl::LINE).is_empty());
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    c.map_grid1(0, 0.0, 1.0);
    assert_eq!(c.get_error(), gl::INVALID_VALUE);
    c.eval_mesh1(gl::FILL, 0, 4);
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    c.eval_mesh2(gl::POLYGON, 0, 1, 0, 1);
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    c.map_grid2(4, 0.0, 2.0, 3, -1.0, 1.0);
    assert_eq!(c.get_integerv(gl::MAP2_GRID_SEGMENTS), [4, 3]);
    assert_eq!(c.get_floatv(gl::MAP2_GRID_DOMAIN), [0.0, 2.0, -1.0, 1.0]);
    c.enable(gl::MAP1_VERTEX_3);
    c.enable(gl::AUTO_NORMAL);
    assert!(c.is_enabled(gl::MAP1_VERTEX_3) && c.is_enabled(gl::AUTO_NORMAL));
    assert!(!c.is_enabled(gl::MAP2_VERTEX_3));
}

#[test]
fn eval_coord_draws_with_the_map_values_and_keeps_the_current_ones() {
    let mut c = ctx();
    c.matrix_mode(gl::PROJECTION);
    c.ortho(0.0, 32.0, 0.0, 32.0, -1.0, 1.0);
    // A triangle whose corners come from a linear map over [0, 2], coloured by a second map.
    c.map1(
        gl::MAP1_VERTEX_3,
        0.0,
        2.0,
        3,
        2,
        vec![2.0, 2.0, 0.0, 30.0, 2.0, 0.0],
    );
    c.map1(
        gl::MAP1_COLOR_4,
        0.0,
        2.0,
        4,
        2,
        vec![1.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0],
    );
    c.color3(0.0, 0.0, 1.0);
    c.begin(gl::TRIANGLES);
    c.eval_coord1(1.0); // no vertex map enabled yet: nothing
    c.end();
    c.enable(gl::MAP1_VERTEX_3);
    c.enable(gl::MAP1_COLOR_4);
    let list = c.gen_lists(1);
    c.new_list(list, gl::COMPILE);
    c.begin(gl::TRIANGLES);
    c.eval_coord1(0.0);
    c.eval_coord1(2.0);
    c.vertex2(16.0, 30.0); // a plain vertex takes the current colour, not the map's
    c.end();
    c.end_list();
    c.call_list(list);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    assert_eq!(c.get_floatv(gl::CURRENT_COLOR), [0.0, 0.0, 1.0, 1.0]);
    let p = c.picture().get(16, 3).unwrap();
    assert!(p.r > 150 && p.b < 100, "near the red edge: {p:?}");
    let q = c.picture().get(16, 27).unwrap();
    assert!(q.b > 150, "near the blue apex: {q:?}");
    // EvalPoint and EvalMesh follow the grid: two points at u = 0.5 and 1.5.
    c.clear(gl::COLOR_BUFFER_BIT);
    c.map_grid1(4, 0.0, 2.0);
    c.begin(gl::POINTS);
    c.eval_point1(1);
    c.eval_point1(3);
    c.end();
    let lit: Vec<(i32, i32)> = (0..32)
        .flat_map(|y| (0..32).map(move |x| (x, y)))
        .filter(|&(x, y)| c.picture().get(x, y).unwrap().r > 0)
        .collect();
    assert_eq!(lit, [(9, 2), (23, 2)]);
}
