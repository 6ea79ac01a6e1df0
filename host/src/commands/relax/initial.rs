//! Initial profiles for `granshear relax`: uniform, or one output interval of a DEM run's
//! profiles.csv, either fitted by a polynomial (as the thesis did, fig. 8.1) or smoothed.

use crate::output::table::read_columns;
use anyhow::{bail, Context, Result};
use nalgebra::{DMatrix, DVector};
use std::path::Path;

/// The four fields (nu, u_x, u_y, theta) at the PDE's cell centres.
pub struct Profiles {
    /// Area fraction.
    pub nu: Vec<f64>,
    /// Shear velocity.
    pub ux: Vec<f64>,
    /// Normal velocity.
    pub uy: Vec<f64>,
    /// Granular temperature.
    pub theta: Vec<f64>,
    /// Where they came from (for headers and the summary).
    pub note: String,
}

/// How DEM profiles become a smooth initial state.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Initial {
    /// Least-squares Legendre polynomial of degree --degree in y, each field (thesis fig. 8.1).
    Fit,
    /// The binned profiles themselves, smoothed by a running mean of --smooth slabs.
    Binned,
}

/// One DEM output interval: slab centres and the four fields.
pub struct DemInterval {
    /// Interval time.
    pub t: f64,
    /// Slab centres.
    pub y: Vec<f64>,
    /// Fields (nu, u_x, u_y, theta) per slab.
    pub fields: [Vec<f64>; 4],
}

/// Every interval of `run/profiles.csv`, in time order.
pub fn read_dem(run: &Path) -> Result<Vec<DemInterval>> {
    let path = run.join("profiles.csv");
    let c = read_columns(&path, &["t", "y", "nu", "ux", "uy", "theta"])
        .with_context(|| format!("reading the DEM profiles of {}", run.display()))?;
    let (t, y) = (c.get("t"), c.get("y"));
    let mut out: Vec<DemInterval> = Vec::new();
    for k in 0..c.rows() {
        let row = [
            c.get("nu")[k],
            c.get("ux")[k],
            c.get("uy")[k],
            c.get("theta")[k],
        ];
        match out.last_mut() {
            Some(last) if last.t == t[k] => {
                last.y.push(y[k]);
                for (f, v) in last.fields.iter_mut().zip(row) {
                    f.push(v);
                }
            }
            _ => out.push(DemInterval {
                t: t[k],
                y: vec![y[k]],
                fields: row.map(|v| vec![v]),
            }),
        }
    }
    if out.is_empty() {
        bail!("{}: no profile rows", path.display());
    }
    Ok(out)
}

/// The interval whose time is nearest `t_start` (the first one if `None`).
pub fn pick(intervals: &[DemInterval], t_start: Option<f64>) -> Result<&DemInterval> {
    let first = intervals.first().context("no DEM intervals")?;
    let Some(t0) = t_start else {
        return Ok(first);
    };
    let best = intervals
        .iter()
        .min_by(|a, b| (a.t - t0).abs().total_cmp(&(b.t - t0).abs()))
        .unwrap_or(first);
    Ok(best)
}

/// Legendre polynomials P_0..P_degree at s in [-1, 1].
fn legendre(s: f64, degree: usize, out: &mut [f64]) {
    let (mut p0, mut p1) = (1.0, s);
    for (n, o) in out.iter_mut().enumerate().take(degree + 1) {
        *o = match n {
            0 => 1.0,
            1 => s,
            _ => {
                let nf = n as f64;
                let p = ((2.0 * nf - 1.0) * s * p1 - (nf - 1.0) * p0) / nf;
                (p0, p1) = (p1, p);
                p
            }
        };
    }
}

/// Least-squares Legendre fit of (y, v) (non-finite v skipped) evaluated at `at`.
fn poly_fit(y: &[f64], v: &[f64], half: f64, degree: usize, at: &[f64]) -> Result<Vec<f64>> {
    let pts: Vec<(f64, f64)> = y
        .iter()
        .zip(v)
        .filter(|(_, v)| v.is_finite())
        .map(|(y, v)| (*y / half, *v))
        .collect();
    if pts.len() <= degree {
        bail!(
            "{} finite points cannot fit a degree-{degree} polynomial",
            pts.len()
        );
    }
    let mut row = vec![0.0; degree + 1];
    let a = DMatrix::from_fn(pts.len(), degree + 1, |i, j| {
        legendre(pts[i].0, degree, &mut row);
        row[j]
    });
    let b = DVector::from_iterator(pts.len(), pts.iter().map(|p| p.1));
    let coef = a
        .svd(true, true)
        .solve(&b, 1e-12)
        .map_err(|e| anyhow::anyhow!("polynomial fit: {e}"))?;
    Ok(at
        .iter()
        .map(|y| {
            legendre(y / half, degree, &mut row);
            row.iter().zip(coef.iter()).map(|(p, c)| p * c).sum()
        })
        .collect())
}

/// Running mean over `w` slabs (shrinking at the ends), non-finite values skipped, then linear
/// interpolation to `at` (constant beyond the outermost slabs).
fn smooth_interp(y: &[f64], v: &[f64], w: usize, at: &[f64]) -> Vec<f64> {
    let n = v.len();
    let r = w / 2;
    let sm: Vec<f64> = (0..n)
        .map(|k| {
            let (lo, hi) = (k.saturating_sub(r), (k + r + 1).min(n));
            let (s, c) = v[lo..hi]
                .iter()
                .filter(|x| x.is_finite())
                .fold((0.0, 0usize), |(s, c), x| (s + x, c + 1));
            if c > 0 {
                s / c as f64
            } else {
                f64::NAN
            }
        })
        .collect();
    at.iter()
        .map(|&x| {
            let j = y.partition_point(|&yy| yy < x);
            if j == 0 {
                sm[0]
            } else if j >= n {
                sm[n - 1]
            } else {
                let f = (x - y[j - 1]) / (y[j] - y[j - 1]);
                sm[j - 1] * (1.0 - f) + sm[j] * f
            }
        })
        .collect()
}

/// The DEM interval's fields at the cell centres `at` of a channel of height `height`, with
/// nu and theta floored at small positive values (a fit may undershoot in empty layers).
pub fn from_dem(
    iv: &DemInterval,
    how: Initial,
    degree: usize,
    smooth: usize,
    height: f64,
    at: &[f64],
) -> Result<Profiles> {
    let half = 0.5 * height;
    if let Some(bad) = iv.y.iter().find(|y| y.abs() > half) {
        bail!("DEM slab at y = {bad} lies outside the channel of --height {height}");
    }
    let field = |f: usize| -> Result<Vec<f64>> {
        match how {
            Initial::Fit => poly_fit(&iv.y, &iv.fields[f], half, degree, at),
            Initial::Binned => Ok(smooth_interp(&iv.y, &iv.fields[f], smooth.max(1), at)),
        }
    };
    let (mut nu, ux, uy, mut theta) = (field(0)?, field(1)?, field(2)?, field(3)?);
    let th_mean = iv.fields[3].iter().filter(|v| v.is_finite()).sum::<f64>()
        / iv.fields[3].iter().filter(|v| v.is_finite()).count().max(1) as f64;
    let (nu_floor, th_floor) = (1e-4, 1e-3 * th_mean.max(1e-12));
    let floored = nu.iter().filter(|v| **v < nu_floor).count()
        + theta.iter().filter(|v| **v < th_floor).count();
    for v in nu.iter_mut() {
        *v = v.max(nu_floor);
    }
    for v in theta.iter_mut() {
        *v = v.max(th_floor);
    }
    if let Some(k) = (0..at.len()).find(|&k| !(nu[k].is_finite() && theta[k].is_finite())) {
        bail!("DEM profiles give no finite value near y = {}", at[k]);
    }
    let how_text = match how {
        Initial::Fit => format!("Legendre fit of degree {degree}"),
        Initial::Binned => format!("binned, running mean over {smooth} slabs"),
    };
    Ok(Profiles {
        nu,
        ux,
        uy,
        theta,
        note: format!(
            "DEM interval t = {} ({how_text}; {floored} values floored at nu >= {nu_floor}, theta >= {th_floor:.3e})",
            iv.t
        ),
    })
}

/// A uniform gas: nu_bar, linear shear between the walls (-U to U), no u_y, theta0.
pub fn uniform(nu_bar: f64, theta0: f64, wall_speed: f64, height: f64, at: &[f64]) -> Profiles {
    let n = at.len();
    Profiles {
        nu: vec![nu_bar; n],
        ux: at.iter().map(|y| 2.0 * wall_speed * y / height).collect(),
        uy: vec![0.0; n],
        theta: vec![theta0; n],
        note: format!("uniform start: nu = {nu_bar}, linear u_x, u_y = 0, theta = {theta0}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_fit_reproduces_a_polynomial_and_the_smoother_a_constant() {
        let y: Vec<f64> = (0..40).map(|k| -19.5 + k as f64).collect();
        let v: Vec<f64> = y
            .iter()
            .map(|y| 0.1 + 0.01 * y - 1e-4 * y * y * y)
            .collect();
        let at = [-17.0, 0.3, 12.25];
        let fit = poly_fit(&y, &v, 20.0, 4, &at).unwrap();
        for (x, f) in at.iter().zip(&fit) {
            // A cubic lies in the degree-4 space: exact but for rounding.
            assert!((f - (0.1 + 0.01 * x - 1e-4 * x * x * x)).abs() < 1e-12);
        }
        let c = smooth_interp(&y, &vec![0.3; 40], 5, &at);
        assert!(c.iter().all(|x| (x - 0.3).abs() < 1e-15));
    }
}
