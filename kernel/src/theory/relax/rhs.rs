//! The right-hand side of the 1D equations: face fluxes, wall faces, cell rates (module doc of
//! [`super`]).

use super::{Channel, Field, Model, RelaxError, Walls};
use crate::theory::coeffs::Coefficients;
use crate::Real;

/// (nu, u_x, u_y, theta) of cell `k` of a field-major conservative state of `n` cells
/// (`k < n`, `state.len() == 4 n`: checked by the caller).
#[inline]
pub(super) fn primitive<R: Real>(state: &[R], n: usize, k: usize) -> [R; 4] {
    let nu = state[k];
    let inv = R::ONE / nu;
    [
        nu,
        state[n + k] * inv,
        state[2 * n + k] * inv,
        R::TWO * state[3 * n + k] * inv,
    ]
}

/// The first cell whose nu is outside (0, `packing`), theta <= 0, or a field not finite.
pub(super) fn check_state<R: Real>(
    state: &[R],
    n: usize,
    h: R,
    height: R,
    t: R,
    packing: R,
) -> Result<(), RelaxError<R>> {
    for k in 0..n {
        let [nu, ux, uy, th] = primitive(state, n, k);
        let y = -height * R::HALF + (R::from_u32(k as u32) + R::HALF) * h;
        let bad = |field, value| Err(RelaxError::NonPhysical { t, y, field, value });
        if !(nu.is_finite() && nu > R::ZERO && nu < packing) {
            return bad(Field::Nu, nu);
        }
        if !ux.is_finite() {
            return bad(Field::Ux, ux);
        }
        if !uy.is_finite() {
            return bad(Field::Uy, uy);
        }
        if !(th.is_finite() && th > R::ZERO) {
            return bad(Field::Theta, th);
        }
    }
    Ok(())
}

/// Fluxes through one face (positive in +y) and what the cells beside it need.
#[derive(Clone, Copy, Default)]
struct Face<R> {
    mass: R,
    mx: R,
    my: R,
    e: R,
    /// -P_xy d_y u_x - P_yy d_y u_y at the face.
    work: R,
    /// u_y at the face (for div u in chi).
    uy: R,
    /// Diffusivities for the stiffness bound: max over the three diffusion terms, per nu.
    diff: R,
    /// Sound speed plus |u_y|.
    signal: R,
}

/// The coefficient of -theta^(1/2) d_y u_y in P_yy: B eta + s mu (module doc).
#[inline]
fn normal_viscosity<R: Real, M: Model>(c: &Coefficients<R>, eta: R, mu: R) -> R {
    let bulk = if M::FULL { eta } else { R::ZERO };
    bulk + if c.traceless_strain() {
        mu * R::HALF
    } else {
        mu
    }
}

/// A face with values `v` (nu, u_x, u_y, theta) and gradients `d` of the same, nu_min the
/// smaller nu of the cells beside it.
#[inline]
fn face<R: Real, M: Model>(c: &Coefficients<R>, v: [R; 4], d: [R; 4], nu_min: R) -> Face<R> {
    let [nu, ux, uy, th] = v;
    let t = c.values(nu);
    let sq = th.sqrt();
    let pxy = -t.mu * R::HALF * sq * d[1];
    let bv = normal_viscosity::<R, M>(c, t.eta, t.mu);
    let pyy = t.p * th - bv * sq * d[2];
    let q = -t.kappa * sq * d[3] - t.lambda * th * sq * d[0];
    let mass = nu * uy;
    let adv = if M::FULL { mass } else { R::ZERO };
    let diff = (t.mu * R::HALF).max(bv).max(R::TWO * t.kappa) * sq / nu_min;
    let c2 = th * (t.dp + R::TWO * t.p * t.p / (nu * nu));
    Face {
        mass,
        mx: adv * ux + pxy,
        my: adv * uy + pyy,
        e: mass * th * R::HALF + q,
        work: -pxy * d[1] - pyy * d[2],
        uy,
        diff,
        signal: c2.max(R::ZERO).sqrt() + uy.abs(),
    }
}

/// An interior face between cells `l` and `r`.
#[inline]
fn interior<R: Real, M: Model>(c: &Coefficients<R>, l: [R; 4], r: [R; 4], h: R) -> Face<R> {
    let mut v = [R::ZERO; 4];
    let mut d = [R::ZERO; 4];
    for i in 0..4 {
        v[i] = (l[i] + r[i]) * R::HALF;
        d[i] = (r[i] - l[i]) / h;
    }
    face::<R, M>(c, v, d, l[0].min(r[0]))
}

/// A wall face. `inner` is the cell beside the wall, `next` the one after; `sign` is -1 at the
/// bottom (wall below the cell, wall speed -U) and +1 at the top.
fn wall<R: Real, M: Model>(
    ch: &Channel<R>,
    c: &Coefficients<R>,
    inner: [R; 4],
    next: [R; 4],
    sign: R,
    h: R,
) -> Face<R> {
    let half_h = h * R::HALF;
    // nu at the wall: linear extrapolation (8.14), limited to [nu_1/2, 2 nu_1].
    let nu_w = (inner[0] + (inner[0] - next[0]) * R::HALF)
        .max(inner[0] * R::HALF)
        .min((inner[0] * R::TWO).min(c.max_density() * R::from_f64(0.999)));
    let t = c.values(nu_w);
    let u_wall = sign * ch.wall_speed;
    // Gradients point in +y: (wall - inner) / (h/2) at the top, (inner - wall) / (h/2) at the
    // bottom, i.e. sign * (wall - inner) / (h/2).
    let grad = |w: R, i: R| sign * (w - i) / half_h;
    let dnu = grad(nu_w, inner[0]);
    let (ux_w, th_w) = match ch.walls {
        Walls::NoSlipAdiabatic => {
            let k2 = R::TWO * t.kappa / h;
            (u_wall, k2 * inner[3] / (k2 + sign * t.lambda * dnu))
        }
        Walls::JohnsonJackson { .. } | Walls::ShearPeriodic => {
            let (phi, big_phi) = match ch.walls {
                Walls::JohnsonJackson { phi, big_phi } => (phi, big_phi),
                _ => (R::ZERO, R::ZERO),
            };
            let quarter_pi = R::PI * R::from_f64(0.25);
            let cf = quarter_pi * phi * nu_w * t.g;
            let cd = quarter_pi * big_phi * nu_w * t.g;
            let mh = t.mu / h;
            let ux_w = (mh * inner[1] + cf * u_wall) / (mh + cf);
            let slip = ux_w - u_wall;
            let k2 = R::TWO * t.kappa / h;
            let th_w = (k2 * inner[3] + cf * slip * slip) / (k2 + sign * t.lambda * dnu + cd);
            (ux_w, th_w)
        }
    };
    let v = [nu_w, ux_w, R::ZERO, th_w];
    let d = [
        dnu,
        grad(ux_w, inner[1]),
        grad(R::ZERO, inner[2]),
        grad(th_w, inner[3]),
    ];
    // Half-cell spacing doubles the stiffness of the wall face.
    let mut f = face::<R, M>(c, v, d, inner[0]);
    f.diff *= R::TWO;
    f.mass = R::ZERO;
    f
}

/// The faces below cell 0 and above cell n-1: walls, or the periodic images' face (the same
/// face twice, so what leaves through the top enters through the bottom, with the
/// Lees-Edwards shift of the x momentum).
#[inline]
fn end_faces<R: Real, M: Model>(
    ch: &Channel<R>,
    c: &Coefficients<R>,
    h: R,
    state: &[R],
) -> (Face<R>, Face<R>) {
    let n = ch.cells;
    let p = |k: usize| primitive(state, n, k);
    match ch.walls {
        Walls::ShearPeriodic => {
            let mut image = p(0);
            image[1] += R::TWO * ch.wall_speed;
            let top = interior::<R, M>(c, p(n - 1), image, h);
            // Seen from the bottom cell, the x momentum crossing the face is 2 U per unit mass
            // lower (the images slide at 2 U); stresses, heat and thermal energy are invariant.
            let mut bottom = top;
            if M::FULL {
                bottom.mx -= R::TWO * ch.wall_speed * top.mass;
            }
            (bottom, top)
        }
        _ => (
            wall::<R, M>(ch, c, p(0), p(1), -R::ONE, h),
            wall::<R, M>(ch, c, p(n - 1), p(n - 2), R::ONE, h),
        ),
    }
}

/// Calls `f(k, cell k's primitives, the face below it, the face above it)` for every cell, in
/// order, each face computed once.
#[inline]
fn for_each_cell<R: Real, M: Model>(
    ch: &Channel<R>,
    c: &Coefficients<R>,
    h: R,
    state: &[R],
    mut f: impl FnMut(usize, [R; 4], &Face<R>, &Face<R>),
) {
    let n = ch.cells;
    let p = |k: usize| primitive(state, n, k);
    let (bottom, top) = end_faces::<R, M>(ch, c, h, state);
    let mut lower = bottom;
    let mut cur = p(0);
    for k in 0..n {
        let (upper, next) = if k + 1 < n {
            let next = p(k + 1);
            (interior::<R, M>(c, cur, next, h), next)
        } else {
            (top, cur)
        };
        f(k, cur, &lower, &upper);
        lower = upper;
        cur = next;
    }
}

/// The rates d state / dt into `rate` (same layout as `state`, both of length 4 n, n >= 3),
/// plus the caller's `forcing` if any; with `BOUND`, in the same sweep, the bound of
/// [`stiffness`] (else zeros).
#[inline]
pub(super) fn rates<R: Real, M: Model, const BOUND: bool>(
    ch: &Channel<R>,
    c: &Coefficients<R>,
    h: R,
    state: &[R],
    rate: &mut [R],
    forcing: Option<&[R]>,
) -> (R, R) {
    let n = ch.cells;
    let (mut rho, mut sig) = (R::ZERO, R::ZERO);
    for_each_cell::<R, M>(ch, c, h, state, |k, [nu, ux, uy, th], lower, upper| {
        let dmass = (upper.mass - lower.mass) / h;
        let div_u = (upper.uy - lower.uy) / h;
        let (c0, c1) = c.chi_parts(nu);
        let chi1 = if M::FULL { c1 * th * div_u } else { R::ZERO };
        let chi = c0 * th * th.sqrt() - chi1;
        let (mut rx, mut ry) = (-(upper.mx - lower.mx) / h, -(upper.my - lower.my) / h);
        if !M::FULL {
            rx -= ux * dmass;
            ry -= uy * dmass;
        }
        rate[k] = -dmass;
        rate[n + k] = rx;
        rate[2 * n + k] = ry;
        rate[3 * n + k] = -(upper.e - lower.e) / h + (upper.work + lower.work) * R::HALF - chi;
        if BOUND {
            (rho, sig) = bound(rho, sig, lower, upper, h);
        }
    });
    if let Some(f) = forcing {
        for (r, s) in rate.iter_mut().zip(f) {
            *r += *s;
        }
    }
    (rho, sig)
}

/// The running (Gershgorin bound, signal speed) with one more cell.
#[inline]
fn bound<R: Real>(rho: R, sig: R, lower: &Face<R>, upper: &Face<R>, h: R) -> (R, R) {
    (
        rho.max(R::TWO * (lower.diff + upper.diff) / (h * h)),
        sig.max(upper.signal).max(lower.signal),
    )
}

/// [[P_xy, P_yy] at the bottom wall, the same at the top] (momentum fluxes through the end
/// faces, advection included for the periodic images).
pub(super) fn wall_stress<R: Real, M: Model>(
    state: &[R],
    ch: &Channel<R>,
    c: &Coefficients<R>,
    h: R,
) -> [[R; 2]; 2] {
    let (b, t) = end_faces::<R, M>(ch, c, h, state);
    [[b.mx, b.my], [t.mx, t.my]]
}

/// (Gershgorin bound of the diffusion operator's spectral radius, largest signal speed).
pub(super) fn stiffness<R: Real, M: Model>(
    state: &[R],
    ch: &Channel<R>,
    c: &Coefficients<R>,
    h: R,
) -> (R, R) {
    let (mut rho, mut sig) = (R::ZERO, R::ZERO);
    for_each_cell::<R, M>(ch, c, h, state, |_, _, lower, upper| {
        (rho, sig) = bound(rho, sig, lower, upper, h);
    });
    (rho, sig)
}
