//! `cargo xtask fuzz [--calls N] [--seed S] [--target rust|scene|obj|events|plot|all]`: long
//! random sequences through grafika, checked after every call.
//!
//! - `rust`: calls of the GL context's op table ([`grafika::gl::ops::fuzz`]) in chunks of
//!   `--chunk` calls on a fresh 64 × 48 context each: after each call no panic, and (outside
//!   glBegin/glEnd) glGetError answers one of GL's errors — and the one the specification
//!   names for the cases the fuzzer models (a call glBegin/glEnd may not hold, a bad matrix
//!   mode, a negative viewport, a matrix stack over- or underflowed, glEnd without glBegin, a
//!   line width ≤ 0). Every 8th chunk ends by restoring a known state and drawing a triangle,
//!   which must give the bytes a fresh context gives.
//! - `scene`, `obj`, `events`, `plot`: the scene-file, OBJ, `grafika view --events` and
//!   expression parsers on inputs mutated from valid ones (bytes flipped, cut, repeated,
//!   numbers replaced by NaN, huge or negative ones): an answer or an error, never a panic.
//!
//! A call that takes longer than `--limit` seconds is a hang. The last line is
//! `N calls, P panics, seed S`; any panic, wrong error or hang exits with status 1 after the
//! shortest failing sequence found (the chunk's calls, halved while the failure stays) is written
//! to `--out` (default `target/fuzz`).

mod gl;
mod parsers;

use std::path::PathBuf;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

/// What went wrong at a call.
#[derive(Clone, Debug)]
pub struct Failure {
    /// The call's index in its chunk.
    pub index: usize,
    /// What happened.
    pub what: String,
    /// A panic (else a wrong answer).
    pub panic: bool,
}

/// The fuzzer's options.
struct Options {
    calls: u64,
    seed: u64,
    targets: Vec<String>,
    chunk: usize,
    limit: f64,
    out: PathBuf,
}

fn usage() -> String {
    "usage: grafika-fuzz [--calls N] [--seed S] [--target rust|scene|obj|events|plot|all] [--chunk N] [--limit SECONDS] [--out DIR]".into()
}

fn parse_args() -> Result<Options, String> {
    let mut o = Options {
        calls: 200_000,
        seed: std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(1, |d| d.as_nanos() as u64),
        targets: vec!["all".into()],
        chunk: 1000,
        limit: 10.0,
        out: PathBuf::from("target/fuzz"),
    };
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut value = || {
            args.next()
                .ok_or_else(|| format!("{a} needs a value; {}", usage()))
        };
        let number = |v: String| -> Result<u64, String> {
            v.replace('_', "")
                .parse()
                .map_err(|_| format!("{a}: \"{v}\" is not a whole number"))
        };
        match a.as_str() {
            "--calls" => o.calls = number(value()?)?,
            "--seed" => o.seed = number(value()?)?,
            "--chunk" => o.chunk = number(value()?)?.clamp(1, 100_000) as usize,
            "--limit" => {
                let v = value()?;
                o.limit = v
                    .parse()
                    .ok()
                    .filter(|l: &f64| *l > 0.0)
                    .ok_or(format!("--limit: \"{v}\" is not a positive number"))?
            }
            "--target" => o.targets = value()?.split(',').map(String::from).collect(),
            "--out" => o.out = PathBuf::from(value()?),
            "-h" | "--help" => return Err(usage()),
            _ => return Err(format!("unknown argument {a}; {}", usage())),
        }
    }
    let known = ["rust", "scene", "obj", "events", "plot"];
    if o.targets.iter().any(|t| t == "all") {
        o.targets = known.iter().map(|t| t.to_string()).collect();
    }
    for t in &o.targets {
        if !known.contains(&t.as_str()) {
            return Err(format!("--target {t}: one of {}, all", known.join(", ")));
        }
    }
    Ok(o)
}

/// A fuzzing target: chunks of calls from a seed, replayable in part.
pub trait Target {
    /// Its name.
    fn name(&self) -> &'static str;
    /// The `n` calls of chunk `seed`, as text (one per line), to replay or write down.
    fn calls(&self, seed: u64, n: usize) -> Vec<String>;
    /// Runs the calls `keep` of chunk `seed` (indices into [`Target::calls`]); the first
    /// failure, if any. `progress` is bumped after each call.
    fn run(&self, seed: u64, n: usize, keep: &[usize], progress: &AtomicU64) -> Option<Failure>;
}

/// The chunk seed of chunk `k` of the run `seed`.
fn chunk_seed(seed: u64, target: &str, k: u64) -> u64 {
    use grafika::tile::{fnv1a, FNV_START};
    fnv1a(fnv1a(seed ^ FNV_START, target.as_bytes()), &k.to_le_bytes())
}

/// The calls of a failing chunk cut down while it still fails (delta debugging, bounded).
fn shortest(t: &dyn Target, seed: u64, n: usize, failure: &Failure) -> Vec<usize> {
    let progress = AtomicU64::new(0);
    let mut keep: Vec<usize> = (0..=failure.index).collect();
    let mut parts = 2;
    let mut tries = 0;
    while keep.len() > 1 && tries < 400 {
        let size = keep.len().div_ceil(parts);
        let mut cut = false;
        for start in (0..keep.len()).step_by(size) {
            tries += 1;
            let without: Vec<usize> = keep[..start]
                .iter()
                .chain(&keep[(start + size).min(keep.len())..])
                .copied()
                .collect();
            if !without.is_empty() && t.run(seed, n, &without, &progress).is_some() {
                keep = without;
                parts = (parts - 1).max(2);
                cut = true;
                break;
            }
        }
        if !cut {
            if size == 1 {
                break;
            }
            parts = (parts * 2).min(keep.len());
        }
    }
    keep
}

fn write_failure(
    o: &Options,
    t: &dyn Target,
    seed: u64,
    failure: &Failure,
    keep: &[usize],
) -> PathBuf {
    let calls = t.calls(seed, o.chunk);
    let _ = std::fs::create_dir_all(&o.out);
    let path = o.out.join(format!("{}-{seed:016x}.txt", t.name()));
    let mut text = format!(
        "# grafika-fuzz --target {} : chunk seed {seed:#018x}, {} of {} calls keep the failure\n# {}\n",
        t.name(),
        keep.len(),
        failure.index + 1,
        failure.what
    );
    for &k in keep {
        text.push_str(&format!("{k}: {}\n", calls[k]));
    }
    let _ = std::fs::write(&path, text);
    path
}

/// The target called `name`.
fn target(name: &str) -> Box<dyn Target> {
    match name {
        "rust" => Box::new(gl::Gl),
        other => Box::new(parsers::Parser::named(other)),
    }
}

fn main() {
    let o = match parse_args() {
        Ok(o) => o,
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(2);
        }
    };
    // Panics are counted and reported here, not printed by the default hook.
    let last_panic: Arc<std::sync::Mutex<String>> = Arc::default();
    {
        let last = last_panic.clone();
        std::panic::set_hook(Box::new(move |info| {
            *last.lock().unwrap_or_else(|e| e.into_inner()) = info.to_string();
        }));
    }
    let progress = Arc::new(AtomicU64::new(0));
    // The chunk being run (target, chunk seed, calls, progress at its start), for the watchdog.
    let current: Arc<std::sync::Mutex<(String, u64, usize, u64)>> = Arc::default();
    let started = Instant::now();
    // The watchdog: no call may take longer than the limit.
    {
        let progress = progress.clone();
        let current = current.clone();
        let limit = Duration::from_secs_f64(o.limit);
        let seed = o.seed;
        let (out, chunk) = (o.out.clone(), o.chunk);
        std::thread::spawn(move || {
            let mut seen = progress.load(Ordering::Relaxed);
            let mut since = Instant::now();
            loop {
                std::thread::sleep(Duration::from_millis(100));
                let now = progress.load(Ordering::Relaxed);
                if now != seen {
                    (seen, since) = (now, Instant::now());
                } else if since.elapsed() > limit {
                    let (name, chunk_seed, n, start) =
                        current.lock().map(|c| c.clone()).unwrap_or_default();
                    let index = (now - start) as usize;
                    let failure = Failure {
                        index,
                        what: format!("call {index} took more than {limit:?}"),
                        panic: false,
                    };
                    let t = target(&name);
                    let o = Options {
                        calls: 0,
                        seed,
                        targets: Vec::new(),
                        chunk: chunk.max(n),
                        limit: 0.0,
                        out: out.clone(),
                    };
                    let keep: Vec<usize> = (0..=index.min(n.saturating_sub(1))).collect();
                    let path = write_failure(&o, t.as_ref(), chunk_seed, &failure, &keep);
                    eprintln!(
                        "hang: {name} {}; its calls: {}",
                        failure.what,
                        path.display()
                    );
                    println!("{now} calls, 0 panics, seed {seed}");
                    std::process::exit(1);
                }
            }
        });
    }
    let targets: Vec<Box<dyn Target>> = o.targets.iter().map(|t| target(t)).collect();
    let per_target = o.calls / targets.len() as u64;
    let mut calls = 0u64;
    let mut failures = 0u64;
    let mut panics = 0u64;
    for t in &targets {
        let chunks = per_target.div_ceil(o.chunk as u64);
        let mut done = 0u64;
        for k in 0..chunks {
            let n = (per_target - done).min(o.chunk as u64) as usize;
            let seed = chunk_seed(o.seed, t.name(), k);
            let all: Vec<usize> = (0..n).collect();
            if let Ok(mut c) = current.lock() {
                *c = (
                    t.name().to_string(),
                    seed,
                    n,
                    progress.load(Ordering::Relaxed),
                );
            }
            let failure = t.run(seed, n, &all, &progress);
            done += n as u64;
            calls += failure.as_ref().map_or(n as u64, |f| f.index as u64 + 1);
            if let Some(f) = failure {
                failures += 1;
                panics += u64::from(f.panic);
                let keep = shortest(t.as_ref(), seed, n, &f);
                let path = write_failure(&o, t.as_ref(), seed, &f, &keep);
                eprintln!(
                    "{}: chunk {k} failed at call {}: {}\n  {} calls keep it: {}",
                    t.name(),
                    f.index,
                    f.what,
                    keep.len(),
                    path.display()
                );
                break;
            }
        }
        eprintln!(
            "{}: {done} calls in {:.1} s",
            t.name(),
            started.elapsed().as_secs_f64()
        );
    }
    if let Ok(p) = last_panic.lock() {
        if !p.is_empty() {
            eprintln!("the last panic: {p}");
        }
    }
    if failures > panics {
        eprintln!("{} wrong answers", failures - panics);
    }
    println!("{calls} calls, {panics} panics, seed {}", o.seed);
    if failures > 0 {
        std::process::exit(1);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Fails (as a panic would) when calls 11 and 37 both run.
    struct Pair;

    impl Target for Pair {
        fn name(&self) -> &'static str {
            "pair"
        }
        fn calls(&self, _seed: u64, n: usize) -> Vec<String> {
            (0..n).map(|k| format!("call {k}")).collect()
        }
        fn run(&self, _seed: u64, _n: usize, keep: &[usize], _p: &AtomicU64) -> Option<Failure> {
            (keep.contains(&11) && keep.contains(&37)).then(|| Failure {
                index: 37,
                what: "11 then 37".into(),
                panic: true,
            })
        }
    }

    #[test]
    fn the_shortest_failing_sequence_keeps_only_what_fails() {
        let progress = AtomicU64::new(0);
        let all: Vec<usize> = (0..100).collect();
        let f = Pair.run(5, 100, &all, &progress).unwrap();
        assert_eq!(shortest(&Pair, 5, 100, &f), [11, 37]);
    }

    #[test]
    fn chunks_are_replayed_from_their_seed() {
        let a = chunk_seed(7, "rust", 3);
        assert_eq!(a, chunk_seed(7, "rust", 3));
        assert_ne!(a, chunk_seed(7, "rust", 4));
        assert_ne!(a, chunk_seed(7, "scene", 3));
        assert_eq!(gl::Gl.calls(a, 50), gl::Gl.calls(a, 50));
        let p = parsers::Parser::named("scene");
        assert_eq!(p.calls(a, 20), p.calls(a, 20));
    }
}
