//! The z-buffer (slides 322–325) over grafika's own pipeline: the screen polygons go through
//! [`crate::pipeline`] as triangles with the depth test (GL_LESS) on, and each polygon's number
//! is its flat colour (the "item buffer"), so the colour buffer ends up holding, per pixel, the
//! polygon whose depth at the pixel centre was the smallest.
//!
//! The depth buffer holds [`DepthMap::buffer`] of ζ, larger nearer (n/z for a perspective
//! camera), compared with GL_GREATER and cleared to 0 ("reversed z"): the pipeline's f32 depth
//! then keeps the same relative precision at every distance, where a depth growing to 1 would
//! crowd the far half of the scene into the last few representable values below 1.

use crate::error::Result;
use crate::math::{vec3, vec4, Mat4};
use crate::pipeline::{self, Compare, Framebuffer, Mode, Shading, State, Vertex};

use super::screen::{DepthMap, ScreenPolygon};
use super::{Stats, Visibility};

/// Vertices drawn per call of the pipeline.
const BATCH: usize = 3 * 16384;

/// The number `id` as an exact 8-bit-per-channel colour: the bytes of `id` xor 0xFF as red,
/// green, blue, alpha, so that 0 (no polygon) is opaque black, the colour a new framebuffer
/// is cleared to.
fn id_color(id: u32) -> [f32; 4] {
    (id ^ 0xFF).to_be_bytes().map(|b| f32::from(b) / 255.0)
}

/// The number [`id_color`] made a colour of.
fn color_id(c: crate::color::Rgba8) -> u32 {
    u32::from_be_bytes([c.r, c.g, c.b, c.a]) ^ 0xFF
}

/// The polygon nearest at each pixel centre, by the pipeline's depth test (`triangles`,
/// `depth tests`: the pixel centres each polygon covers, summed — the fragments the depth test
/// sees, counted with [`super::for_each_span`], which may differ from the pipeline's own edge
/// rule at a few edge pixels; `overdraw %`: depth tests over the pixels covered).
pub fn visibility(
    polygons: &[ScreenPolygon],
    depth_map: DepthMap,
    width: u32,
    height: u32,
    stats: &mut Stats,
    progress: super::Progress,
) -> Result<Visibility> {
    // Cleared to opaque black: polygon number 0, none.
    let mut fb = Framebuffer::new(width, height)?;
    let (w, h) = (f64::from(width), f64::from(height));
    let mut state = State::new(width as i32, height as i32);
    // Pixels (x right, y down) and ζ ∈ [0, 1] to normalized device coordinates.
    state.projection = Mat4::from_rows([
        [2.0 / w, 0.0, 0.0, -1.0],
        [0.0, -2.0 / h, 0.0, 1.0],
        [0.0, 0.0, 2.0, -1.0],
        [0.0, 0.0, 0.0, 1.0],
    ]);
    state.depth_test = Some(Compare::Greater);
    fb.depth.fill(0.0);
    state.shading = Shading::Flat;
    // Drawn in batches through one derived state: a small buffer used again, not a copy of
    // every vertex at once.
    let derived = pipeline::Derived::new(state, false);
    let threads = pipeline::threads();
    let mut vertices = Vec::with_capacity(BATCH + 3 * 8);
    let (mut depth_tests, mut triangles) = (0u64, 0u64);
    let everywhere = crate::canvas::PixelRect {
        x_min: 0,
        y_min: 0,
        x_max: width as i32 - 1,
        y_max: height as i32 - 1,
    };
    for (k, p) in polygons.iter().enumerate() {
        let color = id_color(k as u32 + 1);
        let v = |q: crate::math::Vec3| Vertex {
            position: vec4(q.x, q.y, depth_map.buffer(q.z), 1.0),
            color,
            normal: vec3(0.0, 0.0, 1.0),
            edge_flag: true,
            tex: [crate::pipeline::DEFAULT_TEX_COORD; crate::pipeline::MAX_TEXTURE_UNITS],
        };
        for t in 1..p.points.len() - 1 {
            vertices.extend([v(p.points[0]), v(p.points[t]), v(p.points[t + 1])]);
        }
        triangles += p.points.len() as u64 - 2;
        super::for_each_span(p, everywhere, |_, first, last| {
            depth_tests += (last - first + 1) as u64;
        });
        if vertices.len() >= BATCH {
            pipeline::draw_derived(&mut fb, &derived, Mode::Triangles, &vertices, threads);
            vertices.clear();
            progress(k as f64 / polygons.len() as f64);
        }
    }
    pipeline::draw_derived(&mut fb, &derived, Mode::Triangles, &vertices, threads);
    let mut out = Visibility::empty(width, height);
    let mut covered = 0u64;
    let pixels = fb.color.pixels();
    for j in 0..height as usize {
        // Framebuffer rows are bottom first.
        let src = &pixels[(height as usize - 1 - j) * width as usize..][..width as usize];
        let dst = &mut out.hits[j * width as usize..][..width as usize];
        for (d, &c) in dst.iter_mut().zip(src) {
            let id = color_id(c);
            if id != 0 {
                *d = Some(polygons[id as usize - 1].hit());
                covered += 1;
            }
        }
    }
    stats.add("triangles", triangles);
    stats.add("depth tests", depth_tests);
    stats.add(
        "overdraw %",
        if covered == 0 {
            0
        } else {
            (100.0 * depth_tests as f64 / covered as f64).round() as u64
        },
    );
    Ok(out)
}
