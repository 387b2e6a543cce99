//! X logical font descriptions (slides 430–433): the fourteen hyphen-separated fields of an
//! XLFD name — foundry, family, weight, slant, set width, additional style, pixel size, point
//! size (decipoints), resolution x and y (dpi), spacing, average width (decipixels), registry,
//! encoding — parsed into typed fields and formatted back, with X's wildcards: a field `*` is
//! unspecified, and [`matches`](fn@matches) compares a pattern with a name as the X server does (`*` any run
//! of characters, hyphens included; `?` one character; case ignored).
//!
//! `-adobe-helvetica-bold-o-normal--12-120-75-75-p-69-iso8859-1`: Adobe's Helvetica, bold,
//! oblique, normal width, no additional style, 12 pixels, 12.0 points at 75 × 75 dpi,
//! proportional, average width 6.9 pixels, ISO 8859-1.

use std::fmt;

use crate::error::{Error, Result};

/// Slant (field 4).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Slant {
    /// `r`: upright.
    Roman,
    /// `i`: italic.
    Italic,
    /// `o`: oblique.
    Oblique,
    /// `ri`: reverse italic.
    ReverseItalic,
    /// `ro`: reverse oblique.
    ReverseOblique,
    /// `ot`: other.
    Other,
}

impl Slant {
    fn code(self) -> &'static str {
        match self {
            Slant::Roman => "r",
            Slant::Italic => "i",
            Slant::Oblique => "o",
            Slant::ReverseItalic => "ri",
            Slant::ReverseOblique => "ro",
            Slant::Other => "ot",
        }
    }
}

/// Spacing (field 11).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Spacing {
    /// `p`: proportional.
    Proportional,
    /// `m`: monospaced.
    Monospaced,
    /// `c`: character cell (monospaced, every glyph inside its cell).
    CharCell,
}

impl Spacing {
    fn code(self) -> &'static str {
        match self {
            Spacing::Proportional => "p",
            Spacing::Monospaced => "m",
            Spacing::CharCell => "c",
        }
    }
}

/// A parsed XLFD name. `None` is the wildcard `*` (or a field holding wildcards); text fields
/// keep their spelling (an empty string is an empty field, as the additional style often is).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Xlfd {
    /// FOUNDRY, e.g. `adobe`, `misc`.
    pub foundry: Option<String>,
    /// FAMILY_NAME, e.g. `helvetica`.
    pub family: Option<String>,
    /// WEIGHT_NAME, e.g. `medium`, `bold`.
    pub weight: Option<String>,
    /// SLANT.
    pub slant: Option<Slant>,
    /// SETWIDTH_NAME, e.g. `normal`, `condensed`.
    pub set_width: Option<String>,
    /// ADD_STYLE_NAME, e.g. `` or `sans`.
    pub add_style: Option<String>,
    /// PIXEL_SIZE: the body size in pixels (0 for a scalable font).
    pub pixel_size: Option<u32>,
    /// POINT_SIZE in decipoints (120 is 12 points).
    pub point_size: Option<u32>,
    /// RESOLUTION_X in dots per inch.
    pub resolution_x: Option<u32>,
    /// RESOLUTION_Y in dots per inch.
    pub resolution_y: Option<u32>,
    /// SPACING.
    pub spacing: Option<Spacing>,
    /// AVERAGE_WIDTH in decipixels.
    pub average_width: Option<u32>,
    /// CHARSET_REGISTRY, e.g. `iso8859`.
    pub registry: Option<String>,
    /// CHARSET_ENCODING, e.g. `1`.
    pub encoding: Option<String>,
}

/// The font attributes an XLFD name asks for.
#[derive(Clone, Debug, PartialEq)]
pub struct Attributes {
    /// The family (`None`: any).
    pub family: Option<String>,
    /// The size in points (from the point size, or from the pixel size at the y resolution).
    pub size_points: Option<f64>,
    /// Bold: a weight of `bold`, `demibold`, `extrabold`, `ultrabold`, `black` or `heavy`.
    pub bold: bool,
    /// Italic: an italic or oblique slant (either direction).
    pub italic: bool,
    /// Monospaced (`m` or `c` spacing).
    pub monospaced: bool,
}

const FIELDS: [&str; 14] = [
    "foundry",
    "family",
    "weight",
    "slant",
    "set width",
    "additional style",
    "pixel size",
    "point size",
    "resolution x",
    "resolution y",
    "spacing",
    "average width",
    "registry",
    "encoding",
];

fn invalid(detail: String) -> Error {
    Error::Invalid {
        what: "XLFD name",
        detail,
    }
}

/// A field with wildcards is unspecified.
fn wild(f: &str) -> bool {
    f.contains(['*', '?'])
}

fn text(f: &str) -> Option<String> {
    (!wild(f)).then(|| f.to_string())
}

fn number(f: &str, field: usize) -> Result<Option<u32>> {
    if wild(f) {
        return Ok(None);
    }
    // X allows a matrix ("[…]") for pixel and point sizes; grafika reads plain numbers only.
    f.parse().map(Some).map_err(|_| {
        invalid(format!(
            "the {} field must be a number or *, not {f:?}",
            FIELDS[field]
        ))
    })
}

impl Xlfd {
    /// Parses a name of exactly fourteen fields, each a value or a wildcard.
    pub fn parse(name: &str) -> Result<Xlfd> {
        let rest = name
            .strip_prefix('-')
            .ok_or_else(|| invalid(format!("{name:?} does not start with '-'")))?;
        if !name.is_ascii() {
            return Err(invalid(format!("{name:?} is not ASCII")));
        }
        let f: Vec<&str> = rest.split('-').collect();
        if f.len() != 14 {
            return Err(invalid(format!(
                "{name:?} has {} fields, not 14 (a pattern with '*' spanning fields needs \
                 xlfd::matches)",
                f.len()
            )));
        }
        let slant = match f[3].to_ascii_lowercase().as_str() {
            s if wild(s) => None,
            "r" => Some(Slant::Roman),
            "i" => Some(Slant::Italic),
            "o" => Some(Slant::Oblique),
            "ri" => Some(Slant::ReverseItalic),
            "ro" => Some(Slant::ReverseOblique),
            "ot" => Some(Slant::Other),
            s => {
                return Err(invalid(format!(
                    "unknown slant {s:?} (r, i, o, ri, ro, ot)"
                )))
            }
        };
        let spacing = match f[10].to_ascii_lowercase().as_str() {
            s if wild(s) => None,
            "p" => Some(Spacing::Proportional),
            "m" => Some(Spacing::Monospaced),
            "c" => Some(Spacing::CharCell),
            s => return Err(invalid(format!("unknown spacing {s:?} (p, m, c)"))),
        };
        Ok(Xlfd {
            foundry: text(f[0]),
            family: text(f[1]),
            weight: text(f[2]),
            slant,
            set_width: text(f[4]),
            add_style: text(f[5]),
            pixel_size: number(f[6], 6)?,
            point_size: number(f[7], 7)?,
            resolution_x: number(f[8], 8)?,
            resolution_y: number(f[9], 9)?,
            spacing,
            average_width: number(f[11], 11)?,
            registry: text(f[12]),
            encoding: text(f[13]),
        })
    }

    /// The font attributes the name asks for.
    pub fn attributes(&self) -> Attributes {
        let weight = self.weight.as_deref().unwrap_or("").to_ascii_lowercase();
        let size_points = self.point_size.map(|p| f64::from(p) / 10.0).or_else(|| {
            let (px, dpi) = (self.pixel_size?, self.resolution_y?);
            (dpi > 0).then(|| f64::from(px) * 72.0 / f64::from(dpi))
        });
        Attributes {
            family: self.family.clone(),
            size_points,
            bold: [
                "bold",
                "demibold",
                "extrabold",
                "ultrabold",
                "black",
                "heavy",
            ]
            .contains(&weight.as_str()),
            italic: matches!(
                self.slant,
                Some(Slant::Italic | Slant::Oblique | Slant::ReverseItalic | Slant::ReverseOblique)
            ),
            monospaced: matches!(self.spacing, Some(Spacing::Monospaced | Spacing::CharCell)),
        }
    }

    /// The fields as (name, value) pairs, as xfontsel shows them.
    pub fn fields(&self) -> [(&'static str, String); 14] {
        let s = |v: &Option<String>| v.clone().unwrap_or_else(|| "*".into());
        let n = |v: Option<u32>| v.map_or("*".into(), |v| v.to_string());
        let values = [
            s(&self.foundry),
            s(&self.family),
            s(&self.weight),
            self.slant.map_or("*".into(), |v| v.code().to_string()),
            s(&self.set_width),
            s(&self.add_style),
            n(self.pixel_size),
            n(self.point_size),
            n(self.resolution_x),
            n(self.resolution_y),
            self.spacing.map_or("*".into(), |v| v.code().to_string()),
            n(self.average_width),
            s(&self.registry),
            s(&self.encoding),
        ];
        let mut k = 0;
        values.map(|v| {
            k += 1;
            (FIELDS[k - 1], v)
        })
    }
}

impl fmt::Display for Xlfd {
    /// The XLFD name, `*` for unspecified fields.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (_, v) in self.fields() {
            write!(f, "-{v}")?;
        }
        Ok(())
    }
}

/// Whether `name` matches the XLFD `pattern` as the X server matches font names: `*` any run
/// of characters (hyphens too), `?` any one character, case ignored. Linear in practice: the
/// classic greedy match with one backtrack point, O(|pattern| × |name|) at worst.
pub fn matches(pattern: &str, name: &str) -> bool {
    let (p, n) = (pattern.as_bytes(), name.as_bytes());
    let (mut i, mut j) = (0, 0);
    let mut star: Option<(usize, usize)> = None;
    while j < n.len() {
        if i < p.len() && (p[i] == b'?' || p[i].eq_ignore_ascii_case(&n[j])) {
            i += 1;
            j += 1;
        } else if i < p.len() && p[i] == b'*' {
            star = Some((i, j));
            i += 1;
        } else if let Some((si, sj)) = star {
            i = si + 1;
            j = sj + 1;
            star = Some((si, sj + 1));
        } else {
            return false;
        }
    }
    p[i..].iter().all(|&c| c == b'*')
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_full_name_parses_into_its_fields_and_back() {
        let name = "-adobe-helvetica-bold-o-normal--12-120-75-75-p-69-iso8859-1";
        let x = Xlfd::parse(name).unwrap();
        assert_eq!(x.foundry.as_deref(), Some("adobe"));
        assert_eq!(x.family.as_deref(), Some("helvetica"));
        assert_eq!(x.slant, Some(Slant::Oblique));
        assert_eq!(x.add_style.as_deref(), Some(""));
        assert_eq!((x.pixel_size, x.point_size), (Some(12), Some(120)));
        assert_eq!(x.spacing, Some(Spacing::Proportional));
        assert_eq!(x.average_width, Some(69));
        assert_eq!(x.to_string(), name);
        let a = x.attributes();
        assert_eq!(a.size_points, Some(12.0));
        assert!(a.bold && a.italic && !a.monospaced);
        // The GLUT fonts' names parse.
        for f in crate::text::GlutBitmapFont::ALL {
            let x = Xlfd::parse(f.font().name).unwrap();
            // XLFD names ignore case ("C" spacing comes back as "c").
            assert!(x.to_string().eq_ignore_ascii_case(f.font().name));
            assert_eq!(x.resolution_y, Some(75));
        }
        let fixed = Xlfd::parse(crate::text::GlutBitmapFont::Fixed9By15.font().name).unwrap();
        assert!(fixed.attributes().monospaced);
        assert_eq!(fixed.attributes().size_points, Some(14.0));
    }

    #[test]
    fn wildcards_leave_fields_unspecified() {
        let x = Xlfd::parse("-*-times-*-*-*-*-24-*-*-*-*-*-iso8859-*").unwrap();
        assert_eq!(x.family.as_deref(), Some("times"));
        assert_eq!(
            (x.foundry.clone(), x.point_size, x.slant),
            (None, None, None)
        );
        assert_eq!(x.to_string(), "-*-times-*-*-*-*-24-*-*-*-*-*-iso8859-*");
        // 24 pixels at an unknown resolution: no size in points.
        assert_eq!(x.attributes().size_points, None);
        let px = Xlfd::parse("-misc-fixed-medium-r-normal--13-*-100-100-c-*-iso10646-1").unwrap();
        assert!((px.attributes().size_points.unwrap() - 9.36).abs() < 1e-9);
    }

    #[test]
    fn malformed_names_are_errors() {
        for bad in [
            "",
            "adobe-helvetica",
            "-adobe-helvetica-bold-o-normal--12-120-75-75-p-69-iso8859",
            "-adobe-helvetica-bold-o-normal--12-120-75-75-p-69-iso8859-1-x",
            "-adobe-helvetica-bold-x-normal--12-120-75-75-p-69-iso8859-1",
            "-adobe-helvetica-bold-o-normal--twelve-120-75-75-p-69-iso8859-1",
            "-adobe-helvetica-bold-o-normal--12-120-75-75-q-69-iso8859-1",
            "-adobe-helvetica-bold-o-normal--12-99999999999-75-75-p-69-iso8859-1",
            "-adobe-helvética-bold-o-normal--12-120-75-75-p-69-iso8859-1",
        ] {
            let e = Xlfd::parse(bad).unwrap_err().to_string();
            assert!(e.contains("XLFD"), "{bad:?}: {e}");
        }
    }

    #[test]
    fn patterns_match_as_the_x_server_matches() {
        let name = "-adobe-helvetica-bold-o-normal--12-120-75-75-p-69-iso8859-1";
        assert!(matches("-*-helvetica-*-12-*", name));
        assert!(matches("-ADOBE-Helvetica-*", name));
        assert!(matches("*", name));
        assert!(matches(
            "-adobe-helvetica-bold-?-normal--12-120-75-75-p-69-iso8859-1",
            name
        ));
        assert!(!matches("-*-times-*", name));
        assert!(!matches("-adobe-helvetica-bold-??-normal-*", name));
        assert!(matches("", ""));
        assert!(!matches("", name));
        // Many stars against a long name end quickly.
        let long = "-".repeat(5000);
        assert!(!matches(&"*-".repeat(3000).replace('-', "x"), &long));
    }
}
