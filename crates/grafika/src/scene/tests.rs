use super::*;
use crate::math::vec3;

const SCENE: &str = r#"{
  "schema": "grafika-scene/1",
  "name": "t",
  "image": { "width": 40, "height": 30 },
  "camera": { "eye": [0, 0, 5], "look_at": [0, 0, 0], "up": [0, 1, 0], "vfov_deg": 40 },
  "lights": [ { "type": "point", "position": [1, 2, 3], "color": [1, 1, 1] } ],
  "materials": { "m": { "color": [1, 0, 0], "ka": 0.1, "kd": 0.9 } },
  "objects": [
    { "type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m", "name": "ball" },
    { "type": "plane", "point": [0, -1, 0], "normal": [0, 2, 0], "material": "m",
      "checker": { "size": 1, "u_axis": [1, 0, 0], "v_axis": [0, 0, 1],
                   "colors": [[1, 1, 1], [0, 0, 0]] } },
    { "type": "polygon", "vertices": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], "material": "m" },
    { "type": "group", "transform": [2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1],
      "objects": [ { "type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m" } ] }
  ]
}"#;

fn read(text: &str) -> Result<Scene> {
    Scene::from_json(text, std::path::Path::new("."))
}

/// The scene with `key` of the JSON object at `pointer` set to `value` (or removed for null).
fn with(pointer: &str, key: &str, value: serde_json::Value) -> String {
    let mut v: serde_json::Value = serde_json::from_str(SCENE).unwrap();
    let o = v.pointer_mut(pointer).unwrap().as_object_mut().unwrap();
    if value.is_null() {
        o.remove(key);
    } else {
        o.insert(key.to_string(), value);
    }
    v.to_string()
}

fn refusal(text: &str) -> (String, String) {
    match read(text) {
        Err(Error::Scene { at, detail, .. }) => (at, detail),
        other => panic!("expected a scene error, got {other:?}"),
    }
}

#[test]
fn a_scene_reads_with_its_defaults_and_flattens() {
    let s = read(SCENE).unwrap();
    assert_eq!(s.name, "t");
    assert_eq!(s.image.samples_per_pixel, 1);
    assert_eq!(s.render, RenderSettings::default());
    assert_eq!(s.material(0).ks, 0.0);
    assert_eq!(s.material(0).shininess, 1.0);
    let surfaces = s.surfaces();
    assert_eq!(surfaces.len(), 4);
    assert_eq!(surfaces[0].name.as_deref(), Some("ball"));
    assert_eq!(surfaces[3].path, "objects[3].objects[0]");
    // The plane's normal is made unit; the polygon's Newell normal is +z.
    match &surfaces[1].shape {
        Shape::Plane { normal, .. } => assert_eq!(*normal, vec3(0.0, 1.0, 0.0)),
        s => panic!("{s:?}"),
    }
    match &surfaces[2].shape {
        Shape::Polygon { normal, .. } => assert_eq!(*normal, vec3(0.0, 0.0, 1.0)),
        s => panic!("{s:?}"),
    }
    // The grouped sphere is an ellipsoid about (1, 2, 3), twice as wide in x.
    let ray = camera::Ray {
        origin: vec3(10.0, 2.0, 3.0),
        dir: vec3(-1.0, 0.0, 0.0),
    };
    let t = surfaces[3].intersect_face(&ray, 0, 1e-6).unwrap();
    assert!((t - 7.0).abs() < 1e-12, "{t}");
    let n = surfaces[3].normal_at(ray.at(t), 0);
    assert!((n - vec3(1.0, 0.0, 0.0)).length() < 1e-12);
}

#[test]
fn writing_and_reading_back_gives_the_same_scene() {
    let s = read(SCENE).unwrap();
    let again = read(&s.to_json()).unwrap();
    assert_eq!(s, again);
}

#[test]
fn malformed_scenes_are_refused_naming_the_place_and_the_key() {
    use serde_json::json;
    let cases: Vec<(String, &str, &str)> = vec![
        ("{".into(), "line", "not valid JSON"),
        ("[1]".into(), "", "expected an object"),
        (
            with("", "schema", json!("grafika-scene/2")),
            "key \"schema\"",
            "expected",
        ),
        (with("", "schema", json!(null)), "key \"schema\"", "missing"),
        (with("", "image", json!(null)), "key \"image\"", "missing"),
        (
            with("/image", "width", json!(0)),
            "image: key \"width\"",
            "integer",
        ),
        (
            with("/image", "height", json!("30")),
            "image: key \"height\"",
            "integer",
        ),
        (
            with("/camera", "eye", json!([0, 0])),
            "camera: key \"eye\"",
            "[x, y, z]",
        ),
        (
            with("/camera", "look_at", json!([0, 0, 5])),
            "camera: key \"look_at\"",
            "equals the eye",
        ),
        (
            with("/camera", "up", json!([0, 0, 1])),
            "camera: key \"up\"",
            "parallel",
        ),
        (
            with("/camera", "vfov_deg", json!(180)),
            "camera: key \"vfov_deg\"",
            "angle",
        ),
        (
            with("/camera", "projection", json!("fisheye")),
            "camera: key \"projection\"",
            "fisheye",
        ),
        (
            with("/materials/m", "kd", json!(null)),
            "materials \"m\": key \"kd\"",
            "missing",
        ),
        (
            with("/materials/m", "ka", json!(-1)),
            "materials \"m\": key \"ka\"",
            "≥ 0",
        ),
        (
            with("/materials/m", "ior", json!(0)),
            "materials \"m\": key \"ior\"",
            "> 0",
        ),
        (
            with("/lights/0", "type", json!("spot")),
            "lights[0]: key \"type\"",
            "point",
        ),
        (
            with("/objects/0", "radius", json!(-1)),
            "objects[0] \"ball\": key \"radius\"",
            "> 0",
        ),
        (
            with("/objects/0", "radius", json!(1e101)),
            "objects[0] \"ball\": key \"radius\"",
            "too large",
        ),
        (
            with("/objects/0", "center", json!([0, 1e101, 0])),
            "objects[0] \"ball\": key \"center\"",
            "at most 1e100",
        ),
        (
            with("/objects/0", "radius", json!(null)),
            "objects[0] \"ball\": key \"radius\"",
            "missing",
        ),
        (
            with("/objects/0", "center", json!([0, "x", 0])),
            "objects[0] \"ball\": key \"center\"",
            "finite",
        ),
        (
            with("/objects/0", "material", json!("gold")),
            "objects[0] \"ball\": key \"material\"",
            "no material named \"gold\"",
        ),
        (
            with("/objects/0", "type", json!("torus")),
            "objects[0] \"ball\": key \"type\"",
            "unknown type",
        ),
        (
            with("/objects/1", "normal", json!([0, 0, 0])),
            "objects[1]: key \"normal\"",
            "zero",
        ),
        (
            with("/objects/1/checker", "colors", json!([[1, 1, 1]])),
            "objects[1]: key \"checker\": key \"colors\"",
            "two",
        ),
        (
            with("/objects/2", "vertices", json!([[0, 0, 0], [1, 0, 0]])),
            "objects[2]: key \"vertices\"",
            "at least 3",
        ),
        (
            with(
                "/objects/2",
                "vertices",
                json!([[0, 0, 0], [1, 1, 1], [2, 2, 2]]),
            ),
            "objects[2]: key \"vertices\"",
            "degenerate",
        ),
        (
            with(
                "/objects/2",
                "vertices",
                json!([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0.5]]),
            ),
            "objects[2]: key \"vertices\"",
            "not planar",
        ),
        (
            with(
                "/objects/3",
                "transform",
                serde_json::Value::from(vec![0; 16]),
            ),
            "objects[3]: key \"transform\"",
            "not invertible",
        ),
        (
            with("/objects/3", "transform", json!([1, 2, 3])),
            "objects[3]: key \"transform\"",
            "16",
        ),
        (
            with("/objects/3/objects/0", "radius", json!(0)),
            "objects[3].objects[0]: key \"radius\"",
            "> 0",
        ),
        (
            with("/objects/0", "type", json!("mesh")),
            "objects[0] \"ball\": key \"file\"",
            "missing",
        ),
        (
            with("/objects/0", "file", json!("no/such.obj")).replace("\"sphere\"", "\"mesh\""),
            "objects[0] \"ball\": key \"file\"",
            "such.obj",
        ),
        (
            SCENE.replace(
                "\"radius\": 1, \"material\": \"m\", \"name\"",
                "\"radius\": 1e999, \"material\": \"m\", \"name\"",
            ),
            "line",
            "not valid JSON",
        ),
    ];
    for (text, at, detail) in cases {
        let (got_at, got_detail) = refusal(&text);
        assert!(
            got_at.starts_with(at),
            "at {got_at:?}, wanted {at:?} ({got_detail})"
        );
        assert!(
            got_detail.contains(detail),
            "{got_at}: {got_detail:?} lacks {detail:?}"
        );
    }
}

#[test]
fn deep_nesting_is_refused() {
    let mut objects =
        r#"{ "type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m" }"#.to_string();
    for _ in 0..70 {
        objects = format!(r#"{{ "type": "group", "objects": [{objects}] }}"#);
    }
    let text = with("", "objects", serde_json::Value::Null).replace(
        "\"schema\"",
        &format!("\"objects\": [{objects}], \"schema\""),
    );
    let (_, detail) = refusal(&text);
    assert!(
        detail.contains("nest") || detail.contains("JSON"),
        "{detail}"
    );
}

#[test]
fn obj_meshes_read_their_subset_and_refuse_the_rest() {
    let p = std::path::Path::new("m.obj");
    let text = "# a square and a triangle\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\n\
                vt 0 0\nf 1//1 2//1 3//1 4//1\nf -4/1 -3/1 -1/1\ns off\n";
    let m = obj::Mesh::parse(text, p).unwrap();
    assert_eq!(m.positions.len(), 4);
    assert_eq!(m.faces.len(), 2);
    assert_eq!(m.faces[0][0], (0, Some(0)));
    assert_eq!(m.faces[1], vec![(0, None), (1, None), (3, None)]);
    let w = m.to_world(None, true);
    assert_eq!(w.triangles.len(), 3, "the square is two triangles");
    assert_eq!(w.corner_normals[0][0], vec3(0.0, 0.0, 1.0));
    for (bad, detail) in [
        ("v 0 0\nf 1 1 1\n", "3 coordinates"),
        ("v 0 0 x\n", "finite"),
        ("v 0 0 0\nf 1 2 3\n", "out of range"),
        ("v 0 0 0\nf 0 1 1\n", "out of range"),
        ("v 0 0 0\nv 1 0 0\nf 1 2\n", "at least 3"),
        ("v 0 0 0\n", "no faces"),
        ("v 0 0 0\nf 1 1 1/2/3\n", "normal index"),
    ] {
        match obj::Mesh::parse(bad, p) {
            Err(Error::Scene { at, detail: d, .. }) => {
                assert!(at.starts_with("line"), "{at}");
                assert!(d.contains(detail), "{bad:?}: {d}");
            }
            other => panic!("{bad:?}: {other:?}"),
        }
    }
}

#[test]
fn concave_polygons_are_cut_into_triangles_covering_them() {
    // An L shape: area 3.
    let l = [
        vec3(0.0, 0.0, 0.0),
        vec3(2.0, 0.0, 0.0),
        vec3(2.0, 1.0, 0.0),
        vec3(1.0, 1.0, 0.0),
        vec3(1.0, 2.0, 0.0),
        vec3(0.0, 2.0, 0.0),
    ];
    let pieces = tessellate::convex_pieces(&l, vec3(0.0, 0.0, 1.0));
    assert_eq!(pieces.len(), 4);
    let area: f64 = pieces.iter().map(|p| newell_normal(p).z / 2.0).sum();
    assert!((area - 3.0).abs() < 1e-12, "{area}");
    let square = &l[..3];
    assert_eq!(
        tessellate::convex_pieces(square, vec3(0.0, 0.0, 1.0)).len(),
        1
    );
}

#[test]
fn the_camera_ray_follows_the_format() {
    let s = read(SCENE).unwrap();
    let v = s.camera.view(40, 30);
    // The centre of the picture looks straight at look_at.
    let r = v.ray_at(20.0, 15.0);
    assert!((r.dir - vec3(0.0, 0.0, -1.0)).length() < 1e-12);
    // Pixel (0, 0) is top left: x < 0, y > 0.
    let r = v.ray(0, 0);
    assert!(r.dir.x < 0.0 && r.dir.y > 0.0);
    // to_pixel inverts ray_at.
    let e = v.to_eye(r.at(3.0));
    let (x, y) = v.to_pixel(e);
    assert!((x - 0.5).abs() < 1e-9 && (y - 0.5).abs() < 1e-9, "{x} {y}");
}

#[test]
fn an_obj_mesh_written_out_reads_back_the_same() {
    let m = obj::Mesh::parse(
        "v 0 0 0\nv 1 0 0\nv 1 1 0.5\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1 4//1\nf 1 3 2\n",
        std::path::Path::new("q.obj"),
    )
    .unwrap();
    let back = obj::Mesh::parse(&m.to_obj(), std::path::Path::new("q.obj")).unwrap();
    assert_eq!(back, m);
    let t = examples::terrain(200);
    let ObjectKind::Mesh { mesh, .. } = &t.objects[0].kind else {
        panic!("the terrain is a mesh")
    };
    assert_eq!(mesh.faces.len(), 2 * 7 * 14);
    let back = obj::Mesh::parse(&mesh.to_obj(), std::path::Path::new("t.obj")).unwrap();
    assert_eq!(back.faces, mesh.faces);
}

#[test]
fn the_povray_converter_refuses_what_povray_cannot_say() {
    let clear = with(
        "/materials",
        "m",
        serde_json::json!({ "color": [1, 1, 1], "ka": 0.1, "kd": 0.5, "kt": 1.0 }),
    );
    let s = read(&clear).unwrap();
    let e = povray::to_pov(&s, 40, 30).unwrap_err().to_string();
    assert!(e.contains("kt = 1"), "{e}");
    // The ordinary scene converts, groups flattened: four surfaces, two of them spheres.
    let text = povray::to_pov(&read(SCENE).unwrap(), 40, 30).unwrap();
    assert_eq!(text.matches("sphere {").count(), 2);
    assert_eq!(text.matches("plane {").count(), 1);
    assert_eq!(text.matches("polygon {").count(), 1);
    // The sphere in the scaled group carries its matrix (POV-Ray's row-vector order: the
    // translation last).
    assert!(
        text.contains("matrix <2, 0, 0, 0, 1, 0, 0, 0, 1, 1, 2, 3>"),
        "{text}"
    );
}

mod intersections {
    //! The course's intersections (slides 412–417) against analytic and brute-force answers.

    use super::super::camera::Ray;
    use super::super::intersect::{inside_polygon, plane_t, sphere_ts};
    use crate::math::{vec3, Vec3};
    use proptest::prelude::*;

    fn arb(r: f64) -> impl Strategy<Value = Vec3> {
        (-r..r, -r..r, -r..r).prop_map(|(x, y, z)| vec3(x, y, z))
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 512, ..ProptestConfig::default() })]

        /// The plane's parameter puts the point on the plane; a ray parallel to it has none.
        #[test]
        fn ray_plane(o in arb(10.0), d in arb(1.0), q in arb(10.0), n in arb(1.0)) {
            prop_assume!(d.length() > 1e-3 && n.length() > 1e-3);
            let (d, n) = (d.normalized().unwrap(), n.normalized().unwrap());
            let ray = Ray { origin: o, dir: d };
            match plane_t(&ray, q, n) {
                Some(t) => prop_assert!((ray.at(t) - q).dot(n).abs() < 1e-9 * (1.0 + t.abs())),
                None => prop_assert!(d.dot(n) == 0.0),
            }
            // Exactly along the plane: none.
            let flat = Ray { origin: o, dir: vec3(1.0, 0.0, 0.0) };
            prop_assert_eq!(plane_t(&flat, q, vec3(0.0, 0.0, 1.0)), None);
        }

        /// Both roots of the quadratic are on the sphere, and the ray misses exactly when its
        /// line passes farther than the radius from the centre.
        #[test]
        fn ray_sphere(o in arb(10.0), d in arb(1.0), c in arb(5.0), r in 0.01f64..5.0) {
            prop_assume!(d.length() > 1e-3);
            let d = d.normalized().unwrap();
            let closest = o + d * (c - o).dot(d);
            let distance = (closest - c).length();
            match sphere_ts(o, d, c, r) {
                Some((t0, t1)) => {
                    prop_assert!(t0 <= t1);
                    for t in [t0, t1] {
                        prop_assert!(((o + d * t - c).length() - r).abs() < 1e-7 * (1.0 + r + t.abs()));
                    }
                    prop_assert!(distance <= r * (1.0 + 1e-9));
                }
                None => prop_assert!(distance >= r * (1.0 - 1e-9)),
            }
        }

        /// The projected even-odd test against the brute-force test of a convex polygon: inside
        /// exactly when the point is on the inner side of every edge, in 3D.
        #[test]
        fn ray_polygon(
            n in 3usize..9,
            turn in 0.0f64..6.3,
            axis in arb(1.0),
            centre in arb(3.0),
            (u, v) in (-1.5f64..1.5, -1.5f64..1.5),
        ) {
            prop_assume!(axis.length() > 1e-2);
            let normal = axis.normalized().unwrap();
            let e1 = normal.cross(vec3(0.3, 0.5, 0.7)).normalized().unwrap();
            let e2 = normal.cross(e1);
            let poly: Vec<Vec3> = (0..n)
                .map(|k| {
                    let a = turn + std::f64::consts::TAU * k as f64 / n as f64;
                    centre + e1 * a.cos() + e2 * a.sin()
                })
                .collect();
            let p = centre + e1 * u + e2 * v;
            // Counter-clockwise about `normal`: inside is left of every edge.
            let sides: Vec<f64> = (0..n)
                .map(|k| (poly[(k + 1) % n] - poly[k]).cross(p - poly[k]).dot(normal))
                .collect();
            prop_assume!(sides.iter().all(|s| s.abs() > 1e-9));
            let brute = sides.iter().all(|&s| s > 0.0);
            prop_assert_eq!(inside_polygon(p, &poly, normal), brute);
            prop_assert_eq!(inside_polygon(p, &poly, -normal), brute);
        }
    }

    #[test]
    fn a_concave_polygon_holds_its_inner_corner_not_its_notch() {
        // An L in the plane z = 2, seen along z.
        let l: Vec<Vec3> = [
            (0.0, 0.0),
            (3.0, 0.0),
            (3.0, 1.0),
            (1.0, 1.0),
            (1.0, 3.0),
            (0.0, 3.0),
        ]
        .iter()
        .map(|&(x, y)| vec3(x, y, 2.0))
        .collect();
        let n = vec3(0.0, 0.0, 1.0);
        for (x, y, inside) in [
            (0.5, 0.5, true),
            (2.5, 0.5, true),
            (0.5, 2.5, true),
            (2.0, 2.0, false),
            (3.5, 0.5, false),
        ] {
            assert_eq!(inside_polygon(vec3(x, y, 2.0), &l, n), inside, "({x}, {y})");
        }
    }

    #[test]
    fn an_ellipsoids_normal_is_square_to_its_surface() {
        // The grouped sphere of SCENE: twice as wide in x, about (1, 2, 3).
        let surfaces = super::read(super::SCENE).unwrap().surfaces();
        let e = &surfaces[3];
        let centre = vec3(1.0, 2.0, 3.0);
        for k in 0..50 {
            let a = f64::from(k) * 0.7;
            let from = centre + vec3(5.0 * a.cos(), 4.0 * a.sin(), 3.0 * (0.3 * a).cos());
            let hit = |target: Vec3| {
                let ray = Ray {
                    origin: from,
                    dir: (target - from).normalized().unwrap(),
                };
                ray.at(e.intersect_face(&ray, 0, 1e-9).unwrap())
            };
            let p = hit(centre);
            let n = e.normal_at(p, 0);
            // Two nearby points of the surface: the chords to them are square to the normal.
            for off in [vec3(1e-4, 0.0, 0.0), vec3(0.0, 1e-4, 1e-4)] {
                let q = hit(centre + off);
                let chord = q - p;
                assert!(
                    n.dot(chord).abs() < 1e-3 * chord.length(),
                    "{p:?}: {n:?} · {chord:?}"
                );
            }
            // And it points outwards.
            assert!(n.dot(p - centre) > 0.0);
        }
    }
}
