//! The enumerants of the extensions beyond OpenGL 1.3's that grafika advertises, as glext.h
//! defines them (the values of their later core forms).
#![allow(missing_docs)]

// GL_ARB_vertex_buffer_object (core in OpenGL 1.5).
pub const ARRAY_BUFFER: u32 = 0x8892;
pub const ELEMENT_ARRAY_BUFFER: u32 = 0x8893;
pub const ARRAY_BUFFER_BINDING: u32 = 0x8894;
pub const ELEMENT_ARRAY_BUFFER_BINDING: u32 = 0x8895;
pub const VERTEX_ARRAY_BUFFER_BINDING: u32 = 0x8896;
pub const NORMAL_ARRAY_BUFFER_BINDING: u32 = 0x8897;
pub const COLOR_ARRAY_BUFFER_BINDING: u32 = 0x8898;
pub const INDEX_ARRAY_BUFFER_BINDING: u32 = 0x8899;
pub const TEXTURE_COORD_ARRAY_BUFFER_BINDING: u32 = 0x889A;
pub const EDGE_FLAG_ARRAY_BUFFER_BINDING: u32 = 0x889B;
pub const BUFFER_SIZE: u32 = 0x8764;
pub const BUFFER_USAGE: u32 = 0x8765;
pub const READ_ONLY: u32 = 0x88B8;
pub const WRITE_ONLY: u32 = 0x88B9;
pub const READ_WRITE: u32 = 0x88BA;
pub const BUFFER_ACCESS: u32 = 0x88BB;
pub const BUFFER_MAPPED: u32 = 0x88BC;
pub const BUFFER_MAP_POINTER: u32 = 0x88BD;
pub const STREAM_DRAW: u32 = 0x88E0;
pub const STREAM_READ: u32 = 0x88E1;
pub const STREAM_COPY: u32 = 0x88E2;
pub const STATIC_DRAW: u32 = 0x88E4;
pub const STATIC_READ: u32 = 0x88E5;
pub const STATIC_COPY: u32 = 0x88E6;
pub const DYNAMIC_DRAW: u32 = 0x88E8;
pub const DYNAMIC_READ: u32 = 0x88E9;
pub const DYNAMIC_COPY: u32 = 0x88EA;

// GL_ARB_pixel_buffer_object (core in OpenGL 2.1).
pub const PIXEL_PACK_BUFFER: u32 = 0x88EB;
pub const PIXEL_UNPACK_BUFFER: u32 = 0x88EC;
pub const PIXEL_PACK_BUFFER_BINDING: u32 = 0x88ED;
pub const PIXEL_UNPACK_BUFFER_BINDING: u32 = 0x88EF;

// GL_ARB_map_buffer_range (core in OpenGL 3.0).
pub const MAP_READ_BIT: u32 = 0x0001;
pub const MAP_WRITE_BIT: u32 = 0x0002;
pub const MAP_INVALIDATE_RANGE_BIT: u32 = 0x0004;
pub const MAP_INVALIDATE_BUFFER_BIT: u32 = 0x0008;
pub const MAP_FLUSH_EXPLICIT_BIT: u32 = 0x0010;
pub const MAP_UNSYNCHRONIZED_BIT: u32 = 0x0020;
pub const BUFFER_ACCESS_FLAGS: u32 = 0x911F;
pub const BUFFER_MAP_LENGTH: u32 = 0x9120;
pub const BUFFER_MAP_OFFSET: u32 = 0x9121;

// The texture level queries of GL_ARB_depth_texture and GL_EXT_packed_depth_stencil.
pub const TEXTURE_DEPTH_SIZE: u32 = 0x884A;
pub const TEXTURE_STENCIL_SIZE: u32 = 0x88F1;

// GL_SGIS_generate_mipmap (core in OpenGL 1.4).
pub const GENERATE_MIPMAP: u32 = 0x8191;
pub const GENERATE_MIPMAP_HINT: u32 = 0x8192;

// GL_EXT_packed_depth_stencil (core in OpenGL 3.0): depth and stencil in one pixel group.
pub const DEPTH_STENCIL: u32 = 0x84F9;
pub const UNSIGNED_INT_24_8: u32 = 0x84FA;
pub const DEPTH24_STENCIL8: u32 = 0x88F0;

// OpenGL 1.3's generic compressed internal formats (ARB_texture_compression), which grafika
// stores uncompressed as the specification allows.
pub const COMPRESSED_ALPHA: u32 = 0x84E9;
pub const COMPRESSED_LUMINANCE: u32 = 0x84EA;
pub const COMPRESSED_LUMINANCE_ALPHA: u32 = 0x84EB;
pub const COMPRESSED_INTENSITY: u32 = 0x84EC;
pub const COMPRESSED_RGB: u32 = 0x84ED;
pub const COMPRESSED_RGBA: u32 = 0x84EE;
