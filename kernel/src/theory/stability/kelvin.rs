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
//! Algorithm (reference, [`shearing_mode`]): the propagator `Phi~` (4x4 complex = 32 reals,
//! `Phi~(0) = I`) is integrated with the adaptive Dormand-Prince 5(4) of [`crate::solve::ode`]
//! from sample time to sample time (the controller's tolerance bounds the local error per step;
//! the step also respects the explicit stability limit ~ 3.3 / |lambda_max| automatically, since
//! an unstable step fails the error test).
//!
//! Fast path ([`shearing_mode_real`]): the derived L couples the scalar
//! fields (nu', theta') to the velocity through purely imaginary entries and is real otherwise,
//! so `A = T^-1 L~ T`, `T = diag(1, i, i, 1)`, is a *real* matrix ([`real_form`]), with
//! `A(t) = P0 + k_y(t) P1 + k_y(t)^2 P2` ([`RealGenerator`]). The same Dormand-Prince integrates
//! `Phi_A` (16 reals, one real 4x4 product per evaluation: a quarter of the flops), T being
//! unitary the singular values are those of `Phi~`, and the frozen spectrum is that of A (real
//! Schur). Since L depends on t only through k_y(t), the propagator of any mode of one k_x0
//! between two times is a [`real_propagator`] segment; the host's maps share these segments
//! between the cells of a k_x0 column and multiply them (`docs/stability.md`, sec. 6), calling
//! [`sample_real`] on the products. [`shearing_mode_magnus`] integrates the complex propagator with the fourth-order
//! Magnus method of [`crate::solve::magnus`] instead (an independent check; not faster here, see
//! `docs/stability.md`).
//!
//! At each sample: `G` and the optimal output direction `u1` by repeated squaring of
//! `Phi Phi^H` until it is rank one (`G^2` is then the Rayleigh quotient of `u1`), and the
//! instantaneous growth `d ln G / dt = Re(u1^H L~(t) u1)` (the derivative of the top singular
//! value). The density amplification is the norm of the first row of `Phi~`. The frozen growth
//! is the largest real part of the eigenvalues of `L~(t)` ([`crate::solve::eigen`]).

use super::operator::Coefficients;
use crate::scalar::Real;
use crate::solve::complex::{adjoint, identity, mat_mul, mat_vec, rmat_mul, Cx, Mat4, RMat4};
use crate::solve::eigen::{eigenvalues, eigenvalues_real, EigenError};
use crate::solve::magnus::{Magnus4, MagnusError};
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
    /// The Magnus integrator stopped.
    Magnus(MagnusError<R>),
}

impl<R: Real> fmt::Display for KelvinError<R> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            KelvinError::Times => f.write_str(
                "sample times must be finite, non-negative and non-decreasing, with room for each",
            ),
            KelvinError::Ode(e) => write!(f, "Kelvin-mode integration: {e}"),
            KelvinError::Eigen(e) => write!(f, "Kelvin-mode spectrum: {e}"),
            KelvinError::Magnus(e) => write!(f, "Kelvin-mode integration: {e}"),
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

/// Most squarings used to extract the top singular direction.
const SQUARINGS: u32 = 40;

/// Rank-one defect `1 - |P|_F^2 / tr(P)^2` below which the squarings stop.
const RANK_ONE: f64 = 1e-13;

/// `(G, u1)`: the largest singular value of `phi` and its output direction (unit vector).
///
/// `H = phi phi^H` is Hermitian positive semi-definite with eigenvalues `G^2 = l1 >= l2 >= ...`.
/// Repeated squaring `P <- P^2 / tr(P^2)` (from `P = H / tr H`) converges to the projector on
/// the top eigenvector, with weights `(l_i / l1)^(2^n)`; it stops when `P` is rank one to
/// `RANK_ONE` (`|P|_F^2 = tr(P)^2` exactly for rank one), or after `SQUARINGS`. The column of
/// largest norm is then parallel to `u1` up to a relative error ~ the defect, and
/// `G^2 = u1^H H u1 = |phi^H u1|^2` (a Rayleigh quotient: error quadratic in that of u1).
/// With a (near-)degenerate top singular value the squarings do not separate the directions,
/// and any unit vector of the top eigenspace is returned (G is still its Rayleigh quotient).
fn top_singular<R: Real>(phi: &Mat4<R>) -> (R, [Cx<R>; 4]) {
    let ph = adjoint(phi);
    let mut p = mat_mul(phi, &ph);
    let tol = R::from_f64(RANK_ONE);
    for _ in 0..SQUARINGS {
        let tr = p[0][0].re + p[1][1].re + p[2][2].re + p[3][3].re;
        if !(tr > R::ZERO && tr.is_finite()) {
            break;
        }
        let inv = R::ONE / tr;
        let mut fro = R::ZERO;
        for z in p.iter_mut().flatten() {
            *z = z.scale(inv);
            fro += z.norm_sqr();
        }
        if R::ONE - fro <= tol {
            break;
        }
        p = mat_mul(&p, &p);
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
    let g2 = mat_vec(&ph, &u)
        .iter()
        .map(|z| z.norm_sqr())
        .fold(R::ZERO, |a, b| a + b);
    (g2.sqrt(), u)
}

fn check_times<R: Real>(
    kx0: R,
    ky0: R,
    times: &[R],
    out: &[KelvinSample<R>],
) -> Result<(), KelvinError<R>> {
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
    Ok(())
}

/// `out[i] = at(times[i])` for each sample time in turn (the drivers' shared loop; `at`
/// advances the integrator to the time and samples it).
fn fill<R: Real>(
    times: &[R],
    out: &mut [KelvinSample<R>],
    mut at: impl FnMut(R) -> Result<KelvinSample<R>, KelvinError<R>>,
) -> Result<(), KelvinError<R>> {
    for (&t, o) in times.iter().zip(out.iter_mut()) {
        *o = at(t)?;
    }
    Ok(())
}

/// Advances `ode` to `t` unless it is there already (sample times may repeat).
fn advance_dopri<R: Real, const N: usize>(
    ode: &mut Dopri5<R, N>,
    rhs: &mut impl FnMut(R, &[R; N]) -> [R; N],
    t: R,
) -> Result<(), KelvinError<R>> {
    if t > ode.t() {
        ode.advance_to(rhs, t).map_err(KelvinError::Ode)?;
    }
    Ok(())
}

/// Dormand-Prince at `Phi_A(0) = I` for the real form, and the generator of `A(t)` of the mode
/// starting at `(k_x0, k_y0)`.
fn real_stepper<R: Real>(
    c: &Coefficients<R>,
    kx0: R,
    ky0: R,
    opts: &OdeOptions<R>,
) -> Result<(Dopri5<R, 16>, RealGenerator<R>), KelvinError<R>> {
    let mut y0 = [R::ZERO; 16];
    for d in 0..4 {
        if let Some(v) = y0.get_mut(5 * d) {
            *v = R::ONE;
        }
    }
    let ode = Dopri5::new(R::ZERO, y0, *opts).map_err(KelvinError::Ode)?;
    Ok((ode, RealGenerator::new(c, kx0, ky0)))
}

/// The sample at time t from the scaled propagator `phi = Phi~(t)`.
fn sample<R: Real>(
    c: &Coefficients<R>,
    s: &[R; 4],
    kx0: R,
    ky0: R,
    t: R,
    phi: &Mat4<R>,
) -> Result<KelvinSample<R>, KelvinError<R>> {
    let (g, u) = top_singular(phi);
    let m = scaled_matrix(c, s, kx0, ky0, t);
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
    Ok(KelvinSample {
        t,
        ky: ky0 - c.a * kx0 * t,
        amplification: g,
        density: density.sqrt(),
        growth,
        frozen,
    })
}

/// Integrates the shearing mode `(k_x0, k_y0)` with the adaptive Dormand-Prince 5(4) of
/// [`crate::solve::ode`] (the reference method) and fills `out[i]` at `times[i]`.
///
/// Returns the integrator's cumulative report. `times` must be non-negative and non-decreasing;
/// `out.len() >= times.len()`. [`shearing_mode_magnus`] computes the same samples faster.
pub fn shearing_mode<R: Real>(
    c: &Coefficients<R>,
    kx0: R,
    ky0: R,
    times: &[R],
    out: &mut [KelvinSample<R>],
    opts: &OdeOptions<R>,
) -> Result<OdeReport<R>, KelvinError<R>> {
    check_times(kx0, ky0, times, out)?;
    // Only the ratios s_i / s_j enter S L S^-1.
    let s = scale_vector(c);
    let mut ode = Dopri5::new(R::ZERO, pack(&identity()), *opts).map_err(KelvinError::Ode)?;
    let mut rhs = |t: R, y: &[R; 32]| {
        let m = scaled_matrix(c, &s, kx0, ky0, t);
        pack(&mat_mul(&m, &unpack(y)))
    };
    fill(times, out, |t| {
        advance_dopri(&mut ode, &mut rhs, t)?;
        sample(c, &s, kx0, ky0, t, &unpack(ode.y()))
    })?;
    Ok(ode.report())
}

/// As [`shearing_mode`], with the fourth-order Magnus integrator of [`crate::solve::magnus`]
/// (exponentials of 4x4 matrices: steps not limited by the diffusive stiffness).
///
/// `opts.rtol` bounds the estimated local error of each step relative to the Frobenius norm of
/// the propagator (plus `opts.atol`); the other fields act as in [`crate::solve::ode`]. The
/// report counts macro steps (three Magnus steps each) and evaluations of L.
pub fn shearing_mode_magnus<R: Real>(
    c: &Coefficients<R>,
    kx0: R,
    ky0: R,
    times: &[R],
    out: &mut [KelvinSample<R>],
    opts: &OdeOptions<R>,
) -> Result<OdeReport<R>, KelvinError<R>> {
    check_times(kx0, ky0, times, out)?;
    let s = scale_vector(c);
    let mut prop = Magnus4::new(R::ZERO, identity(), *opts).map_err(KelvinError::Magnus)?;
    let mut l = |t: R| scaled_matrix(c, &s, kx0, ky0, t);
    fill(times, out, |t| {
        if t > prop.t() {
            prop.advance_to(&mut l, t).map_err(KelvinError::Magnus)?;
        }
        sample(c, &s, kx0, ky0, t, prop.phi())
    })?;
    Ok(prop.report())
}

/// `A = T^-1 S L S^-1 T` with `T = diag(1, i, i, 1)`: real for the derived L.
///
/// Every entry of L coupling the scalar fields (nu', theta') to the velocity (u_x', u_y') is
/// purely imaginary and every other entry real (see the matrix in [`super::operator`]), so
/// `A_pq = L~_pq t_q / t_p` is real: `A_pq = L~_pq` inside the blocks, `-Im L~_pq` for
/// p in {nu, theta} and q in {u_x, u_y} (factor i), `+Im L~_pq` for the converse (factor -i).
/// T is unitary and diagonal, so `Phi~ = T Phi_A T^-1` has the same singular values, and its
/// entries have the moduli of those of Phi_A. Not valid for [`super::Variant::Printed`], whose
/// advection term puts `i a k_x` on the diagonal.
pub fn real_form<R: Real>(c: &Coefficients<R>, kx0: R, ky0: R, t: R) -> RMat4<R> {
    let s = scale_vector(c);
    let m = scaled_matrix(c, &s, kx0, ky0, t);
    let mut a = [[R::ZERO; 4]; 4];
    for (p, (arow, mrow)) in a.iter_mut().zip(m.iter()).enumerate() {
        let p_vel = p == 1 || p == 2;
        for (q, (ap, z)) in arow.iter_mut().zip(mrow.iter()).enumerate() {
            let q_vel = q == 1 || q == 2;
            *ap = if p_vel == q_vel {
                z.re
            } else if q_vel {
                -z.im
            } else {
                z.im
            };
        }
    }
    a
}

/// `(G, u1)` for a real matrix: [`top_singular`] in real arithmetic (`u1` real).
fn top_singular_real<R: Real>(phi: &RMat4<R>) -> (R, [R; 4]) {
    let mut pt = [[R::ZERO; 4]; 4];
    for (r, row) in phi.iter().enumerate() {
        for (c, z) in row.iter().enumerate() {
            if let Some(e) = pt.get_mut(c).and_then(|x| x.get_mut(r)) {
                *e = *z;
            }
        }
    }
    let mut p = rmat_mul(phi, &pt);
    let tol = R::from_f64(RANK_ONE);
    for _ in 0..SQUARINGS {
        let tr = p[0][0] + p[1][1] + p[2][2] + p[3][3];
        if !(tr > R::ZERO && tr.is_finite()) {
            break;
        }
        let inv = R::ONE / tr;
        let mut fro = R::ZERO;
        for z in p.iter_mut().flatten() {
            *z *= inv;
            fro += *z * *z;
        }
        if R::ONE - fro <= tol {
            break;
        }
        p = rmat_mul(&p, &p);
    }
    let mut best = 0usize;
    let mut best_n = -R::ONE;
    for c in 0..4 {
        let n = p
            .iter()
            .map(|row| row[c] * row[c])
            .fold(R::ZERO, |a, b| a + b);
        if n > best_n {
            best_n = n;
            best = c;
        }
    }
    let mut u = [R::ZERO; 4];
    for (ui, row) in u.iter_mut().zip(p.iter()) {
        *ui = row[best];
    }
    let n = best_n.sqrt();
    if n > R::ZERO {
        for ui in u.iter_mut() {
            *ui /= n;
        }
    }
    // G^2 = |phi^T u|^2.
    let mut g2 = R::ZERO;
    for col in 0..4 {
        let mut v = R::ZERO;
        for (row, ui) in phi.iter().zip(u.iter()) {
            v += row[col] * *ui;
        }
        g2 += v * v;
    }
    (g2.sqrt(), u)
}

/// The sample at time t of the shearing mode `(k_x0, k_y0)` from its real-form propagator
/// `phi = Phi_A(t)` (however obtained: [`shearing_mode_real`] or a product of
/// [`real_propagator`] segments).
pub fn sample_real<R: Real>(
    c: &Coefficients<R>,
    kx0: R,
    ky0: R,
    t: R,
    phi: &RMat4<R>,
) -> Result<KelvinSample<R>, KelvinError<R>> {
    let (g, u) = top_singular_real(phi);
    let a = real_form(c, kx0, ky0, t);
    let mut growth = R::ZERO;
    for (ui, row) in u.iter().zip(a.iter()) {
        let mut au = R::ZERO;
        for (aij, uj) in row.iter().zip(u.iter()) {
            au += *aij * *uj;
        }
        growth += *ui * au;
    }
    let frozen = eigenvalues_real(&a).map_err(KelvinError::Eigen)?.growth();
    let density = phi[0].iter().map(|z| *z * *z).fold(R::ZERO, |a, b| a + b);
    Ok(KelvinSample {
        t,
        ky: ky0 - c.a * kx0 * t,
        amplification: g,
        density: density.sqrt(),
        growth,
        frozen,
    })
}

/// As [`shearing_mode`], integrating the real form `dPhi_A/dt = A(t) Phi_A` ([`real_form`]):
/// 16 real unknowns instead of 32, a real product per evaluation (a quarter of the flops) and a
/// real Schur decomposition for the frozen spectrum. Same integrator (Dormand-Prince 5(4)) with
/// the same `opts`. The derived L only: with [`super::Variant::Printed`] (complex diagonal) this
/// calls [`shearing_mode`].
pub fn shearing_mode_real<R: Real>(
    c: &Coefficients<R>,
    kx0: R,
    ky0: R,
    times: &[R],
    out: &mut [KelvinSample<R>],
    opts: &OdeOptions<R>,
) -> Result<OdeReport<R>, KelvinError<R>> {
    if c.printed_advection {
        return shearing_mode(c, kx0, ky0, times, out, opts);
    }
    check_times(kx0, ky0, times, out)?;
    let (mut ode, gen) = real_stepper(c, kx0, ky0, opts)?;
    let mut rhs = |t: R, y: &[R; 16]| flat(&rmat_mul(&gen.at(t), &square(y)));
    fill(times, out, |t| {
        advance_dopri(&mut ode, &mut rhs, t)?;
        sample_real(c, kx0, ky0, t, &square(ode.y()))
    })?;
    Ok(ode.report())
}

/// The real-form propagator `Phi_A` of the shearing mode that starts at `(k_x0, ky_start)`,
/// over `duration >= 0` (from `Phi_A = I`), by the Dormand-Prince 5(4) of [`crate::solve::ode`].
///
/// Because L depends on time only through `k_y(t)`, the propagator of the mode `(k_x0, k_y0)`
/// from t1 to t2 is `real_propagator(c, k_x0, k_y0 - a k_x0 t1, t2 - t1)`: segments can be
/// shared between modes of one k_x0 and multiplied (later segments on the left).
/// Only for the derived L (see [`real_form`]).
pub fn real_propagator<R: Real>(
    c: &Coefficients<R>,
    kx0: R,
    ky_start: R,
    duration: R,
    opts: &OdeOptions<R>,
) -> Result<(RMat4<R>, OdeReport<R>), KelvinError<R>> {
    if !(kx0.is_finite() && ky_start.is_finite() && duration.is_finite() && duration >= R::ZERO) {
        return Err(KelvinError::Times);
    }
    let (mut ode, gen) = real_stepper(c, kx0, ky_start, opts)?;
    let mut rhs = |t: R, y: &[R; 16]| flat(&rmat_mul(&gen.at(t), &square(y)));
    advance_dopri(&mut ode, &mut rhs, duration)?;
    Ok((square(ode.y()), ode.report()))
}

/// `A(t) = P0 + k_y(t) P1 + k_y(t)^2 P2` with `k_y(t) = k_y0 - a k_x0 t`: every entry of L is
/// a polynomial of degree <= 2 in k_y at fixed k_x (see [`super::operator`]), so the three
/// matrices follow exactly from [`real_form`] at k_y = 0, +-1 (`P1 = (A(1) - A(-1))/2`,
/// `P2 = (A(1) + A(-1))/2 - A(0)`, a few roundings). 48 flops per evaluation instead of
/// rebuilding L.
#[derive(Clone, Copy, Debug)]
pub struct RealGenerator<R> {
    p: [RMat4<R>; 3],
    ky0: R,
    rate: R,
}

impl<R: Real> RealGenerator<R> {
    /// The generator of the shearing mode `(k_x0, k_y0)`.
    pub fn new(c: &Coefficients<R>, kx0: R, ky0: R) -> Self {
        let a0 = real_form(c, kx0, R::ZERO, R::ZERO);
        let ap = real_form(c, kx0, R::ONE, R::ZERO);
        let am = real_form(c, kx0, -R::ONE, R::ZERO);
        let mut p1 = [[R::ZERO; 4]; 4];
        let mut p2 = [[R::ZERO; 4]; 4];
        for r in 0..4 {
            for q in 0..4 {
                p1[r][q] = R::HALF * (ap[r][q] - am[r][q]);
                p2[r][q] = R::HALF * (ap[r][q] + am[r][q]) - a0[r][q];
            }
        }
        Self {
            p: [a0, p1, p2],
            ky0,
            rate: -c.a * kx0,
        }
    }

    /// `A(t)`.
    #[inline]
    pub fn at(&self, t: R) -> RMat4<R> {
        let ky = self.ky0 + self.rate * t;
        let ky2 = ky * ky;
        let [p0, p1, p2] = &self.p;
        let mut a = *p0;
        for ((arow, r1), r2) in a.iter_mut().zip(p1.iter()).zip(p2.iter()) {
            for ((x, y1), y2) in arow.iter_mut().zip(r1.iter()).zip(r2.iter()) {
                *x += ky * *y1 + ky2 * *y2;
            }
        }
        a
    }
}

fn square<R: Real>(y: &[R; 16]) -> RMat4<R> {
    let mut m = [[R::ZERO; 4]; 4];
    for (row, chunk) in m.iter_mut().zip(y.chunks_exact(4)) {
        row.copy_from_slice(chunk);
    }
    m
}

fn flat<R: Real>(m: &RMat4<R>) -> [R; 16] {
    let mut y = [R::ZERO; 16];
    for (chunk, row) in y.chunks_exact_mut(4).zip(m.iter()) {
        chunk.copy_from_slice(row);
    }
    y
}

/// The diagonal of S = diag(1/nu0, theta0^-1/2, theta0^-1/2, 1/theta0).
fn scale_vector<R: Real>(c: &Coefficients<R>) -> [R; 4] {
    let sq = c.theta0.sqrt();
    [R::ONE / c.nu0, R::ONE / sq, R::ONE / sq, R::ONE / c.theta0]
}
