//! `granshear run`: a scene from its file to its results folder.
//!
//! The run loop steps the kernel's [`Sim`] and, on step counts derived from the scene's output
//! intervals (interval / dt, rounded), writes
//!
//! - `energy.csv` `t,e_trans,e_rot,e_total,wall_lo_ux,wall_hi_ux` (totals over the free discs;
//!   for Lees-Edwards the wall columns hold the image velocities -+speed),
//! - `profiles.csv` `t,y,nu,ux,uy,theta,omega,theta_rot`: for each profile interval, the
//!   kernel's [`ProfileSums`] over the snapshots taken every profile sample interval inside it
//!   (pooled, LAMMPS's `ave/chunk norm all`), one row per slab, t the interval's midpoint,
//! - `stress.csv` `t,y,pxx,pxy,pyx,pyy,pxx_kin,pxy_kin,pyy_kin`: the kernel's [`StressSums`]
//!   (pressure tensor, kinetic + contact virial, positive in compression) over the same
//!   snapshots and slabs as the profiles,
//! - `contacts.csv` `t,pairs,wall_pairs,in_contact,binary,sliding`: the kernel's
//!   [`contact_stats`] at every energy row,
//! - `dump.lammpstrj`: a particle frame at t = 0, every dump interval and at the end,
//!
//! streaming and flushed as it goes (a run in progress can be plotted with `granshear plot`).
//! At the end it draws the plots (see [`crate::plot`]). The model is dispatched once, at the top
//! ([`drive::simulate`] is generic over it).
//!
//! A run writes `checkpoint.postcard` ([`crate::output::checkpoint`]) at its start, every
//! `--checkpoint-every` simulated time and/or `--checkpoint-wall` seconds, when SIGINT or
//! SIGTERM arrives (after the step in progress; then it exits with status 128 + the signal's
//! number and says how to resume) and at its end. `--resume RUN` ([`resume`]) continues from
//! it bit-identically: the output files are cut back to their lengths at the checkpoint and
//! appended to, as if the run had never stopped.

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use anyhow::{anyhow, bail, Context, Result};
use clap::Args;
use granshear_kernel::dem::contacts::contact_stats;
use granshear_kernel::dem::error::StepError;
use granshear_kernel::dem::observe::{energies, ProfileSums};
use granshear_kernel::dem::stress::StressSums;
use granshear_kernel::dem::{
    Boundary, CapacityError, ContactLaw, Frictional, Model, Parallel, Scene, Sim, Smooth,
};
use granshear_kernel::rng::Rng;
use indicatif::{ProgressBar, ProgressStyle};

use crate::output::dir::OutputDir;
use crate::output::dump::{Disc, DumpWriter, Frame};
use crate::scene::{self, Length, ModelKind, Resolved};
use crate::threads::Pool;

/// Every file and folder a run writes: [`RESULTS`], the plots, the checkpoint's temporary file.
pub fn outputs() -> Vec<&'static str> {
    RESULTS
        .iter()
        .chain(&crate::plot::OUTPUTS)
        .chain(&["checkpoint.tmp"])
        .copied()
        .collect()
}

/// The files a run writes (besides the plots), refused if present unless `--force`.
pub const RESULTS: [&str; 7] = [
    "scene.toml",
    "energy.csv",
    "profiles.csv",
    "stress.csv",
    "contacts.csv",
    "dump.lammpstrj",
    "checkpoint.postcard",
];

/// The length of `granshear` without arguments: the default scene for 500 time units
/// (0.6 M steps; about 19 s on a free core of the project's machine, docs/PERFORMANCE.md).
pub const DEFAULT_LENGTH: f64 = 500.0;

/// Options of `granshear run`.
#[derive(Debug, Args, Clone)]
pub struct RunArgs {
    /// The scene file (TOML; see scenes/ and the README's "Scene files"). Optional with
    /// --resume (the checkpoint holds the scene); if given there, it must describe the same
    /// scene, and every field that differs is named.
    #[arg(value_name = "SCENE.toml", required_unless_present = "resume")]
    pub scene: Option<PathBuf>,
    /// Results folder [default: runs/<scene name>; with --resume, the run's own folder].
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Run for this much simulated time instead of the scene's time.duration (with --resume:
    /// this much more after the checkpoint).
    #[arg(
        long,
        value_name = "T",
        conflicts_with = "steps",
        allow_hyphen_values = true
    )]
    pub time: Option<f64>,
    /// Run for this many steps instead of the scene's length (with --resume: this many more
    /// after the checkpoint).
    #[arg(long, value_name = "N", allow_hyphen_values = true, value_parser = crate::cli::limits::at_least(1))]
    pub steps: Option<u64>,
    /// Seed of the initial state instead of the scene's seed.
    #[arg(long, value_name = "S", conflicts_with = "resume")]
    pub seed: Option<u64>,
    /// Overwrite the results of a previous run in the folder (and remove its files that this
    /// run would not write again, such as old snapshots).
    #[arg(long)]
    pub force: bool,
    /// Threads: auto (or 0) for all cores, N for N in all. 1 runs the kernel's serial step;
    /// more run its parallel step. Without the option: all cores from 2,000 discs on, else 1
    /// (printed). The results are bit-identical for any number (the same forces summed in the
    /// same order), so this changes only the speed.
    #[arg(long, value_name = "N", value_parser = crate::threads::parse)]
    pub threads: Option<usize>,
    /// Skip the plots at the end (make them later with `granshear plot DIR`).
    #[arg(long)]
    pub no_plots: bool,
    /// Continue an interrupted or finished run from its checkpoint: RUN is its results folder
    /// (or its checkpoint.postcard). Without --out the run continues in its own folder, its
    /// files cut back to the checkpoint and appended to; with --out NEW, NEW receives a copy of
    /// the run up to the checkpoint and the continuation. Without --time/--steps the run goes
    /// on to its planned end. The continuation is bit-identical to a run that never stopped.
    #[arg(long, value_name = "RUN")]
    pub resume: Option<PathBuf>,
    /// Write a checkpoint every T units of simulated time (besides --checkpoint-wall).
    #[arg(long, value_name = "T", allow_hyphen_values = true)]
    pub checkpoint_every: Option<f64>,
    /// Write a checkpoint every S seconds of wall-clock time (0: never; the checkpoints at the
    /// start, the end and on SIGINT/SIGTERM are always written).
    #[arg(long, value_name = "S", default_value_t = DEFAULT_CHECKPOINT_WALL, allow_hyphen_values = true)]
    pub checkpoint_wall: f64,
}

/// Seconds of wall-clock time between checkpoints unless `--checkpoint-wall` says otherwise:
/// at most five minutes of a run are lost to `kill -9` or a power cut.
pub const DEFAULT_CHECKPOINT_WALL: f64 = 300.0;

/// When a run writes checkpoints, besides its start, its end and a signal.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Schedule {
    /// Every this much simulated time.
    pub every_time: Option<f64>,
    /// Every this long in wall-clock time.
    pub every_wall: Option<Duration>,
}

impl Default for Schedule {
    fn default() -> Self {
        Self {
            every_time: None,
            every_wall: Some(Duration::from_secs_f64(DEFAULT_CHECKPOINT_WALL)),
        }
    }
}

impl Schedule {
    /// The schedule of the command line, checked.
    pub fn from_args(args: &RunArgs) -> Result<Self> {
        let every_time = match args.checkpoint_every {
            Some(t) if !(t.is_finite() && t > 0.0) => {
                bail!("--checkpoint-every {t}: must be a positive number of time units")
            }
            t => t,
        };
        let w = args.checkpoint_wall;
        if !(w.is_finite() && w >= 0.0) {
            bail!("--checkpoint-wall {w}: must be a number of seconds >= 0 (0: never)");
        }
        Ok(Self {
            every_time,
            every_wall: (w > 0.0).then(|| Duration::from_secs_f64(w)),
        })
    }
}

/// How a run is carried out (everything but the scene and the folder).
#[derive(Debug, Clone, Copy)]
pub struct Options {
    /// Overwrite an earlier run's results.
    pub force: bool,
    /// Force-computation threads (>= 1; None: chosen by the scene's size).
    pub threads: Option<usize>,
    /// Draw the plots at the end.
    pub plots: bool,
    /// When to write checkpoints.
    pub checkpoints: Schedule,
}

/// What a finished run measured.
#[derive(Debug, Clone)]
pub struct Summary {
    /// Steps taken.
    pub steps: u64,
    /// Simulated time reached.
    pub time: f64,
    /// Wall-clock seconds of the stepping.
    pub seconds: f64,
    /// Free-disc steps per wall-clock second.
    pub particle_steps_per_second: f64,
}

/// `granshear run SCENE.toml ...` and `granshear run --resume RUN ...`.
pub fn run(args: &RunArgs) -> Result<Summary> {
    let opts = Options {
        force: args.force,
        threads: args.threads.map(crate::threads::count).transpose()?,
        plots: !args.no_plots,
        checkpoints: Schedule::from_args(args)?,
    };
    if let Some(from) = &args.resume {
        return resume::resume(from, args, &opts);
    }
    let Some(path) = &args.scene else {
        bail!("granshear run needs a scene file (or --resume RUN)");
    };
    let mut r = scene::load(path)?;
    apply_overrides(&mut r, args)?;
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| Path::new("runs").join(&r.name));
    execute_with(&r, &out, &opts)
}

/// `granshear` without arguments: the embedded thesis-shear scene for [`DEFAULT_LENGTH`] into
/// the first free folder runs/thesis-shear-default[-N].
pub fn run_default() -> Result<Summary> {
    let mut r = scene::from_text(
        "scenes/thesis-shear.toml (built in)",
        scene::THESIS_SHEAR,
        "thesis-shear",
    )?;
    r.length = Length::Time(DEFAULT_LENGTH);
    let base = Path::new("runs").join(format!("{}-default", r.name));
    let mut out = base.clone();
    let mut k = 2;
    while out.exists() {
        out = PathBuf::from(format!("{}-{k}", base.display()));
        k += 1;
    }
    eprintln!(
        "granshear: no subcommand given: running the default scene (thesis-shear, {DEFAULT_LENGTH} time units) into {}; see `granshear --help`",
        out.display()
    );
    execute(&r, &out, false, None, true)
}

fn apply_overrides(r: &mut Resolved, args: &RunArgs) -> Result<()> {
    if let Some(length) = length_override(args)? {
        r.length = length;
    }
    if let Some(s) = args.seed {
        r.seed = s;
    }
    Ok(())
}

/// The length --time or --steps asks for, checked.
fn length_override(args: &RunArgs) -> Result<Option<Length>> {
    if let Some(t) = args.time {
        if !(t.is_finite() && t > 0.0) {
            bail!("--time {t}: must be a positive number of time units");
        }
        return Ok(Some(Length::Time(t)));
    }
    Ok(args.steps.map(Length::Steps))
}

/// Runs a resolved scene into `out` from a fresh start, with the default checkpoint schedule,
/// on `threads` threads (None: chosen by the scene's size).
pub fn execute(
    r: &Resolved,
    out: &Path,
    force: bool,
    threads: Option<usize>,
    plots: bool,
) -> Result<Summary> {
    let opts = Options {
        force,
        threads,
        plots,
        checkpoints: Schedule::default(),
    };
    execute_with(r, out, &opts)
}

/// Runs a resolved scene into `out` from a fresh start.
pub fn execute_with(r: &Resolved, out: &Path, opts: &Options) -> Result<Summary> {
    let dir = OutputDir::prepare(out, opts.force, &outputs()).map_err(|e| {
        if out.join("checkpoint.postcard").exists() {
            anyhow!(
                "{e:#}; or continue the run there with `granshear run --resume {}`",
                out.display()
            )
        } else {
            e
        }
    })?;
    write_scene(&dir, r)?;
    // A Hertz-Mindlin run writes no checkpoints: their format holds the linear law's scene.
    let summary = match (r.model, r.hertz_scene()) {
        (ModelKind::Frictional, None) => {
            drive::simulate::<Frictional, _>(r, &r.scene, &dir, opts, None)?
        }
        (ModelKind::Smooth, None) => drive::simulate::<Smooth, _>(r, &r.scene, &dir, opts, None)?,
        (ModelKind::Frictional, Some(h)) => {
            drive::simulate::<Frictional, _>(r, &h, &dir, opts, None)?
        }
        (ModelKind::Smooth, Some(h)) => drive::simulate::<Smooth, _>(r, &h, &dir, opts, None)?,
    };
    finish(out, opts, summary)
}

/// The resolved scene into the folder's scene.toml.
fn write_scene(dir: &OutputDir, r: &Resolved) -> Result<()> {
    let path = dir.file("scene.toml")?;
    std::fs::write(&path, r.to_toml()).with_context(|| format!("cannot write {}", path.display()))
}

/// The plots and the closing line of a finished run.
fn finish(out: &Path, opts: &Options, summary: Summary) -> Result<Summary> {
    if opts.plots {
        crate::plot::all(out).context("making the plots")?;
    }
    eprintln!(
        "done: {} steps to t = {:.2} in {:.1} s ({:.3e} particle-steps/s); results in {}",
        summary.steps,
        summary.time,
        summary.seconds,
        summary.particle_steps_per_second,
        out.display()
    );
    Ok(summary)
}

mod drive;
mod interrupt;
mod progress;
mod record;
mod resume;
mod rows;
#[cfg(test)]
mod tests;

pub use interrupt::Interrupted;
use progress::{step_error, Progress};
use rows::{contacts_row, energy_row, every, frame, row};
