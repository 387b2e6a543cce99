//! Texture images (OpenGL 1.3 §3.8.1–3.8.3): glTexImage1D/2D/3D with their proxies,
//! glTexSubImage, glCopyTexImage and glCopyTexSubImage — the client image unpacked when the
//! call is made, checked against the specification's sizes and levels, converted to the
//! internal format's components and precision ([`crate::texture::Base::texel`]).

use crate::gl::consts as gl;
use crate::gl::texturing::image_target;
use crate::gl::{Context, Op};
use crate::pixels::{Layout, Store};
use crate::texture::{Base, Image};

/// The largest 1D and 2D texture side (GL_MAX_TEXTURE_SIZE).
pub(crate) const MAX_SIZE: i32 = 2048;
/// The largest 3D texture side (GL_MAX_3D_TEXTURE_SIZE).
pub(crate) const MAX_3D_SIZE: i32 = 128;
/// The largest cube map face (GL_MAX_CUBE_MAP_TEXTURE_SIZE).
pub(crate) const MAX_CUBE_SIZE: i32 = 512;

/// The target index, proxy flag and cube face of a glTexImage/glTexSubImage/glCopyTex* target
/// of `dims` dimensions (a cube face takes the 2D calls).
fn image_target_of(target: u32, dims: usize) -> Option<(usize, bool, usize)> {
    image_target(target).filter(|&(k, _, _)| if k == 3 { dims == 2 } else { k + 1 == dims })
}

/// The arguments of glTexImage1D/2D/3D (one op, boxed: they are many).
#[derive(Clone, Debug, PartialEq)]
pub struct TexImage {
    /// GL_TEXTURE_1D … or a proxy.
    pub target: u32,
    /// The mipmap level.
    pub level: i32,
    /// The internal format (table 3.16, or 1–4).
    pub internal_format: i32,
    /// Width, height, depth (1 for the unused ones), border included.
    pub size: [i32; 3],
    /// 0 or 1.
    pub border: i32,
    /// The client format and type.
    pub format: u32,
    /// The client type.
    pub kind: u32,
    /// The client image; `None` for a null pointer (the level is allocated, its texels
    /// undefined — zero here).
    pub data: Option<Vec<u8>>,
}

/// The arguments of glTexSubImage1D/2D/3D.
#[derive(Clone, Debug, PartialEq)]
pub struct TexSubImage {
    /// GL_TEXTURE_1D, 2D or 3D.
    pub target: u32,
    /// The mipmap level.
    pub level: i32,
    /// The x, y, z offset in the level.
    pub offset: [i32; 3],
    /// Width, height, depth of the client image.
    pub size: [i32; 3],
    /// The client format.
    pub format: u32,
    /// The client type.
    pub kind: u32,
    /// The client image.
    pub data: Vec<u8>,
}

/// The layout tight RGBA floats have: what [`unpack_image`] leaves in a texture op.
fn canonical(size: [i32; 3]) -> Option<Layout> {
    Layout::new(
        Store::default(),
        size[0],
        size[1],
        size[2],
        gl::RGBA,
        gl::FLOAT,
    )
    .ok()
}

/// Unpacks a texture image op's data under glPixelStore's GL_UNPACK_* settings when the call is
/// made: into tight RGBA floats (a display list keeps the image as it was read). Colour formats
/// only; anything else is left for the call to refuse.
pub(in crate::gl) fn unpack_image(
    unpack: Store,
    size: [i32; 3],
    format: &mut u32,
    kind: &mut u32,
    data: &mut Vec<u8>,
) {
    if matches!(
        *format,
        gl::DEPTH_COMPONENT | gl::STENCIL_INDEX | gl::COLOR_INDEX
    ) || size.iter().any(|&n| n <= 0)
    {
        return;
    }
    let Ok(layout) = Layout::new(unpack, size[0], size[1], size[2], *format, *kind) else {
        return;
    };
    let Some(groups) = layout.unpack(data) else {
        data.clear(); // too short: the call says GL_INVALID_OPERATION
        return;
    };
    *data = groups
        .iter()
        .flat_map(|g| [g[0], g[1], g[2], g[3]].map(|v| (v as f32).to_ne_bytes()))
        .flatten()
        .collect();
    *format = gl::RGBA;
    *kind = gl::FLOAT;
}

/// The canonical data's RGBA groups.
fn groups(data: &[u8]) -> impl Iterator<Item = [f64; 4]> + '_ {
    data.chunks_exact(16).map(|g| {
        std::array::from_fn(|k| {
            f64::from(f32::from_ne_bytes([
                g[4 * k],
                g[4 * k + 1],
                g[4 * k + 2],
                g[4 * k + 3],
            ]))
        })
    })
}

/// The largest side of target index `k`.
fn max_side(k: usize) -> i32 {
    match k {
        2 => MAX_3D_SIZE,
        3 => MAX_CUBE_SIZE,
        _ => MAX_SIZE,
    }
}

/// Whether `n` (border excluded) is a valid texture side of target index `k`: 0 or a power of
/// two up to the maximum.
fn valid_side(n: i32, k: usize) -> bool {
    n == 0 || (n > 0 && n <= max_side(k) && (n as u32).is_power_of_two())
}

/// The levels a texture of target index `k` may have: 0 to log₂ of the largest side.
fn valid_level(level: i32, k: usize) -> bool {
    (0..=max_side(k).trailing_zeros() as i32).contains(&level)
}

/// glTexImage1D.
#[allow(clippy::boxed_local)] // the op table stores the arguments boxed
pub(super) fn tex_image_1d(c: &mut Context, a: Box<TexImage>) {
    c.tex_image(1, *a);
}

/// glTexImage2D.
#[allow(clippy::boxed_local)]
pub(super) fn tex_image_2d(c: &mut Context, a: Box<TexImage>) {
    c.tex_image(2, *a);
}

/// glTexImage3D.
#[allow(clippy::boxed_local)]
pub(super) fn tex_image_3d(c: &mut Context, a: Box<TexImage>) {
    c.tex_image(3, *a);
}

/// glTexSubImage1D.
#[allow(clippy::boxed_local)]
pub(super) fn tex_sub_image_1d(c: &mut Context, a: Box<TexSubImage>) {
    c.tex_sub_image(1, *a);
}

/// glTexSubImage2D.
#[allow(clippy::boxed_local)]
pub(super) fn tex_sub_image_2d(c: &mut Context, a: Box<TexSubImage>) {
    c.tex_sub_image(2, *a);
}

/// glTexSubImage3D.
#[allow(clippy::boxed_local)]
pub(super) fn tex_sub_image_3d(c: &mut Context, a: Box<TexSubImage>) {
    c.tex_sub_image(3, *a);
}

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
    /// glTexImage of `dims` dimensions.
    fn tex_image(&mut self, dims: usize, a: TexImage) {
        let Some((k, proxy, face)) = image_target_of(a.target, dims) else {
            return self.set_error(gl::INVALID_ENUM);
        };
        let Some((base, bits)) = Base::of_internal_format(a.internal_format) else {
            return self.set_error(gl::INVALID_VALUE);
        };
        let border = a.border;
        let inner: Vec<i32> = (0..3)
            .map(|i| if i < dims { a.size[i] - 2 * border } else { 1 })
            .collect();
        if !(0..=1).contains(&border)
            || !valid_level(a.level, k)
            || a.size.iter().any(|&n| n < 0)
            || !inner.iter().take(dims).all(|&n| valid_side(n, k))
            || (k == 3 && inner[0] != inner[1])
        {
            if proxy {
                self.tex.proxies[k].levels.clear();
                return;
            }
            return self.set_error(gl::INVALID_VALUE);
        }
        let full = [a.size[0], a.size[1].max(1), a.size[2].max(1)];
        let (format, kind) = (a.format, a.kind);
        if matches!(
            format,
            gl::DEPTH_COMPONENT | gl::STENCIL_INDEX | gl::COLOR_INDEX
        ) {
            return self.set_error(gl::INVALID_ENUM);
        }
        if let Err(r) = Layout::new(self.unpack, full[0], full[1], full[2], format, kind) {
            return self.set_error(r.gl_error());
        }
        let empty = inner.iter().take(dims).any(|&n| n == 0);
        let level = a.level as usize;
        let image = if empty {
            None
        } else {
            let n = |i: usize| inner[i] as u32;
            let texels: Vec<[f32; 4]> = match &a.data {
                _ if proxy => Vec::new(),
                None => vec![[0.0; 4]; (n(0) * n(1) * n(2)) as usize],
                Some(data) => {
                    let Some(layout) = canonical(full) else {
                        return self.set_error(gl::INVALID_VALUE);
                    };
                    if data.len() < layout.extent() {
                        return self.set_error(gl::INVALID_OPERATION);
                    }
                    let all: Vec<[f64; 4]> = groups(data).collect();
                    // The border texels are dropped (as Mesa drops them).
                    let (fw, fh) = (full[0] as usize, full[1] as usize);
                    let b = border as usize;
                    let (bz, by) = (if dims == 3 { b } else { 0 }, if dims >= 2 { b } else { 0 });
                    let mut out = Vec::with_capacity((n(0) * n(1) * n(2)) as usize);
                    for z in 0..n(2) as usize {
                        for y in 0..n(1) as usize {
                            for x in 0..n(0) as usize {
                                let g = all[((z + bz) * fh + y + by) * fw + x + b];
                                out.push(base.texel(g, bits));
                            }
                        }
                    }
                    out
                }
            };
            if proxy {
                let mut img = Image::new(1, 1, 1, base, vec![[0.0; 4]]).expect("one texel");
                (img.width, img.height, img.depth) = (n(0), n(1), n(2));
                img.texels = Vec::new();
                img.internal_format = a.internal_format;
                Some(img)
            } else {
                match Image::new(n(0), n(1), n(2), base, texels) {
                    Ok(mut img) => {
                        img.internal_format = a.internal_format;
                        Some(img)
                    }
                    Err(_) => return self.set_error(gl::OUT_OF_MEMORY),
                }
            }
        };
        let t = if proxy {
            &mut self.tex.proxies[k]
        } else {
            self.tex.bound_mut(k)
        };
        let slot = level * t.faces() + face;
        if t.levels.len() <= slot {
            t.levels.resize(slot + 1, None);
        }
        t.levels[slot] = image;
    }

    /// glTexSubImage of `dims` dimensions.
    fn tex_sub_image(&mut self, dims: usize, a: TexSubImage) {
        let Some((k, false, face)) = image_target_of(a.target, dims) else {
            return self.set_error(gl::INVALID_ENUM);
        };
        if matches!(
            a.format,
            gl::DEPTH_COMPONENT | gl::STENCIL_INDEX | gl::COLOR_INDEX
        ) {
            return self.set_error(gl::INVALID_ENUM);
        }
        let size = [a.size[0], a.size[1].max(1), a.size[2].max(1)];
        if let Err(r) = Layout::new(self.unpack, size[0], size[1], size[2], a.format, a.kind) {
            return self.set_error(r.gl_error());
        }
        if !valid_level(a.level, k) {
            return self.set_error(gl::INVALID_VALUE);
        }
        let data: Vec<[f64; 4]> = groups(&a.data).collect();
        let at = (k, face, a.level);
        self.write_texels(at, a.offset, size, dims, |i| data.get(i).copied());
    }

    /// Writes the `size` block of the image `(k, face, level)` — the level of a face of the
    /// bound texture of target index `k` — at `offset` from `texel(i)` (row by row, the i-th
    /// pixel group): GL_INVALID_OPERATION for a level that is not specified, GL_INVALID_VALUE
    /// for a block outside it or missing data.
    fn write_texels(
        &mut self,
        (k, face, level): (usize, usize, i32),
        offset: [i32; 3],
        size: [i32; 3],
        dims: usize,
        texel: impl Fn(usize) -> Option<[f64; 4]>,
    ) {
        let Some(img) = self.tex.bound(self.tex.active, k).image(level as u32, face) else {
            return self.set_error(gl::INVALID_OPERATION);
        };
        let extent = [img.width, img.height, img.depth].map(i64::from);
        let inside = (0..3).all(|i| {
            let (o, n) = (i64::from(offset[i]), i64::from(size[i]));
            let (o, n) = if i < dims { (o, n) } else { (0, 1) };
            o >= 0 && n >= 0 && o + n <= extent[i]
        });
        if !inside {
            return self.set_error(gl::INVALID_VALUE);
        }
        let n = size.map(|v| v as usize);
        if n.iter().product::<usize>() == 0 {
            return;
        }
        if texel(n[0] * n[1] * n[2] - 1).is_none() {
            return self.set_error(gl::INVALID_OPERATION);
        }
        let t = self.tex.bound_mut(k);
        let slot = level as usize * t.faces() + face;
        let img = t.levels[slot].as_mut().expect("checked");
        let (base, bits) = Base::of_internal_format(img.internal_format).unwrap_or((img.base, 8));
        let (w, h) = (img.width as usize, img.height as usize);
        let o = offset.map(|v| v.max(0) as usize);
        let o = [
            o[0],
            if dims >= 2 { o[1] } else { 0 },
            if dims == 3 { o[2] } else { 0 },
        ];
        for z in 0..n[2] {
            for y in 0..n[1] {
                for x in 0..n[0] {
                    if let Some(g) = texel((z * n[1] + y) * n[0] + x) {
                        img.texels[((z + o[2]) * h + y + o[1]) * w + x + o[0]] =
                            base.texel(g, bits);
                    }
                }
            }
        }
    }

    /// The colour buffer's `w` × `h` rectangle at (x, y) as RGBA groups, bottom row first
    /// (zeros outside the window).
    fn color_groups(&self, x: i32, y: i32, w: usize, h: usize) -> Vec<[f64; 4]> {
        let mut out = Vec::with_capacity(w * h);
        for j in 0..h {
            for i in 0..w {
                let at = (x.saturating_add(i as i32), y.saturating_add(j as i32));
                out.push(self.fb.color.get(at.0, at.1).map_or([0.0; 4], |p| {
                    [p.r, p.g, p.b, p.a].map(|v| f64::from(v) / 255.0)
                }));
            }
        }
        out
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
        // Sizes checked before the framebuffer is read (a huge one would allocate for
        // nothing); glTexImage checks the rest.
        let fits = |n: i32| n >= 0 && n.saturating_sub(2 * border) <= max_side(k);
        if !(0..=1).contains(&border) || !fits(size[0]) || !fits(size[1]) {
            return self.set_error(gl::INVALID_VALUE);
        }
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
        let groups = self.color_groups(at[0], at[1], size[0] as usize, size[1] as usize);
        self.write_texels((k, face, level), offset, [size[0], size[1], 1], dims, |i| {
            groups.get(i).copied()
        });
    }
}

/// Where an op's image data is unpacked when the call is made (see [`unpack_image`]).
pub(in crate::gl) fn unpack_op(c: &Context, op: &mut Op) {
    match op {
        Op::TexImage1D { a } | Op::TexImage2D { a } | Op::TexImage3D { a } => {
            if let Some(data) = &mut a.data {
                unpack_image(c.unpack, a.size, &mut a.format, &mut a.kind, data);
            }
        }
        Op::TexSubImage1D { a } | Op::TexSubImage2D { a } | Op::TexSubImage3D { a } => {
            unpack_image(c.unpack, a.size, &mut a.format, &mut a.kind, &mut a.data);
        }
        _ => {}
    }
}

impl Context {
    /// glTexImage1D with C's arguments (`data` `None` for a null pointer).
    #[allow(clippy::too_many_arguments)]
    pub fn tex_image_1d(
        &mut self,
        target: u32,
        level: i32,
        internal_format: i32,
        width: i32,
        border: i32,
        format: u32,
        kind: u32,
        data: Option<&[u8]>,
    ) {
        self.tex_image_1d_call(TexImage {
            target,
            level,
            internal_format,
            size: [width, 1, 1],
            border,
            format,
            kind,
            data: data.map(<[u8]>::to_vec),
        });
    }

    /// glTexImage2D with C's arguments (`data` `None` for a null pointer).
    #[allow(clippy::too_many_arguments)]
    pub fn tex_image_2d(
        &mut self,
        target: u32,
        level: i32,
        internal_format: i32,
        width: i32,
        height: i32,
        border: i32,
        format: u32,
        kind: u32,
        data: Option<&[u8]>,
    ) {
        self.tex_image_2d_call(TexImage {
            target,
            level,
            internal_format,
            size: [width, height, 1],
            border,
            format,
            kind,
            data: data.map(<[u8]>::to_vec),
        });
    }

    /// glTexImage3D with C's arguments (`data` `None` for a null pointer).
    #[allow(clippy::too_many_arguments)]
    pub fn tex_image_3d(
        &mut self,
        target: u32,
        level: i32,
        internal_format: i32,
        size: [i32; 3],
        border: i32,
        format: u32,
        kind: u32,
        data: Option<&[u8]>,
    ) {
        self.tex_image_3d_call(TexImage {
            target,
            level,
            internal_format,
            size,
            border,
            format,
            kind,
            data: data.map(<[u8]>::to_vec),
        });
    }

    /// glTexSubImage2D with C's arguments.
    #[allow(clippy::too_many_arguments)]
    pub fn tex_sub_image_2d(
        &mut self,
        target: u32,
        level: i32,
        offset: [i32; 2],
        size: [i32; 2],
        format: u32,
        kind: u32,
        data: &[u8],
    ) {
        self.tex_sub_image_2d_call(TexSubImage {
            target,
            level,
            offset: [offset[0], offset[1], 0],
            size: [size[0], size[1], 1],
            format,
            kind,
            data: data.to_vec(),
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
        if self.begin.is_some() {
            self.set_error(gl::INVALID_OPERATION);
            return false;
        }
        if matches!(
            format,
            gl::COLOR_INDEX | gl::STENCIL_INDEX | gl::DEPTH_COMPONENT
        ) || kind == gl::BITMAP
        {
            self.set_error(gl::INVALID_ENUM);
            return false;
        }
        let Some((size, groups)) = self.level_groups(target, level) else {
            return false;
        };
        if groups.is_empty() {
            return true;
        }
        let layout = match Layout::new(self.pack, size[0], size[1], size[2], format, kind) {
            Ok(l) => l,
            Err(r) => {
                self.set_error(r.gl_error());
                return false;
            }
        };
        if !layout.pack(&groups, out) {
            self.set_error(gl::INVALID_VALUE);
            return false;
        }
        true
    }
}
