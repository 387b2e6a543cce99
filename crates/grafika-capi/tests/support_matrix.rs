//! docs/gl-support.md is generated from docs/entry-points.txt, the C ABI's prototype tables and
//! grafika's op table, never edited by hand.

use grafika_capi::{all_prototypes, support};

#[test]
fn the_support_matrix_is_generated() {
    let path =
        std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../docs/gl-support.md");
    let generated = support::support_matrix();
    if std::env::var_os("GRAFIKA_WRITE_DOCS").is_some() {
        std::fs::write(&path, &generated).unwrap();
    }
    let on_disk = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        on_disk == generated,
        "docs/gl-support.md is out of date: run GRAFIKA_WRITE_DOCS=1 cargo test --release -p \
         grafika-capi --test support_matrix"
    );
}

/// Every GL, GLU and GLUT function the library exports is an entry point of the list (so none
/// is misspelt or invented), and every op-table entry is reached by one of them.
#[test]
fn every_export_is_a_listed_entry_point_and_every_op_is_exported() {
    let listed: Vec<&str> = support::entry_points().iter().map(|p| p.2).collect();
    assert!(listed.len() > 600, "{}", listed.len());
    for (header, p) in all_prototypes() {
        if header != "osmesa" {
            assert!(listed.contains(&p.name), "{} is not an entry point", p.name);
        }
    }
    for op in grafika::gl::TABLE {
        assert!(
            all_prototypes()
                .iter()
                .any(|(_, p)| support::op_of(p.name).is_some_and(|o| o.name == op.name)),
            "{} has no C entry point",
            op.name
        );
    }
}
