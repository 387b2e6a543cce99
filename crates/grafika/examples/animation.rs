//! The course's `animation` exercise (see `grafika::exercises`):
//! `GRAFIKA_OUTPUT=animation.png cargo run --release --example animation`

fn main() {
    if let Err(e) = grafika::exercises::run("animation") {
        eprintln!("animation: {e}");
        std::process::exit(1);
    }
}
