//! Texture coordinate arrays for every unit (glClientActiveTexture + glTexCoordPointer): the
//! same picture as glMultiTexCoord in immediate mode, byte for byte.
use super::*;
use crate::gl::arrays::{Array, ArraySource};

/// Three units: a 2 × 2 checker modulated on unit 0, a ramp added on unit 1, a blended 2D
/// texture on unit 2 (1D, 2D, 2D).
fn three_units(c: &mut Context) {
    c.viewport(0, 0, 32, 32);
    c.matrix_mode(gl::PROJECTION);
    c.ortho(0.0, 32.0, 0.0, 32.0, -1.0, 1.0);
    c.matrix_mode(gl::MODELVIEW);
    c.pixel_store(gl::UNPACK_ALIGNMENT, 1);
    let tex = c.gen_textures(3);
    let images: [(u32, Vec<u8>, i32); 3] = [
        (
            gl::TEXTURE_2D,
            vec![250, 40, 40, 40, 250, 40, 40, 40, 250, 250, 250, 250],
            2,
        ),
        (
            gl::TEXTURE_1D,
            vec![0, 0, 0, 60, 60, 60, 120, 120, 120, 200, 200, 200],
            4,
        ),
        (
            gl::TEXTURE_2D,
            vec![0, 0, 0, 255, 255, 255, 255, 255, 255, 0, 0, 0],
            2,
        ),
    ];
    let modes = [gl::MODULATE, gl::ADD, gl::BLEND];
    for (u, (target, texels, w)) in images.iter().enumerate() {
        c.active_texture(gl::TEXTURE0 + u as u32);
        c.bind_texture(*target, tex[u]);
        let rgb = gl::RGB as i32;
        if *target == gl::TEXTURE_1D {
            c.tex_image_1d(
                *target,
                0,
                rgb,
                *w,
                0,
                gl::RGB,
                gl::UNSIGNED_BYTE,
                Some(texels),
            );
        } else {
            c.tex_image_2d(
                *target,
                0,
                rgb,
                *w,
                2,
                0,
                gl::RGB,
                gl::UNSIGNED_BYTE,
                Some(texels),
            );
        }
        c.tex_parameteri(*target, gl::TEXTURE_MIN_FILTER, gl::LINEAR as i32);
        c.enable(*target);
        c.tex_envi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, modes[u] as i32);
    }
    c.active_texture(gl::TEXTURE0);
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

const VERTICES: [f32; 8] = [2.0, 2.0, 30.0, 3.0, 29.0, 30.0, 3.0, 28.0];
const COORDS: [[f32; 8]; 3] = [
    [0.0, 0.0, 2.0, 0.0, 2.0, 2.0, 0.0, 2.0],
    [0.0, 0.1, 1.0, 0.1, 0.9, 0.1, 0.2, 0.1],
    [0.3, 0.0, 1.2, 0.4, 0.7, 1.1, 0.0, 0.9],
];

#[test]
fn every_unit_reads_its_coordinate_array() {
    let mut immediate = Context::new(32, 32).unwrap();
    three_units(&mut immediate);
    immediate.begin(gl::QUADS);
    for k in 0..4 {
        for (u, coords) in COORDS.iter().enumerate() {
            immediate.multi_tex_coord4(
                gl::TEXTURE0 + u as u32,
                coords[2 * k],
                coords[2 * k + 1],
                0.0,
                1.0,
            );
        }
        immediate.vertex3(VERTICES[2 * k].into(), VERTICES[2 * k + 1].into(), 0.0);
    }
    immediate.end();
    immediate.finish();

    let mut arrays = Context::new(32, 32).unwrap();
    three_units(&mut arrays);
    arrays.array_pointer(
        Array::Vertex,
        2,
        gl::FLOAT,
        0,
        ArraySource::from(&VERTICES[..]),
    );
    arrays.enable_client_state(gl::VERTEX_ARRAY);
    for (u, coords) in COORDS.iter().enumerate().rev() {
        arrays.client_active_texture(gl::TEXTURE0 + u as u32);
        arrays.array_pointer(
            Array::TexCoord,
            2,
            gl::FLOAT,
            0,
            ArraySource::from(&coords[..]),
        );
        arrays.enable_client_state(gl::TEXTURE_COORD_ARRAY);
    }
    // the client active unit is 0 now: its array state is unit 0's
    assert!(arrays.is_enabled(gl::TEXTURE_COORD_ARRAY));
    let p0 = arrays.get_pointer(gl::TEXTURE_COORD_ARRAY_POINTER).unwrap();
    arrays.client_active_texture(gl::TEXTURE3);
    assert!(!arrays.is_enabled(gl::TEXTURE_COORD_ARRAY));
    assert_eq!(
        arrays.get_pointer(gl::TEXTURE_COORD_ARRAY_POINTER),
        Some(std::ptr::null())
    );
    arrays.client_active_texture(gl::TEXTURE1);
    assert_ne!(
        arrays.get_pointer(gl::TEXTURE_COORD_ARRAY_POINTER),
        Some(p0)
    );
    assert_eq!(arrays.get_error(), gl::NO_ERROR);
    arrays.draw_arrays(gl::QUADS, 0, 4);
    arrays.finish();
    assert_eq!(arrays.get_error(), gl::NO_ERROR);
    assert_eq!(immediate.picture().pixels(), arrays.picture().pixels());
    // and the picture uses all three units: not what unit 0 alone draws
    let mut one = Context::new(32, 32).unwrap();
    three_units(&mut one);
    for u in 1..3 {
        one.client_active_texture(gl::TEXTURE0 + u);
        one.disable_client_state(gl::TEXTURE_COORD_ARRAY);
    }
    one.client_active_texture(gl::TEXTURE0);
    one.array_pointer(
        Array::Vertex,
        2,
        gl::FLOAT,
        0,
        ArraySource::from(&VERTICES[..]),
    );
    one.enable_client_state(gl::VERTEX_ARRAY);
    one.array_pointer(
        Array::TexCoord,
        2,
        gl::FLOAT,
        0,
        ArraySource::from(&COORDS[0][..]),
    );
    one.enable_client_state(gl::TEXTURE_COORD_ARRAY);
    one.draw_arrays(gl::QUADS, 0, 4);
    one.finish();
    assert_ne!(one.picture().pixels(), arrays.picture().pixels());
}

#[test]
fn interleaved_arrays_set_the_client_active_unit() {
    let mut c = Context::new(8, 8).unwrap();
    let block: Vec<f32> = vec![0.5, 0.5, 1.0, 2.0, 0.0];
    c.client_active_texture(gl::TEXTURE2);
    c.interleaved_arrays(gl::T2F_V3F, 0, ArraySource::from(&block[..]));
    assert!(c.is_enabled(gl::TEXTURE_COORD_ARRAY));
    c.client_active_texture(gl::TEXTURE0);
    assert!(!c.is_enabled(gl::TEXTURE_COORD_ARRAY));
    c.begin(gl::POINTS);
    c.array_element(0);
    c.end();
    assert_eq!(c.get_error(), gl::NO_ERROR);
    assert_eq!(c.tex.units[2].current, [0.5, 0.5, 0.0, 1.0]);
    assert_eq!(c.tex.units[0].current, [0.0, 0.0, 0.0, 1.0]);
}

/// A line's level of detail follows its coordinates' change per fragment: s running over four
/// texels a pixel samples level 2 of a mipmapped texture whose levels have colours of their
/// own; a point samples the base level.
#[test]
fn lines_pick_the_mipmap_level_of_their_texel_rate() {
    let mut c = Context::new(64, 8).unwrap();
    c.viewport(0, 0, 64, 8);
    c.matrix_mode(gl::PROJECTION);
    c.ortho(0.0, 64.0, 0.0, 8.0, -1.0, 1.0);
    c.matrix_mode(gl::MODELVIEW);
    let tex = c.gen_textures(1);
    c.bind_texture(gl::TEXTURE_1D, tex[0]);
    let colours = [
        [255u8, 0, 0],
        [0, 255, 0],
        [0, 0, 255],
        [255, 255, 0],
        [0, 255, 255],
        [255, 0, 255],
        [255, 255, 255],
        [9, 9, 9],
        [90, 90, 90],
    ];
    for (level, size) in (0..9).map(|l| (l, 256 >> l)) {
        let texels: Vec<u8> = (0..size).flat_map(|_| colours[level as usize]).collect();
        c.pixel_store(gl::UNPACK_ALIGNMENT, 1);
        c.tex_image_1d(
            gl::TEXTURE_1D,
            level,
            gl::RGB as i32,
            size,
            0,
            gl::RGB,
            gl::UNSIGNED_BYTE,
            Some(&texels),
        );
    }
    c.tex_parameteri(
        gl::TEXTURE_1D,
        gl::TEXTURE_MIN_FILTER,
        gl::NEAREST_MIPMAP_NEAREST as i32,
    );
    c.tex_parameteri(gl::TEXTURE_1D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
    c.tex_envi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
    c.enable(gl::TEXTURE_1D);
    c.begin(gl::LINES);
    c.tex_coord2(0.0, 0.0);
    c.vertex2(0.0, 2.5);
    c.tex_coord2(1.0, 0.0); // 256 texels over 64 pixels: ρ = 4, λ = 2
    c.vertex2(64.0, 2.5);
    c.end();
    c.begin(gl::POINTS);
    c.tex_coord2(0.5, 0.0);
    c.vertex2(10.5, 6.5);
    c.end();
    c.finish();
    assert_eq!(c.get_error(), gl::NO_ERROR);
    let at = |x: i32, y: i32| {
        let p = c.picture().get(x, y).unwrap();
        [p.r, p.g, p.b]
    };
    assert_eq!(at(32, 2), colours[2]);
    assert_eq!(at(10, 6), colours[0]);
}

/// glGet reports each array's enable, size, type and stride as the pointer call gave them
/// (OpenGL 1.3 table 6.6), the texture coordinates' of the client active unit.
#[test]
fn array_state_reads_back() {
    let mut c = Context::new(8, 8).unwrap();
    assert_eq!(c.get_integerv(gl::VERTEX_ARRAY_SIZE), [4]);
    assert_eq!(c.get_integerv(gl::COLOR_ARRAY_TYPE), [gl::FLOAT as i32]);
    assert_eq!(c.get_integerv(gl::TEXTURE_COORD_ARRAY_STRIDE), [0]);
    let data = [0i16; 12];
    c.array_pointer(Array::Vertex, 3, gl::SHORT, 8, ArraySource::from(&data[..]));
    c.enable_client_state(gl::VERTEX_ARRAY);
    c.client_active_texture(gl::TEXTURE1);
    c.array_pointer(
        Array::TexCoord,
        2,
        gl::SHORT,
        0,
        ArraySource::from(&data[..]),
    );
    assert_eq!(c.get_integerv(gl::VERTEX_ARRAY_SIZE), [3]);
    assert_eq!(c.get_integerv(gl::VERTEX_ARRAY_TYPE), [gl::SHORT as i32]);
    assert_eq!(c.get_integerv(gl::VERTEX_ARRAY_STRIDE), [8]);
    assert_eq!(c.get_integerv(gl::VERTEX_ARRAY), [1]);
    assert_eq!(c.get_integerv(gl::TEXTURE_COORD_ARRAY_SIZE), [2]);
    c.client_active_texture(gl::TEXTURE0);
    assert_eq!(c.get_integerv(gl::TEXTURE_COORD_ARRAY_SIZE), [4]);
    let block = [0.0f32; 10];
    c.interleaved_arrays(gl::T2F_V3F, 0, ArraySource::from(&block[..]));
    assert_eq!(c.get_integerv(gl::VERTEX_ARRAY_STRIDE), [20]);
    assert_eq!(c.get_error(), gl::NO_ERROR);
}
