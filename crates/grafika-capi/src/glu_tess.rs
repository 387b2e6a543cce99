//! GLU's tessellator entry points (glu.h, GLU 1.3 §5) over [`grafika::gl::tess`]: the
//! tessellator object with its callbacks and properties, gluTessBeginPolygon … gluTessEndPolygon
//! (and GLU 1.0's gluBeginPolygon, gluNextContour, gluEndPolygon). At gluTessEndPolygon the
//! polygon is tessellated; each vertex made at a crossing goes to the combine callback first, then
//! the result to the begin, edge-flag, vertex and end callbacks — as GL_TRIANGLES (edge flags
//! before the corners where they change, when an edge-flag callback is set) or, with
//! GLU_TESS_BOUNDARY_ONLY, one GL_LINE_LOOP per boundary loop. Misuse reports GLU's errors to the
//! error callback.

use grafika::gl::quadric::consts as glu;
use grafika::gl::tess::{self, Settings, Winding};

use crate::c_api;
use crate::types::*;

/// A callback as gluTessCallback takes it (`_GLUfuncptr`), called with its real signature.
pub type GluTessFunc = Option<unsafe extern "C" fn()>;

/// A tessellator as C holds it (`GLUtesselator *`).
#[derive(Default)]
pub struct GLUtesselator {
    settings: Settings,
    tolerance: f64,
    /// Callbacks by GLU_TESS_BEGIN … GLU_TESS_COMBINE_DATA (index: enum − 100100).
    callbacks: [Option<unsafe extern "C" fn()>; 12],
    polygon_data: usize,
    in_polygon: bool,
    in_contour: bool,
    vertices: Vec<[f64; 3]>,
    data: Vec<usize>,
    contours: Vec<Vec<usize>>,
}

const BEGIN: usize = 0;
const VERTEX: usize = 1;
const END: usize = 2;
const ERROR: usize = 3;
const EDGE_FLAG: usize = 4;
const COMBINE: usize = 5;
/// The `_DATA` forms are 6 later.
const DATA: usize = 6;

impl GLUtesselator {
    /// The callback for `k`: the `_DATA` form (true) if set, else the plain one.
    fn callback(&self, k: usize) -> Option<(unsafe extern "C" fn(), bool)> {
        self.callbacks[k + DATA]
            .map(|f| (f, true))
            .or_else(|| self.callbacks[k].map(|f| (f, false)))
    }

    fn error(&self, code: u32) {
        let d = self.polygon_data as *mut GLvoid;
        match self.callback(ERROR) {
            // SAFETY: the program registered these with GLU's signatures.
            Some((f, true)) => unsafe {
                std::mem::transmute::<
                    unsafe extern "C" fn(),
                    unsafe extern "C" fn(GLenum, *mut GLvoid),
                >(f)(code, d)
            },
            Some((f, false)) => unsafe {
                std::mem::transmute::<unsafe extern "C" fn(), unsafe extern "C" fn(GLenum)>(f)(code)
            },
            None => {}
        }
    }

    fn begin(&self, mode: GLenum) {
        let d = self.polygon_data as *mut GLvoid;
        match self.callback(BEGIN) {
            Some((f, true)) => unsafe {
                std::mem::transmute::<
                    unsafe extern "C" fn(),
                    unsafe extern "C" fn(GLenum, *mut GLvoid),
                >(f)(mode, d)
            },
            Some((f, false)) => unsafe {
                std::mem::transmute::<unsafe extern "C" fn(), unsafe extern "C" fn(GLenum)>(f)(mode)
            },
            None => {}
        }
    }

    fn vertex(&self, data: usize) {
        let d = self.polygon_data as *mut GLvoid;
        match self.callback(VERTEX) {
            Some((f, true)) => unsafe {
                std::mem::transmute::<
                    unsafe extern "C" fn(),
                    unsafe extern "C" fn(*mut GLvoid, *mut GLvoid),
                >(f)(data as *mut GLvoid, d)
            },
            Some((f, false)) => unsafe {
                std::mem::transmute::<unsafe extern "C" fn(), unsafe extern "C" fn(*mut GLvoid)>(f)(
                    data as *mut GLvoid,
                )
            },
            None => {}
        }
    }

    fn end(&self) {
        let d = self.polygon_data as *mut GLvoid;
        match self.callback(END) {
            Some((f, true)) => unsafe {
                std::mem::transmute::<unsafe extern "C" fn(), unsafe extern "C" fn(*mut GLvoid)>(f)(
                    d,
                )
            },
            Some((f, false)) => unsafe { f() },
            None => {}
        }
    }

    fn edge_flag(&self, flag: bool) {
        let d = self.polygon_data as *mut GLvoid;
        let b = GLboolean::from(flag);
        match self.callback(EDGE_FLAG) {
            Some((f, true)) => unsafe {
                std::mem::transmute::<
                    unsafe extern "C" fn(),
                    unsafe extern "C" fn(GLboolean, *mut GLvoid),
                >(f)(b, d)
            },
            Some((f, false)) => unsafe {
                std::mem::transmute::<unsafe extern "C" fn(), unsafe extern "C" fn(GLboolean)>(f)(b)
            },
            None => {}
        }
    }

    /// The combine callback's new vertex data for `c` (the data of the vertices it combines
    /// given), or null without a callback.
    fn combine(&self, coords: [f64; 3], from: [usize; 4], weights: [f32; 4]) -> usize {
        let d = self.polygon_data as *mut GLvoid;
        let mut coords = coords;
        let mut data: [*mut GLvoid; 4] = from.map(|i| i as *mut GLvoid);
        let mut weights = weights;
        let mut out: *mut GLvoid = std::ptr::null_mut();
        type Combine =
            unsafe extern "C" fn(*mut GLdouble, *mut *mut GLvoid, *mut GLfloat, *mut *mut GLvoid);
        type CombineData = unsafe extern "C" fn(
            *mut GLdouble,
            *mut *mut GLvoid,
            *mut GLfloat,
            *mut *mut GLvoid,
            *mut GLvoid,
        );
        match self.callback(COMBINE) {
            Some((f, true)) => unsafe {
                std::mem::transmute::<unsafe extern "C" fn(), CombineData>(f)(
                    coords.as_mut_ptr(),
                    data.as_mut_ptr(),
                    weights.as_mut_ptr(),
                    &mut out,
                    d,
                )
            },
            Some((f, false)) => unsafe {
                std::mem::transmute::<unsafe extern "C" fn(), Combine>(f)(
                    coords.as_mut_ptr(),
                    data.as_mut_ptr(),
                    weights.as_mut_ptr(),
                    &mut out,
                )
            },
            None => {}
        }
        out as usize
    }

    /// Tessellates the polygon and sends the result to the callbacks.
    fn finish(&mut self) {
        let may_combine = self.callback(COMBINE).is_some();
        let contours = std::mem::take(&mut self.contours);
        let Some(out) = tess::tessellate(&self.vertices, &contours, &self.settings, may_combine)
        else {
            self.error(glu::GLU_TESS_NEED_COMBINE_CALLBACK);
            return self.reset();
        };
        let mut data = self.data.clone();
        for c in &out.combined {
            let from = c.from.map(|i| data.get(i).copied().unwrap_or(0));
            let d = self.combine(c.coords, from, c.weights);
            data.push(d);
        }
        let at = |i: usize| data.get(i).copied().unwrap_or(0);
        if self.settings.boundary_only {
            for lp in &out.loops {
                self.begin(grafika::gl::consts::LINE_LOOP);
                for &i in lp {
                    self.vertex(at(i));
                }
                self.end();
            }
        } else if !out.triangles.is_empty() {
            let flags = self.callback(EDGE_FLAG).is_some();
            self.begin(grafika::gl::consts::TRIANGLES);
            let mut last = None;
            for t in &out.triangles {
                for &(i, flag) in t {
                    if flags && last != Some(flag) {
                        self.edge_flag(flag);
                        last = Some(flag);
                    }
                    self.vertex(at(i));
                }
            }
            self.end();
        }
        self.reset();
    }

    fn reset(&mut self) {
        self.in_polygon = false;
        self.in_contour = false;
        self.vertices.clear();
        self.data.clear();
        self.contours.clear();
    }
}

/// Runs `f` on a tessellator (nothing for null).
///
/// # Safety
/// A non-null `t` must come from gluNewTess and not be deleted.
unsafe fn with(t: *mut GLUtesselator, f: impl FnOnce(&mut GLUtesselator)) {
    if let Some(t) = unsafe { t.as_mut() } {
        f(t);
    }
}

fn begin_contour(t: &mut GLUtesselator) {
    if !t.in_polygon {
        t.error(glu::GLU_TESS_MISSING_BEGIN_POLYGON);
        t.in_polygon = true;
    }
    if t.in_contour {
        t.error(glu::GLU_TESS_MISSING_END_CONTOUR);
    }
    t.in_contour = true;
    t.contours.push(Vec::new());
}

fn end_contour(t: &mut GLUtesselator) {
    if !t.in_contour {
        t.error(glu::GLU_TESS_MISSING_BEGIN_CONTOUR);
    }
    t.in_contour = false;
}

fn begin_polygon(t: &mut GLUtesselator, data: *mut GLvoid) {
    if t.in_polygon {
        t.error(glu::GLU_TESS_MISSING_END_POLYGON);
        t.reset();
    }
    t.in_polygon = true;
    t.polygon_data = data as usize;
}

fn end_polygon(t: &mut GLUtesselator) {
    if t.in_contour {
        t.error(glu::GLU_TESS_MISSING_END_CONTOUR);
        t.in_contour = false;
    }
    if !t.in_polygon {
        t.error(glu::GLU_TESS_MISSING_BEGIN_POLYGON);
        return;
    }
    t.finish();
}

c_api! {
    GLU_TESS;
    fn gluNewTess() -> *mut GLUtesselator {
        Box::into_raw(Box::new(GLUtesselator { tolerance: 0.0, ..GLUtesselator::default() }))
    }
    fn gluDeleteTess(tess: *mut GLUtesselator) {
        if !tess.is_null() {
            // SAFETY: from gluNewTess, deleted once.
            drop(unsafe { Box::from_raw(tess) });
        }
    }
    fn gluTessProperty(tess: *mut GLUtesselator, which: GLenum, value: GLdouble) {
        unsafe {
            with(tess, |t| match which {
                glu::GLU_TESS_WINDING_RULE => {
                    let rule = match value as i64 {
                        v if v == i64::from(glu::GLU_TESS_WINDING_ODD) => Winding::Odd,
                        v if v == i64::from(glu::GLU_TESS_WINDING_NONZERO) => Winding::NonZero,
                        v if v == i64::from(glu::GLU_TESS_WINDING_POSITIVE) => Winding::Positive,
                        v if v == i64::from(glu::GLU_TESS_WINDING_NEGATIVE) => Winding::Negative,
                        v if v == i64::from(glu::GLU_TESS_WINDING_ABS_GEQ_TWO) => Winding::AbsGeqTwo,
                        _ => return t.error(glu::GLU_INVALID_VALUE),
                    };
                    t.settings.winding = rule;
                }
                glu::GLU_TESS_BOUNDARY_ONLY => t.settings.boundary_only = value != 0.0,
                glu::GLU_TESS_TOLERANCE => {
                    if (0.0..=1.0).contains(&value) {
                        t.tolerance = value;
                    } else {
                        t.error(glu::GLU_INVALID_VALUE);
                    }
                }
                _ => t.error(glu::GLU_INVALID_ENUM),
            })
        }
    }
    fn gluGetTessProperty(tess: *mut GLUtesselator, which: GLenum, value: *mut GLdouble) {
        unsafe {
            with(tess, |t| {
                let v = match which {
                    glu::GLU_TESS_WINDING_RULE => f64::from(match t.settings.winding {
                        Winding::Odd => glu::GLU_TESS_WINDING_ODD,
                        Winding::NonZero => glu::GLU_TESS_WINDING_NONZERO,
                        Winding::Positive => glu::GLU_TESS_WINDING_POSITIVE,
                        Winding::Negative => glu::GLU_TESS_WINDING_NEGATIVE,
                        Winding::AbsGeqTwo => glu::GLU_TESS_WINDING_ABS_GEQ_TWO,
                    }),
                    glu::GLU_TESS_BOUNDARY_ONLY => f64::from(u8::from(t.settings.boundary_only)),
                    glu::GLU_TESS_TOLERANCE => t.tolerance,
                    _ => {
                        t.error(glu::GLU_INVALID_ENUM);
                        return;
                    }
                };
                crate::write(value, &[v]);
            })
        }
    }
    fn gluTessNormal(tess: *mut GLUtesselator, x: GLdouble, y: GLdouble, z: GLdouble) {
        unsafe { with(tess, |t| t.settings.normal = [x, y, z]) }
    }
    fn gluTessCallback(tess: *mut GLUtesselator, which: GLenum, callback: GluTessFunc) {
        unsafe {
            with(tess, |t| match which {
                glu::GLU_TESS_BEGIN..=glu::GLU_TESS_COMBINE_DATA => {
                    t.callbacks[(which - glu::GLU_TESS_BEGIN) as usize] = callback;
                }
                _ => t.error(glu::GLU_INVALID_ENUM),
            })
        }
    }
    fn gluTessBeginPolygon(tess: *mut GLUtesselator, data: *mut GLvoid) {
        unsafe { with(tess, |t| begin_polygon(t, data)) }
    }
    fn gluTessBeginContour(tess: *mut GLUtesselator) { unsafe { with(tess, begin_contour) } }
    fn gluTessVertex(tess: *mut GLUtesselator, location: *const GLdouble, data: *mut GLvoid) {
        unsafe {
            with(tess, |t| {
                if !t.in_contour {
                    t.error(glu::GLU_TESS_MISSING_BEGIN_CONTOUR);
                    begin_contour(t);
                }
                let Some(mut p) = crate::read::<3, _>(location) else {
                    return;
                };
                let max = 1.0e150;
                if p.iter().any(|v| v.is_nan() || v.abs() > max) {
                    t.error(glu::GLU_TESS_COORD_TOO_LARGE);
                    p = p.map(|v| if v.is_nan() { 0.0 } else { v.clamp(-max, max) });
                }
                t.vertices.push(p);
                t.data.push(data as usize);
                let i = t.vertices.len() - 1;
                t.contours.last_mut().expect("in a contour").push(i);
            })
        }
    }
    fn gluTessEndContour(tess: *mut GLUtesselator) { unsafe { with(tess, end_contour) } }
    fn gluTessEndPolygon(tess: *mut GLUtesselator) { unsafe { with(tess, end_polygon) } }
    fn gluBeginPolygon(tess: *mut GLUtesselator) {
        unsafe {
            with(tess, |t| {
                begin_polygon(t, std::ptr::null_mut());
                begin_contour(t);
            })
        }
    }
    fn gluNextContour(tess: *mut GLUtesselator, kind: GLenum) {
        let _ = kind; // GLU_CW, GLU_CCW, …: a hint GLU ignores too
        unsafe {
            with(tess, |t| {
                end_contour(t);
                begin_contour(t);
            })
        }
    }
    fn gluEndPolygon(tess: *mut GLUtesselator) {
        unsafe {
            with(tess, |t| {
                end_contour(t);
                end_polygon(t);
            })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::cell::RefCell;

    thread_local! {
        static LOG: RefCell<Vec<String>> = const { RefCell::new(Vec::new()) };
    }

    fn log(s: String) {
        LOG.with(|l| l.borrow_mut().push(s));
    }

    unsafe extern "C" fn on_error(e: GLenum) {
        log(format!("error {e}"));
    }
    unsafe extern "C" fn on_begin(mode: GLenum) {
        log(format!("begin {mode}"));
    }
    unsafe extern "C" fn on_vertex(data: *mut GLvoid) {
        log(format!("vertex {}", data as usize));
    }
    unsafe extern "C" fn on_end() {
        log("end".into());
    }
    unsafe extern "C" fn on_flag(f: GLboolean) {
        log(format!("flag {f}"));
    }

    fn cb<F>(f: F) -> GluTessFunc {
        // SAFETY: only the type of the pointer changes; it is called with its real signature.
        Some(unsafe { std::mem::transmute_copy::<F, unsafe extern "C" fn()>(&f) })
    }

    fn take() -> Vec<String> {
        LOG.with(|l| std::mem::take(&mut *l.borrow_mut()))
    }

    #[test]
    fn callbacks_errors_and_edge_flags() {
        unsafe {
            let t = gluNewTess();
            gluTessCallback(
                t,
                glu::GLU_TESS_ERROR,
                cb(on_error as unsafe extern "C" fn(GLenum)),
            );
            gluTessCallback(
                t,
                glu::GLU_TESS_BEGIN,
                cb(on_begin as unsafe extern "C" fn(GLenum)),
            );
            gluTessCallback(
                t,
                glu::GLU_TESS_VERTEX,
                cb(on_vertex as unsafe extern "C" fn(*mut GLvoid)),
            );
            gluTessCallback(t, glu::GLU_TESS_END, cb(on_end as unsafe extern "C" fn()));
            gluTessCallback(
                t,
                glu::GLU_TESS_EDGE_FLAG,
                cb(on_flag as unsafe extern "C" fn(GLboolean)),
            );
            // A square, data 1 to 4: two triangles with the diagonal's flag off.
            let sq = [
                [0.0, 0.0, 0.0],
                [1.0, 0.0, 0.0],
                [1.0, 1.0, 0.0],
                [0.0, 1.0, 0.0],
            ];
            gluTessBeginPolygon(t, std::ptr::null_mut());
            gluTessBeginContour(t);
            for (k, p) in sq.iter().enumerate() {
                gluTessVertex(t, p.as_ptr(), (k + 1) as *mut GLvoid);
            }
            gluTessEndContour(t);
            gluTessEndPolygon(t);
            let l = take();
            assert_eq!(l.first().map(String::as_str), Some("begin 4"), "{l:?}");
            assert_eq!(
                l.iter().filter(|s| s.starts_with("vertex")).count(),
                6,
                "{l:?}"
            );
            assert!(l.contains(&"flag 0".to_string()) && l.contains(&"flag 1".to_string()));
            assert_eq!(l.last().map(String::as_str), Some("end"));
            // Misuse: a vertex outside a contour, a polygon never ended.
            gluTessVertex(t, sq[0].as_ptr(), std::ptr::null_mut());
            assert!(take().contains(&format!("error {}", glu::GLU_TESS_MISSING_BEGIN_POLYGON)));
            gluTessBeginPolygon(t, std::ptr::null_mut());
            assert!(take().contains(&format!("error {}", glu::GLU_TESS_MISSING_END_POLYGON)));
            // A crossing without a combine callback: the error, and nothing drawn.
            let bow = [
                [0.0, 0.0, 0.0],
                [1.0, 1.0, 0.0],
                [1.0, 0.0, 0.0],
                [0.0, 1.0, 0.0],
            ];
            gluTessBeginContour(t);
            for p in &bow {
                gluTessVertex(t, p.as_ptr(), std::ptr::null_mut());
            }
            gluTessEndContour(t);
            gluTessEndPolygon(t);
            assert_eq!(
                take(),
                [format!("error {}", glu::GLU_TESS_NEED_COMBINE_CALLBACK)]
            );
            // Huge coordinates are clamped and reported; bad properties are refused.
            gluTessBeginPolygon(t, std::ptr::null_mut());
            gluTessBeginContour(t);
            gluTessVertex(t, [f64::NAN, 1e300, 0.0].as_ptr(), std::ptr::null_mut());
            gluTessEndContour(t);
            gluTessEndPolygon(t);
            assert!(take().contains(&format!("error {}", glu::GLU_TESS_COORD_TOO_LARGE)));
            gluTessProperty(t, glu::GLU_TESS_WINDING_RULE, 5.0);
            gluTessProperty(t, 7, 0.0);
            assert_eq!(
                take(),
                [
                    format!("error {}", glu::GLU_INVALID_VALUE),
                    format!("error {}", glu::GLU_INVALID_ENUM)
                ]
            );
            let mut v = 0.0;
            gluGetTessProperty(t, glu::GLU_TESS_WINDING_RULE, &mut v);
            assert_eq!(v, f64::from(glu::GLU_TESS_WINDING_ODD));
            gluDeleteTess(t);
            gluDeleteTess(std::ptr::null_mut());
            gluTessVertex(std::ptr::null_mut(), sq[0].as_ptr(), std::ptr::null_mut());
        }
    }
}
