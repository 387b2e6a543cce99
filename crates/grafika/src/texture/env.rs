//! The texture functions of glTexEnv (OpenGL 1.3, section 3.8.13, table 3.22): how the texel
//! colour C_t, A_t combines with the fragment's C_f, A_f (and the environment colour C_c, A_c)
//! into the fragment's new colour C_v, A_v, by the texture's base format. L_t and I_t are the
//! luminance and intensity (kept in every colour component of the texel); products are
//! component by component; ADD's sums are clamped to [0, 1].
//!
//! | base | REPLACE | MODULATE | DECAL | BLEND | ADD |
//! | --- | --- | --- | --- | --- | --- |
//! | ALPHA | C_f, A_t | C_f, A_f·A_t | (undefined: C_f, A_f) | C_f, A_f·A_t | C_f, A_f·A_t |
//! | LUMINANCE | L_t, A_f | C_f·L_t, A_f | (C_f, A_f) | C_f(1 − L_t) + C_c·L_t, A_f | C_f + L_t, A_f |
//! | LUMINANCE_ALPHA | L_t, A_t | C_f·L_t, A_f·A_t | (C_f, A_f) | C_f(1 − L_t) + C_c·L_t, A_f·A_t | C_f + L_t, A_f·A_t |
//! | INTENSITY | I_t, I_t | C_f·I_t, A_f·I_t | (C_f, A_f) | C_f(1 − I_t) + C_c·I_t, A_f(1 − I_t) + A_c·I_t | C_f + I_t, A_f + I_t |
//! | RGB | C_t, A_f | C_f·C_t, A_f | C_t, A_f | C_f(1 − C_t) + C_c·C_t, A_f | C_f + C_t, A_f |
//! | RGBA | C_t, A_t | C_f·C_t, A_f·A_t | C_f(1 − A_t) + C_t·A_t, A_f | C_f(1 − C_t) + C_c·C_t, A_f·A_t | C_f + C_t, A_f·A_t |
//!
//! DECAL is undefined for the formats without colour or alpha; the fragment passes unchanged,
//! as Mesa does.

use super::Base;

/// GL_TEXTURE_ENV_MODE.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Mode {
    /// GL_MODULATE (the initial mode).
    Modulate,
    /// GL_DECAL.
    Decal,
    /// GL_BLEND.
    Blend,
    /// GL_REPLACE.
    Replace,
    /// GL_ADD.
    Add,
    /// GL_COMBINE: computed by [`super::combine::combine`] from the unit's combine state.
    Combine,
}

/// The fragment colour `cf` after texture function `mode` with texel `ct` of base format
/// `base` and environment colour `cc` (GL_COMBINE, which needs more, leaves `cf` as it is:
/// see [`super::combine::combine`]).
#[inline]
pub fn apply(mode: Mode, base: Base, cf: [f32; 4], ct: [f32; 4], cc: [f32; 4]) -> [f32; 4] {
    fn rgb(f: impl Fn(usize) -> f32) -> [f32; 3] {
        [f(0), f(1), f(2)]
    }
    let with = |c: [f32; 3], a: f32| [c[0], c[1], c[2], a];
    let fc = [cf[0], cf[1], cf[2]];
    let (af, at) = (cf[3], ct[3]);
    // The texel's colour: L or I in every component, or its RGB.
    let tc = [ct[0], ct[1], ct[2]];
    let has_color = !matches!(base, Base::Alpha);
    let has_alpha = matches!(base, Base::Alpha | Base::LuminanceAlpha | Base::Rgba);
    let intensity = base == Base::Intensity;
    let add = |a: f32, b: f32| (a + b).min(1.0);
    match mode {
        Mode::Replace => with(
            if has_color { tc } else { fc },
            if intensity {
                ct[0]
            } else if has_alpha {
                at
            } else {
                af
            },
        ),
        Mode::Modulate => with(
            if has_color {
                rgb(|k| fc[k] * tc[k])
            } else {
                fc
            },
            if intensity {
                af * ct[0]
            } else if has_alpha {
                af * at
            } else {
                af
            },
        ),
        Mode::Decal => match base {
            Base::Rgb => with(tc, af),
            Base::Rgba => with(rgb(|k| fc[k] * (1.0 - at) + tc[k] * at), af),
            _ => cf,
        },
        Mode::Blend => with(
            if has_color {
                rgb(|k| fc[k] * (1.0 - tc[k]) + cc[k] * tc[k])
            } else {
                fc
            },
            if intensity {
                af * (1.0 - ct[0]) + cc[3] * ct[0]
            } else if has_alpha {
                af * at
            } else {
                af
            },
        ),
        Mode::Combine => cf,
        Mode::Add => with(
            if has_color {
                rgb(|k| add(fc[k], tc[k]))
            } else {
                fc
            },
            if intensity {
                add(af, ct[0])
            } else if has_alpha {
                af * at
            } else {
                af
            },
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each cell of the table, worked by hand for one fragment and one texel.
    #[test]
    fn every_cell_of_table_3_22() {
        let cf = [0.5, 0.25, 1.0, 0.8];
        let cc = [0.2, 0.4, 0.6, 0.1];
        let lum = [0.6, 0.6, 0.6, 1.0];
        let lum_a = [0.6, 0.6, 0.6, 0.5];
        let int = [0.6, 0.6, 0.6, 0.6];
        let rgba = [0.2, 0.4, 0.8, 0.5];
        let alpha = [0.0, 0.0, 0.0, 0.5];
        let near = |a: [f32; 4], b: [f32; 4]| (0..4).all(|k| (a[k] - b[k]).abs() < 1e-6);
        let cases: [(Mode, Base, [f32; 4], [f32; 4]); 14] = [
            (Mode::Replace, Base::Alpha, alpha, [0.5, 0.25, 1.0, 0.5]),
            (Mode::Replace, Base::Luminance, lum, [0.6, 0.6, 0.6, 0.8]),
            (Mode::Replace, Base::Intensity, int, [0.6, 0.6, 0.6, 0.6]),
            (Mode::Replace, Base::Rgba, rgba, rgba),
            (
                Mode::Modulate,
                Base::LuminanceAlpha,
                lum_a,
                [0.3, 0.15, 0.6, 0.4],
            ),
            (
                Mode::Modulate,
                Base::Rgb,
                [0.2, 0.4, 0.8, 1.0],
                [0.1, 0.1, 0.8, 0.8],
            ),
            (Mode::Modulate, Base::Intensity, int, [0.3, 0.15, 0.6, 0.48]),
            (
                Mode::Decal,
                Base::Rgb,
                [0.2, 0.4, 0.8, 1.0],
                [0.2, 0.4, 0.8, 0.8],
            ),
            (Mode::Decal, Base::Rgba, rgba, [0.35, 0.325, 0.9, 0.8]),
            (Mode::Decal, Base::Luminance, lum, cf),
            (Mode::Blend, Base::Luminance, lum, [0.32, 0.34, 0.76, 0.8]),
            (Mode::Blend, Base::Intensity, int, [0.32, 0.34, 0.76, 0.38]),
            (Mode::Add, Base::Rgba, rgba, [0.7, 0.65, 1.0, 0.4]),
            (Mode::Add, Base::Intensity, int, [1.0, 0.85, 1.0, 1.0]),
        ];
        for (mode, base, ct, want) in cases {
            let got = apply(mode, base, cf, ct, cc);
            assert!(near(got, want), "{mode:?} {base:?}: {got:?}, not {want:?}");
        }
    }
}
