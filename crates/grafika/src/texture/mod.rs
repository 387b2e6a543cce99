//! Texture images and their sampling, as OpenGL 1.3 specifies them (section 3.8): the wrap modes
//! (3.8.7), minification and magnification with the level of detail λ (3.8.8–3.8.9), the
//! mipmap level choice, and the texture functions of glTexEnv (3.8.13, [`mod@env`]).
//!
//! A texture is a stack of images, level 0 the largest; each texel is kept as four floats in
//! [0, 1] with the image's base format (which components it has). Sampling works on the
//! texture coordinates s, t, r scaled by the image's size: u = w·s, v = h·t, w = d·r.
//!
//! - **Wrap** (per coordinate): `Repeat` keeps the fractional part; `Clamp` clamps the
//!   coordinate to [0, 1] and lets linear filtering reach the border colour beyond the edge
//!   texels; `ClampToEdge` clamps to [1/2N, 1 − 1/2N], so only edge texels are used;
//!   `ClampToBorder` clamps to [−1/2N, 1 + 1/2N], so the border colour takes over fully;
//!   `MirroredRepeat` (1.4) reflects every other repetition.
//! - **Nearest**: the texel whose cell holds (u, v, w); **linear**: the 2 × 2 (× 2) texels
//!   around (u − ½, v − ½, w − ½), weighted by the fractional parts; a texel outside the image
//!   under `Clamp` or `ClampToBorder` is the border colour.
//! - **λ** = log₂ ρ, ρ the larger of the lengths of ∂(u, v, w)/∂x and ∂(u, v, w)/∂y, clamped to
//!   [min LOD, max LOD]. λ ≤ c magnifies (c = ½ when magnifying linearly and minifying with a
//!   `NEAREST_MIPMAP_*` filter, else 0), λ > c minifies.
//! - **Mipmaps**: `*_MIPMAP_NEAREST` samples level d = base for λ ≤ ½, ⌈base + λ + ½⌉ − 1
//!   up to q; `*_MIPMAP_LINEAR` blends levels ⌊base + λ⌋ and the next by the fraction of λ; q is
//!   the smaller of the max level and the last level the base's size allows.

pub mod combine;
pub mod env;
mod mipmap;
pub(crate) mod sample;
pub use sample::lambda;

use crate::error::{Error, Result};

/// Which components an image has (its base internal format).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Base {
    /// A.
    Alpha,
    /// L (red, green and blue alike).
    Luminance,
    /// L and A.
    LuminanceAlpha,
    /// I (all four alike).
    Intensity,
    /// R, G, B.
    Rgb,
    /// R, G, B, A.
    Rgba,
}

impl Base {
    /// The base format of a texture internal format of OpenGL 1.3's table 3.16 (also the
    /// legacy 1, 2, 3, 4), and the bits it keeps per component: 8 for the sized formats of at
    /// most 8 bits and the unsized ones, 16 for the larger (kept as 16-bit values); `None`
    /// for a value that is not an internal format.
    pub fn of_internal_format(format: i32) -> Option<(Base, u32)> {
        use crate::gl::consts as gl;
        let Ok(f) = u32::try_from(format) else {
            return None;
        };
        Some(match f {
            // The generic compressed formats (OpenGL 1.3 §3.8.3) are kept uncompressed, as
            // their base formats: an implementation may choose not to compress.
            gl::COMPRESSED_ALPHA => (Base::Alpha, 8),
            gl::COMPRESSED_LUMINANCE => (Base::Luminance, 8),
            gl::COMPRESSED_LUMINANCE_ALPHA => (Base::LuminanceAlpha, 8),
            gl::COMPRESSED_INTENSITY => (Base::Intensity, 8),
            gl::COMPRESSED_RGB => (Base::Rgb, 8),
            gl::COMPRESSED_RGBA => (Base::Rgba, 8),
            1 | gl::LUMINANCE | gl::LUMINANCE4 | gl::LUMINANCE8 => (Base::Luminance, 8),
            gl::LUMINANCE12 | gl::LUMINANCE16 => (Base::Luminance, 16),
            2
            | gl::LUMINANCE_ALPHA
            | gl::LUMINANCE4_ALPHA4
            | gl::LUMINANCE6_ALPHA2
            | gl::LUMINANCE8_ALPHA8 => (Base::LuminanceAlpha, 8),
            gl::LUMINANCE12_ALPHA4 | gl::LUMINANCE12_ALPHA12 | gl::LUMINANCE16_ALPHA16 => {
                (Base::LuminanceAlpha, 16)
            }
            gl::ALPHA | gl::ALPHA4 | gl::ALPHA8 => (Base::Alpha, 8),
            gl::ALPHA12 | gl::ALPHA16 => (Base::Alpha, 16),
            gl::INTENSITY | gl::INTENSITY4 | gl::INTENSITY8 => (Base::Intensity, 8),
            gl::INTENSITY12 | gl::INTENSITY16 => (Base::Intensity, 16),
            3 | gl::RGB | gl::R3_G3_B2 | gl::RGB4 | gl::RGB5 | gl::RGB8 => (Base::Rgb, 8),
            gl::RGB10 | gl::RGB12 | gl::RGB16 => (Base::Rgb, 16),
            4 | gl::RGBA | gl::RGBA2 | gl::RGBA4 | gl::RGB5_A1 | gl::RGBA8 => (Base::Rgba, 8),
            gl::RGB10_A2 | gl::RGBA12 | gl::RGBA16 => (Base::Rgba, 16),
            _ => return None,
        })
    }

    /// A texel of this base format from a pixel group's R, G, B, A (after pixel transfer,
    /// luminance already in R): the format's components kept, clamped to [0, 1] and rounded to
    /// `bits`; the others 0 (colour) and 1 (alpha). L and I are taken from R (table 3.15).
    pub fn texel(self, rgba: [f64; 4], bits: u32) -> [f32; 4] {
        self.select(rgba.map(|v| quantized(v, bits)))
    }

    /// The texel of quantized RGBA components: the ones the base format keeps, the others 0
    /// (colour) or 1 (alpha) — luminance and intensity taken from red. Also the border colour
    /// as a texel (OpenGL 1.3 §3.8.5: taken as the internal format takes an image's colours).
    #[inline]
    pub fn select(self, [r, g, b, a]: [f32; 4]) -> [f32; 4] {
        match self {
            Base::Alpha => [0.0, 0.0, 0.0, a],
            Base::Luminance => [r, r, r, 1.0],
            Base::LuminanceAlpha => [r, r, r, a],
            Base::Intensity => [r; 4],
            Base::Rgb => [r, g, b, 1.0],
            Base::Rgba => [r, g, b, a],
        }
    }
}

/// `v` clamped to [0, 1] and rounded to the nearest of the 2^bits levels a component of that
/// many bits holds.
pub fn quantized(v: f64, bits: u32) -> f32 {
    let max = f64::from((1u32 << bits) - 1);
    ((v.clamp(0.0, 1.0) * max).round() / max) as f32
}

impl Image {
    /// The image glTexImage makes of a client image: `layout` ([`crate::pixels`]) read from
    /// `data` and converted to `internal_format`. The GL error as `Err`: GL_INVALID_VALUE for
    /// an internal format not in the table, a size not a power of two (OpenGL 1.3 has no
    /// others) or an empty image; the layout's own error for a bad format or type; a `data`
    /// too short for the layout is GL_INVALID_OPERATION.
    pub fn from_client(
        internal_format: i32,
        layout: &crate::pixels::Layout,
        sizes: [u32; 3],
        data: &[u8],
    ) -> std::result::Result<Image, u32> {
        use crate::gl::consts as gl;
        let (base, bits) = Base::of_internal_format(internal_format).ok_or(gl::INVALID_VALUE)?;
        if sizes.iter().any(|&n| n == 0 || !n.is_power_of_two()) {
            return Err(gl::INVALID_VALUE);
        }
        let groups = layout.unpack(data).ok_or(gl::INVALID_OPERATION)?;
        let texels = groups
            .iter()
            .map(|g| base.texel([g[0], g[1], g[2], g[3]], bits))
            .collect();
        let mut img = Image::new(sizes[0], sizes[1], sizes[2], base, texels)
            .map_err(|_| gl::INVALID_VALUE)?;
        img.internal_format = internal_format;
        Ok(img)
    }
}

/// What happens to a texture coordinate outside [0, 1].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Wrap {
    /// GL_REPEAT.
    Repeat,
    /// GL_CLAMP.
    Clamp,
    /// GL_CLAMP_TO_EDGE.
    ClampToEdge,
    /// GL_CLAMP_TO_BORDER.
    ClampToBorder,
    /// GL_MIRRORED_REPEAT.
    MirroredRepeat,
}

/// A minification or magnification filter.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Filter {
    /// GL_NEAREST.
    Nearest,
    /// GL_LINEAR.
    Linear,
    /// GL_NEAREST_MIPMAP_NEAREST.
    NearestMipmapNearest,
    /// GL_LINEAR_MIPMAP_NEAREST.
    LinearMipmapNearest,
    /// GL_NEAREST_MIPMAP_LINEAR.
    NearestMipmapLinear,
    /// GL_LINEAR_MIPMAP_LINEAR.
    LinearMipmapLinear,
}

impl Filter {
    /// Whether it uses mipmaps.
    pub fn mipmapped(self) -> bool {
        !matches!(self, Filter::Nearest | Filter::Linear)
    }

    /// The filter within one level: nearest or linear.
    fn within_level(self) -> Filter {
        match self {
            Filter::Nearest | Filter::NearestMipmapNearest | Filter::NearestMipmapLinear => {
                Filter::Nearest
            }
            _ => Filter::Linear,
        }
    }
}

/// One image of a texture: `width × height × depth` texels, row by row from t = 0, slice by
/// slice from r = 0.
#[derive(Clone, Debug, PartialEq)]
pub struct Image {
    /// Width.
    pub width: u32,
    /// Height (1 for a 1D texture).
    pub height: u32,
    /// Depth (1 for 1D and 2D).
    pub depth: u32,
    /// Its base format.
    pub base: Base,
    /// RGBA per texel, in [0, 1]; the components the base format lacks are 0 (colour) or 1
    /// (alpha).
    pub texels: Vec<[f32; 4]>,
    /// The internal format it was specified with (GL_TEXTURE_INTERNAL_FORMAT).
    pub internal_format: i32,
}

impl Image {
    /// An image of these sizes from its texels (`width · height · depth` of them).
    pub fn new(
        width: u32,
        height: u32,
        depth: u32,
        base: Base,
        texels: Vec<[f32; 4]>,
    ) -> Result<Image> {
        let n = u64::from(width) * u64::from(height) * u64::from(depth);
        if width == 0 || height == 0 || depth == 0 || n != texels.len() as u64 {
            return Err(Error::Invalid {
                what: "texture image",
                detail: format!(
                    "{width} × {height} × {depth} needs that many texels, not {}",
                    texels.len()
                ),
            });
        }
        use crate::gl::consts as gl;
        let internal_format = match base {
            Base::Alpha => gl::ALPHA,
            Base::Luminance => gl::LUMINANCE,
            Base::LuminanceAlpha => gl::LUMINANCE_ALPHA,
            Base::Intensity => gl::INTENSITY,
            Base::Rgb => gl::RGB,
            Base::Rgba => gl::RGBA,
        } as i32;
        Ok(Image {
            width,
            height,
            depth,
            base,
            texels,
            internal_format,
        })
    }

    #[inline]
    fn texel(&self, i: i64, j: i64, k: i64) -> [f32; 4] {
        self.texels[((k * i64::from(self.height) + j) * i64::from(self.width) + i) as usize]
    }
}

/// How a texture is sampled (glTexParameter).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// GL_TEXTURE_MIN_FILTER (initially NEAREST_MIPMAP_LINEAR).
    pub min_filter: Filter,
    /// GL_TEXTURE_MAG_FILTER: Nearest or Linear (initially LINEAR).
    pub mag_filter: Filter,
    /// GL_TEXTURE_WRAP_S, _T, _R (initially REPEAT).
    pub wrap: [Wrap; 3],
    /// GL_TEXTURE_BORDER_COLOR (initially transparent black).
    pub border: [f32; 4],
    /// GL_TEXTURE_MIN_LOD and MAX_LOD (initially −1000 and 1000).
    pub lod: (f32, f32),
    /// GL_TEXTURE_BASE_LEVEL and MAX_LEVEL (initially 0 and 1000).
    pub levels: (u32, u32),
    /// GL_GENERATE_MIPMAP (initially false): a change to the base level derives the levels
    /// above it ([`Texture::generate_mipmaps`]).
    pub generate_mipmap: bool,
}

impl Default for Params {
    fn default() -> Params {
        Params {
            min_filter: Filter::NearestMipmapLinear,
            mag_filter: Filter::Linear,
            wrap: [Wrap::Repeat; 3],
            border: [0.0; 4],
            lod: (-1000.0, 1000.0),
            levels: (0, 1000),
            generate_mipmap: false,
        }
    }
}

/// How many coordinates a texture uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Dims {
    /// s.
    One,
    /// s, t.
    Two,
    /// s, t, r.
    Three,
    /// A cube map (GL_TEXTURE_CUBE_MAP): six square 2D faces, in the order +X, −X, +Y, −Y,
    /// +Z, −Z, the direction (s, t, r) choosing the face and the point on it; level `l` of
    /// face `f` is `levels[6·l + f]`.
    Cube,
}

impl Dims {
    /// How many of s, t, r it uses.
    pub fn coordinates(self) -> usize {
        match self {
            Dims::One => 1,
            Dims::Two => 2,
            Dims::Three | Dims::Cube => 3,
        }
    }
}

/// The cube face a direction points at and the face's (s, t) (OpenGL 1.3 table 3.19): the
/// major axis (x before y before z on ties), s = (s_c/|m| + 1)/2, t = (t_c/|m| + 1)/2.
pub fn cube_face(str: [f32; 3]) -> (usize, [f32; 2]) {
    let [x, y, z] = str;
    let (ax, ay, az) = (x.abs(), y.abs(), z.abs());
    let (face, sc, tc, m) = if ax >= ay && ax >= az {
        if x >= 0.0 {
            (0, -z, -y, ax)
        } else {
            (1, z, -y, ax)
        }
    } else if ay >= az {
        if y >= 0.0 {
            (2, x, z, ay)
        } else {
            (3, x, -z, ay)
        }
    } else if z >= 0.0 {
        (4, x, -y, az)
    } else {
        (5, -x, -y, az)
    };
    if m.is_nan() || m <= 0.0 || m.is_infinite() {
        return (0, [0.5, 0.5]);
    }
    (face, [(sc / m + 1.0) / 2.0, (tc / m + 1.0) / 2.0])
}

/// A texture: its images by level and how it is sampled.
#[derive(Clone, Debug, PartialEq)]
pub struct Texture {
    /// 1D, 2D or 3D.
    pub dims: Dims,
    /// Level 0 first; `None` for a level not specified.
    pub levels: Vec<Option<Image>>,
    /// The sampling parameters.
    pub params: Params,
}

impl Texture {
    /// An empty texture of `dims` coordinates with the initial parameters.
    pub fn new(dims: Dims) -> Texture {
        Texture {
            dims,
            levels: Vec::new(),
            params: Params::default(),
        }
    }

    /// How many images a level has: 6 for a cube map, else 1.
    pub fn faces(&self) -> usize {
        if self.dims == Dims::Cube {
            6
        } else {
            1
        }
    }

    /// The image of `level` (of cube face `face`), if it is specified.
    pub fn image(&self, level: u32, face: usize) -> Option<&Image> {
        let k = (level as usize)
            .checked_mul(self.faces())?
            .checked_add(face)?;
        self.levels.get(k)?.as_ref()
    }

    /// The image of the base level (GL_TEXTURE_BASE_LEVEL; a cube map's +X face), if it is
    /// specified.
    pub fn base_image(&self) -> Option<&Image> {
        self.image(self.params.levels.0, 0)
    }

    /// The last level q that mipmapping may use: the base level plus log₂ of its largest side,
    /// no more than the max level.
    pub fn last_level(&self) -> u32 {
        let base = self.params.levels.0;
        let Some(img) = self.base_image() else {
            return base;
        };
        let side = img.width.max(img.height).max(img.depth);
        (base + (31 - side.leading_zeros())).min(self.params.levels.1)
    }

    /// Whether it can be sampled: its base level exists (for a cube map, six square faces of
    /// one size and format) and, when the minification filter uses mipmaps, every level from
    /// base to q exists with halved sizes (the spec's completeness).
    pub fn is_complete(&self) -> bool {
        let base = self.params.levels.0;
        let Some(first) = self.base_image() else {
            return false;
        };
        let cube = self.dims == Dims::Cube;
        if cube && first.width != first.height {
            return false;
        }
        let same = |img: Option<&Image>, w: u32, h: u32, d: u32| {
            img.is_some_and(|i| {
                i.width == w && i.height == h && i.depth == d && i.base == first.base
            })
        };
        let (mut w, mut h, mut d) = (first.width, first.height, first.depth);
        let last = if self.params.min_filter.mipmapped() {
            self.last_level()
        } else {
            base
        };
        for level in base..=last {
            if level > base {
                (w, h, d) = ((w / 2).max(1), (h / 2).max(1), (d / 2).max(1));
            }
            if !(0..self.faces()).all(|f| same(self.image(level, f), w, h, d)) {
                return false;
            }
        }
        true
    }
}

#[cfg(test)]
mod tests;
