//! grafika as a C ABI: the OpenGL 1.x, GLU, GLUT (freeglut) and OSMesa entry points of
//! `grafika::gl`, `grafika::glu` and `grafika::glut`, with the C types and the standard enum
//! values, so that an unmodified C program — compiled against `target/gl/include`, or already
//! built against Debian's Mesa and freeglut — runs on grafika.
//!
//! `cargo xtask gl` lays the shared library out in `target/gl/` under the names the programs ask
//! for (`libGL.so.1`, `libGLU.so.1`, `libglut.so.3`, `libglut.so.3.12`, `libOSMesa.so.8` and the
//! unversioned `.so` names for linking); the dynamic loader finds one file under all of them and
//! loads it once. The headers in `target/gl/include/GL/` come from the prototype tables below
//! ([`gl::GL`], [`glu::GLU`], [`glut::GLUT`], [`osmesa::OSMESA`]) and from grafika's enum
//! constants ([`headers`]).
//!
//! Each thread has one current context: the GLUT window it created, or the OSMesa context it
//! made current. GL calls with no current context do nothing (and queries answer zero or NULL),
//! as they do with Mesa; null pointers set GL_INVALID_VALUE instead of being read.
//!
//! # Safety
//!
//! Every entry point is an `unsafe extern "C" fn`: a non-null pointer argument must point to as
//! many readable (or, for results, writable) elements as the OpenGL specification says the
//! call reads or writes, exactly as for any OpenGL implementation. Null pointers are checked.
#![allow(clippy::missing_safety_doc)]

mod current;
pub mod gl;
pub mod glu;
pub mod glu_image;
pub mod glu_nurbs;
pub mod glu_tess;
pub mod glut;
pub mod glx;
pub mod headers;
pub mod layout;
pub mod osmesa;
pub mod support;

/// The C types of the OpenGL, GLU and GLUT headers.
pub mod types {
    #![allow(missing_docs)]
    pub type GLenum = u32;
    pub type GLboolean = u8;
    pub type GLbitfield = u32;
    pub type GLbyte = i8;
    pub type GLshort = i16;
    pub type GLint = i32;
    pub type GLsizei = i32;
    pub type GLubyte = u8;
    pub type GLushort = u16;
    pub type GLuint = u32;
    pub type GLfloat = f32;
    pub type GLclampf = f32;
    pub type GLdouble = f64;
    pub type GLclampd = f64;
    pub type GLvoid = std::ffi::c_void;
    pub type GLsizeiptrARB = isize;
    pub type GLintptrARB = isize;
    pub type GLsizeiptr = isize;
    pub type GLintptr = isize;
    pub use std::ffi::{c_char, c_int, c_uint, c_void};
}

/// One C entry point: its name, return type and arguments as the Rust source spells them
/// (turned into C by [`headers`]).
#[derive(Clone, Copy, Debug)]
pub struct Prototype {
    /// The C function's name.
    pub name: &'static str,
    /// The return type ("" for void).
    pub ret: &'static str,
    /// (name, type) of each argument.
    pub args: &'static [(&'static str, &'static str)],
    /// The function's address (what glutGetProcAddress and glXGetProcAddress return).
    pub address: *const std::ffi::c_void,
}

// SAFETY: the address is a function's, never written through.
unsafe impl Sync for Prototype {}

/// Defines C entry points and the table of their prototypes: `c_api! { TABLE; fn glFoo(a:
/// GLint) { … } … }` makes each `#[no_mangle] unsafe extern "C" fn` and `pub const TABLE:
/// &[Prototype]` listing them in order.
macro_rules! c_api {
    ($table:ident; $( $(#[doc = $doc:literal])* fn $name:ident ( $($arg:ident : $ty:ty),* $(,)? ) $(-> $ret:ty)? $body:block )*) => {
        $(
            $(#[doc = $doc])*
            #[no_mangle]
            #[allow(non_snake_case, clippy::too_many_arguments)]
            pub unsafe extern "C" fn $name($($arg: $ty),*) $(-> $ret)? $body
        )*

        /// The prototypes of this module's C entry points, in order.
        pub const $table: &[$crate::Prototype] = &[
            $( $crate::Prototype {
                name: stringify!($name),
                ret: stringify!($($ret)?),
                args: &[ $( (stringify!($arg), stringify!($ty)) ),* ],
                address: $name as *const std::ffi::c_void,
            } ),*
        ];
    };
}
pub(crate) use c_api;

/// The address of the entry point `name` grafika exports (GL, GLU, GLUT or OSMesa, and the
/// ARB_multitexture aliases); null for a name it does not have.
pub fn proc_address(name: &str) -> *const std::ffi::c_void {
    static TABLE: std::sync::OnceLock<std::collections::HashMap<&'static str, usize>> =
        std::sync::OnceLock::new();
    let table = TABLE.get_or_init(|| {
        all_prototypes()
            .into_iter()
            .map(|(_, p)| (p.name, p.address as usize))
            .collect()
    });
    table
        .get(name)
        .map_or(std::ptr::null(), |&a| a as *const std::ffi::c_void)
}

/// Every prototype with its header: gl.h, glu.h, glut.h (freeglut's API), osmesa.h.
pub fn all_prototypes() -> Vec<(&'static str, &'static Prototype)> {
    let tables: [(&str, &[Prototype]); 18] = [
        ("gl", gl::GL_EVAL),
        ("gl", gl::GL_INDEX),
        ("gl", gl::GL_REFUSED),
        ("gl", gl::GL),
        ("gl", gl::GL_FORMS),
        ("gl", gl::GL_VECTOR_FORMS),
        ("gl", gl::GL_TEXTURE),
        ("gl", gl::GL_TEXTURE_VECTORS),
        ("gl", gl::GL_TRANSFER),
        ("gl", gl::GL_EXT),
        ("glu", glu::GLU),
        ("glu", glu_image::GLU_IMAGE),
        ("glu", glu_tess::GLU_TESS),
        ("glu", glu_nurbs::GLU_NURBS),
        ("glut", glut::GLUT),
        ("glut", glut::GLUT_EXT),
        ("osmesa", osmesa::OSMESA),
        ("glx", glx::GLX),
    ];
    tables
        .into_iter()
        .flat_map(|(h, t)| t.iter().map(move |p| (h, p)))
        .collect()
}

/// Reads `N` values from a C array; `None` for a null pointer.
///
/// # Safety
/// A non-null `p` must point to `N` readable values.
pub(crate) unsafe fn read<const N: usize, T: Copy>(p: *const T) -> Option<[T; N]> {
    if p.is_null() {
        None
    } else {
        // (a loop, not array::from_fn, which need not be inlined: this runs per glVertex*v)
        let mut values = [unsafe { p.read_unaligned() }; N];
        for (i, v) in values.iter_mut().enumerate().skip(1) {
            *v = unsafe { p.add(i).read_unaligned() };
        }
        Some(values)
    }
}

/// Copies `values` to a C array of at least `values.len()` elements (nothing for null).
///
/// # Safety
/// A non-null `p` must point to `values.len()` writable elements.
pub(crate) unsafe fn write<T: Copy>(p: *mut T, values: &[T]) {
    if !p.is_null() {
        for (i, &v) in values.iter().enumerate() {
            unsafe { p.add(i).write_unaligned(v) };
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every entry of grafika's op table is reachable from C: a C function of that name, or of
    /// that name plus a type suffix (glVertex → glVertex3f, glLight → glLightfv).
    #[test]
    fn every_op_table_call_has_c_entry_points() {
        let c: Vec<&str> = all_prototypes().iter().map(|(_, p)| p.name).collect();
        for op in grafika::gl::TABLE.iter().map(|o| o.name) {
            let reached = c.iter().any(|n| {
                // An extension's entry points carry its suffix (glWindowPos2fARB).
                let n = n.strip_suffix("ARB").unwrap_or(n);
                n.strip_prefix(op).is_some_and(|rest| {
                    rest.chars()
                        .all(|ch| ch.is_ascii_digit() || "bsifdvu".contains(ch))
                })
            });
            assert!(reached, "{op} has no C entry point");
        }
    }

    #[test]
    fn entry_point_names_are_unique() {
        let mut names: Vec<&str> = all_prototypes().iter().map(|(_, p)| p.name).collect();
        let n = names.len();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), n);
    }
}
