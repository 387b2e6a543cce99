//! GLU's image scaling and mipmap building (GLU 1.3 §3.1–3.2) with SGI GLU's filters, so that a
//! program's mipmaps come out as they do on Mesa's libGLU:
//!
//! - **gluScaleImage** works on 16-bit components (a byte b is b · 257, a float f is ⌊65535 f⌋):
//!   each output pixel averages the input box centred on it — of the input's size per output
//!   pixel when shrinking, one input pixel wide when enlarging (wrapping around the edges) — with
//!   fractional weights, rounded (+½) and truncated; bytes come back as the top 8 bits.
//! - **gluBuild1D/2D/3DMipmaps** first resize a side that is not a power of two to the nearest
//!   one (3 → 4, 5 → 4, 6 → 8), and halve it while the texture would be too large, with a box
//!   filter over [j · w/w′, (j + 1) · w/w′) in the data's own units (bytes stay bytes, truncated),
//!   then halve level by level: the average of 2 × 2 (× 2) texels, +2 (or +1 for a pair, +4 for
//!   eight) before the integer division; floats unrounded.
//! - **gluBuild…MipmapLevels** take a power-of-two image as level `level` and upload only the
//!   levels from `base` to `max`.
//!
//! Images are read under the context's GL_UNPACK_* settings and written under GL_PACK_*, as
//! GLU does; the levels are uploaded with glTexImage.

use super::consts as gl;
use super::quadric::consts::{GLU_INVALID_ENUM, GLU_INVALID_OPERATION, GLU_INVALID_VALUE};
use super::Context;
use crate::pixels::{Layout, Refused};

/// A GLU error code.
type GluResult<T> = Result<T, u32>;

/// The GLU error of a refused layout.
fn glu_error(r: Refused) -> u32 {
    match r {
        Refused::Enum => GLU_INVALID_ENUM,
        Refused::Operation => GLU_INVALID_OPERATION,
        Refused::Value => GLU_INVALID_VALUE,
    }
}

/// The largest value of a type's unit, in which SGI's filters round: 255 for bytes, 65535 for
/// shorts, none (floats) otherwise.
fn unit(kind: u32) -> Option<f64> {
    match kind {
        gl::UNSIGNED_BYTE | gl::BYTE => Some(255.0),
        gl::UNSIGNED_SHORT | gl::SHORT => Some(65535.0),
        gl::FLOAT => None,
        _ => Some(255.0),
    }
}

/// SGI's nearest power of two: 1 → 1, 3 → 4, 5 → 4, 6 → 8, 7 → 8.
pub fn nearest_power(value: i32) -> i32 {
    let (mut v, mut i) = (value.max(1) as u32, 1i32);
    loop {
        match v {
            1 => return i,
            3 => return i.saturating_mul(4),
            _ => {
                v >>= 1;
                i = i.saturating_mul(2);
            }
        }
    }
}

/// An image being filtered: `size` groups of four components, in the filters' units.
#[derive(Clone, Debug, PartialEq)]
struct Image {
    size: [usize; 3],
    data: Vec<[f64; 4]>,
}

impl Image {
    fn at(&self, x: usize, y: usize, z: usize) -> [f64; 4] {
        self.data[(z * self.size[1] + y) * self.size[0] + x]
    }

    /// The box filter of SGI's scale_internal_<type>: each output texel the area-weighted mean
    /// of [j·c, (j+1)·c) per axis, truncated in integer units (`round`), exact for floats.
    fn resized(&self, to: [usize; 3], round: bool) -> Image {
        let conv: [f64; 3] = std::array::from_fn(|a| self.size[a] as f64 / to[a] as f64);
        let spans = |a: usize, j: usize| -> Vec<(usize, f64)> {
            let (lo, hi) = (j as f64 * conv[a], (j + 1) as f64 * conv[a]);
            (lo.floor() as usize..(hi.ceil() as usize).min(self.size[a]))
                .map(|p| (p, hi.min(p as f64 + 1.0) - lo.max(p as f64)))
                .filter(|&(_, w)| w > 0.0)
                .collect()
        };
        let area = conv[0] * conv[1] * conv[2];
        let mut data = Vec::with_capacity(to[0] * to[1] * to[2]);
        for k in 0..to[2] {
            let zs = spans(2, k);
            for i in 0..to[1] {
                let ys = spans(1, i);
                for j in 0..to[0] {
                    let mut t = [0.0f64; 4];
                    for &(z, wz) in &zs {
                        for &(y, wy) in &ys {
                            for (x, wx) in spans(0, j) {
                                let v = self.at(x, y, z);
                                for c in 0..4 {
                                    t[c] += v[c] * wx * wy * wz;
                                }
                            }
                        }
                    }
                    data.push(t.map(|v| {
                        let m = v / area;
                        if round {
                            m.floor()
                        } else {
                            m
                        }
                    }));
                }
            }
        }
        Image { size: to, data }
    }

    /// The next mipmap level: each side halved (a side of 1 stays), the mean of the 2, 4 or 8
    /// texels, +n/2 before truncating in integer units.
    fn halved(&self, round: bool) -> Image {
        let to = self.size.map(|n| (n / 2).max(1));
        let picks: [Vec<usize>; 3] = std::array::from_fn(|a| {
            if self.size[a] > 1 {
                vec![0, 1]
            } else {
                vec![0]
            }
        });
        let n = (picks[0].len() * picks[1].len() * picks[2].len()) as f64;
        let mut data = Vec::with_capacity(to[0] * to[1] * to[2]);
        for k in 0..to[2] {
            for i in 0..to[1] {
                for j in 0..to[0] {
                    let mut t = [0.0f64; 4];
                    for &dz in &picks[2] {
                        for &dy in &picks[1] {
                            for &dx in &picks[0] {
                                let sx = if self.size[0] > 1 { 2 * j + dx } else { 0 };
                                let sy = if self.size[1] > 1 { 2 * i + dy } else { 0 };
                                let sz = if self.size[2] > 1 { 2 * k + dz } else { 0 };
                                let v = self.at(sx, sy, sz);
                                for c in 0..4 {
                                    t[c] += v[c];
                                }
                            }
                        }
                    }
                    data.push(t.map(|v| {
                        if round {
                            ((v + n / 2.0) / n).floor()
                        } else {
                            v / n
                        }
                    }));
                }
            }
        }
        Image { size: to, data }
    }
}

/// gluScaleImage's filter on 16-bit components (SGI's scale_internal): the box centred on each
/// output pixel, `conv` input pixels (or one, when enlarging) per axis, wrapping at the edges.
fn scale_16(src: &[[f64; 4]], win: usize, hin: usize, wout: usize, hout: usize) -> Vec<[f64; 4]> {
    let (convx, convy) = (win as f64 / wout as f64, hin as f64 / hout as f64);
    let bounds = |c: f64, k: usize, shrink: bool| {
        let mid = c * (k as f64 + 0.5);
        let half = if shrink { c / 2.0 } else { 0.5 };
        (mid - half, mid + half)
    };
    let mut out = Vec::with_capacity(wout * hout);
    for i in 0..hout {
        let (lowy, highy) = bounds(convy, i, hin > hout);
        for j in 0..wout {
            let (lowx, highx) = bounds(convx, j, win > wout);
            let (mut area, mut t) = (0.0f64, [0.0f64; 4]);
            let mut y = lowy;
            let mut yint = lowy.floor();
            while y < highy {
                let yi = (yint as i64).rem_euclid(hin as i64) as usize;
                let yp = if highy < yint + 1.0 {
                    highy - y
                } else {
                    yint + 1.0 - y
                };
                let mut x = lowx;
                let mut xint = lowx.floor();
                while x < highx {
                    let xi = (xint as i64).rem_euclid(win as i64) as usize;
                    let xp = if highx < xint + 1.0 {
                        highx - x
                    } else {
                        xint + 1.0 - x
                    };
                    let p = xp * yp;
                    area += p;
                    let v = src[yi * win + xi];
                    for c in 0..4 {
                        t[c] += v[c] * p;
                    }
                    xint += 1.0;
                    x = xint;
                }
                yint += 1.0;
                y = yint;
            }
            out.push(t.map(|v| ((v + 0.5) / area).floor()));
        }
    }
    out
}

/// The largest side a texture of `dims` dimensions may have.
fn max_side(dims: usize) -> usize {
    if dims == 3 {
        super::ops::texture_image::MAX_3D_SIZE as usize
    } else {
        super::ops::texture_image::MAX_SIZE as usize
    }
}

impl Context {
    /// The image `data` (`size`, `format`, `kind`) unpacked under GL_UNPACK_* into RGBA groups.
    fn glu_unpack(
        &self,
        size: [i32; 3],
        format: u32,
        kind: u32,
        data: &[u8],
    ) -> GluResult<Vec<[f64; 4]>> {
        if size.iter().any(|&n| n < 1) {
            return Err(GLU_INVALID_VALUE);
        }
        if matches!(format, gl::STENCIL_INDEX | gl::DEPTH_COMPONENT) {
            return Err(GLU_INVALID_ENUM);
        }
        let layout =
            Layout::new(self.unpack, size[0], size[1], size[2], format, kind).map_err(glu_error)?;
        let groups = layout.unpack(data).ok_or(GLU_INVALID_VALUE)?;
        Ok(groups.iter().map(|g| [g[0], g[1], g[2], g[3]]).collect())
    }

    /// The bytes gluScaleImage reads: `width` × `height` of `format`/`kind` under GL_UNPACK_*
    /// (`None` for arguments refused).
    pub fn glu_image_bytes(
        &self,
        size: [i32; 3],
        format: u32,
        kind: u32,
        pack: bool,
    ) -> Option<usize> {
        let store = if pack { self.pack } else { self.unpack };
        Layout::new(store, size[0], size[1], size[2], format, kind)
            .ok()
            .map(|l| l.extent())
    }

    /// gluScaleImage(format, win, hin, type_in, data_in, wout, hout, type_out, data_out): 0, or
    /// the GLU error. `out` must hold the output's extent under GL_PACK_*.
    #[allow(clippy::too_many_arguments)]
    pub fn glu_scale_image(
        &mut self,
        format: u32,
        size_in: [i32; 2],
        type_in: u32,
        data: &[u8],
        size_out: [i32; 2],
        type_out: u32,
        out: &mut [u8],
    ) -> u32 {
        let mut run = || -> GluResult<()> {
            let src = self.glu_unpack([size_in[0], size_in[1], 1], format, type_in, data)?;
            if size_out.iter().any(|&n| n < 1) {
                return Err(GLU_INVALID_VALUE);
            }
            let layout = Layout::new(self.pack, size_out[0], size_out[1], 1, format, type_out)
                .map_err(glu_error)?;
            // In 16-bit units: a byte b is b · 257, a float f is ⌊65535 f⌋.
            let s16: Vec<[f64; 4]> = src
                .iter()
                .map(|g| g.map(|v| (v.clamp(0.0, 1.0) * 65535.0 + 1e-7).floor()))
                .collect();
            let (wi, hi, wo, ho) = (
                size_in[0] as usize,
                size_in[1] as usize,
                size_out[0] as usize,
                size_out[1] as usize,
            );
            let scaled = scale_16(&s16, wi, hi, wo, ho);
            let groups: Vec<[f64; 6]> = scaled
                .iter()
                .map(|v| {
                    let c = v.map(|u| match type_out {
                        // The top bits of the 16-bit value (SGI's empty_image).
                        gl::UNSIGNED_BYTE => (u / 256.0).floor() / 255.0,
                        gl::BYTE => (u / 512.0).floor() / 127.0,
                        _ => u / 65535.0,
                    });
                    // Packing sums R, G and B into a luminance: keep it in R alone.
                    if matches!(format, gl::LUMINANCE | gl::LUMINANCE_ALPHA) {
                        [c[0], 0.0, 0.0, c[3], 0.0, 0.0]
                    } else {
                        [c[0], c[1], c[2], c[3], 0.0, 0.0]
                    }
                })
                .collect();
            if layout.pack(&groups, out) {
                Ok(())
            } else {
                Err(GLU_INVALID_VALUE)
            }
        };
        run().err().unwrap_or(0)
    }

    /// gluBuild1D/2D/3DMipmaps (`levels` `None`) and gluBuild…MipmapLevels (`Some((level,
    /// base, max))`): 0, or the GLU error.
    #[allow(clippy::too_many_arguments)]
    pub fn glu_build_mipmaps(
        &mut self,
        dims: usize,
        target: u32,
        internal_format: i32,
        size: [i32; 3],
        format: u32,
        kind: u32,
        data: &[u8],
        levels: Option<(i32, i32, i32)>,
    ) -> u32 {
        let expected = match dims {
            1 => gl::TEXTURE_1D,
            3 => gl::TEXTURE_3D,
            _ => gl::TEXTURE_2D,
        };
        let cube_face =
            (gl::TEXTURE_CUBE_MAP_POSITIVE_X..=gl::TEXTURE_CUBE_MAP_NEGATIVE_Z).contains(&target);
        if target != expected && !(dims == 2 && cube_face) {
            return GLU_INVALID_ENUM;
        }
        let mut size = size;
        for n in &mut size[dims..] {
            *n = 1;
        }
        let src = match self.glu_unpack(size, format, kind, data) {
            Ok(s) => s,
            Err(e) => return e,
        };
        let unit = unit(kind);
        let round = unit.is_some();
        let scale = unit.unwrap_or(1.0);
        let mut image = Image {
            size: size.map(|n| n as usize),
            data: src.iter().map(|g| g.map(|v| v * scale)).collect(),
        };
        let (first, base, max) = match levels {
            None => {
                // The nearest powers of two, halved while too large.
                let mut to = size.map(|n| nearest_power(n) as usize);
                for n in &mut to {
                    while *n > max_side(dims) {
                        *n /= 2;
                    }
                }
                if to != image.size {
                    image = if image
                        .size
                        .iter()
                        .zip(&to)
                        .all(|(&a, &b)| a == 2 * b || a == b && a == 1)
                    {
                        image.halved(round)
                    } else {
                        image.resized(to, round)
                    };
                }
                (0, 0, i32::MAX)
            }
            Some((level, base, max)) => {
                let powers = image.size.iter().all(|n| n.is_power_of_two());
                if !powers || level < 0 || base < level || max < base {
                    return GLU_INVALID_VALUE;
                }
                (level, base, max)
            }
        };
        // Upload from canonical RGBA floats, rows tight.
        let saved = std::mem::take(&mut self.unpack);
        self.unpack.alignment = 1;
        let mut level = first;
        loop {
            if level >= base && level <= max {
                let mut bytes = Vec::with_capacity(16 * image.data.len());
                for g in &image.data {
                    for v in g {
                        bytes.extend_from_slice(&((v / scale) as f32).to_ne_bytes());
                    }
                }
                let [w, h, d] = image.size.map(|n| n as i32);
                let f = (gl::RGBA, gl::FLOAT, Some(bytes.as_slice()));
                match dims {
                    1 => self.tex_image_1d(target, level, internal_format, w, 0, f.0, f.1, f.2),
                    3 => self.tex_image_3d(
                        target,
                        level,
                        internal_format,
                        [w, h, d],
                        0,
                        f.0,
                        f.1,
                        f.2,
                    ),
                    _ => self.tex_image_2d(target, level, internal_format, w, h, 0, f.0, f.1, f.2),
                }
            }
            if image.size.iter().all(|&n| n == 1) || level >= max {
                break;
            }
            image = image.halved(round);
            level += 1;
        }
        self.unpack = saved;
        0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearest_powers_as_sgi_rounds() {
        let got: Vec<i32> = [1, 2, 3, 4, 5, 6, 7, 8, 9, 12, 100]
            .map(nearest_power)
            .to_vec();
        assert_eq!(got, [1, 2, 4, 4, 4, 8, 8, 8, 8, 16, 128]);
    }

    /// The values Mesa's libGLU gives (tests/c/gl_textures.c prints them): a 5 × 3 RGB ramp
    /// scaled down to 2 × 1 and up to 7 × 5, and a float row.
    #[test]
    fn scale_image_matches_sgi_glu() {
        let mut c = Context::new(4, 4).unwrap();
        c.pixel_store(gl::UNPACK_ALIGNMENT, 1);
        c.pixel_store(gl::PACK_ALIGNMENT, 1);
        let input: Vec<u8> = (0..45).map(|i| ((i * 37 + 11) % 256) as u8).collect();
        let mut out = vec![0u8; 6];
        let r = c.glu_scale_image(
            gl::RGB,
            [5, 3],
            gl::UNSIGNED_BYTE,
            &input,
            [2, 1],
            gl::UNSIGNED_BYTE,
            &mut out,
        );
        assert_eq!(
            (r, out.as_slice()),
            (0, &[109, 129, 131, 136, 122, 125][..])
        );
        let mut out = vec![0u8; 7 * 5 * 3];
        c.glu_scale_image(
            gl::RGB,
            [5, 3],
            gl::UNSIGNED_BYTE,
            &input,
            [7, 5],
            gl::UNSIGNED_BYTE,
            &mut out,
        );
        assert_eq!(out[..9], [47, 85, 92, 91, 129, 136, 156, 135, 135]);
        let floats: Vec<u8> = [0.0f32, 0.25, 0.5, 1.0]
            .iter()
            .flat_map(|v| v.to_ne_bytes())
            .collect();
        let mut out = vec![0u8; 12];
        c.glu_scale_image(
            gl::LUMINANCE,
            [4, 1],
            gl::FLOAT,
            &floats,
            [3, 1],
            gl::FLOAT,
            &mut out,
        );
        let v: Vec<f32> = out
            .chunks(4)
            .map(|b| f32::from_ne_bytes([b[0], b[1], b[2], b[3]]))
            .collect();
        assert!(
            (v[0] - 0.0625).abs() < 1e-5 && (v[1] - 0.37499).abs() < 1e-5,
            "{v:?}"
        );
        assert_eq!(
            c.glu_scale_image(
                gl::RGB,
                [0, 3],
                gl::UNSIGNED_BYTE,
                &input,
                [2, 1],
                gl::UNSIGNED_BYTE,
                &mut out
            ),
            GLU_INVALID_VALUE
        );
        assert_eq!(
            c.glu_scale_image(
                0x1234,
                [5, 3],
                gl::UNSIGNED_BYTE,
                &input,
                [2, 1],
                gl::UNSIGNED_BYTE,
                &mut out
            ),
            GLU_INVALID_ENUM
        );
    }

    /// A 6 × 5 image becomes 8 × 4 and its levels, texel for texel as Mesa's libGLU makes them.
    #[test]
    fn build_2d_mipmaps_matches_sgi_glu() {
        let mut c = Context::new(4, 4).unwrap();
        c.pixel_store(gl::UNPACK_ALIGNMENT, 1);
        c.pixel_store(gl::PACK_ALIGNMENT, 1);
        let img: Vec<u8> = (0..90).map(|i| ((i * 53 + 7) % 256) as u8).collect();
        let r = c.glu_build_mipmaps(
            2,
            gl::TEXTURE_2D,
            gl::RGB as i32,
            [6, 5, 1],
            gl::RGB,
            gl::UNSIGNED_BYTE,
            &img,
            None,
        );
        assert_eq!(r, 0);
        let level = |c: &mut Context, l: i32| {
            let n = c
                .tex_image_bytes(gl::TEXTURE_2D, l, gl::RGB, gl::UNSIGNED_BYTE)
                .unwrap();
            let mut out = vec![0u8; n];
            assert!(c.get_tex_image_into(gl::TEXTURE_2D, l, gl::RGB, gl::UNSIGNED_BYTE, &mut out));
            out
        };
        assert_eq!(
            level(&mut c, 0)[..10],
            [44, 97, 99, 116, 169, 68, 136, 172, 89, 106]
        );
        assert_eq!(
            level(&mut c, 1)[..8],
            [106, 159, 110, 148, 132, 117, 157, 124]
        );
        assert_eq!(level(&mut c, 2), [128, 130, 132, 128, 112, 114]);
        assert_eq!(level(&mut c, 3), [128, 121, 123]);
        assert_eq!(c.get_error(), gl::NO_ERROR);
        // Levels 1 to 2 of a 4 × 4 image given as level 1.
        let img = vec![200u8; 48];
        let r = c.glu_build_mipmaps(
            2,
            gl::TEXTURE_2D,
            gl::RGB as i32,
            [4, 4, 1],
            gl::RGB,
            gl::UNSIGNED_BYTE,
            &img,
            Some((1, 1, 2)),
        );
        assert_eq!(r, 0);
        assert_eq!(level(&mut c, 2), vec![200u8; 12]);
        let r = c.glu_build_mipmaps(
            2,
            gl::TEXTURE_2D,
            gl::RGB as i32,
            [3, 4, 1],
            gl::RGB,
            gl::UNSIGNED_BYTE,
            &img,
            Some((0, 0, 2)),
        );
        assert_eq!(r, GLU_INVALID_VALUE, "not a power of two");
        assert_eq!(
            c.glu_build_mipmaps(
                2,
                gl::TEXTURE_3D,
                gl::RGB as i32,
                [4, 4, 1],
                gl::RGB,
                gl::UNSIGNED_BYTE,
                &img,
                None
            ),
            GLU_INVALID_ENUM
        );
    }
}
