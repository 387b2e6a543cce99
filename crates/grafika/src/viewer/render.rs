//! The viewer's frames: the chosen renderer over the traversed structures, the picked object
//! outlined, the ray tracer's coarse first picture, the status line's text.

use crate::canvas::Canvas;
use crate::color::Rgba8;
use crate::error::Result;
use crate::{hidden, shadow, visible};

use super::{Frame, Renderer, Viewer, COARSE, OUTLINE};

impl Viewer {
    /// The frame for the window's size (rendered if anything changed since the last one);
    /// `coarse_first`: the ray tracer's coarse picture when there is no frame yet.
    pub fn frame(&mut self, coarse_first: bool) -> Result<&Frame> {
        let stale = match &self.frame {
            None => true,
            Some(f) => f.coarse && !coarse_first,
        };
        if stale {
            let frame = match self.render(coarse_first && self.renderer == Renderer::RayTrace) {
                Ok(f) => f,
                // A renderer that cannot draw this scene (hidden lines of a sphere) says so on
                // the status line; the viewer goes on.
                Err(e) => Frame {
                    image: Canvas::filled(
                        self.size.0,
                        self.size.1,
                        crate::scene::shade::to_rgba8(self.shell.render.background),
                    )?,
                    status: format!("{}: {e}", self.renderer.name()),
                    coarse: false,
                },
            };
            self.frame = Some(frame);
        }
        Ok(self.frame.as_ref().expect("just rendered"))
    }

    /// Renders a frame.
    fn render(&mut self, coarse: bool) -> Result<Frame> {
        let (w, h) = self.size;
        let start = std::time::Instant::now();
        let t = self.structures.traverse();
        let derived = t.derived;
        let (mut image, counters, visibility) = match self.renderer {
            Renderer::Surfaces(a, method) => {
                let mut stats = visible::Stats::default();
                let vis = visible::visibility(&self.shell, &t.surfaces, a, w, h, &mut stats)?;
                let image = match method {
                    None => visible::shade(&self.shell, &t.surfaces, &vis)?,
                    Some(m) => {
                        let options = shadow::Options::default();
                        let mask =
                            shadow::mask(&self.shell, &t.surfaces, &vis, m, &options, &mut stats)?;
                        visible::shade_with(&self.shell, &t.surfaces, &vis, |i, j, l| {
                            f64::from(mask.at(i, j, l))
                        })?
                    }
                };
                let counters = stats.to_string().lines().next().unwrap_or("").to_string();
                (image, counters, Some(vis))
            }
            Renderer::RayTrace => {
                let scene = self.scene();
                let k = if coarse { COARSE } else { 1 };
                let (cw, ch) = (w.div_ceil(k).max(1), h.div_ceil(k).max(1));
                let r = crate::trace::render(
                    &scene,
                    cw,
                    ch,
                    &crate::trace::Options::default(),
                    crate::visible::NO_PROGRESS,
                )?;
                let image = if k == 1 {
                    r.image
                } else {
                    blocks(&r.image, k, w, h)?
                };
                let what = if coarse { "coarse, " } else { "" };
                (image, format!("{what}{} rays", r.counts.total()), None)
            }
            Renderer::Lines(a) => {
                let scene = self.scene();
                let r = hidden::lines(&scene, a, w, h, 4.0)?;
                let image = r
                    .drawing(hidden::Hidden::None)
                    .to_canvas(&crate::drawing::Pen::default())?;
                (image, format!("{} pieces", r.pieces.len()), None)
            }
        };
        let ms = start.elapsed().as_secs_f64() * 1e3;
        if let Some((path, _)) = &self.picked {
            if let Some(k) = t.paths.iter().position(|p| p.target() == path.target()) {
                let vis = match visibility {
                    Some(v) => v,
                    None => {
                        let mut stats = visible::Stats::default();
                        visible::visibility(
                            &self.shell,
                            &t.surfaces,
                            visible::Algorithm::ZBuffer,
                            w,
                            h,
                            &mut stats,
                        )?
                    }
                };
                outline(&mut image, &vis, k as u32);
            }
        }
        let picked = match &self.picked {
            Some((p, _)) => format!(" | picked {}", p.display_name()),
            None => String::new(),
        };
        Ok(Frame {
            image,
            status: format!(
                "{} | {ms:.1} ms | {counters} | {derived} derived{picked}",
                self.renderer.name()
            ),
            coarse,
        })
    }
}

/// A `w` × `h` picture of `small`'s pixels as `k` × `k` blocks (the top-left block is pixel
/// (0, 0) of both; rows bottom first, as canvases are).
fn blocks(small: &Canvas, k: u32, w: u32, h: u32) -> Result<Canvas> {
    let mut out = Canvas::new(w, h)?;
    let sh = small.height();
    for y in 0..h {
        let from_top = (h - 1 - y) / k;
        let sy = sh - 1 - from_top.min(sh - 1);
        for x in 0..w {
            let c = small.get((x / k) as i32, sy as i32).unwrap_or(Rgba8::BLACK);
            out.set(x as i32, y as i32, c);
        }
    }
    Ok(out)
}

/// Paints [`OUTLINE`] on the pixels of surface `k` that have a pixel of something else (or of
/// nothing) beside them.
fn outline(image: &mut Canvas, vis: &visible::Visibility, k: u32) {
    let (w, h) = (vis.width as i32, vis.height as i32);
    let is = |i: i32, j: i32| {
        (0..w).contains(&i)
            && (0..h).contains(&j)
            && vis
                .at(i as u32, j as u32)
                .is_some_and(|hit| hit.surface == k)
    };
    for j in 0..h {
        for i in 0..w {
            if is(i, j) && !(is(i - 1, j) && is(i + 1, j) && is(i, j - 1) && is(i, j + 1)) {
                image.set(i, h - 1 - j, OUTLINE);
            }
        }
    }
}
