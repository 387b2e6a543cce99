//! Vertices and primitives (OpenGL 1.5 §2.6–2.7, §2.10): glBegin/glEnd, the current colour,
//! normal and edge flag, glVertex, glRect. glEnd hands the vertices to [`crate::pipeline::draw`].

use super::enums;
use crate::gl::consts as gl;
use crate::gl::Context;
use crate::math::{vec3, vec4};
use crate::pipeline::{self, Mode, Vertex};

/// glBegin(mode).
pub(super) fn begin(c: &mut Context, mode: u32) {
    match enums::mode(mode) {
        None => c.set_error(gl::INVALID_ENUM),
        Some(m) => {
            c.vertices.clear();
            c.begin_materials.clear();
            c.begin = Some(m);
            c.color_in_begin = false;
            c.begun_in_list = c.list_depth > 0;
        }
    }
}

/// glEnd(): the primitive is drawn.
pub(super) fn end(c: &mut Context) {
    match c.begin.take() {
        None => c.set_error(gl::INVALID_OPERATION),
        Some(m) => {
            let vertices = std::mem::take(&mut c.vertices);
            c.draw(m, &vertices);
            c.vertices = vertices;
            // The material keeps the last colour the vertices gave it.
            if c.color_in_begin {
                c.color_in_begin = false;
                c.track_color_material();
            }
        }
    }
}

/// glVertex: outside glBegin/glEnd a vertex does nothing (it is undefined; ignoring is safe).
pub(super) fn vertex(c: &mut Context, x: f64, y: f64, z: f64, w: f64) {
    if c.begin.is_some() {
        c.push_vertex(x, y, z, w);
    }
}

/// glColor.
pub(super) fn color(c: &mut Context, r: f32, g: f32, b: f32, a: f32) {
    c.set_color([r, g, b, a]);
}

/// glNormal.
pub(super) fn normal(c: &mut Context, x: f64, y: f64, z: f64) {
    c.normal = vec3(x, y, z);
}

/// glIndex: the current colour index (no effect in RGBA mode; kept for glGet).
pub(super) fn index(c: &mut Context, index: f32) {
    c.index = index;
}

/// glEdgeFlag.
pub(super) fn edge_flag(c: &mut Context, flag: bool) {
    c.edge_flag = flag;
}

/// glRect = a polygon (x1, y1), (x2, y1), (x2, y2), (x1, y2) at z = 0.
pub(super) fn rect(c: &mut Context, x1: f64, y1: f64, x2: f64, y2: f64) {
    let corners = [(x1, y1), (x2, y1), (x2, y2), (x1, y2)];
    let vertices: Vec<Vertex> = corners
        .iter()
        .map(|&(x, y)| Vertex {
            position: vec4(x, y, 0.0, 1.0),
            color: c.color,
            normal: c.normal,
            edge_flag: true,
            tex: c.tex_coords(),
        })
        .collect();
    c.draw(Mode::Polygon, &vertices);
}

impl Context {
    /// glColor's effect: the current colour, clamped (NaN as 0). With colour material on it
    /// is copied into the material: at once outside glBegin/glEnd, per vertex inside.
    pub(in crate::gl) fn set_color(&mut self, c: [f32; 4]) {
        self.color = Context::clamped_color(c);
        if self.caps.color_material {
            if self.begin.is_some() {
                self.color_in_begin = true;
            } else {
                self.track_color_material();
            }
        }
    }

    /// A colour as glColor stores it: clamped to [0, 1], NaN as 0.
    pub(in crate::gl) fn clamped_color(c: [f32; 4]) -> [f32; 4] {
        // (written out, not array::map, which need not be inlined: this runs per glColor)
        let clamped = |c: f32| if c.is_nan() { 0.0 } else { c.clamp(0.0, 1.0) };
        [clamped(c[0]), clamped(c[1]), clamped(c[2]), clamped(c[3])]
    }

    /// glVertex's effect inside glBegin/glEnd: a vertex with the current colour, normal and
    /// edge flag.
    pub(in crate::gl) fn push_vertex(&mut self, x: f64, y: f64, z: f64, w: f64) {
        let v = Vertex {
            position: vec4(x, y, z, w),
            color: self.color,
            normal: self.normal,
            edge_flag: self.edge_flag,
            tex: self.tex_coords(),
        };
        self.vertices.push(v);
    }

    /// The current texture coordinates of every unit.
    #[inline]
    pub(in crate::gl) fn tex_coords(&self) -> [[f32; 4]; pipeline::MAX_TEXTURE_UNITS] {
        // (a loop, not array::from_fn, which need not be inlined: this runs per glVertex)
        let mut t = [pipeline::DEFAULT_TEX_COORD; pipeline::MAX_TEXTURE_UNITS];
        for (t, unit) in t.iter_mut().zip(&self.tex.units) {
            *t = unit.current;
        }
        t
    }

    /// [`Context::draw`] in render mode, with no glMaterial between glBegin and glEnd, of the
    /// vertices of any source.
    pub(in crate::gl) fn draw_from(&mut self, m: Mode, vertices: &impl pipeline::VertexSource) {
        debug_assert!(self.render_mode == gl::RENDER && self.begin_materials.len() <= 1);
        let derived = self.derived();
        pipeline::draw_source(
            &mut self.fb,
            &derived,
            &[],
            m,
            vertices,
            pipeline::threads(),
        );
        self.begin_materials.clear();
        self.material_pending = [0; 2];
    }

    /// [`Context::draw_from`] of the vertex sequence `sequence` of `vertices` (indices into
    /// them), each distinct vertex processed once.
    pub(in crate::gl) fn draw_indexed(&mut self, m: Mode, vertices: &[Vertex], sequence: &[u32]) {
        debug_assert!(self.render_mode == gl::RENDER && self.begin_materials.len() <= 1);
        let derived = self.derived();
        let threads = pipeline::threads();
        pipeline::draw_indexed(&mut self.fb, &derived, m, vertices, sequence, threads);
        self.begin_materials.clear();
        self.material_pending = [0; 2];
    }

    /// Draws `vertices` as `m` under the current state.
    pub(in crate::gl) fn draw(&mut self, m: Mode, vertices: &[Vertex]) {
        let derived = self.derived();
        if self.render_mode == gl::SELECT {
            // Selection draws nothing: the primitives only make hits.
            if let Some((lo, hi)) = pipeline::depth_extent(&derived, m, vertices) {
                self.select_hit(lo, hi);
            }
            self.material_pending = [0; 2];
            return;
        }
        if self.render_mode == gl::FEEDBACK {
            let mut out = Vec::new();
            let unit = self.tex.coordinate_unit(0);
            pipeline::feedback(&derived, m, vertices, &unit, &mut out);
            self.feedback_primitives(&out);
            self.material_pending = [0; 2];
            return;
        }
        if self.begin_materials.len() > 1 {
            // glMaterial between glBegin and glEnd: each run of vertices lit by its material.
            let last = self.materials;
            let has_stencil = !self.fb.stencil.is_empty();
            let runs: Vec<(usize, pipeline::Derived)> = std::mem::take(&mut self.begin_materials)
                .into_iter()
                .map(|(at, materials)| {
                    self.materials = materials;
                    (
                        at,
                        pipeline::Derived::new(self.pipeline_state(), has_stencil),
                    )
                })
                .collect();
            self.materials = last;
            pipeline::draw_derived_lit(
                &mut self.fb,
                &derived,
                &runs,
                m,
                vertices,
                pipeline::threads(),
            );
        } else {
            pipeline::draw_derived(&mut self.fb, &derived, m, vertices, pipeline::threads());
        }
        self.begin_materials.clear();
        self.material_pending = [0; 2];
    }
}
