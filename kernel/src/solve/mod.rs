//! Small numerical tools: root finding, quadrature, ODE integration.
//!
//! - [`jet`]: forward-mode derivatives (value, first and second derivative).
//! - [`ode`]: adaptive Dormand-Prince 5(4) for fixed-size states `[R; N]`.
//! - [`quad`]: 8-point Gauss-Legendre panels with a cumulative (spectral) integration matrix.
//! - [`root`]: Brent's bracketed root finder.

pub mod jet;
pub mod ode;
pub mod quad;
pub mod root;
