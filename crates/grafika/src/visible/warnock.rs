//! Warnock's area subdivision (slides 307–321). An area of the picture is decided at once when
//! it is simple enough, and otherwise cut into four quarters. Every polygon relates to an area
//! in one of four ways — **surrounding** (the area lies inside it), **intersecting** (partly
//! inside), **contained** (wholly inside the area) or **disjoint** — and the four easy cases
//! are:
//! 1. every polygon is disjoint: the area shows the background;
//! 2. a single polygon intersects or is contained, no other is near: the background, and that
//!    polygon over it;
//! 3. a single polygon surrounds the area and no other is near: the area shows it;
//! 4. a surrounding polygon lies in front of every other polygon over the whole area (its
//!    farthest depth at the area's corners nearer than every other polygon's plane's nearest):
//!    the area shows it.
//!
//! An area one pixel in size that is none of these is decided at the pixel centre: the nearest
//! polygon covering it. Each area passes its non-disjoint polygons down to its quarters, so the
//! work follows the picture's visible complexity.
//!
//! The areas are pixel ranges; a polygon's relation is judged on the rectangle of their pixel
//! centres, the only points the picture samples.

use super::screen::ScreenPolygon;
use super::{Stats, Visibility};
use crate::canvas::PixelRect;

/// How a polygon relates to an area.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Relation {
    /// The area lies inside the polygon.
    Surrounding,
    /// Partly inside.
    Intersecting,
    /// The polygon lies inside the area.
    Contained,
    /// No point in common.
    Disjoint,
}

/// The rectangle [x0, x1] × [y0, y1].
#[derive(Clone, Copy, Debug)]
struct Rect {
    x0: f64,
    y0: f64,
    x1: f64,
    y1: f64,
}

impl Rect {
    fn corners(&self) -> [(f64, f64); 4] {
        [
            (self.x0, self.y0),
            (self.x1, self.y0),
            (self.x1, self.y1),
            (self.x0, self.y1),
        ]
    }
}

/// Tolerance of the inside tests, in pixels.
const SLACK: f64 = 1e-9;

/// Whether (x, y) lies in the convex polygon (edges included).
fn inside(p: &ScreenPolygon, x: f64, y: f64, orientation: f64) -> bool {
    let n = p.points.len();
    (0..n).all(|k| {
        let (a, b) = (p.points[k], p.points[(k + 1) % n]);
        let cross = (b.x - a.x) * (y - a.y) - (b.y - a.y) * (x - a.x);
        let len = ((b.x - a.x).powi(2) + (b.y - a.y).powi(2)).sqrt();
        cross * orientation >= -SLACK * len
    })
}

/// +1 or −1: the sign of the polygon's area in screen coordinates.
fn orientation(p: &ScreenPolygon) -> f64 {
    crate::scene::newell_normal(&p.points).z.signum()
}

/// How polygon `p` (of the given orientation) relates to the rectangle `r`.
fn relation(p: &ScreenPolygon, o: f64, r: &Rect) -> Relation {
    let b = &p.bounds;
    if b[1] < r.x0 - SLACK || b[0] > r.x1 + SLACK || b[3] < r.y0 - SLACK || b[2] > r.y1 + SLACK {
        return Relation::Disjoint;
    }
    if r.corners().iter().all(|&(x, y)| inside(p, x, y, o)) {
        return Relation::Surrounding;
    }
    if b[0] >= r.x0 && b[1] <= r.x1 && b[2] >= r.y0 && b[3] <= r.y1 {
        return Relation::Contained;
    }
    // Separated by one of the polygon's edges?
    let n = p.points.len();
    for k in 0..n {
        let (a, c) = (p.points[k], p.points[(k + 1) % n]);
        let len = ((c.x - a.x).powi(2) + (c.y - a.y).powi(2)).sqrt();
        let all_out = r
            .corners()
            .iter()
            .all(|&(x, y)| ((c.x - a.x) * (y - a.y) - (c.y - a.y) * (x - a.x)) * o < -SLACK * len);
        if all_out {
            return Relation::Disjoint;
        }
    }
    Relation::Intersecting
}

/// Counters of the subdivision.
#[derive(Default)]
struct Counts {
    areas: u64,
    empty: u64,
    one_inside: u64,
    one_surrounding: u64,
    surrounding_in_front: u64,
    pixels: u64,
    depth_tests: u64,
}

/// Which easy case decided an area.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Case {
    /// 1: every polygon disjoint.
    Empty,
    /// 2: one polygon intersecting or contained.
    OneInside,
    /// 3: one surrounding polygon.
    OneSurrounding,
    /// 4: a surrounding polygon in front of the others.
    SurroundingInFront,
    /// None of them, at a single pixel: decided at its centre.
    Pixel,
}

/// A decided area: its pixels (columns `x_min..=x_max`, rows from the top `y_min..=y_max`) and
/// the case that decided it.
pub type Area = (PixelRect, Case);

/// The visible polygon at each pixel by area subdivision (`areas visited`, per case: `empty
/// areas`, `one polygon inside`, `one surrounding polygon`, `surrounding polygon in front`,
/// `pixel areas`; `depth tests` at pixel centres).
pub fn visibility(
    polygons: &[ScreenPolygon],
    width: u32,
    height: u32,
    stats: &mut Stats,
    progress: super::Progress,
) -> Visibility {
    subdivide(polygons, width, height, stats, None, progress)
}

/// The areas the subdivision decides, each with its case (for pictures of the quadtree).
pub fn areas(polygons: &[ScreenPolygon], width: u32, height: u32) -> Vec<Area> {
    let mut out = Vec::new();
    subdivide(
        polygons,
        width,
        height,
        &mut Stats::default(),
        Some(&mut out),
        super::NO_PROGRESS,
    );
    out
}

fn subdivide(
    polygons: &[ScreenPolygon],
    width: u32,
    height: u32,
    stats: &mut Stats,
    mut record: Option<&mut Vec<Area>>,
    progress: super::Progress,
) -> Visibility {
    // The pixels of the areas decided so far, and when progress was last told.
    let total = f64::from(width) * f64::from(height);
    let (mut decided_pixels, mut told) = (0u64, 0u64);
    let mut out = Visibility::empty(width, height);
    let orientations: Vec<f64> = polygons.iter().map(orientation).collect();
    let mut c = Counts::default();
    // Areas to decide: (x0, y0, x1, y1) half-open pixel ranges, with the polygons near them.
    let all: Vec<u32> = (0..polygons.len() as u32).collect();
    let mut work = vec![((0u32, 0u32, width, height), all)];
    while let Some(((x0, y0, x1, y1), near)) = work.pop() {
        c.areas += 1;
        let r = Rect {
            x0: f64::from(x0) + 0.5,
            y0: f64::from(y0) + 0.5,
            x1: f64::from(x1) - 0.5,
            y1: f64::from(y1) - 0.5,
        };
        let mut surrounding = Vec::new();
        let mut others = Vec::new();
        for &k in &near {
            match relation(&polygons[k as usize], orientations[k as usize], &r) {
                Relation::Disjoint => {}
                Relation::Surrounding => surrounding.push(k),
                Relation::Intersecting | Relation::Contained => others.push(k),
            }
        }
        let area = PixelRect {
            x_min: x0 as i32,
            y_min: y0 as i32,
            x_max: x1 as i32 - 1,
            y_max: y1 as i32 - 1,
        };
        let fill = |out: &mut Visibility, k: u32| {
            let hit = Some(polygons[k as usize].hit());
            for j in y0..y1 {
                let row = j as usize * width as usize;
                out.hits[row + x0 as usize..row + x1 as usize].fill(hit);
            }
        };
        let size = u64::from(x1 - x0) * u64::from(y1 - y0);
        let mut decided = |case: Case| {
            if let Some(r) = record.as_deref_mut() {
                r.push((area, case));
            }
            decided_pixels += size;
            if decided_pixels - told >= 4096 {
                told = decided_pixels;
                progress(decided_pixels as f64 / total);
            }
        };
        // Case 1.
        if surrounding.is_empty() && others.is_empty() {
            c.empty += 1;
            decided(Case::Empty);
            continue;
        }
        // Case 2.
        if surrounding.is_empty() && others.len() == 1 {
            c.one_inside += 1;
            decided(Case::OneInside);
            out.paint(&polygons[others[0] as usize], area);
            continue;
        }
        // Case 3.
        if surrounding.len() == 1 && others.is_empty() {
            c.one_surrounding += 1;
            decided(Case::OneSurrounding);
            fill(&mut out, surrounding[0]);
            continue;
        }
        // Case 4: the nearest surrounding polygon, if it is in front of all the others.
        let corners = r.corners();
        let farthest = |k: u32| {
            let p = &polygons[k as usize];
            corners
                .iter()
                .map(|&(x, y)| p.depth_at(x, y))
                .fold(f64::NEG_INFINITY, f64::max)
        };
        let nearest = |k: u32| {
            let p = &polygons[k as usize];
            corners
                .iter()
                .map(|&(x, y)| p.depth_at(x, y))
                .fold(f64::INFINITY, f64::min)
        };
        if let Some(&s) = surrounding
            .iter()
            .min_by(|&&a, &&b| farthest(a).total_cmp(&farthest(b)))
        {
            let f = farthest(s);
            if surrounding
                .iter()
                .chain(&others)
                .all(|&k| k == s || f < nearest(k))
            {
                c.surrounding_in_front += 1;
                decided(Case::SurroundingInFront);
                fill(&mut out, s);
                continue;
            }
        }
        if x1 - x0 == 1 && y1 - y0 == 1 {
            // A pixel: the nearest polygon covering its centre.
            c.pixels += 1;
            decided(Case::Pixel);
            let (x, y) = (r.x0, r.y0);
            let best = surrounding
                .iter()
                .chain(&others)
                .filter(|&&k| inside(&polygons[k as usize], x, y, orientations[k as usize]))
                .map(|&k| {
                    c.depth_tests += 1;
                    (polygons[k as usize].depth_at(x, y), k)
                })
                .min_by(|a, b| a.0.total_cmp(&b.0));
            if let Some((_, k)) = best {
                fill(&mut out, k);
            }
            continue;
        }
        // Subdivide into quarters (halves when one side is a single pixel).
        let mut near: Vec<u32> = surrounding;
        near.extend(others);
        let (xm, ym) = (x0 + (x1 - x0).div_ceil(2), y0 + (y1 - y0).div_ceil(2));
        for (a, b) in [(x0, xm), (xm, x1)] {
            for (d, e) in [(y0, ym), (ym, y1)] {
                if a < b && d < e {
                    work.push(((a, d, b, e), near.clone()));
                }
            }
        }
    }
    stats.add("areas visited", c.areas);
    stats.add("empty areas", c.empty);
    stats.add("one polygon inside", c.one_inside);
    stats.add("one surrounding polygon", c.one_surrounding);
    stats.add("surrounding polygon in front", c.surrounding_in_front);
    stats.add("pixel areas", c.pixels);
    stats.add("depth tests", c.depth_tests);
    out
}
