//! Two-body head-on collisions in the full DEM pipeline (the same contact law, neighbour list and
//! integrators as the shear cell): the measured normal restitution against the analytic
//! e = exp(-pi a / b) (3.26), and its convergence in dt.

use granshear_kernel::collision::normal::NormalContact;
use granshear_kernel::dem::{Frictional, Integrator, Sim};
use granshear_tests::{periodic_box, slot, storage_for};

/// The restitution of a head-on collision at relative speed 1, the contact starting a fraction
/// `phase` of a step after a step boundary.
fn measured_e(integrator: Integrator, steps_per_tc: f64, phase: f64) -> f64 {
    let mut scene = periodic_box(10.0, 2);
    scene.dt = scene.contact_time() / steps_per_tc;
    scene.integrator = integrator;
    let mut st = storage_for::<Frictional>(&scene, 8);
    let mut sim =
        Sim::<f64, Frictional>::new(&scene, &st.cap, &mut st.reals, &mut st.indices).unwrap();
    // The gap closes at relative speed 1 after 10 + phase steps.
    let gap = (10.0 + phase) * scene.dt;
    sim.set_particle(0, (4.5 - gap / 2.0, 5.0), (0.5, 0.0), 0.0);
    sim.set_particle(1, (5.5 + gap / 2.0, 5.0), (-0.5, 0.0), 0.0);
    let mut touched = false;
    for _ in 0..100_000 {
        let r = sim.step().unwrap();
        if r.contacts > 0 {
            touched = true;
        } else if touched {
            break;
        }
    }
    let p = sim.particles();
    p.vel[slot(&p, 1)][0] - p.vel[slot(&p, 0)][0]
}

/// The largest error in e over 16 contact phases within a step.
fn worst_error(integrator: Integrator, steps_per_tc: f64) -> f64 {
    let e = NormalContact::new(3000.0, 3.0, 0.5).unwrap().e;
    (0..16)
        .map(|k| (measured_e(integrator, steps_per_tc, k as f64 / 16.0) - e).abs())
        .fold(0.0, f64::max)
}

const BOTH: [Integrator; 2] = [Integrator::AdamsBashforth2, Integrator::VelocityVerlet];

#[test]
fn restitution_is_within_1e_3_at_fifty_steps_per_contact() {
    // Measured: 2.1e-4 (both integrators), worst over contact phases; LAMMPS is 4.6e-3 off.
    for integrator in BOTH {
        let err = worst_error(integrator, 50.0);
        assert!(err < 1e-3, "{integrator:?}: |e - 0.8853567| = {err:.3e}");
    }
}

#[test]
fn restitution_converges_at_second_order() {
    // The dashpot's jump at the start and end of contact is weighted by the fraction of the step
    // in contact (dem::contact), so nothing first-order is left: the error is that of the
    // second-order integrators on the smooth part of the oscillation plus O(dt^2) from the kinks.
    // Measured orders between t_c/50 and t_c/400: 1.9-2.0. Assert > 1.8 on each halving
    // (a first-order error would give 1).
    for integrator in BOTH {
        let errs: Vec<f64> = [50.0, 100.0, 200.0, 400.0]
            .iter()
            .map(|&n| worst_error(integrator, n))
            .collect();
        for w in errs.windows(2) {
            let order = (w[0] / w[1]).log2();
            assert!(
                order > 1.8,
                "{integrator:?}: errors {errs:?}, order {order:.2}"
            );
        }
    }
}

#[test]
#[ignore = "prints the table of docs/results/dem-core.md; run with --ignored --nocapture"]
fn print_restitution_error_table() {
    for n in [12.5, 25.0, 50.0, 100.0, 200.0, 400.0] {
        let a = worst_error(Integrator::AdamsBashforth2, n);
        let v = worst_error(Integrator::VelocityVerlet, n);
        println!("| t_c/{n} | {a:.2e} | {v:.2e} |");
    }
}
