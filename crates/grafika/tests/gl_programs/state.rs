//! Edge flags, glColorMaterial, the fragment operations, quad splitting, the attribute stack, client arrays.

use super::*;

/// Edge flags (tests/c/gl_programs.c "edge_flags"): in GL_LINE mode a square of two triangles
/// without its diagonal and a pentagon with two hidden edges; in GL_POINT mode only the
/// vertices that start a boundary edge.
#[test]
fn edge_flags_match_mesa() {
    run("edge_flags", 200, 100, |c| {
        c.clear(gl::COLOR_BUFFER_BIT);
        project_2d(c, 0.0, 10.0, 0.0, 10.0);
        c.point_size(3.0);
        c.polygon_mode(gl::FRONT_AND_BACK, gl::LINE);
        c.viewport(0, 0, 100, 100);
        c.color3(1.0, 0.8, 0.2);
        c.begin(gl::TRIANGLES);
        c.edge_flag(true);
        c.vertex2(1.2, 1.3);
        c.vertex2(8.7, 1.1);
        c.edge_flag(false);
        c.vertex2(8.9, 8.8);
        c.vertex2(1.2, 1.3);
        c.edge_flag(true);
        c.vertex2(8.9, 8.8);
        c.vertex2(1.1, 8.6);
        c.end();
        c.viewport(100, 0, 100, 100);
        c.color3(0.3, 0.7, 1.0);
        c.begin(gl::POLYGON);
        for (flag, x, y) in [
            (true, 5.0, 0.8),
            (false, 9.1, 4.0),
            (true, 7.6, 9.0),
            (true, 2.4, 9.1),
            (false, 0.9, 4.2),
        ] {
            c.edge_flag(flag);
            c.vertex2(x, y);
        }
        c.end();
        c.polygon_mode(gl::FRONT_AND_BACK, gl::POINT);
        c.color3(1.0, 0.3, 1.0);
        c.begin(gl::QUADS);
        for (flag, x, y) in [
            (true, 3.5, 3.4),
            (false, 6.5, 3.6),
            (true, 6.4, 6.5),
            (false, 3.6, 6.4),
        ] {
            c.edge_flag(flag);
            c.vertex2(x, y);
        }
        c.end();
        c.edge_flag(true);
    });
}

/// A lit unit square in cell `cell` of a 4 × 2 grid of 50 × 50 viewports (top row first).
pub(crate) fn lit_square(c: &mut Context, cell: i32) {
    c.viewport(50 * (cell % 4), 50 * (1 - cell / 4), 50, 50);
    c.normal3(0.0, 0.0, 1.0);
    c.rect(-0.8, -0.8, 0.8, 0.8);
}

/// glColorMaterial as Mesa applies it (tests/c/gl_programs.c "color_material"): a diffuse set
/// before enabling survives the enable; glColor while enabled sets the tracked colour; the
/// material keeps it when disabled; enabling and changing the mode copy the current colour;
/// glMaterial of a tracked colour is ignored; per-vertex colours; two-sided from the back.
#[test]
pub(crate) fn color_material_matches_mesa() {
    run("color_material", 200, 100, |c| {
        let half = [0.5, 0.5, 0.5, 1.0];
        let grey = [0.25, 0.25, 0.25, 1.0];
        c.clear(gl::COLOR_BUFFER_BIT);
        c.matrix_mode(gl::PROJECTION);
        c.load_identity();
        c.enable(gl::LIGHTING);
        c.enable(gl::LIGHT0);
        c.material(gl::FRONT, gl::DIFFUSE, half);
        c.color_material(gl::FRONT, gl::DIFFUSE);
        c.enable(gl::COLOR_MATERIAL);
        lit_square(c, 0);
        c.color3(0.3, 0.6, 0.9);
        lit_square(c, 1);
        c.disable(gl::COLOR_MATERIAL);
        c.color3(1.0, 1.0, 1.0);
        c.material(gl::FRONT, gl::AMBIENT, grey);
        lit_square(c, 2);
        c.enable(gl::COLOR_MATERIAL);
        c.color_material(gl::FRONT, gl::EMISSION);
        c.color3(0.3, 0.1, 0.1);
        lit_square(c, 3);
        c.material(gl::FRONT, gl::EMISSION, grey);
        lit_square(c, 4);
        c.viewport(50, 0, 50, 50);
        c.begin(gl::QUADS);
        let quad = [
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
            [1.0, 1.0, 0.0],
        ];
        for (k, q) in quad.iter().enumerate() {
            c.color3(q[0], q[1], q[2]);
            let x = if k == 0 || k == 3 { -0.8 } else { 0.8 };
            c.vertex2(x, if k < 2 { -0.8 } else { 0.8 });
        }
        c.end();
        c.disable(gl::COLOR_MATERIAL);
        c.color3(0.0, 0.0, 0.0);
        lit_square(c, 6);
        c.color_material(gl::FRONT_AND_BACK, gl::AMBIENT_AND_DIFFUSE);
        c.light_model(gl::LIGHT_MODEL_TWO_SIDE, [1.0; 4]);
        c.enable(gl::COLOR_MATERIAL);
        c.color3(0.9, 0.5, 0.2);
        c.viewport(150, 0, 50, 50);
        c.normal3(0.0, 0.0, -1.0);
        c.rect(0.8, -0.8, -0.8, 0.8);
    });
}

/// glColorMask (also on a scissored glClear), glLogicOp (XOR, AND_REVERSE, INVERT),
/// glBlendEquation (SUBTRACT, REVERSE_SUBTRACT, MIN, MAX), glBlendColor with the CONSTANT
/// factors, and the projection as a transposed matrix (tests/c/gl_programs.c "fragment_ops").
#[test]
fn fragment_operations_match_mesa() {
    run("fragment_ops", 250, 100, |c| {
        let ortho_rows = [
            0.2, 0.0, 0.0, -1.0, 0.0, 0.2, 0.0, -1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
        ];
        let shift_rows = [
            1.0, 0.0, 0.0, 0.5, 0.0, 1.0, 0.0, 0.5, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
        ];
        c.clear_color(0.1, 0.1, 0.1, 1.0);
        c.clear(gl::COLOR_BUFFER_BIT);
        c.matrix_mode(gl::PROJECTION);
        c.load_transpose_matrix(ortho_rows);
        c.matrix_mode(gl::MODELVIEW);
        c.load_identity();
        c.mult_transpose_matrix(shift_rows);
        c.enable(gl::SCISSOR_TEST);
        for i in 0..10 {
            let (x, y) = (50 * (i % 5), 50 * (1 - i / 5));
            c.viewport(x, y, 50, 50);
            c.scissor(x, y, 50, 50);
            c.begin(gl::POLYGON);
            c.color4(1.0, 0.2, 0.2, 0.3);
            c.vertex2(0.0, 0.0);
            c.color4(0.2, 1.0, 0.2, 0.9);
            c.vertex2(9.0, 0.0);
            c.color4(0.3, 0.4, 1.0, 0.6);
            c.vertex2(9.0, 9.0);
            c.color4(1.0, 1.0, 0.2, 0.1);
            c.vertex2(0.0, 9.0);
            c.end();
            let blend = |c: &mut Context, s, d, e| {
                c.enable(gl::BLEND);
                c.blend_func(s, d);
                c.blend_equation(e);
            };
            match i {
                0 => c.color_mask(false, true, true, true),
                1..=3 => {
                    c.enable(gl::COLOR_LOGIC_OP);
                    c.logic_op([gl::XOR, gl::AND_REVERSE, gl::INVERT][i as usize - 1]);
                }
                4 => blend(c, gl::ONE, gl::ONE, gl::FUNC_SUBTRACT),
                5 => blend(c, gl::SRC_ALPHA, gl::ONE, gl::FUNC_REVERSE_SUBTRACT),
                6 => blend(c, gl::ONE, gl::ZERO, gl::MIN),
                7 => blend(c, gl::ONE, gl::ZERO, gl::MAX),
                8 => {
                    c.blend_color(0.2, 0.5, 0.8, 0.25);
                    blend(
                        c,
                        gl::CONSTANT_COLOR,
                        gl::ONE_MINUS_CONSTANT_COLOR,
                        gl::FUNC_ADD,
                    );
                }
                _ => {
                    c.blend_color(0.2, 0.5, 0.8, 0.25);
                    blend(
                        c,
                        gl::CONSTANT_ALPHA,
                        gl::ONE_MINUS_CONSTANT_ALPHA,
                        gl::FUNC_ADD,
                    );
                }
            }
            c.color4(0.8, 0.4, 0.2, 0.6);
            c.rect(2.0, 2.0, 7.0, 5.0);
            if i == 0 {
                c.clear_color(1.0, 1.0, 1.0, 1.0);
                c.scissor(x + 5, y + 35, 40, 10);
                c.clear(gl::COLOR_BUFFER_BIT);
            }
            c.color_mask(true, true, true, true);
            c.disable(gl::COLOR_LOGIC_OP);
            c.disable(gl::BLEND);
            c.blend_equation(gl::FUNC_ADD);
            c.blend_func(gl::ONE, gl::ZERO);
        }
        c.disable(gl::SCISSOR_TEST);
    });
}

/// A smooth quad red, green, blue, yellow split as Mesa's llvmpipe splits it: along v0–v2 in
/// immediate mode (left), along v1–v3 from a display list (right) (tests/c/gl_programs.c
/// "quad_lists").
#[test]
fn quads_split_as_mesa_splits_them() {
    run("quad_lists", 100, 50, |c| {
        let colour = [
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
            [1.0, 1.0, 0.0],
        ];
        let corner = [(0.5, 0.5), (9.5, 0.5), (9.5, 9.5), (0.5, 9.5)];
        let quad = |c: &mut Context| {
            c.begin(gl::QUADS);
            for (k, &(x, y)) in corner.iter().enumerate() {
                c.color3(colour[k][0], colour[k][1], colour[k][2]);
                c.vertex2(x, y);
            }
            c.end();
        };
        let list = c.gen_lists(1);
        c.clear(gl::COLOR_BUFFER_BIT);
        project_2d(c, 0.0, 10.0, 0.0, 10.0);
        c.new_list(list, gl::COMPILE);
        quad(c);
        c.end_list();
        c.viewport(0, 0, 50, 50);
        quad(c);
        c.viewport(50, 0, 50, 50);
        c.call_list(list);
        c.delete_lists(list, 1);
    });
}

/// glPushAttrib/glPopAttrib of single groups, nested, of everything and inside a display list
/// (tests/c/gl_programs.c "attrib_stack").
#[test]
pub(crate) fn attribute_stack_matches_mesa() {
    run("attrib_stack", 200, 100, |c| {
        let cell = |c: &mut Context, i: i32| c.viewport(50 * i, 0, 50, 100);
        let list = c.gen_lists(1);
        c.clear(gl::COLOR_BUFFER_BIT);
        project_2d(c, 0.0, 10.0, 0.0, 20.0);
        c.matrix_mode(gl::MODELVIEW);
        c.load_identity();
        c.line_width(3.0);
        c.color3(1.0, 0.5, 0.1);
        cell(c, 0);
        c.push_attrib(gl::LINE_BIT | gl::CURRENT_BIT);
        c.line_width(1.0);
        c.color3(0.2, 0.4, 1.0);
        let line = |c: &mut Context, y: f64| {
            c.begin(gl::LINES);
            c.vertex2(1.0, y);
            c.vertex2(9.0, y + 2.0);
            c.end();
        };
        line(c, 16.0);
        c.pop_attrib();
        line(c, 12.0);
        cell(c, 1);
        c.push_attrib(gl::ENABLE_BIT);
        c.enable(gl::LIGHTING);
        c.enable(gl::LIGHT0);
        c.normal3(0.0, 0.0, 1.0);
        c.rect(1.0, 11.0, 9.0, 19.0);
        c.pop_attrib();
        c.rect(1.0, 1.0, 9.0, 9.0);
        cell(c, 2);
        c.push_attrib(gl::POLYGON_BIT);
        c.polygon_mode(gl::FRONT_AND_BACK, gl::LINE);
        c.push_attrib(gl::COLOR_BUFFER_BIT);
        c.enable(gl::BLEND);
        c.blend_func(gl::ONE, gl::ONE);
        c.color3(0.3, 0.3, 0.9);
        c.rect(1.0, 11.0, 9.0, 19.0);
        c.pop_attrib();
        c.rect(2.0, 12.0, 8.0, 18.0);
        c.pop_attrib();
        c.rect(2.0, 2.0, 8.0, 8.0);
        cell(c, 3);
        c.new_list(list, gl::COMPILE);
        c.push_attrib(gl::ALL_ATTRIB_BITS);
        c.viewport(150, 50, 25, 25);
        c.matrix_mode(gl::PROJECTION);
        c.load_identity();
        c.glu_ortho_2d(0.0, 10.0, 0.0, 10.0);
        c.enable(gl::FOG);
        c.fog(gl::FOG_MODE, [gl::LINEAR as f32; 4]);
        c.fog(gl::FOG_END, [2.0; 4]);
        c.shade_model(gl::FLAT);
        let triangle = |c: &mut Context, a: [f32; 3], b: [f32; 3], top: f64| {
            c.begin(gl::TRIANGLES);
            c.color3(a[0], a[1], a[2]);
            c.vertex2(1.0, 1.0);
            c.vertex2(9.0, 1.0);
            c.color3(b[0], b[1], b[2]);
            c.vertex2(5.0, top);
            c.end();
        };
        triangle(c, [0.9, 0.9, 0.2], [0.2, 0.9, 0.9], 9.0);
        c.pop_attrib();
        c.end_list();
        c.call_list(list);
        c.translate(0.0, -0.5, 0.0);
        triangle(c, [0.9, 0.2, 0.2], [0.2, 0.9, 0.2], 4.0);
        c.delete_lists(list, 1);
    });
}

/// Bytes in the machine's order, as a C struct array lays them out.
pub(crate) fn bytes_of(parts: &[&[u8]]) -> std::sync::Arc<[u8]> {
    parts.concat().into()
}

pub(crate) fn f32s(v: &[f32]) -> Vec<u8> {
    v.iter().flat_map(|x| x.to_ne_bytes()).collect()
}

/// Client arrays in every OpenGL 1.1 form: interleaved formats, a shared stride over short
/// vertices, byte normals and edge flags, glDrawRangeElements, glPushClientAttrib
/// (tests/c/gl_programs.c "client_arrays").
#[test]
fn client_arrays_match_mesa() {
    use grafika::gl::arrays::{Array, ArraySource};
    run("client_arrays", 100, 100, |c| {
        let c4ub_v3f: Vec<u8> = [
            ([255, 40, 40, 255], [0.5, 0.5, 0.0]),
            ([40, 255, 40, 255], [4.5, 0.8, 0.0]),
            ([40, 40, 255, 255], [4.2, 4.6, 0.0]),
            ([255, 255, 40, 255], [0.7, 4.4, 0.0]),
        ]
        .iter()
        .flat_map(|(rgba, v)| [rgba.to_vec(), f32s(v)].concat())
        .collect();
        let n3f_v3f: [f32; 24] = [
            0.0, 0.0, 1.0, 5.5, 0.5, 0.0, 0.6, 0.0, 0.8, 9.5, 0.5, 0.0, 0.0, 0.6, 0.8, 9.5, 4.5,
            0.0, -0.6, 0.0, 0.8, 5.5, 4.5, 0.0,
        ];
        let t2f_c3f_v3f: [f32; 24] = [
            0.0, 0.0, 1.0, 0.5, 0.0, 0.5, 5.5, 0.0, 1.0, 0.0, 0.0, 1.0, 0.5, 4.5, 5.5, 0.0, 1.0,
            1.0, 0.5, 0.0, 1.0, 2.5, 9.5, 0.0,
        ];
        // struct { short xy[2]; signed char n[3]; unsigned char edge; }: 8 bytes.
        let stridden: Vec<u8> = [
            ([6i16, 6], [0i8, 0, 127], 1u8),
            ([9, 6], [0, 0, 127], 0),
            ([9, 9], [0, 90, 90], 1),
            ([6, 9], [90, 0, 90], 0),
        ]
        .iter()
        .flat_map(|(xy, n, e)| {
            let mut b: Vec<u8> = xy.iter().flat_map(|v| v.to_ne_bytes()).collect();
            b.extend(n.iter().map(|&v| v as u8));
            b.push(*e);
            b
        })
        .collect();
        c.clear(gl::COLOR_BUFFER_BIT);
        project_2d(c, 0.0, 10.0, 0.0, 10.0);
        c.interleaved_arrays(gl::C4UB_V3F, 0, ArraySource::Shared(c4ub_v3f.into()));
        c.draw_arrays(gl::QUADS, 0, 4);
        c.enable(gl::LIGHTING);
        c.enable(gl::LIGHT0);
        c.interleaved_arrays(gl::N3F_V3F, 0, n3f_v3f.as_slice().into());
        c.draw_range_elements(gl::TRIANGLES, 0, 3, &[0, 1, 2, 0, 2, 3]);
        c.disable(gl::LIGHTING);
        c.push_client_attrib(gl::CLIENT_VERTEX_ARRAY_BIT);
        c.interleaved_arrays(gl::T2F_C3F_V3F, 0, t2f_c3f_v3f.as_slice().into());
        c.draw_arrays(gl::TRIANGLES, 0, 3);
        c.pop_client_attrib();
        c.disable_client_state(gl::NORMAL_ARRAY);
        let s = ArraySource::Shared(bytes_of(&[&stridden]));
        let at = |offset: usize| ArraySource::Shared(bytes_of(&[&stridden[offset..]]));
        c.array_pointer(Array::Vertex, 2, gl::SHORT, 8, s);
        c.array_pointer(Array::Normal, 3, gl::BYTE, 8, at(4));
        c.array_pointer(Array::EdgeFlag, 1, gl::UNSIGNED_BYTE, 8, at(7));
        c.enable_client_state(gl::NORMAL_ARRAY);
        c.enable_client_state(gl::EDGE_FLAG_ARRAY);
        c.enable(gl::LIGHTING);
        c.polygon_mode(gl::FRONT_AND_BACK, gl::LINE);
        c.draw_arrays(gl::POLYGON, 0, 4);
        c.polygon_mode(gl::FRONT_AND_BACK, gl::FILL);
        c.disable(gl::LIGHTING);
        for a in [gl::EDGE_FLAG_ARRAY, gl::NORMAL_ARRAY, gl::VERTEX_ARRAY] {
            c.disable_client_state(a);
        }
    });
}
