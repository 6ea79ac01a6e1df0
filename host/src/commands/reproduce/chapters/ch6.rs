//! Chapter 6 (steady Couette flow): the thesis's fitted solution, its DEM-measured stresses,
//! the existence map, the theory fitted to our DEM's profiles, and the cell predicted with
//! Johnson-Jackson walls and nothing fitted; each with the printed and the corrected set.

use std::path::{Path, PathBuf};

use anyhow::Result;

use super::dem::{self, RUN};
use super::{read_text, sig, Size};
use crate::commands::reproduce::report::{Item, Section};
use crate::commands::reproduce::step::{failed, Step};
use crate::output::table::read_columns;

const SETS: [&str; 2] = ["printed", "corrected"];

fn id(what: &str, set: &str) -> String {
    format!("ch6/{what}-{set}")
}

/// The steps, for both coefficient sets.
pub fn steps(size: Size) -> Vec<Step> {
    let from = dem::steady_from(size).to_string();
    let mut v = Vec::new();
    for set in SETS {
        // the thesis's fit (table 6.2) and its DEM-measured stresses (sec. 6.2)
        for (what, p, tau) in [
            ("thesis-fit", "0.10", "-0.0017"),
            ("thesis-dem", "2.5e-3", "-1.7e-3"),
        ] {
            let args = [
                "steady",
                "--p",
                p,
                "--tau",
                tau,
                "--nu-bar",
                "0.12",
                "--e",
                "0.798",
                "--coefficients",
                set,
                "--out",
                "{out}",
            ];
            v.push(Step::command(&id(what, set), &args, 0.1).may_fail());
        }
        v.push(Step::command(
            &id("existence", set),
            &[
                "steady",
                "--existence-map",
                "--coefficients",
                set,
                "--out",
                "{out}",
            ],
            0.5,
        ));
        v.push(
            Step::command(
                &id("fit", set),
                &[
                    "steady",
                    "--fit",
                    &format!("{{root}}/{RUN}"),
                    "--t-min",
                    &from,
                    "--coefficients",
                    set,
                    "--out",
                    "{out}",
                ],
                0.5,
            )
            .after(RUN)
            .may_fail(),
        );
        v.push(
            Step::command(
                &id("walled", set),
                &[
                    "walled",
                    "--run",
                    &format!("{{root}}/{RUN}"),
                    "--t-min",
                    &from,
                    "--block",
                    "10",
                    "--coefficients",
                    set,
                    "--out",
                    "{out}",
                ],
                2.0,
            )
            .after(RUN),
        );
    }
    v
}

/// nu(0), the largest theta and u_x at the upper wall of a steady solution, or the command's
/// error when it has none.
fn solution(root: &Path, step: &str) -> Result<Vec<String>> {
    if failed(root, step) {
        let err = read_text(root, &format!("{step}/stderr.txt"))?;
        let msg = err.trim().trim_start_matches("error: ").to_string();
        return Ok(vec![format!("no solution: {msg}"), "-".into(), "-".into()]);
    }
    let c = read_columns(
        &root.join(step).join("steady.csv"),
        &["y", "nu", "theta", "ux"],
    )?;
    let y = c.get("y");
    let centre = (0..c.rows()).min_by(|&a, &b| y[a].abs().total_cmp(&y[b].abs()));
    let nu0 = centre.map_or(f64::NAN, |i| c.get("nu")[i]);
    let theta = c.get("theta").iter().copied().fold(f64::NAN, f64::max);
    let ux = c.get("ux").last().copied().unwrap_or(f64::NAN);
    Ok(vec![sig(nu0), sig(theta), sig(ux)])
}

/// The section.
pub fn section(root: &Path, size: Size) -> Result<Section> {
    let mut items = Vec::new();
    let mut rows = Vec::new();
    for (what, label) in [
        ("thesis-fit", "fitted p = 0.10, tau = -0.0017 (table 6.2)"),
        (
            "thesis-dem",
            "DEM-measured p = 2.5e-3, tau = -1.7e-3 (sec. 6.2)",
        ),
    ] {
        for set in SETS {
            let mut r = vec![label.to_string(), set.to_string()];
            r.extend(solution(root, &id(what, set))?);
            rows.push(r);
        }
    }
    items.push(Item::Table {
        label: "table 6.2, figs. 6.1-6.3".into(),
        caption: "The steady Couette solution at the thesis's stresses (e = 0.798, nu_bar = 0.12, Delta = 180): the printed set reproduces the thesis's curves; the corrected set, whose dissipation is twice (5.50), has no steady state below close packing there, and the thesis's measured stresses have none in either set (their stress ratio exceeds eps_c).".into(),
        header: ["stresses", "coefficients", "nu(0)", "largest theta", "u_x at the wall"].map(String::from).to_vec(),
        rows,
    });
    if !failed(root, &id("thesis-fit", "printed")) {
        for (f, what) in [
            ("nu", "fig. 6.1"),
            ("theta", "fig. 6.2"),
            ("ux", "fig. 6.3"),
        ] {
            items.push(Item::Figure {
                label: what.into(),
                caption: format!("{f}(y) of the printed set at the thesis's fitted stresses."),
                image: PathBuf::from(id("thesis-fit", "printed")).join(format!("{f}.svg")),
                data: vec![PathBuf::from(id("thesis-fit", "printed")).join("steady.csv")],
            });
        }
    }
    for set in SETS {
        items.push(Item::Figure {
            label: format!("sec. 6.4 ({set})"),
            caption: format!("Where steady solutions exist in (e, eps) for nu_bar = 0.12 and 0.24, {set} set. The thesis's \"no solution for e -> 1 or eps > 0.06\" is the upper edge; the lower edge is where the cluster is too narrow to hold the mass."),
            image: PathBuf::from(id("existence", set)).join("existence.svg"),
            data: vec![PathBuf::from(id("existence", set)).join("existence.csv")],
        });
    }
    let quick = match size {
        Size::Quick => " (quick: the run is short and not yet steady, so these fits are a check of the pipeline, not of the theory)",
        Size::Full => "",
    };
    items.push(Item::Text(format!(
        "The theory fitted to our DEM's profiles (least squares in p, tau over nu, theta, u_x), with the DEM's own bulk stresses over the same window beside the fit{quick}. The thesis's fitted p was 40 times its measured one."
    )));
    for set in SETS {
        let step = id("fit", set);
        if failed(root, &step) {
            items.push(Item::Output {
                caption: format!("fit, {set} set: no fit"),
                path: PathBuf::from(&step).join("stderr.txt"),
            });
        } else {
            items.push(Item::Output {
                caption: format!("fit, {set} set"),
                path: PathBuf::from(&step).join("fit.txt"),
            });
            items.push(Item::Figure {
                label: format!("sec. 6.2, fit ({set})"),
                caption: "nu(y): the DEM's window against the fitted solution.".into(),
                image: PathBuf::from(&step).join("nu.svg"),
                data: vec![
                    PathBuf::from(&step).join("dem_window.csv"),
                    PathBuf::from(&step).join("steady.csv"),
                ],
            });
        }
    }
    items.push(Item::Text(
        "The cell predicted with Johnson-Jackson walls (phi = 0.20, Phi = 0.24, the thesis's ch. 8 values) and nothing fitted: p and tau come from the walls, against the DEM's bulk stresses and wall slip.".into(),
    ));
    for set in SETS {
        let step = id("walled", set);
        items.push(Item::Output {
            caption: format!("walled, {set} set"),
            path: PathBuf::from(&step).join("summary.txt"),
        });
        items.push(Item::Figure {
            label: format!("walled ({set})"),
            caption: "nu(y): DEM and the walled theory.".into(),
            image: PathBuf::from(&step).join("nu.svg"),
            data: vec![PathBuf::from(&step).join("walled.csv")],
        });
    }
    Ok(Section {
        id: "ch6",
        title: "Chapter 6: steady Couette flow",
        doc: "docs/results/steady.md",
        items,
    })
}
