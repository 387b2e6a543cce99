//! GLX's configurations: for every 24-bit TrueColor visual of a screen, a double-buffered and a
//! single-buffered GLXFBConfig (made once per display and screen, kept for the process), their
//! attributes, matching an attribute list the way glXChooseVisual and glXChooseFBConfig do, and
//! the visuals Xlib hands back for them.

use std::collections::HashMap;
use std::ffi::{c_int, c_ulong};
use std::sync::{Mutex, OnceLock};

use x11_dl::xlib::{self, Display, XVisualInfo};

use super::x;

/// glx.h's enumerants this module and its parent answer.
#[allow(missing_docs)]
pub mod consts {
    pub const GLX_USE_GL: i32 = 1;
    pub const GLX_BUFFER_SIZE: i32 = 2;
    pub const GLX_LEVEL: i32 = 3;
    pub const GLX_RGBA: i32 = 4;
    pub const GLX_DOUBLEBUFFER: i32 = 5;
    pub const GLX_STEREO: i32 = 6;
    pub const GLX_AUX_BUFFERS: i32 = 7;
    pub const GLX_RED_SIZE: i32 = 8;
    pub const GLX_GREEN_SIZE: i32 = 9;
    pub const GLX_BLUE_SIZE: i32 = 10;
    pub const GLX_ALPHA_SIZE: i32 = 11;
    pub const GLX_DEPTH_SIZE: i32 = 12;
    pub const GLX_STENCIL_SIZE: i32 = 13;
    pub const GLX_ACCUM_RED_SIZE: i32 = 14;
    pub const GLX_ACCUM_GREEN_SIZE: i32 = 15;
    pub const GLX_ACCUM_BLUE_SIZE: i32 = 16;
    pub const GLX_ACCUM_ALPHA_SIZE: i32 = 17;
    pub const GLX_BAD_SCREEN: i32 = 1;
    pub const GLX_BAD_ATTRIBUTE: i32 = 2;
    pub const GLX_BAD_VISUAL: i32 = 4;
    pub const GLX_VENDOR: i32 = 1;
    pub const GLX_VERSION: i32 = 2;
    pub const GLX_EXTENSIONS: i32 = 3;
    pub const GLX_CONFIG_CAVEAT: i32 = 0x20;
    pub const GLX_DONT_CARE: i32 = -1;
    pub const GLX_X_VISUAL_TYPE: i32 = 0x22;
    pub const GLX_TRANSPARENT_TYPE: i32 = 0x23;
    pub const GLX_WINDOW_BIT: i32 = 1;
    pub const GLX_PIXMAP_BIT: i32 = 2;
    pub const GLX_PBUFFER_BIT: i32 = 4;
    pub const GLX_NONE: i32 = 0x8000;
    pub const GLX_TRUE_COLOR: i32 = 0x8002;
    pub const GLX_VISUAL_ID: i32 = 0x800B;
    pub const GLX_SCREEN: i32 = 0x800C;
    pub const GLX_DRAWABLE_TYPE: i32 = 0x8010;
    pub const GLX_RENDER_TYPE: i32 = 0x8011;
    pub const GLX_X_RENDERABLE: i32 = 0x8012;
    pub const GLX_FBCONFIG_ID: i32 = 0x8013;
    pub const GLX_RGBA_TYPE: i32 = 0x8014;
    pub const GLX_MAX_PBUFFER_WIDTH: i32 = 0x8016;
    pub const GLX_MAX_PBUFFER_HEIGHT: i32 = 0x8017;
    pub const GLX_MAX_PBUFFER_PIXELS: i32 = 0x8018;
    pub const GLX_PRESERVED_CONTENTS: i32 = 0x801B;
    pub const GLX_LARGEST_PBUFFER: i32 = 0x801C;
    pub const GLX_WIDTH: i32 = 0x801D;
    pub const GLX_HEIGHT: i32 = 0x801E;
    pub const GLX_EVENT_MASK: i32 = 0x801F;
    pub const GLX_PBUFFER_HEIGHT: i32 = 0x8040;
    pub const GLX_PBUFFER_WIDTH: i32 = 0x8041;
    pub const GLX_RGBA_BIT: i32 = 1;
    pub const GLX_SAMPLE_BUFFERS: i32 = 100000;
    pub const GLX_SAMPLES: i32 = 100001;
}
use consts::*;

/// The largest drawable side (as OSMesa's).
pub(super) const MAX_SIDE: u32 = 16384;

/// A framebuffer configuration (`GLXFBConfig` points to one; they live for the process).
#[derive(Debug)]
pub struct FbConfig {
    pub(super) id: i32,
    pub(super) screen: i32,
    pub(super) visual: c_ulong,
    pub(super) double: bool,
}

/// `GLXFBConfig`.
pub type GLXFBConfig = *const FbConfig;

/// The configurations of each (display, screen).
type ConfigTable = HashMap<(usize, c_int), Vec<&'static FbConfig>>;

/// The configurations made so far, by (display, screen): leaked, so their addresses stay.
pub(super) fn configs(dpy: *mut Display, screen: c_int) -> Vec<&'static FbConfig> {
    static ALL: OnceLock<Mutex<ConfigTable>> = OnceLock::new();
    static NEXT_ID: Mutex<i32> = Mutex::new(1);
    let Some(x) = x() else {
        return Vec::new();
    };
    if dpy.is_null() {
        return Vec::new();
    }
    let mut all = ALL
        .get_or_init(Default::default)
        .lock()
        .unwrap_or_else(|e| e.into_inner());
    all.entry((dpy as usize, screen))
        .or_insert_with(|| {
            let mut template: XVisualInfo = unsafe { std::mem::zeroed() };
            template.screen = screen;
            template.depth = 24;
            template.class = xlib::TrueColor;
            let mut n = 0;
            let mask = xlib::VisualScreenMask | xlib::VisualDepthMask | xlib::VisualClassMask;
            // SAFETY: a live display from the program; the list is freed below.
            let list = unsafe { (x.XGetVisualInfo)(dpy, mask, &mut template, &mut n) };
            if list.is_null() {
                return Vec::new();
            }
            let visuals: Vec<c_ulong> =
                unsafe { std::slice::from_raw_parts(list, n.max(0) as usize) }
                    .iter()
                    .map(|v| v.visualid)
                    .collect();
            unsafe { (x.XFree)(list.cast()) };
            let mut id = NEXT_ID.lock().unwrap_or_else(|e| e.into_inner());
            let mut out = Vec::new();
            for double in [true, false] {
                for &visual in &visuals {
                    out.push(&*Box::leak(Box::new(FbConfig {
                        id: *id,
                        screen,
                        visual,
                        double,
                    })));
                    *id += 1;
                }
            }
            out
        })
        .clone()
}

/// Whether glXChooseVisual picked each visual for a double-buffered request (a context made
/// from it is double-buffered as asked).
pub(super) fn double_buffered() -> &'static Mutex<HashMap<c_ulong, bool>> {
    static V: OnceLock<Mutex<HashMap<c_ulong, bool>>> = OnceLock::new();
    V.get_or_init(Default::default)
}

/// A configuration's attribute (`None` for one GLX does not define).
pub(super) fn attribute(c: &FbConfig, attribute: c_int) -> Option<c_int> {
    Some(match attribute {
        GLX_USE_GL | GLX_RGBA | GLX_X_RENDERABLE => 1,
        GLX_BUFFER_SIZE => 32,
        GLX_LEVEL | GLX_STEREO | GLX_AUX_BUFFERS | GLX_SAMPLE_BUFFERS | GLX_SAMPLES => 0,
        GLX_DOUBLEBUFFER => c_int::from(c.double),
        GLX_RED_SIZE | GLX_GREEN_SIZE | GLX_BLUE_SIZE | GLX_ALPHA_SIZE | GLX_STENCIL_SIZE => 8,
        GLX_DEPTH_SIZE => 24,
        GLX_ACCUM_RED_SIZE | GLX_ACCUM_GREEN_SIZE | GLX_ACCUM_BLUE_SIZE | GLX_ACCUM_ALPHA_SIZE => {
            16
        }
        GLX_CONFIG_CAVEAT | GLX_TRANSPARENT_TYPE => GLX_NONE,
        GLX_X_VISUAL_TYPE => GLX_TRUE_COLOR,
        GLX_VISUAL_ID => c.visual as c_int,
        GLX_SCREEN => c.screen,
        GLX_DRAWABLE_TYPE => GLX_WINDOW_BIT | GLX_PIXMAP_BIT | GLX_PBUFFER_BIT,
        GLX_RENDER_TYPE => GLX_RGBA_BIT,
        GLX_FBCONFIG_ID => c.id,
        GLX_MAX_PBUFFER_WIDTH | GLX_MAX_PBUFFER_HEIGHT => MAX_SIDE as c_int,
        GLX_MAX_PBUFFER_PIXELS => (MAX_SIDE * MAX_SIDE) as c_int,
        _ => return None,
    })
}

/// The (attribute, value) pairs of a None-terminated list (at most 256).
///
/// # Safety
/// A non-null `list` must be None-terminated.
pub(super) unsafe fn pairs(list: *const c_int, boolean_flags: bool) -> Vec<(c_int, c_int)> {
    let mut out = Vec::new();
    if list.is_null() {
        return out;
    }
    let mut k = 0;
    while k < 512 {
        let a = unsafe { *list.add(k) };
        if a == 0 {
            break;
        }
        // glXChooseVisual's booleans (GLX_RGBA, GLX_DOUBLEBUFFER, GLX_STEREO) take no value
        if boolean_flags && matches!(a, GLX_USE_GL | GLX_RGBA | GLX_DOUBLEBUFFER | GLX_STEREO) {
            out.push((a, 1));
            k += 1;
        } else {
            out.push((a, unsafe { *list.add(k + 1) }));
            k += 2;
        }
    }
    out
}

/// Whether `c` meets the requested attributes (sizes as minimums, GLX_DONT_CARE anything).
pub(super) fn matches(c: &FbConfig, wanted: &[(c_int, c_int)], choose_visual: bool) -> bool {
    wanted.iter().all(|&(a, v)| {
        if v == GLX_DONT_CARE {
            return true;
        }
        let have = attribute(c, a);
        match a {
            GLX_DOUBLEBUFFER => {
                choose_visual && v != 0 && c.double || !choose_visual && (v != 0) == c.double
            }
            GLX_DRAWABLE_TYPE | GLX_RENDER_TYPE => have.is_some_and(|h| h & v == v),
            GLX_FBCONFIG_ID => have == Some(v),
            GLX_X_VISUAL_TYPE => v == GLX_TRUE_COLOR,
            GLX_CONFIG_CAVEAT | GLX_TRANSPARENT_TYPE => v == GLX_NONE,
            GLX_LEVEL | GLX_STEREO | GLX_SAMPLE_BUFFERS | GLX_SAMPLES | GLX_AUX_BUFFERS => {
                have.is_some_and(|h| h >= v)
            }
            GLX_X_RENDERABLE | GLX_RGBA | GLX_USE_GL => v == 0 || have == Some(1),
            _ => have.is_none_or(|h| h >= v),
        }
    })
}

/// A copy of `items` in memory from malloc (the program frees it with XFree).
pub(super) fn malloc_array<T: Copy>(items: &[T]) -> *mut T {
    if items.is_empty() {
        return std::ptr::null_mut();
    }
    // SAFETY: room for the items; XFree is free().
    unsafe {
        let p = libc::malloc(std::mem::size_of_val(items)).cast::<T>();
        if !p.is_null() {
            std::ptr::copy_nonoverlapping(items.as_ptr(), p, items.len());
        }
        p
    }
}

/// The visual `id` of the screen as a fresh XVisualInfo from Xlib (XFree frees it).
pub(super) fn visual_info(dpy: *mut Display, screen: c_int, id: c_ulong) -> *mut XVisualInfo {
    let Some(x) = x() else {
        return std::ptr::null_mut();
    };
    let mut template: XVisualInfo = unsafe { std::mem::zeroed() };
    template.visualid = id;
    template.screen = screen;
    let mut n = 0;
    // SAFETY: a live display.
    unsafe {
        (x.XGetVisualInfo)(
            dpy,
            xlib::VisualIDMask | xlib::VisualScreenMask,
            &mut template,
            &mut n,
        )
    }
}
