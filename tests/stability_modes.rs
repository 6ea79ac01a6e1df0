//! Dispersion scans, channel heights and shearing (Kelvin) modes (thesis sec. 7.3-7.4).

use granshear_kernel::solve::complex::{mat_mul, Cx, Mat4};
use granshear_kernel::solve::expm::expm;
use granshear_kernel::solve::magnus::magnus4_step;
use granshear_kernel::solve::ode::OdeOptions;
use granshear_kernel::theory::coeffs::CoefficientSet;
use granshear_kernel::theory::stability::channel::{channel_modes, critical_height};
use granshear_kernel::theory::stability::dispersion::{
    growth, most_unstable, unstable_bands, Scan, ScanError,
};
use granshear_kernel::theory::stability::kelvin::{
    real_form, shearing_mode, shearing_mode_magnus, shearing_mode_real, KelvinError, KelvinSample,
    RealGenerator,
};
use granshear_kernel::theory::stability::{BaseState, Coefficients, Variant};

fn coeffs(nu0: f64, e: f64, theta0: f64, v: Variant) -> Coefficients<f64> {
    Coefficients::new(
        &BaseState::new(nu0, e, theta0, CoefficientSet::Printed).unwrap(),
        v,
    )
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

/// The scaled operator S L S^-1 of the Kelvin mode, built independently of the kernel's helper.
fn scaled(c: &Coefficients<f64>, kx0: f64, ky0: f64, t: f64) -> Mat4<f64> {
    let s = [
        1.0 / c.nu0,
        1.0 / c.theta0.sqrt(),
        1.0 / c.theta0.sqrt(),
        1.0 / c.theta0,
    ];
    let mut m = c.matrix(kx0, ky0 - c.a * kx0 * t);
    for i in 0..4 {
        for j in 0..4 {
            m[i][j] = m[i][j].scale(s[i] / s[j]);
        }
    }
    m
}

#[test]
fn real_form_is_similar_to_the_complex_operator() {
    // T A T^-1 = S L S^-1 with T = diag(1, i, i, 1): (T A T^-1)_pq = A_pq t_p / t_q.
    let t = [Cx::ONE, Cx::imag(1.0), Cx::imag(1.0), Cx::ONE];
    for (nu0, e, th) in [(0.12, 0.798, 1.0), (0.4, 0.5, 2.5)] {
        let c = coeffs(nu0, e, th, Variant::Derived);
        for (kx0, ky0, time) in [(0.3, -0.3, 60.0), (0.01, 0.2, 3.0), (0.0, 1.7, 0.0)] {
            let a = real_form(&c, kx0, ky0, time);
            let l = scaled(&c, kx0, ky0, time);
            let g = RealGenerator::new(&c, kx0, ky0).at(time);
            for p in 0..4 {
                for q in 0..4 {
                    let back = Cx::real(a[p][q]) * t[p] / t[q];
                    // Multiplying by +-i only swaps parts: exact.
                    assert_eq!(back, l[p][q], "({p},{q})");
                    // The quadratic-in-k_y generator: a few roundings of the largest term.
                    let size = l[p].iter().map(|z| z.abs()).fold(1.0, f64::max);
                    assert!((g[p][q] - a[p][q]).abs() < 1e-14 * size, "({p},{q})");
                }
            }
        }
    }
}

/// Cells for the method comparisons: (k_x0, k_y0), from the long-wave corner to the stiffest
/// cell of the default map (|k(t)| = 2.7 at a t = 8, diffusion rates ~ 30 a).
const CELLS: [(f64, f64); 5] = [
    (0.005, 0.01),
    (0.05, 0.3),
    (0.15, 0.0),
    (0.3, -0.3),
    (0.3, 0.3),
];

#[test]
fn real_form_and_magnus_agree_with_the_complex_reference() {
    let c = coeffs(0.12, 0.798, 1.0, Variant::Derived);
    let times: Vec<f64> = [0.0, 1.0, 2.0, 4.0, 8.0].iter().map(|s| s / c.a).collect();
    // atol far below every G here (G >= 1e-9): the comparison is relative throughout.
    let tight = OdeOptions::new(1e-10, 1e-22);
    let magnus_opts = OdeOptions::new(1e-9, 1e-22);
    for (kx0, ky0) in CELLS {
        let mut reference = [KelvinSample::default(); 5];
        let mut real = [KelvinSample::default(); 5];
        let mut magnus = [KelvinSample::default(); 5];
        shearing_mode(&c, kx0, ky0, &times, &mut reference, &tight).unwrap();
        shearing_mode_real(&c, kx0, ky0, &times, &mut real, &tight).unwrap();
        shearing_mode_magnus(&c, kx0, ky0, &times, &mut magnus, &magnus_opts).unwrap();
        for ((r, x), m) in reference.iter().zip(real.iter()).zip(magnus.iter()) {
            let g = r.amplification;
            // Two Dormand-Prince runs at rtol 1e-10 (steps chosen differently: the real form
            // has 16 components, not 32 with 16 zeros): each global error ~1e-9 relative.
            assert!(
                (x.amplification - g).abs() < 2e-8 * g,
                "real {kx0},{ky0} t={}: {} vs {g}",
                r.t,
                x.amplification
            );
            assert!((x.density - r.density).abs() < 2e-8 * g);
            // Magnus^[4] at rtol 1e-9 (step-doubling estimate, measured ~30x pessimistic).
            assert!(
                (m.amplification - g).abs() < 2e-8 * g,
                "magnus {kx0},{ky0} t={}: {} vs {g}",
                r.t,
                m.amplification
            );
            // Same frozen matrix (exactly similar), real vs complex Schur: rounding of |L| <= 30.
            assert!(
                (x.frozen - r.frozen).abs() < 1e-12,
                "{} vs {}",
                x.frozen,
                r.frozen
            );
            // d ln G/dt = u^H L u: u to ~1e-8 (from Phi), |L| ~ 30.
            assert!((x.growth - r.growth).abs() < 1e-6 * (1.0 + r.growth.abs()));
            assert!((m.growth - r.growth).abs() < 1e-6 * (1.0 + r.growth.abs()));
        }
    }
}

#[test]
fn magnus_is_fourth_order() {
    // Fixed steps of Magnus^[4] over a t in [0, 2] on a non-stiff cell; error against the
    // real-form Dormand-Prince reference at rtol 1e-13. Local error O(h^5) => global O(h^4): halving h
    // divides the error by 16 in the asymptotic range.
    let c = coeffs(0.12, 0.798, 1.0, Variant::Derived);
    let (kx0, ky0) = (0.1, 0.2);
    let t_end = 2.0 / c.a;
    let mut l = |t: f64| scaled(&c, kx0, ky0, t);
    let mut errors = [0.0; 3];
    for (e, n) in errors.iter_mut().zip([8u32, 16, 32]) {
        let h = t_end / f64::from(n);
        let mut phi = [[Cx::ZERO; 4]; 4];
        for (d, row) in phi.iter_mut().enumerate() {
            row[d] = Cx::ONE;
        }
        for k in 0..n {
            phi = mat_mul(&magnus4_step(&mut l, f64::from(k) * h, h).unwrap(), &phi);
        }
        // The whole propagator against the reference (relative Frobenius distance).
        *e = frob_distance_to_reference(&c, kx0, ky0, t_end, &phi);
    }
    for w in errors.windows(2) {
        let ratio = w[0] / w[1];
        assert!((12.0..20.0).contains(&ratio), "{errors:?}");
    }
    // The reference's own error (~1e-12) is far below the finest Magnus error.
    assert!(errors[2] < 1e-6 && errors[2] > 1e-10, "{errors:?}");
}

/// |Phi - Phi_ref|_F / |Phi_ref|_F with Phi_ref from the real form at rtol 1e-13, mapped back to
/// the complex variables (Phi_pq = A_pq t_p / t_q).
fn frob_distance_to_reference(
    c: &Coefficients<f64>,
    kx0: f64,
    ky0: f64,
    t_end: f64,
    phi: &Mat4<f64>,
) -> f64 {
    use granshear_kernel::solve::ode::integrate;
    let g = RealGenerator::new(c, kx0, ky0);
    let mut y0 = [0.0; 16];
    for d in 0..4 {
        y0[5 * d] = 1.0;
    }
    let mut rhs = |t: f64, y: &[f64; 16]| {
        let a = g.at(t);
        let mut o = [0.0; 16];
        for i in 0..4 {
            for j in 0..4 {
                o[4 * i + j] = (0..4).map(|k| a[i][k] * y[4 * k + j]).sum();
            }
        }
        o
    };
    let (y, _) = integrate(&mut rhs, 0.0, y0, t_end, &OdeOptions::new(1e-13, 1e-20)).unwrap();
    let t = [Cx::ONE, Cx::imag(1.0), Cx::imag(1.0), Cx::ONE];
    let (mut num, mut den) = (0.0, 0.0);
    for p in 0..4 {
        for q in 0..4 {
            let r = Cx::real(y[4 * p + q]) * t[p] / t[q];
            num += (phi[p][q] - r).norm_sqr();
            den += r.norm_sqr();
        }
    }
    (num / den).sqrt()
}

#[test]
fn expm_of_a_frozen_operator_matches_the_integrated_propagator() {
    // k_x0 = 0: L is constant and Phi(t) = exp(t L) exactly; the Pade exponential against the
    // Dormand-Prince reference at rtol 1e-12 (global error ~1e-11).
    let c = coeffs(0.4, 0.6, 1.0, Variant::Derived);
    let (ky, t) = (0.8, 7.0);
    let l = scaled(&c, 0.0, ky, 0.0);
    let (e, s) = expm(&l.map(|r| r.map(|z| z.scale(t)))).unwrap();
    assert!(s >= 1);
    let d = frob_distance_to_reference(&c, 0.0, ky, t, &e);
    assert!(d < 1e-10, "{d}");
}
