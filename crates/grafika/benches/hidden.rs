//! The hidden-line algorithms (issue 15) on `scene::examples::boxes` with about 1,000 and
//! 10,000 edges (103 and 1,032 solids), 800 × 600, and the horizon-line plot of a 100 × 100 and a
//! 400 × 400 grid.
//!
//! `cargo bench -p grafika --bench hidden`; the numbers are in benches/README.md.

use std::time::Duration;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use grafika::hidden::{lines, Algorithm};
use grafika::plot::{plot, Spec};
use grafika::scene::examples;

fn hidden(c: &mut Criterion) {
    let mut g = c.benchmark_group("hidden");
    g.sample_size(10).measurement_time(Duration::from_secs(5));
    for solids in [103, 1032] {
        let scene = examples::boxes(solids);
        let edges = lines(&scene, Algorithm::Haloed, 800, 600, 0.0)
            .unwrap()
            .model
            .edges
            .len();
        for a in Algorithm::ALL {
            g.bench_with_input(BenchmarkId::new(a.name(), edges), &scene, |b, scene| {
                b.iter(|| lines(scene, a, 800, 600, 4.0).unwrap())
            });
        }
    }
    g.finish();
}

fn horizon(c: &mut Criterion) {
    let mut g = c.benchmark_group("plot");
    g.sample_size(10).measurement_time(Duration::from_secs(5));
    for n in [100usize, 400] {
        let spec = Spec {
            grid: (n, n),
            ..Spec::default()
        };
        g.bench_with_input(BenchmarkId::new("both", n), &spec, |b, spec| {
            b.iter(|| plot(|x, z| x.sin() * z.cos(), spec).unwrap())
        });
    }
    g.finish();
}

criterion_group!(benches, hidden, horizon);
criterion_main!(benches);
