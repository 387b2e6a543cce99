//! Evaluators (OpenGL 1.3 §5.1): Bézier curves and patches of any order up to
//! [`MAX_ORDER`], as glMap1 and glMap2 define them (the GL calls are in `gl/ops/eval.rs`).
//!
//! A one-dimensional map of order n + 1 over [u₁, u₂] takes the control points R₀ … Rₙ (each
//! of k components) to p(u) = Σᵢ Bᵢⁿ(u′) Rᵢ, u′ = (u − u₁)/(u₂ − u₁), with the Bernstein
//! polynomials Bᵢⁿ(t) = C(n, i) tⁱ (1 − t)ⁿ⁻ⁱ; a two-dimensional map sums over both
//! parameters. The partial derivatives (for GL_AUTO_NORMAL, whose normal is ∂p/∂u × ∂p/∂v) are
//! the maps of the differences of neighbouring control points, of one order less, times n over
//! the domain's length. The Bernstein sums here are evaluated directly; the tests check them
//! against de Casteljau's repeated interpolation.

use crate::gl::consts as gl;

/// The largest order (GL_MAX_EVAL_ORDER, as Mesa's).
pub const MAX_ORDER: usize = 30;

/// The number of components of the points of a map target (GL_MAP1_VERTEX_3 … or the GL_MAP2_
/// ones); `None` for another value.
pub fn components(target: u32) -> Option<usize> {
    Some(match target {
        gl::MAP1_INDEX | gl::MAP2_INDEX | gl::MAP1_TEXTURE_COORD_1 | gl::MAP2_TEXTURE_COORD_1 => 1,
        gl::MAP1_TEXTURE_COORD_2 | gl::MAP2_TEXTURE_COORD_2 => 2,
        gl::MAP1_VERTEX_3
        | gl::MAP2_VERTEX_3
        | gl::MAP1_NORMAL
        | gl::MAP2_NORMAL
        | gl::MAP1_TEXTURE_COORD_3
        | gl::MAP2_TEXTURE_COORD_3 => 3,
        gl::MAP1_VERTEX_4
        | gl::MAP2_VERTEX_4
        | gl::MAP1_COLOR_4
        | gl::MAP2_COLOR_4
        | gl::MAP1_TEXTURE_COORD_4
        | gl::MAP2_TEXTURE_COORD_4 => 4,
        _ => return None,
    })
}

/// The Bernstein polynomials Bᵢⁿ(t), i = 0 … n.
fn bernstein(n: usize, t: f64) -> Vec<f64> {
    let s = 1.0 - t;
    let mut c = 1.0f64; // C(n, i)
    (0..=n)
        .map(|i| {
            let b = c * t.powi(i as i32) * s.powi((n - i) as i32);
            c = c * (n - i) as f64 / (i + 1) as f64;
            b
        })
        .collect()
}

/// Checks the domain, order and stride as glMap1 and glMap2 do: GL_INVALID_VALUE for equal
/// ends, an order below 1 or above [`MAX_ORDER`], a stride below the components, or too few
/// values.
fn check(u: (f64, f64), k: usize, stride: usize, order: usize) -> Result<(), u32> {
    let bad_domain = u.0 == u.1 || !u.0.is_finite() || !u.1.is_finite();
    if bad_domain || !(1..=MAX_ORDER).contains(&order) || stride < k {
        return Err(gl::INVALID_VALUE);
    }
    Ok(())
}

/// A one-dimensional map (glMap1).
#[derive(Clone, Debug, PartialEq)]
pub struct Map1 {
    /// The domain [u₁, u₂].
    pub u: (f64, f64),
    /// The control points, each of the target's components.
    pub points: Vec<Vec<f64>>,
}

impl Map1 {
    /// glMap1(target, u1, u2, stride, order, points): `order` points `stride` values apart in
    /// `data`. The GL error as `Err`.
    pub fn new(
        target: u32,
        u: (f64, f64),
        stride: usize,
        order: usize,
        data: &[f64],
    ) -> Result<Map1, u32> {
        let k = components(target).ok_or(gl::INVALID_ENUM)?;
        check(u, k, stride, order)?;
        if data.len() < (order - 1) * stride + k {
            return Err(gl::INVALID_VALUE);
        }
        let points = (0..order)
            .map(|i| data[i * stride..i * stride + k].to_vec())
            .collect();
        Ok(Map1 { u, points })
    }

    /// p(u).
    pub fn eval(&self, u: f64) -> Vec<f64> {
        let t = (u - self.u.0) / (self.u.1 - self.u.0);
        let b = bernstein(self.points.len() - 1, t);
        let k = self.points[0].len();
        (0..k)
            .map(|c| self.points.iter().zip(&b).map(|(p, w)| w * p[c]).sum())
            .collect()
    }
}

/// A two-dimensional map (glMap2): `points[i][j]` for u-index i and v-index j.
#[derive(Clone, Debug, PartialEq)]
pub struct Map2 {
    /// The domain [u₁, u₂].
    pub u: (f64, f64),
    /// The domain [v₁, v₂].
    pub v: (f64, f64),
    /// The control points, u-major.
    pub points: Vec<Vec<Vec<f64>>>,
}

impl Map2 {
    /// glMap2(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points). The GL error
    /// as `Err`.
    pub fn new(
        target: u32,
        u: (f64, f64),
        (ustride, uorder): (usize, usize),
        v: (f64, f64),
        (vstride, vorder): (usize, usize),
        data: &[f64],
    ) -> Result<Map2, u32> {
        let k = components(target).ok_or(gl::INVALID_ENUM)?;
        check(u, k, ustride, uorder)?;
        check(v, k, vstride, vorder)?;
        let last = (uorder - 1) * ustride + (vorder - 1) * vstride + k;
        if data.len() < last {
            return Err(gl::INVALID_VALUE);
        }
        let points = (0..uorder)
            .map(|i| {
                (0..vorder)
                    .map(|j| {
                        let at = i * ustride + j * vstride;
                        data[at..at + k].to_vec()
                    })
                    .collect()
            })
            .collect();
        Ok(Map2 { u, v, points })
    }

    fn sum(points: &[Vec<Vec<f64>>], bu: &[f64], bv: &[f64]) -> Vec<f64> {
        let k = points[0][0].len();
        let mut out = vec![0.0; k];
        for (row, wu) in points.iter().zip(bu) {
            for (p, wv) in row.iter().zip(bv) {
                for c in 0..k {
                    out[c] += wu * wv * p[c];
                }
            }
        }
        out
    }

    fn params(&self, u: f64, v: f64) -> (f64, f64) {
        (
            (u - self.u.0) / (self.u.1 - self.u.0),
            (v - self.v.0) / (self.v.1 - self.v.0),
        )
    }

    /// p(u, v).
    pub fn eval(&self, u: f64, v: f64) -> Vec<f64> {
        let (s, t) = self.params(u, v);
        let (n, m) = (self.points.len() - 1, self.points[0].len() - 1);
        Map2::sum(&self.points, &bernstein(n, s), &bernstein(m, t))
    }

    /// ∂p/∂u and ∂p/∂v at (u, v) (zero along a parameter of order 1).
    pub fn partials(&self, u: f64, v: f64) -> (Vec<f64>, Vec<f64>) {
        let (s, t) = self.params(u, v);
        let (n, m) = (self.points.len() - 1, self.points[0].len() - 1);
        let k = self.points[0][0].len();
        let diff = |a: &[f64], b: &[f64], f: f64| -> Vec<f64> {
            (0..k).map(|c| (b[c] - a[c]) * f).collect()
        };
        let du = if n == 0 {
            vec![0.0; k]
        } else {
            let f = n as f64 / (self.u.1 - self.u.0);
            let d: Vec<Vec<Vec<f64>>> = (0..n)
                .map(|i| {
                    (0..=m)
                        .map(|j| diff(&self.points[i][j], &self.points[i + 1][j], f))
                        .collect()
                })
                .collect();
            Map2::sum(&d, &bernstein(n - 1, s), &bernstein(m, t))
        };
        let dv = if m == 0 {
            vec![0.0; k]
        } else {
            let f = m as f64 / (self.v.1 - self.v.0);
            let d: Vec<Vec<Vec<f64>>> = (0..=n)
                .map(|i| {
                    (0..m)
                        .map(|j| diff(&self.points[i][j], &self.points[i][j + 1], f))
                        .collect()
                })
                .collect();
            Map2::sum(&d, &bernstein(n, s), &bernstein(m - 1, t))
        };
        (du, dv)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// de Casteljau: the points interpolated pairwise at t until one is left.
    fn de_casteljau(points: &[Vec<f64>], t: f64) -> Vec<f64> {
        let mut p = points.to_vec();
        while p.len() > 1 {
            p = p
                .windows(2)
                .map(|w| {
                    w[0].iter()
                        .zip(&w[1])
                        .map(|(a, b)| a + t * (b - a))
                        .collect()
                })
                .collect();
        }
        p.remove(0)
    }

    proptest! {
        #[test]
        fn curves_and_patches_equal_de_casteljau(
            data in prop::collection::vec(-10.0f64..10.0, 120),
            order in 1usize..8,
            vorder in 1usize..5,
            u in -1.0f64..3.0,
            v in -1.0f64..3.0,
            ends in (-2.0f64..0.0, 0.5f64..3.0),
        ) {
            let curve = Map1::new(gl::MAP1_VERTEX_4, ends, 5, order, &data).unwrap();
            let t = (u - ends.0) / (ends.1 - ends.0);
            let want = de_casteljau(&curve.points, t);
            for (a, b) in curve.eval(u).iter().zip(&want) {
                prop_assert!((a - b).abs() < 1e-9 * (1.0 + b.abs()) * 10f64.powi(order as i32 / 2 + 1), "{} vs {}", a, b);
            }
            let patch = Map2::new(gl::MAP2_VERTEX_3, ends, (3 * vorder, order), (0.0, 1.0), (3, vorder), &data).unwrap();
            let rows: Vec<Vec<f64>> = patch.points.iter().map(|row| de_casteljau(row, v)).collect();
            let want = de_casteljau(&rows, t);
            for (a, b) in patch.eval(u, v).iter().zip(&want) {
                prop_assert!((a - b).abs() < 1e-6 * (1.0 + b.abs()), "{} vs {}", a, b);
            }
            // The partials against central differences.
            let (du, dv) = patch.partials(u, v);
            let h = 1e-5;
            let p = |u: f64, v: f64| patch.eval(u, v);
            for c in 0..3 {
                let nu = (p(u + h, v)[c] - p(u - h, v)[c]) / (2.0 * h);
                let nv = (p(u, v + h)[c] - p(u, v - h)[c]) / (2.0 * h);
                prop_assert!((du[c] - nu).abs() < 1e-3 * (1.0 + nu.abs()), "du {} vs {}", du[c], nu);
                prop_assert!((dv[c] - nv).abs() < 1e-3 * (1.0 + nv.abs()), "dv {} vs {}", dv[c], nv);
            }
        }
    }

    #[test]
    fn the_ends_of_a_curve_are_its_end_points_and_bad_maps_are_refused() {
        let pts = [0.0, 0.0, 0.0, 1.0, 2.0, 0.0, 3.0, -1.0, 0.0, 4.0, 0.0, 0.0];
        let c = Map1::new(gl::MAP1_VERTEX_3, (0.0, 1.0), 3, 4, &pts).unwrap();
        assert_eq!(c.eval(0.0), vec![0.0, 0.0, 0.0]);
        assert_eq!(c.eval(1.0), vec![4.0, 0.0, 0.0]);
        // The middle of a cubic: (R₀ + 3R₁ + 3R₂ + R₃) / 8.
        assert_eq!(c.eval(0.5), vec![2.0, 0.375, 0.0]);
        assert_eq!(
            Map1::new(0x1234, (0.0, 1.0), 3, 4, &pts),
            Err(gl::INVALID_ENUM)
        );
        assert_eq!(
            Map1::new(gl::MAP1_VERTEX_3, (1.0, 1.0), 3, 4, &pts),
            Err(gl::INVALID_VALUE)
        );
        assert_eq!(
            Map1::new(gl::MAP1_VERTEX_3, (0.0, 1.0), 2, 4, &pts),
            Err(gl::INVALID_VALUE)
        );
        assert_eq!(
            Map1::new(gl::MAP1_VERTEX_3, (0.0, 1.0), 3, 0, &pts),
            Err(gl::INVALID_VALUE)
        );
        assert_eq!(
            Map1::new(gl::MAP1_VERTEX_3, (0.0, 1.0), 3, 31, &pts),
            Err(gl::INVALID_VALUE)
        );
        assert_eq!(
            Map1::new(gl::MAP1_VERTEX_3, (0.0, 1.0), 3, 5, &pts),
            Err(gl::INVALID_VALUE)
        );
        assert_eq!(
            Map1::new(gl::MAP1_VERTEX_3, (0.0, f64::NAN), 3, 4, &pts),
            Err(gl::INVALID_VALUE)
        );
        // A flat patch's partials span its plane: the auto normal is the plane's normal.
        let flat = [0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 0.0];
        let p = Map2::new(
            gl::MAP2_VERTEX_3,
            (0.0, 1.0),
            (6, 2),
            (0.0, 1.0),
            (3, 2),
            &flat,
        )
        .unwrap();
        let (du, dv) = p.partials(0.3, 0.6);
        assert_eq!((du, dv), (vec![1.0, 0.0, 0.0], vec![0.0, 1.0, 0.0]));
    }
}
