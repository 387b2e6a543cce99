//! MIT-SHM presentation: the picture written into a shared-memory segment the X server reads
//! (XShmPutImage) instead of sent down the connection (XPutImage), when the server has the
//! extension and the display is local. A segment is made for each presentation and removed
//! after it (nothing outlives a display or a window), and an X error while the server attaches
//! it (a server in another IPC namespace) is caught, so the caller falls back to XPutImage.
//! `GRAFIKA_XSHM=0` turns it off.

use std::collections::HashMap;
use std::os::raw::{c_char, c_int, c_uint};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Mutex, OnceLock};

use x11_dl::xlib::{self, Display, Visual, XErrorEvent, Xlib};
use x11_dl::xshm::{XShmSegmentInfo, Xext};

/// The program's libXext, if it can be loaded.
fn xext() -> Option<&'static Xext> {
    struct E(Xext);
    // SAFETY: the function table is read-only after opening.
    unsafe impl Send for E {}
    unsafe impl Sync for E {}
    static XEXT: OnceLock<Option<E>> = OnceLock::new();
    XEXT.get_or_init(|| Xext::open().ok().map(E))
        .as_ref()
        .map(|e| &e.0)
}

/// Set by [`trap`] when an X error arrives while a segment is attached.
static FAILED: AtomicBool = AtomicBool::new(false);

extern "C" fn trap(_: *mut Display, _: *mut XErrorEvent) -> c_int {
    FAILED.store(true, Ordering::SeqCst);
    0
}

/// Whether MIT-SHM may be tried on `dpy`: not turned off, a local display, the extension
/// there.
fn usable(x: &Xlib, xext: &Xext, dpy: *mut Display) -> bool {
    if std::env::var("GRAFIKA_XSHM").is_ok_and(|v| v == "0") {
        return false;
    }
    // SAFETY: a live display (the caller's); the string is Xlib's.
    let name = unsafe { std::ffi::CStr::from_ptr((x.XDisplayString)(dpy)) };
    let name = name.to_bytes();
    if !(name.starts_with(b":") || name.starts_with(b"unix:")) {
        return false;
    }
    // Asked once per display, under a lock: libXext records a display at its first query
    // without one, and two threads' first queries at once would record it twice.
    /// Whether each display (its address and name) has the extension.
    type Known = HashMap<(usize, Vec<u8>), bool>;
    static KNOWN: Mutex<Option<Known>> = Mutex::new(None);
    let mut known = KNOWN.lock().unwrap_or_else(|e| e.into_inner());
    *known
        .get_or_insert_with(HashMap::new)
        .entry((dpy as usize, name.to_vec()))
        // SAFETY: as above.
        .or_insert_with(|| unsafe { (xext.XShmQueryExtension)(dpy) } != 0)
}

/// Presents a `w` × `h` picture on `drawable` through a shared segment: `fill` writes the
/// image's bytes (given its bytes per line, bytes per pixel and whether it is LSB first).
/// `false` when MIT-SHM cannot be used here — nothing was drawn and the caller uses XPutImage.
///
/// # Safety
/// `dpy` must be a live display and `drawable` one of its drawables; `visual` its visual (or
/// null for the default).
pub(super) unsafe fn put(
    x: &Xlib,
    dpy: *mut Display,
    drawable: xlib::Drawable,
    visual: *mut Visual,
    (w, h): (usize, usize),
    fill: impl FnOnce(&mut [u8], usize, usize, bool),
) -> bool {
    let Some(xext) = xext() else {
        return false;
    };
    if !usable(x, xext, dpy) {
        return false;
    }
    let mut info = XShmSegmentInfo {
        shmseg: 0,
        shmid: -1,
        shmaddr: std::ptr::null_mut(),
        readOnly: xlib::False,
    };
    // SAFETY: Xlib makes the image structure; its data is the segment, detached and removed
    // before the structure is destroyed (its data pointer cleared first, so that Xlib frees
    // only the structure). Errors while attaching go to `trap`, the program's handler is put
    // back after.
    unsafe {
        let visual = if visual.is_null() {
            (x.XDefaultVisual)(dpy, (x.XDefaultScreen)(dpy))
        } else {
            visual
        };
        let img = (xext.XShmCreateImage)(
            dpy,
            visual,
            24,
            xlib::ZPixmap,
            std::ptr::null_mut(),
            &mut info,
            w as c_uint,
            h as c_uint,
        );
        if img.is_null() {
            return false;
        }
        let size = (*img).bytes_per_line as usize * h;
        info.shmid = libc::shmget(libc::IPC_PRIVATE, size.max(1), libc::IPC_CREAT | 0o600);
        if info.shmid < 0 {
            (x.XDestroyImage)(img);
            return false;
        }
        let addr = libc::shmat(info.shmid, std::ptr::null(), 0);
        if addr as isize == -1 {
            libc::shmctl(info.shmid, libc::IPC_RMID, std::ptr::null_mut());
            (x.XDestroyImage)(img);
            return false;
        }
        info.shmaddr = addr.cast::<c_char>();
        (*img).data = info.shmaddr;
        // Earlier requests' errors go to the program's handler, not to the trap.
        (x.XSync)(dpy, xlib::False);
        FAILED.store(false, Ordering::SeqCst);
        let previous = (x.XSetErrorHandler)(Some(trap));
        let attached = (xext.XShmAttach)(dpy, &mut info) != 0;
        (x.XSync)(dpy, xlib::False);
        (x.XSetErrorHandler)(previous);
        // Marked for removal now: it goes away once both sides have detached.
        libc::shmctl(info.shmid, libc::IPC_RMID, std::ptr::null_mut());
        let ok = attached && !FAILED.load(Ordering::SeqCst);
        if ok {
            let data = std::slice::from_raw_parts_mut(addr.cast::<u8>(), size);
            let bytes = ((*img).bits_per_pixel as usize).div_ceil(8).clamp(1, 4);
            fill(
                data,
                (*img).bytes_per_line as usize,
                bytes,
                (*img).byte_order == xlib::LSBFirst,
            );
            let gc = (x.XCreateGC)(dpy, drawable, 0, std::ptr::null_mut());
            (xext.XShmPutImage)(
                dpy,
                drawable,
                gc,
                img,
                0,
                0,
                0,
                0,
                w as c_uint,
                h as c_uint,
                xlib::False,
            );
            (x.XFreeGC)(dpy, gc);
            // The server has read the segment once the round trip is back.
            (x.XSync)(dpy, xlib::False);
            (xext.XShmDetach)(dpy, &mut info);
            (x.XSync)(dpy, xlib::False);
        }
        libc::shmdt(addr);
        (*img).data = std::ptr::null_mut();
        (x.XDestroyImage)(img);
        ok
    }
}
