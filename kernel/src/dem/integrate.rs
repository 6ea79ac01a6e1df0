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
//! reads disc i: the loop finishes disc i right there (`Update::finish`), while its data are in
//! cache, instead of in a second pass over all arrays. Each finish also stores the force as the
//! "previous" force and zeroes the accumulator for the next step. Adams-Bashforth-2 is then one
//! pass per step; velocity Verlet needs its drift (`vv_drift`) as a second pass, because the
//! state between steps must be the physical x(t), v(t).

use super::boundary::Images;
use super::model::Model;
use crate::Real;

/// The per-disc arrays of the step (spin, torque, torque_prev empty for non-rotating models).
#[derive(Debug)]
pub(crate) struct Discs<'s, R> {
    pub pos: &'s mut [[R; 2]],
    pub vel: &'s mut [[R; 2]],
    pub force: &'s mut [[R; 2]],
    pub force_prev: &'s mut [[R; 2]],
    pub spin: &'s mut [R],
    pub torque: &'s mut [R],
    pub torque_prev: &'s mut [R],
}

impl<R> Discs<'_, R> {
    /// The same arrays cut to exactly `n` discs (`n` or 0 for the rotational ones), so that
    /// indexing by i < n needs no bounds checks in the hot loops.
    #[inline(always)]
    pub fn cut(&mut self, n: usize, rotation: bool) -> Discs<'_, R> {
        let nr = if rotation { n } else { 0 };
        Discs {
            pos: &mut self.pos[..n],
            vel: &mut self.vel[..n],
            force: &mut self.force[..n],
            force_prev: &mut self.force_prev[..n],
            spin: &mut self.spin[..nr],
            torque: &mut self.torque[..nr],
            torque_prev: &mut self.torque_prev[..nr],
        }
    }
}

impl<'s, R> Discs<'s, R> {
    /// Splits off the first `k` discs (`rotation`: the rotational arrays are split too, else
    /// they are empty).
    pub fn split(self, k: usize, rotation: bool) -> (Discs<'s, R>, Discs<'s, R>) {
        let kr = if rotation { k } else { 0 };
        let (pos, pos_r) = self.pos.split_at_mut(k);
        let (vel, vel_r) = self.vel.split_at_mut(k);
        let (force, force_r) = self.force.split_at_mut(k);
        let (force_prev, force_prev_r) = self.force_prev.split_at_mut(k);
        let (spin, spin_r) = self.spin.split_at_mut(kr);
        let (torque, torque_r) = self.torque.split_at_mut(kr);
        let (torque_prev, torque_prev_r) = self.torque_prev.split_at_mut(kr);
        (
            Discs {
                pos,
                vel,
                force,
                force_prev,
                spin,
                torque,
                torque_prev,
            },
            Discs {
                pos: pos_r,
                vel: vel_r,
                force: force_r,
                force_prev: force_prev_r,
                spin: spin_r,
                torque: torque_r,
                torque_prev: torque_prev_r,
            },
        )
    }
}

/// What the fused loop does with a disc whose force is final.
pub(crate) trait Update<R: Real>: Copy {
    /// Finishes free disc i with its total force f and torque t; moves it (wrapping with
    /// `wrap`) if the scheme does, and returns its squared displacement.
    fn finish<W: Images<R>, M: Model>(
        &self,
        i: usize,
        f: [R; 2],
        t: R,
        d: &mut Discs<'_, R>,
        wrap: &W,
    ) -> R;
}

/// Stores the force of disc i as the previous force and zeroes the accumulators.
#[inline(always)]
fn retire<R: Real, M: Model>(i: usize, f: [R; 2], t: R, d: &mut Discs<'_, R>) {
    d.force_prev[i] = f;
    d.force[i] = [R::ZERO; 2];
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
        f: [R; 2],
        t: R,
        d: &mut Discs<'_, R>,
        wrap: &W,
    ) -> R {
        let ([vx, vy], [px, py]) = (d.vel[i], d.force_prev[i]);
        let vx_new = vx + self.c_new * f[0] - self.c_old * px;
        let vy_new = vy + self.c_new * f[1] - self.c_old * py;
        let dx = self.half_dt * (vx + vx_new);
        let dy = self.half_dt * (vy + vy_new);
        let [x, y] = d.pos[i];
        let (x, y, vx) = wrap.wrap(x + dx, y + dy, vx_new);
        d.pos[i] = [x, y];
        d.vel[i] = [vx, vy_new];
        if M::ROTATION {
            d.spin[i] += self.ci_new * t - self.ci_old * d.torque_prev[i];
        }
        retire::<R, M>(i, f, t, d);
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
        f: [R; 2],
        t: R,
        d: &mut Discs<'_, R>,
        _: &W,
    ) -> R {
        let ([vx, vy], [px, py]) = (d.vel[i], d.force_prev[i]);
        d.vel[i] = [vx + self.c * (f[0] - px), vy + self.c * (f[1] - py)];
        if M::ROTATION {
            d.spin[i] += self.ci * (t - d.torque_prev[i]);
        }
        retire::<R, M>(i, f, t, d);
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
        f: [R; 2],
        t: R,
        d: &mut Discs<'_, R>,
        _: &W,
    ) -> R {
        retire::<R, M>(i, f, t, d);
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
    let free = free.min(d.pos.len());
    let d = &mut d.cut(free, M::ROTATION);
    for i in 0..free {
        let ([vx, vy], [fx, fy]) = (d.vel[i], d.force_prev[i]);
        let (ax, ay) = (dt_over_m * fx, dt_over_m * fy);
        let dx = dt * vx + half_dt * ax;
        let dy = dt * vy + half_dt * ay;
        let [x, y] = d.pos[i];
        let (x, y, vx) = wrap.wrap(x + dx, y + dy, vx + ax);
        d.pos[i] = [x, y];
        d.vel[i] = [vx, vy + ay];
        max_d2 = max_d2.max(dx * dx + dy * dy);
    }
    if M::ROTATION {
        for (w, &t) in d.spin.iter_mut().zip(d.torque_prev.iter()) {
            *w += dt_over_i * t;
        }
    }
    max_d2
}
