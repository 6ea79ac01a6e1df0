//! Bracketed scalar root finding: Brent's method (inverse quadratic interpolation, secant and
//! bisection).
//!
//! Source: R. P. Brent, *Algorithms for Minimization without Derivatives* (1973), ch. 4
//! (`zeroin`). The function may fail (`Result`): its error is handed back unchanged, wrapped
//! in [`RootError::Function`].

use crate::Real;
use core::fmt;

/// A converged root with its status.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Root<R> {
    /// The root.
    pub x: R,
    /// f(x).
    pub residual: R,
    /// Function evaluations used.
    pub evaluations: u32,
    /// Final bracket width.
    pub width: R,
}

/// Why no root was returned.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum RootError<R, E> {
    /// f(a) and f(b) have the same sign.
    NoBracket {
        /// f at the lower end.
        fa: R,
        /// f at the upper end.
        fb: R,
    },
    /// f returned NaN or infinity.
    NonFinite,
    /// The iteration cap was hit; the best point so far.
    MaxIterations {
        /// Best point.
        x: R,
        /// f there.
        residual: R,
    },
    /// The function itself failed.
    Function(E),
}

impl<R: Real, E: fmt::Display> fmt::Display for RootError<R, E> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RootError::NoBracket { fa, fb } => {
                write!(f, "root not bracketed: f(a) = {fa}, f(b) = {fb}")
            }
            RootError::NonFinite => f.write_str("function value not finite"),
            RootError::MaxIterations { x, residual } => write!(
                f,
                "root finder did not converge: best x = {x}, f = {residual}"
            ),
            RootError::Function(e) => write!(f, "{e}"),
        }
    }
}

/// Finds x in [a, b] with f(x) = 0 to |dx| <= `xtol` (plus 4 eps |x|), given a sign change.
/// Also stops when |f| <= `ftol`.
pub fn brent<R: Real, E, F>(
    f: &mut F,
    a: R,
    b: R,
    xtol: R,
    ftol: R,
    max_iter: u32,
) -> Result<Root<R>, RootError<R, E>>
where
    F: FnMut(R) -> Result<R, E>,
{
    let mut evals = 0u32;
    let mut eval = |x: R, evals: &mut u32| -> Result<R, RootError<R, E>> {
        *evals += 1;
        let v = f(x).map_err(RootError::Function)?;
        if v.is_finite() {
            Ok(v)
        } else {
            Err(RootError::NonFinite)
        }
    };
    let (mut a, mut b) = (a, b);
    let mut fa = eval(a, &mut evals)?;
    let mut fb = eval(b, &mut evals)?;
    brent_from(
        &mut eval, &mut a, &mut b, &mut fa, &mut fb, xtol, ftol, max_iter, &mut evals,
    )
}

/// Brent's iteration from a bracket with known end values (avoids re-evaluating them).
#[allow(clippy::too_many_arguments)]
fn brent_from<R: Real, E, G>(
    eval: &mut G,
    a: &mut R,
    b: &mut R,
    fa: &mut R,
    fb: &mut R,
    xtol: R,
    ftol: R,
    max_iter: u32,
    evals: &mut u32,
) -> Result<Root<R>, RootError<R, E>>
where
    G: FnMut(R, &mut u32) -> Result<R, RootError<R, E>>,
{
    let two = R::TWO;
    let three = R::from_f64(3.0);
    if *fa == R::ZERO {
        return Ok(Root {
            x: *a,
            residual: *fa,
            evaluations: *evals,
            width: R::ZERO,
        });
    }
    if (*fa > R::ZERO) == (*fb > R::ZERO) && *fb != R::ZERO {
        return Err(RootError::NoBracket { fa: *fa, fb: *fb });
    }
    let mut c = *a;
    let mut fc = *fa;
    let mut d = *b - *a;
    let mut e = d;
    for _ in 0..max_iter {
        if (*fb > R::ZERO) == (fc > R::ZERO) {
            c = *a;
            fc = *fa;
            d = *b - *a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            *a = *b;
            *b = c;
            c = *a;
            *fa = *fb;
            *fb = fc;
            fc = *fa;
        }
        let tol = two * R::EPSILON * b.abs() * two + xtol * R::HALF;
        let m = (c - *b) * R::HALF;
        if m.abs() <= tol || fb.abs() <= ftol {
            return Ok(Root {
                x: *b,
                residual: *fb,
                evaluations: *evals,
                width: (c - *b).abs(),
            });
        }
        if e.abs() >= tol && fa.abs() > fb.abs() {
            let s = *fb / *fa;
            let (mut p, mut q);
            if *a == c {
                p = two * m * s;
                q = R::ONE - s;
            } else {
                let qq = *fa / fc;
                let r = *fb / fc;
                p = s * (two * m * qq * (qq - r) - (*b - *a) * (r - R::ONE));
                q = (qq - R::ONE) * (r - R::ONE) * (s - R::ONE);
            }
            if p > R::ZERO {
                q = -q;
            } else {
                p = -p;
            }
            if two * p < (three * m * q - (tol * q).abs()).min((e * q).abs()) {
                e = d;
                d = p / q;
            } else {
                d = m;
                e = m;
            }
        } else {
            d = m;
            e = m;
        }
        *a = *b;
        *fa = *fb;
        *b += if d.abs() > tol {
            d
        } else if m > R::ZERO {
            tol
        } else {
            -tol
        };
        *fb = eval(*b, evals)?;
    }
    Err(RootError::MaxIterations {
        x: *b,
        residual: *fb,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_cube_root_of_two() {
        let r =
            brent::<f64, (), _>(&mut |x| Ok(x * x * x - 2.0), 0.0, 2.0, 1e-14, 0.0, 100).unwrap();
        assert!((r.x - libm::cbrt(2.0)).abs() < 1e-13);
        assert!(r.evaluations < 20);
        assert!(matches!(
            brent::<f64, (), _>(&mut |x| Ok(x * x + 1.0), -1.0, 1.0, 1e-12, 0.0, 50),
            Err(RootError::NoBracket { .. })
        ));
        assert_eq!(
            brent::<f64, u8, _>(&mut |_| Err(7), 0.0, 1.0, 1e-12, 0.0, 50),
            Err(RootError::Function(7))
        );
    }
}
