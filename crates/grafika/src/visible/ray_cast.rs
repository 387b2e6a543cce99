//! Visible surfaces by ray casting (slides 411–417): through each pixel centre one ray, and the
//! nearest surface it hits is the one seen there. The faces are the ray tracer's prepared
//! primitives in its bounding-volume hierarchy ([`crate::trace::accel`]: slide 417's
//! "hierarchical bounding"), so a ray tests only the faces whose boxes it passes through,
//! nearest boxes first; infinite planes are tested by every ray.

use crate::scene::camera::View;
use crate::scene::intersect::T_MIN;
use crate::scene::Surface;
use crate::trace::accel::{Accel, Counts};

use super::{Hit, Stats, Visibility};

/// The face nearest along each pixel centre's ray (`rays cast`, `box tests`, `intersection
/// tests`, `pixels hit`).
pub fn visibility(
    surfaces: &[Surface],
    view: &View,
    stats: &mut Stats,
    progress: super::Progress,
) -> Visibility {
    let accel = Accel::new(surfaces);
    let mut out = Visibility::empty(view.width, view.height);
    let rows_done = std::sync::atomic::AtomicU32::new(0);
    let per_row = super::par_rows(&mut out.hits, view.width as usize, |j, row| {
        let mut counts = Counts::default();
        let mut hit = 0u64;
        for (i, slot) in row.iter_mut().enumerate() {
            let ray = view.ray(i as u32, j as u32);
            if let Some((_, k)) = accel.nearest(&ray, T_MIN, &mut counts) {
                let p = accel.prim(k);
                *slot = Some(Hit {
                    surface: p.surface,
                    face: p.face,
                });
                hit += 1;
            }
        }
        let done = rows_done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
        progress(f64::from(done) / f64::from(view.height));
        (counts, hit)
    });
    let (counts, hit) = per_row
        .iter()
        .fold((Counts::default(), 0u64), |(a, h), (c, k)| {
            (
                Counts {
                    box_tests: a.box_tests + c.box_tests,
                    prim_tests: a.prim_tests + c.prim_tests,
                },
                h + k,
            )
        });
    stats.add("faces", (accel.prims().len() + accel.planes().len()) as u64);
    stats.add("hierarchy nodes", accel.node_count() as u64);
    stats.add("rays cast", u64::from(view.width) * u64::from(view.height));
    stats.add("box tests", counts.box_tests);
    stats.add("intersection tests", counts.prim_tests);
    stats.add("pixels hit", hit);
    out
}
