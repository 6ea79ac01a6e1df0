//! `granshear sweep SWEEP.toml --out DIR`: a parameter sweep or a seed ensemble, on GNU parallel
//! or on a SLURM cluster.
//!
//! The sweep file ([`grid`]) expands into one scene per task, written with a manifest into DIR
//! ([`manifest`]), together with a SLURM job-array script ([`slurm`]). Then, unless `--no-run`,
//! GNU parallel runs `granshear task DIR ID` for every task, `--jobs` at a time; each task is one
//! `granshear run` ([`task`]: finished tasks are skipped, interrupted ones resumed from their
//! checkpoint). The same folder runs on a cluster with `sbatch DIR/sweep.sbatch`.

pub mod grid;
pub mod manifest;
pub mod slurm;
pub mod task;

use std::path::PathBuf;
use std::process::{Command, Stdio};

use anyhow::{bail, Context, Result};
use clap::Args;

use manifest::{absolute, Manifest};
use task::State;

/// Options of `granshear sweep`.
#[derive(Debug, Args, Clone)]
pub struct SweepArgs {
    /// The sweep file: `base = "SCENE.toml"` (relative to the sweep file) and a [grid] of scene
    /// keys, each with a list of values (dotted keys for sections: "contact.e").
    #[arg(value_name = "SWEEP.toml")]
    pub sweep: PathBuf,
    /// The sweep folder (manifest, scenes, runs). A rerun into the same folder skips finished
    /// tasks and resumes interrupted ones; a different sweep there is refused.
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Tasks run at once by GNU parallel (each on one core) [default: the number of cores].
    #[arg(long, value_name = "N")]
    pub jobs: Option<usize>,
    /// Only write the folder (manifest, scenes, sweep.sbatch); run nothing (for `sbatch`).
    #[arg(long)]
    pub no_run: bool,
    /// Particle-steps per second of one core for the SLURM time limit (measure it with
    /// `granshear bench` on the cluster).
    #[arg(long, value_name = "RATE", default_value_t = slurm::DEFAULT_RATE)]
    pub rate: f64,
}

/// `granshear sweep SWEEP.toml --out DIR [--jobs N] [--no-run]`.
pub fn run(args: &SweepArgs) -> Result<()> {
    if !(args.rate.is_finite() && args.rate > 0.0) {
        bail!("--rate {}: must be a positive number", args.rate);
    }
    if args.jobs == Some(0) {
        bail!("--jobs 0: must be at least 1");
    }
    let expanded = grid::expand_file(&args.sweep)?;
    let manifest = manifest::write_or_check(&args.out, &expanded)?;
    let dir = absolute(&args.out)?;
    let copy = dir.join("sweep.toml");
    if !copy.exists() {
        std::fs::copy(&args.sweep, &copy).with_context(|| {
            format!(
                "cannot copy {} into {}",
                args.sweep.display(),
                dir.display()
            )
        })?;
    }
    let sbatch = dir.join("sweep.sbatch");
    if !sbatch.exists() {
        let exe = std::env::current_exe().context("cannot find the granshear executable")?;
        let name = expanded.tasks[0].resolved.name.clone();
        std::fs::write(
            &sbatch,
            slurm::script(&expanded, &dir, &exe, &name, args.rate),
        )
        .with_context(|| format!("cannot write {}", sbatch.display()))?;
    }
    eprintln!(
        "sweep: {} tasks over {} in {} (manifest.toml; SLURM: sbatch {})",
        manifest.tasks.len(),
        manifest.keys.join(", "),
        dir.display(),
        sbatch.display()
    );
    if args.no_run {
        return Ok(());
    }
    let jobs = args.jobs.unwrap_or_else(|| {
        std::thread::available_parallelism()
            .map(|n| n.get())
            .unwrap_or(1)
    });
    run_parallel(&dir, &manifest, jobs)
}

/// Runs every task through GNU parallel, `jobs` at a time, its job log in DIR/parallel.log.
fn run_parallel(dir: &std::path::Path, manifest: &Manifest, jobs: usize) -> Result<()> {
    let exe = std::env::current_exe().context("cannot find the granshear executable")?;
    let ids: Vec<String> = manifest.tasks.iter().map(|t| t.id.to_string()).collect();
    let status = Command::new("parallel")
        .args(["--will-cite", "--halt", "never", "--quote", "--jobs"])
        .arg(jobs.to_string())
        .arg("--joblog")
        .arg(dir.join("parallel.log"))
        .arg(&exe)
        .arg("task")
        .arg(dir)
        .arg(":::")
        .args(&ids)
        .stdin(Stdio::null())
        .status();
    let status = match status {
        Ok(s) => s,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => bail!(
            "GNU parallel is not installed (apt-get install parallel); the sweep folder {} is ready: run `granshear task {} ID` for each task, or `sbatch {}`",
            dir.display(),
            dir.display(),
            dir.join("sweep.sbatch").display()
        ),
        Err(e) => return Err(e).context("cannot start GNU parallel"),
    };
    let mut finished = 0;
    for entry in &manifest.tasks {
        if let State::Finished { .. } = task::state(&dir.join(&entry.out), entry)? {
            finished += 1;
        }
    }
    eprintln!(
        "sweep: {finished} of {} tasks finished (job log: {})",
        manifest.tasks.len(),
        dir.join("parallel.log").display()
    );
    if !status.success() || finished < manifest.tasks.len() {
        bail!(
            "{} tasks did not finish (GNU parallel: {status}); see their part-K.log files under {}; rerun the sweep to resume them",
            manifest.tasks.len() - finished,
            dir.join("runs").display()
        );
    }
    Ok(())
}
