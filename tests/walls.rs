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

/// A wall (or a Lees-Edwards image) moving more than half a diameter per step cannot be
/// resolved, nor can discs that start that fast: `Scene::validate` refuses the first
/// (`SetupError::WallTooFast`, at U dt = sigma / 2 exactly the last accepted), `randomize` the
/// second (`InitError::TooHot`), where a resumed state that fast is refused too.
#[test]
fn walls_and_starts_faster_than_half_a_diameter_per_step_are_refused() {
    use granshear_kernel::dem::{Boundary, InitError, SetupError, WallParams};
    let thesis = Scene::<f64>::thesis();
    let bound = 0.5 * thesis.contact.diameter / thesis.dt;
    for (speed, ok) in [(bound, true), (bound * 1.000001, false), (1e308, false)] {
        for boundary in [
            Boundary::Walls(WallParams {
                speed,
                ..WallParams::thesis()
            }),
            Boundary::LeesEdwards { speed },
        ] {
            let mut scene = thesis;
            scene.boundary = boundary;
            let got = scene.validate().map(|_| ());
            assert_eq!(got.is_ok(), ok, "{boundary:?}: {got:?}");
            if !ok {
                assert_eq!(got, Err(SetupError::WallTooFast));
            }
        }
    }
    let mut scene = thesis;
    scene.particles = 100;
    scene.width = 40.0;
    scene.height = 40.0;
    let mut st = storage_for::<Frictional>(&scene, 16);
    let mut sim =
        Sim::<f64, Frictional>::new(&scene, &st.cap, &mut st.reals, &mut st.indices).unwrap();
    // theta = 2 m v^2 puts the standard deviation of each component at the bound
    let hot = 2.0 * bound * bound;
    assert_eq!(sim.randomize(&mut Rng::new(1), hot), Err(InitError::TooHot));
    assert_eq!(sim.randomize(&mut Rng::new(1), 1.0), Ok(()));
}
