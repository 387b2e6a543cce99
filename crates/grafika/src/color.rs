//! Colours and colour models (course slides 438–447).
//!
//! [`Rgba8`] is the storage format of a [`crate::Canvas`]. The colour models work on `f64`
//! components in [0, 1] (hue in degrees, 0° ≤ H < 360°, with 0° red, 120° green, 240° blue as on
//! slide 446):
//!
//! - [`Rgb`] — additive primaries (screens);
//! - [`Cmy`] — subtractive primaries (printers): C = 1 − R, M = 1 − G, Y = 1 − B (slide 443);
//! - [`Cmyk`] — CMY with black extracted: K = min(C, M, Y), then C, M, Y reduced by K
//!   (slide 445);
//! - [`Hsv`] — hue, saturation, value (the painter's model, slide 446);
//! - [`Hls`] — hue, lightness, saturation (the double hexcone).
//!
//! Every model converts to and from [`Rgb`] with `From`. Conversions to a model are total:
//! components outside [0, 1] are clamped first, NaN becomes 0, so the result always lies in the
//! model's domain. Converting a model's value back to RGB and forward again is the identity up to
//! floating-point rounding (for achromatic colours the hue is 0 by convention, as in Python's
//! `colorsys`, against which the conversions are tested).

/// An 8-bit-per-channel RGBA colour, the canvas's storage format. Aligned as a `u32`, so runs of
/// pixels are written with word (and vector) stores.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[repr(C, align(4))]
pub struct Rgba8 {
    /// Red.
    pub r: u8,
    /// Green.
    pub g: u8,
    /// Blue.
    pub b: u8,
    /// Alpha (255 is opaque).
    pub a: u8,
}

impl Rgba8 {
    /// Opaque black.
    pub const BLACK: Rgba8 = Rgba8::rgb(0, 0, 0);
    /// Opaque white.
    pub const WHITE: Rgba8 = Rgba8::rgb(255, 255, 255);
    /// Opaque red.
    pub const RED: Rgba8 = Rgba8::rgb(255, 0, 0);
    /// Opaque green.
    pub const GREEN: Rgba8 = Rgba8::rgb(0, 255, 0);
    /// Opaque blue.
    pub const BLUE: Rgba8 = Rgba8::rgb(0, 0, 255);
    /// Fully transparent black.
    pub const TRANSPARENT: Rgba8 = Rgba8::new(0, 0, 0, 0);

    /// A colour from its four channels.
    pub const fn new(r: u8, g: u8, b: u8, a: u8) -> Self {
        Rgba8 { r, g, b, a }
    }

    /// An opaque colour.
    pub const fn rgb(r: u8, g: u8, b: u8) -> Self {
        Rgba8 { r, g, b, a: 255 }
    }

    /// The channels in memory order.
    pub const fn to_array(self) -> [u8; 4] {
        [self.r, self.g, self.b, self.a]
    }

    /// Linear interpolation towards `other` by `t` in [0, 1] (clamped), rounded to nearest.
    pub fn lerp(self, other: Rgba8, t: f64) -> Rgba8 {
        let t = unit(t);
        let mix =
            |p: u8, q: u8| to_byte(f64::from(p) / 255.0 * (1.0 - t) + f64::from(q) / 255.0 * t);
        Rgba8::new(
            mix(self.r, other.r),
            mix(self.g, other.g),
            mix(self.b, other.b),
            mix(self.a, other.a),
        )
    }
}

/// Clamps to [0, 1]; NaN becomes 0.
fn unit(v: f64) -> f64 {
    if v.is_nan() {
        0.0
    } else {
        v.clamp(0.0, 1.0)
    }
}

/// A component in [0, 1] to a byte, rounding to nearest (DESIGN.md, "Conventions").
pub fn to_byte(v: f64) -> u8 {
    (unit(v) * 255.0 + 0.5) as u8
}

/// An `f32` component in [0, 1] to a byte, rounding to nearest (NaN becomes 0).
pub fn to_byte_f32(v: f32) -> u8 {
    // Float-to-integer `as` saturates and sends NaN to 0.
    (v * 255.0 + 0.5) as u8
}

/// Hue normalised into [0°, 360°); NaN and infinities become 0°.
fn hue_degrees(h: f64) -> f64 {
    if !h.is_finite() {
        return 0.0;
    }
    let h = h.rem_euclid(360.0);
    // rem_euclid can round up to exactly 360 for tiny negative inputs.
    if h >= 360.0 {
        0.0
    } else {
        h
    }
}

/// An RGB colour, components in [0, 1].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Rgb {
    /// Red.
    pub r: f64,
    /// Green.
    pub g: f64,
    /// Blue.
    pub b: f64,
}

impl Rgb {
    /// An RGB colour; components are clamped into [0, 1].
    pub fn new(r: f64, g: f64, b: f64) -> Self {
        Rgb {
            r: unit(r),
            g: unit(g),
            b: unit(b),
        }
    }

    /// The opaque 8-bit colour, rounded to nearest.
    pub fn to_rgba8(self) -> Rgba8 {
        Rgba8::rgb(to_byte(self.r), to_byte(self.g), to_byte(self.b))
    }

    /// The colour of an 8-bit pixel (alpha ignored).
    pub fn from_rgba8(c: Rgba8) -> Self {
        Rgb::new(
            f64::from(c.r) / 255.0,
            f64::from(c.g) / 255.0,
            f64::from(c.b) / 255.0,
        )
    }

    fn clamped(self) -> Self {
        Rgb::new(self.r, self.g, self.b)
    }
}

/// A CMY colour (subtractive primaries), components in [0, 1].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Cmy {
    /// Cyan.
    pub c: f64,
    /// Magenta.
    pub m: f64,
    /// Yellow.
    pub y: f64,
}

/// A CMYK colour: CMY with the common grey component moved into black, K = min(C, M, Y).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Cmyk {
    /// Cyan.
    pub c: f64,
    /// Magenta.
    pub m: f64,
    /// Yellow.
    pub y: f64,
    /// Black (key).
    pub k: f64,
}

/// An HSV colour: hue in degrees [0, 360), saturation and value in [0, 1].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Hsv {
    /// Hue in degrees: 0° red, 120° green, 240° blue.
    pub h: f64,
    /// Saturation: 0 is grey, 1 has no white mixed in.
    pub s: f64,
    /// Value: 0 is black, 1 has no black mixed in.
    pub v: f64,
}

/// An HLS colour: hue in degrees [0, 360), lightness and saturation in [0, 1].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Hls {
    /// Hue in degrees: 0° red, 120° green, 240° blue.
    pub h: f64,
    /// Lightness: 0 is black, 1 is white, 0.5 holds the pure hues.
    pub l: f64,
    /// Saturation.
    pub s: f64,
}

impl From<Rgb> for Cmy {
    fn from(c: Rgb) -> Self {
        let c = c.clamped();
        Cmy {
            c: 1.0 - c.r,
            m: 1.0 - c.g,
            y: 1.0 - c.b,
        }
    }
}

impl From<Cmy> for Rgb {
    fn from(c: Cmy) -> Self {
        Rgb::new(1.0 - unit(c.c), 1.0 - unit(c.m), 1.0 - unit(c.y))
    }
}

impl From<Cmy> for Cmyk {
    /// Slide 445: K = min(C, M, Y); C, M, Y reduced by K.
    fn from(c: Cmy) -> Self {
        let (cc, m, y) = (unit(c.c), unit(c.m), unit(c.y));
        let k = cc.min(m).min(y);
        Cmyk {
            c: cc - k,
            m: m - k,
            y: y - k,
            k,
        }
    }
}

impl From<Cmyk> for Cmy {
    fn from(c: Cmyk) -> Self {
        let k = unit(c.k);
        Cmy {
            c: unit(unit(c.c) + k),
            m: unit(unit(c.m) + k),
            y: unit(unit(c.y) + k),
        }
    }
}

impl From<Rgb> for Cmyk {
    fn from(c: Rgb) -> Self {
        Cmyk::from(Cmy::from(c))
    }
}

impl From<Cmyk> for Rgb {
    fn from(c: Cmyk) -> Self {
        Rgb::from(Cmy::from(c))
    }
}

/// The hue in degrees of a chromatic colour with maximum `max` and range `delta > 0`: the
/// position on the hexagon, sector by sector (red–yellow, yellow–green, …).
fn hexagon_hue(c: Rgb, max: f64, delta: f64) -> f64 {
    let sector = if c.r == max {
        (c.g - c.b) / delta
    } else if c.g == max {
        2.0 + (c.b - c.r) / delta
    } else {
        4.0 + (c.r - c.g) / delta
    };
    hue_degrees(sector * 60.0)
}

impl From<Rgb> for Hsv {
    fn from(c: Rgb) -> Self {
        let c = c.clamped();
        let max = c.r.max(c.g).max(c.b);
        let min = c.r.min(c.g).min(c.b);
        let delta = max - min;
        if delta == 0.0 {
            return Hsv {
                h: 0.0,
                s: 0.0,
                v: max,
            };
        }
        Hsv {
            h: hexagon_hue(c, max, delta),
            s: delta / max,
            v: max,
        }
    }
}

impl From<Hsv> for Rgb {
    fn from(c: Hsv) -> Self {
        let (s, v) = (unit(c.s), unit(c.v));
        if s == 0.0 {
            return Rgb::new(v, v, v);
        }
        let h = hue_degrees(c.h) / 60.0;
        let sector = h.floor();
        let f = h - sector;
        let p = v * (1.0 - s);
        let q = v * (1.0 - s * f);
        let t = v * (1.0 - s * (1.0 - f));
        let (r, g, b) = match sector as u32 {
            0 => (v, t, p),
            1 => (q, v, p),
            2 => (p, v, t),
            3 => (p, q, v),
            4 => (t, p, v),
            _ => (v, p, q),
        };
        Rgb::new(r, g, b)
    }
}

impl From<Rgb> for Hls {
    fn from(c: Rgb) -> Self {
        let c = c.clamped();
        let max = c.r.max(c.g).max(c.b);
        let min = c.r.min(c.g).min(c.b);
        let l = (max + min) / 2.0;
        let delta = max - min;
        if delta == 0.0 {
            return Hls { h: 0.0, l, s: 0.0 };
        }
        let s = if l <= 0.5 {
            delta / (max + min)
        } else {
            delta / (2.0 - max - min)
        };
        Hls {
            h: hexagon_hue(c, max, delta),
            l,
            s,
        }
    }
}

impl From<Hls> for Rgb {
    fn from(c: Hls) -> Self {
        let (l, s) = (unit(c.l), unit(c.s));
        if s == 0.0 {
            return Rgb::new(l, l, l);
        }
        let m2 = if l <= 0.5 {
            l * (1.0 + s)
        } else {
            l + s - l * s
        };
        let m1 = 2.0 * l - m2;
        let h = hue_degrees(c.h);
        let channel = |hue: f64| {
            let hue = hue_degrees(hue);
            if hue < 60.0 {
                m1 + (m2 - m1) * hue / 60.0
            } else if hue < 180.0 {
                m2
            } else if hue < 240.0 {
                m1 + (m2 - m1) * (240.0 - hue) / 60.0
            } else {
                m1
            }
        };
        Rgb::new(channel(h + 120.0), channel(h), channel(h - 120.0))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cmyk_extracts_the_common_grey() {
        let k = Cmyk::from(Cmy {
            c: 0.75,
            m: 0.5,
            y: 0.25,
        });
        assert_eq!((k.c, k.m, k.y, k.k), (0.5, 0.25, 0.0, 0.25));
    }

    #[test]
    fn hsv_primaries_sit_at_their_slide_angles() {
        assert_eq!(Hsv::from(Rgb::new(1.0, 0.0, 0.0)).h, 0.0);
        assert_eq!(Hsv::from(Rgb::new(0.0, 1.0, 0.0)).h, 120.0);
        assert_eq!(Hsv::from(Rgb::new(0.0, 0.0, 1.0)).h, 240.0);
    }

    #[test]
    fn bad_components_are_clamped() {
        let c = Rgb::new(f64::NAN, 2.0, -1.0);
        assert_eq!((c.r, c.g, c.b), (0.0, 1.0, 0.0));
        let back = Rgb::from(Hsv {
            h: f64::INFINITY,
            s: 7.0,
            v: 0.5,
        });
        assert!(back.r.is_finite() && back.g.is_finite() && back.b.is_finite());
        assert_eq!(hue_degrees(-1e-18), 0.0);
    }

    #[test]
    fn bytes_round_to_nearest() {
        assert_eq!(to_byte(0.5), 128);
        assert_eq!(to_byte(127.4 / 255.0), 127);
        assert_eq!(
            Rgba8::BLACK.lerp(Rgba8::WHITE, 0.5),
            Rgba8::rgb(128, 128, 128)
        );
    }
}
