//! Vertex arrays (OpenGL 1.5 §2.8): glDrawArrays and glDrawElements behave as if each element
//! were sent with glColor, glNormal and glVertex between glBegin and glEnd — and that is how
//! they run here, so display lists compile them as the specification says (the dereferenced
//! vertices are stored, not the arrays). The client arrays are borrowed slices, which is what
//! glVertexPointer and friends become in Rust; the C ABI builds them from its pointers.

use super::consts as gl;
use super::Context;

/// One array's data, as the GL types glVertexPointer and friends accept.
#[derive(Clone, Copy, Debug)]
pub enum ArrayData<'a> {
    /// GL_FLOAT.
    F32(&'a [f32]),
    /// GL_DOUBLE.
    F64(&'a [f64]),
    /// GL_INT.
    I32(&'a [i32]),
    /// GL_UNSIGNED_BYTE (colours map 0..255 to 0..1).
    U8(&'a [u8]),
}

/// A client array: `size` components per element, elements `stride` components apart
/// (0: tightly packed).
#[derive(Clone, Copy, Debug)]
pub struct ClientArray<'a> {
    /// Components per element (2–4 for vertices, 3 for normals, 3–4 for colours).
    pub size: usize,
    /// Distance between elements in components; 0 means `size`.
    pub stride: usize,
    /// The data.
    pub data: ArrayData<'a>,
}

impl ClientArray<'_> {
    /// Element `i` as f64 components (colours normalized for unsigned bytes); `None` when the
    /// element lies beyond the data.
    fn element(&self, i: usize, normalize: bool) -> Option<[f64; 4]> {
        let step = if self.stride == 0 {
            self.size
        } else {
            self.stride
        };
        let n = self.size.min(4);
        let start = i.checked_mul(step)?;
        let end = start.checked_add(n)?;
        let mut out = [0.0, 0.0, 0.0, 1.0];
        // One match per element, then a plain loop over its components.
        fn fill<T: Copy>(out: &mut [f64; 4], d: &[T], f: impl Fn(T) -> f64) {
            for (o, &x) in out.iter_mut().zip(d) {
                *o = f(x);
            }
        }
        match self.data {
            ArrayData::F32(d) => fill(&mut out, d.get(start..end)?, f64::from),
            ArrayData::F64(d) => fill(&mut out, d.get(start..end)?, |x| x),
            ArrayData::I32(d) => fill(&mut out, d.get(start..end)?, f64::from),
            ArrayData::U8(d) => {
                let divisor = if normalize { 255.0 } else { 1.0 };
                fill(&mut out, d.get(start..end)?, |x| f64::from(x) / divisor)
            }
        }
        Some(out)
    }
}

/// The enabled client arrays (glEnableClientState).
#[derive(Clone, Copy, Debug, Default)]
pub struct ClientArrays<'a> {
    /// GL_VERTEX_ARRAY.
    pub vertex: Option<ClientArray<'a>>,
    /// GL_COLOR_ARRAY.
    pub color: Option<ClientArray<'a>>,
    /// GL_NORMAL_ARRAY.
    pub normal: Option<ClientArray<'a>>,
}

impl Context {
    /// glArrayElement(i): the element's colour, normal and vertex; elements beyond an array's
    /// data are skipped.
    pub fn array_element(&mut self, i: usize, arrays: &ClientArrays) {
        let (c, n, v) = element(i, arrays);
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
    /// each goes through [`Context::array_element`] (so the list records the calls); otherwise
    /// the colour, normal and vertex take effect directly, as those calls would.
    fn draw_indices(
        &mut self,
        mode: u32,
        indices: impl Iterator<Item = usize>,
        arrays: &ClientArrays,
    ) {
        self.begin(mode);
        if self.compiling.is_some() {
            for i in indices {
                self.array_element(i, arrays);
            }
        } else {
            for i in indices {
                let (c, n, v) = element(i, arrays);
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
        if self.begin.is_some() {
            self.set_error(gl::INVALID_OPERATION);
            return false;
        }
        true
    }

    /// glDrawArrays(mode, first, count).
    pub fn draw_arrays(&mut self, mode: u32, first: i32, count: i32, arrays: &ClientArrays) {
        if first < 0 {
            return self.set_error(gl::INVALID_VALUE);
        }
        if !self.check_draw(mode, count.into()) {
            return;
        }
        let first = first as usize;
        self.draw_indices(mode, first..first + count as usize, arrays);
    }

    /// glDrawElements(mode, indices).
    pub fn draw_elements(&mut self, mode: u32, indices: &[u32], arrays: &ClientArrays) {
        if !self.check_draw(mode, indices.len() as i64) {
            return;
        }
        self.draw_indices(mode, indices.iter().map(|&i| i as usize), arrays);
    }

    /// glDrawRangeElements(mode, start, end, indices) (OpenGL 1.2): glDrawElements with the
    /// promise that every index lies in [start, end]; GL_INVALID_VALUE when end < start.
    /// Indices outside the range are drawn all the same (the result is undefined; this is
    /// what Mesa does).
    pub fn draw_range_elements(
        &mut self,
        mode: u32,
        start: u32,
        end: u32,
        indices: &[u32],
        arrays: &ClientArrays,
    ) {
        if end < start {
            return self.set_error(gl::INVALID_VALUE);
        }
        self.draw_elements(mode, indices, arrays);
    }
}

/// Element `i`'s colour (normalized), normal and vertex (z = 0, w = 1 filled in), each `None`
/// when its array is off or too short.
fn element(i: usize, arrays: &ClientArrays) -> ColorNormalVertex {
    let c = arrays.color.and_then(|a| a.element(i, true));
    let n = arrays.normal.and_then(|a| a.element(i, false));
    let v = arrays.vertex.and_then(|a| a.element(i, false));
    (c, n, v)
}

type ColorNormalVertex = (Option<[f64; 4]>, Option<[f64; 4]>, Option<[f64; 4]>);

#[cfg(test)]
mod tests {
    use super::*;

    fn setup(c: &mut Context) {
        c.matrix_mode(gl::PROJECTION);
        c.glu_ortho_2d(0.0, 16.0, 0.0, 16.0);
    }

    #[test]
    fn arrays_draw_like_immediate_mode() {
        let pos: [f32; 8] = [1.0, 1.0, 15.0, 1.0, 15.0, 15.0, 1.0, 15.0];
        let col: [u8; 12] = [255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 0];
        let arrays = ClientArrays {
            vertex: Some(ClientArray {
                size: 2,
                stride: 0,
                data: ArrayData::F32(&pos),
            }),
            color: Some(ClientArray {
                size: 3,
                stride: 0,
                data: ArrayData::U8(&col),
            }),
            normal: None,
        };
        let mut a = Context::new(16, 16).unwrap();
        setup(&mut a);
        a.draw_arrays(gl::QUADS, 0, 4, &arrays);
        let mut b = Context::new(16, 16).unwrap();
        setup(&mut b);
        b.begin(gl::QUADS);
        for k in 0..4 {
            b.color3ub(col[3 * k], col[3 * k + 1], col[3 * k + 2]);
            b.vertex2(f64::from(pos[2 * k]), f64::from(pos[2 * k + 1]));
        }
        b.end();
        assert_eq!(a.framebuffer().color, b.framebuffer().color);
        // Indexed: the same quad as two triangles.
        let mut e = Context::new(16, 16).unwrap();
        setup(&mut e);
        e.draw_elements(gl::TRIANGLES, &[0, 1, 2, 0, 2, 3, 99], &arrays);
        assert_eq!(e.get_error(), gl::NO_ERROR);
        assert!(e.framebuffer().color.get(8, 8).unwrap().r > 0);
        // Errors.
        e.draw_arrays(gl::QUADS, 0, -1, &arrays);
        assert_eq!(e.get_error(), gl::INVALID_VALUE);
        e.draw_arrays(77, 0, 4, &arrays);
        assert_eq!(e.get_error(), gl::INVALID_ENUM);
    }

    #[test]
    fn lists_keep_the_dereferenced_vertices() {
        let mut pos = vec![1.0f64, 1.0, 0.0, 15.0, 1.0, 0.0, 8.0, 15.0, 0.0];
        let mut c = Context::new(16, 16).unwrap();
        setup(&mut c);
        c.new_list(1, gl::COMPILE);
        c.draw_arrays(
            gl::TRIANGLES,
            0,
            3,
            &ClientArrays {
                vertex: Some(ClientArray {
                    size: 3,
                    stride: 0,
                    data: ArrayData::F64(&pos),
                }),
                ..ClientArrays::default()
            },
        );
        c.end_list();
        pos.iter_mut().for_each(|v| *v = -100.0); // changing the array afterwards changes nothing
        c.call_list(1);
        assert!(c.framebuffer().color.get(8, 5).unwrap().r > 0);
        assert_eq!(c.get_error(), gl::NO_ERROR);
    }
}
