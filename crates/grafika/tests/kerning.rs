//! Kerning from a font's `kern` table: the embedded font with a format-0 `kern` table added (the
//! pair A–V at −200 units) kerns "AV" by −200/2048 em and leaves other pairs alone; the text
//! layout moves the V left by as much.

use grafika::text::outline::OutlineFont;
use grafika::text::render::{render, Font, Style};

const GO: &[u8] = include_bytes!("../src/text/fonts/Go-Regular.ttf");

fn u16_at(d: &[u8], at: usize) -> u16 {
    u16::from_be_bytes([d[at], d[at + 1]])
}

fn u32_at(d: &[u8], at: usize) -> u32 {
    u32::from_be_bytes([d[at], d[at + 1], d[at + 2], d[at + 3]])
}

/// A glyph id from a format-4 cmap subtable (what Go Regular has).
fn glyph_id(font: &[u8], tables: &[([u8; 4], u32, u32)], c: u16) -> u16 {
    let (_, off, _) = tables.iter().find(|t| &t.0 == b"cmap").unwrap();
    let cmap = *off as usize;
    let n = u16_at(font, cmap + 2) as usize;
    for k in 0..n {
        let sub = cmap + u32_at(font, cmap + 4 + 8 * k + 4) as usize;
        if u16_at(font, sub) != 4 {
            continue;
        }
        let segs = u16_at(font, sub + 6) as usize / 2;
        let ends = sub + 14;
        let starts = ends + 2 * segs + 2;
        let deltas = starts + 2 * segs;
        let ranges = deltas + 2 * segs;
        for s in 0..segs {
            let (end, start) = (u16_at(font, ends + 2 * s), u16_at(font, starts + 2 * s));
            if (start..=end).contains(&c) {
                let delta = u16_at(font, deltas + 2 * s);
                let range = u16_at(font, ranges + 2 * s) as usize;
                if range == 0 {
                    return c.wrapping_add(delta);
                }
                let at = ranges + 2 * s + range + 2 * (c - start) as usize;
                return u16_at(font, at).wrapping_add(delta);
            }
        }
    }
    panic!("no glyph for {c}");
}

/// The font with a `kern` table holding one pair.
fn with_kern(left: char, right: char, value: i16) -> Vec<u8> {
    let n = u16_at(GO, 4) as usize;
    let mut tables: Vec<([u8; 4], u32, u32)> = (0..n)
        .map(|i| {
            let r = 12 + 16 * i;
            (
                GO[r..r + 4].try_into().unwrap(),
                u32_at(GO, r + 8),
                u32_at(GO, r + 12),
            )
        })
        .collect();
    let (l, r) = (
        glyph_id(GO, &tables, left as u16),
        glyph_id(GO, &tables, right as u16),
    );
    let mut kern = Vec::new();
    for v in [0u16, 1, 0, 6 + 8 + 6, 0x0001, 1, 6, 0, 0] {
        kern.extend(v.to_be_bytes());
    }
    kern.extend(l.to_be_bytes());
    kern.extend(r.to_be_bytes());
    kern.extend(value.to_be_bytes());
    // New layout: header, n + 1 records, the old tables' bytes, then kern.
    let shift = 16u32;
    let body_start = 12 + 16 * n;
    let mut out = GO[..12].to_vec();
    out[4..6].copy_from_slice(&((n + 1) as u16).to_be_bytes());
    let body = &GO[body_start..];
    let kern_offset = (GO.len() as u32 + shift).next_multiple_of(4);
    for t in &mut tables {
        t.1 += shift;
    }
    tables.push((*b"kern", kern_offset, kern.len() as u32));
    tables.sort_by_key(|t| t.0);
    for (tag, off, len) in &tables {
        out.extend(tag);
        out.extend(0u32.to_be_bytes()); // checksums are not checked by readers
        out.extend(off.to_be_bytes());
        out.extend(len.to_be_bytes());
    }
    out.extend(body);
    out.resize(kern_offset as usize, 0);
    out.extend(&kern);
    out
}

#[test]
fn a_kern_table_moves_the_pair_closer() {
    let plain = OutlineFont::default_font();
    assert_eq!(plain.kerning('A', 'V', 100.0), 0.0);
    let kerned = OutlineFont::from_bytes(with_kern('A', 'V', -200)).unwrap();
    let k = kerned.kerning('A', 'V', 2048.0);
    assert_eq!(k, -200.0, "at 2048 px per em one unit is one pixel");
    assert_eq!(kerned.kerning('V', 'A', 2048.0), 0.0);
    assert_eq!(kerned.kerning('A', 'W', 2048.0), 0.0);
    // The layout is 200/2048 em narrower at 32 px: 3.125 px, so the picture loses 3 columns.
    let style = Style {
        points: 24.0,
        ..Style::default()
    };
    let a = render("AV", &Font::Outline(plain), &style).unwrap();
    let b = render("AV", &Font::Outline(kerned), &style).unwrap();
    assert_eq!(a.width() - b.width(), 3);
}
