//! The kernel as an embedded caller uses it: a 64-disc scene in fixed-size arrays sized at
//! compile time by the `const fn` `Capacity::storage`, no heap anywhere, in f64 and in f32.
//! The f32 run is checked against the f64 one on a conserved quantity.

use granshear_kernel::dem::observe::{energies, momentum};
use granshear_kernel::dem::{Boundary, Capacity, Scene, Sim, Smooth};
use granshear_kernel::rng::Rng;
use granshear_kernel::Real;

const CAP: Capacity = Capacity::new(64, 12, 144);
const REALS: usize = CAP.storage::<Smooth>().reals;
const INDICES: usize = CAP.storage::<Smooth>().indices;

/// An elastic smooth gas of 64 discs in a 16 x 16 periodic box, 2,000 steps of t_c/50; returns
/// (initial energy, final energy, |momentum|).
fn run<R: Real>() -> (f64, f64, f64) {
    let mut scene = Scene::<R>::thesis();
    scene.particles = 64;
    scene.width = R::from_f64(16.0);
    scene.height = R::from_f64(16.0);
    scene.boundary = Boundary::LeesEdwards { speed: R::ZERO };
    scene.contact.eta_n = R::ZERO;
    scene.dt = scene.contact_time() / R::from_f64(50.0);
    let mut reals = [R::ZERO; REALS];
    let mut indices = [0u32; INDICES];
    let mut sim = Sim::<R, Smooth>::new(&scene, &CAP, &mut reals, &mut indices).unwrap();
    sim.randomize(&mut Rng::new(64), R::ONE).unwrap();
    let e0 = energies(&sim).total().to_f64() + sim.contact_energy().to_f64();
    sim.run(2000).unwrap();
    let e1 = energies(&sim).total().to_f64() + sim.contact_energy().to_f64();
    let (px, py) = momentum(&sim);
    (e0, e1, px.to_f64().hypot(py.to_f64()))
}

#[test]
fn a_64_disc_scene_runs_in_static_arrays_in_f64_and_f32() {
    let (e0, e1, p) = run::<f64>();
    // Elastic gas at t_c/50: the energy error is ~1e-5 (tests/elastic_gas.rs); momentum
    // round-off.
    assert!(((e1 - e0) / e0).abs() < 1e-3, "f64 energy {e0} -> {e1}");
    assert!(p < 1e-12, "f64 momentum {p}");
    let (f0, f1, q) = run::<f32>();
    // f32: the same physics with 2^-24 ~ 6e-8 relative round-off per operation; over 2,000
    // steps the energy wanders by round-off and the integration error, and the momentum sums
    // 64 velocities of size ~1 with rounding 6e-8 per step: 1e-3 and 1e-3 are generous bounds
    // that still catch a broken f32 path (an O(1) error).
    assert!(((f1 - f0) / f0).abs() < 1e-3, "f32 energy {f0} -> {f1}");
    assert!(q < 1e-3, "f32 momentum {q}");
    // Same seed, same physics: the initial energies agree to f32 precision.
    assert!(
        ((f0 - e0) / e0).abs() < 1e-5,
        "initial energy f32 {f0} vs f64 {e0}"
    );
}
