//! The front and back colour buffers: glDrawBuffer, glReadBuffer, swaps (a copy from the back to
//! the front, the back kept), drawing to both and to none — piglit's drawbuffer-modes,
//! front-invalidate-back and swapbuffers-behavior in miniature.

use super::*;

/// A double-buffered 8 × 8 context drawing in window coordinates.
fn double() -> Context {
    let mut c = Context::new(8, 8).unwrap();
    c.set_double_buffered(true);
    c.matrix_mode(gl::PROJECTION);
    c.glu_ortho_2d(0.0, 8.0, 0.0, 8.0);
    c.matrix_mode(gl::MODELVIEW);
    c
}

/// The red of pixel (x, y) in `buffer`.
fn red(c: &mut Context, buffer: u32, x: i32, y: i32) -> u8 {
    c.read_buffer(buffer);
    c.read_pixels(x, y, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE)
        .unwrap()[0]
}

fn clear_red(c: &mut Context, r: f32) {
    c.clear_color(r, 0.0, 0.0, 1.0);
    c.clear(gl::COLOR_BUFFER_BIT);
}

/// A quad of red `r` over x in [0, 4), y in [0, 8).
fn left_half(c: &mut Context, r: f32) {
    c.color4f(r, 0.0, 0.0, 1.0);
    c.rectf(0.0, 0.0, 4.0, 8.0);
}

#[test]
fn the_front_and_back_buffers_are_drawn_and_read_apart() {
    let mut c = double();
    assert_eq!(c.get_integerv(gl::DRAW_BUFFER), [gl::BACK as i32]);
    assert_eq!(c.get_integerv(gl::READ_BUFFER), [gl::BACK as i32]);
    assert_eq!(c.get_booleanv(gl::DOUBLEBUFFER), [true]);
    c.draw_buffer(gl::FRONT);
    clear_red(&mut c, 0.2); // 51
    c.draw_buffer(gl::BACK);
    clear_red(&mut c, 0.4); // 102
    assert_eq!(red(&mut c, gl::FRONT, 1, 1), 51);
    assert_eq!(red(&mut c, gl::BACK, 1, 1), 102);
    assert_eq!(red(&mut c, gl::FRONT_LEFT, 1, 1), 51);
    assert_eq!(red(&mut c, gl::BACK_LEFT, 1, 1), 102);
    assert_eq!(
        red(&mut c, gl::LEFT, 1, 1),
        51,
        "GL_LEFT reads the front buffer"
    );
    // glCopyPixels reads the read buffer: front to back.
    c.read_buffer(gl::FRONT);
    c.window_pos3(0.0, 0.0, 0.0);
    c.copy_pixels(0, 0, 2, 2, gl::COLOR);
    assert_eq!(red(&mut c, gl::BACK, 1, 1), 51);
    assert_eq!(red(&mut c, gl::BACK, 3, 3), 102);
    assert_eq!(c.front_buffer().get(6, 6).unwrap().r, 51);
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

#[test]
fn a_swap_copies_the_back_to_the_front_and_keeps_the_back() {
    let mut c = double();
    clear_red(&mut c, 0.4);
    assert_eq!(
        c.front_buffer().get(0, 0).unwrap().r,
        0,
        "not shown before the swap"
    );
    c.swap_buffers();
    assert_eq!(c.front_buffer().get(0, 0).unwrap().r, 102);
    assert_eq!(red(&mut c, gl::BACK, 0, 0), 102);
    // The same while the front is the buffer drawn into.
    c.draw_buffer(gl::FRONT);
    clear_red(&mut c, 0.2);
    c.swap_buffers();
    assert_eq!(red(&mut c, gl::FRONT, 0, 0), 102);
    // A single-buffered context has nothing to swap and draws every mode into its buffer.
    let mut s = Context::new(4, 4).unwrap();
    assert_eq!(s.get_integerv(gl::DRAW_BUFFER), [gl::FRONT as i32]);
    assert_eq!(s.get_booleanv(gl::DOUBLEBUFFER), [false]);
    s.draw_buffer(gl::BACK);
    clear_red(&mut s, 0.4);
    s.swap_buffers();
    assert_eq!(red(&mut s, gl::FRONT, 0, 0), 102);
    assert_eq!(s.front_buffer().get(0, 0).unwrap().r, 102);
}

#[test]
fn both_buffers_take_what_is_drawn_and_keep_what_is_not() {
    let mut c = double();
    c.draw_buffer(gl::FRONT);
    clear_red(&mut c, 0.2);
    c.draw_buffer(gl::BACK);
    clear_red(&mut c, 0.4);
    for mode in [gl::FRONT_AND_BACK, gl::LEFT] {
        c.draw_buffer(mode);
        left_half(&mut c, 1.0);
        for buffer in [gl::FRONT, gl::BACK] {
            assert_eq!(red(&mut c, buffer, 1, 1), 255, "{mode:#x} {buffer:#x}");
        }
        // The right half keeps each buffer's own colour.
        assert_eq!(red(&mut c, gl::FRONT, 6, 1), 51);
        assert_eq!(red(&mut c, gl::BACK, 6, 1), 102);
        c.draw_buffer(gl::FRONT);
        left_half(&mut c, 0.2);
        c.draw_buffer(gl::BACK);
        left_half(&mut c, 0.4);
    }
    // glClear clears both, under the scissor box.
    c.draw_buffer(gl::FRONT_AND_BACK);
    c.enable(gl::SCISSOR_TEST);
    c.scissor(0, 0, 2, 8);
    clear_red(&mut c, 0.6); // 153
    c.disable(gl::SCISSOR_TEST);
    for buffer in [gl::FRONT, gl::BACK] {
        assert_eq!(red(&mut c, buffer, 1, 1), 153);
    }
    assert_eq!(red(&mut c, gl::FRONT, 3, 1), 51);
    assert_eq!(red(&mut c, gl::BACK, 3, 1), 102);
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

#[test]
fn no_buffer_is_drawn_with_none_and_pop_attrib_puts_the_buffer_back() {
    let mut c = double();
    clear_red(&mut c, 0.4);
    c.draw_buffer(gl::NONE);
    clear_red(&mut c, 1.0);
    left_half(&mut c, 1.0);
    assert_eq!(red(&mut c, gl::BACK, 1, 1), 102);
    assert_eq!(red(&mut c, gl::FRONT, 1, 1), 0);
    // glPushAttrib(GL_COLOR_BUFFER_BIT) keeps the draw buffer, GL_PIXEL_MODE_BIT the read one.
    c.draw_buffer(gl::FRONT);
    c.read_buffer(gl::FRONT);
    c.push_attrib(gl::COLOR_BUFFER_BIT | gl::PIXEL_MODE_BIT);
    c.draw_buffer(gl::BACK);
    c.read_buffer(gl::BACK);
    c.pop_attrib();
    assert_eq!(c.get_integerv(gl::DRAW_BUFFER), [gl::FRONT as i32]);
    assert_eq!(c.get_integerv(gl::READ_BUFFER), [gl::FRONT as i32]);
    clear_red(&mut c, 0.2);
    assert_eq!(red(&mut c, gl::FRONT, 1, 1), 51);
    assert_eq!(red(&mut c, gl::BACK, 1, 1), 102);
    // A resize keeps the buffers apart.
    c.resize(4, 4).unwrap();
    clear_red(&mut c, 0.6);
    assert_eq!(red(&mut c, gl::FRONT, 1, 1), 153);
    assert_eq!(red(&mut c, gl::BACK, 1, 1), 0);
    c.read_buffer(gl::FRONT_AND_BACK);
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
}
