//! The interactive scene viewer (`grafika view SCENE.json`): the course's interactive graphics
//! system (slides 20–24) — a user model ([`crate::structure`]) shown by every renderer, an
//! event loop (GLUT's, [`crate::glut`]) in which the user looks around, selects and edits, and a
//! picture that refreshes by itself when the model changes.
//!
//! The window opens at the scene's image size, from the scene's camera. The mouse: a left drag
//! orbits the camera about the point looked at, a middle (or right) drag pans, the wheel zooms;
//! a left click (press and release within [`CLICK_SLOP`] pixels) picks the nearest object by the
//! ray through the pixel, outlines it and prints its name and structure path on stdout. Keys
//! ([`KEYS`]): `1`–`7` the visible-surface algorithms and the ray tracer, `8`–`0` the hidden-line
//! drawings, F1–F6 the shadow methods (with the current visible-surface algorithm), the arrow keys
//! (and Page Up/Down, away and towards) move the picked object by [`STEP_PIXELS`] pixels at the
//! depth of the point clicked, `s` saves the scene, `p` writes a screenshot PNG, `q` or ESC exits. The bottom
//! [`STATUS_HEIGHT`] rows are the status line: the renderer, its frame time and counters, the
//! picked object. The ray tracer refines progressively: a picture traced at 1/[`COARSE`] of the
//! size (each sample a block) comes first, the full one right after.
//!
//! Headless (`GRAFIKA_OUTPUT=out.png`), the same program runs without a window: the events of
//! `--events FILE` ([`parse_events`]) go through the same GLUT callbacks, each followed by the
//! redisplays it causes, and the last frame is written — the picture the window would show.

use std::path::{Path, PathBuf};

use crate::canvas::Canvas;
use crate::color::Rgba8;
use crate::error::{Error, Result};
use crate::glut;
use crate::scene::Scene;
use crate::structure::{pick, PickPath, StructureId, Structures};
use crate::{hidden, shadow, visible};

mod events;
mod program;
mod render;
#[cfg(test)]
mod tests;

pub use events::parse_events;
pub use program::run;

/// The status line's height in pixels (the bottom rows of the window).
pub const STATUS_HEIGHT: u32 = 18;
/// How far an arrow key moves the picked object, in pixels at the depth of the point clicked.
pub const STEP_PIXELS: f64 = 16.0;
/// A press and release closer than this (pixels, each axis) is a click, not a drag.
pub const CLICK_SLOP: i32 = 3;
/// The ray tracer's first picture is traced at 1/COARSE of the width and height.
pub const COARSE: u32 = 8;
/// Degrees the camera orbits per pixel dragged.
pub const ORBIT_DEGREES_PER_PIXEL: f64 = 0.5;

/// The renderer keys: key, what it shows.
pub const KEYS: [(&str, &str); 17] = [
    ("1", "z-buffer"),
    ("2", "depth-sort"),
    ("3", "bsp"),
    ("4", "warnock"),
    ("5", "scanline"),
    ("6", "ray-cast"),
    ("7", "ray-trace"),
    ("8", "roberts"),
    ("9", "appel"),
    ("0", "haloed"),
    ("F1", "shadows: none"),
    ("F2", "shadows: projected"),
    ("F3", "shadows: scanline"),
    ("F4", "shadows: two-pass"),
    ("F5", "shadows: volumes"),
    ("F6", "shadows: map"),
    ("arrows, Page Up/Down", "move the picked object"),
];

/// The outline colour of the picked object.
pub const OUTLINE: Rgba8 = Rgba8 {
    r: 255,
    g: 200,
    b: 0,
    a: 255,
};

/// What draws the picture.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Renderer {
    /// A visible-surface algorithm, with shadows by a method (`None`: none).
    Surfaces(visible::Algorithm, Option<shadow::Method>),
    /// The ray tracer.
    RayTrace,
    /// A hidden-line drawing.
    Lines(hidden::Algorithm),
}

impl Renderer {
    /// The name on the status line: the command line's (`z-buffer`, `ray-trace`, `roberts`,
    /// `z-buffer + map shadows`).
    pub fn name(&self) -> String {
        match self {
            Renderer::Surfaces(a, None) => a.name().to_string(),
            Renderer::Surfaces(a, Some(m)) => format!("{} + {} shadows", a.name(), m.name()),
            Renderer::RayTrace => "ray-trace".into(),
            Renderer::Lines(a) => a.name().to_string(),
        }
    }
}

/// A rendered frame: the picture (without the status line) and what the status line says.
#[derive(Clone, Debug)]
pub struct Frame {
    /// The picture, the picked object outlined.
    pub image: Canvas,
    /// The status line's text.
    pub status: String,
    /// Whether it is the ray tracer's coarse first picture.
    pub coarse: bool,
}

/// A drag in progress.
#[derive(Clone, Copy, Debug)]
struct Drag {
    button: i32,
    start: (i32, i32),
    last: (i32, i32),
    moved: bool,
}

/// The viewer's state: the scene's settings, its objects as structures, the renderer, the
/// picked object and the last frame.
pub struct Viewer {
    /// The scene without its objects (camera, lights, materials, settings).
    shell: Scene,
    structures: Structures,
    root: StructureId,
    renderer: Renderer,
    picked: Option<(PickPath, f64)>,
    save_to: PathBuf,
    screenshots: u32,
    screenshot_stem: String,
    frame: Option<Frame>,
    drag: Option<Drag>,
    /// The window size.
    size: (u32, u32),
}

fn invalid(what: &'static str, detail: String) -> Error {
    Error::Invalid { what, detail }
}

impl Viewer {
    /// The viewer of the scene file `path`; `s` saves to `save_to`.
    pub fn load(path: &Path, save_to: PathBuf) -> Result<Viewer> {
        let scene = Scene::load(path)?;
        let stem = path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "scene".into());
        Ok(Viewer::new(scene, save_to, stem))
    }

    /// The viewer of `scene`; `s` saves to `save_to`, `p` writes `STEM-N.png`.
    pub fn new(mut scene: Scene, save_to: PathBuf, stem: String) -> Viewer {
        let mut structures = Structures::new();
        let objects = std::mem::take(&mut scene.objects);
        let root = structures.from_scene(&objects);
        let size = (scene.image.width, scene.image.height);
        Viewer {
            shell: scene,
            structures,
            root,
            renderer: Renderer::Surfaces(visible::Algorithm::ZBuffer, None),
            picked: None,
            save_to,
            screenshots: 0,
            screenshot_stem: stem,
            frame: None,
            drag: None,
            size,
        }
    }

    /// The window size (the scene's image size until the window is resized).
    pub fn size(&self) -> (u32, u32) {
        self.size
    }

    /// The renderer now.
    pub fn renderer(&self) -> Renderer {
        self.renderer
    }

    /// The picked object's path.
    pub fn picked(&self) -> Option<&PickPath> {
        self.picked.as_ref().map(|p| &p.0)
    }

    /// The structures (the model being edited).
    pub fn structures(&self) -> &Structures {
        &self.structures
    }

    /// The scene as it is now: the settings and camera with the structures' objects.
    pub fn scene(&self) -> Scene {
        Scene {
            objects: self.structures.to_objects(self.root),
            ..self.shell.clone()
        }
    }

    /// The picture changed: the next display renders again.
    fn changed(&mut self) {
        self.frame = None;
    }

    /// Switches the renderer.
    pub fn set_renderer(&mut self, r: Renderer) {
        if r != self.renderer {
            self.renderer = r;
            self.changed();
        }
    }

    /// The camera's frame for the window.
    fn view(&self) -> crate::scene::camera::View {
        self.shell.camera.view(self.size.0, self.size.1)
    }

    /// A click at window pixel (x, y): picks the nearest object, or nothing. Returns the line
    /// printed on stdout.
    pub fn click(&mut self, x: i32, y: i32) -> String {
        let t = self.structures.traverse();
        let ray = self.view().ray_at(f64::from(x) + 0.5, f64::from(y) + 0.5);
        let line = match pick(&t.surfaces, &ray) {
            Some((k, dist)) => {
                let path = t.paths[k].clone();
                let line = format!("picked {}: {path}", path.display_name());
                let depth = ray.dir.dot(self.view().f) * dist;
                self.picked = Some((path, depth));
                line
            }
            None => {
                self.picked = None;
                format!("picked nothing at ({x}, {y})")
            }
        };
        self.changed();
        line
    }

    /// Moves the picked object by `(right, up, forward)` steps of [`STEP_PIXELS`] pixels at the
    /// depth of the point clicked; nothing without a picked object.
    pub fn move_picked(&mut self, steps: (f64, f64, f64)) -> Result<()> {
        let Some((path, depth)) = self.picked.clone() else {
            return Ok(());
        };
        let view = self.view();
        let per_pixel = if view.perspective {
            2.0 * view.sy * depth.max(1e-9) / f64::from(self.size.1)
        } else {
            2.0 * view.sy / f64::from(self.size.1)
        };
        let s = STEP_PIXELS * per_pixel;
        let d = view.r * (steps.0 * s) + view.u * (steps.1 * s) + view.f * (steps.2 * s);
        let (structure, element) = path.target();
        let to_world = self.structures.transform_at(&path);
        let now = self.structures.translate(structure, element, to_world, d)?;
        let mut path = path;
        if let Some(last) = path.levels.last_mut() {
            last.element = now;
        }
        self.picked = Some((path, depth + steps.2 * s));
        self.changed();
        Ok(())
    }

    /// Orbits the camera about the point looked at: `dx` pixels about the up direction, `dy`
    /// about the right one.
    pub fn orbit(&mut self, dx: i32, dy: i32) {
        self.shell.camera.orbit(
            -f64::from(dx) * ORBIT_DEGREES_PER_PIXEL,
            -f64::from(dy) * ORBIT_DEGREES_PER_PIXEL,
            self.size,
        );
        self.changed();
    }

    /// Moves the camera and the point looked at by (−dx, dy) pixels at the look-at distance.
    pub fn pan(&mut self, dx: i32, dy: i32) {
        let v = self.view();
        let c = &mut self.shell.camera;
        let dist = (c.look_at - c.eye).length();
        let per_pixel = if v.perspective {
            2.0 * v.sy * dist / f64::from(self.size.1)
        } else {
            2.0 * v.sy / f64::from(self.size.1)
        };
        let d = v.r * (-f64::from(dx) * per_pixel) + v.u * (f64::from(dy) * per_pixel);
        c.eye = c.eye + d;
        c.look_at = c.look_at + d;
        self.changed();
    }

    /// Zooms: the eye 10 % closer to the point looked at per step (`steps` < 0: farther); an
    /// orthographic view's height shrinks instead.
    pub fn zoom(&mut self, steps: i32) {
        let f = 0.9f64.powi(steps.clamp(-50, 50));
        let c = &mut self.shell.camera;
        match &mut c.projection {
            crate::scene::camera::Projection::Orthographic { height } => *height *= f,
            crate::scene::camera::Projection::Perspective { .. } => {
                c.eye = c.look_at + (c.eye - c.look_at) * f;
            }
        }
        self.changed();
    }

    /// Saves the scene (objects, camera and settings) as `grafika-scene/1` JSON.
    pub fn save(&self) -> Result<String> {
        std::fs::write(&self.save_to, self.scene().to_json()).map_err(|source| Error::Io {
            path: self.save_to.clone(),
            source,
        })?;
        Ok(format!("saved {}", self.save_to.display()))
    }

    /// The next screenshot's path: `STEM-N.png` in the current folder.
    fn next_screenshot(&mut self) -> PathBuf {
        self.screenshots += 1;
        PathBuf::from(format!("{}-{}.png", self.screenshot_stem, self.screenshots))
    }

    /// A mouse button event; returns what to print.
    fn mouse(&mut self, button: i32, state: i32, x: i32, y: i32) -> Option<String> {
        match (button, state) {
            (3, glut::GLUT_DOWN) => {
                self.zoom(1);
                None
            }
            (4, glut::GLUT_DOWN) => {
                self.zoom(-1);
                None
            }
            (b, glut::GLUT_DOWN) if b <= glut::GLUT_RIGHT_BUTTON => {
                self.drag = Some(Drag {
                    button: b,
                    start: (x, y),
                    last: (x, y),
                    moved: false,
                });
                None
            }
            (b, glut::GLUT_UP) => {
                let d = self.drag.take()?;
                (d.button == b && b == glut::GLUT_LEFT_BUTTON && !d.moved).then(|| self.click(x, y))
            }
            _ => None,
        }
    }

    /// The pointer moved with a button down.
    fn motion(&mut self, x: i32, y: i32) {
        let Some(mut d) = self.drag else { return };
        if !d.moved && (x - d.start.0).abs() <= CLICK_SLOP && (y - d.start.1).abs() <= CLICK_SLOP {
            return;
        }
        d.moved = true;
        let (dx, dy) = (x - d.last.0, y - d.last.1);
        d.last = (x, y);
        self.drag = Some(d);
        if d.button == glut::GLUT_LEFT_BUTTON {
            self.orbit(dx, dy);
        } else {
            self.pan(dx, dy);
        }
    }

    /// A key: what it does, and what to print.
    fn key(&mut self, key: u8) -> Result<(bool, Option<String>)> {
        use visible::Algorithm as A;
        let surfaces = |v: &Viewer, a: A| match v.renderer {
            Renderer::Surfaces(_, m) => Renderer::Surfaces(a, m),
            _ => Renderer::Surfaces(a, None),
        };
        let r = match key {
            b'1' => surfaces(self, A::ZBuffer),
            b'2' => surfaces(self, A::DepthSort),
            b'3' => surfaces(self, A::Bsp),
            b'4' => surfaces(self, A::Warnock),
            b'5' => surfaces(self, A::Scanline),
            b'6' => surfaces(self, A::RayCast),
            b'7' => Renderer::RayTrace,
            b'8' => Renderer::Lines(hidden::Algorithm::Roberts),
            b'9' => Renderer::Lines(hidden::Algorithm::Appel),
            b'0' => Renderer::Lines(hidden::Algorithm::Haloed),
            b's' => return Ok((false, Some(self.save()?))),
            b'q' | 27 => return Ok((true, None)),
            _ => return Ok((false, None)),
        };
        self.set_renderer(r);
        Ok((false, None))
    }

    /// A special key.
    fn special(&mut self, key: i32) -> Result<()> {
        let algorithm = match self.renderer {
            Renderer::Surfaces(a, _) => a,
            _ => visible::Algorithm::ZBuffer,
        };
        let method = |m: shadow::Method| {
            Renderer::Surfaces(algorithm, (m != shadow::Method::None).then_some(m))
        };
        match key {
            glut::GLUT_KEY_LEFT => self.move_picked((-1.0, 0.0, 0.0))?,
            glut::GLUT_KEY_RIGHT => self.move_picked((1.0, 0.0, 0.0))?,
            glut::GLUT_KEY_UP => self.move_picked((0.0, 1.0, 0.0))?,
            glut::GLUT_KEY_DOWN => self.move_picked((0.0, -1.0, 0.0))?,
            glut::GLUT_KEY_PAGE_UP => self.move_picked((0.0, 0.0, 1.0))?,
            glut::GLUT_KEY_PAGE_DOWN => self.move_picked((0.0, 0.0, -1.0))?,
            k @ glut::GLUT_KEY_F1..=glut::GLUT_KEY_F6 => self.set_renderer(method(
                shadow::Method::ALL[(k - glut::GLUT_KEY_F1) as usize],
            )),
            _ => {}
        }
        Ok(())
    }
}
