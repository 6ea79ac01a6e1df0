//! The corrected coefficient set (`CoefficientSet::Corrected`, docs/theory.md) checked against
//! references that do not come from the code under test: closed forms derived by hand from the
//! module doc of `theory::coeffs` (written out independently here), a second solver, and the
//! eigenvalue solver against the characteristic polynomial.
//!
//! `cargo test --release -p granshear-tests --test theory_corrected -- --ignored --nocapture`
//! prints the printed | corrected tables of docs/results/ (uniform shear, Bagnold, eps_c, the
//! existence band at the thesis's e, the nearest steady solutions, the existence bands on a scan
//! ten times finer than the map's, the banding onset).

use granshear_kernel::theory::coeffs::{e_eff, CoefficientSet, Coefficients};
use granshear_kernel::theory::stability::dispersion::{growth, spectrum};
use granshear_kernel::theory::stability::{BaseState, Coefficients as Linear, Variant};
use granshear_kernel::theory::steady::{existence_band, Couette, Method, SteadyError};
use granshear_kernel::theory::uniform::{bagnold_prefactor, critical_eps, UniformShear};

const PI: f64 = core::f64::consts::PI;
const H: f64 = 180.0;
const SETS: [CoefficientSet; 2] = [CoefficientSet::Printed, CoefficientSet::Corrected];

fn g(nu: f64) -> f64 {
    (16.0 - 7.0 * nu) / (16.0 * (1.0 - nu) * (1.0 - nu))
}

/// p(nu) of table 5.1, written out again.
fn p_hand(e: f64, nu: f64) -> f64 {
    nu * (1.0 + (1.0 + e) * nu * g(nu)) / 2.0
}

/// mu(nu), written out from the formulas in words: table 5.1 as printed, and for the corrected
/// set the printed 1/((7-3e) g) and its two cross terms times 2/(1+e) (the first-Sonine
/// collision frequency), the collisional 1/pi term unchanged.
fn mu_hand(set: CoefficientSet, e: f64, nu: f64) -> f64 {
    let s7 = 7.0 - 3.0 * e;
    let k = match set {
        CoefficientSet::Printed => 1.0,
        CoefficientSet::Corrected => 2.0 / (1.0 + e),
    };
    let gg = g(nu);
    (PI / 2.0).sqrt()
        * (k / (s7 * gg)
            + k * (1.0 + e) * (3.0 * e + 1.0) * nu / (4.0 * s7)
            + (k * (1.0 + e) * (3.0 * e - 1.0) / (8.0 * s7) + 1.0 / PI) * (1.0 + e) * nu * nu * gg)
}

/// chi0(nu) = chi / theta^(3/2) at div u = 0: the printed (5.50) (1 - e^2) nu^2 g / sqrt(2 pi),
/// and the 2D collision integral's (1 - e^2) sqrt(2/pi) nu^2 g (twice it).
fn chi0_hand(set: CoefficientSet, e: f64, nu: f64) -> f64 {
    let base = (1.0 - e * e) * nu * nu * g(nu);
    match set {
        CoefficientSet::Printed => base / (2.0 * PI).sqrt(),
        CoefficientSet::Corrected => base * (2.0 / PI).sqrt(),
    }
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn corrected_uniform_shear_follows_from_the_printed_by_the_algebra() {
    // a^2 = 2 chi0 theta / mu, so at the same a the temperature scales as mu / chi0: with chi0
    // doubled, theta_corr = theta_print (mu_corr / mu_print) / 2. The viscosities come from the
    // hand-written formulas above, not from the code.
    for &e in &[0.5, 0.798, 0.85, 0.95] {
        let pr = Coefficients::new(e, CoefficientSet::Printed).unwrap();
        let co = Coefficients::new(e, CoefficientSet::Corrected).unwrap();
        for &nu in &[0.01, 0.12, 0.24, 0.5] {
            for &a in &[2.0 / 180.0, 0.1] {
                let up = UniformShear::from_shear_rate(&pr, nu, a);
                let uc = UniformShear::from_shear_rate(&co, nu, a);
                let ratio = mu_hand(CoefficientSet::Corrected, e, nu)
                    / mu_hand(CoefficientSet::Printed, e, nu);
                // A few roundings on each side: 1e-13 relative.
                assert!(
                    rel(uc.theta, up.theta * ratio / 2.0) < 1e-13,
                    "e {e} nu {nu}"
                );
                // Both stresses from the same theta: P_yy = p theta, tau = -mu theta^(1/2) a / 2.
                assert!(rel(uc.p_yy, p_hand(e, nu) * uc.theta) < 1e-13);
                let tau = -mu_hand(CoefficientSet::Corrected, e, nu) * uc.theta.sqrt() * a / 2.0;
                assert!(rel(uc.tau, tau) < 1e-13);
                // Heating = the collision integral's dissipation.
                let chi = chi0_hand(CoefficientSet::Corrected, e, nu) * uc.theta.powf(1.5);
                assert!(rel(-uc.tau * a, chi) < 1e-13);
            }
        }
    }
}

#[test]
fn corrected_bagnold_prefactor_has_its_closed_form() {
    // tau = -B a^2, B = mu^(3/2) / (2 sqrt(2 chi0)); with chi0 = (1 - e^2) sqrt(2/pi) nu^2 g:
    // B = (pi/2)^(1/4) mu^(3/2) / (2 sqrt(2) (1 - e^2)^(1/2) nu g^(1/2)).
    for &e in &[0.6, 0.798, 0.85, 0.95] {
        let co = Coefficients::new(e, CoefficientSet::Corrected).unwrap();
        for &nu in &[0.05, 0.12, 0.24, 0.4] {
            let mu = mu_hand(CoefficientSet::Corrected, e, nu);
            let b = (PI / 2.0).powf(0.25) * mu.powf(1.5)
                / (2.0 * 2f64.sqrt() * (1.0 - e * e).sqrt() * nu * g(nu).sqrt());
            assert!(rel(bagnold_prefactor(&co, nu), b) < 1e-13, "e {e} nu {nu}");
            let u = UniformShear::from_shear_rate(&co, nu, 0.3);
            assert!(rel(-u.tau / 0.09, b) < 1e-13);
        }
    }
}

#[test]
fn corrected_dilute_critical_eps_has_its_closed_form() {
    // eps_c = chi0 mu / (2 P^2). As nu -> 0: chi0 -> (1 - e^2) sqrt(2/pi) nu^2, mu -> the
    // kinetic 2 sqrt(pi/2) / ((1 + e)(7 - 3e)), P -> nu/2, so eps_c(0) = 4 (1 - e)/(7 - 3e)
    // (printed: (1 - e^2)/(7 - 3e); ratio 4/(1 + e)).
    for &e in &[0.5, 0.7, 0.798, 0.85, 0.9, 0.99] {
        let co = Coefficients::new(e, CoefficientSet::Corrected).unwrap();
        let pr = Coefficients::new(e, CoefficientSet::Printed).unwrap();
        let want_c = 4.0 * (1.0 - e) / (7.0 - 3.0 * e);
        let want_p = (1.0 - e * e) / (7.0 - 3.0 * e);
        // The corrections are O(nu): 1e-7 relative at nu = 1e-8.
        assert!(rel(critical_eps(&co, 1e-8), want_c) < 1e-7, "e {e}");
        assert!(rel(critical_eps(&pr, 1e-8), want_p) < 1e-7, "e {e}");
    }
}

#[test]
fn corrected_steady_quadrature_agrees_with_shooting() {
    // Inside the corrected set's existence bands (`granshear steady --existence-map`; at the
    // thesis's eps = 2.9e-4 there is no solution, next test): e_eff = 0.798 at eps = 0.09 (band
    // [0.0777, 0.1213]), e = 0.85 at eps = 0.0342, 1% above the lower edge 0.03387 (the centre
    // next to close packing, nu(0) = 0.9062), and at 0.04 (band [0.0339, 0.1007]), and the
    // dense gas nu_bar = 0.24 at e = 0.85, eps = 0.0942 (band [0.0927, 0.0956]). The quadrature
    // of (6.17)-(6.20) against Dormand-Prince on (6.16), which uses neither the first integral
    // nor the substitution.
    let y: Vec<f64> = (0..181).map(|k| -90.0 + k as f64).collect();
    for &(e, tau, nu_bar) in &[
        (0.798, -0.03, 0.12),
        (0.85, -0.0185, 0.12),
        (0.85, -0.02, 0.12),
        (0.85, -0.0307, 0.24),
    ] {
        let c = Coefficients::new(e, CoefficientSet::Corrected).unwrap();
        let prob = Couette::new(c, 0.1, tau, H).unwrap();
        let q = prob.solve(nu_bar, Method::Quadrature, 1e-12).unwrap();
        let s = prob.solve(nu_bar, Method::Shooting, 1e-12).unwrap();
        let n = y.len();
        let (mut nq, mut tq, mut uq) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        let (mut ns, mut ts, mut us) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        prob.fill(&q, &y, &mut nq, &mut tq, &mut uq).unwrap();
        prob.fill(&s, &y, &mut ns, &mut ts, &mut us).unwrap();
        let worst = (0..n).fold(0.0f64, |w, k| w.max((nq[k] - ns[k]).abs()));
        println!("e {e}, tau {tau}, nu_bar {nu_bar}: max |nu_quad - nu_shoot| = {worst:e}");
        for k in 0..n {
            // The 1e-6 (the printed set's agreement is ~3e-13).
            assert!((nq[k] - ns[k]).abs() < 1e-6, "e {e} y {}", y[k]);
            assert!((uq[k] - us[k]).abs() < 1e-6);
            assert!((tq[k] - ts[k]).abs() < 1e-6 * tq[k]);
        }
        // The mean, checked by the shooting integral from the quadrature's centre.
        let check = prob.profile(q.profile.nu0, Method::Shooting).unwrap();
        assert!((check.mean - nu_bar).abs() < 1e-10);
        // theta = p / P(nu) along the profile (P written out by hand).
        for k in 0..n {
            assert!(rel(tq[k], 0.1 / p_hand(e, nq[k])) < 1e-9);
        }
    }
}

#[test]
fn thesis_fit_has_no_corrected_solution_and_the_lower_edge_is_where_packing_fails() {
    // At p = 0.10, tau = -0.0017 (eps = 2.9e-4) the corrected set's doubled dissipation and
    // halved collisional conductivity make the cluster too narrow to hold nu_bar = 0.12 even at
    // close packing (the mean there is 0.085 at e_eff = 0.798, 0.102 at e = 0.85).
    for e in [e_eff(0.85, 0.2), 0.85] {
        let c = Coefficients::new(e, CoefficientSet::Corrected).unwrap();
        let prob = Couette::new(c, 0.10, -0.0017, H).unwrap();
        match prob.solve(0.12, Method::Quadrature, 1e-12) {
            Err(SteadyError::BeyondPacking { mean_at_packing }) => {
                assert!(mean_at_packing < 0.12 && mean_at_packing > 0.05)
            }
            other => panic!("e {e}: {other:?}"),
        }
        // The band's lower edge, bisected to 1e-6: a solution 1% above it, BeyondPacking 1%
        // below it, and the centre approaching close packing at the edge.
        let scan: Vec<f64> = (0..40)
            .map(|k| 1e-5 * 10f64.powf(k as f64 * 4.3 / 39.0))
            .collect();
        let band = existence_band(c, 0.12, H, &scan, 1e-6).unwrap().unwrap();
        let at = |eps: f64| {
            Couette::new(c, 0.10, -0.10 * eps.sqrt(), H).unwrap().solve(
                0.12,
                Method::Quadrature,
                1e-12,
            )
        };
        let inside = at(1.01 * band.eps_min).unwrap();
        assert!(inside.profile.nu0 > 0.85, "{}", inside.profile.nu0);
        assert!(matches!(
            at(0.99 * band.eps_min),
            Err(SteadyError::BeyondPacking { .. })
        ));
        assert!(band.eps_min > 2.89e-4);
    }
}

fn linear(nu0: f64, e: f64, set: CoefficientSet) -> (BaseState<f64>, Linear<f64>) {
    let b = BaseState::new(nu0, e, 1.0, set).unwrap();
    (b, Linear::new(&b, Variant::Derived))
}

#[test]
fn corrected_thermal_mode_is_minus_two_chi0_over_nu0() {
    // A uniform temperature perturbation: (nu0/2) dtheta'/dt = d(heating - loss)/dtheta theta',
    // heating mu0 theta^(1/2) a^2/2 (a fixed), loss chi0 theta^(3/2): with the balance,
    // alpha2 = (2/nu0)(chi0/2 - 3 chi0/2) theta0^(1/2) = -2 chi0 theta0^(1/2) / nu0, chi0 by hand.
    for &(nu0, e, th) in &[(0.12, 0.798, 1.0), (0.24, 0.85, 2.5), (0.4, 0.6, 0.3)] {
        let b = BaseState::new(nu0, e, th, CoefficientSet::Corrected).unwrap();
        let c = Linear::new(&b, Variant::Derived);
        let want = -2.0 * chi0_hand(CoefficientSet::Corrected, e, nu0) * th.sqrt() / nu0;
        let s = spectrum(&c, 0.0, 0.0).unwrap();
        // Well separated from the triple zero: a few ulps of |L|.
        assert!(
            (s.values[3].re - want).abs() < 1e-12 * want.abs(),
            "{:?}",
            s.values
        );
        // The uniform state's shear rate from the same algebra: a^2 = 2 chi0 theta / mu.
        let a = (2.0 * chi0_hand(CoefficientSet::Corrected, e, nu0) * th
            / mu_hand(CoefficientSet::Corrected, e, nu0))
        .sqrt();
        assert!(rel(b.a, a) < 1e-13);
    }
}

/// -C0/C1, the banding mode's sigma/k^2, read off the characteristic polynomial's coefficients
/// at two small k (c1 = C1 k^2 + O(k^4), c0 = C0 k^4 + O(k^6): Richardson in k^2).
fn banding_from_char_poly(c: &Linear<f64>) -> f64 {
    let (k1, k2) = (1e-3, 2e-3);
    let p1 = c.char_poly_kx0(k1);
    let p2 = c.char_poly_kx0(k2);
    let c1 = (4.0 * p1[1] / (k1 * k1) - p2[1] / (k2 * k2)) / 3.0;
    let c0 = (4.0 * p1[0] / k1.powi(4) - p2[0] / k2.powi(4)) / 3.0;
    -c0 / c1
}

/// The banding mode's growth from the eigenvalue solver at small k_y: the real eigenvalue
/// closest to zero.
fn banding_from_eigen(c: &Linear<f64>, k: f64) -> f64 {
    let s = spectrum(c, 0.0, k).unwrap();
    s.values
        .iter()
        .filter(|v| v.im.abs() < 1e-12)
        .map(|v| v.re)
        .fold(f64::NAN, |b, r| {
            if b.is_nan() || r.abs() < b.abs() {
                r
            } else {
                b
            }
        })
}

#[test]
fn corrected_banding_criterion_char_poly_against_eigenvalues() {
    for &(nu0, e) in &[
        (0.12, 0.798),
        (0.24, 0.798),
        (0.4, 0.798),
        (0.5, 0.9),
        (0.3, 0.6),
    ] {
        let (_, c) = linear(nu0, e, CoefficientSet::Corrected);
        let d = banding_from_char_poly(&c);
        let k = 1e-3;
        let s = banding_from_eigen(&c, k);
        println!(
            "nu0 {nu0} e {e}: banding sigma/k^2 {d:.6e} (char. poly), eigen / poly - 1 = {:.1e}",
            s / (k * k) / d - 1.0
        );
        // O(k^2) relative corrections with a large prefactor: the expansion parameter
        // k^2 (beta2 + m + q) / |alpha2| = k^2 (2 kappa0 + mu0 + eta0) / (2 chi0) is 76 k^2 at
        // nu0 = 0.12, e = 0.798 (the coefficients written out by hand), and the deviation
        // measured there is 2.3e-4 at k = 1e-3: 2e-3.
        assert!(
            rel(s / (k * k), d) < 2e-3,
            "nu0 {nu0} e {e}: eigen {} poly {d}",
            s / (k * k)
        );
        // The hand expansion in the operator (small_k) is a third route to the same number.
        assert!(rel(c.small_k().1, d) < 1e-6);
    }
}

/// The onset density of banding at e: the root of -C0/C1 (char. polynomial) in nu0, bisected.
fn onset_char_poly(e: f64, set: CoefficientSet) -> f64 {
    let f = |nu: f64| banding_from_char_poly(&linear(nu, e, set).1);
    let (mut lo, mut hi) = (0.15, 0.6);
    assert!(f(lo) < 0.0 && f(hi) > 0.0, "e {e}: no sign change");
    for _ in 0..50 {
        let mid = 0.5 * (lo + hi);
        if f(mid) < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// The pressure of the uniform states at fixed shear stress, P_yy ~ p / sqrt(chi0 mu)
/// (tau = -theta sqrt(2 chi0 mu)/2), from the hand-written functions: d/dnu by central
/// differences, its zero bisected.
fn onset_pressure(e: f64, set: CoefficientSet) -> f64 {
    let pyy = |nu: f64| p_hand(e, nu) / (chi0_hand(set, e, nu) * mu_hand(set, e, nu)).sqrt();
    let slope = |nu: f64| {
        let h = 1e-5;
        (pyy(nu + h) - pyy(nu - h)) / (2.0 * h)
    };
    let (mut lo, mut hi) = (0.15, 0.6);
    assert!(slope(lo) > 0.0 && slope(hi) < 0.0);
    for _ in 0..50 {
        let mid = 0.5 * (lo + hi);
        if slope(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

#[test]
fn corrected_banding_onset_is_where_the_pressure_at_fixed_shear_stress_peaks() {
    for &e in &[0.5, 0.798, 0.9] {
        for set in SETS {
            let nc = onset_char_poly(e, set);
            let np = onset_pressure(e, set);
            println!("e {e} {set}: onset {nc:.6} (char. poly), {np:.6} (pressure peak)");
            // The classical criterion against the linear operator: same density to the
            // difference step (1e-5) and the bisections.
            assert!((nc - np).abs() < 1e-6, "e {e} {set}: {nc} vs {np}");
            // The eigenvalue solver sees the banding mode change sign there.
            let below = growth(&linear(nc - 0.01, e, set).1, 0.0, 2e-3).unwrap();
            let above = growth(&linear(nc + 0.01, e, set).1, 0.0, 2e-3).unwrap();
            assert!(below < 0.0 && above > 0.0, "e {e} {set}: {below} {above}");
        }
    }
}

/// The printed | corrected tables of docs/results/uniform-shear.md and steady.md.
#[test]
#[ignore]
fn print_tables() {
    let e = e_eff(0.85, 0.2);
    println!("uniform shear, e = {e}");
    for set in SETS {
        let c = Coefficients::new(e, set).unwrap();
        let u1 = UniformShear::from_temperature(&c, 0.12, 1.0);
        println!(
            "  {set}: theta 1, nu 0.12: a = {:.5e}, P_yy = {:.5e}, tau = {:.5e}",
            u1.shear_rate, u1.p_yy, u1.tau
        );
        for nu in [0.12, 0.24] {
            let u = UniformShear::from_shear_rate(&c, nu, 2.0 / 180.0);
            println!(
                "  {set}: a = 2/180, nu {nu}: theta = {:.4e}, P_yy = {:.4e}, tau = {:.4e}, B = {:.5}",
                u.theta,
                u.p_yy,
                u.tau,
                bagnold_prefactor(&c, nu)
            );
        }
        for ee in [e, 0.85] {
            let c = Coefficients::new(ee, set).unwrap();
            let (mut nmin, mut emin) = (0.0, f64::INFINITY);
            for k in 1..9000 {
                let nu = 1e-4 * k as f64;
                let v = critical_eps(&c, nu);
                if v < emin {
                    emin = v;
                    nmin = nu;
                }
            }
            println!(
                "  {set} e {ee:.3}: eps_c(0) = {:.5}, min eps_c = {:.5} at nu = {nmin:.3}",
                critical_eps(&c, 1e-9),
                emin
            );
        }
    }
    // The DEM's homogeneous shear (docs/results/uniform-shear.md, tests/uniform_shear.rs):
    // nu = N (pi/4) / L^2 of its boxes, a, theta, P_xy as measured there, against both sets.
    let e_dem = 0.8853567;
    println!("DEM homogeneous shear, bare e = {e_dem}");
    let nu_of = |n: f64, l: f64| n * PI / 4.0 / (l * l);
    for (nu, a, th, pxy) in [
        (nu_of(102.0, 40.0), 0.04996, 0.769, -6.66e-3),
        (nu_of(204.0, 40.0), 0.05124, 0.175, -3.38e-3),
        (nu_of(229.0, 30.0), 0.06541, 0.082, -3.49e-3),
    ] {
        for set in SETS {
            let c = Coefficients::new(e_dem, set).unwrap();
            let u = UniformShear::from_shear_rate(&c, nu, a);
            let tau_at = -c.at(nu).mu.v * f64::sqrt(th) * a / 2.0;
            println!(
                "  {set} nu {nu:.4}: theta theory {:.4e}, P_yy theory {:.4e}, P_xy theory at theta DEM {:+.4e} (DEM / theory {:.3}), heating / chi {:.3}",
                u.theta,
                u.p_yy,
                tau_at,
                pxy / tau_at,
                -pxy * a / c.chi(nu, th, 0.0)
            );
        }
    }
    println!("steady, nu_bar 0.12 and 0.24, p = 0.10, tau = -0.0017");
    // The scan of `granshear steady --existence-map`.
    let scan: Vec<f64> = (0..20)
        .map(|k| 1e-7 * 10f64.powf(5.0 * k as f64 / 20.0))
        .chain((0..=196).map(|k| 0.01 + 0.0025 * k as f64))
        .collect();
    for set in SETS {
        for ee in [e, 0.85] {
            let c = Coefficients::new(ee, set).unwrap();
            for nb in [0.12, 0.24] {
                let r =
                    Couette::new(c, 0.10, -0.0017, H)
                        .unwrap()
                        .solve(nb, Method::Quadrature, 1e-12);
                let band = existence_band(c, nb, H, &scan, 1e-6).unwrap();
                println!(
                    "  {set} e {ee:.3} nu_bar {nb}: {:?}; band {:?}",
                    r.map(|s| s.profile.nu0),
                    band.map(|b| (b.eps_min, b.eps_max, b.gap))
                );
            }
        }
    }
    // The map's scan steps by 0.0025 above 0.01 and misses bands narrower than that (the
    // corrected dense bands near e = 0.8): the same bands on a scan ten times finer up to 0.3.
    let fine: Vec<f64> = (0..20)
        .map(|k| 1e-7 * 10f64.powf(5.0 * k as f64 / 20.0))
        .chain((0..=1160).map(|k| 0.01 + 0.00025 * k as f64))
        .chain((1..=80).map(|k| 0.3 + 0.0025 * k as f64))
        .collect();
    println!("existence bands on the finer scan (step 2.5e-4 in [0.01, 0.3]), nu_bar 0.12 | 0.24");
    for set in SETS {
        for ee in core::iter::once(e).chain((0..50).map(|k| 0.5 + 0.01 * k as f64)) {
            let c = Coefficients::new(ee, set).unwrap();
            let b = |nb: f64| {
                existence_band(c, nb, H, &fine, 1e-6)
                    .unwrap()
                    .map(|b| (b.eps_min, b.eps_max, b.gap))
            };
            println!("  {set} e {ee:.3}: {:?} | {:?}", b(0.12), b(0.24));
        }
    }
    println!("banding onset (char. polynomial | pressure at fixed tau)");
    for set in SETS {
        for ee in [0.5, 0.7, e, 0.85, 0.9, 0.95, 0.99] {
            println!(
                "  {set} e {ee:.3}: {:.4} | {:.4}",
                onset_char_poly(ee, set),
                onset_pressure(ee, set)
            );
        }
    }
}

#[test]
fn corrected_fit_recovers_e_inside_a_band_narrower_than_the_eps_scan() {
    use granshear_kernel::theory::fit::FitOptions;
    use granshear_tests::{couette_profile, fit_profile};
    // A synthetic profile made by the corrected model at e = 0.8, eps = 0.1 (inside the
    // corrected band [0.078, 0.121] at nu_bar = 0.12), fitted over the host's e range
    // [0.3, 0.99]: the golden section's first points (e = 0.564, 0.726) have corrected bands
    // narrower than the factor-2 steps of the coarse log-eps scan, so the fit only gets
    // started because the scan halves its step when none of its points has a solution.
    let (e, p, nu_bar) = (0.8, 0.01, 0.12);
    let tau = -(0.1f64).sqrt() * p;
    let c = Coefficients::new(e, CoefficientSet::Corrected).unwrap();
    let (profile, _) = couette_profile(c, p, tau, nu_bar);
    let mut opts = FitOptions::new(nu_bar, H);
    opts.e_range = Some((0.3, 0.99));
    opts.tol = 1e-4;
    let f = fit_profile(&profile, 0.85, &opts).unwrap();
    // Golden section to 1e-4 on e and log eps: e within ~1e-3, p and tau within 1e-2.
    assert!((f.e - e).abs() < 2e-3, "e = {}", f.e);
    assert!(((f.p - p) / p).abs() < 1e-2, "p = {}", f.p);
    assert!(((f.tau - tau) / tau).abs() < 1e-2, "tau = {}", f.tau);
}
