//! glDrawPixels in every format and type family under glPixelStore's settings, into the colour,
//! depth and stencil buffers, and glBitmap read LSB first.

use super::*;

/// Component c of pixel (i, j) of the pattern.
fn v(i: i32, j: i32, c: i32) -> u8 {
    (13 * i + 29 * j + 71 * c).rem_euclid(256) as u8
}

fn words16(w: &[u16]) -> Vec<u8> {
    w.iter().flat_map(|x| x.to_ne_bytes()).collect()
}

fn words32(w: &[u32]) -> Vec<u8> {
    w.iter().flat_map(|x| x.to_ne_bytes()).collect()
}

fn floats(f: &[f32]) -> Vec<u8> {
    f.iter().flat_map(|x| x.to_ne_bytes()).collect()
}

/// The pattern in nine encodings (a 20-wide store with skips; BGRA; 5_6_5; 4_4_4_4_REV;
/// 8_8_8_8; LUMINANCE_ALPHA floats; swapped unsigned shorts; 2_3_3_REV; signed RED), zoomed 2×;
/// a depth ramp and a quad tested against it; a stencil checker and a rectangle through it; a
/// bitmap read LSB first, 3 bits in.
#[test]
fn pixel_formats_match_mesa() {
    const W: i32 = 16;
    const H: i32 = 12;
    let each = |f: &mut dyn FnMut(i32, i32)| {
        for j in 0..H {
            for i in 0..W {
                f(i, j);
            }
        }
    };
    run("pixel_formats", 200, 200, |c| {
        c.clear_color(0.2, 0.2, 0.25, 1.0);
        c.clear_stencil(0);
        c.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT);
        project_2d(c, 0.0, 200.0, 0.0, 200.0);
        c.pixel_zoom(2.0, 2.0);
        // 1: RGB bytes out of a 20 × 14 store, 2 pixels and 1 row in.
        let mut bytes = vec![0u8; 20 * 14 * 3];
        for j in 0..14 {
            for i in 0..20 {
                for k in 0..3 {
                    bytes[((j * 20 + i) * 3 + k) as usize] = v(i - 2, j - 1, k);
                }
            }
        }
        c.pixel_store(gl::UNPACK_ALIGNMENT, 1);
        c.pixel_store(gl::UNPACK_ROW_LENGTH, 20);
        c.pixel_store(gl::UNPACK_SKIP_PIXELS, 2);
        c.pixel_store(gl::UNPACK_SKIP_ROWS, 1);
        c.raster_pos4(4.0, 170.0, 0.0, 1.0);
        c.draw_pixels(W, H, gl::RGB, gl::UNSIGNED_BYTE, bytes);
        c.pixel_store(gl::UNPACK_ROW_LENGTH, 0);
        c.pixel_store(gl::UNPACK_SKIP_PIXELS, 0);
        c.pixel_store(gl::UNPACK_SKIP_ROWS, 0);
        c.pixel_store(gl::UNPACK_ALIGNMENT, 4);
        // 2: BGRA bytes.
        let mut bgra = Vec::new();
        each(&mut |i, j| bgra.extend([v(i, j, 2), v(i, j, 1), v(i, j, 0), 255]));
        c.raster_pos4(40.0, 170.0, 0.0, 1.0);
        c.draw_pixels(W, H, gl::BGRA, gl::UNSIGNED_BYTE, bgra);
        // 3: RGB 5_6_5.
        let mut s = Vec::new();
        each(&mut |i, j| {
            let (r, g, b) = (
                u16::from(v(i, j, 0)),
                u16::from(v(i, j, 1)),
                u16::from(v(i, j, 2)),
            );
            s.push(((r >> 3) << 11) | ((g >> 2) << 5) | (b >> 3));
        });
        c.raster_pos4(76.0, 170.0, 0.0, 1.0);
        c.draw_pixels(W, H, gl::RGB, gl::UNSIGNED_SHORT_5_6_5, words16(&s));
        // 4: RGBA 4_4_4_4_REV.
        let mut s = Vec::new();
        each(&mut |i, j| {
            let (r, g, b) = (
                u16::from(v(i, j, 0)),
                u16::from(v(i, j, 1)),
                u16::from(v(i, j, 2)),
            );
            s.push((r >> 4) | ((g >> 4) << 4) | ((b >> 4) << 8) | (15 << 12));
        });
        c.raster_pos4(112.0, 170.0, 0.0, 1.0);
        c.draw_pixels(W, H, gl::RGBA, gl::UNSIGNED_SHORT_4_4_4_4_REV, words16(&s));
        // 5: RGBA 8_8_8_8.
        let mut w = Vec::new();
        each(&mut |i, j| {
            let (r, g, b) = (
                u32::from(v(i, j, 0)),
                u32::from(v(i, j, 1)),
                u32::from(v(i, j, 2)),
            );
            w.push((r << 24) | (g << 16) | (b << 8) | 255);
        });
        c.raster_pos4(148.0, 170.0, 0.0, 1.0);
        c.draw_pixels(W, H, gl::RGBA, gl::UNSIGNED_INT_8_8_8_8, words32(&w));
        // 6: LUMINANCE_ALPHA floats.
        let mut f = Vec::new();
        each(&mut |i, j| f.extend([f32::from(v(i, j, 0)) / 255.0, 1.0]));
        c.raster_pos4(4.0, 136.0, 0.0, 1.0);
        c.draw_pixels(W, H, gl::LUMINANCE_ALPHA, gl::FLOAT, floats(&f));
        // 7: LUMINANCE unsigned shorts, bytes swapped.
        let mut s = Vec::new();
        each(&mut |i, j| s.push((u16::from(v(i, j, 1)) * 257).swap_bytes()));
        c.pixel_store(gl::UNPACK_SWAP_BYTES, 1);
        c.raster_pos4(40.0, 136.0, 0.0, 1.0);
        c.draw_pixels(W, H, gl::LUMINANCE, gl::UNSIGNED_SHORT, words16(&s));
        c.pixel_store(gl::UNPACK_SWAP_BYTES, 0);
        // 8: RGB 2_3_3_REV.
        let mut b = Vec::new();
        each(&mut |i, j| {
            b.push((v(i, j, 0) >> 5) | ((v(i, j, 1) >> 5) << 3) | ((v(i, j, 2) >> 6) << 6))
        });
        c.pixel_store(gl::UNPACK_ALIGNMENT, 1);
        c.raster_pos4(76.0, 136.0, 0.0, 1.0);
        c.draw_pixels(W, H, gl::RGB, gl::UNSIGNED_BYTE_2_3_3_REV, b);
        // 9: RED signed bytes.
        let mut b = Vec::new();
        each(&mut |i, j| b.push((i32::from(v(i, j, 0)) - 128) as i8 as u8));
        c.raster_pos4(112.0, 136.0, 0.0, 1.0);
        c.draw_pixels(W, H, gl::RED, gl::BYTE, b);
        c.pixel_store(gl::UNPACK_ALIGNMENT, 4);
        // A depth ramp, then a quad at depth ½ where the ramp is farther.
        let mut f = Vec::new();
        each(&mut |i, _| f.push(i as f32 / (W - 1) as f32));
        c.enable(gl::DEPTH_TEST);
        c.depth_func(gl::ALWAYS);
        c.color3(0.5, 0.5, 0.5);
        c.raster_pos4(4.0, 90.0, 0.0, 1.0);
        c.draw_pixels(W, H, gl::DEPTH_COMPONENT, gl::FLOAT, floats(&f));
        c.depth_func(gl::LESS);
        c.color3(1.0, 0.2, 0.2);
        c.rect(0.0, 80.0, 60.0, 130.0);
        c.disable(gl::DEPTH_TEST);
        // A stencil checker, then a rectangle where it is 1.
        let mut b = Vec::new();
        each(&mut |i, j| b.push((((i / 4) + (j / 4)) % 2) as u8));
        c.pixel_store(gl::UNPACK_ALIGNMENT, 1);
        c.raster_pos4(76.0, 90.0, 0.0, 1.0);
        c.draw_pixels(W, H, gl::STENCIL_INDEX, gl::UNSIGNED_BYTE, b);
        c.pixel_store(gl::UNPACK_ALIGNMENT, 4);
        c.enable(gl::STENCIL_TEST);
        c.stencil_func(gl::EQUAL, 1, 0xFF);
        c.color3(0.2, 1.0, 0.4);
        c.rect(70.0, 80.0, 120.0, 130.0);
        c.disable(gl::STENCIL_TEST);
        // A bitmap read LSB first, 3 bits into each row of 2 bytes.
        let bits = vec![
            0x81, 0x42, 0x24, 0x18, 0x18, 0x24, 0x42, 0x81, 0xff, 0x00, 0xaa, 0x55,
        ];
        c.pixel_zoom(1.0, 1.0);
        c.pixel_store(gl::UNPACK_LSB_FIRST, 1);
        c.pixel_store(gl::UNPACK_SKIP_PIXELS, 3);
        c.pixel_store(gl::UNPACK_ALIGNMENT, 2);
        c.color3(1.0, 1.0, 0.2);
        c.raster_pos4(140.0, 100.0, 0.0, 1.0);
        c.bitmap(8, 6, 0.0, 0.0, 10.0, 0.0, bits.clone());
        c.bitmap(8, 6, 0.0, 0.0, 10.0, 0.0, bits);
        c.pixel_store(gl::UNPACK_LSB_FIRST, 0);
        c.pixel_store(gl::UNPACK_SKIP_PIXELS, 0);
        c.pixel_store(gl::UNPACK_ALIGNMENT, 4);
    });
}

/// glReadPixels under GL_PACK_*: a smooth square over a depth-tested, stencilled scene read
/// back as RGB 5_6_5, as BGRA 8_8_8_8_REV into a 40-wide store with skips (over a grey
/// buffer, whose skipped bytes must stay), as LUMINANCE floats, the depth buffer as unsigned
/// shorts and the stencil buffer as bytes (times 60), each drawn again beside it.
#[test]
fn read_formats_match_mesa() {
    const W: i32 = 32;
    const H: i32 = 24;
    run("read_formats", 200, 200, |c| {
        c.clear_color(0.1, 0.1, 0.15, 1.0);
        c.clear_stencil(0);
        c.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT);
        c.matrix_mode(gl::PROJECTION);
        c.load_identity();
        c.ortho(0.0, 200.0, 0.0, 200.0, -1.0, 1.0);
        c.enable(gl::DEPTH_TEST);
        c.enable(gl::STENCIL_TEST);
        c.stencil_func(gl::ALWAYS, 0, 0xFF);
        c.stencil_op(gl::KEEP, gl::KEEP, gl::INCR);
        c.begin(gl::QUADS);
        c.color3(1.0, 0.2, 0.2);
        c.vertex3(4.0, 170.0, -0.8);
        c.color3(0.2, 1.0, 0.2);
        c.vertex3(36.0, 170.0, 0.0);
        c.color3(0.2, 0.3, 1.0);
        c.vertex3(36.0, 194.0, 0.8);
        c.color3(1.0, 1.0, 0.3);
        c.vertex3(4.0, 194.0, 0.0);
        c.end();
        c.color3(0.9, 0.9, 0.9);
        c.rect(14.0, 176.0, 26.0, 188.0);
        c.disable(gl::STENCIL_TEST);
        c.disable(gl::DEPTH_TEST);
        c.pixel_zoom(1.0, 1.0);
        let read = |c: &mut Context, format: u32, kind: u32| {
            c.read_pixels(4, 170, W, H, format, kind).unwrap()
        };
        let shorts = read(c, gl::RGB, gl::UNSIGNED_SHORT_5_6_5);
        c.raster_pos4(44.0, 170.0, 0.0, 1.0);
        c.draw_pixels(W, H, gl::RGB, gl::UNSIGNED_SHORT_5_6_5, shorts);
        // Into a grey 40 × 40 store, 3 pixels and 2 rows in.
        let mut ints = words32(&[0x8080_8080u32; 40 * 40]);
        c.pixel_store(gl::PACK_ROW_LENGTH, 40);
        c.pixel_store(gl::PACK_SKIP_PIXELS, 3);
        c.pixel_store(gl::PACK_SKIP_ROWS, 2);
        assert!(c.read_pixels_into(
            4,
            170,
            W,
            H,
            gl::BGRA,
            gl::UNSIGNED_INT_8_8_8_8_REV,
            &mut ints
        ));
        c.pixel_store(gl::PACK_ROW_LENGTH, 0);
        c.pixel_store(gl::PACK_SKIP_PIXELS, 0);
        c.pixel_store(gl::PACK_SKIP_ROWS, 0);
        c.raster_pos4(84.0, 166.0, 0.0, 1.0);
        c.draw_pixels(40, 30, gl::BGRA, gl::UNSIGNED_INT_8_8_8_8_REV, ints);
        let lum = read(c, gl::LUMINANCE, gl::FLOAT);
        c.raster_pos4(130.0, 170.0, 0.0, 1.0);
        c.draw_pixels(W, H, gl::LUMINANCE, gl::FLOAT, lum);
        let depth = read(c, gl::DEPTH_COMPONENT, gl::UNSIGNED_SHORT);
        c.raster_pos4(4.0, 130.0, 0.0, 1.0);
        c.draw_pixels(W, H, gl::LUMINANCE, gl::UNSIGNED_SHORT, depth);
        c.pixel_store(gl::PACK_ALIGNMENT, 1);
        c.pixel_store(gl::UNPACK_ALIGNMENT, 1);
        let stencil: Vec<u8> = read(c, gl::STENCIL_INDEX, gl::UNSIGNED_BYTE)
            .iter()
            .map(|&s| s.wrapping_mul(60))
            .collect();
        c.raster_pos4(44.0, 130.0, 0.0, 1.0);
        c.draw_pixels(W, H, gl::LUMINANCE, gl::UNSIGNED_BYTE, stencil);
        c.pixel_store(gl::PACK_ALIGNMENT, 4);
        c.pixel_store(gl::UNPACK_ALIGNMENT, 4);
    });
}
