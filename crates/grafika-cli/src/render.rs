//! `grafika render SCENE.json` by a visible-surface algorithm or the ray tracer, the whole
//! picture or one tile of it (`--tile I/N`).

use std::path::Path;

use crate::pieces::{for_each_frame, write_png, Job, Piece};

/// The ray tracer's name for `--algorithm`.
pub const RAY_TRACE: &str = "ray-trace";

/// `grafika render` by a visible-surface algorithm or the ray tracer.
pub struct Render<'a> {
    /// The scene file.
    pub scene: &'a Path,
    /// The algorithm's name.
    pub algorithm: &'a str,
    /// The PNG (or tile) to write.
    pub png: &'a Path,
    /// The picture's size; the scene's by default.
    pub size: (Option<u32>, Option<u32>),
    /// Print the counters.
    pub stats: bool,
    /// Rendering threads.
    pub threads: Option<usize>,
    /// A shadow method and its options (visible surfaces).
    pub shadows: Option<(String, grafika::shadow::Options)>,
    /// `I/N`: only tile I of N.
    pub tile: Option<&'a str>,
    /// `A..B`: frames A to B of the scene's animation.
    pub frames: Option<&'a str>,
}

/// Renders as [`Render`] asks.
pub fn run(job: Render) -> Result<(), String> {
    let Render {
        scene: scene_path,
        algorithm,
        png,
        size: (width, height),
        stats,
        threads,
        shadows,
        tile,
        frames,
    } = job;
    use grafika::visible::Algorithm;
    let visible = Algorithm::from_name(algorithm);
    if visible.is_none() && algorithm != RAY_TRACE {
        let mut names: Vec<&str> = Algorithm::ALL.iter().map(|a| a.name()).collect();
        names.push(RAY_TRACE);
        names.extend(grafika::hidden::Algorithm::ALL.iter().map(|a| a.name()));
        return Err(format!(
            "unknown algorithm \"{algorithm}\" (one of: {})",
            names.join(", ")
        ));
    }
    if threads == Some(0) {
        return Err("--threads must be at least 1".into());
    }
    if let Some(n) = threads {
        // Before any thread pool exists: the visible-surface algorithms and the pipeline read
        // it once.
        std::env::set_var("GRAFIKA_THREADS", n.to_string());
    }
    let scene = grafika::scene::Scene::load(scene_path).map_err(|e| e.to_string())?;
    let (w, h) = (
        width.unwrap_or(scene.image.width),
        height.unwrap_or(scene.image.height),
    );
    let arguments = format!(
        "{algorithm} {w}x{h} shadows={:?}",
        shadows.as_ref().map(|(name, o)| (name, o.map_size, o.pcf))
    );
    let one = |scene: &grafika::scene::Scene,
               png: &Path,
               piece: Option<Piece>|
     -> Result<(), String> {
        let start = std::time::Instant::now();
        // A bar on stderr when it is a terminal (indicatif draws nothing otherwise), shown once a
        // render has taken a moment.
        let bar = indicatif::ProgressBar::with_draw_target(
            Some(1000),
            indicatif::ProgressDrawTarget::stderr_with_hz(10),
        );
        bar.set_style(
            indicatif::ProgressStyle::with_template("{msg} [{bar:40}] {percent}% {elapsed}")
                .expect("a valid template")
                .progress_chars("=> "),
        );
        bar.set_message(algorithm.to_string());
        let progress = |f: f64| {
            if start.elapsed().as_millis() > 300 {
                bar.set_position((f.clamp(0.0, 1.0) * 1000.0) as u64);
            }
        };
        let Some(visible) = visible else {
            if shadows.is_some() {
                return Err(
                    "--shadows is for the visible-surface algorithms: the ray tracer casts shadow rays (the scene's render.shadows)"
                        .into(),
                );
            }
            // A tile traces its own pixels only.
            let options = grafika::trace::Options {
                threads,
                region: piece.as_ref().map(Piece::region),
                ..Default::default()
            };
            let r =
                grafika::trace::render(scene, w, h, &options, &progress).map_err(|e| e.to_string());
            bar.finish_and_clear();
            let r = r?;
            let c = r.counts;
            eprintln!(
                "ray-trace: {} rays cast (camera {}, reflected {}, refracted {}, shadow {}) in {:.3} s, {:.2} Mrays/s; hierarchy of {} primitives built in {:.3} s",
                c.total(),
                c.camera,
                c.reflected,
                c.refracted,
                c.shadow,
                r.trace_time.as_secs_f64(),
                r.mrays_per_second(),
                r.prims,
                r.build_time.as_secs_f64(),
            );
            if stats {
                eprintln!("hierarchy nodes: {}", r.nodes);
                eprintln!("hierarchy bytes: {}", r.memory);
                eprintln!("milliseconds: {}", start.elapsed().as_millis());
            }
            return write_png(&r.image, png, piece.as_ref(), RAY_TRACE);
        };
        let r = match &shadows {
            None => grafika::visible::render_with_progress(scene, visible, w, h, &progress),
            Some((name, options)) => {
                let method = grafika::shadow::Method::from_name(name).ok_or_else(|| {
                    let names: Vec<&str> = grafika::shadow::Method::ALL
                        .iter()
                        .map(|m| m.name())
                        .collect();
                    format!(
                        "unknown --shadows \"{name}\" (one of: {})",
                        names.join(", ")
                    )
                })?;
                grafika::shadow::render(scene, visible, method, w, h, options).map(|(r, _)| r)
            }
        }
        .map_err(|e| e.to_string());
        bar.finish_and_clear();
        let r = r?;
        let elapsed = start.elapsed();
        if stats {
            eprint!("{}", r.stats);
            eprintln!("milliseconds: {}", elapsed.as_millis());
        }
        // A tile of a scan-converting algorithm is cut from the whole picture: their cost is the
        // scene's set-up (projection, sorting, subdivision), which every tile needs anyway.
        write_png(&r.image, png, piece.as_ref(), visible.name())
    };
    let job = Job {
        scene: scene_path,
        png,
        tile,
        size: (w, h),
        arguments: &arguments,
    };
    for_each_frame(frames, &scene, &job, one)
}
