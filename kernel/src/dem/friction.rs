//! The tangential force of a contact over one time step: spring, dashpot and Coulomb sliding
//! (thesis (2.6)), integrated exactly over the step for a normal force and a tangential
//! velocity taken linear and constant within it.
//!
//! Conventions as in [`contact`](super::contact): v_t is the contact point's relative
//! tangential velocity, u_t the spring's stretch, the trial force is T = -k_t u_t - eta_t v_t,
//! and |F_t| <= L = mu |F_n| (mu max(F_n, 0) for the repulsive law).
//!
//! ## The sliding rule
//!
//! While |T| <= L the contact sticks, F_t = T and u_t' = v_t. Beyond, it slides, F_t = L sign(T),
//! and the stretch is *shortened* just enough that spring plus dashpot equal the sliding force
//! (T = F_t), but never lengthened and never reversed. In continuous time this is the stretch
//! moving with u_t' = v_t inside the interval
//!
//! ```text
//! B- <= u_t <= B+,   B+ = max(0, (L - eta_t v_t)/k_t),   B- = min(0, (-L - eta_t v_t)/k_t)
//! ```
//!
//! and carried along by its ends where they push (a sweeping process: continuous in time, with
//! a limit as dt -> 0). The thesis does not spell out a rule (SPEC 1). Two common ones were
//! measured against this one with the converged two-body collision
//! ([`converged`](crate::collision::converged), docs/restitution.md):
//! - truncating the spring alone to the limit, k_t |u_t| <= L (Cundall-Strack): it cuts the
//!   stretch in finite jumps whenever the spring and the dashpot oppose at the limit, and near
//!   the stick/slip crossover (cot gamma 1-1.3) those jumps chatter, so beta has no clean limit
//!   in dt (it wanders by ~1e-3 as the step is refined);
//! - rescaling the stretch so that spring plus dashpot equal the limit whatever its sign or
//!   length (LAMMPS `hooke/history`): identical to this rule except where it lengthens or
//!   reverses the spring, which stores energy the contact never received (beta > 1 is possible).
//!
//! ## The step
//!
//! A step's force stands for a window of width dt around its evaluation time t_n (both
//! integrators accumulate impulses as dt times the force). The contact occupies [a, b] of it, in
//! tau = t - t_n: the whole window [-dt/2, dt/2], or from the touch (first step) or to the
//! separation (last step), as the contact law estimates them. The history stores u_t at the
//! window's end, t_n + dt/2, which is where the next window begins. Within the window
//!
//! ```text
//! F_n(tau) = F_n(t_n) - k_n v_n tau     (the overlap's rate; the dashpot's change is neglected,
//!                                        exact at F_n = 0, where the normal acceleration vanishes)
//! v_t      = constant
//! ```
//!
//! so L, B+ and B- are piecewise linear (kinks where F_n = 0 and where L = |eta_t v_t|), the
//! stretch is piecewise linear (kinks where it meets an end of its interval), and the step's
//! force is the exact mean of clamp(T, -L, L) over the window. Two common cases take a fast
//! path (checked at the window's ends, which suffices for linear functions): a step that sticks
//! throughout, F_t = T at the midpoint of [a, b] times (b - a)/dt, and one that sticks and then
//! slides, or slides throughout, against one side of the limit; the rest (the zero of F_n, a
//! kink of the stretch's interval, slip reversal) is swept piece by piece. In the thesis scene's
//! dilute start 95% of the contact steps take a fast path, and the step costs 0.4% more
//! instructions than with the point rule it replaced (docs/PERFORMANCE.md).
//!
//! This makes every stick/slip switch, and the zero of F_n near the end of the contact (where L
//! vanishes and the stretch is cut whatever the impact angle), fall where it falls within the
//! step instead of on the step's grid: the tangential restitution at dt = t_c/50 is within
//! 1e-3 of the converged value (tests/collision_tangential.rs).

use super::contact::{ContactParams, NormalForce};
use crate::Real;

/// The tangential part of a contact's force over one step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Tangential<R> {
    /// F_t along t: the window mean.
    pub f_t: R,
    /// The stretch to store: u_t at the end of the step's window.
    pub u_t: R,
    /// Whether the Coulomb limit was reached within the window.
    pub sliding: bool,
}

/// The part [a, b] of the step's window [-dt/2, dt/2] (in time from the evaluation) the
/// contact occupies.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Window<R> {
    /// Start: -dt/2, or the touch in the first step.
    pub a: R,
    /// End: dt/2, or the separation in the last step.
    pub b: R,
}

/// The normal force over the window: F_n(tau) = f0 - k_n v_n tau, limited by the law.
#[derive(Clone, Copy, Debug)]
struct Limit<R> {
    f0: R,
    k_n: R,
    v_n: R,
    mu: R,
    repulsive: bool,
}

impl<R: Real> Limit<R> {
    /// mu |F_n(tau)| (mu max(F_n, 0) for the repulsive law).
    fn at(&self, tau: R) -> R {
        self.of(self.force(tau))
    }

    /// The limit for a normal force `f`. Never NaN: where the product is (0 times an
    /// overflowed force, outside the float range a simulation can reach), the limit is zero, so
    /// that the trial force is still clamped to something finite.
    fn of(&self, f: R) -> R {
        let f = if self.repulsive {
            f.max(R::ZERO)
        } else {
            f.abs()
        };
        let l = self.mu * f;
        if l >= R::ZERO {
            l
        } else {
            R::ZERO
        }
    }

    /// F_n(tau), with v_n tau formed first (k_n v_n alone may overflow where the product with
    /// tau does not).
    fn force(&self, tau: R) -> R {
        self.f0 - self.k_n * (self.v_n * tau)
    }

    /// Where F_n = `level` (one of the kinks), if F_n changes in time.
    fn time_of(&self, level: R) -> R {
        if self.k_n * self.v_n != R::ZERO {
            (self.f0 - level) / self.k_n / self.v_n
        } else {
            R::MAX
        }
    }
}

/// The tangential force (module docs) for relative tangential velocity `v_t`, the physical
/// normal force at the evaluation `f_n0` (unclamped: k_n delta - eta_n v_n), the normal
/// velocity `v_n`, the stored stretch `u_t`, the window `win` and the step `dt`.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(crate) fn tangential<R: Real>(
    p: &ContactParams<R>,
    win: &Window<R>,
    v_t: R,
    f_n0: R,
    v_n: R,
    u_t: R,
    dt: R,
) -> Tangential<R> {
    let limit = Limit {
        f0: f_n0,
        k_n: p.k_n,
        v_n,
        mu: p.mu,
        repulsive: p.normal_force == NormalForce::Repulsive,
    };
    let d = p.eta_t * v_t;
    let (a, b) = (win.a, win.b);
    let h = dt * R::HALF;
    if !(b > a && dt > R::ZERO && p.k_t > R::ZERO) {
        // No window (an instantaneous evaluation) or no spring: the force at t_n.
        let trial = -p.k_t * u_t - d;
        let l = limit.at(R::ZERO);
        let f_t = trial.max(-l).min(l);
        let u = if p.k_t > R::ZERO { u_t } else { R::ZERO };
        return Tangential {
            f_t,
            u_t: u,
            sliding: f_t != trial,
        };
    }
    // The largest Coulomb limit over the window. Beyond the float range (only for inputs far
    // outside any simulation: mu k_n |v_n| dt > MAX) no clamp can be computed: the force is
    // reported as overflowed (infinite), which `contact_checked` turns into its Overflow error.
    let reach = if p.mu > R::ZERO {
        p.mu * (f_n0.abs() + p.k_n * (v_n.abs() * dt))
    } else {
        R::ZERO
    };
    if !(reach <= R::MAX) {
        return Tangential {
            f_t: R::MAX * R::TWO, // +inf
            u_t,
            sliding: true,
        };
    }
    let k = p.k_t;
    let (f_a, f_b) = (limit.force(a), limit.force(b));
    let (l_a, l_b) = (limit.of(f_a), limit.of(f_b));
    // F_n keeps its sign over [a, b], so L is linear there.
    let linear = (f_a > R::ZERO) == (f_b > R::ZERO);
    let stretch_end = u_t + v_t * (b - a);
    let (trial_a, trial_b) = (-k * u_t - d, -k * stretch_end - d);
    if linear && trial_a.abs() <= l_a && trial_b.abs() <= l_b {
        // Sticks throughout (linear functions inside at both ends stay inside).
        let mid = u_t + v_t * (b - a) * R::HALF;
        return Tangential {
            f_t: (-k * mid - d) * ((b - a) / dt),
            u_t: u_t + v_t * (h - a),
            sliding: false,
        };
    }
    // Sticks, then slides (or slides throughout): the free trial force T inside the limit or
    // beyond it at the start and beyond it at the end on one side, the end of the stretch's
    // interval on that side (B+ for T < -L, B- for T > L) moving outward no faster than the
    // stretch, and no kink of it (L = |eta_t v_t|) inside. Then T is free until it meets the
    // limit at tau_h (linear interpolation: both are linear), F_t = -+L after, and the stretch
    // ends at min(free, B+) (or max(free, B-)).
    let side = if trial_b < -l_b {
        R::ONE
    } else if trial_b > l_b {
        -R::ONE
    } else {
        R::ZERO
    };
    let (g_a, g_b) = (side * trial_a + l_a, side * trial_b + l_b);
    if linear && side != R::ZERO && side * trial_a <= l_a && (l_a > d.abs()) == (l_b > d.abs()) {
        let end = |l: R| {
            let u = (side * l - d) / k;
            if side > R::ZERO {
                u.max(R::ZERO)
            } else {
                u.min(R::ZERO)
            }
        };
        let (e_a, e_b) = (end(l_a), end(l_b));
        if side * (v_t * (b - a) - (e_b - e_a)) >= R::ZERO {
            // g = side T + L: > 0 inside, <= 0 at or beyond the limit (g_b < 0).
            let x = if g_a > R::ZERO {
                g_a / (g_a - g_b)
            } else {
                R::ZERO
            };
            let l_h = l_a + (l_b - l_a) * x;
            let free = x * (trial_a - side * l_h) * R::HALF;
            let slid = -side * (R::ONE - x) * (l_h + l_b) * R::HALF;
            let u_b = if side > R::ZERO {
                stretch_end.min(e_b)
            } else {
                stretch_end.max(e_b)
            };
            return Tangential {
                f_t: (free + slid) * ((b - a) / dt),
                u_t: u_b + v_t * (h - b),
                sliding: true,
            };
        }
    }
    sweep(k, d, v_t, &limit, a, b, h, u_t, dt)
}

/// The general path: the stretch swept through the window piece by piece (module docs).
#[inline(never)]
#[allow(clippy::too_many_arguments)]
fn sweep<R: Real>(
    k: R,
    d: R,
    v: R,
    limit: &Limit<R>,
    a: R,
    b: R,
    h: R,
    u_start: R,
    dt: R,
) -> Tangential<R> {
    // The kinks of L and of B+-: F_n = 0 and L = |d| (F_n = +-|d|/mu).
    let level = if limit.mu > R::ZERO {
        d.abs() / limit.mu
    } else {
        R::MAX
    };
    let inner = |t: R| t.max(a).min(b);
    let (c1, c2, c3) = sort3(
        inner(limit.time_of(R::ZERO)),
        inner(limit.time_of(level)),
        inner(limit.time_of(-level)),
    );
    let upper = |tau: R| ((limit.at(tau) - d) / k).max(R::ZERO);
    let lower = |tau: R| ((-limit.at(tau) - d) / k).min(R::ZERO);
    let mut u = u_start;
    let (mut clamped, mut free) = (R::ZERO, R::ZERO);
    // Whether the stretch was carried by an end of its interval at some point (sliding with
    // the trial force at the limit).
    let mut carried = false;
    for (from, to) in [(a, c1), (c1, c2), (c2, c3), (c3, b)] {
        let len = to - from;
        if !(len > R::ZERO) {
            continue;
        }
        let (up0, up1, lo0, lo1) = (upper(from), upper(to), lower(from), lower(to));
        let cut = u.max(lo0).min(up0);
        carried |= cut != u;
        u = cut;
        let (s_up, s_lo) = ((up1 - up0) / len, (lo1 - lo0) / len);
        // Free until the stretch meets an end of its interval, then carried by it.
        let t_up = if v > s_up {
            (up0 - u) / (v - s_up)
        } else {
            R::MAX
        };
        let t_lo = if v < s_lo {
            (u - lo0) / (s_lo - v)
        } else {
            R::MAX
        };
        let hit = t_up.min(t_lo).max(R::ZERO).min(len);
        carried |= hit < len;
        let u_hit = u + v * hit;
        // Carried by an end, the stretch is that end or the free motion, whichever is shorter
        // (the same thing in exact arithmetic; in floating point, a hit found within rounding of
        // the interval's end must not jump the stretch to a far-away end).
        let free_to = u_hit + v * (len - hit);
        let u_to = if hit < len {
            if t_up <= t_lo {
                up1.min(free_to)
            } else {
                lo1.max(free_to)
            }
        } else {
            u_hit
        };
        let (l0, l1) = (limit.at(from), limit.at(to));
        let l_hit = l0 + (l1 - l0) * (hit / len);
        for (u0, u1, q0, q1, span) in [
            (u, u_hit, l0, l_hit, hit),
            (u_hit, u_to, l_hit, l1, len - hit),
        ] {
            let piece = Linear {
                p0: -k * u0 - d,
                p1: -k * u1 - d,
                q0,
                q1,
            };
            // Means times fractions of dt (a product with the span itself could overflow).
            let share = span / dt;
            clamped += piece.clamped_mean() * share;
            free += piece.mean() * share;
        }
        u = u_to;
    }
    Tangential {
        f_t: clamped,
        u_t: u + v * (h - b),
        sliding: carried || clamped != free,
    }
}

/// Three numbers in increasing order.
#[inline(always)]
fn sort3<R: Real>(x: R, y: R, z: R) -> (R, R, R) {
    let (lo, hi) = (x.min(y), x.max(y));
    (lo.min(z), lo.max(z).min(hi), hi.max(z))
}

/// A trial force p and a limit q >= 0, both linear over an interval (values at its ends).
struct Linear<R> {
    p0: R,
    p1: R,
    q0: R,
    q1: R,
}

impl<R: Real> Linear<R> {
    /// The mean of p over the interval.
    fn mean(&self) -> R {
        (self.p0 + self.p1) * R::HALF
    }

    /// The mean of p clamped to [-q, q] over the interval: exact, by splitting where p crosses
    /// q or -q (the clamp is linear between those points).
    fn clamped_mean(&self) -> R {
        let at = |x: R| {
            let (p, q) = (
                self.p0 + (self.p1 - self.p0) * x,
                self.q0 + (self.q1 - self.q0) * x,
            );
            p.max(-q).min(q)
        };
        // Where p - q and p + q change sign, as fractions of the interval.
        let cross = |d0: R, d1: R| {
            if (d0 < R::ZERO) != (d1 < R::ZERO) && d0 != d1 {
                (d0 / (d0 - d1)).max(R::ZERO).min(R::ONE)
            } else {
                R::ONE
            }
        };
        let x = cross(self.p0 - self.q0, self.p1 - self.q1);
        let y = cross(self.p0 + self.q0, self.p1 + self.q1);
        let (x1, x2) = (x.min(y), x.max(y));
        let piece = |from: R, to: R| (at(from) + at(to)) * R::HALF * (to - from);
        piece(R::ZERO, x1) + piece(x1, x2) + piece(x2, R::ONE)
    }
}
