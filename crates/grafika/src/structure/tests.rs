use super::*;
use crate::math::vec3;
use crate::scene::examples;
use crate::scene::Object;
use proptest::prelude::*;

fn sizes(name: &str) -> Option<usize> {
    match name {
        "sphere-field" => Some(20),
        "terrain" => Some(200),
        _ => None,
    }
}

/// Every example scene reads into structures and back out unchanged, and the structures'
/// traversal gives the scene's own surfaces (geometry and material, in order).
#[test]
fn scenes_load_into_structures_and_save_back_unchanged() {
    for name in examples::NAMES {
        let scene = examples::by_name(name, sizes(name)).unwrap();
        let mut st = Structures::new();
        let root = st.from_scene(&scene.objects);
        assert_eq!(st.to_objects(root), scene.objects, "{name}");
        let t = st.traverse();
        let want = scene.surfaces();
        assert_eq!(t.surfaces.len(), want.len(), "{name}");
        for (got, want) in t.surfaces.iter().zip(&want) {
            assert_eq!(got.shape, want.shape, "{name} {}", want.path);
            assert_eq!(got.material, want.material, "{name} {}", want.path);
            if want.name.is_some() {
                assert_eq!(got.name, want.name, "{name} {}", want.path);
            }
        }
    }
}

fn sphere(x: f64) -> Element {
    Element::Primitive(Primitive::Sphere {
        center: vec3(x, 0.0, 0.0),
        radius: 0.5,
    })
}

/// A traversal after no edit derives nothing; moving one object derives only it.
#[test]
fn only_what_changed_is_derived_again() {
    let mut st = Structures::new();
    let root = st.create(None);
    let mut children = Vec::new();
    for k in 0..10 {
        let c = st.create(Some(format!("group {k}")));
        st.open(c).unwrap();
        st.insert(Element::Transform(crate::transform::d3::translate(vec3(
            k as f64, 0.0, 0.0,
        ))))
        .unwrap();
        for j in 0..3 {
            st.insert(Element::PickName(Some(format!("ball {k}.{j}"))))
                .unwrap();
            st.insert(sphere(j as f64)).unwrap();
        }
        children.push(c);
    }
    st.open(root).unwrap();
    for &c in &children {
        st.insert(Element::Execute(c)).unwrap();
    }
    st.close();
    st.post(root).unwrap();
    let first = st.traverse();
    assert_eq!(first.derived, 30);
    assert_eq!(st.traverse().derived, 0);
    // ball 4.1 is element 4 of group 4 (transform, name, ball, name, ball …)
    let k = first
        .paths
        .iter()
        .position(|p| p.name.as_deref() == Some("ball 4.1"))
        .unwrap();
    let path = first.paths[k].clone();
    assert_eq!(path.target(), (children[4], 4));
    let to_world = st.transform_at(&path);
    st.translate(children[4], 4, to_world, vec3(0.0, 2.0, 0.0))
        .unwrap();
    let after = st.traverse();
    assert_eq!(after.derived, 3, "group 4's three balls, nothing else");
    let moved = &after.surfaces[k];
    let Shape::Sphere { center, .. } = &moved.shape else {
        panic!("a sphere")
    };
    let to_world = to_world.unwrap();
    assert_eq!(to_world.transform_point(*center), Some(vec3(5.0, 2.0, 0.0)));
    for (j, (a, b)) in first.surfaces.iter().zip(&after.surfaces).enumerate() {
        if j != k {
            assert_eq!(a, b);
        }
    }
}

/// PHIGS's element pointer: insert after it, replace and delete at it.
#[test]
fn the_element_pointer_edits_as_phigs_says() {
    let mut st = Structures::new();
    let s = st.create(None);
    st.open(s).unwrap();
    st.insert(sphere(0.0)).unwrap();
    st.insert(sphere(2.0)).unwrap();
    st.set_pointer(1).unwrap();
    st.insert(sphere(1.0)).unwrap();
    assert_eq!(st.pointer(), Some((s, 2)));
    assert_eq!(
        st.get(s).unwrap().elements(),
        [sphere(0.0), sphere(1.0), sphere(2.0)]
    );
    st.replace(sphere(1.5)).unwrap();
    st.set_pointer(1).unwrap();
    st.delete().unwrap();
    assert_eq!(st.pointer(), Some((s, 0)));
    assert_eq!(st.get(s).unwrap().elements(), [sphere(1.5), sphere(2.0)]);
    assert!(st.delete().is_err(), "nothing before the first element");
    assert!(st.replace(sphere(9.0)).is_err());
    st.set_pointer(99).unwrap();
    assert_eq!(st.pointer(), Some((s, 2)), "clamped to the end");
}

/// Bad edits are refused with a message and change nothing.
#[test]
fn bad_edits_are_refused() {
    let mut st = Structures::new();
    assert!(st.insert(sphere(0.0)).is_err(), "no open structure");
    let a = st.create(None);
    let b = st.create(None);
    st.open(a).unwrap();
    st.insert(Element::Execute(b)).unwrap();
    st.open(b).unwrap();
    let cycle = st.insert(Element::Execute(a)).unwrap_err().to_string();
    assert!(cycle.contains("cycle"), "{cycle}");
    assert!(st.insert(Element::Execute(b)).is_err(), "itself");
    assert!(st.insert(Element::Execute(StructureId(77))).is_err());
    let mut nan = Mat4::identity();
    nan.m[5] = f64::NAN;
    assert!(st.insert(Element::Transform(nan)).is_err());
    let mut flat = Mat4::identity();
    flat.m[10] = 0.0;
    assert!(st.insert(Element::Transform(flat)).is_err(), "singular");
    assert!(st
        .insert(Element::Primitive(Primitive::Sphere {
            center: vec3(0.0, 0.0, 0.0),
            radius: -1.0
        }))
        .is_err());
    assert!(st
        .insert(Element::Primitive(Primitive::Polygon {
            vertices: vec![vec3(0.0, 0.0, 0.0)]
        }))
        .is_err());
    assert!(st.get(b).unwrap().elements().is_empty());
    assert!(st.open(StructureId(77)).is_err());
    assert!(st.post(StructureId(77)).is_err());
    assert!(
        st.translate(a, 0, None, vec3(1.0, 0.0, 0.0)).is_err(),
        "not a primitive"
    );
}

/// One random edit on a store of four structures.
#[derive(Clone, Debug)]
enum Edit {
    Pointer(u8, usize),
    Insert(u8, usize, u8, f64),
    Replace(u8, usize, u8, f64),
    Delete(u8, usize),
    Traverse,
}

fn element(kind: u8, x: f64, ids: &[StructureId]) -> Element {
    match kind % 5 {
        0 => sphere(x),
        1 => Element::Transform(crate::transform::d3::translate(vec3(x, 1.0, 0.0))),
        2 => Element::Material((x.abs() as usize) % 3),
        3 => Element::PickName(Some(format!("n{}", x as i64))),
        _ => Element::Execute(ids[(x.abs() as usize) % ids.len()]),
    }
}

fn edits() -> impl Strategy<Value = Vec<Edit>> {
    let s = 0u8..4;
    let at = 0usize..8;
    let e = prop_oneof![
        (s.clone(), at.clone()).prop_map(|(s, a)| Edit::Pointer(s, a)),
        (s.clone(), at.clone(), any::<u8>(), -5.0f64..5.0)
            .prop_map(|(s, a, k, x)| Edit::Insert(s, a, k, x)),
        (s.clone(), at.clone(), any::<u8>(), -5.0f64..5.0)
            .prop_map(|(s, a, k, x)| Edit::Replace(s, a, k, x)),
        (s, at).prop_map(|(s, a)| Edit::Delete(s, a)),
        Just(Edit::Traverse),
    ];
    proptest::collection::vec(e, 0..60)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    /// Random edit sequences (refused ones included), with traversals between them, then a
    /// traversal: the same surfaces and paths as building the final structures from scratch in
    /// a new store and traversing that once.
    #[test]
    fn edits_then_traversal_equal_building_from_scratch(seq in edits()) {
        let mut st = Structures::new();
        let ids: Vec<StructureId> = (0..4).map(|k| st.create(Some(format!("s{k}")))).collect();
        st.post(ids[0]).unwrap();
        st.post(ids[3]).unwrap();
        for e in &seq {
            let _ = match e {
                Edit::Pointer(s, a) => st.open(ids[*s as usize]).and_then(|_| st.set_pointer(*a)),
                Edit::Insert(s, a, k, x) => st
                    .open(ids[*s as usize])
                    .and_then(|_| st.set_pointer(*a))
                    .and_then(|_| st.insert(element(*k, *x, &ids))),
                Edit::Replace(s, a, k, x) => st
                    .open(ids[*s as usize])
                    .and_then(|_| st.set_pointer(*a))
                    .and_then(|_| st.replace(element(*k, *x, &ids))),
                Edit::Delete(s, a) => st
                    .open(ids[*s as usize])
                    .and_then(|_| st.set_pointer(*a))
                    .and_then(|_| st.delete()),
                Edit::Traverse => {
                    st.traverse();
                    Ok(())
                }
            };
        }
        let got = st.traverse();
        let mut fresh = Structures::new();
        for &id in &ids {
            let s = st.get(id).unwrap();
            let n = fresh.create(s.name.clone());
            prop_assert_eq!(n, id);
        }
        for &id in &ids {
            fresh.open(id).unwrap();
            for e in st.get(id).unwrap().elements() {
                fresh.insert(e.clone()).unwrap();
            }
        }
        fresh.post(ids[0]).unwrap();
        fresh.post(ids[3]).unwrap();
        let want = fresh.traverse();
        prop_assert_eq!(&got.surfaces, &want.surfaces);
        prop_assert_eq!(&got.paths, &want.paths);
        // and the saved objects read back into the same surfaces
        let mut again = Structures::new();
        let objects: Vec<Object> = ids[..1].iter().chain(&ids[3..]).flat_map(|&r| st.to_objects(r)).collect();
        again.from_scene(&objects);
        let reread = again.traverse();
        prop_assert_eq!(reread.surfaces.len(), want.surfaces.len());
        for (a, b) in reread.surfaces.iter().zip(&want.surfaces) {
            prop_assert_eq!(a.material, b.material);
            prop_assert!(same_shape(&a.shape, &b.shape), "{:?} vs {:?}", a.shape, b.shape);
        }
    }
}

/// Shapes equal up to rounding (a saved structure's transforms compose in another order).
fn same_shape(a: &Shape, b: &Shape) -> bool {
    let close = |p: Vec3, q: Vec3| (p - q).length() < 1e-9;
    match (a, b) {
        (
            Shape::Sphere {
                center: c1,
                radius: r1,
                to_world: t1,
            },
            Shape::Sphere {
                center: c2,
                radius: r2,
                to_world: t2,
            },
        ) => {
            let world = |c: Vec3, t: &Option<(Mat4, Mat4)>| match t {
                Some((m, _)) => m.transform_point(c).unwrap(),
                None => c,
            };
            r1 == r2 && close(world(*c1, t1), world(*c2, t2))
        }
        _ => a == b,
    }
}

use crate::scene::Shape;

/// Picking by ray and picking through GL selection mode name the same surface at every pixel
/// where the ray's pick is the same in the pixel's 3 × 3 neighbourhood.
#[test]
fn ray_picking_and_gl_selection_agree() {
    let mut distinct = std::collections::HashSet::new();
    for name in ["whitted", "boxes", "shadows"] {
        let scene = examples::by_name(name, None).unwrap();
        let mut st = Structures::new();
        st.from_scene(&scene.objects);
        let t = st.traverse();
        let (w, h) = (64, 48);
        let view = scene.camera.view(w, h);
        let ray_pick = |x: i32, y: i32| {
            pick(
                &t.surfaces,
                &view.ray_at(f64::from(x) + 0.5, f64::from(y) + 0.5),
            )
            .map(|p| p.0)
        };
        let (mut compared, mut hits) = (0, 0);
        for y in (1..h as i32 - 1).step_by(3) {
            for x in (1..w as i32 - 1).step_by(3) {
                let here = ray_pick(x, y);
                let steady = (-1..=1).all(|dy| (-1..=1).all(|dx| ray_pick(x + dx, y + dy) == here));
                if !steady {
                    continue;
                }
                let gl = pick_by_selection(&t.surfaces, &view, x, y).unwrap();
                assert_eq!(gl, here, "{name} at ({x}, {y})");
                compared += 1;
                hits += usize::from(here.is_some());
                if let Some(k) = here {
                    distinct.insert((name, k));
                }
            }
        }
        assert!(
            compared > 150 && hits > 20,
            "{name}: {compared} compared, {hits} hits"
        );
    }
    assert!(distinct.len() >= 6, "{distinct:?}");
}
