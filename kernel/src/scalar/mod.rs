//! The float type of the kernel and its math backend.
//!
//! Everything in the kernel is generic over [`Real`], implemented for `f64` (the default) and
//! `f32` (small targets). All transcendental functions of both go through this trait and are
//! computed by the `libm` crate, never by `std`'s platform libm: `libm` gives the same bits on
//! x86_64 and on a Cortex-M, which keeps golden hashes identical across platforms. `sqrt` and the
//! four basic operations are correctly rounded in IEEE 754 everywhere, so they are
//! bit-reproducible too.
//!
//! The `micromath` feature adds a third type, `F32Fast` (module `scalar::fast`): an `f32` whose
//! `floor, exp, ln, powf, sin, cos, tan, atan2` are micromath's approximations (smaller and
//! faster on a single-precision target, with the error measured in docs/precision.md). The
//! feature only adds that type: `f32` and `f64` compute the same bits with it or without it, so
//! enabling it anywhere in a build changes no other crate's results.

#[cfg(feature = "micromath")]
pub mod fast;
#[cfg(feature = "micromath")]
pub use fast::F32Fast;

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
    /// An exact power of two (2^600 for f64, 2^100 for f32 and F32Fast) that lifts any value
    /// below sqrt(MIN_POSITIVE / EPSILON) out of the subnormals without overflowing.
    const TINY_SCALE: Self;
    /// Number of bits in the representation (32 or 64).
    const BITS: u32;

    /// Converts from `f64`, rounding to nearest.
    fn from_f64(x: f64) -> Self;
    /// Widens to `f64` (exact for every implementation).
    fn to_f64(self) -> f64;
    /// Converts a count or index exactly (below 2^24 for the single-precision types).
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

/// Implements [`Real`] for `$t`, a float stored as `$raw` (`f32` or `f64`): `$wrap` and
/// `$unwrap` convert between the two (`identity` for the plain floats, the newtype's
/// constructor and field for `F32Fast`), and the lists name the backend's function for each
/// one- and two-argument method.
macro_rules! real_impl {
    (
        $t:ty, $raw:ty, $bits:expr, $tiny_scale:expr, $wrap:path, $unwrap:path,
        unary: [$($f1:ident = $p1:path),* $(,)?],
        binary: [$($f2:ident = $p2:path),* $(,)?]
    ) => {
        impl Real for $t {
            const ZERO: Self = $wrap(0.0);
            const ONE: Self = $wrap(1.0);
            const HALF: Self = $wrap(0.5);
            const TWO: Self = $wrap(2.0);
            const PI: Self = $wrap(core::f64::consts::PI as $raw);
            const EPSILON: Self = $wrap(<$raw>::EPSILON);
            const MAX: Self = $wrap(<$raw>::MAX);
            const MIN_POSITIVE: Self = $wrap(<$raw>::MIN_POSITIVE);
            const TINY_SCALE: Self = $wrap($tiny_scale);
            const BITS: u32 = $bits;
            #[inline]
            fn from_f64(x: f64) -> Self {
                $wrap(x as $raw)
            }
            #[inline]
            fn to_f64(self) -> f64 {
                $unwrap(self) as f64
            }
            #[inline]
            fn from_u32(n: u32) -> Self {
                $wrap(n as $raw)
            }
            #[inline]
            fn to_bits_u64(self) -> u64 {
                $unwrap(self).to_bits() as u64
            }
            #[inline]
            fn abs(self) -> Self {
                $wrap(<$raw>::from_bits($unwrap(self).to_bits() & !(1 << ($bits - 1))))
            }
            $(
                #[inline]
                fn $f1(self) -> Self {
                    $wrap($p1($unwrap(self)))
                }
            )*
            $(
                #[inline]
                fn $f2(self, other: Self) -> Self {
                    $wrap($p2($unwrap(self), $unwrap(other)))
                }
            )*
        }
    };
}
#[cfg(feature = "micromath")]
pub(crate) use real_impl;

use core::convert::identity;

real_impl!(
    f64,
    f64,
    64,
    f64::from_bits((1023 + 600) << 52),
    identity,
    identity,
    unary: [
        sqrt = libm::sqrt,
        floor = libm::floor,
        exp = libm::exp,
        ln = libm::log,
        sin = libm::sin,
        cos = libm::cos,
        tan = libm::tan,
    ],
    binary: [powf = libm::pow, atan2 = libm::atan2, hypot = libm::hypot]
);

real_impl!(
    f32,
    f32,
    32,
    f32::from_bits((127 + 100) << 23),
    identity,
    identity,
    unary: [
        sqrt = libm::sqrtf,
        floor = libm::floorf,
        exp = libm::expf,
        ln = libm::logf,
        sin = libm::sinf,
        cos = libm::cosf,
        tan = libm::tanf,
    ],
    binary: [powf = libm::powf, atan2 = libm::atan2f, hypot = libm::hypotf]
);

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
