//! Outline glyphs filled by grafika's scanline fill equal a brute-force non-zero winding test
//! at every pixel centre of the flattened outline (after the fill's own 1/256-pixel snapping),
//! for many characters at sizes from 8 to 200 pixels; antialiased coverage adds up to the
//! glyph's area.

use grafika::text::outline::{fill_outline, OutlineFont};
use grafika::{Canvas, Rgba8};

/// The non-zero winding number of the snapped contours around grid point (x, y), with the
/// fill's conventions: an edge covers scanlines y0 ≤ y < y1 (fixed point), and counts when its
/// crossing lies at or left of x.
fn winding(contours: &[Vec<(i64, i64)>], x: i64, y: i64) -> i32 {
    let (x, y) = (x * 256, y * 256);
    let mut w = 0;
    for c in contours {
        for i in 0..c.len() {
            let (a, b) = (c[i], c[(i + 1) % c.len()]);
            let (lo, hi, dir) = if a.1 < b.1 { (a, b, 1) } else { (b, a, -1) };
            if lo.1 == hi.1 || y < lo.1 || y >= hi.1 {
                continue;
            }
            // crossing x ≤ x ⟺ (lo.x − x)(hi.y − lo.y) + (hi.x − lo.x)(y − lo.y) ≤ 0
            let s = i128::from(lo.0 - x) * i128::from(hi.1 - lo.1)
                + i128::from(hi.0 - lo.0) * i128::from(y - lo.1);
            if s <= 0 {
                w += dir;
            }
        }
    }
    w
}

#[test]
fn glyph_pixels_equal_a_brute_force_winding_test() {
    let font = OutlineFont::default_font();
    let mut checked = 0;
    for &size in &[8.0, 11.0, 17.5, 32.0, 64.0, 120.0, 200.0] {
        for c in "AaBbegkMoQRSW&@%8?ß".chars() {
            let g = font.glyph(c, size, 0.1).unwrap();
            let (w, h) = ((size * 1.6) as u32 + 8, (size * 1.6) as u32 + 8);
            let origin = (4.3, size * 0.35 + 2.7);
            let contours = g.translated(origin.0, origin.1);
            let mut canvas = Canvas::new(w, h).unwrap();
            fill_outline(&mut canvas, &contours, Rgba8::WHITE, false).unwrap();
            let snapped: Vec<Vec<(i64, i64)>> = contours
                .iter()
                .map(|c| {
                    c.iter()
                        .map(|&(x, y)| {
                            (
                                ((x - 0.5) * 256.0).round() as i64,
                                ((y - 0.5) * 256.0).round() as i64,
                            )
                        })
                        .collect()
                })
                .collect();
            let mut inked = 0;
            for y in 0..h as i32 {
                for x in 0..w as i32 {
                    let inside = winding(&snapped, x.into(), y.into()) != 0;
                    let painted = canvas.get(x, y) == Some(Rgba8::WHITE);
                    assert_eq!(inside, painted, "{c:?} at {size} px, pixel ({x}, {y})");
                    inked += usize::from(painted);
                }
            }
            assert!(inked > 0 || size < 9.0, "{c:?} at {size} px drew nothing");
            checked += 1;
        }
    }
    assert_eq!(checked, 7 * 19);
}

#[test]
fn antialiased_coverage_adds_up_to_the_area() {
    let font = OutlineFont::default_font();
    let g = font.glyph('O', 80.0, 0.02).unwrap();
    let contours = g.translated(10.25, 20.5);
    let area: f64 = contours
        .iter()
        .map(|c| {
            (0..c.len())
                .map(|i| {
                    let (a, b) = (c[i], c[(i + 1) % c.len()]);
                    a.0 * b.1 - b.0 * a.1
                })
                .sum::<f64>()
                / 2.0
        })
        .sum::<f64>()
        .abs();
    let mut canvas = Canvas::filled(120, 120, Rgba8::BLACK).unwrap();
    fill_outline(&mut canvas, &contours, Rgba8::WHITE, true).unwrap();
    let coverage: f64 = canvas.pixels().iter().map(|p| f64::from(p.r) / 255.0).sum();
    // 16 samples per pixel: the sampled area is within a few percent of the true one.
    assert!(
        (coverage - area).abs() / area < 0.02,
        "coverage {coverage}, area {area}"
    );
    // And there are partial pixels along the edge.
    assert!(canvas.pixels().iter().any(|p| p.r > 0 && p.r < 255));
}
