//! GL contexts on threads through the C ABI (issue 23): tests/c/threads.c, built against
//! Debian's headers and libOSMesa, checks itself; the same binary passes on Mesa.

use super::*;

/// tests/c/threads.c: eight OSMesa contexts drawing on eight threads at once give each frame's
/// bytes as when they draw one after another; one context made current by two threads in turn
/// (the first letting go with OSMesaMakeCurrent(NULL, NULL, …)) draws as one thread does. The
/// same binary passes on Mesa's libOSMesa.
#[test]
fn contexts_on_threads_draw_as_on_one() {
    let mut libs = OSMESA_LIBS.to_vec();
    libs.push("-lpthread");
    let exe = build(Way::DropIn, "threads", &["threads.c"], &libs);
    check_says_ok("threads on grafika", &run(&exe, &[], &[]));
    let mesa = Command::new(&exe)
        .env_remove("LD_LIBRARY_PATH")
        .output()
        .expect("running the program");
    check_says_ok("threads on Mesa", &mesa);
}
