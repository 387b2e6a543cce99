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
