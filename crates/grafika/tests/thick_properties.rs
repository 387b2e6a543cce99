//! Thick lines by area fill have the requested width at every slope (±1 px), measured across the
//! line through its middle; the other methods show the slope dependence the course describes.

use std::collections::HashSet;

use grafika::canvas::Pixel;
use grafika::raster::fill::pixels_of;
use grafika::raster::thick;
use proptest::prelude::*;

/// The width across the line at its middle: the run of pixels in the middle column (shallow
/// lines) or row (steep ones), times cos θ (or sin θ).
fn measured_width(pixels: &HashSet<Pixel>, p0: (f64, f64), p1: (f64, f64)) -> f64 {
    let (dx, dy) = (p1.0 - p0.0, p1.1 - p0.1);
    let (mx, my) = ((p0.0 + p1.0) / 2.0, (p0.1 + p1.1) / 2.0);
    let len = dx.hypot(dy);
    if dx.abs() >= dy.abs() {
        let x = mx.round() as i32;
        let run = pixels.iter().filter(|p| p.x == x).count();
        run as f64 * dx.abs() / len
    } else {
        let y = my.round() as i32;
        let run = pixels.iter().filter(|p| p.y == y).count();
        run as f64 * dy.abs() / len
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 600, ..ProptestConfig::default() })]

    #[test]
    fn area_fill_width_is_slope_independent(angle in 0.0f64..360.0, w in 1.0f64..14.0, len in 30.0f64..90.0) {
        let t = angle.to_radians();
        let p0 = (0.25, -0.5);
        let p1 = (p0.0 + len * t.cos(), p0.1 + len * t.sin());
        let pixels: HashSet<_> = pixels_of(thick::area(p0, p1, w).unwrap()).collect();
        let got = measured_width(&pixels, p0, p1);
        prop_assert!((got - w).abs() <= 1.0, "angle {} width {} measured {}", angle, w, got);
    }
}

#[test]
fn replication_and_square_pens_thin_out_on_diagonals() {
    // The course's point (slides 126, 128): at 45° a replicated line is only w·cos 45° thick.
    let (p0, p1) = ((0, 0), (60, 60));
    let w = 8;
    let rep: HashSet<_> = pixels_of(thick::replicate(p0, p1, w).unwrap()).collect();
    let area: HashSet<_> =
        pixels_of(thick::area((0.0, 0.0), (60.0, 60.0), f64::from(w)).unwrap()).collect();
    let across = |s: &HashSet<Pixel>| measured_width(s, (0.0, 0.0), (60.0, 60.0));
    assert!(
        (across(&rep) - f64::from(w) / 2f64.sqrt()).abs() <= 1.0,
        "{}",
        across(&rep)
    );
    assert!(
        (across(&area) - f64::from(w)).abs() <= 1.0,
        "{}",
        across(&area)
    );
    // The circular pen is as thick at 45° as horizontally.
    let pen_diag: HashSet<_> =
        pixels_of(thick::pen(p0, p1, thick::Brush::Circle(w)).unwrap()).collect();
    assert!(
        (across(&pen_diag) - f64::from(w)).abs() <= 1.5,
        "{}",
        across(&pen_diag)
    );
}
