//! Filled circles and ellipses (slide 108) and rings between two of them (slides 130–132).
//!
//! The spans come from the midpoint algorithms themselves: on each row the fill runs from the
//! leftmost to the rightmost pixel the outline has there, so the filled area holds its outline
//! exactly and is as symmetric as it. Each row's extent comes from the outline's closed form, so
//! clipped fills visit only the clip's rows.
//!
//! A ring of thickness t is the fill of the outer curve (a + ⌊t/2⌋, b + ⌊t/2⌋) without the fill
//! of the inner one, t pixels smaller: the course's area fill between inner and outer boundaries,
//! whose thickness does not depend on the slope.

use crate::canvas::{Pixel, PixelRect, Span};
use crate::error::{Error, Result};
use crate::raster::circle::{self, MidpointArc};
use crate::raster::ellipse::{self, EllipseArc};
use crate::raster::symmetry::{row_extent, ClosedPath, Symmetry};
use crate::raster::EVERYWHERE;

/// Row-by-row spans of a filled symmetric curve, optionally without an inner one.
#[derive(Clone, Debug)]
struct ConicSpans<P> {
    outer: P,
    inner: Option<P>,
    symmetry: Symmetry,
    centre: (i64, i64),
    clip: PixelRect,
    y: i64,
    y_end: i64,
    /// The second span of a ring row.
    pending: Option<Span>,
}

impl<P: ClosedPath> ConicSpans<P> {
    fn new(
        outer: P,
        inner: Option<P>,
        symmetry: Symmetry,
        centre: (i64, i64),
        reach: i64,
        clip: PixelRect,
    ) -> Self {
        let y = (centre.1 - reach).max(clip.y_min.into());
        let y_end = (centre.1 + reach + 1).min(i64::from(clip.y_max) + 1);
        ConicSpans {
            outer,
            inner,
            symmetry,
            centre,
            clip,
            y,
            y_end,
            pending: None,
        }
    }
}

impl<P: ClosedPath> Iterator for ConicSpans<P> {
    type Item = Span;

    fn next(&mut self) -> Option<Span> {
        if let Some(s) = self.pending.take() {
            return Some(s);
        }
        while self.y < self.y_end {
            let y = self.y;
            self.y += 1;
            let t = (y - self.centre.1).abs();
            let Some(outer) = row_extent(&self.outer, self.symmetry, t) else {
                continue;
            };
            let (xc, clip) = (self.centre.0, &self.clip);
            let inner = self
                .inner
                .as_ref()
                .and_then(|p| row_extent(p, self.symmetry, t));
            let (left, right) = match inner {
                None => (super::clip_span(y, xc - outer, xc + outer + 1, clip), None),
                Some(i) => (
                    super::clip_span(y, xc - outer, xc - i, clip),
                    super::clip_span(y, xc + i + 1, xc + outer + 1, clip),
                ),
            };
            match (left, right) {
                (Some(l), r) => {
                    self.pending = r;
                    return Some(l);
                }
                (None, Some(r)) => return Some(r),
                (None, None) => {}
            }
        }
        None
    }
}

/// The filled midpoint circle of radius `r` about `centre`, rows inside `clip` (all rows when
/// `None`).
pub fn filled_circle(
    centre: impl Into<Pixel>,
    r: i64,
    clip: Option<PixelRect>,
) -> Result<impl Iterator<Item = Span> + Clone> {
    let c = circle::checked(centre.into(), r)?;
    Ok(ConicSpans::new(
        MidpointArc::new(r),
        None,
        Symmetry::Eight,
        c,
        r,
        clip.unwrap_or(EVERYWHERE),
    ))
}

/// The filled midpoint ellipse with semi-axes `a`, `b` about `centre`.
pub fn filled_ellipse(
    centre: impl Into<Pixel>,
    a: i64,
    b: i64,
    clip: Option<PixelRect>,
) -> Result<impl Iterator<Item = Span> + Clone> {
    let c = ellipse::checked(centre.into(), a, b)?;
    Ok(ConicSpans::new(
        EllipseArc::new(a, b),
        None,
        Symmetry::Four,
        c,
        b,
        clip.unwrap_or(EVERYWHERE),
    ))
}

fn check_thickness(t: i64) -> Result<()> {
    if t < 1 {
        return Err(Error::Invalid {
            what: "thickness",
            detail: format!("{t}: a ring is at least 1 pixel thick"),
        });
    }
    Ok(())
}

/// The ring of thickness `t ≥ 1` around the circle of radius `r`: outer radius r + ⌊t/2⌋,
/// inner radius t less (no inner circle when that is negative).
pub fn ring_circle(
    centre: impl Into<Pixel>,
    r: i64,
    t: i64,
    clip: Option<PixelRect>,
) -> Result<impl Iterator<Item = Span> + Clone> {
    check_thickness(t)?;
    let outer = r.saturating_add(t / 2);
    let inner = outer - t;
    let c = circle::checked(centre.into(), outer)?;
    let inner = (inner >= 0).then(|| MidpointArc::new(inner));
    Ok(ConicSpans::new(
        MidpointArc::new(outer),
        inner,
        Symmetry::Eight,
        c,
        outer,
        clip.unwrap_or(EVERYWHERE),
    ))
}

/// The ring of thickness `t ≥ 1` around the ellipse with semi-axes `a`, `b` (slide 131:
/// a ± t/2, b ± t/2).
pub fn ring_ellipse(
    centre: impl Into<Pixel>,
    a: i64,
    b: i64,
    t: i64,
    clip: Option<PixelRect>,
) -> Result<impl Iterator<Item = Span> + Clone> {
    check_thickness(t)?;
    let (ao, bo) = (a.saturating_add(t / 2), b.saturating_add(t / 2));
    let (ai, bi) = (ao - t, bo - t);
    let c = ellipse::checked(centre.into(), ao, bo)?;
    let inner = (ai >= 0 && bi >= 0).then(|| EllipseArc::new(ai, bi));
    Ok(ConicSpans::new(
        EllipseArc::new(ao, bo),
        inner,
        Symmetry::Four,
        c,
        bo,
        clip.unwrap_or(EVERYWHERE),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::fill::pixels_of;
    use std::collections::HashSet;

    #[test]
    fn fills_hold_their_outlines_and_nothing_beyond() {
        for r in 0..40 {
            let fill: HashSet<_> = pixels_of(filled_circle((3, -2), r, None).unwrap()).collect();
            let outline: Vec<_> = circle::circle(circle::Algorithm::Midpoint, (3, -2), r)
                .unwrap()
                .collect();
            assert!(outline.iter().all(|p| fill.contains(p)), "r={r}");
            // Every filled pixel is between two outline pixels of its row.
            for p in &fill {
                let row: Vec<_> = outline.iter().filter(|q| q.y == p.y).map(|q| q.x).collect();
                assert!(row.iter().any(|&x| x <= p.x) && row.iter().any(|&x| x >= p.x));
            }
        }
        for (a, b) in [(0, 0), (5, 0), (0, 5), (9, 4), (4, 9), (20, 13)] {
            let fill: HashSet<_> = pixels_of(filled_ellipse((0, 0), a, b, None).unwrap()).collect();
            let outline: Vec<_> = ellipse::ellipse((0, 0), a, b).unwrap().collect();
            assert!(outline.iter().all(|p| fill.contains(p)), "{a} {b}");
        }
    }

    #[test]
    fn rings_are_t_pixels_wide_on_the_axes() {
        let ring: HashSet<_> = pixels_of(ring_circle((0, 0), 20, 5, None).unwrap()).collect();
        let on_axis = (0..40)
            .filter(|&x| ring.contains(&Pixel::new(x, 0)))
            .count();
        assert_eq!(on_axis, 5);
        let ring: HashSet<_> = pixels_of(ring_ellipse((0, 0), 30, 12, 4, None).unwrap()).collect();
        assert_eq!(
            (0..50)
                .filter(|&x| ring.contains(&Pixel::new(x, 0)))
                .count(),
            4
        );
        assert_eq!(
            (0..50)
                .filter(|&y| ring.contains(&Pixel::new(0, y)))
                .count(),
            4
        );
        assert!(ring_circle((0, 0), 5, 0, None).is_err());
        // Thicker than the radius: a disc.
        assert_eq!(
            pixels_of(ring_circle((0, 0), 2, 9, None).unwrap()).count(),
            pixels_of(filled_circle((0, 0), 6, None).unwrap()).count()
        );
    }

    #[test]
    fn clipped_fills_visit_only_the_clip() {
        let clip = PixelRect::of_size(32, 32).unwrap();
        let spans: Vec<_> = filled_circle((16, 16), 1_000_000_000, Some(clip))
            .unwrap()
            .collect();
        assert_eq!(spans.len(), 32);
        assert!(spans.iter().all(|s| s.x_start == 0 && s.x_end == 32));
    }
}
