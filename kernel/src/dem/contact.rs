//! The contact law between two discs (thesis sec. 2.2.1, (2.5)-(2.10), 2D form (2.33)-(2.36)).
//!
//! Conventions. For a pair (i, j) the kinematics are "i minus j": d = x_i - x_j (the minimum
//! image), dv = v_i - v_j, and the normal n = d / |d| points from j to i. The tangent is
//! t = (-n_y, n_x) (n turned by +90 degrees). The overlap is delta = sigma - |d| and the normal
//! relative velocity v_n = dv . n (negative while the discs approach). The contact point is
//! half-way, at distance sigma/2 from each centre (thesis), so its relative tangential velocity is
//!
//! ```text
//! v_t = dv . t - (sigma/2) (omega_i + omega_j).
//! ```
//!
//! Forces on i (j feels the opposite):
//!
//! ```text
//! F_n = k_n delta - w eta_n v_n                       (2.5), repulsive when positive
//! u_t <- u_t + v_t dt                                 tangential displacement (history)
//! F_t = -k_t u_t - w eta_t v_t, |F_t| <= mu |F_n|     (2.6), Coulomb sliding beyond
//! F_i = F_n n + F_t t,   torque on i and on j: -(sigma/2) F_t   (2.9)-(2.10), (2.36)
//! ```
//!
//! The tangential part (the spring's stretch, Coulomb sliding and the step in which F_n passes
//! through zero) is in [`friction`](super::friction). The stored history u_t is the stretch at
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
//! [`contact`] is a pure function defined for every input: coincident centres take n = (1, 0);
//! distances so small that their squares underflow are lifted by an exact power of two and use
//! `hypot`, so that n stays a unit vector to rounding;
//! non-touching pairs return `None`; non-finite input gives non-finite output but no panic.
//! [`contact_checked`] adds input and output checks and returns a typed error instead.

use super::friction::{tangential, Tangential, Window};
use super::model::Model;
use super::params::ContactLaw;
use crate::Real;

/// The relative kinematics of a pair, "i minus j" (see the module docs).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PairKinematics<R> {
    /// x_i - x_j (minimum image).
    pub dx: R,
    /// y_i - y_j (minimum image).
    pub dy: R,
    /// vx_i - vx_j (including the image velocity across a sliding seam).
    pub dvx: R,
    /// vy_i - vy_j.
    pub dvy: R,
    /// omega_i + omega_j (zero for non-rotating models).
    pub spin_sum: R,
}

/// The result of a touching pair.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ContactForce<R> {
    /// Force on i, x component (j feels -fx).
    pub fx: R,
    /// Force on i, y component (j feels -fy).
    pub fy: R,
    /// Torque on i and, equally, on j: -(sigma/2) F_t.
    pub torque: R,
    /// Normal force F_n (positive repulsive).
    pub f_n: R,
    /// Tangential force F_t along t.
    pub f_t: R,
    /// The updated tangential displacement u_t (the history to store).
    pub u_t: R,
    /// The overlap delta = sigma - r.
    pub overlap: R,
    /// Whether the contact slid (the Coulomb limit was reached).
    pub sliding: bool,
}

/// The contact law (module docs) for one pair with stored tangential displacement `u_t` over a
/// step `dt`. Returns `None` when the discs do not overlap; the caller then drops the history.
/// A non-rotating model `M` ([`Smooth`](super::model::Smooth)) feels no tangential force and
/// ignores `u_t` and the spins.
#[inline(always)]
pub fn contact<R: Real, M: Model>(
    law: &ContactLaw<R>,
    k: &PairKinematics<R>,
    u_t: R,
    dt: R,
) -> Option<ContactForce<R>> {
    let p = law.params();
    let r2 = k.dx * k.dx + k.dy * k.dy;
    if !(r2 < p.diameter * p.diameter) {
        return None;
    }
    // Below MIN_POSITIVE / EPSILON a square in r2 may have underflowed into the subnormals and
    // lost precision, and so may |d| itself (|n| would then not be 1; found by the fuzzer, in
    // f32 and in f64): lift d by an exact power of two, take the normal there from hypot, and
    // scale |d| back.
    let (r, nx, ny) = if r2 >= R::MIN_POSITIVE / R::EPSILON {
        let r = r2.sqrt();
        let inv_r = R::ONE / r;
        (r, k.dx * inv_r, k.dy * inv_r)
    } else {
        let (sx, sy) = (k.dx * R::TINY_SCALE, k.dy * R::TINY_SCALE);
        let rs = sx.hypot(sy);
        if rs > R::ZERO {
            (rs / R::TINY_SCALE, sx / rs, sy / rs)
        } else {
            (R::ZERO, R::ONE, R::ZERO)
        }
    };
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

/// Why [`contact_checked`] refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum ContactError {
    /// An input (kinematics, history or dt) is NaN or infinite.
    NonFiniteInput,
    /// dt is negative.
    NegativeStep,
    /// The inputs are finite but so large that a force overflowed.
    Overflow,
}

impl core::fmt::Display for ContactError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            Self::NonFiniteInput => write!(f, "contact input is NaN or infinite"),
            Self::NegativeStep => write!(f, "time step is negative"),
            Self::Overflow => write!(f, "contact force overflowed the float range"),
        }
    }
}

/// [`contact`] with its inputs and outputs checked: every finite input with dt >= 0 gives
/// `Ok` with finite output, unless the force itself overflows the float range.
pub fn contact_checked<R: Real, M: Model>(
    law: &ContactLaw<R>,
    k: &PairKinematics<R>,
    u_t: R,
    dt: R,
) -> Result<Option<ContactForce<R>>, ContactError> {
    let inputs = [k.dx, k.dy, k.dvx, k.dvy, k.spin_sum, u_t, dt];
    if inputs.iter().any(|x| !x.is_finite()) {
        return Err(ContactError::NonFiniteInput);
    }
    if dt < R::ZERO {
        return Err(ContactError::NegativeStep);
    }
    let out = contact::<R, M>(law, k, u_t, dt);
    if let Some(c) = &out {
        let outputs = [c.fx, c.fy, c.torque, c.f_n, c.f_t, c.u_t];
        if outputs.iter().any(|x| !x.is_finite()) {
            return Err(ContactError::Overflow);
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dem::model::Frictional;
    use crate::dem::params::{ContactParams, NormalForce};

    fn law() -> ContactLaw<f64> {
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
            contact_checked::<f64, Frictional>(&law(), &k, 0.0, 1e-3),
            Err(ContactError::NonFiniteInput)
        );
    }
}
