//! glTexImage's fast paths (client bytes kept as bytes, each value's quantized component looked
//! up; client floats quantized straight) against each other and the general path (the same
//! image as shorts): the same texels for every colour format, internal format and unpack
//! layout, with and without pixel transfer.

use super::*;

/// Level 0 of the bound 2D texture read back as RGBA floats.
fn level0(c: &mut Context) -> Vec<f32> {
    tex_level(c, 0, gl::FLOAT)
        .chunks_exact(4)
        .map(|b| f32::from_ne_bytes([b[0], b[1], b[2], b[3]]))
        .collect()
}

/// glTexImage2D of a `w` × `h` image in `format` and `kind` to level 0 (internal format
/// `internal`), read back as [`level0`] gives it.
fn upload(
    c: &mut Context,
    internal: u32,
    (w, h): (usize, usize),
    format: u32,
    kind: u32,
    data: &[u8],
) -> Vec<f32> {
    c.tex_image_2d(
        gl::TEXTURE_2D,
        0,
        internal as i32,
        w as i32,
        h as i32,
        0,
        format,
        kind,
        Some(data),
    );
    assert_eq!(
        c.get_error(),
        gl::NO_ERROR,
        "{format:#x} {internal:#x} {kind:#x}"
    );
    level0(c)
}

const FORMATS: [(u32, usize); 9] = [
    (gl::RGBA, 4),
    (gl::BGRA, 4),
    (gl::RGB, 3),
    (gl::BGR, 3),
    (gl::LUMINANCE, 1),
    (gl::LUMINANCE_ALPHA, 2),
    (gl::ALPHA, 1),
    (gl::RED, 1),
    (gl::GREEN, 1),
];

const INTERNAL: [u32; 9] = [
    gl::RGBA8,
    gl::RGBA4,
    gl::RGBA16,
    gl::RGB,
    gl::R3_G3_B2,
    gl::LUMINANCE12,
    gl::LUMINANCE4_ALPHA4,
    gl::INTENSITY,
    gl::ALPHA16,
];

#[test]
fn byte_images_give_the_texels_their_float_images_give() {
    let (w, h) = (4, 2);
    for (format, comps) in FORMATS {
        for internal in INTERNAL {
            for transfer in [false, true] {
                let values: Vec<u8> = (0..w * h * comps).map(|i| (i * 37 % 256) as u8).collect();
                let mut c = ctx();
                if transfer {
                    c.pixel_transfer(gl::RED_SCALE, 0.5);
                    c.pixel_transfer(gl::ALPHA_BIAS, 0.25);
                }
                // Bytes, in rows of w + 2 groups padded to 8, the first 2 groups skipped.
                c.pixel_store(gl::UNPACK_ALIGNMENT, 8);
                c.pixel_store(gl::UNPACK_SKIP_PIXELS, 2);
                c.pixel_store(gl::UNPACK_ROW_LENGTH, (w + 2) as i32);
                let row = ((w + 2) * comps).div_ceil(8) * 8;
                let mut bytes = vec![0xEEu8; row * h];
                for j in 0..h {
                    for i in 0..w * comps {
                        bytes[j * row + 2 * comps + i] = values[j * w * comps + i];
                    }
                }
                let from_bytes =
                    upload(&mut c, internal, (w, h), format, gl::UNSIGNED_BYTE, &bytes);
                // The same values as tight floats.
                c.pixel_store(gl::UNPACK_ALIGNMENT, 4);
                c.pixel_store(gl::UNPACK_SKIP_PIXELS, 0);
                c.pixel_store(gl::UNPACK_ROW_LENGTH, 0);
                let floats: Vec<u8> = values
                    .iter()
                    .flat_map(|&v| (f32::from(v) / 255.0).to_ne_bytes())
                    .collect();
                let from_floats = upload(&mut c, internal, (w, h), format, gl::FLOAT, &floats);
                assert_eq!(
                    from_bytes, from_floats,
                    "format {format:#x}, internal {internal:#x}, transfer {transfer}"
                );
                // The general path (shorts: v · 257 stands for v / 255 exactly), and the floats
                // byte-swapped.
                let shorts: Vec<u8> = values
                    .iter()
                    .flat_map(|&v| (u16::from(v) * 257).to_ne_bytes())
                    .collect();
                let from_shorts = upload(
                    &mut c,
                    internal,
                    (w, h),
                    format,
                    gl::UNSIGNED_SHORT,
                    &shorts,
                );
                assert_eq!(from_shorts, from_floats, "shorts {format:#x} {internal:#x}");
                let swapped: Vec<u8> = floats
                    .chunks_exact(4)
                    .flat_map(|b| [b[3], b[2], b[1], b[0]])
                    .collect();
                c.pixel_store(gl::UNPACK_SWAP_BYTES, 1);
                let from_swapped = upload(&mut c, internal, (w, h), format, gl::FLOAT, &swapped);
                c.pixel_store(gl::UNPACK_SWAP_BYTES, 0);
                assert_eq!(
                    from_swapped, from_floats,
                    "swapped {format:#x} {internal:#x}"
                );
            }
        }
    }
}

#[test]
fn byte_images_in_lists_and_sub_images_take_the_same_path() {
    let mut c = ctx();
    let image: Vec<u8> = (0..4 * 4 * 4).map(|i| (i * 11) as u8).collect();
    c.new_list(1, gl::COMPILE);
    c.tex_image_2d(
        gl::TEXTURE_2D,
        0,
        gl::RGBA as i32,
        4,
        4,
        0,
        gl::RGBA,
        gl::UNSIGNED_BYTE,
        Some(&image),
    );
    c.end_list();
    // The list keeps the image as it was read: a later unpack setting does not change it.
    c.pixel_store(gl::UNPACK_SKIP_ROWS, 1);
    c.call_list(1);
    let expected: Vec<f32> = image.iter().map(|&v| f32::from(v) / 255.0).collect();
    assert_eq!(level0(&mut c), expected);
    // A sub-image in bytes with the skip: rows 1..3 of `image` into rows 0..2.
    c.tex_sub_image_2d(
        gl::TEXTURE_2D,
        0,
        [0, 0],
        [4, 2],
        gl::RGBA,
        gl::UNSIGNED_BYTE,
        &image,
    );
    let got = level0(&mut c);
    assert_eq!(&got[..32], &expected[16..48]);
    assert_eq!(&got[32..], &expected[32..]);
    // Short data is still refused.
    c.pixel_store(gl::UNPACK_SKIP_ROWS, 0);
    c.tex_image_2d(
        gl::TEXTURE_2D,
        0,
        gl::RGBA as i32,
        4,
        4,
        0,
        gl::RGBA,
        gl::UNSIGNED_BYTE,
        Some(&image[..63]),
    );
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
}
