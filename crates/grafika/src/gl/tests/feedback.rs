//! Feedback through the GL layer: errors, the specification's tokens where Mesa's gallium
//! drivers differ (line reset tokens, flat-shaded colours), lists, bad input.

use super::*;

/// A 32 × 32 context with a window-sized orthographic projection, in feedback mode of `kind`.
fn feedback_ctx(kind: u32) -> Context {
    let mut c = ctx();
    c.matrix_mode(gl::PROJECTION);
    c.glu_ortho_2d(0.0, 32.0, 0.0, 32.0);
    c.matrix_mode(gl::MODELVIEW);
    c.feedback_buffer(1000, kind);
    assert_eq!(c.render_mode(gl::FEEDBACK), 0);
    c
}

#[test]
fn feedback_errors_and_state() {
    let mut c = ctx();
    c.feedback_buffer(10, 0x0605);
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    c.feedback_buffer(-1, gl::GL_3D);
    assert_eq!(c.get_error(), gl::INVALID_VALUE);
    assert_eq!(c.render_mode(gl::FEEDBACK), 0);
    assert_eq!(c.get_error(), gl::INVALID_OPERATION, "no buffer yet");
    c.feedback_buffer(10, gl::GL_3D);
    assert_eq!(c.get_integerv(gl::FEEDBACK_BUFFER_SIZE), [10]);
    assert_eq!(c.get_integerv(gl::FEEDBACK_BUFFER_TYPE), [gl::GL_3D as i32]);
    c.render_mode(gl::FEEDBACK);
    assert_eq!(c.get_integerv(gl::RENDER_MODE), [gl::FEEDBACK as i32]);
    c.feedback_buffer(10, gl::GL_2D);
    assert_eq!(c.get_error(), gl::INVALID_OPERATION, "in feedback mode");
    c.begin(gl::POINTS);
    c.pass_through(1.0);
    c.end();
    assert_eq!(c.get_error(), gl::INVALID_OPERATION, "inside glBegin");
    // Nothing is drawn, glClear included.
    c.clear_color(1.0, 0.0, 0.0, 1.0);
    c.clear(gl::COLOR_BUFFER_BIT);
    c.rect(-1.0, -1.0, 1.0, 1.0);
    assert_eq!(
        c.render_mode(gl::RENDER),
        -1,
        "two triangles of 11 values overflow 10"
    );
    assert_eq!(c.feedback_values().len(), 10);
    assert_eq!(c.feedback_values()[..2], [gl::POLYGON_TOKEN as f32, 3.0]);
    assert_eq!(c.picture().get(16, 16), ctx().picture().get(16, 16));
    // Leaving and entering again starts the buffer afresh.
    c.render_mode(gl::FEEDBACK);
    c.pass_through(4.0);
    assert_eq!(c.render_mode(gl::RENDER), 2);
    assert_eq!(c.feedback_values(), [gl::PASS_THROUGH_TOKEN as f32, 4.0]);
    // Outside feedback mode glPassThrough does nothing.
    c.pass_through(5.0);
    assert_eq!(c.feedback_values().len(), 2);
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

/// The first segment of a strip or loop and every separate segment restart the stipple
/// (GL_LINE_RESET_TOKEN), the others continue it (OpenGL 1.3 §5.3, §3.4.2).
#[test]
fn line_reset_tokens_where_the_stipple_restarts() {
    let mut c = feedback_ctx(gl::GL_2D);
    let tokens = |c: &mut Context| -> Vec<u32> {
        c.render_mode(gl::RENDER);
        let v = c.feedback_values().to_vec();
        c.render_mode(gl::FEEDBACK);
        v.chunks(5).map(|t| t[0] as u32).collect()
    };
    c.begin(gl::LINE_STRIP);
    for x in [1.0, 5.0, 9.0, 13.0] {
        c.vertex2(x, 4.0);
    }
    c.end();
    let (reset, line) = (gl::LINE_RESET_TOKEN, gl::LINE_TOKEN);
    assert_eq!(tokens(&mut c), [reset, line, line]);
    c.begin(gl::LINES);
    for x in [1.0, 5.0, 9.0, 13.0] {
        c.vertex2(x, 4.0);
    }
    c.end();
    assert_eq!(tokens(&mut c), [reset, reset]);
    // A strip whose first segment is clipped away: its next visible segment restarts.
    c.begin(gl::LINE_LOOP);
    for (x, y) in [(-9.0, 4.0), (-5.0, 4.0), (5.0, 4.0)] {
        c.vertex2(x, y);
    }
    c.end();
    assert_eq!(tokens(&mut c), [reset, line]);
}

/// Under flat shading every vertex reports the provoking vertex's colour (§2.13.7: flatshading
/// comes before clipping and feedback); smooth shading reports each vertex's own.
#[test]
fn flat_shading_reports_the_provoking_colour() {
    for (model, expected) in [
        (gl::FLAT, [[0.0, 0.0, 1.0]; 3]),
        (
            gl::SMOOTH,
            [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        ),
    ] {
        let mut c = feedback_ctx(gl::GL_3D_COLOR);
        c.shade_model(model);
        c.begin(gl::TRIANGLES);
        for (k, (x, y)) in [(2.0, 2.0), (20.0, 2.0), (10.0, 20.0)]
            .into_iter()
            .enumerate()
        {
            let mut rgb = [0.0; 3];
            rgb[k] = 1.0;
            c.color3(rgb[0], rgb[1], rgb[2]);
            c.vertex2(x, y);
        }
        c.end();
        assert_eq!(c.render_mode(gl::RENDER), 2 + 3 * 7);
        let v = c.feedback_values();
        assert_eq!(v[..2], [gl::POLYGON_TOKEN as f32, 3.0]);
        for (k, rgb) in expected.iter().enumerate() {
            assert_eq!(v[2 + 7 * k + 3..2 + 7 * k + 6], *rgb, "vertex {k}");
        }
    }
}

/// glPassThrough is compiled into display lists; a clipped triangle is reported as the fan of
/// its clipped polygon; non-finite and huge vertices report nothing and never panic.
#[test]
fn lists_clipping_and_bad_vertices() {
    let mut c = feedback_ctx(gl::GL_2D);
    c.new_list(1, gl::COMPILE);
    c.pass_through(7.0);
    c.end_list();
    c.call_list(1);
    c.begin(gl::TRIANGLES);
    // A triangle crossing the right edge: a quadrilateral inside, two triangles.
    c.vertex2(20.0, 4.0);
    c.vertex2(40.0, 4.0);
    c.vertex2(20.0, 24.0);
    c.vertex3(f64::NAN, 1.0, 0.0);
    c.vertex2(1.0, 1.0);
    c.vertex2(2.0, 1.0);
    c.vertex2(1e300, 1.0);
    c.vertex2(-1e300, 1.0);
    c.vertex2(0.0, f64::INFINITY);
    c.end();
    let n = c.render_mode(gl::RENDER);
    let v = c.feedback_values();
    assert_eq!(v[..2], [gl::PASS_THROUGH_TOKEN as f32, 7.0]);
    assert_eq!(n, 2 + 2 * 8, "{v:?}");
    for t in v[2..].chunks(8) {
        assert_eq!(t[..2], [gl::POLYGON_TOKEN as f32, 3.0]);
        assert!(t[2..].chunks(2).all(|p| (0.0..=32.0).contains(&p[0])));
    }
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

/// The raster position's texture coordinates are the current ones through the texture matrix
/// (GL_CURRENT_RASTER_TEXTURE_COORDS), and the pixel tokens report them.
#[test]
fn raster_tokens_and_raster_texture_coordinates() {
    let mut c = feedback_ctx(gl::GL_3D_COLOR_TEXTURE);
    c.matrix_mode(gl::TEXTURE);
    c.scale(2.0, 3.0, 1.0);
    c.matrix_mode(gl::MODELVIEW);
    c.tex_coord2(0.25, 0.5);
    c.raster_pos4(4.0, 5.0, 0.0, 1.0);
    assert_eq!(
        c.get_floatv(gl::CURRENT_RASTER_TEXTURE_COORDS),
        [0.5, 1.5, 0.0, 1.0]
    );
    c.copy_pixels(0, 0, 2, 2, gl::COLOR);
    assert_eq!(c.render_mode(gl::RENDER), 12);
    let v = c.feedback_values();
    assert_eq!(v[0], gl::COPY_PIXEL_TOKEN as f32);
    assert_eq!(v[1..3], [4.0, 5.0]);
    assert_eq!(v[8..], [0.5, 1.5, 0.0, 1.0]);
}

/// A triangle of no area is reported while culling is off (piglit's rendermode-feedback draws
/// one), and not once culling is on.
#[test]
fn a_triangle_of_no_area_is_reported_unless_culled() {
    for cull in [false, true] {
        let mut c = feedback_ctx(gl::GL_2D);
        if cull {
            c.enable(gl::CULL_FACE);
        }
        c.begin(gl::TRIANGLES);
        for (x, y) in [(1.0, 2.0), (3.0, 4.0), (5.0, 6.0)] {
            c.vertex2(x, y);
        }
        c.end();
        let n = c.render_mode(gl::RENDER);
        assert_eq!(n, if cull { 0 } else { 2 + 3 * 2 }, "cull {cull}");
        if !cull {
            assert_eq!(
                c.feedback_values()[..8],
                [gl::POLYGON_TOKEN as f32, 3.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0]
            );
        }
    }
}
