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
//! ## Passes
//!
//! The pair loop (module `forces`) accumulates every disc's total force and
//! torque; the integrator then finishes all free discs in one pass over the arrays
//! (`Update::finish_all`: zipped slices, no bounds checks, two discs at a time, the rotational
//! arrays in a pass of their own). The accumulators keep the totals and the previous forces
//! are zeroed; the step then trades the two arrays' places (`Discs::trade_forces`, a swap of
//! two slices), so the totals become the previous forces and the zeroed array the next step's
//! accumulator, with one store per disc instead of a copy and a clear. The buffers remember
//! whether the arrays are traded and trade them back when they are released
//! (`storage::Buffers`), so a saved buffer always has the same layout. The parallel step runs
//! the same pass over each strip's discs. Velocity Verlet also needs its drift (`vv_drift`)
//! before the pair loop, because the state between steps must be the physical x(t), v(t).
//!
//! Every pass returns each disc's displacement (before the wrap), and the largest squared one is
//! kept two discs at a time (`Largest`). A moved disc is stored and wrapped only when it has left
//! the box (`Images::inside`).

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

    /// Makes the accumulators (just finished: F(t)) the previous forces and the previous forces
    /// (just zeroed by the finish) the accumulators, and the same for the torques: the
    /// bookkeeping of every step, without copying.
    pub fn trade_forces(&mut self) {
        core::mem::swap(&mut self.force, &mut self.force_prev);
        core::mem::swap(&mut self.torque, &mut self.torque_prev);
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

/// What the integrator does with a disc whose total force is known.
pub(crate) trait Update<R: Real>: Copy {
    /// The scheme's move of one free disc with total force `f` and previous force `f_prev`:
    /// updates the velocity and, if the scheme does, the position (wrapping with `wrap`);
    /// returns the displacement (before the wrap).
    fn kick<W: Images<R>>(
        &self,
        pos: &mut [R; 2],
        vel: &mut [R; 2],
        f: [R; 2],
        f_prev: [R; 2],
        wrap: &W,
    ) -> [R; 2];

    /// The scheme's spin update with total torque `t` and previous torque `t_prev`.
    fn spin(&self, spin: &mut R, t: R, t_prev: R);

    /// The translational update of one free disc with the total force `f` of its accumulator
    /// ([`kick`](Update::kick)), then the bookkeeping every scheme shares: the previous force
    /// `f_prev` zeroed, to be the next step's accumulator once the arrays trade places
    /// ([`Discs::trade_forces`]).
    #[inline(always)]
    fn translate<W: Images<R>>(
        &self,
        pos: &mut [R; 2],
        vel: &mut [R; 2],
        f: [R; 2],
        f_prev: &mut [R; 2],
        wrap: &W,
    ) -> [R; 2] {
        let moved = self.kick(pos, vel, f, *f_prev, wrap);
        *f_prev = [R::ZERO; 2];
        moved
    }

    /// The rotational update of one free disc with total torque `t` (the same bookkeeping).
    #[inline(always)]
    fn rotate(&self, spin: &mut R, t: R, t_prev: &mut R) {
        self.spin(spin, t, *t_prev);
        *t_prev = R::ZERO;
    }

    /// Finishes the free discs 0..free with the totals in the accumulators (which keep them:
    /// they become the previous forces, [`Discs::trade_forces`]); returns the largest squared
    /// displacement. Not inlined: compiled on its own, its loop does not change with the code
    /// around the caller (the serial pair loop, a strip's job).
    #[inline(never)]
    fn finish_all<W: Images<R>, M: Model>(&self, d: &mut Discs<'_, R>, free: usize, wrap: &W) -> R {
        let free = free.min(d.pos.len());
        let d = d.cut(free, M::ROTATION);
        let mut largest = Largest::NONE;
        let (pos, pos_rest) = d.pos.as_chunks_mut::<2>();
        let (vel, vel_rest) = d.vel.as_chunks_mut::<2>();
        let (force, force_rest) = d.force.as_chunks::<2>();
        let (prev, prev_rest) = d.force_prev.as_chunks_mut::<2>();
        for (((pos, vel), f), f_prev) in pos.iter_mut().zip(vel).zip(force).zip(prev) {
            let mut moved = [[R::ZERO; 2]; 2];
            for (k, d) in moved.iter_mut().enumerate() {
                *d = self.translate(&mut pos[k], &mut vel[k], f[k], &mut f_prev[k], wrap);
            }
            largest.pair(moved);
        }
        let rest = pos_rest
            .iter_mut()
            .zip(vel_rest)
            .zip(force_rest)
            .zip(prev_rest);
        for (((pos, vel), &f), f_prev) in rest {
            largest.one(self.translate(pos, vel, f, f_prev, wrap));
        }
        let max_d2 = largest.get();
        if M::ROTATION {
            for ((spin, &t), t_prev) in d
                .spin
                .iter_mut()
                .zip(d.torque.iter())
                .zip(d.torque_prev.iter_mut())
            {
                self.rotate(spin, t, t_prev);
            }
        }
        max_d2
    }
}

/// The largest squared displacement of the discs a pass moves, kept two at a time: each disc
/// of a pair with a running largest of its own, so that the two squared lengths are formed and
/// compared side by side. The result is the same in any order ([`Real::max`] never takes a NaN).
#[derive(Clone, Copy)]
struct Largest<R>([R; 2]);

impl<R: Real> Largest<R> {
    const NONE: Self = Self([R::ZERO; 2]);

    /// Two discs' displacements.
    #[inline(always)]
    fn pair(&mut self, [[ax, ay], [bx, by]]: [[R; 2]; 2]) {
        let (xx, yy) = ([ax * ax, bx * bx], [ay * ay, by * by]);
        self.0[0] = self.0[0].max(xx[0] + yy[0]);
        self.0[1] = self.0[1].max(xx[1] + yy[1]);
    }

    /// One disc's displacement.
    #[inline(always)]
    fn one(&mut self, [dx, dy]: [R; 2]) {
        self.0[0] = self.0[0].max(dx * dx + dy * dy);
    }

    /// The largest squared displacement.
    #[inline(always)]
    fn get(self) -> R {
        self.0[0].max(self.0[1])
    }
}

/// Stores a disc's new position `p` and velocity `v`, stored as they are and wrapped back into
/// the box (`wrap`) only when `p` has left it, the rare case.
#[inline(always)]
fn store_move<R: Real, W: Images<R>>(
    pos: &mut [R; 2],
    vel: &mut [R; 2],
    p: [R; 2],
    v: [R; 2],
    wrap: &W,
) {
    *pos = p;
    *vel = v;
    if !wrap.inside(p[0], p[1]) {
        let (x, y, vx) = wrap.wrap(p[0], p[1], v[0]);
        *pos = [x, y];
        vel[0] = vx;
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
    fn kick<W: Images<R>>(
        &self,
        pos: &mut [R; 2],
        vel: &mut [R; 2],
        f: [R; 2],
        [px, py]: [R; 2],
        wrap: &W,
    ) -> [R; 2] {
        let [vx, vy] = *vel;
        let vx_new = vx + self.c_new * f[0] - self.c_old * px;
        let vy_new = vy + self.c_new * f[1] - self.c_old * py;
        let dx = self.half_dt * (vx + vx_new);
        let dy = self.half_dt * (vy + vy_new);
        let [x, y] = *pos;
        store_move(pos, vel, [x + dx, y + dy], [vx_new, vy_new], wrap);
        [dx, dy]
    }

    #[inline(always)]
    fn spin(&self, spin: &mut R, t: R, t_prev: R) {
        *spin += self.ci_new * t - self.ci_old * t_prev;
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
    fn kick<W: Images<R>>(
        &self,
        _: &mut [R; 2],
        vel: &mut [R; 2],
        f: [R; 2],
        [px, py]: [R; 2],
        _: &W,
    ) -> [R; 2] {
        let [vx, vy] = *vel;
        *vel = [vx + self.c * (f[0] - px), vy + self.c * (f[1] - py)];
        [R::ZERO; 2]
    }

    #[inline(always)]
    fn spin(&self, spin: &mut R, t: R, t_prev: R) {
        *spin += self.ci * (t - t_prev);
    }
}

/// Only stores the force (velocity Verlet's first force evaluation).
#[derive(Clone, Copy, Debug)]
pub(crate) struct StoreForce;

impl<R: Real> Update<R> for StoreForce {
    #[inline(always)]
    fn kick<W: Images<R>>(
        &self,
        _: &mut [R; 2],
        _: &mut [R; 2],
        _: [R; 2],
        _: [R; 2],
        _: &W,
    ) -> [R; 2] {
        [R::ZERO; 2]
    }

    #[inline(always)]
    fn spin(&self, _: &mut R, _: R, _: R) {}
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
    let half_dt = dt * R::HALF;
    let free = free.min(d.pos.len());
    let d = &mut d.cut(free, M::ROTATION);
    let drift = |pos: &mut [R; 2], vel: &mut [R; 2], [fx, fy]: [R; 2]| {
        let [vx, vy] = *vel;
        let (ax, ay) = (dt_over_m * fx, dt_over_m * fy);
        let dx = dt * vx + half_dt * ax;
        let dy = dt * vy + half_dt * ay;
        let [x, y] = *pos;
        store_move(pos, vel, [x + dx, y + dy], [vx + ax, vy + ay], wrap);
        [dx, dy]
    };
    let mut largest = Largest::NONE;
    let (pos, pos_rest) = d.pos.as_chunks_mut::<2>();
    let (vel, vel_rest) = d.vel.as_chunks_mut::<2>();
    let (prev, prev_rest) = d.force_prev.as_chunks_mut::<2>();
    for ((pos, vel), f_prev) in pos.iter_mut().zip(vel).zip(prev.iter()) {
        let [p0, p1] = pos;
        let [v0, v1] = vel;
        largest.pair([drift(p0, v0, f_prev[0]), drift(p1, v1, f_prev[1])]);
    }
    for ((pos, vel), &f_prev) in pos_rest.iter_mut().zip(vel_rest).zip(prev_rest.iter()) {
        largest.one(drift(pos, vel, f_prev));
    }
    if M::ROTATION {
        for (w, &t) in d.spin.iter_mut().zip(d.torque_prev.iter()) {
            *w += dt_over_i * t;
        }
    }
    largest.get()
}
