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

/// Steps every this many steps, at least 1.
fn every(interval: f64, dt: f64) -> u64 {
    ((interval / dt).round() as u64).max(1)
}

struct Writers {
    energy: csv::Writer<std::fs::File>,
    profiles: csv::Writer<std::fs::File>,
    stress: csv::Writer<std::fs::File>,
    contacts: csv::Writer<std::fs::File>,
    dump: DumpWriter,
}

fn csv_writer(dir: &OutputDir, name: &str, header: &[&str]) -> Result<csv::Writer<std::fs::File>> {
    let path = dir.file(name)?;
    let mut w = csv::Writer::from_path(&path)
        .with_context(|| format!("cannot create {}", path.display()))?;
    w.write_record(header)
        .with_context(|| format!("cannot write {}", path.display()))?;
    Ok(w)
}

fn row(w: &mut csv::Writer<std::fs::File>, name: &str, values: &[f64]) -> Result<()> {
    w.write_record(values.iter().map(|v| v.to_string()))
        .with_context(|| format!("cannot write {name}"))
}

/// The energy row of the current state.
fn energy_row<M: Model>(sim: &Sim<'_, f64, M>) -> [f64; 6] {
    let e = energies(sim);
    let c = sim.clock();
    let (lo, hi) = match sim.scene().boundary {
        Boundary::Walls(_) => (c.walls[0].u, c.walls[1].u),
        Boundary::LeesEdwards { speed } => (-speed, speed),
    };
    [c.time, e.translational, e.rotational, e.total(), lo, hi]
}

/// Writes the contact statistics of the current state (counts; `in_contact` of the particles).
fn contacts_row<M: Model>(
    w: &mut csv::Writer<std::fs::File>,
    sim: &Sim<'_, f64, M>,
    coordination: &mut [u32],
) -> Result<()> {
    let c = contact_stats(sim, coordination).map_err(|e| anyhow!("contact statistics: {e}"))?;
    let values = [c.pairs, c.wall_pairs, c.in_contact, c.binary, c.sliding].map(f64::from);
    let mut line = vec![sim.clock().time];
    line.extend(values);
    row(w, "contacts.csv", &line)?;
    w.flush().context("cannot write contacts.csv")
}

/// The dump frame of the current state: free discs by identity, then the wall discs.
fn frame<M: Model>(sim: &Sim<'_, f64, M>) -> Frame {
    let s = sim.scene();
    let p = sim.particles();
    let c = sim.clock();
    let mut discs: Vec<Disc> = (0..p.id.len())
        .map(|i| Disc {
            id: p.id[i],
            kind: 1,
            pos: p.pos[i],
            vel: p.vel[i],
            omega: p.spin.get(i).copied().unwrap_or(0.0),
        })
        .collect();
    discs.sort_by_key(|d| d.id);
    let (wall_pos, wall_vel) = sim.wall_discs();
    for (k, (&pos, &vel)) in wall_pos.iter().zip(wall_vel).enumerate() {
        discs.push(Disc {
            id: (s.particles + k) as u32,
            kind: 2,
            pos,
            vel,
            omega: 0.0,
        });
    }
    Frame {
        time: c.time,
        step: c.steps,
        width: s.width,
        height: s.height,
        periodic_y: matches!(s.boundary, Boundary::LeesEdwards { .. }),
        diameter: s.contact.diameter,
        discs,
    }
}

/// What the person running it sees: a bar on a terminal, log lines otherwise.
struct Progress {
    bar: Option<ProgressBar>,
    total: u64,
    start: Instant,
    last_log: Instant,
    particles: f64,
    /// The last total energy seen (shown between energy rows).
    energy: f64,
}

impl Progress {
    fn new(total: u64, particles: usize) -> Self {
        let bar = std::io::stderr().is_terminal().then(|| {
            let b = ProgressBar::new(total);
            b.set_style(
                ProgressStyle::with_template("{bar:30} {pos}/{len} steps  {msg}  ETA {eta}")
                    .unwrap_or_else(|_| ProgressStyle::default_bar()),
            );
            b
        });
        let now = Instant::now();
        Self {
            bar,
            total,
            start: now,
            last_log: now,
            particles: particles as f64,
            energy: f64::NAN,
        }
    }

    fn update(&mut self, step: u64, time: f64, e_total: Option<f64>) {
        if let Some(e) = e_total {
            self.energy = e;
        }
        let e_total = self.energy;
        let secs = self.start.elapsed().as_secs_f64().max(1e-9);
        let rate = self.particles * step as f64 / secs;
        match &self.bar {
            Some(b) => {
                b.set_position(step);
                b.set_message(format!(
                    "t = {time:.1}  E = {e_total:.4e}  {rate:.3e} particle-steps/s"
                ));
            }
            None => {
                if self.last_log.elapsed() >= Duration::from_secs(30) || step == self.total {
                    self.last_log = Instant::now();
                    let left = (self.total - step) as f64 * secs / step.max(1) as f64;
                    eprintln!(
                        "step {step}/{} ({:.1}%)  t = {time:.2}  E = {e_total:.5e}  {rate:.3e} particle-steps/s  ETA {:.0} s",
                        self.total,
                        100.0 * step as f64 / self.total.max(1) as f64,
                        left
                    );
                }
            }
        }
    }

    fn finish(&self) {
        if let Some(b) = &self.bar {
            b.finish();
        }
    }
}

/// The step error as an actionable message.
fn step_error(r: &Resolved, e: StepError, time: f64) -> anyhow::Error {
    let hint = match e {
        StepError::Capacity(CapacityError::Neighbours { .. }) => format!(
            "raise capacity.neighbours in the scene (now {})",
            r.capacity.neighbours
        ),
        StepError::NonFinite { .. } => "lower time.dt (or time.dt_over_tc)".to_string(),
        StepError::Escaped { .. } => {
            "a disc got through a wall: lower time.dt or check the wall parameters".to_string()
        }
        _ => String::new(),
    };
    anyhow!("the run stopped at t = {time:.4}: {e}; {hint}")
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::output::table::read_columns;

    const TINY: &str = r#"
name = "tiny"
seed = 3
[particles]
count = 200
temperature = 1.0
[box]
width = 30.0
height = 30.0
[time]
dt_over_tc = 0.02
duration = 3.0
[output]
energy_interval = 0.05
profile_interval = 1.0
profile_sample_interval = 0.1
slabs = 10
dump_interval = 1.0
"#;

    fn tmp(name: &str) -> PathBuf {
        let p = std::env::temp_dir().join(format!("granshear-run-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&p);
        p
    }

    #[test]
    fn a_run_resumed_from_its_checkpoint_ends_where_a_straight_run_ends() {
        let last_energy = |out: &Path| {
            let text = std::fs::read_to_string(out.join("energy.csv")).unwrap();
            text.lines().last().unwrap().to_string()
        };
        let r3 = scene::from_text("tiny.toml", TINY, "tiny").unwrap();
        let n = r3.length.steps(r3.scene.dt);
        let twice = TINY.replace("duration = 3.0", &format!("steps = {}", 2 * n));
        let r6 = scene::from_text("tiny.toml", &twice, "tiny").unwrap();
        let (straight, first, second) = (tmp("straight"), tmp("first"), tmp("second"));
        execute(&r6, &straight, false, 1, false).unwrap();
        execute(&r3, &first, false, 1, false).unwrap();
        // The same scene (dt, box, ...), n more steps from the checkpoint after n steps.
        let summary = execute_from(
            &r3,
            &second,
            false,
            1,
            false,
            Some(&first.join("checkpoint.postcard")),
        )
        .unwrap();
        assert_eq!(summary.steps, n);
        assert_eq!(last_energy(&second), last_energy(&straight));
        // A checkpoint of another scene is refused with a message.
        let other = scene::from_text(
            "tiny.toml",
            &TINY.replace("width = 30.0", "width = 31.0"),
            "tiny",
        )
        .unwrap();
        let err = execute_from(
            &other,
            &tmp("other"),
            false,
            1,
            false,
            Some(&first.join("checkpoint.postcard")),
        )
        .unwrap_err()
        .to_string();
        assert!(err.contains("differs from scene"), "{err}");
        for d in [straight, first, second] {
            std::fs::remove_dir_all(d).ok();
        }
    }

    #[test]
    fn one_two_and_three_threads_write_identical_results() {
        let r = scene::from_text("tiny.toml", TINY, "tiny").unwrap();
        let files = |threads: usize| {
            let out = tmp(&format!("threads{threads}"));
            execute(&r, &out, false, threads, false).unwrap();
            let read = |f: &str| std::fs::read(out.join(f)).unwrap();
            let all = (
                read("energy.csv"),
                read("profiles.csv"),
                read("dump.lammpstrj"),
                [read("stress.csv"), read("contacts.csv")],
            );
            std::fs::remove_dir_all(&out).ok();
            all
        };
        let one = files(1);
        assert!(one.0.len() > 100 && one.1.len() > 100);
        assert!(files(2) == one, "2 threads differ from 1");
        assert!(files(3) == one, "3 threads differ from 1");
    }

    #[test]
    fn a_tiny_scene_end_to_end() {
        let r = scene::from_text("tiny.toml", TINY, "tiny").unwrap();
        let out = tmp("e2e");
        let s = execute(&r, &out, false, 1, true).unwrap();
        assert_eq!(s.steps, r.length.steps(r.scene.dt));

        // headers exactly as documented
        let head = |f: &str| {
            std::fs::read_to_string(out.join(f))
                .unwrap()
                .lines()
                .next()
                .unwrap()
                .to_string()
        };
        assert_eq!(
            head("energy.csv"),
            "t,e_trans,e_rot,e_total,wall_lo_ux,wall_hi_ux"
        );
        assert_eq!(head("profiles.csv"), "t,y,nu,ux,uy,theta,omega,theta_rot");
        assert_eq!(
            head("stress.csv"),
            "t,y,pxx,pxy,pyx,pyy,pxx_kin,pxy_kin,pyy_kin"
        );
        assert_eq!(
            head("contacts.csv"),
            "t,pairs,wall_pairs,in_contact,binary,sliding"
        );

        // t = 0: a Maxwellian of theta = <|c|^2> = 1 has e_trans = N theta / 2 up to sampling
        // error (relative sd sqrt(1/N) for the 2N Gaussian components, mean removed), no spin,
        // walls at rest.
        let e = read_columns(&out.join("energy.csv"), &ENERGY_COLUMNS).unwrap();
        let n = 200.0;
        assert_eq!(e.get("t")[0], 0.0);
        let e0 = e.get("e_trans")[0];
        assert!(
            (e0 / (n * 0.5) - 1.0).abs() < 4.0 / n.sqrt(),
            "e_trans(0) = {e0}"
        );
        assert_eq!(e.get("e_rot")[0], 0.0);
        assert_eq!(e.get("wall_lo_ux")[0], 0.0);
        // walls relax at rate gamma_w = 10: at t = 3 they are at -+1 within e^-30 plus the kicks
        let last = e.rows() - 1;
        assert!((e.get("t")[last] - 3.0).abs() < r.scene.dt);
        assert!(
            (e.get("wall_lo_ux")[last] + 1.0).abs() < 1e-3,
            "{}",
            e.get("wall_lo_ux")[last]
        );
        assert!((e.get("wall_hi_ux")[last] - 1.0).abs() < 1e-3);
        // e_total = e_trans + e_rot; inelastic collisions start spinning the discs
        for k in 0..e.rows() {
            let sum = e.get("e_trans")[k] + e.get("e_rot")[k];
            assert!((e.get("e_total")[k] - sum).abs() <= 1e-12 * sum);
        }
        assert!(e.get("e_rot")[last] > 0.0);

        // profiles: 3 intervals of 10 slabs; the area fraction integrates to the disc count
        let p = read_columns(&out.join("profiles.csv"), &["t", "y", "nu"]).unwrap();
        assert_eq!(p.rows(), 30);
        assert!((p.get("t")[0] - 0.5).abs() < 0.01);
        let nu_mean: f64 = p.get("nu")[..10].iter().sum::<f64>() / 10.0;
        let expected = n * std::f64::consts::PI / 4.0 / (30.0 * 30.0);
        assert!(
            (nu_mean - expected).abs() < 1e-9 * expected,
            "{nu_mean} vs {expected}"
        );

        // stress: the same 3 x 10 rows; the pressure is positive and the kinetic part of P_xx
        // is part of the total (the contact virial of repulsive contacts adds to it).
        let st = read_columns(&out.join("stress.csv"), &["t", "pxx", "pyy", "pxx_kin"]).unwrap();
        assert_eq!(st.rows(), 30);
        assert_eq!(st.get("t"), p.get("t"));
        assert!((0..30).all(|k| st.get("pxx")[k] > 0.0 && st.get("pyy")[k] > 0.0));
        // contacts: one row per energy row; binary contacts are particle-particle contacts,
        // whose discs are in contact.
        let c = read_columns(
            &out.join("contacts.csv"),
            &["t", "pairs", "in_contact", "binary"],
        )
        .unwrap();
        assert_eq!(c.get("t"), e.get("t"));
        assert!((0..c.rows()).all(|k| {
            let (pairs, binary, touching) = (
                c.get("pairs")[k],
                c.get("binary")[k],
                c.get("in_contact")[k],
            );
            binary <= pairs && 2.0 * binary <= touching
        }));
        assert!(c.get("pairs").iter().sum::<f64>() > 0.0);

        // dump: frames at t = 0, 1, 2, 3, each with all discs and wall discs by identity
        let frames = crate::output::dump::read(&out.join("dump.lammpstrj")).unwrap();
        assert_eq!(frames.len(), 4);
        let nw = r.scene.wall_discs();
        assert_eq!(frames[0].discs.len(), 200 + 2 * nw);
        assert!(frames[3]
            .discs
            .iter()
            .take(200)
            .enumerate()
            .all(|(k, d)| d.id as usize == k));

        // plots
        for f in [
            "energy.svg",
            "spacetime-nu.svg",
            "spacetime-theta.svg",
            "profiles-late.svg",
            "stress-late.svg",
        ] {
            assert!(out.join(f).exists(), "{f}");
        }
        assert!(out.join("snapshots").read_dir().unwrap().count() >= 4);
        // the late stress profile (the last of the 3 intervals) and its summary lines
        let late = read_columns(&out.join("stress-late.csv"), &["y", "pyy"]).unwrap();
        assert_eq!(late.rows(), 10);
        let summary = std::fs::read_to_string(out.join("summary.txt")).unwrap();
        assert!(
            summary.contains("late stress") && summary.contains("% of the particles in contact")
        );

        // the results are protected
        let again = execute(&r, &out, false, 1, false).unwrap_err().to_string();
        assert!(
            again.contains("--force") && again.contains("scene.toml"),
            "{again}"
        );
        assert!(execute(&r, &out, true, 1, false).is_ok());
        // the resolved scene reads back to the same scene
        let back = scene::load(&out.join("scene.toml")).unwrap();
        assert_eq!(back.scene, r.scene);
        std::fs::remove_dir_all(&out).unwrap();
    }

    #[test]
    fn a_bad_scene_fails_before_anything_is_written() {
        let dir = tmp("bad");
        std::fs::create_dir_all(&dir).unwrap();
        let scene = dir.join("bad.toml");
        std::fs::write(&scene, "[contact]\nk_n = -1.0\n").unwrap();
        let out = dir.join("out");
        let args = RunArgs {
            scene: scene.clone(),
            out: Some(out.clone()),
            time: None,
            steps: None,
            seed: None,
            force: false,
            threads: 1,
            no_plots: true,
            resume: None,
        };
        let e = format!("{:#}", run(&args).unwrap_err());
        assert!(
            e.contains("bad.toml") && e.contains("line 2") && e.contains("contact.k_n"),
            "{e}"
        );
        assert!(!out.exists());
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn the_run_is_reproducible_from_its_seed() {
        let r = scene::from_text("tiny.toml", TINY, "tiny").unwrap();
        let mut r = r;
        r.length = Length::Steps(300);
        let (a, b) = (tmp("seed-a"), tmp("seed-b"));
        execute(&r, &a, false, 1, false).unwrap();
        execute(&r, &b, false, 1, false).unwrap();
        let read = |d: &Path| std::fs::read_to_string(d.join("energy.csv")).unwrap();
        assert_eq!(read(&a), read(&b));
        std::fs::remove_dir_all(&a).unwrap();
        std::fs::remove_dir_all(&b).unwrap();
    }
}
