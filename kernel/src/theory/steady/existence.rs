//! Where steady solutions exist: the band of eps (sec. 6.4; module doc of [`super`]).

use super::*;

/// The range of eps = (tau/p)^2 with a steady single-cluster solution of mean `nu_bar` in a
/// channel of height `height`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ExistenceBand<R> {
    /// Smallest eps with a solution (the scan's lower end if solutions exist all the way down).
    pub eps_min: R,
    /// Largest eps with a solution.
    pub eps_max: R,
    /// `true` if the scan saw a gap (non-existence between two existing eps): the band is then
    /// only the outer envelope.
    pub gap: bool,
    /// Steady solves used.
    pub solves: u32,
}

/// Does a solution exist at eps? Existence failures are `Ok(false)`, other errors propagate.
fn exists<R: Real>(
    c: Coefficients<R>,
    nu_bar: R,
    height: R,
    eps: R,
) -> Result<bool, SteadyError<R>> {
    let prob = Couette::new(c, R::ONE, -eps.sqrt(), height)?;
    match prob.solve(nu_bar, Method::Quadrature, R::from_f64(1e-10)) {
        Ok(_) => Ok(true),
        Err(SteadyError::ShearTooStrong { .. })
        | Err(SteadyError::TurningPoint { .. })
        | Err(SteadyError::BeyondPacking { .. })
        | Err(SteadyError::NoConvergence { .. })
        | Err(SteadyError::PanelLimit) => Ok(false),
        Err(e) => Err(e),
    }
}

/// Maps where a steady solution exists in eps for one (e, nu_bar, height): a scan over the
/// caller's ascending `scan` points, then bisection (geometric) of both edges to relative `rtol`.
/// Returns `Ok(None)` when no scanned eps has a solution. A band narrower than the scan spacing
/// can be missed: give a dense scan where the edges are expected (near min eps_c). Only eps
/// matters for the density profile (module doc), so p = 1 is used internally.
pub fn existence_band<R: Real>(
    c: Coefficients<R>,
    nu_bar: R,
    height: R,
    scan: &[R],
    rtol: R,
) -> Result<Option<ExistenceBand<R>>, SteadyError<R>> {
    if c.e() >= R::ONE {
        return Err(SteadyError::ElasticLimit);
    }
    let ascending = scan.windows(2).all(|w| w[0] < w[1]);
    if !(ascending && scan.iter().all(|e| *e > R::ZERO) && rtol > R::ZERO) {
        return Err(SteadyError::InvalidShearStress);
    }
    let mut solves = 0u32;
    let mut first = None;
    let mut last = None;
    let mut gap = false;
    for (k, eps) in scan.iter().enumerate() {
        solves += 1;
        if exists(c, nu_bar, height, *eps)? {
            if let Some(l) = last {
                if l + 1 != k {
                    gap = true;
                }
            }
            first = first.or(Some(k));
            last = Some(k);
        }
    }
    let (Some(kf), Some(kl)) = (first, last) else {
        return Ok(None);
    };
    // Bisection in log eps between a failing and an existing scan point.
    let mut edge = |mut good: R, mut bad: R| -> Result<R, SteadyError<R>> {
        while (good - bad).abs() > rtol * good.max(bad) {
            let mid = (good * bad).sqrt();
            solves += 1;
            if exists(c, nu_bar, height, mid)? {
                good = mid;
            } else {
                bad = mid;
            }
        }
        Ok(good)
    };
    let pick = |k: usize| scan.get(k).copied().unwrap_or(R::ZERO);
    let eps_min = if kf == 0 {
        pick(0)
    } else {
        edge(pick(kf), pick(kf - 1))?
    };
    let eps_max = if kl + 1 == scan.len() {
        pick(kl)
    } else {
        edge(pick(kl), pick(kl + 1))?
    };
    Ok(Some(ExistenceBand {
        eps_min,
        eps_max,
        gap,
        solves,
    }))
}
