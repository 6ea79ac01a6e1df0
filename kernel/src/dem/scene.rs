//! A scene: everything that defines a simulation except its state, checked once.

use super::boundary::{Boundary, WallParams};
use super::contact::{ContactLaw, ContactParams, LinearSpringDashpot};
use super::error::SetupError;
use super::params::{non_negative, positive};
use crate::Real;

/// The time integrator (module [`integrate`](super::integrate)).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Integrator {
    /// Adams-Bashforth-2 velocities, trapezoid positions (thesis (2.39)-(2.40)).
    #[default]
    AdamsBashforth2,
    /// Velocity Verlet with a predicted velocity for the dashpot.
    VelocityVerlet,
}

/// A scene's parameters with contact law `L` (the thesis's linear spring-dashpot unless named).
/// Defaults follow the thesis (table 4.1, 4.2).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Scene<R: Real, L: ContactLaw<R> = LinearSpringDashpot<R>> {
    /// The contact law's parameters.
    pub contact: L::Params,
    /// Particle mass m (> 0). Thesis: 1.
    pub mass: R,
    /// Particle moment of inertia I (> 0). Thesis: m sigma^2 / 8 (a disc).
    pub inertia: R,
    /// Number of free discs N. Thesis: 5000.
    pub particles: usize,
    /// Box width W (periodic in x). Thesis: 180.
    pub width: R,
    /// Box height Delta (wall to wall, or the Lees-Edwards period). Thesis: 180.
    pub height: R,
    /// The y boundary.
    pub boundary: Boundary<R>,
    /// The integrator.
    pub integrator: Integrator,
    /// Time step dt (> 0, below t_c / 10). The thesis gives none; granshear uses t_c / 50.
    pub dt: R,
    /// Neighbour-list skin (> 0): pairs within sigma + skin are listed. Default 0.25, the
    /// fastest on the thesis scene (docs/PERFORMANCE.md: 0.2-0.25 beat LAMMPS's usual 0.4 by 7%
    /// on the clock, fewer pairs to scan outweighing more rebuilds).
    pub skin: R,
}

impl<R: Real> Scene<R> {
    /// The thesis's shear cell (tables 4.1, 4.2): 5000 discs in 180 x 180 between bumpy walls,
    /// Adams-Bashforth-2, dt = t_c / 50.
    pub fn thesis() -> Self {
        let contact = ContactParams::thesis();
        Self {
            contact,
            mass: R::ONE,
            inertia: R::ONE / R::from_f64(8.0),
            particles: 5000,
            width: R::from_f64(180.0),
            height: R::from_f64(180.0),
            boundary: Boundary::Walls(WallParams::thesis()),
            integrator: Integrator::AdamsBashforth2,
            dt: LinearSpringDashpot::contact_time(&contact, R::HALF) / R::from_f64(50.0),
            skin: R::from_f64(0.25),
        }
    }
}

impl<R: Real, L: ContactLaw<R>> Scene<R, L> {
    /// The thesis's shear cell ([`Scene::thesis`]) with the contact law `contact` in place of
    /// the thesis's, and dt = t_c / 50 of that law.
    pub fn with_contact(contact: L::Params) -> Self {
        let mut s = Scene::<R>::thesis().with_law::<L>(contact);
        s.dt = L::contact_time(&contact, R::HALF) / R::from_f64(50.0);
        s
    }

    /// This scene with the contact law `L2` and its parameters `contact` in place of this
    /// one's; every other field as it is (dt included: check it with [`validate`](Self::validate)).
    pub fn with_law<L2: ContactLaw<R>>(&self, contact: L2::Params) -> Scene<R, L2> {
        Scene {
            contact,
            mass: self.mass,
            inertia: self.inertia,
            particles: self.particles,
            width: self.width,
            height: self.height,
            boundary: self.boundary,
            integrator: self.integrator,
            dt: self.dt,
            skin: self.skin,
        }
    }

    /// The contact time t_c of two free discs ([`ContactLaw::contact_time`]; for the linear
    /// law (3.25), or for a critically or overdamped one the undamped half period
    /// pi sqrt(M / k_n)).
    pub fn contact_time(&self) -> R {
        L::contact_time(&self.contact, self.mass * R::HALF)
    }

    /// The disc diameter sigma (the contact law's).
    #[inline(always)]
    pub fn diameter(&self) -> R {
        L::diameter(&self.contact)
    }

    /// Wall discs per wall: round(W / sigma) (0 for Lees-Edwards).
    pub fn wall_discs(&self) -> usize {
        match self.boundary {
            Boundary::Walls(_) => {
                let n = (self.width / self.diameter() + R::HALF).floor().to_f64();
                if n >= 1.0 {
                    n.min(1e9) as usize
                } else {
                    0
                }
            }
            Boundary::LeesEdwards { .. } => 0,
        }
    }

    /// All discs the storage must hold: particles and wall discs.
    pub fn discs(&self) -> usize {
        self.particles.saturating_add(2 * self.wall_discs())
    }

    /// Checks every parameter; returns the validated contact law.
    pub fn validate(&self) -> Result<L, SetupError> {
        let law = L::new(&self.contact)?;
        positive("mass", self.mass)?;
        positive("inertia", self.inertia)?;
        positive("width", self.width)?;
        positive("height", self.height)?;
        positive("dt", self.dt)?;
        positive("skin", self.skin)?;
        match self.boundary {
            Boundary::Walls(w) => {
                non_negative("wall speed", w.speed)?;
                non_negative("wall gamma", w.gamma)?;
                positive("wall mass ratio", w.mass_ratio)?;
            }
            Boundary::LeesEdwards { speed } => {
                non_negative("Lees-Edwards speed", speed)?;
            }
        }
        if !(self.dt * R::from_f64(10.0) <= self.contact_time()) {
            return Err(SetupError::StepTooLarge);
        }
        let speed = match self.boundary {
            Boundary::Walls(w) => w.speed,
            Boundary::LeesEdwards { speed } => speed,
        };
        if !(speed * self.dt <= self.diameter() * R::HALF) {
            return Err(SetupError::WallTooFast);
        }
        Ok(law)
    }
}
