//! Scanline polygon fill with an edge table and an active edge table (slides 86–106).
//!
//! [`EdgeTable::new`] builds the ÉT (edge table): every non-horizontal edge of every contour,
//! bucketed by its first scanline, the lists ordered by x at that scanline and then by inverse
//! slope (slide 101). [`EdgeTable::spans`] runs slides 104–105: on each scanline the ÉT's list is
//! moved into the AÉT (active edge table), edges whose y_max is reached leave it, the AÉT is
//! kept sorted by x, its intersections pair up into spans (parity) or open and close spans as the
//! winding number leaves and returns to zero (non-zero rule), and every edge's x advances by 1/m.
//!
//! Each edge's intersection is tracked as the integer ⌈x⌉ — the pixel where a span may start —
//! with the exact remainder as numerator/denominator (slide 100's LeftEdgeScan, generalised to
//! any slope and to the 1/256-pixel fixed point of the vertices). Only ⌈x⌉ matters for which
//! pixels are inside: pixel x is inside when the intersections at or left of it (⌈x_i⌉ ≤ x)
//! count as inside under the rule.

use super::{ceil_div, clip_span, snap, FillRule, ONE};
use crate::canvas::{PixelRect, Sink, Span};
use crate::error::Result;
use crate::raster::{TraceRow, EVERYWHERE};

/// One non-horizontal edge in fixed point, oriented upwards.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Edge {
    x0: i64,
    y0: i64,
    x1: i64,
    y1: i64,
    /// +1 where the contour runs upwards along the edge, −1 downwards.
    dir: i8,
    /// The first scanline it crosses (y·256 ≥ y0) and one past the last (y·256 < y1).
    y_first: i64,
    y_end: i64,
}

impl Edge {
    /// The edge between two fixed-point vertices; `None` when it crosses no scanline (horizontal
    /// edges, slide 94, and short edges between two scanlines).
    pub(crate) fn new(a: (i64, i64), b: (i64, i64)) -> Option<Edge> {
        let (lo, hi, dir) = if a.1 < b.1 { (a, b, 1) } else { (b, a, -1) };
        let y_first = ceil_div(lo.1.into(), ONE.into()) as i64;
        let y_end = ceil_div(hi.1.into(), ONE.into()) as i64;
        (y_first < y_end).then_some(Edge {
            x0: lo.0,
            y0: lo.1,
            x1: hi.0,
            y1: hi.1,
            dir,
            y_first,
            y_end,
        })
    }

    /// The scanlines the edge crosses: y_min counts, y_max does not (slide 93).
    pub(crate) fn rows(&self) -> std::ops::Range<i64> {
        self.y_first..self.y_end
    }

    /// The edge's walker positioned on scanline `y` (which must be in [`Edge::rows`]), computed
    /// exactly rather than by stepping.
    pub(crate) fn at(&self, y: i64) -> EdgeWalk {
        // x(y) = (x0·dy + (y·256 − y0)·dx) / (256·dy), in pixels. Within ±2²⁰ pixels every
        // product fits in i64; beyond, the same in i128.
        const SMALL: i64 = 1 << 28;
        let small = [self.x0, self.y0, self.x1, self.y1, y.saturating_mul(ONE)]
            .iter()
            .all(|v| v.abs() < SMALL);
        let (x, rem, den, q, t) = if small {
            let (dx, dy) = (self.x1 - self.x0, self.y1 - self.y0);
            let num = self.x0 * dy + (y * ONE - self.y0) * dx;
            let den = ONE * dy;
            let x = -(-num).div_euclid(den);
            let step = ONE * dx;
            let q = step.div_euclid(den);
            (x, x * den - num, den, q, step - q * den)
        } else {
            let (dx, dy) = (i128::from(self.x1 - self.x0), i128::from(self.y1 - self.y0));
            let one = i128::from(ONE);
            let num = i128::from(self.x0) * dy + (i128::from(y) * one - i128::from(self.y0)) * dx;
            let den = one * dy;
            let x = ceil_div(num, den);
            let step = one * dx;
            let q = step.div_euclid(den);
            (
                x as i64,
                (x * den - num) as i64,
                den as i64,
                q as i64,
                (step - q * den) as i64,
            )
        };
        EdgeWalk {
            x,
            rem,
            den,
            q,
            t,
            y_end: self.y_end,
            dir: self.dir,
        }
    }

    /// The exact intersection with scanline y, in pixels (for traces).
    fn x_at(&self, y: i64) -> f64 {
        let (dx, dy) = ((self.x1 - self.x0) as f64, (self.y1 - self.y0) as f64);
        (self.x0 as f64 + ((y * ONE - self.y0) as f64) * dx / dy) / ONE as f64
    }

    fn inverse_slope(&self) -> f64 {
        (self.x1 - self.x0) as f64 / (self.y1 - self.y0) as f64
    }
}

/// An edge's intersection with the current scanline, stepped one scanline at a time in integers.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct EdgeWalk {
    /// ⌈x⌉ of the intersection.
    pub(crate) x: i64,
    /// ⌈x⌉·den − numerator, in [0, den): how far ⌈x⌉ is right of the exact x, in 1/den pixels.
    rem: i64,
    den: i64,
    /// 1/m = q + t/den pixels per scanline.
    q: i64,
    t: i64,
    /// One past the last scanline.
    pub(crate) y_end: i64,
    pub(crate) dir: i8,
}

impl EdgeWalk {
    /// Moves to the next scanline: x += 1/m (slide 105, step 3.5).
    #[inline]
    pub(crate) fn step(&mut self) {
        self.x += self.q;
        self.rem -= self.t;
        if self.rem < 0 {
            self.x += 1;
            self.rem += self.den;
        }
    }

    /// The exact intersection, in pixels.
    fn exact(&self) -> f64 {
        self.x as f64 - self.rem as f64 / self.den as f64
    }
}

/// The ÉT: a polygon's edges bucketed by first scanline.
#[derive(Clone, Debug)]
pub struct EdgeTable {
    /// Sorted by (first scanline, x there, inverse slope).
    edges: Vec<Edge>,
    rule: FillRule,
}

/// One entry of the edge table, for display (slide 102).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EtEntry {
    /// The scanline whose list holds the edge (its lowest scanline).
    pub y: i64,
    /// The first scanline the edge no longer crosses (its y_max, excluded).
    pub y_max: i64,
    /// Its intersection with scanline `y`.
    pub x: f64,
    /// Its inverse slope 1/m: the change of x per scanline.
    pub inverse_slope: f64,
    /// +1 for an upward edge, −1 for a downward one (the winding contribution).
    pub dir: i8,
}

impl TraceRow for EtEntry {
    const HEADER: &'static [&'static str] = &["y", "y_max", "x", "1/m", "dir"];
    fn cells(&self) -> Vec<String> {
        vec![
            self.y.to_string(),
            self.y_max.to_string(),
            format!("{:.3}", self.x),
            format!("{:.3}", self.inverse_slope),
            format!("{:+}", self.dir),
        ]
    }
}

/// One active edge on a scanline, for display (slide 106).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AetEntry {
    /// The exact intersection.
    pub x: f64,
    /// The edge's y_max (excluded).
    pub y_max: i64,
    /// The winding contribution.
    pub dir: i8,
}

/// One scanline of the fill's trace: the AÉT and the spans it gives.
#[derive(Clone, Debug, PartialEq)]
pub struct ScanlineStep {
    /// The scanline.
    pub y: i64,
    /// The active edges, sorted by x.
    pub aet: Vec<AetEntry>,
    /// The spans drawn.
    pub spans: Vec<Span>,
}

impl TraceRow for ScanlineStep {
    const HEADER: &'static [&'static str] = &["y", "aet (x/y_max)", "spans [x_start, x_end)"];
    fn cells(&self) -> Vec<String> {
        let aet: Vec<String> = self
            .aet
            .iter()
            .map(|e| format!("{:.3}/{}", e.x, e.y_max))
            .collect();
        let spans: Vec<String> = self
            .spans
            .iter()
            .map(|s| format!("[{},{})", s.x_start, s.x_end))
            .collect();
        vec![self.y.to_string(), aet.join(" "), spans.join(" ")]
    }
}

impl EdgeTable {
    /// The edge table of a polygon with any number of closed contours (each a list of vertices,
    /// implicitly closed). Contours with fewer than two distinct vertices add nothing. Errors on
    /// non-finite or out-of-range coordinates.
    pub fn new(contours: &[Vec<(f64, f64)>], rule: FillRule) -> Result<EdgeTable> {
        let mut edges = Vec::new();
        for contour in contours {
            let points = contour
                .iter()
                .map(|&(x, y)| snap(x, y))
                .collect::<Result<Vec<_>>>()?;
            for (i, &a) in points.iter().enumerate() {
                let b = points[(i + 1) % points.len()];
                edges.extend(Edge::new(a, b));
            }
        }
        // Bucket by first scanline. (Within a bucket the slides also order by x and 1/m; the AÉT
        // is sorted on every scanline anyway, so that order is only made for display.)
        edges.sort_unstable_by_key(|e| (e.y_first, e.x0, e.y0));
        Ok(EdgeTable { edges, rule })
    }

    /// The ÉT as a list, bucket by bucket.
    pub fn entries(&self) -> Vec<EtEntry> {
        let mut entries: Vec<EtEntry> = self
            .edges
            .iter()
            .map(|e| EtEntry {
                y: e.y_first,
                y_max: e.y_end,
                x: e.x_at(e.y_first),
                inverse_slope: e.inverse_slope(),
                dir: e.dir,
            })
            .collect();
        // Each list ordered by x, then by 1/m (slide 101).
        entries.sort_by(|p, q| {
            p.y.cmp(&q.y)
                .then(p.x.total_cmp(&q.x))
                .then(p.inverse_slope.total_cmp(&q.inverse_slope))
        });
        entries
    }

    /// All the polygon's spans, bottom row first.
    pub fn spans(&self) -> Spans<'_> {
        self.spans_clipped(EVERYWHERE)
    }

    /// The spans inside `clip`: only the clip's rows are visited, and spans are cut to it.
    pub fn spans_clipped(&self, clip: PixelRect) -> Spans<'_> {
        let y_first = self.edges.iter().map(|e| e.y_first).min().unwrap_or(0);
        Spans {
            table: self,
            clip,
            y: y_first.max(clip.y_min.into()),
            next_edge: 0,
            aet: Vec::new(),
            row: Vec::new(),
            row_pos: 0,
            trace: false,
            last: None,
        }
    }

    /// Hands every span inside `clip` to `sink`, bottom row first: the same spans as
    /// [`EdgeTable::spans_clipped`], without the iterator's row buffer.
    pub fn fill_into<S: Sink>(&self, clip: PixelRect, sink: &mut S) {
        let mut spans = self.spans_clipped(clip);
        while spans.scan_row(|s| sink.span(s)) {}
    }

    /// The fill's trace: every scanline with its AÉT and spans.
    pub fn trace(&self) -> impl Iterator<Item = ScanlineStep> + '_ {
        let mut spans = self.spans();
        spans.trace = true;
        std::iter::from_fn(move || spans.next_row().then(|| spans.last.take()).flatten())
    }
}

/// The spans of a polygon, row by row: the AÉT at work.
#[derive(Clone, Debug)]
pub struct Spans<'a> {
    table: &'a EdgeTable,
    clip: PixelRect,
    y: i64,
    /// The next ÉT edge to move into the AÉT.
    next_edge: usize,
    aet: Vec<EdgeWalk>,
    row: Vec<Span>,
    row_pos: usize,
    trace: bool,
    last: Option<ScanlineStep>,
}

impl Spans<'_> {
    /// Fills `row` with the next non-empty scanline's spans; false when the polygon is done.
    fn next_row(&mut self) -> bool {
        let mut row = std::mem::take(&mut self.row);
        row.clear();
        self.row_pos = 0;
        let more = self.scan_row(|s| row.push(s));
        self.row = row;
        more
    }

    /// Runs the algorithm up to and including the next scanline that has spans (every scanline
    /// when tracing), handing its spans to `emit`; false when the polygon is done.
    #[inline]
    fn scan_row(&mut self, mut emit: impl FnMut(Span)) -> bool {
        let edges = &self.table.edges;
        let y_max = i64::from(self.clip.y_max);
        loop {
            if self.y > y_max || (self.aet.is_empty() && self.next_edge == edges.len()) {
                return false;
            }
            // An empty AÉT: jump to the next ÉT bucket.
            if self.aet.is_empty() {
                self.y = self.y.max(edges[self.next_edge].y_first);
                if self.y > y_max {
                    return false;
                }
            }
            let y = self.y;
            // 3.1: the ÉT lists up to this scanline join the AÉT (at the clip's first row, also
            // the edges that started below it, positioned exactly).
            while let Some(e) = edges.get(self.next_edge).filter(|e| e.y_first <= y) {
                if e.y_end > y {
                    self.aet.push(e.at(y));
                }
                self.next_edge += 1;
            }
            // 3.2: edges whose y_max is this scanline leave.
            self.aet.retain(|e| e.y_end > y);
            // Keep the AÉT sorted by x (insertion sort: it is nearly sorted already).
            for i in 1..self.aet.len() {
                let mut j = i;
                while j > 0 && self.aet[j - 1].x > self.aet[j].x {
                    self.aet.swap(j - 1, j);
                    j -= 1;
                }
            }
            // 3.3: the spans.
            let mut any = false;
            let (clip, tracing) = (self.clip, self.trace);
            let mut traced = Vec::new();
            let mut out = |start: i64, end: i64| {
                if let Some(s) = clip_span(y, start, end, &clip) {
                    any = true;
                    if tracing {
                        traced.push(s);
                    }
                    emit(s);
                }
            };
            match self.table.rule {
                // Parity: the sorted intersections pair up (a scanline crosses a closed polygon
                // an even number of times).
                FillRule::EvenOdd => {
                    for pair in self.aet.chunks_exact(2) {
                        if pair[0].x < pair[1].x {
                            out(pair[0].x, pair[1].x);
                        }
                    }
                }
                FillRule::NonZero => {
                    let (mut winding, mut start) = (0i32, 0i64);
                    for e in &self.aet {
                        let was_inside = winding != 0;
                        winding += i32::from(e.dir);
                        if !was_inside && winding != 0 {
                            start = e.x;
                        } else if was_inside && winding == 0 && start < e.x {
                            out(start, e.x);
                        }
                    }
                }
            }
            if tracing {
                self.last = Some(ScanlineStep {
                    y,
                    aet: self
                        .aet
                        .iter()
                        .map(|e| AetEntry {
                            x: e.exact(),
                            y_max: e.y_end,
                            dir: e.dir,
                        })
                        .collect(),
                    spans: traced,
                });
            }
            // 3.4, 3.5: next scanline, every x advances by 1/m.
            self.y += 1;
            for e in &mut self.aet {
                e.step();
            }
            if self.trace || any {
                return true;
            }
        }
    }
}

impl Iterator for Spans<'_> {
    type Item = Span;

    fn next(&mut self) -> Option<Span> {
        loop {
            if let Some(&s) = self.row.get(self.row_pos) {
                self.row_pos += 1;
                return Some(s);
            }
            if !self.next_row() {
                return None;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::fill::pixels_of;

    /// The polygon of the slides' edge-table example (Foley et al., fig. 3.22).
    fn slide_polygon() -> Vec<Vec<(f64, f64)>> {
        vec![vec![
            (2.0, 3.0),
            (7.0, 1.0),
            (13.0, 5.0),
            (13.0, 11.0),
            (7.0, 7.0),
            (2.0, 9.0),
        ]]
    }

    #[test]
    fn slide_106_active_edges_at_scanline_8() {
        let et = EdgeTable::new(&slide_polygon(), FillRule::EvenOdd).unwrap();
        let row = et.trace().find(|s| s.y == 8).unwrap();
        let xs: Vec<f64> = row.aet.iter().map(|e| e.x).collect();
        assert_eq!(xs, [2.0, 4.5, 8.5, 13.0]);
        let y_max: Vec<i64> = row.aet.iter().map(|e| e.y_max).collect();
        assert_eq!(y_max, [9, 9, 11, 11]);
        // x = 2 is a left end (inside), 4.5 rounds down, 8.5 rounds up, 13 is a right end.
        assert_eq!(
            row.spans,
            [
                Span {
                    y: 8,
                    x_start: 2,
                    x_end: 5
                },
                Span {
                    y: 8,
                    x_start: 9,
                    x_end: 13
                }
            ]
        );
        // The ÉT has one list per lowest scanline, horizontal edges omitted.
        let buckets: Vec<i64> = et.entries().iter().map(|e| e.y).collect();
        assert_eq!(buckets, [1, 1, 3, 5, 7, 7]);
    }

    #[test]
    fn degenerate_polygons_fill_nothing() {
        for contour in [
            vec![],
            vec![(1.0, 1.0)],
            vec![(0.0, 0.0), (5.0, 5.0)],
            vec![(0.0, 0.0), (3.0, 0.0), (6.0, 0.0)],
        ] {
            let et = EdgeTable::new(&[contour], FillRule::NonZero).unwrap();
            assert_eq!(et.spans().count(), 0);
        }
        assert!(EdgeTable::new(
            &[vec![(0.0, 0.0), (f64::NAN, 1.0), (1.0, 1.0)]],
            FillRule::EvenOdd
        )
        .is_err());
    }

    #[test]
    fn a_hole_under_both_rules() {
        let outer = vec![(0.0, 0.0), (10.0, 0.0), (10.0, 10.0), (0.0, 10.0)];
        let same_way = vec![(3.0, 3.0), (7.0, 3.0), (7.0, 7.0), (3.0, 7.0)];
        let reversed: Vec<_> = same_way.iter().rev().copied().collect();
        let count = |contours: &[Vec<(f64, f64)>], rule| {
            pixels_of(EdgeTable::new(contours, rule).unwrap().spans()).count()
        };
        assert_eq!(
            count(&[outer.clone(), same_way.clone()], FillRule::EvenOdd),
            100 - 16
        );
        assert_eq!(count(&[outer.clone(), same_way], FillRule::NonZero), 100);
        assert_eq!(count(&[outer, reversed], FillRule::NonZero), 100 - 16);
    }

    #[test]
    fn huge_coordinates_are_clipped_in_bounded_time() {
        let big = vec![(-1e9, -1e9), (1e9, -1e9), (0.0, 1e9)];
        let et = EdgeTable::new(&[big], FillRule::EvenOdd).unwrap();
        let clip = PixelRect::of_size(64, 64).unwrap();
        let spans: Vec<_> = et.spans_clipped(clip).collect();
        assert_eq!(spans.len(), 64);
        assert!(spans.iter().all(|s| s.x_start == 0 && s.x_end == 64));
    }
}
