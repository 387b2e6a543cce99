//! The `rust` target: random op-table calls on a fresh context per chunk.

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicU64, Ordering};

use grafika::gl::consts as gl;
use grafika::gl::ops::fuzz::Fuzz;
use grafika::gl::ops::Op;
use grafika::gl::Context;

use crate::{Failure, Target};

/// The GL context's calls.
pub struct Gl;

const SIZE: (u32, u32) = (64, 48);

fn ops(seed: u64, n: usize) -> Vec<Op> {
    let mut f = Fuzz::new(seed);
    (0..n).map(|_| f.op()).collect()
}

/// The depth and the largest depth of the current matrix stack.
fn stack_depth(c: &mut Context) -> (i32, i32) {
    let mode = c.get_integerv(gl::MATRIX_MODE)[0] as u32;
    let (depth, max) = match mode {
        gl::PROJECTION => (gl::PROJECTION_STACK_DEPTH, gl::MAX_PROJECTION_STACK_DEPTH),
        gl::TEXTURE => (gl::TEXTURE_STACK_DEPTH, gl::MAX_TEXTURE_STACK_DEPTH),
        _ => (gl::MODELVIEW_STACK_DEPTH, gl::MAX_MODELVIEW_STACK_DEPTH),
    };
    (c.get_integerv(depth)[0], c.get_integerv(max)[0])
}

/// The error the specification names for `op` in this state, where the fuzzer knows one.
fn expected(c: &mut Context, op: &Op) -> Option<u32> {
    Some(match op {
        Op::MatrixMode { mode } if ![gl::MODELVIEW, gl::PROJECTION, gl::TEXTURE].contains(mode) => {
            gl::INVALID_ENUM
        }
        Op::Viewport { width, height, .. } if *width < 0 || *height < 0 => gl::INVALID_VALUE,
        Op::LineWidth { width } if *width <= 0.0 => gl::INVALID_VALUE,
        Op::PointSize { size } if *size <= 0.0 => gl::INVALID_VALUE,
        Op::End {} => gl::INVALID_OPERATION,
        Op::PopMatrix {} => {
            let (depth, _) = stack_depth(c);
            if depth > 1 {
                return None;
            }
            gl::STACK_UNDERFLOW
        }
        Op::PushMatrix {} => {
            let (depth, max) = stack_depth(c);
            if depth < max {
                return None;
            }
            gl::STACK_OVERFLOW
        }
        _ => return None,
    })
}

/// Every cap a fuzzed sequence may have enabled.
fn caps() -> Vec<u32> {
    let mut caps = vec![
        gl::ALPHA_TEST,
        gl::AUTO_NORMAL,
        gl::BLEND,
        gl::COLOR_LOGIC_OP,
        gl::COLOR_MATERIAL,
        gl::CULL_FACE,
        gl::DEPTH_TEST,
        gl::DITHER,
        gl::FOG,
        gl::LIGHTING,
        gl::LINE_SMOOTH,
        gl::LINE_STIPPLE,
        gl::NORMALIZE,
        gl::POINT_SMOOTH,
        gl::POLYGON_OFFSET_FILL,
        gl::POLYGON_OFFSET_LINE,
        gl::POLYGON_OFFSET_POINT,
        gl::POLYGON_STIPPLE,
        gl::SCISSOR_TEST,
        gl::STENCIL_TEST,
        gl::TEXTURE_1D,
        gl::TEXTURE_2D,
        gl::TEXTURE_3D,
        gl::TEXTURE_CUBE_MAP,
        gl::TEXTURE_GEN_S,
        gl::TEXTURE_GEN_T,
        gl::TEXTURE_GEN_R,
        gl::TEXTURE_GEN_Q,
        gl::RESCALE_NORMAL,
    ];
    caps.extend((0..8).map(|k| gl::LIGHT0 + k));
    caps.extend((0..6).map(|k| gl::CLIP_PLANE0 + k));
    caps
}

/// Puts back the state a triangle's pixels depend on and draws it: the bytes read back.
fn known_picture(c: &mut Context) -> Option<Vec<u8>> {
    if c.inside_begin() {
        c.end();
    }
    if c.compiling().is_some() {
        c.end_list();
    }
    c.render_mode(gl::RENDER);
    for _ in 0..40 {
        c.pop_attrib();
        c.pop_client_attrib();
    }
    for unit in (0..4).rev() {
        c.active_texture(gl::TEXTURE0 + unit);
        for cap in caps() {
            c.disable(cap);
        }
    }
    for mode in [gl::TEXTURE, gl::PROJECTION, gl::MODELVIEW] {
        c.matrix_mode(mode);
        for _ in 0..40 {
            c.pop_matrix();
        }
        c.load_identity();
    }
    c.color_mask(true, true, true, true);
    c.depth_mask(true);
    c.stencil_mask(u32::MAX);
    c.polygon_mode(gl::FRONT_AND_BACK, gl::FILL);
    c.shade_model(gl::SMOOTH);
    c.viewport(0, 0, SIZE.0 as i32, SIZE.1 as i32);
    c.depth_range(0.0, 1.0);
    c.draw_buffer(gl::FRONT);
    c.read_buffer(gl::FRONT);
    for (p, v) in [
        (gl::PACK_ALIGNMENT, 4),
        (gl::PACK_ROW_LENGTH, 0),
        (gl::PACK_SKIP_ROWS, 0),
        (gl::PACK_SKIP_PIXELS, 0),
        (gl::PACK_SWAP_BYTES, 0),
        (gl::PACK_LSB_FIRST, 0),
    ] {
        c.pixel_store(p, v);
    }
    c.pixel_transfer(gl::MAP_COLOR, 0.0);
    for p in [
        gl::RED_SCALE,
        gl::GREEN_SCALE,
        gl::BLUE_SCALE,
        gl::ALPHA_SCALE,
    ] {
        c.pixel_transfer(p, 1.0);
    }
    for p in [gl::RED_BIAS, gl::GREEN_BIAS, gl::BLUE_BIAS, gl::ALPHA_BIAS] {
        c.pixel_transfer(p, 0.0);
    }
    c.clear_color(0.0, 0.0, 0.0, 0.0);
    c.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    c.begin(gl::TRIANGLES);
    c.color4(1.0, 0.5, 0.25, 1.0);
    c.vertex4(-0.8, -0.7, 0.0, 1.0);
    c.color4(0.0, 1.0, 0.5, 1.0);
    c.vertex4(0.9, -0.4, 0.0, 1.0);
    c.color4(0.2, 0.3, 1.0, 1.0);
    c.vertex4(-0.1, 0.85, 0.0, 1.0);
    c.end();
    let picture = c.read_pixels(
        0,
        0,
        SIZE.0 as i32,
        SIZE.1 as i32,
        gl::RGBA,
        gl::UNSIGNED_BYTE,
    );
    let _ = c.get_error();
    picture
}

impl Target for Gl {
    fn name(&self) -> &'static str {
        "rust"
    }

    fn calls(&self, seed: u64, n: usize) -> Vec<String> {
        ops(seed, n).iter().map(|op| format!("{op:?}")).collect()
    }

    fn run(&self, seed: u64, n: usize, keep: &[usize], progress: &AtomicU64) -> Option<Failure> {
        let ops = ops(seed, n);
        let mut c = Context::new(SIZE.0, SIZE.1).expect("a small context");
        // Inside glBegin/glEnd a refused call leaves GL_INVALID_OPERATION for after glEnd.
        let mut refused_in_begin = false;
        for &k in keep {
            let op = ops[k].clone();
            let inside = c.inside_begin();
            let compiling = c.compiling();
            let executed = compiling != Some(false);
            let want = if inside || !executed {
                None
            } else {
                expected(&mut c, &op)
            };
            if inside && executed && !op.info().in_begin() {
                refused_in_begin = true;
            }
            let name = op.info().name;
            let ran = catch_unwind(AssertUnwindSafe(|| c.call(op)));
            progress.fetch_add(1, Ordering::Relaxed);
            if ran.is_err() {
                return Some(Failure {
                    index: k,
                    what: format!("{name} panicked"),
                    panic: true,
                });
            }
            if c.inside_begin() {
                continue;
            }
            let e = c.get_error();
            let wrong = |why: String| {
                Some(Failure {
                    index: k,
                    what: format!("{name}: {why}"),
                    panic: false,
                })
            };
            if !gl::ERRORS.contains(&e) {
                return wrong(format!("glGetError gave {e:#x}, not one of GL's errors"));
            }
            if refused_in_begin && inside && e == gl::NO_ERROR {
                return wrong("a call glBegin/glEnd may not hold left no error".into());
            }
            refused_in_begin = false;
            if let Some(want) = want {
                if e != want {
                    return wrong(format!(
                        "glGetError gave {e:#x}, the specification says {want:#x}"
                    ));
                }
            }
        }
        // Every 8th chunk: the context still draws what a fresh one draws.
        if seed % 8 == 0 && keep.len() == n {
            let got = catch_unwind(AssertUnwindSafe(|| known_picture(&mut c)));
            let mut fresh = Context::new(SIZE.0, SIZE.1).expect("a small context");
            let want = known_picture(&mut fresh);
            match got {
                Err(_) => {
                    return Some(Failure {
                        index: n.saturating_sub(1),
                        what: "drawing the known picture panicked".into(),
                        panic: true,
                    })
                }
                Ok(got) if got != want => {
                    return Some(Failure {
                        index: n.saturating_sub(1),
                        what: "after the calls the known triangle is drawn differently from a fresh context".into(),
                        panic: false,
                    })
                }
                Ok(_) => {}
            }
        }
        None
    }
}
