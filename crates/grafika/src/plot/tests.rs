use super::*;

/// Sub-pixels per pixel side of the reference's coverage buffer.
const K: usize = 8;

/// A band of the reference: the segments to light, then the polygons to cover.
type RefBand = (Vec<(Vec2, Vec2)>, Vec<Vec<Vec2>>);

/// The brute-force reference: the same grid's strips rendered front to back into a dense
/// coverage buffer (first come, first served — a z-buffer for surfaces drawn in depth order).
/// A line's point is lit when its sub-pixel is not yet covered; after each band its strip
/// (between consecutive x-lines, or the band's cells when z-pieces are drawn too) is filled,
/// column by column, between the lowest and highest of its edges there. Returns the lit
/// pixels.
fn reference(p: &Plot, spec: &Spec) -> std::collections::HashSet<(i64, i64)> {
    let (w, h) = (spec.size.0 as usize * K, spec.size.1 as usize * K);
    let (m, n) = spec.grid;
    let (sa, ca) = spec.view.0.to_radians().sin_cos();
    let pt = |i: usize, j: usize| p.points[j][i].expect("finite test functions");
    let z_order: Vec<usize> = if ca > 0.0 {
        (0..n).collect()
    } else {
        (0..n).rev().collect()
    };
    let x_order: Vec<usize> = if sa > 0.0 {
        (0..m).collect()
    } else {
        (0..m).rev().collect()
    };
    // Bands: (segments to light, polygons to fill afterwards).
    let mut bands: Vec<RefBand> = Vec::new();
    let line =
        |pts: Vec<Vec2>| -> Vec<(Vec2, Vec2)> { pts.windows(2).map(|s| (s[0], s[1])).collect() };
    let strip = |a: Vec<Vec2>, mut b: Vec<Vec2>| {
        b.reverse();
        let mut poly = a;
        poly.extend(b);
        poly
    };
    match spec.lines {
        Lines::X => {
            for (k, &j) in z_order.iter().enumerate() {
                let row = |j: usize| (0..m).map(|i| pt(i, j)).collect::<Vec<_>>();
                let fill = if k > 0 {
                    vec![strip(row(z_order[k - 1]), row(j))]
                } else {
                    vec![]
                };
                bands.push((line(row(j)), fill));
            }
        }
        Lines::Z => {
            for (k, &i) in x_order.iter().enumerate() {
                let col = |i: usize| (0..n).map(|j| pt(i, j)).collect::<Vec<_>>();
                let fill = if k > 0 {
                    vec![strip(col(x_order[k - 1]), col(i))]
                } else {
                    vec![]
                };
                bands.push((line(col(i)), fill));
            }
        }
        Lines::Both | Lines::Overlaid => {
            assert_eq!(spec.lines, Lines::Both, "the overlay has no reference");
            for (k, &j) in z_order.iter().enumerate() {
                let mut segs = line((0..m).map(|i| pt(i, j)).collect());
                let mut fill = Vec::new();
                if k > 0 {
                    let prev = z_order[k - 1];
                    for i in 0..m {
                        segs.push((pt(i, prev), pt(i, j)));
                    }
                    for i in 0..m - 1 {
                        fill.push(vec![pt(i, prev), pt(i + 1, prev), pt(i + 1, j), pt(i, j)]);
                    }
                }
                bands.push((segs, fill));
            }
        }
    }
    let mut covered = vec![false; w * h];
    let mut lit = std::collections::HashSet::new();
    let sub = |q: Vec2| {
        (
            (q.x * K as f64).floor() as i64,
            (q.y * K as f64).floor() as i64,
        )
    };
    for (segs, fill) in bands {
        for (a, b) in segs {
            let steps = ((b - a).length() * 2.0 * K as f64).ceil().max(1.0) as usize;
            for s in 0..=steps {
                let q = a + (b - a) * (s as f64 / steps as f64);
                let (sx, sy) = sub(q);
                if sx < 0 || sy < 0 || sx as usize >= w || sy as usize >= h {
                    continue;
                }
                if !covered[sy as usize * w + sx as usize] {
                    lit.insert((sx / K as i64, sy / K as i64));
                }
            }
        }
        for poly in fill {
            // Column by column: cover the sub-pixels whose centres lie between the lowest and
            // the highest crossing of the polygon's edges with the column's centre line.
            let xs = poly.iter().map(|q| q.x * K as f64);
            let (x_lo, x_hi) = xs.fold((f64::INFINITY, f64::NEG_INFINITY), |(l, r), x| {
                (l.min(x), r.max(x))
            });
            for cx in (x_lo - 0.5).ceil().max(0.0) as usize
                ..=((x_hi - 0.5).floor().min(w as f64 - 1.0)) as usize
            {
                let xc = cx as f64 + 0.5;
                let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
                for e in 0..poly.len() {
                    let (a, b) = (poly[e] * K as f64, poly[(e + 1) % poly.len()] * K as f64);
                    let (l, r) = if a.x <= b.x { (a, b) } else { (b, a) };
                    if xc < l.x || xc > r.x || l.x == r.x {
                        continue;
                    }
                    let y = l.y + (r.y - l.y) * (xc - l.x) / (r.x - l.x);
                    lo = lo.min(y);
                    hi = hi.max(y);
                }
                if lo > hi {
                    continue;
                }
                let first = (lo - 0.5).ceil().max(0.0) as usize;
                let last = ((hi - 0.5).floor()).min(h as f64 - 1.0);
                if last < 0.0 {
                    continue;
                }
                for cy in first..=last as usize {
                    covered[cy * w + cx] = true;
                }
            }
        }
    }
    lit
}

/// The pixels the plot's visible segments pass through, and the crossings: the ends of
/// visible pieces that are not grid points.
fn drawn(p: &Plot) -> (std::collections::HashSet<(i64, i64)>, Vec<Vec2>) {
    let mut lit = std::collections::HashSet::new();
    let mut crossings = Vec::new();
    let grid: Vec<Vec2> = p.points.iter().flatten().flatten().copied().collect();
    for s in &p.segments {
        let steps = ((s.b - s.a).length() * 2.0 * K as f64).ceil().max(1.0) as usize;
        for k in 0..=steps {
            let q = s.a + (s.b - s.a) * (k as f64 / steps as f64);
            lit.insert((q.x.floor() as i64, q.y.floor() as i64));
        }
        for e in [s.a, s.b] {
            if grid.iter().all(|g| (*g - e).length() > 1e-6) {
                crossings.push(e);
            }
        }
    }
    (lit, crossings)
}

fn near_crossing(px: (i64, i64), crossings: &[Vec2]) -> bool {
    let c = vec2(px.0 as f64 + 0.5, px.1 as f64 + 0.5);
    crossings
        .iter()
        .any(|q| (q.x - c.x).abs() <= 1.5 && (q.y - c.y).abs() <= 1.5)
}

fn check_against_reference(f: &dyn Fn(f64, f64) -> f64, spec: Spec) {
    let p = plot(f, &spec).unwrap();
    let want = reference(&p, &spec);
    let (got, crossings) = drawn(&p);
    let bad: Vec<_> = got
        .symmetric_difference(&want)
        .filter(|px| !near_crossing(**px, &crossings))
        .collect();
    // Away from crossings, what is left is the buffer's rounding where a line runs within a
    // sub-pixel of the silhouette: over the test's 36 plots 65 of 149,228 pixels with 4
    // sub-pixels a side, 21 with 8, 8 with 16 — a few pixels per plot at most.
    assert!(
        bad.len() <= 3.max(want.len() / 500),
        "{:?} {:?}: {} of {} pixels differ away from crossings, e.g. {:?}",
        spec.lines,
        spec.view,
        bad.len(),
        want.len(),
        &bad[..bad.len().min(8)]
    );
    assert!(want.len() > 500, "the plot draws something");
}

type Function = Box<dyn Fn(f64, f64) -> f64>;

fn functions() -> Vec<(&'static str, Function)> {
    vec![
        ("sin x cos z", Box::new(|x: f64, z: f64| x.sin() * z.cos())),
        (
            "bump",
            Box::new(|x: f64, z: f64| 2.5 * (-(x * x + z * z) / 2.0).exp()),
        ),
        ("saddle", Box::new(|x: f64, z: f64| (x * x - z * z) / 4.0)),
    ]
}

#[test]
fn the_horizon_plot_equals_the_strips_rendered_front_to_back() {
    for (_, f) in functions() {
        for view in [(30.0, 30.0), (-50.0, 20.0), (125.0, 40.0), (200.0, -25.0)] {
            for lines in [Lines::X, Lines::Z, Lines::Both] {
                let spec = Spec {
                    grid: (17, 13),
                    lines,
                    view,
                    size: (320, 240),
                    ..Spec::default()
                };
                check_against_reference(f.as_ref(), spec);
            }
        }
    }
}

#[test]
fn hidden_lines_are_hidden() {
    // A bump seen from above hides part of the lines behind it: fewer visible pieces' length
    // than the whole grid.
    let spec = Spec {
        lines: Lines::X,
        view: (20.0, 15.0),
        ..Spec::default()
    };
    let p = plot(|x, z| 3.0 * (-(x * x + z * z)).exp(), &spec).unwrap();
    let visible: f64 = p.segments.iter().map(|s| (s.b - s.a).length()).sum();
    let mut all = 0.0;
    for row in &p.points {
        for w in row.windows(2) {
            all += (w[1].unwrap() - w[0].unwrap()).length();
        }
    }
    assert!(
        visible < 0.95 * all && visible > 0.5 * all,
        "{visible} of {all}"
    );
    assert!(p.break_points > 41);
}

#[test]
fn the_overlay_shows_z_lines_that_the_combination_hides() {
    // Slide 303: on a coarse grid of bumps, z-lines that the x-lines hide poke through when
    // the two pictures are overlaid.
    let f = |x: f64, z: f64| (2.0 * x).sin() * (2.0 * z).sin();
    let length = |lines: Lines| {
        let spec = Spec {
            lines,
            grid: (11, 11),
            view: (30.0, 20.0),
            ..Spec::default()
        };
        plot(f, &spec)
            .unwrap()
            .segments
            .iter()
            .filter(|s| matches!(s.line, Line::Z(_)))
            .map(|s| (s.b - s.a).length())
            .sum::<f64>()
    };
    let (both, overlaid) = (length(Lines::Both), length(Lines::Overlaid));
    assert!(
        overlaid > both * 1.02,
        "overlay {overlaid}, combined {both}"
    );
}

#[test]
fn samples_that_are_not_finite_break_the_lines() {
    let e = expr::Expr::parse("ln(x) + 1/z").unwrap();
    let spec = Spec {
        x: (-1.0, 2.0),
        z: (-1.0, 1.0),
        grid: (13, 10),
        ..Spec::default()
    };
    let p = plot(|x, z| e.eval(x, z), &spec).unwrap();
    assert!(!p.segments.is_empty());
    // Every piece lies on a grid segment whose both ends are finite.
    let on = |s: &Segment, a: Vec2, b: Vec2| {
        let d = |q: Vec2| ((q - a).cross(b - a)).abs() / (b - a).length();
        d(s.a) < 1e-6 && d(s.b) < 1e-6
    };
    for s in &p.segments {
        let ok = match s.line {
            Line::X(j) => p.points[j].windows(2).any(|w| match (w[0], w[1]) {
                (Some(a), Some(b)) => on(s, a, b) && s.a.x.min(s.b.x) >= a.x.min(b.x) - 1e-6,
                _ => false,
            }),
            Line::Z(i) => {
                (0..p.points.len() - 1).any(|j| match (p.points[j][i], p.points[j + 1][i]) {
                    (Some(a), Some(b)) => on(s, a, b),
                    _ => false,
                })
            }
        };
        assert!(ok, "{s:?} is not on a finite grid segment");
        assert!(s.a.is_finite() && s.b.is_finite());
    }
    // x = −1 … 0 and z = 0 give non-finite samples.
    assert!(p.points[0][0].is_none() && p.points[0][12].is_some());
}

#[test]
fn bad_specs_are_refused() {
    let f = |x: f64, z: f64| x + z;
    let bad = [
        Spec {
            x: (1.0, 1.0),
            ..Spec::default()
        },
        Spec {
            z: (f64::NAN, 1.0),
            ..Spec::default()
        },
        Spec {
            grid: (1, 10),
            ..Spec::default()
        },
        Spec {
            grid: (usize::MAX, 3),
            ..Spec::default()
        },
        Spec {
            view: (30.0, 90.0),
            ..Spec::default()
        },
        Spec {
            view: (f64::INFINITY, 10.0),
            ..Spec::default()
        },
        Spec {
            view: (90.0, 10.0),
            lines: Lines::X,
            ..Spec::default()
        },
        Spec {
            view: (180.0, 10.0),
            lines: Lines::Z,
            ..Spec::default()
        },
        Spec {
            size: (0, 10),
            ..Spec::default()
        },
    ];
    for spec in bad {
        assert!(plot(f, &spec).is_err(), "{spec:?}");
    }
    // Edge-on lines that are not drawn do not matter.
    assert!(plot(
        f,
        &Spec {
            view: (90.0, 10.0),
            lines: Lines::Z,
            ..Spec::default()
        }
    )
    .is_ok());
    // A function that is huge somewhere still gives a bounded, finite picture.
    let p = plot(|x, _| if x > 2.9 { 1e300 } else { x }, &Spec::default()).unwrap();
    assert!(p
        .segments
        .iter()
        .all(|s| s.a.is_finite() && s.b.is_finite()));
}
