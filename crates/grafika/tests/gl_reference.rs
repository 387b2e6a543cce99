//! The course's exercises through grafika::gl against Mesa's pictures of the same C code
//! (tests/c/gl_exercises.c, tests/images/gl/make_references.sh; tolerances in the .toml files).

mod common;

use grafika::canvas::Canvas;
use grafika::gl::{consts as gl, Context};

fn gouraud_triangle() -> Canvas {
    let mut c = Context::new(200, 200).unwrap();
    c.viewport(0, 0, 200, 200);
    c.clear_color(1.0, 1.0, 1.0, 0.0);
    c.matrix_mode(gl::PROJECTION);
    c.load_identity();
    c.glu_ortho_2d(0.0, 200.0, 0.0, 200.0);
    c.clear(gl::COLOR_BUFFER_BIT);
    c.shade_model(gl::SMOOTH);
    c.begin(gl::TRIANGLES);
    c.color3(1.0, 0.0, 0.0);
    c.vertex3(5.0, 5.0, 0.0);
    c.color3(0.0, 0.0, 1.0);
    c.vertex3(195.0, 5.0, 0.0);
    c.color3(0.0, 1.0, 0.0);
    c.vertex3(100.0, 195.0, 0.0);
    c.end();
    c.flush();
    assert_eq!(c.get_error(), gl::NO_ERROR);
    c.framebuffer().color.clone()
}

#[test]
fn gouraud_triangle_matches_mesa() {
    let mesa = Canvas::read_png(common::images("gl").join("gouraud_triangle.png")).unwrap();
    let ours = gouraud_triangle();
    let (max_diff, max_bad) = common::tolerance("gl", "gouraud_triangle");
    let (mut bad, mut worst) = (0, 0u8);
    for y in 0..200 {
        for x in 0..200 {
            let (a, b) = (ours.get(x, y).unwrap(), mesa.get(x, y).unwrap());
            let d =
                a.r.abs_diff(b.r)
                    .max(a.g.abs_diff(b.g))
                    .max(a.b.abs_diff(b.b));
            worst = worst.max(d);
            bad += usize::from(d > max_diff);
        }
    }
    eprintln!("gouraud_triangle: worst {worst}, {bad} pixels beyond {max_diff}");
    assert!(bad <= max_bad, "{bad} pixels differ by more than {max_diff} from Mesa's (at most {max_bad}); worst {worst}");
}
