//! `granshear bench`: particle-steps per second of the thesis scene for each model and
//! integrator, single-threaded, from a hot uniform start (the dilute phase).

use std::time::Instant;

use clap::Args;
use granshear_kernel::dem::observe::state_hash;
use granshear_kernel::dem::{Capacity, Frictional, Integrator, Model, Scene, Sim, Smooth};
use granshear_kernel::rng::Rng;

/// Options of `granshear bench`.
#[derive(Debug, Args)]
pub struct BenchArgs {
    /// Steps to time per configuration.
    #[arg(long, default_value_t = 20_000)]
    pub steps: u64,
    /// Neighbour-list skin (sigma units).
    #[arg(long, default_value_t = 0.4)]
    pub skin: f64,
    /// Initial temperature theta = <|c|^2>.
    #[arg(long, default_value_t = 1.0)]
    pub theta: f64,
    /// Only this model (frictional or smooth).
    #[arg(long)]
    pub model: Option<String>,
    /// Only this integrator (ab2 or vv).
    #[arg(long)]
    pub integrator: Option<String>,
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
    let cap = Capacity::new(scene.discs(), 24, 200 * 200);
    let size = cap.storage::<M>();
    let mut reals = vec![0.0; size.reals];
    let mut indices = vec![0; size.indices];
    let mut sim = Sim::<f64, M>::new(&scene, &cap, &mut reals, &mut indices)
        .map_err(|e| format!("bench scene: {e}"))?;
    sim.randomize(&mut Rng::new(1), args.theta)
        .map_err(|e| format!("bench initial state: {e}"))?;
    let start = Instant::now();
    let mut contacts = 0u64;
    for _ in 0..args.steps {
        contacts += u64::from(sim.step().map_err(|e| format!("bench step: {e}"))?.contacts);
    }
    let secs = start.elapsed().as_secs_f64();
    let rate = scene.particles as f64 * args.steps as f64 / secs;
    println!(
        "{} {name}: particle-steps/s: {rate:.4e}  ({} steps in {secs:.2} s, {} rebuilds, {:.1} contacts/step, hash {:#018x})",
        M::NAME,
        args.steps,
        sim.clock().rebuilds,
        contacts as f64 / args.steps as f64,
        state_hash(&sim)
    );
    Ok(())
}
