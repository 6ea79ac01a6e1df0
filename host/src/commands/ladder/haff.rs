//! Rung 1: free cooling (Haff's law) of smooth discs against the theory's dissipation.
//!
//! In a homogeneous cooling gas the energy equation of (5.51) is (1/2) nu dtheta/dt = -chi with
//! chi = chi0(nu) theta^(3/2) (div u = 0, no heat flux): dtheta/dt = -2 chi0 theta^(3/2) / nu,
//! so 1/sqrt(theta) grows linearly in time at the rate chi0 / nu. The DEM's chi0 is nu times
//! that slope, fitted by least squares within each time block (so each block measures
//! -(nu/2) dtheta/dt / theta^(3/2) at its own theta), and compared with chi0 of the printed
//! set, (1 - e^2) nu^2 g / sqrt(2 pi), and of the corrected one, twice that.
//!
//! Protocol per run (4 x --seeds runs per case: the boxes are small, 12 to 40 sigma, and cheap):
//! random positions, Maxwellian velocities at the temperature where
//! omega t_c = the softness (module `dem`); the first three collisions per disc (the theory's
//! count, 4 ln(1 + t/t0) / (1 - e^2)) relax the random start towards the homogeneous cooling
//! state and are not measured; then theta is sampled until it has fallen by the cooling factor.
//!
//! Clustering: the homogeneous cooling state is unstable in a large enough box, first to a
//! vortex (shear) flow and then to density clusters. Linearising the momentum equation of
//! (5.51) for a transverse wave u_x ~ e^(i k y), nu du/dt = -(mu theta^(1/2) / 2) k^2 u, against
//! the thermal speed's decay d ln theta^(1/2)/dt = -chi0 theta^(1/2) / nu, the wave grows
//! relative to the thermal motion for k < k_c = sqrt(2 chi0 / mu), by e^(1 - (k/k_c)^2) per
//! e-fold of theta^(-1/2). Near k_c the box's longest waves are nearly neutral: their
//! velocity correlations build up and slow the cooling (measured: at nu = 0.1, e = 0.7 the DEM's
//! chi0 falls from +7% to -12% of the corrected one as L/L_c goes from 0.45 to 0.9). The box side
//! is therefore 0.6 of the critical L_c = 2 pi / k_c (corrected set), between 12 and 40; where
//! even 12 is above 0.6 L_c (dense, strongly inelastic) the table says so through L/L_c, and the
//! smallest box still unstable grows its shear mode slowly. Both instabilities are watched
//! through the four longest waves of the box, k = 2 pi (1,0), (0,1), (1,1), (1,-1) / L: the flow
//! modes F = sum |sum_i v_i e^(-i k.x_i)|^2 / (N theta) (4 for uncorrelated velocities) and the
//! density modes D = sum |sum_i e^(-i k.x_i)|^2 / N (4 S(k), with S(k) ~ the elastic hard-disc
//! S(0) of the equation of state, `dem::structure_factor_0`). A run stops, and is measured only
//! up to the start of the window that crossed, when the mean of the last 5 samples of F exceeds
//! 3 x 4 (its noise is chi-square with 16 degrees of freedom: 6 sd) or of D exceeds 4 x 4 S(0)
//! (chi-square with 8: 5 sd). The flow then carries 2 (F - 4) / N of the kinetic energy, a few
//! per cent.

use super::dem::{
    advance, area_fraction, long_waves, structure_factor_0, temperature_for_softness, BoxSpec,
    Storage,
};
use super::stats::{over_seeds, slope, Estimate};
use anyhow::Result;
use granshear_kernel::dem::Smooth;
use granshear_kernel::theory::coeffs::{radial, CoefficientSet};
use granshear_kernel::theory::uniform::shear_rate;

/// The long waves watched for clustering.
const WAVES: [(i32, i32); 4] = [(1, 0), (0, 1), (1, 1), (1, -1)];
/// Flow-mode threshold: 3 times the 4 of uncorrelated velocities.
const FLOW_LIMIT: f64 = 12.0;
/// Density-mode threshold, relative to the start.
const DENSITY_LIMIT: f64 = 4.0;
/// Samples in the moving mean the thresholds are checked on.
const WINDOW: usize = 5;

/// How each run cools.
#[derive(Clone, Copy, Debug)]
pub struct HaffPlan {
    /// omega t_c at the start.
    pub softness: f64,
    /// The run ends when theta has fallen by this factor (after the unmeasured start).
    pub cooling: f64,
    /// The largest box side L.
    pub max_side: f64,
    /// Samples of theta in the measured span.
    pub samples: usize,
    /// Time blocks per run.
    pub blocks: usize,
}

/// Why a run ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stop {
    /// theta fell by the cooling factor.
    Cooled,
    /// The flow modes crossed their threshold (a vortex).
    Flow,
    /// The density modes crossed theirs (clusters).
    Density,
}

/// One run's result.
#[derive(Clone, Debug)]
pub struct HaffRun {
    /// chi0 of each block.
    pub blocks: Vec<f64>,
    /// theta at the end of the measurement over theta at its start.
    pub cooled: f64,
    /// Collisions per disc in the measured span (theory's count at the measured theta).
    pub collisions: f64,
    /// Mean contacts per disc at the start of the measurement (= omega t_c).
    pub contacts: f64,
    /// Why it stopped.
    pub stop: Stop,
}

/// The smallest box side.
const MIN_SIDE: f64 = 12.0;

/// The box side over the critical side.
const SIDE_OVER_CRITICAL: f64 = 0.6;

/// The critical box side 2 pi / k_c of the cooling state's shear mode at area fraction `nu`,
/// restitution `e`, k_c = sqrt(2 chi0 / mu) (corrected set; module doc).
pub fn critical_side(nu: f64, e: f64) -> Result<f64> {
    let c = super::theory(e, CoefficientSet::Corrected)?;
    Ok(2.0 * std::f64::consts::PI / shear_rate(&c, nu, 1.0))
}

/// The box side for area fraction `nu`, restitution `e`: [`SIDE_OVER_CRITICAL`] times
/// [`critical_side`], between [`MIN_SIDE`] and `max`.
pub fn side_for(nu: f64, e: f64, max: f64) -> Result<f64> {
    Ok((SIDE_OVER_CRITICAL * critical_side(nu, e)?).clamp(MIN_SIDE, max))
}

/// One free-cooling run at area fraction `nu`, restitution `e`.
pub fn run(nu: f64, e: f64, seed: u64, plan: &HaffPlan) -> Result<HaffRun> {
    let spec = BoxSpec {
        nu,
        side: side_for(nu, e, plan.max_side)?,
        e,
        speed: 0.0,
    };
    let scene = spec.scene()?;
    let nu = area_fraction(&scene);
    let t_c = scene.contact_time();
    let theta0 = temperature_for_softness(nu, t_c, plan.softness);
    let c = super::theory(e, CoefficientSet::Corrected)?;
    let chi0 = c.chi0(nu).v;
    // The theory's Haff time: theta = theta0 / (1 + t / t0)^2.
    let t0 = nu / (chi0 * theta0.sqrt());
    let t_skip = t0 * ((3.0 * (1.0 - e * e) / 4.0).exp() - 1.0);
    let t_end = (t_skip + t0) * plan.cooling.sqrt() - t0;
    let every = (((t_end - t_skip) / plan.samples as f64) / scene.dt)
        .round()
        .max(1.0) as u64;
    let mut st = Storage::new::<Smooth>(&scene);
    let mut sim = st.start::<Smooth>(&scene, seed, theta0, 0.0)?;
    let n = scene.particles as f64;
    let theta_of = |s: &granshear_kernel::dem::Sim<'_, f64, Smooth>| {
        granshear_kernel::dem::observe::energies(s).translational * 2.0 / (n - 1.0)
    };
    // The unmeasured start.
    advance(&mut sim, (t_skip / scene.dt).round() as u64)?;
    let contacts = advance(&mut sim, every)?;
    let d_ref = WAVES.len() as f64 * structure_factor_0(nu);
    let (mut ts, mut ys, mut dens, mut flow) = (vec![], vec![], vec![], vec![]);
    let theta_start = theta_of(&sim);
    let stop = loop {
        let theta = theta_of(&sim);
        ts.push(sim.clock().time);
        ys.push(1.0 / theta.sqrt());
        let (d, f) = long_waves(&sim, &WAVES);
        dens.push(d);
        flow.push(f);
        if dens.len() >= WINDOW {
            let recent = |v: &[f64]| v[v.len() - WINDOW..].iter().sum::<f64>() / WINDOW as f64;
            if recent(&flow) > FLOW_LIMIT {
                break Stop::Flow;
            }
            if recent(&dens) > DENSITY_LIMIT * d_ref {
                break Stop::Density;
            }
        }
        if theta <= theta_start / plan.cooling || sim.clock().time > 3.0 * t_end {
            break Stop::Cooled;
        }
        advance(&mut sim, every)?;
    };
    // Measured up to the start of the window that crossed a threshold.
    let keep = match stop {
        Stop::Cooled => ts.len(),
        _ => ts.len().saturating_sub(WINDOW),
    };
    let (ts, ys) = (&ts[..keep], &ys[..keep]);
    let len = keep / plan.blocks.max(1);
    let blocks: Vec<f64> = if len >= 3 {
        ts.chunks_exact(len)
            .zip(ys.chunks_exact(len))
            .take(plan.blocks)
            .map(|(t, y)| nu * slope(t, y))
            .collect()
    } else {
        Vec::new()
    };
    let theta_end = ys.last().map_or(f64::NAN, |y| 1.0 / (y * y));
    // Collisions per disc between theta_start and theta_end at the theory's rate:
    // d(collisions)/dt = omega = omega0 sqrt(theta/theta0), integrated along Haff's law.
    let collisions = 4.0 / (1.0 - e * e) * (theta_start / theta_end).sqrt().ln();
    Ok(HaffRun {
        blocks,
        cooled: theta_end / theta_start,
        collisions,
        contacts: 2.0 * contacts / n,
        stop,
    })
}

/// One row of the rung: DEM over seeds against both sets.
#[derive(Clone, Debug)]
pub struct HaffRow {
    /// Area fraction (as placed).
    pub nu: f64,
    /// Restitution.
    pub e: f64,
    /// Discs.
    pub discs: usize,
    /// Box side.
    pub side: f64,
    /// Box side over the critical side of the shear mode.
    pub side_over_critical: f64,
    /// chi0 of the DEM over seeds.
    pub chi0: Estimate,
    /// The pooled within-run standard error (block scatter).
    pub pooled_se: f64,
    /// Printed chi0.
    pub printed: f64,
    /// Corrected chi0.
    pub corrected: f64,
    /// Mean theta_end / theta_start.
    pub cooled: f64,
    /// Mean collisions per disc measured.
    pub collisions: f64,
    /// Mean contacts per disc at the start of the measurement.
    pub contacts: f64,
    /// Runs stopped by the flow criterion, by the density criterion.
    pub stopped: (usize, usize),
    /// Seeds.
    pub seeds: usize,
}

/// All seeds of one (nu, e) case.
pub fn case(nu: f64, e: f64, seeds: usize, plan: &HaffPlan) -> Result<HaffRow> {
    let mut runs = Vec::with_capacity(seeds);
    for s in 0..seeds {
        runs.push(run(nu, e, 1000 + s as u64, plan)?);
    }
    let side = side_for(nu, e, plan.max_side)?;
    let spec = BoxSpec {
        nu,
        side,
        e,
        speed: 0.0,
    };
    let scene = spec.scene()?;
    let nu = area_fraction(&scene);
    let ests: Vec<Estimate> = runs
        .iter()
        .filter(|r| r.blocks.len() >= 2)
        .map(|r| Estimate::of(&r.blocks))
        .collect();
    let (chi0, pooled_se) = over_seeds(&ests);
    let measured: Vec<&HaffRun> = runs.iter().filter(|r| r.blocks.len() >= 2).collect();
    let k = measured.len() as f64;
    let mean = |f: &dyn Fn(&HaffRun) -> f64| measured.iter().map(|r| f(r)).sum::<f64>() / k;
    let chi0_of = |set| super::theory(e, set).map(|c| c.chi0(nu).v);
    Ok(HaffRow {
        nu,
        e,
        discs: scene.particles,
        side,
        side_over_critical: side / critical_side(nu, e)?,
        chi0,
        pooled_se,
        printed: chi0_of(CoefficientSet::Printed)?,
        corrected: chi0_of(CoefficientSet::Corrected)?,
        cooled: mean(&|r| r.cooled),
        collisions: mean(&|r| r.collisions),
        contacts: mean(&|r| r.contacts),
        stopped: (
            runs.iter().filter(|r| r.stop == Stop::Flow).count(),
            runs.iter().filter(|r| r.stop == Stop::Density).count(),
        ),
        seeds: ests.len(),
    })
}

/// chi0 / (nu^2 g): the dissipation's prefactor, (1 - e^2) sqrt(2/pi) corrected.
pub fn prefactor(chi0: f64, nu: f64) -> f64 {
    chi0 / (nu * nu * radial(nu).v)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Haff's law at nu = 0.1, e = 0.9 through the rung's own measurement (4 runs of 165 discs,
    /// cheap enough for the debug tests). The bounds come from the statistics and the physics,
    /// not from a measured number: the corrected chi0 is the 2D Enskog dissipation, which a soft
    /// (omega t_c = 0.03), finite (L = 0.6 L_c) gas at nu = 0.1 should follow to a few per cent,
    /// so it must lie within 3 standard errors + 10% of the DEM; the printed chi0 is half of it,
    /// so it must be off by more than 40%.
    #[test]
    fn free_cooling_follows_the_corrected_dissipation_not_the_printed() {
        let plan = HaffPlan {
            softness: 0.03,
            cooling: 9.0,
            max_side: 40.0,
            samples: 200,
            blocks: 4,
        };
        let row = case(0.1, 0.9, 4, &plan).unwrap();
        let dem = row.chi0;
        assert_eq!(row.seeds, 4, "every run measured: {row:?}");
        let tol = 3.0 * dem.se / dem.mean + 0.10;
        assert!(dem.rel(row.corrected).abs() < tol, "{row:?}");
        assert!(dem.rel(row.printed).abs() > 0.4, "{row:?}");
        // The box is below the shear mode's critical size, as designed (0.6 of it at the
        // requested nu; the placed nu differs by the rounding of the disc count).
        assert!((row.side_over_critical - 0.6).abs() < 0.01, "{row:?}");
    }

    #[test]
    fn boxes_follow_the_critical_size() {
        // Dilute: L_c ~ 1/nu is beyond the largest box; dense: below the smallest.
        assert_eq!(side_for(0.05, 0.9, 40.0).unwrap(), 40.0);
        assert_eq!(side_for(0.4, 0.7, 40.0).unwrap(), MIN_SIDE);
        let l = critical_side(0.1, 0.9).unwrap();
        // k_c = sqrt(2 chi0 / mu): at nu = 0.1, e = 0.9, chi0 = 1.8e-3 and mu ~ 0.39.
        assert!(l > 50.0 && l < 70.0, "{l}");
    }
}
