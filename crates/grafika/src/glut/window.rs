//! GLUT's main loop in a real window: winit for the window and its events (X11 or Wayland),
//! softbuffer to show the framebuffer.
//!
//! The loop follows freeglut's: the reshape callback with the window's size before the first
//! display; the display callback whenever a redisplay is posted or the window is exposed; the
//! keyboard callback for keys with an ASCII code, the special callback for function, arrow and
//! editing keys, mouse, motion and passive-motion callbacks, positions in window pixels from
//! the top left; timers in real time (GLUT_ELAPSED_TIME is real milliseconds here); the idle
//! callback whenever there is nothing else to do. Closing the window or glutLeaveMainLoop ends
//! the loop. freeglut's further events (key releases, the pointer entering and leaving, the
//! window hidden or shown, moved, closed, the wheel) reach their callbacks, and what the program
//! asks of its window (`WindowRequest`) is carried out between events.

use std::num::NonZeroU32;
use std::rc::Rc;
use std::time::{Duration, Instant};

use winit::application::ApplicationHandler;
use winit::dpi::{PhysicalPosition, PhysicalSize};
use winit::event::{ElementState, MouseButton, MouseScrollDelta, WindowEvent};
use winit::event_loop::{ActiveEventLoop, ControlFlow, EventLoop};
use winit::keyboard::ModifiersState;
use winit::keyboard::{Key, NamedKey};
use winit::window::{CursorIcon, Fullscreen, Window, WindowId};

use super::*;

/// What a key press is to GLUT.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum GlutKey {
    /// A key with an ASCII code (glutKeyboardFunc).
    Ascii(u8),
    /// A special key (glutSpecialFunc), a GLUT_KEY_* code.
    Special(i32),
}

/// The GLUT meaning of a key, if it has one: named keys by their ASCII control code or GLUT_KEY_*
/// code, others by the single ASCII character they type.
pub(crate) fn glut_key(key: &Key, text: Option<&str>) -> Option<GlutKey> {
    use GlutKey::*;
    if let Key::Named(named) = key {
        let k = match named {
            NamedKey::Escape => Ascii(27),
            NamedKey::Enter => Ascii(13),
            NamedKey::Tab => Ascii(9),
            NamedKey::Backspace => Ascii(8),
            NamedKey::Delete => Ascii(127),
            NamedKey::Space => Ascii(b' '),
            NamedKey::ArrowLeft => Special(GLUT_KEY_LEFT),
            NamedKey::ArrowUp => Special(GLUT_KEY_UP),
            NamedKey::ArrowRight => Special(GLUT_KEY_RIGHT),
            NamedKey::ArrowDown => Special(GLUT_KEY_DOWN),
            NamedKey::PageUp => Special(GLUT_KEY_PAGE_UP),
            NamedKey::PageDown => Special(GLUT_KEY_PAGE_DOWN),
            NamedKey::Home => Special(GLUT_KEY_HOME),
            NamedKey::End => Special(GLUT_KEY_END),
            NamedKey::Insert => Special(GLUT_KEY_INSERT),
            NamedKey::F1 => Special(1),
            NamedKey::F2 => Special(2),
            NamedKey::F3 => Special(3),
            NamedKey::F4 => Special(4),
            NamedKey::F5 => Special(5),
            NamedKey::F6 => Special(6),
            NamedKey::F7 => Special(7),
            NamedKey::F8 => Special(8),
            NamedKey::F9 => Special(9),
            NamedKey::F10 => Special(10),
            NamedKey::F11 => Special(11),
            NamedKey::F12 => Special(GLUT_KEY_F12),
            _ => return None,
        };
        return Some(k);
    }
    let text = match key {
        Key::Character(c) => Some(c.as_str()),
        _ => text,
    }?;
    let mut chars = text.chars();
    match (chars.next(), chars.next()) {
        (Some(c), None) if c.is_ascii() => Some(Ascii(c as u8)),
        _ => None,
    }
}

/// The GLUT button of a mouse button (the wheel comes as buttons 3 and 4).
pub(crate) fn glut_button(b: MouseButton) -> Option<i32> {
    match b {
        MouseButton::Left => Some(GLUT_LEFT_BUTTON),
        MouseButton::Middle => Some(GLUT_MIDDLE_BUTTON),
        MouseButton::Right => Some(GLUT_RIGHT_BUTTON),
        _ => None,
    }
}

/// Copies the framebuffer (rows bottom first, RGBA) into a window buffer of `width` × `height`
/// 0RGB words (rows top first); what the framebuffer does not cover is black.
pub(crate) fn blit(fb: &crate::Canvas, out: &mut [u32], width: usize, height: usize) {
    let (fw, fh) = (fb.width() as usize, fb.height() as usize);
    let pixels = fb.pixels();
    for (row, line) in out.chunks_mut(width).take(height).enumerate() {
        line.fill(0);
        if row >= fh {
            continue;
        }
        let src = &pixels[(fh - 1 - row) * fw..][..fw];
        for (o, p) in line.iter_mut().zip(src) {
            *o = (u32::from(p.r) << 16) | (u32::from(p.g) << 8) | u32::from(p.b);
        }
    }
}

type Surface = softbuffer::Surface<Rc<Window>, Rc<Window>>;

struct App<'a> {
    glut: &'a mut Glut,
    start: Instant,
    window: Option<Rc<Window>>,
    surface: Option<Surface>,
    cursor: (i32, i32),
    buttons: u32,
    error: Option<Error>,
    shown: u64,
}

impl App<'_> {
    fn now(&mut self) {
        self.glut.now_ms = self.start.elapsed().as_millis() as u64;
    }

    fn fail(&mut self, el: &ActiveEventLoop, e: Error) {
        self.error.get_or_insert(e);
        el.exit();
    }

    /// Shows the framebuffer.
    fn present(&mut self) {
        let (Some(window), Some(surface)) = (&self.window, &mut self.surface) else {
            return;
        };
        let size = window.inner_size();
        let (Some(w), Some(h)) = (NonZeroU32::new(size.width), NonZeroU32::new(size.height)) else {
            return;
        };
        if surface.resize(w, h).is_err() {
            return;
        }
        if let Ok(mut buffer) = surface.buffer_mut() {
            let mut image = self.glut.frame_image();
            self.glut.menus.draw_popup(&mut image);
            blit(
                &image,
                &mut buffer,
                size.width as usize,
                size.height as usize,
            );
            let _ = buffer.present();
        }
        self.shown = self.glut.presented();
    }

    /// Carries out what the program asked of its window since the last turn.
    fn carry_out_requests(&mut self) {
        let Some(window) = &self.window else {
            return;
        };
        for r in std::mem::take(&mut self.glut.ext.requests) {
            match r {
                WindowRequest::Visible(v) => window.set_visible(v),
                WindowRequest::Iconify => window.set_minimized(true),
                WindowRequest::Position(x, y) => {
                    window.set_outer_position(PhysicalPosition::new(x, y))
                }
                WindowRequest::FullScreen(on) => {
                    window.set_fullscreen(on.then_some(Fullscreen::Borderless(None)))
                }
                WindowRequest::Cursor(c) => {
                    window.set_cursor_visible(c != GLUT_CURSOR_NONE);
                    window.set_cursor(cursor_icon(c));
                }
                WindowRequest::Warp(x, y) => {
                    let _ = window.set_cursor_position(PhysicalPosition::new(x, y));
                }
                WindowRequest::IconTitle(_) => {} // winit has no icon title
            }
        }
    }

    /// Shows a frame the program presented outside its display callback (in a timer or idle).
    fn present_if_new(&mut self) {
        if self.glut.presented() != self.shown {
            self.present();
        }
    }
}

impl ApplicationHandler for App<'_> {
    fn resumed(&mut self, el: &ActiveEventLoop) {
        if self.window.is_some() {
            return;
        }
        let (w, h) = self.glut.size;
        let mut attributes = Window::default_attributes()
            .with_title(self.glut.title.clone())
            .with_inner_size(PhysicalSize::new(w, h));
        if let Some((x, y)) = self.glut.init_position {
            attributes = attributes.with_position(PhysicalPosition::new(x, y));
        }
        let window = match el.create_window(attributes) {
            Ok(w) => Rc::new(w),
            Err(e) => return self.fail(el, window_error(e)),
        };
        let surface = softbuffer::Context::new(window.clone())
            .and_then(|context| Surface::new(&context, window.clone()));
        match surface {
            Ok(s) => self.surface = Some(s),
            Err(e) => return self.fail(el, window_error(e)),
        }
        let size = window.inner_size();
        self.window = Some(window);
        self.now();
        self.glut.map();
        // Reshape with the size the window got, before the first display.
        self.glut.resized(size.width, size.height);
    }

    fn window_event(&mut self, el: &ActiveEventLoop, _: WindowId, event: WindowEvent) {
        self.now();
        let (x, y) = self.cursor;
        match event {
            WindowEvent::CloseRequested => {
                self.glut.closing();
                el.exit()
            }
            WindowEvent::Resized(size) => self.glut.resized(size.width, size.height),
            WindowEvent::Moved(p) => self.glut.moved(p.x, p.y),
            WindowEvent::Occluded(hidden) => self.glut.shown(!hidden),
            WindowEvent::CursorEntered { .. } => self.glut.entered(true),
            WindowEvent::CursorLeft { .. } => self.glut.entered(false),
            WindowEvent::ModifiersChanged(m) => self.glut.ext.modifiers = glut_modifiers(m.state()),
            WindowEvent::RedrawRequested => {
                self.glut.redisplay = false;
                if let Some(mut f) = self.glut.display.take() {
                    f(self.glut);
                    self.glut.display.get_or_insert(f);
                }
                self.present();
            }
            WindowEvent::KeyboardInput { event, .. } => {
                if event.repeat && self.glut.ext.ignore_key_repeat {
                    return;
                }
                let down = event.state == ElementState::Pressed;
                match (glut_key(&event.logical_key, event.text.as_deref()), down) {
                    (Some(GlutKey::Ascii(k)), true) => self.glut.key_down(k, x, y),
                    (Some(GlutKey::Special(k)), true) => self.glut.special_down(k, x, y),
                    (Some(GlutKey::Ascii(k)), false) => self.glut.key_up(k, x, y),
                    (Some(GlutKey::Special(k)), false) => self.glut.special_up(k, x, y),
                    (None, _) => {}
                }
            }
            WindowEvent::CursorMoved { position, .. } => {
                self.cursor = (position.x as i32, position.y as i32);
                let (x, y) = self.cursor;
                if self.glut.menus.popup().is_some() {
                    self.glut.menus.popup_motion(x, y);
                    self.present();
                } else {
                    self.glut.mouse_moved(self.buttons != 0, x, y);
                }
            }
            WindowEvent::MouseInput { state, button, .. } => {
                if let Some(b) = glut_button(button) {
                    let down = state == ElementState::Pressed;
                    if down {
                        self.buttons |= 1 << b;
                    } else {
                        self.buttons &= !(1 << b);
                    }
                    let popup = self.glut.menus.popup().map(|p| p.button);
                    if down && popup.is_none() && self.glut.open_popup(b, x, y) {
                        self.present();
                    } else if !down && popup == Some(b) {
                        self.glut.release_popup(x, y);
                        self.present();
                    } else {
                        self.glut
                            .mouse_button(b, if down { GLUT_DOWN } else { GLUT_UP }, x, y);
                    }
                }
            }
            WindowEvent::MouseWheel { delta, .. } => {
                let up = match delta {
                    MouseScrollDelta::LineDelta(_, dy) => dy > 0.0,
                    MouseScrollDelta::PixelDelta(p) => p.y > 0.0,
                };
                self.glut.wheel(if up { 1 } else { -1 }, x, y);
            }
            _ => {}
        }
        self.present_if_new();
    }

    fn about_to_wait(&mut self, el: &ActiveEventLoop) {
        self.now();
        // Timers that are due, in order.
        while let Some(key) = self.glut.timers.keys().next().copied() {
            if key.0 > self.glut.now_ms || self.glut.leave {
                break;
            }
            let (mut f, value) = self.glut.timers.remove(&key).expect("present");
            f(self.glut, value);
        }
        if let Some((w, h)) = self.glut.pending_size.take() {
            if let Some(window) = &self.window {
                let _ = window.request_inner_size(PhysicalSize::new(w, h));
            }
        }
        self.carry_out_requests();
        let idle = !self.glut.redisplay && !self.glut.leave && self.glut.idle.is_some();
        if idle {
            if let Some(mut f) = self.glut.idle.take() {
                f(self.glut);
                self.glut.idle.get_or_insert(f);
            }
        }
        self.present_if_new();
        if self.glut.leave {
            el.exit();
            return;
        }
        if self.glut.redisplay {
            if let Some(w) = &self.window {
                w.request_redraw();
            }
        }
        el.set_control_flow(if self.glut.idle.is_some() {
            ControlFlow::Poll
        } else if let Some(&(due, _)) = self.glut.timers.keys().next() {
            ControlFlow::WaitUntil(self.start + Duration::from_millis(due))
        } else {
            ControlFlow::Wait
        });
    }
}

/// The GLUT_ACTIVE_* bits of winit's modifier keys.
fn glut_modifiers(m: ModifiersState) -> i32 {
    [
        (m.shift_key(), GLUT_ACTIVE_SHIFT),
        (m.control_key(), GLUT_ACTIVE_CTRL),
        (m.alt_key(), GLUT_ACTIVE_ALT),
        (m.super_key(), GLUT_ACTIVE_SUPER),
    ]
    .iter()
    .filter(|(on, _)| *on)
    .fold(0, |bits, (_, bit)| bits | bit)
}

/// The nearest winit cursor to a GLUT_CURSOR_*.
fn cursor_icon(c: i32) -> CursorIcon {
    match c {
        GLUT_CURSOR_INFO => CursorIcon::Pointer,
        GLUT_CURSOR_DESTROY => CursorIcon::NotAllowed,
        GLUT_CURSOR_HELP => CursorIcon::Help,
        GLUT_CURSOR_CYCLE => CursorIcon::Progress,
        GLUT_CURSOR_WAIT => CursorIcon::Wait,
        GLUT_CURSOR_TEXT => CursorIcon::Text,
        GLUT_CURSOR_CROSSHAIR | GLUT_CURSOR_FULL_CROSSHAIR => CursorIcon::Crosshair,
        GLUT_CURSOR_UP_DOWN => CursorIcon::NsResize,
        GLUT_CURSOR_LEFT_RIGHT => CursorIcon::EwResize,
        GLUT_CURSOR_TOP_SIDE => CursorIcon::NResize,
        GLUT_CURSOR_BOTTOM_SIDE => CursorIcon::SResize,
        GLUT_CURSOR_LEFT_SIDE => CursorIcon::WResize,
        GLUT_CURSOR_RIGHT_SIDE => CursorIcon::EResize,
        GLUT_CURSOR_TOP_LEFT_CORNER => CursorIcon::NwResize,
        GLUT_CURSOR_TOP_RIGHT_CORNER => CursorIcon::NeResize,
        GLUT_CURSOR_BOTTOM_RIGHT_CORNER => CursorIcon::SeResize,
        GLUT_CURSOR_BOTTOM_LEFT_CORNER => CursorIcon::SwResize,
        _ => CursorIcon::Default,
    }
}

fn window_error(e: impl std::fmt::Display) -> Error {
    Error::Invalid {
        what: "window",
        detail: format!("{e}: set GRAFIKA_OUTPUT=frame.png to render headless"),
    }
}

/// glutMainLoop in a real window.
pub(super) fn run(glut: &mut Glut) -> Result<u64> {
    let event_loop = EventLoop::new().map_err(window_error)?;
    glut.windowed = true;
    let mut app = App {
        glut,
        start: Instant::now(),
        window: None,
        surface: None,
        cursor: (0, 0),
        buttons: 0,
        error: None,
        shown: 0,
    };
    event_loop.run_app(&mut app).map_err(window_error)?;
    match app.error {
        Some(e) => Err(e),
        None => Ok(app.glut.presented()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_map_to_glut_s_codes() {
        use GlutKey::*;
        assert_eq!(
            glut_key(&Key::Named(NamedKey::Escape), None),
            Some(Ascii(27))
        );
        assert_eq!(
            glut_key(&Key::Named(NamedKey::F12), None),
            Some(Special(GLUT_KEY_F12))
        );
        assert_eq!(
            glut_key(&Key::Named(NamedKey::ArrowDown), None),
            Some(Special(GLUT_KEY_DOWN))
        );
        assert_eq!(
            glut_key(&Key::Character("q".into()), None),
            Some(Ascii(b'q'))
        );
        assert_eq!(glut_key(&Key::Character("é".into()), None), None);
        assert_eq!(glut_key(&Key::Named(NamedKey::Shift), None), None);
        assert_eq!(glut_button(MouseButton::Right), Some(GLUT_RIGHT_BUTTON));
    }

    #[test]
    fn the_framebuffer_is_shown_top_row_first() {
        let mut fb = crate::Canvas::filled(3, 2, crate::Rgba8::BLACK).unwrap();
        fb.set(0, 0, crate::Rgba8::rgb(255, 0, 0)); // bottom left
        fb.set(2, 1, crate::Rgba8::rgb(0, 0, 255)); // top right
        let mut out = vec![7u32; 4 * 3];
        blit(&fb, &mut out, 4, 3);
        assert_eq!(out[2], 0x0000FF, "top right");
        assert_eq!(
            out[4], 0xFF0000,
            "bottom left is the second row from the top"
        );
        assert_eq!(out[3], 0, "beyond the framebuffer: black");
        assert!(out[8..].iter().all(|&p| p == 0));
    }
}
