//! Command-line interface: one subcommand per job, each in its own module.

pub mod coefficients;
pub mod limits;

use clap::{Parser, Subcommand};

use crate::commands::bench;

/// granshear: simulate and understand sheared granular gases.
#[derive(Debug, Parser)]
#[command(version, about)]
pub struct Cli {
    /// What to do; without a subcommand, runs the default scene.
    #[command(subcommand)]
    pub command: Option<Command>,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Run a scene file: progress on the terminal, results (scene.toml, energy.csv,
    /// profiles.csv, dump.lammpstrj, plots) in a folder.
    #[command(allow_negative_numbers = true)]
    Run(crate::commands::run::RunArgs),
    /// Redraw the plots of a run (also while it is still running) from its files.
    #[command(allow_negative_numbers = true)]
    Plot(crate::commands::plot::PlotArgs),
    /// Measure particle-steps per second on the thesis scene (single thread).
    #[command(allow_negative_numbers = true)]
    Bench(bench::BenchArgs),
    /// Restitution of the contact law: e, beta_0, Walton's line against two-body DEM collisions
    /// (thesis ch. 3, fig. 3.3). Writes collide.csv (cot_gamma, beta_sim, beta_theory, beta_walton, e_sim,
    /// e_theory, slid = fraction of the contact's steps that slid) and beta.svg.
    #[command(allow_negative_numbers = true)]
    Collide(crate::commands::collide::CollideArgs),
    /// Steady plane Couette flow from kinetic theory (thesis ch. 6), optionally fitted to a run.
    #[command(allow_negative_numbers = true)]
    Steady(crate::commands::steady::SteadyArgs),
    /// Linear stability of uniform shear (thesis ch. 7): dispersion, band maps, Kelvin modes,
    /// channel heights.
    #[command(allow_negative_numbers = true)]
    Stability(crate::commands::stability::StabilityArgs),
    /// The 1D time-dependent hydrodynamics with Johnson-Jackson walls (thesis ch. 8), from a
    /// uniform gas or a DEM run's profiles; with --compare, beside the DEM.
    #[command(allow_negative_numbers = true)]
    Relax(crate::commands::relax::RelaxArgs),
    /// The steady shear cell predicted by the theory with Johnson-Jackson walls (nothing
    /// fitted), from a DEM run's parameters, against that run's steady state.
    #[command(allow_negative_numbers = true)]
    Walled(crate::commands::walled::WalledArgs),
    /// The ladder from DEM to theory: Haff cooling, homogeneous shear (smooth and
    /// frictional), the shear cell slab by slab, each against both coefficient sets.
    #[command(allow_negative_numbers = true)]
    Ladder(crate::commands::ladder::LadderArgs),
    /// A parameter sweep or seed ensemble: a base scene and a grid of overrides, expanded into
    /// one scene per task with a manifest and a SLURM job-array script, run through GNU parallel.
    Sweep(crate::commands::sweep::SweepArgs),
    /// Run one task of a sweep (what GNU parallel and the SLURM array run): skipped if
    /// finished, resumed from its checkpoint if interrupted.
    Task(crate::commands::sweep::task::TaskArgs),
    /// A sweep's finished runs as ensembles: means and standard errors over the seeds, block
    /// errors within each run, plots with error bands, a table per swept parameter.
    Aggregate(crate::commands::aggregate::AggregateArgs),
    /// Every figure and table of the thesis that granshear reproduces, DEM beside theory,
    /// printed beside corrected, regenerated into one folder with a report (index.html,
    /// REPORT.md) and a manifest; a rerun reuses what is finished.
    Reproduce(crate::commands::reproduce::ReproduceArgs),
}

/// A failed command: the message and the exit status.
#[derive(Debug)]
pub struct Failure {
    /// What went wrong.
    pub message: String,
    /// The process's exit status (1, or 128 + signal for a run stopped by a signal).
    pub code: u8,
}

impl From<String> for Failure {
    fn from(message: String) -> Self {
        Self { message, code: 1 }
    }
}

/// A run's error as a failure: an interrupted run exits with 128 + the signal's number.
fn run_failure(e: anyhow::Error) -> Failure {
    let code = e
        .downcast_ref::<crate::commands::run::Interrupted>()
        .map_or(1, |i| i.exit_code());
    Failure {
        message: format!("{e:#}"),
        code,
    }
}

/// Runs the chosen subcommand.
pub fn dispatch(cli: Cli) -> Result<(), Failure> {
    let done = match cli.command {
        None => {
            return crate::commands::run::run_default()
                .map(|_| ())
                .map_err(run_failure)
        }
        Some(Command::Run(args)) => {
            return crate::commands::run::run(&args)
                .map(|_| ())
                .map_err(run_failure)
        }
        Some(Command::Plot(args)) => {
            crate::commands::plot::run(&args).map_err(|e| format!("{e:#}"))
        }
        Some(Command::Bench(args)) => bench::run(&args),
        Some(Command::Collide(args)) => {
            crate::commands::collide::run(&args).map_err(|e| format!("{e:#}"))
        }
        Some(Command::Steady(args)) => {
            crate::commands::steady::run(&args).map_err(|e| format!("{e:#}"))
        }
        Some(Command::Stability(args)) => {
            crate::commands::stability::run(args).map_err(|e| format!("{e:#}"))
        }
        Some(Command::Relax(args)) => {
            crate::commands::relax::run(&args).map_err(|e| format!("{e:#}"))
        }
        Some(Command::Walled(args)) => {
            crate::commands::walled::run(&args).map_err(|e| format!("{e:#}"))
        }
        Some(Command::Ladder(args)) => {
            crate::commands::ladder::run(&args).map_err(|e| format!("{e:#}"))
        }
        Some(Command::Sweep(args)) => {
            crate::commands::sweep::run(&args).map_err(|e| format!("{e:#}"))
        }
        Some(Command::Aggregate(args)) => {
            crate::commands::aggregate::run(&args).map_err(|e| format!("{e:#}"))
        }
        Some(Command::Task(args)) => {
            crate::commands::sweep::task::run(&args).map_err(|e| format!("{e:#}"))
        }
        Some(Command::Reproduce(args)) => {
            crate::commands::reproduce::run(&args).map_err(|e| format!("{e:#}"))
        }
    };
    done.map_err(Failure::from)
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::CommandFactory;

    #[test]
    fn the_command_line_is_consistent() {
        Cli::command().debug_assert();
        let cli = Cli::try_parse_from([
            "granshear",
            "run",
            "s.toml",
            "--out",
            "o",
            "--time",
            "5",
            "--seed",
            "9",
            "--force",
        ])
        .unwrap();
        match cli.command {
            Some(Command::Run(a)) => {
                assert_eq!(a.time, Some(5.0));
                assert_eq!(a.seed, Some(9));
                assert!(a.force && a.threads.is_none());
            }
            other => panic!("{other:?}"),
        }
        // --time and --steps exclude each other
        assert!(
            Cli::try_parse_from(["granshear", "run", "s.toml", "--time", "5", "--steps", "9"])
                .is_err()
        );
    }

    #[test]
    fn threads_take_auto_zero_or_a_count_and_refuse_the_rest() {
        use crate::threads::parse;
        assert_eq!(parse("auto"), Ok(0));
        assert_eq!(parse("AUTO"), Ok(0));
        assert_eq!(parse("0"), Ok(0));
        assert_eq!(parse("3"), Ok(3));
        assert!(parse("65").unwrap_err().contains("at most 64"));
        assert!(parse("two").unwrap_err().contains("not a thread count"));
        assert!(parse("-1").is_err());
    }
}
