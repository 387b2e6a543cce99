//! `grafika clip ...` and `grafika project ...`: clipping and projection matrices.

use std::path::PathBuf;

use clap::{Args, Subcommand, ValueEnum};
use grafika::clip::line::{self, Algorithm};
use grafika::clip::polygon::sutherland_hodgman;
use grafika::clip::Window;
use grafika::figure::{bounds, Plot};
use grafika::math::{vec2, vec3, Mat4, Vec2, Vec3};
use grafika::transform::d3;
use grafika::view::phigs::{perspective_to_parallel, Projection, ViewSpec};
use grafika::view::{gl, projection};
use grafika::Rgba8;

#[derive(Subcommand, Debug)]
pub enum ClipCommand {
    /// Clip the segment (X0, Y0)–(X1, Y1) to the window; prints `X0 Y0 X1 Y1` or `rejected`.
    #[command(allow_negative_numbers = true)]
    Line {
        x0: f64,
        y0: f64,
        x1: f64,
        y1: f64,
        /// The window: XMIN YMIN XMAX YMAX.
        #[arg(long, num_args = 4, value_names = ["XMIN", "YMIN", "XMAX", "YMAX"], allow_negative_numbers = true, required = true)]
        window: Vec<f64>,
        /// The clipping algorithm.
        #[arg(long, value_enum, default_value_t = LineClipper::CohenSutherland)]
        algorithm: LineClipper,
        /// Print the algorithm's steps (region codes, intersections) before the result.
        #[arg(long)]
        trace: bool,
        /// Draw the window, the input (dashed) and the result (solid) into FILE.
        #[arg(long, value_name = "FILE")]
        png: Option<PathBuf>,
    },
    /// Clip the polygon "X,Y X,Y ..." to the window (Sutherland–Hodgman); prints `X,Y X,Y ...`
    /// or `empty`.
    Polygon {
        #[arg(allow_hyphen_values = true)]
        vertices: String,
        /// The window: XMIN YMIN XMAX YMAX.
        #[arg(long, num_args = 4, value_names = ["XMIN", "YMIN", "XMAX", "YMAX"], allow_negative_numbers = true, required = true)]
        window: Vec<f64>,
        /// Print the polygon after each window edge first.
        #[arg(long)]
        trace: bool,
        /// Draw the window, the input (dashed) and the result (solid) into FILE.
        #[arg(long, value_name = "FILE")]
        png: Option<PathBuf>,
    },
}

#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum LineClipper {
    /// Region codes.
    CohenSutherland,
    /// Parametric, for the rectangle.
    LiangBarsky,
    /// Parametric, for convex windows.
    CyrusBeck,
    /// Solving the line–edge equations.
    Equations,
}

fn window(v: &[f64]) -> Result<Window, String> {
    Window::new(v[0], v[1], v[2], v[3]).map_err(|e| e.to_string())
}

fn parse_points(s: &str) -> Result<Vec<Vec2>, String> {
    s.split_whitespace()
        .map(|pair| {
            let (x, y) = crate::area::parse_vertex(pair)?;
            let p = vec2(x, y);
            p.is_finite()
                .then_some(p)
                .ok_or_else(|| format!("'{pair}' is not finite"))
        })
        .collect()
}

const WINDOW: Rgba8 = Rgba8::rgb(60, 110, 200);
const INPUT: Rgba8 = Rgba8::rgb(150, 150, 160);
const RESULT: Rgba8 = Rgba8::rgb(210, 40, 40);

fn picture(
    path: &PathBuf,
    w: &Window,
    input: &[Vec2],
    closed: bool,
    result: &[Vec2],
) -> Result<(), String> {
    clip_picture(w, input, closed, result)?
        .write_png(path)
        .map_err(|e| e.to_string())?;
    eprintln!("wrote {}", path.display());
    Ok(())
}

/// The clipping figure: the window, the input dashed, the result thick.
pub(crate) fn clip_picture(
    w: &Window,
    input: &[Vec2],
    closed: bool,
    result: &[Vec2],
) -> Result<grafika::Canvas, String> {
    let corners = [
        vec2(w.x_min, w.y_min),
        vec2(w.x_max, w.y_min),
        vec2(w.x_max, w.y_max),
        vec2(w.x_min, w.y_max),
    ];
    let mut all: Vec<Vec2> = corners.to_vec();
    all.extend(input.iter().filter(|p| p.x.abs() < 1e7 && p.y.abs() < 1e7));
    let world = bounds(&all, 1.0).map_err(|e| e.to_string())?;
    let mut plot = Plot::new(world, 512, 512, 16, Rgba8::WHITE).map_err(|e| e.to_string())?;
    plot.fill_polygon(&corners, Rgba8::rgb(232, 238, 250));
    plot.polyline(&corners, true, WINDOW);
    let n = input.len();
    let segments = if closed { n } else { n.saturating_sub(1) };
    for i in 0..segments {
        plot.dashed(input[i], input[(i + 1) % n], 5.0, INPUT);
    }
    let m = result.len();
    let segments = if closed { m } else { m.saturating_sub(1) };
    for i in 0..segments {
        plot.thick_line(result[i], result[(i + 1) % m], 3.0, RESULT);
    }
    Ok(plot.into_canvas())
}

pub fn run_clip(command: ClipCommand) -> Result<(), String> {
    match command {
        ClipCommand::Line {
            x0,
            y0,
            x1,
            y1,
            window: win,
            algorithm,
            trace,
            png,
        } => {
            let w = window(&win)?;
            let alg = match algorithm {
                LineClipper::CohenSutherland => Algorithm::CohenSutherland,
                LineClipper::LiangBarsky => Algorithm::LiangBarsky,
                LineClipper::CyrusBeck => Algorithm::CyrusBeck,
                LineClipper::Equations => Algorithm::Equations,
            };
            let (p0, p1) = (vec2(x0, y0), vec2(x1, y1));
            let (segment, steps) = line::clip(alg, p0, p1, &w);
            if trace {
                for s in &steps {
                    println!("{s}");
                }
            }
            match segment {
                Some((a, b)) => println!("{} {} {} {}", a.x, a.y, b.x, b.y),
                None => println!("rejected"),
            }
            if let Some(path) = png {
                let result: Vec<Vec2> = segment.map(|(a, b)| vec![a, b]).unwrap_or_default();
                picture(&path, &w, &[p0, p1], false, &result)?;
            }
            Ok(())
        }
        ClipCommand::Polygon {
            vertices,
            window: win,
            trace,
            png,
        } => {
            let w = window(&win)?;
            let polygon = parse_points(&vertices)?;
            let (clipped, stages) = sutherland_hodgman(&polygon, &w);
            let show = |pts: &[Vec2]| {
                if pts.is_empty() {
                    "empty".to_string()
                } else {
                    pts.iter()
                        .map(|p| format!("{},{}", p.x, p.y))
                        .collect::<Vec<_>>()
                        .join(" ")
                }
            };
            if trace {
                for (edge, pts) in &stages {
                    println!("after {edge}: {}", show(pts));
                }
            }
            println!("{}", show(&clipped));
            if let Some(path) = png {
                picture(&path, &w, &polygon, true, &clipped)?;
            }
            Ok(())
        }
    }
}

/// Three numbers as a vector.
fn v(a: &[f64]) -> Vec3 {
    vec3(a[0], a[1], a[2])
}

#[derive(Args, Debug)]
pub struct Bounds {
    #[arg(long, allow_negative_numbers = true)]
    left: f64,
    #[arg(long, allow_negative_numbers = true)]
    right: f64,
    #[arg(long, allow_negative_numbers = true)]
    bottom: f64,
    #[arg(long, allow_negative_numbers = true)]
    top: f64,
}

#[derive(Subcommand, Debug)]
pub enum ProjectKind {
    /// glOrtho.
    Ortho {
        #[command(flatten)]
        bounds: Bounds,
        #[arg(long, allow_negative_numbers = true)]
        near: f64,
        #[arg(long, allow_negative_numbers = true)]
        far: f64,
    },
    /// glFrustum.
    Frustum {
        #[command(flatten)]
        bounds: Bounds,
        #[arg(long)]
        near: f64,
        #[arg(long)]
        far: f64,
    },
    /// gluOrtho2D.
    Ortho2d {
        #[command(flatten)]
        bounds: Bounds,
    },
    /// gluPerspective.
    Perspective {
        /// Field of view in y, degrees.
        #[arg(long)]
        fovy: f64,
        #[arg(long)]
        aspect: f64,
        #[arg(long)]
        near: f64,
        #[arg(long)]
        far: f64,
    },
    /// gluLookAt.
    LookAt {
        #[arg(long, num_args = 3, allow_negative_numbers = true, required = true)]
        eye: Vec<f64>,
        #[arg(long, num_args = 3, allow_negative_numbers = true, required = true)]
        center: Vec<f64>,
        #[arg(long, num_args = 3, allow_negative_numbers = true, required = true)]
        up: Vec<f64>,
    },
    /// glRotate (degrees about an axis).
    Rotate {
        #[arg(long, allow_negative_numbers = true)]
        angle: f64,
        #[arg(long, num_args = 3, allow_negative_numbers = true, required = true)]
        axis: Vec<f64>,
    },
    /// The viewport and depth-range transform (NDC to window).
    Viewport {
        #[arg(long, num_args = 4, allow_negative_numbers = true, value_names = ["X", "Y", "W", "H"], required = true)]
        rect: Vec<f64>,
        #[arg(long, default_value_t = 0.0)]
        near: f64,
        #[arg(long, default_value_t = 1.0)]
        far: f64,
    },
    /// M_per: perspective onto z = d, centre at the origin (slide 266).
    PerspectiveD {
        #[arg(long, allow_negative_numbers = true)]
        d: f64,
    },
    /// M′_per: perspective onto z = 0, centre at z = −d (slide 268).
    PerspectiveZero {
        #[arg(long, allow_negative_numbers = true)]
        d: f64,
    },
    /// M_ort (slide 269).
    Orthographic,
    /// M_gen(z_p, Q, d) (slide 274); --q inf for parallel projection.
    General {
        #[arg(long, allow_negative_numbers = true)]
        zp: f64,
        #[arg(long, allow_negative_numbers = true)]
        q: f64,
        #[arg(long, num_args = 3, allow_negative_numbers = true, required = true)]
        dop: Vec<f64>,
    },
    /// The orthographic front view.
    Front,
    /// The orthographic top view.
    Top,
    /// The orthographic side view.
    Side,
    /// Axonometric: rotate about y, then about x (degrees), then project.
    Axonometric {
        #[arg(long, allow_negative_numbers = true)]
        about_y: f64,
        #[arg(long, allow_negative_numbers = true)]
        about_x: f64,
    },
    /// Isometric, seen from the octant (±1, ±1, ±1).
    Isometric {
        #[arg(long, num_args = 3, allow_negative_numbers = true, default_values_t = [1.0, 1.0, 1.0])]
        octant: Vec<f64>,
    },
    /// Cavalier oblique projection (45°), the z axis drawn at --phi degrees.
    Cavalier {
        #[arg(long, default_value_t = 45.0, allow_negative_numbers = true)]
        phi: f64,
    },
    /// Cabinet oblique projection (arctan 2 ≈ 63.4°), the z axis drawn at --phi degrees.
    Cabinet {
        #[arg(long, default_value_t = 45.0, allow_negative_numbers = true)]
        phi: f64,
    },
    /// The PHIGS normalizing transform N_par or N_per.
    Phigs {
        #[arg(long, num_args = 3, allow_negative_numbers = true, required = true)]
        vrp: Vec<f64>,
        #[arg(long, num_args = 3, allow_negative_numbers = true, required = true)]
        vpn: Vec<f64>,
        #[arg(long, num_args = 3, allow_negative_numbers = true, required = true)]
        vup: Vec<f64>,
        #[arg(long, num_args = 3, allow_negative_numbers = true, required = true)]
        prp: Vec<f64>,
        /// UMIN UMAX VMIN VMAX.
        #[arg(long, num_args = 4, allow_negative_numbers = true, required = true)]
        window: Vec<f64>,
        #[arg(long, allow_negative_numbers = true)]
        front: f64,
        #[arg(long, allow_negative_numbers = true)]
        back: f64,
        /// Perspective (else parallel).
        #[arg(long)]
        perspective: bool,
    },
    /// Slide 309: the perspective canonical volume onto the parallel one.
    CanonicalToParallel {
        #[arg(long, allow_negative_numbers = true)]
        z_min: f64,
    },
}

/// A projection's arguments without the program name: `["frustum", "--left", "-1", …]` (the
/// web explorer's query, read as the command line would be).
pub fn project_kind_from(args: &[String]) -> Result<ProjectKind, String> {
    #[derive(clap::Parser)]
    #[command(no_binary_name = true)]
    struct Arguments {
        #[command(subcommand)]
        kind: ProjectKind,
    }
    use clap::Parser;
    Arguments::try_parse_from(args)
        .map(|a| a.kind)
        .map_err(|e| {
            use clap::error::ErrorKind;
            if matches!(
                e.kind(),
                ErrorKind::DisplayHelp
                    | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
                    | ErrorKind::DisplayVersion
            ) {
                return "help is not a projection's argument".to_string();
            }
            if e.kind() == ErrorKind::InvalidSubcommand {
                let command = <ProjectKind as clap::Subcommand>::augment_subcommands(
                    clap::Command::new("project"),
                );
                let kinds: Vec<&str> = command.get_subcommands().map(|c| c.get_name()).collect();
                return format!(
                    "\"{}\" is not a projection: one of {}",
                    args[0],
                    kinds.join(", ")
                );
            }
            // clap's message without its "error: ", the usage and the help hint.
            let text = e.to_string();
            let lines: Vec<&str> = text
                .lines()
                .map(str::trim)
                .take_while(|l| !l.starts_with("Usage:"))
                .filter(|l| !l.is_empty())
                .collect();
            let message = lines.join(" ");
            message
                .strip_prefix("error: ")
                .unwrap_or(&message)
                .to_string()
        })
}

/// The matrix of a projection kind.
pub fn project_matrix(kind: ProjectKind) -> Result<Mat4, String> {
    let m: Result<Mat4, grafika::Error> = match kind {
        ProjectKind::Ortho {
            bounds: b,
            near,
            far,
        } => gl::ortho(b.left, b.right, b.bottom, b.top, near, far),
        ProjectKind::Frustum {
            bounds: b,
            near,
            far,
        } => gl::frustum(b.left, b.right, b.bottom, b.top, near, far),
        ProjectKind::Ortho2d { bounds: b } => gl::ortho_2d(b.left, b.right, b.bottom, b.top),
        ProjectKind::Perspective {
            fovy,
            aspect,
            near,
            far,
        } => gl::perspective(fovy, aspect, near, far),
        ProjectKind::LookAt { eye, center, up } => gl::look_at(v(&eye), v(&center), v(&up)),
        ProjectKind::Rotate { angle, axis } => d3::rotate_gl(angle, axis[0], axis[1], axis[2]),
        ProjectKind::Viewport { rect, near, far } => {
            gl::window_from_ndc(rect[0], rect[1], rect[2], rect[3], near, far)
        }
        ProjectKind::PerspectiveD { d } => projection::perspective_plane_d(d),
        ProjectKind::PerspectiveZero { d } => projection::perspective_plane_0(d),
        ProjectKind::Orthographic => Ok(projection::orthographic()),
        ProjectKind::General { zp, q, dop } => projection::general(zp, q, v(&dop)),
        ProjectKind::Front => Ok(projection::principal(projection::Principal::Front)),
        ProjectKind::Top => Ok(projection::principal(projection::Principal::Top)),
        ProjectKind::Side => Ok(projection::principal(projection::Principal::Side)),
        ProjectKind::Axonometric { about_y, about_x } => Ok(projection::axonometric(
            about_y.to_radians(),
            about_x.to_radians(),
        )),
        ProjectKind::Isometric { octant } => projection::isometric(octant[0], octant[1], octant[2]),
        ProjectKind::Cavalier { phi } => projection::cavalier(phi.to_radians()),
        ProjectKind::Cabinet { phi } => projection::cabinet(phi.to_radians()),
        ProjectKind::Phigs {
            vrp,
            vpn,
            vup,
            prp,
            window,
            front,
            back,
            perspective,
        } => ViewSpec {
            vrp: v(&vrp),
            vpn: v(&vpn),
            vup: v(&vup),
            prp: v(&prp),
            window: [window[0], window[1], window[2], window[3]],
            front,
            back,
            projection: if perspective {
                Projection::Perspective
            } else {
                Projection::Parallel
            },
        }
        .normalizing(),
        ProjectKind::CanonicalToParallel { z_min } => perspective_to_parallel(z_min),
    };
    m.map_err(|e| e.to_string())
}

pub fn run_project(kind: ProjectKind) -> Result<(), String> {
    let m = project_matrix(kind)?;
    for row in m.rows() {
        // −0 prints as 0.
        let cells: Vec<String> = row
            .iter()
            .map(|x| format!("{}", if *x == 0.0 { 0.0 } else { *x }))
            .collect();
        println!("{}", cells.join(" "));
    }
    Ok(())
}
