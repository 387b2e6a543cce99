//! OpenGL 1.x enumerant values, as the standard gl.h defines them.
#![allow(missing_docs)]

// Primitives.
pub const POINTS: u32 = 0x0000;
pub const LINES: u32 = 0x0001;
pub const LINE_LOOP: u32 = 0x0002;
pub const LINE_STRIP: u32 = 0x0003;
pub const TRIANGLES: u32 = 0x0004;
pub const TRIANGLE_STRIP: u32 = 0x0005;
pub const TRIANGLE_FAN: u32 = 0x0006;
pub const QUADS: u32 = 0x0007;
pub const QUAD_STRIP: u32 = 0x0008;
pub const POLYGON: u32 = 0x0009;

// Errors.
pub const NO_ERROR: u32 = 0;
pub const INVALID_ENUM: u32 = 0x0500;
pub const INVALID_VALUE: u32 = 0x0501;
pub const INVALID_OPERATION: u32 = 0x0502;
pub const STACK_OVERFLOW: u32 = 0x0503;
pub const STACK_UNDERFLOW: u32 = 0x0504;
pub const OUT_OF_MEMORY: u32 = 0x0505;
/// Every value glGetError may answer (OpenGL 1.5 §2.5, Table 2.3, and GL_NO_ERROR).
pub const ERRORS: [u32; 7] = [
    NO_ERROR,
    INVALID_ENUM,
    INVALID_VALUE,
    INVALID_OPERATION,
    STACK_OVERFLOW,
    STACK_UNDERFLOW,
    OUT_OF_MEMORY,
];

// Matrix modes.
pub const MODELVIEW: u32 = 0x1700;
pub const PROJECTION: u32 = 0x1701;
pub const TEXTURE: u32 = 0x1702;

// Capabilities.
pub const POINT_SMOOTH: u32 = 0x0B10;
pub const LINE_SMOOTH: u32 = 0x0B20;
pub const LINE_STIPPLE: u32 = 0x0B24;
pub const POLYGON_STIPPLE: u32 = 0x0B42;
pub const CULL_FACE: u32 = 0x0B44;
pub const LIGHTING: u32 = 0x0B50;
pub const COLOR_MATERIAL: u32 = 0x0B57;
pub const DEPTH_TEST: u32 = 0x0B71;
pub const NORMALIZE: u32 = 0x0BA1;
pub const BLEND: u32 = 0x0BE2;
pub const SCISSOR_TEST: u32 = 0x0C11;
pub const RESCALE_NORMAL: u32 = 0x803A;
pub const LIGHT0: u32 = 0x4000;

// glClear bits.
pub const DEPTH_BUFFER_BIT: u32 = 0x0100;
pub const ACCUM_BUFFER_BIT: u32 = 0x0200;
pub const STENCIL_BUFFER_BIT: u32 = 0x0400;
pub const COLOR_BUFFER_BIT: u32 = 0x4000;

// Shading, comparisons, faces, polygon modes.
pub const FLAT: u32 = 0x1D00;
pub const SMOOTH: u32 = 0x1D01;
pub const NEVER: u32 = 0x0200;
pub const LESS: u32 = 0x0201;
pub const EQUAL: u32 = 0x0202;
pub const LEQUAL: u32 = 0x0203;
pub const GREATER: u32 = 0x0204;
pub const NOTEQUAL: u32 = 0x0205;
pub const GEQUAL: u32 = 0x0206;
pub const ALWAYS: u32 = 0x0207;
pub const FRONT: u32 = 0x0404;
pub const BACK: u32 = 0x0405;
pub const FRONT_AND_BACK: u32 = 0x0408;
pub const CW: u32 = 0x0900;
pub const CCW: u32 = 0x0901;
pub const POINT: u32 = 0x1B00;
pub const LINE: u32 = 0x1B01;
pub const FILL: u32 = 0x1B02;

// Lights and materials.
pub const AMBIENT: u32 = 0x1200;
pub const DIFFUSE: u32 = 0x1201;
pub const SPECULAR: u32 = 0x1202;
pub const POSITION: u32 = 0x1203;
pub const SPOT_DIRECTION: u32 = 0x1204;
pub const SPOT_EXPONENT: u32 = 0x1205;
pub const SPOT_CUTOFF: u32 = 0x1206;
pub const CONSTANT_ATTENUATION: u32 = 0x1207;
pub const LINEAR_ATTENUATION: u32 = 0x1208;
pub const QUADRATIC_ATTENUATION: u32 = 0x1209;
pub const EMISSION: u32 = 0x1600;
pub const SHININESS: u32 = 0x1601;
pub const AMBIENT_AND_DIFFUSE: u32 = 0x1602;
pub const LIGHT_MODEL_LOCAL_VIEWER: u32 = 0x0B51;
pub const LIGHT_MODEL_TWO_SIDE: u32 = 0x0B52;
pub const LIGHT_MODEL_AMBIENT: u32 = 0x0B53;
pub const LIGHT_MODEL_COLOR_CONTROL: u32 = 0x81F8;
pub const DRAW_BUFFER: u32 = 0x0C01;
pub const READ_BUFFER: u32 = 0x0C02;
pub const DOUBLEBUFFER: u32 = 0x0C32;
pub const SINGLE_COLOR: u32 = 0x81F9;
pub const SEPARATE_SPECULAR_COLOR: u32 = 0x81FA;

// Blend factors.
pub const ZERO: u32 = 0;
pub const ONE: u32 = 1;
pub const SRC_COLOR: u32 = 0x0300;
pub const ONE_MINUS_SRC_COLOR: u32 = 0x0301;
pub const SRC_ALPHA: u32 = 0x0302;
pub const ONE_MINUS_SRC_ALPHA: u32 = 0x0303;
pub const DST_ALPHA: u32 = 0x0304;
pub const ONE_MINUS_DST_ALPHA: u32 = 0x0305;
pub const DST_COLOR: u32 = 0x0306;
pub const ONE_MINUS_DST_COLOR: u32 = 0x0307;
pub const SRC_ALPHA_SATURATE: u32 = 0x0308;

// glGet.
pub const POINT_SIZE: u32 = 0x0B11;
pub const POINT_SIZE_RANGE: u32 = 0x0B12;
pub const POINT_SIZE_GRANULARITY: u32 = 0x0B13;
pub const LINE_WIDTH: u32 = 0x0B21;
pub const LINE_WIDTH_RANGE: u32 = 0x0B22;
pub const LINE_WIDTH_GRANULARITY: u32 = 0x0B23;
pub const MAX_LIGHTS: u32 = 0x0D31;
pub const MAX_MODELVIEW_STACK_DEPTH: u32 = 0x0D36;
pub const MAX_PROJECTION_STACK_DEPTH: u32 = 0x0D38;
pub const MAX_TEXTURE_STACK_DEPTH: u32 = 0x0D39;
pub const MATRIX_MODE: u32 = 0x0BA0;
pub const VIEWPORT: u32 = 0x0BA2;
pub const MODELVIEW_STACK_DEPTH: u32 = 0x0BA3;
pub const PROJECTION_STACK_DEPTH: u32 = 0x0BA4;
pub const TEXTURE_STACK_DEPTH: u32 = 0x0BA5;
pub const MODELVIEW_MATRIX: u32 = 0x0BA6;
pub const PROJECTION_MATRIX: u32 = 0x0BA7;
pub const TEXTURE_MATRIX: u32 = 0x0BA8;
pub const COLOR_CLEAR_VALUE: u32 = 0x0C22;
pub const CURRENT_COLOR: u32 = 0x0B00;
pub const CURRENT_NORMAL: u32 = 0x0B02;
pub const DEPTH_FUNC: u32 = 0x0B74;
pub const SHADE_MODEL: u32 = 0x0B54;

// glGetString.
pub const VENDOR: u32 = 0x1F00;
pub const RENDERER: u32 = 0x1F01;
pub const VERSION: u32 = 0x1F02;
pub const EXTENSIONS: u32 = 0x1F03;

// Display lists.
pub const COMPILE: u32 = 0x1300;
pub const COMPILE_AND_EXECUTE: u32 = 0x1301;

// Pixel rectangles and the raster position.
pub const UNSIGNED_BYTE: u32 = 0x1401;
pub const FLOAT: u32 = 0x1406;
pub const RGB: u32 = 0x1907;
pub const RGBA: u32 = 0x1908;
pub const LUMINANCE: u32 = 0x1909;
pub const UNPACK_ALIGNMENT: u32 = 0x0CF5;
pub const PACK_ALIGNMENT: u32 = 0x0D05;
pub const ZOOM_X: u32 = 0x0D16;
pub const ZOOM_Y: u32 = 0x0D17;
pub const CURRENT_RASTER_POSITION: u32 = 0x0B07;
pub const CURRENT_RASTER_POSITION_VALID: u32 = 0x0B08;
pub const CURRENT_RASTER_COLOR: u32 = 0x0B04;
pub const CURRENT_RASTER_DISTANCE: u32 = 0x0B09;
pub const ALPHA_TEST: u32 = 0x0BC0;
pub const ALPHA_TEST_FUNC: u32 = 0x0BC1;
pub const ALPHA_TEST_REF: u32 = 0x0BC2;
pub const LIST_BASE: u32 = 0x0B32;
pub const COLOR: u32 = 0x1800;

// Fog.
pub const FOG: u32 = 0x0B60;
pub const FOG_DENSITY: u32 = 0x0B62;
pub const FOG_START: u32 = 0x0B63;
pub const FOG_END: u32 = 0x0B64;
pub const FOG_MODE: u32 = 0x0B65;
pub const FOG_COLOR: u32 = 0x0B66;
pub const EXP: u32 = 0x0800;
pub const EXP2: u32 = 0x0801;
pub const LINEAR: u32 = 0x2601;

// User clip planes.
pub const CLIP_PLANE0: u32 = 0x3000;
pub const MAX_CLIP_PLANES: u32 = 0x0D32;

// Polygon offset.
pub const POLYGON_OFFSET_UNITS: u32 = 0x2A00;
pub const POLYGON_OFFSET_POINT: u32 = 0x2A01;
pub const POLYGON_OFFSET_LINE: u32 = 0x2A02;
pub const POLYGON_OFFSET_FILL: u32 = 0x8037;
pub const POLYGON_OFFSET_FACTOR: u32 = 0x8038;

// Stencil.
pub const STENCIL_TEST: u32 = 0x0B90;
pub const STENCIL_CLEAR_VALUE: u32 = 0x0B91;
pub const STENCIL_FUNC: u32 = 0x0B92;
pub const STENCIL_VALUE_MASK: u32 = 0x0B93;
pub const STENCIL_FAIL: u32 = 0x0B94;
pub const STENCIL_PASS_DEPTH_FAIL: u32 = 0x0B95;
pub const STENCIL_PASS_DEPTH_PASS: u32 = 0x0B96;
pub const STENCIL_REF: u32 = 0x0B97;
pub const STENCIL_WRITEMASK: u32 = 0x0B98;
pub const KEEP: u32 = 0x1E00;
pub const REPLACE: u32 = 0x1E01;
pub const INCR: u32 = 0x1E02;
pub const DECR: u32 = 0x1E03;
pub const INVERT: u32 = 0x150A;
pub const INCR_WRAP: u32 = 0x8507;
pub const DECR_WRAP: u32 = 0x8508;

// Framebuffer depths.
pub const RED_BITS: u32 = 0x0D52;
pub const GREEN_BITS: u32 = 0x0D53;
pub const BLUE_BITS: u32 = 0x0D54;
pub const ALPHA_BITS: u32 = 0x0D55;
pub const DEPTH_BITS: u32 = 0x0D56;
pub const STENCIL_BITS: u32 = 0x0D57;

// Booleans.
pub const FALSE: u32 = 0;
pub const TRUE: u32 = 1;

// The lights and clip planes after the first.
pub const LIGHT1: u32 = 0x4001;
pub const LIGHT2: u32 = 0x4002;
pub const LIGHT3: u32 = 0x4003;
pub const LIGHT4: u32 = 0x4004;
pub const LIGHT5: u32 = 0x4005;
pub const LIGHT6: u32 = 0x4006;
pub const LIGHT7: u32 = 0x4007;
pub const CLIP_PLANE1: u32 = 0x3001;
pub const CLIP_PLANE2: u32 = 0x3002;
pub const CLIP_PLANE3: u32 = 0x3003;
pub const CLIP_PLANE4: u32 = 0x3004;
pub const CLIP_PLANE5: u32 = 0x3005;

// Data types (vertex arrays, glCallLists, pixels).
pub const BYTE: u32 = 0x1400;
pub const SHORT: u32 = 0x1402;
pub const UNSIGNED_SHORT: u32 = 0x1403;
pub const INT: u32 = 0x1404;
pub const UNSIGNED_INT: u32 = 0x1405;
pub const BYTES_2: u32 = 0x1407;
pub const BYTES_3: u32 = 0x1408;
pub const BYTES_4: u32 = 0x1409;
pub const DOUBLE: u32 = 0x140A;

// Client arrays.
pub const VERTEX_ARRAY: u32 = 0x8074;
pub const VERTEX_ARRAY_SIZE: u32 = 0x807A;
pub const VERTEX_ARRAY_TYPE: u32 = 0x807B;
pub const VERTEX_ARRAY_STRIDE: u32 = 0x807C;
pub const NORMAL_ARRAY_TYPE: u32 = 0x807E;
pub const NORMAL_ARRAY_STRIDE: u32 = 0x807F;
pub const COLOR_ARRAY_SIZE: u32 = 0x8081;
pub const COLOR_ARRAY_TYPE: u32 = 0x8082;
pub const COLOR_ARRAY_STRIDE: u32 = 0x8083;
pub const INDEX_ARRAY_TYPE: u32 = 0x8085;
pub const INDEX_ARRAY_STRIDE: u32 = 0x8086;
pub const TEXTURE_COORD_ARRAY_SIZE: u32 = 0x8088;
pub const TEXTURE_COORD_ARRAY_TYPE: u32 = 0x8089;
pub const TEXTURE_COORD_ARRAY_STRIDE: u32 = 0x808A;
pub const EDGE_FLAG_ARRAY_STRIDE: u32 = 0x808C;
pub const NORMAL_ARRAY: u32 = 0x8075;
pub const COLOR_ARRAY: u32 = 0x8076;

// Colour buffers and copy types.
pub const NONE: u32 = 0;
pub const FRONT_LEFT: u32 = 0x0400;
pub const BACK_LEFT: u32 = 0x0402;
pub const LEFT: u32 = 0x0406;
pub const DEPTH: u32 = 0x1801;
pub const STENCIL: u32 = 0x1802;

// Hints and dithering.
pub const DITHER: u32 = 0x0BD0;
pub const PERSPECTIVE_CORRECTION_HINT: u32 = 0x0C50;
pub const POINT_SMOOTH_HINT: u32 = 0x0C51;
pub const LINE_SMOOTH_HINT: u32 = 0x0C52;
pub const POLYGON_SMOOTH_HINT: u32 = 0x0C53;
pub const FOG_HINT: u32 = 0x0C54;
pub const DONT_CARE: u32 = 0x1100;
pub const FASTEST: u32 = 0x1101;
pub const NICEST: u32 = 0x1102;

// Colour write masks, logic ops, the blend equation and constant colour (OpenGL 1.1, 1.2's
// imaging subset as OpenGL 1.4 took it into the core).
pub const COLOR_WRITEMASK: u32 = 0x0C23;
pub const INDEX_WRITEMASK: u32 = 0x0C21;
pub const COLOR_LOGIC_OP: u32 = 0x0BF2;
pub const INDEX_LOGIC_OP: u32 = 0x0BF1;
pub const LOGIC_OP_MODE: u32 = 0x0BF0;
pub const CLEAR: u32 = 0x1500;
pub const AND: u32 = 0x1501;
pub const AND_REVERSE: u32 = 0x1502;
pub const COPY: u32 = 0x1503;
pub const AND_INVERTED: u32 = 0x1504;
pub const NOOP: u32 = 0x1505;
pub const XOR: u32 = 0x1506;
pub const OR: u32 = 0x1507;
pub const NOR: u32 = 0x1508;
pub const EQUIV: u32 = 0x1509;
pub const OR_REVERSE: u32 = 0x150B;
pub const COPY_INVERTED: u32 = 0x150C;
pub const OR_INVERTED: u32 = 0x150D;
pub const NAND: u32 = 0x150E;
pub const SET: u32 = 0x150F;
pub const BLEND_DST: u32 = 0x0BE0;
pub const BLEND_SRC: u32 = 0x0BE1;
pub const CONSTANT_COLOR: u32 = 0x8001;
pub const ONE_MINUS_CONSTANT_COLOR: u32 = 0x8002;
pub const CONSTANT_ALPHA: u32 = 0x8003;
pub const ONE_MINUS_CONSTANT_ALPHA: u32 = 0x8004;
pub const BLEND_COLOR: u32 = 0x8005;
pub const FUNC_ADD: u32 = 0x8006;
pub const MIN: u32 = 0x8007;
pub const MAX: u32 = 0x8008;
pub const BLEND_EQUATION: u32 = 0x8009;
pub const FUNC_SUBTRACT: u32 = 0x800A;
pub const FUNC_REVERSE_SUBTRACT: u32 = 0x800B;

// Transposed matrices (OpenGL 1.3).
pub const TRANSPOSE_MODELVIEW_MATRIX: u32 = 0x84E3;
pub const TRANSPOSE_PROJECTION_MATRIX: u32 = 0x84E4;
pub const TRANSPOSE_TEXTURE_MATRIX: u32 = 0x84E5;

// The current edge flag.
pub const EDGE_FLAG: u32 = 0x0B43;

// Attribute groups (glPushAttrib, glPushClientAttrib) and their stacks.
pub const CURRENT_BIT: u32 = 0x0000_0001;
pub const POINT_BIT: u32 = 0x0000_0002;
pub const LINE_BIT: u32 = 0x0000_0004;
pub const POLYGON_BIT: u32 = 0x0000_0008;
pub const POLYGON_STIPPLE_BIT: u32 = 0x0000_0010;
pub const PIXEL_MODE_BIT: u32 = 0x0000_0020;
pub const LIGHTING_BIT: u32 = 0x0000_0040;
pub const FOG_BIT: u32 = 0x0000_0080;
pub const VIEWPORT_BIT: u32 = 0x0000_0800;
pub const TRANSFORM_BIT: u32 = 0x0000_1000;
pub const ENABLE_BIT: u32 = 0x0000_2000;
pub const HINT_BIT: u32 = 0x0000_8000;
pub const EVAL_BIT: u32 = 0x0001_0000;
pub const LIST_BIT: u32 = 0x0002_0000;
pub const TEXTURE_BIT: u32 = 0x0004_0000;
pub const SCISSOR_BIT: u32 = 0x0008_0000;
pub const ALL_ATTRIB_BITS: u32 = 0xFFFF_FFFF;
pub const CLIENT_PIXEL_STORE_BIT: u32 = 0x0000_0001;
pub const CLIENT_VERTEX_ARRAY_BIT: u32 = 0x0000_0002;
pub const CLIENT_ALL_ATTRIB_BITS: u32 = 0xFFFF_FFFF;
pub const ATTRIB_STACK_DEPTH: u32 = 0x0BB0;
pub const CLIENT_ATTRIB_STACK_DEPTH: u32 = 0x0BB1;
pub const MAX_ATTRIB_STACK_DEPTH: u32 = 0x0D35;
pub const MAX_CLIENT_ATTRIB_STACK_DEPTH: u32 = 0x0D3B;

// Client arrays (OpenGL 1.1).
pub const EDGE_FLAG_ARRAY: u32 = 0x8079;
pub const TEXTURE_COORD_ARRAY: u32 = 0x8078;
pub const INDEX_ARRAY: u32 = 0x8077;
pub const VERTEX_ARRAY_POINTER: u32 = 0x808E;
pub const NORMAL_ARRAY_POINTER: u32 = 0x808F;
pub const COLOR_ARRAY_POINTER: u32 = 0x8090;
pub const INDEX_ARRAY_POINTER: u32 = 0x8091;
pub const TEXTURE_COORD_ARRAY_POINTER: u32 = 0x8092;
pub const EDGE_FLAG_ARRAY_POINTER: u32 = 0x8093;
pub const V2F: u32 = 0x2A20;
pub const V3F: u32 = 0x2A21;
pub const C4UB_V2F: u32 = 0x2A22;
pub const C4UB_V3F: u32 = 0x2A23;
pub const C3F_V3F: u32 = 0x2A24;
pub const N3F_V3F: u32 = 0x2A25;
pub const C4F_N3F_V3F: u32 = 0x2A26;
pub const T2F_V3F: u32 = 0x2A27;
pub const T4F_V4F: u32 = 0x2A28;
pub const T2F_C4UB_V3F: u32 = 0x2A29;
pub const T2F_C3F_V3F: u32 = 0x2A2A;
pub const T2F_N3F_V3F: u32 = 0x2A2B;
pub const T2F_C4F_N3F_V3F: u32 = 0x2A2C;
pub const T4F_C4F_N3F_V4F: u32 = 0x2A2D;

// Pixel formats and packed types (glDrawPixels, glTexImage).
pub const COLOR_INDEX: u32 = 0x1900;
pub const STENCIL_INDEX: u32 = 0x1901;
pub const DEPTH_COMPONENT: u32 = 0x1902;
pub const RED: u32 = 0x1903;
pub const GREEN: u32 = 0x1904;
pub const BLUE: u32 = 0x1905;
pub const ALPHA: u32 = 0x1906;
pub const LUMINANCE_ALPHA: u32 = 0x190A;
pub const BITMAP: u32 = 0x1A00;
pub const BGR: u32 = 0x80E0;
pub const BGRA: u32 = 0x80E1;
pub const UNSIGNED_BYTE_3_3_2: u32 = 0x8032;
pub const UNSIGNED_BYTE_2_3_3_REV: u32 = 0x8362;
pub const UNSIGNED_SHORT_5_6_5: u32 = 0x8363;
pub const UNSIGNED_SHORT_5_6_5_REV: u32 = 0x8364;
pub const UNSIGNED_SHORT_4_4_4_4: u32 = 0x8033;
pub const UNSIGNED_SHORT_4_4_4_4_REV: u32 = 0x8365;
pub const UNSIGNED_SHORT_5_5_5_1: u32 = 0x8034;
pub const UNSIGNED_SHORT_1_5_5_5_REV: u32 = 0x8366;
pub const UNSIGNED_INT_8_8_8_8: u32 = 0x8035;
pub const UNSIGNED_INT_8_8_8_8_REV: u32 = 0x8367;
pub const UNSIGNED_INT_10_10_10_2: u32 = 0x8036;
pub const UNSIGNED_INT_2_10_10_10_REV: u32 = 0x8368;

// Texture internal formats.
pub const ALPHA4: u32 = 0x803B;
pub const ALPHA8: u32 = 0x803C;
pub const ALPHA12: u32 = 0x803D;
pub const ALPHA16: u32 = 0x803E;
pub const LUMINANCE4: u32 = 0x803F;
pub const LUMINANCE8: u32 = 0x8040;
pub const LUMINANCE12: u32 = 0x8041;
pub const LUMINANCE16: u32 = 0x8042;
pub const LUMINANCE4_ALPHA4: u32 = 0x8043;
pub const LUMINANCE6_ALPHA2: u32 = 0x8044;
pub const LUMINANCE8_ALPHA8: u32 = 0x8045;
pub const LUMINANCE12_ALPHA4: u32 = 0x8046;
pub const LUMINANCE12_ALPHA12: u32 = 0x8047;
pub const LUMINANCE16_ALPHA16: u32 = 0x8048;
pub const INTENSITY: u32 = 0x8049;
pub const INTENSITY4: u32 = 0x804A;
pub const INTENSITY8: u32 = 0x804B;
pub const INTENSITY12: u32 = 0x804C;
pub const INTENSITY16: u32 = 0x804D;
pub const R3_G3_B2: u32 = 0x2A10;
pub const RGB4: u32 = 0x804F;
pub const RGB5: u32 = 0x8050;
pub const RGB8: u32 = 0x8051;
pub const RGB10: u32 = 0x8052;
pub const RGB12: u32 = 0x8053;
pub const RGB16: u32 = 0x8054;
pub const RGBA2: u32 = 0x8055;
pub const RGBA4: u32 = 0x8056;
pub const RGB5_A1: u32 = 0x8057;
pub const RGBA8: u32 = 0x8058;
pub const RGB10_A2: u32 = 0x8059;
pub const RGBA12: u32 = 0x805A;
pub const RGBA16: u32 = 0x805B;

// Evaluator targets.
pub const MAP1_COLOR_4: u32 = 0x0D90;
pub const MAP1_INDEX: u32 = 0x0D91;
pub const MAP1_NORMAL: u32 = 0x0D92;
pub const MAP1_TEXTURE_COORD_1: u32 = 0x0D93;
pub const MAP1_TEXTURE_COORD_2: u32 = 0x0D94;
pub const MAP1_TEXTURE_COORD_3: u32 = 0x0D95;
pub const MAP1_TEXTURE_COORD_4: u32 = 0x0D96;
pub const MAP1_VERTEX_3: u32 = 0x0D97;
pub const MAP1_VERTEX_4: u32 = 0x0D98;
pub const MAP2_COLOR_4: u32 = 0x0DB0;
pub const MAP2_INDEX: u32 = 0x0DB1;
pub const MAP2_NORMAL: u32 = 0x0DB2;
pub const MAP2_TEXTURE_COORD_1: u32 = 0x0DB3;
pub const MAP2_TEXTURE_COORD_2: u32 = 0x0DB4;
pub const MAP2_TEXTURE_COORD_3: u32 = 0x0DB5;
pub const MAP2_TEXTURE_COORD_4: u32 = 0x0DB6;
pub const MAP2_VERTEX_3: u32 = 0x0DB7;
pub const MAP2_VERTEX_4: u32 = 0x0DB8;

// The accumulation buffer.
pub const ACCUM: u32 = 0x0100;
pub const LOAD: u32 = 0x0101;
pub const RETURN: u32 = 0x0102;
pub const MULT: u32 = 0x0103;
pub const ADD: u32 = 0x0104;
pub const ACCUM_RED_BITS: u32 = 0x0D58;
pub const ACCUM_GREEN_BITS: u32 = 0x0D59;
pub const ACCUM_BLUE_BITS: u32 = 0x0D5A;
pub const ACCUM_ALPHA_BITS: u32 = 0x0D5B;
pub const ACCUM_CLEAR_VALUE: u32 = 0x0B80;

// glPixelStore's other parameters.
pub const UNPACK_SWAP_BYTES: u32 = 0x0CF0;
pub const UNPACK_LSB_FIRST: u32 = 0x0CF1;
pub const UNPACK_ROW_LENGTH: u32 = 0x0CF2;
pub const UNPACK_SKIP_ROWS: u32 = 0x0CF3;
pub const UNPACK_SKIP_PIXELS: u32 = 0x0CF4;
pub const PACK_SWAP_BYTES: u32 = 0x0D00;
pub const PACK_LSB_FIRST: u32 = 0x0D01;
pub const PACK_ROW_LENGTH: u32 = 0x0D02;
pub const PACK_SKIP_ROWS: u32 = 0x0D03;
pub const PACK_SKIP_PIXELS: u32 = 0x0D04;
pub const UNPACK_SKIP_IMAGES: u32 = 0x806D;
pub const UNPACK_IMAGE_HEIGHT: u32 = 0x806E;
pub const PACK_SKIP_IMAGES: u32 = 0x806B;
pub const PACK_IMAGE_HEIGHT: u32 = 0x806C;

// Texturing (OpenGL 1.1–1.3 §3.8, §2.11.4).
pub const TEXTURE_1D: u32 = 0x0DE0;
pub const TEXTURE_2D: u32 = 0x0DE1;
pub const TEXTURE_3D: u32 = 0x806F;
pub const PROXY_TEXTURE_1D: u32 = 0x8063;
pub const PROXY_TEXTURE_2D: u32 = 0x8064;
pub const PROXY_TEXTURE_3D: u32 = 0x8070;
pub const TEXTURE_CUBE_MAP: u32 = 0x8513;
pub const PROXY_TEXTURE_CUBE_MAP: u32 = 0x851B;
pub const TEXTURE_CUBE_MAP_POSITIVE_X: u32 = 0x8515;
pub const TEXTURE_CUBE_MAP_NEGATIVE_X: u32 = 0x8516;
pub const TEXTURE_CUBE_MAP_POSITIVE_Y: u32 = 0x8517;
pub const TEXTURE_CUBE_MAP_NEGATIVE_Y: u32 = 0x8518;
pub const TEXTURE_CUBE_MAP_POSITIVE_Z: u32 = 0x8519;
pub const TEXTURE_CUBE_MAP_NEGATIVE_Z: u32 = 0x851A;
pub const TEXTURE_BINDING_1D: u32 = 0x8068;
pub const TEXTURE_BINDING_2D: u32 = 0x8069;
pub const TEXTURE_BINDING_3D: u32 = 0x806A;
pub const TEXTURE_BINDING_CUBE_MAP: u32 = 0x8514;
pub const MAX_CUBE_MAP_TEXTURE_SIZE: u32 = 0x851C;
pub const TEXTURE_MIN_FILTER: u32 = 0x2801;
pub const TEXTURE_MAG_FILTER: u32 = 0x2800;
pub const TEXTURE_WRAP_S: u32 = 0x2802;
pub const TEXTURE_WRAP_T: u32 = 0x2803;
pub const TEXTURE_WRAP_R: u32 = 0x8072;
pub const TEXTURE_BORDER_COLOR: u32 = 0x1004;
pub const TEXTURE_MIN_LOD: u32 = 0x813A;
pub const TEXTURE_MAX_LOD: u32 = 0x813B;
pub const TEXTURE_BASE_LEVEL: u32 = 0x813C;
pub const TEXTURE_MAX_LEVEL: u32 = 0x813D;
pub const TEXTURE_PRIORITY: u32 = 0x8066;
pub const TEXTURE_RESIDENT: u32 = 0x8067;
pub const NEAREST: u32 = 0x2600;
pub const NEAREST_MIPMAP_NEAREST: u32 = 0x2700;
pub const LINEAR_MIPMAP_NEAREST: u32 = 0x2701;
pub const NEAREST_MIPMAP_LINEAR: u32 = 0x2702;
pub const LINEAR_MIPMAP_LINEAR: u32 = 0x2703;
pub const REPEAT: u32 = 0x2901;
pub const CLAMP: u32 = 0x2900;
pub const CLAMP_TO_EDGE: u32 = 0x812F;
pub const CLAMP_TO_BORDER: u32 = 0x812D;
pub const MIRRORED_REPEAT: u32 = 0x8370;
pub const TEXTURE_ENV: u32 = 0x2300;
pub const TEXTURE_ENV_MODE: u32 = 0x2200;
pub const TEXTURE_ENV_COLOR: u32 = 0x2201;
pub const MODULATE: u32 = 0x2100;
pub const DECAL: u32 = 0x2101;
pub const COMBINE: u32 = 0x8570;
pub const COMBINE_RGB: u32 = 0x8571;
pub const COMBINE_ALPHA: u32 = 0x8572;
pub const SOURCE0_RGB: u32 = 0x8580;
pub const SOURCE1_RGB: u32 = 0x8581;
pub const SOURCE2_RGB: u32 = 0x8582;
pub const SOURCE0_ALPHA: u32 = 0x8588;
pub const SOURCE1_ALPHA: u32 = 0x8589;
pub const SOURCE2_ALPHA: u32 = 0x858A;
pub const OPERAND0_RGB: u32 = 0x8590;
pub const OPERAND1_RGB: u32 = 0x8591;
pub const OPERAND2_RGB: u32 = 0x8592;
pub const OPERAND0_ALPHA: u32 = 0x8598;
pub const OPERAND1_ALPHA: u32 = 0x8599;
pub const OPERAND2_ALPHA: u32 = 0x859A;
pub const RGB_SCALE: u32 = 0x8573;
pub const ADD_SIGNED: u32 = 0x8574;
pub const INTERPOLATE: u32 = 0x8575;
pub const SUBTRACT: u32 = 0x84E7;
pub const CONSTANT: u32 = 0x8576;
pub const PRIMARY_COLOR: u32 = 0x8577;
pub const PREVIOUS: u32 = 0x8578;
pub const DOT3_RGB: u32 = 0x86AE;
pub const DOT3_RGBA: u32 = 0x86AF;
pub const S: u32 = 0x2000;
pub const T: u32 = 0x2001;
pub const R: u32 = 0x2002;
pub const Q: u32 = 0x2003;
pub const TEXTURE_GEN_S: u32 = 0x0C60;
pub const TEXTURE_GEN_T: u32 = 0x0C61;
pub const TEXTURE_GEN_R: u32 = 0x0C62;
pub const TEXTURE_GEN_Q: u32 = 0x0C63;
pub const TEXTURE_GEN_MODE: u32 = 0x2500;
pub const OBJECT_PLANE: u32 = 0x2501;
pub const EYE_PLANE: u32 = 0x2502;
pub const OBJECT_LINEAR: u32 = 0x2401;
pub const EYE_LINEAR: u32 = 0x2400;
pub const SPHERE_MAP: u32 = 0x2402;
pub const NORMAL_MAP: u32 = 0x8511;
pub const REFLECTION_MAP: u32 = 0x8512;
pub const TEXTURE_WIDTH: u32 = 0x1000;
pub const TEXTURE_HEIGHT: u32 = 0x1001;
pub const TEXTURE_DEPTH: u32 = 0x8071;
pub const TEXTURE_INTERNAL_FORMAT: u32 = 0x1003;
pub const TEXTURE_COMPONENTS: u32 = 0x1003;
pub const TEXTURE_BORDER: u32 = 0x1005;
pub const TEXTURE_RED_SIZE: u32 = 0x805C;
pub const TEXTURE_GREEN_SIZE: u32 = 0x805D;
pub const TEXTURE_BLUE_SIZE: u32 = 0x805E;
pub const TEXTURE_ALPHA_SIZE: u32 = 0x805F;
pub const TEXTURE_LUMINANCE_SIZE: u32 = 0x8060;
pub const TEXTURE_INTENSITY_SIZE: u32 = 0x8061;
pub const TEXTURE0: u32 = 0x84C0;
pub const TEXTURE1: u32 = 0x84C1;
pub const TEXTURE2: u32 = 0x84C2;
pub const TEXTURE3: u32 = 0x84C3;
pub const ACTIVE_TEXTURE: u32 = 0x84E0;
pub const CLIENT_ACTIVE_TEXTURE: u32 = 0x84E1;
pub const MAX_TEXTURE_UNITS: u32 = 0x84E2;
pub const MAX_TEXTURE_SIZE: u32 = 0x0D33;
pub const MAX_3D_TEXTURE_SIZE: u32 = 0x8073;
pub const CURRENT_TEXTURE_COORDS: u32 = 0x0B03;
pub const TEXTURE_COMPRESSED: u32 = 0x86A1;
pub const TEXTURE_COMPRESSED_IMAGE_SIZE: u32 = 0x86A0;
pub const ALPHA_SCALE: u32 = 0x0D1C;

// Evaluators (OpenGL 1.3 §5.1).
pub const AUTO_NORMAL: u32 = 0x0D80;
pub const COEFF: u32 = 0x0A00;
pub const ORDER: u32 = 0x0A01;
pub const DOMAIN: u32 = 0x0A02;
pub const MAP1_GRID_DOMAIN: u32 = 0x0DD0;
pub const MAP1_GRID_SEGMENTS: u32 = 0x0DD1;
pub const MAP2_GRID_DOMAIN: u32 = 0x0DD2;
pub const MAP2_GRID_SEGMENTS: u32 = 0x0DD3;
pub const MAX_EVAL_ORDER: u32 = 0x0D30;
pub const NUM_COMPRESSED_TEXTURE_FORMATS: u32 = 0x86A2;
pub const COMPRESSED_TEXTURE_FORMATS: u32 = 0x86A3;
pub const MULTISAMPLE: u32 = 0x809D;
pub const SAMPLE_ALPHA_TO_COVERAGE: u32 = 0x809E;
pub const SAMPLE_ALPHA_TO_ONE: u32 = 0x809F;
pub const SAMPLE_COVERAGE: u32 = 0x80A0;
pub const SAMPLE_COVERAGE_VALUE: u32 = 0x80AA;
pub const SAMPLE_COVERAGE_INVERT: u32 = 0x80AB;
pub const SAMPLE_BUFFERS: u32 = 0x80A8;
pub const SAMPLES: u32 = 0x80A9;
pub const MULTISAMPLE_BIT: u32 = 0x20000000;
pub const CURRENT_INDEX: u32 = 0x0B01;
pub const INDEX_CLEAR_VALUE: u32 = 0x0C20;
pub const RENDER: u32 = 0x1C00;
pub const SELECT: u32 = 0x1C02;
pub const FEEDBACK: u32 = 0x1C01;
pub const RENDER_MODE: u32 = 0x0C40;
pub const NAME_STACK_DEPTH: u32 = 0x0D70;
pub const MAX_NAME_STACK_DEPTH: u32 = 0x0D37;
pub const SELECTION_BUFFER_SIZE: u32 = 0x0DF4;
/// GL_2D and its kin: a Rust name cannot start with a digit.
pub const GL_2D: u32 = 0x0600;
pub const GL_3D: u32 = 0x0601;
pub const GL_3D_COLOR: u32 = 0x0602;
pub const GL_3D_COLOR_TEXTURE: u32 = 0x0603;
pub const GL_4D_COLOR_TEXTURE: u32 = 0x0604;
pub const PASS_THROUGH_TOKEN: u32 = 0x0700;
pub const POINT_TOKEN: u32 = 0x0701;
pub const LINE_TOKEN: u32 = 0x0702;
pub const POLYGON_TOKEN: u32 = 0x0703;
pub const BITMAP_TOKEN: u32 = 0x0704;
pub const DRAW_PIXEL_TOKEN: u32 = 0x0705;
pub const COPY_PIXEL_TOKEN: u32 = 0x0706;
pub const LINE_RESET_TOKEN: u32 = 0x0707;
pub const FEEDBACK_BUFFER_POINTER: u32 = 0x0DF0;
pub const FEEDBACK_BUFFER_SIZE: u32 = 0x0DF1;
pub const FEEDBACK_BUFFER_TYPE: u32 = 0x0DF2;
pub const CURRENT_RASTER_TEXTURE_COORDS: u32 = 0x0B06;
pub const SELECTION_BUFFER_POINTER: u32 = 0x0DF3;
pub const MAX_PIXEL_MAP_TABLE: u32 = 0x0D34;
pub const MAP_COLOR: u32 = 0x0D10;
pub const MAP_STENCIL: u32 = 0x0D11;
pub const INDEX_SHIFT: u32 = 0x0D12;
pub const INDEX_OFFSET: u32 = 0x0D13;
pub const RED_SCALE: u32 = 0x0D14;
pub const RED_BIAS: u32 = 0x0D15;
pub const GREEN_SCALE: u32 = 0x0D18;
pub const GREEN_BIAS: u32 = 0x0D19;
pub const BLUE_SCALE: u32 = 0x0D1A;
pub const BLUE_BIAS: u32 = 0x0D1B;
pub const ALPHA_BIAS: u32 = 0x0D1D;
pub const DEPTH_SCALE: u32 = 0x0D1E;
pub const DEPTH_BIAS: u32 = 0x0D1F;
pub const PIXEL_MAP_I_TO_I_SIZE: u32 = 0x0CB0;
pub const PIXEL_MAP_S_TO_S_SIZE: u32 = 0x0CB1;
pub const PIXEL_MAP_I_TO_R_SIZE: u32 = 0x0CB2;
pub const PIXEL_MAP_I_TO_G_SIZE: u32 = 0x0CB3;
pub const PIXEL_MAP_I_TO_B_SIZE: u32 = 0x0CB4;
pub const PIXEL_MAP_I_TO_A_SIZE: u32 = 0x0CB5;
pub const PIXEL_MAP_R_TO_R_SIZE: u32 = 0x0CB6;
pub const PIXEL_MAP_G_TO_G_SIZE: u32 = 0x0CB7;
pub const PIXEL_MAP_B_TO_B_SIZE: u32 = 0x0CB8;
pub const PIXEL_MAP_A_TO_A_SIZE: u32 = 0x0CB9;
pub const PIXEL_MAP_I_TO_I: u32 = 0x0C70;
pub const PIXEL_MAP_S_TO_S: u32 = 0x0C71;
pub const PIXEL_MAP_I_TO_R: u32 = 0x0C72;
pub const PIXEL_MAP_I_TO_G: u32 = 0x0C73;
pub const PIXEL_MAP_I_TO_B: u32 = 0x0C74;
pub const PIXEL_MAP_I_TO_A: u32 = 0x0C75;
pub const PIXEL_MAP_R_TO_R: u32 = 0x0C76;
pub const PIXEL_MAP_G_TO_G: u32 = 0x0C77;
pub const PIXEL_MAP_B_TO_B: u32 = 0x0C78;
pub const PIXEL_MAP_A_TO_A: u32 = 0x0C79;

mod ext;
pub use ext::*;
