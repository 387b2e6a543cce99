//! Per-fragment operations (OpenGL 1.5 §4.1): pixel ownership and scissor (folded into the
//! rectangle a primitive may touch), the alpha test, the stencil test with its updates, the
//! depth test with its comparison and write mask, and blending with glBlendFunc's factors; then
//! the colour is stored, rounded to 8 bits. Fog (§3.10) comes before them, where the primitive's
//! colour is computed.

use super::state::{BlendEquation, BlendFactor, Compare, Fog, LogicOp, State, Stencil};
use crate::color::Rgba8;
use crate::light::Rgba;

/// Where fragments go: a band of rows of the colour and depth buffers.
pub(crate) struct Target<'a> {
    pub(crate) color: &'a mut [Rgba8],
    pub(crate) depth: &'a mut [f32],
    /// The stencil rows (empty when the framebuffer has none).
    pub(crate) stencil: &'a mut [u8],
    /// Pixels per row.
    pub(crate) width: usize,
    /// The first row of the band.
    pub(crate) row0: i32,
    /// The pixels fragments may touch: [x0, x1) × [y0, y1), inside the band, the framebuffer
    /// and the scissor box.
    pub(crate) x0: i32,
    pub(crate) x1: i32,
    pub(crate) y0: i32,
    pub(crate) y1: i32,
    /// The polygon stipple, which filled triangles test before anything else.
    pub(crate) stipple: Option<crate::raster::pattern::Stipple>,
}

/// The fragment operations chosen from the state once per draw call.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Ops {
    /// glAlphaFunc; `Always` when the test is off.
    pub(crate) alpha: (Compare, f32),
    pub(crate) depth: Compare,
    pub(crate) depth_write: bool,
    pub(crate) blend: (BlendFactor, BlendFactor),
    /// glBlendEquation; `Add` when blending is off.
    pub(crate) equation: BlendEquation,
    /// glBlendColor.
    pub(crate) constant: [f32; 4],
    /// glLogicOp when GL_COLOR_LOGIC_OP is on (blending is then skipped).
    pub(crate) logic_op: Option<LogicOp>,
    /// glColorMask.
    pub(crate) color_mask: [bool; 4],
    /// The stencil test, when enabled and the framebuffer has a stencil buffer.
    pub(crate) stencil: Option<Stencil>,
    /// Fog, applied by the rasterizers to the colours they compute.
    pub(crate) fog: Option<Fog>,
}

impl Ops {
    /// The operations for `s` on a framebuffer with (`has_stencil`) or without a stencil
    /// buffer, and the two path flags: depth test on, and the general path (alpha test,
    /// stencil test, blending).
    pub(crate) fn from_state(s: &State, has_stencil: bool) -> (Ops, bool, bool) {
        let stencil = s.stencil.filter(|_| has_stencil);
        let ops = Ops {
            alpha: s.alpha_test.unwrap_or((Compare::Always, 0.0)),
            depth: s.depth_test.unwrap_or(Compare::Always),
            depth_write: s.depth_write && s.depth_test.is_some(),
            blend: s.blend.unwrap_or((BlendFactor::One, BlendFactor::Zero)),
            equation: if s.blend.is_some() {
                s.blend_equation
            } else {
                BlendEquation::Add
            },
            constant: s.blend_color,
            logic_op: s.logic_op,
            color_mask: s.color_mask,
            stencil,
            fog: s.fog,
        };
        // The second flag selects the general path (with blending off its factors are ONE,
        // ZERO, which leave the colour exactly as it is).
        (
            ops,
            s.depth_test.is_some(),
            s.blend.is_some()
                || s.alpha_test.is_some()
                || stencil.is_some()
                || s.logic_op.is_some()
                || s.color_mask != [true; 4],
        )
    }

    /// The colour `c` fogged at fog coordinate `coord`, when fog is on.
    #[inline(always)]
    pub(crate) fn fogged(&self, c: Rgba, coord: f32) -> Rgba {
        match &self.fog {
            Some(f) => f.apply(c, coord),
            None => c,
        }
    }
}

#[inline]
fn to_byte(v: f32) -> u8 {
    // v · 255 rounded to nearest, ties to even, as llvmpipe rounds: adding and taking away 2²³
    // leaves a float below 2²³ in magnitude rounded to an integer in the default rounding mode
    // (larger ones are integers already). The float-to-integer `as` then saturates and sends
    // NaN to 0, which is the clamp to [0, 1].
    ((v * 255.0 + MAGIC) - MAGIC) as u8
}

/// 2²³: see [`to_byte`].
const MAGIC: f32 = 8_388_608.0;

/// The four components of `c` stored as bytes, each exactly as [`to_byte`] stores it — on
/// x86-64 in one SSE2 vector (the same multiply, add and subtract in each lane; the clamp to
/// [0, 255] by MAXPS with zero second, which turns NaN into 0, then MINPS; the conversion of
/// the resulting integers is exact).
#[inline(always)]
pub(crate) fn to_rgba8(c: Rgba) -> Rgba8 {
    #[cfg(target_arch = "x86_64")]
    {
        use std::arch::x86_64::*;
        // SAFETY: SSE2 is part of x86-64's baseline, so these instructions exist on every
        // x86-64 processor; none of them touches memory.
        let [r, g, b, a] = unsafe {
            let v = _mm_set_ps(c[3], c[2], c[1], c[0]);
            let v = _mm_mul_ps(v, _mm_set1_ps(255.0));
            let v = _mm_sub_ps(_mm_add_ps(v, _mm_set1_ps(MAGIC)), _mm_set1_ps(MAGIC));
            let v = _mm_min_ps(_mm_max_ps(v, _mm_setzero_ps()), _mm_set1_ps(255.0));
            let i = _mm_cvttps_epi32(v);
            let bytes = _mm_packus_epi16(_mm_packs_epi32(i, i), i);
            _mm_cvtsi128_si32(bytes).to_le_bytes()
        };
        Rgba8::new(r, g, b, a)
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        Rgba8::new(to_byte(c[0]), to_byte(c[1]), to_byte(c[2]), to_byte(c[3]))
    }
}

fn factor(f: BlendFactor, src: Rgba, dst: Rgba, k: [f32; 4]) -> [f32; 4] {
    match f {
        BlendFactor::ConstantColor => k,
        BlendFactor::OneMinusConstantColor => k.map(|v| 1.0 - v),
        BlendFactor::ConstantAlpha => [k[3]; 4],
        BlendFactor::OneMinusConstantAlpha => [1.0 - k[3]; 4],
        BlendFactor::Zero => [0.0; 4],
        BlendFactor::One => [1.0; 4],
        BlendFactor::SrcColor => src,
        BlendFactor::OneMinusSrcColor => src.map(|v| 1.0 - v),
        BlendFactor::DstColor => dst,
        BlendFactor::OneMinusDstColor => dst.map(|v| 1.0 - v),
        BlendFactor::SrcAlpha => [src[3]; 4],
        BlendFactor::OneMinusSrcAlpha => [1.0 - src[3]; 4],
        BlendFactor::DstAlpha => [dst[3]; 4],
        BlendFactor::OneMinusDstAlpha => [1.0 - dst[3]; 4],
        BlendFactor::SrcAlphaSaturate => {
            let f = src[3].min(1.0 - dst[3]);
            [f, f, f, 1.0]
        }
    }
}

/// glBlendFunc and glBlendEquation: src·S + dst·D (or their difference, minimum, maximum),
/// clamped.
pub(crate) fn blend(ops: &Ops, src: Rgba, dst: Rgba8) -> Rgba {
    let d = [dst.r, dst.g, dst.b, dst.a].map(|v| f32::from(v) / 255.0);
    let s = src;
    let k = ops.constant;
    let (fs, fd) = (factor(ops.blend.0, s, d, k), factor(ops.blend.1, s, d, k));
    std::array::from_fn(|i| {
        let v = match ops.equation {
            BlendEquation::Add => s[i] * fs[i] + d[i] * fd[i],
            BlendEquation::Subtract => s[i] * fs[i] - d[i] * fd[i],
            BlendEquation::ReverseSubtract => d[i] * fd[i] - s[i] * fs[i],
            BlendEquation::Min => s[i].min(d[i]),
            BlendEquation::Max => s[i].max(d[i]),
        };
        v.clamp(0.0, 1.0)
    })
}

impl Target<'_> {
    /// Runs the fragment operations for the fragment at (x, y) with window depth z; the caller
    /// guarantees (x, y) is inside the target's rectangle.
    #[inline(always)]
    pub(crate) fn fragment<const DEPTH: bool, const BLEND: bool>(
        &mut self,
        ops: &Ops,
        x: i32,
        y: i32,
        z: f32,
        color: Rgba,
    ) {
        let i = (y - self.row0) as usize * self.width + x as usize;
        self.fragment_at::<DEPTH, BLEND>(ops, i, z, color);
    }

    /// The index of pixel (x, y) in the band's buffers.
    #[inline(always)]
    pub(crate) fn index(&self, x: i32, y: i32) -> usize {
        (y - self.row0) as usize * self.width + x as usize
    }

    /// [`Target::fragment`] at a buffer index.
    #[inline(always)]
    pub(crate) fn fragment_at<const DEPTH: bool, const BLEND: bool>(
        &mut self,
        ops: &Ops,
        i: usize,
        z: f32,
        color: Rgba,
    ) {
        self.fragment_by::<DEPTH, BLEND>(ops, i, z, color, |z, stored| ops.depth.passes(z, stored));
    }

    /// [`Target::fragment_at`] with the depth test `depth_passes` (incoming, stored) — the
    /// function of `ops.depth`, given by a caller that chose it once for many fragments.
    #[inline(always)]
    pub(crate) fn fragment_by<const DEPTH: bool, const BLEND: bool>(
        &mut self,
        ops: &Ops,
        i: usize,
        z: f32,
        color: Rgba,
        depth_passes: impl Fn(f32, f32) -> bool,
    ) {
        if BLEND && !ops.alpha.0.passes(color[3], ops.alpha.1) {
            return;
        }
        match &ops.stencil {
            Some(st) if BLEND => {
                // The stencil test, then the depth test; each outcome updates the stencil.
                let s = self.stencil[i];
                if !st.passes(s) {
                    self.stencil[i] = st.update(st.fail, s);
                    return;
                }
                if DEPTH && !depth_passes(z, self.depth[i]) {
                    self.stencil[i] = st.update(st.depth_fail, s);
                    return;
                }
                self.stencil[i] = st.update(st.pass, s);
            }
            _ => {
                if DEPTH && !depth_passes(z, self.depth[i]) {
                    return;
                }
            }
        }
        if DEPTH && ops.depth_write {
            self.depth[i] = z;
        }
        if !BLEND {
            self.color[i] = to_rgba8(color);
            return;
        }
        let dst = self.color[i];
        let out = match ops.logic_op {
            // The logic op works on the stored bits, and replaces blending (§4.1.10).
            Some(op) => {
                let s = color.map(to_byte);
                Rgba8::new(
                    op.apply(s[0], dst.r),
                    op.apply(s[1], dst.g),
                    op.apply(s[2], dst.b),
                    op.apply(s[3], dst.a),
                )
            }
            None => to_rgba8(blend(ops, color, dst)),
        };
        let m = ops.color_mask;
        self.color[i] = Rgba8::new(
            if m[0] { out.r } else { dst.r },
            if m[1] { out.g } else { dst.g },
            if m[2] { out.b } else { dst.b },
            if m[3] { out.a } else { dst.a },
        );
    }

    /// Whether (x, y) may be written.
    #[inline]
    pub(crate) fn owns(&self, x: i32, y: i32) -> bool {
        x >= self.x0 && x < self.x1 && y >= self.y0 && y < self.y1
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_vector_store_rounds_as_the_scalar_one() {
        // Every 4099th bit pattern (all signs, exponents, NaNs and infinities among them) and
        // the values around each byte's rounding boundary, in every lane.
        let mut values: Vec<f32> = (0..=u32::MAX).step_by(4099).map(f32::from_bits).collect();
        for k in 0..=256 {
            let edge = (k as f32 - 0.5) / 255.0;
            values.extend([edge, edge.next_up(), edge.next_down(), k as f32 / 255.0]);
        }
        values.extend([
            f32::NAN,
            f32::INFINITY,
            f32::NEG_INFINITY,
            -0.0,
            1e30,
            -1e30,
        ]);
        for w in values.windows(4) {
            let c = [w[0], w[1], w[2], w[3]];
            let scalar = Rgba8::new(to_byte(c[0]), to_byte(c[1]), to_byte(c[2]), to_byte(c[3]));
            assert_eq!(to_rgba8(c), scalar, "{c:?}");
        }
    }
}
