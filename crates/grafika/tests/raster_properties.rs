//! Properties every line, circle and ellipse algorithm must have, for random input (proptest),
//! and exhaustive agreement of the clipped (bounded-work) paths with the unclipped algorithms.

use std::collections::HashSet;

use grafika::canvas::{Pixel, PixelRect};
use grafika::raster::{circle, ellipse, line};
use proptest::prelude::*;

fn is_neighbour(p: Pixel, q: Pixel) -> bool {
    let (dx, dy) = ((p.x - q.x).abs(), (p.y - q.y).abs());
    dx <= 1 && dy <= 1 && (dx, dy) != (0, 0)
}

/// Every pixel has an 8-neighbour in the set (for closed curves) and the set is one component.
fn is_connected_closed(pixels: &[Pixel]) -> bool {
    let set: HashSet<Pixel> = pixels.iter().copied().collect();
    let Some(&start) = pixels.first() else {
        return true;
    };
    let mut seen = HashSet::from([start]);
    let mut todo = vec![start];
    while let Some(p) = todo.pop() {
        for dx in -1..=1 {
            for dy in -1..=1 {
                let q = Pixel::new(p.x + dx, p.y + dy);
                if set.contains(&q) && seen.insert(q) {
                    todo.push(q);
                }
            }
        }
    }
    seen.len() == set.len()
}

fn neighbours(set: &HashSet<Pixel>, p: Pixel) -> usize {
    let mut n = 0;
    for dx in -1..=1 {
        for dy in -1..=1 {
            if (dx, dy) != (0, 0) && set.contains(&Pixel::new(p.x + dx, p.y + dy)) {
                n += 1;
            }
        }
    }
    n
}

fn no_duplicates(pixels: &[Pixel]) -> bool {
    pixels.iter().collect::<HashSet<_>>().len() == pixels.len()
}

fn coord() -> impl Strategy<Value = i32> {
    -300i32..300
}

fn far() -> impl Strategy<Value = i32> {
    prop_oneof![-300i32..300, -1_000_000i32..1_000_000, any::<i32>()]
}

fn rect() -> impl Strategy<Value = PixelRect> {
    (-100i32..100, -100i32..100, 1i32..120, 1i32..120).prop_map(|(x, y, w, h)| PixelRect {
        x_min: x,
        y_min: y,
        x_max: x + w - 1,
        y_max: y + h - 1,
    })
}

/// How far the pixel is from the ideal line along the minor axis, as (2·dmajor·error, dmajor):
/// within half a pixel when |first| ≤ |second|, exactly on a midpoint when they are equal.
fn minor_error(p0: Pixel, p1: Pixel, p: Pixel) -> (i128, i128) {
    let (dx, dy) = (
        i128::from(p1.x) - i128::from(p0.x),
        i128::from(p1.y) - i128::from(p0.y),
    );
    let (major, minor, dmaj, dmin, m0, n0) = if dx.abs() >= dy.abs() {
        (p.x, p.y, dx, dy, p0.x, p0.y)
    } else {
        (p.y, p.x, dy, dx, p0.y, p0.x)
    };
    let (major, minor, m0, n0) = (
        i128::from(major),
        i128::from(minor),
        i128::from(m0),
        i128::from(n0),
    );
    if dmaj == 0 {
        return (2 * (minor - n0), 1);
    }
    // ideal minor = n0 + dmin·(major − m0)/dmaj
    (2 * ((minor - n0) * dmaj - dmin * (major - m0)), dmaj)
}

fn within_half(p0: Pixel, p1: Pixel, p: Pixel) -> bool {
    let (num, den) = minor_error(p0, p1, p);
    num.abs() <= den.abs()
}

fn on_midpoint(p0: Pixel, p1: Pixel, p: Pixel) -> bool {
    let (num, den) = minor_error(p0, p1, p);
    num.abs() == den.abs()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, ..ProptestConfig::default() })]

    #[test]
    fn lines_have_the_promised_shape(x0 in coord(), y0 in coord(), x1 in coord(), y1 in coord()) {
        let (p0, p1) = (Pixel::new(x0, y0), Pixel::new(x1, y1));
        let n = (x1 - x0).abs().max((y1 - y0).abs()) as usize + 1;
        let mid: Vec<_> = line::Midpoint::new(p0, p1).collect();
        let dda: Vec<_> = line::Dda::new(p0, p1).collect();
        for pixels in [&mid, &dda] {
            prop_assert_eq!(pixels.len(), n);
            prop_assert_eq!(pixels[0], p0);
            prop_assert_eq!(*pixels.last().unwrap(), p1);
            prop_assert!(no_duplicates(pixels));
            prop_assert!(pixels.windows(2).all(|w| is_neighbour(w[0], w[1])));
            for &p in pixels.iter() {
                prop_assert!(within_half(p0, p1, p));
            }
        }
        // Same pixel set from either end.
        let mut back: Vec<_> = line::Midpoint::new(p1, p0).collect();
        back.reverse();
        prop_assert_eq!(&back, &mid);
        // DDA = midpoint except where the ideal line passes exactly through a midpoint.
        for (m, d) in mid.iter().zip(&dda) {
            if m != d {
                prop_assert!(on_midpoint(p0, p1, *m) && on_midpoint(p0, p1, *d), "{:?} vs {:?}", m, d);
            }
        }
    }

    #[test]
    fn clipped_lines_are_the_unclipped_pixels_inside(
        x0 in coord(), y0 in coord(), x1 in coord(), y1 in coord(), r in rect()
    ) {
        let (p0, p1) = (Pixel::new(x0, y0), Pixel::new(x1, y1));
        let mid: Vec<_> = line::Midpoint::new(p0, p1).filter(|p| r.contains(*p)).collect();
        prop_assert_eq!(line::Midpoint::clipped(p0, p1, r).collect::<Vec<_>>(), mid);
        let dda: Vec<_> = line::Dda::new(p0, p1).filter(|p| r.contains(*p)).collect();
        prop_assert_eq!(line::Dda::clipped(p0, p1, r).collect::<Vec<_>>(), dda);
    }

    #[test]
    fn far_lines_clip_to_a_consistent_window(x0 in far(), y0 in far(), x1 in far(), y1 in far(), r in rect()) {
        // The clipped pixels are a run of the line: consecutive, inside, and each one is the pixel
        // the exact closed form puts at that major coordinate (checked through 8-connectedness and
        // the distance bound, which the unclipped property establishes).
        let (p0, p1) = (Pixel::new(x0, y0), Pixel::new(x1, y1));
        for pixels in [
            line::Midpoint::clipped(p0, p1, r).collect::<Vec<_>>(),
            line::Dda::clipped(p0, p1, r).collect::<Vec<_>>(),
        ] {
            prop_assert!(pixels.len() <= 240);
            prop_assert!(pixels.iter().all(|p| r.contains(*p)));
            prop_assert!(pixels.windows(2).all(|w| is_neighbour(w[0], w[1])));
            for &p in &pixels {
                prop_assert!(within_half(p0, p1, p));
            }
        }
    }

    #[test]
    fn circles_have_the_promised_shape(xc in coord(), yc in coord(), r in 0i64..400) {
        for alg in circle::Algorithm::ALL {
            let pixels: Vec<_> = circle::circle(alg, (xc, yc), r).unwrap().collect();
            prop_assert!(no_duplicates(&pixels), "{:?}", alg);
            let set: HashSet<_> = pixels.iter().copied().collect();
            for &p in &pixels {
                let (x, y) = (i64::from(p.x - xc), i64::from(p.y - yc));
                // 8-way symmetry (the explicit method mirrors a quarter: 4-way).
                let images: &[(i64, i64)] = if alg == circle::Algorithm::Explicit {
                    &[(-x, y), (x, -y), (-x, -y)]
                } else {
                    &[(y, x), (-x, y), (x, -y), (-y, -x)]
                };
                for &(u, v) in images {
                    prop_assert!(set.contains(&Pixel::new(xc + u as i32, yc + v as i32)));
                }
                if alg.is_connected() {
                    prop_assert!((x * x + y * y - r * r).abs() <= r, "{:?} {} {}", alg, x, y);
                } else {
                    let dist = ((x * x + y * y) as f64).sqrt() - r as f64;
                    prop_assert!(dist.abs() <= 0.75, "{:?} {} {} {}", alg, x, y, dist);
                }
            }
            if alg != circle::Algorithm::Explicit {
                // The polar method steps at most one pixel per 1/R radian: no gaps either.
                prop_assert!(is_connected_closed(&pixels), "{:?}", alg);
            }
            if alg.is_connected() {
                // No gaps: every pixel has at least two 8-neighbours on the curve.
                let gaps = pixels.iter().filter(|p| neighbours(&set, **p) < 2).count();
                prop_assert!(gaps == 0 || r == 0);
            }
        }
        let first: Vec<_> = circle::circle(circle::Algorithm::Midpoint, (xc, yc), r).unwrap().collect();
        let second: Vec<_> = circle::circle(circle::Algorithm::Midpoint2, (xc, yc), r).unwrap().collect();
        prop_assert_eq!(first, second);
    }

    #[test]
    fn clipped_circles_are_the_unclipped_pixels_inside(
        xc in coord(), yc in coord(), r in 0i64..400, rect in rect()
    ) {
        for alg in circle::Algorithm::ALL {
            let all: Vec<_> = circle::circle(alg, (xc, yc), r).unwrap().filter(|p| rect.contains(*p)).collect();
            let clipped: Vec<_> = circle::clipped(alg, (xc, yc), r, rect).unwrap().collect();
            prop_assert_eq!(clipped, all, "{:?}", alg);
        }
    }

    #[test]
    fn ellipses_have_the_promised_shape(xc in coord(), yc in coord(), a in 0i64..300, b in 0i64..300) {
        let pixels: Vec<_> = ellipse::ellipse((xc, yc), a, b).unwrap().collect();
        prop_assert!(no_duplicates(&pixels));
        prop_assert!(is_connected_closed(&pixels));
        let set: HashSet<_> = pixels.iter().copied().collect();
        for &p in &pixels {
            let (x, y) = (p.x - xc, p.y - yc);
            prop_assert!(set.contains(&Pixel::new(xc - x, yc + y)) && set.contains(&Pixel::new(xc + x, yc - y)));
        }
        prop_assert!(set.contains(&Pixel::new(xc + a as i32, yc)) && set.contains(&Pixel::new(xc, yc + b as i32)));
        // Each pixel within ½ pixel of the true curve along x or along y. The region test is
        // made at the midpoint, so at the region change a pixel can miss by a hair more: allow
        // 0.01 px (the largest excess over all a, b < 320 is 0.0001).
        let (af, bf) = (a as f64, b as f64);
        for &p in &pixels {
            let (x, y) = (f64::from(p.x - xc).abs(), f64::from(p.y - yc).abs());
            if a == 0 || b == 0 {
                prop_assert!(x <= af && y <= bf);
                continue;
            }
            let ex = x - af * (1.0 - (y / bf).powi(2)).max(0.0).sqrt();
            let ey = y - bf * (1.0 - (x / af).powi(2)).max(0.0).sqrt();
            prop_assert!(ex.abs().min(ey.abs()) <= 0.51, "a={} b={} {:?} {} {}", a, b, p, ex, ey);
        }
    }

    #[test]
    fn clipped_ellipses_are_the_unclipped_pixels_inside(
        xc in coord(), yc in coord(), a in 0i64..400, b in 0i64..400, rect in rect()
    ) {
        let all: Vec<_> = ellipse::ellipse((xc, yc), a, b).unwrap().filter(|p| rect.contains(*p)).collect();
        let clipped: Vec<_> = ellipse::clipped((xc, yc), a, b, rect).unwrap().collect();
        prop_assert_eq!(clipped, all);
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 40, ..ProptestConfig::default() })]

    /// Large curves passing through a small window anywhere along them: the closed forms hold far
    /// from the start, including around the 45° points.
    #[test]
    fn large_curves_clip_exactly(
        r in 1_000i64..150_000, a in 1_000i64..150_000, b in 1_000i64..150_000,
        theta in 0.0f64..std::f64::consts::TAU, window in rect()
    ) {
        let (cx, cy) = (f64::from(window.x_min + window.x_max) / 2.0, f64::from(window.y_min + window.y_max) / 2.0);
        // The centre is rounded to a pixel, so the curve passes within about 1.2 pixels of the
        // window's centre: only a window of at least 3 × 3 is sure to catch a pixel of it (a
        // 1-pixel window can be missed — CI found r = 58182 at θ = 4.75).
        let wide = window.x_max - window.x_min >= 2 && window.y_max - window.y_min >= 2;
        let centre = ((cx - r as f64 * theta.cos()).round() as i32, (cy - r as f64 * theta.sin()).round() as i32);
        for alg in circle::Algorithm::ALL {
            let all: Vec<_> = circle::circle(alg, centre, r).unwrap().filter(|p| window.contains(*p)).collect();
            let clipped: Vec<_> = circle::clipped(alg, centre, r, window).unwrap().collect();
            prop_assert!(!all.is_empty() || !wide || alg == circle::Algorithm::Explicit);
            prop_assert_eq!(clipped, all, "{:?}", alg);
        }
        let centre = ((cx - a as f64 * theta.cos()).round() as i32, (cy - b as f64 * theta.sin()).round() as i32);
        let all: Vec<_> = ellipse::ellipse(centre, a, b).unwrap().filter(|p| window.contains(*p)).collect();
        let clipped: Vec<_> = ellipse::clipped(centre, a, b, window).unwrap().collect();
        prop_assert!(!all.is_empty() || !wide);
        prop_assert_eq!(clipped, all);
    }
}

#[test]
fn ellipse_closed_form_matches_exhaustively() {
    let everything = PixelRect {
        x_min: -1000,
        y_min: -1000,
        x_max: 1000,
        y_max: 1000,
    };
    for a in 0..70 {
        for b in 0..70 {
            let all: Vec<_> = ellipse::ellipse((0, 0), a, b).unwrap().collect();
            let clipped: Vec<_> = ellipse::clipped((0, 0), a, b, everything)
                .unwrap()
                .collect();
            assert_eq!(clipped, all, "a={a} b={b}");
        }
    }
}

#[test]
fn circle_closed_forms_match_exhaustively() {
    let everything = PixelRect {
        x_min: -5000,
        y_min: -5000,
        x_max: 5000,
        y_max: 5000,
    };
    for r in 0..2000 {
        let all: Vec<_> = circle::circle(circle::Algorithm::Midpoint, (0, 0), r)
            .unwrap()
            .collect();
        let clipped: Vec<_> = circle::clipped(circle::Algorithm::Midpoint, (0, 0), r, everything)
            .unwrap()
            .collect();
        assert_eq!(clipped, all, "r={r}");
    }
}

#[test]
fn huge_primitives_finish_at_once_and_stay_on_the_canvas() {
    let canvas = PixelRect::of_size(256, 256).unwrap();
    let line: Vec<_> = line::Midpoint::clipped(
        (-1_000_000_000, -1_000_000_000),
        (1_000_000_000, 1_000_000_000),
        canvas,
    )
    .collect();
    assert_eq!(line.len(), 256);
    for alg in circle::Algorithm::ALL {
        let c: Vec<_> = circle::clipped(alg, (0, 0), 1_000_000_000, canvas)
            .unwrap()
            .collect();
        assert!(c.is_empty(), "{alg:?}: the canvas lies inside the circle");
        let c: Vec<_> = circle::clipped(alg, (128, -999_999_900), 1_000_000_000, canvas)
            .unwrap()
            .collect();
        assert!(
            c.len() >= 256 && c.iter().all(|p| canvas.contains(*p)),
            "{alg:?}"
        );
    }
    let e: Vec<_> = ellipse::clipped((0, 128), 1 << 30, 100, canvas)
        .unwrap()
        .collect();
    assert!(e.len() >= 256 && e.iter().all(|p| canvas.contains(*p)));
    let e: Vec<_> = ellipse::clipped((128, 0), 50, 1 << 30, canvas)
        .unwrap()
        .collect();
    assert!(!e.is_empty() && e.iter().all(|p| canvas.contains(*p)));
}
