use super::accel::{Accel, Counts, Kind};
use super::*;
use crate::math::{vec3, Vec3};
use crate::scene::intersect::{inside_polygon, moller_trumbore, plane_t};
use proptest::prelude::*;

fn scene(text: &str) -> Scene {
    Scene::from_json(text, std::path::Path::new(".")).unwrap()
}

fn ray(o: Vec3, d: Vec3) -> Ray {
    Ray {
        origin: o,
        dir: d.normalized().unwrap(),
    }
}

/// One sphere under one light, seen head on.
const ONE_SPHERE: &str = r#"{
  "schema": "grafika-scene/1",
  "image": { "width": 64, "height": 48 },
  "camera": { "eye": [0.3, 0.2, 4], "look_at": [0, 0, 0], "up": [0, 1, 0], "vfov_deg": 40 },
  "render": { "background": [0.1, 0.2, 0.3], "ambient_light": [0.5, 0.5, 0.5] },
  "lights": [ { "type": "point", "position": [3, 4, 5], "color": [1, 0.9, 0.8] } ],
  "materials": { "m": { "color": [0.8, 0.3, 0.2], "ka": 0.2, "kd": 0.7, "ks": 0.5, "shininess": 30 } },
  "objects": [ { "type": "sphere", "center": [0.1, -0.1, 0], "radius": 1.2, "material": "m" } ]
}"#;

#[test]
fn a_single_sphere_is_the_closed_form_at_every_pixel() {
    let s = scene(ONE_SPHERE);
    let r = render(&s, 64, 48, &Options::default(), crate::visible::NO_PROGRESS).unwrap();
    // The same picture from the formulas themselves: the camera of the format, the sphere's
    // quadratic with unit direction (t = −b − √(b² − c)), the Phong sum with S = 1 (a convex
    // sphere does not shadow the points that face the light).
    let (eye, center, radius) = (vec3(0.3, 0.2, 4.0), vec3(0.1, -0.1, 0.0), 1.2);
    let (lp, il) = (vec3(3.0, 4.0, 5.0), vec3(1.0, 0.9, 0.8));
    let (c, ia) = (vec3(0.8, 0.3, 0.2), Vec3::splat(0.5));
    let f = (vec3(0.0, 0.0, 0.0) - eye).normalized().unwrap();
    let right = f.cross(vec3(0.0, 1.0, 0.0)).normalized().unwrap();
    let up = right.cross(f);
    let sy = 20f64.to_radians().tan();
    let sx = sy * 64.0 / 48.0;
    let mut hits = 0;
    for j in 0..48u32 {
        for i in 0..64u32 {
            let x = (2.0 * (f64::from(i) + 0.5) / 64.0 - 1.0) * sx;
            let y = (1.0 - 2.0 * (f64::from(j) + 0.5) / 48.0) * sy;
            let d = (f + right * x + up * y).normalized().unwrap();
            let oc = eye - center;
            let b = oc.dot(d);
            let disc = b * b - (oc.dot(oc) - radius * radius);
            let expected = if disc < 0.0 {
                vec3(0.1, 0.2, 0.3)
            } else {
                hits += 1;
                let p = eye + d * (-b - disc.sqrt());
                let n = (p - center) * (1.0 / radius);
                let l = (lp - p).normalized().unwrap();
                let mut out = c.mul_elem(ia) * 0.2;
                let nl = n.dot(l);
                if nl > 1e-10 {
                    let refl = n * (2.0 * nl) - l;
                    let spec = 0.5 * refl.dot(-d).max(0.0).powf(30.0);
                    out = out + (c * (0.7 * nl) + Vec3::splat(spec)).mul_elem(il);
                }
                out
            };
            let e = shade::to_rgba8(expected);
            let got = r.image.get(i as i32, 47 - j as i32).unwrap();
            for (a, b) in [(got.r, e.r), (got.g, e.g), (got.b, e.b)] {
                assert!(a.abs_diff(b) <= 1, "pixel ({i}, {j}): {got:?} vs {e:?}");
            }
        }
    }
    assert!(hits > 500, "the sphere fills part of the picture ({hits})");
    assert_eq!(r.counts.camera, 64 * 48);
    assert_eq!(r.counts.reflected + r.counts.refracted, 0);
}

/// Two parallel mirror planes and a camera between them looking up at 45°: every ray bounces
/// between them for ever.
fn mirrors(kr: f64, ka: f64, max_depth: u32) -> Scene {
    scene(&format!(
        r#"{{
  "schema": "grafika-scene/1",
  "image": {{ "width": 8, "height": 8 }},
  "camera": {{ "eye": [0, 1, 0], "look_at": [1, 2, 0], "up": [0, 1, 0], "vfov_deg": 20 }},
  "render": {{ "background": [1, 1, 1], "ambient_light": [1, 1, 1], "max_depth": {max_depth} }},
  "materials": {{ "m": {{ "color": [0.2, 0.2, 0.2], "ka": {ka}, "kd": 0, "kr": {kr} }} }},
  "objects": [
    {{ "type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "m" }},
    {{ "type": "plane", "point": [0, 2, 0], "normal": [0, -1, 0], "material": "m" }} ]
}}"#
    ))
}

#[test]
fn a_mirror_facing_a_mirror_stops_at_the_depth_limit() {
    // Pure mirrors: black (what lies beyond the last level), not the white background.
    let r = render(
        &mirrors(1.0, 0.0, 5),
        8,
        8,
        &Options::default(),
        crate::visible::NO_PROGRESS,
    )
    .unwrap();
    assert!(r
        .image
        .pixels()
        .iter()
        .all(|p| (p.r, p.g, p.b) == (0, 0, 0)));
    // Every pixel: the camera ray and four reflections.
    assert_eq!(r.counts.camera, 64);
    assert_eq!(r.counts.reflected, 64 * 4);
    // Half mirrors with an ambient term: 0.2·(1 + ½ + ¼ + ⅛ + 1/16) for five levels.
    for depth in 1..=6 {
        let r = render(
            &mirrors(0.5, 1.0, depth),
            8,
            8,
            &Options::default(),
            crate::visible::NO_PROGRESS,
        )
        .unwrap();
        let sum: f64 = (0..depth).map(|l| 0.2 * 0.5f64.powi(l as i32)).sum();
        let want = shade::to_rgba8(Vec3::splat(sum));
        assert!(
            r.image.pixels().iter().all(|&p| p == want),
            "depth {depth}: {:?} vs {want:?}",
            r.image.pixels()[0]
        );
    }
}

/// A floor under a glass sphere under a light.
const GLASS_SHADOW: &str = r#"{
  "schema": "grafika-scene/1",
  "image": { "width": 8, "height": 8 },
  "camera": { "eye": [0, 5, 5], "look_at": [0, 0, 0], "up": [0, 1, 0], "vfov_deg": 30 },
  "lights": [ { "type": "point", "position": [0, 10, 0], "color": [1, 1, 1] } ],
  "materials": { "floor": { "color": [1, 1, 1], "ka": 0, "kd": 1 },
                 "glass": { "color": [1, 1, 1], "ka": 0, "kd": 0, "kt": 0.6, "ior": 1.5 } },
  "objects": [
    { "type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "floor" },
    { "type": "sphere", "center": [0, 2, 0], "radius": 0.5, "material": "glass" } ]
}"#;

#[test]
fn a_glass_spheres_shadow_lets_kt_squared_through() {
    let s = scene(GLASS_SHADOW);
    let t = Tracer::new(&s);
    let mut counts = RayCounts::default();
    // A ray to the floor's origin that passes well clear of the sphere: the shadow ray from
    // there goes straight up through the sphere, crossing it twice.
    let down = ray(vec3(3.0, 1.0, 0.0), vec3(-3.0, -1.0, 0.0));
    let c = t.trace(&down, RayKind::Camera, 1, &mut counts, &mut ());
    assert!((c.x - 0.36).abs() < 1e-12, "{c:?}");
    assert_eq!(counts.shadow, 1);
    // Beside the shadow the floor gets all of the light: kd·(N·L).
    let beside = ray(vec3(5.0, 1.0, 0.0), vec3(-3.0, -1.0, 0.0));
    let c = t.trace(&beside, RayKind::Camera, 1, &mut counts, &mut ());
    let l = (vec3(0.0, 10.0, 0.0) - vec3(2.0, 0.0, 0.0))
        .normalized()
        .unwrap();
    assert!((c.x - l.y).abs() < 1e-12, "{c:?}");
}

#[test]
fn total_internal_reflection_takes_the_mirror_ray_with_weight_one() {
    let s = scene(
        r#"{
  "schema": "grafika-scene/1",
  "image": { "width": 8, "height": 8 },
  "camera": { "eye": [0, 0, 5], "look_at": [0, 0, 0], "up": [0, 1, 0], "vfov_deg": 30 },
  "render": { "ambient_light": [1, 1, 1], "max_depth": 3 },
  "materials": { "glass": { "color": [1, 1, 1], "ka": 0.1, "kd": 0, "kr": 0.3, "kt": 0.9, "ior": 1.5 } },
  "objects": [ { "type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "glass" } ]
}"#,
    );
    let t = Tracer::new(&s);
    let mut counts = RayCounts::default();
    let mut tree = tree::RayTree::default();
    // From inside, at sin θ = 0.9 > 1/1.5: every bounce along the chord stays beyond the
    // critical angle, so each level adds ka·C·Ia and nothing else.
    let inside = ray(vec3(0.9, 0.0, 0.0), vec3(0.0, 1.0, 0.0));
    let c = t.trace(&inside, RayKind::Refracted, 1, &mut counts, &mut tree);
    assert!((c.x - 0.3).abs() < 1e-12, "{c:?}");
    assert_eq!(counts.refracted, 1);
    assert_eq!(counts.reflected, 2);
    let kinds: Vec<RayKind> = tree.rays.iter().map(|r| r.kind).collect();
    assert_eq!(
        kinds,
        [
            RayKind::Refracted,
            RayKind::TotalInternal,
            RayKind::TotalInternal
        ]
    );
    assert_eq!(tree.rays[2].parent, Some(1));
    // From outside, head on: reflected and refracted, in that order.
    let mut tree = tree::RayTree::default();
    let outside = ray(vec3(0.0, 0.0, 5.0), vec3(0.0, 0.0, -1.0));
    t.trace(&outside, RayKind::Camera, 1, &mut counts, &mut tree);
    assert_eq!(tree.rays[1].kind, RayKind::Reflected);
    assert_eq!(tree.rays[2].kind, RayKind::Refracted);
    // The refracted ray goes straight through (normal incidence) and leaves at the back.
    let back = tree.rays[2].end.unwrap();
    assert!((back - vec3(0.0, 0.0, -1.0)).length() < 1e-9, "{back:?}");
}

fn whitted() -> Scene {
    Scene::load(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../scenes/whitted.json"
    ))
    .unwrap()
}

#[test]
fn the_picture_is_the_same_for_any_threads_and_tiles() {
    let s = whitted();
    let one = render(
        &s,
        96,
        72,
        &Options {
            threads: Some(1),
            tile: 16,
            ..Default::default()
        },
        crate::visible::NO_PROGRESS,
    )
    .unwrap();
    for (threads, tile) in [(2, 5), (3, 64), (2, 1)] {
        let other = render(
            &s,
            96,
            72,
            &Options {
                threads: Some(threads),
                tile,
                ..Default::default()
            },
            crate::visible::NO_PROGRESS,
        )
        .unwrap();
        assert!(
            one.image.pixels() == other.image.pixels(),
            "{threads} threads, tile {tile}"
        );
        assert_eq!(one.counts, other.counts);
    }
    // A region is that part of the picture exactly, for any threads; one outside is refused.
    for (threads, (x, y, w, h)) in [
        (1, (0, 0, 96, 72)),
        (2, (17, 5, 40, 33)),
        (3, (95, 71, 1, 1)),
    ] {
        let region = crate::tile::Region {
            x,
            y,
            width: w,
            height: h,
        };
        let part = render(
            &s,
            96,
            72,
            &Options {
                threads: Some(threads),
                tile: 7,
                region: Some(region),
            },
            crate::visible::NO_PROGRESS,
        )
        .unwrap();
        assert_eq!(
            part.image.pixels(),
            one.image.region(x, y, w, h).unwrap().pixels(),
            "{region:?}"
        );
    }
    let outside = Options {
        region: Some(crate::tile::Region {
            x: 90,
            y: 0,
            width: 7,
            height: 1,
        }),
        ..Default::default()
    };
    assert!(render(&s, 96, 72, &outside, crate::visible::NO_PROGRESS).is_err());
    // Reflection, refraction and shadows all happen in it.
    let c = one.counts;
    assert!(c.reflected > 0 && c.refracted > 0 && c.shadow > 0, "{c:?}");
    assert!(render(
        &s,
        8,
        8,
        &Options {
            threads: Some(0),
            tile: 16,
            ..Default::default()
        },
        crate::visible::NO_PROGRESS
    )
    .is_err());
    assert!(render(
        &s,
        8,
        8,
        &Options {
            threads: None,
            tile: 0,
            ..Default::default()
        },
        crate::visible::NO_PROGRESS
    )
    .is_err());
}

#[test]
fn a_pixels_ray_tree_brings_back_the_pixels_colour() {
    let s = whitted();
    let t = Tracer::new(&s);
    let view = s.camera.view(80, 60);
    let r = render(&s, 80, 60, &Options::default(), crate::visible::NO_PROGRESS).unwrap();
    // A pixel on the glass ball.
    let (i, j) = (55, 35);
    let (c, tree) = tree::ray_tree(&t, &view, i, j);
    assert_eq!(
        shade::to_rgba8(c),
        r.image.get(i as i32, 59 - j as i32).unwrap()
    );
    assert_eq!(tree.rays[0].kind, RayKind::Camera);
    assert_eq!(tree.rays[0].color, c);
    assert!(tree.rays.iter().any(|r| r.kind == RayKind::Refracted));
    assert!(tree.rays.iter().all(|r| r.level <= s.render.max_depth));
    for (k, r) in tree.rays.iter().enumerate().skip(1) {
        let p = r.parent.unwrap();
        assert!(p < k);
        assert_eq!(tree.rays[p].level + 1, r.level);
        // A spawned ray starts where its parent ended.
        assert_eq!(Some(r.ray.origin), tree.rays[p].end);
    }
    assert!(!tree.shadows.is_empty());
}

#[test]
fn awkward_scenes_render() {
    // The camera inside a sphere sees its inside everywhere; a ray along the edge two
    // triangles share hits one of them; a huge scene stays finite.
    let inside = scene(
        r#"{ "schema": "grafika-scene/1", "image": { "width": 16, "height": 16 },
  "camera": { "eye": [0, 0, 0], "look_at": [0, 0, -1], "up": [0, 1, 0], "vfov_deg": 90 },
  "render": { "ambient_light": [1, 1, 1], "background": [0, 0, 1] },
  "lights": [ { "type": "point", "position": [0, 0, 0], "color": [1, 1, 1] } ],
  "materials": { "m": { "color": [1, 0, 0], "ka": 0.5, "kd": 0.5, "kr": 0.5, "kt": 0.5, "ior": 1.3 } },
  "objects": [ { "type": "sphere", "center": [0, 0, 0], "radius": 2, "material": "m" } ] }"#,
    );
    let r = render(
        &inside,
        16,
        16,
        &Options::default(),
        crate::visible::NO_PROGRESS,
    )
    .unwrap();
    // Red from the sphere's own colour at every pixel (the refracted rays leave it and see the
    // blue background).
    assert!(
        r.image.pixels().iter().all(|p| p.r > 0),
        "{:?}",
        r.image.pixels()[0]
    );
    let huge = scene(
        r#"{ "schema": "grafika-scene/1", "image": { "width": 16, "height": 16 },
  "camera": { "eye": [0, 0, 1e90], "look_at": [0, 0, 0], "up": [0, 1, 0], "vfov_deg": 60 },
  "lights": [ { "type": "point", "position": [1e99, 1e99, 1e99], "color": [1, 1, 1] } ],
  "materials": { "m": { "color": [1, 1, 1], "ka": 0, "kd": 1, "kr": 0.5 } },
  "objects": [ { "type": "sphere", "center": [0, 0, 0], "radius": 1e89, "material": "m" },
               { "type": "sphere", "center": [1e-90, 0, 0], "radius": 1e-90, "material": "m" },
               { "type": "plane", "point": [0, -1e95, 0], "normal": [1e-50, 1, 0], "material": "m" } ] }"#,
    );
    let r = render(
        &huge,
        16,
        16,
        &Options::default(),
        crate::visible::NO_PROGRESS,
    )
    .unwrap();
    assert!(r.counts.camera == 256);
}

#[test]
fn a_ray_along_a_shared_edge_hits_a_triangle() {
    let mesh = crate::scene::obj::Mesh::parse(
        "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nf 1 2 3\nf 1 3 4\n",
        std::path::Path::new("square.obj"),
    )
    .unwrap();
    let surfaces = vec![crate::scene::Surface {
        name: None,
        path: "objects[0]".into(),
        material: 0,
        shape: crate::scene::Shape::Mesh(std::sync::Arc::new(mesh.to_world(None, false))),
    }];
    let a = Accel::new(&surfaces);
    // Points of the diagonal (the shared edge), hit head on and obliquely. (On the outer
    // edges a hit may be lost to rounding either way; rays there only must not fail.)
    for k in 1..20 {
        let s = -1.0 + f64::from(k) / 10.0;
        for p in [
            vec3(s, s, 0.0),
            vec3(s + 1e-17, s, 0.0),
            vec3(s, s - 1e-16, 0.0),
        ] {
            for d in [
                vec3(0.0, 0.0, -1.0),
                vec3(0.3, -0.2, -1.0),
                vec3(-1.0, -1.0, -0.1),
            ] {
                let r = ray(p - d * 3.0, d);
                assert!(a.nearest(&r, 1e-6, &mut ()).is_some(), "{p:?} along {d:?}");
            }
        }
    }
    // Along the triangles' plane: no hit, no trouble.
    let r = ray(vec3(-5.0, 0.0, 0.0), vec3(1.0, 0.0, 0.0));
    assert!(a.nearest(&r, 1e-6, &mut ()).is_none());
}

fn arb_vec(r: f64) -> impl Strategy<Value = Vec3> {
    (-r..r, -r..r, -r..r).prop_map(|(x, y, z)| vec3(x, y, z))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    /// Möller–Trumbore finds what the course's test finds (the triangle's plane, then the
    /// point in the projected triangle), wherever the hit is not within a hair of an edge.
    #[test]
    fn moller_trumbore_agrees_with_the_projected_polygon_test(
        a in arb_vec(2.0), b in arb_vec(2.0), c in arb_vec(2.0),
        o in arb_vec(5.0), d in arb_vec(1.0),
    ) {
        let n = (b - a).cross(c - a);
        prop_assume!(n.length() > 1e-3 && d.length() > 1e-3);
        let n = n.normalized().unwrap();
        let r = ray(o, d);
        let mt = moller_trumbore(r.origin, r.dir, a, b - a, c - a, 1e-6, f64::INFINITY);
        let course = plane_t(&r, a, n).filter(|&t| t > 1e-6 && inside_polygon(r.at(t), &[a, b, c], n));
        if let Some((t, u, v)) = mt {
            // The point is where the barycentric coordinates say.
            let p = a + (b - a) * u + (c - a) * v;
            prop_assert!((p - r.at(t)).length() < 1e-6 * (1.0 + t));
        }
        let edge = |t: f64| {
            // Distance of the plane hit from the nearest edge, relative to the triangle's size.
            let p = r.at(t);
            [(a, b), (b, c), (c, a)].iter().map(|&(x, y)| {
                let e = y - x;
                let s = ((p - x).dot(e) / e.dot(e)).clamp(0.0, 1.0);
                (p - (x + e * s)).length()
            }).fold(f64::INFINITY, f64::min)
        };
        match (mt, course) {
            (Some((t, _, _)), Some(s)) => prop_assert!((t - s).abs() < 1e-7 * (1.0 + t)),
            (Some((t, _, _)), None) => prop_assert!(edge(t) < 1e-7),
            (None, Some(s)) => prop_assert!(edge(s) < 1e-7),
            (None, None) => {}
        }
    }

    /// The hierarchy's nearest hit is the nearest over every primitive tested one by one, and
    /// its shadow search multiplies the same kt as going through them all.
    #[test]
    fn the_hierarchy_finds_what_testing_everything_finds(
        spheres in prop::collection::vec((arb_vec(4.0), 0.05f64..1.0), 0..20),
        triangles in prop::collection::vec((arb_vec(4.0), arb_vec(1.0), arb_vec(1.0)), 0..60),
        with_plane in any::<bool>(),
        kts in prop::collection::vec(prop_oneof![Just(0.0), 0.1f64..0.9], 3),
        rays in prop::collection::vec((arb_vec(6.0), arb_vec(1.0)), 16),
    ) {
        let mut objects = Vec::new();
        for (k, (c, r)) in spheres.iter().enumerate() {
            objects.push(format!(
                r#"{{ "type": "sphere", "center": [{}, {}, {}], "radius": {r}, "material": "m{}" }}"#,
                c.x, c.y, c.z, k % 3
            ));
        }
        let mut obj = String::new();
        for (k, (p, e1, e2)) in triangles.iter().enumerate() {
            for q in [*p, *p + *e1, *p + *e2] {
                obj.push_str(&format!("v {} {} {}\n", q.x, q.y, q.z));
            }
            obj.push_str(&format!("f {} {} {}\n", 3 * k + 1, 3 * k + 2, 3 * k + 3));
        }
        if with_plane {
            objects.push(r#"{ "type": "plane", "point": [0, -3, 0], "normal": [0.1, 1, 0], "material": "m1" }"#.into());
        }
        objects.push(r#"{ "type": "polygon", "vertices": [[-2, 0, 3], [2, 0, 3], [0, 3, 3], [0, 1, 3]], "material": "m2" }"#.into());
        let text = format!(
            r#"{{ "schema": "grafika-scene/1", "image": {{ "width": 8, "height": 8 }},
  "camera": {{ "eye": [0, 0, 9], "look_at": [0, 0, 0], "up": [0, 1, 0], "vfov_deg": 40 }},
  "materials": {{ "m0": {{ "color": [1, 1, 1], "ka": 0, "kd": 1, "kt": {} }}, "m1": {{ "color": [1, 1, 1], "ka": 0, "kd": 1, "kt": {} }},
                 "m2": {{ "color": [1, 1, 1], "ka": 0, "kd": 1, "kt": {} }} }},
  "objects": [ {} ] }}"#,
            kts[0], kts[1], kts[2], objects.join(", ")
        );
        let mut s = scene(&text);
        if !triangles.is_empty() {
            let mesh = crate::scene::obj::Mesh::parse(&obj, std::path::Path::new("t.obj")).unwrap();
            s.objects.push(crate::scene::Object {
                name: None,
                kind: crate::scene::ObjectKind::Mesh {
                    file: "t.obj".into(),
                    smooth: false,
                    material: 0,
                    mesh: std::sync::Arc::new(mesh),
                },
            });
        }
        let surfaces = s.surfaces();
        let a = Accel::new(&surfaces);
        let kt: Vec<f64> = surfaces.iter().map(|x| s.material(x.material).kt).collect();
        let all: Vec<_> = a.prims().iter().chain(a.planes()).collect();
        for (o, d) in rays {
            prop_assume!(d.length() > 1e-3);
            let r = ray(o, d);
            let mut counts = Counts::default();
            let got = a.nearest(&r, 1e-6, &mut counts);
            let want = all.iter().filter_map(|p| a.hit(p, &r, 1e-6, f64::INFINITY)).min_by(f64::total_cmp);
            prop_assert_eq!(got.map(|g| g.0), want);
            if let Some((t, i)) = got {
                // The index names the primitive hit there.
                prop_assert_eq!(a.hit(a.prim(i), &r, 1e-6, f64::INFINITY), Some(t));
                // And it is the face of the surface the scene model finds there too.
                let p = a.prim(i);
                let via_surface = surfaces[p.surface as usize].intersect_face(&r, p.face as usize, 1e-6);
                if !matches!(p.kind, Kind::Triangle { .. }) {
                    prop_assert!(via_surface.is_some_and(|u| (u - t).abs() < 1e-9 * (1.0 + t)));
                }
            }
            // Shadow: everything between 0.5 and 7 along the ray.
            let got = a.transmission(&r, 0.5, 7.0, &kt, &mut ());
            let mut want = 1.0;
            for p in &all {
                let mut t0 = 0.5;
                // Each crossing in turn (a sphere may be crossed twice).
                while let Some(t) = a.hit(p, &r, t0, 7.0) {
                    want *= kt[p.surface as usize];
                    t0 = t;
                }
            }
            prop_assert!((got - want).abs() < 1e-12, "{} vs {}", got, want);
        }
    }
}

proptest! {
    /// A node's f32 box holds its f64 box: rounded outwards, however large the coordinates.
    #[test]
    fn f32_boxes_round_outwards(x in prop_oneof![-1e6f64..1e6, -1e40f64..1e40, -1e-30f64..1e-30, Just(0.0)]) {
        let (lo, hi) = (accel::round_down(x), accel::round_up(x));
        prop_assert!(f64::from(lo) <= x && x <= f64::from(hi), "{} {} {}", lo, x, hi);
        // And no further than the next f32.
        if x.abs() < 1e38 {
            prop_assert!(f64::from(hi) - f64::from(lo) <= 2.0 * (x.abs() * f64::EPSILON * 2f64.powi(29)).max(1e-44));
        }
    }
}

#[test]
fn bad_input_is_refused_with_a_message_or_renders() {
    let base = |objects: &str| {
        format!(
            r#"{{ "schema": "grafika-scene/1", "image": {{ "width": 8, "height": 8 }},
  "camera": {{ "eye": [0, 0, 5], "look_at": [0, 0, 0], "up": [0, 1, 0], "vfov_deg": 40 }},
  "lights": [ {{ "type": "point", "position": [1, 2, 3], "color": [1, 1, 1] }} ],
  "materials": {{ "m": {{ "color": [1, 1, 1], "ka": 0.1, "kd": 0.9, "kr": 0.5 }} }},
  "objects": [ {objects} ] }}"#
        )
    };
    // Not a finite number (JSON has no NaN; 1e999 is out of f64's range), a zero radius, a
    // zero normal: refused with the place and the problem.
    for (objects, key) in [
        (
            r#"{ "type": "sphere", "center": [1e999, 0, 0], "radius": 1, "material": "m" }"#,
            "out of range",
        ),
        (
            r#"{ "type": "sphere", "center": [0, 0, 0], "radius": 0, "material": "m" }"#,
            "radius",
        ),
        (
            r#"{ "type": "plane", "point": [0, 0, 0], "normal": [0, 0, 0], "material": "m" }"#,
            "normal",
        ),
    ] {
        let e = Scene::from_json(&base(objects), std::path::Path::new("."))
            .unwrap_err()
            .to_string();
        assert!(e.contains(key), "{e}");
    }
    // Degenerate triangles (a point, a line) are left out of a mesh; one that is all
    // degenerate renders as the background.
    let mesh = crate::scene::obj::Mesh::parse(
        "v 0 0 0\nv 1 1 1\nv 2 2 2\nf 1 1 1\nf 1 2 3\n",
        std::path::Path::new("flat.obj"),
    )
    .unwrap();
    let mut s = scene(&base(
        r#"{ "type": "sphere", "center": [9, 9, -9], "radius": 1, "material": "m" }"#,
    ));
    s.objects.push(crate::scene::Object {
        name: None,
        kind: crate::scene::ObjectKind::Mesh {
            file: "flat.obj".into(),
            smooth: true,
            material: 0,
            mesh: std::sync::Arc::new(mesh),
        },
    });
    let r = render(&s, 8, 8, &Options::default(), crate::visible::NO_PROGRESS).unwrap();
    assert_eq!(r.prims, 1);
    assert!(r
        .image
        .pixels()
        .iter()
        .all(|p| (p.r, p.g, p.b) == (0, 0, 0)));
    // No picture of no pixels, or of more than the canvas allows.
    for (w, h) in [(0, 8), (8, 0), (1 << 20, 1 << 20)] {
        assert!(render(&s, w, h, &Options::default(), crate::visible::NO_PROGRESS).is_err());
    }
}
