//! Pixel transfer through the GL layer, where Mesa's llvmpipe departs from the specification
//! (so the Mesa comparison leaves it out): colour maps, index shifts and offsets and
//! GL_MAP_STENCIL on glDrawPixels, depth scale and bias on glCopyPixels; lists and the
//! attribute stack.

use super::*;

/// A 32 × 32 context with a window-sized orthographic projection and tight rows.
fn pixel_ctx() -> Context {
    let mut c = ctx();
    c.matrix_mode(gl::PROJECTION);
    c.glu_ortho_2d(0.0, 32.0, 0.0, 32.0);
    c.matrix_mode(gl::MODELVIEW);
    c.pixel_store(gl::UNPACK_ALIGNMENT, 1);
    c.pixel_store(gl::PACK_ALIGNMENT, 1);
    c
}

fn red_at(c: &mut Context, x: i32, y: i32) -> u8 {
    c.read_pixels(x, y, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE)
        .unwrap()[0]
}

/// GL_MAP_COLOR on glDrawPixels: each red c becomes R_TO_R[round(c · (size − 1))].
#[test]
fn colour_maps_look_up_the_rounded_entry() {
    let mut c = pixel_ctx();
    let map: Vec<f64> = (0..8).map(|i| 1.0 - f64::from(i) / 7.0).collect();
    c.pixel_map(gl::PIXEL_MAP_R_TO_R, map.clone());
    c.pixel_transfer(gl::MAP_COLOR, 1.0);
    let reds: Vec<u8> = (0..32).map(|i| (i * 8) as u8).collect();
    let image: Vec<u8> = reds.iter().flat_map(|&r| [r, 0, 0]).collect();
    c.raster_pos4(0.0, 0.0, 0.0, 1.0);
    c.draw_pixels(32, 1, gl::RGB, gl::UNSIGNED_BYTE, image);
    c.pixel_transfer(gl::MAP_COLOR, 0.0); // (glReadPixels would map too)
    for (i, &r) in reds.iter().enumerate() {
        let entry = (f64::from(r) / 255.0 * 7.0).round_ties_even() as usize;
        let expected = (map[entry] * 255.0).round() as u8;
        assert_eq!(red_at(&mut c, i as i32, 0), expected, "red {r}");
    }
}

/// Colour indices are shifted and offset before the I_TO_* lookup; stencil indices before
/// S_TO_S (with GL_MAP_STENCIL), and both wrap by the map's size.
#[test]
fn index_shift_offset_and_stencil_map() {
    let mut c = pixel_ctx();
    c.pixel_map(gl::PIXEL_MAP_I_TO_R, vec![0.0, 0.2, 0.6, 1.0]);
    c.pixel_map(gl::PIXEL_MAP_I_TO_A, vec![1.0]);
    c.pixel_transfer(gl::INDEX_SHIFT, 1.0);
    c.pixel_transfer(gl::INDEX_OFFSET, 1.0);
    c.raster_pos4(0.0, 0.0, 0.0, 1.0);
    // (i << 1) + 1 mod 4: 0 → 1, 1 → 3, 2 → 1, 3 → 3.
    c.draw_pixels(4, 1, gl::COLOR_INDEX, gl::UNSIGNED_BYTE, vec![0, 1, 2, 3]);
    let reds: Vec<u8> = (0..4).map(|x| red_at(&mut c, x, 0)).collect();
    assert_eq!(reds, [51, 255, 51, 255]);
    // Stencil: (s << 1) + 1, through S_TO_S = [7, 8, 9, 10] (mod 4).
    c.pixel_map(gl::PIXEL_MAP_S_TO_S, vec![7.0, 8.0, 9.0, 10.0]);
    c.pixel_transfer(gl::MAP_STENCIL, 1.0);
    c.raster_pos4(0.0, 2.0, 0.0, 1.0);
    c.draw_pixels(2, 1, gl::STENCIL_INDEX, gl::UNSIGNED_BYTE, vec![0, 1]);
    c.pixel_transfer(gl::MAP_STENCIL, 0.0);
    c.pixel_transfer(gl::INDEX_SHIFT, 0.0);
    c.pixel_transfer(gl::INDEX_OFFSET, 0.0);
    let s = c
        .read_pixels(0, 2, 2, 1, gl::STENCIL_INDEX, gl::UNSIGNED_BYTE)
        .unwrap();
    assert_eq!(s, [8, 10]);
    // glReadPixels applies them too: an offset of 5 on the way out.
    c.pixel_transfer(gl::INDEX_OFFSET, 5.0);
    let s = c
        .read_pixels(0, 2, 2, 1, gl::STENCIL_INDEX, gl::UNSIGNED_BYTE)
        .unwrap();
    assert_eq!(s, [13, 15]);
}

/// GL_DEPTH_SCALE and _BIAS on glCopyPixels(GL_DEPTH) and glReadPixels, clamped to [0, 1].
#[test]
fn depth_scale_and_bias() {
    let mut c = pixel_ctx();
    c.clear_depth(0.5);
    c.clear(gl::DEPTH_BUFFER_BIT);
    c.pixel_transfer(gl::DEPTH_BIAS, 0.25);
    let read = |c: &mut Context, x: i32| -> f32 {
        let b = c
            .read_pixels(x, 0, 1, 1, gl::DEPTH_COMPONENT, gl::FLOAT)
            .unwrap();
        f32::from_ne_bytes([b[0], b[1], b[2], b[3]])
    };
    assert_eq!(read(&mut c, 0), 0.75, "read back biased");
    c.enable(gl::DEPTH_TEST);
    c.depth_func(gl::ALWAYS);
    c.pixel_transfer(gl::DEPTH_SCALE, 4.0);
    c.raster_pos4(8.0, 0.0, 0.0, 1.0);
    c.copy_pixels(0, 0, 2, 2, gl::DEPTH);
    c.pixel_transfer(gl::DEPTH_SCALE, 1.0);
    c.pixel_transfer(gl::DEPTH_BIAS, 0.0);
    assert_eq!(read(&mut c, 8), 1.0, "0.5 · 4 + 0.25 clamped");
    assert_eq!(read(&mut c, 0), 0.5);
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

/// glPixelTransfer and glPixelMap are compiled into lists and act when the list runs; the
/// list keeps the image unpacked, not transferred; GL_PIXEL_MODE_BIT saves and restores them.
#[test]
fn lists_and_the_attribute_stack() {
    let mut c = pixel_ctx();
    c.new_list(1, gl::COMPILE);
    c.raster_pos4(0.0, 0.0, 0.0, 1.0);
    c.draw_pixels(1, 1, gl::RGB, gl::UNSIGNED_BYTE, vec![100, 0, 0]);
    c.end_list();
    c.new_list(2, gl::COMPILE);
    c.pixel_transfer(gl::RED_SCALE, 2.0);
    c.end_list();
    assert_eq!(c.get_floatv(gl::RED_SCALE), [1.0], "compiled, not run");
    c.call_list(2);
    c.call_list(1);
    c.push_attrib(gl::PIXEL_MODE_BIT);
    c.pixel_transfer(gl::RED_SCALE, 1.0);
    assert_eq!(red_at(&mut c, 0, 0), 200);
    c.pixel_transfer(gl::RED_SCALE, 0.5);
    c.pixel_map(gl::PIXEL_MAP_R_TO_R, vec![0.0, 1.0]);
    c.pixel_transfer(gl::MAP_COLOR, 1.0);
    c.pop_attrib();
    assert_eq!(c.get_floatv(gl::RED_SCALE), [2.0]);
    assert_eq!(c.get_integerv(gl::PIXEL_MAP_R_TO_R_SIZE), [1]);
    assert_eq!(c.get_booleanv(gl::MAP_COLOR), [false]);
}

/// A texture image of colour indices (piglit's read-pixels-after-display-list: a GL_BITMAP of
/// GL_COLOR_INDEX) becomes RGBA through the GL_PIXEL_MAP_I_TO_* maps when the call executes —
/// a list keeps the indices, so a map changed before glCallList applies.
#[test]
fn colour_index_textures_go_through_the_index_maps() {
    let mut c = pixel_ctx();
    c.pixel_map(gl::PIXEL_MAP_I_TO_R, vec![0.0, 1.0]);
    c.pixel_map(gl::PIXEL_MAP_I_TO_B, vec![1.0, 0.0]);
    let red_of = |c: &mut Context| {
        let mut out = vec![0u8; 8];
        assert!(c.get_tex_image_into(gl::TEXTURE_2D, 0, gl::RGBA, gl::UNSIGNED_BYTE, &mut out));
        [out[0], out[2], out[4], out[6]]
    };
    // One row of a bitmap: bits 1, 0 (most significant first).
    c.new_list(1, gl::COMPILE_AND_EXECUTE);
    c.tex_image_2d(
        gl::TEXTURE_2D,
        0,
        gl::RGBA as i32,
        2,
        1,
        0,
        gl::COLOR_INDEX,
        gl::BITMAP,
        Some(&[0b1000_0000]),
    );
    c.end_list();
    assert_eq!(c.get_error(), gl::NO_ERROR);
    assert_eq!(red_of(&mut c), [255, 0, 0, 255], "(r, b) of each texel");
    c.pixel_map(gl::PIXEL_MAP_I_TO_R, vec![0.0, 0.0]);
    c.call_list(1);
    assert_eq!(red_of(&mut c), [0, 0, 0, 255]);
}
