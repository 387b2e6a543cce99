//! The visible-surface algorithms of chapter 13 (slides 292–343), over one scene and with one
//! kind of result, so that they are interchangeable and can be compared pixel by pixel.
//!
//! Each algorithm decides, for every pixel centre, which face of which surface is the nearest
//! there: a [`Visibility`]. [`shade`] then colours every pixel with the scene format's local
//! model (no shadows) at the point where the pixel's ray meets that face, the same for every
//! algorithm, so two algorithms that agree on visibility give the same picture.
//!
//! - [`ray_cast`]: the nearest hit of each pixel's ray, with a bounding-volume hierarchy
//!   (slides 411–417) — the reference the others are checked against;
//! - [`z_buffer`]: the facets drawn through grafika's own pipeline with the depth test
//!   (slides 322–325), each facet's number as its flat colour;
//! - [`depth_sort`]: Newell–Newell–Sancha — sorted by depth, the five tests, swaps, marks
//!   that break cycles by splitting, painted back to front (slides 328–332);
//! - [`bsp`]: a BSP tree of the facets built once in world coordinates, traversed back to
//!   front from the eye and painted (slides 333–339);
//! - [`warnock`]: area subdivision with the four relations and the four easy cases, down to
//!   single pixels (slides 307–321);
//! - [`scanline`]: Watkins' scanline method — edge table, polygon table with in/out flags,
//!   active edge list, depths only where several polygons are in, penetrations followed.
//!
//! The polygon algorithms share the preliminaries in [`screen`]: tessellation
//! ([`crate::scene::tessellate`]), back-face culling of closed surfaces, clipping to the view
//! volume and the projection with normalized depth. `grafika render SCENE --algorithm ALG`
//! runs them from the command line.

pub mod bsp;
pub mod depth_sort;
pub mod ray_cast;
pub mod scanline;
pub mod screen;
pub mod warnock;
pub mod z_buffer;

use crate::canvas::Canvas;
use crate::error::{Error, Result};
use crate::scene::{shade as shading, Scene, Surface};

/// The algorithms, by their command-line names.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Algorithm {
    /// `z-buffer`.
    ZBuffer,
    /// `depth-sort`.
    DepthSort,
    /// `bsp`.
    Bsp,
    /// `warnock`.
    Warnock,
    /// `scanline`.
    Scanline,
    /// `ray-cast`.
    RayCast,
}

impl Algorithm {
    /// Every algorithm, in the order the course presents them.
    pub const ALL: [Algorithm; 6] = [
        Algorithm::ZBuffer,
        Algorithm::DepthSort,
        Algorithm::Bsp,
        Algorithm::Warnock,
        Algorithm::Scanline,
        Algorithm::RayCast,
    ];

    /// The command-line name.
    pub fn name(self) -> &'static str {
        match self {
            Algorithm::ZBuffer => "z-buffer",
            Algorithm::DepthSort => "depth-sort",
            Algorithm::Bsp => "bsp",
            Algorithm::Warnock => "warnock",
            Algorithm::Scanline => "scanline",
            Algorithm::RayCast => "ray-cast",
        }
    }

    /// The algorithm with command-line name `name`.
    pub fn from_name(name: &str) -> Option<Algorithm> {
        Algorithm::ALL.into_iter().find(|a| a.name() == name)
    }
}

/// The face seen at a pixel.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Hit {
    /// Index into the scene's [`Scene::surfaces`].
    pub surface: u32,
    /// The face of that surface (a mesh's triangle; 0 for the others).
    pub face: u32,
}

/// Per pixel, rows from the top, the face seen there (`None`: the background).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Visibility {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// `width × height` entries, row 0 at the top.
    pub hits: Vec<Option<Hit>>,
}

impl Visibility {
    /// All background.
    pub fn empty(width: u32, height: u32) -> Visibility {
        Visibility {
            width,
            height,
            hits: vec![None; width as usize * height as usize],
        }
    }

    /// The face seen at pixel (i, j), row 0 at the top.
    pub fn at(&self, i: u32, j: u32) -> Option<Hit> {
        self.hits[j as usize * self.width as usize + i as usize]
    }

    /// Paints the convex polygon `p` over the pixels whose centres it covers within `area`
    /// (columns `area.x_min..=x_max`, rows from the top `area.y_min..=y_max`): the painter's
    /// step of depth sort, BSP and Warnock. Returns the pixels painted.
    ///
    /// Each row's span is found in f64 at the pixel centres' height, edges included (a centre
    /// within 1e-9 pixel of an edge counts as inside), rather than by the fixed-point edge table
    /// of [`crate::raster::fill`]: the pieces of a split polygon then meet without pinholes even
    /// where their edges end at different points of one line (where vertices snapped to 1/256
    /// pixel drift apart by up to 1/512).
    pub fn paint(&mut self, p: &screen::ScreenPolygon, area: crate::canvas::PixelRect) -> u64 {
        let hit = Some(p.hit());
        let w = self.width as usize;
        let mut painted = 0;
        for_each_span(p, area, |j, first, last| {
            let row = j * w;
            self.hits[row + first..=row + last].fill(hit);
            painted += (last - first + 1) as u64;
        });
        painted
    }

    /// Every pixel, as a [`crate::canvas::PixelRect`].
    pub fn everywhere(&self) -> crate::canvas::PixelRect {
        crate::canvas::PixelRect {
            x_min: 0,
            y_min: 0,
            x_max: self.width as i32 - 1,
            y_max: self.height as i32 - 1,
        }
    }
}

/// Calls `span(row, first, last)` for each row (from the top) of `area` where the convex
/// polygon `p` covers the pixel centres of columns `first..=last`; see [`Visibility::paint`].
pub fn for_each_span(
    p: &screen::ScreenPolygon,
    area: crate::canvas::PixelRect,
    span: impl FnMut(usize, usize, usize),
) {
    for_each_span_within(p, area, 1e-9, span);
}

/// [`for_each_span`] with the centres within `slack` pixels outside an edge counted as
/// inside (measured along the row or column).
pub fn for_each_span_within(
    p: &screen::ScreenPolygon,
    area: crate::canvas::PixelRect,
    slack: f64,
    mut span: impl FnMut(usize, usize, usize),
) {
    let [x_lo, x_hi, y_lo, y_hi, ..] = p.bounds;
    let rows = (y_lo - 0.5 - slack).ceil().max(f64::from(area.y_min)) as i64
        ..=(y_hi - 0.5 + slack).floor().min(f64::from(area.y_max)) as i64;
    let n = p.points.len();
    for j in rows {
        let yc = j as f64 + 0.5;
        let (mut l, mut r) = (f64::INFINITY, f64::NEG_INFINITY);
        for k in 0..n {
            let (a, b) = (p.points[k], p.points[(k + 1) % n]);
            let (lo, hi) = if a.y <= b.y { (a, b) } else { (b, a) };
            if yc < lo.y - slack || yc > hi.y + slack {
                continue;
            }
            let x = if hi.y - lo.y > 0.0 {
                let t = ((yc - lo.y) / (hi.y - lo.y)).clamp(0.0, 1.0);
                lo.x + t * (hi.x - lo.x)
            } else {
                l = l.min(lo.x.min(hi.x));
                hi.x.max(lo.x)
            };
            l = l.min(x);
            r = r.max(x);
        }
        if l > r || !(l.is_finite() && r.is_finite()) {
            continue;
        }
        let first = (l - 0.5 - slack)
            .ceil()
            .max(f64::from(area.x_min).max(x_lo.floor() - 1.0));
        let last = (r - 0.5 + slack)
            .floor()
            .min(f64::from(area.x_max))
            .min(x_hi.ceil() + 1.0);
        if first > last {
            continue;
        }
        span(j as usize, first as usize, last as usize);
    }
}

/// Told how much of the picture is decided so far, from 0 to 1 (a progress bar's feed); the
/// algorithms call it now and then, not per pixel.
pub type Progress<'a> = &'a (dyn Fn(f64) + Sync);

/// Runs `f(row, data of the row)` for every `width`-long row of `data`, on the pipeline's
/// thread pool ([`crate::pipeline::threads`], `GRAFIKA_THREADS`) when it has more than one
/// thread; the results come back in row order, so the outcome is the same for any thread count.
pub(crate) fn par_rows<T: Send, R: Send>(
    data: &mut [T],
    width: usize,
    f: impl Fn(usize, &mut [T]) -> R + Sync,
) -> Vec<R> {
    #[cfg(feature = "parallel")]
    if crate::pipeline::threads() > 1 {
        use rayon::prelude::*;
        return crate::pipeline::pool().install(|| {
            data.par_chunks_mut(width)
                .enumerate()
                .map(|(j, row)| f(j, row))
                .collect()
        });
    }
    data.chunks_mut(width)
        .enumerate()
        .map(|(j, row)| f(j, row))
        .collect()
}

/// `f` of each item, in order: on the thread pool when there is more than one thread (the
/// same results either way).
pub(crate) fn par_map<T: Sync, R: Send>(items: &[T], f: impl Fn(&T) -> R + Sync) -> Vec<R> {
    #[cfg(feature = "parallel")]
    if crate::pipeline::threads() > 1 && items.len() > 1024 {
        use rayon::prelude::*;
        return crate::pipeline::pool().install(|| items.par_iter().map(&f).collect());
    }
    items.iter().map(f).collect()
}

/// A [`Progress`] that ignores what it is told.
pub const NO_PROGRESS: Progress<'static> = &|_| {};

/// An algorithm's counters, in the order it reports them (`--stats` prints one
/// `name: value` per line).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Stats {
    /// (name, value) pairs.
    pub entries: Vec<(&'static str, u64)>,
}

impl Stats {
    /// Adds `n` to the counter `name` (made at the end if new).
    pub fn add(&mut self, name: &'static str, n: u64) {
        match self.entries.iter_mut().find(|(k, _)| *k == name) {
            Some((_, v)) => *v += n,
            None => self.entries.push((name, n)),
        }
    }

    /// The counter `name`, 0 if it was never added to.
    pub fn get(&self, name: &str) -> u64 {
        self.entries
            .iter()
            .find(|(k, _)| *k == name)
            .map_or(0, |(_, v)| *v)
    }
}

impl std::fmt::Display for Stats {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        for (k, v) in &self.entries {
            writeln!(f, "{k}: {v}")?;
        }
        Ok(())
    }
}

/// A rendered picture and the counters of the algorithm that made it.
#[derive(Clone, Debug)]
pub struct Rendered {
    /// The picture.
    pub image: Canvas,
    /// What it decided at each pixel.
    pub visibility: Visibility,
    /// The algorithm's counters.
    pub stats: Stats,
}

/// Which face `algorithm` sees at each pixel of `scene`'s `width × height` picture.
pub fn visibility(
    scene: &Scene,
    surfaces: &[Surface],
    algorithm: Algorithm,
    width: u32,
    height: u32,
    stats: &mut Stats,
) -> Result<Visibility> {
    visibility_with_progress(
        scene,
        surfaces,
        algorithm,
        width,
        height,
        stats,
        NO_PROGRESS,
    )
}

/// [`visibility`], telling `progress` how far it has got.
pub fn visibility_with_progress(
    scene: &Scene,
    surfaces: &[Surface],
    algorithm: Algorithm,
    width: u32,
    height: u32,
    stats: &mut Stats,
    progress: Progress,
) -> Result<Visibility> {
    if width == 0 || height == 0 || u64::from(width) * u64::from(height) > crate::canvas::MAX_PIXELS
    {
        return Err(Error::Invalid {
            what: "picture size",
            detail: format!("{width}×{height}"),
        });
    }
    let view = scene.camera.view(width, height);
    Ok(match algorithm {
        Algorithm::RayCast => ray_cast::visibility(surfaces, &view, stats, progress),
        Algorithm::Bsp => {
            let facets = crate::scene::tessellate::facets(surfaces, &view);
            bsp::visibility(facets, &view, stats, progress)
        }
        polygon_algorithm => {
            let facets = crate::scene::tessellate::facets(surfaces, &view);
            let (polygons, depth_map) = screen::project(&facets, &view, stats);
            match polygon_algorithm {
                Algorithm::ZBuffer => {
                    z_buffer::visibility(&polygons, depth_map, width, height, stats, progress)?
                }
                Algorithm::DepthSort => {
                    depth_sort::visibility(polygons, width, height, stats, progress)
                }
                Algorithm::Warnock => {
                    warnock::visibility(&polygons, width, height, stats, progress)
                }
                Algorithm::Scanline => {
                    scanline::visibility(&polygons, width, height, stats, progress)
                }
                Algorithm::RayCast | Algorithm::Bsp => unreachable!("handled above"),
            }
        }
    })
}

/// Renders `scene` at `width × height` with `algorithm`: its visibility, shaded.
pub fn render(scene: &Scene, algorithm: Algorithm, width: u32, height: u32) -> Result<Rendered> {
    render_with_progress(scene, algorithm, width, height, NO_PROGRESS)
}

/// [`render`], telling `progress` how much of the picture is decided.
pub fn render_with_progress(
    scene: &Scene,
    algorithm: Algorithm,
    width: u32,
    height: u32,
    progress: Progress,
) -> Result<Rendered> {
    let surfaces = scene.surfaces();
    let mut stats = Stats::default();
    let visibility = visibility_with_progress(
        scene, &surfaces, algorithm, width, height, &mut stats, progress,
    )?;
    let image = shade(scene, &surfaces, &visibility)?;
    Ok(Rendered {
        image,
        visibility,
        stats,
    })
}

/// Colours every pixel of `visibility`: the local model at the point where the pixel centre's
/// ray meets the face seen there, the background where there is none.
pub fn shade(scene: &Scene, surfaces: &[Surface], visibility: &Visibility) -> Result<Canvas> {
    shade_with(scene, surfaces, visibility, |_, _, _| 1.0)
}

/// [`shade`] with the shadow term: `s(i, j, light)` is S of that light at pixel (i, j), row 0
/// at the top ([`crate::shadow`]).
pub fn shade_with(
    scene: &Scene,
    surfaces: &[Surface],
    visibility: &Visibility,
    s: impl Fn(u32, u32, usize) -> f64 + Sync,
) -> Result<Canvas> {
    let (w, h) = (visibility.width, visibility.height);
    let view = scene.camera.view(w, h);
    let background = shading::to_rgba8(scene.render.background);
    let mut image = Canvas::filled(w, h, background)?;
    par_rows(image.pixels_mut(), w as usize, |row, pixels| {
        // Canvas rows are bottom first.
        let j = h - 1 - row as u32;
        for (i, pixel) in pixels.iter_mut().enumerate() {
            let Some(hit) = visibility.at(i as u32, j) else {
                continue;
            };
            let surface = &surfaces[hit.surface as usize];
            let ray = view.ray(i as u32, j);
            if let Some(t) = surface.locate(&ray, hit.face as usize) {
                let c = shading::local(scene, surface, hit.face as usize, &ray, t, |l, _| {
                    s(i as u32, j, l)
                });
                *pixel = shading::to_rgba8(c);
            }
        }
    });
    Ok(image)
}

#[cfg(test)]
mod tests;
