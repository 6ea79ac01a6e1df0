//! The `granshear` command line: runs scenes, restitution experiments, theory and stability.

mod aggregate;
mod analyse;
mod bench;
mod cli;
mod coefficients;
mod collide;
mod collide_convergence;
mod ladder;
mod limits;
mod output;
mod plot;
mod plot_stress;
mod relax;
mod reproduce;
mod run;
mod stability;
mod steady;
mod sweep;
mod threads;
mod walled;

use clap::Parser;
/// The scene files, from the library (shared with the fuzz targets).
use granshear_io::scene;

fn main() -> std::process::ExitCode {
    let cli = cli::Cli::parse();
    match cli::dispatch(cli) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(failure) => {
            eprintln!("error: {}", failure.message);
            std::process::ExitCode::from(failure.code)
        }
    }
}
