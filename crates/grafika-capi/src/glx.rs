//! GLX 1.4 (glx.h) over grafika's contexts: any X11 program that renders through GLX runs on
//! grafika. Nothing goes through the X server's GLX extension: grafika draws into its own
//! colour, depth, stencil and accumulation buffers and puts the picture into the X window with
//! XPutImage — on glXSwapBuffers, and on glFlush and glFinish when the context is
//! single-buffered or draws to the front buffer. The drawable's size is read when a context is
//! made current and at each swap, and the buffers follow it.
//!
//! Configurations (GLXFBConfig, and the visuals glXChooseVisual picks): for every 24-bit
//! TrueColor visual of the screen, a double-buffered and a single-buffered one, each with 8
//! bits of red, green, blue and alpha, a 24-bit depth buffer (never 32: a 32-bit first config
//! makes polygon offset tests fail, see piglit-notes), an 8-bit stencil buffer and a 16-bit
//! accumulation buffer, no multisampling. Xlib is reached through `x11-dl` (the program's own
//! libX11, opened at the first GLX call).

use std::collections::HashMap;
use std::ffi::{c_char, c_int, c_uint, c_ulong, CStr};
use std::sync::{Mutex, OnceLock};

use grafika::gl::Context;
use x11_dl::xlib::{self, Display, XVisualInfo, Xlib};

mod config;
mod font;
mod shm;

use crate::c_api;
use crate::current::{self, Current};
use crate::types::*;

pub use config::consts;
use config::consts::*;
use config::{
    attribute, configs, double_buffered, malloc_array, matches, pairs, visual_info, GLXFBConfig,
    MAX_SIDE,
};

/// The program's libX11.
struct X(Xlib);

// SAFETY: Xlib's function table is read-only after opening; thread safety of each call is the
// program's (as with Xlib itself).
unsafe impl Send for X {}
unsafe impl Sync for X {}

pub(crate) fn x() -> Option<&'static Xlib> {
    static X11: OnceLock<Option<X>> = OnceLock::new();
    X11.get_or_init(|| Xlib::open().ok().map(X))
        .as_ref()
        .map(|x| &x.0)
}

/// A GLX context (`GLXContext` points to one).
pub struct GlxContext {
    pub(crate) context: Option<Context>,
    double: bool,
    display: *mut Display,
    drawable: c_ulong,
    read: c_ulong,
    visual: c_ulong,
}

/// `GLXContext`.
pub type GLXContext = *mut GlxContext;

/// Pbuffers: their sizes by XID (ids from the top of the XID space, which X never gives out).
fn pbuffers() -> &'static Mutex<HashMap<c_ulong, (u32, u32)>> {
    static P: OnceLock<Mutex<HashMap<c_ulong, (u32, u32)>>> = OnceLock::new();
    P.get_or_init(Default::default)
}

/// The drawable's size: a pbuffer's, or the X drawable's geometry.
fn drawable_size(dpy: *mut Display, d: c_ulong) -> Option<(u32, u32)> {
    if let Some(&s) = pbuffers().lock().unwrap_or_else(|e| e.into_inner()).get(&d) {
        return Some(s);
    }
    let x = x()?;
    let (mut root, mut px, mut py, mut w, mut h, mut border, mut depth) = (0, 0, 0, 0, 0, 0, 0);
    // SAFETY: a live display; a bad drawable is an X error the program's handler sees.
    let ok = unsafe {
        (x.XGetGeometry)(
            dpy,
            d,
            &mut root,
            &mut px,
            &mut py,
            &mut w,
            &mut h,
            &mut border,
            &mut depth,
        )
    };
    (ok != 0 && w > 0 && h > 0).then_some((w.min(MAX_SIDE), h.min(MAX_SIDE)))
}

/// Puts the context's front buffer into its drawable (nothing for a pbuffer).
fn present(g: &mut GlxContext) {
    let (Some(x), Some(c)) = (x(), g.context.as_mut()) else {
        return;
    };
    if g.drawable == 0
        || pbuffers()
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .contains_key(&g.drawable)
    {
        return;
    }
    let picture = c.front_buffer();
    let (w, h) = (picture.width() as usize, picture.height() as usize);
    let vi = visual_info(g.display, 0, g.visual);
    let (masks, visual) = if vi.is_null() {
        ([0xff0000, 0xff00, 0xff], std::ptr::null_mut())
    } else {
        // SAFETY: Xlib's answer; freed here.
        let v = unsafe { *vi };
        unsafe { (x.XFree)(vi.cast()) };
        ([v.red_mask, v.green_mask, v.blue_mask], v.visual)
    };
    let shift = |m: c_ulong| m.trailing_zeros();
    let pixels = picture.pixels();
    // The picture in the image's layout: `bpl` bytes a row, `bytes` a pixel, in its byte order.
    let fill = |data: &mut [u8], bpl: usize, bytes: usize, lsb: bool| {
        for (y, out) in data.chunks_exact_mut(bpl).enumerate().take(h) {
            // X's rows run down from the top; the picture's run up from the bottom
            let row = &pixels[(h - 1 - y) * w..(h - y) * w];
            for (p, o) in row.iter().zip(out.chunks_exact_mut(bytes)) {
                let v = (u32::from(p.r) << shift(masks[0]))
                    | (u32::from(p.g) << shift(masks[1]))
                    | (u32::from(p.b) << shift(masks[2]));
                if lsb {
                    o.copy_from_slice(&v.to_le_bytes()[..bytes]);
                } else {
                    o.copy_from_slice(&v.to_be_bytes()[4 - bytes..]);
                }
            }
        }
    };
    // SAFETY: the context's display and drawable, live while it is current.
    if unsafe { shm::put(x, g.display, g.drawable, visual, (w, h), fill) } {
        return;
    }
    // SAFETY: Xlib lays the image out (bits per pixel and row length of the server's format for
    // depth 24); its data is `data`, cleared again before XDestroyImage so that Xlib frees only
    // the structure.
    unsafe {
        let img = (x.XCreateImage)(
            g.display,
            visual,
            24,
            xlib::ZPixmap,
            0,
            std::ptr::null_mut(),
            w as c_uint,
            h as c_uint,
            32,
            0,
        );
        if img.is_null() {
            return;
        }
        let (bpl, bytes, lsb) = (
            (*img).bytes_per_line as usize,
            ((*img).bits_per_pixel as usize).div_ceil(8).clamp(1, 4),
            (*img).byte_order == xlib::LSBFirst,
        );
        let mut data = vec![0u8; bpl * h];
        fill(&mut data, bpl, bytes, lsb);
        (*img).data = data.as_mut_ptr().cast();
        let gc = (x.XCreateGC)(g.display, g.drawable, 0, std::ptr::null_mut());
        (x.XPutImage)(
            g.display,
            g.drawable,
            gc,
            img,
            0,
            0,
            0,
            0,
            w as c_uint,
            h as c_uint,
        );
        (x.XFreeGC)(g.display, gc);
        (*img).data = std::ptr::null_mut();
        (x.XDestroyImage)(img);
        (x.XFlush)(g.display);
    }
}

/// What glFlush and glFinish do for a GLX context: a single-buffered one (or one drawing to the
/// front buffer) shows its picture.
pub(crate) fn flushed() {
    if let Current::Glx(p) = current::get() {
        // SAFETY: the current pointer is live.
        let g = unsafe { &mut *p };
        let front = g.context.as_ref().is_some_and(|c| c.draws_to_front());
        if !g.double || front {
            present(g);
        }
    }
}

/// Makes `ctx` current on `draw` (and `read`), sizing its buffers to the drawable.
fn make_current(dpy: *mut Display, draw: c_ulong, read: c_ulong, ctx: GLXContext) -> c_int {
    if ctx.is_null() {
        if let Current::Glx(_) = current::get() {
            current::set(Current::None);
        }
        return 1;
    }
    if !is_live(ctx) {
        return 0; // GLXBadContext
    }
    // SAFETY: a live context from glXCreate(New)Context.
    let g = unsafe { &mut *ctx };
    let Some((w, h)) = drawable_size(dpy, draw) else {
        return 0;
    };
    match g.context.as_mut() {
        None => match Context::new(w, h) {
            Ok(mut c) => {
                c.set_double_buffered(g.double);
                // the viewport and scissor start as the drawable (OpenGL 1.3 §2.11.1)
                c.viewport(0, 0, w as i32, h as i32);
                c.scissor(0, 0, w as i32, h as i32);
                g.context = Some(c);
            }
            Err(_) => return 0,
        },
        Some(c) => {
            let p = c.picture();
            if (p.width(), p.height()) != (w, h) && c.resize(w, h).is_err() {
                return 0;
            }
        }
    }
    (g.display, g.drawable, g.read) = (dpy, draw, read);
    current::set(Current::Glx(ctx));
    1
}

fn current_glx() -> Option<&'static mut GlxContext> {
    match current::get() {
        // SAFETY: the current pointer is live while current.
        Current::Glx(p) => Some(unsafe { &mut *p }),
        _ => None,
    }
}

/// The contexts alive (made and not destroyed), by address: a destroyed or invented
/// `GLXContext` is refused instead of followed.
fn live() -> &'static Mutex<std::collections::HashSet<usize>> {
    static L: OnceLock<Mutex<std::collections::HashSet<usize>>> = OnceLock::new();
    L.get_or_init(Default::default)
}

fn is_live(ctx: GLXContext) -> bool {
    live()
        .lock()
        .unwrap_or_else(|e| e.into_inner())
        .contains(&(ctx as usize))
}

fn create(dpy: *mut Display, visual: c_ulong, double: bool) -> GLXContext {
    if dpy.is_null() {
        return std::ptr::null_mut();
    }
    let ctx = Box::into_raw(Box::new(GlxContext {
        context: None,
        double,
        display: dpy,
        drawable: 0,
        read: 0,
        visual,
    }));
    live()
        .lock()
        .unwrap_or_else(|e| e.into_inner())
        .insert(ctx as usize);
    ctx
}

/// A static C string.
fn c_str(s: &'static CStr) -> *const c_char {
    s.as_ptr()
}

c_api! {
    GLX;
    fn glXQueryExtension(dpy: *mut Display, errorBase: *mut c_int, eventBase: *mut c_int) -> c_int {
        unsafe { crate::write(errorBase, &[0]); crate::write(eventBase, &[0]); }
        c_int::from(!dpy.is_null() && x().is_some())
    }
    fn glXQueryVersion(dpy: *mut Display, major: *mut c_int, minor: *mut c_int) -> c_int {
        unsafe { crate::write(major, &[1]); crate::write(minor, &[4]); }
        c_int::from(!dpy.is_null())
    }
    fn glXQueryExtensionsString(dpy: *mut Display, screen: c_int) -> *const c_char {
        let _ = (dpy, screen);
        c_str(c"GLX_ARB_get_proc_address")
    }
    fn glXGetClientString(dpy: *mut Display, name: c_int) -> *const c_char {
        let _ = dpy;
        match name {
            GLX_VENDOR => c_str(c"grafika"),
            GLX_VERSION => c_str(c"1.4"),
            GLX_EXTENSIONS => c_str(c"GLX_ARB_get_proc_address"),
            _ => std::ptr::null(),
        }
    }
    fn glXQueryServerString(dpy: *mut Display, screen: c_int, name: c_int) -> *const c_char {
        let _ = screen;
        unsafe { glXGetClientString(dpy, name) }
    }
    fn glXChooseVisual(dpy: *mut Display, screen: c_int, attribList: *mut c_int) -> *mut XVisualInfo {
        let wanted = unsafe { pairs(attribList, true) };
        // GLX 1.2: without GLX_RGBA a colour-index visual is asked for, which grafika has not
        if !wanted.iter().any(|&(a, _)| a == GLX_RGBA) {
            return std::ptr::null_mut();
        }
        let double = wanted.iter().any(|&(a, v)| a == GLX_DOUBLEBUFFER && v != 0);
        let Some(c) = configs(dpy, screen).into_iter().find(|c| c.double == double && matches(c, &wanted, true)) else {
            return std::ptr::null_mut();
        };
        double_buffered().lock().unwrap_or_else(|e| e.into_inner()).insert(c.visual, double);
        visual_info(dpy, screen, c.visual)
    }
    fn glXGetConfig(dpy: *mut Display, visual: *mut XVisualInfo, attrib: c_int, value: *mut c_int) -> c_int {
        let Some(v) = (unsafe { visual.as_ref() }) else {
            return GLX_BAD_VISUAL;
        };
        let double = double_buffered().lock().unwrap_or_else(|e| e.into_inner()).get(&v.visualid).copied().unwrap_or(true);
        let Some(c) = configs(dpy, v.screen).into_iter().find(|c| c.visual == v.visualid && c.double == double) else {
            // a visual grafika does not render to: only GLX_USE_GL answers (false)
            if attrib == GLX_USE_GL {
                unsafe { crate::write(value, &[0]) };
                return 0;
            }
            return GLX_BAD_VISUAL;
        };
        match attribute(c, attrib) {
            Some(a) => {
                unsafe { crate::write(value, &[a]) };
                0
            }
            None => GLX_BAD_ATTRIBUTE,
        }
    }
    fn glXChooseFBConfig(dpy: *mut Display, screen: c_int, attribList: *const c_int, nitems: *mut c_int) -> *mut GLXFBConfig {
        let mut wanted = unsafe { pairs(attribList, false) };
        // GLX 1.3's defaults: window drawables, RGBA, double-buffering "don't care"
        if !wanted.iter().any(|&(a, _)| a == GLX_DOUBLEBUFFER) {
            wanted.push((GLX_DOUBLEBUFFER, GLX_DONT_CARE));
        }
        let found: Vec<GLXFBConfig> = configs(dpy, screen)
            .into_iter()
            .filter(|c| matches(c, &wanted, false))
            .map(|c| c as GLXFBConfig)
            .collect();
        unsafe { crate::write(nitems, &[found.len() as c_int]) };
        malloc_array(&found)
    }
    fn glXGetFBConfigs(dpy: *mut Display, screen: c_int, nelements: *mut c_int) -> *mut GLXFBConfig {
        let all: Vec<GLXFBConfig> = configs(dpy, screen).into_iter().map(|c| c as GLXFBConfig).collect();
        unsafe { crate::write(nelements, &[all.len() as c_int]) };
        malloc_array(&all)
    }
    fn glXGetFBConfigAttrib(dpy: *mut Display, config: GLXFBConfig, attribute_: c_int, value: *mut c_int) -> c_int {
        let _ = dpy;
        let Some(c) = (unsafe { config.as_ref() }) else {
            return GLX_BAD_ATTRIBUTE;
        };
        match attribute(c, attribute_) {
            Some(a) => {
                unsafe { crate::write(value, &[a]) };
                0
            }
            None => GLX_BAD_ATTRIBUTE,
        }
    }
    fn glXGetVisualFromFBConfig(dpy: *mut Display, config: GLXFBConfig) -> *mut XVisualInfo {
        match unsafe { config.as_ref() } {
            Some(c) => visual_info(dpy, c.screen, c.visual),
            None => std::ptr::null_mut(),
        }
    }
    fn glXCreateContext(dpy: *mut Display, vis: *mut XVisualInfo, shareList: GLXContext, direct: c_int) -> GLXContext {
        let _ = (shareList, direct);
        let Some(v) = (unsafe { vis.as_ref() }) else {
            return std::ptr::null_mut();
        };
        let double = double_buffered().lock().unwrap_or_else(|e| e.into_inner()).get(&v.visualid).copied().unwrap_or(true);
        create(dpy, v.visualid, double)
    }
    fn glXCreateNewContext(dpy: *mut Display, config: GLXFBConfig, renderType: c_int, shareList: GLXContext, direct: c_int) -> GLXContext {
        let _ = (shareList, direct);
        match unsafe { config.as_ref() } {
            Some(c) if renderType == GLX_RGBA_TYPE => create(dpy, c.visual, c.double),
            _ => std::ptr::null_mut(),
        }
    }
    fn glXDestroyContext(dpy: *mut Display, ctx: GLXContext) {
        let _ = dpy;
        if !live().lock().unwrap_or_else(|e| e.into_inner()).remove(&(ctx as usize)) {
            return; // not a context, or destroyed already
        }
        if current::get() == Current::Glx(ctx) {
            current::set(Current::None);
        }
        // SAFETY: from glXCreate(New)Context, destroyed once (it has left the live set).
        drop(unsafe { Box::from_raw(ctx) });
    }
    fn glXMakeCurrent(dpy: *mut Display, drawable: c_ulong, ctx: GLXContext) -> c_int {
        make_current(dpy, drawable, drawable, ctx)
    }
    fn glXMakeContextCurrent(dpy: *mut Display, draw: c_ulong, read: c_ulong, ctx: GLXContext) -> c_int {
        make_current(dpy, draw, read, ctx)
    }
    fn glXGetCurrentContext() -> GLXContext {
        match current::get() {
            Current::Glx(p) => p,
            _ => std::ptr::null_mut(),
        }
    }
    fn glXGetCurrentDrawable() -> c_ulong {
        current_glx().map_or(0, |g| g.drawable)
    }
    fn glXGetCurrentReadDrawable() -> c_ulong {
        current_glx().map_or(0, |g| g.read)
    }
    fn glXGetCurrentDisplay() -> *mut Display {
        current_glx().map_or(std::ptr::null_mut(), |g| g.display)
    }
    fn glXSwapBuffers(dpy: *mut Display, drawable: c_ulong) {
        let Some(g) = current_glx() else {
            return;
        };
        if g.drawable != drawable {
            return;
        }
        if let Some(c) = g.context.as_mut() {
            c.finish();
            c.swap_buffers();
        }
        present(g);
        // the window may have changed size: the buffers follow it
        if let (Some((w, h)), Some(c)) = (drawable_size(dpy, drawable), g.context.as_mut()) {
            let p = c.picture();
            if (p.width(), p.height()) != (w, h) {
                let _ = c.resize(w, h);
            }
        }
    }
    fn glXWaitGL() {
        if let Some(g) = current_glx() {
            if let Some(c) = g.context.as_mut() {
                c.finish();
            }
        }
        flushed();
    }
    fn glXWaitX() {
        if let (Some(g), Some(x)) = (current_glx(), x()) {
            unsafe { (x.XSync)(g.display, 0) };
        }
    }
    fn glXIsDirect(dpy: *mut Display, ctx: GLXContext) -> c_int {
        let _ = dpy;
        c_int::from(is_live(ctx))
    }
    fn glXCreateWindow(dpy: *mut Display, config: GLXFBConfig, win: c_ulong, attribList: *const c_int) -> c_ulong {
        let _ = (dpy, config, attribList);
        win
    }
    fn glXDestroyWindow(dpy: *mut Display, win: c_ulong) {
        let _ = (dpy, win);
    }
    fn glXCreatePixmap(dpy: *mut Display, config: GLXFBConfig, pixmap: c_ulong, attribList: *const c_int) -> c_ulong {
        let _ = (dpy, config, attribList);
        pixmap
    }
    fn glXDestroyPixmap(dpy: *mut Display, pixmap: c_ulong) {
        let _ = (dpy, pixmap);
    }
    fn glXCreateGLXPixmap(dpy: *mut Display, visual: *mut XVisualInfo, pixmap: c_ulong) -> c_ulong {
        let _ = (dpy, visual);
        pixmap
    }
    fn glXDestroyGLXPixmap(dpy: *mut Display, pixmap: c_ulong) {
        let _ = (dpy, pixmap);
    }
    fn glXCreatePbuffer(dpy: *mut Display, config: GLXFBConfig, attribList: *const c_int) -> c_ulong {
        static NEXT: Mutex<c_ulong> = Mutex::new(0xFFFF_0000);
        let _ = (dpy, config);
        let wanted = unsafe { pairs(attribList, false) };
        let size = |a: c_int| wanted.iter().find(|p| p.0 == a).map_or(0, |p| p.1.clamp(0, MAX_SIDE as c_int) as u32);
        let (w, h) = (size(GLX_PBUFFER_WIDTH).max(1), size(GLX_PBUFFER_HEIGHT).max(1));
        let mut next = NEXT.lock().unwrap_or_else(|e| e.into_inner());
        *next += 1;
        pbuffers().lock().unwrap_or_else(|e| e.into_inner()).insert(*next, (w, h));
        *next
    }
    fn glXDestroyPbuffer(dpy: *mut Display, pbuf: c_ulong) {
        let _ = dpy;
        pbuffers().lock().unwrap_or_else(|e| e.into_inner()).remove(&pbuf);
    }
    fn glXQueryDrawable(dpy: *mut Display, draw: c_ulong, attribute_: c_int, value: *mut c_uint) {
        let v = match attribute_ {
            GLX_WIDTH => drawable_size(dpy, draw).map_or(0, |s| s.0),
            GLX_HEIGHT => drawable_size(dpy, draw).map_or(0, |s| s.1),
            GLX_PRESERVED_CONTENTS | GLX_LARGEST_PBUFFER => 0,
            GLX_FBCONFIG_ID => configs(dpy, 0).first().map_or(0, |c| c.id as c_uint),
            _ => return,
        };
        unsafe { crate::write(value, &[v]) };
    }
    fn glXSelectEvent(dpy: *mut Display, draw: c_ulong, event_mask: c_ulong) {
        let _ = (dpy, draw, event_mask);
    }
    fn glXGetSelectedEvent(dpy: *mut Display, draw: c_ulong, event_mask: *mut c_ulong) {
        let _ = (dpy, draw);
        unsafe { crate::write(event_mask, &[0]) };
    }
    fn glXQueryContext(dpy: *mut Display, ctx: GLXContext, attribute_: c_int, value: *mut c_int) -> c_int {
        if !is_live(ctx) {
            return 5; // GLX_BAD_CONTEXT
        }
        let Some(g) = (unsafe { ctx.as_ref() }) else {
            return GLX_BAD_ATTRIBUTE;
        };
        let config = configs(dpy, 0).into_iter().find(|c| c.visual == g.visual && c.double == g.double);
        let v = match attribute_ {
            GLX_FBCONFIG_ID => config.map_or(0, |c| c.id),
            GLX_RENDER_TYPE => GLX_RGBA_TYPE,
            GLX_SCREEN => 0,
            _ => return GLX_BAD_ATTRIBUTE,
        };
        unsafe { crate::write(value, &[v]) };
        0
    }
    fn glXCopyContext(dpy: *mut Display, src: GLXContext, dst: GLXContext, mask: c_ulong) {
        let _ = dpy;
        if !is_live(src) || !is_live(dst) || src == dst {
            return;
        }
        if let (Some(s), Some(d)) = (unsafe { src.as_ref() }, unsafe { dst.as_mut() }) {
            if let (Some(sc), Some(dc)) = (s.context.as_ref(), d.context.as_mut()) {
                dc.copy_attribs_from(sc, mask as u32);
            }
        }
    }
    fn glXUseXFont(font: c_ulong, first: c_int, count: c_int, listBase: c_int) {
        if let (Some(g), Some(x)) = (current_glx(), x()) {
            let display = g.display;
            if let Some(c) = g.context.as_mut() {
                // SAFETY: the current context's display is live.
                unsafe { font::use_x_font(x, display, c, font, first, count, listBase) };
            }
        }
    }
    fn glXGetProcAddress(procName: *const GLubyte) -> Option<unsafe extern "C" fn()> {
        proc_address(procName)
    }
    fn glXGetProcAddressARB(procName: *const GLubyte) -> Option<unsafe extern "C" fn()> {
        proc_address(procName)
    }
}

/// glXGetProcAddress: every entry point grafika exports, null for the rest.
fn proc_address(name: *const GLubyte) -> Option<unsafe extern "C" fn()> {
    if name.is_null() {
        return None;
    }
    // SAFETY: a NUL-terminated name from the program.
    let name = unsafe { CStr::from_ptr(name.cast()) }.to_str().ok()?;
    let p = crate::proc_address(name);
    // SAFETY: the address of an `extern "C"` function grafika defines.
    (!p.is_null()).then(|| unsafe {
        std::mem::transmute::<*const std::ffi::c_void, unsafe extern "C" fn()>(p)
    })
}
