//! Kinetic theory of the sheared granular gas (thesis ch. 5-9).
//!
//! - [`coeffs`]: the Jenkins-Richman transport functions g, p, eta, mu, kappa, lambda of table 5.1
//!   with exact nu-derivatives, e_eff (5.35) and the dissipation chi (5.50), as printed or as
//!   derived from the collision integrals ([`coeffs::CoefficientSet`]).
//! - [`radial`]: the radial distribution at contact, Henderson's (5.13) or Torquato's.
//! - [`uniform`]: uniform simple shear (7.1) and the Bagnold relation (9.10)-(9.11), corrected.
//! - [`steady`]: steady plane Couette flow (ch. 6): the ODE (6.16) with derived F and G, solved
//!   by the quadrature (6.17)-(6.20) and by shooting, the mean constraint (6.21), existence.
//! - [`fit`]: least-squares fit of (p, tau), optionally e, to a measured steady profile.
//! - [`walled`]: steady Couette flow closed by Johnson-Jackson walls, where the walls set p and
//!   tau (shooting and Newton).
//! - [`relax`]: the 1D time-dependent hydrodynamics with Johnson-Jackson walls (ch. 8) on a
//!   finite-volume grid, full and simplified models, RK4 and RKC2.
//! - [`stability`]: linear stability of uniform shear (ch. 7): the operator L(k), its
//!   eigenvalues, k_x = 0 dispersion and bands, shearing (Kelvin) modes, finite channels.

pub mod coeffs;
pub mod fit;
pub mod radial;
pub mod relax;
pub mod stability;
pub mod steady;
pub mod uniform;
pub mod walled;
