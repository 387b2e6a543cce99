//! The 3D pipeline's promises: meshes tile, interpolation is exact (affine in screen space, or
//! perspective-correct for eye-space attributes), and lighting is the specification's equation.

use grafika::light::{Light, LightModel, Lighting, Material};
use grafika::math::{vec3, vec4, Vec3, Vec4};
use grafika::pipeline::{draw, BlendFactor, Framebuffer, Mode, State, Vertex};
use grafika::view::gl;
use grafika::Rgba8;
use proptest::prelude::*;

const W: i32 = 48;
const H: i32 = 40;

fn ortho_state() -> State {
    let mut st = State::new(W, H);
    st.projection = gl::ortho(0.0, f64::from(W), 0.0, f64::from(H), -1.0, 1.0).unwrap();
    st
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]

    /// A jittered grid of vertices at sub-pixel positions (±0.2 of a cell keeps every quad
    /// convex, so its two triangles cannot overlap), each cell split along a random diagonal,
    /// drawn additively: every pixel of the covered area is hit exactly once.
    #[test]
    fn meshes_cover_each_pixel_once(jitter in prop::collection::vec((-0.2f64..0.2, -0.2f64..0.2), 49), diag in prop::collection::vec(any::<bool>(), 36), cw in any::<bool>()) {
        let cell = (f64::from(W) / 6.0, f64::from(H) / 6.0);
        let vertex = |i: usize, j: usize| {
            let (dx, dy) = jitter[i * 7 + j];
            // The outer vertices stay on the framebuffer's border.
            let x = if i == 0 || i == 6 { i as f64 * cell.0 } else { (i as f64 + dx) * cell.0 };
            let y = if j == 0 || j == 6 { j as f64 * cell.1 } else { (j as f64 + dy) * cell.1 };
            Vertex::at(x, y, 0.0).with_color([1.0 / 255.0, 0.0, 0.0, 0.0])
        };
        let mut tris = Vec::new();
        for i in 0..6 {
            for j in 0..6 {
                let (a, b, c, d) = (vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1), vertex(i, j + 1));
                let pair = if diag[i * 6 + j] { [[a, b, c], [a, c, d]] } else { [[a, b, d], [b, c, d]] };
                for mut t in pair {
                    if cw {
                        t.swap(1, 2);
                    }
                    tris.extend(t);
                }
            }
        }
        let mut fb = Framebuffer::new(W as u32, H as u32).unwrap();
        let mut st = ortho_state();
        st.blend = Some((BlendFactor::One, BlendFactor::One));
        draw(&mut fb, &st, Mode::Triangles, &tris);
        for (i, p) in fb.color.pixels().iter().enumerate() {
            prop_assert_eq!(p.r, 1, "pixel ({}, {}) covered {} times", i % W as usize, i / W as usize, p.r);
        }
    }

    /// Colours that are an affine function of window position come out at every pixel centre
    /// within 1/255.
    #[test]
    fn affine_colours_are_reproduced(
        a in (2.0f64..46.0, 2.0f64..38.0), b in (2.0f64..46.0, 2.0f64..38.0), c in (2.0f64..46.0, 2.0f64..38.0),
        coef in ((-0.004f64..0.004, -0.004f64..0.004), (0.4f64..0.6)),
    ) {
        let ((gx, gy), base) = coef;
        let colour = |x: f64, y: f64| (base + gx * x + gy * y) as f32;
        let v = |p: (f64, f64)| Vertex::at(p.0, p.1, 0.0).with_color([colour(p.0, p.1), 0.0, 0.0, 1.0]);
        let mut fb = Framebuffer::new(W as u32, H as u32).unwrap();
        fb.clear_color(Rgba8::TRANSPARENT);
        draw(&mut fb, &ortho_state(), Mode::Triangles, &[v(a), v(b), v(c)]);
        for y in 0..H {
            for x in 0..W {
                let p = fb.color.get(x, y).unwrap();
                if p.a == 255 {
                    let want = colour(f64::from(x) + 0.5, f64::from(y) + 0.5) * 255.0;
                    prop_assert!((f32::from(p.r) - want).abs() <= 1.0, "({}, {}): {} vs {}", x, y, p.r, want);
                }
            }
        }
    }

    /// Under a perspective projection, an attribute that is an affine function of eye-space
    /// position is reproduced at every pixel centre (perspective-correct interpolation).
    #[test]
    fn perspective_correct_interpolation(
        depth in (2.0f64..6.0, 2.0f64..6.0, 2.0f64..6.0),
        k in (0.05f64..0.12, -0.05f64..0.05),
    ) {
        let mut st = State::new(W, H);
        st.projection = gl::frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 20.0).unwrap();
        let attr = |p: Vec3| (0.9 + k.0 * p.z + k.1 * p.x) as f32;
        let pts = [vec3(-1.5, -1.2, -depth.0), vec3(1.8, -1.0, -depth.1), vec3(0.2, 1.6, -depth.2)];
        let tri: Vec<Vertex> = pts.iter().map(|&p| Vertex::at(p.x, p.y, p.z).with_color([attr(p), 0.0, 0.0, 1.0])).collect();
        let mut fb = Framebuffer::new(W as u32, H as u32).unwrap();
        fb.clear_color(Rgba8::TRANSPARENT);
        draw(&mut fb, &st, Mode::Triangles, &tri);
        // The triangle's plane in eye space: n · p = n · p0.
        let n = (pts[1] - pts[0]).cross(pts[2] - pts[0]);
        let mut checked = 0;
        for y in 0..H {
            for x in 0..W {
                let p = fb.color.get(x, y).unwrap();
                if p.a != 255 {
                    continue;
                }
                // The eye ray through the pixel centre: NDC → a direction (x_ndc, y_ndc, −1).
                let (xn, yn) = ((f64::from(x) + 0.5) / f64::from(W) * 2.0 - 1.0, (f64::from(y) + 0.5) / f64::from(H) * 2.0 - 1.0);
                let dir = vec3(xn, yn, -1.0);
                let t = n.dot(pts[0]) / n.dot(dir);
                let want = attr(dir * t) * 255.0;
                prop_assert!((f32::from(p.r) - want).abs() <= 1.0, "({}, {}): {} vs {}", x, y, p.r, want);
                checked += 1;
            }
        }
        prop_assert!(checked > 0);
    }

    /// The lighting equation against an independent evaluation written from the specification.
    #[test]
    fn lighting_is_the_specification(
        seed in prop::collection::vec(0.0f64..1.0, 80),
        n_lights in 1usize..8,
        local in any::<bool>(),
    ) {
        let mut it = seed.iter().copied();
        let mut next = move || it.next().unwrap();
        let rgba = |f: &mut dyn FnMut() -> f64| [f() as f32, f() as f32, f() as f32, f() as f32];
        let material = Material {
            ambient: rgba(&mut next), diffuse: rgba(&mut next), specular: rgba(&mut next), emission: rgba(&mut next),
            shininess: (next() * 128.0) as f32,
        };
        let model = LightModel { ambient: rgba(&mut next), local_viewer: local, two_side: false, separate_specular: false };
        let mut lights = Vec::new();
        for i in 0..n_lights {
            let mut l = Light::gl_default(i);
            let s = seed[(i * 9) % 70..].to_vec();
            l.ambient = [s[0] as f32 * 0.3, s[1] as f32 * 0.3, s[2] as f32 * 0.3, 1.0];
            l.diffuse = [s[3] as f32, s[4] as f32, s[5] as f32, 1.0];
            l.specular = [s[6] as f32, s[2] as f32, s[4] as f32, 1.0];
            l.position = if i % 2 == 0 { vec4(s[0] * 4.0 - 2.0, s[1] * 4.0 - 2.0, s[2] * 4.0, 1.0) } else { vec4(s[3] - 0.5, s[4] - 0.5, s[5] + 0.2, 0.0) };
            l.spot_direction = vec3(s[6] - 0.5, s[7] - 0.5, -1.0);
            if i % 3 == 1 { l.spot_cutoff = (s[8] * 90.0) as f32; l.spot_exponent = (s[7] * 64.0) as f32; }
            l.attenuation = [0.5 + s[1] as f32, s[5] as f32 * 0.3, s[8] as f32 * 0.1];
            lights.push(l);
        }
        let v = vec3(next() - 0.5, next() - 0.5, -1.0 - next() * 3.0);
        let n = vec3(next() - 0.5, next() - 0.5, next()).normalized().unwrap();
        let got = Lighting::new(&material, &lights, &model).shade(v, n);
        let want = reference(&material, &lights, &model, v, n);
        for i in 0..4 {
            prop_assert!((f64::from(got[i]) - want[i]).abs() <= 1e-5, "channel {}: {} vs {}", i, got[i], want[i]);
        }
    }
}

/// OpenGL 1.5 §2.14.1, written out directly in f64.
fn reference(m: &Material, lights: &[Light], model: &LightModel, v: Vec3, n: Vec3) -> [f64; 4] {
    let f = |c: [f32; 4], i: usize| f64::from(c[i]);
    let mut c = [0.0; 3];
    for (i, ci) in c.iter_mut().enumerate() {
        *ci = f(m.emission, i) + f(m.ambient, i) * f(model.ambient, i);
    }
    for l in lights {
        let p: Vec4 = l.position;
        let (vp, att) = if p.w != 0.0 {
            let d = vec3(p.x / p.w, p.y / p.w, p.z / p.w) - v;
            let len = d.length();
            (
                d * (1.0 / len),
                1.0 / (f64::from(l.attenuation[0])
                    + f64::from(l.attenuation[1]) * len
                    + f64::from(l.attenuation[2]) * len * len),
            )
        } else {
            let d = vec3(p.x, p.y, p.z);
            (d * (1.0 / d.length()), 1.0)
        };
        let spot = if l.spot_cutoff == 180.0 {
            1.0
        } else {
            let s = l.spot_direction * (1.0 / l.spot_direction.length());
            let cos = -(vp.dot(s));
            if cos >= f64::from(l.spot_cutoff).to_radians().cos() {
                cos.max(0.0).powf(f64::from(l.spot_exponent))
            } else {
                0.0
            }
        };
        let ndl = n.dot(vp).max(0.0);
        let vpe = if model.local_viewer {
            -v * (1.0 / v.length())
        } else {
            vec3(0.0, 0.0, 1.0)
        };
        let h = vp + vpe;
        let h = h * (1.0 / h.length());
        let fi = if n.dot(vp) > 0.0 { 1.0 } else { 0.0 };
        let ndh = n.dot(h).max(0.0);
        let spec = if ndh > 0.0 {
            ndh.powf(f64::from(m.shininess))
        } else if m.shininess == 0.0 {
            1.0
        } else {
            0.0
        };
        for (i, ci) in c.iter_mut().enumerate() {
            *ci += att
                * spot
                * (f(m.ambient, i) * f(l.ambient, i)
                    + ndl * f(m.diffuse, i) * f(l.diffuse, i)
                    + fi * spec * f(m.specular, i) * f(l.specular, i));
        }
    }
    [
        c[0].clamp(0.0, 1.0),
        c[1].clamp(0.0, 1.0),
        c[2].clamp(0.0, 1.0),
        f(m.diffuse, 3).clamp(0.0, 1.0),
    ]
}

#[test]
fn any_thread_count_gives_the_same_bytes() {
    use grafika::pipeline::{draw_with_threads, Compare, Shading};
    // Many overlapping, depth-tested, blended triangles, some clipped: enough of them (9,000
    // vertices, 3,000 primitives) that vertex processing and preparation run in parallel
    // chunks too.
    let mut st = State::new(160, 120);
    st.projection = gl::perspective(60.0, 160.0 / 120.0, 0.5, 50.0).unwrap();
    st.depth_test = Some(Compare::LessEqual);
    st.shading = Shading::Gouraud;
    st.blend = Some((BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha));
    let mut verts = Vec::new();
    let mut r = 12345u64;
    let mut rnd = || {
        r = r
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (r >> 11) as f64 / (1u64 << 53) as f64
    };
    for _ in 0..3000 {
        let (cx, cy, cz) = (rnd() * 10.0 - 5.0, rnd() * 8.0 - 4.0, -2.0 - rnd() * 10.0);
        for _ in 0..3 {
            verts.push(
                Vertex::at(
                    cx + rnd() * 3.0 - 1.5,
                    cy + rnd() * 3.0 - 1.5,
                    cz + rnd() - 0.5,
                )
                .with_color([
                    rnd() as f32,
                    rnd() as f32,
                    rnd() as f32,
                    0.3 + 0.7 * rnd() as f32,
                ]),
            );
        }
    }
    let render = |threads| {
        let mut fb = Framebuffer::new(160, 120).unwrap();
        draw_with_threads(&mut fb, &st, Mode::Triangles, &verts, threads);
        (fb.color.pixels().to_vec(), fb.depth.clone())
    };
    let one = render(1);
    assert!(one.0.iter().any(|p| p.r > 0));
    for threads in [2, 3, 8] {
        assert!(render(threads) == one, "{threads} threads differ from 1");
    }
}

/// Small triangles whose corners lie just above, on and just below the borders of the bands
/// of rows (8 rows each here for every thread count above 1): each reaches every band its
/// fragments are in, so any thread count gives the same bytes.
#[test]
fn triangles_at_band_borders_give_the_same_bytes_on_any_thread_count() {
    use grafika::pipeline::{draw_with_threads, Compare, Shading};
    let mut st = State::new(160, 120);
    st.projection = gl::ortho(0.0, 160.0, 0.0, 120.0, -1.0, 1.0).unwrap();
    st.depth_test = Some(Compare::Less);
    st.shading = Shading::Gouraud;
    let offsets = [
        -0.5 - 1.0 / 512.0,
        -0.5,
        -0.25,
        -1.0 / 512.0,
        0.0,
        1.0 / 512.0,
        0.5,
        0.75,
    ];
    let mut verts = Vec::new();
    let mut k = 0.0;
    for border in (8..120).step_by(8) {
        for (i, &a) in offsets.iter().enumerate() {
            for &b in &offsets {
                let (x, y) = (2.0 + (k * 1.7) % 150.0, f64::from(border));
                k += 1.0;
                let c = [(i as f32) / 8.0, 0.5, (b + 1.0) as f32, 1.0];
                verts.extend([
                    Vertex::at(x, y + a, 0.0).with_color(c),
                    Vertex::at(x + 2.5, y + b, 0.1).with_color(c),
                    Vertex::at(x + 1.0, y + a + b + 1.1, -0.1).with_color(c),
                ]);
            }
        }
    }
    let render = |threads| {
        let mut fb = Framebuffer::new(160, 120).unwrap();
        draw_with_threads(&mut fb, &st, Mode::Triangles, &verts, threads);
        (fb.color.pixels().to_vec(), fb.depth.clone())
    };
    let one = render(1);
    assert!(one.0.iter().filter(|p| p.g > 0).count() > 1000);
    for threads in [2, 3, 8] {
        assert!(render(threads) == one, "{threads} threads differ from 1");
    }
}

/// Long lines across many bands — x- and y-major, wide and thin, stippled strips, some running
/// off the window, depth-tested and blended — give the same bytes on any thread count (each band
/// draws only the fragments of its rows; the stipple counter still counts every fragment).
#[test]
fn lines_give_the_same_bytes_on_any_thread_count() {
    use grafika::pipeline::{draw_with_threads, Compare, Shading};
    use grafika::raster::style::LineStipple;
    let mut r = 99u64;
    let mut rnd = || {
        r = r
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (r >> 11) as f64 / (1u64 << 53) as f64
    };
    // Enough segments (2,500 lines) that they are prepared in parallel chunks where that may be.
    let mut verts = Vec::new();
    for _ in 0..5000 {
        let z = rnd() * 1.8 - 0.9;
        verts.push(
            Vertex::at(rnd() * 2.6 - 1.3, rnd() * 2.6 - 1.3, z).with_color([
                rnd() as f32,
                rnd() as f32,
                rnd() as f32,
                0.6,
            ]),
        );
    }
    for (width, stipple, mode) in [
        (1.0, None, Mode::Lines),
        (3.0, None, Mode::Lines),
        (1.0, Some(LineStipple::new(2, 0xF0F3)), Mode::LineStrip),
        (4.0, Some(LineStipple::new(1, 0xAAAA)), Mode::LineLoop),
        (1.0, Some(LineStipple::new(3, 0x0F0F)), Mode::Lines),
        (2.0, None, Mode::LineStrip),
    ] {
        let mut st = State::new(320, 240);
        st.depth_test = Some(Compare::Less);
        st.shading = Shading::Gouraud;
        st.blend = Some((BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha));
        st.line_width = width;
        st.line_stipple = stipple;
        let render = |threads| {
            let mut fb = Framebuffer::new(320, 240).unwrap();
            draw_with_threads(&mut fb, &st, mode, &verts, threads);
            (fb.color.pixels().to_vec(), fb.depth.clone())
        };
        let one = render(1);
        assert!(one.0.iter().filter(|p| p.r > 0).count() > 1000);
        for threads in [2, 3, 8] {
            assert!(
                render(threads) == one,
                "{threads} threads differ from 1 ({width}, {mode:?})"
            );
        }
    }
}
