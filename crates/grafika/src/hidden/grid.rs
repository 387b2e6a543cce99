//! A uniform grid over the picture (spatial partitioning, slide 309's idea applied to lines):
//! each cell lists the boxes that overlap it, so that an edge is compared only with the edges,
//! contours or solids whose screen boxes share a cell with its own — near-linear work where the
//! plain comparison of every pair is quadratic.

/// A box in the picture: x_min, y_min, x_max, y_max.
pub type Bounds = [f64; 4];

/// The bounds of the segment a–b.
pub fn bounds_of(a: (f64, f64), b: (f64, f64)) -> Bounds {
    [a.0.min(b.0), a.1.min(b.1), a.0.max(b.0), a.1.max(b.1)]
}

/// Boxes sorted into cells.
#[derive(Clone, Debug)]
pub struct Grid {
    origin: (f64, f64),
    cell: f64,
    columns: usize,
    rows: usize,
    /// Per cell, the indices of the boxes overlapping it.
    cells: Vec<Vec<u32>>,
    /// Per box, the query that last saw it (so that one query lists a box once).
    seen: Vec<u32>,
    query: u32,
}

impl Grid {
    /// A grid of about as many cells as boxes (at most 2²⁰) over the boxes' extent; boxes that
    /// are not finite are left out.
    pub fn new(boxes: &[Bounds]) -> Grid {
        let finite = |b: &Bounds| b.iter().all(|v| v.is_finite());
        let inf = f64::INFINITY;
        let mut ext = [inf, inf, -inf, -inf];
        for b in boxes.iter().filter(|b| finite(b)) {
            ext = [
                ext[0].min(b[0]),
                ext[1].min(b[1]),
                ext[2].max(b[2]),
                ext[3].max(b[3]),
            ];
        }
        let (w, h) = ((ext[2] - ext[0]).max(1e-9), (ext[3] - ext[1]).max(1e-9));
        let target = (boxes.len() as f64).clamp(1.0, (1u64 << 20) as f64);
        let mut cell = (w * h / target).sqrt();
        if !(cell.is_finite() && cell > 0.0) {
            cell = w.max(h);
        }
        let columns = ((w / cell).ceil() as usize).clamp(1, 1 << 10);
        let rows = ((h / cell).ceil() as usize).clamp(1, 1 << 10);
        let cell = (w / columns as f64).max(h / rows as f64);
        let mut g = Grid {
            origin: (ext[0], ext[1]),
            cell,
            columns,
            rows,
            cells: vec![Vec::new(); columns * rows],
            seen: vec![u32::MAX; boxes.len()],
            query: 0,
        };
        for (k, b) in boxes.iter().enumerate() {
            if !finite(b) {
                continue;
            }
            let (c0, r0, c1, r1) = g.span(b);
            for r in r0..=r1 {
                for c in c0..=c1 {
                    g.cells[r * columns + c].push(k as u32);
                }
            }
        }
        g
    }

    /// The cells a box covers: first and last column, first and last row.
    fn span(&self, b: &Bounds) -> (usize, usize, usize, usize) {
        let at = |v: f64, o: f64, n: usize| {
            let i = ((v - o) / self.cell).floor();
            if i.is_nan() || i < 0.0 {
                0
            } else {
                (i as usize).min(n - 1)
            }
        };
        (
            at(b[0], self.origin.0, self.columns),
            at(b[1], self.origin.1, self.rows),
            at(b[2], self.origin.0, self.columns),
            at(b[3], self.origin.1, self.rows),
        )
    }

    /// Calls `f` once for every box that shares a cell with `b`.
    pub fn near(&mut self, b: &Bounds, mut f: impl FnMut(usize)) {
        if !b.iter().all(|v| v.is_finite()) {
            return;
        }
        self.query = self.query.wrapping_add(1);
        if self.query == u32::MAX {
            self.seen.fill(u32::MAX);
            self.query = 0;
        }
        let (c0, r0, c1, r1) = self.span(b);
        for r in r0..=r1 {
            for c in c0..=c1 {
                for &k in &self.cells[r * self.columns + c] {
                    if self.seen[k as usize] != self.query {
                        self.seen[k as usize] = self.query;
                        f(k as usize);
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn near_lists_every_overlapping_box_once() {
        let boxes: Vec<Bounds> = (0..200)
            .map(|k| {
                let x = (k % 20) as f64 * 5.0;
                let y = (k / 20) as f64 * 7.0;
                [x, y, x + 3.0 + (k % 3) as f64 * 4.0, y + 2.0]
            })
            .collect();
        let mut g = Grid::new(&boxes);
        for q in [
            [10.0, 10.0, 30.0, 15.0],
            [-5.0, -5.0, 1.0, 1.0],
            [0.0, 0.0, 200.0, 200.0],
        ] {
            let mut got = Vec::new();
            g.near(&q, |k| got.push(k));
            let n = got.len();
            got.sort();
            got.dedup();
            assert_eq!(got.len(), n, "each box once");
            for (k, b) in boxes.iter().enumerate() {
                let overlaps = b[0] <= q[2] && q[0] <= b[2] && b[1] <= q[3] && q[1] <= b[3];
                if overlaps {
                    assert!(got.contains(&k), "box {k} {b:?} for {q:?}");
                }
            }
        }
        let mut none = Grid::new(&[]);
        none.near(&[0.0, 0.0, 1.0, 1.0], |_| panic!("no boxes"));
        let mut odd = Grid::new(&[[f64::NAN, 0.0, 1.0, 1.0], [0.0, 0.0, 1e300, 1.0]]);
        let mut count = 0;
        odd.near(&[0.0, 0.0, 1.0, 1.0], |_| count += 1);
        assert_eq!(count, 1);
    }
}
