//! The library's error type: every fallible operation says what was wrong with its input.

use std::path::PathBuf;

/// What went wrong.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A size, radius or semi-axis was negative where only non-negative values make sense.
    #[error("{what} must be non-negative, got {value}")]
    Negative {
        /// Which quantity.
        what: &'static str,
        /// The offending value.
        value: i64,
    },
    /// The primitive reaches outside the representable pixel coordinates or would overflow the
    /// algorithm's exact integer arithmetic.
    #[error("{what} is too large: {detail}")]
    TooLarge {
        /// Which quantity.
        what: &'static str,
        /// Why, with the limit.
        detail: String,
    },
    /// An argument is outside its documented domain (for example a zero-sized canvas).
    #[error("invalid {what}: {detail}")]
    Invalid {
        /// Which argument.
        what: &'static str,
        /// Why.
        detail: String,
    },
    /// Reading or writing a file failed.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// A scene file is malformed: `at` names the place (`objects[2] "floor": key "radius"`).
    #[error("{}{at}: {detail}", file.as_ref().map(|f| format!("{}: ", f.display())).unwrap_or_default())]
    Scene {
        /// The scene file, when read from one.
        file: Option<PathBuf>,
        /// The object and key.
        at: String,
        /// What is wrong.
        detail: String,
    },
    /// An expression (a function to plot) could not be read: `at` is the column (1 = its first
    /// character) where the problem is.
    #[error("expression, column {at}: {detail}")]
    Expression {
        /// The column, counted in characters from 1.
        at: usize,
        /// What is wrong there.
        detail: String,
    },
    /// A PNG could not be encoded or decoded.
    #[error("{path}: PNG error: {detail}")]
    Png {
        /// The file.
        path: PathBuf,
        /// The decoder's or encoder's message.
        detail: String,
    },
}

/// `Result` with grafika's [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
