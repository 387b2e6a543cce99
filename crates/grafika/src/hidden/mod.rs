//! Hidden lines (slides 279–287): line drawings of polyhedra, object-precision — the output is a
//! list of visible (and hidden) pieces of edges, drawn afterwards ([`crate::drawing`]).
//!
//! [`Model`] is the scene's polyhedra as the algorithms need them: meshes (each connected part
//! a solid of its own) and polygons, their vertices welded, every edge found once with its one
//! or two faces, the faces classified as facing the eye or away from it. Only feature edges are
//! drawn: an edge between two faces of one plane (the diagonal of a quad split into triangles)
//! is not an edge of the polyhedron. Spheres and planes are refused: these algorithms draw
//! polyhedra.
//!
//! - [`roberts`]: for convex polyhedra (slide 281): back faces found, edges between two back
//!   faces hidden at once, every other edge compared with every other solid (extent tests
//!   first), each solid hiding one interval of it — none, one or two visible pieces remain;
//! - [`appel`]: quantitative invisibility (slides 282–284): the number of front faces in front
//!   of a point, computed directly at one vertex of each connected set of edges and then
//!   carried along the edges, changing only where an edge passes behind a contour line (an edge
//!   between a front and a back face, or the border of an open surface); drawn where it is 0.
//!   Interpenetrating faces are refused, as the course says they must be;
//! - [`haloed`]: haloed lines (slides 286–287): every line masks a band around itself, so a
//!   line passing behind another is interrupted near the crossing.
//!
//! Hidden pieces can be kept and drawn dashed, dotted or faint (slide 285) with
//! [`Lines::drawing`]. `grafika render SCENE --algorithm roberts|appel|haloed` runs them.

pub mod appel;
pub mod grid;
pub mod haloed;
pub mod roberts;

use std::collections::HashMap;

use crate::drawing::{Drawing, Style};
use crate::error::{Error, Result};
use crate::math::{vec2, vec3, Vec2, Vec3};
use crate::scene::camera::View;
use crate::scene::{Scene, Shape};
use crate::visible::Stats;

/// The algorithms, by their command-line names.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Algorithm {
    /// `roberts`.
    Roberts,
    /// `appel`.
    Appel,
    /// `haloed`.
    Haloed,
}

impl Algorithm {
    /// All three.
    pub const ALL: [Algorithm; 3] = [Algorithm::Roberts, Algorithm::Appel, Algorithm::Haloed];

    /// The command-line name.
    pub fn name(self) -> &'static str {
        match self {
            Algorithm::Roberts => "roberts",
            Algorithm::Appel => "appel",
            Algorithm::Haloed => "haloed",
        }
    }

    /// The algorithm called `name`.
    pub fn from_name(name: &str) -> Option<Algorithm> {
        Algorithm::ALL.into_iter().find(|a| a.name() == name)
    }
}

/// A planar face of a solid.
#[derive(Clone, Debug, PartialEq)]
pub struct Face {
    /// The solid it bounds.
    pub solid: u32,
    /// Its vertices in order (indices into [`Model::world`]).
    pub vertices: Vec<u32>,
    /// Its unit normal (outward for a closed solid).
    pub normal: Vec3,
    /// The plane: normal · p + d = 0.
    pub d: f64,
    /// Whether it faces the eye.
    pub front: bool,
    /// Whether it hides what is behind it: a front face of a closed solid, any face of an open
    /// surface (seen from either side).
    pub covers: bool,
}

/// An edge, found once, with its faces.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Edge {
    /// One end (index into [`Model::world`]).
    pub a: u32,
    /// The other end.
    pub b: u32,
    /// Its face, and the second face if it has one (indices into [`Model::faces`]).
    pub faces: [Option<u32>; 2],
    /// The solid it belongs to.
    pub solid: u32,
}

/// A solid: a connected part of a mesh, or a polygon.
#[derive(Clone, Debug, PartialEq)]
pub struct Solid {
    /// The surface it comes from (index into [`Scene::surfaces`]).
    pub surface: u32,
    /// Where that is in the file, for messages (`objects[2] "roof"`).
    pub place: String,
    /// Every edge has two faces.
    pub closed: bool,
    /// Its faces (a range of [`Model::faces`]).
    pub faces: std::ops::Range<usize>,
    /// Its vertices.
    pub vertices: Vec<u32>,
    /// Its bounding box in screen space: pixel x, pixel y, depth ζ.
    pub min: Vec3,
    /// See `min`.
    pub max: Vec3,
}

/// The scene's polyhedra seen by one camera.
#[derive(Clone, Debug)]
pub struct Model {
    /// The camera's frame for the picture.
    pub view: View,
    /// The vertices, world coordinates.
    pub world: Vec<Vec3>,
    /// The vertices in screen space: pixel x, pixel y (down), depth ζ (−1/z for a perspective
    /// camera, z for an orthographic one: straight lines stay straight, planes planar).
    pub screen: Vec<Vec3>,
    /// The distance along the view to each vertex (z in eye coordinates).
    pub depth: Vec<f64>,
    /// The faces, solid by solid.
    pub faces: Vec<Face>,
    /// The feature edges, the lines drawn.
    pub edges: Vec<Edge>,
    /// The solids.
    pub solids: Vec<Solid>,
    /// The scene's size (the longest distance from the eye to a vertex): tolerances scale
    /// with it.
    pub scale: f64,
}

/// A piece of an edge, visible or hidden.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Piece {
    /// The edge (index into [`Model::edges`]).
    pub edge: u32,
    /// Where it starts and ends along the edge in 3D: the point a + s·(b − a).
    pub s: (f64, f64),
    /// Its ends in pixels (y down).
    pub a: Vec2,
    /// See `a`.
    pub b: Vec2,
    /// Whether it is seen.
    pub visible: bool,
}

/// An algorithm's result.
#[derive(Clone, Debug)]
pub struct Lines {
    /// The model it was computed on.
    pub model: Model,
    /// The pieces, edge by edge, in order along each edge.
    pub pieces: Vec<Piece>,
    /// The algorithm's counters.
    pub stats: Stats,
}

/// How hidden pieces are drawn (slide 285).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Hidden {
    /// Left out.
    None,
    /// Dashed.
    Dashed,
    /// Dotted.
    Dotted,
    /// Faint.
    Faint,
}

impl Hidden {
    /// The command-line names: none, dashed, dotted, faint.
    pub fn from_name(name: &str) -> Option<Hidden> {
        Some(match name {
            "none" => Hidden::None,
            "dashed" => Hidden::Dashed,
            "dotted" => Hidden::Dotted,
            "faint" => Hidden::Faint,
            _ => return None,
        })
    }
}

impl Lines {
    /// The pieces as a drawing: visible ones solid, hidden ones as `hidden` says.
    pub fn drawing(&self, hidden: Hidden) -> Drawing {
        let mut d = Drawing::new(self.model.view.width, self.model.view.height);
        for p in &self.pieces {
            let style = match (p.visible, hidden) {
                (true, _) => Style::Solid,
                (false, Hidden::None) => continue,
                (false, Hidden::Dashed) => Style::Dashed,
                (false, Hidden::Dotted) => Style::Dotted,
                (false, Hidden::Faint) => Style::Faint,
            };
            d.push(p.a, p.b, style);
        }
        d
    }

    /// A piece's ends in world coordinates.
    pub fn world_ends(&self, p: &Piece) -> (Vec3, Vec3) {
        let e = &self.model.edges[p.edge as usize];
        (self.model.point(e, p.s.0), self.model.point(e, p.s.1))
    }

    /// The total length in pixels of the visible (or hidden) pieces.
    pub fn length(&self, visible: bool) -> f64 {
        self.pieces
            .iter()
            .filter(|p| p.visible == visible)
            .map(|p| (p.b - p.a).length())
            .sum()
    }
}

/// Runs `algorithm` on `scene`'s polyhedra for a `width × height` picture; `halo` is the
/// haloed lines' band in pixels (each side of a line).
pub fn lines(
    scene: &Scene,
    algorithm: Algorithm,
    width: u32,
    height: u32,
    halo: f64,
) -> Result<Lines> {
    if width == 0 || height == 0 || u64::from(width) * u64::from(height) > crate::canvas::MAX_PIXELS
    {
        return Err(Error::Invalid {
            what: "picture size",
            detail: format!("{width}×{height}"),
        });
    }
    let model = Model::new(scene, width, height)?;
    let mut stats = Stats::default();
    let pieces = match algorithm {
        Algorithm::Roberts => roberts::pieces(&model, &mut stats)?,
        Algorithm::Appel => appel::pieces(&model, &mut stats)?,
        Algorithm::Haloed => haloed::pieces(&model, halo, &mut stats)?,
    };
    Ok(Lines {
        model,
        pieces,
        stats,
    })
}

impl Model {
    /// The polyhedra of `scene` for a `width × height` picture. Errors name the object: a
    /// sphere or a plane, an edge of more than two faces, a vertex not in front of the camera.
    pub fn new(scene: &Scene, width: u32, height: u32) -> Result<Model> {
        let view = scene.camera.view(width, height);
        let mut m = Model {
            view,
            world: Vec::new(),
            screen: Vec::new(),
            depth: Vec::new(),
            faces: Vec::new(),
            edges: Vec::new(),
            solids: Vec::new(),
            scale: 1.0,
        };
        for (k, s) in scene.surfaces().iter().enumerate() {
            let place = match &s.name {
                Some(n) => format!("{} \"{n}\"", s.path),
                None => s.path.clone(),
            };
            let refuse = |what: &str| {
                Error::Invalid {
                what: "hidden lines",
                detail: format!(
                    "{place} is {what}: the hidden-line algorithms draw polyhedra (meshes and polygons)"
                ),
            }
            };
            match &s.shape {
                Shape::Sphere { .. } => return Err(refuse("a sphere")),
                Shape::Plane { .. } => return Err(refuse("a plane")),
                Shape::Polygon { vertices, .. } => m.add_solid(
                    k as u32,
                    &place,
                    vertices,
                    &[(0..vertices.len() as u32).collect()],
                )?,
                Shape::Mesh(mesh) => {
                    // Each connected part is a solid of its own.
                    let faces: Vec<Vec<u32>> = mesh.triangles.iter().map(|t| t.to_vec()).collect();
                    for part in components(&mesh.positions, &faces) {
                        let part: Vec<Vec<u32>> =
                            part.into_iter().map(|f| faces[f].clone()).collect();
                        m.add_solid(k as u32, &place, &mesh.positions, &part)?;
                    }
                }
            }
        }
        m.scale = m
            .world
            .iter()
            .map(|&p| (p - view.eye).length())
            .fold(1.0, f64::max);
        let near = 1e-9 * m.scale;
        for (i, &p) in m.world.iter().enumerate() {
            let e = view.to_eye(p);
            if view.perspective && e.z <= near {
                let solid = m.solids.iter().find(|s| s.vertices.contains(&(i as u32)));
                return Err(Error::Invalid {
                    what: "hidden lines",
                    detail: format!(
                        "a vertex of {} is not in front of the camera: the hidden-line algorithms need every vertex in front of it",
                        solid.map_or("the scene", |s| s.place.as_str())
                    ),
                });
            }
            let (x, y) = view.to_pixel(e);
            let zeta = if view.perspective { -1.0 / e.z } else { e.z };
            m.screen.push(vec3(x, y, zeta));
            m.depth.push(e.z);
        }
        for k in 0..m.faces.len() {
            let f = &m.faces[k];
            let p = m.world[f.vertices[0] as usize];
            let front = if view.perspective {
                f.normal.dot(view.eye - p) > 0.0
            } else {
                f.normal.dot(view.f) < 0.0
            };
            let closed = m.solids[f.solid as usize].closed;
            m.faces[k].front = front;
            m.faces[k].covers = front || !closed;
        }
        for s in &mut m.solids {
            let inf = f64::INFINITY;
            let (mut lo, mut hi) = (vec3(inf, inf, inf), vec3(-inf, -inf, -inf));
            for &v in &s.vertices {
                let q = m.screen[v as usize];
                lo = vec3(lo.x.min(q.x), lo.y.min(q.y), lo.z.min(q.z));
                hi = vec3(hi.x.max(q.x), hi.y.max(q.y), hi.z.max(q.z));
            }
            s.min = lo;
            s.max = hi;
        }
        Ok(m)
    }

    /// Adds one solid: `faces` index `positions`.
    fn add_solid(
        &mut self,
        surface: u32,
        place: &str,
        positions: &[Vec3],
        faces: &[Vec<u32>],
    ) -> Result<()> {
        let solid = self.solids.len() as u32;
        let first_face = self.faces.len();
        // Weld equal positions, so that an edge is found once.
        let mut index: HashMap<[u64; 3], u32> = HashMap::new();
        let mut vertices = Vec::new();
        let mut weld = |p: Vec3, world: &mut Vec<Vec3>| {
            *index
                .entry([p.x.to_bits(), p.y.to_bits(), p.z.to_bits()])
                .or_insert_with(|| {
                    world.push(p);
                    vertices.push(world.len() as u32 - 1);
                    world.len() as u32 - 1
                })
        };
        let mut edge_faces: HashMap<(u32, u32), Vec<u32>> = HashMap::new();
        let mut order: Vec<(u32, u32)> = Vec::new();
        // Concave faces are cut into convex pieces (their cuts, in one plane, are not edges).
        let mut convex = Vec::with_capacity(faces.len());
        for f in faces {
            let pts: Vec<Vec3> = f.iter().map(|&v| positions[v as usize]).collect();
            if f.len() > 3 {
                let n = crate::scene::newell_normal(&pts);
                for piece in crate::scene::tessellate::convex_piece_corners(&pts, n) {
                    convex.push(piece.into_iter().map(|i| f[i]).collect::<Vec<u32>>());
                }
            } else {
                convex.push(f.clone());
            }
        }
        for f in &convex {
            let mut vs: Vec<u32> = f
                .iter()
                .map(|&v| weld(positions[v as usize], &mut self.world))
                .collect();
            vs.dedup();
            if vs.len() > 1 && vs[0] == vs[vs.len() - 1] {
                vs.pop();
            }
            if vs.len() < 3 {
                continue;
            }
            let pts: Vec<Vec3> = vs.iter().map(|&v| self.world[v as usize]).collect();
            let Some(normal) = crate::scene::newell_normal(&pts).normalized() else {
                continue;
            };
            let face = self.faces.len() as u32;
            for k in 0..vs.len() {
                let (a, b) = (vs[k], vs[(k + 1) % vs.len()]);
                let key = (a.min(b), a.max(b));
                let list = edge_faces.entry(key).or_default();
                if list.is_empty() {
                    order.push(key);
                }
                list.push(face);
            }
            self.faces.push(Face {
                solid,
                d: -normal.dot(pts[0]),
                vertices: vs,
                normal,
                front: false,
                covers: false,
            });
        }
        let mut closed = true;
        for key in order {
            let list = &edge_faces[&key];
            if list.len() > 2 {
                return Err(Error::Invalid {
                    what: "hidden lines",
                    detail: format!(
                        "{place}: an edge is shared by {} faces (at most two can meet at an edge)",
                        list.len()
                    ),
                });
            }
            closed &= list.len() == 2;
            let faces = [Some(list[0]), list.get(1).copied()];
            if let [Some(f), Some(g)] = faces {
                let (nf, ng) = (self.faces[f as usize].normal, self.faces[g as usize].normal);
                if nf.dot(ng) > 1.0 - 1e-9 {
                    continue; // both faces in one plane: not an edge of the polyhedron
                }
            }
            self.edges.push(Edge {
                a: key.0,
                b: key.1,
                faces,
                solid,
            });
        }
        self.solids.push(Solid {
            surface,
            place: place.to_string(),
            closed,
            faces: first_face..self.faces.len(),
            vertices,
            min: Vec3::default(),
            max: Vec3::default(),
        });
        Ok(())
    }

    /// The point at `s` along edge `e`, world coordinates.
    pub fn point(&self, e: &Edge, s: f64) -> Vec3 {
        let (a, b) = (self.world[e.a as usize], self.world[e.b as usize]);
        a + (b - a) * s
    }

    /// A world point in pixels.
    pub fn pixel(&self, p: Vec3) -> Vec2 {
        let (x, y) = self.view.to_pixel(self.view.to_eye(p));
        vec2(x, y)
    }

    /// The 3D parameter along edge `e` of the point at fraction `t` of its projection (the two
    /// differ under perspective).
    pub fn s_of_t(&self, e: &Edge, t: f64) -> f64 {
        if !self.view.perspective {
            return t;
        }
        let (za, zb) = (self.depth[e.a as usize], self.depth[e.b as usize]);
        (t * za / (zb - t * (zb - za))).clamp(0.0, 1.0)
    }

    /// The screen box of edge `k` (pixels).
    pub fn edge_bounds(&self, k: usize) -> grid::Bounds {
        let e = &self.edges[k];
        let (a, b) = (self.screen[e.a as usize], self.screen[e.b as usize]);
        grid::bounds_of((a.x, a.y), (b.x, b.y))
    }

    /// Whether both faces of `e` face away from the eye (it is hidden by its own solid).
    pub fn is_back(&self, e: &Edge) -> bool {
        self.solids[e.solid as usize].closed
            && e.faces
                .iter()
                .flatten()
                .all(|&f| !self.faces[f as usize].front)
    }

    /// The pieces of edge `k` given the parts of it that are hidden (3D parameters, any order,
    /// overlapping or not): hidden and visible pieces in order along the edge.
    pub fn pieces_of(&self, k: u32, mut hidden: Vec<(f64, f64)>, out: &mut Vec<Piece>) {
        let e = &self.edges[k as usize];
        hidden.retain(|(a, b)| b > a);
        hidden.sort_by(|x, y| x.0.total_cmp(&y.0));
        let mut push = |s0: f64, s1: f64, visible: bool| {
            if s1 > s0 {
                out.push(Piece {
                    edge: k,
                    s: (s0, s1),
                    a: self.pixel(self.point(e, s0)),
                    b: self.pixel(self.point(e, s1)),
                    visible,
                });
            }
        };
        let mut s = 0.0;
        let mut run: Option<(f64, f64)> = None;
        for (a, b) in hidden {
            let (a, b) = (a.max(0.0), b.min(1.0));
            match &mut run {
                Some(r) if a <= r.1 => r.1 = r.1.max(b),
                _ => {
                    if let Some((h0, h1)) = run {
                        push(s, h0, true);
                        push(h0, h1, false);
                        s = h1;
                    }
                    run = Some((a, b));
                }
            }
        }
        if let Some((h0, h1)) = run {
            push(s, h0, true);
            push(h0, h1, false);
            s = h1;
        }
        push(s, 1.0, true);
    }
}

/// A point where the projections of two edges cross.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Crossing {
    /// The fraction along the first edge's projection, in (0, 1).
    pub t: f64,
    /// Whether the second edge is nearer the eye there.
    pub nearer: bool,
}

/// Where the projection of the screen-space segment `c` crosses that of `e` (both pixel x, y
/// and depth ζ). The crossing must be strictly inside `e`; on `c` it must be strictly inside
/// too, unless `half_open`, when an end of `c` on `e`'s line counts as lying on its left — so a
/// chain of segments through a point of `e` crosses it once.
#[inline]
pub(crate) fn crossing(e: (Vec3, Vec3), c: (Vec3, Vec3), half_open: bool) -> Option<Crossing> {
    let (a, b) = (vec2(e.0.x, e.0.y), vec2(e.1.x, e.1.y));
    let (c0, c1) = (vec2(c.0.x, c.0.y), vec2(c.1.x, c.1.y));
    if c0.x.max(c1.x) < a.x.min(b.x)
        || c0.x.min(c1.x) > a.x.max(b.x)
        || c0.y.max(c1.y) < a.y.min(b.y)
        || c0.y.min(c1.y) > a.y.max(b.y)
    {
        return None;
    }
    let r = b - a;
    if half_open && (r.cross(c0 - a) >= 0.0) == (r.cross(c1 - a) >= 0.0) {
        return None;
    }
    let q = c1 - c0;
    let denom = r.cross(q);
    if denom == 0.0 {
        return None;
    }
    let t = (c0 - a).cross(q) / denom;
    let u = (c0 - a).cross(r) / denom;
    let inside = |x: f64| x > 0.0 && x < 1.0;
    if !inside(t) || !(half_open || inside(u)) {
        return None;
    }
    let u = u.clamp(0.0, 1.0);
    let (ze, zc) = (e.0.z + t * (e.1.z - e.0.z), c.0.z + u * (c.1.z - c.0.z));
    Some(Crossing { t, nearer: zc < ze })
}

/// Whether two edges share an end.
pub(crate) fn meet(e: &Edge, c: &Edge) -> bool {
    c.a == e.a || c.a == e.b || c.b == e.a || c.b == e.b
}

/// The connected parts of a mesh: lists of face indices, faces joined where they share a
/// vertex position.
fn components(positions: &[Vec3], faces: &[Vec<u32>]) -> Vec<Vec<usize>> {
    let key = |v: u32| {
        let p = positions[v as usize];
        [p.x.to_bits(), p.y.to_bits(), p.z.to_bits()]
    };
    let mut ids: HashMap<[u64; 3], usize> = HashMap::new();
    let mut parent: Vec<usize> = Vec::new();
    fn find(parent: &mut [usize], mut i: usize) -> usize {
        while parent[i] != i {
            parent[i] = parent[parent[i]];
            i = parent[i];
        }
        i
    }
    let mut face_root = Vec::with_capacity(faces.len());
    for f in faces {
        let mut root = None;
        for &v in f {
            let n = ids.len();
            let id = *ids.entry(key(v)).or_insert(n);
            if id == parent.len() {
                parent.push(id);
            }
            let r = find(&mut parent, id);
            match root {
                None => root = Some(r),
                Some(r0) if r0 != r => parent[r] = r0,
                _ => {}
            }
        }
        face_root.push(root.map_or(0, |_| ids[&key(f[0])]));
    }
    let mut groups: HashMap<usize, Vec<usize>> = HashMap::new();
    let mut order = Vec::new();
    for (i, &v) in face_root.iter().enumerate() {
        let r = find(&mut parent, v);
        groups
            .entry(r)
            .or_insert_with(|| {
                order.push(r);
                Vec::new()
            })
            .push(i);
    }
    order
        .into_iter()
        .map(|r| groups.remove(&r).unwrap())
        .collect()
}

#[cfg(test)]
mod tests;
