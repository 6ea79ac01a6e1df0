//! Hertz-Mindlin: Hertz's normal force with a viscoelastic dashpot and a Mindlin-type
//! tangential spring with history, as LAMMPS's `pair_style gran/hertz/history` defines them
//! (Silbert, Grest et al., Phys. Rev. E 64, 051302 (2001), eq. (3)-(4); LAMMPS
//! `src/GRANULAR/pair_gran_hertz_history.cpp`).
//!
//! Conventions (n, t, delta, v_n, v_t) as in [`contact`](super). With the contact radius
//! a = sqrt(R* delta), R* = R_i R_j / (R_i + R_j) = sigma / 4 for two discs of diameter sigma,
//! the force on i is
//!
//! ```text
//! F_n = max(0, a (k_n delta - eta_n v_n))       Hertz spring ~ delta^{3/2}, dashpot ~ sqrt(delta)
//! u_t <- u_t + v_t dt                           the tangential history (stretch along t)
//! F_t = -a (k_t u_t + eta_t v_t)                Mindlin-type spring, stiffness k_t a ~ sqrt(delta)
//! if |F_t| > mu F_n:                            Coulomb sliding: the history is rescaled so that
//!     u_t <- (mu F_n / |F_t|) (u_t + eta_t v_t / k_t) - eta_t v_t / k_t
//!     F_t <- F_t mu F_n / |F_t|                 spring plus dashpot equal the sliding force
//! F_i = F_n n + F_t t,   torque on i and on j: -(sigma/2) F_t
//! ```
//!
//! exactly LAMMPS's `polyhertz` factor a applied to its `hooke/history` force, with the normal
//! force clamped at zero and the shear history rescaled on sliding as LAMMPS does (the sliding
//! force is set to +-mu F_n directly, equal in exact arithmetic to LAMMPS's F_t mu F_n / |F_t|,
//! whose ratio underflows for a tiny limit). In 2D the
//! history is one number (the stretch along t), so LAMMPS's projection of the 3D shear vector
//! onto the tangent plane is implicit.
//!
//! ## Parameters and units
//!
//! LAMMPS writes the dashpots per unit effective mass, m_eff gamma_n; here they are forces per
//! unit a and velocity, so that the law, like the linear one, does not depend on the masses:
//! eta_n = m_eff gamma_n (for two free discs of mass m, m_eff = m / 2), eta_t = m_eff gamma_t.
//! In the kernel's units (sigma = 1, m = 1, time 2 sigma / U; crate docs) k_n and k_t are in
//! m / (sigma t^2) (force per area: LAMMPS's kn, kt "in pressure units") and eta_n, eta_t in
//! m / (sigma t). LAMMPS's defaults are k_t = 2 k_n / 7 and gamma_t = gamma_n / 2.
//!
//! ## Discs in 2D
//!
//! The discs are treated as the equatorial sections of spheres of the same diameter, as LAMMPS
//! does in 2D and MercuryDPM for its 2D Hertz law: a = sqrt(R* delta) is the contact radius of
//! those spheres, and the forces are forces (not per unit length), acting on discs of mass m
//! and moment of inertia I. (Two elastic cylinders, the strict 2D Hertz problem, have a
//! force nearly linear in delta; this law is the sphere's.)
//!
//! ## The collision it implies
//!
//! A head-on collision of two discs of reduced mass m* = m/2 at speed v obeys
//! m* delta'' = -a (k_n delta + eta_n delta'). Undamped, energy conservation gives the largest
//! overlap delta_max = (5 m* v^2 / (4 K))^{2/5} with K = k_n sqrt(R*), e = 1, and the contact time
//!
//! ```text
//! t_c = 2 (delta_max / v) int_0^1 (1 - x^{5/2})^{-1/2} dx = 2.9432751843 delta_max / v
//!     = 2.9432751843 (5 m* / (4 K))^{2/5} v^{-1/5}
//! ```
//!
//! (the integral is (2/5) B(2/5, 1/2) = 1.4716375922); with k_n = (4/3) E* it is the classical
//! 3D 2.87 (m*^2/(R* E*^2 v))^{1/5}, the same ODE as for spheres.
//! Damped, scaling delta by delta_max and t by delta_max / v turns the dashpot's coefficient into
//! eta_n sqrt(R*) delta_max^{3/2} / (m* v) ~ v^{1/5}: this dashpot's restitution decreases
//! slowly with the impact speed (only a dashpot ~ delta^{1/4}, Tsuji's, gives an e independent
//! of v). [`ContactLaw::contact_time`] returns the undamped t_c at the parameters'
//! `impact_speed`.
//!
//! ## The step
//!
//! Unlike the linear law, nothing jumps when a contact begins or ends (a -> 0 takes the spring
//! and both dashpots to zero), so the force is the plain evaluation at the step, without the
//! linear law's window weighting.

use super::{normal_frame, ContactForce, ContactLaw, PairKinematics};
use crate::dem::model::Model;
use crate::dem::params::{non_negative, positive, ParamError};
use crate::Real;

/// 2 (2/5) B(2/5, 1/2): t_c = `HERTZ_TIME` delta_max / v for the undamped Hertz collision.
pub const HERTZ_TIME: f64 = 2.943_275_184_324_704_7;

/// The parameters of the Hertz-Mindlin law (module docs for the formulas and units).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct HertzParams<R> {
    /// Normal stiffness k_n (> 0), force per area: F_n = k_n a delta.
    pub k_n: R,
    /// Normal dashpot eta_n (>= 0): -eta_n a v_n (LAMMPS's m_eff gamma_n).
    pub eta_n: R,
    /// Tangential stiffness k_t (> 0): -k_t a u_t. LAMMPS's default 2 k_n / 7.
    pub k_t: R,
    /// Tangential dashpot eta_t (>= 0): -eta_t a v_t. LAMMPS's default eta_n / 2.
    pub eta_t: R,
    /// Coulomb friction coefficient mu (>= 0).
    pub mu: R,
    /// Disc diameter sigma (> 0).
    pub diameter: R,
    /// The impact speed (> 0) the contact time, and so the step check, refers to.
    pub impact_speed: R,
}

impl<R: Real> HertzParams<R> {
    /// A reference set in the kernel's units: k_n = 5e4 (undamped t_c = 0.04246 at v = 1,
    /// about the thesis law's 0.0406), eta_n = 30 (e = 0.949 head-on at v = 1), LAMMPS's k_t = 2 k_n / 7 and eta_t = eta_n / 2,
    /// mu = 0.2, sigma = 1, impact speed 1 (the wall speed).
    pub fn reference() -> Self {
        let k_n = R::from_f64(5.0e4);
        let eta_n = R::from_f64(30.0);
        Self {
            k_n,
            eta_n,
            k_t: k_n * R::TWO / R::from_f64(7.0),
            eta_t: eta_n * R::HALF,
            mu: R::from_f64(0.2),
            diameter: R::ONE,
            impact_speed: R::ONE,
        }
    }

    /// sqrt(R*) = sqrt(sigma / 4).
    fn root_radius(&self) -> R {
        (self.diameter * R::from_f64(0.25)).sqrt()
    }
}

/// The validated Hertz-Mindlin law.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct HertzMindlin<R> {
    params: HertzParams<R>,
    /// sqrt(R*), so that a = sqrt(R*) sqrt(delta).
    root_radius: R,
}

impl<R: Real> ContactLaw<R> for HertzMindlin<R> {
    type Params = HertzParams<R>;
    const NAME: &'static str = "hertz";

    fn new(p: &HertzParams<R>) -> Result<Self, ParamError> {
        positive("k_n", p.k_n)?;
        non_negative("eta_n", p.eta_n)?;
        positive("k_t", p.k_t)?;
        non_negative("eta_t", p.eta_t)?;
        non_negative("mu", p.mu)?;
        positive("diameter", p.diameter)?;
        positive("impact_speed", p.impact_speed)?;
        Ok(Self {
            params: *p,
            root_radius: p.root_radius(),
        })
    }

    fn params(&self) -> &HertzParams<R> {
        &self.params
    }

    fn diameter(p: &HertzParams<R>) -> R {
        p.diameter
    }

    /// The undamped t_c (module docs) at `impact_speed`.
    fn contact_time(p: &HertzParams<R>, m_red: R) -> R {
        let v = p.impact_speed;
        let stiffness = p.k_n * p.root_radius();
        let reach = R::from_f64(1.25) * m_red * v * v / stiffness;
        R::from_f64(HERTZ_TIME) * reach.powf(R::from_f64(0.4)) / v
    }

    #[inline(always)]
    fn force<M: Model>(&self, k: &PairKinematics<R>, u_t: R, dt: R) -> Option<ContactForce<R>> {
        let p = &self.params;
        let r2 = k.dx * k.dx + k.dy * k.dy;
        if !(r2 < p.diameter * p.diameter) {
            return None;
        }
        let (r, nx, ny) = normal_frame(k.dx, k.dy, r2);
        let overlap = p.diameter - r;
        let a = self.root_radius * overlap.sqrt();
        let v_n = k.dvx * nx + k.dvy * ny;
        let f_n = (a * (p.k_n * overlap - p.eta_n * v_n)).max(R::ZERO);
        if !M::ROTATION {
            return Some(ContactForce {
                fx: f_n * nx,
                fy: f_n * ny,
                f_n,
                overlap,
                ..ContactForce::default()
            });
        }
        let (tx, ty) = (-ny, nx);
        let half_d = p.diameter * R::HALF;
        let v_t = k.dvx * tx + k.dvy * ty - half_d * k.spin_sum;
        let mut u = u_t + v_t * dt;
        let mut f_t = -a * (p.k_t * u + p.eta_t * v_t);
        let limit = p.mu * f_n;
        let sliding = f_t.abs() > limit;
        if sliding {
            // F_t = +-mu F_n directly rather than LAMMPS's F_t (mu F_n / |F_t|): the same in
            // exact arithmetic, but the ratio underflows for a tiny limit and a huge trial force.
            let scale = limit / f_t.abs();
            let lag = p.eta_t * v_t / p.k_t;
            u = scale * (u + lag) - lag;
            f_t = if f_t < R::ZERO { -limit } else { limit };
        }
        Some(ContactForce {
            fx: f_n * nx + f_t * tx,
            fy: f_n * ny + f_t * ty,
            torque: -half_d * f_t,
            f_n,
            f_t,
            u_t: u,
            overlap,
            sliding,
        })
    }

    /// (2/5) k_n sqrt(R*) delta^{5/2} (the Hertz spring's potential) and k_t a u_t^2 / 2 (the
    /// tangential spring at the current contact radius).
    fn energy(&self, overlap: R, u_t: R) -> [R; 2] {
        let p = &self.params;
        let a = self.root_radius * overlap.sqrt();
        [
            R::from_f64(0.4) * p.k_n * a * overlap * overlap,
            R::HALF * p.k_t * a * u_t * u_t,
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dem::model::Frictional;

    fn law() -> HertzMindlin<f64> {
        HertzMindlin::new(&HertzParams::reference()).unwrap()
    }

    #[test]
    fn static_overlap_gives_the_hertz_force() {
        // delta = 0.01, sigma = 1: a = sqrt(0.25 * 0.01) = 0.05, F_n = 0.05 * 5e4 * 0.01 = 25.
        let k = PairKinematics {
            dx: 0.99,
            ..Default::default()
        };
        let c = law().force::<Frictional>(&k, 0.0, 1e-3).unwrap();
        assert!((c.f_n - 25.0).abs() < 1e-9, "{c:?}");
        assert_eq!((c.f_t, c.torque), (0.0, 0.0));
    }

    #[test]
    fn sliding_rescales_the_history_to_the_coulomb_force() {
        // v_t = 10 at delta = 0.01: a = 0.05, the trial -a (k_t v_t dt + eta_t v_t) = -14.64
        // exceeds mu F_n = 5; after the rescaling spring plus dashpot give exactly -5.
        let k = PairKinematics {
            dx: 0.99,
            dvy: 10.0,
            ..Default::default()
        };
        let l = law();
        let c = l.force::<Frictional>(&k, 0.0, 1e-3).unwrap();
        let p = l.params();
        assert!(c.sliding && (c.f_t + p.mu * c.f_n).abs() < 1e-9, "{c:?}");
        let again = -0.05 * (p.k_t * c.u_t + p.eta_t * 10.0);
        assert!((again - c.f_t).abs() < 1e-9, "{again} vs {c:?}");
    }

    #[test]
    fn validation_names_the_bad_parameter() {
        let mut p = HertzParams::<f64>::reference();
        p.k_t = 0.0;
        assert_eq!(HertzMindlin::new(&p), Err(ParamError::NotPositive("k_t")));
    }
}
