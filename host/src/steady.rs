//! `granshear steady`: the steady Couette solution of thesis ch. 6, optionally fitted to a DEM run.
//!
//! Writes `steady.csv` (`y,nu,theta,ux`) and plots of nu, theta, u_x into `--out`; with
//! `--fit RUN_DIR`, reads `RUN_DIR/profiles.csv`, averages its steady window, fits (p, tau) and
//! plots DEM (points) against the solution (lines), as the thesis's figs. 6.1-6.6 and 6.11-6.16.
//! `--existence-map` tabulates the largest eps = (tau/p)^2 with a solution against e for
//! nu_bar = 0.12 and 0.24; `--bench` times the solver.

use crate::coefficients::CoefficientsArg;
use crate::output::dir::OutputDir;
use crate::output::lines::{plot_svg, Plot, Series, Style};
use crate::output::table::{read_columns, write_columns, write_commented};
use crate::plot_stress::RHO_P;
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
    /// Points of the output grid from -Delta/2 to Delta/2.
    #[arg(long, default_value_t = 181)]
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
            let note = match crate::plot_stress::bulk_stress(run, d.t_from, a.height)? {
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

/// e values of the existence map.
fn map_es() -> Vec<f64> {
    (0..=49).map(|k| 0.50 + 0.01 * k as f64).collect()
}

/// Existence band [eps_min, eps_max](e) for nu_bar = 0.12 and 0.24, with the dilute eps_c(0)
/// and min_nu eps_c(nu). Columns: min/max for 0.12, min/max for 0.24, eps_c(0), min eps_c;
/// NaN where no scanned eps in [1e-7, 0.5] has a solution.
/// e values, the six columns, steady solves used, whether any band had a gap.
type ExistenceTable = (Vec<f64>, [Vec<f64>; 6], u32, bool);

fn existence_table(height: f64, set: CoefficientSet) -> Result<ExistenceTable> {
    let es = map_es();
    // Log-spaced below 0.01, then every 0.0025 up to 0.5 (the upper edge sits near min eps_c,
    // 0.23 for the corrected set at e = 0.5).
    let scan: Vec<f64> = (0..20)
        .map(|k| 1e-7 * 10f64.powf(5.0 * k as f64 / 20.0))
        .chain((0..=196).map(|k| 0.01 + 0.0025 * k as f64))
        .collect();
    let top = scan[scan.len() - 1];
    let mut cols: [Vec<f64>; 6] = Default::default();
    let mut solves = 0;
    let mut gap = false;
    for &e in &es {
        let c = Coefficients::new(e, set).map_err(|err| anyhow::anyhow!("{err}"))?;
        for (j, nb) in [0.12, 0.24].into_iter().enumerate() {
            let band = existence_band(c, nb, height, &scan, 1e-4)
                .map_err(|err| anyhow::anyhow!("existence map at e = {e}, nu_bar = {nb}: {err}"))?;
            match band {
                Some(b) => {
                    if b.eps_max >= top {
                        bail!(
                            "existence map at e = {e}, nu_bar = {nb}: solutions up to the top of \
                             the eps scan ({top}); the scan must be extended"
                        );
                    }
                    cols[2 * j].push(b.eps_min);
                    cols[2 * j + 1].push(b.eps_max);
                    solves += b.solves;
                    gap |= b.gap;
                }
                None => {
                    cols[2 * j].push(f64::NAN);
                    cols[2 * j + 1].push(f64::NAN);
                    solves += scan.len() as u32;
                }
            }
        }
        cols[4].push(critical_eps(&c, 1e-9));
        let min_c = (1..=90)
            .map(|k| critical_eps(&c, 0.01 * k as f64))
            .fold(f64::INFINITY, f64::min);
        cols[5].push(min_c);
    }
    Ok((es, cols, solves, gap))
}

fn existence_map(out: &OutputDir, height: f64, set: CoefficientSet) -> Result<()> {
    let t0 = Instant::now();
    let (es, cols, solves, gap) = existence_table(height, set)?;
    println!(
        "existence map: {} e values x 2 nu_bar, {solves} steady solves, {:.2?}{}",
        es.len(),
        t0.elapsed(),
        if gap {
            " (some bands have gaps: envelope shown)"
        } else {
            ""
        }
    );
    for k in (0..es.len()).step_by(4) {
        println!(
            "  e = {:.2}: nu_bar 0.12: eps in [{:.3e}, {:.4e}]; nu_bar 0.24: [{:.3e}, {:.4e}]; \
             eps_c(0) = {:.4e}, min eps_c = {:.4e}",
            es[k], cols[0][k], cols[1][k], cols[2][k], cols[3][k], cols[4][k], cols[5][k]
        );
    }
    write_commented(
        &out.file("existence.csv")?,
        &[format!(
            "granshear steady --existence-map: {set} coefficients, height {height}"
        )],
        &[
            "e",
            "eps_min_nu0.12",
            "eps_max_nu0.12",
            "eps_min_nu0.24",
            "eps_max_nu0.24",
            "eps_c_dilute",
            "eps_c_min",
        ],
        &[
            &es, &cols[0], &cols[1], &cols[2], &cols[3], &cols[4], &cols[5],
        ],
    )?;
    let thesis = vec![0.06; es.len()];
    plot_svg(
        &out.file("existence.svg")?,
        &Plot {
            title: &format!(
                "steady solutions exist for eps_min < eps < eps_max (height {height}, {set})"
            ),
            x_label: "restitution e",
            y_label: "eps = (tau/p)^2",
            log_y: true,
        },
        &[
            Series {
                label: "eps_max, nu_bar = 0.12",
                x: &es,
                y: &cols[1],
                style: Style::LinePoints,
            },
            Series {
                label: "eps_min, nu_bar = 0.12",
                x: &es,
                y: &cols[0],
                style: Style::LinePoints,
            },
            Series {
                label: "eps_max, nu_bar = 0.24",
                x: &es,
                y: &cols[3],
                style: Style::LinePoints,
            },
            Series {
                label: "eps_min, nu_bar = 0.24",
                x: &es,
                y: &cols[2],
                style: Style::LinePoints,
            },
            Series {
                label: "min over nu of eps_c(nu)",
                x: &es,
                y: &cols[5],
                style: Style::Line,
            },
            Series {
                label: "thesis: no solution for eps > 0.06",
                x: &es,
                y: &thesis,
                style: Style::Line,
            },
        ],
    )
}

fn bench(coeffs: Coefficients<f64>, a: &SteadyArgs) -> Result<()> {
    let nu_bar = a.nu_bar.unwrap_or(0.12);
    let p = a.p.unwrap_or(0.10);
    let tau = a.tau.unwrap_or(-0.0017);
    let prob = Couette::new(coeffs, p, tau, a.height).map_err(|e| anyhow::anyhow!("{e}"))?;
    let y = grid(a.height, 181);
    for method in [Method::Quadrature, Method::Shooting] {
        let reps = if method == Method::Quadrature {
            2000
        } else {
            50
        };
        // Warm-up, then the timed repetitions (solve with the mean constraint + 181-point fill).
        solve_on_grid(&prob, nu_bar, method, &y)?;
        let t0 = Instant::now();
        let mut sink = 0.0;
        for _ in 0..reps {
            let (sol, nu, _, _) = solve_on_grid(&prob, nu_bar, method, &y)?;
            sink += sol.profile.nu0 + nu[90];
        }
        let per = t0.elapsed() / reps;
        let t1 = Instant::now();
        let mut iters = 0;
        for _ in 0..reps {
            let sol = prob
                .solve(nu_bar, method, 1e-12)
                .map_err(|e| anyhow::anyhow!("{e}"))?;
            iters = sol.iterations;
            sink += sol.profile.nu0;
        }
        let per_solve = t1.elapsed() / reps;
        println!(
            "bench {method:?}: solve with mean constraint {per_solve:.2?} ({iters} centre values); \
             solve + 181-point fill {per:.2?} ({reps} reps; checksum {sink:.3})"
        );
    }
    let t0 = Instant::now();
    let (es, _, solves, _) = existence_table(a.height, coeffs.set())?;
    println!(
        "bench existence map: {} e x 2 nu_bar, {solves} steady solves, {:.2?}",
        es.len(),
        t0.elapsed()
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::Parser;

    #[derive(Parser)]
    struct Wrap {
        #[command(flatten)]
        a: SteadyArgs,
    }

    /// With the corrected set the thesis's fit (p 0.10, tau -0.0017) has no steady solution;
    /// `--existence-map` says why and still writes the map, whose corrected upper edges lie
    /// inside the extended eps scan.
    #[test]
    fn existence_map_is_written_when_the_single_solve_has_no_solution() {
        let out = std::env::temp_dir().join(format!("granshear-steady-map-{}", std::process::id()));
        let w = Wrap::parse_from(["x", "--existence-map", "--out", out.to_str().unwrap()]);
        super::run(&w.a).unwrap();
        assert!(!out.join("steady.csv").exists());
        let c = read_columns(&out.join("existence.csv"), &["e", "eps_max_nu0.12"]).unwrap();
        // The lowest e with a band (the bands narrow toward e = 0.5, where the scan's 0.0025
        // step no longer resolves them): its eps_max lies above the scan's former top 0.2
        // (where the map was cut off), and below the necessary bound max eps_c(nu0) over the
        // admissible centres.
        let row = (0..c.rows())
            .find(|&k| c.get("eps_max_nu0.12")[k].is_finite())
            .expect("some e has a band");
        let (e, top) = (c.get("e")[row], c.get("eps_max_nu0.12")[row]);
        let co = Coefficients::new(e, CoefficientSet::Corrected).unwrap();
        let bound = (12..=90)
            .map(|k| critical_eps(&co, 0.01 * k as f64))
            .fold(0.0, f64::max);
        assert!(e < 0.6 && top > 0.2 && top < bound, "e {e}: {top} {bound}");
        std::fs::remove_dir_all(&out).unwrap();
    }

    /// A synthetic run: the model's own profile at p = 0.1, tau = -0.0017 on 180 slabs, written
    /// at 4 output times with a time-dependent +-1% wiggle that the window average removes.
    #[test]
    fn fit_reads_a_run_and_recovers_its_stresses() {
        let base =
            std::env::temp_dir().join(format!("granshear-steady-fit-{}", std::process::id()));
        let run = base.join("run");
        std::fs::create_dir_all(&run).unwrap();
        let c = Coefficients::new(0.798, CoefficientSet::Printed).unwrap();
        let prob = Couette::new(c, 0.1, -0.0017, 180.0).unwrap();
        let y: Vec<f64> = (0..180).map(|k| -89.5 + k as f64).collect();
        let (_, nu, th, ux) = solve_on_grid(&prob, 0.12, Method::Quadrature, &y).unwrap();
        let mut s = String::from("t,y,nu,ux,uy,theta,omega,theta_rot\n");
        for (ti, t) in [10.0, 20.0, 30.0, 40.0].iter().enumerate() {
            // Times 30 and 40 form the window (last half); their wiggles cancel.
            let w = if ti % 2 == 0 { 1.01 } else { 0.99 };
            for k in 0..180 {
                s += &format!(
                    "{t},{},{},{},0,{},0,0\n",
                    y[k],
                    nu[k] * w,
                    ux[k] * w,
                    th[k] * w
                );
            }
        }
        std::fs::write(run.join("profiles.csv"), s).unwrap();
        // The DEM's own stresses: rho_p (0.1, -0.0017) in the bulk at times 30 and 40 (the fit
        // window), something else at t = 10 and in the wall layers (left out of the means).
        let mut st = String::from("t,y,pxx,pxy,pyx,pyy,pxx_kin,pxy_kin,pyy_kin\n");
        for t in [10.0, 30.0, 40.0] {
            for &yk in &y {
                let bulk = t > 20.0 && yk.abs() < 85.0;
                let (pyy, pxy) = if bulk {
                    (0.1 * RHO_P, -0.0017 * RHO_P)
                } else {
                    (7.0, 7.0)
                };
                st += &format!("{t},{yk},0,{pxy},0,{pyy},0,0,0\n");
            }
        }
        std::fs::write(run.join("stress.csv"), st).unwrap();
        let out = base.join("out");
        let w = Wrap::parse_from([
            "x",
            "--fit",
            run.to_str().unwrap(),
            "--nu-bar",
            "0.12",
            "--coefficients",
            "printed",
            "--out",
            out.to_str().unwrap(),
        ]);
        super::run(&w.a).unwrap();
        let fit = std::fs::read_to_string(out.join("fit.txt")).unwrap();
        let get = |key: &str| -> f64 {
            let line = fit.lines().find(|l| l.starts_with(key)).unwrap();
            line.split('=').nth(1).unwrap().trim().parse().unwrap()
        };
        // Exact data after averaging: the fit tolerance (1e-3, see the kernel's fit test).
        assert!((get("p ") / 0.1 - 1.0).abs() < 1e-3, "{fit}");
        assert!((get("tau ") / -0.0017 - 1.0).abs() < 1e-3, "{fit}");
        // The DEM stresses of the same window, beside the fit: equal here.
        let dem = fit.lines().find(|l| l.starts_with("DEM stress")).unwrap();
        assert!(
            dem.contains("p = 1.000000e-1") && dem.contains("tau = -1.700000e-3"),
            "{dem}"
        );
        assert!(dem.contains("fit / DEM: p 1.000, tau 1.000"), "{dem}");
        for f in [
            "steady.csv",
            "dem_window.csv",
            "nu.svg",
            "theta.svg",
            "ux.svg",
        ] {
            assert!(out.join(f).exists(), "{f}");
        }
        // A second run into the same folder refuses to overwrite.
        assert!(super::run(&w.a).is_err());
        // A broken file names its line and column.
        std::fs::write(
            run.join("profiles.csv"),
            "t,y,nu,ux,uy,theta,omega,theta_rot\n1,2,x,0,0,1,0,0\n",
        )
        .unwrap();
        let err = format!("{:#}", read_dem(&run, None).err().unwrap());
        assert!(err.contains("line 2") && err.contains("'nu'"), "{err}");
        std::fs::remove_dir_all(&base).unwrap();
    }
}
