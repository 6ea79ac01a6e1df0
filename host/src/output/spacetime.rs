//! Space-time maps of a binned profile: a field f(y, t) drawn with time along x and the slab
//! position y along y (thesis figs. 4.5-4.10), on the shared [`heatmap`](super::heatmap) helper.
//!
//! The input is the long table of profiles.csv: one row per (interval, slab), the intervals in
//! time order and the slabs in y order within each. Intervals are assumed equally long (the run
//! writes them so); the map's time cells are centred on the rows' t.

use anyhow::{bail, Result};
use std::path::Path;

use super::heatmap::{self, ColourMap, Heatmap};

/// A field on the (t, y) grid.
#[derive(Clone, Debug, PartialEq)]
pub struct Grid {
    /// Interval times (one per column).
    pub t: Vec<f64>,
    /// Slab centres (one per row).
    pub y: Vec<f64>,
    /// Values, `values[j * t.len() + i]` at (t_i, y_j).
    pub values: Vec<f64>,
}

/// Rearranges the long columns (t, y, value) of profiles.csv into a grid.
pub fn grid(t: &[f64], y: &[f64], v: &[f64]) -> Result<Grid> {
    let n = t.len();
    if y.len() != n || v.len() != n || n == 0 {
        bail!("space-time map: columns of unequal or zero length");
    }
    let slabs = t.iter().take_while(|&&ti| ti == t[0]).count();
    if !n.is_multiple_of(slabs) {
        bail!("space-time map: {n} rows are not a whole number of {slabs}-slab intervals");
    }
    let nt = n / slabs;
    let mut values = vec![0.0; n];
    for i in 0..nt {
        for j in 0..slabs {
            values[j * nt + i] = v[i * slabs + j];
        }
    }
    Ok(Grid {
        t: (0..nt).map(|i| t[i * slabs]).collect(),
        y: y[..slabs].to_vec(),
        values,
    })
}

impl Grid {
    /// The (min, max) of the finite values.
    pub fn extremes(&self) -> (f64, f64) {
        self.values
            .iter()
            .filter(|v| v.is_finite())
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
                (lo.min(v), hi.max(v))
            })
    }

    /// Averages groups of consecutive intervals so that at most `max_cols` columns remain (the
    /// last group may be shorter); non-finite values are left out of the averages. Keeps a map
    /// of thousands of intervals readable and its SVG small.
    pub fn coarsen(&self, max_cols: usize) -> Grid {
        let nt = self.t.len();
        let k = nt.div_ceil(max_cols.max(1)).max(1);
        if k == 1 {
            return self.clone();
        }
        let nc = nt.div_ceil(k);
        let mean = |it: &mut dyn Iterator<Item = f64>| {
            let (mut s, mut n) = (0.0, 0usize);
            for v in it.filter(|v| v.is_finite()) {
                s += v;
                n += 1;
            }
            if n > 0 {
                s / n as f64
            } else {
                f64::NAN
            }
        };
        let t = (0..nc)
            .map(|c| mean(&mut self.t[c * k..((c + 1) * k).min(nt)].iter().copied()))
            .collect();
        let mut values = Vec::with_capacity(nc * self.y.len());
        for j in 0..self.y.len() {
            let row = &self.values[j * nt..(j + 1) * nt];
            for c in 0..nc {
                values.push(mean(&mut row[c * k..((c + 1) * k).min(nt)].iter().copied()));
            }
        }
        Grid {
            t,
            y: self.y.clone(),
            values,
        }
    }
}

/// Draws the grid as an SVG map; `diverging` puts white at zero (signed fields).
pub fn write_svg(path: &Path, g: &Grid, title: &str, z_label: &str, diverging: bool) -> Result<()> {
    write_svg_scaled(path, g, title, z_label, diverging, None)
}

/// As [`write_svg`] with a fixed colour range (to draw two maps on one scale).
pub fn write_svg_scaled(
    path: &Path,
    g: &Grid,
    title: &str,
    z_label: &str,
    diverging: bool,
    z_range: Option<(f64, f64)>,
) -> Result<()> {
    let (nt, ny) = (g.t.len(), g.y.len());
    let half = |v: &[f64]| {
        if v.len() > 1 {
            0.5 * (v[1] - v[0])
        } else {
            0.5
        }
    };
    let (ht, hy) = (half(&g.t), half(&g.y));
    heatmap::write_svg(
        path,
        &Heatmap {
            title,
            x_label: "t",
            y_label: "y",
            z_label,
            x_range: (g.t[0] - ht, g.t[nt - 1] + ht),
            y_range: (g.y[0] - hy, g.y[ny - 1] + hy),
            nx: nt,
            ny,
            values: &g.values,
            colours: if diverging {
                ColourMap::Diverging
            } else {
                ColourMap::Sequential
            },
            z_range,
        },
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn long_table_to_grid() {
        // two intervals of three slabs
        let t = [1.0, 1.0, 1.0, 3.0, 3.0, 3.0];
        let y = [-1.0, 0.0, 1.0, -1.0, 0.0, 1.0];
        let v = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
        let g = grid(&t, &y, &v).unwrap();
        assert_eq!(g.t, vec![1.0, 3.0]);
        assert_eq!(g.y, vec![-1.0, 0.0, 1.0]);
        assert_eq!(g.values, vec![1.0, 4.0, 2.0, 5.0, 3.0, 6.0]);
        assert!(grid(&t[..5], &y[..5], &v[..5]).is_err());
        let c = g.coarsen(1);
        assert_eq!(c.t, vec![2.0]);
        assert_eq!(c.values, vec![2.5, 3.5, 4.5]);
        assert_eq!(g.coarsen(5), g);
    }
}
