//! The ladder's outputs: per rung a CSV (`# ` lines naming the command and the coefficient
//! sets), a markdown table (rows: parameters; columns: DEM +- SE over seeds, printed, corrected,
//! relative errors theory / DEM - 1) and SVG plots.
//!
//! Submodules, one per rung's files: [`haff`] (rung 1), [`shear`] (rungs 2 and 3), [`cell`]
//! (rung 4); this module holds what they share (names, number formats, headers).

mod cell;
mod haff;
mod shear;

pub use cell::cell;
pub use haff::haff;
pub use shear::shear;

use super::stats::Estimate;
use crate::output::dir::OutputDir;
use anyhow::{Context as _, Result};
use std::fmt::Write;

/// What every file names.
pub struct Context {
    /// The command line that made it.
    pub command: String,
    /// Seeds per case.
    pub seeds: usize,
    /// omega t_c.
    pub softness: f64,
}

pub(super) fn base(rung: u32) -> &'static str {
    match rung {
        1 => "rung1-haff",
        2 => "rung2-shear-smooth",
        3 => "rung3-shear-frictional",
        _ => "rung4-cell",
    }
}

/// The files rung `rung` writes.
pub fn files(rung: u32) -> Vec<String> {
    let b = base(rung);
    let mut v: Vec<String> = ["csv", "md", "svg"]
        .iter()
        .map(|x| format!("{b}.{x}"))
        .collect();
    let extra: &[&str] = match rung {
        1 => &[],
        2 => &["pyy", "pxy"],
        3 => &["efit", "pyy", "pxy"],
        _ => &["pxy"],
    };
    v.extend(extra.iter().map(|x| format!("{b}-{x}.svg")));
    v
}

/// A number in 4 significant digits, plain for moderate magnitudes.
pub fn num(x: f64) -> String {
    let a = x.abs();
    if !x.is_finite() {
        "-".into()
    } else if a == 0.0 {
        "0".into()
    } else if (0.01..1000.0).contains(&a) {
        let d = (3 - a.log10().floor() as i32).max(0) as usize;
        format!("{x:.d$}")
    } else {
        format!("{x:.3e}")
    }
}

/// `mean ± se` with the se in 2 significant digits and the mean to the same decimal.
pub fn pm(e: Estimate) -> String {
    if !e.se.is_finite() || e.se <= 0.0 {
        return num(e.mean);
    }
    let a = e.mean.abs().max(e.se);
    if (0.01..1000.0).contains(&a) {
        let d = (1 - e.se.log10().floor() as i32).max(0) as usize;
        format!("{:.d$} ± {:.d$}", e.mean, e.se)
    } else {
        format!("{:.3e} ± {:.1e}", e.mean, e.se)
    }
}

pub(super) fn pct(x: f64) -> String {
    if x.is_finite() {
        format!("{:+.1}%", 100.0 * x)
    } else {
        "-".into()
    }
}

pub(super) fn table(md: &mut String, headers: &[&str], rows: &[Vec<String>]) {
    let _ = writeln!(md, "| {} |", headers.join(" | "));
    let _ = writeln!(md, "|{}", " --- |".repeat(headers.len()));
    for r in rows {
        let _ = writeln!(md, "| {} |", r.join(" | "));
    }
    md.push('\n');
}

/// How a rung's error bars were made, for its header.
fn errors(ctx: &Context, rung: u32) -> String {
    match rung {
        1 => format!(
            "{} runs (seeds) per case, omega t_c = {} at the start; DEM values are means over the runs ± their standard error, each run's value the mean of its time blocks",
            crate::commands::ladder::HAFF_RUNS * ctx.seeds,
            ctx.softness
        ),
        2 | 3 => format!(
            "{} seeds per case, omega t_c = {}; DEM values are means over seeds ± their standard error, each run's value the mean of its time blocks",
            ctx.seeds, ctx.softness
        ),
        _ => "one run; DEM values are means over its profile intervals ± their standard error".into(),
    }
}

pub(super) fn header(ctx: &Context, rung: u32, title: &str, seconds: f64, about: &str) -> String {
    format!(
        "# {title}\n\n`{}` ({}; {seconds:.0} s). Theory: printed and corrected coefficient sets (`theory::coeffs`); errors are theory / DEM - 1. Stresses in theory units (DEM stress / (4/pi)), theta = <|c - u|^2>.\n\n{about}\n\n",
        ctx.command,
        errors(ctx, rung)
    )
}

pub(super) fn comments(ctx: &Context, rung: u32, what: &str) -> Vec<String> {
    vec![
        format!("{}: {what}", ctx.command),
        format!(
            "coefficient sets: printed and corrected (theory::coeffs); {}; _se = that standard error, _pooled_se = the pooled standard error of the runs' time blocks",
            errors(ctx, rung)
        ),
    ]
}

pub(super) fn write_md(dir: &OutputDir, name: &str, md: &str) -> Result<()> {
    let p = dir.file(name)?;
    std::fs::write(&p, md).with_context(|| format!("cannot write {}", p.display()))
}
