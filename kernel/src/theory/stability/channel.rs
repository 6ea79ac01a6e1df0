//! Finite channels (thesis sec. 7.4): only k_n = 2 n pi / Delta fit.
//!
//! A channel of height Delta (periodic in y, or Lees-Edwards in the thesis's reading) admits the
//! k_x = 0 modes k_n = 2 n pi / Delta, n = 0, 1, 2, ...; n = 0 is neutral (the conserved mass and
//! momentum). Uniform shear is linearly stable to them when no k_n with n >= 1 lies in an unstable
//! band. As Delta grows from 0 every k_n decreases, and k_1 is the first to enter the highest
//! band, at k_1 = k_top (its upper edge): the critical height is `Delta_c = 2 pi / k_top`, and the
//! channel is stable for Delta < Delta_c. Only k_x = 0 modes are considered, as in the thesis.

use super::dispersion::{growth, neutral_floor, unstable_bands, Bands, Scan, ScanError};
use super::operator::Coefficients;
use crate::scalar::Real;

/// The critical channel height.
#[derive(Clone, Debug, PartialEq)]
pub struct Critical<R> {
    /// 2 pi / k_top, or `None` when no unstable band was found in the scan (stable at every
    /// height whose k_1 lies inside the scan, i.e. Delta > 2 pi / k_max).
    pub delta_c: Option<R>,
    /// The bands behind it.
    pub bands: Bands<R>,
    /// The top band reaches the scan's upper end: the true Delta_c may be smaller.
    pub bounded_by_scan: bool,
}

/// The critical height from the k_x = 0 bands over `scan`.
pub fn critical_height<R: Real>(
    c: &Coefficients<R>,
    scan: &Scan<R>,
) -> Result<Critical<R>, ScanError> {
    let bands = unstable_bands(c, R::ZERO, scan)?;
    let top = bands.bands.last().copied();
    Ok(Critical {
        delta_c: top.map(|b| R::TWO * R::PI / b.hi),
        bounded_by_scan: top.is_some_and(|b| b.open_hi),
        bands,
    })
}

/// The k_x = 0 modes of one channel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ChannelModes<R> {
    /// How many of n = 1..=n_max grow (growth above the neutral floor).
    pub unstable: u32,
    /// The largest growth rate among them.
    pub max_growth: R,
    /// The n where it sits.
    pub n_at_max: u32,
}

/// Growth of k_n = 2 n pi / Delta, n = 1..=n_max, in a channel of height `delta`.
pub fn channel_modes<R: Real>(
    c: &Coefficients<R>,
    delta: R,
    n_max: u32,
) -> Result<ChannelModes<R>, ScanError> {
    if !(delta > R::ZERO && delta.is_finite() && n_max >= 1) {
        return Err(ScanError::Range);
    }
    let floor = neutral_floor(c);
    let mut out = ChannelModes {
        unstable: 0,
        max_growth: -R::MAX,
        n_at_max: 1,
    };
    for n in 1..=n_max {
        let k = R::TWO * R::PI * R::from_u32(n) / delta;
        let g = growth(c, R::ZERO, k)?;
        if g > floor {
            out.unstable += 1;
        }
        if g > out.max_growth {
            out.max_growth = g;
            out.n_at_max = n;
        }
    }
    Ok(out)
}
