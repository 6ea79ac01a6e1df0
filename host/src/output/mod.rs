//! Shared output helpers of the host: result folders, CSV tables and x-y plots.
//!
//! - [`dir`]: an output folder that refuses to overwrite existing results unless forced.
//! - [`table`]: CSV columns in and out (the `csv` crate), with errors naming file, line, column.
//! - [`lines`]: x-y plots (lines and points) as SVG (the `plotters` crate).

pub mod dir;
pub mod lines;
pub mod table;
