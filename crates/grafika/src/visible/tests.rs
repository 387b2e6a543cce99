use super::*;
use crate::math::{vec3, Vec3};
use crate::scene::{ObjectKind, Scene};
use proptest::prelude::*;

/// A scene of flat-coloured polygons, each in its own colour ([`crate::scene::random::flat`]).
fn flat_scene(polygons: Vec<Vec<Vec3>>, width: u32, height: u32) -> Scene {
    let colors = crate::scene::random::palette(polygons.len());
    let polygons = polygons
        .into_iter()
        .enumerate()
        .map(|(k, p)| (p, k))
        .collect();
    crate::scene::random::flat(polygons, &colors, width, height)
}

/// The nearest polygon at each pixel centre, computed here without the library's camera or
/// intersection code: the ray by the format's formulas, each triangle by Möller–Trumbore in f64.
fn brute_force(scene: &Scene, width: u32, height: u32) -> Vec<Option<usize>> {
    let c = &scene.camera;
    let f = {
        let d = c.look_at - c.eye;
        d * (1.0 / d.length())
    };
    let r = {
        let d = f.cross(c.up);
        d * (1.0 / d.length())
    };
    let u = r.cross(f);
    let crate::scene::camera::Projection::Perspective { vfov_deg } = c.projection else {
        unreachable!()
    };
    let sy = (vfov_deg.to_radians() / 2.0).tan();
    let sx = sy * f64::from(width) / f64::from(height);
    let mut out = Vec::new();
    for j in 0..height {
        for i in 0..width {
            let x = (2.0 * (f64::from(i) + 0.5) / f64::from(width) - 1.0) * sx;
            let y = (1.0 - 2.0 * (f64::from(j) + 0.5) / f64::from(height)) * sy;
            let d = f + r * x + u * y;
            let d = d * (1.0 / d.length());
            let mut best = (f64::INFINITY, None);
            for (k, o) in scene.objects.iter().enumerate() {
                let ObjectKind::Polygon { vertices: v, .. } = &o.kind else {
                    unreachable!()
                };
                for t in 1..v.len() - 1 {
                    let (e1, e2) = (v[t] - v[0], v[t + 1] - v[0]);
                    let p = d.cross(e2);
                    let det = e1.dot(p);
                    if det.abs() < 1e-15 {
                        continue;
                    }
                    let s = c.eye - v[0];
                    let a = s.dot(p) / det;
                    let q = s.cross(e1);
                    let b = d.dot(q) / det;
                    let tt = e2.dot(q) / det;
                    if a >= 0.0 && b >= 0.0 && a + b <= 1.0 && tt > 1e-6 && tt < best.0 {
                        best = (tt, Some(k));
                    }
                }
            }
            out.push(best.1);
        }
    }
    out
}

fn fixed_scene() -> Scene {
    flat_scene(
        vec![
            // A large square, a triangle through it, a quad in front, one half behind the eye.
            vec![
                vec3(-2.0, -2.0, 0.0),
                vec3(2.0, -2.0, 0.0),
                vec3(2.0, 2.0, 0.0),
                vec3(-2.0, 2.0, 0.0),
            ],
            vec![
                vec3(-1.5, -1.0, -1.0),
                vec3(1.5, -0.5, 1.0),
                vec3(0.0, 1.8, 0.5),
            ],
            vec![
                vec3(0.5, 0.2, 2.0),
                vec3(1.5, 0.2, 2.0),
                vec3(1.5, 1.2, 2.5),
                vec3(0.5, 1.2, 2.5),
            ],
            vec![
                vec3(-2.0, -1.0, 8.0),
                vec3(-0.5, -1.5, 3.0),
                vec3(-1.2, 0.2, 3.0),
            ],
        ],
        96,
        72,
    )
}

#[test]
fn ray_casting_matches_a_brute_force_computation() {
    let scene = fixed_scene();
    let (w, h) = (96, 72);
    let reference = brute_force(&scene, w, h);
    let r = render(&scene, Algorithm::RayCast, w, h).unwrap();
    let differ = reference
        .iter()
        .zip(&r.visibility.hits)
        .filter(|(a, b)| a.map(|k| k as u32) != b.map(|h| h.surface))
        .count();
    // Exactly on a shared edge the two inside tests may choose differently.
    assert!(differ <= 2, "{differ} pixels differ");
    let seen: std::collections::HashSet<_> = reference.iter().flatten().collect();
    assert_eq!(seen.len(), 4, "every polygon is seen somewhere");
}

/// Whether an edge of a projected facet crosses the 3×3-pixel square about the centre of pixel
/// (i, j): then the neighbourhood may see two surfaces, though no ray-cast pixel centre in it
/// shows the second (a sliver thinner than a pixel).
fn edge_near(polygons: &[screen::ScreenPolygon], i: u32, j: u32) -> bool {
    let (cx, cy) = (f64::from(i) + 0.5, f64::from(j) + 0.5);
    let square = crate::clip::Window {
        x_min: cx - 1.5,
        y_min: cy - 1.5,
        x_max: cx + 1.5,
        y_max: cy + 1.5,
    };
    polygons.iter().any(|p| {
        (0..p.points.len()).any(|k| {
            let (a, b) = (p.points[k], p.points[(k + 1) % p.points.len()]);
            let (a, b) = (crate::math::vec2(a.x, a.y), crate::math::vec2(b.x, b.y));
            crate::clip::line::liang_barsky(a, b, &square).0.is_some()
        })
    })
}

/// Compares `algorithm`'s picture with ray casting's: equal wherever the 3×3 neighbourhood
/// sees one surface only (ray casting shows one surface at all nine pixel centres and no facet
/// edge crosses the neighbourhood), and at most 0.5 % of all pixels different.
fn agrees_with_ray_casting(scene: &Scene, algorithm: Algorithm) -> std::result::Result<(), String> {
    let (w, h) = (scene.image.width, scene.image.height);
    let reference = render(scene, Algorithm::RayCast, w, h).unwrap();
    let other = render(scene, algorithm, w, h).unwrap();
    let view = scene.camera.view(w, h);
    let facets = crate::scene::tessellate::facets(&scene.surfaces(), &view);
    let (polygons, _) = screen::project(&facets, &view, &mut Stats::default());
    let (mut differ, mut interior_differ) = (0, 0);
    for j in 0..h {
        for i in 0..w {
            let a = reference.image.get(i as i32, (h - 1 - j) as i32);
            let b = other.image.get(i as i32, (h - 1 - j) as i32);
            if a == b {
                continue;
            }
            differ += 1;
            let centre = reference.visibility.at(i, j).map(|x| x.surface);
            let one = (-1..=1).all(|dj: i32| {
                (-1..=1).all(|di: i32| {
                    let (x, y) = (i as i32 + di, j as i32 + dj);
                    x < 0
                        || y < 0
                        || x >= w as i32
                        || y >= h as i32
                        || reference
                            .visibility
                            .at(x as u32, y as u32)
                            .map(|x| x.surface)
                            == centre
                })
            });
            if one && !edge_near(&polygons, i, j) {
                interior_differ += 1;
            }
        }
    }
    let limit = (w * h) as usize / 200;
    if interior_differ > 0 || differ > limit {
        // The scene, to look at with `grafika render`.
        let path =
            std::env::temp_dir().join(format!("grafika-disagreement-{}.json", algorithm.name()));
        let _ = std::fs::write(&path, scene.to_json());
        return Err(format!(
            "{}: {differ} pixels differ (limit {limit}), {interior_differ} inside one surface; \
             the scene is {}; counters:\n{}",
            algorithm.name(),
            path.display(),
            other.stats
        ));
    }
    Ok(())
}

#[test]
fn every_algorithm_agrees_on_the_fixed_scene() {
    let scene = fixed_scene();
    for a in Algorithm::ALL {
        agrees_with_ray_casting(&scene, a).unwrap();
    }
}

#[test]
fn every_algorithm_agrees_on_the_mesh_scene() {
    // OBJ meshes read from the file beside the scene, flat and smooth, under group transforms.
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenes/meshes.json");
    let mut scene = Scene::load(path).unwrap();
    scene.image.width = 180;
    scene.image.height = 120;
    let surfaces = scene.surfaces();
    let crate::scene::Shape::Mesh(m) = &surfaces[2].shape else {
        panic!("{:?}", surfaces[2].shape)
    };
    assert_eq!(m.triangles.len(), 8);
    assert_eq!(m.corner_normals.len(), 8, "smooth: corner normals");
    for a in Algorithm::ALL {
        agrees_with_ray_casting(&scene, a).unwrap();
    }
}

#[test]
fn every_algorithm_agrees_on_the_example_scene() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenes/spheres.json");
    let mut scene = Scene::load(path).unwrap();
    scene.image.width = 160;
    scene.image.height = 120;
    for a in Algorithm::ALL {
        agrees_with_ray_casting(&scene, a).unwrap();
    }
}

/// A random polygon: a triangle or a convex quad about a centre, of any size from tiny to huge,
/// any orientation; some reach behind the eye.
fn polygon() -> impl Strategy<Value = Vec<Vec3>> {
    (
        (-3.0..3.0f64, -3.0..3.0f64, -4.0..5.5f64),
        prop_oneof![Just(0.05), 0.3..2.0f64, Just(40.0)],
        (
            0.0..std::f64::consts::TAU,
            -1.0..1.0f64,
            0.0..std::f64::consts::TAU,
        ),
        prop::bool::ANY,
    )
        .prop_map(|((x, y, z), size, (a, b, spin), quad)| {
            let c = vec3(x, y, z);
            let n = vec3(b.acos().sin() * a.cos(), b.acos().sin() * a.sin(), b);
            let t = n
                .cross(if n.x.abs() < 0.9 {
                    vec3(1.0, 0.0, 0.0)
                } else {
                    vec3(0.0, 1.0, 0.0)
                })
                .normalized()
                .unwrap();
            let s = n.cross(t);
            let k = if quad { 4 } else { 3 };
            (0..k)
                .map(|i| {
                    let ang = spin + std::f64::consts::TAU * i as f64 / k as f64;
                    c + (t * ang.cos() + s * ang.sin()) * size
                })
                .collect()
        })
}

/// Random scenes: independent polygons (which interpenetrate and overlap cyclically as they
/// fall), plus pairs sharing an edge.
fn scene() -> impl Strategy<Value = Scene> {
    (
        prop::collection::vec(polygon(), 1..12),
        prop::collection::vec(polygon(), 0..3),
    )
        .prop_map(|(mut ps, pairs)| {
            for p in pairs {
                // The triangle on the other side of the first edge.
                let (a, b) = (p[0], p[1]);
                let mid = (a + b) * 0.5;
                let away = mid + (mid - p[2]) * 0.8 + vec3(0.0, 0.0, 0.3);
                ps.push(p.clone());
                ps.push(vec![b, a, away]);
            }
            flat_scene(ps, 64, 48)
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]
    #[test]
    fn every_algorithm_agrees_with_ray_casting(scene in scene()) {
        for a in Algorithm::ALL {
            if a != Algorithm::RayCast {
                prop_assert!(agrees_with_ray_casting(&scene, a).is_ok(), "{}", agrees_with_ray_casting(&scene, a).unwrap_err());
            }
        }
    }
}

#[test]
fn counters_name_what_was_done() {
    let scene = fixed_scene();
    let r = render(&scene, Algorithm::RayCast, 96, 72).unwrap();
    assert_eq!(r.stats.get("rays cast"), 96 * 72);
    let z = render(&scene, Algorithm::ZBuffer, 96, 72).unwrap();
    assert_eq!(z.stats.get("polygons in"), 4);
    assert!(z.stats.get("triangles") >= 6);
    assert!(z.stats.to_string().contains("overdraw %: "));
}

#[test]
fn an_empty_scene_is_background_everywhere() {
    let scene = flat_scene(vec![], 20, 10);
    for a in Algorithm::ALL {
        let r = render(&scene, a, 20, 10).unwrap();
        assert!(
            r.visibility.hits.iter().all(Option::is_none),
            "{}",
            a.name()
        );
    }
    assert!(render(&scene, Algorithm::RayCast, 0, 10).is_err());
    // Warnock decides the whole empty picture at its first area.
    let r = render(&scene, Algorithm::Warnock, 20, 10).unwrap();
    assert_eq!(r.stats.get("areas visited"), 1);
    assert_eq!(r.stats.get("empty areas"), 1);
}

/// Three bars round a triangle, each lying over the next at one corner and under the previous
/// at another: no order of the three paints them right (the course's cyclic overlap).
fn cyclic_triple() -> Scene {
    let corner = |k: usize| {
        let a = std::f64::consts::TAU * k as f64 / 3.0 + 0.3;
        vec3(1.8 * a.cos(), 1.8 * a.sin(), 0.0)
    };
    let bars = (0..3)
        .map(|k| {
            let (a, b) = (corner(k), corner(k + 1));
            let u = (b - a) * (1.0 / (b - a).length());
            let n = vec3(-u.y, u.x, 0.0) * 0.25;
            let (s, e) = (a - u * 0.6, b + u * 0.6);
            // Near at the start, far at the end.
            let (s, e) = (s + vec3(0.0, 0.0, 0.5), e - vec3(0.0, 0.0, 0.5));
            vec![s - n, e - n, e + n, s + n]
        })
        .collect();
    flat_scene(bars, 120, 90)
}

#[test]
fn a_cyclic_triple_needs_a_split_and_comes_out_right() {
    let scene = cyclic_triple();
    let r = render(&scene, Algorithm::DepthSort, 120, 90).unwrap();
    // Split by a cycle's marks, or because the bars' planes cut each other.
    let splits = r.stats.get("loop-breaks") + r.stats.get("interpenetration splits");
    assert!(splits >= 1, "{}", r.stats);
    assert_eq!(r.stats.get("unresolved"), 0, "{}", r.stats);
    assert!(r.stats.get("polygons after splits") > 3);
    for a in Algorithm::ALL {
        agrees_with_ray_casting(&scene, a).unwrap();
    }
    // Each bar is seen, and each covers another somewhere.
    let seen: std::collections::HashSet<_> = r
        .visibility
        .hits
        .iter()
        .flatten()
        .map(|h| h.surface)
        .collect();
    assert_eq!(seen.len(), 3);
}

#[test]
fn polygons_that_do_not_overlap_need_no_swap_or_split() {
    // A 4 × 4 grid of small squares at different depths, none covering another.
    let squares = (0..16)
        .map(|k| {
            let (x, y, z) = (
                (k % 4) as f64 - 1.5,
                (k / 4) as f64 - 1.5,
                -(k as f64) * 0.2,
            );
            let d = 0.3;
            vec![
                vec3(x - d, y - d, z),
                vec3(x + d, y - d, z + 0.1),
                vec3(x + d, y + d, z + 0.1),
                vec3(x - d, y + d, z),
            ]
        })
        .collect();
    let scene = flat_scene(squares, 120, 90);
    let r = render(&scene, Algorithm::DepthSort, 120, 90).unwrap();
    for k in [
        "swaps",
        "loop-breaks",
        "interpenetration splits",
        "unresolved",
    ] {
        assert_eq!(r.stats.get(k), 0, "{k}: {}", r.stats);
    }
    assert_eq!(r.stats.get("polygons after splits"), 16);
}

#[test]
fn extreme_scenes_render_in_bounded_time_without_panicking() {
    // The largest accepted magnitudes, a tiny polygon, an eye inside a sphere, a plane almost
    // through the eye, a squashed ellipsoid, a light far away with a huge exponent.
    let text = r#"{ "schema": "grafika-scene/1", "image": {"width": 32, "height": 24},
      "camera": {"eye": [0, 0, 6], "look_at": [0, 0, 0], "up": [0, 1, 0], "vfov_deg": 50},
      "render": {"ambient_light": [1, 1, 1]},
      "lights": [{"type": "point", "position": [1e99, 1e99, 1e99], "color": [1, 1, 1]}],
      "materials": {"a": {"color": [1, 0, 0], "ka": 1, "kd": 1, "ks": 1, "shininess": 1e99}},
      "objects": [
        {"type": "polygon", "material": "a", "vertices": [[-1e99, -1e99, 0], [1e99, -1e99, 0], [1e99, 1e99, 0]]},
        {"type": "polygon", "material": "a", "vertices": [[-1e-30, -1e-30, 1], [1e-30, -1e-30, 1], [1e-30, 1e-30, 1]]},
        {"type": "sphere", "material": "a", "center": [1e99, 0, 0], "radius": 1e99},
        {"type": "sphere", "material": "a", "center": [0, 0, 6], "radius": 0.5},
        {"type": "plane", "material": "a", "point": [0, -1e-12, 6], "normal": [0, 1, 1e-30]},
        {"type": "group", "transform": [100, 0, 0, 0, 0, 0.01, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1],
         "objects": [{"type": "sphere", "material": "a", "center": [0, 0, 0], "radius": 1}]}
      ]}"#;
    let scene = Scene::from_json(text, std::path::Path::new(".")).unwrap();
    for a in Algorithm::ALL {
        let start = std::time::Instant::now();
        let r = render(&scene, a, 32, 24).unwrap();
        assert_eq!(r.visibility.hits.len(), 32 * 24);
        // Generous: the point is that it ends (a hang or a quadratic blow-up would not).
        assert!(start.elapsed().as_secs() < 60, "{}", a.name());
    }
}

#[test]
fn every_algorithm_agrees_with_an_orthographic_camera() {
    let mut scene = fixed_scene();
    scene.camera.projection = crate::scene::camera::Projection::Orthographic { height: 5.0 };
    for a in Algorithm::ALL {
        agrees_with_ray_casting(&scene, a).unwrap();
    }
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenes/spheres.json");
    let mut scene = Scene::load(path).unwrap();
    scene.camera.projection = crate::scene::camera::Projection::Orthographic { height: 4.0 };
    scene.image.width = 160;
    scene.image.height = 120;
    for a in Algorithm::ALL {
        agrees_with_ray_casting(&scene, a).unwrap();
    }
}

#[test]
fn the_z_buffer_counts_its_depth_tests() {
    let square = |z: f64| {
        vec![
            vec3(-1.0, -1.0, z),
            vec3(1.0, -1.0, z),
            vec3(1.0, 1.0, z),
            vec3(-1.0, 1.0, z),
        ]
    };
    let one = render(
        &flat_scene(vec![square(0.0)], 96, 72),
        Algorithm::ZBuffer,
        96,
        72,
    )
    .unwrap();
    let covered = one.visibility.hits.iter().flatten().count() as u64;
    assert!(covered > 500);
    // Each covered pixel centre is one depth test; the count's edge rule may differ from the
    // pipeline's on a few edge pixels.
    let tests = one.stats.get("depth tests");
    assert!(tests.abs_diff(covered) <= 8, "{tests} against {covered}");
    // The same square twice, one behind the other: twice the tests, overdraw about 200 %.
    let two = render(
        &flat_scene(vec![square(0.0), square(-0.5)], 96, 72),
        Algorithm::ZBuffer,
        96,
        72,
    )
    .unwrap();
    let behind_covered = {
        let b = render(
            &flat_scene(vec![square(-0.5)], 96, 72),
            Algorithm::ZBuffer,
            96,
            72,
        )
        .unwrap();
        b.stats.get("depth tests")
    };
    assert_eq!(two.stats.get("depth tests"), tests + behind_covered);
    let overdraw = two.stats.get("overdraw %");
    assert!((170..=200).contains(&overdraw), "{overdraw}");
}
