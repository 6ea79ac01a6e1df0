//! What one run measures in its steady window t >= t_min, each time mean with its block error
//! ([`stats::blocked`]), and the times of its approach to the steady state.
//!
//! - energy: e_total per energy row;
//! - stresses: the bulk means of P_yy and P_xy (slabs more than
//!   [`WALL_LAYER`](crate::plot::stress::WALL_LAYER) from the walls) per profile interval, and
//!   the profiles P_xx, P_xy, P_yy(y);
//! - contacts (thesis table 6.1) per energy row: particle pairs and wall pairs in contact, the
//!   fraction of the particles in contact, the fraction of the particle contacts that are
//!   binary (the rest many-body) and of all contacts that slide; the fractions pooled over the
//!   window (a ratio of time means, as `granshear plot` and the thesis count them);
//! - profiles nu, u_x, theta, omega(y): the time mean per slab, with its error;
//! - the plateau's start (`granshear plot`'s 2 % rule over 100-unit windows) and the merger
//!   time (from when there is one cluster in every profile interval to the end), both by the
//!   definitions of [`crate::analyse`].

use anyhow::Result;

use super::read::Run;
use super::stats::{blocked, blocked_ratio, Blocked};
use crate::analyse;
use crate::output::spacetime;
use crate::plot::stress::WALL_LAYER;
use crate::plot::{ENERGY_WINDOW, MERGE_SLABS, PLATEAU_TOL};

/// The contact statistics, in this order.
pub const CONTACTS: [&str; 5] = [
    "pairs",
    "wall_pairs",
    "in_contact_fraction",
    "binary_fraction",
    "sliding_fraction",
];
/// The profiles, in this order.
pub const PROFILES: [&str; 4] = ["nu", "ux", "theta", "omega"];
/// The stress profiles, in this order.
pub const STRESSES: [&str; 3] = ["pxx", "pxy", "pyy"];

/// One run's measurements.
#[derive(Debug, Clone)]
pub struct Measured {
    /// Task id.
    pub id: usize,
    /// Seed.
    pub seed: u64,
    /// The energy rows' times and total energies (the whole run).
    pub energy_t: Vec<f64>,
    /// e_total at those times.
    pub energy: Vec<f64>,
    /// Mean e_total over the window.
    pub plateau: Blocked,
    /// Start of the plateau by the 2 % rule, if reached.
    pub plateau_from: Option<f64>,
    /// From when one cluster remains to the end, if it does.
    pub merged_from: Option<f64>,
    /// Bulk P_yy and P_xy.
    pub bulk: [Blocked; 2],
    /// The [`CONTACTS`] statistics.
    pub contacts: [Blocked; 5],
    /// Slab centres.
    pub y: Vec<f64>,
    /// Time means of the [`PROFILES`] per slab, with their errors ([`Blocked::se`]).
    pub profiles: [Slabs; 4],
    /// Time means of the [`STRESSES`] per slab, with their errors.
    pub stresses: [Slabs; 3],
}

/// A quantity's time mean per slab and its error from the run's time noise.
#[derive(Debug, Clone, Default)]
pub struct Slabs {
    /// Time mean per slab.
    pub mean: Vec<f64>,
    /// Its error per slab (block average, or from tau_int where too few blocks).
    pub se: Vec<f64>,
}

/// Measures `run` over t >= `t_min`.
pub fn measure(run: &Run, t_min: f64) -> Result<Measured> {
    let r = &run.scene;
    let e = &run.energy;
    let (et, etot) = (e.get("t").to_vec(), e.get("e_total").to_vec());
    let window: Vec<usize> = (0..et.len()).filter(|&k| et[k] >= t_min).collect();
    let plateau = blocked(&window.iter().map(|&k| etot[k]).collect::<Vec<_>>());
    let plateau_from = analyse::plateau(&analyse::windows(&et, &etot, ENERGY_WINDOW), PLATEAU_TOL);

    let c = &run.contacts;
    let rows: Vec<usize> = (0..c.rows()).filter(|&k| c.get("t")[k] >= t_min).collect();
    let n_free = r.scene.particles.max(1) as f64;
    let col = |f: &dyn Fn(usize) -> f64| rows.iter().map(|&k| f(k)).collect::<Vec<_>>();
    let (pairs, walls) = (c.get("pairs"), c.get("wall_pairs"));
    let contacts = [
        blocked(&col(&|k| pairs[k])),
        blocked(&col(&|k| walls[k])),
        blocked(&col(&|k| c.get("in_contact")[k] / n_free)),
        blocked_ratio(&col(&|k| c.get("binary")[k]), &col(&|k| pairs[k])),
        blocked_ratio(
            &col(&|k| c.get("sliding")[k]),
            &col(&|k| pairs[k] + walls[k]),
        ),
    ];

    let p = &run.profiles;
    let mut profiles: [Slabs; 4] = Default::default();
    let mut y = Vec::new();
    let mut merged_from = None;
    if p.rows() > 0 {
        let g_nu = spacetime::grid(p.get("t"), p.get("y"), p.get("nu"))?;
        y = g_nu.y.clone();
        let nt = g_nu.t.len();
        let counts: Vec<usize> = (0..nt)
            .map(|i| {
                let nu: Vec<f64> = (0..y.len()).map(|j| g_nu.values[j * nt + i]).collect();
                analyse::peaks(g_nu.t[i], &y, &nu, MERGE_SLABS).len()
            })
            .collect();
        merged_from = (0..nt)
            .rev()
            .take_while(|&i| counts[i] == 1)
            .last()
            .map(|i| g_nu.t[i]);
        for (slot, name) in profiles.iter_mut().zip(PROFILES) {
            *slot = slab_means(
                &spacetime::grid(p.get("t"), p.get("y"), p.get(name))?,
                t_min,
            );
        }
    }

    let s = &run.stress;
    let mut stresses: [Slabs; 3] = Default::default();
    let mut bulk = [blocked(&[]), blocked(&[])];
    if s.rows() > 0 {
        let half = 0.5 * r.scene.height;
        for (slot, name) in stresses.iter_mut().zip(STRESSES) {
            *slot = slab_means(
                &spacetime::grid(s.get("t"), s.get("y"), s.get(name))?,
                t_min,
            );
        }
        for (slot, name) in bulk.iter_mut().zip(["pyy", "pxy"]) {
            let g = spacetime::grid(s.get("t"), s.get("y"), s.get(name))?;
            let nt = g.t.len();
            let inner: Vec<usize> = (0..g.y.len())
                .filter(|&j| half - g.y[j].abs() > WALL_LAYER)
                .collect();
            let series: Vec<f64> = (0..nt)
                .filter(|&i| g.t[i] >= t_min)
                .map(|i| {
                    inner.iter().map(|&j| g.values[j * nt + i]).sum::<f64>()
                        / inner.len().max(1) as f64
                })
                .collect();
            *slot = blocked(&series);
        }
    }
    Ok(Measured {
        id: run.id,
        seed: r.seed,
        energy_t: et,
        energy: etot,
        plateau,
        plateau_from,
        merged_from,
        bulk,
        contacts,
        y,
        profiles,
        stresses,
    })
}

/// The mean over the intervals with t >= `t_min` of each slab of `g` with its error (NaN if
/// there are no such intervals).
fn slab_means(g: &spacetime::Grid, t_min: f64) -> Slabs {
    let nt = g.t.len();
    let cols: Vec<usize> = (0..nt).filter(|&i| g.t[i] >= t_min).collect();
    let (mean, se) = (0..g.y.len())
        .map(|j| {
            let b = blocked(
                &cols
                    .iter()
                    .map(|&i| g.values[j * nt + i])
                    .collect::<Vec<_>>(),
            );
            (b.estimate.mean, b.se())
        })
        .unzip();
    Slabs { mean, se }
}
