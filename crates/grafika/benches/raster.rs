//! Scan-conversion throughput on a 1024×1024 canvas, in pixels per second (criterion's
//! "elements"): lines in every direction, circles and ellipses of many sizes, each drawn into
//! the canvas through the solid paint, and the bare iterators without a canvas.

use criterion::{criterion_group, criterion_main, BatchSize, Criterion, Throughput};
use grafika::canvas::{Canvas, Pixel, Solid};
use grafika::raster::{circle, ellipse, line};
use grafika::Rgba8;
use std::hint::black_box;

const SIZE: u32 = 1024;

/// A fan of 256 lines through the canvas centre in all directions, each ~1000 pixels long.
fn lines() -> Vec<(Pixel, Pixel)> {
    (0..256)
        .map(|k| {
            let t = std::f64::consts::TAU * f64::from(k) / 256.0;
            let (c, s) = (t.cos() * 500.0, t.sin() * 500.0);
            (
                Pixel::new((512.0 - c) as i32, (512.0 - s) as i32),
                Pixel::new((512.0 + c) as i32, (512.0 + s) as i32),
            )
        })
        .collect()
}

fn bench_lines(c: &mut Criterion) {
    let lines = lines();
    let pixels: u64 = lines
        .iter()
        .map(|&(a, b)| line::Midpoint::new(a, b).count() as u64)
        .sum();
    let mut group = c.benchmark_group("lines");
    group.throughput(Throughput::Elements(pixels));
    let mut canvas = Canvas::new(SIZE, SIZE).unwrap();
    let paint = Solid(Rgba8::WHITE);
    group.bench_function("midpoint/canvas", |b| {
        b.iter(|| {
            for &(p, q) in &lines {
                canvas.plot_all(line::Midpoint::new(p, q), &paint);
            }
        })
    });
    group.bench_function("midpoint/clipped-canvas", |b| {
        let rect = canvas.rect();
        b.iter(|| {
            for &(p, q) in &lines {
                canvas.plot_all(line::Midpoint::clipped(p, q, rect), &paint);
            }
        })
    });
    group.bench_function("dda/canvas", |b| {
        b.iter(|| {
            for &(p, q) in &lines {
                canvas.plot_all(line::Dda::new(p, q), &paint);
            }
        })
    });
    group.bench_function("midpoint/iterator", |b| {
        b.iter(|| {
            lines
                .iter()
                .map(|&(p, q)| line::Midpoint::new(p, q).fold(0i64, |s, p| s + i64::from(p.x)))
                .sum::<i64>()
        })
    });
    group.finish();
}

fn bench_circles(c: &mut Criterion) {
    let radii: Vec<i64> = (1..=100).map(|k| k * 5).collect();
    let mut group = c.benchmark_group("circles");
    let pixels: u64 = radii
        .iter()
        .map(|&r| {
            circle::circle(circle::Algorithm::Midpoint, (512, 512), r)
                .unwrap()
                .count() as u64
        })
        .sum();
    group.throughput(Throughput::Elements(pixels));
    let paint = Solid(Rgba8::WHITE);
    for alg in circle::Algorithm::ALL {
        group.bench_function(format!("{}/canvas", alg.name()), |b| {
            b.iter_batched_ref(
                || Canvas::new(SIZE, SIZE).unwrap(),
                |canvas| {
                    for &r in &radii {
                        canvas.plot_all(circle::circle(alg, (512, 512), r).unwrap(), &paint);
                    }
                },
                BatchSize::LargeInput,
            )
        });
    }
    group.bench_function("midpoint/clipped-canvas", |b| {
        let mut canvas = Canvas::new(SIZE, SIZE).unwrap();
        let rect = canvas.rect();
        b.iter(|| {
            for &r in &radii {
                canvas.plot_all(
                    circle::clipped(circle::Algorithm::Midpoint, (512, 512), r, rect).unwrap(),
                    &paint,
                );
            }
        })
    });
    group.finish();
}

fn bench_ellipses(c: &mut Criterion) {
    let axes: Vec<(i64, i64)> = (1..=100).map(|k| (k * 5, (k * 37) % 500 + 1)).collect();
    let mut group = c.benchmark_group("ellipses");
    let pixels: u64 = axes
        .iter()
        .map(|&(a, b)| ellipse::ellipse((512, 512), a, b).unwrap().count() as u64)
        .sum();
    group.throughput(Throughput::Elements(pixels));
    let paint = Solid(Rgba8::WHITE);
    let mut canvas = Canvas::new(SIZE, SIZE).unwrap();
    group.bench_function("midpoint/canvas", |b| {
        b.iter(|| {
            for &(a, e) in &axes {
                canvas.plot_all(ellipse::ellipse((512, 512), a, e).unwrap(), &paint);
            }
        })
    });
    group.bench_function("midpoint/clipped-canvas", |b| {
        let rect = canvas.rect();
        b.iter(|| {
            for &(a, e) in &axes {
                black_box(&mut canvas)
                    .plot_all(ellipse::clipped((512, 512), a, e, rect).unwrap(), &paint);
            }
        })
    });
    group.finish();
}

criterion_group!(benches, bench_lines, bench_circles, bench_ellipses);
criterion_main!(benches);
