//! The particle model as a type: frictional discs that rotate, or smooth discs that do not.
//!
//! The model is a type parameter of the simulation, not a runtime flag: a [`Smooth`] scene
//! compiles to loops that neither store nor compute spin, torque or tangential history (its
//! spin and history buffers have length zero), so it pays nothing for rotation.

/// A particle model (a compile-time choice).
pub trait Model: Copy + Default + core::fmt::Debug + Send + Sync + 'static {
    /// Whether particles rotate and feel the tangential (friction) force.
    const ROTATION: bool;
    /// The model's name in scene files and reports.
    const NAME: &'static str;
}

/// Frictional discs with rotation: normal spring-dashpot, tangential spring with history and
/// Coulomb sliding, torques and spins (thesis sec. 2.2, the main runs).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Frictional;

/// Smooth discs without rotation and without tangential force (the thesis's "rotation removed"
/// runs, sec. 6.2): only the normal spring-dashpot acts.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Smooth;

impl Model for Frictional {
    const ROTATION: bool = true;
    const NAME: &'static str = "frictional";
}

impl Model for Smooth {
    const ROTATION: bool = false;
    const NAME: &'static str = "smooth";
}
