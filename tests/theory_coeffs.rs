//! Verification of the Jenkins-Richman transport functions (SPEC 4, thesis table 5.1).

use granshear_kernel::solve::jet::Jet;
use granshear_kernel::theory::coeffs::CoefficientSet;
use granshear_kernel::theory::coeffs::{e_eff, radial, Coefficients};

const PI: f64 = core::f64::consts::PI;

/// 8th-order central differences of the first and second derivative, step h.
/// Truncation error ~ h^8 f^(9) / 630; with h = 1e-2 and coefficients whose derivatives grow
/// like (1 - nu)^-k this is below 1e-12 for nu <= 0.5, while rounding contributes
/// ~ eps |f| / h ~ 1e-14 (first) and ~ eps |f| / h^2 ~ 1e-12 (second).
fn fd(f: &dyn Fn(f64) -> f64, x: f64, h: f64) -> (f64, f64) {
    let c1 = [4.0 / 5.0, -1.0 / 5.0, 4.0 / 105.0, -1.0 / 280.0];
    let c2 = [8.0 / 5.0, -1.0 / 5.0, 8.0 / 315.0, -1.0 / 560.0];
    let mut d1 = 0.0;
    let mut d2 = -205.0 / 72.0 * f(x);
    for k in 0..4 {
        let s = (k + 1) as f64 * h;
        d1 += c1[k] * (f(x + s) - f(x - s));
        d2 += c2[k] * (f(x + s) + f(x - s));
    }
    (d1 / h, d2 / (h * h))
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * (1.0 + b.abs())
}

#[test]
fn g_matches_its_closed_form_and_derivatives() {
    for &nu in &[0.0, 0.05, 0.12, 0.24, 0.5, 0.8] {
        let g = radial(nu);
        let w: f64 = 1.0 - nu;
        // Exact to rounding: the same rational function evaluated two ways (1e-14 relative).
        assert!(close(g.v, (16.0 - 7.0 * nu) / (16.0 * w * w), 1e-14));
        assert!(close(g.d, (25.0 - 7.0 * nu) / (16.0 * w * w * w), 1e-14));
        assert!(close(g.dd, (68.0 - 14.0 * nu) / (16.0 * w.powi(4)), 1e-14));
    }
    assert_eq!(radial(0.0f64).v, 1.0);
}

#[test]
fn dilute_limits_are_the_2d_chapman_enskog_values() {
    let nu = 1e-9;
    for &e in &[0.0, 0.5, 0.798, 0.85, 1.0] {
        let c = Coefficients::new(e, CoefficientSet::Printed).unwrap();
        let t = c.at(nu);
        // Relative corrections are O(nu) = 1e-9: tolerance 1e-8.
        assert!(close(t.p.v / nu, 0.5, 1e-8), "ideal gas p = nu theta / 2");
        assert!(close(
            t.eta.v / (nu * nu),
            (1.0 + e) / (2.0 * PI).sqrt(),
            1e-8
        ));
        assert!(close(t.mu.v, (PI / 2.0).sqrt() / (7.0 - 3.0 * e), 1e-8));
        assert!(close(
            t.kappa.v,
            (2.0 * PI).sqrt() / ((1.0 + e) * (19.0 - 15.0 * e)),
            1e-8
        ));
        let lam0 = -(PI / 2.0).sqrt() * 3.0 * e * (1.0 - e) / (2.0 * (19.0 - 15.0 * e));
        assert!((t.lambda.v - lam0).abs() < 1e-8);
    }
    // Elastic discs: mu = 2 eta_CE and kappa = lambda_CE in the thesis units
    // (eta_CE = (1/2) sqrt(T/pi), lambda_CE = 2 sqrt(T/pi), T = theta/2, stress unit 4/pi).
    let c = Coefficients::new(1.0, CoefficientSet::Printed).unwrap();
    let t = c.at(1e-12);
    let stress_unit = 4.0 / PI; // rho_p (U/2)^2 with rho_p = m / (pi sigma^2 / 4)
    let eta_ce = 0.5 / (2.0 * PI).sqrt(); // (1/2) sqrt(T/pi) per theta^(1/2)
    let lambda_ce = 2.0 / (2.0 * PI).sqrt() * 0.5; // 2 sqrt(T/pi) dT/dtheta per theta^(1/2)
    assert!(close(t.mu.v, 2.0 * eta_ce / stress_unit, 1e-10));
    assert!(close(t.kappa.v, lambda_ce / stress_unit, 1e-10));
    assert_eq!(t.lambda.v, 0.0);
}

#[test]
fn analytic_derivatives_match_high_order_finite_differences() {
    type Fun = fn(&Coefficients<f64>, f64) -> Jet<f64>;
    let funs: [(&str, Fun); 6] = [
        ("g", |c, x| c.g(x)),
        ("p", |c, x| c.p(x)),
        ("eta", |c, x| c.eta(x)),
        ("mu", |c, x| c.mu(x)),
        ("kappa", |c, x| c.kappa(x)),
        ("lambda", |c, x| c.lambda(x)),
    ];
    for &e in &[0.6, 0.798, 0.85, 0.95] {
        let c = Coefficients::new(e, CoefficientSet::Printed).unwrap();
        for &nu in &[0.05, 0.12, 0.24, 0.4, 0.5] {
            for (name, fun) in funs.iter() {
                let j = fun(&c, nu);
                let (d1, d2) = fd(&|x| fun(&c, x).v, nu, 1e-2);
                // See `fd` for the error budget: 1e-9 relative leaves a wide margin.
                assert!(
                    close(j.d, d1, 1e-9),
                    "{name}' at nu={nu}, e={e}: {} vs {d1}",
                    j.d
                );
                assert!(
                    close(j.dd, d2, 1e-8),
                    "{name}'' at nu={nu}, e={e}: {} vs {d2}",
                    j.dd
                );
            }
            // `at` agrees with the single functions bit for bit.
            let t = c.at(nu);
            assert_eq!(t.mu, c.mu(nu));
            assert_eq!(t.lambda, c.lambda(nu));
        }
    }
}

#[test]
fn e_eff_and_chi_identities() {
    assert!(close(e_eff(0.85, 0.2), 0.798, 1e-14));
    let c = Coefficients::new(0.798, CoefficientSet::Printed).unwrap();
    for &(nu, th) in &[(0.1, 0.3), (0.3, 0.01)] {
        // (6.12): chi = (1 - e) eta theta^(3/2) when div u = 0; rounding only (1e-14).
        let chi = c.chi(nu, th, 0.0);
        assert!(close(
            chi,
            (1.0 - 0.798) * c.eta(nu).v * th * th.sqrt(),
            1e-14
        ));
    }
}

#[test]
fn torquato_radial_distribution_is_hendersons_below_freezing_and_diverges_at_rcp() {
    use granshear_kernel::theory::coeffs::{Radial, TORQUATO_FREEZING, TORQUATO_RCP};
    for set in [CoefficientSet::Printed, CoefficientSet::Corrected] {
        let h = Coefficients::new(0.8, set).unwrap();
        let t = h.with_radial(Radial::Torquato);
        // The same branch below the freezing point: identical to the bit.
        for &nu in &[0.0, 0.1, 0.4, TORQUATO_FREEZING] {
            assert_eq!(h.at(nu), t.at(nu));
            assert_eq!(h.values(nu), t.values(nu));
        }
        // Continuous at the freezing point (the dense branch at its start equals Henderson's
        // value there, to rounding).
        let nf = TORQUATO_FREEZING;
        let above = t.g(nf + 1e-12).v;
        assert!(close(above, h.g(nf).v, 1e-10));
        // A simple pole at random close packing: g (nu_c - nu) is constant on the dense branch.
        let k = |nu: f64| t.g(nu).v * (TORQUATO_RCP - nu);
        assert!(close(k(0.7), k(0.8199), 1e-12));
        assert_eq!(t.max_density(), TORQUATO_RCP);
        // Jets on the dense branch against 8th-order differences of the values (tolerance as
        // in the Henderson tests; the pole is 0.04 away at 0.78, h = 1e-3 keeps 8 h < 0.04).
        for &nu in &[0.72, 0.78] {
            let j = t.at(nu);
            let check = |name: &str,
                         jet: granshear_kernel::solve::jet::Jet<f64>,
                         f: &dyn Fn(f64) -> f64| {
                let (d1, d2) = fd(f, nu, 1e-3);
                assert!(close(jet.d, d1, 1e-7), "{name}' at {nu}: {} vs {d1}", jet.d);
                assert!(
                    close(jet.dd, d2, 1e-5),
                    "{name}'' at {nu}: {} vs {d2}",
                    jet.dd
                );
            };
            check("g", j.g, &|x| t.g(x).v);
            check("p", j.p, &|x| t.p(x).v);
            check("mu", j.mu, &|x| t.mu(x).v);
            check("kappa", j.kappa, &|x| t.kappa(x).v);
            check("lambda", j.lambda, &|x| t.lambda(x).v);
            check("chi0", j.chi0, &|x| t.chi0(x).v);
            // values() agrees with the jets on this branch too.
            let v = t.values(nu);
            assert!(
                close(v.g, j.g.v, 1e-14) && close(v.p, j.p.v, 1e-14) && close(v.dp, j.p.d, 1e-13)
            );
            assert!(close(v.lambda, j.lambda.v, 1e-13) && close(v.kappa, j.kappa.v, 1e-14));
        }
    }
}
