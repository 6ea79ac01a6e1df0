//! Particle snapshots (thesis fig. 4.2): every disc of a dump frame drawn to scale as a filled
//! circle, free discs blue and wall discs grey, so that clusters read as dark bands.

use anyhow::Result;
use plotters::prelude::*;
use std::path::Path;

use super::dump::Frame;

/// Draws `frame` into an SVG at `path` (the box at about 4 px per diameter for W = 180).
pub fn write_svg(path: &Path, frame: &Frame, title: &str) -> Result<()> {
    let err = |e: &dyn std::fmt::Display| anyhow::anyhow!("plot {}: {e}", path.display());
    let (w, h) = (frame.width, frame.height + frame.diameter);
    let plot_px = 720.0;
    let scale = plot_px / w.max(h);
    let (pw, ph) = ((w * scale) as u32 + 90, (h * scale) as u32 + 80);
    let root = SVGBackend::new(path, (pw, ph)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 18))
        .margin(8)
        .x_label_area_size(30)
        .y_label_area_size(45)
        .build_cartesian_2d(0.0..w, -0.5 * h..0.5 * h)
        .map_err(|e| err(&e))?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc("x")
        .y_desc("y")
        .draw()
        .map_err(|e| err(&e))?;
    let r_px = (0.5 * frame.diameter * scale).max(1.0) as i32;
    let free = RGBColor(31, 80, 180);
    let wall = RGBColor(150, 150, 150);
    chart
        .draw_series(frame.discs.iter().map(|d| {
            let c = if d.kind == 2 { wall } else { free };
            Circle::new((d.pos[0], d.pos[1]), r_px, c.filled())
        }))
        .map_err(|e| err(&e))?;
    root.present().map_err(|e| err(&e))?;
    Ok(())
}
