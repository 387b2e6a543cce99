//! Buffer objects (GL_ARB_vertex_buffer_object, core in OpenGL 1.5 §2.9): named blocks of
//! bytes the context keeps, which vertex arrays and glDrawElements' indices read from while
//! one is bound to GL_ARRAY_BUFFER or GL_ELEMENT_ARRAY_BUFFER — the array pointer (or the
//! indices pointer) is then an offset into the buffer. glMapBuffer hands the program the
//! buffer's own storage; drawing from a mapped buffer is GL_INVALID_OPERATION.
//!
//! GL_ARB_pixel_buffer_object adds GL_PIXEL_UNPACK_BUFFER and GL_PIXEL_PACK_BUFFER: while one
//! is bound, the C ABI's pixel calls read their image from it (glDrawPixels, glBitmap,
//! glTexImage*, glTexSubImage*) or write it into it (glReadPixels, glGetTexImage), the pointer
//! an offset ([`Context::unpack_buffer_bytes`], [`Context::pack_buffer_bytes`]).
//! GL_ARB_map_buffer_range maps part of a store (glMapBufferRange, glFlushMappedBufferRange).
//!
//! The bindings are client state ([`super::arrays::ClientState`]: glPushClientAttrib's
//! GL_CLIENT_VERTEX_ARRAY_BIT saves them); an array set while a buffer was bound keeps that
//! buffer's name ([`super::arrays::ArraySource::Buffer`]) and reads whatever the buffer holds at
//! draw time. None of these calls is compiled into a display list.

use std::collections::{HashMap, HashSet};

use super::consts as gl;
use super::Context;

/// One buffer object.
#[derive(Clone, Debug, Default)]
pub(crate) struct BufferObject {
    /// The store (its heap block stays put while mapped: only glBufferData replaces it).
    pub(crate) data: Vec<u8>,
    usage: u32,
    access: u32,
    mapped: bool,
    /// The mapped range (offset, length) and glMapBufferRange's access bits.
    map_range: (usize, usize),
    access_flags: u32,
}

/// The buffer objects of a context.
#[derive(Clone, Debug, Default)]
pub(crate) struct Buffers {
    objects: HashMap<u32, BufferObject>,
    /// Names glGenBuffers handed out that are not objects yet (binding makes them one).
    reserved: HashSet<u32>,
    next: u32,
}

impl Buffers {
    /// Buffer `name`, if it is an object.
    pub(crate) fn get(&self, name: u32) -> Option<&BufferObject> {
        self.objects.get(&name)
    }

    /// Whether buffer `name` is an object that is mapped now.
    pub(crate) fn is_mapped(&self, name: u32) -> bool {
        self.objects.get(&name).is_some_and(|b| b.mapped)
    }
}

/// Whether `usage` is one of glBufferData's nine usage hints.
fn valid_usage(usage: u32) -> bool {
    matches!(
        usage,
        gl::STREAM_DRAW
            | gl::STREAM_READ
            | gl::STREAM_COPY
            | gl::STATIC_DRAW
            | gl::STATIC_READ
            | gl::STATIC_COPY
            | gl::DYNAMIC_DRAW
            | gl::DYNAMIC_READ
            | gl::DYNAMIC_COPY
    )
}

impl Context {
    /// The name bound to `target` (GL_ARRAY_BUFFER or GL_ELEMENT_ARRAY_BUFFER); GL_INVALID_ENUM
    /// (and `None`) for another target.
    fn buffer_binding(&mut self, target: u32) -> Option<u32> {
        match target {
            gl::ARRAY_BUFFER => Some(self.client.array_buffer),
            gl::ELEMENT_ARRAY_BUFFER => Some(self.client.element_buffer),
            gl::PIXEL_PACK_BUFFER => Some(self.client.pack_buffer),
            gl::PIXEL_UNPACK_BUFFER => Some(self.client.unpack_buffer),
            _ => {
                self.set_error(gl::INVALID_ENUM);
                None
            }
        }
    }

    /// The name of the buffer bound to `target`: GL_INVALID_ENUM for a bad target,
    /// GL_INVALID_OPERATION when buffer 0 is bound.
    fn bound_name(&mut self, target: u32) -> Option<u32> {
        if self.refused_in_begin() {
            return None;
        }
        let name = self.buffer_binding(target)?;
        if name == 0 {
            self.set_error(gl::INVALID_OPERATION);
            return None;
        }
        Some(name)
    }

    /// The buffer bound to `target` (the errors of `bound_name`).
    fn bound_buffer(&mut self, target: u32) -> Option<&mut BufferObject> {
        let name = self.bound_name(target)?;
        self.buffers.objects.get_mut(&name)
    }

    /// The range `offset..offset + len` of the buffer bound to `target`, checked:
    /// GL_INVALID_VALUE when it leaves the store, GL_INVALID_OPERATION while the buffer is
    /// mapped.
    fn bound_range(
        &mut self,
        target: u32,
        offset: isize,
        len: isize,
    ) -> Option<(u32, std::ops::Range<usize>)> {
        let name = self.bound_name(target)?;
        let b = self.buffers.objects.get(&name)?;
        let range = usize::try_from(offset)
            .ok()
            .zip(usize::try_from(len).ok())
            .and_then(|(o, n)| Some(o..o.checked_add(n)?))
            .filter(|r| r.end <= b.data.len());
        let mapped = b.mapped;
        match range {
            None => self.set_error(gl::INVALID_VALUE),
            Some(_) if mapped => self.set_error(gl::INVALID_OPERATION),
            Some(r) => return Some((name, r)),
        }
        None
    }

    /// glGenBuffers(n): `n` names not in use; GL_INVALID_VALUE for a negative `n`.
    pub fn gen_buffers(&mut self, n: i32) -> Vec<u32> {
        if self.refused_in_begin() {
            return Vec::new();
        }
        if n < 0 {
            self.set_error(gl::INVALID_VALUE);
            return Vec::new();
        }
        let b = &mut self.buffers;
        let mut out = Vec::with_capacity(n as usize);
        while out.len() < n as usize {
            b.next = b.next.wrapping_add(1).max(1);
            let name = b.next;
            if !b.objects.contains_key(&name) && b.reserved.insert(name) {
                out.push(name);
            }
        }
        out
    }

    /// glDeleteBuffers(names): each object deleted (unmapped first), a binding of it in this
    /// context reset to 0; 0 and unused names are ignored.
    pub fn delete_buffers(&mut self, names: &[u32]) {
        if self.refused_in_begin() {
            return;
        }
        for &name in names {
            self.buffers.reserved.remove(&name);
            if name == 0 || self.buffers.objects.remove(&name).is_none() {
                continue;
            }
            let c = &mut self.client;
            for binding in [
                &mut c.array_buffer,
                &mut c.element_buffer,
                &mut c.pack_buffer,
                &mut c.unpack_buffer,
            ] {
                if *binding == name {
                    *binding = 0;
                }
            }
            c.forget_buffer(name);
        }
    }

    /// glIsBuffer(name): whether `name` is a buffer object (bound at least once, not deleted).
    pub fn is_buffer(&mut self, name: u32) -> bool {
        !self.refused_in_begin() && name != 0 && self.buffers.objects.contains_key(&name)
    }

    /// glBindBuffer(target, name): `name` (made an object at its first binding) bound to
    /// GL_ARRAY_BUFFER, GL_ELEMENT_ARRAY_BUFFER, GL_PIXEL_PACK_BUFFER or
    /// GL_PIXEL_UNPACK_BUFFER; 0 unbinds.
    pub fn bind_buffer(&mut self, target: u32, name: u32) {
        if self.refused_in_begin() || self.buffer_binding(target).is_none() {
            return;
        }
        if name != 0 {
            self.buffers.reserved.remove(&name);
            self.buffers
                .objects
                .entry(name)
                .or_insert_with(|| BufferObject {
                    usage: gl::STATIC_DRAW,
                    access: gl::READ_WRITE,
                    ..Default::default()
                });
        }
        match target {
            gl::ARRAY_BUFFER => self.client.array_buffer = name,
            gl::PIXEL_PACK_BUFFER => self.client.pack_buffer = name,
            gl::PIXEL_UNPACK_BUFFER => self.client.unpack_buffer = name,
            _ => self.client.element_buffer = name,
        }
    }

    /// glBufferData(target, size, data, usage): the bound buffer's store replaced by `size`
    /// bytes, `data` copied in (zeros without it; a shorter `data` is GL_INVALID_VALUE).
    /// GL_INVALID_VALUE for a negative size, GL_INVALID_ENUM for a bad usage,
    /// GL_OUT_OF_MEMORY when the store cannot be had.
    pub fn buffer_data(&mut self, target: u32, size: isize, data: Option<&[u8]>, usage: u32) {
        if self.refused_in_begin() || self.buffer_binding(target).is_none() {
            return;
        }
        if size < 0 {
            return self.set_error(gl::INVALID_VALUE);
        }
        if !valid_usage(usage) {
            return self.set_error(gl::INVALID_ENUM);
        }
        let size = size as usize;
        if data.is_some_and(|d| d.len() < size) {
            return self.set_error(gl::INVALID_VALUE);
        }
        let mut store = Vec::new();
        if store.try_reserve_exact(size).is_err() {
            return self.set_error(gl::OUT_OF_MEMORY);
        }
        match data {
            Some(d) => store.extend_from_slice(&d[..size]),
            None => store.resize(size, 0),
        }
        let Some(b) = self.bound_buffer(target) else {
            return;
        };
        // Replacing the store unmaps the buffer (§2.9.1).
        *b = BufferObject {
            data: store,
            usage,
            access: gl::READ_WRITE,
            ..BufferObject::default()
        };
    }

    /// glBufferSubData(target, offset, data): `data` written at `offset`. GL_INVALID_VALUE
    /// when the range leaves the store, GL_INVALID_OPERATION while the buffer is mapped.
    pub fn buffer_sub_data(&mut self, target: u32, offset: isize, data: &[u8]) {
        let len = isize::try_from(data.len()).unwrap_or(isize::MAX);
        if let Some((name, r)) = self.bound_range(target, offset, len) {
            if let Some(b) = self.buffers.objects.get_mut(&name) {
                b.data[r].copy_from_slice(data);
            }
        }
    }

    /// glGetBufferSubData(target, offset, size): `size` bytes from `offset`; the errors of
    /// [`Context::buffer_sub_data`].
    pub fn get_buffer_sub_data(
        &mut self,
        target: u32,
        offset: isize,
        size: isize,
    ) -> Option<Vec<u8>> {
        let (name, r) = self.bound_range(target, offset, size)?;
        Some(self.buffers.objects.get(&name)?.data[r].to_vec())
    }

    /// glMapBuffer(target, access): the address of the bound buffer's store, which the program
    /// may read and write (as `access` promises) until glUnmapBuffer; null with
    /// GL_INVALID_ENUM for a bad access, GL_INVALID_OPERATION when it is mapped already.
    pub fn map_buffer(&mut self, target: u32, access: u32) -> *mut u8 {
        if self.refused_in_begin() || self.buffer_binding(target).is_none() {
            return std::ptr::null_mut();
        }
        if !matches!(access, gl::READ_ONLY | gl::WRITE_ONLY | gl::READ_WRITE) {
            self.set_error(gl::INVALID_ENUM);
            return std::ptr::null_mut();
        }
        let Some(b) = self.bound_buffer(target) else {
            return std::ptr::null_mut();
        };
        if b.mapped {
            self.set_error(gl::INVALID_OPERATION);
            return std::ptr::null_mut();
        }
        b.mapped = true;
        b.access = access;
        b.map_range = (0, b.data.len());
        b.access_flags = match access {
            gl::READ_ONLY => gl::MAP_READ_BIT,
            gl::WRITE_ONLY => gl::MAP_WRITE_BIT,
            _ => gl::MAP_READ_BIT | gl::MAP_WRITE_BIT,
        };
        b.data.as_mut_ptr()
    }

    /// glMapBufferRange(target, offset, length, access): the address of bytes
    /// `offset..offset + length` of the bound buffer's store, mapped until glUnmapBuffer. Null
    /// with GL_INVALID_VALUE for a negative offset, an empty range, one beyond the store or an
    /// unknown access bit; GL_INVALID_OPERATION without GL_MAP_READ_BIT or GL_MAP_WRITE_BIT,
    /// for reading with an invalidate or unsynchronized bit, for an explicit flush without
    /// writing, or when the buffer is mapped already. (The contents stay as they are whatever
    /// the invalidate bits say, which the extension allows.)
    pub fn map_buffer_range(
        &mut self,
        target: u32,
        offset: isize,
        length: isize,
        access: u32,
    ) -> *mut u8 {
        if self.refused_in_begin() || self.buffer_binding(target).is_none() {
            return std::ptr::null_mut();
        }
        let all = gl::MAP_READ_BIT
            | gl::MAP_WRITE_BIT
            | gl::MAP_INVALIDATE_RANGE_BIT
            | gl::MAP_INVALIDATE_BUFFER_BIT
            | gl::MAP_FLUSH_EXPLICIT_BIT
            | gl::MAP_UNSYNCHRONIZED_BIT;
        let (read, write) = (
            access & gl::MAP_READ_BIT != 0,
            access & gl::MAP_WRITE_BIT != 0,
        );
        let read_only_bits = gl::MAP_INVALIDATE_RANGE_BIT
            | gl::MAP_INVALIDATE_BUFFER_BIT
            | gl::MAP_UNSYNCHRONIZED_BIT;
        if offset < 0 || length <= 0 || access & !all != 0 {
            self.set_error(gl::INVALID_VALUE);
            return std::ptr::null_mut();
        }
        if !(read || write)
            || (read && access & read_only_bits != 0)
            || (!write && access & gl::MAP_FLUSH_EXPLICIT_BIT != 0)
        {
            self.set_error(gl::INVALID_OPERATION);
            return std::ptr::null_mut();
        }
        let Some(b) = self.bound_buffer(target) else {
            return std::ptr::null_mut();
        };
        let (o, n) = (offset as usize, length as usize);
        if o.checked_add(n).is_none_or(|end| end > b.data.len()) {
            self.set_error(gl::INVALID_VALUE);
            return std::ptr::null_mut();
        }
        if b.mapped {
            self.set_error(gl::INVALID_OPERATION);
            return std::ptr::null_mut();
        }
        b.mapped = true;
        b.access = match (read, write) {
            (true, true) => gl::READ_WRITE,
            (true, false) => gl::READ_ONLY,
            _ => gl::WRITE_ONLY,
        };
        b.map_range = (o, n);
        b.access_flags = access;
        // SAFETY: o + n ≤ the store's length, checked above.
        unsafe { b.data.as_mut_ptr().add(o) }
    }

    /// glFlushMappedBufferRange(target, offset, length): nothing to do (the program writes the
    /// store itself), but checked: GL_INVALID_OPERATION unless the buffer is mapped with
    /// GL_MAP_FLUSH_EXPLICIT_BIT, GL_INVALID_VALUE for a range outside the mapped one.
    pub fn flush_mapped_buffer_range(&mut self, target: u32, offset: isize, length: isize) {
        if self.refused_in_begin() || self.buffer_binding(target).is_none() {
            return;
        }
        let Some(b) = self.bound_buffer(target) else {
            return;
        };
        let (mapped, flags, (_, n)) = (b.mapped, b.access_flags, b.map_range);
        if !mapped || flags & gl::MAP_FLUSH_EXPLICIT_BIT == 0 {
            return self.set_error(gl::INVALID_OPERATION);
        }
        let inside = offset >= 0
            && length >= 0
            && (offset as usize)
                .checked_add(length as usize)
                .is_some_and(|e| e <= n);
        if !inside {
            self.set_error(gl::INVALID_VALUE);
        }
    }

    /// glUnmapBuffer(target): the mapping ended; `true` (the store is never lost here).
    /// GL_INVALID_OPERATION (and `false`) when the buffer is not mapped.
    pub fn unmap_buffer(&mut self, target: u32) -> bool {
        let Some(b) = self.bound_buffer(target) else {
            return false;
        };
        let was_mapped = std::mem::replace(&mut b.mapped, false);
        (b.map_range, b.access_flags) = ((0, 0), 0);
        if !was_mapped {
            self.set_error(gl::INVALID_OPERATION);
            return false;
        }
        true
    }

    /// glGetBufferParameteriv(target, pname): GL_BUFFER_SIZE, GL_BUFFER_USAGE,
    /// GL_BUFFER_ACCESS or GL_BUFFER_MAPPED of the bound buffer; GL_INVALID_ENUM for another
    /// name.
    pub fn get_buffer_parameter(&mut self, target: u32, pname: u32) -> Option<i64> {
        let b = self.bound_buffer(target)?;
        let v = match pname {
            gl::BUFFER_SIZE => Some(b.data.len() as i64),
            gl::BUFFER_USAGE => Some(i64::from(b.usage)),
            gl::BUFFER_ACCESS => Some(i64::from(b.access)),
            gl::BUFFER_MAPPED => Some(i64::from(b.mapped)),
            gl::BUFFER_ACCESS_FLAGS => Some(i64::from(b.access_flags)),
            gl::BUFFER_MAP_OFFSET => Some(b.map_range.0 as i64),
            gl::BUFFER_MAP_LENGTH => Some(b.map_range.1 as i64),
            _ => None,
        };
        if v.is_none() {
            self.set_error(gl::INVALID_ENUM);
        }
        v
    }

    /// glGetBufferPointerv(target, GL_BUFFER_MAP_POINTER): the mapped store's address, null
    /// when the buffer is not mapped; GL_INVALID_ENUM for another name.
    pub fn get_buffer_pointer(&mut self, target: u32, pname: u32) -> Option<*mut u8> {
        if pname != gl::BUFFER_MAP_POINTER {
            if !self.refused_in_begin() {
                self.set_error(gl::INVALID_ENUM);
            }
            return None;
        }
        let b = self.bound_buffer(target)?;
        Some(if b.mapped {
            // SAFETY: the mapped range lies in the store.
            unsafe { b.data.as_mut_ptr().add(b.map_range.0) }
        } else {
            std::ptr::null_mut()
        })
    }

    /// The `len` bytes at `offset` of the buffer bound to GL_ELEMENT_ARRAY_BUFFER, or `None`
    /// when none is bound. GL_INVALID_OPERATION (and `Some(None)`) when it is mapped or the
    /// range leaves its store.
    pub fn element_buffer_bytes(&mut self, offset: usize, len: usize) -> Option<Option<Vec<u8>>> {
        self.bound_bytes(self.client.element_buffer, offset, len)
    }

    /// The `len` bytes at `offset` of the buffer bound to GL_PIXEL_UNPACK_BUFFER — what a pixel
    /// call reads while one is bound, its pointer an offset — or `None` when none is bound.
    /// GL_INVALID_OPERATION (and `Some(None)`) when it is mapped or the range leaves its store.
    pub fn unpack_buffer_bytes(&mut self, offset: usize, len: usize) -> Option<Option<Vec<u8>>> {
        self.bound_bytes(self.client.unpack_buffer, offset, len)
    }

    /// The `len` bytes at `offset` of the buffer bound to GL_PIXEL_PACK_BUFFER (for a pixel
    /// call to pack into and hand back to [`Context::write_pack_buffer`]), or `None` when none
    /// is bound; the errors of [`Context::unpack_buffer_bytes`].
    pub fn pack_buffer_bytes(&mut self, offset: usize, len: usize) -> Option<Option<Vec<u8>>> {
        self.bound_bytes(self.client.pack_buffer, offset, len)
    }

    /// Writes `bytes` at `offset` of the buffer bound to GL_PIXEL_PACK_BUFFER (a range
    /// [`Context::pack_buffer_bytes`] checked).
    pub fn write_pack_buffer(&mut self, offset: usize, bytes: &[u8]) {
        let name = self.client.pack_buffer;
        if let Some(b) = self.buffers.objects.get_mut(&name) {
            if let Some(dst) = offset
                .checked_add(bytes.len())
                .and_then(|end| b.data.get_mut(offset..end))
            {
                dst.copy_from_slice(bytes);
            }
        }
    }

    /// The `len` bytes at `offset` of buffer `name` (see [`Context::element_buffer_bytes`]).
    fn bound_bytes(&mut self, name: u32, offset: usize, len: usize) -> Option<Option<Vec<u8>>> {
        if name == 0 {
            return None;
        }
        let b = self.buffers.objects.get(&name)?;
        let bytes = offset
            .checked_add(len)
            .filter(|_| !b.mapped)
            .and_then(|end| b.data.get(offset..end))
            .map(<[u8]>::to_vec);
        if bytes.is_none() {
            self.set_error(gl::INVALID_OPERATION);
        }
        Some(bytes)
    }
}
