//! The 3D rendering pipeline (slides 209–238, 320–378; OpenGL 1.5 §2.10–2.14, §3.3–3.5, §4.1).
//!
//! [`draw`] takes object-space vertices through the fixed-function stages, one file each:
//!
//! 1. vertex processing (`vertex.rs`) — eye and clip coordinates, normals, lighting per vertex
//!    (four vertices at a time in `lanes.rs` for untextured draws unlit or lit by directional
//!    lights);
//! 2. primitive assembly (`assembly.rs`) — the ten modes into points, lines and triangles with
//!    provoking vertices and edge flags;
//! 3. clipping, 4. the perspective divide and viewport, 5. facing, culling and polygon mode
//!    (`setup.rs`), each chunk of prepared items binned into bands of rows (`bins.rs`);
//! 6. rasterization (`rasterize.rs`: triangles by edge functions in `triangle.rs`, lines and
//!    points in `line.rs`) and the per-fragment operations (`fragment.rs`).
//!
//! What follows from the [`State`] alone is computed once, as its [`Derived`] state; the GL
//! layer keeps that until the state changes, and [`draw`] makes one per call. The fragment path
//! (depth test on or off, the general path or not, and the shader: flat, Gouraud or Phong) is
//! monomorphized; nothing is allocated per triangle, and the buffers of a draw are reused from
//! call to call. With several threads, vertex processing and set-up run in chunks and the
//! bands in parallel; the output is byte-identical for every thread count.

mod assembly;
mod attributes;
mod bins;
mod feedback;
mod fragment;
pub mod framebuffer;
mod lanes;
mod line;
mod rasterize;
mod setup;
pub mod state;
mod texturing;
mod triangle;
mod vertex;

pub use feedback::{feedback, FeedbackPrimitive, FeedbackVertex};
pub use framebuffer::Framebuffer;
pub use setup::{clip_volume, window_from_ndc, writable_rect, Derived};
pub use state::{
    BlendEquation, BlendFactor, ColorMaterial, Compare, Face, Fog, FogMode, LightingState, LogicOp,
    Mode, NormalFix, PolygonMode, PolygonOffset, QuadSplit, Rect, Shading, State, Stencil,
    StencilOp, Winding, DEPTH_RESOLUTION,
};
pub use texturing::{
    raster_texturing, TexEnv, TexGen, TextureUnit, DEFAULT_TEX_COORD, MAX_TEXTURE_UNITS,
};
pub use triangle::SUBPIXEL_BITS;
pub use vertex::{raster_color, raster_position, tex_coords};

use crate::clip::homogeneous::ClipVertex;
use crate::light::Rgba;
use crate::math::{vec3, Vec3, Vec4};
use attributes::Attrs;
use bins::{Banding, Chunk};
use fragment::{Ops, Target};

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
    /// The texture coordinates (s, t, r, q) of each texture unit.
    pub tex: [[f32; 4]; MAX_TEXTURE_UNITS],
}

impl Vertex {
    /// A white vertex at (x, y, z, 1) with normal (0, 0, 1).
    pub fn at(x: f64, y: f64, z: f64) -> Vertex {
        Vertex {
            position: crate::math::vec4(x, y, z, 1.0),
            color: [1.0; 4],
            normal: vec3(0.0, 0.0, 1.0),
            edge_flag: true,
            tex: [DEFAULT_TEX_COORD; MAX_TEXTURE_UNITS],
        }
    }

    /// The same vertex with another colour.
    pub fn with_color(mut self, c: Rgba) -> Vertex {
        self.color = c;
        self
    }

    /// The same vertex with texture coordinates (s, t, 0, 1) for unit 0.
    pub fn with_tex_coord(mut self, s: f32, t: f32) -> Vertex {
        self.tex[0] = [s, t, 0.0, 1.0];
        self
    }

    /// The same vertex with another normal.
    pub fn with_normal(mut self, n: Vec3) -> Vertex {
        self.normal = n;
        self
    }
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
    let derived = Derived::new(state.clone(), !fb.stencil.is_empty());
    draw_derived(fb, &derived, mode, vertices, threads);
}

/// Draws `vertices` as `mode` into `fb` with state derived beforehand (for a framebuffer with
/// a stencil buffer exactly when `fb` has one), on `threads` threads.
pub fn draw_derived(
    fb: &mut Framebuffer,
    derived: &Derived,
    mode: Mode,
    vertices: &[Vertex],
    threads: usize,
) {
    draw_derived_lit(fb, derived, &[], mode, vertices, threads);
}

/// [`draw_derived`] for a primitive whose vertices are lit under different states (glMaterial
/// between glBegin and glEnd): vertex `i` is processed under the last of `lit` that starts at
/// or before it (`derived` before the first); everything after vertex processing (assembly,
/// clipping, rasterization, fragments) under `derived`.
pub fn draw_derived_lit(
    fb: &mut Framebuffer,
    derived: &Derived,
    lit: &[(usize, Derived)],
    mode: Mode,
    vertices: &[Vertex],
    threads: usize,
) {
    draw_source(fb, derived, lit, mode, vertices, threads);
}

/// Where vertex processing reads the application's vertices: a slice of them, or a source
/// that makes each as it is asked for (a glDrawArrays from float arrays: its vertices are
/// never written out and read back, which for a large draw is most of the memory traffic).
pub(crate) trait VertexSource: Sync {
    /// How many vertices there are.
    fn count(&self) -> usize;
    /// Vertex `i` (below [`VertexSource::count`]).
    fn vertex(&self, i: usize) -> Vertex;
    /// Vertex `i`'s edge flag.
    fn edge_flag(&self, i: usize) -> bool {
        self.vertex(i).edge_flag
    }
}

impl VertexSource for [Vertex] {
    fn count(&self) -> usize {
        self.len()
    }
    #[inline(always)]
    fn vertex(&self, i: usize) -> Vertex {
        self[i]
    }
    fn edge_flag(&self, i: usize) -> bool {
        self[i].edge_flag
    }
}

/// Vertices `start..start + count` of another source.
struct Run<'a, V: ?Sized> {
    source: &'a V,
    start: usize,
    count: usize,
}

impl<V: VertexSource + ?Sized> VertexSource for Run<'_, V> {
    fn count(&self) -> usize {
        self.count
    }
    #[inline(always)]
    fn vertex(&self, i: usize) -> Vertex {
        self.source.vertex(self.start + i)
    }
}

/// [`draw_derived_lit`] of the vertices of any source.
pub(crate) fn draw_source<V: VertexSource + ?Sized>(
    fb: &mut Framebuffer,
    derived: &Derived,
    lit: &[(usize, Derived)],
    mode: Mode,
    vertices: &V,
    threads: usize,
) {
    draw_sequence(fb, derived, lit, mode, vertices, None, threads);
}

/// [`draw_derived`] of the vertex sequence `indices` of `vertices`: the i-th vertex of the
/// primitives is `vertices[indices[i]]`, and each distinct vertex is processed once (a display
/// list's primitive whose vertices repeat — a mesh's shared corners — is drawn so). The same
/// pictures as drawing the sequence itself: processing a vertex depends only on the vertex and
/// the state. An index beyond `vertices` draws nothing.
pub(crate) fn draw_indexed(
    fb: &mut Framebuffer,
    derived: &Derived,
    mode: Mode,
    vertices: &[Vertex],
    indices: &[u32],
    threads: usize,
) {
    if indices.iter().any(|&i| i as usize >= vertices.len()) {
        return;
    }
    draw_sequence(fb, derived, &[], mode, vertices, Some(indices), threads);
}

/// [`draw_source`] through an optional index sequence (see [`draw_indexed`]).
fn draw_sequence<V: VertexSource + ?Sized>(
    fb: &mut Framebuffer,
    derived: &Derived,
    lit: &[(usize, Derived)],
    mode: Mode,
    vertices: &V,
    indices: Option<&[u32]>,
    threads: usize,
) {
    let vp = derived.state.viewport;
    if vp.width <= 0 || vp.height <= 0 || vertices.count() == 0 {
        return;
    }
    SCRATCH.with_borrow_mut(|scratch| {
        if derived.units.is_empty() && !derived.secondary {
            let scratch = &mut scratch.plain;
            draw_scratch(fb, derived, lit, mode, vertices, indices, threads, scratch)
        } else {
            let scratch = &mut scratch.textured;
            draw_scratch(fb, derived, lit, mode, vertices, indices, threads, scratch)
        }
    });
}

/// The window depths the primitives `vertices` make as `mode` reach, after clipping and
/// culling, as (min, max); `None` when no primitive survives (OpenGL 1.3 §5.2: selection's
/// hits). Nothing is drawn.
pub fn depth_extent(derived: &Derived, mode: Mode, vertices: &[Vertex]) -> Option<(f64, f64)> {
    let vp = derived.state.viewport;
    if vp.width <= 0 || vp.height <= 0 || vertices.is_empty() {
        return None;
    }
    SCRATCH.with_borrow_mut(|scratch| {
        if derived.units.is_empty() && !derived.secondary {
            extent_scratch(derived, mode, vertices, &mut scratch.plain)
        } else {
            extent_scratch(derived, mode, vertices, &mut scratch.textured)
        }
    })
}

fn extent_scratch<const N: usize>(
    setup: &Derived,
    mode: Mode,
    vertices: &[Vertex],
    scratch: &mut Scratch<N>,
) -> Option<(f64, f64)> {
    let Scratch {
        processed,
        primitives,
        chunks,
        ..
    } = scratch;
    vertex::process_vertices(setup, vertices, 1, processed);
    primitives.clear();
    assembly::assemble(
        mode,
        setup.state.quad_split,
        vertices.len(),
        |i| vertices[i].edge_flag,
        primitives,
    );
    let banding = Banding {
        rows: 1,
        count: 1,
        y0: 0,
        y1: 1,
        h: 1,
    };
    setup::prepare_all(setup, processed, &[], primitives, mode, 1, &banding, chunks);
    let mut extent: Option<(f64, f64)> = None;
    let mut take = |z: f64| {
        let z = z.clamp(0.0, 1.0);
        extent = Some(extent.map_or((z, z), |(lo, hi)| (lo.min(z), hi.max(z))));
    };
    for item in chunks.iter().flat_map(|c| &c.items) {
        match item {
            setup::Item::Triangle(v, ..) => v.iter().for_each(|p| take(p.z)),
            setup::Item::Line { a, b, .. } => {
                take(a.z);
                take(b.z);
            }
            setup::Item::Point(p, _) => take(p.z),
        }
    }
    extent
}

/// One band of rows for the rasterizer: its index and its colour, depth and stencil rows.
type Band<'a> = (
    usize,
    ((&'a mut [crate::color::Rgba8], &'a mut [f32]), &'a mut [u8]),
);

/// From how many vertices the corners are computed in parallel.
const PARALLEL_CORNERS: usize = 4096;

/// Buffers reused from call to call (one set per thread), so a frame allocates nothing once
/// the buffers have grown to its size.
struct Scratch<const N: usize> {
    processed: Vec<ClipVertex<Attrs<N>>>,
    /// Each processed vertex's clip test and window position, for draws that share them.
    corners: Vec<setup::Corner>,
    primitives: Vec<assembly::Primitive>,
    /// The prepared items, in primitive order, in one or more consecutive chunks (one per
    /// thread that prepared them).
    chunks: Vec<Chunk<N>>,
}

impl<const N: usize> Default for Scratch<N> {
    fn default() -> Self {
        Scratch {
            processed: Vec::new(),
            corners: Vec::new(),
            primitives: Vec::new(),
            chunks: Vec::new(),
        }
    }
}

/// The buffers of untextured draws and of textured ones (whose vertices and items carry the
/// coordinates of every texture unit).
#[derive(Default)]
struct Scratches {
    plain: Scratch<0>,
    textured: Scratch<{ attributes::TEXTURED_SLOTS }>,
}

thread_local! {
    static SCRATCH: std::cell::RefCell<Scratches> = std::cell::RefCell::new(Scratches::default());
}

#[allow(clippy::too_many_arguments)]
fn draw_scratch<const N: usize, V: VertexSource + ?Sized>(
    fb: &mut Framebuffer,
    setup: &Derived,
    lit: &[(usize, Derived)],
    mode: Mode,
    vertices: &V,
    indices: Option<&[u32]>,
    threads: usize,
    scratch: &mut Scratch<N>,
) {
    let state = &setup.state;
    let Scratch {
        processed,
        corners,
        primitives,
        chunks,
    } = scratch;
    // 1. Vertex processing.
    if lit.is_empty() {
        vertex::process_vertices(setup, vertices, threads, processed);
    } else {
        // Each run of vertices processed once under its own state (those before the first
        // run under `setup`).
        processed.clear();
        let mut run = Vec::new();
        let starts = std::iter::once((0, setup)).chain(lit.iter().map(|(s, d)| (*s, d)));
        let ends = lit
            .iter()
            .map(|(s, _)| *s)
            .chain(std::iter::once(vertices.count()));
        for ((start, d), end) in starts.zip(ends) {
            let end = end.min(vertices.count());
            if start < end {
                let part = Run {
                    source: vertices,
                    start,
                    count: end - start,
                };
                vertex::process_vertices(d, &part, 1, &mut run);
                processed.extend_from_slice(&run);
            }
        }
    }
    // 2. Assembly, of the sequence; through an index sequence, the primitives then name the
    // processed vertices.
    primitives.clear();
    let at = |i: usize| indices.map_or(i, |ix| ix[i] as usize);
    let n = indices.map_or(vertices.count(), <[u32]>::len);
    // Edge flags matter only to polygons drawn as lines or points: a filled draw does not
    // read them (a pass over every vertex).
    let filled = state.polygon_mode.iter().all(|&m| m == PolygonMode::Fill);
    let flag = |i: usize| filled || vertices.edge_flag(at(i));
    assembly::assemble(mode, state.quad_split, n, flag, primitives);
    if indices.is_some() {
        primitives.iter_mut().for_each(|p| p.renumber(at));
    }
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
    // Where triangles share their vertices (strips, fans, an index sequence), each vertex's
    // clip test and window position are computed once, not once per triangle that has it.
    corners.clear();
    let polygons = matches!(
        mode,
        Mode::Triangles
            | Mode::TriangleStrip
            | Mode::TriangleFan
            | Mode::Quads
            | Mode::QuadStrip
            | Mode::Polygon
    );
    if polygons && primitives.len() * 3 >= processed.len() * 2 {
        #[cfg(feature = "parallel")]
        if threads > 1 && processed.len() >= PARALLEL_CORNERS {
            use rayon::prelude::*;
            pool().install(|| corners.par_extend(processed.par_iter().map(|v| setup.corner(v))));
        }
        if corners.is_empty() {
            corners.extend(processed.iter().map(|v| setup.corner(v)));
        }
    }
    setup::prepare_all(
        setup, processed, corners, primitives, mode, threads, &banding, chunks,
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
                (false, false) => rasterize::raster::<N, false, false>(setup, items, &mut target),
                (true, false) => rasterize::raster::<N, true, false>(setup, items, &mut target),
                (false, true) => rasterize::raster::<N, false, true>(setup, items, &mut target),
                (true, true) => rasterize::raster::<N, true, true>(setup, items, &mut target),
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
pub(crate) fn pool() -> &'static rayon::ThreadPool {
    static POOL: std::sync::OnceLock<rayon::ThreadPool> = std::sync::OnceLock::new();
    POOL.get_or_init(|| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads())
            .build()
            .expect("a thread pool")
    })
}

#[cfg(test)]
mod tests;
