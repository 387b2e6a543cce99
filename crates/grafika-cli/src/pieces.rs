//! `grafika render … --tile I/N` and `grafika merge`: a picture rendered in deterministic
//! pieces (see [`grafika::tile`] for the grid and the tile file's header), which an existing
//! scheduler (Slurm, GNU parallel) runs where it likes, and put back together.

use std::path::{Path, PathBuf};

use grafika::scene::Scene;
use grafika::tile::{self, Region, Tiling};
use grafika::Canvas;

/// The job of rendering `scene` with `arguments` (those that change the picture, in a fixed
/// order): the scene file's name and a checksum of its bytes and of the arguments.
pub fn job_name(scene: &Path, arguments: &str) -> Result<String, String> {
    let bytes = std::fs::read(scene).map_err(|e| format!("{}: {e}", scene.display()))?;
    let sum = tile::fnv1a(tile::fnv1a(tile::FNV_START, &bytes), arguments.as_bytes());
    let stem: String = scene
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default()
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect();
    Ok(format!("{stem}-{sum:016x}"))
}

/// One tile to render: which, of how many, of what.
#[derive(Clone, Debug)]
pub struct Piece {
    /// How the picture is cut.
    pub tiling: Tiling,
    /// Which tile.
    pub index: u32,
    /// What is rendered: the scene file's name and a checksum of its bytes and of the
    /// arguments that change the picture.
    pub job: String,
}

/// `I/N` as (I, N).
pub fn parse_tile(spec: &str) -> Result<(u32, u32), String> {
    let bad = || format!("--tile \"{spec}\": I/N, with 0 ≤ I < N (tile I of N)");
    let (i, n) = spec.split_once('/').ok_or_else(bad)?;
    let (i, n): (u32, u32) = (
        i.trim().parse().map_err(|_| bad())?,
        n.trim().parse().map_err(|_| bad())?,
    );
    if n == 0 || i >= n {
        return Err(bad());
    }
    Ok((i, n))
}

impl Piece {
    /// Tile `spec` (`I/N`) of the `size` picture of the job [`job_name`] names.
    pub fn new(spec: &str, size: (u32, u32), job: &str) -> Result<Piece, String> {
        let (index, count) = parse_tile(spec)?;
        let tiling = Tiling::new(count, size.0, size.1).map_err(|e| e.to_string())?;
        Ok(Piece {
            tiling,
            index,
            job: job.to_string(),
        })
    }

    /// The tile's rectangle of the picture.
    pub fn region(&self) -> Region {
        self.tiling
            .region(self.index)
            .expect("the index was checked against the count")
    }

    /// Whether `path` already holds this tile, valid: then there is nothing to render (the
    /// pieces are idempotent, so a rerun only renders what is missing or broken).
    pub fn done(&self, path: &Path) -> bool {
        tile::read(path).is_ok_and(|(_, h)| {
            (h.index, h.count, h.image, &h.job)
                == (
                    self.index,
                    self.tiling.count,
                    (self.tiling.width, self.tiling.height),
                    &self.job,
                )
        })
    }

    /// Says the tile is there already.
    pub fn skipped(&self, path: &Path) {
        println!(
            "skipped {}: tile {}/{} is there and valid",
            path.display(),
            self.index,
            self.tiling.count
        );
    }
}

/// Writes `picture` as `png`, or as its tile when `piece` is given (`picture` the whole
/// picture, or the tile's region already); says what it wrote.
pub fn write_png(
    picture: &Canvas,
    png: &Path,
    piece: Option<&Piece>,
    what: &str,
) -> Result<(), String> {
    let err = |e: grafika::Error| e.to_string();
    match piece {
        None => {
            picture.write_png(png).map_err(err)?;
            println!(
                "wrote {} ({} x {}, {what})",
                png.display(),
                picture.width(),
                picture.height()
            );
        }
        Some(p) => {
            let r = p.region();
            // The ray tracer's picture is the tile already; the others' is cut.
            let cut;
            let part = if (picture.width(), picture.height()) == (r.width, r.height) {
                picture
            } else {
                cut = picture.region(r.x, r.y, r.width, r.height).map_err(err)?;
                &cut
            };
            // Written beside and renamed: a killed task leaves no half-written tile behind.
            let partial = png.with_extension("partial.png");
            tile::write(&partial, part, &p.tiling, p.index, &p.job).map_err(err)?;
            std::fs::rename(&partial, png).map_err(|e| format!("{}: {e}", png.display()))?;
            println!(
                "wrote {} (tile {}/{}: {} x {} at ({}, {}) of {} x {}, {what})",
                png.display(),
                p.index,
                p.tiling.count,
                r.width,
                r.height,
                r.x,
                r.y,
                p.tiling.width,
                p.tiling.height
            );
        }
    }
    Ok(())
}

/// `grafika merge TILE.png… --png OUT.png [--count N] [--missing]`: the whole picture, or an
/// error listing the missing, corrupt and foreign tiles (and nothing written); with `missing`,
/// only the indices of the tiles no valid file holds.
pub fn merge(
    tiles: &[PathBuf],
    png: Option<&Path>,
    count: Option<u32>,
    missing: bool,
) -> Result<(), String> {
    let picture = tile::merge_counted(tiles, count);
    if missing {
        let list: Vec<String> = match &picture {
            Ok(_) => Vec::new(),
            Err(report) => report.missing.iter().map(u32::to_string).collect(),
        };
        println!("{}", list.join(","));
        return Ok(());
    }
    let png = png.ok_or("--png OUT.png: where the picture goes")?;
    let picture = picture.map_err(|report| format!("{} not written: {report}", png.display()))?;
    picture.write_png(png).map_err(|e| e.to_string())?;
    println!(
        "wrote {} ({} x {}, {} tiles)",
        png.display(),
        picture.width(),
        picture.height(),
        tiles.len()
    );
    Ok(())
}

/// What one `grafika render` writes: from which scene file, where, which tile, at what size,
/// with which arguments that change the picture (they name the job).
pub struct Job<'a> {
    /// The scene file.
    pub scene: &'a Path,
    /// The PNG; with frames, its run of `#` is the frame number.
    pub png: &'a Path,
    /// `I/N`, or the whole picture.
    pub tile: Option<&'a str>,
    /// The picture's size.
    pub size: (u32, u32),
    /// The arguments that change the picture.
    pub arguments: &'a str,
}

/// `A..B` (both included) as the frames A to B.
pub fn parse_frames(spec: &str, frames: u32) -> Result<std::ops::RangeInclusive<u32>, String> {
    let bad = |why: String| format!("--frames \"{spec}\": {why}");
    let (a, b) = spec
        .split_once("..")
        .ok_or_else(|| bad("A..B, the first and the last frame".into()))?;
    let number = |t: &str| -> Result<u32, String> {
        t.trim()
            .parse()
            .map_err(|_| bad(format!("\"{t}\" is not a frame number")))
    };
    let (a, b) = (number(a)?, number(b)?);
    if a > b || b >= frames {
        return Err(bad(format!(
            "the scene has frames 0 to {}, and A ≤ B",
            frames - 1
        )));
    }
    Ok(a..=b)
}

/// `png` with the run of `#` in its file name replaced by `frame`, zero-padded to its length
/// (`out/f-####.png`, frame 7: `out/f-0007.png`).
pub fn frame_png(png: &Path, frame: u32) -> Result<PathBuf, String> {
    let name = png
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let (Some(start), Some(end)) = (name.find('#'), name.rfind('#')) else {
        return Err(format!(
            "--png {}: with --frames the name needs a run of # for the frame number (frame-####.png)",
            png.display()
        ));
    };
    let width = end - start + 1;
    if name[start..=end].chars().any(|c| c != '#') {
        return Err(format!("--png {}: one run of #", png.display()));
    }
    let named = format!("{}{frame:0width$}{}", &name[..start], &name[end + 1..]);
    Ok(png.with_file_name(named))
}

/// Calls `render` for the still picture, or for each frame of `frames` (`A..B`) of the
/// scene's animation: frame F as a still scene, to [`frame_png`], as tile 0/1 of its picture
/// (or the job's tile of it) so that a rerun keeps the frames already there. A valid piece
/// already there is skipped.
pub fn for_each_frame(
    frames: Option<&str>,
    scene: &Scene,
    job: &Job,
    mut render: impl FnMut(&Scene, &Path, Option<Piece>) -> Result<(), String>,
) -> Result<(), String> {
    // The scene file is read once for the job's name; each frame's job adds its number.
    let base = if frames.is_some() || job.tile.is_some() {
        job_name(job.scene, job.arguments)?
    } else {
        String::new()
    };
    let piece = |tile: &str, png: &Path, name: &str| -> Result<Option<Piece>, String> {
        let piece = Piece::new(tile, job.size, name)?;
        if piece.done(png) {
            piece.skipped(png);
            return Ok(None);
        }
        Ok(Some(piece))
    };
    let Some(spec) = frames else {
        return match job.tile {
            None => render(scene, job.png, None),
            Some(tile) => match piece(tile, job.png, &base)? {
                Some(p) => render(scene, job.png, Some(p)),
                None => Ok(()),
            },
        };
    };
    let count = scene.animation.as_ref().map_or(1, |a| a.frames);
    for frame in parse_frames(spec, count)? {
        let png = frame_png(job.png, frame)?;
        if let Some(p) = piece(job.tile.unwrap_or("0/1"), &png, &format!("{base}-f{frame}"))? {
            let still = scene.frame(frame).map_err(|e| e.to_string())?;
            render(&still, &png, Some(p))?;
        }
    }
    Ok(())
}
