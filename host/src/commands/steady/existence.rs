//! `granshear steady --existence-map` and `--bench`: where steady solutions exist, and what a
//! solve costs.

use super::*;

/// e values of the existence map.
pub(super) fn map_es() -> Vec<f64> {
    (0..=49).map(|k| 0.50 + 0.01 * k as f64).collect()
}

/// Existence band [eps_min, eps_max](e) for nu_bar = 0.12 and 0.24, with the dilute eps_c(0)
/// and min_nu eps_c(nu). Columns: min/max for 0.12, min/max for 0.24, eps_c(0), min eps_c;
/// NaN where no scanned eps in [1e-7, 0.5] has a solution.
/// e values, the six columns, steady solves used, whether any band had a gap.
type ExistenceTable = (Vec<f64>, [Vec<f64>; 6], u32, bool);

pub(super) fn existence_table(height: f64, set: CoefficientSet) -> Result<ExistenceTable> {
    let es = map_es();
    // Log-spaced below 0.01, then every 0.0025 up to 0.5 (the upper edge sits near min eps_c,
    // 0.23 for the corrected set at e = 0.5).
    let scan: Vec<f64> = (0..20)
        .map(|k| 1e-7 * 10f64.powf(5.0 * k as f64 / 20.0))
        .chain((0..=196).map(|k| 0.01 + 0.0025 * k as f64))
        .collect();
    let top = scan[scan.len() - 1];
    let mut cols: [Vec<f64>; 6] = Default::default();
    let mut solves = 0;
    let mut gap = false;
    for &e in &es {
        let c = Coefficients::new(e, set).map_err(|err| anyhow::anyhow!("{err}"))?;
        for (j, nb) in [0.12, 0.24].into_iter().enumerate() {
            let band = existence_band(c, nb, height, &scan, 1e-4)
                .map_err(|err| anyhow::anyhow!("existence map at e = {e}, nu_bar = {nb}: {err}"))?;
            match band {
                Some(b) => {
                    if b.eps_max >= top {
                        bail!(
                            "existence map at e = {e}, nu_bar = {nb}: solutions up to the top of \
                             the eps scan ({top}); the scan must be extended"
                        );
                    }
                    cols[2 * j].push(b.eps_min);
                    cols[2 * j + 1].push(b.eps_max);
                    solves += b.solves;
                    gap |= b.gap;
                }
                None => {
                    cols[2 * j].push(f64::NAN);
                    cols[2 * j + 1].push(f64::NAN);
                    solves += scan.len() as u32;
                }
            }
        }
        cols[4].push(critical_eps(&c, 1e-9));
        let min_c = (1..=90)
            .map(|k| critical_eps(&c, 0.01 * k as f64))
            .fold(f64::INFINITY, f64::min);
        cols[5].push(min_c);
    }
    Ok((es, cols, solves, gap))
}

pub(super) fn existence_map(out: &OutputDir, height: f64, set: CoefficientSet) -> Result<()> {
    let t0 = Instant::now();
    let (es, cols, solves, gap) = existence_table(height, set)?;
    println!(
        "existence map: {} e values x 2 nu_bar, {solves} steady solves, {:.2?}{}",
        es.len(),
        t0.elapsed(),
        if gap {
            " (some bands have gaps: envelope shown)"
        } else {
            ""
        }
    );
    for k in (0..es.len()).step_by(4) {
        println!(
            "  e = {:.2}: nu_bar 0.12: eps in [{:.3e}, {:.4e}]; nu_bar 0.24: [{:.3e}, {:.4e}]; \
             eps_c(0) = {:.4e}, min eps_c = {:.4e}",
            es[k], cols[0][k], cols[1][k], cols[2][k], cols[3][k], cols[4][k], cols[5][k]
        );
    }
    write_commented(
        &out.file("existence.csv")?,
        &[format!(
            "granshear steady --existence-map: {set} coefficients, height {height}"
        )],
        &[
            "e",
            "eps_min_nu0.12",
            "eps_max_nu0.12",
            "eps_min_nu0.24",
            "eps_max_nu0.24",
            "eps_c_dilute",
            "eps_c_min",
        ],
        &[
            &es, &cols[0], &cols[1], &cols[2], &cols[3], &cols[4], &cols[5],
        ],
    )?;
    let thesis = vec![0.06; es.len()];
    plot_svg(
        &out.file("existence.svg")?,
        &Plot {
            title: &format!(
                "steady solutions exist for eps_min < eps < eps_max (height {height}, {set})"
            ),
            x_label: "restitution e",
            y_label: "eps = (tau/p)^2",
            log_y: true,
        },
        &[
            Series {
                label: "eps_max, nu_bar = 0.12",
                x: &es,
                y: &cols[1],
                style: Style::LinePoints,
            },
            Series {
                label: "eps_min, nu_bar = 0.12",
                x: &es,
                y: &cols[0],
                style: Style::LinePoints,
            },
            Series {
                label: "eps_max, nu_bar = 0.24",
                x: &es,
                y: &cols[3],
                style: Style::LinePoints,
            },
            Series {
                label: "eps_min, nu_bar = 0.24",
                x: &es,
                y: &cols[2],
                style: Style::LinePoints,
            },
            Series {
                label: "min over nu of eps_c(nu)",
                x: &es,
                y: &cols[5],
                style: Style::Line,
            },
            Series {
                label: "thesis: no solution for eps > 0.06",
                x: &es,
                y: &thesis,
                style: Style::Line,
            },
        ],
    )
}

pub(super) fn bench(coeffs: Coefficients<f64>, a: &SteadyArgs) -> Result<()> {
    let nu_bar = a.nu_bar.unwrap_or(0.12);
    let p = a.p.unwrap_or(0.10);
    let tau = a.tau.unwrap_or(-0.0017);
    let prob = Couette::new(coeffs, p, tau, a.height).map_err(|e| anyhow::anyhow!("{e}"))?;
    let y = grid(a.height, 181);
    for method in [Method::Quadrature, Method::Shooting] {
        let reps = if method == Method::Quadrature {
            2000
        } else {
            50
        };
        // Warm-up, then the timed repetitions (solve with the mean constraint + 181-point fill).
        solve_on_grid(&prob, nu_bar, method, &y)?;
        let t0 = Instant::now();
        let mut sink = 0.0;
        for _ in 0..reps {
            let (sol, nu, _, _) = solve_on_grid(&prob, nu_bar, method, &y)?;
            sink += sol.profile.nu0 + nu[90];
        }
        let per = t0.elapsed() / reps;
        let t1 = Instant::now();
        let mut iters = 0;
        for _ in 0..reps {
            let sol = prob
                .solve(nu_bar, method, 1e-12)
                .map_err(|e| anyhow::anyhow!("{e}"))?;
            iters = sol.iterations;
            sink += sol.profile.nu0;
        }
        let per_solve = t1.elapsed() / reps;
        println!(
            "bench {method:?}: solve with mean constraint {per_solve:.2?} ({iters} centre values); \
             solve + 181-point fill {per:.2?} ({reps} reps; checksum {sink:.3})"
        );
    }
    let t0 = Instant::now();
    let (es, _, solves, _) = existence_table(a.height, coeffs.set())?;
    println!(
        "bench existence map: {} e x 2 nu_bar, {solves} steady solves, {:.2?}",
        es.len(),
        t0.elapsed()
    );
    Ok(())
}
