//! glXUseXFont(font, first, count, listBase): display lists of glBitmap calls, one per glyph of
//! an X font, as the GLX specification says — list listBase + i draws character first + i with
//! width rbearing − lbearing, height ascent + descent, origin (−lbearing, descent) and advance
//! (width, 0); a character the font lacks gets a list that draws nothing. Each glyph is drawn by
//! the X server into a one-bit pixmap and read back with XGetImage (so any font the server has
//! works, core or scaled).

use std::ffi::{c_char, c_int, c_uint, c_ulong};

use grafika::gl::consts as gl;
use grafika::gl::Context;
use x11_dl::xlib::{self, Display, XChar2b, XCharStruct, XFontStruct, Xlib};

/// The metrics of character `c`, if the font has it.
fn metrics(fs: &XFontStruct, c: u32) -> Option<XCharStruct> {
    let (b1, b2) = (c >> 8, c & 0xFF);
    let (lo2, hi2) = (fs.min_char_or_byte2, fs.max_char_or_byte2);
    if b1 < fs.min_byte1 || b1 > fs.max_byte1 || b2 < lo2 || b2 > hi2 {
        return None;
    }
    if fs.per_char.is_null() {
        return Some(fs.max_bounds);
    }
    let index = ((b1 - fs.min_byte1) * (hi2 - lo2 + 1) + (b2 - lo2)) as usize;
    // SAFETY: per_char holds one entry per character of the ranges.
    let m = unsafe { *fs.per_char.add(index) };
    let empty =
        m.width == 0 && m.lbearing == 0 && m.rbearing == 0 && m.ascent == 0 && m.descent == 0;
    (!empty).then_some(m)
}

/// The glyph `c` as glBitmap's bits: rows from the bottom, most significant bit first, each row
/// a whole number of bytes.
///
/// # Safety
/// `dpy` must be a live display and `font` a font on it.
unsafe fn glyph(x: &Xlib, dpy: *mut Display, font: c_ulong, c: u32, m: &XCharStruct) -> Vec<u8> {
    let (w, h) = (
        (m.rbearing - m.lbearing) as c_uint,
        (m.ascent + m.descent) as c_uint,
    );
    let row = w.div_ceil(8) as usize;
    let mut bits = vec![0u8; row * h as usize];
    unsafe {
        let root = (x.XDefaultRootWindow)(dpy);
        let pixmap = (x.XCreatePixmap)(dpy, root, w, h, 1);
        let gc = (x.XCreateGC)(dpy, pixmap, 0, std::ptr::null_mut());
        (x.XSetFont)(dpy, gc, font);
        (x.XSetForeground)(dpy, gc, 0);
        (x.XFillRectangle)(dpy, pixmap, gc, 0, 0, w, h);
        (x.XSetForeground)(dpy, gc, 1);
        let (ox, oy) = (-c_int::from(m.lbearing), c_int::from(m.ascent));
        if c < 256 {
            let ch = c as c_char;
            (x.XDrawString)(dpy, pixmap, gc, ox, oy, &ch, 1);
        } else {
            let ch = XChar2b {
                byte1: (c >> 8) as u8,
                byte2: (c & 0xFF) as u8,
            };
            (x.XDrawString16)(dpy, pixmap, gc, ox, oy, &ch, 1);
        }
        let img = (x.XGetImage)(dpy, pixmap, 0, 0, w, h, 1, xlib::XYPixmap);
        if !img.is_null() {
            for y in 0..h as usize {
                // X's rows run down, glBitmap's up
                let out = (h as usize - 1 - y) * row;
                for px in 0..w as usize {
                    let get = (*img)
                        .funcs
                        .get_pixel
                        .expect("Xlib fills the image functions");
                    if get(img, px as c_int, y as c_int) != 0 {
                        bits[out + px / 8] |= 0x80 >> (px % 8);
                    }
                }
            }
            (x.XDestroyImage)(img);
        }
        (x.XFreeGC)(dpy, gc);
        (x.XFreePixmap)(dpy, pixmap);
    }
    bits
}

/// glXUseXFont in the context `c` on `dpy`.
///
/// # Safety
/// `dpy` must be a live display.
pub(crate) unsafe fn use_x_font(
    x: &Xlib,
    dpy: *mut Display,
    c: &mut Context,
    font: c_ulong,
    first: c_int,
    count: c_int,
    base: c_int,
) {
    if count <= 0 || first < 0 {
        return;
    }
    // SAFETY: a live display; a bad font is an X error the program's handler sees.
    let fs = unsafe { (x.XQueryFont)(dpy, font) };
    let Some(info) = (unsafe { fs.as_ref() }) else {
        return;
    };
    // glBitmap reads the bits under the unpack state: tightly packed, most significant first
    c.push_client_attrib(gl::CLIENT_PIXEL_STORE_BIT);
    for (pname, v) in [
        (gl::UNPACK_SWAP_BYTES, 0),
        (gl::UNPACK_LSB_FIRST, 0),
        (gl::UNPACK_ROW_LENGTH, 0),
        (gl::UNPACK_SKIP_ROWS, 0),
        (gl::UNPACK_SKIP_PIXELS, 0),
        (gl::UNPACK_ALIGNMENT, 1),
    ] {
        c.pixel_store(pname, v);
    }
    for i in 0..count.min(65536) {
        let ch = (first + i) as u32;
        c.new_list((base + i) as u32, gl::COMPILE);
        match metrics(info, ch) {
            Some(m) if m.rbearing > m.lbearing && m.ascent + m.descent > 0 => {
                let (w, h) = (
                    i32::from(m.rbearing - m.lbearing),
                    i32::from(m.ascent + m.descent),
                );
                let bits = unsafe { glyph(x, dpy, font, ch, &m) };
                // the origin one row above the descent, as Mesa's GLX places it
                let (xo, yo, dx) = (
                    -f32::from(m.lbearing),
                    f32::from(m.descent - 1),
                    f32::from(m.width),
                );
                c.bitmap(w, h, xo, yo, dx, 0.0, bits);
            }
            // nothing to draw (a space), or a character the font lacks: only the advance (the
            // font's widest for a missing one)
            Some(m) => c.bitmap(0, 0, 0.0, 0.0, f32::from(m.width), 0.0, Vec::new()),
            None => c.bitmap(
                0,
                0,
                0.0,
                0.0,
                f32::from(info.max_bounds.width),
                0.0,
                Vec::new(),
            ),
        }
        c.end_list();
    }
    c.pop_client_attrib();
    // SAFETY: from XQueryFont, freed once.
    unsafe { (x.XFreeFontInfo)(std::ptr::null_mut(), fs, 1) };
}
