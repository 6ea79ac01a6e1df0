//! `granshear ladder`: the DEM as the referee of the kinetic theory, rung by rung: each rung's
//! DEM measurement (mean over seeds +- standard error, block averages over time within each
//! run) tabulated against the theory with both coefficient sets
//! (`theory::coeffs::CoefficientSet::{Printed, Corrected}`).
//!
//! 1. [`haff`]: free cooling of smooth discs: the cooling rate against chi0 (tests g and chi).
//! 2. [`shear`]: homogeneous simple shear of smooth discs (Lees-Edwards): theta, P_yy, P_xy and
//!    P_xx - P_yy against uniform shear at the measured rate (tests mu and chi together, and
//!    shows what Navier-Stokes order misses).
//! 3. [`shear`] with frictional rotating discs (mu = 0.2, k_t = k_n/4): the theory at e_eff
//!    (5.35), and the e that reproduces the DEM's theta.
//! 4. [`cell`]: the shear cell slab by slab: the local P_yy, P_xy against the theory at the
//!    local nu, theta, du_x/dy (full mode, or any run folder with `--cell`).
//!
//! Outputs in `--out`: per rung a CSV (a `# ` line naming the command and the sets), a markdown
//! table and a plot ([`report`]). `--quick` is a small subset for CI (two densities, two e,
//! short runs; rungs 1-3). The hard-disc theory is approached by running every case at the
//! same small softness omega t_c (module [`dem`]).

mod cell;
mod dem;
mod haff;
mod report;
mod shear;
pub(crate) mod stats;

use anyhow::{anyhow, bail, Result};
use clap::Args;
use granshear_kernel::dem::{Frictional, Smooth};
use granshear_kernel::theory::coeffs::{e_eff, CoefficientSet, Coefficients};
use std::path::PathBuf;
use std::time::Instant;

use crate::output::dir::OutputDir;

/// Options of `granshear ladder`.
#[derive(Debug, Args)]
pub struct LadderArgs {
    /// Output folder.
    #[arg(long, default_value = "out/ladder")]
    pub out: PathBuf,
    /// A small subset for CI: nu = 0.1, 0.3 and e = 0.9, 0.7, short runs, rungs 1-3
    /// (well under a minute in release).
    #[arg(long)]
    pub quick: bool,
    /// Independent runs (seeds) per case of rungs 2 and 3, at least 2 for a standard error
    /// (rung 1, whose small boxes cost little, runs 4 times as many; rung 4 is one run).
    #[arg(long, default_value_t = 4, value_parser = crate::cli::limits::count::<usize>(1, 1000, "DEM runs per point"))]
    pub seeds: usize,
    /// Which rungs to climb, e.g. `--rungs 1,3` [default: 1,2,3,4; with --quick 1,2,3].
    #[arg(long, value_delimiter = ',')]
    pub rungs: Vec<u32>,
    /// Rung 4 from this run folder (its profiles.csv and stress.csv, e.g. from
    /// `granshear run scenes/thesis-smooth.toml`) instead of a run of its own.
    #[arg(long, value_name = "RUN_DIR")]
    pub cell: Option<PathBuf>,
    /// Rung 4's own run: time units of the smooth thesis shear cell (the last half is measured;
    /// one cluster from t ~ 3200, docs/results/shear-cell.md).
    #[arg(long, default_value_t = 4000.0)]
    pub cell_time: f64,
    /// omega t_c of every case of rungs 1-3: the fraction of time a disc spends in contact,
    /// the DEM's distance from the hard-disc theory.
    #[arg(long, default_value_t = 0.03)]
    pub softness: f64,
    /// Overwrite existing results in --out.
    #[arg(long)]
    pub force: bool,
}

/// Rung 1 runs this many times --seeds per case: its boxes are small (module [`haff`]) and its
/// runs cheap.
pub(crate) const HAFF_RUNS: usize = 4;

/// The cases and run lengths of one mode.
struct Plan {
    haff_nu: Vec<f64>,
    haff_e: Vec<f64>,
    shear_nu: Vec<f64>,
    shear_e: Vec<f64>,
    haff: haff::HaffPlan,
    shear: shear::ShearPlan,
}

impl Plan {
    fn new(args: &LadderArgs) -> Self {
        let full_nu = vec![0.05, 0.1, 0.2, 0.3, 0.4];
        if args.quick {
            Plan {
                haff_nu: vec![0.1, 0.3],
                haff_e: vec![0.9, 0.7],
                shear_nu: vec![0.1, 0.3],
                shear_e: vec![0.9, 0.7],
                haff: haff::HaffPlan {
                    softness: args.softness,
                    cooling: 9.0,
                    max_side: 40.0,
                    samples: 200,
                    blocks: 4,
                },
                shear: shear::ShearPlan {
                    softness: args.softness,
                    warm: 30.0,
                    measure: 100.0,
                    per_collision: 2.0,
                    blocks: 5,
                },
            }
        } else {
            Plan {
                haff_nu: full_nu.clone(),
                haff_e: vec![0.9, 0.7],
                shear_nu: full_nu,
                shear_e: vec![0.7, 0.8, 0.9, 0.95],
                haff: haff::HaffPlan {
                    softness: args.softness,
                    cooling: 25.0,
                    max_side: 40.0,
                    samples: 400,
                    blocks: 8,
                },
                shear: shear::ShearPlan {
                    softness: args.softness,
                    warm: 50.0,
                    measure: 300.0,
                    per_collision: 2.0,
                    blocks: 10,
                },
            }
        }
    }
}

/// Runs the ladder.
pub fn run(args: &LadderArgs) -> Result<()> {
    if args.seeds < 2 {
        bail!(
            "--seeds {}: at least 2 are needed for a standard error",
            args.seeds
        );
    }
    if !(args.softness > 0.0 && args.softness <= 0.2) {
        bail!("--softness {}: must be in (0, 0.2]", args.softness);
    }
    let rungs: Vec<u32> = if args.rungs.is_empty() {
        if args.quick {
            vec![1, 2, 3]
        } else {
            vec![1, 2, 3, 4]
        }
    } else {
        args.rungs.clone()
    };
    if let Some(r) = rungs.iter().find(|r| !(1..=4).contains(*r)) {
        bail!("--rungs: no rung {r} (the rungs are 1, 2, 3, 4)");
    }
    if rungs.contains(&4) && args.quick && args.cell.is_none() {
        bail!(
            "--quick with rung 4 needs --cell RUN_DIR (rung 4's own run is too long for --quick)"
        );
    }
    let dir = OutputDir::create(&args.out, args.force)?;
    let names: Vec<String> = rungs.iter().flat_map(|&r| report::files(r)).collect();
    dir.claim(&names.iter().map(String::as_str).collect::<Vec<_>>())?;
    let plan = Plan::new(args);
    let ctx = report::Context {
        command: command_line(args, &rungs),
        seeds: args.seeds,
        softness: args.softness,
    };
    let total = Instant::now();
    // Rung 2's rows, for rung 3's comparison of frictional with smooth discs.
    let mut smooth = Vec::new();
    for &r in &rungs {
        let t = Instant::now();
        match r {
            1 => {
                let mut rows = Vec::new();
                for &nu in &plan.haff_nu {
                    for &e in &plan.haff_e {
                        let row = haff::case(nu, e, HAFF_RUNS * args.seeds, &plan.haff)?;
                        eprintln!(
                            "rung 1: nu = {nu}, e = {e}: chi0 = {:.4e} +- {:.1e} (printed {:.4e}, corrected {:.4e}) [{:.1} s]",
                            row.chi0.mean, row.chi0.se, row.printed, row.corrected, t.elapsed().as_secs_f64()
                        );
                        rows.push(row);
                    }
                }
                report::haff(&dir, &ctx, &rows, t.elapsed().as_secs_f64())?;
            }
            2 | 3 => {
                let mut rows = Vec::new();
                for &nu in &plan.shear_nu {
                    for &e in &plan.shear_e {
                        let row = if r == 2 {
                            shear::case::<Smooth>(nu, e, e, args.seeds, &plan.shear)?
                        } else {
                            shear::case::<Frictional>(
                                nu,
                                e,
                                e_eff(e, 0.2),
                                args.seeds,
                                &plan.shear,
                            )?
                        };
                        let th = row.get("theta").est;
                        eprintln!(
                            "rung {r}: nu = {nu}, e = {e}: theta = {:.4e} +- {:.1e} (printed {:.4e}, corrected {:.4e}), e_fit {:.4} [{:.1} s]",
                            th.mean, th.se, row.theory[0].theta, row.theory[1].theta, row.e_fit.mean, t.elapsed().as_secs_f64()
                        );
                        rows.push(row);
                    }
                }
                report::shear(&dir, &ctx, r, &rows, &smooth, t.elapsed().as_secs_f64())?;
                if r == 2 {
                    smooth = rows;
                }
            }
            _ => {
                let result = cell::measure(args, &dir)?;
                report::cell(&dir, &ctx, &result, t.elapsed().as_secs_f64())?;
            }
        }
        eprintln!("rung {r} done in {:.1} s", t.elapsed().as_secs_f64());
    }
    eprintln!(
        "ladder done in {:.1} s; results in {}",
        total.elapsed().as_secs_f64(),
        args.out.display()
    );
    Ok(())
}

/// The kinetic theory's coefficients of `set` at restitution `e`, the error with context.
fn theory(e: f64, set: CoefficientSet) -> Result<Coefficients<f64>> {
    Coefficients::new(e, set).map_err(|err| anyhow!("the {set} coefficients at e = {e}: {err}"))
}

/// The command that reproduces this output, for the files' headers.
fn command_line(args: &LadderArgs, rungs: &[u32]) -> String {
    let mut s = format!("granshear ladder --out {}", args.out.display());
    if args.quick {
        s.push_str(" --quick");
    }
    s.push_str(&format!(" --seeds {}", args.seeds));
    let r: Vec<String> = rungs.iter().map(u32::to_string).collect();
    s.push_str(&format!(" --rungs {}", r.join(",")));
    if let Some(c) = &args.cell {
        s.push_str(&format!(" --cell {}", c.display()));
    } else if rungs.contains(&4) {
        s.push_str(&format!(" --cell-time {}", args.cell_time));
    }
    s.push_str(&format!(" --softness {}", args.softness));
    s
}
