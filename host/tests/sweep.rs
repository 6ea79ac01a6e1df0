//! `granshear sweep`, `task` and `aggregate` end to end on a tiny scene (seconds in debug):
//! a bad grid writes nothing; a finished task is skipped on a rerun; a task interrupted after a
//! checkpoint resumes in a second part, and its joined results are byte-identical to those of an
//! uninterrupted run (the run is deterministic and resumes bit-identically, so any lost,
//! doubled or misjoined row would show); the SLURM array script runs its task from
//! SLURM_ARRAY_TASK_ID and refuses to run without it.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// dt = 0.001 (t_c / 41 at the default contact, t_c = pi / sqrt(2 k_n - 9) = 0.0406), so that
/// the energy rows (every 1000 steps), profile intervals (2000) and a checkpoint at step 10000
/// fall on the same steps in a resumed run as in a straight one.
const SCENE: &str = "name = \"tiny\"\nseed = 1\n[particles]\ncount = 120\n\
    [box]\nwidth = 24.0\nheight = 24.0\n[contact]\neta_n = 3.0\n\
    [time]\ndt = 0.001\nduration = 20.0\n\
    [output]\nslabs = 6\nprofile_interval = 2.0\nprofile_sample_interval = 0.1\ndump_interval = 10.0\n";

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_granshear"))
}

fn ok(out: Output, what: &str) -> String {
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(out.status.success(), "{what} failed: {err}");
    err
}

fn setup(name: &str, grid: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("granshear-sweep-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    std::fs::write(d.join("tiny.toml"), SCENE).unwrap();
    std::fs::write(
        d.join("s.toml"),
        format!("base = \"tiny.toml\"\n[grid]\n{grid}\n"),
    )
    .unwrap();
    d
}

fn sweep(d: &Path, out: &str) -> String {
    ok(
        bin()
            .arg("sweep")
            .arg(d.join("s.toml"))
            .arg("--out")
            .arg(d.join(out))
            .arg("--no-run")
            .output()
            .unwrap(),
        "sweep",
    )
}

fn task(dir: &Path, id: usize) -> String {
    ok(
        bin()
            .arg("task")
            .arg(dir)
            .arg(id.to_string())
            .output()
            .unwrap(),
        "task",
    )
}

fn aggregate(dir: &Path, out: &Path) {
    ok(
        bin()
            .arg("aggregate")
            .arg(dir)
            .arg("--out")
            .arg(out)
            .arg("--t-min")
            .arg("4")
            .output()
            .unwrap(),
        "aggregate",
    );
}

fn read(p: &Path) -> String {
    std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

#[test]
fn bad_grids_write_nothing() {
    let d = setup("bad", "\"contact.k_x\" = [1.0]");
    let out = bin()
        .arg("sweep")
        .arg(d.join("s.toml"))
        .arg("--out")
        .arg(d.join("o"))
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success() && err.contains("contact.k_x"),
        "{err}"
    );
    assert!(!d.join("o").exists());
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn rerun_skips_resume_joins_exactly_and_the_array_script_runs_its_task() {
    let d = setup("resume", "seed = [1, 2]");
    // A: both tasks straight through, then a rerun that must skip them.
    sweep(&d, "a");
    let a = d.join("a");
    for id in 0..2 {
        task(&a, id);
    }
    let again = task(&a, 1);
    assert!(again.contains("skipped"), "{again}");
    assert!(!a.join("runs/0001/part-2").exists());

    // B: task 0 interrupted at step 10000 with a checkpoint (as a run writes one), resumed.
    sweep(&d, "b");
    let b = d.join("b");
    let t0 = b.join("runs/0000");
    std::fs::create_dir_all(&t0).unwrap();
    std::fs::write(t0.join("part-1.toml"), "start_step = 0\n").unwrap();
    ok(
        bin()
            .arg("run")
            .arg(b.join("scenes/0000.toml"))
            .arg("--out")
            .arg(t0.join("part-1"))
            .args(["--steps", "10000", "--no-plots"])
            .output()
            .unwrap(),
        "the interrupted run",
    );
    let resumed = task(&b, 0);
    assert!(
        resumed.contains("part-2, resumed from step 10000"),
        "{resumed}"
    );
    task(&b, 1);
    let (ga, gb) = (d.join("agg-a"), d.join("agg-b"));
    aggregate(&a, &ga);
    aggregate(&b, &gb);
    for f in [
        "ensemble/energy.csv",
        "ensemble/profiles.csv",
        "ensemble/runs.csv",
    ] {
        assert_eq!(read(&ga.join(f)), read(&gb.join(f)), "{f}");
    }
    // 20 time units, a row every unit and one at t = 0: 21 rows (plus the header).
    assert_eq!(read(&ga.join("ensemble/energy.csv")).lines().count(), 22);

    // C: the SLURM array script, run as sbatch would run array task 1, equals A's task 1.
    sweep(&d, "c");
    let c = d.join("c");
    let script = c.join("sweep.sbatch");
    let text = read(&script);
    assert!(text.contains("#SBATCH --array=0-1"), "{text}");
    let array = |id: Option<&str>| {
        let mut cmd = Command::new("bash");
        cmd.arg(&script)
            .env("GRANSHEAR", env!("CARGO_BIN_EXE_granshear"))
            .env_remove("SLURM_ARRAY_TASK_ID");
        if let Some(id) = id {
            cmd.env("SLURM_ARRAY_TASK_ID", id);
        }
        cmd.output().unwrap()
    };
    let missing = array(None);
    assert!(!missing.status.success());
    assert!(String::from_utf8_lossy(&missing.stderr).contains("SLURM_ARRAY_TASK_ID"));
    ok(array(Some("1")), "the array task");
    let energy = |dir: &Path| read(&dir.join("runs/0001/part-1/energy.csv"));
    assert_eq!(energy(&c), energy(&a));
    assert!(!c.join("runs/0000").exists());
    std::fs::remove_dir_all(&d).unwrap();
}
