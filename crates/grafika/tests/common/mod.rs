//! Helpers shared by the reference-image tests.

use std::path::PathBuf;

/// A folder of reference images under the repository's tests/images/.
pub fn images(area: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../tests/images")
        .join(area)
}

/// The tolerance in `<name>.toml` beside the image: (max_channel_diff, max_bad_pixels).
pub fn tolerance(area: &str, name: &str) -> (u8, usize) {
    let text = std::fs::read_to_string(images(area).join(format!("{name}.toml")))
        .expect("the sidecar .toml");
    let value = |key: &str| -> usize {
        text.lines()
            .find_map(|l| {
                l.trim()
                    .strip_prefix(key)?
                    .trim()
                    .strip_prefix('=')?
                    .trim()
                    .parse()
                    .ok()
            })
            .unwrap_or_else(|| panic!("{name}.toml: no {key}"))
    };
    (value("max_channel_diff") as u8, value("max_bad_pixels"))
}

/// Checks `ours` against Mesa's `tests/images/<area>/<name>.png` within its .toml tolerance:
/// at most max_bad_pixels pixels may differ by more than max_channel_diff in a channel. On
/// failure it leaves `target/<area>-<name>-grafika.png` and `-diff.png` (red: darker in
/// grafika's picture, blue: darker in Mesa's, grey: agreeing ink).
#[allow(dead_code)] // not every test file compares pictures
pub fn compare(area: &str, name: &str, ours: &grafika::Canvas) {
    use grafika::{Canvas, Rgba8};
    // GRAFIKA_TEST_DUMP=DIR keeps every picture compared, to check a change leaves them
    // byte-identical (compare two runs' folders with `cmp`).
    if let Some(dir) = std::env::var_os("GRAFIKA_TEST_DUMP") {
        let dir = PathBuf::from(dir);
        std::fs::create_dir_all(&dir).unwrap();
        ours.write_png(dir.join(format!("{area}-{name}.png")))
            .unwrap();
    }
    let mesa = Canvas::read_png(images(area).join(format!("{name}.png"))).unwrap();
    assert_eq!((ours.width(), ours.height()), (mesa.width(), mesa.height()));
    let (max_diff, max_bad) = tolerance(area, name);
    let (mut bad, mut worst) = (0, 0u8);
    let mut diff = Canvas::filled(ours.width(), ours.height(), Rgba8::WHITE).unwrap();
    for y in 0..ours.height() as i32 {
        for x in 0..ours.width() as i32 {
            let (a, b) = (ours.get(x, y).unwrap(), mesa.get(x, y).unwrap());
            let d =
                a.r.abs_diff(b.r)
                    .max(a.g.abs_diff(b.g))
                    .max(a.b.abs_diff(b.b));
            worst = worst.max(d);
            let sum = |c: Rgba8| u32::from(c.r) + u32::from(c.g) + u32::from(c.b);
            if d > max_diff {
                bad += 1;
                diff.set(
                    x,
                    y,
                    if sum(a) < sum(b) {
                        Rgba8::RED
                    } else {
                        Rgba8::BLUE
                    },
                );
            } else if sum(a) < 384 {
                diff.set(x, y, Rgba8::rgb(200, 200, 200));
            }
        }
    }
    eprintln!("{area}/{name}: worst {worst}, {bad} pixels beyond {max_diff}");
    if bad > max_bad {
        let out = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join(format!("../../target/{area}-{name}-diff.png"));
        diff.write_png(&out).unwrap();
        ours.write_png(out.with_file_name(format!("{area}-{name}-grafika.png")))
            .unwrap();
        panic!(
            "{area}/{name}: {bad} pixels differ by more than {max_diff} from Mesa's (at most \
             {max_bad}); worst {worst}; see {}",
            out.display()
        );
    }
}

/// Values a program printed (feedback buffers one primitive a line, pixel maps, as
/// tests/c/gl_transfer.c prints them) match Mesa's: the same lines with the same words (split
/// at spaces and slashes), every
/// number within 0.002 or 10⁻⁷ of its size (they are printed with three decimals, or as 32-bit
/// integers; Mesa computes in single precision, grafika in double). Mesa's gallium
/// drivers report every line segment as GL_LINE_TOKEN; grafika reports GL_LINE_RESET_TOKEN
/// where the stipple restarts, as the specification says (§5.3), so "line-reset" reads as
/// "line".
#[allow(dead_code)] // not every test file has feedback text
pub fn compare_printed(ours: &str, mesa: &str) {
    let (a, b): (Vec<&str>, Vec<&str>) = (ours.lines().collect(), mesa.lines().collect());
    assert_eq!(a.len(), b.len(), "ours:\n{ours}\nMesa:\n{mesa}");
    for (x, y) in a.iter().zip(&b) {
        let words = |l: &str| -> Vec<String> {
            l.split(|c: char| c.is_whitespace() || c == '/')
                .filter(|w| !w.is_empty())
                .map(|w| if w == "line-reset" { "line" } else { w }.to_string())
                .collect()
        };
        let (wx, wy) = (words(x), words(y));
        assert_eq!(wx.len(), wy.len(), "{x}\nagainst Mesa's\n{y}");
        for (p, q) in wx.iter().zip(&wy) {
            match (p.parse::<f64>(), q.parse::<f64>()) {
                (Ok(u), Ok(v)) => assert!(
                    (u - v).abs() <= 0.002f64.max(v.abs() * 1e-7),
                    "{x}\nagainst Mesa's\n{y}"
                ),
                _ => assert_eq!(p, q, "{x}\nagainst Mesa's\n{y}"),
            }
        }
    }
}

/// Selection hit records printed one per line ("N names, z LO..HI: names", as
/// tests/c/gl_programs.c prints them) match Mesa's: the same records line for line, names and counts exactly, the scaled depths within 512 of
/// 2³² − 1 (a depth of 1.2 × 10⁻⁷: Mesa computes window depths in single precision, grafika in
/// double, and both round to the same 24-bit depth buffer value; one unit of that is 256).
#[allow(dead_code)] // not every test file has selection records
pub fn compare_hit_records(ours: &str, mesa: &str) {
    let (a, b): (Vec<&str>, Vec<&str>) = (ours.lines().collect(), mesa.lines().collect());
    assert_eq!(a.len(), b.len(), "ours:\n{ours}\nMesa:\n{mesa}");
    for (x, y) in a.iter().zip(&b) {
        let split = |l: &str| -> (String, Vec<u64>) {
            match l.split_once(" z ") {
                Some((head, rest)) => {
                    let (range, names) = rest.split_once(':').expect("z lo..hi:");
                    let z = range.split("..").map(|v| v.parse().unwrap()).collect();
                    (format!("{head}:{names}"), z)
                }
                None => (l.to_string(), Vec::new()),
            }
        };
        let ((hx, zx), (hy, zy)) = (split(x), split(y));
        assert_eq!(hx, hy, "ours:\n{ours}\nMesa:\n{mesa}");
        for (p, q) in zx.iter().zip(&zy) {
            assert!(p.abs_diff(*q) <= 512, "{x} against Mesa's {y}");
        }
    }
}
