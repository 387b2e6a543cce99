//! grafika on a real scheduler: a single-node Slurm cluster started on this machine (munged,
//! slurmctld and slurmd with a generated slurm.conf in a scratch folder, stopped at the end)
//! runs `deploy/slurm/submit.sh` for a scene in 16 tiles and an animation of 8 frames, and the
//! merged picture and the frames are the one-process renders byte for byte. A task killed
//! mid-run (scancel) leaves its tile missing; submitting again renders only that tile, and the
//! result is still byte-identical; a truncated tile is named by the merge. The same pieces
//! through GNU parallel (`deploy/parallel/render.sh`) on this machine, also as an ssh login
//! (`--sshlogin :`). `cargo xtask test` installs slurm-wlm, munge and parallel.

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use common::scratch;

const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");
const GRAFIKA: &str = env!("CARGO_BIN_EXE_grafika");

fn which(program: &str) -> bool {
    ["/usr/bin", "/usr/sbin", "/bin", "/sbin"]
        .iter()
        .any(|d| Path::new(d).join(program).is_file())
}

fn needs(programs: &[(&str, &str)]) {
    for (program, package) in programs {
        assert!(
            which(program),
            "the cluster test needs {program} (Debian package {package}): run `cargo xtask test`, which installs it"
        );
    }
}

/// A single-node Slurm cluster in `dir`, stopped when dropped.
struct Cluster {
    dir: PathBuf,
    conf: PathBuf,
}

fn free_port() -> u16 {
    std::net::TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port()
}

fn output(cmd: &mut Command) -> String {
    let o = cmd.output().unwrap_or_else(|e| panic!("{cmd:?}: {e}"));
    assert!(
        o.status.success(),
        "{cmd:?}: {}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8(o.stdout).unwrap()
}

impl Cluster {
    fn start(dir: &Path) -> Cluster {
        needs(&[
            ("slurmctld", "slurm-wlm"),
            ("slurmd", "slurm-wlm"),
            ("sbatch", "slurm-wlm"),
            ("munged", "munge"),
        ]);
        assert!(
            output(Command::new("id").arg("-u")).trim() == "0",
            "the cluster test starts slurmd, which runs as root"
        );
        let munge = dir.join("munge");
        for d in ["state", "spool", "munge"] {
            std::fs::create_dir_all(dir.join(d)).unwrap();
        }
        output(Command::new("chown").args(["munge:munge", munge.to_str().unwrap()]));
        let socket = munge.join("munge.sock");
        output(Command::new("runuser").args([
            "-u",
            "munge",
            "--",
            "munged",
            &format!("--socket={}", socket.display()),
            &format!("--pid-file={}", munge.join("munged.pid").display()),
            &format!("--log-file={}", munge.join("munged.log").display()),
            &format!("--seed-file={}", munge.join("seed").display()),
        ]));
        let host = output(&mut Command::new("hostname")).trim().to_string();
        let node = output(Command::new("slurmd").arg("-C"));
        let node = node.lines().next().unwrap().to_string();
        let d = dir.display();
        let conf = dir.join("slurm.conf");
        std::fs::write(
            &conf,
            format!(
                "ClusterName=grafika\nSlurmctldHost={host}\nSlurmUser=root\nAuthType=auth/munge\n\
                 AuthInfo=socket={socket}\nCredType=cred/munge\nStateSaveLocation={d}/state\n\
                 SlurmdSpoolDir={d}/spool\nSlurmctldPidFile={d}/slurmctld.pid\n\
                 SlurmdPidFile={d}/slurmd.pid\nSlurmctldPort={}\nSlurmdPort={}\n\
                 ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\n\
                 SelectType=select/cons_tres\nSelectTypeParameters=CR_Core\n\
                 JobAcctGatherType=jobacct_gather/none\nAccountingStorageType=accounting_storage/none\n\
                 JobCompType=jobcomp/none\nMpiDefault=none\nReturnToService=2\nMinJobAge=600\n\
                 SlurmctldLogFile={d}/slurmctld.log\nSlurmdLogFile={d}/slurmd.log\n\
                 {node} State=UNKNOWN\nPartitionName=grafika Nodes=ALL Default=YES MaxTime=INFINITE State=UP\n",
                free_port(),
                free_port(),
                socket = socket.display(),
            ),
        )
        .unwrap();
        let cluster = Cluster {
            dir: dir.to_path_buf(),
            conf,
        };
        output(cluster.command("slurmctld").arg("-f").arg(&cluster.conf));
        output(cluster.command("slurmd").arg("-f").arg(&cluster.conf));
        // Up when the node is idle.
        let start = Instant::now();
        loop {
            let state = output(cluster.command("sinfo").args(["-h", "-o", "%t"]));
            if state.trim() == "idle" {
                break;
            }
            assert!(
                start.elapsed() < Duration::from_secs(60),
                "the node did not come up: {state}; {}",
                std::fs::read_to_string(dir.join("slurmctld.log")).unwrap_or_default()
            );
            std::thread::sleep(Duration::from_millis(300));
        }
        cluster
    }

    /// A Slurm command of this cluster (SLURM_CONF), with GRAFIKA set for the jobs.
    fn command(&self, program: &str) -> Command {
        let mut c = Command::new(program);
        c.env("SLURM_CONF", &self.conf).env("GRAFIKA", GRAFIKA);
        c
    }

    /// `deploy/slurm/submit.sh ARGS`: its output, and the job ids it printed.
    fn submit(&self, args: &[&str]) -> (String, Vec<String>) {
        let out = output(
            self.command("bash")
                .arg(format!("{ROOT}/deploy/slurm/submit.sh"))
                .args(args),
        );
        let ids = out
            .lines()
            .filter_map(|l| {
                let mut w = l.split_whitespace();
                matches!(w.next(), Some("array" | "merge"))
                    .then(|| w.next().unwrap().trim_end_matches(':').to_string())
            })
            .collect();
        (out, ids)
    }

    /// The jobs' states (`squeue`; finished ones are gone).
    fn queued(&self, ids: &[String]) -> String {
        output(
            self.command("squeue")
                .args(["-h", "-o", "%i %T %r", "-j"])
                .arg(ids.join(",")),
        )
    }

    /// Waits until none of `ids` is queued or running.
    fn wait(&self, ids: &[String]) {
        let start = Instant::now();
        loop {
            let q = self.queued(ids);
            if q.trim().is_empty() {
                return;
            }
            assert!(
                start.elapsed() < Duration::from_secs(300),
                "jobs still queued after 300 s: {q}"
            );
            std::thread::sleep(Duration::from_millis(500));
        }
    }
}

impl Drop for Cluster {
    fn drop(&mut self) {
        let _ = self
            .command("scontrol")
            .arg("shutdown")
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .status();
        for pid in ["slurmd.pid", "slurmctld.pid", "munge/munged.pid"] {
            if let Ok(p) = std::fs::read_to_string(self.dir.join(pid)) {
                let _ = Command::new("kill").arg(p.trim()).status();
            }
        }
    }
}

/// The one-process render of `scene` (the PNG's bytes).
fn whole(scene: &str, algorithm: &str, png: &Path) -> Vec<u8> {
    output(Command::new(GRAFIKA).args([
        "render",
        scene,
        "--algorithm",
        algorithm,
        "--png",
        png.to_str().unwrap(),
    ]));
    std::fs::read(png).unwrap()
}

/// The one-process frames 0..7 of the turntable (the files' bytes).
fn frames(dir: &Path) -> Vec<Vec<u8>> {
    std::fs::create_dir_all(dir).unwrap();
    output(Command::new(GRAFIKA).args([
        "render",
        &format!("{ROOT}/scenes/turntable.json"),
        "--algorithm",
        "z-buffer",
        "--frames",
        "0..7",
        "--png",
        dir.join("frame-####.png").to_str().unwrap(),
    ]));
    (0..8)
        .map(|f| std::fs::read(dir.join(format!("frame-{f:04}.png"))).unwrap())
        .collect()
}

fn read_frames(dir: &Path) -> Vec<Vec<u8>> {
    (0..8)
        .map(|f| std::fs::read(dir.join(format!("frame-{f:04}.png"))).unwrap())
        .collect()
}

#[test]
fn slurm_renders_tiles_and_frames_byte_for_byte() {
    let dir = scratch("slurm");
    let cluster = Cluster::start(&dir.join("cluster"));
    let whitted = format!("{ROOT}/scenes/whitted.json");
    let want = whole(&whitted, "ray-trace", &dir.join("whole.png"));
    let want_frames = frames(&dir.join("one"));

    // 16 tiles as an array job, then the merge.
    let out = dir.join("tiles");
    let o = out.to_str().unwrap();
    let (said, ids) = cluster.submit(&["tiles", "16", &whitted, "ray-trace", o]);
    assert!(
        said.contains("tiles 0,1,2,3,4,5,6,7,8,9,10,11,12,13,14,15"),
        "{said}"
    );
    assert_eq!(ids.len(), 2, "{said}");
    // 8 frames as another array job, at the same time.
    let fdir = dir.join("frames");
    let turntable = format!("{ROOT}/scenes/turntable.json");
    let (said_frames, frame_ids) = cluster.submit(&[
        "frames",
        "0",
        "7",
        &turntable,
        "z-buffer",
        fdir.to_str().unwrap(),
    ]);
    assert!(
        said_frames.contains("frames 0,1,2,3,4,5,6,7"),
        "{said_frames}"
    );
    cluster.wait(&ids);
    cluster.wait(&frame_ids);
    assert_eq!(
        std::fs::read(out.join("picture.png")).unwrap(),
        want,
        "the merged picture"
    );
    assert_eq!(read_frames(&fdir), want_frames, "the frames");

    // Fault: task 5 of a new run is killed while it runs (a wrapper holds it back first).
    let slow = dir.join("slow.sh");
    std::fs::write(
        &slow,
        format!(
            "#!/bin/sh\n[ \"$SLURM_ARRAY_TASK_ID\" = 5 ] && touch {}/task-5-started && sleep 120\nexec {GRAFIKA} \"$@\"\n",
            dir.display()
        ),
    )
    .unwrap();
    output(Command::new("chmod").arg("+x").arg(&slow));
    let out = dir.join("faulty");
    let o = out.to_str().unwrap();
    let submitted = output(
        cluster
            .command("bash")
            .env("GRAFIKA", &slow)
            .arg(format!("{ROOT}/deploy/slurm/submit.sh"))
            .args(["tiles", "16", &whitted, "ray-trace", o]),
    );
    let array = submitted
        .lines()
        .find_map(|l| l.strip_prefix("array "))
        .and_then(|l| l.split(':').next())
        .unwrap()
        .to_string();
    let merge = submitted
        .lines()
        .find_map(|l| l.strip_prefix("merge "))
        .unwrap()
        .trim()
        .to_string();
    let start = Instant::now();
    while !dir.join("task-5-started").exists() {
        assert!(
            start.elapsed() < Duration::from_secs(120),
            "task 5 never started"
        );
        std::thread::sleep(Duration::from_millis(200));
    }
    output(cluster.command("scancel").arg(format!("{array}_5")));
    // The other tasks finish; the merge waits on a dependency that can never be met.
    let others: Vec<String> = (0..16)
        .filter(|i| *i != 5)
        .map(|i| format!("{array}_{i}"))
        .collect();
    cluster.wait(&others);
    let pending = cluster.queued(std::slice::from_ref(&merge));
    assert!(
        pending.contains("PENDING"),
        "the merge should wait: {pending}"
    );
    output(cluster.command("scancel").arg(&merge));
    assert!(!out.join("tile-5.png").exists());
    assert!(!out.join("picture.png").exists());
    // Submitting again renders tile 5 only, and the merge.
    let (said, ids) = cluster.submit(&["tiles", "16", &whitted, "ray-trace", o]);
    assert!(said.contains("tiles 5\n"), "{said}");
    cluster.wait(&ids);
    assert_eq!(std::fs::read(out.join("picture.png")).unwrap(), want);
    // A truncated tile: the merge names it and writes nothing.
    let bytes = std::fs::read(out.join("tile-9.png")).unwrap();
    std::fs::write(out.join("tile-9.png"), &bytes[..bytes.len() / 2]).unwrap();
    std::fs::remove_file(out.join("picture.png")).unwrap();
    let (_, ids) = cluster.submit(&["tiles", "16", &whitted, "ray-trace", o]);
    cluster.wait(&ids);
    assert_eq!(
        std::fs::read(out.join("picture.png")).unwrap(),
        want,
        "tile 9 rendered again"
    );
    std::fs::write(out.join("tile-9.png"), &bytes[..bytes.len() / 2]).unwrap();
    let tiles: Vec<String> = (0..16)
        .map(|i| out.join(format!("tile-{i}.png")).display().to_string())
        .collect();
    let o = Command::new(GRAFIKA)
        .arg("merge")
        .args(&tiles)
        .args(["--png", dir.join("broken.png").to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("missing tiles 9") && err.contains("tile-9.png"),
        "{err}"
    );
    assert!(!dir.join("broken.png").exists());
    drop(cluster);
}

#[test]
fn gnu_parallel_renders_the_same_pieces() {
    needs(&[("parallel", "parallel")]);
    let dir = scratch("parallel");
    let whitted = format!("{ROOT}/scenes/whitted.json");
    let want = whole(&whitted, "ray-trace", &dir.join("whole.png"));
    let want_frames = frames(&dir.join("one"));
    let script = format!("{ROOT}/deploy/parallel/render.sh");
    for (run, login) in [("jobs", ["--jobs", "2"]), ("ssh", ["--sshlogin", ":"])] {
        let out = dir.join(run);
        output(
            Command::new("bash")
                .env("GRAFIKA", GRAFIKA)
                .arg(&script)
                .args(["tiles", "16", &whitted, "ray-trace", out.to_str().unwrap()])
                .args(login),
        );
        assert_eq!(
            std::fs::read(out.join("picture.png")).unwrap(),
            want,
            "{run}"
        );
        let fdir = dir.join(format!("{run}-frames"));
        output(
            Command::new("bash")
                .env("GRAFIKA", GRAFIKA)
                .arg(&script)
                .args([
                    "frames",
                    "0",
                    "7",
                    &format!("{ROOT}/scenes/turntable.json"),
                    "z-buffer",
                ])
                .arg(&fdir)
                .args(login),
        );
        assert_eq!(read_frames(&fdir), want_frames, "{run}");
    }
    // A rerun after losing a tile renders that tile only.
    let out = dir.join("jobs");
    std::fs::remove_file(out.join("tile-3.png")).unwrap();
    let said = output(
        Command::new("bash")
            .env("GRAFIKA", GRAFIKA)
            .arg(&script)
            .args(["tiles", "16", &whitted, "ray-trace", out.to_str().unwrap()]),
    );
    assert_eq!(said.matches("skipped").count(), 15, "{said}");
    assert_eq!(std::fs::read(out.join("picture.png")).unwrap(), want);
}
