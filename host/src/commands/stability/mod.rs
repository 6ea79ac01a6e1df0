//! `granshear stability ...`: linear stability of uniform shear (thesis ch. 7).
//!
//! Each subcommand evaluates the kernel's [`granshear_kernel::theory::stability`] on a grid,
//! writes a CSV and an SVG plot into `--out`, and prints a summary. Maps run on a rayon pool of
//! `--threads` threads and every cell is computed independently and stored at its index, so
//! the output is bit-identical for any thread count.
//!
//! Growth rates are reported raw (at the given theta0) and divided by the shear rate a: since
//! every rate scales as theta0^(1/2) (as does a), sigma / a depends on (k, nu0, e) only.

use crate::cli::coefficients::CoefficientsArg;
use crate::output::dir::OutputDir;
use crate::output::heatmap::{self, ColourMap, Heatmap};
use crate::output::lines;
use crate::output::table::Rows;
use anyhow::{anyhow, bail, Result};
use clap::{Args, Subcommand, ValueEnum};
use granshear_kernel::solve::complex::{rmat_mul, RMat4};
use granshear_kernel::solve::ode::OdeOptions;
use granshear_kernel::theory::coeffs::CoefficientSet;
use granshear_kernel::theory::stability::channel::{channel_modes, critical_height};
use granshear_kernel::theory::stability::dispersion::{
    growth, most_unstable, spectrum, unstable_bands, Bands, Scan,
};
use granshear_kernel::theory::stability::kelvin::{
    real_propagator, sample_real, shearing_mode, shearing_mode_real, KelvinSample,
};
use granshear_kernel::theory::stability::{BaseState, Coefficients, Variant};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// `granshear stability`: which analysis.
#[derive(Debug, Args)]
pub struct StabilityArgs {
    /// The analysis to run.
    #[command(subcommand)]
    pub command: StabilityCommand,
}

/// The stability analyses.
#[derive(Debug, Subcommand)]
pub enum StabilityCommand {
    /// Dispersion relation of the four modes against k_y (figs. 7.1-7.2).
    #[command(allow_negative_numbers = true)]
    Dispersion(DispersionArgs),
    /// Largest growth rate over (e, k_y) at fixed nu0, and the unstable band (fig. 7.3).
    #[command(allow_negative_numbers = true)]
    BandE(BandEArgs),
    /// Largest growth rate over (nu0, k_y) at fixed e, and the unstable band (fig. 7.4).
    #[command(allow_negative_numbers = true)]
    BandNu(BandNuArgs),
    /// Largest growth rate over the (e, nu0) plane at fixed k_y (fig. 7.5).
    #[command(allow_negative_numbers = true)]
    Map(MapArgs),
    /// Shearing (Kelvin) modes: amplification over the (k_x0, k_y0) plane at several strains (fig. 7.6).
    #[command(allow_negative_numbers = true)]
    Kelvin(KelvinArgs),
    /// Critical channel height against e (sec. 7.4), compared with the DEM's Delta.
    #[command(allow_negative_numbers = true)]
    Channel(ChannelArgs),
}

/// Which matrix L to use.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, ValueEnum)]
pub enum VariantArg {
    /// L derived from the equations (docs/stability.md).
    #[default]
    Derived,
    /// L as printed in the thesis (table 7.2), errors included, for comparison.
    Printed,
}

impl VariantArg {
    fn kernel(self) -> Variant {
        match self {
            VariantArg::Derived => Variant::Derived,
            VariantArg::Printed => Variant::Printed,
        }
    }
    fn name(self) -> &'static str {
        match self {
            VariantArg::Derived => "derived",
            VariantArg::Printed => "printed",
        }
    }
}

/// Options shared by every stability subcommand.
#[derive(Debug, Clone, Args)]
pub struct Common {
    /// Base temperature theta0 = <|c - u|^2> (rates scale as theta0^(1/2)).
    #[arg(long, default_value_t = 1.0)]
    pub theta0: f64,
    /// Which operator: the derived one or the thesis's printed one.
    #[arg(long, value_enum, default_value_t = VariantArg::Derived)]
    pub variant: VariantArg,
    /// Transport coefficients: the thesis as printed, or derived from the collision integrals.
    #[arg(long, value_enum, default_value_t = CoefficientsArg::Corrected)]
    pub coefficients: CoefficientsArg,
    /// Output directory (created if missing).
    #[arg(long, default_value = "out/stability")]
    pub out: PathBuf,
    /// Worker threads for maps: auto (or 0) for all cores, N for N.
    #[arg(long, default_value_t = 0, value_parser = crate::threads::parse)]
    pub threads: usize,
    /// Overwrite existing result files in --out.
    #[arg(long)]
    pub force: bool,
}

impl Common {
    /// "derived L, corrected coefficients": what every title, summary and CSV header names.
    fn label(&self) -> String {
        format!(
            "{} L, {} coefficients",
            self.variant.name(),
            CoefficientSet::from(self.coefficients)
        )
    }
}

/// `stability dispersion`.
#[derive(Debug, Args)]
pub struct DispersionArgs {
    /// Area fraction of the uniform state.
    #[arg(long, default_value_t = 0.12)]
    pub nu0: f64,
    /// Restitution coefficient in use (0.798 = e_eff of the thesis).
    #[arg(long, default_value_t = 0.798)]
    pub e: f64,
    /// Streamwise wavenumber k_x (0: exact normal modes; otherwise frozen eigenvalues).
    #[arg(long, default_value_t = 0.0)]
    pub kx: f64,
    /// Smallest k_y (>= 1e-3 keeps the slow modes above rounding noise).
    #[arg(long, default_value_t = 1e-3)]
    pub ky_min: f64,
    /// Largest k_y.
    #[arg(long, default_value_t = 2.0)]
    pub ky_max: f64,
    /// Number of k_y points.
    #[arg(long, default_value_t = 400, value_parser = crate::cli::limits::count::<u32>(2, 100_000, "rows of the table, each an eigenproblem"))]
    pub points: u32,
    #[command(flatten)]
    pub common: Common,
}

/// Grid of k_y shared by the band maps.
#[derive(Debug, Clone, Args)]
pub struct KyGrid {
    /// Smallest k_y.
    #[arg(long, default_value_t = 1e-3)]
    pub ky_min: f64,
    /// Largest k_y.
    #[arg(long, default_value_t = 1.0)]
    pub ky_max: f64,
    /// Cells along k_y.
    #[arg(long, default_value_t = 256, value_parser = crate::cli::limits::count::<usize>(1, 4096, "cells of a map, each an eigenproblem"))]
    pub ny: usize,
}

/// `stability band-e`.
#[derive(Debug, Args)]
pub struct BandEArgs {
    /// Area fraction.
    #[arg(long, default_value_t = 0.12)]
    pub nu0: f64,
    /// Smallest e.
    #[arg(long, default_value_t = 0.5)]
    pub e_min: f64,
    /// Largest e.
    #[arg(long, default_value_t = 0.995)]
    pub e_max: f64,
    /// Cells along e.
    #[arg(long, default_value_t = 256, value_parser = crate::cli::limits::count::<usize>(1, 4096, "cells of a map, each an eigenproblem"))]
    pub nx: usize,
    #[command(flatten)]
    pub ky: KyGrid,
    #[command(flatten)]
    pub common: Common,
}

/// `stability band-nu`.
#[derive(Debug, Args)]
pub struct BandNuArgs {
    /// Restitution coefficient.
    #[arg(long, default_value_t = 0.798)]
    pub e: f64,
    /// Smallest nu0.
    #[arg(long, default_value_t = 0.01)]
    pub nu_min: f64,
    /// Largest nu0.
    #[arg(long, default_value_t = 0.6)]
    pub nu_max: f64,
    /// Cells along nu0.
    #[arg(long, default_value_t = 256, value_parser = crate::cli::limits::count::<usize>(1, 4096, "cells of a map, each an eigenproblem"))]
    pub nx: usize,
    #[command(flatten)]
    pub ky: KyGrid,
    #[command(flatten)]
    pub common: Common,
}

/// `stability map`.
#[derive(Debug, Args)]
pub struct MapArgs {
    /// The fixed k_y (thesis: 0.05).
    #[arg(long, default_value_t = 0.05)]
    pub ky: f64,
    /// Smallest e.
    #[arg(long, default_value_t = 0.5)]
    pub e_min: f64,
    /// Largest e.
    #[arg(long, default_value_t = 0.995)]
    pub e_max: f64,
    /// Smallest nu0.
    #[arg(long, default_value_t = 0.01)]
    pub nu_min: f64,
    /// Largest nu0.
    #[arg(long, default_value_t = 0.6)]
    pub nu_max: f64,
    /// Cells along e.
    #[arg(long, default_value_t = 256, value_parser = crate::cli::limits::count::<usize>(1, 4096, "cells of a map, each an eigenproblem"))]
    pub nx: usize,
    /// Cells along nu0.
    #[arg(long, default_value_t = 256, value_parser = crate::cli::limits::count::<usize>(1, 4096, "cells of a map, each an eigenproblem"))]
    pub ny: usize,
    #[command(flatten)]
    pub common: Common,
}

/// `stability kelvin`.
#[derive(Debug, Args)]
pub struct KelvinArgs {
    /// Area fraction.
    #[arg(long, default_value_t = 0.12)]
    pub nu0: f64,
    /// Restitution coefficient.
    #[arg(long, default_value_t = 0.798)]
    pub e: f64,
    /// Largest k_x0 (the map spans [0, kx_max]; L(-k) is the conjugate of L(k)).
    #[arg(long, default_value_t = 0.3)]
    pub kx_max: f64,
    /// The map spans k_y0 in [-ky_max, ky_max].
    #[arg(long, default_value_t = 0.3)]
    pub ky_max: f64,
    /// Cells along k_x0.
    #[arg(long, default_value_t = 128, value_parser = crate::cli::limits::count::<usize>(1, 4096, "cells of a map, each an eigenproblem"))]
    pub nx: usize,
    /// Cells along k_y0.
    #[arg(long, default_value_t = 128, value_parser = crate::cli::limits::count::<usize>(1, 4096, "cells of a map, each an eigenproblem"))]
    pub ny: usize,
    /// Sample strains a t (comma-separated).
    #[arg(long, value_delimiter = ',', default_value = "0,1,2,4,8")]
    pub strains: Vec<f64>,
    /// Relative tolerance of the adaptive integrator (1e-6 and 1e-8 give the same maps to 5
    /// digits; see docs/PERFORMANCE.md).
    #[arg(long, default_value_t = 1e-6)]
    pub rtol: f64,
    /// Propagator: `segments` (real form, segments shared along each k_x0 column), `real` (real
    /// form, each cell on its own) or `complex` (the 32-unknown reference). The real forms need
    /// the derived L; with the printed L they fall back to `complex`. Same integrator and
    /// tolerances throughout.
    #[arg(long, value_enum, default_value_t = KelvinMethod::Segments)]
    pub method: KelvinMethod,
    #[command(flatten)]
    pub common: Common,
}

/// How `stability kelvin` integrates the propagator (docs/stability.md, sec. 6).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, ValueEnum)]
pub enum KelvinMethod {
    /// The real form, with the segment propagators shared by the cells of each k_x0 column
    /// (ordered products by a sliding window).
    #[default]
    Segments,
    /// The real form T^-1 L T, T = diag(1, i, i, 1), integrated cell by cell.
    Real,
    /// The complex propagator (reference).
    Complex,
}

/// `stability channel`.
#[derive(Debug, Args)]
pub struct ChannelArgs {
    /// Area fractions (comma-separated).
    #[arg(long, value_delimiter = ',', default_value = "0.12,0.24")]
    pub nu0: Vec<f64>,
    /// Smallest e.
    #[arg(long, default_value_t = 0.5)]
    pub e_min: f64,
    /// Largest e.
    #[arg(long, default_value_t = 0.995)]
    pub e_max: f64,
    /// Points along e.
    #[arg(long, default_value_t = 100, value_parser = crate::cli::limits::count::<usize>(2, 100_000, "rows of the table"))]
    pub points: usize,
    /// Largest k_y scanned for bands.
    #[arg(long, default_value_t = 2.0)]
    pub ky_max: f64,
    /// k_y scan points.
    #[arg(long, default_value_t = 400, value_parser = crate::cli::limits::count::<u32>(2, 100_000, "rows of the table, each an eigenproblem"))]
    pub ky_points: u32,
    /// Channel height to compare with (the DEM's Delta).
    #[arg(long, default_value_t = 180.0)]
    pub delta: f64,
    #[command(flatten)]
    pub common: Common,
}

/// Runs a stability subcommand.
pub fn run(args: StabilityArgs) -> Result<()> {
    match args.command {
        StabilityCommand::Dispersion(a) => dispersion(&a),
        StabilityCommand::BandE(a) => band_e(&a),
        StabilityCommand::BandNu(a) => band_nu(&a),
        StabilityCommand::Map(a) => map(&a),
        StabilityCommand::Kelvin(a) => kelvin(&a),
        StabilityCommand::Channel(a) => channel(&a),
    }
}

fn base(nu0: f64, e: f64, c: &Common) -> Result<(BaseState<f64>, Coefficients<f64>)> {
    let b = BaseState::new(nu0, e, c.theta0, c.coefficients.into()).map_err(|err| {
        anyhow!(
            "uniform state nu0 = {nu0}, e = {e}, theta0 = {}: {err}",
            c.theta0
        )
    })?;
    Ok((b, Coefficients::new(&b, c.variant.kernel())))
}

fn out_dir(c: &Common) -> Result<OutputDir> {
    OutputDir::create(&c.out, c.force)
}

/// A table in `path` whose first line is `# granshear stability: <label>` (read_columns skips
/// it), then `headers`.
fn table(path: &Path, label: &str, headers: &[&str]) -> Result<Rows> {
    Rows::create(path, &[format!("granshear stability: {label}")], headers)
}

/// Flushes the table `w` and says where it went.
fn done(w: Rows, path: &Path) -> Result<()> {
    w.finish()?;
    println!("wrote {}", path.display());
    Ok(())
}

fn threads(c: &Common) -> usize {
    crate::threads::count(c.threads).unwrap_or(1)
}

/// `out[i] = f(i)` for i in 0..n on a rayon pool of `threads` threads (work stealing balances
/// the Kelvin cells, whose cost varies ~10x across the map). Bit-identical for any thread
/// count, since each value is computed on its own and stored at its index; a panic in `f`
/// propagates to the caller (no cell is ever left at a default value).
fn par_map<T, F>(n: usize, threads: usize, f: F) -> Vec<T>
where
    T: Send,
    F: Fn(usize) -> T + Sync + Send,
{
    use rayon::prelude::*;
    let run = || (0..n).into_par_iter().map(&f).collect();
    match rayon::ThreadPoolBuilder::new()
        .num_threads(threads.max(1))
        .build()
    {
        Ok(pool) => pool.install(run),
        // no new threads to be had: rayon's global pool
        Err(_) => run(),
    }
}

fn centre(lo: f64, hi: f64, n: usize, i: usize) -> f64 {
    lo + (hi - lo) * (i as f64 + 0.5) / n as f64
}

fn check_grid(name: &str, lo: f64, hi: f64, n: usize) -> Result<()> {
    if lo.is_finite() && hi.is_finite() && lo < hi && n >= 1 {
        Ok(())
    } else {
        Err(anyhow!(
            "{name}: need finite min < max and at least one cell (got {lo}..{hi}, {n})"
        ))
    }
}

fn fmt_bands(b: &Bands<f64>) -> String {
    if b.bands.is_empty() {
        return "none (stable)".into();
    }
    b.bands
        .iter()
        .map(|x| {
            format!(
                "[{}{:.5}, {:.5}{}]",
                if x.open_lo { "<=" } else { "" },
                x.lo,
                x.hi,
                if x.open_hi { "+" } else { "" }
            )
        })
        .collect::<Vec<_>>()
        .join(" ")
}

/// One line series: label and points.
type Series = (String, Vec<(f64, f64)>);

/// A line plot through the shared [`lines`] helper; `hline` adds a labelled horizontal line.
fn line_plot(
    path: &Path,
    plot: &lines::Plot<'_>,
    series: &[Series],
    hline: Option<(&str, f64)>,
) -> Result<()> {
    let cols: Vec<(Vec<f64>, Vec<f64>)> = series
        .iter()
        .map(|(_, pts)| pts.iter().copied().unzip())
        .collect();
    let (x0, x1) = series
        .iter()
        .flat_map(|s| s.1.iter().map(|p| p.0))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
            (a.min(x), b.max(x))
        });
    let hx = [x0, x1];
    let hy = hline.map_or([0.0; 2], |(_, h)| [h, h]);
    let mut all: Vec<lines::Series<'_>> = series
        .iter()
        .zip(cols.iter())
        .filter(|(_, (x, _))| !x.is_empty())
        .map(|((label, _), (x, y))| lines::Series {
            label,
            x,
            y,
            style: lines::Style::Line,
        })
        .collect();
    if let Some((label, _)) = hline {
        if x0 < x1 {
            all.push(lines::Series {
                label,
                x: &hx,
                y: &hy,
                style: lines::Style::Line,
            });
        }
    }
    if all.is_empty() {
        println!("{}: nothing to plot (no finite points)", path.display());
        return Ok(());
    }
    lines::plot_svg(path, plot, &all)?;
    println!("wrote {}", path.display());
    Ok(())
}

fn print_base(b: &BaseState<f64>, c: &Coefficients<f64>, common: &Common) {
    println!(
        "uniform state: nu0 = {}, e = {}, theta0 = {}, a = {:.10e}, tau0 = {:.6e}, P_yy = {:.6e} ({})",
        b.nu0,
        b.e,
        b.theta0,
        b.a,
        b.tau0,
        b.uniform.p_yy,
        common.label()
    );
    let (sound2, diff) = c.small_k();
    println!(
        "k = 0: eigenvalues 0, 0, 0, alpha2 = {:.6e}; small k: sound speed^2 = {:.6e}, banding sigma/k^2 = {:.6e}",
        c.alpha2, -sound2, diff
    );
}

mod bands;
mod channel;
mod dispersion;
mod kelvin;

use bands::{band_e, band_nu, map};
use channel::channel;
use dispersion::dispersion;
use kelvin::kelvin;

#[cfg(test)]
mod tests;
