//! Second-order forward-mode derivatives: a value with its first two derivatives.
//!
//! A [`Jet`] carries `(f, f', f'')` of a function of one variable and propagates them exactly
//! through `+ - * /` and `sqrt` by the chain rule (forward-mode automatic differentiation). The
//! derivatives are analytic: they carry only rounding error, never a truncation error as a finite
//! difference would. The transport coefficients of [`crate::theory::coeffs`] are written once in
//! terms of jets, so every coefficient comes with its exact `d/dnu` and `d^2/dnu^2`.
//!
//! Source: the chain rule; e.g. Griewank & Walther, *Evaluating Derivatives* (2008), ch. 13.

use crate::Real;
use core::ops::{Add, Div, Mul, Neg, Sub};

/// A value and its first and second derivative with respect to one variable.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Jet<R> {
    /// f.
    pub v: R,
    /// df/dx.
    pub d: R,
    /// d^2f/dx^2.
    pub dd: R,
}

impl<R: Real> Jet<R> {
    /// The independent variable x at `x` (derivative 1).
    #[inline]
    pub fn var(x: R) -> Self {
        Jet {
            v: x,
            d: R::ONE,
            dd: R::ZERO,
        }
    }

    /// A constant (derivatives 0).
    #[inline]
    pub fn cst(c: R) -> Self {
        Jet {
            v: c,
            d: R::ZERO,
            dd: R::ZERO,
        }
    }

    /// `self * c` for a constant `c`.
    #[inline]
    pub fn scale(self, c: R) -> Self {
        Jet {
            v: self.v * c,
            d: self.d * c,
            dd: self.dd * c,
        }
    }

    /// `self + c` for a constant `c`.
    #[inline]
    pub fn shift(self, c: R) -> Self {
        Jet {
            v: self.v + c,
            ..self
        }
    }

    /// 1 / self: (1/f)' = -f'/f^2, (1/f)'' = 2 f'^2/f^3 - f''/f^2.
    #[inline]
    pub fn recip(self) -> Self {
        let r = R::ONE / self.v;
        let r2 = r * r;
        Jet {
            v: r,
            d: -self.d * r2,
            dd: (R::TWO * self.d * self.d * r - self.dd) * r2,
        }
    }

    /// sqrt(self): (sqrt f)' = f'/(2 sqrt f), (sqrt f)'' = f''/(2 sqrt f) - f'^2/(4 f^{3/2}).
    #[inline]
    pub fn sqrt(self) -> Self {
        let s = self.v.sqrt();
        let h = R::HALF / s;
        Jet {
            v: s,
            d: self.d * h,
            dd: self.dd * h - self.d * self.d * h / (R::TWO * self.v),
        }
    }

    /// self^{3/2}.
    #[inline]
    pub fn pow3_2(self) -> Self {
        self * self.sqrt()
    }
}

impl<R: Real> Add for Jet<R> {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Jet {
            v: self.v + o.v,
            d: self.d + o.d,
            dd: self.dd + o.dd,
        }
    }
}

impl<R: Real> Sub for Jet<R> {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        Jet {
            v: self.v - o.v,
            d: self.d - o.d,
            dd: self.dd - o.dd,
        }
    }
}

impl<R: Real> Neg for Jet<R> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Jet {
            v: -self.v,
            d: -self.d,
            dd: -self.dd,
        }
    }
}

impl<R: Real> Mul for Jet<R> {
    type Output = Self;
    /// Leibniz: (fg)' = f'g + fg', (fg)'' = f''g + 2f'g' + fg''.
    #[inline]
    fn mul(self, o: Self) -> Self {
        Jet {
            v: self.v * o.v,
            d: self.d * o.v + self.v * o.d,
            dd: self.dd * o.v + R::TWO * self.d * o.d + self.v * o.dd,
        }
    }
}

impl<R: Real> Div for Jet<R> {
    type Output = Self;
    #[inline]
    #[allow(clippy::suspicious_arithmetic_impl)]
    fn div(self, o: Self) -> Self {
        self * o.recip()
    }
}

#[cfg(test)]
mod tests {
    use super::Jet;

    #[test]
    fn quotient_and_sqrt_match_closed_forms() {
        // f(x) = sqrt(x) / (1 + x) at x = 0.3; derivatives by hand.
        let x = 0.3f64;
        let j = Jet::var(x).sqrt() / Jet::var(x).shift(1.0);
        let f = |x: f64| libm::sqrt(x) / (1.0 + x);
        let d = (1.0 - x) / (2.0 * libm::sqrt(x) * (1.0 + x) * (1.0 + x));
        assert!((j.v - f(x)).abs() < 1e-15);
        assert!((j.d - d).abs() < 1e-14);
        // Second derivative against a 4th-order central difference (h = 1e-3: error ~ h^4 f^(6)).
        let h = 1e-3;
        let dd = (-f(x + 2.0 * h) + 16.0 * f(x + h) - 30.0 * f(x) + 16.0 * f(x - h)
            - f(x - 2.0 * h))
            / (12.0 * h * h);
        assert!((j.dd - dd).abs() < 1e-8);
    }
}
