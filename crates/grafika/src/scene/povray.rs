//! A scene as POV-Ray 3.7 scene language, one to one, so that POV-Ray renders the picture the
//! ray tracer should (`docs/scene-format.md` was written so that the two models agree).
//!
//! What the conversion has to take care of:
//! - the camera: POV-Ray's perspective (or orthographic) camera with explicit `direction`,
//!   `right` and `up` vectors is the format's camera exactly (POV-Ray puts image x in
//!   [−½, ½] along `right`, so `right` is 2·sx·r and `up` 2·sy·u);
//! - linear light: `assumed_gamma 1` here and `File_Gamma=1.0` on POV-Ray's command line;
//! - no shadows: every object is `no_shadow` (a `shadowless` light would also lose its
//!   highlights: POV-Ray treats it as a fill light);
//! - the depth rule: `max_trace_level` = `max_depth`, and `adc_bailout 0` so that POV-Ray
//!   never stops a ray early because its weight is small;
//! - materials: POV-Ray scales a transmitting surface's ambient and diffuse terms by
//!   1 − transmit, so they are written divided by 1 − kt; the highlight is `phong` with
//!   `phong_size` = shininess (not tinted, as here); reflection is the constant `reflection`;
//! - the checkerboard: POV-Ray's `checker` alternates on ⌊x⌋ + ⌊y⌋ + ⌊z⌋, so the pattern gets a
//!   transform taking the plane's `u_axis/size` to x, `v_axis/size` to z, and the plane itself
//!   to y = ½ (away from the pattern's own boundaries);
//! - groups are written flattened (world-space objects), meshes as `mesh2`.

use std::fmt::Write;

use super::{Scene, Shape};
use crate::error::{Error, Result};
use crate::math::{Mat4, Vec3};
use crate::scene::camera::Projection;

fn v(p: Vec3) -> String {
    format!("<{}, {}, {}>", p.x, p.y, p.z)
}

fn rgb(c: Vec3) -> String {
    format!("rgb {}", v(c))
}

/// POV-Ray's 12-number `matrix` for the affine map `m` (POV-Ray multiplies row vectors).
fn matrix(m: &Mat4) -> String {
    let e = |r: usize, c: usize| m.get(r, c);
    format!(
        "matrix <{}, {}, {}, {}, {}, {}, {}, {}, {}, {}, {}, {}>",
        e(0, 0),
        e(1, 0),
        e(2, 0),
        e(0, 1),
        e(1, 1),
        e(2, 1),
        e(0, 2),
        e(1, 2),
        e(2, 2),
        e(0, 3),
        e(1, 3),
        e(2, 3)
    )
}

fn unrepresentable(what: &str, detail: String) -> Error {
    Error::Scene {
        file: None,
        at: what.to_string(),
        detail,
    }
}

/// The scene at `width × height` in POV-Ray 3.7's scene language. Fails for what POV-Ray
/// cannot say: a fully transparent material (kt = 1) with ambient or diffuse light, a
/// checkerboard whose axes do not span the plane.
pub fn to_pov(scene: &Scene, width: u32, height: u32) -> Result<String> {
    let mut out = String::new();
    let r = &scene.render;
    let w = |out: &mut String, s: String| {
        out.push_str(&s);
        out.push('\n');
    };
    w(&mut out, "#version 3.7;".into());
    w(
        &mut out,
        format!(
            "// {} — converted from grafika-scene/1 by grafika",
            scene.name
        ),
    );
    w(
        &mut out,
        format!(
            "global_settings {{ assumed_gamma 1.0 max_trace_level {} adc_bailout 0 ambient_light {} }}",
            r.max_depth,
            rgb(r.ambient_light)
        ),
    );
    w(&mut out, format!("background {{ {} }}", rgb(r.background)));
    let view = scene.camera.view(width, height);
    let kind = match scene.camera.projection {
        Projection::Perspective { .. } => "perspective",
        Projection::Orthographic { .. } => "orthographic",
    };
    w(
        &mut out,
        format!(
            "camera {{ {kind} location {} direction {} right {} up {} }}",
            v(view.eye),
            v(view.f),
            v(view.r * (2.0 * view.sx)),
            v(view.u * (2.0 * view.sy))
        ),
    );
    for l in &scene.lights {
        w(
            &mut out,
            format!(
                "light_source {{ {} color {} }}",
                v(l.position),
                rgb(l.color),
            ),
        );
    }
    // One texture per material.
    for (name, m) in &scene.materials {
        let keep = 1.0 - m.kt;
        if keep <= 0.0 && (m.ka > 0.0 || m.kd > 0.0) {
            return Err(unrepresentable(
                &format!("materials \"{name}\""),
                "kt = 1 with ka or kd above 0 has no POV-Ray equivalent".into(),
            ));
        }
        let scale = if keep > 0.0 { 1.0 / keep } else { 0.0 };
        w(
            &mut out,
            format!(
                "#declare F_{} = finish {{ ambient {} diffuse {} phong {} phong_size {} reflection {{ {} }} }}",
                ident(name),
                m.ka * scale,
                m.kd * scale,
                m.ks,
                m.shininess,
                m.kr
            ),
        );
        w(
            &mut out,
            format!("#declare I_{} = interior {{ ior {} }}", ident(name), m.ior),
        );
    }
    for s in scene.surfaces() {
        let (name, m) = &scene.materials[s.material];
        let id = ident(name);
        let pigment = |c: Vec3| format!("pigment {{ {} transmit {} }}", rgb(c), m.kt);
        let shadow = if r.shadows { "" } else { " no_shadow" };
        let tail = |pigment: String| {
            format!("{pigment} finish {{ F_{id} }} interior {{ I_{id} }}{shadow}")
        };
        let _ = writeln!(out, "// {}", s.name.as_deref().unwrap_or(&s.path));
        match &s.shape {
            Shape::Sphere {
                center,
                radius,
                to_world,
            } => {
                let m = to_world.map(|(m, _)| format!(" {}", matrix(&m)));
                w(
                    &mut out,
                    format!(
                        "sphere {{ {}, {}{} {} }}",
                        v(*center),
                        radius,
                        m.unwrap_or_default(),
                        tail(pigment(scene.material(s.material).color))
                    ),
                );
            }
            Shape::Plane {
                point,
                normal,
                checker,
            } => {
                let p = match checker {
                    None => pigment(scene.material(s.material).color),
                    Some((c, to_local)) => {
                        let place = checker_matrix(c, to_local.as_ref(), *point, *normal)
                            .ok_or_else(|| {
                                unrepresentable(
                                    &s.path,
                                    "the checker's axes and the plane's normal are not independent"
                                        .into(),
                                )
                            })?;
                        format!(
                            "pigment {{ checker {} transmit {}, {} transmit {} {} }}",
                            rgb(c.colors[0]),
                            m.kt,
                            rgb(c.colors[1]),
                            m.kt,
                            matrix(&place)
                        )
                    }
                };
                w(
                    &mut out,
                    format!(
                        "plane {{ {}, {} {} }}",
                        v(*normal),
                        normal.dot(*point),
                        tail(p)
                    ),
                );
            }
            Shape::Polygon { vertices, .. } => {
                let mut line = format!("polygon {{ {}", vertices.len() + 1);
                for p in vertices.iter().chain(std::iter::once(&vertices[0])) {
                    let _ = write!(line, ", {}", v(*p));
                }
                let _ = write!(
                    line,
                    " {} }}",
                    tail(pigment(scene.material(s.material).color))
                );
                w(&mut out, line);
            }
            Shape::Mesh(mesh) => {
                let _ = write!(out, "mesh2 {{\n vertex_vectors {{ {}", mesh.positions.len());
                for p in &mesh.positions {
                    let _ = write!(out, ", {}", v(*p));
                }
                out.push_str(" }\n");
                if !mesh.corner_normals.is_empty() {
                    let _ = write!(out, " normal_vectors {{ {}", 3 * mesh.corner_normals.len());
                    for n in mesh.corner_normals.iter().flatten() {
                        let _ = write!(out, ", {}", v(*n));
                    }
                    out.push_str(" }\n");
                }
                let _ = write!(out, " face_indices {{ {}", mesh.triangles.len());
                for t in &mesh.triangles {
                    let _ = write!(out, ", <{}, {}, {}>", t[0], t[1], t[2]);
                }
                out.push_str(" }\n");
                if !mesh.corner_normals.is_empty() {
                    let _ = write!(out, " normal_indices {{ {}", mesh.triangles.len());
                    for k in 0..mesh.triangles.len() {
                        let _ = write!(out, ", <{}, {}, {}>", 3 * k, 3 * k + 1, 3 * k + 2);
                    }
                    out.push_str(" }\n");
                }
                w(
                    &mut out,
                    format!(" {}\n}}", tail(pigment(scene.material(s.material).color))),
                );
            }
        }
    }
    Ok(out)
}

/// A material name as a POV-Ray identifier (letters, digits and `_`, hex-escaped otherwise).
fn ident(name: &str) -> String {
    name.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() {
                c.to_string()
            } else {
                format!("_{:x}_", c as u32)
            }
        })
        .collect()
}

/// The pattern transform of a checkerboard: POV-Ray evaluates its pattern at `M⁻¹·p`; `M⁻¹`
/// takes the plane's own coordinates' `u_axis/size` to x and `v_axis/size` to z, and the
/// plane's point to y = ½.
fn checker_matrix(
    c: &super::Checker,
    to_local: Option<&Mat4>,
    point: Vec3,
    normal: Vec3,
) -> Option<Mat4> {
    let l = to_local.copied().unwrap_or_else(Mat4::identity);
    // Rows of the map world → pattern.
    let row = |a: Vec3| {
        let a = a * (1.0 / c.size);
        [
            a.x * l.get(0, 0) + a.y * l.get(1, 0) + a.z * l.get(2, 0),
            a.x * l.get(0, 1) + a.y * l.get(1, 1) + a.z * l.get(2, 1),
            a.x * l.get(0, 2) + a.y * l.get(1, 2) + a.z * l.get(2, 2),
            a.x * l.get(0, 3) + a.y * l.get(1, 3) + a.z * l.get(2, 3),
        ]
    };
    let g = Mat4::from_rows([
        row(c.u_axis),
        [normal.x, normal.y, normal.z, 0.5 - normal.dot(point)],
        row(c.v_axis),
        [0.0, 0.0, 0.0, 1.0],
    ]);
    g.inverse().filter(|m| m.is_finite())
}
