//! Vertex arrays (OpenGL 1.5 §2.8): glDrawArrays and glDrawElements behave as if each element
//! were sent with glEdgeFlag, glColor, glNormal and glVertex between glBegin and glEnd — and
//! that is how they run here, so display lists compile them as the specification says (the
//! dereferenced vertices are stored, not the arrays).
//!
//! The client state is the context's: glVertexPointer and friends ([`Context::array_pointer`],
//! [`Context::interleaved_arrays`]) record where each array is — in memory the context shares
//! ([`ArraySource::Shared`]) or, for the C ABI, at a raw address the program promises stays
//! valid ([`ArraySource::raw`]) — and glEnableClientState switches them on; glDrawArrays,
//! glDrawElements and glArrayElement read them. Every GL type is read (byte to double), with
//! any stride; colours and normals of integer types are normalized as glColor and glNormal
//! normalize them. [`ClientArrays`] is the same as borrowed slices, for Rust code that has its
//! arrays at hand (`draw_arrays_from` and friends).

use std::sync::Arc;

use super::consts as gl;
use super::forms::Component;
use super::Context;
use crate::pipeline::MAX_TEXTURE_UNITS;

/// One array's data, as the GL types glVertexPointer and friends accept.
#[derive(Clone, Copy, Debug)]
pub enum ArrayData<'a> {
    /// GL_BYTE.
    I8(&'a [i8]),
    /// GL_UNSIGNED_BYTE (also GLboolean edge flags).
    U8(&'a [u8]),
    /// GL_SHORT.
    I16(&'a [i16]),
    /// GL_UNSIGNED_SHORT.
    U16(&'a [u16]),
    /// GL_INT.
    I32(&'a [i32]),
    /// GL_UNSIGNED_INT.
    U32(&'a [u32]),
    /// GL_FLOAT.
    F32(&'a [f32]),
    /// GL_DOUBLE.
    F64(&'a [f64]),
}

/// A client array: `size` components per element, elements `stride` components apart
/// (0: tightly packed).
#[derive(Clone, Copy, Debug)]
pub struct ClientArray<'a> {
    /// Components per element (2–4 for vertices, 3 for normals, 3–4 for colours, 1 for edge
    /// flags).
    pub size: usize,
    /// Distance between elements in components; 0 means `size`.
    pub stride: usize,
    /// The data.
    pub data: ArrayData<'a>,
}

impl ClientArray<'_> {
    /// Element `i` as f64 components, normalized for integer types when `NORMALIZE` (colours,
    /// normals); `None` when the element lies beyond the data.
    #[inline]
    fn element<const NORMALIZE: bool>(&self, i: usize) -> Option<[f64; 4]> {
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
        #[inline(always)]
        fn fill<T: Component, const NORMALIZE: bool>(out: &mut [f64; 4], d: &[T]) {
            if NORMALIZE {
                for (o, &x) in out.iter_mut().zip(d) {
                    *o = x.normalized();
                }
            } else {
                for (o, &x) in out.iter_mut().zip(d) {
                    *o = x.coordinate();
                }
            }
        }
        match self.data {
            ArrayData::I8(d) => fill::<_, NORMALIZE>(&mut out, d.get(start..end)?),
            ArrayData::U8(d) => fill::<_, NORMALIZE>(&mut out, d.get(start..end)?),
            ArrayData::I16(d) => fill::<_, NORMALIZE>(&mut out, d.get(start..end)?),
            ArrayData::U16(d) => fill::<_, NORMALIZE>(&mut out, d.get(start..end)?),
            ArrayData::I32(d) => fill::<_, NORMALIZE>(&mut out, d.get(start..end)?),
            ArrayData::U32(d) => fill::<_, NORMALIZE>(&mut out, d.get(start..end)?),
            ArrayData::F32(d) => fill::<_, NORMALIZE>(&mut out, d.get(start..end)?),
            ArrayData::F64(d) => fill::<_, NORMALIZE>(&mut out, d.get(start..end)?),
        }
        Some(out)
    }
}

/// The enabled client arrays, borrowed.
#[derive(Clone, Copy, Debug, Default)]
pub struct ClientArrays<'a> {
    /// GL_VERTEX_ARRAY.
    pub vertex: Option<ClientArray<'a>>,
    /// GL_COLOR_ARRAY.
    pub color: Option<ClientArray<'a>>,
    /// GL_NORMAL_ARRAY.
    pub normal: Option<ClientArray<'a>>,
    /// GL_EDGE_FLAG_ARRAY (one GLboolean per element).
    pub edge_flag: Option<ClientArray<'a>>,
    /// GL_TEXTURE_COORD_ARRAY of each texture unit (1–4 per element).
    pub tex_coords: [Option<ClientArray<'a>>; MAX_TEXTURE_UNITS],
}

/// The client arrays of the context's state.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Array {
    /// GL_VERTEX_ARRAY.
    Vertex,
    /// GL_NORMAL_ARRAY.
    Normal,
    /// GL_COLOR_ARRAY.
    Color,
    /// GL_EDGE_FLAG_ARRAY.
    EdgeFlag,
    /// GL_TEXTURE_COORD_ARRAY of glClientActiveTexture's unit.
    TexCoord,
}

impl Array {
    /// The five, in this order.
    pub const ALL: [Array; 5] = [
        Array::Vertex,
        Array::Normal,
        Array::Color,
        Array::EdgeFlag,
        Array::TexCoord,
    ];

    /// The array of a glEnableClientState enum.
    pub fn from_gl(array: u32) -> Option<Array> {
        Some(match array {
            gl::VERTEX_ARRAY => Array::Vertex,
            gl::NORMAL_ARRAY => Array::Normal,
            gl::COLOR_ARRAY => Array::Color,
            gl::EDGE_FLAG_ARRAY => Array::EdgeFlag,
            gl::TEXTURE_COORD_ARRAY => Array::TexCoord,
            _ => return None,
        })
    }

    /// The sizes and types the array's pointer call accepts (OpenGL 1.5 table 2.4).
    fn accepts(self, size: i32, kind: u32) -> (bool, bool) {
        let (sizes, kinds): (&[i32], &[u32]) = match self {
            Array::Vertex => (&[2, 3, 4], &[gl::SHORT, gl::INT, gl::FLOAT, gl::DOUBLE]),
            Array::Normal => (&[3], &[gl::BYTE, gl::SHORT, gl::INT, gl::FLOAT, gl::DOUBLE]),
            Array::Color => (
                &[3, 4],
                &[
                    gl::BYTE,
                    gl::UNSIGNED_BYTE,
                    gl::SHORT,
                    gl::UNSIGNED_SHORT,
                    gl::INT,
                    gl::UNSIGNED_INT,
                    gl::FLOAT,
                    gl::DOUBLE,
                ],
            ),
            Array::EdgeFlag => (&[1], &[gl::UNSIGNED_BYTE]),
            Array::TexCoord => (&[1, 2, 3, 4], &[gl::SHORT, gl::INT, gl::FLOAT, gl::DOUBLE]),
        };
        (sizes.contains(&size), kinds.contains(&kind))
    }
}

/// Where a client array's bytes are.
#[derive(Clone, Debug)]
pub enum ArraySource {
    /// Bytes the context shares (a Rust program's arrays).
    Shared(Arc<[u8]>),
    /// A program's own memory, at this address (see [`ArraySource::raw`]).
    Raw(RawAddress),
    /// This many bytes into the buffer bound to GL_ARRAY_BUFFER when the pointer call is
    /// made: what a C program's pointer means while a buffer is bound; the call records it
    /// as [`ArraySource::Buffer`].
    Offset(usize),
    /// Buffer object `.0` from byte `.1` on ([`crate::gl::Context::bind_buffer`]), read as
    /// the buffer is at draw time.
    Buffer(u32, usize),
}

/// A raw address a C program gave as an array pointer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RawAddress(*const u8);

// SAFETY: the address is only read while drawing, under the contract of `ArraySource::raw`,
// on the thread the program draws from.
unsafe impl Send for RawAddress {}
// SAFETY: as above; it is never written through.
unsafe impl Sync for RawAddress {}

impl ArraySource {
    /// The array at `p`, as a C program passes it to glVertexPointer.
    ///
    /// # Safety
    /// Every element a later draw reads from this array (while it is set) must be readable at
    /// `p`, as the OpenGL specification requires of a program's arrays.
    pub unsafe fn raw(p: *const u8) -> ArraySource {
        ArraySource::Raw(RawAddress(p))
    }

    /// The address of the first byte (what glGetPointerv returns): the offset for a buffer's.
    pub fn address(&self) -> *const u8 {
        match self {
            ArraySource::Shared(b) => b.as_ptr(),
            ArraySource::Raw(a) => a.0,
            ArraySource::Offset(o) | ArraySource::Buffer(_, o) => *o as *const u8,
        }
    }

    /// This source as a pointer call made while buffer `bound` is bound to GL_ARRAY_BUFFER
    /// records it: an address or offset becomes an offset into that buffer (a Rust program's
    /// shared data stays its own).
    fn bound_to(self, bound: u32) -> ArraySource {
        match self {
            ArraySource::Raw(a) if bound != 0 => ArraySource::Buffer(bound, a.0 as usize),
            ArraySource::Offset(o) if bound != 0 => ArraySource::Buffer(bound, o),
            // An offset with no buffer bound is an address of nothing: null.
            ArraySource::Offset(_) => ArraySource::Raw(RawAddress(std::ptr::null())),
            other => other,
        }
    }

    /// The source `offset` bytes further on.
    fn advanced(&self, offset: usize) -> ArraySource {
        match self {
            ArraySource::Shared(b) => {
                ArraySource::Shared(b.get(offset.min(b.len())..).unwrap_or(&[]).into())
            }
            // The offset stays inside the program's block, which the caller vouched for.
            ArraySource::Raw(a) => ArraySource::Raw(RawAddress(a.0.wrapping_add(offset))),
            ArraySource::Offset(o) => ArraySource::Offset(o.saturating_add(offset)),
            ArraySource::Buffer(n, o) => ArraySource::Buffer(*n, o.saturating_add(offset)),
        }
    }
}

macro_rules! shared_from {
    ($($t:ty),*) => {$(
        impl From<&[$t]> for ArraySource {
            /// A shared copy of `data`, in the machine's byte order (as C would lay it out).
            fn from(data: &[$t]) -> ArraySource {
                ArraySource::Shared(data.iter().flat_map(|v| v.to_ne_bytes()).collect())
            }
        }
    )*};
}
shared_from!(i8, u8, i16, u16, i32, u32, f32, f64);

/// A client array as a pointer call set it.
#[derive(Clone, Debug)]
pub struct ArrayPointer {
    /// Components per element.
    pub size: usize,
    /// The component type (GL_FLOAT, …).
    pub kind: u32,
    /// Bytes from one element to the next.
    pub stride: usize,
    /// The stride as the pointer call gave it (0: tightly packed), which glGet reports.
    pub given_stride: usize,
    /// The data.
    pub source: ArraySource,
}

/// The arrays of the client state: vertex, normal, colour, edge flag, then each texture unit's
/// coordinates.
const SLOTS: usize = 4 + MAX_TEXTURE_UNITS;

/// The slot of texture unit 0's coordinates.
const TEX_SLOT: usize = Array::TexCoord as usize;

/// The client-array state: each array's pointer and whether it is enabled.
#[derive(Clone, Debug, Default)]
pub(crate) struct ClientState {
    pointers: [Option<ArrayPointer>; SLOTS],
    enabled: [bool; SLOTS],
    /// GL_ARRAY_BUFFER_BINDING.
    pub(crate) array_buffer: u32,
    /// GL_ELEMENT_ARRAY_BUFFER_BINDING.
    pub(crate) element_buffer: u32,
    /// GL_PIXEL_PACK_BUFFER_BINDING (GL_ARB_pixel_buffer_object).
    pub(crate) pack_buffer: u32,
    /// GL_PIXEL_UNPACK_BUFFER_BINDING.
    pub(crate) unpack_buffer: u32,
}

/// Bytes of one component of `kind`.
fn type_size(kind: u32) -> Option<usize> {
    Some(match kind {
        gl::BYTE | gl::UNSIGNED_BYTE => 1,
        gl::SHORT | gl::UNSIGNED_SHORT => 2,
        gl::INT | gl::UNSIGNED_INT | gl::FLOAT => 4,
        gl::DOUBLE => 8,
        _ => return None,
    })
}

impl Context {
    /// The slot of `array` in the client state: GL_TEXTURE_COORD_ARRAY is glClientActiveTexture's
    /// unit's.
    fn slot(&self, array: Array) -> usize {
        match array {
            Array::TexCoord => TEX_SLOT + self.tex.client_active,
            a => a as usize,
        }
    }

    /// glVertexPointer, glNormalPointer, glColorPointer, glEdgeFlagPointer and
    /// glTexCoordPointer: where `array` is (`stride` in bytes, 0: tightly packed).
    /// GL_INVALID_VALUE for a size the array does not take or a negative stride,
    /// GL_INVALID_ENUM for a type it does not take.
    pub fn array_pointer(
        &mut self,
        array: Array,
        size: i32,
        kind: u32,
        stride: i32,
        source: ArraySource,
    ) {
        if self.refused_in_begin() {
            return;
        }
        let (size_ok, kind_ok) = array.accepts(size, kind);
        if !size_ok || stride < 0 {
            return self.set_error(gl::INVALID_VALUE);
        }
        if !kind_ok {
            return self.set_error(gl::INVALID_ENUM);
        }
        let size = size as usize;
        let given_stride = stride as usize;
        let stride = if stride == 0 {
            size * type_size(kind).unwrap_or(1)
        } else {
            stride as usize
        };
        let slot = self.slot(array);
        let source = source.bound_to(self.client.array_buffer);
        self.client.pointers[slot] = Some(ArrayPointer {
            size,
            kind,
            stride,
            given_stride,
            source,
        });
    }

    /// glEnableClientState(array) / glDisableClientState(array); GL_INVALID_ENUM for a name
    /// that is no array.
    pub fn client_state(&mut self, array: u32, on: bool) {
        if self.refused_in_begin() {
            return;
        }
        match Array::from_gl(array) {
            Some(a) => {
                let slot = self.slot(a);
                self.client.enabled[slot] = on
            }
            None => self.set_error(gl::INVALID_ENUM),
        }
    }

    /// glEnableClientState(array).
    pub fn enable_client_state(&mut self, array: u32) {
        self.client_state(array, true);
    }

    /// glDisableClientState(array).
    pub fn disable_client_state(&mut self, array: u32) {
        self.client_state(array, false);
    }

    /// Whether client array `array` is enabled (glIsEnabled of an array name).
    pub fn client_state_enabled(&self, array: Array) -> bool {
        self.client.enabled[self.slot(array)]
    }

    /// glGetPointerv(pname): the address an array pointer call gave (null when unset);
    /// GL_INVALID_ENUM for a name that is no pointer.
    pub fn get_pointer(&mut self, pname: u32) -> Option<*const u8> {
        if self.refused_in_begin() {
            return None;
        }
        let array = match pname {
            gl::VERTEX_ARRAY_POINTER => Array::Vertex,
            gl::NORMAL_ARRAY_POINTER => Array::Normal,
            gl::COLOR_ARRAY_POINTER => Array::Color,
            gl::EDGE_FLAG_ARRAY_POINTER => Array::EdgeFlag,
            gl::TEXTURE_COORD_ARRAY_POINTER => Array::TexCoord,
            gl::FEEDBACK_BUFFER_POINTER => return Some(self.feedback_client() as *const u8),
            gl::SELECTION_BUFFER_POINTER => return Some(self.select_client() as *const u8),
            _ => {
                self.set_error(gl::INVALID_ENUM);
                return None;
            }
        };
        Some(
            self.client.pointers[self.slot(array)]
                .as_ref()
                .map_or(std::ptr::null(), |p| p.source.address()),
        )
    }

    /// The vertex-array state glGet reports (OpenGL 1.3 table 6.6): each array's enable,
    /// size, type and stride (the texture coordinates' of glClientActiveTexture's unit); the
    /// defaults (4, GL_FLOAT, 0) for an array never pointed; `None` for another name.
    pub(crate) fn array_state(&self, pname: u32) -> Option<Vec<f64>> {
        let pointer = |a: Array| self.client.pointers[self.slot(a)].as_ref();
        let size = |a: Array| pointer(a).map_or(4.0, |p| p.size as f64);
        let kind = |a: Array| f64::from(pointer(a).map_or(gl::FLOAT, |p| p.kind));
        let stride = |a: Array| pointer(a).map_or(0.0, |p| p.given_stride as f64);
        let buffer = |a: Array| match pointer(a).map(|p| &p.source) {
            Some(ArraySource::Buffer(n, _)) => f64::from(*n),
            _ => 0.0,
        };
        Some(vec![match pname {
            gl::VERTEX_ARRAY
            | gl::NORMAL_ARRAY
            | gl::COLOR_ARRAY
            | gl::EDGE_FLAG_ARRAY
            | gl::TEXTURE_COORD_ARRAY => {
                f64::from(u8::from(self.client_state_enabled(Array::from_gl(pname)?)))
            }
            gl::VERTEX_ARRAY_SIZE => size(Array::Vertex),
            gl::VERTEX_ARRAY_TYPE => kind(Array::Vertex),
            gl::VERTEX_ARRAY_STRIDE => stride(Array::Vertex),
            gl::NORMAL_ARRAY_TYPE => kind(Array::Normal),
            gl::NORMAL_ARRAY_STRIDE => stride(Array::Normal),
            gl::COLOR_ARRAY_SIZE => size(Array::Color),
            gl::COLOR_ARRAY_TYPE => kind(Array::Color),
            gl::COLOR_ARRAY_STRIDE => stride(Array::Color),
            gl::TEXTURE_COORD_ARRAY_SIZE => size(Array::TexCoord),
            gl::TEXTURE_COORD_ARRAY_TYPE => kind(Array::TexCoord),
            gl::TEXTURE_COORD_ARRAY_STRIDE => stride(Array::TexCoord),
            gl::EDGE_FLAG_ARRAY_STRIDE => stride(Array::EdgeFlag),
            gl::ARRAY_BUFFER_BINDING => f64::from(self.client.array_buffer),
            gl::ELEMENT_ARRAY_BUFFER_BINDING => f64::from(self.client.element_buffer),
            gl::PIXEL_PACK_BUFFER_BINDING => f64::from(self.client.pack_buffer),
            gl::PIXEL_UNPACK_BUFFER_BINDING => f64::from(self.client.unpack_buffer),
            gl::VERTEX_ARRAY_BUFFER_BINDING => buffer(Array::Vertex),
            gl::NORMAL_ARRAY_BUFFER_BINDING => buffer(Array::Normal),
            gl::COLOR_ARRAY_BUFFER_BINDING => buffer(Array::Color),
            gl::EDGE_FLAG_ARRAY_BUFFER_BINDING => buffer(Array::EdgeFlag),
            gl::TEXTURE_COORD_ARRAY_BUFFER_BINDING => buffer(Array::TexCoord),
            gl::INDEX_ARRAY_BUFFER_BINDING => 0.0,
            // RGBA mode keeps no colour-index array
            gl::INDEX_ARRAY_TYPE => f64::from(gl::FLOAT),
            gl::INDEX_ARRAY_STRIDE => 0.0,
            _ => return None,
        }])
    }

    /// glInterleavedArrays(format, stride, pointer): the arrays of one of the 14 interleaved
    /// formats set from one block and enabled, the others disabled (OpenGL 1.5 §2.8, table
    /// 2.5). GL_INVALID_ENUM for another format, GL_INVALID_VALUE for a negative stride.
    pub fn interleaved_arrays(&mut self, format: u32, stride: i32, source: ArraySource) {
        if self.refused_in_begin() {
            return;
        }
        // (texture coordinates, colour components and type, normal, vertex components).
        let (t, c, n, v): (usize, Option<(usize, u32)>, bool, usize) = match format {
            gl::V2F => (0, None, false, 2),
            gl::V3F => (0, None, false, 3),
            gl::C4UB_V2F => (0, Some((4, gl::UNSIGNED_BYTE)), false, 2),
            gl::C4UB_V3F => (0, Some((4, gl::UNSIGNED_BYTE)), false, 3),
            gl::C3F_V3F => (0, Some((3, gl::FLOAT)), false, 3),
            gl::N3F_V3F => (0, None, true, 3),
            gl::C4F_N3F_V3F => (0, Some((4, gl::FLOAT)), true, 3),
            gl::T2F_V3F => (2, None, false, 3),
            gl::T4F_V4F => (4, None, false, 4),
            gl::T2F_C4UB_V3F => (2, Some((4, gl::UNSIGNED_BYTE)), false, 3),
            gl::T2F_C3F_V3F => (2, Some((3, gl::FLOAT)), false, 3),
            gl::T2F_N3F_V3F => (2, None, true, 3),
            gl::T2F_C4F_N3F_V3F => (2, Some((4, gl::FLOAT)), true, 3),
            gl::T4F_C4F_N3F_V4F => (4, Some((4, gl::FLOAT)), true, 4),
            _ => return self.set_error(gl::INVALID_ENUM),
        };
        if stride < 0 {
            return self.set_error(gl::INVALID_VALUE);
        }
        let f = 4; // bytes of a float
        let colour_bytes = c.map_or(0, |(k, ty)| if ty == gl::FLOAT { k * f } else { 4 });
        let (pc, pn) = (t * f, t * f + colour_bytes);
        let pv = pn + if n { 3 * f } else { 0 };
        let stride = if stride == 0 {
            pv + v * f
        } else {
            stride as usize
        };
        let source = source.bound_to(self.client.array_buffer);
        let at = |offset: usize| source.advanced(offset);
        let tex_slot = self.slot(Array::TexCoord);
        let set =
            |s: &mut ClientState, slot: usize, size: usize, kind: u32, offset: Option<usize>| {
                s.enabled[slot] = offset.is_some();
                if let Some(o) = offset {
                    s.pointers[slot] = Some(ArrayPointer {
                        size,
                        kind,
                        stride,
                        // glInterleavedArrays passes the stride it computed (§2.8)
                        given_stride: stride,
                        source: at(o),
                    });
                }
            };
        let s = &mut self.client;
        s.enabled[Array::EdgeFlag as usize] = false;
        set(s, tex_slot, t, gl::FLOAT, (t > 0).then_some(0));
        let (cs, ct) = c.unwrap_or((4, gl::FLOAT));
        set(s, Array::Color as usize, cs, ct, c.map(|_| pc));
        set(s, Array::Normal as usize, 3, gl::FLOAT, n.then_some(pn));
        set(s, Array::Vertex as usize, v, gl::FLOAT, Some(pv));
    }

    /// The client state for glPushClientAttrib.
    pub(crate) fn client_arrays(&self) -> &ClientState {
        &self.client
    }

    /// glPopClientAttrib's restore of the vertex-array state.
    pub(crate) fn set_client_arrays(&mut self, s: ClientState) {
        self.client = s;
    }
}

mod draw;
mod gather;

#[cfg(test)]
mod tests;
