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
//! world-space [`Surface`](crate::scene::Surface)s. An EXECUTE STRUCTURE element traverses the other structure with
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

use crate::error::{Error, Result};
use crate::math::{Mat4, Vec3};

mod element;
mod pick;
mod scene;
#[cfg(test)]
mod tests;
mod traverse;

pub use element::{Element, Primitive};
pub use pick::{pick, pick_by_selection, PickLevel, PickPath};
pub use traverse::Traversal;
use traverse::{Derived, Key};

/// A structure's number in its store.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct StructureId(pub u32);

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

/// The central structure store: structures, the one open for editing with its element
/// pointer, and the posted ones.
#[derive(Clone, Debug, Default)]
pub struct Structures {
    structures: BTreeMap<StructureId, Structure>,
    next: u32,
    open: Option<(StructureId, usize)>,
    posted: Vec<StructureId>,
    clock: u64,
    cache: HashMap<Key, std::sync::Arc<Derived>>,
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
