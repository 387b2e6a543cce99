//! Texture uploads through the GL layer (issue 18's piglit streaming-texture-leak uploads 5000
//! 1024 × 1024 textures): glTexImage2D of a 1024 × 1024 image as RGBA bytes, RGB bytes and RGBA
//! floats (the byte path and the general one).
//!
//! `cargo bench -p grafika --bench texture`; the numbers are in benches/README.md.

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use grafika::gl::{consts as gl, Context};

const SIDE: i32 = 1024;

fn upload(c: &mut Criterion) {
    let mut g = c.benchmark_group("texture/upload");
    g.sample_size(10).measurement_time(Duration::from_secs(3));
    g.throughput(Throughput::Elements((SIDE * SIDE) as u64));
    let n = (SIDE * SIDE) as usize;
    let rgba: Vec<u8> = (0..4 * n).map(|i| (i % 251) as u8).collect();
    let rgb: Vec<u8> = (0..3 * n).map(|i| (i % 241) as u8).collect();
    let floats: Vec<u8> = (0..4 * n)
        .flat_map(|i| ((i % 251) as f32 / 250.0).to_ne_bytes())
        .collect();
    let cases: [(&str, u32, u32, &[u8]); 3] = [
        ("rgba_bytes", gl::RGBA, gl::UNSIGNED_BYTE, &rgba),
        ("rgb_bytes", gl::RGB, gl::UNSIGNED_BYTE, &rgb),
        ("rgba_floats", gl::RGBA, gl::FLOAT, &floats),
    ];
    for (name, format, kind, data) in cases {
        let mut ctx = Context::new(16, 16).unwrap();
        ctx.pixel_store(gl::UNPACK_ALIGNMENT, 1);
        g.bench_with_input(BenchmarkId::new(name, SIDE), &SIDE, |b, _| {
            b.iter(|| {
                ctx.tex_image_2d(
                    gl::TEXTURE_2D,
                    0,
                    gl::RGBA8 as i32,
                    SIDE,
                    SIDE,
                    0,
                    format,
                    kind,
                    Some(data),
                );
                black_box(ctx.get_error())
            })
        });
    }
    g.finish();
}

criterion_group!(benches, upload);
criterion_main!(benches);
