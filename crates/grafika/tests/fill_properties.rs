//! Fill properties: every polygon fill equals a brute-force inside test of every grid point,
//! triangulations and rectangle partitions tile exactly, filled conics are symmetric and hold
//! their outlines, and hostile input never panics.

use std::collections::{HashMap, HashSet};

use grafika::canvas::{Pixel, PixelRect};
use grafika::raster::fill::{self, EdgeTable, FillRule};
use grafika::raster::{circle, ellipse};
use proptest::prelude::*;

/// Brute force: is grid point (x, y) inside, by the same conventions (vertices snapped to 1/256;
/// an edge counts on scanlines y_min ≤ y < y_max; a crossing at or left of the point counts)?
fn inside(contours: &[Vec<(f64, f64)>], rule: FillRule, x: i64, y: i64) -> bool {
    let snap = |v: f64| (v * 256.0).round() as i128;
    let (px, py) = (i128::from(x) * 256, i128::from(y) * 256);
    let mut winding = 0;
    for c in contours {
        for i in 0..c.len() {
            let (a, b) = (c[i], c[(i + 1) % c.len()]);
            let (ax, ay, bx, by) = (snap(a.0), snap(a.1), snap(b.0), snap(b.1));
            if ay == by {
                continue;
            }
            let ((lx, ly), (hx, hy), dir) = if ay < by {
                ((ax, ay), (bx, by), 1)
            } else {
                ((bx, by), (ax, ay), -1)
            };
            if !(ly <= py && py < hy) {
                continue;
            }
            // crossing x = lx + (py − ly)(hx − lx)/(hy − ly) ≤ px
            if lx * (hy - ly) + (py - ly) * (hx - lx) <= px * (hy - ly) {
                winding += dir;
            }
        }
    }
    rule.inside(winding)
}

fn filled(contours: &[Vec<(f64, f64)>], rule: FillRule, clip: Option<PixelRect>) -> Vec<Pixel> {
    let et = EdgeTable::new(contours, rule).unwrap();
    match clip {
        None => fill::pixels_of(et.spans()).collect(),
        Some(c) => fill::pixels_of(et.spans_clipped(c)).collect(),
    }
}

fn coordinate() -> impl Strategy<Value = f64> {
    prop_oneof![
        (-20i32..40).prop_map(f64::from),
        (-80i32..160).prop_map(|v| f64::from(v) / 4.0),
        -20.0f64..40.0,
    ]
}

fn contour() -> impl Strategy<Value = Vec<(f64, f64)>> {
    prop::collection::vec((coordinate(), coordinate()), 0..12)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 1500, ..ProptestConfig::default() })]

    #[test]
    fn polygon_fill_equals_brute_force(
        contours in prop::collection::vec(contour(), 1..4),
        nonzero in any::<bool>(),
    ) {
        let rule = if nonzero { FillRule::NonZero } else { FillRule::EvenOdd };
        let got = filled(&contours, rule, None);
        let set: HashSet<_> = got.iter().copied().collect();
        prop_assert_eq!(set.len(), got.len(), "a pixel was filled twice");
        for y in -22..42 {
            for x in -22..42 {
                prop_assert_eq!(set.contains(&Pixel::new(x, y)), inside(&contours, rule, x.into(), y.into()), "({}, {})", x, y);
            }
        }
        // Clipped: the same pixels restricted to the window.
        let clip = PixelRect { x_min: 0, y_min: 3, x_max: 17, y_max: 25 };
        let clipped = filled(&contours, rule, Some(clip));
        let expected: Vec<_> = got.iter().copied().filter(|p| clip.contains(*p)).collect();
        prop_assert_eq!(clipped, expected);
    }

    #[test]
    fn triangles_equal_their_polygon(a in (coordinate(), coordinate()), b in (coordinate(), coordinate()), c in (coordinate(), coordinate())) {
        let fast: Vec<_> = fill::triangle(a, b, c, None).unwrap().collect();
        let et = EdgeTable::new(&[vec![a, b, c]], FillRule::EvenOdd).unwrap();
        prop_assert_eq!(fast, et.spans().collect::<Vec<_>>());
    }

    #[test]
    fn triangulations_tile_their_rectangle(
        cols in 1usize..6, rows in 1usize..6,
        jitter in prop::collection::vec((-0.2f64..0.2, -0.2f64..0.2), 49),
        diagonals in prop::collection::vec(any::<bool>(), 36),
        cell in 2.0f64..9.0,
    ) {
        // A jittered grid of vertices (±0.2 of a cell keeps every quad convex, so its two
        // triangles cannot overlap); boundary vertices stay on the rectangle's sides.
        let vertex = |i: usize, j: usize| {
            let (dx, dy) = jitter[i * 7 + j];
            let x = if i == 0 || i == cols { i as f64 * cell } else { (i as f64 + dx) * cell };
            let y = if j == 0 || j == rows { j as f64 * cell } else { (j as f64 + dy) * cell };
            (x, y)
        };
        let mut count: HashMap<Pixel, u32> = HashMap::new();
        for i in 0..cols {
            for j in 0..rows {
                let (p00, p10, p01, p11) = (vertex(i, j), vertex(i + 1, j), vertex(i, j + 1), vertex(i + 1, j + 1));
                let tris = if diagonals[i * 6 + j] {
                    [(p00, p10, p11), (p00, p11, p01)]
                } else {
                    [(p00, p10, p01), (p10, p11, p01)]
                };
                for (a, b, c) in tris {
                    for p in fill::pixels_of(fill::triangle(a, b, c, None).unwrap()) {
                        *count.entry(p).or_default() += 1;
                    }
                }
            }
        }
        // The rectangle's sides as the fill sees them: snapped to 1/256 pixel.
        let snapped = |v: f64| (v * 256.0).round() / 256.0;
        let (w, h) = (snapped(cols as f64 * cell), snapped(rows as f64 * cell));
        for y in -1..=(h.ceil() as i32) {
            for x in -1..=(w.ceil() as i32) {
                let inside = f64::from(x) >= 0.0 && f64::from(x) < w && f64::from(y) >= 0.0 && f64::from(y) < h;
                let n = count.get(&Pixel::new(x, y)).copied().unwrap_or(0);
                prop_assert_eq!(n, u32::from(inside), "({}, {}) covered {} times", x, y, n);
            }
        }
    }

    #[test]
    fn rectangle_partitions_tile(cuts in prop::collection::vec((any::<bool>(), 0.0f64..1.0), 0..12)) {
        // Guillotine cuts of [0, 40) × [0, 30) into rectangles with integer corners.
        let mut rects = vec![(0, 0, 40, 30)];
        for (vertical, at) in cuts {
            let (x0, y0, x1, y1) = rects.remove(0);
            if vertical && x1 - x0 > 1 {
                let x = x0 + 1 + ((x1 - x0 - 1) as f64 * at) as i32;
                rects.extend([(x0, y0, x, y1), (x, y0, x1, y1)]);
            } else if !vertical && y1 - y0 > 1 {
                let y = y0 + 1 + ((y1 - y0 - 1) as f64 * at) as i32;
                rects.extend([(x0, y0, x1, y), (x0, y, x1, y1)]);
            } else {
                rects.push((x0, y0, x1, y1));
            }
        }
        let mut count: HashMap<Pixel, u32> = HashMap::new();
        for (x0, y0, x1, y1) in rects {
            for p in fill::pixels_of(fill::rectangle(x0, y0, x1, y1)) {
                *count.entry(p).or_default() += 1;
            }
        }
        prop_assert_eq!(count.len(), 40 * 30);
        prop_assert!(count.values().all(|&n| n == 1));
    }

    #[test]
    fn filled_conics_are_symmetric_and_hold_their_outlines(r in 0i64..120, a in 0i64..120, b in 0i64..120) {
        let disc: HashSet<_> = fill::pixels_of(fill::filled_circle((0, 0), r, None).unwrap()).collect();
        let oval: HashSet<_> = fill::pixels_of(fill::filled_ellipse((0, 0), a, b, None).unwrap()).collect();
        for p in &disc {
            for q in [(p.y, p.x), (-p.x, p.y), (p.x, -p.y)] {
                prop_assert!(disc.contains(&Pixel::new(q.0, q.1)));
            }
        }
        for p in &oval {
            prop_assert!(oval.contains(&Pixel::new(-p.x, p.y)) && oval.contains(&Pixel::new(p.x, -p.y)));
        }
        let adjacent = |set: &HashSet<Pixel>, p: Pixel| {
            (-1..=1).any(|dx| (-1..=1).any(|dy| set.contains(&Pixel::new(p.x + dx, p.y + dy))))
        };
        for p in circle::circle(circle::Algorithm::Midpoint, (0, 0), r).unwrap() {
            prop_assert!(adjacent(&disc, p));
        }
        for p in ellipse::ellipse((0, 0), a, b).unwrap() {
            prop_assert!(adjacent(&oval, p));
        }
    }
}

#[test]
fn hostile_polygons_never_panic() {
    let clip = PixelRect::of_size(128, 128).unwrap();
    let hostile: Vec<Vec<Vec<(f64, f64)>>> = vec![
        vec![],
        vec![vec![]],
        vec![vec![(5.0, 5.0)]],
        vec![vec![(5.0, 5.0), (5.0, 5.0), (5.0, 5.0)]],
        vec![vec![(0.0, 0.0), (1e9, 1e9)]],
        vec![vec![(0.0, 0.0), (50.0, 50.0), (100.0, 100.0)]],
        vec![vec![(-1e9, -1e9), (1e9, -1e9), (1e9, 1e9), (-1e9, 1e9)]],
        vec![vec![(-2.1e9, 0.0), (2.1e9, 1.0), (0.0, 2.1e9)]],
    ];
    for contours in &hostile {
        for rule in [FillRule::EvenOdd, FillRule::NonZero] {
            let et = EdgeTable::new(contours, rule).unwrap();
            assert!(et.spans_clipped(clip).count() <= 128 * 2);
        }
    }
    for bad in [f64::NAN, f64::INFINITY, -f64::INFINITY, 1e300] {
        assert!(EdgeTable::new(
            &[vec![(0.0, 0.0), (bad, 1.0), (1.0, 2.0)]],
            FillRule::EvenOdd
        )
        .is_err());
        assert!(fill::triangle((0.0, 0.0), (1.0, bad), (2.0, 0.0), None).is_err());
    }
}
