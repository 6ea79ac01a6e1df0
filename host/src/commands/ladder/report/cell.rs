//! Rung 4's files: `rung4-cell.*`.

use super::{base, comments, header, num, pct, pm, table, write_md, Context};
use crate::commands::ladder::cell::{CellResult, CellRow};
use crate::output::dir::OutputDir;
use crate::output::lines::{plot_svg, Plot, Series, Style};
use crate::output::table::write_commented;
use anyhow::Result;

/// Rung 4's files.
pub fn cell(dir: &OutputDir, ctx: &Context, result: &CellResult, seconds: f64) -> Result<()> {
    let b = base(4);
    let rows = &result.rows;
    let col = |f: &dyn Fn(&CellRow) -> f64| rows.iter().map(f).collect::<Vec<f64>>();
    let cols = [
        col(&|r| r.y),
        col(&|r| r.nu),
        col(&|r| r.theta),
        col(&|r| r.a.mean),
        col(&|r| r.a.se),
        col(&|r| r.pyy.mean),
        col(&|r| r.pyy.se),
        col(&|r| r.pyy_theory),
        col(&|r| r.pxy.mean),
        col(&|r| r.pxy.se),
        col(&|r| r.pxy_theory[0]),
        col(&|r| r.pxy_theory[1]),
        col(&|r| r.a_over_omega),
    ];
    let heads = [
        "y",
        "nu",
        "theta",
        "a",
        "a_se",
        "pyy_dem",
        "pyy_se",
        "pyy_theory",
        "pxy_dem",
        "pxy_se",
        "pxy_printed",
        "pxy_corrected",
        "a_over_omega",
    ];
    let refs: Vec<&[f64]> = cols.iter().map(Vec::as_slice).collect();
    write_commented(
        &dir.file(&format!("{b}.csv"))?,
        &comments(ctx, 4, "rung 4, the shear cell slab by slab: DEM P_yy, P_xy against p(nu) theta and -mu(nu) theta^(1/2) a / 2 at the local nu, theta, a = du_x/dy (p is the same in both sets); _se over the profile intervals of the window"),
        &heads,
        &refs,
    )?;
    let mut md = header(
        ctx,
        4,
        "Rung 4: the shear cell slab by slab",
        seconds,
        &result.about,
    );
    table(
        &mut md,
        &[
            "y",
            "nu",
            "theta",
            "du_x/dy",
            "a/omega",
            "P_yy DEM",
            "p(nu) theta",
            "err p theta",
            "P_xy DEM",
            "printed",
            "corrected",
            "err printed",
            "err corrected",
        ],
        &rows
            .iter()
            .map(|r| {
                vec![
                    format!("{:.1}", r.y),
                    num(r.nu),
                    num(r.theta),
                    pm(r.a),
                    num(r.a_over_omega),
                    pm(r.pyy),
                    num(r.pyy_theory),
                    pct(r.pyy.rel(r.pyy_theory)),
                    pm(r.pxy),
                    num(r.pxy_theory[0]),
                    num(r.pxy_theory[1]),
                    pct(r.pxy.rel(r.pxy_theory[0])),
                    pct(r.pxy.rel(r.pxy_theory[1])),
                ]
            })
            .collect::<Vec<_>>(),
    );
    write_md(dir, &format!("{b}.md"), &md)?;
    let y = col(&|r| r.y);
    let (pd, pt) = (col(&|r| r.pyy.mean), col(&|r| r.pyy_theory));
    let (xd, xp, xc) = (
        col(&|r| r.pxy.mean),
        col(&|r| r.pxy_theory[0]),
        col(&|r| r.pxy_theory[1]),
    );
    plot_svg(
        &dir.file(&format!("{b}.svg"))?,
        &Plot {
            title: "Shear cell: P_yy, DEM and p(nu) theta at the local fields",
            x_label: "y",
            y_label: "P_yy (theory units)",
            log_y: false,
        },
        &[
            Series {
                label: "DEM",
                x: &y,
                y: &pd,
                style: Style::Points,
            },
            Series {
                label: "p(nu) theta",
                x: &y,
                y: &pt,
                style: Style::Line,
            },
        ],
    )?;
    plot_svg(
        &dir.file(&format!("{b}-pxy.svg"))?,
        &Plot {
            title: "Shear cell: P_xy, DEM and -mu theta^(1/2) a / 2 at the local fields",
            x_label: "y",
            y_label: "P_xy (theory units)",
            log_y: false,
        },
        &[
            Series {
                label: "DEM",
                x: &y,
                y: &xd,
                style: Style::Points,
            },
            Series {
                label: "printed",
                x: &y,
                y: &xp,
                style: Style::Line,
            },
            Series {
                label: "corrected",
                x: &y,
                y: &xc,
                style: Style::Line,
            },
        ],
    )
}
