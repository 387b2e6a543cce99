use super::consts as gl;
use super::*;

fn ctx() -> Context {
    Context::new(32, 32).unwrap()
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
            "copy pixels of a huge rectangle",
            |c| c.copy_pixels(0, 0, 1 << 20, 1 << 20, gl::COLOR),
            gl::OUT_OF_MEMORY,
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
        assert_eq!(c.get_error(), *want, "{name}");
        assert_eq!(c.get_error(), gl::NO_ERROR, "{name}: the error is cleared");
        if c.begin.is_none() {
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
fn random_call_sequences_never_panic() {
    random_calls(&mut ctx(), 99, 20_000);
}

/// The derived state kept between draws is always the one the state gives: random sequences
/// of state changes and draws give the same bytes with it as when it is made at every draw.
#[test]
fn the_kept_derived_state_is_always_current() {
    fn run(c: &mut Context, seed: u64) {
        let mut r = seed;
        let mut next = move || {
            r = r
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (r >> 33) as u32
        };
        let caps = [
            gl::DEPTH_TEST,
            gl::BLEND,
            gl::LIGHTING,
            gl::LIGHT0,
            gl::LIGHT1,
            gl::CULL_FACE,
            gl::COLOR_MATERIAL,
            gl::FOG,
            gl::COLOR_LOGIC_OP,
            gl::NORMALIZE,
        ];
        c.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
        for _ in 0..400 {
            let k = next();
            let f = f64::from(next() % 100) / 50.0 - 1.0;
            match k % 17 {
                14 => {
                    c.matrix_mode([gl::MODELVIEW, gl::PROJECTION][next() as usize % 2]);
                    c.push_matrix();
                    c.rotate(f * 30.0, 0.0, 0.0, 1.0);
                }
                15 => {
                    c.pop_matrix();
                    c.matrix_mode(gl::MODELVIEW);
                }
                16 => {
                    c.pixel_store(gl::UNPACK_ALIGNMENT, 1);
                    c.clear_color(f.abs() as f32, 0.0, 0.0, 1.0);
                    c.push_attrib(gl::ENABLE_BIT);
                    c.pop_attrib();
                }
                0 => c.enable(caps[next() as usize % caps.len()]),
                1 => c.disable(caps[next() as usize % caps.len()]),
                2 => c.shade_model([gl::FLAT, gl::SMOOTH][next() as usize % 2]),
                3 => c.rotate(f * 90.0, 0.3, 1.0, 0.2),
                4 => c.load_identity(),
                5 => c.light(gl::LIGHT0, gl::POSITION, [f as f32, 1.0, 1.0, 0.0]),
                6 => c.material(gl::FRONT, gl::DIFFUSE, [f.abs() as f32, 0.5, 0.2, 1.0]),
                7 => c.blend_func(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA),
                8 => c.polygon_mode(
                    gl::FRONT_AND_BACK,
                    [gl::FILL, gl::LINE][next() as usize % 2],
                ),
                9 => c.color4(f.abs() as f32, 0.3, 0.9, 0.5),
                10 => c.depth_func([gl::LESS, gl::GREATER, gl::ALWAYS][next() as usize % 3]),
                11 => c.logic_op([gl::XOR, gl::COPY][next() as usize % 2]),
                _ => {
                    c.begin(gl::TRIANGLES);
                    for (x, y, z) in [(-0.9, -0.8, f), (0.8, -0.6, -f), (0.1, 0.9, 0.0)] {
                        c.normal3(x, y, 1.0);
                        c.vertex3(x, y, z);
                    }
                    c.end();
                }
            }
        }
    }
    // Colour material changes the material at glColor, with nothing else changing between.
    let tracked = |c: &mut Context| {
        c.enable(gl::LIGHTING);
        c.enable(gl::LIGHT0);
        c.enable(gl::COLOR_MATERIAL);
        for (k, colour) in [[1.0, 0.2, 0.2], [0.2, 0.2, 1.0]].iter().enumerate() {
            c.color3(colour[0], colour[1], colour[2]);
            let x = k as f64 - 1.0;
            c.rect(x, -1.0, x + 1.0, 1.0);
        }
    };
    let (mut kept, mut fresh) = (ctx(), ctx());
    fresh.derive_every_draw = true;
    tracked(&mut kept);
    tracked(&mut fresh);
    assert!(kept.framebuffer().color == fresh.framebuffer().color);
    for seed in [1, 7, 2024, 99] {
        let mut kept = ctx();
        let mut fresh = ctx();
        fresh.derive_every_draw = true;
        run(&mut kept, seed);
        run(&mut fresh, seed);
        assert!(
            kept.framebuffer().color == fresh.framebuffer().color,
            "seed {seed}"
        );
        assert!(
            kept.framebuffer().depth == fresh.framebuffer().depth,
            "seed {seed}"
        );
    }
}

/// `n` pseudo-random calls from `seed`: valid and invalid enums, NaN, huge values, draws.
fn random_calls(c: &mut Context, seed: u64, n: usize) {
    let mut r = seed;
    let mut next = move || {
        r = r
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        r >> 33
    };
    let values = [
        0.0,
        1.0,
        -1.0,
        0.5,
        1e30,
        -1e30,
        f64::NAN,
        f64::INFINITY,
        3.0,
        100.0,
    ];
    let enums = [
        0,
        1,
        4,
        7,
        9,
        10,
        gl::MODELVIEW,
        gl::PROJECTION,
        gl::TEXTURE,
        gl::DEPTH_TEST,
        gl::LIGHTING,
        gl::LIGHT0,
        gl::CULL_FACE,
        gl::BLEND,
        gl::FRONT,
        gl::BACK,
        gl::LINE,
        gl::FLAT,
        gl::LESS,
        gl::FOG,
        gl::FOG_MODE,
        gl::LINEAR,
        gl::EXP2,
        gl::STENCIL_TEST,
        gl::INCR,
        gl::INVERT,
        gl::CLIP_PLANE0,
        gl::CLIP_PLANE0 + 5,
        gl::POLYGON_OFFSET_FILL,
        gl::POLYGON_OFFSET_LINE,
        gl::COLOR_MATERIAL,
        gl::COLOR_LOGIC_OP,
        gl::XOR,
        gl::FUNC_SUBTRACT,
        gl::MAX,
        gl::EMISSION,
        gl::DIFFUSE,
        gl::QUADS,
        0xFFFF_FFFF,
    ];
    for _ in 0..n {
        let v = |k: u64| values[(k % values.len() as u64) as usize];
        let e = |k: u64| enums[(k % enums.len() as u64) as usize];
        let (a, b, d) = (next(), next(), next());
        match next() % 33 {
            0 => c.begin(e(a)),
            1 => c.end(),
            2 => c.vertex4(v(a), v(b), v(d), v(a + b)),
            3 => c.color4(v(a) as f32, v(b) as f32, v(d) as f32, 1.0),
            4 => c.enable(e(a)),
            5 => c.matrix_mode(e(a)),
            6 => c.push_matrix(),
            7 => c.pop_matrix(),
            8 => c.rotate(v(a), v(b), v(d), 1.0),
            9 => c.ortho(v(a), v(b), v(d), v(a + 1), -1.0, 1.0),
            10 => c.viewport(a as i32 - 5, b as i32 - 5, (d % 64) as i32 - 2, 16),
            11 => c.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT),
            12 => c.light(e(a), e(b), [v(d) as f32; 4]),
            13 => c.polygon_mode(e(a), e(b)),
            14 => c.line_width(v(a) as f32),
            15 => c.raster_pos4(v(a), v(b), v(d), 1.0),
            16 => c.bitmap(
                (a % 40) as i32 - 4,
                (b % 40) as i32 - 4,
                v(d) as f32,
                v(a) as f32,
                v(b) as f32,
                v(d) as f32,
                vec![0xA5; (d % 300) as usize],
            ),
            17 => c.draw_pixels(
                (a % 40) as i32 - 4,
                (b % 40) as i32 - 4,
                [gl::RGB, gl::RGBA, gl::LUMINANCE, e(d)][(d % 4) as usize],
                gl::UNSIGNED_BYTE,
                vec![0x7F; (d % 5000) as usize],
            ),
            18 => {
                c.pixel_zoom(v(a) as f32, v(b) as f32);
                c.copy_pixels(a as i32 % 50 - 10, b as i32 % 50 - 10, 12, 9, gl::COLOR);
            }
            19 => {
                let _ = c.read_pixels(
                    a as i32 % 80 - 10,
                    b as i32 % 80 - 10,
                    (d % 70) as i32 - 3,
                    (a % 70) as i32 - 3,
                    gl::RGBA,
                    gl::UNSIGNED_BYTE,
                );
            }
            20 => c.fog(e(a), [v(b) as f32, e(d) as f32, v(d) as f32, 1.0]),
            21 => c.clip_plane(e(a), [v(a), v(b), v(d), v(a + d)]),
            22 => c.polygon_offset(v(a) as f32, v(b) as f32),
            23 => {
                c.stencil_func(e(a), v(b) as i32, d as u32);
                c.stencil_op(e(a), e(b), e(d));
            }
            24 => {
                c.stencil_mask(a as u32);
                c.clear_stencil(b as i32);
                c.clear(gl::STENCIL_BUFFER_BIT);
            }
            25 => c.color_mask(a % 2 == 0, b % 2 == 0, d % 2 == 0, a % 3 == 0),
            26 => c.logic_op(e(a)),
            27 => c.blend_equation(e(a)),
            28 => c.blend_color(v(a) as f32, v(b) as f32, v(d) as f32, 0.5),
            29 => c.color_material(e(a), e(b)),
            30 => c.material(e(a), e(b), [v(d) as f32; 4]),
            31 => {
                let _ = c.get_material(e(a), e(b));
                let _ = c.get_light(e(a), e(b));
                c.edge_flag(a % 2 == 0);
            }
            _ => {
                let _ = c.get_error();
            }
        }
    }
}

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
    // glReadPixels pads rows to GL_PACK_ALIGNMENT and reads zero outside the window.
    c.pixel_store(gl::PACK_ALIGNMENT, 4);
    let padded = c
        .read_pixels(15, 0, 2, 1, gl::RGB, gl::UNSIGNED_BYTE)
        .unwrap();
    assert_eq!(padded.len(), 8);
    assert_eq!(&padded[3..6], black);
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
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
    c.end();
    assert_eq!(c.get_integerv(gl::ATTRIB_STACK_DEPTH), [0]);
}

/// Every op-table entry is called, with plain, odd and invalid arguments, inside and outside
/// glBegin/glEnd and while a list is compiled: no panic, and a pending error is one of GL's.
#[test]
fn every_table_entry_is_called() {
    use crate::gl::ops::TABLE;
    for k in 0..8 {
        let ops = Op::samples(k);
        assert_eq!(ops.len(), TABLE.len());
        for (op, entry) in ops.iter().zip(TABLE) {
            assert_eq!(op.name(), entry.name);
            for setting in 0..3 {
                let mut c = ctx();
                match setting {
                    1 => c.begin(gl::TRIANGLES),
                    2 => c.new_list(1, gl::COMPILE_AND_EXECUTE),
                    _ => {}
                }
                c.call(op.clone());
                let e = c.get_error();
                assert!(
                    [
                        gl::NO_ERROR,
                        gl::INVALID_ENUM,
                        gl::INVALID_VALUE,
                        gl::INVALID_OPERATION,
                        gl::STACK_OVERFLOW,
                        gl::STACK_UNDERFLOW,
                        gl::OUT_OF_MEMORY,
                    ]
                    .contains(&e),
                    "{} gave {e:#x}",
                    entry.name
                );
                // Between glBegin and glEnd, a call that may not stand there is refused.
                if setting == 1 && !entry.in_begin() {
                    assert_eq!(e, gl::INVALID_OPERATION, "{} inside glBegin", entry.name);
                }
            }
        }
    }
}
