//! Scanline shadows (Appel; Bouknight and Kelley; slides 385–389): the scanline visible-surface
//! algorithm, told for each polygon which **shadow polygons** fall on it — the projections from
//! the light of the polygons between it and the light onto its plane ([`super::cast`]).
//!
//! Before any projection, the light-sphere pre-filter drops the pairs whose cones from the
//! light do not meet (`pairs culled by the light sphere`). Then, scanline by scanline, each
//! span of the visible polygon is one of four cases:
//! 1. the polygon has no shadow polygons: the span is lit;
//! 2. shadow polygons exist but none crosses the span: lit;
//! 3. the shadow polygons cover the whole span: in shadow;
//! 4. they cover part of it: the span is split where their edges cross the scanline, and each
//!    piece is lit or not.
//!
//! On each scanline the shadow polygons' spans are first merged into their union (sorted by
//! where they begin), so that a span of the visible polygon finds those that reach it by a
//! binary search.
//!
//! The spans are those of the visible-surface pass already made ([`crate::visible`]): the runs
//! of pixels where the polygon is the one seen.

use super::cast;
use crate::error::Result;
use crate::scene::{Scene, Surface};
use crate::visible::{for_each_span, Stats, Visibility};

/// Per pixel (row 0 at the top) and light, whether the pixel is in a shadow polygon of the
/// polygon seen there.
pub fn shadowed(
    scene: &Scene,
    surfaces: &[Surface],
    visibility: &Visibility,
    stats: &mut Stats,
) -> Result<Vec<bool>> {
    let (w, h) = (visibility.width as usize, visibility.height as usize);
    let lights = scene.lights.len();
    let mut dark = vec![false; w * h * lights];
    let cast::Setting {
        facets,
        projector,
        scale,
        ..
    } = cast::Setting::new(scene, surfaces, visibility);
    let gap = 1e-6 * scale;
    let mut cases = [0u64; 4];
    for (l, light) in scene.lights.iter().enumerate() {
        cast::receivers(
            surfaces,
            &facets,
            light.position,
            gap,
            stats,
            |k, shadows| {
                let a = &facets[k];
                let Some(sp) = projector.project(a) else {
                    return Ok(());
                };
                if shadows.is_empty() {
                    cast::visible_runs(&sp, visibility, |_, _, _| cases[0] += 1);
                    return Ok(());
                }
                // The shadow polygons' spans on the rows this polygon covers.
                let top = (sp.bounds[2] - 1.0).max(0.0) as usize;
                let bottom = ((sp.bounds[3] + 1.0).max(0.0) as usize).min(h - 1);
                if top > bottom {
                    return Ok(());
                }
                let mut rows: Vec<Vec<(usize, usize)>> = vec![Vec::new(); bottom - top + 1];
                let mut area = visibility.everywhere();
                area.y_min = top as i32;
                area.y_max = bottom as i32;
                for s in shadows {
                    if let Some(ssp) = cast::on_screen(&projector, a, s) {
                        for_each_span(&ssp, area, |row, first, last| {
                            rows[row - top].push((first, last));
                        });
                    }
                }
                // Each row's shadow spans as their union: sorted, overlapping ones merged.
                for spans in &mut rows {
                    spans.sort_unstable();
                    let mut merged: Vec<(usize, usize)> = Vec::with_capacity(spans.len());
                    for &(a, b) in spans.iter() {
                        match merged.last_mut() {
                            Some(m) if a <= m.1 + 1 => m.1 = m.1.max(b),
                            _ => merged.push((a, b)),
                        }
                    }
                    *spans = merged;
                }
                cast::visible_runs(&sp, visibility, |row, first, last| {
                    let Some(spans) = rows.get(row.wrapping_sub(top)) else {
                        return;
                    };
                    // The merged spans that reach the run.
                    let from = spans.partition_point(|&(_, b)| b < first);
                    let crossing = spans[from..].iter().take_while(|&&(a, _)| a <= last);
                    let mut mark = |a: usize, b: usize| {
                        for c in a.max(first)..=b.min(last) {
                            dark[(row * w + c) * lights + l] = true;
                        }
                    };
                    match spans.get(from) {
                        Some(&(a, _)) if a > last => cases[1] += 1,
                        None => cases[1] += 1,
                        Some(&(a, b)) if a <= first && b >= last => {
                            cases[2] += 1;
                            mark(first, last);
                        }
                        Some(_) => {
                            // Split where the shadow spans begin and end.
                            cases[3] += 1;
                            for &(a, b) in crossing {
                                mark(a, b);
                            }
                        }
                    }
                });
                Ok(())
            },
        )?;
    }
    for (name, n) in [
        "spans without shadow polygons",
        "spans not covered",
        "spans covered",
        "spans split",
    ]
    .into_iter()
    .zip(cases)
    {
        stats.add(name, n);
    }
    Ok(dark)
}
