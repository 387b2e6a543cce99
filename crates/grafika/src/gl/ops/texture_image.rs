//! Texture images (OpenGL 1.3 §3.8.1–3.8.3): glTexImage1D/2D/3D with their proxies and
//! glTexSubImage — the client image unpacked when the call is made, checked against the specification's sizes and levels, converted to the
//! internal format's components and precision ([`crate::texture::Base::texel`]). The copies
//! from the framebuffer and glGetTexImage are in `texture_copy.rs`.

use crate::gl::consts as gl;
use crate::gl::texturing::image_target;
use crate::gl::{Context, Op};
use crate::pixels::{Groups, Layout, Store};
use crate::texture::{Base, Image};

/// The largest 1D and 2D texture side (GL_MAX_TEXTURE_SIZE).
pub(crate) const MAX_SIZE: i32 = 2048;
/// The largest 3D texture side (GL_MAX_3D_TEXTURE_SIZE).
pub(crate) const MAX_3D_SIZE: i32 = 128;
/// The largest cube map face (GL_MAX_CUBE_MAP_TEXTURE_SIZE).
pub(crate) const MAX_CUBE_SIZE: i32 = 512;

/// The target index, proxy flag and cube face of a glTexImage/glTexSubImage/glCopyTex* target
/// of `dims` dimensions (a cube face takes the 2D calls).
pub(super) fn image_target_of(target: u32, dims: usize) -> Option<(usize, bool, usize)> {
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

/// Bytes per texel of the tight RGBA data [`unpack_image`] leaves in a texture op of `kind`:
/// GL_UNSIGNED_BYTE or GL_FLOAT.
fn canonical_bytes(kind: u32) -> usize {
    if kind == gl::UNSIGNED_BYTE {
        4
    } else {
        16
    }
}

/// Unpacks a texture image op's data under glPixelStore's GL_UNPACK_* settings when the call is
/// made: into tight RGBA — bytes (GL_UNSIGNED_BYTE) when the client's components are bytes,
/// floats (GL_FLOAT) otherwise — or colour indices as floats (a display list keeps the image
/// as it was read; pixel transfer applies when the call executes). Colour formats only;
/// anything else is left for the call to refuse.
pub(in crate::gl) fn unpack_image(
    unpack: Store,
    size: [i32; 3],
    format: &mut u32,
    kind: &mut u32,
    data: &mut Vec<u8>,
) {
    if crate::pixels::is_depth_or_stencil(*format) || size.iter().any(|&n| n <= 0) {
        return;
    }
    let Ok(layout) = Layout::new(unpack, size[0], size[1], size[2], *format, *kind) else {
        return;
    };
    if *kind == gl::UNSIGNED_BYTE && *format != gl::COLOR_INDEX {
        match layout.unpack_rgba8(data) {
            Some(pixels) => *data = pixels.into_flattened(),
            None => data.clear(), // too short: the call says GL_INVALID_OPERATION
        }
        *format = gl::RGBA;
        return;
    }
    if *kind == gl::FLOAT && *format != gl::COLOR_INDEX {
        match layout.unpack_rgba_f32(data) {
            Some(pixels) => {
                let mut bytes = Vec::with_capacity(16 * pixels.len());
                for v in pixels.into_flattened() {
                    bytes.extend_from_slice(&v.to_ne_bytes());
                }
                *data = bytes;
            }
            None => data.clear(),
        }
        *format = gl::RGBA;
        return;
    }
    let Some(groups) = layout.unpack(data) else {
        data.clear(); // too short: the call says GL_INVALID_OPERATION
        return;
    };
    if *format == gl::COLOR_INDEX {
        // The indices as floats: the maps that make them RGBA apply when the call executes.
        *data = groups
            .iter()
            .flat_map(|g| (g[5] as f32).to_ne_bytes())
            .collect();
        *kind = gl::FLOAT;
        return;
    }
    *data = groups
        .iter()
        .flat_map(|g| [g[0], g[1], g[2], g[3]].map(|v| (v as f32).to_ne_bytes()))
        .flatten()
        .collect();
    *format = gl::RGBA;
    *kind = gl::FLOAT;
}

/// The RGBA groups of tight RGBA data of `kind` ([`canonical_bytes`]).
fn groups(data: &[u8], kind: u32) -> impl Iterator<Item = [f64; 4]> + '_ {
    let bytes = kind == gl::UNSIGNED_BYTE;
    data.chunks_exact(canonical_bytes(kind)).map(move |g| {
        std::array::from_fn(|k| {
            if bytes {
                f64::from(g[k]) / 255.0
            } else {
                f64::from(f32::from_ne_bytes([
                    g[4 * k],
                    g[4 * k + 1],
                    g[4 * k + 2],
                    g[4 * k + 3],
                ]))
            }
        })
    })
}

/// The largest side of target index `k`.
pub(super) fn max_side(k: usize) -> i32 {
    match k {
        2 => MAX_3D_SIZE,
        3 => MAX_CUBE_SIZE,
        _ => MAX_SIZE,
    }
}

/// Whether `n` (border excluded) is a valid side of level `level` of target index `k`: 0 or
/// a power of two up to the maximum halved once per level (§3.8.1: a level-l image is at
/// most 2^(k−l) wide).
fn valid_side(n: i32, k: usize, level: i32) -> bool {
    let most = max_side(k) >> level.clamp(0, 31);
    n == 0 || (n > 0 && n <= most && (n as u32).is_power_of_two())
}

/// The levels a texture of target index `k` may have: 0 to log₂ of the largest side.
pub(super) fn valid_level(level: i32, k: usize) -> bool {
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

impl Context {
    /// glTexImage of `dims` dimensions.
    pub(super) fn tex_image(&mut self, dims: usize, a: TexImage) {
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
        // Bad arguments are errors for a proxy too; a size the GL cannot have (not a power of
        // two, too large for the level) only empties the proxy (§3.8.1).
        if !(0..=1).contains(&border) || !valid_level(a.level, k) || a.size.iter().any(|&n| n < 0) {
            return self.set_error(gl::INVALID_VALUE);
        }
        let full = [a.size[0], a.size[1].max(1), a.size[2].max(1)];
        let (format, kind) = (a.format, a.kind);
        if let Err(r) = Layout::new(self.unpack, full[0], full[1], full[2], format, kind) {
            return self.set_error(r.gl_error());
        }
        if crate::pixels::is_depth_or_stencil(format) {
            return self.set_error(gl::INVALID_ENUM);
        }
        if !inner.iter().take(dims).all(|&n| valid_side(n, k, a.level))
            || (k == 3 && inner[0] != inner[1])
        {
            if proxy {
                self.tex.proxies[k].levels.clear();
                return;
            }
            return self.set_error(gl::INVALID_VALUE);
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
                    let count = full.iter().map(|&v| v as usize).product();
                    let Some(all) = self.canonical_texels(format, kind, data, count, base, bits)
                    else {
                        return self.set_error(gl::INVALID_OPERATION);
                    };
                    if border == 0 {
                        all
                    } else {
                        // The border texels are dropped (as Mesa drops them).
                        let (fw, fh) = (full[0] as usize, full[1] as usize);
                        let b = border as usize;
                        let (bz, by) =
                            (if dims == 3 { b } else { 0 }, if dims >= 2 { b } else { 0 });
                        let mut out = Vec::with_capacity((n(0) * n(1) * n(2)) as usize);
                        for z in 0..n(2) as usize {
                            for y in 0..n(1) as usize {
                                let row = ((z + bz) * fh + y + by) * fw + b;
                                out.extend_from_slice(&all[row..row + n(0) as usize]);
                            }
                        }
                        out
                    }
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
        if !proxy {
            self.base_level_changed(k, face, a.level);
        }
    }

    /// GL_GENERATE_MIPMAP: after a change to level `level` of face `face` of the texture bound
    /// to target index `k`, the levels above the base level are derived again when it is the
    /// base level and the texture asks for it.
    fn base_level_changed(&mut self, k: usize, face: usize, level: i32) {
        let t = self.tex.bound_mut(k);
        if t.params.generate_mipmap && level as u32 == t.params.levels.0 {
            t.generate_mipmaps(face);
        }
    }

    /// The `count` texels of an op's image as [`unpack_image`] left it (tight RGBA floats,
    /// tight RGBA bytes, or colour indices as floats) through pixel transfer, in `base` at
    /// `bits` bits; `None` when the data is short.
    fn canonical_texels(
        &self,
        format: u32,
        kind: u32,
        data: &[u8],
        count: usize,
        base: Base,
        bits: u32,
    ) -> Option<Vec<[f32; 4]>> {
        if format == gl::COLOR_INDEX {
            // Colour indices, made RGBA by the GL_PIXEL_MAP_I_TO_* maps.
            let data = data.get(..4 * count)?;
            return Some(
                data.chunks_exact(4)
                    .map(|b| {
                        let mut g = [0.0; 6];
                        g[5] = f64::from(f32::from_ne_bytes([b[0], b[1], b[2], b[3]]));
                        self.transfer.apply(Groups::Index, &mut g);
                        base.texel([g[0], g[1], g[2], g[3]], bits)
                    })
                    .collect(),
            );
        }
        let data = data.get(..canonical_bytes(kind) * count)?;
        let identity = self.transfer.is_identity(Groups::Color);
        if kind == gl::FLOAT && identity {
            // Floats quantized straight to the internal format.
            return Some(
                data.chunks_exact(16)
                    .map(|p| {
                        let v = |k: usize| {
                            f32::from_ne_bytes([p[4 * k], p[4 * k + 1], p[4 * k + 2], p[4 * k + 3]])
                        };
                        base.select(
                            [v(0), v(1), v(2), v(3)]
                                .map(|x| crate::texture::quantized(f64::from(x), bits)),
                        )
                    })
                    .collect(),
            );
        }
        if kind == gl::UNSIGNED_BYTE && identity {
            // The fast path: each byte value's quantized component looked up.
            let lut: [f32; 256] =
                std::array::from_fn(|v| crate::texture::quantized(v as f64 / 255.0, bits));
            return Some(
                data.chunks_exact(4)
                    .map(|p| base.select([p[0], p[1], p[2], p[3]].map(|v| lut[usize::from(v)])))
                    .collect(),
            );
        }
        Some(
            groups(data, kind)
                .map(|g| base.texel(self.transfer.color(g), bits))
                .collect(),
        )
    }

    /// glTexSubImage of `dims` dimensions.
    fn tex_sub_image(&mut self, dims: usize, a: TexSubImage) {
        let Some((k, false, face)) = image_target_of(a.target, dims) else {
            return self.set_error(gl::INVALID_ENUM);
        };
        if a.format == gl::COLOR_INDEX || crate::pixels::is_depth_or_stencil(a.format) {
            return self.set_error(gl::INVALID_ENUM);
        }
        let size = [a.size[0], a.size[1].max(1), a.size[2].max(1)];
        if let Err(r) = Layout::new(self.unpack, size[0], size[1], size[2], a.format, a.kind) {
            return self.set_error(r.gl_error());
        }
        if !valid_level(a.level, k) {
            return self.set_error(gl::INVALID_VALUE);
        }
        let at = (k, face, a.level);
        if a.data.is_empty() {
            // No pixels (a C null pointer): checked as the call would be, nothing written, as
            // Mesa does.
            self.texel_block_ok(at, a.offset, size, dims);
            return;
        }
        let data: Vec<[f64; 4]> = groups(&a.data, a.kind)
            .map(|g| self.transfer.color(g))
            .collect();
        self.write_texels(at, a.offset, size, dims, |i| data.get(i).copied());
    }

    /// Whether the `size` block at `offset` lies in the image `(k, face, level)` of the bound
    /// texture: GL_INVALID_OPERATION (and `false`) for a level not specified, GL_INVALID_VALUE
    /// for a block outside it.
    fn texel_block_ok(
        &mut self,
        (k, face, level): (usize, usize, i32),
        offset: [i32; 3],
        size: [i32; 3],
        dims: usize,
    ) -> bool {
        let Some(img) = self.tex.bound(self.tex.active, k).image(level as u32, face) else {
            self.set_error(gl::INVALID_OPERATION);
            return false;
        };
        let extent = [img.width, img.height, img.depth].map(i64::from);
        let inside = (0..3).all(|i| {
            let (o, n) = (i64::from(offset[i]), i64::from(size[i]));
            let (o, n) = if i < dims { (o, n) } else { (0, 1) };
            o >= 0 && n >= 0 && o + n <= extent[i]
        });
        if !inside {
            self.set_error(gl::INVALID_VALUE);
        }
        inside
    }

    /// Writes the `size` block of the image `(k, face, level)` — the level of a face of the
    /// bound texture of target index `k` — at `offset` from `texel(i)` (row by row, the i-th
    /// pixel group): GL_INVALID_OPERATION for a level that is not specified, GL_INVALID_VALUE
    /// for a block outside it or missing data.
    pub(super) fn write_texels(
        &mut self,
        (k, face, level): (usize, usize, i32),
        offset: [i32; 3],
        size: [i32; 3],
        dims: usize,
        texel: impl Fn(usize) -> Option<[f64; 4]>,
    ) {
        if !self.texel_block_ok((k, face, level), offset, size, dims) {
            return;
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
        self.base_level_changed(k, face, level);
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
