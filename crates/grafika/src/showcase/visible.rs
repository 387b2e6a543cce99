//! Plates of the visible-surface algorithms (issue 13): one scene by all six, the depth sort's
//! painting order through a cyclic overlap, Warnock's subdivision, and the algorithms' time
//! against polygon count.

use super::label;
use super::{rows_of, side_by_side, BACKDROP, BLUE, GREEN, GREY, INK, ORANGE};
use crate::canvas::Canvas;
use crate::color::Rgba8;
use crate::error::Result;
use crate::figure::Plot;
use crate::math::{vec2, vec3, Vec3};
use crate::scene::Scene;
use crate::transform::d2::Rect;
use crate::visible::{self, screen, warnock, Algorithm, Stats};

/// The example scene of `scenes/spheres.json`.
fn spheres() -> Result<Scene> {
    Scene::from_json(
        include_str!("../../../../scenes/spheres.json"),
        std::path::Path::new("."),
    )
}

/// The six algorithms on one scene, each picture labelled with its name.
pub(super) fn six_algorithms() -> Result<Canvas> {
    let scene = spheres()?;
    let panels = Algorithm::ALL
        .iter()
        .map(|&a| {
            let r = visible::render(&scene, a, 256, 192)?;
            label::labelled(&r.image, &a.name().to_uppercase(), INK)
        })
        .collect::<Result<Vec<_>>>()?;
    let mut it = panels.into_iter();
    let rows = vec![
        it.by_ref().take(3).collect::<Vec<_>>(),
        it.take(3).collect::<Vec<_>>(),
    ];
    rows_of(rows, 8)
}

/// A scene of flat-coloured polygons with these colours.
fn flat(polygons: Vec<(Vec<Vec3>, Vec3)>) -> Scene {
    let colors: Vec<Vec3> = polygons.iter().map(|(_, c)| *c).collect();
    let polygons = polygons
        .into_iter()
        .enumerate()
        .map(|(k, (p, _))| (p, k))
        .collect();
    crate::scene::random::flat(polygons, &colors, 320, 240)
}

/// Three bars, each over the next at one corner, with their colours: a cycle no order of the
/// three paints.
fn bars() -> Vec<(Vec<Vec3>, Vec3)> {
    let corner = |k: usize| {
        let a = std::f64::consts::TAU * k as f64 / 3.0 + 0.3;
        vec3(1.8 * a.cos(), 1.8 * a.sin(), 0.0)
    };
    let colors = [
        vec3(0.9, 0.35, 0.2),
        vec3(0.25, 0.6, 0.9),
        vec3(0.4, 0.8, 0.35),
    ];
    (0..3)
        .map(|k| {
            let (a, b) = (corner(k), corner(k + 1));
            let u = (b - a) * (1.0 / (b - a).length());
            let n = vec3(-u.y, u.x, 0.0) * 0.3;
            let (s, e) = (a - u * 0.7, b + u * 0.7);
            let (s, e) = (s + vec3(0.0, 0.0, 0.5), e - vec3(0.0, 0.0, 0.5));
            (vec![s - n, e - n, e + n, s + n], colors[k])
        })
        .collect()
}

fn cyclic_bars() -> Scene {
    flat(bars())
}

/// Draws the outline of a screen polygon (pixel coordinates from the top) on `plot`.
fn outline(plot: &mut Plot, p: &screen::ScreenPolygon, height: f64, color: Rgba8) {
    let pts: Vec<_> = p.points.iter().map(|q| vec2(q.x, height - q.y)).collect();
    plot.polyline(&pts, true, color);
}

/// The cyclic bars as depth sort paints them: the pieces its splits made, outlined and
/// numbered in painting order.
pub(super) fn depth_sort_cycle() -> Result<Canvas> {
    let (w, h) = (320u32, 240u32);
    let scene = cyclic_bars();
    let r = visible::render(&scene, Algorithm::DepthSort, w, h)?;
    let view = scene.camera.view(w, h);
    let facets = crate::scene::tessellate::facets(&scene.surfaces(), &view);
    let (polygons, _) = screen::project(&facets, &view, &mut Stats::default());
    let ordered = visible::depth_sort::order(polygons, &mut Stats::default());
    let world = Rect::new(0.0, 0.0, f64::from(w), f64::from(h))?;
    let mut plot = Plot::new(world, w, h, 0, BACKDROP)?;
    plot.canvas_mut().blit(&r.image, 0, 0);
    for (k, p) in ordered.iter().enumerate() {
        outline(&mut plot, p, f64::from(h), INK);
        let c =
            p.points.iter().fold(Vec3::default(), |s, &q| s + q) * (1.0 / p.points.len() as f64);
        let text = format!("{}", k + 1);
        let x = c.x as i32 - label::width(&text, 2) as i32 / 2;
        label::draw(
            plot.canvas_mut(),
            &text,
            x,
            (f64::from(h) - c.y) as i32 - 7,
            2,
            INK,
        );
    }
    let picture = plot.into_canvas();
    let plain = visible::render(&scene, Algorithm::RayCast, w, h)?;
    side_by_side(
        &[
            label::labelled(&plain.image, "THREE BARS IN A CYCLE", INK)?,
            label::labelled(&picture, "ORDER AFTER SPLITS", INK)?,
        ],
        12,
    )
}

/// Warnock's subdivision over the picture it makes: every decided area outlined, coloured by
/// the case that decided it.
pub(super) fn warnock_subdivision() -> Result<Canvas> {
    let (w, h) = (320u32, 240u32);
    let scene = spheres()?;
    let r = visible::render(&scene, Algorithm::Warnock, w, h)?;
    let view = scene.camera.view(w, h);
    let facets = crate::scene::tessellate::facets(&scene.surfaces(), &view);
    let (polygons, _) = screen::project(&facets, &view, &mut Stats::default());
    let mut picture = r.image.clone();
    for (area, case) in warnock::areas(&polygons, w, h) {
        let color = match case {
            warnock::Case::Empty => GREY,
            warnock::Case::OneInside => GREEN,
            warnock::Case::OneSurrounding => BLUE,
            warnock::Case::SurroundingInFront => ORANGE,
            warnock::Case::Pixel => continue,
        };
        // The smallest areas (the facets' scale inside the spheres) would hide the picture.
        if area.x_max - area.x_min < 3 {
            continue;
        }
        // Rows from the top to the canvas's rows from the bottom.
        let (top, bottom) = (h as i32 - 1 - area.y_min, h as i32 - 1 - area.y_max);
        for x in area.x_min..=area.x_max {
            picture.set(x, top, color);
            picture.set(x, bottom, color);
        }
        for y in bottom..=top {
            picture.set(area.x_min, y, color);
            picture.set(area.x_max, y, color);
        }
    }
    let magnified = picture.magnified(2)?;
    label::labelled(&magnified, "CASE 1 GREY - 2 GREEN - 3 BLUE - 4 ORANGE", INK)
}

/// The measured times of `benches/visible.rs` (benches/visible-polygons.csv: algorithm,
/// polygons, milliseconds), on log–log axes.
pub(super) fn time_against_polygons() -> Result<Canvas> {
    let data = include_str!("../../../../benches/visible-polygons.csv");
    let mut series: Vec<(String, Vec<(f64, f64)>)> = Vec::new();
    for line in data.lines().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        let (Some(a), Some(n), Some(ms)) = (f.first(), f.get(1), f.get(2)) else {
            continue;
        };
        let (Ok(n), Ok(ms)) = (n.trim().parse::<f64>(), ms.trim().parse::<f64>()) else {
            continue;
        };
        match series.iter_mut().find(|(name, _)| name == a) {
            Some((_, v)) => v.push((n.log10(), ms.log10())),
            None => series.push((a.to_string(), vec![(n.log10(), ms.log10())])),
        }
    }
    // x: log10 of the polygon count, 10^2..10^5; y: log10 of the milliseconds halved, so that
    // 10^-2..10^3 ms has about the picture's aspect ratio.
    let at = |x: f64, y: f64| vec2(x, 0.5 * y);
    let world = Rect::new(1.6, -1.3, 5.4, 1.8)?;
    let (w, h) = (640u32, 480u32);
    let mut plot = Plot::new(world, w, h, 40, BACKDROP)?;
    let faint = Rgba8::rgb(225, 225, 232);
    for d in 2..=5 {
        plot.line(at(f64::from(d), -2.4), at(f64::from(d), 3.4), faint);
    }
    for d in -2..=3 {
        plot.line(at(1.8, f64::from(d)), at(5.2, f64::from(d)), faint);
    }
    plot.line(at(1.8, -2.4), at(5.2, -2.4), INK);
    plot.line(at(1.8, -2.4), at(1.8, 3.4), INK);
    let colors = [
        BLUE,
        ORANGE,
        GREEN,
        Rgba8::rgb(180, 50, 160),
        Rgba8::rgb(200, 40, 40),
        GREY,
    ];
    let mut labels: Vec<(String, i32, i32, Rgba8)> = Vec::new();
    let mut names: Vec<(String, i32, i32, Rgba8)> = Vec::new();
    for (k, (name, points)) in series.iter().enumerate() {
        let color = colors[k % colors.len()];
        let pts: Vec<_> = points.iter().map(|&(x, y)| at(x, y)).collect();
        for pair in pts.windows(2) {
            plot.thick_line(pair[0], pair[1], 2.0, color);
        }
        for p in &pts {
            plot.dot(*p, 3, color);
        }
        // The name beside the last point.
        if let Some(&last) = pts.last() {
            let s = plot.to_screen(last);
            names.push((name.to_uppercase(), s.x as i32 + 8, s.y as i32 - 3, color));
        }
    }
    // Names at least 10 pixels apart, keeping their order.
    names.sort_by_key(|n| n.2);
    for k in 1..names.len() {
        if names[k].2 < names[k - 1].2 + 10 {
            names[k].2 = names[k - 1].2 + 10;
        }
    }
    labels.extend(names);
    for (d, text) in [(2, "100"), (3, "1000"), (4, "10000"), (5, "100000")] {
        let s = plot.to_screen(at(f64::from(d), -2.4));
        labels.push((
            text.to_string(),
            s.x as i32 - label::width(text, 1) as i32 / 2,
            s.y as i32 - 14,
            INK,
        ));
    }
    for (d, text) in [
        (-2, "0-01 MS"),
        (-1, "0-1 MS"),
        (0, "1 MS"),
        (1, "10 MS"),
        (2, "100 MS"),
        (3, "1000 MS"),
    ] {
        let s = plot.to_screen(at(1.8, f64::from(d)));
        labels.push((text.to_string(), s.x as i32 + 4, s.y as i32 + 3, INK));
    }
    let mut canvas = plot.into_canvas();
    for (text, x, y, color) in labels {
        label::draw(&mut canvas, &text, x, y, 1, color);
    }
    label::labelled(&canvas, "TIME AGAINST POLYGONS  320 X 240", INK)
}

/// Three bars in a cycle, a square behind them cut by one, and a triangle through the square.
fn bsp_scene() -> Scene {
    let mut polygons = bars();
    polygons.push((
        vec![
            vec3(-2.6, -2.0, -1.2),
            vec3(2.6, -2.0, -0.2),
            vec3(2.6, 2.0, -0.2),
            vec3(-2.6, 2.0, -1.2),
        ],
        vec3(0.75, 0.75, 0.8),
    ));
    polygons.push((
        vec![
            vec3(-2.2, -1.6, -2.0),
            vec3(-0.4, -1.9, 0.6),
            vec3(-1.0, 0.2, 0.2),
        ],
        vec3(0.95, 0.8, 0.3),
    ));
    flat(polygons)
}

/// The letter of surface `k`.
fn letter(k: u32) -> String {
    char::from(b'A' + (k % 26) as u8).to_string()
}

/// A BSP tree beside the picture it paints: nodes lettered by the polygon whose plane (and
/// pieces) they hold, front children joined in green, back children in orange.
pub(super) fn bsp_tree() -> Result<Canvas> {
    let (w, h) = (320u32, 240u32);
    let scene = bsp_scene();
    let r = visible::render(&scene, Algorithm::Bsp, w, h)?;
    let view = scene.camera.view(w, h);
    let surfaces = scene.surfaces();
    let facets = crate::scene::tessellate::facets(&surfaces, &view);
    let (polygons, _) = screen::project(&facets, &view, &mut Stats::default());
    // The picture, each polygon lettered at its centre.
    let mut picture = r.image.clone();
    for p in &polygons {
        let c =
            p.points.iter().fold(Vec3::default(), |s, &q| s + q) * (1.0 / p.points.len() as f64);
        let text = letter(p.surface);
        label::draw(
            &mut picture,
            &text,
            c.x as i32 - 5,
            (f64::from(h) - c.y) as i32 - 7,
            2,
            INK,
        );
    }
    // The tree: x by in-order position, y by depth.
    let tree = visible::bsp::Bsp::build(facets);
    let n = tree.nodes();
    let (mut x_of, mut depth_of) = (vec![0usize; n], vec![0usize; n]);
    let mut next = 0;
    // In-order walk (front subtree, node, back subtree) with an explicit stack.
    let mut stack: Vec<(u32, usize, bool)> = vec![(0, 0, false)];
    while let Some((k, d, visited)) = stack.pop() {
        let info = tree.node(k as usize);
        if visited {
            x_of[k as usize] = next;
            depth_of[k as usize] = d;
            next += 1;
            continue;
        }
        if let Some(b) = info.back {
            stack.push((b, d + 1, false));
        }
        stack.push((k, d, true));
        if let Some(f) = info.front {
            stack.push((f, d + 1, false));
        }
    }
    let levels = depth_of.iter().max().map_or(1, |d| d + 1);
    let world = Rect::new(-0.5, -(levels as f64) + 0.5, n.max(1) as f64 - 0.5, 0.5)?;
    let mut plot = Plot::new(world, w + 40, h, 20, BACKDROP)?;
    let at = |k: usize| vec2(x_of[k] as f64, -(depth_of[k] as f64));
    for k in 0..n {
        let info = tree.node(k);
        for (child, color) in [(info.front, GREEN), (info.back, ORANGE)] {
            if let Some(c) = child {
                plot.thick_line(at(k), at(c as usize), 2.0, color);
            }
        }
    }
    let mut names = Vec::new();
    for k in 0..n {
        let info = tree.node(k);
        let mut s: Vec<u32> = info.surfaces.clone();
        s.sort_unstable();
        s.dedup();
        let text: String = s.iter().map(|&k| letter(k)).collect();
        plot.dot(at(k), 11, INK);
        names.push((plot.to_screen(at(k)), text));
    }
    let mut diagram = plot.into_canvas();
    for (p, text) in names {
        let tw = label::width(&text, 1) as i32;
        label::draw(
            &mut diagram,
            &text,
            p.x as i32 - tw / 2 + 1,
            p.y as i32 - 3,
            1,
            Rgba8::WHITE,
        );
    }
    side_by_side(
        &[
            label::labelled(&picture, "THE SCENE", INK)?,
            label::labelled(&diagram, "ITS BSP TREE", INK)?,
        ],
        12,
    )
}

/// One scanline of the scanline algorithm: the active edges where the scanline crosses the
/// polygons, and under the picture the row's spans with how many polygons are in each.
pub(super) fn scanline_active_edges() -> Result<Canvas> {
    let (w, h) = (320u32, 240u32);
    let scene = bsp_scene();
    let r = visible::render(&scene, Algorithm::Scanline, w, h)?;
    let view = scene.camera.view(w, h);
    let facets = crate::scene::tessellate::facets(&scene.surfaces(), &view);
    let (polygons, _) = screen::project(&facets, &view, &mut Stats::default());
    let row = 150u32;
    let edges = visible::scanline::active_edges(&polygons, h, row);
    let y = (h - 1 - row) as i32;
    let mut picture = r.image.clone();
    for x in 0..w as i32 {
        picture.set(x, y, GREY);
    }
    for &(x, _) in &edges {
        for dy in -4..=4 {
            picture.set(x.round() as i32, y + dy, ORANGE);
        }
    }
    // The strip: the row's pixels, tall, with the crossings and the count of polygons in.
    let strip_h = 40u32;
    let mut strip = Canvas::filled(w, strip_h, BACKDROP)?;
    for x in 0..w as i32 {
        let c = r.image.get(x, y).unwrap_or(BACKDROP);
        for yy in 16..strip_h as i32 {
            strip.set(x, yy, c);
        }
    }
    let mut inside: Vec<u32> = Vec::new();
    for (k, &(x, p)) in edges.iter().enumerate() {
        match inside.iter().position(|&q| q == p) {
            Some(at) => {
                inside.swap_remove(at);
            }
            None => inside.push(p),
        }
        for yy in 10..strip_h as i32 {
            strip.set(x.round() as i32, yy, ORANGE);
        }
        if let Some(&(next, _)) = edges.get(k + 1) {
            let mid = ((x + next) / 2.0) as i32;
            if next - x > 8.0 {
                label::draw(&mut strip, &inside.len().to_string(), mid - 3, 1, 1, INK);
            }
        }
    }
    let mut out = Canvas::filled(w, h + strip_h + 6, BACKDROP)?;
    out.blit(&picture, 0, (strip_h + 6) as i32);
    out.blit(&strip, 0, 0);
    label::labelled(
        &out,
        &format!("SCANLINE {row} - {} EDGES", edges.len()),
        INK,
    )
}
