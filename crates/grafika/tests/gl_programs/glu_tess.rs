//! GLU's tessellator (tests/c/glu_programs.c "tess_star"): the same polygons through
//! `grafika::gl::tess`, drawn as the C ABI's callbacks draw them (GL_TRIANGLES, the vertices
//! made at crossings from the combined coordinates; boundary loops as GL_LINE_LOOPs).

use super::*;
use grafika::gl::tess::{tessellate, Settings, Winding};

/// Tessellates `contours` of `vertices` and draws the result.
fn draw_tessellated(c: &mut Context, vertices: &[[f64; 3]], contours: &[Vec<usize>], s: &Settings) {
    let out = tessellate(vertices, contours, s, true).expect("a combine callback is set");
    let at = |i: usize| {
        if i < vertices.len() {
            vertices[i]
        } else {
            out.combined[i - vertices.len()].coords
        }
    };
    for lp in &out.loops {
        c.begin(gl::LINE_LOOP);
        for &i in lp {
            let p = at(i);
            c.vertex3(p[0], p[1], p[2]);
        }
        c.end();
    }
    if !out.triangles.is_empty() {
        c.begin(gl::TRIANGLES);
        for t in &out.triangles {
            for &(i, _) in t {
                let p = at(i);
                c.vertex3(p[0], p[1], p[2]);
            }
        }
        c.end();
    }
}

#[test]
fn tessellated_stars_and_holes_match_mesa() {
    run("tess_star", 300, 120, |c| {
        let rules = [
            Winding::Odd,
            Winding::NonZero,
            Winding::Positive,
            Winding::Negative,
            Winding::AbsGeqTwo,
        ];
        let colours = [
            [1.0, 0.3, 0.3],
            [0.3, 1.0, 0.3],
            [0.3, 0.5, 1.0],
            [1.0, 1.0, 0.3],
            [1.0, 0.3, 1.0],
        ];
        c.clear_color(0.1, 0.1, 0.15, 1.0);
        c.clear(gl::COLOR_BUFFER_BIT);
        c.matrix_mode(gl::PROJECTION);
        c.load_identity();
        c.ortho(0.0, 300.0, 0.0, 120.0, -1.0, 1.0);
        c.matrix_mode(gl::MODELVIEW);
        c.load_identity();
        let mut nonzero_star = Vec::new();
        for (r, rule) in rules.into_iter().enumerate() {
            let (cx, cy) = (30.0 + 60.0 * r as f64, 85.0);
            let star: Vec<[f64; 3]> = (0..5)
                .map(|k| {
                    let a = std::f64::consts::FRAC_PI_2
                        + f64::from(k) * 4.0 * std::f64::consts::PI / 5.0;
                    [cx + 27.3 * a.cos(), cy + 27.3 * a.sin(), 0.0]
                })
                .collect();
            let sq = [
                (-25.0, -25.0),
                (25.0, -25.0),
                (25.0, 25.0),
                (-25.0, 25.0),
                (-12.0, -12.0),
                (-12.0, 12.0),
                (12.0, 12.0),
                (12.0, -12.0),
            ];
            let bx: Vec<[f64; 3]> = sq
                .iter()
                .map(|&(x, y)| [cx + x + 0.3, 30.0 + y + 0.3, 0.0])
                .collect();
            let s = Settings {
                winding: rule,
                ..Settings::default()
            };
            let [red, green, blue] = colours[r];
            c.color3(red, green, blue);
            draw_tessellated(c, &star, &[vec![0, 1, 2, 3, 4]], &s);
            draw_tessellated(c, &bx, &[vec![0, 1, 2, 3], vec![4, 5, 6, 7]], &s);
            if r == 1 {
                nonzero_star = star;
            }
        }
        let s = Settings {
            winding: Winding::NonZero,
            boundary_only: true,
            ..Settings::default()
        };
        c.color3(1.0, 1.0, 1.0);
        draw_tessellated(c, &nonzero_star, &[vec![0, 1, 2, 3, 4]], &s);
    });
}
