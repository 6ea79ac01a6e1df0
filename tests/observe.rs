//! Observables against hand-computed values: discs placed by hand, energies, momentum and the
//! binned profiles (area fraction, u_x, u_y, theta = <|c - u|^2>, spin, theta_rot) checked slab
//! by slab, including accumulation over snapshots.

use granshear_kernel::dem::observe::{energies, momentum};
use granshear_kernel::dem::{Frictional, Sim};
use granshear_tests::{periodic_box, storage_for, ProfileStorage};

#[test]
fn energies_momentum_and_profiles_of_a_hand_made_state() {
    // A 20 x 20 periodic box, 4 discs far apart; 4 slabs of height 5 over y in [-10, 10).
    let scene = periodic_box(20.0, 4);
    let mut st = storage_for::<Frictional>(&scene, 8);
    let mut sim =
        Sim::<f64, Frictional>::new(&scene, &st.cap, &mut st.reals, &mut st.indices).unwrap();
    // Two discs in slab 0 (y in [-10, -5)), two in slab 2 (y in [0, 5)).
    sim.set_particle(0, (1.0, -8.0), (1.0, 0.5), 2.0);
    sim.set_particle(1, (5.0, -6.0), (3.0, -0.5), 4.0);
    sim.set_particle(2, (9.0, 1.0), (-1.0, 0.0), 0.0);
    sim.set_particle(3, (13.0, 4.0), (-1.0, 0.0), 0.0);

    let e = energies(&sim);
    // m v^2/2: (1.25 + 9.25 + 1 + 1)/2 = 6.25; I w^2/2 with I = 1/8: (4 + 16)/16 = 1.25.
    assert!((e.translational - 6.25).abs() < 1e-14);
    assert!((e.rotational - 1.25).abs() < 1e-14);
    assert_eq!(momentum(&sim), (2.0, 0.0));

    let mut store = ProfileStorage::new(4);
    let mut prof = store.sums();
    // Two identical snapshots: the interval average equals the snapshot.
    prof.accumulate(&sim);
    prof.accumulate(&sim);
    let slab0 = prof.slab(0, 20.0, 20.0, 1.0, 1.0 / 8.0);
    // nu = 2 (pi/4) / (20 * 5); u = (2, 0); theta = <|c - u|^2> = ((1 + 0.25) + (1 + 0.25))/2;
    // omega = 3; theta_rot = (I/m) <(w - 3)^2> = 1/8.
    assert!((slab0.y - -7.5).abs() < 1e-14);
    assert!((slab0.nu - 2.0 * std::f64::consts::FRAC_PI_4 / 100.0).abs() < 1e-15);
    assert!((slab0.ux - 2.0).abs() < 1e-14 && slab0.uy.abs() < 1e-14);
    assert!((slab0.theta - 1.25).abs() < 1e-14);
    assert!((slab0.omega - 3.0).abs() < 1e-14);
    assert!((slab0.theta_rot - 0.125).abs() < 1e-14);
    let slab2 = prof.slab(2, 20.0, 20.0, 1.0, 1.0 / 8.0);
    assert!((slab2.ux + 1.0).abs() < 1e-14 && slab2.theta.abs() < 1e-14);
    let slab1 = prof.slab(1, 20.0, 20.0, 1.0, 1.0 / 8.0);
    assert_eq!((slab1.nu, slab1.ux, slab1.theta), (0.0, 0.0, 0.0));
}
