//! Display lists (OpenGL 1.5 §5.4): names, compiling, calling. [`Context::call`] records every
//! listable op while a list is compiled; glEndList then turns each complete glBegin … glEnd
//! whose body is only glVertex, glColor, glNormal and glEdgeFlag into a ready primitive — its
//! distinct vertices as the pipeline takes them and its vertex sequence as indices into them —
//! so calling the list draws them without replaying a call per vertex, and processes a vertex
//! the primitive repeats (a mesh's shared corners) once. A list is immutable once compiled and
//! shared, so glCallList copies nothing.

use super::enums;
use crate::gl::consts as gl;
use crate::gl::{Compiling, Context, Op};
use crate::light::Rgba;
use crate::math::{vec3, vec4, Vec3};
use crate::pipeline::{Mode, Vertex};

#[cfg(test)]
mod tests;

/// What a compiled vertex holds of an attribute the list had not set yet: GL's initial values.
const PLACEHOLDER: Vertex = Vertex {
    position: crate::math::Vec4 {
        x: 0.0,
        y: 0.0,
        z: 0.0,
        w: 1.0,
    },
    color: [1.0; 4],
    normal: Vec3 {
        x: 0.0,
        y: 0.0,
        z: 1.0,
    },
    edge_flag: true,
    tex: [crate::pipeline::DEFAULT_TEX_COORD; crate::pipeline::MAX_TEXTURE_UNITS],
};

/// A compiled display list.
#[derive(Debug, Default)]
pub struct List {
    items: Vec<Item>,
}

/// One element of a compiled list.
#[derive(Debug)]
enum Item {
    /// A call, replayed as it was recorded.
    Op(Op),
    /// A glBegin … glEnd folded into its vertices.
    Primitive(Primitive),
    /// What a glDrawArrays or glDrawElements recorded: GL_INVALID_OPERATION, and nothing
    /// drawn, when the list is called between glBegin and glEnd.
    Draw(Vec<Item>),
}

/// A primitive compiled from glBegin(mode), its vertices and glEnd. Attributes the list set
/// are in the vertices; the vertices before the list first set one take that attribute from
/// the context when the list is called.
#[derive(Debug)]
struct Primitive {
    mode: Mode,
    /// The distinct vertices with the attributes the list gave them: a mesh's shared corners
    /// are processed once a call.
    vertices: Vec<Vertex>,
    /// The primitive's vertex sequence, as indices into `vertices`.
    sequence: Vec<u32>,
    /// How many leading vertices take the current colour, normal, edge flag at call time.
    inherit: [usize; 3],
    /// The colour, normal and edge flag the list leaves current, if it set them.
    last_color: Option<Rgba>,
    last_normal: Option<Vec3>,
    last_edge_flag: Option<bool>,
}

impl Primitive {
    /// The primitive of `ops` = glBegin, a body of vertex calls, glEnd; `None` for anything
    /// else (which stays a list of calls).
    fn fold(ops: &[Op]) -> Option<Primitive> {
        let (Op::Begin { mode }, Op::End {}) = (ops.first()?, ops.last()?) else {
            return None;
        };
        let mode = enums::mode(*mode)?;
        let body = &ops[1..ops.len() - 1];
        let mut p = Primitive {
            mode,
            vertices: Vec::new(),
            sequence: Vec::new(),
            inherit: [0; 3],
            last_color: None,
            last_normal: None,
            last_edge_flag: None,
        };
        let mut current = PLACEHOLDER;
        let mut distinct = Distinct::default();
        for op in body {
            let n = p.sequence.len();
            match *op {
                Op::Vertex { x, y, z, w } => {
                    let v = Vertex {
                        position: vec4(x, y, z, w),
                        ..current
                    };
                    // Whether it is one of the leading vertices given an attribute at call time.
                    let leading = [
                        p.last_color.is_none(),
                        p.last_normal.is_none(),
                        p.last_edge_flag.is_none(),
                    ];
                    let index = distinct.index(&mut p.vertices, v, leading)?;
                    p.sequence.push(index);
                }
                Op::Color { r, g, b, a } => {
                    current.color = Context::clamped_color([r, g, b, a]);
                    if p.last_color.is_none() {
                        p.inherit[0] = n;
                    }
                    p.last_color = Some(current.color);
                }
                Op::Normal { x, y, z } => {
                    current.normal = vec3(x, y, z);
                    if p.last_normal.is_none() {
                        p.inherit[1] = n;
                    }
                    p.last_normal = Some(current.normal);
                }
                Op::EdgeFlag { flag } => {
                    current.edge_flag = flag;
                    if p.last_edge_flag.is_none() {
                        p.inherit[2] = n;
                    }
                    p.last_edge_flag = Some(flag);
                }
                _ => return None,
            }
        }
        let n = p.sequence.len();
        for (k, set) in [
            p.last_color.is_some(),
            p.last_normal.is_some(),
            p.last_edge_flag.is_some(),
        ]
        .into_iter()
        .enumerate()
        {
            if !set {
                p.inherit[k] = n;
            }
        }
        Some(p)
    }

    /// The vertex sequence itself.
    fn sequence(&self) -> impl Iterator<Item = &Vertex> {
        self.sequence.iter().map(|&i| &self.vertices[i as usize])
    }
}

/// The f32 of a vertex: colour and each unit's texture coordinates (an even number).
const FLOATS: usize = 4 + 4 * crate::pipeline::MAX_TEXTURE_UNITS;
/// The words [`Distinct::words`] makes of a vertex.
const WORDS: usize = 7 + FLOATS / 2 + 1;

/// The distinct vertices of a primitive being folded: a vertex equal bit for bit to an earlier
/// one (and, as it, among the leading vertices for each inherited attribute or not) is that
/// vertex again. Found by a hash of the bits; a vertex whose hash an unequal one has taken is
/// kept as a new vertex (merging is only a saving).
#[derive(Default)]
struct Distinct {
    by_hash: std::collections::HashMap<u64, u32>,
    /// Per distinct vertex, its `leading` flags.
    leading: Vec<[bool; 3]>,
}

impl Distinct {
    /// The index in `vertices` of `v` with the flags `leading`, pushed if it is new; `None`
    /// beyond 2³² vertices.
    fn index(&mut self, vertices: &mut Vec<Vertex>, v: Vertex, leading: [bool; 3]) -> Option<u32> {
        let words = Self::words(&v, leading);
        let hash = words.iter().fold(0u64, |h, &w| {
            (h.rotate_left(5) ^ w).wrapping_mul(0x517c_c1b7_2722_0a95)
        });
        let next = u32::try_from(vertices.len()).ok()?;
        match self.by_hash.entry(hash) {
            std::collections::hash_map::Entry::Occupied(e) => {
                let i = *e.get();
                let same = Self::words(&vertices[i as usize], self.leading[i as usize]) == words;
                if same {
                    return Some(i);
                }
            }
            std::collections::hash_map::Entry::Vacant(e) => {
                e.insert(next);
            }
        }
        vertices.push(v);
        self.leading.push(leading);
        Some(next)
    }

    /// Every bit of a vertex and its flags: the seven f64 of position and normal, the f32 of
    /// colour and texture coordinates two to a word, then the flags.
    fn words(v: &Vertex, leading: [bool; 3]) -> [u64; WORDS] {
        let (p, n) = (v.position, v.normal);
        let mut w = [0u64; WORDS];
        for (w, x) in w.iter_mut().zip([p.x, p.y, p.z, p.w, n.x, n.y, n.z]) {
            *w = x.to_bits();
        }
        let mut floats = [0u32; FLOATS];
        for (b, f) in floats
            .iter_mut()
            .zip(v.color.iter().chain(v.tex.iter().flatten()))
        {
            *b = f.to_bits();
        }
        for (w, pair) in w[7..WORDS - 1].iter_mut().zip(floats.chunks_exact(2)) {
            *w = u64::from(pair[0]) << 32 | u64::from(pair[1]);
        }
        w[WORDS - 1] = u64::from(v.edge_flag)
            | u64::from(leading[0]) << 1
            | u64::from(leading[1]) << 2
            | u64::from(leading[2]) << 3;
        w
    }
}

impl List {
    /// The list of the recorded `ops`, each complete glBegin … glEnd of vertex calls folded,
    /// the array draws' ranges `draws` (in order) kept as [`Item::Draw`]s.
    fn compile(mut ops: Vec<Op>, draws: &[std::ops::Range<usize>]) -> List {
        let mut items = Vec::new();
        let mut at = 0;
        for d in draws {
            items.extend(Self::items(&mut ops[at..d.start]));
            items.push(Item::Draw(Self::items(&mut ops[d.clone()])));
            at = d.end;
        }
        items.extend(Self::items(&mut ops[at..]));
        List { items }
    }

    /// The items of `ops`, each complete glBegin … glEnd of vertex calls folded.
    fn items(ops: &mut [Op]) -> Vec<Item> {
        let mut items = Vec::new();
        let mut i = 0;
        while i < ops.len() {
            if let Op::Begin { .. } = ops[i] {
                let end = ops[i..].iter().position(|op| matches!(op, Op::End {}));
                if let Some(p) = end.and_then(|e| Primitive::fold(&ops[i..=i + e])) {
                    items.push(Item::Primitive(p));
                    i += end.expect("found") + 1;
                    continue;
                }
            }
            // Moved out, not copied: the recorded op is not looked at again.
            items.push(Item::Op(std::mem::replace(&mut ops[i], Op::Flush {})));
            i += 1;
        }
        items
    }
}

/// glCallList(list): nesting is bounded (GL_MAX_LIST_NESTING is at least 64); an unknown list
/// does nothing.
pub(super) fn call_list(c: &mut Context, list: u32) {
    if c.list_depth >= 64 {
        return;
    }
    if let Some(l) = c.lists.get(&list).cloned() {
        c.list_depth += 1;
        c.run_items(&l.items);
        c.list_depth -= 1;
    }
}

/// glCallLists: each name plus the list base, in order.
pub(super) fn call_lists(c: &mut Context, lists: Vec<u32>) {
    for name in lists {
        c.execute(Op::CallList {
            list: name.wrapping_add(c.list_base),
        });
    }
}

/// glListBase(base).
pub(super) fn list_base(c: &mut Context, base: u32) {
    c.list_base = base;
}

impl Context {
    /// Runs a list's items.
    fn run_items(&mut self, items: &[Item]) {
        for item in items {
            match item {
                Item::Op(op) => self.execute(op.clone()),
                Item::Primitive(p) => self.replay(p),
                Item::Draw(_) if self.begin.is_some() => self.set_error(gl::INVALID_OPERATION),
                Item::Draw(items) => self.run_items(items),
            }
        }
    }

    /// Records an array draw into the list being compiled: `record` makes its calls (glBegin,
    /// the elements, glEnd), which are kept as one [`Item::Draw`] and not executed here.
    pub(crate) fn record_draw(&mut self, record: impl FnOnce(&mut Context)) {
        let Some(c) = self.compiling.as_mut() else {
            return;
        };
        let (start, execute) = (c.ops.len(), std::mem::replace(&mut c.execute, false));
        record(self);
        if let Some(c) = self.compiling.as_mut() {
            c.execute = execute;
            let end = c.ops.len();
            c.draws.push(start..end);
        }
    }

    /// glGenLists(range): the first of `range` fresh list names (0 for range 0 or no space).
    pub fn gen_lists(&mut self, range: i32) -> u32 {
        if self.refused_in_begin() {
            return 0;
        }
        if range < 0 {
            self.set_error(gl::INVALID_VALUE);
            return 0;
        }
        let Some(end) = self.next_list.checked_add(range as u32) else {
            self.set_error(gl::OUT_OF_MEMORY);
            return 0;
        };
        if range == 0 {
            return 0;
        }
        let first = self.next_list;
        for l in first..end {
            self.lists.insert(l, Default::default());
        }
        self.next_list = end;
        first
    }

    /// glNewList(list, mode).
    pub fn new_list(&mut self, list: u32, mode: u32) {
        if self.begin.is_some() || self.compiling.is_some() {
            return self.set_error(gl::INVALID_OPERATION);
        }
        if list == 0 {
            return self.set_error(gl::INVALID_VALUE);
        }
        let execute = match mode {
            gl::COMPILE => false,
            gl::COMPILE_AND_EXECUTE => true,
            _ => return self.set_error(gl::INVALID_ENUM),
        };
        self.compiling = Some(Compiling {
            list,
            execute,
            ops: Vec::new(),
            draws: Vec::new(),
        });
    }

    /// glEndList().
    pub fn end_list(&mut self) {
        match (self.begin, self.compiling.take()) {
            (None, Some(c)) => {
                self.lists
                    .insert(c.list, std::sync::Arc::new(List::compile(c.ops, &c.draws)));
                self.next_list = self.next_list.max(c.list.saturating_add(1));
            }
            (_, c) => {
                self.compiling = c;
                self.set_error(gl::INVALID_OPERATION);
            }
        }
    }

    /// glDeleteLists(list, range).
    pub fn delete_lists(&mut self, list: u32, range: i32) {
        if self.refused_in_begin() {
            return;
        }
        if range < 0 {
            return self.set_error(gl::INVALID_VALUE);
        }
        for l in list..list.saturating_add(range as u32) {
            self.lists.remove(&l);
        }
    }

    /// glIsList(list).
    pub fn is_list(&mut self, list: u32) -> bool {
        if self.refused_in_begin() {
            return false;
        }
        self.lists.contains_key(&list)
    }

    /// Calls a compiled primitive: what its glBegin, vertex calls and glEnd would do.
    fn replay(&mut self, p: &Primitive) {
        // Leading vertices hold the initial colour, normal and edge flag where the list had
        // not set them yet: right as they are when the context's are those.
        let inherits = (p.inherit[0] > 0 && self.color != PLACEHOLDER.color)
            || (p.inherit[1] > 0 && self.normal != PLACEHOLDER.normal)
            || (p.inherit[2] > 0 && self.edge_flag != PLACEHOLDER.edge_flag)
            // A folded primitive has no glTexCoord (one stops the folding): every vertex takes
            // the current texture coordinates.
            || self.tex_coords() != PLACEHOLDER.tex;
        if self.begin.is_none() && !inherits {
            // The common case: the vertices are drawn where they are.
            super::vertex::begin(self, enums::mode_enum(p.mode));
            self.begin = None;
            self.end_state(p);
            if self.render_mode == gl::RENDER && self.begin_materials.len() <= 1 {
                self.draw_indexed(p.mode, &p.vertices, &p.sequence);
            } else {
                let sequence: Vec<Vertex> = p.sequence().copied().collect();
                self.draw(p.mode, &sequence);
            }
            self.color_in_begin = false;
            if p.last_color.is_some() && self.caps.color_material {
                self.track_color_material();
            }
            return;
        }
        // glBegin (an error inside another glBegin, which then goes on), the vertices with
        // the inherited attributes filled in, glEnd.
        self.execute(Op::Begin {
            mode: enums::mode_enum(p.mode),
        });
        let (color, normal, edge_flag) = (self.color, self.normal, self.edge_flag);
        let tex = self.tex_coords();
        self.vertices
            .extend(p.sequence().enumerate().map(|(k, v)| Vertex {
                tex,
                color: if k < p.inherit[0] { color } else { v.color },
                normal: if k < p.inherit[1] { normal } else { v.normal },
                edge_flag: if k < p.inherit[2] {
                    edge_flag
                } else {
                    v.edge_flag
                },
                ..*v
            }));
        self.end_state(p);
        self.execute(Op::End {});
    }

    /// The current attributes as the primitive's calls leave them (glColor inside
    /// glBegin/glEnd marks the primitive as coloured per vertex for colour material).
    fn end_state(&mut self, p: &Primitive) {
        if let Some(c) = p.last_color {
            self.color = c;
            if self.caps.color_material {
                self.color_in_begin = true;
            }
        }
        if let Some(n) = p.last_normal {
            self.normal = n;
        }
        if let Some(f) = p.last_edge_flag {
            self.edge_flag = f;
        }
    }
}
