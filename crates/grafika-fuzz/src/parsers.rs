//! The parser targets: inputs mutated from valid ones, each parsed once; an answer or an error
//! is fine, a panic is not.

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicU64, Ordering};

use grafika::gl::ops::fuzz::Fuzz;

use crate::{Failure, Target};

/// One parser and the valid inputs its mutations start from.
pub struct Parser {
    name: &'static str,
    seeds: Vec<String>,
    parse: fn(&str),
}

const WHITTED: &str = include_str!("../../../scenes/whitted.json");
const TURNTABLE: &str = include_str!("../../../scenes/turntable.json");
const SHADOWS: &str = include_str!("../../../scenes/shadows.json");
const OCTAHEDRON: &str = include_str!("../../../scenes/octahedron.obj");

impl Parser {
    /// The parser called `name` (scene, obj, events or plot).
    pub fn named(name: &str) -> Parser {
        match name {
            "scene" => Parser {
                name: "scene",
                seeds: vec![WHITTED.into(), TURNTABLE.into(), SHADOWS.into()],
                parse: |t| {
                    if let Ok(s) = grafika::scene::Scene::from_json(t, std::path::Path::new(".")) {
                        // A scene that reads must also give its frames and write back.
                        let frames = s.animation.as_ref().map_or(1, |a| a.frames);
                        let _ = s.frame(frames.saturating_sub(1));
                        let _ = grafika::scene::Scene::from_json(
                            &s.to_json(),
                            std::path::Path::new("."),
                        );
                    }
                },
            },
            "obj" => Parser {
                name: "obj",
                seeds: vec![
                    OCTAHEDRON.into(),
                    "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\nf -1 -2 -3\n".into(),
                ],
                parse: |t| {
                    let _ = grafika::scene::obj::Mesh::parse(t, std::path::Path::new("fuzz.obj"));
                },
            },
            "events" => Parser {
                name: "events",
                seeds: vec![
                    "click 10 20\ndrag 1 2 30 40\nkey Right\nkey 3\nwheel 2\nkey F1\nkey q\n"
                        .into(),
                    "# a comment\n\nmiddle-drag 5 5 50 50\nright-drag 1 1 2 2\nkey PageUp\nkey s\n"
                        .into(),
                ],
                parse: |t| {
                    let _ = grafika::viewer::parse_events(t, "fuzz", 640, 480);
                },
            },
            _ => Parser {
                name: "plot",
                seeds: vec![
                    "sin(x) * cos(z)".into(),
                    "max(abs(x), 2^-z) / (1 + sqrt(x*x + z*z)) - ln(e) + floor(pi)".into(),
                    "-(-x)^2 + atan(z/x) * exp(-x) + log(10) - min(x, z, 1)".into(),
                ],
                parse: |t| {
                    if let Ok(e) = grafika::plot::expr::Expr::parse(t) {
                        for (x, z) in [(0.0, 0.0), (1.5, -2.0), (f64::NAN, 1e308), (-1e-300, 3.0)] {
                            let _ = e.eval(x, z);
                        }
                    }
                },
            },
        }
    }

    /// An input of chunk `f`: a valid input mutated one to eight times — as JSON values half
    /// of the time for the scene parser (so that most inputs get past the JSON reader), as
    /// bytes otherwise.
    fn input(&self, f: &mut Fuzz) -> String {
        let seed = &self.seeds[f.below(self.seeds.len())];
        if self.name == "scene" && f.chance(1, 2) {
            let mut v: serde_json::Value = serde_json::from_str(seed).expect("a valid seed");
            for _ in 0..1 + f.below(4) {
                mutate_value(&mut v, f);
            }
            return v.to_string();
        }
        let mut b: Vec<u8> = seed.clone().into_bytes();
        let tokens: &[&[u8]] = &[
            b"NaN",
            b"1e309",
            b"-1e309",
            b"-1",
            b"0",
            b"1e30",
            b"99999999999999999999",
            b"\"",
            b"{",
            b"}",
            b"[",
            b"]",
            b",",
            b":",
            b"null",
            b"true",
            b"\\u0000",
            b"\n",
            b"f",
            b"v",
            b"/",
            b"#",
            b"(",
            b")",
            b"^",
            b"sqrt(",
            b"-",
            b"\xff\xfe",
        ];
        for _ in 0..1 + f.below(8) {
            if b.is_empty() {
                b.extend_from_slice(tokens[f.below(tokens.len())]);
                continue;
            }
            let at = f.below(b.len());
            match f.below(6) {
                0 => b[at] = f.bits() as u8,
                1 => b.truncate(at),
                2 => {
                    let t = tokens[f.below(tokens.len())];
                    b.splice(at..at, t.iter().copied());
                }
                3 => {
                    // A number replaced.
                    if let Some(start) = b[at..].iter().position(|c| c.is_ascii_digit()) {
                        let s = at + start;
                        let end = s + b[s..]
                            .iter()
                            .take_while(|c| c.is_ascii_digit() || **c == b'.')
                            .count();
                        let t = tokens[f.below(7)];
                        b.splice(s..end, t.iter().copied());
                    }
                }
                4 => {
                    let end = (at + f.below(64)).min(b.len());
                    let piece: Vec<u8> = b[at..end].to_vec();
                    for _ in 0..f.below(4) {
                        b.splice(at..at, piece.iter().copied());
                    }
                }
                _ => {
                    let end = (at + f.below(32)).min(b.len());
                    b.drain(at..end);
                }
            }
        }
        String::from_utf8_lossy(&b).into_owned()
    }
}

impl Target for Parser {
    fn name(&self) -> &'static str {
        self.name
    }

    fn calls(&self, seed: u64, n: usize) -> Vec<String> {
        let mut f = Fuzz::new(seed);
        (0..n)
            .map(|_| format!("{:?}", self.input(&mut f)))
            .collect()
    }

    fn run(&self, seed: u64, n: usize, keep: &[usize], progress: &AtomicU64) -> Option<Failure> {
        let mut f = Fuzz::new(seed);
        let inputs: Vec<String> = (0..n).map(|_| self.input(&mut f)).collect();
        for &k in keep {
            let parse = self.parse;
            let ran = catch_unwind(AssertUnwindSafe(|| parse(&inputs[k])));
            progress.fetch_add(1, Ordering::Relaxed);
            if ran.is_err() {
                return Some(Failure {
                    index: k,
                    what: format!("the {} parser panicked", self.name),
                    panic: true,
                });
            }
        }
        None
    }
}

/// Replaces one node of `v` (reached by a random walk) with a value of another kind or an
/// awkward number, deletes a key, or repeats an array's element.
fn mutate_value(v: &mut serde_json::Value, f: &mut Fuzz) {
    use serde_json::{json, Value};
    // Down a random path, stopping now and then.
    match v {
        Value::Object(m) if !m.is_empty() && f.chance(3, 4) => {
            let k = m.keys().nth(f.below(m.len())).cloned().expect("a key");
            if f.chance(1, 8) {
                m.remove(&k);
            } else if let Some(child) = m.get_mut(&k) {
                mutate_value(child, f);
            }
            return;
        }
        Value::Array(a) if !a.is_empty() && f.chance(3, 4) => {
            let i = f.below(a.len());
            if f.chance(1, 8) {
                let e = a[i].clone();
                for _ in 0..1 + f.below(40) {
                    a.push(e.clone());
                }
            } else {
                mutate_value(&mut a[i], f);
            }
            return;
        }
        _ => {}
    }
    *v = match f.below(12) {
        0 => Value::Null,
        1 => json!(-1),
        2 => json!(0),
        3 => json!(1e308),
        4 => json!(-1e308),
        5 => json!(4_294_967_296u64),
        6 => json!("x"),
        7 => json!([]),
        8 => json!({}),
        9 => json!([0, 0, 0]),
        10 => json!(f64::from(f.bits() as i32) / 1000.0),
        _ => json!(true),
    };
}
