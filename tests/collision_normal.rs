//! Normal restitution of two-body collisions run through the real DEM pipeline
//! (`collision::experiment`), against the closed forms of `collision::normal`, in all three
//! damping regimes and for both end-of-contact criteria.

use granshear_kernel::collision::experiment::{
    collide, CollisionSetup, ExperimentError, Impact, Outcome,
};
use granshear_kernel::collision::normal::{eta_n_for, EndOfContact, NormalRestitution};
use granshear_kernel::collision::oscillator::Damping;
use granshear_kernel::dem::{Frictional, Integrator, NormalForce, Smooth};

const BOTH: [Integrator; 2] = [Integrator::AdamsBashforth2, Integrator::VelocityVerlet];

fn run(setup: &CollisionSetup<f64>, impact: &Impact<f64>) -> Result<Outcome<f64>, ExperimentError> {
    let size = CollisionSetup::<f64>::capacity().storage::<Frictional>();
    let (mut reals, mut indices) = (vec![0.0; size.reals], vec![0u32; size.indices]);
    collide::<f64, Frictional>(setup, impact, &mut reals, &mut indices)
}

/// A head-on collision (cot gamma = 1e6, so friction is irrelevant) touching `phase` of a step in.
fn head_on(phase: f64) -> Impact<f64> {
    Impact {
        phase,
        ..Impact::new(1.0, 1e6)
    }
}

/// The thesis's law with `eta_n` and `force`, at `spt` steps per contact time.
fn setup(integrator: Integrator, eta_n: f64, force: NormalForce, spt: f64) -> CollisionSetup<f64> {
    let mut s = CollisionSetup::thesis(integrator, 50.0);
    s.contact.eta_n = eta_n;
    s.contact.normal_force = force;
    s.with_steps_per_contact(spt)
}

/// The worst relative error in e over three contact phases (off the step grid: see the
/// on-step boundary case below).
fn worst_relative_error(s: &CollisionSetup<f64>) -> f64 {
    let e = s.normal_theory().unwrap().e;
    [0.13, 0.37, 0.71]
        .iter()
        .map(|&p| (run(s, &head_on(p)).unwrap().e - e).abs() / e)
        .fold(0.0, f64::max)
}

/// eta_n for a damping ratio zeta = a / w0 with the thesis's k_n and M = 1/2.
fn eta_for_zeta(zeta: f64) -> f64 {
    2.0 * 0.5 * zeta * (3000.0f64 / 0.5).sqrt()
}

#[test]
fn e_matches_the_closed_form_to_1e_4_in_all_three_regimes() {
    // At t_c/800 (t_c = pi sqrt(M/k_n) for the strongly damped cases) the measured worst
    // relative errors are ~4e-6 (underdamped) to 3.5e-5 (overdamped, where e = 0.048 is small
    // and the relative error large); the law is second order in dt (tests/two_body.rs), so
    // 1e-4 leaves a factor of 3 or more.
    let cases = [
        (
            "underdamped, overlap zero",
            3.0,
            NormalForce::Linear,
            Damping::Under,
        ),
        (
            "underdamped, force zero",
            3.0,
            NormalForce::Repulsive,
            Damping::Under,
        ),
        (
            "critical, force zero",
            eta_for_zeta(1.0),
            NormalForce::Repulsive,
            Damping::Critical,
        ),
        (
            "overdamped, force zero",
            eta_for_zeta(2.0),
            NormalForce::Repulsive,
            Damping::Over,
        ),
    ];
    for integrator in BOTH {
        for (name, eta, force, regime) in cases {
            let s = setup(integrator, eta, force, 800.0);
            assert_eq!(s.normal_theory().unwrap().damping(), regime, "{name}");
            let err = worst_relative_error(&s);
            assert!(
                err < 1e-4,
                "{integrator:?} {name}: relative error {err:.2e}"
            );
        }
    }
}

#[test]
fn the_two_end_criteria_give_different_e_and_the_dem_tells_them_apart() {
    // The linear law (attractive tail) must measure the overlap-zero e = 0.885357 and the
    // repulsive law the force-zero e = 0.888019: they differ by 2.7e-3, 100 times the
    // measurement error at t_c/200 (~1.5e-5).
    let lin = setup(Integrator::AdamsBashforth2, 3.0, NormalForce::Linear, 200.0);
    let rep = setup(
        Integrator::AdamsBashforth2,
        3.0,
        NormalForce::Repulsive,
        200.0,
    );
    let (tl, tr) = (lin.normal_theory().unwrap(), rep.normal_theory().unwrap());
    assert!((tl.e_force_zero - tr.e).abs() < 1e-15);
    let gap = tr.e - tl.e;
    assert!(gap > 2.5e-3 && gap < 2.8e-3, "{gap}");
    let (ol, or) = (
        run(&lin, &head_on(0.3)).unwrap(),
        run(&rep, &head_on(0.3)).unwrap(),
    );
    assert!(
        (ol.e - tl.e).abs() < gap / 50.0,
        "linear: {} vs {}",
        ol.e,
        tl.e
    );
    assert!(
        (or.e - tr.e).abs() < gap / 50.0,
        "repulsive: {} vs {}",
        or.e,
        tr.e
    );
    // Durations: the linear law's force acts until the overlap closes, t_c = pi/b; the
    // repulsive law's force stops at t_F but the overlap, which is what the DEM sees as a
    // contact, lasts until t_F + u(t_F)/(e v0). Measured to ~1e-6 (the separation instant is
    // back-extrapolated); t_overlap - t_F is 1e-3, so 2e-5 tells the criteria apart clearly.
    assert!(
        (ol.duration - tl.t_c).abs() < 2e-5,
        "{} vs {}",
        ol.duration,
        tl.t_c
    );
    assert!(
        (or.duration - tr.t_overlap).abs() < 2e-5,
        "{} vs {}",
        or.duration,
        tr.t_overlap
    );
    assert!(tr.t_overlap - tr.t_c > 5e-4);
}

#[test]
fn a_strongly_damped_linear_contact_never_lets_go() {
    // Critically and overdamped, the overlap decays to zero without ever crossing it: the
    // overlap-zero criterion has no end (e -> 0 as t -> infinity). The DEM agrees: either the
    // discs are still touching at the step limit, or the overlap underflows the float range
    // (measured: after ~12 t_c at zeta = 1) and they "separate" at a relative speed of ~1e-13,
    // e = 0 to round-off. Either way nothing bounces.
    for zeta in [1.0, 2.0] {
        let mut s = setup(
            Integrator::AdamsBashforth2,
            eta_for_zeta(zeta),
            NormalForce::Linear,
            50.0,
        );
        assert!(s.normal_theory().is_err());
        s.max_steps = 5_000;
        match run(&s, &head_on(0.2)) {
            Err(ExperimentError::DidNotSeparate { steps }) => assert_eq!(steps, 5_000),
            Ok(o) => assert!(o.e.abs() < 1e-9, "zeta = {zeta}: e = {}", o.e),
            Err(other) => panic!("zeta = {zeta}: {other}"),
        }
    }
}

#[test]
fn a_target_e_gives_that_e_in_the_dem() {
    // The thesis states e = 0.85: eta_n = 4.0017 (not its printed 3.0) gives it, and the DEM
    // measures it (to the same 1e-4 as above), for either criterion with its own eta_n.
    for (force, end) in [
        (NormalForce::Linear, EndOfContact::OverlapZero),
        (NormalForce::Repulsive, EndOfContact::ForceZero),
    ] {
        let eta = eta_n_for(0.85, 3000.0, 0.5, end).unwrap();
        let s = setup(Integrator::VelocityVerlet, eta, force, 400.0);
        let o = run(&s, &head_on(0.5)).unwrap();
        assert!(
            (o.e - 0.85).abs() < 1e-4 * 0.85,
            "{force:?}: eta {eta} e {}",
            o.e
        );
    }
}

#[test]
fn smooth_discs_measure_the_same_normal_restitution() {
    // The rotation-free model shares the normal law: same e, and no friction. A central force
    // conserves the pair's angular momentum d x g, and |d| = sigma at touch and at separation,
    // so G_t is exactly conserved in the co-rotating frame: beta = -1 there at any speed
    // (measured to 2e-10, the back-extrapolation of the separation point), while the fixed
    // first-touch frame shows the turn of the line of centres as a spurious beta = -1.03.
    let s = setup(Integrator::AdamsBashforth2, 3.0, NormalForce::Linear, 200.0);
    let size = CollisionSetup::<f64>::capacity().storage::<Smooth>();
    let (mut r, mut i) = (vec![0.0; size.reals], vec![0u32; size.indices]);
    let o = collide::<f64, Smooth>(&s, &Impact::new(1.0, 2.0), &mut r, &mut i).unwrap();
    let e = NormalRestitution::new(3000.0, 3.0, 0.5, EndOfContact::OverlapZero)
        .unwrap()
        .e;
    // At cot = 2 the line of centres turns by 0.01 rad at speed 1, moving e by ~5e-3 (tests of
    // the frame in collision_frame.rs); 1e-2 bounds it.
    assert!((o.e - e).abs() < 1e-2, "{}", o.e);
    assert!((o.beta + 1.0).abs() < 1e-8 && !o.slid(), "{o:?}");
    assert!((o.beta_fixed + 1.0).abs() > 1e-2, "{o:?}");
}

#[test]
fn bad_impacts_are_refused_with_a_reason() {
    let s = setup(Integrator::AdamsBashforth2, 3.0, NormalForce::Linear, 50.0);
    for bad in [
        Impact::new(0.0, 1.0),
        Impact::new(1.0, f64::INFINITY),
        Impact::new(1.0, -1.0),
        Impact {
            phase: 1.0,
            ..Impact::new(1.0, 1.0)
        },
        Impact {
            spins: [f64::NAN, 0.0],
            ..Impact::new(1.0, 1.0)
        },
    ] {
        assert!(
            matches!(run(&s, &bad), Err(ExperimentError::Impact(_))),
            "{bad:?}"
        );
    }
    let mut big_dt = s;
    big_dt.dt = 0.01;
    assert!(matches!(
        run(&big_dt, &Impact::new(1.0, 1.0)),
        Err(ExperimentError::Setup(_))
    ));
}

#[test]
fn a_touch_exactly_on_a_step_is_a_first_order_boundary_case_of_the_core() {
    // Characterisation of a DEM-core boundary case (docs/restitution.md): when the discs touch
    // exactly at a step, the overlap there is 0, `contact` counts that as no contact, and the
    // next step has s = overlap/(|v_n| dt) = 1, where the window weight is 1 instead of the
    // 3/2 that s -> 1- gives: half a step of dashpot is lost, an O(dt) error in e
    // (measured 1.03e-3 at t_c/100, 5.3e-4 at t_c/200) against 5e-5 for a touch 0.1 step later.
    // If this fails, the core's weighting changed: update the docs.
    let s = setup(Integrator::AdamsBashforth2, 3.0, NormalForce::Linear, 100.0);
    let e = s.normal_theory().unwrap().e;
    let on_step = (run(&s, &head_on(0.0)).unwrap().e - e).abs();
    let off_step = (run(&s, &head_on(0.1)).unwrap().e - e).abs();
    assert!(
        on_step > 5e-4 && off_step < 1e-4,
        "{on_step:.2e} {off_step:.2e}"
    );
}

#[test]
fn the_experiment_runs_in_f32() {
    // The kernel is generic over the float type. In f32 the positions (~5) carry 5e-7 of
    // round-off, so impacts must move the discs by more than that per step: speed 1 at t_c/100
    // (4e-4 per step) resolves e as well as f64 does there (measured 3.4e-5; f64 5.7e-5 worst over
    // phases); 2e-3 leaves room for f32 round-off at other contact phases and speeds.
    use granshear_kernel::collision::experiment::CollisionSetup as Setup;
    let s = Setup::<f32>::thesis(Integrator::AdamsBashforth2, 100.0);
    let size = Setup::<f32>::capacity().storage::<Frictional>();
    let (mut r, mut i) = (vec![0.0f32; size.reals], vec![0u32; size.indices]);
    let o = collide::<f32, Frictional>(&s, &Impact::new(1.0, 1e3), &mut r, &mut i).unwrap();
    let e = s.normal_theory().unwrap().e;
    assert!((o.e - e).abs() < 2e-3, "{} vs {e}", o.e);
}
