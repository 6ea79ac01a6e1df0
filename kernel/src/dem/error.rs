//! The errors of setting up and stepping a simulation.

use super::params::ParamError;
use super::storage::CapacityError;

/// A scene that cannot be simulated.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum SetupError {
    /// A contact or scene parameter is out of range.
    Param(ParamError),
    /// A capacity is too small for the scene.
    Capacity(CapacityError),
    /// The box must be at least three cutoffs (sigma + skin) wide in each periodic direction.
    BoxTooSmall,
    /// dt does not resolve the contact: it must be below t_c / 10 (t_c = pi / b, (3.25)).
    StepTooLarge,
    /// The walls (or the Lees-Edwards images) move more than half a diameter per step
    /// (|U| dt > sigma / 2): no contact with them can be resolved.
    WallTooFast,
    /// A checkpoint's clock and buffers do not describe a state of this scene; `what` says
    /// which part is inconsistent.
    BadCheckpoint {
        /// The inconsistent part.
        what: &'static str,
    },
}

impl From<ParamError> for SetupError {
    fn from(e: ParamError) -> Self {
        Self::Param(e)
    }
}

impl From<CapacityError> for SetupError {
    fn from(e: CapacityError) -> Self {
        Self::Capacity(e)
    }
}

impl core::fmt::Display for SetupError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            Self::Param(e) => e.fmt(f),
            Self::Capacity(e) => e.fmt(f),
            Self::BoxTooSmall => write!(
                f,
                "the box must be at least three cutoffs (diameter + skin) wide in every periodic direction"
            ),
            Self::StepTooLarge => write!(
                f,
                "dt does not resolve the contact: it must be below a tenth of the contact time"
            ),
            Self::WallTooFast => write!(
                f,
                "the wall speed moves a wall more than half a diameter per step (|U| dt > sigma / 2)"
            ),
            Self::BadCheckpoint { what } => write!(f, "inconsistent checkpoint: {what}"),
        }
    }
}

/// A step that could not be completed. The state is left as it was at the failure (the step
/// is not half-applied where the failure is detected, at the neighbour-list rebuild).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum StepError {
    /// A capacity overflowed (neighbours per particle).
    Capacity(CapacityError),
    /// A disc's position or velocity became NaN or infinite (its identity).
    NonFinite {
        /// The disc.
        particle: usize,
    },
    /// A disc left the region between the walls (its identity).
    Escaped {
        /// The disc.
        particle: usize,
    },
}

impl From<CapacityError> for StepError {
    fn from(e: CapacityError) -> Self {
        Self::Capacity(e)
    }
}

impl core::fmt::Display for StepError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            Self::Capacity(e) => e.fmt(f),
            Self::NonFinite { particle } => write!(
                f,
                "disc {particle} has a non-finite position or velocity (dt too large for the contact?)"
            ),
            Self::Escaped { particle } => {
                write!(f, "disc {particle} has left the region between the walls")
            }
        }
    }
}

/// An initial state that could not be made.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum InitError {
    /// Random sequential placement gave up: the area fraction is too high to place the discs
    /// without overlap.
    CannotPlace {
        /// Discs placed before giving up.
        placed: usize,
        /// Discs requested.
        requested: usize,
    },
    /// The temperature is negative or not finite.
    BadTemperature,
    /// The temperature is so high that a disc drawn from it moves more than half a diameter
    /// per step (|v| dt > sigma / 2), beyond what the step resolves (and what
    /// [`Sim::resume`](super::Sim::resume) accepts).
    TooHot,
}

impl core::fmt::Display for InitError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            Self::CannotPlace { placed, requested } => write!(
                f,
                "could only place {placed} of {requested} discs without overlap: the area fraction is too high for random placement"
            ),
            Self::BadTemperature => write!(f, "the initial temperature must be finite and >= 0"),
            Self::TooHot => write!(
                f,
                "the initial temperature gives discs that move more than half a diameter per step (|v| dt > sigma / 2): lower it or the time step"
            ),
        }
    }
}
