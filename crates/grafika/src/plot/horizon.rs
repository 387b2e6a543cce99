//! The floating horizon (slides 297–300): the upper and lower silhouette of everything drawn so
//! far, kept exactly as piecewise linear functions of the screen's x with all their break
//! points — a new line's break points, and the points where it crosses the silhouette, become
//! break points of the silhouette ("the silhouette's break points accumulate").
//!
//! A line's segment is visible where it is above the upper silhouette or below the lower one,
//! or where nothing has been drawn yet; a segment with both ends hidden may still be partly
//! visible in between (where the silhouette has a break point below it), so the test is done
//! per interval between the silhouette's break points, not per segment end.

use crate::math::{vec2, Vec2};

/// One interval of the silhouette: on [x0, x1] the lower silhouette goes linearly from lo.0 to
/// lo.1 and the upper from hi.0 to hi.1.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Piece {
    x0: f64,
    x1: f64,
    lo: (f64, f64),
    hi: (f64, f64),
}

/// The value at `x` of the linear function that is `y.0` at `x0` and `y.1` at `x1`.
#[inline]
fn lerp(x0: f64, x1: f64, y: (f64, f64), x: f64) -> f64 {
    if x1 > x0 {
        y.0 + (y.1 - y.0) * ((x - x0) / (x1 - x0))
    } else {
        y.0
    }
}

impl Piece {
    /// The piece over [u, v] ⊆ [x0, x1].
    fn restricted(&self, u: f64, v: f64) -> Piece {
        if u == self.x0 && v == self.x1 {
            return *self;
        }
        let at = |y: (f64, f64), x: f64| lerp(self.x0, self.x1, y, x);
        Piece {
            x0: u,
            x1: v,
            lo: (at(self.lo, u), at(self.lo, v)),
            hi: (at(self.hi, u), at(self.hi, v)),
        }
    }
}

/// The upper and lower silhouette of the lines drawn so far, over the part of the screen's x
/// axis they cover (y up).
#[derive(Clone, Debug, Default)]
pub struct Horizon {
    pieces: Vec<Piece>,
}

/// Where `d` (linear on [u, v], d(u) = du, d(v) = dv) is > `eps`: an interval or nothing.
fn positive(u: f64, v: f64, du: f64, dv: f64, eps: f64) -> Option<(f64, f64)> {
    match (du > eps, dv > eps) {
        (true, true) => Some((u, v)),
        (false, false) => None,
        (true, false) => Some((u, u + (v - u) * ((du - eps) / (du - dv)))),
        (false, true) => Some((u + (v - u) * ((eps - du) / (dv - du)), v)),
    }
}

impl Horizon {
    /// Nothing drawn.
    pub fn new() -> Horizon {
        Horizon::default()
    }

    /// The silhouette's break points (both ends of every interval).
    pub fn break_points(&self) -> usize {
        self.pieces.len() + 1
    }

    /// The lower and upper silhouette at `x`, if anything was drawn there.
    pub fn at(&self, x: f64) -> Option<(f64, f64)> {
        let k = self.pieces.partition_point(|p| p.x1 < x);
        let p = self.pieces.get(k)?;
        (p.x0 <= x).then(|| (lerp(p.x0, p.x1, p.lo, x), lerp(p.x0, p.x1, p.hi, x)))
    }

    /// The intervals [u, v] that cover [a, b] (a < b), cut at the silhouette's break points,
    /// each with the piece over it (`None` where nothing is drawn).
    fn intervals(&self, a: f64, b: f64, mut f: impl FnMut(f64, f64, Option<&Piece>)) {
        let mut x = a;
        let mut k = self.pieces.partition_point(|p| p.x1 <= a);
        while x < b {
            match self.pieces.get(k) {
                Some(p) if p.x0 <= x => {
                    let v = p.x1.min(b);
                    f(x, v, Some(p));
                    x = v;
                    k += 1;
                }
                Some(p) => {
                    let v = p.x0.min(b);
                    f(x, v, None);
                    x = v;
                }
                None => {
                    f(x, b, None);
                    x = b;
                }
            }
        }
    }

    /// The visible parts of the segment p–q: where it is more than `eps` above the upper
    /// silhouette or below the lower one, or where nothing is drawn. The parts come as
    /// parameters along p→q in [0, 1], in order, touching parts merged.
    pub fn visible(&self, p: Vec2, q: Vec2, eps: f64) -> Vec<(f64, f64)> {
        let mut out: Vec<(f64, f64)> = Vec::new();
        let (a, b, flip) = if p.x <= q.x {
            (p, q, false)
        } else {
            (q, p, true)
        };
        if a.x >= b.x || a.x.is_nan() || b.x.is_nan() {
            return out;
        }
        let s = (a.y, b.y);
        let mut push = |u: f64, v: f64| match out.last_mut() {
            Some(last) if last.1 >= u => last.1 = v,
            _ => out.push((u, v)),
        };
        self.intervals(a.x, b.x, |u, v, piece| {
            let (su, sv) = (lerp(a.x, b.x, s, u), lerp(a.x, b.x, s, v));
            let Some(pc) = piece else {
                push(u, v);
                return;
            };
            let (hu, hv) = (lerp(pc.x0, pc.x1, pc.hi, u), lerp(pc.x0, pc.x1, pc.hi, v));
            let (lu, lv) = (lerp(pc.x0, pc.x1, pc.lo, u), lerp(pc.x0, pc.x1, pc.lo, v));
            // Above the upper and below the lower silhouette are disjoint: take them in x order.
            let mut parts = [
                positive(u, v, su - hu, sv - hv, eps),
                positive(u, v, lu - su, lv - sv, eps),
            ];
            parts.sort_by(|x, y| {
                let key = |o: &Option<(f64, f64)>| o.map_or(f64::INFINITY, |r| r.0);
                key(x).total_cmp(&key(y))
            });
            for (lo, hi) in parts.into_iter().flatten() {
                push(lo, hi);
            }
        });
        let len = b.x - a.x;
        let mut t: Vec<(f64, f64)> = out
            .into_iter()
            .map(|(u, v)| ((u - a.x) / len, (v - a.x) / len))
            .filter(|(u, v)| v > u)
            .collect();
        if flip {
            t = t
                .into_iter()
                .rev()
                .map(|(u, v)| (1.0 - v, 1.0 - u))
                .collect();
        }
        t
    }

    /// The silhouette of the one segment p–q (nothing if it is vertical or not finite).
    pub fn of_segment(p: Vec2, q: Vec2) -> Horizon {
        let (a, b) = if p.x <= q.x { (p, q) } else { (q, p) };
        let ok = a.x < b.x && a.is_finite() && b.is_finite();
        Horizon {
            pieces: if ok {
                vec![Piece {
                    x0: a.x,
                    x1: b.x,
                    lo: (a.y, b.y),
                    hi: (a.y, b.y),
                }]
            } else {
                Vec::new()
            },
        }
    }

    /// The silhouette of many segments, merged pairwise (n log n break-point steps rather than
    /// the n² of taking them in one at a time).
    pub fn of_segments(segments: &[(Vec2, Vec2)]) -> Horizon {
        match segments {
            [] => Horizon::new(),
            [(p, q)] => Horizon::of_segment(*p, *q),
            _ => {
                let (l, r) = segments.split_at(segments.len() / 2);
                Horizon::of_segments(l).merge(&Horizon::of_segments(r))
            }
        }
    }

    /// Takes the segment p–q into the silhouette: the upper becomes the larger of itself and
    /// the segment, the lower the smaller, with new break points at the segment's ends and
    /// where it crosses either.
    pub fn absorb(&mut self, p: Vec2, q: Vec2) {
        *self = self.merge(&Horizon::of_segment(p, q));
    }

    /// The silhouette of both: the larger upper and the smaller lower silhouette wherever
    /// either has one, in one pass over both break-point lists.
    pub fn merge(&self, other: &Horizon) -> Horizon {
        let (a, b) = (&self.pieces, &other.pieces);
        let mut out = Vec::with_capacity(a.len() + b.len() + 8);
        let (mut i, mut j) = (0, 0);
        let mut x = match (a.first(), b.first()) {
            (Some(p), Some(q)) => p.x0.min(q.x0),
            (Some(p), None) | (None, Some(p)) => p.x0,
            (None, None) => return Horizon::new(),
        };
        loop {
            while i < a.len() && a[i].x1 <= x {
                i += 1;
            }
            while j < b.len() && b[j].x1 <= x {
                j += 1;
            }
            let (pa, pb) = (a.get(i), b.get(j));
            if pa.is_none() && pb.is_none() {
                break;
            }
            let (ca, cb) = (pa.filter(|p| p.x0 <= x), pb.filter(|p| p.x0 <= x));
            // The next break point of either list after x.
            let next =
                |p: Option<&Piece>| p.map_or(f64::INFINITY, |p| if p.x0 > x { p.x0 } else { p.x1 });
            let v = next(pa).min(next(pb));
            match (ca, cb) {
                (None, None) => {}
                (Some(p), None) | (None, Some(p)) => out.push(p.restricted(x, v)),
                (Some(p), Some(q)) => combine(&p.restricted(x, v), &q.restricted(x, v), &mut out),
            }
            x = v;
        }
        Horizon { pieces: out }
    }
}

/// Appends the pieces of the silhouette of `p` and `q`, two pieces over the same interval:
/// cut where their lower or their upper lines cross, and in each part the lower of the lower
/// lines and the upper of the upper ones.
fn combine(p: &Piece, q: &Piece, out: &mut Vec<Piece>) {
    let (u, v) = (p.x0, p.x1);
    let cross = |d: (f64, f64)| {
        ((d.0 < 0.0 && d.1 > 0.0) || (d.0 > 0.0 && d.1 < 0.0))
            .then(|| u + (v - u) * (d.0 / (d.0 - d.1)))
            .filter(|&x| x > u && x < v)
    };
    let mut cuts = [
        cross((p.lo.0 - q.lo.0, p.lo.1 - q.lo.1)),
        cross((p.hi.0 - q.hi.0, p.hi.1 - q.hi.1)),
    ];
    cuts.sort_by(|x, y| {
        x.unwrap_or(f64::INFINITY)
            .total_cmp(&y.unwrap_or(f64::INFINITY))
    });
    let mut x0 = u;
    for x1 in cuts.into_iter().flatten().chain(std::iter::once(v)) {
        if x1 <= x0 {
            continue;
        }
        // Within [x0, x1] neither order changes: the middle decides.
        let mid = 0.5 * (x0 + x1);
        let at = |y: (f64, f64), x: f64| lerp(u, v, y, x);
        let lo = if at(p.lo, mid) <= at(q.lo, mid) {
            p.lo
        } else {
            q.lo
        };
        let hi = if at(p.hi, mid) >= at(q.hi, mid) {
            p.hi
        } else {
            q.hi
        };
        out.push(Piece {
            x0,
            x1,
            lo: (at(lo, x0), at(lo, x1)),
            hi: (at(hi, x0), at(hi, x1)),
        });
        x0 = x1;
    }
}

/// The point at parameter `t` of the segment p–q.
pub fn point_at(p: Vec2, q: Vec2, t: f64) -> Vec2 {
    vec2(p.x + (q.x - p.x) * t, p.y + (q.y - p.y) * t)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_line_below_and_above() {
        let mut h = Horizon::new();
        assert_eq!(
            h.visible(vec2(0.0, 0.0), vec2(10.0, 0.0), 1e-9),
            vec![(0.0, 1.0)]
        );
        h.absorb(vec2(0.0, 0.0), vec2(10.0, 0.0));
        // Crossing the line at x = 5: the right half is above it.
        let v = h.visible(vec2(0.0, -1.0), vec2(10.0, 1.0), 1e-9);
        assert_eq!(v.len(), 2, "{v:?}");
        assert!((v[0].1 - 0.5).abs() < 1e-6 && (v[1].0 - 0.5).abs() < 1e-6);
        h.absorb(vec2(0.0, -1.0), vec2(10.0, 1.0));
        assert_eq!(h.at(2.5), Some((-0.5, 0.0)));
        assert_eq!(h.at(7.5), Some((0.0, 0.5)));
        assert_eq!(h.break_points(), 3);
        // Inside the band now: hidden; beyond its x range: visible.
        assert_eq!(
            h.visible(vec2(1.0, 0.0), vec2(9.0, 0.0), 1e-9),
            Vec::<(f64, f64)>::new()
        );
        let v = h.visible(vec2(8.0, 0.0), vec2(12.0, 0.0), 1e-9);
        assert_eq!(v, vec![(0.5, 1.0)]);
    }

    #[test]
    fn a_segment_with_both_ends_hidden_can_show_in_between() {
        // An upper silhouette with a dip over a flat lower one: a segment hidden at both ends
        // shows above the dip (slide 298).
        let mut h = Horizon::new();
        h.absorb(vec2(0.0, -5.0), vec2(10.0, -5.0));
        h.absorb(vec2(0.0, 2.0), vec2(5.0, -2.0));
        h.absorb(vec2(5.0, -2.0), vec2(10.0, 2.0));
        let v = h.visible(vec2(10.0, 0.0), vec2(0.0, 0.0), 1e-9);
        assert_eq!(v.len(), 1);
        assert!(
            (v[0].0 - 0.25).abs() < 1e-6 && (v[0].1 - 0.75).abs() < 1e-6,
            "{v:?}"
        );
    }
}
