//! Jenkins-Richman transport coefficients of a 2D gas of inelastic discs (thesis table 5.1).
//!
//! All quantities are dimensionless (thesis sec. 5.4.2, SPEC "Units"): with the granular
//! temperature theta = <|c - u|^2>, the stress and heat flux of (5.46), (5.48) are
//!
//! ```text
//! P_ij = [p(nu) theta - eta(nu) theta^(1/2) div u] delta_ij - mu(nu) theta^(1/2) D_ij
//! q    = -kappa(nu) theta^(1/2) grad theta - lambda(nu) theta^(3/2) grad nu
//! ```
//!
//! with D_ij = (d_i u_j + d_j u_i)/2. Note that `mu` multiplies D (not 2D): it is twice the usual
//! shear viscosity. In the dilute elastic limit it reduces to twice the 2D Chapman-Enskog value
//! for hard discs, mu(0) = sqrt(pi/2)/4, and `kappa(0) = sqrt(2 pi)/8` is the 2D Chapman-Enskog
//! conductivity in these units (both tested).
//!
//! # API (stable; used by `theory::steady`, `theory::uniform` and the stability analysis)
//!
//! - [`Coefficients::new`]`(e)` validates the restitution `0 <= e <= 1` in use (the bare `e`, or
//!   [`e_eff`] when rotation is folded in; [`Coefficients::with_rotation`] does that for you).
//! - [`Coefficients::g`], [`p`](Coefficients::p), [`eta`](Coefficients::eta),
//!   [`mu`](Coefficients::mu), [`kappa`](Coefficients::kappa), [`lambda`](Coefficients::lambda)
//!   each return a [`Jet`]: the value at `nu` with its exact first and second `nu`-derivatives
//!   (`.v`, `.d`, `.dd`). [`Coefficients::at`] evaluates all six at once, sharing `g`.
//! - [`Coefficients::chi`] is the collisional dissipation (5.50).
//! - Domain: `0 <= nu < 1` (g has a pole at nu = 1); physically `nu <= `[`CLOSE_PACKING`]. The
//!   functions are pure arithmetic and never panic; outside the domain they return non-finite or
//!   meaningless numbers, so validate `nu` once with [`check_density`].

use crate::solve::jet::Jet;
use crate::Real;
use core::fmt;

/// Area fraction of the hexagonal close packing of equal discs, pi / (2 sqrt 3) = 0.9069.
pub const CLOSE_PACKING: f64 = 0.906_899_682_117_108_9;

/// Why a set of kinetic-theory parameters was rejected.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum CoeffError {
    /// The restitution coefficient is not in [0, 1] (or not finite).
    RestitutionOutOfRange,
    /// The Coulomb friction coefficient is negative or not finite.
    FrictionOutOfRange,
    /// The area fraction is not in [0, close packing].
    DensityOutOfRange,
}

impl fmt::Display for CoeffError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CoeffError::RestitutionOutOfRange => {
                f.write_str("restitution coefficient must lie in [0, 1]")
            }
            CoeffError::FrictionOutOfRange => {
                f.write_str("friction coefficient must be finite and non-negative")
            }
            CoeffError::DensityOutOfRange => f.write_str(
                "area fraction must lie in [0, 0.9069] (between vacuum and close packing)",
            ),
        }
    }
}

/// Checks `0 <= nu <= CLOSE_PACKING` and returns `nu`.
pub fn check_density<R: Real>(nu: R) -> Result<R, CoeffError> {
    if nu.is_finite() && nu >= R::ZERO && nu <= R::from_f64(CLOSE_PACKING) {
        Ok(nu)
    } else {
        Err(CoeffError::DensityOutOfRange)
    }
}

/// Effective normal restitution with rotation folded in to O(mu^2), Jenkins-Zhang 2D (5.35):
/// `e_eff = e - mu + 2 (1 + e) mu^2`.
///
/// ```
/// let e = granshear_kernel::theory::coeffs::e_eff(0.85f64, 0.2);
/// assert!((e - 0.798).abs() < 1e-12);
/// ```
pub fn e_eff<R: Real>(e: R, mu_friction: R) -> R {
    e - mu_friction + R::TWO * (R::ONE + e) * mu_friction * mu_friction
}

/// Radial distribution at contact (5.13) and its exact derivatives:
/// `g = (16 - 7 nu) / (16 (1 - nu)^2)`, `g' = (25 - 7 nu) / (16 (1 - nu)^3)`,
/// `g'' = (68 - 14 nu) / (16 (1 - nu)^4)`.
#[inline]
pub fn radial<R: Real>(nu: R) -> Jet<R> {
    let c16 = R::from_f64(16.0);
    let w = R::ONE - nu;
    let w2 = w * w;
    let den = c16 * w2;
    Jet {
        v: (c16 - R::from_f64(7.0) * nu) / den,
        d: (R::from_f64(25.0) - R::from_f64(7.0) * nu) / (den * w),
        dd: (R::from_f64(68.0) - R::from_f64(14.0) * nu) / (den * w2),
    }
}

/// `(1/nu) d(nu^2 g)/dnu = (32 - 21 nu + 7 nu^2) / (16 (1 - nu)^3)` (closed form, regular at
/// nu = 0), as a jet in nu. It appears in lambda (table 5.1).
#[inline]
fn nu2g_slope_over_nu<R: Real>(nu: Jet<R>) -> Jet<R> {
    let num = (nu * nu).scale(R::from_f64(7.0)) - nu.scale(R::from_f64(21.0));
    let w = Jet::cst(R::ONE) - nu;
    num.shift(R::from_f64(32.0)) / (w * w * w).scale(R::from_f64(16.0))
}

/// All six functions of table 5.1 at one `nu`, each with its first two derivatives.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Transport<R> {
    /// Radial distribution g(nu) (5.13).
    pub g: Jet<R>,
    /// Pressure function p(nu): P = p(nu) theta.
    pub p: Jet<R>,
    /// Bulk viscosity function eta(nu).
    pub eta: Jet<R>,
    /// Shear viscosity function mu(nu) (multiplies D_ij).
    pub mu: Jet<R>,
    /// Conductivity function kappa(nu).
    pub kappa: Jet<R>,
    /// Density-gradient heat flux function lambda(nu) (negative for e < 1).
    pub lambda: Jet<R>,
}

/// Values only (no jets) of the functions of table 5.1 at one `nu`, plus dp/dnu: the fast path
/// for solvers that need no second derivatives.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Values<R> {
    /// g(nu).
    pub g: R,
    /// p(nu).
    pub p: R,
    /// dp/dnu = 1/2 + (1 + e) d(nu^2 g)/dnu / 2.
    pub dp: R,
    /// eta(nu).
    pub eta: R,
    /// mu(nu).
    pub mu: R,
    /// kappa(nu).
    pub kappa: R,
    /// lambda(nu).
    pub lambda: R,
}

/// The transport functions of table 5.1 for one restitution coefficient `e`.
///
/// The `e`-dependent prefactors are computed once in [`Coefficients::new`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Coefficients<R> {
    e: R,
    one_e: R,
    eta_c: R,
    mu_c: [R; 3],
    kappa_c: [R; 3],
    lambda_c: R,
}

impl<R: Real> Coefficients<R> {
    /// The coefficients for restitution `e` in [0, 1] (the bare e, or e_eff with rotation).
    pub fn new(e: R) -> Result<Self, CoeffError> {
        if !(e.is_finite() && e >= R::ZERO && e <= R::ONE) {
            return Err(CoeffError::RestitutionOutOfRange);
        }
        let f = R::from_f64;
        let pi = R::PI;
        let one_e = R::ONE + e;
        let s7 = f(7.0) - f(3.0) * e;
        let s19 = f(19.0) - f(15.0) * e;
        let sqrt_pi_2 = (pi / R::TWO).sqrt();
        let sqrt_2pi = (R::TWO * pi).sqrt();
        Ok(Coefficients {
            e,
            one_e,
            eta_c: one_e / sqrt_2pi,
            mu_c: [
                sqrt_pi_2 / s7,
                sqrt_pi_2 * one_e * (f(3.0) * e + R::ONE) / (f(4.0) * s7),
                sqrt_pi_2 * (one_e * (f(3.0) * e - R::ONE) / (f(8.0) * s7) + R::ONE / pi) * one_e,
            ],
            kappa_c: [
                sqrt_2pi / (one_e * s19),
                sqrt_2pi * f(3.0) * (R::TWO * e * e + e + R::ONE) / (f(8.0) * s19),
                sqrt_2pi
                    * (f(9.0) * one_e * (R::TWO * e - R::ONE) / (f(32.0) * s19)
                        + R::ONE / (R::TWO * pi))
                    * one_e,
            ],
            lambda_c: -sqrt_pi_2 * f(3.0) * e * (R::ONE - e) / (f(16.0) * s19),
        })
    }

    /// The coefficients with rotation folded into the normal restitution:
    /// `Coefficients::new(e_eff(e_bare, mu_friction))` (5.35).
    pub fn with_rotation(e_bare: R, mu_friction: R) -> Result<Self, CoeffError> {
        if !(e_bare.is_finite() && e_bare >= R::ZERO && e_bare <= R::ONE) {
            return Err(CoeffError::RestitutionOutOfRange);
        }
        if !(mu_friction.is_finite() && mu_friction >= R::ZERO) {
            return Err(CoeffError::FrictionOutOfRange);
        }
        Self::new(e_eff(e_bare, mu_friction))
    }

    /// The restitution coefficient in use.
    #[inline]
    pub fn e(&self) -> R {
        self.e
    }

    /// Radial distribution g(nu) = (16 - 7 nu)/(16 (1 - nu)^2) (5.13).
    #[inline]
    pub fn g(&self, nu: R) -> Jet<R> {
        radial(nu)
    }

    /// p(nu) = nu [1 + (1 + e) nu g] / 2 (table 5.1); P_yy = p(nu) theta.
    #[inline]
    pub fn p(&self, nu: R) -> Jet<R> {
        let x = Jet::var(nu);
        self.p_with(x, x * x * radial(nu))
    }

    /// eta(nu) = (1 + e) nu^2 g / sqrt(2 pi) (table 5.1).
    #[inline]
    pub fn eta(&self, nu: R) -> Jet<R> {
        let x = Jet::var(nu);
        (x * x * radial(nu)).scale(self.eta_c)
    }

    /// mu(nu) = sqrt(pi/2) [1/((7 - 3e) g) + (1+e)(3e+1) nu/(4(7 - 3e))
    /// + ((1+e)(3e-1)/(8(7 - 3e)) + 1/pi)(1+e) nu^2 g] (table 5.1).
    #[inline]
    pub fn mu(&self, nu: R) -> Jet<R> {
        let x = Jet::var(nu);
        let g = radial(nu);
        self.poly3(&self.mu_c, x, g, x * x * g)
    }

    /// kappa(nu) = sqrt(2 pi) [1/((1+e)(19 - 15e) g) + 3(2e^2+e+1) nu/(8(19 - 15e))
    /// + (9(1+e)(2e-1)/(32(19 - 15e)) + 1/(2 pi))(1+e) nu^2 g] (table 5.1).
    #[inline]
    pub fn kappa(&self, nu: R) -> Jet<R> {
        let x = Jet::var(nu);
        let g = radial(nu);
        self.poly3(&self.kappa_c, x, g, x * x * g)
    }

    /// lambda(nu) = -sqrt(pi/2) 3e(1-e)/(16(19 - 15e)) [4/g + 3(1+e) nu] (1/nu) d(nu^2 g)/dnu
    /// (table 5.1), with (1/nu) d(nu^2 g)/dnu = (32 - 21 nu + 7 nu^2)/(16 (1 - nu)^3).
    #[inline]
    pub fn lambda(&self, nu: R) -> Jet<R> {
        let x = Jet::var(nu);
        self.lambda_with(x, radial(nu))
    }

    /// All six functions at `nu`.
    #[inline]
    pub fn at(&self, nu: R) -> Transport<R> {
        let x = Jet::var(nu);
        let g = radial(nu);
        let nu2g = x * x * g;
        Transport {
            g,
            p: self.p_with(x, nu2g),
            eta: nu2g.scale(self.eta_c),
            mu: self.poly3(&self.mu_c, x, g, nu2g),
            kappa: self.poly3(&self.kappa_c, x, g, nu2g),
            lambda: self.lambda_with(x, g),
        }
    }

    /// The values of all six functions and dp/dnu at `nu` (same formulas as [`Coefficients::at`],
    /// evaluated without derivative propagation; equal to `at(nu)` to rounding).
    #[inline]
    pub fn values(&self, nu: R) -> Values<R> {
        let f = R::from_f64;
        let w = R::ONE - nu;
        let w2 = w * w;
        let c16 = f(16.0);
        let g = (c16 - f(7.0) * nu) / (c16 * w2);
        let gi = R::ONE / g;
        let nu2g = nu * nu * g;
        // (1/nu) d(nu^2 g)/dnu
        let hq = (f(32.0) - f(21.0) * nu + f(7.0) * nu * nu) / (c16 * w2 * w);
        Values {
            g,
            p: (nu + self.one_e * nu2g) * R::HALF,
            dp: (R::ONE + self.one_e * nu * hq) * R::HALF,
            eta: self.eta_c * nu2g,
            mu: self.mu_c[0] * gi + self.mu_c[1] * nu + self.mu_c[2] * nu2g,
            kappa: self.kappa_c[0] * gi + self.kappa_c[1] * nu + self.kappa_c[2] * nu2g,
            lambda: self.lambda_c * (f(4.0) * gi + f(3.0) * self.one_e * nu) * hq,
        }
    }

    /// Collisional dissipation (5.50), as printed:
    /// `chi = (1 - e^2)/(4 sqrt(2 pi)) nu^2 g theta^(1/2) [4 theta - 3 sqrt(pi/2) theta^(1/2) div u]`.
    /// For div u = 0 this is `(1 - e) eta(nu) theta^(3/2)` (6.12).
    ///
    /// Warning: the DEM (tests/uniform_shear.rs) and the 2D hard-disc collision integral both
    /// give twice this at div u = 0, `(1 - e^2) sqrt(2/pi) nu^2 g theta^(3/2)` (docs/RESULTS.md,
    /// "Uniform shear"); the printed form is kept until the theory's results are redone with
    /// the correction.
    #[inline]
    pub fn chi(&self, nu: R, theta: R, div_u: R) -> R {
        let f = R::from_f64;
        let sth = theta.sqrt();
        let pref = (R::ONE - self.e * self.e) / (f(4.0) * (R::TWO * R::PI).sqrt());
        pref * nu
            * nu
            * radial(nu).v
            * sth
            * (f(4.0) * theta - f(3.0) * (R::PI / R::TWO).sqrt() * sth * div_u)
    }

    #[inline]
    fn p_with(&self, x: Jet<R>, nu2g: Jet<R>) -> Jet<R> {
        (x + nu2g.scale(self.one_e)).scale(R::HALF)
    }

    #[inline]
    fn poly3(&self, c: &[R; 3], x: Jet<R>, g: Jet<R>, nu2g: Jet<R>) -> Jet<R> {
        g.recip().scale(c[0]) + x.scale(c[1]) + nu2g.scale(c[2])
    }

    #[inline]
    fn lambda_with(&self, x: Jet<R>, g: Jet<R>) -> Jet<R> {
        let f = R::from_f64;
        let bracket = g.recip().scale(f(4.0)) + x.scale(f(3.0) * self.one_e);
        (bracket * nu2g_slope_over_nu(x)).scale(self.lambda_c)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slope_closed_form_matches_derivative_of_nu2g() {
        let nu = 0.3f64;
        let x = Jet::var(nu);
        let h = x * x * radial(nu);
        let s = nu2g_slope_over_nu(x);
        assert!((s.v - h.d / nu).abs() < 1e-13);
        // d/dnu (h'/nu) = h''/nu - h'/nu^2.
        assert!((s.d - (h.dd / nu - h.d / (nu * nu))).abs() < 1e-12);
    }

    #[test]
    fn values_match_the_jets() {
        let c = Coefficients::new(0.798f64).unwrap();
        for &nu in &[0.0, 0.01, 0.12, 0.5, 0.87] {
            let (v, t) = (c.values(nu), c.at(nu));
            // Same formulas, different association: rounding only.
            let close = |a: f64, b: f64| (a - b).abs() <= 1e-14 * (1.0 + b.abs());
            assert!(close(v.g, t.g.v) && close(v.p, t.p.v) && close(v.dp, t.p.d));
            assert!(close(v.eta, t.eta.v) && close(v.mu, t.mu.v));
            assert!(close(v.kappa, t.kappa.v) && close(v.lambda, t.lambda.v));
        }
    }

    #[test]
    fn rejects_bad_restitution() {
        assert_eq!(
            Coefficients::new(1.2f64),
            Err(CoeffError::RestitutionOutOfRange)
        );
        assert_eq!(
            Coefficients::with_rotation(0.85f64, -0.1),
            Err(CoeffError::FrictionOutOfRange)
        );
    }
}
