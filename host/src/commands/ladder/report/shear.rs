//! Rungs 2 and 3's files: `rung2-shear-smooth.*`, `rung3-shear-frictional.*`.

use super::{base, comments, header, num, pct, pm, table, write_md, Context};
use crate::commands::ladder::shear::{smooth_equivalent, Measured, ShearRow, QUANTITIES};
use crate::output::dir::OutputDir;
use crate::output::lines::{plot_svg, Plot, Series, Style};
use crate::output::table::write_commented;
use anyhow::Result;
use granshear_kernel::theory::coeffs::e_eff;
use granshear_kernel::theory::uniform::UniformShear;
use std::fmt::Write;

/// Rungs 2 and 3's files.
pub fn shear(
    dir: &OutputDir,
    ctx: &Context,
    rung: u32,
    rows: &[ShearRow],
    smooth: &[ShearRow],
    seconds: f64,
) -> Result<()> {
    let equivalent: Vec<Option<(f64, bool)>> =
        rows.iter().map(|r| smooth_equivalent(r, smooth)).collect();
    let b = base(rung);
    let frictional = rung == 3;
    let mut heads: Vec<String> = ["nu", "e", "e_theory", "discs", "side", "speed"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    let mut cols: Vec<Vec<f64>> = vec![
        rows.iter().map(|r| r.nu).collect(),
        rows.iter().map(|r| r.e).collect(),
        rows.iter().map(|r| r.e_theory).collect(),
        rows.iter().map(|r| r.discs as f64).collect(),
        rows.iter().map(|r| r.side).collect(),
        rows.iter().map(|r| r.speed).collect(),
    ];
    for q in QUANTITIES {
        for (suffix, f) in [
            ("dem", &(|m: Measured| m.est.mean) as &dyn Fn(_) -> f64),
            ("se", &|m: Measured| m.est.se),
            ("pooled_se", &|m: Measured| m.pooled),
        ] {
            heads.push(format!("{q}_{suffix}"));
            cols.push(rows.iter().map(|r| f(r.get(q))).collect());
        }
    }
    for (k, set) in ["printed", "corrected"].iter().enumerate() {
        for (q, f) in [
            (
                "theta",
                &(|u: &UniformShear<f64>| u.theta) as &dyn Fn(&_) -> f64,
            ),
            ("pyy", &|u: &UniformShear<f64>| u.p_yy),
            ("pxy", &|u: &UniformShear<f64>| u.tau),
        ] {
            heads.push(format!("{q}_{set}"));
            cols.push(rows.iter().map(|r| f(&r.theory[k])).collect());
        }
    }
    for (h, f) in [
        (
            "e_fit",
            &(|r: &ShearRow| r.e_fit.mean) as &dyn Fn(&ShearRow) -> f64,
        ),
        ("e_fit_se", &|r: &ShearRow| r.e_fit.se),
        ("e_fit_none", &|r: &ShearRow| r.e_fit_none as f64),
        ("a_over_omega", &|r: &ShearRow| r.a_over_omega),
        ("eos_dem_over_corrected", &|r: &ShearRow| r.parts[0]),
        ("viscosity_dem_over_corrected", &|r: &ShearRow| r.parts[1]),
        ("dissipation_dem_over_corrected", &|r: &ShearRow| r.parts[2]),
        ("s_y_over_s0", &|r: &ShearRow| r.s_ratio),
        ("theta_drift", &|r: &ShearRow| r.drift),
        ("contacts_per_disc", &|r: &ShearRow| r.contacts),
        ("seeds", &|r: &ShearRow| r.seeds as f64),
    ] {
        heads.push(h.to_string());
        cols.push(rows.iter().map(f).collect());
    }
    if frictional {
        heads.push("e_smooth_dem".into());
        cols.push(
            equivalent
                .iter()
                .map(|q| q.map_or(f64::NAN, |q| q.0))
                .collect(),
        );
        heads.push("e_smooth_dem_extrapolated".into());
        cols.push(
            equivalent
                .iter()
                .map(|q| q.map_or(f64::NAN, |q| f64::from(u8::from(q.1))))
                .collect(),
        );
    }
    let hrefs: Vec<&str> = heads.iter().map(String::as_str).collect();
    let crefs: Vec<&[f64]> = cols.iter().map(Vec::as_slice).collect();
    let what = if frictional {
        "rung 3, homogeneous shear of frictional discs (mu = 0.2, k_t = k_n/4) against uniform shear at e_eff (5.35) and the measured shear rate a; e_fit: the corrected set's e that gives the DEM's theta (e_fit_none: seeds with none in [0, 1)); e_smooth_dem: the e at which rung 2's smooth DEM has the same theta / a^2"
    } else {
        "rung 2, homogeneous shear of smooth discs against uniform shear at the bare e and the measured shear rate a; e_fit: the corrected set's e that gives the DEM's theta"
    };
    write_commented(
        &dir.file(&format!("{b}.csv"))?,
        &comments(ctx, rung, what),
        &hrefs,
        &crefs,
    )?;

    let title = if frictional {
        "Rung 3: homogeneous shear of frictional discs against uniform shear at e_eff"
    } else {
        "Rung 2: homogeneous shear of smooth discs against uniform shear"
    };
    let about = if frictional {
        "Frictional rotating discs (mu = 0.2, k_t = k_n/4, eta_t = eta_n/2, I = m sigma^2/8). The theory is evaluated at e_eff = e - mu + 2(1+e)mu^2 (5.35) and the measured shear rate; e_fit is the e at which the corrected set's uniform-shear theta equals the DEM's (a root find per seed); e smooth DEM is the e at which rung 2's smooth DEM has the same theta / a^2 (interpolated in ln(theta/a^2) against ln(1 - e^2) between rung 2's e; * = extrapolated), which tests e_eff free of the Navier-Stokes theory's own error."
    } else {
        "Smooth discs; the theory at the contact law's e and the measured shear rate a: theta = a^2 mu / (2 chi0), P_yy = p(nu) theta, P_xy = -mu theta^(1/2) a / 2, P_xx - P_yy = 0 at Navier-Stokes order. e_fit is the e at which the corrected theory's theta equals the DEM's (a root find per seed), a/omega the shear rate per collision frequency (Navier-Stokes order needs it small; in steady uniform shear it is set by e)."
    };
    let mut md = header(ctx, rung, title, seconds, about);
    let _ = writeln!(md, "## The runs\n");
    let mut heads = vec![
        "nu",
        "e",
        "e theory",
        "N",
        "L",
        "a DEM",
        "a/omega",
        "e_fit",
        "S_y / S(0)",
        "theta drift",
        "contacts/disc",
    ];
    if frictional {
        heads.push("theta_rot / theta");
    }
    table(
        &mut md,
        &heads,
        &rows
            .iter()
            .map(|r| {
                let mut v = vec![
                    num(r.nu),
                    num(r.e),
                    num(r.e_theory),
                    r.discs.to_string(),
                    num(r.side),
                    pm(r.get("a").est),
                    num(r.a_over_omega),
                    e_fit(r),
                    num(r.s_ratio),
                    pct(r.drift),
                    num(r.contacts),
                ];
                if frictional {
                    v.push(num(r.get("theta_rot").est.mean / r.get("theta").est.mean));
                }
                v
            })
            .collect::<Vec<_>>(),
    );
    let _ = writeln!(
        md,
        "## The corrected theory's pieces at the DEM's own theta and a (DEM / theory)\n\nEquation of state: (P_xx + P_yy)/2 against p(nu) theta; shear viscosity: P_xy against -mu theta^(1/2) a / 2; dissipation: the viscous heating -P_xy a (equal to the DEM's dissipation in the steady state) against chi0 theta^(3/2).\n"
    );
    table(
        &mut md,
        &[
            "nu",
            "e",
            "a/omega",
            "equation of state",
            "shear viscosity",
            "dissipation",
        ],
        &rows
            .iter()
            .map(|r| {
                vec![
                    num(r.nu),
                    num(r.e),
                    num(r.a_over_omega),
                    num(r.parts[0]),
                    num(r.parts[1]),
                    num(r.parts[2]),
                ]
            })
            .collect::<Vec<_>>(),
    );
    for (q, label, k) in [
        ("theta", "theta", 0usize),
        ("pyy", "P_yy", 1),
        ("pxy", "P_xy", 2),
    ] {
        let _ = writeln!(md, "## {label}\n");
        let pick = |u: &UniformShear<f64>| match k {
            0 => u.theta,
            1 => u.p_yy,
            _ => u.tau,
        };
        table(
            &mut md,
            &[
                "nu",
                "e",
                &format!("{label} DEM"),
                "printed",
                "corrected",
                "err printed",
                "err corrected",
            ],
            &rows
                .iter()
                .map(|r| {
                    let d = r.get(q).est;
                    vec![
                        num(r.nu),
                        num(r.e),
                        pm(d),
                        num(pick(&r.theory[0])),
                        num(pick(&r.theory[1])),
                        pct(d.rel(pick(&r.theory[0]))),
                        pct(d.rel(pick(&r.theory[1]))),
                    ]
                })
                .collect::<Vec<_>>(),
        );
    }
    let _ = writeln!(md, "## P_xx - P_yy (Navier-Stokes order: 0 in both sets)\n");
    table(
        &mut md,
        &["nu", "e", "P_xx - P_yy DEM", "(P_xx - P_yy) / P_yy"],
        &rows
            .iter()
            .map(|r| {
                let n1 = r.get("n1").est;
                vec![
                    num(r.nu),
                    num(r.e),
                    pm(n1),
                    num(n1.mean / r.get("pyy").est.mean),
                ]
            })
            .collect::<Vec<_>>(),
    );
    if frictional {
        let _ = writeln!(
            md,
            "## The effective e that reproduces the DEM's theta (corrected set)\n"
        );
        table(
            &mut md,
            &[
                "nu",
                "e",
                "e_eff (5.35)",
                "e_fit (theory)",
                "e_fit - e_eff",
                "e smooth DEM",
                "e smooth DEM - e_eff",
            ],
            &rows
                .iter()
                .zip(&equivalent)
                .map(|(r, q)| {
                    let (eq, diff) = match q {
                        Some((x, ext)) => (
                            format!("{x:.4}{}", if *ext { "*" } else { "" }),
                            format!("{:+.4}", x - r.e_theory),
                        ),
                        None => ("-".into(), "-".into()),
                    };
                    vec![
                        num(r.nu),
                        num(r.e),
                        num(r.e_theory),
                        e_fit(r),
                        if r.e_fit.mean.is_finite() {
                            format!("{:+.4}", r.e_fit.mean - r.e_theory)
                        } else {
                            "-".into()
                        },
                        eq,
                        diff,
                    ]
                })
                .collect::<Vec<_>>(),
        );
    }
    write_md(dir, &format!("{b}.md"), &md)?;

    // Plots against nu, one series per e.
    let mut es: Vec<f64> = rows.iter().map(|r| r.e).collect();
    es.sort_by(f64::total_cmp);
    es.dedup();
    let by_e = |f: &dyn Fn(&ShearRow) -> f64| -> Vec<(String, Vec<f64>, Vec<f64>)> {
        es.iter()
            .map(|&e| {
                let sel: Vec<&ShearRow> = rows.iter().filter(|r| r.e == e).collect();
                (
                    format!("e = {e}"),
                    sel.iter().map(|r| r.nu).collect(),
                    sel.iter().map(|r| f(r)).collect(),
                )
            })
            .collect()
    };
    let draw = |name: &str, title: &str, y_label: &str, data: &[(String, Vec<f64>, Vec<f64>)]| {
        let series: Vec<Series<'_>> = data
            .iter()
            .map(|(l, x, y)| Series {
                label: l,
                x,
                y,
                style: Style::LinePoints,
            })
            .collect();
        plot_svg(
            &dir.file(name)?,
            &Plot {
                title,
                x_label: "nu",
                y_label,
                log_y: false,
            },
            &series,
        )
    };
    if frictional {
        // Against the contact's e: e_eff as a line, the equivalents per nu as points.
        let mut nus: Vec<f64> = rows.iter().map(|r| r.nu).collect();
        nus.sort_by(f64::total_cmp);
        nus.dedup();
        let ex: Vec<f64> = es.clone();
        let ey: Vec<f64> = ex.iter().map(|&e| e_eff(e, 0.2)).collect();
        let per_nu = |f: &dyn Fn(usize) -> f64| -> Vec<(String, Vec<f64>, Vec<f64>)> {
            nus.iter()
                .map(|&nu| {
                    let ks: Vec<usize> = (0..rows.len()).filter(|&k| rows[k].nu == nu).collect();
                    (
                        format!("nu = {nu:.2}"),
                        ks.iter().map(|&k| rows[k].e).collect(),
                        ks.iter().map(|&k| f(k)).collect(),
                    )
                })
                .collect()
        };
        for (name, title, data) in [
            (
                format!("{b}.svg"),
                "Frictional shear: the e at which the smooth DEM has the same theta/a^2",
                per_nu(&|k| equivalent[k].map_or(f64::NAN, |q| q.0)),
            ),
            (
                format!("{b}-efit.svg"),
                "Frictional shear: the e at which the corrected theory has the DEM's theta",
                per_nu(&|k| rows[k].e_fit.mean),
            ),
        ] {
            let mut series = vec![Series {
                label: "e_eff (5.35)",
                x: &ex,
                y: &ey,
                style: Style::Line,
            }];
            series.extend(data.iter().map(|(l, x, y)| Series {
                label: l,
                x,
                y,
                style: Style::Points,
            }));
            plot_svg(
                &dir.file(&name)?,
                &Plot {
                    title,
                    x_label: "e (contact)",
                    y_label: "effective e",
                    log_y: false,
                },
                &series,
            )?;
        }
    } else {
        draw(
            &format!("{b}.svg"),
            "Smooth shear: theta DEM / theta corrected theory",
            "theta DEM / corrected",
            &by_e(&|r| r.get("theta").est.mean / r.theory[1].theta),
        )?;
    }
    let set = if frictional { " at e_eff" } else { "" };
    draw(
        &format!("{b}-pyy.svg"),
        &format!("P_yy DEM / corrected theory{set}"),
        "P_yy DEM / corrected",
        &by_e(&|r| r.get("pyy").est.mean / r.theory[1].p_yy),
    )?;
    draw(
        &format!("{b}-pxy.svg"),
        &format!("P_xy DEM / corrected theory{set}"),
        "P_xy DEM / corrected",
        &by_e(&|r| r.get("pxy").est.mean / r.theory[1].tau),
    )
}

/// The e_fit cell: mean ± SE, and how many seeds had none.
fn e_fit(r: &ShearRow) -> String {
    match (r.e_fit_none, r.seeds) {
        (0, _) => pm(r.e_fit),
        (k, s) if k == s => "none in [0, 1)".into(),
        (k, s) => format!("{} ({k} of {s} seeds: none)", pm(r.e_fit)),
    }
}
