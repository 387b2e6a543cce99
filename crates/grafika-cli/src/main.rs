//! The `grafika` command. With no subcommand it renders the showcase into `./grafika-out/`.

mod area;
mod geometry;
mod raster;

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
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        None => showcase(PathBuf::from("grafika-out")),
        Some(Command::Showcase { out }) => showcase(out),
        Some(Command::Raster { primitive }) => raster::run(primitive),
        Some(Command::Clip { what }) => geometry::run_clip(what),
        Some(Command::Project { kind }) => geometry::run_project(kind),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("grafika: error: {message}");
            ExitCode::FAILURE
        }
    }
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
