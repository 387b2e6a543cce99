//! The colour models against vectors computed independently by Python's `colorsys` (HSV, HLS)
//! and the slides' formulas (CMY, CMYK): `tests/data/colorsys_vectors.py` writes them.

use grafika::color::{Cmy, Cmyk, Hls, Hsv, Rgb};

const VECTORS: &str = include_str!("data/colorsys_vectors.txt");
const EPS: f64 = 1e-12;

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= EPS
}

/// Hues compare modulo 360°.
fn close_hue(a: f64, b: f64) -> bool {
    let d = (a - b).rem_euclid(360.0);
    d <= EPS || 360.0 - d <= EPS
}

fn numbers(fields: &[&str]) -> Vec<f64> {
    fields.iter().filter_map(|f| f.parse().ok()).collect()
}

#[test]
fn conversions_match_colorsys() {
    let mut counts = [0usize; 3];
    for line in VECTORS.lines() {
        let fields: Vec<&str> = line.split_whitespace().collect();
        let n = numbers(&fields);
        match fields[0] {
            "rgb" => {
                counts[0] += 1;
                let rgb = Rgb::new(n[0], n[1], n[2]);
                let hsv = Hsv::from(rgb);
                assert!(
                    close_hue(hsv.h, n[3]) && close(hsv.s, n[4]) && close(hsv.v, n[5]),
                    "{line}: {hsv:?}"
                );
                let hls = Hls::from(rgb);
                assert!(
                    close_hue(hls.h, n[6]) && close(hls.l, n[7]) && close(hls.s, n[8]),
                    "{line}: {hls:?}"
                );
                let cmyk = Cmyk::from(rgb);
                assert!(
                    close(cmyk.c, n[9])
                        && close(cmyk.m, n[10])
                        && close(cmyk.y, n[11])
                        && close(cmyk.k, n[12]),
                    "{line}: {cmyk:?}"
                );
                let cmy = Cmy::from(rgb);
                assert!(
                    close(cmy.c, 1.0 - n[0])
                        && close(cmy.m, 1.0 - n[1])
                        && close(cmy.y, 1.0 - n[2])
                );
                // Back to RGB from every model.
                for back in [
                    Rgb::from(hsv),
                    Rgb::from(hls),
                    Rgb::from(cmyk),
                    Rgb::from(cmy),
                ] {
                    assert!(
                        close(back.r, n[0]) && close(back.g, n[1]) && close(back.b, n[2]),
                        "{line}: {back:?}"
                    );
                }
            }
            "hsv" => {
                counts[1] += 1;
                let rgb = Rgb::from(Hsv {
                    h: n[0],
                    s: n[1],
                    v: n[2],
                });
                assert!(
                    close(rgb.r, n[3]) && close(rgb.g, n[4]) && close(rgb.b, n[5]),
                    "{line}: {rgb:?}"
                );
            }
            "hls" => {
                counts[2] += 1;
                let rgb = Rgb::from(Hls {
                    h: n[0],
                    l: n[1],
                    s: n[2],
                });
                assert!(
                    close(rgb.r, n[3]) && close(rgb.g, n[4]) && close(rgb.b, n[5]),
                    "{line}: {rgb:?}"
                );
            }
            other => panic!("unknown vector kind {other}"),
        }
    }
    assert!(counts.iter().all(|&c| c >= 300), "{counts:?}");
}

#[test]
fn cmyk_takes_the_black_out() {
    // Slide 445 worked through: K = min(C, M, Y), then each reduced by K; one of C, M, Y is 0.
    for line in VECTORS.lines().filter(|l| l.starts_with("rgb")) {
        let n = numbers(&line.split_whitespace().collect::<Vec<_>>());
        let k = Cmyk::from(Rgb::new(n[0], n[1], n[2]));
        assert!(
            k.c.min(k.m).min(k.y) == 0.0 && (0.0..=1.0).contains(&k.k),
            "{line}"
        );
    }
}
