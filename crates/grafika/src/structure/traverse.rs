//! Traversal of the posted structures into world-space surfaces, with the change tracking that
//! derives again only what changed.

use std::collections::HashMap;
use std::sync::Arc;

use crate::math::Mat4;
use crate::scene::Surface;

use super::{Element, PickLevel, PickPath, StructureId, Structures};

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

/// What a traversal keeps of an executed structure (shared: a structure reused from the last
/// traversal is not copied): the stamp it was derived at and its
/// surfaces with their paths relative to it.
#[derive(Clone, Debug)]
pub(super) struct Derived {
    stamp: u64,
    surfaces: Vec<Surface>,
    paths: Vec<PickPath>,
    /// The keys of the structures it executed.
    children: Vec<Key>,
}

/// A derived structure's key: the structure and its inherited attributes.
pub(super) type Key = (StructureId, (Option<[u64; 16]>, usize));

impl Structures {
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
        cache: &mut HashMap<Key, Arc<Derived>>,
        kept: &mut HashMap<Key, Arc<Derived>>,
        derived: &mut usize,
    ) -> Arc<Derived> {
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
        let d = Arc::new(d);
        kept.insert(key, d.clone());
        d
    }
}

/// Moves the kept derivations under `children` from the last traversal's `cache` into this
/// one's (`kept`): a structure reused whole reuses everything under it.
fn keep(
    children: &[Key],
    cache: &mut HashMap<Key, Arc<Derived>>,
    kept: &mut HashMap<Key, Arc<Derived>>,
) {
    for key in children {
        if let Some(d) = cache.remove(key) {
            keep(&d.children, cache, kept);
            kept.insert(*key, d);
        }
    }
}
