//! Linear stability of uniform shear (thesis ch. 7, SPEC 6).
//!
//! - [`operator`]: the base state (7.1) and the 4x4 complex operator L(k) of the linearised
//!   equations of SPEC 4, derived anew (and, for comparison, as printed).
//! - [`eigen`]: its four eigenvalues (complex Schur), sorted by real part, with a
//!   characteristic-polynomial residual.
//! - [`dispersion`]: k_x = 0 normal modes over k_y: the most unstable k_y, the growth rate, the
//!   unstable bands.
//! - [`kelvin`]: shearing (Kelvin) modes k = (k_x0, k_y0 - a k_x0 t), integrated in time:
//!   amplification and instantaneous growth.
//! - [`channel`]: a channel of height Delta admits k_n = 2 n pi / Delta only; the critical height
//!   below which uniform shear is linearly stable.
//!
//! Everything is allocation-free; solvers return a value and a status and never panic on input.

pub mod channel;
pub mod complex;
pub mod dispersion;
pub mod eigen;
pub mod kelvin;
pub mod operator;

pub use complex::{Cx, Mat4, Vec4};
pub use eigen::{eigenvalues, EigenError, Spectrum};
pub use operator::{BaseError, BaseState, Coefficients, Variant};
