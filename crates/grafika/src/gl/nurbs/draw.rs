//! Drawing (renderer mode) and evaluating (tessellator mode) a NURBS block at its end call;
//! the steps are in the parent module's documentation.

use super::*;
use crate::eval::{Map1, Map2};
use crate::gl::Context;
use crate::math::Mat4;
use crate::nurbs::trim::{self, Tiling, P2};
use crate::nurbs::{self as alg, Patch, Piece};

/// The most steps a piece gets in one direction.
const MAX_STEPS: usize = 1024;

/// The space the sampling measures in: projection × modelview and the viewport, or object
/// space.
type Space = Option<(Mat4, [i32; 4])>;

/// The number of steps of a piece of `length` whose control points are `points` (the vertex
/// type's).
fn count(
    n: &Nurbs,
    points: &[Vec<f64>],
    length: f64,
    space: &Space,
    surface: bool,
    direction: usize,
) -> usize {
    let sampling = n.sampling(surface, direction);
    let projected = match (sampling, space) {
        (Sampling::Domain(_), _) => Some(points.to_vec()),
        (_, Some((m, vp))) => alg::project(points, Some(m), *vp),
        (_, None) => alg::project(points, None, [0; 4]),
    };
    match projected {
        Some(p) => alg::steps(&p, length, sampling).min(MAX_STEPS),
        // across infinity: GLU's step count instead
        None => alg::steps(
            points,
            length,
            Sampling::Domain(f64::from(n.steps[direction])),
        )
        .min(MAX_STEPS),
    }
}

/// Whether every point lies outside one side of the view volume (GLU_CULLING).
fn culled(points: &[&Vec<f64>], space: &Space) -> bool {
    let Some((m, _)) = space else {
        return false;
    };
    let clip: Vec<[f64; 4]> = points
        .iter()
        .map(|p| {
            let c = *m * alg::homogeneous(p);
            [c.x, c.y, c.z, c.w]
        })
        .collect();
    (0..3).any(|k| clip.iter().all(|c| c[k] > c[3]) || clip.iter().all(|c| c[k] < -c[3]))
}

fn is_vertex1(kind: u32) -> bool {
    matches!(kind, gl::MAP1_VERTEX_3 | gl::MAP1_VERTEX_4)
}

fn is_vertex2(kind: u32) -> bool {
    matches!(kind, gl::MAP2_VERTEX_3 | gl::MAP2_VERTEX_4)
}

/// A vertex of the tessellator's output from the values of each type's map at a point (the
/// normal given separately, for surfaces).
fn vertex_of(values: &[(u32, Vec<f64>)], normal: Option<[f64; 3]>) -> Vertex {
    let mut v = Vertex {
        position: [0.0; 3],
        normal: normal.map(|n| n.map(|c| c as f32)),
        color: None,
        tex: None,
    };
    for (kind, x) in values {
        let f: Vec<f32> = x.iter().map(|&c| c as f32).collect();
        match *kind {
            gl::MAP1_VERTEX_3 | gl::MAP2_VERTEX_3 => v.position = [f[0], f[1], f[2]],
            gl::MAP1_VERTEX_4 | gl::MAP2_VERTEX_4 => {
                v.position = [
                    (x[0] / x[3]) as f32,
                    (x[1] / x[3]) as f32,
                    (x[2] / x[3]) as f32,
                ]
            }
            gl::MAP1_NORMAL | gl::MAP2_NORMAL => v.normal = Some([f[0], f[1], f[2]]),
            gl::MAP1_COLOR_4 | gl::MAP2_COLOR_4 => v.color = Some([f[0], f[1], f[2], f[3]]),
            gl::MAP1_TEXTURE_COORD_1..=gl::MAP1_TEXTURE_COORD_4
            | gl::MAP2_TEXTURE_COORD_1..=gl::MAP2_TEXTURE_COORD_4 => v.tex = Some(f),
            _ => {}
        }
    }
    v
}

/// The maps of one patch of every type, for evaluating here.
struct PatchMaps(Vec<(u32, Map2)>);

impl PatchMaps {
    fn new(patches: &[(u32, &Patch)]) -> PatchMaps {
        PatchMaps(
            patches
                .iter()
                .filter_map(|&(kind, p)| {
                    let (uo, vo, k) = (p.points.len(), p.points[0].len(), p.points[0][0].len());
                    let data: Vec<f64> = p.points.iter().flatten().flatten().copied().collect();
                    Map2::new(kind, p.u, (k * vo, uo), p.v, (k, vo), &data)
                        .ok()
                        .map(|m| (kind, m))
                })
                .collect(),
        )
    }

    /// The vertex at (u, v): the normal from the normal map, or the true surface's
    /// ∂p/∂u × ∂p/∂v (of p/w for a rational one), normalized.
    fn vertex(&self, u: f64, v: f64) -> Vertex {
        let values: Vec<(u32, Vec<f64>)> = self.0.iter().map(|(k, m)| (*k, m.eval(u, v))).collect();
        let has_normal = self.0.iter().any(|(k, _)| *k == gl::MAP2_NORMAL);
        let normal = self
            .0
            .iter()
            .find(|(k, _)| is_vertex2(*k))
            .filter(|_| !has_normal)
            .map(|(kind, m)| {
                let (p, (du, dv)) = (m.eval(u, v), m.partials(u, v));
                let (su, sv) = if *kind == gl::MAP2_VERTEX_4 {
                    let w = p[3];
                    let d = |dx: &[f64]| -> [f64; 3] {
                        std::array::from_fn(|c| (dx[c] * w - p[c] * dx[3]) / (w * w))
                    };
                    (d(&du), d(&dv))
                } else {
                    ([du[0], du[1], du[2]], [dv[0], dv[1], dv[2]])
                };
                let n = [
                    su[1] * sv[2] - su[2] * sv[1],
                    su[2] * sv[0] - su[0] * sv[2],
                    su[0] * sv[1] - su[1] * sv[0],
                ];
                let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
                if len > 0.0 {
                    n.map(|c| c / len)
                } else {
                    n
                }
            });
        vertex_of(&values, normal)
    }
}

/// A trimming loop sampled into a polyline, `step` apart in the domain at most; `None` if its
/// pieces do not join (GLU_NURBS_ERROR31).
fn sample_loop(lp: &[TrimPiece], step: f64, scale: f64) -> Option<Vec<P2>> {
    let near =
        |a: P2, b: P2| (a[0] - b[0]).abs() <= 1e-5 * scale && (a[1] - b[1]).abs() <= 1e-5 * scale;
    let mut out: Vec<P2> = Vec::new();
    for piece in lp {
        let pts: Vec<P2> = match piece {
            TrimPiece::Pwl(p) => p.clone(),
            TrimPiece::Nurbs(c) => {
                let mut pts = Vec::new();
                for Piece {
                    span: (a, b),
                    points,
                } in alg::bezier_pieces(&c.knots, c.order, &c.points)
                {
                    let flat: Vec<f64> = points.iter().flatten().copied().collect();
                    let k = points[0].len();
                    let target = if k == 3 {
                        gl::MAP1_VERTEX_3
                    } else {
                        gl::MAP1_TEXTURE_COORD_2
                    };
                    let map = Map1::new(target, (a, b), k, points.len(), &flat).ok()?;
                    let in_domain = alg::project(&points, None, [0; 4])?;
                    let s = alg::steps(&in_domain, b - a, Sampling::PathLength(step))
                        .min(4 * MAX_STEPS);
                    for i in 0..=s {
                        let t = if i == s {
                            b
                        } else {
                            a + (b - a) * i as f64 / s as f64
                        };
                        let p = map.eval(t);
                        pts.push(if k == 3 {
                            [p[0] / p[2], p[1] / p[2]]
                        } else {
                            [p[0], p[1]]
                        });
                    }
                }
                pts
            }
        };
        let Some(&first) = pts.first() else {
            continue;
        };
        match out.last() {
            Some(&last) if !near(last, first) => return None,
            Some(_) => out.extend_from_slice(&pts[1..]),
            None => out.extend_from_slice(&pts),
        }
    }
    let (Some(&first), Some(&last)) = (out.first(), out.last()) else {
        return None;
    };
    if !near(first, last) {
        return None;
    }
    out.pop();
    Some(out)
}

/// The grid lines from a to b in n steps (the last exactly b).
fn lines(a: f64, b: f64, n: usize) -> Vec<f64> {
    (0..=n)
        .map(|i| {
            if i == n {
                b
            } else {
                a + (b - a) * i as f64 / n as f64
            }
        })
        .collect()
}

impl Context {
    /// The sampling space of an end call.
    fn nurbs_space(&mut self, n: &Nurbs) -> Space {
        if n.object_space() {
            return None;
        }
        if !n.auto_load_matrix {
            return Some(n.loaded);
        }
        let matrix = |c: &mut Context, pname: u32| {
            let m = c.get_doublev(pname);
            Mat4::from_gl(std::array::from_fn(|k| m[k]))
        };
        let m = matrix(self, gl::PROJECTION_MATRIX) * matrix(self, gl::MODELVIEW_MATRIX);
        let v = self.get_integerv(gl::VIEWPORT);
        Some((m, [v[0], v[1], v[2], v[3]]))
    }

    /// gluEndCurve: draws (or, in tessellator mode, evaluates into [`Nurbs::output`]) the
    /// curve block.
    pub fn glu_end_curve(&mut self, n: &mut Nurbs) {
        let Some((curves, valid)) = n.curve.take() else {
            return n.error(7);
        };
        if !valid || curves.is_empty() {
            return;
        }
        let Some(vertex) = curves.iter().position(|c| is_vertex1(c.kind)) else {
            return n.error(8);
        };
        let v = &curves[vertex];
        let (lo, hi) = (v.knots[v.order - 1], v.knots[v.knots.len() - v.order]);
        let lists: Vec<Vec<f64>> = curves
            .iter()
            .map(|c| alg::breakpoints(&c.knots, c.order))
            .collect();
        let breaks = alg::merge_breakpoints(&lists, lo, hi);
        let pieces: Vec<(u32, Vec<Piece>)> = curves
            .iter()
            .map(|c| {
                (
                    c.kind,
                    alg::bezier_pieces_at(&c.knots, c.order, &c.points, &breaks),
                )
            })
            .collect();
        let space = self.nurbs_space(n);
        for (k, w) in breaks.windows(2).enumerate() {
            let (a, b) = (w[0], w[1]);
            let vp = &pieces[vertex].1[k];
            if n.culling && culled(&vp.points.iter().collect::<Vec<_>>(), &space) {
                continue;
            }
            let steps = count(n, &vp.points, b - a, &space, false, 0);
            if n.mode == GLU_NURBS_TESSELLATOR {
                let maps: Vec<(u32, Map1)> = pieces
                    .iter()
                    .filter_map(|(kind, ps)| {
                        let p = &ps[k];
                        let flat: Vec<f64> = p.points.iter().flatten().copied().collect();
                        Map1::new(*kind, (a, b), p.points[0].len(), p.points.len(), &flat)
                            .ok()
                            .map(|m| (*kind, m))
                    })
                    .collect();
                let vertices = lines(a, b, steps)
                    .into_iter()
                    .map(|t| {
                        vertex_of(
                            &maps
                                .iter()
                                .map(|(kind, m)| (*kind, m.eval(t)))
                                .collect::<Vec<_>>(),
                            None,
                        )
                    })
                    .collect();
                n.output.push(Primitive {
                    mode: gl::LINE_STRIP,
                    vertices,
                });
                continue;
            }
            self.push_attrib(gl::EVAL_BIT);
            for (kind, ps) in &pieces {
                let p = &ps[k];
                let flat: Vec<f64> = p.points.iter().flatten().copied().collect();
                self.map1(
                    *kind,
                    a,
                    b,
                    p.points[0].len() as i32,
                    p.points.len() as i32,
                    flat,
                );
                self.enable(*kind);
            }
            self.map_grid1(steps as i32, a as f32, b as f32);
            self.eval_mesh1(gl::LINE, 0, steps as i32);
            self.pop_attrib();
        }
    }

    /// gluEndSurface: draws (or evaluates) the surface block with its trimming loops.
    pub fn glu_end_surface(&mut self, n: &mut Nurbs) {
        let Some(mut block) = n.surface.take() else {
            return n.error(13);
        };
        if let Some(lp) = block.trim.take() {
            n.error(12);
            block.loops.push(lp);
        }
        if !block.valid || block.surfaces.is_empty() {
            return;
        }
        let Some(vertex) = block.surfaces.iter().position(|s| is_vertex2(s.kind)) else {
            return n.error(8);
        };
        let v = &block.surfaces[vertex];
        let range = |k: &[f64], o: usize| (k[o - 1], k[k.len() - o]);
        let ((ulo, uhi), (vlo, vhi)) = (range(&v.u_knots, v.u_order), range(&v.v_knots, v.v_order));
        let ul: Vec<Vec<f64>> = block
            .surfaces
            .iter()
            .map(|s| alg::breakpoints(&s.u_knots, s.u_order))
            .collect();
        let vl: Vec<Vec<f64>> = block
            .surfaces
            .iter()
            .map(|s| alg::breakpoints(&s.v_knots, s.v_order))
            .collect();
        let (ub, vb) = (
            alg::merge_breakpoints(&ul, ulo, uhi),
            alg::merge_breakpoints(&vl, vlo, vhi),
        );
        let patches: Vec<(u32, Vec<Patch>)> = block
            .surfaces
            .iter()
            .map(|s| {
                let p = alg::bezier_patches_at(
                    (&s.u_knots, s.u_order),
                    (&s.v_knots, s.v_order),
                    &s.points,
                    (&ub, &vb),
                );
                (s.kind, p)
            })
            .collect();
        let (nu, nv) = (ub.len() - 1, vb.len() - 1);
        let space = self.nurbs_space(n);
        let vp = &patches[vertex].1;
        // steps of each column of patches along u, and of each row along v
        let mut u_steps = vec![1usize; nu];
        let mut v_steps = vec![1usize; nv];
        for (idx, p) in vp.iter().enumerate() {
            let (cu, cv) = (idx / nv, idx % nv);
            for j in 0..p.points[0].len() {
                let col: Vec<Vec<f64>> = p.points.iter().map(|r| r[j].clone()).collect();
                u_steps[cu] = u_steps[cu].max(count(n, &col, p.u.1 - p.u.0, &space, true, 0));
            }
            for row in &p.points {
                v_steps[cv] = v_steps[cv].max(count(n, row, p.v.1 - p.v.0, &space, true, 1));
            }
        }
        // the trimming loops, sampled as finely as the grid
        let step = (0..nu)
            .map(|c| (ub[c + 1] - ub[c]) / u_steps[c] as f64)
            .chain((0..nv).map(|c| (vb[c + 1] - vb[c]) / v_steps[c] as f64))
            .fold(f64::INFINITY, f64::min);
        let scale = (uhi - ulo).abs().max((vhi - vlo).abs());
        let mut loops: Vec<Vec<P2>> = Vec::new();
        for lp in &block.loops {
            match sample_loop(lp, step, scale) {
                Some(l) => loops.push(l),
                None => return n.error(31),
            }
        }
        for (idx, p) in vp.iter().enumerate() {
            let (cu, cv) = (idx / nv, idx % nv);
            if n.culling && culled(&p.points.iter().flatten().collect::<Vec<_>>(), &space) {
                continue;
            }
            let (us, vs) = (
                lines(p.u.0, p.u.1, u_steps[cu]),
                lines(p.v.0, p.v.1, v_steps[cv]),
            );
            let tiling = if loops.is_empty() {
                Tiling {
                    runs: (0..vs.len() - 1).map(|j| (j, 0, us.len() - 1)).collect(),
                    triangles: Vec::new(),
                }
            } else {
                trim::tile(&loops, &us, &vs)
            };
            let here: Vec<(u32, &Patch)> = patches.iter().map(|(k, ps)| (*k, &ps[idx])).collect();
            if n.mode == GLU_NURBS_TESSELLATOR {
                tessellate_patch(
                    n,
                    &PatchMaps::new(&here),
                    &us,
                    &vs,
                    &tiling,
                    loops.is_empty(),
                );
            } else {
                self.draw_patch(n, &here, &us, &vs, &tiling, loops.is_empty());
            }
        }
        if n.display_mode == GLU_OUTLINE_PATCH && !loops.is_empty() {
            // the trimming curves on the surface
            for lp in &loops {
                let vertices: Vec<Vertex> = lp
                    .iter()
                    .map(|&[u, v]| {
                        let cu = ub.partition_point(|&b| b <= u).clamp(1, nu) - 1;
                        let cv = vb.partition_point(|&b| b <= v).clamp(1, nv) - 1;
                        let here: Vec<(u32, &Patch)> = patches
                            .iter()
                            .map(|(k, ps)| (*k, &ps[cu * nv + cv]))
                            .collect();
                        PatchMaps::new(&here).vertex(u, v)
                    })
                    .collect();
                self.emit(
                    n,
                    Primitive {
                        mode: gl::LINE_LOOP,
                        vertices,
                    },
                );
            }
        }
    }

    /// A primitive: into the tessellator's output, or drawn with its vertices' attributes.
    fn emit(&mut self, n: &mut Nurbs, p: Primitive) {
        if n.mode == GLU_NURBS_TESSELLATOR {
            return n.output.push(p);
        }
        self.begin(p.mode);
        for v in &p.vertices {
            let q = v.position.map(f64::from);
            self.vertex3(q[0], q[1], q[2]);
        }
        self.end();
    }

    /// One patch through the GL evaluators (renderer mode).
    fn draw_patch(
        &mut self,
        n: &Nurbs,
        here: &[(u32, &Patch)],
        us: &[f64],
        vs: &[f64],
        t: &Tiling,
        untrimmed: bool,
    ) {
        let p = here[0].1;
        self.push_attrib(gl::EVAL_BIT);
        for &(kind, q) in here {
            let (uo, vo, k) = (q.points.len(), q.points[0].len(), q.points[0][0].len());
            let flat: Vec<f64> = q.points.iter().flatten().flatten().copied().collect();
            self.map2d(
                kind,
                (p.u.0, p.u.1, (k * vo) as i32, uo as i32),
                (p.v.0, p.v.1, k as i32, vo as i32),
                &flat,
            );
            self.enable(kind);
        }
        let (nu, nv) = (us.len() - 1, vs.len() - 1);
        // v runs down the grid, as GLU's does: glEvalMesh2's strips are then counter-clockwise
        // in (u, v)
        self.map_grid2(
            nu as i32,
            p.u.0 as f32,
            p.u.1 as f32,
            nv as i32,
            p.v.1 as f32,
            p.v.0 as f32,
        );
        match n.display_mode {
            GLU_OUTLINE_PATCH => {
                if untrimmed {
                    for (from, to, count) in [
                        ([us[0], vs[0]], [us[nu], vs[0]], nu),
                        ([us[nu], vs[0]], [us[nu], vs[nv]], nv),
                        ([us[nu], vs[nv]], [us[0], vs[nv]], nu),
                        ([us[0], vs[nv]], [us[0], vs[0]], nv),
                    ] {
                        self.begin(gl::LINE_STRIP);
                        for i in 0..=count {
                            let f = i as f64 / count as f64;
                            self.eval_coord2(
                                from[0] + (to[0] - from[0]) * f,
                                from[1] + (to[1] - from[1]) * f,
                            );
                        }
                        self.end();
                    }
                }
            }
            mode => {
                let (mesh, prim) = if mode == GLU_OUTLINE_POLYGON {
                    (gl::LINE, gl::LINE_LOOP)
                } else {
                    (gl::FILL, gl::TRIANGLES)
                };
                for &(j, i0, i1) in &t.runs {
                    let row = (nv - j) as i32;
                    self.eval_mesh2(mesh, i0 as i32, i1 as i32, row - 1, row);
                }
                if prim == gl::TRIANGLES && !t.triangles.is_empty() {
                    self.begin(gl::TRIANGLES);
                }
                for tri in &t.triangles {
                    if prim == gl::LINE_LOOP {
                        self.begin(gl::LINE_LOOP);
                    }
                    for q in tri {
                        self.eval_coord2(q[0], q[1]);
                    }
                    if prim == gl::LINE_LOOP {
                        self.end();
                    }
                }
                if prim == gl::TRIANGLES && !t.triangles.is_empty() {
                    self.end();
                }
            }
        }
        self.pop_attrib();
    }
}

/// One patch evaluated here (tessellator mode): a triangle strip per run of whole cells, the
/// cut cells' triangles, or their outlines.
fn tessellate_patch(
    n: &mut Nurbs,
    maps: &PatchMaps,
    us: &[f64],
    vs: &[f64],
    t: &Tiling,
    untrimmed: bool,
) {
    let (nu, nv) = (us.len() - 1, vs.len() - 1);
    match n.display_mode {
        GLU_OUTLINE_PATCH => {
            if untrimmed {
                let mut border: Vec<P2> = (0..nu).map(|i| [us[i], vs[0]]).collect();
                border.extend((0..nv).map(|j| [us[nu], vs[j]]));
                border.extend((0..nu).map(|i| [us[nu - i], vs[nv]]));
                border.extend((0..nv).map(|j| [us[0], vs[nv - j]]));
                let vertices = border.iter().map(|&[u, v]| maps.vertex(u, v)).collect();
                n.output.push(Primitive {
                    mode: gl::LINE_LOOP,
                    vertices,
                });
            }
        }
        GLU_OUTLINE_POLYGON => {
            for &(j, i0, i1) in &t.runs {
                for i in i0..i1 {
                    let cell = [
                        [us[i], vs[j]],
                        [us[i + 1], vs[j]],
                        [us[i + 1], vs[j + 1]],
                        [us[i], vs[j + 1]],
                    ];
                    let vertices = cell.iter().map(|&[u, v]| maps.vertex(u, v)).collect();
                    n.output.push(Primitive {
                        mode: gl::LINE_LOOP,
                        vertices,
                    });
                }
            }
            for tri in &t.triangles {
                let vertices = tri.iter().map(|&[u, v]| maps.vertex(u, v)).collect();
                n.output.push(Primitive {
                    mode: gl::LINE_LOOP,
                    vertices,
                });
            }
        }
        _ => {
            for &(j, i0, i1) in &t.runs {
                let mut vertices = Vec::with_capacity(2 * (i1 - i0 + 1));
                for &u in &us[i0..=i1] {
                    vertices.push(maps.vertex(u, vs[j + 1]));
                    vertices.push(maps.vertex(u, vs[j]));
                }
                n.output.push(Primitive {
                    mode: gl::TRIANGLE_STRIP,
                    vertices,
                });
            }
            if !t.triangles.is_empty() {
                let vertices = t
                    .triangles
                    .iter()
                    .flatten()
                    .map(|&[u, v]| maps.vertex(u, v))
                    .collect();
                n.output.push(Primitive {
                    mode: gl::TRIANGLES,
                    vertices,
                });
            }
        }
    }
}
