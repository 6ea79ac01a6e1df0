//! Restitution coefficients from the contact law (thesis ch. 3): what k_n, eta_n, k_t, eta_t and
//! mu mean for one collision, in closed form, and measured by running the real DEM.
//!
//! - [`oscillator`]: the damped linear oscillator (3.15)-(3.21) in closed form, accurate in all
//!   three damping regimes, with its force-zero and position-zero times.
//! - [`normal`]: the normal restitution e and contact time t_c for both end-of-contact criteria
//!   (overlap zero, force zero), and the inverse: eta_n from a target e.
//! - [`tangential`]: the sticking restitution beta_0 with the effective mass M/A,
//!   A = 1 + m sigma^2/(4I), Walton's sliding branch and the crossover gamma_0.
//! - [`converged`]: the converged (dt -> 0) two-body collision of the contact law itself, with
//!   its stick/slip switches and the normal force's zero located in time.
//! - [`experiment`]: a two-body collision run through [`Sim`](crate::dem::Sim), the same
//!   pipeline as the shear cell, returning the measured e, beta, contact duration and slip.
//!
//! Conventions follow [`dem::contact`](crate::dem::contact): n points from disc j to disc i,
//! t = (-n_y, n_x), and the contact-point relative velocity is G = (v_i - v_j) +
//! (sigma/2)(w_i + w_j) x n, so G_n = dv.n (< 0 approaching) and G_t = dv.t - (sigma/2)(w_i + w_j).
//! e = -G'_n/G_n (3.7), beta = -G'_t/G_t (3.8), cot(gamma) = |G_n|/|G_t| (3.11).

pub mod converged;
pub mod experiment;
pub mod normal;
pub mod oscillator;
pub mod tangential;

pub use normal::{EndOfContact, NormalRestitution, RestitutionError};
pub use tangential::TangentialRestitution;
