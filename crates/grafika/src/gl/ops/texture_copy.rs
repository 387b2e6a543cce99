//! Texture images copied in and out (OpenGL 1.3 §3.8.2, §6.1.4): glCopyTexImage and
//! glCopyTexSubImage from the colour buffer, glGetTexImage into client memory under the
//! GL_PACK_* settings. The checks and the storing are `texture_image.rs`'.

use super::texture_image::{image_target_of, max_side, valid_level, TexImage};
use crate::gl::consts as gl;
use crate::gl::texturing::image_target;
use crate::gl::Context;
use crate::pixels::Layout;
use crate::texture::Base;

/// glCopyTexImage1D(target, level, internalformat, x, y, width, border).
#[allow(clippy::too_many_arguments)]
pub(super) fn copy_tex_image_1d(
    c: &mut Context,
    target: u32,
    level: i32,
    internal_format: i32,
    x: i32,
    y: i32,
    width: i32,
    border: i32,
) {
    c.copy_tex_image(
        1,
        target,
        level,
        internal_format,
        [x, y],
        [width, 1],
        border,
    );
}

/// glCopyTexImage2D(target, level, internalformat, x, y, width, height, border).
#[allow(clippy::too_many_arguments)]
pub(super) fn copy_tex_image_2d(
    c: &mut Context,
    target: u32,
    level: i32,
    internal_format: i32,
    x: i32,
    y: i32,
    width: i32,
    height: i32,
    border: i32,
) {
    c.copy_tex_image(
        2,
        target,
        level,
        internal_format,
        [x, y],
        [width, height],
        border,
    );
}

/// glCopyTexSubImage1D(target, level, xoffset, x, y, width).
pub(super) fn copy_tex_sub_image_1d(
    c: &mut Context,
    target: u32,
    level: i32,
    xoffset: i32,
    x: i32,
    y: i32,
    width: i32,
) {
    c.copy_tex_sub_image(1, target, level, [xoffset, 0, 0], [x, y], [width, 1]);
}

/// glCopyTexSubImage2D(target, level, xoffset, yoffset, x, y, width, height).
#[allow(clippy::too_many_arguments)]
pub(super) fn copy_tex_sub_image_2d(
    c: &mut Context,
    target: u32,
    level: i32,
    xoffset: i32,
    yoffset: i32,
    x: i32,
    y: i32,
    width: i32,
    height: i32,
) {
    c.copy_tex_sub_image(
        2,
        target,
        level,
        [xoffset, yoffset, 0],
        [x, y],
        [width, height],
    );
}

/// glCopyTexSubImage3D(target, level, xoffset, yoffset, zoffset, x, y, width, height).
#[allow(clippy::too_many_arguments)]
pub(super) fn copy_tex_sub_image_3d(
    c: &mut Context,
    target: u32,
    level: i32,
    xoffset: i32,
    yoffset: i32,
    zoffset: i32,
    x: i32,
    y: i32,
    width: i32,
    height: i32,
) {
    c.copy_tex_sub_image(
        3,
        target,
        level,
        [xoffset, yoffset, zoffset],
        [x, y],
        [width, height],
    );
}

impl Context {
    /// The colour buffer's `w` × `h` rectangle at (x, y) as RGBA groups after pixel transfer,
    /// bottom row first (zeros outside the window).
    fn color_groups(&self, x: i32, y: i32, w: usize, h: usize) -> Vec<[f64; 4]> {
        self.read_rect(x, y, w, h)
            .chunks_exact(4)
            .map(|p| {
                let c = [p[0], p[1], p[2], p[3]].map(|v| f64::from(v) / 255.0);
                self.transfer.color(c)
            })
            .collect()
    }

    /// glCopyTexImage of `dims` dimensions.
    #[allow(clippy::too_many_arguments)]
    fn copy_tex_image(
        &mut self,
        dims: usize,
        target: u32,
        level: i32,
        internal_format: i32,
        at: [i32; 2],
        size: [i32; 2],
        border: i32,
    ) {
        let Some((k, false, _)) = image_target_of(target, dims) else {
            return self.set_error(gl::INVALID_ENUM);
        };
        // OpenGL 1.1 §3.8: "internalformat may not be specified as 1, 2, 3, or 4".
        if (1..=4).contains(&internal_format) {
            return self.set_error(gl::INVALID_ENUM);
        }
        // Sizes checked before the framebuffer is read (a huge one would allocate for
        // nothing); glTexImage checks the rest.
        let fits = |n: i32| n >= 0 && n.saturating_sub(2 * border) <= max_side(k);
        if !(0..=1).contains(&border) || !fits(size[0]) || !fits(size[1]) {
            return self.set_error(gl::INVALID_VALUE);
        }
        self.sync_color_buffers();
        let groups = self.color_groups(at[0], at[1], size[0] as usize, size[1] as usize);
        let data = groups
            .iter()
            .flat_map(|g| g.map(|v| (v as f32).to_ne_bytes()))
            .flatten()
            .collect();
        self.tex_image(
            dims,
            TexImage {
                target,
                level,
                internal_format,
                size: [size[0], size[1], 1],
                border,
                format: gl::RGBA,
                kind: gl::FLOAT,
                data: Some(data),
            },
        );
    }

    /// glCopyTexSubImage of `dims` dimensions.
    fn copy_tex_sub_image(
        &mut self,
        dims: usize,
        target: u32,
        level: i32,
        offset: [i32; 3],
        at: [i32; 2],
        size: [i32; 2],
    ) {
        let Some((k, false, face)) = image_target_of(target, dims) else {
            return self.set_error(gl::INVALID_ENUM);
        };
        // A block larger than the largest level cannot fit: refused before reading.
        let fits = |n: i32| (0..=max_side(k)).contains(&n);
        if !valid_level(level, k) || !fits(size[0]) || !fits(size[1]) {
            return self.set_error(gl::INVALID_VALUE);
        }
        self.sync_color_buffers();
        let groups = self.color_groups(at[0], at[1], size[0] as usize, size[1] as usize);
        self.write_texels((k, face, level), offset, [size[0], size[1], 1], dims, |i| {
            groups.get(i).copied()
        });
    }
}

impl Context {
    /// The level `level` of the texture bound to `target` as glGetTexImage sees it: its size
    /// and its texels as RGBA per table 6.1 (L, I → R; alpha 1 where the format has none).
    fn level_groups(&mut self, target: u32, level: i32) -> Option<([i32; 3], Vec<[f64; 6]>)> {
        let Some((k, false, face)) = image_target(target) else {
            self.set_error(gl::INVALID_ENUM);
            return None;
        };
        if !valid_level(level, k) {
            self.set_error(gl::INVALID_VALUE);
            return None;
        }
        let t = self.tex.bound(self.tex.active, k);
        let Some(img) = t.image(level as u32, face) else {
            return Some(([0; 3], Vec::new()));
        };
        let groups = img
            .texels
            .iter()
            .map(|t| {
                let [r, g, b, a] = t.map(f64::from);
                match img.base {
                    Base::Alpha => [0.0, 0.0, 0.0, a, 0.0, 0.0],
                    Base::Luminance | Base::Intensity => [r, 0.0, 0.0, 1.0, 0.0, 0.0],
                    Base::LuminanceAlpha => [r, 0.0, 0.0, a, 0.0, 0.0],
                    Base::Rgb => [r, g, b, 1.0, 0.0, 0.0],
                    Base::Rgba => [r, g, b, a, 0.0, 0.0],
                }
            })
            .collect();
        let size = [img.width, img.height, img.depth].map(|v| v as i32);
        Some((size, groups))
    }

    /// How many bytes glGetTexImage writes for this level in `format` and `kind` under the
    /// GL_PACK_* settings (0 for a level not specified); `None` for arguments it refuses.
    pub fn tex_image_bytes(
        &self,
        target: u32,
        level: i32,
        format: u32,
        kind: u32,
    ) -> Option<usize> {
        let (k, _, face) = image_target(target)?;
        let img = self
            .tex
            .bound(self.tex.active, k)
            .image(u32::try_from(level).ok()?, face)?;
        let size = [img.width, img.height, img.depth].map(|v| v as i32);
        Layout::new(self.pack, size[0], size[1], size[2], format, kind)
            .ok()
            .map(|l| l.extent())
    }

    /// glGetTexImage(target, level, format, type) into client memory `out` (at least
    /// [`Context::tex_image_bytes`] long): the level packed as glReadPixels packs (no pixel
    /// transfer); the bytes the layout skips keep their values. `false` (and the error flag)
    /// for bad arguments; nothing is written for a level not specified.
    pub fn get_tex_image_into(
        &mut self,
        target: u32,
        level: i32,
        format: u32,
        kind: u32,
        out: &mut [u8],
    ) -> bool {
        if self.refused_in_begin() {
            return false;
        }
        if format == gl::COLOR_INDEX
            || crate::pixels::is_depth_or_stencil(format)
            || kind == gl::BITMAP
        {
            self.set_error(gl::INVALID_ENUM);
            return false;
        }
        let Some((size, mut groups)) = self.level_groups(target, level) else {
            return false;
        };
        if groups.is_empty() {
            return true;
        }
        // A texture's luminance is its red component (OpenGL 1.5 §6.1.4, table 6.1), not
        // glReadPixels' R + G + B.
        if matches!(format, gl::LUMINANCE | gl::LUMINANCE_ALPHA) {
            for g in &mut groups {
                (g[1], g[2]) = (0.0, 0.0);
            }
        }
        self.pack_groups(size, format, kind, &groups, out)
    }
}
