//! The plots of a run, made from its files (drawn by `granshear run` at its end and by
//! `granshear plot RUN_DIR`, so they can be redrawn while a long run is still going):
//!
//! - `energy.svg`: E_total, E_trans, E_rot against t, log scale (thesis fig. 4.3);
//! - `spacetime-{nu,theta,ux,uy,omega,theta_rot}.svg`: the profiles against (t, y) (figs.
//!   4.5-4.10; theta and theta_rot as log10, since they span decades from the hot start;
//!   consecutive intervals averaged down to at most 100 time columns);
//! - `profiles-late.svg` and `profiles-late.csv` (`y,nu,ux,theta,omega`): the profiles
//!   against y, averaged over the last quarter of the profile intervals (the latest state the
//!   run reached);
//! - `snapshots/t<time>.svg`: every frame of the particle dump (fig. 4.2);
//! - `clusters.csv` (`t,y,nu`) and `clusters.svg`: the dense clusters of each profile interval
//!   (see [`crate::analyse`]) against t, and `summary.txt`: the energy's window means, when the
//!   plateau is reached, and how many clusters there are when (also printed);
//! - `stress-late.csv`, `stress-late.svg` and the stress and contact lines of `summary.txt`
//!   (see [`crate::plot::stress`]).

pub mod stress;

use std::path::Path;

use anyhow::{Context, Result};

use crate::analyse;
use crate::output::lines::{plot_svg, Plot, Series, Style};
use crate::output::table::{read_columns, write_columns};
use crate::output::{dump, snapshot, spacetime};

/// Every file and folder [`all`] writes into a run's folder.
pub const OUTPUTS: [&str; 15] = [
    "energy.svg",
    "spacetime-nu.svg",
    "spacetime-theta.svg",
    "spacetime-ux.svg",
    "spacetime-uy.svg",
    "spacetime-omega.svg",
    "spacetime-theta_rot.svg",
    "profiles-late.svg",
    "profiles-late.csv",
    "snapshots",
    "clusters.csv",
    "clusters.svg",
    "summary.txt",
    "stress-late.csv",
    "stress-late.svg",
];

/// Every plot of the run in `dir` (existing plots are redrawn).
pub fn all(dir: &Path) -> Result<()> {
    energy(dir)?;
    profiles(dir)?;
    snapshots(dir)?;
    let mut text = summary(dir)?;
    let particles = crate::scene::load(&dir.join("scene.toml"))
        .ok()
        .map(|r| r.scene.particles);
    crate::plot::stress::late(dir, particles, &mut text)?;
    let path = dir.join("summary.txt");
    std::fs::write(&path, &text).with_context(|| format!("cannot write {}", path.display()))?;
    print!("{text}");
    Ok(())
}

/// Window of the energy means (time units) and the plateau tolerance per window.
pub const ENERGY_WINDOW: f64 = 100.0;
/// The plateau's relative tolerance per window (see [`crate::analyse::plateau`]).
pub const PLATEAU_TOL: f64 = 0.02;
/// Peaks closer than this many slabs are one cluster.
pub const MERGE_SLABS: usize = 10;

/// The measured summary (see [`crate::analyse`]); also writes clusters.csv and clusters.svg.
fn summary(dir: &Path) -> Result<String> {
    use std::fmt::Write;
    let mut s = String::new();
    let e = read_columns(&dir.join("energy.csv"), &["t", "e_total"])?;
    let win = analyse::windows(e.get("t"), e.get("e_total"), ENERGY_WINDOW);
    let _ = writeln!(s, "run {}", dir.display());
    let _ = writeln!(
        s,
        "energy: E(0) = {:.4e}, E(end, t = {:.1}) = {:.4e}",
        e.get("e_total").first().copied().unwrap_or(f64::NAN),
        e.get("t").last().copied().unwrap_or(f64::NAN),
        e.get("e_total").last().copied().unwrap_or(f64::NAN)
    );
    match analyse::plateau(&win, PLATEAU_TOL) {
        Some(t) => {
            let _ = writeln!(
                s,
                "energy plateau from t = {t:.0} (first of three consecutive {ENERGY_WINDOW}-unit windows whose means change by < {:.0}%)",
                100.0 * PLATEAU_TOL
            );
        }
        None => {
            let _ = writeln!(
                s,
                "energy plateau: not reached (no three consecutive {ENERGY_WINDOW}-unit windows changing by < {:.0}%)",
                100.0 * PLATEAU_TOL
            );
        }
    }
    let _ = writeln!(s, "energy window means (window start: mean E):");
    for (t, m) in &win {
        let _ = writeln!(s, "  {t:8.0}: {m:.4e}");
    }

    let p = read_columns(&dir.join("profiles.csv"), &["t", "y", "nu"])?;
    if p.rows() == 0 {
        return Ok(s);
    }
    let g = spacetime::grid(p.get("t"), p.get("y"), p.get("nu"))?;
    let nt = g.t.len();
    let mut all = Vec::new();
    let mut counts = Vec::with_capacity(nt);
    for (i, &t) in g.t.iter().enumerate() {
        let nu: Vec<f64> = (0..g.y.len()).map(|j| g.values[j * nt + i]).collect();
        let pk = analyse::peaks(t, &g.y, &nu, MERGE_SLABS);
        counts.push(pk.len());
        all.extend(pk);
    }
    write_columns(
        &dir.join("clusters.csv"),
        &["t", "y", "nu"],
        &[
            &all.iter().map(|q| q.t).collect::<Vec<_>>(),
            &all.iter().map(|q| q.y).collect::<Vec<_>>(),
            &all.iter().map(|q| q.nu).collect::<Vec<_>>(),
        ],
    )?;
    if !all.is_empty() {
        let (ct, cy): (Vec<f64>, Vec<f64>) = all.iter().map(|q| (q.t, q.y)).unzip();
        plot_svg(
            &dir.join("clusters.svg"),
            &Plot {
                title: "dense clusters (smoothed nu > 1.5 nu_bar): position against time",
                x_label: "t",
                y_label: "y of the cluster",
                log_y: false,
            },
            &[Series {
                label: "cluster",
                x: &ct,
                y: &cy,
                style: Style::Points,
            }],
        )?;
    }
    // The late profiles at a few heights and at the densest slab.
    let late = read_columns(
        &dir.join("profiles-late.csv"),
        &["y", "nu", "ux", "theta", "omega"],
    )?;
    let n = late.rows();
    if n > 0 {
        let _ = writeln!(
            s,
            "late profiles (last quarter of the intervals, t = {:.0}..{:.0}), y: nu, u_x, theta, omega:",
            g.t[nt - (nt / 4).max(1)],
            g.t[nt - 1]
        );
        let densest = (0..n)
            .max_by(|&a, &b| late.get("nu")[a].total_cmp(&late.get("nu")[b]))
            .unwrap_or(0);
        let mut rows: Vec<usize> = [n / 36, n / 4, n / 2, 3 * n / 4, n - 1 - n / 36].to_vec();
        rows.push(densest);
        rows.sort_unstable();
        rows.dedup();
        for k in rows {
            let _ = writeln!(
                s,
                "  y = {:6.1}: nu {:.3}, u_x {:+.3}, theta {:.3e}, omega {:+.3e}{}",
                late.get("y")[k],
                late.get("nu")[k],
                late.get("ux")[k],
                late.get("theta")[k],
                late.get("omega")[k],
                if k == densest { "  (densest)" } else { "" }
            );
        }
    }
    // From when is there exactly one cluster to the end?
    let single_from = (0..nt).rev().take_while(|&i| counts[i] == 1).last();
    match single_from {
        Some(i) => {
            let last = all.last().map_or(f64::NAN, |q| q.y);
            let _ = writeln!(
                s,
                "one cluster in every interval from t = {:.0} to the end; at the end at y = {last:.1}",
                g.t[i]
            );
        }
        None => {
            let _ = writeln!(
                s,
                "not a single cluster at the end ({} clusters)",
                counts[nt - 1]
            );
        }
    }
    let _ = writeln!(
        s,
        "clusters per profile interval (t: y (nu) of each cluster | densest smoothed slab of the lower and upper halves, y (nu)):"
    );
    let step = (nt / 40).max(1);
    for i in (0..nt).filter(|i| i % step == 0 || *i == nt - 1) {
        let t = g.t[i];
        let list: Vec<String> = all
            .iter()
            .filter(|q| q.t == t)
            .map(|q| format!("{:.1} ({:.2})", q.y, q.nu))
            .collect();
        let nu: Vec<f64> = (0..g.y.len()).map(|j| g.values[j * nt + i]).collect();
        let [lo, hi] = analyse::densest_halves(&g.y, &nu);
        let _ = writeln!(
            s,
            "  {t:8.1}: {} | {:.1} ({:.2}), {:.1} ({:.2})",
            list.join(", "),
            lo.0,
            lo.1,
            hi.0,
            hi.1
        );
    }
    Ok(s)
}

fn energy(dir: &Path) -> Result<()> {
    let e = read_columns(
        &dir.join("energy.csv"),
        &["t", "e_trans", "e_rot", "e_total"],
    )?;
    let mut series = vec![
        Series {
            label: "E total",
            x: e.get("t"),
            y: e.get("e_total"),
            style: Style::Line,
        },
        Series {
            label: "E translational",
            x: e.get("t"),
            y: e.get("e_trans"),
            style: Style::Line,
        },
    ];
    if e.get("e_rot").iter().any(|&v| v > 0.0) {
        series.push(Series {
            label: "E rotational",
            x: e.get("t"),
            y: e.get("e_rot"),
            style: Style::Line,
        });
    }
    plot_svg(
        &dir.join("energy.svg"),
        &Plot {
            title: "kinetic energy of the discs (thesis fig. 4.3)",
            x_label: "t",
            y_label: "E",
            // a gas that never moves (at rest between still walls) has no log scale
            log_y: e.get("e_total").iter().any(|&v| v > 0.0 && v.is_finite()),
        },
        &series,
    )
}

/// Space-time maps average consecutive profile intervals down to at most this many columns.
const MAX_MAP_COLUMNS: usize = 100;

const FIELDS: [&str; 8] = ["t", "y", "nu", "ux", "uy", "theta", "omega", "theta_rot"];

fn profiles(dir: &Path) -> Result<()> {
    let p = read_columns(&dir.join("profiles.csv"), &FIELDS)?;
    if p.rows() == 0 {
        return Ok(());
    }
    let log10 = |v: &[f64]| -> Vec<f64> {
        v.iter()
            .map(|&x| if x > 0.0 { x.log10() } else { f64::NAN })
            .collect()
    };
    let maps: [(&str, &str, &str, Vec<f64>, bool); 6] = [
        (
            "nu",
            "area fraction nu (fig. 4.5)",
            "nu",
            p.get("nu").to_vec(),
            false,
        ),
        (
            "theta",
            "granular temperature, log10 theta (fig. 4.6)",
            "log10 theta",
            log10(p.get("theta")),
            false,
        ),
        (
            "ux",
            "shear velocity u_x (fig. 4.7)",
            "u_x",
            p.get("ux").to_vec(),
            true,
        ),
        (
            "uy",
            "normal velocity u_y (fig. 4.8)",
            "u_y",
            p.get("uy").to_vec(),
            true,
        ),
        (
            "omega",
            "mean spin omega (fig. 4.9)",
            "omega",
            p.get("omega").to_vec(),
            true,
        ),
        (
            "theta_rot",
            "rotational temperature, log10 theta_rot (fig. 4.10)",
            "log10 theta_rot",
            log10(p.get("theta_rot")),
            false,
        ),
    ];
    for (name, title, z, values, diverging) in maps {
        let g = spacetime::grid(p.get("t"), p.get("y"), &values)
            .with_context(|| format!("{}: profiles.csv", dir.display()))?
            .coarsen(MAX_MAP_COLUMNS);
        if name == "omega" || name == "theta_rot" {
            // smooth discs: no spin to show
            if g.values.iter().all(|v| !v.is_finite() || *v == 0.0) {
                continue;
            }
        }
        spacetime::write_svg(
            &dir.join(format!("spacetime-{name}.svg")),
            &g,
            title,
            z,
            diverging,
        )?;
    }
    late_profiles(dir, &p)
}

/// Averages over the last quarter of the intervals, against y.
fn late_profiles(dir: &Path, p: &crate::output::table::Columns) -> Result<()> {
    let g = |f: &str| spacetime::grid(p.get("t"), p.get("y"), p.get(f));
    let nu = g("nu")?;
    let nt = nu.t.len();
    let from = nt - (nt / 4).max(1);
    let avg = |grid: &spacetime::Grid| -> Vec<f64> {
        (0..grid.y.len())
            .map(|j| {
                let row = &grid.values[j * nt + from..(j + 1) * nt];
                row.iter().sum::<f64>() / row.len() as f64
            })
            .collect()
    };
    let (nu_y, ux_y, th_y, om_y) = (
        avg(&nu),
        avg(&g("ux")?),
        avg(&g("theta")?),
        avg(&g("omega")?),
    );
    write_columns(
        &dir.join("profiles-late.csv"),
        &["y", "nu", "ux", "theta", "omega"],
        &[&nu.y, &nu_y, &ux_y, &th_y, &om_y],
    )?;
    let th_max = th_y.iter().cloned().fold(0.0, f64::max).max(1e-300);
    let th_rel: Vec<f64> = th_y.iter().map(|v| v / th_max).collect();
    let title = format!(
        "profiles averaged over t = {:.0}..{:.0} (theta max {:.2e})",
        nu.t[from],
        nu.t[nt - 1],
        th_max
    );
    let mut series = vec![
        Series {
            label: "nu",
            x: &nu.y,
            y: &nu_y,
            style: Style::Line,
        },
        Series {
            label: "u_x",
            x: &nu.y,
            y: &ux_y,
            style: Style::Line,
        },
        Series {
            label: "theta / max theta",
            x: &nu.y,
            y: &th_rel,
            style: Style::Line,
        },
    ];
    if om_y.iter().any(|v| *v != 0.0) {
        series.push(Series {
            label: "omega",
            x: &nu.y,
            y: &om_y,
            style: Style::Line,
        });
    }
    plot_svg(
        &dir.join("profiles-late.svg"),
        &Plot {
            title: &title,
            x_label: "y",
            y_label: "",
            log_y: false,
        },
        &series,
    )
}

fn snapshots(dir: &Path) -> Result<()> {
    let frames = dump::read(&dir.join("dump.lammpstrj"))?;
    let sub = dir.join("snapshots");
    std::fs::create_dir_all(&sub).with_context(|| format!("cannot create {}", sub.display()))?;
    for f in &frames {
        let name = format!("t{:010.2}.svg", f.time);
        snapshot::write_svg(
            &sub.join(&name),
            f,
            &format!("discs at t = {:.1} (step {})", f.time, f.step),
        )?;
    }
    Ok(())
}
