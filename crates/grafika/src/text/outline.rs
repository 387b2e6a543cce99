//! Outline fonts (slides 428–429): TrueType/OpenType glyph outlines read with `skrifa`,
//! flattened — quadratic and cubic Bézier segments become polylines within a flatness tolerance
//! — and filled by grafika's own scanline fill ([`EdgeTable`]) with the non-zero winding rule,
//! optionally antialiased by coverage (the fraction of 4 × 4 sample points inside).
//!
//! A default font is embedded — Go Regular (Bigelow & Holmes, BSD licence; fetched from
//! Debian's fonts-go by `fonts/make_default_font.py`) — so text works without system fonts; any
//! .ttf/.otf file can be loaded instead.

use skrifa::instance::{LocationRef, Size};
use skrifa::outline::{DrawSettings, OutlinePen};
use skrifa::raw::tables::kern::SubtableKind;
use skrifa::raw::TableProvider;
use skrifa::{FontRef, MetadataProvider};

use crate::canvas::Canvas;
use crate::color::Rgba8;
use crate::error::{Error, Result};
use crate::raster::fill::{EdgeTable, FillRule};

/// The embedded default font.
const DEFAULT_FONT: &[u8] = include_bytes!("fonts/Go-Regular.ttf");

/// The largest number of segments one Bézier curve is flattened into.
const MAX_SEGMENTS: usize = 256;

/// An outline font: the font file's bytes (checked to parse).
#[derive(Clone, Debug)]
pub struct OutlineFont {
    data: std::borrow::Cow<'static, [u8]>,
}

/// A glyph flattened at one size: closed contours in pixels (y up, the pen at the origin), and
/// the pen's advance.
#[derive(Clone, Debug, PartialEq)]
pub struct FlatGlyph {
    /// The closed polylines (each implicitly closed), non-zero winding inside.
    pub contours: Vec<Vec<(f64, f64)>>,
    /// How far the pen moves right, in pixels.
    pub advance: f64,
}

fn bad_font(detail: String) -> Error {
    Error::Invalid {
        what: "font file",
        detail,
    }
}

/// Collects a glyph's outline, flattening curves as they come.
struct Flattener {
    contours: Vec<Vec<(f64, f64)>>,
    current: Vec<(f64, f64)>,
    tolerance: f64,
}

impl Flattener {
    fn last(&self) -> (f64, f64) {
        self.current.last().copied().unwrap_or((0.0, 0.0))
    }

    fn finish(&mut self) {
        let c = std::mem::take(&mut self.current);
        if c.len() >= 3 {
            self.contours.push(c);
        }
    }

    /// How many equal parameter steps keep a curve within the tolerance, given its error
    /// constant `d` (the chord error of n steps is at most d / n²): n = ⌈√(d / tolerance)⌉.
    fn segments(&self, d: f64) -> usize {
        let n = (d / self.tolerance).sqrt().ceil();
        if n.is_finite() {
            (n as usize).clamp(1, MAX_SEGMENTS)
        } else {
            MAX_SEGMENTS
        }
    }
}

fn dist(p: (f64, f64)) -> f64 {
    p.0.hypot(p.1)
}

impl OutlinePen for Flattener {
    fn move_to(&mut self, x: f32, y: f32) {
        self.finish();
        self.current.push((x.into(), y.into()));
    }

    fn line_to(&mut self, x: f32, y: f32) {
        self.current.push((x.into(), y.into()));
    }

    fn quad_to(&mut self, cx0: f32, cy0: f32, x: f32, y: f32) {
        let p0 = self.last();
        let (p1, p2) = (
            (f64::from(cx0), f64::from(cy0)),
            (f64::from(x), f64::from(y)),
        );
        // The chord error of n segments is |p0 − 2p1 + p2| / (8 n²).
        let d = dist((p0.0 - 2.0 * p1.0 + p2.0, p0.1 - 2.0 * p1.1 + p2.1)) / 8.0;
        let n = self.segments(d);
        for k in 1..=n {
            let t = k as f64 / n as f64;
            let u = 1.0 - t;
            self.current.push((
                u * u * p0.0 + 2.0 * u * t * p1.0 + t * t * p2.0,
                u * u * p0.1 + 2.0 * u * t * p1.1 + t * t * p2.1,
            ));
        }
    }

    fn curve_to(&mut self, cx0: f32, cy0: f32, cx1: f32, cy1: f32, x: f32, y: f32) {
        let p0 = self.last();
        let p1 = (f64::from(cx0), f64::from(cy0));
        let p2 = (f64::from(cx1), f64::from(cy1));
        let p3 = (f64::from(x), f64::from(y));
        // The chord error of n segments is at most 3/4 · max |second difference| / n².
        let d1 = dist((p0.0 - 2.0 * p1.0 + p2.0, p0.1 - 2.0 * p1.1 + p2.1));
        let d2 = dist((p1.0 - 2.0 * p2.0 + p3.0, p1.1 - 2.0 * p2.1 + p3.1));
        let n = self.segments(0.75 * d1.max(d2));
        for k in 1..=n {
            let t = k as f64 / n as f64;
            let u = 1.0 - t;
            let (a, b, c, e) = (u * u * u, 3.0 * u * u * t, 3.0 * u * t * t, t * t * t);
            self.current.push((
                a * p0.0 + b * p1.0 + c * p2.0 + e * p3.0,
                a * p0.1 + b * p1.1 + c * p2.1 + e * p3.1,
            ));
        }
    }

    fn close(&mut self) {
        self.finish();
    }
}

impl OutlineFont {
    /// The embedded default font (Go Regular).
    pub fn default_font() -> OutlineFont {
        OutlineFont {
            data: std::borrow::Cow::Borrowed(DEFAULT_FONT),
        }
    }

    /// A font from a file's bytes; an error unless it is a TrueType/OpenType font with a
    /// character map and outlines.
    pub fn from_bytes(data: Vec<u8>) -> Result<OutlineFont> {
        let font = OutlineFont {
            data: std::borrow::Cow::Owned(data),
        };
        let f = font.font_ref()?;
        if f.charmap().map('a').is_none() && f.charmap().map('A').is_none() {
            return Err(bad_font(
                "the font maps neither 'a' nor 'A' to a glyph".into(),
            ));
        }
        Ok(font)
    }

    /// A font from a .ttf/.otf file.
    pub fn open(path: impl AsRef<std::path::Path>) -> Result<OutlineFont> {
        let path = path.as_ref();
        let data = std::fs::read(path).map_err(|e| bad_font(format!("{}: {e}", path.display())))?;
        OutlineFont::from_bytes(data)
    }

    fn font_ref(&self) -> Result<FontRef<'_>> {
        FontRef::new(&self.data).map_err(|e| bad_font(format!("not a TrueType/OpenType font: {e}")))
    }

    /// The font's ascent and descent (negative) at `size` pixels per em.
    pub fn vertical_metrics(&self, size: f64) -> Result<(f64, f64)> {
        let m = self
            .font_ref()?
            .metrics(Size::new(size as f32), LocationRef::default());
        Ok((m.ascent.into(), m.descent.into()))
    }

    /// The kerning between `left` and `right` at `size` pixels per em, from the font's `kern`
    /// table (its horizontal pair subtables, formats 0, 2 and 3); 0 without one. (Kerning in
    /// GPOS is not read yet.)
    pub fn kerning(&self, left: char, right: char, size: f64) -> f64 {
        let Ok(f) = self.font_ref() else {
            return 0.0;
        };
        let (Some(a), Some(b)) = (f.charmap().map(left), f.charmap().map(right)) else {
            return 0.0;
        };
        let Ok(kern) = f.kern() else {
            return 0.0;
        };
        let units: i32 = kern
            .subtables()
            .filter_map(Result::ok)
            .filter(|t| t.is_horizontal() && !t.is_cross_stream() && !t.is_variable())
            .filter_map(|t| match t.kind().ok()? {
                SubtableKind::Format0(t) => t.kerning(a, b),
                SubtableKind::Format2(t) => t.kerning(a, b),
                SubtableKind::Format3(t) => t.kerning(a, b),
                SubtableKind::Format1(_) => None,
            })
            .sum();
        let per_em = f.head().map_or(1000, |h| h.units_per_em()).max(1);
        f64::from(units) * size / f64::from(per_em)
    }

    /// The pen's advance after character `c` at `size` pixels per em (without flattening it).
    pub fn advance(&self, c: char, size: f64) -> Result<f64> {
        let f = self.font_ref()?;
        let gid = f.charmap().map(c).unwrap_or_default();
        Ok(
            f.glyph_metrics(Size::new(size as f32), LocationRef::default())
                .advance_width(gid)
                .unwrap_or(0.0)
                .into(),
        )
    }

    /// Character `c` flattened at `size` pixels per em with chord error at most `tolerance`
    /// pixels. A character the font lacks gives its .notdef glyph (glyph 0), as renderers do.
    pub fn glyph(&self, c: char, size: f64, tolerance: f64) -> Result<FlatGlyph> {
        if !(size.is_finite() && size > 0.0 && size <= 10_000.0) {
            return Err(Error::Invalid {
                what: "font size",
                detail: format!("{size} pixels: it must be in (0, 10000]"),
            });
        }
        let tolerance = if tolerance.is_finite() {
            tolerance.max(1e-3)
        } else {
            0.2
        };
        let f = self.font_ref()?;
        let gid = f.charmap().map(c).unwrap_or_default();
        let settings = DrawSettings::unhinted(Size::new(size as f32), LocationRef::default());
        let mut pen = Flattener {
            contours: Vec::new(),
            current: Vec::new(),
            tolerance,
        };
        if let Some(outline) = f.outline_glyphs().get(gid) {
            outline
                .draw(settings, &mut pen)
                .map_err(|e| bad_font(format!("glyph {c:?}: {e}")))?;
        }
        pen.finish();
        Ok(FlatGlyph {
            contours: pen.contours,
            advance: self.advance(c, size)?,
        })
    }
}

impl FlatGlyph {
    /// The contours moved by (dx, dy).
    pub fn translated(&self, dx: f64, dy: f64) -> Vec<Vec<(f64, f64)>> {
        self.contours
            .iter()
            .map(|c| c.iter().map(|&(x, y)| (x + dx, y + dy)).collect())
            .collect()
    }
}

/// Fills `contours` (pixel coordinates, y up) into `canvas` in `color` with the non-zero rule:
/// a pixel is painted when its centre is inside. With `antialias`, each pixel is blended by
/// the fraction of its 4 × 4 sample points inside.
pub fn fill_outline(
    canvas: &mut Canvas,
    contours: &[Vec<(f64, f64)>],
    color: Rgba8,
    antialias: bool,
) -> Result<()> {
    // The fill samples integer points; pixel (x, y)'s centre is (x + ½, y + ½).
    if !antialias {
        let shifted: Vec<Vec<(f64, f64)>> = contours
            .iter()
            .map(|c| c.iter().map(|&(x, y)| (x - 0.5, y - 0.5)).collect())
            .collect();
        let table = EdgeTable::new(&shifted, FillRule::NonZero)?;
        for span in table.spans_clipped(canvas.rect()) {
            for x in span.x_start..span.x_end {
                canvas.set(x, span.y, color);
            }
        }
        return Ok(());
    }
    // 4 × 4 samples per pixel at ((x + (i + ½)/4), …): the outline scaled by 4 and shifted so
    // the samples fall on integer points.
    const N: i32 = 4;
    let scaled: Vec<Vec<(f64, f64)>> = contours
        .iter()
        .map(|c| {
            c.iter()
                .map(|&(x, y)| (x * f64::from(N) - 0.5, y * f64::from(N) - 0.5))
                .collect()
        })
        .collect();
    let table = EdgeTable::new(&scaled, FillRule::NonZero)?;
    let (w, h) = (canvas.width() as i32, canvas.height() as i32);
    let mut counts = vec![0u8; (w * h) as usize];
    let clip = crate::canvas::PixelRect {
        x_min: 0,
        y_min: 0,
        x_max: w * N - 1,
        y_max: h * N - 1,
    };
    for span in table.spans_clipped(clip) {
        let row = (span.y / N) as usize * w as usize;
        for x in span.x_start..span.x_end {
            counts[row + (x / N) as usize] += 1;
        }
    }
    for (i, &n) in counts.iter().enumerate() {
        if n > 0 {
            let (x, y) = (i as i32 % w, i as i32 / w);
            canvas.blend(crate::canvas::Pixel { x, y }, color, f64::from(n) / 16.0);
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_font_has_latin_outlines() {
        let f = OutlineFont::default_font();
        let o = f.glyph('o', 100.0, 0.05).unwrap();
        // 'o' has two contours (outer and counter) winding opposite ways.
        assert_eq!(o.contours.len(), 2);
        let area = |c: &Vec<(f64, f64)>| {
            (0..c.len())
                .map(|i| {
                    let (a, b) = (c[i], c[(i + 1) % c.len()]);
                    a.0 * b.1 - b.0 * a.1
                })
                .sum::<f64>()
                / 2.0
        };
        assert!(area(&o.contours[0]) * area(&o.contours[1]) < 0.0);
        assert!(o.advance > 40.0 && o.advance < 70.0);
        let (ascent, descent) = f.vertical_metrics(100.0).unwrap();
        assert!(ascent > 80.0 && descent < -10.0);
        // Bad sizes and bad files are errors.
        assert!(f.glyph('o', f64::NAN, 0.1).is_err());
        assert!(f.glyph('o', 0.0, 0.1).is_err());
        assert!(OutlineFont::from_bytes(b"not a font".to_vec()).is_err());
        assert!(OutlineFont::from_bytes(Vec::new()).is_err());
    }
}
