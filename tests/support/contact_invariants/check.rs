//! The invariants of one case (listed in the parent module docs).

use super::*;

/// What the checker knows about the geometry, computed carefully in f64.
pub(super) struct Geometry {
    /// |d|, accurate to an ulp (hypot).
    r: f64,
    /// The unit normal d / |d|, or (1, 0) for coincident centres (the kernel's convention).
    pub(super) n: (f64, f64),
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

/// `value <= tol`, or the checker's own f64 arithmetic overflowed (only far outside the safe
/// domain), in which case the check says nothing.
pub(super) fn le(value: f64, tol: f64) -> bool {
    !(value.is_finite() && tol.is_finite()) || value <= tol
}

/// A contact law the checker knows: how a case's six parameters become the law's, which of
/// them are in range, and the law's own invariants of a touching pair.
pub(super) trait Checked<R: Real>: ContactLaw<R> {
    /// The law's parameters from a case's (k_n, eta_n, k_t, eta_t, mu, sigma).
    fn params_of(p: &ContactParams<R>) -> Self::Params;
    /// Whether the law's validation must accept them.
    fn in_range(p: &ContactParams<R>) -> bool;
    /// The law's invariants of a touching pair (the frame ones already checked).
    fn check_force<M: Model>(&self, t: &Touch<'_, R>) -> Result<(), String>;
}

/// A touching pair to check: the inputs, the law's result, the checker's geometry, and the
/// precision's epsilon `e` and smallest subnormal `den`.
pub(super) struct Touch<'a, R> {
    pub kin: &'a PairKinematics<R>,
    pub u_t: R,
    pub dt: R,
    pub c: &'a ContactForce<R>,
    pub g: &'a Geometry,
    pub strict: bool,
    pub e: f64,
    pub den: f64,
}

/// Finite and positive, or non-negative, in the precision.
pub(super) fn positive<R: Real>(x: R) -> bool {
    x.to_f64().is_finite() && x.to_f64() > 0.0
}
pub(super) fn non_negative<R: Real>(x: R) -> bool {
    x.to_f64().is_finite() && x.to_f64() >= 0.0
}

impl<R: Real> Checked<R> for LinearSpringDashpot<R> {
    fn params_of(p: &ContactParams<R>) -> ContactParams<R> {
        *p
    }

    fn in_range(p: &ContactParams<R>) -> bool {
        positive(p.k_n)
            && non_negative(p.eta_n)
            && non_negative(p.k_t)
            && non_negative(p.eta_t)
            && non_negative(p.mu)
            && positive(p.diameter)
    }

    fn check_force<M: Model>(&self, t: &Touch<'_, R>) -> Result<(), String> {
        check_linear::<R, M>(self.params(), t)
    }
}

pub(super) fn check_typed<R: Real, M: Model, L: Checked<R>>(
    case: &Case,
    strict: bool,
) -> Result<(), String> {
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
    let law = match (L::new(&L::params_of(&p)), L::in_range(&p)) {
        (Ok(law), true) => law,
        (Err(_), false) => return Ok(()),
        (Ok(_), false) => return Err(format!("validate accepted out-of-range {p:?}")),
        (Err(e), true) => return Err(format!("validate rejected valid parameters: {e}")),
    };

    let inputs = [kin.dx, kin.dy, kin.dvx, kin.dvy, kin.spin_sum, u_t, dt];
    let finite_input = inputs.iter().all(|&x| fin(x));
    let result = law.force_checked::<M>(&kin, u_t, dt);
    let unchecked = law.force::<M>(&kin, u_t, dt);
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
    check_frame::<R, M>(p.diameter, &c, &g, strict, e, den)?;
    law.check_force::<M>(&Touch {
        kin: &kin,
        u_t,
        dt,
        c: &c,
        g: &g,
        strict,
        e,
        den,
    })?;

    // Equal and opposite: swapping i and j negates d and dv and keeps the spin sum.
    if !g.coincident {
        let swapped = PairKinematics {
            dx: -kin.dx,
            dy: -kin.dy,
            dvx: -kin.dvx,
            dvy: -kin.dvy,
            spin_sum: kin.spin_sum,
        };
        match law.force_checked::<M>(&swapped, u_t, dt) {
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

/// The invariants of a touching pair every law shares: finite output, the overlap, the torque
/// -(sigma/2) F_t, no tangential part for a smooth model, F = F_n n + F_t t.
pub(super) fn check_frame<R: Real, M: Model>(
    diameter: R,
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
    let d = x(diameter);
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

    // Torque, by construction of the same two roundings.
    let torque = -(diameter * R::HALF) * c.f_t;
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

    Ok(())
}

/// The linear law's own invariants (module docs): the repulsive clamp, the dashpot's rate and
/// weights, the tangential force.
fn check_linear<R: Real, M: Model>(p: &ContactParams<R>, t: &Touch<'_, R>) -> Result<(), String> {
    let Touch {
        kin,
        u_t,
        dt,
        c,
        g,
        strict,
        e,
        den,
    } = *t;
    let x = |v: R| v.to_f64();
    let f_n = x(c.f_n);
    if p.normal_force == NormalForce::Repulsive {
        ensure!(f_n >= 0.0, "repulsive law pulls: F_n = {f_n:e}");
    }
    ensure!(
        !(strict && c.f_n == -R::MAX),
        "F_n saturated at -MAX: an overflowing pull reported as a finite force"
    );
    let (dvx, dvy) = (x(kin.dvx), x(kin.dvy));
    let dv = dvx.hypot(dvy);
    let (nx, ny) = g.n;
    let (tx, ty) = (-ny, nx);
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

    // A saturated F_n makes the Coulomb limit mu MAX, beyond any physical bound the tangential
    // checks can draw: the same known limitation, so they are skipped with it.
    if M::ROTATION && !saturated {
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
