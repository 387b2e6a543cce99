//! Selection through the GL layer: errors, overflow, nothing drawn.

use super::*;

#[test]
fn selection_errors_overflow_and_draws_nothing() {
    let mut c = ctx();
    let untouched = c.picture().get(16, 16).unwrap();
    assert_eq!(c.render_mode(gl::SELECT), 0);
    assert_eq!(c.get_error(), gl::INVALID_OPERATION, "no buffer yet");
    assert_eq!(c.render_mode(gl::FEEDBACK), 0);
    assert_eq!(
        c.get_error(),
        gl::INVALID_OPERATION,
        "no feedback buffer yet"
    );
    assert_eq!(c.render_mode(0x1234), 0);
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    c.select_buffer(-1);
    assert_eq!(c.get_error(), gl::INVALID_VALUE);
    // Outside selection mode the name stack calls do nothing.
    c.pop_name();
    assert_eq!(c.get_error(), gl::NO_ERROR);
    c.select_buffer(5);
    c.render_mode(gl::SELECT);
    assert_eq!(c.get_integerv(gl::RENDER_MODE), [gl::SELECT as i32]);
    c.select_buffer(8);
    assert_eq!(
        c.get_error(),
        gl::INVALID_OPERATION,
        "not in selection mode"
    );
    c.init_names();
    c.load_name(1);
    assert_eq!(c.get_error(), gl::INVALID_OPERATION, "an empty stack");
    c.pop_name();
    assert_eq!(c.get_error(), gl::STACK_UNDERFLOW);
    for k in 0..64 {
        c.push_name(k);
    }
    assert_eq!(c.get_error(), gl::NO_ERROR);
    c.push_name(64);
    assert_eq!(c.get_error(), gl::STACK_OVERFLOW);
    assert_eq!(c.get_integerv(gl::NAME_STACK_DEPTH), [64]);
    // A hit under 64 names does not fit 5 values: −1, and nothing is drawn or cleared.
    c.clear_color(1.0, 1.0, 1.0, 1.0);
    c.clear(gl::COLOR_BUFFER_BIT);
    c.rect(-1.0, -1.0, 1.0, 1.0);
    assert_eq!(c.render_mode(gl::RENDER), -1);
    assert_eq!(c.select_records().len(), 5);
    assert_eq!(c.picture().get(16, 16).unwrap(), untouched);
    // A hit that fits: one name, the rectangle's depth ½ scaled.
    c.render_mode(gl::SELECT);
    c.init_names();
    c.push_name(7);
    c.rect(-1.0, -1.0, 1.0, 1.0);
    assert_eq!(c.render_mode(gl::RENDER), 1);
    assert_eq!(c.select_records(), [1, 2_147_483_648, 2_147_483_648, 7]);
    assert_eq!(c.get_error(), gl::NO_ERROR);
}
