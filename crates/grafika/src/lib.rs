//! # grafika
//!
//! A software computer-graphics system: the algorithms of a classic computer-graphics course
//! (scan conversion, filling, thick and styled lines, clipping, transforms, projections, the
//! z-buffer pipeline with lighting and shading, fonts, colour models) as real, tested, fast
//! code, and an OpenGL 1.x + GLU + GLUT interface over them ([`gl`], [`glut`]); the visible
//! surface algorithms ([`visible`]), the ray tracer ([`trace`]), hidden lines ([`hidden`]) and
//! function plots ([`plot`]) over one scene model ([`scene`]), with the five shadow methods
//! ([`shadow`]); the interactive system — hierarchical structures ([`structure`]) and the
//! viewer over them ([`viewer`], `grafika view`).
//!
//! ```
//! use grafika::gl::{self, Context};
//!
//! let mut c = Context::new(64, 64)?;
//! c.clear_color(1.0, 1.0, 1.0, 1.0);
//! c.clear(gl::COLOR_BUFFER_BIT);
//! c.begin(gl::TRIANGLES);
//! c.color3(1.0, 0.0, 0.0);
//! c.vertex2(-0.5, -0.5);
//! c.vertex2(0.5, -0.5);
//! c.vertex2(0.0, 0.5);
//! c.end();
//! assert_eq!(c.picture().get(32, 32), Some(grafika::Rgba8::RED));
//! # Ok::<(), grafika::Error>(())
//! ```
//!
//! The modules mirror the course's chapters (`docs/ARCHITECTURE.md` in the repository maps
//! them). Scan-conversion algorithms never write pixels
//! themselves: they are iterators of [`Pixel`]s (or spans) that a [`canvas::Sink`] consumes, so
//! the same algorithm serves a canvas, a test, a trace and a magnified figure.
//!
//! Coordinates follow OpenGL: the origin is at the bottom-left and y grows upwards.

#![warn(missing_docs)]

// The examples, which `exercises` includes, name the crate as users do.
extern crate self as grafika;

pub mod canvas;
pub mod clip;
pub mod color;
pub mod drawing;
pub mod error;
pub mod eval;
pub mod exercises;
pub mod figure;
pub mod gl;
pub mod glut;
pub mod hidden;
pub mod light;
pub mod math;
pub mod nurbs;
pub mod pipeline;
pub mod pixels;
pub mod plot;
pub mod raster;
pub mod scene;
pub mod shadow;
pub mod showcase;
pub mod structure;
pub mod text;
pub mod texture;
pub mod tile;
pub mod trace;
pub mod transform;
pub mod view;
pub mod viewer;
pub mod visible;

pub use canvas::{Canvas, Pixel, Span};
pub use color::Rgba8;
pub use error::{Error, Result};
pub use gl::glu;

/// The README's Rust examples, compiled and run as doc tests.
#[cfg(doctest)]
#[doc = include_str!("../../../README.md")]
pub struct ReadmeDoctests;
