//! Transform identities (slides 174–208) and the PHIGS normalizing transforms, as properties.

use grafika::math::{vec2, vec3, Mat3, Mat4, Vec3};
use grafika::transform::{d2, d3};
use grafika::view::phigs::{Projection, ViewSpec};
use proptest::prelude::*;

fn small() -> impl Strategy<Value = f64> {
    -10.0f64..10.0
}

fn v3() -> impl Strategy<Value = Vec3> {
    (small(), small(), small()).prop_map(|(x, y, z)| vec3(x, y, z))
}

fn angle() -> impl Strategy<Value = f64> {
    -7.0f64..7.0
}

fn close3(a: Vec3, b: Vec3) -> bool {
    (a - b).length() <= 1e-9 * (1.0 + a.length().max(b.length()))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 500, ..ProptestConfig::default() })]

    #[test]
    fn composition_is_sequential_application(d in v3(), s in v3(), a in angle(), axis in v3(), p in v3()) {
        prop_assume!(axis.length() > 1e-3);
        let (t, sc, r) = (d3::translate(d), d3::scale(s), d3::rotate(a, axis).unwrap());
        let composed = t * r * sc;
        let stepwise = t.transform_point(r.transform_point(sc.transform_point(p).unwrap()).unwrap()).unwrap();
        prop_assert!(close3(composed.transform_point(p).unwrap(), stepwise));
        let m2 = d2::translate(d.x, d.y) * d2::rotate(a) * d2::scale(s.x, s.y);
        let q = vec2(p.x, p.y);
        let step2 = d2::translate(d.x, d.y).transform_affine(d2::rotate(a).transform_affine(d2::scale(s.x, s.y).transform_affine(q)));
        prop_assert!((m2.transform_affine(q) - step2).length() < 1e-9);
        // The affine fast path equals the full homogeneous product.
        prop_assert!(m2.is_affine());
        prop_assert!((m2.transform_point(q).unwrap() - m2.transform_affine(q)).length() < 1e-9);
    }

    #[test]
    fn inverses(d in v3(), a in angle(), b in angle(), axis in v3()) {
        prop_assume!(axis.length() > 1e-3);
        // T⁻¹ = T(−d)
        prop_assert!(d3::translate(d).inverse().unwrap().approx_eq(&d3::translate(-d), 1e-12));
        prop_assert!(d2::translate(d.x, d.y).inverse().unwrap().approx_eq(&d2::translate(-d.x, -d.y), 1e-12));
        // R(a)R(b) = R(a + b), in 2D and about one axis in 3D.
        prop_assert!((d2::rotate(a) * d2::rotate(b)).approx_eq(&d2::rotate(a + b), 1e-12));
        let (ra, rb) = (d3::rotate(a, axis).unwrap(), d3::rotate(b, axis).unwrap());
        prop_assert!((ra * rb).approx_eq(&d3::rotate(a + b, axis).unwrap(), 1e-12));
        // Rotations are orthogonal with determinant 1.
        prop_assert!((ra * ra.transpose()).approx_eq(&Mat4::identity(), 1e-12));
        prop_assert!((ra.determinant() - 1.0).abs() < 1e-12);
        let r2 = d2::rotate(a);
        prop_assert!((r2 * r2.transpose()).approx_eq(&Mat3::identity(), 1e-12) && (r2.determinant() - 1.0).abs() < 1e-12);
    }

    #[test]
    fn rotation_about_a_point_and_window_to_viewport(px in small(), py in small(), z in angle(), x0 in small(), y0 in small(), w in 0.5f64..20.0, h in 0.5f64..20.0) {
        let (s, c) = z.sin_cos();
        let closed = Mat3::from_rows([
            [c, -s, px * (1.0 - c) + py * s],
            [s, c, py * (1.0 - c) - px * s],
            [0.0, 0.0, 1.0],
        ]);
        prop_assert!(d2::rotate_about(vec2(px, py), z).approx_eq(&closed, 1e-12));
        let win = d2::Rect::new(x0, y0, x0 + w, y0 + h).unwrap();
        let view = d2::Rect::new(0.0, 0.0, 640.0, 480.0).unwrap();
        let m = d2::window_to_viewport(&win, &view);
        let q = vec2(x0 + w * 0.3, y0 + h * 0.8);
        let slide_192 = vec2((q.x - win.x_min) * 640.0 / w, (q.y - win.y_min) * 480.0 / h);
        prop_assert!((m.transform_affine(q) - slide_192).length() < 1e-9);
    }

    #[test]
    fn planes_contain_their_transformed_points(d in v3(), a in angle(), axis in v3(), s in (0.2f64..5.0, 0.2f64..5.0, 0.2f64..5.0), shear in small(), points in prop::collection::vec((small(), small()), 3)) {
        prop_assume!(axis.length() > 1e-3);
        let m = d3::translate(d) * d3::rotate(a, axis).unwrap() * d3::shear_xy(shear * 0.1, 0.3) * d3::scale(vec3(s.0, s.1, s.2));
        // The plane x + 2y − z + 3 = 0 and points on it.
        let plane = grafika::math::vec4(1.0, 2.0, -1.0, 3.0);
        let moved = d3::transform_plane(&m, plane).unwrap();
        for (x, y) in points {
            let p = vec3(x, y, x + 2.0 * y + 3.0);
            let q = m.transform_point(p).unwrap();
            prop_assert!(moved.dot(q.point()).abs() < 1e-8 * (1.0 + q.length()));
        }
    }

    #[test]
    fn phigs_normalization_maps_corners_to_the_canonical_volume(
        vrp in v3(), vpn in v3(), vup in v3(),
        prp in (small(), small(), 1.0f64..40.0),
        window in (-10.0f64..0.0, 0.5f64..10.0, -10.0f64..0.0, 0.5f64..10.0),
        planes in (-5.0f64..0.5, 0.5f64..20.0),
        perspective in any::<bool>(),
    ) {
        prop_assume!(vpn.length() > 0.1 && vup.cross(vpn).length() > 0.1 * vup.length() * vpn.length());
        let (umin, du, vmin, dv) = window;
        let (front, depth) = planes;
        let spec = ViewSpec {
            vrp,
            vpn,
            vup,
            prp: vec3(prp.0, prp.1, prp.2 + front.max(0.0)),
            window: [umin, umin + du, vmin, vmin + dv],
            front,
            back: front - depth,
            projection: if perspective { Projection::Perspective } else { Projection::Parallel },
        };
        let n = spec.normalizing().unwrap();
        let corners = spec.corners().unwrap();
        let z_min = spec.z_min();
        for (k, c) in corners.iter().enumerate() {
            let q = n.transform_point(*c).unwrap();
            let (sx, sy) = ([-1.0, 1.0, 1.0, -1.0][k % 4], [-1.0, -1.0, 1.0, 1.0][k % 4]);
            let expected = match (perspective, k < 4) {
                (false, true) => vec3(sx, sy, 0.0),
                (false, false) => vec3(sx, sy, -1.0),
                (true, true) => vec3(-sx * z_min, -sy * z_min, z_min),
                (true, false) => vec3(sx, sy, -1.0),
            };
            prop_assert!(close3(q, expected) || (q - expected).length() < 1e-7, "corner {}: {:?} vs {:?}", k, q, expected);
        }
    }
}
