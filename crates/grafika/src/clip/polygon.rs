//! Sutherland–Hodgman polygon clipping (slide 173): the polygon is clipped against one window
//! edge at a time, each pass walking its edges s → p and emitting, per the four cases, p
//! (both inside), the intersection (leaving), the intersection and p (entering), or nothing.
//! Convex or concave input works; a concave polygon cut into pieces comes back as one contour
//! joined along the window's edges (with zero-area edges there), which fills correctly.

use super::line::ConvexWindow;
use super::Window;
use crate::math::{vec2, Vec2};

/// One clipping boundary: inside where `inside` holds; `cut` gives the intersection of s → p
/// with the boundary.
struct Boundary<'a> {
    name: &'static str,
    inside: Box<dyn Fn(Vec2) -> bool + 'a>,
    cut: Box<dyn Fn(Vec2, Vec2) -> Vec2 + 'a>,
}

fn pass(polygon: &[Vec2], b: &Boundary) -> Vec<Vec2> {
    let mut out = Vec::with_capacity(polygon.len() + 4);
    let Some(&last) = polygon.last() else {
        return out;
    };
    let mut s = last;
    for &p in polygon {
        match ((b.inside)(s), (b.inside)(p)) {
            (true, true) => out.push(p),
            (true, false) => out.push((b.cut)(s, p)),
            (false, true) => {
                out.push((b.cut)(s, p));
                out.push(p);
            }
            (false, false) => {}
        }
        s = p;
    }
    out
}

/// The polygon clipped to the rectangle, and the polygon after each window edge (left, right,
/// bottom, top) for the trace. An empty result means nothing is visible. Intersections lie
/// exactly on the window's edges.
pub fn sutherland_hodgman(
    polygon: &[Vec2],
    w: &Window,
) -> (Vec<Vec2>, Vec<(&'static str, Vec<Vec2>)>) {
    let at_x =
        |x: f64| move |s: Vec2, p: Vec2| vec2(x, s.y + (p.y - s.y) * (x - s.x) / (p.x - s.x));
    let at_y =
        |y: f64| move |s: Vec2, p: Vec2| vec2(s.x + (p.x - s.x) * (y - s.y) / (p.y - s.y), y);
    let boundaries = [
        Boundary {
            name: "left",
            inside: Box::new(|q: Vec2| q.x >= w.x_min),
            cut: Box::new(at_x(w.x_min)),
        },
        Boundary {
            name: "right",
            inside: Box::new(|q: Vec2| q.x <= w.x_max),
            cut: Box::new(at_x(w.x_max)),
        },
        Boundary {
            name: "bottom",
            inside: Box::new(|q: Vec2| q.y >= w.y_min),
            cut: Box::new(at_y(w.y_min)),
        },
        Boundary {
            name: "top",
            inside: Box::new(|q: Vec2| q.y <= w.y_max),
            cut: Box::new(at_y(w.y_max)),
        },
    ];
    run(polygon, &boundaries)
}

fn run(polygon: &[Vec2], boundaries: &[Boundary]) -> (Vec<Vec2>, Vec<(&'static str, Vec<Vec2>)>) {
    let mut current: Vec<Vec2> = polygon.iter().copied().filter(|p| p.is_finite()).collect();
    if current.len() != polygon.len() {
        return (Vec::new(), Vec::new());
    }
    let mut stages = Vec::new();
    for b in boundaries {
        current = pass(&current, b);
        // A vertex cut exactly on a corner comes out twice; keep it once.
        current.dedup();
        while current.len() > 1 && current.first() == current.last() {
            current.pop();
        }
        stages.push((b.name, current.clone()));
    }
    if current.len() < 3 {
        current.clear();
    }
    (current, stages)
}

/// The polygon clipped to a convex window, edge by edge.
pub fn sutherland_hodgman_convex(polygon: &[Vec2], window: &ConvexWindow) -> Vec<Vec2> {
    let boundaries: Vec<Boundary> = window
        .edges()
        .map(|(pe, n)| Boundary {
            name: "edge",
            inside: Box::new(move |q: Vec2| n.dot(q - pe) <= 0.0),
            cut: Box::new(move |s: Vec2, p: Vec2| {
                let (ds, dp) = (n.dot(s - pe), n.dot(p - pe));
                s + (p - s) * (ds / (ds - dp))
            }),
        })
        .collect();
    run(polygon, &boundaries).0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_triangle_poking_out_of_two_sides() {
        let w = Window::new(0.0, 0.0, 10.0, 10.0).unwrap();
        let tri = [vec2(5.0, 5.0), vec2(15.0, 5.0), vec2(5.0, 15.0)];
        let (out, stages) = sutherland_hodgman(&tri, &w);
        assert_eq!(stages.len(), 4);
        // The same square, whichever vertex it starts from.
        assert_eq!(out.len(), 4);
        for corner in [
            vec2(5.0, 5.0),
            vec2(10.0, 5.0),
            vec2(10.0, 10.0),
            vec2(5.0, 10.0),
        ] {
            assert!(out.contains(&corner), "{out:?}");
        }
        let outside = [vec2(20.0, 20.0), vec2(30.0, 20.0), vec2(25.0, 30.0)];
        assert!(sutherland_hodgman(&outside, &w).0.is_empty());
        assert!(
            sutherland_hodgman(&[vec2(f64::NAN, 0.0), vec2(1.0, 1.0), vec2(2.0, 0.0)], &w)
                .0
                .is_empty()
        );
        let diamond = ConvexWindow::new(&[
            vec2(5.0, 0.0),
            vec2(10.0, 5.0),
            vec2(5.0, 10.0),
            vec2(0.0, 5.0),
        ])
        .unwrap();
        let square = [
            vec2(0.0, 0.0),
            vec2(10.0, 0.0),
            vec2(10.0, 10.0),
            vec2(0.0, 10.0),
        ];
        let cut = sutherland_hodgman_convex(&square, &diamond);
        let area: f64 = (0..cut.len())
            .map(|i| cut[i].cross(cut[(i + 1) % cut.len()]))
            .sum::<f64>()
            / 2.0;
        assert!((area - 50.0).abs() < 1e-9, "{area}");
    }
}
