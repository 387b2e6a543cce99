//! Feedback (OpenGL 1.3 §5.3): the primitives a draw would rasterize, returned instead of
//! drawn — after vertex processing, clipping, the viewport, facing, culling and polygon mode,
//! with each vertex's window position, colour and the texture coordinates of unit 0. The GL
//! layer writes them into the feedback buffer as tokens.

use super::assembly::{self, Primitive};
use super::attributes::Attrs;
use super::setup::{facing, Derived};
use super::texturing::TextureUnit;
use super::{vertex, PolygonMode, QuadSplit, Shading, Vertex, MAX_TEXTURE_UNITS};
use crate::clip::homogeneous::ClipVertex;
use crate::light::Rgba;
use crate::pipeline::Mode;

/// One vertex of a feedback primitive.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FeedbackVertex {
    /// Window x, y and depth, and the clip coordinate w.
    pub position: [f64; 4],
    /// The colour after lighting (the back colour of a back face under two-sided lighting; the
    /// provoking vertex's under flat shading).
    pub color: Rgba,
    /// Unit 0's texture coordinates, generated and through its texture matrix.
    pub tex: [f32; 4],
}

/// A primitive as feedback reports it.
#[derive(Clone, Debug, PartialEq)]
pub enum FeedbackPrimitive {
    /// GL_POINT_TOKEN.
    Point(FeedbackVertex),
    /// GL_LINE_TOKEN, or GL_LINE_RESET_TOKEN when `reset`: the segment restarts the line
    /// stipple (the first of a strip or loop, every separate segment, every polygon edge).
    Line {
        /// The first vertex.
        from: FeedbackVertex,
        /// The second vertex.
        to: FeedbackVertex,
        /// Whether the token is GL_LINE_RESET_TOKEN.
        reset: bool,
    },
    /// GL_POLYGON_TOKEN: a filled triangle (a clipped polygon is reported as the fan of
    /// triangles it is filled as).
    Polygon([FeedbackVertex; 3]),
}

type Processed = ClipVertex<Attrs<MAX_TEXTURE_UNITS>>;

/// The feedback primitives of `vertices` drawn as `mode`, appended to `out`. `unit` gives unit
/// 0's coordinate generation and texture matrix (reported whether or not a texture is enabled).
pub fn feedback(
    derived: &Derived,
    mode: Mode,
    vertices: &[Vertex],
    unit: &TextureUnit,
    out: &mut Vec<FeedbackPrimitive>,
) {
    let vp = derived.state.viewport;
    if vp.width <= 0 || vp.height <= 0 || vertices.is_empty() {
        return;
    }
    let state = &derived.state;
    let mut processed: Vec<Processed> = Vec::new();
    vertex::process_vertices(derived, vertices, 1, &mut processed);
    for (p, v) in processed.iter_mut().zip(vertices) {
        p.attributes.tex[0] = vertex::tex_coords(state, unit, v.position, v.normal, v.tex[0]);
    }
    let mut primitives = Vec::new();
    // A quad is reported as the triangles (v0, v1, v3), (v1, v2, v3), as Mesa reports it.
    assembly::assemble(
        mode,
        QuadSplit::V1V3,
        vertices.len(),
        |i| vertices[i].edge_flag,
        &mut primitives,
    );
    let flat = state.shading == Shading::Flat;
    let two_side = state.lighting.as_ref().is_some_and(|l| l.model.two_side);
    let corner = |v: &Processed, color: Option<Rgba>, back: bool| -> Option<FeedbackVertex> {
        let w = derived.to_window(v)?;
        Some(FeedbackVertex {
            position: [w.x, w.y, w.z, v.position.w],
            color: color.unwrap_or(v.attributes.color(back)),
            tex: v.attributes.tex[0],
        })
    };
    let line = |a: &Processed, b: &Processed, color: Option<Rgba>, back: bool, reset: bool| {
        let (a, b) = derived.volume.clip_line(a, b)?;
        Some(FeedbackPrimitive::Line {
            from: corner(&a, color, back)?,
            to: corner(&b, color, back)?,
            reset,
        })
    };
    let mut reset = false;
    for prim in primitives {
        match prim {
            Primitive::Point(i) => {
                if derived.volume.contains(processed[i].position) {
                    out.extend(corner(&processed[i], None, false).map(FeedbackPrimitive::Point));
                }
            }
            Primitive::Line(a, b, provoking, first) => {
                reset |= first;
                let color = flat.then(|| processed[provoking].attributes.color(false));
                if let Some(l) = line(&processed[a], &processed[b], color, false, reset) {
                    out.push(l);
                    reset = false;
                }
            }
            Primitive::Triangle(v, provoking, flags) => {
                let polygon = derived
                    .volume
                    .clip_polygon(&v.map(|i| processed[i].clone()));
                if polygon.len() < 3 {
                    continue;
                }
                let Some(win) = polygon
                    .iter()
                    .map(|c| derived.to_window(c))
                    .collect::<Option<Vec<_>>>()
                else {
                    continue;
                };
                // A polygon of no area is not rasterized, but with culling off feedback still
                // reports it (as front-facing), as Mesa does.
                let Some(front) = facing(state, &win).or(state.cull.is_none().then_some(true))
                else {
                    continue;
                };
                let back = !front && two_side;
                let color = flat.then(|| processed[provoking].attributes.color(back));
                match state.polygon_mode[usize::from(!front)] {
                    PolygonMode::Fill => {
                        for k in 1..polygon.len() - 1 {
                            let tri = [&polygon[0], &polygon[k], &polygon[k + 1]]
                                .map(|c| corner(c, color, back));
                            if let [Some(a), Some(b), Some(c)] = tri {
                                out.push(FeedbackPrimitive::Polygon([a, b, c]));
                            }
                        }
                    }
                    PolygonMode::Line => {
                        for e in (0..3).filter(|&e| flags[e]) {
                            let (a, b) = (&processed[v[e]], &processed[v[(e + 1) % 3]]);
                            out.extend(line(a, b, color, back, true));
                        }
                    }
                    PolygonMode::Point => {
                        for e in (0..3).filter(|&e| flags[e]) {
                            let c = &processed[v[e]];
                            if derived.volume.contains(c.position) {
                                out.extend(corner(c, color, back).map(FeedbackPrimitive::Point));
                            }
                        }
                    }
                }
            }
        }
    }
}
