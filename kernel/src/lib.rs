//! # granshear-kernel
//!
//! The embeddable numerical core of granshear: every piece of physics and every solver, in a
//! `no_std`, allocation-free crate that runs the same way (bit for bit) on a desktop and on a
//! Cortex-M. The caller owns all storage; the kernel borrows it and returns typed errors, never
//! panics on input. Features: `serde` (serialisable state, for checkpoints) and `micromath`
//! (adds the scalar type `F32Fast`); neither changes a result of the others.
//!
//! ## Layers
//!
//! The modules stack from the number type up. `scalar`, `rng` and `solve` know nothing of the
//! physics; `theory` uses `solve` and no DEM; `dem` and `collision` are two views of one contact
//! law and use each other (a scene's default contact time comes from [`collision::normal`],
//! and [`collision::experiment`] runs a [`dem::Sim`]).
//!
//! **[`scalar`]: the number type.** Everything is generic over the float trait [`Real`]
//! (`f64` by default, `f32` for small targets), whose transcendental functions all come from the
//! `libm` crate, so a result has the same bits on every platform. The feature `micromath` adds
//! a third type, `F32Fast` (an `f32` through micromath's approximations); it changes nothing
//! else, so features only add.
//!
//! **[`rng`]: random numbers.** A seeded, platform-independent generator for initial states.
//!
//! **[`solve`]: generic numerical tools**, with no physics in them: forward-mode jets, Brent's
//! root finder, Gauss-Legendre panels with a spectral running integral, an adaptive
//! Dormand-Prince 5(4) on `[R; N]`, and the 4x4 linear algebra the stability analysis needs
//! (complex numbers, eigenvalues by nalgebra's Schur decomposition with a residual check, the
//! matrix exponential, a fourth-order Magnus integrator). Each takes fixed-size arrays and
//! returns a value with a status or a typed error.
//!
//! **[`dem`]: the discrete element method** for frictional, inelastic discs (thesis ch. 2):
//! the contact law, the particle storage the caller provides, cell and neighbour lists,
//! boundaries (bumpy walls with their own equation of motion, Lees-Edwards), integrators
//! (Adams-Bashforth-2, velocity Verlet), the step pipeline [`dem::Sim`], and the observables
//! (energies, binned profiles [`dem::observe`] and stresses [`dem::stress`], the golden state
//! hash).
//!
//! **[`collision`]: what the contact law means for one collision** (thesis ch. 3): the normal
//! restitution e and contact time in every damping regime for both end-of-contact criteria
//! (overlap zero, force zero) and eta_n from a target e; the sticking tangential restitution
//! beta_0 with the effective mass M/A, Walton's sliding line and gamma_0; and a two-body
//! collision run through [`dem::Sim`] that measures e, beta, the contact time and slip.
//!
//! **[`theory`]: kinetic theory of the sheared granular gas** (thesis ch. 5-8): Jenkins-Richman
//! transport coefficients ([`theory::coeffs`], with exact nu-derivatives, as printed or
//! corrected), uniform shear and Bagnold ([`theory::uniform`]), steady Couette flow by
//! quadrature and shooting ([`theory::steady`]) and its fit to measured profiles
//! ([`theory::fit`]), Johnson-Jackson walls ([`theory::walled`]), linear stability of uniform
//! shear ([`theory::stability`]: the operator L(k), dispersion, Kelvin modes, channels; built on
//! [`solve`]) and the time-dependent 1D hydrodynamics of ch. 8 ([`theory::relax`]).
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
