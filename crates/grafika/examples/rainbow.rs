//! The course's `rainbow` exercise (see `grafika::exercises`):
//! `GRAFIKA_OUTPUT=rainbow.png cargo run --release --example rainbow`

fn main() {
    if let Err(e) = grafika::exercises::run("rainbow") {
        eprintln!("rainbow: {e}");
        std::process::exit(1);
    }
}
