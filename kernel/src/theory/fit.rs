//! Least-squares fit of the steady Couette solution to a measured profile (thesis sec. 6.2).
//!
//! The thesis treats p and tau as fitting parameters (p = 0.10, tau = -0.0017 for nu_bar = 0.12).
//! Given measured nu, theta and u_x at points y, this module finds the (p, tau), and optionally
//! e, minimising
//!
//! ```text
//! S = w_nu sum (nu - nu_m)^2 + w_theta sum (theta - theta_m)^2 + w_u sum (u_x - u_m)^2
//! ```
//!
//! with default weights `w = 1 / sum field_m^2` (each field's relative misfit counts equally).
//! The model is separable (see [`crate::theory::steady`]): at fixed eps = (tau/p)^2 the density
//! profile is fixed, theta = p theta_1 and u_x = sqrt(p) u_1 with theta_1, u_1 the p = 1
//! solution. So the inner minimisation over q = sqrt(p) is a cubic
//! `2 A q^3 + (C - 2 B) q - D = 0` (A = w_theta sum theta_1^2, B = w_theta sum theta_1 theta_m,
//! C = w_u sum u_1^2, D = w_u sum u_1 u_m) solved without any further steady solve, and the
//! outer minimisation over log eps is a coarse scan plus golden-section refinement. A fit of e
//! wraps a golden-section search over e around that.
//!
//! The sign of tau follows the measured shear: u_x increasing with y means tau < 0.

use crate::solve::root::brent;
use crate::theory::coeffs::{CoefficientSet, Coefficients};
use crate::theory::steady::{Couette, Method, SteadyError, SteadySolution};
use crate::Real;
use core::fmt;

/// A measured steady profile (all slices of equal length, y inside the channel).
#[derive(Clone, Copy, Debug)]
pub struct Measured<'a, R> {
    /// Positions.
    pub y: &'a [R],
    /// Area fraction.
    pub nu: &'a [R],
    /// Granular temperature theta = <|c - u|^2>.
    pub theta: &'a [R],
    /// Shear velocity.
    pub ux: &'a [R],
}

/// Options of the fit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FitOptions<R> {
    /// Channel mean nu_bar imposed on the model (6.21).
    pub nu_bar: R,
    /// Channel height Delta.
    pub height: R,
    /// Weights (nu, theta, u_x); `None`: 1 / sum of the squared measured field.
    pub weights: Option<[R; 3]>,
    /// Range of eps = (tau/p)^2 searched (default 1e-8 .. 0.5: the corrected set's steady
    /// solutions reach eps ~ 0.25 at e = 0.5, twice the printed set's, whose stop below 0.1).
    pub eps_range: (R, R),
    /// Points of the coarse log-eps scan before the golden-section refinement (default 24).
    pub eps_scan: u32,
    /// Fit e as well, within this range; `None` keeps the given e.
    pub e_range: Option<(R, R)>,
    /// Relative tolerance on log eps and on e (default 1e-6).
    pub tol: R,
    /// Transport coefficients (default corrected).
    pub set: CoefficientSet,
}

impl<R: Real> FitOptions<R> {
    /// Defaults for a channel of height `height` with mean `nu_bar`.
    pub fn new(nu_bar: R, height: R) -> Self {
        FitOptions {
            nu_bar,
            height,
            weights: None,
            eps_range: (R::from_f64(1e-8), R::from_f64(0.5)),
            eps_scan: 24,
            e_range: None,
            tol: R::from_f64(1e-6),
            set: CoefficientSet::Corrected,
        }
    }
}

/// The best fit and its status.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fit<R> {
    /// Normal stress p.
    pub p: R,
    /// Shear stress tau.
    pub tau: R,
    /// Restitution used (fitted when asked).
    pub e: R,
    /// eps = (tau/p)^2.
    pub eps: R,
    /// sqrt(S / 3): with the default weights, the RMS relative misfit per field.
    pub residual: R,
    /// RMS misfit of nu, theta and u_x separately (unweighted).
    pub rms: [R; 3],
    /// Steady solves used.
    pub solves: u32,
    /// The steady solution at the fit (p, tau).
    pub solution: SteadySolution<R>,
}

/// Why a fit failed.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum FitError<R> {
    /// Slices of different lengths, fewer than 3 points, or non-finite values.
    BadData,
    /// Invalid options (ranges empty or not positive).
    BadOptions,
    /// Scratch slices shorter than the data.
    ScratchTooSmall,
    /// The measured u_x shows no shear (cannot tell the sign of tau).
    NoShear,
    /// No eps in the range gave a steady solution; the last error.
    NoSolution(SteadyError<R>),
}

impl<R: Real> fmt::Display for FitError<R> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FitError::BadData => f.write_str(
                "measured profile: slices must have equal length (>= 3) and finite values",
            ),
            FitError::BadOptions => f.write_str("fit options: ranges must be positive and ordered"),
            FitError::ScratchTooSmall => f.write_str("fit scratch slices shorter than the data"),
            FitError::NoShear => f.write_str("measured u_x shows no shear: sign of tau unknown"),
            FitError::NoSolution(e) => write!(f, "no steady solution in the fit range: {e}"),
        }
    }
}

/// Caller-provided scratch for the model profile (each of at least the data length).
pub struct FitScratch<'a, R> {
    /// Model nu.
    pub nu: &'a mut [R],
    /// Model theta at p = 1.
    pub theta: &'a mut [R],
    /// Model u_x at p = 1.
    pub ux: &'a mut [R],
}

struct Eval<R> {
    s: R,
    q: R,
}

/// Fits (p, tau) (and e when `opts.e_range` is set) to `m`, starting from restitution `e`.
pub fn fit<R: Real>(
    e: R,
    m: &Measured<'_, R>,
    opts: &FitOptions<R>,
    scratch: &mut FitScratch<'_, R>,
) -> Result<Fit<R>, FitError<R>> {
    let n = m.y.len();
    if n < 3 || m.nu.len() != n || m.theta.len() != n || m.ux.len() != n {
        return Err(FitError::BadData);
    }
    let all_finite = |v: &[R]| v.iter().all(|x| x.is_finite());
    if !(all_finite(m.y) && all_finite(m.nu) && all_finite(m.theta) && all_finite(m.ux)) {
        return Err(FitError::BadData);
    }
    if scratch.nu.len() < n || scratch.theta.len() < n || scratch.ux.len() < n {
        return Err(FitError::ScratchTooSmall);
    }
    let (elo, ehi) = opts.eps_range;
    if !(elo > R::ZERO && ehi > elo && opts.tol > R::ZERO && ehi.is_finite() && opts.eps_scan >= 2)
    {
        return Err(FitError::BadOptions);
    }
    let sum_sq = |v: &[R]| v.iter().fold(R::ZERO, |a, x| a + *x * *x);
    let w = match opts.weights {
        Some(w) => w,
        None => {
            let mut w = [sum_sq(m.nu), sum_sq(m.theta), sum_sq(m.ux)];
            for x in w.iter_mut() {
                *x = if *x > R::ZERO { R::ONE / *x } else { R::ZERO };
            }
            w
        }
    };
    // Sign of the shear from the correlation of u_x with y.
    let corr =
        m.y.iter()
            .zip(m.ux.iter())
            .fold(R::ZERO, |a, (y, u)| a + *y * *u);
    if corr == R::ZERO {
        return Err(FitError::NoShear);
    }
    let tau_sign = if corr > R::ZERO { -R::ONE } else { R::ONE };
    let mut solves = 0u32;
    let mut last_err = SteadyError::NoConvergence { residual: R::MAX };
    let ctx = Ctx {
        m,
        opts,
        w,
        tau_sign,
        n,
    };
    let (e_best, le_best, best) = match opts.e_range {
        None => {
            let (le, ev) = ctx.fit_eps(e, scratch, &mut solves, &mut last_err)?;
            (e, le, ev)
        }
        Some((lo, hi)) => {
            if !(lo >= R::ZERO && hi <= R::ONE && hi > lo) {
                return Err(FitError::BadOptions);
            }
            let mut f = |e: R, scratch: &mut FitScratch<'_, R>| {
                ctx.fit_eps(e, scratch, &mut solves, &mut last_err).ok()
            };
            golden(lo, hi, opts.tol, scratch, &mut f)?
        }
    };
    // Final profile at the best point for the per-field RMS.
    let eps = le_best.exp();
    let c = Coefficients::new(e_best, opts.set).map_err(|e| FitError::NoSolution(e.into()))?;
    let p = best.q * best.q;
    let tau = tau_sign * eps.sqrt() * p;
    let prob = Couette::new(c, p, tau, opts.height).map_err(FitError::NoSolution)?;
    // The inner solves ran at p = 1 (same density profile); solve once more at the fitted
    // stresses so that the returned solution's u_x at the wall is the fitted one.
    let sol = prob
        .solve(opts.nu_bar, Method::Quadrature, R::from_f64(1e-12))
        .map_err(FitError::NoSolution)?;
    prob.fill(
        &sol,
        m.y,
        &mut scratch.nu[..n],
        &mut scratch.theta[..n],
        &mut scratch.ux[..n],
    )
    .map_err(FitError::NoSolution)?;
    let rms = |a: &[R], b: &[R]| {
        (a.iter()
            .zip(b.iter())
            .fold(R::ZERO, |s, (x, y)| s + (*x - *y).sq())
            / R::from_u32(n as u32))
        .sqrt()
    };
    Ok(Fit {
        p,
        tau,
        e: e_best,
        eps,
        residual: (best.s / R::from_f64(3.0)).sqrt(),
        rms: [
            rms(&scratch.nu[..n], m.nu),
            rms(&scratch.theta[..n], m.theta),
            rms(&scratch.ux[..n], m.ux),
        ],
        solves: solves + 2,
        solution: sol,
    })
}

struct Ctx<'m, 'a, R> {
    m: &'m Measured<'a, R>,
    opts: &'m FitOptions<R>,
    w: [R; 3],
    tau_sign: R,
    n: usize,
}

impl<R: Real> Ctx<'_, '_, R> {
    /// min over p of S at fixed (e, eps).
    fn at(
        &self,
        e: R,
        eps: R,
        scratch: &mut FitScratch<'_, R>,
        solves: &mut u32,
    ) -> Result<Eval<R>, SteadyError<R>> {
        let c = Coefficients::new(e, self.opts.set)?;
        let prob = Couette::new(c, R::ONE, self.tau_sign * eps.sqrt(), self.opts.height)?;
        *solves += 1;
        let sol = prob.solve(self.opts.nu_bar, Method::Quadrature, R::from_f64(1e-12))?;
        let n = self.n;
        prob.fill(
            &sol,
            self.m.y,
            &mut scratch.nu[..n],
            &mut scratch.theta[..n],
            &mut scratch.ux[..n],
        )?;
        let [wn, wt, wu] = self.w;
        let (mut sn, mut a, mut b, mut cc, mut d) = (R::ZERO, R::ZERO, R::ZERO, R::ZERO, R::ZERO);
        let model = || {
            scratch.nu[..n]
                .iter()
                .zip(scratch.theta[..n].iter())
                .zip(scratch.ux[..n].iter())
        };
        let data = || {
            self.m
                .nu
                .iter()
                .zip(self.m.theta.iter())
                .zip(self.m.ux.iter())
        };
        for (((mn, mt), mu), ((dn, dt), du)) in model().zip(data()) {
            sn += (*mn - *dn).sq();
            a += mt.sq();
            b += *mt * *dt;
            cc += mu.sq();
            d += *mu * *du;
        }
        let (a, b, cc, d) = (wt * a, wt * b, wu * cc, wu * d);
        let s_of = |q: R| {
            let mut s = wn * sn;
            for (((_, mt), mu), ((_, dt), du)) in model().zip(data()) {
                s += wt * (q * q * *mt - *dt).sq() + wu * (q * *mu - *du).sq();
            }
            s
        };
        // Stationary points of S(q): 2 A q^3 + (C - 2B) q - D = 0, q > 0.
        let h = |q: R| -> Result<R, ()> { Ok(R::TWO * a * q * q * q + (cc - R::TWO * b) * q - d) };
        let mut q_hi = R::ONE;
        if a > R::ZERO {
            q_hi = q_hi.max(R::TWO * (b.abs() / a).sqrt());
        }
        if cc > R::ZERO {
            q_hi = q_hi.max(R::TWO * d.abs() / cc);
        }
        let mut best_q = q_hi;
        let mut best_s = s_of(q_hi);
        let steps = 64u32;
        let mut q0 = R::ZERO;
        let mut h0 = -d;
        for k in 1..=steps {
            let q1 = q_hi * R::from_u32(k) / R::from_u32(steps);
            let h1 = h(q1).unwrap_or(R::ZERO);
            if (h0 <= R::ZERO) != (h1 <= R::ZERO) {
                let mut hf = h;
                if let Ok(r) = brent(&mut hf, q0, q1, R::EPSILON * q1, R::ZERO, 100) {
                    let s = s_of(r.x);
                    if s < best_s && r.x > R::ZERO {
                        best_s = s;
                        best_q = r.x;
                    }
                }
            }
            q0 = q1;
            h0 = h1;
        }
        Ok(Eval {
            s: best_s,
            q: best_q,
        })
    }

    /// Best log eps at fixed e: coarse scan, then golden section between the neighbours.
    fn fit_eps(
        &self,
        e: R,
        scratch: &mut FitScratch<'_, R>,
        solves: &mut u32,
        last_err: &mut SteadyError<R>,
    ) -> Result<(R, Eval<R>), FitError<R>> {
        let (elo, ehi) = self.opts.eps_range;
        let (llo, lhi) = (elo.ln(), ehi.ln());
        let mut coarse = self.opts.eps_scan.max(2);
        let mut best: Option<(u32, Eval<R>)> = None;
        // A band of solutions narrower than the scan's step is found by halving the step, up
        // to three times, before the fit gives up at this e.
        for _ in 0..4 {
            for k in 0..=coarse {
                let le = llo + (lhi - llo) * R::from_u32(k) / R::from_u32(coarse);
                match self.at(e, le.exp(), scratch, solves) {
                    Ok(ev) => {
                        if best.as_ref().is_none_or(|(_, b)| ev.s < b.s) {
                            best = Some((k, ev));
                        }
                    }
                    Err(err) => *last_err = err,
                }
            }
            if best.is_some() {
                break;
            }
            coarse *= 2;
        }
        let (k, ev) = best.ok_or(FitError::NoSolution(*last_err))?;
        let step = (lhi - llo) / R::from_u32(coarse);
        let a = llo + step * R::from_u32(k.saturating_sub(1));
        let b = (llo + step * R::from_u32(k + 1)).min(lhi);
        let mut f =
            |le: R, scratch: &mut FitScratch<'_, R>| self.at(e, le.exp(), scratch, solves).ok();
        let (le, _, ev2) = golden(a, b, self.opts.tol, scratch, &mut |le, s| {
            f(le, s).map(|ev| (le, ev))
        })
        .unwrap_or((llo + step * R::from_u32(k), R::ZERO, ev));
        Ok((le, ev2))
    }
}

/// Golden-section minimisation of `f(x).s` over [a, b] to |b - a| <= tol (|a| + |b|)/2 + tol;
/// points where `f` is `None` count as +infinity. Returns (x, inner, eval) of the best point.
fn golden<R: Real, T: Copy, F>(
    a: R,
    b: R,
    tol: R,
    scratch: &mut FitScratch<'_, R>,
    f: &mut F,
) -> Result<(R, T, Eval<R>), FitError<R>>
where
    F: FnMut(R, &mut FitScratch<'_, R>) -> Option<(T, Eval<R>)>,
{
    let g = R::from_f64(0.381_966_011_250_105_1);
    let (mut a, mut b) = (a, b);
    let mut x1 = a + g * (b - a);
    let mut x2 = b - g * (b - a);
    let mut f1 = f(x1, scratch);
    let mut f2 = f(x2, scratch);
    let val = |v: &Option<(T, Eval<R>)>| v.as_ref().map_or(R::MAX, |(_, e)| e.s);
    for _ in 0..200 {
        if (b - a).abs() <= tol * (a.abs() + b.abs()) * R::HALF + tol {
            break;
        }
        if val(&f1) <= val(&f2) {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = a + g * (b - a);
            f1 = f(x1, scratch);
        } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = b - g * (b - a);
            f2 = f(x2, scratch);
        }
    }
    let (x, v) = if val(&f1) <= val(&f2) {
        (x1, f1)
    } else {
        (x2, f2)
    };
    match v {
        Some((t, ev)) => Ok((x, t, ev)),
        None => Err(FitError::NoSolution(SteadyError::NoConvergence {
            residual: R::MAX,
        })),
    }
}
