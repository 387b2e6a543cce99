//! The scenes the ray tracer's benchmarks, comparisons and showcase plates use, built in code so
//! that every one of them is the same everywhere (`grafika scene NAME --json OUT` writes them
//! out, with the OBJ file a mesh needs beside the JSON):
//!
//! - [`whitted`]: `scenes/whitted.json`, Whitted's checkered floor with a mirror and a glass
//!   sphere;
//! - [`sphere_field`]: `n` reflective spheres in a square grid on a checkered plane;
//! - [`terrain`]: a height-field mesh of about `n` triangles (hills from a few sine waves)
//!   under one shadowing light;
//! - [`boxes`]: boxes and pyramids standing apart (`n` of them in rows, 7 by default), the
//!   hidden-line algorithms' scene: one OBJ mesh whose connected parts are the solids;
//! - [`shadows`]: the shadow methods' scene, five of those solids standing on a ground plane
//!   with a slab floating over two of them, under one point light low enough for long
//!   shadows.

use std::sync::Arc;

use super::camera::{Camera, Projection};
use super::obj::Mesh;
use super::{Checker, ImageSpec, Material, Object, ObjectKind, PointLight, RenderSettings, Scene};
use crate::math::{vec3, Vec3};

/// The names [`by_name`] knows.
pub const NAMES: [&str; 5] = ["whitted", "sphere-field", "terrain", "boxes", "shadows"];

/// Example `name` with its size parameter (spheres, triangles, solids; `None`: the
/// benchmark's 1024 spheres, 1,000,000 triangles, and 7 solids).
pub fn by_name(name: &str, n: Option<usize>) -> Option<Scene> {
    Some(match name {
        "whitted" => whitted(),
        "sphere-field" => sphere_field(n.unwrap_or(1024)),
        "terrain" => terrain(n.unwrap_or(1_000_000)),
        "boxes" => boxes(n.unwrap_or(7)),
        "shadows" => shadows(),
        _ => return None,
    })
}

/// `scenes/whitted.json`, 800 × 600.
pub fn whitted() -> Scene {
    Scene::from_json(
        include_str!("../../../../scenes/whitted.json"),
        std::path::Path::new("."),
    )
    .expect("scenes/whitted.json is a valid scene")
}

fn material(color: Vec3, ka: f64, kd: f64, ks: f64, shininess: f64, kr: f64) -> Material {
    Material {
        color,
        ka,
        kd,
        ks,
        shininess,
        kr,
        kt: 0.0,
        ior: 1.0,
    }
}

fn object(kind: ObjectKind) -> Object {
    Object { name: None, kind }
}

/// `n` reflective spheres (radius 0.35, in ⌈√n⌉ columns one unit apart, four colours) on a
/// checkered plane, two lights, 1024 × 768, depth 5.
pub fn sphere_field(n: usize) -> Scene {
    let columns = (n as f64).sqrt().ceil().max(1.0) as usize;
    let colors = [
        vec3(0.9, 0.3, 0.2),
        vec3(0.3, 0.8, 0.4),
        vec3(0.3, 0.5, 0.9),
        vec3(0.9, 0.8, 0.3),
    ];
    let mut materials: Vec<(String, Material)> = colors
        .iter()
        .enumerate()
        .map(|(k, &c)| (format!("ball{k}"), material(c, 0.1, 0.6, 0.6, 60.0, 0.45)))
        .collect();
    materials.push((
        "floor".into(),
        material(vec3(1.0, 1.0, 1.0), 0.15, 0.75, 0.0, 1.0, 0.15),
    ));
    let half = (columns as f64 - 1.0) / 2.0;
    let mut objects = vec![object(ObjectKind::Plane {
        point: Vec3::default(),
        normal: vec3(0.0, 1.0, 0.0),
        material: 4,
        checker: Some(Checker {
            size: 1.0,
            u_axis: vec3(1.0, 0.0, 0.0),
            v_axis: vec3(0.0, 0.0, 1.0),
            colors: [vec3(0.85, 0.85, 0.85), vec3(0.2, 0.2, 0.25)],
        }),
    })];
    for k in 0..n {
        let (i, j) = ((k % columns) as f64, (k / columns) as f64);
        objects.push(object(ObjectKind::Sphere {
            center: vec3(i - half, 0.35, j - half),
            radius: 0.35,
            material: (k * 7 + k / columns) % 4,
        }));
    }
    let size = columns as f64;
    materials.sort_by(|a, b| a.0.cmp(&b.0));
    // Sorting put "ball0".."ball3" before "floor": the indices above hold.
    Scene {
        name: format!("{n} reflective spheres"),
        image: ImageSpec {
            width: 1024,
            height: 768,
            samples_per_pixel: 1,
        },
        camera: Camera {
            eye: vec3(0.0, 0.35 * size, 0.75 * size),
            look_at: vec3(0.0, 0.0, 0.05 * size),
            up: vec3(0.0, 1.0, 0.0),
            projection: Projection::Perspective { vfov_deg: 50.0 },
        },
        render: RenderSettings {
            max_depth: 5,
            background: vec3(0.5, 0.65, 0.9),
            ambient_light: vec3(1.0, 1.0, 1.0),
            ..RenderSettings::default()
        },
        lights: vec![
            PointLight {
                position: vec3(-0.6 * size, 0.8 * size, 0.5 * size),
                color: vec3(0.8, 0.8, 0.8),
            },
            PointLight {
                position: vec3(0.7 * size, 0.5 * size, -0.2 * size),
                color: vec3(0.35, 0.35, 0.4),
            },
        ],
        materials,
        objects,
        base: Default::default(),
        animation: None,
    }
}

/// A height field of about `n` triangles: a grid twice as wide (x, 40 units) as deep (z, 20
/// units), each cell two triangles, heights a sum of sine waves; one light casting shadows
/// across it, 1024 × 768. The mesh's file name is `terrain.obj`.
pub fn terrain(n: usize) -> Scene {
    let rows = ((n as f64 / 4.0).sqrt().round() as usize).max(1);
    let columns = 2 * rows;
    let height = |x: f64, z: f64| {
        1.6 * (0.21 * x + 0.4).sin() * (0.27 * z).cos()
            + 0.7 * (0.53 * x - 0.35 * z + 1.0).sin()
            + 0.35 * (1.1 * x + 0.9 * z).sin() * (0.8 * z - 0.3 * x).cos()
            + 0.12 * (2.9 * x + 0.5).sin() * (3.1 * z + 0.2).sin()
    };
    let mut mesh = Mesh::default();
    for j in 0..=rows {
        for i in 0..=columns {
            let x = -20.0 + 40.0 * i as f64 / columns as f64;
            let z = -10.0 + 20.0 * j as f64 / rows as f64;
            mesh.positions.push(vec3(x, height(x, z), z));
        }
    }
    let at = |i: usize, j: usize| ((j * (columns + 1) + i) as u32, None);
    mesh.faces.reserve(2 * rows * columns);
    for j in 0..rows {
        for i in 0..columns {
            // Counter-clockwise from above: normals point up.
            mesh.faces.push(vec![at(i, j), at(i, j + 1), at(i + 1, j)]);
            mesh.faces
                .push(vec![at(i + 1, j), at(i, j + 1), at(i + 1, j + 1)]);
        }
    }
    Scene {
        name: format!("terrain of {} triangles", 2 * rows * columns),
        image: ImageSpec {
            width: 1024,
            height: 768,
            samples_per_pixel: 1,
        },
        camera: Camera {
            eye: vec3(-6.0, 9.0, 19.0),
            look_at: vec3(1.0, -0.5, 0.0),
            up: vec3(0.0, 1.0, 0.0),
            projection: Projection::Perspective { vfov_deg: 55.0 },
        },
        render: RenderSettings {
            max_depth: 5,
            background: vec3(0.55, 0.7, 0.9),
            ambient_light: vec3(1.0, 1.0, 1.0),
            ..RenderSettings::default()
        },
        lights: vec![PointLight {
            position: vec3(-30.0, 14.0, -12.0),
            color: vec3(1.0, 0.95, 0.85),
        }],
        materials: vec![(
            "ground".into(),
            material(vec3(0.45, 0.6, 0.3), 0.15, 0.85, 0.0, 1.0, 0.0),
        )],
        objects: vec![object(ObjectKind::Mesh {
            file: "terrain.obj".into(),
            smooth: false,
            material: 0,
            mesh: Arc::new(mesh),
        })],
        base: Default::default(),
        animation: None,
    }
}

/// A box (`kind` 0), a square pyramid (1) or a triangular prism (2) standing on y = 0 at
/// (x, z), `w` wide and `h` tall, turned by `yaw` radians about the vertical; appended to
/// `mesh`.
fn add_solid(mesh: &mut Mesh, kind: usize, (x, z): (f64, f64), w: f64, h: f64, yaw: f64) {
    let (s, c) = yaw.sin_cos();
    let at = |u: f64, y: f64, v: f64| vec3(x + c * u + s * v, y, z - s * u + c * v);
    let first = mesh.positions.len() as u32;
    let r = w / 2.0;
    let (points, faces): (Vec<Vec3>, Vec<Vec<u32>>) = match kind {
        0 => (
            [0.0, h]
                .iter()
                .flat_map(|&y| [(-r, -r), (r, -r), (r, r), (-r, r)].map(|(u, v)| at(u, y, v)))
                .collect(),
            vec![
                vec![0, 3, 2, 1],
                vec![4, 5, 6, 7],
                vec![0, 1, 5, 4],
                vec![1, 2, 6, 5],
                vec![2, 3, 7, 6],
                vec![3, 0, 4, 7],
            ],
        ),
        1 => {
            let mut p: Vec<Vec3> = [(-r, -r), (r, -r), (r, r), (-r, r)]
                .iter()
                .map(|&(u, v)| at(u, 0.0, v))
                .collect();
            p.push(at(0.0, h, 0.0));
            (
                p,
                vec![
                    vec![0, 3, 2, 1],
                    vec![0, 1, 4],
                    vec![1, 2, 4],
                    vec![2, 3, 4],
                    vec![3, 0, 4],
                ],
            )
        }
        _ => (
            [-r, r]
                .iter()
                .flat_map(|&v| [at(-r, 0.0, v), at(r, 0.0, v), at(0.0, h, v)])
                .collect(),
            vec![
                vec![0, 2, 1],
                vec![3, 4, 5],
                vec![0, 1, 4, 3],
                vec![1, 2, 5, 4],
                vec![2, 0, 3, 5],
            ],
        ),
    };
    // Every face turned outwards (the solids are convex: away from the centre).
    let centre = points.iter().fold(Vec3::default(), |a, &p| a + p) * (1.0 / points.len() as f64);
    let faces: Vec<Vec<(u32, Option<u32>)>> = faces
        .into_iter()
        .map(|mut f| {
            let corners: Vec<Vec3> = f.iter().map(|&i| points[i as usize]).collect();
            let middle =
                corners.iter().fold(Vec3::default(), |a, &p| a + p) * (1.0 / corners.len() as f64);
            if super::newell_normal(&corners).dot(middle - centre) < 0.0 {
                f.reverse();
            }
            f.into_iter().map(|i| (first + i, None)).collect()
        })
        .collect();
    mesh.positions.extend(points);
    mesh.faces.extend(faces);
}

/// `n` boxes, pyramids and prisms in staggered rows, apart but overlapping in the picture,
/// 640 × 480: the scene of the hidden-line plates.
pub fn boxes(n: usize) -> Scene {
    let mut mesh = Mesh::default();
    // Four to a row, or a square when there are many.
    let per_row = 4.max((n as f64).sqrt().ceil() as usize);
    for k in 0..n.max(1) {
        let (row, col) = ((k / per_row) as f64, (k % per_row) as f64);
        let x = -4.5 + 3.0 * col + 1.5 * (row % 2.0);
        let z = 2.0 - 2.6 * row;
        let h = 1.2 + 0.9 * ((k * 7) % 5) as f64 / 4.0;
        let yaw = 0.35 + 0.5 * k as f64;
        add_solid(&mut mesh, k % 3, (x, z), 1.7, h, yaw);
    }
    let rows = n.max(1).div_ceil(per_row) as f64;
    Scene {
        name: format!("{n} boxes, pyramids and prisms"),
        image: ImageSpec {
            width: 640,
            height: 480,
            samples_per_pixel: 1,
        },
        camera: Camera {
            eye: vec3(5.0, 6.5, 11.0),
            look_at: vec3(0.75, 0.6, 2.0 - 1.3 * (rows - 1.0)),
            up: vec3(0.0, 1.0, 0.0),
            projection: Projection::Perspective { vfov_deg: 44.0 },
        },
        render: RenderSettings {
            background: vec3(1.0, 1.0, 1.0),
            ambient_light: vec3(1.0, 1.0, 1.0),
            ..RenderSettings::default()
        },
        lights: vec![PointLight {
            position: vec3(6.0, 12.0, 8.0),
            color: vec3(0.9, 0.9, 0.9),
        }],
        materials: vec![(
            "paper".into(),
            material(vec3(0.9, 0.88, 0.8), 0.3, 0.7, 0.0, 1.0, 0.0),
        )],
        objects: vec![object(ObjectKind::Mesh {
            file: "boxes.obj".into(),
            smooth: false,
            material: 0,
            mesh: Arc::new(mesh),
        })],
        base: Default::default(),
        animation: None,
    }
}

/// [`boxes`] of five on a ground plane, a slab floating over two of them (a second mesh),
/// the light to the left and low: every solid casts on the ground, the slab on the solids.
pub fn shadows() -> Scene {
    let mut scene = boxes(5);
    scene.name = "solids and a slab over a ground plane".into();
    if let ObjectKind::Mesh { file, .. } = &mut scene.objects[0].kind {
        *file = "shadow-solids.obj".into();
    }
    let mut slab = Mesh::default();
    add_solid(&mut slab, 0, (-1.4, 2.0), 3.2, 0.15, 0.2);
    for p in &mut slab.positions {
        p.y += 2.9;
    }
    scene.objects.push(object(ObjectKind::Mesh {
        file: "shadow-slab.obj".into(),
        smooth: false,
        material: 0,
        mesh: Arc::new(slab),
    }));
    scene.objects.push(object(ObjectKind::Plane {
        point: vec3(0.0, 0.0, 0.0),
        normal: vec3(0.0, 1.0, 0.0),
        material: 1,
        checker: None,
    }));
    scene.materials.push((
        "ground".into(),
        material(vec3(0.75, 0.78, 0.72), 0.3, 0.7, 0.0, 1.0, 0.0),
    ));
    scene.lights[0].position = vec3(-6.0, 9.0, 9.0);
    scene.render.background = vec3(0.85, 0.9, 1.0);
    scene
}
