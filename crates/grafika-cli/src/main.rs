//! The `grafika` command. With no subcommand it renders the showcase into `./grafika-out/`.

mod area;
mod geometry;
mod pieces;
mod plot;
mod raster;
mod render;
mod serve;

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// grafika: a complete software computer-graphics system.
#[derive(Parser, Debug)]
#[command(name = "grafika", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Render every showcase plate as PNG with an index.html gallery (the default command).
    Showcase {
        /// The folder to write into.
        #[arg(long, default_value = "grafika-out")]
        out: PathBuf,
    },
    /// Run a scan-conversion algorithm and print its pixels, its trace or a magnified picture.
    Raster {
        #[command(subcommand)]
        primitive: raster::Primitive,
    },
    /// Clip a segment or a polygon to a window.
    Clip {
        #[command(subcommand)]
        what: geometry::ClipCommand,
    },
    /// Print a projection or viewing matrix (4 rows of 4 numbers, mathematical row order).
    Project {
        #[command(subcommand)]
        kind: geometry::ProjectKind,
    },
    /// Set a string in a font and write it as PNG.
    Text {
        /// The text ("\n" in it breaks the line).
        text: String,
        /// `default` (the embedded Go Regular), a .ttf/.otf path, a GLUT font (8x13, 9x15,
        /// times-10, times-24, helvetica-10, helvetica-12, helvetica-18, roman, mono-roman, or
        /// its GLUT_... name), or an XLFD pattern matching a GLUT bitmap font.
        #[arg(long, default_value = "default")]
        font: String,
        /// The size in points (bitmap fonts have one size).
        #[arg(long, default_value_t = 24.0)]
        size: f64,
        /// Dots per inch.
        #[arg(long, default_value_t = 96.0)]
        dpi: f64,
        /// Synthetic bold.
        #[arg(long)]
        bold: bool,
        /// Synthetic italic (a 12° slant).
        #[arg(long)]
        italic: bool,
        /// Underline each line.
        #[arg(long)]
        underline: bool,
        /// Extra space after every character, in points.
        #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
        letter_spacing: f64,
        /// Distance between baselines as a multiple of the font's line height.
        #[arg(long, default_value_t = 1.0)]
        line_spacing: f64,
        /// The PNG to write.
        #[arg(long)]
        png: PathBuf,
    },
    /// Render a scene file (grafika-scene/1, docs/scene-format.md) with a visible-surface
    /// algorithm, the ray tracer, or a hidden-line algorithm (a line drawing of its polyhedra).
    Render {
        /// The scene file.
        scene: PathBuf,
        /// z-buffer, depth-sort, bsp, warnock, scanline, ray-cast, ray-trace; or the hidden-line
        /// algorithms roberts, appel, haloed.
        #[arg(long, default_value = "z-buffer")]
        algorithm: String,
        /// The PNG to write.
        #[arg(long)]
        png: PathBuf,
        /// Hidden lines: the SVG to write too.
        #[arg(long)]
        svg: Option<PathBuf>,
        /// Hidden lines: how hidden parts are drawn — none, dashed, dotted or faint.
        #[arg(long, default_value = "none")]
        hidden: String,
        /// Haloed lines: the band each line masks on either side, in pixels.
        #[arg(long, default_value_t = 4.0, allow_negative_numbers = true)]
        halo: f64,
        /// Hidden lines: one-pixel midpoint lines instead of antialiased ones.
        #[arg(long)]
        aliased: bool,
        /// Visible surfaces: shadows by none, projected, scanline, two-pass, volumes or map
        /// (built so far: none, projected and map).
        #[arg(long)]
        shadows: Option<String>,
        /// Shadow maps: the side of each cube face in texels.
        #[arg(long, default_value_t = 1024)]
        map_size: u32,
        /// Shadow maps: percentage-closer filtering over 3 × 3 texels.
        #[arg(long)]
        pcf: bool,
        /// Width in pixels (default: the scene's).
        #[arg(long)]
        width: Option<u32>,
        /// Height in pixels (default: the scene's).
        #[arg(long)]
        height: Option<u32>,
        /// Print the algorithm's counters on stderr, one `name: value` per line.
        #[arg(long)]
        stats: bool,
        /// Rendering threads (default: GRAFIKA_THREADS, or every core).
        #[arg(long)]
        threads: Option<usize>,
        /// Only tile I of N (0 ≤ I < N): a PNG of that part of the picture with its placement,
        /// the picture's size and a checksum in its header; an existing valid tile is kept.
        #[arg(long, value_name = "I/N")]
        tile: Option<String>,
        /// Frames A to B (both included) of the scene's animation, each a still picture
        /// written to --png with its run of # replaced by the frame number (frame-####.png).
        #[arg(long, value_name = "A..B")]
        frames: Option<String>,
    },
    /// Assemble the tiles of `grafika render --tile` into the picture; when a tile is missing,
    /// corrupt or of another picture, say which and write nothing (exit status 1).
    Merge {
        /// The tile files, in any order (with --missing, some may not exist).
        #[arg(required = true)]
        tiles: Vec<PathBuf>,
        /// The picture to write.
        #[arg(long, required_unless_present = "missing")]
        png: Option<PathBuf>,
        /// The number of tiles there must be (else the first valid tile's count).
        #[arg(long)]
        count: Option<u32>,
        /// Write nothing: print the indices of the tiles that no valid file holds,
        /// comma-separated (for `sbatch --array`), or an empty line when all are there.
        #[arg(long, requires = "count")]
        missing: bool,
    },
    /// Serve the web explorer of the algorithms: one page and a JSON/PNG API over the library
    /// (GET /api/raster/line, circle, ellipse, polygon; /api/clip/line), on 127.0.0.1.
    Serve {
        /// The port (0: any free one; the first line printed says which).
        #[arg(long, default_value_t = 8080)]
        port: u16,
        /// The address to listen on.
        #[arg(long, default_value = "127.0.0.1")]
        host: String,
        /// Open the page in a browser (xdg-open).
        #[arg(long)]
        open: bool,
    },
    /// Open a scene in the interactive viewer: a window at the scene's image size (headless
    /// with GRAFIKA_OUTPUT=out.png: the last frame written there). Left drag orbits, middle or
    /// right drag pans, the wheel zooms, a click picks (its name and structure path printed);
    /// keys 1-7 z-buffer, depth-sort, bsp, warnock, scanline, ray-cast, ray-trace, 8-0 roberts,
    /// appel, haloed, F1-F6 shadows none, projected, scanline, two-pass, volumes, map; arrows
    /// and Page Up/Down move the picked object, s saves, p writes a screenshot, q or Esc exits.
    View {
        /// The scene file.
        scene: PathBuf,
        /// Scripted events, one a line: click X Y, drag X0 Y0 X1 Y1, pan X0 Y0 X1 Y1,
        /// wheel N, key NAME (window pixels from the top left).
        #[arg(long)]
        events: Option<PathBuf>,
        /// Where `s` saves the scene (default: the scene file itself).
        #[arg(long)]
        save: Option<PathBuf>,
    },
    /// Plot y = f(x, z) with the horizon-line algorithm (slides 295–305) as PNG and/or SVG.
    Plot {
        /// The function, an expression in x and z: numbers, + - * / ^, parentheses, unary minus,
        /// sin cos tan asin acos atan exp ln log sqrt abs floor min max, pi, e.
        expr: String,
        /// The x range.
        #[arg(long, num_args = 2, value_names = ["XMIN", "XMAX"], allow_negative_numbers = true, default_values_t = [-3.0, 3.0])]
        x: Vec<f64>,
        /// The z range.
        #[arg(long, num_args = 2, value_names = ["ZMIN", "ZMAX"], allow_negative_numbers = true, default_values_t = [-3.0, 3.0])]
        z: Vec<f64>,
        /// Samples along x (M) and along z (N).
        #[arg(long, num_args = 2, value_names = ["M", "N"], default_values_t = [41, 41])]
        grid: Vec<usize>,
        /// x (lines of constant z), z (lines of constant x), both (combined correctly), or
        /// overlay (the two pictures drawn over each other: slide 303's wrong way).
        #[arg(long, default_value = "both")]
        lines: String,
        /// Azimuth and elevation in degrees.
        #[arg(long, num_args = 2, value_names = ["AZIMUTH", "ELEVATION"], allow_negative_numbers = true, default_values_t = [30.0, 30.0])]
        view: Vec<f64>,
        /// The PNG to write.
        #[arg(long)]
        png: Option<PathBuf>,
        /// The SVG to write.
        #[arg(long)]
        svg: Option<PathBuf>,
        /// Width in pixels.
        #[arg(long, default_value_t = 800)]
        width: u32,
        /// Height in pixels.
        #[arg(long, default_value_t = 600)]
        height: u32,
        /// One-pixel midpoint lines instead of antialiased ones.
        #[arg(long)]
        aliased: bool,
    },
    /// Write one of the example scenes (whitted, sphere-field, terrain, boxes, shadows) as a
    /// scene file, with the OBJ file of each mesh beside it.
    Scene {
        /// whitted, sphere-field, terrain, boxes or shadows.
        name: String,
        /// The scene file to write.
        #[arg(long)]
        json: PathBuf,
        /// Its size: spheres of sphere-field (1024), triangles of terrain (1000000), solids of
        /// boxes (7).
        #[arg(long)]
        n: Option<usize>,
    },
    /// Convert a scene file to POV-Ray 3.7's scene language, one to one (render it with
    /// `povray +I OUT.pov -A +Q9 File_Gamma=1.0` to compare pictures).
    Povray {
        /// The scene file.
        scene: PathBuf,
        /// The .pov file to write.
        #[arg(long)]
        pov: PathBuf,
        /// Width in pixels the camera is set up for (default: the scene's).
        #[arg(long)]
        width: Option<u32>,
        /// Height in pixels (default: the scene's).
        #[arg(long)]
        height: Option<u32>,
    },
}

/// Where a line drawing goes: a PNG, an SVG, or both (at least one).
pub struct Output {
    /// The PNG to write.
    pub png: Option<PathBuf>,
    /// The SVG to write.
    pub svg: Option<PathBuf>,
    /// `I/N`: the PNG is tile I of N.
    pub tile: Option<String>,
    /// `A..B`: frames of the scene's animation.
    pub frames: Option<String>,
}

impl Output {
    /// Writes `drawing` where asked; says what was written.
    pub fn write(
        &self,
        drawing: &grafika::drawing::Drawing,
        pen: &grafika::drawing::Pen,
        what: &str,
        piece: Option<&pieces::Piece>,
    ) -> Result<(), String> {
        if let Some(png) = &self.png {
            let c = drawing.to_canvas(pen).map_err(|e| e.to_string())?;
            pieces::write_png(&c, png, piece, what)?;
        }
        if let Some(svg) = &self.svg {
            std::fs::write(svg, drawing.to_svg(pen))
                .map_err(|e| format!("{}: {e}", svg.display()))?;
            println!("wrote {} ({what})", svg.display());
        }
        Ok(())
    }

    /// An error unless at least one file is asked for.
    pub fn check(&self) -> Result<(), String> {
        if self.png.is_none() && self.svg.is_none() {
            return Err("nothing to write: give --png OUT.png and/or --svg OUT.svg".into());
        }
        Ok(())
    }
}

fn main() -> ExitCode {
    // Usage errors exit with 1 like every other error (help and --version with 0).
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let _ = e.print();
            return if e.use_stderr() {
                ExitCode::FAILURE
            } else {
                ExitCode::SUCCESS
            };
        }
    };
    let result = match cli.command {
        None => showcase(PathBuf::from("grafika-out")),
        Some(Command::Showcase { out }) => showcase(out),
        Some(Command::Raster { primitive }) => raster::run(primitive),
        Some(Command::Clip { what }) => geometry::run_clip(what),
        Some(Command::Project { kind }) => geometry::run_project(kind),
        Some(Command::Text {
            text,
            font,
            size,
            dpi,
            bold,
            italic,
            underline,
            letter_spacing,
            line_spacing,
            png,
        }) => {
            let style = grafika::text::render::Style {
                points: size,
                dpi,
                bold,
                italic,
                underline,
                letter_spacing,
                line_spacing,
                ..Default::default()
            };
            set_text(&text, &font, &style, &png)
        }
        Some(Command::Render {
            scene,
            algorithm,
            png,
            svg,
            hidden,
            halo,
            aliased,
            shadows,
            map_size,
            pcf,
            width,
            height,
            stats,
            threads,
            tile,
            frames,
        }) => match grafika::hidden::Algorithm::from_name(&algorithm) {
            Some(lines) => plot::hidden_lines(
                &scene,
                lines,
                (width, height),
                &hidden,
                halo,
                !aliased,
                stats,
                Output {
                    png: Some(png),
                    svg,
                    tile,
                    frames,
                },
            ),
            None => {
                let shadows = shadows.map(|name| {
                    (
                        name,
                        grafika::shadow::Options {
                            map_size,
                            pcf,
                            ..Default::default()
                        },
                    )
                });
                render::run(render::Render {
                    scene: &scene,
                    algorithm: &algorithm,
                    png: &png,
                    size: (width, height),
                    stats,
                    threads,
                    shadows,
                    tile: tile.as_deref(),
                    frames: frames.as_deref(),
                })
            }
        },
        Some(Command::Plot {
            expr,
            x,
            z,
            grid,
            lines,
            view,
            png,
            svg,
            width,
            height,
            aliased,
        }) => {
            let pen = grafika::drawing::Pen {
                antialias: !aliased,
                ..Default::default()
            };
            plot::run(
                &expr,
                [x[0], x[1], z[0], z[1]],
                (grid[0], grid[1]),
                &lines,
                (view[0], view[1]),
                (width, height),
                &pen,
                Output {
                    png,
                    svg,
                    tile: None,
                    frames: None,
                },
            )
        }
        Some(Command::Merge {
            tiles,
            png,
            count,
            missing,
        }) => pieces::merge(&tiles, png.as_deref(), count, missing),
        Some(Command::Scene { name, json, n }) => example_scene(&name, &json, n),
        Some(Command::Serve { port, host, open }) => serve::run(&host, port, open),
        Some(Command::View {
            scene,
            events,
            save,
        }) => view(&scene, events.as_deref(), save),
        Some(Command::Povray {
            scene,
            pov,
            width,
            height,
        }) => povray(&scene, &pov, width, height),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("grafika: error: {message}");
            ExitCode::FAILURE
        }
    }
}

fn set_text(
    text: &str,
    font: &str,
    style: &grafika::text::render::Style,
    png: &std::path::Path,
) -> Result<(), String> {
    use grafika::text::render::{render, Font};
    let font = Font::by_name(font).map_err(|e| e.to_string())?;
    let text = text.replace("\\n", "\n");
    let picture = render(&text, &font, style).map_err(|e| e.to_string())?;
    picture.write_png(png).map_err(|e| e.to_string())?;
    println!(
        "wrote {} ({} x {})",
        png.display(),
        picture.width(),
        picture.height()
    );
    Ok(())
}

fn view(
    scene: &std::path::Path,
    events: Option<&std::path::Path>,
    save: Option<PathBuf>,
) -> Result<(), String> {
    let viewer = grafika::viewer::Viewer::load(scene, save.unwrap_or_else(|| scene.into()))
        .map_err(|e| e.to_string())?;
    let events = match events {
        Some(path) => {
            let text =
                std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
            let (w, h) = viewer.size();
            grafika::viewer::parse_events(&text, &path.display().to_string(), w, h)
                .map_err(|e| e.to_string())?
        }
        None => Vec::new(),
    };
    grafika::viewer::run(viewer, events).map_err(|e| e.to_string())
}

fn example_scene(name: &str, json: &std::path::Path, n: Option<usize>) -> Result<(), String> {
    use grafika::scene::{examples, ObjectKind};
    let scene = examples::by_name(name, n).ok_or_else(|| {
        format!(
            "unknown scene \"{name}\" (one of: {})",
            examples::NAMES.join(", ")
        )
    })?;
    let write = |path: &std::path::Path, text: String| {
        std::fs::write(path, text).map_err(|e| format!("{}: {e}", path.display()))
    };
    let folder = json.parent().unwrap_or(std::path::Path::new(""));
    for o in &scene.objects {
        if let ObjectKind::Mesh { file, mesh, .. } = &o.kind {
            write(&folder.join(file), mesh.to_obj())?;
            println!("wrote {}", folder.join(file).display());
        }
    }
    write(json, scene.to_json())?;
    println!("wrote {} ({})", json.display(), scene.name);
    Ok(())
}

fn povray(
    scene: &std::path::Path,
    pov: &std::path::Path,
    width: Option<u32>,
    height: Option<u32>,
) -> Result<(), String> {
    let scene = grafika::scene::Scene::load(scene).map_err(|e| e.to_string())?;
    let (w, h) = (
        width.unwrap_or(scene.image.width),
        height.unwrap_or(scene.image.height),
    );
    let text = grafika::scene::povray::to_pov(&scene, w, h).map_err(|e| e.to_string())?;
    std::fs::write(pov, text).map_err(|e| format!("{}: {e}", pov.display()))?;
    println!("wrote {} ({w} x {h})", pov.display());
    Ok(())
}

fn showcase(out: PathBuf) -> Result<(), String> {
    let written = grafika::showcase::write_showcase(&out).map_err(|e| e.to_string())?;
    for path in &written {
        println!("wrote {}", path.display());
    }
    println!(
        "{} plates in {}; open {} to see them",
        written.len() - 1,
        out.display(),
        out.join("index.html").display()
    );
    Ok(())
}
