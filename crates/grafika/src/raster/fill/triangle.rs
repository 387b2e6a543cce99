//! Triangles and trapezoids without an edge table (slide 107): a scanline meets them at most
//! twice, so two edge walkers suffice. The spans are exactly the polygon fill's for the same
//! vertices (same snapping, same span rules).

use super::polygon::{Edge, EdgeWalk};
use super::{clip_span, snap};
use crate::canvas::{PixelRect, Span};
use crate::error::Result;
use crate::raster::EVERYWHERE;

/// The spans between two edge walkers, bottom row first.
#[derive(Clone, Debug)]
pub struct TwoEdgeSpans {
    /// The edge that spans every row (the triangle's long edge, the trapezoid's left side).
    long: Option<(Edge, EdgeWalk)>,
    /// The other side: one or two edges, used in turn.
    others: [Option<Edge>; 2],
    other: Option<(usize, EdgeWalk)>,
    y: i64,
    y_end: i64,
    clip: PixelRect,
}

impl TwoEdgeSpans {
    fn new(long: Option<Edge>, others: [Option<Edge>; 2], clip: PixelRect) -> Self {
        let mut s = TwoEdgeSpans {
            long: None,
            others,
            other: None,
            y: 0,
            y_end: 0,
            clip,
        };
        if let Some(long) = long {
            let rows = long.rows();
            s.y = rows.start.max(clip.y_min.into());
            s.y_end = rows.end.min(i64::from(clip.y_max) + 1);
            if s.y < s.y_end {
                s.long = Some((long, long.at(s.y)));
            }
        }
        s
    }

    /// The walker of the other side on row y, switching edges where the first one ends.
    fn other_at(&mut self, y: i64) -> Option<EdgeWalk> {
        if let Some((_, w)) = self.other.filter(|(_, w)| w.y_end > y) {
            return Some(w);
        }
        let (k, e) = self
            .others
            .iter()
            .enumerate()
            .find_map(|(k, e)| e.filter(|e| e.rows().contains(&y)).map(|e| (k, e)))?;
        let w = e.at(y);
        self.other = Some((k, w));
        Some(w)
    }
}

impl Iterator for TwoEdgeSpans {
    type Item = Span;

    fn next(&mut self) -> Option<Span> {
        while self.y < self.y_end {
            let y = self.y;
            let (_, long) = self.long?;
            let other = self.other_at(y);
            self.y += 1;
            if let Some((_, w)) = &mut self.long {
                w.step();
            }
            if let Some((_, w)) = &mut self.other {
                if w.y_end > y {
                    w.step();
                }
            }
            let Some(other) = other else { continue };
            let (a, b) = (long.x.min(other.x), long.x.max(other.x));
            if let Some(s) = clip_span(y, a, b, &self.clip) {
                return Some(s);
            }
        }
        None
    }
}

/// The triangle's spans; errors on non-finite or out-of-range vertices.
pub fn triangle(
    a: (f64, f64),
    b: (f64, f64),
    c: (f64, f64),
    clip: Option<PixelRect>,
) -> Result<TwoEdgeSpans> {
    let mut v = [snap(a.0, a.1)?, snap(b.0, b.1)?, snap(c.0, c.1)?];
    v.sort_by_key(|p| p.1);
    let long = Edge::new(v[0], v[2]);
    let others = [Edge::new(v[0], v[1]), Edge::new(v[1], v[2])];
    Ok(TwoEdgeSpans::new(long, others, clip.unwrap_or(EVERYWHERE)))
}

/// The trapezoid with horizontal bottom and top at `y_bottom` and `y_top`, left side from
/// `x_left.0` (bottom) to `x_left.1` (top), right side likewise.
pub fn trapezoid(
    y_bottom: f64,
    y_top: f64,
    x_left: (f64, f64),
    x_right: (f64, f64),
    clip: Option<PixelRect>,
) -> Result<TwoEdgeSpans> {
    let left = Edge::new(snap(x_left.0, y_bottom)?, snap(x_left.1, y_top)?);
    let right = Edge::new(snap(x_right.0, y_bottom)?, snap(x_right.1, y_top)?);
    Ok(TwoEdgeSpans::new(
        left,
        [right, None],
        clip.unwrap_or(EVERYWHERE),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::fill::{EdgeTable, FillRule};

    #[test]
    fn triangles_match_the_polygon_fill() {
        let cases = [
            [(0.0, 0.0), (10.0, 0.0), (0.0, 10.0)],
            [(2.5, 1.25), (9.75, 4.5), (-3.0, 8.0)],
            [(0.0, 0.0), (5.0, 5.0), (10.0, 10.0)],
            [(1.0, 7.0), (1.0, 7.0), (8.0, -2.0)],
            [(0.0, 3.0), (7.0, 3.0), (3.0, 9.5)],
        ];
        for [a, b, c] in cases {
            let fast: Vec<_> = triangle(a, b, c, None).unwrap().collect();
            let et = EdgeTable::new(&[vec![a, b, c]], FillRule::EvenOdd).unwrap();
            assert_eq!(fast, et.spans().collect::<Vec<_>>(), "{a:?} {b:?} {c:?}");
        }
        let t: Vec<_> = trapezoid(0.0, 4.0, (0.0, 2.0), (10.0, 8.0), None)
            .unwrap()
            .collect();
        let et = EdgeTable::new(
            &[vec![(0.0, 0.0), (10.0, 0.0), (8.0, 4.0), (2.0, 4.0)]],
            FillRule::EvenOdd,
        )
        .unwrap();
        assert_eq!(t, et.spans().collect::<Vec<_>>());
    }
}
