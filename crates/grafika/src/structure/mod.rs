//! Hierarchical structures in PHIGS's spirit (slides 20–24): the retained model of an
//! interactive graphics system.
//!
//! A [`Structures`] store (PHIGS's central structure store) holds numbered [`Structure`]s,
//! each a list of [`Element`]s: primitives, attribute settings (a modelling transform, a
//! material, a pick name) and references to other structures (EXECUTE STRUCTURE). A structure
//! is edited through an **element pointer**, as in PHIGS: [`Structures::open`] puts it after
//! the last element, [`Structures::insert`] puts a new element after the pointer and moves
//! the pointer onto it, [`Structures::replace`] and [`Structures::delete`] act on the element
//! at the pointer, [`Structures::set_pointer`] moves it (0: before the first element).
//!
//! **Posted** structures are displayed: [`Structures::traverse`] walks each from its first
//! element with the identity transform, no material and no pick name, and turns primitives into
//! world-space [`Surface`]s. An EXECUTE STRUCTURE element traverses the other structure with
//! the attributes in effect — it **inherits** them — and its changes to them end when it
//! returns. A [`Element::Transform`] composes with the transform in effect (current × M, as
//! glMultMatrix and the scene file's groups do); a structure starts with no pick name of its own
//! (its name, [`Structure::name`], is on the pick path).
//!
//! **Change tracking**: every edit stamps the structure it changes; a traversal keeps each
//! executed structure's surfaces with the stamps they were derived from, and derives again only
//! the structures whose stamps (their own or a descendant's) or inherited attributes changed
//! ([`Traversal::derived`] counts the primitives it had to derive).
//!
//! [`Structures::from_scene`] loads a `grafika-scene/1` scene's objects (each group a
//! structure, its transform the first element) and [`Structures::to_objects`] writes them back:
//! reading a scene in and out gives the same scene.
//!
//! **Picking** ([`pick`]): the ray through a pixel against the traversed surfaces, the nearest
//! hit's [`PickPath`] — per level the structure, the element and the names. The same pick
//! through GL selection mode is [`pick_by_selection`] (glRenderMode(GL_SELECT) with
//! gluPickMatrix around the pixel); both name the same element.

use std::collections::{BTreeMap, HashMap};
use std::sync::Arc;

use crate::error::{Error, Result};
use crate::math::{Mat4, Vec3};
use crate::scene::camera::Ray;
use crate::scene::{Checker, Object, ObjectKind, Surface};

#[cfg(test)]
mod tests;

/// A structure's number in its store.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct StructureId(pub u32);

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
    /// are its file's (a mesh moves by a transform: [`Structures::translate`]).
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

/// A structure: an optional name and its elements.
#[derive(Clone, Debug, PartialEq)]
pub struct Structure {
    /// Its name (a scene group's), on the pick path of everything under it.
    pub name: Option<String>,
    elements: Vec<Element>,
    /// The edit that last changed it.
    stamp: u64,
}

impl Structure {
    /// Its elements, in order.
    pub fn elements(&self) -> &[Element] {
        &self.elements
    }
}

/// One level of a pick path: the structure, the element's index in it (0-based) and the
/// names in effect there.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct PickLevel {
    /// The structure.
    pub structure: StructureId,
    /// The structure's name.
    pub structure_name: Option<String>,
    /// The element: an EXECUTE STRUCTURE on the way down, the primitive at the end.
    pub element: usize,
}

/// Where a traversed primitive came from: from the posted structure down to the primitive,
/// and the pick name in effect at the primitive.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct PickPath {
    /// The levels, outermost first.
    pub levels: Vec<PickLevel>,
    /// The primitive's pick name.
    pub name: Option<String>,
}

impl PickPath {
    /// The structure and element of the primitive itself.
    pub fn target(&self) -> (StructureId, usize) {
        let last = self.levels.last().expect("a path has a level");
        (last.structure, last.element)
    }

    /// The name a user knows the primitive by: its pick name, else the innermost structure
    /// name on the path, else "unnamed".
    pub fn display_name(&self) -> String {
        self.name
            .clone()
            .or_else(|| {
                self.levels
                    .iter()
                    .rev()
                    .find_map(|l| l.structure_name.clone())
            })
            .unwrap_or_else(|| "unnamed".into())
    }
}

impl std::fmt::Display for PickPath {
    /// `robot-arm/hand` style: the named structures, then the pick name, then the element
    /// numbers, e.g. `robot-arm > ball (structure 2, element 3)`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let mut names: Vec<String> = self
            .levels
            .iter()
            .filter_map(|l| l.structure_name.clone())
            .collect();
        if let Some(n) = &self.name {
            names.push(n.clone());
        }
        if names.is_empty() {
            names.push("unnamed".into());
        }
        let (s, e) = self.target();
        write!(
            f,
            "{} (structure {}, element {})",
            names.join(" > "),
            s.0,
            e
        )
    }
}

/// The surfaces of a traversal and, for each, where it came from.
#[derive(Clone, Debug, Default)]
pub struct Traversal {
    /// World-space surfaces, in traversal order.
    pub surfaces: Vec<Surface>,
    /// `paths[k]` is where `surfaces[k]` came from.
    pub paths: Vec<PickPath>,
    /// How many primitives this traversal derived (the others were kept from the last one).
    pub derived: usize,
}

/// The attributes a structure inherits.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Inherited {
    transform: Option<Mat4>,
    material: usize,
}

impl Inherited {
    /// A key that is equal exactly when the attributes are (bit for bit).
    fn key(&self) -> (Option<[u64; 16]>, usize) {
        (self.transform.map(|m| m.m.map(f64::to_bits)), self.material)
    }
}

/// What a traversal keeps of an executed structure: the stamp it was derived at and its
/// surfaces with their paths relative to it.
#[derive(Clone, Debug)]
struct Derived {
    stamp: u64,
    surfaces: Vec<Surface>,
    paths: Vec<PickPath>,
    /// The keys of the structures it executed.
    children: Vec<Key>,
}

/// A derived structure's key: the structure and its inherited attributes.
type Key = (StructureId, (Option<[u64; 16]>, usize));

/// The central structure store: structures, the one open for editing with its element
/// pointer, and the posted ones.
#[derive(Clone, Debug, Default)]
pub struct Structures {
    structures: BTreeMap<StructureId, Structure>,
    next: u32,
    open: Option<(StructureId, usize)>,
    posted: Vec<StructureId>,
    clock: u64,
    cache: HashMap<Key, Derived>,
}

fn invalid(detail: String) -> Error {
    Error::Invalid {
        what: "structure edit",
        detail,
    }
}

impl Structures {
    /// An empty store.
    pub fn new() -> Structures {
        Structures::default()
    }

    /// A new, empty structure named `name`.
    pub fn create(&mut self, name: Option<String>) -> StructureId {
        let id = StructureId(self.next);
        self.next += 1;
        self.clock += 1;
        self.structures.insert(
            id,
            Structure {
                name,
                elements: Vec::new(),
                stamp: self.clock,
            },
        );
        id
    }

    /// The structure `id`.
    pub fn get(&self, id: StructureId) -> Option<&Structure> {
        self.structures.get(&id)
    }

    /// Every structure's number, in order.
    pub fn ids(&self) -> impl Iterator<Item = StructureId> + '_ {
        self.structures.keys().copied()
    }

    /// OPEN STRUCTURE: `id` is edited next, its element pointer after its last element.
    pub fn open(&mut self, id: StructureId) -> Result<()> {
        let s = self
            .structures
            .get(&id)
            .ok_or_else(|| invalid(format!("no structure {}", id.0)))?;
        self.open = Some((id, s.elements.len()));
        Ok(())
    }

    /// CLOSE STRUCTURE.
    pub fn close(&mut self) {
        self.open = None;
    }

    /// The open structure and its element pointer.
    pub fn pointer(&self) -> Option<(StructureId, usize)> {
        self.open
    }

    /// SET ELEMENT POINTER: 0 is before the first element, n at the nth (clamped to the
    /// structure's length).
    pub fn set_pointer(&mut self, at: usize) -> Result<()> {
        let (id, _) = self
            .open
            .ok_or_else(|| invalid("no structure is open".into()))?;
        let len = self.structures[&id].elements.len();
        self.open = Some((id, at.min(len)));
        Ok(())
    }

    /// Why `e` cannot go into structure `open`, if it cannot.
    fn check(&self, open: StructureId, e: &Element) -> Result<()> {
        let problem = match e {
            Element::Transform(m) => (!m.m.iter().all(|v| v.is_finite()) || m.inverse().is_none())
                .then(|| "a transform must be finite and invertible".to_string()),
            Element::Execute(child) if !self.structures.contains_key(child) => {
                Some(format!("no structure {} to execute", child.0))
            }
            Element::Execute(child) => (*child == open || self.reaches(*child, open)).then(|| {
                format!(
                    "executing structure {} from {} would make a cycle",
                    child.0, open.0
                )
            }),
            Element::Primitive(Primitive::Sphere { center, radius }) => {
                (!(radius.is_finite() && *radius > 0.0 && center.is_finite()))
                    .then(|| "a sphere needs a finite centre and radius > 0".to_string())
            }
            Element::Primitive(Primitive::Polygon { vertices }) => (vertices.len() < 3
                || !vertices.iter().all(|v| v.is_finite()))
            .then(|| "a polygon needs at least 3 finite vertices".to_string()),
            Element::Primitive(Primitive::Plane { point, normal, .. }) => (!point.is_finite()
                || normal.normalized().is_none())
            .then(|| "a plane needs a finite point and normal".to_string()),
            _ => None,
        };
        problem.map_or(Ok(()), |p| Err(invalid(p)))
    }

    /// Whether traversing `from` executes `to`, at any depth.
    fn reaches(&self, from: StructureId, to: StructureId) -> bool {
        let mut stack = vec![from];
        let mut seen = std::collections::HashSet::new();
        while let Some(s) = stack.pop() {
            if !seen.insert(s) {
                continue;
            }
            for e in &self.structures[&s].elements {
                if let Element::Execute(c) = e {
                    if *c == to {
                        return true;
                    }
                    stack.push(*c);
                }
            }
        }
        false
    }

    fn edit(&mut self, f: impl FnOnce(&mut Vec<Element>, usize) -> Result<usize>) -> Result<()> {
        let (id, at) = self
            .open
            .ok_or_else(|| invalid("no structure is open".into()))?;
        self.clock += 1;
        let s = self
            .structures
            .get_mut(&id)
            .expect("the open structure exists");
        let at = f(&mut s.elements, at)?;
        s.stamp = self.clock;
        self.open = Some((id, at));
        Ok(())
    }

    /// INSERT: `e` after the element pointer, which then points at it. Refused: an
    /// EXECUTE STRUCTURE of a missing structure or one that would make a cycle, a transform
    /// that is not finite and invertible, degenerate primitives.
    pub fn insert(&mut self, e: Element) -> Result<()> {
        let (id, _) = self
            .open
            .ok_or_else(|| invalid("no structure is open".into()))?;
        self.check(id, &e)?;
        self.edit(|els, at| {
            els.insert(at, e);
            Ok(at + 1)
        })
    }

    /// REPLACE: the element at the pointer becomes `e` (checked as by [`Structures::insert`]).
    pub fn replace(&mut self, e: Element) -> Result<()> {
        let (id, at) = self
            .open
            .ok_or_else(|| invalid("no structure is open".into()))?;
        if at == 0 {
            return Err(invalid(
                "the element pointer is before the first element".into(),
            ));
        }
        self.check(id, &e)?;
        self.edit(|els, at| {
            els[at - 1] = e;
            Ok(at)
        })
    }

    /// DELETE ELEMENT: the element at the pointer; the pointer moves to the one before.
    pub fn delete(&mut self) -> Result<()> {
        self.edit(|els, at| {
            if at == 0 {
                return Err(invalid(
                    "the element pointer is before the first element".into(),
                ));
            }
            els.remove(at - 1);
            Ok(at - 1)
        })
    }

    /// POST STRUCTURE: `id` is displayed (after those posted before it).
    pub fn post(&mut self, id: StructureId) -> Result<()> {
        if !self.structures.contains_key(&id) {
            return Err(invalid(format!("no structure {} to post", id.0)));
        }
        if !self.posted.contains(&id) {
            self.posted.push(id);
        }
        Ok(())
    }

    /// UNPOST STRUCTURE.
    pub fn unpost(&mut self, id: StructureId) {
        self.posted.retain(|&p| p != id);
    }

    /// The posted structures, in posting order.
    pub fn posted(&self) -> &[StructureId] {
        &self.posted
    }

    /// The latest stamp of `id` and everything it executes.
    fn deep_stamp(&self, id: StructureId, memo: &mut HashMap<StructureId, u64>) -> u64 {
        if let Some(&s) = memo.get(&id) {
            return s;
        }
        let s = &self.structures[&id];
        let mut stamp = s.stamp;
        for e in &s.elements {
            if let Element::Execute(c) = e {
                stamp = stamp.max(self.deep_stamp(*c, memo));
            }
        }
        memo.insert(id, stamp);
        stamp
    }

    /// Traverses the posted structures into world-space surfaces, deriving again only what
    /// changed since the last traversal.
    pub fn traverse(&mut self) -> Traversal {
        let mut memo = HashMap::new();
        let mut out = Traversal::default();
        let mut cache = std::mem::take(&mut self.cache);
        let mut kept = HashMap::new();
        for &root in &self.posted.clone() {
            let start = Inherited {
                transform: None,
                material: 0,
            };
            let d = self.derive(
                root,
                start,
                &mut memo,
                &mut cache,
                &mut kept,
                &mut out.derived,
            );
            out.surfaces.extend(d.surfaces.iter().cloned());
            out.paths.extend(d.paths.iter().cloned());
        }
        // What this traversal did not use is dropped (a moved object's old place).
        self.cache = kept;
        out
    }

    fn derive(
        &self,
        id: StructureId,
        inherited: Inherited,
        memo: &mut HashMap<StructureId, u64>,
        cache: &mut HashMap<Key, Derived>,
        kept: &mut HashMap<Key, Derived>,
        derived: &mut usize,
    ) -> Derived {
        let key = (id, inherited.key());
        let stamp = self.deep_stamp(id, memo);
        if let Some(d) = kept.get(&key) {
            return d.clone();
        }
        if let Some(d) = cache.remove(&key).filter(|d| d.stamp == stamp) {
            keep(&d.children, cache, kept);
            kept.insert(key, d.clone());
            return d;
        }
        let s = &self.structures[&id];
        let mut state = inherited;
        let mut name: Option<String> = None;
        let level = |element: usize| PickLevel {
            structure: id,
            structure_name: s.name.clone(),
            element,
        };
        let mut d = Derived {
            stamp,
            surfaces: Vec::new(),
            paths: Vec::new(),
            children: Vec::new(),
        };
        for (k, e) in s.elements.iter().enumerate() {
            match e {
                Element::Transform(m) => {
                    state.transform = Some(match state.transform {
                        Some(t) => t * *m,
                        None => *m,
                    })
                }
                Element::Material(m) => state.material = *m,
                Element::PickName(n) => name = n.clone(),
                Element::Primitive(p) => {
                    *derived += 1;
                    let kind = p.to_kind(state.material);
                    if let Some((material, shape)) = crate::scene::shape_of(&kind, state.transform)
                    {
                        d.surfaces.push(Surface {
                            name: name.clone().or_else(|| s.name.clone()),
                            path: format!("structure {} element {k}", id.0),
                            material,
                            shape,
                        });
                        d.paths.push(PickPath {
                            levels: vec![level(k)],
                            name: name.clone(),
                        });
                    }
                }
                Element::Execute(c) => {
                    let child = self.derive(*c, state, memo, cache, kept, derived);
                    d.children.push((*c, state.key()));
                    d.surfaces.extend(child.surfaces.iter().cloned());
                    d.paths.extend(child.paths.iter().map(|p| {
                        let mut levels = vec![level(k)];
                        levels.extend(p.levels.iter().cloned());
                        PickPath {
                            levels,
                            name: p.name.clone(),
                        }
                    }));
                }
            }
        }
        kept.insert(key, d.clone());
        d
    }

    /// Loads a scene's objects: a new structure for them (and one for each group, executed
    /// where the group is), posted. Returns the top structure.
    pub fn from_scene(&mut self, objects: &[Object]) -> StructureId {
        let root = self.create(None);
        self.load_into(root, objects);
        self.post(root).expect("just created");
        root
    }

    fn load_into(&mut self, id: StructureId, objects: &[Object]) {
        let mut name: Option<String> = None;
        let mut material: Option<usize> = None;
        let mut elements = Vec::new();
        for o in objects {
            match &o.kind {
                ObjectKind::Group { transform, objects } => {
                    let child = self.create(o.name.clone());
                    let mut first = Vec::new();
                    if *transform != Mat4::identity() {
                        first.push(Element::Transform(*transform));
                    }
                    self.structures.get_mut(&child).expect("created").elements = first;
                    self.load_into(child, objects);
                    elements.push(Element::Execute(child));
                }
                kind => {
                    let (p, m) = Primitive::from_kind(kind).expect("not a group");
                    if name != o.name {
                        elements.push(Element::PickName(o.name.clone()));
                        name = o.name.clone();
                    }
                    if material != Some(m) {
                        elements.push(Element::Material(m));
                        material = Some(m);
                    }
                    elements.push(Element::Primitive(p));
                }
            }
        }
        self.structures
            .get_mut(&id)
            .expect("created")
            .elements
            .extend(elements);
    }

    /// The scene objects of structure `id`'s elements: each primitive with the material and
    /// pick name in effect, each EXECUTE STRUCTURE a group (its transform the structure's
    /// leading transforms); a transform after the first primitive wraps what follows it in
    /// unnamed groups. The inverse of [`Structures::from_scene`].
    pub fn to_objects(&self, id: StructureId) -> Vec<Object> {
        let (leading, objects) = self.objects_of(id, 0);
        if leading == Mat4::identity() {
            objects
        } else {
            vec![Object {
                name: None,
                kind: ObjectKind::Group {
                    transform: leading,
                    objects,
                },
            }]
        }
    }

    /// (leading transform, objects) of `id` entered with `material` in effect.
    fn objects_of(&self, id: StructureId, material: usize) -> (Mat4, Vec<Object>) {
        let s = &self.structures[&id];
        let mut leading = Mat4::identity();
        let mut local: Option<Mat4> = None;
        let mut material = material;
        let mut name: Option<String> = None;
        let mut out = Vec::new();
        let wrap = |local: Option<Mat4>, o: Object| match local {
            Some(m) => Object {
                name: None,
                kind: ObjectKind::Group {
                    transform: m,
                    objects: vec![o],
                },
            },
            None => o,
        };
        let mut started = false;
        for e in &s.elements {
            match e {
                Element::Transform(m) if !started => leading = leading * *m,
                Element::Transform(m) => local = Some(local.map_or(*m, |l| l * *m)),
                Element::Material(m) => material = *m,
                Element::PickName(n) => name = n.clone(),
                Element::Primitive(p) => {
                    started = true;
                    let o = Object {
                        name: name.clone(),
                        kind: p.to_kind(material),
                    };
                    out.push(wrap(local, o));
                }
                Element::Execute(c) => {
                    started = true;
                    let (transform, objects) = self.objects_of(*c, material);
                    let o = Object {
                        name: self.structures[c].name.clone(),
                        kind: ObjectKind::Group { transform, objects },
                    };
                    out.push(wrap(local, o));
                }
            }
        }
        (leading, out)
    }

    /// Moves the primitive at (`structure`, `element`) by `d` world units: a sphere, plane or
    /// polygon has its coordinates changed (`d` taken into its structure's coordinates by the
    /// inverse of `to_world`, the transform in effect there); a mesh gets a translation
    /// element before it. Returns the element's index afterwards.
    pub fn translate(
        &mut self,
        structure: StructureId,
        element: usize,
        to_world: Option<Mat4>,
        d: Vec3,
    ) -> Result<usize> {
        let local = match to_world {
            Some(m) => m
                .inverse()
                .ok_or_else(|| invalid("a transform is not invertible".into()))?
                .transform_direction(d),
            None => d,
        };
        let Some(Element::Primitive(p)) = self
            .structures
            .get(&structure)
            .and_then(|s| s.elements.get(element))
        else {
            return Err(invalid(format!(
                "structure {} has no primitive at element {element}",
                structure.0
            )));
        };
        let p = p.clone();
        let saved = self.open;
        self.open(structure)?;
        let r = (|| match p.translated(local) {
            Some(moved) => {
                self.set_pointer(element + 1)?;
                self.replace(Element::Primitive(moved))?;
                Ok(element)
            }
            None => {
                // A mesh: a translation just before it, undone just after it, so the elements
                // after it stay where they were.
                let t = crate::transform::d3::translate(local);
                let back = crate::transform::d3::translate(local * -1.0);
                self.set_pointer(element)?;
                self.insert(Element::Transform(t))?;
                self.set_pointer(element + 2)?;
                self.insert(Element::Transform(back))?;
                Ok(element + 1)
            }
        })();
        self.open = saved;
        r
    }

    /// The transform in effect at the end of `path` (the composed transforms along it), for
    /// [`Structures::translate`].
    pub fn transform_at(&self, path: &PickPath) -> Option<Mat4> {
        let mut t: Option<Mat4> = None;
        for level in &path.levels {
            let s = self.structures.get(&level.structure)?;
            for e in s.elements.iter().take(level.element) {
                if let Element::Transform(m) = e {
                    t = Some(t.map_or(*m, |t| t * *m));
                }
            }
        }
        t
    }
}

/// Moves the kept derivations under `children` from the last traversal's `cache` into this
/// one's (`kept`): a structure reused whole reuses everything under it.
fn keep(children: &[Key], cache: &mut HashMap<Key, Derived>, kept: &mut HashMap<Key, Derived>) {
    for key in children {
        if let Some(d) = cache.remove(key) {
            keep(&d.children, cache, kept);
            kept.insert(*key, d);
        }
    }
}

/// The nearest surface `ray` hits among `surfaces` (t > 1e-6), and its distance.
pub fn pick(surfaces: &[Surface], ray: &Ray) -> Option<(usize, f64)> {
    let mut best: Option<(usize, f64)> = None;
    for (k, s) in surfaces.iter().enumerate() {
        if let Some((t, _)) = s.intersect(ray, 1e-6) {
            if best.is_none_or(|(_, b)| t < b) {
                best = Some((k, t));
            }
        }
    }
    best
}

/// The surface GL selection mode picks at window pixel (x, y) (top-left origin, as GLUT's mouse
/// callback gives it) of a `view.width × view.height` window: the surfaces' facets drawn in
/// GL_SELECT mode with their index as the name, through gluPickMatrix of 1/100 pixel around the
/// pixel's centre and the camera's projection, the hit with the least depth.
pub fn pick_by_selection(
    surfaces: &[Surface],
    view: &crate::scene::camera::View,
    x: i32,
    y: i32,
) -> Result<Option<usize>> {
    use crate::gl;
    let (w, h) = (view.width, view.height);
    let mut c = gl::Context::new(w.max(1), h.max(1))?;
    let facets = crate::scene::tessellate::facets(surfaces, view);
    let scale = crate::scene::tessellate::scene_scale(surfaces, view.eye).max(1e-9);
    // (the facets of a plane reach 10⁴ scales out)
    let (near, far) = (scale * 1e-3, scale * 3e4);
    c.select_buffer(4 * (facets.len() as i32 + 1));
    c.render_mode(gl::SELECT);
    c.init_names();
    c.push_name(0);
    c.matrix_mode(gl::PROJECTION);
    c.load_identity();
    let viewport = [0, 0, w as i32, h as i32];
    // (a pick region of 1/100 pixel: what the pixel centre's ray meets)
    c.glu_pick_matrix(
        f64::from(x) + 0.5,
        f64::from(h as i32 - y) - 0.5,
        0.01,
        0.01,
        viewport,
    );
    if view.perspective {
        c.frustum(
            -view.sx * near,
            view.sx * near,
            -view.sy * near,
            view.sy * near,
            near,
            far,
        );
    } else {
        c.ortho(-view.sx, view.sx, -view.sy, view.sy, 0.0, far);
    }
    c.matrix_mode(gl::MODELVIEW);
    c.load_identity();
    let (e, f, u) = (view.eye, view.eye + view.f, view.u);
    c.glu_look_at(e.x, e.y, e.z, f.x, f.y, f.z, u.x, u.y, u.z);
    for facet in &facets {
        c.load_name(facet.surface);
        c.begin(gl::POLYGON);
        for p in &facet.vertices {
            c.vertex3(p.x, p.y, p.z);
        }
        c.end();
    }
    let hits = c.render_mode(gl::RENDER);
    if hits < 0 {
        return Err(invalid("the selection buffer overflowed".into()));
    }
    let records = c.select_records();
    let mut best: Option<(u32, usize)> = None;
    let mut k = 0;
    for _ in 0..hits {
        let n = records[k] as usize;
        let zmin = records[k + 1];
        if n > 0 {
            let name = records[k + 3 + n - 1] as usize;
            if best.is_none_or(|(z, _)| zmin < z) {
                best = Some((zmin, name));
            }
        }
        k += 3 + n;
    }
    Ok(best.map(|(_, name)| name))
}
