//! GLUT emulation, headless (the first part of issue 6; real windows come later).
//!
//! [`Glut`] owns the GL [`Context`] of its one window and runs GLUT's event loop. When the
//! environment variable `GRAFIKA_OUTPUT` names a PNG path, no window opens: after the Nth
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

mod shapes;
mod teapot_data;

/// glutInitDisplayMode bits.
pub const GLUT_RGB: u32 = 0;
/// GLUT_RGBA (the same as GLUT_RGB).
pub const GLUT_RGBA: u32 = 0;
/// A destination alpha channel: without it the window has none, and the PNG written headless is
/// opaque whatever alpha the clear colour and fragments had.
pub const GLUT_ALPHA: u32 = 8;
/// Single buffering (the default).
pub const GLUT_SINGLE: u32 = 0;
/// Double buffering: frames are presented by glutSwapBuffers.
pub const GLUT_DOUBLE: u32 = 2;
/// A depth buffer.
pub const GLUT_DEPTH: u32 = 16;
/// glutGet: milliseconds since glutInit (virtual time when headless).
pub const GLUT_ELAPSED_TIME: u32 = 700;
/// glutGet: the window's width.
pub const GLUT_WINDOW_WIDTH: u32 = 102;
/// glutGet: the window's height.
pub const GLUT_WINDOW_HEIGHT: u32 = 103;

type Callback = Box<dyn FnMut(&mut Glut)>;
type ReshapeCallback = Box<dyn FnMut(&mut Glut, i32, i32)>;
type KeyboardCallback = Box<dyn FnMut(&mut Glut, u8, i32, i32)>;
type TimerCallback = Box<dyn FnMut(&mut Glut, i32)>;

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
    idle: Option<Callback>,
    /// Pending timers by (due time, sequence): the callback and its value.
    timers: BTreeMap<(u64, u64), (TimerCallback, i32)>,
    timer_seq: u64,
    now_ms: u64,
    redisplay: bool,
    leave: bool,
    swapped: u64,
    written: u64,
}

impl Glut {
    /// glutInit + glutInitDisplayMode + glutInitWindowSize + glutCreateWindow: a window of
    /// `width` × `height` with display `mode` (GLUT_SINGLE or GLUT_DOUBLE, GLUT_DEPTH, …).
    pub fn create_window(title: &str, mode: u32, width: u32, height: u32) -> Result<Glut> {
        let gl = Context::new(width.max(1), height.max(1))?;
        Ok(Glut {
            gl,
            mode,
            size: (width.max(1), height.max(1)),
            title: title.to_string(),
            display: None,
            reshape: None,
            keyboard: None,
            idle: None,
            timers: BTreeMap::new(),
            timer_seq: 0,
            now_ms: 0,
            redisplay: true,
            leave: false,
            swapped: 0,
            written: 0,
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

    /// glutKeyboardFunc (no key events arrive when headless).
    pub fn keyboard_func(&mut self, f: impl FnMut(&mut Glut, u8, i32, i32) + 'static) {
        self.keyboard = Some(Box::new(f));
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

    /// glutSwapBuffers: presents the frame of a double-buffered window.
    pub fn swap_buffers(&mut self) {
        if self.mode & GLUT_DOUBLE != 0 {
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

    /// glutGet.
    pub fn get(&self, what: u32) -> i32 {
        match what {
            GLUT_ELAPSED_TIME => self.now_ms.min(i32::MAX as u64) as i32,
            GLUT_WINDOW_WIDTH => self.size.0 as i32,
            GLUT_WINDOW_HEIGHT => self.size.1 as i32,
            _ => 0,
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

    /// The window's picture as a screenshot shows it: alpha only with GLUT_ALPHA.
    fn frame_image(&self) -> crate::Canvas {
        let mut image = self.gl.framebuffer().color.clone();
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

    /// What glutMainLoop does first: reshape with the window size (or the default viewport).
    fn start(&mut self) {
        let (w, h) = (self.size.0 as i32, self.size.1 as i32);
        match self.reshape.take() {
            Some(mut f) => {
                f(self, w, h);
                self.reshape.get_or_insert(f);
            }
            None => self.gl.viewport(0, 0, w, h),
        }
    }

    /// One turn of the main loop: a pending redisplay, else the next timer (advancing virtual
    /// time to it), else the idle callback (1 ms). False when there is nothing to do.
    fn step(&mut self) -> bool {
        if self.leave {
            return false;
        }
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
        } else if let Some(mut f) = self.idle.take() {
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

    /// glutMainLoop: headless with `GRAFIKA_OUTPUT`; without it there is no window system yet,
    /// which is an error naming `GRAFIKA_OUTPUT`.
    pub fn main_loop(&mut self) -> Result<u64> {
        match Headless::from_env() {
            Some(h) => self.main_loop_headless(&h),
            None => Err(Error::Invalid {
                what: "display",
                detail: "real windows are not implemented yet: set GRAFIKA_OUTPUT=frame.png to render headless".into(),
            }),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gl::consts as gl;

    fn scratch(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("grafika-glut-{}-{name}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn a_single_buffered_program_writes_its_first_flush() {
        let dir = scratch("single");
        let mut g = Glut::create_window("t", GLUT_SINGLE | GLUT_RGB, 40, 30).unwrap();
        g.reshape_func(|g, w, h| {
            g.gl.viewport(0, 0, w, h);
            g.gl.matrix_mode(gl::PROJECTION);
            g.gl.load_identity();
            g.gl.glu_ortho_2d(0.0, f64::from(w), 0.0, f64::from(h));
        });
        g.display_func(|g| {
            g.gl.clear_color(1.0, 1.0, 1.0, 1.0);
            g.gl.clear(gl::COLOR_BUFFER_BIT);
            g.gl.color3(1.0, 0.0, 0.0);
            g.gl.rect(5.0, 5.0, 15.0, 10.0);
            g.gl.flush();
        });
        let h = Headless {
            output: dir.join("out.png"),
            frames: 1,
        };
        assert_eq!(g.main_loop_headless(&h).unwrap(), 1);
        let png = crate::Canvas::read_png(dir.join("out.png")).unwrap();
        assert_eq!((png.width(), png.height()), (40, 30));
        assert_eq!(png.get(7, 7), Some(crate::Rgba8::rgb(255, 0, 0)));
        assert_eq!(png.get(20, 20), Some(crate::Rgba8::rgb(255, 255, 255)));
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn the_png_has_alpha_only_with_glut_alpha() {
        let dir = scratch("alpha");
        for (mode, alpha) in [(GLUT_RGB, 255), (GLUT_RGBA | GLUT_ALPHA, 51)] {
            let mut g = Glut::create_window("t", mode, 4, 4).unwrap();
            g.display_func(|g| {
                g.gl.clear_color(0.0, 1.0, 0.0, 0.2);
                g.gl.clear(gl::COLOR_BUFFER_BIT);
                g.gl.flush();
            });
            let h = Headless {
                output: dir.join("out.png"),
                frames: 1,
            };
            g.main_loop_headless(&h).unwrap();
            let png = crate::Canvas::read_png(dir.join("out.png")).unwrap();
            assert_eq!(png.get(1, 1), Some(crate::Rgba8::new(0, 255, 0, alpha)));
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn timers_run_in_virtual_time_and_frames_are_numbered() {
        let dir = scratch("timer");
        let mut g = Glut::create_window("t", GLUT_DOUBLE | GLUT_RGB, 8, 8).unwrap();
        fn tick(g: &mut Glut, v: i32) {
            g.post_redisplay();
            g.timer_func(40, tick, v + 1);
        }
        g.display_func(|g| {
            let t = g.get(GLUT_ELAPSED_TIME) as f32 / 400.0;
            g.gl.clear_color(t.min(1.0), 0.0, 0.0, 1.0);
            g.gl.clear(gl::COLOR_BUFFER_BIT);
            g.swap_buffers();
        });
        g.timer_func(40, tick, 0);
        let h = Headless {
            output: dir.join("f%d.png"),
            frames: 4,
        };
        let start = std::time::Instant::now();
        assert_eq!(g.main_loop_headless(&h).unwrap(), 4);
        assert!(
            start.elapsed().as_millis() < 100,
            "virtual time does not wait"
        );
        assert_eq!(g.get(GLUT_ELAPSED_TIME), 120);
        for k in 1..=4 {
            assert!(dir.join(format!("f{k}.png")).exists());
        }
        let last = crate::Canvas::read_png(dir.join("f4.png")).unwrap();
        assert_eq!(
            last.get(0, 0).unwrap().r,
            (120.0f32 / 400.0 * 255.0 + 0.5) as u8
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_program_with_nothing_left_to_do_ends() {
        let dir = scratch("idle");
        let mut g = Glut::create_window("t", GLUT_DOUBLE, 4, 4).unwrap();
        g.display_func(|g| g.swap_buffers());
        let h = Headless {
            output: dir.join("o.png"),
            frames: 5,
        };
        assert_eq!(g.main_loop_headless(&h).unwrap(), 1);
        assert!(dir.join("o.png").exists());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
