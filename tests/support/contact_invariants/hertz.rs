//! The Hertz-Mindlin law's own invariants (`dem::contact::hertz`), on the same decoded cases as
//! the linear law: the case's k_n, eta_n, k_t, eta_t, mu and sigma become the Hertz law's (the
//! normal-law flag is ignored; impact speed 1). Beyond the frame invariants every law shares:
//!
//! - F_n >= 0 (the clamp at zero);
//! - the normal dashpot never adds energy: (F_n - a k_n delta) v_n <= 0, with the contact radius
//!   a = sqrt(sigma delta / 4) (at the clamp the rate is -a k_n delta v_n with v_n > 0);
//! - Coulomb: |F_t| <= mu F_n, with equality when the contact slides;
//! - a sticking contact's history moves by exactly v_t dt, and a sliding one's is the rescaled
//!   stretch: -a (k_t u_t + eta_t v_t) = F_t (the rescaling puts spring plus dashpot on the
//!   limit);
//! - a fresh contact (u_t = 0) opposes the slip, F_t v_t <= 0.
//!
//! Where the trial force overflows the float type (inputs near its range), only the Coulomb
//! bound holds. Tolerances: relative 16 E on each product chain (the kernel forms a, the spring and the
//! dashpot in a few roundings each) and the smallest subnormal D times the factors involved.

use super::check::{le, non_negative, positive, Checked, Touch};
use super::*;
use granshear_kernel::dem::{HertzMindlin, HertzParams};

impl<R: Real> Checked<R> for HertzMindlin<R> {
    fn params_of(p: &ContactParams<R>) -> HertzParams<R> {
        HertzParams {
            k_n: p.k_n,
            eta_n: p.eta_n,
            k_t: p.k_t,
            eta_t: p.eta_t,
            mu: p.mu,
            diameter: p.diameter,
            impact_speed: R::ONE,
        }
    }

    fn in_range(p: &ContactParams<R>) -> bool {
        positive(p.k_n)
            && non_negative(p.eta_n)
            && positive(p.k_t)
            && non_negative(p.eta_t)
            && non_negative(p.mu)
            && positive(p.diameter)
    }

    fn check_force<M: Model>(&self, t: &Touch<'_, R>) -> Result<(), String> {
        let Touch {
            kin,
            u_t,
            dt,
            c,
            g,
            e,
            den,
            ..
        } = *t;
        let x = |v: R| v.to_f64();
        let p = self.params();
        let (f_n, f_t, overlap) = (x(c.f_n), x(c.f_t), x(c.overlap));
        ensure!(f_n >= 0.0, "Hertz F_n = {f_n:e} pulls");
        let (k_n, eta_n, k_t, eta_t, mu) = (x(p.k_n), x(p.eta_n), x(p.k_t), x(p.eta_t), x(p.mu));
        // (Two roots, not the root of the product, which underflows for tiny discs.)
        let a = (0.25 * x(p.diameter)).sqrt() * overlap.sqrt();
        let (dvx, dvy) = (x(kin.dvx), x(kin.dvy));
        let dv = dvx.hypot(dvy);
        let (nx, ny) = g.n;
        let v_n = dvx * nx + dvy * ny;
        let spring = a * k_n * overlap;
        let rate = (f_n - spring) * v_n;
        let scale = spring + f_n + a * eta_n * dv;
        ensure!(
            le(
                rate,
                (16.0 * e * scale + 8.0 * den * (1.0 + a * eta_n)) * dv
            ),
            "the Hertz dashpot adds energy: (F_n - a k_n delta) v_n = {rate:e} > 0 \
             (F_n = {f_n:e}, a k_n delta = {spring:e}, v_n = {v_n:e})"
        );
        if !M::ROTATION {
            return Ok(());
        }
        let limit = mu * f_n;
        ensure!(
            le(f_t.abs(), limit * (1.0 + 16.0 * e) + 8.0 * den),
            "|F_t| = {f_t:e} exceeds mu F_n = {limit:e}"
        );
        let (tx, ty) = (-ny, nx);
        let half_d = 0.5 * x(p.diameter);
        let spin = x(kin.spin_sum);
        let v_t = dvx * tx + dvy * ty - half_d * spin;
        let big_v = dv + (half_d * spin).abs();
        // Where the kernel's own velocities or stretch products overflow its float type, only
        // finiteness (checked above) holds.
        if big_v > R::MAX.to_f64() / 4.0 {
            return Ok(());
        }
        let (u_old, u_new, dt) = (x(u_t), x(c.u_t), x(dt));
        // Where the trial force k_t u + eta_t v_t itself overflows the float type (inputs near
        // its range, far beyond `safe_bound`), the rescaling factor is zero and only the
        // Coulomb bound (above) holds.
        let trial = k_t * (u_old.abs() + big_v * dt) + eta_t * big_v;
        if trial.max(a * trial) > R::MAX.to_f64() / 4.0 {
            return Ok(());
        }
        if c.sliding {
            ensure!(
                le(limit - f_t.abs(), 16.0 * e * limit + 8.0 * den),
                "sliding with |F_t| = {f_t:e} below mu F_n = {limit:e}"
            );
            let again = -a * (k_t * u_new + eta_t * v_t);
            let size = a * (k_t * (u_new.abs() + u_old.abs() + big_v * dt) + eta_t * big_v);
            ensure!(
                // (With the absolute error D of a subnormal v_t, times eta_t and k_t dt, and of
                // a subnormal history, times k_t.)
                le(
                    (again - f_t).abs(),
                    64.0 * e * (size + limit)
                        + 8.0 * den * (1.0 + a * (1.0 + eta_t + k_t * (1.0 + dt)))
                ),
                "sliding history u_t = {u_new:e} does not put spring plus dashpot \
                 -a (k_t u_t + eta_t v_t) = {again:e} on the sliding force {f_t:e}"
            );
        } else {
            let expected = u_old + v_t * dt;
            // (The absolute error D of a subnormal v_t times dt, too.)
            let tol = 8.0 * e * (u_old.abs() + big_v * dt) + 8.0 * den * (1.0 + dt);
            ensure!(
                le((u_new - expected).abs(), tol),
                "sticking history {u_new:e} != u_t + v_t dt = {expected:e}"
            );
        }
        if u_old == 0.0 && v_t.abs() > 8.0 * e * big_v + 8.0 * den {
            ensure!(
                f_t * v_t <= 0.0,
                "fresh contact: friction F_t = {f_t:e} does not oppose the slip v_t = {v_t:e}"
            );
        }
        Ok(())
    }
}
