//! Tangential restitution of two-body collisions through the real DEM pipeline against
//! `collision::converged` (the converged two-body collision of the same contact law, an
//! independent integration with every stick/slip switch located in time) and against the closed
//! forms of `collision::tangential` (Walton's sliding line, the sticking oscillator): the
//! reference's own convergence and analytic limits, the DEM's error at the production step and
//! its order, the sliding line, the crossover, disc versus sphere inertia.
//!
//! At impact speed 0.01 (0.001 for the convergence order, where the turn of the line of centres,
//! which moves beta by ~1e-4 at 0.01, is negligible).

use granshear_kernel::collision::converged::{converged_collision, SlidingRule};
use granshear_kernel::collision::experiment::{collide, CollisionSetup, Impact, Outcome};
use granshear_kernel::dem::{Frictional, Integrator, NormalForce};

const SPEED: f64 = 0.01;
const BOTH: [Integrator; 2] = [Integrator::AdamsBashforth2, Integrator::VelocityVerlet];
const FORCES: [NormalForce; 2] = [NormalForce::Linear, NormalForce::Repulsive];
/// Impact angles from grazing to head-on, through the crossover.
const COTS: [f64; 13] = [
    0.1, 0.3, 0.7, 1.0, 1.2, 1.5, 2.0, 3.0, 5.0, 10.0, 30.0, 100.0, 1000.0,
];

fn run_at(s: &CollisionSetup<f64>, speed: f64, cot: f64) -> Outcome<f64> {
    let size = CollisionSetup::<f64>::capacity().storage::<Frictional>();
    let (mut reals, mut indices) = (vec![0.0; size.reals], vec![0u32; size.indices]);
    collide::<f64, Frictional>(s, &Impact::new(speed, cot), &mut reals, &mut indices).unwrap()
}

fn run(s: &CollisionSetup<f64>, cot: f64) -> Outcome<f64> {
    run_at(s, SPEED, cot)
}

fn setup(integrator: Integrator, force: NormalForce, spt: f64) -> CollisionSetup<f64> {
    let mut s = CollisionSetup::thesis(integrator, 50.0);
    s.contact.normal_force = force;
    s.with_steps_per_contact(spt)
}

/// The converged beta of `s`'s law at `cot` (the reference with t_c/65536 Runge-Kutta steps:
/// within 1e-5 of the limit, test below).
fn converged(s: &CollisionSetup<f64>, cot: f64) -> f64 {
    converged_collision(
        &s.contact,
        SlidingRule::Shorten,
        s.mass,
        s.inertia,
        cot,
        65536,
    )
    .unwrap()
    .beta
}

#[test]
fn the_reference_converges_in_its_own_step() {
    // Events are located to the last bits; what is left is the first-order projection of the
    // stretch in sliding intervals: measured <= 2.1e-5 between t_c/16384 and t_c/65536, so the
    // t_c/65536 value is within ~7e-6 of the limit (a third of that, for first order). Assert
    // 5e-5 here, 20x below the 1e-3 the DEM is held to.
    let s = setup(Integrator::AdamsBashforth2, NormalForce::Linear, 50.0);
    for force in FORCES {
        let mut law = s.contact;
        law.normal_force = force;
        for cot in COTS {
            let at = |n| {
                converged_collision(&law, SlidingRule::Shorten, s.mass, s.inertia, cot, n)
                    .unwrap()
                    .beta
            };
            let (fine, finer) = (at(16384), at(65536));
            assert!(
                (fine - finer).abs() < 5e-5,
                "{force:?} cot {cot}: {fine} vs {finer}"
            );
        }
    }
}

#[test]
fn the_reference_meets_its_analytic_limits() {
    let s = setup(Integrator::AdamsBashforth2, NormalForce::Linear, 50.0);
    for force in FORCES {
        let mut s = s;
        s.contact.normal_force = force;
        let th = s.tangential_theory().unwrap();
        let normal = s.normal_theory().unwrap();
        // Grazing: slides from touch to separation under the cap mu |F_n|, so the tangential
        // impulse is mu times the integral of |F_n|: beta = -1 + slope_coulomb cot (exact up
        // to the Runge-Kutta error of the normal motion, ~1e-12).
        for cot in [0.05, 0.1, 0.2] {
            let line = -1.0 + th.slope_coulomb * cot;
            let b = converged(&s, cot);
            assert!(
                (b - line).abs() < 1e-9,
                "{force:?} cot {cot}: {b} vs {line}"
            );
        }
        // Head-on: sticks to the force zero t_F, where the limit vanishes and the stretch is
        // shortened to what the dashpot balances, u = -eta_t v_t / k_t; then (linear law)
        // sticks again until the overlap closes at t_c. The repulsive law's contact ends at
        // t_F. Closed form from the sticking oscillator x(t) (x(0) = 0, x'(0) = 1): a state
        // (u0, v0) evolves to v(t) = -w0^2 u0 x(t) + v0 x'(t).
        let osc = th.oscillator;
        let t_f = normal.t_force_zero;
        let (x_f, xd_f) = osc.state(t_f);
        let expected = match force {
            NormalForce::Repulsive => th.beta_force_zero,
            _ => {
                let u0 = -s.contact.eta_t * xd_f / s.contact.k_t;
                assert!(
                    u0 > 0.0 && u0 < x_f,
                    "the dashpot balances part of the spring"
                );
                let (x, xd) = osc.state(normal.t_c - t_f);
                -(-osc.w0 * osc.w0 * u0 * x + xd_f * xd)
            }
        };
        let b = converged(&s, 1e6);
        assert!(
            (b - expected).abs() < 1e-6,
            "{force:?}: head-on {b} vs closed form {expected}"
        );
        // The linear law ends below the sticking beta_0 of the thesis (3.27), which assumes
        // no slip to the end; the repulsive law's contact ends at the force zero, where its
        // beta_0 is taken.
        if force == NormalForce::Linear {
            assert!(b < th.beta_0 - 0.01, "{b} vs beta_0 {}", th.beta_0);
        }
    }
}

#[test]
fn beta_at_the_production_step_is_the_converged_law() {
    // dt = t_c/50, the shear cell's step: measured |beta - converged| <= 5.6e-4 over all
    // angles, both integrators and both force laws (docs/restitution.md); the docs claim 1e-3.
    for integrator in BOTH {
        for force in FORCES {
            let s = setup(integrator, force, 50.0);
            for cot in COTS {
                let (b, r) = (run(&s, cot).beta, converged(&s, cot));
                assert!(
                    (b - r).abs() < 1e-3,
                    "{integrator:?} {force:?} cot {cot}: DEM {b} vs converged {r}"
                );
            }
        }
    }
}

#[test]
fn beta_converges_at_second_order() {
    // The error against the converged law from t_c/25 to t_c/100 (two halvings): measured
    // factors 7.8-17.7 at speed 0.001 for cot 2-1000; second order gives 16, first order 4.
    // Assert > 6 (order > 1.3).
    let coarse = setup(Integrator::AdamsBashforth2, NormalForce::Linear, 25.0);
    let fine = coarse.with_steps_per_contact(100.0);
    for cot in [2.0, 3.0, 5.0, 10.0, 30.0, 100.0, 1000.0] {
        let r = converged(&coarse, cot);
        let e_coarse = (run_at(&coarse, 0.001, cot).beta - r).abs();
        let e_fine = (run_at(&fine, 0.001, cot).beta - r).abs();
        assert!(
            e_coarse > 6.0 * e_fine,
            "cot {cot}: error {e_coarse:e} at t_c/25, {e_fine:e} at t_c/100"
        );
    }
}

#[test]
fn the_truncation_rule_has_no_clean_limit_near_the_crossover() {
    // Why granshear shortens the stretch instead of truncating the spring alone to the limit
    // (docs/restitution.md): the truncation cuts the stretch in finite jumps whenever spring and
    // dashpot oppose at the limit, and near the crossover those jumps chatter, so its beta
    // wanders as the step is refined, while the shortening rule's settles.
    let s = setup(Integrator::AdamsBashforth2, NormalForce::Linear, 50.0);
    let at = |rule, cot, n| {
        converged_collision(&s.contact, rule, s.mass, s.inertia, cot, n)
            .unwrap()
            .beta
    };
    let mut wander = (0.0f64, 0.0f64);
    for cot in [1.1, 1.2, 1.3] {
        for rule in [SlidingRule::Truncate, SlidingRule::Shorten] {
            let w = (at(rule, cot, 16384) - at(rule, cot, 65536)).abs();
            if rule == SlidingRule::Truncate {
                wander.0 = wander.0.max(w);
            } else {
                wander.1 = wander.1.max(w);
            }
        }
    }
    // Measured: truncation 2.5e-4-8.5e-4, shortening <= 3e-6.
    assert!(wander.0 > 1e-4 && wander.1 < 2e-5, "{wander:?}");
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
fn measured_branches_cross_where_the_converged_ones_do() {
    // The crossover of the DEM's two branches: the sliding line fitted to it (1 + beta = s cot
    // gamma, least squares over cot <= 0.5) against its head-on plateau (beta at cot = 1e4),
    // beside the same construction from the converged law's analytic branches: Coulomb's slope
    // mu (1 + 2 e_F - e) A and the head-on limit (the thesis's gamma_0 uses beta_0 instead,
    // which this law never reaches). Assert 1%: the DEM's branches are within 1e-3 of the
    // converged ones at t_c/50 (test above), which moves the crossing by < 0.1%.
    let s = setup(Integrator::AdamsBashforth2, NormalForce::Linear, 50.0);
    let th = s.tangential_theory().unwrap();
    let cots = [0.05, 0.1, 0.2, 0.3, 0.5];
    let (mut sxy, mut sxx) = (0.0, 0.0);
    for &c in &cots {
        let b = run(&s, c).beta;
        sxy += c * (1.0 + b);
        sxx += c * c;
    }
    let crossing = (1.0 + run(&s, 1e4).beta) / (sxy / sxx);
    let expected = (1.0 + converged(&s, 1e6)) / th.slope_coulomb;
    assert!(
        (crossing / expected - 1.0).abs() < 0.01,
        "measured {crossing} vs {expected}"
    );
}

#[test]
fn near_the_crossover_the_dem_stays_below_walton_and_never_creates_energy() {
    // The DEM curve between the branches, for the thesis's law at t_c/400 (docs/restitution.md
    // has the plot and the explanation). Up to cot = eta_t/(mu eta_n) = 2.5 the dashpot alone,
    // -eta_t v_t, exceeds the Coulomb cap mu eta_n |v_n| at touch, so the contact slides from
    // touch. The stretch is only ever shortened, never lengthened (it once was set to carry the
    // whole Coulomb force, which stored energy never received and gave beta up to 1.38 here; any
    // beta > 1 creates energy: for equal discs the tangential kinetic energy (M/2) g_t^2 + I w^2
    // after an impulse J is back at its initial value exactly at beta = 1, A = 3). Partial slip
    // pulls beta below Walton's two branches around the crossover, and the cut of the stretch
    // where F_n passes through zero lowers it below beta_0 at large cot gamma.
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
