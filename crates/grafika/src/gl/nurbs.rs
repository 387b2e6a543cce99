//! GLU's NURBS renderer (GLU 1.3 §7): a [`Nurbs`] object holds the properties (sampling
//! method and tolerances, display mode, culling, the sampling matrices, renderer or
//! tessellator mode) and what is between gluBeginCurve and gluEndCurve or gluBeginSurface and
//! gluEndSurface: NURBS curves of each GL_MAP1 type, NURBS surfaces of each GL_MAP2 type, and
//! trimming loops of piecewise-linear and NURBS curves (GLU_MAP1_TRIM_2/3). The end call draws
//! ([`Context::glu_end_curve`](crate::gl::Context::glu_end_curve), [`Context::glu_end_surface`](crate::gl::Context::glu_end_surface)) with the algorithms of
//! [`crate::nurbs`]:
//!
//! 1. each curve or surface is cut into Bézier pieces at the union of all its block's
//!    breakpoints, so every type has a piece over the same spans;
//! 2. each vertex piece is sampled by the sampling method (a column or row of surface pieces
//!    takes the largest count of its pieces, so neighbouring pieces share their grid lines and
//!    meet without cracks; at most 1024 steps a piece and direction);
//! 3. the trimming loops are sampled (a NURBS trimming piece as finely as the surface's grid)
//!    and the domain tiled ([`crate::nurbs::trim::tile`]);
//! 4. in renderer mode each piece is drawn as SGI's GLU draws it, through the GL evaluators:
//!    glPushAttrib(GL_EVAL_BIT), glMap1/glMap2 and glEnable for each type, then glMapGrid and
//!    glEvalMesh (GL_LINE for curves; GL_FILL for whole cells of a surface, glEvalCoord2 in
//!    GL_TRIANGLES for the cut ones, or their outlines for GLU_OUTLINE_POLYGON; the pieces'
//!    borders and the trimming curves for GLU_OUTLINE_PATCH), glPopAttrib — so GL_AUTO_NORMAL
//!    and the current state apply as they do there;
//! 5. in tessellator mode (GLU_NURBS_TESSELLATOR) the same primitives are evaluated here and
//!    kept in [`Nurbs::output`] (vertices in object coordinates, the normal of a surface from its
//!    normal map or its partial derivatives), for the GLU_NURBS_BEGIN … END callbacks.
//!
//! Misuse is reported as GLU does, as GLU_NURBS_ERRORn ([`nurbs_error`]) or GLU_INVALID_ENUM /
//! GLU_INVALID_VALUE, kept for [`Nurbs::take_errors`]; a block with an error draws nothing.

mod draw;
#[cfg(test)]
mod tests;

use super::consts as gl;
use super::glu_consts::*;
use crate::math::Mat4;
use crate::nurbs::{check_knots, Sampling};

/// The GLU error code of GLU_NURBS_ERRORn.
pub fn nurbs_error(n: u32) -> u32 {
    GLU_NURBS_ERROR1 - 1 + n
}

/// gluErrorString's text of GLU_NURBS_ERROR1 … 37 (GLU's words).
pub fn nurbs_error_string(code: u32) -> Option<&'static str> {
    const TEXT: [&str; 37] = [
        "spline order un-supported",
        "too few knots",
        "valid knot range is empty",
        "decreasing knot sequence knot",
        "knot multiplicity greater than order of spline",
        "gluEndCurve() must follow gluBeginCurve()",
        "gluBeginCurve() must precede gluEndCurve()",
        "missing or extra geometric data",
        "can't draw piecewise linear trimming curves",
        "missing or extra domain data",
        "missing or extra domain data",
        "gluEndTrim() must precede gluEndSurface()",
        "gluBeginSurface() must precede gluEndSurface()",
        "curve of improper type passed as trim curve",
        "gluBeginSurface() must precede gluBeginTrim()",
        "gluEndTrim() must follow gluBeginTrim()",
        "gluBeginTrim() must precede gluEndTrim()",
        "invalid or missing trim curve",
        "gluBeginTrim() must precede gluPwlCurve()",
        "piecewise linear trimming curve referenced twice",
        "piecewise linear trimming curve and nurbs curve mixed",
        "improper usage of trim data type",
        "nurbs curve referenced twice",
        "nurbs curve and piecewise linear trimming curve mixed",
        "nurbs surface referenced twice",
        "invalid property",
        "gluEndSurface() must follow gluBeginSurface()",
        "intersecting or misoriented trim curves",
        "intersecting trim curves",
        "UNUSED",
        "unconnected trim curves",
        "unknown knot error",
        "negative vertex count encountered",
        "negative byte-stride encounteed",
        "unknown type descriptor",
        "null control point reference",
        "duplicate point on piecewise linear trimming curve",
    ];
    let n = code.checked_sub(GLU_NURBS_ERROR1)? as usize;
    TEXT.get(n).copied()
}

/// One vertex of the tessellator mode's output.
#[derive(Clone, Debug, PartialEq)]
pub struct Vertex {
    /// The position (object coordinates; a rational one divided by its w).
    pub position: [f32; 3],
    /// The normal (surfaces only).
    pub normal: Option<[f32; 3]>,
    /// The colour, from a GL_MAP1/2_COLOR_4 curve or surface.
    pub color: Option<[f32; 4]>,
    /// The texture coordinates (1 to 4), from a GL_MAP1/2_TEXTURE_COORD_n curve or surface.
    pub tex: Option<Vec<f32>>,
}

/// A primitive of the tessellator mode (GLU_NURBS_BEGIN(mode), its vertices, GLU_NURBS_END).
#[derive(Clone, Debug, PartialEq)]
pub struct Primitive {
    /// GL_LINE_STRIP, GL_LINE_LOOP, GL_TRIANGLES or GL_TRIANGLE_STRIP.
    pub mode: u32,
    /// Its vertices.
    pub vertices: Vec<Vertex>,
}

/// A NURBS curve as given: its type, knots, order and control points (each of the type's
/// components).
#[derive(Clone, Debug, PartialEq)]
struct Curve {
    kind: u32,
    knots: Vec<f64>,
    order: usize,
    points: Vec<Vec<f64>>,
}

/// A NURBS surface as given.
#[derive(Clone, Debug, PartialEq)]
struct Surface {
    kind: u32,
    u_knots: Vec<f64>,
    u_order: usize,
    v_knots: Vec<f64>,
    v_order: usize,
    /// `points[i][j]`: i along u (s), j along v (t).
    points: Vec<Vec<Vec<f64>>>,
}

/// A piece of a trimming loop.
#[derive(Clone, Debug, PartialEq)]
enum TrimPiece {
    /// gluPwlCurve: the points in (u, v), homogeneous coordinates divided out.
    Pwl(Vec<[f64; 2]>),
    /// gluNurbsCurve of GLU_MAP1_TRIM_2 or _3.
    Nurbs(Curve),
}

/// What is between gluBeginSurface and gluEndSurface.
#[derive(Clone, Debug, Default, PartialEq)]
struct SurfaceBlock {
    surfaces: Vec<Surface>,
    loops: Vec<Vec<TrimPiece>>,
    /// Within gluBeginTrim: the loop being given.
    trim: Option<Vec<TrimPiece>>,
    /// Whether no error has been found in the block.
    valid: bool,
}

/// A GLU NURBS object (gluNewNurbsRenderer).
#[derive(Clone, Debug, PartialEq)]
pub struct Nurbs {
    /// GLU_SAMPLING_METHOD: GLU_PATH_LENGTH (the default), GLU_PARAMETRIC_ERROR,
    /// GLU_DOMAIN_DISTANCE, GLU_OBJECT_PATH_LENGTH or GLU_OBJECT_PARAMETRIC_ERROR.
    pub sampling_method: u32,
    /// GLU_SAMPLING_TOLERANCE: the largest length between samples, in pixels (50).
    pub sampling_tolerance: f32,
    /// GLU_PARAMETRIC_TOLERANCE: the largest distance to the true curve, in pixels (0.5).
    pub parametric_tolerance: f32,
    /// GLU_U_STEP and GLU_V_STEP: samples per unit of parameter for GLU_DOMAIN_DISTANCE (100).
    pub steps: [f32; 2],
    /// GLU_DISPLAY_MODE: GLU_FILL (the default), GLU_OUTLINE_POLYGON or GLU_OUTLINE_PATCH.
    pub display_mode: u32,
    /// GLU_CULLING: pieces wholly outside the view volume are left out.
    pub culling: bool,
    /// GLU_AUTO_LOAD_MATRIX: the sampling matrices are the context's at each end call (true),
    /// or the ones gluLoadSamplingMatrices gave.
    pub auto_load_matrix: bool,
    /// GLU_NURBS_MODE: GLU_NURBS_RENDERER (the default) draws; GLU_NURBS_TESSELLATOR keeps the
    /// primitives in [`Nurbs::output`].
    pub mode: u32,
    /// The tessellator mode's primitives, in order (the caller takes them).
    pub output: Vec<Primitive>,
    /// gluLoadSamplingMatrices: projection × modelview and the viewport.
    loaded: (Mat4, [i32; 4]),
    curve: Option<(Vec<Curve>, bool)>,
    surface: Option<SurfaceBlock>,
    errors: Vec<u32>,
}

impl Default for Nurbs {
    fn default() -> Nurbs {
        Nurbs::new()
    }
}

/// The number of components of a NURBS curve type (GL_MAP1_* and GLU_MAP1_TRIM_2/3) or
/// surface type (GL_MAP2_*); colour index maps are taken and ignored, as RGBA mode does.
pub fn components(kind: u32) -> Option<usize> {
    match kind {
        GLU_MAP1_TRIM_2 => Some(2),
        GLU_MAP1_TRIM_3 => Some(3),
        _ => crate::eval::components(kind),
    }
}

/// The control points of a curve or a row: `count` points `stride` values apart, `k` each.
fn gather(data: &[f32], count: usize, stride: usize, k: usize) -> Option<Vec<Vec<f64>>> {
    if count == 0 || data.len() < (count - 1) * stride + k {
        return None;
    }
    Some(
        (0..count)
            .map(|i| {
                data[i * stride..i * stride + k]
                    .iter()
                    .map(|&v| f64::from(v))
                    .collect()
            })
            .collect(),
    )
}

impl Nurbs {
    /// A NURBS object with GLU's defaults.
    pub fn new() -> Nurbs {
        Nurbs {
            sampling_method: GLU_PATH_LENGTH,
            sampling_tolerance: 50.0,
            parametric_tolerance: 0.5,
            steps: [100.0, 100.0],
            display_mode: GLU_FILL,
            culling: false,
            auto_load_matrix: true,
            mode: GLU_NURBS_RENDERER,
            output: Vec::new(),
            loaded: (Mat4::identity(), [0, 0, 1, 1]),
            curve: None,
            surface: None,
            errors: Vec::new(),
        }
    }

    /// The errors found since the last call, oldest first (GLU error codes, for the
    /// GLU_NURBS_ERROR callback).
    pub fn take_errors(&mut self) -> Vec<u32> {
        std::mem::take(&mut self.errors)
    }

    fn error(&mut self, n: u32) {
        self.errors.push(nurbs_error(n));
    }

    /// Marks the open block as failed.
    fn invalidate(&mut self) {
        if let Some(s) = self.surface.as_mut() {
            s.valid = false;
        } else if let Some(c) = self.curve.as_mut() {
            c.1 = false;
        }
    }

    /// gluNurbsProperty(property, value).
    pub fn set_property(&mut self, property: u32, value: f32) {
        let as_enum = |v: f32| v as u32;
        match property {
            GLU_AUTO_LOAD_MATRIX => self.auto_load_matrix = value != 0.0,
            GLU_CULLING => self.culling = value != 0.0,
            GLU_SAMPLING_METHOD => match as_enum(value) {
                m @ (GLU_PATH_LENGTH | GLU_PARAMETRIC_ERROR | GLU_DOMAIN_DISTANCE)
                    if value == m as f32 =>
                {
                    self.sampling_method = m
                }
                m @ (GLU_OBJECT_PATH_LENGTH | GLU_OBJECT_PARAMETRIC_ERROR) if value == m as f32 => {
                    // as GLU: object space turns the automatic matrices off
                    self.sampling_method = m;
                    self.auto_load_matrix = false;
                    self.loaded = (Mat4::identity(), [0, 0, 1, 1]);
                }
                _ => self.errors.push(GLU_INVALID_VALUE),
            },
            GLU_SAMPLING_TOLERANCE => self.sampling_tolerance = value,
            GLU_PARAMETRIC_TOLERANCE => self.parametric_tolerance = value,
            GLU_DISPLAY_MODE => match as_enum(value) {
                m @ (GLU_FILL | GLU_OUTLINE_POLYGON | GLU_OUTLINE_PATCH) if value == m as f32 => {
                    self.display_mode = m
                }
                _ => self.errors.push(GLU_INVALID_VALUE),
            },
            GLU_U_STEP => self.steps[0] = value,
            GLU_V_STEP => self.steps[1] = value,
            GLU_NURBS_MODE => match as_enum(value) {
                m @ (GLU_NURBS_RENDERER | GLU_NURBS_TESSELLATOR) if value == m as f32 => {
                    self.mode = m
                }
                _ => self.errors.push(GLU_INVALID_ENUM),
            },
            _ => self.errors.push(GLU_INVALID_ENUM),
        }
    }

    /// gluGetNurbsProperty(property); `None` (and GLU_INVALID_ENUM) for another property.
    pub fn property(&mut self, property: u32) -> Option<f32> {
        Some(match property {
            GLU_AUTO_LOAD_MATRIX => f32::from(u8::from(self.auto_load_matrix)),
            GLU_CULLING => f32::from(u8::from(self.culling)),
            GLU_SAMPLING_METHOD => self.sampling_method as f32,
            GLU_SAMPLING_TOLERANCE => self.sampling_tolerance,
            GLU_PARAMETRIC_TOLERANCE => self.parametric_tolerance,
            GLU_DISPLAY_MODE => self.display_mode as f32,
            GLU_U_STEP => self.steps[0],
            GLU_V_STEP => self.steps[1],
            GLU_NURBS_MODE => self.mode as f32,
            _ => {
                self.errors.push(GLU_INVALID_ENUM);
                return None;
            }
        })
    }

    /// gluLoadSamplingMatrices(model, perspective, viewport): the matrices (column-major) the
    /// sampling uses while GLU_AUTO_LOAD_MATRIX is false.
    pub fn load_sampling_matrices(
        &mut self,
        model: &[f32; 16],
        perspective: &[f32; 16],
        viewport: [i32; 4],
    ) {
        let pm = Mat4::from_gl(perspective.map(f64::from)) * Mat4::from_gl(model.map(f64::from));
        self.loaded = (pm, viewport);
    }

    /// How the sampling counts steps (the tolerance halved for surfaces, as GLU halves it).
    fn sampling(&self, surface: bool, direction: usize) -> Sampling {
        let t = f64::from(self.sampling_tolerance) / if surface { 2.0 } else { 1.0 };
        match self.sampling_method {
            GLU_PARAMETRIC_ERROR | GLU_OBJECT_PARAMETRIC_ERROR => {
                Sampling::ParametricError(f64::from(self.parametric_tolerance))
            }
            GLU_DOMAIN_DISTANCE => Sampling::Domain(f64::from(self.steps[direction])),
            _ => Sampling::PathLength(t),
        }
    }

    /// Whether the sampling is in object space (no matrices).
    fn object_space(&self) -> bool {
        matches!(
            self.sampling_method,
            GLU_OBJECT_PATH_LENGTH | GLU_OBJECT_PARAMETRIC_ERROR | GLU_DOMAIN_DISTANCE
        )
    }

    /// gluBeginCurve.
    pub fn begin_curve(&mut self) {
        if self.curve.is_some() {
            self.error(6);
        }
        self.curve = Some((Vec::new(), true));
    }

    /// gluBeginSurface.
    pub fn begin_surface(&mut self) {
        if self.surface.is_some() {
            self.error(27);
        }
        self.surface = Some(SurfaceBlock {
            valid: true,
            ..SurfaceBlock::default()
        });
    }

    /// gluBeginTrim.
    pub fn begin_trim(&mut self) {
        let Some(s) = self.surface.as_mut() else {
            return self.error(15);
        };
        if s.trim.is_some() {
            self.error(16);
            self.end_trim();
        }
        if let Some(s) = self.surface.as_mut() {
            s.trim = Some(Vec::new());
        }
    }

    /// gluEndTrim.
    pub fn end_trim(&mut self) {
        let Some(s) = self.surface.as_mut() else {
            return self.error(17);
        };
        match s.trim.take() {
            None => self.error(17),
            Some(lp) if lp.is_empty() => {
                s.valid = false;
                self.error(18);
            }
            Some(lp) => s.loops.push(lp),
        }
    }

    /// gluPwlCurve(count, data, stride, type): a piecewise-linear trimming curve of `count`
    /// points `stride` floats apart (GLU_MAP1_TRIM_2, or _3 homogeneous).
    pub fn pwl_curve(&mut self, count: i32, data: &[f32], stride: i32, kind: u32) {
        let in_trim = self.surface.as_ref().is_some_and(|s| s.trim.is_some());
        if !in_trim {
            self.invalidate();
            return self.error(19);
        }
        let k = match kind {
            GLU_MAP1_TRIM_2 => 2,
            GLU_MAP1_TRIM_3 => 3,
            _ => {
                self.invalidate();
                return self.error(14);
            }
        };
        if count < 0 || stride < 0 {
            self.invalidate();
            return self.error(if count < 0 { 33 } else { 34 });
        }
        let Some(points) = gather(data, count as usize, stride as usize, k) else {
            self.invalidate();
            return self.error(36);
        };
        let points: Vec<[f64; 2]> = points
            .iter()
            .map(|p| {
                if k == 3 {
                    [p[0] / p[2], p[1] / p[2]]
                } else {
                    [p[0], p[1]]
                }
            })
            .collect();
        if let Some(t) = self.surface.as_mut().and_then(|s| s.trim.as_mut()) {
            t.push(TrimPiece::Pwl(points));
        }
    }

    /// gluNurbsCurve(knots, stride, points, order, type): a curve of a GL_MAP1 type within
    /// gluBeginCurve, or a trimming curve (GLU_MAP1_TRIM_2/3) within gluBeginTrim.
    pub fn nurbs_curve(&mut self, knots: &[f32], stride: i32, data: &[f32], order: i32, kind: u32) {
        let in_trim = self.surface.as_ref().is_some_and(|s| s.trim.is_some());
        if !in_trim && self.curve.is_none() {
            // a stray curve begins a curve block (GLU also ends it at once; here the next
            // gluEndCurve draws it)
            self.begin_curve();
        }
        let trim_kind = matches!(kind, GLU_MAP1_TRIM_2 | GLU_MAP1_TRIM_3);
        let Some(k) = components(kind).filter(|_| trim_kind == in_trim) else {
            self.invalidate();
            return self.error(if in_trim { 14 } else { 35 });
        };
        if stride < 0 || order < 0 {
            self.invalidate();
            return self.error(34);
        }
        let knots: Vec<f64> = knots.iter().map(|&k| f64::from(k)).collect();
        if let Err(e) = check_knots(&knots, order as usize) {
            self.invalidate();
            return self.error(e.number());
        }
        let count = knots.len() - order as usize;
        let Some(points) = gather(data, count, stride as usize, k) else {
            self.invalidate();
            return self.error(36);
        };
        let curve = Curve {
            kind,
            knots,
            order: order as usize,
            points,
        };
        if in_trim {
            if let Some(t) = self.surface.as_mut().and_then(|s| s.trim.as_mut()) {
                t.push(TrimPiece::Nurbs(curve));
            }
        } else if let Some((curves, _)) = self.curve.as_mut() {
            curves.push(curve);
        }
    }

    /// gluNurbsSurface(s_knots, t_knots, s_stride, t_stride, points, s_order, t_order, type).
    #[allow(clippy::too_many_arguments)]
    pub fn nurbs_surface(
        &mut self,
        s_knots: &[f32],
        t_knots: &[f32],
        s_stride: i32,
        t_stride: i32,
        data: &[f32],
        s_order: i32,
        t_order: i32,
        kind: u32,
    ) {
        if self.surface.is_none() {
            // as for a stray curve: the next gluEndSurface draws it
            self.begin_surface();
        }
        let Some(k) =
            components(kind).filter(|_| (gl::MAP2_COLOR_4..=gl::MAP2_VERTEX_4).contains(&kind))
        else {
            self.invalidate();
            return self.error(35);
        };
        if s_stride < 0 || t_stride < 0 || s_order < 0 || t_order < 0 {
            self.invalidate();
            return self.error(34);
        }
        let u_knots: Vec<f64> = s_knots.iter().map(|&k| f64::from(k)).collect();
        let v_knots: Vec<f64> = t_knots.iter().map(|&k| f64::from(k)).collect();
        for (kn, o) in [(&u_knots, s_order), (&v_knots, t_order)] {
            if let Err(e) = check_knots(kn, o as usize) {
                self.invalidate();
                return self.error(e.number());
            }
        }
        let (nu, nv) = (
            u_knots.len() - s_order as usize,
            v_knots.len() - t_order as usize,
        );
        let (su, sv) = (s_stride as usize, t_stride as usize);
        let last = (nu - 1) * su + (nv - 1) * sv + k;
        if data.len() < last {
            self.invalidate();
            return self.error(36);
        }
        let points = (0..nu)
            .map(|i| {
                (0..nv)
                    .map(|j| {
                        data[i * su + j * sv..i * su + j * sv + k]
                            .iter()
                            .map(|&v| f64::from(v))
                            .collect()
                    })
                    .collect()
            })
            .collect();
        if let Some(s) = self.surface.as_mut() {
            s.surfaces.push(Surface {
                kind,
                u_knots,
                u_order: s_order as usize,
                v_knots,
                v_order: t_order as usize,
                points,
            });
        }
    }
}
