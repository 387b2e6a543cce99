//! Pattern fill and rectangle writes (slides 113–122).
//!
//! A [`Pattern`] is an M × N bit matrix. Its cell (0, 0) is pinned to a point ([`Anchor`]): to
//! the screen's origin, so the pattern stays put while primitives move over it, or to a point of
//! the primitive, so it moves with the primitive (slide 115). Pattern row 0 is the bottom row,
//! as rows are on the canvas: pixel (x, y) takes bit ((x − x_a) mod M, (y − y_a) mod N)
//! (slide 116's `minta[x % M][y % N]`).
//!
//! [`PatternPaint`] paints with it: *transparent* writes the foreground only where the pattern is
//! set; *opaque* writes foreground and background. The opaque paint writes a span by copying the
//! pattern's prepared colour row over it, whole rows at a time (slide 116's faster method).
//!
//! [`Stipple`] is OpenGL's 32 × 32 polygon stipple with glPolygonStipple's byte order: 128 bytes,
//! the bottom row first, 4 bytes a row, and within a byte the most significant bit leftmost (the
//! default GL_UNPACK_LSB_FIRST = false). Window pixel (x, y) is drawn when bit (x mod 32,
//! y mod 32) is set.
//!
//! [`Bitmap`] is a 1-bit image that fills and lines can draw into (it is a [`Sink`]), and
//! [`Bitmap::blit`] writes one into another with a [`RasterOp`] — copy, and, or, xor, and-not —
//! which is how the course's brick house is assembled (slide 119).

use crate::canvas::{Canvas, Paint, Pixel, Sink, Span};
use crate::color::Rgba8;
use crate::error::{Error, Result};

/// Where a pattern's cell (0, 0) is pinned.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Anchor {
    /// At the screen origin: the pattern is fixed to the screen.
    #[default]
    Screen,
    /// At a point of the primitive (for example its bottom-left corner): the pattern moves with it.
    Point(i32, i32),
}

impl Anchor {
    fn origin(self) -> (i64, i64) {
        match self {
            Anchor::Screen => (0, 0),
            Anchor::Point(x, y) => (x.into(), y.into()),
        }
    }
}

/// An M × N bit pattern, row 0 at the bottom.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Pattern {
    width: u32,
    height: u32,
    bits: Vec<bool>,
}

impl Pattern {
    /// A pattern from its bits, bottom row first. Errors if the sizes disagree or are 0.
    pub fn new(width: u32, height: u32, bits: Vec<bool>) -> Result<Pattern> {
        if width == 0 || height == 0 || bits.len() as u64 != u64::from(width) * u64::from(height) {
            return Err(Error::Invalid {
                what: "pattern",
                detail: format!(
                    "{width}×{height} needs {} bits, got {}",
                    u64::from(width) * u64::from(height),
                    bits.len()
                ),
            });
        }
        Ok(Pattern {
            width,
            height,
            bits,
        })
    }

    /// A pattern drawn as text, top row first as it reads: `#` (or `1`, `X`) set, anything else
    /// clear. All rows must be equally long.
    pub fn from_rows(rows: &[&str]) -> Result<Pattern> {
        let width = rows.first().map_or(0, |r| r.chars().count());
        if rows.iter().any(|r| r.chars().count() != width) {
            return Err(Error::Invalid {
                what: "pattern",
                detail: "rows of different lengths".into(),
            });
        }
        let bits = rows
            .iter()
            .rev()
            .flat_map(|r| r.chars().map(|c| matches!(c, '#' | '1' | 'X' | 'x')))
            .collect();
        Pattern::new(width as u32, rows.len() as u32, bits)
    }

    /// Width M.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height N.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// Bit (i, j) of the pattern itself, i < M, j < N.
    pub fn bit(&self, i: u32, j: u32) -> bool {
        self.bits[(j * self.width + i) as usize]
    }

    /// Whether pixel (x, y) is set with the pattern pinned at `anchor`.
    #[inline]
    pub fn is_set(&self, anchor: Anchor, x: i32, y: i32) -> bool {
        let (ax, ay) = anchor.origin();
        let i = (i64::from(x) - ax).rem_euclid(self.width.into()) as u32;
        let j = (i64::from(y) - ay).rem_euclid(self.height.into()) as u32;
        self.bit(i, j)
    }

    /// The classic brick pattern (slide 114): 8 × 8, mortar set.
    pub fn bricks() -> Pattern {
        Pattern::from_rows(&[
            "########", "...#....", "...#....", "...#....", "########", ".......#", ".......#",
            ".......#",
        ])
        .expect("a valid pattern")
    }
}

/// Paints a pattern: foreground where set, background (opaque) or nothing (transparent) elsewhere.
#[derive(Clone, Debug)]
pub struct PatternPaint<'a> {
    pattern: &'a Pattern,
    anchor: Anchor,
    foreground: Rgba8,
    background: Option<Rgba8>,
    /// For the opaque paint, each pattern row's colours, twice over, so any rotation of a row
    /// is one contiguous slice.
    rows: Vec<Vec<Rgba8>>,
}

impl<'a> PatternPaint<'a> {
    /// Writes `foreground` only where the pattern is set.
    pub fn transparent(pattern: &'a Pattern, anchor: Anchor, foreground: Rgba8) -> Self {
        PatternPaint {
            pattern,
            anchor,
            foreground,
            background: None,
            rows: Vec::new(),
        }
    }

    /// Writes `foreground` where the pattern is set and `background` elsewhere.
    pub fn opaque(
        pattern: &'a Pattern,
        anchor: Anchor,
        foreground: Rgba8,
        background: Rgba8,
    ) -> Self {
        let rows = (0..pattern.height)
            .map(|j| {
                (0..2 * pattern.width)
                    .map(|i| {
                        if pattern.bit(i % pattern.width, j) {
                            foreground
                        } else {
                            background
                        }
                    })
                    .collect()
            })
            .collect();
        PatternPaint {
            pattern,
            anchor,
            foreground,
            background: Some(background),
            rows,
        }
    }
}

impl Paint for PatternPaint<'_> {
    #[inline]
    fn color_at(&self, x: i32, y: i32) -> Option<Rgba8> {
        if self.pattern.is_set(self.anchor, x, y) {
            Some(self.foreground)
        } else {
            self.background
        }
    }

    fn paint_run(&self, cells: &mut [Rgba8], x_start: i32, y: i32) {
        if self.background.is_none() {
            for (x, cell) in (x_start..).zip(cells) {
                if self.pattern.is_set(self.anchor, x, y) {
                    *cell = self.foreground;
                }
            }
            return;
        }
        // Opaque: copy the pattern row, starting at the right phase, M pixels at a time.
        let (ax, ay) = self.anchor.origin();
        let m = self.pattern.width as usize;
        let row = &self.rows[(i64::from(y) - ay).rem_euclid(self.pattern.height.into()) as usize];
        let phase = (i64::from(x_start) - ax).rem_euclid(m as i64) as usize;
        let mut chunks = cells.chunks_mut(m);
        if let Some(first) = chunks.next() {
            let n = first.len();
            first.copy_from_slice(&row[phase..phase + n]);
        }
        for chunk in chunks {
            let n = chunk.len();
            chunk.copy_from_slice(&row[phase..phase + n]);
        }
    }
}

/// OpenGL's 32 × 32 polygon stipple.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Stipple {
    /// Row j (bottom first), bit 31 − i for column i.
    rows: [u32; 32],
}

impl Stipple {
    /// The stipple from glPolygonStipple's 128 bytes (bottom row first, MSB leftmost).
    pub fn from_gl_bytes(mask: &[u8]) -> Result<Stipple> {
        if mask.len() != 128 {
            return Err(Error::Invalid {
                what: "polygon stipple",
                detail: format!("needs 128 bytes, got {}", mask.len()),
            });
        }
        let mut rows = [0u32; 32];
        for (j, row) in rows.iter_mut().enumerate() {
            *row = u32::from_be_bytes([
                mask[4 * j],
                mask[4 * j + 1],
                mask[4 * j + 2],
                mask[4 * j + 3],
            ]);
        }
        Ok(Stipple { rows })
    }

    /// The 128 bytes glGetPolygonStipple returns (the form [`Stipple::from_gl_bytes`] reads).
    pub fn to_gl_bytes(&self) -> [u8; 128] {
        let mut out = [0u8; 128];
        for (j, row) in self.rows.iter().enumerate() {
            out[4 * j..4 * j + 4].copy_from_slice(&row.to_be_bytes());
        }
        out
    }

    /// Whether window pixel (x, y) passes the stipple.
    #[inline]
    pub fn is_set(&self, x: i32, y: i32) -> bool {
        let (i, j) = (x.rem_euclid(32) as u32, y.rem_euclid(32) as usize);
        self.rows[j] >> (31 - i) & 1 == 1
    }

    /// The stipple as a 32 × 32 pattern pinned to the screen.
    pub fn to_pattern(&self) -> Pattern {
        let bits = (0..32)
            .flat_map(|j| (0..32).map(move |i| self.is_set(i, j)))
            .collect();
        Pattern::new(32, 32, bits).expect("32×32")
    }
}

/// A raster operation combining a source bit s with a destination bit d.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum RasterOp {
    /// d = s
    Copy,
    /// d = d ∧ s
    And,
    /// d = d ∨ s
    Or,
    /// d = d ⊕ s
    Xor,
    /// d = d ∧ ¬s (erase where the source is set)
    AndNot,
}

impl RasterOp {
    /// The combined bit.
    #[inline]
    pub fn apply(self, d: bool, s: bool) -> bool {
        match self {
            RasterOp::Copy => s,
            RasterOp::And => d && s,
            RasterOp::Or => d || s,
            RasterOp::Xor => d != s,
            RasterOp::AndNot => d && !s,
        }
    }
}

/// A 1-bit image, origin bottom-left.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Bitmap {
    width: u32,
    height: u32,
    bits: Vec<bool>,
}

impl Bitmap {
    /// A clear bitmap; errors on a zero or huge size.
    pub fn new(width: u32, height: u32) -> Result<Bitmap> {
        let area = u64::from(width) * u64::from(height);
        if width == 0
            || height == 0
            || area > crate::canvas::MAX_PIXELS
            || width > i32::MAX as u32
            || height > i32::MAX as u32
        {
            return Err(Error::Invalid {
                what: "bitmap size",
                detail: format!("{width}×{height}"),
            });
        }
        Ok(Bitmap {
            width,
            height,
            bits: vec![false; area as usize],
        })
    }

    /// A bitmap tiled with `pattern` pinned at `anchor`.
    pub fn tiled(width: u32, height: u32, pattern: &Pattern, anchor: Anchor) -> Result<Bitmap> {
        let mut b = Bitmap::new(width, height)?;
        for y in 0..height as i32 {
            for x in 0..width as i32 {
                b.set(x, y, pattern.is_set(anchor, x, y));
            }
        }
        Ok(b)
    }

    /// Width.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height.
    pub fn height(&self) -> u32 {
        self.height
    }

    fn index(&self, x: i32, y: i32) -> Option<usize> {
        (x >= 0 && y >= 0 && (x as u32) < self.width && (y as u32) < self.height)
            .then(|| y as usize * self.width as usize + x as usize)
    }

    /// Bit (x, y); false outside.
    pub fn get(&self, x: i32, y: i32) -> bool {
        self.index(x, y).is_some_and(|i| self.bits[i])
    }

    /// Sets bit (x, y); outside writes are dropped.
    pub fn set(&mut self, x: i32, y: i32, on: bool) {
        if let Some(i) = self.index(x, y) {
            self.bits[i] = on;
        }
    }

    /// How many bits are set.
    pub fn count(&self) -> usize {
        self.bits.iter().filter(|&&b| b).count()
    }

    /// Rectangle write: combines `src` into this bitmap with its bottom-left corner at (x, y);
    /// whatever falls outside is dropped.
    pub fn blit(&mut self, src: &Bitmap, x: i32, y: i32, op: RasterOp) {
        for sy in 0..src.height as i32 {
            for sx in 0..src.width as i32 {
                let (tx, ty) = (i64::from(x) + i64::from(sx), i64::from(y) + i64::from(sy));
                let (Ok(tx), Ok(ty)) = (i32::try_from(tx), i32::try_from(ty)) else {
                    continue;
                };
                if let Some(i) = self.index(tx, ty) {
                    self.bits[i] = op.apply(self.bits[i], src.get(sx, sy));
                }
            }
        }
    }

    /// The bitmap as a canvas: `on` where set, `off` elsewhere.
    pub fn to_canvas(&self, on: Rgba8, off: Rgba8) -> Result<Canvas> {
        let mut c = Canvas::filled(self.width, self.height, off)?;
        for y in 0..self.height as i32 {
            for x in 0..self.width as i32 {
                if self.get(x, y) {
                    c.set(x, y, on);
                }
            }
        }
        Ok(c)
    }
}

impl Sink for Bitmap {
    fn plot(&mut self, p: Pixel) {
        self.set(p.x, p.y, true);
    }

    fn span(&mut self, s: Span) {
        for x in s.x_start.max(0)..s.x_end.min(self.width as i32) {
            self.set(x, s.y, true);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::canvas::Solid;

    #[test]
    fn anchors_pin_the_pattern() {
        let p = Pattern::from_rows(&["#..", "..."]).unwrap(); // (0, 1) set: top-left
        assert!(
            p.is_set(Anchor::Screen, 0, 1)
                && p.is_set(Anchor::Screen, 3, 3)
                && p.is_set(Anchor::Screen, -3, -1)
        );
        assert!(!p.is_set(Anchor::Screen, 0, 0));
        assert!(p.is_set(Anchor::Point(5, 7), 5, 8) && !p.is_set(Anchor::Point(5, 7), 6, 8));
        assert!(Pattern::from_rows(&["##", "#"]).is_err());
        assert!(Pattern::new(0, 3, vec![]).is_err());
    }

    #[test]
    fn opaque_row_copies_equal_pixel_by_pixel_painting() {
        let p = Pattern::bricks();
        let (fg, bg) = (Rgba8::RED, Rgba8::WHITE);
        for anchor in [Anchor::Screen, Anchor::Point(3, -5), Anchor::Point(-100, 7)] {
            let paint = PatternPaint::opaque(&p, anchor, fg, bg);
            let mut fast = Canvas::new(37, 11).unwrap();
            let mut slow = fast.clone();
            for y in 0..11 {
                fast.paint_span(
                    Span {
                        y,
                        x_start: y - 3,
                        x_end: 30 + y,
                    },
                    &paint,
                );
                for x in (y - 3).max(0)..(30 + y).min(37) {
                    slow.set(x, y, paint.color_at(x, y).unwrap());
                }
            }
            assert_eq!(fast, slow);
        }
        // Transparent: the background shows through.
        let mut c = Canvas::filled(8, 8, Rgba8::BLUE).unwrap();
        c.paint_span(
            Span {
                y: 0,
                x_start: 0,
                x_end: 8,
            },
            &PatternPaint::transparent(&p, Anchor::Screen, fg),
        );
        assert_eq!(c.get(0, 0), Some(Rgba8::BLUE));
        assert_eq!(c.get(7, 0), Some(Rgba8::RED));
        c.paint_span(
            Span {
                y: 1,
                x_start: 0,
                x_end: 8,
            },
            &Solid(fg),
        );
        assert_eq!(c.get(4, 1), Some(Rgba8::RED));
    }

    #[test]
    fn stipple_bit_order_is_gl_s() {
        let mut mask = [0u8; 128];
        mask[0] = 0x80; // row 0, byte 0, MSB: pixel (0, 0)
        mask[4 * 2 + 3] = 0x01; // row 2, byte 3, LSB: pixel (31, 2)
        let s = Stipple::from_gl_bytes(&mask).unwrap();
        assert!(s.is_set(0, 0) && s.is_set(32, 64) && s.is_set(31, 2) && s.is_set(-1, -30));
        assert!(!s.is_set(1, 0) && !s.is_set(0, 1));
        assert_eq!(s.to_pattern().bits.iter().filter(|&&b| b).count(), 2);
        assert!(Stipple::from_gl_bytes(&[0; 127]).is_err());
    }

    #[test]
    fn raster_ops() {
        let table = [
            (RasterOp::Copy, [false, true, false, true]),
            (RasterOp::And, [false, false, false, true]),
            (RasterOp::Or, [false, true, true, true]),
            (RasterOp::Xor, [false, true, true, false]),
            (RasterOp::AndNot, [false, false, true, false]),
        ];
        for (op, want) in table {
            let got = [(false, false), (false, true), (true, false), (true, true)]
                .map(|(d, s)| op.apply(d, s));
            assert_eq!(got, want, "{op:?}");
        }
        let mut dst = Bitmap::new(4, 4).unwrap();
        let mut src = Bitmap::new(3, 3).unwrap();
        src.set(0, 0, true);
        src.set(2, 2, true);
        dst.blit(&src, 2, 2, RasterOp::Or);
        assert!(dst.get(2, 2) && !dst.get(4, 4) && dst.count() == 1);
        dst.blit(&src, 2, 2, RasterOp::AndNot);
        assert_eq!(dst.count(), 0);
        dst.blit(&src, i32::MAX, i32::MIN, RasterOp::Copy);
        assert_eq!(dst.count(), 0);
    }
}
