//! The tessellator's tests: worked cases, and a property test against the input's winding
//! numbers.
use super::*;

fn area_of(vertices: &[[f64; 3]], out: &Output) -> f64 {
    let at = |i: usize| {
        if i < vertices.len() {
            vertices[i]
        } else {
            out.combined[i - vertices.len()].coords
        }
    };
    out.triangles
        .iter()
        .map(|t| {
            let (a, b, c) = (at(t[0].0), at(t[1].0), at(t[2].0));
            ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])) / 2.0
        })
        .sum()
}

/// A five-pointed star drawn in one stroke: its pentagon centre winds 2, its points 1.
fn star() -> (Vec<[f64; 3]>, Vec<Vec<usize>>) {
    let v: Vec<[f64; 3]> = (0..5)
        .map(|k| {
            let a = std::f64::consts::FRAC_PI_2 + f64::from(k * 2) * std::f64::consts::TAU / 5.0;
            [a.cos(), a.sin(), 0.0]
        })
        .collect();
    (v, vec![vec![0, 1, 2, 3, 4]])
}

#[test]
fn a_square_is_two_triangles_with_boundary_flags() {
    let v = vec![
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [1.0, 1.0, 0.0],
        [0.0, 1.0, 0.0],
    ];
    let out = tessellate(&v, &[vec![0, 1, 2, 3]], &Settings::default(), false).unwrap();
    assert_eq!(out.triangles.len(), 2);
    assert!((area_of(&v, &out) - 1.0).abs() < 1e-12);
    let flags: usize = out.triangles.iter().flatten().filter(|c| c.1).count();
    assert_eq!(flags, 4, "four boundary edges, one diagonal");
}

#[test]
fn the_star_under_each_winding_rule() {
    let (v, c) = star();
    let whole = {
        let s = Settings {
            winding: Winding::NonZero,
            ..Settings::default()
        };
        area_of(&v, &tessellate(&v, &c, &s, true).unwrap())
    };
    let odd = area_of(&v, &tessellate(&v, &c, &Settings::default(), true).unwrap());
    let two = {
        let s = Settings {
            winding: Winding::AbsGeqTwo,
            ..Settings::default()
        };
        area_of(&v, &tessellate(&v, &c, &s, true).unwrap())
    };
    assert!(whole > odd && odd > 0.0 && two > 0.0, "{whole} {odd} {two}");
    assert!(
        (whole - odd - two).abs() < 1e-9,
        "the centre is the difference"
    );
    let negative = Settings {
        winding: Winding::Negative,
        ..Settings::default()
    };
    assert!(tessellate(&v, &c, &negative, true)
        .unwrap()
        .triangles
        .is_empty());
    assert_eq!(
        tessellate(&v, &c, &Settings::default(), true)
            .unwrap()
            .combined
            .len(),
        5
    );
    assert!(
        tessellate(&v, &c, &Settings::default(), false).is_none(),
        "needs combine"
    );
}

#[test]
fn a_square_with_a_hole_and_the_boundary() {
    let v = vec![
        [0.0, 0.0, 0.0],
        [4.0, 0.0, 0.0],
        [4.0, 4.0, 0.0],
        [0.0, 4.0, 0.0],
        [1.0, 1.0, 0.0],
        [1.0, 3.0, 0.0],
        [3.0, 3.0, 0.0],
        [3.0, 1.0, 0.0],
    ];
    let c = vec![vec![0, 1, 2, 3], vec![4, 5, 6, 7]];
    let out = tessellate(&v, &c, &Settings::default(), false).unwrap();
    assert!(
        (area_of(&v, &out) - 12.0).abs() < 1e-9,
        "{}",
        area_of(&v, &out)
    );
    let b = Settings {
        boundary_only: true,
        ..Settings::default()
    };
    let out = tessellate(&v, &c, &b, false).unwrap();
    assert_eq!(out.loops.len(), 2);
    assert!(out.loops.iter().all(|l| l.len() == 4));
}

/// A hole whose nearest outer corner lies beyond the hole itself: the bridge must not cross
/// the hole (it once did, and the face lost all but one triangle).
#[test]
fn a_hole_is_bridged_around_itself() {
    let mut v: Vec<[f64; 3]> = vec![
        [2.0, 4.0, 0.0],
        [2.0, 0.0, 0.0],
        [4.0, 0.0, 0.0],
        [4.0, 4.0, 0.0],
    ];
    v.extend((0..5).map(|k| {
        let a = -f64::from(k) * std::f64::consts::TAU / 5.0;
        [2.48 + 0.1 * a.cos(), 0.8 + 0.1 * a.sin(), 0.0]
    }));
    let s = Settings {
        winding: Winding::Positive,
        ..Settings::default()
    };
    let out = tessellate(&v, &[vec![0, 1, 2, 3], vec![4, 5, 6, 7, 8]], &s, true).unwrap();
    let hole = 5.0 / 2.0 * 0.01 * (std::f64::consts::TAU / 5.0).sin();
    assert!(
        (area_of(&v, &out) - (8.0 - hole)).abs() < 1e-12,
        "{}",
        area_of(&v, &out)
    );
}

#[test]
fn degenerate_input_gives_nothing() {
    let v = vec![[0.0, 0.0, 0.0], [1.0, 1.0, 1.0], [2.0, 2.0, 2.0]];
    let out = tessellate(&v, &[vec![0, 1, 2]], &Settings::default(), false).unwrap();
    assert!(out.triangles.is_empty());
    assert!(tessellate(&[], &[], &Settings::default(), false)
        .unwrap()
        .triangles
        .is_empty());
}

/// The winding number of `p` about the contours (the input, not the tessellation).
fn winding_of(v: &[[f64; 3]], contours: &[Vec<usize>], p: P2) -> i64 {
    let mut w = 0;
    for c in contours {
        for k in 0..c.len() {
            let (a, b) = (v[c[k]], v[c[(k + 1) % c.len()]]);
            let (a, b) = ([a[0], a[1]], [b[0], b[1]]);
            if a[1] <= p[1] {
                if b[1] > p[1] && cross(a, b, p) > 0.0 {
                    w += 1;
                }
            } else if b[1] <= p[1] && cross(a, b, p) < 0.0 {
                w -= 1;
            }
        }
    }
    w
}

/// The distance from `p` to the segment a–b.
fn distance(p: P2, a: P2, b: P2) -> f64 {
    let d = [b[0] - a[0], b[1] - a[1]];
    let l = d[0] * d[0] + d[1] * d[1];
    let t = if l == 0.0 {
        0.0
    } else {
        (((p[0] - a[0]) * d[0] + (p[1] - a[1]) * d[1]) / l).clamp(0.0, 1.0)
    };
    ((p[0] - a[0] - t * d[0]).powi(2) + (p[1] - a[1] - t * d[1]).powi(2)).sqrt()
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(256))]
    /// For random polygons of one or two contours and every rule, every sample point away
    /// from the edges is covered by exactly one triangle if the rule takes its winding
    /// number (computed from the input contours, independently), by none otherwise.
    #[test]
    fn triangles_cover_exactly_the_inside(
        pts in proptest::collection::vec((0u8..=20, 0u8..=20), 3..9),
        split in 0usize..9,
        rule in 0usize..5,
    ) {
        let v: Vec<[f64; 3]> = pts.iter().map(|&(x, y)| [f64::from(x), f64::from(y), 0.0]).collect();
        let n = v.len();
        let contours: Vec<Vec<usize>> = if split >= 3 && split + 3 <= n {
            vec![(0..split).collect(), (split..n).collect()]
        } else {
            vec![(0..n).collect()]
        };
        let winding = [Winding::Odd, Winding::NonZero, Winding::Positive, Winding::Negative, Winding::AbsGeqTwo][rule];
        let s = Settings { winding, normal: [0.0, 0.0, 1.0], ..Settings::default() };
        let out = tessellate(&v, &contours, &s, true).unwrap();
        let at = |i: usize| if i < n { v[i] } else { out.combined[i - n].coords };
        for gy in 0..40 {
            for gx in 0..40 {
                let p = [0.25 + f64::from(gx) * 0.5 + 0.0131, 0.25 + f64::from(gy) * 0.5 + 0.0073];
                let near = contours.iter().any(|c| (0..c.len()).any(|k| {
                    let (a, b) = (v[c[k]], v[c[(k + 1) % c.len()]]);
                    distance(p, [a[0], a[1]], [b[0], b[1]]) < 1e-3
                }));
                // (and from the diagonals, where the triangles meet)
                let on_diagonal = out.triangles.iter().any(|t| (0..3).any(|k| {
                    let (a, b) = (at(t[k].0), at(t[(k + 1) % 3].0));
                    distance(p, [a[0], a[1]], [b[0], b[1]]) < 1e-9
                }));
                if near || on_diagonal {
                    continue;
                }
                let covered = out.triangles.iter().filter(|t| {
                    let [a, b, c] = t.map(|(i, _)| { let q = at(i); [q[0], q[1]] });
                    cross(a, b, p) > 0.0 && cross(b, c, p) > 0.0 && cross(c, a, p) > 0.0
                }).count();
                let want = usize::from(winding.inside(winding_of(&v, &contours, p)));
                proptest::prop_assert_eq!(covered, want, "at {:?}", p);
            }
        }
    }
}
