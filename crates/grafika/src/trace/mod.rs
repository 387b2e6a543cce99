//! The recursive ray tracer of chapter 16 (slides 398–417), Whitted's model as the scene format
//! makes it normative (`docs/scene-format.md`, "Shading model").
//!
//! From the eye one ray through each pixel centre (level 1). At the nearest hit the local model
//! of [`crate::scene::shade`] is evaluated, each light's term weighted by a **shadow ray**'s
//! transmitted fraction (the product of the `kt` of every surface crossed on the way to the
//! light, so an opaque one gives 0 and a glass sphere kt²). A reflective surface (kr > 0) adds
//! kr times the colour seen along the mirror direction; a transparent one (kt > 0) adds kt times
//! the colour seen along the refracted direction (Snell's law with η = 1/ior entering and ior
//! leaving), or — in total internal reflection — the mirror ray's colour with weight 1 instead of
//! both terms. Those rays are traced the same way one level deeper; a ray that would be at level
//! `max_depth + 1` is black. A ray that hits nothing sees the background.
//!
//! The intersections are those of [`crate::scene::intersect`] (the quadratic for spheres, the
//! plane equation, the projected polygon test, Möller–Trumbore for mesh triangles), prepared
//! once and held in the bounding-volume hierarchy of [`accel`]. [`render`] traces the picture in
//! square tiles on rayon's pool; every pixel is computed on its own, in the same order of
//! operations, so the picture is byte-identical for any number of threads and any tile size.

pub mod accel;
pub mod tree;

use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

use crate::canvas::Canvas;
use crate::color::Rgba8;
use crate::error::{Error, Result};
use crate::math::Vec3;
use crate::scene::camera::{Ray, View};
use crate::scene::intersect::T_MIN;
use crate::scene::shade::{self, phong, surface_point};
use crate::scene::{Scene, Surface};
use crate::visible::Progress;

pub use accel::Accel;

/// Why a ray was cast.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum RayKind {
    /// From the eye through a pixel (level 1).
    Camera,
    /// Along the mirror direction at a reflective surface.
    Reflected,
    /// Through a transparent surface, bent by Snell's law.
    Refracted,
    /// Along the mirror direction where refraction is impossible (total internal reflection).
    TotalInternal,
    /// From a hit towards a light.
    Shadow,
}

/// How many rays of each kind were cast.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct RayCounts {
    /// Camera rays.
    pub camera: u64,
    /// Reflected rays, total internal reflections included.
    pub reflected: u64,
    /// Refracted rays.
    pub refracted: u64,
    /// Shadow rays.
    pub shadow: u64,
}

impl RayCounts {
    /// All rays.
    pub fn total(&self) -> u64 {
        self.camera + self.reflected + self.refracted + self.shadow
    }

    fn add(&mut self, kind: RayKind) {
        match kind {
            RayKind::Camera => self.camera += 1,
            RayKind::Reflected | RayKind::TotalInternal => self.reflected += 1,
            RayKind::Refracted => self.refracted += 1,
            RayKind::Shadow => self.shadow += 1,
        }
    }

    fn merge(&mut self, o: &RayCounts) {
        self.camera += o.camera;
        self.reflected += o.reflected;
        self.refracted += o.refracted;
        self.shadow += o.shadow;
    }
}

/// Told about every ray as the tracer casts it (the ray-tree figure records them); `()` is
/// told nothing and costs nothing.
pub trait Record {
    /// A ray of `kind` at `level` starts.
    fn enter(&mut self, _kind: RayKind, _ray: &Ray, _level: u32) {}
    /// The current ray ends at `at` (`None`: it hit nothing).
    fn hit(&mut self, _at: Option<Vec3>) {}
    /// A shadow ray from `from` to light `light` let `s` of its light through.
    fn shadow(&mut self, _from: Vec3, _light: usize, _s: f64) {}
    /// The current ray's colour is known.
    fn leave(&mut self, _color: Vec3) {}
}

impl Record for () {}

/// A scene made ready for tracing: its surfaces, their primitives in a hierarchy, and per
/// surface the `kt` that shadow rays multiply.
#[derive(Debug)]
pub struct Tracer<'s> {
    scene: &'s Scene,
    surfaces: Vec<Surface>,
    accel: Accel,
    kt: Vec<f64>,
}

impl<'s> Tracer<'s> {
    /// Flattens `scene` and builds the hierarchy over its surfaces (on the pipeline's threads).
    pub fn new(scene: &'s Scene) -> Tracer<'s> {
        Tracer::build(scene, crate::pipeline::threads() > 1)
    }

    /// [`Tracer::new`], building on two threads of the current pool when `parallel`.
    pub fn build(scene: &'s Scene, parallel: bool) -> Tracer<'s> {
        let surfaces = scene.surfaces();
        let accel = Accel::build(&surfaces, parallel);
        let kt = surfaces
            .iter()
            .map(|s| scene.material(s.material).kt)
            .collect();
        Tracer {
            scene,
            surfaces,
            accel,
            kt,
        }
    }

    /// The scene.
    pub fn scene(&self) -> &Scene {
        self.scene
    }

    /// The flattened surfaces ([`accel::Prim::surface`] indexes them).
    pub fn surfaces(&self) -> &[Surface] {
        &self.surfaces
    }

    /// The primitives and their hierarchy.
    pub fn accel(&self) -> &Accel {
        &self.accel
    }

    /// The colour seen along `ray`, a ray of `kind` at `level` (camera rays: 1), counting
    /// every ray cast into `counts` and telling `record` about them.
    pub fn trace(
        &self,
        ray: &Ray,
        kind: RayKind,
        level: u32,
        counts: &mut RayCounts,
        record: &mut impl Record,
    ) -> Vec3 {
        let settings = &self.scene.render;
        if level > settings.max_depth {
            return Vec3::default();
        }
        counts.add(kind);
        record.enter(kind, ray, level);
        let Some((t, index)) = self.accel.nearest(ray, T_MIN, &mut ()) else {
            record.hit(None);
            record.leave(settings.background);
            return settings.background;
        };
        let prim = self.accel.prim(index);
        let surface = &self.surfaces[prim.surface as usize];
        let at = surface_point(self.scene, surface, prim.face as usize, ray, t);
        record.hit(Some(at.p));
        let m = self.scene.material(surface.material);
        let mut color = phong(self.scene, m, &at, ray.dir, |light, p| {
            self.shadow(light, p, counts, record)
        });
        if m.kr > 0.0 || m.kt > 0.0 {
            let d = ray.dir;
            let cos_i = -at.n.dot(d);
            let mirror = Ray {
                origin: at.p,
                dir: d + at.n * (2.0 * cos_i),
            };
            let mut refracted = None;
            if m.kt > 0.0 {
                let eta = if at.entering { 1.0 / m.ior } else { m.ior };
                let k = 1.0 - eta * eta * (1.0 - cos_i * cos_i);
                if k < 0.0 {
                    // Total internal reflection: the mirror ray with weight 1, instead of both
                    // the reflected and the refracted term.
                    let c = self.trace(&mirror, RayKind::TotalInternal, level + 1, counts, record);
                    color = color + c;
                    record.leave(color);
                    return color;
                }
                refracted = Some(Ray {
                    origin: at.p,
                    dir: d * eta + at.n * (eta * cos_i - k.sqrt()),
                });
            }
            if m.kr > 0.0 {
                let c = self.trace(&mirror, RayKind::Reflected, level + 1, counts, record);
                color = color + c * m.kr;
            }
            if let Some(r) = refracted {
                let c = self.trace(&r, RayKind::Refracted, level + 1, counts, record);
                color = color + c * m.kt;
            }
        }
        record.leave(color);
        color
    }

    /// The fraction of light `light`'s light that reaches `p` (1 with shadows off).
    fn shadow(
        &self,
        light: usize,
        p: Vec3,
        counts: &mut RayCounts,
        record: &mut impl Record,
    ) -> f64 {
        let settings = &self.scene.render;
        if !settings.shadows {
            return 1.0;
        }
        let to = self.scene.lights[light].position - p;
        let dist = to.length();
        let ray = Ray {
            origin: p,
            dir: to * (1.0 / dist),
        };
        counts.add(RayKind::Shadow);
        let eps = settings.shadow_epsilon;
        let s = self
            .accel
            .transmission(&ray, eps, dist - eps, &self.kt, &mut ());
        record.shadow(p, light, s);
        s
    }

    /// The linear colour of pixel (i, j) of `view` (row 0 at the top): the pixel centre's ray,
    /// or with `samples` > 1 the mean of an s × s grid of sub-pixel centres, s = ⌈√samples⌉.
    pub fn pixel(&self, view: &View, i: u32, j: u32, samples: u32, counts: &mut RayCounts) -> Vec3 {
        if samples <= 1 {
            return self.trace(&view.ray(i, j), RayKind::Camera, 1, counts, &mut ());
        }
        let s = (f64::from(samples).sqrt().ceil() as u32).max(1);
        let mut sum = Vec3::default();
        for b in 0..s {
            for a in 0..s {
                let x = f64::from(i) + (f64::from(a) + 0.5) / f64::from(s);
                let y = f64::from(j) + (f64::from(b) + 0.5) / f64::from(s);
                sum = sum + self.trace(&view.ray_at(x, y), RayKind::Camera, 1, counts, &mut ());
            }
        }
        sum * (1.0 / f64::from(s * s))
    }
}

/// How [`render`] runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Options {
    /// Threads; `None`: [`crate::pipeline::threads`] (`GRAFIKA_THREADS`, or every core).
    pub threads: Option<usize>,
    /// The side of a square tile in pixels (≥ 1).
    pub tile: u32,
    /// Only this part of the `width` × `height` picture (from its top-left corner): the traced
    /// image is the region's size, each pixel exactly the whole picture's there.
    pub region: Option<crate::tile::Region>,
}

impl Default for Options {
    fn default() -> Options {
        Options {
            threads: None,
            tile: 16,
            region: None,
        }
    }
}

/// A traced picture and what it took.
#[derive(Clone, Debug)]
pub struct Traced {
    /// The picture.
    pub image: Canvas,
    /// The rays cast, by kind.
    pub counts: RayCounts,
    /// The time taken to flatten the scene and build the hierarchy.
    pub build_time: Duration,
    /// The time taken to trace the picture.
    pub trace_time: Duration,
    /// The hierarchy's nodes.
    pub nodes: usize,
    /// The primitives in it (infinite planes included).
    pub prims: usize,
    /// The bytes the primitives and the hierarchy take.
    pub memory: usize,
}

impl Traced {
    /// Million rays per second of tracing.
    pub fn mrays_per_second(&self) -> f64 {
        self.counts.total() as f64 / self.trace_time.as_secs_f64().max(1e-9) / 1e6
    }
}

/// Traces `scene` at `width × height`, telling `progress` how far it has got.
pub fn render(
    scene: &Scene,
    width: u32,
    height: u32,
    options: &Options,
    progress: Progress,
) -> Result<Traced> {
    if options.tile == 0 {
        return Err(Error::Invalid {
            what: "tile size",
            detail: "0".into(),
        });
    }
    let region = options.region.unwrap_or(crate::tile::Region {
        x: 0,
        y: 0,
        width,
        height,
    });
    let inside = |at: u32, len: u32, size: u32| at.checked_add(len).is_some_and(|e| e <= size);
    if !inside(region.x, region.width, width) || !inside(region.y, region.height, height) {
        return Err(Error::Invalid {
            what: "trace region",
            detail: format!("{region:?} is not inside the {width}×{height} picture"),
        });
    }
    let mut image = Canvas::filled(region.width, region.height, Rgba8::default())?;
    let threads = options.threads.unwrap_or_else(crate::pipeline::threads);
    let view = scene.camera.view(width, height);
    let samples = scene.image.samples_per_pixel;
    let tile = options.tile;
    // Tiles over the region, in its own coordinates; pixels traced at the picture's.
    let (ox, oy) = (region.x, region.y);
    let (width, height) = (region.width, region.height);
    let (tx, ty) = (width.div_ceil(tile), height.div_ceil(tile));
    let tiles = tx as usize * ty as usize;
    let done = AtomicUsize::new(0);
    let (tracer, results, build_time, trace_time) = in_pool(threads, |parallel| {
        let start = Instant::now();
        let tracer = Tracer::build(scene, parallel);
        let build_time = start.elapsed();
        let trace_tile = |k: usize| {
            let (x0, y0) = ((k as u32 % tx) * tile, (k as u32 / tx) * tile);
            let (x1, y1) = ((x0 + tile).min(width), (y0 + tile).min(height));
            let mut counts = RayCounts::default();
            let mut pixels = Vec::with_capacity(((x1 - x0) * (y1 - y0)) as usize);
            for j in y0..y1 {
                for i in x0..x1 {
                    let c = tracer.pixel(&view, ox + i, oy + j, samples, &mut counts);
                    pixels.push(shade::to_rgba8(c));
                }
            }
            let n = done.fetch_add(1, Ordering::Relaxed) + 1;
            progress(n as f64 / tiles as f64);
            ((x0, y0, x1, y1), pixels, counts)
        };
        let begin = Instant::now();
        let results: Vec<_> = if parallel {
            par_map(tiles, trace_tile)
        } else {
            (0..tiles).map(trace_tile).collect()
        };
        (tracer, results, build_time, begin.elapsed())
    })?;
    let mut counts = RayCounts::default();
    let w = width as usize;
    let out = image.pixels_mut();
    for ((x0, y0, x1, y1), pixels, c) in results {
        counts.merge(&c);
        let row_len = (x1 - x0) as usize;
        for (r, j) in (y0..y1).enumerate() {
            // Canvas rows are bottom first.
            let row = (height - 1 - j) as usize * w;
            out[row + x0 as usize..row + x1 as usize]
                .copy_from_slice(&pixels[r * row_len..(r + 1) * row_len]);
        }
    }
    Ok(Traced {
        image,
        counts,
        build_time,
        trace_time,
        nodes: tracer.accel.node_count(),
        prims: tracer.accel.prims().len() + tracer.accel.planes().len(),
        memory: tracer.accel.memory(),
    })
}

/// Runs `f(parallel)` on `threads` threads: in the pipeline's pool when that has as many, in a
/// pool of its own otherwise, on this thread alone (`parallel` false) for 1.
fn in_pool<R: Send>(threads: usize, f: impl FnOnce(bool) -> R + Send) -> Result<R> {
    if threads == 0 {
        return Err(Error::Invalid {
            what: "thread count",
            detail: "0".into(),
        });
    }
    #[cfg(feature = "parallel")]
    if threads > 1 {
        if threads == crate::pipeline::threads() {
            return Ok(crate::pipeline::pool().install(|| f(true)));
        }
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .map_err(|e| Error::Invalid {
                what: "thread pool",
                detail: e.to_string(),
            })?;
        return Ok(pool.install(|| f(true)));
    }
    Ok(f(false))
}

/// `f(k)` for every `k < n`, in order, on the current pool.
fn par_map<R: Send>(n: usize, f: impl Fn(usize) -> R + Sync) -> Vec<R> {
    #[cfg(feature = "parallel")]
    {
        use rayon::prelude::*;
        (0..n).into_par_iter().map(&f).collect()
    }
    #[cfg(not(feature = "parallel"))]
    {
        (0..n).map(f).collect()
    }
}

#[cfg(test)]
mod tests;
