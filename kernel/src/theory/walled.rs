//! Steady plane Couette flow closed by Johnson-Jackson walls: wall speed, phi, Phi, e and the
//! mean area fraction determine the stresses p, tau (nothing fitted), in contrast to
//! [`crate::theory::steady`], where p and tau are given.
//!
//! # Equations
//!
//! Steady, u_y = 0, so P_xy = tau and P_yy = p are constant (6.5), theta = p / P(nu) (6.8), and
//! with P = p(nu) of table 5.1 the energy equation and the heat flux (5.48) give, on the
//! symmetric half 0 <= y <= Delta/2 (cluster or dilute centre at y = 0),
//!
//! ```text
//! u_x' = -2 tau / (mu theta^(1/2))
//! q'   = -tau u_x' - chi0 theta^(3/2)
//! nu'  = q / (theta^(1/2) [kappa p P'(nu) / P^2 - lambda theta])
//! ```
//!
//! from nu(0) = nu0, u_x(0) = 0, q(0) = 0. The three unknowns (nu0, p, tau) are fixed by the
//! mean (2/Delta) int_0^(Delta/2) nu dy = nu_bar and the two wall conditions (8.4), (8.6) at the
//! wall y = Delta/2 moving at U (slip u_sl = u_x - U):
//!
//! ```text
//! tau = (pi/4) phi nu g theta^(1/2) u_sl,      q = -(pi/4) phi nu g theta^(1/2) u_sl^2 + (pi/4) Phi nu g theta^(3/2)
//! ```
//!
//! # Algorithm
//!
//! Shooting: the ODE by the adaptive Dormand-Prince 5(4) of [`crate::solve::ode`] (rtol 1e-12),
//! the three residuals (scaled by nu_bar, |tau| and the wall's energy fluxes) zeroed by Newton's
//! method in (nu0, ln p, ln(-tau)) with a forward-difference Jacobian and step halving. It shares
//! no code with the time-dependent solver of [`crate::theory::relax`], whose long-time state it
//! checks.

use crate::solve::ode::{Dopri5, OdeOptions};
use crate::theory::coeffs::Coefficients;
use crate::Real;
use core::fmt;
use nalgebra::{Matrix3, Vector3};

/// The walled channel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WalledCouette<R> {
    /// Transport coefficients.
    pub coeffs: Coefficients<R>,
    /// Channel height Delta.
    pub height: R,
    /// Speed U of each wall.
    pub wall_speed: R,
    /// Specularity phi (8.4).
    pub phi: R,
    /// Wall dissipation Phi (8.7).
    pub big_phi: R,
}

/// A solution.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WalledSolution<R> {
    /// nu at the centre.
    pub nu0: R,
    /// P_yy = p.
    pub p: R,
    /// P_xy = tau.
    pub tau: R,
    /// At the top wall: nu, theta, the gas's u_x, the heat flux q_y.
    pub wall: [R; 4],
    /// Newton iterations used.
    pub iterations: u32,
    /// Largest scaled residual at the end.
    pub residual: R,
}

/// Why no solution was found.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum WalledError<R> {
    /// A parameter is out of range (which).
    BadInput(&'static str),
    /// The profile left the physical range (nu outside (0, close packing), or the ODE failed)
    /// while shooting from this guess.
    Shooting {
        /// Centre nu0 tried.
        nu0: R,
        /// p tried.
        p: R,
        /// tau tried.
        tau: R,
    },
    /// Newton's method did not converge.
    NoConvergence {
        /// Largest scaled residual reached.
        residual: R,
    },
}

impl<R: Real> fmt::Display for WalledError<R> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            WalledError::BadInput(w) => write!(f, "walled Couette flow: {w}"),
            WalledError::Shooting { nu0, p, tau } => write!(
                f,
                "shooting from nu0 = {:.6}, p = {:.4e}, tau = {:.4e} left the physical range",
                nu0.to_f64(),
                p.to_f64(),
                tau.to_f64()
            ),
            WalledError::NoConvergence { residual } => write!(
                f,
                "no steady solution found: Newton stopped at a scaled residual {:.3e}",
                residual.to_f64()
            ),
        }
    }
}

impl<R: Real> WalledCouette<R> {
    fn rhs(&self, p: R, tau: R, s: &[R; 4]) -> [R; 4] {
        let [nu, _, q, _] = *s;
        let t = self.coeffs.values(nu);
        let th = p / t.p;
        let sq = th.sqrt();
        let ux_d = -R::TWO * tau / (t.mu * sq);
        let qd = -tau * ux_d - t.chi0 * th * sq;
        let den = sq * (t.kappa * p * t.dp / (t.p * t.p) - t.lambda * th);
        [q / den, ux_d, qd, nu]
    }

    /// (nu, u_x, q, int nu) at y from the centre state (nu0, 0, 0, 0).
    fn shoot(&self, nu0: R, p: R, tau: R, y: R) -> Result<[R; 4], WalledError<R>> {
        let bad = WalledError::Shooting { nu0, p, tau };
        let mut opts = OdeOptions::new(R::from_f64(1e-12), R::from_f64(1e-14));
        // A profile across half a channel takes hundreds of steps; a shot that creeps toward
        // the pole of g is a failed shot, not worth 100,000 of them.
        opts.max_steps = 20_000;
        let mut ode =
            Dopri5::new(R::ZERO, [nu0, R::ZERO, R::ZERO, R::ZERO], opts).map_err(|_| bad)?;
        let packing = self.coeffs.max_density();
        let mut f = |_y: R, s: &[R; 4]| {
            if s[0] > R::ZERO && s[0] < packing {
                self.rhs(p, tau, s)
            } else {
                [R::MAX * R::TWO; 4]
            }
        };
        ode.advance_to(&mut f, y).map_err(|_| bad)?;
        let s = *ode.y();
        if s[0] > R::ZERO && s[0] < packing && s.iter().all(|v| v.is_finite()) {
            Ok(s)
        } else {
            Err(bad)
        }
    }

    /// The three scaled residuals at (nu0, p, tau), and the wall state.
    fn residuals(&self, nu_bar: R, x: [R; 3]) -> Result<([R; 3], [R; 4]), WalledError<R>> {
        let [nu0, lp, lt] = x;
        let (p, tau) = (lp.exp(), -lt.exp());
        let half = self.height * R::HALF;
        let [nu, ux, q, m] = self.shoot(nu0, p, tau, half)?;
        let t = self.coeffs.values(nu);
        let th = p / t.p;
        let sq = th.sqrt();
        let quarter_pi = R::PI * R::from_f64(0.25);
        let slip = ux - self.wall_speed;
        let cf = quarter_pi * self.phi * nu * t.g * sq;
        let heat_in = cf * slip * slip;
        let loss = quarter_pi * self.big_phi * nu * t.g * th * sq;
        let r = [
            (m / half - nu_bar) / nu_bar,
            (tau - cf * slip) / tau.abs(),
            (q - (loss - heat_in)) / (heat_in + loss + q.abs()),
        ];
        Ok((r, [nu, th, ux, q]))
    }

    /// Solves for the steady state of mean `nu_bar`, starting Newton from `guess` = (nu0, p,
    /// tau) (tau < 0).
    pub fn solve(&self, nu_bar: R, guess: [R; 3]) -> Result<WalledSolution<R>, WalledError<R>> {
        let pos = |v: R| v.is_finite() && v > R::ZERO;
        if !(pos(self.height) && pos(self.wall_speed) && self.phi >= R::ZERO && pos(self.big_phi)) {
            return Err(WalledError::BadInput(
                "height and wall speed positive, phi >= 0 and Phi > 0",
            ));
        }
        if !(pos(nu_bar) && nu_bar < self.coeffs.max_density()) {
            return Err(WalledError::BadInput(
                "nu_bar must lie in (0, close packing)",
            ));
        }
        let [g0, gp, gt] = guess;
        if !(pos(g0) && pos(gp) && gt < R::ZERO && gt.is_finite()) {
            return Err(WalledError::BadInput("guess needs nu0 > 0, p > 0, tau < 0"));
        }
        let mut x = [g0, gp.ln(), (-gt).ln()];
        let norm = |r: &[R; 3]| r.iter().fold(R::ZERO, |m, v| m.max(v.abs()));
        let (mut r, mut wall) = self.residuals(nu_bar, x)?;
        let tol = R::from_f64(1e-11);
        for it in 0..60u32 {
            if norm(&r) < tol {
                return Ok(self.solution(x, wall, it, norm(&r)));
            }
            // The Newton direction needs no more than f64 (nalgebra's LU wants a RealField).
            let mut jac = Matrix3::<f64>::zeros();
            for j in 0..3 {
                let h = R::from_f64(1e-7) * (R::ONE + x[j].abs());
                let mut xp = x;
                xp[j] += h;
                let (rp, _) = self.residuals(nu_bar, xp)?;
                for i in 0..3 {
                    jac[(i, j)] = ((rp[i] - r[i]) / h).to_f64();
                }
            }
            let rhs = Vector3::new(-r[0].to_f64(), -r[1].to_f64(), -r[2].to_f64());
            let Some(d) = jac.lu().solve(&rhs) else {
                return Err(WalledError::NoConvergence { residual: norm(&r) });
            };
            let dx = [R::from_f64(d[0]), R::from_f64(d[1]), R::from_f64(d[2])];
            // Step halving until the residual falls (or the shot stays physical).
            let mut lam = R::ONE;
            let mut accepted = false;
            for _ in 0..30 {
                let xt = [x[0] + lam * dx[0], x[1] + lam * dx[1], x[2] + lam * dx[2]];
                if let Ok((rt, wt)) = self.residuals(nu_bar, xt) {
                    if norm(&rt) < norm(&r) {
                        (x, r, wall) = (xt, rt, wt);
                        accepted = true;
                        break;
                    }
                }
                lam *= R::HALF;
            }
            if !accepted {
                return Err(WalledError::NoConvergence { residual: norm(&r) });
            }
        }
        if norm(&r) < tol {
            Ok(self.solution(x, wall, 60, norm(&r)))
        } else {
            Err(WalledError::NoConvergence { residual: norm(&r) })
        }
    }

    fn solution(&self, x: [R; 3], wall: [R; 4], iterations: u32, residual: R) -> WalledSolution<R> {
        WalledSolution {
            nu0: x[0],
            p: x[1].exp(),
            tau: -x[2].exp(),
            wall,
            iterations,
            residual,
        }
    }

    /// The solution's (nu, theta, u_x) at heights `y` (any order, |y| <= Delta/2; u_x odd,
    /// the others even in y) into the caller's slices.
    pub fn fill(
        &self,
        s: &WalledSolution<R>,
        y: &[R],
        nu: &mut [R],
        theta: &mut [R],
        ux: &mut [R],
    ) -> Result<(), WalledError<R>> {
        if nu.len() != y.len() || theta.len() != y.len() || ux.len() != y.len() {
            return Err(WalledError::BadInput("output slices must match y"));
        }
        for (k, &yk) in y.iter().enumerate() {
            let st = self.shoot(s.nu0, s.p, s.tau, yk.abs())?;
            let pn = self.coeffs.values(st[0]).p;
            nu[k] = st[0];
            theta[k] = s.p / pn;
            ux[k] = if yk < R::ZERO { -st[1] } else { st[1] };
        }
        Ok(())
    }
}
