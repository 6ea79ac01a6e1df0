//! Tangential restitution of two-body collisions through the real DEM pipeline against
//! `collision::tangential`: sticking (beta_0), Walton's sliding line, their crossover, disc
//! versus sphere inertia, and the places where the DEM is not Walton's two-branch curve.
//!
//! All at impact speed 0.01, where the turn of the line of centres is 3e-4 rad or less and the
//! choice of frame moves beta by < 3e-4 (collision_frame.rs).

use granshear_kernel::collision::experiment::{collide, CollisionSetup, Impact, Outcome};
use granshear_kernel::dem::{Frictional, Integrator, NormalForce};

const SPEED: f64 = 0.01;
const BOTH: [Integrator; 2] = [Integrator::AdamsBashforth2, Integrator::VelocityVerlet];
const FORCES: [NormalForce; 2] = [NormalForce::Linear, NormalForce::Repulsive];

fn run(s: &CollisionSetup<f64>, cot: f64) -> Outcome<f64> {
    let size = CollisionSetup::<f64>::capacity().storage::<Frictional>();
    let (mut reals, mut indices) = (vec![0.0; size.reals], vec![0u32; size.indices]);
    collide::<f64, Frictional>(s, &Impact::new(SPEED, cot), &mut reals, &mut indices).unwrap()
}

fn setup(integrator: Integrator, force: NormalForce, spt: f64) -> CollisionSetup<f64> {
    let mut s = CollisionSetup::thesis(integrator, 50.0);
    s.contact.normal_force = force;
    s.with_steps_per_contact(spt)
}

#[test]
fn near_normal_impacts_stick_with_beta_0() {
    // cot gamma = 1e4: the tangential force is 1e-4 of the normal one, no step slides, and
    // beta is the sticking oscillator's beta_0 at the end of the normal contact (0.782051 for
    // overlap zero, 0.764152 at force zero). The error is first order in dt, ~1.2-2 dt/t_c
    // (measured 7.3e-3 at t_c/200, 3.6e-4 at t_c/3200; test below): the tangential spring
    // force k_t u_t does not vanish when the contact ends, and the contact law's end-of-contact
    // weighting covers only the dashpot. At t_c/3200, 1e-3 is 2.8 times the measured error.
    for integrator in BOTH {
        for force in FORCES {
            let s = setup(integrator, force, 3200.0);
            let beta_0 = s.tangential_theory().unwrap().beta_0;
            let o = run(&s, 1e4);
            assert_eq!(o.sliding_steps, 0, "{integrator:?} {force:?}");
            assert!(
                (o.beta - beta_0).abs() < 1e-3,
                "{integrator:?} {force:?}: beta {} vs beta_0 {beta_0}",
                o.beta
            );
        }
    }
}

#[test]
fn beta_0_converges_at_first_order() {
    // Honest order: the error halves with dt (order 0.9-1.1 measured between t_c/200 and
    // t_c/1600), unlike e (second order). Assert 0.8 < order < 1.2 on each halving.
    for force in FORCES {
        let errs: Vec<f64> = [200.0, 400.0, 800.0]
            .iter()
            .map(|&spt| {
                let s = setup(Integrator::AdamsBashforth2, force, spt);
                (run(&s, 1e4).beta - s.tangential_theory().unwrap().beta_0).abs()
            })
            .collect();
        for w in errs.windows(2) {
            let order = (w[0] / w[1]).log2();
            assert!(order > 0.8 && order < 1.2, "{force:?}: {errs:?}");
        }
    }
}

#[test]
fn grazing_impacts_slide_on_walton_line() {
    // Below cot gamma = 0.5 the contact slides from touch to separation (every force
    // evaluation but the last few, where the cap passes zero), so beta = -1 + s cot gamma with
    // s the Coulomb slope: mu (1 + e) A for the repulsive law, mu (1 + 2 e_F - e) A for the
    // linear one (friction also acts under the attractive tail; 0.28% steeper). Measured
    // agreement: 0.2% in 1 + beta at cot 0.1, 0.04% at 0.5, on t_c/400; assert 1%.
    for force in FORCES {
        let s = setup(Integrator::AdamsBashforth2, force, 400.0);
        let th = s.tangential_theory().unwrap();
        for cot in [0.05, 0.1, 0.2, 0.3, 0.5] {
            let o = run(&s, cot);
            let line = -1.0 + th.slope_coulomb * cot;
            assert!(o.sliding_fraction() > 0.9, "{force:?} cot {cot}: {o:?}");
            assert!(
                (o.beta - line).abs() < 0.01 * line.abs(),
                "{force:?} cot {cot}: {} vs {line}",
                o.beta
            );
            assert!(
                ((1.0 + o.beta) / (1.0 + line) - 1.0).abs() < 0.01,
                "{force:?} cot {cot}"
            );
            // Walton's printed slope mu (1 + e) A is within 1% too.
            let walton = -1.0 + th.slope * cot;
            assert!(
                (o.beta - walton).abs() < 0.01 * walton.abs(),
                "{force:?} cot {cot}"
            );
        }
    }
}

#[test]
fn measured_branches_cross_at_gamma_0() {
    // The measured crossover: where the sliding line fitted to the DEM (1 + beta = s cot
    // gamma, least squares over cot <= 0.5) meets the DEM's sticking plateau (beta at cot =
    // 1e4). Measured 1.5702, 0.3% from the analytic cot gamma_0 = (1 + beta_0)/(mu (1 + e) A) =
    // 1.5753; assert 2% (the
    // plateau's first-order dt error, 1.4e-3 at t_c/800, moves it by 0.1%; the Coulomb slope
    // by 0.3%).
    let s = setup(Integrator::AdamsBashforth2, NormalForce::Linear, 800.0);
    let th = s.tangential_theory().unwrap();
    let cots = [0.05, 0.1, 0.2, 0.3, 0.5];
    let (mut sxy, mut sxx) = (0.0, 0.0);
    for &c in &cots {
        let b = run(&s, c).beta;
        sxy += c * (1.0 + b);
        sxx += c * c;
    }
    let slope = sxy / sxx;
    let plateau = run(&s, 1e4).beta;
    let crossing = (1.0 + plateau) / slope;
    let rel = crossing / th.cot_gamma_0 - 1.0;
    assert!(
        rel.abs() < 0.02,
        "measured {crossing} vs {}",
        th.cot_gamma_0
    );
    let gamma = (1.0f64).atan2(crossing);
    assert!((gamma / th.gamma_0 - 1.0).abs() < 0.02);
}

#[test]
fn near_the_crossover_the_dem_stays_below_walton_and_never_creates_energy() {
    // Characterisation of the DEM curve between the branches, for the thesis's law at t_c/400
    // (docs/restitution.md has the plot and the explanation). If this fails, the contact law
    // changed: update the docs.
    // Up to cot = eta_t/(mu eta_n) = 2.5 the dashpot alone, -eta_t v_t, exceeds the Coulomb cap
    // mu eta_n |v_n| at touch, so the contact slides from its first step. The stored spring is
    // then only ever truncated to the Coulomb limit, never lengthened (it once was set to carry
    // the whole Coulomb force, which stored energy never received and gave beta up to 1.38 here;
    // any beta > 1 creates energy: for equal discs the tangential kinetic energy
    // (M/2) g_t^2 + I w^2 after an impulse J is back at its initial value exactly at beta = 1,
    // A = 3). Partial slip pulls beta below Walton's two branches around the crossover, and
    // where a step near the end of contact slides (|F_n| -> 0 as the force changes sign) the
    // spring is truncated towards 0, which lowers beta below beta_0 at large cot gamma.
    let s = setup(Integrator::AdamsBashforth2, NormalForce::Linear, 400.0);
    let th = s.tangential_theory().unwrap();
    for cot in [0.5, 1.0, 1.4, 1.6, 2.0, 2.45, 3.0, 5.0, 10.0, 30.0] {
        let b = run(&s, cot).beta;
        let walton = (-1.0 + th.slope * cot).min(th.beta_0);
        println!("cot {cot}: beta {b:.4}, Walton {walton:.4}");
        // Never above Walton's curve by more than the plateau's dt error (first order, 2.5e-3
        // at t_c/400, docs/restitution.md), and never above 1.
        assert!(
            b < walton + 5e-3,
            "cot {cot}: beta {b} above Walton's {walton}"
        );
        assert!(b < 1.0, "cot {cot}: beta {b} creates energy");
    }
}

#[test]
fn without_a_tangential_dashpot_the_crossover_is_smooth_and_below_walton() {
    // eta_t = 0 (Cundall-Strack's spring alone): the truncation only ever shortens the spring,
    // so there is no overshoot; beta rises smoothly from the sliding line to beta_0 (micro-slip),
    // staying below Walton's two branches (measured: 0.558 at cot 1.5 against 0.699, 0.881 at
    // cot 100 against 0.884).
    let mut s = setup(Integrator::AdamsBashforth2, NormalForce::Repulsive, 400.0);
    s.contact.eta_t = 0.0;
    let th = s.tangential_theory().unwrap();
    let mut last = -1.0;
    for cot in [0.5, 1.0, 1.5, 2.0, 3.0, 5.0, 10.0, 100.0] {
        let b = run(&s, cot).beta;
        assert!(b > last, "not monotone at cot {cot}");
        assert!(
            b < th.walton(cot) + 1e-3,
            "cot {cot}: {b} above Walton {}",
            th.walton(cot)
        );
        last = b;
    }
    assert!((last - th.beta_0).abs() < 0.01);
}

#[test]
fn sphere_inertia_steepens_the_sliding_line_by_seven_sixths() {
    // A = 1 + m sigma^2/(4I): 3 for a disc (I = m sigma^2/8), 7/2 for a sphere's I = m
    // sigma^2/10 (the value the thesis's (3.31) uses). The sliding line's slope scales with A
    // (ratio 7/6 to 0.3%, measured 1e-6) and the sticking beta_0 follows the lighter effective
    // mass M/A (to 1e-3 at t_c/3200, as for discs).
    let disc = setup(Integrator::AdamsBashforth2, NormalForce::Repulsive, 400.0);
    let mut sphere = disc;
    sphere.inertia = 0.1;
    let cot = 0.2;
    let ratio = (1.0 + run(&sphere, cot).beta) / (1.0 + run(&disc, cot).beta);
    assert!((ratio - 7.0 / 6.0).abs() < 3e-3 * 7.0 / 6.0, "{ratio}");
    let fine = sphere.with_steps_per_contact(3200.0);
    let th = fine.tangential_theory().unwrap();
    assert_eq!(th.a_factor, 3.5);
    let o = run(&fine, 1e4);
    assert!(
        (o.beta - th.beta_0).abs() < 1e-3,
        "{} vs {}",
        o.beta,
        th.beta_0
    );
    let th_disc = disc.tangential_theory().unwrap();
    assert!((th.beta_0 - th_disc.beta_0).abs() > 0.01);
}
