//! An elastic, frictionless gas (eta_n = 0, smooth discs) in a doubly periodic box: momentum is
//! conserved to round-off and the energy error is bounded and second order in dt.

use granshear_kernel::dem::observe::{energies, momentum};
use granshear_kernel::dem::{Integrator, Sim, Smooth};
use granshear_kernel::rng::Rng;
use granshear_tests::{periodic_box, storage_for};

/// (rms of (E(t) - E(0)) / E(0) over t in [0, 2], largest |p|) for dt = t_c / steps_per_tc.
fn run(integrator: Integrator, steps_per_tc: f64, seed: u64) -> (f64, f64) {
    let mut scene = periodic_box(25.0, 100);
    scene.contact.eta_n = 0.0;
    scene.integrator = integrator;
    scene.dt = scene.contact_time() / steps_per_tc;
    let mut st = storage_for::<Smooth>(&scene, 16);
    let mut sim = Sim::<f64, Smooth>::new(&scene, &st.cap, &mut st.reals, &mut st.indices).unwrap();
    sim.randomize(&mut Rng::new(seed), 4.0).unwrap();
    let e0 = energies(&sim).total() + sim.contact_energy();
    let steps = (2.0 / scene.dt) as u64;
    let (mut sum2, mut p_max) = (0.0f64, 0.0f64);
    for _ in 0..steps {
        sim.step().unwrap();
        let e = energies(&sim).total() + sim.contact_energy();
        sum2 += ((e - e0) / e0).powi(2);
        let (px, py) = momentum(&sim);
        p_max = p_max.max(px.hypot(py));
    }
    ((sum2 / steps as f64).sqrt(), p_max)
}

#[test]
fn momentum_is_conserved_to_round_off() {
    // Pair forces are applied as +F and -F, so only summation round-off changes the momentum:
    // ~ steps * contacts * eps * |F| dt ~ 1e-13 here.
    for integrator in [Integrator::AdamsBashforth2, Integrator::VelocityVerlet] {
        let (_, p) = run(integrator, 50.0, 1);
        assert!(p < 1e-11, "{integrator:?}: |p| = {p:.2e}");
    }
}

#[test]
fn energy_error_is_bounded_and_second_order_in_dt() {
    // One collision's energy error is O(dt^2) for oblique impacts (O(dt^3) head-on: measured),
    // so the rms error over a run falls as dt^2, with noise: trajectories are chaotic, so each
    // dt sees other collisions. Averaged over three seeds and fitted over a factor 16 in dt the
    // measured order is 1.98 (VV) and 2.44 (AB2); assert > 1.7, and < 1e-3 at t_c/50.
    for integrator in [Integrator::AdamsBashforth2, Integrator::VelocityVerlet] {
        let err = |n: f64| (1..=3).map(|seed| run(integrator, n, seed).0).sum::<f64>() / 3.0;
        let (coarse, mid, fine) = (err(25.0), err(50.0), err(400.0));
        let order = (coarse / fine).log2() / 4.0;
        println!("{integrator:?}: rms {coarse:.3e} (t_c/25), {mid:.3e} (t_c/50), {fine:.3e} (t_c/400), order {order:.2}");
        assert!(
            mid < 1e-3,
            "{integrator:?}: rms energy error {mid:.2e} at t_c/50"
        );
        assert!(order > 1.7, "{integrator:?}: order {order:.2}");
    }
}
