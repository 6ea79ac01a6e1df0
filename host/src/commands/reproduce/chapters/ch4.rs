//! Chapter 4 (and sec. 6.2, table 6.1): the DEM shear cell. The thesis-cell run's energy,
//! clusters, profiles and stresses, its contact statistics, and the ensemble over seeds with
//! standard errors.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};

use super::dem::{self, AGGREGATE, RUN};
use super::{line_after, read_text, sig, Size};
use crate::commands::reproduce::report::{Item, Section};
use crate::commands::reproduce::step::Step;
use crate::output::table::read_columns;

/// The thesis's contact statistics (table 6.1): per cent in contact, per cent binary.
const THESIS_IN_CONTACT: f64 = 1.0;
const THESIS_BINARY: f64 = 97.6;

/// This chapter only reads the shared DEM steps.
pub fn steps(_size: Size) -> Vec<Step> {
    Vec::new()
}

fn fig(label: &str, caption: &str, image: &str, data: &[&str]) -> Item {
    Item::Figure {
        label: label.into(),
        caption: caption.into(),
        image: PathBuf::from(RUN).join(image),
        data: data.iter().map(|d| PathBuf::from(RUN).join(d)).collect(),
    }
}

/// Mean contact statistics over t >= `from`: (pairs, % in contact, % binary, % sliding).
fn contacts(root: &Path, from: f64, discs: f64) -> Result<(f64, f64, f64, f64)> {
    let c = read_columns(
        &root.join(RUN).join("contacts.csv"),
        &["t", "pairs", "in_contact", "binary", "sliding"],
    )?;
    let rows: Vec<usize> = (0..c.rows()).filter(|&i| c.get("t")[i] >= from).collect();
    let mean = |name: &str| rows.iter().map(|&i| c.get(name)[i]).sum::<f64>() / rows.len() as f64;
    let pairs = mean("pairs");
    Ok((
        pairs,
        100.0 * mean("in_contact") / discs,
        100.0 * mean("binary") / pairs,
        100.0 * mean("sliding") / pairs,
    ))
}

/// The section.
pub fn section(root: &Path, size: Size) -> Result<Section> {
    let summary = read_text(root, &format!("{RUN}/summary.txt"))?;
    let scene: toml::Value = toml::from_str(&read_text(root, &format!("{RUN}/scene.toml"))?)
        .context("the run's scene.toml")?;
    let discs = scene
        .get("particles")
        .and_then(|p| p.get("count"))
        .and_then(toml::Value::as_integer)
        .context("the run's scene.toml has no particles.count")? as f64;
    let from = dem::steady_from(size);
    let (pairs, in_contact, binary, sliding) = contacts(root, from, discs)?;
    let stress = |name: &str| line_after(&summary, name).unwrap_or("-").to_string();
    let (len, window) = dem::ensemble_times(size);
    let quick_note = match size {
        Size::Quick => " (quick: short runs, so the late state is not the steady one)",
        Size::Full => "",
    };
    Ok(Section {
        id: "ch4",
        title: "Chapter 4: the DEM shear cell (and sec. 6.2, table 6.1)",
        doc: "docs/results/shear-cell.md",
        items: vec![
            Item::Text(format!(
                "scenes/thesis-shear.toml run to t = {}{quick_note}. The thesis describes this history in words: a fast fall of the energy onto a nearly constant level, two clusters forming a little away from each wall, migrating inwards and merging into one central cluster, cold where dense, omega negative next to both walls. {}",
                dem::run_time(size),
                line_after(&summary, "energy plateau:").map_or(String::new(), |p| format!("Energy plateau (2 % rule): {p}."))
            )),
            fig("fig. 4.3", "Total kinetic energy against time.", "energy.svg", &["energy.csv"]),
            fig("figs. 4.2, 4.5", "Area fraction nu(y, t): the clusters' formation and migration.", "spacetime-nu.svg", &["profiles.csv"]),
            fig("fig. 4.5", "Cluster positions (maxima of nu smoothed over 5 slabs above 1.5 nu_bar).", "clusters.svg", &["clusters.csv"]),
            fig("figs. 4.6-4.9", "Late profiles of nu, u_x, theta and omega (last quarter of the run).", "profiles-late.svg", &["profiles-late.csv"]),
            fig("(6.22)", "Late pressure tensor across the cell (kinetic plus contact virial).", "stress-late.svg", &["stress-late.csv"]),
            Item::Table {
                label: "table 6.1, (6.22)".into(),
                caption: format!("Contacts and stresses over t >= {from} (stresses: bulk slabs; DEM units, theory units = / (4/pi)). The thesis prints its stresses without units; the coefficient sets do not enter the DEM."),
                header: ["quantity", "thesis printed", "DEM (this run)", "how they differ"].map(String::from).to_vec(),
                rows: vec![
                    vec!["particles in contact".into(), format!("~{THESIS_IN_CONTACT} %"), format!("{} % ({} pairs)", sig(in_contact), sig(pairs)), "the thesis gives no averaging window; its cluster may be colder or denser".into()],
                    vec!["binary contacts".into(), format!("{THESIS_BINARY} %"), format!("{} %", sig(binary)), "a gas of binary collisions in both".into()],
                    vec!["sliding contacts".into(), "-".into(), format!("{} %", sig(sliding)), "-".into()],
                    vec!["P_yy".into(), "2.5e-3".into(), stress("P_yy         :"), "the thesis does not state its units (docs/results/shear-cell.md)".into()],
                    vec!["P_xy".into(), "-1.7e-3".into(), stress("P_xy         :"), "".into()],
                ],
            },
            Item::Text(format!(
                "The ensemble: {} seeds of the same scene to t = {len}, steady window t >= {window}; mean +- standard error over the seeds, beside the error the runs' own time noise would give.",
                dem::ensemble_seeds(size)
            )),
            Item::Markdown {
                caption: "`granshear aggregate` summary".into(),
                path: PathBuf::from(AGGREGATE).join("agg/summary.md"),
            },
            Item::Figure {
                label: "fig. 4.3 (ensemble)".into(),
                caption: "Energy of every seed with the ensemble mean and its standard error.".into(),
                image: PathBuf::from(AGGREGATE).join("agg/ensemble/energy.svg"),
                data: vec![PathBuf::from(AGGREGATE).join("agg/ensemble/energy.csv")],
            },
            Item::Figure {
                label: "fig. 4.6 (ensemble)".into(),
                caption: "Steady nu(y): ensemble mean and standard error.".into(),
                image: PathBuf::from(AGGREGATE).join("agg/ensemble/profile-nu.svg"),
                data: vec![PathBuf::from(AGGREGATE).join("agg/ensemble/profiles.csv")],
            },
        ],
    })
}
