//! Rungs 2 and 3: homogeneous simple shear (Lees-Edwards) against uniform-shear theory
//! (`theory::uniform`, thesis (7.1)), smooth discs (rung 2, the theory at the bare e) and
//! frictional rotating discs (rung 3, the theory at e_eff (5.35); and the e that reproduces the
//! DEM's temperature).
//!
//! Protocol per run: the box of side L (40 up to nu = 0.1, 30 up to 0.3, 24 above: small enough
//! that uniform shear stays homogeneous) is sheared at the rate for which the corrected theory's
//! temperature has omega t_c = the softness (module `dem`); it starts from random positions with
//! that temperature and the linear profile, runs `warm` collisions per disc (theory's count) to
//! the steady state, then samples theta, the pressure tensor and the velocity profile's slope
//! `per_collision` times per collision for `measure` collisions, cut into time blocks.
//!
//! The theory is evaluated at the measured shear rate with each set:
//! theta = a^2 mu / (2 chi0), P_yy = p(nu) theta, P_xy = -mu theta^(1/2) a / 2, and at
//! Navier-Stokes order P_xx - P_yy = 0 (the DEM's normal-stress difference is the measure of
//! what that order misses). Homogeneity is watched through the banding wave along y,
//! S_y = <|sum_i e^(-2 pi i y_i / L)|^2> / N against the elastic hard-disc S(0)
//! (`dem::structure_factor_0`): a shear band would make it grow far above 1.

use super::dem::{
    advance, area_fraction, collision_frequency, long_waves, sample, structure_factor_0,
    temperature_for_softness, BoxSpec, Storage,
};
use super::stats::{block_means, over_seeds, Estimate};
use anyhow::{anyhow, Result};
use granshear_kernel::dem::Model;
use granshear_kernel::solve::root::{brent, RootError};
use granshear_kernel::theory::coeffs::{CoefficientSet, Coefficients};
use granshear_kernel::theory::uniform::{shear_rate, UniformShear};

/// How each shear run goes.
#[derive(Clone, Copy, Debug)]
pub struct ShearPlan {
    /// omega t_c of the target temperature.
    pub softness: f64,
    /// Collisions per disc to the steady state.
    pub warm: f64,
    /// Collisions per disc measured.
    pub measure: f64,
    /// Samples per collision time.
    pub per_collision: f64,
    /// Time blocks per run.
    pub blocks: usize,
}

/// The box side for area fraction `nu`.
pub fn side_for(nu: f64) -> f64 {
    if nu <= 0.1 + 1e-9 {
        40.0
    } else if nu <= 0.3 + 1e-9 {
        30.0
    } else {
        24.0
    }
}

/// The quantities measured, in the order of [`ShearRun::series`].
pub const QUANTITIES: [&str; 7] = ["theta", "pyy", "pxy", "n1", "a", "theta_rot", "s_y"];

/// One run: the block means of each quantity of [`QUANTITIES`].
#[derive(Clone, Debug)]
pub struct ShearRun {
    /// Block means, one vector per quantity.
    pub series: Vec<Vec<f64>>,
    /// Mean contacts per disc (= omega t_c).
    pub contacts: f64,
    /// Lees-Edwards speed used.
    pub speed: f64,
}

/// One shear run of model `M` at area fraction `nu`, contact restitution `e`, the target
/// temperature from the corrected theory at `e_theory`.
pub fn run<M: Model>(
    nu: f64,
    e: f64,
    e_theory: f64,
    seed: u64,
    plan: &ShearPlan,
) -> Result<ShearRun> {
    let side = side_for(nu);
    let mut spec = BoxSpec {
        nu,
        side,
        e,
        speed: 0.0,
    };
    let probe = spec.scene()?;
    let nu = area_fraction(&probe);
    let t_c = probe.contact_time();
    let theta_t = temperature_for_softness(nu, t_c, plan.softness);
    let c = super::theory(e_theory, CoefficientSet::Corrected)?;
    let a_t = shear_rate(&c, nu, theta_t);
    spec.speed = a_t * side / 2.0;
    let scene = spec.scene()?;
    let per_collision_steps = 1.0 / (collision_frequency(nu, theta_t) * scene.dt);
    let every = (per_collision_steps / plan.per_collision).round().max(1.0) as u64;
    let mut st = Storage::new::<M>(&scene);
    let mut sim = st.start::<M>(&scene, seed, theta_t, a_t)?;
    advance(&mut sim, (plan.warm * per_collision_steps).round() as u64)?;
    let samples = (plan.measure * plan.per_collision).round() as usize;
    let mut raw = vec![Vec::with_capacity(samples); QUANTITIES.len()];
    let mut contacts = 0.0;
    for _ in 0..samples {
        contacts += advance(&mut sim, every)?;
        let s = sample(&sim, a_t);
        let (s_y, _) = long_waves(&sim, &[(0, 1)]);
        let values = [
            s.theta,
            s.p[2],
            s.p[1],
            s.p[0] - s.p[2],
            s.a,
            s.theta_rot,
            s_y,
        ];
        for (r, v) in raw.iter_mut().zip(values) {
            r.push(v);
        }
    }
    Ok(ShearRun {
        series: raw.iter().map(|r| block_means(r, plan.blocks)).collect(),
        contacts: 2.0 * contacts / (samples.max(1) as f64 * scene.particles as f64),
        speed: spec.speed,
    })
}

/// A quantity over seeds: the estimate and the pooled within-run standard error.
#[derive(Clone, Copy, Debug, Default)]
pub struct Measured {
    /// Mean over seeds with its standard error.
    pub est: Estimate,
    /// Pooled block standard error.
    pub pooled: f64,
}

/// One row: a (nu, e) case over seeds, and the theory of both sets at the measured rate.
#[derive(Clone, Debug)]
pub struct ShearRow {
    /// Area fraction (as placed).
    pub nu: f64,
    /// Contact restitution.
    pub e: f64,
    /// The restitution the theory uses (bare e or e_eff).
    pub e_theory: f64,
    /// Discs, box side.
    pub discs: usize,
    /// Box side.
    pub side: f64,
    /// Lees-Edwards speed.
    pub speed: f64,
    /// The quantities of [`QUANTITIES`] over seeds.
    pub q: Vec<Measured>,
    /// S_y over the elastic S(0).
    pub s_ratio: f64,
    /// (theta of the last half of the blocks) / (the first half) - 1, mean over seeds.
    pub drift: f64,
    /// Mean contacts per disc.
    pub contacts: f64,
    /// Theory at the measured shear rate: printed, corrected.
    pub theory: [UniformShear<f64>; 2],
    /// The e of the corrected theory that gives each seed's theta at its shear rate, over
    /// the seeds that have one.
    pub e_fit: Estimate,
    /// Seeds for which no e in [0, 1) does (the DEM colder than the theory at e = 0).
    pub e_fit_none: usize,
    /// a / omega(nu, theta): the shear rate per collision frequency at the DEM's theta.
    pub a_over_omega: f64,
    /// The corrected theory's pieces at the DEM's own theta and a, DEM / theory: the mean
    /// pressure (P_xx + P_yy)/2 over p(nu) theta (the equation of state), P_xy over
    /// -mu theta^(1/2) a / 2 (the shear viscosity), the viscous heating -P_xy a over
    /// chi0 theta^(3/2) (the dissipation: in a steady state heating = dissipation).
    pub parts: [f64; 3],
    /// Seeds.
    pub seeds: usize,
}

impl ShearRow {
    /// Quantity `name` of [`QUANTITIES`].
    pub fn get(&self, name: &str) -> Measured {
        QUANTITIES
            .iter()
            .position(|q| *q == name)
            .map_or_else(Measured::default, |i| self.q[i])
    }
}

/// The e in [0, 1) for which the corrected uniform-shear theory at shear rate `a` has
/// temperature `theta` (theta rises monotonically with e, to infinity at e = 1); `None` when
/// even e = 0 gives a higher theta.
pub fn fit_e(nu: f64, a: f64, theta: f64) -> Result<Option<f64>> {
    let mut f = |e: f64| {
        Coefficients::new(e, CoefficientSet::Corrected)
            .map(|c| UniformShear::from_shear_rate(&c, nu, a).theta - theta)
    };
    match brent(&mut f, 0.0, 1.0 - 1e-9, 1e-10, 0.0, 200) {
        Ok(r) => Ok(Some(r.x)),
        Err(RootError::NoBracket { fa, .. }) if fa > 0.0 => Ok(None),
        Err(err) => Err(anyhow!(
            "no e gives theta = {theta} at nu = {nu}, a = {a}: {err}"
        )),
    }
}

/// The e at which the smooth DEM (`smooth`: rung 2's rows, those at `row`'s nu) has `row`'s
/// theta / a^2 (the shear-rate-free temperature of uniform shear): ln(theta / a^2) linear in
/// ln(1 - e^2) between the smooth runs' e, extrapolated from the nearest pair outside them.
/// Returns the e and whether it was extrapolated.
pub fn smooth_equivalent(row: &ShearRow, smooth: &[ShearRow]) -> Option<(f64, bool)> {
    let reduced = |r: &ShearRow| (r.get("theta").est.mean / r.get("a").est.mean.powi(2)).ln();
    let mut pts: Vec<(f64, f64)> = smooth
        .iter()
        .filter(|s| (s.nu - row.nu).abs() < 1e-9 && s.e < 1.0)
        .map(|s| ((1.0 - s.e * s.e).ln(), reduced(s)))
        .collect();
    if pts.len() < 2 {
        return None;
    }
    pts.sort_by(|a, b| a.0.total_cmp(&b.0));
    let y = reduced(row);
    // theta / a^2 falls with the dissipation 1 - e^2: find the segment that brackets y, or
    // the end segment nearest to it.
    let k = (0..pts.len() - 1)
        .find(|&k| (pts[k].1 - y) * (pts[k + 1].1 - y) <= 0.0)
        .unwrap_or(if y > pts[0].1 { 0 } else { pts.len() - 2 });
    let ((x0, y0), (x1, y1)) = (pts[k], pts[k + 1]);
    let x = x0 + (y - y0) * (x1 - x0) / (y1 - y0);
    let inside = x >= pts[0].0 && x <= pts[pts.len() - 1].0;
    let e2 = 1.0 - x.exp();
    (e2 >= 0.0 && x.is_finite()).then(|| (e2.sqrt(), !inside))
}

/// All seeds of one case with model `M`.
pub fn case<M: Model>(
    nu: f64,
    e: f64,
    e_theory: f64,
    seeds: usize,
    plan: &ShearPlan,
) -> Result<ShearRow> {
    let mut runs = Vec::with_capacity(seeds);
    for s in 0..seeds {
        runs.push(run::<M>(nu, e, e_theory, 2000 + s as u64, plan)?);
    }
    let side = side_for(nu);
    let scene = BoxSpec {
        nu,
        side,
        e,
        speed: 0.0,
    }
    .scene()?;
    let nu = area_fraction(&scene);
    let q: Vec<Measured> = (0..QUANTITIES.len())
        .map(|i| {
            let per_run: Vec<Estimate> = runs.iter().map(|r| Estimate::of(&r.series[i])).collect();
            let (est, pooled) = over_seeds(&per_run);
            Measured { est, pooled }
        })
        .collect();
    let k = runs.len() as f64;
    let a = q[4].est.mean;
    let theory = [CoefficientSet::Printed, CoefficientSet::Corrected]
        .map(|set| super::theory(e_theory, set).map(|c| UniformShear::from_shear_rate(&c, nu, a)));
    let [printed, corrected] = theory;
    let drift = runs
        .iter()
        .map(|r| {
            let t = &r.series[0];
            let h = t.len() / 2;
            let m = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
            m(&t[t.len() - h..]) / m(&t[..h]) - 1.0
        })
        .sum::<f64>()
        / k;
    let fits = runs
        .iter()
        .map(|r| {
            let m = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
            fit_e(nu, m(&r.series[4]), m(&r.series[0]))
        })
        .collect::<Result<Vec<Option<f64>>>>()?;
    let found: Vec<f64> = fits.iter().flatten().copied().collect();
    Ok(ShearRow {
        nu,
        e,
        e_theory,
        discs: scene.particles,
        side,
        speed: runs.iter().map(|r| r.speed).sum::<f64>() / k,
        s_ratio: q[6].est.mean / structure_factor_0(nu),
        drift,
        contacts: runs.iter().map(|r| r.contacts).sum::<f64>() / k,
        a_over_omega: a / collision_frequency(nu, q[0].est.mean),
        parts: {
            let c = super::theory(e_theory, CoefficientSet::Corrected)?.at(nu);
            let (theta, pyy, pxy, n1) =
                (q[0].est.mean, q[1].est.mean, q[2].est.mean, q[3].est.mean);
            [
                (pyy + n1 / 2.0) / (c.p.v * theta),
                pxy / (-c.mu.v * theta.sqrt() * a / 2.0),
                -pxy * a / (c.chi0.v * theta * theta.sqrt()),
            ]
        },
        q,
        theory: [printed?, corrected?],
        e_fit: Estimate::of(&found),
        e_fit_none: fits.len() - found.len(),
        seeds: runs.len(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_fitted_e_inverts_the_theory() {
        let c = Coefficients::new(0.83, CoefficientSet::Corrected).unwrap();
        let u = UniformShear::from_shear_rate(&c, 0.2, 0.07);
        let e = fit_e(0.2, 0.07, u.theta).unwrap().unwrap();
        assert!((e - 0.83).abs() < 1e-8, "{e}");
        let c0 = Coefficients::new(0.0, CoefficientSet::Corrected).unwrap();
        let cold = UniformShear::from_shear_rate(&c0, 0.2, 0.07).theta * 0.9;
        assert_eq!(fit_e(0.2, 0.07, cold).unwrap(), None);
    }

    #[test]
    fn boxes_shrink_with_density() {
        assert_eq!(side_for(0.05), 40.0);
        assert_eq!(side_for(0.3), 30.0);
        assert_eq!(side_for(0.4), 24.0);
    }
}
