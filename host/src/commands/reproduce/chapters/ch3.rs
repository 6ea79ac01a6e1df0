//! Chapter 3: the restitution of the contact law. `granshear collide` gives e, t_c, beta_0 and
//! Walton's line beside the thesis's printed numbers, and beta against cot(gamma) from two-body
//! DEM collisions beside the law converged in dt (fig. 3.3); `--convergence` the errors in dt.

use std::path::{Path, PathBuf};

use anyhow::Result;

use super::{read_text, sig, Size};
use crate::commands::reproduce::report::{Item, Section};
use crate::commands::reproduce::step::Step;
use crate::output::table::read_columns;

const COLLIDE: &str = "ch3/collide";
const CONVERGENCE: &str = "ch3/convergence";

/// `collide` at the shear cell's step, and the convergence table.
pub fn steps(size: Size) -> Vec<Step> {
    let points = size.pick("30", "60");
    vec![
        Step::command(
            COLLIDE,
            &[
                "collide",
                "--steps-per-contact",
                "50",
                "--cot-min",
                "0.1",
                "--cot-max",
                "20",
                "--points",
                points,
                "--out",
                "{out}",
            ],
            0.5,
        ),
        Step::command(
            CONVERGENCE,
            &["collide", "--convergence", "--out", "{out}"],
            3.0,
        ),
    ]
}

/// The section: the scalar table, fig. 3.3 with the DEM's largest deviation, the convergence.
pub fn section(root: &Path, _size: Size) -> Result<Section> {
    let stdout = read_text(root, &format!("{COLLIDE}/stdout.txt"))?;
    let mut rows = Vec::new();
    let mut in_table = false;
    for line in stdout.lines() {
        if line.starts_with("quantity") {
            in_table = true;
            continue;
        }
        if in_table {
            let cols: Vec<&str> = line.split_whitespace().collect();
            if cols.len() < 3 {
                break;
            }
            // the name may be two words ("Walton slope"): the two numbers follow it
            let Some(num) = cols.iter().position(|c| c.parse::<f64>().is_ok()) else {
                break;
            };
            let name = cols[..num].join(" ");
            let ours = cols[num].to_string();
            let thesis = cols.get(num + 1).copied().unwrap_or("-").to_string();
            let why = cols.get(num + 2..).map(|w| w.join(" ")).unwrap_or_default();
            rows.push(vec![name, thesis, ours, why]);
        }
    }
    let csv = PathBuf::from(COLLIDE).join("collide.csv");
    let c = read_columns(
        &root.join(&csv),
        &["cot_gamma", "beta_sim", "beta_theory", "e_sim"],
    )?;
    let worst = c
        .get("beta_sim")
        .iter()
        .zip(c.get("beta_theory"))
        .map(|(s, t)| (s - t).abs())
        .fold(0.0, f64::max);
    // the most nearly head-on impact of the sweep
    let last =
        (0..c.rows()).max_by(|&a, &b| c.get("cot_gamma")[a].total_cmp(&c.get("cot_gamma")[b]));
    let at = |name: &str| last.map_or(f64::NAN, |i| c.get(name)[i]);
    if let Some(row) = rows.iter_mut().find(|r| r[0] == "e") {
        row[3] = format!(
            "{}; the two-body DEM at dt = t_c/50 gives {}",
            row[3],
            sig(at("e_sim"))
        );
    }
    Ok(Section {
        id: "ch3",
        title: "Chapter 3: restitution of the contact law",
        doc: "docs/results/restitution.md",
        items: vec![
            Item::Table {
                label: "(3.25)-(3.31)".into(),
                caption: "The thesis's printed values against the contact law's own (the kinetic-theory coefficient sets do not enter here). Source: `granshear collide`.".into(),
                header: ["quantity", "thesis printed", "the model (this contact law)", "why they differ"]
                    .map(String::from)
                    .to_vec(),
                rows,
            },
            Item::Figure {
                label: "fig. 3.3".into(),
                caption: format!(
                    "Tangential restitution beta against cot(gamma): two-body DEM collisions at dt = t_c/50 (points), the contact law converged in dt (red; {} at cot(gamma) = {}, not Walton's beta_0, because the Coulomb limit vanishes where F_n passes through zero before the overlap closes) and Walton's two branches. The DEM is within {} of the converged law at every angle.",
                    sig(at("beta_theory")),
                    sig(at("cot_gamma")),
                    sig(worst)
                ),
                image: PathBuf::from(COLLIDE).join("beta.svg"),
                data: vec![csv],
            },
            Item::Output {
                caption: "Errors in e and beta against dt (worst of four contact phases), and the cost per collision".into(),
                path: PathBuf::from(CONVERGENCE).join("stdout.txt"),
            },
        ],
    })
}
