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
use super::{Hit, Stats, Visibility};

/// The number `id` (≥ 1) as an exact 8-bit-per-channel colour.
fn id_color(id: u32) -> [f32; 4] {
    id.to_be_bytes().map(|b| f32::from(b) / 255.0)
}

/// What [`pipeline::draw`] made of [`id_color`].
fn color_id(c: crate::color::Rgba8) -> u32 {
    u32::from_be_bytes([c.r, c.g, c.b, c.a])
}

/// The polygon nearest at each pixel centre, by the pipeline's depth test (`triangles`,
/// `fragment area`: the polygons' summed area on the picture, `overdraw %`: that area over the
/// pixels covered).
pub fn visibility(
    polygons: &[ScreenPolygon],
    depth_map: DepthMap,
    width: u32,
    height: u32,
    stats: &mut Stats,
) -> Result<Visibility> {
    let mut fb = Framebuffer::new(width, height)?;
    fb.color.clear(crate::color::Rgba8 {
        r: 0,
        g: 0,
        b: 0,
        a: 0,
    });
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
    let mut vertices = Vec::with_capacity(polygons.len() * 6);
    let mut area = 0.0;
    for (k, p) in polygons.iter().enumerate() {
        let color = id_color(k as u32 + 1);
        let v = |q: crate::math::Vec3| Vertex {
            position: vec4(q.x, q.y, depth_map.buffer(q.z), 1.0),
            color,
            normal: vec3(0.0, 0.0, 1.0),
            edge_flag: true,
        };
        for t in 1..p.points.len() - 1 {
            vertices.extend([v(p.points[0]), v(p.points[t]), v(p.points[t + 1])]);
        }
        area += visible_area(p, w, h);
    }
    pipeline::draw(&mut fb, &state, Mode::Triangles, &vertices);
    let mut out = Visibility::empty(width, height);
    let mut covered = 0u64;
    for j in 0..height {
        for i in 0..width {
            let c = fb
                .color
                .get(i as i32, (height - 1 - j) as i32)
                .expect("inside");
            let id = color_id(c);
            if id != 0 {
                let p = &polygons[id as usize - 1];
                out.hits[j as usize * width as usize + i as usize] = Some(Hit {
                    surface: p.surface,
                    face: p.face,
                });
                covered += 1;
            }
        }
    }
    stats.add("triangles", vertices.len() as u64 / 3);
    stats.add("fragment area", area.round() as u64);
    stats.add(
        "overdraw %",
        if covered == 0 {
            0
        } else {
            (100.0 * area / covered as f64).round() as u64
        },
    );
    Ok(out)
}

/// The area of `p` inside the picture (the polygon clipped to the picture's rectangle).
fn visible_area(p: &ScreenPolygon, w: f64, h: f64) -> f64 {
    use super::screen::clip_to_half_space;
    let mut q: Vec<crate::math::Vec3> = p.points.iter().map(|v| vec3(v.x, v.y, 0.0)).collect();
    for (n, d) in [
        (vec3(1.0, 0.0, 0.0), 0.0),
        (vec3(-1.0, 0.0, 0.0), w),
        (vec3(0.0, 1.0, 0.0), 0.0),
        (vec3(0.0, -1.0, 0.0), h),
    ] {
        q = clip_to_half_space(&q, n, d);
    }
    if q.len() < 3 {
        return 0.0;
    }
    crate::scene::newell_normal(&q).z.abs() / 2.0
}
