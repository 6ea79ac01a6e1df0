//! Uniform simple shear and the Bagnold relation (thesis sec. 7.1 (7.1) and sec. 9.1).
//!
//! With nu, theta and the shear rate a = du_x/dy uniform, div u = 0 and no heat flux, the energy
//! equation of (5.51) reduces to viscous heating = collisional dissipation:
//!
//! ```text
//! -P_xy a = chi   with   P_xy = -mu(nu) theta^(1/2) a / 2,   chi = chi0(nu) theta^(3/2)
//! => a^2 = 2 chi0(nu) theta / mu(nu)                                                (7.1)
//! tau = P_xy = -mu(nu)^(3/2) a^2 / (2 sqrt(2 chi0(nu)))
//! ```
//!
//! With the printed set chi0 = (1 - e) eta = (1 - e^2) nu^2 g / sqrt(2 pi) (6.12), which gives
//! a = (2/pi)^(1/4) sqrt((1 - e^2) g / mu) nu theta^(1/2) and tau = -(pi/2)^(1/4) mu^(3/2) /
//! (2 (1 - e^2)^(1/2) nu g^(1/2)) a^2: the printed (9.10) and (9.11) lack the factors
//! (2/pi)^(1/4) = 0.8932 and (pi/2)^(1/4) = 1.1195, because they drop the 1/sqrt(2 pi) of eta
//! (table 5.1). With the corrected chi0 = (1 - e^2) sqrt(2/pi) nu^2 g the shear rate at given
//! theta is sqrt(2) times the printed set's. The printed forms are available as
//! [`printed_shear_rate`] and [`printed_bagnold_prefactor`] for comparison.
//!
//! The ratio eps = (tau / P_yy)^2 of the uniform state, `chi0 mu / (2 p(nu)^2)`, is the
//! critical eps of the steady problem ([`crate::theory::steady`]).

use crate::theory::coeffs::Coefficients;
use crate::Real;

/// The uniform shear state at one area fraction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UniformShear<R> {
    /// Area fraction.
    pub nu: R,
    /// Shear rate du_x/dy.
    pub shear_rate: R,
    /// Granular temperature theta = <|c - u|^2>.
    pub theta: R,
    /// Normal stress P_yy = p(nu) theta.
    pub p_yy: R,
    /// Shear stress P_xy (negative for a positive shear rate).
    pub tau: R,
}

impl<R: Real> UniformShear<R> {
    /// The uniform state with area fraction `nu` sheared at rate `a`: theta from (7.1).
    /// For e = 1 there is no dissipation and theta is infinite.
    pub fn from_shear_rate(c: &Coefficients<R>, nu: R, a: R) -> Self {
        let t = c.at(nu);
        let theta = a * a * t.mu.v / (R::TWO * t.chi0.v);
        Self::build(c, nu, a, theta)
    }

    /// The uniform state with area fraction `nu` at temperature `theta`: the shear rate of (7.1).
    pub fn from_temperature(c: &Coefficients<R>, nu: R, theta: R) -> Self {
        let a = shear_rate(c, nu, theta);
        Self::build(c, nu, a, theta)
    }

    fn build(c: &Coefficients<R>, nu: R, a: R, theta: R) -> Self {
        let t = c.at(nu);
        UniformShear {
            nu,
            shear_rate: a,
            theta,
            p_yy: t.p.v * theta,
            tau: -t.mu.v * theta.sqrt() * a * R::HALF,
        }
    }

    /// Energy balance residual: viscous heating -tau a minus dissipation chi (zero for this state).
    pub fn energy_residual(&self, c: &Coefficients<R>) -> R {
        -self.tau * self.shear_rate - c.chi(self.nu, self.theta, R::ZERO)
    }
}

/// Shear rate of uniform shear (7.1): `a = sqrt(2 chi0 theta / mu)`.
pub fn shear_rate<R: Real>(c: &Coefficients<R>, nu: R, theta: R) -> R {
    let t = c.at(nu);
    (R::TWO * t.chi0.v * theta / t.mu.v).sqrt()
}

/// Bagnold prefactor B with tau = -B a^2 (derived, see the module doc):
/// `B = mu^(3/2) / (2 sqrt(2 chi0))`.
pub fn bagnold_prefactor<R: Real>(c: &Coefficients<R>, nu: R) -> R {
    let t = c.at(nu);
    let mu = t.mu.v;
    mu * mu.sqrt() / (R::TWO * (R::TWO * t.chi0.v).sqrt())
}

/// Shear stress of uniform shear at rate `a`: tau = -B a^2.
pub fn bagnold_tau<R: Real>(c: &Coefficients<R>, nu: R, a: R) -> R {
    -bagnold_prefactor(c, nu) * a * a
}

/// The shear rate as printed in (9.10): `sqrt((1 - e^2) g / mu) nu theta^(1/2)`.
pub fn printed_shear_rate<R: Real>(c: &Coefficients<R>, nu: R, theta: R) -> R {
    let t = c.at(nu);
    let e = c.e();
    ((R::ONE - e * e) * t.g.v / t.mu.v).sqrt() * nu * theta.sqrt()
}

/// The Bagnold prefactor as printed in (9.11): `mu^(3/2) / (2 (1 - e^2)^(1/2) nu g^(1/2))`.
pub fn printed_bagnold_prefactor<R: Real>(c: &Coefficients<R>, nu: R) -> R {
    let t = c.at(nu);
    let e = c.e();
    let mu = t.mu.v;
    mu * mu.sqrt() / (R::TWO * (R::ONE - e * e).sqrt() * nu * t.g.v.sqrt())
}

/// Critical eps = (tau / P_yy)^2 of uniform shear at `nu`: `chi0 mu / (2 p(nu)^2)`.
/// In the steady problem G(nu) < 0 (dissipation beats heating) exactly when eps < this value.
pub fn critical_eps<R: Real>(c: &Coefficients<R>, nu: R) -> R {
    let t = c.at(nu);
    t.chi0.v * t.mu.v / (R::TWO * t.p.v * t.p.v)
}
