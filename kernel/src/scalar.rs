//! The float type of the kernel and its math backend.
//!
//! Everything in the kernel is generic over [`Real`], implemented for `f64` (the default) and
//! `f32` (small targets). All transcendental functions go through this trait and are computed by
//! the `libm` crate, never by `std`'s platform libm: `libm` gives the same bits on x86_64 and on a
//! Cortex-M, which keeps golden hashes identical across platforms. `sqrt` and the four basic
//! operations are correctly rounded in IEEE 754 everywhere, so they are bit-reproducible too.
//!
//! With the `micromath` feature, `f32` switches to micromath's approximations (faster and smaller
//! on an FPU-less or single-precision target, with a measured error); `f64` always uses `libm`.

use core::fmt::{Debug, Display};
use core::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

/// A real number type the kernel computes in.
///
/// The methods mirror `f64`'s inherent ones so generic code reads like plain float code.
pub trait Real:
    Copy
    + Debug
    + Display
    + Default
    + PartialOrd
    + PartialEq
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + AddAssign
    + SubAssign
    + MulAssign
    + DivAssign
    + Send
    + Sync
    + 'static
{
    /// 0.
    const ZERO: Self;
    /// 1.
    const ONE: Self;
    /// 1/2.
    const HALF: Self;
    /// 2.
    const TWO: Self;
    /// pi.
    const PI: Self;
    /// Machine epsilon of the type.
    const EPSILON: Self;
    /// The largest finite value.
    const MAX: Self;
    /// The smallest positive normal value (below it floats are subnormal and lose precision).
    const MIN_POSITIVE: Self;
    /// An exact power of two (2^600 for f64, 2^100 for f32) that lifts any value below
    /// sqrt(MIN_POSITIVE / EPSILON) out of the subnormals without overflowing.
    const TINY_SCALE: Self;
    /// Number of bits in the representation (32 or 64).
    const BITS: u32;

    /// Converts from `f64`, rounding to nearest.
    fn from_f64(x: f64) -> Self;
    /// Widens to `f64` (exact for both implementations).
    fn to_f64(self) -> f64;
    /// Converts a count or index exactly (below 2^24 for `f32`).
    fn from_u32(n: u32) -> Self;
    /// The raw bit pattern, widened to `u64` (for golden hashes).
    fn to_bits_u64(self) -> u64;

    /// Square root (correctly rounded).
    fn sqrt(self) -> Self;
    /// Absolute value.
    fn abs(self) -> Self;
    /// Largest integer not greater than `self`.
    fn floor(self) -> Self;
    /// e^self.
    fn exp(self) -> Self;
    /// Natural logarithm.
    fn ln(self) -> Self;
    /// self^y.
    fn powf(self, y: Self) -> Self;
    /// Sine.
    fn sin(self) -> Self;
    /// Cosine.
    fn cos(self) -> Self;
    /// Tangent.
    fn tan(self) -> Self;
    /// Four-quadrant arctangent of `self / x`.
    fn atan2(self, x: Self) -> Self;
    /// sqrt(self^2 + y^2) without undue overflow.
    fn hypot(self, y: Self) -> Self;

    /// `true` unless NaN or infinite.
    #[inline]
    #[allow(clippy::eq_op)] // x - x is 0 exactly when x is finite, NaN otherwise
    fn is_finite(self) -> bool {
        self - self == Self::ZERO
    }
    /// The larger of the two; NaN-free inputs assumed (`self` wins ties and NaN).
    #[inline]
    fn max(self, other: Self) -> Self {
        if other > self {
            other
        } else {
            self
        }
    }
    /// The smaller of the two; NaN-free inputs assumed (`self` wins ties and NaN).
    #[inline]
    fn min(self, other: Self) -> Self {
        if other < self {
            other
        } else {
            self
        }
    }
    /// `self` squared.
    #[inline]
    fn sq(self) -> Self {
        self * self
    }
}

macro_rules! real_common {
    ($t:ty, $bits:expr, $tiny_scale:expr) => {
        const ZERO: Self = 0.0;
        const ONE: Self = 1.0;
        const HALF: Self = 0.5;
        const TWO: Self = 2.0;
        const PI: Self = core::f64::consts::PI as $t;
        const EPSILON: Self = <$t>::EPSILON;
        const MAX: Self = <$t>::MAX;
        const MIN_POSITIVE: Self = <$t>::MIN_POSITIVE;
        const TINY_SCALE: Self = $tiny_scale;
        const BITS: u32 = $bits;
        #[inline]
        fn from_f64(x: f64) -> Self {
            x as $t
        }
        #[inline]
        fn to_f64(self) -> f64 {
            self as f64
        }
        #[inline]
        fn from_u32(n: u32) -> Self {
            n as $t
        }
        #[inline]
        fn to_bits_u64(self) -> u64 {
            self.to_bits() as u64
        }
        #[inline]
        fn abs(self) -> Self {
            <$t>::from_bits(self.to_bits() & !(1 << ($bits - 1)))
        }
    };
}

impl Real for f64 {
    real_common!(f64, 64, f64::from_bits((1023 + 600) << 52));
    #[inline]
    fn sqrt(self) -> Self {
        libm::sqrt(self)
    }
    #[inline]
    fn floor(self) -> Self {
        libm::floor(self)
    }
    #[inline]
    fn exp(self) -> Self {
        libm::exp(self)
    }
    #[inline]
    fn ln(self) -> Self {
        libm::log(self)
    }
    #[inline]
    fn powf(self, y: Self) -> Self {
        libm::pow(self, y)
    }
    #[inline]
    fn sin(self) -> Self {
        libm::sin(self)
    }
    #[inline]
    fn cos(self) -> Self {
        libm::cos(self)
    }
    #[inline]
    fn tan(self) -> Self {
        libm::tan(self)
    }
    #[inline]
    fn atan2(self, x: Self) -> Self {
        libm::atan2(self, x)
    }
    #[inline]
    fn hypot(self, y: Self) -> Self {
        libm::hypot(self, y)
    }
}

#[cfg(not(feature = "micromath"))]
impl Real for f32 {
    real_common!(f32, 32, f32::from_bits((127 + 100) << 23));
    #[inline]
    fn sqrt(self) -> Self {
        libm::sqrtf(self)
    }
    #[inline]
    fn floor(self) -> Self {
        libm::floorf(self)
    }
    #[inline]
    fn exp(self) -> Self {
        libm::expf(self)
    }
    #[inline]
    fn ln(self) -> Self {
        libm::logf(self)
    }
    #[inline]
    fn powf(self, y: Self) -> Self {
        libm::powf(self, y)
    }
    #[inline]
    fn sin(self) -> Self {
        libm::sinf(self)
    }
    #[inline]
    fn cos(self) -> Self {
        libm::cosf(self)
    }
    #[inline]
    fn tan(self) -> Self {
        libm::tanf(self)
    }
    #[inline]
    fn atan2(self, x: Self) -> Self {
        libm::atan2f(self, x)
    }
    #[inline]
    fn hypot(self, y: Self) -> Self {
        libm::hypotf(self, y)
    }
}

/// `f32` through micromath's fast approximations (feature `micromath`). `sqrt` and `hypot` stay
/// libm's (correctly rounded and accurate), since the contact law's geometry depends on them
/// (micromath's `hypot` uses its approximate sqrt, up to 6% high: |n| would not be 1) and an
/// exact sqrt costs one instruction on an FPU.
#[cfg(feature = "micromath")]
impl Real for f32 {
    real_common!(f32, 32, f32::from_bits((127 + 100) << 23));
    #[inline]
    fn sqrt(self) -> Self {
        libm::sqrtf(self)
    }
    #[inline]
    fn floor(self) -> Self {
        micromath::F32Ext::floor(self)
    }
    #[inline]
    fn exp(self) -> Self {
        micromath::F32Ext::exp(self)
    }
    #[inline]
    fn ln(self) -> Self {
        micromath::F32Ext::ln(self)
    }
    #[inline]
    fn powf(self, y: Self) -> Self {
        micromath::F32Ext::powf(self, y)
    }
    #[inline]
    fn sin(self) -> Self {
        micromath::F32Ext::sin(self)
    }
    #[inline]
    fn cos(self) -> Self {
        micromath::F32Ext::cos(self)
    }
    #[inline]
    fn tan(self) -> Self {
        micromath::F32Ext::tan(self)
    }
    #[inline]
    fn atan2(self, x: Self) -> Self {
        micromath::F32Ext::atan2(self, x)
    }
    #[inline]
    fn hypot(self, y: Self) -> Self {
        libm::hypotf(self, y)
    }
}

#[cfg(test)]
mod tests {
    use super::Real;

    #[test]
    fn abs_clears_only_the_sign_bit() {
        assert_eq!(Real::abs(-2.5f64), 2.5);
        assert_eq!(Real::abs(-0.0f64).to_bits(), 0.0f64.to_bits());
        assert_eq!(Real::abs(-2.5f32), 2.5);
    }

    #[test]
    fn the_tiny_scale_is_the_power_of_two_it_claims() {
        assert_eq!(<f64 as Real>::TINY_SCALE, 2f64.powi(600));
        assert_eq!(<f32 as Real>::TINY_SCALE, 2f32.powi(100));
    }

    #[test]
    fn is_finite_rejects_nan_and_infinity() {
        assert!(1.0f64.is_finite());
        assert!(!<f64 as Real>::is_finite(f64::NAN));
        assert!(!<f64 as Real>::is_finite(f64::INFINITY));
        assert!(!<f32 as Real>::is_finite(f32::NEG_INFINITY));
    }
}
