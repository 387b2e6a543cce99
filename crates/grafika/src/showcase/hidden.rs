//! Plates of the hidden-line algorithms and the function plots (issue 15): boxes and pyramids by
//! Roberts and by Appel with hidden lines dashed, the three haloed-line pictures of slide 286,
//! and slide 303's four plots.

use super::{label, rows_of, side_by_side, INK};
use crate::canvas::Canvas;
use crate::drawing::Pen;
use crate::error::Result;
use crate::hidden::{self, Algorithm, Hidden};
use crate::plot::{self, Lines, Spec};
use crate::scene::examples;

/// The boxes scene by Roberts and by Appel, hidden lines dashed.
pub(super) fn roberts_appel() -> Result<Canvas> {
    let scene = examples::boxes(7);
    let pen = Pen::default();
    let panels = [Algorithm::Roberts, Algorithm::Appel]
        .iter()
        .map(|&a| {
            let l = hidden::lines(&scene, a, 480, 360, 0.0)?;
            let title = match a {
                Algorithm::Roberts => "ROBERTS",
                _ => "APPEL - QUANTITATIVE INVISIBILITY",
            };
            label::labelled(&l.drawing(Hidden::Dashed).to_canvas(&pen)?, title, INK)
        })
        .collect::<Result<Vec<_>>>()?;
    side_by_side(&panels, 8)
}

/// Slide 286: (a) every line, (b) haloed lines, (c) the visible lines only.
pub(super) fn haloed() -> Result<Canvas> {
    let scene = examples::boxes(7);
    let pen = Pen::default();
    let all = hidden::lines(&scene, Algorithm::Haloed, 400, 300, 0.0)?;
    let halo = hidden::lines(&scene, Algorithm::Haloed, 400, 300, 5.0)?;
    let visible = hidden::lines(&scene, Algorithm::Appel, 400, 300, 0.0)?;
    let panels = [
        (all.drawing(Hidden::None), "A - ALL LINES"),
        (halo.drawing(Hidden::None), "B - HALOED 5 PX"),
        (visible.drawing(Hidden::None), "C - VISIBLE ONLY"),
    ]
    .iter()
    .map(|(d, t)| label::labelled(&d.to_canvas(&pen)?, t, INK))
    .collect::<Result<Vec<_>>>()?;
    side_by_side(&panels, 8)
}

/// Slide 303: x-lines, z-lines, the two overlaid (wrong) and the correct combination.
pub(super) fn horizon() -> Result<Canvas> {
    let f = |x: f64, z: f64| (2.0 * x).sin() * (2.0 * z).sin();
    let pen = Pen::default();
    let panel = |lines: Lines, title: &str| -> Result<Canvas> {
        let spec = Spec {
            grid: (11, 11),
            lines,
            view: (30.0, 20.0),
            size: (400, 260),
            ..Spec::default()
        };
        let p = plot::plot(f, &spec)?;
        label::labelled(&p.drawing().to_canvas(&pen)?, title, INK)
    };
    rows_of(
        vec![
            vec![panel(Lines::X, "X-LINES")?, panel(Lines::Z, "Z-LINES")?],
            vec![
                panel(Lines::Overlaid, "THE TWO OVERLAID - WRONG")?,
                panel(Lines::Both, "COMBINED - CORRECT")?,
            ],
        ],
        8,
    )
}
