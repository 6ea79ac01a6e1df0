//! The contact law's invariants, checked on one case decoded from arbitrary bytes.
//!
//! Shared by the cargo-fuzz target `fuzz/fuzz_targets/contact_law.rs` and the stable replay test
//! `tests/fuzz_corpus.rs`, so the fuzzer and `cargo test` assert exactly the same things.
//!
//! ## Decoding ([`decode`])
//!
//! Total: every byte string is a case; missing bytes take defaults (the empty input is the
//! thesis's parameters and an ordinary approaching pair). Byte 0 holds flags (bit 0: the
//! [`Smooth`] model instead of [`Frictional`]; bit 1: [`NormalForce::Repulsive`]; bit 2: `f32`
//! instead of `f64`). Then 13 values in the order of [`FIELDS`], each a tag byte whose low four
//! bits pick a kind (default, +-0, NaN, +-inf, raw IEEE bits, decimal mantissa and exponent over
//! the whole range including subnormals, a multiple of the diameter, a few ulps around +-diameter,
//! special constants of the precision, small quarter-integers, power-of-two scalings of the
//! default, raw `f32` bits), followed by that kind's payload. The six contact parameters are
//! sanitised (absolute value, non-finite to default) unless bits 5 and 6 of their tag are both
//! set, so most inputs reach the law instead of stopping at [`ContactParams::validate`].
//!
//! ## Invariants ([`check_case`])
//!
//! For every input: no panic ([`contact`] is also called unchecked, on non-finite input too);
//! `validate` accepts exactly the parameters in range; [`contact_checked`] returns
//! `NonFiniteInput` exactly for non-finite kinematics, history or dt, `NegativeStep` exactly for
//! dt < 0, and otherwise the same value as [`contact`]. `Overflow` only outside the safe domain
//! ([`safe_bound`]). For a touching pair (`Some`), with E the precision's machine epsilon:
//!
//! - finite forces, torque and history; 0 <= overlap <= sigma and overlap = sigma - |d|;
//! - F = F_n n + F_t t with n = d/|d| and t = n turned by +90 degrees, orthonormal: the force's
//!   projections on the checker's own unit vectors equal F_n and F_t to 6 E (|F_n| + |F_t|) (the
//!   kernel's n is within about 2 E of unit length, the checker's too); torque = -(sigma/2) F_t
//!   exactly (the same two roundings);
//! - equal and opposite: the same pair with i and j swapped gives exactly -F, the same torque,
//!   F_n, F_t and history (so Newton's third law does not depend on labelling);
//! - the normal dashpot never adds energy: its work rate -(F_n - k_n delta) d(delta)/dt =
//!   (F_n - k_n delta) v_n <= 0, and its magnitude lies in [w_min, w_max] eta_n |v_n| with the
//!   contact-window weights w in [1/2, 3/2] (unless the repulsive clamp acted); tolerance
//!   (4 E (|k_n delta| + |F_n| + 1.5 eta_n |dv|) + 4 D (1 + |dv| + eta_n)) |dv|: the rounding
//!   of the subtraction F_n - k_n delta and of v_n, and the absolute error D (the smallest
//!   subnormal) of a subnormal w eta_n (times |dv|) or v_n (times eta_n);
//! - the tangential force (dem::friction: the window mean of the Coulomb-clamped trial force):
//!   Coulomb over the window, |F_t| <= 3/2 mu (|k_n delta| + eta_n |v| + k_n |v| dt) (the part of
//!   the window in contact is at most 3/2 dt, and F_n moves by at most k_n |v_n| dt in it); at
//!   most spring plus dashpot, |F_t| <= 3/2 (k_t (|u_old| + 3/2 |v| dt) + eta_t |v|); the stretch
//!   never grows beyond free motion, |u_t| <= |u_old| + 3/2 |v| dt (sliding only shortens it);
//!   sticking moves it by v_t times a fraction in [0, 3/2] of dt; a fresh contact (u_t = 0)
//!   opposes the slip, F_t v_t <= 0 (|v| >= |v_t|, |v_n| from the checker's own kinematics);
//! - repulsive law: F_n >= 0; smooth model: no tangential force, no torque, no history;
//! - a non-touching pair returns `None`, and (where sigma^2 and |d|^2 are representable) an
//!   overlapping one returns `Some`.
//!
//! ## Known limitations (checked only by [`check_contact_case_strict`])
//!
//! The lenient checker that the fuzzer and the corpus use skips what the kernel's arithmetic
//! cannot do and what no simulation reaches; `fuzz/known_bugs/contact_law/` holds one case of
//! each for the strict checker (see `tests/fuzz_corpus.rs`):
//!
//! - sigma below about 1e-154 or above 1e154 (f64): sigma^2 under- or overflows and the
//!   contact test `|d|^2 < sigma^2` misses overlapping pairs;
//! - the linear law's force floor `-MAX` (`LinearSpringDashpot::force_floor`) turns an overflowing pull
//!   (`k_n delta - w eta_n v_n = -inf`) into the finite `F_n = -MAX`, so `contact_checked`
//!   returns `Ok` with a saturated force instead of `Overflow` (eta_n = 1e300, v_n = 1e10; the
//!   smooth model: a rotating one reports Overflow there, its Coulomb limit overflowing first,
//!   except where mu is tiny enough that mu MAX stays finite: then the tangential force is
//!   clamped to a limit no physical bound covers, and the lenient checker skips the tangential
//!   checks with the saturated normal force; corpus `regress-linear-saturated-pull-f32-tangential`:
//!   f32, eta_n = 4.9e32, k_t = 0, mu = 1.8e-38).
//!
//! (A subnormal k_t once made 1/k_t infinite and, with mu = 0, stored a NaN history; the kernel
//! now divides by k_t in the sliding branch, and the case is a seed. Distances whose square is
//! subnormal or zero, `0 < |d| < 2^-511` in f64 and `2^-63` in f32, once gave a normal of the
//! wrong length (|n| = 0.9 for d = (2e-162, 0); |n| = 1.1 in f32 for d ~ 4e-23, which let the
//! sliding spring grow beyond |u_t| + |v| dt, found by CI's exploratory fuzzing) or direction
//! ((1, 0) for d = (-1e-170, 0)), and, where |d| itself is subnormal, a normal 1 + 2e-14 long;
//! the kernel now lifts such d by an exact power of two and takes |d| from `hypot`, and the
//! cases are seeds or regressions.)

// `ensure!(a <= b, ..)` fails on NaN on purpose; clippy reads the negation inside as `a > b`.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use granshear_kernel::dem::contact::{ContactError, ContactForce, ContactLaw, PairKinematics};
use granshear_kernel::dem::{
    ContactParams, Frictional, HertzMindlin, LinearSpringDashpot, Model, NormalForce, Smooth,
};
use granshear_kernel::Real;

macro_rules! ensure {
    ($cond:expr, $($fmt:tt)+) => {
        if !$cond {
            return Err(format!($($fmt)+));
        }
    };
}

mod check;
mod decode;
mod hertz;
mod seeds;

use check::check_typed;
pub use decode::decode;
pub use seeds::{known_bug_cases, seed_cases};

/// The float type a case runs in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Precision {
    /// `f64`.
    F64,
    /// `f32`.
    F32,
}

/// The particle model a case runs with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ModelKind {
    /// [`Frictional`].
    Frictional,
    /// [`Smooth`].
    Smooth,
}

/// One contact-law case, its values held as `f64` (rounded to the precision when run).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Case {
    /// The float type.
    pub precision: Precision,
    /// The model.
    pub model: ModelKind,
    /// The contact parameters (unvalidated).
    pub params: ContactParams<f64>,
    /// The pair's relative kinematics.
    pub kin: PairKinematics<f64>,
    /// The stored tangential displacement.
    pub u_t: f64,
    /// The time step.
    pub dt: f64,
}

/// The decoded values, in order.
pub const FIELDS: [&str; 13] = [
    "k_n", "eta_n", "k_t", "eta_t", "mu", "diameter", "dx", "dy", "dvx", "dvy", "spin_sum", "u_t",
    "dt",
];

/// The thesis time step t_c / 50, t_c = pi / sqrt(6000 - 9).
pub const THESIS_DT: f64 = 8.117_647_872_654_101e-4;

const DEFAULTS: [f64; 13] = [
    3000.0, 3.0, 750.0, 1.5, 0.2, 1.0, 0.99, 0.05, -1.0, 0.3, 0.5, 1e-4, THESIS_DT,
];

impl Case {
    /// The default case: the thesis's parameters and an approaching, overlapping pair.
    pub fn thesis() -> Self {
        Self::from_values(
            Precision::F64,
            ModelKind::Frictional,
            NormalForce::Linear,
            DEFAULTS,
        )
    }

    fn from_values(
        precision: Precision,
        model: ModelKind,
        normal_force: NormalForce,
        v: [f64; 13],
    ) -> Self {
        Self {
            precision,
            model,
            params: ContactParams {
                k_n: v[0],
                eta_n: v[1],
                k_t: v[2],
                eta_t: v[3],
                mu: v[4],
                diameter: v[5],
                normal_force,
            },
            kin: PairKinematics {
                dx: v[6],
                dy: v[7],
                dvx: v[8],
                dvy: v[9],
                spin_sum: v[10],
            },
            u_t: v[11],
            dt: v[12],
        }
    }

    /// The 13 values in the order of [`FIELDS`].
    pub fn values(&self) -> [f64; 13] {
        let (p, k) = (&self.params, &self.kin);
        [
            p.k_n, p.eta_n, p.k_t, p.eta_t, p.mu, p.diameter, k.dx, k.dy, k.dvx, k.dvy, k.spin_sum,
            self.u_t, self.dt,
        ]
    }

    /// Equality of every value's bits (so NaN equals NaN), precision, model and normal law.
    pub fn same_bits(&self, other: &Self) -> bool {
        let bits = |c: &Self| c.values().map(f64::to_bits);
        self.precision == other.precision
            && self.model == other.model
            && self.params.normal_force == other.params.normal_force
            && bits(self) == bits(other)
    }

    /// Bytes that [`decode`] turns back into exactly this case (every value as raw bits).
    pub fn encode(&self) -> Vec<u8> {
        let mut flags = 0u8;
        if self.model == ModelKind::Smooth {
            flags |= 1;
        }
        if self.params.normal_force == NormalForce::Repulsive {
            flags |= 2;
        }
        if self.precision == Precision::F32 {
            flags |= 4;
        }
        let mut out = vec![flags];
        for v in self.values() {
            out.push(0x66);
            out.extend_from_slice(&v.to_bits().to_le_bytes());
        }
        out
    }
}

/// The magnitude below which no finite input can overflow the law: 1e60 for `f64`, 1e7 for
/// `f32`. All inputs (parameters included) at most this large, and k_t zero or at least its
/// inverse, keep every output below about 100 B^5 < MAX: the deepest product is the torque
/// (sigma/2) F_t with F_t up to the Coulomb limit across the step's window,
/// mu (k_n delta + eta_n v_n + k_n v_n dt) (five inputs: the tangential force is the window's
/// mean, and F_n moves by k_n v_n dt within it). At 1e100 the true torque is 1e500, beyond f64.
pub fn safe_bound(precision: Precision) -> f64 {
    match precision {
        Precision::F64 => 1e60,
        Precision::F32 => 1e7,
    }
}

/// Checks the invariants (module docs) on the case `bytes` decodes to, skipping the known
/// limitations. `Err` names the violated invariant with the values involved.
pub fn check_contact_case(bytes: &[u8]) -> Result<(), String> {
    check_case(&decode(bytes), false)
}

/// [`check_contact_case`] with the known limitations checked too (module docs).
pub fn check_contact_case_strict(bytes: &[u8]) -> Result<(), String> {
    check_case(&decode(bytes), true)
}

/// Checks one case; `strict` also checks the known limitations.
pub fn check_case(case: &Case, strict: bool) -> Result<(), String> {
    type L<R> = LinearSpringDashpot<R>;
    let r = match (case.precision, case.model) {
        (Precision::F64, ModelKind::Frictional) => check_typed::<f64, Frictional, L<f64>>,
        (Precision::F64, ModelKind::Smooth) => check_typed::<f64, Smooth, L<f64>>,
        (Precision::F32, ModelKind::Frictional) => check_typed::<f32, Frictional, L<f32>>,
        (Precision::F32, ModelKind::Smooth) => check_typed::<f32, Smooth, L<f32>>,
    }(case, strict);
    r.map_err(|e| format!("{e}\n  case: {case:?}"))
}

/// Checks the Hertz-Mindlin law's invariants (module `hertz`) on the case `bytes` decodes to:
/// the same case, its parameters given to [`HertzMindlin`].
pub fn check_hertz_case(bytes: &[u8]) -> Result<(), String> {
    let case = decode(bytes);
    type H<R> = HertzMindlin<R>;
    let r = match (case.precision, case.model) {
        (Precision::F64, ModelKind::Frictional) => check_typed::<f64, Frictional, H<f64>>,
        (Precision::F64, ModelKind::Smooth) => check_typed::<f64, Smooth, H<f64>>,
        (Precision::F32, ModelKind::Frictional) => check_typed::<f32, Frictional, H<f32>>,
        (Precision::F32, ModelKind::Smooth) => check_typed::<f32, Smooth, H<f32>>,
    }(&case, false);
    r.map_err(|e| format!("Hertz-Mindlin: {e}\n  case: {case:?}"))
}
