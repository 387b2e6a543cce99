//! The 1.x-era extensions beyond OpenGL 1.3's: GL_ARB_window_pos, GL_ARB_vertex_buffer_object,
//! GL_EXT_packed_depth_stencil and GL_SGIS_generate_mipmap.

use super::*;

#[test]
fn a_window_position_is_always_valid_unlit_and_in_the_depth_range() {
    let mut c = ctx();
    c.depth_range(0.25, 0.75);
    c.raster_pos4(5.0, 0.0, 0.0, 1.0); // outside the clip volume: invalid
    assert_eq!(c.get_booleanv(gl::CURRENT_RASTER_POSITION_VALID), [false]);
    c.enable(gl::LIGHTING); // not applied to a window position
    c.color4f(0.2, 0.4, 0.6, 0.8);
    c.multi_tex_coord4(gl::TEXTURE1, 0.1, 0.2, 0.3, 0.4);
    c.window_pos3(7.5, -3.0, 0.5);
    assert_eq!(c.get_booleanv(gl::CURRENT_RASTER_POSITION_VALID), [true]);
    assert_eq!(
        c.get_doublev(gl::CURRENT_RASTER_POSITION),
        [7.5, -3.0, 0.5, 1.0]
    );
    assert_eq!(c.get_floatv(gl::CURRENT_RASTER_COLOR), [0.2, 0.4, 0.6, 0.8]);
    assert_eq!(c.get_doublev(gl::CURRENT_RASTER_DISTANCE), [0.0]);
    assert_eq!(
        c.get_floatv(gl::CURRENT_RASTER_TEXTURE_COORDS),
        [0.0, 0.0, 0.0, 1.0]
    );
    c.active_texture(gl::TEXTURE1);
    assert_eq!(
        c.get_floatv(gl::CURRENT_RASTER_TEXTURE_COORDS),
        [0.1, 0.2, 0.3, 0.4]
    );
    // z clamps to [0, 1] before the mapping; NaN takes the near end.
    for (z, depth) in [(-2.0, 0.25), (9.0, 0.75), (f64::NAN, 0.25)] {
        c.window_pos3(0.0, 0.0, z);
        assert_eq!(c.get_doublev(gl::CURRENT_RASTER_POSITION)[2], depth);
    }
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

#[test]
fn each_texture_unit_keeps_its_raster_coordinates() {
    let mut c = ctx();
    c.multi_tex_coord4(gl::TEXTURE0, 1.0, 2.0, 3.0, 4.0);
    c.multi_tex_coord4(gl::TEXTURE2, 5.0, 6.0, 7.0, 8.0);
    c.raster_pos4(0.0, 0.0, 0.0, 1.0);
    c.active_texture(gl::TEXTURE2);
    assert_eq!(
        c.get_floatv(gl::CURRENT_RASTER_TEXTURE_COORDS),
        [5.0, 6.0, 7.0, 8.0]
    );
    c.active_texture(gl::TEXTURE0);
    assert_eq!(
        c.get_floatv(gl::CURRENT_RASTER_TEXTURE_COORDS),
        [1.0, 2.0, 3.0, 4.0]
    );
}

#[test]
fn a_window_position_draws_a_bitmap_where_it_says() {
    let mut c = ctx();
    c.color3(1.0, 1.0, 1.0);
    c.window_pos3(3.0, 2.0, 0.0);
    c.bitmap(1, 1, 0.0, 0.0, 0.0, 0.0, vec![0x80]);
    let px = c.read_pixels(3, 2, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE);
    assert_eq!(px, Some(vec![255, 255, 255, 255]));
    let px = c.read_pixels(2, 2, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE);
    assert_eq!(px, Some(vec![0, 0, 0, 255]));
}

/// A triangle's three corners as floats, to place in a buffer.
fn corners() -> Vec<u8> {
    [-1.0f32, -1.0, 1.0, -1.0, 0.0, 1.0]
        .iter()
        .flat_map(|v| v.to_ne_bytes())
        .collect()
}

#[test]
fn arrays_in_a_buffer_draw_what_the_buffer_holds_at_draw_time() {
    use crate::gl::arrays::{Array, ArraySource};
    let mut c = ctx();
    let names = c.gen_buffers(2);
    assert_eq!(names.len(), 2);
    assert!(!c.is_buffer(names[0]), "a name is an object once bound");
    c.bind_buffer(gl::ARRAY_BUFFER, names[0]);
    assert!(c.is_buffer(names[0]));
    // 8 bytes of padding, then the corners: the pointer is an offset.
    let mut data = vec![0u8; 8];
    data.extend(corners());
    c.buffer_data(
        gl::ARRAY_BUFFER,
        data.len() as isize,
        Some(&data),
        gl::STATIC_DRAW,
    );
    c.array_pointer(Array::Vertex, 2, gl::FLOAT, 0, ArraySource::Offset(8));
    c.bind_buffer(gl::ARRAY_BUFFER, 0); // the array keeps its buffer
    assert_eq!(
        c.get_integerv(gl::VERTEX_ARRAY_BUFFER_BINDING),
        [names[0] as i32]
    );
    c.enable_client_state(gl::VERTEX_ARRAY);
    c.draw_arrays(gl::TRIANGLES, 0, 3);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    let lit = |c: &mut Context| {
        let px = c
            .read_pixels(0, 0, 32, 32, gl::RED, gl::UNSIGNED_BYTE)
            .unwrap();
        px.iter().filter(|&&v| v == 255).count()
    };
    let full = lit(&mut c);
    assert!(full > 400 && full < 600, "half the window: {full}");
    // Shrink the triangle through glBufferSubData: the next draw reads the new corners.
    c.clear(gl::COLOR_BUFFER_BIT);
    c.bind_buffer(gl::ARRAY_BUFFER, names[0]);
    let half: Vec<u8> = [0.0f32, 0.0].iter().flat_map(|v| v.to_ne_bytes()).collect();
    c.buffer_sub_data(gl::ARRAY_BUFFER, 8, &half);
    c.draw_arrays(gl::TRIANGLES, 0, 3);
    let smaller = lit(&mut c);
    assert!(smaller > 0 && smaller < full * 2 / 3, "{smaller} of {full}");
    // Indices from an element buffer.
    c.clear(gl::COLOR_BUFFER_BIT);
    c.buffer_sub_data(gl::ARRAY_BUFFER, 8, &corners()[..8]);
    c.bind_buffer(gl::ELEMENT_ARRAY_BUFFER, names[1]);
    let indices: Vec<u8> = [2u32, 1, 0].iter().flat_map(|v| v.to_ne_bytes()).collect();
    c.buffer_data(
        gl::ELEMENT_ARRAY_BUFFER,
        12,
        Some(&indices),
        gl::STATIC_DRAW,
    );
    assert_eq!(
        c.element_buffer_bytes(4, 8),
        Some(Some(indices[4..].to_vec()))
    );
    assert_eq!(c.element_buffer_bytes(8, 8), Some(None), "beyond the store");
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
    c.delete_buffers(&[names[1]]);
    assert_eq!(c.get_integerv(gl::ELEMENT_ARRAY_BUFFER_BINDING), [0]);
    assert_eq!(c.element_buffer_bytes(0, 4), None);
}

#[test]
fn a_mapped_buffer_is_the_store_and_refuses_draws_and_copies() {
    use crate::gl::arrays::{Array, ArraySource};
    let mut c = ctx();
    c.bind_buffer(gl::ARRAY_BUFFER, 7);
    c.buffer_data(gl::ARRAY_BUFFER, 24, None, gl::DYNAMIC_DRAW);
    assert_eq!(
        c.get_buffer_parameter(gl::ARRAY_BUFFER, gl::BUFFER_SIZE),
        Some(24)
    );
    assert_eq!(
        c.get_buffer_parameter(gl::ARRAY_BUFFER, gl::BUFFER_USAGE),
        Some(i64::from(gl::DYNAMIC_DRAW))
    );
    c.array_pointer(Array::Vertex, 2, gl::FLOAT, 0, ArraySource::Offset(0));
    c.enable_client_state(gl::VERTEX_ARRAY);
    let p = c.map_buffer(gl::ARRAY_BUFFER, gl::WRITE_ONLY);
    assert!(!p.is_null());
    assert_eq!(
        c.get_buffer_pointer(gl::ARRAY_BUFFER, gl::BUFFER_MAP_POINTER),
        Some(p)
    );
    assert!(c.map_buffer(gl::ARRAY_BUFFER, gl::READ_ONLY).is_null());
    assert_eq!(c.get_error(), gl::INVALID_OPERATION, "mapped twice");
    c.draw_arrays(gl::TRIANGLES, 0, 3);
    assert_eq!(
        c.get_error(),
        gl::INVALID_OPERATION,
        "drawing from a mapped buffer"
    );
    c.buffer_sub_data(gl::ARRAY_BUFFER, 0, &[0; 4]);
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
    // SAFETY: the store is 24 bytes and mapped for writing.
    unsafe { std::ptr::copy_nonoverlapping(corners().as_ptr(), p, 24) };
    assert!(c.unmap_buffer(gl::ARRAY_BUFFER));
    assert!(!c.unmap_buffer(gl::ARRAY_BUFFER));
    assert_eq!(c.get_error(), gl::INVALID_OPERATION, "not mapped");
    assert_eq!(
        c.get_buffer_sub_data(gl::ARRAY_BUFFER, 0, 24),
        Some(corners())
    );
    c.draw_arrays(gl::TRIANGLES, 0, 3);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    let px = c
        .read_pixels(16, 8, 1, 1, gl::RED, gl::UNSIGNED_BYTE)
        .unwrap();
    assert_eq!(px, [255], "the written corners were drawn");
}

#[test]
fn buffer_calls_check_their_arguments() {
    let mut c = ctx();
    c.buffer_data(gl::ARRAY_BUFFER, 4, None, gl::STATIC_DRAW);
    assert_eq!(c.get_error(), gl::INVALID_OPERATION, "buffer 0 bound");
    c.bind_buffer(gl::TEXTURE_2D, 1);
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    c.bind_buffer(gl::ARRAY_BUFFER, 1);
    c.buffer_data(gl::ARRAY_BUFFER, -1, None, gl::STATIC_DRAW);
    assert_eq!(c.get_error(), gl::INVALID_VALUE);
    c.buffer_data(gl::ARRAY_BUFFER, 4, None, gl::FLOAT);
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    c.buffer_data(gl::ARRAY_BUFFER, isize::MAX, None, gl::STATIC_DRAW);
    assert_eq!(c.get_error(), gl::OUT_OF_MEMORY);
    c.buffer_data(gl::ARRAY_BUFFER, 4, None, gl::STATIC_DRAW);
    for (offset, len) in [(-1, 1), (3, 2), (isize::MAX, 1)] {
        assert_eq!(c.get_buffer_sub_data(gl::ARRAY_BUFFER, offset, len), None);
        assert_eq!(c.get_error(), gl::INVALID_VALUE, "{offset} {len}");
    }
    assert!(c.map_buffer(gl::ARRAY_BUFFER, gl::FLOAT).is_null());
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    assert_eq!(c.get_buffer_parameter(gl::ARRAY_BUFFER, gl::FLOAT), None);
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    assert!(c.gen_buffers(-1).is_empty());
    assert_eq!(c.get_error(), gl::INVALID_VALUE);
    c.begin(gl::POINTS);
    c.bind_buffer(gl::ARRAY_BUFFER, 2);
    c.end();
    assert_eq!(c.get_error(), gl::INVALID_OPERATION, "inside glBegin");
    assert_eq!(c.get_integerv(gl::ARRAY_BUFFER_BINDING), [1]);
    // glPushClientAttrib saves the bindings.
    c.push_client_attrib(gl::CLIENT_VERTEX_ARRAY_BIT);
    c.bind_buffer(gl::ARRAY_BUFFER, 0);
    c.pop_client_attrib();
    assert_eq!(c.get_integerv(gl::ARRAY_BUFFER_BINDING), [1]);
}

/// A GL_UNSIGNED_INT_24_8 image of `n` pixels: depth i/n in the high 24 bits, stencil 3i + 1.
fn depth_stencil_words(n: u32) -> Vec<u32> {
    (0..n)
        .map(|i| ((i * 0xFF_FFFF / n) << 8) | (3 * i + 1))
        .collect()
}

fn bytes_of(words: &[u32]) -> Vec<u8> {
    words.iter().flat_map(|w| w.to_ne_bytes()).collect()
}

fn words_of(bytes: &[u8]) -> Vec<u32> {
    bytes
        .chunks_exact(4)
        .map(|b| u32::from_ne_bytes([b[0], b[1], b[2], b[3]]))
        .collect()
}

#[test]
fn depth_and_stencil_travel_packed_through_draw_read_and_copy() {
    let mut c = ctx();
    c.enable(gl::DEPTH_TEST);
    c.depth_func(gl::ALWAYS);
    c.window_pos3(0.0, 0.0, 0.0);
    let image = depth_stencil_words(32);
    c.draw_pixels(
        32,
        1,
        gl::DEPTH_STENCIL,
        gl::UNSIGNED_INT_24_8,
        bytes_of(&image),
    );
    assert_eq!(c.get_error(), gl::NO_ERROR);
    let read = c.read_pixels(0, 0, 32, 1, gl::DEPTH_STENCIL, gl::UNSIGNED_INT_24_8);
    // The depth buffer's f32 keeps 24 bits: the words come back as they went.
    assert_eq!(words_of(&read.unwrap()), image);
    // The same pixels read apart: depth as a float, stencil as an index.
    let depth = c
        .read_pixels(0, 0, 32, 1, gl::DEPTH_COMPONENT, gl::FLOAT)
        .unwrap();
    let stencil = c.read_pixels(0, 0, 32, 1, gl::STENCIL_INDEX, gl::UNSIGNED_BYTE);
    for (i, w) in image.iter().enumerate() {
        let d = f32::from_bits(words_of(&depth[4 * i..4 * i + 4])[0]);
        assert!((f64::from(d) - f64::from(w >> 8) / 16_777_215.0).abs() < 1e-7);
        assert_eq!(u32::from(stencil.as_ref().unwrap()[i]), w & 0xFF);
    }
    // glCopyPixels(GL_DEPTH_STENCIL) copies both, row 0 to row 5.
    c.window_pos3(0.0, 5.0, 0.0);
    c.copy_pixels(0, 0, 32, 1, gl::DEPTH_STENCIL);
    let copied = c.read_pixels(0, 5, 32, 1, gl::DEPTH_STENCIL, gl::UNSIGNED_INT_24_8);
    assert_eq!(words_of(&copied.unwrap()), image);
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

#[test]
fn packed_depth_stencil_takes_pixel_transfer_and_lists_keep_it_exactly() {
    let mut c = ctx();
    c.enable(gl::DEPTH_TEST);
    c.depth_func(gl::ALWAYS);
    let image = depth_stencil_words(8);
    c.new_list(1, gl::COMPILE);
    c.window_pos3(0.0, 0.0, 0.0);
    c.draw_pixels(
        8,
        1,
        gl::DEPTH_STENCIL,
        gl::UNSIGNED_INT_24_8,
        bytes_of(&image),
    );
    c.end_list();
    c.call_list(1);
    let read = c.read_pixels(0, 0, 8, 1, gl::DEPTH_STENCIL, gl::UNSIGNED_INT_24_8);
    assert_eq!(words_of(&read.unwrap()), image);
    // Depth scale and bias act on the depth, the index shift and offset on the stencil.
    c.pixel_transfer(gl::DEPTH_SCALE, 0.5);
    c.pixel_transfer(gl::DEPTH_BIAS, 0.25);
    c.pixel_transfer(gl::INDEX_OFFSET, 2.0);
    c.call_list(1);
    c.pixel_transfer(gl::DEPTH_SCALE, 1.0);
    c.pixel_transfer(gl::DEPTH_BIAS, 0.0);
    c.pixel_transfer(gl::INDEX_OFFSET, 0.0);
    let read = words_of(
        &c.read_pixels(0, 0, 8, 1, gl::DEPTH_STENCIL, gl::UNSIGNED_INT_24_8)
            .unwrap(),
    );
    for (w, r) in image.iter().zip(&read) {
        let d = f64::from(w >> 8) / 16_777_215.0 * 0.5 + 0.25;
        assert!((f64::from(r >> 8) / 16_777_215.0 - d).abs() < 1e-6);
        assert_eq!(r & 0xFF, (w & 0xFF) + 2);
    }
}

#[test]
fn packed_depth_stencil_refuses_other_pairs() {
    let mut c = ctx();
    let four = vec![0u8; 4];
    // GL_DEPTH_STENCIL only with GL_UNSIGNED_INT_24_8; that type only with that format.
    c.draw_pixels(1, 1, gl::DEPTH_STENCIL, gl::FLOAT, four.clone());
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    c.draw_pixels(
        1,
        1,
        gl::DEPTH_COMPONENT,
        gl::UNSIGNED_INT_24_8,
        four.clone(),
    );
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
    assert!(c
        .read_pixels(0, 0, 1, 1, gl::RGBA, gl::UNSIGNED_INT_24_8)
        .is_none());
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
    // A packed type with a format grafika lacks (GL_RG) is a mismatch, as Mesa says.
    c.draw_pixels(1, 1, 0x8227, gl::UNSIGNED_BYTE_3_3_2, four.clone());
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
    c.draw_pixels(1, 1, 0x8227, gl::UNSIGNED_BYTE, four.clone());
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    // Not a texture format (no depth textures).
    c.tex_image_2d(
        gl::TEXTURE_2D,
        0,
        gl::RGBA as i32,
        1,
        1,
        0,
        gl::DEPTH_STENCIL,
        gl::UNSIGNED_INT_24_8,
        Some(&four),
    );
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    c.copy_pixels(0, 0, 1, 1, gl::DEPTH_STENCIL + 1);
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
}

/// Level `level` of the bound 2D texture as RGBA bytes.
fn level_bytes(c: &mut Context, level: i32) -> Vec<u8> {
    tex_level(c, level, gl::UNSIGNED_BYTE)
}

#[test]
fn generate_mipmap_derives_every_level_by_a_box_filter() {
    let mut c = ctx();
    c.pixel_store(gl::UNPACK_ALIGNMENT, 1);
    assert_eq!(
        c.get_tex_parameterfv(gl::TEXTURE_2D, gl::GENERATE_MIPMAP),
        [0.0]
    );
    c.tex_parameteri(gl::TEXTURE_2D, gl::GENERATE_MIPMAP, 1);
    assert_eq!(
        c.get_tex_parameterfv(gl::TEXTURE_2D, gl::GENERATE_MIPMAP),
        [1.0]
    );
    // 4 × 2 texels: red 0, 40, 80, … along the rows; the 2 × 1 level averages 2 × 2 blocks.
    let reds: [u8; 8] = [0, 40, 80, 120, 160, 200, 240, 250];
    let image: Vec<u8> = reds.iter().flat_map(|&r| [r, 255 - r, 7, 255]).collect();
    c.tex_image_2d(
        gl::TEXTURE_2D,
        0,
        gl::RGBA as i32,
        4,
        2,
        0,
        gl::RGBA,
        gl::UNSIGNED_BYTE,
        Some(&image),
    );
    assert_eq!(c.get_error(), gl::NO_ERROR);
    let mean = |v: [u8; 4]| (v.iter().map(|&x| f64::from(x)).sum::<f64>() / 4.0).round() as u8;
    let l1 = level_bytes(&mut c, 1);
    assert_eq!(l1.len(), 2 * 4);
    assert_eq!(l1[0], mean([0, 40, 160, 200]));
    assert_eq!(l1[4], mean([80, 120, 240, 250]));
    assert_eq!(l1[1], 255 - l1[0]);
    assert_eq!(l1[2], 7);
    let l2 = level_bytes(&mut c, 2);
    let all = reds.iter().map(|&x| f64::from(x)).sum::<f64>() / 8.0;
    assert!((f64::from(l2[0]) - all).abs() <= 1.0, "{l2:?}");
    assert_eq!(
        c.tex_image_bytes(gl::TEXTURE_2D, 3, gl::RGBA, gl::UNSIGNED_BYTE),
        None
    );
    // A change to the base level by glTexSubImage derives the levels again.
    c.tex_sub_image_2d(
        gl::TEXTURE_2D,
        0,
        [0, 0],
        [4, 2],
        gl::RGBA,
        gl::UNSIGNED_BYTE,
        &[255; 32],
    );
    assert_eq!(level_bytes(&mut c, 2), [255; 4]);
    // A change to another level does not; GL_TEXTURE_MAX_LEVEL bounds the levels made.
    c.tex_sub_image_2d(
        gl::TEXTURE_2D,
        1,
        [0, 0],
        [1, 1],
        gl::RGBA,
        gl::UNSIGNED_BYTE,
        &[0; 4],
    );
    assert_eq!(level_bytes(&mut c, 2), [255; 4]);
    c.tex_parameteri(gl::TEXTURE_2D, gl::TEXTURE_MAX_LEVEL, 1);
    c.tex_image_2d(
        gl::TEXTURE_2D,
        0,
        gl::RGBA as i32,
        8,
        8,
        0,
        gl::RGBA,
        gl::UNSIGNED_BYTE,
        None,
    );
    assert!(c.tex_image_bytes(gl::TEXTURE_2D, 1, gl::RGBA, gl::UNSIGNED_BYTE) == Some(4 * 4 * 4));
    // The 4 × 2 level 2 from before is left as it was.
    assert_eq!(level_bytes(&mut c, 2), [255; 4]);
    c.hint(gl::GENERATE_MIPMAP_HINT, gl::NICEST);
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

#[test]
fn copy_tex_image_refuses_the_one_to_four_component_counts() {
    let mut c = ctx();
    for n in 1..=4 {
        c.copy_tex_image_2d(gl::TEXTURE_2D, 0, n, 0, 0, 4, 4, 0);
        assert_eq!(c.get_error(), gl::INVALID_ENUM, "{n}");
        c.copy_tex_image_1d(gl::TEXTURE_1D, 0, n, 0, 0, 4, 0);
        assert_eq!(c.get_error(), gl::INVALID_ENUM, "{n}");
    }
    // Generated levels follow glCopyTexImage too.
    c.tex_parameteri(gl::TEXTURE_2D, gl::GENERATE_MIPMAP, 1);
    c.copy_tex_image_2d(gl::TEXTURE_2D, 0, gl::RGB as i32, 0, 0, 4, 4, 0);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    assert_eq!(level_bytes(&mut c, 2).len(), 4);
}

/// piglit's ext_packed_depth_stencil-readdrawpixels: glDrawPixels(GL_DEPTH_STENCIL) writes both
/// buffers without the depth test and without colour, through the depth and stencil masks.
#[test]
fn packed_depth_stencil_is_written_past_the_fragment_operations() {
    let mut c = ctx();
    c.clear_color(0.2, 0.4, 0.6, 1.0);
    c.clear(gl::COLOR_BUFFER_BIT);
    let image = [0x0000_0000u32, 0x0000_00ff, 0xffff_ff00, 0xffff_ffff];
    c.window_pos3(0.0, 0.0, 0.0);
    c.draw_pixels(
        2,
        2,
        gl::DEPTH_STENCIL,
        gl::UNSIGNED_INT_24_8,
        bytes_of(&image),
    );
    let read = c.read_pixels(0, 0, 2, 2, gl::DEPTH_STENCIL, gl::UNSIGNED_INT_24_8);
    assert_eq!(words_of(&read.unwrap()), image);
    let colour = c
        .read_pixels(0, 0, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE)
        .unwrap();
    assert_eq!(colour, [51, 102, 153, 255], "no colour written");
    // With the depth mask off only the stencil changes.
    c.depth_mask(false);
    c.stencil_mask(0x0F);
    c.draw_pixels(
        1,
        1,
        gl::DEPTH_STENCIL,
        gl::UNSIGNED_INT_24_8,
        bytes_of(&[0x8000_00AB]),
    );
    let read = c.read_pixels(0, 0, 1, 1, gl::DEPTH_STENCIL, gl::UNSIGNED_INT_24_8);
    assert_eq!(words_of(&read.unwrap()), [0x0000_000B]);
    assert_eq!(c.get_error(), gl::NO_ERROR);
}
