//! The thesis's contact law: a linear normal spring-dashpot, a tangential spring with history
//! and Coulomb sliding (thesis sec. 2.2.1, (2.5)-(2.10), 2D form (2.33)-(2.36)).
//!
//! Conventions (n, t, delta, v_n, v_t) as in [`contact`](super). Forces on i (j feels the
//! opposite):
//!
//! ```text
//! F_n = k_n delta - w eta_n v_n                       (2.5), repulsive when positive
//! u_t <- u_t + v_t dt                                 tangential displacement (history)
//! F_t = -k_t u_t - w eta_t v_t, |F_t| <= mu |F_n|     (2.6), Coulomb sliding beyond
//! F_i = F_n n + F_t t,   torque on i and on j: -(sigma/2) F_t   (2.9)-(2.10), (2.36)
//! ```
//!
//! The tangential part (the spring's stretch, Coulomb sliding and the step in which F_n passes
//! through zero) is in [`friction`](crate::dem::friction). The stored history u_t is the stretch at
//! the end of the step's window, half a step after the evaluation.
//!
//! ## The step in which a contact begins or ends
//!
//! The dashpot force jumps from 0 to -eta v_n when a contact begins and back when it ends.
//! Both integrators accumulate the impulse as dt times the force at the steps (a midpoint rule:
//! each step stands for a window of width dt around it), which is only first-order accurate
//! across a jump. The law therefore weights the dashpot by the fraction of that window the pair
//! is actually in contact, estimated from the overlap and its rate: with s = delta / (|v_n| dt)
//! the time since first touch (approaching) or until separation (receding) in steps,
//!
//! ```text
//! w = 1/2 + s   if s < 1   (the contact began or will end within a step)
//! w = 1         otherwise.
//! ```
//!
//! (For s in (1/2, 1) the neighbouring step is out of contact, so this step also carries the part
//! of that step's window that is in contact.) The first increment of u_t likewise counts only the
//! time since first touch. At separation the tangential spring force also drops to zero at once
//! (its stretch is not zero then), so in a receding step with s < 1 the tangential spring is
//! weighted by w too. This makes the restitution second-order in dt (measured in the
//! tests) instead of first-order. w >= 1/2 > 0, so the dashpot never adds energy.
//!
//! ## Totality
//!
//! The force is defined for every input (the frame from [`normal_frame`]); the force floor
//! `-MAX` of the linear normal force keeps an overflowing pull finite.

use super::{normal_frame, ContactForce, ContactLaw, PairKinematics};
use crate::collision::normal::NormalContact;
use crate::dem::friction::{tangential, Tangential, Window};
use crate::dem::model::Model;
use crate::dem::params::{non_negative, positive, ParamError};
use crate::Real;

/// What the normal force does when the dashpot would pull the discs together.
///
/// With the linear law (2.5) the force k_n delta - eta_n v_n turns attractive near the end of a
/// contact, while the discs still overlap but separate fast. The linear oscillator that gives
/// the analytic restitution e = exp(-pi a / b) (3.26) includes that pull, so [`Linear`] is the
/// thesis's model and the default. [`Repulsive`] clamps the force at zero (the contact then ends,
/// in effect, when the force vanishes), as many DEM codes do; its restitution is higher.
///
/// [`Linear`]: NormalForce::Linear
/// [`Repulsive`]: NormalForce::Repulsive
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum NormalForce {
    /// F_n = k_n delta - eta_n v_n while delta > 0, attractive or not (thesis (2.5)).
    #[default]
    Linear,
    /// F_n = max(0, k_n delta - eta_n v_n): never attractive.
    Repulsive,
}

/// The contact parameters of a scene (thesis table 4.2 and (3.24), (3.30)).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ContactParams<R> {
    /// Normal spring stiffness k_n (> 0). Thesis: 3000.
    pub k_n: R,
    /// Normal dashpot coefficient eta_n (>= 0), a force per unit relative normal velocity (not
    /// per unit reduced mass). Thesis: 3.
    pub eta_n: R,
    /// Tangential spring stiffness k_t (>= 0). Thesis: k_n / 4.
    pub k_t: R,
    /// Tangential dashpot coefficient eta_t (>= 0). Thesis: eta_n / 2.
    pub eta_t: R,
    /// Coulomb friction coefficient mu (>= 0). Thesis: 0.2.
    pub mu: R,
    /// Disc diameter sigma (> 0). Thesis: 1.
    pub diameter: R,
    /// What happens when the dashpot would pull.
    pub normal_force: NormalForce,
}

impl<R: Real> ContactParams<R> {
    /// The thesis's printed parameters (table 4.2): k_n = 3000, eta_n = 3, k_t = k_n/4,
    /// eta_t = eta_n/2, mu = 0.2, sigma = 1.
    pub fn thesis() -> Self {
        let k_n = R::from_f64(3000.0);
        let eta_n = R::from_f64(3.0);
        Self {
            k_n,
            eta_n,
            k_t: k_n / R::from_f64(4.0),
            eta_t: eta_n / R::TWO,
            mu: R::from_f64(0.2),
            diameter: R::ONE,
            normal_force: NormalForce::Linear,
        }
    }

    /// Checks every parameter and returns the law the hot loop uses.
    pub fn validate(&self) -> Result<LinearSpringDashpot<R>, ParamError> {
        positive("k_n", self.k_n)?;
        non_negative("eta_n", self.eta_n)?;
        non_negative("k_t", self.k_t)?;
        non_negative("eta_t", self.eta_t)?;
        non_negative("mu", self.mu)?;
        positive("diameter", self.diameter)?;
        Ok(LinearSpringDashpot {
            params: *self,
            force_floor: match self.normal_force {
                NormalForce::Linear => -R::MAX,
                NormalForce::Repulsive => R::ZERO,
            },
        })
    }
}

/// The validated linear spring-dashpot law: every parameter finite and in range.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct LinearSpringDashpot<R> {
    params: ContactParams<R>,
    pub(crate) force_floor: R,
}

impl<R: Real> ContactLaw<R> for LinearSpringDashpot<R> {
    type Params = ContactParams<R>;
    const NAME: &'static str = "linear";

    fn new(params: &ContactParams<R>) -> Result<Self, ParamError> {
        params.validate()
    }

    #[inline(always)]
    fn params(&self) -> &ContactParams<R> {
        &self.params
    }

    #[inline(always)]
    fn diameter(params: &ContactParams<R>) -> R {
        params.diameter
    }

    /// t_c of (3.25); for a critically or overdamped law, the undamped half period
    /// pi sqrt(m_red / k_n).
    fn contact_time(params: &ContactParams<R>, m_red: R) -> R {
        NormalContact::new(params.k_n, params.eta_n, m_red)
            .map(|c| c.t_c)
            .unwrap_or_else(|_| R::PI * (m_red / params.k_n).sqrt())
    }

    /// The law of the module docs.
    #[inline(always)]
    fn force<M: Model>(&self, k: &PairKinematics<R>, u_t: R, dt: R) -> Option<ContactForce<R>> {
        linear_force::<R, M>(self, k, u_t, dt)
    }

    /// k_n delta^2 / 2 and k_t u_t^2 / 2.
    fn energy(&self, overlap: R, u_t: R) -> [R; 2] {
        let p = &self.params;
        [
            R::HALF * p.k_n * overlap * overlap,
            R::HALF * p.k_t * u_t * u_t,
        ]
    }
}

/// The law of the module docs for one pair.
#[inline(always)]
fn linear_force<R: Real, M: Model>(
    law: &LinearSpringDashpot<R>,
    k: &PairKinematics<R>,
    u_t: R,
    dt: R,
) -> Option<ContactForce<R>> {
    let p = law.params();
    let r2 = k.dx * k.dx + k.dy * k.dy;
    if !(r2 < p.diameter * p.diameter) {
        return None;
    }
    let (r, nx, ny) = normal_frame(k.dx, k.dy, r2);
    let overlap = p.diameter - r;
    let v_n = k.dvx * nx + k.dvy * ny;
    let window = v_n.abs() * dt;
    // `<=`: a pair that touched exactly at the previous step (overlap 0 there, not a contact)
    // has s = 1 here and must carry that step's half window too.
    let h = dt * R::HALF;
    // The dashpot weight w and the part [a, b] of the window the contact occupies.
    let (w, win) = if overlap <= window {
        let s = overlap / window;
        let w = R::HALF + s;
        if v_n < R::ZERO {
            (w, Window { a: -s * dt, b: h })
        } else {
            (w, Window { a: -h, b: s * dt })
        }
    } else {
        (R::ONE, Window { a: -h, b: h })
    };
    let f_n = (p.k_n * overlap - w * p.eta_n * v_n).max(law.force_floor);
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
    let physical = p.k_n * overlap - p.eta_n * v_n;
    let Tangential {
        f_t,
        u_t: u,
        sliding,
    } = tangential(p, &win, v_t, physical, v_n, u_t, dt);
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dem::contact::contact;
    use crate::dem::model::Frictional;

    fn law() -> LinearSpringDashpot<f64> {
        ContactParams::thesis().validate().unwrap()
    }

    #[test]
    fn static_overlap_gives_the_spring_force_along_the_normal() {
        let k = PairKinematics {
            dx: 0.6,
            ..Default::default()
        };
        let c = contact::<f64, Frictional>(&law(), &k, 0.0, 1e-3).unwrap();
        assert!((c.f_n - 3000.0 * 0.4).abs() < 1e-12);
        assert!((c.fx - 1200.0).abs() < 1e-12 && c.fy == 0.0);
    }

    #[test]
    fn separated_or_touching_pairs_feel_nothing() {
        let k = PairKinematics {
            dx: 1.0,
            ..Default::default()
        };
        assert!(contact::<f64, Frictional>(&law(), &k, 0.3, 1e-3).is_none());
    }

    #[test]
    fn coincident_centres_push_along_x() {
        let c = contact::<f64, Frictional>(&law(), &PairKinematics::default(), 0.0, 1e-3).unwrap();
        assert_eq!((c.fx, c.fy), (3000.0, 0.0));
    }

    #[test]
    fn friction_opposes_slip_and_obeys_coulomb() {
        // Pure tangential slip v_t = +10 at overlap 0.01: the trial force -k_t v_t dt/2 -
        // eta_t v_t = -18.75 exceeds mu F_n = 6, so the force must be -6 along t.
        let k = PairKinematics {
            dx: 0.99,
            dvy: 10.0,
            ..Default::default()
        };
        let c = contact::<f64, Frictional>(&law(), &k, 0.0, 1e-3).unwrap();
        assert!(c.sliding);
        assert!((c.f_t + 0.2 * c.f_n).abs() < 1e-12, "{c:?}");
        // The dashpot alone (-15) exceeds the limit: the stretch is cut to zero (the rule never
        // reverses it to make spring plus dashpot equal the limit).
        assert_eq!(c.u_t, 0.0);
    }

    #[test]
    fn repulsive_law_never_pulls() {
        let mut p = ContactParams::<f64>::thesis();
        p.normal_force = NormalForce::Repulsive;
        let law = p.validate().unwrap();
        // Tiny overlap, fast separation: the linear law would pull.
        let k = PairKinematics {
            dx: 0.9999,
            dvx: 10.0,
            ..Default::default()
        };
        let c = contact::<f64, Frictional>(&law, &k, 0.0, 1e-5).unwrap();
        assert_eq!(c.f_n, 0.0);
        let lin = contact::<f64, Frictional>(&self::law(), &k, 0.0, 1e-5).unwrap();
        assert!(lin.f_n < 0.0);
    }

    #[test]
    fn checked_contact_rejects_non_finite_input() {
        let k = PairKinematics {
            dx: f64::NAN,
            ..Default::default()
        };
        assert_eq!(
            law().force_checked::<Frictional>(&k, 0.0, 1e-3),
            Err(crate::dem::contact::ContactError::NonFiniteInput)
        );
    }

    #[test]
    fn validation_names_the_bad_parameter() {
        let mut p = ContactParams::<f64>::thesis();
        assert!(p.validate().is_ok());
        p.k_n = -1.0;
        assert_eq!(p.validate(), Err(ParamError::NotPositive("k_n")));
        p.k_n = 1.0;
        p.mu = f64::NAN;
        assert_eq!(p.validate(), Err(ParamError::NotFinite("mu")));
        p.mu = 0.1;
        p.eta_t = -0.5;
        assert_eq!(p.validate(), Err(ParamError::Negative("eta_t")));
    }
}
