//! A picture in deterministic pieces, for rendering on many machines: the I-th of N tiles is
//! always the same rectangle of the picture, carries its placement, the whole picture's size
//! and a checksum of its pixels in its PNG file, and [`merge`] puts the pieces back together —
//! or says which are missing or corrupt instead of writing a wrong picture.
//!
//! N tiles form a grid of `columns` × `rows` with `columns` the largest divisor of N whose
//! square is at most N (16 → 4 × 4, 64 → 8 × 8, 8 → 2 × 4, a prime → 1 × N: horizontal bands).
//! Tile I is column I mod `columns`, row I div `columns`, counted from the top-left; column c
//! spans x from ⌊c·W/columns⌋ to ⌊(c+1)·W/columns⌋, rows likewise.
//!
//! A tile file is a PNG with one tEXt chunk `grafika-tile`:
//! `tile=I/N x=X y=Y width=W height=H image=WxH checksum=HEX job=TEXT`
//! (X, Y from the picture's top-left corner; `checksum`: FNV-1a, 64 bits, of the tile's RGBA
//! bytes top row first, as 16 hex digits; `job`: what was rendered — the tiles of one picture
//! share it).

use std::path::{Path, PathBuf};

use crate::canvas::Canvas;
use crate::error::{Error, Result};

/// The tEXt keyword of a tile's header.
pub const KEYWORD: &str = "grafika-tile";

/// How a picture is cut into `count` tiles.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Tiling {
    /// N.
    pub count: u32,
    /// Tiles across.
    pub columns: u32,
    /// Tiles down.
    pub rows: u32,
    /// The picture's width.
    pub width: u32,
    /// The picture's height.
    pub height: u32,
}

/// A rectangle of the picture, from its top-left corner.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Region {
    /// Left column.
    pub x: u32,
    /// Top row.
    pub y: u32,
    /// Columns.
    pub width: u32,
    /// Rows.
    pub height: u32,
}

fn invalid(detail: String) -> Error {
    Error::Invalid {
        what: "tiles",
        detail,
    }
}

impl Tiling {
    /// `count` tiles of a `width` × `height` picture. Errors for no tiles, or more columns or
    /// rows than the picture has pixels (a tile would be empty).
    pub fn new(count: u32, width: u32, height: u32) -> Result<Tiling> {
        if count == 0 {
            return Err(invalid("0 tiles: at least 1".into()));
        }
        let columns = (1..=count)
            .take_while(|c| u64::from(*c) * u64::from(*c) <= u64::from(count))
            .filter(|c| count % c == 0)
            .last()
            .unwrap_or(1);
        let rows = count / columns;
        if columns > width || rows > height {
            return Err(invalid(format!(
                "{count} tiles are {columns} × {rows}: more than the {width} × {height} picture has pixels"
            )));
        }
        Ok(Tiling {
            count,
            columns,
            rows,
            width,
            height,
        })
    }

    /// Tile `index`'s rectangle. Errors for an index not below the count.
    pub fn region(&self, index: u32) -> Result<Region> {
        if index >= self.count {
            return Err(invalid(format!(
                "tile {index} of {}: tiles are numbered 0 to {}",
                self.count,
                self.count - 1
            )));
        }
        let cut = |k: u32, parts: u32, size: u32| {
            (u64::from(k) * u64::from(size) / u64::from(parts)) as u32
        };
        let (c, r) = (index % self.columns, index / self.columns);
        let (x0, x1) = (
            cut(c, self.columns, self.width),
            cut(c + 1, self.columns, self.width),
        );
        let (y0, y1) = (
            cut(r, self.rows, self.height),
            cut(r + 1, self.rows, self.height),
        );
        Ok(Region {
            x: x0,
            y: y0,
            width: x1 - x0,
            height: y1 - y0,
        })
    }
}

/// FNV-1a's starting value (64 bits).
pub const FNV_START: u64 = 0xcbf2_9ce4_8422_2325;

/// FNV-1a (64 bits) of `bytes`, continuing from `h` ([`FNV_START`] for a new sum).
pub fn fnv1a(h: u64, bytes: &[u8]) -> u64 {
    bytes
        .iter()
        .fold(h, |h, b| (h ^ u64::from(*b)).wrapping_mul(0x0100_0000_01b3))
}

/// FNV-1a (64 bits) of the picture's RGBA bytes, top row first.
pub fn checksum(picture: &Canvas) -> u64 {
    fnv1a(FNV_START, &picture.to_rgba_top_down())
}

/// What a tile file says about itself.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Header {
    /// I.
    pub index: u32,
    /// N.
    pub count: u32,
    /// Where it goes.
    pub region: Region,
    /// The whole picture's width and height.
    pub image: (u32, u32),
    /// [`checksum`] of its pixels.
    pub checksum: u64,
    /// What was rendered (the tiles of one picture share it; no spaces).
    pub job: String,
}

impl Header {
    /// The tEXt chunk's text.
    pub fn to_text(&self) -> String {
        let r = self.region;
        format!(
            "tile={}/{} x={} y={} width={} height={} image={}x{} checksum={:016x} job={}",
            self.index,
            self.count,
            r.x,
            r.y,
            r.width,
            r.height,
            self.image.0,
            self.image.1,
            self.checksum,
            self.job
        )
    }

    /// Reads [`Header::to_text`]'s text back.
    pub fn parse(text: &str) -> Result<Header> {
        let bad = |why: &str| invalid(format!("tile header \"{text}\": {why}"));
        let field = |key: &str| -> Result<&str> {
            text.split(' ')
                .find_map(|kv| kv.strip_prefix(key).and_then(|v| v.strip_prefix('=')))
                .ok_or_else(|| bad(&format!("no {key}")))
        };
        let pair = |key: &str, sep: char| -> Result<(u32, u32)> {
            let v = field(key)?;
            let (a, b) = v.split_once(sep).ok_or_else(|| bad(key))?;
            Ok((
                a.parse().map_err(|_| bad(key))?,
                b.parse().map_err(|_| bad(key))?,
            ))
        };
        let number = |key: &str| -> Result<u32> { field(key)?.parse().map_err(|_| bad(key)) };
        let (index, count) = pair("tile", '/')?;
        Ok(Header {
            index,
            count,
            region: Region {
                x: number("x")?,
                y: number("y")?,
                width: number("width")?,
                height: number("height")?,
            },
            image: pair("image", 'x')?,
            checksum: u64::from_str_radix(field("checksum")?, 16).map_err(|_| bad("checksum"))?,
            job: field("job")?.to_string(),
        })
    }
}

/// Writes tile `index` of `tiling`, its pixels `picture`, as a tile file.
pub fn write(
    path: impl AsRef<Path>,
    picture: &Canvas,
    tiling: &Tiling,
    index: u32,
    job: &str,
) -> Result<Header> {
    let region = tiling.region(index)?;
    if (picture.width(), picture.height()) != (region.width, region.height) {
        return Err(invalid(format!(
            "tile {index} is {}×{}, its picture {}×{}",
            region.width,
            region.height,
            picture.width(),
            picture.height()
        )));
    }
    if job.is_empty() || job.contains(char::is_whitespace) {
        return Err(invalid(format!("job \"{job}\": one word, not empty")));
    }
    let header = Header {
        index,
        count: tiling.count,
        region,
        image: (tiling.width, tiling.height),
        checksum: checksum(picture),
        job: job.to_string(),
    };
    picture.write_png_with_text(path, &[(KEYWORD, &header.to_text())])?;
    Ok(header)
}

/// Reads a tile file and checks it: a header, a picture of the header's size, pixels whose
/// checksum is the header's, a region that is tile I's of N for the header's picture size.
pub fn read(path: impl AsRef<Path>) -> Result<(Canvas, Header)> {
    let path = path.as_ref();
    let (picture, text) = Canvas::read_png_with_text(path)?;
    let corrupt = |why: String| Error::Png {
        path: path.to_path_buf(),
        detail: why,
    };
    let (_, text) = text
        .iter()
        .find(|(k, _)| k == KEYWORD)
        .ok_or_else(|| corrupt(format!("no {KEYWORD} header: not a tile")))?;
    let header = Header::parse(text).map_err(|e| corrupt(e.to_string()))?;
    let tiling = Tiling::new(header.count, header.image.0, header.image.1)
        .map_err(|e| corrupt(e.to_string()))?;
    if tiling.region(header.index).ok() != Some(header.region) {
        return Err(corrupt(format!(
            "its region is not tile {} of {}'s",
            header.index, header.count
        )));
    }
    if (picture.width(), picture.height()) != (header.region.width, header.region.height) {
        return Err(corrupt("its picture is not its header's size".into()));
    }
    let sum = checksum(&picture);
    if sum != header.checksum {
        return Err(corrupt(format!(
            "checksum {sum:016x}, its header says {:016x}",
            header.checksum
        )));
    }
    Ok((picture, header))
}

/// Why [`merge`] wrote nothing: the tiles that are missing, those that could not be read or
/// are corrupt, and those that belong to another picture.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Incomplete {
    /// Tile indices no file holds.
    pub missing: Vec<u32>,
    /// Files that are not valid tiles, with why.
    pub corrupt: Vec<(PathBuf, String)>,
    /// Files of another picture (job, tile count or size) or a second copy of a tile, with why.
    pub foreign: Vec<(PathBuf, String)>,
}

impl std::fmt::Display for Incomplete {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let mut parts = Vec::new();
        if !self.missing.is_empty() {
            let list: Vec<String> = self.missing.iter().map(u32::to_string).collect();
            parts.push(format!("missing tiles {}", list.join(", ")));
        }
        for (path, why) in self.corrupt.iter().chain(&self.foreign) {
            parts.push(format!("{}: {why}", path.display()));
        }
        write!(f, "{}", parts.join("; "))
    }
}

/// Assembles the picture from tile files (any order). Every tile of the first valid file's
/// picture must be there once, valid, from the same job; otherwise nothing is assembled and
/// the answer says what is missing or wrong.
pub fn merge<P: AsRef<Path>>(paths: &[P]) -> std::result::Result<Canvas, Incomplete> {
    merge_counted(paths, None)
}

/// [`merge`], with the number of tiles there must be: tiles of another count are foreign, and
/// when no file is a valid tile all `count` are missing.
pub fn merge_counted<P: AsRef<Path>>(
    paths: &[P],
    count: Option<u32>,
) -> std::result::Result<Canvas, Incomplete> {
    let mut report = Incomplete::default();
    let mut tiles: Vec<(PathBuf, Canvas, Header)> = Vec::new();
    for p in paths {
        let path = p.as_ref().to_path_buf();
        match read(&path) {
            Ok((picture, header)) => tiles.push((path, picture, header)),
            // (the reason without the path, which the report puts first)
            Err(Error::Png { detail, .. }) => report.corrupt.push((path, detail)),
            Err(Error::Io { source, .. }) => report.corrupt.push((path, source.to_string())),
            Err(e) => report.corrupt.push((path, e.to_string())),
        }
    }
    let first = tiles
        .iter()
        .map(|t| &t.2)
        .find(|h| count.is_none_or(|n| h.count == n));
    let Some(first) = first else {
        if report.corrupt.is_empty() && tiles.is_empty() {
            report
                .corrupt
                .push((PathBuf::from("(no files)"), "no tiles given".into()));
        }
        report.missing = (0..count.unwrap_or(0)).collect();
        for (path, _, h) in &tiles {
            report
                .foreign
                .push((path.clone(), format!("a tile of {}", h.count)));
        }
        return Err(report);
    };
    let (count, image, job) = (first.count, first.image, first.job.clone());
    let mut seen: Vec<Option<usize>> = vec![None; count as usize];
    for (k, (path, _, h)) in tiles.iter().enumerate() {
        if (h.count, h.image, &h.job) != (count, image, &job) {
            report.foreign.push((
                path.clone(),
                format!(
                    "tile of {} for a {}x{} picture of job {}, not of {count} for {}x{} of {job}",
                    h.count, h.image.0, h.image.1, h.job, image.0, image.1
                ),
            ));
        } else if let Some(other) = seen[h.index as usize] {
            report.foreign.push((
                path.clone(),
                format!("tile {} again (also {})", h.index, tiles[other].0.display()),
            ));
        } else {
            seen[h.index as usize] = Some(k);
        }
    }
    report.missing = (0..count).filter(|i| seen[*i as usize].is_none()).collect();
    if report != Incomplete::default() {
        return Err(report);
    }
    let mut out = Canvas::new(image.0, image.1).map_err(|e| Incomplete {
        corrupt: vec![(PathBuf::from("(picture)"), e.to_string())],
        ..Default::default()
    })?;
    for k in seen.into_iter().flatten() {
        let (_, picture, h) = &tiles[k];
        // Canvas rows are bottom-up: the tile's bottom row lands at image height − (y + height).
        let bottom = image.1 - (h.region.y + h.region.height);
        out.blit(picture, h.region.x as i32, bottom as i32);
    }
    Ok(out)
}

#[cfg(test)]
mod tests;
