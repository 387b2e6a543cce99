//! # grafika
//!
//! A complete software computer-graphics system: the algorithms of a classic computer-graphics
//! course (scan conversion, filling, clipping, transforms, projections, visible surfaces,
//! lighting, shadows, ray tracing, fonts, colour models) as real, tested, fast code.
//!
//! The modules mirror the course's chapters. Scan-conversion algorithms never write pixels
//! themselves: they are iterators of [`Pixel`]s (or spans) that a [`canvas::Sink`] consumes, so
//! the same algorithm serves a canvas, a test, a trace and a magnified figure.
//!
//! Coordinates follow OpenGL: the origin is at the bottom-left and y grows upwards.

#![warn(missing_docs)]

pub mod canvas;
pub mod clip;
pub mod color;
pub mod error;
pub mod exercises;
pub mod figure;
pub mod gl;
pub mod glut;
pub mod light;
pub mod math;
pub mod pipeline;
pub mod raster;
pub mod showcase;
pub mod text;
pub mod transform;
pub mod view;

pub use canvas::{Canvas, Pixel, Span};
pub use color::Rgba8;
pub use error::{Error, Result};
pub use gl::glu;
