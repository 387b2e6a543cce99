//! Plates of the ray tracer (issue 14): Whitted's scene, the recursion depth step by step, one
//! pixel's ray tree, and a bounding-volume hierarchy over a mesh.

use super::label;
use super::{rows_of, side_by_side, BACKDROP, BLUE, GREEN, GREY, INK, ORANGE};
use crate::canvas::Canvas;
use crate::color::Rgba8;
use crate::error::Result;
use crate::figure::Plot;
use crate::math::{vec2, vec3, Vec2, Vec3};
use crate::scene::camera::{Camera, Projection, View};
use crate::scene::examples;
use crate::trace::{self, tree, Options, RayKind, Tracer};
use crate::transform::d2::Rect;
use crate::visible::NO_PROGRESS;

/// Whitted's scene as the tracer renders it.
pub(super) fn whitted() -> Result<Canvas> {
    let scene = examples::whitted();
    Ok(trace::render(&scene, 480, 360, &Options::default(), NO_PROGRESS)?.image)
}

/// The scene at depths 1 to 5, side by side.
pub(super) fn depths() -> Result<Canvas> {
    let mut scene = examples::whitted();
    let panels = (1..=5)
        .map(|d| {
            scene.render.max_depth = d;
            let r = trace::render(&scene, 192, 144, &Options::default(), NO_PROGRESS)?;
            label::labelled(&r.image, &format!("DEPTH {d}"), INK)
        })
        .collect::<Result<Vec<_>>>()?;
    rows_of(vec![panels], 6)
}

/// A plot over a `w × h` picture, addressed in its pixels from the top-left corner.
fn over(picture: &Canvas) -> Result<Plot> {
    let (w, h) = (picture.width(), picture.height());
    let world = Rect::new(0.0, 0.0, f64::from(w), f64::from(h))?;
    let mut plot = Plot::new(world, w, h, 0, BACKDROP)?;
    plot.canvas_mut().blit(picture, 0, 0);
    Ok(plot)
}

/// The segment a–b as `view` sees it, in plot coordinates (y up), cut where it passes behind
/// the eye.
fn project(view: &View, a: Vec3, b: Vec3) -> Option<(Vec2, Vec2)> {
    let (mut ea, mut eb) = (view.to_eye(a), view.to_eye(b));
    const NEAR: f64 = 1e-3;
    if ea.z < NEAR && eb.z < NEAR {
        return None;
    }
    if ea.z < NEAR {
        ea = ea + (eb - ea) * ((NEAR - ea.z) / (eb.z - ea.z));
    } else if eb.z < NEAR {
        eb = eb + (ea - eb) * ((NEAR - eb.z) / (ea.z - eb.z));
    }
    let h = f64::from(view.height);
    let p = |e: Vec3| {
        let (x, y) = view.to_pixel(e);
        vec2(x, h - y)
    };
    Some((p(ea), p(eb)))
}

fn kind_color(kind: RayKind) -> Rgba8 {
    match kind {
        RayKind::Camera => Rgba8::WHITE,
        RayKind::Reflected => BLUE,
        RayKind::Refracted => GREEN,
        RayKind::TotalInternal => Rgba8::rgb(0, 190, 210),
        RayKind::Shadow => Rgba8::rgb(250, 220, 40),
    }
}

fn kind_letter(kind: RayKind) -> &'static str {
    match kind {
        RayKind::Camera => "E",
        RayKind::Reflected => "R",
        RayKind::Refracted => "T",
        RayKind::TotalInternal => "R",
        RayKind::Shadow => "S",
    }
}

/// One pixel's rays drawn into the scene seen from the side, and the same rays as a tree.
pub(super) fn ray_tree() -> Result<Canvas> {
    let scene = examples::whitted();
    let tracer = Tracer::new(&scene);
    // The pixel: on the glass ball, where the camera ray is reflected and refracted.
    let (w0, h0) = (800, 600);
    let (i, j) = (560, 380);
    let (_, rays) = tree::ray_tree(&tracer, &scene.camera.view(w0, h0), i, j);
    // The overview: from above and to the side, the eye in view.
    let mut side = scene.clone();
    side.camera = Camera {
        eye: vec3(6.5, 4.5, 6.0),
        look_at: vec3(0.3, 0.8, 2.2),
        up: vec3(0.0, 1.0, 0.0),
        projection: Projection::Perspective { vfov_deg: 55.0 },
    };
    let (w, h) = (400u32, 300u32);
    let mut picture = trace::render(&side, w, h, &Options::default(), NO_PROGRESS)?.image;
    // Dim the picture so the rays stand out.
    for p in picture.pixels_mut() {
        let dim = |c: u8| (u16::from(c) * 3 / 5 + 40) as u8;
        *p = Rgba8::rgb(dim(p.r), dim(p.g), dim(p.b));
    }
    let view = side.camera.view(w, h);
    let mut plot = over(&picture)?;
    for s in &rays.shadows {
        let to = scene.lights[s.light].position;
        if let Some((a, b)) = project(&view, s.from, to) {
            if s.transmitted > 0.0 {
                plot.line(a, b, kind_color(RayKind::Shadow));
            } else {
                plot.dashed(a, b, 6.0, Rgba8::rgb(200, 60, 50));
            }
        }
    }
    for r in &rays.rays {
        let end = r.end.unwrap_or(r.ray.at(4.0));
        if let Some((a, b)) = project(&view, r.ray.origin, end) {
            plot.thick_line(a, b, 2.0, kind_color(r.kind));
        }
        if let Some(e) = r.end {
            if let Some((_, b)) = project(&view, e, e) {
                plot.dot(b, 2, INK);
            }
        }
    }
    if let Some((a, _)) = project(&view, scene.camera.eye, scene.camera.eye) {
        plot.dot(a, 4, Rgba8::WHITE);
    }
    let scene_panel = label::labelled(&plot.into_canvas(), "RAYS OF ONE PIXEL", INK)?;

    // The tree: a row per level, children under their parent.
    let levels = rays.rays.iter().map(|r| r.level).max().unwrap_or(1) as usize + 1;
    let n = rays.rays.len();
    // Leaves spread evenly; a parent centred over its children (shadow rays hang below).
    let mut x = vec![0.0f64; n];
    let mut next = 0.0;
    let children =
        |k: usize| -> Vec<usize> { (0..n).filter(|&c| rays.rays[c].parent == Some(k)).collect() };
    fn place(k: usize, x: &mut [f64], next: &mut f64, children: &dyn Fn(usize) -> Vec<usize>) {
        let kids = children(k);
        if kids.is_empty() {
            x[k] = *next;
            *next += 1.0;
            return;
        }
        for &c in &kids {
            place(c, x, next, children);
        }
        x[k] = (x[kids[0]] + x[kids[kids.len() - 1]]) / 2.0;
    }
    if n > 0 {
        place(0, &mut x, &mut next, &children);
    }
    let width = next.max(1.0);
    let world = Rect::new(-0.8, -(levels as f64) - 0.2, width - 0.2, 0.6)?;
    let mut g = Plot::new(world, 300, h, 22, BACKDROP)?;
    let at = |k: usize| vec2(x[k], -(f64::from(rays.rays[k].level) - 1.0));
    let mut marks = Vec::new();
    for (k, r) in rays.rays.iter().enumerate() {
        if let Some(p) = r.parent {
            g.thick_line(at(p), at(k), 2.0, GREY);
        }
        // The node's shadow rays: short stubs below it.
        let s: Vec<_> = rays.shadows.iter().filter(|s| s.parent == k).collect();
        for (m, sh) in s.iter().enumerate() {
            let off = (m as f64 - (s.len() as f64 - 1.0) / 2.0) * 0.3;
            let end = at(k) + vec2(off, -0.45);
            if sh.transmitted > 0.0 {
                g.line(at(k), end, Rgba8::rgb(200, 170, 0));
            } else {
                g.dashed(at(k), end, 4.0, Rgba8::rgb(200, 60, 50));
            }
        }
        let color = match r.kind {
            RayKind::Camera => INK,
            kind => kind_color(kind),
        };
        g.dot(at(k), 9, color);
        marks.push((g.to_screen(at(k)), kind_letter(r.kind)));
    }
    let mut diagram = g.into_canvas();
    for (p, text) in marks {
        label::draw(
            &mut diagram,
            text,
            p.x as i32 - 2,
            p.y as i32 - 3,
            1,
            Rgba8::WHITE,
        );
    }
    let tree_panel = label::labelled(&diagram, "RAY TREE", INK)?;
    side_by_side(&[scene_panel, tree_panel], 8)
}

/// A mesh with the boxes of its hierarchy, three levels in colour and the leaves in grey.
pub(super) fn bvh_boxes() -> Result<Canvas> {
    let mut scene = examples::terrain(1200);
    scene.camera = Camera {
        eye: vec3(-4.0, 30.0, 24.0),
        look_at: vec3(0.0, -1.0, 1.0),
        up: vec3(0.0, 1.0, 0.0),
        projection: Projection::Perspective { vfov_deg: 50.0 },
    };
    let (w, h) = (480u32, 320u32);
    let r = trace::render(&scene, w, h, &Options::default(), NO_PROGRESS)?;
    let tracer = Tracer::new(&scene);
    let view = scene.camera.view(w, h);
    let mut panels = Vec::new();
    // The first panel: levels 1 to 3 in colour; the second: the leaves.
    for (name, leaves) in [("LEVELS 1 TO 3", false), ("LEAVES", true)] {
        let mut plot = over(&r.image)?;
        for (b, depth, leaf) in tracer.accel().boxes() {
            let color = match (leaves, leaf, depth) {
                (true, true, _) => Rgba8::rgb(60, 60, 70),
                (false, _, 1..=3) => [ORANGE, BLUE, Rgba8::rgb(200, 40, 160)][depth - 1],
                _ => continue,
            };
            let corner = |k: usize| {
                vec3(
                    if k & 1 == 0 { b.lo.x } else { b.hi.x },
                    if k & 2 == 0 { b.lo.y } else { b.hi.y },
                    if k & 4 == 0 { b.lo.z } else { b.hi.z },
                )
            };
            for (p, q) in [
                (0, 1),
                (2, 3),
                (4, 5),
                (6, 7),
                (0, 2),
                (1, 3),
                (4, 6),
                (5, 7),
                (0, 4),
                (1, 5),
                (2, 6),
                (3, 7),
            ] {
                if let Some((a, c)) = project(&view, corner(p), corner(q)) {
                    if leaves {
                        plot.line(a, c, color);
                    } else {
                        plot.thick_line(a, c, 2.0, color);
                    }
                }
            }
        }
        panels.push(label::labelled(&plot.into_canvas(), name, INK)?);
    }
    side_by_side(&panels, 8)
}
