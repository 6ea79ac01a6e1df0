//! Golden outputs: the state of small seeded scenes after a fixed number of steps, hashed over
//! the bits of every position, velocity, spin and wall, is pinned here. CI runs this file in
//! debug and in release: the hashes must agree, and must not change unless the physics or the
//! summation order changes deliberately. If it does, rerun with `--nocapture`, check the change
//! is intended, and replace the constant with the printed hash (say why in the commit).

use granshear_kernel::dem::observe::state_hash;
use granshear_kernel::dem::{Boundary, Frictional, Integrator, Model, Scene, Sim, Smooth};
use granshear_kernel::rng::Rng;
use granshear_tests::storage_for;

/// 300 discs in a 50 x 50 shear cell (area fraction 0.094, the thesis's parameters), seed 2006,
/// temperature 1, 2,000 steps of t_c/50.
fn golden_hash<M: Model>(integrator: Integrator, lees_edwards: bool) -> u64 {
    let mut scene = Scene::<f64>::thesis();
    scene.particles = 300;
    scene.width = 50.0;
    scene.height = 50.0;
    scene.integrator = integrator;
    if lees_edwards {
        scene.boundary = Boundary::LeesEdwards { speed: 1.0 };
    }
    let mut st = storage_for::<M>(&scene, 16);
    let mut sim = Sim::<f64, M>::new(&scene, &st.cap, &mut st.reals, &mut st.indices).unwrap();
    sim.randomize(&mut Rng::new(2006), 1.0).unwrap();
    sim.run(2000).unwrap();
    let h = state_hash(&sim);
    println!(
        "{} {integrator:?} lees_edwards={lees_edwards}: {h:#018x}",
        M::NAME
    );
    h
}

#[test]
fn frictional_ab2_walls() {
    assert_eq!(
        golden_hash::<Frictional>(Integrator::AdamsBashforth2, false),
        0x7094_9f24_47ec_c71a
    );
}

#[test]
fn frictional_vv_lees_edwards() {
    assert_eq!(
        golden_hash::<Frictional>(Integrator::VelocityVerlet, true),
        0x8d84_ea2b_a684_4bdd
    );
}

#[test]
fn smooth_ab2_walls() {
    assert_eq!(
        golden_hash::<Smooth>(Integrator::AdamsBashforth2, false),
        0x5506_18c9_ddce_8e18
    );
}

/// A compressed hexagonal patch of seven discs (centre-to-centre 0.95, so the centre disc has six
/// contacts and the others three): the summation order of a disc's contributions (forces.rs)
/// matters here, which the dilute scenes above never exercise, so this hash pins it too.
#[test]
fn frictional_ab2_compressed_patch() {
    let mut scene = Scene::<f64>::thesis();
    scene.particles = 7;
    scene.width = 20.0;
    scene.height = 20.0;
    scene.boundary = Boundary::LeesEdwards { speed: 0.0 };
    let mut st = storage_for::<Frictional>(&scene, 16);
    let mut sim =
        Sim::<f64, Frictional>::new(&scene, &st.cap, &mut st.reals, &mut st.indices).unwrap();
    let mut rng = Rng::new(7);
    let mut kick = || 0.3 * (rng.uniform::<f64>() - 0.5);
    sim.set_particle(0, (10.0, 0.0), (kick(), kick()), kick());
    for k in 0..6 {
        let a = std::f64::consts::FRAC_PI_3 * k as f64;
        let pos = (10.0 + 0.95 * a.cos(), 0.95 * a.sin());
        sim.set_particle(k + 1, pos, (kick(), kick()), kick());
    }
    sim.run(300).unwrap();
    let h = state_hash(&sim);
    println!("frictional compressed patch: {h:#018x}");
    assert_eq!(h, 0x5305_05b0_2889_6b6c);
}
