//! Shooting (the independent check), the mean constraint (6.21) and output on a grid (module
//! doc of [`super`]).

use super::*;

impl<R: Real> Couette<R> {
    /// Shooting: (nu, F nu', u_x, int nu dy)' = (w/F, G, u', nu) from (nu0, 0, 0, 0) at y = 0;
    /// fills the grid points (ascending) on the way when the slices are non-empty.
    pub(super) fn shoot(
        &self,
        nu0: R,
        y: &[R],
        nu: &mut [R],
        theta: &mut [R],
        ux: &mut [R],
    ) -> Result<HalfProfile<R>, SteadyError<R>> {
        self.check_centre(nu0)?;
        let mut rhs = |_t: R, s: &[R; 4]| {
            let l = self.local(s[0]);
            [s[1] / l.f, l.g, l.dudy, s[0]]
        };
        let mut opts = OdeOptions::new(self.ode_tol, self.ode_tol * R::from_f64(1e-3));
        opts.h_max = self.half * R::from_f64(0.05);
        let mut st = Dopri5::new(R::ZERO, [nu0, R::ZERO, R::ZERO, R::ZERO], opts)
            .map_err(SteadyError::Ode)?;
        // Grid points by increasing |y|: the y >= 0 ones forwards, then the y < 0 ones backwards.
        let n = y.len();
        let first_pos = y.iter().position(|v| *v >= R::ZERO).unwrap_or(n);
        // Merge the two monotone sequences of |y|.
        let mut pos = first_pos;
        let mut neg = first_pos;
        let mut next = || -> Option<usize> {
            let take_pos = match (y.get(pos), neg.checked_sub(1).and_then(|i| y.get(i))) {
                (Some(a), Some(b)) => *a <= -*b,
                (Some(_), None) => true,
                _ => false,
            };
            if take_pos {
                pos += 1;
                Some(pos - 1)
            } else if neg > 0 {
                neg -= 1;
                Some(neg)
            } else {
                None
            }
        };
        while let Some(k) = next() {
            let Some(&yk) = y.get(k) else { break };
            let ay = yk.abs();
            st.advance_to(&mut rhs, ay).map_err(SteadyError::Ode)?;
            let s = st.y();
            if s[1] > R::ZERO {
                return Err(SteadyError::TurningPoint { nu: s[0], y: ay });
            }
            let sign = if yk < R::ZERO { -R::ONE } else { R::ONE };
            if let (Some(nk), Some(tk), Some(uk)) = (nu.get_mut(k), theta.get_mut(k), ux.get_mut(k))
            {
                *nk = s[0];
                *tk = self.p / self.c.p(s[0]).v;
                *uk = sign * s[2];
            }
        }
        let r = st
            .advance_to(&mut rhs, self.half)
            .map_err(SteadyError::Ode)?;
        let s = *st.y();
        if s[1] > R::ZERO {
            return Err(SteadyError::TurningPoint {
                nu: s[0],
                y: self.half,
            });
        }
        Ok(HalfProfile {
            nu0,
            nu_wall: s[0],
            mean: s[3] / self.half,
            u_wall: s[2],
            evaluations: r.evaluations,
        })
    }

    /// Iterates nu(0) until the channel mean equals `nu_bar` to `tol` (6.21).
    ///
    /// The thesis's fit with rotation (sec. 6.2): e_eff = 0.798, p = 0.10, tau = -0.0017,
    /// nu_bar = 0.12, Delta = 180:
    ///
    /// ```
    /// use granshear_kernel::theory::coeffs::{CoefficientSet, Coefficients};
    /// use granshear_kernel::theory::steady::{Couette, Method};
    /// let c = Coefficients::with_rotation(0.85f64, 0.2, CoefficientSet::Printed).unwrap();
    /// let prob = Couette::new(c, 0.10, -0.0017, 180.0).unwrap();
    /// let sol = prob.solve(0.12, Method::Quadrature, 1e-12).unwrap();
    /// assert!((sol.profile.nu0 - 0.871939).abs() < 1e-6);
    /// assert!((sol.profile.nu_wall - 0.010909).abs() < 1e-6);
    /// assert!(sol.mean_residual.abs() < 1e-12);
    /// let y = [-90.0, 0.0, 45.0, 90.0];
    /// let (mut nu, mut theta, mut ux) = ([0.0; 4], [0.0; 4], [0.0; 4]);
    /// prob.fill(&sol, &y, &mut nu, &mut theta, &mut ux).unwrap();
    /// assert!((ux[3] - 0.486800).abs() < 1e-6 && ux[0] == -ux[3]);
    /// assert!((theta[1] - 3.8147e-3).abs() < 1e-7); // p / p(nu0): cold at the centre
    /// ```
    pub fn solve(
        &self,
        nu_bar: R,
        method: Method,
        tol: R,
    ) -> Result<SteadySolution<R>, SteadyError<R>> {
        if !(nu_bar.is_finite() && nu_bar > R::ZERO && nu_bar < self.c.max_density()) {
            return Err(SteadyError::InvalidMeanDensity);
        }
        if self.c.e() >= R::ONE {
            return Err(SteadyError::ElasticLimit);
        }
        // The densest admissible centre: close packing, or just below the pole of a radial
        // distribution that diverges there.
        let cp = match self.c.radial() {
            Radial::Henderson => R::from_f64(CLOSE_PACKING),
            Radial::Torquato => self.c.max_density() * (R::ONE - R::from_f64(1e-9)),
        };
        let mut evaluations = 0u32;
        let mut iterations = 0u32;
        let mut mean_of = |nu0: R| -> Result<R, SteadyError<R>> {
            let h = self.profile(nu0, method)?;
            evaluations += h.evaluations;
            iterations += 1;
            Ok(h.mean - nu_bar)
        };
        // The mean is below nu0, so nu0 > nu_bar. Try the full bracket first.
        let lo = nu_bar;
        let hi = cp;
        let direct = match (mean_of(lo), mean_of(hi)) {
            (Ok(fl), Ok(fh)) if fl < R::ZERO && fh >= R::ZERO => Some((lo, hi, fl, fh)),
            (Ok(_), Ok(fh)) if fh < R::ZERO => {
                return Err(SteadyError::BeyondPacking {
                    mean_at_packing: fh + nu_bar,
                })
            }
            _ => None,
        };
        let bracket = match direct {
            Some(b) => b,
            None => self.scan_bracket(&mut mean_of, lo, hi)?,
        };
        let root = brent(&mut mean_of, bracket.0, bracket.1, R::ZERO, tol, 100);
        let root = match root {
            Ok(r) => r,
            Err(RootError::Function(e)) => return Err(e),
            Err(RootError::MaxIterations { residual, .. }) => {
                return Err(SteadyError::NoConvergence {
                    residual: residual.abs(),
                })
            }
            Err(_) => return Err(SteadyError::NoConvergence { residual: R::MAX }),
        };
        let profile = self.profile(root.x, method)?;
        evaluations += profile.evaluations;
        Ok(SteadySolution {
            profile,
            mean_residual: profile.mean - nu_bar,
            iterations: iterations + 1,
            evaluations,
            method,
        })
    }

    /// Scans centre values for a sign change of mean - nu_bar between admissible neighbours;
    /// reports why none exists otherwise.
    pub(super) fn scan_bracket<F>(
        &self,
        mean_of: &mut F,
        lo: R,
        hi: R,
    ) -> Result<(R, R, R, R), SteadyError<R>>
    where
        F: FnMut(R) -> Result<R, SteadyError<R>>,
    {
        let mut prev: Option<(R, R)> = None;
        let mut eps_max = R::ZERO;
        let mut last_err = None;
        let mut best_high = None;
        for k in 0..=SCAN {
            let nu0 = lo + (hi - lo) * R::from_u32(k) / R::from_u32(SCAN);
            eps_max = eps_max.max(self.critical_eps(nu0));
            match mean_of(nu0) {
                Ok(f) => {
                    if let Some((x0, f0)) = prev {
                        if f0 < R::ZERO && f >= R::ZERO {
                            return Ok((x0, nu0, f0, f));
                        }
                    }
                    best_high = Some(f);
                    prev = Some((nu0, f));
                }
                Err(e) => {
                    last_err = Some(e);
                    prev = None;
                }
            }
        }
        match (best_high, last_err) {
            (Some(f), None) if f < R::ZERO => Err(SteadyError::BeyondPacking {
                mean_at_packing: f + lo,
            }),
            (_, Some(SteadyError::ShearTooStrong { eps, .. })) if best_high.is_none() => {
                Err(SteadyError::ShearTooStrong { eps, eps_max })
            }
            (_, Some(e)) => Err(e),
            _ => Err(SteadyError::NoConvergence { residual: R::MAX }),
        }
    }

    /// Writes nu, theta and u_x of the solution at the caller's points `y` (each in
    /// [-Delta/2, Delta/2]; any order for the quadrature, ascending for shooting).
    pub fn fill(
        &self,
        sol: &SteadySolution<R>,
        y: &[R],
        nu: &mut [R],
        theta: &mut [R],
        ux: &mut [R],
    ) -> Result<(), SteadyError<R>> {
        let n = y.len();
        if nu.len() != n || theta.len() != n || ux.len() != n {
            return Err(SteadyError::InvalidGrid);
        }
        let slack = self.half * R::from_f64(1e-12);
        if !y.iter().all(|v| v.abs() <= self.half + slack) {
            return Err(SteadyError::InvalidGrid);
        }
        let nu0 = sol.profile.nu0;
        match sol.method {
            Method::Shooting => {
                if !y.windows(2).all(|w| w[0] < w[1]) {
                    return Err(SteadyError::GridNotAscending);
                }
                self.shoot(nu0, y, nu, theta, ux).map(|_| ())
            }
            Method::Quadrature => {
                let q = &self.quad;
                let mut visit = |pn: &Panel<R>| {
                    let dy = q.legendre(&pn.dyds);
                    let du = q.legendre(&pn.duds);
                    let hw = (pn.b - pn.a) * R::HALF;
                    let is_last = pn.y_b >= self.half * (R::ONE - R::from_f64(1e-13));
                    let outs = nu.iter_mut().zip(theta.iter_mut()).zip(ux.iter_mut());
                    for (yk, ((nk, tk), uk)) in y.iter().zip(outs) {
                        let ay = yk.abs().min(pn.y_b);
                        if !(ay >= pn.y_a && (ay < pn.y_b || (is_last && ay <= pn.y_b))) {
                            continue;
                        }
                        let z = self.invert_panel(pn, &dy, ay);
                        let u = pn.u_a + du.value_and_integral(z).1 * hw;
                        let v = pn.var.map(nu0, pn.a + (z + R::ONE) * hw).0;
                        *nk = v;
                        *tk = self.p / self.c.p(v).v;
                        *uk = if *yk < R::ZERO { -u } else { u };
                    }
                };
                self.march(nu0, &mut visit).map(|_| ())
            }
        }
    }

    /// Solves y_a + int_a^x interp(dy/dx) = target for x in the panel (Newton + bisection on
    /// the unit variable z in [-1, 1], x = a + (z + 1)(b - a)/2); returns z.
    pub(super) fn invert_panel(&self, pn: &Panel<R>, dy: &Legendre<R>, target: R) -> R {
        if target <= pn.y_a {
            return -R::ONE;
        }
        let hw = (pn.b - pn.a) * R::HALF;
        let (mut lo, mut hi) = (-R::ONE, R::ONE);
        let mut z = R::TWO * (target - pn.y_a) / (pn.y_b - pn.y_a) - R::ONE;
        let r_tol = R::from_f64(4.0) * R::EPSILON * target.abs().max(pn.y_b.abs());
        for _ in 0..50 {
            let (v, i) = dy.value_and_integral(z);
            let r = pn.y_a + i * hw - target;
            if r.abs() <= r_tol {
                return z;
            }
            if r > R::ZERO {
                hi = z;
            } else {
                lo = z;
            }
            let d = v * hw;
            let newton = z - r / d;
            let next = if newton > lo && newton < hi && d > R::ZERO {
                newton
            } else {
                (lo + hi) * R::HALF
            };
            if (next - z).abs() <= R::from_f64(4.0) * R::EPSILON {
                return next;
            }
            z = next;
        }
        z
    }
}
