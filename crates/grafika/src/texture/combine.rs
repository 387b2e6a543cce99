//! GL_COMBINE, the programmable texture function of OpenGL 1.3 (§3.8.13, tables 3.23–3.24):
//! each unit computes its colour and its alpha from up to three arguments, each a source —
//! the unit's texel, the environment colour (CONSTANT), the fragment's colour before texturing
//! (PRIMARY_COLOR) or the previous unit's result (PREVIOUS) — taken through an operand (the
//! colour or alpha, or one minus it):
//!
//! | function | result |
//! | --- | --- |
//! | REPLACE | A₀ |
//! | MODULATE | A₀·A₁ |
//! | ADD | A₀ + A₁ |
//! | ADD_SIGNED | A₀ + A₁ − ½ |
//! | INTERPOLATE | A₀·A₂ + A₁·(1 − A₂) |
//! | SUBTRACT | A₀ − A₁ |
//! | DOT3_RGB, DOT3_RGBA | 4·((r₀ − ½)(r₁ − ½) + (g₀ − ½)(g₁ − ½) + (b₀ − ½)(b₁ − ½)) in every colour component (and alpha for DOT3_RGBA) |
//!
//! then multiplied by GL_RGB_SCALE or GL_ALPHA_SCALE (1, 2 or 4) and clamped to [0, 1].

/// Where an argument comes from (GL_SOURCEn_RGB, GL_SOURCEn_ALPHA).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Source {
    /// GL_TEXTURE: the unit's texel.
    Texture,
    /// GL_CONSTANT: the environment colour.
    Constant,
    /// GL_PRIMARY_COLOR: the fragment's colour before texturing.
    PrimaryColor,
    /// GL_PREVIOUS: the previous unit's result (the primary colour at unit 0).
    Previous,
}

/// How an argument is taken from its source (GL_OPERANDn_RGB, GL_OPERANDn_ALPHA).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Operand {
    /// GL_SRC_COLOR (colour arguments only).
    SrcColor,
    /// GL_ONE_MINUS_SRC_COLOR (colour arguments only).
    OneMinusSrcColor,
    /// GL_SRC_ALPHA.
    SrcAlpha,
    /// GL_ONE_MINUS_SRC_ALPHA.
    OneMinusSrcAlpha,
}

/// GL_COMBINE_RGB's and GL_COMBINE_ALPHA's functions (the DOT3 ones for colour only).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Function {
    /// GL_REPLACE.
    Replace,
    /// GL_MODULATE.
    Modulate,
    /// GL_ADD.
    Add,
    /// GL_ADD_SIGNED.
    AddSigned,
    /// GL_INTERPOLATE.
    Interpolate,
    /// GL_SUBTRACT.
    Subtract,
    /// GL_DOT3_RGB.
    Dot3Rgb,
    /// GL_DOT3_RGBA.
    Dot3Rgba,
}

/// A unit's GL_COMBINE state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Combine {
    /// GL_COMBINE_RGB (initially MODULATE).
    pub rgb: Function,
    /// GL_COMBINE_ALPHA (initially MODULATE; never a DOT3 function).
    pub alpha: Function,
    /// GL_SOURCE0_RGB … GL_SOURCE2_RGB (initially TEXTURE, PREVIOUS, CONSTANT).
    pub rgb_sources: [Source; 3],
    /// GL_SOURCE0_ALPHA … GL_SOURCE2_ALPHA (the same initial values).
    pub alpha_sources: [Source; 3],
    /// GL_OPERAND0_RGB … GL_OPERAND2_RGB (initially SRC_COLOR, SRC_COLOR, SRC_ALPHA).
    pub rgb_operands: [Operand; 3],
    /// GL_OPERAND0_ALPHA … GL_OPERAND2_ALPHA (initially SRC_ALPHA; only the alpha operands).
    pub alpha_operands: [Operand; 3],
    /// GL_RGB_SCALE: 1, 2 or 4.
    pub rgb_scale: f32,
    /// GL_ALPHA_SCALE: 1, 2 or 4.
    pub alpha_scale: f32,
}

impl Default for Combine {
    fn default() -> Combine {
        let sources = [Source::Texture, Source::Previous, Source::Constant];
        Combine {
            rgb: Function::Modulate,
            alpha: Function::Modulate,
            rgb_sources: sources,
            alpha_sources: sources,
            rgb_operands: [Operand::SrcColor, Operand::SrcColor, Operand::SrcAlpha],
            alpha_operands: [Operand::SrcAlpha; 3],
            rgb_scale: 1.0,
            alpha_scale: 1.0,
        }
    }
}

/// The colour unit `c` makes of its `texel`, the fragment's `primary` colour, the `previous`
/// unit's result and the environment colour `constant`.
pub fn combine(
    c: &Combine,
    texel: [f32; 4],
    primary: [f32; 4],
    previous: [f32; 4],
    constant: [f32; 4],
) -> [f32; 4] {
    let source = |s: Source| match s {
        Source::Texture => texel,
        Source::Constant => constant,
        Source::PrimaryColor => primary,
        Source::Previous => previous,
    };
    // The three colour arguments and the three alpha arguments.
    let rgb_arg = |k: usize| -> [f32; 3] {
        let v = source(c.rgb_sources[k]);
        match c.rgb_operands[k] {
            Operand::SrcColor => [v[0], v[1], v[2]],
            Operand::OneMinusSrcColor => [1.0 - v[0], 1.0 - v[1], 1.0 - v[2]],
            Operand::SrcAlpha => [v[3]; 3],
            Operand::OneMinusSrcAlpha => [1.0 - v[3]; 3],
        }
    };
    let alpha_arg = |k: usize| -> f32 {
        let v = source(c.alpha_sources[k])[3];
        match c.alpha_operands[k] {
            Operand::OneMinusSrcAlpha | Operand::OneMinusSrcColor => 1.0 - v,
            _ => v,
        }
    };
    let f = |func: Function, a: [f32; 3], b: [f32; 3], d: [f32; 3]| -> [f32; 3] {
        std::array::from_fn(|i| match func {
            Function::Replace => a[i],
            Function::Modulate => a[i] * b[i],
            Function::Add => a[i] + b[i],
            Function::AddSigned => a[i] + b[i] - 0.5,
            Function::Interpolate => a[i] * d[i] + b[i] * (1.0 - d[i]),
            Function::Subtract => a[i] - b[i],
            Function::Dot3Rgb | Function::Dot3Rgba => {
                4.0 * ((a[0] - 0.5) * (b[0] - 0.5)
                    + (a[1] - 0.5) * (b[1] - 0.5)
                    + (a[2] - 0.5) * (b[2] - 0.5))
            }
        })
    };
    let uses = |func: Function| match func {
        Function::Replace => 1,
        Function::Interpolate => 3,
        _ => 2,
    };
    let (n_rgb, n_alpha) = (uses(c.rgb), uses(c.alpha));
    let none = [0.0; 3];
    let rgb = f(
        c.rgb,
        rgb_arg(0),
        if n_rgb > 1 { rgb_arg(1) } else { none },
        if n_rgb > 2 { rgb_arg(2) } else { none },
    );
    let clamp = |v: f32| v.clamp(0.0, 1.0);
    let alpha = if c.rgb == Function::Dot3Rgba {
        rgb[0]
    } else {
        let a = [alpha_arg(0); 3];
        let b = if n_alpha > 1 { [alpha_arg(1); 3] } else { none };
        let d = if n_alpha > 2 { [alpha_arg(2); 3] } else { none };
        f(c.alpha, a, b, d)[0]
    };
    let (rs, as_) = (c.rgb_scale, c.alpha_scale);
    [
        clamp(rgb[0] * rs),
        clamp(rgb[1] * rs),
        clamp(rgb[2] * rs),
        clamp(if c.rgb == Function::Dot3Rgba {
            alpha * rs
        } else {
            alpha * as_
        }),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    const TEX: [f32; 4] = [0.8, 0.6, 0.2, 0.5];
    const PRIMARY: [f32; 4] = [0.5, 0.5, 1.0, 0.25];
    const PREV: [f32; 4] = [0.25, 0.75, 0.5, 1.0];
    const CONST: [f32; 4] = [0.1, 0.2, 0.3, 0.4];

    fn near(a: [f32; 4], b: [f32; 4]) -> bool {
        (0..4).all(|k| (a[k] - b[k]).abs() < 1e-6)
    }

    /// The initial state modulates the texel by the previous colour, as GL_MODULATE does.
    #[test]
    fn the_initial_state_modulates() {
        let got = combine(&Combine::default(), TEX, PRIMARY, PREV, CONST);
        assert!(near(got, [0.2, 0.45, 0.1, 0.5]), "{got:?}");
    }

    /// Each function worked by hand, with operands, sources and scales.
    #[test]
    fn functions_operands_and_scales() {
        let mut c = Combine {
            rgb: Function::Interpolate,
            alpha: Function::Subtract,
            rgb_sources: [Source::Texture, Source::PrimaryColor, Source::Constant],
            alpha_sources: [Source::Previous, Source::Texture, Source::Constant],
            ..Combine::default()
        };
        // rgb: tex·const.a + primary·(1 − const.a); alpha: 1 − 0.5.
        let got = combine(&c, TEX, PRIMARY, PREV, CONST);
        assert!(near(got, [0.62, 0.54, 0.68, 0.5]), "{got:?}");
        c.rgb = Function::AddSigned;
        c.rgb_operands[1] = Operand::OneMinusSrcColor;
        c.rgb_scale = 2.0;
        c.alpha_scale = 4.0;
        // (0.8 + 0.5 − 0.5)·2, (0.6 + 0.5 − 0.5)·2, (0.2 + 0 − 0.5)·2 clamped; alpha 0.5·4 → 1.
        let got = combine(&c, TEX, PRIMARY, PREV, CONST);
        assert!(near(got, [1.0, 1.0, 0.0, 1.0]), "{got:?}");
        c.rgb = Function::Dot3Rgba;
        c.rgb_operands = [Operand::SrcColor; 3];
        c.rgb_scale = 1.0;
        // 4·(0.3·0 + 0.1·0 + (−0.3)·0.5) = −0.6 → 0 everywhere.
        let got = combine(&c, TEX, PRIMARY, PREV, CONST);
        assert!(near(got, [0.0; 4]), "{got:?}");
        c.rgb = Function::Dot3Rgb;
        c.rgb_sources = [Source::Texture, Source::Texture, Source::Constant];
        // 4·(0.09 + 0.01 + 0.09) = 0.76; alpha stays the subtraction.
        let got = combine(&c, TEX, PRIMARY, PREV, CONST);
        assert!(near(got, [0.76, 0.76, 0.76, 1.0]), "{got:?}");
    }
}
