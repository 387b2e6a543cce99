//! The course's exercises through grafika::gl against Mesa's pictures of the same C code
//! (tests/c/gl_exercises.c, tests/images/gl/make_references.sh; tolerances in the .toml files).

mod common;

fn exercise(name: &str) -> Canvas {
    let ex = grafika::exercises::EXERCISES
        .iter()
        .find(|e| e.name == name)
        .unwrap();
    grafika::exercises::render(ex).unwrap()
}

use grafika::canvas::Canvas;
use grafika::gl::{consts as gl, Context};

fn compare(name: &str, ours: Canvas) {
    common::compare("gl", name, &ours);
}

#[test]
fn three_points_match_mesa() {
    compare("three_points", exercise("three_points"));
}

#[test]
fn polygon_matches_mesa() {
    compare("polygon", exercise("polygon"));
}

#[test]
fn line_matches_mesa() {
    compare("line", exercise("line"));
}

#[test]
fn gouraud_triangle_matches_mesa() {
    compare("gouraud_triangle", exercise("gouraud_triangle"));
}

/// tests/c/stipple.c, call for call, through grafika::gl: the same picture as Mesa's
/// (tests/images/raster/stipple.png, tolerance in its .toml).
#[test]
fn stipple_program_matches_mesa() {
    let mut c = Context::new(128, 128).unwrap();
    c.viewport(0, 0, 128, 128);
    c.matrix_mode(gl::PROJECTION);
    c.load_identity();
    c.ortho(0.0, 128.0, 0.0, 128.0, -1.0, 1.0);
    c.matrix_mode(gl::MODELVIEW);
    c.load_identity();
    c.clear_color(1.0, 1.0, 1.0, 1.0);
    c.clear(gl::COLOR_BUFFER_BIT);
    c.color3(0.0, 0.0, 0.0);
    let strip = |c: &mut Context, mode: u32, xy: &[(f64, f64)]| {
        c.begin(mode);
        for &(x, y) in xy {
            c.vertex2(x + 0.5, y + 0.5);
        }
        c.end();
    };
    c.enable(gl::LINE_STIPPLE);
    c.line_stipple(1, 0x3F07);
    strip(
        &mut c,
        gl::LINE_STRIP,
        &[(4.0, 120.0), (100.0, 120.0), (100.0, 70.0)],
    );
    c.line_stipple(3, 0x1C47);
    strip(
        &mut c,
        gl::LINE_STRIP,
        &[(4.0, 110.0), (60.0, 110.0), (90.0, 80.0)],
    );
    c.line_stipple(1, 0x00FF);
    strip(
        &mut c,
        gl::LINES,
        &[(4.0, 100.0), (40.0, 100.0), (44.0, 100.0), (80.0, 100.0)],
    );
    c.line_stipple(2, 0xAAAA);
    strip(
        &mut c,
        gl::LINE_LOOP,
        &[(110.0, 60.0), (124.0, 60.0), (124.0, 96.0), (110.0, 96.0)],
    );
    c.disable(gl::LINE_STIPPLE);
    let mut mask = [0u8; 128];
    for j in 0..32usize {
        mask[4 * j] = 0x80 >> (j % 8);
        mask[4 * j + 1] = (j * 7 + 1) as u8;
        mask[4 * j + 2] = if j < 16 { 0xF0 } else { 0x0C };
        mask[4 * j + 3] = 0x01 << (j % 5);
    }
    c.polygon_stipple(mask);
    c.enable(gl::POLYGON_STIPPLE);
    c.rect(6.0, 6.0, 70.0, 60.0);
    c.begin(gl::TRIANGLES);
    c.vertex2(74.0, 6.0);
    c.vertex2(122.0, 6.0);
    c.vertex2(98.0, 54.0);
    c.end();
    c.disable(gl::POLYGON_STIPPLE);
    c.finish();
    assert_eq!(c.get_error(), gl::NO_ERROR);
    common::compare("raster", "stipple", &c.framebuffer().color);
}

#[test]
fn midpoint_circle_matches_mesa() {
    compare("midpoint_circle", exercise("midpoint_circle"));
}

#[test]
fn stippled_pentagon_matches_mesa() {
    compare("stippled_pentagon", exercise("stippled_pentagon"));
}

#[test]
fn die_matches_mesa() {
    compare("die", exercise("die"));
}

#[test]
fn lit_die_matches_mesa() {
    compare("lit_die", exercise("lit_die"));
}

#[test]
fn projected_shadow_matches_mesa() {
    compare("projected_shadow", exercise("projected_shadow"));
}

#[test]
fn shadow_volume_matches_mesa() {
    compare("shadow_volume", exercise("shadow_volume"));
}

#[test]
fn rainbow_matches_mesa() {
    compare("rainbow", exercise("rainbow"));
}

/// The animation's frame 10, through the GLUT main loop in virtual time: nine 5° timer ticks.
#[test]
fn animation_frame_10_matches_mesa() {
    compare("animation", exercise("animation"));
}
