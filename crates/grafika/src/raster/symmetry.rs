//! Symmetric curves: one octant (circles, slide 63) or one quadrant (ellipses, slide 72) is
//! computed, the rest is its mirror images.
//!
//! A curve is given as a path of points (u, v) relative to the centre in its first octant or
//! quadrant, with u non-decreasing and v non-increasing along the path. [`Images`] expands a point
//! into its distinct mirror images in the slides' order (a point on an axis or on the diagonal has
//! fewer distinct images, and none is yielded twice).
//!
//! For clipped drawing the path must have a closed form ([`ClosedPath`]): since every image
//! coordinate is ±u or ±v, each image is inside the rectangle on one contiguous range of path
//! indices, found by binary search. [`Clipped`] walks the union of those ranges only, so its
//! work is proportional to the visible pixels, and yields them in the unclipped order.

use std::ops::Range;

use super::monotone_range;
use crate::canvas::{Pixel, PixelRect};

/// Which mirror images a point has.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Symmetry {
    /// The circle's eight: (u, v), (v, u), (v, −u), (u, −v), (−u, −v), (−v, −u), (−v, u), (−u, v)
    /// — slide 63's CirclePoints order.
    Eight,
    /// The ellipse's four: (u, v), (−u, v), (u, −v), (−u, −v).
    Four,
}

/// One mirror image: (sign, takes v) for each output coordinate; "takes v" means the coordinate
/// is ±v rather than ±u.
type Image = ((i64, bool), (i64, bool));

const EIGHT: [Image; 8] = [
    ((1, false), (1, true)),
    ((1, true), (1, false)),
    ((1, true), (-1, false)),
    ((1, false), (-1, true)),
    ((-1, false), (-1, true)),
    ((-1, true), (-1, false)),
    ((-1, true), (1, false)),
    ((-1, false), (1, true)),
];

const FOUR: [Image; 4] = [
    ((1, false), (1, true)),
    ((-1, false), (1, true)),
    ((1, false), (-1, true)),
    ((-1, false), (-1, true)),
];

impl Symmetry {
    fn images(self) -> &'static [Image] {
        match self {
            Symmetry::Eight => &EIGHT,
            Symmetry::Four => &FOUR,
        }
    }
}

/// The distinct mirror images of one path point, as pixels around a centre.
#[derive(Clone, Debug, Default)]
pub(crate) struct Images {
    buf: [Pixel; 8],
    len: u8,
    pos: u8,
}

impl Images {
    /// The images of (u, v) about `centre` that lie in `rect`, duplicates removed. The caller
    /// guarantees that centre ± u, v fit in `i32`.
    pub(crate) fn of(
        symmetry: Symmetry,
        centre: (i64, i64),
        (u, v): (i64, i64),
        rect: &PixelRect,
    ) -> Images {
        let mut images = Images::default();
        let mut all = [(0i64, 0i64); 8];
        for (k, &((sx, x_takes_v), (sy, y_takes_v))) in symmetry.images().iter().enumerate() {
            let dx = sx * if x_takes_v { v } else { u };
            let dy = sy * if y_takes_v { v } else { u };
            all[k] = (dx, dy);
            if all[..k].contains(&(dx, dy)) {
                continue;
            }
            let p = Pixel::new((centre.0 + dx) as i32, (centre.1 + dy) as i32);
            if rect.contains(p) {
                images.buf[images.len as usize] = p;
                images.len += 1;
            }
        }
        images
    }
}

impl Iterator for Images {
    type Item = Pixel;

    #[inline]
    fn next(&mut self) -> Option<Pixel> {
        if self.pos < self.len {
            self.pos += 1;
            Some(self.buf[self.pos as usize - 1])
        } else {
            None
        }
    }
}

/// An octant or quadrant path whose points can be computed directly by index.
pub(crate) trait ClosedPath {
    /// The number of path indices.
    fn len(&self) -> u64;
    /// The point (u, v) at index `i < len()`: u non-decreasing, v non-increasing in `i`.
    fn at(&self, i: u64) -> (i64, i64);
    /// Whether the point at `i` repeats the one at `i − 1` (and so is not drawn again).
    fn repeats(&self, _i: u64) -> bool {
        false
    }
}

/// The largest |x| of the curve's pixels on the row at height `t ≥ 0` above (or below) the
/// centre, `None` if the curve has no pixel there. O(log n).
pub(crate) fn row_extent<P: ClosedPath>(path: &P, symmetry: Symmetry, t: i64) -> Option<i64> {
    let n = path.len();
    // Points with v = t lie on the row as (±u, ±t): the last of them has the largest u.
    let last = super::partition_point(n, |i| path.at(i).1 >= t);
    let mut extent = (last > 0)
        .then(|| path.at(last - 1))
        .filter(|&(_, v)| v == t)
        .map(|(u, _)| u);
    // With eight-way symmetry the point with u = t is mirrored onto the row as (±v, ±t).
    if symmetry == Symmetry::Eight {
        let first = super::partition_point(n, |i| path.at(i).0 < t);
        if let Some((u, v)) = (first < n).then(|| path.at(first)).filter(|&(u, _)| u == t) {
            debug_assert_eq!(u, t);
            extent = Some(extent.map_or(v, |e| e.max(v)));
        }
    }
    extent
}

/// The pixels of a symmetric closed-form curve inside a rectangle, in path order.
#[derive(Clone, Debug)]
pub(crate) struct Clipped<P> {
    path: P,
    symmetry: Symmetry,
    centre: (i64, i64),
    rect: PixelRect,
    /// Sorted, disjoint index ranges where at least one image is visible.
    ranges: Vec<Range<u64>>,
    next_range: usize,
    i: u64,
    end: u64,
    images: Images,
}

impl<P: ClosedPath> Clipped<P> {
    pub(crate) fn new(path: P, symmetry: Symmetry, centre: (i64, i64), rect: PixelRect) -> Self {
        let n = path.len();
        let mut ranges: Vec<Range<u64>> = Vec::with_capacity(8);
        for &((sx, x_takes_v), (sy, y_takes_v)) in symmetry.images() {
            let coordinate = |sign: i64, takes_v: bool, c: i64, lo: i32, hi: i32| {
                // ±u rises with i when the sign is +; ±v falls.
                let increasing = (sign > 0) != takes_v;
                monotone_range(
                    n,
                    |i| {
                        let (u, v) = path.at(i);
                        c + sign * if takes_v { v } else { u }
                    },
                    increasing,
                    lo.into(),
                    hi.into(),
                )
            };
            let xs = coordinate(sx, x_takes_v, centre.0, rect.x_min, rect.x_max);
            let ys = coordinate(sy, y_takes_v, centre.1, rect.y_min, rect.y_max);
            let r = xs.start.max(ys.start)..xs.end.min(ys.end);
            if !r.is_empty() {
                ranges.push(r);
            }
        }
        ranges.sort_by_key(|r| r.start);
        let mut merged: Vec<Range<u64>> = Vec::with_capacity(ranges.len());
        for r in ranges {
            match merged.last_mut() {
                Some(last) if r.start <= last.end => last.end = last.end.max(r.end),
                _ => merged.push(r),
            }
        }
        Clipped {
            path,
            symmetry,
            centre,
            rect,
            ranges: merged,
            next_range: 0,
            i: 0,
            end: 0,
            images: Images::default(),
        }
    }
}

impl<P: ClosedPath> Iterator for Clipped<P> {
    type Item = Pixel;

    fn next(&mut self) -> Option<Pixel> {
        loop {
            if let Some(p) = self.images.next() {
                return Some(p);
            }
            if self.i >= self.end {
                let r = self.ranges.get(self.next_range)?;
                self.next_range += 1;
                (self.i, self.end) = (r.start, r.end);
                continue;
            }
            let i = self.i;
            self.i += 1;
            if !self.path.repeats(i) {
                self.images = Images::of(self.symmetry, self.centre, self.path.at(i), &self.rect);
            }
        }
    }
}

/// Expands an incremental octant/quadrant generator into the curve's pixels.
#[derive(Clone, Debug)]
pub(crate) struct Symmetric<G> {
    generator: G,
    symmetry: Symmetry,
    centre: (i64, i64),
    images: Images,
}

impl<G> Symmetric<G> {
    pub(crate) fn new(generator: G, symmetry: Symmetry, centre: (i64, i64)) -> Self {
        Symmetric {
            generator,
            symmetry,
            centre,
            images: Images::default(),
        }
    }
}

impl<G: Iterator<Item = (i64, i64)>> Iterator for Symmetric<G> {
    type Item = Pixel;

    #[inline]
    fn next(&mut self) -> Option<Pixel> {
        loop {
            if let Some(p) = self.images.next() {
                return Some(p);
            }
            let point = self.generator.next()?;
            self.images = Images::of(self.symmetry, self.centre, point, &super::EVERYWHERE);
        }
    }
}

/// Checks that a curve with centre `(xc, yc)` and extent `reach` (the largest |u| or |v|) stays
/// within `i32` pixel coordinates.
pub(crate) fn check_reach(what: &'static str, centre: Pixel, reach: i64) -> crate::Result<()> {
    let fits = |c: i32| {
        let c = i64::from(c);
        c - reach >= i64::from(i32::MIN) && c + reach <= i64::from(i32::MAX)
    };
    if fits(centre.x) && fits(centre.y) {
        Ok(())
    } else {
        Err(crate::Error::TooLarge {
            what,
            detail: format!(
                "centre ({}, {}) ± {reach} leaves the i32 pixel coordinates",
                centre.x, centre.y
            ),
        })
    }
}
