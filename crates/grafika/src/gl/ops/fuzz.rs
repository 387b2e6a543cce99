//! Random calls for fuzzing the context (`cargo xtask fuzz`): any entry of the op table with
//! arguments drawn from valid and invalid values alike — GL enums and near misses, zero,
//! negative and huge counts, NaN, infinities and ±1e30, pixel data as long as the call says or
//! shorter — from a seed, so that a failing sequence can be replayed.

use super::{Map2Call, Op, TexImage, TexSubImage, FUZZERS as OPS};
use crate::gl::consts as gl;

/// A deterministic source of choices (64-bit LCG, the high bits).
#[derive(Clone, Debug)]
pub struct Fuzz {
    state: u64,
}

impl Fuzz {
    /// The choices of `seed`.
    pub fn new(seed: u64) -> Fuzz {
        Fuzz {
            state: seed ^ 0x9E37_79B9_7F4A_7C15,
        }
    }

    /// The next 32 random bits.
    pub fn bits(&mut self) -> u32 {
        self.state = self
            .state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (self.state >> 32) as u32
    }

    /// A number below `n` (> 0).
    pub fn below(&mut self, n: usize) -> usize {
        ((u64::from(self.bits()) * n as u64) >> 32) as usize
    }

    /// One of `items`.
    pub fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        items[self.below(items.len())]
    }

    /// True `k` times in `n`.
    pub fn chance(&mut self, k: usize, n: usize) -> bool {
        self.below(n) < k
    }

    /// A random call of the op table.
    pub fn op(&mut self) -> Op {
        let make = OPS[self.below(OPS.len())];
        make(self)
    }
}

/// The enums the fuzzer draws from: the values calls take, and some they refuse.
const ENUMS: &[u32] = &[
    0,
    1,
    gl::POINTS,
    gl::LINES,
    gl::LINE_LOOP,
    gl::LINE_STRIP,
    gl::TRIANGLES,
    gl::TRIANGLE_STRIP,
    gl::TRIANGLE_FAN,
    gl::QUADS,
    gl::QUAD_STRIP,
    gl::POLYGON,
    gl::MODELVIEW,
    gl::PROJECTION,
    gl::TEXTURE,
    gl::COLOR_BUFFER_BIT,
    gl::DEPTH_BUFFER_BIT,
    gl::STENCIL_BUFFER_BIT,
    gl::DEPTH_TEST,
    gl::BLEND,
    gl::LIGHTING,
    gl::LIGHT0,
    gl::LIGHT0 + 7,
    gl::LIGHT0 + 8,
    gl::CULL_FACE,
    gl::FOG,
    gl::TEXTURE_1D,
    gl::TEXTURE_2D,
    gl::TEXTURE_GEN_S,
    gl::STENCIL_TEST,
    gl::ALPHA_TEST,
    gl::SCISSOR_TEST,
    gl::NORMALIZE,
    gl::COLOR_MATERIAL,
    gl::COLOR_LOGIC_OP,
    gl::POLYGON_STIPPLE,
    gl::LINE_STIPPLE,
    gl::POLYGON_OFFSET_FILL,
    gl::CLIP_PLANE0,
    gl::CLIP_PLANE0 + 5,
    gl::CLIP_PLANE0 + 6,
    gl::FRONT,
    gl::BACK,
    gl::FRONT_AND_BACK,
    gl::LEFT,
    gl::POINT,
    gl::LINE,
    gl::FILL,
    gl::FLAT,
    gl::SMOOTH,
    gl::CW,
    gl::CCW,
    gl::NEVER,
    gl::LESS,
    gl::EQUAL,
    gl::ALWAYS,
    gl::ZERO,
    gl::ONE,
    gl::SRC_ALPHA,
    gl::ONE_MINUS_SRC_ALPHA,
    gl::DST_COLOR,
    gl::KEEP,
    gl::REPLACE,
    gl::INCR,
    gl::INVERT,
    gl::AMBIENT,
    gl::DIFFUSE,
    gl::SPECULAR,
    gl::POSITION,
    gl::SPOT_CUTOFF,
    gl::EMISSION,
    gl::SHININESS,
    gl::AMBIENT_AND_DIFFUSE,
    gl::LIGHT_MODEL_TWO_SIDE,
    gl::FOG_MODE,
    gl::FOG_DENSITY,
    gl::LINEAR,
    gl::EXP,
    gl::EXP2,
    gl::NEAREST,
    gl::LINEAR_MIPMAP_LINEAR,
    gl::TEXTURE_MIN_FILTER,
    gl::TEXTURE_WRAP_S,
    gl::REPEAT,
    gl::CLAMP,
    gl::TEXTURE_ENV,
    gl::TEXTURE_ENV_MODE,
    gl::MODULATE,
    gl::DECAL,
    gl::RGB,
    gl::RGBA,
    gl::LUMINANCE,
    gl::ALPHA,
    gl::COLOR_INDEX,
    gl::STENCIL_INDEX,
    gl::DEPTH_COMPONENT,
    gl::BITMAP,
    gl::UNSIGNED_BYTE,
    gl::BYTE,
    gl::UNSIGNED_SHORT,
    gl::INT,
    gl::FLOAT,
    gl::UNPACK_ALIGNMENT,
    gl::UNPACK_ROW_LENGTH,
    gl::UNPACK_SKIP_ROWS,
    gl::PACK_ALIGNMENT,
    gl::COLOR,
    gl::DEPTH,
    gl::STENCIL,
    gl::ACCUM,
    gl::LOAD,
    gl::RETURN,
    gl::MULT,
    gl::COMPILE,
    gl::COMPILE_AND_EXECUTE,
    gl::RENDER,
    gl::SELECT,
    gl::FEEDBACK,
    gl::GL_3D_COLOR,
    gl::XOR,
    gl::COPY,
    gl::FUNC_ADD,
    gl::MAX,
    gl::MAP2_VERTEX_3,
    gl::MAP1_VERTEX_3,
    gl::PIXEL_MAP_I_TO_I,
    gl::RED_SCALE,
    gl::INDEX_SHIFT,
    gl::ALL_ATTRIB_BITS,
    0xFFFF,
    0xFFFF_FFFF,
];

const FLOATS: &[f64] = &[
    0.0,
    -0.0,
    1.0,
    -1.0,
    0.5,
    2.0,
    100.0,
    -100.0,
    1e30,
    -1e30,
    1e300,
    f64::MIN_POSITIVE,
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
];

/// Drawing an argument of a call.
pub trait FuzzArg: Sized {
    /// A value, valid or not.
    fn fuzz(f: &mut Fuzz) -> Self;
}

impl FuzzArg for u32 {
    fn fuzz(f: &mut Fuzz) -> u32 {
        match f.below(8) {
            0..=3 => f.pick(ENUMS),
            4 => f
                .pick(ENUMS)
                .wrapping_add(f.below(3) as u32)
                .wrapping_sub(1),
            5 => f.below(12) as u32,
            6 => f.bits(),
            _ => 1 << f.below(32),
        }
    }
}

impl FuzzArg for i32 {
    fn fuzz(f: &mut Fuzz) -> i32 {
        match f.below(6) {
            0..=2 => f.below(70) as i32 - 4,
            3 => f.pick(&[i32::MAX, i32::MIN, -1, 0, 65_536, 1 << 20]),
            4 => f.bits() as i32,
            _ => f.below(8) as i32,
        }
    }
}

impl FuzzArg for u16 {
    fn fuzz(f: &mut Fuzz) -> u16 {
        f.bits() as u16
    }
}

impl FuzzArg for u8 {
    fn fuzz(f: &mut Fuzz) -> u8 {
        f.bits() as u8
    }
}

impl FuzzArg for bool {
    fn fuzz(f: &mut Fuzz) -> bool {
        f.chance(1, 2)
    }
}

impl FuzzArg for f64 {
    fn fuzz(f: &mut Fuzz) -> f64 {
        if f.chance(1, 2) {
            f.pick(FLOATS)
        } else {
            f64::from(f.bits() as i32) / f64::from(1 << f.below(28))
        }
    }
}

impl FuzzArg for f32 {
    fn fuzz(f: &mut Fuzz) -> f32 {
        f64::fuzz(f) as f32
    }
}

impl<T: FuzzArg, const N: usize> FuzzArg for [T; N] {
    fn fuzz(f: &mut Fuzz) -> [T; N] {
        std::array::from_fn(|_| T::fuzz(f))
    }
}

/// A length: mostly small, sometimes large.
fn length(f: &mut Fuzz) -> usize {
    match f.below(8) {
        0 => 0,
        1..=4 => f.below(64),
        5 | 6 => f.below(4096),
        _ => f.below(70_000),
    }
}

impl FuzzArg for Vec<u8> {
    fn fuzz(f: &mut Fuzz) -> Vec<u8> {
        let n = length(f);
        let fill = f.bits() as u8;
        (0..n)
            .map(|i| if i % 7 == 0 { f.bits() as u8 } else { fill })
            .collect()
    }
}

impl FuzzArg for Vec<f64> {
    fn fuzz(f: &mut Fuzz) -> Vec<f64> {
        let n = length(f).min(400);
        (0..n).map(|_| f64::fuzz(f)).collect()
    }
}

impl FuzzArg for Vec<u32> {
    fn fuzz(f: &mut Fuzz) -> Vec<u32> {
        let n = f.below(6);
        (0..n)
            .map(|_| {
                if f.chance(3, 4) {
                    f.below(8) as u32
                } else {
                    u32::fuzz(f)
                }
            })
            .collect()
    }
}

/// A texture size: mostly small powers of two, sometimes anything.
fn texture_side(f: &mut Fuzz) -> i32 {
    match f.below(6) {
        0..=3 => 1 << f.below(7),
        4 => f.below(70) as i32 - 2,
        _ => i32::fuzz(f),
    }
}

impl FuzzArg for TexImage {
    fn fuzz(f: &mut Fuzz) -> TexImage {
        let size = [texture_side(f), texture_side(f), 1 + f.below(2) as i32];
        // As long as the call says for RGBA bytes, or anything.
        let whole = size
            .iter()
            .map(|s| (*s).clamp(0, 64) as usize)
            .product::<usize>()
            * 4;
        let data = match f.below(4) {
            0 => None,
            1 => Some(Vec::<u8>::fuzz(f)),
            _ => Some(vec![f.bits() as u8; whole]),
        };
        TexImage {
            target: f.pick(&[
                gl::TEXTURE_1D,
                gl::TEXTURE_2D,
                gl::TEXTURE_3D,
                gl::PROXY_TEXTURE_2D,
                0,
            ]),
            level: f.pick(&[0, 0, 0, 1, 2, -1, 40]),
            internal_format: f.pick(&[
                4,
                3,
                1,
                gl::RGBA as i32,
                gl::RGB as i32,
                gl::LUMINANCE as i32,
                gl::ALPHA as i32,
                0,
                7,
            ]),
            size,
            border: f.pick(&[0, 0, 0, 1, 2]),
            format: f.pick(&[
                gl::RGBA,
                gl::RGB,
                gl::LUMINANCE,
                gl::ALPHA,
                gl::COLOR_INDEX,
                0,
            ]),
            kind: f.pick(&[
                gl::UNSIGNED_BYTE,
                gl::FLOAT,
                gl::BITMAP,
                gl::UNSIGNED_SHORT,
                0,
            ]),
            data,
        }
    }
}

impl FuzzArg for TexSubImage {
    fn fuzz(f: &mut Fuzz) -> TexSubImage {
        let t = TexImage::fuzz(f);
        TexSubImage {
            target: t.target,
            level: t.level,
            offset: [i32::fuzz(f) % 70, i32::fuzz(f) % 70, 0],
            size: t.size,
            format: t.format,
            kind: t.kind,
            data: t.data.unwrap_or_default(),
        }
    }
}

impl FuzzArg for Map2Call {
    fn fuzz(f: &mut Fuzz) -> Map2Call {
        Map2Call {
            target: f.pick(&[
                gl::MAP2_VERTEX_3,
                gl::MAP2_VERTEX_4,
                gl::MAP2_COLOR_4,
                gl::MAP1_VERTEX_3,
                0,
            ]),
            u: [f64::fuzz(f), f64::fuzz(f)],
            u_layout: [f.below(20) as i32 - 2, f.below(10) as i32 - 1],
            v: [f64::fuzz(f), f64::fuzz(f)],
            v_layout: [f.below(40) as i32 - 2, f.below(10) as i32 - 1],
            points: Vec::<f64>::fuzz(f),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gl::ops::TABLE;

    #[test]
    fn every_entry_can_be_drawn() {
        assert_eq!(OPS.len(), TABLE.len());
        for (k, make) in OPS.iter().enumerate() {
            let op = make(&mut Fuzz::new(k as u64));
            assert_eq!(op.info().name, TABLE[k].name);
        }
    }
}
