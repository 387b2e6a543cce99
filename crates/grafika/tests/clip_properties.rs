//! The clippers against each other, against brute force, and against the fill.

use std::collections::HashSet;

use grafika::canvas::Pixel;
use grafika::clip::homogeneous::{ClipVertex, Volume};
use grafika::clip::line::{self, Algorithm};
use grafika::clip::polygon::sutherland_hodgman;
use grafika::clip::Window;
use grafika::math::{vec2, vec4, Vec2};
use grafika::raster::fill::{self, EdgeTable, FillRule};
use proptest::prelude::*;

fn window() -> impl Strategy<Value = Window> {
    (-20i32..20, -20i32..20, 1i32..30, 1i32..30).prop_map(|(x, y, w, h)| {
        Window::new(x.into(), y.into(), f64::from(x + w), f64::from(y + h)).unwrap()
    })
}

/// Coordinates that often sit exactly on window edges and corners.
fn coordinate() -> impl Strategy<Value = f64> {
    prop_oneof![
        (-40i32..40).prop_map(f64::from),
        -40.0f64..40.0,
        (-80i32..80).prop_map(|v| f64::from(v) / 2.0)
    ]
}

fn point() -> impl Strategy<Value = Vec2> {
    (coordinate(), coordinate()).prop_map(|(x, y)| vec2(x, y))
}

/// The parameter of q along p0 → p1.
fn param(p0: Vec2, p1: Vec2, q: Vec2) -> f64 {
    let d = p1 - p0;
    if d.dot(d) == 0.0 {
        0.0
    } else {
        (q - p0).dot(d) / d.dot(d)
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 3000, ..ProptestConfig::default() })]

    #[test]
    fn line_clippers_agree_with_brute_force(p0 in point(), p1 in point(), w in window()) {
        const N: usize = 20_000;
        let inside: Vec<f64> = (0..=N)
            .map(|k| k as f64 / N as f64)
            .filter(|&t| grafika::clip::point(p0 + (p1 - p0) * t, &w))
            .collect();
        let len = (p1 - p0).length();
        let tol = 2.0 / N as f64;
        for alg in Algorithm::ALL {
            let (got, _) = line::clip(alg, p0, p1, &w);
            match (got, inside.first(), inside.last()) {
                (Some((a, b)), Some(&lo), Some(&hi)) => {
                    let (ta, tb) = (param(p0, p1, a), param(p0, p1, b));
                    prop_assert!(len == 0.0 || ((ta - lo).abs() <= tol && (tb - hi).abs() <= tol), "{:?}: [{}, {}] vs sampled [{}, {}]", alg, ta, tb, lo, hi);
                    prop_assert!(ta <= tb + 1e-12, "{:?} reversed the segment", alg);
                }
                (None, None, None) => {}
                // A visible part shorter than the sampling step may be missed by either side.
                (Some((a, b)), None, None) => prop_assert!((b - a).length() <= tol * len + 1e-9, "{:?} found {:?}–{:?}", alg, a, b),
                (None, Some(&lo), Some(&hi)) => prop_assert!((hi - lo) * len <= tol * len + 1e-9, "{:?} rejected a visible part", alg),
                _ => unreachable!(),
            }
        }
    }

    #[test]
    fn far_segments_agree(a in (-1e9f64..1e9, -1e9f64..1e9), b in (-1e9f64..1e9, -1e9f64..1e9), w in window()) {
        let (p0, p1) = (vec2(a.0, a.1), vec2(b.0, b.1));
        let results: Vec<_> = Algorithm::ALL.iter().map(|&alg| line::clip(alg, p0, p1, &w).0).collect();
        let reference = results[2]; // Liang–Barsky
        for (alg, r) in Algorithm::ALL.iter().zip(&results) {
            match (*r, reference) {
                (Some((a, b)), Some((c, d))) => {
                    prop_assert!((a - c).length() < 1e-4 && (b - d).length() < 1e-4, "{:?}", alg);
                    for q in [a, b] {
                        prop_assert!(q.x >= w.x_min - 1e-4 && q.x <= w.x_max + 1e-4 && q.y >= w.y_min - 1e-4 && q.y <= w.y_max + 1e-4);
                    }
                }
                (None, None) => {}
                // Grazing a corner from 10⁹ away is within rounding either way.
                (Some((a, b)), None) | (None, Some((a, b))) => {
                    prop_assert!((b - a).length() < 1e-4, "{:?}", alg);
                }
            }
        }
    }

    #[test]
    fn homogeneous_lines_at_w_1_match_liang_barsky(p0 in point(), p1 in point()) {
        // In the plane z = 0, w = 1 the GL volume is the window [−1, 1]²; scale the points down.
        let (p0, p1) = (p0 * (1.0 / 20.0), p1 * (1.0 / 20.0));
        let w = Window::new(-1.0, -1.0, 1.0, 1.0).unwrap();
        let v = |p: Vec2| ClipVertex { position: vec4(p.x, p.y, 0.0, 1.0), attributes: () };
        let h = Volume::gl().clip_line(&v(p0), &v(p1));
        let (l, _) = line::liang_barsky(p0, p1, &w);
        match (h, l) {
            (Some((a, b)), Some((c, d))) => {
                prop_assert!((vec2(a.position.x, a.position.y) - c).length() < 1e-12);
                prop_assert!((vec2(b.position.x, b.position.y) - d).length() < 1e-12);
            }
            (None, None) => {}
            // A segment touching the square at a corner: one clipper keeps the single point,
            // the other nothing — both right.
            (None, Some((c, d))) => prop_assert!((d - c).length() < 1e-9, "{:?} vs {:?}", c, d),
            (Some((a, b)), None) => prop_assert!(
                (vec2(a.position.x, a.position.y) - vec2(b.position.x, b.position.y)).length() < 1e-9
            ),
        }
    }
}

/// Pixels whose grid point lies within 1/128 px of an edge of the polygon: there, snapping the
/// clipped polygon's new vertices to the fill's 1/256 grid may move the boundary across them.
fn near_boundary(polygon: &[Vec2], p: Pixel) -> bool {
    let q = vec2(p.x.into(), p.y.into());
    (0..polygon.len()).any(|i| {
        let (a, b) = (polygon[i], polygon[(i + 1) % polygon.len()]);
        let d = b - a;
        let t = if d.dot(d) == 0.0 {
            0.0
        } else {
            ((q - a).dot(d) / d.dot(d)).clamp(0.0, 1.0)
        };
        (a + d * t - q).length() < 1.0 / 128.0
    })
}

fn fill_pixels(polygon: &[Vec2]) -> HashSet<Pixel> {
    let contour: Vec<(f64, f64)> = polygon.iter().map(|p| (p.x, p.y)).collect();
    fill::pixels_of(
        EdgeTable::new(&[contour], FillRule::EvenOdd)
            .unwrap()
            .spans(),
    )
    .collect()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 800, ..ProptestConfig::default() })]

    /// The clipped polygon's fill is the polygon's fill restricted to the window (with the fill's
    /// own convention for the window: x_min ≤ x < x_max, y_min ≤ y < y_max), for convex and
    /// concave polygons.
    #[test]
    fn sutherland_hodgman_fills_like_the_restricted_fill(
        vertices in prop::collection::vec((-30i32..50, -30i32..50), 3..10),
        w in window(),
    ) {
        let polygon: Vec<Vec2> = vertices.iter().map(|&(x, y)| vec2(x.into(), y.into())).collect();
        let (clipped, stages) = sutherland_hodgman(&polygon, &w);
        prop_assert_eq!(stages.len(), 4);
        let inside_window = |p: &Pixel| f64::from(p.x) >= w.x_min && f64::from(p.x) < w.x_max && f64::from(p.y) >= w.y_min && f64::from(p.y) < w.y_max;
        let expected: HashSet<Pixel> = fill_pixels(&polygon).into_iter().filter(inside_window).collect();
        let got = if clipped.is_empty() { HashSet::new() } else { fill_pixels(&clipped) };
        for p in expected.symmetric_difference(&got) {
            prop_assert!(near_boundary(&polygon, *p), "{:?} differs and is not on the polygon's boundary", p);
        }
    }

    /// With edges that are horizontal, vertical or diagonal, every intersection with the window
    /// lands exactly on the 1/256 grid, and the fills are equal pixel for pixel.
    #[test]
    fn sutherland_hodgman_is_exact_for_octilinear_polygons(
        steps in prop::collection::vec((0usize..8, 1i32..12), 3..12),
        w in window(),
    ) {
        let dirs = [(1, 0), (1, 1), (0, 1), (-1, 1), (-1, 0), (-1, -1), (0, -1), (1, -1)];
        let mut p = (0i32, 0i32);
        let mut polygon = vec![vec2(0.0, 0.0)];
        for (d, n) in steps {
            p = (p.0 + dirs[d].0 * n, p.1 + dirs[d].1 * n);
            polygon.push(vec2(p.0.into(), p.1.into()));
        }
        // Back to the start octilinearly too: diagonally, then straight.
        let k = p.0.abs().min(p.1.abs());
        p = (p.0 - p.0.signum() * k, p.1 - p.1.signum() * k);
        polygon.push(vec2(p.0.into(), p.1.into()));
        let (clipped, _) = sutherland_hodgman(&polygon, &w);
        let inside_window = |p: &Pixel| f64::from(p.x) >= w.x_min && f64::from(p.x) < w.x_max && f64::from(p.y) >= w.y_min && f64::from(p.y) < w.y_max;
        let expected: HashSet<Pixel> = fill_pixels(&polygon).into_iter().filter(inside_window).collect();
        let got = if clipped.is_empty() { HashSet::new() } else { fill_pixels(&clipped) };
        prop_assert_eq!(got, expected);
    }
}

#[test]
fn degenerate_and_hostile_segments() {
    let w = Window::new(0.0, 0.0, 10.0, 10.0).unwrap();
    for alg in Algorithm::ALL {
        // A point inside and outside.
        assert!(
            line::clip(alg, vec2(3.0, 3.0), vec2(3.0, 3.0), &w)
                .0
                .is_some(),
            "{alg:?}"
        );
        assert!(
            line::clip(alg, vec2(13.0, 3.0), vec2(13.0, 3.0), &w)
                .0
                .is_none(),
            "{alg:?}"
        );
        // Along an edge: visible.
        let (seg, _) = line::clip(alg, vec2(-5.0, 10.0), vec2(15.0, 10.0), &w);
        assert_eq!(seg, Some((vec2(0.0, 10.0), vec2(10.0, 10.0))), "{alg:?}");
        // NaN: rejected, no panic.
        assert!(
            line::clip(alg, vec2(f64::NAN, 3.0), vec2(3.0, 3.0), &w)
                .0
                .is_none(),
            "{alg:?}"
        );
        let _ = line::clip(
            alg,
            vec2(f64::INFINITY, 3.0),
            vec2(3.0, f64::NEG_INFINITY),
            &w,
        );
    }
}
