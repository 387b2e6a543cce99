//! The NURBS object's rules (errors and properties as GLU has them) and its tessellator mode
//! against closed forms.
use super::*;
use crate::gl::Context;

const LINEAR: [f32; 4] = [0.0, 0.0, 1.0, 1.0];
/// The unit square z = 0 as a bilinear patch over [0, 1]² (u along x, v along y).
const SQUARE: [f32; 12] = [0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 0.0];

fn context() -> Context {
    let mut c = Context::new(64, 64).unwrap();
    c.viewport(0, 0, 64, 64);
    c
}

fn tessellator() -> Nurbs {
    let mut n = Nurbs::new();
    n.set_property(GLU_NURBS_MODE, GLU_NURBS_TESSELLATOR as f32);
    n
}

#[test]
fn misuse_reports_glu_s_errors() {
    let mut c = context();
    let mut n = Nurbs::new();
    c.glu_end_curve(&mut n);
    c.glu_end_surface(&mut n);
    n.begin_trim();
    n.end_trim();
    assert_eq!(n.take_errors(), [7, 13, 15, 17].map(nurbs_error));
    n.begin_curve();
    n.begin_curve();
    n.nurbs_curve(&[0.0, 1.0, 0.5, 1.0], 3, &[0.0; 6], 2, gl::MAP1_VERTEX_3);
    c.glu_end_curve(&mut n);
    assert_eq!(n.take_errors(), [6, 4].map(nurbs_error));
    n.begin_curve();
    n.nurbs_curve(&LINEAR, 4, &[0.0; 8], 2, gl::MAP1_COLOR_4);
    c.glu_end_curve(&mut n);
    n.begin_curve();
    n.nurbs_curve(&LINEAR, 3, &[0.0; 6], 2, GLU_MAP1_TRIM_2);
    n.nurbs_curve(&LINEAR, -3, &[0.0; 6], 2, gl::MAP1_VERTEX_3);
    n.nurbs_curve(&LINEAR, 3, &[0.0; 2], 2, gl::MAP1_VERTEX_3);
    c.glu_end_curve(&mut n);
    assert_eq!(n.take_errors(), [8, 35, 34, 36].map(nurbs_error));
    n.begin_surface();
    n.pwl_curve(2, &[0.0; 4], 2, GLU_MAP1_TRIM_2);
    n.begin_trim();
    n.pwl_curve(2, &[0.0; 4], 2, gl::MAP1_VERTEX_3);
    c.glu_end_surface(&mut n);
    assert_eq!(n.take_errors(), [19, 14, 12].map(nurbs_error));
    // a loop that does not close
    n.begin_surface();
    n.nurbs_surface(&LINEAR, &LINEAR, 6, 3, &SQUARE, 2, 2, gl::MAP2_VERTEX_3);
    n.begin_trim();
    n.pwl_curve(3, &[0.0, 0.0, 1.0, 0.0, 1.0, 1.0], 2, GLU_MAP1_TRIM_2);
    n.end_trim();
    c.glu_end_surface(&mut n);
    assert_eq!(n.take_errors(), [nurbs_error(31)]);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    assert_eq!(
        nurbs_error_string(nurbs_error(31)),
        Some("unconnected trim curves")
    );
    assert_eq!(
        nurbs_error_string(nurbs_error(1)),
        Some("spline order un-supported")
    );
    assert_eq!(nurbs_error_string(nurbs_error(38)), None);
}

#[test]
fn properties_have_glu_s_defaults_and_checks() {
    let mut n = Nurbs::new();
    assert_eq!(n.property(GLU_SAMPLING_TOLERANCE), Some(50.0));
    assert_eq!(n.property(GLU_PARAMETRIC_TOLERANCE), Some(0.5));
    assert_eq!(n.property(GLU_U_STEP), Some(100.0));
    assert_eq!(n.property(GLU_DISPLAY_MODE), Some(GLU_FILL as f32));
    assert_eq!(
        n.property(GLU_SAMPLING_METHOD),
        Some(GLU_PATH_LENGTH as f32)
    );
    assert_eq!(n.property(GLU_AUTO_LOAD_MATRIX), Some(1.0));
    assert_eq!(n.property(GLU_NURBS_MODE), Some(GLU_NURBS_RENDERER as f32));
    assert_eq!(n.property(12345), None);
    n.set_property(GLU_DISPLAY_MODE, 7.0);
    n.set_property(GLU_SAMPLING_METHOD, GLU_FILL as f32);
    n.set_property(GLU_NURBS_MODE, 0.0);
    n.set_property(12345, 0.0);
    assert_eq!(
        n.take_errors(),
        [
            GLU_INVALID_ENUM,
            GLU_INVALID_VALUE,
            GLU_INVALID_VALUE,
            GLU_INVALID_ENUM,
            GLU_INVALID_ENUM
        ]
    );
    n.set_property(GLU_SAMPLING_METHOD, GLU_OBJECT_PATH_LENGTH as f32);
    assert_eq!(
        n.property(GLU_AUTO_LOAD_MATRIX),
        Some(0.0),
        "object space turns it off, as GLU"
    );
    n.set_property(GLU_DISPLAY_MODE, GLU_OUTLINE_PATCH as f32);
    assert_eq!(n.property(GLU_DISPLAY_MODE), Some(GLU_OUTLINE_PATCH as f32));
}

/// The rational quadratic unit circle (x·w, y·w, 0, w), counter-clockwise.
fn circle() -> Vec<f32> {
    let s = std::f32::consts::FRAC_1_SQRT_2;
    let d = [
        (1.0, 0.0, 1.0),
        (1.0, 1.0, s),
        (0.0, 1.0, 1.0),
        (-1.0, 1.0, s),
        (-1.0, 0.0, 1.0),
        (-1.0, -1.0, s),
        (0.0, -1.0, 1.0),
        (1.0, -1.0, s),
        (1.0, 0.0, 1.0),
    ];
    d.iter()
        .flat_map(|&(x, y, w)| [x * w, y * w, 0.0, w])
        .collect()
}

const CIRCLE_KNOTS: [f32; 12] = [0.0, 0.0, 0.0, 1.0, 1.0, 2.0, 2.0, 3.0, 3.0, 4.0, 4.0, 4.0];

#[test]
fn a_rational_circle_is_tessellated_onto_the_circle() {
    let mut c = context();
    let mut n = tessellator();
    n.set_property(GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE as f32);
    n.set_property(GLU_U_STEP, 10.0);
    n.begin_curve();
    n.nurbs_curve(&CIRCLE_KNOTS, 4, &circle(), 3, gl::MAP1_VERTEX_4);
    c.glu_end_curve(&mut n);
    assert_eq!(n.take_errors(), Vec::<u32>::new());
    // four pieces of length 1, ten steps each
    assert_eq!(n.output.len(), 4);
    for p in &n.output {
        assert_eq!((p.mode, p.vertices.len()), (gl::LINE_STRIP, 11));
        for v in &p.vertices {
            let r = v.position[0].hypot(v.position[1]);
            assert!((r - 1.0).abs() < 1e-6, "{:?}", v.position);
        }
    }
    // nothing was drawn in tessellator mode
    c.finish();
    assert!(c
        .framebuffer()
        .color
        .pixels()
        .iter()
        .all(|p| *p == c.framebuffer().color.get(0, 0).unwrap()));
}

#[test]
fn a_trimmed_square_keeps_what_is_left_of_its_loops() {
    let mut c = context();
    let mut n = tessellator();
    n.set_property(GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE as f32);
    n.set_property(GLU_U_STEP, 8.0);
    n.set_property(GLU_V_STEP, 8.0);
    n.begin_surface();
    n.nurbs_surface(&LINEAR, &LINEAR, 6, 3, &SQUARE, 2, 2, gl::MAP2_VERTEX_3);
    n.begin_trim();
    n.pwl_curve(
        5,
        &[0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0, 0.0, 0.0],
        2,
        GLU_MAP1_TRIM_2,
    );
    n.end_trim();
    // a clockwise circle of radius 0.25 about the centre: a hole (GLU_MAP1_TRIM_3)
    let hole: Vec<f32> = circle()
        .chunks(4)
        .flat_map(|p| [0.5 * p[3] + 0.25 * p[0], 0.5 * p[3] - 0.25 * p[1], p[3]])
        .collect();
    n.begin_trim();
    n.nurbs_curve(&CIRCLE_KNOTS, 3, &hole, 3, GLU_MAP1_TRIM_3);
    n.end_trim();
    c.glu_end_surface(&mut n);
    assert_eq!(n.take_errors(), Vec::<u32>::new());
    let mut area = 0.0f64;
    for p in &n.output {
        let v = &p.vertices;
        let tris: Vec<[&Vertex; 3]> = match p.mode {
            gl::TRIANGLES => v.chunks(3).map(|t| [&t[0], &t[1], &t[2]]).collect(),
            gl::TRIANGLE_STRIP => (2..v.len())
                .map(|k| {
                    if k % 2 == 0 {
                        [&v[k - 2], &v[k - 1], &v[k]]
                    } else {
                        [&v[k - 1], &v[k - 2], &v[k]]
                    }
                })
                .collect(),
            m => panic!("mode {m}"),
        };
        for [a, b, c] in tris {
            for x in [a, b, c] {
                assert_eq!(x.position[2], 0.0);
                assert_eq!(x.normal, Some([0.0, 0.0, 1.0]));
            }
            let (a, b, c) = (
                a.position.map(f64::from),
                b.position.map(f64::from),
                c.position.map(f64::from),
            );
            let signed = ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])) / 2.0;
            assert!(signed > 0.0, "counter-clockwise, front-facing");
            area += signed;
            let m = [(a[0] + b[0] + c[0]) / 3.0, (a[1] + b[1] + c[1]) / 3.0];
            assert!(
                (m[0] - 0.5).hypot(m[1] - 0.5) > 0.24,
                "nothing in the hole: {m:?}"
            );
        }
    }
    let want = 1.0 - std::f64::consts::PI / 16.0;
    assert!((area - want).abs() < 0.01, "{area} against {want}");
}

#[test]
fn bad_numbers_and_tolerances_end_in_bounded_time() {
    let mut c = context();
    let mut n = tessellator();
    n.set_property(GLU_SAMPLING_TOLERANCE, 0.0);
    n.begin_surface();
    let mut bad = SQUARE;
    bad[4] = f32::NAN;
    bad[9] = 1e38;
    n.nurbs_surface(&LINEAR, &LINEAR, 6, 3, &bad, 2, 2, gl::MAP2_VERTEX_3);
    c.glu_end_surface(&mut n);
    n.begin_curve();
    n.nurbs_curve(
        &[0.0, 0.0, f32::NAN, 1.0],
        3,
        &[0.0; 6],
        2,
        gl::MAP1_VERTEX_3,
    );
    c.glu_end_curve(&mut n);
    assert_eq!(n.take_errors(), [nurbs_error(4)]);
    let strips: usize = n.output.iter().map(|p| p.vertices.len()).sum();
    assert!(strips <= 2 * 1025 * 1024, "{strips}");
    // in renderer mode with the context's matrices, a zero tolerance is capped too
    let mut r = Nurbs::new();
    r.set_property(GLU_SAMPLING_TOLERANCE, 0.0);
    r.begin_surface();
    r.nurbs_surface(&LINEAR, &LINEAR, 6, 3, &SQUARE, 2, 2, gl::MAP2_VERTEX_3);
    c.glu_end_surface(&mut r);
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

/// One call of a random NURBS sequence.
#[derive(Clone, Debug)]
enum Call {
    BeginCurve,
    EndCurve,
    BeginSurface,
    EndSurface,
    BeginTrim,
    EndTrim,
    Curve {
        knots: Vec<f32>,
        stride: i32,
        data: Vec<f32>,
        order: i32,
        kind: u32,
    },
    Pwl {
        count: i32,
        data: Vec<f32>,
        stride: i32,
        kind: u32,
    },
    Surface {
        knots: Vec<f32>,
        strides: (i32, i32),
        data: Vec<f32>,
        orders: (i32, i32),
        kind: u32,
    },
    Property(u32, f32),
}

fn number() -> impl proptest::strategy::Strategy<Value = f32> {
    use proptest::prelude::*;
    prop_oneof![
        -3.0f32..3.0,
        Just(f32::NAN),
        Just(f32::INFINITY),
        Just(1e30f32),
        Just(0.0f32)
    ]
}

fn call() -> impl proptest::strategy::Strategy<Value = Call> {
    use proptest::prelude::*;
    let kinds1 = prop::sample::select(vec![
        gl::MAP1_VERTEX_3,
        gl::MAP1_VERTEX_4,
        gl::MAP1_COLOR_4,
        gl::MAP1_NORMAL,
        gl::MAP1_TEXTURE_COORD_2,
        GLU_MAP1_TRIM_2,
        GLU_MAP1_TRIM_3,
        7,
    ]);
    let kinds2 = prop::sample::select(vec![
        gl::MAP2_VERTEX_3,
        gl::MAP2_VERTEX_4,
        gl::MAP2_NORMAL,
        gl::MAP2_COLOR_4,
        gl::MAP2_TEXTURE_COORD_1,
        9,
    ]);
    let properties = prop::sample::select(vec![
        GLU_SAMPLING_METHOD,
        GLU_SAMPLING_TOLERANCE,
        GLU_DISPLAY_MODE,
        GLU_U_STEP,
        GLU_V_STEP,
        GLU_CULLING,
        GLU_NURBS_MODE,
        GLU_PARAMETRIC_TOLERANCE,
        5,
    ]);
    let values = prop::sample::select(vec![
        1.0,
        5.0,
        20.0,
        -1.0,
        f32::NAN,
        GLU_FILL as f32,
        GLU_OUTLINE_POLYGON as f32,
        GLU_OUTLINE_PATCH as f32,
        GLU_PATH_LENGTH as f32,
        GLU_PARAMETRIC_ERROR as f32,
        GLU_DOMAIN_DISTANCE as f32,
        GLU_OBJECT_PATH_LENGTH as f32,
        GLU_NURBS_TESSELLATOR as f32,
        GLU_NURBS_RENDERER as f32,
    ]);
    let knots = prop::collection::vec(
        prop_oneof![8 => (0u8..4).prop_map(f32::from), 1 => number()],
        0..10,
    )
    .prop_map(|mut k| {
        k.sort_by(f32::total_cmp);
        k
    });
    prop_oneof![
        Just(Call::BeginCurve),
        Just(Call::EndCurve),
        Just(Call::BeginSurface),
        Just(Call::EndSurface),
        Just(Call::BeginTrim),
        Just(Call::EndTrim),
        (
            knots.clone(),
            -1i32..5,
            prop::collection::vec(number(), 0..40),
            -1i32..5,
            kinds1.clone()
        )
            .prop_map(|(knots, stride, data, order, kind)| Call::Curve {
                knots,
                stride,
                data,
                order,
                kind
            }),
        (
            -1i32..6,
            prop::collection::vec(number(), 0..16),
            -1i32..4,
            kinds1
        )
            .prop_map(|(count, data, stride, kind)| Call::Pwl {
                count,
                data,
                stride,
                kind
            }),
        (
            knots,
            (-1i32..13, -1i32..5),
            prop::collection::vec(number(), 0..80),
            (-1i32..4, -1i32..4),
            kinds2
        )
            .prop_map(|(knots, strides, data, orders, kind)| Call::Surface {
                knots,
                strides,
                data,
                orders,
                kind
            }),
        (properties, values).prop_map(|(p, v)| Call::Property(p, v)),
    ]
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(200))]
    /// Random call sequences with bad numbers, orders, strides and types: no panic, GL's error
    /// flag untouched, every error a GLU one.
    #[test]
    fn random_nurbs_calls_never_panic(calls in proptest::collection::vec(call(), 0..24)) {
        let mut c = context();
        let mut n = Nurbs::new();
        for call in calls {
            match call {
                Call::BeginCurve => n.begin_curve(),
                Call::EndCurve => c.glu_end_curve(&mut n),
                Call::BeginSurface => n.begin_surface(),
                Call::EndSurface => c.glu_end_surface(&mut n),
                Call::BeginTrim => n.begin_trim(),
                Call::EndTrim => n.end_trim(),
                Call::Curve { knots, stride, data, order, kind } => n.nurbs_curve(&knots, stride, &data, order, kind),
                Call::Pwl { count, data, stride, kind } => n.pwl_curve(count, &data, stride, kind),
                Call::Surface { knots, strides, data, orders, kind } => {
                    n.nurbs_surface(&knots, &knots, strides.0, strides.1, &data, orders.0, orders.1, kind)
                }
                Call::Property(p, v) => n.set_property(p, v),
            }
            n.output.clear();
        }
        proptest::prop_assert_eq!(c.get_error(), gl::NO_ERROR);
        for e in n.take_errors() {
            proptest::prop_assert!(nurbs_error_string(e).is_some() || e == GLU_INVALID_ENUM || e == GLU_INVALID_VALUE, "{}", e);
        }
    }
}
