//! Lit scenes against Mesa's pictures: tests/c/lit_scenes.c rendered by OSMesa llvmpipe into
//! tests/images/pipeline/*.png (tests/images/pipeline/make_references.sh, which also prints how
//! far softpipe is from llvmpipe on each); grafika draws the same scenes and must agree within
//! the tolerance in each image's .toml.

mod common;

use grafika::canvas::Canvas;
use grafika::light::{Light, LightModel, Material};
use grafika::math::{vec3, vec4, Mat4};
use grafika::pipeline::{
    draw, Compare, Face, Framebuffer, LightingState, Mode, NormalFix, Shading, State, Vertex,
};
use grafika::transform::d3;
use grafika::view::gl;
use grafika::Rgba8;

const S: i32 = 256;

fn sphere(n: usize) -> Vec<Vertex> {
    let mut out = Vec::new();
    for i in 0..n {
        for j in 0..n {
            for (ii, jj) in [
                (i, j),
                (i + 1, j),
                (i + 1, j + 1),
                (i, j),
                (i + 1, j + 1),
                (i, j + 1),
            ] {
                let (t, f) = (
                    std::f64::consts::PI * ii as f64 / n as f64,
                    std::f64::consts::TAU * jj as f64 / n as f64,
                );
                let p = vec3(t.sin() * f.cos(), t.cos(), t.sin() * f.sin());
                out.push(Vertex::at(p.x, p.y, p.z).with_normal(p));
            }
        }
    }
    out
}

fn scene(shading: Shading, light: Light, local_viewer: bool) -> State {
    let mut st = State::new(S, S);
    st.projection = gl::perspective(40.0, 1.0, 1.0, 20.0).unwrap();
    st.modelview = d3::translate(vec3(0.0, 0.0, -3.2));
    st.depth_test = Some(Compare::Less);
    st.shading = shading;
    st.normal_fix = NormalFix::Normalize;
    let m = Material {
        ambient: [0.25, 0.13, 0.06, 1.0],
        diffuse: [0.85, 0.45, 0.2, 1.0],
        specular: [0.8, 0.8, 0.8, 1.0],
        shininess: 40.0,
        ..Material::default()
    };
    st.lighting = Some(LightingState {
        lights: vec![light],
        front: m,
        back: m,
        model: LightModel {
            local_viewer,
            ..LightModel::default()
        },
        color_material: None,
        color_material_face: Face::FrontAndBack,
    });
    st
}

fn render(name: &str) -> Canvas {
    let eye_from_world: Mat4 = d3::translate(vec3(0.0, 0.0, -3.2));
    let mut key = Light::gl_default(0);
    key.position = vec4(-1.0, 1.0, 1.5, 0.0);
    let (st, mesh) = match name {
        "gouraud" => (scene(Shading::Gouraud, key, false), sphere(24)),
        "flat" => (scene(Shading::Flat, key, false), sphere(12)),
        _ => {
            let mut spot = Light::gl_default(0);
            spot.position = eye_from_world * vec4(0.3, 0.8, 2.0, 1.0);
            spot.spot_direction = vec3(-0.1, -0.4, -1.0);
            spot.spot_cutoff = 25.0;
            spot.spot_exponent = 6.0;
            spot.attenuation = [1.0, 0.0, 0.05];
            (scene(Shading::Gouraud, spot, true), sphere(40))
        }
    };
    let mut fb = Framebuffer::new(S as u32, S as u32).unwrap();
    fb.clear_color(Rgba8::rgb(26, 26, 38)); // glClearColor(0.1, 0.1, 0.15)
    draw(&mut fb, &st, Mode::Triangles, &mesh);
    fb.color
}

fn compare(name: &str) {
    common::compare("pipeline", name, &render(name));
}

#[test]
fn gouraud_sphere_matches_mesa() {
    compare("gouraud");
}

#[test]
fn flat_sphere_matches_mesa() {
    compare("flat");
}

#[test]
fn spotlight_matches_mesa() {
    compare("spot");
}
