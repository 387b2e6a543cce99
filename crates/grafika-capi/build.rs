//! The shared library answers to libGL.so.1: programs linked against target/gl/libGL.so (or
//! libGLU.so, libglut.so — the same file under other names) record that name, and the dynamic
//! loader, finding one file under several names, loads it once.
fn main() {
    println!("cargo:rustc-cdylib-link-arg=-Wl,-soname,libGL.so.1");
}
