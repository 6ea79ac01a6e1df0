//! `stability channel`: finite channels, whose wavenumbers are 2 pi n / Delta.

use super::*;

pub(super) fn channel(a: &ChannelArgs) -> Result<()> {
    check_grid("e", a.e_min, a.e_max, a.points)?;
    if !(a.delta > 0.0 && a.delta.is_finite()) {
        bail!("--delta must be positive");
    }
    if a.nu0.is_empty() {
        bail!("--nu0: give at least one area fraction");
    }
    let dir = out_dir(&a.common)?;
    dir.claim(&["channel.csv", "channel.svg"])?;
    let scan =
        Scan::new(1e-3, a.ky_max, a.ky_points).map_err(|e| anyhow!("--ky-max/--ky-points: {e}"))?;
    let path = dir.file("channel.csv")?;
    let mut w = table(
        &path,
        &a.common.label(),
        &[
            "nu0",
            "e",
            "delta_c",
            "band_hi",
            "bounded_by_scan",
            "unstable_modes_at_delta",
            "delta",
        ],
    )?;
    let n_thr = threads(&a.common);
    let mut series = Vec::new();
    for &nu0 in a.nu0.iter() {
        let es: Vec<f64> = (0..a.points)
            .map(|i| centre(a.e_min, a.e_max, a.points, i))
            .collect();
        let coeffs: Vec<_> = es
            .iter()
            .map(|&e| base(nu0, e, &a.common))
            .collect::<Result<_, _>>()?;
        let rows = par_map(es.len(), n_thr, |i| {
            let (_, c) = &coeffs[i];
            let crit = critical_height(c, &scan).ok();
            let modes = channel_modes(c, a.delta, 200).ok();
            (crit, modes)
        });
        let mut pts = Vec::new();
        for (e, (crit, modes)) in es.iter().zip(rows.iter()) {
            let (dc, hi, bounded) = match crit {
                Some(cr) => (
                    cr.delta_c.map_or(String::new(), |d| format!("{d:e}")),
                    cr.bands.top().map_or(String::new(), |h| format!("{h:e}")),
                    cr.bounded_by_scan.to_string(),
                ),
                None => ("error".into(), String::new(), String::new()),
            };
            if let Some(d) = crit.as_ref().and_then(|c| c.delta_c) {
                pts.push((*e, d));
            }
            let um = modes.map_or("error".to_string(), |m| m.unstable.to_string());
            w.row([
                format!("{nu0}"),
                format!("{e:e}"),
                dc,
                hi,
                bounded,
                um,
                format!("{}", a.delta),
            ])?;
        }
        println!(
            "nu0 = {nu0}: {} of {} e values have an unstable k_x = 0 band (finite Delta_c); {} are stable at every height",
            pts.len(),
            a.points,
            a.points - pts.len()
        );
        if let (Some(first), Some(last)) = (pts.first(), pts.last()) {
            println!(
                "  Delta_c from {:.4} (e = {:.4}) to {:.4} (e = {:.4}); DEM Delta = {}",
                first.1, first.0, last.1, last.0, a.delta
            );
        }
        series.push((format!("nu0 = {nu0}"), pts));
    }
    done(w, &path)?;
    let title = format!(
        "critical channel height (k_x = 0 modes, {} L)",
        a.common.label()
    );
    let hl = format!("Delta = {}", a.delta);
    line_plot(
        &dir.file("channel.svg")?,
        &lines::Plot {
            title: &title,
            x_label: "e",
            y_label: "Delta_c",
            log_y: true,
        },
        &series,
        Some((&hl, a.delta)),
    )?;
    Ok(())
}
