//! The tables of docs/precision.md (ignored tests: run in release with `--ignored --nocapture`)
//! and the speed comparison.

use granshear_kernel::dem::{Capacity, Frictional, Scene, Sim};
use granshear_kernel::rng::Rng;
use granshear_kernel::Real;

use crate::collisions::{
    beta_0_theory, buffers, e_theory, head_on_errors, oblique, roundoff_estimate, U32,
};
use crate::ensembles::{divergence, gas, mean_se, shear, shear_z_scores, ShearStats, SLABS};

/// Every table of docs/precision.md for the narrow type `R` (called `name`) against f64.
fn tables<R: Real>(name: &str) {
    println!("narrow type: {name}");
    let (e64, e32) = (e_theory::<f64>(), e_theory::<R>());
    println!(
        "analytic e: f64 {e64:.9}, f32 {e32:.9} (diff {:.2e})",
        (e32 - e64).abs()
    );
    let (b64, b32) = (beta_0_theory::<f64>(), beta_0_theory::<R>());
    println!(
        "analytic beta_0: f64 {b64:.9}, f32 {b32:.9} (diff {:.2e})",
        (b32 - b64).abs()
    );
    println!("head-on e: | centre | dt | speed | f64 |e - e_th| | f32 |e - e_th| | f32 |e - e64| | estimate | mean e f32 |");
    for far in [false, true] {
        for spt in [50.0, 200.0, 800.0] {
            for speed in [1.0, 0.01] {
                let (d, _, _) = head_on_errors::<f64>(spt, speed, far);
                let (t, f, m) = head_on_errors::<R>(spt, speed, far);
                let x = if far { 171.0 } else { 5.0 };
                let est = roundoff_estimate(spt, speed, x);
                println!("| x = {x} | t_c/{spt} | {speed} | {d:.2e} | {t:.2e} | {f:.2e} | {est:.2e} | {m:.7} |");
            }
        }
    }
    println!(
        "oblique (AB2, collide): | dt | speed | cot | e64 | beta64 | e32 - e64 | beta32 - beta64 |"
    );
    for spt in [50.0, 200.0] {
        for speed in [1.0, 0.01] {
            for cot in [1e4, 1.0, 0.3] {
                let (e, b) = oblique::<f64>(spt, speed, cot);
                let (ef, bf) = oblique::<R>(spt, speed, cot);
                println!(
                    "| t_c/{spt} | {speed} | {cot} | {e:.6} | {b:.6} | {:+.2e} | {:+.2e} |",
                    ef - e,
                    bf - b
                );
            }
        }
    }
    println!("elastic gas, t in [0, 2]: | dt | seed | f64 rms | f32 rms | f64 final | f32 final | sqrt(N) u |");
    for spt in [50.0, 200.0, 800.0] {
        for seed in 1..=3 {
            let (r64, l64) = gas::<f64>(spt, seed, 2.0);
            let (r32, l32) = gas::<R>(spt, seed, 2.0);
            let n = 2.0 * spt / Scene::<f64>::thesis().contact_time();
            let rw = n.sqrt() * U32;
            println!(
                "| t_c/{spt} | {seed} | {r64:.2e} | {r32:.2e} | {l64:.2e} | {l32:.2e} | {rw:.2e} |"
            );
        }
    }
    for (steps, seeds) in [(3000u64, 6u64), (20_000, 8)] {
        println!("shear, 400 discs, {steps} steps of t_c/50, {seeds} seeds per ensemble:");
        let f64_a: Vec<ShearStats> = (1..=seeds).map(|s| shear::<f64>(s, steps)).collect();
        let f64_b: Vec<ShearStats> = (seeds + 1..=2 * seeds)
            .map(|s| shear::<f64>(s, steps))
            .collect();
        let f32_b: Vec<ShearStats> = (seeds + 1..=2 * seeds)
            .map(|s| shear::<R>(s, steps))
            .collect();
        let mean = |r: &[ShearStats], f: &dyn Fn(&ShearStats) -> f64| {
            mean_se(&r.iter().map(f).collect::<Vec<_>>())
        };
        for w in 0..4 {
            let (m, s) = mean(&f64_a, &|r| r.energy[w]);
            let (m2, s2) = mean(&f32_b, &|r| r.energy[w]);
            println!("  E window {w}: f64 {m:.4} +- {s:.4}, f32 {m2:.4} +- {s2:.4}");
        }
        for k in 0..SLABS {
            let (m, s) = mean(&f64_a, &|r| r.ux[k]);
            let (m2, s2) = mean(&f32_b, &|r| r.ux[k]);
            let (t, u) = mean(&f64_a, &|r| r.theta[k]);
            let (t2, u2) = mean(&f32_b, &|r| r.theta[k]);
            println!("  slab {k}: ux f64 {m:+.4} +- {s:.4}, f32 {m2:+.4} +- {s2:.4}; theta f64 {t:.4} +- {u:.4}, f32 {t2:.4} +- {u2:.4}");
        }
        let fmt = |z: Vec<(String, f64)>| {
            let worst = z.iter().map(|x| x.1.abs()).fold(0.0, f64::max);
            let rms = (z.iter().map(|x| x.1 * x.1).sum::<f64>() / z.len() as f64).sqrt();
            format!("max |z| {worst:.2}, rms z {rms:.2} over {} fields", z.len())
        };
        println!(
            "  z f32 (seeds {}-{}) vs f64 (1-{seeds}): {}",
            seeds + 1,
            2 * seeds,
            fmt(shear_z_scores(&f64_a, &f32_b))
        );
        println!(
            "  z f64 (seeds {}-{}) vs f64 (1-{seeds}): {}",
            seeds + 1,
            2 * seeds,
            fmt(shear_z_scores(&f64_a, &f64_b))
        );
        println!(
            "  z f32 vs f64, same seeds {}-{}: {}",
            seeds + 1,
            2 * seeds,
            fmt(shear_z_scores(&f64_b, &f32_b))
        );
    }
    let cps = [100, 300, 1000, 3000, 10_000, 20_000];
    let d: Vec<String> = divergence::<R>(1, &cps)
        .iter()
        .map(|x| format!("{x:.2e}"))
        .collect();
    println!("divergence f32 vs f64, seed 1, rms distance after 0 and {cps:?} steps: {d:?}");
}

#[test]
#[ignore = "prints the tables of docs/precision.md; run in release with --ignored --nocapture"]
fn print_precision_tables() {
    tables::<f32>("f32 (libm)");
    #[cfg(feature = "micromath")]
    tables::<granshear_kernel::F32Fast>("F32Fast (micromath)");
}

/// Particle-steps per second of the thesis scene (5,000 discs, frictional, AB2, t_c/50, hot
/// start at theta = 1, single thread) over `steps` steps, like `granshear bench`.
fn rate<R: Real>(steps: u64) -> f64 {
    let scene = Scene::<R>::thesis();
    let mut b = buffers::<R, Frictional>(Capacity::new(scene.discs(), 24, 200 * 200));
    let mut sim = Sim::<R, Frictional>::new(&scene, &b.cap, &mut b.reals, &mut b.indices).unwrap();
    sim.randomize(&mut Rng::new(1), R::ONE).unwrap();
    let t = std::time::Instant::now();
    sim.run(steps).unwrap();
    scene.particles as f64 * steps as f64 / t.elapsed().as_secs_f64()
}

#[test]
#[ignore = "speed; run in release with --ignored --nocapture print_speed"]
fn print_speed() {
    let steps = 20_000;
    for rep in 0..3 {
        let r64 = rate::<f64>(steps);
        let r32 = rate::<f32>(steps);
        print!(
            "repeat {rep}: thesis scene, {steps} steps, particle-steps/s: f64 {r64:.3e}, f32 {r32:.3e} (f32/f64 = {:.3})",
            r32 / r64
        );
        #[cfg(feature = "micromath")]
        {
            let fast = rate::<granshear_kernel::F32Fast>(steps);
            print!(", F32Fast {fast:.3e} (F32Fast/f64 = {:.3})", fast / r64);
        }
        println!();
    }
}
