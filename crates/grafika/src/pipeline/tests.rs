//! The pipeline's own tests: coverage and depth order, fog and stencil, degenerate input.

use super::*;
use crate::color::Rgba8;

fn count(fb: &Framebuffer, c: Rgba8) -> usize {
    fb.color.pixels().iter().filter(|&&p| p == c).count()
}

#[test]
fn a_quad_covers_its_pixels_once_and_the_depth_test_orders() {
    let mut fb = Framebuffer::new(16, 16).unwrap();
    let mut st = State::new(16, 16);
    st.projection = crate::view::gl::ortho(0.0, 16.0, 0.0, 16.0, -1.0, 1.0).unwrap();
    let quad = |z: f64, c: Rgba| {
        [
            Vertex::at(2.0, 2.0, z),
            Vertex::at(10.0, 2.0, z),
            Vertex::at(10.0, 10.0, z),
            Vertex::at(2.0, 10.0, z),
        ]
        .map(|v| v.with_color(c))
    };
    draw(&mut fb, &st, Mode::Quads, &quad(0.0, [1.0, 0.0, 0.0, 1.0]));
    assert_eq!(count(&fb, Rgba8::RED), 64);
    // Depth test: glOrtho maps eye z = 0.5 to window depth 0.25 (z_ndc = −z_eye), so the
    // green quad is in front of the blue one drawn after it.
    st.depth_test = Some(Compare::Less);
    fb.clear_depth(1.0);
    draw(&mut fb, &st, Mode::Quads, &quad(0.5, [0.0, 1.0, 0.0, 1.0])); // z_ndc = −0.5: near
    draw(&mut fb, &st, Mode::Quads, &quad(-0.5, [0.0, 0.0, 1.0, 1.0])); // z_ndc = 0.5: far
    assert_eq!(count(&fb, Rgba8::GREEN), 64);
    // Culling back faces drops a clockwise triangle.
    st.cull = Some(Face::Back);
    let cw = [
        Vertex::at(12.0, 12.0, 0.0),
        Vertex::at(12.0, 15.0, 0.0),
        Vertex::at(15.0, 12.0, 0.0),
    ]
    .map(|v| v.with_color([1.0, 1.0, 1.0, 1.0]));
    draw(&mut fb, &st, Mode::Triangles, &cw);
    assert_eq!(count(&fb, Rgba8::WHITE), 0);
}

#[test]
fn fog_factors_and_stencil_updates() {
    let mut fog = Fog {
        mode: FogMode::Linear,
        density: 0.15,
        start: 2.0,
        end: 14.0,
        color: [0.5, 0.5, 0.5, 1.0],
    };
    assert_eq!(fog.factor(8.0), 0.5);
    assert_eq!(fog.factor(1.0), 1.0);
    assert_eq!(fog.factor(20.0), 0.0);
    assert_eq!(
        fog.apply([1.0, 0.0, 1.0, 0.25], 8.0),
        [0.75, 0.25, 0.75, 0.25]
    );
    fog.mode = FogMode::Exp;
    assert!((fog.factor(10.0) - (-1.5f32).exp()).abs() < 1e-7);
    fog.mode = FogMode::Exp2;
    assert!((fog.factor(10.0) - (-2.25f32).exp()).abs() < 1e-7);
    assert_eq!(fog.factor(f32::NAN), 0.0);
    let st = Stencil {
        func: Compare::Less,
        reference: 0x12,
        value_mask: 0x0F,
        fail: StencilOp::Keep,
        depth_fail: StencilOp::Keep,
        pass: StencilOp::Keep,
        write_mask: 0xF0,
    };
    // (0x12 & 0x0F) = 2 < (s & 0x0F).
    assert!(st.passes(0x03) && !st.passes(0xF2) && !st.passes(0x01));
    assert_eq!(st.update(StencilOp::Incr, 0xFF), 0xFF);
    assert_eq!(st.update(StencilOp::Decr, 0x00), 0x00);
    assert_eq!(st.update(StencilOp::IncrWrap, 0xFF), 0x0F); // 0x00 through mask 0xF0
    assert_eq!(st.update(StencilOp::Replace, 0x0F), 0x1F);
    assert_eq!(st.update(StencilOp::Invert, 0x5A), 0xAA);
}

#[test]
fn degenerate_input_is_harmless() {
    let mut fb = Framebuffer::new(8, 8).unwrap();
    let mut st = State::new(8, 8);
    let bad = [
        Vertex::at(f64::NAN, 0.0, 0.0),
        Vertex::at(1e300, -1e300, 0.0),
        Vertex {
            position: crate::math::vec4(0.0, 0.0, 0.0, 0.0),
            ..Vertex::at(0.0, 0.0, 0.0)
        },
        Vertex {
            position: crate::math::vec4(0.5, 0.5, 0.0, -1.0),
            ..Vertex::at(0.0, 0.0, 0.0)
        },
        Vertex::at(0.1, 0.1, 0.0),
        Vertex::at(0.1, 0.1, 0.0),
    ];
    for mode in [
        Mode::Points,
        Mode::Lines,
        Mode::LineLoop,
        Mode::Triangles,
        Mode::TriangleFan,
        Mode::Quads,
        Mode::Polygon,
    ] {
        draw(&mut fb, &st, mode, &bad);
    }
    st.viewport = Rect {
        x: 0,
        y: 0,
        width: 0,
        height: 0,
    };
    draw(&mut fb, &st, Mode::Triangles, &bad);
    st.viewport = Rect {
        x: -1_000_000_000,
        y: 0,
        width: 2_000_000_000,
        height: 2_000_000_000,
    };
    draw(
        &mut fb,
        &st,
        Mode::Triangles,
        &[
            Vertex::at(-1.0, -1.0, 0.0),
            Vertex::at(1.0, -1.0, 0.0),
            Vertex::at(0.0, 1.0, 0.0),
        ],
    );
}
