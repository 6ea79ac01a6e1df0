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
    /// Box side (sigma units, at most 10,000); the disc count is scaled with the area to keep
    /// the thesis's area fraction (5,000 discs at 180; 1e6 at 2,546; 1e7 at 8,050).
    #[arg(long, default_value_t = 180.0, value_parser = crate::cli::limits::real(0.0, 10000.0, "the disc count grows with its square: 1.5e7 discs at 10,000"))]
    pub side: f64,
    /// Time every configuration this many times, alternating, and report each one's fastest
    /// run with the range of all (on a shared machine the fastest is the least disturbed).
    #[arg(long, default_value_t = 1, value_parser = crate::cli::limits::count::<u32>(1, 100, "repetitions"))]
    pub repeat: u32,
    /// Only this model.
    #[arg(long, value_enum)]
    pub model: Option<ModelArg>,
    /// Only this integrator.
    #[arg(long, value_enum)]
    pub integrator: Option<IntegratorArg>,
    /// Threads (0 = all cores): 1 times the serial step; N > 1 times the serial step, then the
    /// parallel step on 1 and on N threads (bit-identical results, the same hash).
    #[arg(long, default_value_t = 1, value_parser = crate::threads::parse)]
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
            let mut timings = vec![Vec::new(); steppers.len()];
            for _ in 0..args.repeat {
                for (&stepper, times) in steppers.iter().zip(&mut timings) {
                    times.push(run(args, stepper, integrator)?);
                }
            }
            let serial = timings[0].iter().map(|t| t.rate).fold(0.0, f64::max);
            for (&stepper, times) in steppers.iter().zip(&timings) {
                report(args, stepper, name, times, serial);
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

type OneFn = fn(&BenchArgs, Stepper, Integrator) -> Result<Timing, String>;

/// One timed run of a configuration.
#[derive(Clone, Debug)]
struct Timing {
    model: &'static str,
    particles: usize,
    rate: f64,
    seconds: f64,
    /// Seconds in the steps that rebuilt the neighbour list.
    rebuild_seconds: f64,
    rebuilds: u64,
    contacts: u64,
    strips: usize,
    bytes: usize,
    /// The process's resident memory at the end of the run (Linux), the buffers' touched part.
    resident: Option<usize>,
    hash: u64,
}

/// The process's resident set size in bytes (VmRSS of /proc/self/status; None elsewhere).
fn resident_bytes() -> Option<usize> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmRSS:"))?;
    let kb: usize = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024)
}

/// Times one configuration from the seeded start.
fn one<M: Model>(
    args: &BenchArgs,
    stepper: Stepper,
    integrator: Integrator,
) -> Result<Timing, String> {
    let mut scene = Scene::<f64>::thesis();
    scene.integrator = integrator;
    scene.skin = args.skin;
    let scale = args.side / scene.width;
    scene.particles = (scene.particles as f64 * scale * scale).round() as usize;
    scene.width = args.side;
    scene.height = args.side;
    // The grid has cells at least a cutoff wide over the box and the walls' margin.
    let across = ((args.side + 20.0) / (1.0 + args.skin)).ceil() as usize;
    let cells = across * across;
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
    let mut rebuild_seconds = 0.0;
    for _ in 0..args.steps {
        let before = Instant::now();
        let report = match &mut parallel {
            Some((pool, par)) => sim.step_parallel(par, pool),
            None => sim.step(),
        }
        .map_err(|e| format!("bench step: {e}"))?;
        if report.rebuilt {
            rebuild_seconds += before.elapsed().as_secs_f64();
        }
        contacts += u64::from(report.contacts);
    }
    let seconds = start.elapsed().as_secs_f64();
    let bytes = size.reals * 8
        + size.indices * 4
        + if parallel.is_some() {
            parallel_size.reals * 8 + parallel_size.indices * 4
        } else {
            0
        };
    Ok(Timing {
        model: M::NAME,
        particles: scene.particles,
        rate: scene.particles as f64 * args.steps as f64 / seconds,
        seconds,
        rebuild_seconds,
        rebuilds: sim.clock().rebuilds,
        contacts,
        strips: parallel.as_ref().map_or(0, |(_, par)| par.strips()),
        bytes,
        resident: resident_bytes(),
        hash: state_hash(&sim),
    })
}

/// Prints a configuration's line: its fastest run, with the range of all when repeated.
fn report(args: &BenchArgs, stepper: Stepper, name: &str, times: &[Timing], serial: f64) {
    let Some(best) = times.iter().max_by(|a, b| a.rate.total_cmp(&b.rate)) else {
        return;
    };
    let slowest = times.iter().map(|t| t.rate).fold(f64::INFINITY, f64::min);
    let label = match stepper {
        Stepper::Serial => String::new(),
        Stepper::Parallel(1) => " (parallel step, 1 thread)".to_string(),
        Stepper::Parallel(t) => format!(" ({t} threads)"),
    };
    let speedup = match stepper {
        Stepper::Parallel(_) => format!(", {:.2}x the serial step", best.rate / serial),
        Stepper::Serial => String::new(),
    };
    let strips = match stepper {
        Stepper::Parallel(_) => format!(", {} strips", best.strips),
        Stepper::Serial => String::new(),
    };
    let resident = best.resident.map_or(String::new(), |r| {
        format!(
            ", {:.0} resident (the process)",
            r as f64 / best.particles as f64
        )
    });
    let range = if times.len() > 1 {
        format!(" (fastest of {}; slowest {slowest:.4e})", times.len())
    } else {
        String::new()
    };
    println!(
        "{} {name}{label}: particle-steps/s: {:.4e}{range}  ({} discs, {} steps in {:.2} s, {} rebuilds taking {:.1}% of the time, {:.1} contacts/step{strips}, {:.0} bytes/disc allocated{resident}, hash {:#018x}{speedup})",
        best.model,
        best.rate,
        best.particles,
        args.steps,
        best.seconds,
        best.rebuilds,
        100.0 * best.rebuild_seconds / best.seconds,
        best.contacts as f64 / args.steps as f64,
        best.bytes as f64 / best.particles as f64,
        best.hash
    );
}
