//! The GLUT entry points (glut.h, freeglut.h) over `grafika::glut::Glut`: one window at a time
//! (glutDestroyWindow, then glutCreateWindow again, gives a fresh one), headless with
//! `GRAFIKA_OUTPUT` or in a real window, and freeglut's glutLeaveMainLoop and glutSetOption
//! (GLUT_ACTION_ON_WINDOW_CLOSE).
//!
//! Misuse ends the program as freeglut does: a message on stderr and exit status 1 — glutInit
//! not called first, a callback or glutMainLoop with no window, a NULL display callback, a
//! window with nowhere to open.

use std::cell::{Cell, RefCell};
use std::ffi::CStr;

use grafika::glut::{self as g, CallbackKind, Glut};
use grafika::text::{GlutBitmapFont, GlutStrokeFont};

use crate::c_api;
use crate::current::{self, Current};
use crate::types::*;

/// glutDisplayFunc's and glutIdleFunc's callback: `void (*)(void)`.
pub type GlutVoidFunc = Option<unsafe extern "C" fn()>;
/// glutReshapeFunc's callback: `void (*)(int width, int height)`.
pub type GlutReshapeFunc = Option<unsafe extern "C" fn(c_int, c_int)>;
/// glutKeyboardFunc's callback: `void (*)(unsigned char key, int x, int y)`.
pub type GlutKeyboardFunc = Option<unsafe extern "C" fn(u8, c_int, c_int)>;
/// glutSpecialFunc's callback: `void (*)(int key, int x, int y)`.
pub type GlutSpecialFunc = Option<unsafe extern "C" fn(c_int, c_int, c_int)>;
/// glutMouseFunc's callback: `void (*)(int button, int state, int x, int y)`.
pub type GlutMouseFunc = Option<unsafe extern "C" fn(c_int, c_int, c_int, c_int)>;
/// glutMotionFunc's and glutPassiveMotionFunc's callback: `void (*)(int x, int y)`.
pub type GlutMotionFunc = Option<unsafe extern "C" fn(c_int, c_int)>;
/// glutMenuStatusFunc's callback: `void (*)(int status, int x, int y)`.
pub type GlutMenuStatusFunc = Option<unsafe extern "C" fn(c_int, c_int, c_int)>;
/// glutMenuStateFunc's callback: `void (*)(int status)`.
pub type GlutMenuStateFunc = Option<unsafe extern "C" fn(c_int)>;
/// glutCreateMenu's callback: `void (*)(int value)`.
pub type GlutMenuFunc = Option<unsafe extern "C" fn(c_int)>;
/// glutTimerFunc's callback: `void (*)(int value)`.
pub type GlutTimerFunc = Option<unsafe extern "C" fn(c_int)>;

/// What each GLUT font variable holds: a tag and the font's number, so a font is recognized by
/// its address or, should the program hold a copy of the variable (a copy relocation), by
/// its contents.
const FONT_TAG: usize = 0x6772_6166_0000;

/// Defines the font variables, as freeglut does (`GLUT_BITMAP_9_BY_15` is
/// `((void *)&glutBitmap9By15)`), each holding FONT_TAG plus its number, and lists them.
macro_rules! font_variables {
    ($($var:ident),* $(,)?) => {
        font_variables!(@each 0usize; $($var),*);

        /// The font variables' names: the bitmap fonts in `GlutBitmapFont::ALL`'s order, then
        /// the stroke fonts in `GlutStrokeFont::ALL`'s.
        const FONT_VARIABLES: &[&str] = &[$(stringify!($var)),*];

        /// The font variables, in [`FONT_VARIABLES`]' order.
        static FONT_VARIABLE_ADDRESSES: &[&usize] = &[$(&$var),*];
    };
    (@each $n:expr; $var:ident $(, $rest:ident)*) => {
        #[doc = concat!("A GLUT font handle's target: `&", stringify!($var), "`.")]
        #[no_mangle]
        #[allow(non_upper_case_globals)]
        pub static $var: usize = FONT_TAG + $n;
        font_variables!(@each $n + 1; $($rest),*);
    };
    (@each $n:expr;) => {};
}

font_variables!(
    glutBitmap8By13,
    glutBitmap9By15,
    glutBitmapTimesRoman10,
    glutBitmapTimesRoman24,
    glutBitmapHelvetica10,
    glutBitmapHelvetica12,
    glutBitmapHelvetica18,
    glutStrokeRoman,
    glutStrokeMonoRoman,
);

/// (variable, GLUT constant) for every font, as the headers declare them.
pub fn font_constants() -> impl Iterator<Item = (&'static str, &'static str)> {
    let constants = GlutBitmapFont::ALL
        .iter()
        .map(|f| f.glut_name())
        .chain(GlutStrokeFont::ALL.iter().map(|f| f.glut_name()));
    FONT_VARIABLES.iter().copied().zip(constants)
}

/// Which font variable (0–6 bitmap, 7–8 stroke) a GLUT font handle points at: by address, or
/// by the contents of a copy of the variable (read only where a variable could be: aligned,
/// not in the first page).
fn font_number(handle: *const c_void) -> Option<usize> {
    let vars = FONT_VARIABLE_ADDRESSES;
    vars.iter()
        .position(|v| std::ptr::eq(*v, handle.cast()))
        .or_else(|| {
            let p = handle.cast::<usize>();
            (p as usize >= 4096 && p.is_aligned())
                .then(|| unsafe { p.read() })
                .and_then(|v| v.checked_sub(FONT_TAG))
                .filter(|&k| k < vars.len())
        })
}

/// The bitmap font a GLUT font handle names; `None` (with freeglut's warning) otherwise.
fn bitmap_font(handle: *const c_void, function: &str) -> Option<GlutBitmapFont> {
    let font = font_number(handle).and_then(|k| GlutBitmapFont::ALL.get(k).copied());
    if font.is_none() {
        eprintln!("grafika GLUT: {function}: bitmap font {handle:p} not found. Make sure you're not passing a stroke font.");
    }
    font
}

/// The stroke font a GLUT font handle names; `None` (with freeglut's warning) otherwise.
fn stroke_font(handle: *const c_void, function: &str) -> Option<GlutStrokeFont> {
    let font = font_number(handle)
        .and_then(|k| k.checked_sub(GlutBitmapFont::ALL.len()))
        .and_then(|k| GlutStrokeFont::ALL.get(k).copied());
    if font.is_none() {
        eprintln!("grafika GLUT: {function}: stroke font {handle:p} not found. Make sure you're not passing a bitmap font.");
    }
    font
}

/// A C string's bytes (empty for null).
///
/// # Safety
/// A non-null `s` must be NUL-terminated.
unsafe fn c_bytes<'a>(s: *const u8) -> &'a [u8] {
    if s.is_null() {
        &[]
    } else {
        unsafe { CStr::from_ptr(s.cast()) }.to_bytes()
    }
}

/// GLUT's state outside the window: what glutInit* set, the window, the close action.
struct State {
    initialized: Cell<bool>,
    program: RefCell<String>,
    mode: Cell<u32>,
    size: Cell<(i32, i32)>,
    position: Cell<Option<(i32, i32)>>,
    action: Cell<i32>,
    window: Cell<*mut Glut>,
    window_id: Cell<c_int>,
    looping: Cell<bool>,
    destroy_after_loop: Cell<bool>,
    /// Timers and the idle callback set before the window exists (they are global in GLUT).
    pending_timers: RefCell<Vec<(u32, unsafe extern "C" fn(c_int), c_int)>>,
    pending_idle: Cell<GlutVoidFunc>,
    /// Menus made before the window exists (they are global in GLUT too).
    pending_menus: RefCell<g::Menus>,
}

thread_local! {
    static STATE: State = State {
        initialized: Cell::new(false),
        program: RefCell::new(String::from("grafika")),
        mode: Cell::new(0),
        size: Cell::new((300, 300)),
        position: Cell::new(None),
        action: Cell::new(g::GLUT_ACTION_EXIT),
        window: Cell::new(std::ptr::null_mut()),
        window_id: Cell::new(0),
        looping: Cell::new(false),
        destroy_after_loop: Cell::new(false),
        pending_timers: RefCell::new(Vec::new()),
        pending_idle: Cell::new(None),
        pending_menus: RefCell::new(g::Menus::default()),
    };
}

fn state<R>(f: impl FnOnce(&State) -> R) -> R {
    STATE.with(f)
}

/// freeglut's fatal error: the message, then exit status 1.
fn fatal(message: &str) -> ! {
    let program = state(|s| s.program.borrow().clone());
    eprintln!("grafika GLUT ({program}): {message}");
    std::process::exit(1)
}

fn require_init(function: &str) {
    if !state(|s| s.initialized.get()) {
        fatal(&format!(
            "Function <{function}> called without first calling 'glutInit'."
        ));
    }
}

/// Runs `f` on the window GLUT calls go to: the one of the running callback, else the created
/// one; `None` without a window.
fn with_window<R>(f: impl FnOnce(&mut Glut) -> R) -> Option<R> {
    if let Current::Glut(p) = current::get() {
        // SAFETY: see `current`.
        return Some(f(unsafe { &mut *p }));
    }
    let p = state(|s| s.window.get());
    // SAFETY: the window pointer is live until glutDestroyWindow clears it.
    unsafe { p.as_mut() }.map(f)
}

/// Like [`with_window`], but a missing window is freeglut's fatal error.
fn window_or_exit(function: &str, f: impl FnOnce(&mut Glut)) {
    require_init(function);
    if with_window(f).is_none() {
        fatal(&format!(
            "Function <{function}> called with no current window defined."
        ));
    }
}

/// Runs C callback code with the callback's window as the current context.
fn in_callback(w: &mut Glut, f: impl FnOnce()) {
    let previous = current::set(Current::Glut(w));
    f();
    current::set(previous);
}

fn add_timer(w: &mut Glut, ms: u32, f: unsafe extern "C" fn(c_int), value: c_int) {
    w.timer_func(ms, move |w, v| in_callback(w, || unsafe { f(v) }), value);
}

fn set_idle(w: &mut Glut, f: GlutVoidFunc) {
    match f {
        Some(f) => w.idle_func(move |w| in_callback(w, || unsafe { f() })),
        None => w.unset(CallbackKind::Idle),
    }
}

/// Frees the window (after the main loop, or at once outside it).
fn destroy_window() {
    let p = state(|s| s.window.replace(std::ptr::null_mut()));
    if p.is_null() {
        return;
    }
    if current::get() == Current::Glut(p) {
        current::set(Current::None);
    }
    // SAFETY: the pointer came from Box::into_raw in glutCreateWindow and is no longer shared.
    let mut w = unsafe { Box::from_raw(p) };
    // Menus are the program's, not the window's: the next window gets them.
    state(|s| *s.pending_menus.borrow_mut() = std::mem::take(w.menus()));
}

/// A C string as text ("" for null).
///
/// # Safety
/// A non-null `s` must be NUL-terminated.
unsafe fn text(s: *const c_char) -> String {
    if s.is_null() {
        String::new()
    } else {
        unsafe { CStr::from_ptr(s) }.to_string_lossy().into_owned()
    }
}

/// Runs `f` on the program's menus: the window's, or those made before it.
fn menus<R>(function: &str, f: impl FnOnce(&mut g::Menus) -> R) -> R {
    require_init(function);
    match with_window(|w| std::ptr::from_mut(w.menus())) {
        // SAFETY: the window outlives this call; nothing else borrows its menus meanwhile.
        Some(m) => f(unsafe { &mut *m }),
        None => state(|s| f(&mut s.pending_menus.borrow_mut())),
    }
}

/// Registers a callback of the window, or unregisters it for NULL.
macro_rules! register {
    ($name:literal, $func:expr, $kind:expr, |$w:ident, $f:ident| $set:expr) => {
        window_or_exit($name, |$w| match $func {
            Some($f) => $set,
            None => $w.unset($kind),
        })
    };
}

c_api! {
    GLUT;
    fn glutInit(argcp: *mut c_int, argv: *mut *mut c_char) {
        let _ = argcp;
        if !argv.is_null() {
            let name = unsafe { text(*argv) };
            if !name.is_empty() {
                state(|s| *s.program.borrow_mut() = name);
            }
        }
        state(|s| s.initialized.set(true));
    }
    fn glutInitDisplayMode(mode: c_uint) { state(|s| s.mode.set(mode)) }
    fn glutInitWindowSize(width: c_int, height: c_int) {
        if width > 0 && height > 0 {
            state(|s| s.size.set((width, height)));
        }
    }
    fn glutInitWindowPosition(x: c_int, y: c_int) { state(|s| s.position.set(Some((x, y)))) }
    fn glutCreateWindow(title: *const c_char) -> c_int {
        require_init("glutCreateWindow");
        if state(|s| s.looping.get()) {
            fatal("grafika's GLUT has one window: glutCreateWindow inside glutMainLoop is not supported.");
        }
        destroy_window();
        let (mode, (w, h), position) = state(|s| (s.mode.get(), s.size.get(), s.position.get()));
        let title = unsafe { text(title) };
        let mut window = match Glut::create_window(&title, mode, w as u32, h as u32) {
            Ok(window) => Box::new(window),
            Err(e) => fatal(&e.to_string()),
        };
        if let Some((x, y)) = position {
            window.init_window_position(x, y);
        }
        for (ms, f, value) in state(|s| std::mem::take(&mut *s.pending_timers.borrow_mut())) {
            add_timer(&mut window, ms, f, value);
        }
        if let Some(f) = state(|s| s.pending_idle.take()) {
            set_idle(&mut window, Some(f));
        }
        *window.menus() = state(|s| std::mem::take(&mut *s.pending_menus.borrow_mut()));
        let p = Box::into_raw(window);
        current::set(Current::Glut(p));
        let id = state(|s| {
            s.window.set(p);
            s.window_id.set(s.window_id.get() + 1);
            s.window_id.get()
        });
        ext::context_made();
        id
    }
    fn glutDestroyWindow(window: c_int) {
        let (id, looping) = state(|s| (s.window_id.get(), s.looping.get()));
        if window != id {
            return;
        }
        // glutCloseFunc's callback (it makes the window current itself).
        with_window(|w| w.closing());
        if looping {
            state(|s| s.destroy_after_loop.set(true));
            with_window(|w| w.leave_main_loop());
        } else {
            destroy_window();
        }
    }
    fn glutGetWindow() -> c_int {
        state(|s| if s.window.get().is_null() { 0 } else { s.window_id.get() })
    }
    fn glutSetWindow(window: c_int) { let _ = window; }
    fn glutDisplayFunc(callback: GlutVoidFunc) {
        if callback.is_none() {
            fatal("Fatal error in program.  NULL display callback not permitted in GLUT 3.0+ or freeglut 2.0.1+");
        }
        register!("glutDisplayFunc", callback, CallbackKind::Display, |w, f| w.display_func(move |w| in_callback(w, || unsafe { f() })))
    }
    fn glutReshapeFunc(callback: GlutReshapeFunc) {
        register!("glutReshapeFunc", callback, CallbackKind::Reshape, |w, f| w.reshape_func(move |w, x, y| in_callback(w, || unsafe { f(x, y) })))
    }
    fn glutKeyboardFunc(callback: GlutKeyboardFunc) {
        register!("glutKeyboardFunc", callback, CallbackKind::Keyboard, |w, f| w.keyboard_func(move |w, k, x, y| in_callback(w, || unsafe { f(k, x, y) })))
    }
    fn glutSpecialFunc(callback: GlutSpecialFunc) {
        register!("glutSpecialFunc", callback, CallbackKind::Special, |w, f| w.special_func(move |w, k, x, y| in_callback(w, || unsafe { f(k, x, y) })))
    }
    fn glutMouseFunc(callback: GlutMouseFunc) {
        register!("glutMouseFunc", callback, CallbackKind::Mouse, |w, f| w.mouse_func(move |w, b, st, x, y| in_callback(w, || unsafe { f(b, st, x, y) })))
    }
    fn glutMotionFunc(callback: GlutMotionFunc) {
        register!("glutMotionFunc", callback, CallbackKind::Motion, |w, f| w.motion_func(move |w, x, y| in_callback(w, || unsafe { f(x, y) })))
    }
    fn glutPassiveMotionFunc(callback: GlutMotionFunc) {
        register!("glutPassiveMotionFunc", callback, CallbackKind::PassiveMotion, |w, f| w.passive_motion_func(move |w, x, y| in_callback(w, || unsafe { f(x, y) })))
    }
    fn glutIdleFunc(callback: GlutVoidFunc) {
        require_init("glutIdleFunc");
        if with_window(|w| set_idle(w, callback)).is_none() {
            state(|s| s.pending_idle.set(callback));
        }
    }
    fn glutTimerFunc(ms: c_uint, callback: GlutTimerFunc, value: c_int) {
        require_init("glutTimerFunc");
        let Some(f) = callback else {
            return;
        };
        if with_window(|w| add_timer(w, ms, f, value)).is_none() {
            state(|s| s.pending_timers.borrow_mut().push((ms, f, value)));
        }
    }
    fn glutPostRedisplay() { window_or_exit("glutPostRedisplay", |w| w.post_redisplay()) }
    fn glutSwapBuffers() { window_or_exit("glutSwapBuffers", |w| w.swap_buffers()) }
    fn glutSetWindowTitle(title: *const c_char) {
        let title = unsafe { text(title) };
        window_or_exit("glutSetWindowTitle", |w| w.set_window_title(&title))
    }
    fn glutReshapeWindow(width: c_int, height: c_int) {
        window_or_exit("glutReshapeWindow", |w| w.reshape_window(width, height))
    }
    fn glutMainLoop() {
        require_init("glutMainLoop");
        let p = state(|s| s.window.get());
        if p.is_null() {
            fatal("Function <glutMainLoop> called with no current window defined.");
        }
        // SAFETY: as below.
        if !unsafe { &*p }.has_display_func() {
            let id = state(|s| s.window_id.get());
            fatal(&format!("ERROR:  No display callback registered for window {id}"));
        }
        state(|s| s.looping.set(true));
        // SAFETY: the window lives until destroy_window below; callbacks reach it through the
        // reference the loop hands them.
        let result = unsafe { &mut *p }.main_loop();
        state(|s| s.looping.set(false));
        if state(|s| s.destroy_after_loop.replace(false)) {
            destroy_window();
        }
        if let Err(e) = result {
            fatal(&e.to_string());
        }
        // Headless, the run ends with its frames — unless the program left the loop itself
        // (glutLeaveMainLoop) and asked to go on after it.
        let action = state(|s| s.action.get());
        let left = state(|s| s.window.get()) == p && unsafe { &*p }.left_main_loop();
        if action == g::GLUT_ACTION_EXIT || (g::Headless::from_env().is_some() && !left) {
            std::process::exit(0);
        }
        // As freeglut, the end of the loop ends the session: the window is destroyed (its close
        // callback called) and GLUT wants glutInit again.
        with_window(|w| w.closing());
        destroy_window();
        state(|s| {
            s.initialized.set(false);
            s.action.set(g::GLUT_ACTION_EXIT);
        });
    }
    fn glutLeaveMainLoop() { with_window(|w| w.leave_main_loop()); }
    fn glutSetOption(what: GLenum, value: c_int) {
        if what == g::GLUT_ACTION_ON_WINDOW_CLOSE {
            state(|s| s.action.set(value));
        }
    }
    fn glutGet(what: GLenum) -> c_int {
        if what == g::GLUT_ACTION_ON_WINDOW_CLOSE {
            return state(|s| s.action.get());
        }
        match with_window(|w| w.get(what)) {
            Some(v) => v,
            None => {
                let (mode, (w, h), position) = state(|s| (s.mode.get(), s.size.get(), s.position.get()));
                match what {
                    g::GLUT_INIT_WINDOW_WIDTH => w,
                    g::GLUT_INIT_WINDOW_HEIGHT => h,
                    g::GLUT_INIT_WINDOW_X => position.map_or(-1, |p| p.0),
                    g::GLUT_INIT_WINDOW_Y => position.map_or(-1, |p| p.1),
                    g::GLUT_INIT_DISPLAY_MODE => mode as c_int,
                    _ => 0,
                }
            }
        }
    }
    fn glutBitmapCharacter(font: *mut c_void, character: c_int) {
        require_init("glutBitmapCharacter");
        if let Some(f) = bitmap_font(font, "glutBitmapCharacter") {
            shape(|c| c.glut_bitmap_character(f, character));
        }
    }
    fn glutBitmapString(font: *mut c_void, string: *const u8) {
        require_init("glutBitmapString");
        if let Some(f) = bitmap_font(font, "glutBitmapString") {
            let text = unsafe { c_bytes(string) };
            shape(|c| c.glut_bitmap_string(f, text));
        }
    }
    fn glutBitmapWidth(font: *mut c_void, character: c_int) -> c_int {
        require_init("glutBitmapWidth");
        bitmap_font(font, "glutBitmapWidth").map_or(0, |f| f.font().width_of(character))
    }
    fn glutBitmapLength(font: *mut c_void, string: *const u8) -> c_int {
        require_init("glutBitmapLength");
        bitmap_font(font, "glutBitmapLength").map_or(0, |f| f.font().length(unsafe { c_bytes(string) }) as c_int)
    }
    fn glutBitmapHeight(font: *mut c_void) -> c_int {
        require_init("glutBitmapHeight");
        bitmap_font(font, "glutBitmapHeight").map_or(0, |f| f.font().height as c_int)
    }
    fn glutStrokeCharacter(font: *mut c_void, character: c_int) {
        require_init("glutStrokeCharacter");
        if let Some(f) = stroke_font(font, "glutStrokeCharacter") {
            shape(|c| c.glut_stroke_character(f, character));
        }
    }
    fn glutStrokeString(font: *mut c_void, string: *const u8) {
        require_init("glutStrokeString");
        if let Some(f) = stroke_font(font, "glutStrokeString") {
            let text = unsafe { c_bytes(string) };
            shape(|c| c.glut_stroke_string(f, text));
        }
    }
    fn glutStrokeWidthf(font: *mut c_void, character: c_int) -> GLfloat {
        require_init("glutStrokeWidth");
        stroke_font(font, "glutStrokeWidth").map_or(0.0, |f| f.font().width(character))
    }
    fn glutStrokeWidth(font: *mut c_void, character: c_int) -> c_int {
        require_init("glutStrokeWidth");
        stroke_font(font, "glutStrokeWidth").map_or(0, |f| f.font().width_rounded(character))
    }
    fn glutStrokeLengthf(font: *mut c_void, string: *const u8) -> GLfloat {
        require_init("glutStrokeLength");
        stroke_font(font, "glutStrokeLength").map_or(0.0, |f| f.font().length(unsafe { c_bytes(string) }))
    }
    fn glutStrokeLength(font: *mut c_void, string: *const u8) -> c_int {
        require_init("glutStrokeLength");
        stroke_font(font, "glutStrokeLength")
            .map_or(0, |f| f.font().length_rounded(unsafe { c_bytes(string) }))
    }
    fn glutStrokeHeight(font: *mut c_void) -> GLfloat {
        require_init("glutStrokeHeight");
        stroke_font(font, "glutStrokeHeight").map_or(0.0, |f| f.font().height)
    }
    fn glutCreateMenu(callback: GlutMenuFunc) -> c_int {
        let Some(f) = callback else {
            fatal("Function <glutCreateMenu> called with a NULL callback.");
        };
        let callback: g::MenuCallback = std::rc::Rc::new(RefCell::new(move |w: &mut Glut, v| {
            in_callback(w, || unsafe { f(v) })
        }));
        menus("glutCreateMenu", |m| m.create(callback))
    }
    fn glutDestroyMenu(menu: c_int) {
        menus("glutDestroyMenu", |m| m.destroy(menu));
        ext::menu_destroyed(menu);
    }
    fn glutGetMenu() -> c_int { menus("glutGetMenu", |m| m.current()) }
    fn glutSetMenu(menu: c_int) { menus("glutSetMenu", |m| m.set_current(menu)) }
    fn glutAddMenuEntry(label: *const c_char, value: c_int) {
        let label = unsafe { text(label) };
        menus("glutAddMenuEntry", |m| m.add(g::MenuEntry::Item { label, value }))
    }
    fn glutAddSubMenu(label: *const c_char, submenu: c_int) {
        let label = unsafe { text(label) };
        menus("glutAddSubMenu", |m| m.add(g::MenuEntry::SubMenu { label, menu: submenu }))
    }
    fn glutChangeToMenuEntry(item: c_int, label: *const c_char, value: c_int) {
        let label = unsafe { text(label) };
        menus("glutChangeToMenuEntry", |m| m.change(item, g::MenuEntry::Item { label, value }))
    }
    fn glutChangeToSubMenu(item: c_int, label: *const c_char, submenu: c_int) {
        let label = unsafe { text(label) };
        menus("glutChangeToSubMenu", |m| m.change(item, g::MenuEntry::SubMenu { label, menu: submenu }))
    }
    fn glutRemoveMenuItem(item: c_int) { menus("glutRemoveMenuItem", |m| m.remove(item)) }
    fn glutAttachMenu(button: c_int) { menus("glutAttachMenu", |m| m.attach(button)) }
    fn glutMenuStatusFunc(callback: GlutMenuStatusFunc) {
        window_or_exit("glutMenuStatusFunc", |w| match callback {
            Some(f) => w.menu_status_func(move |w, s, x, y| in_callback(w, || unsafe { f(s, x, y) })),
            None => w.unset_menu_status(),
        })
    }
    fn glutMenuStateFunc(callback: GlutMenuStateFunc) {
        window_or_exit("glutMenuStateFunc", |w| match callback {
            Some(f) => w.menu_status_func(move |w, s, _, _| in_callback(w, || unsafe { f(s) })),
            None => w.unset_menu_status(),
        })
    }
    fn glutDetachMenu(button: c_int) { menus("glutDetachMenu", |m| m.detach(button)) }
    fn glutSolidCube(size: GLdouble) { shape(|c| c.glut_solid_cube(size)) }
    fn glutWireCube(size: GLdouble) { shape(|c| c.glut_wire_cube(size)) }
    fn glutSolidSphere(radius: GLdouble, slices: GLint, stacks: GLint) { shape(|c| c.glut_solid_sphere(radius, slices, stacks)) }
    fn glutWireSphere(radius: GLdouble, slices: GLint, stacks: GLint) { shape(|c| c.glut_wire_sphere(radius, slices, stacks)) }
    fn glutSolidCone(base: GLdouble, height: GLdouble, slices: GLint, stacks: GLint) { shape(|c| c.glut_solid_cone(base, height, slices, stacks)) }
    fn glutWireCone(base: GLdouble, height: GLdouble, slices: GLint, stacks: GLint) { shape(|c| c.glut_wire_cone(base, height, slices, stacks)) }
    fn glutSolidCylinder(radius: GLdouble, height: GLdouble, slices: GLint, stacks: GLint) { shape(|c| c.glut_solid_cylinder(radius, height, slices, stacks)) }
    fn glutWireCylinder(radius: GLdouble, height: GLdouble, slices: GLint, stacks: GLint) { shape(|c| c.glut_wire_cylinder(radius, height, slices, stacks)) }
    fn glutSolidTorus(inner_radius: GLdouble, outer_radius: GLdouble, sides: GLint, rings: GLint) { shape(|c| c.glut_solid_torus(inner_radius, outer_radius, sides, rings)) }
    fn glutWireTorus(inner_radius: GLdouble, outer_radius: GLdouble, sides: GLint, rings: GLint) { shape(|c| c.glut_wire_torus(inner_radius, outer_radius, sides, rings)) }
    fn glutSolidTetrahedron() { shape(|c| c.glut_solid_tetrahedron()) }
    fn glutWireTetrahedron() { shape(|c| c.glut_wire_tetrahedron()) }
    fn glutSolidOctahedron() { shape(|c| c.glut_solid_octahedron()) }
    fn glutWireOctahedron() { shape(|c| c.glut_wire_octahedron()) }
    fn glutSolidDodecahedron() { shape(|c| c.glut_solid_dodecahedron()) }
    fn glutWireDodecahedron() { shape(|c| c.glut_wire_dodecahedron()) }
    fn glutSolidIcosahedron() { shape(|c| c.glut_solid_icosahedron()) }
    fn glutWireIcosahedron() { shape(|c| c.glut_wire_icosahedron()) }
    fn glutSolidTeapot(size: GLdouble) { shape(|c| c.glut_solid_teapot(size)) }
    fn glutWireTeapot(size: GLdouble) { shape(|c| c.glut_wire_teapot(size)) }
}

/// GLUT's objects draw with the current context (nothing without one).
fn shape(f: impl FnOnce(&mut grafika::gl::Context)) {
    current::with_gl((), f)
}

// After the macros it uses.
mod ext;
pub use ext::{GLUT_EXT, TYPEDEFS as EXT_TYPEDEFS};
