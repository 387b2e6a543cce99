//! The ray tracer against POV-Ray 3.7: each scene of tests/images/povray/ traced by grafika
//! equals POV-Ray's picture of the same scene (converted one to one by `grafika povray`,
//! rendered by make_references.sh there) within its .toml tolerance.

mod common;

fn trace(name: &str) {
    let scene =
        grafika::scene::Scene::load(common::images("povray").join(format!("{name}.json"))).unwrap();
    let (w, h) = (scene.image.width, scene.image.height);
    let r = grafika::trace::render(
        &scene,
        w,
        h,
        &grafika::trace::Options::default(),
        grafika::visible::NO_PROGRESS,
    )
    .unwrap();
    common::compare("povray", name, &r.image);
}

#[test]
fn whitted() {
    // A checkered plane, a mirror sphere, a glass sphere, two lights.
    trace("whitted");
}

#[test]
fn meshes() {
    // OBJ meshes flat and smooth under group transforms, an ellipsoid, a non-convex mirror.
    trace("meshes");
}

#[test]
fn glass() {
    // Shadows through glass (kt products), a glass pane, total internal reflection.
    trace("glass");
}

#[test]
fn ortho() {
    // An orthographic camera, a transformed checkerboard, a sheared sphere, no shadows.
    trace("ortho");
}
