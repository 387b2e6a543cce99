//! Pixel transfer (OpenGL 1.3 §3.6.3, §3.6.5): what glPixelTransfer and glPixelMap do to the
//! groups glDrawPixels, glCopyPixels, glReadPixels and glTexImage move, after unpacking (or
//! before packing):
//!
//! - **RGBA and depth components**: scaled and biased (c · scale + bias), then clamped to
//!   [0, 1]; with GL_MAP_COLOR each colour component c is replaced by its map's entry at
//!   round(c · (size − 1)) (GL_PIXEL_MAP_R_TO_R … A_TO_A).
//! - **Colour indices**: shifted (left by GL_INDEX_SHIFT, right when negative) and offset; in
//!   RGBA mode an index i becomes (I_TO_R, I_TO_G, I_TO_B, I_TO_A)[i mod size].
//! - **Stencil indices**: shifted and offset; with GL_MAP_STENCIL replaced by
//!   S_TO_S[i mod size].
//!
//! Every map starts with one entry, 0 (so a colour index draws transparent black).

use crate::gl::consts as gl;

/// GL_MAX_PIXEL_MAP_TABLE.
pub const MAX_PIXEL_MAP: usize = 256;

/// What a group of an image holds (its components are `[R, G, B, A, depth, index]`, as
/// [`super::Layout::unpack`] gives them).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Groups {
    /// RGBA components.
    Color,
    /// A depth component.
    Depth,
    /// A stencil index.
    Stencil,
    /// A depth component and a stencil index (GL_DEPTH_STENCIL), each transferred as alone.
    DepthStencil,
    /// A colour index, converted to RGBA.
    Index,
}

impl Groups {
    /// The groups of a client `format`.
    pub fn of_format(format: u32) -> Groups {
        match format {
            gl::DEPTH_COMPONENT => Groups::Depth,
            gl::STENCIL_INDEX => Groups::Stencil,
            gl::DEPTH_STENCIL => Groups::DepthStencil,
            gl::COLOR_INDEX => Groups::Index,
            _ => Groups::Color,
        }
    }
}

/// glPixelTransfer's settings and the ten pixel maps.
#[derive(Clone, Debug, PartialEq)]
pub struct Transfer {
    /// GL_MAP_COLOR.
    pub map_color: bool,
    /// GL_MAP_STENCIL.
    pub map_stencil: bool,
    /// GL_INDEX_SHIFT.
    pub index_shift: i32,
    /// GL_INDEX_OFFSET.
    pub index_offset: i32,
    /// GL_RED_SCALE … GL_ALPHA_SCALE.
    pub scale: [f64; 4],
    /// GL_RED_BIAS … GL_ALPHA_BIAS.
    pub bias: [f64; 4],
    /// GL_DEPTH_SCALE and GL_DEPTH_BIAS.
    pub depth: (f64, f64),
    /// The maps in the order of their enums, GL_PIXEL_MAP_I_TO_I (0x0C70) to A_TO_A (0x0C79).
    pub maps: [Vec<f64>; 10],
}

impl Default for Transfer {
    fn default() -> Transfer {
        Transfer {
            map_color: false,
            map_stencil: false,
            index_shift: 0,
            index_offset: 0,
            scale: [1.0; 4],
            bias: [0.0; 4],
            depth: (1.0, 0.0),
            maps: std::array::from_fn(|_| vec![0.0]),
        }
    }
}

/// The slot of a pixel map enum in [`Transfer::maps`].
pub fn map_slot(map: u32) -> Option<usize> {
    (gl::PIXEL_MAP_I_TO_I..=gl::PIXEL_MAP_A_TO_A)
        .contains(&map)
        .then(|| (map - gl::PIXEL_MAP_I_TO_I) as usize)
}

/// Whether the map's entries are indices (I_TO_I, S_TO_S) rather than colour components.
pub fn is_index_map(map: u32) -> bool {
    matches!(map, gl::PIXEL_MAP_I_TO_I | gl::PIXEL_MAP_S_TO_S)
}

/// The slots of the maps indexed by an index (whose sizes must be powers of two).
const INDEXED: [usize; 6] = [0, 1, 2, 3, 4, 5];
const I_TO_R: usize = 2;
const S_TO_S: usize = 1;
const R_TO_R: usize = 6;

impl Transfer {
    /// Whether transfer leaves `groups` as they are (most draws: no work then).
    pub fn is_identity(&self, groups: Groups) -> bool {
        match groups {
            Groups::Color => !self.map_color && self.scale == [1.0; 4] && self.bias == [0.0; 4],
            Groups::Depth => self.depth == (1.0, 0.0),
            Groups::Stencil => !self.map_stencil && self.index_shift == 0 && self.index_offset == 0,
            Groups::DepthStencil => {
                self.is_identity(Groups::Depth) && self.is_identity(Groups::Stencil)
            }
            Groups::Index => false,
        }
    }

    /// glPixelMap's validation and storage: `values` for `map`, colour entries clamped to
    /// [0, 1]. Errors: GL_INVALID_ENUM for another map, GL_INVALID_VALUE for a size of 0,
    /// above [`MAX_PIXEL_MAP`], or not a power of two for a map indexed by an index.
    pub fn set_map(&mut self, map: u32, values: &[f64]) -> Result<(), u32> {
        let slot = map_slot(map).ok_or(gl::INVALID_ENUM)?;
        let n = values.len();
        if n == 0 || n > MAX_PIXEL_MAP || (INDEXED.contains(&slot) && !n.is_power_of_two()) {
            return Err(gl::INVALID_VALUE);
        }
        self.maps[slot] = if is_index_map(map) {
            values
                .iter()
                .map(|&v| if v.is_nan() { 0.0 } else { v })
                .collect()
        } else {
            values
                .iter()
                .map(|&v| if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) })
                .collect()
        };
        Ok(())
    }

    /// An index shifted and offset.
    fn shifted(&self, i: f64) -> i64 {
        let i = if i.is_finite() { i as i64 } else { 0 };
        let s = self.index_shift.clamp(-63, 63);
        let shifted = if s >= 0 {
            i.wrapping_shl(s as u32)
        } else {
            i >> (-s) as u32
        };
        shifted.wrapping_add(i64::from(self.index_offset))
    }

    /// Map `slot`'s entry for index `i` (i mod size; the sizes are powers of two).
    fn indexed(&self, slot: usize, i: i64) -> f64 {
        let m = &self.maps[slot];
        m[(i & (m.len() as i64 - 1)) as usize]
    }

    /// Applies the transfer to one group `g` of kind `groups`; a colour index becomes RGBA.
    pub fn apply(&self, groups: Groups, g: &mut [f64; 6]) {
        match groups {
            Groups::Color => {
                for (k, v) in g[..4].iter_mut().enumerate() {
                    let c = *v * self.scale[k] + self.bias[k];
                    let c = if c.is_nan() { 0.0 } else { c.clamp(0.0, 1.0) };
                    *v = if self.map_color {
                        let m = &self.maps[R_TO_R + k];
                        m[round_half_even(c * (m.len() - 1) as f64)]
                    } else {
                        c
                    };
                }
            }
            Groups::Depth => {
                let z = g[4] * self.depth.0 + self.depth.1;
                g[4] = if z.is_nan() { 0.0 } else { z.clamp(0.0, 1.0) };
            }
            Groups::DepthStencil => {
                self.apply(Groups::Depth, g);
                self.apply(Groups::Stencil, g);
            }
            Groups::Stencil => {
                let i = self.shifted(g[5]);
                g[5] = if self.map_stencil {
                    self.indexed(S_TO_S, i)
                } else {
                    i as f64
                };
            }
            Groups::Index => {
                let i = self.shifted(g[5]);
                for (k, v) in g[..4].iter_mut().enumerate() {
                    *v = self.indexed(I_TO_R + k, i);
                }
                g[5] = i as f64;
            }
        }
    }

    /// RGBA components `c` transferred (a texture image's texels).
    pub fn color(&self, c: [f64; 4]) -> [f64; 4] {
        if self.is_identity(Groups::Color) {
            return c;
        }
        let mut g = [c[0], c[1], c[2], c[3], 0.0, 0.0];
        self.apply(Groups::Color, &mut g);
        [g[0], g[1], g[2], g[3]]
    }

    /// Applies the transfer to every group (nothing to do when it is the identity).
    pub fn apply_all(&self, groups: Groups, gs: &mut [[f64; 6]]) {
        if !self.is_identity(groups) {
            gs.iter_mut().for_each(|g| self.apply(groups, g));
        }
    }
}

/// `x` (≥ 0) rounded to the nearest integer, halves to even (as Mesa looks colour maps up).
fn round_half_even(x: f64) -> usize {
    x.round_ties_even().max(0.0) as usize
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scale_bias_clamp_and_colour_maps() {
        let mut t = Transfer {
            scale: [2.0, 1.0, 0.5, 1.0],
            bias: [0.0, -0.25, 0.0, 2.0],
            ..Transfer::default()
        };
        let mut g = [0.4, 0.5, 0.5, 0.0, 0.0, 0.0];
        t.apply(Groups::Color, &mut g);
        assert_eq!(g[..4], [0.8, 0.25, 0.25, 1.0]);
        // A two-entry red map inverts, a four-entry green map steps.
        t.set_map(gl::PIXEL_MAP_R_TO_R, &[1.0, 0.0]).unwrap();
        t.set_map(gl::PIXEL_MAP_G_TO_G, &[0.0, 0.1, 0.2, 7.0])
            .unwrap();
        t.map_color = true;
        let mut g = [0.2, 0.5, 0.5, 0.0, 0.0, 0.0];
        t.apply(Groups::Color, &mut g);
        // red: 0.4 → round(0.4) = 0 → 1; green: 0.25 · 3 = 0.75 → 1 → 0.1; blue's and
        // alpha's one-entry maps give 0.
        assert_eq!(g[..4], [1.0, 0.1, 0.0, 0.0]);
        assert_eq!(t.maps[7][3], 1.0, "colour entries clamped");
    }

    #[test]
    fn indices_shift_offset_and_look_up() {
        let mut t = Transfer {
            index_shift: 1,
            index_offset: 1,
            ..Transfer::default()
        };
        t.set_map(gl::PIXEL_MAP_I_TO_R, &[0.0, 0.25, 0.5, 0.75])
            .unwrap();
        let mut g = [0.0, 0.0, 0.0, 0.0, 0.0, 3.0];
        t.apply(Groups::Index, &mut g);
        // 3 << 1 + 1 = 7, 7 mod 4 = 3.
        assert_eq!(g, [0.75, 0.0, 0.0, 0.0, 0.0, 7.0]);
        t.index_shift = -1;
        t.map_stencil = true;
        t.set_map(gl::PIXEL_MAP_S_TO_S, &[5.0, 9.0]).unwrap();
        let mut g = [0.0, 0.0, 0.0, 0.0, 0.0, 4.0];
        t.apply(Groups::Stencil, &mut g);
        // 4 >> 1 + 1 = 3, 3 mod 2 = 1.
        assert_eq!(g[5], 9.0);
    }

    #[test]
    fn map_errors() {
        let mut t = Transfer::default();
        assert_eq!(t.set_map(0x0C7A, &[0.0]), Err(gl::INVALID_ENUM));
        assert_eq!(t.set_map(gl::PIXEL_MAP_R_TO_R, &[]), Err(gl::INVALID_VALUE));
        assert_eq!(
            t.set_map(gl::PIXEL_MAP_I_TO_G, &[0.0; 3]),
            Err(gl::INVALID_VALUE),
            "not a power of two"
        );
        assert_eq!(t.set_map(gl::PIXEL_MAP_R_TO_R, &[0.0; 3]), Ok(()));
        assert_eq!(
            t.set_map(gl::PIXEL_MAP_R_TO_R, &[0.0; MAX_PIXEL_MAP + 1]),
            Err(gl::INVALID_VALUE)
        );
        let mut g = [f64::NAN; 6];
        t.index_shift = i32::MIN;
        t.apply(Groups::Stencil, &mut g);
        t.apply(Groups::Color, &mut g);
        t.apply(Groups::Depth, &mut g);
        assert!(g.iter().all(|v| v.is_finite()));
    }
}
