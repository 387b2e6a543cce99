//! The object-space methods (scanline shadows, two-pass, shadow volumes) against the shadow
//! rays, on the random scenes of [`super::tests`].

use super::tests::{distance_to_edges, scene, seen};
use super::*;

/// The mask of `method` against the reference on scene `seed`: every pixel more than one
/// pixel from a shadow edge of the reference agrees. Returns how many pixels are shadowed and
/// how many differ (all near edges).
fn agreement(seed: u64, method: Method, algorithm: visible::Algorithm) -> (usize, usize) {
    agreement_on(
        &scene(seed),
        &format!("seed {seed}"),
        method,
        algorithm,
        &Options::default(),
    )
}

fn agreement_on(
    scene: &Scene,
    label: &str,
    method: Method,
    algorithm: visible::Algorithm,
    options: &Options,
) -> (usize, usize) {
    let scene = scene.clone();
    let surfaces = scene.surfaces();
    let mut stats = Stats::default();
    let vis = visible::visibility(&scene, &surfaces, algorithm, 320, 240, &mut stats).unwrap();
    let want = reference(&scene, &surfaces, &vis);
    let edges = distance_to_edges(&want);
    let got = mask(&scene, &surfaces, &vis, method, options, &mut stats).unwrap();
    let mut wrong = 0;
    for j in 0..240 {
        for i in 0..320 {
            if got.shadowed(i, j, 0) != want.shadowed(i, j, 0) {
                wrong += 1;
                let d = edges[(j * 320 + i) as usize];
                assert!(
                    d <= 1,
                    "{label}, {}: pixel ({i}, {j}) differs {d} px from a shadow edge",
                    method.name()
                );
            }
        }
    }
    (want.s.iter().filter(|&&s| s < 0.5).count(), wrong)
}

#[test]
fn scanline_shadows_agree_with_shadow_rays() {
    for seed in 20..24 {
        let (shadowed, wrong) = agreement(seed, Method::Scanline, visible::Algorithm::Scanline);
        assert!(shadowed > 2000, "seed {seed}: {shadowed}");
        assert!(wrong * 50 < shadowed, "seed {seed}: {wrong} of {shadowed}");
    }
}

#[test]
fn two_pass_shadows_agree_with_shadow_rays() {
    for seed in 30..34 {
        let (shadowed, wrong) = agreement(seed, Method::TwoPass, visible::Algorithm::ZBuffer);
        assert!(shadowed > 2000, "seed {seed}: {shadowed}");
        assert!(wrong * 50 < shadowed, "seed {seed}: {wrong} of {shadowed}");
    }
}

#[test]
fn shadow_volumes_agree_with_shadow_rays_counted_either_way() {
    for seed in 40..43 {
        for counting in [
            volumes::Counting::Auto,
            volumes::Counting::ZPass,
            volumes::Counting::ZFail,
        ] {
            let options = Options {
                counting,
                ..Options::default()
            };
            let (shadowed, wrong) = agreement_on(
                &scene(seed),
                &format!("seed {seed}"),
                Method::Volumes,
                visible::Algorithm::ZBuffer,
                &options,
            );
            assert!(shadowed > 2000, "seed {seed}: {shadowed}");
            assert!(
                wrong * 50 < shadowed,
                "seed {seed} {counting:?}: {wrong} of {shadowed}"
            );
        }
    }
}

/// The eye under a slab, in its shadow: z-pass counts wrongly there, z-fail (which the
/// automatic rule then picks) does not.
#[test]
fn an_eye_in_shadow_needs_z_fail() {
    let mut s = scene(41);
    s.objects.truncate(1);
    s.objects.push(crate::scene::Object {
        name: Some("roof".into()),
        kind: crate::scene::ObjectKind::Mesh {
            file: "roof.obj".into(),
            smooth: false,
            material: 0,
            mesh: std::sync::Arc::new(super::tests::cuboid(
                crate::math::vec3(4.0, 0.1, 4.0),
                crate::math::vec3(0.0, 1.0, 0.0),
                0.0,
                crate::math::vec3(0.0, 5.0, 0.0),
            )),
        },
    });
    s.lights[0].position = crate::math::vec3(0.5, 9.0, -0.5);
    s.camera.eye = crate::math::vec3(1.0, 2.0, 1.5);
    s.camera.look_at = crate::math::vec3(-3.0, 0.0, -5.0);
    let z_fail = Options {
        counting: volumes::Counting::ZFail,
        ..Options::default()
    };
    let (shadowed, wrong) = agreement_on(
        &s,
        "eye in shadow",
        Method::Volumes,
        visible::Algorithm::ZBuffer,
        &Options::default(),
    );
    assert!(shadowed > 10_000, "{shadowed}");
    assert!(wrong * 50 < shadowed, "{wrong} of {shadowed}");
    agreement_on(
        &s,
        "eye in shadow",
        Method::Volumes,
        visible::Algorithm::ZBuffer,
        &z_fail,
    );
    let (surfaces, vis, mut stats) = seen(&s, 320, 240);
    let z_pass = Options {
        counting: volumes::Counting::ZPass,
        ..Options::default()
    };
    let want = reference(&s, &surfaces, &vis);
    let got = mask(&s, &surfaces, &vis, Method::Volumes, &z_pass, &mut stats).unwrap();
    let wrong = (0..want.s.len())
        .filter(|&k| (want.s[k] < 0.5) != (got.s[k] < 0.5))
        .count();
    assert!(wrong > 10_000, "z-pass is wrong in shadow: {wrong}");
    assert_eq!(stats.get("z-fail lights"), 0);
    let mut auto = Stats::default();
    mask(
        &s,
        &surfaces,
        &vis,
        Method::Volumes,
        &Options::default(),
        &mut auto,
    )
    .unwrap();
    assert_eq!(auto.get("z-fail lights"), 1, "{auto:?}");
}

/// Every object-space method (and projected shadows, on the ground) agrees with the shadow
/// rays in the degenerate cases: solids standing on the ground (coplanar occluder and
/// receiver), a light far away (parallel, at 10⁷ times the scene's size), a light inside a
/// box, a light on the ground plane, an occluder above the light.
#[test]
fn degenerate_lights_agree_with_shadow_rays() {
    let standing = crate::scene::examples::shadows();
    let mut parallel = scene(50);
    parallel.lights[0].position = crate::math::vec3(1.0, 3.0, 2.0) * 1e7;
    let mut inside = scene(51);
    inside.lights[0].position = match &inside.surfaces()[1].shape {
        crate::scene::Shape::Mesh(m) => {
            m.positions
                .iter()
                .fold(crate::math::Vec3::default(), |a, &p| a + p)
                * (1.0 / 8.0)
        }
        _ => unreachable!(),
    };
    let mut on_ground = scene(52);
    on_ground.lights[0].position.y = 0.0;
    let mut low = scene(53);
    low.lights[0].position.y = 2.0;
    for (name, s) in [
        ("standing", &standing),
        ("parallel", &parallel),
        ("inside", &inside),
        ("on the ground", &on_ground),
        ("low", &low),
    ] {
        for method in [Method::Scanline, Method::TwoPass, Method::Volumes] {
            let (shadowed, wrong) = agreement_on(
                s,
                name,
                method,
                visible::Algorithm::ZBuffer,
                &Options::default(),
            );
            assert!(
                wrong * 50 <= shadowed.max(50),
                "{name}, {}: {wrong} of {shadowed}",
                method.name()
            );
        }
    }
}
