//! Homogeneous DEM boxes for the ladder: a doubly periodic square (Lees-Edwards images, at rest
//! for free cooling, sliding for simple shear) with the thesis's contact law at a target
//! restitution, and the whole-box observables of one snapshot.
//!
//! - The contact: k_n = 3000, eta_n from the target e (the kernel's inverse of (3.26) with the
//!   overlap-zero end of contact of the linear law, `collision::normal::eta_n_for`), k_t = k_n/4,
//!   eta_t = eta_n/2, mu = 0.2 (the frictional model only), dt = t_c / 50 of that contact.
//! - Softness: the kinetic theory is for hard discs. A soft disc spends the fraction
//!   omega t_c of its time in contact (omega the collision frequency), and the DEM approaches the
//!   hard-disc limit as that goes to zero. Every case is run at the temperature where the
//!   theory's omega t_c equals one chosen value (default 0.03): the shear rate is then set by the
//!   theory's uniform-shear balance at that temperature, and every case has the same softness and
//!   costs the same number of steps per collision. The measured mean contacts per disc
//!   (= omega t_c) is reported beside each result.
//! - Temperature: theta = <|c - u|^2> with u the imposed profile (a y, 0) plus the snapshot's
//!   mean velocity, the two removed degrees of freedom corrected for (sum over N - 1 discs).
//! - Stress: the pressure tensor of the whole box, kinetic (m C C) plus contact virial (r F over
//!   the touching pairs, r = x_i - x_j the branch vector, F the force on i), per box area, divided
//!   by rho_p = 4/pi into the kinetic theory's units (README, "Units and conventions").

use anyhow::{anyhow, Result};
use granshear_kernel::collision::normal::{eta_n_for, EndOfContact};
use granshear_kernel::dem::{Boundary, Capacity, Model, Scene, Sim};
use granshear_kernel::rng::Rng;
use granshear_kernel::theory::coeffs::radial;
use std::f64::consts::{FRAC_PI_4, PI};

/// m / (pi sigma^2 / 4): DEM stress / RHO_P is the theory's.
pub const RHO_P: f64 = 4.0 / PI;

/// One homogeneous box.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoxSpec {
    /// Target area fraction (the box holds round(nu L^2 / (pi/4)) discs).
    pub nu: f64,
    /// Side L of the square box.
    pub side: f64,
    /// Normal restitution of the contact law (head-on, two free discs).
    pub e: f64,
    /// Lees-Edwards speed U/2: the image above moves at +2 speed, shear rate 2 speed / L.
    pub speed: f64,
}

impl BoxSpec {
    /// The kernel scene: the thesis's contact law at restitution `e`, dt = t_c / 50.
    pub fn scene(&self) -> Result<Scene<f64>> {
        let mut s = Scene::<f64>::thesis();
        s.particles = (self.nu * self.side * self.side / FRAC_PI_4).round() as usize;
        s.width = self.side;
        s.height = self.side;
        s.boundary = Boundary::LeesEdwards { speed: self.speed };
        s.contact.eta_n = eta_n_for(self.e, s.contact.k_n, 0.5, EndOfContact::OverlapZero)
            .map_err(|err| anyhow!("no eta_n gives e = {}: {err}", self.e))?;
        s.contact.eta_t = s.contact.eta_n / 2.0;
        s.dt = s.contact_time() / 50.0;
        s.validate()
            .map_err(|err| anyhow!("box nu = {}, L = {}: {err}", self.nu, self.side))?;
        Ok(s)
    }
}

/// The area fraction a scene actually has (its disc count rounded).
pub fn area_fraction(s: &Scene<f64>) -> f64 {
    s.particles as f64 * FRAC_PI_4 * s.contact.diameter.powi(2) / (s.width * s.height)
}

/// Collision frequency per disc of 2D hard discs (Enskog): omega = sqrt(2 pi) n g(nu)
/// sqrt(theta), n = 4 nu / pi (sigma = m = 1; theta = <|c|^2>, so the relative speed has mean
/// sqrt(pi theta / 2) and the cross-section is 2 sigma).
pub fn collision_frequency(nu: f64, theta: f64) -> f64 {
    (2.0 * PI).sqrt() * (4.0 * nu / PI) * radial(nu).v * theta.sqrt()
}

/// The temperature at which omega t_c = `softness`.
pub fn temperature_for_softness(nu: f64, t_c: f64, softness: f64) -> f64 {
    let per_sqrt_theta = collision_frequency(nu, 1.0);
    (softness / (t_c * per_sqrt_theta)).powi(2)
}

/// Owned buffers for one simulation.
pub struct Storage {
    reals: Vec<f64>,
    indices: Vec<u32>,
    cap: Capacity,
}

impl Storage {
    /// Sized for `scene` and model `M` (24 neighbour entries per disc, cells of side >= the
    /// cutoff).
    pub fn new<M: Model>(scene: &Scene<f64>) -> Self {
        let cutoff = scene.contact.diameter + scene.skin;
        let cells = ((scene.width / cutoff).floor().max(1.0)
            * (scene.height / cutoff).floor().max(1.0)) as usize;
        let cap = Capacity::new(scene.discs(), 24, cells.max(16));
        let size = cap.storage::<M>();
        Self {
            reals: vec![0.0; size.reals],
            indices: vec![0; size.indices],
            cap,
        }
    }

    /// A simulation of `scene` in these buffers, started from random positions (seed `seed`),
    /// Maxwellian velocities of temperature `theta` and the shear profile vx += `a` y.
    pub fn start<M: Model>(
        &mut self,
        scene: &Scene<f64>,
        seed: u64,
        theta: f64,
        a: f64,
    ) -> Result<Sim<'_, f64, M>> {
        let mut sim = Sim::<f64, M>::new(scene, &self.cap, &mut self.reals, &mut self.indices)
            .map_err(|err| anyhow!("setting up the box: {err}"))?;
        sim.randomize(&mut Rng::new(seed), theta)
            .map_err(|err| anyhow!("placing the discs: {err}"))?;
        if a != 0.0 {
            let n = sim.particles().id.len();
            for id in 0..n {
                let p = sim.particles();
                let Some(slot) = p.id.iter().position(|&k| k as usize == id) else {
                    continue;
                };
                let ([x, y], [vx, vy]) = (p.pos[slot], p.vel[slot]);
                sim.set_particle(id, (x, y), (vx + a * y, vy), 0.0);
            }
        }
        Ok(sim)
    }
}

/// Runs `steps` steps and returns the mean number of touching pairs per step.
pub fn advance<M: Model>(sim: &mut Sim<'_, f64, M>, steps: u64) -> Result<f64> {
    let mut pairs = 0u64;
    for _ in 0..steps {
        let r = sim
            .step()
            .map_err(|err| anyhow!("the DEM stopped at t = {:.3}: {err}", sim.clock().time))?;
        pairs += u64::from(r.contacts);
    }
    Ok(pairs as f64 / steps.max(1) as f64)
}

/// The whole-box observables of one snapshot, in the theory's units.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Sample {
    /// theta = <|c - u|^2>.
    pub theta: f64,
    /// theta_rot = (I/m) <(omega - <omega>)^2> (zero for smooth discs).
    pub theta_rot: f64,
    /// P_xx, P_xy, P_yy per rho_p.
    pub p: [f64; 3],
    /// Least-squares slope du_x/dy of this snapshot's disc velocities.
    pub a: f64,
}

/// The snapshot's [`Sample`], fluctuations taken about the profile (`a_imposed` y, 0) plus the
/// mean velocity.
pub fn sample<M: Model>(sim: &Sim<'_, f64, M>, a_imposed: f64) -> Sample {
    let s = sim.scene();
    let p = sim.particles();
    let n = p.vel.len() as f64;
    let (mut mx, mut my, mut sy, mut syy, mut sxy_fit, mut svx) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    for (&[_, y], &[vx, vy]) in p.pos.iter().zip(p.vel) {
        mx += vx - a_imposed * y;
        my += vy;
        sy += y;
        syy += y * y;
        sxy_fit += y * vx;
        svx += vx;
    }
    let (mx, my) = (mx / n, my / n);
    let (mut kxx, mut kxy, mut kyy) = (0.0, 0.0, 0.0);
    for (&[_, y], &[vx, vy]) in p.pos.iter().zip(p.vel) {
        let (cx, cy) = (vx - a_imposed * y - mx, vy - my);
        kxx += cx * cx;
        kxy += cx * cy;
        kyy += cy * cy;
    }
    let area = s.width * s.height;
    // Two of the 2N velocity components went into the mean: each sum over N - 1 discs.
    let dof = n / (n - 1.0);
    let (mut cxx, mut cxy, mut cyy) = (0.0, 0.0, 0.0);
    sim.for_each_contact(|c| {
        cxx += c.branch[0] * c.force.fx;
        cxy += c.branch[0] * c.force.fy;
        cyy += c.branch[1] * c.force.fy;
    });
    let per = 1.0 / (area * RHO_P);
    let kin = s.mass * dof * per;
    let theta_rot = if M::ROTATION && !p.spin.is_empty() {
        let w = p.spin.iter().sum::<f64>() / n;
        let w2 = p.spin.iter().map(|o| (o - w).powi(2)).sum::<f64>();
        s.inertia / s.mass * w2 / (n - 1.0)
    } else {
        0.0
    };
    let var_y = syy / n - (sy / n).powi(2);
    Sample {
        theta: (kxx + kyy) / (n - 1.0),
        theta_rot,
        p: [
            kin * kxx + per * cxx,
            kin * kxy + per * cxy,
            kin * kyy + per * cyy,
        ],
        a: (sxy_fit / n - sy / n * svx / n) / var_y,
    }
}

/// Long-wave content of a snapshot at the wavevectors 2 pi (i, j) / L of `ks`: the density
/// modes sum_k |sum_i exp(-i k.x_i)|^2 / N (each term is the structure factor S(k), order one in
/// a homogeneous gas) and the flow modes sum_k |sum_i v_i exp(-i k.x_i)|^2 / (N theta) (each term
/// 1 for uncorrelated velocities, larger when a mean flow, a vortex or a shear band, grows).
pub fn long_waves<M: Model>(sim: &Sim<'_, f64, M>, ks: &[(i32, i32)]) -> (f64, f64) {
    let s = sim.scene();
    let p = sim.particles();
    let n = p.vel.len() as f64;
    let theta = p.vel.iter().map(|v| v[0] * v[0] + v[1] * v[1]).sum::<f64>() / n;
    let (kx0, ky0) = (2.0 * PI / s.width, 2.0 * PI / s.height);
    let (mut density, mut flow) = (0.0, 0.0);
    for &(i, j) in ks {
        let (kx, ky) = (kx0 * f64::from(i), ky0 * f64::from(j));
        let (mut rc, mut rs, mut ac, mut as_, mut bc, mut bs) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
        for (&[x, y], &[vx, vy]) in p.pos.iter().zip(p.vel) {
            let (sn, cs) = (kx * x + ky * y).sin_cos();
            rc += cs;
            rs += sn;
            ac += vx * cs;
            as_ += vx * sn;
            bc += vy * cs;
            bs += vy * sn;
        }
        density += (rc * rc + rs * rs) / n;
        flow += (ac * ac + as_ * as_ + bc * bc + bs * bs) / (n * theta);
    }
    (density, flow)
}

/// The structure factor at k -> 0 of elastic hard discs at `nu`, 1 / d(nu Z)/d nu with the
/// compressibility factor Z = 1 + 2 nu g(nu) of (5.13): the density modes' reference.
pub fn structure_factor_0(nu: f64) -> f64 {
    let g = radial(nu);
    1.0 / (1.0 + 4.0 * nu * g.v + 2.0 * nu * nu * g.d)
}

#[cfg(test)]
mod tests {
    use super::*;
    use granshear_kernel::dem::Smooth;

    #[test]
    fn the_box_has_the_target_restitution_and_density() {
        let spec = BoxSpec {
            nu: 0.1,
            side: 30.0,
            e: 0.7,
            speed: 0.0,
        };
        let s = spec.scene().unwrap();
        assert_eq!(s.particles, 115);
        assert!((area_fraction(&s) - 0.1).abs() < 5e-4);
        let law = granshear_kernel::collision::normal::NormalContact::new(
            s.contact.k_n,
            s.contact.eta_n,
            0.5,
        )
        .unwrap();
        assert!((law.e - 0.7).abs() < 1e-12);
        assert!((s.dt * 50.0 - law.t_c).abs() < 1e-15);
    }

    #[test]
    fn a_maxwellian_start_has_its_temperature_and_no_stress_from_the_profile() {
        let spec = BoxSpec {
            nu: 0.1,
            side: 30.0,
            e: 0.9,
            speed: 1.5,
        };
        let scene = spec.scene().unwrap();
        let mut st = Storage::new::<Smooth>(&scene);
        let a = 2.0 * spec.speed / spec.side;
        let sim = st.start::<Smooth>(&scene, 7, 2.0, a).unwrap();
        let s = sample(&sim, a);
        // 115 discs: theta within a few sigma of 2 (relative sd ~ 1/sqrt(115)); the imposed
        // profile is measured and removed.
        assert!((s.theta / 2.0 - 1.0).abs() < 0.3, "{s:?}");
        assert!((s.a / a - 1.0).abs() < 0.5, "{s:?}");
        // Dilute, no contacts yet: P_yy = nu theta_yy with theta_yy ~ theta / 2.
        assert!((s.p[2] / (0.1 * s.theta / 2.0) - 1.0).abs() < 0.4, "{s:?}");
        let (d, f) = long_waves(&sim, &[(1, 0), (0, 1)]);
        assert!(d > 0.0 && d < 12.0 && f > 0.0, "{d} {f}");
    }

    #[test]
    fn softness_sets_the_temperature() {
        let t = temperature_for_softness(0.2, 0.04, 0.03);
        assert!((collision_frequency(0.2, t) * 0.04 - 0.03).abs() < 1e-14);
        // Elastic hard discs: S(0) falls from 1 with density.
        assert!((structure_factor_0(0.0) - 1.0).abs() < 1e-15);
        assert!(structure_factor_0(0.4) < 0.2);
    }
}
