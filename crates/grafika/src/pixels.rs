//! Pixel transfer from client memory (OpenGL 1.3 §3.6.4, "Unpacking"): how glTexImage,
//! glDrawPixels (and, packing the other way, glReadPixels) read an image of groups of
//! elements under glPixelStore's settings, and what values its components stand for.
//!
//! - **Addressing.** A row holds `row_length` groups (or `width` when that is 0) of n
//!   elements of s bytes, padded to `alignment` bytes when s < alignment; an image holds
//!   `image_height` rows (or `height`); reading starts `skip_images` images, `skip_rows` rows
//!   and `skip_pixels` groups in. `swap_bytes` reverses each multi-byte element.
//! - **Elements.** A packed type (`UNSIGNED_SHORT_5_6_5`, …) is one element per group whose
//!   bit fields are the components, most significant field first — or least significant first
//!   for a `_REV` type — in the format's order (so BGRA's first field is blue). GL_BITMAP is
//!   one bit per group, most significant bit first unless `lsb_first`.
//! - **Values.** An unsigned b-bit integer c stands for c / (2ᵇ − 1), a signed one for
//!   (2c + 1) / (2ᵇ − 1), floats for themselves; colour and depth components are converted so,
//!   stencil and colour indices stay integers. LUMINANCE becomes R = G = B = L, and the
//!   components a format lacks are 0 (colour) and 1 (alpha).

use crate::gl::consts as gl;

mod transfer;
pub use transfer::{is_index_map, map_slot, Groups, Transfer, MAX_PIXEL_MAP};

/// glPixelStore's unpacking (or packing) settings.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Store {
    /// GL_UNPACK_ALIGNMENT: 1, 2, 4 or 8 (initially 4).
    pub alignment: usize,
    /// GL_UNPACK_ROW_LENGTH (0: the width).
    pub row_length: usize,
    /// GL_UNPACK_SKIP_PIXELS.
    pub skip_pixels: usize,
    /// GL_UNPACK_SKIP_ROWS.
    pub skip_rows: usize,
    /// GL_UNPACK_SKIP_IMAGES.
    pub skip_images: usize,
    /// GL_UNPACK_IMAGE_HEIGHT (0: the height).
    pub image_height: usize,
    /// GL_UNPACK_SWAP_BYTES.
    pub swap_bytes: bool,
    /// GL_UNPACK_LSB_FIRST.
    pub lsb_first: bool,
}

impl Default for Store {
    fn default() -> Store {
        Store {
            alignment: 4,
            row_length: 0,
            skip_pixels: 0,
            skip_rows: 0,
            skip_images: 0,
            image_height: 0,
            swap_bytes: false,
            lsb_first: false,
        }
    }
}

/// Why an image cannot be read: the GL error to set.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Refused {
    /// GL_INVALID_ENUM: not a format or type.
    Enum,
    /// GL_INVALID_OPERATION: a packed type whose fields do not match the format's components,
    /// or GL_BITMAP with a format other than an index.
    Operation,
    /// GL_INVALID_VALUE: a negative size.
    Value,
}

impl Refused {
    /// The GL error code.
    pub fn gl_error(self) -> u32 {
        match self {
            Refused::Enum => gl::INVALID_ENUM,
            Refused::Operation => gl::INVALID_OPERATION,
            Refused::Value => gl::INVALID_VALUE,
        }
    }
}

/// The format's components, in order, as indices into RGBA (4 = depth, 5 = stencil or index,
/// 6 = luminance); `None` for an unknown format.
fn components(format: u32) -> Option<&'static [usize]> {
    Some(match format {
        gl::RED => &[0],
        gl::GREEN => &[1],
        gl::BLUE => &[2],
        gl::ALPHA => &[3],
        gl::RGB => &[0, 1, 2],
        gl::RGBA => &[0, 1, 2, 3],
        gl::BGR => &[2, 1, 0],
        gl::BGRA => &[2, 1, 0, 3],
        gl::LUMINANCE => &[6],
        gl::LUMINANCE_ALPHA => &[6, 3],
        gl::DEPTH_COMPONENT => &[4],
        gl::STENCIL_INDEX | gl::COLOR_INDEX => &[5],
        gl::DEPTH_STENCIL => &[4, 5],
        _ => return None,
    })
}

/// Whether `format` holds depth or stencil values (GL_DEPTH_COMPONENT, GL_STENCIL_INDEX,
/// GL_DEPTH_STENCIL): pixel rectangles only, never a colour texture's image.
pub fn is_depth_or_stencil(format: u32) -> bool {
    matches!(
        format,
        gl::DEPTH_COMPONENT | gl::STENCIL_INDEX | gl::DEPTH_STENCIL
    )
}

/// A packed type's bit fields, first component first: (shift, bits).
fn fields(kind: u32) -> Option<&'static [(u32, u32)]> {
    Some(match kind {
        gl::UNSIGNED_BYTE_3_3_2 => &[(5, 3), (2, 3), (0, 2)],
        gl::UNSIGNED_BYTE_2_3_3_REV => &[(0, 3), (3, 3), (6, 2)],
        gl::UNSIGNED_SHORT_5_6_5 => &[(11, 5), (5, 6), (0, 5)],
        gl::UNSIGNED_SHORT_5_6_5_REV => &[(0, 5), (5, 6), (11, 5)],
        gl::UNSIGNED_SHORT_4_4_4_4 => &[(12, 4), (8, 4), (4, 4), (0, 4)],
        gl::UNSIGNED_SHORT_4_4_4_4_REV => &[(0, 4), (4, 4), (8, 4), (12, 4)],
        gl::UNSIGNED_SHORT_5_5_5_1 => &[(11, 5), (6, 5), (1, 5), (0, 1)],
        gl::UNSIGNED_SHORT_1_5_5_5_REV => &[(0, 5), (5, 5), (10, 5), (15, 1)],
        gl::UNSIGNED_INT_8_8_8_8 => &[(24, 8), (16, 8), (8, 8), (0, 8)],
        gl::UNSIGNED_INT_8_8_8_8_REV => &[(0, 8), (8, 8), (16, 8), (24, 8)],
        gl::UNSIGNED_INT_10_10_10_2 => &[(22, 10), (12, 10), (2, 10), (0, 2)],
        gl::UNSIGNED_INT_2_10_10_10_REV => &[(0, 10), (10, 10), (20, 10), (30, 2)],
        // GL_EXT_packed_depth_stencil: depth in the high 24 bits, the stencil index below.
        gl::UNSIGNED_INT_24_8 => &[(8, 24), (0, 8)],
        _ => return None,
    })
}

/// Bytes per element of `kind` (0 for GL_BITMAP); `None` for an unknown type.
fn element_bytes(kind: u32) -> Option<usize> {
    Some(match kind {
        gl::BITMAP => 0,
        gl::UNSIGNED_BYTE | gl::BYTE | gl::UNSIGNED_BYTE_3_3_2 | gl::UNSIGNED_BYTE_2_3_3_REV => 1,
        gl::UNSIGNED_SHORT
        | gl::SHORT
        | gl::UNSIGNED_SHORT_5_6_5
        | gl::UNSIGNED_SHORT_5_6_5_REV
        | gl::UNSIGNED_SHORT_4_4_4_4
        | gl::UNSIGNED_SHORT_4_4_4_4_REV
        | gl::UNSIGNED_SHORT_5_5_5_1
        | gl::UNSIGNED_SHORT_1_5_5_5_REV => 2,
        gl::UNSIGNED_INT
        | gl::INT
        | gl::FLOAT
        | gl::UNSIGNED_INT_8_8_8_8
        | gl::UNSIGNED_INT_8_8_8_8_REV
        | gl::UNSIGNED_INT_10_10_10_2
        | gl::UNSIGNED_INT_2_10_10_10_REV
        | gl::UNSIGNED_INT_24_8 => 4,
        _ => return None,
    })
}

/// An image's layout in client memory.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Layout {
    comps: &'static [usize],
    kind: u32,
    /// Bytes per element (0: bits).
    size: usize,
    /// Elements per group.
    per_group: usize,
    /// The sizes.
    width: usize,
    height: usize,
    depth: usize,
    store: Store,
}

impl Layout {
    /// The layout of a `width × height × depth` image of `format` and `kind` under `store`,
    /// or the GL error.
    pub fn new(
        store: Store,
        width: i32,
        height: i32,
        depth: i32,
        format: u32,
        kind: u32,
    ) -> Result<Layout, Refused> {
        let size = element_bytes(kind).ok_or(Refused::Enum)?;
        let packed = fields(kind);
        // The three-field packed types go with RGB only, the four-field ones with RGBA or BGRA,
        // GL_UNSIGNED_INT_24_8 with GL_DEPTH_STENCIL — whatever the format is (as Mesa checks:
        // a format grafika does not know with a packed type is a mismatch, not an unknown enum).
        if packed.is_some_and(|f| match f.len() {
            2 => format != gl::DEPTH_STENCIL,
            3 => format != gl::RGB,
            _ => format != gl::RGBA && format != gl::BGRA,
        }) {
            return Err(Refused::Operation);
        }
        let comps = components(format).ok_or(Refused::Enum)?;
        // GL_DEPTH_STENCIL comes only packed.
        if format == gl::DEPTH_STENCIL && packed.is_none() {
            return Err(Refused::Enum);
        }
        if kind == gl::BITMAP && comps != [5] {
            return Err(Refused::Operation);
        }
        let size_of = |v: i32| usize::try_from(v).map_err(|_| Refused::Value);
        Ok(Layout {
            comps,
            kind,
            size,
            per_group: if packed.is_some() { 1 } else { comps.len() },
            width: size_of(width)?,
            height: size_of(height)?,
            depth: size_of(depth)?,
            store,
        })
    }

    /// Bytes in a row (bits rows rounded up to bytes), padded to the alignment.
    fn row_bytes(&self) -> usize {
        let groups = if self.store.row_length > 0 {
            self.store.row_length
        } else {
            self.width
        };
        let a = self.store.alignment.max(1);
        if self.size == 0 {
            return groups.div_ceil(8).div_ceil(a) * a;
        }
        let bytes = groups * self.per_group * self.size;
        if self.size >= a {
            bytes
        } else {
            bytes.div_ceil(a) * a
        }
    }

    fn image_bytes(&self) -> usize {
        let rows = if self.store.image_height > 0 {
            self.store.image_height
        } else {
            self.height
        };
        rows * self.row_bytes()
    }

    /// Where group (i, j, k) starts: its byte, and for bitmaps the bit within it.
    fn at(&self, i: usize, j: usize, k: usize) -> (usize, usize) {
        let s = &self.store;
        let base = (s.skip_images + k) * self.image_bytes() + (s.skip_rows + j) * self.row_bytes();
        if self.size == 0 {
            let bit = s.skip_pixels + i;
            (base + bit / 8, bit % 8)
        } else {
            (base + (s.skip_pixels + i) * self.per_group * self.size, 0)
        }
    }

    /// How many bytes from the start of the data the image reaches: what a caller must
    /// provide. 0 for an empty image.
    pub fn extent(&self) -> usize {
        if self.width == 0 || self.height == 0 || self.depth == 0 {
            return 0;
        }
        let (last, _) = self.at(self.width - 1, self.height - 1, self.depth - 1);
        last + self.size.max(1) * self.per_group
    }

    /// Element `e` of the group at byte `at` as an unsigned integer (swapped if asked).
    fn raw(&self, data: &[u8], at: usize, e: usize) -> u32 {
        let b = &data[at + e * self.size..at + (e + 1) * self.size];
        let mut bytes = [0u8; 4];
        bytes[..self.size].copy_from_slice(b);
        if self.store.swap_bytes {
            bytes[..self.size].reverse();
        }
        match self.size {
            1 => u32::from(bytes[0]),
            2 => u32::from(u16::from_ne_bytes([bytes[0], bytes[1]])),
            _ => u32::from_ne_bytes(bytes),
        }
    }

    /// The group at (i, j, k) as RGBA, depth and index: [R, G, B, A, depth, index], the
    /// missing colour components 0 and alpha 1.
    fn group(&self, data: &[u8], i: usize, j: usize, k: usize) -> [f64; 6] {
        let (at, bit) = self.at(i, j, k);
        let mut v = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0];
        let mut put = |c: usize, x: f64| {
            if c == 6 {
                v[0] = x;
                v[1] = x;
                v[2] = x;
            } else {
                v[c] = x;
            }
        };
        if self.size == 0 {
            let shift = if self.store.lsb_first { bit } else { 7 - bit };
            put(5, f64::from((data[at] >> shift) & 1));
            return v;
        }
        if let Some(f) = fields(self.kind) {
            let word = self.raw(data, at, 0);
            for (&c, &(shift, bits)) in self.comps.iter().zip(f) {
                let max = (1u32 << bits) - 1;
                let field = f64::from((word >> shift) & max);
                // A stencil index stays an integer.
                put(
                    c,
                    if c == 5 {
                        field
                    } else {
                        field / f64::from(max)
                    },
                );
            }
            return v;
        }
        for (e, &c) in self.comps.iter().enumerate() {
            let r = self.raw(data, at, e);
            let index = c == 5;
            let x = match self.kind {
                gl::FLOAT => f64::from(f32::from_bits(r)),
                gl::UNSIGNED_BYTE | gl::UNSIGNED_SHORT | gl::UNSIGNED_INT if index => f64::from(r),
                gl::UNSIGNED_BYTE => f64::from(r) / 255.0,
                gl::UNSIGNED_SHORT => f64::from(r) / 65535.0,
                gl::UNSIGNED_INT => f64::from(r) / 4_294_967_295.0,
                gl::BYTE if index => f64::from(r as u8 as i8),
                gl::SHORT if index => f64::from(r as u16 as i16),
                gl::INT if index => f64::from(r as i32),
                gl::BYTE => (2.0 * f64::from(r as u8 as i8) + 1.0) / 255.0,
                gl::SHORT => (2.0 * f64::from(r as u16 as i16) + 1.0) / 65535.0,
                _ => (2.0 * f64::from(r as i32) + 1.0) / 4_294_967_295.0,
            };
            put(c, x);
        }
        v
    }

    /// Element `e` of the group at byte `at` written from an unsigned integer (swapped if
    /// asked).
    fn put_raw(&self, out: &mut [u8], at: usize, e: usize, v: u32) {
        let mut bytes = [0u8; 4];
        match self.size {
            1 => bytes[0] = v as u8,
            2 => bytes[..2].copy_from_slice(&(v as u16).to_ne_bytes()),
            _ => bytes = v.to_ne_bytes(),
        }
        let bytes = &mut bytes[..self.size];
        if self.store.swap_bytes {
            bytes.reverse();
        }
        out[at + e * self.size..at + (e + 1) * self.size].copy_from_slice(bytes);
    }

    /// Writes `groups` ([R, G, B, A, depth, index], row by row, slice by slice) into `out` as
    /// glReadPixels packs them (§4.3.2): each component the format has — LUMINANCE as
    /// R + G + B — clamped to [0, 1] and converted to the type (c = round((2ᵇ − 1)·v) unsigned,
    /// round(((2ᵇ − 1)·v − 1)/2) signed, the float itself), indices as integers; the bytes the
    /// layout skips or pads are left as they were. `false` when `out` is shorter than
    /// [`Layout::extent`] or `groups` than the image.
    pub fn pack(&self, groups: &[[f64; 6]], out: &mut [u8]) -> bool {
        let n = self.width * self.height * self.depth;
        if out.len() < self.extent() || groups.len() < n {
            return false;
        }
        let value = |g: &[f64; 6], c: usize| -> f64 {
            match c {
                6 => (g[0] + g[1] + g[2]).clamp(0.0, 1.0),
                5 => g[5],
                _ => g[c].clamp(0.0, 1.0),
            }
        };
        let mut k = 0;
        for z in 0..self.depth {
            for j in 0..self.height {
                for i in 0..self.width {
                    let g = &groups[k];
                    k += 1;
                    let (at, bit) = self.at(i, j, z);
                    if self.size == 0 {
                        let shift = if self.store.lsb_first { bit } else { 7 - bit };
                        if g[5] as i64 & 1 == 1 {
                            out[at] |= 1 << shift;
                        } else {
                            out[at] &= !(1 << shift);
                        }
                        continue;
                    }
                    if let Some(f) = fields(self.kind) {
                        let mut word = 0u32;
                        for (&c, &(shift, bits)) in self.comps.iter().zip(f) {
                            let max = (1u32 << bits) - 1;
                            let field = if c == 5 {
                                value(g, c) as i64 as u32 & max
                            } else {
                                (value(g, c) * f64::from(max)).round() as u32
                            };
                            word |= field << shift;
                        }
                        self.put_raw(out, at, 0, word);
                        continue;
                    }
                    for (e, &c) in self.comps.iter().enumerate() {
                        let v = value(g, c);
                        let index = c == 5;
                        let bits = 8 * self.size as u32;
                        let max = if bits == 32 {
                            4_294_967_295.0
                        } else {
                            f64::from((1u32 << bits) - 1)
                        };
                        let word = match self.kind {
                            gl::FLOAT => (v as f32).to_bits(),
                            _ if index => v as i64 as u32,
                            gl::UNSIGNED_BYTE | gl::UNSIGNED_SHORT | gl::UNSIGNED_INT => {
                                (v * max).round() as u32
                            }
                            _ => (((max * v - 1.0) / 2.0).round() as i64) as u32,
                        };
                        self.put_raw(out, at, e, word);
                    }
                }
            }
        }
        true
    }

    /// For a colour format in GL_UNSIGNED_BYTE: every group of the image as tight RGBA bytes
    /// (row by row, slice by slice; luminance in R, G and B, the missing colour components 0
    /// and alpha 255) — what [`Layout::unpack`] gives times 255, without the floats. `None`
    /// for another format or type, or when `data` is shorter than [`Layout::extent`].
    pub fn unpack_rgba8(&self, data: &[u8]) -> Option<Vec<[u8; 4]>> {
        if self.kind != gl::UNSIGNED_BYTE || self.comps.contains(&5) || self.comps.contains(&4) {
            return None;
        }
        if data.len() < self.extent() {
            return None;
        }
        // Where each of R, G, B, A comes from: an element of the group (0–3), or 4 (the
        // constant 0) or 5 (the constant 255).
        let mut from = [4u8, 4, 4, 5];
        for (e, &c) in self.comps.iter().enumerate() {
            if c == 6 {
                from[..3].fill(e as u8);
            } else {
                from[c] = e as u8;
            }
        }
        match self.per_group {
            1 => Some(self.rows_rgba8::<1>(data, from)),
            2 => Some(self.rows_rgba8::<2>(data, from)),
            3 => Some(self.rows_rgba8::<3>(data, from)),
            _ => Some(self.rows_rgba8::<4>(data, from)),
        }
    }

    /// For a colour format in GL_FLOAT: every group as tight RGBA floats (as
    /// [`Layout::unpack_rgba8`] gives bytes: luminance in R, G and B, the missing colour
    /// components 0 and alpha 1) — what [`Layout::unpack`] gives, without the f64 groups.
    /// `None` for another format or type, or when `data` is shorter than [`Layout::extent`].
    pub fn unpack_rgba_f32(&self, data: &[u8]) -> Option<Vec<[f32; 4]>> {
        if self.kind != gl::FLOAT || self.comps.contains(&5) || self.comps.contains(&4) {
            return None;
        }
        if data.len() < self.extent() {
            return None;
        }
        let mut out = Vec::with_capacity(self.width * self.height * self.depth);
        if self.width == 0 {
            return Some(out);
        }
        let swap = self.store.swap_bytes;
        let value = |b: &[u8]| {
            let mut w = [b[0], b[1], b[2], b[3]];
            if swap {
                w.reverse();
            }
            f32::from_ne_bytes(w)
        };
        let per = self.per_group;
        for k in 0..self.depth {
            for j in 0..self.height {
                let (start, _) = self.at(0, j, k);
                let row = &data[start..start + self.width * per * 4];
                out.extend(row.chunks_exact(per * 4).map(|g| {
                    let mut v = [0.0, 0.0, 0.0, 1.0];
                    for (&c, e) in self.comps.iter().zip(g.chunks_exact(4)) {
                        let x = value(e);
                        if c == 6 {
                            v[..3].fill(x);
                        } else {
                            v[c] = x;
                        }
                    }
                    v
                }));
            }
        }
        Some(out)
    }

    /// [`Layout::unpack_rgba8`] for groups of `N` bytes, each output component taken as
    /// `from` says.
    fn rows_rgba8<const N: usize>(&self, data: &[u8], from: [u8; 4]) -> Vec<[u8; 4]> {
        let mut out = Vec::with_capacity(self.width * self.height * self.depth);
        if self.width == 0 {
            return out;
        }
        let from = from.map(usize::from);
        for k in 0..self.depth {
            for j in 0..self.height {
                let (start, _) = self.at(0, j, k);
                let row = &data[start..start + self.width * N];
                out.extend(row.chunks_exact(N).map(|g| {
                    let mut e = [0u8, 0, 0, 0, 0, 255];
                    e[..N].copy_from_slice(g);
                    [e[from[0]], e[from[1]], e[from[2]], e[from[3]]]
                }));
            }
        }
        out
    }

    /// Every group of the image, row by row from the first, slice by slice: [R, G, B, A,
    /// depth, index]. `None` when `data` is shorter than [`Layout::extent`].
    pub fn unpack(&self, data: &[u8]) -> Option<Vec<[f64; 6]>> {
        if data.len() < self.extent() {
            return None;
        }
        let mut out = Vec::with_capacity(self.width * self.height * self.depth);
        for k in 0..self.depth {
            for j in 0..self.height {
                for i in 0..self.width {
                    out.push(self.group(data, i, j, k));
                }
            }
        }
        Some(out)
    }
}

#[cfg(test)]
mod tests;
