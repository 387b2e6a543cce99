use std::sync::Arc;

use super::*;
use crate::math::{vec3, Vec3};
use crate::scene::camera::{Camera, Projection};
use crate::scene::obj::Mesh;
use crate::scene::{ImageSpec, Material, Object, ObjectKind, PointLight, RenderSettings, Surface};
use crate::transform::d3;

/// A box of half-sizes `h`, turned by `axis`/`angle`, centred at `c`.
pub(super) fn cuboid(h: Vec3, axis: Vec3, angle: f64, c: Vec3) -> Mesh {
    let m = d3::rotate(angle, axis).unwrap();
    let positions: Vec<Vec3> = (0..8)
        .map(|i| {
            let s = |b: usize, v: f64| if i & b != 0 { v } else { -v };
            m.transform_direction(vec3(s(1, h.x), s(2, h.y), s(4, h.z))) + c
        })
        .collect();
    let quads = [
        [0, 2, 3, 1],
        [4, 5, 7, 6],
        [0, 1, 5, 4],
        [2, 6, 7, 3],
        [0, 4, 6, 2],
        [1, 3, 7, 5],
    ];
    Mesh {
        positions,
        normals: Vec::new(),
        faces: quads
            .iter()
            .map(|q| q.iter().map(|&i| (i as u32, None)).collect())
            .collect(),
    }
}

struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
}

/// Random boxes and slabs at random poses floating over a ground plane, one point light.
pub(super) fn scene(seed: u64) -> Scene {
    let mut rng = Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1);
    let material = Material {
        color: vec3(0.8, 0.8, 0.8),
        ka: 0.2,
        kd: 0.8,
        ks: 0.0,
        shininess: 1.0,
        kr: 0.0,
        kt: 0.0,
        ior: 1.0,
    };
    let mut objects = vec![Object {
        name: Some("ground".into()),
        kind: ObjectKind::Plane {
            point: vec3(0.0, 0.0, 0.0),
            normal: vec3(0.0, 1.0, 0.0),
            material: 0,
            checker: None,
        },
    }];
    for k in 0..6 {
        let slab = k % 2 == 1;
        let h = if slab {
            vec3(rng.range(0.6, 1.2), 0.06, rng.range(0.5, 1.0))
        } else {
            vec3(
                rng.range(0.3, 0.7),
                rng.range(0.3, 0.7),
                rng.range(0.3, 0.7),
            )
        };
        let c = vec3(
            rng.range(-3.0, 3.0),
            rng.range(1.5, 3.5),
            rng.range(-2.5, 2.5),
        );
        let axis = vec3(rng.next() - 0.5, rng.next() - 0.5, rng.next() - 0.5 + 1e-3);
        let mesh = cuboid(h, axis, rng.range(0.0, 6.3), c);
        objects.push(Object {
            name: Some(format!("solid {k}")),
            kind: ObjectKind::Mesh {
                file: format!("solid{k}.obj"),
                smooth: false,
                material: 0,
                mesh: Arc::new(mesh),
            },
        });
    }
    Scene {
        name: "shadow test".into(),
        image: ImageSpec {
            width: 320,
            height: 240,
            samples_per_pixel: 1,
        },
        camera: Camera {
            eye: vec3(0.0, 9.0, 12.0),
            look_at: vec3(0.0, 0.5, 0.0),
            up: vec3(0.0, 1.0, 0.0),
            projection: Projection::Perspective { vfov_deg: 45.0 },
        },
        render: RenderSettings::default(),
        lights: vec![PointLight {
            position: vec3(rng.range(-2.0, 2.0), 9.0, rng.range(-2.0, 2.0)),
            color: vec3(1.0, 1.0, 1.0),
        }],
        materials: vec![("grey".into(), material)],
        objects,
        base: Default::default(),
        animation: None,
    }
}

/// The scene's surfaces, what the z-buffer sees of them at `w × h`, and its counters.
pub(super) fn seen(scene: &Scene, w: u32, h: u32) -> (Vec<Surface>, Visibility, Stats) {
    let surfaces = scene.surfaces();
    let mut stats = Stats::default();
    let vis = visible::visibility(
        scene,
        &surfaces,
        visible::Algorithm::ZBuffer,
        w,
        h,
        &mut stats,
    )
    .unwrap();
    (surfaces, vis, stats)
}

/// Per pixel, the distance (in pixels, 8-connected steps) to the nearest pixel where the
/// reference mask changes between neighbours.
pub(super) fn distance_to_edges(m: &Mask) -> Vec<u32> {
    let (w, h) = (m.width as i64, m.height as i64);
    let mut d = vec![u32::MAX; (w * h) as usize];
    let mut queue = std::collections::VecDeque::new();
    for j in 0..h {
        for i in 0..w {
            let s = m.shadowed(i as u32, j as u32, 0);
            let edge = [(1, 0), (-1, 0), (0, 1), (0, -1)].iter().any(|&(di, dj)| {
                let (x, y) = (i + di, j + dj);
                x >= 0 && y >= 0 && x < w && y < h && m.shadowed(x as u32, y as u32, 0) != s
            });
            if edge {
                d[(j * w + i) as usize] = 0;
                queue.push_back((i, j));
            }
        }
    }
    while let Some((i, j)) = queue.pop_front() {
        let here = d[(j * w + i) as usize];
        for dj in -1..=1 {
            for di in -1..=1 {
                let (x, y) = (i + di, j + dj);
                if x >= 0 && y >= 0 && x < w && y < h && d[(y * w + x) as usize] == u32::MAX {
                    d[(y * w + x) as usize] = here + 1;
                    queue.push_back((x, y));
                }
            }
        }
    }
    d
}

/// The shadow map's aliasing at pixel (i, j), in pixels: the footprint of one texel on the
/// receiver (2z/n along the face's axis, stretched by 1/cos of the light's incidence) over the
/// pixel's footprint at that depth.
fn texels_in_pixels(scene: &Scene, visibility: &Visibility, n: u32, i: u32, j: u32) -> f64 {
    let surfaces = scene.surfaces();
    let view = scene.camera.view(visibility.width, visibility.height);
    let Some(hit) = visibility.at(i, j) else {
        return 0.0;
    };
    let ray = view.ray(i, j);
    let s = &surfaces[hit.surface as usize];
    let Some(t) = s.locate(&ray, hit.face as usize) else {
        return 0.0;
    };
    let p = shading::surface_point(scene, s, hit.face as usize, &ray, t);
    let d = p.p - scene.lights[0].position;
    let z = d.x.abs().max(d.y.abs()).max(d.z.abs());
    let cos = (d * (1.0 / d.length())).dot(p.n).abs().max(0.2);
    let texel = 2.0 * z / f64::from(n) / cos;
    let pixel = 2.0 * view.sy * view.to_eye(p.p).z / f64::from(visibility.height);
    texel / pixel
}

#[test]
fn shadow_maps_agree_with_shadow_rays_within_their_aliasing() {
    for seed in 0..3 {
        let scene = scene(seed);
        let (surfaces, vis, mut stats) = seen(&scene, 320, 240);
        let want = reference(&scene, &surfaces, &vis);
        let edges = distance_to_edges(&want);
        let shadowed = want.s.iter().filter(|&&s| s < 0.5).count();
        assert!(shadowed > 2000, "the scene casts shadows: {shadowed}");
        let mut wrong_at = Vec::new();
        for n in [256u32, 2048] {
            let options = Options {
                map_size: n,
                ..Options::default()
            };
            let got = mask(&scene, &surfaces, &vis, Method::Map, &options, &mut stats).unwrap();
            let mut wrong = 0;
            for j in 0..240 {
                for i in 0..320 {
                    if got.shadowed(i, j, 0) == want.shadowed(i, j, 0) {
                        continue;
                    }
                    wrong += 1;
                    let allowed = 2.0 * texels_in_pixels(&scene, &vis, n, i, j) + 1.5;
                    let d = f64::from(edges[(j * 320 + i) as usize]);
                    assert!(
                        d <= allowed,
                        "seed {seed}, map {n}: pixel ({i}, {j}) differs {d} px from a shadow edge (allowed {allowed:.1})"
                    );
                }
            }
            wrong_at.push(wrong);
        }
        assert!(wrong_at[1] < wrong_at[0], "seed {seed}: {wrong_at:?}");
    }
}

#[test]
fn every_method_renders_and_bad_maps_are_refused() {
    let scene = scene(7);
    for m in Method::ALL {
        let (_, mask) = render(
            &scene,
            visible::Algorithm::ZBuffer,
            m,
            64,
            48,
            &Options::default(),
        )
        .unwrap();
        assert_eq!(mask.s.len(), 64 * 48, "{m:?}");
        assert_eq!(Method::from_name(m.name()), Some(m));
    }
    for bad in [
        Options {
            map_size: 0,
            ..Options::default()
        },
        Options {
            map_size: 1 << 20,
            ..Options::default()
        },
        Options {
            bias: f64::NAN,
            ..Options::default()
        },
        Options {
            slope_bias: -1.0,
            ..Options::default()
        },
    ] {
        assert!(render(
            &scene,
            visible::Algorithm::ZBuffer,
            Method::Map,
            64,
            48,
            &bad
        )
        .is_err());
    }
    // No shadows: the same picture as the plain visible-surface render.
    let (r, _) = render(
        &scene,
        visible::Algorithm::ZBuffer,
        Method::None,
        64,
        48,
        &Options::default(),
    )
    .unwrap();
    let plain = visible::render(&scene, visible::Algorithm::ZBuffer, 64, 48).unwrap();
    assert_eq!(r.image, plain.image);
    // Shadows darken: fewer bright pixels with the map than without.
    let (s, m) = render(
        &scene,
        visible::Algorithm::ZBuffer,
        Method::Map,
        64,
        48,
        &Options::default(),
    )
    .unwrap();
    let sum = |c: &crate::Canvas| c.pixels().iter().map(|p| u64::from(p.r)).sum::<u64>();
    assert!(sum(&s.image) < sum(&r.image));
    assert!(m.s.contains(&0.0));
    // A light inside a box: everything outside it is dark, nothing panics.
    let mut inside = scene.clone();
    inside.lights[0].position = match &inside.surfaces()[1].shape {
        crate::scene::Shape::Mesh(mesh) => {
            mesh.positions.iter().fold(Vec3::default(), |a, &p| a + p) * (1.0 / 8.0)
        }
        _ => unreachable!(),
    };
    let (_, m) = render(
        &inside,
        visible::Algorithm::ZBuffer,
        Method::Map,
        64,
        48,
        &Options::default(),
    )
    .unwrap();
    assert!(m.s.iter().filter(|&&x| x == 0.0).count() > 64 * 48 / 2);
}

/// The ground pixels of a rendered scene: (i, j, point on the ground).
pub(super) fn ground_points(scene: &Scene, vis: &Visibility) -> Vec<(u32, u32, Vec3)> {
    let surfaces = scene.surfaces();
    let view = scene.camera.view(vis.width, vis.height);
    let mut out = Vec::new();
    for j in 0..vis.height {
        for i in 0..vis.width {
            if vis.at(i, j).is_some_and(|h| h.surface == 0) {
                let ray = view.ray(i, j);
                let t = surfaces[0].locate(&ray, 0).unwrap();
                out.push((i, j, ray.at(t)));
            }
        }
    }
    out
}

#[test]
fn projected_shadows_fall_where_the_projected_vertices_say() {
    let mut scene = scene(11);
    scene.objects.truncate(2); // the ground and one box
    let light = scene.lights[0].position;
    let crate::scene::Shape::Mesh(mesh) = &scene.surfaces()[1].shape else {
        unreachable!()
    };
    // Brute force: each vertex projected through the light onto y = 0; the shadow of a convex
    // solid is the convex hull of those points.
    let pts: Vec<(f64, f64)> = mesh
        .positions
        .iter()
        .map(|&p| {
            let t = light.y / (light.y - p.y);
            let x = light + (p - light) * t;
            (x.x, x.z)
        })
        .collect();
    let inside = |q: (f64, f64)| {
        // Inside the hull: on the same side of every hull edge; the hull by gift wrapping.
        let mut hull = Vec::new();
        let start = (0..pts.len())
            .min_by(|&a, &b| pts[a].partial_cmp(&pts[b]).unwrap())
            .unwrap();
        let mut p = start;
        loop {
            hull.push(pts[p]);
            let mut q2 = (p + 1) % pts.len();
            for r in 0..pts.len() {
                let (a, b, c) = (pts[p], pts[q2], pts[r]);
                if (b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0) < 0.0 {
                    q2 = r;
                }
            }
            p = q2;
            if p == start || hull.len() > pts.len() {
                break;
            }
        }
        let n = hull.len();
        (0..n).all(|k| {
            let (a, b) = (hull[k], hull[(k + 1) % n]);
            (b.0 - a.0) * (q.1 - a.1) - (b.1 - a.1) * (q.0 - a.0) >= 0.0
        })
    };
    let (surfaces, vis, mut stats) = seen(&scene, 320, 240);
    let got = mask(
        &scene,
        &surfaces,
        &vis,
        Method::Projected,
        &Options::default(),
        &mut stats,
    )
    .unwrap();
    let ground = ground_points(&scene, &vis);
    let truth: std::collections::HashMap<(u32, u32), bool> = ground
        .iter()
        .map(|&(i, j, p)| ((i, j), inside((p.x, p.z))))
        .collect();
    let mut dark = 0;
    for &(i, j, _) in &ground {
        let want = truth[&(i, j)];
        dark += usize::from(want);
        // Within one pixel of the hull's edge either answer is right.
        let edge = [(1i64, 0i64), (-1, 0), (0, 1), (0, -1)]
            .iter()
            .any(|&(di, dj)| {
                truth
                    .get(&((i as i64 + di) as u32, (j as i64 + dj) as u32))
                    .is_some_and(|&t| t != want)
            });
        if !edge {
            assert_eq!(got.shadowed(i, j, 0), want, "pixel ({i}, {j})");
        }
    }
    assert!(dark > 200, "the box casts a shadow: {dark}");
}

#[test]
fn projected_shadows_agree_with_shadow_rays_on_the_ground() {
    for seed in 0..4 {
        let scene = scene(seed);
        let (surfaces, vis, mut stats) = seen(&scene, 320, 240);
        let want = reference(&scene, &surfaces, &vis);
        let edges = distance_to_edges(&want);
        let got = mask(
            &scene,
            &surfaces,
            &vis,
            Method::Projected,
            &Options::default(),
            &mut stats,
        )
        .unwrap();
        for (i, j, _) in ground_points(&scene, &vis) {
            if edges[(j * 320 + i) as usize] > 1 {
                assert_eq!(
                    got.shadowed(i, j, 0),
                    want.shadowed(i, j, 0),
                    "seed {seed} ({i}, {j})"
                );
            }
        }
        assert!(stats.get("shadow polygons") > 10);
    }
    // The light on the ground plane, and a box above the light: no panic; the box above the
    // light casts nothing on the ground, as the shadow rays agree.
    let mut s = scene(5);
    s.lights[0].position.y = 0.0;
    let (_, m) = render(
        &s,
        visible::Algorithm::ZBuffer,
        Method::Projected,
        64,
        48,
        &Options::default(),
    )
    .unwrap();
    assert_eq!(m.s.len(), 64 * 48);
    let mut s = scene(5);
    s.lights[0].position.y = 1.0;
    let (surfaces, vis, mut stats) = seen(&s, 160, 120);
    let want = reference(&s, &surfaces, &vis);
    let got = mask(
        &s,
        &surfaces,
        &vis,
        Method::Projected,
        &Options::default(),
        &mut stats,
    )
    .unwrap();
    let edges = distance_to_edges(&want);
    for (i, j, _) in ground_points(&s, &vis) {
        if edges[(j * 160 + i) as usize] > 1 {
            assert_eq!(
                got.shadowed(i, j, 0),
                want.shadowed(i, j, 0),
                "low light ({i}, {j})"
            );
        }
    }
}

/// Projected shadows on a tilted wall as well as the ground (a receiving plane in any
/// position): both agree with the shadow rays except within one pixel of a shadow edge.
#[test]
fn projected_shadows_fall_on_a_tilted_plane() {
    let mut s = scene(8);
    s.objects.push(Object {
        name: Some("wall".into()),
        kind: ObjectKind::Plane {
            point: vec3(-4.0, 0.0, 0.0),
            normal: vec3(1.0, 0.25, 0.3).normalized().unwrap(),
            material: 0,
            checker: None,
        },
    });
    s.lights[0].position = vec3(4.0, 6.0, 1.0);
    let (surfaces, vis, mut stats) = seen(&s, 320, 240);
    let wall = surfaces.len() - 1;
    let want = reference(&s, &surfaces, &vis);
    let edges = distance_to_edges(&want);
    let got = mask(
        &s,
        &surfaces,
        &vis,
        Method::Projected,
        &Options::default(),
        &mut stats,
    )
    .unwrap();
    let mut on_wall = 0;
    let mut dark_on_wall = 0;
    for j in 0..240 {
        for i in 0..320 {
            let Some(hit) = vis.at(i, j) else { continue };
            if hit.surface != 0 && hit.surface as usize != wall {
                continue;
            }
            if hit.surface as usize == wall {
                on_wall += 1;
                dark_on_wall += usize::from(want.shadowed(i, j, 0));
            }
            if edges[(j * 320 + i) as usize] > 1 {
                assert_eq!(got.shadowed(i, j, 0), want.shadowed(i, j, 0), "({i}, {j})");
            }
        }
    }
    assert!(
        on_wall > 2000 && dark_on_wall > 200,
        "{on_wall} {dark_on_wall}"
    );
}
