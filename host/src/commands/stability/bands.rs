//! `stability band-e`, `band-nu` and `map`: maps of the growth rate and the unstable bands.

use super::*;

/// A (parameter, k_y) map of sigma_1 / a plus per-column band edges; `make` builds the
/// coefficients for the column parameter.
#[allow(clippy::too_many_arguments)]
pub(super) fn band_map<F>(
    name: &str,
    par_name: &str,
    par: (f64, f64, usize),
    ky: &KyGrid,
    common: &Common,
    title: &str,
    make: F,
) -> Result<()>
where
    F: Fn(f64) -> Result<(BaseState<f64>, Coefficients<f64>)> + Sync,
{
    let (p0, p1, nx) = par;
    check_grid(par_name, p0, p1, nx)?;
    check_grid("k_y", ky.ky_min, ky.ky_max, ky.ny)?;
    if ky.ky_min < 0.0 {
        bail!("--ky-min must be >= 0");
    }
    let dir = out_dir(common)?;
    let names = [
        format!("{name}.csv"),
        format!("{name}_edges.csv"),
        format!("{name}.svg"),
    ];
    dir.claim(&names.iter().map(String::as_str).collect::<Vec<_>>())?;
    // Validate every column's base state once, before the threads start.
    let cols: Vec<(BaseState<f64>, Coefficients<f64>)> = (0..nx)
        .map(|i| make(centre(p0, p1, nx, i)))
        .collect::<Result<_, _>>()?;
    let n_thr = threads(common);
    let t0 = Instant::now();
    let vals = par_map(nx * ky.ny, n_thr, |idx| {
        let (i, j) = (idx % nx, idx / nx);
        let (b, c) = &cols[i];
        let k = centre(ky.ky_min, ky.ky_max, ky.ny, j);
        growth(c, 0.0, k).map_or(f64::NAN, |g| g / b.a)
    });
    let elapsed = t0.elapsed().as_secs_f64();
    println!(
        "{name}: {} x {} cells in {elapsed:.3} s on {n_thr} threads",
        nx, ky.ny
    );
    let failed = vals.iter().filter(|v| !v.is_finite()).count();
    if failed > 0 {
        eprintln!("warning: {failed} cells failed (eigenvalue error), drawn grey");
    }
    let path = dir.file(&format!("{name}.csv"))?;
    let mut w = table(&path, &common.label(), &[par_name, "ky", "growth_over_a"])?;
    for (idx, v) in vals.iter().enumerate() {
        let (i, j) = (idx % nx, idx / nx);
        w.row([
            format!("{:e}", centre(p0, p1, nx, i)),
            format!("{:e}", centre(ky.ky_min, ky.ky_max, ky.ny, j)),
            format!("{v:e}"),
        ])?;
    }
    done(w, &path)?;
    // Band edges per column, refined by bisection (kernel), on threads as well.
    let scan = Scan::new(ky.ky_min.max(1e-3), ky.ky_max, (ky.ny as u32).max(2))
        .map_err(|e| anyhow!("k_y grid: {e}"))?;
    let edges = par_map(nx, n_thr, |i| {
        let (b, c) = &cols[i];
        let bands = unstable_bands(c, 0.0, &scan).ok();
        let peak = most_unstable(c, 0.0, &scan).ok();
        (bands, peak, b.a)
    });
    let path = dir.file(&format!("{name}_edges.csv"))?;
    let mut w = table(
        &path,
        &common.label(),
        &[
            par_name,
            "bands",
            "band_lo",
            "band_hi",
            "open_hi",
            "peak_ky",
            "peak_growth_over_a",
        ],
    )?;
    for (i, (bands, peak, a)) in edges.iter().enumerate() {
        let (nb, lo, hi, open) = match bands {
            Some(b) if !b.bands.is_empty() => {
                let first = b.bands[0];
                let last = b.bands[b.bands.len() - 1];
                (
                    b.bands.len().to_string(),
                    format!("{:e}", first.lo),
                    format!("{:e}", last.hi),
                    last.open_hi.to_string(),
                )
            }
            Some(_) => ("0".into(), String::new(), String::new(), String::new()),
            None => ("error".into(), String::new(), String::new(), String::new()),
        };
        let (pk, pg) = peak.map_or((String::new(), String::new()), |p| {
            (format!("{:e}", p.ky), format!("{:e}", p.growth / a))
        });
        w.row([
            format!("{:e}", centre(p0, p1, nx, i)),
            nb,
            lo,
            hi,
            open,
            pk,
            pg,
        ])?;
    }
    done(w, &path)?;
    let svg = dir.file(&format!("{name}.svg"))?;
    heatmap::write_svg(
        &svg,
        &Heatmap {
            z_range: None,
            title,
            x_label: par_name,
            y_label: "k_y",
            z_label: "sigma_1 / a",
            x_range: (p0, p1),
            y_range: (ky.ky_min, ky.ky_max),
            nx,
            ny: ky.ny,
            values: &vals,
            colours: ColourMap::Diverging,
        },
    )?;
    println!("wrote {}", svg.display());
    Ok(())
}

pub(super) fn band_e(a: &BandEArgs) -> Result<()> {
    let title = format!(
        "largest growth rate / a over (e, k_y), nu0 = {} ({})",
        a.nu0,
        a.common.label()
    );
    band_map(
        "band_e",
        "e",
        (a.e_min, a.e_max, a.nx),
        &a.ky,
        &a.common,
        &title,
        |e| base(a.nu0, e, &a.common),
    )
}

pub(super) fn band_nu(a: &BandNuArgs) -> Result<()> {
    let title = format!(
        "largest growth rate / a over (nu0, k_y), e = {} ({})",
        a.e,
        a.common.label()
    );
    band_map(
        "band_nu",
        "nu0",
        (a.nu_min, a.nu_max, a.nx),
        &a.ky,
        &a.common,
        &title,
        |nu| base(nu, a.e, &a.common),
    )
}

pub(super) fn map(a: &MapArgs) -> Result<()> {
    check_grid("e", a.e_min, a.e_max, a.nx)?;
    check_grid("nu0", a.nu_min, a.nu_max, a.ny)?;
    let dir = out_dir(&a.common)?;
    dir.claim(&["map_e_nu.csv", "map_e_nu.svg"])?;
    let mut cells = Vec::with_capacity(a.nx * a.ny);
    for j in 0..a.ny {
        for i in 0..a.nx {
            cells.push(base(
                centre(a.nu_min, a.nu_max, a.ny, j),
                centre(a.e_min, a.e_max, a.nx, i),
                &a.common,
            )?);
        }
    }
    let n_thr = threads(&a.common);
    let t0 = Instant::now();
    let vals = par_map(cells.len(), n_thr, |idx| {
        let (b, c) = &cells[idx];
        growth(c, 0.0, a.ky).map_or(f64::NAN, |g| g / b.a)
    });
    println!(
        "map: {} x {} cells in {:.3} s on {n_thr} threads",
        a.nx,
        a.ny,
        t0.elapsed().as_secs_f64()
    );
    let unstable = vals.iter().filter(|v| **v > 0.0).count();
    println!(
        "unstable cells at k_y = {}: {unstable} of {}",
        a.ky,
        vals.len()
    );
    let path = dir.file("map_e_nu.csv")?;
    let mut w = table(
        &path,
        &a.common.label(),
        &["e", "nu0", "ky", "growth_over_a"],
    )?;
    for (idx, v) in vals.iter().enumerate() {
        let (i, j) = (idx % a.nx, idx / a.nx);
        w.row([
            format!("{:e}", centre(a.e_min, a.e_max, a.nx, i)),
            format!("{:e}", centre(a.nu_min, a.nu_max, a.ny, j)),
            format!("{:e}", a.ky),
            format!("{v:e}"),
        ])?;
    }
    done(w, &path)?;
    let title = format!(
        "largest growth rate / a over (e, nu0), k_y = {} ({})",
        a.ky,
        a.common.label()
    );
    let svg = dir.file("map_e_nu.svg")?;
    heatmap::write_svg(
        &svg,
        &Heatmap {
            z_range: None,
            title: &title,
            x_label: "e",
            y_label: "nu0",
            z_label: "sigma_1 / a",
            x_range: (a.e_min, a.e_max),
            y_range: (a.nu_min, a.nu_max),
            nx: a.nx,
            ny: a.ny,
            values: &vals,
            colours: ColourMap::Diverging,
        },
    )?;
    println!("wrote {}", svg.display());
    Ok(())
}
