//! Random and exhaustive call sequences: no panic, the kept derived state always current, every
//! table entry called.

use super::*;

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
                if c.begin.is_some() {
                    c.end(); // glGetError is refused inside glBegin/glEnd
                }
                let e = c.get_error();
                assert!(gl::ERRORS.contains(&e), "{} gave {e:#x}", entry.name);
                // Between glBegin and glEnd, a call that may not stand there is refused.
                if setting == 1 && !entry.in_begin() {
                    assert_eq!(e, gl::INVALID_OPERATION, "{} inside glBegin", entry.name);
                }
            }
        }
    }
}

/// Found by `cargo xtask fuzz` (seed 1): glEvalMesh2 over ranges of 2³¹ points, or with one
/// range empty and the other 10⁹ long, ran for hours. Now: GL_OUT_OF_MEMORY, or nothing drawn,
/// at once.
#[test]
fn huge_evaluator_meshes_end_at_once() {
    let mut c = ctx();
    let start = std::time::Instant::now();
    c.eval_mesh2(gl::LINE, -1_447_435_225, 1_048_576, i32::MIN, 64);
    assert_eq!(c.get_error(), gl::OUT_OF_MEMORY);
    c.eval_mesh2(gl::LINE, 49, 19, -1_003_020_102, 43);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    c.eval_mesh1(gl::POINT, i32::MIN, i32::MAX);
    assert_eq!(c.get_error(), gl::OUT_OF_MEMORY);
    assert!(start.elapsed().as_secs() < 5, "{:?}", start.elapsed());
}

/// Found by `cargo xtask fuzz` (seed 20261224): glCopyPixels 2²⁰ wide read and drew 53 million
/// pixels (2.7 GB, over 10 s). The source outside the window is undefined, so only its part
/// inside is copied — to where it goes: the same picture as copying a window-sized source.
#[test]
fn huge_copies_copy_the_window_s_part() {
    let draw = |c: &mut Context, w: i32, h: i32| {
        c.clear_color(0.2, 0.4, 0.6, 1.0);
        c.clear(gl::COLOR_BUFFER_BIT);
        c.begin(gl::TRIANGLES);
        c.color4(1.0, 0.0, 0.0, 1.0);
        c.vertex4(-1.0, -1.0, 0.0, 1.0);
        c.vertex4(0.0, -1.0, 0.0, 1.0);
        c.vertex4(-1.0, 0.0, 0.0, 1.0);
        c.end();
        c.window_pos3(2.0, 1.0, 0.0);
        c.pixel_zoom(0.5, 0.5);
        let start = std::time::Instant::now();
        c.copy_pixels(-4, -2, w, h, gl::COLOR);
        assert!(start.elapsed().as_secs() < 2, "{:?}", start.elapsed());
        assert_eq!(c.get_error(), gl::NO_ERROR);
        let (cw, ch) = (c.width, c.height);
        c.read_pixels(0, 0, cw, ch, gl::RGBA, gl::UNSIGNED_BYTE)
            .unwrap()
    };
    let (mut a, mut b) = (ctx(), ctx());
    let w = a.width;
    // The window's part of a source from (−4, −2) 2²⁰ wide is that of one 4 + w wide.
    assert_eq!(draw(&mut a, 1 << 20, 53), draw(&mut b, 4 + w, 53));
    assert_ne!(draw(&mut a, 1 << 20, 1 << 20), draw(&mut b, 1, 1));
}
