//! The raster position and pixel rectangles (OpenGL 1.5 §2.13, §3.6–3.7, §4.3): glRasterPos,
//! glBitmap, glDrawPixels with glPixelZoom, glReadPixels, glPixelStore's row alignment. Their
//! fragments go through the same per-fragment operations as primitives'
//! ([`crate::pipeline::draw_fragments`]).

use crate::gl::consts as gl;
use crate::gl::{Context, Op, RasterPos};
use crate::math::vec4;

/// glRasterPos.
pub(super) fn raster_pos(c: &mut Context, x: f64, y: f64, z: f64, w: f64) {
    c.set_raster_pos(x, y, z, w);
}

/// glBitmap.
#[allow(clippy::too_many_arguments)]
pub(super) fn bitmap(
    c: &mut Context,
    width: i32,
    height: i32,
    xorig: f32,
    yorig: f32,
    xmove: f32,
    ymove: f32,
    bits: Vec<u8>,
) {
    c.draw_bitmap(width, height, (xorig, yorig), (xmove, ymove), &bits);
}

/// glDrawPixels.
pub(super) fn draw_pixels(
    c: &mut Context,
    width: i32,
    height: i32,
    format: u32,
    kind: u32,
    data: Vec<u8>,
) {
    c.draw_pixel_rect(width, height, format, kind, &data);
}

/// glCopyPixels.
pub(super) fn copy_pixels(c: &mut Context, x: i32, y: i32, width: i32, height: i32, kind: u32) {
    c.copy_pixel_rect(x, y, width, height, kind);
}

/// glPixelZoom: non-finite factors are ignored.
pub(super) fn pixel_zoom(c: &mut Context, x: f32, y: f32) {
    if x.is_finite() && y.is_finite() {
        c.zoom = (x, y);
    }
}

/// glPixelStore.
pub(super) fn pixel_store(c: &mut Context, pname: u32, param: i32) {
    c.set_pixel_store(pname, param);
}

/// Repacks glBitmap's and glDrawPixels' data from GL_UNPACK_ALIGNMENT rows to tight rows.
pub(super) fn unpack_rows(c: &Context, op: &mut Op) {
    let a = c.unpack_alignment;
    match op {
        Op::Bitmap {
            width,
            height,
            bits,
            ..
        } if *width > 0 && *height > 0 => {
            let row = (*width as usize).div_ceil(8);
            *bits = repack(bits, row, *height as usize, a);
        }
        Op::DrawPixels {
            width,
            height,
            format,
            data,
            ..
        } if *width > 0 && *height > 0 => {
            if let Some(bpp) = format_bytes(*format) {
                *data = repack(data, *width as usize * bpp, *height as usize, a);
            }
        }
        _ => {}
    }
}

/// Bytes per row of `width` elements of `bytes_per_element`, padded to `alignment`.
fn row_bytes(width: usize, bytes_per_element: usize, alignment: usize) -> usize {
    (width * bytes_per_element).div_ceil(alignment) * alignment
}

/// Bytes per pixel of a GL_UNSIGNED_BYTE format this implementation reads and writes.
fn format_bytes(format: u32) -> Option<usize> {
    match format {
        gl::RGB => Some(3),
        gl::RGBA => Some(4),
        gl::LUMINANCE => Some(1),
        _ => None,
    }
}

/// The largest rectangle glReadPixels and glCopyPixels will buffer (2²⁶ pixels, 256 MiB of
/// RGBA); beyond it they set GL_OUT_OF_MEMORY instead of trying.
const MAX_RECT_PIXELS: usize = 1 << 26;

/// Mesa's tolerance for a raster position a rounding error below a pixel edge.
const EDGE_EPSILON: f64 = 1e-4;

/// The pixels in [0, size) whose centres lie in (a, b] (or (b, a] when b < a): the columns
/// or rows of the window one zoomed pixel covers (so a huge zoom costs only the window). The
/// specification's half-open [a, b) would give a centre exactly on a boundary to the upper
/// pixel; llvmpipe gives it to the lower one (rounding boundaries half up), and so does this.
fn covered(a: f64, b: f64, size: i32) -> std::ops::Range<i32> {
    let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
    let clamp = |v: f64| v.clamp(0.0, f64::from(size)) as i32;
    clamp((lo + 0.5).floor())..clamp((hi + 0.5).floor())
}

/// `data` with rows of `row` bytes padded to `alignment` repacked without padding; empty when
/// it is too short for `rows` rows.
fn repack(data: &[u8], row: usize, rows: usize, alignment: usize) -> Vec<u8> {
    let stride = row_bytes(row, 1, alignment);
    if rows == 0 || row == 0 {
        return Vec::new();
    }
    if data.len() < stride * (rows - 1) + row {
        return Vec::new();
    }
    if stride == row {
        return data[..row * rows].to_vec();
    }
    (0..rows)
        .flat_map(|j| &data[j * stride..j * stride + row])
        .copied()
        .collect()
}

impl Context {
    /// How many bytes a client image of `width` × `height` pixels in `format` and `kind`
    /// occupies under the current GL_UNPACK_ALIGNMENT (`pack`: GL_PACK_ALIGNMENT), as glDrawPixels
    /// reads it and glReadPixels writes it; `None` for a format, type or size the calls reject.
    /// The C ABI uses it to know how far a pointer may be read.
    pub fn image_bytes(
        &self,
        width: i32,
        height: i32,
        format: u32,
        kind: u32,
        pack: bool,
    ) -> Option<usize> {
        let bpp = format_bytes(format).filter(|_| kind == gl::UNSIGNED_BYTE)?;
        let (w, h) = (usize::try_from(width).ok()?, usize::try_from(height).ok()?);
        let a = if pack {
            self.pack_alignment
        } else {
            self.unpack_alignment
        };
        row_bytes(w, bpp, a).checked_mul(h)
    }

    /// How many bytes glBitmap reads for a `width` × `height` bitmap under the current
    /// GL_UNPACK_ALIGNMENT; `None` for a negative size.
    pub fn bitmap_bytes(&self, width: i32, height: i32) -> Option<usize> {
        let (w, h) = (usize::try_from(width).ok()?, usize::try_from(height).ok()?);
        row_bytes(w.div_ceil(8), 1, self.unpack_alignment).checked_mul(h)
    }

    /// The fog factor at the raster distance and the fog colour, when fog is on.
    fn raster_fog(&self, rp: &RasterPos) -> Option<(f32, [f32; 4])> {
        self.caps
            .fog
            .then(|| (self.fog.factor(rp.distance as f32), self.fog.color))
    }

    /// glRasterPos: transformed as a vertex; outside the clip volume the position is invalid.
    /// The raster colour is the current colour, lit when lighting is on.
    fn set_raster_pos(&mut self, x: f64, y: f64, z: f64, w: f64) {
        let st = self.pipeline_state();
        let p = vec4(x, y, z, w);
        let color = crate::pipeline::raster_color(&st, p, self.normal, self.color);
        self.raster =
            crate::pipeline::raster_position(&st, p).map(|(x, y, z, distance)| RasterPos {
                x,
                y,
                z,
                color,
                distance,
            });
    }

    /// glBitmap: a fragment in the raster colour for every set bit, the bitmap's lower left at
    /// the raster position less the origin; then the raster position moves.
    fn draw_bitmap(
        &mut self,
        width: i32,
        height: i32,
        origin: (f32, f32),
        moves: (f32, f32),
        bits: &[u8],
    ) {
        if width < 0 || height < 0 {
            return self.set_error(gl::INVALID_VALUE);
        }
        let (w, h) = (width as usize, height as usize);
        // Rows arrive tightly packed (`Context::call` unpacked them).
        let stride = w.div_ceil(8);
        if w > 0 && h > 0 && bits.len() < stride * h {
            return self.set_error(gl::INVALID_VALUE);
        }
        let Some(rp) = self.raster else {
            return;
        };
        let x0 = (rp.x - f64::from(origin.0) + EDGE_EPSILON).floor() as i32;
        let y0 = (rp.y - f64::from(origin.1) + EDGE_EPSILON).floor() as i32;
        let st = self.pipeline_state();
        let fog = self.raster_fog(&rp);
        let color = fogged(fog, rp.color);
        let fragments = (0..h).flat_map(|j| {
            (0..w).filter_map(move |i| {
                let byte = bits[j * stride + i / 8];
                (byte & (0x80 >> (i % 8)) != 0).then(|| {
                    (
                        x0.saturating_add(i as i32),
                        y0.saturating_add(j as i32),
                        rp.z as f32,
                        color,
                    )
                })
            })
        });
        crate::pipeline::draw_fragments(&mut self.fb, &st, fragments);
        if let Some(r) = self.raster.as_mut() {
            r.x += f64::from(moves.0);
            r.y += f64::from(moves.1);
        }
    }

    /// glDrawPixels for GL_UNSIGNED_BYTE data: pixel (i, j) becomes the fragments whose centres
    /// lie in its zoomed rectangle from the raster position, at the raster depth.
    fn draw_pixel_rect(&mut self, width: i32, height: i32, format: u32, kind: u32, data: &[u8]) {
        if width < 0 || height < 0 {
            return self.set_error(gl::INVALID_VALUE);
        }
        let Some(bpp) = format_bytes(format) else {
            return self.set_error(gl::INVALID_ENUM);
        };
        if kind != gl::UNSIGNED_BYTE {
            return self.set_error(gl::INVALID_ENUM);
        }
        let (w, h) = (width as usize, height as usize);
        let stride = w * bpp; // tightly packed by `Context::call`
        if w > 0 && h > 0 && data.len() < stride * h {
            return self.set_error(gl::INVALID_VALUE);
        }
        let Some(rp) = self.raster else {
            return;
        };
        let (zx, zy) = (f64::from(self.zoom.0), f64::from(self.zoom.1));
        let st = self.pipeline_state();
        let (fw, fh) = (self.width, self.height);
        let fog = self.raster_fog(&rp);
        let pixel = move |i: usize, j: usize| {
            let p = &data[j * stride + i * bpp..][..bpp];
            let c = |v: u8| f32::from(v) / 255.0;
            let color = match bpp {
                1 => [c(p[0]), c(p[0]), c(p[0]), 1.0],
                3 => [c(p[0]), c(p[1]), c(p[2]), 1.0],
                _ => [c(p[0]), c(p[1]), c(p[2]), c(p[3])],
            };
            fogged(fog, color)
        };
        let fragments = (0..h).flat_map(move |j| {
            let rows = covered(rp.y + zy * j as f64, rp.y + zy * (j + 1) as f64, fh);
            (0..w).flat_map(move |i| {
                let color = pixel(i, j);
                let cols = covered(rp.x + zx * i as f64, rp.x + zx * (i + 1) as f64, fw);
                rows.clone()
                    .flat_map(move |y| cols.clone().map(move |x| (x, y, rp.z as f32, color)))
            })
        });
        crate::pipeline::draw_fragments(&mut self.fb, &st, fragments);
    }

    /// glCopyPixels for GL_COLOR: the rectangle as it is now, drawn as glDrawPixels would.
    fn copy_pixel_rect(&mut self, x: i32, y: i32, width: i32, height: i32, kind: u32) {
        if kind != gl::COLOR {
            return self.set_error(gl::INVALID_ENUM);
        }
        if width < 0 || height < 0 {
            return self.set_error(gl::INVALID_VALUE);
        }
        if self.raster.is_none() {
            return;
        }
        let (w, h) = (width as usize, height as usize);
        if w.saturating_mul(h) > MAX_RECT_PIXELS {
            return self.set_error(gl::OUT_OF_MEMORY);
        }
        let data = self.read_rect(x, y, w, h, 4, w * 4);
        self.draw_pixel_rect(width, height, gl::RGBA, gl::UNSIGNED_BYTE, &data);
    }

    /// glPixelStorei for the row alignments.
    fn set_pixel_store(&mut self, pname: u32, param: i32) {
        let slot = match pname {
            gl::UNPACK_ALIGNMENT => &mut self.unpack_alignment,
            gl::PACK_ALIGNMENT => &mut self.pack_alignment,
            _ => return self.set_error(gl::INVALID_ENUM),
        };
        match param {
            1 | 2 | 4 | 8 => *slot = param as usize,
            _ => self.set_error(gl::INVALID_VALUE),
        }
    }

    /// glReadPixels(x, y, width, height, format, GL_UNSIGNED_BYTE): the colour buffer's
    /// rectangle, rows bottom first, each padded to GL_PACK_ALIGNMENT; pixels outside the
    /// window read as zero. `None` (and the error flag) for bad arguments or inside
    /// glBegin/glEnd.
    pub fn read_pixels(
        &mut self,
        x: i32,
        y: i32,
        width: i32,
        height: i32,
        format: u32,
        kind: u32,
    ) -> Option<Vec<u8>> {
        if self.begin.is_some() {
            self.set_error(gl::INVALID_OPERATION);
            return None;
        }
        if width < 0 || height < 0 {
            self.set_error(gl::INVALID_VALUE);
            return None;
        }
        let (Some(bpp), true) = (format_bytes(format), kind == gl::UNSIGNED_BYTE) else {
            self.set_error(gl::INVALID_ENUM);
            return None;
        };
        let (w, h) = (width as usize, height as usize);
        let stride = row_bytes(w, bpp, self.pack_alignment);
        if stride.saturating_mul(h) > 4 * MAX_RECT_PIXELS {
            self.set_error(gl::OUT_OF_MEMORY);
            return None;
        }
        let out = self.read_rect(x, y, w, h, bpp, stride);
        Some(out)
    }

    /// The colour buffer's `w` × `h` rectangle at (x, y) as `bpp`-byte pixels (1: luminance,
    /// 3: RGB, 4: RGBA), rows `stride` bytes apart, bottom first; zeros outside the window.
    fn read_rect(&self, x: i32, y: i32, w: usize, h: usize, bpp: usize, stride: usize) -> Vec<u8> {
        let mut out = vec![0u8; stride * h];
        for j in 0..h {
            for i in 0..w {
                let at = (x.saturating_add(i as i32), y.saturating_add(j as i32));
                let Some(p) = self.fb.color.get(at.0, at.1) else {
                    continue;
                };
                let dst = &mut out[j * stride + i * bpp..][..bpp];
                match bpp {
                    1 => {
                        // Luminance is R + G + B, clamped (§4.3.2).
                        let l = u32::from(p.r) + u32::from(p.g) + u32::from(p.b);
                        dst[0] = l.min(255) as u8;
                    }
                    3 => dst.copy_from_slice(&[p.r, p.g, p.b]),
                    _ => dst.copy_from_slice(&[p.r, p.g, p.b, p.a]),
                }
            }
        }
        out
    }
}

/// `color` mixed with the fog colour by the fog factor when fog is on (OpenGL 1.5 §3.10: the
/// fragments of glBitmap and glDrawPixels take the raster position's fog coordinate, so the
/// factor is computed once per call, by [`Context::raster_fog`]).
fn fogged(fog: Option<(f32, [f32; 4])>, color: [f32; 4]) -> [f32; 4] {
    match fog {
        Some((f, fog_color)) => crate::pipeline::Fog::mix(color, fog_color, f),
        None => color,
    }
}
