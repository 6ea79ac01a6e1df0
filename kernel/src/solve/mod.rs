//! The generic numerical tools of the kernel: nothing here knows about granular physics.
//!
//! - [`jet`]: forward-mode derivatives (value, first and second derivative).
//! - [`root`]: Brent's bracketed root finder.
//! - [`quad`]: 8-point Gauss-Legendre panels with a cumulative (spectral) integration matrix.
//! - [`ode`]: adaptive Dormand-Prince 5(4) for fixed-size states `[R; N]`.
//! - [`complex`]: a complex number over [`Real`](crate::Real) and 4x4 complex and real matrix
//!   algebra.
//! - [`eigen`]: the four eigenvalues of a 4x4 complex or real matrix (nalgebra's Schur
//!   decomposition after exact balancing), sorted, with a characteristic-polynomial residual.
//! - [`expm`]: the exponential of a 4x4 complex matrix (scaling and squaring, Pade).
//! - [`magnus`]: the fourth-order Magnus integrator with step doubling for `Phi' = L(t) Phi`.
//!
//! Every tool is allocation-free, takes its storage from the caller (fixed-size arrays) and
//! returns a value with a status or a typed error, never a panic on input.

pub mod complex;
pub mod eigen;
pub mod expm;
pub mod jet;
pub mod magnus;
pub mod ode;
pub mod quad;
pub mod root;
