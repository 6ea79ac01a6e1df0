//! `granshear stability ...`: linear stability of uniform shear (thesis ch. 7, issue 6).
//!
//! Each subcommand evaluates the kernel's [`granshear_kernel::theory::stability`] on a grid,
//! writes a CSV and an SVG plot into `--out`, and prints a summary. Maps run on threads: the grid
//! is cut into contiguous chunks, one per thread, and every cell is computed independently, so
//! the output is bit-identical for any thread count.
//!
//! Growth rates are reported raw (at the given theta0) and divided by the shear rate a: since
//! every rate scales as theta0^(1/2) (as does a), sigma / a depends on (k, nu0, e) only.

use crate::coefficients::CoefficientsArg;
use crate::output::dir::OutputDir;
use crate::output::heatmap::{self, ColourMap, Heatmap};
use crate::output::lines;
use clap::{Args, Subcommand, ValueEnum};
use granshear_kernel::solve::ode::OdeOptions;
use granshear_kernel::theory::coeffs::CoefficientSet;
use granshear_kernel::theory::stability::channel::{channel_modes, critical_height};
use granshear_kernel::theory::stability::complex::{rmat_mul, RMat4};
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
    Dispersion(DispersionArgs),
    /// Largest growth rate over (e, k_y) at fixed nu0, and the unstable band (fig. 7.3).
    BandE(BandEArgs),
    /// Largest growth rate over (nu0, k_y) at fixed e, and the unstable band (fig. 7.4).
    BandNu(BandNuArgs),
    /// Largest growth rate over the (e, nu0) plane at fixed k_y (fig. 7.5).
    Map(MapArgs),
    /// Shearing (Kelvin) modes: amplification over the (k_x0, k_y0) plane at several strains (fig. 7.6).
    Kelvin(KelvinArgs),
    /// Critical channel height against e (sec. 7.4), compared with the DEM's Delta.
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
    /// Worker threads for maps (0: all available cores).
    #[arg(long, default_value_t = 0)]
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
    #[arg(long, default_value_t = 400)]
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
    #[arg(long, default_value_t = 256)]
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
    #[arg(long, default_value_t = 256)]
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
    #[arg(long, default_value_t = 256)]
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
    #[arg(long, default_value_t = 256)]
    pub nx: usize,
    /// Cells along nu0.
    #[arg(long, default_value_t = 256)]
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
    #[arg(long, default_value_t = 128)]
    pub nx: usize,
    /// Cells along k_y0.
    #[arg(long, default_value_t = 128)]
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
    #[arg(long, default_value_t = 100)]
    pub points: usize,
    /// Largest k_y scanned for bands.
    #[arg(long, default_value_t = 2.0)]
    pub ky_max: f64,
    /// k_y scan points.
    #[arg(long, default_value_t = 400)]
    pub ky_points: u32,
    /// Channel height to compare with (the DEM's Delta).
    #[arg(long, default_value_t = 180.0)]
    pub delta: f64,
    #[command(flatten)]
    pub common: Common,
}

/// Runs a stability subcommand.
pub fn run(args: StabilityArgs) -> Result<(), String> {
    match args.command {
        StabilityCommand::Dispersion(a) => dispersion(&a),
        StabilityCommand::BandE(a) => band_e(&a),
        StabilityCommand::BandNu(a) => band_nu(&a),
        StabilityCommand::Map(a) => map(&a),
        StabilityCommand::Kelvin(a) => kelvin(&a),
        StabilityCommand::Channel(a) => channel(&a),
    }
}

fn base(nu0: f64, e: f64, c: &Common) -> Result<(BaseState<f64>, Coefficients<f64>), String> {
    let b = BaseState::new(nu0, e, c.theta0, c.coefficients.into()).map_err(|err| {
        format!(
            "uniform state nu0 = {nu0}, e = {e}, theta0 = {}: {err}",
            c.theta0
        )
    })?;
    Ok((b, Coefficients::new(&b, c.variant.kernel())))
}

fn out_dir(c: &Common) -> Result<OutputDir, String> {
    OutputDir::create(&c.out, c.force).map_err(|e| format!("{e:#}"))
}

/// Fails before any work if one of `names` already exists in `dir` (unless `--force`).
fn claim(dir: &OutputDir, names: &[&str]) -> Result<(), String> {
    dir.claim(names).map_err(|e| format!("{e:#}"))
}

/// The path of result file `name` in `dir` (refused if it exists, unless `--force`).
fn file(dir: &OutputDir, name: impl AsRef<str>) -> Result<PathBuf, String> {
    dir.file(name.as_ref()).map_err(|e| format!("{e:#}"))
}

/// A CSV writer whose first line is `# granshear stability: <label>` (read_columns skips it).
fn csv_writer(path: &Path, label: &str) -> Result<csv::Writer<std::fs::File>, String> {
    use std::io::Write;
    let mut f =
        std::fs::File::create(path).map_err(|e| format!("creating {}: {e}", path.display()))?;
    writeln!(f, "# granshear stability: {label}")
        .map_err(|e| format!("writing {}: {e}", path.display()))?;
    Ok(csv::Writer::from_writer(f))
}

fn csv_row<I, T>(w: &mut csv::Writer<std::fs::File>, path: &Path, row: I) -> Result<(), String>
where
    I: IntoIterator<Item = T>,
    T: AsRef<[u8]>,
{
    w.write_record(row)
        .map_err(|e| format!("writing {}: {e}", path.display()))
}

fn csv_done(mut w: csv::Writer<std::fs::File>, path: &Path) -> Result<(), String> {
    w.flush()
        .map_err(|e| format!("writing {}: {e}", path.display()))?;
    println!("wrote {}", path.display());
    Ok(())
}

fn threads(c: &Common) -> usize {
    if c.threads > 0 {
        c.threads
    } else {
        std::thread::available_parallelism().map_or(1, |n| n.get())
    }
}

/// Most indices handed to a thread at a time by [`par_map`].
const BLOCK: usize = 64;

/// `out[i] = f(i)` for i in 0..n on `threads` threads. The threads take blocks of consecutive
/// indices (at most `BLOCK`, and at least 8 blocks per thread) from a shared counter until none
/// are left, so a thread that drew cheap items takes more of them (the Kelvin cells' cost varies
/// ~10x across the map; contiguous halves left one core idle for a third of the run).
/// Bit-identical for any thread count, since each value is computed on its own and stored at
/// its index.
fn par_map<T, F>(n: usize, threads: usize, f: F) -> Vec<T>
where
    T: Send + Default + Clone,
    F: Fn(usize) -> T + Sync,
{
    use std::sync::atomic::{AtomicUsize, Ordering};
    let next = AtomicUsize::new(0);
    let block = (n / (8 * threads.max(1))).clamp(1, BLOCK);
    let mut out = vec![T::default(); n];
    let parts: Vec<Vec<(usize, Vec<T>)>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..threads.max(1))
            .map(|_| {
                let (f, next) = (&f, &next);
                s.spawn(move || {
                    let mut mine = Vec::new();
                    loop {
                        let start = next.fetch_add(block, Ordering::Relaxed);
                        if start >= n {
                            break;
                        }
                        let end = (start + block).min(n);
                        mine.push((start, (start..end).map(f).collect()));
                    }
                    mine
                })
            })
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().unwrap_or_default())
            .collect()
    });
    for (start, vals) in parts.into_iter().flatten() {
        for (o, v) in out[start..].iter_mut().zip(vals) {
            *o = v;
        }
    }
    out
}

fn centre(lo: f64, hi: f64, n: usize, i: usize) -> f64 {
    lo + (hi - lo) * (i as f64 + 0.5) / n as f64
}

fn check_grid(name: &str, lo: f64, hi: f64, n: usize) -> Result<(), String> {
    if lo.is_finite() && hi.is_finite() && lo < hi && n >= 1 {
        Ok(())
    } else {
        Err(format!(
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
) -> Result<(), String> {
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
    lines::plot_svg(path, plot, &all).map_err(|e| format!("{e:#}"))?;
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

fn dispersion(a: &DispersionArgs) -> Result<(), String> {
    let (b, c) = base(a.nu0, a.e, &a.common)?;
    let dir = out_dir(&a.common)?;
    claim(
        &dir,
        &["dispersion.csv", "dispersion_re.svg", "dispersion_im.svg"],
    )?;
    let scan = Scan::new(a.ky_min, a.ky_max, a.points)
        .map_err(|e| format!("--ky-min/--ky-max/--points: {e}"))?;
    print_base(&b, &c, &a.common);
    let path = file(&dir, "dispersion.csv")?;
    let mut w = csv_writer(&path, &a.common.label())?;
    csv_row(
        &mut w,
        &path,
        [
            "kx", "ky", "re1", "im1", "re2", "im2", "re3", "im3", "re4", "im4",
        ],
    )?;
    let mut re: [Vec<(f64, f64)>; 4] = Default::default();
    let mut im: [Vec<(f64, f64)>; 4] = Default::default();
    let mut worst = 0.0f64;
    for i in 0..scan.points() {
        let ky = scan.k(i);
        let s = spectrum(&c, a.kx, ky).map_err(|e| format!("eigenvalues at k_y = {ky}: {e}"))?;
        worst = worst.max(s.residual);
        let mut row = vec![format!("{:e}", a.kx), format!("{ky:e}")];
        for (m, v) in s.values.iter().enumerate() {
            row.push(format!("{:e}", v.re));
            row.push(format!("{:e}", v.im));
            re[m].push((ky, v.re));
            im[m].push((ky, v.im));
        }
        csv_row(&mut w, &path, &row)?;
    }
    csv_done(w, &path)?;
    println!("largest characteristic-polynomial residual: {worst:.2e}");
    let bands = unstable_bands(&c, a.kx, &scan).map_err(|e| format!("band scan: {e}"))?;
    let peak = most_unstable(&c, a.kx, &scan).map_err(|e| format!("peak search: {e}"))?;
    println!("unstable k_y bands: {}", fmt_bands(&bands));
    println!(
        "largest growth rate {:.6e} (= {:.6e} a) at k_y = {:.6}{}",
        peak.growth,
        peak.growth / b.a,
        peak.ky,
        if peak.at_edge { " (scan edge)" } else { "" }
    );
    let title = |what: &str| {
        format!(
            "{what} of the four modes, nu0 = {}, e = {}, kx = {} ({})",
            a.nu0,
            a.e,
            a.kx,
            a.common.label()
        )
    };
    let mk = |v: &[Vec<(f64, f64)>; 4]| -> Vec<Series> {
        (0..4)
            .map(|m| (format!("mode {}", m + 1), v[m].clone()))
            .collect()
    };
    let (t_re, t_im) = (title("Re sigma"), title("Im sigma"));
    let plot = |title, y_label| lines::Plot {
        title,
        x_label: "k_y",
        y_label,
        log_y: false,
    };
    line_plot(
        &file(&dir, "dispersion_re.svg")?,
        &plot(&t_re, "Re sigma"),
        &mk(&re),
        Some(("0", 0.0)),
    )?;
    line_plot(
        &file(&dir, "dispersion_im.svg")?,
        &plot(&t_im, "Im sigma"),
        &mk(&im),
        None,
    )?;
    Ok(())
}

/// A (parameter, k_y) map of sigma_1 / a plus per-column band edges; `make` builds the
/// coefficients for the column parameter.
#[allow(clippy::too_many_arguments)]
fn band_map<F>(
    name: &str,
    par_name: &str,
    par: (f64, f64, usize),
    ky: &KyGrid,
    common: &Common,
    title: &str,
    make: F,
) -> Result<(), String>
where
    F: Fn(f64) -> Result<(BaseState<f64>, Coefficients<f64>), String> + Sync,
{
    let (p0, p1, nx) = par;
    check_grid(par_name, p0, p1, nx)?;
    check_grid("k_y", ky.ky_min, ky.ky_max, ky.ny)?;
    if ky.ky_min < 0.0 {
        return Err("--ky-min must be >= 0".into());
    }
    let dir = out_dir(common)?;
    let names = [
        format!("{name}.csv"),
        format!("{name}_edges.csv"),
        format!("{name}.svg"),
    ];
    claim(&dir, &names.iter().map(String::as_str).collect::<Vec<_>>())?;
    // Validate every column's base state once, before the threads start.
    let cols: Vec<(BaseState<f64>, Coefficients<f64>)> = (0..nx)
        .map(|i| make(centre(p0, p1, nx, i)))
        .collect::<Result<_, _>>()?;
    let n_thr = threads(common);
    let t0 = Instant::now();
    let vals = par_map(nx * ky.ny, n_thr, |idx| {
        let (i, j) = (idx % nx, idx / nx);
        let (b, c) = &cols[i];
        let k = centre(ky.ky_min, ky.ky_max, ky.ny, j);
        growth(c, 0.0, k).map_or(f64::NAN, |g| g / b.a)
    });
    let elapsed = t0.elapsed().as_secs_f64();
    println!(
        "{name}: {} x {} cells in {elapsed:.3} s on {n_thr} threads",
        nx, ky.ny
    );
    let failed = vals.iter().filter(|v| !v.is_finite()).count();
    if failed > 0 {
        eprintln!("warning: {failed} cells failed (eigenvalue error), drawn grey");
    }
    let path = file(&dir, format!("{name}.csv"))?;
    let mut w = csv_writer(&path, &common.label())?;
    csv_row(&mut w, &path, [par_name, "ky", "growth_over_a"])?;
    for (idx, v) in vals.iter().enumerate() {
        let (i, j) = (idx % nx, idx / nx);
        csv_row(
            &mut w,
            &path,
            [
                format!("{:e}", centre(p0, p1, nx, i)),
                format!("{:e}", centre(ky.ky_min, ky.ky_max, ky.ny, j)),
                format!("{v:e}"),
            ],
        )?;
    }
    csv_done(w, &path)?;
    // Band edges per column, refined by bisection (kernel), on threads as well.
    let scan = Scan::new(ky.ky_min.max(1e-3), ky.ky_max, (ky.ny as u32).max(2))
        .map_err(|e| format!("k_y grid: {e}"))?;
    let edges = par_map(nx, n_thr, |i| {
        let (b, c) = &cols[i];
        let bands = unstable_bands(c, 0.0, &scan).ok();
        let peak = most_unstable(c, 0.0, &scan).ok();
        (bands, peak, b.a)
    });
    let path = file(&dir, format!("{name}_edges.csv"))?;
    let mut w = csv_writer(&path, &common.label())?;
    csv_row(
        &mut w,
        &path,
        [
            par_name,
            "bands",
            "band_lo",
            "band_hi",
            "open_hi",
            "peak_ky",
            "peak_growth_over_a",
        ],
    )?;
    for (i, (bands, peak, a)) in edges.iter().enumerate() {
        let (nb, lo, hi, open) = match bands {
            Some(b) if !b.bands.is_empty() => {
                let first = b.bands[0];
                let last = b.bands[b.bands.len() - 1];
                (
                    b.bands.len().to_string(),
                    format!("{:e}", first.lo),
                    format!("{:e}", last.hi),
                    last.open_hi.to_string(),
                )
            }
            Some(_) => ("0".into(), String::new(), String::new(), String::new()),
            None => ("error".into(), String::new(), String::new(), String::new()),
        };
        let (pk, pg) = peak.map_or((String::new(), String::new()), |p| {
            (format!("{:e}", p.ky), format!("{:e}", p.growth / a))
        });
        csv_row(
            &mut w,
            &path,
            [
                format!("{:e}", centre(p0, p1, nx, i)),
                nb,
                lo,
                hi,
                open,
                pk,
                pg,
            ],
        )?;
    }
    csv_done(w, &path)?;
    let svg = file(&dir, format!("{name}.svg"))?;
    heatmap::write_svg(
        &svg,
        &Heatmap {
            z_range: None,
            title,
            x_label: par_name,
            y_label: "k_y",
            z_label: "sigma_1 / a",
            x_range: (p0, p1),
            y_range: (ky.ky_min, ky.ky_max),
            nx,
            ny: ky.ny,
            values: &vals,
            colours: ColourMap::Diverging,
        },
    )
    .map_err(|e| format!("{e:#}"))?;
    println!("wrote {}", svg.display());
    Ok(())
}

fn band_e(a: &BandEArgs) -> Result<(), String> {
    let title = format!(
        "largest growth rate / a over (e, k_y), nu0 = {} ({})",
        a.nu0,
        a.common.label()
    );
    band_map(
        "band_e",
        "e",
        (a.e_min, a.e_max, a.nx),
        &a.ky,
        &a.common,
        &title,
        |e| base(a.nu0, e, &a.common),
    )
}

fn band_nu(a: &BandNuArgs) -> Result<(), String> {
    let title = format!(
        "largest growth rate / a over (nu0, k_y), e = {} ({})",
        a.e,
        a.common.label()
    );
    band_map(
        "band_nu",
        "nu0",
        (a.nu_min, a.nu_max, a.nx),
        &a.ky,
        &a.common,
        &title,
        |nu| base(nu, a.e, &a.common),
    )
}

fn map(a: &MapArgs) -> Result<(), String> {
    check_grid("e", a.e_min, a.e_max, a.nx)?;
    check_grid("nu0", a.nu_min, a.nu_max, a.ny)?;
    let dir = out_dir(&a.common)?;
    claim(&dir, &["map_e_nu.csv", "map_e_nu.svg"])?;
    let mut cells = Vec::with_capacity(a.nx * a.ny);
    for j in 0..a.ny {
        for i in 0..a.nx {
            cells.push(base(
                centre(a.nu_min, a.nu_max, a.ny, j),
                centre(a.e_min, a.e_max, a.nx, i),
                &a.common,
            )?);
        }
    }
    let n_thr = threads(&a.common);
    let t0 = Instant::now();
    let vals = par_map(cells.len(), n_thr, |idx| {
        let (b, c) = &cells[idx];
        growth(c, 0.0, a.ky).map_or(f64::NAN, |g| g / b.a)
    });
    println!(
        "map: {} x {} cells in {:.3} s on {n_thr} threads",
        a.nx,
        a.ny,
        t0.elapsed().as_secs_f64()
    );
    let unstable = vals.iter().filter(|v| **v > 0.0).count();
    println!(
        "unstable cells at k_y = {}: {unstable} of {}",
        a.ky,
        vals.len()
    );
    let path = file(&dir, "map_e_nu.csv")?;
    let mut w = csv_writer(&path, &a.common.label())?;
    csv_row(&mut w, &path, ["e", "nu0", "ky", "growth_over_a"])?;
    for (idx, v) in vals.iter().enumerate() {
        let (i, j) = (idx % a.nx, idx / a.nx);
        csv_row(
            &mut w,
            &path,
            [
                format!("{:e}", centre(a.e_min, a.e_max, a.nx, i)),
                format!("{:e}", centre(a.nu_min, a.nu_max, a.ny, j)),
                format!("{:e}", a.ky),
                format!("{v:e}"),
            ],
        )?;
    }
    csv_done(w, &path)?;
    let title = format!(
        "largest growth rate / a over (e, nu0), k_y = {} ({})",
        a.ky,
        a.common.label()
    );
    let svg = file(&dir, "map_e_nu.svg")?;
    heatmap::write_svg(
        &svg,
        &Heatmap {
            z_range: None,
            title: &title,
            x_label: "e",
            y_label: "nu0",
            z_label: "sigma_1 / a",
            x_range: (a.e_min, a.e_max),
            y_range: (a.nu_min, a.nu_max),
            nx: a.nx,
            ny: a.ny,
            values: &vals,
            colours: ColourMap::Diverging,
        },
    )
    .map_err(|e| format!("{e:#}"))?;
    println!("wrote {}", svg.display());
    Ok(())
}

fn kelvin(a: &KelvinArgs) -> Result<(), String> {
    let (b, c) = base(a.nu0, a.e, &a.common)?;
    check_grid("k_x0", 0.0, a.kx_max, a.nx)?;
    check_grid("k_y0", -a.ky_max, a.ky_max, a.ny)?;
    let mut strains = a.strains.clone();
    if strains.is_empty() || strains.iter().any(|s| !(s.is_finite() && *s >= 0.0)) {
        return Err("--strains: need non-negative finite strains".into());
    }
    strains.sort_by(f64::total_cmp);
    if !(a.rtol > 0.0 && a.rtol < 1.0) {
        return Err("--rtol must lie in (0, 1)".into());
    }
    if b.a <= 0.0 {
        return Err("no shear (e = 1): strains are undefined".into());
    }
    let dir = out_dir(&a.common)?;
    claim(&dir, &["kelvin.csv"])?;
    print_base(&b, &c, &a.common);
    let times: Vec<f64> = strains.iter().map(|s| s / b.a).collect();
    let opts = OdeOptions::new(a.rtol, a.rtol * 1e-2);
    let n_thr = threads(&a.common);
    let nt = times.len();
    let t0 = Instant::now();
    let per_cell = |idx: usize| {
        let (i, j) = (idx % a.nx, idx / a.nx);
        let kx0 = centre(0.0, a.kx_max, a.nx, i);
        let ky0 = centre(-a.ky_max, a.ky_max, a.ny, j);
        let mut out = vec![KelvinSample::default(); nt];
        let run = match a.method {
            KelvinMethod::Real | KelvinMethod::Segments => shearing_mode_real,
            KelvinMethod::Complex => shearing_mode,
        };
        match run(&c, kx0, ky0, &times, &mut out, &opts) {
            Ok(_) => Some(out),
            Err(_) => None,
        }
    };
    let cells = if a.method == KelvinMethod::Segments && !c.printed_advection {
        let ky0s: Vec<f64> = (0..a.ny)
            .map(|j| centre(-a.ky_max, a.ky_max, a.ny, j))
            .collect();
        let columns = par_map(a.nx, n_thr, |i| {
            let kx0 = centre(0.0, a.kx_max, a.nx, i);
            kelvin_column(&c, kx0, &ky0s, &times, &opts)
        });
        let mut cells = vec![None; a.nx * a.ny];
        for (i, col) in columns.into_iter().enumerate() {
            for j in 0..a.ny {
                let idx = i + a.nx * j;
                cells[idx] = match &col {
                    Some(col) => Some(col[j].clone()),
                    // A failed segment: this column cell by cell (each failure reported there).
                    None => per_cell(idx),
                };
            }
        }
        cells
    } else {
        par_map(a.nx * a.ny, n_thr, per_cell)
    };
    println!(
        "kelvin: {} x {} modes x {nt} strains in {:.3} s on {n_thr} threads ({:?} propagator)",
        a.nx,
        a.ny,
        t0.elapsed().as_secs_f64(),
        a.method
    );
    let failed = cells.iter().filter(|c| c.is_none()).count();
    if failed > 0 {
        eprintln!("warning: {failed} modes failed to integrate, drawn grey");
    }
    let path = file(&dir, "kelvin.csv")?;
    let mut w = csv_writer(&path, &a.common.label())?;
    csv_row(
        &mut w,
        &path,
        [
            "kx0",
            "ky0",
            "strain",
            "t",
            "ky",
            "amplification",
            "density_amplification",
            "growth_over_a",
            "frozen_over_a",
        ],
    )?;
    for (idx, cell) in cells.iter().enumerate() {
        let (i, j) = (idx % a.nx, idx / a.nx);
        let kx0 = centre(0.0, a.kx_max, a.nx, i);
        let ky0 = centre(-a.ky_max, a.ky_max, a.ny, j);
        for (k, s) in strains.iter().enumerate() {
            let row = match cell {
                Some(o) => [
                    format!("{kx0:e}"),
                    format!("{ky0:e}"),
                    format!("{s}"),
                    format!("{:e}", o[k].t),
                    format!("{:e}", o[k].ky),
                    format!("{:e}", o[k].amplification),
                    format!("{:e}", o[k].density),
                    format!("{:e}", o[k].growth / b.a),
                    format!("{:e}", o[k].frozen / b.a),
                ],
                None => [
                    format!("{kx0:e}"),
                    format!("{ky0:e}"),
                    format!("{s}"),
                    String::new(),
                    String::new(),
                    String::new(),
                    String::new(),
                    String::new(),
                    String::new(),
                ],
            };
            csv_row(&mut w, &path, &row)?;
        }
    }
    csv_done(w, &path)?;
    for (k, s) in strains.iter().enumerate() {
        let pick = |f: fn(&KelvinSample<f64>) -> f64| -> Vec<f64> {
            cells
                .iter()
                .map(|c| c.as_ref().map_or(f64::NAN, |o| f(&o[k])))
                .collect()
        };
        let log_g = pick(|o| o.amplification.log10());
        let log_d = pick(|o| o.density.log10());
        let frozen = pick(|o| o.frozen);
        let frozen: Vec<f64> = frozen.iter().map(|v| v / b.a).collect();
        let top = |v: &[f64]| {
            v.iter()
                .copied()
                .filter(|v| v.is_finite())
                .fold(f64::MIN, f64::max)
        };
        let n_unst = frozen.iter().filter(|v| **v > 0.0).count();
        println!(
            "strain {s}: max amplification {:.4e}, max density amplification {:.4e}, frozen-unstable cells {n_unst} of {}",
            10f64.powf(top(&log_g)),
            10f64.powf(top(&log_d)),
            frozen.len()
        );
        for (what, vals, label) in [
            ("amplification", &log_g, "log10 G"),
            ("density", &log_d, "log10 G_nu"),
            ("frozen", &frozen, "sigma_frozen / a"),
        ] {
            let title = format!(
                "{what}, strain a t = {s}, nu0 = {}, e = {} ({})",
                a.nu0,
                a.e,
                a.common.label()
            );
            let svg = file(&dir, format!("kelvin_{what}_strain{s}.svg"))?;
            heatmap::write_svg(
                &svg,
                &Heatmap {
                    z_range: None,
                    title: &title,
                    x_label: "k_x0",
                    y_label: "k_y0",
                    z_label: label,
                    x_range: (0.0, a.kx_max),
                    y_range: (-a.ky_max, a.ky_max),
                    nx: a.nx,
                    ny: a.ny,
                    values: vals,
                    colours: ColourMap::Diverging,
                },
            )
            .map_err(|e| format!("{e:#}"))?;
            println!("wrote {}", svg.display());
        }
    }
    Ok(())
}

/// The Kelvin samples of one k_x0 column, `out[j][k]` for `k_y0 = ky0s[j]` at `times[k]`, from
/// shared segment propagators (docs/stability.md, sec. 6).
///
/// L depends on t only through `k_y(t) = k_y0 - a k_x0 t`, so the propagator of cell j up to
/// t_k is the ordered product of the propagators of the segments between consecutive points of
/// the sorted set `{k_y0_j - a k_x0 t_k}` that lie between `k_y0_j` and `k_y0_j - a k_x0 t_k`.
/// Each segment is integrated once ([`real_propagator`], same options as a whole cell; first
/// trial step the whole segment). For each sample time the windows of segments slide
/// monotonically as k_y0 falls, and their products are kept by a two-stack window: suffix
/// products of the front part, one running product of the back part; about 3 products per
/// window, each product exact up to rounding (no inverses). `None` if k_x0 a = 0 or a segment
/// fails (the caller then integrates the column cell by cell).
fn kelvin_column(
    c: &Coefficients<f64>,
    kx0: f64,
    ky0s: &[f64],
    times: &[f64],
    opts: &OdeOptions<f64>,
) -> Option<Vec<Vec<KelvinSample<f64>>>> {
    let rate = c.a * kx0;
    if !(rate > 0.0 && rate.is_finite()) {
        return None;
    }
    let kappa = |j: usize, k: usize| ky0s[j] - rate * times[k];
    let mut points: Vec<f64> = Vec::with_capacity(ky0s.len() * times.len() + ky0s.len());
    for (j, &ky0) in ky0s.iter().enumerate() {
        points.push(ky0);
        for k in 0..times.len() {
            points.push(kappa(j, k));
        }
    }
    // Descending k_y = increasing time along every mode.
    points.sort_by(|x, y| y.total_cmp(x));
    points.dedup();
    let index = |v: f64| points.binary_search_by(|p| v.total_cmp(p)).ok();
    let mut segments: Vec<RMat4<f64>> = Vec::with_capacity(points.len().saturating_sub(1));
    for w in points.windows(2) {
        let duration = (w[0] - w[1]) / rate;
        let mut o = *opts;
        o.h_init = duration;
        segments.push(real_propagator(c, kx0, w[0], duration, &o).ok()?.0);
    }
    let identity = {
        let mut m = [[0.0; 4]; 4];
        for (d, row) in m.iter_mut().enumerate() {
            row[d] = 1.0;
        }
        m
    };
    let mut out = vec![vec![KelvinSample::default(); times.len()]; ky0s.len()];
    // Cells by decreasing k_y0: their windows move to later segments.
    let mut order: Vec<usize> = (0..ky0s.len()).collect();
    order.sort_by(|&x, &y| ky0s[y].total_cmp(&ky0s[x]));
    for k in 0..times.len() {
        let (mut lo, mut mid, mut hi) = (0usize, 0usize, 0usize);
        let mut front: Vec<RMat4<f64>> = vec![identity; segments.len()];
        let mut back = identity;
        for &j in &order {
            let (new_lo, new_hi) = (index(ky0s[j])?, index(kappa(j, k))?);
            if new_lo < lo || new_hi < hi || new_hi < new_lo {
                return None;
            }
            while hi < new_hi {
                back = rmat_mul(&segments[hi], &back);
                hi += 1;
            }
            lo = new_lo;
            if lo >= mid {
                // Rebuild the front as suffix products over [lo, hi); the back is empty.
                mid = hi;
                let mut acc = identity;
                for m in (lo..hi).rev() {
                    acc = rmat_mul(&acc, &segments[m]);
                    front[m] = acc;
                }
                back = identity;
            }
            let phi = if lo < mid {
                rmat_mul(&back, &front[lo])
            } else {
                back
            };
            out[j][k] = sample_real(c, kx0, ky0s[j], times[k], &phi).ok()?;
        }
    }
    Some(out)
}

fn channel(a: &ChannelArgs) -> Result<(), String> {
    check_grid("e", a.e_min, a.e_max, a.points)?;
    if !(a.delta > 0.0 && a.delta.is_finite()) {
        return Err("--delta must be positive".into());
    }
    if a.nu0.is_empty() {
        return Err("--nu0: give at least one area fraction".into());
    }
    let dir = out_dir(&a.common)?;
    claim(&dir, &["channel.csv", "channel.svg"])?;
    let scan =
        Scan::new(1e-3, a.ky_max, a.ky_points).map_err(|e| format!("--ky-max/--ky-points: {e}"))?;
    let path = file(&dir, "channel.csv")?;
    let mut w = csv_writer(&path, &a.common.label())?;
    csv_row(
        &mut w,
        &path,
        [
            "nu0",
            "e",
            "delta_c",
            "band_hi",
            "bounded_by_scan",
            "unstable_modes_at_delta",
            "delta",
        ],
    )?;
    let n_thr = threads(&a.common);
    let mut series = Vec::new();
    for &nu0 in a.nu0.iter() {
        let es: Vec<f64> = (0..a.points)
            .map(|i| centre(a.e_min, a.e_max, a.points, i))
            .collect();
        let coeffs: Vec<_> = es
            .iter()
            .map(|&e| base(nu0, e, &a.common))
            .collect::<Result<_, _>>()?;
        let rows = par_map(es.len(), n_thr, |i| {
            let (_, c) = &coeffs[i];
            let crit = critical_height(c, &scan).ok();
            let modes = channel_modes(c, a.delta, 200).ok();
            (crit, modes)
        });
        let mut pts = Vec::new();
        for (e, (crit, modes)) in es.iter().zip(rows.iter()) {
            let (dc, hi, bounded) = match crit {
                Some(cr) => (
                    cr.delta_c.map_or(String::new(), |d| format!("{d:e}")),
                    cr.bands.top().map_or(String::new(), |h| format!("{h:e}")),
                    cr.bounded_by_scan.to_string(),
                ),
                None => ("error".into(), String::new(), String::new()),
            };
            if let Some(d) = crit.as_ref().and_then(|c| c.delta_c) {
                pts.push((*e, d));
            }
            let um = modes.map_or("error".to_string(), |m| m.unstable.to_string());
            csv_row(
                &mut w,
                &path,
                [
                    format!("{nu0}"),
                    format!("{e:e}"),
                    dc,
                    hi,
                    bounded,
                    um,
                    format!("{}", a.delta),
                ],
            )?;
        }
        println!(
            "nu0 = {nu0}: {} of {} e values have an unstable k_x = 0 band (finite Delta_c); {} are stable at every height",
            pts.len(),
            a.points,
            a.points - pts.len()
        );
        if let (Some(first), Some(last)) = (pts.first(), pts.last()) {
            println!(
                "  Delta_c from {:.4} (e = {:.4}) to {:.4} (e = {:.4}); DEM Delta = {}",
                first.1, first.0, last.1, last.0, a.delta
            );
        }
        series.push((format!("nu0 = {nu0}"), pts));
    }
    csv_done(w, &path)?;
    let title = format!(
        "critical channel height (k_x = 0 modes, {} L)",
        a.common.label()
    );
    let hl = format!("Delta = {}", a.delta);
    line_plot(
        &file(&dir, "channel.svg")?,
        &lines::Plot {
            title: &title,
            x_label: "e",
            y_label: "Delta_c",
            log_y: true,
        },
        &series,
        Some((&hl, a.delta)),
    )?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kelvin_columns_match_cell_by_cell_integration() {
        let b = BaseState::new(0.12, 0.798, 1.0, CoefficientSet::Printed).unwrap();
        let c = Coefficients::new(&b, Variant::Derived);
        let times: Vec<f64> = [0.0, 1.0, 2.0, 4.0, 8.0].iter().map(|s| s / b.a).collect();
        // atol far below every G (>= 1e-9 here): relative comparison throughout.
        let opts = OdeOptions::new(1e-10, 1e-22);
        let ky0s: Vec<f64> = (0..9).map(|j| centre(-0.3, 0.3, 9, j)).collect();
        for kx0 in [0.005, 0.1, 0.3] {
            let col = kelvin_column(&c, kx0, &ky0s, &times, &opts).unwrap();
            for (j, &ky0) in ky0s.iter().enumerate() {
                let mut one = vec![KelvinSample::default(); times.len()];
                shearing_mode_real(&c, kx0, ky0, &times, &mut one, &opts).unwrap();
                for (x, y) in col[j].iter().zip(one.iter()) {
                    let g = y.amplification;
                    // Both at rtol 1e-10: global errors ~1e-9 relative each.
                    assert!(
                        (x.amplification - g).abs() < 2e-8 * g,
                        "{kx0}, {ky0}, t = {}: {} vs {g}",
                        y.t,
                        x.amplification
                    );
                    assert!((x.density - y.density).abs() < 2e-8 * g);
                    assert!((x.growth - y.growth).abs() < 1e-6 * (1.0 + y.growth.abs()));
                    // The same frozen matrix at the same time: identical arithmetic.
                    assert_eq!(x.frozen, y.frozen);
                    assert_eq!((x.t, x.ky), (y.t, y.ky));
                }
            }
        }
        // No shear along the column: the caller integrates cell by cell.
        assert!(kelvin_column(&c, 0.0, &ky0s, &times, &opts).is_none());
    }

    #[test]
    fn maps_are_bit_identical_for_any_thread_count() {
        let common = Common {
            theta0: 1.0,
            variant: VariantArg::Derived,
            coefficients: CoefficientsArg::Printed,
            out: PathBuf::from("unused"),
            threads: 1,
            force: true,
        };
        let (_, c) = base(0.3, 0.7, &common).unwrap();
        let cell = |i: usize| growth(&c, 0.01 * (i % 7) as f64, 0.002 + 0.01 * i as f64).unwrap();
        let one = par_map(101, 1, cell);
        for t in [2, 3, 8, 200] {
            let many = par_map(101, t, cell);
            assert!(one
                .iter()
                .zip(many.iter())
                .all(|(a, b)| a.to_bits() == b.to_bits()));
        }
    }

    fn tmp_common(tag: &str) -> Common {
        Common {
            theta0: 1.0,
            variant: VariantArg::Derived,
            coefficients: CoefficientsArg::Printed,
            out: std::env::temp_dir().join(format!("granshear-stab-{tag}-{}", std::process::id())),
            threads: 2,
            force: true,
        }
    }

    /// Every row of a CSV has as many fields as its header.
    fn check_csv(path: &Path, columns: usize) -> usize {
        let mut r = csv::ReaderBuilder::new()
            .comment(Some(b'#'))
            .from_path(path)
            .unwrap();
        assert_eq!(r.headers().unwrap().len(), columns, "{}", path.display());
        r.records()
            .map(|rec| assert_eq!(rec.unwrap().len(), columns))
            .count()
    }

    #[test]
    fn every_subcommand_writes_consistent_csvs_on_a_small_grid() {
        let common = tmp_common("all");
        let ky = KyGrid {
            ky_min: 1e-3,
            ky_max: 0.5,
            ny: 6,
        };
        let cmds = [
            StabilityCommand::Dispersion(DispersionArgs {
                nu0: 0.4,
                e: 0.798,
                kx: 0.0,
                ky_min: 1e-3,
                ky_max: 0.5,
                points: 20,
                common: common.clone(),
            }),
            StabilityCommand::BandE(BandEArgs {
                nu0: 0.4,
                e_min: 0.6,
                e_max: 0.9,
                nx: 5,
                ky: ky.clone(),
                common: common.clone(),
            }),
            StabilityCommand::BandNu(BandNuArgs {
                e: 0.798,
                nu_min: 0.1,
                nu_max: 0.5,
                nx: 5,
                ky: ky.clone(),
                common: common.clone(),
            }),
            StabilityCommand::Map(MapArgs {
                ky: 0.05,
                e_min: 0.6,
                e_max: 0.9,
                nu_min: 0.1,
                nu_max: 0.5,
                nx: 4,
                ny: 3,
                common: common.clone(),
            }),
            StabilityCommand::Kelvin(KelvinArgs {
                nu0: 0.12,
                e: 0.798,
                kx_max: 0.2,
                ky_max: 0.2,
                nx: 3,
                ny: 4,
                strains: vec![0.0, 1.0],
                rtol: 1e-6,
                method: KelvinMethod::Segments,
                common: common.clone(),
            }),
            StabilityCommand::Channel(ChannelArgs {
                nu0: vec![0.12, 0.4],
                e_min: 0.6,
                e_max: 0.9,
                points: 3,
                ky_max: 1.0,
                ky_points: 50,
                delta: 180.0,
                common: common.clone(),
            }),
        ];
        for command in cmds {
            run(StabilityArgs { command }).unwrap();
        }
        let d = &common.out;
        assert_eq!(check_csv(&d.join("dispersion.csv"), 10), 20);
        assert_eq!(check_csv(&d.join("band_e.csv"), 3), 30);
        assert_eq!(check_csv(&d.join("band_e_edges.csv"), 7), 5);
        assert_eq!(check_csv(&d.join("band_nu.csv"), 3), 30);
        assert_eq!(check_csv(&d.join("map_e_nu.csv"), 4), 12);
        assert_eq!(check_csv(&d.join("kelvin.csv"), 9), 24);
        assert_eq!(check_csv(&d.join("channel.csv"), 7), 6);
        assert!(d.join("kelvin_density_strain1.svg").exists());
        std::fs::remove_dir_all(d).unwrap();
    }

    #[test]
    fn bad_user_input_is_an_error_not_a_panic() {
        let common = Common {
            theta0: -1.0,
            variant: VariantArg::Derived,
            coefficients: CoefficientsArg::Printed,
            out: PathBuf::from("unused"),
            threads: 1,
            force: true,
        };
        assert!(base(0.12, 0.798, &common).unwrap_err().contains("theta0"));
        assert!(check_grid("e", 1.0, 0.5, 10).is_err());
    }
}
