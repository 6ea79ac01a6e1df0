//! Kinetic theory of the sheared granular gas (thesis ch. 5-9).
//!
//! - [`coeffs`]: the Jenkins-Richman transport functions g, p, eta, mu, kappa, lambda of table 5.1
//!   with exact nu-derivatives, e_eff (5.35) and the dissipation chi (5.50).
//! - [`uniform`]: uniform simple shear (7.1) and the Bagnold relation (9.10)-(9.11), corrected.
//! - [`stability`]: linear stability of uniform shear (ch. 7): the operator L(k), its
//!   eigenvalues, k_x = 0 dispersion and bands, shearing (Kelvin) modes, finite channels.

pub mod coeffs;
pub mod stability;
pub mod steady;
pub mod uniform;
