//! Plates of the characters chapter: the GLUT bitmap fonts, the stroke fonts turned and
//! scaled, an outline glyph magnified over its polygon, the attributes, an XLFD name decoded.

use crate::canvas::{Canvas, Pixel};
use crate::color::Rgba8;
use crate::error::Result;
use crate::figure::GridFigure;
use crate::gl::{consts as gl, Context};
use crate::text::outline::{fill_outline, OutlineFont};
use crate::text::render::{render, Font, Style};
use crate::text::{GlutBitmapFont, GlutStrokeFont, Xlfd};

/// Pictures stacked top to bottom on white, `gap` pixels apart.
fn stack(pictures: &[Canvas], gap: u32) -> Result<Canvas> {
    let w = pictures.iter().map(Canvas::width).max().unwrap_or(1);
    let h: u32 = pictures.iter().map(|p| p.height() + gap).sum::<u32>() + gap;
    let mut out = Canvas::filled(w + 2 * gap, h, Rgba8::WHITE)?;
    let mut top = h - gap;
    for p in pictures {
        top -= p.height();
        out.blit(p, gap as i32, top as i32);
        top -= gap;
    }
    Ok(out)
}

fn small() -> Style {
    Style {
        points: 11.0,
        color: Rgba8::rgb(90, 90, 110),
        ..Style::default()
    }
}

/// Every GLUT bitmap font: its name above a line in it.
pub(super) fn bitmap_fonts() -> Result<Canvas> {
    let label = Font::Outline(OutlineFont::default_font());
    let mut pictures = Vec::new();
    for f in GlutBitmapFont::ALL {
        let name = format!("{}  {}", f.glut_name(), f.font().name);
        pictures.push(render(&name, &label, &small())?);
        pictures.push(render(
            "The quick brown fox jumps over the lazy dog 0123456789 {}[]&@",
            &Font::Bitmap(f),
            &Style::default(),
        )?);
    }
    stack(&pictures, 2)
}

/// GLUT_STROKE_ROMAN and GLUT_STROKE_MONO_ROMAN through the modelview matrix: a fan of
/// rotations and a row of scales.
pub(super) fn stroke_fonts() -> Result<Canvas> {
    let mut c = Context::new(480, 300)?;
    c.clear_color(1.0, 1.0, 1.0, 1.0);
    c.clear(gl::COLOR_BUFFER_BIT);
    c.matrix_mode(gl::PROJECTION);
    c.glu_ortho_2d(0.0, 480.0, 0.0, 300.0);
    c.matrix_mode(gl::MODELVIEW);
    c.enable(gl::LINE_SMOOTH);
    c.enable(gl::BLEND);
    c.blend_func(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA);
    for k in 0..7 {
        c.load_identity();
        c.translate(20.0, 20.0, 0.0);
        c.rotate(f64::from(k) * 15.0, 0.0, 0.0, 1.0);
        c.translate(40.0, 0.0, 0.0);
        c.scale(0.14, 0.14, 1.0);
        let t = k as f32 / 6.0;
        c.color3(0.8 * t, 0.2, 0.8 * (1.0 - t));
        c.glut_stroke_string(GlutStrokeFont::Roman, b"Roman, turned");
    }
    let mut x = 250.0;
    for (k, s) in [0.08, 0.12, 0.18, 0.26].into_iter().enumerate() {
        c.load_identity();
        c.translate(x, 40.0 + 50.0 * k as f64, 0.0);
        c.scale(s, s, 1.0);
        c.color3(0.1, 0.1, 0.1);
        c.glut_stroke_string(GlutStrokeFont::MonoRoman, b"Mono");
        x -= 10.0;
    }
    c.finish();
    let mut picture = c.framebuffer().color.clone();
    picture.make_opaque();
    Ok(picture)
}

/// A glyph of the default font at 22 pixels, magnified: the pixels its non-zero fill lights
/// (pixel centres inside) under the flattened outline.
pub(super) fn outline_glyph() -> Result<Canvas> {
    let font = OutlineFont::default_font();
    let mut pictures = Vec::new();
    for (c, color) in [
        ('g', Rgba8::rgb(40, 90, 200)),
        ('&', Rgba8::rgb(200, 70, 40)),
    ] {
        let g = font.glyph(c, 22.0, 0.05)?;
        let contours = g.translated(1.0, 6.0);
        let mut canvas = Canvas::new(20, 26)?;
        fill_outline(&mut canvas, &contours, Rgba8::WHITE, false)?;
        let lit: Vec<Pixel> = (0..26)
            .flat_map(|y| (0..20).map(move |x| Pixel { x, y }))
            .filter(|p| canvas.get(p.x, p.y) == Some(Rgba8::WHITE))
            .collect();
        // The grid puts pixel (x, y) at integer (x, y): its centre is (x + ½, y + ½).
        let curves: Vec<Vec<(f64, f64)>> = contours
            .iter()
            .map(|c| {
                let mut pts: Vec<(f64, f64)> = c.iter().map(|&(x, y)| (x - 0.5, y - 0.5)).collect();
                pts.push(pts[0]);
                pts
            })
            .collect();
        let bounds = crate::canvas::PixelRect {
            x_min: 0,
            y_min: 0,
            x_max: 19,
            y_max: 25,
        };
        let mut fig = GridFigure::new(bounds, 14)?;
        fig.light_all(lit, color);
        for c in curves {
            fig.curve(c, Rgba8::BLACK);
        }
        pictures.push(fig.render()?);
    }
    let w: u32 = pictures.iter().map(|p| p.width() + 8).sum();
    let h = pictures.iter().map(Canvas::height).max().unwrap_or(1);
    let mut out = Canvas::filled(w + 8, h + 16, Rgba8::WHITE)?;
    let mut x = 8;
    for p in &pictures {
        out.blit(p, x, 8);
        x += p.width() as i32 + 8;
    }
    Ok(out)
}

/// The attributes: sizes in points at 96 dpi, bold, italic, both.
pub(super) fn attributes() -> Result<Canvas> {
    let font = Font::Outline(OutlineFont::default_font());
    let mut pictures = Vec::new();
    for pt in [9.0, 12.0, 18.0, 27.0] {
        let style = Style {
            points: pt,
            ..Style::default()
        };
        pictures.push(render(&format!("{pt} pt: Grafika"), &font, &style)?);
    }
    for (bold, italic, name) in [
        (false, false, "regular"),
        (true, false, "bold"),
        (false, true, "italic (12° slant)"),
        (true, true, "bold italic"),
    ] {
        let style = Style {
            points: 20.0,
            bold,
            italic,
            ..Style::default()
        };
        pictures.push(render(&format!("Grafika, {name}"), &font, &style)?);
    }
    let style = |underline, letter_spacing, line_spacing| Style {
        points: 16.0,
        underline,
        letter_spacing,
        line_spacing,
        ..Style::default()
    };
    pictures.push(render(
        "underlined, descenders: gjpqy",
        &font,
        &style(true, 0.0, 1.0),
    )?);
    pictures.push(render(
        "letter spacing +3 pt",
        &font,
        &style(false, 3.0, 1.0),
    )?);
    pictures.push(render(
        "letter spacing −1 pt",
        &font,
        &style(false, -1.0, 1.0),
    )?);
    pictures.push(render(
        "line spacing 0.8\nline spacing 0.8",
        &font,
        &style(false, 0.0, 0.8),
    )?);
    pictures.push(render(
        "line spacing 1.6\nline spacing 1.6",
        &font,
        &style(false, 0.0, 1.6),
    )?);
    stack(&pictures, 2)
}

/// An X logical font name split into its fourteen fields, as xfontsel shows it (slide 430).
pub(super) fn xlfd() -> Result<Canvas> {
    let name = GlutBitmapFont::Helvetica18.font().name;
    let x = Xlfd::parse(name)?;
    let font = Font::Outline(OutlineFont::default_font());
    let mut pictures = vec![render(
        name,
        &font,
        &Style {
            points: 13.0,
            ..Style::default()
        },
    )?];
    for (field, value) in x.fields() {
        let value = if value.is_empty() {
            "(empty)".to_string()
        } else {
            value
        };
        pictures.push(render(&format!("{field}: {value}"), &font, &small())?);
    }
    let a = x.attributes();
    pictures.push(render(
        &format!(
            "→ {} {} pt{}{}",
            a.family.unwrap_or_default(),
            a.size_points.unwrap_or(0.0),
            if a.bold { ", bold" } else { "" },
            if a.italic { ", italic" } else { "" }
        ),
        &font,
        &Style {
            points: 13.0,
            ..Style::default()
        },
    )?);
    pictures.push(render(
        "The quick brown fox",
        &Font::Bitmap(GlutBitmapFont::Helvetica18),
        &Style::default(),
    )?);
    stack(&pictures, 2)
}
