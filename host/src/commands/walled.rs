//! `granshear walled`: the steady shear cell predicted by the kinetic theory closed by
//! Johnson-Jackson walls (kernel `theory::walled`), from a DEM run's own parameters, against
//! that run's steady state with error bars; with the thesis's phi, Phi and, with --fit-walls,
//! the phi, Phi that fit the DEM best.

use crate::cli::coefficients::{CoefficientsArg, RadialArg};
use crate::commands::ladder::stats::Estimate;
use crate::output::dir::OutputDir;
use crate::output::lines::{plot_svg, Plot, Series, Style};
use crate::output::table::{read_columns, write_commented};
use crate::plot::stress::RHO_P;
use anyhow::{bail, Context, Result};
use clap::Args;
use granshear_kernel::dem::Boundary;
use granshear_kernel::theory::coeffs::{e_eff, CoefficientSet, Coefficients, Radial};
use granshear_kernel::theory::walled::{WalledCouette, WalledSolution};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Options of `granshear walled`.
#[derive(Debug, Args)]
pub struct WalledArgs {
    /// The DEM run: its scene.toml gives every parameter, its profiles.csv and stress.csv the
    /// steady state to compare with.
    #[arg(long, value_name = "RUN_DIR")]
    pub run: PathBuf,
    /// Start of the steady window [default: the second half of the run].
    #[arg(long)]
    pub t_min: Option<f64>,
    /// Block length for the DEM's error bars (time units; blocks are averaged first).
    #[arg(long, default_value_t = 100.0)]
    pub block: f64,
    /// Transport coefficients.
    #[arg(long, value_enum, default_value_t = CoefficientsArg::Corrected)]
    pub coefficients: CoefficientsArg,
    /// Radial distribution at contact: Henderson's (5.13) or Torquato's, which diverges at
    /// random close packing (0.82).
    #[arg(long, value_enum, default_value_t = RadialArg::Henderson)]
    pub radial: RadialArg,
    /// Specularity phi (8.4).
    #[arg(long, default_value_t = 0.20)]
    pub phi: f64,
    /// Wall dissipation Phi (8.7).
    #[arg(long = "Phi", default_value_t = 0.24)]
    pub big_phi: f64,
    /// Also fit phi and Phi to the DEM's profiles (least squares in nu, theta, u_x).
    #[arg(long)]
    pub fit_walls: bool,
    /// Output folder.
    #[arg(long, default_value = "out/walled")]
    pub out: PathBuf,
    /// Overwrite results of an earlier run in --out.
    #[arg(long)]
    pub force: bool,
}

/// The DEM's steady window: per slab mean and standard error of nu, theta, u_x (profiles) and
/// P_yy, P_xy (stress, theory units).
struct Dem {
    y: Vec<f64>,
    mean: [Vec<f64>; 5],
    se: [Vec<f64>; 5],
    blocks: usize,
    window: (f64, f64),
}

/// Mean and standard error over blocks of a (t, slab) table: `cols` are long columns.
fn block_stats(
    t: &[f64],
    cols: &[&[f64]],
    slabs: usize,
    t_min: f64,
    block: f64,
) -> (Vec<Vec<f64>>, Vec<Vec<f64>>, usize) {
    // Block sums per slab, keyed by block index.
    let mut sums: Vec<Vec<Vec<f64>>> = Vec::new();
    let mut counts: Vec<usize> = Vec::new();
    for (row, &ti) in t.iter().enumerate() {
        if ti < t_min {
            continue;
        }
        let b = ((ti - t_min) / block).floor() as usize;
        while sums.len() <= b {
            sums.push(vec![vec![0.0; slabs]; cols.len()]);
            counts.push(0);
        }
        let k = row % slabs;
        for (c, col) in cols.iter().enumerate() {
            sums[b][c][k] += col[row];
        }
        if k == 0 {
            counts[b] += 1;
        }
    }
    let full: Vec<usize> = (0..sums.len()).filter(|&b| counts[b] > 0).collect();
    let nb = full.len();
    let mut mean = vec![vec![0.0; slabs]; cols.len()];
    let mut se = vec![vec![f64::NAN; slabs]; cols.len()];
    for c in 0..cols.len() {
        for k in 0..slabs {
            let vals: Vec<f64> = full
                .iter()
                .map(|&b| sums[b][c][k] / counts[b] as f64)
                .collect();
            let est = Estimate::of(&vals);
            (mean[c][k], se[c][k]) = (est.mean, est.se);
        }
    }
    (mean, se, nb)
}

fn read_dem(run: &Path, t_min: Option<f64>, block: f64) -> Result<Dem> {
    let prof = read_columns(&run.join("profiles.csv"), &["t", "y", "nu", "theta", "ux"])?;
    let st = read_columns(&run.join("stress.csv"), &["t", "y", "pyy", "pxy"])?;
    let t = prof.get("t");
    let slabs = t.iter().take_while(|&&x| x == t[0]).count();
    let t_end = t.last().copied().unwrap_or(0.0);
    let t_min = t_min.unwrap_or(0.5 * (t[0] + t_end));
    if t_min >= t_end {
        bail!("--t-min {t_min} is not before the run's last output time {t_end}");
    }
    let (pm, ps, nb) = block_stats(
        t,
        &[prof.get("nu"), prof.get("theta"), prof.get("ux")],
        slabs,
        t_min,
        block,
    );
    let pyy: Vec<f64> = st.get("pyy").iter().map(|v| v / RHO_P).collect();
    let pxy: Vec<f64> = st.get("pxy").iter().map(|v| v / RHO_P).collect();
    let st_slabs = st
        .get("t")
        .iter()
        .take_while(|&&x| x == st.get("t")[0])
        .count();
    if st_slabs != slabs {
        bail!(
            "{}: {st_slabs} stress slabs but {slabs} profile slabs",
            run.display()
        );
    }
    let (sm, ss, _) = block_stats(st.get("t"), &[&pyy, &pxy], slabs, t_min, block);
    if nb < 2 {
        bail!("the steady window t >= {t_min} holds {nb} block(s) of {block}: need at least 2");
    }
    // (nu, theta, u_x) from the profiles, then (P_yy, P_xy) from the stress.
    let five = |p: &[Vec<f64>], s: &[Vec<f64>]| -> [Vec<f64>; 5] {
        [0, 1, 2, 3, 4].map(|i| {
            if i < 3 {
                p[i].clone()
            } else {
                s[i - 3].clone()
            }
        })
    };
    Ok(Dem {
        y: prof.get("y")[..slabs].to_vec(),
        mean: five(&pm, &sm),
        se: five(&ps, &ss),
        blocks: nb,
        window: (t_min, t_end),
    })
}

/// Channel-average of a per-slab mean and its standard error (slabs' errors combined as
/// independent: an estimate).
fn average(mean: &[f64], se: &[f64], keep: impl Fn(usize) -> bool) -> (f64, f64) {
    let idx: Vec<usize> = (0..mean.len()).filter(|&k| keep(k)).collect();
    let n = idx.len().max(1) as f64;
    let m = idx.iter().map(|&k| mean[k]).sum::<f64>() / n;
    let s = idx.iter().map(|&k| se[k] * se[k]).sum::<f64>().sqrt() / n;
    (m, s)
}

/// The walled channel of the run with the walls (phi, Phi).
fn channel(c: Coefficients<f64>, height: f64, walls: (f64, f64)) -> WalledCouette<f64> {
    WalledCouette {
        coeffs: c,
        height,
        wall_speed: 1.0,
        phi: walls.0,
        big_phi: walls.1,
    }
}

/// The first solution any of `guesses` (nu0, p, tau) reaches.
fn solve(w: &WalledCouette<f64>, nu_bar: f64, guesses: &[[f64; 3]]) -> Option<WalledSolution<f64>> {
    guesses.iter().find_map(|g| w.solve(nu_bar, *g).ok())
}

/// The solution's (nu, theta, u_x) at the DEM's slabs.
fn profiles(w: &WalledCouette<f64>, s: &WalledSolution<f64>, y: &[f64]) -> Option<[Vec<f64>; 3]> {
    let n = y.len();
    let (mut nu, mut th, mut ux) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    w.fill(s, y, &mut nu, &mut th, &mut ux).ok()?;
    Some([nu, th, ux])
}

/// Relative misfit of profiles to the DEM's nu, theta, u_x: the sum over the three fields of
/// sum (theory - DEM)^2 / sum DEM^2.
fn misfit(model: &[Vec<f64>; 3], dem: &Dem) -> f64 {
    let rel = |m: &[f64], d: &[f64]| {
        let num: f64 = m.iter().zip(d).map(|(a, b)| (a - b) * (a - b)).sum();
        num / d.iter().map(|b| b * b).sum::<f64>().max(1e-300)
    };
    (0..3).map(|f| rel(&model[f], &dem.mean[f])).sum()
}

/// Runs `granshear walled`.
pub fn run(a: &WalledArgs) -> Result<()> {
    if !(a.block.is_finite() && a.block > 0.0) {
        bail!("--block must be positive (got {})", a.block);
    }
    let scene = crate::scene::load(&a.run.join("scene.toml"))
        .with_context(|| format!("reading the scene of {}", a.run.display()))?;
    let Boundary::Walls(_) = scene.scene.boundary else {
        bail!(
            "{}: the run has no walls (Lees-Edwards): nothing to predict",
            a.run.display()
        );
    };
    let e_pair = scene
        .pair_contact()
        .context("the run's contact law has no finite restitution")?
        .e;
    let (e, e_text) = match scene.model {
        crate::scene::ModelKind::Frictional => {
            let mu = scene.scene.contact.mu;
            (
                e_eff(e_pair, mu),
                format!(
                    "e_eff = {:.4} from e = {e_pair:.4}, mu = {mu}",
                    e_eff(e_pair, mu)
                ),
            )
        }
        crate::scene::ModelKind::Smooth => (e_pair, format!("bare e = {e_pair:.4} (no rotation)")),
    };
    let set = CoefficientSet::from(a.coefficients);
    let radial = Radial::from(a.radial);
    let c = Coefficients::new(e, set)
        .map_err(|err| anyhow::anyhow!("{e_text}: {err}"))?
        .with_radial(radial);
    let (height, nu_bar) = (scene.scene.height, scene.area_fraction());
    let dem = read_dem(&a.run, a.t_min, a.block)?;
    let out = OutputDir::create(&a.out, a.force)?;
    out.claim(&["walled.csv", "summary.txt", "nu.svg", "theta.svg", "ux.svg"])?;
    let n = dem.y.len();
    let bulk = |k: usize| dem.y[k].abs() < 0.5 * height - 5.0;
    let (p_dem, p_se) = average(&dem.mean[3], &dem.se[3], bulk);
    let (tau_dem, tau_se) = average(&dem.mean[4], &dem.se[4], bulk);
    let nu_max = dem.mean[0].iter().fold(0.0f64, |m, v| m.max(*v));
    // Centres well inside the radial distribution's packing limit (shots that start next to a
    // pole crawl).
    let nu_top = 0.95 * c.max_density();
    let mut guesses = vec![[nu_max.min(nu_top), p_dem.max(1e-6), tau_dem.min(-1e-7)]];
    for nu0 in [0.05, 0.08, 0.1, 0.2, 0.4, 0.6, 0.8]
        .into_iter()
        .filter(|v| *v < nu_top)
    {
        for p in [1e-4, 3e-4, 1e-3, 1e-2] {
            for ratio in [0.1, 0.3, 0.6] {
                guesses.push([nu0, p, -ratio * p]);
            }
        }
    }
    let mut cases: Vec<(String, (f64, f64), WalledSolution<f64>)> = Vec::new();
    let thesis = (a.phi, a.big_phi);
    // Every distinct solution any guess reaches (the problem can have several branches).
    let mut branches: Vec<WalledSolution<f64>> = Vec::new();
    let thesis_walls = channel(c, height, thesis);
    for g in &guesses {
        if let Some(s) = solve(&thesis_walls, nu_bar, std::slice::from_ref(g)) {
            if branches
                .iter()
                .all(|b| (b.nu0 - s.nu0).abs() > 1e-4 * (1.0 + b.nu0))
            {
                branches.push(s);
            }
        }
    }
    branches.sort_by(|a, b| a.nu0.total_cmp(&b.nu0));
    if branches.is_empty() {
        println!(
            "no steady solution with phi = {}, Phi = {}",
            thesis.0, thesis.1
        );
    }
    for (k, s) in branches.into_iter().enumerate() {
        cases.push((
            format!("phi = {}, Phi = {} (branch {})", thesis.0, thesis.1, k + 1),
            thesis,
            s,
        ));
    }
    if a.fit_walls {
        // Scan log phi, log Phi on a 13 x 13 grid in [0.01, 1], then refine around the best.
        let grid =
            |k: usize, lo: f64, hi: f64, m: usize| lo * (hi / lo).powf(k as f64 / (m - 1) as f64);
        let mut best: Option<(f64, (f64, f64), WalledSolution<f64>)> = None;
        let consider =
            |w: (f64, f64), best: &mut Option<(f64, (f64, f64), WalledSolution<f64>)>| {
                let seed: Vec<[f64; 3]> = best
                    .iter()
                    .map(|b| [b.2.nu0, b.2.p, b.2.tau])
                    .chain(guesses.iter().copied())
                    .collect();
                let wc = channel(c, height, w);
                if let Some(s) = solve(&wc, nu_bar, &seed) {
                    let m = profiles(&wc, &s, &dem.y).map_or(f64::INFINITY, |v| misfit(&v, &dem));
                    if best.as_ref().is_none_or(|b| m < b.0) {
                        *best = Some((m, w, s));
                    }
                }
            };
        for i in 0..13 {
            for j in 0..13 {
                consider((grid(i, 0.01, 1.0, 13), grid(j, 0.01, 1.0, 13)), &mut best);
            }
        }
        for _ in 0..3 {
            if let Some((_, (p0, q0), _)) = best {
                for i in 0..7 {
                    for j in 0..7 {
                        consider(
                            (
                                grid(i, p0 / 1.5, p0 * 1.5, 7),
                                grid(j, q0 / 1.5, q0 * 1.5, 7),
                            ),
                            &mut best,
                        );
                    }
                }
            }
        }
        match best {
            Some((_, w, s)) => {
                cases.push((format!("fitted phi = {:.4}, Phi = {:.4}", w.0, w.1), w, s))
            }
            None => println!("no (phi, Phi) in [0.01, 1]^2 gave a steady solution"),
        }
    }
    let mut summary = String::new();
    let _ = writeln!(
        summary,
        "granshear walled: {set} coefficients, g {}, {e_text}; height {height}, nu_bar {nu_bar:.4} (from {})\n\
         DEM steady window t in [{:.1}, {:.1}], {} blocks of {}; theory units (DEM stress / (4/pi))\n\
         DEM bulk (|y| < Delta/2 - 5): p = {p_dem:.4e} +- {p_se:.1e}, tau = {tau_dem:.4e} +- {tau_se:.1e}; \
         outermost slabs: u_x = {:.4} / {:.4}, theta = {:.4e} / {:.4e}",
        radial.name(),
        a.run.display(),
        dem.window.0,
        dem.window.1,
        dem.blocks,
        a.block,
        dem.mean[2][0],
        dem.mean[2][n - 1],
        dem.mean[1][0],
        dem.mean[1][n - 1],
    );
    let mut header = vec!["y".to_string()];
    let mut cols: Vec<Vec<f64>> = vec![dem.y.clone()];
    for (f, name) in ["nu", "theta", "ux", "pyy", "pxy"].iter().enumerate() {
        header.push(format!("dem_{name}"));
        header.push(format!("dem_{name}_se"));
        cols.push(dem.mean[f].clone());
        cols.push(dem.se[f].clone());
    }
    let mut model_cols: Vec<(String, [Vec<f64>; 3])> = Vec::new();
    for (k, (name, w, s)) in cases.iter().enumerate() {
        let model = profiles(&channel(c, height, *w), s, &dem.y)
            .with_context(|| format!("{name}: the solution cannot be drawn on the DEM's slabs"))?;
        let [nw, tw, uw, _] = s.wall;
        let _ = writeln!(
            summary,
            "theory, {name}: p = {:.4e} ({:+.1}% of the DEM's), tau = {:.4e} ({:+.1}%), nu(0) = {:.4}, \
             wall: nu = {nw:.4}, theta = {tw:.4e}, u_x = {uw:.4} (slip {:.4}); profile misfit {:.3e}",
            s.p,
            100.0 * (s.p / p_dem - 1.0),
            s.tau,
            100.0 * (s.tau / tau_dem - 1.0),
            s.nu0,
            uw - 1.0,
            misfit(&model, &dem)
        );
        for (f, v) in ["nu", "theta", "ux"].iter().zip(&model) {
            header.push(format!("theory{k}_{f}"));
            cols.push(v.clone());
        }
        model_cols.push((name.clone(), model));
    }
    let hdr: Vec<&str> = header.iter().map(String::as_str).collect();
    let refs: Vec<&[f64]> = cols.iter().map(|v| v.as_slice()).collect();
    let comments: Vec<String> = summary.lines().map(str::to_string).collect();
    write_commented(&out.file("walled.csv")?, &comments, &hdr, &refs)?;
    for (f, (file, label, log)) in [
        ("nu.svg", "area fraction nu", false),
        ("theta.svg", "granular temperature theta", true),
        ("ux.svg", "shear velocity u_x", false),
    ]
    .into_iter()
    .enumerate()
    {
        let mut series = vec![Series {
            label: "DEM (steady window)",
            x: &dem.y,
            y: &dem.mean[f],
            style: Style::Points,
        }];
        for (name, v) in &model_cols {
            series.push(Series {
                label: name,
                x: &dem.y,
                y: &v[f],
                style: Style::Line,
            });
        }
        plot_svg(
            &out.file(file)?,
            &Plot {
                title: &format!("shear cell: DEM against the walled theory ({set})"),
                x_label: "y",
                y_label: label,
                log_y: log,
            },
            &series,
        )?;
    }
    std::fs::write(out.file("summary.txt")?, &summary)
        .with_context(|| format!("writing summary.txt in {}", out.path().display()))?;
    print!("{summary}");
    println!("wrote {}", out.path().display());
    Ok(())
}
