//! `stability dispersion`: the eigenvalues against k_y at one base state.

use super::*;

pub(super) fn dispersion(a: &DispersionArgs) -> Result<()> {
    let (b, c) = base(a.nu0, a.e, &a.common)?;
    let dir = out_dir(&a.common)?;
    dir.claim(&["dispersion.csv", "dispersion_re.svg", "dispersion_im.svg"])?;
    let scan = Scan::new(a.ky_min, a.ky_max, a.points)
        .map_err(|e| anyhow!("--ky-min/--ky-max/--points: {e}"))?;
    print_base(&b, &c, &a.common);
    let path = dir.file("dispersion.csv")?;
    let mut w = table(
        &path,
        &a.common.label(),
        &[
            "kx", "ky", "re1", "im1", "re2", "im2", "re3", "im3", "re4", "im4",
        ],
    )?;
    let mut re: [Vec<(f64, f64)>; 4] = Default::default();
    let mut im: [Vec<(f64, f64)>; 4] = Default::default();
    let mut worst = 0.0f64;
    for i in 0..scan.points() {
        let ky = scan.k(i);
        let s = spectrum(&c, a.kx, ky).map_err(|e| anyhow!("eigenvalues at k_y = {ky}: {e}"))?;
        worst = worst.max(s.residual);
        let mut row = vec![format!("{:e}", a.kx), format!("{ky:e}")];
        for (m, v) in s.values.iter().enumerate() {
            row.push(format!("{:e}", v.re));
            row.push(format!("{:e}", v.im));
            re[m].push((ky, v.re));
            im[m].push((ky, v.im));
        }
        w.row(&row)?;
    }
    done(w, &path)?;
    println!("largest characteristic-polynomial residual: {worst:.2e}");
    let bands = unstable_bands(&c, a.kx, &scan).map_err(|e| anyhow!("band scan: {e}"))?;
    let peak = most_unstable(&c, a.kx, &scan).map_err(|e| anyhow!("peak search: {e}"))?;
    println!("unstable k_y bands: {}", fmt_bands(&bands));
    println!(
        "largest growth rate {:.6e} (= {:.6e} a) at k_y = {:.6}{}",
        peak.growth,
        peak.growth / b.a,
        peak.ky,
        if peak.at_edge { " (scan edge)" } else { "" }
    );
    let title = |what: &str| {
        format!(
            "{what} of the four modes, nu0 = {}, e = {}, kx = {} ({})",
            a.nu0,
            a.e,
            a.kx,
            a.common.label()
        )
    };
    let mk = |v: &[Vec<(f64, f64)>; 4]| -> Vec<Series> {
        (0..4)
            .map(|m| (format!("mode {}", m + 1), v[m].clone()))
            .collect()
    };
    let (t_re, t_im) = (title("Re sigma"), title("Im sigma"));
    let plot = |title, y_label| lines::Plot {
        title,
        x_label: "k_y",
        y_label,
        log_y: false,
    };
    line_plot(
        &dir.file("dispersion_re.svg")?,
        &plot(&t_re, "Re sigma"),
        &mk(&re),
        Some(("0", 0.0)),
    )?;
    line_plot(
        &dir.file("dispersion_im.svg")?,
        &plot(&t_im, "Im sigma"),
        &mk(&im),
        None,
    )?;
    Ok(())
}
