//! Stage 1 four vertices at a time: what [`super::vertex::process_vertices`] computes for one
//! vertex — eye and clip coordinates, the eye normal, its colours — for four, each quantity as
//! four lanes ([`F4`]), in the common case of an untextured draw lit by directional lights or
//! not lit at all. Every lane performs the scalar path's operations in its order, so the
//! output is bit for bit the scalar path's (a property test holds them equal); the lanes are
//! compiled for AVX where the processor has it, chosen once per call.

use super::attributes::Attrs;
use super::setup::Derived;
use super::vertex::NormalTransform;
use super::{NormalFix, Shading, Vertex, VertexSource};
use crate::clip::homogeneous::ClipVertex;
use crate::light::{Lighting, Rgba};
use crate::math::{each3, each4, transform4, vec3, vec4, Vec3x4, F4};

/// How many vertices go through at once.
const LANES: usize = 4;

/// The state of a draw whose vertices can be processed in lanes.
pub(super) struct Lanes<'a> {
    d: &'a Derived,
    /// The front lighting, and the back lighting under two-sided lighting; `None` unlit.
    lighting: Option<(&'a Lighting, Option<&'a Lighting>)>,
}

impl<'a> Lanes<'a> {
    /// The lanes of `d` for vertices with `N` texture slots, if its vertices can go through
    /// them: no texture coordinates, and no lighting, Phong shading (which lights fragments)
    /// or a lighting whose colour depends on the normal alone (see [`Lighting::lanes_apply`])
    /// with the material fixed (no glColorMaterial).
    pub(super) fn new<const N: usize>(d: &'a Derived) -> Option<Lanes<'a>> {
        if N != 0 {
            return None;
        }
        let lighting = match (d.state.lighting.as_ref(), d.state.shading) {
            (None, _) | (Some(_), Shading::Phong) => None,
            (Some(l), Shading::Flat | Shading::Gouraud) => {
                let (front, back) = (d.front_lighting.as_ref()?, d.back_lighting.as_ref()?);
                if l.color_material.is_some() || !front.lanes_apply() || !back.lanes_apply() {
                    return None;
                }
                Some((front, l.model.two_side.then_some(back)))
            }
        };
        Some(Lanes { d, lighting })
    }

    /// Processes vertices `first..first + out.len()` of `vertices` into `out`.
    pub(super) fn fill<const N: usize, V: VertexSource + ?Sized>(
        &self,
        vertices: &V,
        first: usize,
        out: &mut [ClipVertex<Attrs<N>>],
    ) {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx") {
            // SAFETY: the processor has AVX, checked just now.
            return unsafe { self.fill_avx(vertices, first, out) };
        }
        self.fill_lanes(vertices, first, out)
    }

    /// [`Lanes::fill`] compiled for AVX.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx")]
    unsafe fn fill_avx<const N: usize, V: VertexSource + ?Sized>(
        &self,
        vertices: &V,
        first: usize,
        out: &mut [ClipVertex<Attrs<N>>],
    ) {
        self.fill_lanes(vertices, first, out)
    }

    #[inline(always)]
    fn fill_lanes<const N: usize, V: VertexSource + ?Sized>(
        &self,
        vertices: &V,
        first: usize,
        out: &mut [ClipVertex<Attrs<N>>],
    ) {
        for (g, group) in out.chunks_mut(LANES).enumerate() {
            // A last group of fewer than four repeats its last vertex.
            let start = first + g * LANES;
            let last = group.len() - 1;
            // (each fetch written out: a closure need not be inlined)
            let at = |k: usize| start + k.min(last);
            let v: [Vertex; LANES] = [
                vertices.vertex(at(0)),
                vertices.vertex(at(1)),
                vertices.vertex(at(2)),
                vertices.vertex(at(3)),
            ];
            for (o, p) in group.iter_mut().zip(self.process(&v)) {
                *o = p;
            }
        }
    }

    /// Four vertices processed.
    #[inline(always)]
    fn process<const N: usize>(&self, v: &[Vertex; LANES]) -> [ClipVertex<Attrs<N>>; LANES] {
        let state = &self.d.state;
        let lanes = |f: fn(&Vertex) -> f64| F4(each4(|k| f(&v[k])));
        let position = [
            lanes(|v| v.position.x),
            lanes(|v| v.position.y),
            lanes(|v| v.position.z),
            lanes(|v| v.position.w),
        ];
        let eye4 = transform4(&state.modelview, position);
        let clip = transform4(&state.projection, eye4);
        let eye = project(eye4);
        let normal = normals(
            &self.d.normals,
            [
                lanes(|v| v.normal.x),
                lanes(|v| v.normal.y),
                lanes(|v| v.normal.z),
            ],
        );
        let colors: [(Rgba, Rgba); LANES] = match self.lighting {
            None => each4(|k| (v[k].color, v[k].color)),
            Some((front, back)) => {
                let f = front.shade_lanes(normal);
                let b = match back {
                    Some(back) => back.shade_lanes(each3(|c| normal[c].map(|x| -x))),
                    None => f,
                };
                each4(|k| (f[k], b[k]))
            }
        };
        each4(|k| {
            let at = |q: &[F4]| vec3(q[0].0[k], q[1].0[k], q[2].0[k]);
            ClipVertex {
                position: vec4(clip[0].0[k], clip[1].0[k], clip[2].0[k], clip[3].0[k]),
                attributes: Attrs::new(colors[k].0, colors[k].1, at(&eye), at(&normal)),
            }
        })
    }
}

/// [`crate::math::Vec4::project`] of four points, each its (x, y, z) where that is `None` (w
/// zero or the quotients not finite), as the scalar path takes the eye position.
#[inline(always)]
fn project(p: [F4; 4]) -> Vec3x4 {
    let q = [p[0] / p[3], p[1] / p[3], p[2] / p[3]];
    let keep = each4(|k| p[3].0[k] != 0.0 && q.iter().all(|c| c.0[k].is_finite()));
    each3(|c| F4(each4(|k| if keep[k] { q[c].0[k] } else { p[c].0[k] })))
}

/// [`NormalTransform::apply`] of four normals.
#[inline(always)]
fn normals(t: &NormalTransform, n: Vec3x4) -> Vec3x4 {
    let [x, y, z, _] = transform4(&t.matrix, [n[0], n[1], n[2], F4::splat(0.0)]);
    let n = [x, y, z];
    match t.fix {
        NormalFix::None => n,
        NormalFix::Rescale => each3(|c| n[c] * F4::splat(t.rescale)),
        NormalFix::Normalize => {
            // Vec3::normalized: the length from the dot product, the unit vector by its
            // reciprocal where the length is finite and not tiny.
            let length = (F4::splat(0.0) + n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).map(f64::sqrt);
            let scale = F4::splat(1.0) / length;
            let unit = |l: f64| l.is_finite() && l > 1e-300;
            each3(|c| {
                let scaled = n[c] * scale;
                F4(each4(|k| {
                    if unit(length.0[k]) {
                        scaled.0[k]
                    } else {
                        n[c].0[k]
                    }
                }))
            })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::light::{Light, LightModel, Material};
    use crate::math::{Mat4, Vec3};
    use crate::pipeline::state::LightingState;
    use crate::pipeline::{Face, State};
    use proptest::prelude::*;

    /// Mostly ordinary values, sometimes zeros of either sign, huge, infinite or NaN ones.
    fn value() -> impl Strategy<Value = f64> + Clone {
        prop_oneof![
            8 => -4.0f64..4.0,
            1 => Just(0.0),
            1 => Just(-0.0),
            1 => prop_oneof![Just(1e300), Just(-1e-300), Just(f64::INFINITY), Just(f64::NAN)],
        ]
    }

    fn matrix() -> impl Strategy<Value = Mat4> {
        prop_oneof![
            3 => proptest::array::uniform16(-3.0f64..3.0).prop_map(|m| Mat4 { m }),
            1 => proptest::array::uniform16(value()).prop_map(|m| Mat4 { m }),
            1 => Just(Mat4::identity()),
        ]
    }

    fn color() -> impl Strategy<Value = Rgba> {
        proptest::array::uniform4(prop_oneof![4 => 0.0f32..1.0, 1 => -1.0f32..2.0])
    }

    fn vec3_of(s: impl Strategy<Value = f64> + Clone) -> impl Strategy<Value = Vec3> {
        (s.clone(), s.clone(), s).prop_map(|(x, y, z)| vec3(x, y, z))
    }

    fn light() -> impl Strategy<Value = Light> {
        (
            color(),
            color(),
            color(),
            vec3_of(-2.0f64..2.0),
            prop_oneof![6 => Just(0.0), 1 => Just(1.0)],
            prop_oneof![6 => Just(180.0f32), 1 => 10.0f32..90.0],
        )
            .prop_map(|(ambient, diffuse, specular, p, w, spot_cutoff)| Light {
                ambient,
                diffuse,
                specular,
                position: vec4(p.x, p.y, p.z, w),
                spot_cutoff,
                ..Light::gl_default(0)
            })
    }

    fn material() -> impl Strategy<Value = Material> {
        (
            color(),
            color(),
            color(),
            color(),
            prop_oneof![Just(0.0f32), 0.0f32..128.0],
        )
            .prop_map(
                |(ambient, diffuse, specular, emission, shininess)| Material {
                    ambient,
                    diffuse,
                    specular,
                    emission,
                    shininess,
                },
            )
    }

    fn lighting() -> impl Strategy<Value = Option<LightingState>> {
        let lit = (
            proptest::collection::vec(light(), 0..4),
            material(),
            material(),
            color(),
            any::<bool>(),
            prop_oneof![8 => Just(false), 1 => Just(true)],
            prop_oneof![8 => Just(false), 1 => Just(true)],
        )
            .prop_map(
                |(lights, front, back, ambient, two_side, local_viewer, separate_specular)| {
                    LightingState {
                        lights,
                        front,
                        back,
                        model: LightModel {
                            ambient,
                            local_viewer,
                            two_side,
                            separate_specular,
                        },
                        color_material: None,
                        color_material_face: Face::FrontAndBack,
                    }
                },
            );
        prop_oneof![1 => Just(None), 4 => lit.prop_map(Some)]
    }

    fn vertex() -> impl Strategy<Value = Vertex> {
        (vec3_of(value()), value(), vec3_of(value()), color()).prop_map(|(p, w, n, c)| {
            Vertex::at(p.x, p.y, p.z)
                .with_normal(n)
                .with_color(c)
                .with_position_w(w)
        })
    }

    impl Vertex {
        fn with_position_w(mut self, w: f64) -> Vertex {
            self.position.w = if w.is_finite() && w.abs() < 0.5 {
                1.0
            } else {
                w
            };
            self
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(2000))]

        /// Where the lanes take a state, each vertex comes out of them exactly as out of the
        /// general path (the Debug text: every bit but a NaN's payload).
        #[test]
        fn lanes_give_the_general_path_s_vertices(
            modelview in matrix(),
            projection in matrix(),
            fix in prop_oneof![Just(NormalFix::None), Just(NormalFix::Rescale), Just(NormalFix::Normalize)],
            shading in prop_oneof![Just(Shading::Flat), Just(Shading::Gouraud), Just(Shading::Phong)],
            lighting in lighting(),
            vertices in proptest::collection::vec(vertex(), 1..11),
        ) {
            let mut state = State::new(64, 48);
            state.modelview = modelview;
            state.projection = projection;
            state.normal_fix = fix;
            state.shading = shading;
            state.lighting = lighting;
            let d = Derived::new(state, false);
            let Some(lanes) = Lanes::new::<0>(&d) else {
                return Ok(());
            };
            let general = crate::pipeline::vertex::processor::<0>(&d);
            // The lanes as the processor runs them (for AVX here), and compiled for the
            // baseline instruction set.
            let mut out = vec![general(&vertices[0]); vertices.len()];
            let mut baseline = out.clone();
            lanes.fill(&vertices[..], 0, &mut out);
            lanes.fill_lanes(&vertices[..], 0, &mut baseline);
            for ((v, o), b) in vertices.iter().zip(&out).zip(&baseline) {
                prop_assert_eq!(format!("{:?}", general(v)), format!("{:?}", o));
                prop_assert_eq!(format!("{:?}", general(v)), format!("{:?}", b));
            }
        }
    }

    #[test]
    fn the_lanes_take_directional_lights_and_leave_the_rest() {
        let mut state = State::new(8, 8);
        assert!(Lanes::new::<0>(&Derived::new(state.clone(), false)).is_some());
        assert!(Lanes::new::<6>(&Derived::new(state.clone(), false)).is_none());
        let mut lighting = LightingState {
            lights: vec![Light::gl_default(0)],
            front: Material::default(),
            back: Material::default(),
            model: LightModel::default(),
            color_material: None,
            color_material_face: Face::FrontAndBack,
        };
        state.lighting = Some(lighting.clone());
        assert!(Lanes::new::<0>(&Derived::new(state.clone(), false)).is_some());
        lighting.lights[0].position = vec4(1.0, 2.0, 3.0, 1.0);
        state.lighting = Some(lighting.clone());
        assert!(Lanes::new::<0>(&Derived::new(state.clone(), false)).is_none());
        lighting.lights[0].position = vec4(0.0, 0.0, 1.0, 0.0);
        lighting.color_material = Some(crate::pipeline::ColorMaterial::Diffuse);
        state.lighting = Some(lighting);
        assert!(Lanes::new::<0>(&Derived::new(state, false)).is_none());
    }
}
