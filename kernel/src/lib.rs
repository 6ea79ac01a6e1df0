//! # granshear-kernel
//!
//! The embeddable numerical core of granshear: every piece of physics and every solver, in a
//! `no_std`, allocation-free crate that runs the same way (bit for bit) on a desktop and on a
//! Cortex-M. The caller owns all storage; the kernel borrows it and returns typed errors, never
//! panics on input.
//!
//! ## Layers
//!
//! - [`scalar`]: the float trait [`Real`] (f64 by default, f32 for small targets) and its math
//!   backend (libm, or micromath for f32).
//! - [`rng`]: a seeded, platform-independent random generator for initial states.
//! - [`dem`]: the discrete element method for frictional, inelastic discs: the contact law
//!   (thesis ch. 2), the particle storage, cell and neighbour lists, boundaries (bumpy walls with
//!   their own equation of motion, Lees-Edwards), integrators (Adams-Bashforth-2, velocity
//!   Verlet) and observables.
//! - [`collision`]: what the contact law means for one collision (thesis ch. 3): the normal
//!   restitution e and contact time in every damping regime for both end-of-contact criteria
//!   (overlap zero, force zero) and eta_n from a target e; the sticking tangential restitution
//!   beta_0 with the effective mass M/A, Walton's sliding line and gamma_0; and a two-body
//!   collision run through [`dem::Sim`] that measures e, beta, the contact time and slip.
//! - [`theory`]: kinetic theory of the sheared granular gas (thesis ch. 5-7): Jenkins-Richman
//!   transport coefficients, uniform shear, steady Couette flow, linear stability
//!   ([`theory::coeffs`] with exact nu-derivatives, as printed or corrected, [`theory::uniform`]
//!   and Bagnold, [`theory::steady`] by quadrature and shooting, [`theory::fit`] to measured
//!   profiles, [`theory::walled`] with Johnson-Jackson walls), and the time-dependent 1D
//!   hydrodynamics of ch. 8 ([`theory::relax`]).
//! - [`solve`]: small numerical tools the theory needs: forward-mode jets, an adaptive
//!   Dormand-Prince 5(4) on `[R; N]`, Gauss-Legendre panels with a spectral running integral,
//!   Brent's root finder.
//!
//! ## Units and conventions
//!
//! Dimensionless throughout (SPEC "Units"): particle diameter sigma = 1, particle mass m = 1, the
//! speed of each wall U/2 = 1, time unit 2 sigma / U. Discs have I = m sigma^2 / 8.
//! The shear direction is x (periodic), the gradient direction y; the walls sit at
//! y = -Delta/2 (moving at -U/2) and y = +Delta/2 (moving at +U/2).
//! The granular temperature is theta = `<|c - u|^2>`, the mean squared 2D velocity fluctuation
//! (twice the per-degree-of-freedom temperature), so that P_yy = p(nu) theta and, dilute,
//! p = nu theta / 2. The rotational temperature is theta_rot = (I/m) `<(omega - <omega>)^2>`,
//! the rotational analogue with the same energy scale (E_rot per particle = m theta_rot / 2).
//! Profiles are binned in y into slabs; slab k spans [y_lo + k h, y_lo + (k+1) h).
//! Stresses are pressure tensors P_ab, positive in compression, P_xy the flux of x momentum in
//! y (simple shear with du_x/dy > 0 has P_xy < 0); the DEM measures them in units of m / t^2
//! (force per length), the kinetic theory per particle density rho_p = m / (pi sigma^2 / 4), so
//! that a DEM stress divided by rho_p = 4/pi is the theory's ([`dem::stress`]).
#![no_std]
#![deny(unsafe_code)]
#![warn(missing_docs)]
// `!(a < b)` is the kernel's idiom for a check that NaN must fail; it is not `a >= b`.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod collision;
pub mod dem;
pub mod rng;
pub mod scalar;
pub mod solve;
pub mod theory;

#[cfg(feature = "micromath")]
pub use scalar::F32Fast;
pub use scalar::Real;
