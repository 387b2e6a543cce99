//! The showcase: a registry of plates, each one picture of what grafika does, with the course
//! chapter it illustrates. [`write_showcase`] renders every plate into a folder as PNG files
//! with an `index.html` gallery; adding a plate to [`PLATES`] adds it to the command, the gallery
//! and the test that every plate renders.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

mod areas;
mod colour;
mod geometry;
mod hidden;
mod label;
mod lines;
mod shading;
mod shadows;
mod text;
mod trace;
mod visible;

use crate::canvas::{Canvas, PixelRect};
use crate::color::{Rgb, Rgba8};
use crate::error::{Error, Result};

/// One picture of the showcase.
#[derive(Clone, Copy, Debug)]
pub struct Plate {
    /// File name stem (`<name>.png`).
    pub name: &'static str,
    /// A short title.
    pub title: &'static str,
    /// What the picture shows.
    pub caption: &'static str,
    /// The course chapter and slides it illustrates.
    pub chapter: &'static str,
    /// Draws the plate.
    pub render: fn() -> Result<Canvas>,
}

/// Every plate, in the course's order.
pub const PLATES: &[Plate] = &[
    Plate {
        name: "lines-octants",
        title: "Lines in all eight octants",
        caption: "Sixteen lines from the centre into every octant, along the axes and the diagonals, \
                  magnified. Left: the midpoint (Bresenham) algorithm; right: the basic incremental \
                  algorithm (DDA). Orange pixels are where they differ: only where the ideal line \
                  passes exactly through a midpoint, which the midpoint algorithm resolves towards \
                  the start (E going right) and the DDA rounds up.",
        chapter: "Lines, slides 45–55",
        render: lines::lines_octants,
    },
    Plate {
        name: "line-density",
        title: "Pixel density depends on the slope",
        caption: "A fan of equally long lines, 0° to 90°, drawn by the midpoint algorithm and \
                  magnified 3×. Left: every pixel at full intensity — the diagonal has as many \
                  pixels as the horizontal line but is √2 times longer, so it looks fainter. \
                  Right: the remedy of slide 56, intensity scaled by the length each pixel covers.",
        chapter: "Lines, slide 56",
        render: lines::line_density,
    },
    Plate {
        name: "circle-midpoint",
        title: "Midpoint circle, R = 10",
        caption: "The midpoint circle with the ideal circle over it. Blue: the octant the algorithm \
                  computes (x from 0 while x ≤ y, choosing E or SE by the sign of h); grey: its seven \
                  mirror images.",
        chapter: "Circles, slides 63–69",
        render: lines::circle_midpoint,
    },
    Plate {
        name: "circle-algorithms",
        title: "Three ways to draw a circle, R = 9",
        caption: "Left to right: the explicit method y = √(R² − x²) for x from 0 to R, mirrored four \
                  ways; the polar method and the midpoint method, each on one octant mirrored eight \
                  ways. The explicit method is not uniform: where the circle is steep, y jumps by \
                  more than a pixel per column and leaves gaps.",
        chapter: "Circles, slides 61–69",
        render: lines::circle_algorithms,
    },
    Plate {
        name: "ellipse-midpoint",
        title: "Midpoint (Da Silva) ellipse, a = 15, b = 7",
        caption: "Blue: region 1, where x steps every time (E or SE); green: the catch-up along the \
                  row where region 1 hands over; orange: region 2, where y steps every time (SE or \
                  S). The ideal ellipse is drawn over the pixels.",
        chapter: "Ellipses, slides 72–77",
        render: lines::ellipse_midpoint,
    },
    Plate {
        name: "fill-polygons",
        title: "Polygon fill: parity and non-zero winding",
        caption: "A convex, a concave, a self-intersecting and a holed polygon, filled by scanline \
                  with an edge table and an active edge table. Top row: the parity (even-odd) rule; \
                  bottom row: the non-zero winding rule, under which the star's centre and the \
                  hole (wound the same way as the outside) are inside. Grid points on left and \
                  bottom edges are inside, on right and top edges outside.",
        chapter: "Filling, slides 80–105",
        render: areas::fill_polygons,
    },
    Plate {
        name: "fill-slivers",
        title: "Slivers",
        caption: "Thin triangles whose area holds few grid points: the span rules leave whole \
                  scanlines of them empty — the missing pixels of slide 96.",
        chapter: "Filling, slide 96",
        render: areas::fill_slivers,
    },
    Plate {
        name: "et-aet",
        title: "Edge table and active edge table",
        caption: "The example polygon of slides 102–106. On scanline 8 (green) the AÉT holds the \
                  edges crossing it at x = 2, 4.5, 8.5 and 13 (orange ticks): the parity rule pairs \
                  them into the spans [2, 5) and [9, 13) (blue) — 2 is a left end and inside, 4.5 \
                  rounds down, 8.5 rounds up, 13 is a right end and outside. \
                  `grafika raster polygon \"2,3 7,1 13,5 13,11 7,7 2,9\" --trace` prints the tables.",
        chapter: "Filling, slides 101–106",
        render: areas::et_aet,
    },
    Plate {
        name: "brick-house",
        title: "Rectangle writes with raster operations: the brick house",
        caption: "Slide 119's sequence: (a) mountains, (b) the house's lines, (c) the house filled, \
                  (d) (c) erased from (a) with and-not, (e) a brick pattern, (f) (e) and (c), or (b), \
                  (g) (f) or-ed into (d).",
        chapter: "Pattern fill, slides 117–119",
        render: areas::brick_house,
    },
    Plate {
        name: "thick-lines",
        title: "Four ways to draw a 5-pixel line",
        caption: "Left to right: pixel replication, the moving square pen, the moving circular pen \
                  and area fill, each at 0°, 22.5°, 45°, 67.5° and 90°. Replication thins out and \
                  the square pen thickens on diagonals; the circular pen and area fill keep the \
                  width at every slope.",
        chapter: "Thick primitives, slides 125–133",
        render: areas::thick_lines,
    },
    Plate {
        name: "stippled-pentagon",
        title: "The stippled pentagon",
        caption: "Slide 149's exercise: a pentagon drawn as one closed line loop with glLineStipple \
                  patterns (factor, pattern): (1, 0x0101), (1, 0x00FF), (1, 0x1C47), (2, 0x3F07), \
                  (3, 0xAAAA). The pattern runs on across the corners.",
        chapter: "Line style, slides 145–149",
        render: areas::stippled_pentagon,
    },
    Plate {
        name: "antialiased-lines",
        title: "Aliased and antialiased lines",
        caption: "A fan of lines, magnified 4×. Left: the midpoint algorithm, one intensity. Middle \
                  and right: width 1 and 2.5 with each pixel's intensity the exact area of it that \
                  the line covers.",
        chapter: "Antialiasing, slide 142",
        render: areas::antialiased_lines,
    },
    Plate {
        name: "cohen-sutherland",
        title: "Cohen–Sutherland line clipping",
        caption: "The window (blue) and the nine regions of slide 158; each region shows its code as \
                  four cells T B R L, filled where the bit is 1. Dashed: the input segments; red: \
                  what Cohen–Sutherland keeps — inside, cut once, cut twice, through a corner, \
                  trivially rejected (both codes share a bit) and rejected after a cut.",
        chapter: "Clipping, slides 158–163",
        render: geometry::cohen_sutherland_plate,
    },
    Plate {
        name: "cyrus-beck",
        title: "Cyrus–Beck against a convex window",
        caption: "The same segments clipped by the parametric algorithm against a hexagon: for each \
                  edge N·D < 0 marks a potentially entering and N·D > 0 a potentially leaving \
                  intersection; the segment runs from the last entering to the first leaving one \
                  (blue dots).",
        chapter: "Clipping, slides 164–169",
        render: geometry::cyrus_beck_plate,
    },
    Plate {
        name: "sutherland-hodgman",
        title: "Sutherland–Hodgman, one edge at a time",
        caption: "A concave polygon (left) clipped against the left, right, bottom and top edges of \
                  the window in turn (the thick blue edge); dashed: the polygon before the stage, \
                  red: after it.",
        chapter: "Clipping, slide 173",
        render: geometry::sutherland_hodgman_plate,
    },
    Plate {
        name: "projections",
        title: "One house, nine projections",
        caption: "Foley's house as a wireframe, each view labelled. Top row: one-, two- and \
                  three-point perspective (gluPerspective, the house turned 0°, 30° about y, and \
                  also 25° about x). Middle: orthographic front, top and side views. Bottom: \
                  isometric (from (1, 1, 1)), cavalier and cabinet (the z axis at 30°; full and \
                  half depth).",
        chapter: "Projections, slides 239–274",
        render: geometry::projections_plate,
    },
    Plate {
        name: "shading",
        title: "Flat, Gouraud and Phong shading",
        caption: "A sphere and a low-polygon torus lit by one light. Flat: one colour per polygon, \
                  where the eye sees Mach bands along the edges (slide 357). Gouraud: the lighting \
                  equation at the vertices, colours interpolated — the highlight smears. Phong: \
                  normals interpolated, the equation per pixel — the highlight stays round.",
        chapter: "Shading, slides 353–363",
        render: shading::shading_plate,
    },
    Plate {
        name: "lighting-components",
        title: "Ambient, diffuse, specular and their sum",
        caption: "Slide 353's four spheres: ambient light alone, Lambert's diffuse reflection, the \
                  specular highlight with shininess 20, and all three together (OpenGL's lighting \
                  equation, Phong shading).",
        chapter: "Lighting, slides 344–353",
        render: shading::components_plate,
    },
    Plate {
        name: "shininess",
        title: "Shininess 1, 10, 100 and 800",
        caption: "The specular exponent n from dull to sharp (slide 351: 1 ≤ n ≤ 1000).",
        chapter: "Lighting, slides 350–351",
        render: shading::shininess_plate,
    },
    Plate {
        name: "spot-attenuation",
        title: "A spotlight and an attenuated point light",
        caption: "Left: a spotlight 1.5 above a floor, cutoff 30°, exponent 8 — the cone's edge and \
                  its falloff. Right: a point light close to the floor with quadratic attenuation \
                  1/(0.2 + 2d²).",
        chapter: "Lighting, slides 347, 366–372",
        render: shading::spot_and_attenuation_plate,
    },
    Plate {
        name: "two-sided",
        title: "One- and two-sided lighting",
        caption: "An open half-cylinder: its inside faces the viewer on the right. One-sided, the \
                  inside is lit with the outside's normals and material; two-sided, back faces get \
                  the reversed normal and the back material (blue).",
        chapter: "Lighting, slides 374–376",
        render: shading::two_sided_plate,
    },
    Plate {
        name: "depth-buffer",
        title: "The image and its z-buffer",
        caption: "Two interlocked tori and a sphere: the depth buffer keeps, per pixel, the nearest \
                  depth so far (right, near light, far dark), which resolves the intersections \
                  (slide 323).",
        chapter: "Visible surfaces, slides 320–323",
        render: shading::depth_buffer_plate,
    },
    Plate {
        name: "hidden-roberts-appel",
        title: "Hidden lines by Roberts and by Appel",
        caption: "Boxes, pyramids and prisms (grafika scene boxes), hidden lines dashed. Left: \
                  Roberts' algorithm — edges between two back faces hidden at once, every other \
                  edge cut by every other convex solid, each hiding one interval of it. Right: \
                  Appel's quantitative invisibility — counted directly at one vertex per solid, \
                  then carried along the edges, changing where they pass behind contour lines. \
                  The two give the same pieces.",
        chapter: "Hidden lines, slides 281–285",
        render: hidden::roberts_appel,
    },
    Plate {
        name: "hidden-haloed",
        title: "Haloed lines",
        caption: "Slide 286's three pictures: (a) every edge; (b) haloed lines — each edge masks a \
                  5-pixel band around itself, so an edge passing behind it is interrupted near \
                  the crossing; (c) the visible edges only (Appel).",
        chapter: "Hidden lines, slides 286–287",
        render: hidden::haloed,
    },
    Plate {
        name: "plot-horizon",
        title: "y = sin 2x · sin 2z by the horizon-line algorithm",
        caption: "An 11 × 11 grid drawn front to back against the upper and lower silhouette, kept \
                  with all its break points. Top: lines of constant z, lines of constant x. Bottom \
                  left: the two pictures overlaid — z-lines show through where x-lines hide them \
                  (slide 303: this is wrong). Bottom right: each x-line followed by the z-line \
                  pieces between it and the previous one (slide 304).",
        chapter: "Plotting y = f(x, z), slides 295–305",
        render: hidden::horizon,
    },
    Plate {
        name: "shadow-methods",
        title: "One scene, five shadow methods and the ray tracer",
        caption: "scenes/shadows.json (grafika scene shadows): solids on a ground plane and a slab \
                  over two of them, one point light, visible surfaces by the z-buffer. Top: \
                  Blinn's projected shadows (on the ground plane only, so the slab's shadow on the \
                  solids is missing), Bouknight–Kelley scanline shadows, Atherton–Weiler–Greenberg's \
                  two passes. Bottom: Crow's shadow volumes, a 1024-texel cube shadow map, the ray \
                  tracer. Magenta: pixels where the method's shadow mask differs from the ray \
                  tracer's shadow rays; the count is in each title.",
        chapter: "Shadows, slides 380–397",
        render: shadows::methods,
    },
    Plate {
        name: "shadow-map-aliasing",
        title: "Shadow maps: resolution and bias",
        caption: "The same scene by shadow maps, magenta where they differ from the shadow rays. Top: \
                  64, 256 and 2048 texels a cube face — the shadow edges are staircases of texels \
                  seen from the light. Bottom, 1024 texels, unmarked, with the count of differing \
                  pixels: no bias at all — the ground, an open surface, shadows itself in stripes \
                  (acne); the default constant and slope-scaled bias; a bias of 3 % of the scene \
                  — the shadows come loose from the solids standing on the ground (peter \
                  panning).",
        chapter: "Shadows, slides 394–395",
        render: shadows::map_aliasing,
    },
    Plate {
        name: "shadow-volume-geometry",
        title: "Shadow volumes as geometry",
        caption: "The OpenGL shadow-volume exercise with its volumes drawn in translucent orange, \
                  edges outlined: each box's silhouette edges, seen from the light, extruded away \
                  from it. A point is in shadow where the ray from the eye has entered more volume \
                  faces than it has left — what the stencil buffer counts.",
        chapter: "Shadows, slides 396–397",
        render: shadows::volume_geometry,
    },
    Plate {
        name: "visible-six-algorithms",
        title: "One scene, six visible-surface algorithms",
        caption: "scenes/spheres.json — three spheres, an ellipsoid, a triangle leaning into the \
                  red sphere, a checkered floor — by the z-buffer over grafika's pipeline, depth \
                  sort, a BSP tree, Warnock's area subdivision, the scanline method and ray \
                  casting. Each decides which face is nearest at every pixel centre; one shading \
                  pass (the scene format's local model) colours them all, so the six agree \
                  wherever their decisions do: everywhere but a few silhouette pixels.",
        chapter: "Visible surfaces, slides 289–343 and 411–417",
        render: visible::six_algorithms,
    },
    Plate {
        name: "visible-depth-sort-cycle",
        title: "Depth sort through a cyclic overlap",
        caption: "Three bars, each lying over the next at one corner: no order of the three paints \
                  them right. Newell's tests find that each may hide another; depth sort moves, \
                  marks and, where the order would go round the cycle or the planes cut the bars, \
                  splits a bar by another's plane. Right: the pieces outlined and numbered in the \
                  order they are painted, back to front.",
        chapter: "Visible surfaces, depth sort, slides 328–332",
        render: visible::depth_sort_cycle,
    },
    Plate {
        name: "visible-bsp-tree",
        title: "A BSP tree and the scene it orders",
        caption: "Left: three bars in a cycle, a square behind them and a triangle through the \
                  square, each lettered. Right: the BSP tree built from them in world coordinates — \
                  each node holds a polygon's plane and the pieces lying in it (lettered by their \
                  polygon; a letter appears again where its polygon was split), its front subtree \
                  joined in green, its back subtree in orange. Traversed from the eye — the far \
                  side, the node, the near side — it paints the polygons back to front from any \
                  eye point.",
        chapter: "Visible surfaces, BSP trees, slides 333–339",
        render: visible::bsp_tree,
    },
    Plate {
        name: "visible-scanline",
        title: "The scanline algorithm on one scanline",
        caption: "The scene of the BSP plate by the scanline method, with scanline 150 drawn across \
                  it and its active edges marked in orange: walking them left to right, each \
                  crossing flips its polygon's in/out flag. Below: the scanline's pixels, the \
                  crossings, and over each span the number of polygons in — depths are computed \
                  only where it is more than one.",
        chapter: "Visible surfaces, the scanline method",
        render: visible::scanline_active_edges,
    },
    Plate {
        name: "visible-warnock",
        title: "Warnock's area subdivision",
        caption: "The example scene by area subdivision, magnified 2×, with every area of 4 \
                  pixels across or more that an easy case decided outlined: grey, case 1, no polygon; green, case 2, one polygon inside; blue, case 3, one \
                  polygon surrounding the area; orange, case 4, a surrounding polygon in front of all the \
                  others. Areas still undecided are quartered down to single pixels (not outlined), \
                  so the work follows the picture's edges.",
        chapter: "Visible surfaces, area subdivision, slides 307–321",
        render: visible::warnock_subdivision,
    },
    Plate {
        name: "visible-time",
        title: "Time against polygon count",
        caption: "Each algorithm's time for its decisions (tessellation, culling, clipping and \
                  projection included, shading not) on random triangles at 320×240, the triangles \
                  smaller as they are more, so the depth complexity stays the same; log–log axes. \
                  Measured by benches/visible.rs (criterion) into benches/visible-polygons.csv; \
                  the table and what the course predicts are in benches/README.md.",
        chapter: "Visible surfaces, slides 289–343",
        render: visible::time_against_polygons,
    },
    Plate {
        name: "trace-whitted",
        title: "Whitted's scene, ray traced",
        caption: "scenes/whitted.json: a checkered floor, a mirror sphere and a glass sphere \
                  (ior 1.5) under two lights, traced with the scene format's model — local Phong \
                  term with shadow rays, a reflected ray where kr > 0, a refracted ray where \
                  kt > 0 (the mirror ray alone in total internal reflection), to depth 5. The \
                  glass ball's shadow lets kt² of the light through. POV-Ray 3.7 renders the \
                  same file (converted by grafika povray) within 1/255 at every pixel.",
        chapter: "Ray tracing, slides 398–410",
        render: trace::whitted,
    },
    Plate {
        name: "trace-depth",
        title: "Recursion depth 1 to 5",
        caption: "The same scene with max_depth 1 (camera rays only: local shading and shadows), \
                  2 (one bounce: the mirror shows the floor, the glass ball its first surface), \
                  and on to 5; a ray that would go deeper brings back black, which is what \
                  darkens the glass at low depths.",
        chapter: "Ray tracing, slides 400–402",
        render: trace::depths,
    },
    Plate {
        name: "trace-ray-tree",
        title: "The ray tree of one pixel",
        caption: "Left: the scene from the side with every ray behind one pixel on the glass \
                  ball — the camera ray (white) from the eye, reflected rays (blue), refracted \
                  rays (green), total internal reflections (cyan), shadow rays to the lights \
                  (yellow where light gets through, red dashes where an opaque surface blocks \
                  it). Right: the same rays as the tree of slide 401, a row per level — E the \
                  camera ray, R reflected, T refracted — with the shadow rays as stubs.",
        chapter: "Ray tracing, slide 401",
        render: trace::ray_tree,
    },
    Plate {
        name: "trace-bvh",
        title: "A bounding-volume hierarchy over a mesh",
        caption: "A 1,200-triangle height field with the boxes of the tracer's hierarchy (built \
                  with the surface-area heuristic over 16 bins): left, the first three levels \
                  below the root (orange, blue, magenta); right, every leaf's box. A ray tests \
                  only the triangles in the leaves whose boxes it passes through, nearest first.",
        chapter: "Ray tracing, acceleration, slides 413–417",
        render: trace::bvh_boxes,
    },
    Plate {
        name: "text-bitmap-fonts",
        title: "The GLUT bitmap fonts",
        caption: "GLUT_BITMAP_8_BY_13 and _9_BY_15 (misc-fixed), TIMES_ROMAN_10 and _24, HELVETICA_10, \
                  _12 and _18 (Adobe, 75 dpi): freeglut's glyph bit matrices, each drawn as glBitmap \
                  draws it, with the X logical font name each comes from.",
        chapter: "Characters, slides 425–427",
        render: text::bitmap_fonts,
    },
    Plate {
        name: "text-stroke-fonts",
        title: "Stroke fonts turned and scaled",
        caption: "GLUT_STROKE_ROMAN turned in 15° steps and GLUT_STROKE_MONO_ROMAN at four scales: \
                  the glyphs are line strips in font units, so the modelview matrix moves them like \
                  any geometry (antialiased lines).",
        chapter: "Characters, slide 436",
        render: text::stroke_fonts,
    },
    Plate {
        name: "text-outline-glyph",
        title: "An outline glyph, filled",
        caption: "'g' and '&' of the embedded Go Regular at 22 pixels, magnified: the flattened \
                  outline (black) over the pixels whose centres the non-zero winding rule puts \
                  inside, as grafika's edge-table fill lights them.",
        chapter: "Characters, slides 428–429",
        render: text::outline_glyph,
    },
    Plate {
        name: "text-attributes",
        title: "Font attributes",
        caption: "Size in points at 96 dpi (1 pt = 1/72 inch), then synthetic bold (the glyph struck \
                  again one stroke-weight to the right), italic (x sheared by y · tan 12°) and both, \
                  underline, letter spacing and line spacing.",
        chapter: "Characters, slides 423–424",
        render: text::attributes,
    },
    Plate {
        name: "text-xlfd",
        title: "An X logical font name, decoded",
        caption: "The fourteen fields of an XLFD name, as xfontsel shows them, the attributes they \
                  ask for, and the font itself.",
        chapter: "Characters, slides 430–433",
        render: text::xlfd,
    },
    Plate {
        name: "rgb-cube",
        title: "The RGB cube, unfolded",
        caption: "The six faces of the RGB colour cube: black at (0, 0, 0), white at (1, 1, 1); the \
                  centre row holds the faces B = 0, R = 1, B = 1, R = 0, with G = 1 above and G = 0 \
                  below.",
        chapter: "Colour models, slides 439–440",
        render: colour::rgb_cube,
    },
    Plate {
        name: "hsv-wheel",
        title: "HSV: hue and saturation",
        caption: "Hue is the angle (0° red, 120° green, 240° blue), saturation the distance from the \
                  centre, value 1. Below, value falls from 1 to 0 at full saturation.",
        chapter: "Colour models, slide 446",
        render: colour::hsv_wheel,
    },
    Plate {
        name: "cmyk-separations",
        title: "CMYK separations",
        caption: "An image (left) and its four printing plates: cyan, magenta, yellow and black, with \
                  K = min(C, M, Y) taken out of the other three, each shown as its ink on white.",
        chapter: "Colour models, slides 441–445",
        render: colour::cmyk_separations,
    },
];

/// Renders every plate into `dir` (created if missing) with an `index.html`; returns the files
/// written, the index last.
pub fn write_showcase(dir: &Path) -> Result<Vec<PathBuf>> {
    std::fs::create_dir_all(dir).map_err(|source| Error::Io {
        path: dir.to_path_buf(),
        source,
    })?;
    let mut written = Vec::new();
    let mut html = String::from(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>grafika showcase</title>\n\
         <style>body{font-family:sans-serif;max-width:60em;margin:2em auto;color:#223}\
         figure{margin:2em 0}img{max-width:100%;image-rendering:pixelated;border:1px solid #ccd}\
         .chapter{color:#667;font-size:90%}</style>\n</head>\n<body>\n<h1>grafika showcase</h1>\n",
    );
    let exercises = crate::exercises::EXERCISES.iter().map(|ex| {
        (
            format!("gl-{}", ex.name.replace('_', "-")),
            ex.title,
            ex.caption,
            format!("OpenGL exercise `{}`, slides {}", ex.name, ex.slides),
            // As its window shows it (opaque: the exercises' windows have no alpha channel).
            crate::exercises::render(ex),
        )
    });
    let plates = PLATES
        .iter()
        .map(|p| {
            (
                p.name.to_string(),
                p.title,
                p.caption,
                p.chapter.to_string(),
                (p.render)(),
            )
        })
        .chain(exercises);
    for (name, title, caption, chapter, canvas) in plates {
        let canvas = canvas?;
        let file = dir.join(format!("{name}.png"));
        canvas.write_png(&file)?;
        written.push(file);
        let _ = write!(
            html,
            "<figure id=\"{name}\">\n<h2>{title}</h2>\n<img src=\"{name}.png\" width=\"{w}\" height=\"{h}\" alt=\"{title}\">\n\
             <figcaption>{caption}<br><span class=\"chapter\">{chapter}</span></figcaption>\n</figure>\n",
            title = escape(title),
            caption = escape(caption),
            chapter = escape(&chapter),
            w = canvas.width(),
            h = canvas.height(),
        );
    }
    html.push_str("</body>\n</html>\n");
    let index = dir.join("index.html");
    std::fs::write(&index, html).map_err(|source| Error::Io {
        path: index.clone(),
        source,
    })?;
    written.push(index);
    Ok(written)
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

pub(super) const INK: Rgba8 = Rgba8::rgb(40, 40, 60);
pub(super) const BLUE: Rgba8 = Rgba8::rgb(40, 90, 200);
pub(super) const ORANGE: Rgba8 = Rgba8::rgb(235, 130, 20);
pub(super) const GREEN: Rgba8 = Rgba8::rgb(40, 160, 80);
pub(super) const GREY: Rgba8 = Rgba8::rgb(110, 110, 125);
pub(super) const IDEAL: Rgba8 = Rgba8::rgb(220, 30, 40);
pub(super) const BACKDROP: Rgba8 = Rgba8::rgb(255, 255, 255);

/// Panels side by side, bottoms aligned, `gap` pixels apart.
pub(super) fn side_by_side(panels: &[Canvas], gap: u32) -> Result<Canvas> {
    let w = panels.iter().map(Canvas::width).sum::<u32>()
        + gap * (panels.len() as u32).saturating_sub(1);
    let h = panels.iter().map(Canvas::height).max().unwrap_or(1);
    let mut out = Canvas::filled(w.max(1), h, BACKDROP)?;
    let mut x = 0;
    for p in panels {
        out.blit(p, x as i32, 0);
        x += p.width() + gap;
    }
    Ok(out)
}

/// Rows of panels, the first row on top, `gap` pixels apart.
pub(super) fn rows_of(rows: Vec<Vec<Canvas>>, gap: u32) -> Result<Canvas> {
    let rows = rows
        .iter()
        .map(|r| side_by_side(r, gap))
        .collect::<Result<Vec<_>>>()?;
    let w = rows.iter().map(Canvas::width).max().unwrap_or(1);
    let h =
        rows.iter().map(Canvas::height).sum::<u32>() + gap * (rows.len() as u32).saturating_sub(1);
    let mut out = Canvas::filled(w, h.max(1), BACKDROP)?;
    let mut y = h;
    for r in &rows {
        y -= r.height();
        out.blit(r, 0, y as i32);
        y = y.saturating_sub(gap);
    }
    Ok(out)
}

pub(super) fn centred(r: i32) -> PixelRect {
    PixelRect {
        x_min: -r,
        y_min: -r,
        x_max: r,
        y_max: r,
    }
}

pub(super) fn face(size: u32, color: impl Fn(f64, f64) -> Rgb) -> Result<Canvas> {
    let mut c = Canvas::new(size, size)?;
    let n = f64::from(size - 1);
    for y in 0..size {
        for x in 0..size {
            c.set(
                x as i32,
                y as i32,
                color(f64::from(x) / n, f64::from(y) / n).to_rgba8(),
            );
        }
    }
    Ok(c)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plate_names_are_unique_file_stems() {
        for (i, p) in PLATES.iter().enumerate() {
            assert!(p
                .name
                .chars()
                .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-'));
            assert!(PLATES[..i].iter().all(|q| q.name != p.name), "{}", p.name);
        }
    }
}
