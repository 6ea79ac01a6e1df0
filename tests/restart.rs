//! Checkpoint and restart: a run stopped after k steps, its buffers and clock copied (as a
//! checkpoint would save them) and resumed, ends in the bit-identical state of the run that went
//! straight through: positions, velocities, spins, contact histories, neighbour lists and the
//! integrator's previous forces are all in the saved state.

use granshear_kernel::dem::observe::state_hash;
use granshear_kernel::dem::{Frictional, Integrator, Scene, Sim};
use granshear_kernel::rng::Rng;
use granshear_tests::storage_for;

fn scene(integrator: Integrator) -> Scene<f64> {
    let mut s = Scene::<f64>::thesis();
    s.particles = 400;
    s.width = 40.0;
    s.height = 40.0;
    s.integrator = integrator;
    s
}

#[test]
fn a_resumed_run_is_bit_identical_to_a_straight_one() {
    for integrator in [Integrator::AdamsBashforth2, Integrator::VelocityVerlet] {
        let scene = scene(integrator);
        let straight = {
            let mut st = storage_for::<Frictional>(&scene, 16);
            let mut sim =
                Sim::<f64, Frictional>::new(&scene, &st.cap, &mut st.reals, &mut st.indices)
                    .unwrap();
            sim.randomize(&mut Rng::new(11), 2.0).unwrap();
            sim.run(1500).unwrap();
            state_hash(&sim)
        };
        let mut st = storage_for::<Frictional>(&scene, 16);
        let clock = {
            let mut sim =
                Sim::<f64, Frictional>::new(&scene, &st.cap, &mut st.reals, &mut st.indices)
                    .unwrap();
            sim.randomize(&mut Rng::new(11), 2.0).unwrap();
            sim.run(700).unwrap();
            *sim.clock()
        };
        // The "checkpoint": copies of the buffers and the clock, into fresh storage.
        let (mut reals, mut indices) = (st.reals.clone(), st.indices.clone());
        drop(st.reals);
        let mut sim =
            Sim::<f64, Frictional>::resume(&scene, &st.cap, &mut reals, &mut indices, clock)
                .unwrap();
        sim.run(800).unwrap();
        assert_eq!(state_hash(&sim), straight, "{integrator:?}");
    }
}
