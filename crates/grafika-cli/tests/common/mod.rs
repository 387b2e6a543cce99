//! What the `grafika` command's tests share: running it, reading its output, a scratch folder.

#![allow(dead_code)] // each test binary uses its own part

use std::path::PathBuf;
use std::process::{Command, Output};

/// Runs `grafika` with `args`.
pub fn grafika(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_grafika"))
        .args(args)
        .output()
        .expect("the grafika binary runs")
}

/// Its standard output.
pub fn stdout(o: &Output) -> String {
    String::from_utf8(o.stdout.clone()).unwrap()
}

/// The standard output of `grafika ARGS`, which must succeed.
pub fn succeeded(args: &[&str]) -> String {
    let o = grafika(args);
    assert!(
        o.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    stdout(&o)
}

/// The pixels `grafika raster ARGS` prints, `X Y` a line.
pub fn printed_pixels(args: &[&str]) -> Vec<(i64, i64)> {
    succeeded(args)
        .lines()
        .map(|l| {
            let mut w = l.split_whitespace().map(|v| v.parse().unwrap());
            (w.next().unwrap(), w.next().unwrap())
        })
        .collect()
}

/// The matrix `grafika project ARGS` prints, four rows of four numbers.
pub fn printed_matrix(args: &[&str]) -> Vec<Vec<f64>> {
    succeeded(args)
        .lines()
        .map(|l| l.split_whitespace().map(|v| v.parse().unwrap()).collect())
        .collect()
}

/// The matrix (rows) times the point (x, y, z, 1).
pub fn apply(m: &[Vec<f64>], p: [f64; 3]) -> [f64; 4] {
    let p = [p[0], p[1], p[2], 1.0];
    std::array::from_fn(|i| (0..4).map(|j| m[i][j] * p[j]).sum())
}

/// Its standard error.
pub fn stderr(o: &Output) -> String {
    String::from_utf8(o.stderr.clone()).unwrap()
}

/// A fresh folder for the test `name`.
pub fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("grafika-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// A running `grafika serve --port 0`, killed when dropped, and the address it printed
/// (`127.0.0.1:PORT`).
pub struct Server(pub std::process::Child, pub String);

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

/// Starts `grafika serve --port 0` and reads its first line, `listening on http://ADDR/`.
pub fn serve() -> Server {
    use std::io::BufRead;
    let mut child = Command::new(env!("CARGO_BIN_EXE_grafika"))
        .args(["serve", "--port", "0"])
        .stdout(std::process::Stdio::piped())
        .spawn()
        .expect("grafika serve starts");
    let mut line = String::new();
    std::io::BufReader::new(child.stdout.as_mut().expect("piped"))
        .read_line(&mut line)
        .expect("its first line");
    let addr = line
        .trim()
        .strip_prefix("listening on http://")
        .and_then(|a| a.strip_suffix('/'))
        .unwrap_or_else(|| panic!("the first line: {line:?}"))
        .to_string();
    Server(child, addr)
}
