//! `granshear plot RUN_DIR`: redraws the plots of a run from its files (also while it is still
//! running); what it draws is listed in [`crate::plot`].

use std::path::PathBuf;

use anyhow::Result;
use clap::Args;

/// Options of `granshear plot`.
#[derive(Debug, Args)]
pub struct PlotArgs {
    /// A run's results folder (with energy.csv, profiles.csv, dump.lammpstrj).
    #[arg(value_name = "RUN_DIR")]
    pub dir: PathBuf,
}

/// `granshear plot RUN_DIR`.
pub fn run(args: &PlotArgs) -> Result<()> {
    crate::plot::all(&args.dir)?;
    eprintln!("plots written in {}", args.dir.display());
    Ok(())
}
