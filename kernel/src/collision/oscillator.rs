//! The damped linear oscillator started from rest with unit velocity, in closed form
//! (thesis (3.15)-(3.21)).
//!
//! ```text
//! x'' + 2 a x' + w0^2 x = 0,   x(0) = 0,   x'(0) = 1,   a >= 0, w0 >= 0
//! ```
//!
//! - underdamped (a < w0), b = sqrt(w0^2 - a^2):
//!   x = e^(-at) sin(bt)/b,  x' = e^(-at) (cos bt - (a/b) sin bt)            (3.16)-(3.17)
//! - critically damped (a = w0): x = t e^(-at),  x' = (1 - at) e^(-at)          (3.18)-(3.19)
//! - overdamped (a > w0), c = sqrt(a^2 - w0^2):
//!   x = e^(-at) sinh(ct)/c,  x' = e^(-at) (cosh ct - (a/c) sinh ct)          (3.20)-(3.21)
//!
//! (The thesis prints (3.20) with b where it means b' = c.) A solution with x'(0) = v is v times
//! these. Every formula here is written so that it stays accurate through the critical point
//! (sin(bt)/b and sinh(ct)/c are evaluated as t times a series near zero, never as a difference of
//! two close numbers) and without overflow for strong damping (e^(-at) cosh(ct) is evaluated as
//! (e^(-(a-c)t) + e^(-(a+c)t))/2 with a - c = w0^2/(a + c)).
//!
//! The "force" of the oscillator is f = w0^2 x + 2 a x' (per unit mass: the spring and the
//! dashpot together). It starts at 2a > 0 and, for every a > 0, has its first zero at
//!
//! ```text
//! t_F = 2 atan2(b, a) / b        underdamped   (= (pi - 2 atan(a/b)) / b)
//! t_F = 2 / a                    critical
//! t_F = 2 artanh(c/a) / c        overdamped    (= ln((a+c)/(a-c)) / c)
//! ```
//!
//! and at that instant x'(t_F) = -e^(-a t_F) exactly in all three regimes (at f = 0 the
//! velocity is -w0^2 x / (2a); substituting the solution gives the identity). The position
//! returns to zero only in the underdamped case, at t = pi / b, where x' = -e^(-pi a / b).

use crate::Real;

/// Which of the three solutions applies.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Damping {
    /// a < w0: the position oscillates and returns to zero at pi / b.
    Under,
    /// a = w0 (to a relative 1e-12 in a^2 - w0^2): the position never returns to zero.
    Critical,
    /// a > w0: the position never returns to zero.
    Over,
}

/// The oscillator x'' + 2 a x' + w0^2 x = 0 from x = 0, x' = 1 (module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Oscillator<R> {
    /// Damping rate a (per unit time).
    pub a: R,
    /// Undamped angular frequency w0.
    pub w0: R,
    /// The regime.
    pub damping: Damping,
    /// b = sqrt(w0^2 - a^2) (underdamped) or c = sqrt(a^2 - w0^2) (overdamped); 0 at critical.
    pub rate: R,
}

impl<R: Real> Oscillator<R> {
    /// The oscillator of mass `mass`, spring `stiffness` and dashpot `dashpot`:
    /// a = dashpot / (2 mass), w0^2 = stiffness / mass. Inputs are assumed checked (finite,
    /// mass > 0, the others >= 0).
    pub fn new(stiffness: R, dashpot: R, mass: R) -> Self {
        let a = dashpot / (R::TWO * mass);
        let w0 = (stiffness / mass).sqrt();
        Self::from_rates(a, w0)
    }

    /// The oscillator with damping rate `a` and frequency `w0` (both >= 0).
    pub fn from_rates(a: R, w0: R) -> Self {
        let disc = w0 * w0 - a * a;
        let tol = R::from_f64(1e-12) * (w0 * w0).max(a * a);
        let (damping, rate) = if disc.abs() <= tol {
            (Damping::Critical, R::ZERO)
        } else if disc > R::ZERO {
            (Damping::Under, disc.sqrt())
        } else {
            (Damping::Over, (-disc).sqrt())
        };
        Self {
            a,
            w0,
            damping,
            rate,
        }
    }

    /// (x(t), x'(t)) for x(0) = 0, x'(0) = 1.
    pub fn state(&self, t: R) -> (R, R) {
        let a = self.a;
        match self.damping {
            Damping::Under => {
                let b = self.rate;
                let decay = (-a * t).exp();
                let c = (b * t).cos();
                // sin(bt)/b as t sinc(bt): exact through b -> 0.
                let s_over_b = t * sinc(b * t);
                (decay * s_over_b, decay * (c - a * s_over_b))
            }
            Damping::Critical => {
                let decay = (-a * t).exp();
                (t * decay, (R::ONE - a * t) * decay)
            }
            Damping::Over => {
                let c = self.rate;
                // e^(-at) cosh(ct) and e^(-at) sinh(ct)/c without overflow or cancellation.
                let slow = (-(self.w0 * self.w0 / (a + c)) * t).exp(); // e^(-(a-c)t)
                let fast = (-(a + c) * t).exp();
                let cosh = (slow + fast) * R::HALF;
                let sinh_over_c = if c * t < R::HALF {
                    (-a * t).exp() * t * sinhc(c * t)
                } else {
                    (slow - fast) * R::HALF / c
                };
                (sinh_over_c, cosh - a * sinh_over_c)
            }
        }
    }

    /// The first zero t_F > 0 of the force w0^2 x + 2 a x' (module docs), or `None` when
    /// a = 0 (an undamped oscillator's force vanishes with its position, at pi / w0, where
    /// this returns that time instead) — so `None` only for a = w0 = 0.
    pub fn force_zero_time(&self) -> Option<R> {
        let a = self.a;
        if !(a > R::ZERO) {
            return if self.w0 > R::ZERO {
                Some(R::PI / self.w0)
            } else {
                None
            };
        }
        Some(match self.damping {
            Damping::Under => {
                let b = self.rate;
                R::TWO * b.atan2(a) / b
            }
            Damping::Critical => R::TWO / a,
            Damping::Over => {
                let c = self.rate;
                let x = c / a;
                if x < R::from_f64(1e-3) {
                    // artanh(x) = x (1 + x^2/3 + x^4/5 + ...): 2 artanh(x)/c = (2/a)(...).
                    let x2 = x * x;
                    R::TWO / a * (R::ONE + x2 / R::from_f64(3.0) + x2 * x2 / R::from_f64(5.0))
                } else {
                    // ln((a+c)/(a-c)) = 2 ln((a+c)/w0), since (a+c)(a-c) = w0^2.
                    R::TWO * ((a + c) / self.w0).ln() / c
                }
            }
        })
    }

    /// The first return of the position to zero, pi / b: only underdamped oscillators return.
    pub fn return_time(&self) -> Option<R> {
        match self.damping {
            Damping::Under => Some(R::PI / self.rate),
            _ => None,
        }
    }
}

/// sin(x)/x, with its series near zero.
fn sinc<R: Real>(x: R) -> R {
    if x.abs() < R::from_f64(1e-4) {
        R::ONE - x * x / R::from_f64(6.0)
    } else {
        x.sin() / x
    }
}

/// sinh(x)/x for |x| < 1/2, by its series (truncation error below 1e-16 there).
fn sinhc<R: Real>(x: R) -> R {
    let x2 = x * x;
    // 1 + x^2/3! + x^4/5! + ... + x^12/13!, Horner form.
    let mut s = R::ONE / R::from_f64(6_227_020_800.0);
    for d in [39_916_800.0, 362_880.0, 5_040.0, 120.0, 6.0, 1.0] {
        s = s * x2 + R::ONE / R::from_f64(d);
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn force(o: &Oscillator<f64>, t: f64) -> f64 {
        let (x, v) = o.state(t);
        o.w0 * o.w0 * x + 2.0 * o.a * v
    }

    #[test]
    fn force_vanishes_at_t_f_and_the_velocity_there_is_minus_exp_minus_a_t_f() {
        // Under, (nearly) critical from both sides, over and strongly over.
        for (a, w0) in [
            (3.0, 77.46),
            (10.0, 10.0),
            (10.0, 10.0 * (1.0 + 1e-9)),
            (10.0, 10.0 * (1.0 - 1e-9)),
            (30.0, 10.0),
            (1e4, 10.0),
        ] {
            let o = Oscillator::from_rates(a, w0);
            let t_f = o.force_zero_time().unwrap();
            // The force scale is 2a (its initial value); round-off in the formulas is ~1e-13.
            assert!(force(&o, t_f).abs() < 1e-9 * 2.0 * a, "{o:?}");
            let (_, v) = o.state(t_f);
            assert!((v + (-a * t_f).exp()).abs() < 1e-12, "{o:?}: {v}");
        }
    }

    #[test]
    fn state_is_continuous_through_critical_damping() {
        // The three closed forms agree where they meet: a 1e-9 change in w0 moves the state by
        // ~1e-9 relative, so agreement to 1e-7 shows no formula loses digits near b -> 0.
        let crit = Oscillator::from_rates(10.0, 10.0);
        let under = Oscillator::from_rates(10.0, 10.0 * (1.0 + 1e-9));
        let over = Oscillator::from_rates(10.0, 10.0 * (1.0 - 1e-9));
        assert_eq!(under.damping, Damping::Under);
        assert_eq!(over.damping, Damping::Over);
        for t in [0.01, 0.1, 0.3] {
            let (xc, vc) = crit.state(t);
            for o in [under, over] {
                let (x, v) = o.state(t);
                assert!(
                    (x - xc).abs() < 1e-7 * xc.abs() && (v - vc).abs() < 1e-7,
                    "t={t}"
                );
            }
        }
    }

    #[test]
    fn state_satisfies_the_equation_of_motion() {
        // Central differences of the closed form against -2a x' - w0^2 x: O(h^2) = 1e-8 relative.
        for (a, w0) in [(3.0, 77.46), (10.0, 10.0), (30.0, 10.0)] {
            let o = Oscillator::from_rates(a, w0);
            let h = 1e-5;
            for t in [0.005, 0.02, 0.04] {
                let (_, vp) = o.state(t + h);
                let (_, vm) = o.state(t - h);
                let (x, v) = o.state(t);
                let acc = (vp - vm) / (2.0 * h);
                let rhs = -2.0 * a * v - w0 * w0 * x;
                assert!((acc - rhs).abs() < 1e-5 * (1.0 + rhs.abs()), "{o:?} t={t}");
            }
        }
    }
}
