//! The contact law between two discs: the conventions every law shares, and the
//! [`ContactLaw`] trait the pair loop is generic over.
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
//! A law returns the force on i (j feels the opposite), F_i = F_n n + F_t t, the torque on i
//! and on j, -(sigma/2) F_t (thesis (2.9)-(2.10), (2.36)), and the tangential history u_t to
//! store for the pair (one number per listed pair: the tangential spring's stretch along t,
//! zero when the pair is new; the list drops it when the pair separates).
//!
//! ## The laws
//!
//! - [`LinearSpringDashpot`] (module [`linear`]): the thesis's law (2.5)-(2.10), a linear
//!   normal spring-dashpot, the tangential spring integrated exactly over the step with Coulomb
//!   sliding ([`friction`](super::friction)). The default of [`Sim`](super::Sim) and
//!   [`Scene`](super::Scene), and the only law the golden hashes pin.
//! - [`HertzMindlin`] (module [`hertz`]): Hertz's normal force F_n ~ delta^{3/2} with a
//!   viscoelastic dashpot ~ sqrt(delta) and a Mindlin-type tangential spring ~ sqrt(delta) with
//!   history rescaling on sliding, as LAMMPS's `pair_style gran/hertz/history` defines them.
//!
//! ## Adding a law
//!
//! A law is one file under `dem/contact/`: a parameter struct (what a scene gives, `Copy`,
//! with its own validation into the law), the validated law, and `impl ContactLaw<R>` for it
//! (the force for one pair and step, the diameter, the contact time the step size is checked
//! against). Register it with `pub mod` here and in the host's scene format (the
//! `[contact] law = "..."` key, `host/src/scene`), which chooses the law type for the run.
//! [`Sim`](super::Sim), [`Scene`](super::Scene) and the collision experiment
//! ([`collide`](crate::collision::experiment::collide)) are generic over the law, so nothing
//! else changes; the pair loop is monomorphised per law (no `dyn`), and a scene with one law
//! pays nothing for the others.
//!
//! ## Totality
//!
//! [`ContactLaw::force`] is a pure function defined for every input: coincident centres take
//! n = (1, 0) ([`normal_frame`]); non-touching pairs return `None`; non-finite input gives
//! non-finite output but no panic. [`ContactLaw::force_checked`] adds input and output checks
//! and returns a typed error instead.

pub mod hertz;
pub mod linear;

pub use hertz::{HertzMindlin, HertzParams};
pub use linear::{ContactParams, LinearSpringDashpot, NormalForce};

use super::model::Model;
use super::params::ParamError;
use crate::Real;

/// A contact law: the force between two touching discs over one step (module docs).
///
/// Implementations are small `Copy` values validated once ([`ContactLaw::new`]); the pair loop
/// then calls [`force`](ContactLaw::force) for every listed pair, monomorphised per law.
pub trait ContactLaw<R: Real>: Copy + core::fmt::Debug + PartialEq + Send + Sync + 'static {
    /// The parameters a scene gives for this law.
    type Params: Copy + core::fmt::Debug + PartialEq + Send + Sync + 'static;
    /// The law's name in scene files and reports (`[contact] law = "..."`).
    const NAME: &'static str;

    /// Checks every parameter; the validated law.
    fn new(params: &Self::Params) -> Result<Self, ParamError>;

    /// The parameters this law was built from.
    fn params(&self) -> &Self::Params;

    /// The disc diameter sigma of `params`: the distance below which two discs touch.
    fn diameter(params: &Self::Params) -> R;

    /// The duration of a head-on collision of two free discs of reduced mass `m_red`, the time
    /// a step must resolve (a scene checks dt <= t_c / 10). For a law whose contact time
    /// depends on the impact speed, at the speed its parameters name.
    fn contact_time(params: &Self::Params, m_red: R) -> R;

    /// The force for one pair with kinematics `k` and stored tangential history `u_t` over a
    /// step `dt`; `None` when the discs do not overlap (the caller then drops the history).
    /// A non-rotating model `M` ([`Smooth`](super::model::Smooth)) feels no tangential force and
    /// ignores `u_t` and the spins.
    fn force<M: Model>(&self, k: &PairKinematics<R>, u_t: R, dt: R) -> Option<ContactForce<R>>;

    /// The elastic energies stored in a contact with overlap `overlap` > 0 and tangential
    /// history `u_t`: the normal spring's potential and the tangential spring's (the caller
    /// counts the latter for rotating models only).
    fn energy(&self, overlap: R, u_t: R) -> [R; 2];

    /// [`force`](ContactLaw::force) with its inputs and outputs checked: every finite input
    /// with dt >= 0 gives `Ok` with finite output, unless the force itself overflows the float
    /// range.
    fn force_checked<M: Model>(
        &self,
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
        let out = self.force::<M>(k, u_t, dt);
        if let Some(c) = &out {
            let outputs = [c.fx, c.fy, c.torque, c.f_n, c.f_t, c.u_t];
            if outputs.iter().any(|x| !x.is_finite()) {
                return Err(ContactError::Overflow);
            }
        }
        Ok(out)
    }
}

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

/// The force of law `law` on a pair (the free-function form of [`ContactLaw::force`], with
/// the model named first: `contact::<f64, Frictional>(&law, &k, u_t, dt)`).
#[inline(always)]
pub fn contact<R: Real, M: Model>(
    law: &impl ContactLaw<R>,
    k: &PairKinematics<R>,
    u_t: R,
    dt: R,
) -> Option<ContactForce<R>> {
    law.force::<M>(k, u_t, dt)
}

/// [`ContactLaw::force_checked`] as a free function, the model named first.
pub fn contact_checked<R: Real, M: Model>(
    law: &impl ContactLaw<R>,
    k: &PairKinematics<R>,
    u_t: R,
    dt: R,
) -> Result<Option<ContactForce<R>>, ContactError> {
    law.force_checked::<M>(k, u_t, dt)
}

/// The distance r = |d| and the unit normal n = d / r of a pair with r2 = |d|^2 (already
/// computed by the caller's touch test). Total: coincident centres take n = (1, 0);
/// distances so small that their squares underflow are lifted by an exact power of two and use
/// `hypot`, so that n stays a unit vector to rounding.
#[inline(always)]
pub fn normal_frame<R: Real>(dx: R, dy: R, r2: R) -> (R, R, R) {
    // Below MIN_POSITIVE / EPSILON a square in r2 may have underflowed into the subnormals and
    // lost precision, and so may |d| itself (|n| would then not be 1; found by the fuzzer, in
    // f32 and in f64): lift d by an exact power of two, take the normal there from hypot, and
    // scale |d| back.
    if r2 >= R::MIN_POSITIVE / R::EPSILON {
        let r = r2.sqrt();
        let inv_r = R::ONE / r;
        (r, dx * inv_r, dy * inv_r)
    } else {
        let (sx, sy) = (dx * R::TINY_SCALE, dy * R::TINY_SCALE);
        let rs = sx.hypot(sy);
        if rs > R::ZERO {
            (rs / R::TINY_SCALE, sx / rs, sy / rs)
        } else {
            (R::ZERO, R::ONE, R::ZERO)
        }
    }
}

/// Why [`ContactLaw::force_checked`] refused.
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
