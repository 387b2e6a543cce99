//! Unpacking and packing against hand-worked bytes and round trips.

use super::*;

fn layout(w: i32, h: i32, format: u32, kind: u32) -> Layout {
    Layout::new(Store::default(), w, h, 1, format, kind).unwrap()
}

#[test]
fn bytes_shorts_ints_and_floats_become_values() {
    let l = layout(2, 1, gl::RGB, gl::UNSIGNED_BYTE);
    let g = l.unpack(&[255, 0, 51, 102, 204, 255]).unwrap();
    assert_eq!(g[0][..4], [1.0, 0.0, 0.2, 1.0]);
    assert_eq!(g[1][..4], [0.4, 0.8, 1.0, 1.0]);
    // Signed: (2c + 1) / (2⁸ − 1); −128 is −1, 127 is 1.
    let l = layout(1, 1, gl::LUMINANCE_ALPHA, gl::BYTE);
    let g = l.unpack(&[127, 0x80]).unwrap();
    assert_eq!(g[0][..4], [1.0, 1.0, 1.0, -1.0]);
    let l = layout(1, 1, gl::ALPHA, gl::UNSIGNED_SHORT);
    let g = l.unpack(&0x8000u16.to_ne_bytes()).unwrap();
    assert_eq!(g[0][..3], [0.0, 0.0, 0.0]);
    assert!((g[0][3] - 32768.0 / 65535.0).abs() < 1e-15);
    let l = layout(1, 1, gl::DEPTH_COMPONENT, gl::FLOAT);
    assert_eq!(l.unpack(&0.25f32.to_ne_bytes()).unwrap()[0][4], 0.25);
    let l = layout(1, 1, gl::STENCIL_INDEX, gl::UNSIGNED_INT);
    assert_eq!(l.unpack(&70_000u32.to_ne_bytes()).unwrap()[0][5], 70_000.0);
    // BGRA: blue first.
    let l = layout(1, 1, gl::BGRA, gl::UNSIGNED_BYTE);
    assert_eq!(
        l.unpack(&[255, 0, 0, 0]).unwrap()[0][..4],
        [0.0, 0.0, 1.0, 0.0]
    );
}

#[test]
fn packed_types_split_their_fields_in_the_formats_order() {
    let one = |format: u32, kind: u32, word: u32, bytes: usize| {
        let l = layout(1, 1, format, kind);
        l.unpack(&word.to_ne_bytes()[..bytes]).unwrap()[0]
    };
    // 5_6_5: red the top five bits.
    assert_eq!(
        one(gl::RGB, gl::UNSIGNED_SHORT_5_6_5, 0xF800, 2)[..3],
        [1.0, 0.0, 0.0]
    );
    assert_eq!(
        one(gl::RGB, gl::UNSIGNED_SHORT_5_6_5_REV, 0x001F, 2)[..3],
        [1.0, 0.0, 0.0]
    );
    assert_eq!(
        one(gl::RGB, gl::UNSIGNED_BYTE_3_3_2, 0x03, 1)[..3],
        [0.0, 0.0, 1.0]
    );
    assert_eq!(
        one(gl::RGB, gl::UNSIGNED_BYTE_2_3_3_REV, 0xC0, 1)[..3],
        [0.0, 0.0, 1.0]
    );
    assert_eq!(
        one(gl::RGBA, gl::UNSIGNED_SHORT_4_4_4_4, 0x000F, 2)[..4],
        [0.0, 0.0, 0.0, 1.0]
    );
    assert_eq!(
        one(gl::RGBA, gl::UNSIGNED_SHORT_4_4_4_4_REV, 0x000F, 2)[..4],
        [1.0, 0.0, 0.0, 0.0]
    );
    assert_eq!(
        one(gl::RGBA, gl::UNSIGNED_SHORT_5_5_5_1, 0x0001, 2)[..4],
        [0.0, 0.0, 0.0, 1.0]
    );
    assert_eq!(
        one(gl::RGBA, gl::UNSIGNED_SHORT_1_5_5_5_REV, 0x8000, 2)[..4],
        [0.0, 0.0, 0.0, 1.0]
    );
    assert_eq!(
        one(gl::RGBA, gl::UNSIGNED_INT_8_8_8_8, 0xFF00_0000, 4)[..4],
        [1.0, 0.0, 0.0, 0.0]
    );
    // BGRA with 8_8_8_8_REV: the lowest byte is blue (the common little-endian BGRA).
    assert_eq!(
        one(gl::BGRA, gl::UNSIGNED_INT_8_8_8_8_REV, 0x0000_00FF, 4)[..4],
        [0.0, 0.0, 1.0, 0.0]
    );
    assert_eq!(
        one(gl::RGBA, gl::UNSIGNED_INT_10_10_10_2, 0x0000_0003, 4)[..4],
        [0.0, 0.0, 0.0, 1.0]
    );
    assert_eq!(
        one(gl::RGBA, gl::UNSIGNED_INT_2_10_10_10_REV, 0x0000_03FF, 4)[..4],
        [1.0, 0.0, 0.0, 0.0]
    );
    // A packed type whose fields do not match the format's components.
    assert_eq!(
        Layout::new(
            Store::default(),
            1,
            1,
            1,
            gl::RGBA,
            gl::UNSIGNED_SHORT_5_6_5
        ),
        Err(Refused::Operation)
    );
    assert_eq!(
        Layout::new(Store::default(), 1, 1, 1, gl::BGR, gl::UNSIGNED_SHORT_5_6_5),
        Err(Refused::Operation),
        "the three-field types are for RGB only"
    );
    assert_eq!(
        Layout::new(Store::default(), 1, 1, 1, gl::RGB, gl::BITMAP),
        Err(Refused::Operation)
    );
    assert_eq!(
        Layout::new(Store::default(), 1, 1, 1, 0x1234, gl::BYTE),
        Err(Refused::Enum)
    );
    assert_eq!(
        Layout::new(Store::default(), 1, 1, 1, gl::RGB, 0x1234),
        Err(Refused::Enum)
    );
    assert_eq!(
        Layout::new(Store::default(), -1, 1, 1, gl::RGB, gl::BYTE),
        Err(Refused::Value)
    );
}

#[test]
fn the_store_addresses_rows_images_and_skips() {
    // A 2 × 2 RGB byte image out of a 3-wide, 4-aligned store, one pixel and one row in.
    let store = Store {
        row_length: 3,
        skip_pixels: 1,
        skip_rows: 1,
        ..Store::default()
    };
    // Rows of 9 bytes padded to 12.
    let mut data = vec![0u8; 36];
    for j in 0..3 {
        for i in 0..3 {
            data[j * 12 + i * 3] = (10 * j + i) as u8;
        }
    }
    let l = Layout::new(store, 2, 2, 1, gl::RGB, gl::UNSIGNED_BYTE).unwrap();
    assert_eq!(l.extent(), 2 * 12 + 3 * 3);
    let reds: Vec<u8> = l
        .unpack(&data)
        .unwrap()
        .iter()
        .map(|g| (g[0] * 255.0).round() as u8)
        .collect();
    assert_eq!(reds, [11, 12, 21, 22]);
    assert!(l.unpack(&data[..30]).is_none(), "too short");
    // Alignment 1 packs rows tight; 8 pads them.
    let tight = Store {
        alignment: 1,
        ..Store::default()
    };
    assert_eq!(
        Layout::new(tight, 3, 2, 1, gl::RGB, gl::UNSIGNED_BYTE)
            .unwrap()
            .extent(),
        18
    );
    let wide = Store {
        alignment: 8,
        ..Store::default()
    };
    assert_eq!(
        Layout::new(wide, 3, 2, 1, gl::RGB, gl::UNSIGNED_BYTE)
            .unwrap()
            .extent(),
        25
    );
    // Images: image height 3 rows of a 1 × 2 image, the second image skipped into.
    let store = Store {
        alignment: 1,
        image_height: 3,
        skip_images: 1,
        ..Store::default()
    };
    let l = Layout::new(store, 1, 2, 2, gl::LUMINANCE, gl::UNSIGNED_BYTE).unwrap();
    let data: Vec<u8> = (0..9).map(|k| k * 20).collect();
    let l_of: Vec<u8> = l
        .unpack(&data)
        .unwrap()
        .iter()
        .map(|g| (g[0] * 255.0).round() as u8)
        .collect();
    assert_eq!(l_of, [60, 80, 120, 140]);
}

#[test]
fn swapped_bytes_and_bits_first_from_either_end() {
    let store = Store {
        swap_bytes: true,
        ..Store::default()
    };
    let l = Layout::new(store, 1, 1, 1, gl::ALPHA, gl::UNSIGNED_SHORT).unwrap();
    let g = l.unpack(&[0x12, 0x34]).unwrap();
    let want = f64::from(u16::from_ne_bytes([0x34, 0x12])) / 65535.0;
    assert_eq!(g[0][3], want);
    // Bitmaps: 0b1000_0001 read from the top bit, and from the bottom.
    let l = Layout::new(Store::default(), 3, 1, 1, gl::COLOR_INDEX, gl::BITMAP).unwrap();
    let bits: Vec<f64> = l
        .unpack(&[0b1000_0001])
        .unwrap()
        .iter()
        .map(|g| g[5])
        .collect();
    assert_eq!(bits, [1.0, 0.0, 0.0]);
    let lsb = Store {
        lsb_first: true,
        ..Store::default()
    };
    let l = Layout::new(lsb, 3, 1, 1, gl::COLOR_INDEX, gl::BITMAP).unwrap();
    let bits: Vec<f64> = l
        .unpack(&[0b0000_0110])
        .unwrap()
        .iter()
        .map(|g| g[5])
        .collect();
    assert_eq!(bits, [0.0, 1.0, 1.0]);
}

/// Packing then unpacking gives the values back, to the type's precision, under a store
/// with skips, row length, alignment and swapped bytes; the skipped bytes stay untouched.
#[test]
fn packed_images_unpack_to_what_was_packed() {
    let store = Store {
        alignment: 8,
        row_length: 5,
        skip_pixels: 1,
        skip_rows: 1,
        swap_bytes: true,
        ..Store::default()
    };
    let groups: Vec<[f64; 6]> = (0..6)
        .map(|k| {
            let v = k as f64 / 5.0;
            [v, 1.0 - v, 0.5, v * v, v, (k * 7) as f64]
        })
        .collect();
    for (format, kind, tol) in [
        (gl::RGBA, gl::UNSIGNED_BYTE, 0.5 / 255.0),
        (gl::BGRA, gl::UNSIGNED_INT_8_8_8_8_REV, 0.5 / 255.0),
        (gl::RGB, gl::UNSIGNED_SHORT_5_6_5, 0.5 / 31.0),
        (gl::RGBA, gl::UNSIGNED_SHORT, 0.5 / 65535.0),
        (gl::RGBA, gl::FLOAT, 1e-7),
        (gl::RGBA, gl::SHORT, 1.0 / 65535.0),
        (gl::DEPTH_COMPONENT, gl::UNSIGNED_INT, 1e-9),
        (gl::STENCIL_INDEX, gl::UNSIGNED_BYTE, 0.0),
    ] {
        let l = Layout::new(store, 3, 2, 1, format, kind).unwrap();
        let mut out = vec![0xEEu8; l.extent()];
        assert!(l.pack(&groups, &mut out));
        assert_eq!(out[0], 0xEE, "the skipped bytes are kept");
        let back = l.unpack(&out).unwrap();
        for (g, b) in groups.iter().zip(&back) {
            for &c in components(format).unwrap() {
                let c = if c == 6 { 0 } else { c };
                assert!(
                    (g[c] - b[c]).abs() <= tol,
                    "{format:#x} {kind:#x}: {} vs {}",
                    g[c],
                    b[c]
                );
            }
        }
    }
    // LUMINANCE is R + G + B, clamped; a bitmap keeps the low bit of each index.
    let l = Layout::new(Store::default(), 2, 1, 1, gl::LUMINANCE, gl::UNSIGNED_BYTE).unwrap();
    let mut out = vec![0u8; l.extent()];
    l.pack(
        &[
            [0.1, 0.2, 0.3, 1.0, 0.0, 0.0],
            [0.5, 0.5, 0.5, 1.0, 0.0, 0.0],
        ],
        &mut out,
    );
    assert_eq!(&out[..2], &[153, 255]);
    let l = Layout::new(Store::default(), 3, 1, 1, gl::STENCIL_INDEX, gl::BITMAP).unwrap();
    let mut out = vec![0u8; l.extent()];
    l.pack(
        &[
            [0.0; 6],
            [0.0, 0.0, 0.0, 0.0, 0.0, 1.0],
            [0.0, 0.0, 0.0, 0.0, 0.0, 3.0],
        ],
        &mut out,
    );
    assert_eq!(out[0], 0b0110_0000);
    assert!(!l.pack(&[], &mut out), "too few groups");
}
