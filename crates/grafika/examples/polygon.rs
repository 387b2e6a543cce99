//! The course's `polygon` exercise (see `grafika::exercises`):
//! `GRAFIKA_OUTPUT=polygon.png cargo run --release --example polygon`

fn main() {
    if let Err(e) = grafika::exercises::run("polygon") {
        eprintln!("polygon: {e}");
        std::process::exit(1);
    }
}
