//! The SLURM job-array script of a sweep: `sbatch DIR/sweep.sbatch` runs task
//! `SLURM_ARRAY_TASK_ID` in each array task, through `granshear task` (so a requeued or
//! resubmitted array skips finished tasks and resumes interrupted ones).
//!
//! Resources per array task, the largest over the sweep's tasks:
//! - memory: the kernel's storage for the scene's capacity
//!   ([`Capacity::storage`](granshear_kernel::dem::Capacity::storage): 8 bytes per real, 4 per
//!   index), twice (the checkpoint copies the buffers at the end), plus [`BASE_MIB`] for the
//!   process, its output buffers and libraries;
//! - time: steps x particles / rate, the rate a single core reaches on the thesis scene
//!   ([`DEFAULT_RATE`], or the `--rate` measured with `granshear bench` on the cluster), times
//!   [`TIME_MARGIN`] (the clustered phase is slower than the dilute start, and cluster cores
//!   differ), plus ten minutes for start-up and output.

use std::path::Path;

use granshear_kernel::dem::{Frictional, Smooth};

use super::grid::Expanded;
use crate::scene::{ModelKind, Resolved};

/// Particle-steps per second of one core on the thesis scene: docs/PERFORMANCE.md measures
/// 1.55e8 for `granshear run` on the project's machine; 1e8 leaves room for slower cores.
pub const DEFAULT_RATE: f64 = 1.0e8;
/// Factor on the estimated run time in the time limit.
pub const TIME_MARGIN: f64 = 2.0;
/// Memory besides the kernel's buffers, MiB.
pub const BASE_MIB: u64 = 64;

/// Memory of one task in MiB (see the module doc).
pub fn memory_mib(r: &Resolved) -> u64 {
    let size = match r.model {
        ModelKind::Frictional => r.capacity.storage::<Frictional>(),
        ModelKind::Smooth => r.capacity.storage::<Smooth>(),
    };
    let bytes = 8 * size.reals as u64 + 4 * size.indices as u64;
    (2 * bytes).div_ceil(1 << 20) + BASE_MIB
}

/// The time limit of one task in seconds at `rate` particle-steps per second.
pub fn time_seconds(r: &Resolved, rate: f64) -> u64 {
    let steps = r.length.steps(r.scene.dt) as f64;
    (TIME_MARGIN * steps * r.scene.particles as f64 / rate).ceil() as u64 + 600
}

/// SLURM's `--time` format, days-hours:minutes:seconds.
pub fn slurm_time(seconds: u64) -> String {
    let (d, rest) = (seconds / 86_400, seconds % 86_400);
    format!(
        "{d}-{:02}:{:02}:{:02}",
        rest / 3600,
        (rest % 3600) / 60,
        rest % 60
    )
}

/// The sbatch script for the sweep in `dir` (absolute) run by the executable `exe` (absolute).
pub fn script(x: &Expanded, dir: &Path, exe: &Path, name: &str, rate: f64) -> String {
    let mem = x
        .tasks
        .iter()
        .map(|t| memory_mib(&t.resolved))
        .max()
        .unwrap_or(BASE_MIB);
    let time = x
        .tasks
        .iter()
        .map(|t| time_seconds(&t.resolved, rate))
        .max()
        .unwrap_or(600);
    let last = x.tasks.len().saturating_sub(1);
    let quote = |p: &Path| format!("'{}'", p.display().to_string().replace('\'', r"'\''"));
    format!(
        "#!/bin/bash
# The sweep {name}: {n} tasks, one per array index (written by `granshear sweep`).
# Submit with `sbatch {script}`. Each array task runs `granshear task` for its index, which
# skips a finished task and resumes an interrupted one, so the array can be resubmitted.
# Memory from the scene's capacities, time from {rate:.2e} particle-steps/s x {TIME_MARGIN}
# + 10 min (granshear sweep --rate sets the rate).
#SBATCH --job-name={name}
#SBATCH --array=0-{last}
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --mem={mem}M
#SBATCH --time={time}
#SBATCH --output={out}/slurm-%A_%a.out
set -euo pipefail
: \"${{SLURM_ARRAY_TASK_ID:?this script runs one array task: set SLURM_ARRAY_TASK_ID (sbatch does)}}\"
default_granshear={exe}
exec \"${{GRANSHEAR:-$default_granshear}}\" task {dir} \"$SLURM_ARRAY_TASK_ID\"
",
        n = x.tasks.len(),
        script = dir.join("sweep.sbatch").display(),
        time = slurm_time(time),
        out = dir.display(),
        exe = quote(exe),
        dir = quote(dir),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slurm_time_format() {
        assert_eq!(slurm_time(59), "0-00:00:59");
        assert_eq!(slurm_time(3 * 86_400 + 2 * 3600 + 61), "3-02:01:01");
    }
}
