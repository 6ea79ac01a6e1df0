//! Colour-map plots of a scalar field on a regular grid, as SVG (plotters).
//!
//! The field is given row-major, `values[j * nx + i]` at `(x_i, y_j)` with cell centres
//! `x_i = x0 + (i + 1/2) (x1 - x0) / nx` (likewise y). Two colour maps:
//! [`ColourMap::Diverging`] puts white at zero, blue below and red above, each side scaled to
//! its own extreme, so that the sign (stable / unstable for a growth rate) is what the eye reads
//! first; [`ColourMap::Sequential`] runs from dark to light over [min, max]. A colour bar with
//! the scale is drawn on the right. Cells are quantised to 255 colours and runs of equal colour
//! along x are merged into one rectangle, which keeps a 256 x 256 map's SVG small.

use anyhow::{bail, Result};
use plotters::prelude::*;
use std::path::Path;

/// How values become colours.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ColourMap {
    /// White at 0, blue for negative, red for positive; each side scaled to its extreme.
    Diverging,
    /// Dark blue (min) through green to yellow (max).
    #[allow(dead_code)] // part of the general helper; no stability plot needs it yet
    Sequential,
}

/// A grid of values to draw.
#[derive(Clone, Copy, Debug)]
pub struct Heatmap<'a> {
    /// Plot title.
    pub title: &'a str,
    /// x-axis label.
    pub x_label: &'a str,
    /// y-axis label.
    pub y_label: &'a str,
    /// Colour-bar label.
    pub z_label: &'a str,
    /// x range of the grid (cell edges).
    pub x_range: (f64, f64),
    /// y range of the grid (cell edges).
    pub y_range: (f64, f64),
    /// Cells along x.
    pub nx: usize,
    /// Cells along y.
    pub ny: usize,
    /// Row-major values, `values[j * nx + i]`; non-finite values are drawn grey.
    pub values: &'a [f64],
    /// Colour map.
    pub colours: ColourMap,
    /// Fixed colour range (min, max); `None`: the finite values' extremes. A fixed range puts
    /// two maps on the same scale (values beyond it take the end colours).
    pub z_range: Option<(f64, f64)>,
}

/// Odd, so that zero maps to the exact middle level (white in the diverging map).
const LEVELS: usize = 255;

fn lerp(a: (u8, u8, u8), b: (u8, u8, u8), t: f64) -> RGBColor {
    let m = |x: u8, y: u8| (f64::from(x) + (f64::from(y) - f64::from(x)) * t).round() as u8;
    RGBColor(m(a.0, b.0), m(a.1, b.1), m(a.2, b.2))
}

/// The colour of level `q` in 0..LEVELS (for the diverging map, LEVELS/2 is zero).
fn level_colour(map: ColourMap, q: usize) -> RGBColor {
    let t = q as f64 / (LEVELS - 1) as f64;
    match map {
        ColourMap::Diverging => {
            if t < 0.5 {
                lerp((33, 102, 172), (255, 255, 255), t / 0.5)
            } else {
                lerp((255, 255, 255), (178, 24, 43), (t - 0.5) / 0.5)
            }
        }
        ColourMap::Sequential => {
            if t < 0.5 {
                lerp((68, 1, 84), (33, 145, 140), t / 0.5)
            } else {
                lerp((33, 145, 140), (253, 231, 37), (t - 0.5) / 0.5)
            }
        }
    }
}

/// The extremes used to scale the colours: (min, max) of the finite values.
fn extremes(values: &[f64]) -> (f64, f64) {
    values
        .iter()
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
            (lo.min(v), hi.max(v))
        })
}

/// The level of value `v` (None for non-finite).
fn level(map: ColourMap, v: f64, lo: f64, hi: f64) -> Option<usize> {
    if !v.is_finite() {
        return None;
    }
    let top = (LEVELS - 1) as f64;
    let t = match map {
        ColourMap::Diverging => {
            if v >= 0.0 {
                0.5 + 0.5 * if hi > 0.0 { v / hi } else { 0.0 }
            } else {
                0.5 - 0.5 * if lo < 0.0 { v / lo } else { 0.0 }
            }
        }
        ColourMap::Sequential => {
            if hi > lo {
                (v - lo) / (hi - lo)
            } else {
                0.5
            }
        }
    };
    // Zero stays exactly on the white level of the diverging map.
    Some((t.clamp(0.0, 1.0) * top).round() as usize)
}

/// Writes the map as an SVG file (900 x 700 px).
pub fn write_svg(path: &Path, map: &Heatmap<'_>) -> Result<()> {
    if map.values.len() != map.nx * map.ny || map.nx == 0 || map.ny == 0 {
        bail!(
            "internal: heatmap {}: {} values for a {} x {} grid",
            path.display(),
            map.values.len(),
            map.nx,
            map.ny
        );
    }
    let ctx = |e: &dyn std::fmt::Display| anyhow::anyhow!("plot {}: {e}", path.display());
    let root = SVGBackend::new(path, (900, 700)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| ctx(&e))?;
    let (main, bar) = root.split_horizontally(760);
    let (lo, hi) = map.z_range.unwrap_or_else(|| extremes(map.values));
    let (x0, x1) = map.x_range;
    let (y0, y1) = map.y_range;
    let mut chart = ChartBuilder::on(&main)
        .caption(map.title, ("sans-serif", 20))
        .margin(10)
        .x_label_area_size(45)
        .y_label_area_size(65)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(|e| ctx(&e))?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc(map.x_label)
        .y_desc(map.y_label)
        .draw()
        .map_err(|e| ctx(&e))?;
    let dx = (x1 - x0) / map.nx as f64;
    let dy = (y1 - y0) / map.ny as f64;
    let mut rects = Vec::new();
    for j in 0..map.ny {
        let row = &map.values[j * map.nx..(j + 1) * map.nx];
        let mut i = 0;
        while i < map.nx {
            let q = level(map.colours, row[i], lo, hi);
            let mut end = i + 1;
            while end < map.nx && level(map.colours, row[end], lo, hi) == q {
                end += 1;
            }
            let colour = q.map_or(RGBColor(160, 160, 160), |q| level_colour(map.colours, q));
            let (xa, xb) = (x0 + i as f64 * dx, x0 + end as f64 * dx);
            let (ya, yb) = (y0 + j as f64 * dy, y0 + (j + 1) as f64 * dy);
            rects.push(Rectangle::new([(xa, ya), (xb, yb)], colour.filled()));
            i = end;
        }
    }
    chart.draw_series(rects).map_err(|e| ctx(&e))?;
    // Colour bar: LEVELS bands from lo to hi (diverging: lo..0..hi, each half its own scale).
    let (blo, bhi) = if lo.is_finite() { (lo, hi) } else { (0.0, 1.0) };
    let (bhi, blo) = if bhi > blo {
        (bhi, blo)
    } else {
        (blo + 1.0, blo)
    };
    let mut cb = ChartBuilder::on(&bar)
        .margin_top(40)
        .margin_bottom(55)
        .margin_right(5)
        .y_label_area_size(60)
        .caption(map.z_label, ("sans-serif", 14))
        .build_cartesian_2d(0.0..1.0, 0.0..1.0)
        .map_err(|e| ctx(&e))?;
    let value_at = |s: f64| match map.colours {
        ColourMap::Diverging => {
            let zero = if blo < 0.0 && bhi > 0.0 {
                -blo / (bhi - blo)
            } else if bhi <= 0.0 {
                1.0
            } else {
                0.0
            };
            if s <= zero {
                if zero > 0.0 {
                    blo * (1.0 - s / zero)
                } else {
                    0.0
                }
            } else if zero < 1.0 {
                bhi * (s - zero) / (1.0 - zero)
            } else {
                0.0
            }
        }
        ColourMap::Sequential => blo + (bhi - blo) * s,
    };
    let bands = 128;
    cb.draw_series((0..bands).map(|b| {
        let s0 = b as f64 / bands as f64;
        let s1 = (b + 1) as f64 / bands as f64;
        let v = value_at((s0 + s1) / 2.0);
        let q = level(map.colours, v, blo, bhi).unwrap_or(0);
        Rectangle::new(
            [(0.0, s0), (1.0, s1)],
            level_colour(map.colours, q).filled(),
        )
    }))
    .map_err(|e| ctx(&e))?;
    cb.configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .y_labels(7)
        .y_label_formatter(&|s| format!("{:.2e}", value_at(*s)))
        .draw()
        .map_err(|e| ctx(&e))?;
    root.present().map_err(|e| ctx(&e))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zero_is_white_in_the_diverging_map() {
        let q = level(ColourMap::Diverging, 0.0, -3.0, 1.0).unwrap();
        assert_eq!(
            level_colour(ColourMap::Diverging, q),
            RGBColor(255, 255, 255)
        );
        assert_eq!(
            level(ColourMap::Diverging, 1.0, -3.0, 1.0),
            Some(LEVELS - 1)
        );
        assert_eq!(level(ColourMap::Diverging, -3.0, -3.0, 1.0), Some(0));
        assert_eq!(level(ColourMap::Diverging, f64::NAN, -3.0, 1.0), None);
    }

    #[test]
    fn writes_an_svg_and_rejects_a_wrong_size() {
        let dir = std::env::temp_dir().join(format!("granshear-heatmap-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("m.svg");
        let values: Vec<f64> = (0..12).map(|k| k as f64 - 5.0).collect();
        let mut map = Heatmap {
            z_range: None,
            title: "t",
            x_label: "x",
            y_label: "y",
            z_label: "z",
            x_range: (0.0, 1.0),
            y_range: (0.0, 2.0),
            nx: 4,
            ny: 3,
            values: &values,
            colours: ColourMap::Diverging,
        };
        write_svg(&path, &map).unwrap();
        let svg = std::fs::read_to_string(&path).unwrap();
        assert!(svg.contains("<svg") && svg.contains("<rect"));
        map.nx = 5;
        assert!(write_svg(&path, &map).is_err());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
