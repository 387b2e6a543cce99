//! The course's `stippled_pentagon` exercise (see `grafika::exercises`):
//! `GRAFIKA_OUTPUT=stippled_pentagon.png cargo run --release --example stippled_pentagon`

fn main() {
    if let Err(e) = grafika::exercises::run("stippled_pentagon") {
        eprintln!("stippled_pentagon: {e}");
        std::process::exit(1);
    }
}
