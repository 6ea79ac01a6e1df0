//! The error of the single-precision kernel against the f64 one (docs/precision.md): head-on
//! and oblique restitution through the DEM, the energy of an elastic gas, and the statistics of
//! a short frictional shear run, for `f32` (always through libm).
//!
//! With `--features micromath` (this crate's feature, which enables `granshear-kernel/micromath`
//! and so adds the scalar type `F32Fast`, f32 through micromath's approximations), the module
//! `fast` also checks `F32Fast`: its closed-form restitution within micromath's documented
//! accuracy, and its DEM bit-identical to `f32`'s (the DEM step calls only arithmetic, `sqrt` and
//! `hypot`, which stay libm's in `F32Fast`, and `floor`, which micromath computes exactly in the
//! range used). The `f32` tests are the same in both builds: the feature only adds a type.
//!
//! Layout: `collisions` (two-body experiments and the round-off model), `ensembles` (gas and
//! shear runs, two-sample statistics), `tables` (the ignored tests that print the page's
//! tables), `fast` (the `F32Fast` checks); the `f32` tests are here.

#[path = "f32_error/collisions.rs"]
mod collisions;
#[path = "f32_error/ensembles.rs"]
mod ensembles;
#[cfg(feature = "micromath")]
#[path = "f32_error/fast.rs"]
mod fast;
#[path = "f32_error/tables.rs"]
mod tables;

use collisions::{beta_0_theory, e_theory, head_on_errors, oblique, roundoff_estimate, U32};
use ensembles::{gas, shear, shear_z_scores, z_score, ShearStats};
use granshear_kernel::dem::Scene;

// Tests (in debug: the shear one ~3 s, the gas ~2.5 s, the others < 0.3 s each).

#[test]
fn analytic_restitution_in_f32() {
    // libm: each step (sqrt, exp, sin, cos, divisions) rounds to ~1 ulp (6e-8): a few ulp
    // (measured 1.2e-8 in e, 3.0e-8 in beta_0); 1e-6 is ~16 ulp.
    let (e, b) = (e_theory::<f64>(), beta_0_theory::<f64>());
    let de = (e_theory::<f32>() - e).abs();
    let db = (beta_0_theory::<f32>() - b).abs();
    assert!(de < 1e-6, "libm e: {de:.2e}");
    assert!(db < 1e-6, "libm beta_0: {db:.2e}");
}

#[test]
fn head_on_restitution_in_f32() {
    // Measured at speed 1 (worst over 16 phases): |e32 - e64| = 1.6e-4 at t_c/50 (0.7 of the
    // round-off estimate), 4.8e-4 at t_c/200 (1.0 of it): f32's error does not fall with dt
    // (the estimate grows as sqrt(N)) and at t_c/200 it is 30 times f64's discretisation error
    // (1.5e-5). Assert twice the estimate for the f32 part, and f64's own bound of
    // tests/two_body.rs (1e-3 at t_c/50) plus that for the distance to the analytic e.
    let e = e_theory::<f64>();
    for spt in [50.0, 200.0] {
        let est = roundoff_estimate(spt, 1.0, 5.0);
        let (to_theory, to_f64, _) = head_on_errors::<f32>(spt, 1.0, false);
        let (f64_to_theory, _, _) = head_on_errors::<f64>(spt, 1.0, false);
        assert!(
            to_f64 < 2.0 * est,
            "t_c/{spt}: |e32 - e64| = {to_f64:.2e}, estimate {est:.2e}"
        );
        assert!(
            to_theory < f64_to_theory + 2.0 * est && to_theory < 1e-3 + 2.0 * est,
            "t_c/{spt}: |e32 - {e}| = {to_theory:.2e} (f64: {f64_to_theory:.2e})"
        );
    }
    // At speed 0.01 the overlap is 100 times smaller against the same position grid: the error
    // scales as 1/v (measured 1.5e-2 at t_c/50, 0.6 of the estimate 2.4e-2).
    let est = roundoff_estimate(50.0, 0.01, 5.0);
    let (_, to_f64, _) = head_on_errors::<f32>(50.0, 0.01, false);
    assert!(to_f64 < 2.0 * est, "speed 0.01: {to_f64:.2e} vs {est:.2e}");
}

#[test]
fn oblique_restitution_in_f32() {
    // collision::experiment at speed 1, AB2, cot(gamma) = 1e4 (sticking), 1 (crossover
    // region), 0.3 (sliding). Measured: |de| <= 8.3e-4, |dbeta| <= 1.9e-4 (largest at cot 0.3
    // and 1). The model: e suffers the head-on round-off at the normal speed |G_n| (measured
    // 0.05-1.0 of the estimate), beta the same at |G| (measured <= 0.7 of it); assert twice that.
    for spt in [50.0, 200.0] {
        for cot in [1e4, 1.0, 0.3] {
            let (e64, b64) = oblique::<f64>(spt, 1.0, cot);
            let (e32, b32) = oblique::<f32>(spt, 1.0, cot);
            let g_n = cot / (1.0 + cot * cot).sqrt();
            let e_bound = 2.0 * roundoff_estimate(spt, g_n, 5.0);
            let b_bound = 2.0 * roundoff_estimate(spt, 1.0, 5.0);
            assert!(
                (e32 - e64).abs() < e_bound,
                "t_c/{spt} cot {cot}: e {e32} vs {e64}, bound {e_bound:.2e}"
            );
            assert!(
                (b32 - b64).abs() < b_bound,
                "t_c/{spt} cot {cot}: beta {b32} vs {b64}, bound {b_bound:.2e}"
            );
        }
    }
}

#[test]
fn elastic_gas_energy_in_f32() {
    // rms relative energy error over t in [0, 2] (100 discs, theta 4), seeds 1-3. f64's is the
    // integrator's O(dt^2) error (1.3e-4 to 1.8e-4 at t_c/50, 3.6e-6 to 4.9e-6 at t_c/200);
    // f32 adds round-off, which random-walks: ~ sqrt(N) u for N steps, u = 2^-24 = 6e-8.
    //
    // At t_c/50 the round-off (sqrt(N) u = 3e-6) is 2% of the integration error, but the f32 and
    // f64 runs of one seed are different trajectories after a few hundred steps (chaos), and the
    // rms error of one run depends on its collisions (seed to seed: 1.3-1.8e-4). So compare the
    // two sets of three seeds statistically: within 4 standard errors (measured means 1.47e-4
    // f64, 1.46e-4 f32).
    let n = |spt: f64| 2.0 * spt / Scene::<f64>::thesis().contact_time();
    let (a, b): (Vec<f64>, Vec<f64>) = (1..=3)
        .map(|seed| (gas::<f64>(50.0, seed, 2.0).0, gas::<f32>(50.0, seed, 2.0).0))
        .unzip();
    let z = z_score(&a, &b);
    assert!(
        z.abs() < 4.0,
        "t_c/50: rms f64 {a:.3?}, f32 {b:.3?}, z = {z:.2}"
    );
    // At t_c/200 the round-off dominates: the round-off part sqrt(rms32^2 - rms64^2) measured
    // 1.7-3.0 sqrt(N) u (3.3 at t_c/800): f32 is 2-5 times worse than f64 here and does not
    // improve with dt (at t_c/800 it is 1.4-3.9e-5, 55-95 times f64's). Assert
    // rms32 < rms64 + 6 sqrt(N) u per seed (the different trajectories move rms64 by ~1e-6,
    // 5% of the bound).
    for seed in 1..=3 {
        let (r64, _) = gas::<f64>(200.0, seed, 2.0);
        let (r32, _) = gas::<f32>(200.0, seed, 2.0);
        let bound = r64 + 6.0 * n(200.0).sqrt() * U32;
        assert!(
            r32 < bound,
            "t_c/200 seed {seed}: rms f32 {r32:.2e}, f64 {r64:.2e}, bound {bound:.2e}"
        );
    }
}

#[test]
fn shear_statistics_in_f32_match_f64() {
    // Chaos: the f32 and f64 runs of one seed separate (rms distance 1.7e-6 at the start, from
    // rounding the initial state, 5e-3 after 3,000 steps, 0.35 after 10,000, 3.2 after 20,000),
    // so no trajectory is compared. Instead two independent ensembles, f64 seeds 1-6 and f32
    // seeds 7-12, 3,000 steps of the 400-disc shear cell: the mean energy in four windows and
    // u_x, theta in eight slabs over the second half. f32's round-off per collision (~2e-3 in e
    // at normal speed 1 for x up to 51 by the estimate above, mostly random) moves the fields far
    // less than the run-to-run spread (~2% in E, ~0.05 in u_x), so every
    // field must agree within 4 standard errors of the difference: Student's t with 10 degrees
    // of freedom exceeds 4 with probability 0.25%, and the seeds are fixed, so this is a
    // deterministic check of "indistinguishable at this sample size" (measured: max |z| in
    // docs/precision.md; f64 against f64 of other seeds gives the same spread of z).
    let steps = 3000;
    let a: Vec<ShearStats> = (1..=6).map(|s| shear::<f64>(s, steps)).collect();
    let b: Vec<ShearStats> = (7..=12).map(|s| shear::<f32>(s, steps)).collect();
    for (name, z) in shear_z_scores(&a, &b) {
        assert!(z.abs() < 4.0, "{name}: f32 - f64 = {z:.2} standard errors");
    }
}
