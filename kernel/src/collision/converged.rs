//! The converged two-body collision of the contact law: the continuous-time limit of the DEM's
//! rule, integrated with every stick/slip switch and the normal force's zero located in time.
//!
//! ## The model
//!
//! Two equal discs (reduced mass M = m/2, inertia factor A = 1 + m sigma^2/(4I), see
//! [`tangential`](super::tangential)) meet with contact-point velocity G = (G_n, G_t), G_n < 0.
//! At small impact speed the line of centres does not turn during the contact, and the normal
//! and tangential motions are
//!
//! ```text
//! M delta''  = -F_n,          F_n = k_n delta + eta_n delta'     (v_n = -delta')
//! (M/A) v_t' = F_t,           u_t' = v_t
//! F_t = -k_t u_t - eta_t v_t             while |F_t| <= mu |F_n|   (sticking)
//! F_t = mu |F_n| sign(-k_t u_t - eta_t v_t)   otherwise, and then
//!       |u_t| <= mu |F_n| / k_t          (the stretch truncated, never lengthened)
//! ```
//!
//! from delta = 0, delta' = |G_n|, u_t = 0, v_t = G_t, until the overlap closes (linear law,
//! which pulls after F_n passes through zero) or until F_n reaches zero (repulsive law: from then
//! on no force acts, and the truncated stretch is zero). These are the rules of
//! [`friction`](crate::dem::friction) with dt -> 0. e = delta'(end)/|G_n| and
//! beta = -v_t(end)/G_t; both are independent of |G| (every term is homogeneous of degree one in
//! the velocities), so beta depends on cot(gamma) = |G_n|/G_t alone.
//!
//! ## The integration
//!
//! Classical fourth-order Runge-Kutta with a fixed step h = t_c/`steps_per_contact` on
//! (delta, delta', u_t, v_t), one mode (sticking, or sliding with a fixed sign) at a time. At each
//! step the switching functions are checked: |trial| - mu |F_n| (stick to slide and back), the
//! end of the contact (delta = 0 or F_n = 0); where one changes sign within the step, the step is
//! redone to the switch, located by bisection to the last bits of the step, and the
//! integration continues in the new mode from there. Within a sliding interval the truncation of
//! the stretch is applied after each step (a projection: first-order in h where it is active, so
//! the whole is first-order with a small constant; tests/collision_tangential.rs measures the
//! convergence in h).
//!
//! Near head-on the contact sticks throughout except for a short slide around the zero of F_n
//! (where mu |F_n| vanishes), in which the stretch is cut to zero: the continuous-time beta tends
//! to the sticking oscillator restarted from zero stretch at the force zero, below beta_0.

use super::normal::{reduced_mass, EndOfContact, NormalRestitution, RestitutionError};
use super::tangential::inertia_factor;
use crate::dem::params::ParamError;
use crate::dem::ContactParams;
use crate::Real;

/// The converged outcome of one collision.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConvergedOutcome<R> {
    /// Normal restitution.
    pub e: R,
    /// Tangential restitution.
    pub beta: R,
    /// Time from touch to the end of the contact.
    pub duration: R,
    /// Total time the contact slid.
    pub sliding_time: R,
    /// Number of stick/slip switches.
    pub switches: u32,
}

/// How the stretch is cut while the contact slides (F_t = mu |F_n| sign(trial), trial =
/// -k_t u_t - eta_t v_t).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum SlidingRule {
    /// granshear's rule ([`friction`](crate::dem::friction)): the stretch is shortened just
    /// enough that spring plus dashpot equal the sliding force, never lengthened, never reversed.
    Shorten,
    /// The stretch truncated to the spring alone carrying the limit, k_t |u_t| <= mu |F_n|
    /// (granshear before; Cundall-Strack's form).
    Truncate,
    /// The stretch set so that spring plus dashpot equal the sliding force, whatever its length
    /// or sign (LAMMPS `hooke/history`'s rescaling of the shear history).
    Rescale,
}

/// The state (delta, delta', u_t, v_t).
type State<R> = [R; 4];

#[derive(Clone, Copy, PartialEq)]
enum Mode<R> {
    Stick,
    /// Sliding with F_t = sign mu |F_n|.
    Slide(R),
}

struct Law<R> {
    k_n: R,
    eta_n: R,
    k_t: R,
    eta_t: R,
    mu: R,
    inv_m: R,
    a_over_m: R,
    repulsive: bool,
    rule: SlidingRule,
}

impl<R: Real> Law<R> {
    fn f_n(&self, y: &State<R>) -> R {
        self.k_n * y[0] + self.eta_n * y[1]
    }

    fn trial(&self, y: &State<R>) -> R {
        -self.k_t * y[2] - self.eta_t * y[3]
    }

    /// |trial| - mu |F_n|: positive where the contact must slide.
    fn excess(&self, y: &State<R>) -> R {
        self.trial(y).abs() - self.mu * self.f_n(y).abs()
    }

    fn rhs(&self, mode: Mode<R>, y: &State<R>) -> State<R> {
        let f_n = self.f_n(y);
        let f_t = match mode {
            Mode::Stick => self.trial(y),
            Mode::Slide(sign) => sign * self.mu * f_n.abs(),
        };
        [y[1], -f_n * self.inv_m, y[3], self.a_over_m * f_t]
    }

    fn rk4(&self, mode: Mode<R>, y: &State<R>, h: R) -> State<R> {
        let add = |a: &State<R>, b: &State<R>, s: R| [0, 1, 2, 3].map(|i| a[i] + s * b[i]);
        let k1 = self.rhs(mode, y);
        let k2 = self.rhs(mode, &add(y, &k1, h * R::HALF));
        let k3 = self.rhs(mode, &add(y, &k2, h * R::HALF));
        let k4 = self.rhs(mode, &add(y, &k3, h));
        let sixth = h / R::from_f64(6.0);
        [0, 1, 2, 3].map(|i| y[i] + sixth * (k1[i] + R::TWO * (k2[i] + k3[i]) + k4[i]))
    }

    /// The cut of the stretch (the rule) at a sliding state `y`.
    fn project(&self, mode: Mode<R>, mut y: State<R>) -> State<R> {
        let Mode::Slide(sign) = mode else {
            return y;
        };
        if !(self.k_t > R::ZERO) {
            y[2] = R::ZERO;
            return y;
        }
        let limit = self.mu * self.f_n(&y).abs();
        let u = y[2];
        // The stretch whose spring plus dashpot equal the sliding force.
        let balanced = -(sign * limit + self.eta_t * y[3]) / self.k_t;
        y[2] = match self.rule {
            SlidingRule::Shorten => balanced.max(u.min(R::ZERO)).min(u.max(R::ZERO)),
            SlidingRule::Truncate => {
                let cap = limit / self.k_t;
                u.max(-cap).min(cap)
            }
            SlidingRule::Rescale => balanced,
        };
        y
    }

    /// Whether the contact has ended at `y` (moving apart).
    fn ended(&self, y: &State<R>) -> bool {
        if self.repulsive {
            self.f_n(y) <= R::ZERO
        } else {
            y[0] <= R::ZERO
        }
    }

    /// Whether the step from `start` to `y` must stop short: F_n passed through zero (the limit
    /// vanishes there, so the contact slides and the stretch is cut to zero, even when the
    /// sliding interval is shorter than the step), or the mode must change (sticking with
    /// excess > 0, sliding with the trial force back inside the limit).
    fn must_switch(&self, mode: Mode<R>, start: &State<R>, y: &State<R>) -> bool {
        let through_zero = self.f_n(start) > R::ZERO && self.f_n(y) <= R::ZERO;
        through_zero
            || match mode {
                Mode::Stick => self.excess(y) > R::ZERO,
                Mode::Slide(_) => self.excess(y) <= R::ZERO,
            }
    }

    fn entered(&self, y: &State<R>) -> Mode<R> {
        if self.excess(y) > R::ZERO {
            let t = self.trial(y);
            Mode::Slide(if t > R::ZERO { R::ONE } else { -R::ONE })
        } else {
            Mode::Stick
        }
    }
}

/// The converged collision (module docs) of two equal discs of `mass` and `inertia` with the
/// contact law `contact`, at impact angle `cot_gamma` (> 0), with `steps_per_contact` (>= 16)
/// Runge-Kutta steps per contact time.
///
/// ```
/// use granshear_kernel::collision::converged::{converged_collision, SlidingRule};
/// use granshear_kernel::dem::ContactParams;
/// let law = ContactParams::<f64>::thesis();
/// // Grazing: slides throughout, on the line -1 + mu (1 + 2 e_F - e) A cot(gamma).
/// let out = converged_collision(&law, SlidingRule::Shorten, 1.0, 0.125, 0.3, 4096).unwrap();
/// assert!((out.beta - (-1.0 + 1.1344 * 0.3)).abs() < 1e-3);
/// assert!((out.e - 0.885357).abs() < 1e-6);
/// ```
pub fn converged_collision<R: Real>(
    contact: &ContactParams<R>,
    rule: SlidingRule,
    mass: R,
    inertia: R,
    cot_gamma: R,
    steps_per_contact: u32,
) -> Result<ConvergedOutcome<R>, RestitutionError> {
    contact.validate()?;
    if !(mass.is_finite() && mass > R::ZERO) {
        return Err(ParamError::NotPositive("mass").into());
    }
    if !(inertia.is_finite() && inertia > R::ZERO) {
        return Err(ParamError::NotPositive("inertia").into());
    }
    if !(cot_gamma.is_finite() && cot_gamma > R::ZERO) {
        return Err(ParamError::NotPositive("cot(gamma)").into());
    }
    if steps_per_contact < 16 {
        return Err(ParamError::NotPositive("steps per contact - 15").into());
    }
    let m_red = reduced_mass(mass, mass);
    let repulsive = EndOfContact::of(contact.normal_force) == EndOfContact::ForceZero;
    let normal = NormalRestitution::new(
        contact.k_n,
        contact.eta_n,
        m_red,
        EndOfContact::of(contact.normal_force),
    )?;
    let law = Law {
        k_n: contact.k_n,
        eta_n: contact.eta_n,
        k_t: contact.k_t,
        eta_t: contact.eta_t,
        mu: contact.mu,
        inv_m: R::ONE / m_red,
        a_over_m: inertia_factor(mass, contact.diameter, inertia) / m_red,
        repulsive,
        rule,
    };
    let norm = R::ONE.hypot(cot_gamma);
    let (g_n, g_t) = (cot_gamma / norm, R::ONE / norm);
    let h = normal.t_c / R::from_u32(steps_per_contact);
    let mut y: State<R> = [R::ZERO, g_n, R::ZERO, g_t];
    let mut mode = law.entered(&y);
    let (mut t, mut sliding_time, mut switches) = (R::ZERO, R::ZERO, 0u32);
    // Generous: the contact ends near t_c; steps are only shortened at switches.
    let limit = 4 * steps_per_contact as u64 + 4096;
    for _ in 0..limit {
        // The switches are judged on the free (uncut) state, as the contact law judges its
        // trial force; the cut follows.
        let full = law.rk4(mode, &y, h);
        if !law.ended(&full) && !law.must_switch(mode, &y, &full) {
            if let Mode::Slide(_) = mode {
                sliding_time += h;
            }
            y = law.project(mode, full);
            t += h;
            continue;
        }
        // Locate the first event within the step: the largest tau whose state has neither.
        let (mut lo, mut hi) = (R::ZERO, h);
        for _ in 0..60 {
            let mid = (lo + hi) * R::HALF;
            let s = law.rk4(mode, &y, mid);
            if law.ended(&s) || law.must_switch(mode, &y, &s) {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        let at = law.rk4(mode, &y, hi);
        if let Mode::Slide(_) = mode {
            sliding_time += hi;
        }
        t += hi;
        y = at;
        if law.ended(&y) {
            let e = y[1].abs() / g_n;
            // The repulsive law's stretch is cut to zero with the force; v_t is what it is.
            return Ok(ConvergedOutcome {
                e,
                beta: -y[3] / g_t,
                duration: t,
                sliding_time,
                switches,
            });
        }
        // At a zero of F_n a non-zero trial force slides; entering a slide cuts the stretch.
        mode = law.entered(&y);
        y = law.project(mode, y);
        switches += 1;
    }
    Err(RestitutionError::NeverSeparates)
}
