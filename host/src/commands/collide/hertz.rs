//! `granshear collide --scene S` for a scene with `[contact] law = "hertz"`: the Hertz-Mindlin
//! law's two-body collisions (`granshear_kernel::dem::contact::hertz`) over a log-spaced range
//! of impact speeds, from `--speed` to `--speed-max` (`--points` speeds), each at dt =
//! t_c(v) / `--steps-per-contact` with t_c(v) the undamped Hertz contact time at that speed.
//!
//! For each speed: a head-on impact gives e and the contact time, beside the undamped closed
//! form t_c = 2.9433 (5 m* / (4 k_n sqrt(R*)))^{2/5} v^{-1/5} (e = 1 undamped; with the
//! dashpot ~ sqrt(delta) e falls slowly with v); a grazing impact at cot(gamma) = `--cot-min`
//! slides throughout and gives beta beside Walton's sliding line -1 + mu (1 + e) A cot(gamma)
//! with that impact's e (A = 1 + m sigma^2 / (4 I)), which it meets up to the turn of the line
//! of centres during the contact (also written). Writes `hertz.csv`
//! (`speed,e,duration,t_c_hertz,beta_grazing,beta_walton,turn`) into `--out`.

use anyhow::{bail, Context, Result};
use granshear_kernel::collision::experiment::{CollisionSetup, Impact};
use granshear_kernel::dem::{HertzMindlin, Scene};

use super::experiment::Storage;
use super::CollideArgs;
use crate::output::dir::OutputDir;
use crate::output::table::write_columns;

/// The columns of hertz.csv.
const COLUMNS: [&str; 7] = [
    "speed",
    "e",
    "duration",
    "t_c_hertz",
    "beta_grazing",
    "beta_walton",
    "turn",
];

/// Runs the Hertz-Mindlin collisions of the module docs for `scene`.
pub(super) fn run(a: &CollideArgs, scene: &Scene<f64, HertzMindlin<f64>>) -> Result<()> {
    if !(a.speed > 0.0 && a.speed_max >= a.speed && a.speed_max.is_finite()) {
        bail!(
            "need 0 < --speed <= --speed-max, got {} and {}",
            a.speed,
            a.speed_max
        );
    }
    if !(a.cot_min > 0.0 && a.cot_min.is_finite()) {
        bail!("--cot-min must be a positive number, got {}", a.cot_min);
    }
    let n = if a.speed_max > a.speed {
        a.points.max(2)
    } else {
        1
    };
    let out = OutputDir::create(&a.out, a.force)?;
    out.claim(&["hertz.csv"])?;
    let base = CollisionSetup::from_scene(scene);
    let p = scene.contact;
    let a_factor = 1.0 + scene.mass * p.diameter * p.diameter / (4.0 * scene.inertia);
    println!(
        "Hertz-Mindlin: k_n = {}, eta_n = {}, k_t = {}, eta_t = {}, mu = {}, sigma = {}, m = {}, A = {a_factor}, dt = t_c(v) / {}",
        p.k_n, p.eta_n, p.k_t, p.eta_t, p.mu, p.diameter, scene.mass, a.steps_per_contact
    );
    println!(
        "{:>10} {:>10} {:>12} {:>12} {:>12} {:>12} {:>10}",
        "speed", "e", "t_c (DEM)", "t_c (Hertz)", "beta", "Walton", "turn"
    );
    let mut columns: [Vec<f64>; 7] = Default::default();
    let mut store = Storage::new();
    let ratio = (a.speed_max / a.speed).ln();
    for k in 0..n {
        let v = if n == 1 {
            a.speed
        } else {
            a.speed * (ratio * k as f64 / (n - 1) as f64).exp()
        };
        let mut setup = base;
        setup.contact.impact_speed = v;
        let setup = setup.with_steps_per_contact(a.steps_per_contact);
        let t_c = setup.scene().contact_time();
        let head = store
            .collide(&setup, &Impact::new(v, 1e6))
            .with_context(|| format!("head-on collision at speed {v}"))?;
        let graze = store
            .collide(&setup, &Impact::new(v, a.cot_min))
            .with_context(|| format!("grazing collision at speed {v}"))?;
        let walton = -1.0 + p.mu * (1.0 + graze.e) * a_factor * a.cot_min;
        let row = [
            v,
            head.e,
            head.duration,
            t_c,
            graze.beta,
            walton,
            graze.turn,
        ];
        if n <= 12 || k % n.div_ceil(12) == 0 || k + 1 == n {
            println!(
                "{:>10.4e} {:>10.6} {:>12.6e} {:>12.6e} {:>12.6} {:>12.6} {:>10.3e}",
                row[0], row[1], row[2], row[3], row[4], row[5], row[6]
            );
        }
        for (c, x) in columns.iter_mut().zip(row) {
            c.push(x);
        }
    }
    let refs: Vec<&[f64]> = columns.iter().map(Vec::as_slice).collect();
    let csv = out.file("hertz.csv")?;
    write_columns(&csv, &COLUMNS, &refs)?;
    println!("wrote {}", csv.display());
    Ok(())
}
