//! The exponential of a 4x4 complex matrix by scaling and squaring with Pade approximants.
//!
//! Source: N. J. Higham, "The scaling and squaring method for the matrix exponential
//! revisited", SIAM J. Matrix Anal. Appl. 26 (2005) 1179-1193, Algorithm 2.3 (the algorithm
//! behind MATLAB's `expm`). With `|A|_1` the 1-norm, the diagonal [m/m] Pade approximant
//!
//! ```text
//! r_m(A) = q_m(A)^-1 p_m(A),  p_m(x) = sum_j b_j x^j,  q_m(x) = p_m(-x)
//! ```
//!
//! is used directly for `m` in {3, 5, 7, 9} when `|A|_1 <= theta_m`; otherwise
//! `A <- A / 2^s` with the least `s >= 0` such that `|A / 2^s|_1 <= theta_13`, then
//! `exp(A) = r_13(A / 2^s)^(2^s)` (s squarings). The `theta_m` of Higham's table 2.3 bound the
//! backward error of `r_m` by the unit roundoff of IEEE double: `exp(A) = r_m(A)` is the exact
//! exponential of `A + E` with `|E| <= 2^-53 |A|`. The split into even and odd parts,
//! `p_m(A) = V + U`, `q_m(A) = V - U`, costs 3 (m = 5), 4 (m = 7, 9) or 6 (m = 13) products;
//! `(V - U) X = V + U` is solved by nalgebra's LU with partial pivoting. Scaling by `2^-s` is
//! exact.
//!
//! Why not nalgebra's own `Matrix::exp` (the same Higham algorithm, with Al-Mohy and Higham's
//! refinement): it ends in `q.lu().solve(&p).unwrap()`, a panic on a singular or non-finite
//! denominator, where the kernel returns [`ExpmError`]; and it chooses the degree through
//! `powf` of matrix norms, computed by simba, which uses the platform's libm (`std`'s `f64`
//! functions) as soon as any crate in the build enables nalgebra's `std` feature (the host
//! does), so its bits would depend on the platform and on the build. This version needs only
//! arithmetic and exact halvings, so it gives the same bits on every target.
//!
//! Cost for the Kelvin-mode propagator (`|A|_1` up to ~100): ~6 + 1.5 + s products of 4x4
//! complex matrices, s <= 5. Nothing is allocated; non-finite input or a singular `q_m` (which
//! the `theta_m` bounds exclude in exact arithmetic) is an [`ExpmError`], never a panic.

use super::complex::{identity, mat_axpy, mat_mul, norm1, Cx, Mat4};
use crate::scalar::Real;
use core::fmt;
use nalgebra::{Complex, Matrix4};

/// Why a matrix exponential could not be formed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum ExpmError {
    /// An entry of the argument (or of the result) is NaN or infinite.
    NonFinite,
    /// The Pade denominator q_m(A) was numerically singular.
    Singular,
}

impl fmt::Display for ExpmError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            ExpmError::NonFinite => "matrix exponential: non-finite entry",
            ExpmError::Singular => "matrix exponential: singular Pade denominator",
        })
    }
}

/// Higham (2005), table 2.3: the largest `|A|_1` for which `r_m` is accurate to double
/// precision, m = 3, 5, 7, 9, 13.
const THETA: [f64; 5] = [
    1.495_585_217_958_292e-2,
    2.539_398_330_063_23e-1,
    9.504_178_996_162_932e-1,
    2.097_847_961_257_068e0,
    5.371_920_351_148_152e0,
];

const B3: [f64; 4] = [120.0, 60.0, 12.0, 1.0];
const B5: [f64; 6] = [30240.0, 15120.0, 3360.0, 420.0, 30.0, 1.0];
const B7: [f64; 8] = [
    17_297_280.0,
    8_648_640.0,
    1_995_840.0,
    277_200.0,
    25_200.0,
    1_512.0,
    56.0,
    1.0,
];
const B9: [f64; 10] = [
    17_643_225_600.0,
    8_821_612_800.0,
    2_075_673_600.0,
    302_702_400.0,
    30_270_240.0,
    2_162_160.0,
    110_880.0,
    3_960.0,
    90.0,
    1.0,
];
const B13: [f64; 14] = [
    64_764_752_532_480_000.0,
    32_382_376_266_240_000.0,
    7_771_770_303_897_600.0,
    1_187_353_796_428_800.0,
    129_060_195_264_000.0,
    10_559_470_521_600.0,
    670_442_572_800.0,
    33_522_128_640.0,
    1_323_241_920.0,
    40_840_800.0,
    960_960.0,
    16_380.0,
    182.0,
    1.0,
];

/// Squarings cap: `|A|_1 <= theta_13 2^MAX_SQUARINGS` covers every finite f64 norm.
const MAX_SQUARINGS: i32 = 1100;

/// `exp(a)` (see the module doc). Also returns the number of squarings `s` used.
///
/// ```
/// use granshear_kernel::solve::complex::{Cx, Mat4};
/// use granshear_kernel::solve::expm::expm;
/// // A rotation generator: exp([[0, -w], [w, 0]]) = [[cos w, -sin w], [sin w, cos w]].
/// let w = 2.5f64;
/// let mut a: Mat4<f64> = [[Cx::ZERO; 4]; 4];
/// a[0][1] = Cx::real(-w);
/// a[1][0] = Cx::real(w);
/// let (e, _) = expm(&a).unwrap();
/// assert!((e[0][0].re - w.cos()).abs() < 1e-14 && (e[1][0].re - w.sin()).abs() < 1e-14);
/// assert!((e[2][2].re - 1.0).abs() < 1e-15);
/// ```
pub fn expm<R: Real>(a: &Mat4<R>) -> Result<(Mat4<R>, u32), ExpmError> {
    let norm = norm1(a);
    if !norm.is_finite() {
        return Err(ExpmError::NonFinite);
    }
    let a2 = mat_mul(a, a);
    if norm <= R::from_f64(THETA[0]) {
        return pade_odd(a, &a2, &B3).map(|e| (e, 0));
    }
    if norm <= R::from_f64(THETA[1]) {
        return pade_odd(a, &a2, &B5).map(|e| (e, 0));
    }
    if norm <= R::from_f64(THETA[2]) {
        return pade_odd(a, &a2, &B7).map(|e| (e, 0));
    }
    if norm <= R::from_f64(THETA[3]) {
        return pade_odd(a, &a2, &B9).map(|e| (e, 0));
    }
    // s = max(0, ceil(log2(|A|_1 / theta_13))), found by exact halvings.
    let theta13 = R::from_f64(THETA[4]);
    let mut s = 0i32;
    let mut scale = R::ONE;
    let mut scaled_norm = norm;
    while scaled_norm > theta13 && s < MAX_SQUARINGS {
        scaled_norm *= R::HALF;
        scale *= R::HALF;
        s += 1;
    }
    let mut b = *a;
    for z in b.iter_mut().flatten() {
        *z = z.scale(scale);
    }
    let b2 = mat_mul(&b, &b);
    let mut e = pade13(&b, &b2)?;
    for _ in 0..s {
        e = mat_mul(&e, &e);
    }
    if !e.iter().flatten().all(|z| z.is_finite()) {
        return Err(ExpmError::NonFinite);
    }
    Ok((e, s.unsigned_abs()))
}

/// `r_m(a)` for m = 3, 5, 7, 9 from the coefficients `b` (length m + 1), given `a2 = a^2`:
/// `U = a sum_i b_(2i+1) a^(2i)`, `V = sum_i b_(2i) a^(2i)`, with the even powers formed once.
fn pade_odd<R: Real>(a: &Mat4<R>, a2: &Mat4<R>, b: &[f64]) -> Result<Mat4<R>, ExpmError> {
    let id = identity::<R>();
    let mut pow = id;
    let mut u_inner = [[Cx::ZERO; 4]; 4];
    let mut v = [[Cx::ZERO; 4]; 4];
    for (i, pair) in b.chunks(2).enumerate() {
        if i > 0 {
            pow = mat_mul(&pow, a2);
        }
        if let [even, odd] = pair {
            v = mat_axpy(&v, R::from_f64(*even), &pow);
            u_inner = mat_axpy(&u_inner, R::from_f64(*odd), &pow);
        }
    }
    let u = mat_mul(a, &u_inner);
    solve_pade(&u, &v)
}

/// `r_13(a)` (Higham's (2.20)-(2.21) grouping: 6 products), given `a2 = a^2`.
fn pade13<R: Real>(a: &Mat4<R>, a2: &Mat4<R>) -> Result<Mat4<R>, ExpmError> {
    let b = |j: usize| R::from_f64(B13.get(j).copied().unwrap_or(0.0));
    let id = identity::<R>();
    let a4 = mat_mul(a2, a2);
    let a6 = mat_mul(&a4, a2);
    let lin = |c6: R, c4: R, c2: R, c0: R| {
        let mut m = mat_axpy(
            &mat_axpy(&a6.map(|r| r.map(|z| z.scale(c6))), c4, &a4),
            c2,
            a2,
        );
        m = mat_axpy(&m, c0, &id);
        m
    };
    let u_hi = mat_mul(&a6, &lin(b(13), b(11), b(9), R::ZERO));
    let u_inner = mat_axpy(&u_hi, R::ONE, &lin(b(7), b(5), b(3), b(1)));
    let u = mat_mul(a, &u_inner);
    let v_hi = mat_mul(&a6, &lin(b(12), b(10), b(8), R::ZERO));
    let v = mat_axpy(&v_hi, R::ONE, &lin(b(6), b(4), b(2), b(0)));
    solve_pade(&u, &v)
}

/// Solves `(v - u) x = v + u` by LU with partial pivoting.
fn solve_pade<R: Real>(u: &Mat4<R>, v: &Mat4<R>) -> Result<Mat4<R>, ExpmError> {
    let q = mat_axpy(v, -R::ONE, u);
    let p = mat_axpy(v, R::ONE, u);
    solve4(&q, &p)
}

/// `x = q^-1 p` for 4x4 complex matrices by nalgebra's LU decomposition with partial pivoting
/// (pivots by `|re| + |im|`), in f64 for every `R` as [`super::eigen`] does: arithmetic only,
/// so the bits do not depend on the platform's libm, and allocation-free on a static `Matrix4`.
fn solve4<R: Real>(q: &Mat4<R>, p: &Mat4<R>) -> Result<Mat4<R>, ExpmError> {
    let finite = |m: &Mat4<R>| m.iter().flatten().all(|z| z.is_finite());
    if !(finite(q) && finite(p)) {
        return Err(ExpmError::NonFinite);
    }
    let wide = |m: &Mat4<R>| {
        Matrix4::from_fn(|i, j| {
            let z = m[i][j];
            Complex::new(z.re.to_f64(), z.im.to_f64())
        })
    };
    let x = wide(q).lu().solve(&wide(p)).ok_or(ExpmError::Singular)?;
    let out: Mat4<R> = core::array::from_fn(|i| {
        core::array::from_fn(|j| {
            let z = x[(i, j)];
            Cx::new(R::from_f64(z.re), R::from_f64(z.im))
        })
    });
    if !finite(&out) {
        return Err(ExpmError::NonFinite);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solve::complex::norm_frobenius;

    fn taylor(a: &Mat4<f64>) -> Mat4<f64> {
        // exp by a long Taylor series with scaling 2^-10 and squaring (independent path).
        let s = 10;
        let b = a.map(|r| r.map(|z| z.scale(1.0 / f64::from(1u32 << s))));
        let mut term = identity::<f64>();
        let mut sum = identity::<f64>();
        for k in 1..30 {
            term = mat_mul(&term, &b).map(|r| r.map(|z| z.scale(1.0 / f64::from(k))));
            sum = mat_axpy(&sum, 1.0, &term);
        }
        for _ in 0..s {
            sum = mat_mul(&sum, &sum);
        }
        sum
    }

    #[test]
    fn agrees_with_scaled_taylor_for_every_pade_degree() {
        let base: Mat4<f64> = core::array::from_fn(|i| {
            core::array::from_fn(|j| {
                let x = (i * 4 + j) as f64;
                Cx::new((0.37 * x).sin(), (0.91 * x + 0.3).cos() * 0.5)
            })
        });
        // Norms spanning m = 3, 5, 7, 9 and 13 with 0, 1 and several squarings.
        for scale in [1e-3, 0.05, 0.2, 0.4, 1.0, 3.0, 10.0] {
            let a = base.map(|r| r.map(|z| z.scale(scale)));
            let (e, _) = expm(&a).unwrap();
            let t = taylor(&a);
            let err = norm_frobenius(&mat_axpy(&e, -1.0, &t)) / norm_frobenius(&t);
            // Both are accurate to ~ cond(exp) eps; |A| <= 30 here: 1e-12 is generous.
            assert!(err < 1e-12, "scale {scale}: {err}");
        }
    }

    #[test]
    fn diagonal_decay_is_exact_to_rounding() {
        let mut a = [[Cx::ZERO; 4]; 4];
        let d = [-80.0, -3.0, 0.0, 0.5];
        for (i, di) in d.iter().enumerate() {
            a[i][i] = Cx::new(*di, 0.25 * i as f64);
        }
        let (e, s) = expm(&a).unwrap();
        assert!(s >= 4);
        for (i, di) in d.iter().enumerate() {
            let want = Cx::new(
                di.exp() * (0.25 * i as f64).cos(),
                di.exp() * (0.25 * i as f64).sin(),
            );
            // Relative accuracy even for e^-80: squaring a diagonal is exact up to rounding.
            assert!((e[i][i] - want).abs() <= 1e-13 * want.abs(), "{i}");
        }
    }

    #[test]
    fn non_finite_is_an_error() {
        let mut a = [[Cx::ZERO; 4]; 4];
        a[1][2] = Cx::new(f64::NAN, 0.0);
        assert_eq!(expm(&a), Err(ExpmError::NonFinite));
        a[1][2] = Cx::new(1e308, 0.0);
        a[2][1] = Cx::new(1e308, 0.0);
        assert!(expm(&a).is_err());
    }
}
