//! State that reads back and state that draws: queries, masks and logic ops, the attribute
//! stacks, display-list primitives.

use super::*;

#[test]
fn material_light_stipple_and_fragment_state_read_back() {
    let mut c = ctx();
    c.material(gl::FRONT, gl::SPECULAR, [0.1, 0.2, 0.3, 0.4]);
    c.material(gl::BACK, gl::SHININESS, [17.0; 4]);
    assert_eq!(
        c.get_material(gl::FRONT, gl::SPECULAR),
        Some(vec![0.1, 0.2, 0.3, 0.4])
    );
    assert_eq!(c.get_material(gl::BACK, gl::SHININESS), Some(vec![17.0]));
    assert_eq!(
        c.get_material(gl::FRONT, gl::DIFFUSE),
        Some(vec![0.8, 0.8, 0.8, 1.0])
    );
    assert_eq!(c.get_material(gl::FRONT_AND_BACK, gl::DIFFUSE), None);
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    // Light positions come back in eye coordinates.
    c.translate(1.0, 2.0, 3.0);
    c.light(gl::LIGHT1, gl::POSITION, [0.0, 0.0, 0.0, 1.0]);
    assert_eq!(
        c.get_light(gl::LIGHT1, gl::POSITION),
        Some(vec![1.0, 2.0, 3.0, 1.0])
    );
    assert_eq!(c.get_light(gl::LIGHT0, gl::SPOT_CUTOFF), Some(vec![180.0]));
    assert_eq!(c.get_light(gl::LIGHT0 + 8, gl::DIFFUSE), None);
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    // The stipple round-trips.
    let mask: [u8; 128] = std::array::from_fn(|i| (i * 37 % 256) as u8);
    c.polygon_stipple(mask);
    assert_eq!(c.get_polygon_stipple(), Some(mask));
    // Fragment state.
    c.color_mask(true, false, true, false);
    assert_eq!(c.get_integerv(gl::COLOR_WRITEMASK), vec![1, 0, 1, 0]);
    c.logic_op(gl::NAND);
    assert_eq!(c.get_integerv(gl::LOGIC_OP_MODE), vec![gl::NAND as i32]);
    c.logic_op(gl::LESS);
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    c.blend_equation(gl::FUNC_REVERSE_SUBTRACT);
    assert_eq!(
        c.get_integerv(gl::BLEND_EQUATION),
        vec![gl::FUNC_REVERSE_SUBTRACT as i32]
    );
    c.blend_func(gl::CONSTANT_ALPHA, gl::ONE_MINUS_CONSTANT_COLOR);
    assert_eq!(
        c.get_integerv(gl::BLEND_SRC),
        vec![gl::CONSTANT_ALPHA as i32]
    );
    assert_eq!(
        c.get_integerv(gl::BLEND_DST),
        vec![gl::ONE_MINUS_CONSTANT_COLOR as i32]
    );
    c.blend_color(2.0, f32::NAN, 0.5, -1.0);
    assert_eq!(c.get_floatv(gl::BLEND_COLOR), vec![1.0, 0.0, 0.5, 0.0]);
    c.enable(gl::COLOR_LOGIC_OP);
    assert!(c.is_enabled(gl::COLOR_LOGIC_OP));
    // Transposed matrices.
    let rows: [f64; 16] = std::array::from_fn(|i| i as f64);
    c.matrix_mode(gl::PROJECTION);
    c.load_transpose_matrix(rows);
    assert_eq!(
        c.get_doublev(gl::TRANSPOSE_PROJECTION_MATRIX),
        rows.to_vec()
    );
    assert_eq!(c.get_doublev(gl::PROJECTION_MATRIX)[1], 4.0);
    // The edge flag is allowed between glBegin and glEnd and reads back.
    c.begin(gl::TRIANGLES);
    c.edge_flag(false);
    c.end();
    assert_eq!(c.get_error(), gl::NO_ERROR);
    assert_eq!(c.get_booleanv(gl::EDGE_FLAG), vec![false]);
}

#[test]
fn color_mask_and_logic_op_write_what_they_say() {
    let mut c = ctx();
    c.clear_color(0.2, 0.4, 0.6, 1.0);
    c.clear(gl::COLOR_BUFFER_BIT);
    let before = c.framebuffer().color.get(5, 5).unwrap();
    c.color_mask(false, true, false, true);
    c.clear_color(1.0, 1.0, 1.0, 1.0);
    c.clear(gl::COLOR_BUFFER_BIT);
    let p = c.framebuffer().color.get(5, 5).unwrap();
    assert_eq!((p.r, p.g, p.b), (before.r, 255, before.b));
    c.color_mask(true, true, true, true);
    c.enable(gl::COLOR_LOGIC_OP);
    c.logic_op(gl::XOR);
    c.color3(1.0, 1.0, 1.0);
    c.rect(-1.0, -1.0, 1.0, 1.0);
    let q = c.framebuffer().color.get(5, 5).unwrap();
    assert_eq!((q.r, q.g, q.b), (!p.r, !p.g, !p.b));
}

#[test]
fn attribute_stacks_overflow_underflow_and_restore_only_their_groups() {
    let mut c = ctx();
    c.pop_attrib();
    assert_eq!(c.get_error(), gl::STACK_UNDERFLOW);
    c.pop_client_attrib();
    assert_eq!(c.get_error(), gl::STACK_UNDERFLOW);
    assert_eq!(c.get_integerv(gl::MAX_ATTRIB_STACK_DEPTH), [16]);
    for _ in 0..16 {
        c.push_attrib(gl::ALL_ATTRIB_BITS);
    }
    assert_eq!(c.get_error(), gl::NO_ERROR);
    c.push_attrib(gl::ALL_ATTRIB_BITS);
    assert_eq!(c.get_error(), gl::STACK_OVERFLOW);
    assert_eq!(c.get_integerv(gl::ATTRIB_STACK_DEPTH), [16]);
    for _ in 0..16 {
        c.pop_attrib();
    }
    // Only the groups pushed come back.
    c.push_attrib(gl::FOG_BIT | gl::SCISSOR_BIT);
    c.enable(gl::FOG);
    c.enable(gl::SCISSOR_TEST);
    c.scissor(1, 2, 3, 4);
    c.enable(gl::DEPTH_TEST);
    c.line_width(4.0);
    c.pop_attrib();
    assert!(!c.is_enabled(gl::FOG));
    assert!(!c.is_enabled(gl::SCISSOR_TEST));
    assert!(c.is_enabled(gl::DEPTH_TEST));
    assert_eq!(c.get_floatv(gl::LINE_WIDTH), [4.0]);
    // Matrices are no attribute; the matrix mode is.
    c.push_attrib(gl::TRANSFORM_BIT);
    c.matrix_mode(gl::PROJECTION);
    c.translate(1.0, 0.0, 0.0);
    c.pop_attrib();
    assert_eq!(c.get_integerv(gl::MATRIX_MODE), [gl::MODELVIEW as i32]);
    c.matrix_mode(gl::PROJECTION);
    assert_eq!(c.get_doublev(gl::PROJECTION_MATRIX)[12], 1.0);
    // Client state: the pixel-store alignments.
    c.push_client_attrib(gl::CLIENT_PIXEL_STORE_BIT);
    c.pixel_store(gl::UNPACK_ALIGNMENT, 1);
    assert_eq!(c.get_integerv(gl::CLIENT_ATTRIB_STACK_DEPTH), [1]);
    c.pop_client_attrib();
    assert_eq!(c.get_integerv(gl::UNPACK_ALIGNMENT), [4]);
    // Not between glBegin and glEnd.
    c.begin(gl::POINTS);
    c.push_attrib(gl::ALL_ATTRIB_BITS);
    c.end();
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
    assert_eq!(c.get_integerv(gl::ATTRIB_STACK_DEPTH), [0]);
}

/// A list's primitives draw as the same calls made directly would: with the colour, normal
/// and edge flag current at glCallList where the list had not set them yet, leaving the
/// attributes the list set current, and inside another glBegin as the calls would there.
#[test]
fn compiled_primitives_draw_as_their_calls() {
    // Each body: (set colour first?, set normal?, edge flags?) over a lit fan and a line loop.
    type Body = fn(&mut Context);
    let bodies: [Body; 4] = [
        |c| {
            c.begin(gl::TRIANGLE_FAN);
            for k in 0..6 {
                let a = f64::from(k) * 1.1;
                c.vertex2(0.2 + 0.7 * a.cos(), 0.1 + 0.7 * a.sin());
            }
            c.end();
        },
        |c| {
            c.begin(gl::TRIANGLES);
            c.vertex2(-0.9, -0.9);
            c.color3(0.2, 0.9, 0.4);
            c.vertex2(0.9, -0.8);
            c.normal3(0.0, 0.6, 0.8);
            c.vertex2(0.0, 0.9);
            c.end();
        },
        |c| {
            c.begin(gl::POLYGON);
            c.edge_flag(true);
            c.vertex2(-0.8, -0.8);
            c.edge_flag(false);
            c.vertex2(0.8, -0.7);
            c.vertex2(0.7, 0.8);
            c.edge_flag(true);
            c.vertex2(-0.7, 0.6);
            c.end();
        },
        |c| {
            c.begin(gl::LINE_LOOP);
            c.color4(f32::NAN, 2.0, 0.5, 1.0);
            c.vertex2(-0.5, -0.5);
            c.vertex2(0.5, -0.5);
            c.vertex2(0.0, 0.5);
            c.end();
        },
    ];
    let setup = |c: &mut Context, lit: bool| {
        c.color3(0.9, 0.3, 0.1);
        c.normal3(0.6, 0.0, 0.8);
        c.edge_flag(true);
        c.polygon_mode(gl::FRONT_AND_BACK, gl::LINE);
        if lit {
            c.enable(gl::LIGHTING);
            c.enable(gl::LIGHT0);
            c.enable(gl::COLOR_MATERIAL);
            c.polygon_mode(gl::FRONT_AND_BACK, gl::FILL);
        }
    };
    for (k, body) in bodies.iter().enumerate() {
        for lit in [false, true] {
            let mut direct = ctx();
            setup(&mut direct, lit);
            body(&mut direct);
            body(&mut direct);
            let mut listed = ctx();
            setup(&mut listed, lit);
            listed.new_list(1, gl::COMPILE);
            body(&mut listed);
            listed.end_list();
            listed.call_list(1);
            listed.call_list(1);
            assert_eq!(
                direct.framebuffer().color,
                listed.framebuffer().color,
                "body {k}, lit {lit}"
            );
            for q in [gl::CURRENT_COLOR, gl::CURRENT_NORMAL, gl::EDGE_FLAG] {
                assert_eq!(direct.get_doublev(q), listed.get_doublev(q), "body {k}");
            }
            assert_eq!(
                direct.get_material(gl::FRONT, gl::DIFFUSE),
                listed.get_material(gl::FRONT, gl::DIFFUSE)
            );
        }
    }
    // Called inside glBegin/glEnd: glBegin is an error, the vertices join the open primitive.
    let mut c = ctx();
    c.new_list(1, gl::COMPILE);
    bodies[1](&mut c);
    c.end_list();
    c.begin(gl::POINTS);
    c.call_list(1);
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
    c.end();
    assert_eq!(c.get_error(), gl::INVALID_OPERATION); // the list's glEnd closed it
}

#[test]
fn the_accumulation_buffer_loads_adds_multiplies_and_returns() {
    let mut c = ctx();
    c.clear_color(0.5, 0.25, 1.0, 1.0);
    c.clear(gl::COLOR_BUFFER_BIT);
    c.accum(gl::LOAD, 0.5);
    c.accum(gl::ACCUM, 0.5);
    c.accum(gl::MULT, 0.5);
    c.accum(gl::ADD, 0.125);
    c.accum(gl::RETURN, 2.0);
    // ((½ + ½)·v·½ + ⅛)·2 = v + ¼, clamped, with v the stored byte (128/255 for ½).
    let p = c.framebuffer().color.pixels()[0];
    assert_eq!((p.r, p.g, p.b, p.a), (192, 128, 255, 255));
    assert_eq!(c.get_error(), gl::NO_ERROR);
    // The clear value is clamped to [−1, 1], read back, and pushed with ACCUM_BUFFER_BIT.
    c.clear_accum(2.0, -3.0, 0.5, f32::NAN);
    assert_eq!(
        c.get_floatv(gl::ACCUM_CLEAR_VALUE),
        vec![1.0, -1.0, 0.5, 0.0]
    );
    assert_eq!(c.get_integerv(gl::ACCUM_RED_BITS), vec![16]);
    c.push_attrib(gl::ACCUM_BUFFER_BIT);
    c.clear_accum(0.0, 0.0, 0.0, 0.0);
    c.pop_attrib();
    assert_eq!(
        c.get_floatv(gl::ACCUM_CLEAR_VALUE),
        vec![1.0, -1.0, 0.5, 0.0]
    );
    c.clear(gl::ACCUM_BUFFER_BIT);
    c.accum(gl::RETURN, 1.0);
    let p = c.framebuffer().color.pixels()[0];
    assert_eq!((p.r, p.g, p.b, p.a), (255, 0, 128, 0));
    // A bad operation, and glAccum between glBegin and glEnd.
    c.accum(0x1234, 1.0);
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    c.begin(gl::POINTS);
    c.accum(gl::ACCUM, 1.0);
    c.end();
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
    // A NaN value counts as 0.
    c.accum(gl::MULT, f32::NAN);
    c.accum(gl::RETURN, 1.0);
    let p = c.framebuffer().color.pixels()[0];
    assert_eq!((p.r, p.g, p.b, p.a), (0, 0, 0, 0));
}

#[test]
fn every_pixel_store_parameter_reads_back_and_bad_ones_are_refused() {
    let mut c = ctx();
    for (pname, value) in [
        (gl::UNPACK_ROW_LENGTH, 20),
        (gl::UNPACK_SKIP_ROWS, 3),
        (gl::UNPACK_SKIP_PIXELS, 2),
        (gl::UNPACK_SKIP_IMAGES, 1),
        (gl::UNPACK_IMAGE_HEIGHT, 7),
        (gl::UNPACK_SWAP_BYTES, 1),
        (gl::UNPACK_LSB_FIRST, 1),
        (gl::UNPACK_ALIGNMENT, 8),
        (gl::PACK_ROW_LENGTH, 5),
        (gl::PACK_SKIP_ROWS, 4),
        (gl::PACK_SKIP_PIXELS, 6),
        (gl::PACK_SKIP_IMAGES, 2),
        (gl::PACK_IMAGE_HEIGHT, 9),
        (gl::PACK_SWAP_BYTES, 1),
        (gl::PACK_LSB_FIRST, 1),
        (gl::PACK_ALIGNMENT, 2),
    ] {
        c.pixel_store(pname, value);
        assert_eq!(c.get_error(), gl::NO_ERROR, "{pname:#x}");
        assert_eq!(c.get_integerv(pname), vec![value], "{pname:#x}");
    }
    c.pixel_store(gl::UNPACK_ROW_LENGTH, -1);
    assert_eq!(c.get_error(), gl::INVALID_VALUE);
    c.pixel_store(gl::PACK_ALIGNMENT, 3);
    assert_eq!(c.get_error(), gl::INVALID_VALUE);
    c.pixel_store(gl::FOG, 1);
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    // glPushClientAttrib keeps them all.
    c.push_client_attrib(gl::CLIENT_PIXEL_STORE_BIT);
    c.pixel_store(gl::UNPACK_ROW_LENGTH, 0);
    c.pixel_store(gl::PACK_SKIP_ROWS, 0);
    c.pop_client_attrib();
    assert_eq!(c.get_integerv(gl::UNPACK_ROW_LENGTH), vec![20]);
    assert_eq!(c.get_integerv(gl::PACK_SKIP_ROWS), vec![4]);
    // What glDrawPixels reads follows them: 20-pixel rows, 3 rows and 2 pixels in, 8-aligned,
    // one image.
    // Rows of 60 bytes padded to 64, images of 7 rows: the last pixel's last byte is at
    // 1 image + 4 rows + 3 pixels in: 448 + 256 + 9 + 3.
    assert_eq!(
        c.image_bytes(2, 2, gl::RGB, gl::UNSIGNED_BYTE, false),
        Some(716)
    );
}

#[test]
fn colour_index_and_multisample_state_is_kept_and_reads_back() {
    let mut c = ctx();
    assert!(c.is_enabled(gl::MULTISAMPLE), "on initially");
    assert_eq!(c.get_integerv(gl::SAMPLE_BUFFERS), [0]);
    c.sample_coverage(1.5, true);
    assert_eq!(c.get_floatv(gl::SAMPLE_COVERAGE_VALUE), [1.0], "clamped");
    assert_eq!(c.get_booleanv(gl::SAMPLE_COVERAGE_INVERT), [true]);
    c.push_attrib(gl::MULTISAMPLE_BIT | gl::CURRENT_BIT);
    c.disable(gl::MULTISAMPLE);
    c.sample_coverage(0.25, false);
    c.index(7.0);
    c.pop_attrib();
    assert!(c.is_enabled(gl::MULTISAMPLE));
    assert_eq!(c.get_floatv(gl::SAMPLE_COVERAGE_VALUE), [1.0]);
    assert_eq!(c.get_floatv(gl::CURRENT_INDEX), [1.0]);
    c.index(3.0);
    c.clear_index(2.0);
    assert_eq!(c.get_floatv(gl::CURRENT_INDEX), [3.0]);
    assert_eq!(c.get_floatv(gl::INDEX_CLEAR_VALUE), [2.0]);
    assert_eq!(c.get_integerv(gl::NUM_COMPRESSED_TEXTURE_FORMATS), [0]);
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

/// piglit's dlist-materials: glMaterial between glBegin and glEnd lights the vertices from the
/// next one on — a flat-shaded strip of two quads, red then green, each triangle taking its
/// provoking (last) vertex's material; immediate and compiled alike.
#[test]
fn a_material_set_between_begin_and_end_lights_the_vertices_after_it() {
    const RED: [f32; 4] = [1.0, 0.0, 0.0, 1.0];
    const GREEN: [f32; 4] = [0.0, 1.0, 0.0, 1.0];
    const BLACK: [f32; 4] = [0.0, 0.0, 0.0, 1.0];
    for pname in [gl::AMBIENT, gl::DIFFUSE, gl::SPECULAR, gl::EMISSION] {
        for compiled in [false, true] {
            let mut c = ctx();
            c.enable(gl::LIGHTING);
            c.enable(gl::LIGHT0);
            for p in [gl::AMBIENT, gl::DIFFUSE, gl::SPECULAR] {
                c.light(gl::LIGHT0, p, [1.0; 4]);
            }
            for p in [gl::AMBIENT, gl::DIFFUSE, gl::SPECULAR, gl::EMISSION] {
                c.material(gl::FRONT_AND_BACK, p, BLACK);
            }
            if compiled {
                c.new_list(1, gl::COMPILE);
            }
            c.shade_model(gl::FLAT);
            c.begin(gl::TRIANGLE_STRIP);
            c.normal3(0.0, 0.0, 1.0);
            c.vertex2(-1.0, -1.0);
            c.vertex2(-1.0, 1.0);
            c.material(gl::FRONT_AND_BACK, pname, RED);
            c.vertex2(0.0, -1.0);
            c.vertex2(0.0, 1.0);
            c.material(gl::FRONT_AND_BACK, pname, GREEN);
            c.vertex2(1.0, -1.0);
            c.vertex2(1.0, 1.0);
            c.end();
            if compiled {
                c.end_list();
                c.call_list(1);
            }
            let px = |c: &mut Context, x| {
                c.read_pixels(x, 16, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE)
                    .unwrap()
            };
            assert_eq!(px(&mut c, 13)[..3], [255, 0, 0], "{pname:#x} {compiled}");
            assert_eq!(px(&mut c, 18)[..3], [0, 255, 0], "{pname:#x} {compiled}");
            // The current material is the last one set.
            assert_eq!(c.get_material(gl::FRONT, pname), Some(GREEN.to_vec()));
        }
    }
}
