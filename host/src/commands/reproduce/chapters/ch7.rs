//! Chapter 7: linear stability of uniform shear. The dispersion at the DEM's parameters with
//! the thesis's printed matrix and with the derived operator in both sets, the band maps, the
//! shearing (Kelvin) modes and the finite channels.

use std::path::{Path, PathBuf};

use anyhow::Result;

use super::{line_after, read_text, sig, Size};
use crate::commands::reproduce::report::{Item, Section};
use crate::commands::reproduce::step::Step;
use crate::output::table::read_columns;

/// The dispersion cases: (step, --variant, --coefficients, what it is).
const DISPERSION: [(&str, &str, &str, &str); 3] = [
    (
        "ch7/dispersion-printed-matrix",
        "printed",
        "printed",
        "the thesis's matrix (table 7.2) as printed",
    ),
    (
        "ch7/dispersion-printed",
        "derived",
        "printed",
        "the operator derived from the equations, printed coefficients",
    ),
    (
        "ch7/dispersion-corrected",
        "derived",
        "corrected",
        "the derived operator, corrected coefficients",
    ),
];

/// The steps.
pub fn steps(size: Size) -> Vec<Step> {
    let cells = size.pick("128", "256");
    let mut v: Vec<Step> = DISPERSION
        .iter()
        .map(|(id, variant, set, _)| {
            Step::command(
                id,
                &[
                    "stability",
                    "dispersion",
                    "--variant",
                    variant,
                    "--coefficients",
                    set,
                    "--out",
                    "{out}",
                ],
                0.1,
            )
        })
        .collect();
    let maps = [
        ("ch7/band-nu-printed", "band-nu", "printed"),
        ("ch7/band-nu-corrected", "band-nu", "corrected"),
        ("ch7/band-e", "band-e", "corrected"),
        ("ch7/map", "map", "corrected"),
    ];
    for (id, map, set) in maps {
        let args = [
            "stability",
            map,
            "--coefficients",
            set,
            "--nx",
            cells,
            "--ny",
            cells,
            "--out",
            "{out}",
        ];
        v.push(Step::command(id, &args, 1.5));
    }
    v.push(Step::command(
        "ch7/kelvin",
        &["stability", "kelvin", "--out", "{out}"],
        1.5,
    ));
    v.push(Step::command(
        "ch7/channel",
        &["stability", "channel", "--out", "{out}"],
        1.5,
    ));
    v
}

/// The smallest nu0 with an unstable k_x = 0 band in a `band-nu` edges file.
fn banding_onset(root: &Path, step: &str) -> Result<Option<f64>> {
    let c = read_columns(
        &root.join(step).join("band_nu_edges.csv"),
        &["nu0", "bands"],
    )?;
    Ok((0..c.rows())
        .find(|&i| c.get("bands")[i] > 0.0)
        .map(|i| c.get("nu0")[i]))
}

/// The section.
pub fn section(root: &Path, _size: Size) -> Result<Section> {
    let mut rows = Vec::new();
    for (id, _, _, what) in DISPERSION {
        let out = read_text(root, &format!("{id}/stdout.txt"))?;
        let bands = line_after(&out, "unstable k_y bands:")
            .unwrap_or("-")
            .to_string();
        let peak = line_after(&out, "largest growth rate")
            .unwrap_or("-")
            .to_string();
        rows.push(vec![what.to_string(), bands, peak]);
    }
    let onset = |set: &str| -> Result<String> {
        Ok(banding_onset(root, &format!("ch7/band-nu-{set}"))?
            .map_or("none in the scanned range".into(), sig))
    };
    let mut items = vec![
        Item::Table {
            label: "figs. 7.1-7.2".into(),
            caption: "k_x = 0 modes of uniform shear at the DEM's parameters (nu0 = 0.12, e = 0.798, theta0 = 1). The thesis reports an instability here; it comes from its printed matrix, not from the equations: the derived operator is stable with either coefficient set.".into(),
            header: ["operator", "unstable k_y bands", "largest growth rate"].map(String::from).to_vec(),
            rows,
        },
    ];
    for (id, _, _, what) in DISPERSION {
        items.push(Item::Figure {
            label: "fig. 7.1".into(),
            caption: format!("Re sigma(k_y): {what}."),
            image: PathBuf::from(id).join("dispersion_re.svg"),
            data: vec![PathBuf::from(id).join("dispersion.csv")],
        });
    }
    items.push(Item::Text(format!(
        "Shear banding (an unstable k_x = 0 band) starts at nu0 = {} with the printed set and {} with the corrected set (e = 0.798), where the stress ratio of uniform shear has its minimum.",
        onset("printed")?,
        onset("corrected")?
    )));
    for set in ["printed", "corrected"] {
        let id = format!("ch7/band-nu-{set}");
        items.push(Item::Figure {
            label: format!("fig. 7.4 ({set})"),
            caption: format!("Growth rate over (nu0, k_y), {set} set."),
            image: PathBuf::from(&id).join("band_nu.svg"),
            data: vec![
                PathBuf::from(&id).join("band_nu.csv"),
                PathBuf::from(&id).join("band_nu_edges.csv"),
            ],
        });
    }
    let fig = |label: &str, caption: &str, step: &str, image: &str, csv: &str| Item::Figure {
        label: label.into(),
        caption: caption.into(),
        image: PathBuf::from(step).join(image),
        data: vec![PathBuf::from(step).join(csv)],
    };
    items.push(fig(
        "fig. 7.3",
        "Growth rate over (e, k_y) at nu0 = 0.12, corrected set.",
        "ch7/band-e",
        "band_e.svg",
        "band_e.csv",
    ));
    items.push(fig(
        "fig. 7.5",
        "Growth rate over (e, nu0) at k_y = 0.05, corrected set.",
        "ch7/map",
        "map_e_nu.svg",
        "map_e_nu.csv",
    ));
    items.push(fig("fig. 7.6", "Amplification of shearing (Kelvin) modes at a t = 8, corrected set: transient growth, no exponential instability.", "ch7/kelvin", "kelvin_amplification_strain8.svg", "kelvin.csv"));
    items.push(Item::Output {
        caption: "Finite channels (sec. 7.4): the heights below which a channel is stable".into(),
        path: PathBuf::from("ch7/channel/stdout.txt"),
    });
    Ok(Section {
        id: "ch7",
        title: "Chapter 7: linear stability of uniform shear",
        doc: "docs/results/stability.md",
        items,
    })
}
