//! GLUT emulation: headless, or in a real window.
//!
//! [`Glut`] owns the GL [`Context`] of its one window and runs GLUT's event loop. Without
//! `GRAFIKA_OUTPUT` a real window opens (the `window` feature: X11 or Wayland through winit,
//! pixels through softbuffer) with keyboard, special-key, mouse and motion callbacks (positions
//! in window pixels from the top left, as GLUT gives them), resize → reshape, redisplay on
//! expose, and timers in real time; with neither a display nor `GRAFIKA_OUTPUT`,
//! [`Glut::create_window`] fails with a message naming `GRAFIKA_OUTPUT`. When the environment
//! variable `GRAFIKA_OUTPUT` names a PNG path, no window opens: after the Nth
//! presented frame (glFlush or glFinish for a GLUT_SINGLE window, glutSwapBuffers for a
//! GLUT_DOUBLE one; N from `GRAFIKA_FRAMES`, default 1) that frame is written and the loop ends
//! (a path with `%d` gets every frame up to N, numbered from 1). If nothing is left to do before
//! the Nth frame — no redisplay pending, no timer, no idle callback — the last presented frame is
//! written. Reshape is called with the window size before the first display, as GLUT does.
//! Timers and idle callbacks run in virtual time: a 40 ms timer advances GLUT_ELAPSED_TIME by
//! 40 ms without waiting, so animations render as fast as the CPU allows and the same each run.

use std::collections::BTreeMap;
use std::path::PathBuf;

use crate::error::{Error, Result};
use crate::gl::Context;

pub use consts::*;
#[cfg(feature = "window")]
pub(crate) use events::WindowRequest;
pub use events::{device_get, layer_get};
pub use menu::{MenuCallback, MenuEntry, MenuStatusCallback, Menus, Popup};

mod consts;
mod events;
mod menu;
mod shapes;
mod teapot_data;
mod text;
#[cfg(feature = "window")]
mod window;

/// The callbacks a program can unregister by passing NULL (glutIdleFunc(NULL) …).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CallbackKind {
    /// glutDisplayFunc.
    Display,
    /// glutReshapeFunc (without one, the viewport follows the window).
    Reshape,
    /// glutKeyboardFunc.
    Keyboard,
    /// glutSpecialFunc.
    Special,
    /// glutMouseFunc.
    Mouse,
    /// glutMotionFunc.
    Motion,
    /// glutPassiveMotionFunc.
    PassiveMotion,
    /// glutIdleFunc.
    Idle,
    /// glutKeyboardUpFunc.
    KeyboardUp,
    /// glutSpecialUpFunc.
    SpecialUp,
    /// glutEntryFunc.
    Entry,
    /// glutVisibilityFunc.
    Visibility,
    /// glutWindowStatusFunc.
    WindowStatus,
    /// glutMouseWheelFunc.
    MouseWheel,
    /// glutCloseFunc, glutWMCloseFunc.
    Close,
    /// glutPositionFunc.
    Position,
}

type Callback = Box<dyn FnMut(&mut Glut)>;
type ReshapeCallback = Box<dyn FnMut(&mut Glut, i32, i32)>;
type KeyboardCallback = Box<dyn FnMut(&mut Glut, u8, i32, i32)>;
type SpecialCallback = Box<dyn FnMut(&mut Glut, i32, i32, i32)>;
type MouseCallback = Box<dyn FnMut(&mut Glut, i32, i32, i32, i32)>;
type MotionCallback = Box<dyn FnMut(&mut Glut, i32, i32)>;
type TimerCallback = Box<dyn FnMut(&mut Glut, i32)>;

/// An input event as the window system delivers it, with the pointer position in window
/// pixels from the top left: what [`Glut::deliver`] hands to the program's callbacks (a
/// scripted run, such as `grafika view --events`, is a list of them).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Event {
    /// An ASCII key went down: glutKeyboardFunc's callback.
    Key {
        /// The character.
        key: u8,
        /// Pointer x.
        x: i32,
        /// Pointer y.
        y: i32,
    },
    /// A special key (GLUT_KEY_LEFT …) went down: glutSpecialFunc's callback.
    Special {
        /// The GLUT_KEY_* code.
        key: i32,
        /// Pointer x.
        x: i32,
        /// Pointer y.
        y: i32,
    },
    /// A mouse button went down or up: glutMouseFunc's callback.
    Mouse {
        /// GLUT_LEFT_BUTTON, GLUT_MIDDLE_BUTTON or GLUT_RIGHT_BUTTON.
        button: i32,
        /// GLUT_DOWN or GLUT_UP.
        state: i32,
        /// Pointer x.
        x: i32,
        /// Pointer y.
        y: i32,
    },
    /// The pointer moved, with a button down (glutMotionFunc) or not (glutPassiveMotionFunc).
    Motion {
        /// Whether a button is down.
        dragging: bool,
        /// Pointer x.
        x: i32,
        /// Pointer y.
        y: i32,
    },
    /// The wheel turned one step (+1 away from the user): glutMouseWheelFunc's callback, or
    /// buttons 3 and 4 as freeglut reports them without one.
    Wheel {
        /// +1 or −1.
        direction: i32,
        /// Pointer x.
        x: i32,
        /// Pointer y.
        y: i32,
    },
}

/// Where frames go when running headless.
#[derive(Clone, Debug, PartialEq)]
pub struct Headless {
    /// GRAFIKA_OUTPUT: the PNG path (may contain `%d`).
    pub output: PathBuf,
    /// GRAFIKA_FRAMES: which presented frame ends the run (at least 1).
    pub frames: u64,
}

impl Headless {
    /// From `GRAFIKA_OUTPUT` and `GRAFIKA_FRAMES`; `None` without `GRAFIKA_OUTPUT`.
    pub fn from_env() -> Option<Headless> {
        let output = std::env::var_os("GRAFIKA_OUTPUT")?;
        let frames = std::env::var("GRAFIKA_FRAMES")
            .ok()
            .and_then(|v| v.trim().parse().ok())
            .filter(|&n| n >= 1)
            .unwrap_or(1);
        Some(Headless {
            output: PathBuf::from(output),
            frames,
        })
    }
}

/// A GLUT program's window, context and callbacks.
pub struct Glut {
    /// The window's GL context.
    pub gl: Context,
    mode: u32,
    size: (u32, u32),
    title: String,
    display: Option<Callback>,
    reshape: Option<ReshapeCallback>,
    keyboard: Option<KeyboardCallback>,
    special: Option<SpecialCallback>,
    mouse: Option<MouseCallback>,
    motion: Option<MotionCallback>,
    passive_motion: Option<MotionCallback>,
    idle: Option<Callback>,
    /// glutInitWindowPosition, and the initial size.
    init_position: Option<(i32, i32)>,
    init_size: (u32, u32),
    /// Where the window is (as far as the window system says).
    position: (i32, i32),
    /// glutReshapeWindow's request, carried out before the next callback.
    pending_size: Option<(u32, u32)>,
    /// Pending timers by (due time, sequence): the callback and its value.
    timers: BTreeMap<(u64, u64), (TimerCallback, i32)>,
    timer_seq: u64,
    now_ms: u64,
    redisplay: bool,
    leave: bool,
    swapped: u64,
    written: u64,
    menus: Menus,
    menu_status: Option<MenuStatusCallback>,
    /// freeglut's further callbacks and window state (`events.rs`).
    ext: events::Extra,
    /// Whether a real window shows it (requests then go to the window system).
    windowed: bool,
    /// Whether the loop has begun (the window reshaped and shown).
    started: bool,
}

impl Glut {
    /// glutInit + glutInitDisplayMode + glutInitWindowSize + glutCreateWindow: a window of
    /// `width` × `height` with display `mode` (GLUT_SINGLE or GLUT_DOUBLE, GLUT_DEPTH,
    /// GLUT_STENCIL, …). It renders headless when `GRAFIKA_OUTPUT` is set and opens a real window
    /// in [`Glut::main_loop`] otherwise; with neither `GRAFIKA_OUTPUT` nor a display
    /// (`DISPLAY` or `WAYLAND_DISPLAY`) it is an error that says to set `GRAFIKA_OUTPUT`.
    pub fn create_window(title: &str, mode: u32, width: u32, height: u32) -> Result<Glut> {
        if Headless::from_env().is_none() && !display_available() {
            return Err(no_display());
        }
        Glut::offscreen(title, mode, width, height)
    }

    /// The same window state without a window system: for rendering in memory
    /// ([`Glut::render_frame`], [`Glut::main_loop_headless`]), whatever the environment says.
    pub fn offscreen(title: &str, mode: u32, width: u32, height: u32) -> Result<Glut> {
        let mut gl = Context::new(width.max(1), height.max(1))?;
        gl.set_double_buffered(mode & GLUT_DOUBLE != 0);
        Ok(Glut {
            gl,
            mode,
            size: (width.max(1), height.max(1)),
            title: title.to_string(),
            display: None,
            reshape: None,
            keyboard: None,
            special: None,
            mouse: None,
            motion: None,
            passive_motion: None,
            idle: None,
            init_position: None,
            init_size: (width.max(1), height.max(1)),
            position: (0, 0),
            pending_size: None,
            timers: BTreeMap::new(),
            timer_seq: 0,
            now_ms: 0,
            redisplay: true,
            leave: false,
            swapped: 0,
            written: 0,
            menus: Menus::default(),
            menu_status: None,
            ext: events::Extra::default(),
            windowed: false,
            started: false,
        })
    }

    /// glutDisplayFunc.
    pub fn display_func(&mut self, f: impl FnMut(&mut Glut) + 'static) {
        self.display = Some(Box::new(f));
    }

    /// glutReshapeFunc.
    pub fn reshape_func(&mut self, f: impl FnMut(&mut Glut, i32, i32) + 'static) {
        self.reshape = Some(Box::new(f));
    }

    /// glutKeyboardFunc(f(key, x, y)): an ASCII key went down (no key events arrive when
    /// headless).
    pub fn keyboard_func(&mut self, f: impl FnMut(&mut Glut, u8, i32, i32) + 'static) {
        self.keyboard = Some(Box::new(f));
    }

    /// glutSpecialFunc(f(key, x, y)): a function, arrow or editing key (GLUT_KEY_*) went down.
    pub fn special_func(&mut self, f: impl FnMut(&mut Glut, i32, i32, i32) + 'static) {
        self.special = Some(Box::new(f));
    }

    /// glutMouseFunc(f(button, state, x, y)).
    pub fn mouse_func(&mut self, f: impl FnMut(&mut Glut, i32, i32, i32, i32) + 'static) {
        self.mouse = Some(Box::new(f));
    }

    /// glutMotionFunc(f(x, y)): the mouse moved with a button down.
    pub fn motion_func(&mut self, f: impl FnMut(&mut Glut, i32, i32) + 'static) {
        self.motion = Some(Box::new(f));
    }

    /// glutPassiveMotionFunc(f(x, y)): the mouse moved with no button down.
    pub fn passive_motion_func(&mut self, f: impl FnMut(&mut Glut, i32, i32) + 'static) {
        self.passive_motion = Some(Box::new(f));
    }

    /// glutInitWindowPosition(x, y): where the window opens (before glutMainLoop; the window
    /// manager may place it elsewhere).
    pub fn init_window_position(&mut self, x: i32, y: i32) {
        self.init_position = Some((x, y));
        self.position = (x, y);
    }

    /// glutReshapeWindow(width, height): the window (and its framebuffer) changes size before
    /// the next callback, which is then the reshape callback, followed by a redisplay.
    pub fn reshape_window(&mut self, width: i32, height: i32) {
        if width > 0 && height > 0 {
            self.pending_size = Some((width as u32, height as u32));
        }
    }

    /// Carries out a pending glutReshapeWindow: resizes and reshapes.
    fn apply_pending_size(&mut self) {
        if let Some((w, h)) = self.pending_size.take() {
            self.resized(w, h);
        }
    }

    /// The window now has `w` × `h` pixels: a framebuffer of that size, the reshape callback
    /// (or the default viewport), a redisplay.
    pub(crate) fn resized(&mut self, w: u32, h: u32) {
        let (w, h) = (w.max(1), h.max(1));
        if (w, h) != self.size && self.gl.resize(w, h).is_ok() {
            self.size = (w, h);
        }
        self.reshape_now();
        self.redisplay = true;
    }

    /// Calls the reshape callback with the window size (GLUT's default sets the viewport).
    fn reshape_now(&mut self) {
        let (w, h) = (self.size.0 as i32, self.size.1 as i32);
        match self.reshape.take() {
            Some(mut f) => {
                f(self, w, h);
                self.reshape.get_or_insert(f);
            }
            None => self.gl.viewport(0, 0, w, h),
        }
    }

    /// An ASCII key went down at (x, y).
    pub(crate) fn key_down(&mut self, key: u8, x: i32, y: i32) {
        if let Some(mut f) = self.keyboard.take() {
            f(self, key, x, y);
            self.keyboard.get_or_insert(f);
        }
    }

    /// A special key went down at (x, y).
    pub(crate) fn special_down(&mut self, key: i32, x: i32, y: i32) {
        if let Some(mut f) = self.special.take() {
            f(self, key, x, y);
            self.special.get_or_insert(f);
        }
    }

    /// A mouse button changed at (x, y).
    pub(crate) fn mouse_button(&mut self, button: i32, state: i32, x: i32, y: i32) {
        // A button with a menu attached belongs to the menu (GLUT 3 §6.7).
        if self.menus.attached(button).is_some() {
            return;
        }
        if let Some(mut f) = self.mouse.take() {
            f(self, button, state, x, y);
            self.mouse.get_or_insert(f);
        }
    }

    /// The mouse moved to (x, y), with a button down or not.
    pub(crate) fn mouse_moved(&mut self, dragging: bool, x: i32, y: i32) {
        let slot = if dragging {
            &mut self.motion
        } else {
            &mut self.passive_motion
        };
        if let Some(mut f) = slot.take() {
            f(self, x, y);
            let slot = if dragging {
                &mut self.motion
            } else {
                &mut self.passive_motion
            };
            slot.get_or_insert(f);
        }
    }

    /// Hands `e` to the callback registered for it, as if the window system had delivered it
    /// (a redisplay it asks for runs in the next turn of the loop).
    pub fn deliver(&mut self, e: Event) {
        match e {
            Event::Key { key, x, y } => self.key_down(key, x, y),
            Event::Special { key, x, y } => self.special_down(key, x, y),
            Event::Mouse {
                button,
                state,
                x,
                y,
            } => self.mouse_button(button, state, x, y),
            Event::Motion { dragging, x, y } => self.mouse_moved(dragging, x, y),
            Event::Wheel { direction, x, y } => self.wheel(direction, x, y),
        }
    }

    /// Runs the main loop in memory until nothing is left to do (no redisplay pending, no
    /// timer, no idle callback) or glutLeaveMainLoop, and returns the window's picture then.
    pub fn settle(&mut self) -> crate::Canvas {
        self.render_frame(u64::MAX)
    }

    /// Whether a display callback is registered (glutMainLoop needs one).
    pub fn has_display_func(&self) -> bool {
        self.display.is_some()
    }

    /// Unregisters a callback (what passing NULL to its glut*Func does).
    pub fn unset(&mut self, kind: CallbackKind) {
        match kind {
            CallbackKind::Display => self.display = None,
            CallbackKind::Reshape => self.reshape = None,
            CallbackKind::Keyboard => self.keyboard = None,
            CallbackKind::Special => self.special = None,
            CallbackKind::Mouse => self.mouse = None,
            CallbackKind::Motion => self.motion = None,
            CallbackKind::PassiveMotion => self.passive_motion = None,
            CallbackKind::Idle => self.idle = None,
            other => {
                self.unset_extra(other);
            }
        }
    }

    /// glutIdleFunc.
    pub fn idle_func(&mut self, f: impl FnMut(&mut Glut) + 'static) {
        self.idle = Some(Box::new(f));
    }

    /// glutTimerFunc(ms, f, value).
    pub fn timer_func(&mut self, ms: u32, f: impl FnMut(&mut Glut, i32) + 'static, value: i32) {
        self.timer_seq += 1;
        self.timers.insert(
            (self.now_ms + u64::from(ms), self.timer_seq),
            (Box::new(f), value),
        );
    }

    /// glutPostRedisplay.
    pub fn post_redisplay(&mut self) {
        self.redisplay = true;
    }

    /// glutSwapBuffers: presents the frame of a double-buffered window (the back buffer
    /// copied to the front one).
    pub fn swap_buffers(&mut self) {
        if self.mode & GLUT_DOUBLE != 0 {
            self.gl.swap_buffers();
            self.swapped += 1;
        }
    }

    /// glutLeaveMainLoop.
    pub fn leave_main_loop(&mut self) {
        self.leave = true;
    }

    /// glutSetWindowTitle.
    pub fn set_window_title(&mut self, title: &str) {
        self.title = title.to_string();
    }

    /// The window title.
    pub fn title(&self) -> &str {
        &self.title
    }

    /// glutGet (0 for what it does not know, as freeglut does for unknown states).
    pub fn get(&self, what: u32) -> i32 {
        let bit = |b: u32| i32::from(self.mode & b != 0);
        match what {
            GLUT_ELAPSED_TIME => self.now_ms.min(i32::MAX as u64) as i32,
            GLUT_WINDOW_WIDTH => self.size.0 as i32,
            GLUT_WINDOW_HEIGHT => self.size.1 as i32,
            GLUT_WINDOW_X => self.position.0,
            GLUT_WINDOW_Y => self.position.1,
            GLUT_WINDOW_BUFFER_SIZE => 24 + 8 * bit(GLUT_ALPHA),
            GLUT_WINDOW_RED_SIZE | GLUT_WINDOW_GREEN_SIZE | GLUT_WINDOW_BLUE_SIZE => 8,
            GLUT_WINDOW_ALPHA_SIZE => 8 * bit(GLUT_ALPHA),
            GLUT_WINDOW_DEPTH_SIZE => 24 * bit(GLUT_DEPTH),
            GLUT_WINDOW_STENCIL_SIZE => 8 * bit(GLUT_STENCIL),
            GLUT_WINDOW_ACCUM_RED_SIZE
            | GLUT_WINDOW_ACCUM_GREEN_SIZE
            | GLUT_WINDOW_ACCUM_BLUE_SIZE
            | GLUT_WINDOW_ACCUM_ALPHA_SIZE => 16 * bit(GLUT_ACCUM),
            GLUT_WINDOW_DOUBLEBUFFER => bit(GLUT_DOUBLE),
            GLUT_WINDOW_RGBA | GLUT_DISPLAY_MODE_POSSIBLE => 1,
            GLUT_SCREEN_WIDTH => self.size.0 as i32,
            GLUT_SCREEN_HEIGHT => self.size.1 as i32,
            GLUT_INIT_WINDOW_X => self.init_position.map_or(-1, |p| p.0),
            GLUT_INIT_WINDOW_Y => self.init_position.map_or(-1, |p| p.1),
            GLUT_INIT_WINDOW_WIDTH => self.init_size.0 as i32,
            GLUT_INIT_WINDOW_HEIGHT => self.init_size.1 as i32,
            GLUT_INIT_DISPLAY_MODE => self.mode as i32,
            other => self.get_extra(other).unwrap_or(0),
        }
    }

    /// Frames presented so far.
    fn presented(&self) -> u64 {
        if self.mode & GLUT_DOUBLE != 0 {
            self.swapped
        } else {
            self.gl.presented()
        }
    }

    /// The window's picture as a screenshot shows it: the front buffer (for a double-buffered
    /// window never swapped, whose front buffer holds nothing yet, what was drawn); alpha only
    /// with GLUT_ALPHA.
    fn frame_image(&mut self) -> crate::Canvas {
        let mut image = if self.mode & GLUT_DOUBLE != 0 && self.swapped == 0 {
            self.gl.picture().clone()
        } else {
            self.gl.front_buffer().clone()
        };
        if self.mode & GLUT_ALPHA == 0 {
            image.make_opaque();
        }
        image
    }

    /// Writes the frames presented since the last write, per `%d` or only the last.
    fn write_frame(&mut self, h: &Headless, force: bool) -> Result<bool> {
        let presented = self.presented().min(h.frames);
        let numbered = h.output.to_string_lossy().contains("%d");
        if numbered {
            while self.written < presented {
                self.written += 1;
                let path = PathBuf::from(
                    h.output
                        .to_string_lossy()
                        .replace("%d", &self.written.to_string()),
                );
                self.frame_image().write_png(&path)?;
            }
        }
        let done = presented >= h.frames;
        if (done || force) && !numbered {
            self.frame_image().write_png(&h.output)?;
        }
        Ok(done)
    }

    /// What glutMainLoop (or the first glutMainLoopEvent) does first: reshape with the window
    /// size (or the default viewport), then show the window.
    fn start(&mut self) {
        if std::mem::replace(&mut self.started, true) {
            return; // glutMainLoopEvent began the loop
        }
        self.apply_pending_size();
        self.reshape_now();
        self.map();
    }

    /// One turn of the main loop: a pending redisplay, else the next timer (advancing virtual
    /// time to it), else the idle callback (1 ms). False when there is nothing to do.
    fn step(&mut self) -> bool {
        self.step_with(true)
    }

    /// [`Glut::step`], with the idle callback or without (glutMainLoopEvent never calls it).
    fn step_with(&mut self, idle: bool) -> bool {
        if self.leave {
            return false;
        }
        self.apply_pending_size();
        if self.redisplay {
            self.redisplay = false;
            if let Some(mut f) = self.display.take() {
                f(self);
                self.display.get_or_insert(f);
            }
        } else if let Some(key) = self.timers.keys().next().copied() {
            let (mut f, value) = self.timers.remove(&key).expect("present");
            self.now_ms = self.now_ms.max(key.0);
            f(self, value);
        } else if let Some(mut f) = self.idle.take().filter(|_| idle) {
            self.now_ms += 1;
            f(self);
            self.idle.get_or_insert(f);
        } else {
            return false;
        }
        true
    }

    /// A bound on main-loop turns: a program that never presents its frame ends anyway.
    const MAX_STEPS: u64 = 10_000_000;

    /// glutMainLoop, headless: runs until the Nth frame is presented or nothing is left to do,
    /// then writes the frame. Returns the number of frames presented.
    pub fn main_loop_headless(&mut self, h: &Headless) -> Result<u64> {
        self.start();
        for _ in 0..Self::MAX_STEPS {
            if !self.step() {
                break;
            }
            if self.write_frame(h, false)? {
                return Ok(self.presented());
            }
        }
        self.write_frame(h, true)?;
        Ok(self.presented())
    }

    /// Whether glutLeaveMainLoop was called (the loop ended for that, not for its frames).
    pub fn left_main_loop(&self) -> bool {
        self.leave
    }

    /// glutMainLoopEvent: one turn of the loop without the idle callback, which only
    /// glutMainLoop calls (the first turn also reshapes and shows the window);
    /// headless (`h`), the frames presented so far are written. `true` once the last frame
    /// `h` asks for has been.
    pub fn main_loop_event(&mut self, h: Option<&Headless>) -> Result<bool> {
        self.start();
        self.step_with(false);
        match h {
            Some(h) => self.write_frame(h, false),
            None => Ok(false),
        }
    }

    /// Runs the main loop in memory until frame `n` (at least 1) is presented or nothing is left
    /// to do, and returns that frame's picture as the window shows it.
    pub fn render_frame(&mut self, n: u64) -> crate::Canvas {
        self.start();
        for _ in 0..Self::MAX_STEPS {
            if self.presented() >= n.max(1) || !self.step() {
                break;
            }
        }
        self.frame_image()
    }

    /// glutMainLoop: headless with `GRAFIKA_OUTPUT`, in a real window otherwise (until the
    /// window closes or glutLeaveMainLoop). Returns the number of frames presented.
    pub fn main_loop(&mut self) -> Result<u64> {
        self.leave = false;
        match Headless::from_env() {
            Some(h) => self.main_loop_headless(&h),
            None => self.main_loop_window(),
        }
    }

    #[cfg(feature = "window")]
    fn main_loop_window(&mut self) -> Result<u64> {
        window::run(self)
    }

    #[cfg(not(feature = "window"))]
    fn main_loop_window(&mut self) -> Result<u64> {
        Err(no_display())
    }
}

/// Whether a window system can be reached: the `window` feature and `DISPLAY` (X11) or
/// `WAYLAND_DISPLAY`.
fn display_available() -> bool {
    cfg!(feature = "window")
        && ["DISPLAY", "WAYLAND_DISPLAY"]
            .iter()
            .any(|v| std::env::var_os(v).is_some_and(|d| !d.is_empty()))
}

/// The error for a window with nowhere to go.
fn no_display() -> Error {
    Error::Invalid {
        what: "display",
        detail: if cfg!(feature = "window") {
            "no display to open a window on (neither DISPLAY nor WAYLAND_DISPLAY is set): set GRAFIKA_OUTPUT=frame.png to render headless".into()
        } else {
            "built without the `window` feature: set GRAFIKA_OUTPUT=frame.png to render headless"
                .into()
        },
    }
}

#[cfg(test)]
mod tests;
