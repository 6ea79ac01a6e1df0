//! The `granshear` command line: runs scenes, restitution experiments, theory and stability.

mod aggregate;
mod analyse;
mod bench;
mod cli;
mod coefficients;
mod collide;
mod ladder;
mod output;
mod plot;
mod plot_stress;
mod relax;
mod run;
mod scene;
mod stability;
mod steady;
mod sweep;
mod threads;
mod walled;

use clap::Parser;

fn main() -> std::process::ExitCode {
    let cli = cli::Cli::parse();
    match cli::dispatch(cli) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(err) => {
            eprintln!("error: {err}");
            std::process::ExitCode::FAILURE
        }
    }
}
