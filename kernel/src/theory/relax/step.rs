//! Time steps: classical RK4 and the second-order Runge-Kutta-Chebyshev method (module doc of
//! [`super`]).

use super::rhs::rates;
use super::{Model, Relax, RelaxError};
use crate::Real;

/// How a step is taken.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Integrator {
    /// Classical RK4 at the given dt (thesis (8.3)); refused beyond its stability limit.
    Rk4,
    /// RKC2 with as many stages as the diffusion's stiffness needs at the given dt.
    #[default]
    Rkc,
}

/// RK4's stability limit: the real-axis interval 2.785 against the diffusion bound `rho` and
/// the imaginary-axis interval 2.828 against the signal speed, combined conservatively.
pub(super) fn rk4_limit<R: Real>(rho: R, signal: R, h: R) -> R {
    R::ONE / (rho / R::from_f64(2.785) + signal / (R::from_f64(2.828) * h))
}

/// The largest CFL number dt * signal / h the RKC steps accept (the method's stability region
/// is thin along the imaginary axis).
const RKC_CFL: f64 = 0.5;

/// RKC's CFL limit of dt for the signal speed `signal`.
pub(super) fn rkc_cfl_limit<R: Real>(signal: R, h: R) -> R {
    R::from_f64(RKC_CFL) * h / signal.max(R::MIN_POSITIVE)
}

/// The most RKC stages per step.
const RKC_MAX_STAGES: u32 = 400;

/// RKC damping epsilon (Sommeijer, Shampine & Verwer 1997).
const RKC_DAMPING: f64 = 2.0 / 13.0;

/// Chebyshev T_j, T_j', T_j'' at w0 for j = 0..=s, streamed to `f(j, t, t1, t2)`.
fn chebyshev<R: Real>(s: u32, w0: R, mut f: impl FnMut(u32, R, R, R)) {
    let (mut t_2, mut d_2, mut dd_2) = (R::ONE, R::ZERO, R::ZERO);
    let (mut t_1, mut d_1, mut dd_1) = (w0, R::ONE, R::ZERO);
    f(0, t_2, d_2, dd_2);
    f(1, t_1, d_1, dd_1);
    for j in 2..=s {
        let t = R::TWO * w0 * t_1 - t_2;
        let d = R::TWO * t_1 + R::TWO * w0 * d_1 - d_2;
        let dd = R::from_f64(4.0) * d_1 + R::TWO * w0 * dd_1 - dd_2;
        f(j, t, d, dd);
        (t_2, d_2, dd_2) = (t_1, d_1, dd_1);
        (t_1, d_1, dd_1) = (t, d, dd);
    }
}

/// The real stability interval beta(s) = (1 + w0) T_s''(w0) / T_s'(w0) of RKC2 with s stages.
fn rkc_beta<R: Real>(s: u32) -> R {
    let w0 = R::ONE + R::from_f64(RKC_DAMPING) / R::from_u32(s * s);
    let (mut d, mut dd) = (R::ONE, R::ZERO);
    chebyshev(s, w0, |j, _, t1, t2| {
        if j == s {
            (d, dd) = (t1, t2);
        }
    });
    (R::ONE + w0) * dd / d
}

/// One step of `dt` on `r`'s state; returns the right-hand-side evaluations used.
pub(super) fn advance<R: Real, M: Model>(
    r: &mut Relax<'_, R, M>,
    dt: R,
    integrator: Integrator,
) -> Result<u32, RelaxError<R>> {
    // The first stage's rates and the stiffness bound of the state in one sweep, into the
    // first work vector, where both methods expect F(y_n).
    let m = r.state.len();
    let (rho, signal) = rates::<R, M, true>(
        &r.channel,
        &r.coeffs,
        r.h,
        r.state,
        &mut r.work[..m],
        r.forcing,
    );
    match integrator {
        Integrator::Rk4 => {
            let limit = rk4_limit(rho, signal, r.h);
            if dt > limit {
                return Err(RelaxError::Unstable { dt, limit, t: r.t });
            }
            rk4::<R, M>(r, dt);
            Ok(4)
        }
        Integrator::Rkc => {
            let cfl_limit = rkc_cfl_limit(signal, r.h);
            if dt > cfl_limit {
                return Err(RelaxError::Unstable {
                    dt,
                    limit: cfl_limit,
                    t: r.t,
                });
            }
            let mut s = 2u32;
            // beta(s) ~ 0.65 s^2: start near the answer, then walk up.
            let want = dt * rho;
            let guess = (want / R::from_f64(0.65)).sqrt().to_f64();
            if guess.is_finite() && guess > 2.0 {
                s = (guess as u32).clamp(2, RKC_MAX_STAGES);
            }
            while s > 2 && rkc_beta::<R>(s - 1) >= want {
                s -= 1;
            }
            while rkc_beta::<R>(s) < want {
                if s >= RKC_MAX_STAGES {
                    let limit = rkc_beta::<R>(RKC_MAX_STAGES) / rho;
                    return Err(RelaxError::Unstable { dt, limit, t: r.t });
                }
                s += 1;
            }
            rkc::<R, M>(r, dt, s);
            Ok(s)
        }
    }
}

/// RK4 from F(y_n), already in the first work vector.
fn rk4<R: Real, M: Model>(r: &mut Relax<'_, R, M>, dt: R) {
    let m = r.state.len();
    let (acc, rest) = r.work.split_at_mut(m);
    let (ys, rest) = rest.split_at_mut(m);
    let ks = &mut rest[..m];
    let y = &mut *r.state;
    let half = dt * R::HALF;
    for i in 0..m {
        ys[i] = y[i] + half * acc[i];
    }
    for (w, last) in [(half, false), (dt, false), (R::ZERO, true)] {
        rates::<R, M, false>(&r.channel, &r.coeffs, r.h, ys, ks, r.forcing);
        let weight = if last { R::ONE } else { R::TWO };
        for i in 0..m {
            acc[i] += weight * ks[i];
            if !last {
                ys[i] = y[i] + w * ks[i];
            }
        }
    }
    let sixth = dt / R::from_f64(6.0);
    for i in 0..m {
        y[i] += sixth * acc[i];
    }
}

/// RKC2 with `s >= 2` stages (Sommeijer, Shampine & Verwer 1997, eqs. (2.3)-(2.5)), from
/// F(Y_0) already in the first work vector.
fn rkc<R: Real, M: Model>(r: &mut Relax<'_, R, M>, dt: R, s: u32) {
    let m = r.state.len();
    let (f0, rest) = r.work.split_at_mut(m);
    let (ft, rest) = rest.split_at_mut(m);
    let (ya, rest) = rest.split_at_mut(m);
    let yb = &mut rest[..m];
    let y0 = &mut *r.state;
    let w0 = R::ONE + R::from_f64(RKC_DAMPING) / R::from_u32(s * s);
    // T_s'(w0), T_s''(w0) for w1.
    let (mut ds, mut dds) = (R::ONE, R::ZERO);
    chebyshev(s, w0, |j, _, t1, t2| {
        if j == s {
            (ds, dds) = (t1, t2);
        }
    });
    let w1 = ds / dds;
    // b_j = T_j'' / T_j'^2 for j >= 2, b_0 = b_1 = b_2; a_j = 1 - b_j T_j.
    let b_of = |t1: R, t2: R| t2 / (t1 * t1);
    let mut b2 = R::ZERO;
    chebyshev(2, w0, |j, _, t1, t2| {
        if j == 2 {
            b2 = b_of(t1, t2);
        }
    });
    // Y_0 into yb (Y_{j-2}), Y_1 = Y_0 + b_1 w1 dt F(Y_0) into ya (Y_{j-1}).
    let mu1 = b2 * w1;
    for i in 0..m {
        yb[i] = y0[i];
        ya[i] = y0[i] + mu1 * dt * f0[i];
    }
    let mut b = [b2, b2, b2]; // b_{j-2}, b_{j-1}, b_j after stage j
    let mut a_prev = R::ONE - b2 * w0; // a_1 = 1 - b_1 T_1(w0)
    let (mut cur, mut old) = (ya, yb);
    let (ch, co, h, forcing) = (r.channel, r.coeffs, r.h, r.forcing);
    chebyshev(s, w0, |j, t, t1, t2| {
        if j < 2 {
            return;
        }
        let bj = if j == 2 { b2 } else { b_of(t1, t2) };
        b = [b[1], b[2], bj];
        let (bjm2, bjm1) = (b[0], b[1]);
        let muj = R::TWO * bj * w0 / bjm1;
        let nuj = -bj / bjm2;
        let mtj = R::TWO * bj * w1 / bjm1;
        let gtj = -a_prev * mtj;
        rates::<R, M, false>(&ch, &co, h, cur, ft, forcing);
        // Y_j overwrites Y_{j-2} element by element.
        for i in 0..m {
            old[i] = (R::ONE - muj - nuj) * y0[i]
                + muj * cur[i]
                + nuj * old[i]
                + mtj * dt * ft[i]
                + gtj * dt * f0[i];
        }
        core::mem::swap(&mut cur, &mut old);
        a_prev = R::ONE - bj * t;
    });
    y0.copy_from_slice(cur);
}
