//! Shadow maps (Williams' two-pass z-buffer): first the scene's depth as seen from each light,
//! then every visible point compared with it — in shadow when something in the map is nearer
//! the light than the point.
//!
//! A point light sees all round, so its map is a cube of six square faces, each a 90°
//! perspective view along one axis (the faces meet without gaps: a direction belongs to the
//! face of its largest coordinate). Each face is a z-buffer of the scene's facets (the
//! polygons of [`crate::scene::tessellate`]) clipped to its frustum, keeping per texel the
//! nearest depth along the face's axis. Of closed surfaces only the faces turned away from the
//! light are drawn (second-depth shadow maps): a face towards the light is compared with the
//! solid's far side, so the depth discontinuities at its own edges cannot darken it. A point at depth z is lit when z − bias ≤ the texel's
//! depth; the bias is a constant (a fraction of the scene's size) plus a slope-scaled part,
//! the texel's footprint at that depth times the tangent of the angle between the normal and
//! the light, which is what a surface tilted away from the light needs to stop shadowing
//! itself ("shadow acne"); too much bias detaches shadows from their casters ("peter
//! panning"). Percentage-closer filtering compares with the 3 × 3 texels around and returns
//! the fraction lit.

use super::Options;
use crate::error::{Error, Result};
use crate::math::{vec3, Vec3};
use crate::scene::camera::View;
use crate::scene::shade::SurfacePoint;
use crate::scene::{tessellate, Scene, Surface};
use crate::visible::screen::{clip_to_half_space, ScreenPolygon};
use crate::visible::Stats;

/// The largest face side accepted (six faces of 4096² f32 are 384 MiB per light).
pub const MAX_SIZE: u32 = 4096;

/// The frames of the cube's faces: forward, right, up.
const FACES: [(Vec3, Vec3, Vec3); 6] = [
    (
        vec3(1.0, 0.0, 0.0),
        vec3(0.0, 0.0, -1.0),
        vec3(0.0, 1.0, 0.0),
    ),
    (
        vec3(-1.0, 0.0, 0.0),
        vec3(0.0, 0.0, 1.0),
        vec3(0.0, 1.0, 0.0),
    ),
    (
        vec3(0.0, 1.0, 0.0),
        vec3(1.0, 0.0, 0.0),
        vec3(0.0, 0.0, -1.0),
    ),
    (
        vec3(0.0, -1.0, 0.0),
        vec3(1.0, 0.0, 0.0),
        vec3(0.0, 0.0, 1.0),
    ),
    (
        vec3(0.0, 0.0, 1.0),
        vec3(1.0, 0.0, 0.0),
        vec3(0.0, 1.0, 0.0),
    ),
    (
        vec3(0.0, 0.0, -1.0),
        vec3(-1.0, 0.0, 0.0),
        vec3(0.0, 1.0, 0.0),
    ),
];

/// The face a direction belongs to: its largest coordinate's axis and sign.
fn face_of(d: Vec3) -> usize {
    let (ax, ay, az) = (d.x.abs(), d.y.abs(), d.z.abs());
    if ax >= ay && ax >= az {
        usize::from(d.x < 0.0)
    } else if ay >= az {
        2 + usize::from(d.y < 0.0)
    } else {
        4 + usize::from(d.z < 0.0)
    }
}

/// One light's cube of depth maps.
#[derive(Clone, Debug)]
pub struct CubeMap {
    /// The light's position.
    pub light: Vec3,
    /// The side of a face in texels.
    pub size: u32,
    /// Per face, `size²` depths along the face's axis, rows from the top (∞: nothing there).
    pub faces: [Vec<f32>; 6],
}

/// The cube maps of every light of a scene.
#[derive(Clone, Debug)]
pub struct ShadowMaps {
    /// One per light.
    pub maps: Vec<CubeMap>,
    /// The scene's size seen from the lights (the constant bias's unit).
    pub scale: f64,
}

impl ShadowMaps {
    /// Renders the depth maps of every light of `scene`.
    pub fn build(
        scene: &Scene,
        surfaces: &[Surface],
        options: &Options,
        stats: &mut Stats,
    ) -> Result<ShadowMaps> {
        let n = options.map_size;
        let finite = |x: f64| x.is_finite() && x >= 0.0;
        if n == 0 || n > MAX_SIZE || !finite(options.bias) || !finite(options.slope_bias) {
            return Err(Error::Invalid {
                what: "shadow map",
                detail: format!(
                    "size {n}, bias {}, slope bias {}: the size from 1 to {MAX_SIZE}, the biases finite and not negative",
                    options.bias, options.slope_bias
                ),
            });
        }
        let mut maps = Vec::new();
        let mut scale: f64 = 1.0;
        for light in &scene.lights {
            let (map, s) = CubeMap::render(light.position, surfaces, n, stats);
            scale = scale.max(s);
            maps.push(map);
        }
        stats.add(
            "map texels",
            6 * u64::from(n) * u64::from(n) * maps.len() as u64,
        );
        Ok(ShadowMaps { maps, scale })
    }

    /// S of light `light` at the point `p`: 1 lit, 0 in shadow, the fraction of the 3 × 3
    /// texels lit with percentage-closer filtering.
    pub fn lit(&self, light: usize, p: &SurfacePoint, options: &Options) -> f32 {
        let map = &self.maps[light];
        let d = p.p - map.light;
        let k = face_of(d);
        let (f, r, u) = FACES[k];
        let z = d.dot(f);
        if z <= 0.0 || z.is_nan() {
            return 1.0; // at the light itself
        }
        let n = f64::from(map.size);
        let x = (d.dot(r) / z + 1.0) * n / 2.0;
        let y = (1.0 - d.dot(u) / z) * n / 2.0;
        // The bias: constant, plus the texel's footprint at this depth times tan θ.
        let to_light = (d * (-1.0 / d.length())).dot(p.n).abs().max(0.05);
        let tan = (1.0 - to_light * to_light).max(0.0).sqrt() / to_light;
        let bias = options.bias * self.scale + options.slope_bias * (2.0 * z / n) * tan;
        let depth = &map.faces[k];
        let size = map.size as i64;
        let test = |i: i64, j: i64| {
            let (i, j) = (i.clamp(0, size - 1), j.clamp(0, size - 1));
            z - bias <= f64::from(depth[(j * size + i) as usize])
        };
        let (i, j) = (x.floor() as i64, y.floor() as i64);
        if !options.pcf {
            return if test(i, j) { 1.0 } else { 0.0 };
        }
        let mut lit = 0;
        for dj in -1..=1 {
            for di in -1..=1 {
                lit += i32::from(test(i + di, j + dj));
            }
        }
        lit as f32 / 9.0
    }
}

impl CubeMap {
    /// The six depth maps of a light at `light`; also the scene's size seen from it.
    pub fn render(light: Vec3, surfaces: &[Surface], n: u32, stats: &mut Stats) -> (CubeMap, f64) {
        let scale = tessellate::scene_scale(surfaces, light);
        let near = 1e-6 * scale;
        let closed: Vec<bool> = surfaces.iter().map(super::cast::is_closed).collect();
        let mut faces: [Vec<f32>; 6] =
            std::array::from_fn(|_| vec![f32::INFINITY; (n * n) as usize]);
        for (k, &(f, r, u)) in FACES.iter().enumerate() {
            let view = View {
                eye: light,
                f,
                r,
                u,
                sx: 1.0,
                sy: 1.0,
                perspective: true,
                width: n,
                height: n,
            };
            let depth = &mut faces[k];
            let margin = 1.0 + 2.0 / f64::from(n);
            for facet in tessellate::facets(surfaces, &view) {
                // Of a closed surface only the faces turned away from the light go into the
                // map (second-depth, Wang and Molnar): a lit face is then compared with the
                // solid's far side and never shadows itself, and its points that face away are
                // in attached shadow anyway.
                let outward = super::cast::outward(surfaces, &closed, &facet);
                if let Some(n) = outward {
                    if n.dot(facet.vertices[0] - light) < 0.0 {
                        continue;
                    }
                }
                let eye: Vec<Vec3> = facet.vertices.iter().map(|&p| view.to_eye(p)).collect();
                // Clipped to the face's frustum (a texel wider on each side) and the near plane.
                let mut poly = eye;
                for plane in [
                    vec3(0.0, 0.0, 1.0),
                    vec3(-1.0, 0.0, margin),
                    vec3(1.0, 0.0, margin),
                    vec3(0.0, -1.0, margin),
                    vec3(0.0, 1.0, margin),
                ] {
                    let off = if plane.x == 0.0 && plane.y == 0.0 {
                        near
                    } else {
                        0.0
                    };
                    poly = clip_to_half_space(&poly, plane, -off);
                    if poly.len() < 3 {
                        break;
                    }
                }
                if poly.len() < 3 {
                    continue;
                }
                let points: Vec<Vec3> = poly
                    .iter()
                    .map(|e| {
                        let (x, y) = view.to_pixel(*e);
                        vec3(x, y, -1.0 / e.z)
                    })
                    .collect();
                let Some(sp) = ScreenPolygon::new(points, facet.surface, facet.face) else {
                    continue;
                };
                stats.add("map facets drawn", 1);
                let area = crate::canvas::PixelRect {
                    x_min: 0,
                    y_min: 0,
                    x_max: n as i32 - 1,
                    y_max: n as i32 - 1,
                };
                crate::visible::for_each_span(&sp, area, |row, first, last| {
                    for c in first..=last {
                        let zeta = sp.depth_at(c as f64 + 0.5, row as f64 + 0.5);
                        let z = (-1.0 / zeta) as f32;
                        let t = &mut depth[row * n as usize + c];
                        if z > 0.0 && z < *t {
                            *t = z;
                        }
                    }
                });
            }
        }
        (
            CubeMap {
                light,
                size: n,
                faces,
            },
            scale,
        )
    }
}
