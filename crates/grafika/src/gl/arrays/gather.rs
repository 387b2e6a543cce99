//! Reading the enabled client arrays for one draw: each array's elements as a typed slice of
//! the program's memory, the context's shared data or a buffer object's store (checked against
//! the data's length where grafika knows it), or a converted copy where the data is not aligned
//! for its type.

use super::{type_size, Array, ArrayData, ArrayPointer, ArraySource, ClientArray, ClientArrays};
use super::{ClientState, RawAddress, SLOTS, TEX_SLOT};
use crate::gl::buffers::Buffers;
use crate::gl::consts as gl;
use crate::gl::forms::Component;

/// The enabled arrays' elements `0..end` as borrowed typed slices, or converted copies where
/// the data is not aligned for its type.
pub(super) struct Gathered {
    arrays: [Option<(usize, usize, Held)>; SLOTS],
}

/// An array's data for one draw.
enum Held {
    /// Aligned typed data: (address, components).
    Typed(u32, *const u8, usize),
    /// Unaligned data, read component by component.
    Owned(Vec<f64>),
}

impl Gathered {
    /// The arrays (valid while the sources are: during the draw).
    pub(super) fn borrowed(&self) -> ClientArrays<'_> {
        let array = |k: usize| {
            self.arrays[k].as_ref().map(|(size, stride, held)| {
                // SAFETY: `gather` sized each slice to the elements the draw reads, which the
                // program promised exist (raw) or checked (shared), and checked the alignment.
                let data = match held {
                    Held::Typed(kind, p, n) => unsafe { typed(*kind, *p, *n) },
                    Held::Owned(v) => ArrayData::F64(v),
                };
                ClientArray {
                    size: *size,
                    stride: *stride,
                    data,
                }
            })
        };
        ClientArrays {
            vertex: array(0),
            normal: array(1),
            color: array(2),
            edge_flag: array(3),
            tex_coords: std::array::from_fn(|u| array(TEX_SLOT + u)),
        }
    }
}

/// `n` components of `kind` at `p` as a slice.
///
/// # Safety
/// `p` must be aligned for `kind` and `n` components readable there for the slice's life.
unsafe fn typed<'a>(kind: u32, p: *const u8, n: usize) -> ArrayData<'a> {
    use std::slice::from_raw_parts as s;
    unsafe {
        match kind {
            gl::BYTE => ArrayData::I8(s(p.cast(), n)),
            gl::UNSIGNED_BYTE => ArrayData::U8(s(p, n)),
            gl::SHORT => ArrayData::I16(s(p.cast(), n)),
            gl::UNSIGNED_SHORT => ArrayData::U16(s(p.cast(), n)),
            gl::INT => ArrayData::I32(s(p.cast(), n)),
            gl::UNSIGNED_INT => ArrayData::U32(s(p.cast(), n)),
            gl::FLOAT => ArrayData::F32(s(p.cast(), n)),
            _ => ArrayData::F64(s(p.cast(), n)),
        }
    }
}

/// Component `k` of element `i` of the array at `p`, unaligned, as f64, normalized for integer
/// types when `normalize`.
///
/// # Safety
/// The component must be readable.
unsafe fn component_at(
    p: &ArrayPointer,
    base: *const u8,
    i: usize,
    k: usize,
    normalize: bool,
) -> f64 {
    unsafe fn value<T: Component>(at: *const u8, normalize: bool) -> f64 {
        let v = unsafe { at.cast::<T>().read_unaligned() };
        if normalize {
            v.normalized()
        } else {
            v.coordinate()
        }
    }
    let size = type_size(p.kind).unwrap_or(1);
    let at = unsafe { base.add(i * p.stride + k * size) };
    unsafe {
        match p.kind {
            gl::BYTE => value::<i8>(at, normalize),
            gl::UNSIGNED_BYTE => value::<u8>(at, normalize),
            gl::SHORT => value::<i16>(at, normalize),
            gl::UNSIGNED_SHORT => value::<u16>(at, normalize),
            gl::INT => value::<i32>(at, normalize),
            gl::UNSIGNED_INT => value::<u32>(at, normalize),
            gl::FLOAT => value::<f32>(at, normalize),
            _ => value::<f64>(at, normalize),
        }
    }
}

impl ClientState {
    /// Forgets deleted buffer `name`: the arrays that read it read nothing now.
    pub(crate) fn forget_buffer(&mut self, name: u32) {
        for p in self.pointers.iter_mut().flatten() {
            if matches!(p.source, ArraySource::Buffer(n, _) if n == name) {
                p.source = ArraySource::Raw(RawAddress(std::ptr::null()));
            }
        }
    }

    /// Whether an enabled array reads a buffer that is mapped now.
    pub(super) fn reads_mapped(&self, buffers: &Buffers) -> bool {
        (0..SLOTS).any(|k| {
            self.enabled[k]
                && self.pointers[k].as_ref().is_some_and(
                    |p| matches!(p.source, ArraySource::Buffer(n, _) if buffers.is_mapped(n)),
                )
        })
    }

    /// The enabled arrays' elements `0..end`, `None` where an array is off or (shared or in a
    /// buffer) too short for them.
    pub(super) fn gather(&self, end: usize, buffers: &Buffers) -> Gathered {
        let arrays = std::array::from_fn(|k| {
            let p = self.pointers[k].as_ref().filter(|_| self.enabled[k])?;
            // A buffer's array: its store from the offset on, checked as shared data is.
            let in_buffer = match p.source {
                ArraySource::Buffer(name, offset) => Some(buffers.get(name)?.data.get(offset..)?),
                _ => None,
            };
            let base = in_buffer.map_or_else(|| p.source.address(), <[u8]>::as_ptr);
            if base.is_null() {
                return None;
            }
            let component = type_size(p.kind)?;
            // Bytes the draw reads: up to the last element's last component.
            let bytes = if end == 0 {
                0
            } else {
                (end - 1)
                    .checked_mul(p.stride)?
                    .checked_add(p.size * component)?
            };
            let checked_len = match &p.source {
                ArraySource::Shared(b) => Some(b.len()),
                _ => in_buffer.map(<[u8]>::len),
            };
            if checked_len.is_some_and(|len| bytes > len) {
                return None;
            }
            let aligned = p.stride % component == 0 && (base as usize) % component == 0;
            let stride = p.stride / component;
            let held = if aligned {
                let n = if end == 0 {
                    0
                } else {
                    (end - 1) * stride + p.size
                };
                Held::Typed(p.kind, base, n)
            } else {
                // Converted here, read unaligned, normalized as the element reader would
                // normalize typed colours and normals (f64 it takes as it is).
                let normalize = k == Array::Normal as usize || k == Array::Color as usize;
                let mut v = Vec::with_capacity(end * p.size);
                for i in 0..end {
                    for c in 0..p.size {
                        // SAFETY: within `bytes`, which the program promised (raw) or checked
                        // (shared).
                        v.push(unsafe { component_at(p, base, i, c, normalize) });
                    }
                }
                return Some((p.size, p.size, Held::Owned(v)));
            };
            Some((p.size, stride, held))
        });
        Gathered { arrays }
    }
}
