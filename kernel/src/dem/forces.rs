//! The pair loop: the contact law over the neighbour list, accumulating forces and torques and
//! updating each entry's tangential history, followed by the integrator's pass over the free
//! discs (module [`integrate`](super::integrate), "Passes"). One monomorphic loop per
//! (boundary, model, scheme).
//!
//! Summation order (pinned by the golden hashes): disc i's force is the contributions of rows
//! k < i (as partner, in increasing k) accumulated from zero, plus the sum of its own row
//! accumulated from zero in row order.

use super::boundary::Images;
use super::contact::{contact, ContactForce, PairKinematics};
use super::integrate::{Discs, Update};
use super::model::Model;
use super::params::ContactLaw;
use crate::Real;

/// The neighbour list the loop walks.
pub(crate) struct Rows<'s, R> {
    pub start: &'s [u32],
    pub partner: &'s [u32],
    /// One tangential history per entry (empty for non-rotating models).
    pub history: &'s mut [R],
}

/// Read access to the discs' kinematics (spin empty for non-rotating models).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Kinematics<'s, R> {
    pub pos: &'s [[R; 2]],
    pub vel: &'s [[R; 2]],
    pub spin: &'s [R],
}

/// One disc's position, velocity and spin (zero for non-rotating models).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Disc<R> {
    pub pos: [R; 2],
    pub vel: [R; 2],
    pub spin: R,
}

impl<R: Real> Kinematics<'_, R> {
    /// The velocity and spin of disc i (spin zero for non-rotating models).
    #[inline(always)]
    fn motion<M: Model>(&self, i: usize) -> ([R; 2], R) {
        let spin = if M::ROTATION { self.spin[i] } else { R::ZERO };
        (self.vel[i], spin)
    }

    /// Disc i.
    #[inline(always)]
    pub fn disc<M: Model>(&self, i: usize) -> Disc<R> {
        let (vel, spin) = self.motion::<M>(i);
        Disc {
            pos: self.pos[i],
            vel,
            spin,
        }
    }
}

/// The contact of a listed pair (i = `me`, j) with its history entry (`None` for non-rotating
/// models): `None` if they do not touch, and then the history is reset. Only the positions are
/// read unless the pair touches (most listed pairs do not).
#[inline(always)]
pub(crate) fn pair_contact<R: Real, I: Images<R>, M: Model>(
    law: &ContactLaw<R>,
    images: &I,
    dt: R,
    me: &Disc<R>,
    j: usize,
    discs: &Kinematics<'_, R>,
    history: Option<&mut R>,
) -> Option<ContactForce<R>> {
    let d2 = law.params().diameter * law.params().diameter;
    let [xj, yj] = discs.pos[j];
    let (dx, dy, dvx_image) = images.image(me.pos[0] - xj, me.pos[1] - yj, R::ZERO);
    if !(dx * dx + dy * dy < d2) {
        if let Some(h) = history {
            *h = R::ZERO;
        }
        return None;
    }
    let ([vxj, vyj], spin_j) = discs.motion::<M>(j);
    let k = PairKinematics {
        dx,
        dy,
        dvx: me.vel[0] - vxj + dvx_image,
        dvy: me.vel[1] - vyj,
        spin_sum: me.spin + spin_j,
    };
    let u_t = history.as_deref().copied().unwrap_or(R::ZERO);
    let c = contact::<R, M>(law, &k, u_t, dt)?;
    if let Some(h) = history {
        *h = c.u_t;
    }
    Some(c)
}

/// What the loop reports.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Sweep<R> {
    /// Touching pairs.
    pub touching: u32,
    /// Largest squared displacement of a free disc.
    pub max_d2: R,
}

/// Runs the pair loop over the rows of the `free` first discs (wall discs' rows are empty: rigid
/// walls do not interact with themselves) and then finishes the free discs with `update`;
/// wall discs (index >= free) keep their accumulated force for the walls. `images` gives the
/// minimum image at the current time, `wrap` puts moved discs back into the box (at the new
/// time). Invariant (from the list build): partners are < n = pos.len(), rows lie inside
/// `partner`.
#[allow(clippy::too_many_arguments)]
pub(crate) fn sweep<R: Real, I: Images<R>, M: Model, U: Update<R>>(
    law: &ContactLaw<R>,
    images: &I,
    wrap: &I,
    dt: R,
    free: usize,
    rows: Rows<'_, R>,
    d: &mut Discs<'_, R>,
    update: U,
) -> Sweep<R> {
    let mut out = Sweep::<R>::default();
    let n = d.pos.len();
    let d = &mut d.cut(n, M::ROTATION);
    for i in 0..free.min(n) {
        let (begin, end) = (rows.start[i] as usize, rows.start[i + 1] as usize);
        if begin == end {
            continue;
        }
        let discs = Kinematics {
            pos: &*d.pos,
            vel: &*d.vel,
            spin: &*d.spin,
        };
        let me = discs.disc::<M>(i);
        let (mut fxi, mut fyi, mut ti) = (R::ZERO, R::ZERO, R::ZERO);
        for p in begin..end {
            let j = rows.partner[p] as usize;
            let history = rows.history.get_mut(p);
            if let Some(c) = pair_contact::<R, I, M>(law, images, dt, &me, j, &discs, history) {
                out.touching += 1;
                fxi += c.fx;
                fyi += c.fy;
                let fj = &mut d.force[j];
                fj[0] -= c.fx;
                fj[1] -= c.fy;
                if M::ROTATION {
                    ti += c.torque;
                    d.torque[j] += c.torque;
                }
            }
        }
        let [fx, fy] = d.force[i];
        d.force[i] = [fx + fxi, fy + fyi];
        if M::ROTATION {
            d.torque[i] += ti;
        }
    }
    out.max_d2 = update.finish_all::<I, M>(d, free, wrap);
    out
}
