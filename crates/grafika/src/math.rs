//! Vectors and 3×3 / 4×4 matrices in `f64`, with OpenGL's conventions: column vectors, `M * v`,
//! and column-major storage (`m[col * n + row]`), so a [`Mat4`]'s `m` is what glLoadMatrixd
//! takes and glGetDoublev returns. [`Mat4::from_rows`] and [`Mat4::rows`] speak the mathematical
//! row order the slides write.

use std::ops::{Add, Mul, Neg, Sub};

/// A 2D vector or point.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Vec2 {
    /// x
    pub x: f64,
    /// y
    pub y: f64,
}

/// A 3D vector or point.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Vec3 {
    /// x
    pub x: f64,
    /// y
    pub y: f64,
    /// z
    pub z: f64,
}

/// A homogeneous 3D point (x, y, z, w).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Vec4 {
    /// x
    pub x: f64,
    /// y
    pub y: f64,
    /// z
    pub z: f64,
    /// w
    pub w: f64,
}

/// The vector (x, y).
pub const fn vec2(x: f64, y: f64) -> Vec2 {
    Vec2 { x, y }
}

/// The vector (x, y, z).
pub const fn vec3(x: f64, y: f64, z: f64) -> Vec3 {
    Vec3 { x, y, z }
}

/// The homogeneous point (x, y, z, w).
pub const fn vec4(x: f64, y: f64, z: f64, w: f64) -> Vec4 {
    Vec4 { x, y, z, w }
}

macro_rules! vector_ops {
    ($t:ident, $($f:ident),+) => {
        impl Add for $t {
            type Output = $t;
            #[inline]
            fn add(self, o: $t) -> $t { $t { $($f: self.$f + o.$f),+ } }
        }
        impl Sub for $t {
            type Output = $t;
            #[inline]
            fn sub(self, o: $t) -> $t { $t { $($f: self.$f - o.$f),+ } }
        }
        impl Mul<f64> for $t {
            type Output = $t;
            #[inline]
            fn mul(self, s: f64) -> $t { $t { $($f: self.$f * s),+ } }
        }
        impl Neg for $t {
            type Output = $t;
            #[inline]
            fn neg(self) -> $t { $t { $($f: -self.$f),+ } }
        }
        impl $t {
            /// The dot product.
            #[inline]
            pub fn dot(self, o: $t) -> f64 { 0.0 $(+ self.$f * o.$f)+ }
            /// The Euclidean length.
            #[inline]
            pub fn length(self) -> f64 { self.dot(self).sqrt() }
            /// The unit vector in this direction; `None` for a zero, tiny or non-finite vector.
            pub fn normalized(self) -> Option<$t> {
                let l = self.length();
                (l.is_finite() && l > 1e-300).then(|| self * (1.0 / l))
            }
            /// Whether every component is finite.
            pub fn is_finite(self) -> bool { true $(&& self.$f.is_finite())+ }
            /// Linear interpolation: self at t = 0, `o` at t = 1.
            #[inline]
            pub fn lerp(self, o: $t, t: f64) -> $t { self + (o - self) * t }
        }
    };
}

vector_ops!(Vec2, x, y);
vector_ops!(Vec3, x, y, z);
vector_ops!(Vec4, x, y, z, w);

impl Vec2 {
    /// The z component of the 3D cross product (x₁y₂ − y₁x₂).
    pub fn cross(self, o: Vec2) -> f64 {
        self.x * o.y - self.y * o.x
    }
}

impl Vec3 {
    /// (a, a, a).
    #[inline]
    pub const fn splat(a: f64) -> Vec3 {
        vec3(a, a, a)
    }

    /// The component-wise product (colour times colour).
    #[inline]
    pub fn mul_elem(self, o: Vec3) -> Vec3 {
        vec3(self.x * o.x, self.y * o.y, self.z * o.z)
    }

    /// The cross product.
    #[inline]
    pub fn cross(self, o: Vec3) -> Vec3 {
        vec3(
            self.y * o.z - self.z * o.y,
            self.z * o.x - self.x * o.z,
            self.x * o.y - self.y * o.x,
        )
    }

    /// The homogeneous point (x, y, z, 1).
    pub fn point(self) -> Vec4 {
        vec4(self.x, self.y, self.z, 1.0)
    }

    /// The homogeneous direction (x, y, z, 0).
    pub fn direction(self) -> Vec4 {
        vec4(self.x, self.y, self.z, 0.0)
    }
}

impl Vec4 {
    /// The 3D point after the perspective divide; `None` when w is 0 (a point at infinity) or the
    /// result is not finite.
    pub fn project(self) -> Option<Vec3> {
        if self.w == 0.0 {
            return None;
        }
        let p = vec3(self.x / self.w, self.y / self.w, self.z / self.w);
        p.is_finite().then_some(p)
    }

    /// The (x, y, z) part.
    pub fn xyz(self) -> Vec3 {
        vec3(self.x, self.y, self.z)
    }
}

/// A 3×3 matrix (2D homogeneous transforms), column-major.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mat3 {
    /// Column-major entries: `m[col * 3 + row]`.
    pub m: [f64; 9],
}

/// A 4×4 matrix (3D homogeneous transforms), column-major as OpenGL stores it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mat4 {
    /// Column-major entries: `m[col * 4 + row]`.
    pub m: [f64; 16],
}

macro_rules! matrix_common {
    ($t:ident, $n:expr, $v:ident, $($f:ident),+) => {
        impl $t {
            /// The identity.
            pub fn identity() -> $t {
                let mut m = [0.0; $n * $n];
                for i in 0..$n {
                    m[i * $n + i] = 1.0;
                }
                $t { m }
            }

            /// From rows, as matrices are written on paper.
            pub fn from_rows(rows: [[f64; $n]; $n]) -> $t {
                let mut m = [0.0; $n * $n];
                for (r, row) in rows.iter().enumerate() {
                    for (c, v) in row.iter().enumerate() {
                        m[c * $n + r] = *v;
                    }
                }
                $t { m }
            }

            /// The rows, as matrices are written on paper.
            pub fn rows(&self) -> [[f64; $n]; $n] {
                let mut rows = [[0.0; $n]; $n];
                for (r, row) in rows.iter_mut().enumerate() {
                    for (c, v) in row.iter_mut().enumerate() {
                        *v = self.m[c * $n + r];
                    }
                }
                rows
            }

            /// Entry (row, col).
            #[inline]
            pub fn get(&self, row: usize, col: usize) -> f64 {
                self.m[col * $n + row]
            }

            /// The transpose.
            pub fn transpose(&self) -> $t {
                let mut m = [0.0; $n * $n];
                for r in 0..$n {
                    for c in 0..$n {
                        m[c * $n + r] = self.m[r * $n + c];
                    }
                }
                $t { m }
            }

            /// Whether all entries are finite.
            pub fn is_finite(&self) -> bool {
                self.m.iter().all(|v| v.is_finite())
            }

            /// Whether every entry is within `tol` of the other's, relative to its size (≥ 1).
            pub fn approx_eq(&self, other: &$t, tol: f64) -> bool {
                self.m.iter().zip(&other.m).all(|(a, b)| (a - b).abs() <= tol * a.abs().max(b.abs()).max(1.0))
            }

            /// The inverse by cofactors; `None` when the matrix is singular (|det| below 1e-12 of
            /// the entries' scale) or not finite.
            pub fn inverse(&self) -> Option<$t> {
                let det = self.determinant();
                let scale = self.m.iter().fold(0.0f64, |a, v| a.max(v.abs()));
                if !det.is_finite() || scale == 0.0 || det.abs() <= 1e-12 * scale.powi($n) {
                    return None;
                }
                let mut m = [0.0; $n * $n];
                for r in 0..$n {
                    for c in 0..$n {
                        // inverse[r][c] = cofactor(c, r) / det
                        let sign = if (r + c) % 2 == 0 { 1.0 } else { -1.0 };
                        m[c * $n + r] = sign * self.minor(c, r) / det;
                    }
                }
                let inv = $t { m };
                inv.is_finite().then_some(inv)
            }
        }

        impl Mul for $t {
            type Output = $t;
            fn mul(self, o: $t) -> $t {
                let mut m = [0.0; $n * $n];
                for c in 0..$n {
                    for r in 0..$n {
                        let mut s = 0.0;
                        for k in 0..$n {
                            s += self.m[k * $n + r] * o.m[c * $n + k];
                        }
                        m[c * $n + r] = s;
                    }
                }
                $t { m }
            }
        }

        impl Mul<$v> for $t {
            type Output = $v;
            #[inline]
            fn mul(self, v: $v) -> $v {
                let a = [$(v.$f),+];
                // Column by column (each row's sum still adds its terms from the first column
                // on): every column scales and adds as one vector operation.
                let mut out = [0.0; $n];
                for (c, x) in a.iter().enumerate() {
                    for (r, o) in out.iter_mut().enumerate() {
                        *o += self.m[c * $n + r] * x;
                    }
                }
                let [$($f),+] = out;
                $v { $($f),+ }
            }
        }
    };
}

matrix_common!(Mat3, 3, Vec3, x, y, z);
matrix_common!(Mat4, 4, Vec4, x, y, z, w);

impl Mat3 {
    /// The 2×2 minor without row `r` and column `c`.
    fn minor(&self, r: usize, c: usize) -> f64 {
        let idx: Vec<(usize, usize)> = (0..3)
            .filter(|&i| i != r)
            .flat_map(|i| (0..3).filter(move |&j| j != c).map(move |j| (i, j)))
            .collect();
        let g = |k: usize| self.get(idx[k].0, idx[k].1);
        g(0) * g(3) - g(1) * g(2)
    }

    /// The determinant.
    pub fn determinant(&self) -> f64 {
        (0..3)
            .map(|c| if c % 2 == 0 { 1.0 } else { -1.0 } * self.get(0, c) * self.minor(0, c))
            .sum()
    }

    /// Applies the matrix to the 2D point (x, y, 1) and divides by w.
    pub fn transform_point(&self, p: Vec2) -> Option<Vec2> {
        let v = *self * vec3(p.x, p.y, 1.0);
        if v.z == 0.0 {
            return None;
        }
        let q = vec2(v.x / v.z, v.y / v.z);
        q.is_finite().then_some(q)
    }

    /// The affine fast path (slide 195): x′ = t₁₁x + t₁₂y + t₁₃, y′ = t₂₁x + t₂₂y + t₂₃ —
    /// 4 multiplications and 4 additions instead of 9 and 6. Only for matrices whose last row
    /// is (0, 0, 1).
    #[inline]
    pub fn transform_affine(&self, p: Vec2) -> Vec2 {
        let m = &self.m;
        vec2(
            p.x * m[0] + p.y * m[3] + m[6],
            p.x * m[1] + p.y * m[4] + m[7],
        )
    }

    /// Whether the last row is (0, 0, 1): a composition of translations, scalings, rotations and
    /// shears (slide 193).
    pub fn is_affine(&self) -> bool {
        self.get(2, 0) == 0.0 && self.get(2, 1) == 0.0 && self.get(2, 2) == 1.0
    }
}

impl Mat4 {
    /// From the 16 numbers glLoadMatrix takes (column-major).
    pub fn from_gl(m: [f64; 16]) -> Mat4 {
        Mat4 { m }
    }

    /// The 3×3 minor without row `r` and column `c`.
    fn minor(&self, r: usize, c: usize) -> f64 {
        let rows: Vec<usize> = (0..4).filter(|&i| i != r).collect();
        let cols: Vec<usize> = (0..4).filter(|&j| j != c).collect();
        let mut sub = [[0.0; 3]; 3];
        for (i, &ri) in rows.iter().enumerate() {
            for (j, &cj) in cols.iter().enumerate() {
                sub[i][j] = self.get(ri, cj);
            }
        }
        Mat3::from_rows(sub).determinant()
    }

    /// The determinant.
    pub fn determinant(&self) -> f64 {
        (0..4)
            .map(|c| if c % 2 == 0 { 1.0 } else { -1.0 } * self.get(0, c) * self.minor(0, c))
            .sum()
    }

    /// Applies the matrix to the point (x, y, z, 1) and divides by w.
    pub fn transform_point(&self, p: Vec3) -> Option<Vec3> {
        (*self * p.point()).project()
    }

    /// Applies the matrix to a direction (x, y, z, 0) — translations do not move it.
    pub fn transform_direction(&self, d: Vec3) -> Vec3 {
        (*self * d.direction()).xyz()
    }
}

/// 2⁵²: from here on every `f64` is an integer.
const INTEGRAL: f64 = 4_503_599_627_370_496.0;

/// `x.floor()` bit for bit (signed zeros, infinities and NaN included), without the call that
/// x86-64's baseline instruction set (no SSE4.1 ROUNDSD) makes of it: truncation through an
/// integer, corrected, the result given `x`'s sign (which floor, ceil and round always keep).
#[inline(always)]
pub(crate) fn floor(x: f64) -> f64 {
    if x.is_nan() || x.abs() >= INTEGRAL {
        return x;
    }
    // (the corrections as integers from comparisons: no branch to mispredict)
    let t = x as i64;
    ((t - i64::from(t as f64 > x)) as f64).copysign(x)
}

/// `x.ceil()` bit for bit, as [`floor`].
#[inline(always)]
pub(crate) fn ceil(x: f64) -> f64 {
    if x.is_nan() || x.abs() >= INTEGRAL {
        return x;
    }
    let t = x as i64;
    ((t + i64::from((t as f64) < x)) as f64).copysign(x)
}

/// `x.round()` (half away from zero) bit for bit, as [`floor`]: x − trunc(x) is exact.
#[inline(always)]
pub(crate) fn round(x: f64) -> f64 {
    if x.is_nan() || x.abs() >= INTEGRAL {
        return x;
    }
    let t = x as i64;
    let f = x - t as f64;
    ((t + i64::from(f >= 0.5) - i64::from(f <= -0.5)) as f64).copysign(x)
}

/// `x.round() as i64` for |x| < 2⁶² (NaN gives 0, as the cast does): [`round`] without its
/// checks and its way back to a float.
#[inline(always)]
pub(crate) fn round_to_int(x: f64) -> i64 {
    debug_assert!(x.is_nan() || x.abs() < 4.611_686_018_427_388e18);
    let t = x as i64;
    let f = x - t as f64;
    t + i64::from(f >= 0.5) - i64::from(f <= -0.5)
}

/// Four values side by side, for work done on four vertices at once (structure of arrays):
/// every operation is the scalar one in each lane, so a lane's result is bit for bit what
/// the scalar code gives that vertex, and the compiler is free to keep the four in one vector
/// register (two SSE2 ones on x86-64's baseline, one AVX one where the caller is compiled for
/// AVX).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct F4(pub(crate) [f64; 4]);

impl F4 {
    /// `x` in every lane.
    #[inline(always)]
    pub(crate) fn splat(x: f64) -> F4 {
        F4([x; 4])
    }

    /// Lane k of the result is `f` of lane k.
    #[inline(always)]
    pub(crate) fn map(self, f: impl Fn(f64) -> f64) -> F4 {
        F4(each4(|k| f(self.0[k])))
    }

    /// Lane k of the result is `f` of lane k of `self` and of `o`.
    #[inline(always)]
    pub(crate) fn zip(self, o: F4, f: impl Fn(f64, f64) -> f64) -> F4 {
        F4(each4(|k| f(self.0[k], o.0[k])))
    }
}

macro_rules! lane_op {
    ($trait:ident, $f:ident, $op:tt) => {
        impl std::ops::$trait for F4 {
            type Output = F4;
            #[inline(always)]
            fn $f(self, o: F4) -> F4 {
                self.zip(o, |a, b| a $op b)
            }
        }
    };
}

lane_op!(Add, add, +);
lane_op!(Sub, sub, -);
lane_op!(Mul, mul, *);
lane_op!(Div, div, /);

/// `[f(0), f(1), f(2), f(3)]`, written out: `array::from_fn` and `array::map` need not be
/// inlined into code compiled for AVX, and the lanes are only fast inlined.
#[inline(always)]
pub(crate) fn each4<T>(mut f: impl FnMut(usize) -> T) -> [T; 4] {
    [f(0), f(1), f(2), f(3)]
}

/// `[f(0), f(1), f(2)]`, as [`each4`].
#[inline(always)]
pub(crate) fn each3<T>(mut f: impl FnMut(usize) -> T) -> [T; 3] {
    [f(0), f(1), f(2)]
}

/// Four 3D vectors, by coordinate.
pub(crate) type Vec3x4 = [F4; 3];

/// `m · v` of four homogeneous vectors given by coordinate, as [`Mat4`]'s `* Vec4` computes
/// each: row r is 0 + m[r][0]·x + m[r][1]·y + m[r][2]·z + m[r][3]·w, added in that order.
#[inline(always)]
pub(crate) fn transform4(m: &Mat4, v: [F4; 4]) -> [F4; 4] {
    let row = |r: usize| {
        let mut sum = F4::splat(0.0);
        for (c, x) in v.iter().enumerate() {
            sum = sum + F4::splat(m.m[c * 4 + r]) * *x;
        }
        sum
    };
    each4(row)
}

/// The dot product of four vectors with `o`, as [`Vec3::dot`] computes each.
#[inline(always)]
pub(crate) fn dot4(v: Vec3x4, o: Vec3) -> F4 {
    F4::splat(0.0) + v[0] * F4::splat(o.x) + v[1] * F4::splat(o.y) + v[2] * F4::splat(o.z)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn floor_ceil_and_round_are_the_library_ones_bit_for_bit() {
        let same = |a: f64, b: f64| a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan());
        let mut values: Vec<f64> = (0..=u64::MAX)
            .step_by(0x0000_3F1B_0D09_8765)
            .map(f64::from_bits)
            .collect();
        for k in -40..=40 {
            let h = f64::from(k) / 2.0;
            values.extend([h, h.next_up(), h.next_down(), h + 0.25]);
        }
        for e in [2.0f64.powi(52), 2.0f64.powi(53), 2.0f64.powi(63), 1e300] {
            values.extend([e, -e, e.next_down(), -e.next_down(), e - 0.5, -(e - 0.5)]);
        }
        values.extend([
            0.0,
            -0.0,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
            0.49999999999999994,
        ]);
        for x in values {
            if x.is_nan() || x.abs() < 4.6e18 {
                assert_eq!(round_to_int(x), x.round() as i64, "round_to_int {x:e}");
            }
            assert!(same(floor(x), x.floor()), "floor {x:e}");
            assert!(same(ceil(x), x.ceil()), "ceil {x:e}");
            assert!(same(round(x), x.round()), "round {x:e}");
        }
    }

    #[test]
    fn storage_is_column_major() {
        let m = Mat4::from_rows([
            [1.0, 2.0, 3.0, 4.0],
            [5.0, 6.0, 7.0, 8.0],
            [9.0, 10.0, 11.0, 12.0],
            [13.0, 14.0, 15.0, 16.0],
        ]);
        assert_eq!(m.m[1], 5.0); // column 0, row 1
        assert_eq!(m.m[4], 2.0); // column 1, row 0
        assert_eq!(m.rows()[2], [9.0, 10.0, 11.0, 12.0]);
        assert_eq!(m * vec4(1.0, 0.0, 0.0, 0.0), vec4(1.0, 5.0, 9.0, 13.0));
    }

    #[test]
    fn inverses_and_determinants() {
        let m = Mat4::from_rows([
            [2.0, 0.0, 0.0, 1.0],
            [0.0, 3.0, 0.0, 2.0],
            [0.0, 1.0, 4.0, 3.0],
            [0.0, 0.0, 0.0, 1.0],
        ]);
        assert_eq!(m.determinant(), 24.0);
        assert!((m * m.inverse().unwrap()).approx_eq(&Mat4::identity(), 1e-12));
        let singular = Mat4::from_rows([
            [1.0, 2.0, 3.0, 4.0],
            [2.0, 4.0, 6.0, 8.0],
            [0.0, 0.0, 1.0, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ]);
        assert!(singular.inverse().is_none());
        let mut nan = Mat4::identity();
        nan.m[5] = f64::NAN;
        assert!(nan.inverse().is_none());
        let a = Mat3::from_rows([[1.0, 2.0, 5.0], [0.0, 1.0, 3.0], [0.0, 0.0, 1.0]]);
        assert!((a * a.inverse().unwrap()).approx_eq(&Mat3::identity(), 1e-12));
        assert_eq!(a.transform_affine(vec2(1.0, 1.0)), vec2(8.0, 4.0));
        assert_eq!(a.transform_point(vec2(1.0, 1.0)), Some(vec2(8.0, 4.0)));
    }

    #[test]
    fn vectors() {
        assert_eq!(
            vec3(1.0, 0.0, 0.0).cross(vec3(0.0, 1.0, 0.0)),
            vec3(0.0, 0.0, 1.0)
        );
        assert!(vec3(0.0, 0.0, 0.0).normalized().is_none());
        assert_eq!(
            vec4(2.0, 4.0, 6.0, 2.0).project(),
            Some(vec3(1.0, 2.0, 3.0))
        );
        assert!(vec4(1.0, 1.0, 1.0, 0.0).project().is_none());
    }
}
