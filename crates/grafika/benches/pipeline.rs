//! The pipeline benchmark of issue 5, at 1024×768: (a) a lit, smooth-shaded, depth-tested
//! sphere of 200,000 triangles, (b) 200 large overlapping smooth triangles, (c) 100,000
//! one-pixel lines, (f) the triangles of (b) textured: a 256 × 256 mipmapped texture, trilinear
//! (LINEAR_MIPMAP_LINEAR), modulating the colours; (g) 20,000 long (400-pixel) lines, which
//! the parallel bands share (no C counterpart). The geometry of the others is the same as benches/c/pipeline.c's (same formulas, same
//! LCG), so benches/compare-mesa.sh can run both in one go. Prints the median of several frames
//! for 1 and 2 threads (or the thread counts in GRAFIKA_BENCH_THREADS, e.g. "1,2").

use std::time::Instant;

use grafika::light::{Light, LightModel, Material};
use grafika::math::{vec3, vec4};
use grafika::pipeline::{
    draw_with_threads, Compare, Face, Framebuffer, LightingState, Mode, NormalFix, Shading, State,
    TextureUnit, Vertex,
};
use grafika::texture::{Base, Dims, Filter, Image, Texture};
use grafika::view::gl;

const W: i32 = 1024;
const H: i32 = 768;

/// The C program's LCG: state = state · 6364136223846793005 + 1442695040888963407, top 53 bits.
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / 9007199254740992.0
    }
}

/// A UV sphere of radius 1 with `n` × `n` quads split into 2n² triangles (n = 316: 199,712).
fn sphere(n: usize) -> Vec<Vertex> {
    let p = |i: usize, j: usize| {
        let (t, f) = (
            std::f64::consts::PI * i as f64 / n as f64,
            std::f64::consts::TAU * j as f64 / n as f64,
        );
        let v = vec3(t.sin() * f.cos(), t.cos(), t.sin() * f.sin());
        Vertex::at(v.x, v.y, v.z)
            .with_normal(v)
            .with_color([0.8, 0.8, 0.8, 1.0])
    };
    let mut out = Vec::with_capacity(6 * n * n);
    for i in 0..n {
        for j in 0..n {
            let (a, b, c, d) = (p(i, j), p(i + 1, j), p(i + 1, j + 1), p(i, j + 1));
            out.extend([a, b, c, a, c, d]);
        }
    }
    out
}

/// A benchmark scene: id, name, state, mode, vertices, and what one frame counts (triangles,
/// fragments or lines).
type Scene = (&'static str, &'static str, State, Mode, Vec<Vertex>, f64);

fn scenes() -> Vec<Scene> {
    let mut out = Vec::new();
    // (a) The lit sphere.
    let mut st = State::new(W, H);
    st.projection = gl::perspective(45.0, f64::from(W) / f64::from(H), 1.0, 10.0).unwrap();
    st.modelview = grafika::transform::d3::translate(vec3(0.0, 0.0, -3.0));
    st.depth_test = Some(Compare::Less);
    st.shading = Shading::Gouraud;
    st.normal_fix = NormalFix::Normalize;
    let mut light = Light::gl_default(0);
    light.position = vec4(1.0, 1.0, 1.0, 0.0);
    light.specular = [1.0; 4];
    let material = Material {
        specular: [0.5, 0.5, 0.5, 1.0],
        shininess: 30.0,
        ..Material::default()
    };
    st.lighting = Some(LightingState {
        lights: vec![light],
        front: material,
        back: material,
        model: LightModel::default(),
        color_material: None,
        color_material_face: Face::FrontAndBack,
    });
    let mesh = sphere(316);
    let tris = (mesh.len() / 3) as f64;
    out.push((
        "a",
        "lit sphere, 199,712 triangles",
        st,
        Mode::Triangles,
        mesh,
        tris,
    ));
    // (b) 200 large overlapping triangles.
    let mut st = State::new(W, H);
    st.projection = gl::ortho(0.0, f64::from(W), 0.0, f64::from(H), -1.0, 1.0).unwrap();
    let mut rng = Lcg(20261213);
    let mut big = Vec::new();
    for _ in 0..200 {
        for _ in 0..3 {
            let (x, y) = (rng.next() * f64::from(W), rng.next() * f64::from(H));
            let c = [rng.next() as f32, rng.next() as f32, rng.next() as f32, 1.0];
            big.push(Vertex::at(x, y, 0.0).with_color(c));
        }
    }
    // Its fragments: the triangles' areas (all inside the screen).
    let area: f64 = big
        .chunks(3)
        .map(|t| {
            let (a, b, c) = (t[0].position, t[1].position, t[2].position);
            ((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y)).abs() / 2.0
        })
        .sum();
    out.push((
        "b",
        "200 large triangles",
        st.clone(),
        Mode::Triangles,
        big,
        area,
    ));
    // (c) 100,000 one-pixel lines.
    let mut lines = Vec::new();
    for _ in 0..100_000 {
        let (x, y) = (rng.next() * f64::from(W), rng.next() * f64::from(H));
        let (dx, dy) = (rng.next() * 40.0 - 20.0, rng.next() * 40.0 - 20.0);
        let c = [rng.next() as f32, rng.next() as f32, rng.next() as f32, 1.0];
        lines.push(Vertex::at(x, y, 0.0).with_color(c));
        lines.push(Vertex::at(x + dx, y + dy, 0.0).with_color(c));
    }
    out.push((
        "c",
        "100,000 lines",
        st.clone(),
        Mode::Lines,
        lines,
        100_000.0,
    ));
    // (f) The triangles of (b), textured: each vertex's (s, t) its position over 128 pixels.
    let mut texture = Texture::new(Dims::Two);
    let mut size = 256u32;
    while size >= 1 {
        let texels = (0..size * size)
            .map(|k| {
                let (i, j) = (k % size, k / size);
                let on = ((i * 8 / size.max(8)) + (j * 8 / size.max(8))) % 2 == 1;
                if on {
                    [0.9, 0.8, 0.3, 1.0]
                } else {
                    [0.2, 0.3, 0.6, 1.0]
                }
            })
            .collect();
        texture
            .levels
            .push(Some(Image::new(size, size, 1, Base::Rgba, texels).unwrap()));
        size /= 2;
    }
    texture.params.min_filter = Filter::LinearMipmapLinear;
    let mut textured = st;
    textured.texture_units[0] = Some(TextureUnit::new(std::sync::Arc::new(texture)));
    let big_textured: Vec<Vertex> = out[1]
        .4
        .iter()
        .map(|v| v.with_tex_coord((v.position.x / 128.0) as f32, (v.position.y / 128.0) as f32))
        .collect();
    out.push((
        "f",
        "200 textured triangles",
        textured,
        Mode::Triangles,
        big_textured,
        area,
    ));
    // (g) 20,000 smooth-coloured long lines, about 400 pixels each, every direction.
    let mut long = Vec::new();
    for _ in 0..20_000 {
        let (x, y) = (rng.next() * f64::from(W), rng.next() * f64::from(H));
        let angle = rng.next() * std::f64::consts::TAU;
        let (dx, dy) = (400.0 * angle.cos(), 400.0 * angle.sin());
        let c = [rng.next() as f32, rng.next() as f32, rng.next() as f32, 1.0];
        long.push(Vertex::at(x - dx / 2.0, y - dy / 2.0, 0.0).with_color(c));
        long.push(Vertex::at(x + dx / 2.0, y + dy / 2.0, 0.0).with_color([c[2], c[0], c[1], 1.0]));
    }
    out.push((
        "g",
        "20,000 long lines",
        out[2].2.clone(),
        Mode::Lines,
        long,
        20_000.0,
    ));
    out
}

fn main() {
    let threads: Vec<usize> = std::env::var("GRAFIKA_BENCH_THREADS")
        .ok()
        .map(|s| s.split(',').filter_map(|t| t.trim().parse().ok()).collect())
        .unwrap_or_else(|| vec![1, 2]);
    let frames: usize = std::env::var("GRAFIKA_BENCH_FRAMES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(7);
    // `cargo bench` passes --bench; anything else (e.g. a filter) is ignored.
    println!("scene  threads  median ms  per second");
    for (id, name, st, mode, verts, count) in scenes() {
        let mut fb = Framebuffer::new(W as u32, H as u32).unwrap();
        for &t in &threads {
            let mut times = Vec::with_capacity(frames);
            for _ in 0..frames {
                fb.clear_color(grafika::Rgba8::BLACK);
                fb.clear_depth(1.0);
                let start = Instant::now();
                draw_with_threads(&mut fb, &st, mode, &verts, t);
                times.push(start.elapsed().as_secs_f64());
            }
            times.sort_by(f64::total_cmp);
            let median = times[times.len() / 2];
            let rate = match id {
                "b" | "f" => format!(
                    "{:.1} Mpixels/s ({:.1} M fragments)",
                    count / median / 1e6,
                    count / 1e6
                ),
                "c" | "g" => format!("{:.2} M lines/s", count / median / 1e6),
                _ => format!("{:.2} M triangles/s", count / median / 1e6),
            };
            println!("({id}) {name:<32} {t:>2}  {:>9.2}  {rate}", median * 1e3);
        }
    }
}
