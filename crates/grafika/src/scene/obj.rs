//! Wavefront OBJ meshes, the subset the scene format uses: `v`, `vn` and `f` (triangles and
//! polygons; `v`, `v/t`, `v//n` and `v/t/n` references, 1-based or negative — counted back from
//! the last vertex read). Other statements (`vt`, `o`, `g`, `s`, `usemtl`, `mtllib`) are
//! skipped. Polygons are split into triangle fans.

use std::path::Path;

use crate::error::{Error, Result};
use crate::math::{vec3, Mat4, Vec3};

use super::WorldMesh;

/// A mesh as the file gives it.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    /// `v` positions.
    pub positions: Vec<Vec3>,
    /// `vn` normals.
    pub normals: Vec<Vec3>,
    /// `f` faces: per corner, a position index and maybe a normal index (0-based).
    pub faces: Vec<Vec<(u32, Option<u32>)>>,
}

fn bad(file: &Path, line: usize, detail: impl Into<String>) -> Error {
    Error::Scene {
        file: Some(file.to_path_buf()),
        at: format!("line {line}"),
        detail: detail.into(),
    }
}

impl Mesh {
    /// Reads an OBJ file.
    pub fn load(path: &Path) -> Result<Mesh> {
        let text = std::fs::read_to_string(path).map_err(|source| Error::Io {
            path: path.to_path_buf(),
            source,
        })?;
        Mesh::parse(&text, path)
    }

    /// The mesh as OBJ text (`v`, `vn`, `f` with `v//n` where a corner has a normal); reading
    /// it back gives an equal mesh.
    pub fn to_obj(&self) -> String {
        use std::fmt::Write;
        let mut out = String::with_capacity(40 * (self.positions.len() + self.faces.len()));
        for p in &self.positions {
            let _ = writeln!(out, "v {} {} {}", p.x, p.y, p.z);
        }
        for n in &self.normals {
            let _ = writeln!(out, "vn {} {} {}", n.x, n.y, n.z);
        }
        for f in &self.faces {
            out.push('f');
            for (v, n) in f {
                let _ = match n {
                    Some(n) => write!(out, " {}//{}", v + 1, n + 1),
                    None => write!(out, " {}", v + 1),
                };
            }
            out.push('\n');
        }
        out
    }

    /// Reads OBJ text; `path` names it in errors.
    pub fn parse(text: &str, path: &Path) -> Result<Mesh> {
        let mut m = Mesh::default();
        for (n, line) in text.lines().enumerate() {
            let n = n + 1;
            let line = line.split('#').next().unwrap_or("");
            let mut words = line.split_whitespace();
            let Some(tag) = words.next() else { continue };
            let numbers = |words: std::str::SplitWhitespace| -> Result<Vec<f64>> {
                words
                    .map(|w| match w.parse::<f64>() {
                        Ok(x) if x.is_finite() && x.abs() <= super::parse::MAX_MAGNITUDE => Ok(x),
                        _ => Err(bad(
                            path,
                            n,
                            format!("\"{w}\" is not a finite number of at most 1e100"),
                        )),
                    })
                    .collect()
            };
            match tag {
                "v" | "vn" => {
                    let c = numbers(words)?;
                    if c.len() < 3 || c.len() > 4 + usize::from(tag == "v") * 3 {
                        return Err(bad(path, n, format!("{tag} needs 3 coordinates")));
                    }
                    let p = vec3(c[0], c[1], c[2]);
                    if tag == "v" {
                        // A fourth number is w (x, y, z are divided by it).
                        let w = if c.len() == 4 { c[3] } else { 1.0 };
                        if w == 0.0 {
                            return Err(bad(path, n, "a vertex with w = 0"));
                        }
                        m.positions.push(p * (1.0 / w));
                    } else {
                        m.normals.push(p);
                    }
                }
                "f" => {
                    let mut face = Vec::new();
                    for w in words {
                        let mut parts = w.split('/');
                        let index = |s: Option<&str>,
                                     count: usize,
                                     what: &str|
                         -> Result<Option<u32>> {
                            let Some(s) = s.filter(|s| !s.is_empty()) else {
                                return Ok(None);
                            };
                            let i: i64 = s.parse().map_err(|_| {
                                bad(path, n, format!("\"{s}\" is not a {what} index"))
                            })?;
                            let k = if i > 0 { i - 1 } else { count as i64 + i };
                            if i == 0 || k < 0 || k >= count as i64 {
                                return Err(bad(
                                    path,
                                    n,
                                    format!("{what} index {i} is out of range (there are {count})"),
                                ));
                            }
                            Ok(Some(k as u32))
                        };
                        let v = index(parts.next(), m.positions.len(), "vertex")?
                            .ok_or_else(|| bad(path, n, format!("\"{w}\" names no vertex")))?;
                        let _texture = parts.next();
                        let normal = index(parts.next(), m.normals.len(), "normal")?;
                        face.push((v, normal));
                    }
                    if face.len() < 3 {
                        return Err(bad(path, n, "a face needs at least 3 vertices"));
                    }
                    m.faces.push(face);
                }
                _ => {}
            }
        }
        if m.faces.is_empty() {
            return Err(bad(path, text.lines().count(), "the mesh has no faces"));
        }
        Ok(m)
    }

    /// The mesh in world coordinates (`to_world`, or as it is): triangle fans of its faces
    /// (triangles without area left out), each with its geometric normal, and for `smooth`
    /// the corner normals to interpolate (the file's, through the inverse transpose, or else
    /// the area-weighted average of the faces around each vertex).
    pub fn to_world(&self, to_world: Option<Mat4>, smooth: bool) -> WorldMesh {
        let positions: Vec<Vec3> = match to_world {
            Some(m) => self
                .positions
                .iter()
                .map(|&p| m.transform_point(p).unwrap_or(p))
                .collect(),
            None => self.positions.clone(),
        };
        let normal_map = to_world.and_then(|m| m.inverse()).map(|i| i.transpose());
        let mut triangles = Vec::new();
        let mut face_normals = Vec::new();
        let mut file_normals = Vec::new();
        for f in &self.faces {
            // A convex face is a fan of triangles; a concave one is ear-clipped first (a fan
            // from a corner that does not see every other corner would cover the outside).
            let corners: Vec<Vec3> = f.iter().map(|&(v, _)| positions[v as usize]).collect();
            let pieces = if f.len() > 3 {
                super::tessellate::convex_piece_corners(&corners, super::newell_normal(&corners))
            } else {
                vec![(0..f.len()).collect()]
            };
            let fans = pieces.iter().flat_map(|piece| {
                (1..piece.len() - 1).map(move |k| [piece[0], piece[k], piece[k + 1]])
            });
            for [i, j, l] in fans {
                let c = [f[i], f[j], f[l]];
                let [a, b, d] = c.map(|(v, _)| positions[v as usize]);
                let Some(n) = (b - a).cross(d - a).normalized() else {
                    continue;
                };
                triangles.push(c.map(|(v, _)| v));
                face_normals.push(n);
                file_normals.push(c.map(|(_, vn)| vn));
            }
        }
        let corner_normals = if smooth {
            let mut average = vec![Vec3::default(); positions.len()];
            for (t, n) in triangles.iter().zip(&face_normals) {
                let [a, b, d] = t.map(|v| positions[v as usize]);
                let weighted = *n * (b - a).cross(d - a).length();
                for &v in t {
                    average[v as usize] = average[v as usize] + weighted;
                }
            }
            triangles
                .iter()
                .zip(&file_normals)
                .zip(&face_normals)
                .map(|((t, vn), &n)| {
                    std::array::from_fn(|k| {
                        let given = vn[k].map(|i| {
                            let v = self.normals[i as usize];
                            match normal_map {
                                Some(m) => m.transform_direction(v),
                                None => v,
                            }
                        });
                        given
                            .unwrap_or(average[t[k] as usize])
                            .normalized()
                            .unwrap_or(n)
                    })
                })
                .collect()
        } else {
            Vec::new()
        };
        WorldMesh {
            positions,
            triangles,
            face_normals,
            corner_normals,
        }
    }
}
