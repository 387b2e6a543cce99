//! The scene model: one whole scene for every renderer that works on one (the visible-surface
//! algorithms of [`crate::visible`], the hidden lines of [`crate::hidden`], the ray tracer, and
//! later shadows and the viewer).
//!
//! A scene is read from and written to the `grafika-scene/1` JSON format
//! (`docs/scene-format.md`, normative): [`Scene::load`], [`Scene::from_json`],
//! [`Scene::to_json`]. It keeps the file's tree (groups with transforms); [`Scene::surfaces`]
//! flattens it into world-space [`Surface`]s, which is what the renderers use:
//! spheres (ellipsoids under a group's non-uniform scale), infinite planes, planar polygons and
//! triangle meshes. [`camera::Camera`] makes the pinhole or orthographic ray through each pixel
//! centre, [`shade`] evaluates the format's local shading model, and [`tessellate`] turns the
//! surfaces into the polygons the polygon algorithms work on.
//!
//! A malformed file is refused with an [`Error::Scene`] naming the place (`objects[2]
//! "floor"`) and the key.

pub mod animation;
pub mod camera;
pub mod examples;
pub mod intersect;
pub mod obj;
mod parse;
pub mod povray;
pub mod random;
pub mod shade;
pub mod tessellate;

use std::path::PathBuf;
use std::sync::Arc;

use crate::error::{Error, Result};
use crate::math::{Mat4, Vec3};

pub use animation::Animation;
pub use camera::Camera;

/// The schema string every scene file starts with.
pub const SCHEMA: &str = "grafika-scene/1";

/// A whole scene, as its file describes it.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    /// The scene's name ("" when the file has none).
    pub name: String,
    /// The picture's size and sampling.
    pub image: ImageSpec,
    /// The camera.
    pub camera: Camera,
    /// The renderer settings.
    pub render: RenderSettings,
    /// The point lights.
    pub lights: Vec<PointLight>,
    /// The materials with their names, sorted by name ([`Surface::material`] indexes this).
    pub materials: Vec<(String, Material)>,
    /// The objects, as the file nests them.
    pub objects: Vec<Object>,
    /// The folder mesh files are relative to.
    pub base: PathBuf,
    /// Keyframes of the camera and of named groups, if the scene moves ([`Scene::frame`]).
    pub animation: Option<Animation>,
}

/// `image`: the picture's size and sampling.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ImageSpec {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Samples per pixel (1: the pixel centre).
    pub samples_per_pixel: u32,
}

/// `render`: the settings of the ray tracer and the local model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RenderSettings {
    /// The deepest ray level traced (camera ray: 1).
    pub max_depth: u32,
    /// The colour of a ray that hits nothing.
    pub background: Vec3,
    /// Ia, the global ambient intensity.
    pub ambient_light: Vec3,
    /// Whether shadow rays are cast.
    pub shadows: bool,
    /// Shadow-ray hits within this distance of either end are ignored.
    pub shadow_epsilon: f64,
}

impl Default for RenderSettings {
    fn default() -> RenderSettings {
        RenderSettings {
            max_depth: 5,
            background: Vec3::default(),
            ambient_light: Vec3::default(),
            shadows: true,
            shadow_epsilon: 1e-3,
        }
    }
}

/// A point light (no distance fall-off).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointLight {
    /// Where it is.
    pub position: Vec3,
    /// Its colour (intensity per channel).
    pub color: Vec3,
}

/// A material of the shading model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    /// C, the surface colour.
    pub color: Vec3,
    /// Ambient coefficient.
    pub ka: f64,
    /// Diffuse coefficient.
    pub kd: f64,
    /// Specular coefficient.
    pub ks: f64,
    /// Specular exponent.
    pub shininess: f64,
    /// Reflection coefficient.
    pub kr: f64,
    /// Transmission coefficient.
    pub kt: f64,
    /// Index of refraction.
    pub ior: f64,
}

/// A plane's checkerboard: its two colours replace the material's.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Checker {
    /// The side of a square.
    pub size: f64,
    /// The first axis of the pattern.
    pub u_axis: Vec3,
    /// The second axis.
    pub v_axis: Vec3,
    /// The two colours.
    pub colors: [Vec3; 2],
}

impl Checker {
    /// The colour at `p` (in the plane's own coordinates).
    pub fn color_at(&self, p: Vec3) -> Vec3 {
        let a = (p.dot(self.u_axis) / self.size).floor() + (p.dot(self.v_axis) / self.size).floor();
        self.colors[a.rem_euclid(2.0) as usize]
    }
}

/// An object of the file, with its optional name.
#[derive(Clone, Debug, PartialEq)]
pub struct Object {
    /// `name`, used by picking and statistics.
    pub name: Option<String>,
    /// What it is.
    pub kind: ObjectKind,
}

/// The kinds of object.
#[derive(Clone, Debug, PartialEq)]
pub enum ObjectKind {
    /// A sphere.
    Sphere {
        /// Its centre.
        center: Vec3,
        /// Its radius (> 0).
        radius: f64,
        /// Index into [`Scene::materials`].
        material: usize,
    },
    /// An infinite plane.
    Plane {
        /// A point on it.
        point: Vec3,
        /// Its normal (unit).
        normal: Vec3,
        /// Index into [`Scene::materials`].
        material: usize,
        /// An optional checkerboard.
        checker: Option<Checker>,
    },
    /// A planar polygon, convex or not.
    Polygon {
        /// Its vertices in order.
        vertices: Vec<Vec3>,
        /// Index into [`Scene::materials`].
        material: usize,
    },
    /// A Wavefront OBJ mesh.
    Mesh {
        /// The file, as written in the scene (relative to the scene's folder).
        file: String,
        /// Interpolate normals.
        smooth: bool,
        /// Index into [`Scene::materials`].
        material: usize,
        /// The file's contents.
        mesh: Arc<obj::Mesh>,
    },
    /// A group: its transform maps its objects into the parent's coordinates.
    Group {
        /// Parent from child coordinates.
        transform: Mat4,
        /// The objects in it.
        objects: Vec<Object>,
    },
}

/// A flattened, world-space surface.
#[derive(Clone, Debug, PartialEq)]
pub struct Surface {
    /// The object's name, if it has one.
    pub name: Option<String>,
    /// Where it is in the file (`objects[1].objects[0]`).
    pub path: String,
    /// Index into [`Scene::materials`].
    pub material: usize,
    /// The geometry.
    pub shape: Shape,
}

/// World-space geometry.
#[derive(Clone, Debug, PartialEq)]
pub enum Shape {
    /// A sphere of `radius` about `center` in its own coordinates, mapped into the world by
    /// `to_world` (an ellipsoid when that scales unevenly).
    Sphere {
        /// Centre, own coordinates.
        center: Vec3,
        /// Radius, own coordinates.
        radius: f64,
        /// World from own coordinates and its inverse; `None` for the identity.
        to_world: Option<(Mat4, Mat4)>,
    },
    /// An infinite plane.
    Plane {
        /// A point on it, world.
        point: Vec3,
        /// Its unit normal, world.
        normal: Vec3,
        /// Its checkerboard, with the map from world to the plane's own coordinates.
        checker: Option<(Checker, Option<Mat4>)>,
    },
    /// A planar polygon in world coordinates with its Newell normal (unit).
    Polygon {
        /// The vertices.
        vertices: Vec<Vec3>,
        /// The unit normal.
        normal: Vec3,
    },
    /// Triangles in world coordinates.
    Mesh(Arc<WorldMesh>),
}

/// A mesh in world coordinates: its triangles, each with its unit geometric normal, and per
/// vertex the normal to interpolate when it is smooth.
#[derive(Clone, Debug, PartialEq)]
pub struct WorldMesh {
    /// Vertex positions.
    pub positions: Vec<Vec3>,
    /// Triangles, as indices into `positions`.
    pub triangles: Vec<[u32; 3]>,
    /// Per triangle, the unit geometric normal.
    pub face_normals: Vec<Vec3>,
    /// Per triangle corner, the unit normal to interpolate; empty for flat shading.
    pub corner_normals: Vec<[Vec3; 3]>,
}

impl Scene {
    /// Reads a scene file; mesh files are found relative to its folder.
    pub fn load(path: impl AsRef<std::path::Path>) -> Result<Scene> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|source| Error::Io {
            path: path.to_path_buf(),
            source,
        })?;
        let base = path.parent().map(PathBuf::from).unwrap_or_default();
        Scene::from_json(&text, &base).map_err(|e| match e {
            Error::Scene {
                file: None,
                at,
                detail,
            } => Error::Scene {
                file: Some(path.to_path_buf()),
                at,
                detail,
            },
            e => e,
        })
    }

    /// Reads a scene from JSON text; mesh files are found relative to `base`.
    pub fn from_json(text: &str, base: &std::path::Path) -> Result<Scene> {
        parse::read(text, base)
    }

    /// The scene as `grafika-scene/1` JSON (groups, mesh file names and every setting kept;
    /// reading it back gives an equal scene).
    pub fn to_json(&self) -> String {
        parse::write(self)
    }

    /// Material `index` (a [`Surface::material`]).
    pub fn material(&self, index: usize) -> &Material {
        &self.materials[index].1
    }

    /// The objects flattened into world-space surfaces, in file order (groups' transforms
    /// composed and applied).
    pub fn surfaces(&self) -> Vec<Surface> {
        let mut out = Vec::new();
        flatten(&self.objects, None, "objects", &mut out);
        out
    }
}

fn flatten(objects: &[Object], m: Option<Mat4>, prefix: &str, out: &mut Vec<Surface>) {
    for (i, o) in objects.iter().enumerate() {
        let path = format!("{prefix}[{i}]");
        match &o.kind {
            ObjectKind::Group { transform, objects } => {
                let m = Some(match m {
                    Some(m) => m * *transform,
                    None => *transform,
                });
                flatten(objects, m, &format!("{path}.objects"), out);
            }
            kind => {
                if let Some((material, shape)) = shape_of(kind, m) {
                    out.push(Surface {
                        name: o.name.clone(),
                        path,
                        material,
                        shape,
                    });
                }
            }
        }
    }
}

/// The material and world-space shape of an object that is not a group, mapped into the world
/// by `m` (`None`: the identity); `None` for a group.
pub(crate) fn shape_of(kind: &ObjectKind, m: Option<Mat4>) -> Option<(usize, Shape)> {
    let point = |p: Vec3| match m {
        Some(m) => m.transform_point(p).unwrap_or(p),
        None => p,
    };
    Some(match kind {
        ObjectKind::Sphere {
            center,
            radius,
            material,
        } => (
            *material,
            Shape::Sphere {
                center: *center,
                radius: *radius,
                to_world: m.map(|m| (m, m.inverse().expect("checked when read"))),
            },
        ),
        ObjectKind::Plane {
            point: p,
            normal,
            material,
            checker,
        } => {
            let (wp, wn, to_local) = match m {
                Some(m) => {
                    let inv = m.inverse().expect("checked when read");
                    let n = inv.transpose().transform_direction(*normal);
                    (point(*p), n.normalized().unwrap_or(*normal), Some(inv))
                }
                None => (*p, *normal, None),
            };
            (
                *material,
                Shape::Plane {
                    point: wp,
                    normal: wn,
                    checker: checker.map(|c| (c, to_local)),
                },
            )
        }
        ObjectKind::Polygon { vertices, material } => {
            let vertices: Vec<Vec3> = vertices.iter().map(|&v| point(v)).collect();
            let normal = newell_normal(&vertices)
                .normalized()
                .unwrap_or(crate::math::vec3(0.0, 0.0, 1.0));
            (*material, Shape::Polygon { vertices, normal })
        }
        ObjectKind::Mesh {
            smooth,
            material,
            mesh,
            ..
        } => (*material, Shape::Mesh(Arc::new(mesh.to_world(m, *smooth)))),
        ObjectKind::Group { .. } => return None,
    })
}

/// Newell's normal of a polygon: its length is twice the polygon's area.
pub fn newell_normal(v: &[Vec3]) -> Vec3 {
    let mut n = Vec3::default();
    for (i, a) in v.iter().enumerate() {
        let b = v[(i + 1) % v.len()];
        n.x += (a.y - b.y) * (a.z + b.z);
        n.y += (a.z - b.z) * (a.x + b.x);
        n.z += (a.x - b.x) * (a.y + b.y);
    }
    n
}

#[cfg(test)]
mod tests;
