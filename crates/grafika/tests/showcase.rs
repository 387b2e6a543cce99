//! Every showcase plate renders, deterministically, into a picture that is not blank.

use std::collections::HashMap;

use grafika::showcase::{write_showcase, PLATES};

#[test]
fn every_plate_renders_deterministically_and_is_not_blank() {
    assert!(PLATES.len() >= 8);
    for plate in PLATES {
        let a = (plate.render)().unwrap_or_else(|e| panic!("{}: {e}", plate.name));
        let b = (plate.render)().unwrap();
        assert_eq!(a, b, "{} is not deterministic", plate.name);
        // Not blank: at least 0.2% of the pixels differ from the most common colour.
        let mut counts: HashMap<_, usize> = HashMap::new();
        for c in a.pixels() {
            *counts.entry(c).or_default() += 1;
        }
        let most = counts.values().max().copied().unwrap_or(0);
        assert!(
            (a.pixels().len() - most) * 500 >= a.pixels().len(),
            "{} is nearly blank",
            plate.name
        );
        assert!(a.width() >= 100 && a.height() >= 100, "{}", plate.name);
        assert!(!plate.caption.is_empty() && !plate.chapter.is_empty());
    }
}

#[test]
fn the_gallery_lists_every_plate() {
    let dir = std::env::temp_dir().join(format!("grafika-showcase-{}", std::process::id()));
    let written = write_showcase(&dir).unwrap();
    let exercises = grafika::exercises::EXERCISES;
    assert_eq!(written.len(), PLATES.len() + exercises.len() + 1);
    let index = std::fs::read_to_string(dir.join("index.html")).unwrap();
    for plate in PLATES {
        let png = grafika::Canvas::read_png(dir.join(format!("{}.png", plate.name))).unwrap();
        assert_eq!(
            png,
            (plate.render)().unwrap(),
            "{} PNG round trip",
            plate.name
        );
        assert!(index.contains(&format!("id=\"{}\"", plate.name)));
    }
    // Each course exercise is a plate too, opaque as its window shows it.
    for ex in exercises {
        let name = format!("gl-{}", ex.name.replace('_', "-"));
        let png = grafika::Canvas::read_png(dir.join(format!("{name}.png"))).unwrap();
        let drawn = grafika::exercises::render(ex).unwrap();
        assert_eq!(png, drawn, "{name} PNG round trip");
        assert!(
            png.pixels().iter().all(|p| p.a == 255),
            "{name} is not opaque"
        );
        assert!(
            png.pixels().iter().any(|p| *p != png.pixels()[0]),
            "{name} is blank"
        );
        assert!(index.contains(&format!("id=\"{name}\"")));
        assert!(!ex.caption.is_empty() && !ex.title.is_empty());
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
