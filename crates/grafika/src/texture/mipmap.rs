//! Automatic mipmap generation (GL_GENERATE_MIPMAP, SGIS_generate_mipmap, core in OpenGL 1.4):
//! when the base level of a texture changes, every level above it up to the 1 × 1 (or
//! GL_TEXTURE_MAX_LEVEL) is derived again, each from the one below by a box filter — the mean
//! of the 2 × 2 (2 × 2 × 2 for 3D, 2 for 1D) texels a texel covers; a side of 1 stays 1.

use super::{Base, Image, Texture};

impl Image {
    /// The next smaller mipmap level: each side halved (at least 1), each texel the mean of
    /// the texels of this image it covers, quantized as the internal format stores it.
    pub fn halved(&self) -> Image {
        let (w, h, d) = (self.width, self.height, self.depth);
        let half = |n: u32| (n / 2).max(1);
        let (nw, nh, nd) = (half(w), half(h), half(d));
        // The source indices a destination index covers along one axis.
        let span = |i: u32, n: u32| if n > 1 { [2 * i, 2 * i + 1] } else { [i, i] };
        let (base, bits) = Base::of_internal_format(self.internal_format).unwrap_or((self.base, 8));
        let mut texels = Vec::with_capacity((nw * nh * nd) as usize);
        for z in 0..nd {
            for y in 0..nh {
                for x in 0..nw {
                    let mut sum = [0.0f64; 4];
                    let mut count = 0.0;
                    for sz in span(z, d) {
                        for sy in span(y, h) {
                            for sx in span(x, w) {
                                let t = self.texels[((sz * h + sy) * w + sx) as usize];
                                for (s, v) in sum.iter_mut().zip(t) {
                                    *s += f64::from(v);
                                }
                                count += 1.0;
                            }
                        }
                    }
                    texels.push(base.texel(sum.map(|s| s / count), bits));
                }
            }
        }
        Image {
            width: nw,
            height: nh,
            depth: nd,
            base: self.base,
            texels,
            internal_format: self.internal_format,
        }
    }
}

impl Texture {
    /// Derives the levels above the base level of cube face `face` (0 unless a cube map) from
    /// it, up to the 1 × 1 level or GL_TEXTURE_MAX_LEVEL, whichever comes first; nothing when
    /// the base level is not specified.
    pub fn generate_mipmaps(&mut self, face: usize) {
        let (base_level, max_level) = self.params.levels;
        let faces = self.faces();
        let slot = |level: u32| level as usize * faces + face;
        let Some(mut image) = self.levels.get(slot(base_level)).cloned().flatten() else {
            return;
        };
        let mut level = base_level;
        let one = |i: &Image| i.width == 1 && i.height == 1 && i.depth == 1;
        while !one(&image) && level < max_level {
            image = image.halved();
            level += 1;
            let k = slot(level);
            if self.levels.len() <= k {
                self.levels.resize(k + 1, None);
            }
            self.levels[k] = Some(image.clone());
        }
    }
}
