//! The bumpy walls: from rest they relax to +-U/2 as the wall equation (4.1) says, read as a
//! relaxation rate: u(t) = +-(1 - exp(-gamma_w t)) while the particles' push is negligible.

use granshear_kernel::dem::{Frictional, Integrator, Scene, Sim};
use granshear_kernel::rng::Rng;
use granshear_tests::storage_for;

#[test]
fn walls_reach_their_speed_as_exp_minus_gamma_t() {
    for integrator in [Integrator::AdamsBashforth2, Integrator::VelocityVerlet] {
        let mut scene = Scene::<f64>::thesis();
        scene.particles = 200;
        scene.width = 40.0;
        scene.height = 40.0;
        scene.integrator = integrator;
        let mut st = storage_for::<Frictional>(&scene, 16);
        let mut sim =
            Sim::<f64, Frictional>::new(&scene, &st.cap, &mut st.reals, &mut st.indices).unwrap();
        sim.randomize(&mut Rng::new(5), 1.0).unwrap();
        let steps = (0.3 / scene.dt).round() as u64;
        sim.run(steps).unwrap();
        let t = sim.clock().time;
        let expected = 1.0 - (-10.0 * t).exp();
        // Integration error O((gamma dt)^2) ~ 1e-5 over the run; a particle impact changes the
        // wall velocity by ~ m / M_w ~ 1e-9 per impact. 1e-4 covers both with margin.
        let [lo, hi] = sim.clock().walls;
        assert!(
            (hi.u - expected).abs() < 1e-4,
            "{integrator:?}: upper {} vs {expected}",
            hi.u
        );
        assert!(
            (lo.u + expected).abs() < 1e-4,
            "{integrator:?}: lower {} vs {}",
            lo.u,
            -expected
        );
    }
}
