//! Lays out a `target/gl`-style directory: the shared library under every name programs ask
//! for, the headers, the pkg-config file. `cargo xtask gl` and the C tests use it.

use std::io;
use std::path::Path;

/// The names the one shared library answers to: the first is the file, the rest link to it.
/// Debian's freeglut is libglut.so.3.12; classic GLUT programs ask for libglut.so.3.
pub const LIBRARY_NAMES: &[&str] = &[
    "libGL.so.1",
    "libGL.so",
    "libGLU.so.1",
    "libGLU.so",
    "libglut.so.3",
    "libglut.so.3.12",
    "libglut.so",
    "libOSMesa.so.8",
    "libOSMesa.so",
];

/// Copies `library` (the built `libgrafika_capi.so`) into `dir` as libGL.so.1, links the other
/// names to it, writes `include/GL/*.h` and `grafika-gl.pc`.
pub fn lay_out(library: &Path, dir: &Path) -> io::Result<()> {
    std::fs::create_dir_all(dir.join("include/GL"))?;
    let main = dir.join(LIBRARY_NAMES[0]);
    // Write a new file and rename it over the old, so running programs keep theirs.
    let fresh = dir.join(".libGL.so.1.new");
    std::fs::copy(library, &fresh)?;
    std::fs::rename(&fresh, &main)?;
    for name in &LIBRARY_NAMES[1..] {
        let link = dir.join(name);
        if link.symlink_metadata().is_ok() {
            std::fs::remove_file(&link)?;
        }
        std::os::unix::fs::symlink(LIBRARY_NAMES[0], &link)?;
    }
    for (name, text) in crate::headers::all() {
        std::fs::write(dir.join("include/GL").join(name), text)?;
    }
    let prefix = std::fs::canonicalize(dir)?;
    std::fs::write(
        dir.join("grafika-gl.pc"),
        crate::headers::pkg_config(&prefix.to_string_lossy(), env!("CARGO_PKG_VERSION")),
    )?;
    Ok(())
}
