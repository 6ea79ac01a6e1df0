//! Rung 4: the shear cell slab by slab. The local constitutive relations of the theory,
//! P_yy = p(nu) theta (the same p in both sets; div u = 0 so the bulk viscosity drops out) and
//! P_xy = -mu(nu) theta^(1/2) a / 2 with a = du_x/dy (mu of each set), are evaluated at the
//! DEM's local nu, theta and a and compared with the DEM's local stress.
//!
//! The run: `--cell RUN_DIR` (any run folder with profiles.csv and stress.csv), or the smooth
//! thesis shear cell (the built-in `scenes/thesis-smooth.toml`: 5000 smooth discs between
//! bumpy walls, the theory then takes the bare e of the contact law) run for `--cell-time` into
//! `OUT/rung4-run`. A frictional run is compared at e_eff (5.35).
//!
//! The measurement: the profile intervals of the run's last half are the time blocks. In each,
//! the slabs are merged in groups of [`GROUP`] (nu and stresses averaged, u_x and theta
//! weighted by nu), a is the central difference of the groups' u_x, and the theory is evaluated
//! group by group; DEM and theory are then averaged over the intervals, the error bars the
//! standard error over them. Groups whose centre is within [`WALL_LAYER`] of a wall are left
//! out (the wall discs' layer is no gas). The column a/omega, the shear rate per collision
//! frequency, measures how far each layer is from the Navier-Stokes regime (a/omega << 1).

use super::dem::collision_frequency;
use super::stats::Estimate;
use super::LadderArgs;
use crate::output::dir::OutputDir;
use crate::output::table::read_columns;
use crate::scene::{self, Length, ModelKind};
use anyhow::{bail, Context, Result};
use granshear_kernel::collision::normal::NormalContact;
use granshear_kernel::theory::coeffs::{e_eff, CoefficientSet};
use std::collections::BTreeMap;
use std::path::PathBuf;

/// Slabs merged into one group.
pub const GROUP: usize = 6;
/// Groups with their centre closer than this to a wall are left out.
pub const WALL_LAYER: f64 = 5.0;

/// The built-in smooth shear cell.
const THESIS_SMOOTH: &str = include_str!("../../../../scenes/thesis-smooth.toml");

/// One group of slabs.
#[derive(Clone, Copy, Debug)]
pub struct CellRow {
    /// Centre of the group.
    pub y: f64,
    /// Local area fraction (mean over the window).
    pub nu: f64,
    /// Local temperature.
    pub theta: f64,
    /// du_x/dy.
    pub a: Estimate,
    /// DEM P_yy (theory units).
    pub pyy: Estimate,
    /// p(nu) theta.
    pub pyy_theory: f64,
    /// DEM P_xy.
    pub pxy: Estimate,
    /// -mu theta^(1/2) a / 2, printed and corrected.
    pub pxy_theory: [f64; 2],
    /// a / omega(nu, theta).
    pub a_over_omega: f64,
}

/// The rung's rows and a paragraph on where they came from.
pub struct CellResult {
    /// The groups.
    pub rows: Vec<CellRow>,
    /// The run, its restitution and the window.
    pub about: String,
}

/// Measures rung 4 (running the shear cell first unless `--cell` names a run).
pub fn measure(args: &LadderArgs, dir: &OutputDir) -> Result<CellResult> {
    let run_dir: PathBuf = match &args.cell {
        Some(d) => d.clone(),
        None => {
            let mut r = scene::from_text(
                "scenes/thesis-smooth.toml (built in)",
                THESIS_SMOOTH,
                "thesis-smooth",
            )?;
            r.length = Length::Time(args.cell_time);
            let out = dir.path().join("rung4-run");
            eprintln!(
                "rung 4: running thesis-smooth for {} time units into {}",
                args.cell_time,
                out.display()
            );
            crate::commands::run::execute(&r, &out, args.force, Some(1), false)?;
            out
        }
    };
    let r = scene::load(&run_dir.join("scene.toml"))
        .with_context(|| format!("rung 4: the run folder {}", run_dir.display()))?;
    r.require_linear("rung 4")?;
    let c = r.scene.contact;
    let e_bare = NormalContact::new(c.k_n, c.eta_n, r.scene.mass / 2.0)
        .map_err(|err| anyhow::anyhow!("rung 4: the run's contact law: {err}"))?
        .e;
    let (e, which) = match r.model {
        ModelKind::Smooth => (e_bare, format!("smooth discs, the bare e = {e_bare:.4}")),
        ModelKind::Frictional => (
            e_eff(e_bare, c.mu),
            format!(
                "frictional discs, e_eff = {:.4} (bare e = {e_bare:.4}, mu = {})",
                e_eff(e_bare, c.mu),
                c.mu
            ),
        ),
    };
    let sets = [
        super::theory(e, CoefficientSet::Printed)?,
        super::theory(e, CoefficientSet::Corrected)?,
    ];
    let prof = read_columns(
        &run_dir.join("profiles.csv"),
        &["t", "y", "nu", "ux", "theta"],
    )?;
    let stress = read_columns(&run_dir.join("stress.csv"), &["t", "y", "pyy", "pxy"])?;
    if prof.rows() != stress.rows() {
        bail!(
            "rung 4: {} has {} rows but stress.csv {}: not from the same run",
            run_dir.join("profiles.csv").display(),
            prof.rows(),
            stress.rows()
        );
    }
    let t_end = prof.get("t").iter().copied().fold(f64::NAN, f64::max);
    let t_from = t_end / 2.0;
    // Intervals in time order, each with its slabs in y order.
    let mut intervals: BTreeMap<u64, Vec<usize>> = BTreeMap::new();
    for k in 0..prof.rows() {
        let t = prof.get("t")[k];
        if t >= t_from {
            intervals.entry(t.to_bits()).or_default().push(k);
        }
    }
    let slabs = r.outputs.slabs;
    if intervals.is_empty() || slabs < 3 * GROUP {
        bail!(
            "rung 4: no profile intervals in the last half of {}",
            run_dir.display()
        );
    }
    let h = r.scene.height / slabs as f64;
    let groups = slabs / GROUP;
    let half = r.scene.height / 2.0;
    let rho_p = super::dem::RHO_P;
    // Per group: the per-interval values of nu, theta, a, P_yy, P_xy, theory P_yy, P_xy x 2.
    let mut per: Vec<[Vec<f64>; 8]> = (0..groups).map(|_| Default::default()).collect();
    for rows in intervals.values() {
        if rows.len() != slabs {
            continue;
        }
        let mut fields = vec![[0.0f64; 5]; groups];
        for (g, f) in fields.iter_mut().enumerate() {
            let ks = &rows[g * GROUP..(g + 1) * GROUP];
            let nu_sum: f64 = ks.iter().map(|&k| prof.get("nu")[k]).sum();
            let w = |name: &str| {
                ks.iter()
                    .map(|&k| prof.get("nu")[k] * prof.get(name)[k])
                    .sum::<f64>()
                    / nu_sum.max(1e-300)
            };
            let m =
                |name: &str| ks.iter().map(|&k| stress.get(name)[k]).sum::<f64>() / GROUP as f64;
            *f = [
                nu_sum / GROUP as f64,
                w("ux"),
                w("theta"),
                m("pyy") / rho_p,
                m("pxy") / rho_p,
            ];
        }
        for g in 1..groups - 1 {
            let [nu, _, theta, pyy, pxy] = fields[g];
            let a = (fields[g + 1][1] - fields[g - 1][1]) / (2.0 * GROUP as f64 * h);
            let v = [
                nu,
                theta,
                a,
                pyy,
                pxy,
                sets[1].p(nu).v * theta,
                -sets[0].mu(nu).v * theta.sqrt() * a / 2.0,
                -sets[1].mu(nu).v * theta.sqrt() * a / 2.0,
            ];
            for (s, x) in per[g].iter_mut().zip(v) {
                s.push(x);
            }
        }
    }
    let mut out = Vec::new();
    for (g, v) in per.iter().enumerate() {
        let y = -half + (g as f64 + 0.5) * GROUP as f64 * h;
        if v[0].is_empty() || half - y.abs() < WALL_LAYER {
            continue;
        }
        let mean = |s: &[f64]| s.iter().sum::<f64>() / s.len() as f64;
        let (nu, theta, a) = (mean(&v[0]), mean(&v[1]), Estimate::of(&v[2]));
        out.push(CellRow {
            y,
            nu,
            theta,
            a,
            pyy: Estimate::of(&v[3]),
            pyy_theory: mean(&v[5]),
            pxy: Estimate::of(&v[4]),
            pxy_theory: [mean(&v[6]), mean(&v[7])],
            a_over_omega: a.mean.abs() / collision_frequency(nu, theta),
        });
    }
    let n = intervals.values().filter(|r| r.len() == slabs).count();
    Ok(CellResult {
        rows: out,
        about: format!(
            "Run {} ({which}); window t = {t_from:.0} to {t_end:.0}, {n} profile intervals (the blocks of the error bars); slabs merged in groups of {GROUP} (height {:.1}); groups within {WALL_LAYER} of a wall left out. Columns: local nu, theta; du_x/dy by central differences; a/omega = shear rate per collision frequency (Navier-Stokes needs a/omega << 1); P_yy against p(nu) theta (the same p in both sets), P_xy against -mu(nu) theta^(1/2) a / 2.",
            run_dir.display(),
            GROUP as f64 * h
        ),
    })
}
