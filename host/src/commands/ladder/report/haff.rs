//! Rung 1's files: `rung1-haff.{csv,md,svg}`.

use super::{base, comments, header, num, pct, pm, table, write_md, Context};
use crate::commands::ladder::haff::{prefactor, HaffRow};
use crate::output::dir::OutputDir;
use crate::output::lines::{plot_svg, Plot, Series, Style};
use crate::output::table::write_commented;
use anyhow::Result;

/// Rung 1's files.
pub fn haff(dir: &OutputDir, ctx: &Context, rows: &[HaffRow], seconds: f64) -> Result<()> {
    let b = base(1);
    let col = |f: &dyn Fn(&HaffRow) -> f64| rows.iter().map(f).collect::<Vec<f64>>();
    let cols = [
        col(&|r| r.nu),
        col(&|r| r.e),
        col(&|r| r.discs as f64),
        col(&|r| r.side),
        col(&|r| r.side_over_critical),
        col(&|r| r.chi0.mean),
        col(&|r| r.chi0.se),
        col(&|r| r.pooled_se),
        col(&|r| r.printed),
        col(&|r| r.corrected),
        col(&|r| r.chi0.rel(r.printed)),
        col(&|r| r.chi0.rel(r.corrected)),
        col(&|r| r.cooled),
        col(&|r| r.collisions),
        col(&|r| r.contacts),
        col(&|r| r.stopped.0 as f64),
        col(&|r| r.stopped.1 as f64),
        col(&|r| r.seeds as f64),
    ];
    let heads = [
        "nu",
        "e",
        "discs",
        "side",
        "side_over_critical",
        "chi0_dem",
        "chi0_se",
        "chi0_pooled_se",
        "chi0_printed",
        "chi0_corrected",
        "rel_printed",
        "rel_corrected",
        "theta_end_over_start",
        "collisions",
        "contacts_per_disc",
        "stopped_flow",
        "stopped_density",
        "seeds",
    ];
    let refs: Vec<&[f64]> = cols.iter().map(Vec::as_slice).collect();
    write_commented(
        &dir.file(&format!("{b}.csv"))?,
        &comments(ctx, 1, "rung 1, free cooling of smooth discs: chi0 = nu d(theta^-1/2)/dt against chi0(nu) of each set"),
        &heads,
        &refs,
    )?;
    let mut md = header(
        ctx,
        1,
        "Rung 1: free cooling (Haff's law) against the dissipation chi0",
        seconds,
        "chi0 = chi / theta^(3/2) = nu d(theta^(-1/2))/dt, from (1/2) nu dtheta/dt = -chi; printed chi0 = (1 - e^2) nu^2 g / sqrt(2 pi), corrected twice that. Runs stop at the cooling factor, or earlier when the flow or density modes of the longest waves cross their thresholds (stops: flow/density, of the seeds). L/L_c: box side over the critical side 2 pi / k_c, k_c = sqrt(2 chi0 / mu), of the cooling state's shear mode (unstable above 1).",
    );
    let rows_md: Vec<Vec<String>> = rows
        .iter()
        .map(|r| {
            vec![
                num(r.nu),
                num(r.e),
                r.discs.to_string(),
                format!("{:.1}", r.side),
                format!("{:.2}", r.side_over_critical),
                pm(r.chi0),
                num(r.printed),
                num(r.corrected),
                pct(r.chi0.rel(r.printed)),
                pct(r.chi0.rel(r.corrected)),
                num(r.cooled),
                format!("{:.0}", r.collisions),
                format!("{}/{}", r.stopped.0, r.stopped.1),
            ]
        })
        .collect();
    table(
        &mut md,
        &[
            "nu",
            "e",
            "N",
            "L",
            "L/L_c",
            "chi0 DEM",
            "printed",
            "corrected",
            "err printed",
            "err corrected",
            "theta end/start",
            "collisions/disc",
            "stops",
        ],
        &rows_md,
    );
    write_md(dir, &format!("{b}.md"), &md)?;
    // C = chi0 / (nu^2 g) against nu: constant (1 - e^2)/sqrt(2 pi) or (1 - e^2) sqrt(2/pi).
    let mut es: Vec<f64> = rows.iter().map(|r| r.e).collect();
    es.dedup();
    let mut data = Vec::new();
    for &e in &es {
        let sel: Vec<&HaffRow> = rows.iter().filter(|r| r.e == e).collect();
        let x: Vec<f64> = sel.iter().map(|r| r.nu).collect();
        let dem: Vec<f64> = sel.iter().map(|r| prefactor(r.chi0.mean, r.nu)).collect();
        let pr: Vec<f64> = sel.iter().map(|r| prefactor(r.printed, r.nu)).collect();
        let co: Vec<f64> = sel.iter().map(|r| prefactor(r.corrected, r.nu)).collect();
        data.push((e, x, dem, pr, co));
    }
    let labels: Vec<[String; 3]> = data
        .iter()
        .map(|(e, ..)| {
            [
                format!("DEM e = {e}"),
                format!("printed e = {e}"),
                format!("corrected e = {e}"),
            ]
        })
        .collect();
    let mut series = Vec::new();
    for ((_, x, dem, pr, co), l) in data.iter().zip(&labels) {
        series.push(Series {
            label: &l[0],
            x,
            y: dem,
            style: Style::Points,
        });
        series.push(Series {
            label: &l[1],
            x,
            y: pr,
            style: Style::Line,
        });
        series.push(Series {
            label: &l[2],
            x,
            y: co,
            style: Style::Line,
        });
    }
    plot_svg(
        &dir.file(&format!("{b}.svg"))?,
        &Plot {
            title: "Haff cooling: chi0 / (nu^2 g) against nu",
            x_label: "nu",
            y_label: "chi0 / (nu^2 g)",
            log_y: false,
        },
        &series,
    )
}
