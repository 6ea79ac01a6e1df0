//! The tangential restitution beta: sticking (beta_0, thesis (3.14), (3.23), (3.27)) and Walton's
//! sliding branch (3.9), with the crossover angle gamma_0.
//!
//! ## Effective mass
//!
//! A tangential force F_t at the contact point of two discs (equal mass m, moment of inertia I)
//! changes the relative tangential velocity of the contact point through both translation and
//! rotation: d v_t/dt = F_t (2/m + 2 (sigma/2)^2 / I) = F_t A / M with M = m/2 and
//!
//! ```text
//! A = 1 + m sigma^2 / (4 I)       discs (I = m sigma^2/8): A = 3;  spheres (I = m sigma^2/10): 7/2
//! ```
//!
//! so the tangential coordinate is the oscillator (M/A) u_t'' + eta_t u_t' + k_t u_t = 0, i.e.
//! a_t = A eta_t / (2M), w_t^2 = A k_t / M, as long as it sticks.
//!
//! ## Sticking: beta_0
//!
//! beta_0 = -u_t'(T)/u_t'(0) with T the normal contact duration (3.23): T = pi/b_n under the
//! overlap-zero criterion (the thesis), T = t_F under the force-zero one (the tangential force
//! is capped by mu |F_n| = 0 from then on). For the thesis's parameters (k_t = k_n/4,
//! eta_t = eta_n/2, A = 3): a_t = 4.5, b_t = 66.93, T = 0.040588 and beta_0 = 0.78205; the
//! thesis prints 0.769235 (3.29), which no consistent reading of (3.27) with these numbers gives.
//!
//! ## Sliding: Walton's line
//!
//! If the contact slides throughout, the tangential impulse is mu times the normal one, J_n =
//! M (1 + e) v_n, so beta = -1 + mu (1 + e) A cot(gamma) (3.9), cot(gamma) = |G_n| / |G_t|
//! (3.11): Walton's slope is s = mu (1 + e) A (1.1312 for discs with e = 0.8854; the thesis's
//! (3.31) writes 7/2, the sphere value, and prints 1.12442). The branches meet at
//! cot(gamma_0) = (1 + beta_0)/s.
//!
//! With the linear (attractive-tail) law the Coulomb cap is mu |F_n|, and |F_n| integrates to
//! M v_n (1 + 2 e_F - e) > M v_n (1 + e): the friction keeps acting while the dashpot pulls.
//! [`TangentialRestitution::slope_coulomb`] is that slope (0.28% above Walton's for the thesis).

use super::normal::{EndOfContact, NormalRestitution};
use super::oscillator::Oscillator;
use super::RestitutionError;
use crate::dem::params::ParamError;
use crate::Real;

/// A = 1 + m sigma^2 / (4 I): how much more a tangential force at the contact point accelerates
/// the contact point than the centre of mass (3 for discs, 7/2 for spheres).
///
/// ```
/// use granshear_kernel::collision::tangential::inertia_factor;
/// assert_eq!(inertia_factor(1.0f64, 1.0, 1.0 / 8.0), 3.0);
/// assert_eq!(inertia_factor(1.0f64, 1.0, 1.0 / 10.0), 3.5);
/// ```
pub fn inertia_factor<R: Real>(mass: R, diameter: R, inertia: R) -> R {
    R::ONE + mass * diameter * diameter / (R::from_f64(4.0) * inertia)
}

/// The tangential restitution of two equal discs (module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TangentialRestitution<R> {
    /// A = 1 + m sigma^2 / (4 I).
    pub a_factor: R,
    /// The sticking oscillator of u_t (effective mass M/A).
    pub oscillator: Oscillator<R>,
    /// Sticking restitution beta_0 = -u_t'(T)/u_t'(0) at the end T of the normal contact.
    pub beta_0: R,
    /// Sticking restitution at the force zero t_F of the normal contact (= beta_0 under the
    /// force-zero criterion; under the overlap-zero one, what the contact has when its Coulomb
    /// cap mu |F_n| passes through zero).
    pub beta_force_zero: R,
    /// Walton's slope mu (1 + e) A (3.9).
    pub slope: R,
    /// The slope of a contact that slides throughout under the cap mu |F_n| of the criterion:
    /// mu (1 + 2 e_F - e) A (overlap zero) or mu (1 + e) A (force zero).
    pub slope_coulomb: R,
    /// cot(gamma_0) = (1 + beta_0)/slope, where Walton's branches meet.
    pub cot_gamma_0: R,
    /// gamma_0 in radians (the angle between G and the normal).
    pub gamma_0: R,
}

impl<R: Real> TangentialRestitution<R> {
    /// beta_0, the Walton slope and gamma_0 for tangential spring `k_t` and dashpot `eta_t`
    /// (>= 0), friction `mu` (>= 0), reduced mass `m_red` (> 0), inertia factor `a_factor`
    /// (>= 1, [`inertia_factor`]) and the normal contact `normal`.
    ///
    /// ```
    /// use granshear_kernel::collision::normal::{EndOfContact, NormalRestitution};
    /// use granshear_kernel::collision::tangential::TangentialRestitution;
    /// let n = NormalRestitution::new(3000.0f64, 3.0, 0.5, EndOfContact::OverlapZero).unwrap();
    /// let t = TangentialRestitution::new(750.0, 1.5, 0.2, 0.5, 3.0, &n).unwrap();
    /// assert!((t.beta_0 - 0.782051).abs() < 1e-6);
    /// assert!((t.slope - 1.131214).abs() < 1e-6);
    /// assert!((t.cot_gamma_0 - 1.575343).abs() < 1e-6);
    /// ```
    pub fn new(
        k_t: R,
        eta_t: R,
        mu: R,
        m_red: R,
        a_factor: R,
        normal: &NormalRestitution<R>,
    ) -> Result<Self, RestitutionError> {
        check("k_t", k_t, false)?;
        check("eta_t", eta_t, false)?;
        check("mu", mu, false)?;
        check("reduced mass", m_red, true)?;
        if !(a_factor.is_finite()) {
            return Err(ParamError::NotFinite("inertia factor").into());
        }
        if !(a_factor >= R::ONE) {
            return Err(ParamError::NotPositive("inertia factor - 1").into());
        }
        let osc = Oscillator::new(k_t, eta_t, m_red / a_factor);
        let beta_at = |t: R| -osc.state(t).1;
        let beta_0 = beta_at(normal.t_c);
        let beta_force_zero = beta_at(normal.t_force_zero);
        let slope = mu * (R::ONE + normal.e) * a_factor;
        let slope_coulomb = match normal.end {
            EndOfContact::OverlapZero => {
                mu * (R::ONE + R::TWO * normal.e_force_zero - normal.e) * a_factor
            }
            _ => slope,
        };
        let cot_gamma_0 = if slope > R::ZERO {
            (R::ONE + beta_0) / slope
        } else {
            R::MAX
        };
        Ok(Self {
            a_factor,
            oscillator: osc,
            beta_0,
            beta_force_zero,
            slope,
            slope_coulomb,
            cot_gamma_0,
            gamma_0: R::ONE.atan2(cot_gamma_0),
        })
    }

    /// Walton's two-branch beta (3.9) at `cot_gamma` >= 0: the sliding line below cot(gamma_0),
    /// beta_0 above.
    pub fn walton(&self, cot_gamma: R) -> R {
        if cot_gamma < self.cot_gamma_0 {
            -R::ONE + self.slope * cot_gamma
        } else {
            self.beta_0
        }
    }
}

fn check<R: Real>(name: &'static str, x: R, strictly: bool) -> Result<(), ParamError> {
    if !x.is_finite() {
        Err(ParamError::NotFinite(name))
    } else if strictly && !(x > R::ZERO) {
        Err(ParamError::NotPositive(name))
    } else if !(x >= R::ZERO) {
        Err(ParamError::Negative(name))
    } else {
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn normal(end: EndOfContact) -> NormalRestitution<f64> {
        NormalRestitution::new(3000.0, 3.0, 0.5, end).unwrap()
    }

    #[test]
    fn beta_0_follows_the_thesis_formula_3_27_read_consistently() {
        // (3.27) in the oscillator's own variables: exp(-a_t T)(a_t/b_t sin(b_t T) - cos(b_t T)).
        let n = normal(EndOfContact::OverlapZero);
        let t = TangentialRestitution::new(750.0, 1.5, 0.2, 0.5, 3.0, &n).unwrap();
        let (a, b) = (4.5f64, (4500.0f64 - 20.25).sqrt());
        let tc = n.t_c;
        let direct = (-a * tc).exp() * (a / b * (b * tc).sin() - (b * tc).cos());
        assert!((t.beta_0 - direct).abs() < 1e-14);
    }

    #[test]
    fn sphere_inertia_changes_a_and_the_slope_by_seven_sixths() {
        let n = normal(EndOfContact::OverlapZero);
        let disc = TangentialRestitution::new(750.0, 1.5, 0.2, 0.5, 3.0, &n).unwrap();
        let sphere = TangentialRestitution::new(750.0, 1.5, 0.2, 0.5, 3.5, &n).unwrap();
        assert!((sphere.slope / disc.slope - 7.0 / 6.0).abs() < 1e-14);
        // The sphere's lighter effective mass M/A oscillates faster: a different beta_0.
        assert!((sphere.beta_0 - disc.beta_0).abs() > 1e-3);
    }

    #[test]
    fn walton_branches_meet_at_gamma_0() {
        let n = normal(EndOfContact::OverlapZero);
        let t = TangentialRestitution::new(750.0, 1.5, 0.2, 0.5, 3.0, &n).unwrap();
        let c0 = t.cot_gamma_0;
        assert!((-1.0 + t.slope * c0 - t.beta_0).abs() < 1e-14);
        assert_eq!(t.walton(10.0), t.beta_0);
        assert!((t.walton(0.0) + 1.0).abs() < 1e-15);
    }

    #[test]
    fn frictionless_contacts_keep_their_tangential_velocity() {
        let n = normal(EndOfContact::ForceZero);
        let t = TangentialRestitution::new(0.0, 0.0, 0.0, 0.5, 3.0, &n).unwrap();
        assert_eq!(t.beta_0, -1.0);
        assert_eq!(t.walton(0.5), -1.0);
    }
}
