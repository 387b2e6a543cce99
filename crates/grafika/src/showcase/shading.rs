//! The plates of lighting, shading and the depth buffer (slides 320–378).

use super::label::labelled;
use super::{rows_of, side_by_side, INK};
use crate::canvas::Canvas;
use crate::color::Rgba8;
use crate::error::Result;
use crate::light::{Light, LightModel, Material, Rgba};
use crate::math::{vec3, vec4, Vec3};
use crate::pipeline::{
    draw, Compare, Face, Framebuffer, LightingState, Mode, NormalFix, Shading, State, Vertex,
};
use crate::transform::d3;
use crate::view::gl;

const SIZE: i32 = 200;

/// Triangles of a parametric surface over an (nu × nv) grid: `f(u, v)` gives point and normal.
/// Each triangle is wound counter-clockwise as seen from the side its normals point to, so
/// front faces are the outside.
fn surface(nu: usize, nv: usize, f: impl Fn(f64, f64) -> (Vec3, Vec3)) -> Vec<Vertex> {
    let p = |i: usize, j: usize| {
        let (pos, n) = f(i as f64 / nu as f64, j as f64 / nv as f64);
        Vertex::at(pos.x, pos.y, pos.z).with_normal(n)
    };
    let mut out = Vec::with_capacity(6 * nu * nv);
    for i in 0..nu {
        for j in 0..nv {
            let (a, b, c, d) = (p(i, j), p(i + 1, j), p(i + 1, j + 1), p(i, j + 1));
            for mut t in [[a, b, c], [a, c, d]] {
                let (p0, p1, p2) = (
                    t[0].position.xyz(),
                    t[1].position.xyz(),
                    t[2].position.xyz(),
                );
                let n = t[0].normal + t[1].normal + t[2].normal;
                if (p1 - p0).cross(p2 - p0).dot(n) < 0.0 {
                    t.swap(1, 2);
                }
                out.extend(t);
            }
        }
    }
    out
}

fn sphere(nu: usize, nv: usize) -> Vec<Vertex> {
    surface(nu, nv, |u, v| {
        let (t, f) = (std::f64::consts::PI * v, std::f64::consts::TAU * u);
        let n = vec3(t.sin() * f.cos(), t.cos(), t.sin() * f.sin());
        (n, n)
    })
}

fn torus(nu: usize, nv: usize, big: f64, small: f64) -> Vec<Vertex> {
    surface(nu, nv, |u, v| {
        let (a, b) = (std::f64::consts::TAU * u, std::f64::consts::TAU * v);
        let centre = vec3(a.cos(), 0.0, -a.sin()) * big;
        let n = vec3(a.cos() * b.cos(), b.sin(), -a.sin() * b.cos());
        (centre + n * small, n)
    })
}

/// A white directional light from the upper left front, specular on.
fn key_light() -> Light {
    let mut l = Light::gl_default(0);
    l.position = vec4(-1.0, 1.0, 1.5, 0.0);
    l
}

fn material(diffuse: Rgba, shininess: f32) -> Material {
    Material {
        ambient: [diffuse[0] * 0.3, diffuse[1] * 0.3, diffuse[2] * 0.3, 1.0],
        diffuse,
        specular: [0.8, 0.8, 0.8, 1.0],
        shininess,
        ..Material::default()
    }
}

/// A state looking at the origin from z = 3.2 with one material and the given lights.
fn scene(shading: Shading, m: Material, lights: Vec<Light>) -> State {
    let mut st = State::new(SIZE, SIZE);
    st.projection = gl::perspective(40.0, 1.0, 1.0, 20.0).expect("valid");
    st.modelview = d3::translate(vec3(0.0, 0.0, -3.2));
    st.depth_test = Some(Compare::Less);
    st.shading = shading;
    st.normal_fix = NormalFix::Normalize;
    st.lighting = Some(LightingState {
        lights,
        front: m,
        back: m,
        model: LightModel::default(),
        color_material: None,
        color_material_face: Face::FrontAndBack,
    });
    st
}

fn render(st: &State, tris: &[Vertex]) -> Result<Canvas> {
    let mut fb = Framebuffer::new(SIZE as u32, SIZE as u32)?;
    fb.clear_color(Rgba8::rgb(24, 24, 32));
    draw(&mut fb, st, Mode::Triangles, tris);
    Ok(fb.color)
}

pub(super) fn shading_plate() -> Result<Canvas> {
    let ball = sphere(18, 12);
    let ring = torus(20, 10, 0.75, 0.32);
    let tilt = d3::rotate_x(0.6);
    let mut rows = Vec::new();
    for (shape, name) in [(&ball, "sphere"), (&ring, "torus")] {
        let mut row = Vec::new();
        for (shading, label) in [
            (Shading::Flat, "flat"),
            (Shading::Gouraud, "gouraud"),
            (Shading::Phong, "phong"),
        ] {
            let mut st = scene(
                shading,
                material([0.85, 0.45, 0.2, 1.0], 40.0),
                vec![key_light()],
            );
            if name == "torus" {
                st.modelview = st.modelview * tilt;
            }
            row.push(labelled(&render(&st, shape)?, label, INK)?);
        }
        rows.push(row);
    }
    rows_of(rows, 8)
}

pub(super) fn components_plate() -> Result<Canvas> {
    let ball = sphere(48, 32);
    let base = material([0.3, 0.5, 0.9, 1.0], 20.0);
    let parts: [(&str, Material, LightModel); 4] = [
        (
            "ambient",
            Material {
                diffuse: [0.0, 0.0, 0.0, 1.0],
                specular: [0.0; 4],
                ambient: [0.3, 0.5, 0.9, 1.0],
                ..base
            },
            LightModel {
                ambient: [0.6, 0.6, 0.6, 1.0],
                ..LightModel::default()
            },
        ),
        (
            "diffuse",
            Material {
                ambient: [0.0; 4],
                specular: [0.0; 4],
                ..base
            },
            LightModel {
                ambient: [0.0; 4],
                ..LightModel::default()
            },
        ),
        (
            "specular",
            Material {
                ambient: [0.0; 4],
                diffuse: [0.0, 0.0, 0.0, 1.0],
                ..base
            },
            LightModel {
                ambient: [0.0; 4],
                ..LightModel::default()
            },
        ),
        (
            "sum",
            Material {
                ambient: [0.3, 0.5, 0.9, 1.0],
                ..base
            },
            LightModel {
                ambient: [0.25, 0.25, 0.25, 1.0],
                ..LightModel::default()
            },
        ),
    ];
    let mut panels = Vec::new();
    for (name, m, model) in parts {
        let mut st = scene(Shading::Phong, m, vec![key_light()]);
        if let Some(l) = &mut st.lighting {
            l.model = model;
        }
        panels.push(labelled(&render(&st, &ball)?, name, INK)?);
    }
    side_by_side(&panels, 8)
}

pub(super) fn shininess_plate() -> Result<Canvas> {
    let ball = sphere(48, 32);
    let mut panels = Vec::new();
    for n in [1.0, 10.0, 100.0, 800.0] {
        let st = scene(
            Shading::Phong,
            material([0.6, 0.15, 0.15, 1.0], n),
            vec![key_light()],
        );
        panels.push(labelled(&render(&st, &ball)?, &format!("n {n}"), INK)?);
    }
    side_by_side(&panels, 8)
}

/// A square floor seen from above at an angle, finely divided so per-vertex lighting shows.
fn floor(n: usize) -> Vec<Vertex> {
    surface(n, n, |u, v| {
        (vec3(u * 4.0 - 2.0, 0.0, v * 4.0 - 2.0), vec3(0.0, 1.0, 0.0))
    })
}

fn floor_state(light: Light, shading: Shading) -> State {
    let mut st = scene(shading, material([0.9, 0.9, 0.8, 1.0], 10.0), vec![light]);
    st.modelview = d3::translate(vec3(0.0, 0.0, -4.0)) * d3::rotate_x(0.9);
    if let Some(l) = &mut st.lighting {
        l.model.ambient = [0.05, 0.05, 0.05, 1.0];
    }
    st
}

pub(super) fn spot_and_attenuation_plate() -> Result<Canvas> {
    let grid = floor(60);
    let eye_from_world = d3::translate(vec3(0.0, 0.0, -4.0)) * d3::rotate_x(0.9);
    // A spotlight 1.5 above the floor's centre, pointing down: cutoff 30°, exponent 8.
    let mut spot = Light::gl_default(0);
    spot.position = eye_from_world * vec4(0.0, 1.5, 0.0, 1.0);
    spot.spot_direction = eye_from_world.transform_direction(vec3(0.0, -1.0, 0.0));
    spot.spot_cutoff = 30.0;
    spot.spot_exponent = 8.0;
    // A point light close to the floor with quadratic attenuation.
    let mut near = Light::gl_default(0);
    near.position = eye_from_world * vec4(-0.5, 0.6, 0.5, 1.0);
    near.attenuation = [0.2, 0.0, 2.0];
    let panels = [
        labelled(
            &render(&floor_state(spot, Shading::Phong), &grid)?,
            "spotlight",
            INK,
        )?,
        labelled(
            &render(&floor_state(near, Shading::Phong), &grid)?,
            "attenuation",
            INK,
        )?,
    ];
    side_by_side(&panels, 8)
}

pub(super) fn two_sided_plate() -> Result<Canvas> {
    // The back half of a cylinder, open towards the viewer: we look at its inside.
    let shell = surface(24, 4, |u, v| {
        let a = std::f64::consts::PI * (1.0 + u);
        let n = vec3(a.cos(), 0.0, a.sin());
        (vec3(a.cos(), v * 1.6 - 0.8, a.sin()), n)
    });
    let mut panels = Vec::new();
    for two_side in [false, true] {
        let front = material([0.9, 0.55, 0.15, 1.0], 30.0);
        let back = material([0.2, 0.45, 0.95, 1.0], 30.0);
        let mut st = scene(Shading::Phong, front, vec![key_light()]);
        st.modelview = st.modelview * d3::rotate_y(0.5);
        if let Some(l) = &mut st.lighting {
            l.back = back;
            l.model.two_side = two_side;
        }
        panels.push(labelled(
            &render(&st, &shell)?,
            if two_side { "two-sided" } else { "one-sided" },
            INK,
        )?);
    }
    side_by_side(&panels, 8)
}

pub(super) fn depth_buffer_plate() -> Result<Canvas> {
    // Two interpenetrating tori and a sphere: the z-buffer resolves the intersections per pixel.
    let mut tris = torus(32, 16, 0.7, 0.22);
    let spin = d3::rotate_x(std::f64::consts::FRAC_PI_2) * d3::translate(vec3(0.55, 0.0, 0.0));
    tris.extend(torus(32, 16, 0.7, 0.22).into_iter().map(|mut v| {
        v.position = spin * v.position;
        v.normal = spin.transform_direction(v.normal);
        v
    }));
    tris.extend(sphere(24, 16).into_iter().map(|mut v| {
        v.position =
            d3::translate(vec3(-0.6, -0.3, 0.3)) * d3::scale(vec3(0.45, 0.45, 0.45)) * v.position;
        v
    }));
    let mut st = scene(
        Shading::Gouraud,
        material([0.4, 0.8, 0.5, 1.0], 30.0),
        vec![key_light()],
    );
    st.modelview = st.modelview * d3::rotate_y(0.4) * d3::rotate_x(0.3);
    st.projection = gl::perspective(40.0, 1.0, 2.0, 4.5)?;
    st.cull = Some(Face::Back);
    let mut fb = Framebuffer::new(SIZE as u32, SIZE as u32)?;
    fb.clear_color(Rgba8::rgb(24, 24, 32));
    draw(&mut fb, &st, Mode::Triangles, &tris);
    // The depth buffer as grey: near is light, far (and the cleared 1) dark.
    let mut depth = Canvas::new(SIZE as u32, SIZE as u32)?;
    for (i, &d) in fb.depth.iter().enumerate() {
        let g = (255.0 * (1.0 - d)).round() as u8;
        depth.set(i as i32 % SIZE, i as i32 / SIZE, Rgba8::rgb(g, g, g));
    }
    side_by_side(
        &[
            labelled(&fb.color, "image", INK)?,
            labelled(&depth, "z-buffer", INK)?,
        ],
        8,
    )
}
