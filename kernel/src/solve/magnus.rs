//! Fourth-order Magnus integrator with step-doubling control, for `dPhi/dt = L(t) Phi` with a
//! 4x4 complex `L(t)` (the shearing-mode propagator of [`crate::theory::stability::kelvin`]).
//!
//! # Method
//!
//! One step of size h from t (Iserles & Norsett, "On the solution of linear differential
//! equations in Lie groups", Phil. Trans. R. Soc. A 357 (1999) 983-1019; Hairer, Lubich &
//! Wanner, *Geometric Numerical Integration*, 2nd ed. (2006), sec. IV.7, the fourth-order
//! Magnus method with two Gauss points):
//!
//! ```text
//! L1 = L(t + c1 h),  L2 = L(t + c2 h),  c1,2 = 1/2 -+ sqrt(3)/6    (Gauss-Legendre nodes)
//! Omega = (h/2) (L1 + L2) + (sqrt(3)/12) h^2 [L2, L1]
//! Phi(t + h) = exp(Omega) Phi(t)
//! ```
//!
//! The local error is O(h^5), and the method is symmetric (time-reversible), so its error
//! expansion contains odd powers of h only. For the Kelvin modes L(t) is a *quadratic*
//! polynomial in t (k_y(t) = k_y0 - a k_x0 t enters L through k_y and k_y^2), so the two-point
//! Gauss rule integrates the first Magnus term `int L` exactly; the whole error comes from the
//! truncated commutator series. The exponential is formed by scaling and squaring
//! ([`super::expm`]), so stiffness (diffusion ~ k^2 in L) does not limit the step: an explicit
//! method must keep `h |lambda_max| <~ 3.3`, this one only has to resolve how fast L changes and
//! how fast the slow modes turn.
//!
//! # Step control (step doubling, Richardson)
//!
//! Each macro step h computes `Phi_c` (one step h) and `Phi_f` (two steps h/2). With local error
//! `C h^5`, `Phi_f - Phi_c = (15/16) C h^5 + O(h^7)`, so the error of `Phi_f` is estimated as
//! `|Phi_f - Phi_c|_F / 15`, measured against `atol + rtol |Phi_f|_F` (Frobenius norms: the
//! relative error of the whole propagator, which bounds that of its largest singular value, the
//! amplification). The step is accepted if that ratio `err <= 1`; the result is the
//! extrapolated `Phi_f + (Phi_f - Phi_c)/15` (local extrapolation, as Dormand-Prince propagates
//! its fifth-order solution; by symmetry this is sixth order). The next step is
//! `h * clamp(0.9 err^(-1/5), 0.2, 5)` (Hairer, Norsett & Wanner, *Solving ODEs I*, sec. II.4),
//! the controller Dormand-Prince uses too ([`super::ode`]). A step shortened to land on a
//! sample time does not shrink the proposal.
//!
//! Cost per macro step: 6 evaluations of L, 3 commutators, 3 exponentials, 3 products.

use super::complex::{commutator, mat_axpy, mat_mul, norm_frobenius, Mat4};
use super::expm::{expm, ExpmError};
use super::ode::{next_step, trial_step, OdeOptions, OdeReport};
use crate::scalar::Real;
use core::fmt;

/// Why a Magnus integration stopped.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum MagnusError<R> {
    /// Tolerances or limits not positive and finite, or a non-finite initial state or time.
    InvalidOptions,
    /// A matrix exponential failed (non-finite L or state) in the step from `t`.
    Expm {
        /// Last accepted time.
        t: R,
        /// What the exponential reported.
        error: ExpmError,
    },
    /// The step size needed fell below the minimum at `t`.
    StepTooSmall {
        /// Last accepted time.
        t: R,
    },
    /// `max_steps` macro steps did not reach the target.
    MaxSteps {
        /// Last accepted time.
        t: R,
    },
}

impl<R: Real> fmt::Display for MagnusError<R> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MagnusError::InvalidOptions => {
                f.write_str("Magnus integrator: invalid tolerances or initial state")
            }
            MagnusError::Expm { t, error } => write!(f, "Magnus step after t = {t}: {error}"),
            MagnusError::StepTooSmall { t } => {
                write!(f, "Magnus step size fell below the minimum at t = {t}")
            }
            MagnusError::MaxSteps { t } => write!(f, "Magnus step limit reached at t = {t}"),
        }
    }
}

/// The fourth-order Magnus step matrix `exp(Omega)` for `[t, t + h]` (see the module doc).
pub fn magnus4_step<R: Real, F>(l: &mut F, t: R, h: R) -> Result<Mat4<R>, ExpmError>
where
    F: FnMut(R) -> Mat4<R>,
{
    let sqrt3 = R::from_f64(3.0).sqrt();
    let d = sqrt3 / R::from_f64(6.0);
    let l1 = l(t + (R::HALF - d) * h);
    let l2 = l(t + (R::HALF + d) * h);
    let half_h = R::HALF * h;
    let omega = mat_axpy(
        &mat_axpy(&l1, R::ONE, &l2).map(|r| r.map(|z| z.scale(half_h))),
        sqrt3 / R::from_f64(12.0) * h * h,
        &commutator(&l2, &l1),
    );
    expm(&omega).map(|(e, _)| e)
}

/// An adaptive fourth-order Magnus propagator holding the current time, state and proposed step.
#[derive(Clone, Copy, Debug)]
pub struct Magnus4<R> {
    t: R,
    phi: Mat4<R>,
    h: R,
    opts: OdeOptions<R>,
    report: OdeReport<R>,
}

impl<R: Real> Magnus4<R> {
    /// A propagator at `(t0, phi0)`. Uses `rtol`, `atol`, `h_init` (0: `h_max`, or the first
    /// span if unbounded), `h_max`, `h_min_rel` and `max_steps` of `opts` as [`crate::solve::ode`]
    /// does.
    pub fn new(t0: R, phi0: Mat4<R>, opts: OdeOptions<R>) -> Result<Self, MagnusError<R>> {
        let pos = |x: R| x.is_finite() && x > R::ZERO;
        let nonneg = |x: R| x.is_finite() && x >= R::ZERO;
        let valid = pos(opts.rtol)
            && pos(opts.atol)
            && nonneg(opts.h_init)
            && nonneg(opts.h_max)
            && nonneg(opts.h_min_rel)
            && opts.max_steps > 0;
        if !(valid && t0.is_finite() && phi0.iter().flatten().all(|z| z.is_finite())) {
            return Err(MagnusError::InvalidOptions);
        }
        Ok(Self {
            t: t0,
            phi: phi0,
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
    pub fn phi(&self) -> &Mat4<R> {
        &self.phi
    }

    /// Work so far: accepted and rejected macro steps, evaluations of L, last error ratio.
    pub fn report(&self) -> OdeReport<R> {
        self.report
    }

    /// Integrates forwards to `t_end >= t` exactly, returning the cumulative report.
    pub fn advance_to<F>(&mut self, l: &mut F, t_end: R) -> Result<OdeReport<R>, MagnusError<R>>
    where
        F: FnMut(R) -> Mat4<R>,
    {
        if !(t_end.is_finite() && t_end >= self.t) {
            return Err(MagnusError::InvalidOptions);
        }
        let span = t_end - self.t;
        if span == R::ZERO {
            return Ok(self.report);
        }
        let h_min = self.opts.h_min_rel * span;
        if self.h == R::ZERO {
            self.h = if self.opts.h_max > R::ZERO {
                self.opts.h_max.min(span)
            } else {
                span
            };
        }
        let fifteenth = R::ONE / R::from_f64(15.0);
        let mut steps = 0u32;
        loop {
            let remaining = t_end - self.t;
            if remaining <= R::ZERO {
                return Ok(self.report);
            }
            if steps >= self.opts.max_steps {
                return Err(MagnusError::MaxSteps { t: self.t });
            }
            steps += 1;
            let (h, last) = trial_step(self.h, self.opts.h_max, remaining);
            let t = self.t;
            let fail = |error| MagnusError::Expm { t, error };
            let e_c = magnus4_step(l, t, h).map_err(fail)?;
            let half = R::HALF * h;
            let e_1 = magnus4_step(l, t, half).map_err(fail)?;
            let e_2 = magnus4_step(l, t + half, half).map_err(fail)?;
            self.report.evaluations += 6;
            let phi_c = mat_mul(&e_c, &self.phi);
            let phi_f = mat_mul(&e_2, &mat_mul(&e_1, &self.phi));
            let diff = mat_axpy(&phi_f, -R::ONE, &phi_c);
            let scale = self.opts.atol + self.opts.rtol * norm_frobenius(&phi_f);
            let err = norm_frobenius(&diff) * fifteenth / scale;
            self.h = next_step(self.h, h, err, last);
            if err <= R::ONE {
                self.phi = mat_axpy(&phi_f, fifteenth, &diff);
                self.t = if last { t_end } else { t + h };
                self.report.accepted += 1;
                self.report.last_error = err;
            } else {
                self.report.rejected += 1;
                if self.h < h_min {
                    return Err(MagnusError::StepTooSmall { t: self.t });
                }
            }
        }
    }
}
