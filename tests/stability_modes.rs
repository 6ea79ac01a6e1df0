//! Dispersion scans, channel heights and shearing (Kelvin) modes (thesis sec. 7.3-7.4).

use granshear_kernel::solve::ode::OdeOptions;
use granshear_kernel::theory::stability::channel::{channel_modes, critical_height};
use granshear_kernel::theory::stability::dispersion::{
    growth, most_unstable, unstable_bands, Scan, ScanError,
};
use granshear_kernel::theory::stability::kelvin::{shearing_mode, KelvinError, KelvinSample};
use granshear_kernel::theory::stability::{
    complex::mat_mul, BaseState, Coefficients, Cx, Mat4, Variant,
};

fn coeffs(nu0: f64, e: f64, theta0: f64, v: Variant) -> Coefficients<f64> {
    Coefficients::new(&BaseState::new(nu0, e, theta0).unwrap(), v)
}

#[test]
fn dense_gas_has_one_long_wave_band_with_an_interior_peak() {
    let c = coeffs(0.4, 0.798, 1.0, Variant::Derived);
    // From k = 1e-3 the long-wave growth D k^2 ~ 5e-8 is far above the neutral floor.
    let scan = Scan::new(1e-3, 1.0, 400).unwrap();
    let bands = unstable_bands(&c, 0.0, &scan).unwrap();
    assert_eq!(bands.bands.len(), 1, "{bands:?}");
    let b = bands.bands[0];
    assert!(b.open_lo && !b.open_hi);
    // The edge is bisected to 2^-60 of a cell: it is a root of growth - floor to rounding.
    let g_in = growth(&c, 0.0, b.hi * (1.0 - 1e-6)).unwrap();
    let g_out = growth(&c, 0.0, b.hi * (1.0 + 1e-6)).unwrap();
    assert!(g_in > bands.floor && g_out <= bands.floor);
    let peak = most_unstable(&c, 0.0, &scan).unwrap();
    assert!(!peak.at_edge && peak.ky > b.lo && peak.ky < b.hi && peak.growth > 0.0);
    // Golden section: the peak beats its neighbours at +-1e-4 relative.
    for f in [1.0 - 1e-4, 1.0 + 1e-4] {
        assert!(growth(&c, 0.0, peak.ky * f).unwrap() <= peak.growth);
    }
}

#[test]
fn dilute_gas_is_stable_at_kx0_but_the_printed_matrix_is_not() {
    let scan = Scan::new(1e-4, 2.0, 400).unwrap();
    let derived = coeffs(0.12, 0.798, 1.0, Variant::Derived);
    assert!(unstable_bands(&derived, 0.0, &scan)
        .unwrap()
        .bands
        .is_empty());
    let printed = coeffs(0.12, 0.798, 1.0, Variant::Printed);
    let bands = unstable_bands(&printed, 0.0, &scan).unwrap();
    assert_eq!(bands.bands.len(), 1);
    assert!(bands.bands[0].open_lo);
    // The printed alpha2 > 0 makes k -> 0 itself unstable, at rate alpha2.
    assert!(printed.alpha2 > 0.0);
    let g0 = growth(&printed, 0.0, 1e-4).unwrap();
    assert!((g0 - printed.alpha2).abs() < 1e-6);
}

#[test]
fn critical_height_is_where_k1_leaves_the_band() {
    let c = coeffs(0.4, 0.798, 1.0, Variant::Derived);
    let scan = Scan::new(1e-4, 1.0, 400).unwrap();
    let crit = critical_height(&c, &scan).unwrap();
    let dc = crit.delta_c.unwrap();
    assert!(!crit.bounded_by_scan);
    let below = channel_modes(&c, dc * 0.99, 50).unwrap();
    let above = channel_modes(&c, dc * 1.01, 50).unwrap();
    assert_eq!(below.unstable, 0);
    assert!(above.unstable >= 1 && above.n_at_max >= 1);
}

#[test]
fn scans_reject_bad_ranges() {
    assert_eq!(Scan::new(1.0, 0.5, 10), Err(ScanError::Range));
    assert_eq!(Scan::new(-1.0, 0.5, 10), Err(ScanError::Range));
    assert_eq!(Scan::new(0.0, 0.5, 1), Err(ScanError::Range));
    let c = coeffs(0.12, 0.798, 1.0, Variant::Derived);
    assert_eq!(channel_modes(&c, -3.0, 5), Err(ScanError::Range));
}

fn opts() -> OdeOptions<f64> {
    OdeOptions::new(1e-10, 1e-12)
}

/// The propagator of the scaled system by classical RK4 with a fixed small step: an integrator
/// independent of the adaptive one under test.
fn rk4_amplification(c: &Coefficients<f64>, kx0: f64, ky0: f64, t_end: f64, n: u32) -> f64 {
    let s = [
        1.0 / c.nu0,
        1.0 / c.theta0.sqrt(),
        1.0 / c.theta0.sqrt(),
        1.0 / c.theta0,
    ];
    let lm = |t: f64| {
        let mut m = c.matrix(kx0, ky0 - c.a * kx0 * t);
        for i in 0..4 {
            for j in 0..4 {
                m[i][j] = m[i][j].scale(s[i] / s[j]);
            }
        }
        m
    };
    let add = |a: &Mat4<f64>, b: &Mat4<f64>, h: f64| {
        let mut o = *a;
        for i in 0..4 {
            for j in 0..4 {
                o[i][j] += b[i][j].scale(h);
            }
        }
        o
    };
    let mut phi = [[Cx::ZERO; 4]; 4];
    for (d, row) in phi.iter_mut().enumerate() {
        row[d] = Cx::ONE;
    }
    let h = t_end / n as f64;
    for i in 0..n {
        let t = i as f64 * h;
        let k1 = mat_mul(&lm(t), &phi);
        let k2 = mat_mul(&lm(t + h / 2.0), &add(&phi, &k1, h / 2.0));
        let k3 = mat_mul(&lm(t + h / 2.0), &add(&phi, &k2, h / 2.0));
        let k4 = mat_mul(&lm(t + h), &add(&phi, &k3, h));
        for r in 0..4 {
            for q in 0..4 {
                phi[r][q] += (k1[r][q] + k2[r][q].scale(2.0) + k3[r][q].scale(2.0) + k4[r][q])
                    .scale(h / 6.0);
            }
        }
    }
    // Largest singular value by power iteration on phi^H phi.
    let mut v = [Cx::ONE; 4];
    let mut g = 0.0;
    for _ in 0..500 {
        let w: [Cx<f64>; 4] =
            core::array::from_fn(|i| (0..4).fold(Cx::ZERO, |acc, j| acc + phi[i][j] * v[j]));
        let z: [Cx<f64>; 4] =
            core::array::from_fn(|j| (0..4).fold(Cx::ZERO, |acc, i| acc + phi[i][j].conj() * w[i]));
        let n = z.iter().map(|x| x.norm_sqr()).sum::<f64>().sqrt();
        g = n.sqrt();
        v = core::array::from_fn(|i| z[i].scale(1.0 / n));
    }
    g
}

#[test]
fn kelvin_amplification_matches_an_independent_rk4() {
    let c = coeffs(0.12, 0.798, 1.0, Variant::Derived);
    let times = [0.0, 10.0, 40.0];
    let mut out = [KelvinSample::default(); 3];
    let (kx0, ky0) = (0.05, 0.3);
    shearing_mode(&c, kx0, ky0, &times, &mut out, &opts()).unwrap();
    assert!((out[0].amplification - 1.0).abs() < 1e-12);
    assert!((out[0].density - 1.0).abs() < 1e-12);
    for (o, &t) in out.iter().zip(times.iter()).skip(1) {
        // A row norm never exceeds the spectral norm (plus the eigen-solver's rounding).
        assert!(o.density <= o.amplification * (1.0 + 1e-12));
        let g = rk4_amplification(&c, kx0, ky0, t, 20_000);
        // RK4 with h = 2e-3: global error ~ h^4 |L|^5 t ~ 1e-9; adaptive at rtol 1e-10;
        // power iteration converged (500 iterations, separated singular values).
        assert!(
            (o.amplification - g).abs() < 1e-7 * g,
            "t={t}: {} vs {g}",
            o.amplification
        );
        assert!((o.ky - (ky0 - c.a * kx0 * t)).abs() < 1e-15);
    }
}

#[test]
fn kelvin_growth_is_the_derivative_of_ln_amplification() {
    let c = coeffs(0.12, 0.798, 1.0, Variant::Derived);
    let h = 1e-3;
    let t = 15.0;
    let times = [t - h, t, t + h];
    let mut out = [KelvinSample::default(); 3];
    shearing_mode(&c, 0.08, 0.07, &times, &mut out, &opts()).unwrap();
    let fd = (out[2].amplification.ln() - out[0].amplification.ln()) / (2.0 * h);
    // Central difference: error ~ h^2 |d^3 ln G| ~ 1e-6, plus the integrator's 1e-10 / h.
    assert!(
        (fd - out[1].growth).abs() < 1e-5,
        "{fd} vs {}",
        out[1].growth
    );
}

#[test]
fn kelvin_amplification_scales_with_time_as_theta0_does() {
    // theta0 -> 4 theta0 doubles every rate, so G(t / 2; 4 theta0) = G(t; theta0).
    let c1 = coeffs(0.12, 0.798, 1.0, Variant::Derived);
    let c4 = coeffs(0.12, 0.798, 4.0, Variant::Derived);
    let mut o1 = [KelvinSample::default(); 2];
    let mut o4 = [KelvinSample::default(); 2];
    shearing_mode(&c1, 0.1, 0.2, &[0.0, 30.0], &mut o1, &opts()).unwrap();
    shearing_mode(&c4, 0.1, 0.2, &[0.0, 15.0], &mut o4, &opts()).unwrap();
    // Two adaptive integrations at rtol 1e-10 of a G ~ O(1-10).
    assert!((o1[1].amplification - o4[1].amplification).abs() < 1e-7 * o1[1].amplification);
}

#[test]
fn kelvin_at_kx0_zero_tends_to_the_normal_mode() {
    // k_x0 = 0: L is constant, G(t) >= exp(sigma_1 t) (the eigenvector's own growth), and for
    // t much longer than 1 / (sigma_1 - sigma_2) the top singular value grows at sigma_1.
    let c = coeffs(0.5, 0.5, 1.0, Variant::Derived);
    let ky = 0.19;
    let times = [10.0, 3000.0, 3001.0];
    let mut out = [KelvinSample::default(); 3];
    shearing_mode(&c, 0.0, ky, &times, &mut out, &opts()).unwrap();
    let sigma = growth(&c, 0.0, ky).unwrap();
    assert!(sigma > 1e-3);
    assert!((out[2].frozen - sigma).abs() < 1e-14);
    for o in &out {
        // exp(sigma t) times a unit-norm eigenvector's amplification; 1e-9 for the integrator.
        assert!(o.amplification >= (sigma * o.t).exp() * (1.0 - 1e-9));
    }
    // The gap sigma_1 - sigma_2 is ~1e-2 here: after t = 3000 the rest is e^-30 down.
    assert!(
        (out[2].growth - sigma).abs() < 1e-6 * sigma.abs().max(1e-3),
        "{} vs {sigma}",
        out[2].growth
    );
}

#[test]
fn kelvin_rejects_bad_times() {
    let c = coeffs(0.12, 0.798, 1.0, Variant::Derived);
    let mut out = [KelvinSample::default(); 2];
    assert_eq!(
        shearing_mode(&c, 0.1, 0.1, &[1.0, 0.5], &mut out, &opts()),
        Err(KelvinError::Times)
    );
    assert_eq!(
        shearing_mode(&c, 0.1, 0.1, &[0.0, 1.0, 2.0], &mut out, &opts()),
        Err(KelvinError::Times)
    );
}
