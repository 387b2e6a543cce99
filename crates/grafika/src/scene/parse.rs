//! Reading and writing `grafika-scene/1` JSON (`docs/scene-format.md`). Every refusal names the
//! place and the key: `objects[2] "floor": key "radius": expected a number > 0`.

use std::path::Path;
use std::sync::Arc;

use serde_json::{json, Map, Value};

use super::*;
use crate::math::vec3;

/// How deep groups may nest.
const MAX_NESTING: usize = 64;

/// The largest magnitude a scene number may have: squares and products of a few stay finite
/// in f64 (areas, normals, plane equations).
pub(crate) const MAX_MAGNITUDE: f64 = 1e100;

/// Whether `x` is a number the renderers can work with.
fn usable(x: f64) -> bool {
    x.is_finite() && x.abs() <= MAX_MAGNITUDE
}

pub(super) fn err(at: &str, detail: impl Into<String>) -> Error {
    Error::Scene {
        file: None,
        at: at.to_string(),
        detail: detail.into(),
    }
}

/// The place of `key` in `at`.
fn key_at(at: &str, key: &str) -> String {
    if at.is_empty() {
        format!("key \"{key}\"")
    } else {
        format!("{at}: key \"{key}\"")
    }
}

/// A JSON object and where it is, for reading its keys.
pub(super) struct Obj<'a> {
    pub(super) map: &'a Map<String, Value>,
    at: String,
}

impl<'a> Obj<'a> {
    pub(super) fn new(v: &'a Value, at: String) -> Result<Obj<'a>> {
        match v.as_object() {
            Some(map) => Ok(Obj { map, at }),
            None => Err(err(&at, format!("expected an object, got {}", kind(v)))),
        }
    }

    pub(super) fn key(&self, key: &str) -> String {
        key_at(&self.at, key)
    }

    pub(super) fn get(&self, key: &str) -> Option<&'a Value> {
        self.map.get(key)
    }

    pub(super) fn required(&self, key: &str) -> Result<&'a Value> {
        self.get(key)
            .ok_or_else(|| err(&self.key(key), "missing (required)"))
    }

    /// A finite number, checked by `ok` (described by `what`).
    pub(super) fn number(
        &self,
        key: &str,
        default: Option<f64>,
        what: &str,
        ok: fn(f64) -> bool,
    ) -> Result<f64> {
        let v = match (self.get(key), default) {
            (None, Some(d)) => return Ok(d),
            (None, None) => return Err(err(&self.key(key), "missing (required)")),
            (Some(v), _) => v,
        };
        match v.as_f64() {
            Some(x) if usable(x) && ok(x) => Ok(x),
            Some(x) if x.is_finite() && !usable(x) => Err(err(
                &self.key(key),
                format!("{x:e} is too large (at most {MAX_MAGNITUDE:e})"),
            )),
            _ => Err(err(
                &self.key(key),
                format!("expected {what}, got {}", show(v)),
            )),
        }
    }

    pub(super) fn integer(
        &self,
        key: &str,
        default: Option<u32>,
        min: u32,
        max: u32,
    ) -> Result<u32> {
        let v = match (self.get(key), default) {
            (None, Some(d)) => return Ok(d),
            (None, None) => return Err(err(&self.key(key), "missing (required)")),
            (Some(v), _) => v,
        };
        match v.as_u64() {
            Some(x) if (u64::from(min)..=u64::from(max)).contains(&x) => Ok(x as u32),
            _ => Err(err(
                &self.key(key),
                format!("expected an integer from {min} to {max}, got {}", show(v)),
            )),
        }
    }

    pub(super) fn vector(&self, key: &str, default: Option<Vec3>) -> Result<Vec3> {
        match (self.get(key), default) {
            (None, Some(d)) => Ok(d),
            (None, None) => Err(err(&self.key(key), "missing (required)")),
            (Some(v), _) => vector(v, &self.key(key)),
        }
    }

    pub(super) fn boolean(&self, key: &str, default: bool) -> Result<bool> {
        match self.get(key) {
            None => Ok(default),
            Some(Value::Bool(b)) => Ok(*b),
            Some(v) => Err(err(
                &self.key(key),
                format!("expected true or false, got {}", show(v)),
            )),
        }
    }

    pub(super) fn string(&self, key: &str) -> Result<Option<&'a str>> {
        match self.get(key) {
            None => Ok(None),
            Some(Value::String(s)) => Ok(Some(s)),
            Some(v) => Err(err(
                &self.key(key),
                format!("expected a string, got {}", show(v)),
            )),
        }
    }

    pub(super) fn array(&self, key: &str) -> Result<Option<&'a Vec<Value>>> {
        match self.get(key) {
            None => Ok(None),
            Some(Value::Array(a)) => Ok(Some(a)),
            Some(v) => Err(err(
                &self.key(key),
                format!("expected an array, got {}", show(v)),
            )),
        }
    }
}

fn kind(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "an object",
    }
}

/// A value as a message shows it: short ones whole, others by kind.
fn show(v: &Value) -> String {
    let s = v.to_string();
    if s.len() <= 40 {
        s
    } else {
        kind(v).to_string()
    }
}

fn vector(v: &Value, at: &str) -> Result<Vec3> {
    let bad = || {
        err(
            at,
            format!(
                "expected [x, y, z] of finite numbers of at most {MAX_MAGNITUDE:e}, got {}",
                show(v)
            ),
        )
    };
    let a = v.as_array().ok_or_else(bad)?;
    if a.len() != 3 {
        return Err(bad());
    }
    let c: Vec<f64> = a
        .iter()
        .filter_map(Value::as_f64)
        .filter(|&x| usable(x))
        .collect();
    if c.len() != 3 {
        return Err(bad());
    }
    Ok(vec3(c[0], c[1], c[2]))
}

fn non_negative(x: f64) -> bool {
    x >= 0.0
}

fn positive(x: f64) -> bool {
    x > 0.0
}

/// Reads a scene.
pub(super) fn read(text: &str, base: &Path) -> Result<Scene> {
    let root: Value = serde_json::from_str(text).map_err(|e| {
        err(
            &format!("line {} column {}", e.line(), e.column()),
            format!("not valid JSON: {e}"),
        )
    })?;
    let top = Obj::new(&root, String::new())?;
    match top.get("schema") {
        Some(Value::String(s)) if s == SCHEMA => {}
        Some(v) => {
            return Err(err(
                &top.key("schema"),
                format!("expected \"{SCHEMA}\", got {}", show(v)),
            ))
        }
        None => {
            return Err(err(
                &top.key("schema"),
                format!("missing (required: \"{SCHEMA}\")"),
            ))
        }
    }
    let name = top.string("name")?.unwrap_or("").to_string();
    let image = Obj::new(top.required("image")?, "image".into())?;
    let image = ImageSpec {
        width: image.integer("width", None, 1, 32768)?,
        height: image.integer("height", None, 1, 32768)?,
        samples_per_pixel: image.integer("samples_per_pixel", Some(1), 1, 4096)?,
    };
    let camera = read_camera(&Obj::new(top.required("camera")?, "camera".into())?)?;
    let render = match top.get("render") {
        None => RenderSettings::default(),
        Some(v) => read_render(&Obj::new(v, "render".into())?)?,
    };
    let lights = match top.array("lights")? {
        None => Vec::new(),
        Some(a) => a
            .iter()
            .enumerate()
            .map(|(i, v)| read_light(&Obj::new(v, format!("lights[{i}]"))?))
            .collect::<Result<_>>()?,
    };
    let materials = match top.get("materials") {
        None => Vec::new(),
        Some(v) => {
            let m = Obj::new(v, "materials".into())?;
            m.map
                .iter()
                .map(|(k, v)| {
                    Ok((
                        k.clone(),
                        read_material(&Obj::new(v, format!("materials \"{k}\""))?)?,
                    ))
                })
                .collect::<Result<Vec<_>>>()?
        }
    };
    let objects = match top.array("objects")? {
        None => Vec::new(),
        Some(a) => read_objects(a, "objects", &materials, base, 0)?,
    };
    let animation = match top.get("animation") {
        None => None,
        Some(v) => Some(super::animation::read(
            &Obj::new(v, "animation".into())?,
            &objects,
        )?),
    };
    Ok(Scene {
        name,
        image,
        camera,
        render,
        lights,
        materials,
        objects,
        base: base.to_path_buf(),
        animation,
    })
}

pub(super) fn read_camera(c: &Obj) -> Result<Camera> {
    let eye = c.vector("eye", None)?;
    let look_at = c.vector("look_at", None)?;
    let up = c.vector("up", None)?;
    let projection = match c.string("projection")? {
        None | Some("perspective") => camera::Projection::Perspective {
            vfov_deg: c.number("vfov_deg", None, "an angle in (0, 180) degrees", |a| {
                a > 0.0 && a < 180.0
            })?,
        },
        Some("orthographic") => camera::Projection::Orthographic {
            height: c.number("height", None, "a number > 0", positive)?,
        },
        Some(p) => {
            return Err(err(
                &c.key("projection"),
                format!("expected \"perspective\" or \"orthographic\", got \"{p}\""),
            ))
        }
    };
    let f = (look_at - eye)
        .normalized()
        .ok_or_else(|| err(&c.key("look_at"), "equals the eye"))?;
    if f.cross(up).normalized().is_none() {
        return Err(err(
            &c.key("up"),
            "is zero or parallel to the view direction",
        ));
    }
    Ok(Camera {
        eye,
        look_at,
        up,
        projection,
    })
}

fn read_render(r: &Obj) -> Result<RenderSettings> {
    let d = RenderSettings::default();
    if let Some(v) = r.get("output") {
        if v != "linear" {
            return Err(err(
                &r.key("output"),
                format!("expected \"linear\", got {}", show(v)),
            ));
        }
    }
    Ok(RenderSettings {
        max_depth: r.integer("max_depth", Some(d.max_depth), 1, 64)?,
        background: r.vector("background", Some(d.background))?,
        ambient_light: r.vector("ambient_light", Some(d.ambient_light))?,
        shadows: r.boolean("shadows", d.shadows)?,
        shadow_epsilon: r.number(
            "shadow_epsilon",
            Some(d.shadow_epsilon),
            "a number ≥ 0",
            non_negative,
        )?,
    })
}

fn read_light(l: &Obj) -> Result<PointLight> {
    match l.string("type")? {
        Some("point") => {}
        Some(t) => {
            return Err(err(
                &l.key("type"),
                format!("expected \"point\", got \"{t}\""),
            ))
        }
        None => return Err(err(&l.key("type"), "missing (required: \"point\")")),
    }
    Ok(PointLight {
        position: l.vector("position", None)?,
        color: l.vector("color", None)?,
    })
}

fn read_material(m: &Obj) -> Result<Material> {
    let k = |key, default| m.number(key, default, "a number ≥ 0", non_negative);
    Ok(Material {
        color: m.vector("color", None)?,
        ka: k("ka", None)?,
        kd: k("kd", None)?,
        ks: k("ks", Some(0.0))?,
        shininess: k("shininess", Some(1.0))?,
        kr: k("kr", Some(0.0))?,
        kt: k("kt", Some(0.0))?,
        ior: m.number("ior", Some(1.0), "a number > 0", positive)?,
    })
}

fn read_objects(
    a: &[Value],
    prefix: &str,
    materials: &[(String, Material)],
    base: &Path,
    depth: usize,
) -> Result<Vec<Object>> {
    if depth > MAX_NESTING {
        return Err(err(
            prefix,
            format!("groups nest deeper than {MAX_NESTING}"),
        ));
    }
    let mut out = Vec::with_capacity(a.len());
    for (i, v) in a.iter().enumerate() {
        let place = format!("{prefix}[{i}]");
        let o = Obj::new(v, place.clone())?;
        let name = o.string("name")?.map(str::to_string);
        let o = Obj {
            map: o.map,
            at: match &name {
                Some(n) => format!("{place} \"{n}\""),
                None => place.clone(),
            },
        };
        let material = || -> Result<usize> {
            let m = o.string("material")?;
            let m = m.ok_or_else(|| err(&o.key("material"), "missing (required)"))?;
            materials
                .iter()
                .position(|(n, _)| n == m)
                .ok_or_else(|| err(&o.key("material"), format!("no material named \"{m}\"")))
        };
        let kind = match o.string("type")? {
            Some("sphere") => ObjectKind::Sphere {
                center: o.vector("center", None)?,
                radius: o.number("radius", None, "a number > 0", positive)?,
                material: material()?,
            },
            Some("plane") => {
                let normal = o.vector("normal", None)?;
                let normal = normal
                    .normalized()
                    .ok_or_else(|| err(&o.key("normal"), "is the zero vector"))?;
                let checker = match o.get("checker") {
                    None => None,
                    Some(c) => Some(read_checker(&Obj::new(c, o.key("checker"))?)?),
                };
                ObjectKind::Plane {
                    point: o.vector("point", None)?,
                    normal,
                    material: material()?,
                    checker,
                }
            }
            Some("polygon") => {
                let vs = o
                    .array("vertices")?
                    .ok_or_else(|| err(&o.key("vertices"), "missing (required)"))?;
                let vertices = vs
                    .iter()
                    .enumerate()
                    .map(|(k, v)| vector(v, &format!("{}[{k}]", o.key("vertices"))))
                    .collect::<Result<Vec<_>>>()?;
                check_polygon(&vertices).map_err(|d| err(&o.key("vertices"), d))?;
                ObjectKind::Polygon {
                    vertices,
                    material: material()?,
                }
            }
            Some("mesh") => {
                let file = o
                    .string("file")?
                    .ok_or_else(|| err(&o.key("file"), "missing (required)"))?;
                let mesh = obj::Mesh::load(&base.join(file))
                    .map_err(|e| err(&o.key("file"), e.to_string()))?;
                ObjectKind::Mesh {
                    file: file.to_string(),
                    smooth: o.boolean("smooth", false)?,
                    material: material()?,
                    mesh: Arc::new(mesh),
                }
            }
            Some("group") => {
                let transform = match o.get("transform") {
                    None => Mat4::identity(),
                    Some(v) => {
                        let bad = || {
                            err(
                                &o.key("transform"),
                                format!("expected 16 finite numbers of at most {MAX_MAGNITUDE:e}, got {}", show(v)),
                            )
                        };
                        let a = v.as_array().ok_or_else(bad)?;
                        let m: Vec<f64> = a
                            .iter()
                            .filter_map(Value::as_f64)
                            .filter(|&x| usable(x))
                            .collect();
                        if a.len() != 16 || m.len() != 16 {
                            return Err(bad());
                        }
                        let m = Mat4::from_gl(m.try_into().expect("16"));
                        if m.inverse().is_none() || m.determinant().abs() < 1e-300 {
                            return Err(err(&o.key("transform"), "is not invertible (singular, or too badly conditioned: |det| below 1e-12 of its largest entry to the 4th)"));
                        }
                        m
                    }
                };
                let objects = o
                    .array("objects")?
                    .ok_or_else(|| err(&o.key("objects"), "missing (required)"))?;
                ObjectKind::Group {
                    transform,
                    objects: read_objects(
                        objects,
                        &format!("{place}.objects"),
                        materials,
                        base,
                        depth + 1,
                    )?,
                }
            }
            Some(t) => {
                return Err(err(
                    &o.key("type"),
                    format!("unknown type \"{t}\" (sphere, plane, polygon, mesh or group)"),
                ))
            }
            None => return Err(err(&o.key("type"), "missing (required)")),
        };
        out.push(Object { name, kind });
    }
    Ok(out)
}

fn read_checker(c: &Obj) -> Result<Checker> {
    let colors = c
        .array("colors")?
        .ok_or_else(|| err(&c.key("colors"), "missing (required)"))?;
    if colors.len() != 2 {
        return Err(err(&c.key("colors"), "expected two colours"));
    }
    Ok(Checker {
        size: c.number("size", None, "a number > 0", positive)?,
        u_axis: c.vector("u_axis", None)?,
        v_axis: c.vector("v_axis", None)?,
        colors: [
            vector(&colors[0], &format!("{}[0]", c.key("colors")))?,
            vector(&colors[1], &format!("{}[1]", c.key("colors")))?,
        ],
    })
}

/// Refuses polygons with fewer than three vertices, no area, or vertices off their plane (by
/// more than 1e-5 of the polygon's size).
pub(crate) fn check_polygon(v: &[Vec3]) -> std::result::Result<(), String> {
    if v.len() < 3 {
        return Err(format!(
            "a polygon needs at least 3 vertices, got {}",
            v.len()
        ));
    }
    let (lo, hi) = v.iter().fold((v[0], v[0]), |(lo, hi), p| {
        (
            vec3(lo.x.min(p.x), lo.y.min(p.y), lo.z.min(p.z)),
            vec3(hi.x.max(p.x), hi.y.max(p.y), hi.z.max(p.z)),
        )
    });
    let size = (hi - lo).length();
    let n = newell_normal(v);
    if size.is_nan() || size <= 0.0 || n.length() <= 1e-12 * size * size {
        return Err("is degenerate (no area)".into());
    }
    let n = n * (1.0 / n.length());
    let centroid = v.iter().fold(Vec3::default(), |s, &p| s + p) * (1.0 / v.len() as f64);
    if let Some((k, d)) = v
        .iter()
        .map(|&p| (p - centroid).dot(n).abs())
        .enumerate()
        .find(|&(_, d)| d > 1e-5 * size)
    {
        return Err(format!(
            "is not planar: vertex {k} lies {d:.3e} off the polygon's plane"
        ));
    }
    Ok(())
}

pub(super) fn vec_json(v: Vec3) -> Value {
    json!([v.x, v.y, v.z])
}

/// A camera as the file writes it.
pub(super) fn camera_json(c: &Camera) -> Value {
    match c.projection {
        camera::Projection::Perspective { vfov_deg } => json!({
            "eye": vec_json(c.eye), "look_at": vec_json(c.look_at),
            "up": vec_json(c.up), "vfov_deg": vfov_deg,
        }),
        camera::Projection::Orthographic { height } => json!({
            "projection": "orthographic", "eye": vec_json(c.eye),
            "look_at": vec_json(c.look_at), "up": vec_json(c.up), "height": height,
        }),
    }
}

/// Writes a scene.
pub(super) fn write(s: &Scene) -> String {
    let camera = camera_json(&s.camera);
    let r = &s.render;
    let materials: Map<String, Value> = s
        .materials
        .iter()
        .map(|(n, m)| {
            (
                n.clone(),
                json!({
                    "color": vec_json(m.color), "ka": m.ka, "kd": m.kd, "ks": m.ks,
                    "shininess": m.shininess, "kr": m.kr, "kt": m.kt, "ior": m.ior,
                }),
            )
        })
        .collect();
    let root = json!({
        "schema": SCHEMA,
        "name": s.name,
        "image": { "width": s.image.width, "height": s.image.height,
                   "samples_per_pixel": s.image.samples_per_pixel },
        "camera": camera,
        "render": { "max_depth": r.max_depth, "background": vec_json(r.background),
                    "ambient_light": vec_json(r.ambient_light), "shadows": r.shadows,
                    "shadow_epsilon": r.shadow_epsilon, "output": "linear" },
        "lights": s.lights.iter().map(|l| json!({
            "type": "point", "position": vec_json(l.position), "color": vec_json(l.color),
        })).collect::<Vec<_>>(),
        "materials": materials,
        "objects": write_objects(&s.objects, s),
    });
    let mut root = root;
    if let Some(a) = &s.animation {
        root["animation"] = a.to_json();
    }
    serde_json::to_string_pretty(&root).expect("a JSON value always serializes")
}

fn write_objects(objects: &[Object], s: &Scene) -> Value {
    let m = |i: usize| Value::String(s.materials[i].0.clone());
    Value::Array(
        objects
            .iter()
            .map(|o| {
                let mut v = match &o.kind {
                    ObjectKind::Sphere {
                        center,
                        radius,
                        material,
                    } => json!({ "type": "sphere", "center": vec_json(*center),
                                 "radius": radius, "material": m(*material) }),
                    ObjectKind::Plane {
                        point,
                        normal,
                        material,
                        checker,
                    } => {
                        let mut v = json!({ "type": "plane", "point": vec_json(*point),
                                            "normal": vec_json(*normal), "material": m(*material) });
                        if let Some(c) = checker {
                            v["checker"] = json!({
                                "size": c.size, "u_axis": vec_json(c.u_axis),
                                "v_axis": vec_json(c.v_axis),
                                "colors": [vec_json(c.colors[0]), vec_json(c.colors[1])],
                            });
                        }
                        v
                    }
                    ObjectKind::Polygon { vertices, material } => json!({
                        "type": "polygon",
                        "vertices": vertices.iter().map(|&p| vec_json(p)).collect::<Vec<_>>(),
                        "material": m(*material),
                    }),
                    ObjectKind::Mesh {
                        file,
                        smooth,
                        material,
                        ..
                    } => json!({ "type": "mesh", "file": file, "smooth": smooth,
                                 "material": m(*material) }),
                    ObjectKind::Group { transform, objects } => json!({
                        "type": "group", "transform": transform.m.to_vec(),
                        "objects": write_objects(objects, s),
                    }),
                };
                if let Some(n) = &o.name {
                    v["name"] = Value::String(n.clone());
                }
                v
            })
            .collect(),
    )
}
