//! grafika's line and polygon stipples against Mesa's picture of the same geometry:
//! tests/c/stipple.c, rendered by OSMesa into tests/images/raster/stipple.png by
//! tests/images/raster/make_references.sh (tolerance and reason in stipple.toml).

mod common;

use grafika::canvas::{Canvas, Pixel, Solid};
use grafika::raster::fill::{self, EdgeTable, FillRule};
use grafika::raster::pattern::Stipple;
use grafika::raster::style::{gl_stippled, LineMode, LineStipple};
use grafika::Rgba8;

/// The same drawing as tests/c/stipple.c.
fn draw() -> Canvas {
    let mut c = Canvas::filled(128, 128, Rgba8::WHITE).unwrap();
    let ink = Solid(Rgba8::rgb(0, 0, 0));
    let px = |v: &[(i32, i32)]| v.iter().map(|&(x, y)| Pixel::new(x, y)).collect::<Vec<_>>();
    let lines = [
        (
            LineStipple::new(1, 0x3F07),
            LineMode::Strip,
            px(&[(4, 120), (100, 120), (100, 70)]),
        ),
        (
            LineStipple::new(3, 0x1C47),
            LineMode::Strip,
            px(&[(4, 110), (60, 110), (90, 80)]),
        ),
        (
            LineStipple::new(1, 0x00FF),
            LineMode::Lines,
            px(&[(4, 100), (40, 100), (44, 100), (80, 100)]),
        ),
        (
            LineStipple::new(2, 0xAAAA),
            LineMode::Loop,
            px(&[(110, 60), (124, 60), (124, 96), (110, 96)]),
        ),
    ];
    for (stipple, mode, points) in lines {
        c.plot_all(gl_stippled(&points, Some(stipple), mode), &ink);
    }
    let mut mask = [0u8; 128];
    for j in 0..32usize {
        mask[4 * j] = 0x80 >> (j % 8);
        mask[4 * j + 1] = (j * 7 + 1) as u8;
        mask[4 * j + 2] = if j < 16 { 0xF0 } else { 0x0C };
        mask[4 * j + 3] = 0x01 << (j % 5);
    }
    let stipple = Stipple::from_gl_bytes(&mask).unwrap();
    let mut stippled = |spans: Vec<grafika::Span>| {
        for p in fill::pixels_of(spans) {
            if stipple.is_set(p.x, p.y) {
                c.set(p.x, p.y, Rgba8::BLACK);
            }
        }
    };
    // glRectf(6, 6, 70, 60): pixels whose centres are inside.
    stippled(fill::rectangle(6, 6, 70, 60).collect());
    // The triangle's pixel centres (x + ½, y + ½) are inside it where the grid points (x, y)
    // are inside the triangle moved by (−½, −½).
    let triangle = vec![vec![(73.5, 5.5), (121.5, 5.5), (97.5, 53.5)]];
    stippled(
        EdgeTable::new(&triangle, FillRule::EvenOdd)
            .unwrap()
            .spans()
            .collect(),
    );
    c
}

#[test]
fn stipples_match_mesa() {
    common::compare("raster", "stipple", &draw());
}
