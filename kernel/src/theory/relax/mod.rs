//! The 1D time-dependent hydrodynamics of the shear cell (thesis ch. 8): the equations of
//! SPEC 4 averaged over x, with Johnson-Jackson walls, on a finite-volume grid.
//!
//! # Equations
//!
//! Fields nu, u_x, u_y, theta of (y, t), y in [-Delta/2, Delta/2]; the walls move at -+U
//! (U = 1 in the project's units). In conservative form, with the thermal energy e = nu theta / 2
//! (per particle density rho_p, like every theory quantity):
//!
//! ```text
//! d_t nu        = -d_y (nu u_y)
//! d_t (nu u_x)  = -d_y (A nu u_x u_y + P_xy)          - (1 - A) u_x d_y (nu u_y)
//! d_t (nu u_y)  = -d_y (A nu u_y u_y + P_yy)          - (1 - A) u_y d_y (nu u_y)
//! d_t e         = -d_y (e u_y + q_y) - P_xy d_y u_x - P_yy d_y u_y - chi
//! P_xy = -(mu/2) theta^(1/2) d_y u_x
//! P_yy = p(nu) theta - (B eta + s mu) theta^(1/2) d_y u_y
//! q_y  = -kappa theta^(1/2) d_y theta - lambda theta^(3/2) d_y nu
//! chi  = chi0 theta^(3/2) - B chi1 theta d_y u_y
//! ```
//!
//! with s = 1 for the printed set's full strain rate and s = 1/2 for the corrected set's traceless
//! one ([`crate::theory::coeffs`]). [`Full`] has A = B = 1: (5.51) reduced to 1D. [`Simplified`]
//! has A = B = 0: the thesis's sec. 8.5 drops the bulk viscosity eta, the div-u part of chi and
//! the advection in the momentum equations, and nothing else. The printed (8.20)-(8.23) do not
//! follow from that prescription: (8.21), (8.22) lack the 1/nu of d_t u = -(1/nu) d_y P; (8.23)
//! gives the viscous heating a minus sign, drops the pressure work -(2/nu) p theta d_y u_y and
//! prints the dissipation as sqrt(2 pi) (1 - e^2) nu g theta^(3/2), pi times the (2/nu) chi of
//! the printed (5.50). granshear derives the simplified model from the prescription.
//!
//! # Discretisation
//!
//! N cells of height h = Delta/N; the state is the cell averages of (nu, nu u_x, nu u_y, e),
//! stored field after field in one caller-owned slice of length 4N. Face values are averages of
//! the two neighbouring cells, gradients their difference over h (second order, as (8.1)); the
//! coefficients are evaluated at the face's nu. The walls are faces: u_y = 0 there, so the mass
//! flux through them is exactly zero and the channel's mass is conserved to rounding. The wall
//! heating -P_xy d_y u_x - P_yy d_y u_y of a face is shared between the cells beside it.
//!
//! # Walls (Johnson & Jackson 1987, thesis (8.4)-(8.7))
//!
//! At a wall with inward normal n and slip u_sl = u_x - u_wall (gas at the wall minus the
//! wall), the momentum and energy balances are
//!
//! ```text
//! -n.P.t = (pi/4) phi Omega |u_sl|,           Omega = nu g theta^(1/2)               (8.4), (8.5)
//!  n.q   = -u_sl.P.n - Gamma,                 Gamma = (pi/4) Phi nu g theta^(3/2)     (8.6), (8.7)
//! ```
//!
//! and nu at the wall is the linear extrapolation of the two nearest cells (8.14), limited to
//! [nu_1/2, 2 nu_1]. Writing c = (pi/4) phi nu_w g_w and the one-sided gradients over h/2, the
//! wall's u_x and theta follow in closed form (theta^(1/2) cancels from (8.4), and (8.6) is linear
//! in theta_w); at the bottom wall (moving at -U, cell 1 beside it):
//!
//! ```text
//! u_w     = (mu_w u_1 / h - c U) / (mu_w / h + c),        u_sl = u_w + U
//! theta_w = (2 kappa_w theta_1 / h + c u_sl^2) / (2 kappa_w / h - lambda_w nu'_w + (pi/4) Phi nu_w g_w)
//! ```
//!
//! and mirrored at the top. The printed discrete forms (8.12)-(8.17) are garbled ((8.12)
//! divides by mu in one place and multiplies in the other; (8.16) has no plain theta_1 term);
//! these are derived here.
//! [`Walls::NoSlipAdiabatic`] (u_w = wall speed, q = 0) is the option for tests, and
//! [`Walls::ShearPeriodic`] replaces the walls by Lees-Edwards periodic images (the two end
//! faces are interior faces between the last cell and the first one's image, whose u_x is
//! shifted by 2 U).
//!
//! # Time integration
//!
//! [`Integrator::Rk4`]: classical RK4 at a fixed dt, the thesis's choice (dt = 0.01). Each step
//! first bounds the explicit stability limit (Gershgorin bound of the diffusion operator, sound
//! speed c^2 = theta (p' + 2 p^2 / nu^2)) and refuses a dt beyond it with the limit in the error.
//! [`Integrator::Rkc`]: the second-order Runge-Kutta-Chebyshev method (Sommeijer, Shampine &
//! Verwer 1997, damping 2/13), explicit but with a stability interval along the negative real
//! axis that grows as 0.65 s^2 with the number of stages s, chosen each step from the same
//! bound: the stiff diffusion of the dilute layers (D ~ kappa theta^(1/2) / nu) costs stages, not
//! steps. Both check, after every step, that nu stays in (0, close packing), theta > 0 and every
//! field finite, and otherwise return [`RelaxError::NonPhysical`] with the time, position and
//! field.

mod rhs;
mod step;

pub use step::Integrator;

use crate::theory::coeffs::Coefficients;
use crate::Real;
use core::fmt;
use core::marker::PhantomData;

/// Which equations: the full 1D reduction of (5.51), or the simplified one of sec. 8.5.
pub trait Model: Copy {
    /// "full" or "simplified".
    const NAME: &'static str;
    /// Keep the momentum advection, the bulk viscosity and chi's div-u part.
    const FULL: bool;
}

/// (5.51) reduced to 1D, every term kept.
#[derive(Clone, Copy, Debug, Default)]
pub struct Full;

/// Sec. 8.5: no bulk viscosity, no div-u part of chi, no advection in the momentum equations.
#[derive(Clone, Copy, Debug, Default)]
pub struct Simplified;

impl Model for Full {
    const NAME: &'static str = "full";
    const FULL: bool = true;
}

impl Model for Simplified {
    const NAME: &'static str = "simplified";
    const FULL: bool = false;
}

/// The wall conditions.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Walls<R> {
    /// Johnson-Jackson (8.4)-(8.7): specularity `phi`, wall dissipation `big_phi` (thesis: 0.20,
    /// 0.24).
    JohnsonJackson {
        /// Specularity phi (momentum transfer), >= 0.
        phi: R,
        /// Wall dissipation Phi (energy loss), >= 0.
        big_phi: R,
    },
    /// No slip (u_x = wall speed) and no heat flux: for tests.
    NoSlipAdiabatic,
    /// No walls: periodic in y with the Lees-Edwards jump, u_x(y + Delta) = u_x(y) + 2 U (the
    /// DEM's sliding periodic images), so uniform shear at rate 2 U / Delta is a steady state.
    /// For comparisons with the linear stability of uniform shear.
    ShearPeriodic,
}

/// The channel and its walls.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Channel<R> {
    /// Height Delta.
    pub height: R,
    /// Number of cells N (>= 3).
    pub cells: usize,
    /// Speed U of each wall (the bottom one moves at -U, the top one at +U).
    pub wall_speed: R,
    /// Wall conditions.
    pub walls: Walls<R>,
}

/// One of the four fields.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Field {
    /// Area fraction nu.
    Nu,
    /// Shear velocity u_x.
    Ux,
    /// Normal velocity u_y.
    Uy,
    /// Granular temperature theta.
    Theta,
}

impl Field {
    fn name(self) -> &'static str {
        match self {
            Field::Nu => "nu",
            Field::Ux => "u_x",
            Field::Uy => "u_y",
            Field::Theta => "theta",
        }
    }
}

/// Why the relaxation solver stopped or refused to start.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum RelaxError<R> {
    /// A channel parameter is out of range (which one).
    BadChannel(&'static str),
    /// The state or work slice has the wrong length.
    Storage {
        /// Which slice.
        which: &'static str,
        /// Length needed.
        need: usize,
        /// Length given.
        got: usize,
    },
    /// A field is out of its physical range (nu outside (0, close packing), theta <= 0, or not
    /// finite) at time `t` in the cell centred at `y`.
    NonPhysical {
        /// Time at the end of the failed step (or of the initial state).
        t: R,
        /// Cell centre.
        y: R,
        /// Which field.
        field: Field,
        /// Its value.
        value: R,
    },
    /// The time step exceeds the integrator's stability limit for the current state.
    Unstable {
        /// Requested dt.
        dt: R,
        /// The limit.
        limit: R,
        /// Time of the state.
        t: R,
    },
    /// The time step is not positive and finite.
    BadStep,
}

impl<R: Real> fmt::Display for RelaxError<R> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RelaxError::BadChannel(what) => write!(f, "relaxation channel: {what}"),
            RelaxError::Storage { which, need, got } => {
                write!(f, "relaxation {which} slice: need {need} values, got {got}")
            }
            RelaxError::NonPhysical { t, y, field, value } => write!(
                f,
                "{} = {:e} at y = {:.3} and t = {:.6}: outside its physical range \
                 (0 < nu < the radial distribution's packing limit, theta > 0, finite)",
                field.name(),
                value.to_f64(),
                y.to_f64(),
                t.to_f64()
            ),
            RelaxError::Unstable { dt, limit, t } => write!(
                f,
                "dt = {:e} exceeds the stability limit {:e} of the state at t = {:.6}; \
                 choose dt <= {:e}",
                dt.to_f64(),
                limit.to_f64(),
                t.to_f64(),
                limit.to_f64()
            ),
            RelaxError::BadStep => f.write_str("dt must be positive and finite"),
        }
    }
}

/// The relaxation problem: channel, coefficients, the caller's state and work storage.
///
/// The state is `4 * cells` values, (nu, nu u_x, nu u_y, nu theta / 2) field after field; the
/// work slice is [`Relax::WORK_PER_CELL`]` * cells` values.
pub struct Relax<'a, R, M> {
    channel: Channel<R>,
    coeffs: Coefficients<R>,
    h: R,
    t: R,
    state: &'a mut [R],
    work: &'a mut [R],
    forcing: Option<&'a [R]>,
    model: PhantomData<M>,
}

impl<'a, R: Real, M: Model> Relax<'a, R, M> {
    /// Work values per cell (the RKC method's five stage vectors plus one for rates).
    pub const WORK_PER_CELL: usize = 24;

    /// A problem on `channel` with `coeffs`, state in `state` (set it with
    /// [`Relax::set_cell`]; it starts as whatever the slice holds) and scratch `work`.
    pub fn new(
        channel: Channel<R>,
        coeffs: Coefficients<R>,
        state: &'a mut [R],
        work: &'a mut [R],
    ) -> Result<Self, RelaxError<R>> {
        let n = channel.cells;
        if n < 3 {
            return Err(RelaxError::BadChannel("at least 3 cells are needed"));
        }
        if !(channel.height.is_finite() && channel.height > R::ZERO) {
            return Err(RelaxError::BadChannel("height must be positive and finite"));
        }
        if !(channel.wall_speed.is_finite()) {
            return Err(RelaxError::BadChannel("wall speed must be finite"));
        }
        if let Walls::JohnsonJackson { phi, big_phi } = channel.walls {
            let ok = |v: R| v.is_finite() && v >= R::ZERO;
            if !(ok(phi) && ok(big_phi)) {
                return Err(RelaxError::BadChannel(
                    "phi and Phi must be finite and non-negative",
                ));
            }
        }
        let (Some(need), Some(need_work)) = (n.checked_mul(4), n.checked_mul(Self::WORK_PER_CELL))
        else {
            return Err(RelaxError::BadChannel("too many cells"));
        };
        if n > u32::MAX as usize {
            return Err(RelaxError::BadChannel("too many cells"));
        }
        if state.len() != need {
            return Err(RelaxError::Storage {
                which: "state",
                need,
                got: state.len(),
            });
        }
        if work.len() != need_work {
            return Err(RelaxError::Storage {
                which: "work",
                need: need_work,
                got: work.len(),
            });
        }
        let h = channel.height / R::from_u32(n as u32);
        Ok(Relax {
            channel,
            coeffs,
            h,
            t: R::ZERO,
            state,
            work,
            forcing: None,
            model: PhantomData,
        })
    }

    /// Sets cell `k` from primitive values (nu, u_x, u_y, theta); out-of-range `k` is ignored.
    pub fn set_cell(&mut self, k: usize, nu: R, ux: R, uy: R, theta: R) {
        let n = self.channel.cells;
        if k < n {
            self.state[k] = nu;
            self.state[n + k] = nu * ux;
            self.state[2 * n + k] = nu * uy;
            self.state[3 * n + k] = nu * theta * R::HALF;
        }
    }

    /// A time-independent source added to every rate evaluation: `forcing` has the state's
    /// layout (4N values, the rates of nu, nu u_x, nu u_y, nu theta / 2 per cell), for
    /// manufactured solutions or external body forces and heating; `None` removes it.
    pub fn set_forcing(&mut self, forcing: Option<&'a [R]>) -> Result<(), RelaxError<R>> {
        if let Some(f) = forcing {
            if f.len() != self.state.len() {
                return Err(RelaxError::Storage {
                    which: "forcing",
                    need: self.state.len(),
                    got: f.len(),
                });
            }
        }
        self.forcing = forcing;
        Ok(())
    }

    /// Checks the state (call after setting it): the error names the first bad cell.
    pub fn check(&self) -> Result<(), RelaxError<R>> {
        rhs::check_state(
            self.state,
            self.channel.cells,
            self.h,
            self.channel.height,
            self.t,
            self.coeffs.max_density(),
        )
    }

    /// (nu, u_x, u_y, theta) of cell `k` (zeros if `k` is out of range).
    pub fn cell(&self, k: usize) -> [R; 4] {
        let n = self.channel.cells;
        if k >= n {
            return [R::ZERO; 4];
        }
        rhs::primitive(self.state, n, k)
    }

    /// Centre of cell `k`.
    pub fn y(&self, k: usize) -> R {
        -self.channel.height * R::HALF + (R::from_u32(k as u32) + R::HALF) * self.h
    }

    /// Time.
    pub fn time(&self) -> R {
        self.t
    }

    /// Sets the time (for a restart).
    pub fn set_time(&mut self, t: R) {
        self.t = t;
    }

    /// The channel.
    pub fn channel(&self) -> &Channel<R> {
        &self.channel
    }

    /// The coefficients.
    pub fn coefficients(&self) -> &Coefficients<R> {
        &self.coeffs
    }

    /// The conserved totals per unit width: (int nu dy, int nu u_x dy, int nu u_y dy,
    /// int nu (u^2 + theta)/2 dy).
    pub fn totals(&self) -> [R; 4] {
        let n = self.channel.cells;
        let mut s = [R::ZERO; 4];
        for k in 0..n {
            let [nu, ux, uy, th] = rhs::primitive(self.state, n, k);
            s[0] += nu;
            s[1] += nu * ux;
            s[2] += nu * uy;
            s[3] += nu * (ux * ux + uy * uy + th) * R::HALF;
        }
        s.map(|v| v * self.h)
    }

    /// The wall stresses [P_xy, P_yy] at the bottom and top walls for the current state
    /// (the momentum budget: d/dt int nu u_x dy = P_xy(bottom) - P_xy(top)).
    pub fn wall_stress(&self) -> [[R; 2]; 2] {
        rhs::wall_stress::<R, M>(self.state, &self.channel, &self.coeffs, self.h)
    }

    /// The explicit RK4 stability limit of dt for the current state.
    pub fn rk4_limit(&self) -> R {
        let (rho, c) = rhs::stiffness::<R, M>(self.state, &self.channel, &self.coeffs, self.h);
        step::rk4_limit(rho, c, self.h)
    }

    /// The largest dt [`Integrator::Rkc`] accepts for the current state (its CFL limit; the
    /// diffusion costs stages instead).
    pub fn rkc_limit(&self) -> R {
        let (_, c) = rhs::stiffness::<R, M>(self.state, &self.channel, &self.coeffs, self.h);
        step::rkc_cfl_limit(c, self.h)
    }

    /// Advances by one step of `dt` with `integrator`; returns the number of right-hand-side
    /// evaluations it took.
    pub fn step(&mut self, dt: R, integrator: Integrator) -> Result<u32, RelaxError<R>> {
        if !(dt.is_finite() && dt > R::ZERO) {
            return Err(RelaxError::BadStep);
        }
        let evals = step::advance::<R, M>(self, dt, integrator)?;
        self.t += dt;
        self.check()?;
        Ok(evals)
    }
}
