//! Steps several chapters read: the scene files (written from the copies built into the
//! binary, so a reproduction does not depend on where it is started), the DEM run of the thesis
//! cell, and its ensemble over seeds.

use std::fs;
use std::path::Path;

use anyhow::{Context, Result};

use super::Size;
use crate::commands::reproduce::step::Step;

/// The step that writes the scene files into `inputs/`.
pub const INPUTS: &str = "inputs";
/// The DEM run of `scenes/thesis-shear.toml`.
pub const RUN: &str = "dem/thesis-shear";
/// Its ensemble over seeds (`granshear sweep`).
pub const SWEEP: &str = "dem/ensemble";
/// The ensemble aggregated (`granshear aggregate`).
pub const AGGREGATE: &str = "dem/ensemble-results";

/// The thesis scene, as in `scenes/`.
const THESIS_SHEAR: &str = include_str!("../../../../../scenes/thesis-shear.toml");

/// The length of the thesis-cell run: past the plateau (t ~ 1500) for the full report, the
/// clusters' formation for the quick one.
pub fn run_time(size: Size) -> f64 {
    size.pick(300.0, 5000.0)
}

/// Start of the steady window read from the run.
pub fn steady_from(size: Size) -> f64 {
    size.pick(150.0, 2500.0)
}

/// Length of each ensemble member, and start of its steady window.
pub fn ensemble_times(size: Size) -> (f64, f64) {
    size.pick((60.0, 30.0), (2000.0, 1500.0))
}

/// Seeds of the ensemble.
pub fn ensemble_seeds(size: Size) -> usize {
    size.pick(4, 8)
}

fn write_inputs(dir: &Path) -> Result<()> {
    let write = |name: &str, text: &str| {
        let p = dir.join(name);
        fs::write(&p, text).with_context(|| format!("cannot write {}", p.display()))
    };
    write("thesis-shear.toml", THESIS_SHEAR)?;
    for size in [Size::Quick, Size::Full] {
        let (time, _) = ensemble_times(size);
        let seeds: Vec<String> = (1..=ensemble_seeds(size)).map(|s| s.to_string()).collect();
        write(
            &format!("ensemble-{}.toml", size.pick("quick", "full")),
            &format!(
                "# The thesis cell over seeds (granshear reproduce).\nbase = \"thesis-shear.toml\"\n\n[grid]\nseed = [{}]\n\"time.duration\" = [{time:.1}]\n",
                seeds.join(", ")
            ),
        )?;
    }
    Ok(())
}

/// The shared steps.
pub fn steps(size: Size) -> Vec<Step> {
    let time = run_time(size).to_string();
    let sweep_file = format!(
        "{{root}}/{INPUTS}/ensemble-{}.toml",
        size.pick("quick", "full")
    );
    let (len, from) = ensemble_times(size);
    let seeds = ensemble_seeds(size) as f64;
    // Costs: 5000 discs at ~1e8 particle-steps/s, 1232 steps per time unit.
    let cost = |t: f64| t * 1232.0 * 5000.0 / 1e8;
    vec![
        Step::internal(INPUTS, write_inputs),
        Step::command(
            RUN,
            &[
                "run",
                "{root}/inputs/thesis-shear.toml",
                "--time",
                &time,
                "--out",
                "{out}",
                "--checkpoint-wall",
                "0",
            ],
            cost(run_time(size)),
        )
        .after(INPUTS)
        .input("inputs/thesis-shear.toml"),
        Step::command(
            SWEEP,
            &["sweep", &sweep_file, "--out", "{out}/sweep"],
            cost(len) * seeds / 2.0,
        )
        .after(INPUTS)
        .input("inputs/thesis-shear.toml"),
        Step::command(
            AGGREGATE,
            &[
                "aggregate",
                &format!("{{root}}/{SWEEP}/sweep"),
                "--out",
                "{out}/agg",
                "--t-min",
                &from.to_string(),
            ],
            1.0,
        )
        .after(SWEEP),
    ]
}
