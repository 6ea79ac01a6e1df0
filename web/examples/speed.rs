//! The native half of web/speed.sh: runs the page's golden scene (`frictional_ab2_walls`, the
//! same code the wasm module runs) `repeats` times and prints the best time, the rate in
//! particle-steps per second and the hash, in the format of web/golden.js.
//!
//! Usage: cargo run --release --example speed -- [repeats, default 5]

use std::time::Instant;

use granshear_web::golden::{self, Case};

fn main() {
    let repeats: u32 = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(5);
    let case = Case::FrictionalAb2Walls;
    let mut best = f64::INFINITY;
    let mut hash = 0;
    for _ in 0..repeats.max(1) {
        let t0 = Instant::now();
        hash = golden::hash(case).unwrap_or(0);
        best = best.min(t0.elapsed().as_secs_f64());
    }
    println!(
        "{}: {hash:#018x} ({:.1} ms, {:.3e} particle-steps/s, best of {repeats})",
        case.name(),
        best * 1e3,
        golden::particle_steps(case) / best
    );
}
