//! A minimal complex number over [`Real`], for the 4x4 linear-stability operator.
//!
//! nalgebra's `Complex` (num-complex) needs `num_traits::Num` on the component type, which the
//! kernel's [`Real`] does not imply; the stability code needs only the field operations, a modulus
//! and conversions, so it carries its own small type and converts to `Complex<f64>` at the one
//! place that calls nalgebra (the Schur step in [`super::eigen`]).

use crate::scalar::Real;
use core::ops::{Add, AddAssign, Div, Mul, Neg, Sub, SubAssign};

/// A complex number `re + i im`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Cx<R> {
    /// Real part.
    pub re: R,
    /// Imaginary part.
    pub im: R,
}

impl<R: Real> Cx<R> {
    /// 0.
    pub const ZERO: Self = Self {
        re: R::ZERO,
        im: R::ZERO,
    };
    /// 1.
    pub const ONE: Self = Self {
        re: R::ONE,
        im: R::ZERO,
    };

    /// `re + i im`.
    #[inline]
    pub const fn new(re: R, im: R) -> Self {
        Self { re, im }
    }
    /// The real number `re`.
    #[inline]
    pub const fn real(re: R) -> Self {
        Self { re, im: R::ZERO }
    }
    /// The imaginary number `i im`.
    #[inline]
    pub const fn imag(im: R) -> Self {
        Self { re: R::ZERO, im }
    }
    /// Complex conjugate.
    #[inline]
    pub fn conj(self) -> Self {
        Self::new(self.re, -self.im)
    }
    /// |z|^2.
    #[inline]
    pub fn norm_sqr(self) -> R {
        self.re * self.re + self.im * self.im
    }
    /// |z|, without undue overflow.
    #[inline]
    pub fn abs(self) -> R {
        self.re.hypot(self.im)
    }
    /// `true` when both parts are finite.
    #[inline]
    pub fn is_finite(self) -> bool {
        self.re.is_finite() && self.im.is_finite()
    }
    /// `self * s` for real `s`.
    #[inline]
    pub fn scale(self, s: R) -> Self {
        Self::new(self.re * s, self.im * s)
    }
    /// `i * self`.
    #[inline]
    pub fn mul_i(self) -> Self {
        Self::new(-self.im, self.re)
    }
}

impl<R: Real> Add for Cx<R> {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Self::new(self.re + o.re, self.im + o.im)
    }
}
impl<R: Real> Sub for Cx<R> {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        Self::new(self.re - o.re, self.im - o.im)
    }
}
impl<R: Real> Mul for Cx<R> {
    type Output = Self;
    #[inline]
    fn mul(self, o: Self) -> Self {
        Self::new(
            self.re * o.re - self.im * o.im,
            self.re * o.im + self.im * o.re,
        )
    }
}
impl<R: Real> Div for Cx<R> {
    type Output = Self;
    /// Smith's algorithm (no overflow for moderate ratios); division by zero gives non-finite
    /// parts, which callers check with [`Cx::is_finite`].
    #[inline]
    fn div(self, o: Self) -> Self {
        if o.re.abs() >= o.im.abs() {
            let r = o.im / o.re;
            let d = o.re + o.im * r;
            Self::new((self.re + self.im * r) / d, (self.im - self.re * r) / d)
        } else {
            let r = o.re / o.im;
            let d = o.re * r + o.im;
            Self::new((self.re * r + self.im) / d, (self.im * r - self.re) / d)
        }
    }
}
impl<R: Real> Neg for Cx<R> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self::new(-self.re, -self.im)
    }
}
impl<R: Real> AddAssign for Cx<R> {
    #[inline]
    fn add_assign(&mut self, o: Self) {
        *self = *self + o;
    }
}
impl<R: Real> SubAssign for Cx<R> {
    #[inline]
    fn sub_assign(&mut self, o: Self) {
        *self = *self - o;
    }
}

/// A 4x4 complex matrix, row-major: `m[row][col]`.
pub type Mat4<R> = [[Cx<R>; 4]; 4];
/// A complex 4-vector.
pub type Vec4<R> = [Cx<R>; 4];

/// `m * v`.
#[inline]
pub fn mat_vec<R: Real>(m: &Mat4<R>, v: &Vec4<R>) -> Vec4<R> {
    let mut out = [Cx::ZERO; 4];
    for (o, row) in out.iter_mut().zip(m.iter()) {
        for (mij, vj) in row.iter().zip(v.iter()) {
            *o += *mij * *vj;
        }
    }
    out
}

/// `a * b`.
#[inline]
pub fn mat_mul<R: Real>(a: &Mat4<R>, b: &Mat4<R>) -> Mat4<R> {
    let mut out = [[Cx::ZERO; 4]; 4];
    for (orow, arow) in out.iter_mut().zip(a.iter()) {
        for (j, o) in orow.iter_mut().enumerate() {
            for (aik, brow) in arow.iter().zip(b.iter()) {
                *o += *aik * brow[j];
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn division_inverts_multiplication() {
        let a = Cx::new(1.5f64, -2.0);
        let b = Cx::new(-0.25f64, 3.0);
        let c = (a * b) / b;
        // Two roundings in the product and a few in Smith's division: a few ulps.
        assert!((c - a).abs() < 1e-15);
    }
}
