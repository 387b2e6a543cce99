//! Stage 6, rasterization: each band's items — triangles by edge functions (`triangle.rs`)
//! with flat, Gouraud or Phong shading and fog, lines and points (`line.rs`) — through the
//! per-fragment operations (`fragment.rs`). The item's shading and the fragment path (depth
//! test, the general path of alpha and stencil tests, blending, logic op and masks) are
//! monomorphized, chosen once per draw.

use super::fragment::{Ops, Target};
use super::line;
use super::setup::{Derived, Item, ShadeKind};
use super::texturing::{LineTexture, Textured};
use super::triangle::{self, Flat, Fogged, Gouraud, Shade, WindowVertex};
use crate::light::{Lighting, Rgba};
use crate::math::{vec3, Vec3};

/// Phong shading: the normal and eye position interpolated, the lighting equation per pixel.
struct Phong<'a> {
    lighting: &'a Lighting,
    eye: [Vec3; 3],
    normal: [Vec3; 3],
    flip: bool,
}

impl Shade for Phong<'_> {
    const LINEAR: bool = false;
    fn color(&self, b: [f32; 3]) -> Rgba {
        let w = b.map(f64::from);
        let eye = self.eye[0] * w[0] + self.eye[1] * w[1] + self.eye[2] * w[2];
        let n = self.normal[0] * w[0] + self.normal[1] * w[1] + self.normal[2] * w[2];
        let n = n.normalized().unwrap_or(vec3(0.0, 0.0, 1.0));
        self.lighting.shade(eye, if self.flip { -n } else { n })
    }
}

pub(super) fn raster<'a, const N: usize, const DEPTH: bool, const BLEND: bool>(
    s: &Derived,
    items: impl Iterator<Item = &'a Item<N>>,
    target: &mut Target,
) {
    let st = &s.state;
    // A triangle's shade, textured in a textured draw, with fog when it is on.
    fn fill<S: Shade, const N: usize, const DEPTH: bool, const BLEND: bool>(
        v: [WindowVertex; 3],
        tex: &[[[f32; 4]; 3]; N],
        shade: &S,
        s: &Derived,
        target: &mut Target,
    ) {
        if N > 0 && s.secondary {
            let textured = Textured::<_, N, true>::new(shade, &s.units, &v, tex);
            fogged::<_, DEPTH, BLEND>(v, &textured, &s.ops, target)
        } else if N > 0 {
            let textured = Textured::<_, N, false>::new(shade, &s.units, &v, tex);
            fogged::<_, DEPTH, BLEND>(v, &textured, &s.ops, target)
        } else {
            fogged::<_, DEPTH, BLEND>(v, shade, &s.ops, target)
        }
    }
    fn fogged<S: Shade, const DEPTH: bool, const BLEND: bool>(
        v: [WindowVertex; 3],
        shade: &S,
        ops: &Ops,
        target: &mut Target,
    ) {
        match &ops.fog {
            None => triangle::rasterize::<_, DEPTH, BLEND>(v, shade, ops, target),
            Some(fog) => {
                let fogged = Fogged {
                    inner: shade,
                    coord: v.map(|p| p.fog),
                    fog,
                };
                triangle::rasterize::<_, DEPTH, BLEND>(v, &fogged, ops, target)
            }
        }
    }
    for item in items {
        match *item {
            Item::Triangle(v, ShadeKind::Flat(c), ref tex) => {
                fill::<_, N, DEPTH, BLEND>(v, tex, &Flat(c), s, target)
            }
            Item::Triangle(v, ShadeKind::Gouraud(c), ref tex) => {
                fill::<_, N, DEPTH, BLEND>(v, tex, &Gouraud::new(c), s, target)
            }
            Item::Triangle(v, ShadeKind::Phong { eye, normal, back }, ref tex) => {
                let lighting = if back {
                    s.back_lighting.as_ref()
                } else {
                    s.front_lighting.as_ref()
                };
                if let Some(lighting) = lighting {
                    let v3 = |p: [f32; 3]| vec3(p[0].into(), p[1].into(), p[2].into());
                    let ph = Phong {
                        lighting,
                        eye: eye.map(v3),
                        normal: normal.map(v3),
                        flip: back,
                    };
                    fill::<_, N, DEPTH, BLEND>(v, tex, &ph, s, target);
                }
            }
            Item::Line {
                a,
                b,
                flat,
                counter,
                ref tex,
            } => {
                let mut c = counter;
                let (w, smooth, stipple) = (st.line_width, st.line_smooth, st.line_stipple);
                if N > 0 {
                    let lt = LineTexture::new(&s.units, s.secondary, &a, &b, tex);
                    let texture = |t: f32, col: Rgba| lt.color(t, col);
                    line::line::<DEPTH, BLEND>(
                        a, b, flat, texture, w, smooth, stipple, &mut c, &s.ops, target,
                    );
                } else {
                    let texture = |_: f32, col: Rgba| col;
                    line::line::<DEPTH, BLEND>(
                        a, b, flat, texture, w, smooth, stipple, &mut c, &s.ops, target,
                    );
                }
            }
            Item::Point(p, ref tex) => {
                let (size, smooth) = (st.point_size, st.point_smooth);
                if N > 0 {
                    let ends: [[[f32; 4]; 2]; N] = std::array::from_fn(|u| [tex[u]; 2]);
                    let lt = LineTexture::new(&s.units, s.secondary, &p, &p, &ends);
                    line::point::<DEPTH, BLEND>(
                        p,
                        |col| lt.color(0.0, col),
                        size,
                        smooth,
                        &s.ops,
                        target,
                    )
                } else {
                    line::point::<DEPTH, BLEND>(p, |col| col, size, smooth, &s.ops, target)
                }
            }
        }
    }
}
