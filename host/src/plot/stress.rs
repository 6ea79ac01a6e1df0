//! The stresses and contact statistics of a run (its `stress.csv` and `contacts.csv`; runs made
//! before they existed are skipped):
//!
//! - `stress-late.csv` (`y,pxx,pxy,pyx,pyy,pxy_kin,pyy_kin`) and `stress-late.svg`: the pressure
//!   tensor against y averaged over the last quarter of the profile intervals, as the late
//!   profiles;
//! - lines for `summary.txt`: the bulk means of P_yy and P_xy (slabs more than 5 sigma from the
//!   walls) in the DEM's units and the kinetic theory's (divided by rho_p = 4/pi), their spread
//!   across the bulk (momentum balance makes both uniform in a steady state), and the contact
//!   statistics averaged over the same times (thesis table 6.1).

use std::fmt::Write;
use std::path::Path;

use anyhow::{Context, Result};

use crate::output::lines::{plot_svg, Plot, Series, Style};
use crate::output::spacetime;
use crate::output::table::{read_columns, write_columns};

/// Slabs closer to a wall than this (sigma) are left out of the bulk means.
pub const WALL_LAYER: f64 = 5.0;

/// The particle density rho_p = m / (pi sigma^2 / 4) that turns DEM stresses into the kinetic
/// theory's (README, "Units and conventions").
pub const RHO_P: f64 = 4.0 / std::f64::consts::PI;

/// The bulk means (slabs more than [`WALL_LAYER`] from the walls at -+`height`/2) of P_yy and
/// P_xy over the rows of the run's `stress.csv` with t >= `t_from`, in the DEM's units; `None`
/// if the run has no stress.csv (made before it existed) or no such rows.
pub fn bulk_stress(dir: &Path, t_from: f64, height: f64) -> Result<Option<[f64; 2]>> {
    let path = dir.join("stress.csv");
    if !path.exists() {
        return Ok(None);
    }
    let p = read_columns(&path, &["t", "y", "pyy", "pxy"])?;
    let half = height / 2.0;
    let rows: Vec<usize> = (0..p.rows())
        .filter(|&k| p.get("t")[k] >= t_from && half - p.get("y")[k].abs() > WALL_LAYER)
        .collect();
    if rows.is_empty() {
        return Ok(None);
    }
    let mean = |f: &str| rows.iter().map(|&k| p.get(f)[k]).sum::<f64>() / rows.len() as f64;
    Ok(Some([mean("pyy"), mean("pxy")]))
}

/// Writes the late stress profile and appends the summary lines to `s`; `particles` is the
/// number of free discs (for the fraction in contact; from the run's scene.toml).
pub fn late(dir: &Path, particles: Option<usize>, s: &mut String) -> Result<()> {
    let path = dir.join("stress.csv");
    if !path.exists() {
        return Ok(());
    }
    const FIELDS: [&str; 8] = ["t", "y", "pxx", "pxy", "pyx", "pyy", "pxy_kin", "pyy_kin"];
    let p = read_columns(&path, &FIELDS)?;
    if p.rows() == 0 {
        return Ok(());
    }
    let grid = |f: &str| {
        spacetime::grid(p.get("t"), p.get("y"), p.get(f))
            .with_context(|| format!("{}", path.display()))
    };
    let first = grid("pyy")?;
    let nt = first.t.len();
    let from = nt - (nt / 4).max(1);
    let (t0, t1) = (first.t[from], first.t[nt - 1]);
    let mut late = Vec::new();
    for f in &FIELDS[2..] {
        let g = grid(f)?;
        late.push(
            (0..g.y.len())
                .map(|j| {
                    let row = &g.values[j * nt + from..(j + 1) * nt];
                    row.iter().sum::<f64>() / row.len() as f64
                })
                .collect::<Vec<f64>>(),
        );
    }
    let y = &first.y;
    let cols: Vec<&[f64]> = std::iter::once(y.as_slice())
        .chain(late.iter().map(|v| v.as_slice()))
        .collect();
    write_columns(
        &dir.join("stress-late.csv"),
        &["y", "pxx", "pxy", "pyx", "pyy", "pxy_kin", "pyy_kin"],
        &cols,
    )?;
    let title = format!("pressure tensor averaged over t = {t0:.0}..{t1:.0}");
    let series: Vec<Series> = [("P_xx", 0), ("P_xy", 1), ("P_yx", 2), ("P_yy", 3)]
        .into_iter()
        .map(|(label, k)| Series {
            label,
            x: y,
            y: &late[k],
            style: Style::Line,
        })
        .collect();
    plot_svg(
        &dir.join("stress-late.svg"),
        &Plot {
            title: &title,
            x_label: "y",
            y_label: "P",
            log_y: false,
        },
        &series,
    )?;

    let (y_lo, y_hi) = (
        y.first().copied().unwrap_or(0.0),
        y.last().copied().unwrap_or(0.0),
    );
    let bulk: Vec<usize> = (0..y.len())
        .filter(|&k| y[k] - y_lo > WALL_LAYER && y_hi - y[k] > WALL_LAYER)
        .collect();
    let stats = |v: &[f64]| {
        let vals: Vec<f64> = bulk.iter().map(|&k| v[k]).collect();
        let mean = vals.iter().sum::<f64>() / vals.len().max(1) as f64;
        let (lo, hi) = vals
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
                (a.min(x), b.max(x))
            });
        (mean, lo, hi)
    };
    let _ = writeln!(
        s,
        "late stress (t = {t0:.0}..{t1:.0}, slabs more than {WALL_LAYER} from the walls): mean [min, max] over y; theory units = DEM / (4/pi)"
    );
    for (name, k) in [
        ("P_yy", 3),
        ("P_xy", 1),
        ("P_yx", 2),
        ("P_xx", 0),
        ("P_yy kinetic", 5),
    ] {
        let (mean, lo, hi) = stats(&late[k]);
        let _ = writeln!(
            s,
            "  {name:13}: {mean:+.4e} [{lo:+.4e}, {hi:+.4e}]  (theory units {:+.4e})",
            mean / RHO_P
        );
    }

    let path = dir.join("contacts.csv");
    if !path.exists() {
        return Ok(());
    }
    let c = read_columns(&path, &crate::output::columns::CONTACT_COLUMNS)?;
    let rows: Vec<usize> = (0..c.rows()).filter(|&k| c.get("t")[k] >= t0).collect();
    let sum = |f: &str| rows.iter().map(|&k| c.get(f)[k]).sum::<f64>();
    let (pairs, walls, touching, binary, sliding) = (
        sum("pairs"),
        sum("wall_pairs"),
        sum("in_contact"),
        sum("binary"),
        sum("sliding"),
    );
    let samples = rows.len().max(1) as f64;
    let in_contact = match particles {
        Some(n) => format!(
            "{:.2}% of the particles in contact",
            100.0 * touching / (samples * n.max(1) as f64)
        ),
        None => format!("{:.1} particles in contact", touching / samples),
    };
    let _ = writeln!(
        s,
        "contacts over t >= {t0:.0} ({} samples): {:.1} particle pairs and {:.1} wall pairs per sample; {in_contact}; {:.1}% of the particle contacts binary, {:.1}% many-body; {:.1}% of all contacts sliding",
        rows.len(),
        pairs / samples,
        walls / samples,
        100.0 * binary / pairs.max(1.0),
        100.0 * (1.0 - binary / pairs.max(1.0)),
        100.0 * sliding / (pairs + walls).max(1.0)
    );
    Ok(())
}
