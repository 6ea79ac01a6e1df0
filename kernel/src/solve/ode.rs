//! Adaptive explicit Runge-Kutta integration: Dormand-Prince 5(4) with FSAL and step control.
//!
//! Source: J. R. Dormand & P. J. Prince, "A family of embedded Runge-Kutta formulae",
//! J. Comput. Appl. Math. 6 (1980) 19-26; step-size control as in Hairer, Norsett & Wanner,
//! *Solving ODEs I* (1993), sec. II.4. The fifth-order solution is propagated (local
//! extrapolation); the embedded fourth-order one only estimates the error.
//!
//! # API (stable)
//!
//! The state is a fixed-size array `[R; N]` (const generic `N`), the right-hand side any
//! `FnMut(t, &[R; N]) -> [R; N]`; nothing is allocated.
//!
//! ```
//! use granshear_kernel::solve::ode::{integrate, OdeOptions};
//! // y' = -y, y(0) = 1: y(1) = 1/e.
//! let opts = OdeOptions::new(1e-10, 1e-12);
//! let (y, report) = integrate(&mut |_t, y: &[f64; 1]| [-y[0]], 0.0, [1.0], 1.0, &opts).unwrap();
//! assert!((y[0] - libm::exp(-1.0)).abs() < 1e-10);
//! assert!(report.accepted > 0);
//! ```
//!
//! For output on a grid, make one [`Dopri5`] and call [`Dopri5::advance_to`] for each grid point
//! in turn: the step that would overshoot is shortened to land on the point exactly, and the
//! step size proposed by the controller is kept for the next call. Integration may run forwards
//! or backwards in `t`.
//!
//! # Errors
//!
//! Every call returns either an [`OdeReport`] (steps accepted and rejected, right-hand-side
//! evaluations, the last error norm) or an [`OdeError`] that says why it stopped and where:
//! a non-finite right-hand side or state, a step below `h_min`, or `max_steps` exhausted.
//! The stepper keeps the last accepted state, so the caller can inspect how far it got.

use crate::Real;
use core::fmt;

/// Tolerances and limits of the step-size control.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OdeOptions<R> {
    /// Relative tolerance per component (default of `new`: as given; range (0, 1)).
    pub rtol: R,
    /// Absolute tolerance per component (> 0).
    pub atol: R,
    /// First trial step; 0 selects it automatically (default 0).
    pub h_init: R,
    /// Largest step magnitude; 0 means unbounded (default 0).
    pub h_max: R,
    /// Smallest step magnitude before giving up (default 1e-12 times the span of a call).
    pub h_min_rel: R,
    /// Most steps (accepted + rejected) per call to `advance_to` (default 100_000).
    pub max_steps: u32,
}

impl<R: Real> OdeOptions<R> {
    /// Options with the given tolerances and the defaults listed on each field.
    pub fn new(rtol: R, atol: R) -> Self {
        OdeOptions {
            rtol,
            atol,
            h_init: R::ZERO,
            h_max: R::ZERO,
            h_min_rel: R::from_f64(1e-12),
            max_steps: 100_000,
        }
    }

    fn valid(&self) -> bool {
        let pos = |x: R| x.is_finite() && x > R::ZERO;
        let nonneg = |x: R| x.is_finite() && x >= R::ZERO;
        pos(self.rtol)
            && pos(self.atol)
            && nonneg(self.h_init)
            && nonneg(self.h_max)
            && nonneg(self.h_min_rel)
            && self.max_steps > 0
    }
}

/// Work done by the integrator (cumulative over the life of a [`Dopri5`]).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct OdeReport<R> {
    /// Accepted steps.
    pub accepted: u32,
    /// Rejected steps (error estimate above tolerance).
    pub rejected: u32,
    /// Right-hand-side evaluations.
    pub evaluations: u32,
    /// Scaled error norm of the last accepted step (<= 1).
    pub last_error: R,
}

/// Why an integration stopped early.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum OdeError<R> {
    /// Tolerances or limits not positive and finite.
    InvalidOptions,
    /// The initial state or time is not finite.
    InvalidInitialState,
    /// The right-hand side or the state became NaN or infinite near `t`.
    NonFinite {
        /// Last accepted time.
        t: R,
    },
    /// The step size needed fell below the minimum at `t` (stiffness or a singularity).
    StepTooSmall {
        /// Last accepted time.
        t: R,
    },
    /// `max_steps` steps did not reach the target.
    MaxSteps {
        /// Last accepted time.
        t: R,
    },
}

impl<R: Real> fmt::Display for OdeError<R> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            OdeError::InvalidOptions => f.write_str("ODE tolerances must be positive and finite"),
            OdeError::InvalidInitialState => f.write_str("ODE initial state is not finite"),
            OdeError::NonFinite { t } => write!(f, "ODE solution became non-finite after t = {t}"),
            OdeError::StepTooSmall { t } => {
                write!(f, "ODE step size fell below the minimum at t = {t}")
            }
            OdeError::MaxSteps { t } => write!(f, "ODE step limit reached at t = {t}"),
        }
    }
}

// Dormand-Prince 5(4) tableau.
const C: [f64; 6] = [0.2, 0.3, 0.8, 8.0 / 9.0, 1.0, 1.0];
const A2: [f64; 1] = [0.2];
const A3: [f64; 2] = [3.0 / 40.0, 9.0 / 40.0];
const A4: [f64; 3] = [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0];
const A5: [f64; 4] = [
    19372.0 / 6561.0,
    -25360.0 / 2187.0,
    64448.0 / 6561.0,
    -212.0 / 729.0,
];
const A6: [f64; 5] = [
    9017.0 / 3168.0,
    -355.0 / 33.0,
    46732.0 / 5247.0,
    49.0 / 176.0,
    -5103.0 / 18656.0,
];
/// Fifth-order weights (also the seventh stage's row: FSAL).
const B: [f64; 6] = [
    35.0 / 384.0,
    0.0,
    500.0 / 1113.0,
    125.0 / 192.0,
    -2187.0 / 6784.0,
    11.0 / 84.0,
];
/// Fifth minus fourth-order weights, stages 1..7.
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];

/// A Dormand-Prince 5(4) stepper holding the current time, state and proposed step.
#[derive(Clone, Copy, Debug)]
pub struct Dopri5<R, const N: usize> {
    t: R,
    y: [R; N],
    k1: [R; N],
    k1_valid: bool,
    h: R,
    opts: OdeOptions<R>,
    report: OdeReport<R>,
}

fn combo<R: Real, const N: usize>(y: &[R; N], h: R, coef: &[f64], ks: &[&[R; N]]) -> [R; N] {
    let mut out = *y;
    for (c, k) in coef.iter().zip(ks.iter()) {
        let c = R::from_f64(*c) * h;
        for (o, ki) in out.iter_mut().zip(k.iter()) {
            *o += c * *ki;
        }
    }
    out
}

fn all_finite<R: Real, const N: usize>(y: &[R; N]) -> bool {
    y.iter().all(|x| x.is_finite())
}

impl<R: Real, const N: usize> Dopri5<R, N> {
    /// A stepper at `(t0, y0)`.
    pub fn new(t0: R, y0: [R; N], opts: OdeOptions<R>) -> Result<Self, OdeError<R>> {
        if !opts.valid() {
            return Err(OdeError::InvalidOptions);
        }
        if !(t0.is_finite() && all_finite(&y0)) {
            return Err(OdeError::InvalidInitialState);
        }
        Ok(Dopri5 {
            t: t0,
            y: y0,
            k1: [R::ZERO; N],
            k1_valid: false,
            h: opts.h_init,
            opts,
            report: OdeReport::default(),
        })
    }

    /// Current time.
    pub fn t(&self) -> R {
        self.t
    }

    /// Current state.
    pub fn y(&self) -> &[R; N] {
        &self.y
    }

    /// The work done so far.
    pub fn report(&self) -> OdeReport<R> {
        self.report
    }

    fn err_norm(&self, y_new: &[R; N], ks: &[&[R; N]; 7], h: R) -> R {
        let mut sum = R::ZERO;
        for i in 0..N {
            let mut e = R::ZERO;
            for (c, k) in E.iter().zip(ks.iter()) {
                e += R::from_f64(*c) * k[i];
            }
            let sc = self.opts.atol + self.opts.rtol * self.y[i].abs().max(y_new[i].abs());
            sum += (h * e / sc).sq();
        }
        if N == 0 {
            R::ZERO
        } else {
            (sum / R::from_u32(N as u32)).sqrt()
        }
    }

    /// Integrates to `t_end` exactly (forwards or backwards), returning the cumulative report.
    pub fn advance_to<F>(&mut self, f: &mut F, t_end: R) -> Result<OdeReport<R>, OdeError<R>>
    where
        F: FnMut(R, &[R; N]) -> [R; N],
    {
        if !t_end.is_finite() {
            return Err(OdeError::InvalidInitialState);
        }
        let span = t_end - self.t;
        if span == R::ZERO {
            return Ok(self.report);
        }
        let dir = if span > R::ZERO { R::ONE } else { -R::ONE };
        let h_min = self.opts.h_min_rel * span.abs();
        if !self.k1_valid {
            self.k1 = f(self.t, &self.y);
            self.report.evaluations += 1;
            if !all_finite(&self.k1) {
                return Err(OdeError::NonFinite { t: self.t });
            }
            self.k1_valid = true;
        }
        if self.h == R::ZERO {
            self.h = self.initial_step(span.abs());
        }
        let mut steps = 0u32;
        loop {
            let remaining = (t_end - self.t) * dir;
            if remaining <= R::ZERO {
                return Ok(self.report);
            }
            if steps >= self.opts.max_steps {
                return Err(OdeError::MaxSteps { t: self.t });
            }
            steps += 1;
            let (h, last) = trial_step(self.h.abs(), self.opts.h_max, remaining);
            let hs = h * dir;
            let t = self.t;
            let y = &self.y;
            let k1 = self.k1;
            let k2 = f(t + R::from_f64(C[0]) * hs, &combo(y, hs, &A2, &[&k1]));
            let k3 = f(t + R::from_f64(C[1]) * hs, &combo(y, hs, &A3, &[&k1, &k2]));
            let k4 = f(
                t + R::from_f64(C[2]) * hs,
                &combo(y, hs, &A4, &[&k1, &k2, &k3]),
            );
            let k5 = f(
                t + R::from_f64(C[3]) * hs,
                &combo(y, hs, &A5, &[&k1, &k2, &k3, &k4]),
            );
            let k6 = f(
                t + R::from_f64(C[4]) * hs,
                &combo(y, hs, &A6, &[&k1, &k2, &k3, &k4, &k5]),
            );
            let y_new = combo(y, hs, &B, &[&k1, &k2, &k3, &k4, &k5, &k6]);
            let t_new = if last { t_end } else { t + hs };
            let k7 = f(t_new, &y_new);
            self.report.evaluations += 6;
            let ok_vals = all_finite(&y_new) && all_finite(&k7);
            let err = if ok_vals {
                self.err_norm(&y_new, &[&k1, &k2, &k3, &k4, &k5, &k6, &k7], hs)
            } else {
                R::MAX
            };
            self.h = next_step(self.h.abs(), h, err, last);
            if err <= R::ONE {
                self.t = t_new;
                self.y = y_new;
                self.k1 = k7;
                self.report.accepted += 1;
                self.report.last_error = err;
            } else {
                self.report.rejected += 1;
                if self.h < h_min {
                    return Err(if ok_vals {
                        OdeError::StepTooSmall { t: self.t }
                    } else {
                        OdeError::NonFinite { t: self.t }
                    });
                }
            }
        }
    }

    /// Initial step: 1% of |y|/|y'| in the scaled norm, bounded by the span
    /// (a simplified Hairer-Norsett-Wanner heuristic; the controller corrects it quickly).
    fn initial_step(&self, span: R) -> R {
        let mut d0 = R::ZERO;
        let mut d1 = R::ZERO;
        for i in 0..N {
            let sc = self.opts.atol + self.opts.rtol * self.y[i].abs();
            d0 += (self.y[i] / sc).sq();
            d1 += (self.k1[i] / sc).sq();
        }
        let tiny = R::from_f64(1e-10);
        let h = if d0 > tiny && d1 > tiny {
            R::from_f64(0.01) * (d0 / d1).sqrt()
        } else {
            R::from_f64(1e-6) * span
        };
        h.min(span).max(R::from_f64(1e-9) * span)
    }
}

/// Integrates `y' = f(t, y)` from `(t0, y0)` to `t1` and returns `y(t1)` with the report.
pub fn integrate<R: Real, const N: usize, F>(
    f: &mut F,
    t0: R,
    y0: [R; N],
    t1: R,
    opts: &OdeOptions<R>,
) -> Result<([R; N], OdeReport<R>), OdeError<R>>
where
    F: FnMut(R, &[R; N]) -> [R; N],
{
    let mut s = Dopri5::new(t0, y0, *opts)?;
    let r = s.advance_to(f, t1)?;
    Ok((*s.y(), r))
}

/// The trial step of an adaptive integrator: the proposed magnitude `h` capped at `h_max`
/// (0: no cap) and cut to `remaining` if it would reach the end of the call, with whether it
/// does (the step then lands on the end exactly).
pub(crate) fn trial_step<R: Real>(h: R, h_max: R, remaining: R) -> (R, bool) {
    let h = if h_max > R::ZERO { h.min(h_max) } else { h };
    if h >= remaining {
        (remaining, true)
    } else {
        (h, false)
    }
}

/// The step proposed after a trial step of magnitude `h` with error ratio `err` (accepted when
/// `err <= 1`) by a method whose local error is O(h^5), `proposed` being the proposal that trial
/// step came from: the classic controller `h_new = h clamp(0.9 err^(-1/5), 0.2, 5)` (Hairer,
/// Norsett & Wanner, *Solving ODEs I*, sec. II.4; 5 for a zero error, 0.2 for a non-finite one),
/// never growing after a rejection, and an accepted step shortened to land on the end
/// (`last`) does not shrink the proposal. Shared by [`Dopri5`] and
/// [`Magnus4`](super::magnus::Magnus4).
pub(crate) fn next_step<R: Real>(proposed: R, h: R, err: R, last: bool) -> R {
    let fac = if err > R::ZERO && err.is_finite() {
        (R::from_f64(0.9) * err.powf(R::from_f64(-0.2)))
            .max(R::from_f64(0.2))
            .min(R::from_f64(5.0))
    } else if err == R::ZERO {
        R::from_f64(5.0)
    } else {
        R::from_f64(0.2)
    };
    if !(err <= R::ONE) {
        h * fac.min(R::ONE)
    } else if last && h * fac < proposed {
        proposed
    } else {
        h * fac
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn harmonic_oscillator_on_a_grid_forwards_and_back() {
        // y'' = -y: (cos t, -sin t). rtol 1e-10 over t in [0, 10]: global error ~ 1e-9.
        let opts = OdeOptions::new(1e-10, 1e-12);
        let mut f = |_t: f64, y: &[f64; 2]| [y[1], -y[0]];
        let mut s = Dopri5::new(0.0, [1.0, 0.0], opts).unwrap();
        for k in 1..=10 {
            let t = k as f64;
            s.advance_to(&mut f, t).unwrap();
            assert_eq!(s.t(), t);
            assert!((s.y()[0] - libm::cos(t)).abs() < 1e-8);
        }
        s.advance_to(&mut f, 0.0).unwrap();
        assert!((s.y()[0] - 1.0).abs() < 1e-8);
    }

    #[test]
    fn fifth_order_convergence_with_fixed_tolerance_ladder() {
        // Error should fall roughly like rtol: 1e-6 -> 1e-9 gives at least 100x.
        let run = |tol: f64| {
            let (y, _) = integrate(
                &mut |t: f64, y: &[f64; 1]| [y[0] * libm::cos(t)],
                0.0,
                [1.0],
                5.0,
                &OdeOptions::new(tol, tol * 1e-3),
            )
            .unwrap();
            (y[0] - libm::exp(libm::sin(5.0))).abs()
        };
        assert!(run(1e-9) * 100.0 < run(1e-6).max(1e-14));
    }

    #[test]
    fn reports_non_finite_and_blow_up() {
        // y' = y^2, y(0) = 1 blows up at t = 1.
        let r = integrate(
            &mut |_t: f64, y: &[f64; 1]| [y[0] * y[0]],
            0.0,
            [1.0],
            2.0,
            &OdeOptions::new(1e-8, 1e-10),
        );
        assert!(matches!(
            r,
            Err(OdeError::StepTooSmall { .. })
                | Err(OdeError::NonFinite { .. })
                | Err(OdeError::MaxSteps { .. })
        ));
        assert_eq!(
            Dopri5::new(0.0, [1.0f64], OdeOptions::new(-1.0, 1.0)).err(),
            Some(OdeError::InvalidOptions)
        );
    }
}
