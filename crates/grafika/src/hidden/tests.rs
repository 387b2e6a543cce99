use std::sync::Arc;

use super::*;
use crate::math::Mat4;
use crate::scene::camera::{Camera, Projection};
use crate::scene::obj::Mesh;
use crate::scene::{ImageSpec, Material, Object, ObjectKind, RenderSettings};
use crate::transform::d3;

/// A box, a triangular prism or a tetrahedron: vertices about the origin within radius 1, and
/// faces (any orientation; [`solid`] turns them outwards).
fn shape(kind: usize, stretch: Vec3) -> (Vec<Vec3>, Vec<Vec<u32>>) {
    let (v, f): (Vec<Vec3>, Vec<Vec<u32>>) = match kind {
        0 => (
            (0..8)
                .map(|i| {
                    let s = |b: usize| if i & b != 0 { 1.0 } else { -1.0 };
                    vec3(s(1), s(2), s(4))
                })
                .collect(),
            vec![
                vec![0, 1, 3, 2],
                vec![4, 5, 7, 6],
                vec![0, 1, 5, 4],
                vec![2, 3, 7, 6],
                vec![0, 2, 6, 4],
                vec![1, 3, 7, 5],
            ],
        ),
        1 => {
            let tri = |z: f64| {
                (0..3).map(move |k| {
                    let a = std::f64::consts::TAU * k as f64 / 3.0;
                    vec3(a.cos(), a.sin(), z)
                })
            };
            (
                tri(-1.0).chain(tri(1.0)).collect(),
                vec![
                    vec![0, 1, 2],
                    vec![3, 4, 5],
                    vec![0, 1, 4, 3],
                    vec![1, 2, 5, 4],
                    vec![2, 0, 3, 5],
                ],
            )
        }
        _ => (
            vec![
                vec3(1.0, 1.0, 1.0),
                vec3(1.0, -1.0, -1.0),
                vec3(-1.0, 1.0, -1.0),
                vec3(-1.0, -1.0, 1.0),
            ],
            vec![vec![0, 1, 2], vec![0, 1, 3], vec![0, 2, 3], vec![1, 2, 3]],
        ),
    };
    let v: Vec<Vec3> = v
        .into_iter()
        .map(|p| vec3(p.x * stretch.x, p.y * stretch.y, p.z * stretch.z))
        .collect();
    let r = v.iter().map(|p| p.length()).fold(0.0, f64::max);
    (v.into_iter().map(|p| p * (1.0 / r)).collect(), f)
}

/// The shape turned by `m` (a rotation and scale) and moved to `c`, faces outwards.
fn solid(kind: usize, stretch: Vec3, m: Mat4, c: Vec3) -> Mesh {
    let (v, faces) = shape(kind, stretch);
    let v: Vec<Vec3> = v.iter().map(|&p| m.transform_direction(p) + c).collect();
    let faces = faces
        .into_iter()
        .map(|mut f| {
            let pts: Vec<Vec3> = f.iter().map(|&i| v[i as usize]).collect();
            let centre = pts.iter().fold(Vec3::default(), |a, &p| a + p) * (1.0 / pts.len() as f64);
            if crate::scene::newell_normal(&pts).dot(centre - c) < 0.0 {
                f.reverse();
            }
            f.into_iter().map(|i| (i, None)).collect()
        })
        .collect();
    Mesh {
        positions: v,
        normals: Vec::new(),
        faces,
    }
}

fn scene_of(meshes: Vec<Mesh>, camera: Camera) -> Scene {
    Scene {
        name: "hidden-line test".into(),
        image: ImageSpec {
            width: 320,
            height: 240,
            samples_per_pixel: 1,
        },
        camera,
        render: RenderSettings::default(),
        lights: Vec::new(),
        materials: vec![(
            "grey".into(),
            Material {
                color: vec3(0.8, 0.8, 0.8),
                ka: 0.2,
                kd: 0.8,
                ks: 0.0,
                shininess: 1.0,
                kr: 0.0,
                kt: 0.0,
                ior: 1.0,
            },
        )],
        objects: meshes
            .into_iter()
            .enumerate()
            .map(|(i, mesh)| Object {
                name: Some(format!("solid {i}")),
                kind: ObjectKind::Mesh {
                    file: format!("solid{i}.obj"),
                    smooth: false,
                    material: 0,
                    mesh: Arc::new(mesh),
                },
            })
            .collect(),
        base: Default::default(),
        animation: None,
    }
}

/// A small deterministic generator (xorshift).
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

/// `n` random convex solids in a slab seen from the front, apart in space (their bounding
/// spheres do not meet) but overlapping in the picture.
fn random_scene(seed: u64, n: usize, perspective: bool) -> Scene {
    let mut rng = Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1);
    let mut placed: Vec<(Vec3, f64)> = Vec::new();
    let mut meshes = Vec::new();
    while meshes.len() < n {
        let c = vec3(
            rng.range(-3.0, 3.0),
            rng.range(-2.0, 2.0),
            rng.range(-4.0, 4.0),
        );
        let r = rng.range(0.6, 1.4);
        if placed.iter().any(|&(p, q)| (p - c).length() < r + q + 0.05) {
            continue;
        }
        placed.push((c, r));
        let kind = meshes.len() % 3;
        let stretch = vec3(
            rng.range(0.4, 1.0),
            rng.range(0.4, 1.0),
            rng.range(0.4, 1.0),
        );
        let axis = vec3(rng.next() - 0.5, rng.next() - 0.5, rng.next() - 0.5 + 1e-3);
        let m = d3::rotate(rng.range(0.0, 6.3), axis).unwrap() * d3::scale(vec3(r, r, r));
        meshes.push(solid(kind, stretch, m, c));
    }
    let projection = if perspective {
        Projection::Perspective { vfov_deg: 45.0 }
    } else {
        Projection::Orthographic { height: 10.0 }
    };
    scene_of(
        meshes,
        Camera {
            eye: vec3(1.5, 2.0, 16.0),
            look_at: vec3(0.0, 0.0, 0.0),
            up: vec3(0.0, 1.0, 0.0),
            projection,
        },
    )
}

/// Brute force: the point is visible when the line of sight from it to the eye meets no face
/// (but the edge's own) on the way.
fn seen(m: &Model, e: &Edge, p: Vec3) -> bool {
    let v = &m.view;
    let (dir, t_max) = if v.perspective {
        (v.eye - p, 1.0)
    } else {
        (-v.f, v.to_eye(p).z)
    };
    m.faces.iter().enumerate().all(|(k, f)| {
        if e.faces.contains(&Some(k as u32)) {
            return true;
        }
        let w = |i: usize| m.world[f.vertices[i] as usize];
        (1..f.vertices.len() - 1).all(|i| {
            crate::scene::intersect::moller_trumbore(
                p,
                dir,
                w(0),
                w(i) - w(0),
                w(i + 1) - w(0),
                1e-9,
                t_max,
            )
            .is_none()
        })
    })
}

/// How far (in pixels) a disagreement may be from the end of a piece.
const END_SLACK_PX: f64 = 0.01;

/// Checks `lines` against the brute force at 64 points along every edge; returns the number
/// of samples checked.
fn check(lines: &Lines) -> usize {
    let m = &lines.model;
    let mut checked = 0;
    for (k, e) in m.edges.iter().enumerate() {
        let pieces: Vec<&Piece> = lines.pieces.iter().filter(|p| p.edge == k as u32).collect();
        // The pieces cover the edge, in order, without gaps.
        assert!(!pieces.is_empty());
        assert_eq!(pieces[0].s.0, 0.0);
        assert_eq!(pieces[pieces.len() - 1].s.1, 1.0);
        for w in pieces.windows(2) {
            assert!((w[0].s.1 - w[1].s.0).abs() < 1e-12 && w[0].visible != w[1].visible);
        }
        for i in 0..64 {
            let s = (i as f64 + 0.5) / 64.0;
            let p = m.point(e, s);
            let piece = pieces.iter().find(|q| q.s.0 <= s && s <= q.s.1).unwrap();
            let px = m.pixel(p);
            let near_end = pieces.iter().any(|q| {
                ((q.a - px).length() < END_SLACK_PX && q.s.0 > 0.0)
                    || ((q.b - px).length() < END_SLACK_PX && q.s.1 < 1.0)
            });
            if near_end {
                continue;
            }
            checked += 1;
            assert_eq!(
                piece.visible,
                seen(m, e, p),
                "edge {k} of {} at s = {s}: {piece:?}",
                m.solids[e.solid as usize].place
            );
        }
    }
    checked
}

#[test]
fn roberts_and_appel_agree_with_lines_of_sight() {
    let mut hidden_seen = 0.0;
    for seed in 0..12 {
        for perspective in [true, false] {
            let scene = random_scene(seed, 9, perspective);
            let roberts = lines(&scene, Algorithm::Roberts, 320, 240, 0.0).unwrap();
            let appel = lines(&scene, Algorithm::Appel, 320, 240, 0.0).unwrap();
            assert!(check(&roberts) > 5000);
            assert!(check(&appel) > 5000);
            assert_eq!(appel.stats.get("vertex mismatches"), 0, "{}", appel.stats);
            // The two agree on every edge's pieces.
            let (lr, la) = (roberts.length(true), appel.length(true));
            assert!((lr - la).abs() < 1e-6 * lr, "seed {seed}: {lr} vs {la}");
            hidden_seen += roberts.length(false) - roberts_back_length(&roberts);
        }
    }
    // The scenes do hide edges behind other solids.
    assert!(hidden_seen > 1000.0, "{hidden_seen}");
}

fn roberts_back_length(l: &Lines) -> f64 {
    l.pieces
        .iter()
        .filter(|p| l.model.is_back(&l.model.edges[p.edge as usize]))
        .map(|p| (p.b - p.a).length())
        .sum()
}

#[test]
fn a_box_has_twelve_edges_and_three_are_back() {
    let mesh = solid(
        0,
        vec3(1.0, 1.0, 1.0),
        d3::rotate(0.5, vec3(1.0, 2.0, 0.5)).unwrap(),
        vec3(0.0, 0.0, 0.0),
    );
    let scene = scene_of(
        vec![mesh],
        Camera {
            eye: vec3(0.0, 0.0, 6.0),
            look_at: vec3(0.0, 0.0, 0.0),
            up: vec3(0.0, 1.0, 0.0),
            projection: Projection::Perspective { vfov_deg: 40.0 },
        },
    );
    let r = lines(&scene, Algorithm::Roberts, 200, 200, 0.0).unwrap();
    assert_eq!(
        r.model.edges.len(),
        12,
        "the quads' diagonals are not edges"
    );
    assert_eq!(r.stats.get("back edges"), 3, "{}", r.stats);
    let a = lines(&scene, Algorithm::Appel, 200, 200, 0.0).unwrap();
    assert_eq!(a.stats.get("contour edges"), 6, "{}", a.stats);
    assert_eq!(a.pieces.iter().filter(|p| !p.visible).count(), 3);
}

#[test]
fn what_each_algorithm_refuses() {
    let cam = Camera {
        eye: vec3(0.0, 0.0, 10.0),
        look_at: vec3(0.0, 0.0, 0.0),
        up: vec3(0.0, 1.0, 0.0),
        projection: Projection::Perspective { vfov_deg: 40.0 },
    };
    let unit = Mat4::identity();
    // Two boxes passing through each other.
    let both = scene_of(
        vec![
            solid(0, vec3(1.0, 1.0, 1.0), unit, vec3(0.0, 0.0, 0.0)),
            solid(0, vec3(1.0, 1.0, 1.0), unit, vec3(0.5, 0.3, 0.2)),
        ],
        cam,
    );
    let e = lines(&both, Algorithm::Appel, 100, 100, 0.0)
        .unwrap_err()
        .to_string();
    assert!(e.contains("pass through each other"), "{e}");
    // Boxes resting on each other are fine.
    let stacked = scene_of(
        vec![
            solid(0, vec3(1.0, 1.0, 1.0), unit, vec3(0.0, 0.0, 0.0)),
            solid(
                0,
                vec3(1.0, 1.0, 1.0),
                unit,
                vec3(0.4, 2.0 / 3f64.sqrt(), 0.3),
            ),
        ],
        cam,
    );
    assert!(lines(&stacked, Algorithm::Appel, 100, 100, 0.0).is_ok());
    // A concave solid: an L-shaped prism.
    let l = [
        (0.0, 0.0),
        (2.0, 0.0),
        (2.0, 1.0),
        (1.0, 1.0),
        (1.0, 2.0),
        (0.0, 2.0),
    ];
    let mut mesh = Mesh::default();
    for z in [0.0, 1.0] {
        mesh.positions.extend(l.iter().map(|&(x, y)| vec3(x, y, z)));
    }
    mesh.faces.push((0..6).rev().map(|i| (i, None)).collect());
    mesh.faces.push((6..12).map(|i| (i, None)).collect());
    for i in 0..6u32 {
        let j = (i + 1) % 6;
        mesh.faces
            .push(vec![(i, None), (j, None), (j + 6, None), (i + 6, None)]);
    }
    // Seen from off its axes (no face edge-on).
    let oblique = Camera {
        eye: vec3(4.0, 5.0, 9.0),
        ..cam
    };
    let concave = scene_of(vec![mesh], oblique);
    let e = lines(&concave, Algorithm::Roberts, 100, 100, 0.0)
        .unwrap_err()
        .to_string();
    assert!(e.contains("not convex"), "{e}");
    let a = lines(&concave, Algorithm::Appel, 100, 100, 0.0).unwrap();
    check(&a);
    assert_eq!(a.stats.get("vertex mismatches"), 0);
    // Spheres, and vertices behind the eye.
    let mut ball = scene_of(vec![], cam);
    ball.objects.push(Object {
        name: Some("ball".into()),
        kind: ObjectKind::Sphere {
            center: vec3(0.0, 0.0, 0.0),
            radius: 1.0,
            material: 0,
        },
    });
    let e = lines(&ball, Algorithm::Appel, 100, 100, 0.0)
        .unwrap_err()
        .to_string();
    assert!(e.contains("\"ball\" is a sphere"), "{e}");
    let behind = scene_of(
        vec![solid(0, vec3(1.0, 1.0, 1.0), unit, vec3(0.0, 0.0, 10.0))],
        cam,
    );
    assert!(lines(&behind, Algorithm::Roberts, 100, 100, 0.0).is_err());
    assert!(lines(&behind, Algorithm::Haloed, 100, 100, 0.0).is_err());
    let scene = random_scene(1, 4, true);
    for halo in [f64::NAN, -1.0, 1e9] {
        assert!(lines(&scene, Algorithm::Haloed, 100, 100, halo).is_err());
    }
    assert!(lines(&scene, Algorithm::Roberts, 0, 100, 0.0).is_err());
    // Nothing to draw is not an error; nor are vertices far away (their pieces are finite or
    // left out when drawn).
    for a in Algorithm::ALL {
        let empty = lines(&scene_of(vec![], cam), a, 100, 100, 2.0).unwrap();
        assert!(empty.pieces.is_empty());
        let far = scene_of(
            vec![solid(
                a as usize,
                vec3(1.0, 1.0, 1.0),
                d3::scale(vec3(1e150, 1e150, 1e150)),
                vec3(0.0, 0.0, -1e200),
            )],
            cam,
        );
        let l = lines(&far, a, 100, 100, 2.0).unwrap();
        l.drawing(Hidden::Dashed)
            .to_canvas(&crate::drawing::Pen::default())
            .unwrap();
    }
}

#[test]
fn haloed_lines_are_cut_only_near_nearer_lines() {
    let scene = random_scene(3, 9, true);
    let halo = 4.0;
    let h = lines(&scene, Algorithm::Haloed, 320, 240, halo).unwrap();
    let m = &h.model;
    assert!(h.stats.get("gaps") > 10, "{}", h.stats);
    let all: f64 = m
        .edges
        .iter()
        .map(|e| (m.pixel(m.world[e.b as usize]) - m.pixel(m.world[e.a as usize])).length())
        .sum();
    let drawn = h.length(true);
    assert!(drawn < all && drawn > 0.7 * all, "{drawn} of {all}");
    // Every gap's middle is within the halo of another edge's projection; with no halo,
    // nothing is cut.
    for p in h.pieces.iter().filter(|p| !p.visible) {
        let mid = (p.a + p.b) * 0.5;
        let close = m.edges.iter().enumerate().any(|(j, c)| {
            j != p.edge as usize && {
                let (c0, c1) = (
                    m.pixel(m.world[c.a as usize]),
                    m.pixel(m.world[c.b as usize]),
                );
                let d = c1 - c0;
                let t = ((mid - c0).dot(d) / d.dot(d)).clamp(0.0, 1.0);
                (mid - (c0 + d * t)).length() <= halo + 1e-6
            }
        });
        assert!(close, "{p:?}");
    }
    let none = lines(&scene, Algorithm::Haloed, 320, 240, 0.0).unwrap();
    assert!((none.length(true) - all).abs() < 1e-6 * all);
}
