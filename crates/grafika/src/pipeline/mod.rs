//! The 3D rendering pipeline (slides 209–238, 320–378; OpenGL 1.5 §2.10–2.14, §3.3–3.5, §4.1).
//!
//! [`draw`] takes object-space vertices through the fixed-function stages:
//!
//! 1. vertex processing — eye = modelview · object, clip = projection · eye; normals by the
//!    inverse transpose of the modelview, renormalized as GL_NORMALIZE or GL_RESCALE_NORMAL say;
//!    lighting per vertex ([`crate::light`]) for flat and Gouraud shading, front and (two-sided)
//!    back colours;
//! 2. primitive assembly for the ten modes, with OpenGL's provoking vertices for flat shading
//!    (the last vertex of a line or triangle, the fourth of a quad, the first of a polygon) and
//!    edge flags (the diagonals that split quads and polygons are not edges);
//! 3. homogeneous clipping ([`crate::clip::homogeneous`]) with every attribute interpolated;
//! 4. perspective divide and the viewport and depth-range transform;
//! 5. facing from the window-space winding, culling, polygon mode per face;
//! 6. rasterization — triangles by edge functions (`triangle.rs`), lines and points
//!    ([`line`]) — and the per-fragment operations: scissor, depth test, blending.
//!
//! The fragment path (depth test on or off, blending on or off, and the shader: flat, Gouraud or
//! Phong) is chosen once per call and monomorphized; nothing is allocated per triangle.

mod fragment;
pub mod framebuffer;
mod line;
pub mod state;
mod triangle;

pub use framebuffer::Framebuffer;
pub use state::{
    BlendEquation, BlendFactor, ColorMaterial, Compare, Face, Fog, FogMode, LightingState, LogicOp,
    Mode, NormalFix, PolygonMode, PolygonOffset, QuadSplit, Rect, Shading, State, Stencil,
    StencilOp, Winding, DEPTH_RESOLUTION,
};
pub use triangle::SUBPIXEL_BITS;

use crate::clip::homogeneous::{ClipVertex, Volume};
use crate::light::{Lighting, Material, Rgba};
use crate::math::{vec3, Mat4, Vec3, Vec4};
use fragment::{Ops, Target};
use line::LinePoint;
use triangle::{Flat, Fogged, Gouraud, Shade, WindowVertex};

/// A vertex as the application gives it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Vertex {
    /// Object coordinates (x, y, z, w).
    pub position: Vec4,
    /// The current colour.
    pub color: Rgba,
    /// The current normal.
    pub normal: Vec3,
    /// glEdgeFlag: whether the edge that starts here is a boundary edge.
    pub edge_flag: bool,
}

impl Vertex {
    /// A white vertex at (x, y, z, 1) with normal (0, 0, 1).
    pub fn at(x: f64, y: f64, z: f64) -> Vertex {
        Vertex {
            position: crate::math::vec4(x, y, z, 1.0),
            color: [1.0; 4],
            normal: vec3(0.0, 0.0, 1.0),
            edge_flag: true,
        }
    }

    /// The same vertex with another colour.
    pub fn with_color(mut self, c: Rgba) -> Vertex {
        self.color = c;
        self
    }

    /// The same vertex with another normal.
    pub fn with_normal(mut self, n: Vec3) -> Vertex {
        self.normal = n;
        self
    }
}

/// The attributes a clipped vertex carries: front colour (4), back colour (4), eye position (3),
/// eye normal (3).
type Attrs = [f32; 14];

fn pack(front: Rgba, back: Rgba, eye: Vec3, normal: Vec3) -> Attrs {
    [
        front[0],
        front[1],
        front[2],
        front[3],
        back[0],
        back[1],
        back[2],
        back[3],
        eye.x as f32,
        eye.y as f32,
        eye.z as f32,
        normal.x as f32,
        normal.y as f32,
        normal.z as f32,
    ]
}

fn color_of(a: &Attrs, back: bool) -> Rgba {
    let o = if back { 4 } else { 0 };
    [a[o], a[o + 1], a[o + 2], a[o + 3]]
}

/// Phong shading: the normal and eye position interpolated, the lighting equation per pixel.
struct Phong<'a> {
    lighting: &'a Lighting,
    eye: [Vec3; 3],
    normal: [Vec3; 3],
    flip: bool,
}

impl Shade for Phong<'_> {
    const LINEAR: bool = false;
    fn color(&self, b: [f32; 3]) -> Rgba {
        let w = b.map(f64::from);
        let eye = self.eye[0] * w[0] + self.eye[1] * w[1] + self.eye[2] * w[2];
        let n = self.normal[0] * w[0] + self.normal[1] * w[1] + self.normal[2] * w[2];
        let n = n.normalized().unwrap_or(vec3(0.0, 0.0, 1.0));
        self.lighting.shade(eye, if self.flip { -n } else { n })
    }
}

/// The material with glColorMaterial's replacement applied.
fn material_for(base: &Material, cm: Option<ColorMaterial>, c: Rgba) -> Material {
    let mut m = *base;
    match cm {
        None => {}
        Some(ColorMaterial::Ambient) => m.ambient = c,
        Some(ColorMaterial::Diffuse) => m.diffuse = c,
        Some(ColorMaterial::Specular) => m.specular = c,
        Some(ColorMaterial::Emission) => m.emission = c,
        Some(ColorMaterial::AmbientAndDiffuse) => {
            m.ambient = c;
            m.diffuse = c;
        }
    }
    m
}

/// A primitive after assembly: vertex indices, the provoking vertex, and edge flags.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Primitive {
    Point(usize),
    /// (a, b, provoking, first segment of a strip/loop)
    Line(usize, usize, usize, bool),
    /// (vertices, provoking, boundary flags of the edges v0→v1, v1→v2, v2→v0)
    Triangle([usize; 3], usize, [bool; 3]),
}

/// Primitive assembly (OpenGL 1.5 §2.6.1) for `n` vertices with edge flags `flag(i)`.
fn assemble(
    mode: Mode,
    split: QuadSplit,
    n: usize,
    flag: impl Fn(usize) -> bool,
    out: &mut Vec<Primitive>,
) {
    use Primitive::*;
    match mode {
        Mode::Points => out.extend((0..n).map(Point)),
        Mode::Lines => out.extend((0..n / 2).map(|i| Line(2 * i, 2 * i + 1, 2 * i + 1, true))),
        Mode::LineStrip | Mode::LineLoop if n >= 2 => {
            out.extend((0..n - 1).map(|i| Line(i, i + 1, i + 1, i == 0)));
            if mode == Mode::LineLoop {
                out.push(Line(n - 1, 0, 0, false));
            }
        }
        Mode::LineStrip | Mode::LineLoop => {}
        Mode::Triangles => out.extend((0..n / 3).map(|i| {
            let v = [3 * i, 3 * i + 1, 3 * i + 2];
            Triangle(v, v[2], v.map(&flag))
        })),
        Mode::TriangleStrip => out.extend((0..n.saturating_sub(2)).map(|i| {
            let v = if i % 2 == 0 {
                [i, i + 1, i + 2]
            } else {
                [i + 1, i, i + 2]
            };
            Triangle(v, i + 2, [true; 3])
        })),
        Mode::TriangleFan => out.extend(
            (0..n.saturating_sub(2)).map(|i| Triangle([0, i + 1, i + 2], i + 2, [true; 3])),
        ),
        Mode::Quads => {
            for q in 0..n / 4 {
                let v = [4 * q, 4 * q + 1, 4 * q + 2, 4 * q + 3];
                let [a, b] = match split {
                    QuadSplit::V0V2 => [
                        Triangle([v[0], v[1], v[2]], v[3], [flag(v[0]), flag(v[1]), false]),
                        Triangle([v[0], v[2], v[3]], v[3], [false, flag(v[2]), flag(v[3])]),
                    ],
                    QuadSplit::V1V3 => [
                        Triangle([v[0], v[1], v[3]], v[3], [flag(v[0]), false, flag(v[3])]),
                        Triangle([v[1], v[2], v[3]], v[3], [flag(v[1]), flag(v[2]), false]),
                    ],
                };
                out.push(a);
                out.push(b);
            }
        }
        Mode::QuadStrip => {
            for q in 0..(n / 2).saturating_sub(1) {
                let v = [2 * q, 2 * q + 1, 2 * q + 3, 2 * q + 2];
                out.push(Triangle([v[0], v[1], v[2]], v[2], [true, true, false]));
                out.push(Triangle([v[0], v[2], v[3]], v[2], [false, true, true]));
            }
        }
        Mode::Polygon if n >= 3 => {
            for i in 1..n - 1 {
                let flags = [
                    if i == 1 { flag(0) } else { false },
                    flag(i),
                    if i == n - 2 { flag(n - 1) } else { false },
                ];
                out.push(Triangle([0, i, i + 1], 0, flags));
            }
        }
        Mode::Polygon => {}
    }
}

/// The whole per-call setup: derived state computed once.
struct Setup<'a> {
    state: &'a State,
    /// The clip volume with the user clip planes, in clip coordinates.
    volume: Volume,
    window_from_ndc: Mat4,
    ops: Ops,
    depth: bool,
    blend: bool,
    front_lighting: Option<Lighting>,
    back_lighting: Option<Lighting>,
}

/// The viewport and depth-range transform from normalized device to window coordinates.
pub fn window_from_ndc(state: &State) -> Mat4 {
    let vp = state.viewport;
    let (n, f) = (
        state.depth_range.0.clamp(0.0, 1.0),
        state.depth_range.1.clamp(0.0, 1.0),
    );
    Mat4::from_rows([
        [
            f64::from(vp.width) / 2.0,
            0.0,
            0.0,
            f64::from(vp.x) + f64::from(vp.width) / 2.0,
        ],
        [
            0.0,
            f64::from(vp.height) / 2.0,
            0.0,
            f64::from(vp.y) + f64::from(vp.height) / 2.0,
        ],
        [0.0, 0.0, (f - n) / 2.0, (n + f) / 2.0],
        [0.0, 0.0, 0.0, 1.0],
    ])
}

/// The clip volume of `state`: OpenGL's view volume and the enabled user clip planes, taken from
/// eye into clip coordinates (p_clip = P⁻ᵀ p_eye, so p_clip · c = p_eye · e). With a singular
/// projection the user planes cannot be carried over and only the view volume clips.
pub fn clip_volume(state: &State) -> Volume {
    let mut volume = Volume::gl();
    if !state.clip_planes.is_empty() {
        if let Some(inv_t) = state.projection.inverse().map(|m| m.transpose()) {
            volume = volume.with_planes(state.clip_planes.iter().map(|&p| inv_t * p));
        }
    }
    volume
}

/// The pixels fragments may touch, [x0, x1) × [y0, y1): a `width` × `height` window cut to
/// the scissor box when there is one (pixel ownership and the scissor test, §4.1.1–4.1.2).
pub fn writable_rect(width: i32, height: i32, scissor: Option<Rect>) -> (i32, i32, i32, i32) {
    let (mut x0, mut y0, mut x1, mut y1) = (0, 0, width, height);
    if let Some(s) = scissor {
        x0 = x0.max(s.x);
        y0 = y0.max(s.y);
        x1 = x1.min(s.x.saturating_add(s.width.max(0)));
        y1 = y1.min(s.y.saturating_add(s.height.max(0)));
    }
    (x0, y0, x1, y1)
}

/// Normals from object to eye coordinates: the inverse transpose of the modelview, then
/// GL_RESCALE_NORMAL's factor or GL_NORMALIZE.
struct NormalTransform {
    matrix: Mat4,
    rescale: f64,
    fix: NormalFix,
}

impl NormalTransform {
    fn new(state: &State) -> NormalTransform {
        let m = state.modelview;
        let matrix = m
            .inverse()
            .map(|i| i.transpose())
            .unwrap_or(Mat4::identity());
        let rescale = match state.normal_fix {
            NormalFix::Rescale => m.inverse().map(|inv| {
                let r = vec3(inv.get(2, 0), inv.get(2, 1), inv.get(2, 2)).length();
                if r > 0.0 {
                    1.0 / r
                } else {
                    1.0
                }
            }),
            _ => None,
        }
        .unwrap_or(1.0);
        NormalTransform {
            matrix,
            rescale,
            fix: state.normal_fix,
        }
    }

    fn apply(&self, n: Vec3) -> Vec3 {
        let n = self.matrix.transform_direction(n);
        match self.fix {
            NormalFix::None => n,
            NormalFix::Rescale => n * self.rescale,
            NormalFix::Normalize => n.normalized().unwrap_or(n),
        }
    }
}

/// The colour glRasterPos gives the raster position (OpenGL 1.5 §2.13): the current colour,
/// or with lighting on, the front colour the lighting equation gives a vertex at `p` with
/// `normal` and `color` (glColorMaterial included).
pub fn raster_color(state: &State, p: Vec4, normal: Vec3, color: Rgba) -> Rgba {
    let Some(l) = state.lighting.as_ref() else {
        return color;
    };
    let eye4 = state.modelview * p;
    let eye = eye4.project().unwrap_or(eye4.xyz());
    let material = material_for(&l.front, l.color_material_for(false), color);
    Lighting::new(&material, &l.lights, &l.model)
        .shade(eye, NormalTransform::new(state).apply(normal))
}

/// glRasterPos (OpenGL 1.5 §2.13): `p` in object coordinates through the modelview and
/// projection matrices; the window position (x, y, depth) when the point is inside the clip
/// volume and on the kept side of every enabled user clip plane, `None` (the raster position
/// invalid) otherwise. The fourth value is the raster distance, |z_eye| as for vertices: the
/// fog coordinate of glBitmap's and glDrawPixels' fragments.
pub fn raster_position(state: &State, p: Vec4) -> Option<(f64, f64, f64, f64)> {
    let eye4 = state.modelview * p;
    let distance = eye4.project().unwrap_or(eye4.xyz()).z.abs();
    let c = state.projection * eye4;
    let inside = c.w > 0.0
        && [c.x, c.y, c.z].iter().all(|v| v.abs() <= c.w)
        && state.clip_planes.iter().all(|p| p.dot(eye4) >= 0.0);
    if !inside {
        return None;
    }
    let win = window_from_ndc(state).transform_point(c.project()?)?;
    [win.x, win.y, win.z]
        .iter()
        .all(|v| v.is_finite())
        .then_some((win.x, win.y, win.z, distance))
}

/// Fragments made outside primitive assembly (glBitmap, glDrawPixels: window (x, y), depth,
/// colour) through the per-fragment operations of `state`: the window and scissor box, the
/// depth test, blending.
pub fn draw_fragments(
    fb: &mut Framebuffer,
    state: &State,
    fragments: impl IntoIterator<Item = (i32, i32, f32, Rgba)>,
) {
    let (w, h) = (fb.width() as i32, fb.height() as i32);
    let (x0, y0, x1, y1) = writable_rect(w, h, state.scissor);
    let (ops, depth, blend) = Ops::from_state(state, !fb.stencil.is_empty());
    let Framebuffer {
        color,
        depth: depth_buf,
        stencil,
    } = fb;
    let mut target = Target {
        color: color.pixels_mut(),
        depth: depth_buf,
        stencil,
        width: w as usize,
        row0: 0,
        x0,
        x1,
        y0,
        y1,
        stipple: None,
    };
    for (x, y, z, c) in fragments {
        if !target.owns(x, y) {
            continue;
        }
        let z = z.clamp(0.0, 1.0);
        match (depth, blend) {
            (false, false) => target.fragment::<false, false>(&ops, x, y, z, c),
            (true, false) => target.fragment::<true, false>(&ops, x, y, z, c),
            (false, true) => target.fragment::<false, true>(&ops, x, y, z, c),
            (true, true) => target.fragment::<true, true>(&ops, x, y, z, c),
        }
    }
}

/// Draws `vertices` as `mode` into `fb` under `state`, on [`threads`] threads.
pub fn draw(fb: &mut Framebuffer, state: &State, mode: Mode, vertices: &[Vertex]) {
    draw_with_threads(fb, state, mode, vertices, threads());
}

/// [`draw`] split into bands for `threads` threads (1: serial). The result is byte-identical
/// for every thread count.
pub fn draw_with_threads(
    fb: &mut Framebuffer,
    state: &State,
    mode: Mode,
    vertices: &[Vertex],
    threads: usize,
) {
    let vp = state.viewport;
    if vp.width <= 0 || vp.height <= 0 || vertices.is_empty() {
        return;
    }
    let window_from_ndc = window_from_ndc(state);
    let (ops, depth, blend) = Ops::from_state(state, !fb.stencil.is_empty());
    let lit = state.lighting.as_ref();
    let light_for = |m: &Material| lit.map(|l| Lighting::new(m, &l.lights, &l.model));
    let setup = Setup {
        state,
        volume: clip_volume(state),
        window_from_ndc,
        ops,
        depth,
        blend,
        front_lighting: lit.and_then(|l| light_for(&l.front)),
        back_lighting: lit.and_then(|l| light_for(&l.back)),
    };
    SCRATCH.with_borrow_mut(|scratch| {
        draw_scratch(fb, state, mode, vertices, threads, &setup, scratch)
    });
}

/// One band of rows for the rasterizer: its index and its colour, depth and stencil rows.
type Band<'a> = (
    usize,
    ((&'a mut [crate::color::Rgba8], &'a mut [f32]), &'a mut [u8]),
);

/// From how many vertices vertex processing is split across threads.
const PARALLEL_VERTICES: usize = 4096;

/// Buffers reused from call to call (one set per thread), so a frame allocates nothing once
/// the buffers have grown to its size.
#[derive(Default)]
struct Scratch {
    processed: Vec<ClipVertex<Attrs>>,
    primitives: Vec<Primitive>,
    /// The prepared items, in primitive order, in one or more consecutive chunks (one per
    /// thread that prepared them).
    chunks: Vec<Chunk>,
}

/// A run of prepared items and, per band of rows, which of them reach it (in order).
#[derive(Default)]
struct Chunk {
    items: Vec<Item>,
    bins: Vec<Vec<u32>>,
}

/// How the framebuffer's rows are cut into bands.
struct Banding {
    rows: usize,
    count: usize,
    y0: i32,
    y1: i32,
    h: i32,
}

impl Chunk {
    /// Bins the items by the bands their rows reach (one band holds them all).
    fn bin(&mut self, state: &State, b: &Banding) {
        self.bins.resize_with(b.count, Vec::new);
        self.bins.truncate(b.count);
        for bin in self.bins.iter_mut() {
            bin.clear();
        }
        if b.count == 1 {
            self.bins[0].extend(0..self.items.len() as u32);
            return;
        }
        for (k, item) in self.items.iter().enumerate() {
            let (lo, hi) = item.rows(state);
            if hi < f64::from(b.y0) || lo >= f64::from(b.y1) {
                continue;
            }
            let first = (lo.max(0.0) as usize / b.rows).min(b.count - 1);
            let last = (hi.clamp(0.0, f64::from(b.h - 1)) as usize / b.rows).min(b.count - 1);
            for bin in &mut self.bins[first..=last] {
                bin.push(k as u32);
            }
        }
    }
}

thread_local! {
    static SCRATCH: std::cell::RefCell<Scratch> = std::cell::RefCell::new(Scratch::default());
}

fn draw_scratch(
    fb: &mut Framebuffer,
    state: &State,
    mode: Mode,
    vertices: &[Vertex],
    threads: usize,
    setup: &Setup,
    scratch: &mut Scratch,
) {
    let lit = state.lighting.as_ref();
    let uses_color_material = lit.is_some_and(|l| l.color_material.is_some());
    let Scratch {
        processed,
        primitives,
        chunks,
    } = scratch;
    // 1. Vertex processing.
    let eye_from_object = state.modelview;
    let normals = NormalTransform::new(state);
    let process = |v: &Vertex| {
        let eye4 = eye_from_object * v.position;
        let clip = state.projection * eye4;
        let eye = eye4.project().unwrap_or(eye4.xyz());
        let normal = normals.apply(v.normal);
        let (front, back) = match (lit, state.shading) {
            (Some(l), Shading::Flat | Shading::Gouraud) => {
                // With glColorMaterial the material follows the vertex colour; otherwise the
                // lighting prepared once serves every vertex.
                let per_vertex;
                let (fl, bl) = if uses_color_material {
                    per_vertex = (
                        Lighting::new(
                            &material_for(&l.front, l.color_material_for(false), v.color),
                            &l.lights,
                            &l.model,
                        ),
                        Lighting::new(
                            &material_for(&l.back, l.color_material_for(true), v.color),
                            &l.lights,
                            &l.model,
                        ),
                    );
                    (&per_vertex.0, &per_vertex.1)
                } else {
                    (
                        setup.front_lighting.as_ref().unwrap(),
                        setup.back_lighting.as_ref().unwrap(),
                    )
                };
                let front = fl.shade(eye, normal);
                let back = if l.model.two_side {
                    bl.shade(eye, -normal)
                } else {
                    front
                };
                (front, back)
            }
            _ => (v.color, v.color),
        };
        ClipVertex {
            position: clip,
            attributes: pack(front, back, eye, normal),
        }
    };
    // Vertices are independent: with more than one thread, chunks of them are processed in
    // parallel straight into place (the buffer keeps its length from frame to frame, so it is
    // only filled once).
    let parallel = cfg!(feature = "parallel") && threads > 1 && vertices.len() >= PARALLEL_VERTICES;
    #[cfg(feature = "parallel")]
    if parallel {
        use rayon::prelude::*;
        if processed.len() != vertices.len() {
            processed.resize(vertices.len(), process(&vertices[0]));
        }
        let chunk = vertices.len().div_ceil(threads * 4);
        pool().install(|| {
            processed
                .par_chunks_mut(chunk)
                .zip(vertices.par_chunks(chunk))
                .for_each(|(out, vs)| {
                    for (o, v) in out.iter_mut().zip(vs) {
                        *o = process(v);
                    }
                })
        });
    }
    if !parallel {
        processed.clear();
        processed.extend(vertices.iter().map(process));
    }
    // 2. Assembly.
    primitives.clear();
    assemble(
        mode,
        state.quad_split,
        vertices.len(),
        |i| vertices[i].edge_flag,
        primitives,
    );
    // 3–5: clipping, window coordinates, facing, culling: everything up to rasterization,
    // once, in primitive order.
    // The rectangle fragments may touch: the framebuffer cut to the scissor box.
    let (w, h) = (fb.width() as i32, fb.height() as i32);
    let (x0, y0, x1, y1) = writable_rect(w, h, state.scissor);
    if x0 >= x1 || y0 >= y1 {
        return;
    }
    // 6. Rasterization, in bands of rows. Each band runs every item in order, so every pixel
    // sees the same fragments in the same order whatever the number of threads. Each chunk of
    // prepared items is binned by the bands its items' rows reach as it is prepared.
    let band_rows = if threads <= 1 {
        h.max(1) as usize
    } else {
        (h as usize / (threads * 8)).clamp(8, 64)
    };
    let banding = Banding {
        rows: band_rows,
        count: (h as usize).div_ceil(band_rows),
        y0,
        y1,
        h,
    };
    prepare_all(
        setup, processed, primitives, mode, threads, &banding, chunks,
    );
    if chunks.iter().all(|c| c.items.is_empty()) {
        return;
    }
    let Framebuffer {
        color,
        depth: depth_buf,
        stencil,
    } = fb;
    let stride = w as usize;
    let chunks = &*chunks;
    let bands = color
        .pixels_mut()
        .chunks_mut(band_rows * stride)
        .zip(depth_buf.chunks_mut(band_rows * stride))
        .zip(stencil.chunks_mut(band_rows * stride))
        .enumerate();
    let run_band = |(k, ((color, depth), stencil)): Band| {
        let row0 = (k * band_rows) as i32;
        let rows = (color.len() / stride) as i32;
        let mut target = Target {
            color,
            depth,
            stencil,
            width: stride,
            row0,
            x0,
            x1,
            y0: y0.max(row0),
            y1: y1.min(row0 + rows),
            stipple: state.polygon_stipple,
        };
        if target.y0 < target.y1 {
            // The band's items, chunk by chunk.
            let items = chunks
                .iter()
                .flat_map(|c| c.bins[k].iter().map(|&i| &c.items[i as usize]));
            match (setup.depth, setup.blend) {
                (false, false) => raster::<false, false>(setup, items, &mut target),
                (true, false) => raster::<true, false>(setup, items, &mut target),
                (false, true) => raster::<false, true>(setup, items, &mut target),
                (true, true) => raster::<true, true>(setup, items, &mut target),
            }
        }
    };
    #[cfg(feature = "parallel")]
    if threads > 1 {
        use rayon::prelude::*;
        let bands: Vec<_> = bands.collect();
        pool().install(|| bands.into_par_iter().for_each(run_band));
        return;
    }
    bands.for_each(run_band);
}

/// The number of rendering threads: `GRAFIKA_THREADS` if it is a positive number, otherwise
/// all cores (1 without the `parallel` feature).
pub fn threads() -> usize {
    static THREADS: std::sync::OnceLock<usize> = std::sync::OnceLock::new();
    *THREADS.get_or_init(|| {
        if !cfg!(feature = "parallel") {
            return 1;
        }
        std::env::var("GRAFIKA_THREADS")
            .ok()
            .and_then(|v| v.trim().parse::<usize>().ok())
            .filter(|&n| n >= 1)
            .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
    })
}

#[cfg(feature = "parallel")]
fn pool() -> &'static rayon::ThreadPool {
    static POOL: std::sync::OnceLock<rayon::ThreadPool> = std::sync::OnceLock::new();
    POOL.get_or_init(|| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads())
            .build()
            .expect("a thread pool")
    })
}

/// What a triangle's fragments are coloured by.
#[derive(Clone, Copy, Debug)]
enum ShadeKind {
    Flat(Rgba),
    Gouraud([Rgba; 3]),
    /// The corners' eye positions and normals, kept in single precision (as the attributes
    /// are) so that an item stays small.
    Phong {
        eye: [[f32; 3]; 3],
        normal: [[f32; 3]; 3],
        back: bool,
    },
}

/// A primitive ready to rasterize: in window coordinates, culled, its shading decided.
#[derive(Clone, Copy, Debug)]
enum Item {
    Triangle([WindowVertex; 3], ShadeKind),
    Line {
        a: LinePoint,
        b: LinePoint,
        flat: Option<Rgba>,
        counter: u64,
    },
    Point(LinePoint),
}

impl Item {
    /// The window rows (as a y range, inclusive) the item can touch.
    fn rows(&self, st: &State) -> (f64, f64) {
        let (lo, hi) = match self {
            Item::Triangle(v, _) => (
                v.iter().map(|p| p.y).fold(f64::INFINITY, f64::min),
                v.iter().map(|p| p.y).fold(f64::NEG_INFINITY, f64::max),
            ),
            Item::Line { a, b, .. } => (a.y.min(b.y), a.y.max(b.y)),
            Item::Point(p) => (p.y, p.y),
        };
        let pad = 2.0 + f64::from(st.line_width.max(st.point_size));
        (lo - pad, hi + pad)
    }
}

impl Setup<'_> {
    fn to_window(&self, v: &ClipVertex<Attrs>) -> Option<WindowVertex> {
        let c = v.position;
        if c.w <= 0.0 {
            return None;
        }
        let ndc = c.project()?;
        let win = self.window_from_ndc.transform_point(ndc)?;
        Some(WindowVertex {
            x: win.x,
            y: win.y,
            z: win.z,
            inv_w: 1.0 / c.w,
            fog: fog_coordinate(&v.attributes),
        })
    }

    fn line_point(&self, v: &ClipVertex<Attrs>, back: bool) -> Option<LinePoint> {
        let w = self.to_window(v)?;
        Some(LinePoint {
            x: w.x,
            y: w.y,
            z: w.z,
            color: color_of(&v.attributes, back),
            fog: w.fog,
            inv_w: w.inv_w,
        })
    }

    /// The clipped segment as a line item, its depth moved by `z_offset` (a polygon's edge
    /// under glPolygonOffset), its stipple counter advanced past its fragments.
    fn line_item(
        &self,
        a: &ClipVertex<Attrs>,
        b: &ClipVertex<Attrs>,
        flat: Option<Rgba>,
        back: bool,
        z_offset: f64,
        counter: &mut u64,
    ) -> Option<Item> {
        let (p, q) = self.volume.clip_line(a, b)?;
        let (mut p, mut q) = (self.line_point(&p, back)?, self.line_point(&q, back)?);
        p.z += z_offset;
        q.z += z_offset;
        let start = *counter;
        if self.state.line_stipple.is_some() {
            // Only a stipple reads the counter: skip the count otherwise.
            *counter += line::fragment_count(&p, &q, self.state.line_width);
        }
        Some(Item::Line {
            a: p,
            b: q,
            flat,
            counter: start,
        })
    }
}

/// The fog coordinate of a vertex: |z_eye| (Mesa's default, GL_EYE_PLANE_ABSOLUTE_NV).
fn fog_coordinate(a: &Attrs) -> f32 {
    a[10].abs()
}

/// The most chunks [`prepare_all`] splits the primitives into.
const MAX_CHUNKS: usize = 16;

/// Prepares every primitive into `items`: one chunk, or with several threads and many
/// primitives of a mode without lines (whose stipple counter runs from primitive to
/// primitive), consecutive chunks prepared in parallel.
fn prepare_all(
    s: &Setup,
    verts: &[ClipVertex<Attrs>],
    prims: &[Primitive],
    mode: Mode,
    threads: usize,
    banding: &Banding,
    chunks: &mut Vec<Chunk>,
) {
    let lines = matches!(mode, Mode::Lines | Mode::LineStrip | Mode::LineLoop);
    let parallel =
        cfg!(feature = "parallel") && threads > 1 && !lines && prims.len() >= PARALLEL_PRIMITIVES;
    let wanted = if parallel {
        (threads * 2).min(MAX_CHUNKS)
    } else {
        1
    };
    let per_chunk = prims.len().div_ceil(wanted).max(1);
    let n = prims.len().div_ceil(per_chunk).max(1);
    chunks.resize_with(n, Chunk::default);
    chunks.truncate(n);
    let state = s.state;
    let run = |chunk: &mut Chunk, p: &[Primitive]| {
        chunk.items.clear();
        prepare(s, verts, p, &mut chunk.items);
        chunk.bin(state, banding);
    };
    #[cfg(feature = "parallel")]
    if n > 1 {
        use rayon::prelude::*;
        pool().install(|| {
            chunks
                .par_iter_mut()
                .zip(prims.par_chunks(per_chunk))
                .for_each(|(c, p)| run(c, p))
        });
        return;
    }
    run(&mut chunks[0], prims);
}

/// From how many primitives preparation is split across threads.
const PARALLEL_PRIMITIVES: usize = 2048;

fn prepare(s: &Setup, verts: &[ClipVertex<Attrs>], prims: &[Primitive], items: &mut Vec<Item>) {
    let state = s.state;
    let volume = &s.volume;
    let flat = state.shading == Shading::Flat;
    let two_side = state.lighting.as_ref().is_some_and(|l| l.model.two_side);
    let mut counter = 0u64;
    let mut polygon: Vec<ClipVertex<Attrs>> = Vec::with_capacity(12);
    let mut win: Vec<WindowVertex> = Vec::with_capacity(12);
    for &prim in prims {
        match prim {
            Primitive::Point(i) => {
                if volume.contains(verts[i].position) {
                    items.extend(s.line_point(&verts[i], false).map(Item::Point));
                }
            }
            Primitive::Line(a, b, provoking, first) => {
                if first {
                    counter = 0;
                }
                let flat = flat.then(|| color_of(&verts[provoking].attributes, false));
                items.extend(s.line_item(&verts[a], &verts[b], flat, false, 0.0, &mut counter));
            }
            Primitive::Triangle(v, provoking, flags) => {
                // Most triangles need no clipping: use their vertices where they are.
                let inside = v.iter().all(|&i| volume.contains(verts[i].position));
                let unclipped = v.map(|i| &verts[i]);
                let clipped: Vec<&ClipVertex<Attrs>>;
                let corners: &[&ClipVertex<Attrs>] = if inside {
                    &unclipped
                } else {
                    polygon.clear();
                    polygon.extend(v.iter().map(|&i| verts[i].clone()));
                    polygon = volume.clip_polygon(&polygon);
                    if polygon.len() < 3 {
                        continue;
                    }
                    clipped = polygon.iter().collect();
                    &clipped
                };
                win.clear();
                for c in corners {
                    match s.to_window(c) {
                        Some(w) => win.push(w),
                        None => break,
                    }
                }
                if win.len() != corners.len() {
                    continue;
                }
                // 5. Facing: the winding of the (clipped) polygon in window coordinates.
                let area: f64 = (1..win.len() - 1)
                    .map(|k| triangle::signed_area(&[win[0], win[k], win[k + 1]]))
                    .sum();
                if area == 0.0 || !area.is_finite() {
                    continue;
                }
                let front = (area > 0.0) == (state.front_face == Winding::CounterClockwise);
                match state.cull {
                    Some(Face::FrontAndBack) => continue,
                    Some(Face::Front) if front => continue,
                    Some(Face::Back) if !front => continue,
                    _ => {}
                }
                let back = !front && two_side;
                let provoking_color = color_of(&verts[provoking].attributes, back);
                let polygon_mode = state.polygon_mode[usize::from(!front)];
                // glPolygonOffset: the polygon's depth slope, from its first corners (the
                // polygon is planar).
                let z_offset = |v: &[WindowVertex; 3]| {
                    state.polygon_offset.map_or(0.0, |o| {
                        let (dx, dy) = triangle::depth_slopes(v);
                        o.offset(polygon_mode, dx, dy)
                    })
                };
                let edge_offset = z_offset(&[win[0], win[1], win[2]]);
                match polygon_mode {
                    PolygonMode::Fill => {
                        for k in 1..corners.len() - 1 {
                            let at = [
                                &corners[0].attributes,
                                &corners[k].attributes,
                                &corners[k + 1].attributes,
                            ];
                            let shade = match (state.shading, &s.front_lighting) {
                                (Shading::Phong, Some(_)) => ShadeKind::Phong {
                                    eye: at.map(|a| [a[8], a[9], a[10]]),
                                    normal: at.map(|a| [a[11], a[12], a[13]]),
                                    back,
                                },
                                (Shading::Flat, _) => ShadeKind::Flat(provoking_color),
                                _ => ShadeKind::Gouraud(at.map(|a| color_of(a, back))),
                            };
                            let mut tri = [win[0], win[k], win[k + 1]];
                            let dz = z_offset(&tri);
                            if dz != 0.0 {
                                for p in &mut tri {
                                    p.z += dz;
                                }
                            }
                            items.push(Item::Triangle(tri, shade));
                        }
                    }
                    PolygonMode::Line => {
                        // The original triangle's boundary edges, each clipped as a line.
                        for e in 0..3 {
                            if flags[e] {
                                let mut c = 0;
                                items.extend(s.line_item(
                                    &verts[v[e]],
                                    &verts[v[(e + 1) % 3]],
                                    flat.then_some(provoking_color),
                                    back,
                                    edge_offset,
                                    &mut c,
                                ));
                            }
                        }
                    }
                    PolygonMode::Point => {
                        for (e, &i) in v.iter().enumerate() {
                            if flags[e] && volume.contains(verts[i].position) {
                                items.extend(s.line_point(&verts[i], back).map(|mut p| {
                                    p.z += edge_offset;
                                    Item::Point(p)
                                }));
                            }
                        }
                    }
                }
            }
        }
    }
}

fn raster<'a, const DEPTH: bool, const BLEND: bool>(
    s: &Setup,
    items: impl Iterator<Item = &'a Item>,
    target: &mut Target,
) {
    let st = s.state;
    // A triangle's shade, with fog when it is on.
    fn fill<S: Shade, const DEPTH: bool, const BLEND: bool>(
        v: [WindowVertex; 3],
        shade: &S,
        ops: &Ops,
        target: &mut Target,
    ) {
        match &ops.fog {
            None => triangle::rasterize::<_, DEPTH, BLEND>(v, shade, ops, target),
            Some(fog) => {
                let fogged = Fogged {
                    inner: shade,
                    coord: v.map(|p| p.fog),
                    fog,
                };
                triangle::rasterize::<_, DEPTH, BLEND>(v, &fogged, ops, target)
            }
        }
    }
    for item in items {
        match *item {
            Item::Triangle(v, ShadeKind::Flat(c)) => {
                fill::<_, DEPTH, BLEND>(v, &Flat(c), &s.ops, target)
            }
            Item::Triangle(v, ShadeKind::Gouraud(c)) => {
                fill::<_, DEPTH, BLEND>(v, &Gouraud::new(c), &s.ops, target)
            }
            Item::Triangle(v, ShadeKind::Phong { eye, normal, back }) => {
                let lighting = if back {
                    s.back_lighting.as_ref()
                } else {
                    s.front_lighting.as_ref()
                };
                if let Some(lighting) = lighting {
                    let v3 = |p: [f32; 3]| vec3(p[0].into(), p[1].into(), p[2].into());
                    let ph = Phong {
                        lighting,
                        eye: eye.map(v3),
                        normal: normal.map(v3),
                        flip: back,
                    };
                    fill::<_, DEPTH, BLEND>(v, &ph, &s.ops, target);
                }
            }
            Item::Line {
                a,
                b,
                flat,
                counter,
            } => {
                let mut c = counter;
                line::line::<DEPTH, BLEND>(
                    a,
                    b,
                    flat,
                    st.line_width,
                    st.line_smooth,
                    st.line_stipple,
                    &mut c,
                    &s.ops,
                    target,
                );
            }
            Item::Point(p) => {
                line::point::<DEPTH, BLEND>(p, st.point_size, st.point_smooth, &s.ops, target)
            }
        }
    }
}

#[cfg(test)]
mod tests {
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
    fn assembly_follows_the_specification() {
        let mut out = Vec::new();
        assemble(Mode::TriangleStrip, QuadSplit::V0V2, 5, |_| true, &mut out);
        assert_eq!(
            out,
            [
                Primitive::Triangle([0, 1, 2], 2, [true; 3]),
                Primitive::Triangle([2, 1, 3], 3, [true; 3]),
                Primitive::Triangle([2, 3, 4], 4, [true; 3])
            ]
        );
        out.clear();
        assemble(Mode::Polygon, QuadSplit::V0V2, 5, |_| true, &mut out);
        assert!(out
            .iter()
            .all(|p| matches!(p, Primitive::Triangle(_, 0, _))));
        assert_eq!(out.len(), 3);
        out.clear();
        assemble(Mode::LineLoop, QuadSplit::V0V2, 3, |_| true, &mut out);
        assert_eq!(out.last(), Some(&Primitive::Line(2, 0, 0, false)));
        out.clear();
        assemble(Mode::QuadStrip, QuadSplit::V0V2, 6, |_| true, &mut out);
        assert_eq!(out.len(), 4);
        out.clear();
        assemble(Mode::Triangles, QuadSplit::V0V2, 2, |_| true, &mut out);
        assert!(out.is_empty());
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
}
