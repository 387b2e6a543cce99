//! GLU's NURBS renderer (tests/c/glu_programs.c "nurbs_surface" and "nurbs_curves"): the same
//! calls through `grafika::gl::nurbs`.

use super::*;
use grafika::gl::glu_consts::*;
use grafika::gl::nurbs::Nurbs;

const SHEET_U: [f32; 11] = [0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 4.0, 4.0, 4.0, 4.0];
const SHEET_V: [f32; 8] = [0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 3.0, 3.0];

/// The C program's 7 × 5 control points, u-major (stride 15 along u, 3 along v).
fn sheet() -> Vec<f32> {
    let mut s = Vec::new();
    for i in 0..7 {
        for j in 0..5 {
            let z =
                if (i + j) % 3 == 0 { 1.2f32 } else { -0.6 } * ((i * 7 + j * 3) % 5) as f32 / 4.0;
            s.extend([-3.0 + i as f32, -2.0 + j as f32, z]);
        }
    }
    s
}

/// Rational quadratic circle control points (x·w, y·w, w) about (cx, cy), clockwise if `cw`.
fn circle(cx: f32, cy: f32, r: f32, cw: bool) -> Vec<[f32; 3]> {
    let sign = if cw { -1.0 } else { 1.0 };
    let dirs: [[f32; 3]; 9] = [
        [1.0, 0.0, 1.0],
        [1.0, 1.0, 0.0],
        [0.0, 1.0, 1.0],
        [-1.0, 1.0, 0.0],
        [-1.0, 0.0, 1.0],
        [-1.0, -1.0, 0.0],
        [0.0, -1.0, 1.0],
        [1.0, -1.0, 0.0],
        [1.0, 0.0, 1.0],
    ];
    dirs.iter()
        .map(|d| {
            let w = if d[2] != 0.0 {
                1.0
            } else {
                std::f32::consts::FRAC_1_SQRT_2
            };
            [(cx + r * d[0]) * w, (cy + r * sign * d[1]) * w, w]
        })
        .collect()
}

const CIRCLE_KNOTS: [f32; 12] = [0.0, 0.0, 0.0, 1.0, 1.0, 2.0, 2.0, 3.0, 3.0, 4.0, 4.0, 4.0];

fn trims(n: &mut Nurbs) {
    let border = [0.0, 0.0, 4.0, 0.0, 4.0, 3.0, 0.0, 3.0, 0.0, 0.0];
    let hole: Vec<f32> = circle(1.2, 1.5, 0.6, true).into_iter().flatten().collect();
    let tri_line = [3.5, 0.6, 2.5, 0.6, 3.0, 1.6];
    let tri_curve = [3.0, 1.6, 3.3, 1.4, 3.6, 1.0, 3.5, 0.6];
    let cubic = [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0];
    n.begin_trim();
    n.pwl_curve(5, &border, 2, GLU_MAP1_TRIM_2);
    n.end_trim();
    n.begin_trim();
    n.nurbs_curve(&CIRCLE_KNOTS, 3, &hole, 3, GLU_MAP1_TRIM_3);
    n.end_trim();
    n.begin_trim();
    n.pwl_curve(3, &tri_line, 2, GLU_MAP1_TRIM_2);
    n.nurbs_curve(&cubic, 2, &tri_curve, 4, GLU_MAP1_TRIM_2);
    n.end_trim();
}

/// The C program's lit surface, trimmed or not.
fn lit_sheet(c: &mut Context, trimmed: bool) {
    let sheet = sheet();
    c.clear_color(0.1, 0.1, 0.15, 1.0);
    c.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    c.matrix_mode(gl::PROJECTION);
    c.load_identity();
    c.frustum(-1.1, 1.1, -0.75, 0.75, 2.0, 12.0);
    c.matrix_mode(gl::MODELVIEW);
    c.load_identity();
    c.translate(0.0, 0.0, -7.0);
    c.rotate(-50.0, 1.0, 0.0, 0.0);
    c.rotate(20.0, 0.0, 0.0, 1.0);
    for cap in [
        gl::DEPTH_TEST,
        gl::LIGHTING,
        gl::LIGHT0,
        gl::AUTO_NORMAL,
        gl::NORMALIZE,
    ] {
        c.enable(cap);
    }
    c.light_model(gl::LIGHT_MODEL_TWO_SIDE, [1.0, 0.0, 0.0, 0.0]);
    c.light(gl::LIGHT0, gl::POSITION, [1.0, 2.0, 3.0, 0.0]);
    c.material(gl::FRONT_AND_BACK, gl::DIFFUSE, [0.8, 0.6, 0.3, 1.0]);
    c.material(gl::FRONT_AND_BACK, gl::SPECULAR, [0.6, 0.6, 0.6, 1.0]);
    c.material(gl::FRONT_AND_BACK, gl::SHININESS, [30.0, 0.0, 0.0, 0.0]);
    let mut n = Nurbs::new();
    n.set_property(GLU_SAMPLING_TOLERANCE, 2.0);
    n.begin_surface();
    n.nurbs_surface(&SHEET_U, &SHEET_V, 15, 3, &sheet, 4, 3, gl::MAP2_VERTEX_3);
    if trimmed {
        trims(&mut n);
    }
    c.glu_end_surface(&mut n);
    assert_eq!(n.take_errors(), Vec::<u32>::new());
}

#[test]
fn a_nurbs_surface_matches_mesa() {
    run("nurbs_sheet", 256, 176, |c| lit_sheet(c, false));
}

#[test]
fn a_trimmed_nurbs_surface_matches_mesa() {
    run("nurbs_surface", 256, 176, |c| lit_sheet(c, true));
}

/// SGI's GLU draws a trimmed surface's outer border from coarser samples than the untrimmed
/// surface (up to 5 pixels off the silhouette); grafika's trimmed surface keeps the true
/// outline: it covers nothing outside Mesa's untrimmed picture of the same surface and misses
/// almost nothing that both of Mesa's pictures cover.
#[test]
fn a_trimmed_surface_keeps_the_untrimmed_outline() {
    let mut c = Context::new(256, 176).unwrap();
    c.viewport(0, 0, 256, 176);
    lit_sheet(&mut c, true);
    c.finish();
    let ours = &c.framebuffer().color;
    let read = |name: &str| grafika::Canvas::read_png(common::images("gl").join(name)).unwrap();
    let (sheet, trimmed) = (read("nurbs_sheet.png"), read("nurbs_surface.png"));
    let background = sheet.get(0, 0).unwrap();
    let (mut outside, mut missed) = (0, 0);
    for y in 0..176 {
        for x in 0..256 {
            let covers = |p: &grafika::Canvas| p.get(x, y).unwrap() != background;
            if covers(ours) && !covers(&sheet) {
                outside += 1;
            }
            if !covers(ours) && covers(&sheet) && covers(&trimmed) {
                missed += 1;
            }
        }
    }
    eprintln!("outside the untrimmed surface: {outside} pixels; missed: {missed}");
    assert!(
        outside <= 4 && missed <= 20,
        "{outside} pixels outside, {missed} missed"
    );
}

#[test]
fn nurbs_curves_and_a_patch_outline_match_mesa() {
    run("nurbs_curves", 256, 192, |c| {
        let ring: Vec<f32> = circle(0.0, 0.0, 1.0, false)
            .iter()
            .flat_map(|p| [p[0], p[1], 0.0, p[2]])
            .collect();
        let knots = [0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 5.0, 5.0, 5.0];
        let mut wave = Vec::new();
        let mut colours = Vec::new();
        for k in 0..8 {
            let y =
                if k % 2 == 1 { 0.8f32 } else { -0.8 } * if k == 0 || k == 7 { 0.3 } else { 1.0 };
            wave.extend([-1.0 + 2.0 * k as f32 / 7.0, y, 0.0]);
            colours.extend([k as f32 / 7.0, 1.0 - k as f32 / 7.0, 0.5, 1.0]);
        }
        let sheet = sheet();
        c.clear_color(0.1, 0.1, 0.15, 1.0);
        c.clear(gl::COLOR_BUFFER_BIT);
        c.matrix_mode(gl::PROJECTION);
        c.load_identity();
        c.ortho(-4.0, 4.0, -3.0, 3.0, -1.0, 1.0);
        c.matrix_mode(gl::MODELVIEW);
        c.load_identity();
        let mut n = Nurbs::new();
        for pass in 0..2 {
            if pass == 1 {
                n.set_property(GLU_SAMPLING_TOLERANCE, 5.0);
            }
            c.push_matrix();
            c.translate(f64::from(-2.6f32 + 2.4 * pass as f32), 1.6f32.into(), 0.0);
            c.color3(1.0, 1.0, 0.4);
            n.begin_curve();
            n.nurbs_curve(&CIRCLE_KNOTS, 4, &ring, 3, gl::MAP1_VERTEX_4);
            c.glu_end_curve(&mut n);
            c.translate(0.0, -3.0, 0.0);
            c.scale(1.1, 1.0, 1.0);
            n.begin_curve();
            n.nurbs_curve(&knots, 4, &colours, 4, gl::MAP1_COLOR_4);
            n.nurbs_curve(&knots, 3, &wave, 4, gl::MAP1_VERTEX_3);
            c.glu_end_curve(&mut n);
            c.pop_matrix();
        }
        c.color3(0.6, 0.9, 1.0);
        c.push_matrix();
        c.translate(2.7, 0.0, 0.0);
        c.scale(0.35, 0.6, 1.0);
        n.set_property(GLU_DISPLAY_MODE, GLU_OUTLINE_PATCH as f32);
        n.begin_surface();
        n.nurbs_surface(&SHEET_U, &SHEET_V, 15, 3, &sheet, 4, 3, gl::MAP2_VERTEX_3);
        c.glu_end_surface(&mut n);
        c.pop_matrix();
        assert_eq!(n.take_errors(), Vec::<u32>::new());
    });
}
