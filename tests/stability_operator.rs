//! Verification of the linear operator L(k) about uniform shear (thesis ch. 7, SPEC 6).
//!
//! The central check linearises the *full nonlinear* 2D equations of SPEC 4 numerically: the
//! right-hand side of d_t X is evaluated pointwise on the field X0 + eps Re[X_hat exp(i k.x)],
//! with the divergences of the stress and of the heat flux taken by finite differences of the
//! fluxes (so the chain rule through p(nu), mu(nu), ... is never written by hand here), and the
//! central difference in eps is compared with L X_hat column by column.

use granshear_kernel::solve::complex::{Cx, Mat4};
use granshear_kernel::solve::eigen::char_poly;
use granshear_kernel::theory::coeffs::CoefficientSet;
use granshear_kernel::theory::coeffs::Coefficients as Jr;
use granshear_kernel::theory::stability::dispersion::spectrum;
use granshear_kernel::theory::stability::{BaseState, Coefficients, Variant};
use granshear_kernel::Real;

const NU0: f64 = 0.12;
const PI: f64 = core::f64::consts::PI;
const E: f64 = 0.798;

fn coeffs(nu0: f64, e: f64, theta0: f64) -> (BaseState<f64>, Coefficients<f64>) {
    coeffs_of(nu0, e, theta0, CoefficientSet::Printed)
}

fn coeffs_of(
    nu0: f64,
    e: f64,
    theta0: f64,
    set: CoefficientSet,
) -> (BaseState<f64>, Coefficients<f64>) {
    let b = BaseState::new(nu0, e, theta0, set).unwrap();
    (b, Coefficients::new(&b, Variant::Derived))
}

/// The state (nu, u_x, u_y, theta) and its x, y derivatives at a point, for the field
/// X0 + eps Re[xh exp(i (kx x + ky y))], X0 = (nu0, a y, 0, theta0).
struct Field {
    b: BaseState<f64>,
    kx: f64,
    ky: f64,
    eps: f64,
    xh: [Cx<f64>; 4],
}

impl Field {
    fn jet(&self, x: f64, y: f64) -> ([f64; 4], [f64; 4], [f64; 4]) {
        let ph = self.kx * x + self.ky * y;
        let e = Cx::new(Real::cos(ph), Real::sin(ph));
        let mut v = [self.b.nu0, self.b.a * y, 0.0, self.b.theta0];
        let mut dx = [0.0, 0.0, 0.0, 0.0];
        let mut dy = [0.0, self.b.a, 0.0, 0.0];
        for j in 0..4 {
            let z = self.xh[j] * e;
            v[j] += self.eps * z.re;
            dx[j] += self.eps * (z.mul_i().scale(self.kx)).re;
            dy[j] += self.eps * (z.mul_i().scale(self.ky)).re;
        }
        (v, dx, dy)
    }

    /// Stress tensor (5.46) [[Pxx, Pxy], [Pyx, Pyy]] and heat flux (5.48) at a point.
    fn fluxes(&self, jr: &Jr<f64>, x: f64, y: f64) -> ([[f64; 2]; 2], [f64; 2]) {
        let (v, dx, dy) = self.jet(x, y);
        let t = jr.at(v[0]);
        let sth = v[3].sqrt();
        let div = dx[1] + dy[2];
        // The corrected set's stress takes the traceless strain rate (coeffs module doc).
        let tr = if jr.traceless_strain() {
            0.5 * div
        } else {
            0.0
        };
        let d = [
            [dx[1] - tr, 0.5 * (dy[1] + dx[2])],
            [0.5 * (dy[1] + dx[2]), dy[2] - tr],
        ];
        let iso = t.p.v * v[3] - t.eta.v * sth * div;
        let mut p = [[0.0; 2]; 2];
        for i in 0..2 {
            for j in 0..2 {
                p[i][j] = if i == j { iso } else { 0.0 } - t.mu.v * sth * d[i][j];
            }
        }
        let q = [
            -t.kappa.v * sth * dx[3] - t.lambda.v * v[3] * sth * dx[0],
            -t.kappa.v * sth * dy[3] - t.lambda.v * v[3] * sth * dy[0],
        ];
        (p, q)
    }

    /// d_t X of the full nonlinear equations (5.51) at (x, y); divergences of the fluxes by
    /// fourth-order central differences with step h.
    fn rhs(&self, jr: &Jr<f64>, x: f64, y: f64, h: f64) -> [f64; 4] {
        let (v, dx, dy) = self.jet(x, y);
        let st = [(-2.0, 1.0), (-1.0, -8.0), (1.0, 8.0), (2.0, -1.0)];
        let mut div_p = [0.0; 2];
        let mut div_q = 0.0;
        for (s, w) in st {
            let (px, qx) = self.fluxes(jr, x + s * h, y);
            let (py, qy) = self.fluxes(jr, x, y + s * h);
            for i in 0..2 {
                div_p[i] += w * (px[i][0] + py[i][1]) / (12.0 * h);
            }
            div_q += w * (qx[0] + qy[1]) / (12.0 * h);
        }
        let (p, _) = self.fluxes(jr, x, y);
        let div = dx[1] + dy[2];
        let adv = |j: usize| v[1] * dx[j] + v[2] * dy[j];
        // P_ij d_i u_j with grad u = [[du_x/dx, du_y/dx], [du_x/dy, du_y/dy]].
        let grad_u = [[dx[1], dx[2]], [dy[1], dy[2]]];
        let mut work = 0.0;
        for i in 0..2 {
            for j in 0..2 {
                work += p[i][j] * grad_u[i][j];
            }
        }
        let chi = jr.chi(v[0], v[3], div);
        [
            -adv(0) - v[0] * div,
            -adv(1) - div_p[0] / v[0],
            -adv(2) - div_p[1] / v[0],
            -adv(3) + 2.0 / v[0] * (-work - div_q - chi),
        ]
    }
}

/// L by numerical linearisation of the nonlinear equations at height y, at the x where the
/// mode's phase is zero (so the two amplitudes X_hat and -i X_hat give Re and Im of L X_hat).
fn numerical_l(b: BaseState<f64>, kx: f64, ky: f64, y: f64) -> Mat4<f64> {
    let x0 = if y == 0.0 { 0.0 } else { -ky * y / kx };
    let jr = *b.jenkins_richman();
    let kmax = kx.abs().max(ky.abs()).max(1e-3);
    let h = 1e-2 / kmax;
    let eps = 1e-5;
    let mut l = [[Cx::ZERO; 4]; 4];
    for col in 0..4 {
        // Two phases give the real and imaginary parts of column `col` of L X_hat.
        let mut out = [[0.0; 4]; 2];
        for (ph, unit) in [Cx::ONE, Cx::imag(-1.0)].into_iter().enumerate() {
            let mut xh = [Cx::ZERO; 4];
            xh[col] = unit;
            let mut f = Field { b, kx, ky, eps, xh };
            let plus = f.rhs(&jr, x0, y, h);
            f.eps = -eps;
            let minus = f.rhs(&jr, x0, y, h);
            for r in 0..4 {
                out[ph][r] = (plus[r] - minus[r]) / (2.0 * eps);
            }
        }
        for r in 0..4 {
            l[r][col] = Cx::new(out[0][r], out[1][r]);
        }
    }
    l
}

#[test]
fn operator_matches_numerical_linearisation_of_the_full_equations() {
    let sets = [CoefficientSet::Printed, CoefficientSet::Corrected];
    let cases = [(0.12, 0.798, 1.0), (0.3, 0.6, 2.5), (0.05, 0.95, 0.3)];
    for (set, &(nu0, e, th)) in sets.iter().flat_map(|s| cases.iter().map(move |c| (s, c))) {
        let (b, c) = coeffs_of(nu0, e, th, *set);
        for &(kx, ky) in &[(0.0, 0.3), (0.2, -0.7), (1.1, 0.4), (0.0, 2.0)] {
            let num = numerical_l(b, kx, ky, 0.0);
            let ana = c.matrix(kx, ky);
            let scale = ana.iter().flatten().fold(0.0f64, |m, z| m.max(z.abs()));
            for r in 0..4 {
                for col in 0..4 {
                    let err = (num[r][col] - ana[r][col]).abs();
                    // Error budget: eps^2 = 1e-10 (central difference in the amplitude, times
                    // third derivatives of O(1-10)); (k h)^4 / 30 ~ 3e-10 (fourth-order flux
                    // divergence, k h = 1e-2); rounding ~ 1e-16 |P| / (12 h eps) ~ 1e-10 / h.
                    // All well below 1e-7 of the largest entry.
                    assert!(
                        err <= 1e-7 * scale,
                        "{set} nu0={nu0} e={e} k=({kx},{ky}) L[{r}][{col}]: {:?} vs {:?}",
                        num[r][col],
                        ana[r][col]
                    );
                }
            }
        }
    }
}

#[test]
fn off_axis_point_shows_the_advection_the_shearing_mode_absorbs() {
    // At height y the fixed-k Fourier mode is advected: J = L - i a k_x y I. The shearing
    // mode k_y(t) = k_y0 - a k_x t cancels exactly this term, which is why L has no advection.
    let (b, c) = coeffs(NU0, E, 1.0);
    let (kx, ky, y) = (0.4, 0.25, 3.0);
    let num = numerical_l(b, kx, ky, y);
    let mut ana = c.matrix(kx, ky);
    for (d, row) in ana.iter_mut().enumerate() {
        row[d] -= Cx::imag(b.a * kx * y);
    }
    for r in 0..4 {
        for col in 0..4 {
            // Same budget as above (the extra term is exact in the amplitude).
            assert!((num[r][col] - ana[r][col]).abs() < 1e-7, "[{r}][{col}]");
        }
    }
}

#[test]
fn base_state_balances_heating_and_loss() {
    let (b, _) = coeffs(NU0, E, 1.7);
    // heat = mu0 theta0^(1/2) a^2 / 2 with a^2 from the balance: equal up to a few roundings.
    assert!(b.energy_imbalance().abs() < 1e-15);
    assert!((b.tau0 + 0.5 * b.transport.mu.v * 1.7f64.sqrt() * b.a).abs() < 1e-16);
}

#[test]
fn k_zero_eigenvalues_are_forced_by_conservation() {
    // At k = 0: mass, x- and y-momentum are conserved (three zeros; the u_y zero sits in a
    // Jordan block with u_x, a uniform u_y shears into u_x at rate -a), and a uniform
    // temperature perturbation relaxes at alpha2 = d(heating - loss)/dtheta * 2/nu0
    // = -2 (1-e) eta0 theta0^(1/2) / nu0 < 0.
    for &(nu0, e, th) in &[(0.12, 0.798, 1.0), (0.24, 0.5, 3.0)] {
        let (b, c) = coeffs(nu0, e, th);
        let want = -2.0 * (1.0 - e) * b.transport.eta.v * th.sqrt() / nu0;
        // alpha2 formula vs its simplified form: both O(0.1), a few roundings.
        assert!((c.alpha2 - want).abs() < 1e-14 * want.abs().max(1.0));
        let s = spectrum(&c, 0.0, 0.0).unwrap();
        // The Jordan block makes the zero eigenvalues accurate only to ~ sqrt(eps |L| a)
        // ~ 1e-8 (a defective double eigenvalue perturbed by rounding eps |L|).
        for v in &s.values[..3] {
            assert!(v.abs() < 1e-7, "{v:?}");
        }
        assert!((s.values[3] - Cx::real(want)).abs() < 1e-12);
        // The eigenvector of the zero mode carried by nu: (1, 0, 0, -alpha1/alpha2) is the
        // neighbouring uniform state at the same shear rate, dtheta/dnu = theta0 (mu'/mu -
        // eta'/eta) (from a^2 = 2 (1-e) eta theta / mu at fixed a).
        let t = b.transport;
        let slope = th * (t.mu.d / t.mu.v - t.eta.d / t.eta.v);
        assert!((-c.alpha1 / c.alpha2 - slope).abs() < 1e-12 * slope.abs().max(1.0));
    }
}

#[test]
fn small_k_modes_follow_the_hand_expansion() {
    let (_, c) = coeffs(NU0, E, 1.0);
    let (sound2, diff) = c.small_k();
    assert!(sound2 < 0.0, "sound modes are oscillatory here");
    for &k in &[1e-3, 3e-3] {
        let s = spectrum(&c, 0.0, k).unwrap();
        let cs = (-sound2).sqrt() * k;
        // Relative corrections: O(k) to the O(k) sound pair, O(k^2) to the O(k^2) banding mode.
        // The expansion parameter is k^2 (beta2 + m + q) / |alpha2| = 176 k^2 here (alpha2 is
        // small: the temperature relaxes slowly), so the banding bound is 1e3 k^2 relative.
        let mut sound = [false; 2];
        let mut banding = false;
        for v in s.values.iter() {
            if (v.im.abs() - cs).abs() < 20.0 * k * cs {
                sound[usize::from(v.im < 0.0)] = true;
            } else if (v.re - diff * k * k).abs() < 1e3 * k * k * (diff * k * k).abs()
                && v.im.abs() < 1e-9
            {
                banding = true;
            }
        }
        assert!(sound[0] && sound[1] && banding, "k={k}: {:?}", s.values);
        // The fourth mode sits at alpha2 + O(k^2); by the trace its k^2 coefficient is
        // -(beta2 + m + q) minus those of the three slow modes, ~17 here: bound it by 100.
        assert!((s.values[3].re - c.alpha2).abs() < 100.0 * k * k);
    }
}

#[test]
fn growth_rates_scale_with_sqrt_theta0() {
    // L(c^2 theta0) = c D L(theta0) D^-1 with D = diag(1, c, c, c^2): sigma ~ theta0^(1/2).
    let (_, c1) = coeffs(0.4, 0.6, 1.0);
    let (_, c4) = coeffs(0.4, 0.6, 4.0);
    for &(kx, ky) in &[(0.0, 0.05), (0.0, 0.5), (0.3, 0.2)] {
        let s1 = spectrum(&c1, kx, ky).unwrap();
        let s4 = spectrum(&c4, kx, ky).unwrap();
        for (a, b) in s1.values.iter().zip(s4.values.iter()) {
            // Well-separated eigenvalues: a few ulps of |L| ~ 10.
            assert!(
                (a.scale(2.0) - *b).abs() < 1e-11 * (1.0 + b.abs()),
                "{a:?} {b:?}"
            );
        }
    }
}

#[test]
fn characteristic_polynomial_closed_form_and_residuals() {
    let (_, c) = coeffs(NU0, E, 1.0);
    for i in 0..50 {
        let ky = 0.01 + 0.1 * i as f64;
        let m = c.matrix(0.0, ky);
        let cp = char_poly(&m);
        let closed = c.char_poly_kx0(ky);
        for (a, b) in cp.iter().zip(closed.iter()) {
            // Faddeev-LeVerrier against the hand-expanded coefficients: both O(|L|^4) sums of
            // a few terms of mixed sign, agreeing to ~1e-13 of the larger term.
            assert!((a.re - b).abs() < 1e-12 * (1.0 + b.abs()) && a.im.abs() < 1e-12);
        }
        let s = spectrum(&c, 0.0, ky).unwrap();
        // A backward-stable eigenvalue of the balanced matrix: residual ~ eps * cond; the
        // largest seen is ~1e-15.
        assert!(s.residual < 1e-12, "ky={ky}: residual {}", s.residual);
        for w in s.values.windows(2) {
            assert!(w[0].re >= w[1].re);
        }
    }
}

#[test]
fn printed_variant_differs_only_where_docs_stability_md_says() {
    // Rows 1-3 agree up to the printed advection -i a k_x on the diagonal; row 4 differs
    // (alpha1, alpha2, w; +i a k_x on its diagonal).
    let b = BaseState::new(NU0, E, 1.3, CoefficientSet::Printed).unwrap();
    let d = Coefficients::new(&b, Variant::Derived);
    let p = Coefficients::new(&b, Variant::Printed);
    for &(kx, ky) in &[(0.0, 0.4), (0.3, -0.2)] {
        let (md, mp) = (d.matrix(kx, ky), p.matrix(kx, ky));
        for r in 0..3 {
            for c in 0..4 {
                let adv = if r == c {
                    Cx::imag(-b.a * kx)
                } else {
                    Cx::ZERO
                };
                // Same formulas evaluated the same way: exact (one extra subtraction).
                assert!((mp[r][c] - (md[r][c] + adv)).abs() <= 1e-15 * (1.0 + md[r][c].abs()));
            }
        }
    }
    // The printed alpha2 is minus the derived one (docs/stability.md, sec. 5).
    assert!((p.alpha2 + d.alpha2).abs() < 1e-15);
    let t = b.transport;
    let want_w = (-0.75 * (PI / 2.0).sqrt() * (1.0 - E) * t.eta.v * 1.3 - 2.0 * t.p.v * 1.3) / NU0;
    assert!((p.w - want_w).abs() < 1e-14);
}

#[test]
fn the_operator_is_generic_over_f32() {
    // f32 through the same code: eigenvalues agree with f64 to single precision relative to
    // |L| (~4 here), i.e. ~1e-6 absolute after the rounding of the inputs.
    let b32 = BaseState::<f32>::new(0.4, 0.798, 1.0, CoefficientSet::Printed).unwrap();
    let c32 = Coefficients::new(&b32, Variant::Derived);
    let (_, c64) = coeffs(0.4, 0.798, 1.0);
    let s32 = spectrum(&c32, 0.0, 0.5).unwrap();
    let s64 = spectrum(&c64, 0.0, 0.5).unwrap();
    for (a, b) in s32.values.iter().zip(s64.values.iter()) {
        let d = Cx::new(f64::from(a.re) - b.re, f64::from(a.im) - b.im);
        assert!(d.abs() < 1e-5, "{a:?} vs {b:?}");
    }
}
