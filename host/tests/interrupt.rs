//! Interrupted runs lose nothing (issue 14): the `granshear` binary on a small scene,
//!
//! - killed with SIGKILL at many moments (during steps, during checkpoint writes, during the
//!   start of a resume) and resumed each time, ends with the data files and the final
//!   checkpoint (the complete state) byte-identical to those of a run that was never stopped;
//! - stopped by SIGINT or SIGTERM, exits with 128 + the signal's number and a message naming
//!   the resume command, and that command completes the run, again byte-identically.
//!
//! The reference is the uninterrupted run of the same binary and scene: determinism (same
//! scene and seed, same bits) is the property under test, so there is no tolerance.

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::time::{Duration, Instant};

const SCENE: &str = r#"
name = "small"
seed = 11
[particles]
count = 120
temperature = 1.0
[box]
width = 24.0
height = 24.0
[time]
dt = 0.001
steps = 6000
[output]
energy_interval = 0.05
profile_interval = 0.5
profile_sample_interval = 0.1
slabs = 6
dump_interval = 0.5
"#;

/// The files that must agree: the data and the final state.
const FILES: [&str; 7] = [
    "energy.csv",
    "profiles.csv",
    "stress.csv",
    "contacts.csv",
    "dump.lammpstrj",
    "scene.toml",
    "checkpoint.postcard",
];

fn folder(name: &str) -> PathBuf {
    let p = std::env::temp_dir().join(format!("granshear-int-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&p);
    std::fs::create_dir_all(&p).unwrap();
    p
}

fn granshear(args: &[&str]) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_granshear"));
    c.args(args).stdout(Stdio::null()).stderr(Stdio::piped());
    c
}

/// `run` with frequent checkpoints (every 100 steps: 60 in the run) and no plots.
fn run_args<'a>(rest: &[&'a str]) -> Vec<&'a str> {
    let mut v = vec![
        "run",
        "--no-plots",
        "--checkpoint-every",
        "0.1",
        "--checkpoint-wall",
        "0",
    ];
    v.extend_from_slice(rest);
    v
}

fn read(dir: &Path) -> Vec<Vec<u8>> {
    FILES
        .iter()
        .map(|f| std::fs::read(dir.join(f)).unwrap_or_else(|e| panic!("{f}: {e}")))
        .collect()
}

fn assert_same(a: &Path, b: &Path) {
    for (k, (x, y)) in read(a).iter().zip(read(b)).enumerate() {
        assert!(
            *x == y,
            "{} differs between {} and {}",
            FILES[k],
            a.display(),
            b.display()
        );
    }
}

fn finished(out: Output, what: &str) -> String {
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(out.status.success(), "{what}: {:?}\n{err}", out.status);
    err
}

/// The uninterrupted run into `dir/straight`, and how long it takes with the checkpoints of
/// the interrupted runs.
fn straight(base: &Path, scene: &str) -> (PathBuf, Duration) {
    let out = base.join("straight");
    // checkpoints only at the start and the end: the schedule must not matter
    let args = [
        "run",
        "--no-plots",
        "--checkpoint-wall",
        "0",
        scene,
        "--out",
    ];
    let o = granshear(&[&args[..], &[out.to_str().unwrap()]].concat())
        .output()
        .unwrap();
    finished(o, "the straight run");
    let timed = base.join("timed");
    let t = Instant::now();
    let o = granshear(&run_args(&[scene, "--out", timed.to_str().unwrap()]))
        .output()
        .unwrap();
    finished(o, "the timed run");
    (out, t.elapsed())
}

fn kill(mut child: Child) {
    child.kill().ok();
    child.wait().ok();
}

#[test]
fn a_run_killed_at_many_moments_resumes_to_the_same_bits() {
    let base = folder("kill");
    let scene = base.join("small.toml");
    std::fs::write(&scene, SCENE).unwrap();
    let scene = scene.to_str().unwrap();
    let (reference, took) = straight(&base, scene);
    let out = base.join("killed");
    let o = out.to_str().unwrap();

    // Kill moments spread over the run's length (a small LCG: reproducible, not regular).
    let mut state = 0x2006u64;
    let mut moment = || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        took.mul_f64((state >> 11) as f64 / (1u64 << 53) as f64 * 0.9)
    };
    // Every other kill lands in a checkpoint write: as soon as the temporary file appears.
    // A run that completes is checked and started again, until there were enough kills.
    let tmp = out.join("checkpoint.tmp");
    let (mut kills, mut during_writes, mut restarts, mut cycles) = (0, 0, 0, 0);
    let mut started = false;
    for attempt in 0..200 {
        if kills >= 12 && during_writes >= 3 && !started {
            break;
        }
        let mut child = if started {
            granshear(&run_args(&["--resume", o])).spawn().unwrap()
        } else {
            granshear(&run_args(&[scene, "--out", o, "--force"]))
                .spawn()
                .unwrap()
        };
        if attempt % 2 == 1 {
            let t = Instant::now();
            while !tmp.exists() && t.elapsed() < took {
                std::thread::yield_now();
            }
        } else {
            std::thread::sleep(moment());
        }
        if let Some(status) = child.try_wait().unwrap() {
            // The run reached its end: everything must equal the straight run. A kill that
            // landed after the final checkpoint leaves a complete run, which a resume refuses
            // to extend; its files are then the straight run's too.
            let err = child.wait_with_output().unwrap().stderr;
            let err = String::from_utf8_lossy(&err);
            assert!(status.success() || err.contains("is complete"), "{err}");
            assert_same(&reference, &out);
            cycles += 1;
            started = false;
            continue;
        }
        let in_write = tmp.exists();
        kill(child);
        kills += 1;
        if in_write && tmp.exists() {
            during_writes += 1;
        }
        started = out.join("checkpoint.postcard").exists();
        if !started {
            restarts += 1;
        }
    }
    assert!(cycles > 0 && !started, "the runs never completed");
    assert!(
        kills >= 12 && during_writes >= 3,
        "{kills} kills, {during_writes} in writes"
    );
    eprintln!(
        "{kills} kills ({during_writes} during a checkpoint write, {restarts} before the first checkpoint), {cycles} runs completed"
    );
    std::fs::remove_dir_all(&base).ok();
}

#[test]
fn sigint_and_sigterm_save_the_run_and_say_how_to_resume_it() {
    let base = folder("signal");
    let scene = base.join("small.toml");
    // A release build runs the 6,000 steps in about 0.1 s, before the signal is sent: 20 times
    // as many there, so that the run is still under way.
    let steps = if cfg!(debug_assertions) {
        6000
    } else {
        120_000
    };
    std::fs::write(
        &scene,
        SCENE.replace("steps = 6000", &format!("steps = {steps}")),
    )
    .unwrap();
    let scene = scene.to_str().unwrap();
    let (reference, _) = straight(&base, scene);
    for (signal, code) in [("INT", 130), ("TERM", 143)] {
        let out = base.join(signal);
        let o = out.to_str().unwrap();
        let child = granshear(&run_args(&[scene, "--out", o])).spawn().unwrap();
        // once the run is under way (its first checkpoint is written at step 0)
        let t = Instant::now();
        while !out.join("checkpoint.postcard").exists() && t.elapsed() < Duration::from_secs(60) {
            std::thread::sleep(Duration::from_millis(20));
        }
        std::thread::sleep(Duration::from_millis(300));
        let sent = Command::new("kill")
            .args([&format!("-{signal}"), &child.id().to_string()])
            .status()
            .unwrap();
        assert!(sent.success());
        let stopped = child.wait_with_output().unwrap();
        let err = String::from_utf8_lossy(&stopped.stderr).into_owned();
        assert_eq!(stopped.status.code(), Some(code), "SIG{signal}: {err}");
        assert!(
            err.contains(&format!("interrupted by SIG{signal}"))
                && err.contains(&format!("granshear run --resume {o}")),
            "{err}"
        );
        let resumed = granshear(&["run", "--resume", o, "--no-plots"])
            .output()
            .unwrap();
        finished(resumed, "the resume");
        // the final checkpoints differ only if the runs do: compare everything
        assert_same(&reference, &out);
    }
    std::fs::remove_dir_all(&base).ok();
}
