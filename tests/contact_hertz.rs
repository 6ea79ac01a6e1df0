//! The Hertz-Mindlin law (`dem::contact::hertz`) in two-body collisions run through the real
//! DEM pipeline (`collision::experiment`): the undamped contact time against Hertz's closed
//! form, the damped restitution against an independent integration of the law's normal ODE,
//! its speed dependence, and the sliding branch against the impulse balance.

use granshear_kernel::collision::experiment::{collide, CollisionSetup, Impact, Outcome};
use granshear_kernel::dem::contact::hertz::HERTZ_TIME;
use granshear_kernel::dem::{Frictional, HertzMindlin, HertzParams, Integrator, Scene, Smooth};

type Hertz = HertzMindlin<f64>;

const BOTH: [Integrator; 2] = [Integrator::AdamsBashforth2, Integrator::VelocityVerlet];

/// The reference law with `eta_n` (eta_t = eta_n / 2), friction `mu`, the step t_c(v) / `spt`.
fn setup(
    integrator: Integrator,
    eta_n: f64,
    mu: f64,
    v: f64,
    spt: f64,
) -> CollisionSetup<f64, Hertz> {
    let mut p = HertzParams::reference();
    p.eta_n = eta_n;
    p.eta_t = eta_n / 2.0;
    p.mu = mu;
    p.impact_speed = v;
    let mut scene = Scene::<f64, Hertz>::with_contact(p);
    scene.integrator = integrator;
    CollisionSetup::from_scene(&scene).with_steps_per_contact(spt)
}

fn run<M: granshear_kernel::dem::Model>(
    s: &CollisionSetup<f64, Hertz>,
    impact: &Impact<f64>,
) -> Outcome<f64> {
    let size = CollisionSetup::<f64>::capacity().storage::<M>();
    let (mut reals, mut indices) = (vec![0.0; size.reals], vec![0u32; size.indices]);
    collide::<f64, M>(s, impact, &mut reals, &mut indices).unwrap()
}

fn head_on(v: f64, phase: f64) -> Impact<f64> {
    Impact {
        phase,
        ..Impact::new(v, 1e6)
    }
}

/// The restitution and contact time of m* delta'' = -max(0, sqrt(R* delta)(k_n delta +
/// eta_n delta')), delta(0) = 0, delta'(0) = v, by classical RK4 with `steps` steps per
/// undamped contact time: independent of the kernel's law and integrators.
fn reference(eta_n: f64, v: f64, steps: f64) -> (f64, f64) {
    let p = HertzParams::<f64>::reference();
    let (m, root_r) = (0.5, 0.5);
    let accel = |d: f64, dv: f64| {
        if d <= 0.0 {
            return 0.0;
        }
        -(root_r * d.sqrt() * (p.k_n * d + eta_n * dv)).max(0.0) / m
    };
    let k = p.k_n * root_r;
    let t_c = HERTZ_TIME * (1.25 * m * v * v / k).powf(0.4) / v;
    let h = t_c / steps;
    let (mut d, mut dv, mut t) = (0.0f64, v, 0.0);
    loop {
        let (k1x, k1v) = (dv, accel(d, dv));
        let (k2x, k2v) = (
            dv + 0.5 * h * k1v,
            accel(d + 0.5 * h * k1x, dv + 0.5 * h * k1v),
        );
        let (k3x, k3v) = (
            dv + 0.5 * h * k2v,
            accel(d + 0.5 * h * k2x, dv + 0.5 * h * k2v),
        );
        let (k4x, k4v) = (dv + h * k3v, accel(d + h * k3x, dv + h * k3v));
        let d1 = d + h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
        let dv1 = dv + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        if d1 < 0.0 && t > 0.0 {
            // The overlap closes within this step, where the force is ~ sqrt(delta) small:
            // the crossing by linear interpolation.
            let f = d / (d - d1);
            return (-(dv + (dv1 - dv) * f) / v, t + f * h);
        }
        (d, dv, t) = (d1, dv1, t + h);
    }
}

/// The worst |e - e_ref| over three contact phases (off the step grid).
fn worst_e_error(s: &CollisionSetup<f64, Hertz>, v: f64, e_ref: f64) -> f64 {
    [0.13, 0.37, 0.71]
        .iter()
        .map(|&ph| (run::<Smooth>(s, &head_on(v, ph)).e - e_ref).abs())
        .fold(0.0, f64::max)
}

#[test]
fn the_contact_time_constant_is_the_energy_integral() {
    // t_c = 2 (delta_max / v) int_0^1 (1 - x^{5/2})^{-1/2} dx; with x = 1 - s^2 the integrand
    // 2 s / sqrt(1 - (1 - s^2)^{5/2}) is smooth (2 / sqrt(5/2) at s = 0), and composite Simpson
    // with 2000 panels is exact to ~1e-13.
    let g = |s: f64| {
        if s == 0.0 {
            2.0 / 2.5f64.sqrt()
        } else {
            2.0 * s / (1.0 - (1.0 - s * s).powf(2.5)).sqrt()
        }
    };
    let n = 2000;
    let h = 1.0 / n as f64;
    let sum: f64 = (0..=n)
        .map(|k| {
            let w = if k == 0 || k == n {
                1.0
            } else if k % 2 == 1 {
                4.0
            } else {
                2.0
            };
            w * g(k as f64 * h)
        })
        .sum();
    let integral = sum * h / 3.0;
    assert!((2.0 * integral - HERTZ_TIME).abs() < 1e-10, "{integral}");
}

#[test]
fn undamped_collisions_are_elastic_and_last_hertz_time() {
    // The closed form t_c = 2.9433 (5 m* / (4 K))^{2/5} v^{-1/5} (module docs of
    // dem::contact::hertz), checked first against the independent RK4 integration, then the DEM
    // against it: second order in dt (the error falls by more than 3 from t_c/200 to t_c/400)
    // and, at t_c/400, t_c to 1e-4 and e to 1e-5 (the linear law's accuracy targets).
    for v in [0.5, 1.0, 2.0] {
        let t_c = setup(Integrator::AdamsBashforth2, 0.0, 0.0, v, 50.0)
            .scene()
            .contact_time();
        let (e_ref, t_ref) = reference(0.0, v, 1e5);
        assert!(
            (e_ref - 1.0).abs() < 1e-9 && (t_ref / t_c - 1.0).abs() < 1e-9,
            "{t_ref} {t_c}"
        );
        for integrator in BOTH {
            let err = |spt: f64| {
                let o = run::<Smooth>(&setup(integrator, 0.0, 0.0, v, spt), &head_on(v, 0.37));
                ((o.duration / t_c - 1.0).abs(), (o.e - 1.0).abs())
            };
            let ((t200, e200), (t400, e400)) = (err(200.0), err(400.0));
            assert!(
                t400 < t200 / 3.0 && e400 < e200 / 3.0,
                "{integrator:?} v {v}"
            );
            assert!(
                t400 < 1e-4 && e400 < 1e-5,
                "{integrator:?} v {v}: {t400:.2e} {e400:.2e}"
            );
        }
    }
}

#[test]
fn damped_restitution_matches_the_independent_integration() {
    // The reference integrates the law's normal ODE by RK4 at t_c/1e5 (converged: halving its
    // step moves e by < 1e-9). The DEM converges to it at order >= 1 (the sqrt(delta) dashpot
    // has a kink in time at the touch, so the error falls by more than 2 per halving) and is
    // within 1e-4 at t_c/400, over three contact phases and both integrators.
    for v in [0.5, 1.0, 2.0] {
        let (e_ref, _) = reference(30.0, v, 1e5);
        let (e_fine, _) = reference(30.0, v, 2e5);
        assert!((e_ref - e_fine).abs() < 1e-9);
        for integrator in BOTH {
            let coarse = worst_e_error(&setup(integrator, 30.0, 0.0, v, 200.0), v, e_ref);
            let fine = worst_e_error(&setup(integrator, 30.0, 0.0, v, 400.0), v, e_ref);
            assert!(
                fine < coarse / 2.0,
                "{integrator:?} v {v}: {coarse:.2e} -> {fine:.2e}"
            );
            assert!(fine < 1e-4, "{integrator:?} v {v}: {fine:.2e}");
        }
    }
}

#[test]
fn restitution_falls_with_speed_as_v_to_the_one_fifth() {
    // Scaled by delta_max and delta_max / v, the dashpot's coefficient grows as v^{1/5}
    // (module docs), so for weak damping 1 - e ~ v^{1/5}: a fourfold speed multiplies 1 - e by
    // 4^{1/5} = 1.3195, up to a relative correction of the order of 1 - e itself (5e-3 here).
    let loss = |v: f64| {
        1.0 - run::<Smooth>(
            &setup(Integrator::AdamsBashforth2, 3.0, 0.0, v, 400.0),
            &head_on(v, 0.37),
        )
        .e
    };
    let (slow, fast) = (loss(0.5), loss(2.0));
    assert!(slow > 0.0 && slow < 1e-2, "{slow}");
    let ratio = fast / slow;
    assert!((ratio / 4f64.powf(0.2) - 1.0).abs() < slow, "{ratio}");
}

#[test]
fn grazing_impacts_slide_on_waltons_line_up_to_the_turn_of_the_frame() {
    // Sliding throughout, the tangential impulse is mu times the normal one, so
    // beta = -1 + mu (1 + e) A cot(gamma), A = 1 + m sigma^2 / (4 I) = 3 (Walton), in a frame
    // that does not turn; the line of centres turns by phi during the contact, which moves beta
    // by O(phi). So |beta - Walton| <= phi, and the gap closes as phi ~ v^{4/5} -> 0.
    let mut gaps = Vec::new();
    for v in [0.1, 0.025] {
        let s = setup(Integrator::AdamsBashforth2, 30.0, 0.2, v, 200.0);
        for cot in [0.1, 0.3] {
            let o = run::<Frictional>(&s, &Impact::new(v, cot));
            assert!(
                o.sliding_steps as f64 >= 0.99 * o.contact_steps as f64,
                "{o:?}"
            );
            let walton = -1.0 + 0.2 * (1.0 + o.e) * 3.0 * cot;
            let gap = (o.beta - walton).abs();
            assert!(
                gap <= o.turn.abs(),
                "v {v} cot {cot}: {} vs {walton}, turn {}",
                o.beta,
                o.turn
            );
            gaps.push(gap);
        }
    }
    assert!(
        gaps[2] < gaps[0] / 2.0 && gaps[3] < gaps[1] / 2.0,
        "{gaps:?}"
    );
}
