//! Chapter 5: the kinetic theory's transport coefficients against the DEM, rung by rung of
//! `granshear ladder` (free cooling, homogeneous shear of smooth and of frictional discs, and in
//! the full report the shear cell slab by slab), both coefficient sets beside the DEM.

use std::path::{Path, PathBuf};

use anyhow::Result;

use super::Size;
use crate::commands::reproduce::report::{Item, Section};
use crate::commands::reproduce::step::Step;

const LADDER: &str = "ch5/ladder";

/// `granshear ladder` (`--quick` for the quick report).
pub fn steps(size: Size) -> Vec<Step> {
    let args: &[&str] = match size {
        Size::Quick => &["ladder", "--quick", "--out", "{out}"],
        Size::Full => &["ladder", "--out", "{out}"],
    };
    vec![Step::command(LADDER, args, size.pick(30.0, 400.0))]
}

/// The rungs this size climbs: (file stem, thesis reference, caption).
fn rungs(size: Size) -> Vec<(&'static str, &'static str, &'static str)> {
    let mut r = vec![
        ("rung1-haff", "(5.50)", "Free cooling: the DEM's dissipation chi0 against the printed (5.50) and the corrected (twice (5.50)) dissipation."),
        ("rung2-shear-smooth", "(7.1)", "Homogeneous shear of smooth discs: temperature and stresses against uniform shear in both sets."),
        ("rung3-shear-frictional", "(5.35)", "Homogeneous shear of frictional, rotating discs against the theory at e_eff (5.35)."),
    ];
    if size == Size::Full {
        r.push(("rung4-cell", "ch. 6", "The shear cell slab by slab: the DEM's local stresses against Navier-Stokes at the local nu, theta and shear rate."));
    }
    r
}

/// The section: each rung's table and plot.
pub fn section(_root: &Path, size: Size) -> Result<Section> {
    let mut items = vec![Item::Text(
        "The printed dissipation (5.50) against the corrected one (twice (5.50), from the 2D collision integral), each beside the DEM: the tables give chi0 in free cooling and the temperature and stresses of homogeneous shear for both sets, errors as theory / DEM - 1.".into(),
    )];
    for (stem, label, caption) in rungs(size) {
        let dir = PathBuf::from(LADDER);
        items.push(Item::Markdown {
            caption: format!("{label}: {caption}"),
            path: dir.join(format!("{stem}.md")),
        });
        items.push(Item::Figure {
            label: label.into(),
            caption: caption.into(),
            image: dir.join(format!("{stem}.svg")),
            data: vec![dir.join(format!("{stem}.csv"))],
        });
    }
    Ok(Section {
        id: "ch5",
        title: "Chapter 5: the transport coefficients against the DEM (the ladder)",
        doc: "docs/results/ladder.md",
        items,
    })
}
