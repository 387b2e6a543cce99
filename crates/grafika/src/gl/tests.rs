use super::consts as gl;
use super::*;

fn ctx() -> Context {
    Context::new(32, 32).unwrap()
}

/// Level `level` of the bound 2D texture as glGetTexImage(GL_RGBA, `kind`) packs it.
fn tex_level(c: &mut Context, level: i32, kind: u32) -> Vec<u8> {
    let n = c
        .tex_image_bytes(gl::TEXTURE_2D, level, gl::RGBA, kind)
        .unwrap();
    let mut out = vec![0u8; n];
    assert!(c.get_tex_image_into(gl::TEXTURE_2D, level, gl::RGBA, kind, &mut out));
    out
}

#[test]
fn a_triangle_in_immediate_mode() {
    let mut c = ctx();
    c.clear_color(0.0, 0.0, 1.0, 1.0);
    c.clear(gl::COLOR_BUFFER_BIT);
    c.matrix_mode(gl::PROJECTION);
    c.load_identity();
    c.ortho(0.0, 32.0, 0.0, 32.0, -1.0, 1.0);
    c.matrix_mode(gl::MODELVIEW);
    c.color3(1.0, 0.0, 0.0);
    c.begin(gl::TRIANGLES);
    c.vertex2(2.0, 2.0);
    c.vertex2(30.0, 2.0);
    c.vertex2(2.0, 30.0);
    c.end();
    c.flush();
    assert_eq!(c.get_error(), gl::NO_ERROR);
    let px = c.framebuffer().color.get(5, 5).unwrap();
    assert_eq!(px, crate::Rgba8::rgb(255, 0, 0));
    assert_eq!(
        c.framebuffer().color.get(28, 28).unwrap(),
        crate::Rgba8::rgb(0, 0, 255)
    );
    assert_eq!(c.presented(), 1);
}

/// Each invalid call sets its error, changes nothing, and glGetError clears it.
#[test]
fn errors_follow_the_specification() {
    type Case = (&'static str, fn(&mut Context), u32);
    let cases: &[Case] = &[
        ("bad begin mode", |c| c.begin(42), gl::INVALID_ENUM),
        (
            "begin in begin",
            |c| {
                c.begin(gl::POINTS);
                c.begin(gl::LINES);
            },
            gl::INVALID_OPERATION,
        ),
        ("end without begin", |c| c.end(), gl::INVALID_OPERATION),
        (
            "matrix call in begin",
            |c| {
                c.begin(gl::TRIANGLES);
                c.load_identity();
            },
            gl::INVALID_OPERATION,
        ),
        (
            "get in begin",
            |c| {
                c.begin(gl::TRIANGLES);
                c.get_doublev(gl::MODELVIEW_MATRIX);
            },
            gl::INVALID_OPERATION,
        ),
        (
            "bad matrix mode",
            |c| c.matrix_mode(0x1234),
            gl::INVALID_ENUM,
        ),
        (
            "negative viewport",
            |c| c.viewport(0, 0, -1, 5),
            gl::INVALID_VALUE,
        ),
        (
            "bad depth func",
            |c| c.depth_func(gl::FRONT),
            gl::INVALID_ENUM,
        ),
        ("bad enable", |c| c.enable(0x9999), gl::INVALID_ENUM),
        (
            "bad light",
            |c| c.light(gl::LIGHT0 + 8, gl::DIFFUSE, [1.0; 4]),
            gl::INVALID_ENUM,
        ),
        (
            "spot cutoff 100",
            |c| c.light(gl::LIGHT0, gl::SPOT_CUTOFF, [100.0, 0.0, 0.0, 0.0]),
            gl::INVALID_VALUE,
        ),
        (
            "shininess 200",
            |c| c.material(gl::FRONT, gl::SHININESS, [200.0, 0.0, 0.0, 0.0]),
            gl::INVALID_VALUE,
        ),
        ("zero line width", |c| c.line_width(0.0), gl::INVALID_VALUE),
        (
            "NaN point size",
            |c| c.point_size(f32::NAN),
            gl::INVALID_VALUE,
        ),
        (
            "frustum near 0",
            |c| c.frustum(-1.0, 1.0, -1.0, 1.0, 0.0, 1.0),
            gl::INVALID_VALUE,
        ),
        (
            "ortho l = r",
            |c| c.ortho(1.0, 1.0, -1.0, 1.0, -1.0, 1.0),
            gl::INVALID_VALUE,
        ),
        ("bad clear bit", |c| c.clear(0x8000_0000), gl::INVALID_VALUE),
        (
            "bad blend",
            |c| c.blend_func(gl::SRC_COLOR, gl::ZERO),
            gl::INVALID_ENUM,
        ),
        (
            "bad string",
            |c| {
                c.get_string(7);
            },
            gl::INVALID_ENUM,
        ),
        (
            "new list 0",
            |c| c.new_list(0, gl::COMPILE),
            gl::INVALID_VALUE,
        ),
        (
            "negative bitmap width",
            |c| c.bitmap(-1, 1, 0.0, 0.0, 0.0, 0.0, vec![0; 4]),
            gl::INVALID_VALUE,
        ),
        (
            "bitmap data too short",
            |c| c.bitmap(8, 8, 0.0, 0.0, 0.0, 0.0, vec![0; 4]),
            gl::INVALID_VALUE,
        ),
        (
            "draw pixels bad format",
            |c| c.draw_pixels(1, 1, gl::DEPTH_TEST, gl::UNSIGNED_BYTE, vec![0; 4]),
            gl::INVALID_ENUM,
        ),
        (
            "draw pixels bad type",
            |c| c.draw_pixels(1, 1, gl::RGB, gl::DEPTH_TEST, vec![0; 4]),
            gl::INVALID_ENUM,
        ),
        (
            "copy pixels of depth (not implemented)",
            |c| c.copy_pixels(0, 0, 1, 1, gl::DEPTH_TEST),
            gl::INVALID_ENUM,
        ),
        (
            "copy pixels negative width",
            |c| c.copy_pixels(0, 0, -1, 1, gl::COLOR),
            gl::INVALID_VALUE,
        ),
        (
            // (the source outside the window is undefined: only the window's part is copied)
            "copy pixels of a huge rectangle",
            |c| c.copy_pixels(0, 0, 1 << 20, 1 << 20, gl::COLOR),
            gl::NO_ERROR,
        ),
        (
            "read pixels of a huge rectangle",
            |c| {
                c.read_pixels(0, 0, i32::MAX, i32::MAX, gl::RGBA, gl::UNSIGNED_BYTE);
            },
            gl::OUT_OF_MEMORY,
        ),
        (
            "pixel store alignment 3",
            |c| c.pixel_store(gl::UNPACK_ALIGNMENT, 3),
            gl::INVALID_VALUE,
        ),
        (
            "pixel store bad name",
            |c| c.pixel_store(gl::DEPTH_TEST, 1),
            gl::INVALID_ENUM,
        ),
        (
            "read pixels negative height",
            |c| {
                c.read_pixels(0, 0, 1, -1, gl::RGB, gl::UNSIGNED_BYTE);
            },
            gl::INVALID_VALUE,
        ),
        (
            "end list without new",
            |c| c.end_list(),
            gl::INVALID_OPERATION,
        ),
        (
            "bad fog name",
            |c| c.fog(gl::FOG, [1.0; 4]),
            gl::INVALID_ENUM,
        ),
        (
            "bad fog mode",
            |c| c.fog(gl::FOG_MODE, [gl::LESS as f32; 4]),
            gl::INVALID_ENUM,
        ),
        (
            "negative fog density",
            |c| c.fog(gl::FOG_DENSITY, [-1.0; 4]),
            gl::INVALID_VALUE,
        ),
        (
            "NaN fog start",
            |c| c.fog(gl::FOG_START, [f32::NAN; 4]),
            gl::INVALID_VALUE,
        ),
        (
            "clip plane 6",
            |c| c.clip_plane(gl::CLIP_PLANE0 + 6, [1.0; 4]),
            gl::INVALID_ENUM,
        ),
        (
            "get clip plane 6",
            |c| {
                c.get_clip_plane(gl::CLIP_PLANE0 + 6);
            },
            gl::INVALID_ENUM,
        ),
        (
            "bad stencil func",
            |c| c.stencil_func(gl::DEPTH_TEST, 0, 0xFF),
            gl::INVALID_ENUM,
        ),
        (
            "bad stencil op",
            |c| c.stencil_op(gl::KEEP, gl::LESS, gl::KEEP),
            gl::INVALID_ENUM,
        ),
        (
            "polygon offset in begin",
            |c| {
                c.begin(gl::TRIANGLES);
                c.polygon_offset(1.0, 1.0);
            },
            gl::INVALID_OPERATION,
        ),
        (
            "stencil mask in begin",
            |c| {
                c.begin(gl::TRIANGLES);
                c.stencil_mask(1);
            },
            gl::INVALID_OPERATION,
        ),
    ];
    for (name, call, want) in cases {
        let mut c = ctx();
        let before_mv = c.get_doublev(gl::MODELVIEW_MATRIX);
        call(&mut c);
        // glGetError itself is refused inside glBegin/glEnd: read after glEnd.
        let began = c.begin.is_some();
        if began {
            c.end();
        }
        assert_eq!(c.get_error(), *want, "{name}");
        assert_eq!(c.get_error(), gl::NO_ERROR, "{name}: the error is cleared");
        if !began {
            assert_eq!(
                c.get_doublev(gl::MODELVIEW_MATRIX),
                before_mv,
                "{name}: the matrix changed"
            );
        }
    }
}

#[test]
fn stacks_overflow_and_underflow_without_changing() {
    let mut c = ctx();
    c.pop_matrix();
    assert_eq!(c.get_error(), gl::STACK_UNDERFLOW);
    for _ in 0..31 {
        c.push_matrix();
    }
    assert_eq!(c.get_error(), gl::NO_ERROR);
    assert_eq!(c.get_integerv(gl::MODELVIEW_STACK_DEPTH), [32]);
    c.push_matrix();
    assert_eq!(c.get_error(), gl::STACK_OVERFLOW);
    assert_eq!(c.get_integerv(gl::MODELVIEW_STACK_DEPTH), [32]);
    c.matrix_mode(gl::PROJECTION);
    c.push_matrix();
    c.push_matrix();
    assert_eq!(c.get_error(), gl::STACK_OVERFLOW);
    assert_eq!(c.get_integerv(gl::MAX_PROJECTION_STACK_DEPTH), [2]);
    assert_eq!(c.get_integerv(gl::MAX_MODELVIEW_STACK_DEPTH), [32]);
    assert_eq!(c.get_integerv(gl::MAX_LIGHTS), [8]);
    assert_eq!(c.get_string(gl::VENDOR), Some("grafika"));
}

#[test]
fn matrices_are_gl_s() {
    let mut c = ctx();
    c.matrix_mode(gl::PROJECTION);
    c.frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0);
    c.matrix_mode(gl::MODELVIEW);
    c.translate(1.0, 2.0, 3.0);
    c.rotate(90.0, 0.0, 0.0, 1.0);
    let want = crate::transform::d3::translate(vec3(1.0, 2.0, 3.0))
        * crate::transform::d3::rotate_gl(90.0, 0.0, 0.0, 1.0).unwrap();
    assert!(
        Mat4::from_gl(c.get_doublev(gl::MODELVIEW_MATRIX).try_into().unwrap())
            .approx_eq(&want, 1e-12)
    );
    let p = crate::view::gl::frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0).unwrap();
    assert_eq!(c.get_doublev(gl::PROJECTION_MATRIX), p.m.to_vec());
}

#[test]
fn display_lists_replay() {
    let mut c = ctx();
    let list = c.gen_lists(1);
    assert_eq!(list, 1);
    c.new_list(list, gl::COMPILE);
    c.translate(5.0, 0.0, 0.0);
    c.end_list();
    // Compiled, not executed.
    assert_eq!(c.get_doublev(gl::MODELVIEW_MATRIX)[12], 0.0);
    c.call_list(list);
    c.call_list(list);
    assert_eq!(c.get_doublev(gl::MODELVIEW_MATRIX)[12], 10.0);
    // A list that calls itself stops at the nesting limit.
    c.new_list(2, gl::COMPILE_AND_EXECUTE);
    c.call_list(2);
    c.end_list();
    c.call_list(2);
    assert!(c.is_list(2));
    c.delete_lists(1, 2);
    assert!(!c.is_list(1));
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

#[test]
fn call_lists_add_the_list_base() {
    let mut c = ctx();
    let base = c.gen_lists(3);
    for (k, dx) in [1.0, 10.0, 100.0].into_iter().enumerate() {
        c.new_list(base + k as u32, gl::COMPILE);
        c.translate(dx, 0.0, 0.0);
        c.end_list();
    }
    c.list_base(base);
    assert_eq!(c.get_integerv(gl::LIST_BASE), [base as i32]);
    // Names 2, 0, 0 and 7 (no such list: ignored) relative to the base.
    c.call_lists(vec![2, 0, 0, 7]);
    assert_eq!(c.get_doublev(gl::MODELVIEW_MATRIX)[12], 102.0);
    // glCallLists is itself compiled into a list, with the base applied when it runs.
    c.new_list(base + 10, gl::COMPILE);
    c.call_lists(vec![1]);
    c.end_list();
    c.list_base(base + 1);
    c.call_list(base + 10); // runs list base + 2
    assert_eq!(c.get_doublev(gl::MODELVIEW_MATRIX)[12], 202.0);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    // A compiled glBitmap keeps its image as unpacked at compile time (alignment 4: one row
    // of 4 bytes), whatever the alignment when the list runs.
    c.load_identity();
    c.matrix_mode(gl::PROJECTION);
    c.load_identity();
    c.glu_ortho_2d(0.0, 32.0, 0.0, 32.0); // the 32 × 32 window's pixels
    c.new_list(base + 12, gl::COMPILE);
    c.raster_pos4(1.0, 1.0, 0.0, 1.0);
    c.bitmap(8, 2, 0.0, 0.0, 0.0, 0.0, vec![0xFF, 0, 0, 0, 0x81, 0, 0, 0]);
    c.end_list();
    c.pixel_store(gl::UNPACK_ALIGNMENT, 1);
    c.call_list(base + 12);
    let rgb = c
        .read_pixels(1, 2, 8, 1, gl::RGB, gl::UNSIGNED_BYTE)
        .unwrap();
    let lit: Vec<bool> = rgb.chunks(3).map(|p| p[0] > 0).collect();
    assert_eq!(lit, [true, false, false, false, false, false, false, true]);
    c.pixel_store(gl::UNPACK_ALIGNMENT, 4);
    // glPixelStore is client state: executed at once even under GL_COMPILE, never recorded.
    c.new_list(base + 11, gl::COMPILE);
    c.pixel_store(gl::UNPACK_ALIGNMENT, 1);
    c.end_list();
    assert_eq!(c.get_integerv(gl::UNPACK_ALIGNMENT), [1]);
    c.pixel_store(gl::UNPACK_ALIGNMENT, 8);
    c.call_list(base + 11);
    assert_eq!(c.get_integerv(gl::UNPACK_ALIGNMENT), [8]);
}

#[test]
fn stencil_fog_clip_planes_and_offset_state() {
    let mut c = Context::new(8, 8).unwrap();
    // Stencil: ref is clamped, masks kept to 8 bits, ops and values queried back.
    c.stencil_func(gl::GEQUAL, 300, 0x1F0F);
    c.stencil_op(gl::INCR_WRAP, gl::DECR, gl::INVERT);
    c.stencil_mask(0x3C);
    assert_eq!(c.get_integerv(gl::STENCIL_REF), [255]);
    assert_eq!(c.get_integerv(gl::STENCIL_VALUE_MASK), [0x0F]);
    assert_eq!(c.get_integerv(gl::STENCIL_WRITEMASK), [0x3C]);
    assert_eq!(c.get_integerv(gl::STENCIL_FUNC), [gl::GEQUAL as i32]);
    assert_eq!(
        c.get_integerv(gl::STENCIL_PASS_DEPTH_PASS),
        [gl::INVERT as i32]
    );
    assert_eq!(c.get_integerv(gl::STENCIL_BITS), [8]);
    // glClear(GL_STENCIL_BUFFER_BIT) writes through the write mask.
    c.clear_stencil(0xFF);
    c.clear(gl::STENCIL_BUFFER_BIT);
    assert!(c.framebuffer().stencil.iter().all(|&s| s == 0x3C));
    // A triangle with INVERT on pass flips the masked bits under it, nowhere else.
    c.stencil_mask(0xFF);
    c.stencil_func(gl::ALWAYS, 0, 0xFF);
    c.stencil_op(gl::KEEP, gl::KEEP, gl::INVERT);
    c.enable(gl::STENCIL_TEST);
    c.rect(-1.0, -1.0, 0.0, 0.0); // the lower left 4 × 4
    let st = &c.framebuffer().stencil;
    assert_eq!(st.iter().filter(|&&s| s == !0x3C).count(), 16);
    assert_eq!(st[0], !0x3C);
    assert_eq!(st[63], 0x3C);
    // Fog state.
    c.fog(gl::FOG_MODE, [gl::EXP2 as f32, 0.0, 0.0, 0.0]);
    c.fog(gl::FOG_COLOR, [2.0, 0.5, -1.0, 1.0]);
    assert_eq!(c.get_integerv(gl::FOG_MODE), [gl::EXP2 as i32]);
    assert_eq!(c.get_floatv(gl::FOG_COLOR), [1.0, 0.5, 0.0, 1.0]);
    // A clip plane is stored in eye coordinates: under a translation by (2, 0, 0), x ≥ 0 in
    // object coordinates is x − 2 ≥ 0 in eye coordinates.
    c.translate(2.0, 0.0, 0.0);
    c.clip_plane(gl::CLIP_PLANE0, [1.0, 0.0, 0.0, 0.0]);
    assert_eq!(
        c.get_clip_plane(gl::CLIP_PLANE0),
        Some([1.0, 0.0, 0.0, -2.0])
    );
    c.enable(gl::CLIP_PLANE0 + 5);
    assert!(c.is_enabled(gl::CLIP_PLANE0 + 5));
    assert_eq!(c.get_integerv(gl::MAX_CLIP_PLANES), [6]);
    c.polygon_offset(1.5, f32::NAN);
    assert_eq!(c.get_floatv(gl::POLYGON_OFFSET_FACTOR), [1.5]);
    assert_eq!(c.get_floatv(gl::POLYGON_OFFSET_UNITS), [0.0]);
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

#[test]
fn get_error_inside_begin_answers_no_error_and_is_itself_an_error() {
    let mut c = ctx();
    c.begin(gl::POINTS);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    c.end();
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

#[test]
fn raster_position_bitmap_draw_and_read_pixels() {
    let mut c = Context::new(16, 8).unwrap();
    c.matrix_mode(gl::PROJECTION);
    c.glu_ortho_2d(0.0, 16.0, 0.0, 8.0);
    assert_eq!(c.get_booleanv(gl::CURRENT_RASTER_POSITION_VALID), [true]);
    c.color3(1.0, 0.0, 0.0);
    c.raster_pos4(2.0, 1.0, 0.0, 1.0);
    assert_eq!(c.get_doublev(gl::CURRENT_RASTER_POSITION)[..2], [2.0, 1.0]);
    c.color3(0.0, 1.0, 0.0); // the raster colour was taken at glRasterPos
                             // A 3 × 2 bitmap, rows bottom first: 101 / 010; then move 4 right.
    c.bitmap(
        3,
        2,
        0.0,
        0.0,
        4.0,
        0.0,
        vec![0b1010_0000, 0, 0, 0, 0b0100_0000],
    );
    assert_eq!(c.get_doublev(gl::CURRENT_RASTER_POSITION)[..2], [6.0, 1.0]);
    // A 2 × 1 RGB image zoomed 2 × 3 at the moved position, rows packed (alignment 1).
    c.pixel_store(gl::UNPACK_ALIGNMENT, 1);
    c.pixel_zoom(2.0, 3.0);
    c.draw_pixels(
        2,
        1,
        gl::RGB,
        gl::UNSIGNED_BYTE,
        vec![0, 0, 255, 255, 255, 0],
    );
    assert_eq!(c.get_error(), gl::NO_ERROR);
    c.pixel_store(gl::PACK_ALIGNMENT, 1);
    let rgb = c
        .read_pixels(0, 0, 16, 8, gl::RGB, gl::UNSIGNED_BYTE)
        .unwrap();
    let at = |x: usize, y: usize| &rgb[(y * 16 + x) * 3..][..3];
    let red: &[u8] = &[255, 0, 0];
    let black: &[u8] = &[0, 0, 0];
    assert_eq!((at(2, 1), at(3, 1), at(4, 1)), (red, black, red));
    assert_eq!((at(2, 2), at(3, 2), at(4, 2)), (black, red, black));
    for y in 1..4 {
        assert_eq!(
            (at(6, y), at(7, y)),
            (&[0u8, 0, 255][..], &[0u8, 0, 255][..])
        );
        assert_eq!(
            (at(8, y), at(9, y)),
            (&[255u8, 255, 0][..], &[255u8, 255, 0][..])
        );
    }
    assert_eq!((at(10, 1), at(6, 4), at(6, 0)), (black, black, black));
    // Outside the clip volume the raster position is invalid and glBitmap draws nothing.
    c.raster_pos4(-5.0, 1.0, 0.0, 1.0);
    assert_eq!(c.get_booleanv(gl::CURRENT_RASTER_POSITION_VALID), [false]);
    c.bitmap(1, 1, 0.0, 0.0, 1.0, 0.0, vec![0x80]);
    let again = c
        .read_pixels(0, 0, 16, 8, gl::RGB, gl::UNSIGNED_BYTE)
        .unwrap();
    assert_eq!(again, rgb);
    // glReadPixels pads rows to GL_PACK_ALIGNMENT (but not after the last row: a buffer just
    // long enough for the pixels is never written past) and reads zero outside the window.
    c.pixel_store(gl::PACK_ALIGNMENT, 4);
    let padded = c
        .read_pixels(15, 0, 2, 1, gl::RGB, gl::UNSIGNED_BYTE)
        .unwrap();
    assert_eq!(padded.len(), 6);
    assert_eq!(&padded[3..6], black);
    let two_rows = c
        .read_pixels(15, 0, 2, 2, gl::RGB, gl::UNSIGNED_BYTE)
        .unwrap();
    assert_eq!(two_rows.len(), 8 + 6);
}

#[test]
fn the_raster_position_is_lit_when_lighting_is_on() {
    let mut c = Context::new(8, 8).unwrap();
    c.color3(0.1, 0.2, 0.3);
    c.raster_pos4(0.0, 0.0, 0.0, 1.0);
    assert_eq!(c.get_floatv(gl::CURRENT_RASTER_COLOR), [0.1, 0.2, 0.3, 1.0]);
    // GL's defaults: light 0 white from +z, material diffuse 0.8, ambient 0.2 under the light
    // model's 0.2: 0.2·0.2 + 0.8·(N·L = 1) = 0.84.
    c.enable(gl::LIGHTING);
    c.enable(gl::LIGHT0);
    c.raster_pos4(0.0, 0.0, 0.0, 1.0);
    let lit = c.get_floatv(gl::CURRENT_RASTER_COLOR);
    for v in &lit[..3] {
        assert!((v - 0.84).abs() < 1e-6, "{lit:?}");
    }
    // With glColorMaterial the current colour is the diffuse (and ambient) material.
    c.enable(gl::COLOR_MATERIAL);
    c.raster_pos4(0.0, 0.0, 0.0, 1.0);
    let cm = c.get_floatv(gl::CURRENT_RASTER_COLOR);
    assert!((cm[0] - (0.2 * 0.1 + 0.1)).abs() < 1e-6, "{cm:?}");
}

#[test]
fn bitmaps_and_draw_pixels_are_fogged_at_the_raster_distance() {
    let mut c = Context::new(8, 8).unwrap();
    c.matrix_mode(gl::PROJECTION);
    c.ortho(0.0, 8.0, 0.0, 8.0, 0.0, 20.0);
    c.matrix_mode(gl::MODELVIEW);
    c.enable(gl::FOG);
    c.fog(gl::FOG_MODE, [gl::LINEAR as f32; 4]);
    c.fog(gl::FOG_START, [0.0; 4]);
    c.fog(gl::FOG_END, [10.0; 4]);
    c.fog(gl::FOG_COLOR, [0.0, 0.0, 1.0, 1.0]);
    c.color3(1.0, 0.0, 0.0);
    // Eye z = −6: f = (10 − 6) / 10 = 0.4 of the colour, 0.6 of the fog colour.
    c.raster_pos4(1.0, 1.0, -6.0, 1.0);
    assert_eq!(c.get_doublev(gl::CURRENT_RASTER_DISTANCE), [6.0]);
    c.bitmap(1, 1, 0.0, 0.0, 2.0, 0.0, vec![0x80]);
    c.pixel_store(gl::UNPACK_ALIGNMENT, 1);
    c.draw_pixels(1, 1, gl::RGB, gl::UNSIGNED_BYTE, vec![0, 255, 0]);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    let rgb = c
        .read_pixels(0, 0, 8, 8, gl::RGB, gl::UNSIGNED_BYTE)
        .unwrap();
    let at = |x: usize, y: usize| rgb[(y * 8 + x) * 3..][..3].to_vec();
    assert_eq!(at(1, 1), [102, 0, 153]);
    assert_eq!(at(3, 1), [0, 102, 153]);
    // A user clip plane keeping x ≤ 0 makes the raster position invalid.
    c.clip_plane(gl::CLIP_PLANE0, [-1.0, 0.0, 0.0, 0.0]);
    c.enable(gl::CLIP_PLANE0);
    c.raster_pos4(1.0, 1.0, -6.0, 1.0);
    assert_eq!(c.get_booleanv(gl::CURRENT_RASTER_POSITION_VALID), [false]);
}

mod color_buffers;
mod eval;
mod extensions;
mod feedback;
mod random;
mod select;
mod state;
mod texture;
mod texture_arrays;
mod texture_upload;
mod transfer;
