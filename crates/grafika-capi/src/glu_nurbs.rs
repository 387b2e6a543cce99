//! GLU's NURBS entry points (glu.h, GLU 1.3 §7) over [`grafika::gl::nurbs`]: the NURBS object
//! with its properties and callbacks, gluBeginCurve … gluEndCurve, gluBeginSurface …
//! gluEndSurface with gluBeginTrim, gluPwlCurve and gluNurbsCurve trimming loops, and
//! gluLoadSamplingMatrices. In GLU_NURBS_RENDERER mode the end calls draw in the current
//! context; in GLU_NURBS_TESSELLATOR mode they call the GLU_NURBS_BEGIN, _NORMAL, _COLOR,
//! _TEXTURE_COORD, _VERTEX and _END callbacks (the `_DATA` form, with the gluNurbsCallbackData
//! pointer, when set) with each primitive. Errors go to the GLU_NURBS_ERROR callback.

use grafika::gl::glu_consts as glu;
use grafika::gl::nurbs::{components, Nurbs, Primitive};

use crate::c_api;
use crate::current::with_gl;
use crate::glu_tess::GluTessFunc;
use crate::types::*;

/// A NURBS object as C holds it (`GLUnurbs *`).
pub struct GLUnurbs {
    nurbs: Nurbs,
    /// GLU_NURBS_BEGIN … GLU_NURBS_END_DATA (index: enum − GLU_NURBS_BEGIN).
    callbacks: [Option<unsafe extern "C" fn()>; 12],
    error: Option<unsafe extern "C" fn(GLenum)>,
    data: usize,
}

const BEGIN: usize = 0;
const VERTEX: usize = 1;
const NORMAL: usize = 2;
const COLOR: usize = 3;
const TEXTURE: usize = 4;
const END: usize = 5;
/// The `_DATA` forms are 6 later.
const DATA: usize = 6;

/// The most floats read from one of the program's arrays (2²⁶): a larger claim is refused.
const MOST_FLOATS: usize = 1 << 26;

impl GLUnurbs {
    /// Calls callback `k` with `arg` (a mode or a pointer), the `_DATA` form if set.
    fn call<A: Copy>(&self, k: usize, arg: Option<A>) {
        let d = self.data as *mut GLvoid;
        // SAFETY: the program registered these with GLU's signatures; `A` is what GLU passes.
        unsafe {
            if let Some(f) = self.callbacks[k + DATA] {
                match arg {
                    Some(a) => std::mem::transmute::<
                        unsafe extern "C" fn(),
                        unsafe extern "C" fn(A, *mut GLvoid),
                    >(f)(a, d),
                    None => std::mem::transmute::<
                        unsafe extern "C" fn(),
                        unsafe extern "C" fn(*mut GLvoid),
                    >(f)(d),
                }
            } else if let Some(f) = self.callbacks[k] {
                match arg {
                    Some(a) => {
                        std::mem::transmute::<unsafe extern "C" fn(), unsafe extern "C" fn(A)>(f)(a)
                    }
                    None => f(),
                }
            }
        }
    }

    /// Hands the tessellator mode's primitives to the callbacks.
    fn deliver(&mut self) {
        let output: Vec<Primitive> = std::mem::take(&mut self.nurbs.output);
        for p in &output {
            self.call(BEGIN, Some(p.mode));
            for v in &p.vertices {
                if let Some(n) = v.normal {
                    self.call(NORMAL, Some(n.as_ptr()));
                }
                if let Some(c) = v.color {
                    self.call(COLOR, Some(c.as_ptr()));
                }
                if let Some(t) = &v.tex {
                    self.call(TEXTURE, Some(t.as_ptr()));
                }
                self.call(VERTEX, Some(v.position.as_ptr()));
            }
            self.call::<u8>(END, None);
        }
    }

    /// Reports the pending errors to the error callback.
    fn report(&mut self) {
        for e in self.nurbs.take_errors() {
            if let Some(cb) = self.error {
                // SAFETY: the program registered this function for GLU errors.
                unsafe { cb(e) };
            }
        }
    }
}

/// Runs `f` on a NURBS object (nothing for null), then reports its errors.
///
/// # Safety
/// A non-null `n` must come from gluNewNurbsRenderer and not be deleted.
unsafe fn with(n: *mut GLUnurbs, f: impl FnOnce(&mut GLUnurbs)) {
    if let Some(n) = unsafe { n.as_mut() } {
        f(n);
        n.report();
    }
}

/// Runs an end call in the current context, or — in tessellator mode a program may have none —
/// in a 1 × 1 one of its own (whose matrices are the identity).
fn in_context(f: impl FnOnce(&mut grafika::gl::Context)) {
    let mut f = Some(f);
    let done = with_gl(false, |c| {
        (f.take().expect("called once"))(c);
        true
    });
    if !done {
        if let (Some(f), Ok(mut c)) = (f, grafika::gl::Context::new(1, 1)) {
            f(&mut c);
        }
    }
}

/// `count` floats of the program's array (empty for null, a negative or too large count).
///
/// # Safety
/// A non-null `p` must point to `count` readable floats.
unsafe fn floats<'a>(p: *const GLfloat, count: i64) -> &'a [GLfloat] {
    if p.is_null() || count <= 0 || count as usize > MOST_FLOATS {
        return &[];
    }
    unsafe { std::slice::from_raw_parts(p, count as usize) }
}

/// How many floats `points` points `stride` apart of a type of `k` components take.
fn span(points: i64, stride: GLint, k: usize) -> i64 {
    if points <= 0 || stride < 0 {
        0
    } else {
        (points - 1) * i64::from(stride) + k as i64
    }
}

c_api! {
    GLU_NURBS;
    fn gluNewNurbsRenderer() -> *mut GLUnurbs {
        Box::into_raw(Box::new(GLUnurbs { nurbs: Nurbs::new(), callbacks: [None; 12], error: None, data: 0 }))
    }
    fn gluDeleteNurbsRenderer(nurb: *mut GLUnurbs) {
        if !nurb.is_null() {
            // SAFETY: from gluNewNurbsRenderer, deleted once.
            drop(unsafe { Box::from_raw(nurb) });
        }
    }
    fn gluNurbsProperty(nurb: *mut GLUnurbs, property: GLenum, value: GLfloat) {
        unsafe { with(nurb, |n| n.nurbs.set_property(property, value)) }
    }
    fn gluGetNurbsProperty(nurb: *mut GLUnurbs, property: GLenum, data: *mut GLfloat) {
        unsafe {
            with(nurb, |n| {
                if let Some(v) = n.nurbs.property(property) {
                    crate::write(data, &[v]);
                }
            })
        }
    }
    fn gluNurbsCallback(nurb: *mut GLUnurbs, which: GLenum, CallBackFunc: GluTessFunc) {
        unsafe {
            with(nurb, |n| match which {
                glu::GLU_NURBS_ERROR => {
                    // SAFETY: GLU's error callback takes the error code.
                    n.error = CallBackFunc.map(|f| std::mem::transmute::<unsafe extern "C" fn(), unsafe extern "C" fn(GLenum)>(f));
                }
                glu::GLU_NURBS_BEGIN..=glu::GLU_NURBS_END_DATA => {
                    n.callbacks[(which - glu::GLU_NURBS_BEGIN) as usize] = CallBackFunc;
                }
                _ => {
                    if let Some(cb) = n.error {
                        cb(glu::GLU_INVALID_ENUM);
                    }
                }
            })
        }
    }
    fn gluNurbsCallbackData(nurb: *mut GLUnurbs, userData: *mut GLvoid) {
        unsafe { with(nurb, |n| n.data = userData as usize) }
    }
    fn gluNurbsCallbackDataEXT(nurb: *mut GLUnurbs, userData: *mut GLvoid) {
        unsafe { with(nurb, |n| n.data = userData as usize) }
    }
    fn gluLoadSamplingMatrices(nurb: *mut GLUnurbs, model: *const GLfloat, perspective: *const GLfloat, view: *const GLint) {
        unsafe {
            with(nurb, |n| {
                if let (Some(m), Some(p), Some(v)) = (crate::read::<16, _>(model), crate::read::<16, _>(perspective), crate::read::<4, _>(view)) {
                    n.nurbs.load_sampling_matrices(&m, &p, v);
                }
            })
        }
    }
    fn gluBeginCurve(nurb: *mut GLUnurbs) { unsafe { with(nurb, |n| n.nurbs.begin_curve()) } }
    fn gluEndCurve(nurb: *mut GLUnurbs) {
        unsafe {
            with(nurb, |n| {
                in_context(|c| c.glu_end_curve(&mut n.nurbs));
                n.deliver();
            })
        }
    }
    fn gluNurbsCurve(nurb: *mut GLUnurbs, knotCount: GLint, knots: *mut GLfloat, stride: GLint, control: *mut GLfloat, order: GLint, kind: GLenum) {
        unsafe {
            with(nurb, |n| {
                let k = components(kind).unwrap_or(1);
                let kn = floats(knots, i64::from(knotCount));
                let data = floats(control, span(i64::from(knotCount) - i64::from(order), stride, k));
                n.nurbs.nurbs_curve(kn, stride, data, order, kind);
            })
        }
    }
    fn gluBeginSurface(nurb: *mut GLUnurbs) { unsafe { with(nurb, |n| n.nurbs.begin_surface()) } }
    fn gluEndSurface(nurb: *mut GLUnurbs) {
        unsafe {
            with(nurb, |n| {
                in_context(|c| c.glu_end_surface(&mut n.nurbs));
                n.deliver();
            })
        }
    }
    fn gluNurbsSurface(nurb: *mut GLUnurbs, sKnotCount: GLint, sKnots: *mut GLfloat, tKnotCount: GLint, tKnots: *mut GLfloat, sStride: GLint, tStride: GLint, control: *mut GLfloat, sOrder: GLint, tOrder: GLint, kind: GLenum) {
        unsafe {
            with(nurb, |n| {
                let k = components(kind).unwrap_or(1);
                let (su, sv) = (i64::from(sKnotCount) - i64::from(sOrder), i64::from(tKnotCount) - i64::from(tOrder));
                let count = if su <= 0 || sv <= 0 || sStride < 0 || tStride < 0 {
                    0
                } else {
                    (su - 1) * i64::from(sStride) + (sv - 1) * i64::from(tStride) + k as i64
                };
                let (uk, vk) = (floats(sKnots, i64::from(sKnotCount)), floats(tKnots, i64::from(tKnotCount)));
                n.nurbs.nurbs_surface(uk, vk, sStride, tStride, floats(control, count), sOrder, tOrder, kind);
            })
        }
    }
    fn gluBeginTrim(nurb: *mut GLUnurbs) { unsafe { with(nurb, |n| n.nurbs.begin_trim()) } }
    fn gluEndTrim(nurb: *mut GLUnurbs) { unsafe { with(nurb, |n| n.nurbs.end_trim()) } }
    fn gluPwlCurve(nurb: *mut GLUnurbs, count: GLint, data: *mut GLfloat, stride: GLint, kind: GLenum) {
        unsafe {
            with(nurb, |n| {
                let k = if kind == glu::GLU_MAP1_TRIM_3 { 3 } else { 2 };
                n.nurbs.pwl_curve(count, floats(data, span(i64::from(count), stride, k)), stride, kind);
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

    unsafe extern "C" fn on_begin(mode: GLenum, data: *mut GLvoid) {
        log(format!("begin {mode} {}", data as usize));
    }
    unsafe extern "C" fn on_vertex(v: *const GLfloat) {
        let v = unsafe { crate::read::<3, _>(v) }.unwrap();
        log(format!("vertex {} {} {}", v[0], v[1], v[2]));
    }
    unsafe extern "C" fn on_normal(n: *const GLfloat, data: *mut GLvoid) {
        let n = unsafe { crate::read::<3, _>(n) }.unwrap();
        log(format!(
            "normal {} {} {} {}",
            n[0], n[1], n[2], data as usize
        ));
    }
    unsafe extern "C" fn on_end() {
        log("end".into());
    }
    unsafe extern "C" fn on_error(e: GLenum) {
        log(format!("error {e}"));
    }

    fn cb<F>(f: F) -> GluTessFunc {
        // SAFETY: only the type of the pointer changes; it is called with its real signature.
        Some(unsafe { std::mem::transmute_copy::<F, unsafe extern "C" fn()>(&f) })
    }

    #[test]
    fn the_tessellator_mode_calls_back_with_each_vertex() {
        unsafe {
            let n = gluNewNurbsRenderer();
            gluNurbsCallback(
                n,
                glu::GLU_NURBS_BEGIN_DATA,
                cb(on_begin as unsafe extern "C" fn(GLenum, *mut GLvoid)),
            );
            gluNurbsCallback(
                n,
                glu::GLU_NURBS_VERTEX,
                cb(on_vertex as unsafe extern "C" fn(*const GLfloat)),
            );
            gluNurbsCallback(
                n,
                glu::GLU_NURBS_NORMAL_DATA,
                cb(on_normal as unsafe extern "C" fn(*const GLfloat, *mut GLvoid)),
            );
            gluNurbsCallback(n, glu::GLU_NURBS_END, cb(on_end as unsafe extern "C" fn()));
            gluNurbsCallback(
                n,
                glu::GLU_NURBS_ERROR,
                cb(on_error as unsafe extern "C" fn(GLenum)),
            );
            gluNurbsCallbackData(n, 7 as *mut GLvoid);
            gluNurbsProperty(n, glu::GLU_NURBS_MODE, glu::GLU_NURBS_TESSELLATOR as f32);
            gluNurbsProperty(n, glu::GLU_SAMPLING_METHOD, glu::GLU_DOMAIN_DISTANCE as f32);
            gluNurbsProperty(n, glu::GLU_U_STEP, 1.0);
            gluNurbsProperty(n, glu::GLU_V_STEP, 1.0);
            let mut knots = [0.0f32, 0.0, 1.0, 1.0];
            let mut square = [
                0.0f32, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 0.0,
            ];
            gluBeginSurface(n);
            gluNurbsSurface(
                n,
                4,
                knots.as_mut_ptr(),
                4,
                knots.as_mut_ptr(),
                6,
                3,
                square.as_mut_ptr(),
                2,
                2,
                grafika::gl::consts::MAP2_VERTEX_3,
            );
            gluEndSurface(n);
            let mut value = 0.0f32;
            gluGetNurbsProperty(n, glu::GLU_U_STEP, &mut value);
            gluNurbsCallback(n, 1, None);
            gluEndCurve(n);
            gluDeleteNurbsRenderer(n);
            gluDeleteNurbsRenderer(std::ptr::null_mut());
            gluEndCurve(std::ptr::null_mut());
            // null objects and arrays: nothing happens, or GLU's errors
            gluNurbsCurve(
                std::ptr::null_mut(),
                4,
                knots.as_mut_ptr(),
                3,
                square.as_mut_ptr(),
                2,
                grafika::gl::consts::MAP1_VERTEX_3,
            );
            let m = gluNewNurbsRenderer();
            gluNurbsCallback(
                m,
                glu::GLU_NURBS_ERROR,
                cb(on_error as unsafe extern "C" fn(GLenum)),
            );
            gluBeginCurve(m);
            gluNurbsCurve(
                m,
                4,
                std::ptr::null_mut(),
                3,
                square.as_mut_ptr(),
                2,
                grafika::gl::consts::MAP1_VERTEX_3,
            );
            gluNurbsCurve(
                m,
                4,
                knots.as_mut_ptr(),
                3,
                std::ptr::null_mut(),
                2,
                grafika::gl::consts::MAP1_VERTEX_3,
            );
            gluNurbsCurve(
                m,
                -4,
                knots.as_mut_ptr(),
                i32::MAX,
                square.as_mut_ptr(),
                2,
                grafika::gl::consts::MAP1_VERTEX_3,
            );
            gluEndCurve(m);
            gluPwlCurve(m, 3, std::ptr::null_mut(), 2, glu::GLU_MAP1_TRIM_2);
            gluLoadSamplingMatrices(m, std::ptr::null(), std::ptr::null(), std::ptr::null());
            gluGetNurbsProperty(m, glu::GLU_U_STEP, std::ptr::null_mut());
            gluDeleteNurbsRenderer(m);
            assert_eq!(value, 1.0);
            let log = LOG.with(|l| std::mem::take(&mut *l.borrow_mut()));
            let normal = "normal 0 0 1 7".to_string();
            assert_eq!(
                log,
                [
                    "begin 5 7",
                    &normal,
                    "vertex 0 1 0",
                    &normal,
                    "vertex 0 0 0",
                    &normal,
                    "vertex 1 1 0",
                    &normal,
                    "vertex 1 0 0",
                    "end",
                    &format!("error {}", glu::GLU_INVALID_ENUM),
                    &format!("error {}", glu::GLU_NURBS_ERROR7),
                    &format!("error {}", glu::GLU_NURBS_ERROR2),
                    &format!("error {}", glu::GLU_NURBS_ERROR36),
                    &format!("error {}", glu::GLU_NURBS_ERROR2),
                    &format!("error {}", glu::GLU_NURBS_ERROR19),
                ]
            );
        }
    }
}
