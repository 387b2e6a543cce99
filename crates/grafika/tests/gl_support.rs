//! docs/gl-support.md is the op table's support matrix, generated, never edited by hand.

#[test]
fn the_support_matrix_is_the_op_tables() {
    let path =
        std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../docs/gl-support.md");
    let generated = grafika::gl::support_matrix();
    if std::env::var_os("GRAFIKA_WRITE_DOCS").is_some() {
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, &generated).unwrap();
    }
    let on_disk = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(on_disk == generated, "docs/gl-support.md is out of date: run GRAFIKA_WRITE_DOCS=1 cargo test --release -p grafika --test gl_support");
    // Every table entry is there, and nothing is both implemented and missing.
    for name in grafika::gl::TABLE.iter().map(|o| &o.name) {
        assert!(!grafika::gl::MISSING.contains(name), "{name}");
    }
}
