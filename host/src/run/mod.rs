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
//! ([`simulate`] is generic over it).

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use anyhow::{anyhow, bail, Context, Result};
use clap::Args;
use granshear_kernel::dem::contacts::contact_stats;
use granshear_kernel::dem::error::StepError;
use granshear_kernel::dem::observe::{energies, ProfileSums};
use granshear_kernel::dem::stress::StressSums;
use granshear_kernel::dem::{Boundary, CapacityError, Frictional, Model, Parallel, Sim, Smooth};
use granshear_kernel::rng::Rng;
use indicatif::{ProgressBar, ProgressStyle};

use crate::output::checkpoint::Checkpoint;
use crate::output::dir::OutputDir;
use crate::output::dump::{Disc, DumpWriter, Frame};
use crate::scene::{self, Length, ModelKind, Resolved};
use crate::threads::Pool;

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

/// The columns of `energy.csv`.
pub const ENERGY_COLUMNS: [&str; 6] = [
    "t",
    "e_trans",
    "e_rot",
    "e_total",
    "wall_lo_ux",
    "wall_hi_ux",
];

/// The columns of `contacts.csv`.
pub const CONTACT_COLUMNS: [&str; 6] = [
    "t",
    "pairs",
    "wall_pairs",
    "in_contact",
    "binary",
    "sliding",
];

/// The length of `granshear` without arguments: the default scene for 500 time units
/// (0.6 M steps; about 19 s on a free core of the project's machine, docs/PERFORMANCE.md).
pub const DEFAULT_LENGTH: f64 = 500.0;

/// Options of `granshear run`.
#[derive(Debug, Args, Clone)]
pub struct RunArgs {
    /// The scene file (TOML; see scenes/ and the README's "Scene files").
    #[arg(value_name = "SCENE.toml")]
    pub scene: PathBuf,
    /// Results folder [default: runs/<scene name>].
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Run for this much simulated time instead of the scene's time.duration.
    #[arg(long, value_name = "T", conflicts_with = "steps")]
    pub time: Option<f64>,
    /// Run for this many steps instead of the scene's length.
    #[arg(long, value_name = "N")]
    pub steps: Option<u64>,
    /// Seed of the initial state instead of the scene's seed.
    #[arg(long, value_name = "S")]
    pub seed: Option<u64>,
    /// Overwrite the results of a previous run in the folder.
    #[arg(long)]
    pub force: bool,
    /// Force-computation threads. 1 runs the kernel's serial step; more run its
    /// parallel step on a thread pool. The results are bit-identical for any number (the same
    /// forces summed in the same order), so this changes only the speed.
    #[arg(long, value_name = "N", default_value_t = 1)]
    pub threads: usize,
    /// Skip the plots at the end (make them later with `granshear plot DIR`).
    #[arg(long)]
    pub no_plots: bool,
    /// Continue from a checkpoint (the `checkpoint.postcard` every run writes at its end)
    /// instead of a fresh start, for --time or --steps more, into a new results folder. The
    /// scene file must describe the checkpoint's scene; the run continues bit-identically.
    #[arg(long, value_name = "CHECKPOINT")]
    pub resume: Option<PathBuf>,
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

/// `granshear run SCENE.toml ...`.
pub fn run(args: &RunArgs) -> Result<Summary> {
    let mut r = scene::load(&args.scene)?;
    apply_overrides(&mut r, args)?;
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| Path::new("runs").join(&r.name));
    execute_from(
        &r,
        &out,
        args.force,
        args.threads,
        !args.no_plots,
        args.resume.as_deref(),
    )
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
    execute(&r, &out, false, 1, true)
}

fn apply_overrides(r: &mut Resolved, args: &RunArgs) -> Result<()> {
    if let Some(t) = args.time {
        if !(t.is_finite() && t > 0.0) {
            return Err(anyhow!(
                "--time {t}: must be a positive number of time units"
            ));
        }
        r.length = Length::Time(t);
    }
    if let Some(n) = args.steps {
        r.length = Length::Steps(n);
    }
    if let Some(s) = args.seed {
        r.seed = s;
    }
    if args.threads == 0 {
        return Err(anyhow!("--threads 0: must be at least 1"));
    }
    Ok(())
}

/// Runs a resolved scene into `out` from a fresh start.
pub fn execute(
    r: &Resolved,
    out: &Path,
    force: bool,
    threads: usize,
    plots: bool,
) -> Result<Summary> {
    execute_from(r, out, force, threads, plots, None)
}

/// Runs a resolved scene into `out`, from a fresh start or from the checkpoint `resume`.
pub fn execute_from(
    r: &Resolved,
    out: &Path,
    force: bool,
    threads: usize,
    plots: bool,
    resume: Option<&Path>,
) -> Result<Summary> {
    let dir = OutputDir::create(out, force)?;
    dir.claim(&RESULTS)?;
    std::fs::write(dir.file("scene.toml")?, r.to_toml())
        .with_context(|| format!("cannot write {}", out.join("scene.toml").display()))?;
    let summary = match r.model {
        ModelKind::Frictional => simulate::<Frictional>(r, &dir, threads, resume)?,
        ModelKind::Smooth => simulate::<Smooth>(r, &dir, threads, resume)?,
    };
    if plots {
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

/// The run loop for model `M`, its forces on `threads` threads (1: the serial step),
/// from a fresh start or from the checkpoint `resume`; ends by writing a checkpoint.
pub fn simulate<M: Model>(
    r: &Resolved,
    dir: &OutputDir,
    threads: usize,
    resume: Option<&Path>,
) -> Result<Summary> {
    let size = r.capacity.storage::<M>();
    let (mut reals, mut indices, resumed_clock) = match resume {
        Some(path) => {
            let ck = Checkpoint::load(path)?;
            if ck.model != M::NAME {
                bail!(
                    "{}: a {} checkpoint, but the scene's model is {}",
                    path.display(),
                    ck.model,
                    M::NAME
                );
            }
            if ck.scene != r.scene || ck.capacity != r.capacity {
                bail!(
                    "{}: the checkpoint's scene or capacity differs from scene {}: resume with the scene file the checkpoint was made with",
                    path.display(),
                    r.name
                );
            }
            (ck.reals, ck.indices, Some(ck.clock))
        }
        None => (vec![0.0f64; size.reals], vec![0u32; size.indices], None),
    };
    let parallel_size = Parallel::<f64>::storage(&r.capacity);
    let (mut preals, mut pindices) = if threads > 1 {
        (
            vec![0.0f64; parallel_size.reals],
            vec![0u32; parallel_size.indices],
        )
    } else {
        (Vec::new(), Vec::new())
    };
    let mut parallel = if threads > 1 {
        let pool = Pool::new(threads).map_err(|e| anyhow!(e))?;
        let par = Parallel::new(&r.capacity, &mut preals, &mut pindices, 4 * threads)
            .map_err(|e| anyhow!("parallel storage: {e}"))?;
        Some((pool, par))
    } else {
        None
    };
    let mut sim = match resumed_clock {
        Some(clock) => {
            Sim::<f64, M>::resume(&r.scene, &r.capacity, &mut reals, &mut indices, clock)
                .map_err(|e| anyhow!("checkpoint of scene {}: {e}", r.name))?
        }
        None => {
            let mut sim = Sim::<f64, M>::new(&r.scene, &r.capacity, &mut reals, &mut indices)
                .map_err(|e| anyhow!("scene {}: {e}", r.name))?;
            sim.randomize(&mut Rng::new(r.seed), r.temperature)
                .map_err(|e| scene::init_error(&r.name, e))?;
            sim
        }
    };

    let dt = r.scene.dt;
    let total = r.length.steps(dt);
    let o = &r.outputs;
    let (e_every, p_every, s_every, d_every) = (
        every(o.energy_interval, dt),
        every(o.profile_interval, dt),
        every(o.profile_sample_interval, dt),
        every(o.dump_interval, dt),
    );
    let mut w = Writers {
        energy: csv_writer(dir, "energy.csv", &ENERGY_COLUMNS)?,
        profiles: csv_writer(
            dir,
            "profiles.csv",
            &["t", "y", "nu", "ux", "uy", "theta", "omega", "theta_rot"],
        )?,
        stress: csv_writer(
            dir,
            "stress.csv",
            &[
                "t", "y", "pxx", "pxy", "pyx", "pyy", "pxx_kin", "pxy_kin", "pyy_kin",
            ],
        )?,
        contacts: csv_writer(dir, "contacts.csv", &CONTACT_COLUMNS)?,
        dump: DumpWriter::create(&dir.file("dump.lammpstrj")?)?,
    };
    let slabs = o.slabs;
    let mut profile_buffer = vec![0.0f64; ProfileSums::<f64>::buffer_len(slabs)];
    let mut sums = ProfileSums::from_buffer(&mut profile_buffer, slabs)
        .ok_or_else(|| anyhow!("profile storage for {slabs} slabs"))?;
    let mut stress_buffer = vec![0.0f64; StressSums::<f64>::buffer_len(slabs)];
    let mut stress = StressSums::from_buffer(&mut stress_buffer, slabs)
        .ok_or_else(|| anyhow!("stress storage for {slabs} slabs"))?;
    let mut coordination = vec![0u32; r.scene.discs()];
    let s = &r.scene;
    let i_over_m = s.inertia / s.mass;

    row(&mut w.energy, "energy.csv", &energy_row(&sim))?;
    w.energy.flush()?;
    contacts_row(&mut w.contacts, &sim, &mut coordination)?;
    w.dump.write(&frame(&sim))?;
    let mut progress = Progress::new(total, s.particles);
    let mut interval_start = sim.clock().time;
    let start = Instant::now();
    for step in 1..=total {
        let stepped = match &mut parallel {
            Some((pool, par)) => sim.step_parallel(par, pool),
            None => sim.step(),
        };
        stepped.map_err(|e| step_error(r, e, sim.clock().time))?;
        if step.is_multiple_of(s_every) {
            sums.accumulate(&sim);
            stress.accumulate(&sim);
        }
        if step.is_multiple_of(e_every) || step == total {
            let er = energy_row(&sim);
            row(&mut w.energy, "energy.csv", &er)?;
            w.energy.flush()?;
            contacts_row(&mut w.contacts, &sim, &mut coordination)?;
            progress.update(step, er[0], Some(er[3]));
        } else if step.is_multiple_of(2048) {
            progress.update(step, sim.clock().time, None);
        }
        if step.is_multiple_of(p_every) && sums.snapshots > 0 {
            let t_now = sim.clock().time;
            let t_mid = 0.5 * (interval_start + t_now);
            for k in 0..slabs {
                let sl = sums.slab(k, s.width, s.height, s.contact.diameter, i_over_m);
                row(
                    &mut w.profiles,
                    "profiles.csv",
                    &[
                        t_mid,
                        sl.y,
                        sl.nu,
                        sl.ux,
                        sl.uy,
                        sl.theta,
                        sl.omega,
                        sl.theta_rot,
                    ],
                )?;
            }
            w.profiles.flush()?;
            for k in 0..slabs {
                let p = stress.slab(k, s.width, s.height, s.mass);
                row(
                    &mut w.stress,
                    "stress.csv",
                    &[
                        t_mid,
                        p.y,
                        p.xx,
                        p.xy,
                        p.yx,
                        p.yy,
                        p.kinetic[0],
                        p.kinetic[1],
                        p.kinetic[2],
                    ],
                )?;
            }
            w.stress.flush()?;
            sums.clear();
            stress.clear();
            interval_start = t_now;
        }
        if step.is_multiple_of(d_every) || step == total {
            w.dump.write(&frame(&sim))?;
        }
    }
    progress.finish();
    let seconds = start.elapsed().as_secs_f64();
    // The last use of `sim`: its buffers are free for the checkpoint from here on.
    let clock = *sim.clock();
    Checkpoint::new(M::NAME, r.scene, r.capacity, clock, reals, indices)
        .save(&dir.file("checkpoint.postcard")?)?;
    Ok(Summary {
        steps: total,
        time: clock.time,
        seconds,
        particle_steps_per_second: s.particles as f64 * total as f64 / seconds.max(1e-9),
    })
}

mod progress;
mod rows;
#[cfg(test)]
mod tests;

use progress::{step_error, Progress};
use rows::{contacts_row, csv_writer, energy_row, every, frame, row, Writers};
