//! The binned pressure tensor and the contact statistics:
//!
//! - a hand-made contact across a slab boundary against the virial computed here from the
//!   positions (Irving-Kirkwood split by length, kinetic part, sign convention);
//! - the equation of state of an elastic smooth gas in a periodic box against the kinetic
//!   theory's p(nu) theta with e = 1 (Henderson's g: the hard-disc pressure), an independent
//!   theory: the contact (virial) part carries half of the pressure at nu = 0.3;
//! - contact statistics of a hand-made cluster (a chain of three, a binary pair, a lone disc).

use granshear_kernel::dem::contacts::contact_stats;
use granshear_kernel::dem::{Sim, Smooth};
use granshear_kernel::rng::Rng;
use granshear_kernel::theory::coeffs::CoefficientSet;
use granshear_kernel::theory::coeffs::Coefficients;
use granshear_tests::{periodic_box, slot, storage_for, ProfileStorage, StressStorage};

#[test]
fn a_contact_across_a_slab_boundary_is_split_by_length() {
    // 20 x 20 periodic box, 20 slabs of height 1 (edges at integers). Disc 0 at y = 0.3 over
    // disc 1 at y = -0.6, overlapping by 0.1: the branch crosses y = 0, 2/3 of it in slab
    // [-1, 0) (index 9) and 1/3 in [0, 1) (index 10). Elastic, so the force is k_n delta.
    let mut scene = periodic_box(20.0, 3);
    scene.contact.eta_n = 0.0;
    let mut st = storage_for::<Smooth>(&scene, 8);
    let mut sim = Sim::<f64, Smooth>::new(&scene, &st.cap, &mut st.reals, &mut st.indices).unwrap();
    sim.set_particle(0, (5.0, 0.3), (0.0, 0.0), 0.0);
    sim.set_particle(1, (5.0, -0.6), (0.0, 0.0), 0.0);
    sim.set_particle(2, (15.0, 5.5), (0.7, -0.2), 0.0);
    sim.step().unwrap(); // builds the list (the discs move by ~dt^2 F)
    let p = sim.particles();
    let (a, b) = (slot(&p, 0), slot(&p, 1));
    let [dx, dy] = [p.pos[a][0] - p.pos[b][0], p.pos[a][1] - p.pos[b][1]];
    let r = dx.hypot(dy);
    let f = scene.contact.k_n * (1.0 - r);
    let (fx, fy) = (f * dx / r, f * dy / r);
    let (y_lo, y_hi) = (p.pos[b][1], p.pos[a][1]);
    let w_upper = y_hi / (y_hi - y_lo);
    let mut sums = StressStorage::new(20);
    let mut s = sums.sums();
    s.accumulate(&sim);
    // Slab 10 also holds the moving disc 0; its kinetic part m C C with C relative to the
    // slab mean: the slab has disc 0 only (disc 2 is at y = 5.5, slab 15).
    let (v0, v1) = (p.vel[a], p.vel[b]);
    let upper = s.slab(10, 20.0, 20.0, 1.0);
    let lower = s.slab(9, 20.0, 20.0, 1.0);
    let area = 20.0;
    assert!(
        (upper.yy - w_upper * dy * fy / area).abs() < 1e-12,
        "{upper:?}"
    );
    assert!((upper.xy - w_upper * dx * fy / area).abs() < 1e-12);
    assert!(
        (lower.yy - (1.0 - w_upper) * dy * fy / area).abs() < 1e-12,
        "{lower:?}"
    );
    assert!((lower.yx - (1.0 - w_upper) * dy * fx / area).abs() < 1e-12);
    // One disc per slab: no fluctuation, no kinetic stress; repulsion gives P_yy > 0.
    assert_eq!(upper.kinetic, [0.0; 3]);
    assert!(upper.yy > 0.0 && v0[1] > 0.0 && v1[1] < 0.0);
    // The lone moving disc: kinetic part zero too (its own mean), no contact.
    assert_eq!(s.slab(15, 20.0, 20.0, 1.0).xx, 0.0);
}

/// The measured pressure of an elastic smooth gas at nu = 0.3 (30 x 30 periodic box, initial
/// temperature `theta0`), relative to the kinetic theory's P = rho_p p(nu) theta with
/// p = nu (1 + 2 nu g) / 2, Henderson's g (e = 1) and rho_p = 4/pi; asserts the kinetic part and
/// isotropy on the way.
fn eos(theta0: f64) -> f64 {
    let nu = 0.3;
    let l = 30.0;
    let n = (nu * l * l / std::f64::consts::FRAC_PI_4).round() as usize;
    let mut scene = periodic_box(l, n);
    scene.contact.eta_n = 0.0;
    let mut st = storage_for::<Smooth>(&scene, 16);
    let mut sim = Sim::<f64, Smooth>::new(&scene, &st.cap, &mut st.reals, &mut st.indices).unwrap();
    sim.randomize(&mut Rng::new(3), theta0).unwrap();
    sim.run(2000).unwrap();
    let mut sums = StressStorage::new(1);
    let mut s = sums.sums();
    let mut prof_store = ProfileStorage::new(1);
    let mut prof = prof_store.sums();
    for _ in 0..60 {
        sim.run(50).unwrap();
        s.accumulate(&sim);
        prof.accumulate(&sim);
    }
    let nu_exact = n as f64 * std::f64::consts::FRAC_PI_4 / (l * l);
    let theta = prof.slab(0, l, l, 1.0, 0.125).theta;
    let t = s.slab(0, l, l, 1.0);
    let pressure = 0.5 * (t.xx + t.yy);
    let kinetic = 0.5 * (t.kinetic[0] + t.kinetic[2]);
    let theory = 4.0 / std::f64::consts::PI
        * Coefficients::new(1.0, CoefficientSet::Printed)
            .unwrap()
            .p(nu_exact)
            .v
        * theta;
    let ideal = 4.0 / std::f64::consts::PI * nu_exact * theta / 2.0;
    // The kinetic part is the ideal gas (same pooled theta) to rounding.
    assert!(
        (kinetic - ideal).abs() < 1e-9 * ideal,
        "{kinetic} vs {ideal}"
    );
    let rel = (pressure - theory) / theory;
    // Isotropic, no shear stress.
    assert!(
        (t.xx - t.yy).abs() < 0.1 * pressure && t.xy.abs() < 0.05 * pressure,
        "{t:?}"
    );
    rel
}

#[test]
fn an_elastic_gas_has_the_hard_disc_pressure() {
    // The contact (virial) part is half of the pressure here: a missing or doubled virial is off
    // by 50%. Cool gas (theta ~ 0.25): overlaps ~0.6% of sigma, so the hard-disc pressure to
    // Henderson's g (< 1% at nu = 0.3) and the statistics of 60 snapshots of 344 discs (~1%):
    // within 2% (measured +0.1%). Hot gas (theta ~ 1): overlaps ~1.3% of sigma make the discs
    // effectively smaller and the pressure lower, by ~3% (measured -3.3%): within (-5%, 0).
    let (hot, cool) = (eos(1.0), eos(0.25));
    assert!(cool.abs() < 0.02, "cool gas: {cool:+.4}");
    assert!(hot > -0.05 && hot < 0.0, "hot gas: {hot:+.4}");
}

#[test]
fn contact_statistics_of_a_hand_made_cluster() {
    // A chain of three (0-1-2), a binary pair (3-4), a lone disc (5), in a periodic box.
    let mut scene = periodic_box(20.0, 6);
    scene.contact.eta_n = 0.0;
    let mut st = storage_for::<Smooth>(&scene, 8);
    let mut sim = Sim::<f64, Smooth>::new(&scene, &st.cap, &mut st.reals, &mut st.indices).unwrap();
    for (id, x, y) in [
        (0, 2.0, 0.0),
        (1, 2.95, 0.0),
        (2, 3.9, 0.0),
        (3, 10.0, 5.0),
        (4, 10.0, 5.95),
        (5, 15.0, -6.0),
    ] {
        sim.set_particle(id, (x, y), (0.0, 0.0), 0.0);
    }
    let mut z = vec![0u32; 6];
    sim.step().unwrap();
    let stats = contact_stats(&sim, &mut z).unwrap();
    assert_eq!(
        (
            stats.pairs,
            stats.wall_pairs,
            stats.in_contact,
            stats.binary,
            stats.sliding
        ),
        (3, 0, 5, 1, 0)
    );
    let err = contact_stats(&sim, &mut z[..5]).unwrap_err();
    assert!(err.to_string().contains("coordination"), "{err}");
}
