//! Scene files in and out of structures: each group a structure executed where it is, its
//! transform the first element.

use crate::math::Mat4;
use crate::scene::{Object, ObjectKind};

use super::{Element, Primitive, StructureId, Structures};

impl Structures {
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
}
