//! Time integration of the free discs.
//!
//! Adams-Bashforth-2 (thesis (2.39)-(2.40), the misprint corrected, SPEC 1):
//!
//! ```text
//! v(t+dt) = v(t) + dt/(2m) (3 F(t) - F(t-dt))
//! x(t+dt) = x(t) + dt/2 (v(t+dt) + v(t))        (the thesis prints v(t-dt): not 2nd order)
//! ```
//!
//! and the same for the spin with I and the torque. The first step, with no F(t-dt), is Euler.
//!
//! Velocity Verlet, with a predicted velocity for the velocity-dependent (dashpot) forces:
//!
//! ```text
//! x(t+dt)  = x(t) + dt v(t) + dt^2/(2m) F(t)
//! v*       = v(t) + dt/m F(t)                    (the velocity the forces at t+dt see)
//! v(t+dt)  = v* + dt/(2m) (F(t+dt) - F(t))       (= the usual v(t) + dt/(2m) (F(t) + F(t+dt)))
//! ```
//!
//! Positions and velocities are those of standard velocity Verlet; only the dashpot sees
//! v(t) + dt a(t) (second order) instead of the half-step velocity (first order, as in LAMMPS).
//!
//! ## Fused with the pair loop
//!
//! The pair loop visits the rows of the half neighbour list in index order, and row k only
//! touches discs k and j > k. So when row i is done, disc i's force is final and no later row
//! reads disc i: the loop finishes disc i right there ([`Update::finish`]), while its data are in
//! cache, instead of in a second pass over all arrays. Each finish also stores the force as the
//! "previous" force and zeroes the accumulator for the next step. Adams-Bashforth-2 is then one
//! pass per step; velocity Verlet needs its drift ([`vv_drift`]) as a second pass, because the
//! state between steps must be the physical x(t), v(t).

use super::boundary::Images;
use super::model::Model;
use crate::Real;

/// The per-disc arrays of the step (spin, torque, torque_prev empty for non-rotating models).
pub(crate) struct Discs<'s, R> {
    pub x: &'s mut [R],
    pub y: &'s mut [R],
    pub vx: &'s mut [R],
    pub vy: &'s mut [R],
    pub spin: &'s mut [R],
    pub fx: &'s mut [R],
    pub fy: &'s mut [R],
    pub torque: &'s mut [R],
    pub fx_prev: &'s mut [R],
    pub fy_prev: &'s mut [R],
    pub torque_prev: &'s mut [R],
}

/// What the fused loop does with a disc whose force is final.
pub(crate) trait Update<R: Real>: Copy {
    /// Finishes free disc i with its total force (fx, fy) and torque t; moves it (wrapping with
    /// `wrap`) if the scheme does, and returns its squared displacement.
    fn finish<W: Images<R>, M: Model>(
        &self,
        i: usize,
        f: (R, R, R),
        d: &mut Discs<'_, R>,
        wrap: &W,
    ) -> R;
}

/// Stores the force of disc i as the previous force and zeroes the accumulators.
#[inline(always)]
fn retire<R: Real, M: Model>(i: usize, (fx, fy, t): (R, R, R), d: &mut Discs<'_, R>) {
    d.fx_prev[i] = fx;
    d.fy_prev[i] = fy;
    d.fx[i] = R::ZERO;
    d.fy[i] = R::ZERO;
    if M::ROTATION {
        d.torque_prev[i] = t;
        d.torque[i] = R::ZERO;
    }
}

/// One Adams-Bashforth-2 step. `c_new = 3 dt/(2m)`, `c_old = dt/(2m)` (Euler on the first step:
/// `c_new = dt/m`, `c_old = 0`); `ci_*` the same with I.
#[derive(Clone, Copy, Debug)]
pub(crate) struct AdamsBashforth2<R> {
    pub c_new: R,
    pub c_old: R,
    pub ci_new: R,
    pub ci_old: R,
    pub half_dt: R,
}

impl<R: Real> Update<R> for AdamsBashforth2<R> {
    #[inline(always)]
    fn finish<W: Images<R>, M: Model>(
        &self,
        i: usize,
        f: (R, R, R),
        d: &mut Discs<'_, R>,
        wrap: &W,
    ) -> R {
        let (vx, vy) = (d.vx[i], d.vy[i]);
        let vx_new = vx + self.c_new * f.0 - self.c_old * d.fx_prev[i];
        let vy_new = vy + self.c_new * f.1 - self.c_old * d.fy_prev[i];
        let dx = self.half_dt * (vx + vx_new);
        let dy = self.half_dt * (vy + vy_new);
        let (x, y, vx) = wrap.wrap(d.x[i] + dx, d.y[i] + dy, vx_new);
        d.x[i] = x;
        d.y[i] = y;
        d.vx[i] = vx;
        d.vy[i] = vy_new;
        if M::ROTATION {
            d.spin[i] += self.ci_new * f.2 - self.ci_old * d.torque_prev[i];
        }
        retire::<R, M>(i, f, d);
        dx * dx + dy * dy
    }
}

/// The velocity-Verlet correction v += c (F(t+dt) - F(t)), c = dt/(2m) (ci = dt/(2I)).
#[derive(Clone, Copy, Debug)]
pub(crate) struct VerletCorrect<R> {
    pub c: R,
    pub ci: R,
}

impl<R: Real> Update<R> for VerletCorrect<R> {
    #[inline(always)]
    fn finish<W: Images<R>, M: Model>(
        &self,
        i: usize,
        f: (R, R, R),
        d: &mut Discs<'_, R>,
        _: &W,
    ) -> R {
        d.vx[i] += self.c * (f.0 - d.fx_prev[i]);
        d.vy[i] += self.c * (f.1 - d.fy_prev[i]);
        if M::ROTATION {
            d.spin[i] += self.ci * (f.2 - d.torque_prev[i]);
        }
        retire::<R, M>(i, f, d);
        R::ZERO
    }
}

/// Only stores the force (velocity Verlet's first force evaluation).
#[derive(Clone, Copy, Debug)]
pub(crate) struct StoreForce;

impl<R: Real> Update<R> for StoreForce {
    #[inline(always)]
    fn finish<W: Images<R>, M: Model>(
        &self,
        i: usize,
        f: (R, R, R),
        d: &mut Discs<'_, R>,
        _: &W,
    ) -> R {
        retire::<R, M>(i, f, d);
        R::ZERO
    }
}

/// The velocity-Verlet drift with the predicted velocity, over the free discs:
/// x += dt v + dt^2/(2m) F, v += dt/m F, omega += dt/I T. Returns the largest squared
/// displacement.
pub(crate) fn vv_drift<R: Real, W: Images<R>, M: Model>(
    d: &mut Discs<'_, R>,
    free: usize,
    (dt, dt_over_m, dt_over_i): (R, R, R),
    wrap: &W,
) -> R {
    let mut max_d2 = R::ZERO;
    let half_dt = dt * R::HALF;
    for i in 0..free {
        let (ax, ay) = (dt_over_m * d.fx_prev[i], dt_over_m * d.fy_prev[i]);
        let dx = dt * d.vx[i] + half_dt * ax;
        let dy = dt * d.vy[i] + half_dt * ay;
        let (x, y, vx) = wrap.wrap(d.x[i] + dx, d.y[i] + dy, d.vx[i] + ax);
        d.x[i] = x;
        d.y[i] = y;
        d.vx[i] = vx;
        d.vy[i] += ay;
        max_d2 = max_d2.max(dx * dx + dy * dy);
    }
    if M::ROTATION {
        for (w, &t) in d.spin[..free].iter_mut().zip(&d.torque_prev[..free]) {
            *w += dt_over_i * t;
        }
    }
    max_d2
}
