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

    /// Integrates one panel in the variable `var` from `a` to `b` (for [`Var::Nu`] `b < a`).
    fn panel_nodes(
        &self,
        nu0: R,
        var: Var,
        a: R,
        b: R,
        acc: Acc<R>,
    ) -> Result<PanelOut<R>, SteadyError<R>> {
        let x = self.quad.nodes(a, b);
        let mut di = [R::ZERO; M];
        let mut loc = [Local {
            f: R::ZERO,
            g: R::ZERO,
            dudy: R::ZERO,
            theta: R::ZERO,
        }; M];
        let mut nus = [R::ZERO; M];
        let mut jac = [R::ZERO; M];
        for k in 0..M {
            // nu(x) and -dnu/dx.
            (nus[k], jac[k]) = var.map(nu0, x[k]);
            loc[k] = self.local(nus[k]);
            di[k] = -jac[k] * loc[k].f * loc[k].g;
        }
        let run = self.quad.running(a, b, &di);
        let mut dyds = [R::ZERO; M];
        let mut dmds = [R::ZERO; M];
        let mut duds = [R::ZERO; M];
        for k in 0..M {
            let i = acc.i + run[k];
            if i.partial_cmp(&R::ZERO) != Some(core::cmp::Ordering::Greater) {
                return Err(SteadyError::TurningPoint {
                    nu: nus[k],
                    y: acc.y,
                });
            }
            dyds[k] = jac[k] * loc[k].f / (R::TWO * i).sqrt();
            dmds[k] = nus[k] * dyds[k];
            duds[k] = loc[k].dudy * dyds[k];
        }
        let end = Acc {
            i: acc.i + self.quad.integral(a, b, &di),
            y: acc.y + self.quad.integral(a, b, &dyds),
            m: acc.m + self.quad.integral(a, b, &dmds),
            u: acc.u + self.quad.integral(a, b, &duds),
        };
        if !(end.i > R::ZERO && end.y.is_finite()) {
            return Err(SteadyError::TurningPoint {
                nu: var.map(nu0, b).0,
                y: acc.y,
            });
        }
        Ok((dyds, duds, end))
    }

    fn check_centre(&self, nu0: R) -> Result<(), SteadyError<R>> {
        if !(nu0.is_finite() && nu0 > R::ZERO && nu0 <= self.c.max_density()) {
            return Err(SteadyError::Coefficients(CoeffError::DensityOutOfRange));
        }
        if self.c.e() >= R::ONE {
            return Err(SteadyError::ElasticLimit);
        }
        if self.local(nu0).g >= R::ZERO {
            return Err(SteadyError::ShearTooStrong {
                eps: self.eps,
                eps_max: self.critical_eps(nu0),
            });
        }
        Ok(())
    }

    /// Marches the quadrature from the centre to the wall, calling `visit` on every panel.
    fn march<V: FnMut(&Panel<R>)>(
        &self,
        nu0: R,
        visit: &mut V,
    ) -> Result<HalfProfile<R>, SteadyError<R>> {
        self.check_centre(nu0)?;
        let ratio = R::from_f64(PANEL_RATIO);
        let mut acc = Acc {
            i: R::ZERO,
            y: R::ZERO,
            m: R::ZERO,
            u: R::ZERO,
        };
        let mut var = Var::S;
        let mut a = R::ZERO;
        let mut evals = 0u32;
        for _ in 0..MAX_PANELS {
            let b = match var {
                Var::S => {
                    let dist = (nu0.sqrt() - a).min((a * a + R::ONE - nu0).sqrt());
                    a + ratio * dist
                }
                Var::Nu => a - ratio * a.min(R::ONE - a),
            };
            let (dyds, duds, end) = self.panel_nodes(nu0, var, a, b, acc)?;
            evals += M as u32;
            if end.y >= self.half {
                let (xw, dyds_w, duds_w, end_w, ev) =
                    self.locate_wall(nu0, var, a, b, acc, end.y)?;
                evals += ev;
                visit(&Panel {
                    var,
                    a,
                    b: xw,
                    y_a: acc.y,
                    u_a: acc.u,
                    y_b: end_w.y,
                    dyds: dyds_w,
                    duds: duds_w,
                });
                return Ok(HalfProfile {
                    nu0,
                    nu_wall: var.map(nu0, xw).0,
                    mean: end_w.m / end_w.y,
                    u_wall: end_w.u,
                    evaluations: evals,
                });
            }
            visit(&Panel {
                var,
                a,
                b,
                y_a: acc.y,
                u_a: acc.u,
                y_b: end.y,
                dyds,
                duds,
            });
            acc = end;
            a = b;
            // Beyond nu0/2, march in nu itself: nu = nu0 - s^2 would lose the relative precision
            // of a dilute nu to cancellation (nu0/nu digits).
            if var == Var::S && a * a >= nu0 * R::HALF {
                var = Var::Nu;
                a = nu0 - a * a;
            }
        }
        Err(SteadyError::PanelLimit)
    }

    /// Newton (safeguarded by bisection) for the s where y(s) = Delta/2 in the panel [a, b],
    /// each iterate integrating the partial panel [a, s] afresh.
    #[allow(clippy::type_complexity)]
    fn locate_wall(
        &self,
        nu0: R,
        var: Var,
        a: R,
        b: R,
        acc: Acc<R>,
        y_b: R,
    ) -> Result<(R, [R; M], [R; M], Acc<R>, u32), SteadyError<R>> {
        // Work in t in [0, 1] along the panel, x = a + t (b - a), so both directions look alike.
        let (mut lo, mut hi) = (R::ZERO, R::ONE);
        let mut t = (self.half - acc.y) / (y_b - acc.y);
        let tol = R::from_f64(1e-14) * self.half;
        let mut evals = 0u32;
        let mut best = None;
        for _ in 0..60 {
            let s = a + t * (b - a);
            let (dyds, duds, end) = self.panel_nodes(nu0, var, a, s, acc)?;
            let (nu, jac) = var.map(nu0, s);
            let loc = self.local(nu);
            evals += M as u32 + 1;
            let r = end.y - self.half;
            best = Some((s, dyds, duds, end));
            if r.abs() <= tol {
                break;
            }
            if r > R::ZERO {
                hi = t;
            } else {
                lo = t;
            }
            let slope = jac * loc.f / (R::TWO * end.i).sqrt() * (b - a);
            let newton = t - r / slope;
            t = if newton > lo && newton < hi && slope.is_finite() {
                newton
            } else {
                (lo + hi) * R::HALF
            };
            if hi - lo <= R::EPSILON {
                break;
            }
        }
        match best {
            Some((s, dyds, duds, end)) => Ok((s, dyds, duds, end, evals)),
            None => Err(SteadyError::PanelLimit),
        }
    }

    /// The half-channel profile from centre value `nu0` by the chosen method.
    pub fn profile(&self, nu0: R, method: Method) -> Result<HalfProfile<R>, SteadyError<R>> {
        match method {
            Method::Quadrature => self.march(nu0, &mut |_| {}),
            Method::Shooting => self.shoot(nu0, &[], &mut [], &mut [], &mut []),
        }
    }

    /// Shooting: (nu, F nu', u_x, int nu dy)' = (w/F, G, u', nu) from (nu0, 0, 0, 0) at y = 0;
    /// fills the grid points (ascending) on the way when the slices are non-empty.
    fn shoot(
        &self,
        nu0: R,
        y: &[R],
        nu: &mut [R],
        theta: &mut [R],
        ux: &mut [R],
    ) -> Result<HalfProfile<R>, SteadyError<R>> {
        self.check_centre(nu0)?;
        let mut rhs = |_t: R, s: &[R; 4]| {
            let l = self.local(s[0]);
            [s[1] / l.f, l.g, l.dudy, s[0]]
        };
        let mut opts = OdeOptions::new(self.ode_tol, self.ode_tol * R::from_f64(1e-3));
        opts.h_max = self.half * R::from_f64(0.05);
        let mut st = Dopri5::new(R::ZERO, [nu0, R::ZERO, R::ZERO, R::ZERO], opts)
            .map_err(SteadyError::Ode)?;
        // Grid points by increasing |y|: the y >= 0 ones forwards, then the y < 0 ones backwards.
        let n = y.len();
        let first_pos = y.iter().position(|v| *v >= R::ZERO).unwrap_or(n);
        // Merge the two monotone sequences of |y|.
        let mut pos = first_pos;
        let mut neg = first_pos;
        let mut next = || -> Option<usize> {
            let take_pos = match (y.get(pos), neg.checked_sub(1).and_then(|i| y.get(i))) {
                (Some(a), Some(b)) => *a <= -*b,
                (Some(_), None) => true,
                _ => false,
            };
            if take_pos {
                pos += 1;
                Some(pos - 1)
            } else if neg > 0 {
                neg -= 1;
                Some(neg)
            } else {
                None
            }
        };
        while let Some(k) = next() {
            let Some(&yk) = y.get(k) else { break };
            let ay = yk.abs();
            st.advance_to(&mut rhs, ay).map_err(SteadyError::Ode)?;
            let s = st.y();
            if s[1] > R::ZERO {
                return Err(SteadyError::TurningPoint { nu: s[0], y: ay });
            }
            let sign = if yk < R::ZERO { -R::ONE } else { R::ONE };
            if let (Some(nk), Some(tk), Some(uk)) = (nu.get_mut(k), theta.get_mut(k), ux.get_mut(k))
            {
                *nk = s[0];
                *tk = self.p / self.c.p(s[0]).v;
                *uk = sign * s[2];
            }
        }
        let r = st
            .advance_to(&mut rhs, self.half)
            .map_err(SteadyError::Ode)?;
        let s = *st.y();
        if s[1] > R::ZERO {
            return Err(SteadyError::TurningPoint {
                nu: s[0],
                y: self.half,
            });
        }
        Ok(HalfProfile {
            nu0,
            nu_wall: s[0],
            mean: s[3] / self.half,
            u_wall: s[2],
            evaluations: r.evaluations,
        })
    }

    /// Iterates nu(0) until the channel mean equals `nu_bar` to `tol` (6.21).
    ///
    /// The thesis's fit with rotation (sec. 6.2): e_eff = 0.798, p = 0.10, tau = -0.0017,
    /// nu_bar = 0.12, Delta = 180:
    ///
    /// ```
    /// use granshear_kernel::theory::coeffs::{CoefficientSet, Coefficients};
    /// use granshear_kernel::theory::steady::{Couette, Method};
    /// let c = Coefficients::with_rotation(0.85f64, 0.2, CoefficientSet::Printed).unwrap();
    /// let prob = Couette::new(c, 0.10, -0.0017, 180.0).unwrap();
    /// let sol = prob.solve(0.12, Method::Quadrature, 1e-12).unwrap();
    /// assert!((sol.profile.nu0 - 0.871939).abs() < 1e-6);
    /// assert!((sol.profile.nu_wall - 0.010909).abs() < 1e-6);
    /// assert!(sol.mean_residual.abs() < 1e-12);
    /// let y = [-90.0, 0.0, 45.0, 90.0];
    /// let (mut nu, mut theta, mut ux) = ([0.0; 4], [0.0; 4], [0.0; 4]);
    /// prob.fill(&sol, &y, &mut nu, &mut theta, &mut ux).unwrap();
    /// assert!((ux[3] - 0.486800).abs() < 1e-6 && ux[0] == -ux[3]);
    /// assert!((theta[1] - 3.8147e-3).abs() < 1e-7); // p / p(nu0): cold at the centre
    /// ```
    pub fn solve(
        &self,
        nu_bar: R,
        method: Method,
        tol: R,
    ) -> Result<SteadySolution<R>, SteadyError<R>> {
        if !(nu_bar.is_finite() && nu_bar > R::ZERO && nu_bar < self.c.max_density()) {
            return Err(SteadyError::InvalidMeanDensity);
        }
        if self.c.e() >= R::ONE {
            return Err(SteadyError::ElasticLimit);
        }
        // The densest admissible centre: close packing, or just below the pole of a radial
        // distribution that diverges there.
        let cp = match self.c.radial() {
            Radial::Henderson => R::from_f64(CLOSE_PACKING),
            Radial::Torquato => self.c.max_density() * (R::ONE - R::from_f64(1e-9)),
        };
        let mut evaluations = 0u32;
        let mut iterations = 0u32;
        let mut mean_of = |nu0: R| -> Result<R, SteadyError<R>> {
            let h = self.profile(nu0, method)?;
            evaluations += h.evaluations;
            iterations += 1;
            Ok(h.mean - nu_bar)
        };
        // The mean is below nu0, so nu0 > nu_bar. Try the full bracket first.
        let lo = nu_bar;
        let hi = cp;
        let direct = match (mean_of(lo), mean_of(hi)) {
            (Ok(fl), Ok(fh)) if fl < R::ZERO && fh >= R::ZERO => Some((lo, hi, fl, fh)),
            (Ok(_), Ok(fh)) if fh < R::ZERO => {
                return Err(SteadyError::BeyondPacking {
                    mean_at_packing: fh + nu_bar,
                })
            }
            _ => None,
        };
        let bracket = match direct {
            Some(b) => b,
            None => self.scan_bracket(&mut mean_of, lo, hi)?,
        };
        let root = brent(&mut mean_of, bracket.0, bracket.1, R::ZERO, tol, 100);
        let root = match root {
            Ok(r) => r,
            Err(RootError::Function(e)) => return Err(e),
            Err(RootError::MaxIterations { residual, .. }) => {
                return Err(SteadyError::NoConvergence {
                    residual: residual.abs(),
                })
            }
            Err(_) => return Err(SteadyError::NoConvergence { residual: R::MAX }),
        };
        let profile = self.profile(root.x, method)?;
        evaluations += profile.evaluations;
        Ok(SteadySolution {
            profile,
            mean_residual: profile.mean - nu_bar,
            iterations: iterations + 1,
            evaluations,
            method,
        })
    }

    /// Scans centre values for a sign change of mean - nu_bar between admissible neighbours;
    /// reports why none exists otherwise.
    fn scan_bracket<F>(&self, mean_of: &mut F, lo: R, hi: R) -> Result<(R, R, R, R), SteadyError<R>>
    where
        F: FnMut(R) -> Result<R, SteadyError<R>>,
    {
        let mut prev: Option<(R, R)> = None;
        let mut eps_max = R::ZERO;
        let mut last_err = None;
        let mut best_high = None;
        for k in 0..=SCAN {
            let nu0 = lo + (hi - lo) * R::from_u32(k) / R::from_u32(SCAN);
            eps_max = eps_max.max(self.critical_eps(nu0));
            match mean_of(nu0) {
                Ok(f) => {
                    if let Some((x0, f0)) = prev {
                        if f0 < R::ZERO && f >= R::ZERO {
                            return Ok((x0, nu0, f0, f));
                        }
                    }
                    best_high = Some(f);
                    prev = Some((nu0, f));
                }
                Err(e) => {
                    last_err = Some(e);
                    prev = None;
                }
            }
        }
        match (best_high, last_err) {
            (Some(f), None) if f < R::ZERO => Err(SteadyError::BeyondPacking {
                mean_at_packing: f + lo,
            }),
            (_, Some(SteadyError::ShearTooStrong { eps, .. })) if best_high.is_none() => {
                Err(SteadyError::ShearTooStrong { eps, eps_max })
            }
            (_, Some(e)) => Err(e),
            _ => Err(SteadyError::NoConvergence { residual: R::MAX }),
        }
    }

    /// Writes nu, theta and u_x of the solution at the caller's points `y` (each in
    /// [-Delta/2, Delta/2]; any order for the quadrature, ascending for shooting).
    pub fn fill(
        &self,
        sol: &SteadySolution<R>,
        y: &[R],
        nu: &mut [R],
        theta: &mut [R],
        ux: &mut [R],
    ) -> Result<(), SteadyError<R>> {
        let n = y.len();
        if nu.len() != n || theta.len() != n || ux.len() != n {
            return Err(SteadyError::InvalidGrid);
        }
        let slack = self.half * R::from_f64(1e-12);
        if !y.iter().all(|v| v.abs() <= self.half + slack) {
            return Err(SteadyError::InvalidGrid);
        }
        let nu0 = sol.profile.nu0;
        match sol.method {
            Method::Shooting => {
                if !y.windows(2).all(|w| w[0] < w[1]) {
                    return Err(SteadyError::GridNotAscending);
                }
                self.shoot(nu0, y, nu, theta, ux).map(|_| ())
            }
            Method::Quadrature => {
                let q = &self.quad;
                let mut visit = |pn: &Panel<R>| {
                    let dy = q.legendre(&pn.dyds);
                    let du = q.legendre(&pn.duds);
                    let hw = (pn.b - pn.a) * R::HALF;
                    let is_last = pn.y_b >= self.half * (R::ONE - R::from_f64(1e-13));
                    let outs = nu.iter_mut().zip(theta.iter_mut()).zip(ux.iter_mut());
                    for (yk, ((nk, tk), uk)) in y.iter().zip(outs) {
                        let ay = yk.abs().min(pn.y_b);
                        if !(ay >= pn.y_a && (ay < pn.y_b || (is_last && ay <= pn.y_b))) {
                            continue;
                        }
                        let z = self.invert_panel(pn, &dy, ay);
                        let u = pn.u_a + du.value_and_integral(z).1 * hw;
                        let v = pn.var.map(nu0, pn.a + (z + R::ONE) * hw).0;
                        *nk = v;
                        *tk = self.p / self.c.p(v).v;
                        *uk = if *yk < R::ZERO { -u } else { u };
                    }
                };
                self.march(nu0, &mut visit).map(|_| ())
            }
        }
    }

    /// Solves y_a + int_a^x interp(dy/dx) = target for x in the panel (Newton + bisection on
    /// the unit variable z in [-1, 1], x = a + (z + 1)(b - a)/2); returns z.
    fn invert_panel(&self, pn: &Panel<R>, dy: &Legendre<R>, target: R) -> R {
        if target <= pn.y_a {
            return -R::ONE;
        }
        let hw = (pn.b - pn.a) * R::HALF;
        let (mut lo, mut hi) = (-R::ONE, R::ONE);
        let mut z = R::TWO * (target - pn.y_a) / (pn.y_b - pn.y_a) - R::ONE;
        let r_tol = R::from_f64(4.0) * R::EPSILON * target.abs().max(pn.y_b.abs());
        for _ in 0..50 {
            let (v, i) = dy.value_and_integral(z);
            let r = pn.y_a + i * hw - target;
            if r.abs() <= r_tol {
                return z;
            }
            if r > R::ZERO {
                hi = z;
            } else {
                lo = z;
            }
            let d = v * hw;
            let newton = z - r / d;
            let next = if newton > lo && newton < hi && d > R::ZERO {
                newton
            } else {
                (lo + hi) * R::HALF
            };
            if (next - z).abs() <= R::from_f64(4.0) * R::EPSILON {
                return next;
            }
            z = next;
        }
        z
    }
}

/// The range of eps = (tau/p)^2 with a steady single-cluster solution of mean `nu_bar` in a
/// channel of height `height`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ExistenceBand<R> {
    /// Smallest eps with a solution (the scan's lower end if solutions exist all the way down).
    pub eps_min: R,
    /// Largest eps with a solution.
    pub eps_max: R,
    /// `true` if the scan saw a gap (non-existence between two existing eps): the band is then
    /// only the outer envelope.
    pub gap: bool,
    /// Steady solves used.
    pub solves: u32,
}

/// Does a solution exist at eps? Existence failures are `Ok(false)`, other errors propagate.
fn exists<R: Real>(
    c: Coefficients<R>,
    nu_bar: R,
    height: R,
    eps: R,
) -> Result<bool, SteadyError<R>> {
    let prob = Couette::new(c, R::ONE, -eps.sqrt(), height)?;
    match prob.solve(nu_bar, Method::Quadrature, R::from_f64(1e-10)) {
        Ok(_) => Ok(true),
        Err(SteadyError::ShearTooStrong { .. })
        | Err(SteadyError::TurningPoint { .. })
        | Err(SteadyError::BeyondPacking { .. })
        | Err(SteadyError::NoConvergence { .. })
        | Err(SteadyError::PanelLimit) => Ok(false),
        Err(e) => Err(e),
    }
}

/// Maps where a steady solution exists in eps for one (e, nu_bar, height): a scan over the
/// caller's ascending `scan` points, then bisection (geometric) of both edges to relative `rtol`.
/// Returns `Ok(None)` when no scanned eps has a solution. A band narrower than the scan spacing
/// can be missed: give a dense scan where the edges are expected (near min eps_c). Only eps
/// matters for the density profile (module doc), so p = 1 is used internally.
pub fn existence_band<R: Real>(
    c: Coefficients<R>,
    nu_bar: R,
    height: R,
    scan: &[R],
    rtol: R,
) -> Result<Option<ExistenceBand<R>>, SteadyError<R>> {
    if c.e() >= R::ONE {
        return Err(SteadyError::ElasticLimit);
    }
    let ascending = scan.windows(2).all(|w| w[0] < w[1]);
    if !(ascending && scan.iter().all(|e| *e > R::ZERO) && rtol > R::ZERO) {
        return Err(SteadyError::InvalidShearStress);
    }
    let mut solves = 0u32;
    let mut first = None;
    let mut last = None;
    let mut gap = false;
    for (k, eps) in scan.iter().enumerate() {
        solves += 1;
        if exists(c, nu_bar, height, *eps)? {
            if let Some(l) = last {
                if l + 1 != k {
                    gap = true;
                }
            }
            first = first.or(Some(k));
            last = Some(k);
        }
    }
    let (Some(kf), Some(kl)) = (first, last) else {
        return Ok(None);
    };
    // Bisection in log eps between a failing and an existing scan point.
    let mut edge = |mut good: R, mut bad: R| -> Result<R, SteadyError<R>> {
        while (good - bad).abs() > rtol * good.max(bad) {
            let mid = (good * bad).sqrt();
            solves += 1;
            if exists(c, nu_bar, height, mid)? {
                good = mid;
            } else {
                bad = mid;
            }
        }
        Ok(good)
    };
    let pick = |k: usize| scan.get(k).copied().unwrap_or(R::ZERO);
    let eps_min = if kf == 0 {
        pick(0)
    } else {
        edge(pick(kf), pick(kf - 1))?
    };
    let eps_max = if kl + 1 == scan.len() {
        pick(kl)
    } else {
        edge(pick(kl), pick(kl + 1))?
    };
    Ok(Some(ExistenceBand {
        eps_min,
        eps_max,
        gap,
        solves,
    }))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn g_is_negative_exactly_below_the_critical_eps() {
        let c = Coefficients::new(0.798f64, CoefficientSet::Printed).unwrap();
        for &nu in &[0.01, 0.12, 0.31, 0.6, 0.85] {
            let probe = Couette::new(c, 1.0, -1e-3, 180.0).unwrap();
            let ec = probe.critical_eps(nu);
            let below = Couette::new(c, 1.0, -(0.999 * ec).sqrt(), 180.0).unwrap();
            let above = Couette::new(c, 1.0, -(1.001 * ec).sqrt(), 180.0).unwrap();
            assert!(
                below.local(nu).g < 0.0 && above.local(nu).g > 0.0,
                "nu = {nu}"
            );
            // F > 0: kappa P'/P > 0 and lambda <= 0.
            assert!(below.local(nu).f > 0.0);
        }
    }

    #[test]
    fn rejects_bad_parameters_and_grids() {
        let c = Coefficients::new(0.798f64, CoefficientSet::Printed).unwrap();
        assert_eq!(
            Couette::new(c, 0.0, -1e-3, 180.0).err(),
            Some(SteadyError::InvalidPressure)
        );
        assert_eq!(
            Couette::new(c, 0.1, 0.0, 180.0).err(),
            Some(SteadyError::InvalidShearStress)
        );
        let prob = Couette::new(c, 0.1, -0.0017, 180.0).unwrap();
        let sol = prob.solve(0.12, Method::Quadrature, 1e-12).unwrap();
        let (mut a, mut b, mut u) = ([0.0; 2], [0.0; 2], [0.0; 2]);
        assert_eq!(
            prob.fill(&sol, &[0.0, 91.0], &mut a, &mut b, &mut u),
            Err(SteadyError::InvalidGrid)
        );
        assert_eq!(
            prob.fill(&sol, &[0.0], &mut a, &mut b, &mut u),
            Err(SteadyError::InvalidGrid)
        );
        assert_eq!(
            prob.solve(0.95, Method::Quadrature, 1e-12).err(),
            Some(SteadyError::InvalidMeanDensity)
        );
    }
}
