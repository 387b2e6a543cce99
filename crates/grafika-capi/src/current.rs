//! The current context of each thread.
//!
//! A GLUT window lives in a `Box<Glut>` that [`crate::glut`] owns; an OSMesa context in a
//! `Box<OsMesa>` that the program holds as its `OSMesaContext`, a GLX one in a `Box<GlxContext>`
//! held as its `GLXContext`. The thread-local pointer says
//! which one GL calls go to. While glutMainLoop runs, each callback gets the `&mut Glut` of the
//! loop, and the pointer is set from that reference for the callback's duration, so GL calls
//! made in the callback reach the context through it (and nothing else touches the window
//! meanwhile).

use std::cell::Cell;

use grafika::gl::Context;
use grafika::glut::Glut;

use crate::glx::GlxContext;
use crate::osmesa::OsMesa;

/// What GL calls on this thread go to.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) enum Current {
    /// No context: GL calls do nothing.
    #[default]
    None,
    /// A GLUT window's context.
    Glut(*mut Glut),
    /// An OSMesa context.
    OsMesa(*mut OsMesa),
    /// A GLX context.
    Glx(*mut GlxContext),
}

thread_local! {
    static CURRENT: Cell<Current> = const { Cell::new(Current::None) };
}

/// The current context of this thread.
pub(crate) fn get() -> Current {
    CURRENT.with(Cell::get)
}

/// Makes `c` current on this thread; returns what was.
pub(crate) fn set(c: Current) -> Current {
    CURRENT.with(|cell| cell.replace(c))
}

/// Runs `f` on the current GL context, or returns `none` when there is none.
#[inline]
pub(crate) fn with_gl<R>(none: R, f: impl FnOnce(&mut Context) -> R) -> R {
    // SAFETY: the pointers in CURRENT point to live boxes (cleared before they are freed), only
    // this thread uses them, and no reference to the context outlives this call.
    match get() {
        Current::None => none,
        Current::Glut(g) => f(unsafe { &mut (*g).gl }),
        Current::OsMesa(o) => match unsafe { (*o).context.as_mut() } {
            Some(c) => f(c),
            None => none,
        },
        Current::Glx(g) => match unsafe { (*g).context.as_mut() } {
            Some(c) => f(c),
            None => none,
        },
    }
}
