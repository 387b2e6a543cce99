//! The elements of a structure: primitives (the scene file's geometry without its material),
//! attribute settings and references to other structures.

use std::sync::Arc;

use crate::math::{Mat4, Vec3};
use crate::scene::{Checker, ObjectKind};

use super::StructureId;

/// A primitive: the geometry of the scene file's objects, without their material (an
/// attribute here).
#[derive(Clone, Debug, PartialEq)]
pub enum Primitive {
    /// A sphere.
    Sphere {
        /// Its centre.
        center: Vec3,
        /// Its radius (> 0).
        radius: f64,
    },
    /// An infinite plane.
    Plane {
        /// A point on it.
        point: Vec3,
        /// Its unit normal.
        normal: Vec3,
        /// An optional checkerboard.
        checker: Option<Checker>,
    },
    /// A planar polygon.
    Polygon {
        /// Its vertices in order.
        vertices: Vec<Vec3>,
    },
    /// A Wavefront OBJ mesh.
    Mesh {
        /// The file, as the scene names it.
        file: String,
        /// Interpolate normals.
        smooth: bool,
        /// The file's contents.
        mesh: Arc<crate::scene::obj::Mesh>,
    },
}

impl Primitive {
    /// The scene object of this primitive with `material`.
    pub fn to_kind(&self, material: usize) -> ObjectKind {
        match self.clone() {
            Primitive::Sphere { center, radius } => ObjectKind::Sphere {
                center,
                radius,
                material,
            },
            Primitive::Plane {
                point,
                normal,
                checker,
            } => ObjectKind::Plane {
                point,
                normal,
                material,
                checker,
            },
            Primitive::Polygon { vertices } => ObjectKind::Polygon { vertices, material },
            Primitive::Mesh { file, smooth, mesh } => ObjectKind::Mesh {
                file,
                smooth,
                material,
                mesh,
            },
        }
    }

    /// The primitive of a scene object and its material; `None` for a group.
    pub fn from_kind(kind: &ObjectKind) -> Option<(Primitive, usize)> {
        Some(match kind.clone() {
            ObjectKind::Sphere {
                center,
                radius,
                material,
            } => (Primitive::Sphere { center, radius }, material),
            ObjectKind::Plane {
                point,
                normal,
                material,
                checker,
            } => (
                Primitive::Plane {
                    point,
                    normal,
                    checker,
                },
                material,
            ),
            ObjectKind::Polygon { vertices, material } => {
                (Primitive::Polygon { vertices }, material)
            }
            ObjectKind::Mesh {
                file,
                smooth,
                material,
                mesh,
            } => (Primitive::Mesh { file, smooth, mesh }, material),
            ObjectKind::Group { .. } => return None,
        })
    }

    /// The primitive moved by `d` (in its own coordinates); `None` for a mesh, whose vertices
    /// are its file's (a mesh moves by a transform: [`Structures::translate`](super::Structures::translate)).
    pub fn translated(&self, d: Vec3) -> Option<Primitive> {
        Some(match self.clone() {
            Primitive::Sphere { center, radius } => Primitive::Sphere {
                center: center + d,
                radius,
            },
            Primitive::Plane {
                point,
                normal,
                checker,
            } => Primitive::Plane {
                point: point + d,
                normal,
                checker,
            },
            Primitive::Polygon { vertices } => Primitive::Polygon {
                vertices: vertices.into_iter().map(|v| v + d).collect(),
            },
            Primitive::Mesh { .. } => return None,
        })
    }
}

/// An element of a structure.
#[derive(Clone, Debug, PartialEq)]
pub enum Element {
    /// A primitive, drawn with the attributes in effect.
    Primitive(Primitive),
    /// The modelling transform M: the transform in effect becomes current × M (it must be
    /// finite and invertible).
    Transform(Mat4),
    /// The material of the primitives that follow (an index into the scene's materials).
    Material(usize),
    /// The pick name of the primitives that follow (`None`: unnamed).
    PickName(Option<String>),
    /// EXECUTE STRUCTURE: the structure traversed here with the attributes in effect.
    Execute(StructureId),
}
