//! Parameter validation shared by the contact laws and the scene: the typed error naming the
//! parameter out of range, and the checks that produce it.

use crate::Real;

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
