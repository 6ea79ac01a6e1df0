//! Steady plane Couette flow of the granular gas (thesis ch. 6, SPEC 5).
//!
//! Fields depend on y only, u_y = 0 (6.1). Momentum balance makes P_xy = tau and P_yy = p
//! constant (6.5), so with p(nu) of table 5.1 (written `P(nu)` below to keep it apart from the
//! constant p):
//!
//! ```text
//! theta   = p / P(nu)                                          (6.8, corrected: not p/alpha)
//! du_x/dy = -2 tau / (mu(nu) theta^(1/2)) = -2 tau P(nu)^(1/2) / (mu(nu) p^(1/2))      (6.7)
//! ```
//!
//! and the energy equation 0 = -P_xy du_x/dy - dq_y/dy - chi becomes, after dividing by
//! p^(3/2) (derivation in docs/theory.md), the ODE (6.16) for nu(y):
//!
//! ```text
//! d/dy [F(nu) dnu/dy] = G(nu)
//! F(nu) = P^(-3/2) [kappa P'/P - lambda]                       (6.14, corrected)
//! G(nu) = 2 eps P^(1/2) / mu - chi0 P^(-3/2),   eps = (tau/p)^2              (6.13), (6.15)
//! ```
//!
//! so the density profile depends only on e, eps, the channel height and the mean nu_bar;
//! p then scales theta and, with tau, u_x. G(nu) < 0 (dissipation beats heating) exactly when
//! eps < eps_c(nu) = chi0 mu / (2 P^2), the eps of uniform shear at nu
//! ([`crate::theory::uniform::critical_eps`]).
//!
//! # The solution with one central cluster
//!
//! By symmetry nu'(0) = 0 (6.17); the centre nu0 = nu(0) is a maximum (a dense cold cluster) when
//! G(nu0) < 0. The first integral (6.18) is (1/2) (F nu')^2 = I(nu) = int_nu^nu0 (-F G), and
//! the quadrature (6.20) is y(nu) = int_nu^nu0 F / sqrt(2 I). Near the centre both are computed
//! in the variable s with nu = nu0 - s^2, which removes the inverse-square-root singularity:
//!
//! ```text
//! dI/ds = 2 s (-F G),   dy/ds = 2 s F / sqrt(2 I),   d(int nu dy)/ds = nu dy/ds,   du/ds = u' dy/ds
//! ```
//!
//! and beyond nu0/2 in nu itself (where nu0 - s^2 would lose a dilute nu's digits to
//! cancellation). Gauss-Legendre panels ([`crate::solve::quad`]) are sized to 15% of the
//! distance to the nearest complex singularity (nu = 0, or the pole of g at nu = 1); toward the
//! wall nu shrinks by 15% per panel. The nested running integral I comes from the spectral
//! integration matrix (one evaluation per node). The wall y = Delta/2 is located by Newton's
//! method inside the last panel; output points by Newton on the panel's Legendre interpolant.
//! Invariants of the march: I > 0 at every node (else [`SteadyError::TurningPoint`]), y and nu
//! monotone along it. The independent
//! check ([`Method::Shooting`]) integrates (6.16) as the first-order system
//! (nu, w = F nu')' = (w/F, G) from the centre with the adaptive Dormand-Prince integrator.
//! Either way nu0 is iterated (Brent) until the channel mean equals nu_bar (6.21).
//!
//! # Existence
//!
//! No solution is returned (typed [`SteadyError`]) when: e = 1 (no dissipation, G > 0 for all
//! nu: [`SteadyError::ElasticLimit`]); eps >= eps_c(nu0) for every admissible centre
//! ([`SteadyError::ShearTooStrong`], with the bound); the profile turns (nu' = 0 again) before
//! reaching the wall ([`SteadyError::TurningPoint`]); or the mean cannot be reached below close
//! packing ([`SteadyError::BeyondPacking`]).

use crate::solve::ode::{Dopri5, OdeError, OdeOptions};
use crate::solve::quad::{GaussPanel, Legendre, M};
use crate::solve::root::{brent, RootError};
#[cfg(test)]
use crate::theory::coeffs::CoefficientSet;
use crate::theory::coeffs::{CoeffError, Coefficients, Radial, CLOSE_PACKING};
use crate::Real;
use core::fmt;

/// Width of a quadrature panel in s relative to the distance from its start to the nearest
/// singularity of the integrands in the complex s plane: s = sqrt(nu0) (nu = 0, where F blows
/// up) and s = i sqrt(1 - nu0) (nu = 1, the pole of g). With the singularity 13 half-widths
/// away the degree-7 interpolant behind the running integral errs by ~1e-11 per panel and the
/// 8-point rule by far less; toward the wall this is a 15% shrink of nu per panel.
const PANEL_RATIO: f64 = 0.15;
/// At most this many panels (0.85^400 ~ 1e-28: nu would be far below any physical wall value).
const MAX_PANELS: u32 = 400;
/// Centre values scanned when the direct bracket fails.
const SCAN: u32 = 48;

/// Which solver computes the profile.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Method {
    /// The quadrature (6.17)-(6.20) on Gauss-Legendre panels (default, fast).
    Quadrature,
    /// Shooting: the second-order ODE (6.16) integrated from the centre by Dormand-Prince.
    Shooting,
}

/// Why no steady solution was returned.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum SteadyError<R> {
    /// Invalid restitution or density.
    Coefficients(CoeffError),
    /// The normal stress p must be positive and finite.
    InvalidPressure,
    /// The shear stress tau must be finite and non-zero.
    InvalidShearStress,
    /// The channel height must be positive and finite.
    InvalidHeight,
    /// The mean area fraction must lie in (0, close packing).
    InvalidMeanDensity,
    /// Output slices of different lengths, or a grid point outside the channel.
    InvalidGrid,
    /// Shooting output needs an ascending grid.
    GridNotAscending,
    /// e = 1: no dissipation, G(nu) > 0 everywhere, no steady state (thesis sec. 6.4).
    ElasticLimit,
    /// eps = (tau/p)^2 is at or above eps_c(nu0) for every admissible centre: heating beats
    /// dissipation at the centre, G(nu0) >= 0, no central cluster (thesis sec. 6.4). From
    /// [`Couette::profile`] (one given centre) the bound is eps_c at that centre.
    ShearTooStrong {
        /// The eps asked for.
        eps: R,
        /// The largest eps_c(nu0) over the admissible centres: a necessary bound eps < eps_max.
        eps_max: R,
    },
    /// dnu/dy returns to zero at `nu` (distance `y` from the centre) before the wall: the
    /// first integral I vanishes again, no monotone single-cluster profile fits the channel.
    TurningPoint {
        /// Area fraction where the profile turns.
        nu: R,
        /// Distance from the centre.
        y: R,
    },
    /// Even with nu(0) at close packing the channel mean stays below nu_bar.
    BeyondPacking {
        /// The mean reached with nu(0) at close packing.
        mean_at_packing: R,
    },
    /// The panel limit was exhausted before reaching the wall.
    PanelLimit,
    /// The shooting integration failed.
    Ode(OdeError<R>),
    /// The mean-constraint iteration did not converge.
    NoConvergence {
        /// Best |mean - nu_bar|.
        residual: R,
    },
}

impl<R: Real> fmt::Display for SteadyError<R> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SteadyError::Coefficients(e) => write!(f, "{e}"),
            SteadyError::InvalidPressure => f.write_str("normal stress p must be positive"),
            SteadyError::InvalidShearStress => {
                f.write_str("shear stress tau must be finite and non-zero")
            }
            SteadyError::InvalidHeight => f.write_str("channel height must be positive"),
            SteadyError::InvalidMeanDensity => {
                f.write_str("mean area fraction must lie in (0, 0.9069)")
            }
            SteadyError::InvalidGrid => f.write_str(
                "output grid: slices must have equal lengths and points inside the channel",
            ),
            SteadyError::GridNotAscending => f.write_str("shooting output needs an ascending grid"),
            SteadyError::ElasticLimit => f.write_str(
                "no steady state in the elastic limit e = 1: nothing dissipates the shear heating",
            ),
            SteadyError::ShearTooStrong { eps, eps_max } => write!(
                f,
                "no steady state: eps = (tau/p)^2 = {eps} but a central cluster needs \
                 eps < eps_c(nu0) <= {eps_max}"
            ),
            SteadyError::TurningPoint { nu, y } => write!(
                f,
                "no single-cluster steady state: dnu/dy vanishes again at nu = {nu}, \
                 {y} from the centre, before the wall"
            ),
            SteadyError::BeyondPacking { mean_at_packing } => write!(
                f,
                "no steady state below close packing: nu(0) = 0.9069 gives a mean of only \
                 {mean_at_packing}"
            ),
            SteadyError::PanelLimit => f.write_str("quadrature panel limit reached"),
            SteadyError::Ode(e) => write!(f, "shooting: {e}"),
            SteadyError::NoConvergence { residual } => write!(
                f,
                "mean-constraint iteration did not converge (|mean - nu_bar| = {residual})"
            ),
        }
    }
}

impl<R> From<CoeffError> for SteadyError<R> {
    fn from(e: CoeffError) -> Self {
        SteadyError::Coefficients(e)
    }
}

/// Local functions of the ODE at one nu.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Local<R> {
    /// F(nu) of (6.16).
    pub f: R,
    /// G(nu) of (6.16).
    pub g: R,
    /// du_x/dy (6.7).
    pub dudy: R,
    /// theta = p / P(nu) (6.8).
    pub theta: R,
}

/// The result of one half-channel profile from a given centre value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HalfProfile<R> {
    /// nu(0).
    pub nu0: R,
    /// nu at the walls y = +-Delta/2.
    pub nu_wall: R,
    /// Channel mean of nu (6.21).
    pub mean: R,
    /// u_x at the upper wall (u_x is odd in y).
    pub u_wall: R,
    /// Evaluations of the local functions (quadrature) or right-hand sides (shooting).
    pub evaluations: u32,
}

/// A steady solution meeting the mean constraint, with its status.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SteadySolution<R> {
    /// The half-channel profile of the converged centre value.
    pub profile: HalfProfile<R>,
    /// Mean minus nu_bar at the solution.
    pub mean_residual: R,
    /// Centre values tried by the mean-constraint iteration.
    pub iterations: u32,
    /// Total evaluations over all tries.
    pub evaluations: u32,
    /// Solver used.
    pub method: Method,
}

/// The steady Couette problem for given restitution, stresses and channel height.
#[derive(Clone, Copy, Debug)]
pub struct Couette<R> {
    c: Coefficients<R>,
    p: R,
    tau: R,
    eps: R,
    /// -2 tau / sqrt(p).
    dudy_c: R,
    half: R,
    quad: GaussPanel<R>,
    ode_tol: R,
}

/// Per-panel data handed to a visitor of the quadrature march.
struct Panel<R> {
    var: Var,
    a: R,
    b: R,
    y_a: R,
    u_a: R,
    y_b: R,
    dyds: [R; M],
    duds: [R; M],
}

/// The integration variable of a panel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Var {
    /// s with nu = nu0 - s^2 (near the centre: removes the 1/sqrt singularity of (6.20)).
    S,
    /// nu itself, marching downwards (toward the wall: keeps full relative precision).
    Nu,
}

impl Var {
    /// (nu, -dnu/dx) at x.
    #[inline]
    fn map<R: Real>(self, nu0: R, x: R) -> (R, R) {
        match self {
            Var::S => (nu0 - x * x, R::TWO * x),
            Var::Nu => (x, -R::ONE),
        }
    }
}

/// dy/dx and du/dx at the nodes of a panel, and the running sums at its end.
type PanelOut<R> = ([R; M], [R; M], Acc<R>);

#[derive(Clone, Copy)]
struct Acc<R> {
    i: R,
    y: R,
    m: R,
    u: R,
}

impl<R: Real> Couette<R> {
    /// The problem with normal stress `p > 0`, shear stress `tau != 0` (negative when the upper
    /// wall moves in +x) and channel height `height` (walls at +-height/2).
    pub fn new(c: Coefficients<R>, p: R, tau: R, height: R) -> Result<Self, SteadyError<R>> {
        if !(p.is_finite() && p > R::ZERO) {
            return Err(SteadyError::InvalidPressure);
        }
        if !(tau.is_finite() && tau != R::ZERO) {
            return Err(SteadyError::InvalidShearStress);
        }
        if !(height.is_finite() && height > R::ZERO) {
            return Err(SteadyError::InvalidHeight);
        }
        Ok(Couette {
            c,
            p,
            tau,
            eps: (tau / p).sq(),
            dudy_c: -R::TWO * tau / p.sqrt(),
            half: height * R::HALF,
            quad: GaussPanel::new(),
            ode_tol: R::from_f64(1e-12),
        })
    }

    /// Relative tolerance of the shooting integrator (default 1e-12).
    pub fn with_ode_tolerance(mut self, rtol: R) -> Self {
        self.ode_tol = rtol;
        self
    }

    /// eps = (tau/p)^2 (6.13).
    pub fn eps(&self) -> R {
        self.eps
    }

    /// The coefficients in use.
    pub fn coefficients(&self) -> &Coefficients<R> {
        &self.c
    }

    /// Half the channel height.
    pub fn half_height(&self) -> R {
        self.half
    }

    /// Normal stress p.
    pub fn p(&self) -> R {
        self.p
    }

    /// Shear stress tau.
    pub fn tau(&self) -> R {
        self.tau
    }

    /// F, G, du/dy and theta at `nu` (see the module doc for the formulas).
    #[inline]
    pub fn local(&self, nu: R) -> Local<R> {
        let t = self.c.values(nu);
        let pn = t.p;
        let sp = pn.sqrt();
        let p32 = pn * sp;
        Local {
            f: (t.kappa * t.dp / pn - t.lambda) / p32,
            g: R::TWO * self.eps * sp / t.mu - t.chi0 / p32,
            dudy: self.dudy_c * sp / t.mu,
            theta: self.p / pn,
        }
    }

    /// eps_c(nu) = chi0 mu / (2 P^2): G(nu) < 0 iff eps < eps_c(nu).
    pub fn critical_eps(&self, nu: R) -> R {
        crate::theory::uniform::critical_eps(&self.c, nu)
    }
}

mod existence;
mod march;
mod solve;
#[cfg(test)]
mod tests;

pub use existence::{existence_band, ExistenceBand};
