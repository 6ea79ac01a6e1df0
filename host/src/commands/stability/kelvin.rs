//! `stability kelvin`: shearing (Kelvin) modes and their amplification.

use super::*;

pub(super) fn kelvin(a: &KelvinArgs) -> Result<()> {
    let (b, c) = base(a.nu0, a.e, &a.common)?;
    check_grid("k_x0", 0.0, a.kx_max, a.nx)?;
    check_grid("k_y0", -a.ky_max, a.ky_max, a.ny)?;
    let mut strains = a.strains.clone();
    if strains.is_empty() || strains.iter().any(|s| !(s.is_finite() && *s >= 0.0)) {
        bail!("--strains: need non-negative finite strains");
    }
    strains.sort_by(f64::total_cmp);
    if !(a.rtol > 0.0 && a.rtol < 1.0) {
        bail!("--rtol must lie in (0, 1)");
    }
    if b.a <= 0.0 {
        bail!("no shear (e = 1): strains are undefined");
    }
    let dir = out_dir(&a.common)?;
    dir.claim(&["kelvin.csv"])?;
    print_base(&b, &c, &a.common);
    let times: Vec<f64> = strains.iter().map(|s| s / b.a).collect();
    let opts = OdeOptions::new(a.rtol, a.rtol * 1e-2);
    let n_thr = threads(&a.common);
    let nt = times.len();
    let t0 = Instant::now();
    let per_cell = |idx: usize| {
        let (i, j) = (idx % a.nx, idx / a.nx);
        let kx0 = centre(0.0, a.kx_max, a.nx, i);
        let ky0 = centre(-a.ky_max, a.ky_max, a.ny, j);
        let mut out = vec![KelvinSample::default(); nt];
        let run = match a.method {
            KelvinMethod::Real | KelvinMethod::Segments => shearing_mode_real,
            KelvinMethod::Complex => shearing_mode,
        };
        match run(&c, kx0, ky0, &times, &mut out, &opts) {
            Ok(_) => Some(out),
            Err(_) => None,
        }
    };
    let cells = if a.method == KelvinMethod::Segments && !c.printed_advection {
        let ky0s: Vec<f64> = (0..a.ny)
            .map(|j| centre(-a.ky_max, a.ky_max, a.ny, j))
            .collect();
        let columns = par_map(a.nx, n_thr, |i| {
            let kx0 = centre(0.0, a.kx_max, a.nx, i);
            kelvin_column(&c, kx0, &ky0s, &times, &opts)
        });
        let mut cells = vec![None; a.nx * a.ny];
        for (i, col) in columns.into_iter().enumerate() {
            for j in 0..a.ny {
                let idx = i + a.nx * j;
                cells[idx] = match &col {
                    Some(col) => Some(col[j].clone()),
                    // A failed segment: this column cell by cell (each failure reported there).
                    None => per_cell(idx),
                };
            }
        }
        cells
    } else {
        par_map(a.nx * a.ny, n_thr, per_cell)
    };
    println!(
        "kelvin: {} x {} modes x {nt} strains in {:.3} s on {n_thr} threads ({:?} propagator)",
        a.nx,
        a.ny,
        t0.elapsed().as_secs_f64(),
        a.method
    );
    let failed = cells.iter().filter(|c| c.is_none()).count();
    if failed > 0 {
        eprintln!("warning: {failed} modes failed to integrate, drawn grey");
    }
    let path = dir.file("kelvin.csv")?;
    let mut w = table(
        &path,
        &a.common.label(),
        &[
            "kx0",
            "ky0",
            "strain",
            "t",
            "ky",
            "amplification",
            "density_amplification",
            "growth_over_a",
            "frozen_over_a",
        ],
    )?;
    for (idx, cell) in cells.iter().enumerate() {
        let (i, j) = (idx % a.nx, idx / a.nx);
        let kx0 = centre(0.0, a.kx_max, a.nx, i);
        let ky0 = centre(-a.ky_max, a.ky_max, a.ny, j);
        for (k, s) in strains.iter().enumerate() {
            let row = match cell {
                Some(o) => [
                    format!("{kx0:e}"),
                    format!("{ky0:e}"),
                    format!("{s}"),
                    format!("{:e}", o[k].t),
                    format!("{:e}", o[k].ky),
                    format!("{:e}", o[k].amplification),
                    format!("{:e}", o[k].density),
                    format!("{:e}", o[k].growth / b.a),
                    format!("{:e}", o[k].frozen / b.a),
                ],
                None => [
                    format!("{kx0:e}"),
                    format!("{ky0:e}"),
                    format!("{s}"),
                    String::new(),
                    String::new(),
                    String::new(),
                    String::new(),
                    String::new(),
                    String::new(),
                ],
            };
            w.row(&row)?;
        }
    }
    done(w, &path)?;
    for (k, s) in strains.iter().enumerate() {
        let pick = |f: fn(&KelvinSample<f64>) -> f64| -> Vec<f64> {
            cells
                .iter()
                .map(|c| c.as_ref().map_or(f64::NAN, |o| f(&o[k])))
                .collect()
        };
        let log_g = pick(|o| o.amplification.log10());
        let log_d = pick(|o| o.density.log10());
        let frozen = pick(|o| o.frozen);
        let frozen: Vec<f64> = frozen.iter().map(|v| v / b.a).collect();
        let top = |v: &[f64]| {
            v.iter()
                .copied()
                .filter(|v| v.is_finite())
                .fold(f64::MIN, f64::max)
        };
        let n_unst = frozen.iter().filter(|v| **v > 0.0).count();
        println!(
            "strain {s}: max amplification {:.4e}, max density amplification {:.4e}, frozen-unstable cells {n_unst} of {}",
            10f64.powf(top(&log_g)),
            10f64.powf(top(&log_d)),
            frozen.len()
        );
        for (what, vals, label) in [
            ("amplification", &log_g, "log10 G"),
            ("density", &log_d, "log10 G_nu"),
            ("frozen", &frozen, "sigma_frozen / a"),
        ] {
            let title = format!(
                "{what}, strain a t = {s}, nu0 = {}, e = {} ({})",
                a.nu0,
                a.e,
                a.common.label()
            );
            let svg = dir.file(&format!("kelvin_{what}_strain{s}.svg"))?;
            heatmap::write_svg(
                &svg,
                &Heatmap {
                    z_range: None,
                    title: &title,
                    x_label: "k_x0",
                    y_label: "k_y0",
                    z_label: label,
                    x_range: (0.0, a.kx_max),
                    y_range: (-a.ky_max, a.ky_max),
                    nx: a.nx,
                    ny: a.ny,
                    values: vals,
                    colours: ColourMap::Diverging,
                },
            )?;
            println!("wrote {}", svg.display());
        }
    }
    Ok(())
}

/// The Kelvin samples of one k_x0 column, `out[j][k]` for `k_y0 = ky0s[j]` at `times[k]`, from
/// shared segment propagators (docs/stability.md, sec. 6).
///
/// L depends on t only through `k_y(t) = k_y0 - a k_x0 t`, so the propagator of cell j up to
/// t_k is the ordered product of the propagators of the segments between consecutive points of
/// the sorted set `{k_y0_j - a k_x0 t_k}` that lie between `k_y0_j` and `k_y0_j - a k_x0 t_k`.
/// Each segment is integrated once ([`real_propagator`], same options as a whole cell; first
/// trial step the whole segment). For each sample time the windows of segments slide
/// monotonically as k_y0 falls, and their products are kept by a two-stack window: suffix
/// products of the front part, one running product of the back part; about 3 products per
/// window, each product exact up to rounding (no inverses). `None` if k_x0 a = 0 or a segment
/// fails (the caller then integrates the column cell by cell).
pub(super) fn kelvin_column(
    c: &Coefficients<f64>,
    kx0: f64,
    ky0s: &[f64],
    times: &[f64],
    opts: &OdeOptions<f64>,
) -> Option<Vec<Vec<KelvinSample<f64>>>> {
    let rate = c.a * kx0;
    if !(rate > 0.0 && rate.is_finite()) {
        return None;
    }
    let kappa = |j: usize, k: usize| ky0s[j] - rate * times[k];
    let mut points: Vec<f64> = Vec::with_capacity(ky0s.len() * times.len() + ky0s.len());
    for (j, &ky0) in ky0s.iter().enumerate() {
        points.push(ky0);
        for k in 0..times.len() {
            points.push(kappa(j, k));
        }
    }
    // Descending k_y = increasing time along every mode.
    points.sort_by(|x, y| y.total_cmp(x));
    points.dedup();
    let index = |v: f64| points.binary_search_by(|p| v.total_cmp(p)).ok();
    let mut segments: Vec<RMat4<f64>> = Vec::with_capacity(points.len().saturating_sub(1));
    for w in points.windows(2) {
        let duration = (w[0] - w[1]) / rate;
        let mut o = *opts;
        o.h_init = duration;
        segments.push(real_propagator(c, kx0, w[0], duration, &o).ok()?.0);
    }
    let identity = {
        let mut m = [[0.0; 4]; 4];
        for (d, row) in m.iter_mut().enumerate() {
            row[d] = 1.0;
        }
        m
    };
    let mut out = vec![vec![KelvinSample::default(); times.len()]; ky0s.len()];
    // Cells by decreasing k_y0: their windows move to later segments.
    let mut order: Vec<usize> = (0..ky0s.len()).collect();
    order.sort_by(|&x, &y| ky0s[y].total_cmp(&ky0s[x]));
    for k in 0..times.len() {
        let (mut lo, mut mid, mut hi) = (0usize, 0usize, 0usize);
        let mut front: Vec<RMat4<f64>> = vec![identity; segments.len()];
        let mut back = identity;
        for &j in &order {
            let (new_lo, new_hi) = (index(ky0s[j])?, index(kappa(j, k))?);
            if new_lo < lo || new_hi < hi || new_hi < new_lo {
                return None;
            }
            while hi < new_hi {
                back = rmat_mul(&segments[hi], &back);
                hi += 1;
            }
            lo = new_lo;
            if lo >= mid {
                // Rebuild the front as suffix products over [lo, hi); the back is empty.
                mid = hi;
                let mut acc = identity;
                for m in (lo..hi).rev() {
                    acc = rmat_mul(&acc, &segments[m]);
                    front[m] = acc;
                }
                back = identity;
            }
            let phi = if lo < mid {
                rmat_mul(&back, &front[lo])
            } else {
                back
            };
            out[j][k] = sample_real(c, kx0, ky0s[j], times[k], &phi).ok()?;
        }
    }
    Some(out)
}
