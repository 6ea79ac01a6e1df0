//! `granshear plot RUN_DIR`: the plots of a run, made from its files (so they can be redrawn
//! while a long run is still going, or after it):
//!
//! - `energy.svg`: E_total, E_trans, E_rot against t, log scale (thesis fig. 4.3);
//! - `spacetime-{nu,theta,ux,uy,omega,theta_rot}.svg`: the profiles against (t, y) (figs.
//!   4.5-4.10; theta and theta_rot as log10, since they span decades from the hot start);
//! - `profiles-late.svg`: nu, u_x, theta / max theta, omega against y, averaged over the last
//!   quarter of the profile intervals (the latest state the run reached);
//! - `snapshots/t<time>.svg`: every frame of the particle dump (fig. 4.2).

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use clap::Args;

use crate::output::lines::{plot_svg, Plot, Series, Style};
use crate::output::table::read_columns;
use crate::output::{dump, snapshot, spacetime};

/// Options of `granshear plot`.
#[derive(Debug, Args)]
pub struct PlotArgs {
    /// A run's results folder (with energy.csv, profiles.csv, dump.lammpstrj).
    #[arg(value_name = "RUN_DIR")]
    pub dir: PathBuf,
}

/// `granshear plot RUN_DIR`.
pub fn run(args: &PlotArgs) -> Result<()> {
    all(&args.dir)?;
    eprintln!("plots written in {}", args.dir.display());
    Ok(())
}

/// Every plot of the run in `dir` (existing plots are redrawn).
pub fn all(dir: &Path) -> Result<()> {
    energy(dir)?;
    profiles(dir)?;
    snapshots(dir)?;
    Ok(())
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
            log_y: true,
        },
        &series,
    )
}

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
            .with_context(|| format!("{}: profiles.csv", dir.display()))?;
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
