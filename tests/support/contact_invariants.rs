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
//! ## Known limitations (checked only by [`check_case_strict`])
//!
//! The lenient checker that the fuzzer and the corpus use skips what the kernel's arithmetic
//! cannot do and what no simulation reaches; `fuzz/known_bugs/contact_law/` holds one case of
//! each for the strict checker (see `tests/fuzz_corpus.rs`):
//!
//! - sigma below about 1e-154 or above 1e154 (f64): sigma^2 under- or overflows and the
//!   contact test `|d|^2 < sigma^2` misses overlapping pairs;
//! - the linear law's force floor `-MAX` (`ContactLaw::force_floor`) turns an overflowing pull
//!   (`k_n delta - w eta_n v_n = -inf`) into the finite `F_n = -MAX`, so `contact_checked`
//!   returns `Ok` with a saturated force instead of `Overflow` (eta_n = 1e300, v_n = 1e10; the
//!   smooth model: a rotating one reports Overflow there, its Coulomb limit overflowing first).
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

use granshear_kernel::dem::contact::{
    contact, contact_checked, ContactError, ContactForce, PairKinematics,
};
use granshear_kernel::dem::{ContactParams, Frictional, Model, NormalForce, Smooth};
use granshear_kernel::Real;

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

struct Reader<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl Reader<'_> {
    fn byte(&mut self) -> Option<u8> {
        let b = self.bytes.get(self.pos).copied();
        self.pos += 1;
        b
    }
    fn byte_or_zero(&mut self) -> u8 {
        self.byte().unwrap_or(0)
    }
    fn array<const N: usize>(&mut self) -> [u8; N] {
        let mut a = [0u8; N];
        for b in &mut a {
            *b = self.byte_or_zero();
        }
        a
    }
    fn mantissa(&mut self) -> f64 {
        f64::from(i16::from_le_bytes(self.array::<2>())) / 32768.0
    }
}

/// The next representable value towards +inf (in the given precision), for finite `x`.
fn next_up(x: f64, precision: Precision) -> f64 {
    match precision {
        Precision::F64 => {
            if x == 0.0 {
                f64::from_bits(1)
            } else if x > 0.0 {
                f64::from_bits(x.to_bits() + 1)
            } else {
                f64::from_bits(x.to_bits() - 1)
            }
        }
        Precision::F32 => {
            let y = x as f32;
            let up = if y == 0.0 {
                f32::from_bits(1)
            } else if y > 0.0 {
                f32::from_bits(y.to_bits() + 1)
            } else {
                f32::from_bits(y.to_bits() - 1)
            };
            f64::from(up)
        }
    }
}

fn step_ulps(mut x: f64, n: i8, precision: Precision) -> f64 {
    for _ in 0..n.unsigned_abs() {
        if !x.is_finite() {
            break;
        }
        x = if n > 0 {
            next_up(x, precision)
        } else {
            -next_up(-x, precision)
        };
    }
    x
}

fn special(index: u8, precision: Precision) -> f64 {
    let (min_pos, denorm, max, eps, sqrt_min, sqrt_max) = match precision {
        Precision::F64 => (
            f64::MIN_POSITIVE,
            f64::from_bits(1),
            f64::MAX,
            f64::EPSILON,
            2f64.powi(-511),
            2f64.powi(511),
        ),
        Precision::F32 => (
            f64::from(f32::MIN_POSITIVE),
            f64::from(f32::from_bits(1)),
            f64::from(f32::MAX),
            f64::from(f32::EPSILON),
            2f64.powi(-63),
            2f64.powi(63),
        ),
    };
    let b = safe_bound(precision);
    [
        min_pos,
        denorm,
        max,
        eps,
        1.0 / eps,
        sqrt_min,
        sqrt_max,
        1e100,
        b,
        1.0 / b,
        1e300,
        1e-300,
        0.5,
        1.0,
        2.0,
        core::f64::consts::PI,
    ][usize::from(index % 16)]
}

fn decode_value(
    r: &mut Reader<'_>,
    default: f64,
    diameter: f64,
    precision: Precision,
    is_param: bool,
) -> f64 {
    let Some(tag) = r.byte() else {
        return default;
    };
    let negative = tag & 0x10 != 0;
    let sign = if negative { -1.0 } else { 1.0 };
    let v = match tag & 0x0f {
        0 => default,
        1 => 0.0,
        2 => -0.0,
        3 => f64::NAN,
        4 => f64::INFINITY,
        5 => f64::NEG_INFINITY,
        6 => f64::from_bits(u64::from_le_bytes(r.array::<8>())),
        7 => {
            let m = r.mantissa();
            m * 10f64.powi(i32::from(r.byte_or_zero() % 41) - 20)
        }
        8 => {
            let m = r.mantissa();
            m * 10f64.powi(i32::from(r.byte_or_zero()) * 650 / 255 - 325)
        }
        9 => diameter * r.mantissa() * 2.0,
        10 => step_ulps(sign * diameter, r.byte_or_zero() as i8, precision),
        11 => sign * special(r.byte_or_zero(), precision),
        12 => f64::from(r.byte_or_zero() as i8) / 4.0,
        13 => default * 2f64.powi(i32::from(r.byte_or_zero() as i8)),
        14 => -default,
        _ => f64::from(f32::from_bits(u32::from_le_bytes(r.array::<4>()))),
    };
    if is_param && tag & 0x60 != 0x60 {
        if v.is_finite() {
            v.abs()
        } else {
            default
        }
    } else {
        v
    }
}

/// Turns arbitrary bytes into a case (total; see the module docs for the format).
pub fn decode(bytes: &[u8]) -> Case {
    let mut r = Reader { bytes, pos: 0 };
    let flags = r.byte_or_zero();
    let model = if flags & 1 != 0 {
        ModelKind::Smooth
    } else {
        ModelKind::Frictional
    };
    let normal_force = if flags & 2 != 0 {
        NormalForce::Repulsive
    } else {
        NormalForce::Linear
    };
    let precision = if flags & 4 != 0 {
        Precision::F32
    } else {
        Precision::F64
    };
    let mut v = DEFAULTS;
    for i in 0..13 {
        let diameter = if v[5].is_finite() && v[5] != 0.0 {
            v[5]
        } else {
            1.0
        };
        v[i] = decode_value(&mut r, DEFAULTS[i], diameter, precision, i < 6);
    }
    Case::from_values(precision, model, normal_force, v)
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
    let r = match (case.precision, case.model) {
        (Precision::F64, ModelKind::Frictional) => check_typed::<f64, Frictional>(case, strict),
        (Precision::F64, ModelKind::Smooth) => check_typed::<f64, Smooth>(case, strict),
        (Precision::F32, ModelKind::Frictional) => check_typed::<f32, Frictional>(case, strict),
        (Precision::F32, ModelKind::Smooth) => check_typed::<f32, Smooth>(case, strict),
    };
    r.map_err(|e| format!("{e}\n  case: {case:?}"))
}

/// What the checker knows about the geometry, computed carefully in f64.
struct Geometry {
    /// |d|, accurate to an ulp (hypot).
    r: f64,
    /// The unit normal d / |d|, or (1, 0) for coincident centres (the kernel's convention).
    n: (f64, f64),
    coincident: bool,
    /// sigma^2 and |d|^2 are normal and finite: the contact test is reliable.
    detect_reliable: bool,
}

fn geometry(dx: f64, dy: f64, d: f64, precision: Precision) -> Geometry {
    let (tiny, huge) = match precision {
        Precision::F64 => (2f64.powi(-511), 2f64.powi(510)),
        Precision::F32 => (2f64.powi(-63), 2f64.powi(62)),
    };
    let m = dx.abs().max(dy.abs());
    let coincident = m == 0.0;
    // Tiny (subnormal) d: normalise a copy lifted by an exact power of two, or |n| would carry
    // the subnormal's lost precision (up to ~1e-13 here).
    let lift = if m < 2f64.powi(-500) {
        2f64.powi(600)
    } else {
        1.0
    };
    let (lx, ly) = (dx * lift, dy * lift);
    let rl = lx.hypot(ly);
    let r = rl / lift;
    let n = if coincident {
        (1.0, 0.0)
    } else {
        (lx / rl, ly / rl)
    };
    Geometry {
        r,
        n,
        coincident,
        detect_reliable: d >= 2.0 * tiny && d <= huge && r <= huge,
    }
}

macro_rules! ensure {
    ($cond:expr, $($fmt:tt)+) => {
        if !$cond {
            return Err(format!($($fmt)+));
        }
    };
}

/// `value <= tol`, or the checker's own f64 arithmetic overflowed (only far outside the safe
/// domain), in which case the check says nothing.
fn le(value: f64, tol: f64) -> bool {
    !(value.is_finite() && tol.is_finite()) || value <= tol
}

fn check_typed<R: Real, M: Model>(case: &Case, strict: bool) -> Result<(), String> {
    let f = R::from_f64;
    let c = &case.params;
    let p = ContactParams::<R> {
        k_n: f(c.k_n),
        eta_n: f(c.eta_n),
        k_t: f(c.k_t),
        eta_t: f(c.eta_t),
        mu: f(c.mu),
        diameter: f(c.diameter),
        normal_force: c.normal_force,
    };
    let kin = PairKinematics {
        dx: f(case.kin.dx),
        dy: f(case.kin.dy),
        dvx: f(case.kin.dvx),
        dvy: f(case.kin.dvy),
        spin_sum: f(case.kin.spin_sum),
    };
    let (u_t, dt) = (f(case.u_t), f(case.dt));

    let fin = |x: R| x.to_f64().is_finite();
    let pos = |x: R| fin(x) && x.to_f64() > 0.0;
    let nonneg = |x: R| fin(x) && x.to_f64() >= 0.0;
    let valid = pos(p.k_n)
        && nonneg(p.eta_n)
        && nonneg(p.k_t)
        && nonneg(p.eta_t)
        && nonneg(p.mu)
        && pos(p.diameter);
    let law = match (p.validate(), valid) {
        (Ok(law), true) => law,
        (Err(_), false) => return Ok(()),
        (Ok(_), false) => return Err(format!("validate accepted out-of-range {p:?}")),
        (Err(e), true) => return Err(format!("validate rejected valid parameters: {e}")),
    };

    let inputs = [kin.dx, kin.dy, kin.dvx, kin.dvy, kin.spin_sum, u_t, dt];
    let finite_input = inputs.iter().all(|&x| fin(x));
    let result = contact_checked::<R, M>(&law, &kin, u_t, dt);
    let unchecked = contact::<R, M>(&law, &kin, u_t, dt);
    let negative_step = dt.to_f64() < 0.0;

    let out = match result {
        Err(ContactError::NonFiniteInput) => {
            ensure!(!finite_input, "NonFiniteInput for finite input");
            return Ok(());
        }
        Err(ContactError::NegativeStep) => {
            ensure!(
                finite_input && negative_step,
                "NegativeStep for dt = {dt:?} (finite input: {finite_input})"
            );
            return Ok(());
        }
        Err(ContactError::Overflow) => {
            ensure!(
                finite_input && !negative_step,
                "Overflow instead of an input error"
            );
            let b = safe_bound(case.precision);
            let all = [p.k_n, p.eta_n, p.k_t, p.eta_t, p.mu, p.diameter];
            let bounded = all
                .iter()
                .chain(inputs.iter())
                .all(|x| x.to_f64().abs() <= b);
            let k_t = p.k_t.to_f64();
            let k_t_ok = k_t == 0.0 || k_t >= 1.0 / b || (strict && p.mu.to_f64() == 0.0);
            ensure!(
                !(bounded && k_t_ok),
                "Overflow with every input within the safe bound {b:e}"
            );
            let Some(raw) = unchecked else {
                return Err("Overflow but the unchecked law returned None".into());
            };
            let outs = [raw.fx, raw.fy, raw.torque, raw.f_n, raw.f_t, raw.u_t];
            ensure!(
                outs.iter().any(|&x| !fin(x)),
                "Overflow but the unchecked law's output is finite: {raw:?}"
            );
            return Ok(());
        }
        Err(e) => return Err(format!("unexpected error {e:?}")),
        Ok(out) => out,
    };
    ensure!(finite_input, "Ok for non-finite input: {out:?}");
    ensure!(!negative_step, "Ok for negative dt: {out:?}");
    ensure!(
        unchecked == out,
        "checked and unchecked laws differ: {out:?} vs {unchecked:?}"
    );

    let e = R::EPSILON.to_f64();
    let den = match case.precision {
        Precision::F64 => f64::from_bits(1),
        Precision::F32 => f64::from(f32::from_bits(1)),
    };
    let d = p.diameter.to_f64();
    let (dx, dy) = (kin.dx.to_f64(), kin.dy.to_f64());
    let g = geometry(dx, dy, d, case.precision);
    let detect = g.detect_reliable || strict;

    let Some(c) = out else {
        ensure!(
            !(detect && g.r < d * (1.0 - 4.0 * e)),
            "overlapping pair (|d| = {:e} < sigma = {d:e}) returned None",
            g.r
        );
        return Ok(());
    };
    check_force::<R, M>(&p, &kin, u_t, dt, &c, &g, strict, e, den)?;

    // Equal and opposite: swapping i and j negates d and dv and keeps the spin sum.
    if !g.coincident {
        let swapped = PairKinematics {
            dx: -kin.dx,
            dy: -kin.dy,
            dvx: -kin.dvx,
            dvy: -kin.dvy,
            spin_sum: kin.spin_sum,
        };
        match contact_checked::<R, M>(&law, &swapped, u_t, dt) {
            Ok(Some(s)) => ensure!(
                s.fx == -c.fx
                    && s.fy == -c.fy
                    && s.torque == c.torque
                    && s.f_n == c.f_n
                    && s.f_t == c.f_t
                    && s.u_t == c.u_t
                    && s.overlap == c.overlap
                    && s.sliding == c.sliding,
                "the swapped pair is not equal and opposite: {c:?} vs {s:?}"
            ),
            other => return Err(format!("the swapped pair gave {other:?}, not {c:?}")),
        }
    }
    Ok(())
}

#[allow(clippy::too_many_arguments)]
fn check_force<R: Real, M: Model>(
    p: &ContactParams<R>,
    kin: &PairKinematics<R>,
    u_t: R,
    dt: R,
    c: &ContactForce<R>,
    g: &Geometry,
    strict: bool,
    e: f64,
    den: f64,
) -> Result<(), String> {
    let x = |v: R| v.to_f64();
    let outs = [c.fx, c.fy, c.torque, c.f_n, c.f_t, c.u_t, c.overlap];
    ensure!(
        outs.iter().all(|&v| x(v).is_finite()),
        "non-finite output {c:?}"
    );
    let d = x(p.diameter);
    let (f_n, f_t) = (x(c.f_n), x(c.f_t));
    let overlap = x(c.overlap);

    // Touching, with a sane overlap.
    ensure!(
        (0.0..=d).contains(&overlap),
        "overlap {overlap:e} outside [0, sigma = {d:e}]"
    );
    if g.detect_reliable || strict {
        ensure!(
            g.r <= d * (1.0 + 4.0 * e),
            "separated pair (|d| = {:e} >= sigma = {d:e}) returned a force",
            g.r
        );
    }
    let err = (overlap - (d - g.r)).abs();
    ensure!(
        err <= 4.0 * e * d + den,
        "overlap {overlap:e} != sigma - |d| = {:e}",
        d - g.r
    );

    if p.normal_force == NormalForce::Repulsive {
        ensure!(f_n >= 0.0, "repulsive law pulls: F_n = {f_n:e}");
    }
    ensure!(
        !(strict && c.f_n == -R::MAX),
        "F_n saturated at -MAX: an overflowing pull reported as a finite force"
    );
    // Torque, by construction of the same two roundings.
    let torque = -(p.diameter * R::HALF) * c.f_t;
    ensure!(
        c.torque == torque,
        "torque {:e} != -(sigma/2) F_t = {:e}",
        x(c.torque),
        x(torque)
    );
    if !M::ROTATION {
        ensure!(
            f_t == 0.0 && x(c.torque) == 0.0 && x(c.u_t) == 0.0 && !c.sliding,
            "smooth model with a tangential force, torque or history: {c:?}"
        );
    }

    let (dvx, dvy) = (x(kin.dvx), x(kin.dvy));
    let dv = dvx.hypot(dvy);
    let (nx, ny) = g.n;
    let (tx, ty) = (-ny, nx);
    // F = F_n n + F_t t with n, t the checker's orthonormal pair.
    let (fx, fy) = (x(c.fx), x(c.fy));
    let tol = 6.0 * e * (f_n.abs() + f_t.abs()) + 4.0 * den;
    let along_n = fx * nx + fy * ny;
    let along_t = fx * tx + fy * ty;
    ensure!(
        le((along_n - f_n).abs(), tol) && le((along_t - f_t).abs(), tol),
        "F = ({fx:e}, {fy:e}) is not F_n n + F_t t: projections ({along_n:e}, {along_t:e}) \
         vs (F_n, F_t) = ({f_n:e}, {f_t:e}), n = ({nx:e}, {ny:e})"
    );

    // The normal dashpot: non-conservative rate (F_n - k_n delta) v_n <= 0, weight in
    // [1/2, 3/2].
    let k_delta = x(p.k_n * c.overlap);
    let eta_n = x(p.eta_n);
    let v_n = dvx * nx + dvy * ny;
    let dash = f_n - k_delta;
    let scale = k_delta.abs() + f_n.abs() + 1.5 * eta_n * dv;
    let rate = dash * v_n;
    ensure!(
        le(
            rate,
            (4.0 * e * scale + 4.0 * den * (1.0 + dv + eta_n)) * dv
        ),
        "the normal dashpot adds energy: (F_n - k_n delta) v_n = {rate:e} > 0 \
         (F_n = {f_n:e}, k_n delta = {k_delta:e}, v_n = {v_n:e})"
    );
    let clamped = p.normal_force == NormalForce::Repulsive && f_n == 0.0;
    // The linear law's floor -MAX turns an overflowing (-inf) pull into -MAX instead of an
    // Overflow error (a known limitation, inputs far outside the safe bound).
    let saturated = c.f_n == -R::MAX && !strict;
    if !clamped && !saturated {
        let tol = 4.0 * e * scale + 4.0 * e * eta_n * dv + 4.0 * den * (1.0 + dv + eta_n);
        let a = eta_n * v_n.abs();
        ensure!(
            le(0.5 * a - tol, dash.abs()) && le(dash.abs(), 1.5 * a + tol),
            "normal dashpot |F_n - k_n delta| = {:e} outside [1/2, 3/2] eta_n |v_n| = \
             [{:e}, {:e}]",
            dash.abs(),
            0.5 * a,
            1.5 * a
        );
    }

    if M::ROTATION {
        check_tangential(p, kin, u_t, dt, c, (tx, ty), e, den)?;
    }
    Ok(())
}

/// The tangential force and history of a rotating model (module docs).
#[allow(clippy::too_many_arguments)]
fn check_tangential<R: Real>(
    p: &ContactParams<R>,
    kin: &PairKinematics<R>,
    u_t: R,
    dt: R,
    c: &ContactForce<R>,
    (tx, ty): (f64, f64),
    e: f64,
    den: f64,
) -> Result<(), String> {
    let x = |v: R| v.to_f64();
    let half_d = 0.5 * x(p.diameter);
    let spin = x(kin.spin_sum);
    let (dvx, dvy) = (x(kin.dvx), x(kin.dvy));
    let v_t = dvx * tx + dvy * ty - half_d * spin;
    // |v_t| and |v_n| <= |dv| + (sigma/2) |spin sum| whatever the normal (the kernel's normal
    // for a subnormal |d| is not the checker's).
    let big_v = dvx.hypot(dvy) + (half_d * spin).abs();
    let (f_t, u_new, u_old, dt) = (x(c.f_t), x(c.u_t), x(u_t), x(dt));
    let (k_n, eta_n, k_t, eta_t, mu) = (x(p.k_n), x(p.eta_n), x(p.k_t), x(p.eta_t), x(p.mu));
    // Where the kernel's own velocities overflow its float type (f32: |v| > 3.4e38), only
    // finiteness (checked above) holds.
    if big_v > R::MAX.to_f64() / 4.0 {
        return Ok(());
    }

    // Coulomb over the step's window: |F_t| <= mu max |F_n(tau)| w, with w <= 3/2 the part of
    // the window in contact and |F_n(tau) - F_n(t_n)| <= k_n |v_n| dt over it.
    let f_phys = x(p.k_n * c.overlap).abs() + eta_n * big_v;
    // (v dt first: k_n v alone may underflow where the product with dt does not.)
    let reach = f_phys + k_n * (big_v * dt);
    let bound = 1.5 * mu * reach;
    ensure!(
        le(
            f_t.abs(),
            bound * (1.0 + 32.0 * e) + 32.0 * den * (1.0 + mu)
        ),
        "|F_t| = {f_t:e} exceeds the window's Coulomb bound 1.5 mu (|F_n| + k_n |v| dt) = \
         {bound:e}"
    );
    // The force is at most spring plus dashpot: |F_t| <= 1.5 (k_t max |u| + eta_t |v_t|).
    let u_max = u_old.abs() + 1.5 * big_v * dt;
    let spring_dashpot = 1.5 * (k_t * u_max + eta_t * big_v);
    ensure!(
        le(
            f_t.abs(),
            spring_dashpot * (1.0 + 32.0 * e) + 32.0 * den * (1.0 + k_t + eta_t)
        ),
        "|F_t| = {f_t:e} exceeds spring plus dashpot 1.5 (k_t |u| + eta_t |v|) = \
         {spring_dashpot:e}"
    );
    // The stretch is never lengthened beyond free motion over the window (at most 3/2 dt):
    // sliding only shortens it.
    let tol = 8.0 * e * u_max + 8.0 * den * (1.0 + dt);
    if k_t > 0.0 {
        ensure!(
            le(u_new.abs(), u_max + tol),
            "the stretch grew to |u_t| = {:e} beyond |u_old| + 1.5 |v| dt = {u_max:e}",
            u_new.abs()
        );
    }
    if k_t == 0.0 {
        ensure!(u_new == 0.0, "history {u_new:e} stored with k_t = 0");
    } else if !c.sliding {
        // Sticking: the history moved by v_t times a fraction of the step in [0, 3/2].
        let du = u_new - u_old;
        let step = 1.5 * v_t.abs() * dt;
        let tol_u = 4.0 * e * (u_new.abs() + u_old.abs()) + 8.0 * e * big_v * dt + tol;
        ensure!(
            le(-du * v_t.signum(), tol_u) && le(du.abs(), step + tol_u),
            "sticking history moved by {du:e}, not a fraction in [0, 3/2] of v_t dt = {:e}",
            v_t * dt
        );
    }
    // A fresh contact (no stored stretch) pushes against the slip.
    if u_old == 0.0 && v_t.abs() > 8.0 * e * big_v + 8.0 * den {
        ensure!(
            f_t * v_t <= 0.0,
            "fresh contact: friction F_t = {f_t:e} does not oppose the slip v_t = {v_t:e}"
        );
    }
    Ok(())
}

/// Hand-made edge cases, each with a file name, that `tests/fuzz_corpus.rs` keeps in
/// `fuzz/corpus/contact_law/` as `seed-<name>` (regenerate with `GRANSHEAR_WRITE_SEEDS=1`).
pub fn seed_cases() -> Vec<(&'static str, Case)> {
    let base = Case::thesis();
    let with = |f: &dyn Fn(&mut Case)| {
        let mut c = base;
        f(&mut c);
        c
    };
    let f32c = |c: Case| Case {
        precision: Precision::F32,
        ..c
    };
    let smooth = |c: Case| Case {
        model: ModelKind::Smooth,
        ..c
    };
    let repulsive = |mut c: Case| {
        c.params.normal_force = NormalForce::Repulsive;
        c
    };
    let b = safe_bound(Precision::F64);
    let approaching_first_touch = with(&|c| {
        c.kin = PairKinematics {
            dx: 1.0 - 1e-4,
            dy: 0.0,
            dvx: -1.0,
            dvy: 0.2,
            spin_sum: 0.0,
        };
        c.u_t = 0.0;
    });
    let receding_last_touch = with(&|c| {
        c.kin = PairKinematics {
            dx: 1.0 - 1e-5,
            dy: 0.0,
            dvx: 10.0,
            dvy: 0.0,
            spin_sum: 0.0,
        };
        c.dt = 1e-5;
    });
    let sliding = with(&|c| {
        c.kin = PairKinematics {
            dx: 0.0,
            dy: 0.99,
            dvx: 3.0,
            dvy: -0.1,
            spin_sum: -4.0,
        };
        c.u_t = 0.0;
    });
    let sticking_history = with(&|c| {
        c.kin = PairKinematics {
            dx: -0.7,
            dy: -0.7,
            dvx: 0.01,
            dvy: -0.01,
            spin_sum: 0.0,
        };
        c.u_t = 1e-3;
    });
    let all_huge = |v: f64| {
        let mut c = base;
        c.params.k_n = v;
        c.params.eta_n = v;
        c.params.k_t = v;
        c.params.eta_t = v;
        c.params.mu = v;
        c.params.diameter = v;
        c.kin = PairKinematics {
            dx: v / 2.0,
            dy: -v / 3.0,
            dvx: -v,
            dvy: v,
            spin_sum: v,
        };
        c.u_t = -v;
        c.dt = v;
        c
    };
    vec![
        (
            // Once a known bug: 1/k_t overflowed, and mu = 0 stored a NaN history.
            "subnormal-k-t-frictionless",
            with(&|c| {
                c.params.k_t = 1e-310;
                c.params.mu = 0.0;
                c.u_t = 0.0;
            }),
        ),
        ("thesis", base),
        ("thesis-f32", f32c(base)),
        ("thesis-smooth", smooth(base)),
        ("thesis-repulsive", repulsive(base)),
        (
            "coincident",
            with(&|c| {
                c.kin.dx = 0.0;
                c.kin.dy = 0.0;
            }),
        ),
        (
            "coincident-negative-zero",
            with(&|c| {
                c.kin.dx = -0.0;
                c.kin.dy = -0.0;
            }),
        ),
        (
            "coincident-smooth-f32",
            f32c(smooth(with(&|c| {
                c.kin.dx = 0.0;
                c.kin.dy = 0.0;
            }))),
        ),
        (
            "exactly-touching",
            with(&|c| {
                c.kin.dx = 1.0;
                c.kin.dy = 0.0;
            }),
        ),
        (
            "one-ulp-inside",
            with(&|c| {
                c.kin.dx = next_up(1.0, Precision::F64) - f64::EPSILON;
                c.kin.dy = 0.0;
            }),
        ),
        (
            "one-ulp-inside-f32",
            f32c(with(&|c| {
                c.kin.dx = f64::from(1.0f32 - f32::EPSILON / 2.0);
                c.kin.dy = 0.0;
            })),
        ),
        (
            "separated",
            with(&|c| {
                c.kin.dx = 3.0;
                c.kin.dy = -2.0;
            }),
        ),
        (
            "nearly-coincident",
            with(&|c| {
                c.kin.dx = 1e-12;
                c.kin.dy = -1e-13;
            }),
        ),
        (
            "huge-overlap-big-disc",
            with(&|c| {
                c.params.diameter = 1e6;
                c.kin.dx = 1.0;
            }),
        ),
        ("approaching-first-touch", approaching_first_touch),
        (
            "approaching-first-touch-smooth",
            smooth(approaching_first_touch),
        ),
        ("receding-last-touch", receding_last_touch),
        (
            "receding-last-touch-repulsive",
            repulsive(receding_last_touch),
        ),
        (
            "receding-last-touch-repulsive-f32",
            f32c(repulsive(receding_last_touch)),
        ),
        ("sliding-fresh", sliding),
        ("sliding-fresh-f32", f32c(sliding)),
        (
            "sliding-against-history",
            with(&|c| {
                c.kin = sliding.kin;
                c.u_t = 0.5;
            }),
        ),
        ("sticking-history", sticking_history),
        (
            "pure-spin",
            with(&|c| {
                c.kin.dvx = 0.0;
                c.kin.dvy = 0.0;
                c.kin.spin_sum = 10.0;
                c.u_t = 0.0;
            }),
        ),
        (
            "frictionless-elastic",
            with(&|c| {
                c.params.eta_n = 0.0;
                c.params.eta_t = 0.0;
                c.params.k_t = 0.0;
                c.params.mu = 0.0;
            }),
        ),
        (
            "zero-k-t-sliding",
            with(&|c| {
                c.params.k_t = 0.0;
                c.kin = sliding.kin;
            }),
        ),
        ("zero-dt", with(&|c| c.dt = 0.0)),
        ("subnormal-dt", with(&|c| c.dt = f64::from_bits(3))),
        (
            "subnormal-distance-normal-not-unit",
            with(&|c| {
                c.kin.dx = 2e-162;
                c.kin.dy = 0.0;
            }),
        ),
        (
            "subnormal-distance-normal-wrong-direction",
            with(&|c| {
                c.kin.dx = -1e-170;
                c.kin.dy = 0.0;
            }),
        ),
        ("negative-dt", with(&|c| c.dt = -THESIS_DT)),
        ("nan-dx", with(&|c| c.kin.dx = f64::NAN)),
        ("inf-dvy", with(&|c| c.kin.dvy = f64::INFINITY)),
        ("nan-spin", with(&|c| c.kin.spin_sum = f64::NAN)),
        ("neg-inf-history", with(&|c| c.u_t = f64::NEG_INFINITY)),
        ("nan-dt-f32", f32c(with(&|c| c.dt = f64::NAN))),
        ("invalid-k-n", with(&|c| c.params.k_n = -3000.0)),
        ("invalid-mu-nan", with(&|c| c.params.mu = f64::NAN)),
        ("invalid-diameter-zero", with(&|c| c.params.diameter = 0.0)),
        ("all-1e100-overflows", all_huge(1e100)),
        ("all-at-safe-bound", all_huge(b)),
        (
            "all-at-safe-bound-f32",
            f32c(all_huge(safe_bound(Precision::F32))),
        ),
        (
            "tiny-magnitudes",
            with(&|c| {
                c.params.k_n = 1e-300;
                c.params.eta_n = 1e-300;
                c.params.k_t = 1e-75;
                c.params.eta_t = 1e-300;
                c.kin.dvx = -1e-300;
                c.kin.dvy = 1e-300;
                c.kin.spin_sum = 1e-300;
                c.u_t = 1e-300;
                c.dt = 1e-300;
            }),
        ),
        (
            "huge-stiffness-fast",
            with(&|c| {
                c.params.k_n = 1e60;
                c.params.k_t = 1e60;
                c.kin.dvx = -1e30;
                c.kin.dvy = 1e30;
            }),
        ),
        (
            "strong-damping-pulls",
            with(&|c| {
                c.params.eta_n = 1e4;
                c.kin.dvx = 5.0;
            }),
        ),
        (
            "strong-damping-pulls-repulsive-smooth",
            repulsive(smooth(with(&|c| {
                c.params.eta_n = 1e4;
                c.kin.dvx = 5.0;
            }))),
        ),
        (
            "tiny-distance-at-normal-limit",
            with(&|c| {
                c.kin.dx = 2f64.powi(-511);
                c.kin.dy = -(2f64.powi(-511));
            }),
        ),
    ]
}

/// The known limitations (module docs), one case each, kept in `fuzz/known_bugs/contact_law/`:
/// they fail [`check_case_strict`] and pass [`check_case`].
pub fn known_bug_cases() -> Vec<(&'static str, Case)> {
    let base = Case::thesis();
    let with = |f: &dyn Fn(&mut Case)| {
        let mut c = base;
        f(&mut c);
        c
    };
    vec![
        (
            "tiny-diameter-misses-overlap",
            with(&|c| {
                c.params.diameter = 1e-200;
                c.kin.dx = 5e-201;
                c.kin.dy = 0.0;
            }),
        ),
        (
            "huge-diameter-misses-overlap",
            with(&|c| {
                c.params.diameter = 1e200;
                c.kin.dx = 5e199;
                c.kin.dy = 0.0;
            }),
        ),
        (
            // The smooth model: a rotating one now reports this input as Overflow, because
            // the window's Coulomb limit overflows first (dem::friction); the normal force's
            // saturation itself is unchanged.
            "linear-law-saturates-overflowing-pull",
            with(&|c| {
                c.model = ModelKind::Smooth;
                c.params.eta_n = 1e300;
                c.kin.dvx = 1e10;
                c.dt = 1e-3;
            }),
        ),
    ]
}
