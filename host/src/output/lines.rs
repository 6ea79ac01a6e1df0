//! x-y plots as SVG: any number of series, each drawn as a line, as points, or both.

use anyhow::{bail, Result};
use plotters::prelude::*;
use std::path::Path;

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Style {
    /// A polyline through the points in order.
    Line,
    /// A small filled circle per point.
    Points,
    /// Both.
    LinePoints,
}

/// One data series.
#[derive(Debug, Clone, Copy)]
pub struct Series<'a> {
    /// Legend text.
    pub label: &'a str,
    /// x values.
    pub x: &'a [f64],
    /// y values (same length as x).
    pub y: &'a [f64],
    /// Drawing style.
    pub style: Style,
}

/// A shaded band (an error band) between `lo` and `hi` over `x`, drawn under the series of the
/// same index in its colour.
#[derive(Debug, Clone, Copy)]
pub struct Band<'a> {
    /// x values.
    pub x: &'a [f64],
    /// Lower edge (same length as x).
    pub lo: &'a [f64],
    /// Upper edge (same length as x).
    pub hi: &'a [f64],
}

/// Titles and axis labels of a plot.
#[derive(Debug, Clone, Copy)]
pub struct Plot<'a> {
    /// Caption above the plot.
    pub title: &'a str,
    /// x-axis label.
    pub x_label: &'a str,
    /// y-axis label.
    pub y_label: &'a str,
    /// Logarithmic y axis.
    pub log_y: bool,
}

const COLORS: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(23, 190, 207),
];

fn range(vals: impl Iterator<Item = f64>, log: bool) -> Option<(f64, f64)> {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in vals.filter(|v| v.is_finite() && (!log || *v > 0.0)) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if lo > hi {
        return None;
    }
    if log {
        return Some((lo / 1.2, hi * 1.2));
    }
    let pad = if hi > lo {
        0.05 * (hi - lo)
    } else {
        0.5 * lo.abs().max(1e-12)
    };
    Some((lo - pad, hi + pad))
}

/// A compact tick label: plain for moderate magnitudes, scientific otherwise.
fn tick(v: f64) -> String {
    let a = v.abs();
    // Ticks at a rounded zero (e.g. -1.1e-16) read as 0.
    if a < 1e-12 {
        "0".into()
    } else if !(1e-3..1e4).contains(&a) {
        let s = format!("{v:.1e}");
        s.replace(".0e", "e")
    } else {
        let s = format!("{v:.4}");
        let s = s.trim_end_matches('0').trim_end_matches('.');
        s.to_string()
    }
}

/// Draws `series` into an SVG file at `path` (800 x 560 px).
pub fn plot_svg(path: &Path, plot: &Plot<'_>, series: &[Series<'_>]) -> Result<()> {
    plot_bands_svg(path, plot, &[], series)
}

/// Draws `series` over the shaded `bands` (band i in series i's colour) into an SVG file.
pub fn plot_bands_svg(
    path: &Path,
    plot: &Plot<'_>,
    bands: &[Band<'_>],
    series: &[Series<'_>],
) -> Result<()> {
    for b in bands {
        if b.x.len() != b.lo.len() || b.x.len() != b.hi.len() {
            bail!(
                "internal: a band of {} x values has edges of {} and {}",
                b.x.len(),
                b.lo.len(),
                b.hi.len()
            );
        }
    }
    for s in series {
        if s.x.len() != s.y.len() {
            bail!(
                "internal: series '{}' has {} x and {} y values",
                s.label,
                s.x.len(),
                s.y.len()
            );
        }
    }
    let Some(xr) = range(series.iter().flat_map(|s| s.x.iter().copied()), false) else {
        bail!("plot {}: no finite data", path.display());
    };
    let band_y = bands.iter().flat_map(|b| b.lo.iter().chain(b.hi).copied());
    let Some(yr) = range(
        series
            .iter()
            .flat_map(|s| s.y.iter().copied())
            .chain(band_y),
        plot.log_y,
    ) else {
        bail!("plot {}: no finite data", path.display());
    };
    let root = SVGBackend::new(path, (800, 560)).into_drawing_area();
    let err = |e: &dyn std::fmt::Display| anyhow::anyhow!("plot {}: {e}", path.display());
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let mut builder = ChartBuilder::on(&root);
    builder
        .caption(plot.title, ("sans-serif", 22))
        .margin(12)
        .x_label_area_size(44)
        .y_label_area_size(70);
    macro_rules! draw {
        ($chart:expr) => {{
            let mut chart = $chart;
            chart
                .configure_mesh()
                .x_desc(plot.x_label)
                .y_desc(plot.y_label)
                .y_label_formatter(&|v: &f64| tick(*v))
                .x_label_formatter(&|v: &f64| tick(*v))
                .draw()
                .map_err(|e| err(&e))?;
            for (i, b) in bands.iter().enumerate() {
                let c = COLORS[i % COLORS.len()];
                let ok = |y: f64| y.is_finite() && (!plot.log_y || y > 0.0);
                let edge: Vec<(f64, f64)> = (0..b.x.len())
                    .filter(|&k| b.x[k].is_finite() && ok(b.lo[k]) && ok(b.hi[k]))
                    .map(|k| (b.x[k], b.lo[k]))
                    .chain(
                        (0..b.x.len())
                            .rev()
                            .filter(|&k| b.x[k].is_finite() && ok(b.lo[k]) && ok(b.hi[k]))
                            .map(|k| (b.x[k], b.hi[k])),
                    )
                    .collect();
                if edge.len() >= 3 {
                    chart
                        .draw_series(std::iter::once(Polygon::new(edge, c.mix(0.25).filled())))
                        .map_err(|e| err(&e))?;
                }
            }
            for (i, s) in series.iter().enumerate() {
                let c = COLORS[i % COLORS.len()];
                let pts: Vec<(f64, f64)> = s
                    .x
                    .iter()
                    .zip(s.y.iter())
                    .map(|(a, b)| (*a, *b))
                    .filter(|(a, b)| a.is_finite() && b.is_finite() && (!plot.log_y || *b > 0.0))
                    .collect();
                if matches!(s.style, Style::Line | Style::LinePoints) {
                    chart
                        .draw_series(LineSeries::new(pts.iter().copied(), c.stroke_width(2)))
                        .map_err(|e| err(&e))?
                        .label(s.label)
                        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c));
                }
                if matches!(s.style, Style::Points | Style::LinePoints) {
                    let ann = chart
                        .draw_series(pts.iter().map(|p| Circle::new(*p, 2, c.filled())))
                        .map_err(|e| err(&e))?;
                    if s.style == Style::Points {
                        ann.label(s.label)
                            .legend(move |(x, y)| Circle::new((x + 10, y), 3, c.filled()));
                    }
                }
            }
            chart
                .configure_series_labels()
                .background_style(WHITE.mix(0.8))
                .border_style(BLACK)
                .draw()
                .map_err(|e| err(&e))?;
        }};
    }
    if plot.log_y {
        draw!(builder
            .build_cartesian_2d(xr.0..xr.1, (yr.0..yr.1).log_scale())
            .map_err(|e| err(&e))?);
    } else {
        draw!(builder
            .build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)
            .map_err(|e| err(&e))?);
    }
    root.present().map_err(|e| err(&e))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_an_svg_with_lines_and_points() {
        let p = std::env::temp_dir().join(format!("granshear-lines-{}.svg", std::process::id()));
        let x = [0.0, 1.0, 2.0];
        let y = [1.0, 0.5, 2.0];
        plot_svg(
            &p,
            &Plot {
                title: "t",
                x_label: "x",
                y_label: "y",
                log_y: false,
            },
            &[
                Series {
                    label: "a",
                    x: &x,
                    y: &y,
                    style: Style::Line,
                },
                Series {
                    label: "b",
                    x: &x,
                    y: &y,
                    style: Style::Points,
                },
            ],
        )
        .unwrap();
        let s = std::fs::read_to_string(&p).unwrap();
        assert!(s.contains("<svg") && s.contains("polyline"));
        std::fs::remove_file(&p).unwrap();
    }
}
