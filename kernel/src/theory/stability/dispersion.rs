//! Normal modes over k_y (thesis sec. 7.3.2): dispersion relation, most unstable wavenumber,
//! unstable bands.
//!
//! For k_x = 0 the Fourier mode exp(i k_y y) is not advected by the base flow, so
//! `sigma X = L(0, k_y) X` is an exact normal-mode problem and Re sigma is a growth rate. For
//! k_x != 0 the same functions return the *frozen* eigenvalues of L(k_x, k_y), which describe a
//! shearing mode only instantaneously (see [`super::kelvin`]).
//!
//! Algorithms: a uniform scan of the largest real part, then golden-section refinement of the
//! maximum inside the bracketing scan cells, and bisection of every sign change of
//! `growth - floor` for the band edges. The neutral floor [`neutral_floor`] separates genuine
//! growth from the rounding noise of the triple eigenvalue 0 at k = 0.

use super::operator::Coefficients;
use crate::scalar::Real;
use crate::solve::eigen::{eigenvalues, EigenError, Spectrum};
use core::fmt;

/// Most bands [`unstable_bands`] records; more set [`Bands::truncated`].
pub const MAX_BANDS: usize = 8;
/// Bisection / golden-section iterations (2^-60 of a scan cell: far below f64 resolution).
pub const REFINE_ITERATIONS: u32 = 60;
/// The neutral floor relative to the rate scale `a + m + q` (see [`neutral_floor`]).
pub const NEUTRAL_FLOOR_REL: f64 = 1e-11;

/// Why a scan failed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum ScanError {
    /// The range must satisfy 0 <= k_min < k_max, finite, with at least 2 points.
    Range,
    /// An eigenvalue computation failed.
    Eigen(EigenError),
}

impl fmt::Display for ScanError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ScanError::Range => {
                f.write_str("wavenumber range must satisfy 0 <= min < max with at least 2 points")
            }
            ScanError::Eigen(e) => write!(f, "eigenvalues: {e}"),
        }
    }
}

impl From<EigenError> for ScanError {
    fn from(e: EigenError) -> Self {
        ScanError::Eigen(e)
    }
}

/// A uniform grid of wavenumbers, `k_i = k_min + (k_max - k_min) i / (points - 1)`.
///
/// Built only through [`Scan::new`], which checks `0 <= k_min < k_max`, finite, and
/// `points >= 2`; the scans rely on these invariants.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Scan<R> {
    k_min: R,
    k_max: R,
    points: u32,
}

impl<R: Real> Scan<R> {
    /// A checked grid.
    pub fn new(k_min: R, k_max: R, points: u32) -> Result<Self, ScanError> {
        if !(k_min >= R::ZERO && k_max > k_min && k_max.is_finite() && points >= 2) {
            return Err(ScanError::Range);
        }
        Ok(Self {
            k_min,
            k_max,
            points,
        })
    }
    /// Lower end.
    pub fn k_min(&self) -> R {
        self.k_min
    }
    /// Upper end.
    pub fn k_max(&self) -> R {
        self.k_max
    }
    /// Number of grid points (>= 2).
    pub fn points(&self) -> u32 {
        self.points
    }
    /// The i-th grid point.
    pub fn k(&self, i: u32) -> R {
        self.k_min + (self.k_max - self.k_min) * R::from_u32(i) / R::from_u32(self.points - 1)
    }
}

/// Growth rates below this count as neutral: `NEUTRAL_FLOOR_REL * (a + m + q)`, a rate scale of
/// the problem (shear rate plus the viscous rates at unit k). Near k = 0 the three slow
/// eigenvalues crowd (a triple zero with a Jordan block at k = 0), and their rounding error grows
/// as k falls: measured against the small-k expansion, ~4e-12 absolute at k = 1e-4 and
/// ~1e-13 at k = 1e-3 (nu0 = 0.4, e = 0.798, rate scale 3.3), while the characteristic-polynomial
/// residual degrades from 1e-16 to 1e-9 between k = 1e-3 and 1e-5. Scans should therefore start
/// at k >= 1e-3, where the floor (~3e-11) sits two orders above the noise and three below the
/// smallest long-wave growth D k^2 of interest.
pub fn neutral_floor<R: Real>(c: &Coefficients<R>) -> R {
    R::from_f64(NEUTRAL_FLOOR_REL) * (c.a + c.m + c.q)
}

/// The spectrum of L(k_x, k_y).
pub fn spectrum<R: Real>(c: &Coefficients<R>, kx: R, ky: R) -> Result<Spectrum<R>, EigenError> {
    eigenvalues(&c.matrix(kx, ky))
}

/// The largest real part of the eigenvalues of L(k_x, k_y).
pub fn growth<R: Real>(c: &Coefficients<R>, kx: R, ky: R) -> Result<R, EigenError> {
    Ok(spectrum(c, kx, ky)?.growth())
}

/// The maximum of the growth rate over a scan.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Peak<R> {
    /// Where the maximum sits.
    pub ky: R,
    /// The maximum growth rate.
    pub growth: R,
    /// Eigenvalue evaluations used.
    pub evaluations: u32,
    /// The maximum sits at an end of the scan (it may continue outside).
    pub at_edge: bool,
}

/// The most unstable k_y over `scan` at fixed k_x: grid maximum, then golden section.
pub fn most_unstable<R: Real>(
    c: &Coefficients<R>,
    kx: R,
    scan: &Scan<R>,
) -> Result<Peak<R>, ScanError> {
    let mut best_i = 0u32;
    let mut best = growth(c, kx, scan.k(0))?;
    for i in 1..scan.points {
        let g = growth(c, kx, scan.k(i))?;
        if g > best {
            best = g;
            best_i = i;
        }
    }
    let mut evaluations = scan.points;
    let at_edge = best_i == 0 || best_i == scan.points - 1;
    let lo_i = best_i.saturating_sub(1);
    let hi_i = (best_i + 1).min(scan.points - 1);
    let (mut lo, mut hi) = (scan.k(lo_i), scan.k(hi_i));
    let mut best_k = scan.k(best_i);
    if !at_edge {
        let inv_phi = R::from_f64(0.618_033_988_749_894_8);
        let mut x1 = hi - (hi - lo) * inv_phi;
        let mut x2 = lo + (hi - lo) * inv_phi;
        let mut g1 = growth(c, kx, x1)?;
        let mut g2 = growth(c, kx, x2)?;
        evaluations += 2;
        for _ in 0..REFINE_ITERATIONS {
            if g1 > g2 {
                hi = x2;
                x2 = x1;
                g2 = g1;
                x1 = hi - (hi - lo) * inv_phi;
                g1 = growth(c, kx, x1)?;
            } else {
                lo = x1;
                x1 = x2;
                g1 = g2;
                x2 = lo + (hi - lo) * inv_phi;
                g2 = growth(c, kx, x2)?;
            }
            evaluations += 1;
        }
        let (xk, gk) = if g1 > g2 { (x1, g1) } else { (x2, g2) };
        if gk > best {
            best = gk;
            best_k = xk;
        }
    }
    Ok(Peak {
        ky: best_k,
        growth: best,
        evaluations,
        at_edge,
    })
}

/// An interval of unstable k_y (growth above the neutral floor).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Band<R> {
    /// Lower edge.
    pub lo: R,
    /// Upper edge.
    pub hi: R,
    /// The band reaches the scan's lower end (it may continue below).
    pub open_lo: bool,
    /// The band reaches the scan's upper end (it may continue above).
    pub open_hi: bool,
}

/// The unstable bands of a scan.
#[derive(Clone, Debug, PartialEq)]
pub struct Bands<R> {
    /// Bands in increasing k order.
    pub bands: heapless::Vec<Band<R>, MAX_BANDS>,
    /// More than [`MAX_BANDS`] bands were found; the rest were dropped.
    pub truncated: bool,
    /// The floor used (growth above it is unstable).
    pub floor: R,
}

impl<R: Real> Bands<R> {
    /// The upper edge of the highest band, if any.
    pub fn top(&self) -> Option<R> {
        self.bands.last().map(|b| b.hi)
    }
}

fn edge<R: Real>(
    c: &Coefficients<R>,
    kx: R,
    floor: R,
    mut stable: R,
    mut unstable: R,
) -> Result<R, EigenError> {
    for _ in 0..REFINE_ITERATIONS {
        let mid = (stable + unstable) * R::HALF;
        if growth(c, kx, mid)? > floor {
            unstable = mid;
        } else {
            stable = mid;
        }
    }
    Ok((stable + unstable) * R::HALF)
}

/// The bands of k_y where the largest growth rate exceeds [`neutral_floor`], at fixed k_x.
pub fn unstable_bands<R: Real>(
    c: &Coefficients<R>,
    kx: R,
    scan: &Scan<R>,
) -> Result<Bands<R>, ScanError> {
    let floor = neutral_floor(c);
    let mut out = Bands {
        bands: heapless::Vec::new(),
        truncated: false,
        floor,
    };
    let mut prev_k = scan.k(0);
    let mut prev_unstable = growth(c, kx, prev_k)? > floor;
    let mut open: Option<(R, bool)> = if prev_unstable {
        Some((prev_k, true))
    } else {
        None
    };
    for i in 1..scan.points {
        let k = scan.k(i);
        let unstable = growth(c, kx, k)? > floor;
        if unstable && !prev_unstable {
            open = Some((edge(c, kx, floor, prev_k, k)?, false));
        } else if !unstable && prev_unstable {
            let hi = edge(c, kx, floor, k, prev_k)?;
            if let Some((lo, open_lo)) = open.take() {
                let band = Band {
                    lo,
                    hi,
                    open_lo,
                    open_hi: false,
                };
                if out.bands.push(band).is_err() {
                    out.truncated = true;
                }
            }
        }
        prev_unstable = unstable;
        prev_k = k;
    }
    if let Some((lo, open_lo)) = open {
        let band = Band {
            lo,
            hi: scan.k_max,
            open_lo,
            open_hi: true,
        };
        if out.bands.push(band).is_err() {
            out.truncated = true;
        }
    }
    Ok(out)
}
