//! glReadPixels (OpenGL 1.5 §4.3.2): a rectangle of the colour, depth or stencil buffer,
//! through pixel transfer, packed under glPixelStore's GL_PACK_* settings — and the packing
//! glGetTexImage shares.

use super::MAX_RECT_PIXELS;
use crate::gl::consts as gl;
use crate::gl::Context;
use crate::pixels::Layout;

impl Context {
    /// glReadPixels(x, y, width, height, format, type): the rectangle of the colour, depth or
    /// stencil buffer packed as GL_PACK_* says ([`Layout::pack`]) into a buffer of
    /// [`Layout::extent`] bytes (zero where the layout skips or pads); pixels outside the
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
        let n = self
            .image_bytes(width, height, format, kind, true)
            .unwrap_or(0);
        if n > 4 * MAX_RECT_PIXELS {
            self.set_error(gl::OUT_OF_MEMORY);
            return None;
        }
        let mut out = vec![0u8; n];
        self.read_pixels_into(x, y, width, height, format, kind, &mut out)
            .then_some(out)
    }

    /// glReadPixels into client memory `out` (at least [`Context::image_bytes`] long, as the
    /// C ABI provides it): the bytes the layout skips or pads keep their values. `false` (and
    /// the error flag) for bad arguments.
    #[allow(clippy::too_many_arguments)]
    pub fn read_pixels_into(
        &mut self,
        x: i32,
        y: i32,
        width: i32,
        height: i32,
        format: u32,
        kind: u32,
        out: &mut [u8],
    ) -> bool {
        if self.refused_in_begin() {
            return false;
        }
        if let Err(r) = Layout::new(self.pack, width, height, 1, format, kind) {
            self.set_error(r.gl_error());
            return false;
        }
        // An RGBA framebuffer has no colour indices to read, nor a framebuffer without one
        // stencil values.
        let no_stencil =
            matches!(format, gl::STENCIL_INDEX | gl::DEPTH_STENCIL) && self.fb.stencil.is_empty();
        if format == gl::COLOR_INDEX || no_stencil {
            self.set_error(gl::INVALID_OPERATION);
            return false;
        }
        let (w, h) = (width as usize, height as usize);
        if w.saturating_mul(h) > MAX_RECT_PIXELS {
            self.set_error(gl::OUT_OF_MEMORY);
            return false;
        }
        let fw = self.width;
        self.sync_color_buffers();
        let color = self.read_color();
        let mut groups = Vec::with_capacity(w * h);
        for j in 0..h {
            for i in 0..w {
                let (px, py) = (x.saturating_add(i as i32), y.saturating_add(j as i32));
                let mut g = [0.0f64; 6];
                if let Some(p) = color.get(px, py) {
                    let k = (py * fw + px) as usize;
                    g = [
                        f64::from(p.r) / 255.0,
                        f64::from(p.g) / 255.0,
                        f64::from(p.b) / 255.0,
                        f64::from(p.a) / 255.0,
                        f64::from(self.fb.depth[k]),
                        f64::from(self.fb.stencil.get(k).copied().unwrap_or(0)),
                    ];
                }
                groups.push(g);
            }
        }
        self.transfer
            .apply_all(crate::pixels::Groups::of_format(format), &mut groups);
        self.pack_groups([width, height, 1], format, kind, &groups, out)
    }

    /// Packs `groups` (a `size` image, row by row) into client memory `out` as `format` and
    /// `kind` under the GL_PACK_* settings: what glReadPixels and glGetTexImage share. `false`
    /// with the GL error for arguments refused or memory too short.
    pub(in crate::gl) fn pack_groups(
        &mut self,
        size: [i32; 3],
        format: u32,
        kind: u32,
        groups: &[[f64; 6]],
        out: &mut [u8],
    ) -> bool {
        let layout = match Layout::new(self.pack, size[0], size[1], size[2], format, kind) {
            Ok(l) => l,
            Err(r) => {
                self.set_error(r.gl_error());
                return false;
            }
        };
        if !layout.pack(groups, out) {
            self.set_error(gl::INVALID_VALUE);
            return false;
        }
        true
    }
}
