//! `granshear relax`: the 1D time-dependent hydrodynamics of the shear cell (thesis ch. 8,
//! kernel `theory::relax`) from a uniform start or from a DEM run's profiles, with
//! space-time maps and, with `--compare`, the DEM's maps beside them on the same colour scales.

mod compare;
mod initial;

use crate::cli::coefficients::{CoefficientsArg, RadialArg};
use crate::output::dir::OutputDir;
use crate::output::spacetime;
use crate::output::table::write_commented;
use anyhow::{bail, Result};
use clap::{Args, ValueEnum};
use granshear_kernel::theory::coeffs::{e_eff, CoefficientSet, Coefficients, Radial};
use granshear_kernel::theory::relax::{Channel, Full, Integrator, Model, Relax, Simplified, Walls};
use indicatif::{ProgressBar, ProgressStyle};
use initial::Initial;
use std::fmt::Write as _;
use std::io::IsTerminal;
use std::path::PathBuf;
use std::time::Instant;

/// Options of `granshear relax`.
#[derive(Debug, Args)]
pub struct RelaxArgs {
    /// Output folder.
    #[arg(long, default_value = "out/relax")]
    pub out: PathBuf,
    /// Overwrite results of an earlier run in --out.
    #[arg(long)]
    pub force: bool,
    /// Start from this DEM run's profiles.csv instead of a uniform gas.
    #[arg(long, value_name = "RUN_DIR")]
    pub from: Option<PathBuf>,
    /// With --from: the DEM time to start from (nearest output interval; default the first).
    #[arg(long, requires = "from")]
    pub t_start: Option<f64>,
    /// With --from: a polynomial fit of the DEM profiles (thesis fig. 8.1) or the binned ones.
    #[arg(long, value_enum, default_value_t = Initial::Fit)]
    pub initial: Initial,
    /// Degree of the polynomial fit.
    #[arg(long, default_value_t = 10, value_parser = crate::cli::limits::count::<usize>(0, 64, "degree of the polynomial fit"))]
    pub degree: usize,
    /// Running-mean width (slabs) for --initial binned.
    #[arg(long, default_value_t = 5, value_parser = crate::cli::limits::count::<usize>(1, 100_000, "slabs of the running mean"))]
    pub smooth: usize,
    /// Equations: all of (5.51) in 1D, or the simplified ones of sec. 8.5.
    #[arg(long, value_enum, default_value_t = ModelArg::Full)]
    pub model: ModelArg,
    /// Transport coefficients.
    #[arg(long, value_enum, default_value_t = CoefficientsArg::Corrected)]
    pub coefficients: CoefficientsArg,
    /// Radial distribution at contact: Henderson's (5.13) or Torquato's, which diverges at
    /// random close packing (0.82).
    #[arg(long, value_enum, default_value_t = RadialArg::Henderson)]
    pub radial: RadialArg,
    /// Walls: Johnson-Jackson (8.4)-(8.7) or no slip with no heat flux.
    #[arg(long, value_enum, default_value_t = WallsArg::JohnsonJackson)]
    pub walls: WallsArg,
    /// Specularity phi of the Johnson-Jackson walls.
    #[arg(long, default_value_t = 0.20)]
    pub phi: f64,
    /// Wall dissipation Phi of the Johnson-Jackson walls.
    #[arg(long = "Phi", default_value_t = 0.24)]
    pub big_phi: f64,
    /// Restitution used by the theory (overrides --e-bare and --mu-friction).
    #[arg(long)]
    pub e: Option<f64>,
    /// Bare restitution; with --mu-friction the theory takes e_eff (5.35).
    #[arg(long, default_value_t = 0.85)]
    pub e_bare: f64,
    /// Coulomb friction for e_eff (0: the bare e).
    #[arg(long, default_value_t = 0.2)]
    pub mu_friction: f64,
    /// Channel height Delta.
    #[arg(long, default_value_t = 180.0)]
    pub height: f64,
    /// Number of cells (at most 100000).
    #[arg(long, default_value_t = 180, value_parser = crate::cli::limits::count::<usize>(2, 100_000, "cells of the PDE grid"))]
    pub cells: usize,
    /// Mean area fraction of the uniform start.
    #[arg(long, default_value_t = 0.12)]
    pub nu_bar: f64,
    /// Temperature of the uniform start.
    #[arg(long, default_value_t = 1.0)]
    pub theta0: f64,
    /// Time integrator.
    #[arg(long, value_enum, default_value_t = IntegratorArg::Rkc)]
    pub integrator: IntegratorArg,
    /// Time step [default: 0.01 with rk4 (the thesis's); with rkc 0.9 of its CFL limit, each step].
    #[arg(long)]
    pub dt: Option<f64>,
    /// Time to integrate.
    #[arg(long, default_value_t = 5000.0)]
    pub time: f64,
    /// Output interval of relax.csv and the maps.
    #[arg(long, default_value_t = 10.0)]
    pub every: f64,
    /// A DEM run to compare with: its maps on the same colour scales, cluster tracks, u_y.
    #[arg(long, value_name = "RUN_DIR")]
    pub compare: Option<PathBuf>,
}

/// `--model`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ModelArg {
    /// (5.51) reduced to 1D.
    Full,
    /// Sec. 8.5: no eta, no div-u part of chi, no momentum advection.
    Simplified,
}

/// `--walls`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum WallsArg {
    /// Johnson-Jackson with --phi and --Phi.
    JohnsonJackson,
    /// No slip, no heat flux.
    NoSlip,
}

/// `--integrator`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum IntegratorArg {
    /// Classical RK4 at a fixed dt (refused beyond its stability limit).
    Rk4,
    /// Runge-Kutta-Chebyshev, second order, stages chosen from the stiffness.
    Rkc,
}

/// What one relaxation produced, for the caller and the summary.
pub struct Outcome {
    /// Output times.
    pub t: Vec<f64>,
    /// Cell centres.
    pub y: Vec<f64>,
    /// (nu, u_x, u_y, theta) per output time, cell-major within each.
    pub fields: [Vec<f64>; 4],
    /// Steps and right-hand-side evaluations.
    pub steps: u64,
    /// Evaluations.
    pub evals: u64,
    /// Relative change of the mass over the run.
    pub mass_drift: f64,
}

/// Runs `granshear relax`.
pub fn run(a: &RelaxArgs) -> Result<()> {
    check_args(a)?;
    let e = a.e.unwrap_or_else(|| e_eff(a.e_bare, a.mu_friction));
    let set = CoefficientSet::from(a.coefficients);
    let radial = Radial::from(a.radial);
    let coeffs = Coefficients::new(e, set)
        .map_err(|err| anyhow::anyhow!("restitution e = {e}: {err}"))?
        .with_radial(radial);
    let dem = match &a.from {
        Some(run) => Some(initial::read_dem(run)?),
        None => None,
    };
    let cmp = match &a.compare {
        Some(run) => Some(initial::read_dem(run)?),
        None => None,
    };
    let mut names = vec![
        "relax.csv",
        "series.csv",
        "summary.txt",
        "spacetime-nu.svg",
        "spacetime-theta.svg",
        "spacetime-ux.svg",
        "spacetime-uy.svg",
    ];
    if cmp.is_some() {
        names.extend(compare::FILES);
    }
    let out = OutputDir::create(&a.out, a.force)?;
    out.claim(&names)?;
    let h = a.height / a.cells as f64;
    let at: Vec<f64> = (0..a.cells)
        .map(|k| -0.5 * a.height + (k as f64 + 0.5) * h)
        .collect();
    // The DEM interval to start from (its time is the PDE's t = 0), or a uniform gas.
    let (start, t_dem) = match &dem {
        Some(iv) => {
            let picked = initial::pick(iv, a.t_start)?;
            let p = initial::from_dem(picked, a.initial, a.degree, a.smooth, a.height, &at)?;
            (p, picked.t)
        }
        None => (
            initial::uniform(a.nu_bar, a.theta0, 1.0, a.height, &at),
            0.0,
        ),
    };
    let walls = match a.walls {
        WallsArg::JohnsonJackson => Walls::JohnsonJackson {
            phi: a.phi,
            big_phi: a.big_phi,
        },
        WallsArg::NoSlip => Walls::NoSlipAdiabatic,
    };
    let channel = Channel {
        height: a.height,
        cells: a.cells,
        wall_speed: 1.0,
        walls,
    };
    let label = format!(
        "{} model, {set} coefficients, g {}, e = {e:.4}, {}, {} cells, {:?}",
        match a.model {
            ModelArg::Full => Full::NAME,
            ModelArg::Simplified => Simplified::NAME,
        },
        radial.name(),
        match a.walls {
            WallsArg::JohnsonJackson =>
                format!("Johnson-Jackson walls phi = {}, Phi = {}", a.phi, a.big_phi),
            WallsArg::NoSlip => "no-slip adiabatic walls".to_string(),
        },
        a.cells,
        a.integrator
    );
    println!("relax: {label}\ninitial: {}", start.note);
    let t0 = Instant::now();
    let (res, series, failure) = match a.model {
        ModelArg::Full => integrate::<Full>(a, channel, coeffs, &start)?,
        ModelArg::Simplified => integrate::<Simplified>(a, channel, coeffs, &start)?,
    };
    let wall = t0.elapsed();
    let comments = [
        format!("granshear relax: {label}"),
        format!("initial: {}", start.note),
        format!("t = 0 is DEM time {t_dem}"),
    ];
    write_output(&out, &comments, &res, &series)?;
    let mut summary = format!(
        "{}\n{}\nintegrated to t = {} (DEM time {}) in {:.3} s: {} steps, {} right-hand-side \
         evaluations; mass drift {:.2e}\n",
        comments[0],
        comments[1],
        res.t.last().copied().unwrap_or(0.0),
        res.t.last().copied().unwrap_or(0.0) + t_dem,
        wall.as_secs_f64(),
        res.steps,
        res.evals,
        res.mass_drift
    );
    if let Some(err) = &failure {
        let _ = writeln!(
            summary,
            "stopped at t = {}: {err} (the outputs hold the evolution up to there)",
            res.t.last().copied().unwrap_or(0.0)
        );
    }
    write_maps(&out, &res, &label, cmp.as_deref(), t_dem, &mut summary)?;
    std::fs::write(out.file("summary.txt")?, &summary)
        .map_err(|err| anyhow::anyhow!("writing summary.txt in {}: {err}", out.path().display()))?;
    print!("{summary}");
    println!("wrote {}", out.path().display());
    match failure {
        Some(err) => bail!("the relaxation stopped early: {err}"),
        None => Ok(()),
    }
}

fn check_args(a: &RelaxArgs) -> Result<()> {
    if !(a.height.is_finite() && a.height > 0.0) {
        bail!("--height must be positive (got {})", a.height);
    }
    if !(3..=100_000).contains(&a.cells) {
        bail!("--cells must lie in 3..=100000 (got {})", a.cells);
    }
    if !(a.time.is_finite() && a.time > 0.0) {
        bail!("--time must be positive (got {})", a.time);
    }
    if !(a.every.is_finite() && a.every > 0.0) {
        bail!("--every must be positive (got {})", a.every);
    }
    let outputs = a.time / a.every;
    if outputs * a.cells as f64 > 2e7 {
        bail!(
            "--time / --every x --cells = {:.3e} output values; at most 2e7 (raise --every)",
            outputs * a.cells as f64
        );
    }
    if let Some(dt) = a.dt {
        if !(dt.is_finite() && dt > 0.0) {
            bail!("--dt must be positive (got {dt})");
        }
    }
    if !(a.nu_bar > 0.0 && a.nu_bar < 0.9 && a.theta0 > 0.0 && a.theta0.is_finite()) {
        bail!("--nu-bar must lie in (0, 0.9) and --theta0 be positive");
    }
    Ok(())
}

type Series = [Vec<f64>; 6];

/// The outcome so far, the time series, and the error that stopped the run early, if any.
type Integrated = (Outcome, Series, Option<String>);

fn integrate<M: Model>(
    a: &RelaxArgs,
    channel: Channel<f64>,
    coeffs: Coefficients<f64>,
    start: &initial::Profiles,
) -> Result<Integrated> {
    let n = channel.cells;
    let mut state = vec![0.0; 4 * n];
    let mut work = vec![0.0; Relax::<f64, M>::WORK_PER_CELL * n];
    let mut r = Relax::<f64, M>::new(channel, coeffs, &mut state, &mut work)
        .map_err(|e| anyhow::anyhow!("{e}"))?;
    for k in 0..n {
        r.set_cell(k, start.nu[k], start.ux[k], start.uy[k], start.theta[k]);
    }
    r.check()
        .map_err(|e| anyhow::anyhow!("initial state: {e}"))?;
    let integ = match a.integrator {
        IntegratorArg::Rk4 => Integrator::Rk4,
        IntegratorArg::Rkc => Integrator::Rkc,
    };
    let mut res = Outcome {
        t: Vec::new(),
        y: (0..n).map(|k| r.y(k)).collect(),
        fields: Default::default(),
        steps: 0,
        evals: 0,
        mass_drift: 0.0,
    };
    let mut series: Series = Default::default();
    let m0 = r.totals()[0];
    let record = |r: &Relax<'_, f64, M>, res: &mut Outcome, series: &mut Series| {
        res.t.push(r.time());
        for k in 0..n {
            let c = r.cell(k);
            for (f, v) in res.fields.iter_mut().zip(c) {
                f.push(v);
            }
        }
        let tot = r.totals();
        series[0].push(r.time());
        for (s, v) in series[1..5].iter_mut().zip(tot) {
            s.push(v);
        }
        series[5].push(res.evals as f64);
    };
    record(&r, &mut res, &mut series);
    let outputs = (a.time / a.every).round().max(1.0) as u64;
    let bar = std::io::stderr().is_terminal().then(|| {
        let b = ProgressBar::new(outputs);
        b.set_style(
            ProgressStyle::with_template("{bar:30} t {msg}  ETA {eta}")
                .unwrap_or_else(|_| ProgressStyle::default_bar()),
        );
        b
    });
    let mut failure = None;
    'outputs: for j in 1..=outputs {
        let t_next = (j as f64 * a.every).min(a.time);
        while r.time() < t_next - 1e-12 * t_next.max(1.0) {
            let dt_want = match (a.dt, integ) {
                (Some(dt), _) => dt,
                (None, Integrator::Rk4) => 0.01,
                (None, _) => 0.9 * r.rkc_limit(),
            };
            let dt = dt_want.min(t_next - r.time());
            match r.step(dt, integ) {
                Ok(evals) => res.evals += u64::from(evals),
                Err(e) => {
                    failure = Some(e.to_string());
                    break 'outputs;
                }
            }
            res.steps += 1;
        }
        record(&r, &mut res, &mut series);
        if let Some(b) = &bar {
            b.set_position(j);
            b.set_message(format!("{:.1} / {}", r.time(), a.time));
        }
    }
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    res.mass_drift = (r.totals()[0] - m0) / m0;
    Ok((res, series, failure))
}

fn write_output(
    out: &OutputDir,
    comments: &[String],
    res: &Outcome,
    series: &Series,
) -> Result<()> {
    let (t, y) = long_columns(res);
    write_commented(
        &out.file("relax.csv")?,
        comments,
        &["t", "y", "nu", "ux", "uy", "theta"],
        &[
            &t,
            &y,
            &res.fields[0],
            &res.fields[1],
            &res.fields[2],
            &res.fields[3],
        ],
    )?;
    let cols: Vec<&[f64]> = series.iter().map(|v| v.as_slice()).collect();
    write_commented(
        &out.file("series.csv")?,
        comments,
        &["t", "mass", "momentum_x", "momentum_y", "energy", "evals"],
        &cols,
    )
}

/// The (t, y) columns of the long table (one row per output time and cell, cells within times),
/// the layout of relax.csv and of the DEM's profiles.csv.
fn long_columns(res: &Outcome) -> (Vec<f64>, Vec<f64>) {
    let n = res.y.len();
    let rows = res.t.len() * n;
    let (mut t, mut y) = (Vec::with_capacity(rows), Vec::with_capacity(rows));
    for &ti in &res.t {
        t.extend(std::iter::repeat_n(ti, n));
        y.extend_from_slice(&res.y);
    }
    (t, y)
}

/// The PDE's space-time maps, and with a DEM run the DEM's beside them (same colour range).
fn write_maps(
    out: &OutputDir,
    res: &Outcome,
    label: &str,
    dem: Option<&[initial::DemInterval]>,
    t_dem: f64,
    summary: &mut String,
) -> Result<()> {
    let (t, y) = long_columns(res);
    // Field indices as in Outcome::fields and DemInterval::fields: (nu, u_x, u_y, theta).
    for (f, name, z, diverging) in [
        (0, "nu", "area fraction nu", false),
        (3, "theta", "granular temperature theta", false),
        (1, "ux", "shear velocity u_x", true),
        (2, "uy", "normal velocity u_y", true),
    ] {
        let mut g = spacetime::grid(&t, &y, &res.fields[f])?;
        for ti in g.t.iter_mut() {
            *ti += t_dem; // the DEM's clock, as on its maps
        }
        let g = g.coarsen(600);
        let range = dem.map(|d| compare::joint_range(&g, d, f));
        spacetime::write_svg_scaled(
            &out.file(&format!("spacetime-{name}.svg"))?,
            &g,
            &format!("relaxation PDE: {name} ({label})"),
            z,
            diverging,
            range,
        )?;
        if let (Some(d), Some(range)) = (dem, range) {
            compare::dem_map(out, d, f, name, z, diverging, range)?;
        }
    }
    if let Some(d) = dem {
        compare::summary(out, res, d, t_dem, summary)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests;
