//! The normal restitution of the linear spring-dashpot (thesis sec. 3.2, (3.13)-(3.26)).
//!
//! The overlap u of a head-on collision obeys M u'' + eta_n u' + k_n u = 0 with the reduced mass
//! M = m_1 m_2 / (m_1 + m_2) (m/2 for two discs, ~m against a heavy wall), from u = 0,
//! u' = v_0 (the [`Oscillator`] with a = eta_n/(2M), w0^2 = k_n/M). The contact force is
//! F_n = k_n u + eta_n u' = M (w0^2 u + 2 a u').
//!
//! ## When does the contact end?
//!
//! Two criteria, and they differ (the module [`oscillator`](super::oscillator) has the algebra):
//!
//! - **Overlap zero** ([`EndOfContact::OverlapZero`], the thesis's (3.22), granshear's
//!   [`NormalForce::Linear`]): the discs separate when u returns to zero. Underdamped only: at
//!   t_c = pi/b (3.25), e = exp(-pi a/b) (3.26). Before that, from t_F on, the force is
//!   attractive (the dashpot pulls the receding discs); a critically or overdamped contact never
//!   returns to u = 0 at all (the discs stick, e = 0 in the limit), which [`NormalRestitution::new`]
//!   reports as [`RestitutionError::NeverSeparates`].
//! - **Force zero** ([`EndOfContact::ForceZero`], [`NormalForce::Repulsive`]): the force is clamped
//!   at zero, so the interaction ends at the first zero t_F of k_n u + eta_n u' and the discs then
//!   coast apart at e v_0 while the last of the overlap closes. In every regime
//!   e = exp(-a t_F) with t_F = 2 atan2(b, a)/b (under), 2/a (critical, e = e^-2 = 0.1353),
//!   2 artanh(c/a)/c (over). For the thesis's parameters t_F = 0.03959 (against t_c = 0.04059)
//!   and e = 0.88802 (against 0.88536): the attractive tail costs 0.0027 in e.
//!
//! [`NormalForce::Linear`]: crate::dem::NormalForce::Linear
//! [`NormalForce::Repulsive`]: crate::dem::NormalForce::Repulsive

use super::oscillator::{Damping, Oscillator};
use crate::dem::params::ParamError;
use crate::dem::NormalForce;
use crate::Real;

/// Restitution and contact time of an underdamped normal contact (overlap-zero criterion).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NormalContact<R> {
    /// Damping rate a = eta_n / (2M).
    pub a: R,
    /// Damped frequency b = sqrt(k_n/M - a^2).
    pub b: R,
    /// Contact duration t_c = pi / b (3.25).
    pub t_c: R,
    /// Normal restitution e = exp(-pi a / b) (3.26).
    pub e: R,
}

/// The contact is critically damped or overdamped: the overlap never returns to zero.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct NotUnderdamped;

impl core::fmt::Display for NotUnderdamped {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(
            f,
            "the normal contact is critically damped or overdamped: the overlap never returns to zero"
        )
    }
}

impl<R: Real> NormalContact<R> {
    /// e and t_c for stiffness `k_n`, dashpot `eta_n` and reduced mass `m_red`.
    ///
    /// ```
    /// use granshear_kernel::collision::normal::NormalContact;
    /// let c = NormalContact::new(3000.0f64, 3.0, 0.5).unwrap();
    /// assert!((c.e - 0.8853567).abs() < 1e-7);
    /// assert!((c.t_c - 0.040589).abs() < 1e-6);
    /// ```
    pub fn new(k_n: R, eta_n: R, m_red: R) -> Result<Self, NotUnderdamped> {
        let a = eta_n / (R::TWO * m_red);
        let b2 = k_n / m_red - a * a;
        if !(b2 > R::ZERO) {
            return Err(NotUnderdamped);
        }
        let b = b2.sqrt();
        Ok(Self {
            a,
            b,
            t_c: R::PI / b,
            e: (-R::PI * a / b).exp(),
        })
    }
}

/// The instant a contact is taken to end (module docs).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum EndOfContact {
    /// When the overlap returns to zero (thesis (3.22); the force may pull before that).
    OverlapZero,
    /// When the spring-dashpot force first vanishes (the force is never attractive).
    ForceZero,
}

impl EndOfContact {
    /// The criterion a DEM normal-force law realises: [`NormalForce::Linear`] keeps the attractive
    /// tail and ends at overlap zero; [`NormalForce::Repulsive`] clamps it and ends at force zero.
    pub fn of(law: NormalForce) -> Self {
        match law {
            NormalForce::Linear => Self::OverlapZero,
            NormalForce::Repulsive => Self::ForceZero,
        }
    }
}

/// Why a restitution could not be computed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum RestitutionError {
    /// A parameter is out of range (named).
    Param(ParamError),
    /// Overlap-zero criterion with a critically or overdamped contact: the overlap never
    /// returns to zero, the discs never separate.
    NeverSeparates,
    /// A target restitution outside what the criterion can give: (0, 1] for the force-zero
    /// criterion and for the overlap-zero one (e -> 0 needs infinite damping).
    TargetOutOfRange,
}

impl From<ParamError> for RestitutionError {
    fn from(e: ParamError) -> Self {
        Self::Param(e)
    }
}

impl core::fmt::Display for RestitutionError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            Self::Param(e) => e.fmt(f),
            Self::NeverSeparates => write!(
                f,
                "the normal contact is critically damped or overdamped, so its overlap never returns to zero: \
                 the discs never separate under the overlap-zero criterion (use the repulsive force law)"
            ),
            Self::TargetOutOfRange => {
                write!(f, "the target restitution e must lie in (0, 1]")
            }
        }
    }
}

/// The normal restitution of a contact under a chosen end criterion, in any damping regime.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NormalRestitution<R> {
    /// The overlap's oscillator (a = eta_n/(2M), w0^2 = k_n/M).
    pub oscillator: Oscillator<R>,
    /// The end criterion.
    pub end: EndOfContact,
    /// How long the force acts: pi/b (overlap zero) or t_F (force zero).
    pub t_c: R,
    /// How long the discs overlap: t_c (overlap zero) or t_F + u(t_F)/(e v_0) (force zero: the
    /// discs coast apart for the rest of the overlap). This is what a DEM run sees as contact.
    pub t_overlap: R,
    /// The normal restitution e = -u'(end)/u'(0).
    pub e: R,
    /// The first zero t_F of the force (before t_c for overlap zero, where the pull begins).
    pub t_force_zero: R,
    /// The restitution at t_F, exp(-a t_F): e for the force-zero criterion.
    pub e_force_zero: R,
}

impl<R: Real> NormalRestitution<R> {
    /// e and the contact times for `k_n` (> 0), `eta_n` (>= 0) and reduced mass `m_red` (> 0).
    ///
    /// ```
    /// use granshear_kernel::collision::normal::{EndOfContact, NormalRestitution};
    /// let lin = NormalRestitution::new(3000.0f64, 3.0, 0.5, EndOfContact::OverlapZero).unwrap();
    /// assert!((lin.e - 0.8853567).abs() < 1e-7);
    /// let rep = NormalRestitution::new(3000.0f64, 3.0, 0.5, EndOfContact::ForceZero).unwrap();
    /// assert!((rep.e - 0.8880194).abs() < 1e-7 && (rep.t_c - 0.0395872).abs() < 1e-7);
    /// // Critically damped: e = exp(-2) under the force-zero criterion.
    /// let eta_c = 2.0 * (3000.0f64 * 0.5).sqrt();
    /// let crit = NormalRestitution::new(3000.0f64, eta_c, 0.5, EndOfContact::ForceZero).unwrap();
    /// assert!((crit.e - (-2.0f64).exp()).abs() < 1e-12);
    /// ```
    pub fn new(k_n: R, eta_n: R, m_red: R, end: EndOfContact) -> Result<Self, RestitutionError> {
        positive("k_n", k_n)?;
        non_negative("eta_n", eta_n)?;
        positive("reduced mass", m_red)?;
        let osc = Oscillator::new(k_n, eta_n, m_red);
        // k_n > 0 so w0 > 0 and the force-zero time exists.
        let t_f = osc.force_zero_time().unwrap_or(R::ZERO);
        let e_f = (-osc.a * t_f).exp();
        let (t_c, e, t_overlap) = match end {
            EndOfContact::OverlapZero => {
                let t = osc.return_time().ok_or(RestitutionError::NeverSeparates)?;
                (t, (-osc.a * t).exp(), t)
            }
            EndOfContact::ForceZero => {
                let (u, _) = osc.state(t_f);
                let coast = if e_f > R::ZERO { u / e_f } else { R::MAX };
                (t_f, e_f, t_f + coast)
            }
        };
        Ok(Self {
            oscillator: osc,
            end,
            t_c,
            t_overlap,
            e,
            t_force_zero: t_f,
            e_force_zero: e_f,
        })
    }

    /// The damping regime.
    pub fn damping(&self) -> Damping {
        self.oscillator.damping
    }
}

/// The dashpot eta_n that gives restitution `e` (in (0, 1]) for stiffness `k_n` and reduced mass
/// `m_red` under the criterion `end`.
///
/// Overlap zero (closed form from (3.26)): with L = -ln e, a = w0 L / sqrt(pi^2 + L^2) and
/// eta_n = 2 M a = 2 sqrt(M k_n) L / sqrt(pi^2 + L^2). Force zero: e = exp(-a t_F) is monotone in
/// zeta = a/w0, solved by bisection to the last bit (e >= e^-2 is underdamped, below overdamped).
///
/// ```
/// use granshear_kernel::collision::normal::{eta_n_for, EndOfContact};
/// // The thesis's stated e = 0.85 needs eta_n = 4.0 with k_n = 3000, not the printed 3.0.
/// let eta = eta_n_for(0.85f64, 3000.0, 0.5, EndOfContact::OverlapZero).unwrap();
/// assert!((eta - 4.00174).abs() < 1e-5);
/// ```
pub fn eta_n_for<R: Real>(
    e: R,
    k_n: R,
    m_red: R,
    end: EndOfContact,
) -> Result<R, RestitutionError> {
    positive("k_n", k_n)?;
    positive("reduced mass", m_red)?;
    if !(e > R::ZERO && e <= R::ONE) {
        return Err(RestitutionError::TargetOutOfRange);
    }
    if e == R::ONE {
        return Ok(R::ZERO);
    }
    let w0 = (k_n / m_red).sqrt();
    let l = -e.ln();
    let zeta = match end {
        EndOfContact::OverlapZero => l / (R::PI * R::PI + l * l).sqrt(),
        EndOfContact::ForceZero => {
            // a t_F(zeta) = l; a t_F rises from 0 (zeta = 0) through 2 (zeta = 1) to infinity.
            let at_f = |z: R| {
                let o = Oscillator::from_rates(z, R::ONE);
                z * o.force_zero_time().unwrap_or(R::ZERO)
            };
            let (mut lo, mut hi) = (R::ZERO, R::ONE);
            while at_f(hi) < l && hi < R::from_f64(1e150) {
                lo = hi;
                hi *= R::from_f64(4.0);
            }
            for _ in 0..200 {
                let mid = (lo + hi) * R::HALF;
                if !(mid > lo && mid < hi) {
                    break;
                }
                if at_f(mid) < l {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            (lo + hi) * R::HALF
        }
    };
    Ok(R::TWO * m_red * zeta * w0)
}

/// The reduced mass m_1 m_2 / (m_1 + m_2) (m/2 for equal discs).
pub fn reduced_mass<R: Real>(m_1: R, m_2: R) -> R {
    m_1 * m_2 / (m_1 + m_2)
}

fn positive<R: Real>(name: &'static str, x: R) -> Result<R, ParamError> {
    if !x.is_finite() {
        Err(ParamError::NotFinite(name))
    } else if x > R::ZERO {
        Ok(x)
    } else {
        Err(ParamError::NotPositive(name))
    }
}

fn non_negative<R: Real>(name: &'static str, x: R) -> Result<R, ParamError> {
    if !x.is_finite() {
        Err(ParamError::NotFinite(name))
    } else if x >= R::ZERO {
        Ok(x)
    } else {
        Err(ParamError::Negative(name))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const K: f64 = 3000.0;
    const M: f64 = 0.5;

    #[test]
    fn overlap_zero_matches_the_thesis_closed_form() {
        let r = NormalRestitution::new(K, 3.0, M, EndOfContact::OverlapZero).unwrap();
        let c = NormalContact::new(K, 3.0, M).unwrap();
        assert!((r.e - c.e).abs() < 1e-15 && (r.t_c - c.t_c).abs() < 1e-15);
        assert_eq!(r.damping(), Damping::Under);
        // The pull starts before the overlap closes.
        assert!(r.t_force_zero < r.t_c && r.e_force_zero > r.e);
    }

    #[test]
    fn strong_damping_never_separates_under_the_overlap_criterion() {
        let eta_c = 2.0 * (K * M).sqrt();
        for eta in [eta_c, 2.0 * eta_c] {
            assert_eq!(
                NormalRestitution::new(K, eta, M, EndOfContact::OverlapZero),
                Err(RestitutionError::NeverSeparates)
            );
            let r = NormalRestitution::new(K, eta, M, EndOfContact::ForceZero).unwrap();
            assert!(r.e > 0.0 && r.e <= (-2.0f64).exp() + 1e-12);
            assert!(r.t_overlap > r.t_c);
        }
    }

    #[test]
    fn inverse_round_trips_in_every_regime() {
        // Bisection to the last bit and a closed form: round trip to 1e-12 relative.
        for e in [0.999, 0.9, 0.85, 0.5, 0.2, 0.1353, 0.05, 1e-3] {
            for end in [EndOfContact::OverlapZero, EndOfContact::ForceZero] {
                let eta = eta_n_for(e, K, M, end).unwrap();
                let r = NormalRestitution::new(K, eta, M, end).unwrap();
                assert!(
                    (r.e - e).abs() < 1e-12 * e.max(1e-3),
                    "{end:?} e={e}: {}",
                    r.e
                );
            }
        }
        assert_eq!(eta_n_for(1.0, K, M, EndOfContact::ForceZero), Ok(0.0));
        assert_eq!(
            eta_n_for(0.0, K, M, EndOfContact::ForceZero),
            Err(RestitutionError::TargetOutOfRange)
        );
        assert_eq!(
            eta_n_for(f64::NAN, K, M, EndOfContact::OverlapZero),
            Err(RestitutionError::TargetOutOfRange)
        );
    }

    #[test]
    fn bad_parameters_are_named() {
        assert_eq!(
            NormalRestitution::new(-1.0, 3.0, M, EndOfContact::ForceZero),
            Err(RestitutionError::Param(ParamError::NotPositive("k_n")))
        );
        assert_eq!(
            NormalRestitution::new(K, f64::INFINITY, M, EndOfContact::ForceZero),
            Err(RestitutionError::Param(ParamError::NotFinite("eta_n")))
        );
    }

    #[test]
    fn undamped_contact_is_elastic_under_both_criteria() {
        for end in [EndOfContact::OverlapZero, EndOfContact::ForceZero] {
            let r = NormalRestitution::new(K, 0.0, M, end).unwrap();
            assert_eq!(r.e, 1.0);
            assert!((r.t_c - core::f64::consts::PI * (M / K).sqrt()).abs() < 1e-15);
        }
    }
}
