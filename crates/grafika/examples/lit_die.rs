//! The course's `lit_die` exercise (see `grafika::exercises`):
//! `GRAFIKA_OUTPUT=lit_die.png cargo run --release --example lit_die`

fn main() {
    if let Err(e) = grafika::exercises::run("lit_die") {
        eprintln!("lit_die: {e}");
        std::process::exit(1);
    }
}
