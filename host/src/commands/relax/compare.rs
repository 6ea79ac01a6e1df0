//! The PDE against a DEM run (`granshear relax --compare RUN_DIR`, thesis figs. 8.2-8.10): the
//! DEM's space-time maps on the PDE's colour scales, the cluster tracks of both, the merger
//! time, and the magnitude of u_y.

use super::initial::DemInterval;
use super::Outcome;
use crate::output::dir::OutputDir;
use crate::output::lines::{plot_svg, Plot, Series, Style};
use crate::output::spacetime::{self, Grid};
use crate::output::table::write_columns;
use anyhow::Result;
use std::fmt::Write as _;

/// Files the comparison writes.
pub const FILES: [&str; 6] = [
    "dem-spacetime-nu.svg",
    "dem-spacetime-theta.svg",
    "dem-spacetime-ux.svg",
    "dem-spacetime-uy.svg",
    "compare.csv",
    "clusters.svg",
];

/// Two clusters closer than this (in sigma) count as merged.
const MERGED: f64 = 10.0;

/// The DEM intervals inside the PDE's time window [t0, t1].
fn window(dem: &[DemInterval], t0: f64, t1: f64) -> impl Iterator<Item = &DemInterval> {
    dem.iter()
        .filter(move |iv| iv.t >= t0 - 1e-9 && iv.t <= t1 + 1e-9)
}

/// The joint (min, max) of field `f` over the PDE's map and the DEM in the same window.
pub fn joint_range(g: &Grid, dem: &[DemInterval], f: usize) -> (f64, f64) {
    let (t0, t1) = (g.t[0], g.t[g.t.len() - 1]);
    let (mut lo, mut hi) = g.extremes();
    for iv in window(dem, t0, t1) {
        for v in iv.fields[f].iter().filter(|v| v.is_finite()) {
            lo = lo.min(*v);
            hi = hi.max(*v);
        }
    }
    (lo, hi)
}

/// The DEM's map of field `f` over the PDE's window, on `range`.
pub fn dem_map(
    out: &OutputDir,
    dem: &[DemInterval],
    f: usize,
    name: &str,
    z: &str,
    diverging: bool,
    range: (f64, f64),
) -> Result<()> {
    let (mut t, mut y, mut v) = (Vec::new(), Vec::new(), Vec::new());
    for iv in dem {
        t.extend(std::iter::repeat_n(iv.t, iv.y.len()));
        y.extend_from_slice(&iv.y);
        v.extend_from_slice(&iv.fields[f]);
    }
    let g = spacetime::grid(&t, &y, &v)?.coarsen(600);
    spacetime::write_svg_scaled(
        &out.file(&format!("dem-spacetime-{name}.svg"))?,
        &g,
        &format!("DEM: {name} (colour scale of the PDE's map)"),
        z,
        diverging,
        Some(range),
    )
}

/// Positions of the densest point in the lower and the upper half (a running mean over 5
/// points first, so that one dense slab does not decide).
fn clusters(y: &[f64], nu: &[f64]) -> (f64, f64) {
    let n = nu.len();
    let sm: Vec<f64> = (0..n)
        .map(|k| {
            let (lo, hi) = (k.saturating_sub(2), (k + 3).min(n));
            nu[lo..hi].iter().sum::<f64>() / (hi - lo) as f64
        })
        .collect();
    let argmax = |pred: &dyn Fn(f64) -> bool| {
        (0..n)
            .filter(|&k| pred(y[k]))
            .max_by(|&a, &b| sm[a].total_cmp(&sm[b]))
            .map_or(f64::NAN, |k| y[k])
    };
    (argmax(&|y| y < 0.0), argmax(&|y| y >= 0.0))
}

fn rms(v: &[f64]) -> f64 {
    let f: Vec<f64> = v.iter().copied().filter(|x| x.is_finite()).collect();
    (f.iter().map(|x| x * x).sum::<f64>() / f.len().max(1) as f64).sqrt()
}

/// compare.csv (per DEM interval in the window: the cluster positions and rms u_y of both)
/// and the summary lines: merger times, the u_y magnitude ratio.
pub fn summary(
    out: &OutputDir,
    res: &Outcome,
    dem: &[DemInterval],
    t_dem: f64,
    text: &mut String,
) -> Result<()> {
    let n = res.y.len();
    let t_end = t_dem + res.t.last().copied().unwrap_or(0.0);
    let mut cols: [Vec<f64>; 7] = Default::default();
    for iv in window(dem, t_dem, t_end) {
        // The PDE output nearest in time.
        let i = res
            .t
            .iter()
            .enumerate()
            .min_by(|a, b| {
                (a.1 + t_dem - iv.t)
                    .abs()
                    .total_cmp(&(b.1 + t_dem - iv.t).abs())
            })
            .map_or(0, |(i, _)| i);
        let slice = |f: usize| &res.fields[f][i * n..(i + 1) * n];
        let (dl, du) = clusters(&iv.y, &iv.fields[0]);
        let (pl, pu) = clusters(&res.y, slice(0));
        for (c, v) in cols
            .iter_mut()
            .zip([iv.t, dl, du, pl, pu, rms(&iv.fields[2]), rms(slice(2))])
        {
            c.push(v);
        }
    }
    let refs: Vec<&[f64]> = cols.iter().map(|c| c.as_slice()).collect();
    write_columns(
        &out.file("compare.csv")?,
        &[
            "t",
            "dem_lower",
            "dem_upper",
            "pde_lower",
            "pde_upper",
            "dem_uy_rms",
            "pde_uy_rms",
        ],
        &refs,
    )?;
    let tracks = [
        ("DEM, lower cluster", 1, Style::Points),
        ("DEM, upper cluster", 2, Style::Points),
        ("PDE, lower cluster", 3, Style::Line),
        ("PDE, upper cluster", 4, Style::Line),
    ];
    let series: Vec<Series> = tracks
        .iter()
        .map(|&(label, c, style)| Series {
            label,
            x: &cols[0],
            y: &cols[c],
            style,
        })
        .collect();
    plot_svg(
        &out.file("clusters.svg")?,
        &Plot {
            title: "densest point of each half: DEM and PDE",
            x_label: "t (DEM time)",
            y_label: "y",
            log_y: false,
        },
        &series,
    )?;
    let merger = |lo: &[f64], up: &[f64]| {
        (0..cols[0].len())
            .find(|&k| (up[k] - lo[k]).abs() < MERGED)
            .map_or("none in the window".to_string(), |k| {
                format!("t = {}", cols[0][k])
            })
    };
    let ratios: Vec<f64> = cols[6]
        .iter()
        .zip(&cols[5])
        .filter(|(_, d)| **d > 0.0)
        .map(|(p, d)| p / d)
        .collect();
    let mut sorted = ratios.clone();
    sorted.sort_by(f64::total_cmp);
    let median = sorted.get(sorted.len() / 2).copied().unwrap_or(f64::NAN);
    let _ = writeln!(
        text,
        "DEM comparison over {} intervals: clusters merge (closer than {MERGED} sigma) in the \
         DEM at {}, in the PDE at {}; rms u_y PDE / DEM: median {median:.3}",
        cols[0].len(),
        merger(&cols[1], &cols[2]),
        merger(&cols[3], &cols[4]),
    );
    Ok(())
}
