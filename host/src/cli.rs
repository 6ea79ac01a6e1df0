//! Command-line interface: one subcommand per job, each in its own module.

use clap::{Parser, Subcommand};

use crate::bench;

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
    Run(crate::run::RunArgs),
    /// Redraw the plots of a run (also while it is still running) from its files.
    Plot(crate::plot::PlotArgs),
    /// Measure particle-steps per second on the thesis scene (single thread).
    Bench(bench::BenchArgs),
    /// Restitution of the contact law: e, beta_0, Walton's line against two-body DEM collisions
    /// (thesis ch. 3, fig. 3.3). Writes collide.csv (cot_gamma, beta_sim, beta_theory, e_sim,
    /// e_theory, slid = fraction of the contact's steps that slid) and beta.svg.
    Collide(crate::collide::CollideArgs),
    /// Steady plane Couette flow from kinetic theory (thesis ch. 6), optionally fitted to a run.
    Steady(crate::steady::SteadyArgs),
    /// Linear stability of uniform shear (thesis ch. 7): dispersion, band maps, Kelvin modes,
    /// channel heights.
    Stability(crate::stability::StabilityArgs),
    /// The 1D time-dependent hydrodynamics with Johnson-Jackson walls (thesis ch. 8), from a
    /// uniform gas or a DEM run's profiles; with --compare, beside the DEM.
    Relax(crate::relax::RelaxArgs),
    /// The steady shear cell predicted by the theory with Johnson-Jackson walls (nothing
    /// fitted), from a DEM run's parameters, against that run's steady state.
    Walled(crate::walled::WalledArgs),
    /// The ladder from DEM to theory (issue 10): Haff cooling, homogeneous shear (smooth and
    /// frictional), the shear cell slab by slab, each against both coefficient sets.
    Ladder(crate::ladder::LadderArgs),
    /// A parameter sweep or seed ensemble: a base scene and a grid of overrides, expanded into
    /// one scene per task with a manifest and a SLURM job-array script, run through GNU parallel.
    Sweep(crate::sweep::SweepArgs),
    /// Run one task of a sweep (what GNU parallel and the SLURM array run): skipped if
    /// finished, resumed from its checkpoint if interrupted.
    Task(crate::sweep::task::TaskArgs),
    /// A sweep's finished runs as ensembles: means and standard errors over the seeds, block
    /// errors within each run, plots with error bands, a table per swept parameter.
    Aggregate(crate::aggregate::AggregateArgs),
}

/// Runs the chosen subcommand.
pub fn dispatch(cli: Cli) -> Result<(), String> {
    match cli.command {
        None => crate::run::run_default()
            .map(|_| ())
            .map_err(|e| format!("{e:#}")),
        Some(Command::Run(args)) => crate::run::run(&args)
            .map(|_| ())
            .map_err(|e| format!("{e:#}")),
        Some(Command::Plot(args)) => crate::plot::run(&args).map_err(|e| format!("{e:#}")),
        Some(Command::Bench(args)) => bench::run(&args),
        Some(Command::Collide(args)) => crate::collide::run(&args).map_err(|e| format!("{e:#}")),
        Some(Command::Steady(args)) => crate::steady::run(&args).map_err(|e| format!("{e:#}")),
        Some(Command::Stability(args)) => crate::stability::run(args),
        Some(Command::Relax(args)) => crate::relax::run(&args).map_err(|e| format!("{e:#}")),
        Some(Command::Walled(args)) => crate::walled::run(&args).map_err(|e| format!("{e:#}")),
        Some(Command::Ladder(args)) => crate::ladder::run(&args).map_err(|e| format!("{e:#}")),
        Some(Command::Sweep(args)) => crate::sweep::run(&args).map_err(|e| format!("{e:#}")),
        Some(Command::Aggregate(args)) => {
            crate::aggregate::run(&args).map_err(|e| format!("{e:#}"))
        }
        Some(Command::Task(args)) => crate::sweep::task::run(&args).map_err(|e| format!("{e:#}")),
    }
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
                assert!(a.force && a.threads == 1);
            }
            other => panic!("{other:?}"),
        }
        // --time and --steps exclude each other
        assert!(
            Cli::try_parse_from(["granshear", "run", "s.toml", "--time", "5", "--steps", "9"])
                .is_err()
        );
    }
}
