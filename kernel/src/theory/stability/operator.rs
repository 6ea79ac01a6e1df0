//! The linear operator L(k) of the hydrodynamic equations about uniform shear (thesis sec. 7.2).
//!
//! Base state (SPEC 6, thesis (7.1)): nu = nu0, u_x = a y, u_y = 0, theta = theta0, with the
//! shear rate fixed by the energy balance, viscous heating mu0 theta0^(1/2) a^2 / 2 = collisional
//! loss chi0(nu0) theta0^(3/2) (chi0 = (1-e) eta0 printed, 2 (1-e) eta0 corrected;
//! [`coeffs::CoefficientSet`]):
//!
//! ```text
//! a^2 = 2 chi0 theta0 / mu0,     tau0 = P_xy^0 = -mu0 theta0^(1/2) a / 2.
//! ```
//!
//! A perturbation X = (nu', u_x', u_y', theta') is a *shearing* Fourier mode
//! `X(t) exp(i k_x x + i k_y(t) y)` with `dk_y/dt = -a k_x`: the base flow's advection
//! `a y d_x` is then absorbed exactly and the amplitudes obey `dX/dt = L(k_x, k_y(t)) X`. For
//! `k_x = 0` the mode is an ordinary normal mode and `sigma X = L X`. L is derived in
//! `docs/stability.md`; with the coefficient names of the thesis's table 7.2,
//!
//! ```text
//!       | 0                         -i nu0 kx           -i nu0 ky            0                          |
//! L  =  | i a l ky - i pnu kx/nu0   -q kx^2 - m ky^2    -q' kx ky - a        i a n ky - i pth kx/nu0    |
//!       | i a l kx - i pnu ky/nu0   -q' kx ky           -q ky^2 - m kx^2     i a n kx - i pth ky/nu0    |
//!       | alpha1 - beta1 k^2        i w kx - 4i tau0 ky/nu0   i w ky - 4i tau0 kx/nu0   alpha2 - beta2 k^2 |
//! ```
//!
//! with `pnu = theta0 dp/dnu`, `pth = p(nu0)`, `l = mu'(nu0) theta0^(1/2) / (2 nu0)`,
//! `m = mu0 theta0^(1/2) / (2 nu0)`, `n = mu0 theta0^(-1/2) / (4 nu0)`,
//! `q = (eta0 + mu0) theta0^(1/2) / nu0`, `q' = (eta0 + mu0/2) theta0^(1/2) / nu0` (full strain
//! rate, printed set; with the corrected set's traceless strain rate `q = (eta0 + mu0/2)
//! theta0^(1/2) / nu0`, `q' = eta0 theta0^(1/2) / nu0`),
//! `w = (-2 p0 theta0 + 2 chi1(nu0) theta0) / nu0`,
//! `alpha1 = (a^2 mu'(nu0) theta0^(1/2) - 2 chi0'(nu0) theta0^(3/2)) / nu0`,
//! `alpha2 = (a^2 mu0 theta0^(-1/2) / 2 - 3 chi0 theta0^(1/2)) / nu0 = -2 chi0 theta0^(1/2) / nu0`,
//! `beta1 = 2 lambda0 theta0^(3/2) / nu0`, `beta2 = 2 kappa0 theta0^(1/2) / nu0`.
//!
//! [`Variant::Printed`] builds the matrix exactly as the thesis prints it (table 7.2 and the
//! matrix after (7.27)), with its sign and factor errors and the printed (1-e) eta0 for chi0,
//! so that the two can be compared; it is meant for the printed coefficient set.
//!
//! Scaling (tested): under theta0 -> c^2 theta0 the operator obeys
//! `L(c^2 theta0) = c D L(theta0) D^-1`, `D = diag(1, c, c, c^2)`, so every growth rate scales as
//! theta0^(1/2) at fixed k, and the shear rate a too: `sigma / a` depends on (k, nu0, e) only.

use crate::scalar::Real;
use crate::solve::complex::{Cx, Mat4};
use crate::theory::coeffs::{self, CLOSE_PACKING};
use crate::theory::uniform;
use core::fmt;

/// Why a base state was rejected.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum BaseError {
    /// nu0 must lie in (0, close packing 0.9069].
    Density,
    /// e must lie in [0, 1].
    Restitution,
    /// theta0 must be positive and finite.
    Temperature,
    /// A transport coefficient is not finite, or mu0 is not positive.
    Transport,
}

impl fmt::Display for BaseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            BaseError::Density => "area fraction nu0 must lie in (0, 0.9069] (close packing)",
            BaseError::Restitution => "restitution coefficient e must lie in [0, 1]",
            BaseError::Temperature => "temperature theta0 must be positive and finite",
            BaseError::Transport => "transport coefficients are not finite (or mu0 <= 0)",
        })
    }
}

/// The uniform shear state (thesis (7.1)) with the transport functions L needs.
///
/// The shear rate and stress come from [`uniform::UniformShear::from_temperature`] (the one place
/// the balance (7.1) is coded); this adds validation and the nu-derivatives at nu0.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BaseState<R> {
    /// Area fraction nu0.
    pub nu0: R,
    /// Restitution coefficient in use (bare or e_eff).
    pub e: R,
    /// Granular temperature theta0 = <|c - u|^2>.
    pub theta0: R,
    /// Shear rate a = du_x/dy, from the energy balance (non-negative root).
    pub a: R,
    /// Shear stress tau0 = P_xy = -mu0 theta0^(1/2) a / 2.
    pub tau0: R,
    /// The transport functions at nu0, with their nu-derivatives.
    pub transport: coeffs::Transport<R>,
    /// The uniform state as [`uniform`] computes it.
    pub uniform: uniform::UniformShear<R>,
    jr: coeffs::Coefficients<R>,
}

impl<R: Real> BaseState<R> {
    /// The uniform state of area fraction `nu0` in (0, close packing], restitution `e` in
    /// [0, 1] (bare or e_eff), temperature `theta0` > 0 and coefficient set `set`.
    ///
    /// ```
    /// use granshear_kernel::theory::coeffs::CoefficientSet;
    /// use granshear_kernel::theory::stability::{BaseState, Coefficients, Variant};
    /// use granshear_kernel::theory::stability::dispersion::spectrum;
    /// let b = BaseState::new(0.12f64, 0.798, 1.0, CoefficientSet::Printed).unwrap();
    /// assert!((b.a - 0.133_252_196_5).abs() < 1e-10);
    /// let c = Coefficients::new(&b, Variant::Derived);
    /// // alpha2 = -2 (1-e) eta0 theta0^(1/2) / nu0: a uniform temperature perturbation decays.
    /// assert!((c.alpha2 + 0.042_547_714_7).abs() < 1e-10);
    /// // k = 0: three conserved modes (0) and the thermal mode alpha2, sorted largest first.
    /// let s = spectrum(&c, 0.0, 0.0).unwrap();
    /// assert!((s.values[3].re - c.alpha2).abs() < 1e-12);
    /// ```
    pub fn new(nu0: R, e: R, theta0: R, set: coeffs::CoefficientSet) -> Result<Self, BaseError> {
        let jr = coeffs::Coefficients::new(e, set).map_err(|_| BaseError::Restitution)?;
        if !(nu0 > R::ZERO && nu0 <= R::from_f64(CLOSE_PACKING)) {
            return Err(BaseError::Density);
        }
        if !(theta0 > R::ZERO && theta0.is_finite()) {
            return Err(BaseError::Temperature);
        }
        let t = jr.at(nu0);
        let all = [
            t.p.v, t.p.d, t.eta.v, t.eta.d, t.mu.v, t.mu.d, t.kappa.v, t.lambda.v,
        ];
        let mu_positive = t.mu.v > R::ZERO;
        if !all.iter().all(|v| v.is_finite()) || !mu_positive {
            return Err(BaseError::Transport);
        }
        let u = uniform::UniformShear::from_temperature(&jr, nu0, theta0);
        Ok(Self {
            nu0,
            e,
            theta0,
            a: u.shear_rate,
            tau0: u.tau,
            transport: t,
            uniform: u,
            jr,
        })
    }

    /// Net energy source of the base state, viscous heating - dissipation (zero up to
    /// rounding: a check).
    pub fn energy_imbalance(&self) -> R {
        self.uniform.energy_residual(&self.jr)
    }

    /// The transport functions for this `e`.
    pub fn jenkins_richman(&self) -> &coeffs::Coefficients<R> {
        &self.jr
    }
}

/// Which matrix to build.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[non_exhaustive]
pub enum Variant {
    /// L as derived from the equations of SPEC 4 (`docs/stability.md`).
    #[default]
    Derived,
    /// L exactly as printed in the thesis (table 7.2, the matrix after (7.27)), errors included.
    Printed,
}

/// The coefficients of L in the thesis's names (table 7.2), for one base state and variant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Coefficients<R> {
    /// nu0.
    pub nu0: R,
    /// theta0.
    pub theta0: R,
    /// Shear rate a.
    pub a: R,
    /// tau0 = P_xy^0.
    pub tau0: R,
    /// p_nu = theta0 dp/dnu (thesis table 7.1).
    pub p_nu: R,
    /// p_theta = p(nu0).
    pub p_theta: R,
    /// l = mu' theta0^(1/2) / (2 nu0).
    pub l: R,
    /// m = mu0 theta0^(1/2) / (2 nu0).
    pub m: R,
    /// n = mu0 theta0^(-1/2) / (4 nu0).
    pub n: R,
    /// q = (eta0 + mu0) theta0^(1/2) / nu0.
    pub q: R,
    /// q' = (eta0 + mu0/2) theta0^(1/2) / nu0.
    pub q_prime: R,
    /// w: the u-divergence coupling of the energy equation.
    pub w: R,
    /// alpha1: d(heating - loss)/dnu, times 2/nu0.
    pub alpha1: R,
    /// alpha2: d(heating - loss)/dtheta, times 2/nu0.
    pub alpha2: R,
    /// beta1 = 2 lambda0 theta0^(3/2) / nu0.
    pub beta1: R,
    /// beta2 = 2 kappa0 theta0^(1/2) / nu0.
    pub beta2: R,
    /// Add the printed advection `-i a k_x` (rows 1-3) and `+i a k_x` (row 4) to the diagonal.
    pub printed_advection: bool,
}

impl<R: Real> Coefficients<R> {
    /// The coefficients of `variant` for the base state `b`.
    pub fn new(b: &BaseState<R>, variant: Variant) -> Self {
        let t = &b.transport;
        let (nu0, e, th, a) = (b.nu0, b.e, b.theta0, b.a);
        let sq = th.sqrt();
        let one_e = R::ONE - e;
        let half = R::HALF;
        let two = R::TWO;
        let three = R::from_f64(3.0);
        let four = R::from_f64(4.0);
        let sqrt_pi_2 = (R::PI * half).sqrt();
        let l = t.mu.d * sq / (two * nu0);
        let m = t.mu.v * sq / (two * nu0);
        let n = t.mu.v / (sq * four * nu0);
        let (q, q_prime) = if b.jr.traceless_strain() {
            ((t.eta.v + t.mu.v * half) * sq / nu0, t.eta.v * sq / nu0)
        } else {
            (
                (t.eta.v + t.mu.v) * sq / nu0,
                (t.eta.v + t.mu.v * half) * sq / nu0,
            )
        };
        let beta1 = two * t.lambda.v * th * sq / nu0;
        let beta2 = two * t.kappa.v * sq / nu0;
        let a2 = a * a;
        let (w, alpha1, alpha2, printed_advection) = match variant {
            Variant::Derived => (
                (-two * t.p.v * th + two * t.chi1.v * th) / nu0,
                (a2 * t.mu.d * sq - two * t.chi0.d * th * sq) / nu0,
                (a2 * t.mu.v * half / sq - three * t.chi0.v * sq) / nu0,
                false,
            ),
            Variant::Printed => (
                (-three / four * sqrt_pi_2 * one_e * t.eta.v * th - two * t.p.v * th) / nu0,
                two * a2 * l + one_e * t.eta.d * th * sq / nu0,
                a2 * n + three * half * one_e * t.eta.v * sq / nu0,
                true,
            ),
        };
        Self {
            nu0,
            theta0: th,
            a,
            tau0: b.tau0,
            p_nu: th * t.p.d,
            p_theta: t.p.v,
            l,
            m,
            n,
            q,
            q_prime,
            w,
            alpha1,
            alpha2,
            beta1,
            beta2,
            printed_advection,
        }
    }

    /// L(k_x, k_y) (see the module doc).
    pub fn matrix(&self, kx: R, ky: R) -> Mat4<R> {
        let c = self;
        let k2 = kx * kx + ky * ky;
        let four = R::from_f64(4.0);
        let i = Cx::imag;
        let r = Cx::real;
        let mut m: Mat4<R> = [
            [Cx::ZERO, i(-c.nu0 * kx), i(-c.nu0 * ky), Cx::ZERO],
            [
                i(c.a * c.l * ky - c.p_nu / c.nu0 * kx),
                r(-c.q * kx * kx - c.m * ky * ky),
                r(-c.q_prime * kx * ky - c.a),
                i(c.a * c.n * ky - c.p_theta / c.nu0 * kx),
            ],
            [
                i(c.a * c.l * kx - c.p_nu / c.nu0 * ky),
                r(-c.q_prime * kx * ky),
                r(-c.q * ky * ky - c.m * kx * kx),
                i(c.a * c.n * kx - c.p_theta / c.nu0 * ky),
            ],
            [
                r(c.alpha1 - c.beta1 * k2),
                i(c.w * kx - four * c.tau0 / c.nu0 * ky),
                i(c.w * ky - four * c.tau0 / c.nu0 * kx),
                r(c.alpha2 - c.beta2 * k2),
            ],
        ];
        if c.printed_advection {
            let adv = i(c.a * kx);
            m[0][0] -= adv;
            m[1][1] -= adv;
            m[2][2] -= adv;
            m[3][3] += adv;
        }
        m
    }

    /// The coefficients of det(s I - L) at k_x = 0, `[c0, c1, c2, c3]` with
    /// `s^4 + c3 s^3 + c2 s^2 + c1 s + c0` (the corrected (7.35)-(7.38); `docs/stability.md`).
    pub fn char_poly_kx0(&self, ky: R) -> [R; 4] {
        let c = self;
        let k2 = ky * ky;
        let k4 = k2 * k2;
        let k6 = k4 * k2;
        let four = R::from_f64(4.0);
        let (m, q, b1, b2) = (c.m, c.q, c.beta1, c.beta2);
        let (pn, pt, a, nu0) = (c.p_nu, c.p_theta, c.a, c.nu0);
        let (a1, a2, tau, w, l, n) = (c.alpha1, c.alpha2, c.tau0, c.w, c.l, c.n);
        let c3 = -a2 + k2 * (b2 + m + q);
        let c2 = k4 * (b2 * m + b2 * q + m * q)
            + k2 * (-four * a * n * tau / nu0 - a2 * (m + q) + pn - pt * w / nu0);
        let c1 = b2 * m * q * k6
            + k4 * (-four * a * n * q * tau / nu0 - a2 * m * q - b1 * pt + b2 * pn + m * pn
                - m * pt * w / nu0)
            + k2 * (-four * a * pt * tau / (nu0 * nu0) + a1 * pt - a2 * pn);
        let c0 = k6 * m * (b2 * pn - b1 * pt)
            + k4 * (four * a * l * pt * tau / nu0 - four * a * n * pn * tau / nu0 + a1 * m * pt
                - a2 * m * pn);
        [c0, c1, c2, c3]
    }

    /// Leading small-k_y behaviour at k_x = 0 (derived in `docs/stability.md`): the three modes
    /// that vanish at k = 0 are `s = +-k_y sqrt(C1/alpha2)` (sound: C1/alpha2 < 0 gives a pure
    /// imaginary pair) and `s = -(C0/C1) k_y^2` (shear banding, unstable when C0/C1 < 0);
    /// the fourth is `s = alpha2`. Returns `(C1/alpha2, -C0/C1)`; C1, C0 are the k^2 and k^4
    /// coefficients of c1 and c0 of [`Coefficients::char_poly_kx0`].
    pub fn small_k(&self) -> (R, R) {
        let c = self;
        let four = R::from_f64(4.0);
        let c1 = c.alpha1 * c.p_theta
            - c.alpha2 * c.p_nu
            - four * c.a * c.p_theta * c.tau0 / (c.nu0 * c.nu0);
        let c0 = (four * c.a * c.l * c.tau0 / c.nu0 + c.m * c.alpha1) * c.p_theta
            - (four * c.a * c.n * c.tau0 / c.nu0 + c.m * c.alpha2) * c.p_nu;
        (c1 / c.alpha2, -c0 / c1)
    }
}
