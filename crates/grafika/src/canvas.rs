//! The framebuffer and the sinks that algorithms write through.
//!
//! A [`Canvas`] is an RGBA8 colour buffer in OpenGL's convention: pixel (0, 0) is the
//! bottom-left one and y grows upwards. Every write is bounds-checked: a pixel or the part of a
//! span outside the canvas is dropped, never a panic. PNG files are written top row first (the
//! rows are flipped on write and on read).
//!
//! Algorithms do not write into the canvas: they yield [`Pixel`]s or [`Span`]s, and a [`Sink`]
//! decides what receiving one means. [`Painter`] is the sink that writes a [`Paint`] into a
//! canvas; `Vec<Pixel>` collects; tests and figures use their own.

use std::fs::File;
use std::io::{BufReader, BufWriter};
use std::path::Path;

use crate::color::Rgba8;
use crate::error::{Error, Result};

/// A pixel address: the grid point (x, y) of the course's raster model (slide 45).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Pixel {
    /// Column.
    pub x: i32,
    /// Row, counted upwards from the bottom.
    pub y: i32,
}

impl Pixel {
    /// The pixel at (x, y).
    pub const fn new(x: i32, y: i32) -> Self {
        Pixel { x, y }
    }
}

impl From<(i32, i32)> for Pixel {
    fn from((x, y): (i32, i32)) -> Self {
        Pixel { x, y }
    }
}

/// A horizontal run of pixels on row `y`, half-open: `x_start ≤ x < x_end`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Span {
    /// Row.
    pub y: i32,
    /// First pixel of the run.
    pub x_start: i32,
    /// One past the last pixel of the run.
    pub x_end: i32,
}

/// An inclusive rectangle of pixels, the region that clipped (bounded-work) drawing keeps.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct PixelRect {
    /// Leftmost column.
    pub x_min: i32,
    /// Bottom row.
    pub y_min: i32,
    /// Rightmost column (inclusive).
    pub x_max: i32,
    /// Top row (inclusive).
    pub y_max: i32,
}

impl PixelRect {
    /// The pixels of a `width` × `height` canvas, [0, width) × [0, height). `None` when the
    /// canvas is empty or larger than the pixel coordinates can address.
    pub fn of_size(width: u32, height: u32) -> Option<PixelRect> {
        if width == 0 || height == 0 || width > i32::MAX as u32 || height > i32::MAX as u32 {
            return None;
        }
        Some(PixelRect {
            x_min: 0,
            y_min: 0,
            x_max: width as i32 - 1,
            y_max: height as i32 - 1,
        })
    }

    /// Whether the pixel lies inside.
    pub fn contains(&self, p: Pixel) -> bool {
        (self.x_min..=self.x_max).contains(&p.x) && (self.y_min..=self.y_max).contains(&p.y)
    }
}

/// Receives what a scan-conversion algorithm produces.
pub trait Sink {
    /// One pixel.
    fn plot(&mut self, p: Pixel);

    /// A span; by default its pixels one by one.
    fn span(&mut self, s: Span) {
        for x in s.x_start..s.x_end {
            self.plot(Pixel::new(x, s.y));
        }
    }
}

impl Sink for Vec<Pixel> {
    fn plot(&mut self, p: Pixel) {
        self.push(p);
    }
}

/// What writing a pixel means: the colour a painted pixel gets, or `None` to leave it.
///
/// Implementations are small `Copy`-able values so that the painting loops are monomorphized
/// (no per-pixel dynamic dispatch).
pub trait Paint {
    /// The colour for pixel (x, y), or `None` to leave it unchanged.
    fn color_at(&self, x: i32, y: i32) -> Option<Rgba8>;

    /// Paints a run of row `y` whose first cell is pixel `x_start`; by default pixel by pixel.
    /// Paints override it to write whole runs at once (a solid fill, pattern rows copied).
    #[inline]
    fn paint_run(&self, cells: &mut [Rgba8], x_start: i32, y: i32) {
        for (x, cell) in (x_start..).zip(cells) {
            if let Some(c) = self.color_at(x, y) {
                *cell = c;
            }
        }
    }
}

/// One colour everywhere.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Solid(pub Rgba8);

impl Paint for Solid {
    #[inline]
    fn color_at(&self, _x: i32, _y: i32) -> Option<Rgba8> {
        Some(self.0)
    }

    #[inline]
    fn paint_run(&self, cells: &mut [Rgba8], _x_start: i32, _y: i32) {
        cells.fill(self.0);
    }
}

/// An RGBA8 colour buffer, origin bottom-left.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Canvas {
    width: u32,
    height: u32,
    /// Rows bottom first, RGBA8 each.
    pixels: Vec<Rgba8>,
}

/// Canvases larger than this many pixels are refused (a 32768 × 32768 canvas is 4 GiB).
pub const MAX_PIXELS: u64 = 1 << 30;

impl Canvas {
    /// A canvas cleared to transparent black. Both sides at least 1 and the area at most
    /// [`MAX_PIXELS`].
    pub fn new(width: u32, height: u32) -> Result<Self> {
        Self::filled(width, height, Rgba8::TRANSPARENT)
    }

    /// A canvas cleared to `color`.
    pub fn filled(width: u32, height: u32, color: Rgba8) -> Result<Self> {
        let area = u64::from(width) * u64::from(height);
        if width == 0
            || height == 0
            || area > MAX_PIXELS
            || PixelRect::of_size(width, height).is_none()
        {
            return Err(Error::Invalid {
                what: "canvas size",
                detail: format!(
                    "{width}×{height}: both sides must be ≥ 1 and the area ≤ {MAX_PIXELS} pixels"
                ),
            });
        }
        Ok(Canvas {
            width,
            height,
            pixels: vec![color; area as usize],
        })
    }

    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// The canvas's pixels as a rectangle, [0, width) × [0, height).
    pub fn rect(&self) -> PixelRect {
        PixelRect {
            x_min: 0,
            y_min: 0,
            x_max: self.width as i32 - 1,
            y_max: self.height as i32 - 1,
        }
    }

    /// Sets every pixel to `color`.
    pub fn clear(&mut self, color: Rgba8) {
        self.pixels.fill(color);
    }

    fn index(&self, x: i32, y: i32) -> Option<usize> {
        if x < 0 || y < 0 || x as u32 >= self.width || y as u32 >= self.height {
            return None;
        }
        Some(y as usize * self.width as usize + x as usize)
    }

    /// The pixel at (x, y), or `None` outside the canvas.
    pub fn get(&self, x: i32, y: i32) -> Option<Rgba8> {
        self.index(x, y).map(|i| self.pixels[i])
    }

    /// Writes one pixel; outside the canvas the write is dropped.
    #[inline]
    pub fn set(&mut self, x: i32, y: i32, color: Rgba8) {
        if let Some(i) = self.index(x, y) {
            self.pixels[i] = color;
        }
    }

    /// Writes `paint` over the half-open span, clipped to the canvas.
    pub fn paint_span<P: Paint>(&mut self, s: Span, paint: &P) {
        if s.y < 0 || s.y as u32 >= self.height {
            return;
        }
        let x_start = s.x_start.max(0);
        let x_end = i64::from(s.x_end).min(i64::from(self.width)) as i32;
        if x_start >= x_end {
            return;
        }
        let row = s.y as usize * self.width as usize;
        paint.paint_run(
            &mut self.pixels[row + x_start as usize..row + x_end as usize],
            x_start,
            s.y,
        );
    }

    /// Writes `paint` at one pixel, if it lies on the canvas.
    #[inline]
    pub fn paint_pixel<P: Paint>(&mut self, p: Pixel, paint: &P) {
        if let Some(i) = self.index(p.x, p.y) {
            if let Some(c) = paint.color_at(p.x, p.y) {
                self.pixels[i] = c;
            }
        }
    }

    /// Blends `color` over pixel `p` with weight `coverage` × its alpha (0..1, clamped):
    /// result = color·α + old·(1 − α), rounded to nearest. Outside the canvas nothing happens.
    pub fn blend(&mut self, p: Pixel, color: Rgba8, coverage: f64) {
        if let Some(i) = self.index(p.x, p.y) {
            let alpha = coverage.clamp(0.0, 1.0) * f64::from(color.a) / 255.0;
            let old = self.pixels[i];
            let mix =
                |s: u8, d: u8| (f64::from(s) * alpha + f64::from(d) * (1.0 - alpha) + 0.5) as u8;
            let a = (alpha * 255.0 + f64::from(old.a) * (1.0 - alpha) + 0.5) as u8;
            self.pixels[i] = Rgba8::new(
                mix(color.r, old.r),
                mix(color.g, old.g),
                mix(color.b, old.b),
                a,
            );
        }
    }

    /// Paints every pixel an algorithm yields.
    pub fn plot_all<I: IntoIterator<Item = Pixel>, P: Paint>(&mut self, pixels: I, paint: &P) {
        for p in pixels {
            self.paint_pixel(p, paint);
        }
    }

    /// Paints every span an algorithm yields.
    pub fn fill_spans<I: IntoIterator<Item = Span>, P: Paint>(&mut self, spans: I, paint: &P) {
        for s in spans {
            self.paint_span(s, paint);
        }
    }

    /// A sink that paints into this canvas.
    pub fn painter<P: Paint>(&mut self, paint: P) -> Painter<'_, P> {
        Painter {
            canvas: self,
            paint,
        }
    }

    /// Copies `src` with its bottom-left corner at (x, y); whatever falls outside is dropped.
    pub fn blit(&mut self, src: &Canvas, x: i32, y: i32) {
        for sy in 0..src.height as i32 {
            let ty = i64::from(y) + i64::from(sy);
            if ty < 0 || ty >= i64::from(self.height) {
                continue;
            }
            let x_start = i64::from(x).max(0);
            let x_end = (i64::from(x) + i64::from(src.width)).min(i64::from(self.width));
            if x_start >= x_end {
                continue;
            }
            let src_row = sy as usize * src.width as usize;
            let src_x = (x_start - i64::from(x)) as usize;
            let dst_row = ty as usize * self.width as usize;
            let n = (x_end - x_start) as usize;
            self.pixels[dst_row + x_start as usize..dst_row + x_start as usize + n]
                .copy_from_slice(&src.pixels[src_row + src_x..src_row + src_x + n]);
        }
    }

    /// The canvas magnified `k` times, each pixel a k × k block (nearest neighbour).
    pub fn magnified(&self, k: u32) -> Result<Canvas> {
        let (w, h) = (
            u64::from(self.width) * u64::from(k),
            u64::from(self.height) * u64::from(k),
        );
        if k == 0 || w > u64::from(u32::MAX) || h > u64::from(u32::MAX) {
            return Err(Error::Invalid {
                what: "magnification",
                detail: format!("{k}× of {}×{}", self.width, self.height),
            });
        }
        let mut out = Canvas::new(w as u32, h as u32)?;
        for (i, c) in out.pixels.iter_mut().enumerate() {
            let (x, y) = (i % w as usize, i / w as usize);
            *c = self.pixels[(y / k as usize) * self.width as usize + x / k as usize];
        }
        Ok(out)
    }

    /// The pixels, rows bottom first.
    pub fn pixels(&self) -> &[Rgba8] {
        &self.pixels
    }

    /// The pixels, rows bottom first, for writers that address rows themselves (the 3D
    /// pipeline's fragment stage).
    pub fn pixels_mut(&mut self) -> &mut [Rgba8] {
        &mut self.pixels
    }

    /// Sets every pixel's alpha to 255 (a window without an alpha channel shows this).
    pub fn make_opaque(&mut self) {
        for p in &mut self.pixels {
            p.a = 255;
        }
    }

    /// The pixels as RGBA bytes, rows top first (the order of image files).
    pub fn to_rgba_top_down(&self) -> Vec<u8> {
        let w = self.width as usize;
        let mut out = Vec::with_capacity(self.pixels.len() * 4);
        for row in self.pixels.chunks_exact(w).rev() {
            out.extend(row.iter().flat_map(|c| c.to_array()));
        }
        out
    }

    /// Writes the canvas as an 8-bit RGBA PNG, top row first.
    pub fn write_png(&self, path: impl AsRef<Path>) -> Result<()> {
        let path = path.as_ref();
        let file = File::create(path).map_err(|source| Error::Io {
            path: path.to_path_buf(),
            source,
        })?;
        self.encode_png(BufWriter::new(file), path, &[])
    }

    /// Writes the canvas as [`Canvas::write_png`] does, with `text` as tEXt chunks (keyword,
    /// text; Latin-1, keywords of 1 to 79 bytes) before the image data.
    pub fn write_png_with_text(&self, path: impl AsRef<Path>, text: &[(&str, &str)]) -> Result<()> {
        let path = path.as_ref();
        let file = File::create(path).map_err(|source| Error::Io {
            path: path.to_path_buf(),
            source,
        })?;
        self.encode_png(BufWriter::new(file), path, text)
    }

    /// The canvas as the bytes of an 8-bit RGBA PNG file, top row first.
    pub fn to_png(&self) -> Result<Vec<u8>> {
        let mut out = Vec::new();
        self.encode_png(&mut out, Path::new("(memory)"), &[])?;
        Ok(out)
    }

    /// Encodes the canvas as PNG into `w` with `text` chunks; errors name `path`.
    fn encode_png(&self, w: impl std::io::Write, path: &Path, text: &[(&str, &str)]) -> Result<()> {
        let png_err = |e: png::EncodingError| Error::Png {
            path: path.to_path_buf(),
            detail: e.to_string(),
        };
        let mut encoder = png::Encoder::new(w, self.width, self.height);
        for (keyword, value) in text {
            encoder
                .add_text_chunk(keyword.to_string(), value.to_string())
                .map_err(png_err)?;
        }
        encoder.set_color(png::ColorType::Rgba);
        encoder.set_depth(png::BitDepth::Eight);
        // fdeflate's fast mode: several times quicker than the default for files a little
        // larger (rendered pictures, written once per frame or render).
        encoder.set_compression(png::Compression::Fast);
        let mut writer = encoder.write_header().map_err(png_err)?;
        writer
            .write_image_data(&self.to_rgba_top_down())
            .map_err(png_err)?;
        writer.finish().map_err(png_err)
    }

    /// Reads a PNG (any bit depth and colour type the `png` crate expands to 8-bit grey, grey
    /// with alpha, RGB or RGBA) into a canvas.
    pub fn read_png(path: impl AsRef<Path>) -> Result<Canvas> {
        Canvas::read_png_with_text(path).map(|(canvas, _)| canvas)
    }

    /// Reads a PNG as [`Canvas::read_png`] does, and its tEXt chunks (keyword, text) that come
    /// before the image data.
    pub fn read_png_with_text(path: impl AsRef<Path>) -> Result<(Canvas, Vec<(String, String)>)> {
        let path = path.as_ref();
        let png_err = |detail: String| Error::Png {
            path: path.to_path_buf(),
            detail,
        };
        let file = File::open(path).map_err(|source| Error::Io {
            path: path.to_path_buf(),
            source,
        })?;
        let mut decoder = png::Decoder::new(BufReader::new(file));
        decoder.set_transformations(png::Transformations::normalize_to_color8());
        let mut reader = decoder.read_info().map_err(|e| png_err(e.to_string()))?;
        let (width, height) = (reader.info().width, reader.info().height);
        if u64::from(width) * u64::from(height) > MAX_PIXELS {
            return Err(png_err(format!(
                "{width}×{height} is larger than {MAX_PIXELS} pixels"
            )));
        }
        let size = reader
            .output_buffer_size()
            .ok_or_else(|| png_err("image too large".into()))?;
        let mut buf = vec![0; size];
        let frame = reader
            .next_frame(&mut buf)
            .map_err(|e| png_err(e.to_string()))?;
        let channels = match frame.color_type {
            png::ColorType::Grayscale => 1,
            png::ColorType::GrayscaleAlpha => 2,
            png::ColorType::Rgb => 3,
            png::ColorType::Rgba => 4,
            png::ColorType::Indexed => return Err(png_err("palette was not expanded".into())),
        };
        let mut canvas = Canvas::new(width, height)?;
        let stride = frame.line_size;
        for (row, line) in buf.chunks(stride).take(height as usize).enumerate() {
            let y = height as usize - 1 - row;
            for (x, px) in line.chunks_exact(channels).take(width as usize).enumerate() {
                let c = match channels {
                    1 => Rgba8::rgb(px[0], px[0], px[0]),
                    2 => Rgba8::new(px[0], px[0], px[0], px[1]),
                    3 => Rgba8::rgb(px[0], px[1], px[2]),
                    _ => Rgba8::new(px[0], px[1], px[2], px[3]),
                };
                canvas.pixels[y * width as usize + x] = c;
            }
        }
        let text = reader
            .info()
            .uncompressed_latin1_text
            .iter()
            .map(|t| (t.keyword.clone(), t.text.clone()))
            .collect();
        Ok((canvas, text))
    }

    /// The `width` × `height` part whose top-left pixel is (`x`, `y`) counted from the top-left
    /// corner (as in a PNG file). Errors when it is empty or reaches outside.
    pub fn region(&self, x: u32, y: u32, width: u32, height: u32) -> Result<Canvas> {
        let fits = |at: u32, len: u32, size: u32| at.checked_add(len).is_some_and(|e| e <= size);
        if width == 0 || height == 0 || !fits(x, width, self.width) || !fits(y, height, self.height)
        {
            return Err(Error::Invalid {
                what: "canvas region",
                detail: format!(
                    "{width}×{height} at ({x}, {y}) of a {}×{} canvas",
                    self.width, self.height
                ),
            });
        }
        let mut out = Canvas::new(width, height)?;
        let w = self.width as usize;
        for row in 0..height {
            // Bottom-up rows: the region's bottom row is the picture's row y + height − 1.
            let from = (self.height - 1 - (y + row)) as usize * w + x as usize;
            let to = (height - 1 - row) as usize * width as usize;
            out.pixels[to..to + width as usize]
                .copy_from_slice(&self.pixels[from..from + width as usize]);
        }
        Ok(out)
    }
}

/// A [`Sink`] that paints into a canvas.
pub struct Painter<'a, P> {
    canvas: &'a mut Canvas,
    paint: P,
}

impl<P: Paint> Sink for Painter<'_, P> {
    #[inline]
    fn plot(&mut self, p: Pixel) {
        self.canvas.paint_pixel(p, &self.paint);
    }

    fn span(&mut self, s: Span) {
        self.canvas.paint_span(s, &self.paint);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_outside_are_dropped() {
        let mut c = Canvas::new(4, 3).unwrap();
        c.set(-1, 0, Rgba8::RED);
        c.set(4, 0, Rgba8::RED);
        c.set(0, 3, Rgba8::RED);
        c.set(i32::MIN, i32::MAX, Rgba8::RED);
        assert!(c.pixels().iter().all(|&p| p == Rgba8::TRANSPARENT));
        c.paint_span(
            Span {
                y: 1,
                x_start: i32::MIN,
                x_end: i32::MAX,
            },
            &Solid(Rgba8::RED),
        );
        assert_eq!(c.pixels().iter().filter(|&&p| p == Rgba8::RED).count(), 4);
        c.paint_span(
            Span {
                y: 2,
                x_start: 3,
                x_end: 1,
            },
            &Solid(Rgba8::BLUE),
        );
        assert_eq!(c.get(2, 2), Some(Rgba8::TRANSPARENT));
    }

    #[test]
    fn blit_clips_and_magnify_repeats() {
        let mut src = Canvas::filled(2, 2, Rgba8::RED).unwrap();
        src.set(1, 1, Rgba8::BLUE);
        let mut dst = Canvas::filled(3, 3, Rgba8::WHITE).unwrap();
        dst.blit(&src, 2, 2); // only src (0, 0) lands, at (2, 2)
        dst.blit(&src, -5, i32::MAX);
        assert_eq!(dst.get(2, 2), Some(Rgba8::RED));
        assert_eq!(
            dst.pixels().iter().filter(|&&c| c == Rgba8::WHITE).count(),
            8
        );
        let big = src.magnified(3).unwrap();
        assert_eq!((big.width(), big.height()), (6, 6));
        assert_eq!(big.get(5, 5), Some(Rgba8::BLUE));
        assert_eq!(big.get(2, 2), Some(Rgba8::RED));
        assert!(src.magnified(0).is_err());
    }

    #[test]
    fn bad_sizes_are_errors() {
        assert!(Canvas::new(0, 5).is_err());
        assert!(Canvas::new(1 << 16, 1 << 16).is_err());
    }

    #[test]
    fn png_round_trip_keeps_orientation() {
        let mut c = Canvas::filled(3, 2, Rgba8::WHITE).unwrap();
        c.set(0, 0, Rgba8::RED); // bottom-left
        c.set(2, 1, Rgba8::new(1, 2, 3, 4)); // top-right
        let dir = std::env::temp_dir().join(format!("grafika-canvas-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("rt.png");
        c.write_png(&path).unwrap();
        let back = Canvas::read_png(&path).unwrap();
        assert_eq!(back, c);
        // The file's first row is the canvas's top row.
        let top_down = c.to_rgba_top_down();
        assert_eq!(&top_down[8..12], &[1, 2, 3, 4]);
        assert_eq!(&top_down[12..16], &[255, 0, 0, 255]);
        std::fs::write(dir.join("bad.png"), b"not a png").unwrap();
        assert!(Canvas::read_png(dir.join("bad.png")).is_err());
        assert!(Canvas::read_png(dir.join("missing.png")).is_err());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
