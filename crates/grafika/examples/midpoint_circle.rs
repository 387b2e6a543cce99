//! The course's `midpoint_circle` exercise (see `grafika::exercises`):
//! `GRAFIKA_OUTPUT=midpoint_circle.png cargo run --release --example midpoint_circle`

fn main() {
    if let Err(e) = grafika::exercises::run("midpoint_circle") {
        eprintln!("midpoint_circle: {e}");
        std::process::exit(1);
    }
}
