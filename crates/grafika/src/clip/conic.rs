//! Clipping circles and ellipses (slides 170–171): if the shape's bounding box is inside the
//! window, nothing is cut; if it misses the window, nothing shows; otherwise the curve's
//! crossings with the window's edges split it into arcs, and the arcs whose middles are inside
//! are the visible ones. (For drawing, [`crate::raster::circle::clipped`] and
//! [`crate::raster::ellipse::clipped`] give the visible pixels directly.)

use super::Window;
use crate::math::{vec2, Vec2};

/// What of a curve a window shows.
#[derive(Clone, Debug, PartialEq)]
pub enum ConicClip {
    /// All of it (the bounding box is inside).
    Inside,
    /// None of it.
    Outside,
    /// The arcs between these parameter angles (radians, counter-clockwise, start < end, within
    /// [0, 2π]): the point at angle t is (x_c + a cos t, y_c + b sin t).
    Arcs(Vec<(f64, f64)>),
}

/// Clips the ellipse with centre c and semi-axes a, b ≥ 0 (a circle when a = b).
pub fn ellipse(c: Vec2, a: f64, b: f64, w: &Window) -> ConicClip {
    if !(c.is_finite() && a.is_finite() && b.is_finite()) || a < 0.0 || b < 0.0 {
        return ConicClip::Outside;
    }
    let (x0, x1, y0, y1) = (c.x - a, c.x + a, c.y - b, c.y + b);
    if x0 >= w.x_min && x1 <= w.x_max && y0 >= w.y_min && y1 <= w.y_max {
        return ConicClip::Inside;
    }
    if x1 < w.x_min || x0 > w.x_max || y1 < w.y_min || y0 > w.y_max {
        return ConicClip::Outside;
    }
    let tau = std::f64::consts::TAU;
    let at = |t: f64| vec2(c.x + a * t.cos(), c.y + b * t.sin());
    let mut cuts = vec![0.0, tau];
    // x = c.x + a cos t crosses a vertical edge where cos t = (x − c.x)/a.
    for x in [w.x_min, w.x_max] {
        if a > 0.0 && ((x - c.x) / a).abs() <= 1.0 {
            let t = ((x - c.x) / a).acos();
            cuts.extend([t, tau - t]);
        }
    }
    for y in [w.y_min, w.y_max] {
        if b > 0.0 && ((y - c.y) / b).abs() <= 1.0 {
            let t = ((y - c.y) / b).asin().rem_euclid(tau);
            cuts.extend([t, (std::f64::consts::PI - t).rem_euclid(tau)]);
        }
    }
    cuts.sort_by(f64::total_cmp);
    cuts.dedup();
    let mut arcs: Vec<(f64, f64)> = Vec::new();
    for pair in cuts.windows(2) {
        let (s, e) = (pair[0], pair[1]);
        if e - s < 1e-15 || !super::point(at((s + e) / 2.0), w) {
            continue;
        }
        match arcs.last_mut() {
            Some(last) if last.1 == s => last.1 = e,
            _ => arcs.push((s, e)),
        }
    }
    if arcs.is_empty() {
        ConicClip::Outside
    } else if arcs == [(0.0, tau)] {
        ConicClip::Inside
    } else {
        ConicClip::Arcs(arcs)
    }
}

/// Clips the circle with centre c and radius r.
pub fn circle(c: Vec2, r: f64, w: &Window) -> ConicClip {
    ellipse(c, r, r, w)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn trivial_and_partial_cases() {
        let w = Window::new(0.0, 0.0, 10.0, 10.0).unwrap();
        assert_eq!(circle(vec2(5.0, 5.0), 3.0, &w), ConicClip::Inside);
        assert_eq!(circle(vec2(30.0, 5.0), 3.0, &w), ConicClip::Outside);
        // A circle around the whole window shows nothing.
        assert_eq!(circle(vec2(5.0, 5.0), 100.0, &w), ConicClip::Outside);
        // Centred on the left edge: the right half shows, from −90° to 90°.
        let ConicClip::Arcs(arcs) = circle(vec2(0.0, 5.0), 2.0, &w) else {
            panic!()
        };
        let total: f64 = arcs.iter().map(|(s, e)| e - s).sum();
        assert!((total - std::f64::consts::PI).abs() < 1e-12, "{arcs:?}");
        assert_eq!(circle(vec2(f64::NAN, 5.0), 2.0, &w), ConicClip::Outside);
    }
}
