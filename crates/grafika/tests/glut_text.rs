//! The GLUT fonts answer what freeglut answers: glutBitmapHeight, glutBitmapWidth for every
//! code 1–255, glutBitmapLength for strings with and without newlines, and the stroke fonts'
//! glutStrokeHeight, glutStrokeWidth[f] for codes 0–127 and glutStrokeLength[f], against
//! `tests/data/glut_font_metrics.txt` (printed by freeglut: tests/data/make_glut_metrics.sh).

use grafika::gl::Context;
use grafika::text::{GlutBitmapFont, GlutStrokeFont};

#[test]
fn bitmap_metrics_equal_freeglut_s() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../tests/data/glut_font_metrics.txt"
    );
    let text = std::fs::read_to_string(path).unwrap();
    let c = Context::new(4, 4).unwrap();
    let mut font = None;
    let mut stroke = None;
    let (mut widths, mut lengths, mut swidths, mut slengths) = (0, 0, 0, 0);
    let close = |a: f32, b: &str| (a - b.parse::<f32>().unwrap()).abs() <= 5e-4;
    for line in text.lines() {
        let mut f = line.splitn(3, ' ');
        match (f.next(), f.next(), f.next()) {
            (Some("font"), Some(name), Some(rest)) => {
                let found = GlutBitmapFont::ALL
                    .into_iter()
                    .find(|g| g.glut_name() == name)
                    .unwrap_or_else(|| panic!("no font {name}"));
                let height: i32 = rest.strip_prefix("height ").unwrap().parse().unwrap();
                assert_eq!(c.glut_bitmap_height(found), height, "{name}");
                font = Some(found);
            }
            (Some("width"), Some(code), Some(w)) => {
                let font = font.unwrap();
                let (code, w): (i32, i32) = (code.parse().unwrap(), w.parse().unwrap());
                assert_eq!(c.glut_bitmap_width(font, code), w, "{font:?} {code}");
                widths += 1;
            }
            (Some("length"), Some(n), rest) => {
                let s = rest.unwrap_or("").replace("\\n", "\n");
                let n: i32 = n.parse().unwrap();
                assert_eq!(
                    c.glut_bitmap_length(font.unwrap(), s.as_bytes()),
                    n,
                    "{s:?}"
                );
                lengths += 1;
            }
            (Some("stroke"), Some(name), Some(rest)) => {
                let found = GlutStrokeFont::ALL
                    .into_iter()
                    .find(|g| g.glut_name() == name)
                    .unwrap_or_else(|| panic!("no font {name}"));
                let height = rest.strip_prefix("height ").unwrap();
                assert!(close(c.glut_stroke_height(found), height), "{name}");
                stroke = Some(found);
            }
            (Some("swidth"), Some(code), Some(rest)) => {
                let font = stroke.unwrap();
                let code: i32 = code.parse().unwrap();
                let (w, wf) = rest.split_once(' ').unwrap();
                assert_eq!(c.glut_stroke_width(font, code), w.parse::<i32>().unwrap());
                assert!(
                    close(c.glut_stroke_widthf(font, code), wf),
                    "{font:?} {code}"
                );
                swidths += 1;
            }
            (Some("slength"), Some(n), Some(rest)) => {
                let font = stroke.unwrap();
                let (lf, s) = rest.split_once(' ').unwrap_or((rest, ""));
                let s = s.replace("\\n", "\n");
                assert_eq!(
                    c.glut_stroke_length(font, s.as_bytes()),
                    n.parse::<i32>().unwrap()
                );
                let got = c.glut_stroke_lengthf(font, s.as_bytes());
                assert!(
                    (got - lf.parse::<f32>().unwrap()).abs() <= 2e-3,
                    "{s:?}: {got} {lf}"
                );
                slengths += 1;
            }
            _ => panic!("unexpected line {line:?}"),
        }
    }
    assert_eq!((widths, lengths), (7 * 255, 7 * 5));
    assert_eq!((swidths, slengths), (2 * 128, 2 * 5));
    // Outside 1–255 freeglut answers 0.
    assert_eq!(c.glut_bitmap_width(GlutBitmapFont::Fixed9By15, 0), 0);
    assert_eq!(c.glut_bitmap_width(GlutBitmapFont::Fixed9By15, 256), 0);
    assert_eq!(c.glut_bitmap_width(GlutBitmapFont::Fixed9By15, -3), 0);
}
