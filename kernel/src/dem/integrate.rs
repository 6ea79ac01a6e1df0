//! Time integration of the free discs, as loops over slices.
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
//! Each drift returns the largest squared displacement of the step, for the neighbour-list skin.

use super::boundary::wrap;
use crate::Real;

/// One Adams-Bashforth-2 step for x, y (wrapped into [0, lx)) and v; returns the largest
/// squared displacement. `c_new = 3 dt / (2m)`, `c_old = dt / (2m)`.
#[allow(clippy::too_many_arguments)]
pub(crate) fn ab2_translate<R: Real>(
    x: &mut [R],
    y: &mut [R],
    vx: &mut [R],
    vy: &mut [R],
    fx: &[R],
    fy: &[R],
    fx_prev: &[R],
    fy_prev: &[R],
    (c_new, c_old, half_dt, lx): (R, R, R, R),
) -> R {
    let mut max_d2 = R::ZERO;
    let n = x.len();
    let (y, vx, vy) = (&mut y[..n], &mut vx[..n], &mut vy[..n]);
    let (fx, fy, fx_prev, fy_prev) = (&fx[..n], &fy[..n], &fx_prev[..n], &fy_prev[..n]);
    for i in 0..n {
        let vx_new = vx[i] + c_new * fx[i] - c_old * fx_prev[i];
        let vy_new = vy[i] + c_new * fy[i] - c_old * fy_prev[i];
        let dx = half_dt * (vx[i] + vx_new);
        let dy = half_dt * (vy[i] + vy_new);
        x[i] = wrap(x[i] + dx, lx);
        y[i] += dy;
        vx[i] = vx_new;
        vy[i] = vy_new;
        max_d2 = max_d2.max(dx * dx + dy * dy);
    }
    max_d2
}

/// One Adams-Bashforth-2 step for the spins: `c_new = 3 dt / (2I)`, `c_old = dt / (2I)`.
pub(crate) fn ab2_rotate<R: Real>(
    spin: &mut [R],
    torque: &[R],
    torque_prev: &[R],
    c_new: R,
    c_old: R,
) {
    for ((w, &t), &tp) in spin.iter_mut().zip(torque).zip(torque_prev) {
        *w += c_new * t - c_old * tp;
    }
}

/// The velocity-Verlet drift with the predicted velocity: x += dt v + dt^2/(2m) F,
/// v += dt/m F. Returns the largest squared displacement.
#[allow(clippy::too_many_arguments)]
pub(crate) fn vv_drift<R: Real>(
    x: &mut [R],
    y: &mut [R],
    vx: &mut [R],
    vy: &mut [R],
    fx: &[R],
    fy: &[R],
    (dt, half_dt2_over_m, dt_over_m, lx): (R, R, R, R),
) -> R {
    let mut max_d2 = R::ZERO;
    let n = x.len();
    let (y, vx, vy, fx, fy) = (&mut y[..n], &mut vx[..n], &mut vy[..n], &fx[..n], &fy[..n]);
    for i in 0..n {
        let dx = dt * vx[i] + half_dt2_over_m * fx[i];
        let dy = dt * vy[i] + half_dt2_over_m * fy[i];
        x[i] = wrap(x[i] + dx, lx);
        y[i] += dy;
        vx[i] += dt_over_m * fx[i];
        vy[i] += dt_over_m * fy[i];
        max_d2 = max_d2.max(dx * dx + dy * dy);
    }
    max_d2
}

/// The velocity-Verlet spin prediction: omega += dt/I T.
pub(crate) fn vv_spin_predict<R: Real>(spin: &mut [R], torque: &[R], dt_over_i: R) {
    for (w, &t) in spin.iter_mut().zip(torque) {
        *w += dt_over_i * t;
    }
}

/// The velocity-Verlet correction v += c (F_new - F_old), c = dt/(2m) (or dt/(2I) for spins).
pub(crate) fn vv_correct<R: Real>(v: &mut [R], f_new: &[R], f_old: &[R], c: R) {
    for ((v, &f), &fo) in v.iter_mut().zip(f_new).zip(f_old) {
        *v += c * (f - fo);
    }
}
