//! The ray tracer (issue 14) on the scenes of `scene::examples`: Whitted's scene at 400×300,
//! depth 5; 1024 reflective spheres at 512×384; the 1,000,000-triangle terrain at 512×384 —
//! each traced on one thread and on two — and the hierarchy's build over the terrain's
//! million triangles. (benches/compare-povray.sh and compare-embree.sh time the full-size
//! pictures against POV-Ray and Embree.)
//!
//! `cargo bench -p grafika --bench trace`; the numbers are in benches/README.md.

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use grafika::scene::{examples, Scene};
use grafika::trace::{self, Accel, Options};
use grafika::visible::NO_PROGRESS;

fn scenes() -> Vec<(&'static str, Scene, u32, u32)> {
    vec![
        ("whitted", examples::whitted(), 400, 300),
        ("sphere-field", examples::sphere_field(1024), 512, 384),
        ("terrain", examples::terrain(1_000_000), 512, 384),
    ]
}

fn render(c: &mut Criterion) {
    let mut g = c.benchmark_group("trace/render");
    g.sample_size(10).measurement_time(Duration::from_secs(4));
    for (name, scene, w, h) in scenes() {
        // The terrain's hierarchy is built outside the loop: trace::Tracer alone.
        let tracer = trace::Tracer::new(&scene);
        let view = scene.camera.view(w, h);
        for threads in [1usize, 2] {
            g.bench_with_input(BenchmarkId::new(name, threads), &threads, |b, &threads| {
                b.iter(|| {
                    let mut counts = trace::RayCounts::default();
                    if threads == 1 {
                        for j in 0..h {
                            for i in 0..w {
                                black_box(tracer.pixel(&view, i, j, 1, &mut counts));
                            }
                        }
                    } else {
                        let rows: Vec<u32> = (0..h).collect();
                        std::thread::scope(|s| {
                            for part in rows.chunks(h as usize / threads + 1) {
                                let tracer = &tracer;
                                s.spawn(move || {
                                    let mut counts = trace::RayCounts::default();
                                    for &j in part {
                                        for i in 0..w {
                                            black_box(tracer.pixel(&view, i, j, 1, &mut counts));
                                        }
                                    }
                                });
                            }
                        });
                    }
                    counts
                })
            });
        }
    }
    g.finish();
}

fn whole(c: &mut Criterion) {
    let mut g = c.benchmark_group("trace/whole");
    g.sample_size(10).measurement_time(Duration::from_secs(4));
    let scene = examples::whitted();
    g.bench_function("whitted-800x600", |b| {
        b.iter(|| {
            black_box(trace::render(
                &scene,
                800,
                600,
                &Options::default(),
                NO_PROGRESS,
            ))
        })
    });
    g.finish();
}

fn build(c: &mut Criterion) {
    let mut g = c.benchmark_group("trace/build");
    g.sample_size(10).measurement_time(Duration::from_secs(10));
    let scene = examples::terrain(1_000_000);
    let surfaces = scene.surfaces();
    for parallel in [false, true] {
        let name = if parallel {
            "1M-triangles-2-threads"
        } else {
            "1M-triangles-1-thread"
        };
        g.bench_function(name, |b| {
            b.iter(|| black_box(Accel::build(&surfaces, parallel)))
        });
    }
    g.finish();
}

criterion_group!(benches, render, whole, build);
criterion_main!(benches);
