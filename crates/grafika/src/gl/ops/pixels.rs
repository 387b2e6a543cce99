//! The raster position and pixel rectangles (OpenGL 1.5 §2.13, §3.6–3.7, §4.3): glRasterPos,
//! glBitmap, glDrawPixels with glPixelZoom, glReadPixels, glPixelStore's row alignment. Their
//! fragments go through the same per-fragment operations as primitives'
//! ([`crate::pipeline::draw_fragments`]).

use crate::gl::consts as gl;
use crate::gl::{Context, Op, RasterPos};
use crate::math::vec4;
use crate::pixels::{Layout, Store};

mod read;

/// glRasterPos.
pub(super) fn raster_pos(c: &mut Context, x: f64, y: f64, z: f64, w: f64) {
    c.set_raster_pos(x, y, z, w);
    // In selection mode a valid raster position is a hit.
    c.selecting_raster();
}

/// glWindowPos (GL_ARB_window_pos, OpenGL 1.4 §2.13): (x, y) as they are, z clamped to [0, 1]
/// and mapped into the depth range; the raster colour and texture coordinates are the current
/// ones, unlit and untransformed; the raster distance 0 (no fog coordinate).
pub(super) fn window_pos(c: &mut Context, x: f64, y: f64, z: f64) {
    let (near, far) = c.depth_range;
    let depth = if z.is_nan() || z <= 0.0 {
        near
    } else if z >= 1.0 {
        far
    } else {
        near + z * (far - near)
    };
    c.raster = Some(RasterPos {
        x,
        y,
        z: depth,
        color: c.color,
        tex: std::array::from_fn(|u| c.tex.units[u].current),
        distance: 0.0,
    });
    c.selecting_raster();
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
    if c.render_mode == gl::SELECT || c.feedback_raster(gl::DRAW_PIXEL_TOKEN) {
        return; // selection and feedback draw nothing
    }
    c.draw_pixel_rect(width, height, format, kind, &data);
}

/// glCopyPixels.
pub(super) fn copy_pixels(c: &mut Context, x: i32, y: i32, width: i32, height: i32, kind: u32) {
    if c.render_mode == gl::SELECT || c.feedback_raster(gl::COPY_PIXEL_TOKEN) {
        return; // selection and feedback draw nothing
    }
    c.copy_pixel_rect(x, y, width, height, kind);
}

/// glPixelTransfer(pname, param).
pub(super) fn pixel_transfer(c: &mut Context, pname: u32, param: f64) {
    let t = &mut c.transfer;
    let v = if param.is_nan() { 0.0 } else { param };
    match pname {
        gl::MAP_COLOR => t.map_color = v != 0.0,
        gl::MAP_STENCIL => t.map_stencil = v != 0.0,
        gl::INDEX_SHIFT => t.index_shift = v.round() as i32,
        gl::INDEX_OFFSET => t.index_offset = v.round() as i32,
        gl::RED_SCALE => t.scale[0] = v,
        gl::GREEN_SCALE => t.scale[1] = v,
        gl::BLUE_SCALE => t.scale[2] = v,
        gl::ALPHA_SCALE => t.scale[3] = v,
        gl::RED_BIAS => t.bias[0] = v,
        gl::GREEN_BIAS => t.bias[1] = v,
        gl::BLUE_BIAS => t.bias[2] = v,
        gl::ALPHA_BIAS => t.bias[3] = v,
        gl::DEPTH_SCALE => t.depth.0 = v,
        gl::DEPTH_BIAS => t.depth.1 = v,
        _ => c.set_error(gl::INVALID_ENUM),
    }
}

/// glPixelMap(map, values).
pub(super) fn pixel_map(c: &mut Context, map: u32, values: Vec<f64>) {
    if let Err(e) = c.transfer.set_map(map, &values) {
        c.set_error(e);
    }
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

/// Unpacks glBitmap's and glDrawPixels' data under glPixelStore's GL_UNPACK_* settings when
/// the call is made ([`crate::pixels`]): a bitmap into tight rows, most significant bit first;
/// an image into tight groups of floats — (GL_RGBA, GL_FLOAT) for the colour formats, or its
/// own format in GL_FLOAT (depth), GL_UNSIGNED_INT (stencil and colour indices). A display
/// list then keeps the image as it was read. Data too short or arguments refused are left as
/// they are, for the call to report.
pub(super) fn unpack_rows(c: &Context, op: &mut Op) {
    match op {
        Op::Bitmap {
            width,
            height,
            bits,
            ..
        } if *width > 0 && *height > 0 => {
            let Ok(layout) = Layout::new(c.unpack, *width, *height, 1, gl::COLOR_INDEX, gl::BITMAP)
            else {
                return;
            };
            let Some(groups) = layout.unpack(bits) else {
                *bits = Vec::new();
                return;
            };
            let (w, h) = (*width as usize, *height as usize);
            let row = w.div_ceil(8);
            let mut out = vec![0u8; row * h];
            for j in 0..h {
                for i in 0..w {
                    if groups[j * w + i][5] != 0.0 {
                        out[j * row + i / 8] |= 0x80 >> (i % 8);
                    }
                }
            }
            *bits = out;
        }
        Op::DrawPixels {
            width,
            height,
            format,
            kind,
            data,
        } if *width > 0 && *height > 0 => {
            let Ok(layout) = Layout::new(c.unpack, *width, *height, 1, *format, *kind) else {
                return;
            };
            let Some(groups) = layout.unpack(data) else {
                *data = Vec::new(); // too short: the call says GL_INVALID_VALUE
                return;
            };
            let (f, k, words): (u32, u32, Vec<u32>) = match *format {
                gl::DEPTH_COMPONENT => (
                    gl::DEPTH_COMPONENT,
                    gl::FLOAT,
                    groups.iter().map(|g| (g[4] as f32).to_bits()).collect(),
                ),
                gl::STENCIL_INDEX | gl::COLOR_INDEX => (
                    *format,
                    gl::UNSIGNED_INT,
                    groups.iter().map(|g| g[5] as i64 as u32).collect(),
                ),
                // Already 24 + 8 bits: kept exactly.
                gl::DEPTH_STENCIL => (
                    gl::DEPTH_STENCIL,
                    gl::UNSIGNED_INT_24_8,
                    groups
                        .iter()
                        .map(|g| depth_stencil_word(g[4], g[5] as i64 as u8))
                        .collect(),
                ),
                _ => (
                    gl::RGBA,
                    gl::FLOAT,
                    groups
                        .iter()
                        .flat_map(|g| [g[0], g[1], g[2], g[3]].map(|v| (v as f32).to_bits()))
                        .collect(),
                ),
            };
            *format = f;
            *kind = k;
            *data = words.iter().flat_map(|w| w.to_ne_bytes()).collect();
        }
        _ => {}
    }
}

/// The largest rectangle glReadPixels and glCopyPixels will buffer (2²⁶ pixels, 256 MiB of
/// RGBA); beyond it they set GL_OUT_OF_MEMORY instead of trying.
pub(super) const MAX_RECT_PIXELS: usize = 1 << 26;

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

impl Context {
    /// How many bytes a client image of `width` × `height` pixels in `format` and `kind`
    /// occupies as glDrawPixels reads it under the GL_UNPACK_* settings ([`Layout::extent`]), or
    /// (`pack`) as glReadPixels writes it under GL_PACK_ALIGNMENT; `None` for a format, type or
    /// size the calls reject. The C ABI uses it to know how far a pointer may be read.
    pub fn image_bytes(
        &self,
        width: i32,
        height: i32,
        format: u32,
        kind: u32,
        pack: bool,
    ) -> Option<usize> {
        let store = if pack { self.pack } else { self.unpack };
        let layout = Layout::new(store, width, height, 1, format, kind).ok()?;
        Some(layout.extent())
    }

    /// How many bytes glTexImage and glTexSubImage read for a `size` (width, height, depth)
    /// client image in `format` and `kind` under the GL_UNPACK_* settings; `None` for a
    /// format, type or size the calls reject (any side beyond the largest texture and its
    /// border: the call refuses it, so the C ABI reads nothing).
    pub fn texture_image_bytes(&self, size: [i32; 3], format: u32, kind: u32) -> Option<usize> {
        if size.iter().any(|&n| n > super::texture_image::MAX_SIZE + 2) {
            return None;
        }
        let layout = Layout::new(self.unpack, size[0], size[1], size[2], format, kind).ok()?;
        Some(layout.extent())
    }

    /// How many bytes glBitmap reads for a `width` × `height` bitmap under the GL_UNPACK_*
    /// settings; `None` for a negative size.
    pub fn bitmap_bytes(&self, width: i32, height: i32) -> Option<usize> {
        let layout =
            Layout::new(self.unpack, width, height, 1, gl::COLOR_INDEX, gl::BITMAP).ok()?;
        Some(layout.extent())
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
        let tex = std::array::from_fn(|u| {
            let unit = self.tex.coordinate_unit(u);
            crate::pipeline::tex_coords(&st, &unit, p, self.normal, self.tex.units[u].current)
        });
        self.raster =
            crate::pipeline::raster_position(&st, p).map(|(x, y, z, distance)| RasterPos {
                x,
                y,
                z,
                color,
                tex,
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
        if self.render_mode == gl::SELECT || self.feedback_raster(gl::BITMAP_TOKEN) {
            // Nothing is drawn; the raster position still moves.
            if let Some(r) = self.raster.as_mut() {
                r.x += f64::from(moves.0);
                r.y += f64::from(moves.1);
            }
            return;
        }
        let fog = self.raster_fog(&rp);
        let texturing = crate::pipeline::raster_texturing(&self.tex.pipeline_units(), &rp.tex);
        let color = fogged(fog, texturing.map_or(rp.color, |t| t(rp.color)));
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

    /// glDrawPixels: pixel (i, j) becomes the fragments whose centres lie in its zoomed
    /// rectangle from the raster position, at the raster depth (a colour or index image), at
    /// its own depth in the raster colour (GL_DEPTH_COMPONENT); a stencil image is written
    /// straight into the stencil buffer, and a GL_DEPTH_STENCIL one into both buffers (OpenGL
    /// 3.0 §4.3.1: past the pixel ownership and scissor tests, through the write masks, the
    /// other per-fragment operations bypassed).
    fn draw_pixel_rect(&mut self, width: i32, height: i32, format: u32, kind: u32, data: &[u8]) {
        // The data is tight here (`unpack_rows` made it so, or glCopyPixels's own rows).
        let tight = Store {
            alignment: 1,
            ..Store::default()
        };
        let layout = match Layout::new(tight, width, height, 1, format, kind) {
            Ok(l) => l,
            Err(r) => return self.set_error(r.gl_error()),
        };
        let (w, h) = (width as usize, height as usize);
        if w == 0 || h == 0 {
            return;
        }
        let Some(mut groups) = layout.unpack(data) else {
            return self.set_error(gl::INVALID_VALUE);
        };
        let stencil = matches!(format, gl::STENCIL_INDEX | gl::DEPTH_STENCIL);
        if stencil && self.fb.stencil.is_empty() {
            return self.set_error(gl::INVALID_OPERATION);
        }
        let Some(rp) = self.raster else {
            return;
        };
        // Pixel transfer, under the state of the time of drawing (a display list keeps the
        // unpacked image, not the transferred one).
        self.transfer
            .apply_all(crate::pixels::Groups::of_format(format), &mut groups);
        let (zx, zy) = (f64::from(self.zoom.0), f64::from(self.zoom.1));
        let (fw, fh) = (self.width, self.height);
        // The window pixels each image pixel covers, zoomed.
        let cells = move |i: usize, j: usize| {
            let rows = covered(rp.y + zy * j as f64, rp.y + zy * (j + 1) as f64, fh);
            let cols = covered(rp.x + zx * i as f64, rp.x + zx * (i + 1) as f64, fw);
            rows.flat_map(move |y| cols.clone().map(move |x| (x, y)))
        };
        if !stencil {
            return self.draw_pixel_fragments(rp, w, h, format, &groups, &cells);
        }
        let depth_too = format == gl::DEPTH_STENCIL && self.depth_write;
        {
            // Straight into the stencil buffer through the write mask, inside the window and
            // the scissor box.
            let mask = self.stencil.write_mask;
            let scissor = self.caps.scissor.then_some(self.scissor_box);
            let (x0, y0, x1, y1) = crate::pipeline::writable_rect(fw, fh, scissor);
            for j in 0..h {
                for i in 0..w {
                    let g = &groups[j * w + i];
                    let v = g[5] as i64 as u8;
                    let z = g[4].clamp(0.0, 1.0) as f32;
                    for (x, y) in cells(i, j) {
                        if (x0..x1).contains(&x) && (y0..y1).contains(&y) {
                            let k = (y * fw + x) as usize;
                            let s = &mut self.fb.stencil[k];
                            *s = (*s & !mask) | (v & mask);
                            if depth_too {
                                self.fb.depth[k] = z;
                            }
                        }
                    }
                }
            }
        }
    }

    /// The fragments of glDrawPixels's `w` × `h` `groups` (transferred) through the pipeline,
    /// each over the window pixels `cells(i, j)` covers: at the image's depth in the raster
    /// colour for GL_DEPTH_COMPONENT, else at the raster depth in the image's colour.
    fn draw_pixel_fragments<C, I>(
        &mut self,
        rp: RasterPos,
        w: usize,
        h: usize,
        format: u32,
        groups: &[[f64; 6]],
        cells: &C,
    ) where
        C: Fn(usize, usize) -> I,
        I: Iterator<Item = (i32, i32)>,
    {
        let st = self.pipeline_state();
        let fog = self.raster_fog(&rp);
        // Texturing with the raster position's coordinates, then fog.
        let texturing = crate::pipeline::raster_texturing(&self.tex.pipeline_units(), &rp.tex);
        let shade = |c: [f32; 4]| fogged(fog, texturing.as_ref().map_or(c, |t| t(c)));
        let fragment = move |g: &[f64; 6]| -> (f32, [f32; 4]) {
            match format {
                // Depth from the image, the colour the raster position's.
                gl::DEPTH_COMPONENT => (g[4].clamp(0.0, 1.0) as f32, shade(rp.color)),
                // The index became RGBA through the GL_PIXEL_MAP_I_TO_* maps (whose default,
                // one entry 0, gives transparent black).
                _ => (
                    rp.z as f32,
                    shade([g[0], g[1], g[2], g[3]].map(|v| v.clamp(0.0, 1.0) as f32)),
                ),
            }
        };
        let fragments = (0..h).flat_map(move |j| {
            (0..w).flat_map(move |i| {
                let (z, color) = fragment(&groups[j * w + i]);
                cells(i, j).map(move |(x, y)| (x, y, z, color))
            })
        });
        crate::pipeline::draw_fragments(&mut self.fb, &st, fragments);
    }

    /// glCopyPixels: the rectangle of the colour, depth or stencil buffer (or, with
    /// GL_DEPTH_STENCIL, of both) as it is now, drawn as glDrawPixels would draw it (pixel
    /// transfer applied once).
    fn copy_pixel_rect(&mut self, x: i32, y: i32, width: i32, height: i32, kind: u32) {
        if !matches!(
            kind,
            gl::COLOR | gl::DEPTH | gl::STENCIL | gl::DEPTH_STENCIL
        ) {
            return self.set_error(gl::INVALID_ENUM);
        }
        if matches!(kind, gl::STENCIL | gl::DEPTH_STENCIL) && self.fb.stencil.is_empty() {
            return self.set_error(gl::INVALID_OPERATION);
        }
        if width < 0 || height < 0 {
            return self.set_error(gl::INVALID_VALUE);
        }
        let Some(saved) = self.raster else {
            return;
        };
        // Pixels read from outside the window are undefined (OpenGL 1.5 §4.3.3): only the part
        // of the source inside it is copied, to where it goes — so a call's work is bounded by
        // the window, whatever its width and height (a glCopyPixels 2²⁰ wide read and drew
        // gigabytes).
        let clip = |at: i32, len: i32, size: i32| {
            let (a, b) = (
                i64::from(at).max(0),
                (i64::from(at) + i64::from(len)).min(i64::from(size)),
            );
            (a < b).then(|| ((a - i64::from(at)) as i32, a as i32, (b - a) as i32))
        };
        let (Some((skip_x, x, width)), Some((skip_y, y, height))) =
            (clip(x, width, self.width), clip(y, height, self.height))
        else {
            return;
        };
        let (w, h) = (width as usize, height as usize);
        if w.saturating_mul(h) > MAX_RECT_PIXELS {
            return self.set_error(gl::OUT_OF_MEMORY);
        }
        if let Some(r) = &mut self.raster {
            r.x += f64::from(skip_x) * f64::from(self.zoom.0);
            r.y += f64::from(skip_y) * f64::from(self.zoom.1);
        }
        self.sync_color_buffers();
        let (format, kind, data) = match kind {
            gl::COLOR => (gl::RGBA, gl::UNSIGNED_BYTE, self.read_rect(x, y, w, h)),
            gl::DEPTH => {
                let depths = self.read_buffer_rect(x, y, w, h, |fb, k| fb.depth[k]);
                let mut bytes = Vec::with_capacity(4 * depths.len());
                for d in depths {
                    bytes.extend_from_slice(&d.to_ne_bytes());
                }
                (gl::DEPTH_COMPONENT, gl::FLOAT, bytes)
            }
            gl::DEPTH_STENCIL => {
                // 24 bits of depth (the depth buffer's own precision) and 8 of stencil.
                let words = self.read_buffer_rect(x, y, w, h, |fb, k| {
                    depth_stencil_word(f64::from(fb.depth[k]), fb.stencil[k])
                });
                let bytes = words.iter().flat_map(|v| v.to_ne_bytes()).collect();
                (gl::DEPTH_STENCIL, gl::UNSIGNED_INT_24_8, bytes)
            }
            _ => {
                let stencil = self.read_buffer_rect(x, y, w, h, |fb, k| fb.stencil[k]);
                (gl::STENCIL_INDEX, gl::UNSIGNED_BYTE, stencil)
            }
        };
        self.draw_pixel_rect(width, height, format, kind, &data);
        self.raster = Some(saved);
    }

    /// The values `at(framebuffer, index)` of the `w` × `h` rectangle at (x, y), bottom row
    /// first; the default outside the window.
    pub(super) fn read_buffer_rect<T: Copy + Default>(
        &self,
        x: i32,
        y: i32,
        w: usize,
        h: usize,
        at: impl Fn(&crate::pipeline::Framebuffer, usize) -> T,
    ) -> Vec<T> {
        let mut out = vec![T::default(); w * h];
        for j in 0..h {
            for i in 0..w {
                let (px, py) = (x.saturating_add(i as i32), y.saturating_add(j as i32));
                if (0..self.width).contains(&px) && (0..self.height).contains(&py) {
                    out[j * w + i] = at(&self.fb, (py * self.width + px) as usize);
                }
            }
        }
        out
    }

    /// glGetPixelMap(map): the map's entries; `None` and GL_INVALID_ENUM for another enum.
    pub fn get_pixel_map(&mut self, map: u32) -> Option<Vec<f64>> {
        if self.refused_in_begin() {
            return None;
        }
        match crate::pixels::map_slot(map) {
            Some(k) => Some(self.transfer.maps[k].clone()),
            None => {
                self.set_error(gl::INVALID_ENUM);
                None
            }
        }
    }

    /// The pixel transfer values of glGet (`None` for another `pname`).
    pub(crate) fn transfer_state(&self, pname: u32) -> Option<Vec<f64>> {
        let t = &self.transfer;
        let flag = |b: bool| vec![if b { 1.0 } else { 0.0 }];
        Some(match pname {
            gl::MAP_COLOR => flag(t.map_color),
            gl::MAP_STENCIL => flag(t.map_stencil),
            gl::INDEX_SHIFT => vec![f64::from(t.index_shift)],
            gl::INDEX_OFFSET => vec![f64::from(t.index_offset)],
            gl::RED_SCALE => vec![t.scale[0]],
            gl::GREEN_SCALE => vec![t.scale[1]],
            gl::BLUE_SCALE => vec![t.scale[2]],
            gl::ALPHA_SCALE => vec![t.scale[3]],
            gl::RED_BIAS => vec![t.bias[0]],
            gl::GREEN_BIAS => vec![t.bias[1]],
            gl::BLUE_BIAS => vec![t.bias[2]],
            gl::ALPHA_BIAS => vec![t.bias[3]],
            gl::DEPTH_SCALE => vec![t.depth.0],
            gl::DEPTH_BIAS => vec![t.depth.1],
            gl::MAX_PIXEL_MAP_TABLE => vec![crate::pixels::MAX_PIXEL_MAP as f64],
            p if (gl::PIXEL_MAP_I_TO_I_SIZE..=gl::PIXEL_MAP_A_TO_A_SIZE).contains(&p) => {
                vec![t.maps[(p - gl::PIXEL_MAP_I_TO_I_SIZE) as usize].len() as f64]
            }
            _ => return None,
        })
    }

    /// glPixelStorei for the row alignments.
    fn set_pixel_store(&mut self, pname: u32, param: i32) {
        let (store, key) = match pname {
            gl::UNPACK_ALIGNMENT
            | gl::UNPACK_ROW_LENGTH
            | gl::UNPACK_SKIP_ROWS
            | gl::UNPACK_SKIP_PIXELS
            | gl::UNPACK_SKIP_IMAGES
            | gl::UNPACK_IMAGE_HEIGHT
            | gl::UNPACK_SWAP_BYTES
            | gl::UNPACK_LSB_FIRST => (&mut self.unpack, pname),
            gl::PACK_ALIGNMENT => (&mut self.pack, gl::UNPACK_ALIGNMENT),
            gl::PACK_ROW_LENGTH => (&mut self.pack, gl::UNPACK_ROW_LENGTH),
            gl::PACK_SKIP_ROWS => (&mut self.pack, gl::UNPACK_SKIP_ROWS),
            gl::PACK_SKIP_PIXELS => (&mut self.pack, gl::UNPACK_SKIP_PIXELS),
            gl::PACK_SKIP_IMAGES => (&mut self.pack, gl::UNPACK_SKIP_IMAGES),
            gl::PACK_IMAGE_HEIGHT => (&mut self.pack, gl::UNPACK_IMAGE_HEIGHT),
            gl::PACK_SWAP_BYTES => (&mut self.pack, gl::UNPACK_SWAP_BYTES),
            gl::PACK_LSB_FIRST => (&mut self.pack, gl::UNPACK_LSB_FIRST),
            _ => return self.set_error(gl::INVALID_ENUM),
        };
        let count = usize::try_from(param).ok();
        let ok = match key {
            gl::UNPACK_ALIGNMENT => match param {
                1 | 2 | 4 | 8 => {
                    store.alignment = param as usize;
                    true
                }
                _ => false,
            },
            gl::UNPACK_SWAP_BYTES => {
                store.swap_bytes = param != 0;
                true
            }
            gl::UNPACK_LSB_FIRST => {
                store.lsb_first = param != 0;
                true
            }
            _ => {
                let slot = match key {
                    gl::UNPACK_ROW_LENGTH => &mut store.row_length,
                    gl::UNPACK_SKIP_ROWS => &mut store.skip_rows,
                    gl::UNPACK_SKIP_PIXELS => &mut store.skip_pixels,
                    gl::UNPACK_SKIP_IMAGES => &mut store.skip_images,
                    _ => &mut store.image_height,
                };
                match count {
                    Some(n) => {
                        *slot = n;
                        true
                    }
                    None => false,
                }
            }
        };
        if !ok {
            self.set_error(gl::INVALID_VALUE);
        }
    }

    /// The colour buffer's `w` × `h` rectangle at (x, y) as tight RGBA bytes, bottom row
    /// first; zeros outside the window (what glCopyPixels draws again).
    pub(super) fn read_rect(&self, x: i32, y: i32, w: usize, h: usize) -> Vec<u8> {
        let color = self.read_color().pixels();
        let pixels = self.read_buffer_rect(x, y, w, h, |_, k| color[k]);
        let mut out = Vec::with_capacity(4 * pixels.len());
        for p in pixels {
            out.extend_from_slice(&[p.r, p.g, p.b, p.a]);
        }
        out
    }
}

/// A depth in [0, 1] and a stencil index as one GL_UNSIGNED_INT_24_8 word: depth in the high
/// 24 bits.
fn depth_stencil_word(depth: f64, stencil: u8) -> u32 {
    let d = (depth.clamp(0.0, 1.0) * f64::from(0xFF_FFFFu32)).round() as u32;
    (d << 8) | u32::from(stencil)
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
