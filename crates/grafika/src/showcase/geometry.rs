//! The plates of clipping and projection (slides 150–278).

use super::{rows_of, side_by_side};
use crate::canvas::Canvas;
use crate::clip::line::{cohen_sutherland, cyrus_beck, region_code, ConvexWindow};
use crate::clip::polygon::sutherland_hodgman;
use crate::clip::Window;
use crate::color::Rgba8;
use crate::error::Result;
use crate::figure::{bounds, Plot};
use crate::math::{vec2, vec3, Mat4, Vec2};
use crate::transform::d2::Rect;
use crate::transform::d3;
use crate::view::{gl, projection};

const WINDOW: Rgba8 = Rgba8::rgb(60, 110, 200);
const WINDOW_FILL: Rgba8 = Rgba8::rgb(232, 238, 250);
const INPUT: Rgba8 = Rgba8::rgb(150, 150, 160);
const RESULT: Rgba8 = Rgba8::rgb(210, 40, 40);
const INK: Rgba8 = Rgba8::rgb(40, 40, 60);

fn corners(w: &Window) -> [Vec2; 4] {
    [
        vec2(w.x_min, w.y_min),
        vec2(w.x_max, w.y_min),
        vec2(w.x_max, w.y_max),
        vec2(w.x_min, w.y_max),
    ]
}

/// Segments that show the cases: inside, crossing one edge, two edges, a corner, trivially
/// rejected, and outside though not trivially rejected.
fn segments() -> Vec<(Vec2, Vec2)> {
    vec![
        (vec2(3.0, 3.0), vec2(7.0, 5.0)),
        (vec2(-4.0, 6.0), vec2(5.0, 4.5)),
        (vec2(-3.0, -2.0), vec2(13.0, 9.0)),
        (vec2(8.0, 11.0), vec2(13.5, 4.0)),
        (vec2(-4.0, 9.5), vec2(-1.0, -3.0)),
        (vec2(9.0, -3.5), vec2(14.0, 2.0)),
        (vec2(2.0, 9.5), vec2(9.0, 11.5)),
        (vec2(-2.5, 4.0), vec2(3.0, 11.0)),
    ]
}

pub(super) fn cohen_sutherland_plate() -> Result<Canvas> {
    let w = Window::new(0.0, 0.0, 10.0, 8.0)?;
    let mut plot = Plot::new(
        Rect::new(-5.0, -4.0, 15.0, 12.0)?,
        600,
        480,
        10,
        Rgba8::WHITE,
    )?;
    plot.fill_polygon(&corners(&w), WINDOW_FILL);
    // The lines that bound the nine regions.
    for x in [w.x_min, w.x_max] {
        plot.dashed(vec2(x, -4.0), vec2(x, 12.0), 3.0, WINDOW);
    }
    for y in [w.y_min, w.y_max] {
        plot.dashed(vec2(-5.0, y), vec2(15.0, y), 3.0, WINDOW);
    }
    // Each region's code as four cells, T B R L from left to right, filled where the bit is 1.
    for (cx, cy) in [
        (-2.5, 10.0),
        (5.0, 10.0),
        (12.5, 10.0),
        (-2.5, 4.0),
        (5.0, 4.0),
        (12.5, 4.0),
        (-2.5, -2.0),
        (5.0, -2.0),
        (12.5, -2.0),
    ] {
        let code = region_code(vec2(cx, cy), &w);
        for bit in 0..4 {
            let x = cx - 1.2 + f64::from(bit) * 0.6;
            let cell = [
                vec2(x, cy + 0.9),
                vec2(x + 0.5, cy + 0.9),
                vec2(x + 0.5, cy + 1.4),
                vec2(x, cy + 1.4),
            ];
            if code & (8 >> bit) != 0 {
                plot.fill_polygon(&cell, INK);
            } else {
                plot.polyline(&cell, true, INK);
            }
        }
    }
    for (p, q) in segments() {
        plot.dashed(p, q, 4.0, INPUT);
        if let (Some((a, b)), _) = cohen_sutherland(p, q, &w) {
            plot.thick_line(a, b, 3.0, RESULT);
        }
        plot.dot(p, 3, INPUT);
        plot.dot(q, 3, INPUT);
    }
    plot.polyline(&corners(&w), true, WINDOW);
    Ok(plot.into_canvas())
}

pub(super) fn cyrus_beck_plate() -> Result<Canvas> {
    let hexagon: Vec<Vec2> = (0..6)
        .map(|k| {
            let t = std::f64::consts::TAU * f64::from(k) / 6.0 + 0.3;
            vec2(5.0 + 5.0 * t.cos(), 4.0 + 4.2 * t.sin())
        })
        .collect();
    let window = ConvexWindow::new(&hexagon)?;
    let mut plot = Plot::new(
        Rect::new(-5.0, -4.0, 15.0, 12.0)?,
        600,
        480,
        10,
        Rgba8::WHITE,
    )?;
    plot.fill_polygon(window.vertices(), WINDOW_FILL);
    plot.polyline(window.vertices(), true, WINDOW);
    for (p, q) in segments() {
        plot.dashed(p, q, 4.0, INPUT);
        if let (Some((a, b)), _) = cyrus_beck(p, q, &window) {
            plot.thick_line(a, b, 3.0, RESULT);
            plot.dot(a, 4, WINDOW);
            plot.dot(b, 4, WINDOW);
        }
    }
    Ok(plot.into_canvas())
}

pub(super) fn sutherland_hodgman_plate() -> Result<Canvas> {
    let w = Window::new(0.0, 0.0, 10.0, 8.0)?;
    let polygon = vec![
        vec2(-3.0, 2.0),
        vec2(4.0, -3.0),
        vec2(6.0, 3.0),
        vec2(12.0, -1.0),
        vec2(13.0, 7.0),
        vec2(7.0, 11.0),
        vec2(5.0, 6.0),
        vec2(1.0, 10.0),
    ];
    let (_, stages) = sutherland_hodgman(&polygon, &w);
    let world = bounds(&polygon, 0.5)?;
    let mut panels = Vec::new();
    let mut previous = polygon.clone();
    for (k, stage) in std::iter::once(&polygon)
        .chain(stages.iter().map(|(_, p)| p))
        .enumerate()
    {
        let mut plot = Plot::new(world, 240, 240, 8, Rgba8::WHITE)?;
        plot.fill_polygon(&corners(&w), WINDOW_FILL);
        // The edge this stage clipped against, thicker.
        let c = corners(&w);
        let edge = match k {
            1 => Some((c[3], c[0])),
            2 => Some((c[1], c[2])),
            3 => Some((c[0], c[1])),
            4 => Some((c[2], c[3])),
            _ => None,
        };
        for i in 0..previous.len() {
            plot.dashed(previous[i], previous[(i + 1) % previous.len()], 4.0, INPUT);
        }
        if !stage.is_empty() {
            plot.fill_polygon(stage, Rgba8::rgb(250, 210, 200));
            for i in 0..stage.len() {
                plot.thick_line(stage[i], stage[(i + 1) % stage.len()], 2.0, RESULT);
            }
        }
        // The window over the polygon, and the edge this stage clipped against, thicker.
        plot.polyline(&corners(&w), true, WINDOW);
        if let Some((a, b)) = edge {
            plot.thick_line(a, b, 3.0, WINDOW);
        }
        previous = stage.clone();
        let name = ["input", "left", "right", "bottom", "top"][k];
        panels.push(super::label::labelled(&plot.into_canvas(), name, INK)?);
    }
    side_by_side(&panels, 10)
}

fn wireframe(m: &Mat4) -> Result<Canvas> {
    let (vertices, edges) = projection::house();
    // Centre the house on the origin first.
    let to_centre = d3::translate(vec3(-8.0, -8.0, 12.0));
    let projected: Vec<Vec2> = vertices
        .iter()
        .map(|&p| {
            let q = (*m * to_centre).transform_point(p).unwrap_or_default();
            vec2(q.x, q.y)
        })
        .collect();
    let tight = bounds(&projected, 0.0)?;
    let pad = 0.06 * (tight.x_max - tight.x_min).max(tight.y_max - tight.y_min);
    let mut plot = Plot::new(bounds(&projected, pad)?, 220, 220, 12, Rgba8::WHITE)?;
    for (a, b) in edges {
        plot.thick_line(projected[a], projected[b], 1.6, INK);
    }
    Ok(plot.into_canvas())
}

pub(super) fn projections_plate() -> Result<Canvas> {
    let perspective = gl::perspective(50.0, 1.0, 1.0, 200.0)?;
    let n_point = |n| -> Result<Mat4> { Ok(perspective * projection::n_point_view(n, 48.0)?) };
    let phi = 30f64.to_radians();
    let views: [[(&str, Mat4); 3]; 3] = [
        [
            ("1-point", n_point(1)?),
            ("2-point", n_point(2)?),
            ("3-point", n_point(3)?),
        ],
        [
            ("front", projection::principal(projection::Principal::Front)),
            ("top", projection::principal(projection::Principal::Top)),
            ("side", projection::principal(projection::Principal::Side)),
        ],
        [
            ("isometric", projection::isometric(1.0, 1.0, 1.0)?),
            ("cavalier", projection::cavalier(phi)?),
            ("cabinet", projection::cabinet(phi)?),
        ],
    ];
    let mut rows = Vec::new();
    for row in views {
        let mut panels = Vec::new();
        for (name, m) in row {
            panels.push(super::label::labelled(&wireframe(&m)?, name, INK)?);
        }
        rows.push(panels);
    }
    rows_of(rows, 10)
}
