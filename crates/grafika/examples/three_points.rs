//! The course's `three_points` exercise (see `grafika::exercises`):
//! `GRAFIKA_OUTPUT=three_points.png cargo run --release --example three_points`

fn main() {
    if let Err(e) = grafika::exercises::run("three_points") {
        eprintln!("three_points: {e}");
        std::process::exit(1);
    }
}
