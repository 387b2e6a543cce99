//! `grafika render … --tile I/N` and `grafika merge`: a picture rendered in deterministic
//! pieces (see [`grafika::tile`] for the grid and the tile file's header), which an existing
//! scheduler (Slurm, GNU parallel) runs where it likes, and put back together.

use std::path::{Path, PathBuf};

use grafika::tile::{self, Region, Tiling};
use grafika::Canvas;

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

/// FNV-1a (64 bits), continuing from `h`.
fn fnv(h: u64, bytes: &[u8]) -> u64 {
    bytes
        .iter()
        .fold(h, |h, b| (h ^ u64::from(*b)).wrapping_mul(0x0100_0000_01b3))
}

impl Piece {
    /// Tile `spec` (`I/N`) of the `size` picture of `scene` rendered with `arguments` (those
    /// that change the picture, in a fixed order).
    pub fn new(
        spec: &str,
        size: (u32, u32),
        scene: &Path,
        arguments: &str,
    ) -> Result<Piece, String> {
        let (index, count) = parse_tile(spec)?;
        let tiling = Tiling::new(count, size.0, size.1).map_err(|e| e.to_string())?;
        let bytes = std::fs::read(scene).map_err(|e| format!("{}: {e}", scene.display()))?;
        let sum = fnv(fnv(0xcbf2_9ce4_8422_2325, &bytes), arguments.as_bytes());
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
        Ok(Piece {
            tiling,
            index,
            job: format!("{stem}-{sum:016x}"),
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
            let part = if (picture.width(), picture.height()) == (r.width, r.height) {
                picture.clone()
            } else {
                picture.region(r.x, r.y, r.width, r.height).map_err(err)?
            };
            // Written beside and renamed: a killed task leaves no half-written tile behind.
            let partial = png.with_extension("partial.png");
            tile::write(&partial, &part, &p.tiling, p.index, &p.job).map_err(err)?;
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

/// `grafika merge TILE.png… --png OUT.png`: the whole picture, or an error listing the
/// missing, corrupt and foreign tiles (and nothing written).
pub fn merge(tiles: &[PathBuf], png: &Path) -> Result<(), String> {
    let picture =
        tile::merge(tiles).map_err(|report| format!("{} not written: {report}", png.display()))?;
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
