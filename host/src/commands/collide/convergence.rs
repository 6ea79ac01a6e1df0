//! `granshear collide --convergence`: the two-body DEM's restitution errors against dt.
//!
//! For both integrators and dt = t_c/10 to t_c/1000: the error in e (head-on, against the
//! analytic (3.26)) and in beta (against the contact law converged in dt,
//! [`granshear_kernel::collision::converged`]) at cot(gamma) = 2 (slides at touch, then sticks),
//! 10 and 1e4 (near head-on: sticks until the normal force's zero cuts the stretch), each the
//! worst over four contact phases, with the wall-clock cost per collision
//! (`convergence.csv`). The impacts run at |G| = 0.001, where the turn of the line of centres
//! (which moves beta by ~1e-4 at 0.01, docs/restitution.md) is negligible.

use std::time::Instant;

use anyhow::Result;
use granshear_kernel::collision::experiment::{CollisionSetup, Impact};
use granshear_kernel::dem::Integrator;

use super::experiment::{converged_beta, Storage};
use crate::output::dir::OutputDir;
use crate::output::table::write_columns;

/// The impact angles whose beta errors are tabulated.
const COTS: [f64; 3] = [2.0, 10.0, 1e4];
/// The impact speed.
const SPEED: f64 = 0.001;

/// Tabulates the errors (module docs) into `out/convergence.csv` and prints them.
pub fn convergence(base: &CollisionSetup<f64>, out: &OutputDir) -> Result<()> {
    let normal = base.normal_theory().map_err(|e| anyhow::anyhow!("{e}"))?;
    let converged = COTS
        .iter()
        .map(|&c| converged_beta(base, c, 65536))
        .collect::<Result<Vec<f64>>>()?;
    let mut store = Storage::new();
    let steps = [10.0, 20.0, 50.0, 100.0, 200.0, 500.0, 1000.0];
    // Phases off the step grid: a touch exactly on a step hits a boundary case of the core's
    // contact-window weighting (docs/restitution.md), which is not what a user's dt buys.
    let phases = [0.125, 0.375, 0.625, 0.875];
    let (mut integ, mut spt, mut dt, mut de, mut db, mut cost) =
        (vec![], vec![], vec![], vec![], vec![], vec![]);
    println!(
        "e = {:.7}; beta converged in dt = {:.6}, {:.6}, {:.6} at cot(gamma) = 2, 10, 1e4; \
         worst error over {} contact phases, speed {SPEED}",
        normal.e,
        converged[0],
        converged[1],
        converged[2],
        phases.len()
    );
    println!(
        "{:<4} {:>8} {:>10} {:>10} {:>10} {:>14}",
        "int", "t_c/dt", "dt", "|de|", "|dbeta|", "us/collision"
    );
    for (code, integrator) in [
        (0.0, Integrator::AdamsBashforth2),
        (1.0, Integrator::VelocityVerlet),
    ] {
        for &n in &steps {
            let mut s = *base;
            s.integrator = integrator;
            let s = s.with_steps_per_contact(n);
            let (mut worst_e, mut worst_b) = (0.0f64, 0.0f64);
            let start = Instant::now();
            let mut runs = 0u32;
            for &phase in &phases {
                let head_on = Impact {
                    phase,
                    ..Impact::new(SPEED, 1e6)
                };
                worst_e = worst_e.max((store.collide(&s, &head_on)?.e - normal.e).abs());
                runs += 1;
                for (&cot, &beta) in COTS.iter().zip(&converged) {
                    let impact = Impact {
                        phase,
                        ..Impact::new(SPEED, cot)
                    };
                    worst_b = worst_b.max((store.collide(&s, &impact)?.beta - beta).abs());
                    runs += 1;
                }
            }
            let us = start.elapsed().as_secs_f64() * 1e6 / runs as f64;
            let name = if code == 0.0 { "ab2" } else { "vv" };
            println!(
                "{name:<4} {n:>8} {:>10.3e} {worst_e:>10.2e} {worst_b:>10.2e} {us:>14.1}",
                s.dt
            );
            integ.push(code);
            spt.push(n);
            dt.push(s.dt);
            de.push(worst_e);
            db.push(worst_b);
            cost.push(us);
        }
    }
    let path = out.file("convergence.csv")?;
    write_columns(
        &path,
        &[
            "integrator",
            "steps_per_contact",
            "dt",
            "e_error",
            "beta_error",
            "us_per_collision",
        ],
        &[&integ, &spt, &dt, &de, &db, &cost],
    )?;
    println!(
        "integrator column: 0 = ab2, 1 = vv; wrote {}",
        path.display()
    );
    Ok(())
}
