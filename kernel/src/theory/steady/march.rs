//! The quadrature march of (6.17)-(6.20): Gauss-Legendre panels in s = sqrt(nu0 - nu), then in
//! nu, to the wall (module doc of [`super`]).

use super::*;

impl<R: Real> Couette<R> {
    /// Integrates one panel in the variable `var` from `a` to `b` (for [`Var::Nu`] `b < a`).
    pub(super) fn panel_nodes(
        &self,
        nu0: R,
        var: Var,
        a: R,
        b: R,
        acc: Acc<R>,
    ) -> Result<PanelOut<R>, SteadyError<R>> {
        let x = self.quad.nodes(a, b);
        let mut di = [R::ZERO; M];
        let mut loc = [Local {
            f: R::ZERO,
            g: R::ZERO,
            dudy: R::ZERO,
            theta: R::ZERO,
        }; M];
        let mut nus = [R::ZERO; M];
        let mut jac = [R::ZERO; M];
        for k in 0..M {
            // nu(x) and -dnu/dx.
            (nus[k], jac[k]) = var.map(nu0, x[k]);
            loc[k] = self.local(nus[k]);
            di[k] = -jac[k] * loc[k].f * loc[k].g;
        }
        let run = self.quad.running(a, b, &di);
        let mut dyds = [R::ZERO; M];
        let mut dmds = [R::ZERO; M];
        let mut duds = [R::ZERO; M];
        for k in 0..M {
            let i = acc.i + run[k];
            if i.partial_cmp(&R::ZERO) != Some(core::cmp::Ordering::Greater) {
                return Err(SteadyError::TurningPoint {
                    nu: nus[k],
                    y: acc.y,
                });
            }
            dyds[k] = jac[k] * loc[k].f / (R::TWO * i).sqrt();
            dmds[k] = nus[k] * dyds[k];
            duds[k] = loc[k].dudy * dyds[k];
        }
        let end = Acc {
            i: acc.i + self.quad.integral(a, b, &di),
            y: acc.y + self.quad.integral(a, b, &dyds),
            m: acc.m + self.quad.integral(a, b, &dmds),
            u: acc.u + self.quad.integral(a, b, &duds),
        };
        if !(end.i > R::ZERO && end.y.is_finite()) {
            return Err(SteadyError::TurningPoint {
                nu: var.map(nu0, b).0,
                y: acc.y,
            });
        }
        Ok((dyds, duds, end))
    }

    pub(super) fn check_centre(&self, nu0: R) -> Result<(), SteadyError<R>> {
        if !(nu0.is_finite() && nu0 > R::ZERO && nu0 <= self.c.max_density()) {
            return Err(SteadyError::Coefficients(CoeffError::DensityOutOfRange));
        }
        if self.c.e() >= R::ONE {
            return Err(SteadyError::ElasticLimit);
        }
        if self.local(nu0).g >= R::ZERO {
            return Err(SteadyError::ShearTooStrong {
                eps: self.eps,
                eps_max: self.critical_eps(nu0),
            });
        }
        Ok(())
    }

    /// Marches the quadrature from the centre to the wall, calling `visit` on every panel.
    pub(super) fn march<V: FnMut(&Panel<R>)>(
        &self,
        nu0: R,
        visit: &mut V,
    ) -> Result<HalfProfile<R>, SteadyError<R>> {
        self.check_centre(nu0)?;
        let ratio = R::from_f64(PANEL_RATIO);
        let mut acc = Acc {
            i: R::ZERO,
            y: R::ZERO,
            m: R::ZERO,
            u: R::ZERO,
        };
        let mut var = Var::S;
        let mut a = R::ZERO;
        let mut evals = 0u32;
        for _ in 0..MAX_PANELS {
            let b = match var {
                Var::S => {
                    let dist = (nu0.sqrt() - a).min((a * a + R::ONE - nu0).sqrt());
                    a + ratio * dist
                }
                Var::Nu => a - ratio * a.min(R::ONE - a),
            };
            let (dyds, duds, end) = self.panel_nodes(nu0, var, a, b, acc)?;
            evals += M as u32;
            if end.y >= self.half {
                let (xw, dyds_w, duds_w, end_w, ev) =
                    self.locate_wall(nu0, var, a, b, acc, end.y)?;
                evals += ev;
                visit(&Panel {
                    var,
                    a,
                    b: xw,
                    y_a: acc.y,
                    u_a: acc.u,
                    y_b: end_w.y,
                    dyds: dyds_w,
                    duds: duds_w,
                });
                return Ok(HalfProfile {
                    nu0,
                    nu_wall: var.map(nu0, xw).0,
                    mean: end_w.m / end_w.y,
                    u_wall: end_w.u,
                    evaluations: evals,
                });
            }
            visit(&Panel {
                var,
                a,
                b,
                y_a: acc.y,
                u_a: acc.u,
                y_b: end.y,
                dyds,
                duds,
            });
            acc = end;
            a = b;
            // Beyond nu0/2, march in nu itself: nu = nu0 - s^2 would lose the relative precision
            // of a dilute nu to cancellation (nu0/nu digits).
            if var == Var::S && a * a >= nu0 * R::HALF {
                var = Var::Nu;
                a = nu0 - a * a;
            }
        }
        Err(SteadyError::PanelLimit)
    }

    /// Newton (safeguarded by bisection) for the s where y(s) = Delta/2 in the panel [a, b],
    /// each iterate integrating the partial panel [a, s] afresh.
    #[allow(clippy::type_complexity)]
    pub(super) fn locate_wall(
        &self,
        nu0: R,
        var: Var,
        a: R,
        b: R,
        acc: Acc<R>,
        y_b: R,
    ) -> Result<(R, [R; M], [R; M], Acc<R>, u32), SteadyError<R>> {
        // Work in t in [0, 1] along the panel, x = a + t (b - a), so both directions look alike.
        let (mut lo, mut hi) = (R::ZERO, R::ONE);
        let mut t = (self.half - acc.y) / (y_b - acc.y);
        let tol = R::from_f64(1e-14) * self.half;
        let mut evals = 0u32;
        let mut best = None;
        for _ in 0..60 {
            let s = a + t * (b - a);
            let (dyds, duds, end) = self.panel_nodes(nu0, var, a, s, acc)?;
            let (nu, jac) = var.map(nu0, s);
            let loc = self.local(nu);
            evals += M as u32 + 1;
            let r = end.y - self.half;
            best = Some((s, dyds, duds, end));
            if r.abs() <= tol {
                break;
            }
            if r > R::ZERO {
                hi = t;
            } else {
                lo = t;
            }
            let slope = jac * loc.f / (R::TWO * end.i).sqrt() * (b - a);
            let newton = t - r / slope;
            t = if newton > lo && newton < hi && slope.is_finite() {
                newton
            } else {
                (lo + hi) * R::HALF
            };
            if hi - lo <= R::EPSILON {
                break;
            }
        }
        match best {
            Some((s, dyds, duds, end)) => Ok((s, dyds, duds, end, evals)),
            None => Err(SteadyError::PanelLimit),
        }
    }

    /// The half-channel profile from centre value `nu0` by the chosen method.
    pub fn profile(&self, nu0: R, method: Method) -> Result<HalfProfile<R>, SteadyError<R>> {
        match method {
            Method::Quadrature => self.march(nu0, &mut |_| {}),
            Method::Shooting => self.shoot(nu0, &[], &mut [], &mut [], &mut []),
        }
    }
}
