//! The shadow methods (issue 16) on 1,000 and 10,000 random triangles (`scene::random`) over a
//! ground plane with one point light, 320 × 240: the mask alone (`shadow::mask`), the visible
//! surfaces found beforehand by the z-buffer; and the ray-traced reference for comparison.
//!
//! `cargo bench -p grafika --bench shadow`; the numbers are in benches/README.md.

use std::time::Duration;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use grafika::math::vec3;
use grafika::scene::{Object, ObjectKind, PointLight, Scene};
use grafika::shadow::{self, Method, Options};
use grafika::visible::{self, Stats};

fn scene(n: usize) -> Scene {
    let mut s = grafika::scene::random::triangles(n, 16, 1, 320, 240);
    s.objects.push(Object {
        name: Some("ground".into()),
        kind: ObjectKind::Plane {
            point: vec3(0.0, -2.0, 0.0),
            normal: vec3(0.0, 1.0, 0.0),
            material: 0,
            checker: None,
        },
    });
    s.lights.push(PointLight {
        position: vec3(2.0, 6.0, 4.0),
        color: vec3(1.0, 1.0, 1.0),
    });
    s
}

fn shadows(c: &mut Criterion) {
    let mut g = c.benchmark_group("shadow");
    g.sample_size(10).measurement_time(Duration::from_secs(4));
    for n in [1000usize, 10_000] {
        let scene = scene(n);
        let surfaces = scene.surfaces();
        let vis = visible::visibility(
            &scene,
            &surfaces,
            visible::Algorithm::ZBuffer,
            320,
            240,
            &mut Stats::default(),
        )
        .unwrap();
        for method in [
            Method::Projected,
            Method::Scanline,
            Method::TwoPass,
            Method::Volumes,
            Method::Map,
        ] {
            g.bench_with_input(BenchmarkId::new(method.name(), n), &n, |b, _| {
                b.iter(|| {
                    let mut stats = Stats::default();
                    shadow::mask(
                        &scene,
                        &surfaces,
                        &vis,
                        method,
                        &Options::default(),
                        &mut stats,
                    )
                    .unwrap()
                })
            });
        }
        g.bench_with_input(BenchmarkId::new("rays", n), &n, |b, _| {
            b.iter(|| shadow::reference(&scene, &surfaces, &vis))
        });
    }
    g.finish();
}

criterion_group!(benches, shadows);
criterion_main!(benches);
