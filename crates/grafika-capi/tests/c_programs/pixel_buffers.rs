//! GL_ARB_pixel_buffer_object and GL_ARB_map_buffer_range through the C ABI: a program built
//! against Debian's headers and libOSMesa draws, reads and uploads through buffer objects
//! (pointers as offsets) and checks the bytes and the errors itself (tests/c/pixel_buffers.c);
//! the same binary passes on Mesa, which keeps the checks honest.

use super::*;

#[test]
fn pixel_calls_read_and_write_bound_buffers() {
    let exe = build(
        Way::DropIn,
        "pixel_buffers",
        &["pixel_buffers.c"],
        OSMESA_LIBS,
    );
    let out = run(&exe, &[], &[]);
    check_says_ok("pixel_buffers", &out);
    let mesa = Command::new(&exe).output().expect("running on Mesa");
    check_says_ok("pixel_buffers on Mesa", &mesa);
}
