//! `granshear aggregate DIR --out DIR2`: a sweep's finished runs as ensembles with error bars.
//!
//! Tasks whose overrides differ only in `seed` form a group (an ensemble). Each run is measured
//! over its steady window t >= t_min ([`measure`]), each time mean with its block-average error
//! ([`stats`], the block length chosen from the series' autocorrelation and written beside it).
//! Per group, DIR2/<group>/ gets the ensemble means with their standard errors across the seeds
//! ([`report`]): energy.csv and energy.svg against t, profiles.csv and profile-*.svg against y
//! (nu, u_x, theta, omega, P_xx, P_xy, P_yy), runs.csv (every run's numbers). DIR2/summary.md
//! has every group's table (plateau energy, bulk stresses, contact statistics, the plateau and
//! merger times), and DIR2/table-<key>.md one row per group for each swept parameter.

pub mod measure;
pub mod read;
pub mod report;
pub mod stats;

use std::collections::BTreeMap;
use std::fmt::Write;
use std::path::PathBuf;

use anyhow::{bail, Context, Result};
use clap::Args;
use toml::Value;

use crate::commands::sweep::manifest::Manifest;
use crate::output::dir::OutputDir;
use measure::Measured;

/// Options of `granshear aggregate`.
#[derive(Debug, Args, Clone)]
pub struct AggregateArgs {
    /// The sweep folder (written by `granshear sweep`).
    #[arg(value_name = "DIR")]
    pub dir: PathBuf,
    /// The folder for the ensemble results.
    #[arg(long, value_name = "DIR2")]
    pub out: PathBuf,
    /// Start of the steady window (time units) [default: half the shortest run].
    #[arg(long, value_name = "T")]
    pub t_min: Option<f64>,
    /// Overwrite the results of a previous aggregation in DIR2.
    #[arg(long)]
    pub force: bool,
}

/// The label of a group: its overrides other than the seed, those keys that take more than one
/// value in the sweep ("" if none).
fn label(overrides: &toml::Table, varying: &[String]) -> String {
    overrides
        .iter()
        .filter(|(k, _)| *k != "seed" && varying.contains(k))
        .map(|(k, v)| format!("{k} = {v}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// A folder name for a group label.
fn folder(label: &str) -> String {
    if label.is_empty() {
        return "ensemble".into();
    }
    label
        .chars()
        .filter(|c| *c != ' ')
        .map(|c| {
            if c.is_ascii_alphanumeric() || ".=-".contains(c) {
                c
            } else {
                '_'
            }
        })
        .collect()
}

/// `granshear aggregate DIR --out DIR2 [--t-min T]`.
pub fn run(args: &AggregateArgs) -> Result<()> {
    let manifest = Manifest::load(&args.dir)?;
    let out = OutputDir::create(&args.out, args.force)?;
    out.claim(&["summary.md"])?;
    let varying: Vec<String> = manifest
        .keys
        .iter()
        .filter(|k| {
            let mut seen: Vec<&Value> = Vec::new();
            for t in &manifest.tasks {
                if let Some(v) = t.overrides.get(*k) {
                    if !seen.contains(&v) {
                        seen.push(v);
                    }
                }
            }
            seen.len() > 1
        })
        .cloned()
        .collect();
    let mut runs = Vec::new();
    let mut missing = Vec::new();
    for entry in &manifest.tasks {
        match read::run(&args.dir, entry)? {
            Some(r) => runs.push((entry, r)),
            None => missing.push(entry.id),
        }
    }
    if runs.is_empty() {
        bail!("{}: no task has finished yet", args.dir.display());
    }
    let t_min = args.t_min.unwrap_or_else(|| {
        0.5 * runs
            .iter()
            .map(|(_, r)| r.energy.get("t").last().copied().unwrap_or(0.0))
            .fold(f64::INFINITY, f64::min)
    });
    if !t_min.is_finite() {
        bail!("--t-min {t_min}: must be a number of time units");
    }
    let mut groups: BTreeMap<String, Vec<Measured>> = BTreeMap::new();
    for (entry, r) in &runs {
        let m = measure::measure(r, t_min).with_context(|| format!("task {}", entry.id))?;
        groups
            .entry(label(&entry.overrides, &varying))
            .or_default()
            .push(m);
    }
    let mut summary = format!(
        "# Ensembles of {}\n\n{} finished tasks of {} in {}, groups (tasks that differ only by seed): {}. Errors: SE = standard error of the mean over the seeds; the errors within each run (time noise) are block-average errors with blocks of 5 integrated autocorrelation times tau_int, or, marked (tau), sqrt(tau_int s^2 / n) where the window holds fewer than {} such blocks.\n\n",
        manifest.base,
        runs.len(),
        manifest.tasks.len(),
        args.dir.display(),
        groups.len(),
        stats::MIN_BLOCKS
    );
    if !missing.is_empty() {
        let _ = writeln!(summary, "Not finished (left out): tasks {missing:?}.\n");
    }
    let mut rows: Vec<(String, Vec<report::Scalar>, usize)> = Vec::new();
    for (label, members) in &groups {
        let shown = if label.is_empty() { "all tasks" } else { label };
        summary.push_str(&report::write(
            &out.path().join(folder(label)),
            args.force,
            shown,
            members,
            t_min,
        )?);
        summary.push('\n');
        rows.push((label.clone(), report::scalars(members), members.len()));
    }
    std::fs::write(out.file("summary.md")?, &summary)?;
    for key in varying.iter().filter(|k| *k != "seed") {
        let mut t = format!("# {key}\n\n| group | runs |");
        for q in &rows[0].1 {
            let _ = write!(t, " {} |", q.name);
        }
        t.push_str("\n| --- | --- |");
        t.push_str(&" --- |".repeat(rows[0].1.len()));
        t.push('\n');
        for (label, scalars, n) in &rows {
            let _ = write!(t, "| {label} | {n} |");
            for q in scalars {
                let _ = write!(t, " {} |", report::pm(&q.ensemble));
            }
            t.push('\n');
        }
        std::fs::write(out.file(&format!("table-{}.md", folder(key)))?, t)?;
    }
    print!("{summary}");
    eprintln!("aggregate: results in {}", out.path().display());
    Ok(())
}
