//! A scene's optional `animation` (`docs/scene-format.md`, "Animation"): a frame count and
//! keyframes for the camera and for named groups. [`Scene::frame`] gives frame F as a still
//! scene: camera positions interpolate linearly, group rotations along the shorter arc
//! (quaternion slerp), translations and scales linearly; before the first keyframe the first
//! holds, after the last the last.

use serde_json::{json, Value};

use super::parse::{camera_json, err, read_camera, vec_json, Obj};
use super::{Camera, Object, ObjectKind, Scene};
use crate::error::{Error, Result};
use crate::math::{vec3, Mat4, Vec3};
use crate::transform::d3;

/// The animation of a scene.
#[derive(Clone, Debug, PartialEq)]
pub struct Animation {
    /// Frames 0 to `frames` − 1.
    pub frames: u32,
    /// Camera keyframes, by frame (ascending, distinct).
    pub camera: Vec<(u32, Camera)>,
    /// Keyframes of named groups.
    pub groups: Vec<(String, Vec<GroupKey>)>,
}

/// A group's keyframe: its children are scaled, then rotated, then translated, and then go
/// through the group's own `transform`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GroupKey {
    /// The frame.
    pub frame: u32,
    /// Translation.
    pub translate: Vec3,
    /// The rotation's axis (unit).
    pub axis: Vec3,
    /// The rotation's angle in degrees.
    pub degrees: f64,
    /// Scale factors (> 0).
    pub scale: Vec3,
}

/// The keyframes around `frame`, and how far it is from the first to the second.
fn around<T>(keys: &[T], frame: u32, at: impl Fn(&T) -> u32) -> (&T, &T, f64) {
    let next = keys.partition_point(|k| at(k) <= frame);
    if next == 0 {
        return (&keys[0], &keys[0], 0.0);
    }
    if next == keys.len() {
        let last = &keys[keys.len() - 1];
        return (last, last, 0.0);
    }
    let (a, b) = (&keys[next - 1], &keys[next]);
    let t = f64::from(frame - at(a)) / f64::from(at(b) - at(a));
    (a, b, t)
}

fn lerp(a: Vec3, b: Vec3, t: f64) -> Vec3 {
    a + (b - a) * t
}

/// A unit quaternion (w, x, y, z) of `degrees` about the unit `axis`.
fn quaternion(axis: Vec3, degrees: f64) -> [f64; 4] {
    let (s, c) = (degrees.to_radians() / 2.0).sin_cos();
    [c, axis.x * s, axis.y * s, axis.z * s]
}

/// Spherical interpolation along the shorter arc.
fn slerp(a: [f64; 4], mut b: [f64; 4], t: f64) -> [f64; 4] {
    let mut dot: f64 = (0..4).map(|i| a[i] * b[i]).sum();
    if dot < 0.0 {
        b = b.map(|v| -v);
        dot = -dot;
    }
    let (wa, wb) = if dot > 0.9995 {
        (1.0 - t, t)
    } else {
        let theta = dot.min(1.0).acos();
        let s = theta.sin();
        (((1.0 - t) * theta).sin() / s, (t * theta).sin() / s)
    };
    let q: [f64; 4] = std::array::from_fn(|i| wa * a[i] + wb * b[i]);
    let n = q.iter().map(|v| v * v).sum::<f64>().sqrt();
    q.map(|v| v / n)
}

/// The rotation matrix of a unit quaternion.
fn rotation(q: [f64; 4]) -> Mat4 {
    let [w, x, y, z] = q;
    Mat4::from_rows([
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - w * z),
            2.0 * (x * z + w * y),
            0.0,
        ],
        [
            2.0 * (x * y + w * z),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - w * x),
            0.0,
        ],
        [
            2.0 * (x * z - w * y),
            2.0 * (y * z + w * x),
            1.0 - 2.0 * (x * x + y * y),
            0.0,
        ],
        [0.0, 0.0, 0.0, 1.0],
    ])
}

impl Animation {
    /// The camera at `frame` (the scene's own when there are no camera keys).
    pub fn camera_at(&self, frame: u32, still: &Camera) -> Camera {
        if self.camera.is_empty() {
            return *still;
        }
        let (a, b, t) = around(&self.camera, frame, |k| k.0);
        let (a, b) = (&a.1, &b.1);
        use super::camera::Projection::*;
        let projection = match (a.projection, b.projection) {
            (Perspective { vfov_deg: p }, Perspective { vfov_deg: q }) => Perspective {
                vfov_deg: p + (q - p) * t,
            },
            (Orthographic { height: p }, Orthographic { height: q }) => Orthographic {
                height: p + (q - p) * t,
            },
            (p, _) => p, // keys share their projection (checked when read)
        };
        Camera {
            eye: lerp(a.eye, b.eye, t),
            look_at: lerp(a.look_at, b.look_at, t),
            up: lerp(a.up, b.up, t),
            projection,
        }
    }

    /// The keyed part of group `keys`' transform at `frame`: T · R · S.
    pub fn group_at(keys: &[GroupKey], frame: u32) -> Mat4 {
        let (a, b, t) = around(keys, frame, |k| k.frame);
        let q = slerp(
            quaternion(a.axis, a.degrees),
            quaternion(b.axis, b.degrees),
            t,
        );
        d3::translate(lerp(a.translate, b.translate, t))
            * rotation(q)
            * d3::scale(lerp(a.scale, b.scale, t))
    }

    /// The animation as the file writes it.
    pub(super) fn to_json(&self) -> Value {
        let groups: serde_json::Map<String, Value> = self
            .groups
            .iter()
            .map(|(name, keys)| {
                let keys: Vec<Value> = keys
                    .iter()
                    .map(|k| {
                        json!({
                            "frame": k.frame, "translate": vec_json(k.translate),
                            "rotate": { "axis": vec_json(k.axis), "degrees": k.degrees },
                            "scale": vec_json(k.scale),
                        })
                    })
                    .collect();
                (name.clone(), Value::Array(keys))
            })
            .collect();
        let camera: Vec<Value> = self
            .camera
            .iter()
            .map(|(frame, c)| {
                let mut v = camera_json(c);
                v["frame"] = json!(frame);
                v
            })
            .collect();
        json!({ "frames": self.frames, "camera": camera, "groups": groups })
    }
}

impl Scene {
    /// Frame `frame` of the animation as a still scene (without the animation); the scene
    /// itself when it has none and `frame` is 0. Errors for a frame beyond the last and for an
    /// interpolated camera that has no view (the eye on the point looked at, up along the view).
    pub fn frame(&self, frame: u32) -> Result<Scene> {
        let frames = self.animation.as_ref().map_or(1, |a| a.frames);
        if frame >= frames {
            return Err(Error::Invalid {
                what: "frame",
                detail: format!("{frame}: the scene has frames 0 to {}", frames - 1),
            });
        }
        let mut still = self.clone();
        let Some(a) = still.animation.take() else {
            return Ok(still);
        };
        still.camera = a.camera_at(frame, &self.camera);
        let c = &still.camera;
        let f = (c.look_at - c.eye).normalized();
        if f.and_then(|f| f.cross(c.up).normalized()).is_none() {
            return Err(err(
                "animation: key \"camera\"",
                format!("at frame {frame} the camera has no view (eye on look_at, or up along the view)"),
            ));
        }
        fn walk(objects: &mut [Object], a: &Animation, frame: u32) {
            for o in objects {
                if let ObjectKind::Group { transform, objects } = &mut o.kind {
                    if let Some((_, keys)) =
                        a.groups.iter().find(|(n, _)| Some(n) == o.name.as_ref())
                    {
                        *transform = *transform * Animation::group_at(keys, frame);
                    }
                    walk(objects, a, frame);
                }
            }
        }
        walk(&mut still.objects, &a, frame);
        Ok(still)
    }
}

/// Whether some group in `objects` (at any depth) is called `name`.
fn has_group(objects: &[Object], name: &str) -> bool {
    objects.iter().any(|o| match &o.kind {
        ObjectKind::Group { objects, .. } => {
            o.name.as_deref() == Some(name) || has_group(objects, name)
        }
        _ => false,
    })
}

/// Reads `animation` (its groups must be among `objects`).
pub(super) fn read(a: &Obj, objects: &[Object]) -> Result<Animation> {
    let frames = a.integer("frames", None, 1, 1_000_000)?;
    let frame_of = |k: &Obj| k.integer("frame", None, 0, frames - 1);
    let mut camera = Vec::new();
    if let Some(keys) = a.array("camera")? {
        for (i, v) in keys.iter().enumerate() {
            let k = Obj::new(v, format!("{}[{i}]", a.key("camera")))?;
            let frame = frame_of(&k)?;
            let c = read_camera(&k)?;
            if let Some((last, first)) = camera.last().zip(camera.first()) {
                let (last, first): (&(u32, Camera), &(u32, Camera)) = (last, first);
                if frame <= last.0 {
                    return Err(err(
                        &k.key("frame"),
                        format!("{frame}: keyframes go up, {} came before", last.0),
                    ));
                }
                if std::mem::discriminant(&c.projection)
                    != std::mem::discriminant(&first.1.projection)
                {
                    return Err(err(
                        &k.key("projection"),
                        "every camera key has the first one's projection",
                    ));
                }
            }
            camera.push((frame, c));
        }
    }
    let mut groups = Vec::new();
    if let Some(v) = a.get("groups") {
        let g = Obj::new(v, a.key("groups"))?;
        for (name, keys) in g.map {
            if !has_group(objects, name) {
                return Err(err(&g.key(name), "no group of that name in the objects"));
            }
            let at = g.key(name);
            let keys = keys
                .as_array()
                .ok_or_else(|| err(&at, "expected an array of keyframes"))?;
            let mut read_keys: Vec<GroupKey> = Vec::new();
            for (i, v) in keys.iter().enumerate() {
                let k = Obj::new(v, format!("{at}[{i}]"))?;
                let frame = frame_of(&k)?;
                if read_keys.last().is_some_and(|l| frame <= l.frame) {
                    return Err(err(&k.key("frame"), format!("{frame}: keyframes go up")));
                }
                let (axis, degrees) = match k.get("rotate") {
                    None => (vec3(0.0, 1.0, 0.0), 0.0),
                    Some(r) => {
                        let r = Obj::new(r, k.key("rotate"))?;
                        let axis = r
                            .vector("axis", None)?
                            .normalized()
                            .ok_or_else(|| err(&r.key("axis"), "is zero"))?;
                        (axis, r.number("degrees", None, "degrees", |_| true)?)
                    }
                };
                let scale = k.vector("scale", Some(vec3(1.0, 1.0, 1.0)))?;
                if scale.x <= 0.0 || scale.y <= 0.0 || scale.z <= 0.0 {
                    return Err(err(&k.key("scale"), "every factor > 0"));
                }
                read_keys.push(GroupKey {
                    frame,
                    translate: k.vector("translate", Some(Vec3::default()))?,
                    axis,
                    degrees,
                    scale,
                });
            }
            if read_keys.is_empty() {
                return Err(err(&at, "no keyframes"));
            }
            groups.push((name.clone(), read_keys));
        }
    }
    Ok(Animation {
        frames,
        camera,
        groups,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const TURNTABLE: &str = include_str!("../../../../scenes/turntable.json");

    fn scene(text: &str) -> Result<Scene> {
        Scene::from_json(text, std::path::Path::new("."))
    }

    fn edited(edit: impl FnOnce(&mut Value)) -> String {
        let mut v: Value = serde_json::from_str(TURNTABLE).unwrap();
        edit(&mut v);
        v.to_string()
    }

    #[test]
    fn frames_interpolate_the_keys() {
        // Keys at 0 and 8 (nine frames): frame 4 is half way.
        let s = scene(&edited(|v| {
            v["animation"]["frames"] = json!(9);
            v["animation"]["camera"][1]["frame"] = json!(8);
            v["animation"]["groups"]["table"][1]["frame"] = json!(8);
        }))
        .unwrap();
        let first = s.frame(0).unwrap();
        assert!(first.animation.is_none());
        assert_eq!(first.camera, s.animation.as_ref().unwrap().camera[0].1);
        let mid = s.frame(4).unwrap();
        assert!((mid.camera.eye - vec3(0.0, 3.5, 6.25)).length() < 1e-12);
        match mid.camera.projection {
            super::super::camera::Projection::Perspective { vfov_deg } => {
                assert!((vfov_deg - 42.5).abs() < 1e-12)
            }
            p => panic!("{p:?}"),
        }
        // Half of 90° about y by slerp, half of the translation.
        let ObjectKind::Group { transform, .. } = &mid.objects[0].kind else {
            panic!("a group")
        };
        let want = d3::translate(vec3(0.0, 0.15, 0.0)) * d3::rotate_y(45f64.to_radians());
        assert!(transform.approx_eq(&want, 1e-12), "{transform:?}");
        // The last key holds after it; frames beyond the last are refused.
        assert!(s.frame(8).is_ok());
        assert!(s
            .frame(9)
            .unwrap_err()
            .to_string()
            .contains("frames 0 to 8"));
        // A scene without animation is its own frame 0.
        let still = scene(&edited(|v| {
            v.as_object_mut().unwrap().remove("animation");
        }))
        .unwrap();
        assert_eq!(still.frame(0).unwrap(), still);
        assert!(still.frame(1).is_err());
    }

    #[test]
    fn slerp_takes_the_shorter_arc_at_constant_speed() {
        let a = quaternion(vec3(0.0, 0.0, 1.0), 0.0);
        let b = quaternion(vec3(0.0, 0.0, 1.0), 120.0);
        for k in 0..=4 {
            let t = f64::from(k) / 4.0;
            let q = rotation(slerp(a, b, t));
            let want = d3::rotate_z((120.0 * t).to_radians());
            assert!(q.approx_eq(&want, 1e-12), "{t}");
        }
        // 300° one way is 60° the other.
        let c = quaternion(vec3(0.0, 0.0, 1.0), 300.0);
        let q = rotation(slerp(a, c, 0.5));
        assert!(q.approx_eq(&d3::rotate_z((-30f64).to_radians()), 1e-12));
    }

    #[test]
    fn animations_read_back_and_bad_ones_are_refused() {
        let s = scene(TURNTABLE).unwrap();
        let again = scene(&s.to_json()).unwrap();
        assert_eq!(again.animation, s.animation);
        for (edit, want) in [
            (
                Box::new(|v: &mut Value| v["animation"]["groups"]["chair"] = json!([{"frame": 0}]))
                    as Box<dyn Fn(&mut Value)>,
                "no group of that name",
            ),
            (
                Box::new(|v: &mut Value| v["animation"]["camera"][1]["frame"] = json!(0)),
                "keyframes go up",
            ),
            (
                Box::new(|v: &mut Value| v["animation"]["camera"][1]["frame"] = json!(8)),
                "from 0 to 7",
            ),
            (
                Box::new(|v: &mut Value| v["animation"]["frames"] = json!(0)),
                "frames",
            ),
            (
                Box::new(|v: &mut Value| {
                    v["animation"]["groups"]["table"][1]["rotate"]["axis"] = json!([0, 0, 0])
                }),
                "is zero",
            ),
            (
                Box::new(|v: &mut Value| {
                    v["animation"]["groups"]["table"][1]["scale"] = json!([1, -1, 1])
                }),
                "> 0",
            ),
            (
                Box::new(|v: &mut Value| v["animation"]["groups"]["table"] = json!([])),
                "no keyframes",
            ),
            (
                Box::new(|v: &mut Value| {
                    v["animation"]["camera"][1]["projection"] = json!("orthographic");
                    v["animation"]["camera"][1]["height"] = json!(3);
                }),
                "projection",
            ),
        ] {
            let e = scene(&edited(edit)).unwrap_err().to_string();
            assert!(e.contains(want), "{want}: {e}");
        }
        // A camera that passes through the point it looks at has no view at that frame.
        let s = scene(&edited(|v| {
            v["animation"]["frames"] = json!(9);
            v["animation"]["camera"][1]["frame"] = json!(8);
            v["animation"]["camera"][1]["eye"] = json!([0, -2, -7]);
        }))
        .unwrap();
        let broken: Vec<u32> = (0..9).filter(|f| s.frame(*f).is_err()).collect();
        assert_eq!(broken, [4]);
        assert!(s.frame(4).unwrap_err().to_string().contains("no view"));
    }
}
