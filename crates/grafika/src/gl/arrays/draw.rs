//! Drawing from the client arrays: glArrayElement, glDrawArrays, glDrawElements and
//! glDrawRangeElements, each element taking effect as glMultiTexCoord (each unit's array),
//! glEdgeFlag, glColor, glNormal and glVertex would between glBegin and glEnd (or recorded as those calls while a display list is
//! compiled), with a fast path for arrays of GLfloat.

use super::{ArrayData, ClientArray, ClientArrays};
use crate::gl::consts as gl;
use crate::gl::Context;
use crate::pipeline::{VertexSource, MAX_TEXTURE_UNITS};

impl Context {
    /// glArrayElement(i) from the enabled client arrays.
    pub fn array_element(&mut self, i: i32) {
        let Ok(i) = usize::try_from(i) else {
            return;
        };
        if self.drawing_from_mapped() {
            return;
        }
        let g = self.client.gather(i + 1, &self.buffers);
        self.array_element_from(i, &g.borrowed());
    }

    /// glDrawArrays(mode, first, count) from the enabled client arrays.
    pub fn draw_arrays(&mut self, mode: u32, first: i32, count: i32) {
        if first < 0 || count < 0 {
            return self.draw_arrays_from(mode, first, count, &ClientArrays::default());
        }
        if self.drawing_from_mapped() {
            return;
        }
        let g = self
            .client
            .gather(first as usize + count as usize, &self.buffers);
        self.draw_arrays_from(mode, first, count, &g.borrowed());
    }

    /// glDrawElements(mode, indices) from the enabled client arrays.
    pub fn draw_elements(&mut self, mode: u32, indices: &[u32]) {
        if self.drawing_from_mapped() {
            return;
        }
        let end = indices.iter().max().map_or(0, |&i| i as usize + 1);
        let g = self.client.gather(end, &self.buffers);
        self.draw_elements_from(mode, indices, &g.borrowed());
    }

    /// glDrawRangeElements(mode, start, end, indices) (OpenGL 1.2): glDrawElements with the
    /// promise that every index lies in [start, end]; GL_INVALID_VALUE when end < start.
    /// Indices outside the range are drawn all the same (the result is undefined; this is
    /// what Mesa does).
    pub fn draw_range_elements(&mut self, mode: u32, start: u32, end: u32, indices: &[u32]) {
        if end < start {
            return self.set_error(gl::INVALID_VALUE);
        }
        self.draw_elements(mode, indices);
    }

    /// GL_INVALID_OPERATION (and `true`) when an enabled array reads a mapped buffer.
    fn drawing_from_mapped(&mut self) -> bool {
        let mapped = self.client.reads_mapped(&self.buffers);
        if mapped {
            self.set_error(gl::INVALID_OPERATION);
        }
        mapped
    }

    /// glArrayElement(i) from `arrays`: the element's edge flag, colour, normal and vertex;
    /// elements beyond an array's data are skipped.
    pub fn array_element_from(&mut self, i: usize, arrays: &ClientArrays) {
        let (e, c, n, v) = element(i, arrays);
        for (u, a) in arrays.tex_coords.iter().enumerate() {
            if let Some(t) = a.and_then(|a| a.element::<false>(i)) {
                let unit = gl::TEXTURE0 + u as u32;
                self.multi_tex_coord4(unit, t[0] as f32, t[1] as f32, t[2] as f32, t[3] as f32);
            }
        }
        if let Some(e) = e {
            self.edge_flag(e);
        }
        if let Some(c) = c {
            self.color4(c[0] as f32, c[1] as f32, c[2] as f32, c[3] as f32);
        }
        if let Some(n) = n {
            self.normal3(n[0], n[1], n[2]);
        }
        if let Some(v) = v {
            self.vertex4(v[0], v[1], v[2], v[3]);
        }
    }

    /// The elements `indices` between glBegin(mode) and glEnd. While a list is being compiled
    /// each goes through [`Context::array_element_from`] (so the list records the calls);
    /// otherwise the edge flag, colour, normal and vertex take effect directly, as those calls
    /// would.
    fn draw_indices(
        &mut self,
        mode: u32,
        indices: impl Iterator<Item = usize>,
        arrays: &ClientArrays,
    ) {
        if self.compiling.is_some() {
            // Recorded as one draw (refused as a whole when the list is called inside
            // glBegin/glEnd), then run now under GL_COMPILE_AND_EXECUTE.
            let indices: Vec<usize> = indices.collect();
            self.record_draw(|c| {
                c.begin(mode);
                for &i in &indices {
                    c.array_element_from(i, arrays);
                }
                c.end();
            });
            if self.compiling.as_ref().is_some_and(|c| c.execute) {
                let compiling = self.compiling.take();
                if self.begin.is_some() {
                    self.set_error(gl::INVALID_OPERATION);
                } else {
                    self.draw_indices(mode, indices.into_iter(), arrays);
                }
                self.compiling = compiling;
            }
            return;
        }
        self.begin(mode);
        if let Some(fast) = FloatArrays::new(arrays) {
            self.vertices.reserve(indices.size_hint().0);
            for i in indices {
                fast.element(self, i);
            }
        } else {
            for i in indices {
                let (e, c, n, v) = element(i, arrays);
                for (u, a) in arrays.tex_coords.iter().enumerate() {
                    if let Some(t) = a.and_then(|a| a.element::<false>(i)) {
                        self.tex.units[u].current = t.map(|x| x as f32);
                    }
                }
                if let Some(e) = e {
                    self.edge_flag = e;
                }
                if let Some(c) = c {
                    self.set_color(c.map(|x| x as f32));
                }
                if let Some(n) = n {
                    self.normal = crate::math::vec3(n[0], n[1], n[2]);
                }
                if let Some(v) = v {
                    self.push_vertex(v[0], v[1], v[2], v[3]);
                }
            }
        }
        self.end();
    }

    fn check_draw(&mut self, mode: u32, count: i64) -> bool {
        if !(gl::POINTS..=gl::POLYGON).contains(&mode) {
            self.set_error(gl::INVALID_ENUM);
            return false;
        }
        if count < 0 {
            self.set_error(gl::INVALID_VALUE);
            return false;
        }
        // While a list is compiled the draw is recorded; inside glBegin/glEnd it is refused
        // when it runs.
        if self.begin.is_some() && self.compiling.is_none() {
            self.set_error(gl::INVALID_OPERATION);
            return false;
        }
        true
    }

    /// glDrawArrays(mode, first, count) from `arrays`.
    pub fn draw_arrays_from(&mut self, mode: u32, first: i32, count: i32, arrays: &ClientArrays) {
        if first < 0 {
            return self.set_error(gl::INVALID_VALUE);
        }
        if !self.check_draw(mode, count.into()) {
            return;
        }
        let first = first as usize;
        let range = first..first + count as usize;
        if let Some(fast) = self.drawable_floats(arrays, range.end.checked_sub(1)) {
            return self.draw_float_arrays(mode, &fast, |i| first + i, range.len());
        }
        self.draw_indices(mode, range, arrays);
    }

    /// glDrawElements(mode, indices) from `arrays`.
    pub fn draw_elements_from(&mut self, mode: u32, indices: &[u32], arrays: &ClientArrays) {
        if !self.check_draw(mode, indices.len() as i64) {
            return;
        }
        let last = indices.iter().max().map(|&i| i as usize);
        if let Some(fast) = self.drawable_floats(arrays, last) {
            return self.draw_float_arrays(mode, &fast, |i| indices[i] as usize, indices.len());
        }
        self.draw_indices(mode, indices.iter().map(|&i| i as usize), arrays);
    }

    /// The float arrays of a draw whose elements reach up to `last`, when it can be drawn
    /// straight from them: not compiled into a list, in render mode, every element there.
    fn drawable_floats<'a>(
        &self,
        arrays: &ClientArrays<'a>,
        last: Option<usize>,
    ) -> Option<FloatArrays<'a>> {
        if self.compiling.is_some() || self.render_mode != gl::RENDER {
            return None;
        }
        FloatArrays::new(arrays).filter(|f| f.holds(last))
    }

    /// Draws elements `element(0..count)` of float arrays that hold them all: what glBegin,
    /// each element's calls and glEnd do, the vertices made from the arrays as vertex
    /// processing reads them (none stored).
    fn draw_float_arrays(
        &mut self,
        mode: u32,
        arrays: &FloatArrays,
        element: impl Fn(usize) -> usize + Sync,
        count: usize,
    ) {
        let source = ArrayVertices {
            arrays,
            element,
            count,
            current: crate::pipeline::Vertex {
                position: crate::math::vec4(0.0, 0.0, 0.0, 1.0),
                color: self.color,
                normal: self.normal,
                edge_flag: self.edge_flag,
                tex: self.tex_coords(),
            },
        };
        self.begin(mode);
        let Some(m) = self.begin else {
            return;
        };
        // The current attributes as the last element leaves them (glColor inside glBegin
        // marks the primitive for colour material, as the calls would).
        if let Some(last) = count.checked_sub(1).map(|i| source.vertex(i)) {
            for (u, a) in arrays.tex_coords.iter().enumerate() {
                if a.is_some() {
                    self.tex.units[u].current = last.tex[u];
                }
            }
            if arrays.color.is_some() {
                self.set_color(last.color);
            }
            if arrays.normal.is_some() {
                self.normal = last.normal;
            }
        }
        self.begin = None;
        self.draw_from(m, &source);
        if self.color_in_begin {
            self.color_in_begin = false;
            self.track_color_material();
        }
    }
}

/// The common case read without a per-element type dispatch: every enabled array holds GLfloat
/// and there is no edge-flag array. Each array is (data, step, components).
struct FloatArrays<'a> {
    tex_coords: [Option<(&'a [f32], usize, usize)>; MAX_TEXTURE_UNITS],
    color: Option<(&'a [f32], usize, usize)>,
    normal: Option<(&'a [f32], usize, usize)>,
    vertex: Option<(&'a [f32], usize, usize)>,
}

impl<'a> FloatArrays<'a> {
    fn new(arrays: &ClientArrays<'a>) -> Option<FloatArrays<'a>> {
        if arrays.edge_flag.is_some() {
            return None;
        }
        fn float<'a>(a: Option<ClientArray<'a>>) -> Option<Option<(&'a [f32], usize, usize)>> {
            match a {
                None => Some(None),
                Some(ClientArray {
                    size,
                    stride,
                    data: ArrayData::F32(d),
                }) => {
                    let n = size.min(4);
                    Some(Some((d, if stride == 0 { size } else { stride }, n)))
                }
                Some(_) => None,
            }
        }
        let t = &arrays.tex_coords;
        Some(FloatArrays {
            tex_coords: [float(t[0])?, float(t[1])?, float(t[2])?, float(t[3])?],
            color: float(arrays.color)?,
            normal: float(arrays.normal)?,
            vertex: float(arrays.vertex)?,
        })
    }

    /// Whether there is a vertex array and every enabled array holds element `last` (and so
    /// every element before it); `None`, no element, is held.
    fn holds(&self, last: Option<usize>) -> bool {
        let Some(last) = last else {
            return true;
        };
        let holds = |a: &Option<(&[f32], usize, usize)>| a.is_none_or(|a| get(a, last).is_some());
        self.vertex.is_some()
            && holds(&self.vertex)
            && holds(&self.color)
            && holds(&self.normal)
            && self.tex_coords.iter().all(holds)
    }

    /// Element `i` of each array (skipped where the array is too short), with the effect of
    /// glColor, glNormal and glVertex between glBegin and glEnd.
    #[inline(always)]
    fn element(&self, c: &mut Context, i: usize) {
        for (u, a) in self.tex_coords.iter().enumerate() {
            if let Some(t) = a.and_then(|a| get(a, i)) {
                c.tex.units[u].current = t;
            }
        }
        if let Some(col) = self.color.and_then(|a| get(a, i)) {
            c.set_color(col);
        }
        if let Some(n) = self.normal.and_then(|a| get(a, i)) {
            c.normal = crate::math::vec3(n[0].into(), n[1].into(), n[2].into());
        }
        if let Some(v) = self.vertex.and_then(|a| get(a, i)) {
            c.push_vertex(v[0].into(), v[1].into(), v[2].into(), v[3].into());
        }
    }
}

/// Element `i` of a float array (data, step, components), z = 0 and w = 1 filled in; `None`
/// where the array is too short (or its size is not 1 to 4).
#[inline(always)]
fn get((d, step, n): (&[f32], usize, usize), i: usize) -> Option<[f32; 4]> {
    let start = i.checked_mul(step)?;
    let d = d.get(start..start.checked_add(n)?)?;
    // One arm per size: fixed-size moves, not a call to memcpy for every attribute.
    Some(match *d {
        [x] => [x, 0.0, 0.0, 1.0],
        [x, y] => [x, y, 0.0, 1.0],
        [x, y, z] => [x, y, z, 1.0],
        [x, y, z, w] => [x, y, z, w],
        _ => return None,
    })
}

/// The vertices of a draw from float arrays that hold all its elements: vertex `i` is element
/// `element(i)` over the attributes current when the draw began, made when it is asked for.
struct ArrayVertices<'a, F> {
    arrays: &'a FloatArrays<'a>,
    element: F,
    count: usize,
    current: crate::pipeline::Vertex,
}

impl<F: Fn(usize) -> usize + Sync> crate::pipeline::VertexSource for ArrayVertices<'_, F> {
    fn count(&self) -> usize {
        self.count
    }

    #[inline(always)]
    fn vertex(&self, i: usize) -> crate::pipeline::Vertex {
        // Every element is there ([`FloatArrays::holds`]): `get` finds each one.
        let (i, a) = ((self.element)(i), self.arrays);
        let mut v = self.current;
        for (u, t) in a.tex_coords.iter().enumerate() {
            if let Some(t) = t.and_then(|t| get(t, i)) {
                v.tex[u] = t;
            }
        }
        if let Some(c) = a.color.and_then(|c| get(c, i)) {
            v.color = Context::clamped_color(c);
        }
        if let Some(n) = a.normal.and_then(|n| get(n, i)) {
            v.normal = crate::math::vec3(n[0].into(), n[1].into(), n[2].into());
        }
        if let Some(p) = a.vertex.and_then(|p| get(p, i)) {
            v.position = crate::math::vec4(p[0].into(), p[1].into(), p[2].into(), p[3].into());
        }
        v
    }

    fn edge_flag(&self, _: usize) -> bool {
        self.current.edge_flag
    }
}

/// Element `i`'s edge flag, colour (normalized), normal (normalized) and vertex (z = 0,
/// w = 1 filled in), each `None` when its array is off or too short.
#[inline(always)]
fn element(i: usize, arrays: &ClientArrays) -> Element {
    let e = arrays
        .edge_flag
        .and_then(|a| a.element::<false>(i))
        .map(|f| f[0] != 0.0);
    let c = arrays.color.and_then(|a| a.element::<true>(i));
    let n = arrays.normal.and_then(|a| a.element::<true>(i));
    let v = arrays.vertex.and_then(|a| a.element::<false>(i));
    (e, c, n, v)
}

type Element = (
    Option<bool>,
    Option<[f64; 4]>,
    Option<[f64; 4]>,
    Option<[f64; 4]>,
);
