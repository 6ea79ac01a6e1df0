//! Shared output helpers of the host: result folders, CSV tables and x-y plots.
//!
//! - [`checkpoint`]: the complete simulation state in a postcard file, for restarts.
//! - [`columns`]: the columns of the CSV files a run writes.
//! - [`dir`]: an output folder that refuses to overwrite existing results unless forced.
//! - [`table`]: CSV columns in and out (the `csv` crate), with errors naming file, line, column.
//! - [`lines`]: x-y plots (lines and points) as SVG (the `plotters` crate).
//! - [`heatmap`]: colour maps of a scalar on a regular grid as SVG (diverging around zero, or
//!   sequential), with a colour bar.
//! - [`dump`]: particle dumps in LAMMPS text format (OVITO, ParaView), written and read back.
//! - [`spacetime`]: space-time maps f(y, t) of binned profiles (thesis figs. 4.5-4.10).
//! - [`snapshot`]: pictures of the discs of a dump frame (thesis fig. 4.2).

pub use granshear_io::output::checkpoint;
pub mod columns;
pub mod dir;
pub mod dump;
pub mod heatmap;
pub mod lines;
pub mod snapshot;
pub mod spacetime;
pub mod table;
