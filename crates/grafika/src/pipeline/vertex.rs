//! Stage 1, vertex processing (OpenGL 1.5 §2.10–2.14): for every vertex, eye = modelview ·
//! object and clip = projection · eye; its normal by the inverse transpose of the modelview,
//! renormalized as GL_NORMALIZE or GL_RESCALE_NORMAL say; lit ([`crate::light`]) for flat and
//! Gouraud shading, front and (two-sided) back colours, the material following the vertex colour
//! under glColorMaterial. In: the application's [`Vertex`]es; out: [`ClipVertex`]es with their
//! [`Attrs`], in the same order. Independent per vertex, so large batches run in parallel
//! chunks. Also the raster position (§2.13), which is a vertex processed alone.

use super::attributes::{Attrs, SECONDARY, TEXTURED_SLOTS};
use super::lanes::Lanes;
#[cfg(feature = "parallel")]
use super::pool;
use super::setup::{window_from_ndc, Derived};
use super::texturing::{TexGen, TextureUnit};
use super::{ColorMaterial, NormalFix, Shading, State, Vertex};
use crate::clip::homogeneous::ClipVertex;
use crate::light::{Lighting, Material, Rgba};
use crate::math::{vec3, Mat4, Vec3, Vec4};

/// From how many vertices vertex processing is split across threads.
const PARALLEL_VERTICES: usize = 4096;

/// Normals from object to eye coordinates: the inverse transpose of the modelview, then
/// GL_RESCALE_NORMAL's factor or GL_NORMALIZE.
#[derive(Clone, Copy, Debug)]
pub(super) struct NormalTransform {
    pub(super) matrix: Mat4,
    pub(super) rescale: f64,
    pub(super) fix: NormalFix,
}

impl NormalTransform {
    pub(super) fn new(state: &State) -> NormalTransform {
        let m = state.modelview;
        let matrix = m
            .inverse()
            .map(|i| i.transpose())
            .unwrap_or(Mat4::identity());
        let rescale = match state.normal_fix {
            NormalFix::Rescale => m.inverse().map(|inv| {
                let r = vec3(inv.get(2, 0), inv.get(2, 1), inv.get(2, 2)).length();
                if r > 0.0 {
                    1.0 / r
                } else {
                    1.0
                }
            }),
            _ => None,
        }
        .unwrap_or(1.0);
        NormalTransform {
            matrix,
            rescale,
            fix: state.normal_fix,
        }
    }

    pub(super) fn apply(&self, n: Vec3) -> Vec3 {
        let n = self.matrix.transform_direction(n);
        match self.fix {
            NormalFix::None => n,
            NormalFix::Rescale => n * self.rescale,
            NormalFix::Normalize => n.normalized().unwrap_or(n),
        }
    }
}

/// The material with glColorMaterial's replacement applied.
fn material_for(base: &Material, cm: Option<ColorMaterial>, c: Rgba) -> Material {
    let mut m = *base;
    match cm {
        None => {}
        Some(ColorMaterial::Ambient) => m.ambient = c,
        Some(ColorMaterial::Diffuse) => m.diffuse = c,
        Some(ColorMaterial::Specular) => m.specular = c,
        Some(ColorMaterial::Emission) => m.emission = c,
        Some(ColorMaterial::AmbientAndDiffuse) => {
            m.ambient = c;
            m.diffuse = c;
        }
    }
    m
}

/// The colour glRasterPos gives the raster position (OpenGL 1.5 §2.13): the current colour,
/// or with lighting on, the front colour the lighting equation gives a vertex at `p` with
/// `normal` and `color` (glColorMaterial included).
pub fn raster_color(state: &State, p: Vec4, normal: Vec3, color: Rgba) -> Rgba {
    let Some(l) = state.lighting.as_ref() else {
        return color;
    };
    let eye4 = state.modelview * p;
    let eye = eye4.project().unwrap_or(eye4.xyz());
    let material = material_for(&l.front, l.color_material_for(false), color);
    Lighting::new(&material, &l.lights, &l.model)
        .shade(eye, NormalTransform::new(state).apply(normal))
}

/// The texture coordinates `unit` gives a vertex at `p` with `normal` and the coordinates
/// `given` (generated where the unit generates them, through its texture matrix): the raster
/// position's (GL_CURRENT_RASTER_TEXTURE_COORDS), and feedback's for any vertex.
pub fn tex_coords(
    state: &State,
    unit: &TextureUnit,
    p: Vec4,
    normal: Vec3,
    given: [f32; 4],
) -> [f32; 4] {
    let eye4 = state.modelview * p;
    // The eye normal (a matrix inverse) only for the modes that read it.
    let needs_normal = unit.gen.iter().any(|g| {
        matches!(
            g,
            Some(TexGen::SphereMap | TexGen::ReflectionMap | TexGen::NormalMap)
        )
    });
    let normal = if needs_normal {
        NormalTransform::new(state).apply(normal)
    } else {
        normal
    };
    unit.coordinates(given, p, eye4, normal)
}

/// glRasterPos (OpenGL 1.5 §2.13): `p` in object coordinates through the modelview and
/// projection matrices; the window position (x, y, depth) when the point is inside the clip
/// volume and on the kept side of every enabled user clip plane, `None` (the raster position
/// invalid) otherwise. The fourth value is the raster distance, |z_eye| as for vertices: the
/// fog coordinate of glBitmap's and glDrawPixels' fragments.
pub fn raster_position(state: &State, p: Vec4) -> Option<(f64, f64, f64, f64)> {
    let eye4 = state.modelview * p;
    let distance = eye4.project().unwrap_or(eye4.xyz()).z.abs();
    let c = state.projection * eye4;
    let inside = c.w > 0.0
        && [c.x, c.y, c.z].iter().all(|v| v.abs() <= c.w)
        && state.clip_planes.iter().all(|p| p.dot(eye4) >= 0.0);
    if !inside {
        return None;
    }
    let win = window_from_ndc(state).transform_point(c.project()?)?;
    [win.x, win.y, win.z]
        .iter()
        .all(|v| v.is_finite())
        .then_some((win.x, win.y, win.z, distance))
}

/// Vertex processing of one vertex under the derived state `d`: the general path, for any
/// state (the lanes of `lanes.rs` take the common cases four at a time, to the same bits).
pub(super) fn processor<const N: usize>(
    d: &Derived,
) -> impl Fn(&Vertex) -> ClipVertex<Attrs<N>> + Sync + '_ {
    let state = &d.state;
    let lit = state.lighting.as_ref();
    let uses_color_material = lit.is_some_and(|l| l.color_material.is_some());
    let eye_from_object = state.modelview;
    let normals = &d.normals;
    // A textured draw carries GL_SEPARATE_SPECULAR_COLOR's secondary colours to add after
    // texturing (an untextured one adds them at once: there is nothing between).
    let split = N >= TEXTURED_SLOTS && lit.is_some_and(|l| l.model.separate_specular);
    move |v: &Vertex| {
        let mut secondary = [[0.0f32; 3]; 2];
        let eye4 = eye_from_object * v.position;
        let clip = state.projection * eye4;
        let eye = eye4.project().unwrap_or(eye4.xyz());
        let normal = normals.apply(v.normal);
        let (front, back) = match (lit, state.shading) {
            (Some(l), Shading::Flat | Shading::Gouraud) => {
                // With glColorMaterial the material follows the vertex colour; otherwise the
                // lighting prepared once serves every vertex.
                let per_vertex;
                let (fl, bl) = if uses_color_material {
                    per_vertex = (
                        Lighting::new(
                            &material_for(&l.front, l.color_material_for(false), v.color),
                            &l.lights,
                            &l.model,
                        ),
                        Lighting::new(
                            &material_for(&l.back, l.color_material_for(true), v.color),
                            &l.lights,
                            &l.model,
                        ),
                    );
                    (&per_vertex.0, &per_vertex.1)
                } else {
                    (
                        d.front_lighting.as_ref().unwrap(),
                        d.back_lighting.as_ref().unwrap(),
                    )
                };
                if split {
                    let front = fl.shade_split(eye, normal);
                    let back = if l.model.two_side {
                        bl.shade_split(eye, -normal)
                    } else {
                        front
                    };
                    secondary = [front.1, back.1];
                    (front.0, back.0)
                } else {
                    let front = fl.shade(eye, normal);
                    let back = if l.model.two_side {
                        bl.shade(eye, -normal)
                    } else {
                        front
                    };
                    (front, back)
                }
            }
            _ => (v.color, v.color),
        };
        let mut attributes = Attrs::new(front, back, eye, normal);
        if split {
            for (k, c) in secondary.iter().enumerate() {
                attributes.tex[SECONDARY + k] = [c[0], c[1], c[2], 1.0];
            }
        }
        if N > 0 {
            for unit in &d.units {
                let u = state.texture_units[unit.index].as_ref().expect("active");
                attributes.tex[unit.index] =
                    u.coordinates(v.tex[unit.index], v.position, eye4, normal);
            }
        }
        ClipVertex {
            position: clip,
            attributes,
        }
    }
}

/// Processes `vertices` into `processed` (reused: it keeps its length from call to call when
/// the count is unchanged) under the derived state `d`, on `threads` threads.
pub(super) fn process_vertices<const N: usize, V: super::VertexSource + ?Sized>(
    d: &Derived,
    vertices: &V,
    threads: usize,
    processed: &mut Vec<ClipVertex<Attrs<N>>>,
) {
    let process = processor::<N>(d);
    // Untextured vertices lit by directional lights or unlit go through four at a time.
    let lanes = Lanes::new::<N>(d);
    let fill = |first: usize, out: &mut [ClipVertex<Attrs<N>>]| match &lanes {
        Some(lanes) => lanes.fill(vertices, first, out),
        None => {
            for (j, o) in out.iter_mut().enumerate() {
                *o = process(&vertices.vertex(first + j));
            }
        }
    };
    // Vertices are independent: with more than one thread, chunks of them are processed in
    // parallel straight into place (the buffer keeps its length from frame to frame, so it is
    // only filled once).
    let count = vertices.count();
    if count == 0 {
        processed.clear();
        return;
    }
    if processed.len() != count {
        processed.resize(count, process(&vertices.vertex(0)));
    }
    let parallel = cfg!(feature = "parallel") && threads > 1 && count >= PARALLEL_VERTICES;
    #[cfg(feature = "parallel")]
    if parallel {
        use rayon::prelude::*;
        let chunk = count.div_ceil(threads * 4);
        pool().install(|| {
            processed
                .par_chunks_mut(chunk)
                .enumerate()
                .for_each(|(k, out)| fill(k * chunk, out))
        });
    }
    if !parallel {
        fill(0, processed);
    }
}
