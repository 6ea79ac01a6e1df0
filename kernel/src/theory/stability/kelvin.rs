//! Shearing (Kelvin) modes (thesis sec. 7.3.3, (7.28)-(7.30)).
//!
//! A perturbation `X(t) exp(i k_x0 x + i k_y(t) y)` with `k_y(t) = k_y0 - a k_x0 t` is carried by
//! the base flow without distortion, and its amplitudes obey the *non-autonomous* linear system
//! `dX/dt = L(k_x0, k_y(t)) X` (the thesis's `A0 + A1 t + A2 t^2`; its (7.28) omits the factor a).
//! Eigenvalues of the frozen L(t) are only instantaneous growth rates; the amplification must be
//! integrated.
//!
//! Norm: the variables are made dimensionless with the base state,
//! `X~ = (nu'/nu0, u_x'/theta0^(1/2), u_y'/theta0^(1/2), theta'/theta0)` (`S X`), so that the
//! Euclidean norm weighs a relative density, a Mach-like velocity and a relative temperature
//! change alike. The amplification is the largest singular value of the propagator,
//! `G(t) = max_X0 |X~(t)| / |X~(0)| = ||S Phi(t) S^-1||_2`: the growth of the optimal initial
//! perturbation (a non-normal L gives transient growth that no eigenvalue shows).
//!
//! Algorithm: the propagator `Phi~` (4x4 complex = 32 reals, `Phi~(0) = I`) is integrated with
//! the adaptive Dormand-Prince 5(4) of [`crate::solve::ode`] from sample time to sample time
//! (the controller's tolerance bounds the local error per step; the step also respects the
//! explicit stability limit ~ 3.3 / |lambda_max| automatically, since an unstable step fails the
//! error test). At each sample: `G = sqrt(lambda_max(Phi~^H Phi~))` (eigenvalues of the Hermitian
//! product by [`super::eigen`]), the optimal output direction `u1` by repeated squaring of
//! `Phi~ Phi~^H` (converges as (lambda2/lambda1)^(2^n)), and the instantaneous growth
//! `d ln G / dt = Re(u1^H L~(t) u1)` (the derivative of the top singular value). The density
//! amplification is the norm of the first row of `Phi~`.

use super::complex::{mat_mul, mat_vec, Cx, Mat4};
use super::eigen::{eigenvalues, EigenError};
use super::operator::Coefficients;
use crate::scalar::Real;
use crate::solve::ode::{Dopri5, OdeError, OdeOptions, OdeReport};
use core::fmt;

/// Why a Kelvin-mode integration failed.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum KelvinError<R> {
    /// Sample times must be finite, >= 0 and non-decreasing; the output slice at least as long.
    Times,
    /// The ODE integrator stopped.
    Ode(OdeError<R>),
    /// An eigenvalue computation failed.
    Eigen(EigenError),
}

impl<R: Real> fmt::Display for KelvinError<R> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            KelvinError::Times => f.write_str(
                "sample times must be finite, non-negative and non-decreasing, with room for each",
            ),
            KelvinError::Ode(e) => write!(f, "Kelvin-mode integration: {e}"),
            KelvinError::Eigen(e) => write!(f, "Kelvin-mode spectrum: {e}"),
        }
    }
}

/// One sample of a shearing mode.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct KelvinSample<R> {
    /// Time.
    pub t: R,
    /// The current k_y(t) = k_y0 - a k_x0 t.
    pub ky: R,
    /// G(t) = ||S Phi(t) S^-1||_2, the optimal amplification since t = 0.
    pub amplification: R,
    /// The optimal amplification of the density alone, `max_X0 |nu'(t)/nu0| / |X~(0)|` (the
    /// norm of the first row of `S Phi S^-1`): clustering, as opposed to the algebraic
    /// lift-up of u_x by u_y that dominates G at small k_x0.
    pub density: R,
    /// d ln G / dt at t.
    pub growth: R,
    /// Largest real part of the eigenvalues of the frozen L(k_x0, k_y(t)).
    pub frozen: R,
}

/// The dimensionless operator `S L S^-1` at time t.
fn scaled_matrix<R: Real>(c: &Coefficients<R>, s: &[R; 4], kx0: R, ky0: R, t: R) -> Mat4<R> {
    let mut m = c.matrix(kx0, ky0 - c.a * kx0 * t);
    for (i, row) in m.iter_mut().enumerate() {
        for (j, z) in row.iter_mut().enumerate() {
            *z = z.scale(s[i] / s[j]);
        }
    }
    m
}

fn unpack<R: Real>(y: &[R; 32]) -> Mat4<R> {
    let mut m = [[Cx::ZERO; 4]; 4];
    for (r, row) in m.iter_mut().enumerate() {
        for (c, z) in row.iter_mut().enumerate() {
            let k = 2 * (4 * r + c);
            *z = Cx::new(y[k], y[k + 1]);
        }
    }
    m
}

fn pack<R: Real>(m: &Mat4<R>) -> [R; 32] {
    let mut y = [R::ZERO; 32];
    for (r, row) in m.iter().enumerate() {
        for (c, z) in row.iter().enumerate() {
            let k = 2 * (4 * r + c);
            y[k] = z.re;
            y[k + 1] = z.im;
        }
    }
    y
}

fn adjoint<R: Real>(m: &Mat4<R>) -> Mat4<R> {
    let mut a = [[Cx::ZERO; 4]; 4];
    for (r, row) in m.iter().enumerate() {
        for (c, z) in row.iter().enumerate() {
            a[c][r] = z.conj();
        }
    }
    a
}

/// Squarings used to extract the top singular direction.
const SQUARINGS: u32 = 40;

/// `(G, u1)`: the largest singular value of `phi` and its output direction (unit vector).
fn top_singular<R: Real>(phi: &Mat4<R>) -> Result<(R, [Cx<R>; 4]), EigenError> {
    let h = mat_mul(phi, &adjoint(phi));
    let spec = eigenvalues(&h)?;
    let g = spec.values[0].re.max(R::ZERO).sqrt();
    let mut p = h;
    for _ in 0..SQUARINGS {
        p = mat_mul(&p, &p);
        let mut norm = R::ZERO;
        for z in p.iter().flatten() {
            norm = norm.max(z.abs());
        }
        if !(norm > R::ZERO && norm.is_finite()) {
            break;
        }
        let inv = R::ONE / norm;
        for z in p.iter_mut().flatten() {
            *z = z.scale(inv);
        }
    }
    // The column of largest norm of the (rank-one) limit is parallel to u1.
    let mut best = 0usize;
    let mut best_n = -R::ONE;
    for c in 0..4 {
        let n = p
            .iter()
            .map(|row| row[c].norm_sqr())
            .fold(R::ZERO, |a, b| a + b);
        if n > best_n {
            best_n = n;
            best = c;
        }
    }
    let mut u = [Cx::ZERO; 4];
    for (ui, row) in u.iter_mut().zip(p.iter()) {
        *ui = row[best];
    }
    let n = best_n.sqrt();
    if n > R::ZERO {
        for ui in u.iter_mut() {
            *ui = ui.scale(R::ONE / n);
        }
    }
    Ok((g, u))
}

/// Integrates the shearing mode `(k_x0, k_y0)` and fills `out[i]` at `times[i]`.
///
/// Returns the integrator's cumulative report. `times` must be non-negative and non-decreasing;
/// `out.len() >= times.len()`.
pub fn shearing_mode<R: Real>(
    c: &Coefficients<R>,
    kx0: R,
    ky0: R,
    times: &[R],
    out: &mut [KelvinSample<R>],
    opts: &OdeOptions<R>,
) -> Result<OdeReport<R>, KelvinError<R>> {
    if out.len() < times.len() || !kx0.is_finite() || !ky0.is_finite() {
        return Err(KelvinError::Times);
    }
    let mut last = R::ZERO;
    for &t in times {
        if !(t.is_finite() && t >= last) {
            return Err(KelvinError::Times);
        }
        last = t;
    }
    // Only the ratios s_i / s_j enter S L S^-1.
    let s = scale_vector(c);
    let mut ident = [[Cx::ZERO; 4]; 4];
    for (d, row) in ident.iter_mut().enumerate() {
        row[d] = Cx::ONE;
    }
    let mut ode = Dopri5::new(R::ZERO, pack(&ident), *opts).map_err(KelvinError::Ode)?;
    let mut rhs = |t: R, y: &[R; 32]| {
        let m = scaled_matrix(c, &s, kx0, ky0, t);
        pack(&mat_mul(&m, &unpack(y)))
    };
    for (&t, o) in times.iter().zip(out.iter_mut()) {
        if t > ode.t() {
            ode.advance_to(&mut rhs, t).map_err(KelvinError::Ode)?;
        }
        let phi = unpack(ode.y());
        let (g, u) = top_singular(&phi).map_err(KelvinError::Eigen)?;
        let m = scaled_matrix(c, &s, kx0, ky0, t);
        let lu = mat_vec(&m, &u);
        let mut growth = R::ZERO;
        for (ui, li) in u.iter().zip(lu.iter()) {
            growth += (ui.conj() * *li).re;
        }
        let frozen = eigenvalues(&m).map_err(KelvinError::Eigen)?.growth();
        let density = phi[0]
            .iter()
            .map(|z| z.norm_sqr())
            .fold(R::ZERO, |a, b| a + b);
        *o = KelvinSample {
            t,
            ky: ky0 - c.a * kx0 * t,
            amplification: g,
            density: density.sqrt(),
            growth,
            frozen,
        };
    }
    Ok(ode.report())
}

/// The diagonal of S = diag(1/nu0, theta0^-1/2, theta0^-1/2, 1/theta0).
fn scale_vector<R: Real>(c: &Coefficients<R>) -> [R; 4] {
    let sq = c.theta0.sqrt();
    [R::ONE / c.nu0, R::ONE / sq, R::ONE / sq, R::ONE / c.theta0]
}
