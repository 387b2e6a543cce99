//! The plates of colour models (slides 438–447).

use super::{face, side_by_side, BACKDROP};
use crate::canvas::Canvas;
use crate::color::{Cmyk, Hsv, Rgb};
use crate::error::Result;

pub(super) fn rgb_cube() -> Result<Canvas> {
    let s = 128;
    let gap = 4;
    let mut out = Canvas::filled(4 * s + 3 * gap, 3 * s + 2 * gap, BACKDROP)?;
    // The cross: (column, row, face), rows counted upwards. Neighbouring faces share edges.
    let faces: [(u32, u32, Canvas); 6] = [
        (1, 1, face(s, |u, v| Rgb::new(u, v, 0.0))?), // B = 0: x = R, y = G
        (2, 1, face(s, |u, v| Rgb::new(1.0, v, u))?), // R = 1: x = B, y = G
        (3, 1, face(s, |u, v| Rgb::new(1.0 - u, v, 1.0))?), // B = 1
        (0, 1, face(s, |u, v| Rgb::new(0.0, v, 1.0 - u))?), // R = 0
        (1, 2, face(s, |u, v| Rgb::new(u, 1.0, v))?), // G = 1
        (1, 0, face(s, |u, v| Rgb::new(u, 0.0, 1.0 - v))?), // G = 0
    ];
    for (col, row, c) in &faces {
        out.blit(c, (col * (s + gap)) as i32, (row * (s + gap)) as i32);
    }
    Ok(out)
}

pub(super) fn hsv_wheel() -> Result<Canvas> {
    let size = 256u32;
    let bar = 24u32;
    let mut c = Canvas::filled(size, size + bar + 8, BACKDROP)?;
    let r = f64::from(size) / 2.0 - 2.0;
    let centre = f64::from(size) / 2.0;
    let top = (bar + 8) as i32;
    for y in 0..size {
        for x in 0..size {
            let (dx, dy) = (f64::from(x) + 0.5 - centre, f64::from(y) + 0.5 - centre);
            let d = dx.hypot(dy);
            if d <= r {
                let h = dy.atan2(dx).to_degrees();
                let color = Rgb::from(Hsv {
                    h,
                    s: d / r,
                    v: 1.0,
                });
                c.set(x as i32, y as i32 + top, color.to_rgba8());
            }
        }
    }
    for y in 0..bar {
        for x in 0..size {
            let v = 1.0 - f64::from(x) / f64::from(size - 1);
            let h = 360.0 * f64::from(x) / f64::from(size);
            c.set(
                x as i32,
                y as i32,
                Rgb::from(Hsv { h, s: 1.0, v }).to_rgba8(),
            );
        }
    }
    Ok(c)
}

pub(super) fn cmyk_separations() -> Result<Canvas> {
    let s = 160u32;
    // The source: the hues across at full saturation, darker towards the bottom; a grey ramp on top.
    let source = |u: f64, v: f64| {
        if v > 0.85 {
            Rgb::new(u, u, u)
        } else {
            Rgb::from(Hsv {
                h: 360.0 * u,
                s: 1.0,
                v: 0.2 + 0.8 * v / 0.85,
            })
        }
    };
    let ink = |level: f64, ink: Rgb| {
        Rgb::new(
            1.0 - level * (1.0 - ink.r),
            1.0 - level * (1.0 - ink.g),
            1.0 - level * (1.0 - ink.b),
        )
    };
    let panels = [
        face(s, source)?,
        face(s, |u, v| {
            ink(Cmyk::from(source(u, v)).c, Rgb::new(0.0, 1.0, 1.0))
        })?,
        face(s, |u, v| {
            ink(Cmyk::from(source(u, v)).m, Rgb::new(1.0, 0.0, 1.0))
        })?,
        face(s, |u, v| {
            ink(Cmyk::from(source(u, v)).y, Rgb::new(1.0, 1.0, 0.0))
        })?,
        face(s, |u, v| {
            ink(Cmyk::from(source(u, v)).k, Rgb::new(0.0, 0.0, 0.0))
        })?,
    ];
    side_by_side(&panels, 8)
}
