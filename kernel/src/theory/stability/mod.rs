//! Linear stability of uniform shear (thesis ch. 7, SPEC 6).
//!
//! - [`operator`]: the base state (7.1) and the 4x4 complex operator L(k) of the linearised
//!   equations of SPEC 4, derived anew (and, for comparison, as printed).
//! - [`dispersion`]: k_x = 0 normal modes over k_y: the most unstable k_y, the growth rate, the
//!   unstable bands.
//! - [`kelvin`]: shearing (Kelvin) modes k = (k_x0, k_y0 - a k_x0 t), integrated in time:
//!   amplification and instantaneous growth; the real form `T^-1 L T` and segment propagators.
//! - [`channel`]: a channel of height Delta admits k_n = 2 n pi / Delta only; the critical height
//!   below which uniform shear is linearly stable.
//!
//! The numerical tools these use live in [`crate::solve`]: the complex 4x4 algebra
//! ([`crate::solve::complex`]), the eigenvalues with their characteristic-polynomial residual
//! ([`crate::solve::eigen`]), the matrix exponential ([`crate::solve::expm`]), the Magnus
//! integrator ([`crate::solve::magnus`]) and Dormand-Prince ([`crate::solve::ode`]).
//!
//! Everything is allocation-free; solvers return a value and a status and never panic on input.

pub mod channel;
pub mod dispersion;
pub mod kelvin;
pub mod operator;

pub use operator::{BaseError, BaseState, Coefficients, Variant};
