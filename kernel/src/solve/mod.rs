//! Small numerical tools: root finding, quadrature, ODE integration.
//!
//! - [`jet`]: forward-mode derivatives (value, first and second derivative).
//! - [`ode`]: adaptive Dormand-Prince 5(4) for fixed-size states `[R; N]`.

pub mod jet;
pub mod ode;
