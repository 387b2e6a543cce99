//! Stages 3–5, set-up: homogeneous clipping ([`crate::clip::homogeneous`]) with every attribute
//! interpolated, the perspective divide and the viewport and depth-range transform, facing from
//! the window-space winding, culling, polygon mode per face and polygon offset. In: processed
//! vertices and primitives; out: [`Item`]s — triangles, lines and points in window coordinates
//! with their shading decided — in primitive order, in chunks, each binned into bands of rows
//! as it is made ([`super::bins`]). Also the derived state every draw starts from
//! ([`Derived`]) and the transforms the GL layer shares (viewport, clip volume, writable
//! rectangle).

use super::assembly::Primitive;
use super::attributes::{Attrs, SECONDARY, TEXTURED_SLOTS};
use super::bins::{Banding, Chunk};
use super::fragment::Ops;
use super::line::{self, LinePoint};
#[cfg(feature = "parallel")]
use super::pool;
use super::texturing::{active_units, ActiveUnit};
use super::triangle::{self, WindowVertex};
use super::vertex::NormalTransform;
use super::{Face, Mode, PolygonMode, Rect, Shading, State, Winding};
use crate::clip::homogeneous::{ClipVertex, Volume};
use crate::light::{Lighting, Material, Rgba};
use crate::math::{Mat4, Vec3};

/// The derived state of a [`State`]: everything a draw needs that follows from the state
/// alone — the clip volume with the user planes, the viewport transform, the fragment path,
/// the normal transform and the lighting prepared for the front and back materials — computed
/// once. [`super::draw_derived`] draws with it; the GL layer keeps one until the state changes.
#[derive(Debug)]
pub struct Derived {
    pub(super) state: State,
    /// Whether the framebuffer it was made for has a stencil buffer.
    pub(super) has_stencil: bool,
    /// The clip volume with the user clip planes, in clip coordinates.
    pub(super) volume: Volume,
    pub(super) window_from_ndc: Viewport,
    pub(super) ops: Ops,
    pub(super) depth: bool,
    pub(super) blend: bool,
    pub(super) normals: NormalTransform,
    pub(super) front_lighting: Option<Lighting>,
    pub(super) back_lighting: Option<Lighting>,
    /// The texture units the draw samples (enabled, their texture complete), in unit order;
    /// empty for an untextured draw.
    pub(super) units: Vec<ActiveUnit>,
    /// Whether a textured draw adds a secondary colour after texturing (lighting with
    /// GL_SEPARATE_SPECULAR_COLOR, Gouraud or flat shading).
    pub(super) secondary: bool,
}

impl Derived {
    /// The derived state of `state` for a framebuffer with (`has_stencil`) or without a
    /// stencil buffer.
    pub fn new(state: State, has_stencil: bool) -> Derived {
        let (ops, depth, blend) = Ops::from_state(&state, has_stencil);
        let lit = state.lighting.as_ref();
        let light_for = |m: &Material| lit.map(|l| Lighting::new(m, &l.lights, &l.model));
        let (front_lighting, back_lighting) = (
            lit.and_then(|l| light_for(&l.front)),
            lit.and_then(|l| light_for(&l.back)),
        );
        Derived {
            has_stencil,
            volume: clip_volume(&state),
            window_from_ndc: Viewport::new(&window_from_ndc(&state)),
            ops,
            depth,
            blend,
            normals: NormalTransform::new(&state),
            front_lighting,
            back_lighting,
            units: active_units(&state.texture_units),
            secondary: lit.is_some_and(|l| l.model.separate_specular)
                && state.shading != Shading::Phong,
            state,
        }
    }

    /// The state it was derived from.
    pub fn state(&self) -> &State {
        &self.state
    }

    /// Whether it was made for a framebuffer with a stencil buffer.
    pub fn has_stencil(&self) -> bool {
        self.has_stencil
    }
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

/// [`window_from_ndc`] as the scale and offset of each axis, applied to a point with two
/// operations per coordinate instead of a matrix product and a division — the same numbers bit
/// for bit: the matrix's other terms are products with 0 added to the sum (each leaves it as it
/// is, a −0 made +0 that adding the offset makes +0 anyway) and its w row gives exactly 1.
#[derive(Clone, Copy, Debug)]
pub(super) struct Viewport {
    scale: [f64; 3],
    offset: [f64; 3],
}

impl Viewport {
    /// The transform of the viewport matrix `m`.
    pub(super) fn new(m: &Mat4) -> Viewport {
        Viewport {
            scale: [m.get(0, 0), m.get(1, 1), m.get(2, 2)],
            offset: [m.get(0, 3), m.get(1, 3), m.get(2, 3)],
        }
    }

    /// The window coordinates of `ndc`; `None` where they are not finite.
    #[inline]
    pub(super) fn transform_point(&self, ndc: Vec3) -> Option<Vec3> {
        let (k, o) = (self.scale, self.offset);
        let w = crate::math::vec3(
            k[0] * ndc.x + o[0],
            k[1] * ndc.y + o[1],
            k[2] * ndc.z + o[2],
        );
        w.is_finite().then_some(w)
    }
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

/// What a triangle's fragments are coloured by.
#[derive(Clone, Copy, Debug)]
pub(super) enum ShadeKind {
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

/// A primitive ready to rasterize: in window coordinates, culled, its shading decided; a
/// triangle with its corners' texture coordinates for each of the `N` units of a textured draw.
#[derive(Clone, Copy, Debug)]
pub(super) enum Item<const N: usize> {
    Triangle([WindowVertex; 3], ShadeKind, [[[f32; 4]; 3]; N]),
    Line {
        a: LinePoint,
        b: LinePoint,
        flat: Option<Rgba>,
        counter: u64,
        /// The ends' texture coordinates (and secondary colour) of a textured draw.
        tex: [[[f32; 4]; 2]; N],
    },
    Point(LinePoint, [[f32; 4]; N]),
}

impl<const N: usize> Item<N> {
    /// The window rows (as a y range, inclusive) the item can touch.
    pub(super) fn rows(&self, st: &State) -> (f64, f64) {
        // A filled triangle's fragments are in the rows whose centres its snapped corners
        // span (half a row and 1/512 beyond its extent at most); a wide or smooth line or
        // point reaches further.
        let reach = || 2.0 + f64::from(st.line_width.max(st.point_size));
        let (lo, hi, pad) = match self {
            Item::Triangle(v, ..) => (
                v[0].y.min(v[1].y).min(v[2].y),
                v[0].y.max(v[1].y).max(v[2].y),
                1.0,
            ),
            Item::Line { a, b, .. } => (a.y.min(b.y), a.y.max(b.y), reach()),
            Item::Point(p, _) => (p.y, p.y, reach()),
        };
        (lo - pad, hi + pad)
    }
}

/// A processed vertex as set-up sees it: outside the clip volume, or inside it with its window
/// position (`None` where that is not finite). Computed once per vertex for a draw whose
/// vertices several triangles share (strips, fans, an index sequence), instead of once per
/// triangle that has it.
#[derive(Clone, Copy, Debug)]
pub(super) enum Corner {
    Outside,
    Inside(Option<WindowVertex>),
}

impl Derived {
    /// `v` as set-up sees it.
    pub(super) fn corner<const N: usize>(&self, v: &ClipVertex<Attrs<N>>) -> Corner {
        if self.volume.contains(v.position) {
            Corner::Inside(self.to_window(v))
        } else {
            Corner::Outside
        }
    }

    pub(super) fn to_window<const N: usize>(
        &self,
        v: &ClipVertex<Attrs<N>>,
    ) -> Option<WindowVertex> {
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
            fog: v.attributes.fog_coordinate(),
        })
    }

    pub(super) fn line_point<const N: usize>(
        &self,
        v: &ClipVertex<Attrs<N>>,
        back: bool,
    ) -> Option<LinePoint> {
        let w = self.to_window(v)?;
        Some(LinePoint {
            x: w.x,
            y: w.y,
            z: w.z,
            color: v.attributes.color(back),
            fog: w.fog,
            inv_w: w.inv_w,
        })
    }

    /// A textured draw's coordinate slots of a vertex: the secondary colour of the side
    /// `back` in slot [`SECONDARY`] (or `secondary`'s, the provoking vertex's under flat
    /// shading).
    fn slots<const N: usize>(
        v: &Attrs<N>,
        back: bool,
        secondary: Option<[f32; 4]>,
    ) -> [[f32; 4]; N] {
        let mut t = v.tex;
        if N >= TEXTURED_SLOTS {
            t[SECONDARY] = secondary.unwrap_or(v.tex[SECONDARY + usize::from(back)]);
        }
        t
    }

    /// A point item (moved by `z_offset` in depth), with its coordinates in a textured draw.
    pub(super) fn point_item<const N: usize>(
        &self,
        v: &ClipVertex<Attrs<N>>,
        back: bool,
        z_offset: f64,
    ) -> Option<Item<N>> {
        let mut p = self.line_point(v, back)?;
        p.z += z_offset;
        Some(Item::Point(p, Self::slots(&v.attributes, back, None)))
    }

    /// The clipped segment as a line item, its depth moved by `z_offset` (a polygon's edge
    /// under glPolygonOffset), its stipple counter advanced past its fragments; under flat
    /// shading `provoking` is the provoking vertex (whose secondary colour both ends take).
    pub(super) fn line_item<const N: usize>(
        &self,
        a: &ClipVertex<Attrs<N>>,
        b: &ClipVertex<Attrs<N>>,
        flat: Option<(Rgba, &Attrs<N>)>,
        back: bool,
        z_offset: f64,
        counter: &mut u64,
    ) -> Option<Item<N>> {
        let (ca, cb) = self.volume.clip_line(a, b)?;
        let secondary = flat
            .filter(|_| N >= TEXTURED_SLOTS)
            .map(|(_, v)| v.tex[SECONDARY + usize::from(back)]);
        let tex = [
            Self::slots(&ca.attributes, back, secondary),
            Self::slots(&cb.attributes, back, secondary),
        ];
        let flat = flat.map(|(c, _)| c);
        let (mut p, mut q) = (self.line_point(&ca, back)?, self.line_point(&cb, back)?);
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
            tex: std::array::from_fn(|u| [tex[0][u], tex[1][u]]),
        })
    }
}

/// Facing (stage 5): whether the (clipped) polygon `win` is front-facing, from its winding in
/// window coordinates; `None` when it is degenerate or culled.
pub(super) fn facing(state: &State, win: &[WindowVertex]) -> Option<bool> {
    let area: f64 = (1..win.len() - 1)
        .map(|k| triangle::signed_area(&[win[0], win[k], win[k + 1]]))
        .sum();
    if area == 0.0 || !area.is_finite() {
        return None;
    }
    let front = (area > 0.0) == (state.front_face == Winding::CounterClockwise);
    match state.cull {
        Some(Face::FrontAndBack) => None,
        Some(Face::Front) if front => None,
        Some(Face::Back) if !front => None,
        _ => Some(front),
    }
}

/// The most chunks [`prepare_all`] splits the primitives into.
const MAX_CHUNKS: usize = 16;

/// Prepares every primitive into `items`: one chunk, or with several threads and many
/// primitives, consecutive chunks prepared in parallel — except for a stippled line strip or
/// loop, whose stipple counter runs on from segment to segment (independent lines restart it,
/// and without a stipple nothing reads it). `precomputed` is empty or each vertex's [`Corner`].
#[allow(clippy::too_many_arguments)]
pub(super) fn prepare_all<const N: usize>(
    s: &Derived,
    verts: &[ClipVertex<Attrs<N>>],
    precomputed: &[Corner],
    prims: &[Primitive],
    mode: Mode,
    threads: usize,
    banding: &Banding,
    chunks: &mut Vec<Chunk<N>>,
) {
    let counted =
        matches!(mode, Mode::LineStrip | Mode::LineLoop) && s.state.line_stipple.is_some();
    let parallel =
        cfg!(feature = "parallel") && threads > 1 && !counted && prims.len() >= PARALLEL_PRIMITIVES;
    let wanted = if parallel {
        (threads * 2).min(MAX_CHUNKS)
    } else {
        1
    };
    let per_chunk = prims.len().div_ceil(wanted).max(1);
    let n = prims.len().div_ceil(per_chunk).max(1);
    chunks.resize_with(n, Chunk::default);
    chunks.truncate(n);
    let state = &s.state;
    let run = |chunk: &mut Chunk<N>, p: &[Primitive]| {
        chunk.items.clear();
        prepare(s, verts, precomputed, p, &mut chunk.items);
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

/// Prepares `prims` of the processed vertices `verts` into `items`; `precomputed` is empty or
/// each vertex's [`Corner`].
fn prepare<const N: usize>(
    s: &Derived,
    verts: &[ClipVertex<Attrs<N>>],
    precomputed: &[Corner],
    prims: &[Primitive],
    items: &mut Vec<Item<N>>,
) {
    let state = &s.state;
    let volume = &s.volume;
    let flat = state.shading == Shading::Flat;
    let two_side = state.lighting.as_ref().is_some_and(|l| l.model.two_side);
    let mut counter = 0u64;
    let mut polygon: Vec<ClipVertex<Attrs<N>>> = Vec::with_capacity(12);
    let mut win: Vec<WindowVertex> = Vec::with_capacity(12);
    for &prim in prims {
        match prim {
            Primitive::Point(i) => {
                if volume.contains(verts[i].position) {
                    items.extend(s.point_item(&verts[i], false, 0.0));
                }
            }
            Primitive::Line(a, b, provoking, first) => {
                if first {
                    counter = 0;
                }
                let pv = &verts[provoking].attributes;
                let flat = flat.then(|| (pv.color(false), pv));
                items.extend(s.line_item(&verts[a], &verts[b], flat, false, 0.0, &mut counter));
            }
            Primitive::Triangle(v, provoking, flags) => {
                // Most triangles need no clipping: use their vertices where they are.
                let known = (!precomputed.is_empty()).then(|| v.map(|i| precomputed[i]));
                let inside = match known {
                    Some(k) => k.iter().all(|c| matches!(c, Corner::Inside(_))),
                    None => v.iter().all(|&i| volume.contains(verts[i].position)),
                };
                let unclipped = v.map(|i| &verts[i]);
                let clipped: Vec<&ClipVertex<Attrs<N>>>;
                let corners: &[&ClipVertex<Attrs<N>>] = if inside {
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
                match known {
                    Some(k) if inside => win.extend(k.iter().map_while(|c| match c {
                        Corner::Inside(w) => *w,
                        Corner::Outside => None,
                    })),
                    _ => win.extend(corners.iter().map_while(|c| s.to_window(c))),
                }
                if win.len() != corners.len() {
                    continue;
                }
                let Some(front) = facing(state, &win) else {
                    continue;
                };
                let back = !front && two_side;
                let provoking_color = verts[provoking].attributes.color(back);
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
                                    eye: at.map(Attrs::eye),
                                    normal: at.map(Attrs::normal),
                                    back,
                                },
                                (Shading::Flat, _) => ShadeKind::Flat(provoking_color),
                                _ => ShadeKind::Gouraud(at.map(|a| a.color(back))),
                            };
                            let mut tri = [win[0], win[k], win[k + 1]];
                            let dz = z_offset(&tri);
                            if dz != 0.0 {
                                for p in &mut tri {
                                    p.z += dz;
                                }
                            }
                            let mut tex = std::array::from_fn(|u| at.map(|a| a.tex[u]));
                            if N >= TEXTURED_SLOTS {
                                // the secondary colour of the face's side (the provoking
                                // vertex's under flat shading)
                                let side = SECONDARY + usize::from(back);
                                tex[SECONDARY] = if state.shading == Shading::Flat {
                                    [verts[provoking].attributes.tex[side]; 3]
                                } else {
                                    at.map(|a| a.tex[side])
                                };
                            }
                            items.push(Item::Triangle(tri, shade, tex));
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
                                    flat.then_some((provoking_color, &verts[provoking].attributes)),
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
                                items.extend(s.point_item(&verts[i], back, edge_offset));
                            }
                        }
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::vec3;

    #[test]
    fn the_viewport_transform_is_the_matrix_product_bit_for_bit() {
        let values = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            0.5,
            -0.999_999_9,
            1e-310,
            -1e-300,
            0.333,
            7.25,
            1e300,
            -1e308,
        ];
        let mut state = State::new(64, 64);
        for (x, width) in [(0, 1), (-512, 1024), (-3, 6), (7, 640), (0, 1023)] {
            for (y, height) in [(0, 768), (-1, 2), (5, 3)] {
                for depth_range in [(0.0, 1.0), (0.0, 0.0), (1.0, 0.0), (0.25, 0.75), (0.5, 0.5)] {
                    state.viewport = Rect {
                        x,
                        y,
                        width,
                        height,
                    };
                    state.depth_range = depth_range;
                    let m = window_from_ndc(&state);
                    let v = Viewport::new(&m);
                    for &a in &values {
                        for &b in &values {
                            let p = vec3(a, b, if a > b { b } else { -a });
                            let bits =
                                |q: Option<Vec3>| q.map(|q| [q.x, q.y, q.z].map(f64::to_bits));
                            assert_eq!(
                                bits(v.transform_point(p)),
                                bits(m.transform_point(p)),
                                "{p:?} in {:?}, {depth_range:?}",
                                state.viewport
                            );
                        }
                    }
                }
            }
        }
    }
}
