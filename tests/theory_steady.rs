//! Verification of the steady Couette solution (SPEC 5, thesis ch. 6), uniform shear and
//! Bagnold (SPEC 8), existence (thesis sec. 6.4) and the fit of (p, tau) (sec. 6.2).

use granshear_kernel::theory::coeffs::{CoefficientSet, Coefficients};
use granshear_kernel::theory::fit::FitOptions;
use granshear_kernel::theory::steady::{existence_band, Couette, Method, SteadyError};
use granshear_kernel::theory::uniform::{
    bagnold_prefactor, bagnold_tau, critical_eps, printed_bagnold_prefactor, printed_shear_rate,
    shear_rate, UniformShear,
};
use granshear_tests::{couette_profile, fit_profile};

const H: f64 = 180.0;

/// The thesis's fits (sec. 6.2): p = 0.10, tau = -0.0017, nu_bar = 0.12, with e_eff = 0.798
/// (rotation) and the bare e = 0.85 (no rotation).
fn thesis_cases() -> [(f64, f64, f64, f64); 2] {
    [(0.798, 0.10, -0.0017, 0.12), (0.85, 0.10, -0.0017, 0.12)]
}

fn grid(n: usize) -> Vec<f64> {
    (0..n)
        .map(|k| -H / 2.0 + H * k as f64 / (n - 1) as f64)
        .collect()
}

#[test]
fn quadrature_and_shooting_agree_and_meet_the_mean() {
    let y = grid(181);
    for (e, p, tau, nu_bar) in thesis_cases() {
        let prob = Couette::new(
            Coefficients::new(e, CoefficientSet::Printed).unwrap(),
            p,
            tau,
            H,
        )
        .unwrap();
        let q = prob.solve(nu_bar, Method::Quadrature, 1e-12).unwrap();
        let s = prob.solve(nu_bar, Method::Shooting, 1e-12).unwrap();
        let (mut nq, mut tq, mut uq) = (vec![0.0; 181], vec![0.0; 181], vec![0.0; 181]);
        let (mut ns, mut ts, mut us) = (vec![0.0; 181], vec![0.0; 181], vec![0.0; 181]);
        prob.fill(&q, &y, &mut nq, &mut tq, &mut uq).unwrap();
        prob.fill(&s, &y, &mut ns, &mut ts, &mut us).unwrap();
        // The requirement: 1e-6 in nu(y). Measured agreement is ~1e-12 (the quadrature's
        // panel error and the integrator's rtol 1e-12), so this is a loose bound.
        let worst = (0..181).fold(0.0f64, |w, k| w.max((nq[k] - ns[k]).abs()));
        println!("e = {e}: max |nu_quad - nu_shoot| = {worst:e}");
        for k in 0..181 {
            assert!(
                (nq[k] - ns[k]).abs() < 1e-6,
                "nu at y = {}: {} vs {}",
                y[k],
                nq[k],
                ns[k]
            );
            // u_x and theta follow from nu algebraically and by one more integral: same bound.
            assert!((uq[k] - us[k]).abs() < 1e-6);
            assert!((tq[k] - ts[k]).abs() < 1e-6 * tq[k]);
        }
        // Mean constraint to 1e-10, checked independently: the shooting integral of nu dy from
        // the quadrature's nu(0) (shooting is accurate to ~1e-12 here).
        assert!(q.mean_residual.abs() < 1e-10);
        let check = prob.profile(q.profile.nu0, Method::Shooting).unwrap();
        assert!(
            (check.mean - nu_bar).abs() < 1e-10,
            "{}",
            check.mean - nu_bar
        );
        // Symmetry: nu even, u_x odd. The two walls are the same computation mirrored, so they
        // agree to rounding (1e-14).
        assert!((nq[0] - nq[180]).abs() < 1e-14 && (uq[0] + uq[180]).abs() < 1e-14);
    }
}

/// nu, u_x at y0 + j h for j = -4..=4 (quadrature output at arbitrary points).
fn stencil(
    prob: &Couette<f64>,
    sol: &granshear_kernel::theory::steady::SteadySolution<f64>,
    y0: &[f64],
    h: f64,
) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let ys: Vec<f64> = y0
        .iter()
        .flat_map(|y| (-4..=4).map(move |j| y + j as f64 * h))
        .collect();
    let n = ys.len();
    let (mut nu, mut th, mut ux) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    prob.fill(sol, &ys, &mut nu, &mut th, &mut ux).unwrap();
    (nu, th, ux)
}

/// 4th-order central first derivative at index c of a uniform sample with step h.
fn d1(f: &[f64], c: usize, h: f64) -> f64 {
    (f[c - 2] - 8.0 * f[c - 1] + 8.0 * f[c + 1] - f[c + 2]) / (12.0 * h)
}

#[test]
fn stresses_are_constant_and_the_energy_equation_holds() {
    let (e, p, tau, nu_bar) = thesis_cases()[0];
    let c = Coefficients::new(e, CoefficientSet::Printed).unwrap();
    let prob = Couette::new(c, p, tau, H).unwrap();
    let sol = prob.solve(nu_bar, Method::Quadrature, 1e-12).unwrap();
    // Interior points of the 181-point grid (the stencil needs 4 h of room inside the walls).
    // Step of the difference stencils: the steepest point (cluster edge, y = +-10) needs
    // h <= 0.05 for a 4th-order difference to reach 1e-8 (measured: 2.0e-6 at h = 0.2,
    // 1.3e-7 at h = 0.1, i.e. h^4); h = 0.025 gives ~5e-10 there.
    let h = 0.025;
    let y0: Vec<f64> = grid(181)
        .into_iter()
        .filter(|y| y.abs() <= H / 2.0 - 4.0 * h)
        .collect();
    let (nu, th, ux) = stencil(&prob, &sol, &y0, h);
    let mut worst_pxy = 0.0f64;
    let mut worst_energy = 0.0f64;
    for (i, _) in y0.iter().enumerate() {
        let o = 9 * i;
        let c4 = o + 4;
        // P_yy = p(nu) theta: the solution sets theta = p / p(nu), so rounding only.
        let pyy = c.p(nu[c4]).v * th[c4];
        assert!((pyy - p).abs() < 1e-8 * p);
        // P_xy = -(mu/2) theta^(1/2) du/dy with du/dy from a 4th-order difference of the output
        // u_x (truncation ~ h^4 u^(5)/30, see h above; interpolation error of the output is
        // smooth within a panel and ~1e-13 across).
        let pxy = -0.5 * c.mu(nu[c4]).v * th[c4].sqrt() * d1(&ux, c4, h);
        worst_pxy = worst_pxy.max(((pxy - tau) / tau).abs());
        // Energy: 0 = -tau du/dy - dq/dy - chi, with q = -kappa theta^(1/2) theta' -
        // lambda theta^(3/2) nu' from nested 4th-order differences of the output.
        let q_at = |k: usize| {
            let t = c.at(nu[k]);
            -t.kappa.v * th[k].sqrt() * d1(&th, k, h) - t.lambda.v * th[k].powf(1.5) * d1(&nu, k, h)
        };
        let q: Vec<f64> = (0..5).map(|j| q_at(o + 2 + j)).collect();
        let dq = (q[0] - 8.0 * q[1] + 8.0 * q[3] - q[4]) / (12.0 * h);
        let heat = -tau * d1(&ux, c4, h);
        let chi = c.chi(nu[c4], th[c4], 0.0);
        let r = heat - dq - chi;
        worst_energy = worst_energy.max(r.abs() / heat.max(chi));
    }
    println!("measured: P_xy relative spread {worst_pxy:e}, energy residual {worst_energy:e}");
    // 1e-8 relative to tau: see the error budget above.
    assert!(worst_pxy < 1e-8, "P_xy varies by {worst_pxy:e} relative");
    // The energy residual relative to the larger of heating and dissipation: nested differences
    // of the output: measured 1.9e-7 at h = 0.025 (rounding of nu amplified by 1/h^2 near the
    // cluster; 7e-9 where the profile is smooth); 1e-6 leaves a 5x margin.
    assert!(worst_energy < 1e-6, "energy residual {worst_energy:e}");
}

#[test]
fn uniform_shear_balances_energy_and_bagnold_scales_as_rate_squared() {
    for &e in &[0.5f64, 0.798, 0.95] {
        let c = Coefficients::<f64>::new(e, CoefficientSet::Printed).unwrap();
        for &nu in &[0.05f64, 0.12, 0.24, 0.5] {
            let u = UniformShear::from_shear_rate(&c, nu, 0.01);
            // Exact balance up to rounding of a few operations (1e-14 relative).
            assert!(u.energy_residual(&c).abs() < 1e-14 * (u.tau * u.shear_rate).abs());
            // Round trip a -> theta -> a: a sqrt of a square, a few ulps of 0.01 (1e-15).
            let back = UniformShear::from_temperature(&c, nu, u.theta);
            assert!((back.shear_rate - 0.01).abs() < 1e-15);
            // tau / a^2 is the same for every a (Bagnold), and equals -B(nu): both are a few
            // correctly rounded operations on the same numbers, so 1e-14 relative.
            let b = bagnold_prefactor(&c, nu);
            for &a in &[1e-3f64, 1e-2, 0.1, 1.0] {
                let s = UniformShear::from_shear_rate(&c, nu, a);
                assert!((s.tau / (a * a) + b).abs() < 1e-14 * b);
                assert!((bagnold_tau(&c, nu, a) - s.tau).abs() < 1e-14 * b * a * a);
            }
            // The printed (9.10), (9.11) differ from the derivation by (2/pi)^(1/4) exactly.
            let k = (2.0 / core::f64::consts::PI).powf(0.25);
            assert!((shear_rate(&c, nu, 0.3) / printed_shear_rate(&c, nu, 0.3) - k).abs() < 1e-14);
            assert!((printed_bagnold_prefactor(&c, nu) / b - k).abs() < 1e-14);
            // The uniform state's eps is the critical eps of the steady problem (two algebraically
            // equal expressions; rounding of ~10 operations: 1e-13).
            assert!(((u.tau / u.p_yy).powi(2) / critical_eps(&c, nu) - 1.0).abs() < 1e-13);
        }
    }
}

#[test]
fn existence_errors_fire_on_both_sides_of_the_boundary() {
    // Elastic limit: no dissipation.
    let c1 = Coefficients::new(1.0, CoefficientSet::Printed).unwrap();
    let prob = Couette::new(c1, 0.1, -0.0017, H).unwrap();
    assert_eq!(
        prob.solve(0.12, Method::Quadrature, 1e-12),
        Err(SteadyError::ElasticLimit)
    );
    // The band in eps for e = 0.798, nu_bar = 0.12: edges found to 1e-6 relative by bisection.
    let c = Coefficients::new(0.798, CoefficientSet::Printed).unwrap();
    let scan: Vec<f64> = (0..12)
        .map(|k| 1e-6 * 10f64.powf(k as f64 * 5.3 / 11.0))
        .collect();
    let band = existence_band(c, 0.12, H, &scan, 1e-6).unwrap().unwrap();
    let eps_max = band.eps_max;
    println!(
        "e = 0.798, nu_bar = 0.12: solutions for eps in [{:e}, {eps_max:e}]",
        band.eps_min
    );
    assert!(eps_max > 0.01 && eps_max < 0.1, "eps_max = {eps_max}");
    let at = |eps: f64| {
        Couette::new(c, 1.0, -eps.sqrt(), H)
            .unwrap()
            .solve(0.12, Method::Quadrature, 1e-12)
    };
    // 1% either side of a boundary bisected to 1e-6: well clear of its uncertainty.
    assert!(at(0.99 * eps_max).is_ok());
    let above = at(1.01 * eps_max);
    assert!(
        matches!(
            above,
            Err(SteadyError::ShearTooStrong { .. })
                | Err(SteadyError::TurningPoint { .. })
                | Err(SteadyError::BeyondPacking { .. })
        ),
        "{above:?}"
    );
    // Far above every eps_c: the error carries the bound.
    match at(0.2) {
        Err(SteadyError::ShearTooStrong { eps, eps_max }) => {
            assert!((eps - 0.2).abs() < 1e-15); // (sqrt(0.2))^2 rounds
                                                // The bound is the largest eps_c over the centres tried: between min and max eps_c.
            assert!(eps_max < 0.2 && eps_max > 0.05);
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn fit_recovers_the_stresses_of_a_synthetic_profile() {
    // A 180-slab profile made by the model itself at the thesis values: the fit must return them.
    let (e, p, tau, nu_bar) = thesis_cases()[0];
    let (profile, u_wall) = couette_profile(
        Coefficients::new(e, CoefficientSet::Printed).unwrap(),
        p,
        tau,
        nu_bar,
    );
    let mut opts = FitOptions::new(nu_bar, H);
    opts.set = CoefficientSet::Printed;
    let f = fit_profile(&profile, e, &opts).unwrap();
    // The misfit is flat in eps near the optimum (the profile depends weakly on eps << eps_c),
    // so tau is recovered less tightly than p: 1e-3 relative for both is what a 1e-6 golden
    // tolerance on log eps gives with margin.
    assert!(((f.p - p) / p).abs() < 1e-3, "p = {}", f.p);
    assert!(((f.tau - tau) / tau).abs() < 1e-3, "tau = {}", f.tau);
    assert!(f.residual < 1e-4);
    // The returned solution is at the fitted stresses (u_x at the wall ~ tau / sqrt(p)).
    assert!((f.solution.profile.u_wall / u_wall - 1.0).abs() < 1e-3);
}

#[test]
fn fit_can_also_recover_e() {
    // Synthetic profile at e = 0.798; the fit starts from e = 0.85 and searches e in [0.7, 0.9]
    // with a coarse tolerance (1e-3 on e and log eps) and a coarse eps scan to keep it fast.
    let (e, p, tau, nu_bar) = thesis_cases()[0];
    let (profile, _) = couette_profile(
        Coefficients::new(e, CoefficientSet::Printed).unwrap(),
        p,
        tau,
        nu_bar,
    );
    let mut opts = FitOptions::new(nu_bar, H);
    opts.set = CoefficientSet::Printed;
    opts.e_range = Some((0.7, 0.9));
    opts.tol = 1e-3;
    // A narrower, coarser eps scan: the synthetic optimum (2.9e-4) is well inside.
    opts.eps_range = (1e-5, 1e-2);
    opts.eps_scan = 8;
    let f = fit_profile(&profile, 0.85, &opts).unwrap();
    println!(
        "fitted e = {}, p = {}, tau = {}, solves {}",
        f.e, f.p, f.tau, f.solves
    );
    // Golden section to 1e-3 relative on e brackets 0.798 within ~1e-3; p within 1e-2.
    assert!((f.e - e).abs() < 2e-3, "e = {}", f.e);
    assert!(((f.p - p) / p).abs() < 1e-2, "p = {}", f.p);
}
