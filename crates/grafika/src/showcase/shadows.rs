//! Plates of the shadow methods (issue 16): `scenes/shadows.json` under the five methods and
//! the ray tracer, each marked where its shadow mask differs from the ray tracer's; shadow-map
//! aliasing against map size and bias; and a shadow volume drawn as translucent geometry.

use super::{label, rows_of, INK};
use crate::canvas::Canvas;
use crate::color::Rgba8;
use crate::error::Result;
use crate::scene::examples;
use crate::shadow::{self, Method, Options};
use crate::visible;

const W: u32 = 320;
const H: u32 = 240;

/// Where a mask differs from the reference, painted magenta.
const DIFFERS: Rgba8 = Rgba8::rgb(230, 0, 200);

/// One method's picture, with the pixels where its mask and the ray tracer's differ marked
/// when `mark` is set, and how many there are.
fn marked(method: Method, options: &Options, mark: bool) -> Result<(Canvas, usize)> {
    let scene = examples::shadows();
    let (mut r, mask) = shadow::render(&scene, visible::Algorithm::ZBuffer, method, W, H, options)?;
    let want = shadow::reference(&scene, &scene.surfaces(), &r.visibility);
    let mut differ = 0;
    for j in 0..H {
        for i in 0..W {
            if mask.shadowed(i, j, 0) != want.shadowed(i, j, 0) {
                differ += 1;
                if mark {
                    r.image.set(i as i32, j as i32, DIFFERS);
                }
            }
        }
    }
    Ok((r.image, differ))
}

/// The five methods and the ray tracer.
pub(super) fn methods() -> Result<Canvas> {
    let mut panels = Vec::new();
    for method in [
        Method::Projected,
        Method::Scanline,
        Method::TwoPass,
        Method::Volumes,
        Method::Map,
    ] {
        let (image, differ) = marked(method, &Options::default(), true)?;
        let title = format!("{} - {differ} PX DIFFER", method.name().to_uppercase());
        panels.push(label::labelled(&image, &title, INK)?);
    }
    let scene = examples::shadows();
    let traced = crate::trace::render(
        &scene,
        W,
        H,
        &crate::trace::Options::default(),
        visible::NO_PROGRESS,
    )?;
    panels.push(label::labelled(&traced.image, "RAY TRACER", INK)?);
    let mut it = panels.into_iter();
    rows_of(
        vec![
            it.by_ref().take(3).collect(),
            it.take(3).collect::<Vec<_>>(),
        ],
        8,
    )
}

/// Shadow maps of 64, 256 and 2048 texels a side, marked where they differ from the rays;
/// then, unmarked, no bias (acne), the default, and a bias of 3 % of the scene (peter
/// panning).
pub(super) fn map_aliasing() -> Result<Canvas> {
    let mut rows = Vec::new();
    let mut row = Vec::new();
    for n in [64u32, 256, 2048] {
        let options = Options {
            map_size: n,
            ..Options::default()
        };
        let (image, differ) = marked(Method::Map, &options, true)?;
        row.push(label::labelled(
            &image,
            &format!("{n} TEXELS - {differ} PX"),
            INK,
        )?);
    }
    rows.push(row);
    let mut row = Vec::new();
    for (bias, slope, title) in [
        (0.0, 0.0, "ACNE"),
        (1e-4, 1.5, "DEFAULT BIAS"),
        (0.03, 1.5, "PETER PANNING"),
    ] {
        let options = Options {
            bias,
            slope_bias: slope,
            ..Options::default()
        };
        let (image, differ) = marked(Method::Map, &options, false)?;
        row.push(label::labelled(
            &image,
            &format!("{title} - {differ} PX"),
            INK,
        )?);
    }
    rows.push(row);
    rows_of(rows, 8)
}

/// The shadow-volume exercise with its volumes drawn in translucent orange.
pub(super) fn volume_geometry() -> Result<Canvas> {
    let mut c = crate::gl::Context::new(400, 400)?;
    c.viewport(0, 0, 400, 400);
    crate::exercises::shadow_volumes_shown(&mut c);
    c.finish();
    Ok(c.framebuffer().color.clone())
}
