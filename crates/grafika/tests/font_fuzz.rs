//! Malformed font files — random bytes, the default font truncated or with bytes overwritten —
//! are refused with an error or read without panicking, and their glyphs flatten and fill in
//! bounded time. Inputs that ever found a bug stay in font_fuzz.proptest-regressions.

use grafika::text::outline::{fill_outline, OutlineFont};
use grafika::{Canvas, Rgba8};
use proptest::prelude::*;

const GO: &[u8] = include_bytes!("../src/text/fonts/Go-Regular.ttf");

fn exercise(data: Vec<u8>) {
    let Ok(font) = OutlineFont::from_bytes(data) else {
        return;
    };
    let mut canvas = Canvas::new(64, 64).unwrap();
    for c in ['a', 'A', 'g', '&', '\u{fffd}'] {
        if let Ok(g) = font.glyph(c, 40.0, 0.2) {
            // Garbage coordinates may be refused by the fill (out of range); never a panic.
            let _ = fill_outline(&mut canvas, &g.translated(8.0, 16.0), Rgba8::WHITE, true);
        }
    }
    let _ = font.vertical_metrics(40.0);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn random_bytes(data in prop::collection::vec(any::<u8>(), 0..2048)) {
        exercise(data);
    }

    #[test]
    fn truncated_default_font(len in 0usize..GO.len()) {
        exercise(GO[..len].to_vec());
    }

    #[test]
    fn default_font_with_bytes_overwritten(
        edits in prop::collection::vec((0usize..GO.len(), any::<u8>()), 1..64)
    ) {
        let mut data = GO.to_vec();
        for (at, v) in edits {
            data[at] = v;
        }
        exercise(data);
    }
}
