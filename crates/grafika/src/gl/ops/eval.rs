//! Evaluators through the GL calls (OpenGL 1.3 §5.1): glMap1 and glMap2 define the maps
//! ([`crate::eval`]), glEnable(GL_MAP1_VERTEX_3 …) switches them on, glEvalCoord evaluates
//! every enabled map at a parameter and issues a vertex with the results — the colour, normal
//! and texture coordinates it makes are the vertex's, the current ones are left as they were —
//! and glMapGrid with glEvalMesh and glEvalPoint step through an evenly spaced grid, as Mesa
//! steps it (a single-precision parameter advanced by its step). GL_AUTO_NORMAL gives a
//! two-dimensional vertex map's vertices the normalized ∂p/∂u × ∂p/∂v. Colour-index maps are
//! kept and ignored (RGBA mode).

use crate::eval::{components, Map1, Map2, MAX_ORDER};
use crate::gl::consts as gl;
use crate::gl::Context;
use crate::math::vec3;

/// How many map targets each dimension has (GL_MAP1_COLOR_4 … GL_MAP1_VERTEX_4).
const TARGETS: usize = 9;

/// The arguments of glMap2 (boxed in the op: they are many).
#[derive(Clone, Debug, PartialEq)]
pub struct Map2Call {
    /// GL_MAP2_VERTEX_3 …
    pub target: u32,
    /// u₁, u₂.
    pub u: [f64; 2],
    /// The stride and order along u.
    pub u_layout: [i32; 2],
    /// v₁, v₂.
    pub v: [f64; 2],
    /// The stride and order along v.
    pub v_layout: [i32; 2],
    /// The control points' values.
    pub points: Vec<f64>,
}

/// The evaluator state of a context.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Evaluators {
    pub(crate) map1: [Option<Map1>; TARGETS],
    pub(crate) map2: [Option<Map2>; TARGETS],
    pub(crate) enabled1: [bool; TARGETS],
    pub(crate) enabled2: [bool; TARGETS],
    pub(crate) auto_normal: bool,
    /// glMapGrid1: n, u₁, u₂.
    pub(crate) grid1: (i32, f32, f32),
    /// glMapGrid2: n_u, u₁, u₂, n_v, v₁, v₂.
    pub(crate) grid2: (i32, f32, f32, i32, f32, f32),
}

/// The index of a map target among its dimension's nine, and whether it is two-dimensional.
pub(crate) fn map_index(target: u32) -> Option<(usize, bool)> {
    if (gl::MAP1_COLOR_4..=gl::MAP1_VERTEX_4).contains(&target) {
        Some(((target - gl::MAP1_COLOR_4) as usize, false))
    } else if (gl::MAP2_COLOR_4..=gl::MAP2_VERTEX_4).contains(&target) {
        Some(((target - gl::MAP2_COLOR_4) as usize, true))
    } else {
        None
    }
}

/// Indices of the targets (same for both dimensions).
const COLOR: usize = 0;
const NORMAL: usize = 2;
const TEXTURE_1: usize = 3;
const VERTEX_3: usize = 7;
const VERTEX_4: usize = 8;

impl Default for Evaluators {
    fn default() -> Evaluators {
        Evaluators {
            map1: Default::default(),
            map2: Default::default(),
            enabled1: [false; TARGETS],
            enabled2: [false; TARGETS],
            auto_normal: false,
            grid1: (1, 0.0, 1.0),
            grid2: (1, 0.0, 1.0, 1, 0.0, 1.0),
        }
    }
}

/// glMap1(target, u1, u2, stride, order, points).
pub(super) fn map1(
    c: &mut Context,
    target: u32,
    u1: f64,
    u2: f64,
    stride: i32,
    order: i32,
    points: Vec<f64>,
) {
    let Some((k, false)) = map_index(target) else {
        return c.set_error(gl::INVALID_ENUM);
    };
    if stride < 0 || order < 0 {
        return c.set_error(gl::INVALID_VALUE);
    }
    match Map1::new(target, (u1, u2), stride as usize, order as usize, &points) {
        Ok(m) => c.eval.map1[k] = Some(m),
        Err(e) => c.set_error(e),
    }
}

/// glMap2(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points).
#[allow(clippy::boxed_local)] // the op table stores the arguments boxed
pub(super) fn map2(c: &mut Context, a: Box<Map2Call>) {
    let Some((k, true)) = map_index(a.target) else {
        return c.set_error(gl::INVALID_ENUM);
    };
    if a.u_layout.iter().chain(&a.v_layout).any(|&n| n < 0) {
        return c.set_error(gl::INVALID_VALUE);
    }
    let layout = |l: [i32; 2]| (l[0] as usize, l[1] as usize);
    match Map2::new(
        a.target,
        (a.u[0], a.u[1]),
        layout(a.u_layout),
        (a.v[0], a.v[1]),
        layout(a.v_layout),
        &a.points,
    ) {
        Ok(m) => c.eval.map2[k] = Some(m),
        Err(e) => c.set_error(e),
    }
}

/// glMapGrid1(n, u1, u2).
pub(super) fn map_grid1(c: &mut Context, n: i32, u1: f32, u2: f32) {
    if n < 1 {
        return c.set_error(gl::INVALID_VALUE);
    }
    c.eval.grid1 = (n, u1, u2);
}

/// glMapGrid2(nu, u1, u2, nv, v1, v2).
pub(super) fn map_grid2(c: &mut Context, nu: i32, u1: f32, u2: f32, nv: i32, v1: f32, v2: f32) {
    if nu < 1 || nv < 1 {
        return c.set_error(gl::INVALID_VALUE);
    }
    c.eval.grid2 = (nu, u1, u2, nv, v1, v2);
}

/// glEvalCoord1(u).
pub(super) fn eval_coord1(c: &mut Context, u: f64) {
    c.eval_at(u, None);
}

/// glEvalCoord2(u, v).
pub(super) fn eval_coord2(c: &mut Context, u: f64, v: f64) {
    c.eval_at(u, Some(v));
}

/// glEvalPoint1(i): glEvalCoord1 at grid point i.
pub(super) fn eval_point1(c: &mut Context, i: i32) {
    let (n, u1, u2) = c.eval.grid1;
    let du = (u2 - u1) / n as f32;
    c.eval_at(f64::from(u1 + i as f32 * du), None);
}

/// glEvalPoint2(i, j).
pub(super) fn eval_point2(c: &mut Context, i: i32, j: i32) {
    let (nu, u1, u2, nv, v1, v2) = c.eval.grid2;
    let (du, dv) = ((u2 - u1) / nu as f32, (v2 - v1) / nv as f32);
    let (u, v) = (u1 + i as f32 * du, v1 + j as f32 * dv);
    c.eval_at(f64::from(u), Some(f64::from(v)));
}

/// The most grid points one glEvalMesh evaluates: the specification bounds neither range, so
/// glEvalMesh2(…, 0, 2³¹ − 1, 0, 2³¹ − 1) would run for centuries; beyond this it sets
/// GL_OUT_OF_MEMORY and draws nothing, in bounded time.
pub const MAX_MESH_POINTS: i64 = 1 << 22;

/// The points of the mesh i1..=i2 × j1..=j2 (0 when a range is empty).
fn mesh_points(i1: i32, i2: i32, j1: i32, j2: i32) -> i64 {
    let span = |a: i32, b: i32| (i64::from(b) - i64::from(a) + 1).max(0);
    span(i1, i2) * span(j1, j2)
}

/// glEvalMesh1(mode, i1, i2): GL_POINT or GL_LINE.
pub(super) fn eval_mesh1(c: &mut Context, mode: u32, i1: i32, i2: i32) {
    let prim = match mode {
        gl::POINT => gl::POINTS,
        gl::LINE => gl::LINE_STRIP,
        _ => return c.set_error(gl::INVALID_ENUM),
    };
    if mesh_points(i1, i2, 0, 0) > MAX_MESH_POINTS {
        return c.set_error(gl::OUT_OF_MEMORY);
    }
    let (n, u1, u2) = c.eval.grid1;
    let du = (u2 - u1) / n as f32;
    let mut u = u1 + i1 as f32 * du;
    // Straight to the handlers: a list compiling this call records it, not its parts.
    super::vertex::begin(c, prim);
    for _ in i1..=i2 {
        c.eval_at(f64::from(u), None);
        u += du;
    }
    super::vertex::end(c);
}

/// glEvalMesh2(mode, i1, i2, j1, j2): GL_POINT, GL_LINE (the grid's lines in u, then in v) or
/// GL_FILL (a triangle strip per row).
pub(super) fn eval_mesh2(c: &mut Context, mode: u32, i1: i32, i2: i32, j1: i32, j2: i32) {
    if !matches!(mode, gl::POINT | gl::LINE | gl::FILL) {
        return c.set_error(gl::INVALID_ENUM);
    }
    match mesh_points(i1, i2, j1, j2) {
        // An empty range draws nothing (the loops over the other one would draw empty strips).
        0 => return,
        n if n > MAX_MESH_POINTS => return c.set_error(gl::OUT_OF_MEMORY),
        _ => {}
    }
    let (nu, gu1, gu2, nv, gv1, gv2) = c.eval.grid2;
    let (du, dv) = ((gu2 - gu1) / nu as f32, (gv2 - gv1) / nv as f32);
    let (u1, v1) = (gu1 + i1 as f32 * du, gv1 + j1 as f32 * dv);
    let at = |c: &mut Context, u: f32, v: f32| c.eval_at(f64::from(u), Some(f64::from(v)));
    match mode {
        gl::POINT => {
            super::vertex::begin(c, gl::POINTS);
            let mut v = v1;
            for _ in j1..=j2 {
                let mut u = u1;
                for _ in i1..=i2 {
                    at(c, u, v);
                    u += du;
                }
                v += dv;
            }
            super::vertex::end(c);
        }
        gl::LINE => {
            let mut v = v1;
            for _ in j1..=j2 {
                super::vertex::begin(c, gl::LINE_STRIP);
                let mut u = u1;
                for _ in i1..=i2 {
                    at(c, u, v);
                    u += du;
                }
                super::vertex::end(c);
                v += dv;
            }
            let mut u = u1;
            for _ in i1..=i2 {
                super::vertex::begin(c, gl::LINE_STRIP);
                let mut v = v1;
                for _ in j1..=j2 {
                    at(c, u, v);
                    v += dv;
                }
                super::vertex::end(c);
                u += du;
            }
        }
        _ => {
            let mut v = v1;
            for _ in j1..j2 {
                super::vertex::begin(c, gl::TRIANGLE_STRIP);
                let mut u = u1;
                for _ in i1..=i2 {
                    at(c, u, v);
                    at(c, u, v + dv);
                    u += du;
                }
                super::vertex::end(c);
                v += dv;
            }
        }
    }
}

impl Context {
    /// glEvalCoord's effect: the enabled maps (of one dimension, or two with `v`) evaluated at
    /// the parameters and a vertex issued with their values, when a vertex map is enabled;
    /// the current colour, normal and texture coordinates are kept.
    fn eval_at(&mut self, u: f64, v: Option<f64>) {
        let e = &self.eval;
        let (enabled, one, two) = match v {
            None => (&e.enabled1, Some(&e.map1), None),
            Some(_) => (&e.enabled2, None, Some(&e.map2)),
        };
        let on = |k: usize| {
            enabled[k]
                && match (one, two) {
                    (Some(m), _) => m[k].is_some(),
                    (_, Some(m)) => m[k].is_some(),
                    _ => false,
                }
        };
        let value = |k: usize| -> Vec<f64> {
            match (one, two, v) {
                (Some(m), _, _) => m[k].as_ref().expect("enabled").eval(u),
                (_, Some(m), Some(v)) => m[k].as_ref().expect("enabled").eval(u, v),
                _ => Vec::new(),
            }
        };
        let vertex = if on(VERTEX_4) {
            VERTEX_4
        } else if on(VERTEX_3) {
            VERTEX_3
        } else {
            return;
        };
        let p = value(vertex);
        let color = on(COLOR).then(|| value(COLOR));
        let tex = (TEXTURE_1..TEXTURE_1 + 4)
            .rev()
            .find(|&k| on(k))
            .map(&value);
        let normal = match (v, self.eval.auto_normal) {
            (Some(v), true) => {
                let m = self.eval.map2[vertex].as_ref().expect("enabled");
                let (du, dv) = m.partials(u, v);
                // With four components the normal is that of the projected point x/w: the
                // quotient rule on each partial.
                let d3 = |d: &[f64]| {
                    if p.len() == 4 && p[3] != 0.0 {
                        let w = p[3];
                        vec3(
                            (d[0] * w - p[0] * d[3]) / (w * w),
                            (d[1] * w - p[1] * d[3]) / (w * w),
                            (d[2] * w - p[2] * d[3]) / (w * w),
                        )
                    } else {
                        vec3(d[0], d[1], d[2])
                    }
                };
                let n = d3(&du).cross(d3(&dv));
                Some(n.normalized().unwrap_or(n))
            }
            _ => on(NORMAL).then(|| {
                let n = value(NORMAL);
                vec3(n[0], n[1], n[2])
            }),
        };
        let saved = (self.color, self.normal, self.tex.units[0].current);
        if let Some(c) = color {
            self.color = Context::clamped_color([c[0], c[1], c[2], c[3]].map(|x| x as f32));
        }
        if let Some(n) = normal {
            self.normal = n;
        }
        if let Some(t) = tex {
            let mut coords = crate::pipeline::DEFAULT_TEX_COORD;
            for (o, &x) in coords.iter_mut().zip(&t) {
                *o = x as f32;
            }
            self.tex.units[0].current = coords;
        }
        let w = if p.len() == 4 { p[3] } else { 1.0 };
        if self.begin.is_some() {
            self.push_vertex(p[0], p[1], p[2], w);
        }
        (self.color, self.normal, self.tex.units[0].current) = saved;
    }

    /// glGetMap{dfi}v(target, query): the control points (GL_COEFF), orders (GL_ORDER) or
    /// domain (GL_DOMAIN) of a map; empty with the GL error for a bad enum. A map never
    /// defined answers as GL's initial one: order 1, domain [0, 1], its initial point.
    pub fn get_mapdv(&mut self, target: u32, query: u32) -> Vec<f64> {
        let Some((k, two)) = map_index(target) else {
            self.set_error(gl::INVALID_ENUM);
            return Vec::new();
        };
        let initial = || -> Vec<f64> {
            let n = components(target).unwrap_or(4);
            match k {
                COLOR => vec![1.0; 4],
                NORMAL => vec![0.0, 0.0, 1.0],
                VERTEX_3 => vec![0.0; 3],
                VERTEX_4 => vec![0.0, 0.0, 0.0, 1.0],
                1 => vec![1.0],
                _ => {
                    let mut t = vec![0.0; n];
                    if n == 4 {
                        t[3] = 1.0;
                    }
                    t
                }
            }
        };
        let out = match (two, query) {
            (false, gl::COEFF) => self.eval.map1[k]
                .as_ref()
                .map_or_else(initial, |m| m.points.concat()),
            (false, gl::ORDER) => vec![self.eval.map1[k]
                .as_ref()
                .map_or(1.0, |m| m.points.len() as f64)],
            (false, gl::DOMAIN) => self.eval.map1[k]
                .as_ref()
                .map_or(vec![0.0, 1.0], |m| vec![m.u.0, m.u.1]),
            (true, gl::COEFF) => self.eval.map2[k]
                .as_ref()
                .map_or_else(initial, |m| m.points.concat().concat()),
            (true, gl::ORDER) => self.eval.map2[k].as_ref().map_or(vec![1.0, 1.0], |m| {
                vec![m.points.len() as f64, m.points[0].len() as f64]
            }),
            (true, gl::DOMAIN) => self.eval.map2[k]
                .as_ref()
                .map_or(vec![0.0, 1.0, 0.0, 1.0], |m| {
                    vec![m.u.0, m.u.1, m.v.0, m.v.1]
                }),
            _ => {
                self.set_error(gl::INVALID_ENUM);
                return Vec::new();
            }
        };
        out
    }

    /// The evaluator values of glGet (`None` for another `pname`).
    pub(crate) fn eval_state(&self, pname: u32) -> Option<Vec<f64>> {
        let e = &self.eval;
        Some(match pname {
            gl::MAP1_GRID_DOMAIN => vec![e.grid1.1.into(), e.grid1.2.into()],
            gl::MAP1_GRID_SEGMENTS => vec![e.grid1.0.into()],
            gl::MAP2_GRID_DOMAIN => vec![
                e.grid2.1.into(),
                e.grid2.2.into(),
                e.grid2.4.into(),
                e.grid2.5.into(),
            ],
            gl::MAP2_GRID_SEGMENTS => vec![e.grid2.0.into(), e.grid2.3.into()],
            gl::MAX_EVAL_ORDER => vec![MAX_ORDER as f64],
            _ => return None,
        })
    }

    /// The enable flag of a map target or GL_AUTO_NORMAL.
    pub(in crate::gl) fn eval_cap_mut(&mut self, cap: u32) -> Option<&mut bool> {
        if cap == gl::AUTO_NORMAL {
            return Some(&mut self.eval.auto_normal);
        }
        match map_index(cap)? {
            (k, false) => Some(&mut self.eval.enabled1[k]),
            (k, true) => Some(&mut self.eval.enabled2[k]),
        }
    }

    /// glMap2 with C's arguments.
    #[allow(clippy::too_many_arguments)]
    pub fn map2d(
        &mut self,
        target: u32,
        (u1, u2, ustride, uorder): (f64, f64, i32, i32),
        (v1, v2, vstride, vorder): (f64, f64, i32, i32),
        points: &[f64],
    ) {
        self.map2_call(Map2Call {
            target,
            u: [u1, u2],
            u_layout: [ustride, uorder],
            v: [v1, v2],
            v_layout: [vstride, vorder],
            points: points.to_vec(),
        });
    }
}
