//! The four eigenvalues of a 4x4 complex matrix, sorted, with a characteristic-polynomial check.
//!
//! Algorithm:
//! 1. Exact diagonal balancing (Parlett-Reinsch with powers of two, so the similarity transform
//!    itself rounds nothing): L mixes entries of very different sizes (nu0 next to 1/nu0, k next
//!    to k^2), and balancing shrinks the norm the backward error is measured against.
//! 2. nalgebra's complex Schur decomposition (Hessenberg reduction + shifted QR), in f64 for
//!    every `R` (nalgebra needs its own `RealField`; f64 is the accurate choice on every target).
//!    The eigenvalues are the diagonal of the triangular factor.
//! 3. The characteristic polynomial `det(s I - M) = s^4 + c3 s^3 + c2 s^2 + c1 s + c0` by the
//!    Faddeev-LeVerrier recursion (exact algebra, a few roundings for 4x4), one guarded Newton
//!    step per eigenvalue on it (kept only if it lowers |p| and moves the root by less than half
//!    its distance to the nearest other root, so clustered roots are never merged), and the
//!    relative residual `|p(s)| / sum_k |c_k| |s|^k` reported.
//! 4. Sorted by real part, largest first (ties: larger imaginary part first).
//!
//! nalgebra does step 2 (its Schur decomposition is allocation-free on a static `Matrix4` and
//! returns `None` rather than panicking when QR does not converge). Its Givens rotations take
//! complex moduli through simba's `hypot`: libm's in a kernel-only build (nalgebra with `libm`,
//! no `std`), but the platform's when any crate in the build enables nalgebra's `std` (the host
//! does), so the Schur values may differ in their last bits between such builds (on x86-64 with
//! glibc they were identical for the 25 Kelvin samples of `tests/stability_modes.rs`); steps 3
//! and 4 run in `R` through the kernel's own libm. nalgebra's `libm-force` feature would pin
//! this.
//!
//! Near a multiple eigenvalue (k -> 0 here: a triple zero with a Jordan block, see
//! `docs/stability.md`) any method's eigenvalues carry errors ~ eps^(1/m) |M|; the residual
//! stays small, and that is what the check certifies: each value is a root of the computed
//! polynomial to within rounding.

use super::complex::{mat_mul, rmat_mul, Cx, Mat4};
use crate::scalar::Real;
use core::fmt;
use nalgebra::{Complex, Matrix4, Schur};

/// Why the eigenvalues could not be computed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum EigenError {
    /// An entry of the matrix is NaN or infinite.
    NonFinite,
    /// The QR iteration did not converge within its iteration cap.
    NotConverged,
}

impl fmt::Display for EigenError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            EigenError::NonFinite => "matrix has a non-finite entry",
            EigenError::NotConverged => "Schur QR iteration did not converge",
        })
    }
}

/// Cap on the QR sweeps of the Schur step (a 4x4 needs ~10-20).
pub const MAX_QR_ITERATIONS: usize = 500;

/// Eigenvalues and how well they satisfy the characteristic polynomial.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spectrum<R> {
    /// The four eigenvalues, largest real part first.
    pub values: [Cx<R>; 4],
    /// Characteristic polynomial coefficients `[c0, c1, c2, c3]` (monic, degree 4).
    pub char_poly: [Cx<R>; 4],
    /// Largest relative residual `|p(s)| / sum_k |c_k| |s|^k` over the four values.
    pub residual: R,
    /// How many guarded Newton steps were accepted (0-4).
    pub polished: u8,
}

impl<R: Real> Spectrum<R> {
    /// The largest real part (the growth rate of the most unstable mode).
    pub fn growth(&self) -> R {
        self.values[0].re
    }
}

/// `det(s I - m)` coefficients `[c0, c1, c2, c3]` by Faddeev-LeVerrier:
/// `M_1 = m, c_{n-1} = -tr M_1; M_k = m (M_{k-1} + c_{n-k+1} I), c_{n-k} = -tr(M_k)/k`.
pub fn char_poly<R: Real>(m: &Mat4<R>) -> [Cx<R>; 4] {
    let mut c = [Cx::ZERO; 4];
    let mut mk = *m;
    let mut coef = trace(&mk).scale(-R::ONE);
    c[3] = coef;
    for k in 2..=4u32 {
        let mut shifted = mk;
        for (d, row) in shifted.iter_mut().enumerate() {
            row[d] += coef;
        }
        mk = mat_mul(m, &shifted);
        coef = trace(&mk).scale(-R::ONE / R::from_u32(k));
        c[(4 - k) as usize] = coef;
    }
    c
}

fn trace<R: Real>(m: &Mat4<R>) -> Cx<R> {
    m[0][0] + m[1][1] + m[2][2] + m[3][3]
}

/// A matrix entry [`balance`] can weigh and scale: real or complex.
trait Entry<R>: Copy {
    /// Its modulus.
    fn size(self) -> R;
    /// `self * s` for real `s` (exact for the powers of two balancing uses).
    fn scaled(self, s: R) -> Self;
}

impl<R: Real> Entry<R> for R {
    #[inline]
    fn size(self) -> R {
        self.abs()
    }
    #[inline]
    fn scaled(self, s: R) -> Self {
        self * s
    }
}

impl<R: Real> Entry<R> for Cx<R> {
    #[inline]
    fn size(self) -> R {
        self.abs()
    }
    #[inline]
    fn scaled(self, s: R) -> Self {
        self.scale(s)
    }
}

/// Exact power-of-two diagonal balancing of a 4x4 matrix (returns the balanced copy): row and
/// column i are scaled by 1/f and f, f a power of two, until each off-diagonal row sum is
/// within a factor 2 of its column sum (Parlett & Reinsch, Numer. Math. 13 (1969) 293-304).
fn balance<R: Real, E: Entry<R>>(m: &[[E; 4]; 4]) -> [[E; 4]; 4] {
    let mut b = *m;
    let two = R::TWO;
    for _sweep in 0..16 {
        let mut changed = false;
        for i in 0..4 {
            let mut col = R::ZERO;
            let mut row = R::ZERO;
            for (j, bj) in b.iter().enumerate() {
                if j != i {
                    col += bj[i].size();
                    row += b[i][j].size();
                }
            }
            if !(col > R::ZERO && row > R::ZERO) {
                continue;
            }
            let mut f = R::ONE;
            let sum = col + row;
            let (mut c, mut r) = (col, row);
            while c < r / two {
                c *= two;
                r /= two;
                f *= two;
            }
            while c > r * two {
                c /= two;
                r *= two;
                f /= two;
            }
            if c + r < R::from_f64(0.95) * sum {
                changed = true;
                let inv = R::ONE / f;
                for z in b[i].iter_mut() {
                    *z = z.scaled(inv);
                }
                for bj in b.iter_mut() {
                    bj[i] = bj[i].scaled(f);
                }
            }
        }
        if !changed {
            break;
        }
    }
    b
}

/// The eigenvalues of `m`, sorted by real part (largest first), with the residual check.
pub fn eigenvalues<R: Real>(m: &Mat4<R>) -> Result<Spectrum<R>, EigenError> {
    if !m.iter().all(|row| row.iter().all(|z| z.is_finite())) {
        return Err(EigenError::NonFinite);
    }
    let b = balance(m);
    let na = Matrix4::from_fn(|i, j| {
        let z = b[i][j];
        Complex::new(z.re.to_f64(), z.im.to_f64())
    });
    let schur =
        Schur::try_new(na, f64::EPSILON, MAX_QR_ITERATIONS).ok_or(EigenError::NotConverged)?;
    let (_, t) = schur.unpack();
    let mut vals = [Cx::<R>::ZERO; 4];
    for (d, v) in vals.iter_mut().enumerate() {
        let z = t[(d, d)];
        *v = Cx::new(R::from_f64(z.re), R::from_f64(z.im));
    }
    if !vals.iter().all(|v| v.is_finite()) {
        return Err(EigenError::NotConverged);
    }
    finish(vals, char_poly(m))
}

/// Guarded Newton polish on the characteristic polynomial `cp`, residuals, sorting.
fn finish<R: Real>(mut vals: [Cx<R>; 4], cp: [Cx<R>; 4]) -> Result<Spectrum<R>, EigenError> {
    let mut polished = 0u8;
    let snapshot = vals;
    // Comparisons on squared moduli (same order as the moduli; no hypot in the loop).
    for (i, v) in vals.iter_mut().enumerate() {
        let (p, dp) = horner(&cp, *v);
        let step = p / dp;
        if !step.is_finite() {
            continue;
        }
        let mut gap2 = R::MAX;
        for (j, o) in snapshot.iter().enumerate() {
            if j != i {
                gap2 = gap2.min((*o - snapshot[i]).norm_sqr());
            }
        }
        let cand = *v - step;
        let (pc, _) = horner(&cp, cand);
        // |step| < gap / 2 and |p(cand)| < |p(v)|.
        if step.norm_sqr() * R::from_f64(4.0) < gap2 && pc.norm_sqr() < p.norm_sqr() {
            *v = cand;
            polished += 1;
        }
    }
    let c_abs = cp.map(|c| c.abs());
    let mut residual = R::ZERO;
    for v in vals.iter() {
        let (p, _) = horner(&cp, *v);
        let sa = v.abs();
        let mut scale = R::ZERO;
        let mut pow = R::ONE;
        for ck in c_abs.iter() {
            scale += *ck * pow;
            pow *= sa;
        }
        // pow = |s|^4 now: the leading term's size.
        scale += pow;
        residual = residual.max(p.abs() / scale);
    }
    sort_desc(&mut vals);
    Ok(Spectrum {
        values: vals,
        char_poly: cp,
        residual,
        polished,
    })
}

/// p(s) and p'(s) for the monic quartic with coefficients `c`, by Horner.
fn horner<R: Real>(c: &[Cx<R>; 4], s: Cx<R>) -> (Cx<R>, Cx<R>) {
    let mut p = Cx::ONE;
    let mut dp = Cx::ZERO;
    for k in (0..4).rev() {
        dp = dp * s + p;
        p = p * s + c[k];
    }
    (p, dp)
}

/// The eigenvalues of a *real* 4x4 matrix, as [`eigenvalues`] computes them but with the real
/// Schur decomposition (Francis double-shift QR on real arithmetic: ~3x cheaper than the complex
/// one). Same balancing, Faddeev-LeVerrier polynomial (real coefficients), guarded Newton polish
/// and residual as [`eigenvalues`]; complex eigenvalues come in conjugate pairs.
pub fn eigenvalues_real<R: Real>(m: &[[R; 4]; 4]) -> Result<Spectrum<R>, EigenError> {
    if !m.iter().all(|row| row.iter().all(|z| z.is_finite())) {
        return Err(EigenError::NonFinite);
    }
    let b = balance(m);
    let na = Matrix4::from_fn(|i, j| b[i][j].to_f64());
    let schur =
        Schur::try_new(na, f64::EPSILON, MAX_QR_ITERATIONS).ok_or(EigenError::NotConverged)?;
    let ev = schur.complex_eigenvalues();
    let mut vals = [Cx::<R>::ZERO; 4];
    for (v, z) in vals.iter_mut().zip(ev.iter()) {
        *v = Cx::new(R::from_f64(z.re), R::from_f64(z.im));
    }
    if !vals.iter().all(|v| v.is_finite()) {
        return Err(EigenError::NotConverged);
    }
    finish(vals, char_poly_real(m))
}

/// [`char_poly`] for a real matrix (real Faddeev-LeVerrier), as complex coefficients.
fn char_poly_real<R: Real>(m: &[[R; 4]; 4]) -> [Cx<R>; 4] {
    let mut c = [Cx::ZERO; 4];
    let mut mk = *m;
    let tr = |a: &[[R; 4]; 4]| a[0][0] + a[1][1] + a[2][2] + a[3][3];
    let mut coef = -tr(&mk);
    c[3] = Cx::real(coef);
    for k in 2..=4u32 {
        let mut shifted = mk;
        for (d, row) in shifted.iter_mut().enumerate() {
            row[d] += coef;
        }
        mk = rmat_mul(m, &shifted);
        coef = -tr(&mk) / R::from_u32(k);
        c[(4 - k) as usize] = Cx::real(coef);
    }
    c
}

/// Insertion sort by real part, largest first; ties by imaginary part, largest first.
fn sort_desc<R: Real>(v: &mut [Cx<R>; 4]) {
    for i in 1..4 {
        let mut j = i;
        while j > 0 {
            let (x, y) = (v[j - 1], v[j]);
            let swap = y.re > x.re || (y.re == x.re && y.im > x.im);
            if !swap {
                break;
            }
            v.swap(j - 1, j);
            j -= 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn diag(d: [f64; 4]) -> Mat4<f64> {
        let mut m = [[Cx::ZERO; 4]; 4];
        for (i, di) in d.iter().enumerate() {
            m[i][i] = Cx::real(*di);
        }
        m
    }

    #[test]
    fn triangular_matrix_gives_its_diagonal_sorted() {
        let mut m = diag([-1.0, 3.0, 0.5, -2.0]);
        m[0][3] = Cx::new(7.0, 1.0);
        m[1][2] = Cx::new(-4.0, 2.0);
        let s = eigenvalues(&m).unwrap();
        let re: [f64; 4] = core::array::from_fn(|i| s.values[i].re);
        // Distinct well-separated eigenvalues of a triangular matrix: a few ulps of |M| ~ 8.
        for (got, want) in re.iter().zip([3.0, 0.5, -1.0, -2.0]) {
            assert!((got - want).abs() < 1e-13, "{got} vs {want}");
        }
        assert!(s.residual < 1e-14);
    }

    #[test]
    fn char_poly_of_companion_recovers_coefficients() {
        // Companion matrix of s^4 + c3 s^3 + ... + c0: exact integers, so exact arithmetic.
        let c = [2.0, -3.0, 0.5, 1.0];
        let mut m = [[Cx::ZERO; 4]; 4];
        for i in 1..4 {
            m[i][i - 1] = Cx::ONE;
        }
        for i in 0..4 {
            m[i][3] = Cx::real(-c[i]);
        }
        let cp = char_poly(&m);
        for i in 0..4 {
            assert!((cp[i].re - c[i]).abs() < 1e-14 && cp[i].im.abs() < 1e-14);
        }
    }

    #[test]
    fn non_finite_is_an_error() {
        let mut m = diag([1.0; 4]);
        m[2][1] = Cx::new(f64::NAN, 0.0);
        assert_eq!(eigenvalues(&m), Err(EigenError::NonFinite));
    }
}
