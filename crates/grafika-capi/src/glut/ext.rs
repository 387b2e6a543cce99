//! freeglut's entry points beyond GLUT 3 (freeglut_std.h, freeglut_ext.h, freeglut_ucall.h), so
//! that every function Debian's libglut.so.3 exports exists:
//!
//! - the further callbacks (key releases, entry, visibility and window status, the wheel,
//!   close, position), each also in its `…Ucall` form with the program's `user_data`;
//! - the window requests (show, hide, iconify, move, full screen, cursor, pointer, icon title,
//!   key repeat), glutGetModifiers, glutMainLoopEvent, glutExit, window and menu data,
//!   glutInitDisplayString, glutExtensionSupported, glutGetProcAddress, glutReportErrors;
//! - the game mode (a window of the mode's size: the screen is the window here);
//! - what has no device or no meaning for an RGBA software context, answered as freeglut
//!   answers without the device: joysticks, spaceballs, dials, button boxes, tablets, multiple
//!   pointers, overlays, video resizing, colour maps, the GL 3+ context requests. Their
//!   callbacks are accepted and never called; their queries say there is no such thing.
//!
//! Not built: subwindows (glutCreateSubWindow warns and returns 0).

use super::*;
use std::collections::HashMap;

/// `void (*)(void *user_data)`.
pub type GlutVoidUcall = Option<unsafe extern "C" fn(*mut c_void)>;
/// `void (*)(int)`: entry, visibility, window status, app status.
pub type GlutIntFunc = Option<unsafe extern "C" fn(c_int)>;
/// `void (*)(int, void *user_data)`.
pub type GlutIntUcall = Option<unsafe extern "C" fn(c_int, *mut c_void)>;
/// `void (*)(int, int)`: position and the device callbacks of two values.
pub type GlutInt2Func = Option<unsafe extern "C" fn(c_int, c_int)>;
/// `void (*)(int, int, void *user_data)`.
pub type GlutInt2Ucall = Option<unsafe extern "C" fn(c_int, c_int, *mut c_void)>;
/// `void (*)(int, int, int)`.
pub type GlutInt3Func = Option<unsafe extern "C" fn(c_int, c_int, c_int)>;
/// `void (*)(int, int, int, void *user_data)`.
pub type GlutInt3Ucall = Option<unsafe extern "C" fn(c_int, c_int, c_int, *mut c_void)>;
/// `void (*)(int, int, int, int)`: the wheel, tablet buttons.
pub type GlutInt4Func = Option<unsafe extern "C" fn(c_int, c_int, c_int, c_int)>;
/// `void (*)(int, int, int, int, void *user_data)`.
pub type GlutInt4Ucall = Option<unsafe extern "C" fn(c_int, c_int, c_int, c_int, *mut c_void)>;
/// `void (*)(int, int, int, int, int)`: multi-pointer buttons.
pub type GlutInt5Func = Option<unsafe extern "C" fn(c_int, c_int, c_int, c_int, c_int)>;
/// `void (*)(int, int, int, int, int, void *user_data)`.
pub type GlutInt5Ucall =
    Option<unsafe extern "C" fn(c_int, c_int, c_int, c_int, c_int, *mut c_void)>;
/// `void (*)(unsigned char, int, int, void *user_data)`.
pub type GlutKeyboardUcall = Option<unsafe extern "C" fn(u8, c_int, c_int, *mut c_void)>;
/// `void (*)(unsigned int buttons, int x, int y, int z)`.
pub type GlutJoystickFunc = Option<unsafe extern "C" fn(c_uint, c_int, c_int, c_int)>;
/// `void (*)(unsigned int, int, int, int, void *user_data)`.
pub type GlutJoystickUcall = Option<unsafe extern "C" fn(c_uint, c_int, c_int, c_int, *mut c_void)>;
/// `void (*)(const char *fmt, va_list ap)`.
pub type GlutErrorFunc = Option<unsafe extern "C" fn(*const c_char, *mut c_void)>;
/// `void (*)(const char *fmt, va_list ap, void *user_data)`.
pub type GlutErrorUcall = Option<unsafe extern "C" fn(*const c_char, *mut c_void, *mut c_void)>;

/// The C typedefs of this module's callback types, for glut.h.
pub const TYPEDEFS: &str = "typedef void (*GlutVoidUcall)(void *);\n\
typedef void (*GlutIntFunc)(int);\ntypedef void (*GlutIntUcall)(int, void *);\n\
typedef void (*GlutInt2Func)(int, int);\ntypedef void (*GlutInt2Ucall)(int, int, void *);\n\
typedef void (*GlutInt3Func)(int, int, int);\ntypedef void (*GlutInt3Ucall)(int, int, int, void *);\n\
typedef void (*GlutInt4Func)(int, int, int, int);\ntypedef void (*GlutInt4Ucall)(int, int, int, int, void *);\n\
typedef void (*GlutInt5Func)(int, int, int, int, int);\ntypedef void (*GlutInt5Ucall)(int, int, int, int, int, void *);\n\
typedef void (*GlutKeyboardUcall)(unsigned char, int, int, void *);\n\
typedef void (*GlutJoystickFunc)(unsigned int, int, int, int);\ntypedef void (*GlutJoystickUcall)(unsigned int, int, int, int, void *);\n\
typedef void (*GlutErrorFunc)(const char *, va_list);\ntypedef void (*GlutErrorUcall)(const char *, va_list, void *);\n";

/// An error or warning callback: the function (taking user data or not, per the flag) and the
/// user data.
type Reporter = (
    unsafe extern "C" fn(*const c_char, *mut c_void, *mut c_void),
    usize,
    bool,
);

/// The state of these entry points outside the window.
#[derive(Default)]
struct Ext {
    key_repeat: Cell<c_int>,
    window_data: Cell<usize>,
    menu_data: RefCell<HashMap<c_int, usize>>,
    /// glutMenuDestroyFunc's callbacks by menu, with their user data.
    menu_destroy: RefCell<HashMap<c_int, (unsafe extern "C" fn(*mut c_void), usize)>>,
    game_mode: RefCell<String>,
    /// Whether the game mode is on, and whether it made the window.
    game_active: Cell<bool>,
    game_window: Cell<bool>,
    /// glutInitErrorFunc / glutInitWarningFunc (with their user data).
    error: Cell<Option<Reporter>>,
    warning: Cell<Option<Reporter>>,
    /// glutInitContextFunc's callback, called when a window is made.
    context_func: Cell<Option<(unsafe extern "C" fn(*mut c_void), usize, bool)>>,
    warned_loop_event: Cell<bool>,
}

thread_local! {
    static EXT: Ext = Ext::default();
}

fn ext<R>(f: impl FnOnce(&Ext) -> R) -> R {
    EXT.with(f)
}

/// A freeglut warning: to glutInitWarningFunc's callback if there is one, else stderr.
pub(crate) fn warning(message: &str) {
    match ext(|e| e.warning.get()) {
        Some((f, data, with_data)) => unsafe { report(f, data, with_data, message) },
        None => eprintln!("grafika GLUT: {message}"),
    }
}

/// Calls an error or warning callback with `message` as its format (`%` doubled, so the
/// va_list it gets, which holds nothing, is never read).
///
/// # Safety
/// `f` must be the program's callback of that kind.
unsafe fn report(
    f: unsafe extern "C" fn(*const c_char, *mut c_void, *mut c_void),
    data: usize,
    with_data: bool,
    message: &str,
) {
    let text =
        std::ffi::CString::new(message.replace('%', "%%").replace('\0', "")).unwrap_or_default();
    // An x86-64 va_list with nothing left to read.
    let mut empty = [0u64; 4];
    let ap = empty.as_mut_ptr().cast::<c_void>();
    if with_data {
        unsafe { f(text.as_ptr(), ap, data as *mut c_void) };
    } else {
        // SAFETY: the callback was registered without user data; the extra argument is
        // ignored by the C calling convention.
        let g: unsafe extern "C" fn(*const c_char, *mut c_void) = unsafe { std::mem::transmute(f) };
        unsafe { g(text.as_ptr(), ap) };
    }
}

/// freeglut's fatal error through glutInitErrorFunc's callback, if the program set one (which
/// may not return); otherwise (or when it returns) [`fatal`].
pub(crate) fn fatal_error(message: &str) -> ! {
    if let Some((f, data, with_data)) = ext(|e| e.error.get()) {
        unsafe { report(f, data, with_data, message) };
    }
    fatal(message)
}

/// Runs glutInitContextFunc's callback for a new window.
pub(crate) fn context_made() {
    if let Some((f, data, with_data)) = ext(|e| e.context_func.get()) {
        if with_data {
            unsafe { f(data as *mut c_void) };
        } else {
            let g: unsafe extern "C" fn() = unsafe { std::mem::transmute(f) };
            unsafe { g() };
        }
    }
}

/// Called when a menu is destroyed: its glutMenuDestroyFunc callback.
pub(crate) fn menu_destroyed(menu: c_int) {
    let entry = ext(|e| e.menu_destroy.borrow_mut().remove(&menu));
    ext(|e| e.menu_data.borrow_mut().remove(&menu));
    if let Some((f, data)) = entry {
        unsafe { f(data as *mut c_void) };
    }
}

/// A user-data pointer carried into a callback closure.
#[derive(Clone, Copy)]
struct Data(usize);

impl Data {
    fn new(p: *mut c_void) -> Data {
        Data(p as usize)
    }
    fn get(self) -> *mut c_void {
        self.0 as *mut c_void
    }
}

/// Registers a Ucall callback of the window (or unregisters it for NULL).
macro_rules! register_ucall {
    ($name:literal, $func:expr, $data:expr, $kind:expr, |$w:ident, $f:ident, $d:ident| $set:expr) => {{
        let $d = Data::new($data);
        register!($name, $func, $kind, |$w, $f| $set)
    }};
}

/// Parses glutInitDisplayString's words into a display mode (the capabilities grafika has;
/// comparisons such as `depth>=16` are taken as asking for the capability).
pub fn display_string_mode(s: &str) -> u32 {
    let mut mode = 0;
    for word in s.split_whitespace() {
        let name: String = word
            .chars()
            .take_while(|c| c.is_ascii_alphabetic())
            .collect();
        mode |= match name.as_str() {
            "alpha" => g::GLUT_ALPHA,
            "acca" | "acc" => g::GLUT_ACCUM,
            "depth" => g::GLUT_DEPTH,
            "double" => g::GLUT_DOUBLE,
            "stencil" => g::GLUT_STENCIL,
            _ => 0,
        };
    }
    mode
}

/// Parses a game mode string, `[W x H][:BPP][@HZ]`, into its (width, height, depth, rate);
/// what it leaves out is -1.
pub fn game_mode_values(s: &str) -> [c_int; 4] {
    let mut v = [-1; 4];
    let (size, rest) = s.split_once(':').map_or_else(
        || {
            s.split_once('@')
                .map_or((s, ""), |(a, b)| (a, &s[a.len()..][..1 + b.len()]))
        },
        |(a, b)| (a, b),
    );
    if let Some((w, h)) = size.split_once('x') {
        v[0] = w.trim().parse().unwrap_or(-1);
        v[1] = h.trim().parse().unwrap_or(-1);
    }
    let (bpp, hz) = rest.split_once('@').unwrap_or((rest, ""));
    v[2] = bpp.trim().parse().unwrap_or(-1);
    v[3] = hz.trim().parse().unwrap_or(-1);
    v
}

c_api! {
    GLUT_EXT;
    fn glutKeyboardUpFunc(callback: GlutKeyboardFunc) {
        register!("glutKeyboardUpFunc", callback, CallbackKind::KeyboardUp, |w, f| w.keyboard_up_func(move |w, k, x, y| in_callback(w, || unsafe { f(k, x, y) })))
    }
    fn glutSpecialUpFunc(callback: GlutSpecialFunc) {
        register!("glutSpecialUpFunc", callback, CallbackKind::SpecialUp, |w, f| w.special_up_func(move |w, k, x, y| in_callback(w, || unsafe { f(k, x, y) })))
    }
    fn glutEntryFunc(callback: GlutIntFunc) {
        register!("glutEntryFunc", callback, CallbackKind::Entry, |w, f| w.entry_func(move |w, s| in_callback(w, || unsafe { f(s) })))
    }
    fn glutVisibilityFunc(callback: GlutIntFunc) {
        register!("glutVisibilityFunc", callback, CallbackKind::Visibility, |w, f| w.visibility_func(move |w, s| in_callback(w, || unsafe { f(s) })))
    }
    fn glutWindowStatusFunc(callback: GlutIntFunc) {
        register!("glutWindowStatusFunc", callback, CallbackKind::WindowStatus, |w, f| w.window_status_func(move |w, s| in_callback(w, || unsafe { f(s) })))
    }
    fn glutMouseWheelFunc(callback: GlutInt4Func) {
        register!("glutMouseWheelFunc", callback, CallbackKind::MouseWheel, |w, f| w.mouse_wheel_func(move |w, a, b, x, y| in_callback(w, || unsafe { f(a, b, x, y) })))
    }
    fn glutCloseFunc(callback: GlutVoidFunc) {
        register!("glutCloseFunc", callback, CallbackKind::Close, |w, f| w.close_func(move |w| in_callback(w, || unsafe { f() })))
    }
    fn glutWMCloseFunc(callback: GlutVoidFunc) {
        register!("glutWMCloseFunc", callback, CallbackKind::Close, |w, f| w.close_func(move |w| in_callback(w, || unsafe { f() })))
    }
    fn glutPositionFunc(callback: GlutInt2Func) {
        register!("glutPositionFunc", callback, CallbackKind::Position, |w, f| w.position_func(move |w, x, y| in_callback(w, || unsafe { f(x, y) })))
    }
    fn glutDisplayFuncUcall(callback: GlutVoidUcall, data: *mut c_void) {
        if callback.is_none() {
            fatal("Fatal error in program.  NULL display callback not permitted in GLUT 3.0+ or freeglut 2.0.1+");
        }
        register_ucall!("glutDisplayFuncUcall", callback, data, CallbackKind::Display, |w, f, d| w.display_func(move |w| in_callback(w, || unsafe { f(d.get()) })))
    }
    fn glutReshapeFuncUcall(callback: GlutInt2Ucall, data: *mut c_void) {
        register_ucall!("glutReshapeFuncUcall", callback, data, CallbackKind::Reshape, |w, f, d| w.reshape_func(move |w, x, y| in_callback(w, || unsafe { f(x, y, d.get()) })))
    }
    fn glutKeyboardFuncUcall(callback: GlutKeyboardUcall, data: *mut c_void) {
        register_ucall!("glutKeyboardFuncUcall", callback, data, CallbackKind::Keyboard, |w, f, d| w.keyboard_func(move |w, k, x, y| in_callback(w, || unsafe { f(k, x, y, d.get()) })))
    }
    fn glutKeyboardUpFuncUcall(callback: GlutKeyboardUcall, data: *mut c_void) {
        register_ucall!("glutKeyboardUpFuncUcall", callback, data, CallbackKind::KeyboardUp, |w, f, d| w.keyboard_up_func(move |w, k, x, y| in_callback(w, || unsafe { f(k, x, y, d.get()) })))
    }
    fn glutSpecialFuncUcall(callback: GlutInt3Ucall, data: *mut c_void) {
        register_ucall!("glutSpecialFuncUcall", callback, data, CallbackKind::Special, |w, f, d| w.special_func(move |w, k, x, y| in_callback(w, || unsafe { f(k, x, y, d.get()) })))
    }
    fn glutSpecialUpFuncUcall(callback: GlutInt3Ucall, data: *mut c_void) {
        register_ucall!("glutSpecialUpFuncUcall", callback, data, CallbackKind::SpecialUp, |w, f, d| w.special_up_func(move |w, k, x, y| in_callback(w, || unsafe { f(k, x, y, d.get()) })))
    }
    fn glutMouseFuncUcall(callback: GlutInt4Ucall, data: *mut c_void) {
        register_ucall!("glutMouseFuncUcall", callback, data, CallbackKind::Mouse, |w, f, d| w.mouse_func(move |w, b, s, x, y| in_callback(w, || unsafe { f(b, s, x, y, d.get()) })))
    }
    fn glutMotionFuncUcall(callback: GlutInt2Ucall, data: *mut c_void) {
        register_ucall!("glutMotionFuncUcall", callback, data, CallbackKind::Motion, |w, f, d| w.motion_func(move |w, x, y| in_callback(w, || unsafe { f(x, y, d.get()) })))
    }
    fn glutPassiveMotionFuncUcall(callback: GlutInt2Ucall, data: *mut c_void) {
        register_ucall!("glutPassiveMotionFuncUcall", callback, data, CallbackKind::PassiveMotion, |w, f, d| w.passive_motion_func(move |w, x, y| in_callback(w, || unsafe { f(x, y, d.get()) })))
    }
    fn glutEntryFuncUcall(callback: GlutIntUcall, data: *mut c_void) {
        register_ucall!("glutEntryFuncUcall", callback, data, CallbackKind::Entry, |w, f, d| w.entry_func(move |w, s| in_callback(w, || unsafe { f(s, d.get()) })))
    }
    fn glutVisibilityFuncUcall(callback: GlutIntUcall, data: *mut c_void) {
        register_ucall!("glutVisibilityFuncUcall", callback, data, CallbackKind::Visibility, |w, f, d| w.visibility_func(move |w, s| in_callback(w, || unsafe { f(s, d.get()) })))
    }
    fn glutWindowStatusFuncUcall(callback: GlutIntUcall, data: *mut c_void) {
        register_ucall!("glutWindowStatusFuncUcall", callback, data, CallbackKind::WindowStatus, |w, f, d| w.window_status_func(move |w, s| in_callback(w, || unsafe { f(s, d.get()) })))
    }
    fn glutMouseWheelFuncUcall(callback: GlutInt4Ucall, data: *mut c_void) {
        register_ucall!("glutMouseWheelFuncUcall", callback, data, CallbackKind::MouseWheel, |w, f, d| w.mouse_wheel_func(move |w, a, b, x, y| in_callback(w, || unsafe { f(a, b, x, y, d.get()) })))
    }
    fn glutCloseFuncUcall(callback: GlutVoidUcall, data: *mut c_void) {
        register_ucall!("glutCloseFuncUcall", callback, data, CallbackKind::Close, |w, f, d| w.close_func(move |w| in_callback(w, || unsafe { f(d.get()) })))
    }
    fn glutWMCloseFuncUcall(callback: GlutVoidUcall, data: *mut c_void) {
        register_ucall!("glutWMCloseFuncUcall", callback, data, CallbackKind::Close, |w, f, d| w.close_func(move |w| in_callback(w, || unsafe { f(d.get()) })))
    }
    fn glutPositionFuncUcall(callback: GlutInt2Ucall, data: *mut c_void) {
        register_ucall!("glutPositionFuncUcall", callback, data, CallbackKind::Position, |w, f, d| w.position_func(move |w, x, y| in_callback(w, || unsafe { f(x, y, d.get()) })))
    }
    fn glutIdleFuncUcall(callback: GlutVoidUcall, data: *mut c_void) {
        require_init("glutIdleFuncUcall");
        let d = Data::new(data);
        let set = |w: &mut Glut| match callback {
            Some(f) => w.idle_func(move |w| in_callback(w, || unsafe { f(d.get()) })),
            None => w.unset(CallbackKind::Idle),
        };
        if with_window(set).is_none() {
            warning("glutIdleFuncUcall before glutCreateWindow: the callback is not kept");
        }
    }
    fn glutTimerFuncUcall(ms: c_uint, callback: GlutIntUcall, value: c_int, data: *mut c_void) {
        require_init("glutTimerFuncUcall");
        let (Some(f), d) = (callback, Data::new(data)) else {
            return;
        };
        let set = |w: &mut Glut| w.timer_func(ms, move |w, v| in_callback(w, || unsafe { f(v, d.get()) }), value);
        if with_window(set).is_none() {
            warning("glutTimerFuncUcall before glutCreateWindow: the timer is not kept");
        }
    }
    fn glutMenuStatusFuncUcall(callback: GlutInt3Ucall, data: *mut c_void) {
        let d = Data::new(data);
        window_or_exit("glutMenuStatusFuncUcall", |w| match callback {
            Some(f) => w.menu_status_func(move |w, s, x, y| in_callback(w, || unsafe { f(s, x, y, d.get()) })),
            None => w.unset_menu_status(),
        })
    }
    fn glutCreateMenuUcall(callback: GlutIntUcall, data: *mut c_void) -> c_int {
        let Some(f) = callback else {
            fatal("Function <glutCreateMenuUcall> called with a NULL callback.");
        };
        let d = Data::new(data);
        let callback: g::MenuCallback = std::rc::Rc::new(RefCell::new(move |w: &mut Glut, v| {
            in_callback(w, || unsafe { f(v, d.get()) })
        }));
        menus("glutCreateMenuUcall", |m| m.create(callback))
    }
    fn glutMenuDestroyFunc(callback: GlutVoidFunc) {
        let menu = menus("glutMenuDestroyFunc", |m| m.current());
        ext(|e| match callback {
            // SAFETY: called with one argument it ignores, as the C convention allows.
            Some(f) => { e.menu_destroy.borrow_mut().insert(menu, (unsafe { std::mem::transmute::<unsafe extern "C" fn(), unsafe extern "C" fn(*mut c_void)>(f) }, 0)); }
            None => { e.menu_destroy.borrow_mut().remove(&menu); }
        })
    }
    fn glutMenuDestroyFuncUcall(callback: GlutVoidUcall, data: *mut c_void) {
        let menu = menus("glutMenuDestroyFuncUcall", |m| m.current());
        ext(|e| match callback {
            Some(f) => { e.menu_destroy.borrow_mut().insert(menu, (f, data as usize)); }
            None => { e.menu_destroy.borrow_mut().remove(&menu); }
        })
    }
    fn glutSetMenuData(data: *mut c_void) {
        let menu = menus("glutSetMenuData", |m| m.current());
        ext(|e| e.menu_data.borrow_mut().insert(menu, data as usize));
    }
    fn glutGetMenuData() -> *mut c_void {
        let menu = menus("glutGetMenuData", |m| m.current());
        ext(|e| e.menu_data.borrow().get(&menu).copied().unwrap_or(0)) as *mut c_void
    }
    fn glutSetMenuFont(menu: c_int, font: *mut c_void) {
        let _ = menu;
        // Menus are drawn in grafika's own menu font; the handle is only checked.
        let _ = bitmap_font(font, "glutSetMenuFont");
    }
    fn glutSetWindowData(data: *mut c_void) {
        window_or_exit("glutSetWindowData", |_| ext(|e| e.window_data.set(data as usize)))
    }
    fn glutGetWindowData() -> *mut c_void {
        let mut p = 0;
        window_or_exit("glutGetWindowData", |_| p = ext(|e| e.window_data.get()));
        p as *mut c_void
    }
    fn glutShowWindow() { window_or_exit("glutShowWindow", |w| w.show_window(true)) }
    fn glutHideWindow() { window_or_exit("glutHideWindow", |w| w.show_window(false)) }
    fn glutIconifyWindow() { window_or_exit("glutIconifyWindow", |w| w.iconify_window()) }
    fn glutPushWindow() { window_or_exit("glutPushWindow", |_| {}) }
    fn glutPopWindow() { window_or_exit("glutPopWindow", |_| {}) }
    fn glutPositionWindow(x: c_int, y: c_int) { window_or_exit("glutPositionWindow", |w| w.position_window(x, y)) }
    fn glutFullScreen() { window_or_exit("glutFullScreen", |w| w.full_screen(true)) }
    fn glutLeaveFullScreen() { window_or_exit("glutLeaveFullScreen", |w| w.full_screen(false)) }
    fn glutFullScreenToggle() { window_or_exit("glutFullScreenToggle", |w| w.full_screen_toggle()) }
    fn glutSetCursor(cursor: c_int) { window_or_exit("glutSetCursor", |w| w.set_cursor(cursor)) }
    fn glutWarpPointer(x: c_int, y: c_int) { window_or_exit("glutWarpPointer", |w| w.warp_pointer(x, y)) }
    fn glutSetIconTitle(title: *const c_char) {
        let title = unsafe { text(title) };
        window_or_exit("glutSetIconTitle", |w| w.set_icon_title(&title))
    }
    fn glutPostWindowRedisplay(window: c_int) {
        if window == state(|s| s.window_id.get()) {
            window_or_exit("glutPostWindowRedisplay", |w| w.post_redisplay())
        }
    }
    fn glutIgnoreKeyRepeat(ignore: c_int) { window_or_exit("glutIgnoreKeyRepeat", |w| w.ignore_key_repeat(ignore != 0)) }
    fn glutSetKeyRepeat(mode: c_int) {
        if (g::GLUT_KEY_REPEAT_OFF..=g::GLUT_KEY_REPEAT_DEFAULT).contains(&mode) {
            ext(|e| e.key_repeat.set(mode));
        } else {
            fatal_error(&format!("Invalid glutSetKeyRepeat mode: {mode}"));
        }
    }
    fn glutGetModifiers() -> c_int { with_window(|w| w.modifiers()).unwrap_or(0) }
    fn glutDeviceGet(what: GLenum) -> c_int {
        let ignore = with_window(|w| w.get(g::GLUT_DEVICE_IGNORE_KEY_REPEAT) != 0).unwrap_or(false);
        g::device_get(what, ignore, ext(|e| e.key_repeat.get()))
    }
    fn glutLayerGet(what: GLenum) -> c_int { g::layer_get(what) }
    fn glutMainLoopEvent() {
        require_init("glutMainLoopEvent");
        let headless = g::Headless::from_env();
        if headless.is_none() && !ext(|e| e.warned_loop_event.replace(true)) {
            warning("glutMainLoopEvent runs the callbacks but shows no window (glutMainLoop does)");
        }
        // Without a window there is nothing to do (as in freeglut).
        let done = with_window(|w| match w.main_loop_event(headless.as_ref()) {
            Ok(d) => d,
            Err(e) => fatal(&e.to_string()),
        })
        .unwrap_or(false);
        if done {
            // The frames asked for are written: the run ends as glutMainLoop's would.
            std::process::exit(0);
        }
    }
    fn glutExit() {
        if state(|s| s.looping.get()) {
            with_window(|w| w.leave_main_loop());
            state(|s| s.destroy_after_loop.set(true));
        } else {
            destroy_window();
        }
        state(|s| s.initialized.set(false));
    }
    fn glutInitDisplayString(string: *const c_char) {
        let s = unsafe { text(string) };
        state(|st| st.mode.set(display_string_mode(&s)));
    }
    fn glutInitContextVersion(major: c_int, minor: c_int) { let _ = (major, minor); }
    fn glutInitContextFlags(flags: c_int) { let _ = flags; }
    fn glutInitContextProfile(profile: c_int) { let _ = profile; }
    fn glutInitContextFunc(callback: GlutVoidFunc) {
        // SAFETY: called with one argument it ignores, as the C convention allows.
        ext(|e| e.context_func.set(callback.map(|f| (unsafe { std::mem::transmute::<unsafe extern "C" fn(), unsafe extern "C" fn(*mut c_void)>(f) }, 0, false))))
    }
    fn glutInitContextFuncUcall(callback: GlutVoidUcall, data: *mut c_void) {
        ext(|e| e.context_func.set(callback.map(|f| (f, data as usize, true))))
    }
    fn glutInitErrorFunc(callback: GlutErrorFunc) {
        // SAFETY: called with one argument more, which it ignores.
        ext(|e| e.error.set(callback.map(|f| (unsafe { std::mem::transmute::<unsafe extern "C" fn(*const c_char, *mut c_void), unsafe extern "C" fn(*const c_char, *mut c_void, *mut c_void)>(f) }, 0, false))))
    }
    fn glutInitErrorFuncUcall(callback: GlutErrorUcall, data: *mut c_void) {
        ext(|e| e.error.set(callback.map(|f| (f, data as usize, true))))
    }
    fn glutInitWarningFunc(callback: GlutErrorFunc) {
        // SAFETY: as glutInitErrorFunc.
        ext(|e| e.warning.set(callback.map(|f| (unsafe { std::mem::transmute::<unsafe extern "C" fn(*const c_char, *mut c_void), unsafe extern "C" fn(*const c_char, *mut c_void, *mut c_void)>(f) }, 0, false))))
    }
    fn glutInitWarningFuncUcall(callback: GlutErrorUcall, data: *mut c_void) {
        ext(|e| e.warning.set(callback.map(|f| (f, data as usize, true))))
    }
    fn glutExtensionSupported(name: *const c_char) -> c_int {
        let name = unsafe { text(name) };
        if name.is_empty() || name.contains(' ') {
            return 0;
        }
        c_int::from(grafika::gl::EXTENSION_NAMES.split_whitespace().any(|e| e == name))
    }
    fn glutGetProcAddress(name: *const c_char) -> *const c_void {
        let name = unsafe { text(name) };
        crate::proc_address(&name)
    }
    fn glutReportErrors() {
        let mut errors = Vec::new();
        with_window(|w| loop {
            match w.gl.get_error() {
                0 => break,
                e => errors.push(e),
            }
        });
        for e in errors {
            warning(&format!("GL error: {}", grafika::glu::error_string(e).unwrap_or("unknown error")));
        }
    }
    fn glutCreateSubWindow(window: c_int, x: c_int, y: c_int, width: c_int, height: c_int) -> c_int {
        let _ = (window, x, y, width, height);
        warning("glutCreateSubWindow: subwindows are not supported (grafika's GLUT has one window)");
        0
    }
    fn glutGameModeString(string: *const c_char) {
        let s = unsafe { text(string) };
        ext(|e| *e.game_mode.borrow_mut() = s);
    }
    fn glutEnterGameMode() -> c_int {
        require_init("glutEnterGameMode");
        let [w, h, _, _] = game_mode_values(&ext(|e| e.game_mode.borrow().clone()));
        let made = state(|s| s.window.get().is_null());
        if made {
            if w > 0 && h > 0 {
                state(|s| s.size.set((w, h)));
            }
            unsafe { super::glutCreateWindow(c"FREEGLUT".as_ptr()) };
        } else if w > 0 && h > 0 {
            with_window(|win| win.reshape_window(w, h));
        }
        ext(|e| {
            e.game_active.set(true);
            e.game_window.set(made);
        });
        state(|s| s.window_id.get())
    }
    fn glutLeaveGameMode() {
        if ext(|e| e.game_active.replace(false)) && ext(|e| e.game_window.replace(false)) {
            let id = state(|s| s.window_id.get());
            unsafe { super::glutDestroyWindow(id) };
        }
    }
    fn glutGameModeGet(what: GLenum) -> c_int {
        let [w, h, bpp, hz] = game_mode_values(&ext(|e| e.game_mode.borrow().clone()));
        match what {
            g::GLUT_GAME_MODE_ACTIVE => c_int::from(ext(|e| e.game_active.get())),
            g::GLUT_GAME_MODE_POSSIBLE => 1,
            g::GLUT_GAME_MODE_WIDTH => w,
            g::GLUT_GAME_MODE_HEIGHT => h,
            g::GLUT_GAME_MODE_PIXEL_DEPTH => bpp,
            g::GLUT_GAME_MODE_REFRESH_RATE => hz,
            _ => 0,
        }
    }
    fn glutSetColor(index: c_int, red: GLfloat, green: GLfloat, blue: GLfloat) {
        let _ = (index, red, green, blue);
        warning("glutSetColor: the window is RGBA (no colour map)");
    }
    fn glutGetColor(index: c_int, component: c_int) -> GLfloat {
        let _ = (index, component);
        -1.0
    }
    fn glutCopyColormap(window: c_int) { let _ = window; }
    fn glutGetModeValues(mode: GLenum, size: *mut c_int) -> *mut c_int {
        let _ = mode;
        unsafe { crate::write(size, &[0]) };
        std::ptr::null_mut()
    }
    fn glutEstablishOverlay() { warning("glutEstablishOverlay: overlays are not supported"); }
    fn glutRemoveOverlay() {}
    fn glutUseLayer(layer: GLenum) { let _ = layer; }
    fn glutPostOverlayRedisplay() {}
    fn glutPostWindowOverlayRedisplay(window: c_int) { let _ = window; }
    fn glutShowOverlay() {}
    fn glutHideOverlay() {}
    fn glutOverlayDisplayFunc(callback: GlutVoidFunc) { let _ = callback; }
    fn glutOverlayDisplayFuncUcall(callback: GlutVoidUcall, data: *mut c_void) { let _ = (callback, data); }
    fn glutVideoResizeGet(what: GLenum) -> c_int { let _ = what; 0 }
    fn glutSetupVideoResizing() {}
    fn glutStopVideoResizing() {}
    fn glutVideoResize(x: c_int, y: c_int, width: c_int, height: c_int) { let _ = (x, y, width, height); }
    fn glutVideoPan(x: c_int, y: c_int, width: c_int, height: c_int) { let _ = (x, y, width, height); }
    fn glutJoystickFunc(callback: GlutJoystickFunc, interval: c_int) { let _ = (callback, interval); }
    fn glutJoystickFuncUcall(callback: GlutJoystickUcall, interval: c_int, data: *mut c_void) { let _ = (callback, interval, data); }
    fn glutForceJoystickFunc() {}
    fn glutJoystickNotWorking(ident: c_int) -> c_int { let _ = ident; 1 }
    fn glutJoystickGetNumAxes(ident: c_int) -> c_int { let _ = ident; 0 }
    fn glutJoystickGetNumButtons(ident: c_int) -> c_int { let _ = ident; 0 }
    fn glutJoystickGetDeadBand(ident: c_int, axis: c_int) -> GLfloat { let _ = (ident, axis); 0.0 }
    fn glutJoystickSetDeadBand(ident: c_int, axis: c_int, db: GLfloat) { let _ = (ident, axis, db); }
    fn glutJoystickGetSaturation(ident: c_int, axis: c_int) -> GLfloat { let _ = (ident, axis); 0.0 }
    fn glutJoystickSetSaturation(ident: c_int, axis: c_int, st: GLfloat) { let _ = (ident, axis, st); }
    fn glutJoystickGetMinRange(ident: c_int, axis: c_int) -> GLfloat { let _ = (ident, axis); 0.0 }
    fn glutJoystickSetMinRange(ident: c_int, axis: c_int, v: GLfloat) { let _ = (ident, axis, v); }
    fn glutJoystickGetMaxRange(ident: c_int, axis: c_int) -> GLfloat { let _ = (ident, axis); 0.0 }
    fn glutJoystickSetMaxRange(ident: c_int, axis: c_int, v: GLfloat) { let _ = (ident, axis, v); }
    fn glutJoystickGetCenter(ident: c_int, axis: c_int) -> GLfloat { let _ = (ident, axis); 0.0 }
    fn glutJoystickSetCenter(ident: c_int, axis: c_int, v: GLfloat) { let _ = (ident, axis, v); }
    fn glutSpaceballMotionFunc(callback: GlutInt3Func) { let _ = callback; }
    fn glutSpaceballMotionFuncUcall(callback: GlutInt3Ucall, data: *mut c_void) { let _ = (callback, data); }
    fn glutSpaceballRotateFunc(callback: GlutInt3Func) { let _ = callback; }
    fn glutSpaceballRotateFuncUcall(callback: GlutInt3Ucall, data: *mut c_void) { let _ = (callback, data); }
    fn glutSpaceballButtonFunc(callback: GlutInt2Func) { let _ = callback; }
    fn glutSpaceballButtonFuncUcall(callback: GlutInt2Ucall, data: *mut c_void) { let _ = (callback, data); }
    fn glutButtonBoxFunc(callback: GlutInt2Func) { let _ = callback; }
    fn glutButtonBoxFuncUcall(callback: GlutInt2Ucall, data: *mut c_void) { let _ = (callback, data); }
    fn glutDialsFunc(callback: GlutInt2Func) { let _ = callback; }
    fn glutDialsFuncUcall(callback: GlutInt2Ucall, data: *mut c_void) { let _ = (callback, data); }
    fn glutTabletMotionFunc(callback: GlutInt2Func) { let _ = callback; }
    fn glutTabletMotionFuncUcall(callback: GlutInt2Ucall, data: *mut c_void) { let _ = (callback, data); }
    fn glutTabletButtonFunc(callback: GlutInt4Func) { let _ = callback; }
    fn glutTabletButtonFuncUcall(callback: GlutInt4Ucall, data: *mut c_void) { let _ = (callback, data); }
    fn glutMultiEntryFunc(callback: GlutInt2Func) { let _ = callback; }
    fn glutMultiEntryFuncUcall(callback: GlutInt2Ucall, data: *mut c_void) { let _ = (callback, data); }
    fn glutMultiButtonFunc(callback: GlutInt5Func) { let _ = callback; }
    fn glutMultiButtonFuncUcall(callback: GlutInt5Ucall, data: *mut c_void) { let _ = (callback, data); }
    fn glutMultiMotionFunc(callback: GlutInt3Func) { let _ = callback; }
    fn glutMultiMotionFuncUcall(callback: GlutInt3Ucall, data: *mut c_void) { let _ = (callback, data); }
    fn glutMultiPassiveFunc(callback: GlutInt3Func) { let _ = callback; }
    fn glutMultiPassiveFuncUcall(callback: GlutInt3Ucall, data: *mut c_void) { let _ = (callback, data); }
    fn glutAppStatusFunc(callback: GlutIntFunc) { let _ = callback; }
    fn glutAppStatusFuncUcall(callback: GlutIntUcall, data: *mut c_void) { let _ = (callback, data); }
    fn glutSetVertexAttribCoord3(attrib: GLint) { let _ = attrib; }
    fn glutSetVertexAttribNormal(attrib: GLint) { let _ = attrib; }
    fn glutSetVertexAttribTexCoord2(attrib: GLint) { let _ = attrib; }
    fn glutSolidTeacup(size: GLdouble) { shape(|c| c.glut_solid_teacup(size)) }
    fn glutWireTeacup(size: GLdouble) { shape(|c| c.glut_wire_teacup(size)) }
    fn glutSolidTeaspoon(size: GLdouble) { shape(|c| c.glut_solid_teaspoon(size)) }
    fn glutWireTeaspoon(size: GLdouble) { shape(|c| c.glut_wire_teaspoon(size)) }
    fn glutSolidRhombicDodecahedron() { shape(|c| c.glut_solid_rhombic_dodecahedron()) }
    fn glutWireRhombicDodecahedron() { shape(|c| c.glut_wire_rhombic_dodecahedron()) }
    fn glutSolidSierpinskiSponge(levels: c_int, offset: *const GLdouble, scale: GLdouble) {
        let o = if offset.is_null() { [0.0; 3] } else { std::array::from_fn(|i| unsafe { offset.add(i).read_unaligned() }) };
        shape(|c| c.glut_solid_sierpinski_sponge(levels, o, scale))
    }
    fn glutWireSierpinskiSponge(levels: c_int, offset: *const GLdouble, scale: GLdouble) {
        let o = if offset.is_null() { [0.0; 3] } else { std::array::from_fn(|i| unsafe { offset.add(i).read_unaligned() }) };
        shape(|c| c.glut_wire_sierpinski_sponge(levels, o, scale))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn display_strings_and_game_modes_parse() {
        assert_eq!(
            display_string_mode("rgba double depth>=16 stencil"),
            g::GLUT_DOUBLE | g::GLUT_DEPTH | g::GLUT_STENCIL
        );
        assert_eq!(display_string_mode("rgb single"), 0);
        assert_eq!(game_mode_values("640x480:32@60"), [640, 480, 32, 60]);
        assert_eq!(game_mode_values("800x600"), [800, 600, -1, -1]);
        assert_eq!(game_mode_values("1024x768@75"), [1024, 768, -1, 75]);
        assert_eq!(game_mode_values(":16"), [-1, -1, 16, -1]);
        assert_eq!(game_mode_values("nonsense"), [-1; 4]);
    }
}
