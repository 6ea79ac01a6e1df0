//! Contact parameters: the raw values a scene gives, and the validated law the hot loop uses.

use crate::Real;

/// What the normal force does when the dashpot would pull the discs together.
///
/// With the linear law (2.5) the force k_n delta - eta_n v_n turns attractive near the end of a
/// contact, while the discs still overlap but separate fast. The linear oscillator that gives
/// the analytic restitution e = exp(-pi a / b) (3.26) includes that pull, so [`Linear`] is the
/// thesis's model and the default. [`Repulsive`] clamps the force at zero (the contact then ends,
/// in effect, when the force vanishes), as many DEM codes do; its restitution is higher.
///
/// [`Linear`]: NormalForce::Linear
/// [`Repulsive`]: NormalForce::Repulsive
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum NormalForce {
    /// F_n = k_n delta - eta_n v_n while delta > 0, attractive or not (thesis (2.5)).
    #[default]
    Linear,
    /// F_n = max(0, k_n delta - eta_n v_n): never attractive.
    Repulsive,
}

/// The contact parameters of a scene (thesis table 4.2 and (3.24), (3.30)).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ContactParams<R> {
    /// Normal spring stiffness k_n (> 0). Thesis: 3000.
    pub k_n: R,
    /// Normal dashpot coefficient eta_n (>= 0), a force per unit relative normal velocity (not
    /// per unit reduced mass). Thesis: 3.
    pub eta_n: R,
    /// Tangential spring stiffness k_t (>= 0). Thesis: k_n / 4.
    pub k_t: R,
    /// Tangential dashpot coefficient eta_t (>= 0). Thesis: eta_n / 2.
    pub eta_t: R,
    /// Coulomb friction coefficient mu (>= 0). Thesis: 0.2.
    pub mu: R,
    /// Disc diameter sigma (> 0). Thesis: 1.
    pub diameter: R,
    /// What happens when the dashpot would pull.
    pub normal_force: NormalForce,
}

impl<R: Real> ContactParams<R> {
    /// The thesis's printed parameters (table 4.2): k_n = 3000, eta_n = 3, k_t = k_n/4,
    /// eta_t = eta_n/2, mu = 0.2, sigma = 1.
    pub fn thesis() -> Self {
        let k_n = R::from_f64(3000.0);
        let eta_n = R::from_f64(3.0);
        Self {
            k_n,
            eta_n,
            k_t: k_n / R::from_f64(4.0),
            eta_t: eta_n / R::TWO,
            mu: R::from_f64(0.2),
            diameter: R::ONE,
            normal_force: NormalForce::Linear,
        }
    }

    /// Checks every parameter and returns the law the hot loop uses.
    pub fn validate(&self) -> Result<ContactLaw<R>, ParamError> {
        positive("k_n", self.k_n)?;
        non_negative("eta_n", self.eta_n)?;
        non_negative("k_t", self.k_t)?;
        non_negative("eta_t", self.eta_t)?;
        non_negative("mu", self.mu)?;
        positive("diameter", self.diameter)?;
        Ok(ContactLaw {
            params: *self,
            force_floor: match self.normal_force {
                NormalForce::Linear => -R::MAX,
                NormalForce::Repulsive => R::ZERO,
            },
        })
    }
}

/// A validated contact law: every parameter finite and in range.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ContactLaw<R> {
    params: ContactParams<R>,
    pub(crate) force_floor: R,
}

impl<R: Real> ContactLaw<R> {
    /// The parameters this law was built from.
    pub fn params(&self) -> &ContactParams<R> {
        &self.params
    }
}

/// A contact parameter out of range.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum ParamError {
    /// The named parameter is NaN or infinite.
    NotFinite(&'static str),
    /// The named parameter must be > 0.
    NotPositive(&'static str),
    /// The named parameter must be >= 0.
    Negative(&'static str),
}

impl core::fmt::Display for ParamError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            Self::NotFinite(name) => write!(f, "{name} must be a finite number"),
            Self::NotPositive(name) => write!(f, "{name} must be greater than zero"),
            Self::Negative(name) => write!(f, "{name} must not be negative"),
        }
    }
}

pub(crate) fn finite<R: Real>(name: &'static str, x: R) -> Result<R, ParamError> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(ParamError::NotFinite(name))
    }
}

pub(crate) fn positive<R: Real>(name: &'static str, x: R) -> Result<R, ParamError> {
    if finite(name, x)? > R::ZERO {
        Ok(x)
    } else {
        Err(ParamError::NotPositive(name))
    }
}

pub(crate) fn non_negative<R: Real>(name: &'static str, x: R) -> Result<R, ParamError> {
    if finite(name, x)? >= R::ZERO {
        Ok(x)
    } else {
        Err(ParamError::Negative(name))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn validation_names_the_bad_parameter() {
        let mut p = ContactParams::<f64>::thesis();
        assert!(p.validate().is_ok());
        p.k_n = -1.0;
        assert_eq!(p.validate(), Err(ParamError::NotPositive("k_n")));
        p.k_n = 1.0;
        p.mu = f64::NAN;
        assert_eq!(p.validate(), Err(ParamError::NotFinite("mu")));
        p.mu = 0.1;
        p.eta_t = -0.5;
        assert_eq!(p.validate(), Err(ParamError::Negative("eta_t")));
    }
}
