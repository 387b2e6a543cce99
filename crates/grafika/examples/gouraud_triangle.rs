//! The course's `gouraud_triangle` exercise (see `grafika::exercises`):
//! `GRAFIKA_OUTPUT=gouraud_triangle.png cargo run --release --example gouraud_triangle`

fn main() {
    if let Err(e) = grafika::exercises::run("gouraud_triangle") {
        eprintln!("gouraud_triangle: {e}");
        std::process::exit(1);
    }
}
