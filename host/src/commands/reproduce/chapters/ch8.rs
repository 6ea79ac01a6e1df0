//! Chapter 8: the 1D time-dependent hydrodynamics with Johnson-Jackson walls, started from the
//! DEM's early profiles (t = 100) and compared with the DEM's evolution, both coefficient sets.

use std::path::{Path, PathBuf};

use anyhow::Result;

use super::dem::{self, RUN};
use super::Size;
use crate::commands::reproduce::report::{Item, Section};
use crate::commands::reproduce::step::Step;

fn id(set: &str) -> String {
    format!("ch8/relax-{set}")
}

/// The PDE from the DEM run at t = 100 to its end, in both sets.
pub fn steps(size: Size) -> Vec<Step> {
    let time = (dem::run_time(size) - 100.0).to_string();
    let run = format!("{{root}}/{RUN}");
    ["printed", "corrected"]
        .iter()
        .map(|set| {
            Step::command(
                &id(set),
                &[
                    "relax",
                    "--from",
                    &run,
                    "--t-start",
                    "100",
                    "--time",
                    &time,
                    "--e-bare",
                    "0.8854",
                    "--coefficients",
                    set,
                    "--compare",
                    &run,
                    "--out",
                    "{out}",
                ],
                size.pick(0.1, 1.0),
            )
            .after(RUN)
            // the corrected set may squeeze the merged plug through close packing and stop
            .may_fail()
        })
        .collect()
}

/// The section.
pub fn section(root: &Path, _size: Size) -> Result<Section> {
    let mut items = vec![Item::Text(
        "The PDE starts from a degree-10 Legendre fit of the DEM's profiles at t = 100, on 180 cells with the thesis's walls (phi = 0.20, Phi = 0.24) and the restitution of the DEM's contact law with rotation folded in, e_eff (5.35), as the summaries print it. The thesis found the PDE's u_y an order of magnitude below the DEM's; the summaries give the ratio for each set (rms u_y of the PDE over the DEM's, median over time) and the merger times.".into(),
    )];
    let dem_dir = PathBuf::from(id("printed"));
    items.push(Item::Figure {
        label: "figs. 4.2, 8.2".into(),
        caption: "The DEM's area fraction nu(y, t) over the PDE's time window.".into(),
        image: dem_dir.join("dem-spacetime-nu.svg"),
        data: vec![PathBuf::from(RUN).join("profiles.csv")],
    });
    for set in ["printed", "corrected"] {
        let dir = PathBuf::from(id(set));
        items.push(Item::Output {
            caption: format!("{set} set"),
            path: dir.join("summary.txt"),
        });
        if dir.join("stderr.txt").exists() && !root.join(&dir).join("spacetime-nu.svg").exists() {
            items.push(Item::Output {
                caption: format!("{set} set: where the solver stopped"),
                path: dir.join("stderr.txt"),
            });
            continue;
        }
        items.push(Item::Figure {
            label: format!("figs. 8.2-8.6 ({set})"),
            caption: format!("nu(y, t) of the PDE, {set} set, on the DEM's colour scale."),
            image: dir.join("spacetime-nu.svg"),
            data: vec![dir.join("relax.csv")],
        });
        items.push(Item::Figure {
            label: format!("cluster tracks ({set})"),
            caption: "The densest point of each half, DEM (points) against the PDE.".into(),
            image: dir.join("clusters.svg"),
            data: vec![dir.join("compare.csv")],
        });
    }
    Ok(Section {
        id: "ch8",
        title: "Chapter 8: relaxation, the 1D hydrodynamics against the DEM",
        doc: "docs/results/relaxation.md",
        items,
    })
}
