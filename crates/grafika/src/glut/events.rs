//! freeglut's further callbacks and window requests: key releases (glutKeyboardUpFunc,
//! glutSpecialUpFunc), the pointer entering and leaving (glutEntryFunc), the window being shown
//! or hidden (glutVisibilityFunc, glutWindowStatusFunc), the mouse wheel (glutMouseWheelFunc),
//! the window closing (glutCloseFunc) and moving (glutPositionFunc); and what a program asks of
//! its window — show, hide, iconify, move, full screen, the cursor, the pointer, the icon title,
//! key repeat. Headless, a request changes the window's state at once (and the visibility
//! callbacks hear of it); in a real window it is carried out by the window system
//! (`window.rs`), whose events then reach the callbacks.

use super::*;

/// glutEntryFunc's, glutVisibilityFunc's and glutWindowStatusFunc's callbacks.
type StateCallback = Box<dyn FnMut(&mut Glut, i32)>;

/// What a program asked of its real window, carried out between events.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum WindowRequest {
    /// glutShowWindow, glutHideWindow.
    Visible(bool),
    /// glutIconifyWindow.
    Iconify,
    /// glutPositionWindow.
    Position(i32, i32),
    /// glutFullScreen (true), glutLeaveFullScreen (false).
    FullScreen(bool),
    /// glutSetCursor.
    Cursor(i32),
    /// glutWarpPointer.
    Warp(i32, i32),
    /// glutSetIconTitle.
    IconTitle(String),
}

/// The further callbacks and window state.
pub(super) struct Extra {
    keyboard_up: Option<KeyboardCallback>,
    special_up: Option<SpecialCallback>,
    entry: Option<StateCallback>,
    visibility: Option<StateCallback>,
    window_status: Option<StateCallback>,
    mouse_wheel: Option<MouseCallback>,
    close: Option<Callback>,
    position: Option<MotionCallback>,
    /// GLUT_ACTIVE_* bits of the input event being delivered.
    pub(super) modifiers: i32,
    /// Whether the window is shown (GLUT_FULLY_RETAINED) or hidden.
    shown: bool,
    cursor: i32,
    pub(super) ignore_key_repeat: bool,
    /// The size before glutFullScreen, while full screen.
    windowed_size: Option<(u32, u32)>,
    pub(crate) requests: Vec<WindowRequest>,
}

impl Default for Extra {
    fn default() -> Extra {
        Extra {
            keyboard_up: None,
            special_up: None,
            entry: None,
            visibility: None,
            window_status: None,
            mouse_wheel: None,
            close: None,
            position: None,
            modifiers: 0,
            shown: true,
            cursor: GLUT_CURSOR_INHERIT,
            ignore_key_repeat: false,
            windowed_size: None,
            requests: Vec::new(),
        }
    }
}

/// Calls the callback in `$slot` (a field of `Extra`) with `$args`, putting it back after
/// (unless the callback replaced it).
macro_rules! deliver {
    ($glut:expr, $slot:ident $(, $arg:expr)*) => {
        if let Some(mut f) = $glut.ext.$slot.take() {
            f($glut $(, $arg)*);
            $glut.ext.$slot.get_or_insert(f);
        }
    };
}

impl Glut {
    /// glutKeyboardUpFunc.
    pub fn keyboard_up_func(&mut self, f: impl FnMut(&mut Glut, u8, i32, i32) + 'static) {
        self.ext.keyboard_up = Some(Box::new(f));
    }

    /// glutSpecialUpFunc.
    pub fn special_up_func(&mut self, f: impl FnMut(&mut Glut, i32, i32, i32) + 'static) {
        self.ext.special_up = Some(Box::new(f));
    }

    /// glutEntryFunc: GLUT_ENTERED or GLUT_LEFT.
    pub fn entry_func(&mut self, f: impl FnMut(&mut Glut, i32) + 'static) {
        self.ext.entry = Some(Box::new(f));
    }

    /// glutVisibilityFunc: GLUT_VISIBLE or GLUT_NOT_VISIBLE. As in freeglut, it takes the
    /// place of glutWindowStatusFunc's callback (visibility is told through the window status).
    pub fn visibility_func(&mut self, f: impl FnMut(&mut Glut, i32) + 'static) {
        self.ext.visibility = Some(Box::new(f));
        self.ext.window_status = None;
    }

    /// glutWindowStatusFunc: GLUT_FULLY_RETAINED, GLUT_HIDDEN, …; it takes the place of
    /// glutVisibilityFunc's callback.
    pub fn window_status_func(&mut self, f: impl FnMut(&mut Glut, i32) + 'static) {
        self.ext.window_status = Some(Box::new(f));
        self.ext.visibility = None;
    }

    /// glutMouseWheelFunc: (wheel, direction ±1, x, y); without it the wheel is buttons 3
    /// and 4.
    pub fn mouse_wheel_func(&mut self, f: impl FnMut(&mut Glut, i32, i32, i32, i32) + 'static) {
        self.ext.mouse_wheel = Some(Box::new(f));
    }

    /// glutCloseFunc (and glutWMCloseFunc): the window is closing.
    pub fn close_func(&mut self, f: impl FnMut(&mut Glut) + 'static) {
        self.ext.close = Some(Box::new(f));
    }

    /// glutPositionFunc: the window moved to (x, y).
    pub fn position_func(&mut self, f: impl FnMut(&mut Glut, i32, i32) + 'static) {
        self.ext.position = Some(Box::new(f));
    }

    /// Unregisters one of the further callbacks; `false` for a kind that is not one.
    pub(super) fn unset_extra(&mut self, kind: CallbackKind) -> bool {
        let e = &mut self.ext;
        match kind {
            CallbackKind::KeyboardUp => e.keyboard_up = None,
            CallbackKind::SpecialUp => e.special_up = None,
            CallbackKind::Entry => e.entry = None,
            // Either one is the window status callback.
            CallbackKind::Visibility | CallbackKind::WindowStatus => {
                e.visibility = None;
                e.window_status = None;
            }
            CallbackKind::MouseWheel => e.mouse_wheel = None,
            CallbackKind::Close => e.close = None,
            CallbackKind::Position => e.position = None,
            _ => return false,
        }
        true
    }

    /// An ASCII key went up at (x, y).
    pub(crate) fn key_up(&mut self, key: u8, x: i32, y: i32) {
        deliver!(self, keyboard_up, key, x, y);
    }

    /// A special key went up at (x, y).
    pub(crate) fn special_up(&mut self, key: i32, x: i32, y: i32) {
        deliver!(self, special_up, key, x, y);
    }

    /// The pointer entered (or left) the window.
    pub(crate) fn entered(&mut self, inside: bool) {
        deliver!(self, entry, if inside { GLUT_ENTERED } else { GLUT_LEFT });
    }

    /// The wheel turned by `direction` (±1) at (x, y): to glutMouseWheelFunc's callback, else
    /// as a press and release of button 3 (up) or 4 (down), as freeglut does.
    pub(crate) fn wheel(&mut self, direction: i32, x: i32, y: i32) {
        if self.ext.mouse_wheel.is_some() {
            deliver!(self, mouse_wheel, 0, direction, x, y);
        } else {
            let b = if direction > 0 { 3 } else { 4 };
            self.mouse_button(b, GLUT_DOWN, x, y);
            self.mouse_button(b, GLUT_UP, x, y);
        }
    }

    /// The window closes (the window system closes it, or glutDestroyWindow): glutCloseFunc's
    /// callback.
    pub fn closing(&mut self) {
        deliver!(self, close);
    }

    /// The window moved to (x, y).
    pub(crate) fn moved(&mut self, x: i32, y: i32) {
        self.position = (x, y);
        deliver!(self, position, x, y);
    }

    /// The window was shown or hidden: glutWindowStatusFunc's and glutVisibilityFunc's
    /// callbacks.
    pub(crate) fn shown(&mut self, shown: bool) {
        self.ext.shown = shown;
        let status = if shown {
            GLUT_FULLY_RETAINED
        } else {
            GLUT_HIDDEN
        };
        deliver!(self, window_status, status);
        deliver!(
            self,
            visibility,
            if shown {
                GLUT_VISIBLE
            } else {
                GLUT_NOT_VISIBLE
            }
        );
    }

    /// glutShowWindow and glutHideWindow.
    pub fn show_window(&mut self, show: bool) {
        self.request(WindowRequest::Visible(show));
    }

    /// glutIconifyWindow: hidden until shown again.
    pub fn iconify_window(&mut self) {
        self.request(WindowRequest::Iconify);
    }

    /// glutPositionWindow(x, y).
    pub fn position_window(&mut self, x: i32, y: i32) {
        self.request(WindowRequest::Position(x, y));
    }

    /// glutFullScreen (true) and glutLeaveFullScreen (false): headless, the screen is the
    /// window, so only the state changes.
    pub fn full_screen(&mut self, on: bool) {
        if on == self.ext.windowed_size.is_some() {
            return;
        }
        self.ext.windowed_size = on.then_some(self.size);
        self.request(WindowRequest::FullScreen(on));
    }

    /// glutFullScreenToggle.
    pub fn full_screen_toggle(&mut self) {
        let on = self.ext.windowed_size.is_none();
        self.full_screen(on);
    }

    /// glutSetCursor(cursor).
    pub fn set_cursor(&mut self, cursor: i32) {
        self.ext.cursor = cursor;
        self.request(WindowRequest::Cursor(cursor));
    }

    /// glutWarpPointer(x, y).
    pub fn warp_pointer(&mut self, x: i32, y: i32) {
        self.request(WindowRequest::Warp(x, y));
    }

    /// glutSetIconTitle(title).
    pub fn set_icon_title(&mut self, title: &str) {
        self.request(WindowRequest::IconTitle(title.to_string()));
    }

    /// glutIgnoreKeyRepeat(ignore): whether held keys repeat their callbacks.
    pub fn ignore_key_repeat(&mut self, ignore: bool) {
        self.ext.ignore_key_repeat = ignore;
    }

    /// glutGetModifiers: the GLUT_ACTIVE_* bits of the input event being delivered.
    pub fn modifiers(&self) -> i32 {
        self.ext.modifiers
    }

    /// A request for the window: carried out by the window system in a real window; headless,
    /// its effect on the state at once.
    fn request(&mut self, r: WindowRequest) {
        if self.windowed {
            self.ext.requests.push(r);
            return;
        }
        match r {
            WindowRequest::Visible(v) if v != self.ext.shown => self.shown(v),
            WindowRequest::Iconify if self.ext.shown => self.shown(false),
            WindowRequest::Position(x, y) => self.moved(x, y),
            _ => {}
        }
    }

    /// What glutMainLoop does first: the window is shown.
    pub(super) fn map(&mut self) {
        if self.ext.shown {
            self.shown(true);
        }
    }

    /// glutGet's further values (`None` for another).
    pub(super) fn get_extra(&self, what: u32) -> Option<i32> {
        Some(match what {
            GLUT_WINDOW_CURSOR => self.ext.cursor,
            _ => return None,
        })
    }
}

/// glutDeviceGet(what): a keyboard, a three-button mouse, no other devices; the key-repeat
/// settings (`ignore`: the window's glutIgnoreKeyRepeat, `repeat`: glutSetKeyRepeat's mode).
pub fn device_get(what: u32, ignore: bool, repeat: i32) -> i32 {
    match what {
        GLUT_HAS_KEYBOARD | GLUT_HAS_MOUSE => 1,
        GLUT_NUM_MOUSE_BUTTONS => 3,
        GLUT_DEVICE_IGNORE_KEY_REPEAT => i32::from(ignore),
        GLUT_DEVICE_KEY_REPEAT => repeat,
        _ => 0,
    }
}

/// glutLayerGet(what), as freeglut answers without overlays.
pub fn layer_get(what: u32) -> i32 {
    match what {
        GLUT_TRANSPARENT_INDEX | GLUT_OVERLAY_DAMAGED => -1,
        _ => 0,
    }
}
