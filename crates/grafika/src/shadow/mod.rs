//! Shadows (slides 380–397) for the visible-surface algorithms: the shadow term S of the
//! lighting sum (slides 381–382), I = ka·C·Ia + Σᵢ Sᵢ·(diffuse + specular)ᵢ, with Sᵢ = 0 where
//! light i is blocked and 1 where it is not (a percentage-closer filtered shadow map gives the
//! fraction in between).
//!
//! A visible-surface algorithm decides the face seen at every pixel ([`crate::visible`]); a
//! shadow method decides, for the point seen there, which lights reach it: a [`Mask`]. The
//! picture is then shaded with the scene format's local model with those S.
//!
//! The methods, in the course's order:
//! - [`Method::None`]: every light reaches every point (S = 1);
//! - [`Method::Projected`]: Blinn's projected shadows ([`projected`]): every other object's
//!   facets projected from the light onto each receiving plane, and the pixels where that plane
//!   is seen and a shadow polygon covers them darkened once (as the stencil buffer does);
//!   shadows fall on planes only;
//! - [`Method::Scanline`]: Bouknight and Kelley's scanline shadows ([`scanline`]): the shadow
//!   polygons that fall on each polygon, after the light-sphere pre-filter, and each span of
//!   it lit, covered, or split;
//! - [`Method::TwoPass`]: Atherton, Weiler and Greenberg ([`two_pass`]): each polygon cut into
//!   its lit detail polygons as the light sees it, then the picture from the eye;
//! - [`Method::Volumes`]: Crow's shadow volumes ([`volumes`]): silhouette edges extruded from
//!   the light, capped, and the faces in front of (z-pass) or behind (z-fail) the visible point
//!   counted per pixel as the stencil buffer counts them;
//! - [`Method::Map`]: shadow maps (Williams' two-pass z-buffer, [`map`]): a depth map from each
//!   light (six faces of a cube around a point light), each point compared with it with a
//!   constant and a slope-scaled bias, optionally percentage-closer filtered;
//! - [`reference()`]: the ray tracer's shadow rays with every surface opaque — the mask the
//!   methods are checked against.
//!
//! What the object-space methods share (the casters, the shadow polygon of one polygon on
//! another's plane, the light-sphere pre-filter) is in [`cast`]. The scene format's lights
//! are points; a parallel light is a point light far away (the tests put one at 10⁷ times the
//! scene's size). In the polygon methods infinite planes cast no shadow polygons; a point on
//! the far side of a plane from the light is in its shadow all the same.
//!
//! The degenerate cases, as the tests check them against the shadow rays:
//! - **a light inside a closed solid**: every point outside it is dark (its faces all turn
//!   away from the light, and each method finds them between);
//! - **a light on a receiving plane** (within 10⁻⁹ of the scene's size): the plane gets no
//!   shadow polygons, and its points are lit at grazing incidence, N·L = 0 — in their attached
//!   shadow, which the lighting sum leaves out anyway;
//! - **a light at infinity** (parallel light): a point light 10⁷ times the scene's size away;
//!   the methods work in doubles and agree with the rays there too;
//! - **an occluder behind the light** (farther from the receiver than the light): it casts
//!   nothing on that receiver — the part of it beyond the light is clipped away before the
//!   projection;
//! - **an occluder coplanar with the receiver**: it casts nothing on it ([`cast`]).

pub mod cast;
pub mod map;
pub mod projected;
pub mod scanline;
pub mod two_pass;
pub mod volumes;

use crate::error::Result;
use crate::scene::camera::View;
use crate::scene::{shade as shading, Scene, Surface};
use crate::visible::{self, Rendered, Stats, Visibility};

/// The shadow methods, by their command-line names.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Method {
    /// `none`: no shadows.
    None,
    /// `projected`: Blinn's projected shadows.
    Projected,
    /// `scanline`: Bouknight–Kelley scanline shadows.
    Scanline,
    /// `two-pass`: Atherton–Weiler–Greenberg's two passes.
    TwoPass,
    /// `volumes`: Crow's shadow volumes.
    Volumes,
    /// `map`: shadow maps.
    Map,
}

impl Method {
    /// Every method, in the course's order.
    pub const ALL: [Method; 6] = [
        Method::None,
        Method::Projected,
        Method::Scanline,
        Method::TwoPass,
        Method::Volumes,
        Method::Map,
    ];

    /// The command-line name.
    pub fn name(self) -> &'static str {
        match self {
            Method::None => "none",
            Method::Projected => "projected",
            Method::Scanline => "scanline",
            Method::TwoPass => "two-pass",
            Method::Volumes => "volumes",
            Method::Map => "map",
        }
    }

    /// The method called `name`.
    pub fn from_name(name: &str) -> Option<Method> {
        Method::ALL.into_iter().find(|m| m.name() == name)
    }
}

/// The shadow methods' settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Options {
    /// The side of each shadow-map face, in texels.
    pub map_size: u32,
    /// The constant bias, as a fraction of the scene's size.
    pub bias: f64,
    /// The slope-scaled bias, in texels: times the texel's footprint and the tangent of the
    /// angle between the normal and the light.
    pub slope_bias: f64,
    /// Percentage-closer filtering over 3 × 3 texels.
    pub pcf: bool,
    /// How shadow volumes are counted.
    pub counting: volumes::Counting,
}

impl Default for Options {
    fn default() -> Options {
        Options {
            map_size: 1024,
            bias: 1e-4,
            slope_bias: 1.5,
            pcf: false,
            counting: volumes::Counting::Auto,
        }
    }
}

/// Per pixel and light, the S of the point seen there: 1 lit, 0 in shadow (between with
/// filtering); 0 where the surface turns away from the light (its attached shadow, which the
/// lighting sum leaves out anyway); 1 for the background.
#[derive(Clone, Debug, PartialEq)]
pub struct Mask {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// The lights.
    pub lights: usize,
    /// `width × height × lights` values, pixel by pixel (row 0 at the top), light by light.
    pub s: Vec<f32>,
}

impl Mask {
    /// S of light `light` at pixel (i, j).
    pub fn at(&self, i: u32, j: u32, light: usize) -> f32 {
        self.s[(j as usize * self.width as usize + i as usize) * self.lights + light]
    }

    /// Whether light `light` is blocked at pixel (i, j) (S < ½).
    pub fn shadowed(&self, i: u32, j: u32, light: usize) -> bool {
        self.at(i, j, light) < 0.5
    }
}

/// The point seen at every pixel of `visibility` (`None` for the background), with its unit
/// normal turned towards the eye.
pub fn points(
    scene: &Scene,
    surfaces: &[Surface],
    visibility: &Visibility,
    view: &View,
) -> Vec<Option<shading::SurfacePoint>> {
    let (w, h) = (visibility.width, visibility.height);
    let mut out = vec![None; w as usize * h as usize];
    for j in 0..h {
        for i in 0..w {
            let Some(hit) = visibility.at(i, j) else {
                continue;
            };
            let surface = &surfaces[hit.surface as usize];
            let ray = view.ray(i, j);
            if let Some(t) = surface.locate(&ray, hit.face as usize) {
                out[(j * w + i) as usize] = Some(shading::surface_point(
                    scene,
                    surface,
                    hit.face as usize,
                    &ray,
                    t,
                ));
            }
        }
    }
    out
}

/// A mask made by `s(pixel, point, light)` at every visible point `pts` ([`points`]).
fn mask_of(
    scene: &Scene,
    visibility: &Visibility,
    pts: &[Option<shading::SurfacePoint>],
    mut s: impl FnMut(usize, &shading::SurfacePoint, usize) -> f32,
) -> Mask {
    let lights = scene.lights.len();
    let mut out = vec![1.0f32; pts.len() * lights];
    for (k, p) in pts.iter().enumerate() {
        if let Some(p) = p {
            for l in 0..lights {
                // A point whose normal turns away from the light is in its own (attached)
                // shadow whatever the method says: the lighting sum leaves that light out
                // there anyway (N·L ≤ 1e-10).
                let to = scene.lights[l].position - p.p;
                let facing = to.length() > 0.0 && p.n.dot(to) / to.length() > 1e-10;
                out[k * lights + l] = if facing { s(k, p, l) } else { 0.0 };
            }
        }
    }
    Mask {
        width: visibility.width,
        height: visibility.height,
        lights,
        s: out,
    }
}

/// The reference: a shadow ray from each visible point to each light, every surface opaque
/// (the ray tracer's test with kt = 0; hits within the scene's shadow epsilon of either end
/// ignored).
pub fn reference(scene: &Scene, surfaces: &[Surface], visibility: &Visibility) -> Mask {
    let accel = crate::trace::Accel::new(surfaces);
    let opaque = vec![0.0; surfaces.len()];
    let eps = scene.render.shadow_epsilon;
    let view = scene.camera.view(visibility.width, visibility.height);
    let pts = points(scene, surfaces, visibility, &view);
    mask_of(scene, visibility, &pts, |_, p, l| {
        let to = scene.lights[l].position - p.p;
        let dist = to.length();
        let ray = crate::scene::camera::Ray {
            origin: p.p,
            dir: to * (1.0 / dist),
        };
        accel.transmission(&ray, eps, dist - eps, &opaque, &mut ()) as f32
    })
}

/// The mask `method` makes for the points of `visibility`.
pub fn mask(
    scene: &Scene,
    surfaces: &[Surface],
    visibility: &Visibility,
    method: Method,
    options: &Options,
    stats: &mut Stats,
) -> Result<Mask> {
    // The point seen at each pixel, found once for the method and the mask.
    let view = scene.camera.view(visibility.width, visibility.height);
    let pts = points(scene, surfaces, visibility, &view);
    let dark = match method {
        Method::None => return Ok(mask_of(scene, visibility, &pts, |_, _, _| 1.0)),
        Method::Map => {
            let maps = map::ShadowMaps::build(scene, surfaces, options, stats)?;
            return Ok(mask_of(scene, visibility, &pts, |_, p, l| {
                maps.lit(l, p, options)
            }));
        }
        Method::Projected => projected::shadowed(scene, surfaces, visibility, stats),
        Method::Scanline => scanline::shadowed(scene, surfaces, visibility, stats)?,
        Method::TwoPass => two_pass::shadowed(scene, surfaces, visibility, stats)?,
        Method::Volumes => {
            volumes::shadowed(scene, surfaces, visibility, &pts, options.counting, stats)
        }
    };
    Ok(dark_mask(scene, surfaces, visibility, &pts, &dark))
}

/// The mask of a method that says per pixel and light whether it is dark; a point beyond one of
/// the scene's planes from the light is dark too (the planes cast no shadow polygons).
fn dark_mask(
    scene: &Scene,
    surfaces: &[Surface],
    visibility: &Visibility,
    pts: &[Option<shading::SurfacePoint>],
    dark: &[bool],
) -> Mask {
    let lights = scene.lights.len();
    let view = scene.camera.view(visibility.width, visibility.height);
    let gap = 1e-9 * crate::scene::tessellate::scene_scale(surfaces, view.eye);
    let planes = cast::planes(surfaces);
    mask_of(scene, visibility, pts, |k, p, l| {
        let blocked = dark[k * lights + l]
            || cast::beyond_a_plane(&planes, p.p, scene.lights[l].position, gap);
        if blocked {
            0.0
        } else {
            1.0
        }
    })
}

/// Renders `scene` with the visible-surface `algorithm` and shadows by `method`: the
/// visibility, the mask, and the picture shaded with S from the mask.
pub fn render(
    scene: &Scene,
    algorithm: visible::Algorithm,
    method: Method,
    width: u32,
    height: u32,
    options: &Options,
) -> Result<(Rendered, Mask)> {
    let surfaces = scene.surfaces();
    let mut stats = Stats::default();
    let visibility = visible::visibility(scene, &surfaces, algorithm, width, height, &mut stats)?;
    let mask = mask(scene, &surfaces, &visibility, method, options, &mut stats)?;
    let image = visible::shade_with(scene, &surfaces, &visibility, |i, j, l| {
        f64::from(mask.at(i, j, l))
    })?;
    Ok((
        Rendered {
            image,
            visibility,
            stats,
        },
        mask,
    ))
}

#[cfg(test)]
mod polygon_tests;
#[cfg(test)]
mod tests;
