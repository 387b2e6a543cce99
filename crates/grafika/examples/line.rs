//! The course's `line` exercise (see `grafika::exercises`):
//! `GRAFIKA_OUTPUT=line.png cargo run --release --example line`

fn main() {
    if let Err(e) = grafika::exercises::run("line") {
        eprintln!("line: {e}");
        std::process::exit(1);
    }
}
