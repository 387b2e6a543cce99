//! Polygon fill throughput against tiny-skia's non-antialiased fill of the same paths, in one
//! run: filled pixels per second (criterion's "elements"). Both fill a 1024×1024 canvas with
//! the even-odd rule and a solid colour; the shapes are stars, a many-sided convex polygon,
//! and a set of small triangles, each scaled to cover a good part of the canvas.

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use grafika::canvas::{Canvas, Solid};
use grafika::raster::fill::{self, EdgeTable, FillRule};
use grafika::Rgba8;

const SIZE: u32 = 1024;

/// A polygon: its contours.
type Contours = Vec<Vec<(f64, f64)>>;

fn shapes() -> Vec<(&'static str, Contours)> {
    let star = |n: usize, r_in: f64, r_out: f64| -> Vec<(f64, f64)> {
        (0..2 * n)
            .map(|k| {
                let t = std::f64::consts::PI * k as f64 / n as f64;
                let r = if k % 2 == 0 { r_out } else { r_in };
                (512.0 + r * t.cos(), 512.0 + r * t.sin())
            })
            .collect()
    };
    let polygon: Vec<(f64, f64)> = (0..200)
        .map(|k| {
            let t = std::f64::consts::TAU * k as f64 / 200.0;
            (512.0 + 480.0 * t.cos(), 512.0 + 430.0 * t.sin())
        })
        .collect();
    let mut triangles = Vec::new();
    for i in 0..32 {
        for j in 0..32 {
            let (x, y) = (f64::from(i) * 32.0 + 0.3, f64::from(j) * 32.0 + 0.7);
            triangles.push(vec![(x, y), (x + 30.5, y + 3.2), (x + 9.1, y + 29.4)]);
        }
    }
    vec![
        ("star-5", vec![star(5, 200.0, 500.0)]),
        ("star-50", vec![star(50, 300.0, 500.0)]),
        ("ellipse-200", vec![polygon]),
        ("triangles-1024", triangles),
    ]
}

fn tiny_skia_path(contours: &[Vec<(f64, f64)>]) -> tiny_skia::Path {
    let mut pb = tiny_skia::PathBuilder::new();
    for c in contours {
        pb.move_to(c[0].0 as f32, c[0].1 as f32);
        for p in &c[1..] {
            pb.line_to(p.0 as f32, p.1 as f32);
        }
        pb.close();
    }
    pb.finish().expect("a valid path")
}

fn bench_fill(c: &mut Criterion) {
    for (name, contours) in shapes() {
        let mut group = c.benchmark_group(format!("fill/{name}"));
        let et = EdgeTable::new(&contours, FillRule::EvenOdd).unwrap();
        let pixels = fill::pixels_of(et.spans()).count() as u64;
        group.throughput(Throughput::Elements(pixels));
        let mut canvas = Canvas::new(SIZE, SIZE).unwrap();
        let paint = Solid(Rgba8::rgb(200, 60, 30));
        group.bench_function("grafika", |b| {
            b.iter(|| {
                let et = EdgeTable::new(&contours, FillRule::EvenOdd).unwrap();
                let rect = canvas.rect();
                et.fill_into(rect, &mut canvas.painter(paint));
            })
        });
        let mut pixmap = tiny_skia::Pixmap::new(SIZE, SIZE).unwrap();
        let path = tiny_skia_path(&contours);
        let mut sk_paint = tiny_skia::Paint::default();
        sk_paint.set_color_rgba8(200, 60, 30, 255);
        sk_paint.anti_alias = false;
        group.bench_function("tiny-skia", |b| {
            b.iter(|| {
                pixmap.fill_path(
                    &path,
                    &sk_paint,
                    tiny_skia::FillRule::EvenOdd,
                    tiny_skia::Transform::identity(),
                    None,
                );
            })
        });
        group.finish();
    }
}

criterion_group!(benches, bench_fill);
criterion_main!(benches);
