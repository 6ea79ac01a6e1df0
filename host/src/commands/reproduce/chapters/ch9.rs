//! Sec. 9.1: Bagnold scaling of uniform shear, tau = -B(nu) (du/dy)^2. The prefactor B from the
//! printed formula (9.11), from the printed coefficient set and from the corrected set, computed
//! in this process (`theory::uniform`) into `bagnold.csv`.

use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use granshear_kernel::theory::coeffs::{CoefficientSet, Coefficients};
use granshear_kernel::theory::uniform::{bagnold_prefactor, printed_bagnold_prefactor};

use super::{sig, Size};
use crate::commands::reproduce::report::{Item, Section};
use crate::commands::reproduce::step::Step;
use crate::output::table::read_columns;

const STEP: &str = "ch9/bagnold";
const E: f64 = 0.798;
const NUS: [f64; 2] = [0.12, 0.24];

fn write(dir: &Path) -> Result<()> {
    let printed = Coefficients::<f64>::new(E, CoefficientSet::Printed)
        .map_err(|e| anyhow::anyhow!("coefficients at e = {E}: {e}"))?;
    let corrected = Coefficients::<f64>::new(E, CoefficientSet::Corrected)
        .map_err(|e| anyhow::anyhow!("coefficients at e = {E}: {e}"))?;
    let mut s = format!("# Bagnold prefactor B(nu) of tau = -B (du/dy)^2 at e = {E}\nnu,printed_formula_9_11,printed_set,corrected_set\n");
    for nu in NUS {
        let _ = writeln!(
            s,
            "{nu},{},{},{}",
            printed_bagnold_prefactor(&printed, nu),
            bagnold_prefactor(&printed, nu),
            bagnold_prefactor(&corrected, nu)
        );
    }
    let p = dir.join("bagnold.csv");
    fs::write(&p, s).with_context(|| format!("cannot write {}", p.display()))
}

/// One computation in this process.
pub fn steps(_size: Size) -> Vec<Step> {
    vec![Step::internal(STEP, write)]
}

/// The section: the table of B.
pub fn section(root: &Path, _size: Size) -> Result<Section> {
    let csv = PathBuf::from(STEP).join("bagnold.csv");
    let c = read_columns(
        &root.join(&csv),
        &["nu", "printed_formula_9_11", "printed_set", "corrected_set"],
    )?;
    let rows = (0..c.rows())
        .map(|i| {
            vec![
                format!("B({})", c.get("nu")[i]),
                sig(c.get("printed_formula_9_11")[i]),
                sig(c.get("printed_set")[i]),
                sig(c.get("corrected_set")[i]),
            ]
        })
        .collect();
    Ok(Section {
        id: "ch9",
        title: "Sec. 9.1: Bagnold scaling",
        doc: "docs/results/steady.md",
        items: vec![
            Item::Table {
                label: "(9.10)-(9.11)".into(),
                caption: format!("The Bagnold prefactor at e = {E} (from bagnold.csv). The printed (9.11) drops the 1/sqrt(2 pi) of eta, so the printed set's own prefactor is (pi/2)^(1/4) = 1.1195 times it; the corrected set's dissipation is twice (5.50)."),
                header: ["", "(9.11) as printed", "printed set", "corrected set"].map(String::from).to_vec(),
                rows,
            },
            Item::Text("tau = -B(nu) (du/dy)^2 holds exactly for uniform shear; the steady Couette solutions of ch. 6 are far from uniform, so it does not describe them, as the thesis argues.".into()),
        ],
    })
}
