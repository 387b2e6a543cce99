//! The course's illumination model (slides 344–351): emission, ambient, Lambert's diffuse
//! reflection, and Phong's specular term with the reflection vector R, attenuated by
//! f_att = 1/d²-style factors:
//!
//! I_λ = k_i + I_aλ k_a O_dλ + Σ f_att I_pλ [k_d O_dλ (N·L) + k_s O_sλ (R·V)ⁿ]
//!
//! with R = 2(N·L)N − L. (OpenGL's equation uses the halfway vector instead; both are here so the
//! scene renderer and the ray tracer can choose.)

use super::Rgba;
use crate::math::Vec3;

/// A point (or, with `direction`, a directional) light for the textbook model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TextbookLight {
    /// I_p per channel.
    pub intensity: [f32; 3],
    /// Where it is, or where it shines from (a unit direction towards the light).
    pub position: Vec3,
    /// Whether `position` is a direction.
    pub direction: bool,
    /// f_att = 1/(c₀ + c₁d + c₂d²), at most 1 (slide 347).
    pub attenuation: [f32; 3],
}

/// The textbook model's colour at surface point `p` with unit normal `n`, seen from `eye`.
/// `k_i` is the emission, `ambient` = I_a, `k_a`, `k_d`, `k_s` the coefficients, `o_d`, `o_s`
/// the object's diffuse and specular colours, `n_exp` the exponent n.
#[allow(clippy::too_many_arguments)]
pub fn textbook(
    p: Vec3,
    n: Vec3,
    eye: Vec3,
    emission: Rgba,
    ambient: [f32; 3],
    (k_a, k_d, k_s): (f32, f32, f32),
    o_d: Rgba,
    o_s: Rgba,
    n_exp: f32,
    lights: &[TextbookLight],
) -> Rgba {
    let v = (eye - p).normalized().unwrap_or(n);
    let mut c = [0.0f64; 3];
    for i in 0..3 {
        c[i] = f64::from(emission[i]) + f64::from(ambient[i] * k_a * o_d[i]);
    }
    for light in lights {
        let (l, f_att) = if light.direction {
            (light.position.normalized().unwrap_or(n), 1.0)
        } else {
            let to = light.position - p;
            let d = to.length();
            let [c0, c1, c2] = light.attenuation;
            let f = 1.0 / (f64::from(c0) + f64::from(c1) * d + f64::from(c2) * d * d);
            (to.normalized().unwrap_or(n), f.min(1.0))
        };
        let n_dot_l = n.dot(l);
        if n_dot_l <= 0.0 {
            continue;
        }
        let r = n * (2.0 * n_dot_l) - l;
        let spec = r.dot(v).max(0.0).powf(f64::from(n_exp));
        for i in 0..3 {
            c[i] += f_att
                * f64::from(light.intensity[i])
                * (f64::from(k_d * o_d[i]) * n_dot_l + f64::from(k_s * o_s[i]) * spec);
        }
    }
    [
        c[0].clamp(0.0, 1.0) as f32,
        c[1].clamp(0.0, 1.0) as f32,
        c[2].clamp(0.0, 1.0) as f32,
        o_d[3],
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::vec3;

    #[test]
    fn mirror_direction_gives_the_highlight() {
        let light = TextbookLight {
            intensity: [1.0; 3],
            position: vec3(1.0, 1.0, 0.0),
            direction: true,
            attenuation: [1.0, 0.0, 0.0],
        };
        let n = vec3(0.0, 1.0, 0.0);
        // The eye on the mirror ray: R·V = 1.
        let at = |eye| {
            textbook(
                vec3(0.0, 0.0, 0.0),
                n,
                eye,
                [0.0; 4],
                [0.0; 3],
                (0.0, 0.0, 1.0),
                [1.0; 4],
                [1.0; 4],
                50.0,
                &[light],
            )
        };
        assert!((at(vec3(-3.0, 3.0, 0.0))[0] - 1.0).abs() < 1e-6);
        assert!(at(vec3(3.0, 3.0, 0.0))[0] < 1e-6);
    }
}
