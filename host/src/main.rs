//! The `granshear` command line: runs scenes, restitution experiments, theory and stability.

mod analyse;
mod cli;
mod commands;
mod output;
mod plot;
mod threads;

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
