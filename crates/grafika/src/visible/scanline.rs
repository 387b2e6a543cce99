//! The scanline visible-surface algorithm (Watkins' method, as the course presents it after
//! the scanline fill): one pass down the picture, scanline by scanline, keeping
//! - the **edge table**: every non-horizontal polygon edge, bucketed by the first scanline
//!   whose pixel centres it crosses;
//! - the **polygon table**: each polygon's plane (for depth) and its **in/out flag**;
//! - the **active edge list**: the edges crossing the current scanline, sorted by x.
//!
//! Walking the active edges left to right, each crossing flips its polygon's flag; between two
//! crossings the span shows the background when no polygon is in, the one polygon when one is,
//! and only when several are in are depths computed — at the span's start, and where a
//! penetrating polygon's plane passes in front of the nearest one, from there on.
//!
//! Spans cover the pixel centres in [x_a, x_b) of the centres' height.

use super::screen::ScreenPolygon;
use super::{Stats, Visibility};

/// An edge of the edge table.
#[derive(Clone, Copy, Debug)]
struct Edge {
    /// The end with the smaller y.
    x0: f64,
    y0: f64,
    /// x per unit of y.
    dxdy: f64,
    /// Its last scanline (it is filed under its first).
    last: i64,
    polygon: u32,
}

/// The edge table: every edge that crosses a scanline's centres, filed under its first
/// scanline (clipped to the picture), and how many there are.
fn edge_table(polygons: &[ScreenPolygon], height: u32) -> (Vec<Vec<Edge>>, u64) {
    let mut table: Vec<Vec<Edge>> = vec![Vec::new(); height as usize];
    let mut entries = 0u64;
    for (k, p) in polygons.iter().enumerate() {
        let n = p.points.len();
        for i in 0..n {
            let (a, b) = (p.points[i], p.points[(i + 1) % n]);
            let (a, b) = if a.y <= b.y { (a, b) } else { (b, a) };
            if a.y == b.y {
                continue;
            }
            // Scanline j's centres are at y = j + ½: the edge covers [a.y, b.y).
            let first = ((a.y - 0.5).ceil() as i64).max(0);
            let last = ((b.y - 0.5).ceil() as i64 - 1).min(i64::from(height) - 1);
            if first > last {
                continue;
            }
            entries += 1;
            table[first as usize].push(Edge {
                x0: a.x,
                y0: a.y,
                dxdy: (b.x - a.x) / (b.y - a.y),
                last,
                polygon: k as u32,
            });
        }
    }
    (table, entries)
}

/// The active edge list of scanline `row` (rows from the top): each crossing's x and polygon,
/// sorted by x — what the algorithm walks on that scanline.
pub fn active_edges(polygons: &[ScreenPolygon], height: u32, row: u32) -> Vec<(f64, u32)> {
    let (table, _) = edge_table(polygons, height);
    let yc = f64::from(row) + 0.5;
    let mut out: Vec<(f64, u32)> = table
        .iter()
        .take(row as usize + 1)
        .flatten()
        .filter(|e| e.last >= i64::from(row))
        .map(|e| (e.x0 + (yc - e.y0) * e.dxdy, e.polygon))
        .collect();
    out.sort_by(|a, b| a.0.total_cmp(&b.0));
    out
}

/// The nearest visible polygon at each pixel, scanline by scanline (`edge table entries`,
/// `largest active edge list`, `spans`, `spans with several polygons`, `depth evaluations`,
/// `penetrations`).
pub fn visibility(
    polygons: &[ScreenPolygon],
    width: u32,
    height: u32,
    stats: &mut Stats,
    progress: super::Progress,
) -> Visibility {
    let mut out = Visibility::empty(width, height);
    let (mut table, entries) = edge_table(polygons, height);
    let mut active: Vec<(f64, Edge)> = Vec::new();
    let mut inside: Vec<u32> = Vec::new();
    let mut flags = vec![false; polygons.len()];
    let (mut largest, mut spans, mut several, mut evaluations, mut penetrations) =
        (0u64, 0u64, 0u64, 0u64, 0u64);
    let w = width as usize;
    for j in 0..i64::from(height) {
        let yc = j as f64 + 0.5;
        active.retain(|(_, e)| e.last >= j);
        active.extend(table[j as usize].drain(..).map(|e| (0.0, e)));
        for (x, e) in active.iter_mut() {
            *x = e.x0 + (yc - e.y0) * e.dxdy;
        }
        // Insertion sort: the order changes little from one scanline to the next.
        for i in 1..active.len() {
            let mut k = i;
            while k > 0 && active[k - 1].0 > active[k].0 {
                active.swap(k - 1, k);
                k -= 1;
            }
        }
        largest = largest.max(active.len() as u64);
        inside.clear();
        for k in 0..active.len() {
            let (x, e) = active[k];
            let p = e.polygon;
            flags[p as usize] = !flags[p as usize];
            if flags[p as usize] {
                inside.push(p);
            } else if let Some(at) = inside.iter().position(|&q| q == p) {
                inside.swap_remove(at);
            }
            let Some(&(next, _)) = active.get(k + 1) else {
                break;
            };
            // The pixel centres in [x, next).
            let first = ((x - 0.5).ceil()).max(0.0);
            let end = ((next - 0.5).ceil()).min(f64::from(width));
            if first >= end || inside.is_empty() {
                continue;
            }
            spans += 1;
            let (first, end) = (first as usize, end as usize);
            let row = j as usize * w;
            let hit = |k: u32| Some(polygons[k as usize].hit());
            if inside.len() == 1 {
                out.hits[row + first..row + end].fill(hit(inside[0]));
                continue;
            }
            several += 1;
            // The nearest at the span's first centre, then, wherever another's plane passes in
            // front of it, the nearest there, from there on.
            let depth = |k: u32, x: f64| polygons[k as usize].depth_at(x, yc);
            let nearest_at = |x: f64, evaluations: &mut u64| {
                *evaluations += inside.len() as u64;
                inside
                    .iter()
                    .copied()
                    .min_by(|&a, &b| depth(a, x).total_cmp(&depth(b, x)))
                    .expect("several are in")
            };
            let mut at = first;
            while at < end {
                let cx = at as f64 + 0.5;
                let nearest = nearest_at(cx, &mut evaluations);
                // The first centre after cx where another in-polygon's plane is nearer.
                let (dn, sn) = (depth(nearest, cx), polygons[nearest as usize].depth.0);
                let mut change = end;
                for &q in &inside {
                    let (dq, sq) = (depth(q, cx), polygons[q as usize].depth.0);
                    // q − nearest = (dq − dn) + (sq − sn)·t is negative for t > (dq − dn)/(sn − sq).
                    if q != nearest && sq < sn {
                        let t = (dq - dn) / (sn - sq);
                        let c = at.saturating_add((t.max(0.0).floor() as usize).saturating_add(1));
                        change = change.min(c);
                    }
                }
                out.hits[row + at..row + change].fill(hit(nearest));
                if change < end {
                    penetrations += 1;
                }
                at = change;
            }
        }
        for (_, e) in &active {
            flags[e.polygon as usize] = false;
        }
        progress((j + 1) as f64 / f64::from(height));
    }
    stats.add("edge table entries", entries);
    stats.add("largest active edge list", largest);
    stats.add("spans", spans);
    stats.add("spans with several polygons", several);
    stats.add("depth evaluations", evaluations);
    stats.add("penetrations", penetrations);
    out
}
