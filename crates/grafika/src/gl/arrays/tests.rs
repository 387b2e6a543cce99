use super::*;

fn setup(c: &mut Context) {
    c.matrix_mode(gl::PROJECTION);
    c.glu_ortho_2d(0.0, 16.0, 0.0, 16.0);
}

#[test]
fn arrays_draw_like_immediate_mode() {
    let pos: [f32; 8] = [1.0, 1.0, 15.0, 1.0, 15.0, 15.0, 1.0, 15.0];
    let col: [u8; 12] = [255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 0];
    let arrays = ClientArrays {
        vertex: Some(ClientArray {
            size: 2,
            stride: 0,
            data: ArrayData::F32(&pos),
        }),
        color: Some(ClientArray {
            size: 3,
            stride: 0,
            data: ArrayData::U8(&col),
        }),
        normal: None,
        edge_flag: None,
        tex_coords: [None; 4],
    };
    let mut a = Context::new(16, 16).unwrap();
    setup(&mut a);
    a.draw_arrays_from(gl::QUADS, 0, 4, &arrays);
    let mut b = Context::new(16, 16).unwrap();
    setup(&mut b);
    b.begin(gl::QUADS);
    for k in 0..4 {
        b.color3ub(col[3 * k], col[3 * k + 1], col[3 * k + 2]);
        b.vertex2(f64::from(pos[2 * k]), f64::from(pos[2 * k + 1]));
    }
    b.end();
    assert_eq!(a.framebuffer().color, b.framebuffer().color);
    // Indexed: the same quad as two triangles.
    let mut e = Context::new(16, 16).unwrap();
    setup(&mut e);
    e.draw_elements_from(gl::TRIANGLES, &[0, 1, 2, 0, 2, 3, 99], &arrays);
    assert_eq!(e.get_error(), gl::NO_ERROR);
    assert!(e.framebuffer().color.get(8, 8).unwrap().r > 0);
    // Errors.
    e.draw_arrays_from(gl::QUADS, 0, -1, &arrays);
    assert_eq!(e.get_error(), gl::INVALID_VALUE);
    e.draw_arrays_from(77, 0, 4, &arrays);
    assert_eq!(e.get_error(), gl::INVALID_ENUM);
}

#[test]
fn lists_keep_the_dereferenced_vertices() {
    let mut pos = vec![1.0f64, 1.0, 0.0, 15.0, 1.0, 0.0, 8.0, 15.0, 0.0];
    let mut c = Context::new(16, 16).unwrap();
    setup(&mut c);
    c.new_list(1, gl::COMPILE);
    c.draw_arrays_from(
        gl::TRIANGLES,
        0,
        3,
        &ClientArrays {
            vertex: Some(ClientArray {
                size: 3,
                stride: 0,
                data: ArrayData::F64(&pos),
            }),
            ..ClientArrays::default()
        },
    );
    c.end_list();
    pos.iter_mut().for_each(|v| *v = -100.0); // changing the array afterwards changes nothing
    c.call_list(1);
    assert!(c.framebuffer().color.get(8, 5).unwrap().r > 0);
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

#[test]
fn client_state_is_checked_and_short_shared_arrays_are_not_overread() {
    let mut c = Context::new(16, 16).unwrap();
    setup(&mut c);
    let pos: &[f32] = &[1.0, 1.0, 15.0, 1.0, 8.0, 15.0];
    c.array_pointer(Array::Vertex, 5, gl::FLOAT, 0, pos.into());
    assert_eq!(c.get_error(), gl::INVALID_VALUE);
    c.array_pointer(Array::Vertex, 2, gl::UNSIGNED_BYTE, 0, pos.into());
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    c.array_pointer(Array::Normal, 3, gl::FLOAT, -4, pos.into());
    assert_eq!(c.get_error(), gl::INVALID_VALUE);
    c.enable_client_state(gl::LIGHTING);
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    c.interleaved_arrays(0x1234, 0, pos.into());
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    assert_eq!(c.get_pointer(gl::LIGHTING), None);
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    // Three vertices in a shared array: a draw of six reads nothing beyond it.
    c.array_pointer(Array::Vertex, 2, gl::FLOAT, 0, pos.into());
    c.enable_client_state(gl::VERTEX_ARRAY);
    assert!(c.is_enabled(gl::VERTEX_ARRAY));
    c.draw_arrays(gl::TRIANGLES, 0, 6);
    c.draw_elements(gl::TRIANGLES, &[0, 1, 2, 7, 8, u32::MAX]);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    assert!(c
        .get_pointer(gl::VERTEX_ARRAY_POINTER)
        .is_some_and(|p| !p.is_null()));
    // Unaligned data is read all the same: a stride of 9 bytes over floats.
    let mut bytes = [0u8; 27];
    for (k, v) in [1.0f32, 1.0, 15.0, 1.0, 8.0, 15.0].iter().enumerate() {
        let at = (k / 2) * 9 + (k % 2) * 4 + 1;
        bytes[at..at + 4].copy_from_slice(&v.to_ne_bytes());
    }
    let mut d = Context::new(16, 16).unwrap();
    setup(&mut d);
    d.array_pointer(
        Array::Vertex,
        2,
        gl::FLOAT,
        9,
        ArraySource::Shared(bytes[1..].into()),
    );
    d.enable_client_state(gl::VERTEX_ARRAY);
    d.draw_arrays(gl::TRIANGLES, 0, 3);
    let mut e = Context::new(16, 16).unwrap();
    setup(&mut e);
    e.array_pointer(Array::Vertex, 2, gl::FLOAT, 0, pos.into());
    e.enable_client_state(gl::VERTEX_ARRAY);
    e.draw_arrays(gl::TRIANGLES, 0, 3);
    assert!(d.framebuffer().color == e.framebuffer().color);
    assert!(d.framebuffer().color.get(8, 5).unwrap().r > 0);
}

#[test]
fn float_arrays_read_as_the_general_path_reads_them() {
    // Interleaved floats (stride 7: position 3, colour 4), normals packed, the colour array two
    // elements short: the float fast path against the same data as doubles (the general path).
    let n = 9;
    let mut inter = Vec::new();
    let mut normals = Vec::new();
    for k in 0..n {
        let a = k as f32 * 0.7;
        inter.extend_from_slice(&[a.cos() * 7.0 + 8.0, a.sin() * 7.0 + 8.0, 0.1 * k as f32]);
        inter.extend_from_slice(&[0.1 * k as f32, 1.0 - 0.1 * k as f32, 0.5, 1.0]);
        normals.extend_from_slice(&[a.cos() * 0.3, 0.2, 1.0]);
    }
    let short = &inter[..inter.len() - 14];
    let wide: Vec<f64> = short.iter().map(|&x| f64::from(x)).collect();
    let wide_normals: Vec<f64> = normals.iter().map(|&x| f64::from(x)).collect();
    let draw = |data: ArrayData, normals: ArrayData| {
        let mut c = Context::new(16, 16).unwrap();
        setup(&mut c);
        c.enable(gl::LIGHTING);
        c.enable(gl::LIGHT0);
        c.enable(gl::COLOR_MATERIAL);
        let arrays = ClientArrays {
            vertex: Some(ClientArray {
                size: 3,
                stride: 7,
                data,
            }),
            color: Some(ClientArray {
                size: 4,
                stride: 7,
                data: match data {
                    ArrayData::F32(d) => ArrayData::F32(&d[3..]),
                    ArrayData::F64(d) => ArrayData::F64(&d[3..]),
                    _ => unreachable!(),
                },
            }),
            normal: Some(ClientArray {
                size: 3,
                stride: 0,
                data: normals,
            }),
            edge_flag: None,
            tex_coords: [None; 4],
        };
        c.draw_arrays_from(gl::TRIANGLE_FAN, 0, n, &arrays);
        assert_eq!(c.get_error(), gl::NO_ERROR);
        (c.framebuffer().color.clone(), c.color, c.normal)
    };
    let fast = draw(ArrayData::F32(short), ArrayData::F32(&normals));
    let general = draw(ArrayData::F64(&wide), ArrayData::F64(&wide_normals));
    assert_eq!(fast, general);
    assert!(fast.0.get(8, 8).unwrap().g > 0, "the fan was drawn");
}

/// A draw compiled into a list is refused as a whole when the list is called inside
/// glBegin/glEnd (piglit's dlist-beginend and beginend-coverage): an error, and none of its
/// vertices join the primitive under way.
#[test]
fn a_listed_array_draw_inside_begin_is_refused_as_a_whole() {
    let pos: [f32; 8] = [1.0, 1.0, 15.0, 1.0, 15.0, 15.0, 1.0, 15.0];
    let arrays = ClientArrays {
        vertex: Some(ClientArray {
            size: 2,
            stride: 0,
            data: ArrayData::F32(&pos),
        }),
        ..Default::default()
    };
    let lit = |c: &mut Context| {
        let px = c
            .read_pixels(0, 0, 16, 16, gl::RED, gl::UNSIGNED_BYTE)
            .unwrap();
        px.iter().filter(|&&v| v > 0).count()
    };
    let mut c = Context::new(16, 16).unwrap();
    setup(&mut c);
    c.new_list(1, gl::COMPILE);
    c.draw_arrays_from(gl::QUADS, 0, 4, &arrays);
    c.end_list();
    assert_eq!(c.get_error(), gl::NO_ERROR);
    c.call_list(1);
    assert_eq!(lit(&mut c), 196, "called outside glBegin it draws");
    c.clear(gl::COLOR_BUFFER_BIT);
    c.begin(gl::QUADS);
    c.call_list(1);
    c.end();
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
    assert_eq!(lit(&mut c), 0);
    // Compiled and executed inside glBegin/glEnd: refused now and when called.
    c.new_list(2, gl::COMPILE_AND_EXECUTE);
    c.begin(gl::POINTS);
    c.draw_arrays_from(gl::QUADS, 0, 4, &arrays);
    c.end();
    c.end_list();
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
    c.call_list(2);
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
    assert_eq!(lit(&mut c), 0);
    // Under GL_COMPILE_AND_EXECUTE outside glBegin it draws at once.
    c.new_list(3, gl::COMPILE_AND_EXECUTE);
    c.draw_arrays_from(gl::QUADS, 0, 4, &arrays);
    c.end_list();
    assert_eq!(c.get_error(), gl::NO_ERROR);
    assert_eq!(lit(&mut c), 196);
}

/// glEnable and glDisable switch the client arrays too, as Mesa lets them (piglit's
/// color-material-array enables its arrays so).
#[test]
fn gl_enable_switches_a_client_array_as_mesa_does() {
    let mut c = Context::new(4, 4).unwrap();
    c.enable(gl::COLOR_ARRAY);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    assert!(c.is_enabled(gl::COLOR_ARRAY));
    c.disable(gl::COLOR_ARRAY);
    assert!(!c.is_enabled(gl::COLOR_ARRAY));
}

#[test]
fn a_large_float_draw_makes_the_vertices_its_elements_make() {
    // 6000 elements drawn straight from the arrays (processed on every thread there is):
    // glDrawArrays and glDrawElements against the same elements one by one with
    // glArrayElement, colours out of range and NaN among them, lit with glColorMaterial,
    // texture coordinates carried.
    let n = 6000;
    let mut lcg = crate::scene::random::Lcg(7);
    let mut next = || lcg.next() as f32;
    let (mut pos, mut col, mut nor, mut tex) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for k in 0..n {
        pos.extend([next() * 16.0, next() * 16.0, next() - 0.5]);
        let c = [next() * 1.4 - 0.2, next(), next(), 1.0];
        col.extend(if k % 97 == 0 {
            [f32::NAN, 0.5, 2.0, 1.0]
        } else {
            c
        });
        nor.extend([next() - 0.5, next() - 0.5, 1.0]);
        tex.extend([next(), next()]);
    }
    let float = |size, data| {
        Some(ClientArray {
            size,
            stride: 0,
            data: ArrayData::F32(data),
        })
    };
    let arrays = ClientArrays {
        vertex: float(3, &pos),
        color: float(4, &col),
        normal: float(3, &nor),
        edge_flag: None,
        tex_coords: [float(2, &tex), None, None, None],
    };
    // glDrawElements of every element backwards and some twice.
    let indices: Vec<u32> = (0..n as u32).rev().chain(0..300).collect();
    let draw = |by_elements: bool, indexed: bool| {
        let mut c = Context::new(16, 16).unwrap();
        setup(&mut c);
        c.enable(gl::LIGHTING);
        c.enable(gl::LIGHT0);
        c.enable(gl::COLOR_MATERIAL);
        c.enable(gl::DEPTH_TEST);
        let order: Vec<usize> = if indexed {
            indices.iter().map(|&i| i as usize).collect()
        } else {
            (0..n as usize).collect()
        };
        if by_elements {
            c.begin(gl::TRIANGLES);
            for &i in &order {
                c.array_element_from(i, &arrays);
            }
            c.end();
        } else if indexed {
            c.draw_elements_from(gl::TRIANGLES, &indices, &arrays);
        } else {
            c.draw_arrays_from(gl::TRIANGLES, 0, n, &arrays);
        }
        assert_eq!(c.get_error(), gl::NO_ERROR);
        let current = (c.color, c.normal, c.tex.units[0].current);
        (
            c.framebuffer().color.clone(),
            current,
            c.get_material(gl::FRONT, gl::DIFFUSE),
        )
    };
    for indexed in [false, true] {
        let (drawn, by_elements) = (draw(false, indexed), draw(true, indexed));
        assert_eq!(drawn, by_elements);
        assert!(
            drawn.0.get(8, 8).unwrap() != crate::Rgba8::BLACK,
            "the triangles were drawn"
        );
    }
}
