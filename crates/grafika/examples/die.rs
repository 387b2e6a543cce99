//! The course's `die` exercise (see `grafika::exercises`):
//! `GRAFIKA_OUTPUT=die.png cargo run --release --example die`

fn main() {
    if let Err(e) = grafika::exercises::run("die") {
        eprintln!("die: {e}");
        std::process::exit(1);
    }
}
