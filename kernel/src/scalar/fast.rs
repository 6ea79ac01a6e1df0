//! `F32Fast`: single precision through micromath's approximations (feature `micromath`).
//!
//! A transparent `f32` newtype implementing [`Real`]: `floor, exp, ln, powf, sin, cos, tan,
//! atan2` are micromath's (`micromath::F32Ext`; e.g. `exp` splits x log2(e) into an integer and a
//! fraction and sums four terms of the series, sin and cos are polynomial fits documented to
//! 0.002 absolute), while `sqrt` and `hypot` stay libm's: the contact law's geometry depends on
//! them (micromath's `hypot` uses its approximate square root, up to 6.07% high, so |n| would not
//! be 1) and an exact square root costs one instruction on an FPU. Arithmetic is plain f32
//! arithmetic, so everything except those eight functions gives the bits `f32` gives.
//!
//! Being a separate type is what makes the feature additive: `f32` itself always goes through
//! libm, whichever crates in a build enable `micromath`. Measured errors against f64 are in
//! docs/precision.md.

use core::fmt;
use core::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

use super::{real_impl, Real};

/// An `f32` whose transcendental functions are micromath's approximations (see the module doc).
#[derive(Clone, Copy, Debug, Default, PartialEq, PartialOrd)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(transparent))]
#[repr(transparent)]
pub struct F32Fast(pub f32);

impl F32Fast {
    /// The wrapped `f32`.
    #[inline]
    pub const fn get(self) -> f32 {
        self.0
    }
}

impl fmt::Display for F32Fast {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(&self.0, f)
    }
}

impl From<f32> for F32Fast {
    #[inline]
    fn from(x: f32) -> Self {
        F32Fast(x)
    }
}

impl From<F32Fast> for f32 {
    #[inline]
    fn from(x: F32Fast) -> Self {
        x.0
    }
}

impl Neg for F32Fast {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        F32Fast(-self.0)
    }
}

/// The binary operator `$op::$f` and its assigning form `$op_assign::$f_assign`, on the inner
/// f32.
macro_rules! binary {
    ($op:ident, $f:ident, $op_assign:ident, $f_assign:ident) => {
        impl $op for F32Fast {
            type Output = Self;
            #[inline]
            fn $f(self, rhs: Self) -> Self {
                F32Fast($op::$f(self.0, rhs.0))
            }
        }
        impl $op_assign for F32Fast {
            #[inline]
            fn $f_assign(&mut self, rhs: Self) {
                $op_assign::$f_assign(&mut self.0, rhs.0)
            }
        }
    };
}

binary!(Add, add, AddAssign, add_assign);
binary!(Sub, sub, SubAssign, sub_assign);
binary!(Mul, mul, MulAssign, mul_assign);
binary!(Div, div, DivAssign, div_assign);

real_impl!(
    F32Fast,
    f32,
    32,
    f32::from_bits((127 + 100) << 23),
    F32Fast,
    F32Fast::get,
    unary: [
        sqrt = libm::sqrtf,
        floor = micromath::F32Ext::floor,
        exp = micromath::F32Ext::exp,
        ln = micromath::F32Ext::ln,
        sin = micromath::F32Ext::sin,
        cos = micromath::F32Ext::cos,
        tan = micromath::F32Ext::tan,
    ],
    binary: [
        powf = micromath::F32Ext::powf,
        atan2 = micromath::F32Ext::atan2,
        hypot = libm::hypotf,
    ]
);

#[cfg(test)]
mod tests {
    use super::{F32Fast, Real};

    #[test]
    fn only_the_eight_approximated_functions_differ_from_f32() {
        let x = 1.0f32;
        let f = F32Fast(x);
        // micromath's sin(1) is 0.8421678, 7e-4 from the correctly rounded 0.84147096.
        assert!((Real::sin(f).0 - Real::sin(x)).abs() > 1e-4);
        assert!((Real::sin(f).0 - 0.841_470_96).abs() < 2e-3);
        assert_eq!(Real::sqrt(F32Fast(2.0)).0, Real::sqrt(2.0f32));
        assert_eq!(Real::hypot(F32Fast(3.0), F32Fast(4.0)).0, 5.0);
        assert_eq!((F32Fast(0.1) + F32Fast(0.2)).0, 0.1f32 + 0.2f32);
        assert_eq!(Real::abs(F32Fast(-2.5)).0, 2.5);
        assert_eq!(<F32Fast as Real>::TINY_SCALE.0, <f32 as Real>::TINY_SCALE);
    }
}
