//! Runs the thesis scene (5,000 frictional discs, Adams-Bashforth-2, t_c/50, hot start at
//! theta = 1, one thread) for a number of steps in one scalar type and prints the state hash:
//! the workload behind the instruction counts of docs/precision.md, measured as
//!
//! ```text
//! cargo build --release -p granshear-kernel --features micromath --example scalar_step
//! valgrind --tool=callgrind --callgrind-out-file=/dev/null \
//!     target/release/examples/scalar_step f32 2000   # minus the same with 0 steps
//! ```
//!
//! Usage: `scalar_step {f64|f32|F32Fast} STEPS`.

use granshear_kernel::dem::observe::state_hash;
use granshear_kernel::dem::{Capacity, Frictional, Scene, Sim};
use granshear_kernel::rng::Rng;
use granshear_kernel::{F32Fast, Real};

fn run<R: Real>(steps: u64) -> Result<u64, String> {
    let scene = Scene::<R>::thesis();
    let cap = Capacity::new(scene.discs(), 24, 200 * 200);
    let size = cap.storage::<Frictional>();
    let (mut reals, mut indices) = (vec![R::ZERO; size.reals], vec![0u32; size.indices]);
    let mut sim = Sim::<R, Frictional>::new(&scene, &cap, &mut reals, &mut indices)
        .map_err(|e| format!("setup: {e}"))?;
    sim.randomize(&mut Rng::new(1), R::ONE)
        .map_err(|e| format!("initial state: {e}"))?;
    sim.run(steps).map_err(|e| format!("step: {e}"))?;
    Ok(state_hash(&sim))
}

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().collect();
    let usage = "usage: scalar_step {f64|f32|F32Fast} STEPS";
    let (Some(real), Some(steps)) = (args.get(1), args.get(2)) else {
        return Err(usage.into());
    };
    let steps: u64 = steps.parse().map_err(|_| usage.to_string())?;
    let hash = match real.as_str() {
        "f64" => run::<f64>(steps),
        "f32" => run::<f32>(steps),
        "F32Fast" => run::<F32Fast>(steps),
        _ => Err(usage.into()),
    }?;
    println!("{real} {steps} steps: state hash {hash:#018x}");
    Ok(())
}
