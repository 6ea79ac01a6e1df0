//! A seeded random generator that gives the same numbers on every platform.
//!
//! xoshiro256** (Blackman & Vigna, 2018) seeded through SplitMix64, with uniform doubles from the
//! top 53 bits and normal deviates by the Box-Muller transform (libm's `log`, `sqrt`, `sin`,
//! `cos` through [`Real`], so the stream is bit-identical on x86_64 and Cortex-M).

use crate::Real;

/// The xoshiro256** generator.
#[derive(Clone, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Rng {
    s: [u64; 4],
}

impl Rng {
    /// A generator from a 64-bit seed (any seed, zero included, gives a good state).
    pub fn new(seed: u64) -> Self {
        let mut z = seed;
        let mut next = || {
            z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut x = z;
            x = (x ^ (x >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            x = (x ^ (x >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            x ^ (x >> 31)
        };
        Self {
            s: [next(), next(), next(), next()],
        }
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        let s = &mut self.s;
        let result = s[1].wrapping_mul(5).rotate_left(7).wrapping_mul(9);
        let t = s[1] << 17;
        s[2] ^= s[0];
        s[3] ^= s[1];
        s[1] ^= s[2];
        s[0] ^= s[3];
        s[2] ^= t;
        s[3] = s[3].rotate_left(45);
        result
    }

    /// Uniform on [0, 1), from the top 53 bits (exact in f64; rounded for f32).
    pub fn uniform<R: Real>(&mut self) -> R {
        let bits = self.next_u64() >> 11;
        R::from_f64(bits as f64 * (1.0 / (1u64 << 53) as f64))
    }

    /// A standard normal deviate (Box-Muller; one of the pair is used, so the stream does not
    /// depend on hidden cached state).
    pub fn normal<R: Real>(&mut self) -> R {
        // 1 - u lies in (0, 1], so the logarithm is finite.
        let u1 = 1.0 - self.uniform::<f64>();
        let u2 = self.uniform::<f64>();
        let r = (-2.0 * Real::ln(u1)).sqrt();
        R::from_f64(r * Real::cos(2.0 * core::f64::consts::PI * u2))
    }
}

#[cfg(test)]
mod tests {
    use super::Rng;

    #[test]
    fn same_seed_same_stream_different_seed_different_stream() {
        let (mut a, mut b, mut c) = (Rng::new(7), Rng::new(7), Rng::new(8));
        for _ in 0..100 {
            let (x, y, z) = (a.next_u64(), b.next_u64(), c.next_u64());
            assert_eq!(x, y);
            assert_ne!(x, z);
        }
    }

    #[test]
    fn normal_deviates_have_unit_variance() {
        // 10^5 samples: the standard error of the variance is sqrt(2/n) = 0.0045, of the mean
        // 0.0032; 5 sigma bounds.
        let mut rng = Rng::new(1);
        let n = 100_000;
        let (mut s1, mut s2) = (0.0f64, 0.0f64);
        for _ in 0..n {
            let z: f64 = rng.normal();
            s1 += z;
            s2 += z * z;
        }
        let mean = s1 / n as f64;
        let var = s2 / n as f64 - mean * mean;
        assert!(mean.abs() < 0.016, "mean {mean}");
        assert!((var - 1.0).abs() < 0.023, "variance {var}");
    }
}
