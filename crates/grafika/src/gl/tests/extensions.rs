//! The 1.x-era extensions beyond OpenGL 1.3's: GL_ARB_window_pos and GL_ARB_vertex_buffer_object.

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
