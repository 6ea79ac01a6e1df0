//! One task of a sweep: `granshear task DIR ID` runs it, resumes it or skips it.
//!
//! A task's output folder holds parts: `part-1/` is a fresh `granshear run` of the task's
//! scene, `part-K/` (K > 1) a `granshear run --resume` from the newest checkpoint of an earlier
//! part, for the steps still missing. Beside each part, `part-K.toml` says where it started
//! (fresh, or the part and step it resumed from) and `part-K.log` holds its terminal output.
//!
//! The completion marker is the run's own checkpoint: a task is finished when one of its parts
//! holds a `checkpoint.postcard` whose clock has reached the task's step count. Otherwise the
//! task continues from the checkpoint with the most steps (a run writes one at its end; a run
//! that also writes them periodically is resumed from its last one without any change here), or
//! starts afresh if no part has one. Nothing is deleted or overwritten: an interrupted part stays
//! as it is, and [`chain`] tells the aggregation which rows of which parts make up the run.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use anyhow::{bail, Context, Result};
use clap::Args;
use serde::{Deserialize, Serialize};

use super::manifest::{Entry, Manifest};
use crate::output::checkpoint::Checkpoint;

/// Options of `granshear task`.
#[derive(Debug, Args, Clone)]
pub struct TaskArgs {
    /// The sweep folder (written by `granshear sweep`).
    #[arg(value_name = "DIR")]
    pub dir: PathBuf,
    /// The task id (0-based; the SLURM array index).
    #[arg(value_name = "ID")]
    pub id: usize,
}

/// Where a part started, written beside it as `part-K.toml`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Origin {
    /// The part whose checkpoint it resumed from (none: a fresh start).
    pub resumed_from: Option<usize>,
    /// The step it started at.
    pub start_step: u64,
}

/// What a task needs next.
#[derive(Debug, Clone, PartialEq)]
pub enum State {
    /// Part `part`'s checkpoint has reached the task's steps.
    Finished { part: usize },
    /// Continue from part `part`'s checkpoint, which is at step `steps`.
    Resume { part: usize, steps: u64 },
    /// No checkpoint yet: start afresh.
    Fresh,
}

/// The part numbers present in a task's output folder, ascending.
pub fn parts(out: &Path) -> Result<Vec<usize>> {
    let mut found = Vec::new();
    if !out.exists() {
        return Ok(found);
    }
    for entry in std::fs::read_dir(out).with_context(|| format!("cannot read {}", out.display()))? {
        let name = entry?.file_name();
        let name = name.to_string_lossy();
        if let Some(k) = name
            .strip_prefix("part-")
            .and_then(|s| s.parse::<usize>().ok())
        {
            found.push(k);
        }
    }
    found.sort_unstable();
    Ok(found)
}

/// The folder of part `k` of the task with output folder `out`.
pub fn part_dir(out: &Path, k: usize) -> PathBuf {
    out.join(format!("part-{k}"))
}

/// The state of the task `entry` whose output folder is `out`.
pub fn state(out: &Path, entry: &Entry) -> Result<State> {
    let mut best: Option<(usize, u64)> = None;
    for k in parts(out)? {
        let ck = part_dir(out, k).join("checkpoint.postcard");
        if !ck.exists() {
            continue;
        }
        let steps = Checkpoint::load(&ck)?.clock.steps;
        if best.is_none_or(|(_, s)| steps > s) {
            best = Some((k, steps));
        }
    }
    Ok(match best {
        Some((part, steps)) if steps >= entry.steps => State::Finished { part },
        Some((part, steps)) => State::Resume { part, steps },
        None => State::Fresh,
    })
}

/// The parts that make up the task's run, in time order, each with the step at which the next
/// part takes over (None for the last): the finished part and the parts it resumed from.
pub fn chain(out: &Path, last: usize) -> Result<Vec<(usize, Option<u64>)>> {
    let mut chain = vec![(last, None)];
    let mut k = last;
    loop {
        let origin = read_origin(out, k)?;
        match origin.resumed_from {
            // prev < k: the chain walks strictly down, so it ends
            Some(prev) if prev < k => {
                chain.push((prev, Some(origin.start_step)));
                k = prev;
            }
            Some(prev) => bail!(
                "{}: part {k} resumed from part {prev}, which cannot precede it",
                out.display()
            ),
            None => break,
        }
    }
    chain.reverse();
    Ok(chain)
}

fn read_origin(out: &Path, k: usize) -> Result<Origin> {
    let path = out.join(format!("part-{k}.toml"));
    let text = std::fs::read_to_string(&path)
        .with_context(|| format!("cannot read {}", path.display()))?;
    toml::from_str(&text).with_context(|| format!("{}: not a part's origin", path.display()))
}

/// `granshear task DIR ID`: skips the task if finished, else runs `granshear run` for it (fresh
/// or resumed) as a child process, its output in `part-K.log`.
pub fn run(args: &TaskArgs) -> Result<()> {
    let manifest = Manifest::load(&args.dir)?;
    let entry = manifest.task(args.id)?;
    let out = args.dir.join(&entry.out);
    let (origin, resume) = match state(&out, entry)? {
        State::Finished { part } => {
            eprintln!(
                "task {}: finished ({} steps in part-{part}); skipped",
                entry.id, entry.steps
            );
            return Ok(());
        }
        State::Resume { part, steps } => (
            Origin {
                resumed_from: Some(part),
                start_step: steps,
            },
            Some(part_dir(&out, part).join("checkpoint.postcard")),
        ),
        State::Fresh => (
            Origin {
                resumed_from: None,
                start_step: 0,
            },
            None,
        ),
    };
    let k = parts(&out)?.last().map_or(1, |k| k + 1);
    std::fs::create_dir_all(&out).with_context(|| format!("cannot create {}", out.display()))?;
    let origin_file = out.join(format!("part-{k}.toml"));
    std::fs::write(&origin_file, toml::to_string(&origin)?)
        .with_context(|| format!("cannot write {}", origin_file.display()))?;
    let log_file = out.join(format!("part-{k}.log"));
    let log = std::fs::File::create(&log_file)
        .with_context(|| format!("cannot create {}", log_file.display()))?;
    let exe = std::env::current_exe().context("cannot find the granshear executable")?;
    let mut cmd = Command::new(exe);
    cmd.arg("run")
        .arg(args.dir.join(&entry.scene))
        .arg("--out")
        .arg(part_dir(&out, k))
        .arg("--no-plots")
        // The sweep runs tasks side by side (`--jobs`): one thread each, so that the tasks'
        // spinning workers do not take turns on the cores.
        .arg("--threads")
        .arg("1");
    if let Some(ck) = &resume {
        cmd.arg("--resume")
            .arg(ck)
            .arg("--steps")
            .arg((entry.steps - origin.start_step).to_string());
    }
    eprintln!(
        "task {}: part-{k}, {} from step {} to {} (log: {})",
        entry.id,
        if resume.is_some() { "resumed" } else { "fresh" },
        origin.start_step,
        entry.steps,
        log_file.display()
    );
    let status = cmd
        .stdin(Stdio::null())
        .stdout(log.try_clone()?)
        .stderr(log)
        .status()
        .context("cannot start granshear run")?;
    if !status.success() {
        bail!(
            "task {}: granshear run failed ({status}); see {}",
            entry.id,
            log_file.display()
        );
    }
    Ok(())
}
