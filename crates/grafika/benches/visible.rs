//! The visible-surface algorithms against polygon count and picture size (issue 13): each
//! algorithm's `visible::visibility` (its preliminaries included, the shading pass left out) on
//! `scene::random::triangles` scenes — 100 to 100,000 triangles at 320×240, and 10,000
//! triangles at 160×120 to 1280×960 — and the z-buffer's path against drawing the same screen
//! triangles through the GL layer (`gl::Context`, flat colours, GL_LESS).
//!
//! `cargo bench -p grafika --bench visible`; the numbers and what the course predicts are in
//! benches/README.md.

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use grafika::gl::{self, Context};
use grafika::scene::random;
use grafika::visible::{self, screen, Algorithm, Stats};

fn by_count(c: &mut Criterion) {
    let mut g = c.benchmark_group("visible/polygons");
    g.sample_size(10).measurement_time(Duration::from_secs(2));
    for n in [100usize, 1_000, 10_000, 100_000] {
        let scene = random::triangles(n, 64, 1, 320, 240);
        let surfaces = scene.surfaces();
        g.throughput(Throughput::Elements(n as u64));
        for a in Algorithm::ALL {
            g.bench_with_input(BenchmarkId::new(a.name(), n), &n, |b, _| {
                b.iter(|| {
                    let mut stats = Stats::default();
                    black_box(visible::visibility(
                        &scene, &surfaces, a, 320, 240, &mut stats,
                    ))
                })
            });
        }
    }
    g.finish();
}

fn by_size(c: &mut Criterion) {
    let mut g = c.benchmark_group("visible/size");
    g.sample_size(10).measurement_time(Duration::from_secs(2));
    for (w, h) in [(160u32, 120u32), (640, 480), (1280, 960)] {
        let scene = random::triangles(10_000, 64, 1, w, h);
        let surfaces = scene.surfaces();
        g.throughput(Throughput::Elements(u64::from(w) * u64::from(h)));
        for a in Algorithm::ALL {
            g.bench_with_input(
                BenchmarkId::new(a.name(), format!("{w}x{h}")),
                &w,
                |b, _| {
                    b.iter(|| {
                        let mut stats = Stats::default();
                        black_box(visible::visibility(&scene, &surfaces, a, w, h, &mut stats))
                    })
                },
            );
        }
    }
    g.finish();
}

/// The z-buffer's own path (item colours into the pipeline) against the GL layer drawing the
/// same screen triangles.
fn z_buffer_against_gl(c: &mut Criterion) {
    let (w, h) = (640u32, 480u32);
    let scene = random::triangles(100_000, 64, 1, w, h);
    let view = scene.camera.view(w, h);
    let facets = grafika::scene::tessellate::facets(&scene.surfaces(), &view);
    let (polygons, depth_map) = screen::project(&facets, &view, &mut Stats::default());
    let mut g = c.benchmark_group("visible/z-buffer-vs-gl");
    g.sample_size(10).measurement_time(Duration::from_secs(3));
    g.throughput(Throughput::Elements(polygons.len() as u64));
    g.bench_function("visible::z_buffer", |b| {
        b.iter(|| {
            let mut stats = Stats::default();
            black_box(
                visible::z_buffer::visibility(
                    &polygons,
                    depth_map,
                    w,
                    h,
                    &mut stats,
                    visible::NO_PROGRESS,
                )
                .unwrap(),
            )
        })
    });
    let mut ctx = Context::new(w, h).unwrap();
    g.bench_function("gl::Context", |b| {
        b.iter(|| {
            ctx.clear_depth(0.0);
            ctx.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
            ctx.matrix_mode(gl::PROJECTION);
            ctx.load_identity();
            ctx.ortho(0.0, f64::from(w), f64::from(h), 0.0, 0.0, -1.0);
            ctx.matrix_mode(gl::MODELVIEW);
            ctx.load_identity();
            ctx.enable(gl::DEPTH_TEST);
            ctx.depth_func(gl::GREATER);
            ctx.shade_model(gl::FLAT);
            ctx.begin(gl::TRIANGLES);
            for (k, p) in polygons.iter().enumerate() {
                let [r, gr, bl, a] = ((k + 1) as u32).to_be_bytes().map(|v| f32::from(v) / 255.0);
                ctx.color4(r, gr, bl, a);
                for t in 1..p.points.len() - 1 {
                    for q in [p.points[0], p.points[t], p.points[t + 1]] {
                        ctx.vertex3(q.x, q.y, depth_map.buffer(q.z));
                    }
                }
            }
            ctx.end();
            black_box(ctx.picture().pixels()[0])
        })
    });
    g.finish();
}

criterion_group!(benches, by_count, by_size, z_buffer_against_gl);
criterion_main!(benches);
