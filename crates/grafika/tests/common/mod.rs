//! Helpers shared by the reference-image tests.

use std::path::PathBuf;

/// A folder of reference images under the repository's tests/images/.
pub fn images(area: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../tests/images")
        .join(area)
}

/// The tolerance in `<name>.toml` beside the image: (max_channel_diff, max_bad_pixels).
pub fn tolerance(area: &str, name: &str) -> (u8, usize) {
    let text = std::fs::read_to_string(images(area).join(format!("{name}.toml")))
        .expect("the sidecar .toml");
    let value = |key: &str| -> usize {
        text.lines()
            .find_map(|l| {
                l.trim()
                    .strip_prefix(key)?
                    .trim()
                    .strip_prefix('=')?
                    .trim()
                    .parse()
                    .ok()
            })
            .unwrap_or_else(|| panic!("{name}.toml: no {key}"))
    };
    (value("max_channel_diff") as u8, value("max_bad_pixels"))
}
