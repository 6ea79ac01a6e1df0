//! The collision frame: the line of centres turns during a contact, so "the" normal is a
//! choice. granshear measures in the co-rotating contact frame (first-touch frame before,
//! separation frame after; `collision::experiment`); the fixed first-touch frame is reported
//! beside it. These tests pin how far apart the two are and how that scales with speed.

use granshear_kernel::collision::experiment::{collide, CollisionSetup, Impact, Outcome};
use granshear_kernel::dem::{Frictional, Integrator};

fn run(speed: f64, cot: f64) -> Outcome<f64> {
    let s = CollisionSetup::<f64>::thesis(Integrator::AdamsBashforth2, 400.0);
    let size = CollisionSetup::<f64>::capacity().storage::<Frictional>();
    let (mut reals, mut indices) = (vec![0.0; size.reals], vec![0u32; size.indices]);
    collide::<f64, Frictional>(&s, &Impact::new(speed, cot), &mut reals, &mut indices).unwrap()
}

#[test]
fn the_turn_is_proportional_to_the_impact_speed() {
    // The line of centres turns by ~G_t t_c / sigma: linear in speed for a fixed geometry
    // (the overlap, and hence the contact's shape, scales with speed in a linear law).
    // Measured ratio speed 1 / speed 0.01: 100 at cot 0.5, 102 at cot 5 (92 at grazing cot 0.1,
    // where at speed 1 the centripetal term shortens the contact); assert 85-110.
    for cot in [0.5, 1.0, 5.0] {
        let ratio = run(1.0, cot).turn / run(0.01, cot).turn;
        assert!(ratio > 85.0 && ratio < 110.0, "cot {cot}: {ratio}");
    }
    // A few hundredths of a radian at speed 1 near the crossover (0.023 at cot 1).
    let t = run(1.0, 1.0).turn;
    assert!(t > 0.01 && t < 0.05, "{t}");
}

#[test]
fn at_small_speed_the_frame_does_not_matter() {
    // Speed 0.01: the turn is < 4e-4 rad; beta in the two frames differs by theta e cot(gamma)
    // / sqrt(1 + cot^2)-ish < 3e-4 (measured 2.6e-4 at most), e by theta beta / cot(gamma)
    // (< 3.5e-4 for cot >= 0.5; at grazing incidence cot 0.1 it reaches 4e-3, so e there needs
    // an even smaller speed).
    for cot in [0.5, 1.0, 2.0, 5.0, 100.0, 1e4] {
        let o = run(0.01, cot);
        assert!((o.beta - o.beta_fixed).abs() < 3e-4, "cot {cot}: {o:?}");
        assert!((o.e - o.e_fixed).abs() < 1e-3, "cot {cot}: {o:?}");
    }
}

#[test]
fn at_speed_one_the_frame_moves_beta_by_about_two_hundredths() {
    // The effect the docs describe: at speed 1, from the sliding branch to head-on, beta in
    // the fixed first-touch frame is 0.014-0.026 below the co-rotating one (measured 0.0140 at
    // cot 0.5, 0.0203 at 1, 0.0254 at 5, 0.0259 at 1000: theta e cot(gamma) with theta ~
    // sigma-normalised tangential travel, tending to e v t_c / sigma = 0.036 e at large cot).
    for (cot, lo, hi) in [
        (0.5, 0.01, 0.02),
        (1.0, 0.015, 0.025),
        (5.0, 0.02, 0.03),
        (1000.0, 0.02, 0.03),
    ] {
        let o = run(1.0, cot);
        let d = o.beta - o.beta_fixed;
        assert!(d > lo && d < hi, "cot {cot}: {d}");
    }
    // And the co-rotating values themselves move with speed (the contact is not a 1D
    // oscillator at finite turn): at cot 0.5 beta(1) - beta(0.01) = -0.019, at cot 1e3 +0.011.
    let d_slide = run(1.0, 0.5).beta - run(0.01, 0.5).beta;
    let d_stick = run(1.0, 1000.0).beta - run(0.01, 1000.0).beta;
    assert!(d_slide < -0.01 && d_slide > -0.03, "{d_slide}");
    assert!(d_stick > 0.005 && d_stick < 0.02, "{d_stick}");
}
