//! `granshear collide`: what the contact parameters mean for one collision (thesis ch. 3).
//!
//! Prints e, t_c, beta_0, Walton's slope and gamma_0 for the contact law beside the thesis's
//! printed values, runs two-body collisions through the real DEM
//! ([`granshear_kernel::collision::experiment`]) over a log-spaced range of cot(gamma), and
//! writes `collide.csv` (`cot_gamma,beta_sim,beta_theory,beta_walton,e_sim,e_theory,slid`) and
//! `beta.svg` (beta against cot gamma: the contact law converged in dt and Walton's two branches
//! as lines, the DEM as points; thesis fig. 3.3) into `--out`. `beta_theory` is the law itself
//! with dt -> 0 ([`granshear_kernel::collision::converged`]), `beta_walton` Walton's two
//! branches with the sticking beta_0 (3.9); `slid` is the fraction of the contact's force
//! evaluations that slid (0: stuck throughout, 1: slid throughout). `--convergence` instead
//! tabulates the errors in e and beta against dt for both integrators, with the cost per
//! collision (`convergence.csv`, [`crate::commands::collide::convergence`]).
//!
//! The contact law comes from flags or from a scene file (`--scene`, read by the same reader
//! as `granshear run`: its `[contact]` table, and the disc's mass and inertia from
//! `[particles]`, the integrator from the top level). Missing values take the thesis's; k_t and
//! eta_t default to k_n/4 and eta_n/2 (3.24).

mod convergence;
mod experiment;
mod summary;

use std::path::PathBuf;

use anyhow::{bail, Context, Result};
use clap::{Args, ValueEnum};
use granshear_kernel::collision::experiment::{CollisionSetup, Impact, Outcome};
use granshear_kernel::collision::normal::{eta_n_for, EndOfContact};
use granshear_kernel::dem::{ContactParams, Integrator, NormalForce};

use experiment::{converged_beta, Storage};
use summary::print_summary;

use crate::output::dir::OutputDir;
use crate::output::lines::{plot_svg, Plot, Series, Style};
use crate::output::table::write_columns;

/// Options of `granshear collide`.
#[derive(Debug, Args)]
pub struct CollideArgs {
    /// Scene file (TOML, as for `granshear run`) whose contact law, disc mass and inertia and
    /// integrator are used; conflicts with the contact, inertia and integrator flags.
    #[arg(long, value_name = "SCENE.toml", conflicts_with_all = ["k_n", "eta_n", "e", "k_t", "eta_t", "mu", "repulsive", "inertia", "integrator"])]
    pub scene: Option<PathBuf>,
    /// Normal spring stiffness k_n [default: 3000, thesis (3.24)].
    #[arg(long)]
    pub k_n: Option<f64>,
    /// Normal dashpot eta_n (force per unit normal relative velocity) [default: 3].
    #[arg(long, conflicts_with = "e")]
    pub eta_n: Option<f64>,
    /// Target normal restitution e in (0, 1]: eta_n is derived from it and k_n (for the chosen
    /// normal force law's end-of-contact criterion).
    #[arg(long)]
    pub e: Option<f64>,
    /// Tangential spring k_t [default: k_n / 4].
    #[arg(long)]
    pub k_t: Option<f64>,
    /// Tangential dashpot eta_t [default: eta_n / 2].
    #[arg(long)]
    pub eta_t: Option<f64>,
    /// Coulomb friction coefficient mu [default: 0.2].
    #[arg(long)]
    pub mu: Option<f64>,
    /// Clamp the normal force at zero (contact ends when the force vanishes) instead of the
    /// thesis's linear law with its attractive tail (contact ends when the overlap closes).
    #[arg(long)]
    pub repulsive: bool,
    /// Moment of inertia per disc in units of m sigma^2 (0.125: a disc, A = 3; 0.1: the sphere
    /// value of the thesis's (3.31), A = 7/2).
    #[arg(long, default_value_t = 0.125)]
    pub inertia: f64,
    /// Time integrator.
    #[arg(long, value_enum, default_value_t = IntegratorArg::Ab2)]
    pub integrator: IntegratorArg,
    /// Time steps per contact time t_c (dt = t_c / this; at least 10, at most 100000).
    #[arg(long, default_value_t = 1000.0, value_parser = crate::cli::limits::real(9.999, 1e5, "steps of one two-body collision"))]
    pub steps_per_contact: f64,
    /// Contact-point relative speed |G| of the impacts. The line of centres turns by ~0.03 rad
    /// at speed 1, which moves beta by ~0.02 (docs/restitution.md); at 0.01 it does not matter.
    #[arg(long, default_value_t = 0.01)]
    pub speed: f64,
    /// Smallest cot(gamma) (grazing).
    #[arg(long, default_value_t = 0.01)]
    pub cot_min: f64,
    /// Largest cot(gamma) (near head-on).
    #[arg(long, default_value_t = 10.0)]
    pub cot_max: f64,
    /// Number of log-spaced impacts from --cot-min to --cot-max (at most 10000).
    #[arg(long, default_value_t = 60, value_parser = crate::cli::limits::count::<usize>(1, 10_000, "each point is a DEM collision"))]
    pub points: usize,
    /// Output folder.
    #[arg(long, default_value = "out/collide")]
    pub out: PathBuf,
    /// Overwrite existing results in --out.
    #[arg(long)]
    pub force: bool,
    /// Tabulate the errors in e and beta (against the law converged in dt) against dt (t_c/10
    /// to t_c/1000) for both integrators with the cost per collision, into convergence.csv,
    /// instead of the cot(gamma) sweep.
    #[arg(long)]
    pub convergence: bool,
}

/// The integrator on the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum IntegratorArg {
    /// Adams-Bashforth-2 with trapezoid positions (the thesis's scheme).
    Ab2,
    /// Velocity Verlet with a predicted velocity for the dashpot.
    Vv,
}

impl IntegratorArg {
    fn kernel(self) -> Integrator {
        match self {
            Self::Ab2 => Integrator::AdamsBashforth2,
            Self::Vv => Integrator::VelocityVerlet,
        }
    }
}

/// The contact law as the user gave it (before eta_n is derived from a target e).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
struct ContactInput {
    k_n: Option<f64>,
    eta_n: Option<f64>,
    e: Option<f64>,
    k_t: Option<f64>,
    eta_t: Option<f64>,
    mu: Option<f64>,
    repulsive: bool,
}

impl ContactInput {
    fn from_args(a: &CollideArgs) -> Self {
        Self {
            k_n: a.k_n,
            eta_n: a.eta_n,
            e: a.e,
            k_t: a.k_t,
            eta_t: a.eta_t,
            mu: a.mu,
            repulsive: a.repulsive,
        }
    }

    /// The kernel's contact parameters: thesis defaults, eta_n from e if asked.
    fn params(&self) -> Result<ContactParams<f64>> {
        let mut p = ContactParams::<f64>::thesis();
        p.normal_force = if self.repulsive {
            NormalForce::Repulsive
        } else {
            NormalForce::Linear
        };
        if let Some(k) = self.k_n {
            p.k_n = k;
        }
        if !(p.k_n.is_finite() && p.k_n > 0.0) {
            bail!("k_n must be a positive number, got {}", p.k_n);
        }
        p.eta_n = match (self.eta_n, self.e) {
            (Some(eta), _) => eta,
            (None, Some(e)) => eta_n_for(e, p.k_n, 0.5, EndOfContact::of(p.normal_force))
                .map_err(|err| anyhow::anyhow!("e = {e}: {err}"))?,
            (None, None) => p.eta_n,
        };
        p.k_t = self.k_t.unwrap_or(p.k_n / 4.0);
        p.eta_t = self.eta_t.unwrap_or(p.eta_n / 2.0);
        if let Some(mu) = self.mu {
            p.mu = mu;
        }
        p.validate()
            .map_err(|err| anyhow::anyhow!("contact parameters: {err}"))?;
        Ok(p)
    }
}

/// The collision setup of the flags or of the scene file, with dt = t_c / --steps-per-contact.
fn setup(a: &CollideArgs) -> Result<CollisionSetup<f64>> {
    if !(a.steps_per_contact >= 10.0 && a.steps_per_contact.is_finite()) {
        bail!(
            "--steps-per-contact must be at least 10 (dt <= t_c/10), got {}",
            a.steps_per_contact
        );
    }
    let setup = match &a.scene {
        Some(path) => CollisionSetup::from_scene(&crate::scene::load(path)?.scene),
        None => {
            if !(a.inertia > 0.0 && a.inertia.is_finite()) {
                bail!("--inertia must be a positive number, got {}", a.inertia);
            }
            let mut setup = CollisionSetup::<f64>::thesis(a.integrator.kernel(), 50.0);
            setup.contact = ContactInput::from_args(a).params()?;
            setup.inertia = a.inertia;
            setup
        }
    };
    Ok(setup.with_steps_per_contact(a.steps_per_contact))
}

/// Runs `granshear collide`.
pub fn run(a: &CollideArgs) -> Result<()> {
    let setup = setup(a)?;
    let normal = setup
        .normal_theory()
        .map_err(|e| anyhow::anyhow!("normal restitution: {e}"))?;
    let tangential = setup
        .tangential_theory()
        .map_err(|e| anyhow::anyhow!("tangential restitution: {e}"))?;

    let out = OutputDir::create(&a.out, a.force)?;
    if a.convergence {
        out.claim(&["convergence.csv"])?;
        return crate::commands::collide::convergence::convergence(&setup, &out);
    }
    if !(a.cot_min > 0.0 && a.cot_max > a.cot_min && a.cot_max.is_finite()) {
        bail!(
            "need 0 < --cot-min < --cot-max, got {} and {}",
            a.cot_min,
            a.cot_max
        );
    }
    if a.points < 2 {
        bail!("--points must be at least 2");
    }
    if !(a.speed > 0.0 && a.speed.is_finite()) {
        bail!("--speed must be a positive number, got {}", a.speed);
    }
    out.claim(&["collide.csv", "beta.svg"])?;
    print_summary(&setup, &normal, &tangential);

    let mut rows = Rows::default();
    let mut store = Storage::new();
    let ratio = (a.cot_max / a.cot_min).ln();
    for k in 0..a.points {
        let cot = a.cot_min * (ratio * k as f64 / (a.points - 1) as f64).exp();
        let o = store
            .collide(&setup, &Impact::new(a.speed, cot))
            .with_context(|| format!("collision at cot(gamma) = {cot}"))?;
        let converged = converged_beta(&setup, cot, 16384)?;
        rows.push(cot, &o, converged, tangential.walton(cot), normal.e);
    }
    let csv = out.file("collide.csv")?;
    write_columns(
        &csv,
        &[
            "cot_gamma",
            "beta_sim",
            "beta_theory",
            "beta_walton",
            "e_sim",
            "e_theory",
            "slid",
        ],
        &[
            &rows.cot,
            &rows.beta,
            &rows.beta_theory,
            &rows.beta_walton,
            &rows.e,
            &rows.e_theory,
            &rows.slid,
        ],
    )?;
    // The theory line: Walton's two branches, with the kink drawn exactly.
    let mut lx: Vec<f64> = (0..400)
        .map(|k| a.cot_min + (a.cot_max - a.cot_min) * k as f64 / 399.0)
        .collect();
    if tangential.cot_gamma_0 > a.cot_min && tangential.cot_gamma_0 < a.cot_max {
        lx.push(tangential.cot_gamma_0);
        lx.sort_by(f64::total_cmp);
    }
    let ly: Vec<f64> = lx.iter().map(|&c| tangential.walton(c)).collect();
    // The law itself, converged in dt, on a log-spaced line.
    let cx: Vec<f64> = (0..120)
        .map(|k| a.cot_min * (ratio * k as f64 / 119.0).exp())
        .collect();
    let cy = cx
        .iter()
        .map(|&c| converged_beta(&setup, c, 16384))
        .collect::<Result<Vec<f64>>>()?;
    let svg = out.file("beta.svg")?;
    plot_svg(
        &svg,
        &Plot {
            title: &format!(
                "beta vs cot(gamma): k_n={}, eta_n={:.4}, eta_t={:.4}, mu={}, A={}, {}, |G|={}",
                setup.contact.k_n,
                setup.contact.eta_n,
                setup.contact.eta_t,
                setup.contact.mu,
                tangential.a_factor,
                match setup.contact.normal_force {
                    NormalForce::Linear => "linear",
                    NormalForce::Repulsive => "repulsive",
                },
                a.speed
            ),
            x_label: "cot(gamma)",
            y_label: "beta",
            log_y: false,
        },
        &[
            Series {
                label: "Walton (3.9) with beta_0",
                x: &lx,
                y: &ly,
                style: Style::Line,
            },
            Series {
                label: "the contact law, converged in dt",
                x: &cx,
                y: &cy,
                style: Style::Line,
            },
            Series {
                label: "two-body DEM",
                x: &rows.cot,
                y: &rows.beta,
                style: Style::Points,
            },
        ],
    )?;
    let worst_beta = rows
        .beta
        .iter()
        .zip(&rows.beta_theory)
        .map(|(b, c)| (b - c).abs())
        .fold(0.0, f64::max);
    let worst_e = rows
        .e
        .iter()
        .zip(&rows.cot)
        .filter(|(_, &c)| c >= 0.5)
        .map(|(e, _)| (e - normal.e).abs())
        .fold(0.0, f64::max);
    println!();
    println!(
        "{} collisions at |G| = {} with dt = t_c/{}: max |e_sim - e| = {:.2e} for cot >= 0.5, \
         max |beta_sim - beta_theory| = {:.2e} (beta_theory: the law converged in dt)",
        a.points, a.speed, a.steps_per_contact, worst_e, worst_beta
    );
    println!("wrote {} and {}", csv.display(), svg.display());
    Ok(())
}

/// The swept columns.
#[derive(Default)]
struct Rows {
    cot: Vec<f64>,
    beta: Vec<f64>,
    beta_theory: Vec<f64>,
    beta_walton: Vec<f64>,
    e: Vec<f64>,
    e_theory: Vec<f64>,
    slid: Vec<f64>,
}

impl Rows {
    fn push(&mut self, cot: f64, o: &Outcome<f64>, beta_theory: f64, walton: f64, e_theory: f64) {
        self.cot.push(cot);
        self.beta.push(o.beta);
        self.beta_theory.push(beta_theory);
        self.beta_walton.push(walton);
        self.e.push(o.e);
        self.e_theory.push(e_theory);
        self.slid.push(o.sliding_fraction());
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    #[test]
    fn the_contact_flags_take_the_thesis_defaults_and_a_target_e_sets_eta_n() {
        let mut a = args(Path::new("unused"));
        a.k_n = Some(3000.0);
        a.mu = Some(0.2);
        let c = setup(&a).unwrap().contact;
        assert_eq!(
            (c.k_n, c.eta_n, c.k_t, c.eta_t, c.mu),
            (3000.0, 3.0, 750.0, 1.5, 0.2)
        );
        a.e = Some(0.85);
        let c = setup(&a).unwrap().contact;
        // eta_n = 4.0017 gives e = 0.85 for the reduced mass 1/2 (README, thesis-e085)
        assert!((c.eta_n - 4.001745).abs() < 1e-5);
        assert!((c.eta_t - c.eta_n / 2.0).abs() < 1e-15);
    }

    fn args(out: &Path) -> CollideArgs {
        CollideArgs {
            scene: None,
            k_n: None,
            eta_n: None,
            e: None,
            k_t: None,
            eta_t: None,
            mu: None,
            repulsive: false,
            inertia: 0.125,
            integrator: IntegratorArg::Ab2,
            steps_per_contact: 100.0,
            speed: 0.01,
            cot_min: 0.1,
            cot_max: 10.0,
            points: 5,
            out: out.to_path_buf(),
            force: false,
            convergence: false,
        }
    }

    #[test]
    fn writes_the_csv_and_the_plot_and_refuses_to_overwrite() {
        let dir = std::env::temp_dir().join(format!("granshear-collide-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        run(&args(&dir)).unwrap();
        let csv = std::fs::read_to_string(dir.join("collide.csv")).unwrap();
        let mut lines = csv.lines();
        assert_eq!(
            lines.next(),
            Some("cot_gamma,beta_sim,beta_theory,beta_walton,e_sim,e_theory,slid")
        );
        assert_eq!(lines.count(), 5);
        assert!(std::fs::read_to_string(dir.join("beta.svg"))
            .unwrap()
            .contains("<svg"));
        let again = format!("{:#}", run(&args(&dir)).unwrap_err());
        assert!(again.contains("--force"), "{again}");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_scene_file_is_read_as_a_run_reads_it() {
        let dir = std::env::temp_dir().join(format!("granshear-scene-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let scene = dir.join("scene.toml");
        let text = "[particles]\ninertia = 0.1\n[contact]\nk_n = 3000\ne = 0.85\nmu = 0.3\n";
        std::fs::write(&scene, text).unwrap();
        let mut a = args(&dir.join("out"));
        a.scene = Some(scene.clone());
        let s = setup(&a).unwrap();
        let run = crate::scene::load(&scene).unwrap().scene;
        assert_eq!((s.contact, s.inertia, s.mass), (run.contact, 0.1, run.mass));
        run_collide_ok(&a);
        // the run's checks: a wrong type, an unknown key, each named with file and line
        for (bad, key) in [
            ("[contact]\nk_t = true\n", "k_t"),
            ("[contact]\nk_nn = 1.0\n", "k_nn"),
            ("[contact]\nmu = -1.0\n", "contact.mu"),
        ] {
            std::fs::write(&scene, bad).unwrap();
            let err = format!("{:#}", setup(&a).unwrap_err());
            assert!(
                err.contains("scene.toml") && err.contains(key),
                "{bad}: {err}"
            );
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }

    fn run_collide_ok(a: &CollideArgs) {
        run(a).unwrap();
        assert!(a.out.join("collide.csv").exists());
    }
}
