//! Jenkins-Richman transport coefficients of a 2D gas of inelastic discs (thesis table 5.1), as
//! printed and as derived from the 2D Enskog collision integrals.
//!
//! All quantities are dimensionless (thesis sec. 5.4.2, SPEC "Units"): with the granular
//! temperature theta = <|c - u|^2>, the stress, heat flux and dissipation of (5.46)-(5.50) are
//!
//! ```text
//! P_ij = [p(nu) theta - eta(nu) theta^(1/2) div u] delta_ij - mu(nu) theta^(1/2) S_ij
//! q    = -kappa(nu) theta^(1/2) grad theta - lambda(nu) theta^(3/2) grad nu
//! chi  = chi0(nu) theta^(3/2) - chi1(nu) theta div u
//! ```
//!
//! per particle density rho_p = 4/pi. Note that `mu` multiplies the strain rate (not twice it): it
//! is twice the usual shear viscosity. Two sets, [`CoefficientSet`]:
//!
//! - [`CoefficientSet::Printed`]: table 5.1 and (5.50) exactly as the thesis prints them, with
//!   the full strain rate S_ij = D_ij = (d_i u_j + d_j u_i)/2 of (5.46);
//!   chi0 = (1 - e) eta = (1 - e^2) nu^2 g / sqrt(2 pi), chi1 = (3/8)(1 - e^2) nu^2 g.
//! - [`CoefficientSet::Corrected`] (the default), derived in docs/theory.md "The collision
//!   integrals": the dissipation twice the printed one in both parts,
//!   chi0 = (1 - e^2) sqrt(2/pi) nu^2 g = 2 (1 - e) eta, chi1 = (3/4)(1 - e^2) nu^2 g;
//!   the strain rate in the stress traceless, S_ij = D_ij - (div u / 2) delta_ij (for which the
//!   printed eta is the Enskog bulk viscosity and the printed 1/pi term of mu its collisional
//!   shear viscosity); and the kinetic part of mu with the first-Sonine collision frequency
//!   (1 + e)(7 - 3e)/8 instead of the printed (7 - 3e)/4, i.e. the printed 1/((7-3e) g) and its
//!   two cross terms times 2/(1 + e); and the collisional conductivity half the printed one,
//!   (1 + e) nu^2 g / (2 sqrt(2 pi)) (the 1/(2 pi) of table 5.1's kappa reads 1/(4 pi); this is
//!   Gass's 2D Enskog value (4/pi) nu^2 g kappa(0) at e = 1). p, eta, lambda and the kinetic
//!   part of kappa are the printed ones in both sets. Every collisional part is checked by a
//!   Monte Carlo evaluation of the Enskog integrals (tests/collision_integrals.rs).
//!
//! Elastic dilute limits (both sets): mu(0) = sqrt(pi/2)/4, twice the 2D Chapman-Enskog shear
//! viscosity of hard discs, and `kappa(0) = sqrt(2 pi)/8`, the 2D Chapman-Enskog conductivity
//! in these units (tested).
//!
//! # API (stable; used by `theory::steady`, `theory::uniform` and the stability analysis)
//!
//! - [`Coefficients::new`]`(e, set)` validates the restitution `0 <= e <= 1` in use (the bare
//!   `e`, or [`e_eff`] when rotation is folded in; [`Coefficients::with_rotation`] does that for
//!   you).
//! - [`Coefficients::g`], [`p`](Coefficients::p), [`eta`](Coefficients::eta),
//!   [`mu`](Coefficients::mu), [`kappa`](Coefficients::kappa), [`lambda`](Coefficients::lambda)
//!   each return a [`Jet`]: the value at `nu` with its exact first and second `nu`-derivatives
//!   (`.v`, `.d`, `.dd`). [`Coefficients::at`] evaluates all six at once, sharing `g`.
//! - [`Coefficients::chi0`], [`chi1`](Coefficients::chi1) are the two parts of the
//!   dissipation, [`Coefficients::chi`] the dissipation itself (5.50);
//!   [`Coefficients::traceless_strain`] says which strain rate the stress takes.
//! - Domain: `0 <= nu < 1` (g has a pole at nu = 1); physically `nu <= `[`CLOSE_PACKING`]. The
//!   functions are pure arithmetic and never panic; outside the domain they return non-finite or
//!   meaningless numbers, so validate `nu` once with [`check_density`].

use crate::solve::jet::Jet;
use crate::theory::radial::torquato;
pub use crate::theory::radial::{radial, Radial, CLOSE_PACKING, TORQUATO_FREEZING, TORQUATO_RCP};
use crate::Real;
use core::fmt;

/// Which transport coefficients: the thesis as printed, or derived from the collision
/// integrals (module doc; docs/theory.md).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum CoefficientSet {
    /// Table 5.1 and (5.50) exactly as printed, with the full strain rate of (5.46).
    Printed,
    /// Derived for 2D inelastic hard discs: chi doubled, traceless strain rate, first-Sonine
    /// kinetic viscosity, collisional conductivity halved.
    #[default]
    Corrected,
}

impl CoefficientSet {
    /// `"printed"` or `"corrected"`, as the command line and output headers spell it.
    pub fn name(self) -> &'static str {
        match self {
            CoefficientSet::Printed => "printed",
            CoefficientSet::Corrected => "corrected",
        }
    }
}

impl fmt::Display for CoefficientSet {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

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
    /// Dissipation at div u = 0 per theta^(3/2), chi0(nu).
    pub chi0: Jet<R>,
    /// Dissipation's div-u coefficient per theta, chi1(nu).
    pub chi1: Jet<R>,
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
    /// chi0(nu): the dissipation at div u = 0 per theta^(3/2).
    pub chi0: R,
    /// chi1(nu): the dissipation's div-u coefficient per theta.
    pub chi1: R,
}

/// The transport functions of table 5.1 for one restitution coefficient `e` and one
/// [`CoefficientSet`].
///
/// The `e`-dependent prefactors are computed once in [`Coefficients::new`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Coefficients<R> {
    e: R,
    set: CoefficientSet,
    one_e: R,
    chi0_c: R,
    chi1_c: R,
    eta_c: R,
    mu_c: [R; 3],
    kappa_c: [R; 3],
    lambda_c: R,
    radial: Radial,
}

impl<R: Real> Coefficients<R> {
    /// The coefficients of `set` for restitution `e` in [0, 1] (the bare e, or e_eff with
    /// rotation).
    pub fn new(e: R, set: CoefficientSet) -> Result<Self, CoeffError> {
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
        // Kinetic part of mu: sqrt(pi/2) / ((7 - 3e) g) as printed; with the first-Sonine
        // collision frequency (1 + e)(7 - 3e)/8, 2 sqrt(pi/2) / ((1 + e)(7 - 3e) g).
        // Its two cross terms carry the same prefactor (module doc).
        // Collisional conductivity (1 + e) nu^2 g / sqrt(2 pi) as printed (the 1/(2 pi) term);
        // the Enskog integral gives half that, (1 + e) nu^2 g / (2 sqrt(2 pi)) (module doc).
        let (mu_k, chi_factor, kappa_coll) = match set {
            CoefficientSet::Printed => (sqrt_pi_2 / s7, R::ONE, R::ONE / (R::TWO * pi)),
            CoefficientSet::Corrected => (
                R::TWO * sqrt_pi_2 / (one_e * s7),
                R::TWO,
                R::ONE / (f(4.0) * pi),
            ),
        };
        let one_e2 = (R::ONE - e) * one_e;
        Ok(Coefficients {
            e,
            set,
            one_e,
            chi0_c: chi_factor * one_e2 / sqrt_2pi,
            chi1_c: chi_factor * f(3.0) / f(8.0) * one_e2,
            eta_c: one_e / sqrt_2pi,
            mu_c: [
                mu_k,
                mu_k * one_e * (f(3.0) * e + R::ONE) / f(4.0),
                mu_k * one_e * one_e * (f(3.0) * e - R::ONE) / f(8.0) + one_e / sqrt_2pi,
            ],
            kappa_c: [
                sqrt_2pi / (one_e * s19),
                sqrt_2pi * f(3.0) * (R::TWO * e * e + e + R::ONE) / (f(8.0) * s19),
                sqrt_2pi
                    * (f(9.0) * one_e * (R::TWO * e - R::ONE) / (f(32.0) * s19) + kappa_coll)
                    * one_e,
            ],
            lambda_c: -sqrt_pi_2 * f(3.0) * e * (R::ONE - e) / (f(16.0) * s19),
            radial: Radial::Henderson,
        })
    }

    /// The same coefficients with the radial distribution `radial` (Henderson's (5.13) unless
    /// set).
    pub fn with_radial(mut self, radial: Radial) -> Self {
        self.radial = radial;
        self
    }

    /// The radial distribution in use.
    #[inline]
    pub fn radial(&self) -> Radial {
        self.radial
    }

    /// The largest area fraction the radial distribution allows ([`Radial::max_density`]).
    #[inline]
    pub fn max_density(&self) -> R {
        R::from_f64(self.radial.max_density())
    }

    /// g(nu) as a jet for the distribution in use.
    #[inline]
    fn g_jet(&self, nu: R) -> Jet<R> {
        match self.radial {
            Radial::Henderson => radial(nu),
            Radial::Torquato => torquato(nu).0,
        }
    }

    /// (1/nu) d(nu^2 g)/dnu = 2 g + nu g' as a jet in nu (regular at nu = 0).
    #[inline]
    fn slope_jet(&self, x: Jet<R>) -> Jet<R> {
        let dense = x.v > R::from_f64(TORQUATO_FREEZING);
        match self.radial {
            Radial::Torquato if dense => {
                let (g, g3) = torquato(x.v);
                let nu = x.v;
                Jet {
                    v: R::TWO * g.v + nu * g.d,
                    d: R::from_f64(3.0) * g.d + nu * g.dd,
                    dd: R::from_f64(4.0) * g.dd + nu * g3,
                }
            }
            // Henderson's, and Torquato's below freezing (the same function): the closed form.
            _ => nu2g_slope_over_nu(x),
        }
    }

    /// The coefficients with rotation folded into the normal restitution:
    /// `Coefficients::new(e_eff(e_bare, mu_friction), set)` (5.35).
    pub fn with_rotation(
        e_bare: R,
        mu_friction: R,
        set: CoefficientSet,
    ) -> Result<Self, CoeffError> {
        if !(e_bare.is_finite() && e_bare >= R::ZERO && e_bare <= R::ONE) {
            return Err(CoeffError::RestitutionOutOfRange);
        }
        if !(mu_friction.is_finite() && mu_friction >= R::ZERO) {
            return Err(CoeffError::FrictionOutOfRange);
        }
        Self::new(e_eff(e_bare, mu_friction), set)
    }

    /// The coefficient set in use.
    #[inline]
    pub fn set(&self) -> CoefficientSet {
        self.set
    }

    /// Whether the stress takes the traceless strain rate D_ij - (div u / 2) delta_ij
    /// (corrected set) or the full D_ij of (5.46) (printed set).
    #[inline]
    pub fn traceless_strain(&self) -> bool {
        self.set == CoefficientSet::Corrected
    }

    /// The restitution coefficient in use.
    #[inline]
    pub fn e(&self) -> R {
        self.e
    }

    /// Radial distribution g(nu): Henderson's (16 - 7 nu)/(16 (1 - nu)^2) (5.13) unless
    /// [`Coefficients::with_radial`] chose another.
    #[inline]
    pub fn g(&self, nu: R) -> Jet<R> {
        self.g_jet(nu)
    }

    /// p(nu) = nu [1 + (1 + e) nu g] / 2 (table 5.1); P_yy = p(nu) theta.
    #[inline]
    pub fn p(&self, nu: R) -> Jet<R> {
        let x = Jet::var(nu);
        self.p_with(x, x * x * self.g_jet(nu))
    }

    /// eta(nu) = (1 + e) nu^2 g / sqrt(2 pi) (table 5.1).
    #[inline]
    pub fn eta(&self, nu: R) -> Jet<R> {
        let x = Jet::var(nu);
        (x * x * self.g_jet(nu)).scale(self.eta_c)
    }

    /// mu(nu) = M [1/g + (1+e)(3e+1) nu/4 + (1+e)^2 (3e-1) nu^2 g / 8] + (1+e) nu^2 g / sqrt(2 pi)
    /// with M = sqrt(pi/2)/(7 - 3e) as printed (table 5.1) and 2 sqrt(pi/2)/((1+e)(7 - 3e))
    /// corrected (module doc).
    #[inline]
    pub fn mu(&self, nu: R) -> Jet<R> {
        let x = Jet::var(nu);
        let g = self.g_jet(nu);
        self.poly3(&self.mu_c, x, g, x * x * g)
    }

    /// kappa(nu) = sqrt(2 pi) [1/((1+e)(19 - 15e) g) + 3(2e^2+e+1) nu/(8(19 - 15e)) +
    /// (9(1+e)(2e-1)/(32(19 - 15e)) + K)(1+e) nu^2 g] with K = 1/(2 pi) as printed in
    /// table 5.1 and K = 1/(4 pi) corrected (module doc).
    #[inline]
    pub fn kappa(&self, nu: R) -> Jet<R> {
        let x = Jet::var(nu);
        let g = self.g_jet(nu);
        self.poly3(&self.kappa_c, x, g, x * x * g)
    }

    /// lambda(nu) = -sqrt(pi/2) 3e(1-e)/(16(19 - 15e)) [4/g + 3(1+e) nu] (1/nu) d(nu^2 g)/dnu
    /// (table 5.1), with (1/nu) d(nu^2 g)/dnu = (32 - 21 nu + 7 nu^2)/(16 (1 - nu)^3).
    #[inline]
    pub fn lambda(&self, nu: R) -> Jet<R> {
        let x = Jet::var(nu);
        self.lambda_with(x, self.g_jet(nu))
    }

    /// All six functions at `nu`.
    #[inline]
    pub fn at(&self, nu: R) -> Transport<R> {
        let x = Jet::var(nu);
        let g = self.g_jet(nu);
        let nu2g = x * x * g;
        Transport {
            g,
            p: self.p_with(x, nu2g),
            eta: nu2g.scale(self.eta_c),
            mu: self.poly3(&self.mu_c, x, g, nu2g),
            kappa: self.poly3(&self.kappa_c, x, g, nu2g),
            lambda: self.lambda_with(x, g),
            chi0: nu2g.scale(self.chi0_c),
            chi1: nu2g.scale(self.chi1_c),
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
        // g and (1/nu) d(nu^2 g)/dnu: closed forms for Henderson's, the jet otherwise.
        let dense = nu > f(TORQUATO_FREEZING);
        let (g, hq) = match self.radial {
            Radial::Torquato if dense => {
                let g = torquato(nu).0;
                (g.v, R::TWO * g.v + nu * g.d)
            }
            _ => (
                (c16 - f(7.0) * nu) / (c16 * w2),
                (f(32.0) - f(21.0) * nu + f(7.0) * nu * nu) / (c16 * w2 * w),
            ),
        };
        let gi = R::ONE / g;
        let nu2g = nu * nu * g;
        Values {
            g,
            p: (nu + self.one_e * nu2g) * R::HALF,
            dp: (R::ONE + self.one_e * nu * hq) * R::HALF,
            eta: self.eta_c * nu2g,
            mu: self.mu_c[0] * gi + self.mu_c[1] * nu + self.mu_c[2] * nu2g,
            kappa: self.kappa_c[0] * gi + self.kappa_c[1] * nu + self.kappa_c[2] * nu2g,
            lambda: self.lambda_c * (f(4.0) * gi + f(3.0) * self.one_e * nu) * hq,
            chi0: self.chi0_c * nu2g,
            chi1: self.chi1_c * nu2g,
        }
    }

    /// chi0(nu) = chi / theta^(3/2) at div u = 0: `(1 - e^2) nu^2 g / sqrt(2 pi)` as printed
    /// ((5.50), = (1 - e) eta (6.12)); `(1 - e^2) sqrt(2/pi) nu^2 g` = 2 (1 - e) eta corrected
    /// (docs/theory.md; the DEM's Haff cooling and homogeneous shear confirm it).
    #[inline]
    pub fn chi0(&self, nu: R) -> Jet<R> {
        let x = Jet::var(nu);
        (x * x * self.g_jet(nu)).scale(self.chi0_c)
    }

    /// chi1(nu), the coefficient of -theta div u in chi: `(3/8)(1 - e^2) nu^2 g` as printed
    /// (5.50), `(3/4)(1 - e^2) nu^2 g` corrected.
    #[inline]
    pub fn chi1(&self, nu: R) -> Jet<R> {
        let x = Jet::var(nu);
        (x * x * self.g_jet(nu)).scale(self.chi1_c)
    }

    /// The values (chi0(nu), chi1(nu)) without their derivatives (the fast path of the
    /// relaxation solver's cells).
    #[inline]
    pub fn chi_parts(&self, nu: R) -> (R, R) {
        let nu2g = nu * nu * self.g_jet(nu).v;
        (self.chi0_c * nu2g, self.chi1_c * nu2g)
    }

    /// Collisional dissipation `chi = chi0(nu) theta^(3/2) - chi1(nu) theta div u` (5.50; printed:
    /// `(1 - e^2)/(4 sqrt(2 pi)) nu^2 g theta^(1/2) [4 theta - 3 sqrt(pi/2) theta^(1/2) div u]`,
    /// corrected: twice that).
    #[inline]
    pub fn chi(&self, nu: R, theta: R, div_u: R) -> R {
        let nu2g = nu * nu * self.g_jet(nu).v;
        nu2g * theta * (self.chi0_c * theta.sqrt() - self.chi1_c * div_u)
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
        (bracket * self.slope_jet(x)).scale(self.lambda_c)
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
        for set in [CoefficientSet::Printed, CoefficientSet::Corrected] {
            let c = Coefficients::new(0.798f64, set).unwrap();
            for &nu in &[0.0, 0.01, 0.12, 0.5, 0.87] {
                let (v, t) = (c.values(nu), c.at(nu));
                // Same formulas, different association: rounding only.
                let close = |a: f64, b: f64| (a - b).abs() <= 1e-14 * (1.0 + b.abs());
                assert!(close(v.g, t.g.v) && close(v.p, t.p.v) && close(v.dp, t.p.d));
                assert!(close(v.eta, t.eta.v) && close(v.mu, t.mu.v));
                assert!(close(v.kappa, t.kappa.v) && close(v.lambda, t.lambda.v));
                assert!(close(v.chi0, t.chi0.v) && close(v.chi1, t.chi1.v));
            }
        }
    }

    #[test]
    fn rejects_bad_restitution() {
        assert_eq!(
            Coefficients::new(1.2f64, CoefficientSet::Corrected),
            Err(CoeffError::RestitutionOutOfRange)
        );
        assert_eq!(
            Coefficients::with_rotation(0.85f64, -0.1, CoefficientSet::Printed),
            Err(CoeffError::FrictionOutOfRange)
        );
    }
}
