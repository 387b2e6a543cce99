use super::trim::{area, tile, P2};
use super::*;
use crate::eval::{Map1, Map2};
use crate::gl::consts as gl;
use proptest::prelude::*;

/// The B-spline basis function N_{i,k}(t) by the Cox–de Boor recursion (order k), with the
/// last span closed at its right end: the independent evaluation the pieces are checked with.
fn basis(knots: &[f64], i: usize, k: usize, t: f64) -> f64 {
    if k == 1 {
        let last = knots.len() - 1;
        let (a, b) = (knots[i], knots[i + 1]);
        // the span holding the end of the valid range is closed
        let closed = b == knots[last] && t == b && a < b;
        return f64::from(u8::from((a <= t && t < b) || closed));
    }
    let mut s = 0.0;
    let d1 = knots[i + k - 1] - knots[i];
    if d1 > 0.0 {
        s += (t - knots[i]) / d1 * basis(knots, i, k - 1, t);
    }
    let d2 = knots[i + k] - knots[i + 1];
    if d2 > 0.0 {
        s += (knots[i + k] - t) / d2 * basis(knots, i + 1, k - 1, t);
    }
    s
}

fn de_boor(knots: &[f64], order: usize, points: &[Vec<f64>], t: f64) -> Vec<f64> {
    let mut out = vec![0.0; points[0].len()];
    for (i, p) in points.iter().enumerate() {
        let b = basis(knots, i, order, t);
        for c in 0..p.len() {
            out[c] += b * p[c];
        }
    }
    out
}

/// The map target of `k` components, for evaluating a piece with `eval`.
fn target1(k: usize) -> u32 {
    [
        gl::MAP1_TEXTURE_COORD_1,
        gl::MAP1_TEXTURE_COORD_2,
        gl::MAP1_VERTEX_3,
        gl::MAP1_VERTEX_4,
    ][k - 1]
}

#[test]
fn knot_vectors_are_checked_as_glu_checks_them() {
    let cubic = [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0];
    assert_eq!(check_knots(&cubic, 4), Ok(()));
    assert_eq!(check_knots(&cubic, 0), Err(KnotError::Order));
    assert_eq!(check_knots(&cubic, 25), Err(KnotError::Order));
    assert_eq!(check_knots(&cubic[..7], 4), Err(KnotError::TooFew));
    assert_eq!(check_knots(&[0.0; 8], 4), Err(KnotError::EmptyRange));
    assert_eq!(
        check_knots(&[0.0, 0.0, 1.0, 0.5], 2),
        Err(KnotError::Decreasing)
    );
    assert_eq!(
        check_knots(&[0.0, 0.0, f64::NAN, 1.0], 2),
        Err(KnotError::Decreasing)
    );
    let triple = [0.0, 0.0, 0.0, 0.5, 0.5, 0.5, 1.0, 1.0, 1.0];
    assert_eq!(check_knots(&triple, 3), Ok(()));
    let quadruple = [0.0, 0.0, 0.0, 0.5, 0.5, 0.5, 0.5, 1.0, 1.0, 1.0];
    assert_eq!(check_knots(&quadruple, 3), Err(KnotError::Multiplicity));
    assert_eq!(KnotError::Multiplicity.number(), 5);
}

#[test]
fn a_cubic_with_bezier_knots_is_its_own_piece() {
    let knots = [0.0, 0.0, 0.0, 0.0, 2.0, 2.0, 2.0, 2.0];
    let points: Vec<Vec<f64>> = (0..4)
        .map(|i| vec![f64::from(i), f64::from(i * i)])
        .collect();
    let pieces = bezier_pieces(&knots, 4, &points);
    assert_eq!(pieces.len(), 1);
    assert_eq!(pieces[0].span, (0.0, 2.0));
    for (a, b) in pieces[0].points.iter().zip(&points) {
        assert!(a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-12));
    }
}

#[test]
fn few_samples_for_a_short_piece_many_for_a_long_one() {
    let line = |len: f64| vec![vec![0.0, 0.0], vec![len / 2.0, 0.0], vec![len, 0.0]];
    assert_eq!(steps(&line(10.0), 1.0, Sampling::PathLength(50.0)), 1);
    assert_eq!(steps(&line(100.0), 1.0, Sampling::PathLength(50.0)), 3);
    assert_eq!(steps(&line(100.0), 2.0, Sampling::Domain(10.0)), 20);
    // a straight piece has no second derivative: one step for any error tolerance
    assert_eq!(steps(&line(100.0), 1.0, Sampling::ParametricError(0.5)), 1);
    let arc = vec![vec![0.0, 0.0], vec![50.0, 100.0], vec![100.0, 0.0]];
    assert!(steps(&arc, 1.0, Sampling::ParametricError(0.5)) > 10);
    assert_eq!(steps(&arc, 1.0, Sampling::PathLength(0.0)), 65536);
    assert_eq!(
        steps(
            &[vec![f64::NAN, 0.0], vec![1.0, 0.0]],
            1.0,
            Sampling::PathLength(1.0)
        ),
        1
    );
}

#[test]
fn projection_refuses_a_piece_across_infinity() {
    let id = crate::math::Mat4::identity();
    let p = project(&[vec![1.0, 2.0, 0.0, 2.0]], Some(&id), [0, 0, 100, 50]).unwrap();
    assert_eq!(p, vec![vec![25.0, 25.0, 0.0]]);
    assert!(project(
        &[vec![1.0, 0.0, 0.0, 1.0], vec![1.0, 0.0, 0.0, -1.0]],
        None,
        [0; 4]
    )
    .is_none());
}

/// The square [0, 4]² counter-clockwise with a clockwise circle of `n` points about (cx, cy).
fn square_with_hole(cx: f64, cy: f64, r: f64, n: usize) -> Vec<Vec<P2>> {
    let outer = vec![[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0], [0.0, 0.0]];
    let hole: Vec<P2> = (0..=n)
        .map(|k| {
            let a = -(k as f64) * std::f64::consts::TAU / n as f64;
            [cx + r * a.cos(), cy + r * a.sin()]
        })
        .collect();
    vec![outer, hole]
}

/// The area a tiling covers.
fn covered(t: &super::trim::Tiling, us: &[f64], vs: &[f64]) -> f64 {
    let cells: f64 = t
        .runs
        .iter()
        .map(|&(j, i0, i1)| (us[i1] - us[i0]) * (vs[j + 1] - vs[j]))
        .sum();
    cells + t.triangles.iter().map(|c| area(c)).sum::<f64>()
}

#[test]
fn an_untrimmed_border_keeps_every_cell_whole() {
    let us = [0.0, 1.0, 2.0, 3.0, 4.0];
    let t = tile(&square_with_hole(0.0, 0.0, 0.0, 3)[..1], &us, &us);
    assert!(t.triangles.is_empty());
    assert_eq!(t.runs, (0..4).map(|j| (j, 0, 4)).collect::<Vec<_>>());
}

proptest! {
    #[test]
    fn bezier_pieces_are_the_b_spline(
        order in 1usize..6,
        extra in 0usize..5,
        gaps in prop::collection::vec(0u8..4, 14),
        coords in prop::collection::vec(-5.0f64..5.0, 30),
        dims in 1usize..5,
        t in 0.0f64..1.0,
    ) {
        let n = order + extra; // control points
        let mut knots = vec![0.0f64];
        for k in 1..n + order {
            knots.push(knots[k - 1] + f64::from(gaps[k % gaps.len()]) / 2.0);
        }
        prop_assume!(check_knots(&knots, order).is_ok());
        let points: Vec<Vec<f64>> = (0..n).map(|i| (0..dims).map(|c| coords[(i * dims + c) % 30]).collect()).collect();
        let pieces = bezier_pieces(&knots, order, &points);
        let (lo, hi) = (knots[order - 1], knots[n]);
        let u = lo + t * (hi - lo);
        let p = pieces.iter().find(|p| p.span.0 <= u && u <= p.span.1).expect("a piece holds u");
        let data: Vec<f64> = p.points.iter().flatten().copied().collect();
        let map = Map1::new(target1(dims), p.span, dims, order, &data).unwrap();
        let (got, want) = (map.eval(u), de_boor(&knots, order, &points, u));
        for (g, w) in got.iter().zip(&want) {
            prop_assert!((g - w).abs() < 1e-9, "{got:?} != {want:?} at {u}");
        }
        // the pieces join: each starts where the last ended
        for w in pieces.windows(2) {
            prop_assert_eq!(w[0].span.1, w[1].span.0);
        }
    }

    #[test]
    fn bezier_patches_are_the_b_spline_surface(
        (uo, vo) in (1usize..5, 1usize..5),
        (ue, ve) in (0usize..4, 0usize..4),
        coords in prop::collection::vec(-5.0f64..5.0, 40),
        (s, t) in (0.0f64..1.0, 0.0f64..1.0),
    ) {
        let knots = |order: usize, n: usize| -> Vec<f64> {
            (0..n + order).map(|k| k.clamp(order - 1, n) as f64).collect()
        };
        let (nu, nv) = (uo + ue, vo + ve);
        let (uk, vk) = (knots(uo, nu), knots(vo, nv));
        let points: Vec<Vec<Vec<f64>>> = (0..nu)
            .map(|i| (0..nv).map(|j| (0..3).map(|c| coords[(i * 7 + j * 3 + c) % 40]).collect()).collect())
            .collect();
        let patches = bezier_patches((&uk, uo), (&vk, vo), &points);
        prop_assert_eq!(patches.len(), (nu - uo + 1) * (nv - vo + 1));
        let (u, v) = (uk[uo - 1] + s * (uk[nu] - uk[uo - 1]), vk[vo - 1] + t * (vk[nv] - vk[vo - 1]));
        let p = patches
            .iter()
            .find(|p| p.u.0 <= u && u <= p.u.1 && p.v.0 <= v && v <= p.v.1)
            .expect("a patch holds (u, v)");
        let data: Vec<f64> = p.points.iter().flatten().flatten().copied().collect();
        let map = Map2::new(gl::MAP2_VERTEX_3, p.u, (3 * vo, uo), p.v, (3, vo), &data).unwrap();
        let got = map.eval(u, v);
        for c in 0..3 {
            let want: f64 = (0..nu)
                .flat_map(|i| (0..nv).map(move |j| (i, j)))
                .map(|(i, j)| basis(&uk, i, uo, u) * basis(&vk, j, vo, v) * points[i][j][c])
                .sum();
            prop_assert!((got[c] - want).abs() < 1e-9, "{} != {}", got[c], want);
        }
    }

    /// The tiling covers exactly the trimmed region's area, and nothing of the hole.
    #[test]
    fn a_tiling_covers_the_trimmed_region(
        cx in 0.8f64..3.2,
        cy in 0.8f64..3.2,
        r in 0.1f64..0.8,
        n in 3usize..40,
        nu in 1usize..20,
        nv in 1usize..20,
    ) {
        let loops = square_with_hole(cx, cy, r, n);
        let us: Vec<f64> = (0..=nu).map(|i| 4.0 * i as f64 / nu as f64).collect();
        let vs: Vec<f64> = (0..=nv).map(|j| 4.0 * j as f64 / nv as f64).collect();
        let t = tile(&loops, &us, &vs);
        let want = 16.0 + area(&loops[1]);
        prop_assert!((covered(&t, &us, &vs) - want).abs() < 1e-9, "{} != {want}", covered(&t, &us, &vs));
        for c in &t.triangles {
            prop_assert!(area(c) > 0.0);
            let m = [(c[0][0] + c[1][0] + c[2][0]) / 3.0, (c[0][1] + c[1][1] + c[2][1]) / 3.0];
            prop_assert!((m[0] - cx).hypot(m[1] - cy) > r * (std::f64::consts::PI / n as f64).cos() - 1e-9);
        }
    }
}
