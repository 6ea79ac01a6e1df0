//! The files of one group of runs (tasks that differ only by seed): the ensemble means and
//! standard errors as CSV, plots with error bands (mean -+ one standard error), and the
//! group's part of summary.md.

use std::fmt::Write;
use std::path::Path;

use anyhow::Result;

use super::measure::{Measured, Slabs, CONTACTS, PROFILES, STRESSES};
use super::stats::{ensemble, Blocked, Estimate, MIN_BLOCKS};
use crate::output::dir::OutputDir;
use crate::output::lines::{plot_bands_svg, Band, Plot, Series, Style};
use crate::output::table::write_columns;

/// A scalar over the group: the ensemble estimate, the runs' values and their block errors.
#[derive(Debug, Clone)]
pub struct Scalar {
    /// Name in tables.
    pub name: &'static str,
    /// Ensemble mean and standard error over the runs.
    pub ensemble: Estimate,
    /// The standard error of the ensemble mean from the runs' block errors alone,
    /// sqrt(sum se_i^2) / n: what the time noise within the runs explains.
    pub within: f64,
    /// Mean tau_int and block length (samples) and the fewest blocks of any run.
    pub block: (f64, f64, usize),
}

/// The group's scalars: plateau energy, bulk stresses, contact statistics.
pub fn scalars(runs: &[Measured]) -> Vec<Scalar> {
    let mut out = vec![scalar("E (plateau energy)", runs, |m| m.plateau)];
    out.push(scalar("P_yy (bulk)", runs, |m| m.bulk[0]));
    out.push(scalar("P_xy (bulk)", runs, |m| m.bulk[1]));
    for (k, name) in CONTACTS.iter().enumerate() {
        out.push(scalar(name, runs, |m| m.contacts[k]));
    }
    out
}

fn scalar(name: &'static str, runs: &[Measured], f: impl Fn(&Measured) -> Blocked) -> Scalar {
    let b: Vec<Blocked> = runs.iter().map(&f).collect();
    let n = b.len().max(1) as f64;
    Scalar {
        name,
        ensemble: ensemble(&b.iter().map(|x| x.estimate.mean).collect::<Vec<_>>()),
        within: b.iter().map(|x| x.se().powi(2)).sum::<f64>().sqrt() / n,
        block: (
            b.iter().map(|x| x.tau_int).sum::<f64>() / n,
            b.iter().map(|x| x.block as f64).sum::<f64>() / n,
            b.iter().map(|x| x.blocks).min().unwrap_or(0),
        ),
    }
}

/// "mean +- se" with 4 significant digits.
pub fn pm(e: &Estimate) -> String {
    if e.se.is_finite() {
        format!("{:.4e} +- {:.2e}", e.mean, e.se)
    } else {
        format!("{:.4e}", e.mean)
    }
}

/// The mean and standard error at each index of equally long series (cut to the shortest).
fn pointwise(series: &[&[f64]]) -> (Vec<f64>, Vec<f64>) {
    let len = series.iter().map(|s| s.len()).min().unwrap_or(0);
    (0..len)
        .map(|k| {
            let e = ensemble(&series.iter().map(|s| s[k]).collect::<Vec<_>>());
            (e.mean, if e.se.is_finite() { e.se } else { 0.0 })
        })
        .unzip()
}

/// Writes a line with its error band (x, mean, se) as a plot.
fn band_plot(path: &Path, plot: &Plot<'_>, x: &[f64], m: &[f64], se: &[f64]) -> Result<()> {
    let lo: Vec<f64> = m.iter().zip(se).map(|(a, b)| a - b).collect();
    let hi: Vec<f64> = m.iter().zip(se).map(|(a, b)| a + b).collect();
    plot_bands_svg(
        path,
        plot,
        &[Band {
            x,
            lo: &lo,
            hi: &hi,
        }],
        &[Series {
            label: "ensemble mean (band: -+ 1 standard error)",
            x,
            y: m,
            style: Style::Line,
        }],
    )
}

/// Writes the group's files into `dir` and returns its summary section (markdown).
pub fn write(
    dir: &Path,
    force: bool,
    label: &str,
    runs: &[Measured],
    t_min: f64,
) -> Result<String> {
    let dir = &OutputDir::create(dir, force)?;
    let n = runs.len();
    // energy against time
    let len = runs.iter().map(|m| m.energy_t.len()).min().unwrap_or(0);
    let t = runs[0].energy_t[..len].to_vec();
    let aligned = runs.iter().all(|m| {
        m.energy_t[..len]
            .iter()
            .zip(&t)
            .all(|(a, b)| (a - b).abs() < 1e-6)
    });
    let mut s = String::new();
    let _ = writeln!(
        s,
        "## {label}\n\n{n} runs (tasks {}), steady window t >= {t_min:.1}.\n",
        ids(runs)
    );
    if aligned && len > 0 {
        let (m, se) = pointwise(&runs.iter().map(|r| &r.energy[..len]).collect::<Vec<_>>());
        write_columns(
            &dir.file("energy.csv")?,
            &["t", "e_total", "e_total_se"],
            &[&t, &m, &se],
        )?;
        band_plot(
            &dir.file("energy.svg")?,
            &Plot {
                title: &format!("energy, {n} runs"),
                x_label: "t",
                y_label: "E",
                log_y: true,
            },
            &t,
            &m,
            &se,
        )?;
    } else {
        let _ = writeln!(
            s,
            "(the runs' energy rows are at different times: no energy curve)\n"
        );
    }
    // profiles and stresses against y
    let y = &runs[0].y;
    if !y.is_empty() && runs.iter().all(|m| m.y == *y) {
        let mut cols: Vec<Vec<f64>> = vec![y.clone()];
        let mut names: Vec<String> = vec!["y".into()];
        let quantities: Vec<(&str, Vec<&Slabs>)> = PROFILES
            .iter()
            .enumerate()
            .map(|(k, q)| (*q, runs.iter().map(|m| &m.profiles[k]).collect()))
            .chain(
                STRESSES
                    .iter()
                    .enumerate()
                    .map(|(k, q)| (*q, runs.iter().map(|m| &m.stresses[k]).collect())),
            )
            .collect();
        for (q, slabs) in &quantities {
            if slabs.iter().any(|v| v.mean.len() != y.len()) {
                continue;
            }
            let (m, se) = pointwise(&slabs.iter().map(|v| v.mean.as_slice()).collect::<Vec<_>>());
            // the error the runs' time noise alone gives the mean, sqrt(sum se_i^2) / n
            let time_se: Vec<f64> = (0..y.len())
                .map(|j| slabs.iter().map(|v| v.se[j].powi(2)).sum::<f64>().sqrt() / n as f64)
                .collect();
            // one run: the band is its time error
            let band = if n > 1 { &se } else { &time_se };
            band_plot(
                &dir.file(&format!("profile-{q}.svg"))?,
                &Plot {
                    title: &format!("{q}(y) over t >= {t_min:.0}, {n} runs"),
                    x_label: "y",
                    y_label: q,
                    log_y: false,
                },
                y,
                &m,
                band,
            )?;
            names.extend([q.to_string(), format!("{q}_se"), format!("{q}_se_time")]);
            cols.extend([m, se, time_se]);
        }
        let refs: Vec<&[f64]> = cols.iter().map(|c| c.as_slice()).collect();
        let heads: Vec<&str> = names.iter().map(|c| c.as_str()).collect();
        write_columns(&dir.file("profiles.csv")?, &heads, &refs)?;
    }
    runs_csv(dir, runs)?;
    // the scalars
    let _ = writeln!(
        s,
        "| quantity | mean +- SE over seeds | SD over seeds | SE from the runs' time noise alone | tau_int, block length (samples), fewest blocks |\n| --- | --- | --- | --- | --- |"
    );
    for q in scalars(runs) {
        let sd = q.ensemble.se * (q.ensemble.n as f64).sqrt();
        let from_tau = if q.block.2 < MIN_BLOCKS { " (tau)" } else { "" };
        let _ = writeln!(
            s,
            "| {} | {} | {:.2e} | {:.2e}{from_tau} | {:.1}, {:.0}, {} |",
            q.name,
            pm(&q.ensemble),
            sd,
            q.within,
            q.block.0,
            q.block.1,
            q.block.2
        );
    }
    for (what, f) in [
        (
            "plateau start (2 % rule)",
            (|m: &Measured| m.plateau_from) as fn(&Measured) -> Option<f64>,
        ),
        (
            "merger (one cluster from then to the end)",
            |m: &Measured| m.merged_from,
        ),
    ] {
        let mut v: Vec<f64> = runs.iter().filter_map(f).collect();
        v.sort_by(f64::total_cmp);
        let e = ensemble(&v);
        let _ = writeln!(
            s,
            "\n{what}: {} of {n} runs; sorted: {}; mean {}{}",
            v.len(),
            v.iter()
                .map(|x| format!("{x:.0}"))
                .collect::<Vec<_>>()
                .join(", "),
            if e.n > 0 {
                format!("{:.0}", e.mean)
            } else {
                "-".into()
            },
            if e.se.is_finite() {
                format!(" +- {:.0} (SD {:.0})", e.se, e.se * (e.n as f64).sqrt())
            } else {
                String::new()
            }
        );
    }
    Ok(s)
}

fn ids(runs: &[Measured]) -> String {
    runs.iter()
        .map(|m| m.id.to_string())
        .collect::<Vec<_>>()
        .join(", ")
}

/// The runs.csv columns of one quantity: time mean, block SE, tau SE, tau_int, block length.
fn per_quantity(name: &str) -> [String; 5] {
    [
        name.to_string(),
        format!("{name}_se_block"),
        format!("{name}_se_tau"),
        format!("{name}_tau_int"),
        format!("{name}_block"),
    ]
}

/// Picks one of a run's time means.
type Pick = fn(&Measured) -> Blocked;

/// runs.csv: one row per run with its time means, block errors and times.
fn runs_csv(dir: &OutputDir, runs: &[Measured]) -> Result<()> {
    let mut heads: Vec<String> = ["task", "seed", "plateau_from", "merged_from"]
        .map(String::from)
        .to_vec();
    let named: Vec<(&str, Pick)> = vec![
        ("e_total", |m| m.plateau),
        ("pyy", |m| m.bulk[0]),
        ("pxy", |m| m.bulk[1]),
    ];
    for (name, _) in &named {
        heads.extend(per_quantity(name));
    }
    for name in CONTACTS {
        heads.extend(per_quantity(name));
    }
    let mut cols: Vec<Vec<f64>> = vec![
        runs.iter().map(|m| m.id as f64).collect(),
        runs.iter().map(|m| m.seed as f64).collect(),
        runs.iter()
            .map(|m| m.plateau_from.unwrap_or(f64::NAN))
            .collect(),
        runs.iter()
            .map(|m| m.merged_from.unwrap_or(f64::NAN))
            .collect(),
    ];
    let mut push = |get: &dyn Fn(&Measured) -> Blocked| {
        cols.push(runs.iter().map(|m| get(m).estimate.mean).collect());
        cols.push(runs.iter().map(|m| get(m).estimate.se).collect());
        cols.push(runs.iter().map(|m| get(m).se_tau).collect());
        cols.push(runs.iter().map(|m| get(m).tau_int).collect());
        cols.push(runs.iter().map(|m| get(m).block as f64).collect());
    };
    for (_, f) in &named {
        push(f);
    }
    for k in 0..CONTACTS.len() {
        push(&|m: &Measured| m.contacts[k]);
    }
    let refs: Vec<&[f64]> = cols.iter().map(|c| c.as_slice()).collect();
    let h: Vec<&str> = heads.iter().map(|c| c.as_str()).collect();
    write_columns(&dir.file("runs.csv")?, &h, &refs)
}
