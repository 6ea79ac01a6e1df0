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
    #[arg(long, default_value_t = 20_000)]
    pub steps: u64,
    /// Neighbour-list skin (sigma units).
    #[arg(long, default_value_t = 0.25)]
    pub skin: f64,
    /// Initial temperature theta = <|c|^2>.
    #[arg(long, default_value_t = 1.0)]
    pub theta: f64,
    /// Box side (sigma units); the disc count is scaled with the area to keep the thesis's
    /// area fraction (5,000 discs at 180).
    #[arg(long, default_value_t = 180.0)]
    pub side: f64,
    /// Only this model (frictional or smooth).
    #[arg(long)]
    pub model: Option<String>,
    /// Only this integrator (ab2 or vv).
    #[arg(long)]
    pub integrator: Option<String>,
    /// Worker threads for the force computation (0: the serial step; any
    /// number >= 1 gives bit-identical results, and equal to 0's).
    #[arg(long, default_value_t = 0)]
    pub threads: usize,
}

/// Runs the benchmark and prints one line per configuration.
pub fn run(args: &BenchArgs) -> Result<(), String> {
    for (integrator, name) in [
        (Integrator::AdamsBashforth2, "ab2"),
        (Integrator::VelocityVerlet, "vv"),
    ] {
        if args.integrator.as_deref().is_some_and(|i| i != name) {
            continue;
        }
        if args.model.as_deref().is_none_or(|m| m == Frictional::NAME) {
            one::<Frictional>(args, integrator, name)?;
        }
        if args.model.as_deref().is_none_or(|m| m == Smooth::NAME) {
            one::<Smooth>(args, integrator, name)?;
        }
    }
    Ok(())
}

fn one<M: Model>(args: &BenchArgs, integrator: Integrator, name: &str) -> Result<(), String> {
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
    let parallel_size = Parallel::<f64>::storage(&cap);
    let (mut pr, mut pi) = if args.threads > 0 {
        (
            vec![0.0; parallel_size.reals],
            vec![0; parallel_size.indices],
        )
    } else {
        (Vec::new(), Vec::new())
    };
    let mut parallel = if args.threads > 0 {
        let pool = Pool::new(args.threads)?;
        let par = Parallel::new(&cap, &mut pr, &mut pi, 4 * args.threads)
            .map_err(|e| format!("bench parallel storage: {e}"))?;
        Some((pool, par))
    } else {
        None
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
    let threads = if args.threads == 0 {
        String::new()
    } else {
        format!(" ({} threads)", args.threads)
    };
    println!(
        "{} {name}{threads}: particle-steps/s: {rate:.4e}  ({} steps in {secs:.2} s, {} rebuilds, {:.1} contacts/step, hash {:#018x})",
        M::NAME,
        args.steps,
        sim.clock().rebuilds,
        contacts as f64 / args.steps as f64,
        state_hash(&sim)
    );
    Ok(())
}
