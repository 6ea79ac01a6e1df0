//! `granshear bench`: particle-steps per second of the thesis scene for each model and
//! integrator, single-threaded, from a hot uniform start (the dilute phase).

use std::time::Instant;

use clap::Args;
use granshear_kernel::dem::observe::state_hash;
use granshear_kernel::dem::{
    Capacity, Frictional, Integrator, Model, Parallel, Scene, Sim, Smooth,
};
use granshear_kernel::rng::Rng;

use crate::threads::Pool;

/// Options of `granshear bench`.
#[derive(Debug, Args)]
pub struct BenchArgs {
    /// Steps to time per configuration.
    #[arg(long, default_value_t = 20_000, value_parser = crate::cli::limits::count::<u64>(0, 1_000_000_000, "steps per configuration"))]
    pub steps: u64,
    /// Neighbour-list skin (sigma units).
    #[arg(long, default_value_t = 0.25)]
    pub skin: f64,
    /// Initial temperature theta = <|c|^2>.
    #[arg(long, default_value_t = 1.0)]
    pub theta: f64,
    /// Box side (sigma units, at most 2000); the disc count is scaled with the area to keep
    /// the thesis's area fraction (5,000 discs at 180).
    #[arg(long, default_value_t = 180.0, value_parser = crate::cli::limits::real(0.0, 2000.0, "the disc count grows with its square"))]
    pub side: f64,
    /// Only this model.
    #[arg(long, value_enum)]
    pub model: Option<ModelArg>,
    /// Only this integrator.
    #[arg(long, value_enum)]
    pub integrator: Option<IntegratorArg>,
    /// Threads (0 = all cores): 1 times the serial step; N > 1 times the serial step, then the
    /// parallel step on 1 and on N threads (bit-identical results, the same hash).
    #[arg(long, default_value_t = 1)]
    pub threads: usize,
}

/// `--model`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ModelArg {
    /// Rotation, tangential spring, Coulomb friction.
    Frictional,
    /// No rotation, no tangential force.
    Smooth,
}

/// `--integrator`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum IntegratorArg {
    /// Adams-Bashforth-2 (the thesis's).
    Ab2,
    /// Velocity Verlet.
    Vv,
}

/// Runs the benchmark and prints one line per configuration: the serial step, and with
/// `--threads N` (N > 1) also the parallel step on 1 and on N threads, with their speed-ups.
pub fn run(args: &BenchArgs) -> Result<(), String> {
    let threads = crate::threads::count(args.threads).map_err(|e| format!("{e:#}"))?;
    let mut steppers = vec![Stepper::Serial];
    if threads > 1 {
        steppers.extend([Stepper::Parallel(1), Stepper::Parallel(threads)]);
    }
    for (integrator, arg, name) in [
        (Integrator::AdamsBashforth2, IntegratorArg::Ab2, "ab2"),
        (Integrator::VelocityVerlet, IntegratorArg::Vv, "vv"),
    ] {
        if args.integrator.is_some_and(|i| i != arg) {
            continue;
        }
        for (model, run) in [
            (ModelArg::Frictional, one::<Frictional> as OneFn),
            (ModelArg::Smooth, one::<Smooth> as OneFn),
        ] {
            if args.model.is_some_and(|m| m != model) {
                continue;
            }
            let mut serial = None;
            for &stepper in &steppers {
                let rate = run(args, stepper, integrator, name, serial)?;
                serial = serial.or(Some(rate));
            }
        }
    }
    Ok(())
}

/// The serial step, or the parallel step on a pool of this many threads.
#[derive(Clone, Copy, Debug)]
enum Stepper {
    Serial,
    Parallel(usize),
}

type OneFn = fn(&BenchArgs, Stepper, Integrator, &str, Option<f64>) -> Result<f64, String>;

/// Times one configuration from the seeded start and prints its line; returns the rate.
fn one<M: Model>(
    args: &BenchArgs,
    stepper: Stepper,
    integrator: Integrator,
    name: &str,
    serial: Option<f64>,
) -> Result<f64, String> {
    let mut scene = Scene::<f64>::thesis();
    scene.integrator = integrator;
    scene.skin = args.skin;
    let scale = args.side / scene.width;
    scene.particles = (scene.particles as f64 * scale * scale).round() as usize;
    scene.width = args.side;
    scene.height = args.side;
    let cells = ((args.side + 20.0) * (args.side + 20.0)) as usize;
    let cap = Capacity::new(scene.discs(), 24, cells);
    let size = cap.storage::<M>();
    let mut reals = vec![0.0; size.reals];
    let mut indices = vec![0; size.indices];
    let mut sim = Sim::<f64, M>::new(&scene, &cap, &mut reals, &mut indices)
        .map_err(|e| format!("bench scene: {e}"))?;
    sim.randomize(&mut Rng::new(1), args.theta)
        .map_err(|e| format!("bench initial state: {e}"))?;
    let threads = match stepper {
        Stepper::Serial => 0,
        Stepper::Parallel(t) => t,
    };
    let cross = Parallel::<f64>::room_for(&scene, threads);
    let parallel_size = Parallel::<f64>::storage(&cap, cross);
    let (mut pr, mut pi) = match stepper {
        Stepper::Serial => (Vec::new(), Vec::new()),
        Stepper::Parallel(_) => (
            vec![0.0; parallel_size.reals],
            vec![0; parallel_size.indices],
        ),
    };
    let mut parallel = match stepper {
        Stepper::Serial => None,
        Stepper::Parallel(t) => {
            let pool = Pool::new(t)?;
            let par = Parallel::new(&cap, cross, &mut pr, &mut pi, t)
                .map_err(|e| format!("bench parallel storage: {e}"))?;
            Some((pool, par))
        }
    };
    let start = Instant::now();
    let mut contacts = 0u64;
    for _ in 0..args.steps {
        let report = match &mut parallel {
            Some((pool, par)) => sim.step_parallel(par, pool),
            None => sim.step(),
        };
        contacts += u64::from(report.map_err(|e| format!("bench step: {e}"))?.contacts);
    }
    let secs = start.elapsed().as_secs_f64();
    let rate = scene.particles as f64 * args.steps as f64 / secs;
    let label = match stepper {
        Stepper::Serial => String::new(),
        Stepper::Parallel(1) => " (parallel step, 1 thread)".to_string(),
        Stepper::Parallel(t) => format!(" ({t} threads)"),
    };
    let speedup = match (stepper, serial) {
        (Stepper::Parallel(_), Some(s)) => format!(", {:.2}x the serial step", rate / s),
        _ => String::new(),
    };
    let strips = match &parallel {
        Some((_, par)) => format!(", {} strips", par.strips()),
        None => String::new(),
    };
    println!(
        "{} {name}{label}: particle-steps/s: {rate:.4e}  ({} steps in {secs:.2} s, {} rebuilds, {:.1} contacts/step{strips}, hash {:#018x}{speedup})",
        M::NAME,
        args.steps,
        sim.clock().rebuilds,
        contacts as f64 / args.steps as f64,
        state_hash(&sim)
    );
    Ok(rate)
}
