//! `granshear steady`: the steady Couette solution of thesis ch. 6, optionally fitted to a DEM run.
//!
//! Writes `steady.csv` (`y,nu,theta,ux`) and plots of nu, theta, u_x into `--out`; with
//! `--fit RUN_DIR`, reads `RUN_DIR/profiles.csv`, averages its steady window, fits (p, tau) and
//! plots DEM (points) against the solution (lines), as the thesis's figs. 6.1-6.6 and 6.11-6.16.
//! `--existence-map` tabulates the largest eps = (tau/p)^2 with a solution against e for
//! nu_bar = 0.12 and 0.24; `--bench` times the solver.

use crate::cli::coefficients::CoefficientsArg;
use crate::output::dir::OutputDir;
use crate::output::lines::{plot_svg, Plot, Series, Style};
use crate::output::table::{read_columns, write_columns, write_commented};
use crate::plot::stress::RHO_P;
use anyhow::{bail, Context, Result};
use clap::Args;
use granshear_kernel::theory::coeffs::{e_eff, CoefficientSet, Coefficients};
use granshear_kernel::theory::fit::{fit, FitOptions, FitScratch, Measured};
use granshear_kernel::theory::steady::{existence_band, Couette, Method, SteadySolution};
use granshear_kernel::theory::uniform::critical_eps;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Options of `granshear steady`.
#[derive(Debug, Args)]
pub struct SteadyArgs {
    /// Transport coefficients: the thesis as printed, or derived from the collision integrals.
    #[arg(long, value_enum, default_value_t = CoefficientsArg::Corrected)]
    pub coefficients: CoefficientsArg,
    /// Mean area fraction nu_bar of the channel (6.21) [default: 0.12; with --fit: the DEM mean].
    #[arg(long)]
    pub nu_bar: Option<f64>,
    /// Restitution used by the theory (bare e without rotation, or an e_eff you computed).
    #[arg(long, conflicts_with_all = ["e_bare", "mu_friction"])]
    pub e: Option<f64>,
    /// Bare normal restitution; with --mu-friction the theory uses e_eff = e - mu + 2(1+e)mu^2
    /// (5.35). Default (no --e): 0.85, the thesis's value.
    #[arg(long)]
    pub e_bare: Option<f64>,
    /// Coulomb friction mu for e_eff (5.35). Default (no --e): 0.2, giving e_eff = 0.798.
    #[arg(long)]
    pub mu_friction: Option<f64>,
    /// Normal stress P_yy = p [default: 0.10, the thesis's fit].
    #[arg(long, conflicts_with = "fit")]
    pub p: Option<f64>,
    /// Shear stress P_xy = tau (negative when the upper wall moves in +x) [default: -0.0017].
    #[arg(long, allow_hyphen_values = true, conflicts_with = "fit")]
    pub tau: Option<f64>,
    /// Fit p and tau to the steady window of RUN_DIR/profiles.csv
    /// (header t,y,nu,ux,uy,theta,omega,theta_rot).
    #[arg(long, value_name = "RUN_DIR")]
    pub fit: Option<PathBuf>,
    /// Start of the steady window for --fit [default: the last half of the output times].
    #[arg(long, requires = "fit")]
    pub t_min: Option<f64>,
    /// With --fit, also fit e within [0.3, 0.99].
    #[arg(long, requires = "fit")]
    pub fit_e: bool,
    /// Channel height Delta (walls at +-Delta/2).
    #[arg(long, default_value_t = 180.0)]
    pub height: f64,
    /// Points of the output grid from -Delta/2 to Delta/2 (2 to 100000).
    #[arg(long, default_value_t = 181, value_parser = crate::cli::limits::count::<usize>(2, 100_000, "rows of steady.csv"))]
    pub points: usize,
    /// Solver: quadrature (6.20) or shooting on (6.16).
    #[arg(long, value_enum, default_value_t = SolverArg::Quadrature)]
    pub method: SolverArg,
    /// Output folder.
    #[arg(long, default_value = "out/steady")]
    pub out: PathBuf,
    /// Overwrite existing results in --out.
    #[arg(long)]
    pub force: bool,
    /// Also map the existence boundary eps_max(e) for nu_bar = 0.12 and 0.24
    /// (existence.csv, existence.svg).
    #[arg(long)]
    pub existence_map: bool,
    /// Time the steady solve (181 points) and the existence map; print, write nothing else.
    #[arg(long)]
    pub bench: bool,
}

/// The solver choice on the command line.
#[derive(Debug, Clone, Copy, clap::ValueEnum)]
pub enum SolverArg {
    /// Quadrature of (6.17)-(6.20).
    Quadrature,
    /// Shooting with Dormand-Prince on (6.16).
    Shooting,
}

impl From<SolverArg> for Method {
    fn from(s: SolverArg) -> Self {
        match s {
            SolverArg::Quadrature => Method::Quadrature,
            SolverArg::Shooting => Method::Shooting,
        }
    }
}

/// The DEM profile averaged over the steady window.
struct DemProfile {
    y: Vec<f64>,
    nu: Vec<f64>,
    theta: Vec<f64>,
    ux: Vec<f64>,
    times: usize,
    t_from: f64,
    t_to: f64,
}

fn restitution(a: &SteadyArgs) -> Result<(f64, String)> {
    if let Some(e) = a.e {
        return Ok((e, format!("e = {e}")));
    }
    let eb = a.e_bare.unwrap_or(0.85);
    let mu = a.mu_friction.unwrap_or(0.2);
    let e = e_eff(eb, mu);
    Ok((e, format!("e_eff = {e:.6} from e = {eb}, mu = {mu} (5.35)")))
}

/// Reads RUN_DIR/profiles.csv and averages each slab over the steady window.
fn read_dem(run: &Path, t_min: Option<f64>) -> Result<DemProfile> {
    let path = run.join("profiles.csv");
    let c = read_columns(&path, &["t", "y", "nu", "ux", "theta"])
        .with_context(|| format!("reading the DEM profiles of run {}", run.display()))?;
    let (t, y) = (c.get("t"), c.get("y"));
    if c.rows() == 0 {
        bail!("{}: no data rows", path.display());
    }
    let mut times: Vec<f64> = t.to_vec();
    times.sort_by(f64::total_cmp);
    times.dedup();
    let t_from = match t_min {
        Some(tm) => tm,
        None => times[times.len() / 2],
    };
    let t_to = times[times.len() - 1];
    let used = times.iter().filter(|&&x| x >= t_from).count();
    if used == 0 {
        bail!(
            "{}: no output time at or after --t-min {t_from} (last time is {t_to})",
            path.display()
        );
    }
    // Slabs keyed by y rounded to 1e-9 (the same slab centre at every time).
    let mut acc: BTreeMap<i64, [f64; 5]> = BTreeMap::new();
    for k in 0..t.len() {
        if t[k] < t_from {
            continue;
        }
        let key = (y[k] * 1e9).round() as i64;
        let e = acc.entry(key).or_insert([0.0; 5]);
        e[0] += y[k];
        e[1] += c.get("nu")[k];
        e[2] += c.get("theta")[k];
        e[3] += c.get("ux")[k];
        e[4] += 1.0;
    }
    let mut d = DemProfile {
        y: vec![],
        nu: vec![],
        theta: vec![],
        ux: vec![],
        times: used,
        t_from,
        t_to,
    };
    for v in acc.values() {
        d.y.push(v[0] / v[4]);
        d.nu.push(v[1] / v[4]);
        d.theta.push(v[2] / v[4]);
        d.ux.push(v[3] / v[4]);
    }
    if d.y.len() < 3 {
        bail!(
            "{}: fewer than 3 slabs in the steady window",
            path.display()
        );
    }
    Ok(d)
}

fn grid(height: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|k| -height / 2.0 + height * k as f64 / (n - 1) as f64)
        .collect()
}

#[allow(clippy::type_complexity)]
fn solve_on_grid(
    prob: &Couette<f64>,
    nu_bar: f64,
    method: Method,
    y: &[f64],
) -> Result<(SteadySolution<f64>, Vec<f64>, Vec<f64>, Vec<f64>)> {
    // (solution, nu, theta, u_x on the grid)
    let sol = prob
        .solve(nu_bar, method, 1e-12)
        .map_err(|e| anyhow::anyhow!("{e}"))
        .with_context(|| {
            format!(
                "steady solution for e = {}, p = {}, tau = {}, nu_bar = {nu_bar}, height = {}",
                prob.coefficients().e(),
                prob.p(),
                prob.tau(),
                2.0 * prob.half_height()
            )
        })?;
    let n = y.len();
    let (mut nu, mut th, mut ux) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    prob.fill(&sol, y, &mut nu, &mut th, &mut ux)
        .map_err(|e| anyhow::anyhow!("filling the output grid: {e}"))?;
    Ok((sol, nu, th, ux))
}

/// Runs `granshear steady`.
pub fn run(a: &SteadyArgs) -> Result<()> {
    if !(a.height.is_finite() && a.height > 0.0) {
        bail!("--height must be positive (got {})", a.height);
    }
    if a.points < 3 {
        bail!("--points must be at least 3 (got {})", a.points);
    }
    let (e, e_text) = restitution(a)?;
    let set = CoefficientSet::from(a.coefficients);
    let coeffs = Coefficients::new(e, set).map_err(|err| anyhow::anyhow!("{e_text}: {err}"))?;
    if a.bench {
        return bench(coeffs, a);
    }
    let method: Method = a.method.into();
    let mut outputs = vec!["steady.csv", "nu.svg", "theta.svg", "ux.svg"];
    if a.fit.is_some() {
        outputs.extend(["dem_window.csv", "fit.txt"]);
    }
    if a.existence_map {
        outputs.extend(["existence.csv", "existence.svg"]);
    }
    let out = OutputDir::create(&a.out, a.force)?;
    out.claim(&outputs)?;

    let dem = match &a.fit {
        Some(run) => Some(read_dem(run, a.t_min)?),
        None => None,
    };
    let nu_bar = match (&dem, a.nu_bar) {
        (_, Some(v)) => v,
        (Some(d), None) => d.nu.iter().sum::<f64>() / d.nu.len() as f64,
        (None, None) => 0.12,
    };
    println!(
        "theory: {e_text}, {set} coefficients; nu_bar = {nu_bar}; height = {}",
        a.height
    );

    let (p, tau, e_used, fit_note) = match &dem {
        None => (a.p.unwrap_or(0.10), a.tau.unwrap_or(-0.0017), e, None),
        Some(d) => {
            let half = a.height / 2.0;
            if let Some(bad) = d.y.iter().find(|y| y.abs() > half) {
                bail!(
                    "{}: slab at y = {bad} lies outside the channel [-{half}, {half}] of \
                     --height {}; pass the run's channel height",
                    a.fit
                        .as_deref()
                        .unwrap_or(Path::new(""))
                        .join("profiles.csv")
                        .display(),
                    a.height
                );
            }
            let m = Measured {
                y: &d.y,
                nu: &d.nu,
                theta: &d.theta,
                ux: &d.ux,
            };
            let n = d.y.len();
            let (mut s1, mut s2, mut s3) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
            let mut scratch = FitScratch {
                nu: &mut s1,
                theta: &mut s2,
                ux: &mut s3,
            };
            let mut opts = FitOptions::new(nu_bar, a.height);
            opts.set = set;
            if a.fit_e {
                opts.e_range = Some((0.3, 0.99));
            }
            let t0 = Instant::now();
            let f = fit(e, &m, &opts, &mut scratch)
                .map_err(|err| anyhow::anyhow!("{err}"))
                .with_context(|| {
                    format!(
                        "fitting (p, tau) to {}",
                        a.fit.as_deref().unwrap_or(Path::new("")).display()
                    )
                })?;
            let note = format!(
                "fit ({set} coefficients) to {} slabs averaged over {} output times t in [{}, {}]\n\
                 p = {:.6e}\ntau = {:.6e}\ne = {:.6}\neps = (tau/p)^2 = {:.6e}\n\
                 residual (RMS relative misfit per field) = {:.4e}\n\
                 RMS misfit: nu {:.4e}, theta {:.4e}, ux {:.4e}\nsteady solves: {} ({:.2?})\n",
                n,
                d.times,
                d.t_from,
                d.t_to,
                f.p,
                f.tau,
                f.e,
                f.eps,
                f.residual,
                f.rms[0],
                f.rms[1],
                f.rms[2],
                f.solves,
                t0.elapsed()
            );
            let run = a.fit.as_deref().unwrap_or(Path::new(""));
            let note = match crate::plot::stress::bulk_stress(run, d.t_from, a.height)? {
                Some([pyy, pxy]) => {
                    let (p_dem, tau_dem) = (pyy / RHO_P, pxy / RHO_P);
                    format!(
                        "{note}DEM stress over the same window (stress.csv, bulk slabs, theory units = DEM / (4/pi)): \
                         p = {p_dem:.6e}, tau = {tau_dem:.6e}, (tau/p)^2 = {:.6e}; fit / DEM: p {:.3}, tau {:.3}\n",
                        (tau_dem / p_dem).powi(2),
                        f.p / p_dem,
                        f.tau / tau_dem
                    )
                }
                None => note,
            };
            print!("{note}");
            (f.p, f.tau, f.e, Some(note))
        }
    };
    let coeffs = Coefficients::new(e_used, set).map_err(|err| anyhow::anyhow!("{err}"))?;
    let prob = Couette::new(coeffs, p, tau, a.height).map_err(|err| anyhow::anyhow!("{err}"))?;
    let y = grid(a.height, a.points);
    let t0 = Instant::now();
    let (sol, nu, th, ux) = match solve_on_grid(&prob, nu_bar, method, &y) {
        Ok(s) => s,
        // The map does not need this one solution: report why there is none and draw the map.
        Err(err) if a.existence_map && dem.is_none() => {
            println!("{err:#}; writing the existence map only");
            existence_map(&out, a.height, set)?;
            println!("wrote {}", out.path().display());
            return Ok(());
        }
        Err(err) => return Err(err),
    };
    let dt = t0.elapsed();
    let (th_lo, th_hi) = th
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| {
            (l.min(*v), h.max(*v))
        });
    println!(
        "p = {p}, tau = {tau}, eps = (tau/p)^2 = {:.4e} (eps_c(nu0) = {:.4e})",
        prob.eps(),
        critical_eps(&coeffs, sol.profile.nu0)
    );
    println!(
        "nu(0) = {:.6}, nu(walls) = {:.6}, theta in [{:.4e}, {:.4e}], u_x(walls) = -+{:.6}",
        sol.profile.nu0, sol.profile.nu_wall, th_lo, th_hi, sol.profile.u_wall
    );
    println!(
        "{:?}: mean - nu_bar = {:.2e} after {} centre values, {} evaluations, {:.2?}",
        sol.method, sol.mean_residual, sol.iterations, sol.evaluations, dt
    );

    let path = out.file("steady.csv")?;
    let comments = [
        format!("granshear steady: {set} coefficients, e = {e_used}, p = {p:e}, tau = {tau:e}"),
        format!(
            "nu_bar = {nu_bar}, height = {}, method {:?}",
            a.height, sol.method
        ),
    ];
    write_commented(
        &path,
        &comments,
        &["y", "nu", "theta", "ux"],
        &[&y, &nu, &th, &ux],
    )?;
    if let (Some(d), Some(note)) = (&dem, &fit_note) {
        write_columns(
            &out.file("dem_window.csv")?,
            &["y", "nu", "theta", "ux"],
            &[&d.y, &d.nu, &d.theta, &d.ux],
        )?;
        std::fs::write(out.file("fit.txt")?, note)
            .with_context(|| format!("cannot write fit.txt in {}", out.path().display()))?;
    }
    let label = format!(
        "theory ({set}, {e_text_short}, p = {p:.3e}, tau = {tau:.3e})",
        e_text_short = format_args!("e = {e_used:.3}")
    );
    for (name, ylab, model, data, log) in [
        (
            "nu.svg",
            "area fraction nu",
            &nu,
            dem.as_ref().map(|d| &d.nu),
            false,
        ),
        (
            "theta.svg",
            "granular temperature theta",
            &th,
            dem.as_ref().map(|d| &d.theta),
            true,
        ),
        (
            "ux.svg",
            "shear velocity u_x",
            &ux,
            dem.as_ref().map(|d| &d.ux),
            false,
        ),
    ] {
        let mut series = vec![Series {
            label: &label,
            x: &y,
            y: model,
            style: Style::Line,
        }];
        if let (Some(d), Some(v)) = (&dem, data) {
            series.push(Series {
                label: "DEM (steady window)",
                x: &d.y,
                y: v,
                style: Style::Points,
            });
        }
        plot_svg(
            &out.file(name)?,
            &Plot {
                title: &format!("steady Couette flow, nu_bar = {nu_bar:.4} ({set} coefficients)"),
                x_label: "y",
                y_label: ylab,
                log_y: log,
            },
            &series,
        )?;
    }
    if a.existence_map {
        existence_map(&out, a.height, set)?;
    }
    println!("wrote {}", out.path().display());
    Ok(())
}

mod existence;
#[cfg(test)]
mod tests;

use existence::{bench, existence_map};
