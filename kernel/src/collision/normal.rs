//! The normal restitution of the linear spring-dashpot (thesis sec. 3.2, (3.13)-(3.26)).
//!
//! The overlap u of a head-on collision obeys M u'' + eta_n u' + k_n u = 0 with the reduced mass
//! M = m_1 m_2 / (m_1 + m_2) (m/2 for two discs, ~m against a heavy wall). With a = eta_n/(2M)
//! and omega_0^2 = k_n/M, the underdamped case (a < omega_0) has b = sqrt(omega_0^2 - a^2), the
//! overlap returns to zero at t_c = pi/b (3.25) and e = exp(-pi a/b) (3.26).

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
