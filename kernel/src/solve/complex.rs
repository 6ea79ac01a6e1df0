//! A minimal complex number over [`Real`] and 4x4 complex and real matrices, for the
//! linear-stability operator ([`crate::theory::stability`]).
//!
//! Why not nalgebra's `Complex` (num-complex's): its operators need `num_traits::Num` on the
//! component (with `Rem` and `from_str_radix`) and its modulus `num_traits::Float`, which the
//! kernel's [`Real`] does not imply (every scalar type, `F32Fast` included, would have to
//! implement them in full), and the orphan rule forbids adding the operators for `Complex<R>`
//! here. Its modulus would also go through `Float::hypot`, the platform's libm once num-traits'
//! `std` is on, and its division is the textbook `a conj(b) / |b|^2`, which overflows where
//! Smith's algorithm below does not. The stability code needs only the field operations, a
//! modulus and conversions, so it carries this small type and converts to `Complex<f64>` at the
//! two places that call nalgebra (the Schur step in [`super::eigen`], the LU solve in
//! [`super::expm`]).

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

/// The 4x4 identity.
#[inline]
pub fn identity<R: Real>() -> Mat4<R> {
    let mut m = [[Cx::ZERO; 4]; 4];
    for (d, row) in m.iter_mut().enumerate() {
        row[d] = Cx::ONE;
    }
    m
}

/// `a + s b` for real `s`.
#[inline]
pub fn mat_axpy<R: Real>(a: &Mat4<R>, s: R, b: &Mat4<R>) -> Mat4<R> {
    let mut out = *a;
    for (orow, brow) in out.iter_mut().zip(b.iter()) {
        for (o, z) in orow.iter_mut().zip(brow.iter()) {
            *o += z.scale(s);
        }
    }
    out
}

/// `s a` for real `s`.
#[inline]
pub fn mat_scale<R: Real>(a: &Mat4<R>, s: R) -> Mat4<R> {
    let mut out = *a;
    for z in out.iter_mut().flatten() {
        *z = z.scale(s);
    }
    out
}

/// The commutator `[a, b] = a b - b a`.
#[inline]
pub fn commutator<R: Real>(a: &Mat4<R>, b: &Mat4<R>) -> Mat4<R> {
    mat_axpy(&mat_mul(a, b), -R::ONE, &mat_mul(b, a))
}

/// The 1-norm `max_j sum_i |a_ij|` (largest column sum).
#[inline]
pub fn norm1<R: Real>(a: &Mat4<R>) -> R {
    let mut best = R::ZERO;
    for j in 0..4 {
        let mut s = R::ZERO;
        for row in a.iter() {
            s += row[j].abs();
        }
        // `max` ignores a NaN operand; keep it visible instead.
        if !(s <= best) {
            best = s;
        }
    }
    best
}

/// The Frobenius norm `(sum |a_ij|^2)^(1/2)`.
#[inline]
pub fn norm_frobenius<R: Real>(a: &Mat4<R>) -> R {
    let mut s = R::ZERO;
    for z in a.iter().flatten() {
        s += z.norm_sqr();
    }
    s.sqrt()
}

/// The conjugate transpose `a^H`.
#[inline]
pub fn adjoint<R: Real>(a: &Mat4<R>) -> Mat4<R> {
    let mut out = [[Cx::ZERO; 4]; 4];
    for (r, row) in a.iter().enumerate() {
        for (c, z) in row.iter().enumerate() {
            out[c][r] = z.conj();
        }
    }
    out
}

/// A real 4x4 matrix, row-major.
pub type RMat4<R> = [[R; 4]; 4];

/// `a * b` for real 4x4 matrices.
#[inline]
pub fn rmat_mul<R: Real>(a: &RMat4<R>, b: &RMat4<R>) -> RMat4<R> {
    let mut out = [[R::ZERO; 4]; 4];
    for (orow, arow) in out.iter_mut().zip(a.iter()) {
        for (aik, brow) in arow.iter().zip(b.iter()) {
            for (o, bkj) in orow.iter_mut().zip(brow.iter()) {
                *o += *aik * *bkj;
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
